/* The decision procedure (DESIGN 2): sufficient test, then best-first
 * de Casteljau subdivision, in double with proved error bounds, escalating to
 * exact GMP integers only when a sign cannot be decided in double. */
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <float.h>
#include <fenv.h>
#include "internal.h"

/* Every error bound of the float path assumes IEEE double arithmetic rounded
 * to nearest, each operation rounded once: no extended intermediate precision
 * (FLT_EVAL_METHOD 0: x87 code would double-round), no value-changing
 * optimisations (-ffast-math reassociates and flushes subnormals), no fused
 * multiply-add (-ffp-contract=off in the Makefile).  The rounding mode is
 * checked at run time (hv__fpenv_check), the rest here. */
#if defined(FLT_EVAL_METHOD) && FLT_EVAL_METHOD != 0
#error "hovalid needs FLT_EVAL_METHOD == 0 (SSE2 doubles, not x87): build with -msse2 -mfpmath=sse"
#endif
#if defined(__FAST_MATH__)
#error "hovalid must not be built with -ffast-math: its error bounds assume IEEE arithmetic"
#endif

/* Round-to-nearest, and no fused multiply-add in this build: with a = 1 + 2^-30,
 * b = 1 - 2^-30, a b = 1 - 2^-60 rounds to 1, so a b - 1 is 0 when the product
 * is rounded and -2^-60 when it is fused (volatile: not folded at compile
 * time).  A build with -ffp-contract=fast on an FMA target fails here.
 * Subnormals kept: a program linked with -ffast-math or -Ofast (the library
 * may be) sets flush-to-zero and denormals-are-zero at start-up (crtfastmath),
 * and the bounds' underflow terms (2^-1075 per operation, jacobian.c's
 * HV__TINY, the 2^-1000 of the splits) assume gradual underflow: 2^-1022 / 2
 * is 0 under flush-to-zero, and 2^-1074 * 2 is 0 when subnormal inputs are
 * read as zero. */
int hv__fpenv_check(void) {
  volatile double a = 1 + 0x1p-30, b = 1 - 0x1p-30, m = 0x1p-1022, d = 0x1p-1074, h = 0.5, two = 2;
  volatile double hm = m * h, dd = d * two; /* volatile factors: not folded, not rewritten */
  double p = a * b - 1, x = hm, y = dd;
  uint64_t bx, by;
  /* compared as bits: a comparison reads subnormal operands as zero under
   * denormals-are-zero too */
  memcpy(&bx, &x, 8); memcpy(&by, &y, 8);
  int sub = bx == UINT64_C(0x0008000000000000) && by == 2; /* 2^-1023 and 2^-1073 */
  return fegetround() == FE_TONEAREST && p == 0 && sub ? 0 : HV_EFPENV;
}

#define U 0x1p-53
#define ZTMP (HV__MAXDEG * 4 + 4) /* mpz scratch of split_z, at the start of zbuf */

typedef struct {
  double lower;                   /* proved lower bound of the net (for ordering) */
  double amax;                    /* float: max |coefficient| of the net */
  double jlo;                     /* exact: a proved lower bound of J on the piece (units of J) */
  double err;                     /* float: bound on |coef - exact| */
  int shift;                      /* exact: coefficients are 2^shift times the net */
  int depth;
  double cmin;                    /* float: the least computed coefficient (choose_split_near) */
  double vtx[HV__MAXF][4][3];     /* per factor: vertices of the sub-domain */
} node_t;

/* min of x[0], x[s], ..., x[(n-1) s], n >= 1: four independent chains (min is
 * exact, so the order does not matter; one chain is latency-bound).  A
 * comparison with NaN is false, so a plain min would skip a NaN coefficient
 * and could prove a net valid on the others: with z = sum of the x, z - z is 0
 * when z is finite and NaN when a coefficient is NaN or infinite (or the sum
 * overflows: then the net is just not proved), and the result m + (z - z) (= m
 * exactly when it is 0) is then NaN, which no test takes for > 0. */
static double min_d(const double *restrict x, int n, int s) {
  double m0 = x[0], m1 = x[0], m2 = x[0], m3 = x[0], z = 0;
  int i;
  if (n < 12) { /* short nets: one chain is as fast */
    for (i = 0; i < n; i++) { m0 = x[i * s] < m0 ? x[i * s] : m0; z += x[i * s]; }
    return m0 + (z - z);
  }
  for (i = 0; i + 4 <= n; i += 4) {
    m0 = x[i * s] < m0 ? x[i * s] : m0;
    m1 = x[(i + 1) * s] < m1 ? x[(i + 1) * s] : m1;
    m2 = x[(i + 2) * s] < m2 ? x[(i + 2) * s] : m2;
    m3 = x[(i + 3) * s] < m3 ? x[(i + 3) * s] : m3;
    z += x[i * s] + x[(i + 1) * s] + x[(i + 2) * s] + x[(i + 3) * s];
  }
  for (; i < n; i++) { m0 = x[i * s] < m0 ? x[i * s] : m0; z += x[i * s]; }
  m0 = m1 < m0 ? m1 : m0;
  m2 = m3 < m2 ? m3 : m2;
  return (m2 < m0 ? m2 : m0) + (z - z);
}

/* ---- workspace ------------------------------------------------------------ */

int hv_workspace_new(const hv_context *ctx, hv_workspace **out) {
  if (!out) return HV_EINVAL;
  *out = NULL;
  if (!ctx) return HV_EINVAL;
  hv_workspace *ws = calloc(1, sizeof *ws);
  if (!ws) return HV_ENOMEM;
  ws->ctx = ctx;
  *out = ws;
  return 0;
}

const hv_context *hv_workspace_context(const hv_workspace *ws) { return ws ? ws->ctx : NULL; }

void hv_workspace_free(hv_workspace *ws) {
  if (!ws) return;
  free(ws->buf); free(ws->pool); free(ws->nodes); free(ws->heap); free(ws->freel);
#ifdef HV_HAVE_GMP
  size_t i;
  for (i = 0; i < ws->nzbuf; i++) mpz_clear(ws->zbuf[i]);
  for (i = 0; i < ws->nzpool; i++) mpz_clear(ws->zpool[i]);
  free(ws->zbuf); free(ws->zpool);
#endif
  free(ws);
}

static int grow_buf(hv_workspace *ws, size_t n) {
  if (ws->nbuf >= n) return 0;
  double *b = realloc(ws->buf, sizeof(double) * n);
  if (!b) return HV_ENOMEM;
  ws->buf = b; ws->nbuf = n;
  return 0;
}

/* Room for slot index < ncap with nets of nj doubles (float) or mpz (exact). */
static int grow_slots(hv_workspace *ws, size_t ncap, size_t nj, int exact) {
  if (ws->ncap < ncap) {
    size_t c = ws->ncap ? ws->ncap : 16;
    while (c < ncap) c *= 2;
    void *nd = realloc(ws->nodes, sizeof(node_t) * c);
    if (!nd) return HV_ENOMEM;
    ws->nodes = nd;
    int *h = realloc(ws->heap, sizeof(int) * c), *f;
    if (!h) return HV_ENOMEM;
    ws->heap = h;
    f = realloc(ws->freel, sizeof(int) * c);
    if (!f) return HV_ENOMEM;
    ws->freel = f;
    ws->ncap = c;
  }
  if (!exact) {
    if (ws->npool < ws->ncap * nj) {
      double *p = realloc(ws->pool, sizeof(double) * ws->ncap * nj);
      if (!p) return HV_ENOMEM;
      ws->pool = p; ws->npool = ws->ncap * nj;
    }
  }
#ifdef HV_HAVE_GMP
  else if (ws->nzpool < ws->ncap * nj) {
    size_t want = ws->ncap * nj, i;
    mpz_t *p = realloc(ws->zpool, sizeof(mpz_t) * want);
    if (!p) return HV_ENOMEM;
    for (i = ws->nzpool; i < want; i++) mpz_init(p[i]);
    ws->zpool = p; ws->nzpool = want;
  }
#endif
  return 0;
}

/* ---- heap of slots keyed by lower ------------------------------------------ */

typedef struct { int *h; int n; node_t *nd; } heap_t;

static void heap_push(heap_t *hp, int s) {
  int i = hp->n++;
  while (i > 0) {
    int p = (i - 1) / 2;
    if (hp->nd[hp->h[p]].lower <= hp->nd[s].lower) break;
    hp->h[i] = hp->h[p]; i = p;
  }
  hp->h[i] = s;
}

static int heap_pop(heap_t *hp) {
  int top = hp->h[0], last = hp->h[--hp->n], i = 0;
  while (1) {
    int c = 2 * i + 1;
    if (c >= hp->n) break;
    if (c + 1 < hp->n && hp->nd[hp->h[c + 1]].lower < hp->nd[hp->h[c]].lower) c++;
    if (hp->nd[hp->h[c]].lower >= hp->nd[last].lower) break;
    hp->h[i] = hp->h[c]; i = c;
  }
  if (hp->n > 0) hp->h[i] = last;
  return top;
}

/* ---- geometry ---------------------------------------------------------------- */

static void root_geometry(const hv__plan *pl, node_t *nd) {
  int f, v, c;
  if (pl->jsp.nf == 1) { /* a simplex (or segment): its vertices 0, e_1, ..., e_m */
    static const double V[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    memcpy(nd->vtx[0], V, sizeof V);
    return;
  }
  memset(nd->vtx, 0, sizeof nd->vtx[0] * (size_t)pl->jsp.nf); /* the factors in use */
  for (f = 0; f < pl->jsp.nf; f++)
    for (v = 1; v <= pl->jsp.fdim[f]; v++)
      for (c = 0; c < pl->jsp.fdim[f]; c++) nd->vtx[f][v][c] = (c == v - 1);
}

/* the longest parametric edge of the sub-domain (ties: first); *len2 its
 * squared length */
static int choose_split(const hv__plan *pl, const node_t *nd, double *len2) {
  int s, best = 0, c;
  double bl = -1;
  if (pl->jsp.nf == 1 && pl->jsp.fdim[0] == 3) {
    /* tetrahedra: the same sums in the same order, the edges in the plan's
     * order (a < b, lexicographic), without the tables */
    const double (*V)[3] = nd->vtx[0];
    int a, b2;
    for (a = 0, s = 0; a < 4; a++)
      for (b2 = a + 1; b2 < 4; b2++, s++) {
        double d0 = V[a][0] - V[b2][0], d1 = V[a][1] - V[b2][1], d2 = V[a][2] - V[b2][2];
        double len = d0 * d0 + d1 * d1 + d2 * d2;
        if (len > bl) { bl = len; best = s; }
      }
    *len2 = bl;
    return best;
  }
  for (s = 0; s < pl->nsplit; s++) {
    const hv__lines *l = &pl->split[s];
    double len = 0;
    for (c = 0; c < pl->jsp.fdim[l->f]; c++) {
      double d = nd->vtx[l->f][l->vi][c] - nd->vtx[l->f][l->vj][c];
      len += d * d;
    }
    if (len > bl) { bl = len; best = s; }
  }
  *len2 = bl;
  return best;
}

/* The float loop's split of a simplex piece: among its edges at least 0.55
 * times as long as the longest (squared lengths), the one nearest the piece's
 * least coefficient c_alpha -- the largest alpha_a + alpha_b, the domain point
 * alpha / d lying nearest edge (a, b) -- ties to the longer edge, then to the
 * first; the longest edge (choose_split) when that coefficient is not found
 * (NaN).  *len2 is the longest edge's squared length either way (can_split's
 * measure of size).  0.55 > 1/2, the squared ratio of the reference
 * simplex's short edges (1) to its long ones (sqrt 2): a short one is never
 * taken while a long one is there.  Measured (the same verdicts, any split is sound): on 1.9e5
 * invalid-heavy P3 tets (tools/bench.py's p3tet_bad) the valid elements that
 * need subdivision took 11 % fewer sub-domains with ties only (ratio 1) and
 * 18 % fewer with 0.55; 0.49 admits the short edges and left 119 elements
 * undecided.  The exact loop keeps choose_split (geometry only). */
static int choose_split_near(const hv__plan *pl, const hv_context *ctx, const node_t *nd, const double *c,
                             int nj, double *len2) {
  int t, s, best = 0, bs = -1, k, m = pl->jsp.fdim[0];
  double len[6], bl = -1, lim, cm = nd->cmin;
  const unsigned char *al;
  if (pl->nsplit > 6) return choose_split(pl, nd, len2); /* (not a triangle or tetrahedron) */
  for (s = 0; s < pl->nsplit; s++) { /* the edges of a triangle or tetrahedron */
    const hv__lines *l = &pl->split[s];
    len[s] = 0;
    for (k = 0; k < m; k++) {
      double d = nd->vtx[0][l->vi][k] - nd->vtx[0][l->vj][k];
      len[s] += d * d;
    }
    if (len[s] > bl) { bl = len[s]; best = s; }
  }
  *len2 = bl;
  /* the first least coefficient, four at a time (no branch a coefficient) */
  for (t = 0; t + 4 <= nj && !((c[t] == cm) | (c[t + 1] == cm) | (c[t + 2] == cm) | (c[t + 3] == cm)); t += 4)
    continue;
  for (; t < nj && !(c[t] == cm); t++) continue;
  if (t == nj) return best;
  al = ctx->simp[m][pl->jsp.fdeg[0]].alpha + 4 * t;
  lim = 0.55 * bl;
  bl = -1;
  for (s = 0; s < pl->nsplit; s++) {
    int sc = al[pl->split[s].vi] + al[pl->split[s].vj];
    if (len[s] >= lim && (sc > bs || (sc == bs && len[s] > bl))) { bs = sc; bl = len[s]; best = s; }
  }
  return best;
}

/* Whether a sub-domain may be split: its longest edge (squared: len2) is
 * still above 2^-max_depth times the reference element's (squared: root2),
 * i.e. fewer than max_depth halvings of the diameter (a box halves it every
 * n splits, a simplex within a bounded number of longest-edge bisections), and
 * the midpoint of the edge to split is an exact double in every coordinate
 * (TwoSum: a + b is exact iff its error term is 0; then * 0.5 is exact unless
 * it underflows, checked by doubling back).  Vertices, and so witnesses, stay
 * exact dyadic rationals. */
static int can_split(const hv__plan *pl, const node_t *nd, int s, double len2, double lim2) {
  const hv__lines *sp = &pl->split[s];
  int c;
  /* lim2 = root2 2^(-2 max_depth): exact (root2 is 1 or 2) unless it underflows
   * to 0, and then len2 > 0 = lim2 as len2 2^(2 max_depth) > root2 */
  if (len2 <= lim2) return 0;
  for (c = 0; c < pl->jsp.fdim[sp->f]; c++) {
    double a = nd->vtx[sp->f][sp->vi][c], b = nd->vtx[sp->f][sp->vj][c];
    double t = a + b, bv = t - a, e = (a - (t - bv)) + (b - bv), m = t * 0.5;
    if (e != 0 || m * 2 != t) return 0;
  }
  return 1;
}

/* squared longest edge of the reference element: sqrt 2 for the simplex
 * factors' edge (e_1, e_2) when a factor has dimension >= 2, else 1 */
static double root_len2(const hv__plan *pl) {
  int f;
  for (f = 0; f < pl->jsp.nf; f++) if (pl->jsp.fdim[f] >= 2) return 2;
  return 1;
}

static void child_geometry(const hv__plan *pl, const node_t *par, int s, node_t *l, node_t *r) {
  const hv__lines *sp = &pl->split[s];
  int c;
  memcpy(l->vtx, par->vtx, sizeof par->vtx[0] * (size_t)pl->jsp.nf); /* the factors in use */
  memcpy(r->vtx, par->vtx, sizeof par->vtx[0] * (size_t)pl->jsp.nf);
  for (c = 0; c < pl->jsp.fdim[sp->f]; c++) {
    double m = (par->vtx[sp->f][sp->vi][c] + par->vtx[sp->f][sp->vj][c]) * 0.5; /* dyadic: exact */
    l->vtx[sp->f][sp->vj][c] = m;
    r->vtx[sp->f][sp->vi][c] = m;
  }
  l->depth = r->depth = par->depth + 1;
}

/* reference coordinates of corner ci of a sub-domain */
static void corner_point(const hv__plan *pl, const node_t *nd, int ci, double xi[3]) {
  int f, c, d = 0;
  for (f = 0; f < pl->jsp.nf; f++) {
    int v = pl->corner_vtx[ci * pl->jsp.nf + f];
    for (c = 0; c < pl->jsp.fdim[f]; c++) xi[d++] = nd->vtx[f][v][c];
  }
  for (; d < 3; d++) xi[d] = 0;
}

/* the rank of the quarter point q[1..m] / 4 (q[0] = 4 - sum) among the points
 * of sq = ctx->simp[m][4] (base-5 key, coordinate 1 least significant); -1
 * when it is not a point of the simplex */
static int quarter_rank(const hv__simplex *sq, const int *q, int m) {
  int key = 0, k;
  for (k = m; k >= 1; k--) key = key * 5 + q[k];
  return sq->rank[key];
}

/* the barycentric coordinates lam of the reference point xi, factor by factor */
static void bary(const hv__plan *pl, const double xi[3], double lam[HV__MAXF][4]) {
  int f, c, d = 0;
  for (f = 0; f < pl->cp.nf; f++) {
    double s = 0;
    for (c = 1; c <= pl->cp.fdim[f]; c++) { lam[f][c] = xi[d++]; s += lam[f][c]; }
    lam[f][0] = 1 - s;
  }
}

/* At a vertex of the reference element (every barycentric coordinate 0 or 1;
 * most witnesses are there) x is the vertex's node: Lagrange, Bezier and
 * rational Bezier maps all interpolate their vertices.  The input point at
 * the vertex xi (the plan's table: the first one there), or -1 when xi is not
 * a vertex or no input point is there. */
static int vertex_node(const hv__plan *pl, const double xi[3]) {
  double lam[HV__MAXF][4] = {{0}};
  int vertex = 1, key = 0, f, c;
  bary(pl, xi, lam);
  for (f = pl->cp.nf - 1; f >= 0; f--) {
    int vf = 0;
    for (c = 0; c <= pl->cp.fdim[f]; c++) {
      vertex &= lam[f][c] == 0 || lam[f][c] == 1;
      if (lam[f][c] == 1) vf = c;
    }
    key = key * 4 + vf;
  }
  return vertex ? pl->vtx_node[key] : -1;
}

/* x(xi) from the nodes, for reporting the physical witness (rounded) */
static void physical_point(const hv_workspace *ws, const hv__plan *pl, int lagrange,
                           const double *xyz, const double *w, const double xi[3], double out[3]) {
  const hv_context *ctx = ws->ctx;
  int n = pl->n, nn = pl->nnodes, i, j, c, f;
  double lam[HV__MAXF][4] = {{0}}, num[3] = {0, 0, 0}, den = 0;
  if ((i = vertex_node(pl, xi)) >= 0) {
    for (c = 0; c < 3; c++) out[c] = c < n ? xyz[i * n + c] : 0;
    return;
  }
  bary(pl, xi, lam);
  if (lagrange && !w && pl->wit_tab) { /* a quarter point of the element: the table */
    int pt = 0, quarter = 1;
    for (f = 0; f < pl->cp.nf && quarter; f++) {
      const hv__simplex *sq = &ctx->simp[pl->cp.fdim[f]][4];
      int q[4] = {0, 0, 0, 0}, k, r;
      for (k = 1; k <= pl->cp.fdim[f]; k++) {
        double x4 = lam[f][k] * 4;
        quarter &= x4 == (int)x4 && x4 >= 0 && x4 <= 4;
        q[k] = quarter ? (int)x4 : 0;
      }
      if (quarter && (r = quarter_rank(sq, q, pl->cp.fdim[f])) >= 0) pt = pt * sq->n + r;
      else quarter = 0; /* not a quarter point of the simplex */
    }
    if (quarter) {
      const double *T = pl->wit_tab + (size_t)pt * nn;
      double o[3] = {0, 0, 0};
      for (i = 0; i < nn; i++)
        for (c = 0; c < n; c++) o[c] += T[i] * xyz[i * n + c];
      for (c = 0; c < 3; c++) out[c] = c < n ? o[c] : 0;
      return;
    }
  }
  for (i = 0; i < pl->ncp; i++) { /* sum of the control points' Bernstein terms */
    double P[3] = {0, 0, 0};
    /* Bernstein value of control point i, first: a term with b = 0 (every
     * control point off the face of an edge or face witness) adds +-0 to num
     * and den, which started at +0 and so never hold -0: skipping it changes
     * no bit (P is finite: an element with a witness has finite nodes, and
     * weights are finite), and saves its control point's conversion */
    int a[HV__MAXF][4];
    double b;
    hv__space_alpha(ctx, &pl->cp, pl->cp_of_row[i], a);
    b = hv__space_multinom(ctx, &pl->cp, pl->cp_of_row[i]);
    for (f = 0; f < pl->cp.nf; f++)
      for (c = 0; c <= pl->cp.fdim[f]; c++) b *= hv__ipow(lam[f][c], a[f][c]);
    if (b == 0) continue;
    if (lagrange) {
      for (j = pl->gt->conv_ptr[i]; j < pl->gt->conv_ptr[i + 1]; j++)
        for (c = 0; c < n; c++) P[c] += pl->gt->conv_val[j] * xyz[pl->gt->conv_col[j] * n + c];
      for (c = 0; c < n; c++) P[c] /= pl->gt->conv_den;
    } else {
      for (c = 0; c < n; c++) P[c] = xyz[i * n + c];
    }
    double wi = w ? w[i] : 1;
    for (c = 0; c < n; c++) num[c] += b * wi * P[c];
    den += b * wi;
  }
  for (c = 0; c < 3; c++) out[c] = c < n ? num[c] / den : 0;
}

/* A value <= a * f * 2^fe, where f > 0 is known within a relative 5u (f^ =
 * f (1 + t), |t| <= 5u) and the power of two is exact.  With a = am 2^ea and
 * f = fm 2^ef exactly (frexp, am and fm in [1/2, 1)), r = fl(fl(am fm)
 * (1 - 8u)) <= am fm (1 + 5u)(1 + u)^2 (1 - 8u) < am fm for a > 0: the margin
 * 8u covers f's error and both roundings (1 - 8u is exact), the product stays
 * normal, and the power of two 2^(ea + ef + fe) is exact while the result is
 * normal; symmetrically for a < 0 with 1 + 8u.  Outside the normal range a safe
 * value replaces it: above DBL_MAX, DBL_MAX when a >= 0 (below the true value)
 * and -inf when a < 0; below 2^-1000, 0 when a >= 0 (the product is >= 0) and
 * -2^-999 when a < 0 (|a f| < 2^-1000 (1 + 9u)).  Bounds of elements of any
 * size so stay meaningful wherever J is a double. */
static double mul_down(double a, double f, int fe) {
  int ea, ef;
  /* The common case, the same double without frexp / ldexp: when fe = 0 and
   * r = fl(fl(a f) (1 -+ 8u)) is within [2^-1000, DBL_MAX], fl(a f) and r are
   * normal, so they are the products of the mantissas below scaled by the
   * exact power of two 2^(ea + ef) (rounding commutes with it), and the checks
   * below pass on the same value.  (f > 0 finite and a finite nonzero are
   * implied: a NaN, infinite or zero a or f gives a NaN, infinite or zero r,
   * or a negative f a value of the wrong sign, which the slow path handles.) */
  if (fe == 0 && f > 0 && f <= DBL_MAX) {
    double r = a > 0 ? a * f * (1 - 8 * U) : a * f * (1 + 8 * U);
    if (fabs(r) >= 0x1p-1000 && fabs(r) <= DBL_MAX) return r;
  }
  if (a != a || a == -INFINITY || a == INFINITY) return a;
  if (!(f > 0 && f <= DBL_MAX)) return a >= 0 ? 0 : -INFINITY; /* nothing finer is claimed */
  if (a == 0) return 0;
  double am = frexp(a, &ea), fm = frexp(f, &ef);
  double r = a > 0 ? am * fm * (1 - 8 * U) : am * fm * (1 + 8 * U);
  long E = (long)ea + ef + fe;
  r = ldexp(r, (int)(E < -4000 ? -4000 : E > 4000 ? 4000 : E));
  if (!(fabs(r) <= DBL_MAX)) return a > 0 ? DBL_MAX : -INFINITY;  /* overflow */
  if (!(fabs(r) >= 0x1p-1000)) return a > 0 ? 0 : -0x1p-999;
  return r;
}
static double mul_up(double a, double f, int fe) { return -mul_down(-a, f, fe); }

/* ---- the loops ------------------------------------------------------------------ */

enum { LOOP_VALID, LOOP_INVALID, LOOP_UNDECIDED, LOOP_ESCALATE };

typedef struct {
  const hv__plan *pl;
  hv_workspace *ws;
  const hv_options *opt;
  int nj;
  /* out */
  double lower, upper;  /* in units of the net (float loop), of J (exact loop) */
  double fz;            /* exact loop: J_true = N' 2^-shift fz 2^fze */
  int fze;
  double witness[3];
  int count, inexact;
  int stuck;          /* sub-domains dropped undecided: too small to split (depth) */
  double stuck_lower; /* the least lower bound among them */
  int out_of_budget;  /* ended undecided because the budget ran out */
  int pos;            /* a corner with J > 0 proved was seen */
  int strict;         /* the witness has J < 0 proved (not just <= 0) */
  int strict_only;    /* in: only J < 0 is a witness (the classification's loop on -J
                         looks for a point where J > 0: a zero of J is not one) */
} loop_t;

/* min and max |.| of a net; NaN (never > 0) when a coefficient is not finite
 * (see min_d) */
static double net_min(const double *restrict c, int n, double *amax) {
  /* two independent chains of each (min and max are exact: any order gives
   * the same values; the sum only tests finiteness), branch-free */
  double m0 = INFINITY, m1 = INFINITY, a0 = 0, a1 = 0, z0 = 0, z1 = 0;
  int i;
  for (i = 0; i + 2 <= n; i += 2) {
    double x = c[i], y = c[i + 1], ax = fabs(x), ay = fabs(y);
    /* accumulator first: one minsd / maxsd each, no register copies */
    m0 = m0 < x ? m0 : x; m1 = m1 < y ? m1 : y;
    a0 = a0 > ax ? a0 : ax; a1 = a1 > ay ? a1 : ay;
    z0 += x; z1 += y;
  }
  if (i < n) { double x = c[i]; m0 = x < m0 ? x : m0; a0 = fabs(x) > a0 ? fabs(x) : a0; z0 += x; }
  *amax = a1 > a0 ? a1 : a0;
  double z = z0 + z1;
  return (m1 < m0 ? m1 : m0) + (z - z);
}

/* J at one point of the reference element, from the float net c of the whole
 * element (true coefficients within err), proved <= 0 or not.  The point: per
 * factor, the barycentric coordinates of the domain point alpha/d of the least
 * coefficient rounded to quarters (their sum kept at 1): dyadic, so the
 * witness is exact.  The basis values there come from the plan's probe
 * tables: B_t = prod_f tab_f, each table entry within d_f + m_f + 2 roundings
 * of multinom prod (q/4)^a, the product over factors nf - 1 more, so
 * |B^_t - B_t| <= gamma_mB B_t with mB = sum_f (d_f + m_f + 2) + nf; the
 * products B c and the recursive sum of nj terms add nj + 1, so with
 * K = mB + nj + 2, |v^ - sum_t B_t c^_t| <= gamma_K sum |B^_t c^_t| (1 + 2
 * gamma_K), bounded through S^, that sum computed (itself within gamma_nj);
 * and |sum_t B_t c^_t - J| <= err sum_t B_t = err (the B_t are >= 0 and sum
 * to 1).  Underflow: each of the < 2^13 operations errs by at most 2^-1074
 * absolutely, covered by 2^-1000.  Returns 1, with L->witness and
 * L->strict, when v^ + bound <= 0. */
static int probe(loop_t *L, const node_t *nd, const double *c, double err, double cmin) {
  const hv__plan *pl = L->pl;
  const hv_context *ctx = L->ws->ctx;
  const hv__space *sp = &pl->jsp;
  static const double one = 1;
  const double *T[3] = {&one, &one, &one};
  int t, f, k, w, tmin = 0, d = 0, n[3] = {1, 1, 1}, st[3] = {0, 0, 0}, mB = sp->nf;
  double xi[3] = {0, 0, 0};
  int a[HV__MAXF][4];
  /* the first least coefficient: the first equal to the known minimum cmin
   * (NaN when a coefficient is not finite: then the plain scan, which skips NaN) */
  if (cmin == cmin) while (tmin < L->nj && !(c[tmin] == cmin)) tmin++;
  if (!(cmin == cmin) || tmin == L->nj)
    for (tmin = 0, t = 1; t < L->nj; t++) if (c[t] < c[tmin]) tmin = t;
  hv__space_alpha(ctx, sp, tmin, a);
  for (f = 0; f < sp->nf; f++) {
    const hv__simplex *sq = &ctx->simp[sp->fdim[f]][4];
    int m = sp->fdim[f], deg = sp->fdeg[f], s = 0, big = 1, q[4] = {0, 0, 0, 0};
    for (k = 1; k <= m; k++) {
      q[k] = deg ? (4 * a[f][k] + deg / 2) / deg : 0; /* the nearest quarter */
      s += q[k];
      if (q[k] > q[big]) big = k;
    }
    if (s > 4) { q[big] -= s - 4; s = 4; }
    q[0] = 4 - s;
    T[f] = pl->probe_tab[f] + (size_t)quarter_rank(sq, q, m) * ctx->simp[m][deg].n;
    n[f] = ctx->simp[m][deg].n; st[f] = sp->stride[f];
    /* the point in reference coordinates: sum_v (q_v / 4) vertex_v, exact
     * (only the whole element is probed, whose vertices are 0 and 1; a piece
     * at depth <= 8 would still be exact: multiples of 2^-8 in [0, 1], the
     * products and the sum of four need at most 12 bits) */
    for (k = 1; k <= m; k++) {
      double x = 0;
      for (w = 0; w <= m; w++) x += q[w] * 0.25 * nd->vtx[f][w][k - 1];
      xi[d++] = x;
    }
    mB += deg + m + 2;
  }
  double v = 0, S = 0;
  int l0, l1, l2;
  if (sp->nf == 1) /* simplices: one factor, the same sums in the same order */
    for (l0 = 0; l0 < n[0]; l0++) {
      double B = T[0][l0] * T[1][0] * T[2][0], ct = c[l0 * st[0]];
      v += B * ct;
      S += B * fabs(ct);
    }
  else
  for (l0 = 0; l0 < n[0]; l0++)
    for (l1 = 0; l1 < n[1]; l1++)
      for (l2 = 0; l2 < n[2]; l2++) {
        double B = T[0][l0] * T[1][l1] * T[2][l2], ct = c[l0 * st[0] + l1 * st[1] + l2 * st[2]];
        v += B * ct;
        S += B * fabs(ct);
      }
  int K = mB + L->nj + 2;
  double g = hv__up(K * U / (1 - K * U)); /* K u < 2^-40 */
  double bound = hv__up(hv__up(err + hv__up(hv__up(g * S) * (1 + 4 * g))) + 0x1p-1000);
  double hi = hv__up(v + bound);
  if (!(hi <= 0) || (L->strict_only && !(hi < 0))) return 0;
  memcpy(L->witness, xi, sizeof xi);
  L->strict = hi < 0;
  if (hi < L->upper) L->upper = hi; /* a value of J at a point: min J <= it */
  return 1;
}

/* J along the edges of the whole element (triangles, tetrahedra), from the
 * float net c (true coefficients within err): most invalid elements that the
 * corners and probe() do not catch are negative on an edge (their witnesses
 * were edge points of dyadic parameter), and J there is the univariate
 * Bernstein polynomial of the edge's d + 1 coefficients.  At a point s of
 * pl->edge_s the basis values B_t are exact (elements.c), >= 0 and sum to 1,
 * so with v^ = fl(sum_t B_t c^_t) (d + 1 products, d additions: n = d + 1
 * roundings on each term), |v^ - sum_t B_t c^_t| <= gamma_n S and S <= S^
 * (1 + 2 gamma_n) for S = sum_t |B_t c^_t| and S^ its computed value (gamma_n
 * < 1/2), while |sum_t B_t c^_t - J| <= err sum_t B_t = err; g >= gamma_(n+2)
 * is rounded up, fl(1 + 4 g) >= 1 + 2 g (4 g - 2 g > u), every sum of the
 * bound is rounded up, and 2^-1000 covers underflow (under 100 operations,
 * 2^-1074 each).  An edge is only looked at when a coefficient of it is
 * below err (otherwise J > 0 on it is proved).  Returns 1 with L->witness
 * (exact: s is dyadic, the root's vertices 0 and 1) and L->strict when J <=
 * 0 (J < 0 when strict_only) is proved at a point; sets L->pos when J > 0
 * is proved at a point, which is what the status needs (tangled). */
static int edge_probe(loop_t *L, const double *c, double err) {
  const hv__plan *pl = L->pl;
  const int d = pl->jsp.fdeg[0], n = d + 1;
  int e, p, t;
  double g = hv__up((n + 2) * U / (1 - (n + 2) * U)), g4 = 1 + 4 * g;
  for (e = 0; e < pl->nedge; e++) {
    const int *idx = pl->edge_idx + e * n;
    double ce[HV__MAXDEG + 1], mn = INFINITY;
    for (t = 1; t < d; t++) { ce[t] = c[idx[t]]; mn = ce[t] < mn ? ce[t] : mn; }
    if (mn > err) continue; /* every coefficient above its error: J > 0 on the edge */
    ce[0] = c[idx[0]]; ce[d] = c[idx[d]];
    for (p = 0; p < pl->nepts; p++) {
      const double *B = pl->edge_tab + p * n;
      double v = 0, S = 0;
      for (t = 0; t < n; t++) v += B[t] * ce[t];
      if (!(v <= 0) && L->pos) continue; /* nothing to learn at this point: no need of S */
      for (t = 0; t < n; t++) S += B[t] * fabs(ce[t]);
      double bound = hv__up(hv__up(err + hv__up(hv__up(g * S) * g4)) + 0x1p-1000);
      double hi = hv__up(v + bound), lo = hv__down(v - bound);
      if (lo > 0) L->pos = 1;
      if (!(hi <= 0) || (L->strict_only && !(hi < 0))) continue;
      {
        double s = pl->edge_s[p], xi[3] = {0, 0, 0};
        int vi = pl->edge_vtx[2 * e], vj = pl->edge_vtx[2 * e + 1];
        if (vi) xi[vi - 1] = 1 - s;
        xi[vj - 1] = s; /* vj > vi >= 0 */
        memcpy(L->witness, xi, sizeof xi);
      }
      L->strict = hi < 0;
      if (hi < L->upper) L->upper = hi;
      return 1;
    }
  }
  return 0;
}

/* The float loop's heap key is the piece's proved lower bound itself, so the
 * first piece popped with a positive key proves all the others positive; a
 * NaN bound (a coefficient NaN or infinite) would break the heap's order, so
 * it becomes -inf: a true lower bound, popped first. */
static inline double dkey(double lower) { return lower == lower ? lower : -INFINITY; }

/* Whether a float piece has a true coefficient proved < 0, from its key
 * alone (no field more in node_t: the heap's stride is part of its cost).
 * lower = pred(y), y = fl(m - err) (m the least computed coefficient), so
 * hv__up(lower) = y and m - err < succ(y) = up(up(lower)) (round to nearest:
 * within half the gap to the neighbour); 2 err is exact (or +inf: no), the
 * sum rounded then bumped up is >= the exact sum, so a result <= 0 gives
 * m + err < 0, and the true least coefficient is <= m + err.  A key of -inf
 * (a coefficient not finite: dkey, or m - err overflowed) proves nothing,
 * nor y = 0 (then up(up(lower)) = 2^-1074 > 0). */
static inline int coef_neg_proved(double lower, double err) {
  return lower > -INFINITY && hv__up(hv__up(hv__up(lower)) + 2 * err) <= 0;
}

/* Float loop on the net N (nj doubles, uniform error bound err).
 * allow_escalate: return LOOP_ESCALATE when a needed sign is beyond double. */
/* an end without a proof: to the exact loop once precision may have mattered */
#define UNDECIDED_OR_EXACT (allow_escalate && L->inexact ? LOOP_ESCALATE : LOOP_UNDECIDED)
/* The corners of a float piece (coefficients c, bound e: the true values of J
 * at its vertices lie within e of them): *upper lowered to the least
 * up(v + e); *pos = 1 when a corner is proved > 0; *amb = 1 when a corner's
 * sign is not proved (proved <= 0, or < 0 when strict_only, counts as
 * proved).  Returns the first corner proved <= 0 (< 0 when strict_only),
 * *strict = 1 when it is proved < 0, or -1 (then *strict is untouched).
 * loop_d's corner step, and root_corner's (which must do exactly what it
 * does). */
static inline int corner_scan(const hv__plan *pl, const double *c, int stride, double e, int strict_only,
                              double *upper, int *pos, int *amb, int *strict) {
  int ci, neg = -1;
  for (ci = 0; ci < pl->ncorner; ci++) {
    double v = c[(size_t)pl->corner[ci] * stride];
    double hi = hv__up(v + e), lo = hv__down(v - e);
    if (hi < *upper) *upper = hi;
    if (hi <= 0 && neg < 0 && (hi < 0 || !strict_only)) { neg = ci; *strict = hi < 0; }
    if (lo > 0) *pos = 1;
    if (!(lo > 0) && !(strict_only ? hi < 0 : hi <= 0)) *amb = 1; /* sign of J at this corner unknown */
  }
  return neg;
}

static int loop_d(loop_t *L, const double *N, double err, int allow_escalate, const double *root) {
  const hv__plan *pl = L->pl;
  hv_workspace *ws = L->ws;
  int nj = L->nj, nfree = 0, nslot = 0, rc;
  heap_t hp;
  double amax;
  L->upper = INFINITY; L->count = 0; L->inexact = 0; L->pos = 0; L->strict = 0;
  L->stuck = 0; L->stuck_lower = INFINITY; L->out_of_budget = 0;
  double lim2 = ldexp(root_len2(pl), -2 * L->opt->max_depth), len2;
  if ((rc = grow_slots(ws, 2, (size_t)nj, 0))) return rc;
  node_t *nd = ws->nodes;
  memcpy(ws->pool, N, sizeof(double) * nj);
  root_geometry(pl, &nd[0]);
  nd[0].err = err; nd[0].depth = 0;
  /* the root's min and max |.|: given (the same values net_min finds), or found */
  double rmin = root ? root[0] : net_min(N, nj, &amax);
  if (root) amax = root[1];
  nd[0].lower = dkey(hv__down(rmin - err));
  nd[0].amax = amax;
  nd[0].cmin = rmin;
  nslot = 1;
  hp.h = ws->heap; hp.n = 0; hp.nd = nd;
  heap_push(&hp, 0);
  while (1) {
    if (!hp.n) { L->lower = L->stuck_lower; return UNDECIDED_OR_EXACT; } /* only stuck pieces were left */
    int s = heap_pop(&hp);
    node_t *cur = &nd[s];
    const double *c = ws->pool + (size_t)s * nj;
    int amb = 0;
    L->count++;
    /* corners: true values of J at points */
    int neg = corner_scan(pl, c, 1, cur->err, L->strict_only, &L->upper, &L->pos, &amb, &L->strict);
    if (neg >= 0) {
      corner_point(pl, cur, neg, L->witness);
      /* the least bound left: this piece's (the least queued) and the stuck ones' */
      L->lower = fmin(cur->lower, L->stuck_lower);
      return LOOP_INVALID;
    }
    /* Look for the negative first: J at the dyadic point nearest to the domain
     * point of the least coefficient (most invalid elements are negative
     * there), before splitting the element.  On the whole element only:
     * probing every piece of the first levels found witnesses sooner (5.9
     * instead of 9.5 pieces per invalid P3 tet that needs them) but cost more
     * on the valid elements that need subdivision than it saved (callgrind,
     * 2e4 invalid-heavy P3 tets: 408 M instructions at the root only, 468 M
     * to depth 8, 438 M without probing). */
    if (cur->depth == 0 && cur->lower < 0 && (probe(L, cur, c, cur->err, rmin) || edge_probe(L, c, cur->err))) {
      L->lower = fmin(cur->lower, L->stuck_lower);
      return LOOP_INVALID;
    }
    /* best first: every piece left is positive too (the stuck ones are not) */
    if (cur->lower > 0) {
      if (L->stuck) { L->lower = L->stuck_lower; return UNDECIDED_OR_EXACT; }
      L->lower = cur->lower; return LOOP_VALID;
    }
    amax = cur->amax;
    /* When double may not suffice.  Two conditions, kept apart:
     *  (P) precision may matter here: a corner sign within the error (amb), or
     *      the error above 2^-26 of the largest coefficient.  L->inexact
     *      records that (P) held at some piece: exactly the old rule, which
     *      escalated at the first such piece; --exact=never goes on and ends
     *      HV_ST_INEXACT with it, as before.
     *  (E) escalate now: amb, or (P) on a piece with no true coefficient
     *      proved < 0 (coef_neg_proved).
     * A piece with a coefficient proved < 0 and every corner proved > 0 (not
     * amb, no witness) is one the exact loop would have to split too (its
     * true coefficient is < 0 in either arithmetic): splitting it here does
     * work the exact loop would do, whatever the size of err (the two loops
     * may choose different edges of a simplex: choose_split_near).
     * Only a piece that may be positive in truth (m - err <= 0 <= m + err,
     * m its least computed coefficient)
     * is one the exact loop could set aside where double cannot: that, or a
     * corner sign, is where exact arithmetic is needed now.  High orders need
     * this: a hex125's conversion gives err > 2^-26 amax on the whole element,
     * so (P) alone sent 3 in 4 of the elements that need any split to GMP.
     * Why no verdict can be wrong: this loop decides only on proved bounds
     * (a corner with up(v + e) <= 0, probe/edge_probe's bounds, a least piece
     * with down(m - err) > 0 and the heap ordered by it), and err is a
     * proved bound of every piece however large it gets (the split's bound
     * holds for any err); no rule of escalation enters any decision.
     * Why nothing decided before is undecided now: up to the first piece with
     * (P) this loop is the old one, step for step.  After it, every end
     * that is not a proof goes to the exact loop (UNDECIDED_OR_EXACT: the
     * budget, the depth limit, only stuck pieces left), which starts afresh
     * (its own budget, nothing taken from this loop), so it is the old run's
     * exact loop and decides what that decided.  A proved
     * verdict of this loop is the exact loop's (they are facts), or decides
     * an element that loop left undecided.  The status of an invalid element
     * stays tangled / reversed (facts) or degenerate within the budget (the
     * classification's loop is this same loop with the same fallback), and
     * never collapsed where the exact loop would say so: a corner witness of
     * this loop has J < 0 (hi = up(fl(v + e)) <= 0 needs fl(v + e) < 0, as
     * hv__up(0) > 0, so v + e < 0), and the probes run at the root only,
     * before any (P); an all-zero exact net has J == 0 everywhere.
     * Termination: every pop counts against max_subdomains (the budget check
     * comes before any split or drop), so this loop ends within that many
     * pops, and the exact loop after it within as many again. */
    if (amb || cur->err > amax * 0x1p-26) {
      L->inexact = 1;
      if (allow_escalate && (amb || !coef_neg_proved(cur->lower, cur->err))) return LOOP_ESCALATE;
    }
    if (L->count >= L->opt->max_subdomains) {
      L->lower = fmin(cur->lower, L->stuck_lower);
      L->out_of_budget = 1;
      return UNDECIDED_OR_EXACT;
    }
    int sp = pl->jsp.nf == 1 ? choose_split_near(pl, ws->ctx, cur, c, nj, &len2) : choose_split(pl, cur, &len2), ls,
        rs;
    if (!can_split(pl, cur, sp, len2, lim2)) {
      /* dropped undecided; the search goes on elsewhere (a witness may be there) */
      L->stuck++;
      if (cur->lower < L->stuck_lower) L->stuck_lower = cur->lower;
      ws->freel[nfree++] = s;
      continue;
    }
    /* split: two children in a recycled or new slot and a new one; the
     * parent's slot is recycled once they are made */
    rs = nfree ? ws->freel[--nfree] : nslot++;
    ls = nslot++;
    if ((rc = grow_slots(ws, (size_t)nslot + 1, (size_t)nj, 0))) return rc;
    nd = ws->nodes; hp.nd = nd; hp.h = ws->heap; cur = &nd[s];
    c = ws->pool + (size_t)s * nj;
    double *lc = ws->pool + (size_t)ls * nj, *rcf = ws->pool + (size_t)rs * nj;
    double st[4] = {0, 0, 0, 0};
    const hv__lines *spl = &pl->split[sp];
    if (spl->kern) spl->kern(c, lc, rcf, st); /* the children's minima and maxima come with it */
    else hv__split_d(spl, c, lc, rcf);
    child_geometry(pl, cur, sp, &nd[ls], &nd[rs]);
    /* Error of a split: each output is s <= deg levels of fl((a+b)/2) on values
     * of magnitude <= amax (convex combinations), each level adding at most
     * u * amax (1+u)^deg, so err' <= err + (deg+1) u amax; the sum is computed
     * rounding up.  Underflow: 2^-1074 per level, covered by 2^-1000. */
    int deg = pl->jsp.fdeg[pl->split[sp].f];
    double e2 = hv__up(hv__up(cur->err + hv__up((deg + 1) * U * amax)) + 0x1p-1000);
    nd[ls].err = nd[rs].err = e2;
    double ml = spl->kern ? st[0] : net_min(lc, nj, &st[1]), mr = spl->kern ? st[2] : net_min(rcf, nj, &st[3]);
    nd[ls].amax = st[1]; nd[rs].amax = st[3];
    nd[ls].cmin = ml; nd[rs].cmin = mr;
    nd[ls].lower = dkey(hv__down(ml - e2));
    nd[rs].lower = dkey(hv__down(mr - e2));
    /* slot s is free again */
    ws->freel[nfree++] = s;
    heap_push(&hp, ls);
    heap_push(&hp, rs);
  }
}
#undef UNDECIDED_OR_EXACT

#ifdef HV_HAVE_GMP
/* The exact loop's bounds are in units of J: J_true = c 2^-shift fz for a
 * coefficient c of a piece, fz > 0 known within a relative 3u (exact_net).
 * c 2^-shift alone may be far outside the doubles (a weight of 1e-300 makes
 * the integers huge: the old bounds were "[inf, inf] (proved)"), so the
 * exponents are added apart: c = d 2^e with d truncated toward zero
 * (mpz_get_d_2exp: |d| in [1/2, 1), relative error below 2^-52 = 2u), fz =
 * fm 2^fe exactly (frexp). */

/* a double <= c 2^-shift fz (dir < 0) or >= it (dir > 0), proved.  For c > 0
 * going down: d fm (1 - 12u) rounded twice is at most c' fz (1 + 3u)(1 + u)^2
 * (1 - 12u) < c' fz with c' = d 2^e <= c; for c < 0 going down |d| >=
 * |c| 2^-e (1 - 2u) and the factor 1 + 12u makes the product at least
 * |c| fz (1 - 2u)(1 - 3u)(1 - u)^2 (1 + 12u) > |c| fz in magnitude; going up
 * is the mirror image.  The power of two is then exact unless the result
 * leaves the normal range: above DBL_MAX the bound saturates (a lower bound
 * DBL_MAX of a larger value, or -inf / +inf outward); below 2^-1000 it is
 * replaced by 0 toward the value's sign and by -+2^-999 away from it. */
static double zbound(mpz_t c, long shift, double fz, int dir) {
  int sg = mpz_sgn(c), fe;
  long e;
  if (!sg) return 0;
  double d = mpz_get_d_2exp(&e, c), fm = frexp(fz, &fe);
  int outward = (sg < 0) == (dir < 0); /* the bound is farther from 0 than the value */
  double r = d * fm * (outward ? 1 + 12 * U : 1 - 12 * U);
  long E = e - shift + fe;
  r = ldexp(r, (int)(E < -4000 ? -4000 : E > 4000 ? 4000 : E));
  if (!(fabs(r) <= DBL_MAX)) return outward ? (sg < 0 ? -INFINITY : INFINITY) : (sg < 0 ? -DBL_MAX : DBL_MAX);
  if (!(fabs(r) >= 0x1p-1000)) return outward ? (sg < 0 ? -0x1p-999 : 0x1p-999) : 0;
  return r;
}
static double zdown(mpz_t c, long shift, double fz) { return zbound(c, shift, fz, -1); }

static double zup(mpz_t c, long shift, double fz) { return zbound(c, shift, fz, 1); }

/* The exact loop's heap key of a piece: a value increasing with c 2^-shift
 * that never underflows or overflows (log2 of the magnitude, offset by 2^30
 * apart from zero: |log2| stays far below 2^29 for any net hovalid makes).
 * Only the order of the search depends on it; no decision does. */
static double zkey(mpz_t c, long shift) {
  long e;
  int sg = mpz_sgn(c);
  if (!sg) return 0;
  double d = fabs(mpz_get_d_2exp(&e, c)), l = log2(d) + (double)(e - shift);
  return sg > 0 ? 0x1p30 + l : -0x1p30 - l;
}

static int zmin(mpz_t *c, int n) {
  int i, m = 0;
  for (i = 1; i < n; i++) if (mpz_cmp(c[i], c[m]) < 0) m = i;
  return m;
}

/* the least proved lower bound over the pieces still queued, and x */
static double heap_jlo(const heap_t *hp, double x) {
  int i;
  for (i = 0; i < hp->n; i++) if (hp->nd[hp->h[i]].jlo < x) x = hp->nd[hp->h[i]].jlo;
  return x;
}

/* Exact loop on the integer net N.  Unlike the float loop, whose keys are the
 * proved lower bounds themselves (so the first piece popped with a positive
 * key proves every other), the keys here only order the search (zkey): a
 * piece popped with every coefficient > 0 is proved positive and set aside,
 * and the element is valid when no piece is left.  (With keys in units of J,
 * which underflowed for tiny elements, a positive piece popped first once
 * ended the search as valid while another piece held a negative value.) */
static int loop_z(loop_t *L, mpz_t *N) {
  const hv__plan *pl = L->pl;
  hv_workspace *ws = L->ws;
  int nj = L->nj, nfree = 0, nslot, rc, i;
  heap_t hp;
  double pos_lower = INFINITY; /* the least lower bound of the pieces proved positive */
  L->upper = INFINITY; L->count = 0; L->inexact = 0; L->pos = 0; L->strict = 0;
  L->stuck = 0; L->stuck_lower = INFINITY; L->out_of_budget = 0;
  double lim2 = ldexp(root_len2(pl), -2 * L->opt->max_depth), len2;
  if ((rc = grow_slots(ws, 2, (size_t)nj, 1))) return rc;
  node_t *nd = ws->nodes;
  for (i = 0; i < nj; i++) mpz_set(ws->zpool[i], N[i]);
  root_geometry(pl, &nd[0]);
  nd[0].shift = 0; nd[0].depth = 0; nd[0].err = 0;
  i = zmin(N, nj);
  nd[0].lower = zkey(N[i], 0);
  nd[0].jlo = zdown(N[i], -L->fze, L->fz);
  nslot = 1;
  hp.h = ws->heap; hp.n = 0; hp.nd = nd;
  heap_push(&hp, 0);
  while (1) {
    if (!hp.n) {
      if (L->stuck) { L->lower = fmin(L->stuck_lower, pos_lower); return LOOP_UNDECIDED; }
      L->lower = pos_lower;
      return LOOP_VALID;
    }
    int s = heap_pop(&hp), ci;
    node_t *cur = &nd[s];
    mpz_t *c = ws->zpool + (size_t)s * nj;
    int m = zmin(c, nj);
    L->count++;
    int neg = -1;
    for (ci = 0; ci < pl->ncorner; ci++) {
      mpz_ptr v = c[pl->corner[ci]];
      double up = zup(v, cur->shift - L->fze, L->fz);
      if (up < L->upper) L->upper = up;
      if (mpz_sgn(v) <= 0 && neg < 0 && (mpz_sgn(v) < 0 || !L->strict_only)) { neg = ci; L->strict = mpz_sgn(v) < 0; }
      if (mpz_sgn(v) > 0) L->pos = 1;
    }
    if (neg >= 0) {
      corner_point(pl, cur, neg, L->witness);
      L->lower = heap_jlo(&hp, fmin(fmin(cur->jlo, pos_lower), L->stuck_lower));
      return LOOP_INVALID;
    }
    if (mpz_sgn(c[m]) > 0) { /* proved positive: set aside */
      if (cur->jlo < pos_lower) pos_lower = cur->jlo;
      ws->freel[nfree++] = s;
      continue;
    }
    if (L->count >= L->opt->max_subdomains) {
      L->lower = heap_jlo(&hp, fmin(fmin(cur->jlo, pos_lower), L->stuck_lower));
      L->out_of_budget = 1;
      return LOOP_UNDECIDED;
    }
    int sp = choose_split(pl, cur, &len2), ls, rs;
    if (!can_split(pl, cur, sp, len2, lim2)) {
      L->stuck++;
      if (cur->jlo < L->stuck_lower) L->stuck_lower = cur->jlo;
      ws->freel[nfree++] = s;
      continue;
    }
    rs = nfree ? ws->freel[--nfree] : nslot++;
    ls = nslot++;
    if ((rc = grow_slots(ws, (size_t)nslot + 1, (size_t)nj, 1))) return rc;
    nd = ws->nodes; hp.nd = nd; hp.h = ws->heap; cur = &nd[s];
    c = ws->zpool + (size_t)s * nj;
    int deg = pl->jsp.fdeg[pl->split[sp].f];
    hv__split_z(&pl->split[sp], c, ws->zpool + (size_t)ls * nj, ws->zpool + (size_t)rs * nj, deg,
                ws->zbuf); /* the first ZTMP entries of zbuf */
    child_geometry(pl, cur, sp, &nd[ls], &nd[rs]);
    nd[ls].shift = nd[rs].shift = cur->shift + deg;
    nd[ls].err = nd[rs].err = 0;
    mpz_t *lc = ws->zpool + (size_t)ls * nj, *rz = ws->zpool + (size_t)rs * nj;
    int ml = zmin(lc, nj), mr = zmin(rz, nj);
    nd[ls].lower = zkey(lc[ml], nd[ls].shift);
    nd[rs].lower = zkey(rz[mr], nd[rs].shift);
    nd[ls].jlo = zdown(lc[ml], nd[ls].shift - L->fze, L->fz);
    nd[rs].jlo = zdown(rz[mr], nd[rs].shift - L->fze, L->fz);
    ws->freel[nfree++] = s;
    heap_push(&hp, ls);
    heap_push(&hp, rs);
  }
}

static int grow_zbuf(hv_workspace *ws, size_t n) {
  if (ws->nzbuf >= n) return 0;
  mpz_t *z = realloc(ws->zbuf, sizeof(mpz_t) * n);
  size_t i;
  if (!z) return HV_ENOMEM;
  for (i = ws->nzbuf; i < n; i++) mpz_init(z[i]);
  ws->zbuf = z; ws->nzbuf = n;
  return 0;
}
#endif

#ifdef HV_HAVE_GMP
/* The exact integer net of the element into the workspace (*ZN: nj entries,
 * followed by nj more for -N): J_true = N' * fz * 2^fze, fz > 0 within a
 * relative 3u. */
static int exact_net(hv_workspace *ws, const hv__plan *pl, int lagrange, const double *xyz, const double *w,
                     const hv__netsrc *src, mpz_t **ZNp, double *fz, int *fze) {
  size_t zw = hv__jacobian_zwork(pl);
  int rc, zexp;
  if ((rc = grow_zbuf(ws, ZTMP + zw + 2 * (size_t)pl->jsp.n))) return rc;
  mpz_t *Z = ws->zbuf + ZTMP, *ZN = Z + zw;
  if (src) {
    if ((rc = src->exact_net(src, pl, ZN, Z, zw, fz, fze))) return rc;
  } else {
    hv__jacobian_z(pl, lagrange, xyz, w, ZN, Z, &zexp);
    /* J_true = N' / L * scale0 * 2^zexp; fz is within a relative 3u, and the
     * power of two is kept apart (2^zexp alone may be out of range: huge or
     * tiny weights make huge integers) */
    *fz = hv__scale0(pl, lagrange) / mpz_get_d(pl->lcm);
    *fze = zexp;
  }
  *ZNp = ZN;
  return 0;
}

/* classify_d's second loop in exact arithmetic: the same on -N' */
static int classify_z(loop_t *L, mpz_t *ZN, const hv_options *opt) {
  int i, o2;
  if (L->pos || !opt->classify) return HV_ST_TANGLED;
  mpz_t *M = ZN + L->nj;
  for (i = 0; i < L->nj; i++) mpz_neg(M[i], ZN[i]);
  loop_t K = *L;
  K.strict_only = 1;
  o2 = loop_z(&K, M);
  if (o2 < 0) return o2;
  if (o2 == LOOP_VALID) return HV_ST_REVERSED;
  /* a corner of -J proved < 0 is a point where J > 0 */
  if (o2 == LOOP_INVALID && K.strict) return HV_ST_TANGLED;
  return HV_ST_DEGENERATE;
}
#endif

/* The status of an invalid element, proved like a verdict: tangled when J > 0
 * was proved at a point during the search (L->pos) or is proved at a point by
 * the loop on -J, which looks for -J < 0 only (strict_only: a zero of J is no
 * evidence, and stopping there hid points where J > 0 -- a prism with a
 * collapsed face, J = 0 on it, < 0 at the other vertices and > 0 between:
 * degenerate in exact arithmetic, tangled in double); reversed when that loop
 * proves -J > 0 everywhere; degenerate otherwise (J <= 0 everywhere it looked,
 * within the budget).  In auto mode a sign that loop cannot decide in double
 * is decided in exact arithmetic, so that the status does not depend on the
 * arithmetic mode (auto = always) but where a budget runs out. */
static int classify_d(loop_t *L, const double *N, double err, const hv_options *opt, int lagrange,
                      const double *xyz, const double *w, const hv__netsrc *src) {
  int i, o2;
  if (L->pos || !opt->classify) return HV_ST_TANGLED;
  double *M = L->ws->buf + hv__jacobian_work(L->pl) + L->nj;
  for (i = 0; i < L->nj; i++) M[i] = -N[i];
  loop_t K = *L;
  K.strict_only = 1;
  o2 = loop_d(&K, M, err, opt->exact == HV_EXACT_AUTO, NULL);
  if (o2 < 0) return o2;
  if (o2 == LOOP_VALID) return HV_ST_REVERSED;
  if (o2 == LOOP_INVALID && K.strict) return HV_ST_TANGLED;
#ifdef HV_HAVE_GMP
  if (opt->exact == HV_EXACT_AUTO && o2 == LOOP_ESCALATE) {
    mpz_t *ZN;
    double fz;
    int fze, rc = exact_net(L->ws, L->pl, lagrange, xyz, w, src, &ZN, &fz, &fze);
    if (rc) return rc;
    L->fz = fz; L->fze = fze;
    return classify_z(L, ZN, opt);
  }
#else
  (void)lagrange; (void)xyz; (void)w; (void)src;
#endif
  return HV_ST_DEGENERATE;
}

int hv__options_check(const hv_options *o) {
  if (o->max_subdomains < 1 || o->max_depth < 0 || o->max_depth > 1000) return HV_EINVAL;
  if (o->exact != HV_EXACT_AUTO && o->exact != HV_EXACT_ALWAYS && o->exact != HV_EXACT_NEVER) return HV_EINVAL;
  if (o->jmax != 0 && o->jmax != 1) return HV_EINVAL;
  return 0;
}

/* why a loop ended undecided: only exact arithmetic could go on (never mode),
 * the budget ran out, or pieces too small to split were left */
static int undecided_status(const loop_t *L) {
  return L->inexact ? HV_ST_INEXACT : L->out_of_budget ? HV_ST_BUDGET : HV_ST_DEPTH;
}

void hv_options_default(hv_options *o) {
  if (!o) return;
  o->max_subdomains = 4096;
  /* 50 halvings: past the resolution any margin hovalid is asked to decide
   * needs (a relative margin m needs pieces of size ~sqrt(m) near a minimum);
   * the budget, not the depth, is what runs out first */
  o->max_depth = 50;
  o->exact = HV_EXACT_AUTO;
  o->classify = 1;
  o->jmax = 0;
}

/* the result of an element proved valid by the sufficient test */
static inline void valid_by_test(hv_result *res, double lo, double up, double mx) {
  /* field by field, not memset + stores: GCC clears the 88 bytes with a
   * rep stos (11 counted steps and its start-up, on the fastest path) */
  int i;
  res->verdict = HV_VALID; res->status = HV_ST_OK; res->subdomains = 1; res->exact = 0;
  res->jmin_lower = lo; res->jmin_upper = up; res->jmax_upper = mx;
  for (i = 0; i < 3; i++) res->witness_ref[i] = res->witness_xyz[i] = 0;
}

/* max J <= the largest coefficient (J is a convex combination of them) + err,
 * rounded up and scaled up: +inf when a coefficient is not finite */
double hv__net_max_up(const double *N, int n, int stride, double err, double scale, int sexp) {
  double mx = -INFINITY, z = 0;
  int i;
  for (i = 0; i < n; i++) { double x = N[(size_t)i * stride]; mx = x > mx ? x : mx; z += x; }
  if (!(z - z == 0) || !(mx < INFINITY)) return INFINITY;
  return mul_up(hv__up(mx + err), scale, sexp);
}

/* hv__sufficient once the minimum mn of the coefficients is known */
static inline int sufficient_min(const hv__plan *pl, double mn, const double *N, int stride, double err,
                                 double scale, int sexp, hv_result *res) {
  double lo = hv__down(mn - err), cm, up;
  int ci;
  if (!(lo > 0)) return 0;
  /* J(corner) <= c + err for every corner: one rounding up of min c + err */
  cm = N[(size_t)pl->corner[0] * stride];
  for (ci = 1; ci < pl->ncorner; ci++) if (N[(size_t)pl->corner[ci] * stride] < cm) cm = N[(size_t)pl->corner[ci] * stride];
  up = hv__up(cm + err);
  valid_by_test(res, mul_down(lo, scale, sexp), mul_up(up, scale, sexp), INFINITY);
  return 1;
}

int hv__sufficient(const hv__plan *pl, const double *N, int stride, double err, double scale,
                   int sexp, hv_result *res) {
  return sufficient_min(pl, min_d(N, pl->jsp.n, stride), N, stride, err, scale, sexp, res);
}

/* GCC / clang vector extensions (element-wise, IEEE operations: the same
 * doubles as scalar code; the default clone splits them into SSE2 halves) */
#if defined(__GNUC__) && (defined(__clang__) || __GNUC__ >= 5)
#define HV__VEC 1
typedef double hv__v4 __attribute__((vector_size(32)));
typedef long long hv__m4 __attribute__((vector_size(32))); /* a comparison of two hv__v4: -1 or 0 */
typedef unsigned long long hv__u4 __attribute__((vector_size(32))); /* bit patterns (wrapping) */
typedef double hv__v2u __attribute__((vector_size(16), aligned(8), may_alias)); /* unaligned loads of doubles */
/* the coordinates of node i of the four lanes as rows r[c] (lane l at r[c][l]):
 * per lane the (x, y) pair loaded whole and the pairs turned into a row of x
 * and a row of y by two shuffles (z, when n = 3, value by value) */
#if !defined(__clang__) /* GCC 12 reads the element-wise vector constructors below as reads of the rows */
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
static HV__INLINE void node_rows(const double *xyz, const size_t *const *cn, int i, hv__v4 *r, const int n) {
  const double *p0 = xyz + 3 * cn[0][i], *p1 = xyz + 3 * cn[1][i], *p2 = xyz + 3 * cn[2][i],
               *p3 = xyz + 3 * cn[3][i];
  hv__v2u a0 = *(const hv__v2u *)p0, a1 = *(const hv__v2u *)p1, a2 = *(const hv__v2u *)p2,
          a3 = *(const hv__v2u *)p3;
#if defined(__clang__) || __GNUC__ >= 12
  /* as shuffles: from the element-wise constructors below GCC made scalar
   * loads, 12 a node instead of 4 (P2 tets: 4 % of the instructions) */
  typedef double v2 __attribute__((vector_size(16)));
  v2 b0 = a0, b1 = a1, b2 = a2, b3 = a3;
  hv__v4 A = __builtin_shufflevector(b0, b2, 0, 1, 2, 3), B = __builtin_shufflevector(b1, b3, 0, 1, 2, 3);
  r[0] = __builtin_shufflevector(A, B, 0, 4, 2, 6); /* unpcklpd */
  r[1] = __builtin_shufflevector(A, B, 1, 5, 3, 7); /* unpckhpd */
#else
  hv__v4 A = {a0[0], a0[1], a2[0], a2[1]}, B = {a1[0], a1[1], a3[0], a3[1]};
  r[0] = (hv__v4){A[0], B[0], A[2], B[2]}; /* unpcklpd */
  r[1] = (hv__v4){A[1], B[1], A[3], B[3]}; /* unpckhpd */
#endif
  if (n == 3) r[2] = (hv__v4){p0[2], p1[2], p2[2], p3[2]};
}
#if !defined(__clang__)
#pragma GCC diagnostic pop
#endif
#else
#define HV__VEC 0
#endif

/* The nodes to the net of four elements in lanes, straight from the mesh (node
 * i of lane l at xyz + 3 cn[l][i]): per lane the same operations on the same
 * values as jacobian.c's fast_pre, kernel and fast_post (the differences
 * x_i - x_0, their maxima, the net's maxima and bound() in the same order),
 * so the same doubles as one by one; the loops over the lanes vectorise.  The
 * finiteness test is fast_pre's in effect, not in form: fast_pre sums 0 * d,
 * here z sums d (one addition a value instead of two operations); a NaN d
 * makes either sum NaN, an infinite d makes mx infinite (out of range), and
 * with every |d| <= 2^60 (in range) the sum of d cannot overflow, so a lane is
 * ok exactly when fast_pre's test passes.  n, nn and ncp as constants for the common types,
 * so that every loop unrolls. */
static HV__INLINE int lanes_front(const hv__plan *pl, const double *restrict xyz, const size_t *const *cn,
                               double *restrict X, double *restrict Q, double *restrict N,
                               double *restrict err, int *restrict ok, const int n, const int nn,
                               const int ncp) {
  double z[4] = {0, 0, 0, 0}, mx[3 * 4] = {0}, qmax[3 * 4] = {0};
  int i, c, l, all;
#if HV__VEC
  /* node by node, the rows of the four lanes (node_rows) minus node 0's: the
   * same differences, fewer instructions than value by value */
  hv__v4 r0[3], r[3];
  node_rows(xyz, cn, 0, r0, n);
#pragma GCC unroll 32
  for (i = 0; i < nn; i++) {
    node_rows(xyz, cn, i, r, n);
    for (c = 0; c < n; c++) { hv__v4 d = r[c] - r0[c]; memcpy(X + 4 * (i * n + c), &d, sizeof d); }
  }
#else
  for (l = 0; l < 4; l++) {
    const size_t *restrict e = cn[l];
    const double *restrict p0 = xyz + 3 * e[0];
    for (i = 0; i < nn; i++) {
      const double *restrict p = xyz + 3 * e[i];
      for (c = 0; c < n; c++) X[4 * (i * n + c) + l] = p[c] - p0[c];
    }
  }
#endif
  /* (from node 1: node 0's differences are x_0 - x_0, +0 unless x_0 is not
   * finite, and then every difference is NaN or infinite: the same mx and the
   * same verdict of the test below) */
#pragma GCC unroll 32
  for (i = 1; i < nn; i++)
#pragma GCC unroll 3
    for (c = 0; c < n; c++)
      for (l = 0; l < 4; l++) {
        double d = X[4 * (i * n + c) + l], a = fabs(d);
        z[l] += d;
        mx[4 * c + l] = a > mx[4 * c + l] ? a : mx[4 * c + l];
      }
#if HV__VEC
  { /* the same comparisons on the four lanes at once (GCC made them lane by
     * lane: 8 % of the P2 tets' instructions) */
    const hv__v4 zero = {0, 0, 0, 0}, lo = {0x1p-60, 0x1p-60, 0x1p-60, 0x1p-60},
                 hi = {0x1p60, 0x1p60, 0x1p60, 0x1p60};
    hv__v4 zv, a;
    hv__m4 bad;
    memcpy(&zv, z, sizeof zv);
    bad = ~((zv - zv) == zero);
    for (c = 0; c < n; c++) {
      memcpy(&a, mx + 4 * c, sizeof a);
      bad |= (a > zero) & ((a < lo) | (a > hi));
    }
    for (l = 0; l < 4; l++) ok[l] = !bad[l];
    all = !((bad[0] | bad[1]) | (bad[2] | bad[3]));
  }
#else
  for (l = 0; l < 4; l++) {
    int bad = !(z[l] - z[l] == 0);
    for (c = 0; c < n; c++) {
      double a = mx[4 * c + l];
      bad |= (a > 0) & ((a < 0x1p-60) | (a > 0x1p60));
    }
    ok[l] = !bad;
  }
  all = ok[0] & ok[1] & ok[2] & ok[3];
#endif
  pl->kernel4(X, Q, N);
#pragma GCC unroll 32
  for (i = 0; i < ncp; i++)
#pragma GCC unroll 3
    for (c = 0; c < n; c++)
      for (l = 0; l < 4; l++) {
        double a = fabs(Q[4 * (i * n + c) + l]);
        qmax[4 * c + l] = a > qmax[4 * c + l] ? a : qmax[4 * c + l];
      }
  { /* bound() lane by lane: the same operations in the same order (the
     * plan's constants read once: with them read in the loop GCC made it lane
     * by lane, 40 instructions of a group) */
    double pq[4] = {1, 1, 1, 1}, dp[4] = {0, 0, 0, 0};
    const double cg = pl->conv_gamma, ga = pl->gabs, eg = pl->err_gamma;
    for (c = 0; c < n; c++)
      for (l = 0; l < 4; l++) {
        double q = qmax[4 * c + l], d = cg * mx[4 * c + l];
        dp[l] = dp[l] * (q + d) + pq[l] * d;
        pq[l] *= q;
      }
    for (l = 0; l < 4; l++) err[l] = hv__bound_from(ga, eg, pq[l], dp[l]);
  }
  return all;
}

/* The common types, whose sizes the 4-lane functions take as constants:
 * 1 tri6 (n 2, 6 nodes, J space 6, 3 corners), 2 tet10 (3, 10, 20, 4),
 * 3 tet20 (3, 20, 84, 4), 4 hex27 (3, 27, 216, 8); 0 for any other */
static inline int lanes_kind(const hv__plan *pl) {
  static const int sz[5][5] = {{0}, {2, 6, 6, 3}, {3, 10, 20, 4}, {3, 20, 84, 4}, {3, 27, 216, 8}};
  int k = !pl->gt ? 0 : pl->gt->gmsh == 9 ? 1 : pl->gt->gmsh == 11 ? 2 : pl->gt->gmsh == 29 ? 3 :
          pl->gt->gmsh == 12 ? 4 : 0;
  return k && pl->n == sz[k][0] && pl->nnodes == sz[k][1] && pl->cp.n == sz[k][1] && pl->jsp.n == sz[k][2] &&
         pl->ncorner == sz[k][3] ? k : 0;
}

HV__WIDE void hv__lanes_front(const hv__plan *pl, const double *xyz, const size_t *const *cn, double *X4,
                              double *Q4, double *N4, double *err4, int *ok) {
  switch (lanes_kind(pl)) {
  case 1: lanes_front(pl, xyz, cn, X4, Q4, N4, err4, ok, 2, 6, 6); break;
  case 2: lanes_front(pl, xyz, cn, X4, Q4, N4, err4, ok, 3, 10, 10); break;
  case 3: lanes_front(pl, xyz, cn, X4, Q4, N4, err4, ok, 3, 20, 20); break;
  case 4: lanes_front(pl, xyz, cn, X4, Q4, N4, err4, ok, 3, 27, 27); break;
  default:
    if (pl->n == 2) lanes_front(pl, xyz, cn, X4, Q4, N4, err4, ok, 2, pl->nnodes, pl->cp.n);
    else lanes_front(pl, xyz, cn, X4, Q4, N4, err4, ok, 3, pl->nnodes, pl->cp.n);
  }
}

/* The sufficient test of four lanes in the common range, where every step of
 * sufficient_min reduces to plain arithmetic: for a positive normal double x,
 * hv__down(x) and hv__up(x) are the neighbouring doubles (bits - 1, bits + 1),
 * and mul_down / mul_up are the product by (1 -/+ 8u) when scale and the
 * products stay within [2^-1000, DBL_MAX] (scale's range is checked by the
 * caller).  ok[l] = 1 when lane l is valid by the test and in that range: then
 * lo[l], up[l] are exactly what sufficient_min stores; otherwise sufficient_min
 * itself decides.  Minima: two chains per lane (min is exact: any order gives
 * the same value when no coefficient is NaN; with z[l] = sum of N, z - z makes
 * t[l] NaN when a coefficient is NaN or infinite, as in min_d, and such a lane
 * is not ok).  Inlined into hv__sufficient4 (built for AVX2) with nj and
 * ncorner as constants for the common types. */
static HV__INLINE int lanes_sufficient(const double *restrict N4, const int nj, const int *restrict corner,
                                        const int ncorner,
                                      const double *restrict err, double scale, double *restrict lo,
                                      double *restrict up, int *restrict ok, int *restrict maybe) {
  double a[4], b[4], cm[4], z[4];
  int i, l;
  for (l = 0; l < 4; l++) { a[l] = N4[l]; b[l] = N4[l]; cm[l] = N4[4 * corner[0] + l]; z[l] = N4[l]; }
#pragma GCC unroll 16
  for (i = 1; i + 1 < nj; i += 2)
    for (l = 0; l < 4; l++) {
      a[l] = N4[4 * i + l] < a[l] ? N4[4 * i + l] : a[l];
      b[l] = N4[4 * i + 4 + l] < b[l] ? N4[4 * i + 4 + l] : b[l];
      z[l] += N4[4 * i + l] + N4[4 * i + 4 + l];
    }
  for (; i < nj; i++)
    for (l = 0; l < 4; l++) { a[l] = N4[4 * i + l] < a[l] ? N4[4 * i + l] : a[l]; z[l] += N4[4 * i + l]; }
  for (i = 1; i < ncorner; i++)
    for (l = 0; l < 4; l++) cm[l] = N4[4 * corner[i] + l] < cm[l] ? N4[4 * corner[i] + l] : cm[l];
#if HV__VEC
  { /* the rest on the four lanes at once: the same operations lane by lane
     * (GCC made them lane by lane) */
    hv__v4 av, bv, cv, zv, e, t, sm, rl, ru;
    hv__m4 okm, m, lt;
    hv__u4 bt, bs, one = {1, 1, 1, 1};
    const hv__v4 sc = {scale, scale, scale, scale}, fl = {1 - 8 * U, 1 - 8 * U, 1 - 8 * U, 1 - 8 * U},
                 fu = {1 + 8 * U, 1 + 8 * U, 1 + 8 * U, 1 + 8 * U},
                 tiny = {0x1p-1000, 0x1p-1000, 0x1p-1000, 0x1p-1000}, big = {0x1p1000, 0x1p1000, 0x1p1000, 0x1p1000},
                 dmax = {DBL_MAX, DBL_MAX, DBL_MAX, DBL_MAX}, zero = {0, 0, 0, 0};
    memcpy(&av, a, sizeof av); memcpy(&bv, b, sizeof bv); memcpy(&cv, cm, sizeof cv);
    memcpy(&zv, z, sizeof zv); memcpy(&e, err, sizeof e);
    lt = bv < av; /* b < a ? b : a */
    memcpy(&bt, &bv, sizeof bt); memcpy(&bs, &av, sizeof bs);
    bt = ((hv__u4)lt & bt) | (~(hv__u4)lt & bs);
    memcpy(&t, &bt, sizeof t);
    t = t - e + (zv - zv);
    sm = cv + e;
    /* one step down and up: the neighbouring bit patterns */
    memcpy(&bt, &t, sizeof bt); memcpy(&bs, &sm, sizeof bs);
    bt -= one; bs += one;
    memcpy(&rl, &bt, sizeof rl); memcpy(&ru, &bs, sizeof ru);
    rl = rl * sc * fl; ru = ru * sc * fu;
    okm = (t >= tiny) & (t <= big) & (rl >= tiny) & (ru <= dmax);
    /* t = fl(min - err) (NaN with a non-finite coefficient); sufficient_min's
     * lo = hv__down(t) <= t: when t is not > 0 the test fails there too */
    m = t > zero;
    memcpy(lo, &rl, sizeof rl); memcpy(up, &ru, sizeof ru);
    for (l = 0; l < 4; l++) { ok[l] = okm[l] != 0; maybe[l] = m[l] != 0; }
    okm &= m;
    return ((okm[0] & okm[1]) & (okm[2] & okm[3])) != 0;
  }
#else
  double t[4], sm[4];
  uint64_t bt[4], bs[4];
  for (l = 0; l < 4; l++) {
    t[l] = (b[l] < a[l] ? b[l] : a[l]) - err[l] + (z[l] - z[l]);
    sm[l] = cm[l] + err[l];
  }
  memcpy(bt, t, sizeof t); memcpy(bs, sm, sizeof sm);
  for (l = 0; l < 4; l++) { bt[l] -= 1; bs[l] += 1; }
  memcpy(lo, bt, sizeof bt); memcpy(up, bs, sizeof bs);
  for (l = 0; l < 4; l++) {
    double rl = lo[l] * scale * (1 - 8 * U), ru = up[l] * scale * (1 + 8 * U);
    ok[l] = (t[l] >= 0x1p-1000) & (t[l] <= 0x1p1000) & (rl >= 0x1p-1000) & (ru <= DBL_MAX);
    /* t = fl(min - err) (NaN with a non-finite coefficient); sufficient_min's
     * lo = hv__down(t) <= t: when t is not > 0 the test fails there too */
    maybe[l] = t[l] > 0;
    lo[l] = rl; up[l] = ru;
  }
  return ok[0] & ok[1] & ok[2] & ok[3] & maybe[0] & maybe[1] & maybe[2] & maybe[3];
#endif
}

/* min (NaN when a coefficient is not finite) and max |.| of four nets in
 * lanes: min and max are exact in any order, and z - z is as in net_min (the
 * sum cannot overflow in the common range, so it is NaN exactly when a
 * coefficient is not finite, whatever the order): net_min's values */
HV__WIDE void hv__lanes_stats(const double *restrict N4, int nj, double *restrict st4) {
  double a[4], x[4], z[4];
  int i, l;
  for (l = 0; l < 4; l++) { a[l] = N4[l]; x[l] = fabs(N4[l]); z[l] = N4[l]; }
  for (i = 1; i < nj; i++)
    for (l = 0; l < 4; l++) {
      double p = N4[4 * i + l];
      a[l] = p < a[l] ? p : a[l];
      x[l] = fabs(p) > x[l] ? fabs(p) : x[l];
      z[l] += p;
    }
  for (l = 0; l < 4; l++) { st4[2 * l] = a[l] + (z[l] - z[l]); st4[2 * l + 1] = x[l]; }
}

static HV__INLINE void sufficient4(const hv__plan *pl, const double *N4, const double *err4, double scale,
                                   const int *use, int jmax, int *done, hv_result *res, const int nj,
                                   const int ncorner) {
  double lo[4], up[4];
  int ok[4], maybe[4], l, scale_ok = scale > 0x1p-900 && scale < 0x1p900; /* mul_down's range for f */
  lanes_sufficient(N4, nj, pl->corner, ncorner, err4, scale, lo, up, ok, maybe);
  if (scale_ok & use[0] & use[1] & use[2] & use[3] & ok[0] & ok[1] & ok[2] & ok[3] & maybe[0] & maybe[1] &
      maybe[2] & maybe[3] & !jmax) { /* the common case, what the loop below does then, without branches */
    for (l = 0; l < 4; l++) { valid_by_test(&res[l], lo[l], up[l], INFINITY); done[l] = 1; }
    return;
  }
  for (l = 0; l < 4; l++) {
    if (!use[l] || !maybe[l]) { done[l] = 0; continue; } /* !maybe: fails, as hv__sufficient would */
    if (ok[l] && scale_ok) {
      valid_by_test(&res[l], lo[l], up[l], INFINITY);
      done[l] = 1;
    } else done[l] = hv__sufficient(pl, N4 + l, 4, err4[l], scale, 0, &res[l]);
  }
  /* the same doubles as the one-element path: the same net, the same function */
  if (jmax)
    for (l = 0; l < 4; l++)
      if (done[l]) res[l].jmax_upper = hv__net_max_up(N4 + l, nj, 4, err4[l], scale, 0);
}

/* (the calls out of it, rare, leave the AVX state clean: GCC puts a
 * vzeroupper before each) */
HV__WIDE void hv__sufficient4(const hv__plan *pl, const double *N4, const double *err4, double scale,
                              const int *use, int jmax, int *done, hv_result *res) {
  switch (pl->jsp.n * 16 + pl->ncorner) { /* J spaces of the common types, and their corners */
  case 6 * 16 + 3: sufficient4(pl, N4, err4, scale, use, jmax, done, res, 6, 3); break;       /* tri6 */
  case 20 * 16 + 4: sufficient4(pl, N4, err4, scale, use, jmax, done, res, 20, 4); break;     /* tet10 */
  case 84 * 16 + 4: sufficient4(pl, N4, err4, scale, use, jmax, done, res, 84, 4); break;     /* tet20 */
  case 216 * 16 + 8: sufficient4(pl, N4, err4, scale, use, jmax, done, res, 216, 8); break;   /* hex27 */
  default: sufficient4(pl, N4, err4, scale, use, jmax, done, res, pl->jsp.n, pl->ncorner);
  }
}

/* hv__lanes_run with the sizes as constants: group by group, the front, the
 * test, and when all four lanes pass exactly what hv__sufficient4 stores then
 * (use = ok, jmax = 0, scale in range: its branch-free case) */
#define LANE_NX (27 * 3) /* the largest node and net arrays of a type with a 4-lane kernel (hex27) */
#define LANE_NJ 256      /* and J space (hex27: 216) */
/* The number of groups of four from element e0 (at most ngroup) before the
 * first with an element not of type gt or not of nn nodes: four groups
 * tested at once (a loop that vectorises: about one instruction an element
 * instead of eight group by group; lanes_run asks four groups at a time, since
 * its runs are often short), group by group when one fails or fewer are
 * asked */
static HV__INLINE int other_elems(const int *restrict ty, const size_t *restrict cp, int gt, size_t nn,
                                   const int k) {
  int i, bad = 0;
  for (i = 0; i < k; i++) bad |= (ty[i] != gt) | (cp[i + 1] - cp[i] != nn);
  return bad;
}
static HV__INLINE long long uniform_groups(const hv_mesh *m, long long e0, long long ngroup, int gt, size_t nn) {
  const int *ty = m->gmsh_type + e0;
  const size_t *cp = m->conn_ptr + e0;
  long long g = 0;
  for (; g + 4 <= ngroup && !other_elems(ty + 4 * g, cp + 4 * g, gt, nn, 16); g += 4) continue;
  for (; g < ngroup && !other_elems(ty + 4 * g, cp + 4 * g, gt, nn, 4); g++) continue;
  return g;
}

static HV__INLINE long long lanes_run(const hv__plan *pl, const hv_mesh *m, long long e0, long long ngroup,
                                      hv_result *res, double *restrict N4, double *restrict err4,
                                      int *restrict ok, int *have, const int n, const int nn, const int ncp,
                                      const int nj, const int ncorner) {
  double X4[4 * LANE_NX], Q4[4 * LANE_NX], lo[4], up[4];
  int oks[4], maybe[4], l, gt = m->gmsh_type[e0];
  long long g, uni = 0; /* groups 0 .. uni - 1 are of type gt and nn nodes */
  const double scale = pl->scale0[1];
  *have = 0;
  if (!(scale > 0x1p-900 && scale < 0x1p900) || nn * n > LANE_NX || ncp * n > LANE_NX || nj > LANE_NJ) return 0;
  for (g = 0; g < ngroup; g++) {
    const long long e = e0 + 4 * g;
    const size_t *cp = m->conn_ptr + e;
    const size_t *cn[4];
    if (g == uni && (uni += uniform_groups(m, e, ngroup - g < 4 ? ngroup - g : 4, gt, (size_t)nn)) == g) break;
#ifdef __GNUC__
    /* the nodes of the group 2 groups ahead, both ends of each: a node's 16 or
     * 24 bytes at a 24-byte stride cross a cache line for 1 in 8 nodes in 2D
     * and 3 in 8 in 3D, and the second line was a miss at the load (2 groups
     * ahead measured a little better than 4 with both ends) */
    if ((size_t)e + 12 <= m->nelem && m->conn_ptr[e + 12] - m->conn_ptr[e + 8] == 4 * (size_t)nn) {
      const size_t *pf = m->conn + m->conn_ptr[e + 8];
      int i;
#pragma GCC unroll 128
      for (i = 0; i < 4 * nn; i++) {
        __builtin_prefetch(m->xyz + 3 * pf[i]);
        __builtin_prefetch(m->xyz + 3 * pf[i] + (n - 1));
      }
    }
#endif
    for (l = 0; l < 4; l++) cn[l] = m->conn + cp[l];
    /* (the two calls, each all four lanes' flags) */
    if (!(lanes_front(pl, m->xyz, cn, X4, Q4, N4, err4, ok, n, nn, ncp) &
          lanes_sufficient(N4, nj, pl->corner, ncorner, err4, scale, lo, up, oks, maybe))) {
      *have = 1; break; /* this group's front is in N4, err4, ok */
    }
#pragma GCC unroll 4
    for (l = 0; l < 4; l++) valid_by_test(&res[4 * g + l], lo[l], up[l], INFINITY);
  }
  return g;
}

HV__WIDE long long hv__lanes_run(const hv__plan *pl, const hv_mesh *m, long long e0, long long ngroup,
                                 hv_result *res, double *N4, double *err4, int *ok, int *have) {
  *have = 0;
  if (!pl->kernel4 || m->basis) return 0;
  switch (lanes_kind(pl)) {
  case 1: return lanes_run(pl, m, e0, ngroup, res, N4, err4, ok, have, 2, 6, 6, 6, 3);
  case 2: return lanes_run(pl, m, e0, ngroup, res, N4, err4, ok, have, 3, 10, 10, 20, 4);
  case 3: return lanes_run(pl, m, e0, ngroup, res, N4, err4, ok, have, 3, 20, 20, 84, 4);
  case 4: return lanes_run(pl, m, e0, ngroup, res, N4, err4, ok, have, 3, 27, 27, 216, 8);
  default:
    return pl->n == 2 ? lanes_run(pl, m, e0, ngroup, res, N4, err4, ok, have, 2, pl->nnodes, pl->cp.n, pl->jsp.n,
                                  pl->ncorner)
                      : lanes_run(pl, m, e0, ngroup, res, N4, err4, ok, have, 3, pl->nnodes, pl->cp.n, pl->jsp.n,
                                  pl->ncorner);
  }
}

static int check_args(hv_workspace *ws, const hv_elemtype *t, const double *xyz,
                      const double *w, const hv__plan **pl) {
  if (!ws || !t || !xyz) return HV_EINVAL;
  if (!hv__basis_valid(t->basis)) return HV_EINVAL;
  if (w && t->basis != HV_BEZIER) return HV_EINVAL;
  int rc = hv__plan_get(ws->ctx, t, w != NULL, pl);
  if (rc && rc != HV_EUNSUPPORTED) return rc; /* a plan that could not be built (memory) */
  if (!*pl || (hv__basis_gl(t->basis) && !hv__gl_find((*pl)->gt->gmsh, t->basis))) return HV_EUNSUPPORTED;
  return 0;
}

int hv_control_coefficients(hv_workspace *ws, const hv_elemtype *t, const double *xyz,
                            const double *w, double *coef, int *ncoef, double *err) {
  const hv__plan *pl;
  double scale;
  int sexp;
  int rc = check_args(ws, t, xyz, w, &pl);
  if (rc) return rc;
  if (!ncoef || (coef && !err)) return HV_EINVAL;
  if (hv__basis_gl(t->basis)) return HV_EUNSUPPORTED; /* a float net of its own: hv_certify */
  if (!coef) { *ncoef = pl->jsp.n; return 0; }
  if (*ncoef < pl->jsp.n) return HV_EINVAL;
  *ncoef = pl->jsp.n;
  if ((rc = grow_buf(ws, hv__jacobian_work(pl) + 8))) return rc;
  rc = hv__jacobian_d(pl, t->basis != HV_BEZIER, xyz, w, coef, err, &scale, &sexp, ws->buf);
  return rc > 0 ? HV_EINVAL : rc;
}

int hv_certify(hv_workspace *ws, const hv_elemtype *t, const double *xyz,
               const double *w, const hv_options *opt_in, hv_result *res) {
  const hv__plan *pl;
  int rc = check_args(ws, t, xyz, w, &pl);
  if (rc) return rc;
  if (!res) return HV_EINVAL;
  if ((rc = hv__fpenv_check())) return rc;
  if (hv__basis_gl(t->basis)) return hv__certify_gl(ws, pl, t->basis, xyz, opt_in, res);
  return hv__certify_plan(ws, pl, t->basis != HV_BEZIER, xyz, w, opt_in, res);
}

int hv_certify_surface(hv_workspace *ws, const hv_elemtype *t, const double *xyz,
                       const hv_options *opt, hv_result *res) {
  const hv__plan *pl;
  int rc;
  if (!ws || !t || !xyz || !res) return HV_EINVAL;
  if (!hv__basis_valid(t->basis)) return HV_EINVAL;
  if (hv_shape_dim(t->shape) != 2) return HV_EINVAL;
  if ((rc = hv__plan_get(ws->ctx, t, 2, &pl))) return rc; /* HV_EUNSUPPORTED, or memory */
  if (hv__basis_gl(t->basis) && !hv__gl_find(pl->gt->gmsh, t->basis)) return HV_EUNSUPPORTED;
  if ((rc = hv__fpenv_check())) return rc;
  if (hv__basis_gl(t->basis)) return hv__certify_gl(ws, pl, t->basis, xyz, opt, res);
  return hv__certify_plan(ws, pl, t->basis != HV_BEZIER, xyz, NULL, opt, res);
}

/* an element whose input decides nothing (non-finite coordinates, bad
 * weights: st, an hv_status): undecided, nothing proved */
static int undecided_input(hv_result *res, int st) {
  memset(res, 0, sizeof *res);
  res->jmin_lower = -INFINITY; res->jmin_upper = INFINITY; res->jmax_upper = INFINITY;
  res->verdict = HV_UNDECIDED; res->status = st;
  return 0;
}

/* Gauss-Lobatto nodes (gl.c): the float net with its proved delta, then the
 * loop in floating point only (no exact net exists) */
int hv__certify_gl(hv_workspace *ws, const hv__plan *pl, int basis, const double *xyz, const hv_options *opt_in,
                   hv_result *res) {
  const hv__gl_type *g = hv__gl_find(pl->gt->gmsh, basis);
  double Q[(HV__GL_MAXN + 1) * 3], xb[HV__GL_MAXN * 3], delta[3], err, *N;
  hv_options opt;
  int rc, st, shift;
  if (!g) return HV_EUNSUPPORTED;
  if (opt_in) opt = *opt_in; else hv_options_default(&opt);
  if (hv__options_check(&opt)) return HV_EINVAL;
  opt.exact = HV_EXACT_NEVER;
  if ((rc = grow_buf(ws, hv__jacobian_work(pl) + 2 * (size_t)pl->jsp.n))) return rc;
  N = ws->buf + hv__jacobian_work(pl);
  st = hv__gl_net(pl, g, xyz, Q, delta, &shift, xb);
  if (st < 0) return st;
  if (st > 0) return undecided_input(res, st);
  hv__net_d(pl, Q, delta, N, &err, ws->buf);
  return hv__certify_net(ws, pl, 0, xb, NULL, NULL, &opt, N, err, hv__scale0(pl, 0), -shift, NULL, res);
}

int hv__certify_plan(hv_workspace *ws, const hv__plan *pl, int lagrange, const double *xyz,
                     const double *w, const hv_options *opt_in, hv_result *res) {
  int rc, st;
  double err, scale, *N;
  int sexp;
  if ((rc = grow_buf(ws, hv__jacobian_work(pl) + 2 * (size_t)pl->jsp.n))) return rc;
  N = ws->buf + hv__jacobian_work(pl);
  st = hv__jacobian_d(pl, lagrange, xyz, w, N, &err, &scale, &sexp, ws->buf);
  if (st > 0) return undecided_input(res, st);
  return hv__certify_net(ws, pl, lagrange, xyz, w, NULL, opt_in, N, err, scale, sexp, NULL, res);
}

/* Most invalid elements are invalid at a corner of the element, and most of
 * them tangled (a corner with J > 0 too): the first pop of loop_d on the root
 * (err, depth 0, lower = dkey(down(min N - err)), nothing stuck, so
 * fmin(lower, stuck_lower) = lower), its corner loop and its LOOP_INVALID end,
 * classify_d's first line (L->pos, or no classification: tangled) and
 * hv__certify_net's result, step for step, without the search's set-up (its
 * slots, heap and root copy: ~1000 instructions an element, 18 % of the
 * certification of the P2 tet benchmark, whose 3.9 % invalid elements all end
 * there).  Returns 1 with res filled as hv__certify_net fills it, or 0 with res
 * untouched (the search then finds the same corners first). */
/* (root_corner, below, is this and the witness's physical point.)  Its test
 * and result on a net of stride `stride` (tested, when given: its min, as
 * net_min finds it) */
static int root_corner_net(const hv__plan *pl, const double *N, int stride, double err, double scale, int sexp,
                           const double *tested, const hv_options *opt, hv_result *res) {
  double upper = INFINITY, amax, rmin;
  int pos = 0, amb = 0, strict = 0;
  int neg = corner_scan(pl, N, stride, err, 0, &upper, &pos, &amb, &strict); /* strict_only is 0 in the search */
  node_t root;
  if (neg < 0 || !(pos || !opt->classify)) return 0;
  rmin = tested ? tested[0] : net_min(N, pl->jsp.n, &amax); /* (stride 1 without tested: the callers) */
  memset(res, 0, sizeof *res);
  res->verdict = HV_INVALID;
  res->status = HV_ST_TANGLED;
  res->subdomains = 1;
  res->jmin_lower = mul_down(dkey(hv__down(rmin - err)), scale, sexp);
  res->jmin_upper = mul_up(upper, scale, sexp);
  res->jmax_upper = opt->jmax ? hv__net_max_up(N, pl->jsp.n, stride, err, scale, sexp) : INFINITY;
  root_geometry(pl, &root);
  corner_point(pl, &root, neg, res->witness_ref);
  return 1;
}

static int root_corner(const hv_workspace *ws, const hv__plan *pl, int lagrange, const double *xyz,
                       const double *w, const hv__netsrc *src, const double *N, double err, double scale,
                       int sexp, const double *tested, const hv_options *opt, hv_result *res) {
  if (!root_corner_net(pl, N, 1, err, scale, sexp, tested, opt, res)) return 0;
  if (src) src->point(src, res->witness_ref, res->witness_xyz);
  else physical_point(ws, pl, lagrange, xyz, w, res->witness_ref, res->witness_xyz);
  return 1;
}

int hv__root_corner_lane(const hv__plan *pl, const double *N, int stride, double err, double scale,
                         const double *tested, const hv_options *opt, hv_result *res) {
  hv_options d;
  hv_result r;
  int i;
  if (!opt) { hv_options_default(&d); opt = &d; }
  if (!tested || opt->exact == HV_EXACT_ALWAYS || !root_corner_net(pl, N, stride, err, scale, 0, tested, opt, &r))
    return -1;
  if ((i = vertex_node(pl, r.witness_ref)) < 0) return -1; /* (physical_point's other cases: not here) */
  *res = r;
  return i;
}

int hv__certify_net(hv_workspace *ws, const hv__plan *pl, int lagrange, const double *xyz,
                    const double *w, const hv__netsrc *src, const hv_options *opt_in,
                    const double *Nin, double err, double scale, int sexp, const double *tested,
                    hv_result *res) {
  hv_options opt;
  loop_t L;
  int rc, nj, out;
  double *N;
  if (opt_in) opt = *opt_in; else hv_options_default(&opt);
  if (hv__options_check(&opt)) return HV_EINVAL;
#ifndef HV_HAVE_GMP
  if (opt.exact == HV_EXACT_ALWAYS) return HV_ENOGMP;
  opt.exact = HV_EXACT_NEVER;
#endif
  if (opt.exact != HV_EXACT_ALWAYS && !tested && hv__sufficient(pl, Nin, 1, err, scale, sexp, res)) {
    if (opt.jmax) res->jmax_upper = hv__net_max_up(Nin, pl->jsp.n, 1, err, scale, sexp);
    return 0;
  }
  if (opt.exact != HV_EXACT_ALWAYS && root_corner(ws, pl, lagrange, xyz, w, src, Nin, err, scale, sexp, tested,
                                                 &opt, res)) return 0;
  memset(res, 0, sizeof *res);
  res->jmin_lower = -INFINITY; res->jmin_upper = INFINITY;
  nj = pl->jsp.n;
  /* the float net bounds it on either path; only on request (hv_options.jmax):
   * it costs a pass over the net, 7 % of the fastest path's instructions */
  res->jmax_upper = opt.jmax ? hv__net_max_up(Nin, nj, 1, err, scale, sexp) : INFINITY;
  /* the slow path keeps N (and -N for classification) in the workspace */
  if ((rc = grow_buf(ws, hv__jacobian_work(pl) + 2 * (size_t)nj))) return rc;
  N = ws->buf + hv__jacobian_work(pl);
  if (N != Nin) memcpy(N, Nin, sizeof(double) * nj);
  memset(&L, 0, sizeof L);
  L.pl = pl; L.ws = ws; L.opt = &opt; L.nj = nj;
  out = LOOP_ESCALATE;
  if (opt.exact != HV_EXACT_ALWAYS) {
    out = loop_d(&L, N, err, opt.exact == HV_EXACT_AUTO, tested);
    if (out < 0) return out;
  }
  if (out != LOOP_ESCALATE) {
    res->subdomains = L.count;
    res->jmin_lower = mul_down(L.lower, scale, sexp);
    res->jmin_upper = mul_up(L.upper, scale, sexp);
    if (out == LOOP_VALID) { res->verdict = HV_VALID; res->status = HV_ST_OK; }
    else if (out == LOOP_UNDECIDED) {
      res->verdict = HV_UNDECIDED; res->status = undecided_status(&L);
    } else {
      res->verdict = HV_INVALID;
      memcpy(res->witness_ref, L.witness, sizeof L.witness);
      res->status = classify_d(&L, N, err, &opt, lagrange, xyz, w, src);
      if (res->status < 0) return res->status;
    }
  }
#ifdef HV_HAVE_GMP
  else {
    /* exact path: integers, no rounding anywhere */
    int i, allzero = 1;
    double fz;
    int fze;
    mpz_t *ZN;
    if ((rc = exact_net(ws, pl, lagrange, xyz, w, src, &ZN, &fz, &fze))) return rc;
    for (i = 0; i < nj; i++) if (mpz_sgn(ZN[i])) allzero = 0;
    res->exact = 1;
    L.fz = fz; L.fze = fze;
    out = loop_z(&L, ZN);
    if (out < 0) return out;
    res->subdomains = L.count;
    res->jmin_lower = L.lower; /* already in units of J (zbound) */
    res->jmin_upper = L.upper;
    if (out == LOOP_VALID) { res->verdict = HV_VALID; res->status = HV_ST_OK; }
    else if (out == LOOP_UNDECIDED) { res->verdict = HV_UNDECIDED; res->status = undecided_status(&L); }
    else {
      res->verdict = HV_INVALID;
      memcpy(res->witness_ref, L.witness, sizeof L.witness);
      if (allzero) res->status = HV_ST_COLLAPSED;
      else {
        res->status = classify_z(&L, ZN, &opt);
        if (res->status < 0) return res->status;
      }
    }
  }
#endif
  if (res->verdict == HV_INVALID) {
    if (src) src->point(src, res->witness_ref, res->witness_xyz);
    else physical_point(ws, pl, lagrange, xyz, w, res->witness_ref, res->witness_xyz);
  }
  return 0;
}
