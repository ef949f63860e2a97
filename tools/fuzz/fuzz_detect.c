/* libFuzzer harness: hv_detect_format on any bytes (no NUL after them: an
 * over-read is an ASan report). */
#include "fuzz_common.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  char *b = malloc(size ? size : 1);
  const char *name = NULL;
  if (!b) abort();
  if (size) memcpy(b, data, size);
  int f = hv_detect_format(b, size, &name);
  FUZZ_CHECK(f >= HV_FMT_UNKNOWN && f <= HV_FMT_ADF, "format %d", f);
  if (name) FUZZ_CHECK(strlen(name) < 200, "name");
  FUZZ_CHECK(hv_detect_format(b, size, NULL) == f, "name = NULL changes the answer");
  free(b);
  return 0;
}
