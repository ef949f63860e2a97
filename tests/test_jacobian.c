/* Control coefficients: their Bernstein sum is J, checked against an
 * independent evaluation from Lagrange shape functions, in double and exactly;
 * rational elements against finite differences and the seed's closed forms. */
#include "testutil.h"
#include <gmp.h>

static hv_context *ctx;
static hv_workspace *ws;

static int setup(void **s) { (void)s; return hv_context_new(&ctx) || hv_workspace_new(ctx, &ws); }
static int teardown(void **s) { (void)s; hv_workspace_free(ws); hv_context_free(ctx); return 0; }

/* float coefficients of an element: N (caller buffer) and the factor to J */
static void coefs(const hv_elemtype *t, int lagrange, const double *xyz, const double *w,
                  const hv__plan **plo, double *N, double *scale, double *err) {
  const hv__plan *pl = hv__plan_find(ctx, t, w != NULL);
  double *work = malloc(sizeof(double) * hv__jacobian_work(pl));
  assert_non_null(pl);
  int sexp;
  assert_int_equal(hv__jacobian_d(pl, lagrange, xyz, w, N, err, scale, &sexp, work), 0);
  *scale = ldexp(*scale, sexp); /* the tests' elements are of moderate size */
  free(work);
  *plo = pl;
}

static void test_sum_equals_direct(void **s) {
  int ti, rep, q;
  (void)s;
  for (ti = 0; ti < NALL; ti++) {
    const hv_elemtype *t = &ALL_TYPES[ti];
    for (rep = 0; rep < 10; rep++) {
      double xyz[HV__MAXNODES * 3], N[NJ_MAX], scale, err, xi[3], lam[HV__MAXF][4];
      const hv__plan *pl;
      make_element(t, 0.05, xyz);
      coefs(t, 1, xyz, NULL, &pl, N, &scale, &err);
      for (q = 0; q < 8; q++) {
        random_point(t->shape, xi);
        point_lambda(pl, xi, lam);
        double jb = hv__space_eval(ctx, &pl->jsp, N, lam) * scale, jd = direct_jac(t, xyz, xi);
        /* direct_jac's double monomial fit loses digits with the order:
         * measured 6.5e-9 on hex125, below 4e-10 on every other type */
        assert_close(jb, jd, hv_type_nnodes(t) > 64 ? 1e-7 : 1e-9);
      }
      /* the error bound is small for a well-shaped element (J ~ 1), and not zero:
       * measured 1e-14 (P1) to 4e-8 (Q3 hex, P5 tet, Q5 quad: ill-conditioned
       * Lagrange -> Bezier), and 2e-4 on hex125 (its control net amplifies the
       * nodes' noise of 0.05 about 3500 times: den 46656, |A| row sums 1.6e8) */
      assert_true(err > 0 && err * scale < (hv_type_nnodes(t) > 64 ? 1e-3 : 1e-7));
    }
  }
}

/* ---- exact: Bernstein sum of the GMP net at rational points = exact J ---- */


/* exact J from Lagrange shape functions at a rational point (mpq Vandermonde) */
static void direct_jac_q(const hv_elemtype *t, const double *xyz, mpq_t *xi, mpq_t out) {
  int e[128][3], nm = monomials(t, e), nn = hv_type_nnodes(t), n = hv_shape_dim(t->shape), i, j, k, c, d;
  mpq_t *V = malloc(sizeof(mpq_t) * nm * (nm + 3)), f, tmp, G[3][3];
  mpq_init(f); mpq_init(tmp);
  for (i = 0; i < nm * (nm + 3); i++) mpq_init(V[i]);
  int W = nm + 3;
  for (i = 0; i < nn; i++) {
    int al[3];
    hv_type_node_lattice(t, i, al);
    for (j = 0; j < nm; j++) {
      mpq_set_ui(V[i * W + j], 1, 1);
      for (d = 0; d < 3; d++) {
        mpq_set_si(tmp, al[d], (unsigned long)t->order); mpq_canonicalize(tmp);
        qpow(f, tmp, e[j][d]);
        mpq_mul(V[i * W + j], V[i * W + j], f);
      }
    }
    for (c = 0; c < n; c++) mpq_set_d(V[i * W + nm + c], xyz[i * n + c]);
  }
  for (k = 0; k < nm; k++) { /* Gauss-Jordan */
    int piv = k;
    while (mpq_sgn(V[piv * W + k]) == 0) piv++;
    for (j = 0; j < W; j++) mpq_swap(V[k * W + j], V[piv * W + j]);
    for (i = 0; i < nm; i++) {
      if (i == k || mpq_sgn(V[i * W + k]) == 0) continue;
      mpq_div(f, V[i * W + k], V[k * W + k]);
      for (j = k; j < W; j++) { mpq_mul(tmp, f, V[k * W + j]); mpq_sub(V[i * W + j], V[i * W + j], tmp); }
    }
  }
  for (c = 0; c < n; c++)
    for (d = 0; d < n; d++) {
      mpq_init(G[c][d]);
      for (j = 0; j < nm; j++) {
        if (!e[j][d]) continue;
        int q;
        mpq_div(f, V[j * W + nm + c], V[j * W + j]);
        mpq_set_ui(tmp, (unsigned long)e[j][d], 1);
        mpq_mul(f, f, tmp);
        for (q = 0; q < 3; q++) { qpow(tmp, xi[q], e[j][q] - (q == d ? 1 : 0)); mpq_mul(f, f, tmp); }
        mpq_add(G[c][d], G[c][d], f);
      }
    }
  if (n == 2) {
    mpq_mul(out, G[0][0], G[1][1]); mpq_mul(tmp, G[0][1], G[1][0]); mpq_sub(out, out, tmp);
  } else {
    mpq_t m; mpq_init(m);
    mpq_set_ui(out, 0, 1);
    int perm[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};
    for (i = 0; i < 6; i++) {
      mpq_mul(m, G[0][perm[i][0]], G[1][perm[i][1]]); mpq_mul(m, m, G[2][perm[i][2]]);
      if (i < 3) mpq_add(out, out, m); else mpq_sub(out, out, m);
    }
    mpq_clear(m);
  }
  for (c = 0; c < n; c++) for (d = 0; d < n; d++) mpq_clear(G[c][d]);
  for (i = 0; i < nm * (nm + 3); i++) mpq_clear(V[i]);
  free(V); mpq_clear(f); mpq_clear(tmp);
}

static void test_exact_at_rational_points(void **s) {
  int ti, rep, q;
  (void)s;
  for (ti = 0; ti < NALL; ti++) {
    const hv_elemtype *t = &ALL_TYPES[ti];
    const hv__plan *pl = hv__plan_find(ctx, t, 0);
    int nreps = pl->nnodes > 30 ? 1 : 3;
    size_t zw = hv__jacobian_zwork(pl), i;
    mpz_t *Z = malloc(sizeof(mpz_t) * (zw + pl->jsp.n));
    for (i = 0; i < zw + (size_t)pl->jsp.n; i++) mpz_init(Z[i]);
    for (rep = 0; rep < nreps; rep++) {
      double xyz[HV__MAXNODES * 3];
      int zexp;
      make_element(t, 0.05, xyz);
      hv__jacobian_z(pl, 1, xyz, NULL, Z + zw, Z, &zexp);
      for (q = 0; q < 2; q++) {
        /* rational point with denominators 3, 5, 7 (not dyadic) inside the element */
        mpq_t xi[3], sum, direct;
        int k;
        for (k = 0; k < 3; k++) mpq_init(xi[k]);
        mpq_set_ui(xi[0], 1 + q, 5); mpq_set_ui(xi[1], 1, 3); mpq_set_ui(xi[2], 2, 7);
        if (hv_shape_dim(t->shape) == 2) mpq_set_ui(xi[2], 0, 1);
        for (k = 0; k < 3; k++) mpq_canonicalize(xi[k]);
        mpq_init(sum); mpq_init(direct);
        exact_net_at(ctx, pl, Z + zw, zexp, (const mpq_t *)xi, sum);
        direct_jac_q(t, xyz, xi, direct);
        if (!mpq_equal(sum, direct)) {
          print_error("%s: exact Bernstein sum %g != exact direct J %g\n", hv_type_name(t), mpq_get_d(sum), mpq_get_d(direct));
          fail();
        }
        for (k = 0; k < 3; k++) mpq_clear(xi[k]);
        mpq_clear(sum); mpq_clear(direct);
      }
    }
    for (i = 0; i < zw + (size_t)pl->jsp.n; i++) mpz_clear(Z[i]);
    free(Z);
  }
}

/* ---- rational elements ----------------------------------------------------- */

/* x(xi) of a rational Bezier element (control points in Gmsh order); returns
 * the weight function w(xi) */
static double rat_map(const hv__plan *pl, const double *P, const double *w, const double *xi, double *x) {
  double lam[HV__MAXF][4], num[3] = {0, 0, 0}, den = 0;
  int i, c, f;
  point_lambda(pl, xi, lam);
  for (i = 0; i < pl->nnodes; i++) {
    int a[HV__MAXF][4];
    double b = hv__space_multinom(ctx, &pl->cp, pl->cp_of_row[i]);
    hv__space_alpha(ctx, &pl->cp, pl->cp_of_row[i], a);
    for (f = 0; f < pl->cp.nf; f++) for (c = 0; c <= pl->cp.fdim[f]; c++) b *= pow(lam[f][c], a[f][c]);
    for (c = 0; c < pl->n; c++) num[c] += b * w[i] * P[i * pl->n + c];
    den += b * w[i];
  }
  for (c = 0; c < pl->n; c++) x[c] = num[c] / den;
  return den;
}

/* S(xi) = J(xi) w(xi)^(n+1), J by central differences of the rational map */
static void test_rational_vs_finite_differences(void **s) {
  int ti, rep, q, c, d;
  (void)s;
  for (ti = 0; ti < NALL; ti++) {
    hv_elemtype t = ALL_TYPES[ti];
    t.basis = HV_BEZIER;
    for (rep = 0; rep < 4; rep++) {
      double P[HV__MAXNODES * 3], w[HV__MAXNODES], N[NJ_MAX], scale, err, xi[3], lam[HV__MAXF][4];
      const hv__plan *pl;
      int i, nn = hv_type_nnodes(&t), n = hv_shape_dim(t.shape);
      make_element(&t, 0.03, P);
      for (i = 0; i < nn; i++) w[i] = 0.5 + rng_unit();
      coefs(&t, 0, P, w, &pl, N, &scale, &err);
      for (q = 0; q < 4; q++) {
        double G[3][3], h = 1e-6;
        random_point(t.shape, xi);
        for (d = 0; d < 3; d++) xi[d] = 0.1 + 0.6 * xi[d]; /* keep xi +- h inside */
        if (t.shape == HV_TET || t.shape == HV_TRI || t.shape == HV_PRISM) { xi[0] *= 0.5; xi[1] *= 0.5; }
        if (t.shape == HV_TET) xi[2] *= 0.5;
        if (n == 2) xi[2] = 0;
        for (d = 0; d < n; d++) {
          double a[3], b[3], xa[3], xb[3];
          memcpy(a, xi, sizeof a); memcpy(b, xi, sizeof b);
          a[d] += h; b[d] -= h;
          rat_map(pl, P, w, a, xa); rat_map(pl, P, w, b, xb);
          for (c = 0; c < n; c++) G[c][d] = (xa[c] - xb[c]) / (2 * h);
        }
        double J = n == 2 ? G[0][0] * G[1][1] - G[0][1] * G[1][0]
                          : G[0][0] * (G[1][1] * G[2][2] - G[1][2] * G[2][1]) - G[0][1] * (G[1][0] * G[2][2] - G[1][2] * G[2][0]) +
                                G[0][2] * (G[1][0] * G[2][1] - G[1][1] * G[2][0]);
        double xw[3], W = rat_map(pl, P, w, xi, xw), Sx = J * pow(W, n + 1);
        point_lambda(pl, xi, lam);
        double S = hv__space_eval(ctx, &pl->jsp, N, lam) * scale;
        assert_close(S, Sx, 1e-6);
      }
    }
  }
}

/* With all weights 1 the rational path gives exactly J (S = J X_{n+1}^{n+1}). */
static void test_rational_unit_weights(void **s) {
  int ti, q;
  (void)s;
  for (ti = 0; ti < NALL; ti++) {
    hv_elemtype t = ALL_TYPES[ti];
    double P[HV__MAXNODES * 3], w[HV__MAXNODES], N1[NJ_MAX], N2[NJ_MAX], s1, s2, e, xi[3], l1[HV__MAXF][4];
    const hv__plan *p1, *p2;
    int i;
    t.basis = HV_BEZIER;
    make_element(&t, 0.05, P);
    for (i = 0; i < hv_type_nnodes(&t); i++) w[i] = 1;
    coefs(&t, 0, P, NULL, &p1, N1, &s1, &e);
    coefs(&t, 0, P, w, &p2, N2, &s2, &e);
    for (q = 0; q < 5; q++) {
      random_point(t.shape, xi);
      point_lambda(p1, xi, l1);
      assert_close(hv__space_eval(ctx, &p2->jsp, N2, l1) * s2, hv__space_eval(ctx, &p1->jsp, N1, l1) * s1, 1e-10);
    }
  }
}

/* ---- the seed's closed forms (RR-8202) -------------------------------------- */

static double det3(const double *a, const double *b, const double *c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
}
static double det4(const double *a, const double *b, const double *c, const double *d) {
  const double *m[4] = {a, b, c, d};
  double r = 0;
  int j;
  for (j = 0; j < 4; j++) { /* expand along row 3 (the weights) */
    double s[3][3];
    int k, col = 0;
    for (k = 0; k < 4; k++) {
      if (k == j) continue;
      s[col][0] = m[k][0]; s[col][1] = m[k][1]; s[col][2] = m[k][2]; col++;
    }
    double minor = det3(s[0], s[1], s[2]);
    r += ((j + 3) % 2 ? -1 : 1) * m[j][3] * minor;
  }
  return r;
}

/* index of the control point with multi-index (a0, a1, a2[, a3]) */
static int cp_index(const hv__plan *pl, const int *a) {
  int i, k, n = pl->n;
  for (i = 0; i < pl->nnodes; i++) {
    int al[3], ok = 1, s = 0;
    hv_type_node_lattice(&(hv_elemtype){pl->shape, pl->order, 1}, i, al);
    for (k = 0; k < n; k++) { ok &= al[k] == a[k + 1]; s += al[k]; }
    if (ok && pl->order - s == a[0]) return i;
  }
  return -1;
}

static double coef_at(const hv__plan *pl, const double *N, const int *g) {
  int a[HV__MAXF][4] = {{0}}, k;
  for (k = 0; k <= pl->n; k++) a[0][k] = g[k];
  return N[hv__space_rank(ctx, &pl->jsp, a)];
}

static void test_seed_triangle(void **s) {
  hv_elemtype t = {HV_TRI, 2, HV_BEZIER};
  int rep;
  (void)s;
  for (rep = 0; rep < 20; rep++) {
    double P[12], w[6], N[20], scale, err, Q[6][3];
    const hv__plan *pl;
    int i;
    make_element(&t, 0.2, P);
    for (i = 0; i < 6; i++) w[i] = 0.3 + rng_unit();
    coefs(&t, 0, P, w, &pl, N, &scale, &err);
    /* Q_abc = (w P, w), indices as in RR-8202: (a0, a1, a2) */
#define QI(a, b, c) (Q[cp_index(pl, (int[]){a, b, c})])
    for (i = 0; i < 6; i++) { Q[i][0] = w[i] * P[2 * i]; Q[i][1] = w[i] * P[2 * i + 1]; Q[i][2] = w[i]; }
    double n300 = 4 * det3(QI(1, 1, 0), QI(1, 0, 1), QI(2, 0, 0));
    double n210 = 4.0 / 3 * (det3(QI(1, 1, 0), QI(0, 1, 1), QI(2, 0, 0)) + det3(QI(0, 2, 0), QI(1, 0, 1), QI(2, 0, 0)));
    double n120 = 4.0 / 3 * (det3(QI(1, 1, 0), QI(0, 2, 0), QI(1, 0, 1)) + det3(QI(2, 0, 0), QI(0, 2, 0), QI(0, 1, 1)));
    double n111 = 4.0 / 6 * (2 * det3(QI(1, 1, 0), QI(0, 1, 1), QI(1, 0, 1)) + det3(QI(0, 2, 0), QI(0, 0, 2), QI(2, 0, 0)));
#undef QI
    assert_close(coef_at(pl, N, (int[]){3, 0, 0}) * scale, n300, 1e-12);
    assert_close(coef_at(pl, N, (int[]){2, 1, 0}) * scale, n210, 1e-12);
    assert_close(coef_at(pl, N, (int[]){1, 2, 0}) * scale, n120, 1e-12);
    assert_close(coef_at(pl, N, (int[]){1, 1, 1}) * scale, n111, 1e-12);
  }
}

static void test_seed_tet(void **s) {
  hv_elemtype t = {HV_TET, 2, HV_BEZIER};
  int rep;
  (void)s;
  for (rep = 0; rep < 20; rep++) {
    double P[30], w[10], N[40], scale, err, Q[10][4];
    const hv__plan *pl;
    int i, c;
    make_element(&t, 0.2, P);
    for (i = 0; i < 10; i++) w[i] = 0.3 + rng_unit();
    coefs(&t, 0, P, w, &pl, N, &scale, &err);
    for (i = 0; i < 10; i++) { for (c = 0; c < 3; c++) Q[i][c] = w[i] * P[3 * i + c]; Q[i][3] = w[i]; }
#define QI(a, b, c, d) (Q[cp_index(pl, (int[]){a, b, c, d})])
    double n4000 = 8 * det4(QI(1, 1, 0, 0), QI(1, 0, 1, 0), QI(1, 0, 0, 1), QI(2, 0, 0, 0));
    double n3100 = 2 * (det4(QI(1, 1, 0, 0), QI(0, 1, 1, 0), QI(1, 0, 0, 1), QI(2, 0, 0, 0)) +
                        det4(QI(0, 2, 0, 0), QI(1, 0, 1, 0), QI(1, 0, 0, 1), QI(2, 0, 0, 0)) +
                        det4(QI(1, 1, 0, 0), QI(1, 0, 1, 0), QI(0, 1, 0, 1), QI(2, 0, 0, 0)));
    double n1300 = 2 * (det4(QI(0, 2, 0, 0), QI(1, 0, 1, 0), QI(0, 1, 0, 1), QI(1, 1, 0, 0)) +
                        det4(QI(0, 2, 0, 0), QI(0, 1, 1, 0), QI(1, 0, 0, 1), QI(1, 1, 0, 0)) +
                        det4(QI(0, 2, 0, 0), QI(0, 1, 1, 0), QI(0, 1, 0, 1), QI(2, 0, 0, 0)));
    /* N_2200 in its Delta form: D^k_b = Q_{b - e0 + ek} - Q_b */
    double D[3][2][4]; /* [k][b = 2000 or 1100][comp] */
    const double *q2000 = QI(2, 0, 0, 0), *q1100 = QI(1, 1, 0, 0);
    const double *e2000[3] = {QI(1, 1, 0, 0), QI(1, 0, 1, 0), QI(1, 0, 0, 1)};
    const double *e1100[3] = {QI(0, 2, 0, 0), QI(0, 1, 1, 0), QI(0, 1, 0, 1)};
    for (i = 0; i < 3; i++)
      for (c = 0; c < 4; c++) { D[i][0][c] = e2000[i][c] - q2000[c]; D[i][1][c] = e1100[i][c] - q1100[c]; }
    double n2200 = 8.0 / 6 * (det4(D[0][0], D[1][0], D[2][1], q1100) + det4(D[0][0], D[1][1], D[2][0], q1100) +
                              det4(D[0][0], D[1][1], D[2][1], q2000) + det4(D[0][1], D[1][0], D[2][0], q1100) +
                              det4(D[0][1], D[1][0], D[2][1], q2000) + det4(D[0][1], D[1][1], D[2][0], q2000));
#undef QI
    assert_close(coef_at(pl, N, (int[]){4, 0, 0, 0}) * scale, n4000, 1e-12);
    assert_close(coef_at(pl, N, (int[]){3, 1, 0, 0}) * scale, n3100, 1e-12);
    assert_close(coef_at(pl, N, (int[]){1, 3, 0, 0}) * scale, n1300, 1e-12);
    assert_close(coef_at(pl, N, (int[]){2, 2, 0, 0}) * scale, n2200, 1e-12);
  }
}

/* DESIGN 1.2 counts: P2 triangle 6, P2 tet 20, Q2 quad 16, Q2 hex 216, P1 prism 9;
 * rational P2 triangle 10, rational P2 tet 35 (RR-8202). */
static void test_coefficient_counts(void **s) {
  struct { hv_elemtype t; int rat, n; } c[] = {
    {{HV_TRI, 2, 1}, 0, 6}, {{HV_TET, 2, 1}, 0, 20}, {{HV_QUAD, 2, 1}, 0, 16}, {{HV_HEX, 2, 1}, 0, 216},
    {{HV_PRISM, 1, 1}, 0, 9}, {{HV_TRI, 2, 1}, 1, 10}, {{HV_TET, 2, 1}, 1, 35}};
  unsigned i;
  (void)s;
  for (i = 0; i < sizeof c / sizeof c[0]; i++) {
    double x[100] = {0}, w[30];
    int n = 0, k;
    for (k = 0; k < 30; k++) w[k] = 1;
    assert_int_equal(hv_control_coefficients(ws, &c[i].t, x, c[i].rat ? w : NULL, NULL, &n, NULL), 0);
    assert_int_equal(n, c[i].n);
  }
}

/* The generated kernels return exactly the generic path's doubles. */
static void test_kernels_equal_generic(void **s) {
  int ti, rep, nk = 0;
  (void)s;
  for (ti = 0; ti < NALL; ti++) {
    const hv_elemtype *t = &ALL_TYPES[ti];
    hv__plan pl = *hv__plan_find(ctx, t, 0); /* a copy without its kernel */
    if (!pl.kernel) continue;
    nk++;
    pl.kernel = NULL;
    for (rep = 0; rep < 50; rep++) {
      double xyz[HV__MAXNODES * 3], N1[NJ_MAX], N2[NJ_MAX], s1, s2, e1, e2;
      double *w1 = malloc(sizeof(double) * hv__jacobian_work(&pl)), *w2 = malloc(sizeof(double) * hv__jacobian_work(&pl));
      int c;
      make_element(t, rep % 2 ? 0.3 : 0.01, xyz);
      int x1, x2;
      assert_int_equal(hv__jacobian_d(hv__plan_find(ctx, t, 0), 1, xyz, NULL, N1, &e1, &s1, &x1, w1), 0);
      assert_int_equal(hv__jacobian_d(&pl, 1, xyz, NULL, N2, &e2, &s2, &x2, w2), 0);
      for (c = 0; c < pl.jsp.n; c++) assert_true(N1[c] == N2[c]);
      assert_true(e1 == e2 && s1 == s2 && x1 == x2);
      free(w1); free(w2);
    }
  }
  assert_true(nk >= 10);
}

int main(void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(test_coefficient_counts),
    cmocka_unit_test(test_kernels_equal_generic),
    cmocka_unit_test(test_sum_equals_direct),
    cmocka_unit_test(test_exact_at_rational_points),
    cmocka_unit_test(test_rational_vs_finite_differences),
    cmocka_unit_test(test_rational_unit_weights),
    cmocka_unit_test(test_seed_triangle),
    cmocka_unit_test(test_seed_tet),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
