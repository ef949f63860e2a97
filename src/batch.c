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
  int err = 0, g;
  long long e, ne = (long long)m->nelem;
  const hv__plan *plan_of[HV__NGMSH] = {0}; /* per Gmsh type: its plan, NULL when skipped */
  if (!ctx || !m || !res) return HV_EINVAL;
  for (g = 0; g < HV__NGMSH; g++) {
    hv_elemtype t;
    int dim = 0;
    /* a type is certified when supported, of the mesh's dimension, and planar in 2D */
    if (hv_type_from_gmsh(g, &t) || hv_gmsh_type_info(g, &dim, NULL, NULL) || dim < m->dim) continue;
    if (dim == 2 && !m->planar) continue;
    plan_of[g] = hv__plan_find(ctx, &t, 0);
  }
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
      hv_result *r = &res[e];
      int gt = m->gmsh_type[e];
      const hv__plan *pl = gt >= 0 && gt < HV__NGMSH ? plan_of[gt] : NULL;
      if (myerr) continue;
      if (!pl) { /* hv_mesh_skip_reason() says why */
        memset(r, 0, sizeof *r);
        r->verdict = HV_SKIPPED; r->status = HV_ST_UNSUPPORTED;
        r->jmin_lower = -INFINITY; r->jmin_upper = INFINITY;
        continue;
      }
      int n = pl->n, nn = (int)(m->conn_ptr[e + 1] - m->conn_ptr[e]), i, c;
      const size_t *cn = m->conn + m->conn_ptr[e];
#ifdef __GNUC__
      /* node coordinates are scattered in memory: ask for those of a later element now */
      if (e + 4 < ne) {
        const size_t *cf = m->conn + m->conn_ptr[e + 4];
        int q, nf = (int)(m->conn_ptr[e + 5] - m->conn_ptr[e + 4]);
        for (q = 0; q < nf; q++) __builtin_prefetch(m->xyz + 3 * cf[q]);
      }
#endif
      for (i = 0; i < nn; i++)
        for (c = 0; c < n; c++) xyz[i * n + c] = m->xyz[3 * cn[i] + c];
      int rc = hv__certify_plan(ws, pl, 1, xyz, NULL, opt, r);
      if (rc) myerr = rc;
    }
    hv_workspace_free(ws);
    if (myerr < err) err = myerr;
  }
  return err;
}
