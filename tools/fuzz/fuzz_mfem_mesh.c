/* libFuzzer harness: the MFEM mesh reader ("MFEM mesh v1.x", src/io/mfem_mesh.c)
 * on a memory buffer, then the mesh certified.  Besides the common checks:
 * tags are 0-based element numbers and every node of a certified element is
 * a degree of freedom the file gave. */
#include "fuzz_common.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  hv_mesh m;
  char err[256];
  size_t e;
  char *b = fuzz_buf(data, size);
  int rc = hv__read_mfem_mesh_buf("fuzz.mesh", b, size, &m, err, sizeof err);
  free(b);
  FUZZ_CHECK(rc == 0 || rc == HV_EFORMAT || rc == HV_EUNSUPPORTED || rc == HV_ENOMEM, "return code %d", rc);
  if (rc) { FUZZ_CHECK(!strncmp(err, "fuzz.mesh:", 10), "message without the file name: '%s'", err); return 0; }
  FUZZ_CHECK(m.dim == 2 || m.dim == 3, "dimension %d", m.dim);
  for (e = 0; e < m.nelem; e++) FUZZ_CHECK(m.tag[e] == (int64_t)e, "element %zu has tag %lld", e, (long long)m.tag[e]);
  fuzz_certify_mesh(&m);
  hv_mesh_free(&m);
  return 0;
}
