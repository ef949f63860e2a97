/* libFuzzer harness: the CGNS reader (HDF5 and ADF files, through libcgns).
 * The CGNS library opens files by name, so each input goes through a
 * temporary file (fuzz_through_file); then the mesh is certified.  Findings
 * inside libcgns or libhdf5 are findings too: a hostile .cgns must not crash
 * hovalid. */
#include "fuzz_common.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  fuzz_through_file(data, size, ".cgns", hv__read_cgns_buf);
  return 0;
}
