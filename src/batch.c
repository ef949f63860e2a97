/* OpenMP over the elements of a mesh.  Results land in element order, so the
 * output does not depend on the thread count.  Builds without OpenMP too. */
#include <stdlib.h>
#include <string.h>
#include <math.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#include "internal.h"

int hv_mesh_skip_reason(const hv_mesh *m, size_t e) {
  int dim = 0;
  hv_elemtype t;
  if (hv_gmsh_type_info(m->gmsh_type[e], &dim, NULL, NULL) || dim < m->dim) return HV_SKIP_LOWER_DIM;
  if (hv_type_from_gmsh(m->gmsh_type[e], &t)) return HV_SKIP_UNSUPPORTED;
  if (dim == 2 && !m->planar) return HV_SKIP_NOT_PLANAR; /* a curved surface has no Jacobian determinant */
  return 0;
}

int hv_certify_mesh(const hv_context *ctx, const hv_mesh *m, const hv_options *opt,
                    int nthreads, hv_result *res) {
  int err = 0;
  long long e, ne = (long long)m->nelem;
  if (!ctx || !m || !res) return HV_EINVAL;
#ifdef _OPENMP
  if (nthreads <= 0) nthreads = omp_get_max_threads();
#else
  nthreads = 1;
#endif
#pragma omp parallel num_threads(nthreads) reduction(min : err)
  {
    hv_workspace *ws = NULL;
    double xyz[64 * 3];
    int myerr = hv_workspace_new(ctx, &ws);
#pragma omp for schedule(dynamic, 256)
    for (e = 0; e < ne; e++) {
      hv_elemtype t;
      hv_result *r = &res[e];
      if (myerr) continue;
      if (hv_mesh_skip_reason(m, (size_t)e) || hv_type_from_gmsh(m->gmsh_type[e], &t)) {
        memset(r, 0, sizeof *r);
        r->verdict = HV_SKIPPED; r->status = HV_ST_UNSUPPORTED;
        r->jmin_lower = -INFINITY; r->jmin_upper = INFINITY;
        continue;
      }
      int n = hv_shape_dim(t.shape), nn = (int)(m->conn_ptr[e + 1] - m->conn_ptr[e]), i, c;
      const size_t *cn = m->conn + m->conn_ptr[e];
      for (i = 0; i < nn; i++)
        for (c = 0; c < n; c++) xyz[i * n + c] = m->xyz[3 * cn[i] + c];
      int rc = hv_certify(ws, &t, xyz, NULL, opt, r);
      if (rc) myerr = rc;
    }
    hv_workspace_free(ws);
    if (myerr < err) err = myerr;
  }
  return err;
}
