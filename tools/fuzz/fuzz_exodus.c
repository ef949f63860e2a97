/* libFuzzer harness: the Exodus II reader.  The Exodus library opens files by
 * name, so each input goes through a temporary file (fuzz_through_file), as
 * the reader itself does for standard input; then the mesh is certified.
 * Findings inside libnetcdf are findings too: hovalid walks a classic file's
 * header against its size before the library reads it. */
#include "fuzz_common.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  fuzz_through_file(data, size, ".e", hv__read_exodus);
  return 0;
}
