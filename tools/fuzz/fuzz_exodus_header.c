/* libFuzzer harness: the hand-written walk of a classic netCDF header
 * (CDF-1, CDF-2, CDF-5) that io/exodus.c does before libnetcdf sees a file,
 * in memory and without the library (fuzz_exodus.c runs the whole reader
 * through a temporary file at ~50 inputs/s; this runs the walk alone at
 * thousands).  The bytes get no NUL after them, so an over-read is an ASan
 * report; every length must be bounded by the bytes left (-malloc_limit_mb
 * catches an allocation that is not).  The walk sees "CDF" and then the
 * fuzzer's bytes, the first of them the version (1, 2, 5; the walk leaves
 * others to the library: 0, no message). */
#include "fuzz_common.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  char err[256];
  size_t n = size + 3;
  char *b = malloc(n);
  if (!b) abort();
  memcpy(b, "CDF", 3);
  if (size) memcpy(b + 3, data, size);
  int rc = hv__exodus_check_header("fuzz.e", b, n, err, sizeof err);
  FUZZ_CHECK(rc == 0 || rc == HV_EFORMAT || rc == HV_ENOMEM, "return code %d", rc);
  if (rc) FUZZ_CHECK(!strncmp(err, "fuzz.e: ", 8), "message without the file name: '%s'", err);
  if (n < 4 || (b[3] != 1 && b[3] != 2 && b[3] != 5)) FUZZ_CHECK(!rc && !err[0], "a version the walk does not know refused");
  free(b);
  return 0;
}
