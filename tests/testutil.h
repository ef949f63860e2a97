/* Shared helpers of the cmocka tests: a seeded generator, assert_close, and an
 * independent evaluator of J straight from Lagrange shape functions (monomial
 * basis fitted to the nodes: no Bernstein code involved), in double and in
 * exact rationals (GMP). */
#ifndef HV_TESTUTIL_H
#define HV_TESTUTIL_H
#ifndef _POSIX_C_SOURCE
#define _POSIX_C_SOURCE 200809L /* mkstemp */
#endif
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h> /* close, unlink: check_prefixes */
#include "internal.h"

static uint64_t rng_state = 0x9e3779b97f4a7c15ull;
static inline uint64_t rng_u64(void) {
  uint64_t x = rng_state;
  x ^= x << 13; x ^= x >> 7; x ^= x << 17;
  return rng_state = x;
}
/* uniform in [-1, 1) */
static inline double rng_sym(void) { return (double)(rng_u64() >> 11) * 0x1p-52 - 1.0; }
static inline double rng_unit(void) { return (double)(rng_u64() >> 11) * 0x1p-53; }

#define assert_close(a, b, tol) do { \
    double a_ = (a), b_ = (b), t_ = (tol) * (1 + fabs(b_)); \
    if (!(fabs(a_ - b_) <= t_)) { \
      print_error("%s = %.17g, expected %.17g (tolerance %.3g)\n", #a, a_, b_, t_); fail(); } \
  } while (0)

static const hv_elemtype ALL_TYPES[] = {
  {HV_TRI, 1, 0}, {HV_TRI, 2, 0}, {HV_TRI, 3, 0}, {HV_TRI, 4, 0},
  {HV_TET, 1, 0}, {HV_TET, 2, 0}, {HV_TET, 3, 0}, {HV_TET, 4, 0},
  {HV_QUAD, 1, 0}, {HV_QUAD, 2, 0}, {HV_QUAD, 3, 0},
  {HV_HEX, 1, 0}, {HV_HEX, 2, 0}, {HV_HEX, 3, 0},
  {HV_PRISM, 1, 0}, {HV_PRISM, 2, 0},
  /* issue 9: served by the generic table path (no generated kernels) */
  {HV_TRI, 5, 0}, {HV_TET, 5, 0}, {HV_QUAD, 4, 0}, {HV_QUAD, 5, 0}, {HV_HEX, 4, 0},
  {HV_PRISM, 3, 0}, {HV_PRISM, 4, 0}};
#define NJ_MAX 4913 /* (HV__MAXDEG + 1)^3: coefficients of the largest J (or S) space */
#define NALL ((int)(sizeof ALL_TYPES / sizeof ALL_TYPES[0]))

/* monomial exponents of the Lagrange space of a type */
static inline int monomials(const hv_elemtype *t, int (*e)[3]) {
  int p = t->order, n = 0, a, b, c;
  for (a = 0; a <= p; a++)
    for (b = 0; b <= p; b++)
      for (c = 0; c <= p; c++) {
        int ok;
        switch (t->shape) {
        case HV_TRI: ok = c == 0 && a + b <= p; break;
        case HV_TET: ok = a + b + c <= p; break;
        case HV_QUAD: ok = c == 0; break;
        case HV_HEX: ok = 1; break;
        default: ok = a + b <= p; break; /* prism */
        }
        if (ok) { e[n][0] = a; e[n][1] = b; e[n][2] = c; n++; }
      }
  return n;
}

/* Reference nodes of a type (from its lattice) and a perturbed physical element:
 * the straight reference map times a random matrix, plus noise of size eps.
 * (A node at no lattice point, an interior one of MFEM's H1 pyramid, lattice
 * entry -(i, j, k), sits at the collapsed point (i, j, k) / p: (1/4, 1/4, 1/2)
 * at order 2.) */
static inline void make_element(const hv_elemtype *t, double eps, double *xyz) {
  int nn = hv_type_nnodes(t), n = hv_shape_dim(t->shape), i, c, k;
  double A[3][3];
  for (c = 0; c < 3; c++) for (k = 0; k < 3; k++) A[c][k] = (c == k ? 1.0 : 0.0) + 0.3 * rng_sym();
  for (i = 0; i < nn; i++) {
    int al[3];
    double r[3];
    if (hv_type_node_lattice(t, i, al) == HV_EUNSUPPORTED) {
      double w = -al[2] / (double)t->order;
      r[0] = -al[0] / (double)t->order * (1 - w); r[1] = -al[1] / (double)t->order * (1 - w); r[2] = w;
    } else for (k = 0; k < 3; k++) r[k] = al[k] / (double)t->order;
    for (c = 0; c < n; c++) {
      double s = 0;
      for (k = 0; k < n; k++) s += A[c][k] * r[k];
      xyz[i * n + c] = s + eps * rng_sym();
    }
  }
}

/* Solve V coef = rhs (dense, partial pivoting); V is n x n row-major, destroyed. */
static inline void solve_d(double *V, double *rhs, int n, int nr) {
  int i, j, k, r;
  for (k = 0; k < n; k++) {
    int piv = k;
    for (i = k + 1; i < n; i++) if (fabs(V[i * n + k]) > fabs(V[piv * n + k])) piv = i;
    for (j = 0; j < n; j++) { double x = V[k * n + j]; V[k * n + j] = V[piv * n + j]; V[piv * n + j] = x; }
    for (r = 0; r < nr; r++) { double x = rhs[k * nr + r]; rhs[k * nr + r] = rhs[piv * nr + r]; rhs[piv * nr + r] = x; }
    for (i = 0; i < n; i++) {
      if (i == k) continue;
      double f = V[i * n + k] / V[k * n + k];
      for (j = k; j < n; j++) V[i * n + j] -= f * V[k * n + j];
      for (r = 0; r < nr; r++) rhs[i * nr + r] -= f * rhs[k * nr + r];
    }
  }
  for (k = 0; k < n; k++) for (r = 0; r < nr; r++) rhs[k * nr + r] /= V[k * n + k];
}

/* The Lagrange interpolant of the nodes in the monomial basis e (nm terms):
 * its coefficients, C[j * n + c] for term j and coordinate c (free them). */
static inline double *lagrange_fit(const hv_elemtype *t, const double *xyz, int (*e)[3], int *nm_out) {
  int nm = monomials(t, e), nn = hv_type_nnodes(t), n = hv_shape_dim(t->shape), i, j, c, d;
  double *V = malloc(sizeof(double) * nm * nm), *C = malloc(sizeof(double) * nm * 3);
  for (i = 0; i < nn; i++) {
    int al[3]; double x[3];
    hv_type_node_lattice(t, i, al);
    for (d = 0; d < 3; d++) x[d] = al[d] / (double)t->order;
    for (j = 0; j < nm; j++) V[i * nm + j] = pow(x[0], e[j][0]) * pow(x[1], e[j][1]) * pow(x[2], e[j][2]);
    for (c = 0; c < n; c++) C[i * n + c] = xyz[i * n + c];
  }
  solve_d(V, C, nm, n);
  free(V);
  *nm_out = nm;
  return C;
}

/* J at reference point xi, straight from the Lagrange interpolant (double). */
static inline double direct_jac(const hv_elemtype *t, const double *xyz, const double *xi) {
  int e[128][3], nm, n = hv_shape_dim(t->shape), j, c, d;
  double *C = lagrange_fit(t, xyz, e, &nm), G[3][3];
  for (c = 0; c < n; c++)
    for (d = 0; d < n; d++) {
      double s = 0;
      for (j = 0; j < nm; j++) {
        if (!e[j][d]) continue;
        double m = e[j][d];
        int q;
        for (q = 0; q < 3; q++) m *= pow(xi[q], e[j][q] - (q == d ? 1 : 0));
        s += C[j * n + c] * m;
      }
      G[c][d] = s;
    }
  free(C);
  if (n == 2) return G[0][0] * G[1][1] - G[0][1] * G[1][0];
  return G[0][0] * (G[1][1] * G[2][2] - G[1][2] * G[2][1]) - G[0][1] * (G[1][0] * G[2][2] - G[1][2] * G[2][0]) +
         G[0][2] * (G[1][0] * G[2][1] - G[1][1] * G[2][0]);
}

/* x(xi), straight from the Lagrange interpolant (double) */
static inline void direct_pos(const hv_elemtype *t, const double *xyz, const double *xi, double *out) {
  int e[128][3], nm, n = hv_shape_dim(t->shape), j, c;
  double *C = lagrange_fit(t, xyz, e, &nm);
  for (c = 0; c < 3; c++) out[c] = 0;
  for (j = 0; j < nm; j++)
    for (c = 0; c < n; c++) out[c] += C[j * n + c] * pow(xi[0], e[j][0]) * pow(xi[1], e[j][1]) * pow(xi[2], e[j][2]);
  free(C);
}

/* a random point of the reference element */
static inline void random_point(int shape, double *xi) {
  int k;
  for (k = 0; k < 3; k++) xi[k] = rng_unit();
  if (shape == HV_TRI || shape == HV_PRISM) {
    if (xi[0] + xi[1] > 1) { xi[0] = 1 - xi[0]; xi[1] = 1 - xi[1]; }
  } else if (shape == HV_TET) {
    while (xi[0] + xi[1] + xi[2] > 1) { xi[0] = rng_unit(); xi[1] = rng_unit(); xi[2] = rng_unit(); }
  }
  if (hv_shape_dim(shape) == 2) xi[2] = 0;
}

/* barycentric coordinates of a reference point, per factor of the plan's spaces */
static inline void point_lambda(const hv__plan *pl, const double *xi, double lam[HV__MAXF][4]) {
  int f, c, d = 0;
  memset(lam, 0, sizeof(double) * HV__MAXF * 4);
  for (f = 0; f < pl->jsp.nf; f++) {
    double s = 0;
    for (c = 1; c <= pl->jsp.fdim[f]; c++) { lam[f][c] = xi[d++]; s += lam[f][c]; }
    lam[f][0] = 1 - s;
  }
}
#ifdef HV_HAVE_GMP
/* r = x^e (e >= 0) */
static inline void qpow(mpq_t r, const mpq_t x, int e) { mpq_set_ui(r, 1, 1); while (e-- > 0) mpq_mul(r, r, x); }

/* The exact value at x (per factor of the J space, its coordinates in order)
 * of the sign polynomial whose integer net hv__jacobian_z gave (ZN, zexp), in
 * units of J: sum of N'_g times the scaled Bernstein basis, / L * dscale /
 * den^pdim * 2^zexp (Lagrange input) */
static inline void exact_net_at(const hv_context *c0, const hv__plan *pl, mpz_t *ZN, int zexp,
                                const mpq_t x[3], mpq_t out) {
  mpq_t lam[HV__MAXF][4], term, pw, fac;
  int f, k, c, d = 0, i;
  mpq_init(term); mpq_init(pw); mpq_init(fac);
  for (f = 0; f < HV__MAXF; f++) for (k = 0; k < 4; k++) mpq_init(lam[f][k]);
  for (f = 0; f < pl->jsp.nf; f++) {
    mpq_set_ui(lam[f][0], 1, 1);
    for (c = 1; c <= pl->jsp.fdim[f]; c++) { mpq_set(lam[f][c], x[d++]); mpq_sub(lam[f][0], lam[f][0], lam[f][c]); }
  }
  mpq_set_ui(out, 0, 1);
  for (i = 0; i < pl->jsp.n; i++) {
    int a[HV__MAXF][4];
    hv__space_alpha(c0, &pl->jsp, i, a);
    mpq_set_z(term, ZN[i]);
    mpq_set_d(fac, hv__space_multinom(c0, &pl->jsp, i));
    mpq_mul(term, term, fac);
    for (f = 0; f < pl->jsp.nf; f++)
      for (c = 0; c <= pl->jsp.fdim[f]; c++) { qpow(pw, lam[f][c], a[f][c]); mpq_mul(term, term, pw); }
    mpq_add(out, out, term);
  }
  mpq_set_z(fac, pl->lcm); mpq_div(out, out, fac);
  mpq_set_d(fac, pl->dscale); mpq_mul(out, out, fac);
  for (c = 0; c < pl->pdim; c++) { mpq_set_ui(fac, (unsigned long)pl->gt->conv_den, 1); mpq_div(out, out, fac); }
  if (zexp >= 0) mpq_mul_2exp(out, out, (mp_bitcnt_t)zexp); else mpq_div_2exp(out, out, (mp_bitcnt_t)-zexp);
  for (f = 0; f < HV__MAXF; f++) for (k = 0; k < 4; k++) mpq_clear(lam[f][k]);
  mpq_clear(term); mpq_clear(pw); mpq_clear(fac);
}
#endif
/* Every prefix of a good file (the first 64 bytes one by one, then every
 * `step`-th) is refused by hv_read_mesh with HV_EFORMAT or HV_EUNSUPPORTED and
 * a message "FILE:..." naming the cut file, and nothing is left in the mesh:
 * the truncation test of the readers that do not read streams. */
static inline void check_prefixes(const char *good, long step) {
  FILE *f = fopen(good, "rb");
  char *buf, tmp[] = "/tmp/hv-prefix-XXXXXX", err[512];
  long n, k;
  int fd = mkstemp(tmp);
  assert_non_null(f);
  assert_true(fd >= 0);
  close(fd);
  fseek(f, 0, SEEK_END); n = ftell(f); fseek(f, 0, SEEK_SET);
  buf = malloc((size_t)n + 1);
  assert_int_equal(fread(buf, 1, (size_t)n, f), (size_t)n);
  fclose(f);
  for (k = 0; k < n; k += k < 64 ? 1 : step) {
    hv_mesh m;
    hv_nurbs_mesh nm;
    int fmt, rc;
    FILE *o = fopen(tmp, "wb");
    fwrite(buf, 1, (size_t)k, o);
    fclose(o);
    rc = hv_read_mesh(tmp, &m, &nm, &fmt, err, sizeof err);
    if (!(rc == HV_EFORMAT || rc == HV_EUNSUPPORTED)) fail_msg("%s cut at %ld bytes: %d %s", good, k, rc, err);
    assert_int_equal(strncmp(err, tmp, strlen(tmp)), 0);
    assert_true(err[strlen(tmp)] == ':');
    assert_int_equal(m.nelem, 0);
    assert_null(m.xyz);
  }
  unlink(tmp);
  free(buf);
}

#endif
