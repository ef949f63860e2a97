/* The decision procedure: float path against exact path, invariances,
 * near-degenerate cases, statuses. */
#include "testutil.h"
#if defined(__SSE2__)
#include <xmmintrin.h>
#endif
#include <fenv.h>
#include <float.h>
#include <pthread.h>
#include <stdatomic.h>

static hv_context *ctx;
static hv_workspace *ws;
static int setup(void **s) { (void)s; return hv_context_new(&ctx) || hv_workspace_new(ctx, &ws); }
static int teardown(void **s) { (void)s; hv_workspace_free(ws); hv_context_free(ctx); return 0; }

static hv_result run(const hv_elemtype *t, const double *x, const double *w, int exact) {
  hv_options o;
  hv_result r;
  hv_options_default(&o);
  o.exact = exact;
  o.jmax = 1; /* every result's jmax_upper is checked (check_result) */
  assert_int_equal(hv_certify(ws, t, x, w, &o, &r), 0);
  return r;
}

/* the properties every result must have, whatever the path */
static void check_result(const hv_elemtype *t, const double *x, const hv_result *r) {
  assert_true(r->jmin_lower <= r->jmin_upper);
  if (r->verdict == HV_VALID) assert_true(r->jmin_lower > 0);
  if (r->verdict == HV_INVALID) {
    assert_true(r->jmin_upper <= 0);
    if (t->basis == HV_LAGRANGE) {
      /* the witness: J <= 0 there (direct evaluation, rounding tolerance) */
      double j = direct_jac(t, x, r->witness_ref), X[3];
      int c;
      assert_true(j <= 1e-9);
      /* and the physical witness is x there */
      direct_pos(t, x, r->witness_ref, X);
      for (c = 0; c < 3; c++) assert_close(r->witness_xyz[c], X[c], 1e-9);
    }
  }
  /* a proved lower bound: no sampled value of J is below it */
  if (t->basis == HV_LAGRANGE && isfinite(r->jmin_lower)) {
    int q;
    for (q = 0; q < 4; q++) {
      double xi[3];
      random_point(t->shape, xi);
      assert_true(direct_jac(t, x, xi) >= r->jmin_lower - 1e-9 * (1 + fabs(r->jmin_lower)));
    }
  }
  /* jmax_upper: a proved upper bound of J (so at least jmin_upper, J at a point) */
  if (r->verdict != HV_SKIPPED && r->status != HV_ST_NONFINITE && r->status != HV_ST_BADWEIGHT) {
    assert_false(isnan(r->jmax_upper));
    if (isfinite(r->jmin_upper)) assert_true(r->jmax_upper >= r->jmin_upper);
    if (t->basis == HV_LAGRANGE && isfinite(r->jmax_upper)) {
      int q;
      for (q = 0; q < 4; q++) {
        double xi[3];
        random_point(t->shape, xi);
        assert_true(direct_jac(t, x, xi) <= r->jmax_upper + 1e-9 * (1 + fabs(r->jmax_upper)));
      }
    }
  }
}

/* 10^4 random and adversarial elements: the float path (auto and never) never
 * contradicts the exact path; never may only say undecided. */
static void test_float_vs_exact(void **s) {
  static const hv_elemtype types[] = {{HV_TRI, 2, 0}, {HV_TET, 2, 0}, {HV_QUAD, 2, 0}, {HV_TRI, 3, 0},
                                      {HV_TET, 3, 0}, {HV_HEX, 1, 0}, {HV_PRISM, 2, 0}, {HV_TRI, 4, 0},
                                      {HV_QUAD, 3, 0}, {HV_HEX, 2, 0}, {HV_PRISM, 1, 0}, {HV_TET, 1, 0}};
  int i, agree = 0, undec_never = 0, ninvalid = 0, nsub = 0;
  (void)s;
  for (i = 0; i < 10000; i++) {
    const hv_elemtype *t = &types[i % 12];
    double x[HV__MAXNODES * 3];
    if (t->shape == HV_HEX && t->order == 2 && i % 5) continue; /* keep the run short */
    /* noise from tiny to element-breaking, so that every verdict occurs */
    double eps = ldexp(1.0, -(int)(rng_u64() % 12)) * 0.4;
    make_element(t, eps, x);
    if (i % 7 == 0) { /* adversarial: a node snapped onto another (J = 0 somewhere) */
      int nn = hv_type_nnodes(t), a = (int)(rng_u64() % nn), b = (int)(rng_u64() % nn), c, n = hv_shape_dim(t->shape);
      for (c = 0; c < n; c++) x[a * n + c] = x[b * n + c];
    }
    hv_result ra = run(t, x, NULL, HV_EXACT_AUTO), rn = run(t, x, NULL, HV_EXACT_NEVER),
              rx = run(t, x, NULL, HV_EXACT_ALWAYS);
    check_result(t, x, &ra); check_result(t, x, &rx);
    if (rx.verdict != HV_UNDECIDED) {
      assert_int_equal(ra.verdict == HV_UNDECIDED ? rx.verdict : ra.verdict, rx.verdict);
      assert_true(rn.verdict == rx.verdict || rn.verdict == HV_UNDECIDED);
    }
    if (rn.verdict != HV_UNDECIDED && rx.verdict != HV_UNDECIDED) assert_int_equal(rn.verdict, rx.verdict);
    /* statuses are proved too: auto and always agree */
    if (ra.verdict == HV_INVALID && rx.verdict == HV_INVALID && ra.status != rx.status) {
      print_message("i %d %s: auto %s sub %d exact %d wit %g %g %g / always %s sub %d wit %g %g %g\n", i, hv_type_name(t),
                    hv_status_name(ra.status), ra.subdomains, ra.exact, ra.witness_ref[0], ra.witness_ref[1], ra.witness_ref[2],
                    hv_status_name(rx.status), rx.subdomains, rx.witness_ref[0], rx.witness_ref[1], rx.witness_ref[2]);
    }
    if (ra.verdict == HV_INVALID && rx.verdict == HV_INVALID) assert_int_equal(ra.status, rx.status);
    agree += ra.verdict == rx.verdict;
    undec_never += rn.verdict == HV_UNDECIDED;
    ninvalid += rx.verdict == HV_INVALID;
    nsub += rx.subdomains > 1;
  }
  /* the mix exercises every branch */
  assert_true(ninvalid > 500);
  assert_true(nsub > 100);
  assert_true(undec_never > 0);
  print_message("float vs exact: %d agree (auto), %d undecided in never mode, %d invalid, %d subdivided\n",
                agree, undec_never, ninvalid, nsub);
}

/* Invalid at a corner with another corner positive: hv__certify_net's
 * shortcut (root_corner) must give what the search gives -- one sub-domain,
 * the witness a vertex of the element, its physical point that vertex's node
 * bit for bit, the status the exact path proves -- for every family; and it
 * must be reached (counted), so that the test cannot pass on the search alone. */
static void test_corner_witness(void **s) {
  static const hv_elemtype types[] = {{HV_TRI, 2, 0}, {HV_QUAD, 2, 0}, {HV_TET, 2, 0}, {HV_HEX, 2, 0},
                                      {HV_PRISM, 2, 0}, {HV_TET, 3, 0}, {HV_TRI, 3, 0}};
  int ti, i;
  (void)s;
  for (ti = 0; ti < 7; ti++) {
    const hv_elemtype *t = &types[ti];
    int n = hv_shape_dim(t->shape), nn = hv_type_nnodes(t), hits = 0;
    for (i = 0; i < 300; i++) {
      double x[HV__MAXNODES * 3];
      int k, c, found = -1;
      make_element(t, 0.45, x);
      hv_result r = run(t, x, NULL, HV_EXACT_AUTO);
      check_result(t, x, &r);
      if (r.verdict != HV_INVALID || r.subdomains != 1 || r.exact) continue;
      for (k = 0; k < nn && found < 0; k++) { /* a vertex node at the witness? */
        int al[3], ord = t->order, same = 1;
        assert_int_equal(hv_type_node_lattice(t, k, al), 0);
        for (c = 0; c < n; c++) same &= r.witness_ref[c] * ord == al[c] && (al[c] == 0 || al[c] == ord);
        if (same) found = k;
      }
      if (found < 0) continue; /* a probe's witness (inside) */
      hits++;
      for (c = 0; c < n; c++) assert_true(r.witness_xyz[c] == x[found * n + c]);
      hv_result rx = run(t, x, NULL, HV_EXACT_ALWAYS);
      assert_int_equal(rx.verdict, HV_INVALID);
      assert_int_equal(r.status, rx.status);
      assert_true(r.jmin_upper <= 0 && r.jmin_lower <= rx.jmin_upper);
    }
    assert_true(hits > 10);
  }
}

static void transform(const hv_elemtype *t, const double *x, double *y, const double *off, int e2, int mirror) {
  int i, c, n = hv_shape_dim(t->shape), nn = hv_type_nnodes(t);
  for (i = 0; i < nn; i++)
    for (c = 0; c < n; c++) {
      double v = ldexp(x[i * n + c], e2);
      if (mirror && c == 0) v = -v;
      y[i * n + c] = v + off[c];
    }
}

static void test_invariances(void **s) {
  int ti, rep;
  (void)s;
  for (ti = 0; ti < NALL; ti++) {
    const hv_elemtype *t = &ALL_TYPES[ti];
    for (rep = 0; rep < 6; rep++) {
      double x[HV__MAXNODES * 3], y[HV__MAXNODES * 3], off[3] = {0, 0, 0};
      make_element(t, rep < 3 ? 0.02 : 0.25, x);
      hv_result r0 = run(t, x, NULL, HV_EXACT_AUTO);
      /* scaling by powers of two: the same verdict, bounds scaled exactly */
      transform(t, x, y, off, -30, 0);
      hv_result r1 = run(t, y, NULL, HV_EXACT_AUTO);
      assert_int_equal(r1.verdict, r0.verdict);
      transform(t, x, y, off, 20, 0);
      assert_int_equal(run(t, y, NULL, HV_EXACT_AUTO).verdict, r0.verdict);
      /* translation (offset 1e6: rounding of the coordinates changes the
       * element slightly; for well-shaped ones the verdict must stay valid) */
      off[0] = 1e6; off[1] = -3e5; off[2] = 7e5;
      transform(t, x, y, off, 0, 0);
      hv_result r2 = run(t, y, NULL, HV_EXACT_AUTO);
      if (r0.verdict == HV_VALID && r0.jmin_lower > 1e-6) assert_int_equal(r2.verdict, HV_VALID);
      /* scaled by ~1e-9 and offset: still decided the same for well-shaped elements */
      off[0] = 1.5; off[1] = 2.5; off[2] = -0.5;
      transform(t, x, y, off, -30, 0);
      hv_result r3 = run(t, y, NULL, HV_EXACT_AUTO);
      if (r0.verdict == HV_VALID && r0.jmin_lower > 1e-3) assert_int_equal(r3.verdict, HV_VALID);
    }
    /* mirror image of a straight element: valid <-> invalid, reversed */
    double x[HV__MAXNODES * 3], y[HV__MAXNODES * 3], off[3] = {0, 0, 0};
    make_element(t, 0, x);
    assert_int_equal(run(t, x, NULL, HV_EXACT_AUTO).verdict, HV_VALID);
    transform(t, x, y, off, 0, 1);
    hv_result rm = run(t, y, NULL, HV_EXACT_AUTO);
    assert_int_equal(rm.verdict, HV_INVALID);
    assert_int_equal(rm.status, HV_ST_REVERSED);
  }
}

/* Orientation-preserving symmetries of the reference element renumber the
 * nodes without changing the map's image: the verdict stays.  Simplices: even
 * permutations of the barycentric coordinates; boxes: a quarter turn in the
 * (xi_1, xi_2) plane.  Node j of the new element is the old node whose lattice
 * point is the image of node j's. */
static int sym_lattice(const hv_elemtype *t, const int *a, int *b) {
  int p = t->order, n = hv_shape_dim(t->shape), k;
  if (t->shape == HV_TRI || t->shape == HV_TET) {
    int lam[4], mu[4];
    lam[0] = p; for (k = 0; k < n; k++) { lam[k + 1] = a[k]; lam[0] -= a[k]; }
    /* 3-cycle (0 1 2): even */
    mu[0] = lam[1]; mu[1] = lam[2]; mu[2] = lam[0]; mu[3] = n == 3 ? lam[3] : 0;
    for (k = 0; k < n; k++) b[k] = mu[k + 1];
  } else if (t->shape == HV_PRISM) { /* the 3-cycle on the triangle, the segment kept */
    int l0 = p - a[0] - a[1];
    b[0] = a[1]; b[1] = l0; b[2] = a[2];
  } else { /* (u, v) -> (p - v, u): a rotation, determinant +1 */
    b[0] = p - a[1]; b[1] = a[0]; if (n == 3) b[2] = a[2];
  }
  return 0;
}

static void test_symmetries(void **s) {
  int ti, rep;
  (void)s;
  for (ti = 0; ti < NALL; ti++) {
    const hv_elemtype *t = &ALL_TYPES[ti];
    int nn = hv_type_nnodes(t), n = hv_shape_dim(t->shape), i, j, c, map[HV__MAXNODES];
    for (j = 0; j < nn; j++) {
      int a[3], b[3], q[3];
      hv_type_node_lattice(t, j, a);
      sym_lattice(t, a, b);
      map[j] = -1;
      for (i = 0; i < nn; i++) {
        hv_type_node_lattice(t, i, q);
        if (q[0] == b[0] && q[1] == b[1] && (n == 2 || q[2] == b[2])) map[j] = i;
      }
      assert_true(map[j] >= 0);
    }
    for (rep = 0; rep < 8; rep++) {
      double x[HV__MAXNODES * 3], y[HV__MAXNODES * 3];
      make_element(t, 0.02 + 0.05 * rep, x);
      for (j = 0; j < nn; j++) for (c = 0; c < n; c++) y[j * n + c] = x[map[j] * n + c];
      hv_result r0 = run(t, x, NULL, HV_EXACT_AUTO), r1 = run(t, y, NULL, HV_EXACT_AUTO);
      assert_int_equal(r0.verdict, r1.verdict);
      if (r0.verdict == HV_VALID) assert_true(r1.jmin_lower <= r0.jmin_upper && r0.jmin_lower <= r1.jmin_upper);
    }
  }
}

/* P2 triangle (0,0) (1,0) (0,1) whose edge 01 node makes J(vertex 0) = 4 d
 * exactly: d/dxi1 = 4 m01 - x1 - 3 x0 = (4 (0.25 + d) - 1, 0.4) and d/dxi2 = (0, 1). */
static void p2_tri(double d, double *x) {
  double v[12] = {0, 0, 1, 0, 0, 1, 0.25, 0.1, 0.5, 0.5, 0, 0.5};
  v[6] += d;
  memcpy(x, v, sizeof v);
}

static void test_zero_at_vertex(void **s) {
  hv_elemtype t = {HV_TRI, 2, HV_LAGRANGE};
  double x[12];
  (void)s;
  p2_tri(0, x);
  hv_result r = run(&t, x, NULL, HV_EXACT_AUTO);
  assert_int_equal(r.verdict, HV_INVALID);   /* J = 0 exactly at vertex 0 */
  assert_int_equal(r.exact, 1);              /* only exact arithmetic proves a zero */
  assert_true(r.witness_ref[0] == 0 && r.witness_ref[1] == 0);
  assert_true(r.jmin_upper <= 0);
  hv_result rn = run(&t, x, NULL, HV_EXACT_NEVER);
  assert_int_equal(rn.verdict, HV_UNDECIDED);
  assert_int_equal(rn.status, HV_ST_INEXACT);
  /* +-1e-12 relative: J(vertex 0) = 4 d */
  p2_tri(0x1p-40, x);
  hv_result rp = run(&t, x, NULL, HV_EXACT_AUTO), rpx = run(&t, x, NULL, HV_EXACT_ALWAYS);
  assert_int_equal(rp.verdict, rpx.verdict);
  assert_int_equal(rp.verdict, HV_VALID);
  assert_true(rp.jmin_lower > 0 && rp.jmin_lower <= 4 * 0x1p-40);
  p2_tri(-0x1p-40, x);
  hv_result rq = run(&t, x, NULL, HV_EXACT_AUTO);
  assert_int_equal(rq.verdict, HV_INVALID);
  assert_true(rq.witness_ref[0] == 0 && rq.witness_ref[1] == 0);
  assert_int_equal(rq.status, HV_ST_TANGLED);
}

/* Bezier Q3 quad x = ((u - 1/2)^3, Y(v)): J = 3 (u - 1/2)^2 Y'(v) >= 0 with
 * J = 0 exactly on the dyadic line u = 1/2; control points of (u-1/2)^3 are
 * (-1/8, 1/8, -1/8, 1/8). */
static void test_zero_inside(void **s) {
  hv_elemtype t = {HV_QUAD, 3, HV_BEZIER};
  double x[32], bu[4] = {-0.125, 0.125, -0.125, 0.125}, cv[4] = {0, 0.25, 0.75, 1};
  int i;
  (void)s;
  for (i = 0; i < 16; i++) {
    int a[3];
    hv_type_node_lattice(&t, i, a);
    x[2 * i] = bu[a[0]]; x[2 * i + 1] = cv[a[1]];
  }
  hv_result r = run(&t, x, NULL, HV_EXACT_AUTO);
  assert_int_equal(r.verdict, HV_INVALID);
  assert_true(r.witness_ref[0] == 0.5);
  assert_true(r.jmin_upper <= 0 && r.jmin_lower <= 0);
  assert_int_equal(r.status, HV_ST_TANGLED);
  hv_result rn = run(&t, x, NULL, HV_EXACT_NEVER);
  assert_int_equal(rn.verdict, HV_UNDECIDED);
}

static void test_statuses(void **s) {
  hv_elemtype t = {HV_TET, 2, HV_LAGRANGE}, tb = {HV_TRI, 2, HV_BEZIER};
  double x[30], w[6] = {1, 1, 1, 1, 1, 1}, xb[12];
  hv_result r;
  hv_options o;
  (void)s;
  make_element(&t, 0.01, x);
  x[7] = NAN;
  r = run(&t, x, NULL, HV_EXACT_AUTO);
  assert_int_equal(r.verdict, HV_UNDECIDED); assert_int_equal(r.status, HV_ST_NONFINITE);
  x[7] = INFINITY;
  r = run(&t, x, NULL, HV_EXACT_AUTO);
  assert_int_equal(r.status, HV_ST_NONFINITE);
  /* collapsed: every node at one point */
  memset(x, 0, sizeof x);
  r = run(&t, x, NULL, HV_EXACT_AUTO);
  assert_int_equal(r.verdict, HV_INVALID); assert_int_equal(r.status, HV_ST_COLLAPSED);
  /* weights */
  make_element(&tb, 0.01, xb);
  w[3] = 0;
  r = run(&tb, xb, w, HV_EXACT_AUTO);
  assert_int_equal(r.verdict, HV_UNDECIDED); assert_int_equal(r.status, HV_ST_BADWEIGHT);
  w[3] = -1;
  assert_int_equal(run(&tb, xb, w, HV_EXACT_AUTO).status, HV_ST_BADWEIGHT);
  w[3] = 2;
  assert_int_equal(run(&tb, xb, w, HV_EXACT_AUTO).verdict, HV_VALID);
  /* weights with a Lagrange basis: an argument error */
  assert_int_equal(hv_certify(ws, &t, x, w, NULL, &r), HV_EINVAL);
  /* tangled: a mid-edge node pushed across the element */
  make_element(&t, 0, x);
  x[3 * 4 + 1] += 2.0;
  r = run(&t, x, NULL, HV_EXACT_AUTO);
  assert_int_equal(r.verdict, HV_INVALID); assert_int_equal(r.status, HV_ST_TANGLED);
  check_result(&t, x, &r);
  /* budget: a valid element that needs subdivision, with a budget of one */
  hv_elemtype tl = {HV_TRI, 2, HV_LAGRANGE};
  int tries = 0;
  do {
    make_element(&tl, 0.3, xb);
    r = run(&tl, xb, NULL, HV_EXACT_AUTO);
    assert_true(++tries < 10000);
  } while (!(r.verdict == HV_VALID && r.subdomains > 3));
  hv_options_default(&o); o.max_subdomains = 1;
  assert_int_equal(hv_certify(ws, &tl, xb, NULL, &o, &r), 0);
  assert_int_equal(r.verdict, HV_UNDECIDED); assert_int_equal(r.status, HV_ST_BUDGET);
  assert_true(r.jmin_lower <= r.jmin_upper && r.jmin_lower <= 0 && r.jmin_upper > 0);
  hv_options_default(&o);
  assert_int_equal(hv_certify(ws, &tl, xb, NULL, &o, &r), 0);
  assert_int_equal(r.verdict, HV_VALID);
  assert_true(r.subdomains > 1);
  /* unsupported */
  hv_elemtype bad = {HV_HEX, 5, HV_LAGRANGE};
  assert_int_equal(hv_certify(ws, &bad, x, NULL, NULL, &r), HV_EUNSUPPORTED);
}

static hv_result run_opt(const hv_elemtype *t, const double *x, int budget, int depth, int exact) {
  hv_options o;
  hv_result r;
  hv_options_default(&o);
  if (budget) o.max_subdomains = budget;
  if (depth >= 0) o.max_depth = depth;
  o.exact = exact;
  assert_int_equal(hv_certify(ws, t, x, NULL, &o, &r), 0);
  return r;
}

/* The undecided tail: near-degenerate elements of every family, min J at a
 * relative margin of 1e-3 .. 1e-15 on either side of 0, as they are and
 * translated by 1e6.  x_t = x_straight + t d is valid at t = 0; t* (where min J
 * reaches 0) is found by bisection with a huge budget, then x_{t* (1 +- delta)}
 * must be decided at DEFAULT options, with the verdict of the huge budget.
 * (Before the depth limit became geometric, 15 of 84 were undecided at 1e-9.) */
static void test_undecided_tail(void **s) {
  int ti, sd, k, undec = 0, total = 0;
  (void)s;
  for (ti = 0; ti < NALL; ti++) {
    const hv_elemtype *t = &ALL_TYPES[ti];
    if ((t->shape == HV_TRI || t->shape == HV_TET) && t->order == 1) continue; /* J constant */
    int nn = hv_type_nnodes(t), n = hv_shape_dim(t->shape), i, c, kk, it;
    for (sd = 0; sd < 3; sd++) {
      double x0[HV__MAXNODES * 3], d[HV__MAXNODES * 3], x[HV__MAXNODES * 3], A[3][3], lo = 0, hi = 1;
      int found = 0;
      for (c = 0; c < 3; c++) for (kk = 0; kk < 3; kk++) A[c][kk] = (c == kk) + 0.2 * rng_sym();
      for (i = 0; i < nn; i++) {
        int al[3];
        hv_type_node_lattice(t, i, al);
        for (c = 0; c < n; c++) {
          double v = 0;
          for (kk = 0; kk < n; kk++) v += A[c][kk] * al[kk] / (double)t->order;
          x0[i * n + c] = v; d[i * n + c] = 0.3 * rng_sym();
        }
      }
      if (run_opt(t, x0, 0, -1, HV_EXACT_AUTO).verdict != HV_VALID) continue;
      for (it = 0; it < 12 && !found; it++) {
        for (i = 0; i < nn * n; i++) x[i] = x0[i] + hi * d[i];
        if (run_opt(t, x, 100000, 1000, HV_EXACT_AUTO).verdict == HV_INVALID) found = 1;
        else { lo = hi; hi *= 2; }
      }
      if (!found) continue;
      for (it = 0; it < 200; it++) {
        double m = 0.5 * (lo + hi);
        if (m == lo || m == hi) break;
        for (i = 0; i < nn * n; i++) x[i] = x0[i] + m * d[i];
        hv_result r = run_opt(t, x, 1000000, 1000, HV_EXACT_AUTO);
        if (r.verdict == HV_VALID) lo = m; else if (r.verdict == HV_INVALID) hi = m; else break;
      }
      for (k = 0; k < 12; k++) {
        double delta = pow(10, -3.0 * (k % 5 + 1)) * (k < 5 ? -1 : 1), tt = lo * (1 + delta), shift = 0;
        if (k >= 10) { delta = k == 10 ? -1e-9 : 1e-9; tt = lo * (1 + delta); shift = 1e6; }
        for (i = 0; i < nn * n; i++) x[i] = x0[i] + tt * d[i] + shift;
        hv_result r = run_opt(t, x, 0, -1, HV_EXACT_AUTO), rx = run_opt(t, x, 1000000, 1000, HV_EXACT_AUTO);
        total++;
        if (r.verdict == HV_UNDECIDED) {
          undec++;
          print_message("undecided: %s seed %d delta %g shift %g: %s after %d sub-domains\n", hv_type_name(t), sd,
                        delta, shift, hv_status_name(r.status), r.subdomains);
        } else if (rx.verdict != HV_UNDECIDED) assert_int_equal(r.verdict, rx.verdict);
        check_result(t, x, &r);
      }
    }
  }
  assert_true(total > 300);
  assert_int_equal(undec, 0);
}

/* A depth limit is reported as depth, never as budget, and does not stop the
 * search elsewhere: with max_depth 0 nothing is split. */
static void test_depth_status(void **s) {
  hv_elemtype tl = {HV_TRI, 2, HV_LAGRANGE};
  double xb[HV__MAXNODES * 3];
  hv_result r;
  int tries = 0;
  (void)s;
  do {
    make_element(&tl, 0.3, xb);
    r = run(&tl, xb, NULL, HV_EXACT_AUTO);
    assert_true(++tries < 10000);
  } while (!(r.verdict == HV_VALID && r.subdomains > 3));
  r = run_opt(&tl, xb, 0, 0, HV_EXACT_AUTO);
  assert_int_equal(r.verdict, HV_UNDECIDED); assert_int_equal(r.status, HV_ST_DEPTH);
  assert_int_equal(r.subdomains, 1);
  assert_true(r.jmin_lower <= 0 && r.jmin_upper > 0);
  r = run_opt(&tl, xb, 0, 0, HV_EXACT_ALWAYS);
  assert_int_equal(r.verdict, HV_UNDECIDED); assert_int_equal(r.status, HV_ST_DEPTH);
  r = run_opt(&tl, xb, 1, -1, HV_EXACT_AUTO);
  assert_int_equal(r.status, HV_ST_BUDGET);
  /* a witness found after a piece was set aside: the lower bound includes the
   * set-aside piece (it was the witness piece's own; found by review: -0.124
   * reported, J(11/64, 1) = -0.245) */
  {
    hv_elemtype tq = {HV_QUAD, 2, HV_LAGRANGE};
    static const double xq[18] = {-0.07933263863881139, -0.18835645493117575, 1.1474479237899886, 0.17962418914460274,
                                  1.0118541980442797, 1.5256050986835072, -0.47200874318116226, 1.1808175516534207,
                                  0.54913859556011702, -0.14696055851057957, 0.93416797501231286, 0.91530138417680806,
                                  0.15555551745823831, 1.0134385863851163, -0.10879677089976239, 0.53291900066162623,
                                  0.68314943115372451, 0.72631071686981818};
    const double pt[3] = {11.0 / 64, 1, 0};
    int m;
    for (m = 0; m < 3; m++) {
      r = run_opt(&tq, xq, 0, 1, m);
      assert_int_equal(r.verdict, HV_INVALID);
      assert_true(r.jmin_lower <= direct_jac(&tq, xq, pt));
    }
  }
  /* options out of range are argument errors, not silently clamped */
  hv_options o;
  hv_options_default(&o); o.jmax = 2;
  assert_int_equal(hv_certify(ws, &tl, xb, NULL, &o, &r), HV_EINVAL);
  hv_options_default(&o); o.exact = 42;
  assert_int_equal(hv_certify(ws, &tl, xb, NULL, &o, &r), HV_EINVAL);
  hv_options_default(&o); o.max_depth = 1001;
  assert_int_equal(hv_certify(ws, &tl, xb, NULL, &o, &r), HV_EINVAL);
  hv_options_default(&o); o.max_subdomains = 0;
  assert_int_equal(hv_certify(ws, &tl, xb, NULL, &o, &r), HV_EINVAL);
  hv_options_default(NULL); /* harmless */
}

/* Statuses are proved and do not depend on the arithmetic mode:
 * - x = (xi1, -xi2^2): J = -2 xi2, 0 on an edge and < 0 elsewhere: degenerate
 *   (it was called tangled: a corner of -J > 0 was taken for J > 0);
 * - x = (xi1, -e xi2 - xi2^2), e = 2^-50: J = -e - 2 xi2 < 0 everywhere but
 *   within rounding of 0 on an edge: reversed with auto and always (auto was
 *   tangled: the loop on -J never went exact), degenerate with never. */
static void test_status_proved(void **s) {
  hv_elemtype t = {HV_TRI, 2, HV_LAGRANGE};
  double x[12] = {0, 0, 1, 0, 0, -1, 0.5, 0, 0.5, -0.25, 0, -0.25};
  const double e = 0x1p-50;
  double y[12] = {0, 0, 1, 0, 0, -1 - e, 0.5, 0, 0.5, -0.25 - e / 2, 0, -0.25 - e / 2};
  int m;
  (void)s;
  for (m = 0; m < 3; m++) {
    hv_result r = run(&t, x, NULL, m);
    assert_int_equal(r.verdict, HV_INVALID); assert_int_equal(r.status, HV_ST_DEGENERATE);
    r = run(&t, y, NULL, m);
    assert_int_equal(r.verdict, HV_INVALID);
    assert_int_equal(r.status, m == HV_EXACT_NEVER ? HV_ST_DEGENERATE : HV_ST_REVERSED);
  }
}

/* A NaN or infinite coefficient never lets a net pass the sufficient test (a
 * comparison with NaN is false: a plain min would skip it), whether one net
 * at a time or four in lanes. */
static void test_nan_coefficient(void **s) {
  static const hv_elemtype types[] = {{HV_TRI, 2, 0}, {HV_TET, 2, 0}, {HV_HEX, 2, 0}};
  int ti, i, l;
  (void)s;
  for (ti = 0; ti < 3; ti++) {
    const hv__plan *pl = hv__plan_find(ctx, &types[ti], 0);
    int nj = pl->jsp.n;
    double *N = malloc(sizeof(double) * nj), *N4 = malloc(sizeof(double) * 4 * nj), err4[4] = {1e-12, 1e-12, 1e-12, 1e-12};
    hv_result r[4];
    int use[4] = {1, 1, 1, 1}, done[4];
    for (i = 0; i < nj; i++) {
      N[i] = 1;
      for (l = 0; l < 4; l++) N4[4 * i + l] = 1;
    }
    assert_int_equal(hv__sufficient(pl, N, 1, 1e-12, 1, 0, r), 1); /* the control: valid */
    for (i = 0; i < nj; i += nj / 3 + 1) {
      double bad = i % 2 ? NAN : INFINITY;
      N[i] = bad;
      assert_int_equal(hv__sufficient(pl, N, 1, 1e-12, 1, 0, r), 0);
      N[i] = 1;
      N4[4 * i + 2] = bad;
      double st4[8];
      hv__sufficient4(pl, N4, err4, 1, use, 0, done, r);
      hv__lanes_stats(N4, nj, st4);
      assert_int_equal(done[0], 1); assert_int_equal(done[1], 1);
      assert_int_equal(done[2], 0); assert_int_equal(done[3], 1);
      /* the lane statistics handed to hv__certify_net: NaN min for the bad lane */
      assert_true(st4[4] != st4[4]);
      assert_true(st4[0] == 1 && st4[1] == 1);
      N4[4 * i + 2] = 1;
    }
    free(N); free(N4);
  }
}

/* Tiny and denormal weights: the exact path's integers are huge, and its
 * bounds once overflowed to "[inf, inf] (proved)" for a valid element.  Every
 * bound must now be a finite proved interval (0 and 2^-999 where S itself is
 * below the doubles). */
static void test_tiny_weights(void **s) {
  hv_elemtype t = {HV_TRI, 2, HV_BEZIER};
  double x[12] = {0, 0, 1, 0, 0, 1, 0.5, 0, 0.5, 0.5, 0, 0.5};
  double ws_[][6] = {{1e-300, 1, 1, 1, 1, 1}, {1, 1, 1, 1e-300, 1, 1}, {4.9e-324, 1, 1, 1, 1, 1},
                     {1e300, 1, 1, 1, 1, 1e-300}, {1e-200, 1e-200, 1e-200, 1e-200, 1e-200, 1e-200}};
  int k, m;
  (void)s;
  for (k = 0; k < 5; k++)
    for (m = 0; m < 2; m++) {
      hv_result r = run(&t, x, ws_[k], m);
      assert_int_equal(r.verdict, HV_VALID);
      assert_true(r.jmin_lower >= 0 && r.jmin_lower <= r.jmin_upper);
      if (r.exact) assert_true(r.jmin_upper < INFINITY);
    }
  /* a weight that underflows when the largest is scaled to [1, 2): double
   * claims nothing (the float net would be that of another element) */
  double wu[6] = {0x1p40, 1, 1, 0x1.0000000000001p-1000, 1, 1};
  hv_result rn = run(&t, x, wu, HV_EXACT_NEVER), ra = run(&t, x, wu, HV_EXACT_AUTO);
  assert_int_equal(rn.verdict, HV_UNDECIDED); assert_int_equal(rn.status, HV_ST_INEXACT);
  assert_int_equal(ra.exact, 1);
}

/* Bounds mean something at any scale where J is a double: an element scaled
 * by 2^k has J scaled by 2^(n k) exactly; the bounds follow (they were [0, inf]
 * beyond a 2^900 factor).  Where J leaves the doubles they saturate at 0 and
 * 2^-999, or DBL_MAX and inf, never a wrong side. */
static void test_bounds_any_scale(void **s) {
  static const hv_elemtype types[] = {{HV_TET, 2, 0}, {HV_TRI, 3, 0}, {HV_HEX, 2, 0}};
  int ti, ki, i, tries;
  (void)s;
  for (ti = 0; ti < 3; ti++) {
    const hv_elemtype *t = &types[ti];
    int nn = hv_type_nnodes(t), n = hv_shape_dim(t->shape);
    double x[HV__MAXNODES * 3], y[HV__MAXNODES * 3];
    hv_result r0;
    tries = 0;
    do { make_element(t, 0.05, x); r0 = run(t, x, NULL, HV_EXACT_AUTO); assert_true(++tries < 1000); }
    while (r0.verdict != HV_VALID);
    static const int ks[] = {-320, -200, 200, 320, -400, 400};
    for (ki = 0; ki < 6; ki++) {
      int k = ks[ki], m;
      for (i = 0; i < nn * n; i++) y[i] = ldexp(x[i], k);
      for (m = 0; m < 2; m++) {
        hv_result r = run(t, y, NULL, m);
        assert_int_equal(r.verdict, HV_VALID);
        double lo = ldexp(r0.jmin_lower, n * k), hi = ldexp(r0.jmin_upper, n * k);
        assert_true(r.jmin_lower <= r.jmin_upper && r.jmin_lower >= 0);
        if (lo >= 0x1p-990 && hi <= 0x1p1000) { /* J a double: the same bounds, scaled */
          assert_close(r.jmin_lower / lo, 1, 1e-9);
          assert_close(r.jmin_upper / hi, 1, 1e-9);
        } else if (lo < 0x1p-990) {
          assert_true(r.jmin_upper <= 0x1p-999 || r.jmin_upper <= ldexp(hi, 1));
        } else assert_true(r.jmin_lower >= 0x1p1000 || r.jmin_lower == DBL_MAX);
      }
    }
  }
}

/* Verdicts do not depend on the scale, in exact arithmetic too: elements
 * scaled so that J is about 2^-1150 (below the doubles: the exact loop's ordering keys once
 * underflowed to 0, a positive piece was popped first and a tangled element
 * was called valid -- found by fuzz_certify) and 2^300. */
static void test_exact_any_scale(void **s) {
  static const hv_elemtype types[] = {{HV_TET, 2, 0}, {HV_TRI, 3, 0}, {HV_HEX, 2, 0}, {HV_TET, 4, 1}, {HV_PRISM, 2, 0}};
  int ti, rep, i, ninv = 0, nsub = 0;
  (void)s;
  for (ti = 0; ti < 5; ti++) {
    const hv_elemtype *t = &types[ti];
    int nn = hv_type_nnodes(t), n = hv_shape_dim(t->shape);
    for (rep = 0; rep < 40; rep++) {
      double x[HV__MAXNODES * 3], y[HV__MAXNODES * 3];
      make_element(t, 0.15, x);
      hv_result r0 = run(t, x, NULL, HV_EXACT_ALWAYS);
      if (r0.verdict == HV_UNDECIDED) continue;
      ninv += r0.verdict == HV_INVALID; nsub += r0.subdomains > 1;
      int ks[2] = {-1150 / n, 300}, k; /* J about 2^-1150: below the doubles */
      for (k = 0; k < 2; k++) {
        for (i = 0; i < nn * n; i++) y[i] = ldexp(x[i], ks[k]);
        hv_result ra = run(t, y, NULL, HV_EXACT_AUTO), rx = run(t, y, NULL, HV_EXACT_ALWAYS);
        assert_int_equal(rx.verdict, r0.verdict);
        if (ra.verdict != HV_UNDECIDED) assert_int_equal(ra.verdict, r0.verdict);
        assert_true(rx.jmin_lower <= rx.jmin_upper);
      }
    }
  }
  assert_true(ninv > 20 && nsub > 20);
}

/* Every public function checks its arguments: NULL outputs and objects,
 * out-of-range counts give HV_EINVAL, never a crash; a rounding mode other
 * than nearest gives HV_EFPENV (every error bound assumes it). */
static void test_arguments(void **s) {
  hv_elemtype t = {HV_TRI, 2, HV_LAGRANGE}, bad = {HV_TRI, 9, HV_LAGRANGE};
  double x[12] = {0, 0, 1, 0, 0, 1, 0.5, 0, 0.5, 0.5, 0, 0.5}, coef[16], err;
  hv_workspace *w = (hv_workspace *)&err;
  hv_result r;
  int a[3], n = 16;
  (void)s;
  assert_int_equal(hv_context_new(NULL), HV_EINVAL);
  assert_int_equal(hv_workspace_new(NULL, &w), HV_EINVAL);
  assert_null(w);
  assert_int_equal(hv_workspace_new(ctx, NULL), HV_EINVAL);
  assert_int_equal(hv_type_from_gmsh(9, NULL), HV_EINVAL);
  assert_int_equal(hv_type_node_lattice(&t, 0, NULL), HV_EINVAL);
  assert_int_equal(hv_type_node_lattice(NULL, 0, a), HV_EINVAL);
  assert_int_equal(hv_type_node_lattice(&t, 6, a), HV_EINVAL);
  assert_int_equal(hv_control_coefficients(ws, &t, x, NULL, coef, &n, NULL), HV_EINVAL);
  assert_int_equal(hv_control_coefficients(ws, &t, x, NULL, coef, NULL, &err), HV_EINVAL);
  assert_int_equal(hv_control_coefficients(NULL, &t, x, NULL, coef, &n, &err), HV_EINVAL);
  assert_int_equal(hv_certify(ws, &t, NULL, NULL, NULL, &r), HV_EINVAL);
  assert_int_equal(hv_certify(ws, &t, x, NULL, NULL, NULL), HV_EINVAL);
  assert_int_equal(hv_certify(ws, NULL, x, NULL, NULL, &r), HV_EINVAL);
  assert_int_equal(hv_certify(ws, &bad, x, NULL, NULL, &r), HV_EUNSUPPORTED);
  assert_int_equal(hv_certify_mesh(ctx, NULL, NULL, 1, &r), HV_EINVAL);
  assert_int_equal(hv_certify_patches(ctx, NULL, -1, NULL, 1, NULL, &r), HV_EINVAL);
  hv_mesh m;
  memset(&m, 0, sizeof m);
  assert_int_equal(hv_mesh_skip_reason(&m, 0), HV_EINVAL);
  assert_int_equal(hv_mesh_skip_reason(NULL, 0), HV_EINVAL);
  assert_int_equal(hv_certify(ws, &t, x, NULL, NULL, &r), 0);
  /* the rounding mode */
  assert_int_equal(fesetround(FE_UPWARD), 0);
  int rc = hv_certify(ws, &t, x, NULL, NULL, &r);
  fesetround(FE_TONEAREST);
  assert_int_equal(rc, HV_EFPENV);
  assert_string_equal(hv_strerror(HV_EFPENV), "the floating-point environment is not round-to-nearest with "
                      "subnormals (rounding mode, or flush-to-zero as -ffast-math programs set)");
  assert_int_equal(hv_certify(ws, &t, x, NULL, NULL, &r), 0);
#if defined(__SSE2__)
  { /* flush-to-zero (MXCSR bit 15) and denormals-are-zero (bit 6), as a program
     * linked with -ffast-math starts: refused, as the bounds assume subnormals */
    unsigned csr = _mm_getcsr(), bits[2] = {0x8000, 0x0040};
    int k;
    for (k = 0; k < 2; k++) {
      _mm_setcsr(csr | bits[k]);
      rc = hv_certify(ws, &t, x, NULL, NULL, &r);
      _mm_setcsr(csr);
      if (rc != HV_EFPENV) print_error("csr %x bit %x: rc %d\n", csr, bits[k], rc);
      assert_int_equal(rc, HV_EFPENV);
    }
    assert_int_equal(hv_certify(ws, &t, x, NULL, NULL, &r), 0);
  }
#endif
}

/* hv_certify_mesh (OpenMP, 4-lane kernels) gives, element by element, exactly
 * what hv_certify gives alone */
static void test_mesh_equals_single(void **s) {
  static const char *files[] = {"tests/data/box-tet10-perturbed.msh", "tests/data/cube-hex27-perturbed.msh",
                                "tests/data/slab-prism18-perturbed.msh", "tests/data/disk-tri10-perturbed.msh",
                                "tests/data/square-quad9-perturbed.msh"};
  unsigned f;
  (void)s;
  for (f = 0; f < sizeof files / sizeof files[0]; f++) {
    hv_mesh m;
    char err[256];
    size_t e;
    int th;
    assert_int_equal(hv_read_msh(files[f], &m, err, sizeof err), 0);
    hv_result *r = malloc(sizeof(hv_result) * m.nelem);
    hv_options oj;
    hv_options_default(&oj);
    oj.jmax = 1; /* the lanes' jmax_upper equals the one-element path's */
    for (th = 1; th <= 2; th++) {
      assert_int_equal(hv_certify_mesh(ctx, &m, &oj, th, r), 0);
      for (e = 0; e < m.nelem; e++) {
        hv_elemtype t;
        hv_result one;
        double x[HV__MAXNODES * 3];
        int i, c, n;
        if (r[e].verdict == HV_SKIPPED) { assert_true(hv_mesh_skip_reason(&m, e) != 0); continue; }
        assert_int_equal(hv_type_from_gmsh(m.gmsh_type[e], &t), 0);
        n = hv_shape_dim(t.shape);
        for (i = 0; i < hv_type_nnodes(&t); i++)
          for (c = 0; c < n; c++) x[i * n + c] = m.xyz[3 * m.conn[m.conn_ptr[e] + i] + c];
        assert_int_equal(hv_certify(ws, &t, x, NULL, &oj, &one), 0);
        assert_int_equal(one.verdict, r[e].verdict);
        assert_int_equal(one.status, r[e].status);
        assert_true(one.jmin_lower == r[e].jmin_lower && one.jmin_upper == r[e].jmin_upper);
        assert_true(one.jmax_upper == r[e].jmax_upper && r[e].jmax_upper >= r[e].jmin_upper);
        assert_true(memcmp(one.witness_ref, r[e].witness_ref, sizeof one.witness_ref) == 0);
      }
    }
    /* in blocks (odd sizes and offsets, so that the groups of four shift):
     * the same results as the whole mesh */
    {
      hv_result *rb = malloc(sizeof(hv_result) * m.nelem);
      size_t blk[] = {1, 3, 7, 300}, b, e0;
      for (b = 0; b < sizeof blk / sizeof blk[0]; b++)
        for (e0 = 0; e0 < m.nelem; e0 += blk[b]) {
          size_t nb = m.nelem - e0 < blk[b] ? m.nelem - e0 : blk[b];
          assert_int_equal(hv_certify_mesh_range(ctx, &m, &oj, 2, e0, nb, rb), 0);
          for (e = 0; e < nb; e++) {
            const hv_result *p = &r[e0 + e], *q = &rb[e];
            assert_int_equal(p->verdict, q->verdict);
            assert_int_equal(p->status, q->status);
            assert_true(p->jmin_lower == q->jmin_lower && p->jmin_upper == q->jmin_upper);
            assert_int_equal(p->subdomains, q->subdomains);
          }
        }
      /* a range outside the mesh is refused */
      assert_int_equal(hv_certify_mesh_range(ctx, &m, NULL, 1, m.nelem, 1, rb), HV_EINVAL);
      assert_int_equal(hv_certify_mesh_range(ctx, &m, NULL, 1, 1, m.nelem, rb), HV_EINVAL);
      assert_int_equal(hv_certify_mesh_range(ctx, &m, NULL, 1, m.nelem, 0, rb), 0);
      free(rb);
    }
    free(r);
    hv_mesh_free(&m);
  }
}

/* A mesh's elements in another order, and its nodes renumbered (the layouts
 * tools/locality_probe.c measures: a random order, elements sorted by their
 * smallest corner index with nodes in first-touch order, and each alone):
 * every element's result is the same bytes as in the file's order, at 1 and
 * 2 threads, default and exact=always.  The engine's results depend on the
 * element's own nodes only, never on its neighbours in memory. */
/* q: m's elements in the order eperm (q's element e is m's eperm[e]), its
 * nodes renumbered: renumber 0 in first-touch order of q's elements, 1 at
 * random (seed) */
static void scramble(const hv_mesh *m, hv_mesh *q, const size_t *eperm, int renumber, unsigned seed) {
  size_t e, j, k = 0, next = 0, nc = m->conn_ptr[m->nelem], *np = malloc(sizeof(size_t) * m->nnodes);
  assert_true(!m->basis && !m->weights); /* (per-node and per-element arrays not permuted here) */
  *q = *m;
  q->xyz = malloc(sizeof(double) * 3 * m->nnodes);
  q->conn = malloc(sizeof(size_t) * (nc ? nc : 1));
  q->conn_ptr = malloc(sizeof(size_t) * (m->nelem + 1));
  q->gmsh_type = malloc(sizeof(int) * m->nelem);
  q->tag = malloc(sizeof(int64_t) * m->nelem);
  assert_non_null(np); assert_non_null(q->xyz); assert_non_null(q->conn); assert_non_null(q->conn_ptr);
  assert_non_null(q->gmsh_type); assert_non_null(q->tag);
  for (e = 0; e < m->nelem; e++) {
    size_t f = eperm[e];
    q->conn_ptr[e] = k;
    q->gmsh_type[e] = m->gmsh_type[f];
    q->tag[e] = m->tag[f];
    for (j = m->conn_ptr[f]; j < m->conn_ptr[f + 1]; j++) q->conn[k++] = m->conn[j];
  }
  q->conn_ptr[m->nelem] = k;
  if (renumber == 1) {
    for (j = 0; j < m->nnodes; j++) np[j] = j;
    for (j = m->nnodes; j > 1; j--) {
      size_t r, t;
      seed = seed * 1103515245u + 12345u;
      r = (size_t)(seed >> 8) % j;
      t = np[j - 1]; np[j - 1] = np[r]; np[r] = t;
    }
  } else {
    for (j = 0; j < m->nnodes; j++) np[j] = (size_t)-1;
    for (j = 0; j < k; j++) if (np[q->conn[j]] == (size_t)-1) np[q->conn[j]] = next++;
    for (j = 0; j < m->nnodes; j++) if (np[j] == (size_t)-1) np[j] = next++; /* nodes of no element */
  }
  for (j = 0; j < k; j++) q->conn[j] = np[q->conn[j]];
  for (j = 0; j < m->nnodes; j++) memcpy(q->xyz + 3 * np[j], m->xyz + 3 * j, 3 * sizeof(double));
  free(np);
}
static void unscramble_free(hv_mesh *q) { free(q->xyz); free(q->conn); free(q->conn_ptr); free(q->gmsh_type); free(q->tag); }
static size_t g_min_corner(const hv_mesh *m, size_t e) {
  size_t j, k = m->conn[m->conn_ptr[e]];
  for (j = 1; j < 3; j++) /* the first three nodes are corners of every type */ if (m->conn[m->conn_ptr[e] + j] < k) k = m->conn[m->conn_ptr[e] + j];
  return k;
}
static const hv_mesh *g_sort_mesh;
static int cmp_min_corner(const void *a, const void *b) {
  size_t x = g_min_corner(g_sort_mesh, *(const size_t *)a), y = g_min_corner(g_sort_mesh, *(const size_t *)b);
  return x < y ? -1 : x > y ? 1 : *(const size_t *)a < *(const size_t *)b ? -1 : 1;
}
static void test_mesh_order_independent(void **s) {
  static const char *files[] = {"tests/data/box-tet10-perturbed.msh", "tests/data/disk-tri10-perturbed.msh",
                                "tests/data/cube-hex27-perturbed.msh", "tests/data/families-3d.msh"};
  unsigned f;
  (void)s;
  for (f = 0; f < sizeof files / sizeof files[0]; f++) {
    hv_mesh m;
    char err[256];
    size_t e, *perm;
    int layout, mode, th;
    assert_int_equal(hv_read_msh(files[f], &m, err, sizeof err), 0);
    hv_result *r0 = malloc(sizeof(hv_result) * m.nelem), *r1 = malloc(sizeof(hv_result) * m.nelem);
    perm = malloc(sizeof(size_t) * m.nelem);
    assert_non_null(r0); assert_non_null(r1); assert_non_null(perm);
    for (layout = 0; layout < 4; layout++) {
      hv_mesh q;
      for (e = 0; e < m.nelem; e++) perm[e] = e;
      if (layout == 0 || layout == 1) { /* a random element order (1: nodes at random too) */
        unsigned seed = 12345u + f;
        for (e = m.nelem; e > 1; e--) {
          size_t r, t;
          seed = seed * 1103515245u + 12345u;
          r = (size_t)(seed >> 8) % e;
          t = perm[e - 1]; perm[e - 1] = perm[r]; perm[r] = t;
        }
      }
      if (layout == 2) { g_sort_mesh = &m; qsort(perm, m.nelem, sizeof *perm, cmp_min_corner); }
      /* layouts 0 and 2: nodes in first-touch order; 1: random; 3: the file's
       * element order with nodes at random */
      scramble(&m, &q, perm, layout == 1 || layout == 3, 777u + f);
      for (mode = 0; mode < 2; mode++)
        for (th = 1; th <= 2; th++) {
          hv_options opt;
          int nv = 0;
          hv_options_default(&opt);
          if (mode) opt.exact = HV_EXACT_ALWAYS;
          memset(r0, 0x5a, sizeof(hv_result) * m.nelem);
          memset(r1, 0x5a, sizeof(hv_result) * m.nelem);
          assert_int_equal(hv_certify_mesh(ctx, &m, &opt, th, r0), 0);
          assert_int_equal(hv_certify_mesh(ctx, &q, &opt, th, r1), 0);
          for (e = 0; e < m.nelem; e++) {
            if (memcmp(&r1[e], &r0[perm[e]], sizeof(hv_result))) {
              print_error("%s layout %d mode %d -j %d: element %zu (file %zu) differs\n", files[f], layout, mode, th, e, perm[e]);
              fail();
            }
            nv += r0[e].verdict == HV_INVALID;
          }
          if (f == 0) assert_true(nv > 0); /* the perturbed box has invalid elements: both verdicts compared */
        }
      unscramble_free(&q);
    }
    free(perm); free(r0); free(r1);
    hv_mesh_free(&m);
  }
}

/* jmax_upper of straight elements (J constant): J itself, rounded up by a few
 * ulps at most, on the sufficient test's path and on the loop's (exact=always);
 * a flat (collapsed) one: 0 or just above; a skipped element: +inf */
static void test_jmax_upper(void **s) {
  hv_elemtype tri = {HV_TRI, 1, HV_LAGRANGE}, tet = {HV_TET, 1, HV_LAGRANGE};
  double xt[6] = {0, 0, 3, 0, 0, 2}, xT[12] = {0, 0, 0, 2, 0, 0, 0, 3, 0, 0, 0, 5};
  double flat[6] = {0, 0, 1, 1, 2, 2};
  int ex;
  (void)s;
  for (ex = 0; ex <= (hv_have_gmp() ? 1 : 0); ex++) {
    hv_result r = run(&tri, xt, NULL, ex ? HV_EXACT_ALWAYS : HV_EXACT_AUTO);
    assert_true(r.jmax_upper >= 6 && r.jmax_upper <= 6 * (1 + 1e-12));
    r = run(&tet, xT, NULL, ex ? HV_EXACT_ALWAYS : HV_EXACT_AUTO);
    assert_true(r.jmax_upper >= 30 && r.jmax_upper <= 30 * (1 + 1e-12));
    r = run(&tri, flat, NULL, ex ? HV_EXACT_ALWAYS : HV_EXACT_AUTO);
    assert_int_equal(r.verdict, HV_INVALID);
    assert_true(r.jmax_upper >= 0 && r.jmax_upper < 1e-12);
  }
  {
    hv_mesh m;
    char err[256];
    size_t e;
    assert_int_equal(hv_read_msh("tests/data/box-tet10-perturbed.msh", &m, err, sizeof err), 0);
    hv_result *rr = malloc(sizeof(hv_result) * m.nelem);
    hv_options oj;
    hv_options_default(&oj);
    oj.jmax = 1;
    assert_int_equal(hv_certify_mesh(ctx, &m, &oj, 1, rr), 0);
    for (e = 0; e < m.nelem; e++)
      if (rr[e].verdict == HV_SKIPPED) assert_true(rr[e].jmax_upper == INFINITY);
      else assert_true(rr[e].jmax_upper >= rr[e].jmin_upper && rr[e].jmax_upper < INFINITY);
    /* not asked for (the default): +inf everywhere, on every path */
    assert_int_equal(hv_certify_mesh(ctx, &m, NULL, 2, rr), 0);
    for (e = 0; e < m.nelem; e++) assert_true(rr[e].jmax_upper == INFINITY);
    free(rr);
    hv_mesh_free(&m);
  }
}

/* A hand-built mesh with a Bezier element of a type that has no Bezier net of
 * its own (serendipity: 8 nodes for the quad9 net; pyramids): HV_EINVAL (the
 * quad8 was certified as a quad9 net whose ninth point was stack garbage, in 2D
 * and as a surface; the pyramid failed the whole mesh with HV_EUNSUPPORTED) */
static void test_mesh_bezier_without_net(void **s) {
  double xyz[3 * 14] = {0, 0, 0, 2, 0, 0, 2, 2, 0, 0, 2, 0, 1, 0, 0, 2, 1, 0, 1, 2, 0, 0, 1, 0,
                        1, 1, 1};
  size_t conn[14], ptr[2];
  int types[3] = {16, 14, 19}, nn[3] = {8, 14, 13}, basis = HV_BEZIER, k, i;
  hv_result r;
  (void)s;
  for (i = 0; i < 14; i++) conn[i] = (size_t)i;
  for (k = 0; k < 4; k++) {
    int t = k < 2 ? 0 : k - 1;
    hv_mesh m = {0};
    m.dim = t ? 3 : 2; m.nnodes = 14; m.xyz = xyz; m.nelem = 1; m.gmsh_type = &types[t];
    m.planar = t == 0 && k == 0; /* k = 1: the quad8 as a surface */
    if (k == 1) xyz[26] = 0.5;
    m.conn_ptr = ptr; m.conn = conn; m.basis = &basis;
    ptr[0] = 0; ptr[1] = (size_t)nn[t];
    assert_int_equal(hv_certify_mesh(ctx, &m, NULL, 1, &r), HV_EINVAL);
  }
}

/* A hand-built mesh whose offsets give an element more (or fewer) nodes than
 * its type: HV_EINVAL, not an overflow, alone and in a group of four. */
static void test_mesh_bad_offsets(void **s) {
  double xyz[3 * 10] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1}; /* the midside nodes at 0: no matter */
  size_t conn[4 * 200] = {0}, ptr[5], nn[2] = {100, 4};
  int types[4] = {11, 11, 11, 11}, k, i;
  hv_result r[4];
  (void)s;
  for (k = 0; k < 2; k++) {
    for (int ne = 1; ne <= 4; ne += 3) {
      hv_mesh m = {0};
      m.dim = 3; m.nnodes = 10; m.xyz = xyz; m.nelem = (size_t)ne; m.gmsh_type = types;
      m.conn_ptr = ptr; m.conn = conn;
      ptr[0] = 0;
      for (i = 0; i < ne; i++) ptr[i + 1] = ptr[i] + (i == ne - 1 ? nn[k] : 10);
      assert_int_equal(hv_certify_mesh(ctx, &m, NULL, 1, r), HV_EINVAL);
    }
  }
}

/* Plans are built on first use (elements.c, plan_get): a fresh context used
 * by 4 threads at once, each certifying elements of every type in another
 * order (so that threads race to build the same plans), gives every element
 * the result bytes a context built one type at a time gives; and
 * hv_context_prepare builds the plans of a mesh's types and no other. */
typedef struct {
  const hv_context *ctx;
  int id, rc;
  const double (*x)[HV__MAXNODES * 3];
  hv_result *r;
} race_t;
#define RACE_N 4 /* elements per type */
static void *race(void *arg) {
  race_t *a = arg;
  hv_workspace *w = NULL;
  int k, i;
  if ((a->rc = hv_workspace_new(a->ctx, &w))) return NULL;
  for (k = 0; k < NALL; k++) {
    int ti = a->id % 2 ? NALL - 1 - k : (k + 5 * a->id) % NALL; /* different orders */
    for (i = 0; i < RACE_N && !a->rc; i++)
      a->rc = hv_certify(w, &ALL_TYPES[ti], a->x[ti * RACE_N + i], NULL, NULL, &a->r[ti * RACE_N + i]);
  }
  hv_workspace_free(w);
  return NULL;
}
static void test_plans_on_first_use(void **s) {
  static double x[NALL * RACE_N][HV__MAXNODES * 3];
  hv_result ref[NALL * RACE_N], got[4][NALL * RACE_N];
  hv_context *fresh;
  pthread_t th[4];
  race_t a[4];
  int i, ti, t;
  (void)s;
  for (ti = 0; ti < NALL; ti++)
    for (i = 0; i < RACE_N; i++) make_element(&ALL_TYPES[ti], (i % 2 ? 0.3 : 0.05) / ALL_TYPES[ti].order, x[ti * RACE_N + i]);
  for (ti = 0; ti < NALL * RACE_N; ti++)
    assert_int_equal(hv_certify(ws, &ALL_TYPES[ti / RACE_N], x[ti], NULL, NULL, &ref[ti]), 0);
  assert_int_equal(hv_context_new(&fresh), 0);
  for (t = 0; t < 4; t++) {
    a[t].ctx = fresh; a[t].id = t; a[t].rc = 0; a[t].x = (const double (*)[HV__MAXNODES * 3])x; a[t].r = got[t];
    assert_int_equal(pthread_create(&th[t], NULL, race, &a[t]), 0);
  }
  for (t = 0; t < 4; t++) {
    assert_int_equal(pthread_join(th[t], NULL), 0);
    assert_int_equal(a[t].rc, 0);
    for (ti = 0; ti < NALL * RACE_N; ti++) {
      assert_int_equal(got[t][ti].verdict, ref[ti].verdict);
      assert_int_equal(got[t][ti].status, ref[ti].status);
      assert_int_equal(got[t][ti].subdomains, ref[ti].subdomains);
      assert_true(memcmp(&got[t][ti].jmin_lower, &ref[ti].jmin_lower, sizeof(double)) == 0);
      assert_true(memcmp(&got[t][ti].jmin_upper, &ref[ti].jmin_upper, sizeof(double)) == 0);
      assert_true(memcmp(got[t][ti].witness_ref, ref[ti].witness_ref, sizeof ref[ti].witness_ref) == 0);
    }
  }
  hv_context_free(fresh);

  /* a mesh of one P2 tet and one P2 triangle (lower dimension: skipped) */
  hv_mesh m;
  double xyz[13 * 3] = {0};
  size_t ptr[3] = {0, 10, 16}, conn[16];
  int types[2] = {11, 9}, built = 0, k;
  memset(&m, 0, sizeof m);
  make_element(&(hv_elemtype){HV_TET, 2, 0}, 0.05, xyz);
  for (i = 0; i < 16; i++) conn[i] = i < 10 ? (size_t)i : (size_t)(i - 10);
  m.dim = 3; m.nnodes = 10; m.xyz = xyz; m.nelem = 2; m.gmsh_type = types; m.conn_ptr = ptr; m.conn = conn;
  assert_int_equal(hv_context_prepare(NULL, &m), HV_EINVAL);
  assert_int_equal(hv_context_new(&fresh), 0);
  assert_int_equal(hv_context_prepare(fresh, NULL), HV_EINVAL);
  for (k = 0; k < fresh->nplan; k++) assert_true(atomic_load(&fresh->state[k]) != HV__PLAN_BUILT);
  assert_int_equal(hv_context_prepare(fresh, &m), 0);
  for (k = 0; k < fresh->nplan; k++)
    if (atomic_load(&fresh->state[k]) == HV__PLAN_BUILT) {
      built++;
      assert_int_equal(fresh->plan[k].gt->gmsh, 11);
      assert_int_equal(k % 3, 0); /* the polynomial one */
    }
  assert_int_equal(built, 1);
  hv_context_free(fresh);
}

/* Every type, through the 4-lane path of hv_certify_mesh: elements in groups
 * of four mixing the common case with the cases it must hand on (ranges that
 * need a power of two, non-finite nodes, offsets, mirrors, tangles), with
 * default options and with --exact=always; every result equals hv_certify's
 * on the element alone. */
static void test_lanes_every_type(void **s) {
  int ti, layout;
  (void)s;
  for (layout = 0; layout < 2; layout++)
  for (ti = 0; ti < NALL; ti++) {
    const hv_elemtype *t = &ALL_TYPES[ti];
    /* layout 0: the kinds mixed within each group of four; 1: each group of
     * one kind, so that runs of groups valid by the 4-lane test
     * (hv__lanes_run) start and stop, across a chunk of 64 groups, with a
     * last group of three */
    const int ne = layout ? 303 : 48, nn = hv_type_nnodes(t), n = hv_shape_dim(t->shape);
    hv_mesh m;
    size_t e;
    int i, c, g = hv__plan_find(ctx, t, 0)->gt->gmsh, mode, nv[4] = {0, 0, 0, 0};
    memset(&m, 0, sizeof m);
    assert_true(g > 0);
    m.dim = n; m.planar = n == 2; m.nnodes = (size_t)ne * nn; m.nelem = ne;
    m.xyz = calloc(3 * m.nnodes, sizeof(double));
    m.gmsh_type = malloc(sizeof(int) * ne);
    m.conn_ptr = malloc(sizeof(size_t) * (ne + 1));
    m.conn = malloc(sizeof(size_t) * m.nnodes);
    for (e = 0; e < (size_t)ne; e++) {
      double x[HV__MAXNODES * 3];
      int kind = (int)(layout ? (e / 4) % 12 : e % 12);
      /* (order 5, hex125 and prism75: a noise of 0.1 / p tangles most tet56, hex125, prism75) */
      const int fine = t->order >= 5 || ((t->shape == HV_HEX || t->shape == HV_PRISM) && t->order == 4);
      make_element(t, (kind == 3 ? 0.4 : fine ? 0.03 : 0.1) / t->order, x);
      for (i = 0; i < nn; i++)
        for (c = 0; c < n; c++) {
          double v = x[i * n + c];
          if (kind == 1) v *= 0x1p-300;                /* tiny: a power of two is needed */
          if (kind == 2) v *= 0x1p400;                 /* huge: likewise */
          if (kind == 4) v += 1e6;                     /* offset */
          if (kind == 5 && c == 0) v = -v;             /* mirror: reversed */
          if (kind == 6 && c == 1) v *= 0x1p-65;       /* one component tiny */
          m.xyz[3 * (e * nn + i) + c] = v;
        }
      if (kind == 7) m.xyz[3 * (e * nn + 1)] = NAN;
      if (kind == 8) m.xyz[3 * (e * nn)] = INFINITY;  /* node 0: the translation */
      if (kind == 9) for (c = 0; c < n; c++) m.xyz[3 * (e * nn + nn - 1) + c] = m.xyz[3 * (e * nn) + c]; /* merged */
      m.gmsh_type[e] = g;
      m.conn_ptr[e] = e * nn;
      for (i = 0; i < nn; i++) m.conn[e * nn + i] = e * nn + i;
    }
    m.conn_ptr[ne] = (size_t)ne * nn;
    for (mode = 0; mode < 2; mode++) {
      hv_options opt;
      hv_result *r = malloc(sizeof(hv_result) * (size_t)ne);
      hv_options_default(&opt);
      if (mode) opt.exact = HV_EXACT_ALWAYS;
      assert_int_equal(hv_certify_mesh(ctx, &m, &opt, 2, r), 0);
      for (e = 0; e < (size_t)ne; e++) {
        double x[HV__MAXNODES * 3];
        hv_result one;
        for (i = 0; i < nn; i++) for (c = 0; c < n; c++) x[i * n + c] = m.xyz[3 * (e * nn + i) + c];
        assert_int_equal(hv_certify(ws, t, x, NULL, &opt, &one), 0);
        assert_int_equal(one.verdict, r[e].verdict);
        assert_int_equal(one.status, r[e].status);
        assert_int_equal(one.subdomains, r[e].subdomains);
        assert_int_equal(one.exact, r[e].exact);
        assert_true(memcmp(&one.jmin_lower, &r[e].jmin_lower, sizeof(double)) == 0);
        assert_true(memcmp(&one.jmin_upper, &r[e].jmin_upper, sizeof(double)) == 0);
        assert_true(memcmp(one.witness_ref, r[e].witness_ref, sizeof one.witness_ref) == 0);
        if (!layout && (e % 12 == 7 || e % 12 == 8)) assert_int_equal(r[e].status, HV_ST_NONFINITE);
        nv[r[e].verdict & 3]++;
      }
      free(r);
    }
    /* the mix reached both verdicts */
    if (!(nv[HV_VALID] >= 24 && nv[HV_INVALID] >= 12)) {
      print_error("%s layout %d: valid %d invalid %d undecided %d\n", hv_type_name(t), layout, nv[HV_VALID], nv[HV_INVALID], nv[HV_UNDECIDED]);
      fail();
    }
    free(m.xyz); free(m.gmsh_type); free(m.conn_ptr); free(m.conn);
  }
}

/* A run of groups of P2 triangles valid by the 4-lane test, broken in lane l
 * of some groups by a P1 triangle (another type, another node count): the
 * run must stop there whichever lane it is in (hv__lanes_run tests the four
 * lanes' types and sizes at once), and every result equals hv_certify's on
 * the element alone (a missed lane certifies the P1 triangle's 3 nodes and
 * the next element's as a P2 triangle). */
static void test_lanes_run_breaks(void **s) {
  hv_elemtype t6, t3;
  const int ne = 4 * 80;
  hv_mesh m;
  hv_result *r = malloc(sizeof(hv_result) * (size_t)ne);
  size_t e, k = 0;
  int i, c;
  (void)s;
  assert_int_equal(hv_type_from_gmsh(9, &t6), 0);
  assert_int_equal(hv_type_from_gmsh(2, &t3), 0);
  memset(&m, 0, sizeof m);
  m.dim = 2; m.planar = 1; m.nelem = (size_t)ne;
  m.xyz = calloc(3 * 6 * (size_t)ne, sizeof(double));
  m.gmsh_type = malloc(sizeof(int) * (size_t)ne);
  m.conn_ptr = malloc(sizeof(size_t) * (size_t)(ne + 1));
  m.conn = malloc(sizeof(size_t) * 6 * (size_t)ne);
  assert_non_null(r); assert_non_null(m.xyz); assert_non_null(m.gmsh_type); assert_non_null(m.conn_ptr);
  assert_non_null(m.conn);
  for (e = 0; e < (size_t)ne; e++) {
    /* lane l of groups 3 + 16 l (within the first chunk of 64 groups) and
     * 67 + 3 l (the second) */
    size_t g = e / 4, l = e % 4;
    int p1 = g == 3 + 16 * l || g == 67 + 3 * l, nn = p1 ? 3 : 6;
    double x[6 * 2];
    make_element(p1 ? &t3 : &t6, 0.1 / 2, x);
    m.conn_ptr[e] = k;
    m.gmsh_type[e] = p1 ? 2 : 9;
    for (i = 0; i < nn; i++, k++) {
      for (c = 0; c < 2; c++) m.xyz[3 * k + c] = x[2 * i + c] + (double)e; /* apart: no shared node */
      m.conn[k] = k;
    }
  }
  m.conn_ptr[ne] = k; m.nnodes = k;
  assert_int_equal(hv_certify_mesh(ctx, &m, NULL, 1, r), 0);
  for (e = 0; e < (size_t)ne; e++) {
    double x[6 * 2];
    hv_result one;
    int nn = (int)(m.conn_ptr[e + 1] - m.conn_ptr[e]);
    for (i = 0; i < nn; i++) for (c = 0; c < 2; c++) x[2 * i + c] = m.xyz[3 * m.conn[m.conn_ptr[e] + i] + c];
    assert_int_equal(hv_certify(ws, nn == 3 ? &t3 : &t6, x, NULL, NULL, &one), 0);
    assert_int_equal(one.verdict, HV_VALID);
    assert_int_equal(r[e].verdict, HV_VALID);
    assert_true(memcmp(&one.jmin_lower, &r[e].jmin_lower, sizeof(double)) == 0);
    assert_true(memcmp(&one.jmin_upper, &r[e].jmin_upper, sizeof(double)) == 0);
  }
  free(r); free(m.xyz); free(m.gmsh_type); free(m.conn_ptr); free(m.conn);
}

/* J = 0 (or 2 g) at the point s = 1/4 of an edge, > 0 elsewhere on it: on
 * the reference frame of F, x = 2 l1^2 - l1 - l2, y = l2 (4 l1 - 1) +
 * 4 g l1 (1 - l1) (z = l3 for a tet) has J = (4 l1 - 1)^2 + 4 l2 +
 * 4 g (1 - 2 l1), so on the face l2 = 0 J = u^2 + 2 g (1 - u) with
 * u = 4 l1 - 1: 2 g at l1 = 1/4, where no coefficient of the net lies (the
 * least is at the edge's midpoint, J = 1 there), min 2 g - g^2 (> 0 for
 * 0 < g < 2); for a tet J is that along the segment l1 = 1/4, l2 = 0.  The P2
 * element interpolates F exactly, composed with the permutation of the
 * vertices that puts F's edge 0 -> 1 on the element's edge vi -> vj (and one
 * coordinate negated when it is odd). */
static void edge_zero_element(const hv_elemtype *t, int vi, int vj, double g, double *x) {
  int m = hv_shape_dim(t->shape), nn = hv_type_nnodes(t), role[4], r = 2, v, i, k, odd = 0;
  role[0] = vi; role[1] = vj;
  for (v = 0; v <= m; v++) if (v != vi && v != vj) role[r++] = v;
  for (i = 0; i <= m; i++) for (k = i + 1; k <= m; k++) odd ^= role[i] > role[k];
  for (i = 0; i < nn; i++) {
    int a[3] = {0, 0, 0};
    double mu[4], l[4];
    hv_type_node_lattice(t, i, a);
    mu[0] = 1;
    for (k = 1; k <= m; k++) { mu[k] = (double)a[k - 1] / t->order; mu[0] -= mu[k]; }
    for (k = 0; k <= m; k++) l[k] = mu[role[k]];
    double X = 2 * l[1] * l[1] - l[1] - l[2], Y = l[2] * (4 * l[1] - 1) + 4 * g * l[1] * (1 - l[1]);
    x[i * m] = odd ? -X : X;
    x[i * m + 1] = Y;
    if (m == 3) x[i * m + 2] = l[3];
  }
}

/* The edge probe (certify.c edge_probe): J within a rounding of zero at an edge
 * point, both signs, on every edge of a P2 triangle and a P2 tet: the float
 * path agrees with the exact one, and a negative value is found on the whole
 * element (one sub-domain) at that very point. */
static void test_edge_probe(void **s) {
  static const hv_elemtype types[2] = {{HV_TRI, 2, HV_LAGRANGE}, {HV_TET, 2, HV_LAGRANGE}};
  /* |J| = 2 g at the point: within the net's error bound (a few 1e-12 here:
   * only the exact path decides), and well outside it */
  static const double mag[2] = {0x1p-44, 0x1p-30};
  int ti, vi, vj, sg, mi;
  (void)s;
  for (ti = 0; ti < 2; ti++) {
    const hv_elemtype *t = &types[ti];
    int m = hv_shape_dim(t->shape);
    for (vi = 0; vi <= m; vi++)
      for (vj = vi + 1; vj <= m; vj++)
        for (mi = 0; mi < 2; mi++)
          for (sg = -1; sg <= 1; sg++) {
            double x[30], xi[3] = {0, 0, 0}, g = sg * mag[mi];
            /* the point: barycentric 3/4 at vi, 1/4 at vj */
            if (vi) xi[vi - 1] = 0.75;
            xi[vj - 1] = 0.25;
            edge_zero_element(t, vi, vj, g, x);
            hv_result r = run(t, x, NULL, HV_EXACT_AUTO), rx = run(t, x, NULL, HV_EXACT_ALWAYS);
            check_result(t, x, &r);
            assert_int_equal(r.verdict, rx.verdict);
            assert_int_equal(r.status, rx.status);
            assert_int_equal(r.verdict, sg > 0 ? HV_VALID : HV_INVALID);
            if (sg < 0 && mi == 1) { /* found by the edge probe, at the root */
              assert_int_equal(r.subdomains, 1);
              assert_int_equal(r.exact, 0);
              if (m == 2) assert_true(memcmp(r.witness_ref, xi, sizeof xi) == 0);
              else { /* a tet: on the segment where J = 2 g (barycentric 1/4 at vj, 0 at F's vertex 2) */
                double mu[4] = {1, r.witness_ref[0], r.witness_ref[1], r.witness_ref[2]};
                int v2 = 0;
                while (v2 == vi || v2 == vj) v2++;
                mu[0] -= mu[1] + mu[2] + mu[3];
                assert_true(mu[vj] == 0.25 && mu[v2] == 0);
              }
              assert_true(r.jmin_upper < 0);
              assert_int_equal(r.status, HV_ST_TANGLED);
            }
            if (sg == 0) assert_true(rx.jmin_upper <= 0); /* J = 0 at the point: a witness */
          }
  }
  /* the same rotated, scaled by 1/3 and moved (every coordinate rounded, so
   * the net carries rounding noise above |J| at the point): float and exact
   * agree (J at the point is now the rounded element's, either sign) */
  for (ti = 0; ti < 2; ti++) {
    const hv_elemtype *t = &types[ti];
    int m = hv_shape_dim(t->shape), nn = hv_type_nnodes(t), i, nv[2] = {0, 0};
    const double cs = cos(0.7) / 3, sn = sin(0.7) / 3;
    for (vi = 0; vi <= m; vi++)
      for (vj = vi + 1; vj <= m; vj++)
        for (mi = -62; mi <= -44; mi++)
          for (sg = -1; sg <= 1; sg += 2) {
            double x[30];
            edge_zero_element(t, vi, vj, sg * ldexp(1, mi), x);
            for (i = 0; i < nn; i++) {
              double a = x[i * m], b = x[i * m + 1];
              x[i * m] = cs * a - sn * b + 0.3;
              x[i * m + 1] = sn * a + cs * b - 0.2;
            }
            hv_result r = run(t, x, NULL, HV_EXACT_AUTO), rx = run(t, x, NULL, HV_EXACT_ALWAYS);
            check_result(t, x, &r);
            assert_int_equal(r.verdict, rx.verdict);
            assert_int_equal(r.status, rx.status);
            nv[r.verdict == HV_VALID]++;
          }
    assert_true(nv[0] > 0 && nv[1] > 0); /* both verdicts among them */
  }
}

/* The float -> exact escalation rule (certify.c loop_d).  An element whose
 * min J is within rounding of 0 still gets the exact path, at high orders
 * too: x = ((u - 1/2)^3 + d u, v + u^4 / 4, w + u^2 v^4 / 2) (2D: the first
 * two), a map of degree <= 4 in each variable, so an order-4 element
 * interpolates it exactly (its nodes at quarters: every coordinate exact),
 * with J = 3 (u - 1/2)^2 + d (triangular Jacobian matrix): min J = d on the
 * plane u = 1/2, curved in every direction.  d = 0 (a zero: only exact
 * arithmetic proves it) and +-2^-50 (far below the float net's error bound). */
static void zero_plane_element(const hv_elemtype *t, double d, double *x) {
  int m = hv_shape_dim(t->shape), nn = hv_type_nnodes(t), i;
  for (i = 0; i < nn; i++) {
    int a[3] = {0, 0, 0};
    hv_type_node_lattice(t, i, a);
    double u = a[0] / 4.0, v = a[1] / 4.0, w = a[2] / 4.0;
    x[i * m] = (u - 0.5) * (u - 0.5) * (u - 0.5) + d * u;
    x[i * m + 1] = v + u * u * u * u / 4;
    if (m == 3) x[i * m + 2] = w + u * u * v * v * v * v / 2;
  }
}

static void test_escalation_near_zero(void **s) {
  static const hv_elemtype types[] = {{HV_HEX, 4, HV_LAGRANGE}, {HV_TET, 4, HV_LAGRANGE},
                                      {HV_QUAD, 4, HV_LAGRANGE}, {HV_TRI, 4, HV_LAGRANGE}};
  static const double ds[] = {0, 0x1p-50, -0x1p-50};
  int ti, di;
  (void)s;
  for (ti = 0; ti < (int)(sizeof types / sizeof types[0]); ti++)
    for (di = 0; di < 3; di++) {
      const hv_elemtype *t = &types[ti];
      double x[HV__MAXNODES * 3];
      zero_plane_element(t, ds[di], x);
      hv_result r = run(t, x, NULL, HV_EXACT_AUTO), rx = run(t, x, NULL, HV_EXACT_ALWAYS);
      check_result(t, x, &r);
      assert_int_equal(r.verdict, ds[di] > 0 ? HV_VALID : HV_INVALID);
      assert_int_equal(r.verdict, rx.verdict);
      assert_int_equal(r.status, rx.status);
      assert_int_equal(r.exact, 1); /* double cannot decide it: exact arithmetic did */
      if (r.verdict == HV_INVALID) {
        assert_true(fabs(r.witness_ref[0] - 0.5) < 0x1p-20); /* J <= 0 only near u = 1/2 */
        assert_int_equal(r.status, HV_ST_TANGLED);
      }
      hv_result rn = run(t, x, NULL, HV_EXACT_NEVER);
      assert_int_equal(rn.verdict, HV_UNDECIDED);
      assert_int_equal(rn.status, HV_ST_INEXACT);
    }
}

/* Hex125s that need subdivision decide in double (they went to GMP 3 times
 * in 4 when any piece's error bound exceeded 2^-26 of its largest
 * coefficient, which the Lagrange -> Bezier conversion of order 4 causes on
 * the whole element: 8 ms an element), with exact=always's verdicts and
 * statuses; both verdicts occur. */
static void test_escalation_hex125(void **s) {
  hv_elemtype t = {HV_HEX, 4, HV_LAGRANGE};
  int i, nsub = 0, nexact = 0, nv[3] = {0, 0, 0};
  (void)s;
  for (i = 0; i < 400 && nsub < 24; i++) {
    double x[125 * 3];
    make_element(&t, ldexp(1.0, -(int)(rng_u64() % 4)) * 0.15, x);
    hv_result r = run(&t, x, NULL, HV_EXACT_AUTO);
    if (r.subdomains <= 1) continue;
    hv_result rx = run(&t, x, NULL, HV_EXACT_ALWAYS);
    /* proved bounds of the same min J: they intersect (check_result's
     * physical witness check is left out: its monomial fit of 125 nodes is
     * not accurate to 1e-9 at a deep witness) */
    assert_true(r.jmin_lower <= r.jmin_upper && r.jmin_lower <= rx.jmin_upper && rx.jmin_lower <= r.jmin_upper);
    assert_int_equal(r.verdict, rx.verdict);
    assert_int_equal(r.status, rx.status);
    nsub++;
    nexact += r.exact;
    nv[r.verdict]++;
  }
  print_message("hex125: %d subdivided, %d of them exact, %d valid, %d invalid\n", nsub, nexact,
                nv[HV_VALID], nv[HV_INVALID]);
  assert_int_equal(nsub, 24);
  assert_true(nv[HV_VALID] > 0 && nv[HV_INVALID] > 0);
  assert_true(nexact * 10 <= nsub);
}

int main(void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(test_statuses),
    cmocka_unit_test(test_status_proved),
    cmocka_unit_test(test_arguments),
    cmocka_unit_test(test_exact_any_scale),
    cmocka_unit_test(test_bounds_any_scale),
    cmocka_unit_test(test_tiny_weights),
    cmocka_unit_test(test_nan_coefficient),
    cmocka_unit_test(test_depth_status),
    cmocka_unit_test(test_undecided_tail),
    cmocka_unit_test(test_mesh_equals_single),
    cmocka_unit_test(test_mesh_order_independent),
    cmocka_unit_test(test_mesh_bad_offsets),
    cmocka_unit_test(test_mesh_bezier_without_net),
    cmocka_unit_test(test_lanes_every_type),
    cmocka_unit_test(test_plans_on_first_use),
    cmocka_unit_test(test_lanes_run_breaks),
    cmocka_unit_test(test_zero_at_vertex),
    cmocka_unit_test(test_zero_inside),
    cmocka_unit_test(test_invariances),
    cmocka_unit_test(test_symmetries),
    cmocka_unit_test(test_float_vs_exact),
    cmocka_unit_test(test_corner_witness),
    cmocka_unit_test(test_jmax_upper),
    cmocka_unit_test(test_edge_probe),
    cmocka_unit_test(test_escalation_near_zero),
    cmocka_unit_test(test_escalation_hex125),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
