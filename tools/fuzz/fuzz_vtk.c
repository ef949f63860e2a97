/* libFuzzer harness: the VTK reader (XML .vtu and legacy .vtk) on a memory
 * buffer, then the mesh certified. */
#include "fuzz_common.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  hv_mesh m;
  char err[256];
  char *b = fuzz_buf(data, size);
  int rc = hv__read_vtk_buf("fuzz.vtu", b, size, &m, err, sizeof err);
  free(b);
  FUZZ_CHECK(rc == 0 || rc == HV_EFORMAT || rc == HV_ENOMEM, "return code %d", rc);
  if (rc) { FUZZ_CHECK(!strncmp(err, "fuzz.vtu:", 9), "message without the file name: '%s'", err); return 0; }
  fuzz_certify_mesh(&m);
  hv_mesh_free(&m);
  return 0;
}
