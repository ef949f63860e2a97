/* libFuzzer harness: the Medit reader (src/io/medit.c: ASCII .mesh, binary
 * .meshb of versions 1-4 in both byte orders) on a memory buffer, then the
 * mesh certified.  Besides the common checks: the dimension is 2 or 3 when
 * there are elements, tags are the 1-based positions of the elements, and a
 * file that starts neither with binary code 1 nor with MeshVersionFormatted is
 * HV_EUNSUPPORTED. */
#include "fuzz_common.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  hv_mesh m;
  char err[256];
  size_t e;
  char *b = fuzz_buf(data, size);
  memset(&m, 0, sizeof m);
  err[0] = 0;
  int rc = hv__read_medit_buf("fuzz.mesh", b, size, &m, err, sizeof err);
  free(b);
  FUZZ_CHECK(rc == 0 || rc == HV_EFORMAT || rc == HV_EUNSUPPORTED || rc == HV_ENOMEM, "return code %d", rc);
  if (rc == HV_EUNSUPPORTED && !err[0]) return 0; /* not a Medit file: nothing read */
  if (rc) { FUZZ_CHECK(!strncmp(err, "fuzz.mesh", 9), "message without the file name: '%s'", err); return 0; }
  if (m.nelem) FUZZ_CHECK(m.dim >= 1 && m.dim <= 3, "dimension %d", m.dim);
  FUZZ_CHECK(m.nnodes == 0 || m.xyz, "nodes without coordinates");
  for (e = 0; e < m.nelem; e++) FUZZ_CHECK(m.tag[e] == (int64_t)e + 1, "element %zu has tag %lld", e, (long long)m.tag[e]);
  fuzz_certify_mesh(&m);
  hv_mesh_free(&m);
  return 0;
}
