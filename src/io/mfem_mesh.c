/* Reader of MFEM's ordinary meshes ("MFEM mesh v1.0", v1.1 without
 * non-conforming data, v1.2 and v1.3): dimension, elements, attribute sets
 * (skipped), boundary (checked, skipped: lower dimensional), vertices, and for
 * curved meshes the 'nodes' GridFunction (FiniteElementSpace,
 * FiniteElementCollection, VDim, Ordering, values).  Non-conforming meshes
 * ("MFEM NC mesh v1.0", and the legacy "MFEM mesh v1.1" with vertex_parents):
 * their leaf mesh is rebuilt first (read_nc, below), then read as a
 * conforming one.
 *
 * Degrees of freedom, as MFEM numbers them (checked against MFEM 4.10 by
 * tools/make_mfem_testdata.py and tests/test_io_mfem_mesh.c):
 *  - H1 family (H1_, H1@U_, H1@c_, H1Pos_, Linear, Quadratic, Cubic): the
 *    vertices (unused ones removed first, as MFEM's reader does), then p - 1
 *    per edge (edges numbered in order of first appearance, element by
 *    element, local edge by local edge; dofs run from the edge's lower vertex
 *    number to its higher one), then (3D) the interior points of every face
 *    (faces numbered by first appearance; a face's points are laid out in the
 *    frame of the first element that has it: for j, for i, point s0 + i/p
 *    (s1 - s0) + j/p (s_last - s0) with s the face's vertices in that
 *    element's local face order; H1Pos prisms' bottom faces transposed), then
 *    every element's interior points in
 *    lexicographic order (the legacy "Cubic" hexahedron has its own order);
 *  - L2 family (L2_T<b>_): every element's points in lexicographic order, one
 *    block per element.
 * Where an element's point is, is found geometrically: every dof is a point of
 * the element's lattice (units 1/p), which gives its Gmsh node.  So the mesh
 * holds one node per dof, elements in Gmsh node order.
 *
 * Node positions: H1Pos and L2_T2 (Positive) are Bernstein control points
 * (HV_BEZIER; H1Pos and L2_T2 pyramids: Gmsh's type 7 at order 1, where Bernstein is
 * Lagrange, HV_TYPE_MFEM_POS_PYR14 / _PYR30 / _PYR55 at orders 2-4, basis HV_LAGRANGE
 * in the mesh); equispaced bases (H1@U, L2_T4, the legacy collections) and the
 * Gauss-Lobatto (H1_, L2_T1) and closed Gauss-Legendre (H1@c, L2_T7) bases of
 * order <= 2 (whose points are the equispaced ones) are Lagrange nodes,
 * certified exactly as written.  Gauss-Lobatto bases (H1_, L2_T1) of order
 * >= 3 put the nodes at irrational points: HV_GAUSS_LOBATTO for the types
 * src/gl.c has tables of (certified in floating point with proved bounds, no
 * exact path), HV_NODES_OTHER for the others; closed Gauss-Legendre ones
 * (H1@c, L2_T7) likewise with HV_CLOSED_GL (tables of order 3).  Other bases
 * put the nodes elsewhere (open bases inside the element): read and
 * kept with basis HV_NODES_OTHER, and skipped (no exact conversion exists; a
 * rounded one is not certified as if exact).  Orders and shapes hovalid lacks keep their Gmsh type (nodes then in
 * lexicographic lattice order), or a negative type when Gmsh has none (MFEM's
 * H1 pyramids of order >= 5, whose interior dofs are no lattice points; orders
 * 2, 3 and 4 are hovalid's HV_TYPE_MFEM_PYR15 / _PYR37 / _PYR77, the GL ones
 * of orders 3 and 4 with basis HV_GAUSS_LOBATTO, the closed Gauss-Legendre one
 * (H1@c_) of order 3 with HV_CLOSED_GL).
 *
 * Hostile input: one element, boundary element or vertex per line, as MFEM
 * writes them (a line with too few or too many numbers is an error there);
 * counts must fit in the bytes left; vertex indices are checked; the sections
 * come in MFEM's order, each once; the number of values in 'nodes' is the
 * space's size exactly.  Edges and faces are found through hash tables
 * (linear time).  Errors say "file:line: message". */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <stdarg.h>
#include <stdint.h>
#include <limits.h>
#include <math.h>
#include "internal.h"

#define NCVER 100 /* "MFEM NC mesh v1.0" */
#define MAXP 32 /* highest order read: (p + 1)^3 lattice points per element */

typedef struct {
  const char *path;
  char *buf;
  size_t len, pos;
  long line, tline; /* current line; line of the last token */
  char *err; size_t errlen;
  int rc;
} lx_t;

static int vfail(lx_t *r, int code, long line, const char *fmt, va_list ap) {
  return hv__vfail(&r->rc, code, r->err, r->errlen, r->path, line, fmt, ap);
}
/* a format error at a line (0: none) */
static int lfail(lx_t *r, long line, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vfail(r, HV_EFORMAT, line, fmt, ap);
  va_end(ap);
  return r->rc;
}
/* a feature hovalid does not read */
static int ufail(lx_t *r, long line, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vfail(r, HV_EUNSUPPORTED, line, fmt, ap);
  va_end(ap);
  return r->rc;
}
static int nomem(lx_t *r) { if (!r->rc) r->rc = HV_ENOMEM; return r->rc; }

static int issep(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == 0; }

/* position of the next token from p (comments run from '#' to the line's end) */
static size_t skip(const lx_t *r, size_t p, long *line) {
  while (p < r->len) {
    char c = r->buf[p];
    if (c == '#') { while (p < r->len && r->buf[p] != '\n') p++; continue; }
    if (!issep(c)) break;
    if (c == '\n') (*line)++;
    p++;
  }
  return p;
}

/* next token (t, n); 0 at the end of the file */
static int next(lx_t *r, const char **t, size_t *n) {
  r->pos = skip(r, r->pos, &r->line);
  r->tline = r->line;
  if (r->pos >= r->len) { *t = r->buf + r->len; *n = 0; return 0; }
  size_t s = r->pos;
  while (r->pos < r->len && !issep(r->buf[r->pos]) && r->buf[r->pos] != '#') r->pos++;
  *t = r->buf + s; *n = r->pos - s;
  return 1;
}

/* line of the next token, -1 at the end */
static long next_line(const lx_t *r) {
  long l = r->line;
  size_t p = skip(r, r->pos, &l);
  return p < r->len ? l : -1;
}

static int is(const char *t, size_t n, const char *w) { return strlen(w) == n && !memcmp(t, w, n); }

static int parse_ll(const char *t, size_t n, long long *v) {
  size_t i = 0;
  int neg = 0;
  unsigned long long x = 0;
  if (i < n && (t[i] == '-' || t[i] == '+')) neg = t[i++] == '-';
  if (i == n || n - i > 18) return 0;
  for (; i < n; i++) {
    if (t[i] < '0' || t[i] > '9') return 0;
    x = x * 10 + (unsigned)(t[i] - '0');
  }
  *v = neg ? -(long long)x : (long long)x;
  return 1;
}

/* an integer in [lo, hi] */
static int geti(lx_t *r, long long *v, long long lo, long long hi, const char *what) {
  const char *t; size_t n;
  if (!next(r, &t, &n)) return lfail(r, r->tline, "unexpected end of file: expected %s", what);
  if (!parse_ll(t, n, v)) return lfail(r, r->tline, "expected %s (an integer), found '%.*s'", what, (int)(n < 40 ? n : 40), t);
  if (*v < lo || *v > hi) return lfail(r, r->tline, "%s %lld is out of range (%lld..%lld)", what, *v, lo, hi);
  return 0;
}

static int getd(lx_t *r, double *v, const char *what) {
  const char *t; size_t n;
  if (!next(r, &t, &n)) return lfail(r, r->tline, "unexpected end of file: expected %s", what);
  if (!hv__parse_double(t, n, v)) return lfail(r, r->tline, "expected %s (a number), found '%.*s'", what, (int)(n < 40 ? n : 40), t);
  return 0;
}

static int expect(lx_t *r, const char *w) {
  static const char *sec[] = {"dimension", "elements", "attribute_sets", "boundary", "bdr_attribute_sets", "vertices",
                              "nodes", "FiniteElementSpace"};
  const char *t; size_t n;
  size_t k;
  if (!next(r, &t, &n)) return lfail(r, r->tline, "unexpected end of file: expected '%s'", w);
  if (is(t, n, w)) return 0;
  for (k = 0; k < sizeof sec / sizeof sec[0]; k++)
    if (is(t, n, sec[k])) return lfail(r, r->tline, "section '%s' repeated or out of order (expected '%s')", sec[k], w);
  return lfail(r, r->tline, "expected '%s', found '%.*s'", w, (int)(n < 40 ? n : 40), t);
}

/* a claimed count of cnt entries of `per` numbers: each number takes at least
 * 2 bytes, so the bytes left must hold them before anything is allocated */
static int fits(lx_t *r, long long cnt, size_t per, const char *what) {
  size_t need;
  if (cnt < 0 || hv__mul_ovf((size_t)cnt, per, &need) || hv__mul_ovf(need, 2, &need) || need > r->len - r->pos)
    return lfail(r, r->tline, "%lld %s claimed, but the %zu bytes left in the file cannot hold them", cnt, what,
                 r->len - r->pos);
  return 0;
}

/* ---- geometries (MFEM numbering: 0 point .. 7 pyramid) ---------------------- */

static const char *gname[8] = {"point", "segment", "triangle", "quadrilateral", "tetrahedron", "hexahedron",
                               "prism", "pyramid"};
static const int gdim[8] = {0, 1, 2, 2, 3, 3, 3, 3};
static const int gnv[8] = {1, 2, 3, 4, 4, 8, 6, 5};
/* reference vertices (MFEM's, which are Gmsh's in the same order) */
static const signed char gvert[8][8][3] = {
  {{0, 0, 0}}, {{0, 0, 0}, {1, 0, 0}},
  {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}},
  {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}},
  {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
  {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}},
  {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}},
  {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}}};
/* MFEM's local edges (Triangle::Edges, ...) */
static const int gne[8] = {0, 1, 3, 4, 6, 12, 9, 8};
static const signed char gedge[8][12][2] = {
  {{0}}, {{0, 1}},
  {{0, 1}, {1, 2}, {2, 0}},
  {{0, 1}, {1, 2}, {2, 3}, {3, 0}},
  {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}},
  {{0, 1}, {1, 2}, {3, 2}, {0, 3}, {4, 5}, {5, 6}, {7, 6}, {4, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}},
  {{0, 1}, {1, 2}, {2, 0}, {3, 4}, {4, 5}, {5, 3}, {0, 3}, {1, 4}, {2, 5}},
  {{0, 1}, {1, 2}, {3, 2}, {0, 3}, {0, 4}, {1, 4}, {2, 4}, {3, 4}}};
/* MFEM's local faces of the 3D geometries (FaceVert; -1: a triangle) */
static const int gnf[8] = {0, 0, 0, 0, 4, 6, 5, 5};
static const signed char gface[8][6][4] = {
  {{0}}, {{0}}, {{0}}, {{0}},
  {{1, 2, 3, -1}, {0, 3, 2, -1}, {0, 1, 3, -1}, {0, 2, 1, -1}},
  {{3, 2, 1, 0}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}, {4, 5, 6, 7}},
  {{0, 2, 1, -1}, {3, 4, 5, -1}, {0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}},
  {{3, 2, 1, 0}, {0, 1, 4, -1}, {1, 2, 4, -1}, {2, 3, 4, -1}, {3, 0, 4, -1}}};

/* Gmsh type of the complete Lagrange element of a geometry and order, 0 if none */
static int gmsh_of(int g, int p) {
  static const int tri[11] = {0, 2, 9, 21, 23, 25, 42, 43, 44, 45, 46};
  static const int quad[11] = {0, 3, 10, 36, 37, 38, 47, 48, 49, 50, 51};
  static const int tet[11] = {0, 4, 11, 29, 30, 31, 71, 72, 73, 74, 75};
  static const int hex[11] = {0, 5, 12, 92, 93, 94, 95, 96, 97, 98, 0};
  static const int pri[11] = {0, 6, 13, 90, 91, 106, 107, 108, 109, 110, 0};
  static const int pyr[11] = {0, 7, 14, 118, 119, 120, 121, 122, 123, 124, 0};
  if (p < 1 || p > 10) return 0;
  switch (g) {
  case 2: return tri[p];
  case 3: return quad[p];
  case 4: return tet[p];
  case 5: return hex[p];
  case 6: return pri[p];
  case 7: return pyr[p];
  default: return 0;
  }
}

/* is lattice point (a, b, c) (units 1/p) in the reference element of g? */
static int in_elem(int g, int p, int a, int b, int c) {
  switch (g) {
  case 2: return c == 0 && a + b <= p;
  case 3: return c == 0;
  case 4: return a + b + c <= p;
  case 5: return 1;
  case 6: return a + b <= p;
  case 7: return a <= p - c && b <= p - c;
  default: return 0;
  }
}

/* Per geometry of the mesh, at its order: the Gmsh type, the lattice point ->
 * node table, the node count and the interior dof count (H1). */
typedef struct {
  int used, gmsh, nn, nint;
  int *node;  /* (p + 1)^3 entries: node index of a lattice point, -1 outside */
  int *lex;   /* nn: lattice keys in lexicographic order (c slowest, a fastest) */
} geo_t;

static int key(int p, int a, int b, int c) { return a + (p + 1) * (b + (p + 1) * c); }

/* node of lattice point (a, b, c) gets dof d; a point outside the element
 * (which the construction never makes) is left alone, and the node it would
 * have filled stays unset: the check after the loop says so */
static void put(size_t *cn, const geo_t *G, int p, int a, int b, int c, size_t d) {
  if (a < 0 || b < 0 || c < 0 || a > p || b > p || c > p || G->node[key(p, a, b, c)] < 0) return;
  cn[G->node[key(p, a, b, c)]] = d;
}

/* bern: the H1Pos (Bernstein) collection, whose pyramids are not H1's;
 * l2fu: an L2 collection of another basis, whose pyramid is MFEM's
 * L2_FuentesPyramidElement (below) */
static int geo_build(geo_t *G, int g, int p, int bern, int l2fu) {
  int a, b, c, n = 0, d = gdim[g], cz = d == 3 ? p : 0, k = 0, q = (p + 1) * (p + 1) * (p + 1);
  hv_elemtype t;
  G->node = malloc(sizeof(int) * (size_t)q);
  G->lex = malloc(sizeof(int) * (size_t)q);
  if (!G->node || !G->lex) return HV_ENOMEM;
  for (a = 0; a < q; a++) G->node[a] = -1;
  for (c = 0; c <= cz; c++)
    for (b = 0; b <= p; b++)
      for (a = 0; a <= p; a++)
        if (in_elem(g, p, a, b, c)) G->lex[n++] = key(p, a, b, c);
  G->nn = n;
  G->gmsh = gmsh_of(g, p);
  int nn = 0;
  if (G->gmsh && !hv_type_from_gmsh(G->gmsh, &t) && hv_type_nnodes(&t) == n) {
    /* a type hovalid certifies: Gmsh's node order */
    for (k = 0; k < n; k++) {
      int al[3];
      if (hv_type_node_lattice(&t, k, al)) return HV_EINVAL;
      G->node[key(p, al[0], al[1], al[2])] = k;
    }
  } else {
    /* never certified: lexicographic order */
    if (G->gmsh && !hv_gmsh_type_info(G->gmsh, NULL, &nn, NULL) && nn != n) G->gmsh = 0;
    for (k = 0; k < n; k++) G->node[G->lex[k]] = k;
  }
  if (!G->gmsh) G->gmsh = -(100 * g + p); /* no Gmsh type: kept, skipped */
  if (g == 7 && l2fu) {
    /* MFEM's L2 pyramid of the non-Positive bases (L2_FuentesPyramidElement;
     * measured with MFEM 4.10, tools/mfem_l2_pyramid.py): (p + 1)^3 dofs
     * (i, j, k), i fastest, at (op_i (1 - a op_k), op_j (1 - a op_k), a op_k)
     * (op: the basis' 1D points; a = 1 for open bases, the largest
     * Gauss-Legendre point of p + 1 for closed ones), each function
     * l_i(u) l_j(v) L_k(w) of the collapsed coordinates: Q_p of the collapsed
     * cube, no dof at the apex.  Its map is single-valued at the apex only if
     * x(u, v, 1) is constant, which rounding (and any projection of a
     * non-polynomial map) breaks, and J = det[x_u, x_v, x_w] / (1 - w)^2 then
     * runs to +-infinity there.  Read (one lexicographic block per element,
     * every point of the cube's lattice) and skipped: no type */
    for (k = 0; k < q; k++) { G->node[k] = k; G->lex[k] = k; }
    G->nn = q;
    G->nint = 0;
    G->gmsh = -(700 + p);
    G->used = 1;
    return 0;
  }
  if (g == 7 && p > 1 && !bern) {
    /* MFEM's H1 pyramid (Fuentes et al.) is not the Lagrange pyramid: its
     * vertices, edges and faces are lattice points, then (p - 1)^3 interior
     * dofs that are not; nodes: the surface points (lexicographic), then the
     * interior dofs in MFEM's order.  Orders 2, 3 and 4 are hovalid's types
     * HV_TYPE_MFEM_PYR15 / _PYR37 / _PYR77 (Gmsh 14's / 118's / 119's surface
     * nodes in Gmsh's order, then the interior ones; at order 2 the same
     * element for MFEM's GL, closed GL and equispaced H1 bases, checked with
     * MFEM; at orders 3 and 4 the equispaced one is HV_FUENTES, the GL one
     * HV_GAUSS_LOBATTO, the closed GL one of order 3 HV_CLOSED_GL, of order 4
     * skipped).  Higher orders are not
     * certified yet (no type; their space
     * lies in the collapsed cube's Q_p too: docs/method.md, "MFEM's
     * pyramids"). */
    int nb = 0;
    for (k = 0; k < q; k++) G->node[k] = -1;
    if (p >= 2 && p <= 4) {
      const hv_elemtype tf = {HV_PYRAMID, p, HV_FUENTES};
      const int nt = p * p * p + 3 * p + 1, ni = (p - 1) * (p - 1) * (p - 1);
      if (hv_type_nnodes(&tf) != nt) return HV_EINVAL;
      for (k = 0; k < nt - ni; k++) {
        int al[3];
        if (hv_type_node_lattice(&tf, k, al)) return HV_EINVAL;
        G->node[key(p, al[0], al[1], al[2])] = k;
      }
      G->nint = ni;
      G->nn = nt;
      G->gmsh = p == 2 ? HV_TYPE_MFEM_PYR15 : p == 3 ? HV_TYPE_MFEM_PYR37 : HV_TYPE_MFEM_PYR77;
      G->used = 1;
      return 0;
    }
    for (k = 0; k < n; k++) {
      int l = G->lex[k], a0 = l % (p + 1), b0 = l / (p + 1) % (p + 1), c0 = l / ((p + 1) * (p + 1));
      if (c0 == 0 || a0 == 0 || b0 == 0 || a0 == p - c0 || b0 == p - c0) G->node[l] = nb++;
    }
    G->nint = (p - 1) * (p - 1) * (p - 1);
    G->nn = nb + G->nint;
    G->gmsh = -(700 + p);
    G->used = 1;
    return 0;
  }
  /* H1 interior: the points on no vertex, edge or face */
  {
    int ne = gne[g], nf = gnf[g], f, tri = 0, quad = 0;
    for (f = 0; f < nf; f++) gface[g][f][3] < 0 ? tri++ : quad++;
    if (d == 2) G->nint = n - gnv[g] - ne * (p - 1);
    else G->nint = n - gnv[g] - ne * (p - 1) - tri * (p - 1) * (p - 2) / 2 - quad * (p - 1) * (p - 1);
  }
  /* H1Pos pyramids: the dofs of the lattice (14, 30, 55 for p = 2, 3, 4), the
   * Bernstein basis of Bergot's space (Gmsh's pyramids' space): hovalid's
   * HV_TYPE_MFEM_POS_PYR14 / _PYR30 / _PYR55 at orders 2 to 4 (Gmsh 14's /
   * 118's / 119's node order, as built above), kept and skipped above that.
   * Order 1 is Gmsh's type 7 (its Bernstein basis is the Lagrange one) */
  /* (H1Pos prisms: their bottom face's dofs transposed, see the face loop) */
  if (g == 7 && p > 1)
    G->gmsh = p == 2 && G->gmsh == 14 ? HV_TYPE_MFEM_POS_PYR14 : p == 3 && G->gmsh == 118 ? HV_TYPE_MFEM_POS_PYR30
              : p == 4 && G->gmsh == 119 ? HV_TYPE_MFEM_POS_PYR55 : -(700 + p);
  G->used = 1;
  return 0;
}

/* ---- hash tables of edges and faces -------------------------------------- */

typedef struct {
  size_t cap, n;       /* cap: power of two */
  uint64_t *k0, *k1;   /* keys (sorted vertex numbers packed); k0 = UINT64_MAX: empty */
  size_t *id;
} hash_t;

static int hash_init(hash_t *h, size_t want) {
  size_t cap = 16, i;
  while (cap < 2 * want) {
    if (cap > SIZE_MAX / 4) return HV_ENOMEM;
    cap *= 2;
  }
  h->cap = cap; h->n = 0;
  h->k0 = malloc(sizeof(uint64_t) * cap);
  h->k1 = malloc(sizeof(uint64_t) * cap);
  h->id = malloc(sizeof(size_t) * cap);
  if (!h->k0 || !h->k1 || !h->id) return HV_ENOMEM;
  for (i = 0; i < cap; i++) h->k0[i] = UINT64_MAX;
  return 0;
}
static void hash_free(hash_t *h) { free(h->k0); free(h->k1); free(h->id); memset(h, 0, sizeof *h); }

/* id of key (k0, k1); a new key gets the next id (*isnew = 1) */
static size_t hash_get(hash_t *h, uint64_t k0, uint64_t k1, int *isnew) {
  uint64_t x = k0 * 0x9E3779B97F4A7C15ull ^ (k1 + 0x632BE59BD9B4E019ull) * 0xC2B2AE3D27D4EB4Full;
  size_t i = (size_t)(x ^ (x >> 29)) & (h->cap - 1);
  while (h->k0[i] != UINT64_MAX) {
    if (h->k0[i] == k0 && h->k1[i] == k1) { *isnew = 0; return h->id[i]; }
    i = (i + 1) & (h->cap - 1);
  }
  h->k0[i] = k0; h->k1[i] = k1; h->id[i] = h->n;
  *isnew = 1;
  return h->n++;
}

/* ---- the finite element collection ---------------------------------------- */

enum { FAM_H1 = 1, FAM_L2 = 2 };
enum { POS_EQUI = 0, POS_BERN = 1, POS_OTHER = 2, POS_GL = 3, POS_CGL = 4 };
typedef struct {
  int fam, order, dim, pos;
  int cubic; /* legacy "Cubic": its hexahedron's interior order */
  int legacy; /* "Linear", "Quadratic", "Cubic" */
  long line;  /* of the FiniteElementCollection */
} fec_t;

/* "H1_2D_P2", "H1@U_3D_P3", "H1Pos_3D_P2", "L2_T1_2D_P3", "L2_3D_P1", "Linear", ... */
static int parse_fec(lx_t *r, const char *t, size_t n, int dim, fec_t *f) {
  char s[64];
  int d = 0, p = -1, b = -1, k = 0;
  char x = 0;
  long line = r->tline;
  memset(f, 0, sizeof *f);
  if (n >= sizeof s) return ufail(r, line, "FiniteElementCollection '%.40s...' is not one hovalid reads", t);
  memcpy(s, t, n); s[n] = 0;
  if (!strcmp(s, "Linear") || !strcmp(s, "Quadratic") || !strcmp(s, "Cubic")) {
    f->fam = FAM_H1; f->dim = dim; f->pos = POS_EQUI;
    f->order = s[0] == 'L' ? 1 : s[0] == 'Q' ? 2 : 3;
    f->cubic = s[0] == 'C';
    f->legacy = 1; f->line = line;
    return 0;
  }
  if (sscanf(s, "H1_%dD_P%d%n", &d, &p, &k) == 2 && !s[k]) { f->fam = FAM_H1; b = 1; }
  else if (sscanf(s, "H1Pos_%dD_P%d%n", &d, &p, &k) == 2 && !s[k]) { f->fam = FAM_H1; b = 2; }
  else if (sscanf(s, "H1@%c_%dD_P%d%n", &x, &d, &p, &k) == 3 && !s[k]) {
    f->fam = FAM_H1;
    b = x == 'G' ? 1 : x == 'P' ? 2 : x == 'U' ? 4 : x == 'c' ? 7 : -1;
  } else if (sscanf(s, "L2_T%d_%dD_P%d%n", &b, &d, &p, &k) == 3 && !s[k]) f->fam = FAM_L2;
  else if (sscanf(s, "L2_%dD_P%d%n", &d, &p, &k) == 2 && !s[k]) { f->fam = FAM_L2; b = 0; }
  if (!f->fam || b < 0 || b == 6 || b > 7)
    return ufail(r, line, "FiniteElementCollection '%s' is not one hovalid reads (H1_, H1@U_, H1@c_, H1Pos_, "
                 "L2_T0..5,7_, Linear, Quadratic, Cubic)", s);
  if (d != dim) return lfail(r, line, "FiniteElementCollection '%s' is %dD, the mesh %dD", s, d, dim);
  if (p < 1 || p > MAXP) return ufail(r, line, "FiniteElementCollection '%s': order %d (hovalid reads 1..%d)", s, p, MAXP);
  f->dim = d; f->order = p; f->line = line;
  /* BasisType: 0 GaussLegendre, 1 GaussLobatto, 2 Positive, 3 OpenUniform,
   * 4 ClosedUniform, 5 OpenHalfUniform, 7 ClosedGL.  GL and closed GL have
   * the equispaced points up to order 2; open bases never do */
  if (b == 2) f->pos = POS_BERN;
  else if (b == 4) f->pos = POS_EQUI;
  else if ((b == 1 || b == 7) && p <= 2) f->pos = POS_EQUI;
  else if (b == 1) f->pos = POS_GL;
  else if (b == 7) f->pos = POS_CGL; /* (tables for order 3; order 4 skipped) */
  else f->pos = POS_OTHER;
  return 0;
}

/* ---- the reader ---------------------------------------------------------- */

typedef struct {
  size_t ne, nb, nv;
  unsigned char *geom;  /* ne */
  size_t *voff;         /* ne + 1 */
  size_t *vtx;          /* element vertices */
  long *eline;          /* ne: line of each element */
  size_t *bvtx; size_t nbv;  /* boundary vertices */
  size_t cap, bcap;
  /* legacy NC meshes (GridFunction::LegacyNCReorder): per vertex, the index
   * its nodes' vertex dofs have in the file and that orients its edges */
  size_t *lkey;
} top_t;

static void top_free(top_t *T) {
  free(T->geom); free(T->voff); free(T->vtx); free(T->eline); free(T->bvtx); free(T->lkey);
  memset(T, 0, sizeof *T);
}

static int push_v(size_t **a, size_t *n, size_t *cap, size_t v) {
  if (*n == *cap) {
    size_t nc = *cap ? 2 * *cap : 64;
    size_t *na = nc < SIZE_MAX / 16 ? realloc(*a, sizeof(size_t) * nc) : NULL;
    if (!na) return HV_ENOMEM;
    *a = na; *cap = nc;
  }
  (*a)[(*n)++] = v;
  return 0;
}

/* one element line: attribute, geometry, vertices; kind "element" or
 * "boundary element".  *maxv, *maxl: the largest vertex index and its line. */
static int read_elem(lx_t *r, const char *kind, size_t idx, int want_dim, int *geom, size_t **vtx, size_t *nv,
                     size_t *cap, long long *maxv, long *maxl) {
  long long a, g, v;
  int k;
  long line;
  if (geti(r, &a, INT_MIN, INT_MAX, "an attribute")) return r->rc;
  line = r->tline;
  if (geti(r, &g, 0, 7, "a geometry type")) return r->rc;
  if (r->tline != line) return lfail(r, line, "%s %zu: the line ends after its attribute", kind, idx);
  if (gdim[g] != want_dim)
    return lfail(r, line, "%s %zu: a %s (geometry %lld) in a %dD mesh", kind, idx, gname[g], g,
                 kind[0] == 'e' ? want_dim : want_dim + 1);
  for (k = 0; k < gnv[g]; k++) {
    const char *t; size_t n;
    if (next_line(r) != line)
      return lfail(r, line, "%s %zu: a %s has %d vertices, this line has %d", kind, idx, gname[g], gnv[g], k);
    if (!next(r, &t, &n) || !parse_ll(t, n, &v))
      return lfail(r, line, "%s %zu: expected a vertex index (an integer), found '%.*s'", kind, idx,
                   (int)(n < 40 ? n : 40), t);
    if (v < 0 || v > INT_MAX) return lfail(r, line, "%s %zu: vertex index %lld is out of range", kind, idx, v);
    if (v > *maxv) { *maxv = v; *maxl = line; }
    if (push_v(vtx, nv, cap, (size_t)v)) return nomem(r);
  }
  if (next_line(r) == line)
    return lfail(r, line, "%s %zu: a %s has %d vertices, this line has more numbers", kind, idx, gname[g], gnv[g]);
  *geom = (int)g;
  return 0;
}

/* attribute_sets / bdr_attribute_sets (v1.3): count, then per set a quoted
 * name and an array (count, values); read and dropped */
static int read_attr_sets(lx_t *r, const char *sec) {
  long long ns, i, k, j, v;
  if (expect(r, sec)) return r->rc;
  if (geti(r, &ns, 0, LLONG_MAX, "a set count") || fits(r, ns, 2, "attribute sets")) return r->rc;
  for (i = 0; i < ns; i++) {
    const char *t; size_t n;
    long line;
    if (!next(r, &t, &n)) return lfail(r, r->tline, "unexpected end of file: expected a set name");
    line = r->tline;
    if (t[0] != '"') return lfail(r, line, "expected a quoted set name, found '%.*s'", (int)(n < 40 ? n : 40), t);
    while (n < 2 || t[n - 1] != '"') { /* a name with spaces */
      if (next_line(r) != line || !next(r, &t, &n)) return lfail(r, line, "set name without its closing quote");
    }
    if (geti(r, &k, 0, LLONG_MAX, "an attribute count") || fits(r, k, 1, "attributes")) return r->rc;
    for (j = 0; j < k; j++) if (geti(r, &v, INT_MIN, INT_MAX, "an attribute")) return r->rc;
  }
  return 0;
}

/* ---- non-conforming meshes ("MFEM NC mesh v1.0") --------------------------
 *
 * The file holds MFEM's refinement tree (NCMesh::NCMesh(std::istream &, ...),
 * mesh/ncmesh.cpp): rows "rank attr geom ref_type children-or-vertices"
 * (geom -1: an unused slot), the roots first; optional boundary,
 * vertex_parents (a vertex made as the midpoint of two others), root_state
 * (the Hilbert curve's state of each root); then 'coordinates' (top-level
 * vertices, by node id) or a 'nodes' GridFunction.  MFEM's leaf Mesh, which
 * the GridFunction lives on, is rebuilt here as MFEM builds it:
 *  - elements: the leaves in NCMesh::CollectLeafElements order, root by
 *    root, depth first; children of a quadrilateral refined XY (ref_type 3)
 *    and of a hexahedron refined XYZ (7) in the Hilbert order of the parent's
 *    state (quad/hex_hilbert_child_order / _state, ncmesh_tables.hpp), the
 *    other children in the order given, the state handed down unchanged; the
 *    leaf's vertices as listed;
 *  - vertices (NCMesh::UpdateVertices): first the top-level ones (no parents)
 *    in increasing node id, then the others in leaf order, element by element;
 *  - edges, faces and dofs: the ordinary Mesh code on those elements, as for a
 *    conforming mesh (the GridFunction holds every dof of the non-conforming
 *    space, slave ones included), so the conforming path below gathers them;
 *  - straight meshes: a vertex with parents sits at (p1 + p2) * 0.5
 *    (NCMesh::CalcVertexPos), recursively.
 * Checked against MFEM 4.10 by tools/make_mfem_nc_testdata.py.  Refused:
 * parallel parts (a 'rank' section or leaves of another rank, which MFEM
 * leaves out of the serial Mesh), pyramids (MFEM reads 8 children for a
 * pyramid's 10), refinement types MFEM does not make for the geometry, and
 * every inconsistent tree (a child out of range, unused, or of two parents;
 * roots after non-roots; elements no root reaches) or vertex hierarchy
 * (unknown vertices, a vertex given parents twice, two vertices with the same
 * parents, cycles).  Walks are iterative with explicit stacks: linear time,
 * no recursion depth.
 *
 * The legacy form (MFEM <= 4.0: "MFEM mesh v1.1" with vertex_parents, read by
 * NCMesh::LoadLegacyFormat) fills the same tables: rows "attr geom vertices"
 * are the leaves, in the order the Mesh keeps (its element numbers); a
 * required boundary; optional vertex_parents; optional coarse_elements, rows
 * "ref_type children" numbered after the leaves, each child an element
 * defined before it, geometry that of the first child; the roots are the
 * elements no row has as child, in that numbering; then 'vertices': a count
 * and 'nodes', or the space dimension and every vertex's coordinates by id,
 * of which MFEM keeps the top-level ones.  MFEM's Mesh numbers the vertices
 * in the tree's order but reorders the file's nodes (GridFunction::
 * LegacyNCReorder): vertex dofs are by vertex id, edges oriented from the
 * lower id, faces and interiors as for the Mesh (T->lkey).  Checked against
 * MFEM 4.10 by tools/make_mfem_legacy_testdata.py. */

static int cmp_u64(const void *a, const void *b) {
  uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
  return x < y ? -1 : x > y;
}

static const int nc_nch[8] = {0, 2, 2, 4, 2, 4, 4, 8}; /* ref_type_num_children */
static const signed char quad_hord[8][4] = {{0, 1, 2, 3}, {0, 3, 2, 1}, {1, 2, 3, 0}, {1, 0, 3, 2},
                                            {2, 3, 0, 1}, {2, 1, 0, 3}, {3, 0, 1, 2}, {3, 2, 1, 0}};
static const signed char quad_hst[8][4] = {{1, 0, 0, 5}, {0, 1, 1, 4}, {3, 2, 2, 7}, {2, 3, 3, 6},
                                           {5, 4, 4, 1}, {4, 5, 5, 0}, {7, 6, 6, 3}, {6, 7, 7, 2}};
static const signed char hex_hord[24][8] = {
  {0, 1, 2, 3, 7, 6, 5, 4}, {0, 3, 7, 4, 5, 6, 2, 1}, {0, 4, 5, 1, 2, 6, 7, 3}, {1, 0, 3, 2, 6, 7, 4, 5},
  {1, 2, 6, 5, 4, 7, 3, 0}, {1, 5, 4, 0, 3, 7, 6, 2}, {2, 1, 5, 6, 7, 4, 0, 3}, {2, 3, 0, 1, 5, 4, 7, 6},
  {2, 6, 7, 3, 0, 4, 5, 1}, {3, 0, 4, 7, 6, 5, 1, 2}, {3, 2, 1, 0, 4, 5, 6, 7}, {3, 7, 6, 2, 1, 5, 4, 0},
  {4, 0, 1, 5, 6, 2, 3, 7}, {4, 5, 6, 7, 3, 2, 1, 0}, {4, 7, 3, 0, 1, 2, 6, 5}, {5, 1, 0, 4, 7, 3, 2, 6},
  {5, 4, 7, 6, 2, 3, 0, 1}, {5, 6, 2, 1, 0, 3, 7, 4}, {6, 2, 3, 7, 4, 0, 1, 5}, {6, 5, 1, 2, 3, 0, 4, 7},
  {6, 7, 4, 5, 1, 0, 3, 2}, {7, 3, 2, 6, 5, 1, 0, 4}, {7, 4, 0, 3, 2, 1, 5, 6}, {7, 6, 5, 4, 0, 1, 2, 3}};
static const signed char hex_hst[24][8] = {
  {1, 2, 2, 7, 7, 21, 21, 17}, {2, 0, 0, 22, 22, 16, 16, 8},  {0, 1, 1, 15, 15, 6, 6, 23},
  {4, 5, 5, 10, 10, 18, 18, 14}, {5, 3, 3, 19, 19, 13, 13, 11}, {3, 4, 4, 12, 12, 9, 9, 20},
  {8, 7, 7, 17, 17, 23, 23, 2},  {6, 8, 8, 0, 0, 15, 15, 22},   {7, 6, 6, 21, 21, 1, 1, 16},
  {11, 10, 10, 14, 14, 20, 20, 5}, {9, 11, 11, 3, 3, 12, 12, 19}, {10, 9, 9, 18, 18, 4, 4, 13},
  {13, 14, 14, 5, 5, 19, 19, 10}, {14, 12, 12, 20, 20, 11, 11, 4}, {12, 13, 13, 9, 9, 3, 3, 18},
  {16, 17, 17, 2, 2, 22, 22, 7}, {17, 15, 15, 23, 23, 8, 8, 1},   {15, 16, 16, 6, 6, 0, 0, 21},
  {20, 19, 19, 11, 11, 14, 14, 3}, {18, 20, 20, 4, 4, 10, 10, 12}, {19, 18, 18, 13, 13, 5, 5, 9},
  {23, 22, 22, 8, 8, 17, 17, 0}, {21, 23, 23, 1, 1, 7, 7, 15},   {22, 21, 21, 16, 16, 2, 2, 6}};

/* the refinement types MFEM's NCMesh makes (and so writes) for a geometry */
static int nc_ref_ok(int g, int rt) {
  switch (g) {
  case 2: return rt == 3;
  case 3: return rt >= 1 && rt <= 3;
  case 4: return rt == 7;
  case 5: return rt >= 1 && rt <= 7;
  case 6: return rt == 3 || rt == 4 || rt == 7;
  default: return 0;
  }
}

/* id of key (k0, k1), SIZE_MAX if absent */
static size_t hash_find(const hash_t *h, uint64_t k0, uint64_t k1) {
  uint64_t x = k0 * 0x9E3779B97F4A7C15ull ^ (k1 + 0x632BE59BD9B4E019ull) * 0xC2B2AE3D27D4EB4Full;
  size_t i = (size_t)(x ^ (x >> 29)) & (h->cap - 1);
  while (h->k0[i] != UINT64_MAX) {
    if (h->k0[i] == k0 && h->k1[i] == k1) return h->id[i];
    i = (i + 1) & (h->cap - 1);
  }
  return SIZE_MAX;
}

typedef struct {
  size_t ne;           /* element rows */
  signed char *geom;   /* -1: unused slot */
  unsigned char *rt;   /* ref_type */
  long long *rank;
  size_t *off;         /* ne + 1: into item (children, or a leaf's vertex ids then dense nodes) */
  long long *item;
  long *line;
  size_t *parent;      /* SIZE_MAX: none */
  unsigned char *state; /* root states */
  /* nodes (leaf vertices), dense */
  size_t nn;
  long long *nid;      /* node id */
  size_t *p1, *p2;     /* parents (dense), SIZE_MAX: top-level */
  long *pline;         /* line of the vertex_parents row, 0: none */
  hash_t H, PH;        /* node id -> dense; parent pair -> its vertex */
} nc_t;

static void nc_free(nc_t *N) {
  free(N->geom); free(N->rt); free(N->rank); free(N->off); free(N->item); free(N->line); free(N->parent);
  free(N->state); free(N->nid); free(N->p1); free(N->p2); free(N->pline);
  hash_free(&N->H); hash_free(&N->PH);
  memset(N, 0, sizeof *N);
}

/* an integer of the row begun at line `line` */
static int nc_geti(lx_t *r, long line, long long *v, long long lo, long long hi, const char *row, size_t idx,
                   const char *what) {
  if (next_line(r) != line) return lfail(r, line, "%s %zu: the line ends before its %s", row, idx, what);
  return geti(r, v, lo, hi, what);
}

/* Reads an NC mesh up to its 'coordinates' (then read: m->xyz of the leaf
 * Mesh's vertices) or 'nodes' (*curved = 1, the GridFunction follows); fills
 * T with the leaf Mesh (elements in MFEM's order, MFEM's vertex numbers). */
static int read_nc(lx_t *r, top_t *T, long long *dimp, hv_mesh *m, int *curved, int *vdim, int legacy) {
  nc_t N;
  const char *t; size_t n;
  long long v, dim, cnt, nvert = -1;
  size_t e, i, k, nleaf = 0, nref = 0, nroots = 0, *stk = NULL, *sti = NULL, *vidx = NULL, *order = NULL, *roots = NULL;
  unsigned char *sst = NULL, *mark = NULL;
  double *pos = NULL, *coord = NULL;
  size_t ncoord = 0, icap;
  int sdim = 0, rc = 0, has_vp = 0;
  memset(&N, 0, sizeof N);

  if (expect(r, "dimension") || geti(r, &dim, 1, 3, "the dimension")) goto fail;
  if (dim == 1) { ufail(r, r->tline, "a 1D mesh: hovalid certifies 2D and 3D elements"); goto fail; }
  *dimp = dim;
  if (!next(r, &t, &n)) { lfail(r, r->tline, "unexpected end of file: expected 'elements'"); goto fail; }
  if (legacy) goto elements;
  if (is(t, n, "rank")) {
    if (geti(r, &v, LLONG_MIN / 2, LLONG_MAX / 2, "a rank")) goto fail;
    if (v != 0) {
      ufail(r, r->tline, "rank %lld: a part of a parallel non-conforming mesh (hovalid reads serial ones: rank 0)", v);
      goto fail;
    }
    if (!next(r, &t, &n)) { lfail(r, r->tline, "unexpected end of file: expected 'elements'"); goto fail; }
  }
  if (is(t, n, "sfc_version")) {
    if (geti(r, &v, 0, 0, "the sfc_version (MFEM reads 0)")) goto fail;
    if (!next(r, &t, &n)) { lfail(r, r->tline, "unexpected end of file: expected 'elements'"); goto fail; }
  }
elements:
  if (!is(t, n, "elements")) { lfail(r, r->tline, "expected 'elements', found '%.*s'", (int)(n < 40 ? n : 40), t); goto fail; }

  /* the element rows */
  if (geti(r, &cnt, 0, INT_MAX, "an element count") || fits(r, cnt, 3, "elements")) goto fail;
  N.ne = (size_t)cnt;
  N.geom = malloc(N.ne + 1); N.rt = malloc(N.ne + 1);
  N.rank = malloc(sizeof(long long) * (N.ne + 1));
  N.off = malloc(sizeof(size_t) * (N.ne + 1));
  N.line = malloc(sizeof(long) * (N.ne + 1));
  N.parent = malloc(sizeof(size_t) * (N.ne + 1));
  /* at most 8 numbers a row, each taking 2 bytes or more */
  icap = 8 * N.ne < (r->len - r->pos) / 2 + 1 ? 8 * N.ne : (r->len - r->pos) / 2 + 1;
  N.item = malloc(sizeof(long long) * (icap + 1));
  if (!N.geom || !N.rt || !N.rank || !N.off || !N.line || !N.parent || !N.item) { nomem(r); goto fail; }
  N.off[0] = 0;
  for (e = 0; e < N.ne; e++) {
    long long rk, a, g, rt;
    long line = next_line(r);
    size_t q = N.off[e];
    int c, nc;
    if (line < 0) { lfail(r, r->line, "unexpected end of file: element %zu of %zu is missing", e, N.ne); goto fail; }
    N.line[e] = line; N.parent[e] = SIZE_MAX; N.rt[e] = 0;
    /* legacy rows are leaves: attribute, geometry, vertices */
    if (legacy) rk = 0;
    if ((!legacy && geti(r, &rk, LLONG_MIN / 2, LLONG_MAX / 2, "a rank")) ||
        (legacy ? geti(r, &a, INT_MIN, INT_MAX, "an attribute")
                : nc_geti(r, line, &a, INT_MIN, INT_MAX, "element", e, "attribute")) ||
        nc_geti(r, line, &g, legacy ? 0 : -1, 7, "element", e, "geometry")) goto fail;
    N.rank[e] = rk; N.geom[e] = (signed char)g;
    if (g >= 0) {
      if (gdim[g] != dim) { lfail(r, line, "element %zu: a %s (geometry %lld) in a %lldD mesh", e, gname[g], g, dim); goto fail; }
      if (g == 7) { ufail(r, line, "element %zu: pyramids in non-conforming MFEM meshes are not read", e); goto fail; }
      if (legacy) rt = 0;
      else if (nc_geti(r, line, &rt, 0, 7, "element", e, "refinement type")) goto fail;
      if (rt && !nc_ref_ok((int)g, (int)rt)) {
        lfail(r, line, "element %zu: refinement type %lld is not one MFEM makes for a %s", e, rt, gname[g]);
        goto fail;
      }
      N.rt[e] = (unsigned char)rt;
      nc = rt ? nc_nch[rt] : gnv[g];
      for (c = 0; c < nc; c++) {
        if (nc_geti(r, line, &v, 0, rt ? (long long)N.ne - 1 : INT_MAX, "element", e, rt ? "child index" : "vertex index"))
          goto fail;
        if (q >= icap) { lfail(r, line, "internal error: element rows"); goto fail; }
        N.item[q++] = v;
      }
      if (rt) nref++; else nleaf++;
    }
    if (next_line(r) == line) { lfail(r, line, "element %zu: more numbers on its line than its row has", e); goto fail; }
    N.off[e + 1] = q;
  }

  /* leaf vertices: node ids -> dense numbers (first appearance) */
  for (e = 0, k = 0; e < N.ne; e++) if (N.geom[e] >= 0 && !N.rt[e]) k += N.off[e + 1] - N.off[e];
  if (hash_init(&N.H, k)) { nomem(r); goto fail; }
  N.nid = malloc(sizeof(long long) * (N.off[N.ne] + 1));
  if (!N.nid) { nomem(r); goto fail; }
  for (e = 0; e < N.ne; e++) {
    if (N.geom[e] < 0 || N.rt[e]) continue;
    for (k = N.off[e]; k < N.off[e + 1]; k++) {
      int nw;
      size_t d = hash_get(&N.H, (uint64_t)N.item[k], 0, &nw);
      if (nw) N.nid[d] = N.item[k];
      N.item[k] = (long long)d;
    }
  }
  N.nn = N.H.n;
  N.p1 = malloc(sizeof(size_t) * (N.nn + 1)); N.p2 = malloc(sizeof(size_t) * (N.nn + 1));
  N.pline = calloc(N.nn + 1, sizeof(long));
  if (!N.p1 || !N.p2 || !N.pline) { nomem(r); goto fail; }
  for (i = 0; i < N.nn; i++) N.p1[i] = N.p2[i] = SIZE_MAX;

  if (!next(r, &t, &n)) { lfail(r, r->tline, "unexpected end of file: expected 'coordinates' or 'nodes'"); goto fail; }
  if (legacy && !is(t, n, "boundary")) { lfail(r, r->tline, "expected 'boundary', found '%.*s'", (int)(n < 40 ? n : 40), t); goto fail; }
  if (is(t, n, "boundary")) {
    /* checked and dropped: the leaf Mesh's elements do not depend on it (MFEM
     * looks its faces up by these vertices, so each must be a leaf's) */
    long long nb, a, g;
    if (geti(r, &nb, 0, LLONG_MAX, "a boundary element count") || fits(r, nb, 3, "boundary elements")) goto fail;
    for (i = 0; i < (size_t)nb; i++) {
      long line = next_line(r);
      int c;
      if (line < 0) { lfail(r, r->line, "unexpected end of file: boundary element %zu of %lld is missing", i, nb); goto fail; }
      if (geti(r, &a, INT_MIN, INT_MAX, "an attribute") ||
          nc_geti(r, line, &g, 0, 3, "boundary element", i, "geometry")) goto fail;
      if (gdim[g] != dim - 1) { lfail(r, line, "boundary element %zu: a %s (geometry %lld) in a %lldD mesh", i, gname[g], g, dim); goto fail; }
      for (c = 0; c < gnv[g]; c++) {
        if (nc_geti(r, line, &v, 0, INT_MAX, "boundary element", i, "vertex index")) goto fail;
        if (hash_find(&N.H, (uint64_t)v, 0) == SIZE_MAX) {
          lfail(r, line, "boundary element %zu: vertex %lld is not a vertex of any leaf element", i, v);
          goto fail;
        }
      }
      if (next_line(r) == line) { lfail(r, line, "boundary element %zu: a %s has %d vertices, this line has more numbers", i, gname[g], gnv[g]); goto fail; }
    }
    if (!next(r, &t, &n)) { lfail(r, r->tline, "unexpected end of file: expected 'coordinates' or 'nodes'"); goto fail; }
  }
  if (is(t, n, "vertex_parents")) {
    long long np;
    has_vp = 1;
    if (geti(r, &np, 0, LLONG_MAX, "a vertex_parents count") || fits(r, np, 3, "vertex parents")) goto fail;
    if (hash_init(&N.PH, (size_t)np)) { nomem(r); goto fail; }
    for (i = 0; i < (size_t)np; i++) {
      long long id[3];
      size_t d[3];
      int c, nw;
      long line = next_line(r);
      if (line < 0) { lfail(r, r->line, "unexpected end of file: vertex_parents row %zu of %lld is missing", i, np); goto fail; }
      if (geti(r, &id[0], 0, INT_MAX, "a vertex id") || nc_geti(r, line, &id[1], 0, INT_MAX, "vertex_parents row", i, "first parent") ||
          nc_geti(r, line, &id[2], 0, INT_MAX, "vertex_parents row", i, "second parent")) goto fail;
      if (next_line(r) == line) { lfail(r, line, "vertex_parents row %zu: more than 3 numbers on its line", i); goto fail; }
      for (c = 0; c < 3; c++) {
        d[c] = hash_find(&N.H, (uint64_t)id[c], 0);
        if (d[c] == SIZE_MAX) {
          lfail(r, line, "vertex_parents: %s %lld is not a vertex of any leaf element", c ? "parent" : "vertex", id[c]);
          goto fail;
        }
      }
      if (id[1] == id[2] || id[0] == id[1] || id[0] == id[2]) {
        lfail(r, line, "vertex_parents: vertex %lld with parents %lld and %lld (a vertex is the midpoint of two others)", id[0], id[1], id[2]);
        goto fail;
      }
      if (N.pline[d[0]]) { lfail(r, line, "vertex_parents: vertex %lld is given parents twice (also line %ld)", id[0], N.pline[d[0]]); goto fail; }
      {
        uint64_t a = (uint64_t)(id[1] < id[2] ? id[1] : id[2]), b = (uint64_t)(id[1] < id[2] ? id[2] : id[1]);
        size_t o = hash_get(&N.PH, a, b, &nw);
        (void)o;
        if (!nw) { lfail(r, line, "vertex_parents: parents (%lld, %lld) already given to another vertex", id[1], id[2]); goto fail; }
      }
      N.p1[d[0]] = d[1]; N.p2[d[0]] = d[2]; N.pline[d[0]] = line;
    }
    if (!next(r, &t, &n)) { lfail(r, r->tline, "unexpected end of file: expected 'coordinates' or 'nodes'"); goto fail; }
  }
  if (legacy && is(t, n, "coarse_elements")) {
    /* rows "ref_type children": a child is a leaf (0..) or an earlier coarse
     * element (numbered after the leaves); geometry that of the first child */
    long long nce, rt, c;
    size_t q, nn;
    long cl = r->tline;
    if (geti(r, &nce, 0, INT_MAX, "a coarse element count") || fits(r, nce, 3, "coarse elements")) goto fail;
    if (hv__add_ovf(N.ne, (size_t)nce, &nn) || nn >= (size_t)INT_MAX) { lfail(r, cl, "too many elements"); goto fail; }
    {
      signed char *g2 = realloc(N.geom, nn + 1);
      if (g2) N.geom = g2;
      unsigned char *r2 = g2 ? realloc(N.rt, nn + 1) : NULL;
      if (r2) N.rt = r2;
      long long *k2 = r2 ? realloc(N.rank, sizeof(long long) * (nn + 1)) : NULL;
      if (k2) N.rank = k2;
      size_t *o2 = k2 ? realloc(N.off, sizeof(size_t) * (nn + 1)) : NULL;
      if (o2) N.off = o2;
      long *l2 = o2 ? realloc(N.line, sizeof(long) * (nn + 1)) : NULL;
      if (l2) N.line = l2;
      size_t *p2 = l2 ? realloc(N.parent, sizeof(size_t) * (nn + 1)) : NULL;
      if (p2) N.parent = p2;
      /* at most 8 children a row, each taking 2 bytes or more */
      icap = N.off[N.ne] + (8 * (size_t)nce < (r->len - r->pos) / 2 + 1 ? 8 * (size_t)nce : (r->len - r->pos) / 2 + 1);
      long long *i2 = p2 ? realloc(N.item, sizeof(long long) * (icap + 1)) : NULL;
      if (i2) N.item = i2;
      if (!i2) { nomem(r); goto fail; }
    }
    q = N.off[N.ne];
    for (i = 0; i < (size_t)nce; i++) {
      size_t x = N.ne;
      long line = next_line(r);
      int j, nch;
      if (line < 0) { lfail(r, r->line, "unexpected end of file: coarse element %zu of %lld is missing", i, nce); goto fail; }
      if (geti(r, &rt, 0, 7, "a refinement type")) goto fail;
      if (!rt) { lfail(r, line, "coarse element %zu: refinement type 0 (a coarse element has children)", i); goto fail; }
      nch = nc_nch[rt];
      N.line[x] = line; N.parent[x] = SIZE_MAX; N.rank[x] = 0; N.rt[x] = (unsigned char)rt;
      for (j = 0; j < nch; j++) {
        if (nc_geti(r, line, &c, 0, INT_MAX, "coarse element", i, "child index")) goto fail;
        if ((size_t)c >= x) {
          lfail(r, line, "coarse element %zu (element %zu): child %lld is not an element defined before it", i, x, c);
          goto fail;
        }
        if (!j) N.geom[x] = N.geom[c];
        else if (N.geom[c] != N.geom[x]) {
          lfail(r, line, "coarse element %zu: child %lld is a %s, its first child a %s", i, c, gname[N.geom[c]], gname[N.geom[x]]);
          goto fail;
        }
        if (q >= icap) { lfail(r, line, "internal error: coarse rows"); goto fail; }
        N.item[q++] = c;
      }
      if (!nc_ref_ok(N.geom[x], (int)rt)) {
        lfail(r, line, "coarse element %zu: refinement type %lld is not one MFEM makes for a %s", i, rt, gname[N.geom[x]]);
        goto fail;
      }
      if (next_line(r) == line) { lfail(r, line, "coarse element %zu: more than %d children on its line", i, nch); goto fail; }
      N.off[x + 1] = q; N.ne++; nref++;
    }
    if (!next(r, &t, &n)) { lfail(r, r->tline, "unexpected end of file: expected 'vertices'"); goto fail; }
  }

  /* the tree: every child used and of one parent, the roots first (NC v1.0),
   * every element reached from a root */
  for (e = 0; e < N.ne; e++) {
    if (N.geom[e] < 0 || !N.rt[e]) continue;
    for (k = N.off[e]; k < N.off[e + 1]; k++) {
      size_t c = (size_t)N.item[k];
      if (N.geom[c] < 0) { lfail(r, N.line[e], "element %zu: child %zu is an unused element", e, c); goto fail; }
      if (c == e) { lfail(r, N.line[e], "element %zu is its own child (a cycle in the refinement tree)", e); goto fail; }
      if (N.parent[c] != SIZE_MAX) {
        lfail(r, N.line[e], "element %zu: child %zu is already a child of element %zu", e, c, N.parent[c]);
        goto fail;
      }
      N.parent[c] = e;
    }
  }
  roots = malloc(sizeof(size_t) * (N.ne + 1));
  if (!roots) { nomem(r); goto fail; }
  /* legacy: the elements no coarse element has, in the file's order
   * (NCMesh::LoadCoarseElements) */
  if (legacy) { for (e = 0; e < N.ne; e++) if (N.parent[e] == SIZE_MAX) roots[nroots++] = e; }
  else while (nroots < N.ne && N.geom[nroots] >= 0 && N.parent[nroots] == SIZE_MAX) { roots[nroots] = nroots; nroots++; }
  for (e = nroots; e < N.ne && !legacy; e++)
    if (N.geom[e] >= 0 && N.parent[e] == SIZE_MAX) {
      lfail(r, N.line[e], "element %zu has no parent, but is not among the first elements (MFEM: the roots come first)", e);
      goto fail;
    }
  if (!nroots && N.ne) { lfail(r, N.line[0], "no root element"); goto fail; }
  N.state = calloc(nroots + 1, 1);
  if (!N.state) { nomem(r); goto fail; }

  /* (legacy: MFEM gives coarse roots Hilbert states, NCMesh::InitRootState,
   * which order its vertex numbers; nothing read here depends on those:
   * elements keep the file's order, vertex dofs go by vertex id, edges are
   * oriented by id and faces framed by their first element.  The states stay
   * 0; the walk below checks the tree) */
  if (!legacy && is(t, n, "root_state")) {
    long long ns, s;
    if (geti(r, &ns, 0, (long long)nroots, "a root_state count (at most the number of roots)")) goto fail;
    for (i = 0; i < (size_t)ns; i++) {
      int g = N.geom[i];
      if (geti(r, &s, 0, g == 5 ? 23 : 7, g == 5 ? "a hexahedron's root state" : "a root state")) goto fail;
      N.state[i] = (unsigned char)s;
    }
    if (!next(r, &t, &n)) { lfail(r, r->tline, "unexpected end of file: expected 'coordinates' or 'nodes'"); goto fail; }
  }
  if (legacy) {
    /* 'vertices': a count, then 'nodes' or the space dimension and the
     * coordinates of every vertex by id; MFEM keeps only the top-level ones
     * (the others are midpoints of their parents) */
    long cl = r->tline;
    if (!is(t, n, "vertices")) { lfail(r, cl, "expected 'vertices', found '%.*s'", (int)(n < 40 ? n : 40), t); goto fail; }
    if (geti(r, &nvert, 0, INT_MAX, "a vertex count")) goto fail;
    if ((size_t)nvert > N.nn) {
      lfail(r, cl, "%lld vertices, the leaf elements have %zu (MFEM gives the others no position)", nvert, N.nn);
      goto fail;
    }
    if (!next(r, &t, &n)) { lfail(r, r->tline, "unexpected end of file: expected the vertex dimension or 'nodes'"); goto fail; }
    if (!is(t, n, "nodes")) {
      r->pos = (size_t)(t - r->buf); r->line = r->tline; /* not consumed */
      t = "coordinates"; n = 11;
    }
  }
  if (is(t, n, "nodes")) *curved = 1;
  else if (is(t, n, "coordinates")) {
    long long nc, sd;
    long cl = r->tline;
    /* (MFEM reads no space dimension after a count of 0) */
    if (legacy) nc = nvert;
    else if (geti(r, &nc, 0, LLONG_MAX, "a coordinate count")) goto fail;
    sd = dim;
    if (nc && geti(r, &sd, dim, 3, "the space dimension")) goto fail;
    if (fits(r, nc, (size_t)sd, "vertex coordinates")) goto fail;
    ncoord = (size_t)nc; sdim = (int)sd;
    coord = calloc(3 * ncoord + 1, sizeof(double));
    if (!coord) { nomem(r); goto fail; }
    for (i = 0; i < ncoord * (size_t)sdim; i++)
      if (getd(r, &coord[3 * (i / (size_t)sdim) + i % (size_t)sdim], "a vertex coordinate")) goto fail;
    for (i = 0; i < N.nn; i++)
      if (N.p1[i] == SIZE_MAX && (uint64_t)N.nid[i] >= ncoord) {
        lfail(r, cl, "top-level vertex %lld has no coordinates (%zu given)", N.nid[i], ncoord);
        goto fail;
      }
    *vdim = sdim;
  } else {
    lfail(r, r->tline, "expected 'coordinates' or 'nodes', found '%.*s'", (int)(n < 40 ? n : 40), t);
    goto fail;
  }

  /* the vertex hierarchy has no cycle; straight: the positions */
  stk = malloc(sizeof(size_t) * (N.nn + 1));
  mark = calloc(N.nn + 1, 1);
  pos = calloc(3 * N.nn + 1, sizeof(double));
  if (!stk || !mark || !pos) { nomem(r); goto fail; }
  for (i = 0; i < N.nn; i++) {
    size_t sp = 0;
    if (mark[i] == 2) continue;
    stk[sp++] = i; mark[i] = 1;
    while (sp) {
      size_t d = stk[sp - 1], a = N.p1[d], b = N.p2[d];
      int c;
      if (a == SIZE_MAX) {
        if (coord) for (c = 0; c < 3; c++) pos[3 * d + c] = coord[3 * (size_t)N.nid[d] + c];
        mark[d] = 2; sp--; continue;
      }
      if (mark[a] == 1 || mark[b] == 1) {
        lfail(r, N.pline[d], "vertex_parents: vertex %lld depends on itself (a cycle)", N.nid[d]);
        goto fail;
      }
      if (!mark[a]) { stk[sp++] = a; mark[a] = 1; continue; }
      if (!mark[b]) { stk[sp++] = b; mark[b] = 1; continue; }
      for (c = 0; c < 3; c++) pos[3 * d + c] = (pos[3 * a + c] + pos[3 * b + c]) * 0.5;
      mark[d] = 2; sp--;
    }
  }

  /* leaf order: depth first from the roots, Hilbert order where MFEM uses it */
  free(stk); free(mark);
  stk = malloc(sizeof(size_t) * (N.ne + 1));
  mark = calloc(N.ne + 1, 1);
  sti = malloc(sizeof(size_t) * (N.ne + 1));
  sst = malloc(N.ne + 1);
  order = malloc(sizeof(size_t) * (nleaf + 1));
  if (!stk || !mark || !sti || !sst || !order) { nomem(r); goto fail; }
  {
    size_t nl = 0, seen = 0;
    for (e = 0; e < nroots; e++) {
      size_t sp = 0;
      stk[sp] = roots[e]; sti[sp] = 0; sst[sp] = N.state[e]; sp++;
      while (sp) {
        size_t x = stk[sp - 1], j = sti[sp - 1];
        int g = N.geom[x], rt = N.rt[x], s = sst[sp - 1];
        if (j == 0) { seen++; mark[x] = 1; }
        if (!rt) {
          if (N.rank[x] != 0) {
            ufail(r, N.line[x], "element %zu: a leaf of rank %lld (a part of a parallel mesh; hovalid reads serial ones)", x, N.rank[x]);
            goto fail;
          }
          order[nl++] = x; sp--; continue;
        }
        if (j == (size_t)nc_nch[rt]) { sp--; continue; }
        sti[sp - 1] = j + 1;
        {
          int ch = (int)j, st = s;
          if (g == 3 && rt == 3) { ch = quad_hord[s][j]; st = quad_hst[s][j]; }
          else if (g == 5 && rt == 7) { ch = hex_hord[s][j]; st = hex_hst[s][j]; }
          size_t c = (size_t)N.item[N.off[x] + (size_t)ch];
          if (mark[c]) { lfail(r, N.line[x], "element %zu: child %zu is reached twice", x, c); goto fail; }
          stk[sp] = c; sti[sp] = 0; sst[sp] = (unsigned char)st; sp++;
        }
      }
    }
    for (e = 0; e < N.ne && seen != nleaf + nref; e++)
      if (N.geom[e] >= 0 && !mark[e]) {
        lfail(r, N.line[e], "element %zu is not reached from any root (a cycle in the refinement tree)", e);
        goto fail;
      }
    if (nl != nleaf) { lfail(r, 0, "internal error: the leaves"); goto fail; }
  }

  /* MFEM's vertex numbers: top-level vertices by node id, then the others in
   * leaf order */
  vidx = malloc(sizeof(size_t) * (N.nn + 1));
  if (!vidx) { nomem(r); goto fail; }
  {
    size_t nt = 0, nv = 0;
    uint64_t *key = malloc(sizeof(uint64_t) * (N.nn + 1));
    if (!key || N.nn >= (size_t)1 << 32) { free(key); nomem(r); goto fail; }
    for (i = 0; i < N.nn; i++) if (N.p1[i] == SIZE_MAX) key[nt++] = (uint64_t)N.nid[i] << 32 | i;
    qsort(key, nt, sizeof *key, cmp_u64);
    for (i = 0; i < N.nn; i++) vidx[i] = SIZE_MAX;
    for (i = 0; i < nt; i++) vidx[key[i] & 0xFFFFFFFFu] = nv++;
    free(key);
    for (k = 0; k < nleaf; k++)
      for (i = N.off[order[k]]; i < N.off[order[k] + 1]; i++)
        if (vidx[(size_t)N.item[i]] == SIZE_MAX) vidx[(size_t)N.item[i]] = nv++;
    /* the leaf Mesh */
    T->ne = nleaf; T->nv = nv; T->nb = 0; T->nbv = 0;
    T->geom = malloc(nleaf + 1);
    T->voff = malloc(sizeof(size_t) * (nleaf + 1));
    T->eline = malloc(sizeof(long) * (nleaf + 1));
    T->vtx = malloc(sizeof(size_t) * (N.off[N.ne] + 1));
    if (!T->geom || !T->voff || !T->eline || !T->vtx) { nomem(r); goto fail; }
    T->voff[0] = 0;
    /* legacy: the Mesh keeps the file's leaf order (its vertices were
     * numbered in the tree's order above) */
    for (k = 0; k < nleaf; k++) {
      size_t x = legacy ? k : order[k], q = T->voff[k];
      T->geom[k] = (unsigned char)N.geom[x]; T->eline[k] = N.line[x];
      for (i = N.off[x]; i < N.off[x + 1]; i++) T->vtx[q++] = vidx[(size_t)N.item[i]];
      T->voff[k + 1] = q;
    }
    if (legacy && *curved && has_vp) {
      /* the file's vertex dofs are by vertex id (the old numbering) and its
       * edges oriented by it: MFEM reorders them (LegacyNCReorder), which
       * needs the ids to be 0..n-1.  (Without vertex_parents MFEM makes the
       * mesh conforming and reads the nodes as they are.) */
      T->lkey = malloc(sizeof(size_t) * (nv + 1));
      if (!T->lkey) { nomem(r); goto fail; }
      for (i = 0; i < N.nn; i++) {
        if ((uint64_t)N.nid[i] >= N.nn) {
          lfail(r, 0, "vertex id %lld: a curved legacy mesh's vertex ids are 0..%zu (MFEM reorders its nodes by them)",
                N.nid[i], N.nn - 1);
          goto fail;
        }
        T->lkey[vidx[i]] = (size_t)N.nid[i];
      }
    }
    if (!*curved) {
      m->nnodes = nv;
      m->xyz = calloc(3 * nv + 1, sizeof(double));
      if (!m->xyz) { nomem(r); goto fail; }
      for (i = 0; i < N.nn; i++) memcpy(&m->xyz[3 * vidx[i]], &pos[3 * i], 3 * sizeof(double));
    }
  }
  goto done;
fail:
  rc = r->rc ? r->rc : HV_EFORMAT;
done:
  free(stk); free(sti); free(sst); free(order); free(vidx); free(mark); free(pos); free(coord); free(roots);
  nc_free(&N);
  return rc;
}

int hv__read_mfem_mesh_buf(const char *path, char *buf, size_t len, hv_mesh *m, char *err, size_t errlen) {
  lx_t R = {path, buf, len, 0, 1, 1, err, errlen, 0}, *r = &R;
  top_t T;
  geo_t G[8];
  hash_t EH, FH;
  fec_t fec;
  size_t *fframe = NULL, *foff = NULL, *ioff = NULL, *eid = NULL, *fid = NULL, *vmap = NULL;
  unsigned char *fgeo = NULL;
  char fecname[48] = "";
  long long dim, v, maxv = -1;
  long maxl = 0;
  int version, curved = 0, vdim = 0, ordering = 1, g, rc;
  const char *t; size_t n;
  size_t i, e, hpos = 0;
  long hline = 1;

  memset(m, 0, sizeof *m);
  memset(&T, 0, sizeof T);
  memset(G, 0, sizeof G);
  memset(&EH, 0, sizeof EH); memset(&FH, 0, sizeof FH);
  if (err && errlen) err[0] = 0;

  /* the first line names the format */
  {
    size_t p = 0, q;
    if (len >= 3 && !memcmp(buf, "\xEF\xBB\xBF", 3)) p = 3;
    while (p < len && issep(buf[p])) { if (buf[p] == '\n') R.line++; p++; }
    for (q = p; q < len && buf[q] != '\n'; q++) {}
    size_t e2 = q;
    while (e2 > p && issep(buf[e2 - 1])) e2--;
    R.tline = R.line;
    t = buf + p; n = e2 - p;
    if (is(t, n, "MFEM mesh v1.0")) version = 10;
    else if (is(t, n, "MFEM mesh v1.1")) version = 11;
    else if (is(t, n, "MFEM mesh v1.2")) version = 12;
    else if (is(t, n, "MFEM mesh v1.3")) version = 13;
    else if (is(t, n, "MFEM NC mesh v1.0")) version = NCVER;
    else if (n >= 12 && !memcmp(t, "MFEM NC mesh", 12)) {
      ufail(r, R.line, "'%.*s': hovalid reads non-conforming MFEM meshes of version 1.0 (MFEM NC mesh v1.0)",
            (int)(n < 40 ? n : 40), t);
      goto fail;
    } else {
      ufail(r, R.line, "'%.*s' is not an MFEM mesh format hovalid reads (MFEM mesh v1.0-v1.3, MFEM NURBS mesh)",
            (int)(n < 60 ? n : 60), t);
      goto fail;
    }
    R.pos = hpos = q; hline = R.line;
  }

  if (version == NCVER) {
    /* the leaf Mesh of the refinement tree, then as a conforming mesh */
    if (read_nc(r, &T, &dim, m, &curved, &vdim, 0)) goto fail;
    goto nc_join;
  }
  if (expect(r, "dimension") || geti(r, &dim, 1, 3, "the dimension")) goto fail;
  if (dim == 1) { ufail(r, R.tline, "a 1D mesh: hovalid certifies 2D and 3D elements"); goto fail; }

  /* elements */
  if (expect(r, "elements") || geti(r, &v, 0, LLONG_MAX, "an element count")) goto fail;
  if (fits(r, v, (size_t)dim + 3, "elements")) goto fail;
  T.ne = (size_t)v;
  T.geom = malloc(T.ne + 1);
  T.voff = malloc(sizeof(size_t) * (T.ne + 1));
  T.eline = malloc(sizeof(long) * (T.ne + 1));
  if (!T.geom || !T.voff || !T.eline) { nomem(r); goto fail; }
  T.voff[0] = 0;
  for (e = 0; e < T.ne; e++) {
    size_t nv = T.voff[e];
    if (read_elem(r, "element", e, (int)dim, &g, &T.vtx, &nv, &T.cap, &maxv, &maxl)) goto fail;
    T.geom[e] = (unsigned char)g; T.voff[e + 1] = nv; T.eline[e] = R.tline;
  }
  if (version == 13 && read_attr_sets(r, "attribute_sets")) goto fail;

  /* boundary: checked, kept only for the used vertices */
  if (expect(r, "boundary") || geti(r, &v, 0, LLONG_MAX, "a boundary element count")) goto fail;
  if (fits(r, v, (size_t)dim + 2, "boundary elements")) goto fail;
  T.nb = (size_t)v;
  for (e = 0; e < T.nb; e++)
    if (read_elem(r, "boundary element", e, (int)dim - 1, &g, &T.bvtx, &T.nbv, &T.bcap, &maxv, &maxl)) goto fail;
  if (version == 13 && read_attr_sets(r, "bdr_attribute_sets")) goto fail;
  if (version == 11 && next(r, &t, &n) && (is(t, n, "vertex_parents") || is(t, n, "coarse_elements"))) {
    /* MFEM's legacy non-conforming format (NCMesh::LoadLegacyFormat): read
     * again from the top by the machinery of NC v1.0 */
    top_free(&T);
    R.pos = hpos; R.line = hline;
    if (read_nc(r, &T, &dim, m, &curved, &vdim, 1)) goto fail;
    goto nc_join;
  } else if (version == 11) {
    R.pos = (size_t)(t - buf); R.line = R.tline; /* not consumed */
  }

  /* vertices */
  if (expect(r, "vertices") || geti(r, &v, 0, LLONG_MAX, "a vertex count")) goto fail;
  if (fits(r, v, 1, "vertices")) goto fail;
  T.nv = (size_t)v;
  if (maxv >= v) {
    lfail(r, maxl, "vertex index %lld is out of range (the mesh has %lld vertices)", maxv, v);
    goto fail;
  }
  if (!next(r, &t, &n)) { lfail(r, R.tline, "unexpected end of file: expected the vertex dimension or 'nodes'"); goto fail; }
  if (is(t, n, "nodes")) curved = 1;
  else {
    long long sd;
    if (!parse_ll(t, n, &sd) || sd < dim || sd > 3) {
      lfail(r, R.tline, "expected the vertex dimension (%lld..3) or 'nodes', found '%.*s'", dim, (int)(n < 40 ? n : 40), t);
      goto fail;
    }
    vdim = (int)sd;
    if (fits(r, v, (size_t)vdim, "vertex coordinates")) goto fail;
    m->nnodes = T.nv;
    m->xyz = calloc(3 * T.nv + 1, sizeof(double));
    if (!m->xyz) { nomem(r); goto fail; }
    for (i = 0; i < T.nv; i++) {
      int c;
      long line = next_line(r);
      if (line < 0) { lfail(r, R.line, "unexpected end of file: vertex %zu of %zu is missing", i, T.nv); goto fail; }
      for (c = 0; c < vdim; c++) {
        if (next_line(r) != line) {
          lfail(r, line > 0 ? line : R.line, "vertex %zu: expected %d coordinates on its line, found %d", i, vdim, c);
          goto fail;
        }
        if (getd(r, &m->xyz[3 * i + c], "a vertex coordinate")) goto fail;
      }
      if (next_line(r) == line) { lfail(r, line, "vertex %zu: more than %d coordinates on its line", i, vdim); goto fail; }
    }
  }

nc_join:
  if (curved) {
    long long o;
    if (expect(r, "FiniteElementSpace") || expect(r, "FiniteElementCollection:")) goto fail;
    if (!next(r, &t, &n)) { lfail(r, R.tline, "unexpected end of file: expected a FiniteElementCollection name"); goto fail; }
    if (parse_fec(r, t, n, (int)dim, &fec)) goto fail;
    snprintf(fecname, sizeof fecname, "%.*s", (int)(n < 40 ? n : 40), t);
    if (expect(r, "VDim:") || geti(r, &o, dim, 3, "VDim")) goto fail;
    vdim = (int)o;
    if (expect(r, "Ordering:") || geti(r, &o, 0, 1, "Ordering (0 byNODES, 1 byVDIM)")) goto fail;
    ordering = (int)o;
    {
      long l = next_line(r);
      size_t p2 = skip(r, R.pos, &l);
      if (p2 < len && !(buf[p2] == '-' || buf[p2] == '+' || buf[p2] == '.' || (buf[p2] >= '0' && buf[p2] <= '9'))) {
        next(r, &t, &n);
        ufail(r, R.tline, "'%.*s' in a FiniteElementSpace: variable-order or other spaces are not read",
              (int)(n < 40 ? n : 40), t);
        goto fail;
      }
    }
  }

  /* the geometries present, at the mesh's order */
  {
    int p = curved ? fec.order : 1;
    for (e = 0; e < T.ne; e++) {
      g = T.geom[e];
      if (!G[g].used && (rc = geo_build(&G[g], g, p, curved && fec.pos == POS_BERN, curved && fec.fam == FAM_L2 && fec.pos != POS_BERN))) { if (rc == HV_ENOMEM) nomem(r); else lfail(r, 0, "internal error"); goto fail; }
    }
    /* MFEM's legacy Quadratic and Cubic collections have no pyramid (MFEM:
     * "unknown geometry type"): no element to read the nodes as */
    if (curved && fec.legacy && p > 1 && G[7].used) {
      lfail(r, fec.line, "FiniteElementCollection %s has no pyramid element (MFEM refuses such a mesh); H1_3D_P%d "
            "or H1Pos_3D_P%d has", p == 2 ? "Quadratic" : "Cubic", p, p);
      goto fail;
    }
  }

  /* elements of the mesh */
  m->dim = (int)dim;
  m->nelem = T.ne;
  m->gmsh_type = malloc(sizeof(int) * (T.ne + 1));
  m->tag = malloc(sizeof(int64_t) * (T.ne + 1));
  m->conn_ptr = malloc(sizeof(size_t) * (T.ne + 1));
  if (!m->gmsh_type || !m->tag || !m->conn_ptr) { nomem(r); goto fail; }
  m->conn_ptr[0] = 0;
  for (e = 0; e < T.ne; e++) {
    g = T.geom[e];
    m->gmsh_type[e] = G[g].gmsh;
    m->tag[e] = (int64_t)e;
    if (hv__add_ovf(m->conn_ptr[e], (size_t)G[g].nn, &m->conn_ptr[e + 1])) { nomem(r); goto fail; }
  }
  {
    size_t bytes;
    if (hv__array_ovf(m->conn_ptr[T.ne] + 1, sizeof(size_t), 0, &bytes)) { nomem(r); goto fail; }
    m->conn = malloc(bytes);
    if (!m->conn) { nomem(r); goto fail; }
  }

  if (!curved) {
    /* straight: the vertices are the nodes */
    for (e = 0; e < T.ne; e++) {
      const geo_t *Gg = &G[T.geom[e]];
      int k;
      g = T.geom[e];
      for (k = 0; k < gnv[g]; k++)
        m->conn[m->conn_ptr[e] + (size_t)Gg->node[key(1, gvert[g][k][0], gvert[g][k][1], gvert[g][k][2])]] = T.vtx[T.voff[e] + (size_t)k];
    }
  } else {
    const int p = fec.order;
    size_t ndof = 0, nvu = 0, nedge = 0, nface = 0;
    /* every Gmsh node gets a dof */
    for (i = 0; i < m->conn_ptr[T.ne]; i++) m->conn[i] = SIZE_MAX;
    if (fec.fam == FAM_L2) {
      /* L2_T2 (Positive) pyramids are H1Pos's elements (the same Bernstein
       * functions of Bergot's space, one per lattice point: checked with
       * MFEM 4.10's CalcShape, orders 1-4, tools/make_mfem_testdata.py's
       * shape_perm), so geo_build's H1Pos table serves, with the L2 layout:
       * the lattice points of each element in lexicographic order.  The
       * other L2 bases' pyramids ((p + 1)^3 dofs): read, skipped (geo_build) */
      for (e = 0; e < T.ne; e++) {
        const geo_t *Gg = &G[T.geom[e]];
        int k;
        for (k = 0; k < Gg->nn; k++) m->conn[m->conn_ptr[e] + (size_t)Gg->node[Gg->lex[k]]] = ndof + (size_t)k;
        ndof += (size_t)Gg->nn;
      }
    } else {
      size_t tot_e = 0, tot_f = 0;
      /* MFEM removes unused vertices before numbering the dofs */
      vmap = malloc(sizeof(size_t) * (T.nv + 1));
      if (!vmap) { nomem(r); goto fail; }
      for (i = 0; i < T.nv; i++) vmap[i] = SIZE_MAX;
      for (i = 0; i < T.voff[T.ne]; i++) vmap[T.vtx[i]] = 0;
      for (i = 0; i < T.nbv; i++) vmap[T.bvtx[i]] = 0;
      for (i = 0; i < T.nv; i++) if (vmap[i] == 0) vmap[i] = nvu++;
      /* an element naming a vertex twice has no H1 space */
      for (e = 0; e < T.ne && p > 1; e++) {
        size_t a, b;
        for (a = T.voff[e]; a < T.voff[e + 1]; a++)
          for (b = a + 1; b < T.voff[e + 1]; b++)
            if (T.vtx[a] == T.vtx[b]) {
              lfail(r, T.eline[e], "element %zu names vertex %zu twice (no H1 space of order %d exists on it)", e, T.vtx[a], p);
              goto fail;
            }
      }
      for (e = 0; e < T.ne; e++) { tot_e += (size_t)gne[T.geom[e]]; tot_f += (size_t)gnf[T.geom[e]]; }
      eid = malloc(sizeof(size_t) * (tot_e + 1));
      if (!eid || (p > 1 && hash_init(&EH, tot_e))) { nomem(r); goto fail; }
      /* edges in order of first appearance */
      if (p > 1) {
        size_t q = 0;
        for (e = 0; e < T.ne; e++) {
          int j, nw;
          g = T.geom[e];
          for (j = 0; j < gne[g]; j++) {
            size_t a = vmap[T.vtx[T.voff[e] + (size_t)gedge[g][j][0]]], b = vmap[T.vtx[T.voff[e] + (size_t)gedge[g][j][1]]];
            eid[q++] = hash_get(&EH, a < b ? a : b, a < b ? b : a, &nw);
          }
        }
        nedge = EH.n;
      }
      /* faces (3D) in order of first appearance, framed by their first element */
      if (dim == 3 && p > 1) {
        size_t q = 0;
        fid = malloc(sizeof(size_t) * (tot_f + 1));
        fframe = malloc(sizeof(size_t) * 4 * (tot_f + 1));
        fgeo = malloc(tot_f + 1);
        if (!fid || !fframe || !fgeo || hash_init(&FH, tot_f)) { nomem(r); goto fail; }
        for (e = 0; e < T.ne; e++) {
          int j, k, nw;
          g = T.geom[e];
          for (j = 0; j < gnf[g]; j++) {
            size_t s[4], srt[4], tmp;
            int nfv = gface[g][j][3] < 0 ? 3 : 4, x, y;
            for (k = 0; k < nfv; k++) s[k] = srt[k] = vmap[T.vtx[T.voff[e] + (size_t)gface[g][j][k]]];
            for (x = 0; x < nfv; x++)
              for (y = x + 1; y < nfv; y++) if (srt[y] < srt[x]) { tmp = srt[x]; srt[x] = srt[y]; srt[y] = tmp; }
            uint64_t k0 = (uint64_t)srt[0] << 32 | srt[1], k1 = (uint64_t)srt[2] << 32 | (nfv == 4 ? srt[3] : 0xFFFFFFFFu);
            size_t f = hash_get(&FH, k0, k1, &nw);
            fid[q++] = f;
            if (nw) {
              for (k = 0; k < 4; k++) fframe[4 * f + (size_t)k] = k < nfv ? s[k] : SIZE_MAX;
              fgeo[f] = (unsigned char)nfv;
            }
          }
        }
        nface = FH.n;
      }
      /* dof offsets: vertices, edges, faces, interiors */
      ndof = nvu;
      if (hv__mul_ovf(nedge, (size_t)(p - 1), &i) || hv__add_ovf(ndof, i, &ndof)) { nomem(r); goto fail; }
      foff = malloc(sizeof(size_t) * (nface + 1));
      ioff = malloc(sizeof(size_t) * (T.ne + 1));
      if (!foff || !ioff) { nomem(r); goto fail; }
      for (i = 0; i < nface; i++) {
        foff[i] = ndof;
        ndof += fgeo[i] == 3 ? (size_t)((p - 1) * (p - 2) / 2) : (size_t)((p - 1) * (p - 1));
      }
      for (e = 0; e < T.ne; e++) { ioff[e] = ndof; ndof += (size_t)G[T.geom[e]].nint; }
      /* every element's nodes */
      {
        size_t qe = 0, qf = 0;
        for (e = 0; e < T.ne; e++) {
          const geo_t *Gg;
          size_t *cn = m->conn + m->conn_ptr[e];
          const size_t *ev = T.vtx + T.voff[e];
          int k, j, A[8][3], c;
          g = T.geom[e];
          Gg = &G[g];
          for (k = 0; k < gnv[g]; k++) {
            for (c = 0; c < 3; c++) A[k][c] = p * gvert[g][k][c];
            put(cn, Gg, p, A[k][0], A[k][1], A[k][2], T.lkey ? T.lkey[ev[k]] : vmap[ev[k]]);
          }
          for (j = 0; j < gne[g]; j++, qe++) {
            int lo = gedge[g][j][0], hi = gedge[g][j][1], s;
            if (T.lkey ? T.lkey[ev[lo]] > T.lkey[ev[hi]] : vmap[ev[lo]] > vmap[ev[hi]]) { lo = gedge[g][j][1]; hi = gedge[g][j][0]; }
            for (s = 1; s < p; s++) {
              int P[3];
              for (c = 0; c < 3; c++) P[c] = A[lo][c] + s * (A[hi][c] - A[lo][c]) / p;
              put(cn, Gg, p, P[0], P[1], P[2], nvu + eid[qe] * (size_t)(p - 1) + (size_t)(s - 1));
            }
          }
          for (j = 0; j < gnf[g] && dim == 3 && p > 1; j++, qf++) {
            size_t f = fid[qf], dof = foff[f];
            int ls[4] = {0, 0, 0, 0}, nfv = fgeo[f], a, b, last;
            /* the face's frame vertices as local vertices of this element */
            for (a = 0; a < nfv; a++)
              for (k = 0; k < gnv[g]; k++)
                if (vmap[ev[k]] == fframe[4 * f + (size_t)a]) ls[a] = k;
            last = nfv == 3 ? ls[2] : ls[3];
            for (b = 1; b < p; b++)
              for (a = 1; a < p; a++) {
                int P[3];
                if (nfv == 3 && a + b >= p) continue;
                for (c = 0; c < 3; c++)
                  P[c] = A[ls[0]][c] + a * (A[ls[1]][c] - A[ls[0]][c]) / p + b * (A[last][c] - A[ls[0]][c]) / p;
                /* MFEM's H1Pos wedge (H1Pos_WedgeElement) orders its bottom
                 * face's dofs as its triangle's, (0, 1, 2), not in the face's
                 * frame (0, 2, 1) as H1's wedge: the point (x, y, 0) of the
                 * H1 layout is (y, x, 0) (measured with MFEM 4.10 against
                 * H1@U_3D_Pp, p = 4, 5, 6, every element and lattice point,
                 * faces in every orientation; the top face is H1's) */
                if (g == 6 && j == 0 && fec.pos == POS_BERN) { int t = P[0]; P[0] = P[1]; P[1] = t; }
                put(cn, Gg, p, P[0], P[1], P[2], dof++);
              }
          }
          /* the rest: the interior, lexicographic (the legacy Cubic hexahedron:
           * the bottom square counterclockwise, then the top one) */
          if (g == 7 && p > 1 && fec.pos != POS_BERN) { /* MFEM's H1 pyramid interior: after the surface nodes */
            for (k = 0; k < Gg->nint; k++) cn[Gg->nn - Gg->nint + k] = ioff[e] + (size_t)k;
          } else if (fec.cubic && g == 5) {
            static const signed char cub[8][3] = {{1, 1, 1}, {2, 1, 1}, {2, 2, 1}, {1, 2, 1},
                                                  {1, 1, 2}, {2, 1, 2}, {2, 2, 2}, {1, 2, 2}};
            for (k = 0; k < 8; k++) put(cn, Gg, p, cub[k][0], cub[k][1], cub[k][2], ioff[e] + (size_t)k);
          } else {
            size_t dof = ioff[e];
            for (k = 0; k < Gg->nn; k++)
              if (cn[Gg->node[Gg->lex[k]]] == SIZE_MAX) cn[Gg->node[Gg->lex[k]]] = dof++;
            if (dof != ioff[e] + (size_t)Gg->nint) { lfail(r, T.eline[e], "internal error: element %zu's interior", e); goto fail; }
          }
        }
      }
    }
    for (i = 0; i < m->conn_ptr[T.ne]; i++)
      if (m->conn[i] >= ndof) { lfail(r, 0, "internal error: a node without a degree of freedom"); goto fail; }
    /* the values: ndof * vdim numbers */
    {
      size_t need;
      long l = next_line(r);
      if (hv__mul_ovf(ndof, (size_t)vdim * 2, &need) || need > len - R.pos) {
        lfail(r, l > 0 ? l : R.line, "the space %s on this mesh has %zu degrees of freedom x VDim %d, more values "
              "than the %zu bytes left can hold", fecname, ndof, vdim, len - R.pos);
        goto fail;
      }
    }
    m->nnodes = ndof;
    m->xyz = calloc(3 * ndof + 1, sizeof(double));
    if (!m->xyz) { nomem(r); goto fail; }
    for (i = 0; i < ndof * (size_t)vdim; i++) {
      double x;
      size_t dof = ordering ? i / (size_t)vdim : i % ndof, c = ordering ? i % (size_t)vdim : i / ndof;
      if (!next(r, &t, &n)) {
        lfail(r, R.line, "unexpected end of file: the nodes have %zu values, %zu expected (%zu degrees of freedom x VDim %d)",
              i, ndof * (size_t)vdim, ndof, vdim);
        goto fail;
      }
      if (!hv__parse_double(t, n, &x)) {
        lfail(r, R.tline, "expected a node value (a number), found '%.*s'", (int)(n < 40 ? n : 40), t);
        goto fail;
      }
      m->xyz[3 * dof + c] = x;
    }
    /* the basis of every element */
    if (fec.pos != POS_EQUI) {
      m->basis = malloc(sizeof(int) * (T.ne + 1));
      if (!m->basis) { nomem(r); goto fail; }
      for (e = 0; e < T.ne; e++)
        /* (H1Pos pyramids: order 1 is the Lagrange pyramid, orders 2-4 types of
         * their own, whose number says what the nodes are) */
        m->basis[e] = fec.pos == POS_BERN && T.geom[e] == 7 ? HV_LAGRANGE
                      : fec.pos == POS_BERN ? HV_BEZIER
                      : fec.pos == POS_GL && hv__gl_find(m->gmsh_type[e], HV_GAUSS_LOBATTO) ? HV_GAUSS_LOBATTO
                      : fec.pos == POS_CGL && hv__gl_find(m->gmsh_type[e], HV_CLOSED_GL) ? HV_CLOSED_GL
                      : HV_NODES_OTHER;
    }
  }

  /* the end: v1.2 / v1.3 say so (a parallel mesh's part goes on after
   * mfem_serial_mesh_end: its communication data, not read) */
  if (next(r, &t, &n)) {
    if (is(t, n, "mfem_serial_mesh_end")) { /* the rest is parallel data */ }
    else if (is(t, n, "mfem_mesh_end")) {
      if (next(r, &t, &n)) { lfail(r, R.tline, "unexpected '%.*s' after mfem_mesh_end", (int)(n < 40 ? n : 40), t); goto fail; }
    } else {
      lfail(r, R.tline, curved ? "unexpected '%.*s' after the node values (more values than the space has, or a section hovalid does not know)"
                               : "unexpected '%.*s' after the vertices", (int)(n < 40 ? n : 40), t);
      goto fail;
    }
  } else if (version >= 12 && version != NCVER) {
    lfail(r, R.line, "unexpected end of file: expected 'mfem_mesh_end'");
    goto fail;
  }

  m->planar = m->dim == 2;
  for (i = 1; i < m->nnodes && m->planar; i++) if (m->xyz[3 * i + 2] != m->xyz[2]) m->planar = 0;
  rc = 0;
  goto done;
fail:
  rc = R.rc ? R.rc : HV_EFORMAT;
  hv_mesh_free(m);
done:
  for (g = 0; g < 8; g++) { free(G[g].node); free(G[g].lex); }
  hash_free(&EH); hash_free(&FH);
  free(fframe); free(foff); free(ioff); free(eid); free(fid); free(vmap); free(fgeo);
  top_free(&T);
  return rc;
}

int hv_read_mfem(const char *path, hv_mesh *m, char *err, size_t errlen) {
  return hv__read_file(path, m, err, errlen, hv__read_mfem_mesh_buf, NULL);
}
