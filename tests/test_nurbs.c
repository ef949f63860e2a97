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
  hv_patch p = {2, {2, 1, 0}, {6, 2, 0}, {U0, U1, NULL}, x, NULL};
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
  hv_patch p = {2, {1, 2, 0}, {2, 3, 0}, {U0, U1, NULL}, x, w};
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
  hv_patch p = {2, {1, 2, 0}, {2, 9, 0}, {U0, U1, NULL}, x, w};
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
  hv_patch p = {2, {2, 2, 0}, {4, 4, 0}, {U, U, NULL}, x, NULL};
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
  hv_patch p = {2, {2, 2, 0}, {4, 4, 0}, {U, V, NULL}, x, w};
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

int main(void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(test_extraction_keeps_geometry),
    cmocka_unit_test(test_seed_curve),
    cmocka_unit_test(test_annulus),
    cmocka_unit_test(test_full_annulus),
    cmocka_unit_test(test_fold),
    cmocka_unit_test(test_bad_patches),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
