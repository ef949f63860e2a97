/* Control coefficients of the sign polynomial in double precision, with a
 * proved bound on their error.
 *
 * Pipeline (plan built in elements.c):
 *   1. normalise: X_j = 2^s_c (x_j - x_0) per component c (one rounding: the
 *      subtraction; the power of two is exact); s_c = 0 unless max_j |X_j[c]|
 *      is outside [2^-60, 2^60], else it brings that maximum into [1, 2).
 *      Rational: Q_j = (w_j X_j, w_j) with w scaled by a power of two.
 *   2. Lagrange -> Bezier: Q = A X with the integer matrix A = den * M^-1.
 *   3. derivative vectors in the scaled Bernstein basis (coefficient times its
 *      multinomial, so that products are plain convolutions):
 *      D_v[b] = C_b (Q[b + e_c] - Q[b + e_0]).
 *   4. determinant by products of Bernstein sums: k = 2 det2; k = 3 cross then
 *      dot; k = 4 two bivectors then their contraction.
 *   5. N_g = b_g / C_g, the Bernstein coefficients of J (times a positive
 *      constant returned in *scale).
 *
 * Error bound, in two parts.
 * (a) Input error.  The computed control net Q^ differs from the exact one Q
 *     by at most delta_c per component c: Lagrange, delta_c = gamma_{m+1}
 *     rowmax |A| Xmax_c (one rounding in the translation, an m-term sum;
 *     conv_gamma); Bezier, gamma_1 Xmax_c (the translation); rational,
 *     2 gamma_2 Qmax_c for the spatial components (translation, product by w)
 *     and 0 for the weights (scaled by a power of two: exact unless a weight
 *     underflows, which control_net detects, and then err = inf: nothing is
 *     claimed in double).
 * (b) Rounding in steps 3-5.  Every N_g is a polynomial in the Q_j[c],
 *     multilinear with one factor of every component c (the determinant is
 *     multilinear in rows), and the circuit computes it with +, -, x only.
 *     Expanding fl(a op b) = (a op b)(1 + d), |d| <= u = 2^-53, the computed
 *     value is a sum of the circuit's monomials each multiplied by at most K
 *     factors (1 + d), K counting the roundings on the paths from its leaves to
 *     the root (a product adds the counts of both operands).  So
 *         |N^_g - N_g(Q^)| <= gamma_K G prod_c Qmax_c,  gamma_K = K u / (1 - K u),
 *     with G = max_g of the circuit run on absolute values at every |Q| = 1.
 *     And since the coefficients of the monomials sum in absolute value to at
 *     most G, |N_g(Q^) - N_g(Q)| <= G (prod_c (Qmax_c + delta_c) - prod_c Qmax_c).
 * err = G (gamma_K prod Qmax + prod (Qmax + delta) - prod Qmax), computed
 * without cancellation and inflated by (1 + 16u) for its own roundings.
 * Underflow breaks the relative model: each underflowing operation errs by at
 * most 2^-1075 absolutely, there are fewer than 2^40 operations, and no value
 * is multiplied by more than 2^220 afterwards (per-component input maxima in
 * [2^-60, 2^60], else scaled into [1, 2); products of at most 4 of them and of
 * the integer weights, below 2^20): the absolute term 2^-800 covers them all,
 * and it is negligible next to any J built from such inputs (>= 2^-240 for a
 * non-degenerate element). */
#include <float.h>
#include <math.h>
#include <string.h>
#include "internal.h"


size_t hv__jacobian_work(const hv__plan *pl) {
  if (pl->work) return pl->work;
  size_t n = (size_t)pl->nnodes * 4 + (size_t)pl->cp.n * 4;
  int v;
  for (v = 0; v < pl->k; v++) n += (size_t)pl->dsp[v].n * 4;
  n += (size_t)pl->s12sp.n * 6 + (size_t)pl->s23sp.n * 6;
  return n;
}

/* Steps 1-2: normalized control net Q (cp order, k components per point).
 * Returns 0 or a positive status; *shift = total power of two applied to S. */
static int control_net(const hv__plan *pl, const double *xyz, const double *w, int lagrange,
                       double *Q, int *shift, double *X, double *xmax, int *wlost) {
  int n = pl->n, k = pl->k, nn = pl->nnodes, i, c, j;
  int s[3] = {0, 0, 0}, t = 0;
  double xm[3] = {0, 0, 0};
  if (w) {
    double wm = 0;
    for (i = 0; i < nn; i++) {
      if (!isfinite(w[i]) || !(w[i] > 0)) return HV_ST_BADWEIGHT;
      if (w[i] > wm) wm = w[i];
    }
    int e; frexp(wm, &e); t = 1 - e;
  }
  /* X = x - x_0 (stored as it is computed); a non-finite coordinate makes some
   * difference non-finite (x_0 too: all of them) */
  for (c = 0; c < n; c++) {
    double m = 0, x0 = xyz[c];
    if (!isfinite(x0)) return HV_ST_NONFINITE;
    X[c] = 0;
    for (i = 1; i < nn; i++) {
      double d = xyz[i * n + c] - x0, a = fabs(d);
      if (!(a <= DBL_MAX)) return HV_ST_NONFINITE; /* NaN, infinite, or overflow of the difference */
      X[i * k + c] = d;
      if (a > m) m = a;
    }
    /* scale by a power of two only when the range is extreme: within
     * [2^-60, 2^60] the bound below holds as it is (see HV__TINY, internal.h) */
    if (m > 0 && (m < 0x1p-60 || m > 0x1p60)) { int e; frexp(m, &e); s[c] = 1 - e; }
    xm[c] = m;
  }
  /* the rare cases: powers of two (ldexp: the same rounding as a product by
   * 2^s, and safe for any s), then the weights */
  int unit = !w;
  for (c = 0; c < n; c++) unit &= s[c] == 0;
  for (c = 0; c < n; c++) xmax[c] = s[c] ? ldexp(xm[c], s[c]) : xm[c];
  if (!unit)
    for (i = 0; i < nn; i++) {
      for (c = 0; c < n; c++) if (s[c]) X[i * k + c] = ldexp(X[i * k + c], s[c]);
      if (w) {
        /* exact unless it underflows (a weight 2^1022 times smaller than the
         * largest): then the bound's "0 for the weights" would be false, and
         * the float path claims nothing (*wlost) */
        double wi = ldexp(w[i], t);
        if (ldexp(wi, -t) != w[i]) *wlost = 1;
        for (c = 0; c < n; c++) X[i * k + c] *= wi;
        X[i * k + n] = wi;
      }
    }
  /* Q in control-net order (the generated kernel does it for common types) */
  if (lagrange && pl->kernel) {
    /* done with N in hv__jacobian_d */
  } else if (lagrange) {
    const hv__gmsh_type *g = pl->gt;
    for (i = 0; i < pl->ncp; i++) {
      double *q = Q + (size_t)pl->cp_of_row[i] * k;
      for (c = 0; c < k; c++) q[c] = 0;
      for (j = g->conv_ptr[i]; j < g->conv_ptr[i + 1]; j++) {
        const double a = g->conv_val[j], *x = X + (size_t)g->conv_col[j] * k;
        for (c = 0; c < k; c++) q[c] += a * x[c];
      }
    }
  } else {
    for (i = 0; i < nn; i++) memcpy(Q + (size_t)pl->cp_of_row[i] * k, X + (size_t)i * k, sizeof(double) * k);
  }
  if (pl->surface) {
    /* row cp.n: D n0 with the coordinates' powers of two D (det[D x_xi,
     * D x_eta, D n0] = det(D) n . n0): exact unless it leaves the normal range,
     * and then nothing is claimed in double (*wlost) */
    double n0[3];
    if (hv__surface_normal(pl, xyz, n0)) return HV_ST_NONFINITE;
    for (c = 0; c < 3; c++) {
      double v = s[c] ? ldexp(n0[c], s[c]) : n0[c];
      if (s[c] && ldexp(v, -s[c]) != n0[c]) *wlost = 1;
      Q[(size_t)pl->cp.n * k + c] = v;
    }
  }
  *shift = s[0] + s[1] + s[2] + (w ? t * (n + 1) : 0);
  return 0;
}

/* When the vertex normal is 0 (a triangle's vertices, or a quad's diagonals,
 * on one line) while the element itself may be a fine curved patch, n0 is the
 * Newell normal of the polygon of its boundary nodes (control points), taken
 * in order around the reference element's boundary: sum over the polygon of
 * (y_i x y_(i+1)), y = (x - x_0) 2^-e with one power of two that brings the
 * largest |y| into [1/2, 1) (no overflow; an underflow only changes which
 * vector it is).  That is twice the polygon's vector area, and the element's
 * own vector area (1/2 of the integral of x x dx along its boundary curve) in
 * the limit: the natural "average normal".  Any n0 the float and exact paths
 * share is sound (it is exact data to both); this one is 0 only when every
 * boundary node lies on one line. */
static void boundary_normal(const hv__plan *pl, const double *xyz, double n0[3]) {
  /* the boundary walked from each corner along its side, lattice steps of
   * 1/p: triangles (0,0) (p,0) (0,p), quadrilaterals (0,0) (p,0) (p,p) (0,p) */
  static const int corner[2][4][2] = {{{0, 0}, {1, 0}, {0, 1}}, {{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
  static const int step[2][4][2] = {{{1, 0}, {-1, 1}, {0, -1}}, {{1, 0}, {0, 1}, {-1, 0}, {0, -1}}};
  const hv__gmsh_type *g = pl->gt;
  int p = g->order, q = pl->shape != HV_TRI, nb = 0, s, t, i, j, c, e = 0, idx[4 * 16];
  double m = 0, y[4 * 16][3];
  for (s = 0; s < 3 + q; s++)
    for (t = 0; t < p; t++) {
      int a = p * corner[q][s][0] + t * step[q][s][0], b = p * corner[q][s][1] + t * step[q][s][1];
      for (j = 0; j < g->nnodes; j++)
        if (g->lattice[2 * j] == a && g->lattice[2 * j + 1] == b) break;
      if (j == g->nnodes || nb == 4 * 16) return; /* not reached: every boundary lattice point is a node */
      idx[nb++] = j;
    }
  for (i = 0; i < nb; i++)
    for (c = 0; c < 3; c++) {
      y[i][c] = xyz[3 * idx[i] + c] - xyz[c];
      if (fabs(y[i][c]) > m) m = fabs(y[i][c]);
    }
  if (!(m > 0) || !(m <= DBL_MAX)) return; /* all on x_0 (n0 stays 0), or not finite (checked before) */
  frexp(m, &e);
  for (i = 0; i < nb; i++) for (c = 0; c < 3; c++) y[i][c] = ldexp(y[i][c], -e);
  for (c = 0; c < 3; c++) n0[c] = 0;
  for (i = 0; i < nb; i++) {
    const double *a = y[i], *b = y[(i + 1) % nb];
    n0[0] += a[1] * b[2] - a[2] * b[1];
    n0[1] += a[2] * b[0] - a[0] * b[2];
    n0[2] += a[0] * b[1] - a[1] * b[0];
  }
  /* the largest component into [1/2, 1): exact, and keeps n . n0's products
   * clear of underflow as the vertex normal's power of two does */
  m = fmax(fabs(n0[0]), fmax(fabs(n0[1]), fabs(n0[2])));
  if (m > 0) { frexp(m, &e); for (c = 0; c < 3; c++) n0[c] = ldexp(n0[c], -e); }
}

int hv__surface_normal(const hv__plan *pl, const double *xyz, double n0[3]) {
  const double *a = xyz, *b, *c0, *d;
  double e[3], f[3], v[3];
  int i, E[3], emax = INT32_MIN, safe = 1;
  if (pl->shape == HV_TRI) { b = xyz + 3; c0 = xyz; d = xyz + 6; } /* e = x1 - x0, f = x2 - x0 */
  else { b = xyz + 6; c0 = xyz + 3; d = xyz + 9; }                 /* e = x2 - x0, f = x3 - x1 */
  for (i = 0; i < 3; i++) {
    e[i] = b[i] - a[i]; f[i] = d[i] - c0[i];
    if (!(fabs(e[i]) <= DBL_MAX && fabs(f[i]) <= DBL_MAX)) return HV_ST_NONFINITE;
  }
  /* n0_i = e_j f_k - e_k f_j as v_i 2^E_i, from the mantissas (the same
   * roundings as the plain products and difference, but none of them can
   * underflow or overflow); plain doubles when they are normal, else all
   * three times the same power of two (n . n0 keeps its sign): a valid
   * triangle of size 1e-170 had n0 = 0 ("collapsed"), one of size 1e155
   * n0 = inf ("non-finite") */
  for (i = 0; i < 3; i++) {
    int j = (i + 1) % 3, k = (i + 2) % 3, x1, x2, y1, y2;
    double p = frexp(e[j], &x1) * frexp(f[k], &x2), q = frexp(e[k], &y1) * frexp(f[j], &y2);
    int P = x1 + x2, Q = y1 + y2;
    E[i] = p == 0 ? Q : q == 0 ? P : (P > Q ? P : Q);
    v[i] = ldexp(p, P - E[i]) - ldexp(q, Q - E[i]); /* |v| < 2; exact shifts unless negligible */
    if (v[i] != 0) {
      double t = fabs(ldexp(v[i], E[i]));
      safe &= t >= DBL_MIN && t <= DBL_MAX;
      if (E[i] > emax) emax = E[i];
    }
  }
  for (i = 0; i < 3; i++) n0[i] = v[i] == 0 ? 0 : ldexp(v[i], safe ? E[i] : E[i] - emax);
  if (n0[0] == 0 && n0[1] == 0 && n0[2] == 0) boundary_normal(pl, xyz, n0);
  return 0;
}

/* qmax[c]: max |Q^| ; delta[c]: bound on |Q^ - Q| (part (a) above) */
static void input_bounds(const hv__plan *pl, const double *Q, const double *xmax, int lagrange, int rational,
                         double *qmax, double *delta) {
  int n = pl->n, k = pl->k, ncp = pl->cp.n, i, c;
  for (c = 0; c < k; c++) {
    double m = 0, xm = c < n ? xmax[c] : 0; /* max |X| over the nodes (exact) */
    for (i = 0; i < ncp; i++) if (fabs(Q[i * k + c]) > m) m = fabs(Q[i * k + c]);
    qmax[c] = m;
    if (rational) delta[c] = c < n ? 2 * (2 * 0x1p-53 / (1 - 2 * 0x1p-53)) * m : 0;
    else if (lagrange) delta[c] = pl->conv_gamma * xm;
    else delta[c] = 0x1p-53 / (1 - 0x1p-53) * xm;
  }
}

static void deriv(const hv__plan *pl, int v, const double *restrict Q, double *restrict D) {
  int k = pl->k, t, c;
  const int *pp = pl->dplus[v], *pm = pl->dminus[v];
  const double *wt = pl->dwt[v];
  for (t = 0; t < pl->dsp[v].n; t++) {
    const double *a = Q + (size_t)pp[t] * k;
    if (pm[t] >= 0) {
      const double *b = Q + (size_t)pm[t] * k;
      for (c = 0; c < k; c++) D[t * k + c] = wt[t] * (a[c] - b[c]);
    } else {
      for (c = 0; c < k; c++) D[t * k + c] = wt[t] * a[c];
    }
  }
}

/* bivector a ^ b of two vectors of R^4: components 01 02 03 12 13 23 */
static inline void wedge4(const double *restrict a, const double *restrict b, double *restrict o) {
  o[0] += a[0] * b[1] - a[1] * b[0];
  o[1] += a[0] * b[2] - a[2] * b[0];
  o[2] += a[0] * b[3] - a[3] * b[0];
  o[3] += a[1] * b[2] - a[2] * b[1];
  o[4] += a[1] * b[3] - a[3] * b[1];
  o[5] += a[2] * b[3] - a[3] * b[2];
}

double hv__scale0(const hv__plan *pl, int lagrange) {
  return lagrange ? pl->scale0[1] : pl->scale0[0];
}

/* Steps 3-5: derivative vectors, products, division, from the control net Q. */
static void products_d(const hv__plan *pl, const double *Q, double *N, double *p) {
  int k = pl->k, v, i, j, c;
  double *D[HV__MAXK], *S = NULL, *B = NULL;
  for (v = 0; v < k; v++) { D[v] = p; p += (size_t)pl->dsp[v].n * k; deriv(pl, v, Q, D[v]); }
  for (c = 0; c < pl->jsp.n; c++) N[c] = 0;
  if (k == 2) {
    const int *o = pl->p01.out;
    for (i = 0; i < pl->p01.na; i++) {
      const double *a = D[0] + 2 * i;
      for (j = 0; j < pl->p01.nb; j++) {
        const double *b = D[1] + 2 * j;
        N[o[i * pl->p01.nb + j]] += a[0] * b[1] - a[1] * b[0];
      }
    }
  } else if (k == 3) {
    S = p;
    memset(S, 0, sizeof(double) * 3 * (size_t)pl->s12sp.n);
    const int *o = pl->p12.out;
    for (i = 0; i < pl->p12.na; i++) {
      const double *a = D[1] + 3 * i;
      for (j = 0; j < pl->p12.nb; j++) {
        const double *b = D[2] + 3 * j;
        double *s = S + 3 * o[i * pl->p12.nb + j];
        s[0] += a[1] * b[2] - a[2] * b[1];
        s[1] += a[2] * b[0] - a[0] * b[2];
        s[2] += a[0] * b[1] - a[1] * b[0];
      }
    }
    o = pl->p0.out;
    for (i = 0; i < pl->p0.na; i++) {
      const double *a = D[0] + 3 * i;
      for (j = 0; j < pl->p0.nb; j++) {
        const double *s = S + 3 * j;
        N[o[i * pl->p0.nb + j]] += a[0] * s[0] + a[1] * s[1] + a[2] * s[2];
      }
    }
  } else {
    S = p; B = S + 6 * (size_t)pl->s12sp.n;
    memset(S, 0, sizeof(double) * 6 * (size_t)(pl->s12sp.n + pl->s23sp.n));
    for (i = 0; i < pl->p01.na; i++)
      for (j = 0; j < pl->p01.nb; j++)
        wedge4(D[0] + 4 * i, D[1] + 4 * j, S + 6 * pl->p01.out[i * pl->p01.nb + j]);
    for (i = 0; i < pl->p23.na; i++)
      for (j = 0; j < pl->p23.nb; j++)
        wedge4(D[2] + 4 * i, D[3] + 4 * j, B + 6 * pl->p23.out[i * pl->p23.nb + j]);
    /* det[a b c d] = A01 B23 - A02 B13 + A03 B12 + A12 B03 - A13 B02 + A23 B01 */
    const int *o = pl->p0.out;
    for (i = 0; i < pl->p0.na; i++) {
      const double *a = S + 6 * i;
      for (j = 0; j < pl->p0.nb; j++) {
        const double *b = B + 6 * j;
        N[o[i * pl->p0.nb + j]] += a[0] * b[5] - a[1] * b[4] + a[2] * b[3] + a[3] * b[2] - a[4] * b[1] + a[5] * b[0];
      }
    }
  }
  for (c = 0; c < pl->jsp.n; c++) N[c] /= pl->jdiv[c];
}

/* the bound of part (b) from qmax and delta (see the header of this file) */
static inline double bound(const hv__plan *pl, const double *qmax, const double *delta) {
  double pq = 1, dp = 0;
  int c;
  /* prod (q + d) - prod q = sum of positive terms: dp = dp (q_c + d_c) + p d_c */
  for (c = 0; c < pl->k; c++) { dp = dp * (qmax[c] + delta[c]) + pq * delta[c]; pq *= qmax[c]; }
  return hv__bound_of(pl, pq, dp);
}

/* The bound for a surface: every monomial of S = det[D0, D1, n0] is
 * D0[c1] D1[c2] n0[c3] with {c1, c2, c3} = {0, 1, 2}, hence at most
 * max over the permutations of qmax_c1 qmax_c2 |n0|_c3 (n0 exact: no delta);
 * so part (b) of the header holds with prod_c qmax_c replaced by that
 * maximum pq, and part (a) with dp = max over the permutations of
 * ((qmax_c1 + delta_c1)(qmax_c2 + delta_c2) - qmax_c1 qmax_c2) |n0|_c3
 * (computed as a sum of positive terms, no cancellation). */
static inline double bound_surface(const hv__plan *pl, const double *qmax, const double *delta,
                                   const double *n0) {
  double pq = 0, dp = 0;
  int c;
  for (c = 0; c < 3; c++) {
    int a = (c + 1) % 3, b = (c + 2) % 3;
    double m = fabs(n0[c]);
    double q = qmax[a] * qmax[b] * m, d = (delta[a] * (qmax[b] + delta[b]) + qmax[a] * delta[b]) * m;
    if (q > pq) pq = q;
    if (d > dp) dp = d;
  }
  return hv__bound_of(pl, pq, dp);
}

int hv__net_d(const hv__plan *pl, const double *Q, const double *delta, double *N, double *err,
              double *work) {
  int k = pl->k, c, i;
  double qmax[4];
  products_d(pl, Q, N, work);
  for (c = 0; c < k; c++) {
    double m = 0;
    for (i = 0; i < pl->cp.n; i++) if (fabs(Q[i * k + c]) > m) m = fabs(Q[i * k + c]);
    qmax[c] = m;
  }
  *err = pl->surface ? bound_surface(pl, qmax, delta, Q + (size_t)pl->cp.n * k) : bound(pl, qmax, delta);
  return 0;
}

static void jacobian_post(const hv__plan *pl, int lagrange, int rational, const double *Q,
                       const double *xmax, int shift, double *err, double *scale, int *sexp) {
  double qmax[4], delta[4];
  input_bounds(pl, Q, xmax, lagrange, rational, qmax, delta);
  *err = pl->surface ? bound_surface(pl, qmax, delta, Q + (size_t)pl->cp.n * pl->k) : bound(pl, qmax, delta);
  /* the power of two apart: 2^-shift alone leaves the doubles for elements
   * of size 1e-100 or 1e100 */
  *scale = hv__scale0(pl, lagrange);
  *sexp = -shift;
}

/* Step 1 of the common case: X = x - x_0 and the per-component maxima, when no
 * coordinate is non-finite and no range needs a power of two (as control_net
 * would then compute them); returns 0 otherwise (then nothing is claimed). */
static inline int fast_pre(const hv__plan *pl, const double *restrict xyz, double *restrict X,
                           double *restrict m, const int n) {
  const int nn = pl->nnodes;
  double x0[3] = {0, 0, 0}, z = 0;
  int i, c, bad;
  for (c = 0; c < n; c++) { x0[c] = xyz[c]; m[c] = 0; }
  for (i = 0; i < nn; i++)
    for (c = 0; c < n; c++) {
      double d = xyz[i * n + c] - x0[c], a = fabs(d);
      z += 0 * d;  /* stays 0 unless some d is NaN or infinite (x_0 too, or overflow) */
      X[i * n + c] = d;
      m[c] = a > m[c] ? a : m[c];
    }
  bad = z != 0 || z != z;
  for (c = 0; c < n; c++) bad |= m[c] > 0 && (m[c] < 0x1p-60 || m[c] > 0x1p60);
  return !bad;
}

/* jacobian_post for Lagrange nodes without powers of two (after a
 * successful fast_pre), with the dimension as a constant */
static inline void fast_post(const hv__plan *pl, const double *restrict Q, const double *m,
                             double *err, double *scale, const int n) {
  double qmax[3] = {0, 0, 0}, delta[3];
  int i, c;
  for (i = 0; i < pl->cp.n; i++)
    for (c = 0; c < n; c++) { double a = fabs(Q[i * n + c]); qmax[c] = a > qmax[c] ? a : qmax[c]; }
  for (c = 0; c < n; c++) delta[c] = pl->conv_gamma * m[c];
  *err = bound(pl, qmax, delta);
  *scale = pl->scale0[1];
}

/* The common case of hv__jacobian_d in one pass: Lagrange nodes, a generated
 * kernel, coordinate ranges that need no power of two.  The same operations
 * on the same values as control_net + kernel + jacobian_post, so the same
 * doubles; returns 0 when the case does not apply (then nothing is claimed). */
static inline int fast_lagrange(const hv__plan *pl, const double *restrict xyz, double *restrict N,
                                double *err, double *scale, double *restrict X, double *restrict Q,
                                const int n) {
  double m[3];
  if (!fast_pre(pl, xyz, X, m, n)) return 0;
  pl->kernel(X, Q, N);
  fast_post(pl, Q, m, err, scale, n);
  return 1;
}
/* n as a constant, so that the loops over components unroll */
static int fast_lagrange2(const hv__plan *pl, const double *xyz, double *N, double *err, double *scale,
                          double *X, double *Q) { return fast_lagrange(pl, xyz, N, err, scale, X, Q, 2); }
static int fast_lagrange3(const hv__plan *pl, const double *xyz, double *N, double *err, double *scale,
                          double *X, double *Q) { return fast_lagrange(pl, xyz, N, err, scale, X, Q, 3); }

int hv__jacobian_d(const hv__plan *pl, int lagrange, const double *xyz, const double *w,
                   double *N, double *err, double *scale, int *sexp, double *work) {
  int shift, st, wlost = 0;
  *sexp = 0;
  double xmax[3], *X = work, *Q = X + (size_t)pl->nnodes * 4;
  double *p = Q + (size_t)pl->cp.n * 4;
  if (lagrange && !w && pl->kernel &&
      (pl->n == 2 ? fast_lagrange2(pl, xyz, N, err, scale, X, Q) : fast_lagrange3(pl, xyz, N, err, scale, X, Q)))
    return 0;
  if ((st = control_net(pl, xyz, w, lagrange, Q, &shift, X, xmax, &wlost))) return st;
  if (lagrange && pl->kernel) {
    pl->kernel(X, Q, N);
    goto bounds;
  }
  products_d(pl, Q, N, p);
bounds:
  jacobian_post(pl, lagrange, w != NULL, Q, xmax, shift, err, scale, sexp);
  if (wlost) *err = INFINITY; /* no sign is claimed in double: the exact path decides */
  return 0;
}
