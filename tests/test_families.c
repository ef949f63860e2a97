/* Pyramids and serendipity elements: their control coefficients against an
 * independent evaluation of J from each type's own polynomial space (monomials
 * fitted to the nodes, no Bernstein code, no table of tables_gen.c), in double
 * and exactly; the pyramid's collapsed-cube formula against the chain rule in
 * the reference pyramid's own coordinates; verdicts, witnesses (checked
 * exactly) and closed forms.  VTK's 13-node pyramid (HV_VTK_SERENDIPITY) is
 * not a monomial space: it is evaluated from VTK's shape functions written
 * here as polynomials in the collapsed cube (vtk_pyr13), its nodes found by
 * position.  MFEM's order-2 H1 pyramid (HV_FUENTES) neither: it is evaluated
 * as the Q_2 polynomial of the collapsed cube with its values at the 27 grid
 * points (fuentes_grid: the nodes, the apex on w = 1, and at the middles of
 * the triangular faces the P2 triangle interpolant of the face's six nodes,
 * which conformity with tetrahedra demands; tools/make_mfem_pyramid_testdata.py
 * checks hovalid against MFEM itself).  MFEM's H1Pos pyramids (HV_BERGOT_POS)
 * are evaluated from their control points as B^(p-k)_i(u) B^(p-k)_j(v)
 * B^p_k(w) per lattice point (i, j, k) (pos_q). */
#include "testutil.h"
#include <gmp.h>

static hv_context *ctx;
static hv_workspace *ws;

static int setup(void **s) { (void)s; return hv_context_new(&ctx) || hv_workspace_new(ctx, &ws); }
static void fit_drop(void);
static int teardown(void **s) { (void)s; fit_drop(); hv_workspace_free(ws); hv_context_free(ctx); return 0; }

static const hv_elemtype FAM[] = {
  {HV_PYRAMID, 1, HV_LAGRANGE}, {HV_PYRAMID, 2, HV_LAGRANGE}, {HV_PYRAMID, 3, HV_LAGRANGE},
  {HV_PYRAMID, 4, HV_LAGRANGE}, {HV_PYRAMID, 2, HV_SERENDIPITY}, {HV_QUAD, 2, HV_SERENDIPITY},
  {HV_HEX, 2, HV_SERENDIPITY}, {HV_PRISM, 2, HV_SERENDIPITY},
  /* the orders of issue 9 (complete Lagrange spaces) */
  {HV_TRI, 5, HV_LAGRANGE}, {HV_QUAD, 4, HV_LAGRANGE}, {HV_QUAD, 5, HV_LAGRANGE}, {HV_TET, 5, HV_LAGRANGE},
  {HV_HEX, 4, HV_LAGRANGE}, {HV_PYRAMID, 2, HV_VTK_SERENDIPITY}, {HV_PYRAMID, 2, HV_FUENTES},
  {HV_PYRAMID, 2, HV_BERGOT_POS}, {HV_PYRAMID, 3, HV_BERGOT_POS}, {HV_PYRAMID, 4, HV_BERGOT_POS},
  {HV_PYRAMID, 3, HV_FUENTES}, {HV_PYRAMID, 4, HV_FUENTES},
  /* Gmsh's prisms of orders 3-4 (types 90, 91) */
  {HV_PRISM, 3, HV_LAGRANGE}, {HV_PRISM, 4, HV_LAGRANGE}};
#define NFAM ((int)(sizeof FAM / sizeof FAM[0]))

/* The type's space as terms x^e0 y^e1 z^e2 (boxes, prisms: reference
 * coordinates) or, for pyramids, u^e0 v^e1 w^e2 (1 - w)^e3 in the collapsed
 * cube (Bergot-Cohen-Durufle: (1-w)^max(i,j) u^i v^j w^k, k <= p - max(i,j);
 * the 13-node pyramid without i + j > 2 but (1,2), (2,1)).  MFEM's order-3 H1
 * pyramid (HV_FUENTES, 37 nodes; measured with MFEM: docs/method.md): the
 * order-3 Bergot terms and 7 of the bubbles
 * u^(e0+1) (1-u) v^(e1+1) (1-v) w^(e2+1) (1-w), e0, e1, e2 in {0, 1}, marked
 * e3 = -1 ((0, 0, 1) left out: bubble (0,0,0) minus it is u (1-u) v (1-v)
 * w (1-w)^2, a Bergot function).  Order 4 (77 nodes): the order-4 Bergot
 * terms and 22 of the 27 bubbles, e0, e1, e2 in {0, 1, 2}, without (0, 0, 1)
 * and the four e2 = 2, e0, e1 <= 1 (in the span of the others: the fit's
 * exact Gauss-Jordan would find no pivot if the 77 were dependent). */
static int fam_terms(const hv_elemtype *t, int (*e)[4]) {
  int p = t->order, n = 0, a, b, c;
  int ser = t->basis == HV_SERENDIPITY;
  if (t->basis == HV_VTK_SERENDIPITY) return 13; /* its own functions (vtk_pyr13) */
  if (t->basis == HV_FUENTES && p == 2) return 15; /* Q_2 on its grid values (fuentes_grid) */
  if (t->basis == HV_FUENTES) {
    hv_elemtype bp = {HV_PYRAMID, p, HV_LAGRANGE};
    n = fam_terms(&bp, e);
    for (c = 0; c < p - 1; c++)
      for (b = 0; b < p - 1; b++)
        for (a = 0; a < p - 1; a++)
          if (!(a == 0 && b == 0 && c == 1) && !(c == 2 && a <= 1 && b <= 1)) {
            e[n][0] = a; e[n][1] = b; e[n][2] = c; e[n][3] = -1; n++;
          }
    return n;
  }
  if (t->basis == HV_BERGOT_POS) return hv_type_nnodes(t); /* its own functions (pos_q) */
  for (a = 0; a <= p; a++)
    for (b = 0; b <= p; b++)
      for (c = 0; c <= p; c++) {
        int ok = 0, m = a > b ? a : b, lin = (a == 1) + (b == 1) + (c == 1);
        switch (t->shape) {
        case HV_PYRAMID: ok = c <= p - m && (!ser || a + b <= p || (a + b == p + 1 && (a == 1 || b == 1))); break;
        case HV_QUAD: ok = c == 0 && (!ser || !(a == 2 && b == 2)); break;
        case HV_TRI: ok = c == 0 && a + b <= p; break;
        case HV_HEX: ok = !ser || a + b + c - lin <= 2; break;
        case HV_TET: ok = a + b + c <= p; break;
        case HV_PRISM: ok = ser ? a + b <= 2 && (c <= 1 || a + b <= 1) : a + b <= p; break;
        }
        if (ok) { e[n][0] = a; e[n][1] = b; e[n][2] = c; e[n][3] = t->shape == HV_PYRAMID ? m : 0; n++; }
      }
  return n;
}

/* where a term is evaluated for node i: reference coordinates, or for
 * pyramids the collapsed ones (the apex at (0, 0, 1)) */
static void node_coords(const hv_elemtype *t, int i, mpq_t x[3]) {
  int al[3], k;
  if (hv_type_node_lattice(t, i, al) == HV_EUNSUPPORTED) { /* MFEM's interior dof: collapsed -al / p */
    for (k = 0; k < 3; k++) { mpq_set_si(x[k], -al[k], (unsigned long)t->order); mpq_canonicalize(x[k]); }
    return;
  }
  for (k = 0; k < 3; k++) { mpq_set_si(x[k], al[k], (unsigned long)t->order); mpq_canonicalize(x[k]); }
  if (t->shape == HV_PYRAMID) {
    if (al[2] == t->order) { mpq_set_ui(x[0], 0, 1); mpq_set_ui(x[1], 0, 1); return; }
    mpq_t d; mpq_init(d);
    mpq_set_ui(d, 1, 1); mpq_sub(d, d, x[2]);
    mpq_div(x[0], x[0], d); mpq_div(x[1], x[1], d);
    mpq_clear(d);
  }
}


/* term e at x, differentiated dd times in direction d (dd 0 or 1); for
 * pyramids differentiation in u or v also divides by (1 - w) (the column of
 * the collapsed-cube formula), so all stay polynomials */
static void bubble_q(const int *e, const mpq_t x[3], int d, int dd, mpq_t out);
static void term_q(const hv_elemtype *t, const int *e, const mpq_t x[3], int d, int dd, mpq_t out) {
  mpq_t a, om;
  int k, ex[4] = {e[0], e[1], e[2], e[3]};
  if (e[3] < 0) { bubble_q(e, x, d, dd, out); return; }
  mpq_init(a); mpq_init(om);
  mpq_set_ui(om, 1, 1); mpq_sub(om, om, x[2]);
  mpq_set_ui(out, 1, 1);
  if (dd && d < 2) {
    if (!ex[d]) { mpq_set_ui(out, 0, 1); goto done; }
    mpq_set_ui(a, (unsigned long)ex[d], 1); mpq_mul(out, out, a);
    ex[d]--;
    if (t->shape == HV_PYRAMID) ex[3]--; /* m >= max(i, j) >= 1 here */
  } else if (dd) { /* d / dz of z^e2 (1 - z)^e3 */
    mpq_t b, c2;
    mpq_init(b); mpq_init(c2);
    for (k = 0; k < 2; k++) { qpow(a, x[k], ex[k]); mpq_mul(out, out, a); }
    mpq_set_ui(b, 0, 1);
    if (ex[2]) { qpow(a, x[2], ex[2] - 1); qpow(c2, om, ex[3]); mpq_mul(a, a, c2);
                 mpq_set_ui(c2, (unsigned long)ex[2], 1); mpq_mul(a, a, c2); mpq_add(b, b, a); }
    if (ex[3]) { qpow(a, x[2], ex[2]); qpow(c2, om, ex[3] - 1); mpq_mul(a, a, c2);
                 mpq_set_ui(c2, (unsigned long)ex[3], 1); mpq_mul(a, a, c2); mpq_sub(b, b, a); }
    mpq_mul(out, out, b);
    mpq_clear(b); mpq_clear(c2);
    goto done;
  }
  for (k = 0; k < 3; k++) { qpow(a, x[k], ex[k]); mpq_mul(out, out, a); }
  qpow(a, om, ex[3]); mpq_mul(out, out, a);
done:
  mpq_clear(a); mpq_clear(om);
}

/* t^(n+1) (1 - t) at t, or (dd) its derivative */
static void bub1(int n, const mpq_t t, int dd, mpq_t out) {
  mpq_t a, b;
  mpq_init(a); mpq_init(b);
  if (!dd) { qpow(a, t, n + 1); mpq_set_ui(b, 1, 1); mpq_sub(b, b, t); mpq_mul(out, a, b); }
  else { /* (n+1) t^n - (n+2) t^(n+1) */
    qpow(a, t, n); mpq_set_ui(b, (unsigned long)n + 1, 1); mpq_mul(a, a, b);
    qpow(b, t, n + 1); mpq_set_ui(out, (unsigned long)n + 2, 1); mpq_mul(b, b, out);
    mpq_sub(out, a, b);
  }
  mpq_clear(a); mpq_clear(b);
}

/* MFEM's H1 pyramid's bubble e (fam_terms) at x, or (dd) its derivative column
 * d (d/du and d/dv divided by 1 - w: the w-factor w^(e2+1) (1-w) becomes
 * w^(e2+1)) */
static void bubble_q(const int *e, const mpq_t x[3], int d, int dd, mpq_t out) {
  mpq_t f;
  int k;
  mpq_init(f);
  mpq_set_ui(out, 1, 1);
  for (k = 0; k < 3; k++) {
    if (k == 2 && dd && d < 2) qpow(f, x[2], e[2] + 1);
    else bub1(e[k], x[k], dd && d == k, f);
    mpq_mul(out, out, f);
  }
  mpq_clear(f);
}

/* VTK's 13-node pyramid: its shape functions (vtkQuadraticPyramid::
 * InterpolationFunctions, VTK point order: base corners 0-3, apex 4, the
 * midpoints of edges 01 12 23 30 04 14 24 34) in VTK's parametric coordinates,
 * which are the collapsed cube's (u, v, w); tools/make_vtk_pyr13_testdata.py
 * checks hovalid against VTK itself.  Each is an integer times a product of
 * factors, parsed into a dense polynomial of degree <= 2 in each variable. */
static const struct { int c; const char *f[5]; } VTKP[13] = {
  {1, {"u-1", "v-1", "w-1", "8uvw-2uw+2u-2vw+2v+2w-1"}}, {1, {"u", "v-1", "w-1", "8uvw-2uw+2u-6vw-2v-1"}},
  {1, {"u", "v", "w-1", "8uvw-6uw-2u-6vw-2v+6w+3"}}, {1, {"v", "u-1", "w-1", "8uvw-6uw-2u-2vw+2v-1"}},
  {1, {"w", "2w-1"}}, {-4, {"u", "u-1", "v-1", "w-1", "2vw-w+1"}}, {-4, {"u", "v", "v-1", "w-1", "2uw-w-1"}},
  {-4, {"u", "v", "u-1", "w-1", "2vw-w-1"}}, {-4, {"v", "u-1", "v-1", "w-1", "2uw-w+1"}},
  {-4, {"w", "u-1", "v-1", "w-1"}}, {4, {"u", "w", "v-1", "w-1"}}, {-4, {"u", "v", "w", "w-1"}},
  {4, {"v", "w", "u-1", "w-1"}}};
/* VTK point k's position, in units of 1/2 on hovalid's corner pyramid */
static const int VTKPOS[13][3] = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}, {0, 0, 2}, {1, 0, 0}, {2, 1, 0},
                                  {1, 2, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
typedef struct { long long c[3][3][3]; } poly3; /* c[a][b][k]: u^a v^b w^k */

static void poly_parse(const char *s, poly3 *P) {
  memset(P, 0, sizeof *P);
  while (*s) {
    int sg = 1, co = 0, dig = 0, e[3] = {0, 0, 0};
    if (*s == '+' || *s == '-') sg = *s++ == '-' ? -1 : 1;
    while (*s >= '0' && *s <= '9') { co = 10 * co + (*s++ - '0'); dig = 1; }
    if (!dig) co = 1;
    while (*s == 'u' || *s == 'v' || *s == 'w') e[*s++ - 'u']++;
    P->c[e[0]][e[1]][e[2]] += sg * co;
  }
}

static void poly_mul(const poly3 *A, const poly3 *B, poly3 *R) {
  int a, b, k, x, y, z;
  poly3 T;
  memset(&T, 0, sizeof T);
  for (a = 0; a < 3; a++) for (b = 0; b < 3; b++) for (k = 0; k < 3; k++) {
    if (!A->c[a][b][k]) continue;
    for (x = 0; x < 3; x++) for (y = 0; y < 3; y++) for (z = 0; z < 3; z++) {
      if (!B->c[x][y][z]) continue;
      assert_true(a + x <= 2 && b + y <= 2 && k + z <= 2);
      T.c[a + x][b + y][k + z] += A->c[a][b][k] * B->c[x][y][z];
    }
  }
  *R = T;
}

/* VTK function k (VTK order), or (dd) its derivative column d: d/du and d/dv
 * divided by 1 - w (exactly: the remainder is asserted 0), d/dw */
static void vtk_poly(int k, int d, int dd, poly3 *P) {
  int i, a, b, c;
  poly3 F;
  memset(P, 0, sizeof *P);
  P->c[0][0][0] = VTKP[k].c;
  for (i = 0; i < 5 && VTKP[k].f[i]; i++) { poly_parse(VTKP[k].f[i], &F); poly_mul(P, &F, P); }
  if (!dd) return;
  memset(&F, 0, sizeof F);
  for (a = 0; a < 3; a++) for (b = 0; b < 3; b++) for (c = 0; c < 3; c++) {
    int e[3] = {a, b, c};
    if (!e[d]) continue;
    e[d]--;
    F.c[e[0]][e[1]][e[2]] += (long long)(d == 0 ? a : d == 1 ? b : c) * P->c[a][b][c];
  }
  *P = F;
  if (d == 2) return;
  for (a = 0; a < 3; a++) for (b = 0; b < 3; b++) { /* q_k = sum_(i <= k) p_i, p = (1 - w) q */
    long long s = 0;
    for (c = 0; c < 3; c++) { s += F.c[a][b][c]; P->c[a][b][c] = c < 2 ? s : 0; }
    assert_true(s == 0);
  }
}

static void poly_eval_q(const poly3 *P, const mpq_t x[3], mpq_t out) {
  int a, b, c;
  mpq_t t, p;
  mpq_init(t); mpq_init(p);
  mpq_set_ui(out, 0, 1);
  for (a = 0; a < 3; a++) for (b = 0; b < 3; b++) for (c = 0; c < 3; c++) {
    if (!P->c[a][b][c]) continue;
    mpq_set_si(t, P->c[a][b][c], 1);
    qpow(p, x[0], a); mpq_mul(t, t, p);
    qpow(p, x[1], b); mpq_mul(t, t, p);
    qpow(p, x[2], c); mpq_mul(t, t, p);
    mpq_add(out, out, t);
  }
  mpq_clear(t); mpq_clear(p);
}

/* the Gmsh-order node of VTK point k, by position */
static int vtk_node(const hv_elemtype *t, int k) {
  int i, al[3];
  for (i = 0; i < 13; i++) {
    hv_type_node_lattice(t, i, al);
    if (al[0] == VTKPOS[k][0] && al[1] == VTKPOS[k][1] && al[2] == VTKPOS[k][2]) return i;
  }
  fail();
  return -1;
}

/* MFEM's order-2 H1 pyramid: the value of coordinate c at the collapsed grid
 * point (a, b, k) / 2, from the nodes.  Node positions in units of 1/4 on the
 * corner pyramid: the lattice points' doubled, the interior node (1, 1, 2). */
static void fuentes_pos(const hv_elemtype *t, int i, int q[3]) {
  int al[3], k;
  if (hv_type_node_lattice(t, i, al) == HV_EUNSUPPORTED) { q[0] = q[1] = 1; q[2] = 2; return; }
  for (k = 0; k < 3; k++) q[k] = 2 * al[k];
}
static int fuentes_node(const hv_elemtype *t, int x, int y, int z) {
  int i, q[3];
  for (i = 0; i < 15; i++) { fuentes_pos(t, i, q); if (q[0] == x && q[1] == y && q[2] == z) return i; }
  return -1;
}
static void fuentes_grid(const hv_elemtype *t, const double *xyz, int nc, int a, int b, int k, int c, mpq_t out) {
  int i, m;
  mpq_t tmp;
  if (k == 2) a = b = 0; /* w = 1: the apex */
  i = fuentes_node(t, a * (2 - k), b * (2 - k), 2 * k);
  if (i >= 0) { mpq_set_d(out, xyz[i * nc + c]); return; }
  /* the middle of a triangular face (w = 1/2): xi = (B0 + B1) / 4 + apex / 2 */
  assert_true(k == 1 && ((a != 1) != (b != 1)));
  {
    int B0[2] = {a != 1 ? a / 2 : 0, a != 1 ? 0 : b / 2}, B1[2] = {a != 1 ? a / 2 : 1, a != 1 ? 1 : b / 2};
    /* P2 on the triangle B0 B1 apex at barycentrics (1/4, 1/4, 1/2) */
    int nd[5] = {fuentes_node(t, 4 * B0[0], 4 * B0[1], 0), fuentes_node(t, 4 * B1[0], 4 * B1[1], 0),
                 fuentes_node(t, 2 * (B0[0] + B1[0]), 2 * (B0[1] + B1[1]), 0),
                 fuentes_node(t, 2 * B0[0], 2 * B0[1], 2), fuentes_node(t, 2 * B1[0], 2 * B1[1], 2)};
    static const int num[5] = {-1, -1, 2, 4, 4}; /* eighths */
    mpq_init(tmp);
    mpq_set_ui(out, 0, 1);
    for (m = 0; m < 5; m++) {
      assert_true(nd[m] >= 0);
      mpq_set_d(tmp, xyz[nd[m] * nc + c]);
      { mpq_t f; mpq_init(f); mpq_set_si(f, num[m], 8); mpq_mul(tmp, tmp, f); mpq_clear(f); }
      mpq_add(out, out, tmp);
    }
    mpq_clear(tmp);
  }
}

/* the Q_2 grid function (a, b, k) of the collapsed cube at x, or (dd) its
 * derivative column d (d/du, d/dv divided by 1 - w, which every grid
 * function of w but the top one carries: the top layer is the apex, whose
 * u and v derivatives cancel) */
static void grid1(int a, const mpq_t t, int dd, int div, mpq_t out) {
  mpq_t s, h;
  mpq_init(s); mpq_init(h);
  mpq_set_ui(h, 1, 2);
  /* l0 = 2 (t - 1/2)(t - 1), l1 = -4 t (t - 1), l2 = 2 t (t - 1/2) */
  if (div) { /* l0 / (1 - t) = 1 - 2t, l1 / (1 - t) = 4t (a < 2 only) */
    mpq_set(s, t); mpq_mul_2exp(s, s, a ? 2 : 1);
    if (a) mpq_set(out, s); else { mpq_set_ui(out, 1, 1); mpq_sub(out, out, s); }
  } else if (!dd) {
    mpq_set_ui(s, 1, 1);
    if (a == 0) { mpq_sub(out, t, h); mpq_sub(s, t, s); mpq_mul(out, out, s); mpq_mul_2exp(out, out, 1); }
    else if (a == 1) { mpq_sub(s, t, s); mpq_mul(out, t, s); mpq_mul_2exp(out, out, 2); mpq_neg(out, out); }
    else { mpq_sub(out, t, h); mpq_mul(out, out, t); mpq_mul_2exp(out, out, 1); }
  } else { /* l0' = 4t - 3, l1' = 4 - 8t, l2' = 4t - 1 */
    mpq_set(s, t); mpq_mul_2exp(s, s, 2);
    if (a == 0) { mpq_set_ui(h, 3, 1); mpq_sub(out, s, h); }
    else if (a == 1) { mpq_set_ui(h, 4, 1); mpq_mul_2exp(s, s, 1); mpq_sub(out, h, s); }
    else { mpq_set_ui(h, 1, 1); mpq_sub(out, s, h); }
  }
  mpq_clear(s); mpq_clear(h);
}
static void grid_q(int j, const mpq_t x[3], int d, int dd, mpq_t out) {
  int e[3] = {j % 3, j / 3 % 3, j / 9}, k;
  mpq_t f;
  mpq_init(f);
  mpq_set_ui(out, 1, 1);
  if (dd && d < 2 && e[2] == 2) { mpq_set_ui(out, 0, 1); mpq_clear(f); return; } /* the apex layer: cancels */
  for (k = 0; k < 3; k++) {
    grid1(e[k], x[k], dd && k == d, dd && d < 2 && k == 2, f);
    mpq_mul(out, out, f);
  }
  mpq_clear(f);
}

/* C(n, i) t^i (1 - t)^(n - i), or (dd) its derivative */
static void bern1_q(int n, int i, const mpq_t t, int dd, mpq_t out) {
  mpq_t a, b, om;
  mpq_init(a); mpq_init(b); mpq_init(om);
  mpq_set_ui(om, 1, 1); mpq_sub(om, om, t);
  if (!dd) { qpow(a, t, i); qpow(b, om, n - i); mpq_mul(out, a, b); }
  else {
    mpq_set_ui(out, 0, 1);
    if (i > 0) { qpow(a, t, i - 1); qpow(b, om, n - i); mpq_mul(a, a, b); mpq_set_ui(b, (unsigned long)i, 1); mpq_mul(a, a, b); mpq_add(out, out, a); }
    if (i < n) { qpow(a, t, i); qpow(b, om, n - i - 1); mpq_mul(a, a, b); mpq_set_ui(b, (unsigned long)(n - i), 1); mpq_mul(a, a, b); mpq_sub(out, out, a); }
  }
  { unsigned long c = 1; int k; for (k = 1; k <= i; k++) c = c * (unsigned long)(n - i + k) / (unsigned long)k;
    mpq_set_ui(a, c, 1); mpq_mul(out, out, a); }
  mpq_clear(a); mpq_clear(b); mpq_clear(om);
}

/* MFEM's H1Pos pyramid function of node j at collapsed x, or (dd) its
 * derivative column d (d/du, d/dv divided by 1 - w: B^p_k(w) / (1 - w) =
 * C(p, k) w^k (1 - w)^(p-k-1) for k < p; the apex's function has none) */
static void pos_q(const hv_elemtype *t, int j, const mpq_t x[3], int d, int dd, mpq_t out) {
  int al[3], p = t->order, n, k;
  mpq_t f;
  hv_type_node_lattice(t, j, al);
  n = p - al[2];
  mpq_init(f);
  if (dd && d < 2 && n == 0) { mpq_set_ui(out, 0, 1); mpq_clear(f); return; }
  bern1_q(n, al[0], x[0], dd && d == 0, out);
  bern1_q(n, al[1], x[1], dd && d == 1, f); mpq_mul(out, out, f);
  if (dd && d < 2) { mpq_set_ui(f, 1, 1);
    { mpq_t a, om; mpq_init(a); mpq_init(om); mpq_set_ui(om, 1, 1); mpq_sub(om, om, x[2]);
      qpow(a, x[2], al[2]); mpq_mul(f, f, a); qpow(a, om, p - al[2] - 1); mpq_mul(f, f, a);
      { unsigned long c = 1; for (k = 1; k <= al[2]; k++) c = c * (unsigned long)(p - al[2] + k) / (unsigned long)k;
        mpq_set_ui(a, c, 1); mpq_mul(f, f, a); }
      mpq_clear(a); mpq_clear(om); } }
  else bern1_q(p, al[2], x[2], dd && d == 2, f);
  mpq_mul(out, out, f);
  mpq_clear(f);
}

/* The interpolant of the nodes (nc coordinates each) in the type's own terms
 * (fam_terms), exactly: nm terms, coefficient of term j for coordinate c at
 * C[j * nc + c].  Free with fit_free. */
typedef struct { int nm, nc, e[128][4]; mpq_t *C; } fit_t;

static void fit_q(const hv_elemtype *t, const double *xyz, int nc, fit_t *F) {
  int nm = fam_terms(t, F->e), W = nm + nc, i, j, k, c;
  mpq_t *V, f, tmp, y[3];
  assert_int_equal(nm, hv_type_nnodes(t));
  F->nm = nm; F->nc = nc;
  if (t->basis == HV_VTK_SERENDIPITY) { /* no fit: C holds the nodes, VTK order */
    F->C = malloc(sizeof(mpq_t) * (size_t)(nm * nc));
    for (k = 0; k < nm; k++)
      for (c = 0; c < nc; c++) { mpq_init(F->C[k * nc + c]); mpq_set_d(F->C[k * nc + c], xyz[vtk_node(t, k) * nc + c]); }
    return;
  }
  if (t->basis == HV_BERGOT_POS) { /* no fit: C holds the control points */
    F->C = malloc(sizeof(mpq_t) * (size_t)(nm * nc));
    for (k = 0; k < nm * nc; k++) { mpq_init(F->C[k]); mpq_set_d(F->C[k], xyz[k]); }
    return;
  }
  if (t->basis == HV_FUENTES && t->order == 2) { /* no fit: C holds the 27 grid values */
    F->nm = 27;
    F->C = malloc(sizeof(mpq_t) * (size_t)(27 * nc));
    for (k = 0; k < 27; k++)
      for (c = 0; c < nc; c++) { mpq_init(F->C[k * nc + c]); fuentes_grid(t, xyz, nc, k % 3, k / 3 % 3, k / 9, c, F->C[k * nc + c]); }
    return;
  }
  V = malloc(sizeof(mpq_t) * (size_t)(nm * W));
  mpq_init(f); mpq_init(tmp);
  for (k = 0; k < 3; k++) mpq_init(y[k]);
  for (i = 0; i < nm * W; i++) mpq_init(V[i]);
  for (i = 0; i < nm; i++) {
    node_coords(t, i, y);
    for (j = 0; j < nm; j++) term_q(t, F->e[j], (const mpq_t *)y, 0, 0, V[i * W + j]);
    for (c = 0; c < nc; c++) mpq_set_d(V[i * W + nm + c], xyz[i * nc + c]);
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
  F->C = malloc(sizeof(mpq_t) * (size_t)(nm * nc));
  for (j = 0; j < nm; j++)
    for (c = 0; c < nc; c++) { mpq_init(F->C[j * nc + c]); mpq_div(F->C[j * nc + c], V[j * W + nm + c], V[j * W + j]); }
  for (i = 0; i < nm * W; i++) mpq_clear(V[i]);
  for (k = 0; k < 3; k++) mpq_clear(y[k]);
  free(V); mpq_clear(f); mpq_clear(tmp);
}

static void fit_free(fit_t *F) {
  int i;
  for (i = 0; i < F->nm * F->nc; i++) mpq_clear(F->C[i]);
  free(F->C);
}

/* coordinate c of the interpolant at x, or (dd = 1) its derivative column in
 * direction d (term_q's: divided by 1 - w in u and v for pyramids) */
static void fit_eval(const hv_elemtype *t, const fit_t *F, const mpq_t x[3], int c, int d, int dd, mpq_t out) {
  int j;
  mpq_t tmp;
  mpq_init(tmp);
  mpq_set_ui(out, 0, 1);
  for (j = 0; j < F->nm; j++) {
    if (t->basis == HV_VTK_SERENDIPITY) { poly3 P; vtk_poly(j, d, dd, &P); poly_eval_q(&P, x, tmp); }
    else if (t->basis == HV_FUENTES && t->order == 2) grid_q(j, x, d, dd, tmp);
    else if (t->basis == HV_BERGOT_POS) pos_q(t, j, x, d, dd, tmp);
    else term_q(t, F->e[j], x, d, dd, tmp);
    mpq_mul(tmp, tmp, F->C[j * F->nc + c]);
    mpq_add(out, out, tmp);
  }
  mpq_clear(tmp);
}

/* the last element's fit, kept: one exact 125 x 125 solve per hex125, not per point */
static struct { hv_elemtype t; double xyz[HV__MAXNODES * 3]; fit_t F; int have; } last_fit;

static const fit_t *fit_cached(const hv_elemtype *t, const double *xyz) {
  int n = hv_shape_dim(t->shape), nn = hv_type_nnodes(t);
  if (last_fit.have && !memcmp(&last_fit.t, t, sizeof *t) &&
      !memcmp(last_fit.xyz, xyz, sizeof(double) * (size_t)(nn * n))) return &last_fit.F;
  if (last_fit.have) fit_free(&last_fit.F);
  last_fit.t = *t;
  memcpy(last_fit.xyz, xyz, sizeof(double) * (size_t)(nn * n));
  fit_q(t, xyz, n, &last_fit.F);
  last_fit.have = 1;
  return &last_fit.F;
}

static void fit_drop(void) {
  if (last_fit.have) fit_free(&last_fit.F);
  last_fit.have = 0;
}

/* exact J at x (collapsed coordinates for pyramids): the interpolant of the
 * nodes in the type's own terms, then det of its derivative columns */
static void direct_j_q(const hv_elemtype *t, const double *xyz, const mpq_t x[3], mpq_t out) {
  int n = hv_shape_dim(t->shape), i, c, d;
  mpq_t f, tmp, G[3][3];
  const fit_t *Fp = fit_cached(t, xyz);
  mpq_init(f); mpq_init(tmp);
  for (c = 0; c < n; c++)
    for (d = 0; d < n; d++) { mpq_init(G[c][d]); fit_eval(t, Fp, x, c, d, 1, G[c][d]); }
  if (n == 2) {
    mpq_mul(out, G[0][0], G[1][1]); mpq_mul(tmp, G[0][1], G[1][0]); mpq_sub(out, out, tmp);
  } else {
    int perm[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};
    mpq_set_ui(out, 0, 1);
    for (i = 0; i < 6; i++) {
      mpq_mul(f, G[0][perm[i][0]], G[1][perm[i][1]]); mpq_mul(f, f, G[2][perm[i][2]]);
      if (i < 3) mpq_add(out, out, f); else mpq_sub(out, out, f);
    }
  }
  for (c = 0; c < n; c++) for (d = 0; d < n; d++) mpq_clear(G[c][d]);
  mpq_clear(f); mpq_clear(tmp);
}

static double direct_j(const hv_elemtype *t, const double *xyz, const double *xd) {
  mpq_t x[3], r;
  int k;
  for (k = 0; k < 3; k++) { mpq_init(x[k]); mpq_set_d(x[k], xd[k]); }
  mpq_init(r);
  direct_j_q(t, xyz, (const mpq_t *)x, r);
  double v = mpq_get_d(r);
  for (k = 0; k < 3; k++) mpq_clear(x[k]);
  mpq_clear(r);
  return v;
}

/* The pyramid's J in its reference coordinates (xi, eta, zeta), zeta < 1, by
 * the chain rule on the rational shape functions xi^i eta^j zeta^k
 * (1 - zeta)^(m - i - j) (double): checks the collapsed-cube formula itself */
static double pyramid_j_chain(const hv_elemtype *t, const double *xyz, const double *r) {
  int nm, j, c, d;
  double G[3][3];
  fit_t F;
  fit_q(t, xyz, 3, &F); /* the same coefficients, used through the rational functions */
  nm = F.nm;
  for (c = 0; c < 3; c++)
    for (d = 0; d < 3; d++) {
      double s = 0;
      for (j = 0; j < nm; j++) {
        int a = F.e[j][0], b = F.e[j][1], k = F.e[j][2], q = F.e[j][3] - a - b;
        double om = 1 - r[2], g;
        if (d == 0) g = a ? a * pow(r[0], a - 1) * pow(r[1], b) * pow(r[2], k) * pow(om, q) : 0;
        else if (d == 1) g = b ? b * pow(r[0], a) * pow(r[1], b - 1) * pow(r[2], k) * pow(om, q) : 0;
        else g = pow(r[0], a) * pow(r[1], b) *
                 ((k ? k * pow(r[2], k - 1) * pow(om, q) : 0) - (q ? q * pow(r[2], k) * pow(om, q - 1) : 0));
        s += mpq_get_d(F.C[j * 3 + c]) * g;
      }
      G[c][d] = s;
    }
  fit_free(&F);
  return G[0][0] * (G[1][1] * G[2][2] - G[1][2] * G[2][1]) - G[0][1] * (G[1][0] * G[2][2] - G[1][2] * G[2][0]) +
         G[0][2] * (G[1][0] * G[2][1] - G[1][1] * G[2][0]);
}

/* a random element: the reference nodes through a random affine map, plus
 * noise eps on every node */
static void make_fam(const hv_elemtype *t, double eps, double *xyz) { make_element(t, eps, xyz); }

/* a random point: reference coordinates, or collapsed ones for pyramids */
static void rand_pt(const hv_elemtype *t, double *x) {
  if (t->shape == HV_PYRAMID) { x[0] = rng_unit(); x[1] = rng_unit(); x[2] = rng_unit(); }
  else random_point(t->shape, x);
}

/* VTK's pyramid functions as written here: 1 at their own node and 0 at the
 * others (the apex direction w = 1 included), a partition of unity; and on
 * the same nodes the element is not Gmsh's 13-node pyramid: J differs */
static void test_vtk_pyr13_functions(void **s) {
  const hv_elemtype tv = {HV_PYRAMID, 2, HV_VTK_SERENDIPITY}, tg = {HV_PYRAMID, 2, HV_SERENDIPITY};
  int k, j, c, ndiff = 0, rep;
  mpq_t x[3], val, sum;
  (void)s;
  for (c = 0; c < 3; c++) mpq_init(x[c]);
  mpq_init(val); mpq_init(sum);
  for (k = 0; k < 13; k++) { /* node k: (u, v, w) = (xi, eta) / (1 - zeta), zeta */
    int z = VTKPOS[k][2];
    mpq_set_si(x[2], z, 2); mpq_canonicalize(x[2]);
    for (c = 0; c < 2; c++) {
      if (z == 2) mpq_set_si(x[c], 1, 3); /* the apex: any direction */
      else { mpq_set_si(x[c], VTKPOS[k][c], 2 - z); mpq_canonicalize(x[c]); }
    }
    for (j = 0; j < 13; j++) {
      poly3 P;
      vtk_poly(j, 0, 0, &P);
      poly_eval_q(&P, (const mpq_t *)x, val);
      assert_int_equal(mpq_cmp_si(val, j == k, 1), 0);
    }
  }
  mpq_set_si(x[0], 2, 7); mpq_set_si(x[1], 5, 11); mpq_set_si(x[2], 3, 13);
  mpq_set_ui(sum, 0, 1);
  for (j = 0; j < 13; j++) { poly3 P; vtk_poly(j, 0, 0, &P); poly_eval_q(&P, (const mpq_t *)x, val); mpq_add(sum, sum, val); }
  assert_int_equal(mpq_cmp_si(sum, 1, 1), 0);
  for (rep = 0; rep < 5; rep++) {
    double xyz[13 * 3];
    mpq_t a, b;
    make_fam(&tv, 0.1, xyz);
    mpq_init(a); mpq_init(b);
    direct_j_q(&tv, xyz, (const mpq_t *)x, a);
    direct_j_q(&tg, xyz, (const mpq_t *)x, b);
    ndiff += !mpq_equal(a, b);
    mpq_clear(a); mpq_clear(b);
  }
  assert_int_equal(ndiff, 5);
  for (c = 0; c < 3; c++) mpq_clear(x[c]);
  mpq_clear(val); mpq_clear(sum);
}

static void test_space_dimensions(void **s) {
  int i, e[128][4];
  (void)s;
  for (i = 0; i < NFAM; i++) assert_int_equal(fam_terms(&FAM[i], e), hv_type_nnodes(&FAM[i]));
  { hv_elemtype t; /* Gmsh numbers and names */
    static const int g[] = {7, 14, 118, 119, 19, 16, 17, 18, 25, 37, 38, 31, 93, HV_TYPE_VTK_PYR13,
                            HV_TYPE_MFEM_PYR15, HV_TYPE_MFEM_POS_PYR14, HV_TYPE_MFEM_POS_PYR30,
                            HV_TYPE_MFEM_POS_PYR55, HV_TYPE_MFEM_PYR37, HV_TYPE_MFEM_PYR77, 90, 91};
    static const char *nm[] = {"pyr5", "pyr14", "pyr30", "pyr55", "pyr13", "quad8", "hex20", "prism15",
                               "tri21", "quad25", "quad36", "tet56", "hex125", "pyr13vtk", "pyr15mfem",
                               "pyr14pos", "pyr30pos", "pyr55pos", "pyr37mfem", "pyr77mfem", "prism40", "prism75"};
    assert_int_equal((int)(sizeof g / sizeof g[0]), NFAM);
    for (i = 0; i < NFAM; i++) {
      assert_int_equal(hv_type_from_gmsh(g[i], &t), 0);
      assert_int_equal(t.shape, FAM[i].shape); assert_int_equal(t.order, FAM[i].order);
      assert_int_equal(t.basis, FAM[i].basis);
      assert_string_equal(hv_type_name(&t), nm[i]);
    }
  }
  { /* a name only for a type hovalid certifies: {HV_PYRAMID, 2, HV_GAUSS_LOBATTO}
     * was "pyr15mfem", {HV_PYRAMID, 2, HV_BEZIER} "pyr14", {HV_HEX, 4,
     * HV_GAUSS_LOBATTO} "hex125" before it had a table, none of them certified
     * then (the loop: named exactly when hv_type_nnodes > 0) */
    int sh, o, b;
    for (sh = 0; sh <= 7; sh++)
      for (o = 0; o <= 6; o++)
        for (b = 0; b <= 8; b++) {
          hv_elemtype u = {sh, o, b};
          const char *nm = hv_type_name(&u);
          if ((strcmp(nm, "?") != 0) != (hv_type_nnodes(&u) > 0)) {
            print_error("{%d, %d, %d}: named '%s', hv_type_nnodes %d\n", sh, o, b, nm, hv_type_nnodes(&u));
            fail();
          }
        }
    hv_elemtype g2 = {HV_PYRAMID, 2, HV_GAUSS_LOBATTO}, g3 = {HV_PYRAMID, 3, HV_GAUSS_LOBATTO},
                g4 = {HV_PYRAMID, 4, HV_GAUSS_LOBATTO}, t4 = {HV_TET, 4, HV_GAUSS_LOBATTO};
    assert_string_equal(hv_type_name(&g2), "?");
    assert_string_equal(hv_type_name(&g3), "pyr37mfem");
    assert_string_equal(hv_type_name(&g4), "pyr77mfem");
    assert_string_equal(hv_type_name(&t4), "tet35");
  }
  { /* no Bezier pyramids, no rational serendipity */
    hv_elemtype b = {HV_PYRAMID, 2, HV_BEZIER};
    double x[14 * 3] = {0}, w[14];
    hv_result r;
    int i2;
    for (i2 = 0; i2 < 14; i2++) w[i2] = 1;
    assert_int_equal(hv_type_nnodes(&b), HV_EUNSUPPORTED);
    assert_int_equal(hv_certify(ws, &b, x, NULL, NULL, &r), HV_EUNSUPPORTED);
    hv_elemtype q8 = {HV_QUAD, 2, HV_SERENDIPITY};
    assert_int_equal(hv_certify(ws, &q8, x, w, NULL, &r), HV_EINVAL);
  }
}

/* the float coefficients' Bernstein sum is J (double evaluation) */
static void test_sum_equals_direct(void **s) {
  int ti, rep, q;
  (void)s;
  for (ti = 0; ti < NFAM; ti++) {
    const hv_elemtype *t = &FAM[ti];
    const hv__plan *pl = hv__plan_find(ctx, t, 0);
    assert_non_null(pl);
    for (rep = 0; rep < 4; rep++) {
      double xyz[HV__MAXNODES * 3], N[2000], err, scale, x[3], lam[HV__MAXF][4];
      double *work = malloc(sizeof(double) * hv__jacobian_work(pl));
      int sexp;
      assert_true(pl->jsp.n <= 2000);
      make_fam(t, 0.05, xyz);
      assert_int_equal(hv__jacobian_d(pl, 1, xyz, NULL, N, &err, &scale, &sexp, work), 0);
      scale = ldexp(scale, sexp);
      for (q = 0; q < 6; q++) {
        rand_pt(t, x);
        point_lambda(pl, x, lam);
        double jb = hv__space_eval(ctx, &pl->jsp, N, lam) * scale, jd = direct_j(t, xyz, x);
        assert_close(jb, jd, 1e-9);
        if (t->shape == HV_PYRAMID && t->basis != HV_VTK_SERENDIPITY && t->basis != HV_FUENTES &&
            t->basis != HV_BERGOT_POS && x[2] < 0.99) {
          double r[3] = {x[0] * (1 - x[2]), x[1] * (1 - x[2]), x[2]};
          assert_close(pyramid_j_chain(t, xyz, r), jd, 1e-7);
        }
      }
      /* measured (J ~ 1): 1e-14 (pyr5) to 1.2e-6 (pyr55: the P4 pyramid's conversion has
       * denominator 139968 and large entries), and 8e-5 on hex125 (den 46656: its
       * control net amplifies the nodes' noise) */
      /* (pyr77mfem: 3.6e-4, the noise of 0.05 amplified alike) */
      if (!(err > 0 && err * scale < ((pl->nnodes == 125 && t->shape == HV_HEX) || pl->nnodes == 77 ? 1e-3 : 1e-5))) { print_error("%s: err %g\n", hv_type_name(t), err * scale); fail(); }
      free(work);
    }
  }
}

/* the exact (GMP) coefficients' Bernstein sum is exactly J at rational
 * points, the apex directions (w = 1) included */
static void test_exact_at_rational_points(void **s) {
  int ti, q;
  (void)s;
  for (ti = 0; ti < NFAM; ti++) {
    const hv_elemtype *t = &FAM[ti];
    const hv__plan *pl = hv__plan_find(ctx, t, 0);
    size_t zw = hv__jacobian_zwork(pl), i;
    mpz_t *Z = malloc(sizeof(mpz_t) * (zw + (size_t)pl->jsp.n));
    double xyz[HV__MAXNODES * 3];
    int zexp, k;
    for (i = 0; i < zw + (size_t)pl->jsp.n; i++) mpz_init(Z[i]);
    make_fam(t, 0.05, xyz);
    hv__jacobian_z(pl, 1, xyz, NULL, Z + zw, Z, &zexp);
    for (q = 0; q < 3; q++) {
      mpq_t x[3], sum, direct;
      for (k = 0; k < 3; k++) mpq_init(x[k]);
      mpq_set_ui(x[0], 1 + q, 5); mpq_set_ui(x[1], 1, 3); mpq_set_ui(x[2], q == 2 ? 1 : 2, q == 2 ? 1 : 7);
      if (t->shape != HV_PYRAMID && q == 2) mpq_set_ui(x[2], 1, 9);
      if (hv_shape_dim(t->shape) == 2) mpq_set_ui(x[2], 0, 1);
      for (k = 0; k < 3; k++) mpq_canonicalize(x[k]);
      mpq_init(sum); mpq_init(direct);
      exact_net_at(ctx, pl, Z + zw, zexp, (const mpq_t *)x, sum);
      direct_j_q(t, xyz, (const mpq_t *)x, direct);
      if (!mpq_equal(sum, direct)) {
        print_error("%s: exact Bernstein sum %g != exact direct J %g\n", hv_type_name(t), mpq_get_d(sum), mpq_get_d(direct));
        fail();
      }
      for (k = 0; k < 3; k++) mpq_clear(x[k]);
      mpq_clear(sum); mpq_clear(direct);
    }
    for (i = 0; i < zw + (size_t)pl->jsp.n; i++) mpz_clear(Z[i]);
    free(Z);
  }
}

/* verdicts on curved elements: a witness has J <= 0 exactly, a valid
 * element's sampled J is above its lower bound, and the arithmetic mode does
 * not change the status */
static void test_verdicts(void **s) {
  int ti, rep, q, nvalid = 0, ninvalid = 0;
  (void)s;
  for (ti = 0; ti < NFAM; ti++) {
    const hv_elemtype *t = &FAM[ti];
    int v0 = nvalid, i0 = ninvalid;
    rng_state = 0x9e3779b97f4a7c15ull + 0x10001ull * (uint64_t)ti; /* each type's draws: not the list's */
    for (rep = 0; rep < 12; rep++) {
      double xyz[HV__MAXNODES * 3], x[3];
      hv_result r, r2;
      hv_options o;
      /* (the complete types of issue 9, order 4-5, and the P4 pyramid: noise /
       * p, else all of them tangle for some draws) */
      const int hi = (t->basis == HV_LAGRANGE && (t->shape != HV_PYRAMID || t->order >= 4)) ||
                     (t->basis == HV_FUENTES && t->order >= 3); /* (its interior dofs lie close together) */
      /* (MFEM's P4 pyramid tangles at a noise of 0.005 already: its 27
       * interior dofs are 1/4 apart, its conversion's entries up to 4e4 / 46656) */
      const double eps = t->basis == HV_FUENTES && t->order == 4 ? 0.0004 + 0.0004 * rep
                         : (0.02 + 0.03 * rep) / (hi ? t->order : 1);
      make_fam(t, eps, xyz);
      assert_int_equal(hv_certify(ws, t, xyz, NULL, NULL, &r), 0);
      hv_options_default(&o); o.exact = HV_EXACT_ALWAYS;
      assert_int_equal(hv_certify(ws, t, xyz, NULL, &o, &r2), 0);
      assert_int_equal(r.verdict, r2.verdict);
      assert_int_equal(r.status, r2.status);
      assert_true(r.verdict == HV_VALID || r.verdict == HV_INVALID);
      if (r.verdict == HV_INVALID) {
        mpq_t w[3], j;
        int k;
        ninvalid++;
        for (k = 0; k < 3; k++) { mpq_init(w[k]); mpq_set_d(w[k], r.witness_ref[k]); }
        mpq_init(j);
        direct_j_q(t, xyz, (const mpq_t *)w, j);
        assert_true(mpq_sgn(j) <= 0); /* exactly, at the exact dyadic witness */
        assert_true(r.jmin_upper <= 0);
        for (k = 0; k < 3; k++) mpq_clear(w[k]);
        mpq_clear(j);
      } else {
        nvalid++;
        assert_true(r.jmin_lower > 0);
      }
      for (q = 0; q < 20; q++) {
        rand_pt(t, x);
        assert_true(direct_j(t, xyz, x) >= r.jmin_lower - 1e-12 * (1 + fabs(r.jmin_lower)));
      }
    }
    /* each curved type: a valid element and an invalid one (the pyr5's
     * noise of at most 0.35 does not tangle it) */
    if (t->order > 1 && !(nvalid > v0 && ninvalid > i0)) {
      print_error("%s: %d valid, %d invalid\n", hv_type_name(t), nvalid - v0, ninvalid - i0);
      fail();
    }
  }
  assert_true(nvalid > 10 && ninvalid > 10); /* both verdicts were exercised */
}

/* MFEM's H1_3D_P3 / P4 pyramids (HV_GAUSS_LOBATTO, the 37 / 77 dofs of HV_FUENTES at
 * MFEM's Gauss-Lobatto positions, src/gl.c).  MFEM's node positions
 * (H1_FuentesPyramidElement; g the Gauss-Lobatto points of [0, 1]): on the
 * base (g[a], g[b], 0); on a triangular face with vertices V0 V1 V2 and
 * barycentric lattice indices n0 n1 n2, sum g[n_i] V_i / sum g[n_i]; interior
 * dof -(i, j, k) at the collapsed point (g[i], g[j], g[k]).  Returned in
 * collapsed coordinates. */
static void gl_pyr_node(int p, int basis, int i, double *x) {
  const hv_elemtype t = {HV_PYRAMID, p, HV_FUENTES};
  /* Gauss-Lobatto: the roots of P_p'; closed Gauss-Legendre (MFEM's ClosedGL,
   * p = 3): 0, 1 and the midpoints of the Gauss-Legendre points 1/2 -+
   * sqrt(15)/10, 1/2 */
  const double r = basis == HV_CLOSED_GL ? sqrt(15.0) / 10 : p == 3 ? 1 / sqrt(5.0) : sqrt(3.0 / 7);
  const double g3[4] = {0, (1 - r) / 2, (1 + r) / 2, 1}, g4[5] = {0, (1 - r) / 2, 0.5, (1 + r) / 2, 1};
  const double gc[4] = {0, ((0.5 - r) + 0.5) / 2, (0.5 + (0.5 + r)) / 2, 1};
  const double *g = basis == HV_CLOSED_GL ? gc : p == 3 ? g3 : g4;
  int al[3], a, b, c, n[3], d, k;
  double V[3][3] = {{0}}, X[3] = {0, 0, 0}, s;
  if (hv_type_node_lattice(&t, i, al) == HV_EUNSUPPORTED) {
    for (k = 0; k < 3; k++) x[k] = g[-al[k]];
    return;
  }
  a = al[0]; b = al[1]; c = al[2];
  if (c == p) { x[0] = x[1] = 0; x[2] = 1; return; }
  if (c == 0) { x[0] = g[a]; x[1] = g[b]; x[2] = 0; return; }
  V[2][2] = 1; /* the apex */
  if (b == 0) { V[1][0] = 1; n[0] = p - a - c; n[1] = a; }
  else if (a == 0) { V[1][1] = 1; n[0] = p - b - c; n[1] = b; }
  else if (a == p - c) { V[0][0] = 1; V[1][0] = V[1][1] = 1; n[0] = p - b - c; n[1] = b; }
  else { assert_true(b == p - c); V[0][1] = 1; V[1][0] = V[1][1] = 1; n[0] = p - a - c; n[1] = a; }
  n[2] = c;
  s = g[n[0]] + g[n[1]] + g[n[2]];
  for (d = 0; d < 3; d++) { for (k = 0; k < 3; k++) X[d] += g[n[k]] * V[k][d]; X[d] /= s; }
  x[0] = X[0] / (1 - X[2]); x[1] = X[1] / (1 - X[2]); x[2] = X[2];
}

/* An equispaced MFEM pyramid E (HV_FUENTES, order 3 or 4, its own terms: fit_eval)
 * sampled at the Gauss-Lobatto nodes is the same map up to the rounding of
 * the samples: the float net of src/gl.c (with its proved error) sums to E's
 * J at random points, and the GL element gets E's verdict (or is undecided,
 * HV_ST_INEXACT, never the other verdict), brackets containing E's min J,
 * witnesses where E's J <= 0 (to the samples' rounding), the same answer with
 * --exact=always (no exact net exists); and with J = 0 at a vertex it is
 * never valid. */
static void gl_pyramid(int p, int basis) {
  const hv_elemtype t = {HV_PYRAMID, p, HV_FUENTES}, tg = {HV_PYRAMID, p, basis};
  const hv__plan *pl = hv__plan_find(ctx, &tg, 0);
  const int nn = p * p * p + 3 * p + 1;
  /* (the P4 pyramid: smaller noise, see test_verdicts) */
  const double e0 = p == 3 ? 0.002 : 0.0002;
  int rep, i, c, q, nv = 0, ni = 0, nu = 0;
  assert_non_null(pl);
  assert_int_equal(hv_type_nnodes(&tg), nn);
  assert_string_equal(hv_type_name(&tg), p == 3 ? "pyr37mfem" : "pyr77mfem");
  rng_state = p == 3 ? 0x5eed37ull : 0x5eed77ull;
  for (rep = 0; rep < 24; rep++) {
    double E[77 * 3], G[77 * 3], Q[126 * 3], xb[125 * 3], delta[3], err, x[3], lam[HV__MAXF][4];
    double *N = malloc(sizeof(double) * (size_t)pl->jsp.n), *work = malloc(sizeof(double) * hv__jacobian_work(pl));
    hv_result re, rg, ra;
    hv_options o;
    int shift;
    const fit_t *F;
    make_fam(&t, (e0 + e0 * rep) * (rep == 23 ? 0 : 1), E);
    if (rep == 23) for (c = 0; c < 3; c++) for (i = 1; i < nn; i++) /* J = 0 at vertex 0: pull its neighbours in */
      if (i == 1 || i == 3 || i == 4) E[i * 3 + c] = E[c] + 1e-3 * (E[i * 3 + c] - E[c]);
    F = fit_cached(&t, E);
    for (i = 0; i < nn; i++) {
      mpq_t y[3], v;
      double xn[3];
      gl_pyr_node(p, basis, i, xn);
      for (c = 0; c < 3; c++) { mpq_init(y[c]); mpq_set_d(y[c], xn[c]); }
      mpq_init(v);
      for (c = 0; c < 3; c++) { fit_eval(&t, F, (const mpq_t *)y, c, 0, 0, v); G[i * 3 + c] = mpq_get_d(v); }
      for (c = 0; c < 3; c++) mpq_clear(y[c]);
      mpq_clear(v);
    }
    /* the net: within err of E's J (both maps agree to the samples' rounding) */
    assert_int_equal(hv__gl_net(pl, hv__gl_find(p == 3 ? HV_TYPE_MFEM_PYR37 : HV_TYPE_MFEM_PYR77, tg.basis), G, Q, delta, &shift, xb), 0);
    assert_int_equal(hv__net_d(pl, Q, delta, N, &err, work), 0);
    assert_true(err > 0);
    for (q = 0; q < 8; q++) {
      double sc = ldexp(hv__scale0(pl, 0), -shift), jg, jd;
      rand_pt(&t, x);
      point_lambda(pl, x, lam);
      jg = hv__space_eval(ctx, &pl->jsp, N, lam) * sc;
      jd = direct_j(&t, E, x);
      if (!(fabs(jg - jd) <= err * sc + 1e-9 * (1 + fabs(jd)))) { print_error("rep %d: net %g, J %g, err %g\n", rep, jg, jd, err * sc); fail(); }
    }
    free(N); free(work);
    assert_int_equal(hv_certify(ws, &t, E, NULL, NULL, &re), 0);
    assert_int_equal(hv_certify(ws, &tg, G, NULL, NULL, &rg), 0);
    assert_int_equal(rg.exact, 0);
    hv_options_default(&o); o.exact = HV_EXACT_ALWAYS;
    assert_int_equal(hv_certify(ws, &tg, G, NULL, &o, &ra), 0);
    assert_int_equal(ra.verdict, rg.verdict); assert_int_equal(ra.status, rg.status);
    if (rep == 23) { assert_int_not_equal(re.verdict, HV_VALID); assert_int_not_equal(rg.verdict, HV_VALID); continue; }
    if (rg.verdict == HV_UNDECIDED) { assert_int_equal(rg.status, HV_ST_INEXACT); nu++; continue; }
    assert_int_equal(rg.verdict, re.verdict);
    {
      double tol = 1e-9 * (fabs(re.jmin_lower) + fabs(re.jmin_upper) + 1e-300);
      assert_true(rg.jmin_lower <= re.jmin_upper + tol && re.jmin_lower <= rg.jmin_upper + tol);
      if (rg.verdict == HV_VALID) { nv++; assert_true(rg.jmin_lower > 0); }
      else { ni++; assert_true(rg.jmin_upper <= 0); assert_true(direct_j(&t, E, rg.witness_ref) <= tol); }
    }
  }
  print_message("%s pyramid P%d: valid %d, invalid %d, undecided %d\n", basis == HV_CLOSED_GL ? "closed GL" : "GL", p, nv, ni, nu);
  assert_true(nv >= 3 && ni >= 3);
}
static void test_gl_pyramid(void **s) {
  hv_elemtype c4 = {HV_PYRAMID, 4, HV_CLOSED_GL}, c3 = {HV_TET, 3, HV_CLOSED_GL}, t4 = {HV_TET, 4, HV_CLOSED_GL};
  (void)s;
  gl_pyramid(3, HV_GAUSS_LOBATTO); gl_pyramid(4, HV_GAUSS_LOBATTO); gl_pyramid(3, HV_CLOSED_GL);
  assert_int_equal(hv_type_nnodes(&c4), HV_EUNSUPPORTED); /* (closed GL: order 3 only) */
  assert_int_equal(hv_type_nnodes(&t4), HV_EUNSUPPORTED);
  assert_int_equal(hv_type_nnodes(&c3), 20); /* (tests/test_gl.c tests it) */
}

/* A straight pyramid over a planar base: x = B(u, v) (1 - w) + A w with B the
 * bilinear base and A the apex at height h gives J = h J_B(u, v) for every w
 * (x_u / (1 - w) = B_u, x_v / (1 - w) = B_v, x_w = A - B): the pyramid's
 * verdict and bounds are the base quadrilateral's, times h. */
static void test_linear_pyramid_is_its_base(void **s) {
  int rep, valid = 0, invalid = 0;
  (void)s;
  for (rep = 0; rep < 200; rep++) {
    double q[8], pyr[15], h = 0.5 + rng_unit();
    int i;
    static const double sq[8] = {0, 0, 1, 0, 1, 1, 0, 1};
    for (i = 0; i < 8; i++) q[i] = sq[i] + 0.6 * rng_sym();
    for (i = 0; i < 4; i++) { pyr[3 * i] = q[2 * i]; pyr[3 * i + 1] = q[2 * i + 1]; pyr[3 * i + 2] = 0; }
    pyr[12] = 3 * rng_sym(); pyr[13] = 3 * rng_sym(); pyr[14] = h; /* the apex anywhere above */
    hv_elemtype tq = {HV_QUAD, 1, HV_LAGRANGE}, tp = {HV_PYRAMID, 1, HV_LAGRANGE};
    hv_result rq, rp;
    hv_options o;
    hv_options_default(&o); o.exact = HV_EXACT_ALWAYS;
    assert_int_equal(hv_certify(ws, &tq, q, NULL, &o, &rq), 0);
    assert_int_equal(hv_certify(ws, &tp, pyr, NULL, &o, &rp), 0);
    assert_int_equal(rq.verdict, rp.verdict);
    if (rq.verdict == HV_VALID) {
      valid++;
      /* the bounds enclose h * min J_B */
      assert_true(rp.jmin_lower <= h * rq.jmin_upper * (1 + 1e-12));
      assert_true(rp.jmin_upper >= h * rq.jmin_lower * (1 - 1e-12));
    } else invalid++;
  }
  assert_true(valid > 20 && invalid > 20);
}

/* A serendipity element is the complete element whose extra nodes are the
 * serendipity map there: written so (dyadic nodes, so the extra nodes are
 * exact doubles), both must get the same verdict and overlapping bounds. */
static void test_serendipity_is_complete(void **s) {
  static const struct { int ser, full; } pairs[] = {{16, 10}, {17, 12}, {18, 13}, {19, 14}};
  int pi, rep;
  (void)s;
  for (pi = 0; pi < 4; pi++) {
    hv_elemtype ts, tf;
    assert_int_equal(hv_type_from_gmsh(pairs[pi].ser, &ts), 0);
    assert_int_equal(hv_type_from_gmsh(pairs[pi].full, &tf), 0);
    int ns = hv_type_nnodes(&ts), nf = hv_type_nnodes(&tf), n = hv_shape_dim(ts.shape), i, c, k;
    for (rep = 0; rep < 10; rep++) {
      double xs[HV__MAXNODES * 3], xf[HV__MAXNODES * 3];
      hv_result rs, rf;
      /* dyadic nodes: multiples of 2^-6 */
      make_fam(&ts, 0.04 + 0.04 * rep, xs);
      for (i = 0; i < ns * n; i++) xs[i] = ldexp(nearbyint(ldexp(xs[i], 6)), -6);
      /* the complete element's nodes: the serendipity map at its lattice points
       * (nodes common to both are the same points: Gmsh numbers them first) */
      mpq_t y[3], tmp, val;
      fit_t F;
      fit_q(&ts, xs, n, &F);
      for (k = 0; k < 3; k++) mpq_init(y[k]);
      mpq_init(tmp); mpq_init(val);
      for (i = 0; i < nf; i++) {
        node_coords(&tf, i, y);
        for (c = 0; c < n; c++) {
          fit_eval(&ts, &F, (const mpq_t *)y, c, 0, 0, val);
          xf[i * n + c] = mpq_get_d(val);
          mpq_set_d(tmp, xf[i * n + c]);
          assert_true(mpq_equal(tmp, val)); /* exact: dyadic */
          if (i < ns) assert_true(xf[i * n + c] == xs[i * n + c]);
        }
      }
      fit_free(&F);
      for (k = 0; k < 3; k++) mpq_clear(y[k]);
      mpq_clear(tmp); mpq_clear(val);
      assert_int_equal(hv_certify(ws, &ts, xs, NULL, NULL, &rs), 0);
      assert_int_equal(hv_certify(ws, &tf, xf, NULL, NULL, &rf), 0);
      assert_int_equal(rs.verdict, rf.verdict);
      assert_int_equal(rs.status, rf.status);
      assert_true(rs.jmin_lower <= rf.jmin_upper && rf.jmin_lower <= rs.jmin_upper);
    }
  }
}

/* translating by 1e6 and scaling by 2^-40 keep every verdict; J scales by 2^-40n */
static void test_invariance(void **s) {
  int ti, rep, i;
  (void)s;
  for (ti = 0; ti < NFAM; ti++) {
    const hv_elemtype *t = &FAM[ti];
    int nn = hv_type_nnodes(t), n = hv_shape_dim(t->shape);
    for (rep = 0; rep < 6; rep++) {
      double x[HV__MAXNODES * 3], xt[HV__MAXNODES * 3], xs[HV__MAXNODES * 3];
      hv_result r, rt, rs;
      make_fam(t, 0.03 + 0.05 * rep, x);
      for (i = 0; i < nn * n; i++) { xt[i] = x[i] + 1e6; xs[i] = ldexp(x[i], -40); }
      assert_int_equal(hv_certify(ws, t, x, NULL, NULL, &r), 0);
      assert_int_equal(hv_certify(ws, t, xt, NULL, NULL, &rt), 0);
      assert_int_equal(hv_certify(ws, t, xs, NULL, NULL, &rs), 0);
      assert_int_equal(r.verdict, rs.verdict);
      assert_int_equal(r.status, rs.status);
      assert_true(r.verdict == rt.verdict || rt.verdict == HV_UNDECIDED); /* the translation rounds */
      if (r.verdict == HV_VALID) assert_close(ldexp(rs.jmin_lower, 40 * n), r.jmin_lower, 1e-6);
    }
  }
}

/* ---- mirroring (hv_mirror_perm, for --fix-reversed) ---- */

/* For every Gmsh type hovalid certifies, Lagrange and Bezier (rational too):
 * the permutation is an involution; the mirrored element has J(xi) =
 * -J_orig(S xi) (S swaps xi_1, xi_2), checked pointwise for the complete
 * Lagrange types; a valid element mirrored is reversed and back again; an
 * element reflected in space (x -> -x: reversed everywhere) and then
 * mirrored is valid again with min J bounds that bracket the same minimum as
 * the original's. */
static void test_mirror(void **s) {
  int g, ntypes = 0, nflip = 0;
  (void)s;
  for (g = 1; g < HV__NGMSH; g++) { /* Gmsh's types and hovalid's own (200-204) */
    hv_elemtype t;
    int perm[128], nn, n, i, k, b;
    if (hv_type_from_gmsh(g, &t)) continue;
    nn = hv_type_nnodes(&t); n = hv_shape_dim(t.shape);
    assert_int_equal(hv_mirror_perm(g, perm, 128), nn);
    assert_int_equal(hv_mirror_perm(g, perm, nn - 1), HV_EINVAL);
    assert_int_equal(hv_mirror_perm(g, NULL, 128), HV_EINVAL);
    ntypes++;
    for (i = 0; i < nn; i++) { assert_true(perm[i] >= 0 && perm[i] < nn); assert_int_equal(perm[perm[i]], i); }
    for (b = 0; b < 3; b++) { /* Lagrange, Bezier, rational Bezier */
      hv_elemtype tb = t;
      int rep;
      if (b && (t.basis == HV_SERENDIPITY || t.shape == HV_PYRAMID)) break; /* Lagrange nodes only */
      if (b) tb.basis = HV_BEZIER;
      for (rep = 0; rep < 4; rep++) {
        double x[128 * 3], m[128 * 3], rf[128 * 3], w[128], wm[128];
        hv_result r0, rm, rr;
        make_element(&t, 0.01 + 0.02 * rep, x);
        for (i = 0; i < nn; i++) { w[i] = 0.5 + rng_unit(); }
        for (i = 0; i < nn; i++) {
          wm[i] = w[perm[i]];
          for (k = 0; k < n; k++) { m[i * n + k] = x[perm[i] * n + k]; rf[i * n + k] = k ? m[i * n + k] : -m[i * n + k]; }
        }
        const double *W = b == 2 ? w : NULL, *WM = b == 2 ? wm : NULL;
        assert_int_equal(hv_certify(ws, &tb, x, W, NULL, &r0), 0);
        assert_int_equal(hv_certify(ws, &tb, m, WM, NULL, &rm), 0);
        assert_int_equal(hv_certify(ws, &tb, rf, WM, NULL, &rr), 0);
        if (r0.status == HV_ST_OK) assert_int_equal(rm.status, HV_ST_REVERSED);
        if (r0.status == HV_ST_REVERSED) assert_int_equal(rm.status, HV_ST_OK);
        nflip += r0.status == HV_ST_OK || r0.status == HV_ST_REVERSED;
        /* the mirror of the reflection has the original's J values: same verdict,
         * and both [lower, upper] contain the same min J */
        assert_int_equal(rr.verdict, r0.verdict);
        assert_int_equal(rr.status, r0.status);
        if (r0.verdict != HV_UNDECIDED) {
          assert_true(rr.jmin_lower <= r0.jmin_upper * (1 + 1e-12) + 1e-300);
          assert_true(r0.jmin_lower <= rr.jmin_upper * (1 + 1e-12) + 1e-300);
        }
        if (b == 0 && t.basis == HV_LAGRANGE && t.shape != HV_PYRAMID) { /* pointwise, from the interpolant */
          int q;
          for (q = 0; q < 5; q++) {
            double xi[3] = {0, 0, 0}, sx[3];
            random_point(t.shape, xi);
            sx[0] = xi[1]; sx[1] = xi[0]; sx[2] = xi[2];
            double jm = direct_jac(&t, m, xi), jo = direct_jac(&t, x, sx);
            /* the double monomial fit of testutil.h loses digits with the order
             * (its Vandermonde matrix): measured 1.2e-8 on hex125 */
            if (fabs(jm + jo) > (nn > 64 ? 1e-7 : 1e-9) * (1 + fabs(jo))) {
              print_error("%s: jm %.17g, -jo %.17g\n", hv_type_name(&t), jm, -jo);
              fail();
            }
          }
        }
      }
    }
  }
  { /* surfaces: n0 is the element's own corner normal, which the mirror turns
     * over too: n . n0 keeps its values, and the verdict stays (the header says so) */
    for (g = 1; g < 141; g++) {
      hv_elemtype t;
      int perm[128], nn, i, rep;
      if (hv_type_from_gmsh(g, &t) || hv_shape_dim(t.shape) != 2) continue;
      nn = hv_type_nnodes(&t);
      assert_int_equal(hv_mirror_perm(g, perm, 128), nn);
      for (rep = 0; rep < 3; rep++) {
        double x2[128 * 2], x[128 * 3], m[128 * 3];
        hv_result r0, rm;
        make_element(&t, 0.01 + 0.05 * rep, x2);
        for (i = 0; i < nn; i++) {
          x[3 * i] = x2[2 * i]; x[3 * i + 1] = x2[2 * i + 1];
          x[3 * i + 2] = 0.3 * x2[2 * i] * x2[2 * i] - 0.2 * x2[2 * i + 1];
        }
        for (i = 0; i < nn; i++) memcpy(m + 3 * i, x + 3 * perm[i], sizeof(double) * 3);
        assert_int_equal(hv_certify_surface(ws, &t, x, NULL, &r0), 0);
        assert_int_equal(hv_certify_surface(ws, &t, m, NULL, &rm), 0);
        assert_int_equal(rm.verdict, r0.verdict);
        assert_int_equal(rm.status, r0.status);
      }
    }
  }
  assert_int_equal(hv_mirror_perm(15, (int[1]){0}, 1), HV_EUNSUPPORTED); /* a point */
  assert_true(ntypes >= 24); /* every family: tri/quad/tet/hex/prism/pyramid, serendipity */
  assert_true(nflip > 100);
}

/* ---- surfaces ---- */

static const hv_elemtype SURF[] = {
  {HV_TRI, 1, HV_LAGRANGE}, {HV_TRI, 2, HV_LAGRANGE}, {HV_TRI, 3, HV_LAGRANGE}, {HV_TRI, 4, HV_LAGRANGE},
  {HV_QUAD, 1, HV_LAGRANGE}, {HV_QUAD, 2, HV_LAGRANGE}, {HV_QUAD, 3, HV_LAGRANGE}, {HV_QUAD, 2, HV_SERENDIPITY},
  {HV_TRI, 5, HV_LAGRANGE}, {HV_QUAD, 4, HV_LAGRANGE}, {HV_QUAD, 5, HV_LAGRANGE}};
#define NSURF ((int)(sizeof SURF / sizeof SURF[0]))

/* exact n . n0 at x for a surface element (3 coordinates per node): the
 * interpolant of each coordinate in the type's own terms, n = x_xi x x_eta */
static void surface_s_q(const hv_elemtype *t, const double *xyz, const mpq_t x[3], const double *n0, mpq_t out) {
  int c, d;
  mpq_t tmp, G[3][2], nv[3];
  fit_t F;
  fit_q(t, xyz, 3, &F);
  mpq_init(tmp);
  for (c = 0; c < 3; c++) mpq_init(nv[c]);
  for (c = 0; c < 3; c++)
    for (d = 0; d < 2; d++) { mpq_init(G[c][d]); fit_eval(t, &F, x, c, d, 1, G[c][d]); }
  for (c = 0; c < 3; c++) { /* n_c = G[c+1][0] G[c+2][1] - G[c+2][0] G[c+1][1] */
    int a = (c + 1) % 3, b = (c + 2) % 3;
    mpq_mul(nv[c], G[a][0], G[b][1]); mpq_mul(tmp, G[b][0], G[a][1]); mpq_sub(nv[c], nv[c], tmp);
  }
  mpq_set_ui(out, 0, 1);
  for (c = 0; c < 3; c++) { mpq_set_d(tmp, n0[c]); mpq_mul(tmp, tmp, nv[c]); mpq_add(out, out, tmp); }
  for (c = 0; c < 3; c++) for (d = 0; d < 2; d++) mpq_clear(G[c][d]);
  for (c = 0; c < 3; c++) mpq_clear(nv[c]);
  fit_free(&F);
  mpq_clear(tmp);
}

/* A planar element in z = 0 as a surface: n = (0, 0, J) and n0 = (0, 0, A),
 * so n . n0 = A J: the same verdict as the 2D element (A > 0 here) and the
 * bounds times A; rotated into 3D, still the same verdict. */
static void test_surface_embedded(void **s) {
  int ti, rep, nv = 0, ni = 0;
  (void)s;
  for (ti = 0; ti < NSURF; ti++) {
    const hv_elemtype *t = &SURF[ti];
    int nn = hv_type_nnodes(t), i, c;
    const hv__plan *pl = hv__plan_find_surface(ctx, t);
    rng_state = 0x9e3779b97f4a7c15ull + 0x10001ull * (uint64_t)ti; /* each type's draws: not the list's */
    assert_non_null(pl);
    for (rep = 0; rep < 12; rep++) {
      double x2[HV__MAXNODES * 2], x3[HV__MAXNODES * 3], xr[HV__MAXNODES * 3], n0[3], R[3][3];
      hv_result r2, r3, rr;
      make_element(t, 0.03 + 0.04 * rep, x2);
      for (i = 0; i < nn; i++) { x3[3 * i] = x2[2 * i]; x3[3 * i + 1] = x2[2 * i + 1]; x3[3 * i + 2] = 0; }
      assert_int_equal(hv_certify(ws, t, x2, NULL, NULL, &r2), 0);
      assert_int_equal(hv_certify_surface(ws, t, x3, NULL, &r3), 0);
      assert_int_equal(hv__surface_normal(pl, x3, n0), 0);
      assert_true(n0[0] == 0 && n0[1] == 0 && n0[2] > 0);
      assert_int_equal(r2.verdict, r3.verdict);
      assert_int_equal(r2.status, r3.status);
      { /* both enclose A min J (the two bounds come from different nets: a tolerance) */
        double up = n0[2] * r2.jmin_upper, lo = n0[2] * r2.jmin_lower;
        assert_true(r3.jmin_lower <= up + 1e-9 * fabs(up));
        assert_true(r3.jmin_upper >= lo - 1e-9 * fabs(lo));
      }
      if (r2.verdict == HV_VALID) nv++; else ni++;
      { /* a rotation (Rodrigues, random axis and angle) */
        double ax[3] = {rng_sym(), rng_sym(), rng_sym()}, an = 3 * rng_sym(), l;
        l = sqrt(ax[0] * ax[0] + ax[1] * ax[1] + ax[2] * ax[2]);
        for (c = 0; c < 3; c++) ax[c] /= l;
        double co = cos(an), si = sin(an);
        for (i = 0; i < 3; i++)
          for (c = 0; c < 3; c++) {
            double k = (i == c ? co : 0) + (1 - co) * ax[i] * ax[c];
            if (i != c) { int o = 3 - i - c; double sg = ((i + 1) % 3 == c) ? -1 : 1; k += sg * si * ax[o]; }
            R[i][c] = k;
          }
        for (i = 0; i < nn; i++)
          for (c = 0; c < 3; c++) xr[3 * i + c] = R[c][0] * x3[3 * i] + R[c][1] * x3[3 * i + 1] + R[c][2] * x3[3 * i + 2];
        assert_int_equal(hv_certify_surface(ws, t, xr, NULL, &rr), 0);
        assert_int_equal(rr.verdict, r2.verdict);
      }
    }
  }
  assert_true(nv > 10 && ni > 10);
}

/* curved surface elements: witnesses have n . n0 <= 0 exactly, sampled
 * values are above the lower bound, exact = always agrees */
static void test_surface_verdicts(void **s) {
  int ti, rep, q, nv = 0, ni = 0;
  (void)s;
  for (ti = 0; ti < NSURF; ti++) {
    const hv_elemtype *t = &SURF[ti];
    const hv__plan *pl = hv__plan_find_surface(ctx, t);
    int nn = hv_type_nnodes(t), i, c;
    for (rep = 0; rep < 12; rep++) {
      double x[HV__MAXNODES * 3], n0[3], xi[3];
      hv_result r, r2;
      hv_options o;
      for (i = 0; i < nn; i++) { /* a bent element: z = bump, then noise */
        int al[3];
        hv_type_node_lattice(t, i, al);
        double u = al[0] / (double)t->order, v = al[1] / (double)t->order;
        x[3 * i] = u; x[3 * i + 1] = v; x[3 * i + 2] = 0.8 * (u * u - v * v);
        for (c = 0; c < 3; c++) x[3 * i + c] += (0.02 + 0.04 * rep) * rng_sym();
      }
      assert_int_equal(hv_certify_surface(ws, t, x, NULL, &r), 0);
      hv_options_default(&o); o.exact = HV_EXACT_ALWAYS;
      assert_int_equal(hv_certify_surface(ws, t, x, &o, &r2), 0);
      assert_int_equal(r.verdict, r2.verdict);
      assert_int_equal(r.status, r2.status);
      assert_int_equal(hv__surface_normal(pl, x, n0), 0);
      if (r.verdict == HV_INVALID) {
        mpq_t w[3], sv;
        ni++;
        for (c = 0; c < 3; c++) { mpq_init(w[c]); mpq_set_d(w[c], r.witness_ref[c]); }
        mpq_init(sv);
        surface_s_q(t, x, (const mpq_t *)w, n0, sv);
        assert_true(mpq_sgn(sv) <= 0);
        for (c = 0; c < 3; c++) mpq_clear(w[c]);
        mpq_clear(sv);
      } else {
        assert_int_equal(r.verdict, HV_VALID);
        nv++;
      }
      for (q = 0; q < 10; q++) {
        mpq_t w[3], sv;
        random_point(t->shape, xi);
        for (c = 0; c < 3; c++) { mpq_init(w[c]); mpq_set_d(w[c], xi[c]); }
        mpq_init(sv);
        surface_s_q(t, x, (const mpq_t *)w, n0, sv);
        assert_true(mpq_get_d(sv) >= r.jmin_lower - 1e-12 * (1 + fabs(r.jmin_lower)));
        for (c = 0; c < 3; c++) mpq_clear(w[c]);
        mpq_clear(sv);
      }
    }
  }
  assert_true(nv > 10 && ni > 10);
}

/* A curved triangle whose three vertices lie on one line (C = (0,0) between
 * A = (-1,0) and B = (1,0), the edge AB a half-circle-like arc over them, CA
 * and CB bulging into it: a valid P2 map, tangents at C at 90 degrees) on the
 * graph z = 0.2 y^2 (the vertices stay collinear in 3D).  The vertex normal is
 * 0; the element is no "collapsed" one: n0 falls back to the Newell normal
 * of the boundary nodes and the element certifies valid, P2 to P4 (the same
 * map at their nodes); n . n0 > 0 checked exactly at sample points.  A P1
 * triangle on those vertices is collapsed indeed. */
static void test_surface_collinear_vertices(void **s) {
  static const double X[6][2] = {{0, 0}, {1, 0}, {-1, 0}, {0.5, 0.25}, {0, 1}, {-0.5, 0.25}};
  int p, i, c, q;
  (void)s;
  for (p = 1; p <= 4; p++) {
    hv_elemtype t = {HV_TRI, p, HV_LAGRANGE}, t2 = {HV_TRI, 2, HV_LAGRANGE};
    const hv__plan *pl = hv__plan_find_surface(ctx, &t);
    int nn = hv_type_nnodes(&t);
    double x2[12], x[HV__MAXNODES * 3], n0[3];
    hv_result r, ra;
    hv_options o;
    for (i = 0; i < 6; i++) { x2[2 * i] = X[i][0]; x2[2 * i + 1] = X[i][1]; }
    for (i = 0; i < nn; i++) {
      int al[3];
      double xi[3], y[3];
      hv_type_node_lattice(&t, i, al);
      xi[0] = al[0] / (double)p; xi[1] = al[1] / (double)p; xi[2] = 0;
      if (p == 1) { y[0] = X[i][0]; y[1] = X[i][1]; } else direct_pos(&t2, x2, xi, y);
      x[3 * i] = y[0]; x[3 * i + 1] = y[1]; x[3 * i + 2] = 0.2 * y[1] * y[1];
    }
    assert_int_equal(hv__surface_normal(pl, x, n0), 0);
    assert_int_equal(hv_certify_surface(ws, &t, x, NULL, &r), 0);
    hv_options_default(&o); o.exact = HV_EXACT_ALWAYS;
    assert_int_equal(hv_certify_surface(ws, &t, x, &o, &ra), 0);
    assert_int_equal(r.verdict, ra.verdict);
    assert_int_equal(r.status, ra.status);
    if (p == 1) {
      assert_true(n0[0] == 0 && n0[1] == 0 && n0[2] == 0);
      assert_int_equal(r.status, HV_ST_COLLAPSED);
      continue;
    }
    assert_true(n0[2] > 0); /* the patch faces +z on average */
    assert_int_equal(r.verdict, HV_VALID);
    for (q = 0; q < 20; q++) {
      mpq_t w[3], sv;
      double xi[3];
      random_point(HV_TRI, xi);
      for (c = 0; c < 3; c++) { mpq_init(w[c]); mpq_set_d(w[c], xi[c]); }
      mpq_init(sv);
      surface_s_q(&t, x, (const mpq_t *)w, n0, sv);
      assert_true(mpq_sgn(sv) > 0);
      assert_true(mpq_get_d(sv) >= r.jmin_lower);
      for (c = 0; c < 3; c++) mpq_clear(w[c]);
      mpq_clear(sv);
    }
  }
}

/* A surface element scaled by 2^k (exact) keeps its verdict and status: the
 * vertex normal must neither underflow (2^-570, about 1e-172: n0 was 0 and the
 * valid element "collapsed") nor overflow (2^520, about 1e156: "non-finite") */
static void test_surface_scaled(void **s) {
  static const int ks[] = {-1000, -570, -200, 200, 520, 1000};
  int ti, rep, q, i, c;
  (void)s;
  for (ti = 0; ti < NSURF; ti++) {
    const hv_elemtype *t = &SURF[ti];
    int nn = hv_type_nnodes(t);
    for (rep = 0; rep < 4; rep++) {
      double x[HV__MAXNODES * 3], y[HV__MAXNODES * 3];
      hv_result r, r2;
      hv_options o;
      for (i = 0; i < nn; i++) {
        int al[3];
        hv_type_node_lattice(t, i, al);
        double u = al[0] / (double)t->order, v = al[1] / (double)t->order;
        x[3 * i] = u; x[3 * i + 1] = v; x[3 * i + 2] = 0.8 * (u * u - v * v);
        for (c = 0; c < 3; c++) x[3 * i + c] += 0.05 * rep * rng_sym();
      }
      assert_int_equal(hv_certify_surface(ws, t, x, NULL, &r), 0);
      for (q = 0; q < (int)(sizeof ks / sizeof ks[0]); q++) {
        for (i = 0; i < 3 * nn; i++) y[i] = ldexp(x[i], ks[q]);
        hv_options_default(&o);
        assert_int_equal(hv_certify_surface(ws, t, y, &o, &r2), 0);
        assert_int_equal(r2.verdict, r.verdict);
        assert_int_equal(r2.status, r.status);
        o.exact = HV_EXACT_ALWAYS;
        assert_int_equal(hv_certify_surface(ws, t, y, &o, &r2), 0);
        assert_int_equal(r2.verdict, r.verdict);
        assert_int_equal(r2.status, r.status);
      }
    }
  }
  { /* flat elements x = (a u, a v, b (u + v)), a = 2^-1000, b = 2^1000: n = n0 / 1
     * (triangle) or n . n0 = 4 a^2 b^2 + 2 a^4 (quad) > 0; a scaling of the
     * differences by one power of two loses a (n0 was 0: "collapsed") */
    const double A = 0x1p-1000, B = 0x1p1000;
    const double tri[9] = {0, 0, 0, A, 0, B, 0, A, B};
    const double quad[12] = {0, 0, 0, A, 0, B, A, A, 2 * B, 0, A, B};
    const hv_elemtype t3 = {HV_TRI, 1, HV_LAGRANGE}, t4 = {HV_QUAD, 1, HV_LAGRANGE};
    hv_result r;
    hv_options o;
    hv_options_default(&o);
    for (q = 0; q < 2; q++) {
      o.exact = q ? HV_EXACT_ALWAYS : HV_EXACT_AUTO;
      assert_int_equal(hv_certify_surface(ws, &t3, tri, &o, &r), 0);
      assert_int_equal(r.verdict, HV_VALID);
      assert_int_equal(hv_certify_surface(ws, &t4, quad, &o, &r), 0);
      assert_int_equal(r.verdict, HV_VALID);
    }
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(test_space_dimensions),
    cmocka_unit_test(test_vtk_pyr13_functions),
    cmocka_unit_test(test_sum_equals_direct),
    cmocka_unit_test(test_exact_at_rational_points),
    cmocka_unit_test(test_verdicts),
    cmocka_unit_test(test_gl_pyramid),
    cmocka_unit_test(test_linear_pyramid_is_its_base),
    cmocka_unit_test(test_serendipity_is_complete),
    cmocka_unit_test(test_invariance),
    cmocka_unit_test(test_mirror),
    cmocka_unit_test(test_surface_embedded),
    cmocka_unit_test(test_surface_verdicts),
    cmocka_unit_test(test_surface_collinear_vertices),
    cmocka_unit_test(test_surface_scaled),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
