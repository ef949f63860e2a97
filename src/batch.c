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
  /* 2D elements of a mesh not in a plane z = const are certified as surfaces
   * (n . n0 > 0), polynomial ones only */
  if (dim == 2 && !m->planar && m->weights) return HV_SKIP_NOT_PLANAR;
  return 0;
}

/* an element with a basis array: nodes hovalid cannot take (HV_NODES_OTHER, or
 * Gauss-Lobatto nodes of a type without a table)?  Kept out of line: the
 * common mesh has no basis array and elem_plan stays small enough to inline */
__attribute__((noinline, cold)) static int basis_refused(const hv_mesh *m, long long e) {
  return m->basis[e] == HV_NODES_OTHER || (hv__basis_gl(m->basis[e]) && !hv__gl_find(m->gmsh_type[e], m->basis[e]));
}

int hv_mesh_skip_reason(const hv_mesh *m, size_t e) {
  int k;
  if (!m || e >= m->nelem) return HV_EINVAL;
  k = type_skip_reason(m, m->gmsh_type[e]);
  return !k && m->basis && basis_refused(m, (long long)e) ? HV_SKIP_NODES : k;
}

/* the number of threads to use: n, or OpenMP's default when n <= 0 (1 without OpenMP) */
static int thread_count(int n) {
#ifdef _OPENMP
  return n > 0 ? n : omp_get_max_threads();
#else
  (void)n;
  return 1;
#endif
}

static inline const hv__plan *elem_plan(const hv_mesh *m, const hv__plan *const *plan_of, long long e) {
  int gt = m->gmsh_type[e];
  if (m->basis && basis_refused(m, e)) return NULL;
  return gt >= 0 && gt < HV__NGMSH ? plan_of[gt] : NULL;
}

#ifndef HV__PREFETCH
#define HV__PREFETCH 16
#endif
/* Prefetch the node coordinates of elements e .. e + k - 1, when they exist:
 * called HV__PREFETCH elements ahead, the distance hides a cache miss behind
 * the work of a few elements. */
static inline void prefetch_nodes(const hv_mesh *m, size_t e, size_t k) {
#ifdef __GNUC__
  if (e + k <= m->nelem) {
    const size_t *restrict cf = m->conn + m->conn_ptr[e];
    int i, nf = (int)(m->conn_ptr[e + k] - m->conn_ptr[e]);
#pragma GCC unroll 4
    for (i = 0; i < nf; i++) __builtin_prefetch(m->xyz + 3 * cf[i]);
  }
#else
  (void)m; (void)e; (void)k;
#endif
}

/* the element's node coordinates, contiguous */
static inline void gather_n(const hv_mesh *m, long long e, double *restrict xyz, const int n) {
  int nn = (int)(m->conn_ptr[e + 1] - m->conn_ptr[e]), i;
  const size_t *cn = m->conn + m->conn_ptr[e];
  prefetch_nodes(m, (size_t)e + HV__PREFETCH, 1);
  /* (not a loop over c: GCC made it a call of memcpy per node) */
  for (i = 0; i < nn; i++) {
    const double *p = m->xyz + 3 * cn[i];
    xyz[i * n] = p[0]; xyz[i * n + 1] = p[1];
    if (n == 3) xyz[i * n + 2] = p[2];
  }
}
/* n as a constant, so that the copy unrolls */
static void gather(const hv_mesh *m, const hv__plan *pl, long long e, double *xyz) {
  if (pl->n == 2) gather_n(m, e, xyz, 2); else gather_n(m, e, xyz, 3);
}

static int certify1(hv_workspace *ws, const hv__plan *pl, const hv_mesh *m, long long e,
                    const hv_options *opt, hv_result *r) {
  double xyz[HV__MAXNODES * 3], w[HV__MAXNODES];
  if (!pl) { /* hv_mesh_skip_reason() says why */
    memset(r, 0, sizeof *r);
    r->verdict = HV_SKIPPED; r->status = HV_ST_UNSUPPORTED;
    r->jmin_lower = -INFINITY; r->jmin_upper = INFINITY; r->jmax_upper = INFINITY;
    return 0;
  }
  /* a hand-built mesh whose offsets disagree with the element's type would
   * overflow xyz: refuse it (the readers never make one) */
  if (m->conn_ptr[e + 1] < m->conn_ptr[e] || m->conn_ptr[e + 1] - m->conn_ptr[e] != (size_t)pl->nnodes)
    return HV_EINVAL;
  /* serendipity types and pyramids have no Bezier net of their own (their
   * nodes are not the control points of their net): Lagrange only */
  if (m->basis && m->basis[e] == HV_BEZIER && pl->ncp != pl->nnodes) return HV_EINVAL;
  gather(m, pl, e, xyz);
  if (m->basis && hv__basis_gl(m->basis[e])) return hv__certify_gl(ws, pl, m->basis[e], xyz, opt, r);
  if (m->basis && m->basis[e] == HV_BEZIER && pl->surface) return hv__certify_plan(ws, pl, 0, xyz, NULL, opt, r);
  if (m->basis && m->basis[e] == HV_BEZIER) {
    /* a Bezier net (VTK Bezier cells), rational when the mesh has weights */
    hv_elemtype t = {pl->shape, pl->order, HV_BEZIER};
    int i, nn = (int)(m->conn_ptr[e + 1] - m->conn_ptr[e]);
    if (m->weights) for (i = 0; i < nn; i++) w[i] = m->weights[m->conn[m->conn_ptr[e] + i]];
    return hv_certify(ws, &t, xyz, m->weights ? w : NULL, opt, r);
  }
  return hv__certify_plan(ws, pl, 1, xyz, NULL, opt, r);
}

/* Four consecutive elements of one type, in lanes from the nodes to the
 * sufficient test (the same doubles as one by one: hv__lanes_front and
 * hv__sufficient4 say why); an element the sufficient test does not decide
 * goes on alone, from its net when it is in the common range. */
#define HV__LANE_NJ 256   /* largest J space among the kernel types (hex27: 216) */
#define HV__LANE_NX (27 * 3)
static int certify4(hv_workspace *ws, const hv__plan *pl, const hv_mesh *m, long long e0,
                    const hv_options *opt, hv_result *r, const double *N4pre, const double *err4pre,
                    const int *okpre) {
  double X4[4 * HV__LANE_NX], Q4[4 * HV__LANE_NX], N4b[4 * HV__LANE_NJ], err4b[4];
  const double *N4 = N4b, *err4 = err4b;
  double Nt[HV__LANE_NJ], Xt[HV__LANE_NX]; /* a lane apart (net and nodes) */
  double st4[8];                           /* per lane: min and max |.| of its net */
  const size_t *cn[4];
  int ok[4], use[4], done[4], l, i, rc, nn = pl->nnodes, nx = nn * pl->k, nj = pl->jsp.n, ok4 = 1;
  /* the buffers hold the nodes (X4) and the control net (Q4: cp.n rows, the
   * same count for every type with a 4-lane kernel) */
  int same = nx <= HV__LANE_NX && pl->cp.n * pl->k <= HV__LANE_NX && nj <= HV__LANE_NJ;
  const size_t *cp = m->conn_ptr + e0;
  same &= cp[1] - cp[0] == (size_t)nn && cp[2] - cp[1] == (size_t)nn && cp[3] - cp[2] == (size_t)nn &&
          cp[4] - cp[3] == (size_t)nn;
  if (!same) {
    for (l = 0; l < 4; l++) if ((rc = certify1(ws, pl, m, e0 + l, opt, &r[l]))) return rc;
    return 0;
  }
  if (N4pre) { /* hv__lanes_run computed it */
    N4 = N4pre; err4 = err4pre;
    for (l = 0; l < 4; l++) ok[l] = okpre[l];
  } else {
    for (l = 0; l < 4; l++) cn[l] = m->conn + cp[l];
    prefetch_nodes(m, (size_t)e0 + HV__PREFETCH, 4);
    hv__lanes_front(pl, m->xyz, cn, X4, Q4, N4b, err4b, ok);
  }
  if (opt && opt->exact == HV_EXACT_ALWAYS) ok4 = 0;
  for (l = 0; l < 4; l++) use[l] = ok[l] & ok4;
  hv__sufficient4(pl, N4, err4, pl->scale0[1], use, opt && opt->jmax, done, r);
  if (done[0] & done[1] & done[2] & done[3]) return 0; /* the common case: all valid by the test */
  int left = 0;
  for (l = 0; l < 4; l++) left += !done[l] && ok[l];
  if (left) hv__lanes_stats(N4, nj, st4); /* the lanes that go on: their nets' statistics */
  for (l = 0; l < 4; l++) {
    if (done[l]) continue;
    if (!ok[l]) { /* outside the common range (or non-finite): the scalar path */
      if ((rc = certify1(ws, pl, m, e0 + l, opt, &r[l]))) return rc;
      continue;
    }
    /* invalid at a corner (most invalid elements): hv__certify_net's result
     * from the lane as it is, the witness a node read from the mesh, without
     * the copies below and that function's set-up (about 160 instructions of
     * such an element; callgrind on invalid-heavy P3 tets: 1.3 % of the
     * certification) */
    if (use[l] && (i = hv__root_corner_lane(pl, N4 + l, 4, err4[l], pl->scale0[1], st4 + 2 * l, opt, &r[l])) >= 0) {
      const double *p = m->xyz + 3 * m->conn[cp[l] + (size_t)i];
      int c;
      for (c = 0; c < 3; c++) r[l].witness_xyz[c] = c < pl->n ? p[c] : 0;
      continue;
    }
    /* its nodes and net, already computed; the sufficient test failed on this
     * net already (use[l]): not again */
    for (i = 0; i < nj; i++) Nt[i] = N4[4 * i + l];
    gather(m, pl, e0 + l, Xt);
    if ((rc = hv__certify_net(ws, pl, 1, Xt, NULL, NULL, opt, Nt, err4[l], pl->scale0[1], 0,
                              use[l] ? st4 + 2 * l : NULL, &r[l]))) return rc;
  }
  return 0;
}

/* plan_of[g]: the plan of each Gmsh type g of elements first .. first +
 * count - 1 (built now when it was not: only the types present), NULL for the
 * skipped ones.  Returns 0 or the error of a plan's build (memory). */
static int mesh_plans(const hv_context *ctx, const hv_mesh *m, size_t first, size_t count,
                      const hv__plan **plan_of) {
  unsigned char present[HV__NGMSH] = {0};
  const int *ty = m->gmsh_type + first;
  size_t e;
  int g;
  unsigned diff = 0;
  /* one type throughout (the common case) in a loop that vectorises; the
   * element by element scan (14 instructions an element: 5 % of the
   * certification of P2 triangles in blocks of 2048) only for mixed blocks */
  e = 0;
#ifdef __GNUC__
  if (count >= 4) { /* (GCC 12 at -O2 does not vectorise the plain loop: 6 instructions an element) */
    typedef unsigned u4 __attribute__((vector_size(16)));
    u4 acc = {0, 0, 0, 0}, t0 = {(unsigned)ty[0], (unsigned)ty[0], (unsigned)ty[0], (unsigned)ty[0]}, v;
    for (; e + 4 <= count; e += 4) { memcpy(&v, ty + e, sizeof v); acc |= v ^ t0; }
    diff = (acc[0] | acc[1]) | (acc[2] | acc[3]);
  }
#endif
  for (; e < count; e++) diff |= (unsigned)ty[e] ^ (unsigned)ty[0];
  if (!diff) {
    if (count && ty[0] >= 0 && ty[0] < HV__NGMSH) present[ty[0]] = 1;
  } else
    for (e = 0; e < count; e++) {
      int gt = ty[e];
      if (gt >= 0 && gt < HV__NGMSH) present[gt] = 1;
    }
  for (g = 0; g < HV__NGMSH; g++) {
    hv_elemtype t;
    int dim = 0, rc;
    plan_of[g] = NULL;
    if (!present[g] || type_skip_reason(m, g) || hv_type_from_gmsh(g, &t)) continue;
    hv_gmsh_type_info(g, &dim, NULL, NULL);
    rc = hv__plan_get(ctx, &t, dim == 2 && !m->planar ? 2 : 0, &plan_of[g]);
    if (rc && rc != HV_EUNSUPPORTED) return rc;
  }
  return 0;
}

int hv_context_prepare(const hv_context *ctx, const hv_mesh *m) {
  const hv__plan *plan_of[HV__NGMSH];
  if (!ctx || !m) return HV_EINVAL;
  return mesh_plans(ctx, m, 0, m->nelem, plan_of);
}

int hv_certify_mesh_range(const hv_context *ctx, const hv_mesh *m, const hv_options *opt,
                          int nthreads, size_t first, size_t count, hv_result *res) {
  int err = 0;
  long long ne, base;
  const hv__plan *plan_of[HV__NGMSH] = {0}; /* per Gmsh type: its plan, NULL when skipped */
  if (!ctx || !m || (count && !res) || first > m->nelem || count > m->nelem - first) return HV_EINVAL;
  if (opt && hv__options_check(opt)) return HV_EINVAL;
  if ((err = mesh_plans(ctx, m, first, count, plan_of))) return err;
  ne = (long long)count; base = (long long)first;
  nthreads = thread_count(nthreads);
  if (ne < 256) nthreads = 1; /* less than one scheduling chunk: not worth a thread */
#pragma omp parallel num_threads(nthreads) reduction(min : err)
  {
    hv_workspace *ws = NULL;
    int myerr = hv_workspace_new(ctx, &ws);
    if (!myerr) myerr = hv__fpenv_check(); /* the rounding mode is per thread */
    long long ci, ng = (ne + 3) / 4, nfull = ne / 4, nchunk = (ng + 63) / 64;
    /* groups of four consecutive elements: the 4-lane kernel when they share a
     * type that has one, else one by one; results are the same either way.
     * Chunks of 64 groups; within one, runs of groups that the 4-lane test
     * proves valid go through hv__lanes_run in one call (the common case,
     * where the options allow it: default exact mode, no jmax) */
    int runs = !m->basis && !(opt && (opt->exact == HV_EXACT_ALWAYS || opt->jmax)), ok[4];
    double *N4 = malloc(sizeof(double) * 4 * HV__LANE_NJ), err4[4]; /* a run's last group */
    if (!N4 && !myerr) myerr = HV_ENOMEM;
#pragma omp for schedule(dynamic, 1)
    for (ci = 0; ci < nchunk; ci++) {
      long long gi = 64 * ci, g1 = gi + 64 < ng ? gi + 64 : ng;
      while (gi < g1 && !myerr) {
        long long e0 = base + 4 * gi, e1 = e0 + 4 < base + ne ? e0 + 4 : base + ne;
        const hv__plan *pl = elem_plan(m, plan_of, e0);
        int lanes = e1 - e0 == 4 && pl && pl->kernel4 && !m->basis, l;
        for (l = 1; l < 4 && lanes; l++) lanes = elem_plan(m, plan_of, e0 + l) == pl;
        int have = 0;
        if (lanes && runs) { /* full groups only (nfull) */
          long long k = hv__lanes_run(pl, m, e0, (g1 < nfull ? g1 : nfull) - gi, res + (e0 - base), N4, err4,
                                      ok, &have);
          gi += k;
          e0 = base + 4 * gi;
          /* ended with the chunk or at another type or size: the loop says what next
           * (nothing done: this group as below) */
          if (!have && k) continue;
        }
        if (lanes) { /* with the front of the run's last group when it has it */
          int rc = certify4(ws, pl, m, e0, opt, res + (e0 - base), have ? N4 : NULL, err4, ok);
          if (rc) myerr = rc;
        } else {
          long long e;
          for (e = e0; e < e1; e++) {
            int rc = certify1(ws, elem_plan(m, plan_of, e), m, e, opt, &res[e - base]);
            if (rc) myerr = rc;
          }
        }
        gi++;
      }
    }
    free(N4);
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
  if (!ctx || npatch < 0 || (npatch && (!patches || !off || !res))) return HV_EINVAL;
  if (opt && hv__options_check(opt)) return HV_EINVAL;
  nthreads = thread_count(nthreads);
#pragma omp parallel num_threads(nthreads) reduction(min : err)
  {
    hv_workspace *ws = NULL;
    int myerr = hv_workspace_new(ctx, &ws);
    if (!myerr) myerr = hv__fpenv_check();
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
