/* libFuzzer harness: hv_certify on control nets decoded from the input, with
 * soundness invariants checked (abort() on a violation):
 *  (a) exact=auto, exact=always (GMP builds) and exact=never never give valid
 *      and invalid for the same element, and their proved intervals
 *      [jmin_lower, jmin_upper] intersect (each holds the true min J);
 *  (b) jmin_lower <= jmin_upper, no NaN;
 *  (c) valid: jmin_lower >= 0 (> 0 except certify.c's mul_down() underflow
 *      rule, see fuzz_common.h) and jmin_upper > 0; invalid: jmin_upper <= 0;
 *  (d) invalid: witness_ref in the reference element;
 *  (e) exact transformations keep the geometry's sign: a mirror image
 *      (first coordinate negated: J -> -J) is never valid with the original,
 *      and a power-of-two scaling (J -> 2^(n s) J), when exact, never turns
 *      valid into invalid or back;
 *  (f) the same call twice on the same workspace gives the same result bits.
 *
 * Input layout (all bytes optional; missing ones read as 0):
 *  [0] element: shape and order (orders one past the supported ones too)
 *  [1] bits 0-1: 0 Lagrange, 1 Bezier, 2 rational Bezier, 3 Lagrange with
 *      weights (must be HV_EINVAL; then the nodes as Gauss-Lobatto ones); bits 2-4: coordinate mode (below);
 *      bit 5: classify off; bits 6-7: weight mode
 *  [2] scale exponent (int8 * 8), [3] translation (bit 7 on: +-2^(bits 0-5))
 *  [4] power-of-two exponent for (e) (int8 % 61)
 *  then per node and coordinate the bytes of the coordinate mode, then the weights. */
#include "fuzz_common.h"
#include <float.h>

/* ser: the serendipity type of that shape and order (Lagrange kinds only;
 * the Bezier kinds are the complete type's); pyramids have no Bezier form
 * (refused); a pyramid's witness is in the collapsed cube [0,1]^3 */
static const struct { int shape, order, ser; } types[] = {
  {HV_TRI, 1, 0}, {HV_TRI, 2, 0}, {HV_TRI, 3, 0}, {HV_TRI, 4, 0}, {HV_TRI, 5, 0},
  {HV_QUAD, 1, 0}, {HV_QUAD, 2, 0}, {HV_QUAD, 3, 0}, {HV_QUAD, 4, 0},
  {HV_TET, 1, 0}, {HV_TET, 2, 0}, {HV_TET, 3, 0}, {HV_TET, 4, 0}, {HV_TET, 5, 0},
  {HV_HEX, 1, 0}, {HV_HEX, 2, 0}, {HV_HEX, 3, 0}, {HV_HEX, 4, 0},
  {HV_PRISM, 1, 0}, {HV_PRISM, 2, 0}, {HV_PRISM, 3, 0},
  {HV_PYRAMID, 1, 0}, {HV_PYRAMID, 2, 0}, {HV_PYRAMID, 3, 0}, {HV_PYRAMID, 4, 0}, {HV_PYRAMID, 5, 0},
  {HV_QUAD, 2, 1}, {HV_HEX, 2, 1}, {HV_PRISM, 2, 1}, {HV_PYRAMID, 2, 1}};
#define NTYPES ((int)(sizeof types / sizeof types[0]))

typedef struct { const uint8_t *d; size_t n, pos; } cur_t;
static unsigned u8(cur_t *c) { return c->pos < c->n ? c->d[c->pos++] : 0; }
static int s8(cur_t *c) { return (int8_t)u8(c); }
static double f64(cur_t *c) {
  uint64_t b = 0;
  int i;
  for (i = 0; i < 8; i++) b |= (uint64_t)u8(c) << (8 * i);
  double x;
  memcpy(&x, &b, 8);
  return x;
}
static double f32(cur_t *c) {
  uint32_t b = 0;
  int i;
  for (i = 0; i < 4; i++) b |= (uint32_t)u8(c) << (8 * i);
  float x;
  memcpy(&x, &b, 4);
  return x;
}

static const double special[16] = {0, 1, -1, 0.5, NAN, INFINITY, -INFINITY, 1e300, -1e300, 1e-300,
                                   0x1p-1074, DBL_MAX, -0.0, 0x1p-1022, 1.0 / 3, 0x1p-30};

static double coord(cur_t *c, int mode, const int *alpha, int ci, int dim, int order) {
  double L = (double)alpha[ci] / order;
  unsigned b;
  switch (mode) {
  case 0: return f64(c);
  case 1: /* integer lattice, integer moves: exact zeros of J are likely */
    b = u8(c);
    return alpha[ci] + (b < 160 ? 0 : (int)(b % 7) - 3);
  case 2: return L + s8(c) / 512.0;
  case 3:
    b = u8(c);
    return b < 64 ? special[b % 16] : L + ((int)(b % 5) - 2) / 4.0;
  case 4: /* integer lattice, now and then a large jump */
    b = u8(c);
    return alpha[ci] + (b > 200 ? s8(c) : 0);
  case 5: { /* components copied from others: collapsed (repeat) or mirrored (odd permutation) */
    b = u8(c);
    return alpha[(ci + b % dim) % dim] + (b >= 128 ? (int)(b % 3) - 1 : 0);
  }
  case 6: return f32(c);
  default: { /* lattice + a raw mantissa at a small exponent */
    int m = (int)(int16_t)(u8(c) | u8(c) << 8), e = (int)(u8(c) % 60) - 70;
    return L + ldexp(m, e);
  }
  }
}

static double weight(cur_t *c, int mode) {
  static const double ws[16] = {1, 0, -1, NAN, INFINITY, 1e-300, 1e300, 0x1p-1074,
                                0.5, 2, 1e-8, 1e8, -0.0, DBL_MAX, 0x1p-1022, 3};
  unsigned b;
  switch (mode) {
  case 0: return 1 + u8(c) / 64.0;
  case 1: return 1 + u8(c) % 4;
  case 2: return f64(c);
  default: b = u8(c); return b < 96 ? ws[b % 16] : 1 + (b - 96) / 32.0;
  }
}

static hv_workspace *ws;

static int run(const hv_elemtype *t, const double *x, const double *w, int exact, int classify, hv_result *r) {
  hv_options o = fuzz_opts(exact);
  o.classify = classify;
  memset(r, 0xA5, sizeof *r);
  return hv_certify(ws, t, x, w, &o, r);
}

static int decided(const hv_result *r) { return r->verdict == HV_VALID || r->verdict == HV_INVALID; }

static void no_contradiction(const hv_result *a, const hv_result *b, const char *what) {
  FUZZ_CHECK(!(decided(a) && decided(b) && a->verdict != b->verdict), "%s: verdicts %s and %s", what,
             hv_verdict_name(a->verdict), hv_verdict_name(b->verdict));
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  cur_t c = {data, size, 0};
  double x[3 * 64], xs[3 * 64], w[64];
  hv_result ra, rz, rn, r2;
  if (!ws && hv_workspace_new(fuzz_ctx(), &ws)) abort();
  int ti = (int)(u8(&c) % NTYPES);
  unsigned v = u8(&c);
  int kind = v & 3, mode = (v >> 2) & 7, classify = !(v & 32), wmode = v >> 6;
  int sexp = s8(&c) * 8;
  unsigned tb = u8(&c);
  double shift = tb & 128 ? ((tb & 64) ? -1 : 1) * ldexp(1, tb & 63) : 0;
  int p2 = s8(&c) % 61;
  hv_elemtype t = {types[ti].shape, types[ti].order,
                   kind == 0 || kind == 3 ? (types[ti].ser ? HV_SERENDIPITY : HV_LAGRANGE) : HV_BEZIER};
  int dim = hv_shape_dim(t.shape), nn = hv_type_nnodes(&t), i, k;
  int rational = kind >= 2;
  if (nn < 0) { /* an order hovalid lacks: refused, nothing read */
    double dummy[3] = {0, 0, 0};
    FUZZ_CHECK(run(&t, dummy, NULL, HV_EXACT_AUTO, 1, &ra) == HV_EUNSUPPORTED, "unsupported type accepted");
    return 0;
  }
  FUZZ_CHECK(nn <= 64, "%d nodes", nn);
  for (i = 0; i < nn; i++) {
    int alpha[3];
    FUZZ_CHECK(!hv_type_node_lattice(&t, i, alpha), "lattice of node %d", i);
    for (k = 0; k < dim; k++) x[dim * i + k] = ldexp(coord(&c, mode, alpha, k, dim, t.order) + shift, sexp);
  }
  for (i = 0; i < nn; i++) w[i] = weight(&c, wmode);
  const double *wp = rational ? w : NULL;

  int rc = run(&t, x, wp, HV_EXACT_AUTO, classify, &ra);
  if (kind == 3) {
    FUZZ_CHECK(rc == HV_EINVAL, "Lagrange with weights: %d", rc);
    /* the same nodes as Gauss-Lobatto nodes, where a table exists: (b)-(d),
     * every exact mode the same answer (floating point only), mirror (e), (f) */
    hv_elemtype tg = t;
    tg.basis = HV_GAUSS_LOBATTO;
    if (hv_type_nnodes(&tg) != nn) return 0;
    FUZZ_CHECK(run(&tg, x, NULL, HV_EXACT_AUTO, classify, &ra) == 0, "Gauss-Lobatto");
    fuzz_check_result(&ra, t.shape, "Gauss-Lobatto");
    FUZZ_CHECK(ra.exact == 0, "Gauss-Lobatto used GMP");
    FUZZ_CHECK(run(&tg, x, NULL, HV_EXACT_ALWAYS, classify, &rz) == 0, "Gauss-Lobatto always");
    FUZZ_CHECK(!memcmp(&ra, &rz, sizeof ra), "Gauss-Lobatto: exact=always changed the answer");
    memcpy(xs, x, sizeof(double) * dim * nn);
    for (i = 0; i < nn; i++) xs[dim * i] = -xs[dim * i];
    FUZZ_CHECK(run(&tg, xs, NULL, HV_EXACT_AUTO, classify, &r2) == 0, "Gauss-Lobatto mirror");
    fuzz_check_result(&r2, t.shape, "Gauss-Lobatto mirror");
    FUZZ_CHECK(!(ra.verdict == HV_VALID && r2.verdict == HV_VALID), "a Gauss-Lobatto element and its mirror image both valid");
    return 0;
  }
  FUZZ_CHECK(rc == 0, "hv_certify: %s", hv_strerror(rc));
  fuzz_check_result(&ra, t.shape, "auto");
  FUZZ_CHECK(run(&t, x, wp, HV_EXACT_NEVER, classify, &rn) == 0, "exact=never failed");
  fuzz_check_result(&rn, t.shape, "never");
  FUZZ_CHECK(rn.exact == 0, "exact=never used GMP");
  no_contradiction(&ra, &rn, "auto vs never");
  double lo = fmax(ra.jmin_lower, rn.jmin_lower), up = fmin(ra.jmin_upper, rn.jmin_upper);
  if (hv_have_gmp()) {
    FUZZ_CHECK(run(&t, x, wp, HV_EXACT_ALWAYS, classify, &rz) == 0, "exact=always failed");
    fuzz_check_result(&rz, t.shape, "always");
    no_contradiction(&ra, &rz, "auto vs always");
    no_contradiction(&rn, &rz, "never vs always");
    lo = fmax(lo, rz.jmin_lower); up = fmin(up, rz.jmin_upper);
  }
  FUZZ_CHECK(lo <= up, "the modes' proved intervals are disjoint (%s %s order %d%s): auto [%.17g, %.17g] %s, never [%.17g, %.17g] %s, always [%.17g, %.17g] %s",
             hv_type_name(&t), t.basis ? "Bezier" : "Lagrange", t.order, wp ? " rational" : "",
             ra.jmin_lower, ra.jmin_upper, hv_status_name(ra.status), rn.jmin_lower, rn.jmin_upper, hv_status_name(rn.status),
             hv_have_gmp() ? rz.jmin_lower : NAN, hv_have_gmp() ? rz.jmin_upper : NAN, hv_have_gmp() ? hv_status_name(rz.status) : "-");
  /* (f) */
  FUZZ_CHECK(run(&t, x, wp, HV_EXACT_AUTO, classify, &r2) == 0, "second call");
  FUZZ_CHECK(!memcmp(&ra, &r2, sizeof ra), "the same call twice gave different results");
  /* (e) mirror image */
  memcpy(xs, x, sizeof(double) * dim * nn);
  for (i = 0; i < nn; i++) xs[dim * i] = -xs[dim * i];
  FUZZ_CHECK(run(&t, xs, wp, HV_EXACT_AUTO, classify, &r2) == 0, "mirror");
  fuzz_check_result(&r2, t.shape, "mirror");
  FUZZ_CHECK(!(ra.verdict == HV_VALID && r2.verdict == HV_VALID), "an element and its mirror image both valid");
  FUZZ_CHECK(!(ra.status == HV_ST_REVERSED && r2.status == HV_ST_REVERSED), "an element and its mirror image both reversed");
  /* (e) power-of-two scaling, when every coordinate scales exactly */
  int exact_scale = 1;
  for (i = 0; i < dim * nn; i++) {
    xs[i] = ldexp(x[i], p2);
    if (!isfinite(xs[i]) || ldexp(xs[i], -p2) != x[i]) exact_scale = 0;
  }
  if (exact_scale && p2) {
    FUZZ_CHECK(run(&t, xs, wp, HV_EXACT_AUTO, classify, &r2) == 0, "scaled");
    fuzz_check_result(&r2, t.shape, "scaled");
    no_contradiction(&ra, &r2, "original vs scaled by a power of two");
  }
  return 0;
}
