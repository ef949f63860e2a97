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

int hv_patch_spans(const hv_patch *p, int nspan[3], size_t *total) {
  int d, i;
  size_t t = 1;
  if (!nspan || hv_patch_check(p, NULL, 0)) return HV_EINVAL;
  for (d = 0; d < 3; d++) nspan[d] = 1;
  for (d = 0; d < p->dim; d++) {
    int n = p->ncp[d] + p->degree[d] + 1, ns = 0;
    for (i = 1; i < n; i++) if (p->knots[d][i] != p->knots[d][i - 1]) ns++;
    nspan[d] = ns;
    t *= (size_t)ns;
  }
  if (total) *total = t;
  return 0;
}

/* ---- Bezier extraction, one span at a time ------------------------------------
 * The span [U_i, U_i+1) of direction d (U_i < U_i+1) depends on the control
 * points i-p .. i and the knots U_i-p .. U_i+p+1 only: inserting U_i and U_i+1
 * into that local knot vector until each has multiplicity p (Boehm, at most
 * 2(p - 1) insertions) leaves the span's p + 1 Bezier points.  Directions are
 * done one after the other on the span's (p+1)^dim block: linear time in the
 * number of spans (inserting every knot into the whole grid was quadratic). */

typedef struct {
  const hv_patch *p;
  int dim, k, deg[3], n[3], nspan[3];
  double *H;          /* k doubles per control point (direction 0 fastest) */
  double E0[4];       /* proved bound on |H^ - H| per component */
  double x0[3];       /* the translation */
  int *sidx[3];       /* per direction and span: the knot index i of its start */
  double *sval[3];    /* per direction: the nspan + 1 distinct knot values */
} grid_t;

/* Local Boehm insertion on one line: c[0..p] (k components each) are the
 * control points i-p .. i of direction knots U; out receives the p + 1 Bezier
 * points of the span starting at knot i.  T is the number type; the same
 * operations as the double path, exactly or rounded.  Returns the number of
 * insertions made (the same for every line of a direction). */
static int line_bezier_d(const double *U, int p, int i, int k, const double *c, double *out) {
  double K[4 * 4 + 2], P[(3 * 4) * 4], P2[(3 * 4) * 4];
  int nk = 2 * p + 2, n = p + 1, j, q, ins = 0, side;
  for (j = 0; j < nk; j++) K[j] = U[i - p + j];
  memcpy(P, c, sizeof(double) * (size_t)(n * k));
  for (side = 0; side < 2; side++) {
    double u = U[i + side];
    int s = 0, kk = -1;
    for (j = 0; j < nk; j++) s += K[j] == u;
    while (s < p) {
      for (j = 0; j < nk - 1; j++) if (K[j] <= u && u < K[j + 1]) kk = j;
      for (j = 0; j <= n; j++) {
        if (j <= kk - p) memcpy(P2 + j * k, P + j * k, sizeof(double) * (size_t)k);
        else if (j >= kk - s + 1) memcpy(P2 + j * k, P + (j - 1) * k, sizeof(double) * (size_t)k);
        else {
          double al = (u - K[j]) / (K[j + p] - K[j]);
          for (q = 0; q < k; q++) P2[j * k + q] = al * P[j * k + q] + (1 - al) * P[(j - 1) * k + q];
        }
      }
      memcpy(P, P2, sizeof(double) * (size_t)((n + 1) * k));
      n++;
      for (j = nk; j > kk + 1; j--) K[j] = K[j - 1];
      K[kk + 1] = u; nk++; s++; ins++;
    }
  }
  /* U_i now has multiplicity >= p: its last position L gives point L - p */
  int L = -1;
  for (j = 0; j < nk; j++) if (K[j] == U[i]) L = j;
  memcpy(out, P + (L - p) * k, sizeof(double) * (size_t)((p + 1) * k));
  return ins;
}

/* direction d of a (p+1)^dim block (tensor order, direction 0 fastest, k
 * components): every line along d replaced by its Bezier points */
static int block_dir_d(const grid_t *g, int d, const int *span, double *B) {
  int m[3] = {1, 1, 1}, a, b, e, c, ins = 0, o;
  double line[5 * 4], out[5 * 4];
  for (o = 0; o < g->dim; o++) m[o] = g->deg[o] + 1;
  int str[3] = {1, m[0], m[0] * m[1]}, o1 = (d + 1) % 3, o2 = (d + 2) % 3;
  for (a = 0; a < m[o1]; a++)
    for (b = 0; b < m[o2]; b++) {
      int base = a * str[o1] + b * str[o2];
      for (e = 0; e < m[d]; e++) for (c = 0; c < g->k; c++) line[e * g->k + c] = B[(base + e * str[d]) * g->k + c];
      ins = line_bezier_d(g->p->knots[d], g->deg[d], g->sidx[d][span[d]], g->k, line, out);
      for (e = 0; e < m[d]; e++) for (c = 0; c < g->k; c++) B[(base + e * str[d]) * g->k + c] = out[e * g->k + c];
    }
  return ins;
}

/* The Bezier net of a span in tensor order (k doubles per point) and the
 * proved bound E on its error per component.  Each insertion computes
 * fl(fl(a h_i) + fl((1 - a) h_{i-1})) with a = fl(fl(u - U_i) / fl(U_{i+p} - U_i)):
 * |a^ - a| <= gamma_3 a <= 4u, |fl(1 - a^) - (1 - a)| <= 5u + u, two products
 * and a sum add 3u max|h|: error <= 13u M + (1 + 12u) E, M = max |h| over the
 * component in the block (a convex combination does not exceed it). */
static void span_net_d(const grid_t *g, const int *span, double *B, double *E) {
  int m[3] = {1, 1, 1}, d, t, c, ncp = 1;
  for (d = 0; d < g->dim; d++) { m[d] = g->deg[d] + 1; ncp *= m[d]; }
  for (t = 0; t < ncp; t++) {
    int r = t, ijk[3] = {0, 0, 0};
    size_t o = 0, str = 1;
    for (d = 0; d < 3; d++) { ijk[d] = r % m[d]; r /= m[d]; }
    for (d = 0; d < g->dim; d++) { o += (size_t)(g->sidx[d][span[d]] - g->deg[d] + ijk[d]) * str; str *= (size_t)g->n[d]; }
    memcpy(B + (size_t)t * g->k, g->H + o * g->k, sizeof(double) * (size_t)g->k);
  }
  for (c = 0; c < g->k; c++) E[c] = g->E0[c];
  for (d = 0; d < g->dim; d++) {
    double M[4] = {0, 0, 0, 0};
    for (t = 0; t < ncp * g->k; t++) if (fabs(B[t]) > M[t % g->k]) M[t % g->k] = fabs(B[t]);
    int ins = block_dir_d(g, d, span, B), q;
    for (q = 0; q < ins; q++)
      for (c = 0; c < g->k; c++) E[c] = hv__up(hv__up(E[c] * (1 + 12 * UNIT)) + hv__up(13 * UNIT * M[c]));
  }
}

static void grid_free(grid_t *g) {
  int d;
  free(g->H);
  for (d = 0; d < 3; d++) { free(g->sidx[d]); free(g->sval[d]); }
  memset(g, 0, sizeof *g);
}

/* homogeneous grid H = (w (x - x0), w), (X - x0 w, w) for homogeneous input
 * X = w x, or x - x0 for B-splines; the spans' knot indices */
static int grid_build(const hv_patch *p, grid_t *g) {
  int d, i, c, np = 1;
  double *x0 = g->x0;
  memset(g, 0, sizeof *g);
  g->p = p;
  g->dim = p->dim; g->k = p->dim + (p->weights ? 1 : 0);
  for (d = 0; d < 3; d++) {
    g->n[d] = d < p->dim ? p->ncp[d] : 1; g->deg[d] = d < p->dim ? p->degree[d] : 0; g->nspan[d] = 1;
    np *= g->n[d];
  }
  g->H = malloc(sizeof(double) * (size_t)np * g->k);
  if (!g->H) return HV_ENOMEM;
  for (d = 0; d < p->dim; d++) {
    int nk = p->ncp[d] + p->degree[d] + 1, ns = 0;
    const double *U = p->knots[d];
    g->sidx[d] = malloc(sizeof(int) * (size_t)nk);
    g->sval[d] = malloc(sizeof(double) * (size_t)nk);
    if (!g->sidx[d] || !g->sval[d]) return HV_ENOMEM;
    g->sval[d][0] = U[0];
    for (i = 0; i + 1 < nk; i++)
      if (U[i] < U[i + 1]) { g->sidx[d][ns++] = i; g->sval[d][ns] = U[i + 1]; }
    g->nspan[d] = ns;
  }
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
    g->E0[c] = c >= p->dim ? 0
               : p->homogeneous ? hv__up(hv__up(hv__up(2 * UNIT * M[c]) + hv__up(2 * UNIT * A[c])) + 0x1p-1073)
                                : hv__up(hv__up(3 * UNIT * M[c]) + 0x1p-1073);
  return 0;
}

/* ---- the same in rationals (exact path), for the spans that need it ---------- */
#ifdef HV_HAVE_GMP
static mpq_t *qnew(size_t n) {
  mpq_t *a = malloc(sizeof(mpq_t) * (n ? n : 1));
  size_t i;
  if (a) for (i = 0; i < n; i++) mpq_init(a[i]);
  return a;
}
static void qdel(mpq_t *a, size_t n) {
  size_t i;
  if (!a) return;
  for (i = 0; i < n; i++) mpq_clear(a[i]);
  free(a);
}

/* line_bezier_d exactly; P and P2 hold (3p - 1) k entries, K 4p */
static void line_bezier_q(const double *U, int p, int i, int k, mpq_t *P, mpq_t *P2, mpq_t *K, mpq_t al,
                          mpq_t om, mpq_t t) {
  int nk = 2 * p + 2, n = p + 1, j, q, side;
  for (j = 0; j < nk; j++) mpq_set_d(K[j], U[i - p + j]);
  for (side = 0; side < 2; side++) {
    double u = U[i + side];
    int s = 0, kk = -1;
    for (j = 0; j < nk; j++) s += mpq_get_d(K[j]) == u; /* knots are doubles: exact */
    while (s < p) {
      for (j = 0; j < nk - 1; j++) if (mpq_get_d(K[j]) <= u && u < mpq_get_d(K[j + 1])) kk = j;
      for (j = 0; j <= n; j++) {
        if (j <= kk - p) for (q = 0; q < k; q++) mpq_set(P2[j * k + q], P[j * k + q]);
        else if (j >= kk - s + 1) for (q = 0; q < k; q++) mpq_set(P2[j * k + q], P[(j - 1) * k + q]);
        else {
          mpq_set_d(t, u); mpq_sub(al, t, K[j]);
          mpq_sub(om, K[j + p], K[j]);
          mpq_div(al, al, om);
          mpq_set_ui(om, 1, 1); mpq_sub(om, om, al);
          for (q = 0; q < k; q++) {
            mpq_mul(P2[j * k + q], al, P[j * k + q]);
            mpq_mul(t, om, P[(j - 1) * k + q]);
            mpq_add(P2[j * k + q], P2[j * k + q], t);
          }
        }
      }
      for (j = 0; j <= n; j++) for (q = 0; q < k; q++) mpq_swap(P[j * k + q], P2[j * k + q]);
      n++;
      for (j = nk; j > kk + 1; j--) mpq_set(K[j], K[j - 1]);
      mpq_set_d(K[kk + 1], u); nk++; s++;
    }
  }
  int L = -1;
  for (j = 0; j < nk; j++) if (mpq_get_d(K[j]) == U[i]) L = j;
  for (j = 0; j <= p; j++) for (q = 0; q < k; q++) mpq_set(P2[j * k + q], P[(L - p + j) * k + q]);
}

/* the exact Bezier net of a span, tensor order: B ((p+1)^dim k entries) from
 * the given doubles, with the same x0 as the float grid */
static int span_net_q(const grid_t *g, const int *span, mpq_t *B) {
  const hv_patch *p = g->p;
  int m[3] = {1, 1, 1}, d, t, c, ncp = 1, k = g->k;
  for (d = 0; d < g->dim; d++) { m[d] = g->deg[d] + 1; ncp *= m[d]; }
  mpq_t *P = qnew(12 * 4), *P2 = qnew(12 * 4), *K = qnew(18), tmp[3];
  if (!P || !P2 || !K) { qdel(P, 48); qdel(P2, 48); qdel(K, 18); return HV_ENOMEM; }
  for (c = 0; c < 3; c++) mpq_init(tmp[c]);
  for (t = 0; t < ncp; t++) {
    int r = t, ijk[3] = {0, 0, 0};
    size_t o = 0, str = 1;
    for (d = 0; d < 3; d++) { ijk[d] = r % m[d]; r /= m[d]; }
    for (d = 0; d < g->dim; d++) { o += (size_t)(g->sidx[d][span[d]] - g->deg[d] + ijk[d]) * str; str *= (size_t)g->n[d]; }
    for (c = 0; c < p->dim; c++) {
      mpq_ptr h = B[t * k + c];
      mpq_set_d(h, p->xyz[o * p->dim + c]);
      mpq_set_d(tmp[0], g->x0[c]);
      if (p->homogeneous) { mpq_set_d(tmp[1], p->weights[o]); mpq_mul(tmp[0], tmp[0], tmp[1]); mpq_sub(h, h, tmp[0]); }
      else { mpq_sub(h, h, tmp[0]); if (p->weights) { mpq_set_d(tmp[1], p->weights[o]); mpq_mul(h, h, tmp[1]); } }
    }
    if (p->weights) mpq_set_d(B[t * k + p->dim], p->weights[o]);
  }
  for (d = 0; d < g->dim; d++) {
    int str[3] = {1, m[0], m[0] * m[1]}, o1 = (d + 1) % 3, o2 = (d + 2) % 3, a, b, e;
    for (a = 0; a < m[o1]; a++)
      for (b = 0; b < m[o2]; b++) {
        int base = a * str[o1] + b * str[o2];
        for (e = 0; e < m[d]; e++) for (c = 0; c < k; c++) mpq_set(P[e * k + c], B[(base + e * str[d]) * k + c]);
        line_bezier_q(p->knots[d], g->deg[d], g->sidx[d][span[d]], k, P, P2, K, tmp[0], tmp[1], tmp[2]);
        for (e = 0; e < m[d]; e++) for (c = 0; c < k; c++) mpq_set(B[(base + e * str[d]) * k + c], P2[e * k + c]);
      }
  }
  for (c = 0; c < 3; c++) mpq_clear(tmp[c]);
  qdel(P, 48); qdel(P2, 48); qdel(K, 18);
  return 0;
}
#endif

/* ---- spans --------------------------------------------------------------------- */

typedef struct {
  const grid_t *g;
  int span[3];
  const double *B;  /* the span's float net, tensor order */
} span_t;

#ifdef HV_HAVE_GMP
static int span_exact(const hv__netsrc *src, const hv__plan *pl, mpz_t *N, mpz_t *work, size_t nwork,
                      double *fz, int *fze) {
  span_t *sp = (span_t *)src->data;
  int k = pl->k, c, t, ncp = pl->cp.n, rc;
  mpz_t *Q = work, den, tmp;
  mpq_t *B;
  if (nwork < (size_t)ncp * 4) return HV_EINVAL;
  if (!(B = qnew((size_t)ncp * k))) return HV_ENOMEM;
  if ((rc = span_net_q(sp->g, sp->span, B))) { qdel(B, (size_t)ncp * k); return rc; }
  mpz_init(den); mpz_init(tmp);
  mpz_t prod; mpz_init_set(prod, pl->lcm);
  for (c = 0; c < k; c++) {
    /* a positive common denominator of the component: lcm of the denominators */
    mpz_set_ui(den, 1);
    for (t = 0; t < ncp; t++) mpz_lcm(den, den, mpq_denref(B[t * k + c]));
    for (t = 0; t < ncp; t++) {
      mpq_srcptr v = B[t * k + c];
      mpz_divexact(tmp, den, mpq_denref(v));
      mpz_mul(Q[(size_t)pl->cp_of_row[t] * k + c], tmp, mpq_numref(v));
    }
    mpz_mul(prod, prod, den);
  }
  qdel(B, (size_t)ncp * k);
  hv__net_z(pl, Q, N, work + (size_t)ncp * 4);
  /* J_true = N' dscale / (L prod den): one truncation (u) and one division (u) */
  long e;
  double m = mpz_get_d_2exp(&e, prod);
  *fz = pl->dscale / m; /* m in [1/2, 1): a normal double */
  *fze = (int)-e;
  mpz_clear(den); mpz_clear(tmp); mpz_clear(prod);
  return 0;
}
#endif

/* physical point of span reference coordinates ref (rounded evaluation) */
static void net_point(const grid_t *g, const double *B, const double *ref, double *xyz) {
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
    for (c = 0; c < g->k; c++) num[c] += b * B[(size_t)t * g->k + c];
  }
  for (c = 0; c < 3; c++)
    xyz[c] = c < g->dim ? g->x0[c] + (g->k > g->dim ? num[c] / num[g->dim] : num[c]) : 0;
}

static void span_point_xyz(const hv__netsrc *src, const double *ref, double *xyz) {
  const span_t *sp = (const span_t *)src->data;
  net_point(sp->g, sp->B, ref, xyz);
}

int hv_certify_patch(hv_workspace *ws, const hv_patch *p, const hv_options *opt,
                     hv_result *res, int *worst) {
  grid_t g;
  hv__plan *pl = NULL;
  int rc, nspan[3], d, i, c, s0, s1, s2;
  size_t total;
  double *Q = NULL, B[125 * 4];
  if (!ws || !res) return HV_EINVAL;
  if ((rc = hv_patch_spans(p, nspan, &total))) return rc;
  if ((rc = grid_build(p, &g))) { grid_free(&g); return rc; }
  int deg[3] = {p->degree[0], p->degree[1], p->dim == 3 ? p->degree[2] : 1};
  if ((rc = hv__plan_new_box(ws->ctx, p->dim, deg, p->weights != NULL, &pl))) { grid_free(&g); return rc; }
  size_t nw = hv__jacobian_work(pl) + (size_t)pl->jsp.n + (size_t)pl->cp.n * 4;
  Q = malloc(sizeof(double) * nw);
  if (!Q) { rc = HV_ENOMEM; goto done; }
  double *N = Q + (size_t)pl->cp.n * 4, *work = N + pl->jsp.n;
  if (worst) *worst = HV_VALID;
  for (s2 = 0; s2 < nspan[2]; s2++)
    for (s1 = 0; s1 < nspan[1]; s1++)
      for (s0 = 0; s0 < nspan[0]; s0++) {
        span_t sp = {&g, {s0, s1, s2}, B};
        hv__netsrc src;
        hv_result *r = &res[s0 + nspan[0] * (s1 + nspan[1] * s2)];
        int k = g.k, shift = 0, sc[4] = {0, 0, 0, 0};
        double delta[4], E[4], err, scale, m[4] = {0, 0, 0, 0};
        memset(&src, 0, sizeof src);
#ifdef HV_HAVE_GMP
        src.exact_net = span_exact;
#endif
        src.point = span_point_xyz; src.data = &sp;
        span_net_d(&g, sp.span, B, E);
        for (i = 0; i < pl->cp.n; i++)
          for (c = 0; c < k; c++) {
            double v = B[(size_t)i * k + c];
            Q[(size_t)pl->cp_of_row[i] * k + c] = v;
            if (fabs(v) > m[c]) m[c] = fabs(v);
          }
        /* powers of two only for extreme ranges (exact), as for elements */
        for (c = 0; c < k; c++) {
          if (m[c] > 0 && (m[c] < 0x1p-60 || m[c] > 0x1p60)) { int e; frexp(m[c], &e); sc[c] = 1 - e; }
          shift += sc[c];
          delta[c] = ldexp(E[c], sc[c]);
        }
        int any = 0;
        for (c = 0; c < k; c++) any |= sc[c] != 0;
        if (any) /* (the total shift can be 0 while some component is scaled) */
          for (i = 0; i < pl->cp.n * k; i++) Q[i] = ldexp(Q[i], sc[i % k]);
        hv__net_d(pl, Q, delta, N, &err, work);
        scale = pl->dscale; /* times 2^-shift, kept apart */
        if ((rc = hv__certify_net(ws, pl, 0, NULL, NULL, &src, opt, N, err, scale, -shift, NULL, r))) goto done;
        if (r->verdict == HV_INVALID) /* span reference -> patch parameters */
          for (d = 0; d < p->dim; d++) {
            double a = g.sval[d][sp.span[d]], b = g.sval[d][sp.span[d] + 1];
            /* rounded (the exact witness is the dyadic point of the span's
             * reference box), and kept inside the span: a + (b - a) t can
             * round past b (fuzzing found 0.9 + 1 ulp for t = 1) */
            r->witness_ref[d] = fmin(fmax(a + (b - a) * r->witness_ref[d], a), b);
          }
        if (worst && (r->verdict == HV_INVALID || (r->verdict == HV_UNDECIDED && *worst == HV_VALID)))
          *worst = r->verdict;
      }
done:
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
  double ref[3] = {0, 0, 0}, B[125 * 4], E[4];
  if (!uvw || !xyz) return HV_EINVAL;
  if ((rc = hv_patch_check(p, NULL, 0))) return rc;
  if ((rc = grid_build(p, &g))) { grid_free(&g); return rc; }
  for (d = 0; d < p->dim; d++) {
    const double *v = g.sval[d];
    int ns = g.nspan[d], s = 0;
    while (s + 1 < ns && uvw[d] >= v[s + 1]) s++;
    span[d] = s;
    ref[d] = (uvw[d] - v[s]) / (v[s + 1] - v[s]);
  }
  span_net_d(&g, span, B, E);
  net_point(&g, B, ref, xyz);
  grid_free(&g);
  return 0;
}

/* The extracted (homogeneous) Bezier net of span (s0, s1[, s2]): Q in tensor
 * order, direction 0 fastest, k = dim (+1 with weights) doubles per point, the
 * translation by x0 undone.  For tests. */
int hv__patch_span_net(const hv_patch *p, const int *span, double *Q) {
  grid_t g;
  int rc, t, c, d, ncp = 1;
  double E[4];
  if (!span || !Q) return HV_EINVAL;
  if ((rc = hv_patch_check(p, NULL, 0))) return rc;
  if ((rc = grid_build(p, &g))) { grid_free(&g); return rc; }
  int sp[3] = {span[0], span[1], p->dim == 3 ? span[2] : 0};
  for (d = 0; d < p->dim; d++) {
    if (sp[d] < 0 || sp[d] >= g.nspan[d]) { grid_free(&g); return HV_EINVAL; }
    ncp *= g.deg[d] + 1;
  }
  span_net_d(&g, sp, Q, E);
  for (t = 0; t < ncp; t++) {
    double w = g.k > p->dim ? Q[t * g.k + p->dim] : 1;
    for (c = 0; c < p->dim; c++) Q[t * g.k + c] += w * g.x0[c];
  }
  grid_free(&g);
  return 0;
}

/* Every non-empty span's rational Bezier net, for the writers (hv_write_vtu_patches,
 * hv_patches_mesh): span (s0, s1, s2) at s0 + nspan[0] (s1 + nspan[1] s2) as in
 * hv_certify_patch's results, each with its (p0 + 1)(p1 + 1)(p2 + 1) points in
 * tensor order (direction 0 fastest), 4 doubles a point: x, y, z (0 for a
 * planar patch) and the weight (1 for a B-spline).  Rounded: a picture of the
 * patch; what is certified is the extraction with its error bound (exactly
 * when needed).
 * [out] out  hv_patch_spans() total * points per span * 4 doubles */
int hv__patch_nets(const hv_patch *p, double *out) {
  grid_t g;
  int rc, s0, s1, s2, t, c, d, ncp = 1, nspan[3];
  double B[125 * 4], E[4];
  size_t total;
  if (!out) return HV_EINVAL;
  if ((rc = hv_patch_spans(p, nspan, &total))) return rc;
  if ((rc = grid_build(p, &g))) { grid_free(&g); return rc; }
  for (d = 0; d < p->dim; d++) ncp *= g.deg[d] + 1;
  for (s2 = 0; s2 < nspan[2]; s2++)
    for (s1 = 0; s1 < nspan[1]; s1++)
      for (s0 = 0; s0 < nspan[0]; s0++) {
        int sp[3] = {s0, s1, s2};
        double *o = out + (size_t)(s0 + nspan[0] * (s1 + nspan[1] * s2)) * (size_t)ncp * 4;
        span_net_d(&g, sp, B, E);
        for (t = 0; t < ncp; t++) {
          const double *b = B + (size_t)t * g.k;
          double w = g.k > p->dim ? b[p->dim] : 1;
          for (c = 0; c < 3; c++) o[4 * t + c] = c < p->dim ? b[c] / w + g.x0[c] : 0;
          o[4 * t + 3] = w;
        }
      }
  grid_free(&g);
  return 0;
}
