/* Elements at MFEM's Gauss-Lobatto nodes (HV_GAUSS_LOBATTO, src/gl.c; and
 * HV_CLOSED_GL, its closed Gauss-Legendre ones of order 3): an
 * equispaced Lagrange element E defines a polynomial map; its values at the
 * Gauss-Lobatto node positions (MFEM's formula, computed here in double from
 * the closed forms of the points) define the same map up to rounding.  The
 * Gauss-Lobatto element must then get E's verdict with min J bounds that
 * bracket the same minimum (within the rounding of the nodes), invalid ones a
 * witness where E's J <= 0 (up to that rounding), and never "valid" for an
 * element whose J vanishes at a vertex. */
#include "testutil.h"

static hv_context *ctx;
static hv_workspace *ws;
static int setup(void **s) { (void)s; return hv_context_new(&ctx) || hv_workspace_new(ctx, &ws); }
static int teardown(void **s) { (void)s; hv_workspace_free(ws); hv_context_free(ctx); return 0; }

/* the types with tables, and their node set (basis): the equispaced element
 * is {shape, order, HV_LAGRANGE} */
static const hv_elemtype GLT[] = {{HV_TRI, 3, HV_GAUSS_LOBATTO}, {HV_TRI, 4, HV_GAUSS_LOBATTO},
                                  {HV_TET, 3, HV_GAUSS_LOBATTO}, {HV_TET, 4, HV_GAUSS_LOBATTO},
                                  {HV_QUAD, 3, HV_GAUSS_LOBATTO}, {HV_HEX, 3, HV_GAUSS_LOBATTO},
                                  {HV_PRISM, 3, HV_GAUSS_LOBATTO}, {HV_QUAD, 4, HV_GAUSS_LOBATTO},
                                  {HV_HEX, 4, HV_GAUSS_LOBATTO}, {HV_PRISM, 4, HV_GAUSS_LOBATTO},
                                  {HV_TRI, 3, HV_CLOSED_GL}, {HV_QUAD, 3, HV_CLOSED_GL},
                                  {HV_TET, 3, HV_CLOSED_GL}, {HV_HEX, 3, HV_CLOSED_GL},
                                  {HV_PRISM, 3, HV_CLOSED_GL}};
#define NGL ((int)(sizeof GLT / sizeof GLT[0]))
#define MAXNN 125 /* hex125 */

/* the Gauss-Lobatto points of [0, 1] (closed forms), or (basis HV_CLOSED_GL,
 * order 3) MFEM's closed Gauss-Legendre ones: 0, 1/2 -+ sqrt(15)/20, 1 */
static void gl_points(int p, int basis, double *g) {
  if (basis == HV_CLOSED_GL) { double r = sqrt(15.0) / 20; g[0] = 0; g[1] = 0.5 - r; g[2] = 0.5 + r; g[3] = 1; }
  else if (p == 3) { double r = 1 / sqrt(5.0); g[0] = 0; g[1] = (1 - r) / 2; g[2] = (1 + r) / 2; g[3] = 1; }
  else { double r = sqrt(3.0 / 7.0); g[0] = 0; g[1] = (1 - r) / 2; g[2] = 0.5; g[3] = (1 + r) / 2; g[4] = 1; }
}

/* MFEM's position of node i (fem/fe/fe_h1.cpp) of t, at t->basis's points */
static void gl_node(const hv_elemtype *t, int i, double *x) {
  int al[3], d, n = hv_shape_dim(t->shape), p = t->order;
  double g[5], w = 0;
  hv_elemtype te = *t;
  te.basis = HV_LAGRANGE; /* (the lattice index of node i) */
  gl_points(p, t->basis, g);
  hv_type_node_lattice(&te, i, al);
  x[0] = x[1] = x[2] = 0;
  if (t->shape == HV_QUAD || t->shape == HV_HEX) { for (d = 0; d < n; d++) x[d] = g[al[d]]; return; }
  if (t->shape == HV_PRISM) { x[2] = g[al[2]]; n = 2; } /* MFEM's wedge: the triangle's point times the segment's */
  int rest = p;
  for (d = 0; d < n; d++) { w += g[al[d]]; rest -= al[d]; }
  w += g[rest];
  for (d = 0; d < n; d++) x[d] = g[al[d]] / w;
}

/* G: E's map (type t, equispaced) sampled at the nodes of tg (n coordinates
 * per node) */
static void sample(const hv_elemtype *t, const hv_elemtype *tg, const double *E, double *G) {
  int nn = hv_type_nnodes(t), n = hv_shape_dim(t->shape), i, c;
  for (i = 0; i < nn; i++) {
    double xi[3], x[3];
    gl_node(tg, i, xi);
    direct_pos(t, E, xi, x);
    for (c = 0; c < n; c++) G[i * n + c] = x[c];
  }
}

static void test_same_map(void **s) {
  int ti, rep, nv = 0, ni = 0, nu = 0;
  (void)s;
  for (ti = 0; ti < NGL; ti++) {
    hv_elemtype t = GLT[ti], tg = GLT[ti];
    int n, nn;
    t.basis = HV_LAGRANGE;
    n = hv_shape_dim(t.shape); nn = hv_type_nnodes(&t);
    assert_int_equal(hv_type_nnodes(&tg), nn);
    for (rep = 0; rep < 16; rep++) {
      double E[MAXNN * 3], G[MAXNN * 3];
      hv_result re, rg, ra;
      hv_options o;
      make_element(&t, 0.002 + 0.003 * rep, E);
      if (rep & 1) for (int i = 0; i < nn; i++) E[i * n] = -E[i * n]; /* both orientations */
      sample(&t, &tg, E, G);
      assert_int_equal(hv_certify(ws, &t, E, NULL, NULL, &re), 0);
      assert_int_equal(hv_certify(ws, &tg, G, NULL, NULL, &rg), 0);
      assert_int_equal(rg.exact, 0);
      hv_options_default(&o); o.exact = HV_EXACT_ALWAYS; /* no exact net: the same float answer */
      assert_int_equal(hv_certify(ws, &tg, G, NULL, &o, &ra), 0);
      assert_int_equal(ra.verdict, rg.verdict);
      assert_int_equal(ra.status, rg.status);
      if (rg.verdict == HV_UNDECIDED) { assert_int_equal(rg.status, HV_ST_INEXACT); nu++; continue; }
      assert_int_equal(rg.verdict, re.verdict);
      /* both brackets contain min J (of two maps within rounding of each other) */
      double tol = 1e-9 * (fabs(re.jmin_lower) + fabs(re.jmin_upper) + 1e-300);
      assert_true(rg.jmin_lower <= re.jmin_upper + tol && re.jmin_lower <= rg.jmin_upper + tol);
      if (getenv("GLDEBUG")) print_message("type %d rep %d: %s %s\n", ti, rep, hv_verdict_name(rg.verdict), hv_status_name(rg.status));
      if (rg.verdict == HV_VALID) { nv++; assert_true(rg.jmin_lower > 0); }
      else {
        double x[3];
        ni++;
        assert_true(rg.jmin_upper <= 0);
        assert_true(direct_jac(&t, E, rg.witness_ref) <= tol);
        direct_pos(&t, E, rg.witness_ref, x);
        for (int c = 0; c < n; c++) assert_close(rg.witness_xyz[c], x[c], 1e-9);
      }
    }
  }
  print_message("valid %d, invalid %d, undecided %d\n", nv, ni, nu);
  assert_true(nv > 20 && ni > 20);
}

/* the map of a valid E with one vertex's neighbours pulled onto it so that J
 * vanishes there: never valid, whatever the rounding */
static void test_never_valid_at_zero(void **s) {
  int ti;
  (void)s;
  for (ti = 0; ti < NGL; ti++) {
    hv_elemtype t = GLT[ti], tg = GLT[ti];
    int n, nn, i, c;
    double E[MAXNN * 3], G[MAXNN * 3];
    hv_result re, rg;
    t.basis = HV_LAGRANGE;
    n = hv_shape_dim(t.shape); nn = hv_type_nnodes(&t);
    for (i = 0; i < nn; i++) { /* the straight reference element, vertex 1 moved onto vertex 0 */
      int al[3];
      hv_type_node_lattice(&t, i, al);
      for (c = 0; c < n; c++) E[i * n + c] = al[c] / (double)t.order;
    }
    for (c = 0; c < n; c++) E[1 * n + c] = E[c];
    sample(&t, &tg, E, G);
    assert_int_equal(hv_certify(ws, &t, E, NULL, NULL, &re), 0);
    assert_int_equal(hv_certify(ws, &tg, G, NULL, NULL, &rg), 0);
    assert_int_not_equal(re.verdict, HV_VALID);
    assert_int_not_equal(rg.verdict, HV_VALID);
  }
}

/* surfaces: a curved quad / triangle in 3D, and NaN input */
static void test_surface_and_bad(void **s) {
  int ti, rep;
  (void)s;
  for (ti = 0; ti < NGL; ti++) {
    hv_elemtype t = GLT[ti], tg = GLT[ti];
    int nn, i;
    t.basis = HV_LAGRANGE;
    nn = hv_type_nnodes(&t);
    if (hv_shape_dim(t.shape) != 2) continue;
    for (rep = 0; rep < 6; rep++) {
      double E[MAXNN * 2], E3[MAXNN * 3], G[MAXNN * 3];
      hv_result re, rg;
      make_element(&t, 0.02 + 0.05 * rep, E);
      for (i = 0; i < nn; i++) { /* lifted onto z = 0.3 x^2 - 0.2 y^2: the map stays a polynomial of its space? no: */
        E3[3 * i] = E[2 * i]; E3[3 * i + 1] = E[2 * i + 1]; E3[3 * i + 2] = 0.25 * E[2 * i] + 0.1 * E[2 * i + 1];
      }
      /* a plane z = a x + b y: the lifted map is E's, plus z linear in it */
      for (i = 0; i < nn; i++) {
        double xi[3], x[3];
        gl_node(&tg, i, xi);
        direct_pos(&t, E, xi, x);
        G[3 * i] = x[0]; G[3 * i + 1] = x[1]; G[3 * i + 2] = 0.25 * x[0] + 0.1 * x[1];
      }
      assert_int_equal(hv_certify_surface(ws, &t, E3, NULL, &re), 0);
      assert_int_equal(hv_certify_surface(ws, &tg, G, NULL, &rg), 0);
      if (rg.verdict != HV_UNDECIDED) assert_int_equal(rg.verdict, re.verdict);
      else assert_int_equal(rg.status, HV_ST_INEXACT);
    }
  }
  { /* NaN: non-finite; weights: refused; no such table: unsupported */
    hv_elemtype tg = {HV_TRI, 3, HV_GAUSS_LOBATTO}, t2 = {HV_TRI, 2, HV_GAUSS_LOBATTO};
    double G[20] = {0}, w[10] = {1, 1, 1, 1, 1, 1, 1, 1, 1, 1};
    hv_result r;
    G[5] = NAN;
    assert_int_equal(hv_certify(ws, &tg, G, NULL, NULL, &r), 0);
    assert_int_equal(r.status, HV_ST_NONFINITE);
    assert_int_equal(hv_certify(ws, &tg, G, w, NULL, &r), HV_EINVAL);
    assert_int_equal(hv_certify(ws, &t2, G, NULL, NULL, &r), HV_EUNSUPPORTED);
    assert_int_equal(hv_type_nnodes(&t2), HV_EUNSUPPORTED);
  }
}

/* The net's bound when the common power of two scales a component down into
 * the subnormals (gl.c): x spans 2^400, so s = -400, and y spans 2^-670, so
 * 2^s (y_j - y_0) is about 2^-1070 and loses its low bits (up to 2^-1075 a
 * node) before C is applied; a row of C with sum |C_ij| = L carries that into
 * up to L 2^-1075 on the control point, on top of the products' own
 * underflow.  The y values are chosen so that both errors add up in one row
 * (y_j 2^s = (k_j + r_j) 2^-1074 rounds to k_j, and C_ij k_j 2^-1074 rounds
 * up by almost half a unit), and the computed control point is compared with
 * the exact sum (in units of 2^-1074, in long double: far below the margin):
 * delta must bound the difference.  Failed before delta had the L term. */
static void test_net_subnormal_scaling(void **s) {
  int gi;
  (void)s;
  for (gi = 0; gi < hv__gl_ntypes; gi++) {
    const hv__gl_type *g = &hv__gl_types[gi];
    const hv__plan *pl = NULL;
    int ti, nn = g->nnodes, i, j, shift, best = 0;
    for (ti = 0; ti < NGL; ti++) {
      hv_elemtype t = GLT[ti];
      const hv__plan *p;
      t.basis = HV_LAGRANGE;
      p = hv__plan_find(ctx, &t, 0);
      if (p && p->gt->gmsh == g->gmsh) pl = p;
    }
    for (ti = 3; ti <= 4 && !pl; ti++) { /* MFEM's order-3 and 4 H1 pyramids (tests/test_families.c tests their maps) */
      hv_elemtype t = {HV_PYRAMID, ti, HV_GAUSS_LOBATTO};
      const hv__plan *p = hv__plan_find(ctx, &t, 0);
      if (p && p->gt->gmsh == g->gmsh) pl = p;
    }
    assert_non_null(pl);
    int k = pl->k;
    double xyz[HV__GL_MAXN * 3], Q[(HV__GL_MAXN + 1) * 3], xb[HV__GL_MAXN * 3], delta[3], bestsum = 0;
    long double ref = 0;
    for (i = 0; i < g->nrows; i++) { /* the row with the largest sum |C_ij| */
      double a = 0;
      for (j = 0; j < nn; j++) a += fabs(g->C[i * nn + j]);
      if (a > bestsum) { bestsum = a; best = i; }
    }
    memset(xyz, 0, sizeof xyz);
    for (j = 1; j < nn; j++) {
      double c = g->C[best * nn + j], r = c > 0 ? -0.4990234375 : 0.4990234375;
      long kk = 0;
      xyz[j * k] = 0x1p400;
      if (c != 0)
        for (kk = 4096; kk < 1 << 20; kk++) { /* fl(c kk eta) rounds away from c kk eta by > 0.45 eta, upward */
          double hi = c * (double)kk, lo = fma(c, (double)kk, -hi);
          double p = ldexp(ldexp((double)kk, -1074) * c, 1074); /* the subnormal product, in units of eta */
          if ((p - hi) - lo > 0.45) break;
        }
      xyz[j * k + 1] = ldexp((double)kk + r, -1074 + 400);
      ref += (long double)c * ((long double)kk + r);
    }
    assert_int_equal(hv__gl_net(pl, g, xyz, Q, delta, &shift, xb), 0);
    assert_int_equal(shift, -400 * k);
    {
      long double got = ldexpl((long double)Q[(size_t)pl->cp_of_row[best] * k + 1], 1074);
      long double d = got > ref ? got - ref : ref - got, bound = ldexpl((long double)delta[1], 1074);
      if (getenv("GLDEBUG")) print_message("type %d: error %.2Lf eta, delta %.2Lf eta\n", g->gmsh, d, bound);
      assert_true(d <= bound);
    }
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(test_same_map),
    cmocka_unit_test(test_never_valid_at_zero),
    cmocka_unit_test(test_surface_and_bad),
    cmocka_unit_test(test_net_subnormal_scaling),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
