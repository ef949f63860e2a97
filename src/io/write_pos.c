/* The witness points of invalid elements: a Gmsh list-based view (.pos) of
 * scalar points whose value is the element's id, or (write_vtu.c) VTK
 * vertices with hovalid_id. */
#include <stdio.h>
#include "internal.h"

void hv__witness_point(const hv_mesh *m, size_t e, const hv_result *r, double x[3]) {
  x[0] = r->witness_xyz[0]; x[1] = r->witness_xyz[1]; x[2] = r->witness_xyz[2];
  /* a planar 2D element is certified in (x, y): its plane's z */
  if (m->dim == 2 && m->planar && m->conn_ptr[e + 1] > m->conn_ptr[e]) x[2] = m->xyz[3 * m->conn[m->conn_ptr[e]] + 2];
}

int hv_write_witnesses(const char *path, int pos, const hv_mesh *m, const hv_result *res, char *err, size_t errlen) {
  hv__wfile w;
  size_t e;
  int rc;
  if (err && errlen) err[0] = 0;
  if (!path || !m || (m->nelem && !res)) return HV_EINVAL;
  for (e = 0; e < m->nelem; e++)
    if (res[e].verdict == HV_INVALID &&
        (m->conn_ptr[e + 1] < m->conn_ptr[e] || (m->conn_ptr[e + 1] > m->conn_ptr[e] && m->conn[m->conn_ptr[e]] >= m->nnodes)))
      return HV_EINVAL;
  if (!pos) return hv__write_witness_vtu(path, m, res, err, errlen);
  if ((rc = hv__wopen(&w, path, err, errlen))) return rc;
  fprintf(w.f, "// witness points of invalid elements (value: the element id), written by hovalid %s\n"
               "View \"hovalid_witnesses\" {\n", HV_VERSION);
  for (e = 0; e < m->nelem; e++) {
    double x[3];
    if (res[e].verdict != HV_INVALID) continue;
    hv__witness_point(m, e, &res[e], x);
    fprintf(w.f, "SP(%.17g,%.17g,%.17g){%lld};\n", x[0], x[1], x[2], (long long)m->tag[e]);
  }
  fprintf(w.f, "};\n");
  return hv__wclose(&w, 0, err, errlen);
}
