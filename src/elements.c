/* Element families: type queries and the per-type plans (index tables of the
 * sign polynomial), each built on its first use (plan_get) and read-only
 * afterwards. */
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <stdatomic.h>
#include "internal.h"

/* the generated table is sorted by Gmsh type number */
const hv__gmsh_type *hv__gmsh_find(int gmsh_type) {
  int lo = 0, hi = hv__gmsh_ntypes - 1;
  while (lo <= hi) {
    int mid = (lo + hi) / 2, g = hv__gmsh_types[mid].gmsh;
    if (g == gmsh_type) return &hv__gmsh_types[mid];
    if (g < gmsh_type) lo = mid + 1; else hi = mid - 1;
  }
  return NULL;
}

/* the Gmsh type of a shape, order and node set (serendipity or complete) */
static const hv__gmsh_type *gmsh_of(int shape, int order, int serendipity) {
  int i;
  if (!shape) return NULL; /* (the table's unsupported rows have shape 0: {0, 0, 0} is no type) */
  for (i = 0; i < hv__gmsh_ntypes; i++)
    if (hv__gmsh_types[i].shape == shape && hv__gmsh_types[i].order == order &&
        hv__gmsh_types[i].serendipity == serendipity) return &hv__gmsh_types[i];
  return NULL;
}

/* the Gmsh type of an hv_elemtype, or NULL (Bezier pyramids and serendipity
 * types do not exist) */
static const hv__gmsh_type *gmsh_of_type(const hv_elemtype *t) {
  if (t->basis == HV_BEZIER && t->shape == HV_PYRAMID) return NULL;
  /* (a Gauss-Lobatto pyramid is MFEM's H1 pyramid, HV_FUENTES's nodes elsewhere) */
  return gmsh_of(t->shape, t->order, t->basis == HV_SERENDIPITY ? 1 : t->basis == HV_VTK_SERENDIPITY ? 2
                                     : t->basis == HV_FUENTES ? 3 : t->basis == HV_BERGOT_POS ? 4
                                     : hv__basis_gl(t->basis) && t->shape == HV_PYRAMID ? 3 : 0);
}

int hv_shape_dim(int shape) {
  switch (shape) {
  case HV_TRI: case HV_QUAD: return 2;
  case HV_TET: case HV_HEX: case HV_PRISM: case HV_PYRAMID: return 3;
  default: return 0;
  }
}

int hv_type_nnodes(const hv_elemtype *t) {
  const hv__gmsh_type *g;
  if (!t || !hv__basis_valid(t->basis)) return HV_EINVAL;
  g = gmsh_of_type(t);
  if (g && hv__basis_gl(t->basis) && !hv__gl_find(g->gmsh, t->basis)) return HV_EUNSUPPORTED;
  return g ? g->nnodes : HV_EUNSUPPORTED;
}

const char *hv_type_name(const hv_elemtype *t) {
  static const char *full[7][6] = {
    {"?", "?", "?", "?", "?", "?"},
    {"?", "tri3", "tri6", "tri10", "tri15", "tri21"},
    {"?", "quad4", "quad9", "quad16", "quad25", "quad36"},
    {"?", "tet4", "tet10", "tet20", "tet35", "tet56"},
    {"?", "hex8", "hex27", "hex64", "hex125", "?"},
    {"?", "prism6", "prism18", "prism40", "prism75", "?"},
    {"?", "pyr5", "pyr14", "pyr30", "pyr55", "?"}};
  static const char *ser[7] = {"?", "?", "quad8", "?", "hex20", "prism15", "pyr13"};
  if (!t || t->shape < 1 || t->shape > 6 || t->order < 1 || t->order > 5) return "?";
  /* a name only for what exists: {HV_PYRAMID, 2, HV_GAUSS_LOBATTO} (no table)
   * is not pyr15mfem, {HV_PYRAMID, 2, HV_BEZIER} not pyr14, {HV_HEX, 4,
   * HV_GAUSS_LOBATTO} not hex125 (the tables below name only supported
   * shapes and orders per basis; hv_type_nnodes's search only where they
   * cannot tell: the CLI names every invalid element) */
  if (!hv__basis_valid(t->basis) || (t->basis == HV_BEZIER && t->shape == HV_PYRAMID) ||
      (hv__basis_gl(t->basis) && hv_type_nnodes(t) < 0)) return "?";
  if (t->basis == HV_SERENDIPITY) return t->order == 2 ? ser[t->shape] : "?";
  if (t->basis == HV_VTK_SERENDIPITY) return t->order == 2 && t->shape == HV_PYRAMID ? "pyr13vtk" : "?";
  if (t->basis == HV_FUENTES || (hv__basis_gl(t->basis) && t->shape == HV_PYRAMID))
    return t->shape != HV_PYRAMID ? "?" : t->order == 2 ? "pyr15mfem" : t->order == 3 ? "pyr37mfem"
                                  : t->order == 4 ? "pyr77mfem" : "?";
  if (t->basis == HV_BERGOT_POS)
    return t->shape != HV_PYRAMID ? "?" : t->order == 2 ? "pyr14pos" : t->order == 3 ? "pyr30pos"
                                  : t->order == 4 ? "pyr55pos" : "?";
  return full[t->shape][t->order];
}

int hv_type_from_gmsh(int gmsh_type, hv_elemtype *t) {
  const hv__gmsh_type *g = hv__gmsh_find(gmsh_type);
  if (!t) return HV_EINVAL;
  if (!g || !g->shape) return HV_EUNSUPPORTED;
  t->shape = g->shape; t->order = g->order;
  t->basis = g->serendipity == 4 ? HV_BERGOT_POS : g->serendipity == 3 ? HV_FUENTES
             : g->serendipity == 2 ? HV_VTK_SERENDIPITY
             : g->serendipity ? HV_SERENDIPITY : HV_LAGRANGE;
  return 0;
}

int hv_gmsh_type_info(int gmsh_type, int *dim, int *nnodes, const char **name) {
  const hv__gmsh_type *g = hv__gmsh_find(gmsh_type);
  if (!g) return HV_EINVAL;
  if (dim) *dim = g->dim;
  if (nnodes) *nnodes = g->nnodes;
  if (name) *name = g->name;
  return 0;
}

int hv_type_node_lattice(const hv_elemtype *t, int i, int alpha[3]) {
  const hv__gmsh_type *g;
  int k, n;
  if (!t || !alpha) return HV_EINVAL;
  g = gmsh_of_type(t);
  if (!g || i < 0 || i >= g->nnodes) return HV_EINVAL;
  n = hv_shape_dim(t->shape);
  for (k = 0; k < 3; k++) alpha[k] = k < n ? g->lattice[n * i + k] : 0;
  return alpha[0] < 0 ? HV_EUNSUPPORTED : 0; /* HV_FUENTES's interior node */
}

int hv_mirror_perm(int gmsh_type, int *perm, int cap) {
  const hv__gmsh_type *g = hv__gmsh_find(gmsh_type);
  int i, j, k, d;
  if (!perm) return HV_EINVAL;
  if (!g || !g->shape || !g->lattice) return HV_EUNSUPPORTED;
  if (cap < g->nnodes) return HV_EINVAL;
  d = g->dim;
  /* The mirror xi -> S xi swaps the first two reference coordinates.  Every
   * reference element of hovalid (the unit triangle, square, corner
   * tetrahedron, cube, prism u,v >= 0, u + v <= 1, and the corner pyramid
   * with its apex above (0,0)) is symmetric under it, and S maps the nodes'
   * lattice onto itself, so it permutes nodes: new node i is the old node at
   * S(lattice of i).  x o S has Jacobian det(Dx(S xi)) det S = -J(S xi): the
   * same values with the other sign.  The Bernstein net (Bezier control
   * points, rational weights) sits on the same lattice and is permuted the
   * same way. */
  for (i = 0; i < g->nnodes; i++) {
    const signed char *a = g->lattice + (size_t)d * i;
    for (j = 0; j < g->nnodes; j++) {
      const signed char *b = g->lattice + (size_t)d * j;
      if (b[0] != a[1] || b[1] != a[0]) continue;
      for (k = 2; k < d && b[k] == a[k]; k++) ;
      if (k == d) break;
    }
    if (j == g->nnodes) return HV_EUNSUPPORTED; /* not reached: the tables are checked by test_families */
    perm[i] = j;
  }
  return g->nnodes;
}

/* Factor structure of a shape: nf factors, their dimensions; the parametric
 * directions xi_1..xi_n as (factor, coordinate 1..m). */
static int shape_factors(int shape, int *fdim, int dirf[3], int dirc[3]) {
  switch (shape) {
  case HV_TRI: fdim[0] = 2; dirf[0] = 0; dirc[0] = 1; dirf[1] = 0; dirc[1] = 2; return 1;
  case HV_TET: fdim[0] = 3; dirf[0] = dirf[1] = dirf[2] = 0; dirc[0] = 1; dirc[1] = 2; dirc[2] = 3; return 1;
  case HV_QUAD: fdim[0] = fdim[1] = 1; dirf[0] = 0; dirf[1] = 1; dirc[0] = dirc[1] = 1; return 2;
  case HV_HEX: case HV_PYRAMID: fdim[0] = fdim[1] = fdim[2] = 1; dirf[0] = 0; dirf[1] = 1; dirf[2] = 2;
    dirc[0] = dirc[1] = dirc[2] = 1; return 3;
  case HV_PRISM: fdim[0] = 2; fdim[1] = 1; dirf[0] = dirf[1] = 0; dirc[0] = 1; dirc[1] = 2;
    dirf[2] = 1; dirc[2] = 1; return 2;
  default: return 0;
  }
}

static void space_sum(const hv_context *ctx, const hv__space *a, const hv__space *b, hv__space *c) {
  int deg[HV__MAXF], f;
  for (f = 0; f < a->nf; f++) deg[f] = a->fdeg[f] + b->fdeg[f];
  hv__space_init(c, a->nf, a->fdim, deg, ctx);
}

/* Derivative vector v: coefficients wt * (Q[plus] - Q[minus]) in space dsp[v].
 * drop >= 0 (pyramids): the derivative is divided by (1 - w), w the segment
 * factor drop: in the scaled basis (coefficient times multinomial, the form
 * products are computed in) f = sum_c f~_c w^c (1 - w)^(d - c) with f~_d = 0
 * gives f / (1 - w) = sum_{c < d} f~_c w^c (1 - w)^(d - 1 - c): the same scaled
 * coefficients without the last layer.  So dsp[v] has degree d - 1 in that
 * factor and the weights are the multinomials of the space before the
 * division (the dropped layer's f~ must be 0: pyramids' top layer is one
 * point, the apex, see plan_build_deg). */
static int deriv_build(const hv_context *ctx, hv__plan *pl, int v, int f, int cplus,
                       int cminus, int lower, int drop) {
  int deg[HV__MAXF], g, t;
  hv__space *sp = &pl->dsp[v], full;
  for (g = 0; g < pl->cp.nf; g++) deg[g] = pl->cp.fdeg[g] - (lower && g == f ? 1 : 0);
  hv__space_init(&full, pl->cp.nf, pl->cp.fdim, deg, ctx);
  if (drop >= 0) deg[drop]--;
  hv__space_init(sp, pl->cp.nf, pl->cp.fdim, deg, ctx);
  pl->dplus[v] = malloc(sizeof(int) * (size_t)sp->n);
  pl->dminus[v] = malloc(sizeof(int) * (size_t)sp->n);
  pl->dwt[v] = malloc(sizeof(double) * (size_t)sp->n);
  if (!pl->dplus[v] || !pl->dminus[v] || !pl->dwt[v]) return HV_ENOMEM;
  for (t = 0; t < sp->n; t++) {
    int a[HV__MAXF][4];
    hv__space_alpha(ctx, sp, t, a);
    if (drop >= 0) a[drop][0]++; /* the same multi-index in the space before the division */
    pl->dwt[v][t] = drop >= 0 ? hv__space_multinom(ctx, &full, hv__space_rank(ctx, &full, a))
                              : hv__space_multinom(ctx, sp, t);
    if (cplus >= 0) a[f][cplus]++;
    pl->dplus[v][t] = hv__space_rank(ctx, &pl->cp, a);
    if (cplus >= 0) a[f][cplus]--;
    if (cminus >= 0) {
      a[f][cminus]++;
      pl->dminus[v][t] = hv__space_rank(ctx, &pl->cp, a);
    } else {
      pl->dminus[v][t] = -1;
    }
    if (pl->dplus[v][t] < 0 || (cminus >= 0 && pl->dminus[v][t] < 0)) return HV_EINVAL;
  }
  return 0;
}

static int max_terms(const hv__prod *p, int nout) {
  int *cnt = calloc((size_t)nout, sizeof(int)), i, m = 0;
  if (!cnt) return -1;
  for (i = 0; i < p->na * p->nb; i++) if (++cnt[p->out[i]] > m) m = cnt[p->out[i]];
  free(cnt);
  return m;
}

/* The magnitude pipeline: every input 1, every weight and operation replaced by
 * its absolute value, from the control net Q.  Returns max over the
 * coefficients of J of that sum of |monomials| (see jacobian.c). */
static double gabs_max(const hv__plan *pl) {
  int k = pl->k, v, t, i, j, c;
  double res = 0; /* inputs: the control net Q, all 1 */
  double *D[HV__MAXK];
  for (v = 0; v < k; v++) {
    D[v] = malloc(sizeof(double) * (size_t)pl->dsp[v].n);
    for (t = 0; t < pl->dsp[v].n; t++)
      D[v][t] = pl->dwt[v][t] * (pl->dminus[v][t] >= 0 ? 2 : 1);
  }
  double *J = calloc((size_t)pl->jsp.n, sizeof(double));
  if (k == 2) {
    for (i = 0; i < pl->p01.na; i++) for (j = 0; j < pl->p01.nb; j++)
      J[pl->p01.out[i * pl->p01.nb + j]] += 2 * D[0][i] * D[1][j];
  } else if (k == 3) {
    double *S = calloc((size_t)pl->s12sp.n, sizeof(double));
    for (i = 0; i < pl->p12.na; i++) for (j = 0; j < pl->p12.nb; j++)
      S[pl->p12.out[i * pl->p12.nb + j]] += 2 * D[1][i] * D[2][j];
    for (i = 0; i < pl->p0.na; i++) for (j = 0; j < pl->p0.nb; j++)
      J[pl->p0.out[i * pl->p0.nb + j]] += 3 * D[0][i] * S[j];
    free(S);
  } else {
    double *A = calloc((size_t)pl->s12sp.n, sizeof(double));
    double *B = calloc((size_t)pl->s23sp.n, sizeof(double));
    for (i = 0; i < pl->p01.na; i++) for (j = 0; j < pl->p01.nb; j++)
      A[pl->p01.out[i * pl->p01.nb + j]] += 2 * D[0][i] * D[1][j];
    for (i = 0; i < pl->p23.na; i++) for (j = 0; j < pl->p23.nb; j++)
      B[pl->p23.out[i * pl->p23.nb + j]] += 2 * D[2][i] * D[3][j];
    for (i = 0; i < pl->p0.na; i++) for (j = 0; j < pl->p0.nb; j++)
      J[pl->p0.out[i * pl->p0.nb + j]] += 6 * A[i] * B[j];
    free(A); free(B);
  }
  for (c = 0; c < pl->jsp.n; c++) if (J[c] / pl->jdiv[c] > res) res = J[c] / pl->jdiv[c];
  for (v = 0; v < k; v++) free(D[v]);
  free(J);
  return res;
}

/* A plan for a shape with one degree per factor (deg[f]); gt: the Gmsh type
 * whose Lagrange nodes and conversion the plan serves, or NULL for a Bezier net
 * given in tensor order (box direction 0 fastest: NURBS spans). */
static int plan_build_deg(const hv_context *ctx, hv__plan *pl, int shape, const int *deg,
                          const hv__gmsh_type *gt, int rational, int surface) {
  int fdim[HV__MAXF] = {0}, fdeg[HV__MAXF] = {0}, dirf[3], dirc[3], nf, f, i, v, rc, c;
  int p = deg[0], pd = hv_shape_dim(shape);
  memset(pl, 0, sizeof *pl);
  pl->gt = gt; pl->shape = shape; pl->order = p; pl->rational = rational; pl->surface = surface;
  if (surface && (rational || pd != 2)) return HV_EINVAL;
  pl->pdim = pd;
  pl->n = surface ? 3 : pd; pl->k = pl->n + (rational ? 1 : 0);
  pl->kernel = rational || surface || !gt ? NULL : hv__kernel_for(gt->gmsh);
  pl->kernel4 = rational || surface || !gt ? NULL : hv__kernel4_for(gt->gmsh);
  nf = shape_factors(shape, fdim, dirf, dirc);
  for (f = 0; f < nf; f++) { fdeg[f] = deg[f]; if (deg[f] < 1 || deg[f] > HV__MAXDEG) return HV_EUNSUPPORTED; }
  hv__space_init(&pl->cp, nf, fdim, fdeg, ctx);
  pl->nnodes = gt ? gt->nnodes : pl->cp.n;
  pl->ncp = gt ? gt->ncp : pl->cp.n;
  if (pl->cp.n != pl->ncp) return HV_EINVAL;
  pl->cp_of_row = malloc(sizeof(int) * (size_t)pl->ncp);
  if (!pl->cp_of_row) return HV_ENOMEM;
  for (i = 0; i < pl->ncp; i++) {
    int a[HV__MAXF][4] = {{0}}, d;
    if (gt) {
      for (d = 0; d < pd; d++) a[dirf[d]][dirc[d]] = gt->cp_lattice[pd * i + d];
    } else { /* tensor order, direction 0 fastest (boxes only) */
      int r = i;
      for (d = 0; d < pd; d++) { a[d][1] = r % (deg[d] + 1); r /= deg[d] + 1; }
    }
    for (f = 0; f < nf; f++) a[f][0] = fdeg[f] - a[f][1] - a[f][2] - a[f][3];
    pl->cp_of_row[i] = hv__space_rank(ctx, &pl->cp, a);
    if (pl->cp_of_row[i] < 0) return HV_EINVAL;
  }
  /* the first input point at each vertex of the element (physical_point):
   * vertex key sum_f v_f 4^f, v_f the barycentric coordinate of factor f
   * equal to 1 there (its lattice index at fdeg) */
  for (i = 0; i < 64; i++) pl->vtx_node[i] = -1;
  for (i = 0; i < pl->ncp && pl->ncp == pl->nnodes; i++) {
    int a[HV__MAXF][4], key = 0, isv = 1, c;
    hv__space_alpha(ctx, &pl->cp, pl->cp_of_row[i], a);
    for (f = nf - 1; f >= 0; f--) {
      int vf = -1;
      for (c = 0; c <= fdim[f]; c++) if (a[f][c] == fdeg[f]) vf = c;
      isv &= vf >= 0;
      key = key * 4 + (vf > 0 ? vf : 0);
    }
    if (isv && pl->vtx_node[key] < 0) pl->vtx_node[key] = i;
  }
  /* derivative vectors (DESIGN 1.2, 1.3); dscale collects the factors p dropped
   * from d/dxi (d x / d xi_k = p sum B^{p-1} (P+ - P-)) */
  pl->dscale = 1;
  if (surface) {
    /* S = det[x_xi, x_eta, n0]: the two derivatives, then n0 as a constant
     * (a degree-0 space whose one coefficient is row cp.n of the control net,
     * where control_net puts n0) */
    int d0[HV__MAXF] = {0, 0, 0};
    for (v = 0; v < 2; v++) {
      if ((rc = deriv_build(ctx, pl, v, dirf[v], dirc[v], 0, 1, -1))) return rc;
      pl->dscale *= fdeg[dirf[v]];
    }
    hv__space_init(&pl->dsp[2], nf, fdim, d0, ctx);
    pl->dplus[2] = malloc(sizeof(int)); pl->dminus[2] = malloc(sizeof(int)); pl->dwt[2] = malloc(sizeof(double));
    if (!pl->dplus[2] || !pl->dminus[2] || !pl->dwt[2]) return HV_ENOMEM;
    pl->dplus[2][0] = pl->cp.n; pl->dminus[2][0] = -1; pl->dwt[2][0] = 1;
  } else if (shape == HV_PYRAMID) {
    /* The map in the collapsed cube is a polynomial of degree (p, p, p) whose
     * top layer (w = 1) is the apex: J_ref = det[x_u / (1 - w), x_v / (1 - w), x_w]
     * (docs/method.md), x_u and x_v divisible by 1 - w */
    if (rational) return HV_EUNSUPPORTED;
    for (v = 0; v < pl->n; v++) {
      if ((rc = deriv_build(ctx, pl, v, dirf[v], dirc[v], 0, 1, v < 2 ? 2 : -1))) return rc;
      pl->dscale *= fdeg[dirf[v]];
    }
  } else if (!rational) {
    for (v = 0; v < pl->n; v++) {
      if ((rc = deriv_build(ctx, pl, v, dirf[v], dirc[v], 0, 1, -1))) return rc;
      pl->dscale *= fdeg[dirf[v]];
    }
  } else if (nf == 1) {
    /* S = (1/p) det[d_l1 X, ..., d_ln X, d_l0 X], d_lk X = p sum B^{p-1}_b Q_{b+e_k} */
    for (v = 0; v < pl->n; v++)
      if ((rc = deriv_build(ctx, pl, v, 0, v + 1, -1, 1, -1))) return rc;
    if ((rc = deriv_build(ctx, pl, pl->n, 0, 0, -1, 1, -1))) return rc;
    for (v = 0; v < pl->n; v++) pl->dscale *= p;
  } else {
    /* boxes and prisms: S = det[dX/dxi_1, ..., dX/dxi_n, X] (not degree-reduced) */
    for (v = 0; v < pl->n; v++) {
      if ((rc = deriv_build(ctx, pl, v, dirf[v], dirc[v], 0, 1, -1))) return rc;
      pl->dscale *= fdeg[dirf[v]];
    }
    if ((rc = deriv_build(ctx, pl, pl->n, 0, -1, -1, 0, -1))) return rc;
  }
  {
    double dn = 1;
    for (i = 0; i < pd && gt; i++) dn *= gt->conv_den; /* exact: den^3 < 2^53 (den <= 139968, the P4 pyramid's) */
    pl->scale0[0] = pl->dscale;
    pl->scale0[1] = pl->dscale / dn; /* one rounding (relative u), as mul_down allows */
  }
  /* products */
  if (pl->k == 2) {
    space_sum(ctx, &pl->dsp[0], &pl->dsp[1], &pl->jsp);
    if ((rc = hv__prod_build(ctx, &pl->dsp[0], &pl->dsp[1], &pl->jsp, &pl->p01))) return rc;
  } else if (pl->k == 3) {
    space_sum(ctx, &pl->dsp[1], &pl->dsp[2], &pl->s12sp);
    space_sum(ctx, &pl->dsp[0], &pl->s12sp, &pl->jsp);
    if ((rc = hv__prod_build(ctx, &pl->dsp[1], &pl->dsp[2], &pl->s12sp, &pl->p12))) return rc;
    if ((rc = hv__prod_build(ctx, &pl->dsp[0], &pl->s12sp, &pl->jsp, &pl->p0))) return rc;
  } else {
    space_sum(ctx, &pl->dsp[0], &pl->dsp[1], &pl->s12sp);
    space_sum(ctx, &pl->dsp[2], &pl->dsp[3], &pl->s23sp);
    space_sum(ctx, &pl->s12sp, &pl->s23sp, &pl->jsp);
    if ((rc = hv__prod_build(ctx, &pl->dsp[0], &pl->dsp[1], &pl->s12sp, &pl->p01))) return rc;
    if ((rc = hv__prod_build(ctx, &pl->dsp[2], &pl->dsp[3], &pl->s23sp, &pl->p23))) return rc;
    if ((rc = hv__prod_build(ctx, &pl->s12sp, &pl->s23sp, &pl->jsp, &pl->p0))) return rc;
  }
  for (f = 0; f < nf; f++) if (pl->jsp.fdeg[f] > HV__MAXDEG) return HV_EUNSUPPORTED;
  pl->jdiv = malloc(sizeof(double) * (size_t)pl->jsp.n);
  if (!pl->jdiv) return HV_ENOMEM;
  for (c = 0; c < pl->jsp.n; c++) pl->jdiv[c] = hv__space_multinom(ctx, &pl->jsp, c);
  /* corners: every combination of one vertex per factor */
  pl->ncorner = 1;
  for (f = 0; f < nf; f++) pl->ncorner *= fdim[f] + 1;
  pl->corner = malloc(sizeof(int) * (size_t)pl->ncorner);
  pl->corner_vtx = malloc(sizeof(int) * (size_t)pl->ncorner * (size_t)nf);
  if (!pl->corner || !pl->corner_vtx) return HV_ENOMEM;
  for (i = 0; i < pl->ncorner; i++) {
    int a[HV__MAXF][4] = {{0}}, r = i;
    for (f = nf - 1; f >= 0; f--) {
      int vtx = r % (fdim[f] + 1);
      r /= fdim[f] + 1;
      a[f][vtx] = pl->jsp.fdeg[f];
      pl->corner_vtx[i * nf + f] = vtx;
    }
    pl->corner[i] = hv__space_rank(ctx, &pl->jsp, a);
  }
  /* probe tables: per factor, multinom(a) prod_k (q_k / 4)^a_k at every
   * quarter-lattice point q (each entry within d + m + 2 roundings: the
   * powers of q_k / 4 and their product; see probe() in certify.c) */
  for (f = 0; f < nf; f++) {
    const hv__simplex *sq = &ctx->simp[pl->jsp.fdim[f]][4], *sd = &ctx->simp[pl->jsp.fdim[f]][pl->jsp.fdeg[f]];
    int p, l, k;
    pl->probe_tab[f] = malloc(sizeof(double) * (size_t)sq->n * (size_t)sd->n);
    if (!pl->probe_tab[f]) return HV_ENOMEM;
    for (p = 0; p < sq->n; p++)
      for (l = 0; l < sd->n; l++) {
        double b = sd->multinom[l];
        for (k = 0; k <= sd->m; k++) b *= hv__ipow(sq->alpha[4 * p + k] * 0.25, sd->alpha[4 * l + k]);
        pl->probe_tab[f][(size_t)p * sd->n + l] = b;
      }
  }
  /* edge probe tables (see internal.h): the Bernstein basis of degree d on
   * an edge at s = k / D, C(d, t) (D - k)^(d - t) k^t / D^d: the integer is
   * computed in double, exact while every partial product (all factors are
   * >= 1) stays below 2^53, and the division by D^d is exact (no underflow:
   * D^d <= 2^64); D is the finest of 16, 8, 4, 2 for which every entry is
   * exact (16 up to degree 10), so the tables hold the exact basis values */
  if (nf == 1 && fdim[0] >= 2 && pl->jsp.fdeg[0] >= 2) { /* degree 1: its minimum is at a corner */
    const int d = pl->jsp.fdeg[0], m = fdim[0];
    int D, ok = 0, k, t, e = 0, a, b, p = 0;
    for (D = 16; D >= 2 && !ok; D /= 2) {
      ok = 1;
      for (k = 1; k < D && ok; k++)
        for (t = 0; t <= d && ok; t++) {
          double v = 1;
          int j;
          for (j = 1; j <= t; j++) v = v * (d - t + j) / j; /* C(d, t): exact integers */
          for (j = 0; j < d - t; j++) { v *= D - k; ok &= v < 0x1p53; }
          for (j = 0; j < t; j++) { v *= k; ok &= v < 0x1p53; }
        }
      if (ok) break;
    }
    if (!ok) D = 1; /* not reached: D = 2 is exact up to degree 16 (C(16, 8) < 2^53) */
    pl->nedge = m * (m + 1) / 2;
    pl->nepts = D - 1;
    pl->edge_vtx = malloc(sizeof(int) * 2 * (size_t)pl->nedge);
    pl->edge_idx = malloc(sizeof(int) * (size_t)pl->nedge * (size_t)(d + 1));
    pl->edge_s = malloc(sizeof(double) * (size_t)(pl->nepts ? pl->nepts : 1));
    pl->edge_tab = malloc(sizeof(double) * (size_t)(pl->nepts ? pl->nepts : 1) * (size_t)(d + 1));
    if (!pl->edge_vtx || !pl->edge_idx || !pl->edge_s || !pl->edge_tab) return HV_ENOMEM;
    for (a = 0; a <= m; a++)
      for (b = a + 1; b <= m; b++, e++) {
        pl->edge_vtx[2 * e] = a; pl->edge_vtx[2 * e + 1] = b;
        for (t = 0; t <= d; t++) {
          int al[HV__MAXF][4] = {{0}};
          al[0][a] = d - t; al[0][b] = t;
          pl->edge_idx[e * (d + 1) + t] = hv__space_rank(ctx, &pl->jsp, al);
        }
      }
    /* coarse to fine: 1/2, then the odd quarters, eighths, ... */
    int step;
    for (step = D / 2; step >= 1; step /= 2)
      for (k = step; k < D; k += 2 * step, p++) {
        pl->edge_s[p] = (double)k / D;
        for (t = 0; t <= d; t++) {
          double v = 1;
          int j;
          for (j = 1; j <= t; j++) v = v * (d - t + j) / j;
          for (j = 0; j < d - t; j++) v *= D - k;
          for (j = 0; j < t; j++) v *= k;
          pl->edge_tab[p * (d + 1) + t] = v / hv__ipow(D, d);
        }
      }
  }
  /* witness table (see internal.h): L_j = (1/d) sum_i A_ij B_i with B_i the
   * Bernstein function of control row i, at every quarter point */
  if (gt && !rational) {
    int nq = 1, pt, r, j;
    for (f = 0; f < nf; f++) nq *= ctx->simp[fdim[f]][4].n;
    pl->nwit = nq;
    pl->wit_tab = calloc((size_t)nq * (size_t)pl->nnodes, sizeof(double));
    if (!pl->wit_tab) return HV_ENOMEM;
    for (pt = 0; pt < nq; pt++) {
      int loc[HV__MAXF], rest = pt;
      for (f = nf - 1; f >= 0; f--) { loc[f] = rest % ctx->simp[fdim[f]][4].n; rest /= ctx->simp[fdim[f]][4].n; }
      for (r = 0; r < pl->ncp; r++) {
        int a[HV__MAXF][4], k;
        double b = hv__space_multinom(ctx, &pl->cp, pl->cp_of_row[r]);
        hv__space_alpha(ctx, &pl->cp, pl->cp_of_row[r], a);
        for (f = 0; f < nf; f++) {
          const unsigned char *q = ctx->simp[fdim[f]][4].alpha + 4 * loc[f];
          for (k = 0; k <= fdim[f]; k++) b *= hv__ipow(q[k] * 0.25, a[f][k]);
        }
        for (j = gt->conv_ptr[r]; j < gt->conv_ptr[r + 1]; j++)
          pl->wit_tab[(size_t)pt * pl->nnodes + gt->conv_col[j]] += b * gt->conv_val[j] / gt->conv_den;
      }
    }
  }
  /* splits: every edge of every factor */
  pl->nsplit = 0;
  for (f = 0; f < nf; f++) pl->nsplit += fdim[f] * (fdim[f] + 1) / 2;
  pl->split = calloc((size_t)pl->nsplit, sizeof(hv__lines));
  if (!pl->split) return HV_ENOMEM;
  {
    int s = 0, a, b;
    for (f = 0; f < nf; f++)
      for (a = 0; a <= fdim[f]; a++)
        for (b = a + 1; b <= fdim[f]; b++)
          if ((rc = hv__lines_build(ctx, &pl->jsp, f, a, b, &pl->split[s++]))) return rc;
    /* generated splits for the polynomial nets of common types (splits_gen.c
     * is made from these very lines by tools/gen_splits.c) */
    for (s = 0; s < pl->nsplit && !rational && gt; s++) pl->split[s].kern = hv__split_kernel_for(gt->gmsh, s);
  }
  pl->work = hv__jacobian_work(pl);
  /* Error constants of the float pipeline (derivation in jacobian.c). */
  {
    int mrow = 1, K;
    double rowmax = 1, u = 0x1p-53;
    if (!rational && gt)
      for (i = 0; i < pl->ncp; i++) {
        double sa = 0;
        int j;
        for (j = gt->conv_ptr[i]; j < gt->conv_ptr[i + 1]; j++) sa += fabs((double)gt->conv_val[j]);
        if (sa > rowmax) rowmax = sa;
        if (gt->conv_ptr[i + 1] - gt->conv_ptr[i] > mrow) mrow = gt->conv_ptr[i + 1] - gt->conv_ptr[i];
      }
    /* conversion: |Q^ - Q| <= gamma_{m+1} sum_j |A_ij| |X_j| (translation + m-term sum) */
    pl->conv_gamma = (mrow + 1) * u / (1 - (mrow + 1) * u) * rowmax * (1 + 4 * u);
    int KD = 2;                         /* wt * (Q+ - Q-), leaves Q^ exact */
    if (pl->k == 2) {
      K = 2 * KD + 2 + max_terms(&pl->p01, pl->jsp.n) - 1;
    } else if (pl->k == 3) {
      int KS = 2 * KD + 2 + max_terms(&pl->p12, pl->s12sp.n) - 1;
      K = KD + KS + 3 + max_terms(&pl->p0, pl->jsp.n) - 1;
    } else {
      int KA = 2 * KD + 2 + max_terms(&pl->p01, pl->s12sp.n) - 1;
      int KB = 2 * KD + 2 + max_terms(&pl->p23, pl->s23sp.n) - 1;
      K = KA + KB + 6 + max_terms(&pl->p0, pl->jsp.n) - 1;
    }
    K += 1; /* division by C_gamma */
    pl->err_gamma = K * u / (1 - K * u);
    /* gabs_max is a sum of positive terms computed in double: relative error
     * <= K u as well, hence the factor (1 + 2 K u). */
    pl->gabs = gabs_max(pl) * (1 + 2 * K * u);
  }
#ifdef HV_HAVE_GMP
  mpz_init_set_ui(pl->lcm, 1);
  pl->jint = malloc(sizeof(mpz_t) * (size_t)pl->jsp.n);
  if (!pl->jint) return HV_ENOMEM;
  for (c = 0; c < pl->jsp.n; c++) {
    mpz_t t; mpz_init_set_d(t, pl->jdiv[c]);
    mpz_lcm(pl->lcm, pl->lcm, t);
    mpz_clear(t);
  }
  for (c = 0; c < pl->jsp.n; c++) {
    mpz_init_set_d(pl->jint[c], pl->jdiv[c]);
    mpz_divexact(pl->jint[c], pl->lcm, pl->jint[c]);
  }
#endif
  return 0;
}

static void plan_free(hv__plan *pl);

static int plan_build(const hv_context *ctx, hv__plan *pl, const hv__gmsh_type *gt, int rational) {
  int deg[3] = {gt->order, gt->order, gt->order};
  return plan_build_deg(ctx, pl, gt->shape, deg, gt, rational, 0);
}

int hv__plan_new_box(const hv_context *ctx, int dim, const int *deg, int rational, hv__plan **out) {
  hv__plan *pl = calloc(1, sizeof *pl);
  int rc;
  if (!pl) return HV_ENOMEM;
  rc = plan_build_deg(ctx, pl, dim == 2 ? HV_QUAD : HV_HEX, deg, NULL, rational, 0);
  if (rc) { hv__plan_free(pl); return rc; }
  *out = pl;
  return 0;
}

void hv__plan_free(hv__plan *pl) {
  if (!pl) return;
  plan_free(pl);
  free(pl);
}

static void plan_free(hv__plan *pl) {
  int v, s;
  free(pl->cp_of_row);
  for (v = 0; v < HV__MAXK; v++) { free(pl->dplus[v]); free(pl->dminus[v]); free(pl->dwt[v]); }
  free(pl->p01.out); free(pl->p12.out); free(pl->p23.out); free(pl->p0.out);
  free(pl->jdiv); free(pl->corner); free(pl->corner_vtx);
  for (v = 0; v < HV__MAXF; v++) free(pl->probe_tab[v]);
  free(pl->wit_tab);
  free(pl->edge_vtx); free(pl->edge_idx); free(pl->edge_s); free(pl->edge_tab);
  for (s = 0; s < pl->nsplit && pl->split; s++) hv__lines_free(&pl->split[s]);
  free(pl->split);
#ifdef HV_HAVE_GMP
  if (pl->jint) {
    int c;
    for (c = 0; c < pl->jsp.n; c++) mpz_clear(pl->jint[c]);
    free(pl->jint);
    mpz_clear(pl->lcm);
  }
#endif
}

int hv_context_new(hv_context **out) {
  if (!out) return HV_EINVAL;
  *out = NULL;
  hv_context *ctx = calloc(1, sizeof *ctx);
  int m, d, i, rc = 0;
  if (!ctx) return HV_ENOMEM;
  for (m = 1; m <= 3 && !rc; m++)
    for (d = 0; d <= HV__MAXDEG && !rc; d++) rc = hv__simplex_build(&ctx->simp[m][d], m, d);
  ctx->nplan = 3 * hv__gmsh_ntypes;
  ctx->plan = calloc((size_t)ctx->nplan, sizeof(hv__plan));
  ctx->state = calloc((size_t)ctx->nplan, sizeof *ctx->state);
  ctx->lock = malloc(sizeof *ctx->lock);
  if (!ctx->plan || !ctx->state || !ctx->lock) rc = HV_ENOMEM;
  else if (pthread_mutex_init(ctx->lock, NULL)) { free(ctx->lock); ctx->lock = NULL; rc = HV_ENOMEM; }
  for (i = 0; i < hv__gmsh_ntypes && !rc; i++) {
    const hv__gmsh_type *g = &hv__gmsh_types[i];
    /* rational plans only for the types that have Bezier (complete) nets */
    int rat = g->shape && !g->serendipity && g->shape != HV_PYRAMID;
    atomic_init(&ctx->state[3 * i], g->shape ? HV__PLAN_TODO : HV__PLAN_NONE);
    atomic_init(&ctx->state[3 * i + 1], rat ? HV__PLAN_TODO : HV__PLAN_NONE);
    atomic_init(&ctx->state[3 * i + 2], g->shape && g->dim == 2 ? HV__PLAN_TODO : HV__PLAN_NONE);
  }
  if (rc) { hv_context_free(ctx); return rc; }
  *out = ctx;
  return 0;
}

void hv_context_free(hv_context *ctx) {
  int m, d, i;
  if (!ctx) return;
  for (i = 0; ctx->plan && i < ctx->nplan; i++) plan_free(&ctx->plan[i]); /* (a plan never built is zeros) */
  free(ctx->plan); free(ctx->state);
  if (ctx->lock) { pthread_mutex_destroy(ctx->lock); free(ctx->lock); }
  for (m = 1; m <= 3; m++) for (d = 0; d <= HV__MAXDEG; d++) hv__simplex_free(&ctx->simp[m][d]);
  free(ctx);
}

/* Plan k of the context (3 i + variant), built by the first caller that needs
 * it: the state is read with acquire, so a caller that sees HV__PLAN_BUILT sees
 * the whole plan the builder wrote before its release; a build runs under the
 * lock, and the state is read again there (another thread may have built it
 * meanwhile).  The context is const to its users: what changes are the
 * arrays it points to, each slot once, from TODO to BUILT or to the error
 * of its build. */
static int plan_get(const hv_context *ctx, int k, const hv__plan **out) {
  int st = atomic_load_explicit(&ctx->state[k], memory_order_acquire);
  *out = NULL;
  if (st == HV__PLAN_TODO) {
    pthread_mutex_lock(ctx->lock);
    st = atomic_load_explicit(&ctx->state[k], memory_order_relaxed);
    if (st == HV__PLAN_TODO) {
      const hv__gmsh_type *g = &hv__gmsh_types[k / 3];
      hv__plan *pl = &ctx->plan[k];
      int rc;
      if (k % 3 == 2) {
        int deg[3] = {g->order, g->order, g->order};
        rc = plan_build_deg(ctx, pl, g->shape, deg, g, 0, 1);
      } else rc = plan_build(ctx, pl, g, k % 3);
      if (rc) { plan_free(pl); memset(pl, 0, sizeof *pl); }
      st = rc ? rc : HV__PLAN_BUILT; /* a failed build keeps its error (< 0) as its state */
      atomic_store_explicit(&ctx->state[k], st, memory_order_release);
    }
    pthread_mutex_unlock(ctx->lock);
  }
  if (st == HV__PLAN_BUILT) { *out = &ctx->plan[k]; return 0; }
  return st < 0 ? st : HV_EUNSUPPORTED;
}

int hv__plan_get(const hv_context *ctx, const hv_elemtype *t, int variant, const hv__plan **pl) {
  const hv__gmsh_type *g = gmsh_of_type(t);
  *pl = NULL;
  if (!g || variant < 0 || variant > 2) return HV_EUNSUPPORTED;
  return plan_get(ctx, 3 * (int)(g - hv__gmsh_types) + variant, pl);
}

const hv__plan *hv__plan_at(const hv_context *ctx, int k) {
  const hv__plan *pl;
  return k < 0 || k >= ctx->nplan || plan_get(ctx, k, &pl) ? NULL : pl;
}

const hv__plan *hv__plan_find(const hv_context *ctx, const hv_elemtype *t, int rational) {
  const hv__plan *pl;
  return hv__plan_get(ctx, t, rational ? 1 : 0, &pl) ? NULL : pl;
}

const hv__plan *hv__plan_find_surface(const hv_context *ctx, const hv_elemtype *t) {
  const hv__plan *pl;
  return hv__plan_get(ctx, t, 2, &pl) ? NULL : pl;
}

int hv_have_gmp(void) {
#ifdef HV_HAVE_GMP
  return 1;
#else
  return 0;
#endif
}
