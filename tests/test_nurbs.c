/* B-spline and NURBS patches: extraction keeps the geometry (against an
 * independent Cox-de Boor evaluation), the seed's worked curve, exact circles
 * and annuli, folded and degenerate patches, bad input. */
#include "testutil.h"

static hv_context *ctx;
static hv_workspace *ws;
static int setup(void **s) { (void)s; return hv_context_new(&ctx) || hv_workspace_new(ctx, &ws); }
static int teardown(void **s) { (void)s; hv_workspace_free(ws); hv_context_free(ctx); return 0; }

/* Cox-de Boor: N_{i,p}(u), with the usual right-open convention and u = end
 * taken in the last non-empty span */
static double basis(const double *U, int nk, int i, int p, double u) {
  if (p == 0) {
    int last = U[i + 1] == U[nk - 1] && U[i] < U[i + 1] && u == U[nk - 1];
    return (U[i] <= u && u < U[i + 1]) || last ? 1 : 0;
  }
  double a = 0, b = 0;
  if (U[i + p] > U[i]) a = (u - U[i]) / (U[i + p] - U[i]) * basis(U, nk, i, p - 1, u);
  if (U[i + p + 1] > U[i + 1]) b = (U[i + p + 1] - u) / (U[i + p + 1] - U[i + 1]) * basis(U, nk, i + 1, p - 1, u);
  return a + b;
}

static void deboor_eval(const hv_patch *p, const double *uvw, double *x) {
  int i, j, l, c, n2 = p->dim == 3 ? p->ncp[2] : 1;
  double num[3] = {0, 0, 0}, den = 0;
  for (l = 0; l < n2; l++)
    for (j = 0; j < p->ncp[1]; j++)
      for (i = 0; i < p->ncp[0]; i++) {
        double b = basis(p->knots[0], p->ncp[0] + p->degree[0] + 1, i, p->degree[0], uvw[0]) *
                   basis(p->knots[1], p->ncp[1] + p->degree[1] + 1, j, p->degree[1], uvw[1]);
        if (p->dim == 3) b *= basis(p->knots[2], p->ncp[2] + p->degree[2] + 1, l, p->degree[2], uvw[2]);
        int id = i + p->ncp[0] * (j + p->ncp[1] * l);
        double w = p->weights ? p->weights[id] : 1;
        for (c = 0; c < p->dim; c++) num[c] += b * w * p->xyz[id * p->dim + c];
        den += b * w;
      }
  for (c = 0; c < p->dim; c++) x[c] = num[c] / den;
}

/* a random clamped knot vector with some repeated interior knots */
static void random_knots(double *U, int n, int deg) {
  int i, nk = n + deg + 1;
  for (i = 0; i <= deg; i++) { U[i] = 0; U[nk - 1 - i] = 4; }
  double t = 0;
  for (i = deg + 1; i < nk - deg - 1; i++) {
    /* a double knot (C^{deg-2}) now and then: multiplicity stays <= deg */
    if (deg >= 2 && i > deg + 1 && rng_u64() % 3 == 0 && U[i - 2] != U[i - 1]) { U[i] = U[i - 1]; continue; }
    t += 0.25 + rng_unit();
    U[i] = t;
  }
  for (i = deg + 1; i < nk - deg - 1; i++) U[i] = U[i] / (t + 0.5) * 4; /* inside (0, 4) */
}

static void test_extraction_keeps_geometry(void **s) {
  int rep, q;
  (void)s;
  for (rep = 0; rep < 40; rep++) {
    hv_patch p;
    double U[3][16], x[400 * 3], w[400];
    int d, i, np = 1;
    memset(&p, 0, sizeof p);
    p.dim = 2 + rep % 2;
    for (d = 0; d < p.dim; d++) {
      p.degree[d] = 1 + (int)(rng_u64() % 3);
      p.ncp[d] = p.degree[d] + 1 + (int)(rng_u64() % 4);
      random_knots(U[d], p.ncp[d], p.degree[d]);
      p.knots[d] = U[d];
      np *= p.ncp[d];
    }
    for (i = 0; i < np * p.dim; i++) x[i] = rng_sym();
    for (i = 0; i < np; i++) w[i] = 0.5 + rng_unit();
    p.xyz = x;
    p.weights = rep % 4 < 2 ? w : NULL;
    char err[200];
    if (hv_patch_check(&p, err, sizeof err)) { print_error("%s\n", err); fail(); }
    for (q = 0; q < 10; q++) {
      double uvw[3] = {4 * rng_unit(), 4 * rng_unit(), 4 * rng_unit()}, a[3], b[3];
      assert_int_equal(hv__patch_eval(&p, uvw, a), 0);
      deboor_eval(&p, uvw, b);
      for (d = 0; d < p.dim; d++) assert_close(a[d], b[d], 1e-12);
    }
  }
}

/* RR-8550, 2.2: degree 2, six control points, knots {0,1,2,5,9} (clamped):
 * the spans meet at (P1+P2)/2, (3P2+P3)/4, (4P3+3P4)/7 and their middle
 * control points are P1..P4; the curve is extruded into a strip (degree 1). */
static void test_seed_curve(void **s) {
  double U0[9] = {0, 0, 0, 1, 2, 5, 9, 9, 9}, U1[4] = {0, 0, 1, 1}, x[24];
  double P[6][2] = {{0, 0}, {1, 2}, {3, 3}, {6, 1}, {8, 4}, {11, 0}};
  hv_patch p = {2, {2, 1, 0}, {6, 2, 0}, {U0, U1, NULL}, x, NULL, 0};
  int i, c;
  (void)s;
  for (i = 0; i < 6; i++) for (c = 0; c < 2; c++) { x[2 * i + c] = P[i][c]; x[12 + 2 * i + c] = P[i][c] + (c ? 1 : 0); }
  struct { double u; double q[2]; } want[] = {
    {0, {0, 0}}, {1, {2, 2.5}}, {2, {(3 * 3 + 6) / 4.0, (3 * 3 + 1) / 4.0}},
    {5, {(4 * 6 + 3 * 8) / 7.0, (4 * 1 + 3 * 4) / 7.0}}, {9, {11, 0}}};
  for (i = 0; i < 5; i++) {
    double uv[3] = {want[i].u, 0, 0}, a[3];
    assert_int_equal(hv__patch_eval(&p, uv, a), 0);
    assert_close(a[0], want[i].q[0], 1e-14);
    assert_close(a[1], want[i].q[1], 1e-14);
  }
  int ns[3]; size_t tot;
  assert_int_equal(hv_patch_spans(&p, ns, &tot), 0);
  assert_int_equal(ns[0], 4); assert_int_equal(ns[1], 1); assert_int_equal((int)tot, 4);
}

/* RR-8550: the uniform 6x6 degree-2 patch; its sub-patch 0x0 has
 * Q_0j = P_0j, Q_1j = P_1j (j = 0, 1), Q_2j = (P_1j + P_2j)/2,
 * Q_i2 = (P_i1 + P_i2)/2 (i = 0, 1), Q_22 = (P_11 + P_12 + P_21 + P_22)/4 */
static void test_seed_uniform_patch(void **s) {
  double U[9] = {0, 0, 0, 1, 2, 3, 4, 4, 4}, x[36 * 2], Q[9 * 2];
  hv_patch p = {2, {2, 2, 0}, {6, 6, 0}, {U, U, NULL}, x, NULL, 0};
  int i, j, c, span[3] = {0, 0, 0};
  (void)s;
  for (i = 0; i < 72; i++) x[i] = rng_sym();
#define P(i, j, c) x[2 * ((i) + 6 * (j)) + (c)]
  assert_int_equal(hv__patch_span_net(&p, span, Q), 0);
  for (j = 0; j < 3; j++)
    for (i = 0; i < 3; i++)
      for (c = 0; c < 2; c++) {
        double want;
        if (i < 2 && j < 2) want = P(i, j, c);
        else if (i == 2 && j < 2) want = (P(1, j, c) + P(2, j, c)) / 2;
        else if (i < 2 && j == 2) want = (P(i, 1, c) + P(i, 2, c)) / 2;
        else want = (P(1, 1, c) + P(1, 2, c) + P(2, 1, c) + P(2, 2, c)) / 4;
        assert_close(Q[2 * (i + 3 * j) + c], want, 1e-14);
      }
#undef P
}

static double det3h(const double *a, const double *b, const double *c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
}

/* RR-8550's closed form for a NURBS span, N_10 = |Q20 Q01 Q00| + 2 |Q10 Q11 Q00|
 * (and N_00 = 4 |Q10 Q01 Q00|), coefficients of S = det[X_u, X_v, X] in degree
 * (4, 4).  hovalid keeps S in degree (5, 5), an elevation of the same
 * polynomial (S has degree <= 3p - 2 per direction): exact degree reduction
 * gives N4_00 = N5_00 and N4_10 = (5 N5_10 - N5_00) / 4. */
static void test_seed_closed_form(void **s) {
  double U[9] = {0, 0, 0, 1, 2, 3, 4, 4, 4}, x[36 * 2], w[36], Q[9 * 3];
  hv_patch p = {2, {2, 2, 0}, {6, 6, 0}, {U, U, NULL}, x, w, 0};
  int i, rep, span[3] = {1, 2, 0};
  (void)s;
  for (rep = 0; rep < 10; rep++) {
    for (i = 0; i < 36; i++) { x[2 * i] = (i % 6) + 0.2 * rng_sym(); x[2 * i + 1] = (i / 6) + 0.2 * rng_sym(); w[i] = 0.5 + rng_unit(); }
    assert_int_equal(hv__patch_span_net(&p, span, Q), 0);
    hv__plan *pl;
    int deg[3] = {2, 2, 1};
    assert_int_equal(hv__plan_new_box(ctx, 2, deg, 1, &pl), 0);
    double *Qc = malloc(sizeof(double) * 9 * 3), *N = malloc(sizeof(double) * pl->jsp.n);
    double *work = malloc(sizeof(double) * hv__jacobian_work(pl)), delta[3] = {0, 0, 0}, err;
    for (i = 0; i < 9; i++) memcpy(Qc + 3 * pl->cp_of_row[i], Q + 3 * i, sizeof(double) * 3);
    hv__net_d(pl, Qc, delta, N, &err, work);
    int a5[HV__MAXF][4] = {{5, 0}, {5, 0}}, a10[HV__MAXF][4] = {{4, 1}, {5, 0}};
    double n00 = N[hv__space_rank(ctx, &pl->jsp, a5)] * pl->dscale, n10 = N[hv__space_rank(ctx, &pl->jsp, a10)] * pl->dscale;
#define QQ(i, j) (Q + 3 * ((i) + 3 * (j)))
    double want00 = 4 * det3h(QQ(1, 0), QQ(0, 1), QQ(0, 0));
    double want10 = det3h(QQ(2, 0), QQ(0, 1), QQ(0, 0)) + 2 * det3h(QQ(1, 0), QQ(1, 1), QQ(0, 0));
#undef QQ
    assert_close(n00, want00, 1e-12);
    assert_close((5 * n10 - n00) / 4, want10, 1e-12);
    free(Qc); free(N); free(work);
    hv__plan_free(pl);
  }
}

/* quarter annulus, radius 1 to 2, exact with weights sqrt(2)/2: valid */
static void annulus(double *x, double *w, double r0, double r1, int pinch) {
  static const double dir[3][2] = {{1, 0}, {1, 1}, {0, 1}};
  int i, j;
  for (j = 0; j < 3; j++)
    for (i = 0; i < 2; i++) {
      double r = i ? r1 : r0;
      if (pinch && i == 0 && j == 0) r = r1; /* two control points merged at a corner */
      x[2 * (i + 2 * j)] = r * dir[j][0];
      x[2 * (i + 2 * j) + 1] = r * dir[j][1];
      w[i + 2 * j] = j == 1 ? sqrt(0.5) : 1;
    }
}

static void test_annulus(void **s) {
  double U0[4] = {0, 0, 1, 1}, U1[6] = {0, 0, 0, 1, 1, 1}, x[12], w[6];
  hv_patch p = {2, {1, 2, 0}, {2, 3, 0}, {U0, U1, NULL}, x, w, 0};
  hv_result r;
  int worst;
  (void)s;
  annulus(x, w, 1, 2, 0);
  assert_int_equal(hv_certify_patch(ws, &p, NULL, &r, &worst), 0);
  assert_int_equal(worst, HV_VALID);
  assert_true(r.jmin_lower > 0);
  /* the same with the radial direction reversed: J < 0 everywhere */
  annulus(x, w, 2, 1, 0);
  assert_int_equal(hv_certify_patch(ws, &p, NULL, &r, &worst), 0);
  assert_int_equal(worst, HV_INVALID);
  assert_int_equal(r.status, HV_ST_REVERSED);
  /* a degenerate corner: J = 0 there, proved exactly */
  annulus(x, w, 1, 2, 1);
  assert_int_equal(hv_certify_patch(ws, &p, NULL, &r, &worst), 0);
  assert_int_equal(worst, HV_INVALID);
  assert_int_equal(r.exact, 1);
  assert_true(r.witness_ref[0] == 0 && r.witness_ref[1] == 0);
}

/* full annulus: 4 arcs, repeated interior knots (C^0 lines), 4 spans */
static void test_full_annulus(void **s) {
  double U0[4] = {0, 0, 1, 1}, U1[12] = {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4}, x[2 * 2 * 9], w[18];
  static const double dir[9][2] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}, {1, 0}};
  hv_patch p = {2, {1, 2, 0}, {2, 9, 0}, {U0, U1, NULL}, x, w, 0};
  hv_result r[4];
  int i, j, worst, ns[3];
  size_t tot;
  (void)s;
  for (j = 0; j < 9; j++)
    for (i = 0; i < 2; i++) {
      x[2 * (i + 2 * j)] = (1 + i) * dir[j][0];
      x[2 * (i + 2 * j) + 1] = (1 + i) * dir[j][1];
      w[i + 2 * j] = j % 2 ? sqrt(0.5) : 1;
    }
  assert_int_equal(hv_patch_spans(&p, ns, &tot), 0);
  assert_int_equal((int)tot, 4);
  assert_int_equal(hv_certify_patch(ws, &p, NULL, r, &worst), 0);
  assert_int_equal(worst, HV_VALID);
  /* points on the circles: radius 1 and 2 exactly (within rounding) */
  for (i = 0; i < 20; i++) {
    double uv[3] = {(i % 2), 4 * rng_unit(), 0}, a[3];
    hv__patch_eval(&p, uv, a);
    assert_close(sqrt(a[0] * a[0] + a[1] * a[1]), 1.0 + (i % 2), 1e-13);
  }
}

/* a 4x4 bicubic... here biquadratic grid patch with one control point pulled
 * across its neighbours: invalid, the witness inside the spans next to it */
static void test_fold(void **s) {
  double U[7] = {0, 0, 0, 1, 2, 2, 2}, x[2 * 16], w[16];
  hv_patch p = {2, {2, 2, 0}, {4, 4, 0}, {U, U, NULL}, x, NULL, 0};
  hv_result r[4];
  int i, j, worst;
  (void)s;
  for (j = 0; j < 4; j++) for (i = 0; i < 4; i++) { x[2 * (i + 4 * j)] = i; x[2 * (i + 4 * j) + 1] = j; }
  assert_int_equal(hv_certify_patch(ws, &p, NULL, r, &worst), 0);
  assert_int_equal(worst, HV_VALID);
  x[2 * (1 + 4 * 1)] = 3.5; /* P11 pulled past P21 and P31 */
  assert_int_equal(hv_certify_patch(ws, &p, NULL, r, &worst), 0);
  assert_int_equal(worst, HV_INVALID);
  int ninv = 0;
  for (i = 0; i < 4; i++) {
    if (r[i].verdict != HV_INVALID) continue;
    ninv++;
    /* J at the witness (patch parameters) by central differences: <= 0 */
    double uv[3] = {r[i].witness_ref[0], r[i].witness_ref[1], 0}, h = 1e-6, a[3], b[3], c2[3], d[3], J;
    double u0 = uv[0], v0 = uv[1];
    if (u0 < h) uv[0] = h;
    if (u0 > 2 - h) uv[0] = 2 - h;
    if (v0 < h) uv[1] = h;
    if (v0 > 2 - h) uv[1] = 2 - h;
    double e1[3] = {uv[0] + h, uv[1], 0}, e2[3] = {uv[0] - h, uv[1], 0}, e3[3] = {uv[0], uv[1] + h, 0}, e4[3] = {uv[0], uv[1] - h, 0};
    hv__patch_eval(&p, e1, a); hv__patch_eval(&p, e2, b); hv__patch_eval(&p, e3, c2); hv__patch_eval(&p, e4, d);
    J = (a[0] - b[0]) * (c2[1] - d[1]) - (a[1] - b[1]) * (c2[0] - d[0]);
    assert_true(J / (4 * h * h) <= 1e-3);
    /* the witness lies in span i */
    assert_true(r[i].witness_ref[0] >= (i % 2) && r[i].witness_ref[0] <= (i % 2) + 1);
    assert_true(r[i].witness_ref[1] >= (i / 2) && r[i].witness_ref[1] <= (i / 2) + 1);
  }
  assert_true(ninv >= 1);
  (void)w;
}

static void test_bad_patches(void **s) {
  double U[7] = {0, 0, 0, 1, 2, 2, 2}, V[7], x[32], w[16];
  hv_patch p = {2, {2, 2, 0}, {4, 4, 0}, {U, V, NULL}, x, w, 0};
  char err[200];
  int i;
  (void)s;
  for (i = 0; i < 32; i++) x[i] = i;
  for (i = 0; i < 16; i++) w[i] = 1;
  memcpy(V, U, sizeof V);
  assert_int_equal(hv_patch_check(&p, err, sizeof err), 0);
  V[3] = 3; /* decreasing */
  assert_int_equal(hv_patch_check(&p, err, sizeof err), HV_EINVAL);
  assert_non_null(strstr(err, "non-decreasing"));
  memcpy(V, U, sizeof V); V[2] = 0.5; /* not clamped: {0, 0, 0.5, 1, 2, 2, 2} */
  assert_int_equal(hv_patch_check(&p, err, sizeof err), HV_EINVAL);
  assert_non_null(strstr(err, "clamped"));
  memcpy(V, U, sizeof V); w[5] = 0;
  assert_int_equal(hv_patch_check(&p, err, sizeof err), HV_EINVAL);
  assert_non_null(strstr(err, "weight"));
  w[5] = NAN;
  assert_int_equal(hv_patch_check(&p, err, sizeof err), HV_EINVAL);
  w[5] = 1; p.degree[0] = 5;
  assert_int_equal(hv_patch_check(&p, err, sizeof err), HV_EINVAL);
  assert_non_null(strstr(err, "degree"));
  hv_result r;
  assert_int_equal(hv_certify_patch(ws, &p, NULL, &r, NULL), HV_EINVAL);
}

/* ---- homogeneous control points (MFEM's 'controlpoints': w x, w y, w) -------- */
#ifdef HV_HAVE_GMP
/* Bernstein B_i^p(t) and its derivative, exactly */
static void bern_q(mpq_t out, int p, int i, const mpq_t t, int deriv) {
  mpq_t a, b, omt;
  int k;
  if (deriv) {
    mpq_init(a);
    mpq_set_ui(out, 0, 1);
    if (i >= 1) { bern_q(a, p - 1, i - 1, t, 0); mpq_add(out, out, a); }
    if (i <= p - 1) { bern_q(a, p - 1, i, t, 0); mpq_sub(out, out, a); }
    mpq_set_ui(a, (unsigned long)p, 1); mpq_mul(out, out, a);
    mpq_clear(a);
    return;
  }
  mpq_init(a); mpq_init(b); mpq_init(omt);
  mpq_set_ui(omt, 1, 1); mpq_sub(omt, omt, t);
  mpq_set_ui(out, 1, 1);
  for (k = 0; k < i; k++) mpq_mul(out, out, t);
  for (k = 0; k < p - i; k++) mpq_mul(out, out, omt);
  unsigned long bc = 1;
  for (k = 1; k <= i; k++) bc = bc * (unsigned long)(p - i + k) / (unsigned long)k;
  mpq_set_ui(a, bc, 1); mpq_mul(out, out, a);
  mpq_clear(a); mpq_clear(b); mpq_clear(omt);
}

/* sign of S = det[dX/du, dX/dv, X] at (u, v) of a one-span 2D patch (knots
 * [0, 1]), X = (w x, w y, w) built exactly from the patch's doubles: no
 * extraction, no hovalid code */
static int sign_S(const hv_patch *p, double u, double v) {
  int i, j, c, q, n0 = p->ncp[0], n1 = p->ncp[1];
  mpq_t t[2], B[2][2], h, f, S, m[3][3];
  mpq_init(t[0]); mpq_init(t[1]); mpq_init(h); mpq_init(f); mpq_init(S);
  for (i = 0; i < 2; i++) for (j = 0; j < 2; j++) mpq_init(B[i][j]);
  for (i = 0; i < 3; i++) for (j = 0; j < 3; j++) { mpq_init(m[i][j]); mpq_set_ui(m[i][j], 0, 1); }
  mpq_set_d(t[0], u); mpq_set_d(t[1], v);
  for (j = 0; j < n1; j++)
    for (i = 0; i < n0; i++) {
      int id = i + n0 * j;
      for (q = 0; q < 3; q++) { /* row q: d/du, d/dv, value */
        bern_q(B[0][0], n0 - 1, i, t[0], q == 0);
        bern_q(B[0][1], n1 - 1, j, t[1], q == 1);
        mpq_mul(f, B[0][0], B[0][1]);
        for (c = 0; c < 3; c++) {
          mpq_set_d(h, c < 2 ? p->xyz[2 * id + c] : p->weights[id]);
          if (c < 2 && !p->homogeneous) { mpq_set_d(B[1][0], p->weights[id]); mpq_mul(h, h, B[1][0]); }
          mpq_mul(h, h, f);
          mpq_add(m[q][c], m[q][c], h);
        }
      }
    }
  mpq_set_ui(S, 0, 1);
  for (c = 0; c < 3; c++) { /* cofactor expansion along row 0 */
    mpq_mul(h, m[1][(c + 1) % 3], m[2][(c + 2) % 3]);
    mpq_mul(f, m[1][(c + 2) % 3], m[2][(c + 1) % 3]);
    mpq_sub(h, h, f);
    mpq_mul(h, h, m[0][c]);
    mpq_add(S, S, h);
  }
  int sg = mpq_sgn(S);
  mpq_clear(t[0]); mpq_clear(t[1]); mpq_clear(h); mpq_clear(f); mpq_clear(S);
  for (i = 0; i < 2; i++) for (j = 0; j < 2; j++) mpq_clear(B[i][j]);
  for (i = 0; i < 3; i++) for (j = 0; j < 3; j++) mpq_clear(m[i][j]);
  return sg;
}
#endif

static int certify1(const hv_patch *p, int exact, hv_result *r) {
  hv_options o;
  int worst;
  hv_options_default(&o);
  o.exact = exact;
  assert_int_equal(hv_certify_patch(ws, p, &o, r, &worst), 0);
  assert_int_equal(worst, r->verdict);
  return r->verdict;
}

/* The degree 1x1 patch (0,0,1), (1,3,3), (-3,-9,3), (-3,1,1) in homogeneous
 * form: P00, P10 = (1/3, 1) and P01 = (-1, -3) lie on y = 3x, so J(0,0) = 0
 * exactly.  Dividing by w first (fl(1/3)) made it "valid" with exact = 1.
 * One ulp more on w y of P10 makes J(0,0) > 0: valid.  With weights 5 and 7
 * for P10 and P01 the same move made it "invalid" (fl(1/5) rounds up). */
static double U01[4] = {0, 0, 1, 1};
static double collinear_x[8] = {0, 0, 1, 3, -3, -9, -3, 1}, collinear_w[4] = {1, 3, 3, 1};

static void test_homogeneous_collinear(void **s) {
  double x[8], w57[4] = {1, 5, 7, 1};
  hv_patch p = {2, {1, 1, 0}, {2, 2, 0}, {U01, U01, NULL}, x, collinear_w, 1};
  hv_result r;
  int m, pass;
  (void)s;
  if (!hv_have_gmp()) { print_message("no GMP: exact verdicts not checked\n"); return; }
  for (pass = 0; pass < 2; pass++) {
  p.weights = pass ? w57 : collinear_w;
  memcpy(x, collinear_x, sizeof x);
  assert_int_equal(hv_patch_check(&p, NULL, 0), 0);
  for (m = 0; m < 2; m++) {
    assert_int_equal(certify1(&p, m ? HV_EXACT_ALWAYS : HV_EXACT_AUTO, &r), HV_INVALID);
    assert_true(r.status == HV_ST_DEGENERATE || r.status == HV_ST_TANGLED);
    assert_int_equal(r.exact, 1);
    assert_true(r.witness_ref[0] == 0 && r.witness_ref[1] == 0);
    assert_true(r.jmin_upper <= 0);
#ifdef HV_HAVE_GMP
    assert_int_equal(sign_S(&p, 0, 0), 0);
#endif
  }
  /* the float path alone cannot decide it: never a verdict */
  assert_int_equal(certify1(&p, HV_EXACT_NEVER, &r), HV_UNDECIDED);
  x[3] = nextafter(3, 4);
  for (m = 0; m < 3; m++) {
    int v = certify1(&p, m == 0 ? HV_EXACT_AUTO : m == 1 ? HV_EXACT_ALWAYS : HV_EXACT_NEVER, &r);
    if (m < 2) assert_int_equal(v, HV_VALID);
    else assert_true(v == HV_VALID || v == HV_UNDECIDED);
  }
#ifdef HV_HAVE_GMP
  assert_int_equal(sign_S(&p, 0, 0), 1);
#endif
  }
  /* homogeneous without weights, or a flag other than 0/1: refused */
  p.weights = NULL;
  assert_int_equal(hv_patch_check(&p, NULL, 0), HV_EINVAL);
  p.weights = collinear_w; p.homogeneous = 2;
  assert_int_equal(hv_patch_check(&p, NULL, 0), HV_EINVAL);
}

/* Random one-span patches of degree 1x1 and 2x2 given in homogeneous form with
 * weights that are not powers of two (X / w inexact), a third of them with
 * P00, P10, P01 exactly collinear (J(0,0) = 0); plus the same patches in
 * Cartesian form with x = X / w rounded, which must be certified as given
 * (w x computed exactly).  The float path must never contradict the exact
 * one; invalid verdicts have S <= 0 exactly at their witness; valid ones have
 * S > 0 exactly on a grid. */
static void test_homogeneous_random(void **s) {
  int rep, ninv = 0, nval = 0, ndeg = 0;
  (void)s;
  if (!hv_have_gmp()) { print_message("no GMP: exact verdicts not checked\n"); return; }
  for (rep = 0; rep < 300; rep++) {
    static const double ws_[] = {3, 5, 7, 0.3, 1.7, 11, 0.9};
    double U[6] = {0, 0, 0, 1, 1, 1}, x[18], w[9], xc[18];
    int deg = 1 + rep % 2, n = deg + 1, i, j, c, degenerate = rep % 3 == 0;
    hv_patch p = {2, {deg, deg, 0}, {n, n, 0}, {deg == 1 ? U01 : U, deg == 1 ? U01 : U, NULL}, x, w, 1};
    double tx = (double)(int)(rng_u64() % 5) - 2, ty = (double)(int)(rng_u64() % 5) - 2;
    for (j = 0; j < n; j++)
      for (i = 0; i < n; i++) {
        int id = i + n * j;
        w[id] = ws_[rng_u64() % 7] * (1 + 0.25 * (double)(rng_u64() % 4));
        /* a unit grid, a random shear, noise of about one cell: some fold */
        double px = i / (double)deg + 0.6 * rng_sym() + 0.3 * j, py = j / (double)deg + 0.6 * rng_sym();
        x[2 * id] = w[id] * px; x[2 * id + 1] = w[id] * py;
      }
    if (degenerate) {
      /* X00 = w00 (tx, ty); X10 - w10 (tx, ty) and X01 - w01 (tx, ty) opposite
       * multiples of one integer vector: exact in doubles, collinear exactly */
      double a = (double)(1 + rng_u64() % 3), b = (double)(int)(rng_u64() % 7) - 3, k1 = 1 + (double)(rng_u64() % 3), k2 = 1 + (double)(rng_u64() % 3);
      w[1] = 3; w[n] = 5; w[0] = 1;
      x[0] = tx; x[1] = ty;
      x[2] = 3 * tx + k1 * a; x[3] = 3 * ty + k1 * b;
      x[2 * n] = 5 * tx - k2 * a; x[2 * n + 1] = 5 * ty - k2 * b;
    }
    for (i = 0; i < n * n; i++) for (c = 0; c < 2; c++) xc[2 * i + c] = x[2 * i + c] / w[i];
    int form;
    for (form = 0; form < 2; form++) {
      hv_patch q = p;
      hv_result ra, rb, rc_;
      if (form) { q.xyz = xc; q.homogeneous = 0; }
      int ve = certify1(&q, HV_EXACT_ALWAYS, &ra), va = certify1(&q, HV_EXACT_AUTO, &rb), vn = certify1(&q, HV_EXACT_NEVER, &rc_);
      if (va != ve || (vn != ve && vn != HV_UNDECIDED)) {
        print_error("rep %d form %d: exact %d, auto %d, never %d\n", rep, form, ve, va, vn); fail();
      }
      assert_true(ve != HV_UNDECIDED);
#ifdef HV_HAVE_GMP
      if (ve == HV_INVALID) {
        ninv++;
        if (sign_S(&q, ra.witness_ref[0], ra.witness_ref[1]) > 0) { print_error("rep %d: S > 0 at the witness\n", rep); fail(); }
        if (sign_S(&q, rb.witness_ref[0], rb.witness_ref[1]) > 0) { print_error("rep %d: S > 0 at the witness (auto)\n", rep); fail(); }
      } else {
        int a, b;
        nval++;
        for (a = 0; a <= 8; a++)
          for (b = 0; b <= 8; b++)
            if (sign_S(&q, a / 8.0, b / 8.0) <= 0) { print_error("rep %d: valid, S <= 0 at (%d/8, %d/8)\n", rep, a, b); fail(); }
      }
      if (degenerate && !form) {
        ndeg++;
        assert_int_equal(sign_S(&q, 0, 0), 0);
        assert_int_equal(ve, HV_INVALID);
      }
#endif
    }
  }
  print_message("%d invalid, %d valid (%d exactly degenerate)\n", ninv, nval, ndeg);
  assert_true(ninv > 50 && nval > 50);
}

/* A weight of 1e-300 (and a subnormal one) among weights of 1: the exact
 * path's integers span 3000 bits, fz underflows; the bounds were "[inf, inf]
 * (proved)".  Now valid (exactly) with bounds that hold: lower <= upper. */
static void test_tiny_weight(void **s) {
  double U[6] = {0, 0, 0, 1, 1, 1}, x[18], w[9];
  hv_patch p = {2, {2, 2, 0}, {3, 3, 0}, {U, U, NULL}, x, w, 0};
  int i, m, t;
  (void)s;
  for (i = 0; i < 9; i++) { x[2 * i] = (i % 3) / 2.0; x[2 * i + 1] = (i / 3) / 2.0; w[i] = 1; }
  for (t = 0; t < 2; t++) {
    w[4] = t ? 0x1p-1070 : 1e-300;
    for (m = 0; m < 3; m++) {
      hv_result r;
      int v = certify1(&p, m == 0 ? HV_EXACT_AUTO : m == 1 ? HV_EXACT_ALWAYS : HV_EXACT_NEVER, &r);
      if (m == 1 && !hv_have_gmp()) continue;
      assert_true(v == HV_VALID || (m == 2 && v == HV_UNDECIDED));
      if (!(r.jmin_lower <= r.jmin_upper) || r.jmin_lower == INFINITY || r.jmin_upper == -INFINITY ||
          (v == HV_VALID && !(r.jmin_lower >= 0))) {
        print_error("weight %g, mode %d: bounds [%g, %g]\n", w[4], m, r.jmin_lower, r.jmin_upper); fail();
      }
    }
  }
}

/* Library arguments: sizes whose arrays cannot exist, NULL, negative counts */
static void test_patch_arguments(void **s) {
  int n = 100000, i, ns[3];
  double *U = malloc(sizeof(double) * (size_t)(n + 2)), x[8] = {0, 0, 1, 0, 0, 1, 1, 1}, w[4] = {1, 1, 1, 1};
  hv_patch p = {2, {1, 1, 0}, {n, n, 0}, {U, U, NULL}, x, w, 0};
  char err[200];
  size_t tot, off[2] = {0, 1};
  hv_result r;
  (void)s;
  /* 10^5 x 10^5 control points: 10^10 (an int overflowed, then xyz was read
   * far beyond its end); refused before any coordinate is read */
  for (i = 0; i < n + 2; i++) U[i] = i < 2 ? 0 : i >= n ? n - 1 : i - 1;
  assert_int_equal(hv_patch_check(&p, err, sizeof err), HV_EINVAL);
  assert_non_null(strstr(err, "too many control points"));
  p.ncp[0] = p.ncp[1] = 0x7ffffff0; /* and counts near INT_MAX */
  assert_int_equal(hv_patch_check(&p, err, sizeof err), HV_EINVAL);
  free(U);
  p.ncp[0] = p.ncp[1] = 2; p.knots[0] = p.knots[1] = U01;
  assert_int_equal(hv_patch_check(&p, NULL, 0), 0);
  assert_int_equal(hv_patch_check(NULL, err, sizeof err), HV_EINVAL);
  assert_int_equal(hv_patch_spans(NULL, ns, &tot), HV_EINVAL);
  assert_int_equal(hv_patch_spans(&p, NULL, &tot), HV_EINVAL);
  assert_int_equal(hv_patch_spans(&p, ns, NULL), 0);
  assert_int_equal(hv_certify_patch(NULL, &p, NULL, &r, NULL), HV_EINVAL);
  assert_int_equal(hv_certify_patch(ws, NULL, NULL, &r, NULL), HV_EINVAL);
  assert_int_equal(hv_certify_patch(ws, &p, NULL, NULL, NULL), HV_EINVAL);
  assert_int_equal(hv_certify_patches(ctx, &p, -1, NULL, 1, off, &r), HV_EINVAL);
  assert_int_equal(hv_certify_patches(NULL, &p, 1, NULL, 1, off, &r), HV_EINVAL);
  assert_int_equal(hv_certify_patches(ctx, NULL, 1, NULL, 1, off, &r), HV_EINVAL);
  assert_int_equal(hv_certify_patches(ctx, &p, 0, NULL, 1, NULL, NULL), 0);
  assert_int_equal(hv_certify_patches(ctx, &p, 1, NULL, 1, off, &r), 0);
  assert_int_equal(r.verdict, HV_VALID);
  hv_nurbs_mesh m;
  assert_int_equal(hv_read_mfem_nurbs("tests/data/mfem-homog-ulp.mesh", NULL, err, sizeof err), HV_EINVAL);
  assert_int_equal(hv_read_mfem_nurbs(NULL, &m, err, sizeof err), HV_EINVAL);
  assert_int_equal(m.npatch, 0);
}

/* ---- MFEM NURBS files ------------------------------------------------------- */

#define REAL "../shared/data/real/"

/* samples of the boundary sides of a patch (2D: 4 sides x 5 points; 3D: 6 faces
 * x 3x3 points), in patch parameters at the knot-vector ends */
static int side_samples(const hv_patch *p, int side, double pts[9][3]) {
  int d = side / 2, hi = side % 2, a, b, n = 0, c;
  double lo[3], up[3];
  for (c = 0; c < p->dim; c++) { lo[c] = p->knots[c][0]; up[c] = p->knots[c][p->ncp[c] + p->degree[c]]; }
  if (p->dim == 2) {
    for (a = 0; a < 5; a++) {
      double uv[3] = {0, 0, 0};
      uv[d] = hi ? up[d] : lo[d];
      uv[1 - d] = lo[1 - d] + (up[1 - d] - lo[1 - d]) * a / 4.0;
      hv__patch_eval(p, uv, pts[n++]);
    }
    return n;
  }
  int e1 = (d + 1) % 3, e2 = (d + 2) % 3;
  for (a = 0; a < 3; a++)
    for (b = 0; b < 3; b++) {
      double uvw[3];
      uvw[d] = hi ? up[d] : lo[d];
      uvw[e1] = lo[e1] + (up[e1] - lo[e1]) * a / 2.0;
      uvw[e2] = lo[e2] + (up[e2] - lo[e2]) * b / 2.0;
      hv__patch_eval(p, uvw, pts[n++]);
    }
  return n;
}

/* number of side pairs of different patches whose samples coincide as sets;
 * a side that matches only partly fails the test */
static int shared_sides(const hv_nurbs_mesh *m) {
  int pa, pb, sa, sb, count = 0;
  for (pa = 0; pa < m->npatch; pa++)
    for (pb = pa + 1; pb < m->npatch; pb++)
      for (sa = 0; sa < 2 * m->dim; sa++)
        for (sb = 0; sb < 2 * m->dim; sb++) {
          double A[9][3], B[9][3];
          int na = side_samples(&m->patch[pa], sa, A), nb = side_samples(&m->patch[pb], sb, B), i, j, hit = 0;
          for (i = 0; i < na; i++)
            for (j = 0; j < nb; j++) {
              double dd = 0;
              int c;
              for (c = 0; c < m->dim; c++) dd += (A[i][c] - B[j][c]) * (A[i][c] - B[j][c]);
              if (dd < 1e-20) { hit++; break; }
            }
          if (hit == na) count++;
          else if (hit > (m->dim == 2 ? 2 : 3)) { print_error("patches %d and %d: sides meet in %d of %d points\n", pa + 1, pb + 1, hit, na); fail(); }
        }
  return count;
}

/* independent verdict: J of the Cox-de Boor map by central differences on a
 * grid inside every span; all positive -> the patch must be valid */
static int sampled_positive(const hv_patch *p) {
  int i, j, l, nl = p->dim == 3 ? 6 : 1;
  double lo[3] = {0, 0, 0}, up[3] = {0, 0, 0};
  int c;
  for (c = 0; c < p->dim; c++) { lo[c] = p->knots[c][0]; up[c] = p->knots[c][p->ncp[c] + p->degree[c]]; }
  for (l = 0; l < nl; l++)
    for (j = 0; j < 13; j++)
      for (i = 0; i < 13; i++) {
        double uvw[3] = {lo[0] + (up[0] - lo[0]) * (i + 0.5) / 13, lo[1] + (up[1] - lo[1]) * (j + 0.5) / 13,
                         lo[2] + (up[2] - lo[2]) * (l + 0.5) / nl}, G[3][3], h = 1e-6;
        int d, e;
        for (d = 0; d < p->dim; d++) {
          double a[3], b[3], x1[3], x2[3];
          memcpy(a, uvw, sizeof a); memcpy(b, uvw, sizeof b);
          a[d] += h; b[d] -= h;
          deboor_eval(p, a, x1); deboor_eval(p, b, x2);
          for (e = 0; e < p->dim; e++) G[e][d] = (x1[e] - x2[e]) / (2 * h);
        }
        double J = p->dim == 2 ? G[0][0] * G[1][1] - G[0][1] * G[1][0]
                               : G[0][0] * (G[1][1] * G[2][2] - G[1][2] * G[2][1]) - G[0][1] * (G[1][0] * G[2][2] - G[1][2] * G[2][0]) +
                                     G[0][2] * (G[1][0] * G[2][1] - G[1][1] * G[2][0]);
        if (!(J > 0)) return 0;
      }
  return 1;
}

static void test_mfem_files(void **s) {
  static const struct { const char *f; int npatch, shared; } files[] = {
    {REAL "mfem-square-disc-nurbs.mesh", 4, 4}, {REAL "mfem-square-disc-nurbs-patch.mesh", 5, 5},
    {REAL "mfem-beam-quad-nurbs.mesh", 2, 1}, {REAL "mfem-beam-hex-nurbs.mesh", 2, 1},
    {REAL "mfem-3patch-nurbs.mesh", 3, 3}, {REAL "mfem-plus-nurbs.mesh", 5, 4}};
  unsigned f;
  (void)s;
  FILE *probe = fopen(files[0].f, "r");
  if (!probe) { print_message("../shared/data/real not found: MFEM files not checked\n"); return; }
  fclose(probe);
  for (f = 0; f < sizeof files / sizeof files[0]; f++) {
    hv_nurbs_mesh m;
    char err[300];
    int i;
    if (hv_read_mfem_nurbs(files[f].f, &m, err, sizeof err)) { print_error("%s\n", err); fail(); }
    assert_int_equal(m.npatch, files[f].npatch);
    int sh = shared_sides(&m);
    if (sh != files[f].shared) { print_error("%s: %d shared sides, expected %d\n", files[f].f, sh, files[f].shared); fail(); }
    for (i = 0; i < m.npatch; i++) {
      int ns[3], worst;
      size_t tot;
      assert_int_equal(hv_patch_spans(&m.patch[i], ns, &tot), 0);
      hv_result *r = malloc(sizeof(hv_result) * tot);
      assert_int_equal(hv_certify_patch(ws, &m.patch[i], NULL, r, &worst), 0);
      assert_true(sampled_positive(&m.patch[i]));
      assert_int_equal(worst, HV_VALID);
      free(r);
    }
    hv_nurbs_mesh_free(&m);
  }
}

static void expect_mfem_error(const char *file, int line, const char *needle) {
  hv_nurbs_mesh m;
  char err[400], want[300];
  assert_int_equal(hv_read_mfem_nurbs(file, &m, err, sizeof err), HV_EFORMAT);
  snprintf(want, sizeof want, "%s:%d: ", file, line);
  if (strncmp(err, want, strlen(want)) || !strstr(err, needle)) { print_error("got '%s'\n", err); fail(); }
}

/* the collinear patch and its one-ulp neighbour as MFEM files
 * (tools/make_bad_mfem.py): read as given (homogeneous), same verdicts; the
 * CRLF copy reads the same */
static void test_mfem_homogeneous(void **s) {
  static const char *f[3] = {"tests/data/mfem-homog-collinear.mesh", "tests/data/mfem-homog-ulp.mesh",
                             "tests/data/mfem-homog-ulp-crlf.mesh"};
  int i, m;
  (void)s;
  for (i = 0; i < 3; i++) {
    hv_nurbs_mesh nm;
    char err[300];
    hv_result r;
    if (hv_read_mfem_nurbs(f[i], &nm, err, sizeof err)) { print_error("%s\n", err); fail(); }
    assert_int_equal(nm.npatch, 1);
    assert_int_equal(nm.patch[0].homogeneous, 1);
    assert_true(nm.patch[0].xyz[3] == (i ? nextafter(3, 4) : 3)); /* w y of P10 as written */
    if (hv_have_gmp())
      for (m = 0; m < 2; m++) {
        int v = certify1(&nm.patch[0], m ? HV_EXACT_ALWAYS : HV_EXACT_AUTO, &r);
        assert_int_equal(v, i ? HV_VALID : HV_INVALID);
        if (!i) assert_true(r.witness_ref[0] == 0 && r.witness_ref[1] == 0 &&
                            (r.status == HV_ST_DEGENERATE || r.status == HV_ST_TANGLED));
      }
    hv_nurbs_mesh_free(&nm);
  }
}

/* Topology form against MFEM (tools/make_mfem_nurbs_testdata.py, PyMFEM
 * 4.10): MFEM wrote the files and recorded its element transformation at the
 * corners and centre of every element (knot span; MFEM orders them patch by
 * patch, direction 0 fastest); hovalid's patch must give the same points, and
 * its verdict the sign MFEM's det J has.  The 3D files number face interiors
 * in all 8 face orientations; all list edges against the direction of
 * asymmetric knot vectors (MFEM runs those from the lower vertex to the higher). */
static void test_mfem_topology(void **s) {
  /* ninv: hovalid's invalid spans, -1: as MFEM's samples say (clear-cut cases);
   * mfemnc: NC-patch meshes (tools/make_mfem_ncnurbs_testdata.py: MFEM numbered
   * their degrees of freedom; bad2d has a control point moved: MFEM's det J is
   * negative at one sample and, checked by that script, at both witnesses) */
  static const struct { const char *f; int dim, nneg, ninv; } cases[] = {
    {"tests/data/mfem3d/rotated", 3, 0, -1}, {"tests/data/mfem3d/reflected", 3, 72, -1}, {"tests/data/mfem3d/square", 2, 20, -1},
    {"tests/data/mfemnc/nc2d", 2, 0, -1}, {"tests/data/mfemnc/nc2d-b", 2, 0, -1}, {"tests/data/mfemnc/nc3d", 3, 0, -1},
    {"tests/data/mfemnc/nc3d-b", 3, 0, -1}, {"tests/data/mfemnc/nc3d-p1", 3, 0, -1}, {"tests/data/mfemnc/bad2d", 2, 1, 2}};
  int c;
  (void)s;
  for (c = 0; c < (int)(sizeof cases / sizeof cases[0]); c++) {
    char path[200], line[400], err[300];
    hv_nurbs_mesh m;
    int p, e0 = 0, nsample = 0, nneg = 0, ninv = 0, dim = cases[c].dim, npt = dim == 3 ? 9 : 5;
    snprintf(path, sizeof path, "%s.mesh", cases[c].f);
    if (hv_read_mfem_nurbs(path, &m, err, sizeof err)) { print_error("%s\n", err); fail(); }
    assert_int_equal(m.dim, dim);
    snprintf(path, sizeof path, "%s.txt", cases[c].f);
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    for (p = 0; p < m.npatch; p++) {
      const hv_patch *P = &m.patch[p];
      double lo[3][8], hi[3][8];
      int n[3] = {0, 0, 0}, d, i, t, worst;
      size_t tot;
      for (d = 0; d < dim; d++)
        for (i = P->degree[d]; i < P->ncp[d]; i++)
          if (P->knots[d][i] < P->knots[d][i + 1]) { assert_true(n[d] < 8); lo[d][n[d]] = P->knots[d][i]; hi[d][n[d]++] = P->knots[d][i + 1]; }
      assert_int_equal(hv_patch_spans(P, n, &tot), 0);
      hv_result *r = malloc(sizeof(hv_result) * tot);
      assert_non_null(r);
      assert_int_equal(hv_certify_patch(ws, P, NULL, r, &worst), 0);
      for (t = 0; t < (int)tot; t++, e0++) {
        int id[3] = {t % n[0], t / n[0] % n[1], t / (n[0] * n[1])}, q, pos = 0, neg = 0;
        for (q = 0; q < npt; q++) {
          int e;
          double v[8], uvw[3] = {0, 0, 0}, x[3];
          do { assert_non_null(fgets(line, sizeof line, f)); } while (line[0] == '#');
          if (dim == 3) assert_int_equal(sscanf(line, "%d %lf %lf %lf %lf %lf %lf %lf", &e, &v[0], &v[1], &v[2], &v[3], &v[4], &v[5], &v[6]), 8);
          else assert_int_equal(sscanf(line, "%d %lf %lf %lf %lf %lf", &e, &v[0], &v[1], &v[2], &v[3], &v[4]), 6);
          assert_int_equal(e, e0);
          for (d = 0; d < dim; d++) uvw[d] = lo[d][id[d]] + (hi[d][id[d]] - lo[d][id[d]]) * v[d];
          assert_int_equal(hv__patch_eval(P, uvw, x), 0);
          for (d = 0; d < dim; d++)
            if (!(fabs(x[d] - v[dim + d]) <= 1e-10 * (1 + fabs(v[dim + d])))) {
              print_error("%s: MFEM element %d at (%g %g %g): hovalid x%d = %.15g, MFEM %.15g\n", cases[c].f, e0, v[0], v[1], dim == 3 ? v[2] : 0.0, d, x[d], v[dim + d]);
              fail();
            }
          pos += v[2 * dim] > 0; neg += v[2 * dim] < 0;
          nsample++;
        }
        nneg += neg;
        if (r[t].verdict == HV_INVALID) {
          ninv++;
          for (d = 0; d < dim; d++) /* the witness lies in the span */
            assert_true(r[t].witness_ref[d] >= lo[d][id[d]] && r[t].witness_ref[d] <= hi[d][id[d]]);
        }
        if (cases[c].ninv >= 0) {
          if (neg) assert_int_equal(r[t].verdict, HV_INVALID); /* J < 0 at a sample */
          continue;
        }
        assert_true(pos == npt || neg == npt); /* the cases are clear-cut */
        if (r[t].verdict != (pos == npt ? HV_VALID : HV_INVALID)) {
          print_error("%s: MFEM element %d: det J %s, hovalid %s\n", cases[c].f, e0, pos == npt ? "> 0" : "< 0", hv_verdict_name(r[t].verdict));
          fail();
        }
      }
      free(r);
    }
    assert_null(fgets(line, sizeof line, f)); /* every MFEM element was a span */
    fclose(f);
    assert_int_equal(nsample, npt * e0);
    assert_int_equal(nneg, cases[c].nneg);
    if (cases[c].ninv >= 0) assert_int_equal(ninv, cases[c].ninv);
    hv_nurbs_mesh_free(&m);
  }
}

static void test_mfem_bad(void **s) {
  (void)s;
  expect_mfem_error("tests/data/bad/mfem-bad-knots.mesh", 34, "non-decreasing");
  expect_mfem_error("tests/data/bad/mfem-bad-weight.mesh", 41, "weight -1");
  expect_mfem_error("tests/data/bad/mfem-nonnumeric.mesh", 56, "'zero'");
  expect_mfem_error("tests/data/bad/ok-v22.msh", 1, "not an MFEM NURBS mesh");
}

int main(void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(test_extraction_keeps_geometry),
    cmocka_unit_test(test_seed_curve),
    cmocka_unit_test(test_seed_uniform_patch),
    cmocka_unit_test(test_seed_closed_form),
    cmocka_unit_test(test_annulus),
    cmocka_unit_test(test_full_annulus),
    cmocka_unit_test(test_fold),
    cmocka_unit_test(test_bad_patches),
    cmocka_unit_test(test_homogeneous_collinear),
    cmocka_unit_test(test_homogeneous_random),
    cmocka_unit_test(test_tiny_weight),
    cmocka_unit_test(test_patch_arguments),
    cmocka_unit_test(test_mfem_files),
    cmocka_unit_test(test_mfem_homogeneous),
    cmocka_unit_test(test_mfem_bad),
    cmocka_unit_test(test_mfem_topology),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
