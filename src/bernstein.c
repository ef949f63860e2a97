/* Bernstein index tables, products and de Casteljau splits.
 *
 * Every reference element is a product of simplex factors: a triangle or a
 * tetrahedron is one factor, a segment is the 1-simplex, so a quad is
 * segment x segment and a prism is triangle x segment.  One set of routines
 * then serves every shape: multi-indices per factor, products (degrees add
 * factor by factor), and edge splits (a segment has one edge). */
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include "internal.h"

static int ipow(int b, int e) { int r = 1; while (e-- > 0) r *= b; return r; }

int hv__simplex_build(hv__simplex *s, int m, int d) {
  int n = 1, i;
  for (i = 1; i <= m; i++) n = n * (d + i) / i; /* binom(d+m, m), exact at each step */
  s->m = m; s->d = d; s->n = n;
  s->alpha = calloc((size_t)n * 4, 1);
  s->rank = malloc(sizeof(int) * (size_t)ipow(d + 1, m));
  s->multinom = malloc(sizeof(double) * (size_t)n);
  if (!s->alpha || !s->rank || !s->multinom) return HV_ENOMEM;
  for (i = 0; i < ipow(d + 1, m); i++) s->rank[i] = -1;
  int a[4] = {0, 0, 0, 0}, c = 0;
  /* lexicographic in (a_1, ..., a_m), a_1 slowest */
  for (a[1] = 0; a[1] <= d; a[1]++)
    for (a[2] = 0; a[2] <= (m >= 2 ? d - a[1] : 0); a[2]++)
      for (a[3] = 0; a[3] <= (m >= 3 ? d - a[1] - a[2] : 0); a[3]++) {
        int sum = 0, key = 0, k;
        for (k = 1; k <= m; k++) sum += a[k];
        if (sum > d) continue;
        s->alpha[4 * c + 0] = (unsigned char)(d - sum);
        for (k = 1; k <= m; k++) { s->alpha[4 * c + k] = (unsigned char)a[k]; key += a[k] * ipow(d + 1, k - 1); }
        s->rank[key] = c;
        /* d! / prod a_k! as a product of binomials, exact in double for d <= 16 */
        double mn = 1; int rem = d;
        for (k = 1; k <= m; k++) {
          int j; double b = 1;
          for (j = 1; j <= a[k]; j++) b = b * (rem - a[k] + j) / j;
          mn *= b; rem -= a[k];
        }
        s->multinom[c] = mn;
        c++;
      }
  return c == n ? 0 : HV_EINVAL;
}

void hv__simplex_free(hv__simplex *s) {
  free(s->alpha); free(s->rank); free(s->multinom);
  memset(s, 0, sizeof *s);
}

void hv__space_init(hv__space *sp, int nf, const int *fdim, const int *fdeg,
                    const hv_context *ctx) {
  int f, n = 1;
  sp->nf = nf;
  for (f = nf - 1; f >= 0; f--) {
    sp->fdim[f] = fdim[f]; sp->fdeg[f] = fdeg[f];
    sp->stride[f] = n;
    n *= ctx->simp[fdim[f]][fdeg[f]].n;
  }
  sp->n = n;
}

void hv__space_alpha(const hv_context *ctx, const hv__space *sp, int flat, int a[HV__MAXF][4]) {
  int f, k;
  for (f = 0; f < sp->nf; f++) {
    const hv__simplex *s = &ctx->simp[sp->fdim[f]][sp->fdeg[f]];
    int loc = (flat / sp->stride[f]) % s->n;
    for (k = 0; k < 4; k++) a[f][k] = k <= s->m ? s->alpha[4 * loc + k] : 0;
  }
}

/* Flat index of a multi-index, or -1 when it does not belong to the space. */
int hv__space_rank(const hv_context *ctx, const hv__space *sp, int a[HV__MAXF][4]) {
  int f, k, flat = 0;
  for (f = 0; f < sp->nf; f++) {
    const hv__simplex *s = &ctx->simp[sp->fdim[f]][sp->fdeg[f]];
    int key = 0, sum = 0;
    for (k = 1; k <= s->m; k++) {
      if (a[f][k] < 0 || a[f][k] > s->d) return -1;
      key += a[f][k] * ipow(s->d + 1, k - 1); sum += a[f][k];
    }
    if (sum > s->d || a[f][0] != s->d - sum) return -1;
    flat += s->rank[key] * sp->stride[f];
  }
  return flat;
}

double hv__space_multinom(const hv_context *ctx, const hv__space *sp, int flat) {
  int f; double r = 1;
  for (f = 0; f < sp->nf; f++) {
    const hv__simplex *s = &ctx->simp[sp->fdim[f]][sp->fdeg[f]];
    r *= s->multinom[(flat / sp->stride[f]) % s->n];
  }
  return r;
}

int hv__prod_build(const hv_context *ctx, const hv__space *a, const hv__space *b,
                   const hv__space *c, hv__prod *p) {
  /* Degrees add factor by factor, so the product's flat index is the sum over
   * the factors of (local rank of a_f + b_f) * stride_f: one small table per
   * factor (local a x local b -> local c, -1 outside c), then the pairs from
   * the tables (a hex125's rational plan has 10^6 pairs: no per-pair decoding) */
  int *tab[HV__MAXF] = {NULL}, nbf[HV__MAXF], i, j, f, k, rc = 0;
  p->na = a->n; p->nb = b->n;
  p->out = malloc(sizeof(int) * (size_t)a->n * (size_t)b->n);
  if (!p->out) return HV_ENOMEM;
  for (f = 0; f < c->nf && !rc; f++) {
    const hv__simplex *sa = &ctx->simp[a->fdim[f]][a->fdeg[f]], *sb = &ctx->simp[b->fdim[f]][b->fdeg[f]],
                      *sc = &ctx->simp[c->fdim[f]][c->fdeg[f]];
    nbf[f] = sb->n;
    if (!(tab[f] = malloc(sizeof(int) * (size_t)sa->n * (size_t)sb->n))) { rc = HV_ENOMEM; break; }
    for (i = 0; i < sa->n; i++)
      for (j = 0; j < sb->n; j++) {
        int key = 0, sum = 0, ok = sc->m == sa->m && sc->m == sb->m;
        for (k = 1; k <= sc->m && ok; k++) {
          int s = sa->alpha[4 * i + k] + sb->alpha[4 * j + k];
          ok = s <= sc->d;
          key += s * ipow(sc->d + 1, k - 1); sum += s;
        }
        ok = ok && sum <= sc->d && sa->alpha[4 * i] + sb->alpha[4 * j] == sc->d - sum;
        tab[f][i * sb->n + j] = ok ? sc->rank[key] : -1;
      }
  }
  for (i = 0; i < a->n && !rc; i++) {
    int la[HV__MAXF];
    for (f = 0; f < c->nf; f++) la[f] = (i / a->stride[f]) % ctx->simp[a->fdim[f]][a->fdeg[f]].n;
    for (j = 0; j < b->n && !rc; j++) {
      int r = 0;
      for (f = 0; f < c->nf; f++) {
        int t = tab[f][la[f] * nbf[f] + (j / b->stride[f]) % nbf[f]];
        if (t < 0) { rc = HV_EINVAL; break; }
        r += t * c->stride[f];
      }
      p->out[i * b->n + j] = r;
    }
  }
  for (f = 0; f < HV__MAXF; f++) free(tab[f]);
  return rc;
}

int hv__lines_build(const hv_context *ctx, const hv__space *sp, int f, int vi, int vj,
                    hv__lines *l) {
  int t, nl = 0, ni = 0;
  l->f = f; l->vi = vi; l->vj = vj;
  l->off = malloc(sizeof(int) * (size_t)(sp->n + 1));
  l->idx = malloc(sizeof(int) * (size_t)sp->n);
  if (!l->off || !l->idx) return HV_ENOMEM;
  l->off[0] = 0;
  for (t = 0; t < sp->n; t++) {
    int a[HV__MAXF][4];
    hv__space_alpha(ctx, sp, t, a);
    if (a[f][vj] != 0) continue; /* a line starts where a_j = 0 */
    int s = a[f][vi], q;
    for (q = 0; q <= s; q++) {
      l->idx[ni++] = hv__space_rank(ctx, sp, a);
      a[f][vi]--; a[f][vj]++;
    }
    l->off[++nl] = ni;
  }
  l->nlines = nl;
  return ni == sp->n ? 0 : HV_EINVAL;
}

void hv__lines_free(hv__lines *l) { free(l->off); free(l->idx); l->off = l->idx = NULL; }

/* Each output is a convex combination of inputs computed by s levels of
 * fl((a + b) * 0.5); the error this adds is bounded in certify.c. */
void hv__split_d(const hv__lines *l, const double *in, double *left, double *right) {
  int q, r, i;
  double c[HV__MAXDEG * 4 + 2];
  for (q = 0; q < l->nlines; q++) {
    const int *ix = l->idx + l->off[q];
    int len = l->off[q + 1] - l->off[q];
    for (i = 0; i < len; i++) c[i] = in[ix[i]];
    left[ix[0]] = c[0];
    right[ix[len - 1]] = c[len - 1];
    for (r = 1; r < len; r++) {
      for (i = 0; i < len - r; i++) c[i] = (c[i] + c[i + 1]) * 0.5;
      left[ix[r]] = c[0];
      right[ix[len - 1 - r]] = c[len - 1 - r];
    }
  }
}

double hv__space_eval(const hv_context *ctx, const hv__space *sp, const double *coef,
                      double lam[HV__MAXF][4]) {
  int t, f, k;
  double sum = 0;
  for (t = 0; t < sp->n; t++) {
    int a[HV__MAXF][4];
    double b = hv__space_multinom(ctx, sp, t);
    hv__space_alpha(ctx, sp, t, a);
    for (f = 0; f < sp->nf; f++)
      for (k = 0; k <= sp->fdim[f]; k++) b *= hv__ipow(lam[f][k], a[f][k]);
    sum += b * coef[t];
  }
  return sum;
}


