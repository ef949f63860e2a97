/* locality_probe: how much of the certification time of a mesh is its node
 * loads, and what a cache-friendlier layout would buy and cost.
 *
 * Certifies the mesh (one thread, blocks of 8192 as the CLI at -j 1) in five
 * layouts, best of 60 interleaved runs each:
 *   V0 the file's order;
 *   V1 the elements sorted (a counting sort) by their smallest corner index;
 *   V2 V1 with the nodes renumbered in first-touch order of V1's elements;
 *   V3 the file's element order, nodes in first-touch order;
 *   V4 every group of four the first four elements (every node load an L1
 *      hit: the time without the cost of node loads; verdicts differ).
 * and times (warm buffers, best of 5) what making V1 / V2 costs: the sort's
 * key and counting pass, the permuted copy of the connectivity, the node
 * renumbering, the results scattered back to file order.  It checks that V1,
 * V2 and V3 give every element the same result bytes as V0.
 * Usage: make locality-probe MESH=build/bench/p2tri.msh
 *        (or build/locality_probe MESH [variant]: one layout once, for
 *        valgrind --tool=callgrind --cache-sim=yes --toggle-collect=certify_layout) */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "hovalid.h"

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static hv_context *ctx;
static hv_result *blk; /* one block of results, reused (as the CLI) */
#define BLK 8192

/* the results of block b go to out (NULL: the reused block) */
__attribute__((noinline)) void certify_layout(const hv_mesh *m, hv_result *out) {
  size_t b;
  for (b = 0; b < m->nelem; b += BLK) {
    size_t nb = m->nelem - b < BLK ? m->nelem - b : BLK;
    if (hv_certify_mesh_range(ctx, m, NULL, 1, b, nb, out ? out + b : blk)) { fputs("certify failed\n", stderr); exit(1); }
  }
}
static double best_of(const hv_mesh *m, int rep) {
  double best = 1e300;
  int r;
  for (r = 0; r < rep; r++) {
    double t0 = now(), t;
    certify_layout(m, NULL);
    t = now() - t0;
    if (t < best) best = t;
  }
  return best;
}
static void *faulted(size_t n) { /* a buffer with its pages touched */
  char *p = malloc(n ? n : 1);
  if (!p) { fputs("out of memory\n", stderr); exit(1); }
  memset(p, 1, n);
  return p;
}

static size_t ne, nn, nc;
static unsigned *cnt, *key, *perm;
static size_t *np;

static size_t min_corner(const hv_mesh *m, size_t e) {
  const size_t *c = m->conn + m->conn_ptr[e];
  size_t k = c[0];
  int i;
  for (i = 1; i < 3; i++) if (c[i] < k) k = c[i]; /* three corners of every type */
  return k;
}
/* perm: the elements by smallest corner index / 64 (a counting sort) */
static void make_perm(const hv_mesh *m) {
  size_t e, i, nb = (nn >> 6) + 1;
  memset(cnt, 0, sizeof(unsigned) * (nb + 1));
  for (e = 0; e < ne; e++) { key[e] = (unsigned)(min_corner(m, e) >> 6); cnt[key[e] + 1]++; }
  for (i = 0; i < nb; i++) cnt[i + 1] += cnt[i];
  for (e = 0; e < ne; e++) perm[cnt[key[e]]++] = (unsigned)e;
}
static void perm_copy(const hv_mesh *m, hv_mesh *p) {
  size_t i, j, o = 0;
  for (i = 0; i < ne; i++) {
    size_t e = perm[i];
    p->conn_ptr[i] = o;
    for (j = m->conn_ptr[e]; j < m->conn_ptr[e + 1]; j++) p->conn[o++] = m->conn[j];
    p->gmsh_type[i] = m->gmsh_type[e];
  }
  p->conn_ptr[ne] = o;
}
/* q: p's elements, nodes in first-touch order (nodes of no element last) */
static void first_touch(const hv_mesh *m, const hv_mesh *p, hv_mesh *q) {
  size_t j, k = 0;
  memset(np, 0xff, sizeof(size_t) * nn);
  for (j = 0; j < nc; j++) {
    size_t n = p->conn[j];
    if (np[n] == (size_t)-1) { np[n] = k; memcpy(q->xyz + 3 * k, m->xyz + 3 * n, 3 * sizeof(double)); k++; }
    q->conn[j] = np[n];
  }
  for (j = 0; j < nn; j++)
    if (np[j] == (size_t)-1) { np[j] = k; memcpy(q->xyz + 3 * k, m->xyz + 3 * j, 3 * sizeof(double)); k++; }
}
static void scatter(hv_result *dst, const hv_result *src, const unsigned *pm) {
  size_t i;
  for (i = 0; i < ne; i++) dst[pm[i]] = src[i];
}

int main(int argc, char **argv) {
  hv_mesh m, p, q, r, z;
  hv_nurbs_mesh nurbs;
  int fmt, it, v;
  char err[512];
  size_t e, j;
  if (argc < 2) { fputs("usage: locality_probe MESH [0-4]\n", stderr); return 2; }
  if (hv_read_mesh(argv[1], &m, &nurbs, &fmt, err, sizeof err) || fmt == HV_FMT_MFEM_NURBS) {
    fprintf(stderr, "%s\n", err);
    return 2;
  }
  if (m.basis || m.weights || !m.nelem) { fputs("locality_probe: Lagrange meshes only\n", stderr); return 2; }
  for (e = 0; e < m.nelem; e++)
    if (m.conn_ptr[e + 1] - m.conn_ptr[e] < 3) { fputs("locality_probe: elements of 3 nodes or more only\n", stderr); return 2; }
  if (hv_context_new(&ctx)) return 1;
  ne = m.nelem; nn = m.nnodes; nc = m.conn_ptr[ne];
  blk = faulted(sizeof(hv_result) * BLK);
  cnt = faulted(sizeof(unsigned) * ((nn >> 6) + 2));
  key = faulted(sizeof(unsigned) * ne);
  perm = faulted(sizeof(unsigned) * ne);
  np = faulted(sizeof(size_t) * nn);
  p = m; p.conn = faulted(sizeof(size_t) * nc); p.conn_ptr = faulted(sizeof(size_t) * (ne + 1));
  p.gmsh_type = faulted(sizeof(int) * ne);
  q = p; q.conn = faulted(sizeof(size_t) * nc); q.xyz = faulted(sizeof(double) * 3 * nn);
  r = m; r.conn = faulted(sizeof(size_t) * nc); r.xyz = faulted(sizeof(double) * 3 * nn);
  z = m; z.conn = faulted(sizeof(size_t) * nc);
  for (e = 0; e < ne; e++) /* V4: element e takes the nodes of element e % 4 (same types: a Lagrange mesh of one type) */
    for (j = m.conn_ptr[e]; j < m.conn_ptr[e + 1]; j++)
      z.conn[j] = m.conn[m.conn_ptr[e % 4] + (j - m.conn_ptr[e]) % (m.conn_ptr[e % 4 + 1] - m.conn_ptr[e % 4])];
  hv_result *a0 = faulted(sizeof(hv_result) * ne), *a1 = faulted(sizeof(hv_result) * ne),
            *a2 = faulted(sizeof(hv_result) * ne);
  double tk = 1e300, tc = 1e300, tf = 1e300, ts = 1e300, best[5];
  for (it = 0; it < 5; it++) {
    double t0 = now(), t1, t2, t3, t4;
    make_perm(&m); t1 = now();
    perm_copy(&m, &p); t2 = now();
    first_touch(&m, &p, &q); t3 = now();
    scatter(a1, a2, perm); t4 = now();
    if (t1 - t0 < tk) tk = t1 - t0;
    if (t2 - t1 < tc) tc = t2 - t1;
    if (t3 - t2 < tf) tf = t3 - t2;
    if (t4 - t3 < ts) ts = t4 - t3;
  }
  { /* V3: the file's element order */
    unsigned *id = faulted(sizeof(unsigned) * ne), *sv = perm;
    hv_mesh mm = m;
    for (e = 0; e < ne; e++) id[e] = (unsigned)e;
    perm = id; first_touch(&m, &mm, &r); perm = sv;
    free(id);
  }
  const hv_mesh *lay[5] = {&m, &p, &q, &r, &z};
  if (argc > 2) { /* one layout once (callgrind) */
    v = atoi(argv[2]);
    if (v < 0 || v > 4) return 2;
    certify_layout(lay[v], NULL);
    return 0;
  }
  /* the same result bytes for every element in V1, V2, V3 */
  memset(a0, 0x5a, sizeof(hv_result) * ne);
  certify_layout(&m, a0);
  for (v = 1; v <= 3; v++) {
    memset(a1, 0x5a, sizeof(hv_result) * ne); memset(a2, 0x5a, sizeof(hv_result) * ne);
    certify_layout(lay[v], a2);
    if (v < 3) scatter(a1, a2, perm); else memcpy(a1, a2, sizeof(hv_result) * ne);
    if (memcmp(a0, a1, sizeof(hv_result) * ne)) { fprintf(stderr, "layout V%d: results differ\n", v); return 1; }
  }
  for (v = 0; v < 5; v++) best[v] = 1e300;
  for (it = 0; it < 6; it++)
    for (v = 0; v < 5; v++) {
      double t = best_of(lay[v], 10);
      if (t < best[v]) best[v] = t;
    }
  printf("%s: %zu elements, %zu nodes; results of V1-V3 identical to V0\n", argv[1], ne, nn);
  printf("certify, best of 60 interleaved: V0 file order %.3f ms | V1 sorted elements %.3f ms (%.2fx) | "
         "V2 sorted + first-touch nodes %.3f ms (%.2fx) | V3 first-touch nodes %.3f ms (%.2fx) | "
         "V4 all node loads L1 hits %.3f ms (%.2fx)\n",
         1e3 * best[0], 1e3 * best[1], best[0] / best[1], 1e3 * best[2], best[0] / best[2], 1e3 * best[3],
         best[0] / best[3], 1e3 * best[4], best[0] / best[4]);
  printf("making them, warm buffers, best of 5: sort key + counting sort %.3f ms, permuted connectivity %.3f ms, "
         "first-touch renumbering %.3f ms, results back to file order %.3f ms\n",
         1e3 * tk, 1e3 * tc, 1e3 * tf, 1e3 * ts);
  printf("saved by V1 %.3f ms against its cost >= %.3f ms; by V2 %.3f ms against >= %.3f ms\n",
         1e3 * (best[0] - best[1]), 1e3 * (tk + tc + ts), 1e3 * (best[0] - best[2]), 1e3 * (tk + tc + tf + ts));
  free(a0); free(a1); free(a2); free(blk); free(cnt); free(key); free(perm); free(np);
  free(p.conn); free(p.conn_ptr); free(p.gmsh_type); free(q.conn); free(q.xyz); free(r.conn); free(r.xyz); free(z.conn);
  hv_mesh_free(&m);
  hv_context_free(ctx);
  return 0;
}
