/* libFuzzer harness: the Gmsh reader on a memory buffer, by the token parser
 * alone (segment size 0) and by the segmented ASCII path with 3-line
 * segments; both must agree (return code; on success the same mesh, bit for
 * bit), then the mesh is certified. */
#include "fuzz_common.h"

static int same_mesh(const hv_mesh *a, const hv_mesh *b) {
#define EQ(f, n) ((!(n)) || (a->f && b->f && !memcmp(a->f, b->f, sizeof(*a->f) * (n))))
  if (a->dim != b->dim || a->nnodes != b->nnodes || a->nelem != b->nelem || a->planar != b->planar) return 0;
  if (!!a->basis != !!b->basis || !!a->weights != !!b->weights) return 0;
  if (!EQ(xyz, 3 * a->nnodes) || !EQ(gmsh_type, a->nelem) || !EQ(tag, a->nelem) ||
      !EQ(conn_ptr, a->nelem + 1))
    return 0;
  if (!EQ(conn, a->conn_ptr[a->nelem])) return 0;
  if (a->basis && !EQ(basis, a->nelem)) return 0;
  if (a->weights && !EQ(weights, a->nnodes)) return 0;
  return 1;
#undef EQ
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  hv_mesh m0, m3;
  char e0[256], e3[256];
  char *b0 = fuzz_buf(data, size), *b3 = fuzz_buf(data, size);
  int r0 = hv__read_msh_buf("fuzz.msh", b0, size, &m0, e0, sizeof e0, 0, NULL);
  int r3 = hv__read_msh_buf("fuzz.msh", b3, size, &m3, e3, sizeof e3, 3, NULL);
  free(b0); free(b3);
  FUZZ_CHECK(r0 == r3, "seg 0 -> %d (%s), seg 3 -> %d (%s)", r0, r0 ? e0 : "ok", r3, r3 ? e3 : "ok");
  FUZZ_CHECK(r0 == 0 || r0 == HV_EFORMAT || r0 == HV_ENOMEM, "return code %d", r0);
  if (r0) FUZZ_CHECK(!strncmp(e0, "fuzz.msh:", 9), "message without the file name: '%s'", e0);
  if (!r0) {
    FUZZ_CHECK(same_mesh(&m0, &m3), "seg 0 and seg 3 read different meshes (%zu/%zu nodes, %zu/%zu elements)",
               m0.nnodes, m3.nnodes, m0.nelem, m3.nelem);
    fuzz_certify_mesh(&m0);
    hv_mesh_free(&m0);
    hv_mesh_free(&m3);
  }
  return 0;
}
