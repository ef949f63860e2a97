/* B-spline and NURBS patches: Bezier extraction by knot insertion (Boehm) on
 * homogeneous control points (seed RR-8550: the insertion is linear on
 * Q = (w P, w), not on P), then every non-empty span is certified as a
 * (rational) Bezier box with the element procedure.
 *
 * Float path: the insertion is done in double, with a proved bound on the
 * error of every extracted control point (below), fed to hv__net_d.  Exact
 * path: the same insertion in GMP rationals from the exact doubles (knot
 * ratios are rationals), then the span net is brought to integers by a
 * positive common denominator per component. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <float.h>
#include "internal.h"

#define UNIT 0x1p-53

static int fail(char *err, size_t n, const char *msg, int d, int i) {
  if (err && n) snprintf(err, n, msg, d, i);
  return HV_EINVAL;
}

/* Sizes: at most 2^28 control points before and after the Bezier extraction
 * (k <= 4 doubles each: the grids' int indices stay below 2^30). */
#define MAXCP (1 << 28)

int hv_patch_check(const hv_patch *p, char *err, size_t errlen) {
  int d;
  size_t i, np = 1, nx = 1;
  if (err && errlen) err[0] = 0;
  if (!p || (p->dim != 2 && p->dim != 3)) return fail(err, errlen, "patch dimension must be 2 or 3%.0d%.0d", 0, 0);
  if (!p->xyz) return fail(err, errlen, "no control points%.0d%.0d", 0, 0);
  if (p->homogeneous != 0 && p->homogeneous != 1) return fail(err, errlen, "homogeneous must be 0 or 1%.0d%.0d", 0, 0);
  if (p->homogeneous && !p->weights) return fail(err, errlen, "homogeneous control points need weights%.0d%.0d", 0, 0);
  for (d = 0; d < p->dim; d++) {
    int deg = p->degree[d], n = p->ncp[d], nk, mult = 1, nonempty = 0, j;
    const double *k = p->knots[d];
    if (deg < 1 || deg > 4) return fail(err, errlen, "direction %d: degree %d is not in 1..4", d, deg);
    if (n <= deg) return fail(err, errlen, "direction %d: %d control points are too few for the degree", d, n);
    if (n > MAXCP) return fail(err, errlen, "direction %d: %d control points are too many (at most 2^28)", d, n);
    if (!k) return fail(err, errlen, "direction %d: no knot vector%.0d", d, 0);
    nk = n + deg + 1;
    for (j = 0; j < nk; j++) if (!isfinite(k[j])) return fail(err, errlen, "direction %d: knot %d is not finite", d, j);
    for (j = 1; j < nk; j++) {
      if (k[j] < k[j - 1]) return fail(err, errlen, "direction %d: knot vector is not non-decreasing at knot %d", d, j);
      if (k[j] == k[j - 1]) mult++; else { nonempty++; mult = 1; }
      if (j > deg && j < nk - deg - 1 && k[j] == k[j - 1] && mult > deg && k[j] != k[nk - 1])
        return fail(err, errlen, "direction %d: interior knot %d has multiplicity above the degree", d, j);
    }
    for (j = 1; j <= deg; j++)
      if (k[j] != k[0] || k[nk - 1 - j] != k[nk - 1])
        return fail(err, errlen, "direction %d: knot vector is not clamped (end knots repeated degree + 1 times)%.0d", d, 0);
    if (!nonempty) return fail(err, errlen, "direction %d: every knot span is empty%.0d", d, 0);
    /* extracted points along d: nonempty spans of deg + 1 points sharing ends */
    if (hv__mul_ovf(np, (size_t)n, &np) || np > MAXCP ||
        hv__mul_ovf(nx, (size_t)nonempty * (size_t)deg + 1, &nx) || nx > MAXCP)
      return fail(err, errlen, "too many control points (more than 2^28 before or after Bezier extraction)%.0d%.0d", 0, 0);
  }
  for (i = 0; i < np * (size_t)p->dim; i++)
    if (!isfinite(p->xyz[i])) return fail(err, errlen, "control point %d: coordinate %d is not finite", (int)(i / (size_t)p->dim), (int)(i % (size_t)p->dim));
  if (p->weights)
    for (i = 0; i < np; i++)
      if (!isfinite(p->weights[i]) || !(p->weights[i] > 0))
        return fail(err, errlen, "control point %d: weight is <= 0 or not finite%.0d", (int)i, 0);
  return 0;
}

/* The translation point x0 of the extraction (conditioning only: S is
 * unchanged by any translation, which maps (X, w) to (X - x0 w, w) with
 * determinant 1, so a rounded x0 loses nothing): the first control point. */
static void patch_origin(const hv_patch *p, double *x0) {
  int c, d;
  size_t i, np = 1;
  double wmax = 0;
  for (c = 0; c < 3; c++) x0[c] = c >= p->dim ? 0 : p->homogeneous ? p->xyz[c] / p->weights[0] : p->xyz[c];
  if (!p->homogeneous) return;
  /* homogeneous: x0 w must not overflow (a tiny w_0 can make x0 huge) */
  for (d = 0; d < p->dim; d++) np *= (size_t)p->ncp[d];
  for (i = 0; i < np; i++) if (p->weights[i] > wmax) wmax = p->weights[i];
  for (c = 0; c < p->dim; c++) if (!(fabs(x0[c]) <= 0x1p1000 / wmax)) x0[c] = 0;
}

/* distinct knot values of direction d: out[0..ns] (ns spans) */
static int distinct(const hv_patch *p, int d, double *out) {
  int i, n = p->ncp[d] + p->degree[d] + 1, ns = 0;
  out[0] = p->knots[d][0];
  for (i = 1; i < n; i++) if (p->knots[d][i] != out[ns]) out[++ns] = p->knots[d][i];
  return ns;
}

int hv_patch_spans(const hv_patch *p, int nspan[3], size_t *total) {
  int d;
  size_t t = 1;
  if (!nspan || hv_patch_check(p, NULL, 0)) return HV_EINVAL;
  for (d = 0; d < 3; d++) nspan[d] = 1;
  for (d = 0; d < p->dim; d++) {
    double *v = malloc(sizeof(double) * (size_t)(p->ncp[d] + p->degree[d] + 1));
    if (!v) return HV_ENOMEM;
    nspan[d] = distinct(p, d, v);
    free(v);
    t *= (size_t)nspan[d];
  }
  if (total) *total = t;
  return 0;
}

/* distinct interior knot values of direction d and their multiplicities */
static int interior_knots(const hv_patch *p, int d, double *val, int *mult) {
  int i, n = p->ncp[d] + p->degree[d] + 1, nv = 0;
  const double *k = p->knots[d];
  for (i = p->degree[d] + 1; i < n - p->degree[d] - 1; i++) {
    if (nv && val[nv - 1] == k[i]) { mult[nv - 1]++; continue; }
    if (k[i] == k[n - 1]) break;
    val[nv] = k[i]; mult[nv] = 1; nv++;
  }
  return nv;
}

/* ---- extraction in double ---------------------------------------------------- */

typedef struct {
  int dim, k, n[3], deg[3];
  double *H;          /* k doubles per point, direction 0 fastest */
  double E[4];        /* proved bound on |H^ - H| per component */
  double *knots[3];   /* current knot vectors */
  int nk[3];
} grid_t;

/* grid indices of point e of the line (a, b) along direction d */
static void line_pos(int d, int a, int b, int e, int ijk[3]) {
  if (d == 0) { ijk[0] = e; ijk[1] = a; ijk[2] = b; }
  else if (d == 1) { ijk[0] = a; ijk[1] = e; ijk[2] = b; }
  else { ijk[0] = a; ijk[1] = b; ijk[2] = e; }
}

static size_t gidx(const grid_t *g, int i, int j, int l) {
  return (size_t)i + (size_t)g->n[0] * ((size_t)j + (size_t)g->n[1] * (size_t)l);
}

/* Insert u once in direction d (Boehm).  Each new point is
 * fl(fl(a h_i) + fl((1 - a) h_{i-1})) with a = fl(fl(u - U_i) / fl(U_{i+p} - U_i)):
 * |a^ - a| <= gamma_3 a <= 4u, |fl(1 - a^) - (1 - a)| <= 5u + u, two products
 * and a sum add 3u max|h|: error <= 13u M + (1 + 12u) E, M = max |h| over the
 * component (a convex combination does not exceed it). */
static int insert_d(grid_t *g, int d, double u) {
  int p = g->deg[d], nk = g->nk[d], kk = -1, s = 0, i, c;
  double *U = g->knots[d];
  for (i = 0; i < nk - 1; i++) if (U[i] <= u && u < U[i + 1]) kk = i;
  if (kk < 0) return HV_EINVAL;
  for (i = kk; i >= 0 && U[i] == u; i--) s++;
  int n0 = g->n[0], n1 = g->n[1], n2 = g->n[2], nn[3] = {n0, n1, n2};
  nn[d]++;
  double *H2 = malloc(sizeof(double) * (size_t)nn[0] * nn[1] * nn[2] * g->k), M[4] = {0, 0, 0, 0};
  double *alpha = malloc(sizeof(double) * (size_t)(p + 1));
  if (!H2 || !alpha) { free(H2); free(alpha); return HV_ENOMEM; }
  for (i = kk - p + 1; i <= kk - s; i++) alpha[i - (kk - p + 1)] = (u - U[i]) / (U[i + p] - U[i]);
  for (i = 0; i < n0 * n1 * n2; i++)
    for (c = 0; c < g->k; c++) if (fabs(g->H[(size_t)i * g->k + c]) > M[c]) M[c] = fabs(g->H[(size_t)i * g->k + c]);
  int a, b, e, L = nn[d];
  for (a = 0; a < (d == 0 ? n1 : n0); a++)
    for (b = 0; b < (d == 2 ? n1 : n2); b++)
      for (e = 0; e < L; e++) {
        int ijk[3], src[3];
        line_pos(d, a, b, e, ijk); /* position e along the line, in the new grid */
        memcpy(src, ijk, sizeof src);
        size_t o = (size_t)ijk[0] + (size_t)nn[0] * ((size_t)ijk[1] + (size_t)nn[1] * (size_t)ijk[2]);
        if (e <= kk - p) {
          for (c = 0; c < g->k; c++) H2[o * g->k + c] = g->H[gidx(g, src[0], src[1], src[2]) * g->k + c];
        } else if (e >= kk - s + 1) {
          src[d] = e - 1;
          for (c = 0; c < g->k; c++) H2[o * g->k + c] = g->H[gidx(g, src[0], src[1], src[2]) * g->k + c];
        } else {
          double al = alpha[e - (kk - p + 1)];
          size_t i1 = gidx(g, src[0], src[1], src[2]);
          src[d] = e - 1;
          size_t i0 = gidx(g, src[0], src[1], src[2]);
          for (c = 0; c < g->k; c++) H2[o * g->k + c] = al * g->H[i1 * g->k + c] + (1 - al) * g->H[i0 * g->k + c];
        }
      }
  for (c = 0; c < g->k; c++) g->E[c] = hv__up(hv__up(g->E[c] * (1 + 12 * UNIT)) + hv__up(13 * UNIT * M[c]));
  free(g->H); free(alpha);
  g->H = H2;
  g->n[d]++;
  double *U2 = malloc(sizeof(double) * (size_t)(nk + 1));
  if (!U2) return HV_ENOMEM;
  memcpy(U2, U, sizeof(double) * (size_t)(kk + 1));
  U2[kk + 1] = u;
  memcpy(U2 + kk + 2, U + kk + 1, sizeof(double) * (size_t)(nk - kk - 1));
  free(U); g->knots[d] = U2; g->nk[d] = nk + 1;
  return 0;
}

static void grid_free(grid_t *g) {
  int d;
  free(g->H);
  for (d = 0; d < 3; d++) free(g->knots[d]);
}

/* homogeneous grid H = (w (x - x0), w), (X - x0 w, w) for homogeneous input
 * X = w x, or x - x0 for B-splines; then full extraction */
static int extract_d(const hv_patch *p, grid_t *g) {
  int d, i, c, np = 1, rc;
  double x0[3];
  memset(g, 0, sizeof *g);
  g->dim = p->dim; g->k = p->dim + (p->weights ? 1 : 0);
  for (d = 0; d < 3; d++) { g->n[d] = d < p->dim ? p->ncp[d] : 1; g->deg[d] = d < p->dim ? p->degree[d] : 0; np *= g->n[d]; }
  g->H = malloc(sizeof(double) * (size_t)np * g->k);
  if (!g->H) return HV_ENOMEM;
  patch_origin(p, x0);
  double M[4] = {0, 0, 0, 0}, A[3] = {0, 0, 0};
  for (i = 0; i < np; i++) {
    double w = p->weights ? p->weights[i] : 1;
    for (c = 0; c < p->dim; c++) {
      double v, a = 0;
      if (p->homogeneous) { a = x0[c] * w; v = p->xyz[(size_t)i * p->dim + c] - a; }
      else { v = p->xyz[(size_t)i * p->dim + c] - x0[c]; if (p->weights) v *= w; }
      if (!(fabs(v) <= DBL_MAX) || !(fabs(a) <= DBL_MAX)) return HV_EINVAL;
      g->H[(size_t)i * g->k + c] = v;
      if (fabs(a) > A[c]) A[c] = fabs(a);
    }
    if (p->weights) g->H[(size_t)i * g->k + p->dim] = w;
    for (c = 0; c < g->k; c++) if (fabs(g->H[(size_t)i * g->k + c]) > M[c]) M[c] = fabs(g->H[(size_t)i * g->k + c]);
  }
  /* Cartesian: the translation and the product by w, two relative roundings
   * (3u M).  Homogeneous: a = fl(x0 w) errs by u |x0 w| <= 2u |a|, and
   * h = fl(X - a) by u |X - a| <= 2u |h|: 2u (M + A).  Either way 2^-1073
   * more for an underflowing product or difference (absolute 2^-1075 each). */
  for (c = 0; c < g->k; c++)
    g->E[c] = c >= p->dim ? 0
              : p->homogeneous ? hv__up(hv__up(hv__up(2 * UNIT * M[c]) + hv__up(2 * UNIT * A[c])) + 0x1p-1073)
                               : hv__up(hv__up(3 * UNIT * M[c]) + 0x1p-1073);
  for (d = 0; d < p->dim; d++) {
    int nk = p->ncp[d] + p->degree[d] + 1;
    g->knots[d] = malloc(sizeof(double) * (size_t)nk);
    if (!g->knots[d]) return HV_ENOMEM;
    memcpy(g->knots[d], p->knots[d], sizeof(double) * (size_t)nk);
    g->nk[d] = nk;
  }
  for (d = 0; d < p->dim; d++) {
    int nv, m;
    double *val = malloc(sizeof(double) * (size_t)g->nk[d]);
    int *mult = malloc(sizeof(int) * (size_t)g->nk[d]);
    if (!val || !mult) { free(val); free(mult); return HV_ENOMEM; }
    nv = interior_knots(p, d, val, mult);
    for (i = 0; i < nv; i++)
      for (m = mult[i]; m < p->degree[d]; m++)
        if ((rc = insert_d(g, d, val[i]))) { free(val); free(mult); return rc; }
    free(val); free(mult);
  }
  return 0;
}

/* ---- extraction in rationals (exact path) ------------------------------------ */
#ifdef HV_HAVE_GMP
typedef struct {
  int k, n[3];
  mpq_t *H;
} qgrid_t;

static int extract_q(const hv_patch *p, qgrid_t *g) {
  int d, i, c, np = 1, n[3], nk[3];
  mpq_t *U[3] = {0}, t, al, om;
  memset(g, 0, sizeof *g);
  g->k = p->dim + (p->weights ? 1 : 0);
  for (d = 0; d < 3; d++) { n[d] = d < p->dim ? p->ncp[d] : 1; np *= n[d]; }
  mpq_init(t); mpq_init(al); mpq_init(om);
  g->H = malloc(sizeof(mpq_t) * (size_t)np * g->k);
  for (i = 0; i < np * g->k; i++) mpq_init(g->H[i]);
  /* the same grid as extract_d, exactly: from the given doubles, with the
   * same x0 (X - x0 w for homogeneous input, (x - x0) w for Cartesian) */
  double x0[3];
  patch_origin(p, x0);
  for (i = 0; i < np; i++) {
    for (c = 0; c < p->dim; c++) {
      mpq_ptr h = g->H[i * g->k + c];
      mpq_set_d(h, p->xyz[(size_t)i * p->dim + c]);
      if (p->homogeneous) {
        mpq_set_d(t, x0[c]); mpq_set_d(al, p->weights[i]); mpq_mul(t, t, al);
        mpq_sub(h, h, t);
      } else {
        mpq_set_d(t, x0[c]);
        mpq_sub(h, h, t);
        if (p->weights) { mpq_set_d(t, p->weights[i]); mpq_mul(h, h, t); }
      }
    }
    if (p->weights) mpq_set_d(g->H[i * g->k + p->dim], p->weights[i]);
  }
  for (d = 0; d < p->dim; d++) {
    nk[d] = p->ncp[d] + p->degree[d] + 1;
    U[d] = malloc(sizeof(mpq_t) * (size_t)nk[d]);
    for (i = 0; i < nk[d]; i++) { mpq_init(U[d][i]); mpq_set_d(U[d][i], p->knots[d][i]); }
  }
  for (d = 0; d < p->dim; d++) {
    int deg = p->degree[d], nv, vi, m;
    double *val = malloc(sizeof(double) * (size_t)nk[d]);
    int *mult = malloc(sizeof(int) * (size_t)nk[d]);
    nv = interior_knots(p, d, val, mult);
    for (vi = 0; vi < nv; vi++) {
      double u = val[vi];
      for (m = mult[vi]; m < deg; m++) {
        /* insert u once: the same formulas as insert_d, exactly */
        int kk = -1, s = 0, a, b, e, q, nn[3] = {n[0], n[1], n[2]};
        for (q = 0; q < nk[d] - 1; q++) if (mpq_get_d(U[d][q]) <= u && u < mpq_get_d(U[d][q + 1])) kk = q;
        for (q = kk; q >= 0 && mpq_get_d(U[d][q]) == u; q--) s++;
        nn[d]++;
        mpq_t *H2 = malloc(sizeof(mpq_t) * (size_t)nn[0] * nn[1] * nn[2] * g->k);
        for (q = 0; q < nn[0] * nn[1] * nn[2] * g->k; q++) mpq_init(H2[q]);
        for (a = 0; a < (d == 0 ? n[1] : n[0]); a++)
          for (b = 0; b < (d == 2 ? n[1] : n[2]); b++)
            for (e = 0; e < nn[d]; e++) {
              int ijk[3], src[3];
              line_pos(d, a, b, e, ijk);
              memcpy(src, ijk, sizeof src);
              size_t o = (size_t)ijk[0] + (size_t)nn[0] * ((size_t)ijk[1] + (size_t)nn[1] * (size_t)ijk[2]);
#define QI(s) ((size_t)(s)[0] + (size_t)n[0] * ((size_t)(s)[1] + (size_t)n[1] * (size_t)(s)[2]))
              if (e <= kk - deg) {
                for (c = 0; c < g->k; c++) mpq_set(H2[o * g->k + c], g->H[QI(src) * g->k + c]);
              } else if (e >= kk - s + 1) {
                src[d] = e - 1;
                for (c = 0; c < g->k; c++) mpq_set(H2[o * g->k + c], g->H[QI(src) * g->k + c]);
              } else {
                size_t i1 = QI(src);
                src[d] = e - 1;
                size_t i0 = QI(src);
                mpq_set_d(t, u); mpq_sub(al, t, U[d][e]);
                mpq_sub(om, U[d][e + deg], U[d][e]);
                mpq_div(al, al, om);
                mpq_set_ui(om, 1, 1); mpq_sub(om, om, al);
                for (c = 0; c < g->k; c++) {
                  mpq_mul(H2[o * g->k + c], al, g->H[i1 * g->k + c]);
                  mpq_mul(t, om, g->H[i0 * g->k + c]);
                  mpq_add(H2[o * g->k + c], H2[o * g->k + c], t);
                }
              }
#undef QI
            }
        for (q = 0; q < n[0] * n[1] * n[2] * g->k; q++) mpq_clear(g->H[q]);
        free(g->H);
        g->H = H2;
        n[d]++;
        mpq_t *U2 = malloc(sizeof(mpq_t) * (size_t)(nk[d] + 1));
        for (q = 0; q <= nk[d]; q++) mpq_init(U2[q]);
        for (q = 0; q <= kk; q++) mpq_set(U2[q], U[d][q]);
        mpq_set_d(U2[kk + 1], u);
        for (q = kk + 1; q < nk[d]; q++) mpq_set(U2[q + 1], U[d][q]);
        for (q = 0; q < nk[d]; q++) mpq_clear(U[d][q]);
        free(U[d]); U[d] = U2; nk[d]++;
      }
    }
    free(val); free(mult);
  }
  for (d = 0; d < p->dim; d++) { for (i = 0; i < nk[d]; i++) mpq_clear(U[d][i]); free(U[d]); }
  mpq_clear(t); mpq_clear(al); mpq_clear(om);
  memcpy(g->n, n, sizeof n);
  return 0;
}

static void qgrid_free(qgrid_t *g) {
  int i;
  if (!g->H) return;
  for (i = 0; i < g->n[0] * g->n[1] * g->n[2] * g->k; i++) mpq_clear(g->H[i]);
  free(g->H);
  g->H = NULL;
}
#endif

/* ---- spans --------------------------------------------------------------------- */

typedef struct {
  const hv_patch *p;
  const grid_t *g;
  int span[3];
  double x0[3];
#ifdef HV_HAVE_GMP
  qgrid_t *q; /* computed on first need */
#endif
} span_t;

static size_t span_point(const int *n, const int *deg, const int *span, int t) {
  int i[3], d, r = t;
  for (d = 0; d < 3; d++) { int m = deg[d] + 1; i[d] = span[d] * deg[d] + r % m; r /= m; }
  return (size_t)i[0] + (size_t)n[0] * ((size_t)i[1] + (size_t)n[1] * (size_t)i[2]);
}

#ifdef HV_HAVE_GMP
static int span_exact(const hv__netsrc *src, const hv__plan *pl, mpz_t *N, mpz_t *work, size_t nwork,
                      double *fz) {
  span_t *sp = (span_t *)src->data;
  int k = pl->k, c, t, ncp = pl->cp.n;
  int deg[3] = {sp->g->deg[0], sp->g->deg[1], sp->g->deg[2]};
  mpz_t *Q = work, den, tmp;
  if (nwork < (size_t)ncp * 4) return HV_EINVAL;
  if (!sp->q->H && extract_q(sp->p, sp->q)) return HV_ENOMEM;
  mpz_init(den); mpz_init(tmp);
  mpz_t prod; mpz_init_set(prod, pl->lcm);
  for (c = 0; c < k; c++) {
    /* a positive common denominator of the component: lcm of the denominators */
    mpz_set_ui(den, 1);
    for (t = 0; t < ncp; t++) mpz_lcm(den, den, mpq_denref(sp->q->H[span_point(sp->q->n, deg, sp->span, t) * k + c]));
    for (t = 0; t < ncp; t++) {
      mpq_srcptr v = sp->q->H[span_point(sp->q->n, deg, sp->span, t) * k + c];
      mpz_divexact(tmp, den, mpq_denref(v));
      mpz_mul(Q[(size_t)pl->cp_of_node[t] * k + c], tmp, mpq_numref(v));
    }
    mpz_mul(prod, prod, den);
  }
  hv__net_z(pl, Q, N, work + (size_t)ncp * 4);
  /* J_true = N' dscale / (L prod den): one truncation (u) and one division (u) */
  long e;
  double m = mpz_get_d_2exp(&e, prod);
  *fz = ldexp(pl->dscale / m, (int)-e);
  mpz_clear(den); mpz_clear(tmp); mpz_clear(prod);
  return 0;
}
#endif

/* physical point of span reference coordinates t (rounded evaluation) */
static void span_point_xyz(const hv__netsrc *src, const double *ref, double *xyz) {
  const span_t *sp = (const span_t *)src->data;
  const grid_t *g = sp->g;
  int t, d, c, ncp = 1;
  double num[4] = {0, 0, 0, 0};
  for (d = 0; d < g->dim; d++) ncp *= g->deg[d] + 1;
  for (t = 0; t < ncp; t++) {
    double b = 1;
    int r = t;
    for (d = 0; d < g->dim; d++) {
      int m = g->deg[d] + 1, i = r % m, q;
      double bc = 1;
      r /= m;
      for (q = 1; q <= i; q++) bc = bc * (g->deg[d] - i + q) / q;
      b *= bc * hv__ipow(ref[d], i) * hv__ipow(1 - ref[d], g->deg[d] - i);
    }
    size_t o = span_point(g->n, g->deg, sp->span, t);
    for (c = 0; c < g->k; c++) num[c] += b * g->H[o * g->k + c];
  }
  for (c = 0; c < 3; c++)
    xyz[c] = c < g->dim ? sp->x0[c] + (g->k > g->dim ? num[c] / num[g->dim] : num[c]) : 0;
}

int hv_certify_patch(hv_workspace *ws, const hv_patch *p, const hv_options *opt,
                     hv_result *res, int *worst) {
  grid_t g;
  hv__plan *pl = NULL;
  int rc, nspan[3], d, i, c, s0, s1, s2;
  double knot[3][64], *kv[3] = {0};
  size_t total;
  if (!ws || !res) return HV_EINVAL;
  if ((rc = hv_patch_spans(p, nspan, &total))) return rc;
  if ((rc = extract_d(p, &g))) { grid_free(&g); return rc; }
  int deg[3] = {p->degree[0], p->degree[1], p->dim == 3 ? p->degree[2] : 1};
  if ((rc = hv__plan_new_box(ws->ctx, p->dim, deg, p->weights != NULL, &pl))) { grid_free(&g); return rc; }
  for (d = 0; d < p->dim; d++) {
    kv[d] = p->ncp[d] + p->degree[d] + 1 <= 64 ? knot[d] : malloc(sizeof(double) * (size_t)(p->ncp[d] + p->degree[d] + 1));
    distinct(p, d, kv[d]);
  }
  for (d = p->dim; d < 3; d++) { nspan[d] = 1; g.deg[d] = 0; }
  size_t nw = hv__jacobian_work(pl) + (size_t)pl->jsp.n + (size_t)pl->cp.n * 4;
  double *Q = malloc(sizeof(double) * nw), *N = Q + (size_t)pl->cp.n * 4, *work = N + pl->jsp.n;
#ifdef HV_HAVE_GMP
  qgrid_t qg;
  memset(&qg, 0, sizeof qg);
#endif
  if (!Q) { rc = HV_ENOMEM; goto done; }
  if (worst) *worst = HV_VALID;
  for (s2 = 0; s2 < nspan[2]; s2++)
    for (s1 = 0; s1 < nspan[1]; s1++)
      for (s0 = 0; s0 < nspan[0]; s0++) {
        span_t sp = {p, &g, {s0, s1, s2}, {0, 0, 0}
#ifdef HV_HAVE_GMP
                     , &qg
#endif
        };
        hv__netsrc src;
        hv_result *r = &res[s0 + nspan[0] * (s1 + nspan[1] * s2)];
        int k = g.k, shift = 0, sc[4] = {0, 0, 0, 0};
        double delta[4], err, scale, m[4] = {0, 0, 0, 0};
        patch_origin(p, sp.x0);
        memset(&src, 0, sizeof src);
#ifdef HV_HAVE_GMP
        src.exact_net = span_exact;
#endif
        src.point = span_point_xyz; src.data = &sp;
        for (i = 0; i < pl->cp.n; i++)
          for (c = 0; c < k; c++) {
            double v = g.H[span_point(g.n, g.deg, sp.span, i) * k + c];
            Q[(size_t)pl->cp_of_node[i] * k + c] = v;
            if (fabs(v) > m[c]) m[c] = fabs(v);
          }
        /* powers of two only for extreme ranges (exact), as for elements */
        for (c = 0; c < k; c++) {
          if (m[c] > 0 && (m[c] < 0x1p-60 || m[c] > 0x1p60)) { int e; frexp(m[c], &e); sc[c] = 1 - e; }
          shift += sc[c];
          delta[c] = ldexp(g.E[c], sc[c]);
        }
        if (shift || sc[k - 1])
          for (i = 0; i < pl->cp.n * k; i++) Q[i] = ldexp(Q[i], sc[i % k]);
        hv__net_d(pl, Q, delta, N, &err, work);
        scale = ldexp(pl->dscale, -shift);
        if ((rc = hv__certify_net(ws, pl, 0, NULL, NULL, &src, opt, N, err, scale, r))) goto done;
        if (r->verdict == HV_INVALID) /* span reference -> patch parameters */
          for (d = 0; d < p->dim; d++) {
            double a = kv[d][sp.span[d]], b = kv[d][sp.span[d] + 1];
            r->witness_ref[d] = a + (b - a) * r->witness_ref[d];
          }
        if (worst && (r->verdict == HV_INVALID || (r->verdict == HV_UNDECIDED && *worst == HV_VALID)))
          *worst = r->verdict;
      }
done:
  for (d = 0; d < p->dim; d++) if (kv[d] != knot[d]) free(kv[d]);
#ifdef HV_HAVE_GMP
  qgrid_free(&qg);
#endif
  free(Q);
  hv__plan_free(pl);
  grid_free(&g);
  return rc;
}

/* x(u, v[, w]) of a patch through its Bezier extraction (for tests and tools):
 * the span that holds the point, evaluated in its reference coordinates. */
int hv__patch_eval(const hv_patch *p, const double *uvw, double *xyz) {
  grid_t g;
  int rc, d, span[3] = {0, 0, 0};
  double ref[3] = {0, 0, 0};
  if ((rc = hv_patch_check(p, NULL, 0))) return rc;
  if ((rc = extract_d(p, &g))) { grid_free(&g); return rc; }
  for (d = 0; d < p->dim; d++) {
    double *v = malloc(sizeof(double) * (size_t)(p->ncp[d] + p->degree[d] + 1));
    int ns = distinct(p, d, v), s = 0;
    while (s + 1 < ns && uvw[d] >= v[s + 1]) s++;
    span[d] = s;
    ref[d] = (uvw[d] - v[s]) / (v[s + 1] - v[s]);
    free(v);
  }
  for (d = p->dim; d < 3; d++) g.deg[d] = 0;
  span_t sp;
  memset(&sp, 0, sizeof sp);
  sp.p = p; sp.g = &g;
  memcpy(sp.span, span, sizeof span);
  patch_origin(p, sp.x0);
  hv__netsrc src;
  memset(&src, 0, sizeof src);
  src.data = &sp;
  span_point_xyz(&src, ref, xyz);
  grid_free(&g);
  return 0;
}

/* The extracted (homogeneous) Bezier net of span (s0, s1[, s2]): Q in tensor
 * order, direction 0 fastest, k = dim (+1 with weights) doubles per point, the
 * translation by the first control point undone.  For tests. */
int hv__patch_span_net(const hv_patch *p, const int *span, double *Q) {
  grid_t g;
  int rc, t, c, d, ncp = 1;
  if ((rc = hv_patch_check(p, NULL, 0))) return rc;
  if ((rc = extract_d(p, &g))) { grid_free(&g); return rc; }
  for (d = p->dim; d < 3; d++) g.deg[d] = 0;
  for (d = 0; d < p->dim; d++) ncp *= g.deg[d] + 1;
  int sp[3] = {span[0], span[1], p->dim == 3 ? span[2] : 0};
  double x0[3];
  patch_origin(p, x0);
  for (t = 0; t < ncp; t++) {
    size_t o = span_point(g.n, g.deg, sp, t);
    double w = g.k > p->dim ? g.H[o * g.k + p->dim] : 1;
    for (c = 0; c < g.k; c++) Q[t * g.k + c] = g.H[o * g.k + c] + (c < p->dim ? w * x0[c] : 0);
  }
  grid_free(&g);
  return 0;
}
