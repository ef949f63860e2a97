/* OpenMP over the elements of a mesh.  Results land in element order, so the
 * output does not depend on the thread count.  Builds without OpenMP too. */
#include <stdlib.h>
#include <string.h>
#include <math.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#include "internal.h"

/* why elements of Gmsh type g are skipped in mesh m, or 0 */
static int type_skip_reason(const hv_mesh *m, int g) {
  int dim = 0;
  hv_elemtype t;
  if (hv_gmsh_type_info(g, &dim, NULL, NULL)) return HV_SKIP_UNSUPPORTED;
  if (dim < m->dim) return HV_SKIP_LOWER_DIM;
  if (hv_type_from_gmsh(g, &t)) return HV_SKIP_UNSUPPORTED;
  if (dim == 2 && !m->planar) return HV_SKIP_NOT_PLANAR; /* a curved surface has no Jacobian determinant */
  return 0;
}

int hv_mesh_skip_reason(const hv_mesh *m, size_t e) { return type_skip_reason(m, m->gmsh_type[e]); }

/* the number of threads to use: n, or OpenMP's default when n <= 0 (1 without OpenMP) */
static int thread_count(int n) {
#ifdef _OPENMP
  return n > 0 ? n : omp_get_max_threads();
#else
  (void)n;
  return 1;
#endif
}

static const hv__plan *elem_plan(const hv_mesh *m, const hv__plan *const *plan_of, long long e) {
  int gt = m->gmsh_type[e];
  return gt >= 0 && gt < HV__NGMSH ? plan_of[gt] : NULL;
}

/* the element's node coordinates, contiguous, prefetching those of a later
 * element (the distance hides a cache miss behind the work of a few elements) */
#ifndef HV__PREFETCH
#define HV__PREFETCH 16
#endif
static inline void gather_n(const hv_mesh *m, long long e, double *restrict xyz, const int n) {
  int nn = (int)(m->conn_ptr[e + 1] - m->conn_ptr[e]), i, c;
  const size_t *cn = m->conn + m->conn_ptr[e];
#ifdef __GNUC__
  if ((size_t)e + HV__PREFETCH < m->nelem) {
    const size_t *cf = m->conn + m->conn_ptr[e + HV__PREFETCH];
    int q, nf = (int)(m->conn_ptr[e + HV__PREFETCH + 1] - m->conn_ptr[e + HV__PREFETCH]);
    for (q = 0; q < nf; q++) __builtin_prefetch(m->xyz + 3 * cf[q]);
  }
#endif
  for (i = 0; i < nn; i++)
    for (c = 0; c < n; c++) xyz[i * n + c] = m->xyz[3 * cn[i] + c];
}
/* n as a constant, so that the copy unrolls */
static void gather(const hv_mesh *m, const hv__plan *pl, long long e, double *xyz) {
  if (pl->n == 2) gather_n(m, e, xyz, 2); else gather_n(m, e, xyz, 3);
}

static int certify1(hv_workspace *ws, const hv__plan *pl, const hv_mesh *m, long long e,
                    const hv_options *opt, hv_result *r) {
  double xyz[64 * 3], w[64];
  if (!pl) { /* hv_mesh_skip_reason() says why */
    memset(r, 0, sizeof *r);
    r->verdict = HV_SKIPPED; r->status = HV_ST_UNSUPPORTED;
    r->jmin_lower = -INFINITY; r->jmin_upper = INFINITY;
    return 0;
  }
  gather(m, pl, e, xyz);
  if (m->basis && m->basis[e] == HV_BEZIER) {
    /* a Bezier net (VTK Bezier cells), rational when the mesh has weights */
    hv_elemtype t = {pl->shape, pl->order, HV_BEZIER};
    int i, nn = (int)(m->conn_ptr[e + 1] - m->conn_ptr[e]);
    if (m->weights) for (i = 0; i < nn; i++) w[i] = m->weights[m->conn[m->conn_ptr[e] + i]];
    return hv_certify(ws, &t, xyz, m->weights ? w : NULL, opt, r);
  }
  return hv__certify_plan(ws, pl, 1, xyz, NULL, opt, r);
}

/* Four elements of one type: normalise each, one 4-lane kernel call for the
 * control coefficients (the same doubles as the scalar kernel), then each
 * element's bound and decision. */
#define HV__LANE_NJ 256   /* largest J space among the kernel types (hex27: 216) */
#define HV__LANE_NX (27 * 3)
static int certify4(hv_workspace *ws, const hv__plan *pl, const hv_mesh *m, long long e0,
                    const hv_options *opt, hv_result *r) {
  double xyz[4][64 * 3], X[HV__LANE_NX], X4[4 * HV__LANE_NX], Q4[4 * HV__LANE_NX], N4[4 * HV__LANE_NJ];
  double xmax[4][3], Q[HV__LANE_NX], N[HV__LANE_NJ], err, scale;

  int shift[4], st[4], fast[4], l, i, nx = pl->nnodes * pl->k, nj = pl->jsp.n, rc;
  if (nx > HV__LANE_NX || nj > HV__LANE_NJ) {
    for (l = 0; l < 4; l++) if ((rc = certify1(ws, pl, m, e0 + l, opt, &r[l]))) return rc;
    return 0;
  }
  for (l = 0; l < 4; l++) {
    gather(m, pl, e0 + l, xyz[l]);
    fast[l] = hv__fast_pre(pl, xyz[l], X, xmax[l]);
    if (fast[l]) { st[l] = 0; shift[l] = 0; }
    else st[l] = hv__jacobian_pre(pl, 1, xyz[l], NULL, X, Q, &shift[l], xmax[l]);
    for (i = 0; i < nx; i++) X4[4 * i + l] = st[l] ? 0 : X[i];
  }
  pl->kernel4(X4, Q4, N4);
  for (l = 0; l < 4; l++) {
    if (st[l]) { /* non-finite input: the scalar path reports it */
      if ((rc = hv__certify_plan(ws, pl, 1, xyz[l], NULL, opt, &r[l]))) return rc;
      continue;
    }
    if (fast[l]) hv__fast_post(pl, Q4 + l, 4, xmax[l], &err, &scale);
    else hv__jacobian_post(pl, 1, 0, Q4 + l, 4, xmax[l], shift[l], &err, &scale);
    /* the common case straight from the lanes; the rest as one element */
    if (!(opt && opt->exact == HV_EXACT_ALWAYS) && hv__sufficient(pl, N4 + l, 4, err, scale, &r[l])) continue;
    for (i = 0; i < nj; i++) N[i] = N4[4 * i + l];
    if ((rc = hv__certify_net(ws, pl, 1, xyz[l], NULL, NULL, opt, N, err, scale, &r[l]))) return rc;
  }
  return 0;
}

int hv_certify_mesh_range(const hv_context *ctx, const hv_mesh *m, const hv_options *opt,
                          int nthreads, size_t first, size_t count, hv_result *res) {
  int err = 0, g;
  long long ne, base;
  const hv__plan *plan_of[HV__NGMSH] = {0}; /* per Gmsh type: its plan, NULL when skipped */
  if (!ctx || !m || (count && !res) || first > m->nelem || count > m->nelem - first) return HV_EINVAL;
  ne = (long long)count; base = (long long)first;
  for (g = 0; g < HV__NGMSH; g++) {
    hv_elemtype t;
    if (type_skip_reason(m, g) || hv_type_from_gmsh(g, &t)) continue;
    plan_of[g] = hv__plan_find(ctx, &t, 0);
  }
  nthreads = thread_count(nthreads);
  if (ne < 256) nthreads = 1; /* less than one scheduling chunk: not worth a thread */
#pragma omp parallel num_threads(nthreads) reduction(min : err)
  {
    hv_workspace *ws = NULL;
    int myerr = hv_workspace_new(ctx, &ws);
    long long gi, ng = (ne + 3) / 4;
    /* groups of four consecutive elements: the 4-lane kernel when they share a
     * type that has one, else one by one; results are the same either way */
#pragma omp for schedule(dynamic, 64)
    for (gi = 0; gi < ng; gi++) {
      long long e0 = base + 4 * gi, e1 = e0 + 4 < base + ne ? e0 + 4 : base + ne;
      const hv__plan *pl = elem_plan(m, plan_of, e0);
      /* small nets: the copies cost more than the lanes save */
      int lanes = e1 - e0 == 4 && pl && pl->kernel4 && pl->jsp.n >= 10 && !m->basis, l;
      for (l = 1; l < 4 && lanes; l++) lanes = elem_plan(m, plan_of, e0 + l) == pl;
      if (myerr) continue;
      if (lanes) {
        int rc = certify4(ws, pl, m, e0, opt, res + (e0 - base));
        if (rc) myerr = rc;
        continue;
      }
      long long e;
      for (e = e0; e < e1; e++) {
        int rc = certify1(ws, elem_plan(m, plan_of, e), m, e, opt, &res[e - base]);
        if (rc) myerr = rc;
      }
    }
    hv_workspace_free(ws);
    if (myerr < err) err = myerr;
  }
  return err;
}

int hv_certify_mesh(const hv_context *ctx, const hv_mesh *m, const hv_options *opt,
                    int nthreads, hv_result *res) {
  if (!m) return HV_EINVAL;
  return hv_certify_mesh_range(ctx, m, opt, nthreads, 0, m->nelem, res);
}

int hv_certify_patches(const hv_context *ctx, const hv_patch *patches, int npatch,
                       const hv_options *opt, int nthreads, const size_t *off, hv_result *res) {
  int err = 0, i;
  if (!ctx || (npatch && (!patches || !off || !res))) return HV_EINVAL;
  nthreads = thread_count(nthreads);
#pragma omp parallel num_threads(nthreads) reduction(min : err)
  {
    hv_workspace *ws = NULL;
    int myerr = hv_workspace_new(ctx, &ws);
#pragma omp for schedule(dynamic, 1)
    for (i = 0; i < npatch; i++) {
      int ns[3], rc;
      size_t tot;
      if (myerr) continue;
      if ((rc = hv_patch_spans(&patches[i], ns, &tot)) || tot != off[i + 1] - off[i]) { myerr = rc ? rc : HV_EINVAL; continue; }
      if ((rc = hv_certify_patch(ws, &patches[i], opt, res + off[i], NULL))) myerr = rc;
    }
    hv_workspace_free(ws);
    if (myerr < err) err = myerr;
  }
  return err;
}
