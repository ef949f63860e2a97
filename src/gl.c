/* Elements whose nodes are MFEM's Gauss-Lobatto points (basis
 * HV_GAUSS_LOBATTO: MFEM's H1_ collections of order 3 and 4, its default;
 * its order-3 and 4 H1 pyramids too, whose C has the collapsed net's 64 / 125
 * rows for 37 / 77 nodes and an exact apex top layer; and HV_CLOSED_GL, the
 * order-3 elements at MFEM's closed Gauss-Legendre points, in Q(sqrt 15)).
 *
 * Their Bernstein control net Q = C (x - x_0) has an irrational C (entries in
 * Q(sqrt 5), Q(sqrt 15) or Q(sqrt 21), tools/gen_gl_tables.py): no exact integer net
 * exists, so these elements are decided in floating point with a proved
 * bound on the control net, and where that cannot decide they are undecided
 * (HV_ST_INEXACT), never guessed.
 *
 * The bound.  u = 2^-53.  D_j = (x_j - x_0) 2^s exactly, D~_j = fl(x_j - x_0)
 * 2^s = D_j (1 + d), |d| <= u (a subtraction that underflows is exact; s is
 * chosen so that nothing overflows), up to the rounding of the power of two:
 * exact, except where s < 0 takes a component far smaller than the largest
 * into the subnormals (x ~ 2^400, y ~ 2^-670), and there within eta / 2
 * absolutely, eta = 2^-1074; through a row of C that adds at most
 * sum_j |C_ij| eta / 2 < L eta (one row of the hexahedron's table lost 88 eta
 * against the 66 eta allowed before this term was there).  C~ = fl(C)
 * entry by entry, so |C~ - C| <= u |C| and |C| <= |C~| / (1 - u).  Q~_i is the
 * recursive sum over the m <= M non-zero entries of row i of fl(C~_ij D~_j):
 *   |Q~_i - sum C~ D~| <= gamma_m sum |C~_ij| |D~_j| + m eta        (a product
 *                                                      that underflows)
 *   |sum C~ D~ - sum C D| <= sum |C~ - C| |D~| + |C| |D~ - D|
 *                         <= (u / (1 - u) + u / (1 - u)^2) sum |C~| |D~|
 * and gamma_m + 2u / (1 - u)^2 <= gamma_(m+2) (m >= 1).  With sum_j |C~_ij|
 * <= L (the table's largest row sum, rounded up) and |D~_j| <= Dmax_c per
 * component c:
 *   |Q~_ic - Q_ic| <= gamma_(M+2) L Dmax_c + (M + L) eta = delta_c,
 * computed with gamma_(M+2) rounded up and the two products rounded to
 * nearest (each within a relative u, so times 1 + 2^-50 covers both) plus
 * (M + 2 + ceil L) eta (an integer times eta: exact).  hv__net_d carries delta through the products (jacobian.c). */
#include <math.h>
#include <string.h>
#include "internal.h"

const hv__gl_type *hv__gl_find(int gmsh_type, int basis) {
  int i;
  for (i = 0; i < hv__gl_ntypes; i++)
    if (hv__gl_types[i].gmsh == gmsh_type && hv__gl_types[i].basis == basis) return &hv__gl_types[i];
  return NULL;
}

int hv__gl_net(const hv__plan *pl, const hv__gl_type *g, const double *xyz, double *Q, double *delta,
               int *shift, double *xb) {
  const int k = pl->k, nn = g->nnodes; /* k: coordinates per node (3 for surfaces) */
  double D[HV__GL_MAXN * 3], dmax[3] = {0, 0, 0}, m = 0, eta = 0x1p-1074;
  int i, j, c, s = 0;
  if (pl->rational || nn > HV__GL_MAXN || nn != pl->nnodes || g->nrows != pl->ncp || g->nrows > HV__GL_MAXN)
    return HV_EINVAL;
  for (i = 0; i < nn; i++)
    for (c = 0; c < k; c++) {
      double d = xyz[i * k + c] - xyz[c];
      if (!isfinite(d)) return HV_ST_NONFINITE;
      D[i * k + c] = d;
      if (fabs(d) > dmax[c]) dmax[c] = fabs(d);
    }
  for (c = 0; c < k; c++) if (dmax[c] > m) m = dmax[c];
  /* one power of two for every component (J, or det[x_xi, x_eta, n0] with
   * n0 scaled alike, times 2^(k s)), when the range calls for it */
  if (m > 0 && (m < 0x1p-60 || m > 0x1p60)) { int e; frexp(m, &e); s = 1 - e; }
  if (pl->surface) {
    double n0[3];
    if (hv__surface_normal(pl, xyz, n0)) return HV_ST_NONFINITE;
    for (c = 0; c < 3; c++) if (s && ldexp(ldexp(n0[c], s), -s) != n0[c]) s = 0; /* keep n0 exact */
    for (c = 0; c < 3; c++) Q[(size_t)pl->cp.n * k + c] = ldexp(n0[c], s);
  }
  if (s) {
    for (i = 0; i < nn * k; i++) D[i] = ldexp(D[i], s);
    for (c = 0; c < k; c++) dmax[c] = ldexp(dmax[c], s);
  }
  /* rows of C: control points in lattice order (complete types: row i is node
   * i's; pyramids: the collapsed net's, whose top layer rows are the apex
   * node's alone, 1.0 exactly, so that the top layer stays exactly constant
   * as the division by 1 - w needs) */
  for (i = 0; i < g->nrows; i++) {
    double *q = Q + (size_t)pl->cp_of_row[i] * k;
    const double *row = g->C + (size_t)i * nn;
    for (c = 0; c < k; c++) q[c] = 0;
    for (j = 0; j < nn; j++)
      if (row[j] != 0)
        for (c = 0; c < k; c++) q[c] += row[j] * D[j * k + c];
    /* the Bezier control points in row order, unscaled (for the witness's
     * physical point only) */
    for (c = 0; c < k; c++) xb[i * k + c] = xyz[c] + (s ? ldexp(q[c], -s) : q[c]);
  }
  {
    const double M = g->maxnz, gam = (M + 2) * 0x1p-53 / (1 - (M + 2) * 0x1p-53) * (1 + 0x1p-50);
    for (c = 0; c < k; c++) delta[c] = gam * g->lsum * dmax[c] * (1 + 0x1p-50) + (M + 2 + ceil(g->lsum)) * eta;
  }
  *shift = k * s;
  return 0;
}
