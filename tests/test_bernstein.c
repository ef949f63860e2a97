/* Bernstein algebra: partition of unity, the product rule, de Casteljau splits
 * that reproduce the polynomial exactly (GMP) at dyadic points. */
#include "testutil.h"
#include <gmp.h>

static hv_context *ctx;
static int setup(void **s) { (void)s; return hv_context_new(&ctx); }
static int teardown(void **s) { (void)s; hv_context_free(ctx); return 0; }

static void random_lambda(const hv__space *sp, double lam[HV__MAXF][4]) {
  int f, c;
  for (f = 0; f < sp->nf; f++) {
    double s = 0;
    for (c = 0; c <= sp->fdim[f]; c++) { lam[f][c] = rng_unit() + 0.01; s += lam[f][c]; }
    for (c = 0; c <= sp->fdim[f]; c++) lam[f][c] /= s;
  }
}

static void test_partition_of_unity(void **s) {
  int m, d, q, t;
  (void)s;
  for (m = 1; m <= 3; m++)
    for (d = 0; d <= 12; d++) {
      hv__space sp;
      int fdim[1] = {m}, fdeg[1] = {d};
      hv__space_init(&sp, 1, fdim, fdeg, ctx);
      double *one = malloc(sizeof(double) * sp.n);
      for (t = 0; t < sp.n; t++) one[t] = 1;
      for (q = 0; q < 5; q++) {
        double lam[HV__MAXF][4];
        random_lambda(&sp, lam);
        assert_close(hv__space_eval(ctx, &sp, one, lam), 1.0, 1e-12);
      }
      /* the count is binom(d+m, m) */
      double b = 1; int i;
      for (i = 1; i <= m; i++) b = b * (d + i) / i;
      assert_int_equal(sp.n, (int)b);
      free(one);
    }
}

/* product rule: B^a_b B^b_c = (C_b C_c / C_{b+c}) B^{a+b}_{b+c}, through the
 * product table on every plan's spaces */
static void test_product_rule(void **s) {
  int ip, q, i, j;
  (void)s;
  for (ip = 0; ip < ctx->nplan; ip++) {
    const hv__plan *pl = hv__plan_at(ctx, ip);
    if (!pl) continue; /* (no such plan) */
    if (pl->k != 3) continue;
    const hv__space *A = &pl->dsp[1], *B = &pl->dsp[2], *C = &pl->s12sp;
    double *a = malloc(sizeof(double) * A->n), *b = malloc(sizeof(double) * B->n), *c = calloc(C->n, sizeof(double));
    for (i = 0; i < A->n; i++) a[i] = rng_sym();
    for (j = 0; j < B->n; j++) b[j] = rng_sym();
    for (i = 0; i < A->n; i++)
      for (j = 0; j < B->n; j++) {
        int o = pl->p12.out[i * B->n + j];
        c[o] += a[i] * b[j] * hv__space_multinom(ctx, A, i) * hv__space_multinom(ctx, B, j) / hv__space_multinom(ctx, C, o);
      }
    for (q = 0; q < 3; q++) {
      double lam[HV__MAXF][4];
      random_lambda(C, lam);
      assert_close(hv__space_eval(ctx, C, c, lam), hv__space_eval(ctx, A, a, lam) * hv__space_eval(ctx, B, b, lam), 1e-11);
    }
    free(a); free(b); free(c);
  }
}

/* hv__prod_build's per-factor tables give, for every pair of every plan's
 * products, the rank of the summed multi-index decoded pair by pair */
static void check_prod(const hv__space *A, const hv__space *B, const hv__space *C, const hv__prod *p) {
  int i, j, f, k;
  assert_int_equal(p->na, A->n);
  assert_int_equal(p->nb, B->n);
  for (i = 0; i < A->n; i++) {
    int a[HV__MAXF][4];
    hv__space_alpha(ctx, A, i, a);
    for (j = 0; j < B->n; j++) {
      int b[HV__MAXF][4];
      hv__space_alpha(ctx, B, j, b);
      for (f = 0; f < C->nf; f++) for (k = 0; k < 4; k++) b[f][k] += a[f][k];
      if (p->out[i * B->n + j] != hv__space_rank(ctx, C, b)) fail_msg("pair %d %d", i, j);
    }
  }
}

static void test_product_tables(void **s) {
  int ip, n = 0;
  (void)s;
  for (ip = 0; ip < ctx->nplan; ip++) {
    const hv__plan *pl = hv__plan_at(ctx, ip);
    if (!pl) continue; /* (no such plan) */
    if (pl->k == 2) check_prod(&pl->dsp[0], &pl->dsp[1], &pl->jsp, &pl->p01);
    if (pl->k == 3) {
      check_prod(&pl->dsp[1], &pl->dsp[2], &pl->s12sp, &pl->p12);
      check_prod(&pl->dsp[0], &pl->s12sp, &pl->jsp, &pl->p0);
    }
    if (pl->k == 4) {
      check_prod(&pl->dsp[0], &pl->dsp[1], &pl->s12sp, &pl->p01);
      check_prod(&pl->dsp[2], &pl->dsp[3], &pl->s23sp, &pl->p23);
      check_prod(&pl->s12sp, &pl->s23sp, &pl->jsp, &pl->p0);
    }
    n++;
  }
  assert_true(n > 50);
}

/* exact value of an integer Bernstein net at rational barycentric coordinates */
static void eval_q(const hv__space *sp, mpz_t *c, mpq_t lam[HV__MAXF][4], mpq_t out) {
  mpq_t term, pw;
  int t, f, k, e;
  mpq_init(term); mpq_init(pw);
  mpq_set_ui(out, 0, 1);
  for (t = 0; t < sp->n; t++) {
    int a[HV__MAXF][4];
    hv__space_alpha(ctx, sp, t, a);
    mpq_set_z(term, c[t]);
    mpq_set_d(pw, hv__space_multinom(ctx, sp, t));
    mpq_mul(term, term, pw);
    for (f = 0; f < sp->nf; f++)
      for (k = 0; k <= sp->fdim[f]; k++)
        for (e = 0; e < a[f][k]; e++) mpq_mul(term, term, lam[f][k]);
    mpq_add(out, out, term);
  }
  mpq_clear(term); mpq_clear(pw);
}

/* Split every plan's J space along every edge: the left child at child
 * barycentric mu equals the parent at lambda_i = mu_i + mu_j / 2,
 * lambda_j = mu_j / 2 (the right child: lambda_i = mu_i / 2, lambda_j = mu_j + mu_i / 2),
 * exactly, scaled by 2^deg.  And the float split of small integers is exact too. */
static void test_split_exact(void **s) {
  int ip, sp, i, q, f, k;
  (void)s;
  for (ip = 0; ip < ctx->nplan; ip += 3) { /* the polynomial plans */
    const hv__plan *pl = hv__plan_at(ctx, ip);
    if (!pl) continue; /* (no such plan) */
    const hv__space *J = &pl->jsp;
    int n = J->n;
    mpz_t *in = malloc(sizeof(mpz_t) * n), *L = malloc(sizeof(mpz_t) * n), *R = malloc(sizeof(mpz_t) * n), tmp[HV__MAXDEG * 4];
    double *din = malloc(sizeof(double) * n), *dl = malloc(sizeof(double) * n), *dr = malloc(sizeof(double) * n);
    for (i = 0; i < n; i++) { mpz_init(in[i]); mpz_init(L[i]); mpz_init(R[i]); }
    for (i = 0; i < HV__MAXDEG * 4; i++) mpz_init(tmp[i]);
    for (i = 0; i < n; i++) { long v = (long)(rng_u64() % 2001) - 1000; mpz_set_si(in[i], v); din[i] = (double)v; }
    for (sp = 0; sp < pl->nsplit; sp++) {
      const hv__lines *ln = &pl->split[sp];
      int deg = J->fdeg[ln->f];
      hv__split_z(ln, in, L, R, deg, tmp);
      hv__split_d(ln, din, dl, dr);
      for (i = 0; i < n; i++) {
        /* float: averages of integers below 2^11 over <= 16 levels are exact */
        assert_true(ldexp(dl[i], deg) == mpz_get_d(L[i]));
        assert_true(ldexp(dr[i], deg) == mpz_get_d(R[i]));
      }
      for (q = 0; q < 2; q++) {
        mpq_t mu[HV__MAXF][4], lamL[HV__MAXF][4], lamR[HV__MAXF][4], v1, v2, half;
        mpq_init(v1); mpq_init(v2); mpq_init(half); mpq_set_ui(half, 1, 2);
        for (f = 0; f < HV__MAXF; f++)
          for (k = 0; k < 4; k++) { mpq_init(mu[f][k]); mpq_init(lamL[f][k]); mpq_init(lamR[f][k]); }
        for (f = 0; f < J->nf; f++) { /* dyadic child point: (1 + r_k) / 2^6 normalised */
          unsigned long tot = 0, r[4];
          for (k = 0; k <= J->fdim[f]; k++) { r[k] = 1 + rng_u64() % 15; tot += r[k]; }
          for (k = 0; k <= J->fdim[f]; k++) { mpq_set_ui(mu[f][k], r[k], tot); mpq_canonicalize(mu[f][k]); }
          for (k = 0; k <= J->fdim[f]; k++) { mpq_set(lamL[f][k], mu[f][k]); mpq_set(lamR[f][k], mu[f][k]); }
        }
        int ff = ln->f, a = ln->vi, b = ln->vj;
        mpq_mul(v1, mu[ff][b], half);
        mpq_add(lamL[ff][a], mu[ff][a], v1); mpq_set(lamL[ff][b], v1);
        mpq_mul(v1, mu[ff][a], half);
        mpq_add(lamR[ff][b], mu[ff][b], v1); mpq_set(lamR[ff][a], v1);
        /* left */
        eval_q(J, L, mu, v1); eval_q(J, in, lamL, v2);
        mpq_mul_2exp(v2, v2, (mp_bitcnt_t)deg);
        assert_true(mpq_equal(v1, v2));
        eval_q(J, R, mu, v1); eval_q(J, in, lamR, v2);
        mpq_mul_2exp(v2, v2, (mp_bitcnt_t)deg);
        assert_true(mpq_equal(v1, v2));
        for (f = 0; f < HV__MAXF; f++)
          for (k = 0; k < 4; k++) { mpq_clear(mu[f][k]); mpq_clear(lamL[f][k]); mpq_clear(lamR[f][k]); }
        mpq_clear(v1); mpq_clear(v2); mpq_clear(half);
      }
    }
    for (i = 0; i < n; i++) { mpz_clear(in[i]); mpz_clear(L[i]); mpz_clear(R[i]); }
    for (i = 0; i < HV__MAXDEG * 4; i++) mpz_clear(tmp[i]);
    free(in); free(L); free(R); free(din); free(dl); free(dr);
  }
}

/* The generated straight-line splits (splits_gen.c) give, bit for bit, what the
 * table-driven split gives on the same lines, for every split of every plan
 * that has them, on random nets (signs, magnitudes from 2^-40 to 2^40). */
static void test_split_kernels(void **s) {
  int ip, sp, rep, i, nk = 0;
  (void)s;
  for (ip = 0; ip < ctx->nplan; ip++) {
    const hv__plan *pl = hv__plan_at(ctx, ip);
    if (!pl) continue; /* (no such plan) */
    for (sp = 0; sp < pl->nsplit; sp++) {
      hv__lines l = pl->split[sp];
      if (!l.kern) continue;
      nk++;
      int n = pl->jsp.n;
      double *in = malloc(sizeof(double) * n * 5), *a = in + n, *b = a + n, *c = b + n, *d = c + n;
      for (rep = 0; rep < 20; rep++) {
        for (i = 0; i < n; i++) in[i] = ldexp(rng_sym(), (int)(rng_u64() % 81) - 40);
        double st[4], ml = INFINITY, al = 0, mr = INFINITY, ar = 0;
        l.kern(in, a, b, st);            /* the kernel */
        hv__split_d(&l, in, c, d);       /* the tables */
        for (i = 0; i < n; i++) { assert_true(memcmp(&a[i], &c[i], 8) == 0); assert_true(memcmp(&b[i], &d[i], 8) == 0); }
        /* and the children's min and max |value| it returns are theirs */
        for (i = 0; i < n; i++) {
          ml = fmin(ml, a[i]); al = fmax(al, fabs(a[i]));
          mr = fmin(mr, b[i]); ar = fmax(ar, fabs(b[i]));
        }
        assert_true(st[0] == ml && st[1] == al && st[2] == mr && st[3] == ar);
        in[rep % n] = rep % 2 ? NAN : INFINITY; /* a value that is not finite: the min is NaN */
        l.kern(in, a, b, st);
        assert_true(isnan(st[0]) || isnan(st[2]));
      }
      free(in);
    }
  }
  assert_true(nk >= 30); /* 12 types, their splits */
}

/* corner coefficients are the values at the vertices */
static void test_corners(void **s) {
  int ip, ci;
  (void)s;
  for (ip = 0; ip < ctx->nplan; ip++) {
    const hv__plan *pl = hv__plan_at(ctx, ip);
    if (!pl) continue; /* (no such plan) */
    double *c = malloc(sizeof(double) * pl->jsp.n);
    int i;
    for (i = 0; i < pl->jsp.n; i++) c[i] = rng_sym();
    for (ci = 0; ci < pl->ncorner; ci++) {
      double lam[HV__MAXF][4] = {{0}};
      int f;
      for (f = 0; f < pl->jsp.nf; f++) lam[f][pl->corner_vtx[ci * pl->jsp.nf + f]] = 1;
      assert_close(hv__space_eval(ctx, &pl->jsp, c, lam), c[pl->corner[ci]], 1e-15);
    }
    free(c);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(test_partition_of_unity),
    cmocka_unit_test(test_product_rule),
    cmocka_unit_test(test_product_tables),
    cmocka_unit_test(test_split_exact),
    cmocka_unit_test(test_corners),
    cmocka_unit_test(test_split_kernels),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
