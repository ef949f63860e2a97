/* Reader of MFEM's "MFEM NURBS mesh v1.0" and "v1.1" files, both forms:
 *  - patches: per patch "knotvectors", "dimension" and "controlpoints"
 *    (homogeneous: w x, w y, [w z,] w) or "controlpoints_cartesian" (x, y, [z,] w);
 *  - topology: "elements", "edges" (knot vector index, v0, v1), "knotvectors",
 *    "weights" and a "FiniteElementSpace" with one point per degree of freedom.
 * In the topology form the degrees of freedom are numbered as MFEM's
 * NURBSExtension does: vertices first, then the interior points of every edge
 * (in file order, from its lower-numbered vertex to the higher one; its knot
 * vector runs that way too, whichever way the edge is listed), then (3D) the
 * interior points of every face (faces numbered in order of first appearance,
 * element by element, MFEM's hexahedron face order; a face's points from its
 * first element's corner w0, fastest toward w1, then toward w3), then the
 * interior points of every element (direction 0 fastest).  An element takes
 * its edges' and faces' points in its own frame (MFEM's Or1D/Or2D), checked
 * against PyMFEM 4.10 (tools/make_mfem_nurbs_testdata.py).
 * v1.1 adds knot spacing formulas ('spacing', and optionally 'refinements' and
 * 'knotvector_refinements') that MFEM uses only when it refines the mesh:
 * they are read and checked, not used.  "MFEM NURBS NC-patch mesh v1.0"
 * (patches meeting non-conformingly) is read as MFEM's NCNURBSExtension numbers
 * it, see "NC-patch meshes" below; what that needs beyond is refused.
 * The FiniteElementSpace's collection must be "NURBS" or "NURBSp" with every
 * knot vector of order p (MFEM elevates the others).
 * Numbers are kept as written: homogeneous control points are not divided by
 * w (the patch says homogeneous); MFEM's FiniteElementSpace points are
 * Cartesian (its Get2DPatchNets multiplies them by the weights).
 * Hostile input: a section may appear once; a claimed count must fit in the
 * bytes left (2 per number) before anything is allocated for it; edges and
 * faces are found through hash tables and every element's interior offset by
 * one prefix sum (linear time); a face belongs to at most two elements and the
 * topology patches hold at most 8 points per degree of freedom plus their
 * corners in all (a repeated element cannot multiply the memory); the degrees
 * of freedom must be exactly those the weights give (as MFEM reads them).  Every error says "file:line: message" (or "file:
 * message" for what no line shows, like a missing section). */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <stdarg.h>
#include <errno.h>
#include <math.h>
#include <limits.h>
#include <stdint.h>
#include "internal.h"

typedef struct {
  const char *path;
  char *buf;
  size_t len, pos;
  long line, tline;   /* current line; line of the last token read */
  char *err; size_t errlen;
  int rc;
  int pcap;           /* capacity of the mesh's patch array */
} mr_t;

static int vfail(mr_t *r, long line, const char *fmt, va_list ap) {
  return hv__vfail(&r->rc, HV_EFORMAT, r->err, r->errlen, r->path, line, fmt, ap);
}

/* an error at the last token read */
static int mfail(mr_t *r, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vfail(r, r->tline ? r->tline : r->line, fmt, ap);
  va_end(ap);
  return r->rc;
}

/* an error at a given line (0: none applies, "file: message") */
static int lfail(mr_t *r, long line, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vfail(r, line, fmt, ap);
  va_end(ap);
  return r->rc;
}

static int nomem(mr_t *r) { if (!r->rc) r->rc = HV_ENOMEM; return r->rc; }

/* next token, skipping white space and # comments; NUL-terminated in place */
static char *tok(mr_t *r) {
  while (r->pos < r->len) {
    char c = r->buf[r->pos];
    if (c == '#') { while (r->pos < r->len && r->buf[r->pos] != '\n') r->pos++; continue; }
    if (c == '\n') r->line++;
    else if (c != ' ' && c != '\t' && c != '\r' && c != 0) break;
    r->pos++;
  }
  r->tline = r->line;
  if (r->pos >= r->len) return NULL;
  char *t = r->buf + r->pos;
  while (r->pos < r->len && !strchr(" \t\r\n#", r->buf[r->pos]) && r->buf[r->pos]) r->pos++;
  if (r->pos < r->len && r->buf[r->pos] == '#') {
    /* a comment right after the token: skip it, then end the token */
    r->buf[r->pos] = 0;
    while (r->pos < r->len && r->buf[r->pos] != '\n') r->pos++;
  } else if (r->pos < r->len && r->buf[r->pos] == '\n') { r->buf[r->pos] = 0; r->pos++; r->line++; }
  else if (r->pos < r->len) r->buf[r->pos++] = 0;
  return t;
}

/* peek: the next token without consuming it */
static char *peek(mr_t *r) {
  size_t p = r->pos;
  while (p < r->len) {
    char c = r->buf[p];
    if (c == '#') { while (p < r->len && r->buf[p] != '\n') p++; continue; }
    if (c != ' ' && c != '\t' && c != '\r' && c != '\n' && c != 0) break;
    p++;
  }
  return p < r->len ? r->buf + p : NULL;
}

/* does the next token equal w? (not consumed) */
static int peek_is(mr_t *r, const char *w) {
  char *p = peek(r);
  size_t n = strlen(w);
  return p && !strncmp(p, w, n) && (p[n] == 0 || strchr(" \t\r\n#", p[n]));
}

static int geti(mr_t *r, long *v, const char *what) {
  char *t = tok(r), *e;
  if (!t) return mfail(r, "unexpected end of file: expected %s", what);
  errno = 0;
  *v = strtol(t, &e, 10);
  if (*e || e == t || errno) return mfail(r, "expected %s (an integer), found '%.40s'", what, t);
  return 0;
}

/* an index or count in [lo, hi] */
static int getr(mr_t *r, long *v, long lo, long hi, const char *what) {
  if (geti(r, v, what)) return r->rc;
  if (*v < lo || *v > hi) {
    if (hi >= LONG_MAX / 2) return mfail(r, "%s %ld is out of range (at least %ld)", what, *v, lo);
    return mfail(r, "%s %ld is out of range (%ld..%ld)", what, *v, lo, hi);
  }
  return 0;
}

/* A claimed count of n entries of `per` numbers each: every number takes at
 * least 2 bytes (a digit and a separator), so the bytes left must hold them
 * before anything is allocated for them. */
static int fits(mr_t *r, long n, long per, const char *what) {
  size_t need;
  if (n < 0 || per < 0 || hv__mul_ovf((size_t)n, (size_t)per, &need) || hv__mul_ovf(need, 2, &need) ||
      need > r->len - r->pos)
    return mfail(r, "%ld %s claimed, but the %zu bytes left in the file cannot hold them", n, what, r->len - r->pos);
  return 0;
}

static int getd(mr_t *r, double *v, const char *what) {
  char *t = tok(r);
  if (!t) return mfail(r, "unexpected end of file: expected %s", what);
  if (!hv__parse_double(t, strlen(t), v)) return mfail(r, "expected %s (a number), found '%.40s'", what, t);
  if (!isfinite(*v)) return mfail(r, "%s '%.40s' is not a finite number", what, t);
  return 0;
}

static int expect(mr_t *r, const char *w) {
  char *t = tok(r);
  if (!t) return mfail(r, "unexpected end of file: expected '%s'", w);
  if (strcmp(t, w)) return mfail(r, "expected '%s', found '%.40s'", w, t);
  return 0;
}

typedef struct { int order, ncp; double *k; } kv_t;

static int read_kv(mr_t *r, kv_t *kv) {
  long o, n, i;
  if (geti(r, &o, "a knot vector order")) return r->rc;
  if (o < 1 || o > 4) return mfail(r, "knot vector order %ld: hovalid supports 1..4", o);
  if (geti(r, &n, "a control point count")) return r->rc;
  if (n <= o || n > 100000) return mfail(r, "knot vector with %ld control points for order %ld", n, o);
  if (fits(r, n + o + 1, 1, "knots")) return r->rc;
  kv->order = (int)o; kv->ncp = (int)n;
  kv->k = malloc(sizeof(double) * (size_t)(n + o + 1));
  if (!kv->k) return nomem(r);
  for (i = 0; i < n + o + 1; i++) {
    char what[96];
    snprintf(what, sizeof what, "knot %ld of %ld (order %ld, %ld control points)", i + 1, n + o + 1, o, n);
    if (getd(r, &kv->k[i], what)) return r->rc;
    if (i && kv->k[i] < kv->k[i - 1]) return mfail(r, "knot vector is not non-decreasing (knot %ld)", i);
  }
  return 0;
}

/* one patch appended to the mesh: takes ownership of the knots and points
 * (freed here when it fails) */
static int add_patch(mr_t *r, hv_nurbs_mesh *m, int dim, kv_t *kv, double *xyz, double *w, int homog) {
  hv_patch *p;
  int d;
  char msg[200];
  if (m->npatch == r->pcap) {
    int cap = r->pcap ? 2 * r->pcap : 16;
    hv_patch *np = r->pcap < (1 << 29) ? realloc(m->patch, sizeof(hv_patch) * (size_t)cap) : NULL;
    if (!np) {
      for (d = 0; d < 3; d++) { free(kv[d].k); kv[d].k = NULL; }
      free(xyz); free(w);
      return nomem(r);
    }
    m->patch = np; r->pcap = cap;
  }
  p = &m->patch[m->npatch++];
  memset(p, 0, sizeof *p);
  p->dim = dim;
  for (d = 0; d < dim; d++) { p->degree[d] = kv[d].order; p->ncp[d] = kv[d].ncp; p->knots[d] = kv[d].k; kv[d].k = NULL; }
  for (d = dim; d < 3; d++) { free(kv[d].k); kv[d].k = NULL; }
  p->xyz = xyz; p->weights = w; p->homogeneous = homog;
  if (hv_patch_check(p, msg, sizeof msg)) return mfail(r, "patch %d: %s", m->npatch, msg);
  return 0;
}

static int read_patches(mr_t *r, hv_nurbs_mesh *m, int dim) {
  while (peek_is(r, "knotvectors")) {
    kv_t kv[3] = {{0, 0, NULL}, {0, 0, NULL}, {0, 0, NULL}};
    long nkv, d, sd = 0, i, n = 1, c;
    double *x = NULL, *w = NULL;
    int cart = 0;
    char *kind;
    tok(r);
    if (geti(r, &nkv, "the number of knot vectors")) return r->rc;
    if (nkv != dim) return mfail(r, "a patch of a %dD mesh needs %d knot vectors, not %ld", dim, dim, nkv);
    for (d = 0; d < nkv; d++) { if (read_kv(r, &kv[d])) goto bad; n *= kv[d].ncp; } /* <= 10^15 */
    if (expect(r, "dimension") || geti(r, &sd, "the space dimension")) goto bad;
    if (sd != dim) { mfail(r, "patch space dimension %ld differs from the mesh dimension %d", sd, dim); goto bad; }
    kind = tok(r);
    if (!kind || (strcmp(kind, "controlpoints") && strcmp(kind, "controlpoints_homogeneous") &&
                  strcmp(kind, "controlpoints_cartesian"))) {
      mfail(r, "expected 'controlpoints' or 'controlpoints_cartesian'");
      goto bad;
    }
    cart = !strcmp(kind, "controlpoints_cartesian");
    if (fits(r, n, dim + 1, "control points")) goto bad;
    x = malloc(sizeof(double) * (size_t)(n * dim));
    w = malloc(sizeof(double) * (size_t)n);
    if (!x || !w) { nomem(r); goto bad; }
    for (i = 0; i < n; i++) {
      for (c = 0; c < dim; c++) if (getd(r, &x[i * dim + c], "a control point coordinate")) goto bad;
      if (getd(r, &w[i], "a weight")) goto bad;
      if (!(w[i] > 0)) { mfail(r, "control point %ld: weight %g is not > 0", i, w[i]); goto bad; }
    }
    /* homogeneous points stay as given: dividing by w would round them */
    if (add_patch(r, m, dim, kv, x, w, !cart)) return r->rc;
    continue;
  bad:
    for (d = 0; d < 3; d++) free(kv[d].k);
    free(x); free(w);
    return r->rc;
  }
  if (!m->npatch) return mfail(r, "'patches' holds no patch");
  return 0;
}

/* ---- topology form --------------------------------------------------------- */

typedef struct { long kv, v0, v1; } edge_t;

/* edges by their (unordered) pair of vertices: open addressing */
typedef struct { long *slot; size_t mask; const edge_t *e; } etab_t;

static size_t ehash(long a, long b) {
  uint64_t h = (uint64_t)a * 0x9e3779b97f4a7c15ull ^ ((uint64_t)b + 0x632be59bd9b4e019ull) * 0xbf58476d1ce4e5b9ull;
  return (size_t)(h ^ (h >> 31));
}

/* the edge joining a and b, *rev = 1 when it runs from b to a; -1 if none */
static long find_edge(const etab_t *t, long a, long b, int *rev) {
  long lo = a < b ? a : b, hi = a < b ? b : a;
  size_t h = ehash(lo, hi) & t->mask;
  while (t->slot[h] >= 0) {
    const edge_t *e = &t->e[t->slot[h]];
    if ((e->v0 == lo && e->v1 == hi) || (e->v0 == hi && e->v1 == lo)) { *rev = e->v0 != a; return t->slot[h]; }
    h = (h + 1) & t->mask;
  }
  return -1;
}

typedef struct {
  int dim;
  long nel, nedge, nv, nkv, ndof;
  long *ev, *eline;   /* element vertices, the line of every element */
  edge_t *edges;
  long eline0;        /* line of the 'edges' header */
  kv_t *kvs;
  double *wdof, *xdof;
  long fec_order, fec_line; /* the collection's NURBS<order> (0: "NURBS", variable) */
  int nc;             /* an NC-patch mesh */
  long nv2k, *v2k, *v2kline; /* its vertex_to_knotspan rows (4 or 7 numbers) and their lines */
} topo_t;

/* corner c of the element (MFEM order) in the element's point grid n */
static void corner_ijk(int c, const int *n, int *ijk) {
  ijk[0] = (c == 1 || c == 2 || c == 5 || c == 6) ? n[0] - 1 : 0;
  ijk[1] = (c == 2 || c == 3 || c == 6 || c == 7) ? n[1] - 1 : 0;
  ijk[2] = c >= 4 ? n[2] - 1 : 0;
}

/* faces (3D): by their sorted vertices, like MFEM's face table, which keys a
 * quadrilateral on its three lowest vertices (a fourth that differs is refused) */
typedef struct {
  long w[4];          /* the vertices as the first element lists them (MFEM's face) */
  long off;           /* first interior degree of freedom */
  long n1, n2;        /* interior points along w0 -> w1 and along w0 -> w3 */
  long el, uses;      /* first element, elements that have the face */
} face_t;
typedef struct { long *slot; size_t mask; face_t *f; long n; } ftab_t;

static void sort4(const long *v, long *s) {
  int i, j;
  for (i = 0; i < 4; i++) s[i] = v[i];
  for (i = 1; i < 4; i++)
    for (j = i; j > 0 && s[j - 1] > s[j]; j--) { long t = s[j]; s[j] = s[j - 1]; s[j - 1] = t; }
}

/* the face with the three lowest vertices of v (s: v sorted); -1 if none
 * (*slot then the free slot for it) */
static long find_face(const ftab_t *t, const long *s, size_t *slot) {
  size_t h = (ehash(s[0], s[1]) ^ ehash(s[2], s[1] + 1) * 0x94d049bb133111ebull) & t->mask;
  while (t->slot[h] >= 0) {
    long q[4];
    sort4(t->f[t->slot[h]].w, q);
    if (q[0] == s[0] && q[1] == s[1] && q[2] == s[2]) { *slot = h; return t->slot[h]; }
    h = (h + 1) & t->mask;
  }
  *slot = h;
  return -1;
}

/* MFEM's hexahedron: the corners of each face (Geometry::Constants<CUBE>::FaceVert),
 * in the order that sets the face's frame when the element is the face's first */
static const int hex_faces[6][4] = {{3, 2, 1, 0}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}, {4, 5, 6, 7}};

/* the direction in which corners a and b of the element differ, -1 unless exactly one */
static int corner_dir(int a, int b) {
  /* corner c is at (i, j, k) = (c in {1,2,5,6}, c in {2,3,6,7}, c >= 4) */
  int ia = (a == 1 || a == 2 || a == 5 || a == 6), ja = (a == 2 || a == 3 || a == 6 || a == 7), ka = a >= 4;
  int ib = (b == 1 || b == 2 || b == 5 || b == 6), jb = (b == 2 || b == 3 || b == 6 || b == 7), kb = b >= 4;
  if (a < 0 || b < 0 || (ia != ib) + (ja != jb) + (ka != kb) != 1) return -1;
  return ia != ib ? 0 : ja != jb ? 1 : 2;
}

/* ---- NC-patch meshes ("MFEM NURBS NC-patch mesh v1.0") ----------------------
 * Patches meet non-conformingly: 'vertex_to_knotspan' places hanging vertices
 * on knot-span boundaries of a parent edge (2D) or face (3D).  MFEM's
 * NCNURBSExtension (4.10, GenerateOffsets) then gives a parent ("master") edge
 * or face no degrees of freedom of its own: a master edge takes, from its
 * lower vertex on, the interior points of its pieces (edges of other patches)
 * with the hanging vertices between them (GetMasterEdgeDofs); a master face
 * takes the points of its slave faces, of the edges inside it and of its
 * hanging vertices, placed where they lie (GetMasterFaceDofs), in its own frame.
 * Everything else is numbered as in the conforming form, masters skipped.
 * What MFEM does by other routes is refused, not guessed: pieces that are no
 * patch's edge or face (MFEM's auxiliary edges and faces), a master face not
 * split in both directions or whose corner grid is incomplete, a master entity
 * shared or nested, a face with two opposite master edges (MFEM's
 * FindAdditionalFacesSA), vertex_to_knotspan corners listed across the face's
 * frame (MFEM's Reorder2D transposes it), knot spans whose point counts differ. */
typedef struct { long v0, first, n, line; } master_t; /* pieces pe/pto[first, first + n) from v0 */
typedef struct { long face, goff, n1, n2, line; int s0i, s0j; } parent_t;
typedef struct {
  long *emaster;              /* per edge: master_t index, or -1 */
  long *edl;                  /* per edge: start of its points in dl (masters) */
  long *used;                 /* per edge / face: already a piece or slave */
  master_t *me; long nme;
  long *pe, *pto; long npc;   /* the pieces: edge, vertex it ends at */
  parent_t *pf; long npf;     /* 3D parent faces */
  long *grid; long ngrid;     /* their corner grids, (n1 + 1) x (n2 + 1), i fastest */
  long *fmaster;              /* per face: parent_t index, or -1 */
  long *fdl;                  /* per face: start of its points in dl (masters) */
  long *dl; long ndl;         /* the points of all master entities */
} nc_t;

static long kv_spans(const kv_t *k) {
  long i, n = 0;
  for (i = k->order; i < k->ncp; i++) n += k->k[i] < k->k[i + 1];
  return n;
}

/* interior point k (from the edge's lower vertex) of edge e */
static long edge_dof(const nc_t *nc, const long *eoff, long e, long k) {
  return nc && nc->emaster[e] >= 0 ? nc->dl[nc->edl[e] + k] : eoff[e] + k;
}

/* a piece of a master edge: the edge joining a and b, which must be a patch's */
static int add_piece(mr_t *r, nc_t *nc, const etab_t *et, long line, long a, long b, long master) {
  int rev;
  long e = find_edge(et, a, b, &rev);
  if (e < 0)
    return lfail(r, line, "vertices %ld and %ld on master edge %ld are not joined by an edge of any patch "
                 "(an auxiliary edge in MFEM): not supported", a, b, master);
  if (nc->used[e]) return lfail(r, line, "edge %ld (%ld %ld) is a piece of two master edges: not supported", e, a, b);
  nc->used[e] = 1;
  nc->pe[nc->npc] = e; nc->pto[nc->npc++] = b;
  return 0;
}

static int new_master(mr_t *r, nc_t *nc, long e, long v0, long line) {
  if (nc->emaster[e] >= 0)
    return lfail(r, line, "edge %ld is a master edge twice (listed again, or shared by two master faces): not supported", e);
  nc->emaster[e] = nc->nme;
  nc->me[nc->nme].v0 = v0; nc->me[nc->nme].first = nc->npc; nc->me[nc->nme].n = 0; nc->me[nc->nme].line = line;
  nc->nme++;
  return 0;
}

/* are a and b neighbours in the cycle w? */
static int cyc_adj(const long *w, long a, long b) {
  int k;
  for (k = 0; k < 4; k++)
    if ((w[k] == a && w[(k + 1) % 4] == b) || (w[k] == b && w[(k + 1) % 4] == a)) return 1;
  return 0;
}

/* the master entities from vertex_to_knotspan (structure only) */
static int nc_structure(mr_t *r, const topo_t *T, nc_t *nc, const etab_t *et, const ftab_t *ft) {
  int dim = T->dim, rev;
  long cols = dim == 2 ? 4 : 7, np = dim == 2 ? 2 : 4, i, j, k;
  for (i = 0; i < T->nv2k; i = j) {
    const long *R = T->v2k + i * cols, *P = R + cols - np, line = T->v2kline[i];
    for (j = i + 1; j < T->nv2k; j++) {
      const long *Q = T->v2k + j * cols + cols - np;
      for (k = 0; k < np && Q[k] == P[k]; k++) {}
      if (k < np) break;
    }
    for (k = 0; k < np; k++)
      if (P[k] >= T->nv) return lfail(r, line, "vertex_to_knotspan: parent vertex %ld does not exist (there are %ld)", P[k], T->nv);
    if (dim == 2) {
      long p0 = R[2], p1 = R[3], E = find_edge(et, p0, p1, &rev), prev = p0, pks = 0, q;
      if (E < 0) return lfail(r, line, "vertex_to_knotspan: no edge joins the parent vertices %ld and %ld", p0, p1);
      long ne = kv_spans(&T->kvs[T->edges[E].kv]);
      if (new_master(r, nc, E, p0, line)) return r->rc;
      for (q = i; q < j; q++) {
        long tv = T->v2k[q * cols], ks = T->v2k[q * cols + 1];
        if (tv >= T->nv || tv == p0 || tv == p1) return lfail(r, T->v2kline[q], "vertex_to_knotspan: hanging vertex %ld on edge %ld %ld is not a vertex inside it", tv, p0, p1);
        if (ks <= pks || ks >= ne)
          return lfail(r, T->v2kline[q], "vertex_to_knotspan: knot span index %ld on edge %ld %ld: MFEM needs them ascending within 1..%ld", ks, p0, p1, ne - 1);
        if (add_piece(r, nc, et, T->v2kline[q], prev, tv, E)) return r->rc;
        prev = tv; pks = ks;
      }
      if (add_piece(r, nc, et, line, prev, p1, E)) return r->rc;
      nc->me[nc->emaster[E]].n = nc->npc - nc->me[nc->emaster[E]].first;
      continue;
    }
    /* 3D: the parent face, its corner grid, its four edges */
    long s[4], F, n1, n2, g, q, e01, e12;
    size_t slot;
    sort4(P, s);
    F = find_face(ft, s, &slot);
    if (F >= 0) { long w[4]; sort4(ft->f[F].w, w); if (w[3] != s[3]) F = -1; }
    for (k = 0; F >= 0 && k < 4; k++) if (!cyc_adj(ft->f[F].w, P[k], P[(k + 1) % 4])) F = -1;
    if (F < 0) return lfail(r, line, "vertex_to_knotspan: %ld %ld %ld %ld is not a face of a patch (in this order around it)", P[0], P[1], P[2], P[3]);
    if (nc->fmaster[F] >= 0) return lfail(r, line, "vertex_to_knotspan: face %ld %ld %ld %ld listed again (its rows must be consecutive)", P[0], P[1], P[2], P[3]);
    e01 = find_edge(et, P[0], P[1], &rev); e12 = find_edge(et, P[1], P[2], &rev);
    if (e01 < 0 || e12 < 0) return lfail(r, line, "vertex_to_knotspan: an edge of face %ld %ld %ld %ld is missing", P[0], P[1], P[2], P[3]);
    n1 = kv_spans(&T->kvs[T->edges[e01].kv]); n2 = kv_spans(&T->kvs[T->edges[e12].kv]);
    if (n1 < 2 || n2 < 2)
      return lfail(r, line, "vertex_to_knotspan: master face %ld %ld %ld %ld has %ld x %ld knot spans: one split in one direction only is not supported", P[0], P[1], P[2], P[3], n1, n2);
    if ((n1 + 1) * (n2 + 1) != j - i + 4)
      return lfail(r, line, "vertex_to_knotspan: master face %ld %ld %ld %ld: %ld rows for its %ld inner knot-span corners "
                   "(a partly covered face has auxiliary faces in MFEM): not supported", P[0], P[1], P[2], P[3], j - i, (n1 + 1) * (n2 + 1) - 4);
    parent_t *pf = &nc->pf[nc->npf];
    long *G = nc->grid + nc->ngrid;
    pf->face = F; pf->goff = nc->ngrid; pf->n1 = n1; pf->n2 = n2; pf->line = line;
    nc->ngrid += (n1 + 1) * (n2 + 1);
    for (g = 0; g < (n1 + 1) * (n2 + 1); g++) G[g] = -1;
#define GV(a, b) G[(a) + (n1 + 1) * (b)]
    GV(0, 0) = P[0]; GV(n1, 0) = P[1]; GV(n1, n2) = P[2]; GV(0, n2) = P[3];
    for (q = i; q < j; q++) {
      long tv = T->v2k[q * cols], k1 = T->v2k[q * cols + 1], k2 = T->v2k[q * cols + 2];
      if (tv >= T->nv) return lfail(r, T->v2kline[q], "vertex_to_knotspan: vertex %ld does not exist (there are %ld)", tv, T->nv);
      if (k1 > n1 || k2 > n2 || GV(k1, k2) >= 0)
        return lfail(r, T->v2kline[q], "vertex_to_knotspan: knot-span corner (%ld, %ld) of face %ld %ld %ld %ld is outside it, a corner, or given twice", k1, k2, P[0], P[1], P[2], P[3]);
      GV(k1, k2) = tv;
    }
    /* MFEM's GetFaceOrientation and Reorder2D: the face's vertex 0 is corner
     * (s0i, s0j) of the grid; its vertex 1 must follow along the grid's first direction */
    {
      const long *w = ft->f[F].w;
      int sh = 0, s1, s1i;
      for (k = 0; k < 4; k++) if (P[k] == w[0]) sh = (int)k;
      s1 = P[(sh + 1) % 4] != w[1] ? (sh + 3) % 4 : (sh + 1) % 4;
      pf->s0i = sh == 1 || sh == 2; pf->s0j = sh >= 2; s1i = s1 == 1 || s1 == 2;
      if (pf->s0i == s1i)
        return lfail(r, line, "vertex_to_knotspan: face %ld %ld %ld %ld runs across its own frame (%ld %ld %ld %ld; MFEM transposes it): not supported",
                     P[0], P[1], P[2], P[3], w[0], w[1], w[2], w[3]);
    }
    nc->fmaster[F] = nc->npf++;
    /* the four sides, each a master edge made of single-span pieces */
    for (k = 0; k < 4; k++) {
      long E = find_edge(et, P[k], P[(k + 1) % 4], &rev), len = k % 2 ? n2 : n1, t, prev = P[k];
      if (new_master(r, nc, E, P[k], line)) return r->rc;
      for (t = 1; t <= len; t++) {
        long v = k == 0 ? GV(t, 0) : k == 1 ? GV(n1, t) : k == 2 ? GV(n1 - t, n2) : GV(0, n2 - t);
        if (add_piece(r, nc, et, line, prev, v, E)) return r->rc;
        prev = v;
      }
      nc->me[nc->emaster[E]].n = len;
    }
#undef GV
  }
  return 0;
}

/* MFEM reads a master edge whose pieces are masters, or a face with two
 * opposite master edges, by routes not reproduced here */
static int nc_refusals(mr_t *r, const topo_t *T, nc_t *nc, const etab_t *et, const ftab_t *ft) {
  long i, k;
  int rev;
  for (i = 0; i < nc->npc; i++)
    if (nc->emaster[nc->pe[i]] >= 0) {
      const edge_t *e = &T->edges[nc->pe[i]];
      return lfail(r, T->v2kline[0] ? T->v2kline[0] : 0, "edge %ld (%ld %ld) is a piece of a master edge and a master edge itself: not supported", nc->pe[i], e->v0, e->v1);
    }
  for (i = 0; T->dim == 3 && i < ft->n; i++) {
    const long *w = ft->f[i].w;
    long e[4];
    if (nc->fmaster[i] >= 0) continue;
    for (k = 0; k < 4; k++) e[k] = find_edge(et, w[k], w[(k + 1) % 4], &rev);
    for (k = 0; k < 2; k++)
      if (e[k] >= 0 && e[k + 2] >= 0 && nc->emaster[e[k]] >= 0 && nc->emaster[e[k + 2]] >= 0)
        return lfail(r, T->eline[ft->f[i].el], "face %ld %ld %ld %ld of element %ld has two opposite master edges (MFEM then looks for more slave faces): not supported",
                     w[0], w[1], w[2], w[3], ft->f[i].el);
  }
  return 0;
}

/* the points of every master edge: its pieces' interiors from v0 on, the
 * hanging vertices between them; stored from the edge's lower vertex */
static int nc_edge_points(mr_t *r, const topo_t *T, nc_t *nc, const long *eoff) {
  long m, i, q;
  for (i = 0; i < T->nedge; i++) {
    master_t *M;
    if (nc->emaster[i] < 0) continue;
    M = &nc->me[nc->emaster[i]];
    long need = T->kvs[T->edges[i].kv].ncp - 2, start = nc->ndl, cur = M->v0;
    nc->edl[i] = start;
    for (m = 0; m < M->n; m++) {
      long pe = nc->pe[M->first + m], to = nc->pto[M->first + m], len = T->kvs[T->edges[pe].kv].ncp - 2;
      if (nc->ndl - start + len + (m + 1 < M->n) > need) break;
      for (q = 0; q < len; q++) nc->dl[nc->ndl++] = eoff[pe] + (cur < to ? q : len - 1 - q);
      if (m + 1 < M->n) nc->dl[nc->ndl++] = to;
      cur = to;
    }
    if (m < M->n || nc->ndl - start != need) {
      const edge_t *e = &T->edges[i];
      return lfail(r, M->line, "master edge %ld (%ld %ld) has %ld interior control points, its pieces and hanging vertices give %s%ld "
                   "(MFEM needs them equal)", i, e->v0, e->v1, need, m < M->n ? "more than " : "", m < M->n ? need : nc->ndl - start);
    }
    if (M->v0 > cur) /* from the lower vertex */
      for (q = 0; q < need / 2; q++) { long t = nc->dl[start + q]; nc->dl[start + q] = nc->dl[start + need - 1 - q]; nc->dl[start + need - 1 - q] = t; }
  }
  return 0;
}

/* the points of every master face, in its own frame (w0 -> w1 fastest) */
static int nc_face_points(mr_t *r, const topo_t *T, nc_t *nc, const long *eoff, const etab_t *et, ftab_t *ft) {
  long p, i, j, q, a, b;
  int rev;
  for (p = 0; p < nc->npf; p++) {
    const parent_t *P = &nc->pf[p];
    face_t *F = &ft->f[P->face];
    const long *G = nc->grid + P->goff, n1 = P->n1, n2 = P->n2, m1 = F->n1, m2 = F->n2, start = nc->ndl;
    long sne1 = (m1 - n1 + 1) / n1, sne2 = (m2 - n2 + 1) / n2, bad = 0;
#define GV(x, y) G[(x) + (n1 + 1) * (y)]
    if (m1 - n1 + 1 < 0 || m2 - n2 + 1 < 0 || sne1 * n1 != m1 - n1 + 1 || sne2 * n2 != m2 - n2 + 1)
      return lfail(r, P->line, "master face %ld %ld %ld %ld: %ld x %ld interior control points over %ld x %ld knot spans, not the same number in each (MFEM assumes it): not supported",
                   F->w[0], F->w[1], F->w[2], F->w[3], m1, m2, n1, n2);
    nc->fdl[P->face] = start;
    for (q = 0; q < m1 * m2; q++) nc->dl[start + q] = -1;
    nc->ndl += m1 * m2;
    /* set the point at full-grid position (x, y) of the grid (pv frame) */
#define SETP(x, y, d) do { long xx_ = (x) - 1, yy_ = (y) - 1, *t_; \
      xx_ = P->s0i ? m1 - 1 - xx_ : xx_; yy_ = P->s0j ? m2 - 1 - yy_ : yy_; \
      t_ = &nc->dl[start + xx_ + yy_ * m1]; if (*t_ >= 0 && *t_ != (d)) bad = 1; *t_ = (d); } while (0)
    for (i = 1; i < n1; i++)
      for (j = 1; j < n2; j++) SETP(i * (sne1 + 1), j * (sne2 + 1), GV(i, j));
    /* the edges inside the face: along the first direction, then the second */
    for (int d = 0; d < 2; d++)
      for (i = d; i < n1; i++)
        for (j = !d; j < n2; j++) {
          long va = GV(i, j), vb = d == 0 ? GV(i + 1, j) : GV(i, j + 1), e, len;
          e = find_edge(et, va, vb, &rev);
          if (e < 0) return lfail(r, P->line, "master face %ld %ld %ld %ld: vertices %ld and %ld inside it are not joined by an edge of any patch (an auxiliary edge in MFEM): not supported", F->w[0], F->w[1], F->w[2], F->w[3], va, vb);
          len = T->kvs[T->edges[e].kv].ncp - 2;
          if (len != (d == 0 ? sne1 : sne2))
            return lfail(r, P->line, "master face %ld %ld %ld %ld: edge %ld %ld inside it has %ld interior control points, a knot span of the face %ld", F->w[0], F->w[1], F->w[2], F->w[3], va, vb, len, d == 0 ? sne1 : sne2);
          for (q = 0; q < len; q++) {
            long dof = edge_dof(nc, eoff, e, va < vb ? q : len - 1 - q);
            if (d == 0) SETP(i * (sne1 + 1) + 1 + q, j * (sne2 + 1), dof);
            else SETP(i * (sne1 + 1), j * (sne2 + 1) + 1 + q, dof);
          }
        }
    /* the slave faces, one per knot span, placed as they lie */
    for (j = 0; j < n2; j++)
      for (i = 0; i < n1; i++) {
        long c[4] = {GV(i, j), GV(i + 1, j), GV(i + 1, j + 1), GV(i, j + 1)}, s[4], S, w[4];
        static const int cx[4] = {0, 1, 1, 0}, cy[4] = {0, 0, 1, 1};
        int pos[4], k, k2, ax, ay, bx, by;
        size_t slot;
        sort4(c, s);
        S = find_face(ft, s, &slot);
        if (S >= 0) { sort4(ft->f[S].w, w); if (w[3] != s[3]) S = -1; }
        for (k = 0; S >= 0 && k < 4; k++) if (!cyc_adj(ft->f[S].w, c[k], c[(k + 1) % 4])) S = -1;
        if (S < 0 || S == P->face)
          return lfail(r, P->line, "master face %ld %ld %ld %ld: knot span (%ld, %ld) is not a face of another patch (%ld %ld %ld %ld; an auxiliary face in MFEM): not supported",
                       F->w[0], F->w[1], F->w[2], F->w[3], i, j, c[0], c[1], c[2], c[3]);
        const face_t *SF = &ft->f[S];
        if (nc->fmaster[S] >= 0 || nc->used[T->nedge + S])
          return lfail(r, P->line, "face %ld %ld %ld %ld is a slave of two master faces, or a master face itself: not supported", c[0], c[1], c[2], c[3]);
        nc->used[T->nedge + S] = 1;
        for (k = 0; k < 4; k++) for (k2 = 0; k2 < 4; k2++) if (SF->w[k] == c[k2]) pos[k] = k2;
        ax = cx[pos[1]] - cx[pos[0]]; ay = cy[pos[1]] - cy[pos[0]];
        bx = cx[pos[3]] - cx[pos[0]]; by = cy[pos[3]] - cy[pos[0]];
        if (SF->n1 != (ax ? sne1 : sne2) || SF->n2 != (ax ? sne2 : sne1))
          return lfail(r, P->line, "master face %ld %ld %ld %ld: slave face %ld %ld %ld %ld has %ld x %ld interior control points, a knot span of the master %ld x %ld",
                       F->w[0], F->w[1], F->w[2], F->w[3], SF->w[0], SF->w[1], SF->w[2], SF->w[3], SF->n1, SF->n2, ax ? sne1 : sne2, ax ? sne2 : sne1);
        for (b = 0; b < SF->n2; b++)
          for (a = 0; a < SF->n1; a++) {
            long X = cx[pos[0]] * (sne1 + 1) + ax * (a + 1) + bx * (b + 1), Y = cy[pos[0]] * (sne2 + 1) + ay * (a + 1) + by * (b + 1);
            SETP(i * (sne1 + 1) + X, j * (sne2 + 1) + Y, SF->off + a + b * SF->n1);
          }
      }
#undef SETP
#undef GV
    for (q = 0; q < m1 * m2; q++) if (nc->dl[start + q] < 0) bad = 1;
    if (bad)
      return lfail(r, P->line, "master face %ld %ld %ld %ld: its slave faces, edges and vertices do not give each of its interior control points exactly once", F->w[0], F->w[1], F->w[2], F->w[3]);
  }
  return 0;
}

static int read_topology(mr_t *r, hv_nurbs_mesh *m, const topo_t *T) {
  /* local edges running along each direction, from the patch origin: (a, b) vertex slots */
  static const int e2[2][2] = {{0, 1}, {0, 3}};                  /* 2D: u along 0-1, v along 0-3 */
  static const int e3[3][2] = {{0, 1}, {0, 3}, {0, 4}};
  /* every edge of the patch as (direction, corner a, corner b) with the patch index
   * of corner a: 2D square corners 0..3, 3D cube corners 0..7 (MFEM order) */
  static const int sq_edges[4][3] = {{0, 0, 1}, {1, 1, 2}, {0, 3, 2}, {1, 0, 3}};
  static const int cube_edges[12][3] = {{0, 0, 1}, {1, 1, 2}, {0, 3, 2}, {1, 0, 3}, {0, 4, 5}, {1, 5, 6},
                                        {0, 7, 6}, {1, 4, 7}, {2, 0, 4}, {2, 1, 5}, {2, 2, 6}, {2, 3, 7}};
  int dim = T->dim, nvpe = dim == 2 ? 4 : 8, necc = dim == 2 ? 4 : 12, rev;
  long nel = T->nel, nedge = T->nedge, el, i, c, off, total = 0, limit, foff;
  long *eoff = NULL, *base = NULL;
  nc_t ncs, *nc = NULL;
  etab_t et = {NULL, 0, T->edges};
  ftab_t ft = {NULL, 0, NULL, 0};
  size_t cap = 2, fcap = 2;
  while (cap < 2 * (size_t)nedge + 2) cap *= 2;
  eoff = malloc(sizeof(long) * (size_t)(nedge + 1));
  base = malloc(sizeof(long) * (size_t)(nel + 1));
  et.slot = malloc(sizeof(long) * cap);
  memset(&ncs, 0, sizeof ncs);
  if (!eoff || !base || !et.slot) { nomem(r); goto done; }
  if (dim == 3) { /* at most 6 faces per element, found in element order (MFEM's numbering) */
    while (fcap < 12 * (size_t)nel + 2) fcap *= 2;
    ft.slot = malloc(sizeof(long) * fcap);
    ft.f = malloc(sizeof(face_t) * (size_t)(6 * nel + 1));
    if (!ft.slot || !ft.f) { nomem(r); goto done; }
    ft.mask = fcap - 1;
    for (i = 0; i < (long)fcap; i++) ft.slot[i] = -1;
  }
  et.mask = cap - 1;
  for (i = 0; i < (long)cap; i++) et.slot[i] = -1;
  /* edges: knot vector, vertices, no pair twice; their interiors (all of
   * them unless the mesh is NC-patch, where masters have none).  A conforming
   * mesh numbers its edges in file order: MFEM's LoadPatchTopo keeps the
   * 'edges' rows as edge_vertex, and GetVertexToVertexTable pushes them in
   * that order into the DSTable whose insertion index is the edge number (a
   * repeated pair would get the earlier number: refused here).  NC-patch
   * meshes number them otherwise: checked below. */
  off = T->nv;
  for (i = 0; i < nedge; i++) {
    const edge_t *e = &T->edges[i];
    if (e->kv < 0 || e->kv >= T->nkv) { lfail(r, T->eline0, "edge %ld: knot vector %ld does not exist", i, e->kv); goto done; }
    if (e->v0 < 0 || e->v0 >= T->nv || e->v1 < 0 || e->v1 >= T->nv || e->v0 == e->v1) {
      lfail(r, T->eline0, "edge %ld: vertices %ld and %ld (there are %ld vertices)", i, e->v0, e->v1, T->nv); goto done;
    }
    long j = find_edge(&et, e->v0, e->v1, &rev);
    if (j >= 0) { lfail(r, T->eline0, "edge %ld joins the same vertices as edge %ld", i, j); goto done; }
    size_t h = ehash(e->v0 < e->v1 ? e->v0 : e->v1, e->v0 < e->v1 ? e->v1 : e->v0) & et.mask;
    while (et.slot[h] >= 0) h = (h + 1) & et.mask;
    et.slot[h] = i;
    off += T->kvs[e->kv].ncp - 2;
  }
  if (!T->nc && off > T->ndof) { lfail(r, T->eline0, "the vertices and edges need %ld degrees of freedom, the weights give %ld", off, T->ndof); goto done; }
  /* first pass: every element's grid, its faces (numbered in order of first
   * appearance, their interiors after all edges), and the offset of its
   * interior points relative to the end of the faces -- one lookup each */
  limit = 8 * T->ndof + (long)nvpe * nel; /* points of all patches: each degree of freedom in a few */
  off = 0;
  for (el = 0; el < nel; el++) {
    const long *V = T->ev + el * nvpe;
    long inner = 1, np = 1;
    int d, n[3] = {1, 1, 1};
    for (c = 0; c < nvpe; c++) {
      int c2;
      if (V[c] < 0 || V[c] >= T->nv) { lfail(r, T->eline[el], "element %ld: vertex %ld does not exist (there are %ld)", el, V[c], T->nv); goto done; }
      for (c2 = 0; c2 < c; c2++)
        if (V[c2] == V[c]) { lfail(r, T->eline[el], "element %ld: vertex %ld appears twice", el, V[c]); goto done; }
    }
    for (d = 0; d < dim; d++) {
      int a = dim == 2 ? e2[d][0] : e3[d][0], b = dim == 2 ? e2[d][1] : e3[d][1];
      long ei = find_edge(&et, V[a], V[b], &rev);
      if (ei < 0) { lfail(r, T->eline[el], "element %ld: no edge joins vertices %ld and %ld", el, V[a], V[b]); goto done; }
      n[d] = T->kvs[T->edges[ei].kv].ncp;
      inner *= n[d] - 2; np *= n[d];
    }
    if (dim == 3)
      for (c = 0; c < 6; c++) {
        long w[4], s[4], fi;
        size_t slot;
        int k;
        for (k = 0; k < 4; k++) w[k] = V[hex_faces[c][k]];
        sort4(w, s);
        fi = find_face(&ft, s, &slot);
        if (fi >= 0) {
          long q[4];
          sort4(ft.f[fi].w, q);
          if (q[3] != s[3]) {
            lfail(r, T->eline[el], "element %ld: face %ld %ld %ld %ld shares three vertices with face %ld %ld %ld %ld of element %ld",
                  el, w[0], w[1], w[2], w[3], ft.f[fi].w[0], ft.f[fi].w[1], ft.f[fi].w[2], ft.f[fi].w[3], ft.f[fi].el);
            goto done;
          }
          if (++ft.f[fi].uses > 2) { lfail(r, T->eline[el], "element %ld: face %ld %ld %ld %ld belongs to more than two elements", el, w[0], w[1], w[2], w[3]); goto done; }
          continue;
        }
        face_t *F = &ft.f[ft.n];
        memcpy(F->w, w, sizeof w);
        F->n1 = n[corner_dir(hex_faces[c][0], hex_faces[c][1])] - 2;
        F->n2 = n[corner_dir(hex_faces[c][0], hex_faces[c][3])] - 2;
        F->off = 0; F->el = el; F->uses = 1;
        if (F->n1 * F->n2 > T->ndof) { lfail(r, T->eline[el], "element %ld: the interior points of its faces go beyond the %ld degrees of freedom given", el, T->ndof); goto done; }
        ft.slot[slot] = ft.n++;
      }
    base[el] = off;
    off += inner;  /* <= ndof + 10^10: no overflow */
    if (off > T->ndof) { lfail(r, T->eline[el], "element %ld: its interior points go beyond the %ld degrees of freedom given", el, T->ndof); goto done; }
    total += np;
    if (total > limit) { lfail(r, T->eline[el], "element %ld: the elements hold more than %ld control points in all, 8 per degree of freedom (repeated elements?)", el, limit); goto done; }
  }
  if (T->nc) {
    /* MFEM assigns the knot vectors of 'edges' by position to its own edges,
     * numbered in order of first appearance, element by element: the two
     * must agree (else MFEM reads other knot vectors or refuses the file) */
    long next = 0, tot = 0;
    nc = &ncs;
    ncs.emaster = malloc(sizeof(long) * (size_t)(nedge + 1));
    ncs.edl = malloc(sizeof(long) * (size_t)(nedge + 1));
    ncs.used = calloc((size_t)(nedge + ft.n + 1), sizeof(long));
    ncs.fmaster = malloc(sizeof(long) * (size_t)(ft.n + 1));
    ncs.fdl = malloc(sizeof(long) * (size_t)(ft.n + 1));
    ncs.me = malloc(sizeof(master_t) * (size_t)(4 * T->nv2k + 1));
    ncs.pe = malloc(sizeof(long) * (size_t)(10 * T->nv2k + 8));
    ncs.pto = malloc(sizeof(long) * (size_t)(10 * T->nv2k + 8));
    ncs.pf = malloc(sizeof(parent_t) * (size_t)(T->nv2k + 1));
    ncs.grid = malloc(sizeof(long) * (size_t)(5 * T->nv2k + 4));
    if (!ncs.emaster || !ncs.edl || !ncs.used || !ncs.fmaster || !ncs.fdl || !ncs.me || !ncs.pe || !ncs.pto || !ncs.pf || !ncs.grid) { nomem(r); goto done; }
    for (i = 0; i < nedge; i++) { ncs.emaster[i] = -1; ncs.edl[i] = 0; }
    for (i = 0; i < ft.n; i++) { ncs.fmaster[i] = -1; ncs.fdl[i] = 0; }
    for (i = 0; i < nedge; i++) eoff[i] = -1;
    for (el = 0; el < nel; el++)
      for (c = 0; c < necc; c++) {
        const int *E = dim == 2 ? sq_edges[c] : cube_edges[c];
        const long *V = T->ev + el * nvpe;
        long ei = find_edge(&et, V[E[1]], V[E[2]], &rev);
        if (ei < 0) { lfail(r, T->eline[el], "element %ld: no edge joins vertices %ld and %ld", el, V[E[1]], V[E[2]]); goto done; }
        if (eoff[ei] >= 0) continue;
        if (ei != next) {
          lfail(r, T->eline[el], "element %ld: its edge %ld %ld is edge %ld in 'edges', but MFEM numbers it %ld (edges in order of "
                "first appearance in the elements; MFEM takes the knot vectors of 'edges' by position)", el, V[E[1]], V[E[2]], ei, next);
          goto done;
        }
        eoff[ei] = next++;
      }
    if (next != nedge) { lfail(r, T->eline0, "edge %ld (%ld %ld) belongs to no element", next, T->edges[next].v0, T->edges[next].v1); goto done; }
    if (!T->nv2k) { lfail(r, 0, "an NC-patch mesh without 'vertex_to_knotspan' rows (MFEM requires them)"); goto done; }
    if (dim == 3) {
      /* MFEM finds NC faces by their lowest vertex and the one opposite it
       * (QuadrupleToPair): two faces with the same such diagonal would be
       * confused, the later one found */
      edge_t *dg = malloc(sizeof(edge_t) * (size_t)(ft.n + 1));
      etab_t dt = {NULL, 0, dg};
      size_t dcap = 2;
      while (dcap < 2 * (size_t)ft.n + 2) dcap *= 2;
      dt.slot = malloc(sizeof(long) * dcap);
      dt.mask = dcap - 1;
      for (i = 0; dt.slot && i < (long)dcap; i++) dt.slot[i] = -1;
      for (i = 0; dg && dt.slot && i < ft.n && !r->rc; i++) {
        const long *w = ft.f[i].w;
        int k0 = 0, k;
        for (k = 1; k < 4; k++) if (w[k] < w[k0]) k0 = k;
        dg[i].kv = i; dg[i].v0 = w[k0]; dg[i].v1 = w[(k0 + 2) % 4];
        long j = find_edge(&dt, dg[i].v0, dg[i].v1, &rev);
        if (j >= 0)
          lfail(r, T->eline[ft.f[i].el], "faces %ld %ld %ld %ld and %ld %ld %ld %ld have the same diagonal %ld %ld (MFEM looks NC-patch faces up by it): not supported",
                w[0], w[1], w[2], w[3], ft.f[j].w[0], ft.f[j].w[1], ft.f[j].w[2], ft.f[j].w[3], dg[i].v0, dg[i].v1);
        else {
          size_t h = ehash(dg[i].v0 < dg[i].v1 ? dg[i].v0 : dg[i].v1, dg[i].v0 < dg[i].v1 ? dg[i].v1 : dg[i].v0) & dt.mask;
          while (dt.slot[h] >= 0) h = (h + 1) & dt.mask;
          dt.slot[h] = i;
        }
      }
      if ((!dg || !dt.slot) && !r->rc) nomem(r);
      free(dg); free(dt.slot);
      if (r->rc) goto done;
    }
    if (nc_structure(r, T, nc, &et, &ft) || nc_refusals(r, T, nc, &et, &ft)) goto done;
    /* room for the points of the master entities: each is a part of a patch */
    for (i = 0; i < nedge; i++) if (ncs.emaster[i] >= 0) tot += T->kvs[T->edges[i].kv].ncp - 2;
    for (i = 0; i < ncs.npf; i++) tot += ft.f[ncs.pf[i].face].n1 * ft.f[ncs.pf[i].face].n2;
    if (tot > total) { lfail(r, 0, "the master edges and faces hold more points than the patches"); goto done; }
    ncs.dl = malloc(sizeof(long) * (size_t)(tot + 1));
    if (!ncs.dl) { nomem(r); goto done; }
  }
  /* offsets of the edge and face interiors (masters have none of their own) */
  foff = T->nv;
  for (i = 0; i < nedge; i++) {
    eoff[i] = foff;
    if (!nc || ncs.emaster[i] < 0) foff += T->kvs[T->edges[i].kv].ncp - 2;
  }
  eoff[nedge] = foff;
  for (i = 0; i < ft.n; i++) {
    ft.f[i].off = foff;
    if (!nc || ncs.fmaster[i] < 0) foff += ft.f[i].n1 * ft.f[i].n2;
    if (foff > T->ndof) { lfail(r, T->eline[ft.f[i].el], "element %ld: the interior points of its faces go beyond the %ld degrees of freedom given", ft.f[i].el, T->ndof); goto done; }
  }
  if (foff + off > T->ndof) { lfail(r, 0, "the mesh has more than the %ld degrees of freedom the weights give", T->ndof); goto done; }
  if (nc && (nc_edge_points(r, T, nc, eoff) || nc_face_points(r, T, nc, eoff, &et, &ft))) goto done;
  for (el = 0; el < nel; el++) base[el] += foff;
  base[nel] = off + foff;
  if (base[nel] != T->ndof) { lfail(r, 0, "the mesh has %ld degrees of freedom, the weights give %ld", base[nel], T->ndof); goto done; }
  /* second pass: the patches */
  for (el = 0; el < nel && !r->rc; el++) {
    kv_t kv[3] = {{0, 0, NULL}, {0, 0, NULL}, {0, 0, NULL}};
    long *dof = NULL, np, q2 = 0;
    double *x = NULL, *w = NULL;
    int d, n[3] = {1, 1, 1}, ijk[3];
    const long *V = T->ev + el * nvpe;
    for (d = 0; d < dim; d++) {
      int a = dim == 2 ? e2[d][0] : e3[d][0], b = dim == 2 ? e2[d][1] : e3[d][1];
      long ei = find_edge(&et, V[a], V[b], &rev);
      const kv_t *src = &T->kvs[T->edges[ei].kv];
      int nk = src->ncp + src->order + 1, q;
      kv[d].order = src->order; kv[d].ncp = src->ncp;
      kv[d].k = malloc(sizeof(double) * (size_t)nk);
      if (!kv[d].k) { nomem(r); goto bad; }
      /* MFEM (4.10) runs an edge's knot vector from its lower-numbered vertex
       * to the higher one, whichever way the edge is listed (swapping v0 and
       * v1 leaves MFEM's geometry as it was): a direction from the higher
       * vertex to the lower reads it backwards */
      rev = V[a] > V[b];
      for (q = 0; q < nk; q++)
        kv[d].k[q] = rev ? src->k[0] + src->k[nk - 1] - src->k[nk - 1 - q] : src->k[q];
      n[d] = src->ncp;
    }
    np = (long)n[0] * n[1] * n[2];
    dof = malloc(sizeof(long) * (size_t)np);
    x = malloc(sizeof(double) * (size_t)(np * dim)); w = malloc(sizeof(double) * (size_t)np);
    if (!dof || !x || !w) { nomem(r); goto bad; }
    for (i = 0; i < np; i++) dof[i] = -1;
#define PI(i, j, k) ((i) + (long)n[0] * ((j) + (long)n[1] * (k)))
    for (c = 0; c < nvpe; c++) { corner_ijk((int)c, n, ijk); dof[PI(ijk[0], ijk[1], ijk[2])] = V[c]; }
    for (c = 0; c < necc; c++) {
      const int *E = dim == 2 ? sq_edges[c] : cube_edges[c];
      int dd = E[0], ca = E[1], cb = E[2], q;
      long ei = find_edge(&et, V[ca], V[cb], &rev);
      if (ei < 0) { lfail(r, T->eline[el], "element %ld: no edge joins vertices %ld and %ld", el, V[ca], V[cb]); goto bad; }
      int len = n[dd] - 2;
      if (T->kvs[T->edges[ei].kv].ncp - 2 != len) {
        lfail(r, T->eline[el], "element %ld: edge %ld has %d interior points, the element needs %d", el, ei, T->kvs[T->edges[ei].kv].ncp - 2, len);
        goto bad;
      }
      corner_ijk(ca, n, ijk);
      for (q = 1; q <= len; q++) {
        int ii = ijk[0], jj = ijk[1], kk = ijk[2];
        if (dd == 0) ii = q; else if (dd == 1) jj = q; else kk = q;
        /* MFEM numbers an edge's interior from its lower vertex to its higher one */
        dof[PI(ii, jj, kk)] = edge_dof(nc, eoff, ei, V[ca] > V[cb] ? len - q : q - 1);
      }
    }
    /* faces (3D): the face's points are numbered in its own frame, from its
     * first element's corner w0, fastest toward w1, then toward w3; this
     * element finds those corners among its own and runs the same way
     * (MFEM's Or2D with the orientation of the face in this element) */
    for (c = 0; dim == 3 && c < 6; c++) {
      long s[4], fi, a, b;
      size_t slot;
      int k, cw[4] = {-1, -1, -1, -1}, da, db, o[3], P[3];
      for (k = 0; k < 4; k++) s[k] = V[hex_faces[c][k]];
      sort4(s, s);
      fi = find_face(&ft, s, &slot);
      const face_t *F = &ft.f[fi];
      for (k = 0; k < 4; k++) {
        int j;
        for (j = 0; j < 4; j++) if (V[hex_faces[c][j]] == F->w[k]) cw[k] = hex_faces[c][j];
      }
      da = corner_dir(cw[0], cw[1]); db = corner_dir(cw[0], cw[3]);
      if (da < 0 || db < 0 || da == db || corner_dir(cw[2], cw[1]) != db || corner_dir(cw[2], cw[3]) != da) {
        lfail(r, T->eline[el], "element %ld: its face %ld %ld %ld %ld is not the quadrilateral %ld %ld %ld %ld of element %ld",
              el, V[hex_faces[c][0]], V[hex_faces[c][1]], V[hex_faces[c][2]], V[hex_faces[c][3]], F->w[0], F->w[1], F->w[2], F->w[3], F->el);
        goto bad;
      }
      if (n[da] - 2 != F->n1 || n[db] - 2 != F->n2) { lfail(r, T->eline[el], "element %ld: a face has %ld x %ld interior points, the element needs %d x %d", el, F->n1, F->n2, n[da] - 2, n[db] - 2); goto bad; }
      corner_ijk(cw[0], n, o);
      for (b = 0; b < F->n2; b++)
        for (a = 0; a < F->n1; a++) {
          /* the face's plane: the coordinate it fixes is that of w0 */
          P[0] = o[0]; P[1] = o[1]; P[2] = o[2];
          P[da] = o[da] == 0 ? (int)a + 1 : n[da] - 2 - (int)a;
          P[db] = o[db] == 0 ? (int)b + 1 : n[db] - 2 - (int)b;
          dof[PI(P[0], P[1], P[2])] = nc && ncs.fmaster[fi] >= 0 ? ncs.dl[ncs.fdl[fi] + a + b * F->n1] : F->off + a + b * F->n1;
        }
    }
#undef PI
    /* interiors: what is left, direction 0 fastest */
    for (i = 0; i < np; i++) if (dof[i] < 0) dof[i] = base[el] + q2++;
    if (q2 != base[el + 1] - base[el]) { lfail(r, T->eline[el], "element %ld: inconsistent interior count", el); goto bad; }
    for (i = 0; i < np; i++) {
      if (dof[i] < 0 || dof[i] >= T->ndof) { lfail(r, T->eline[el], "element %ld: degree of freedom %ld beyond the %ld given", el, dof[i], T->ndof); goto bad; }
      for (c = 0; c < dim; c++) x[i * dim + c] = T->xdof[dof[i] * dim + c];
      w[i] = T->wdof[dof[i]];
    }
    free(dof);
    r->tline = T->eline[el];
    add_patch(r, m, dim, kv, x, w, 0); /* Cartesian: MFEM's Nodes are x, not w x */
    continue;
  bad:
    for (d = 0; d < 3; d++) free(kv[d].k);
    free(dof); free(x); free(w);
  }
done:
  free(eoff); free(base); free(et.slot); free(ft.slot); free(ft.f);
  free(ncs.emaster); free(ncs.edl); free(ncs.used); free(ncs.fmaster); free(ncs.fdl); free(ncs.me);
  free(ncs.pe); free(ncs.pto); free(ncs.pf); free(ncs.grid); free(ncs.dl);
  return r->rc;
}

int hv_read_mfem_nurbs(const char *path, hv_nurbs_mesh *m, char *err, size_t errlen) {
  char *buf;
  size_t len;
  int e;
  if (err && errlen) err[0] = 0;
  if (!m) return HV_EINVAL;
  memset(m, 0, sizeof *m);
  if (!path) return HV_EINVAL;
  if ((e = hv__load_file(path, &buf, &len, err, errlen))) return e;
  e = hv__read_mfem_nurbs_buf(path, buf, len, m, err, errlen);
  free(buf);
  return e;
}

/* sections that may appear once */
static const char *const SECTIONS[] = {"dimension", "elements", "boundary", "edges", "vertices",
                                       "patches", "knotvectors", "weights", "FiniteElementSpace",
                                       "spacing", "refinements", "knotvector_refinements",
                                       "vertex_to_knotspan", "coordinates"};
#define NSECT ((int)(sizeof SECTIONS / sizeof SECTIONS[0]))

int hv__read_mfem_nurbs_buf(const char *path, char *buf, size_t len, hv_nurbs_mesh *m, char *err,
                            size_t errlen) {
  mr_t r;
  topo_t T;
  long dim = 0, i, c, seen[NSECT];
  int have_patches = 0, s, v11 = 0, nc = 0;
  memset(m, 0, sizeof *m);
  memset(&r, 0, sizeof r);
  memset(&T, 0, sizeof T);
  for (s = 0; s < NSECT; s++) seen[s] = 0;
  r.path = path; r.err = err; r.errlen = errlen; r.line = 1;
  if (err && errlen) err[0] = 0;
  r.buf = buf; r.len = len;
  if (len >= 20 && (!strncmp(r.buf, "MFEM NURBS mesh v1.0", 20) || !strncmp(r.buf, "MFEM NURBS mesh v1.1", 20)) &&
      strchr(" \t\r\n#", r.buf[20]))
    v11 = r.buf[19] == '1';
  else if (len >= 29 && !strncmp(r.buf, "MFEM NURBS NC-patch mesh v1.0", 29) && strchr(" \t\r\n#", r.buf[29]))
    nc = T.nc = 1;
  else {
    if (!strncmp(r.buf, "MFEM NURBS NC-patch mesh", 24))
      lfail(&r, 1, "unsupported MFEM NURBS NC-patch format (hovalid reads 'MFEM NURBS NC-patch mesh v1.0')");
    else if (!strncmp(r.buf, "MFEM NURBS", 10)) lfail(&r, 1, "unsupported MFEM NURBS format (hovalid reads 'MFEM NURBS mesh v1.0' and 'v1.1')");
    else lfail(&r, 1, "not an MFEM NURBS mesh (first line must be 'MFEM NURBS mesh v1.0' or 'v1.1')");
    goto done;
  }
  r.pos = nc ? 29 : 20;
  while (!r.rc) {
    char *t = tok(&r);
    if (!t) break;
    for (s = 0; s < NSECT && strcmp(t, SECTIONS[s]); s++) {}
    if (s < NSECT) {
      if (seen[s]) { mfail(&r, "section '%s' repeated (first at line %ld)", t, seen[s]); break; }
      seen[s] = r.tline;
    }
    if (!strcmp(t, "dimension")) {
      if (geti(&r, &dim, "the dimension")) break;
      if (dim != 2 && dim != 3) { mfail(&r, "dimension %ld: hovalid reads 2D and 3D NURBS meshes", dim); break; }
      T.dim = (int)dim;
    } else if (!strcmp(t, "elements")) {
      long k, a, g, nvpe;
      if (!dim) { mfail(&r, "'elements' before 'dimension'"); break; }
      nvpe = dim == 2 ? 4 : 8;
      if (geti(&r, &T.nel, "the number of elements")) break;
      if (T.nel < 0 || fits(&r, T.nel, nvpe + 2, "elements")) { mfail(&r, "bad element count %ld", T.nel); break; }
      T.ev = malloc(sizeof(long) * (size_t)(T.nel * nvpe + 1));
      T.eline = malloc(sizeof(long) * (size_t)(T.nel + 1));
      if (!T.ev || !T.eline) { nomem(&r); break; }
      for (i = 0; i < T.nel && !r.rc; i++) {
        /* NC-patch: rank attribute geometry ref_type vertices */
        if (nc && geti(&r, &a, "an element rank")) break;
        if (geti(&r, &a, "an element attribute")) break;
        T.eline[i] = r.tline;
        if (geti(&r, &g, "an element geometry")) break;
        if (g != (dim == 2 ? 3 : 5)) { mfail(&r, "element %ld: geometry %ld is not a %s", i, g, dim == 2 ? "square (3)" : "cube (5)"); break; }
        if (nc && geti(&r, &g, "an element ref_type")) break;
        if (nc && g) { mfail(&r, "element %ld: ref_type %ld (a refined patch, its children listed instead of vertices): not supported", i, g); break; }
        for (k = 0; k < nvpe; k++) if (getr(&r, &T.ev[i * nvpe + k], 0, LONG_MAX / 2, "a vertex index")) break;
      }
    } else if (!strcmp(t, "boundary")) {
      long nb, k, a, g;
      if (geti(&r, &nb, "the number of boundary elements")) break;
      if (nb < 0 || fits(&r, nb, 4, "boundary elements")) { mfail(&r, "bad boundary element count %ld", nb); break; }
      for (i = 0; i < nb && !r.rc; i++) {
        if (geti(&r, &a, "an attribute") || geti(&r, &g, "a geometry")) break;
        long nvb = g == 1 ? 2 : g == 3 ? 4 : -1;
        if (nvb < 0) { mfail(&r, "boundary element %ld: unknown geometry %ld", i, g); break; }
        for (k = 0; k < nvb; k++) if (geti(&r, &a, "a vertex index")) break;
      }
    } else if (!strcmp(t, "edges")) {
      T.eline0 = r.tline;
      if (geti(&r, &T.nedge, "the number of edges")) break;
      if (T.nedge < 0 || fits(&r, T.nedge, 3, "edges")) { mfail(&r, "bad edge count %ld", T.nedge); break; }
      T.edges = malloc(sizeof(edge_t) * (size_t)(T.nedge + 1));
      if (!T.edges) { nomem(&r); break; }
      for (i = 0; i < T.nedge && !r.rc; i++) {
        edge_t *e = &T.edges[i];
        if (getr(&r, &e->kv, 0, LONG_MAX / 2, "a knot vector index") || getr(&r, &e->v0, 0, LONG_MAX / 2, "a vertex index") ||
            getr(&r, &e->v1, 0, LONG_MAX / 2, "a vertex index")) break;
      }
    } else if (nc && !strcmp(t, "vertex_to_knotspan")) {
      /* hanging vertex, knot-span index (2D: 1, 3D: 2), parent edge (2) or face (4) vertices */
      long cols = dim == 2 ? 4 : 7, k;
      if (!dim) { mfail(&r, "'vertex_to_knotspan' before 'dimension'"); break; }
      if (getr(&r, &T.nv2k, 0, LONG_MAX / 2, "the number of vertex_to_knotspan rows") || fits(&r, T.nv2k, cols, "vertex_to_knotspan rows")) break;
      T.v2k = malloc(sizeof(long) * (size_t)(T.nv2k * cols + 1));
      T.v2kline = malloc(sizeof(long) * (size_t)(T.nv2k + 1));
      if (!T.v2k || !T.v2kline) { nomem(&r); break; }
      for (i = 0; i < T.nv2k && !r.rc; i++)
        for (k = 0; k < cols; k++) {
          int ks = k == 1 || (k == 2 && dim == 3);
          if (getr(&r, &T.v2k[i * cols + k], 0, ks ? 100000 : LONG_MAX / 2, k == 0 ? "a vertex index" : ks ? "a knot-span index" : "a parent vertex index")) break;
          if (!k) T.v2kline[i] = r.tline;
        }
    } else if (nc && !strcmp(t, "coordinates")) {
      /* the top-level vertices' coordinates: their number is the vertex count
       * (MFEM's geometry is the control points) */
      long sd, k;
      if (!dim) { mfail(&r, "'coordinates' before 'dimension'"); break; }
      if (getr(&r, &T.nv, 0, (long)(len / 2), "the number of vertices") || getr(&r, &sd, dim, dim, "the space dimension") ||
          fits(&r, T.nv, sd, "vertex coordinates")) break;
      for (i = 0; i < T.nv && !r.rc; i++)
        for (k = 0; k < sd; k++) { double v; if (getd(&r, &v, "a vertex coordinate")) break; }
    } else if (nc && !strcmp(t, "mfem_mesh_end")) {
      break; /* MFEM reads no further */
    } else if (nc && (!strcmp(t, "vertices") || !strcmp(t, "patches"))) {
      mfail(&r, "section '%s' does not belong in an NC-patch mesh (it gives 'coordinates' and the topology form)", t);
    } else if (!strcmp(t, "vertices")) {
      /* vertices carry no coordinates in NURBS meshes (the control points do);
       * each is a degree of freedom with a weight: at most one per 2 bytes */
      if (getr(&r, &T.nv, 0, (long)(len / 2), "the number of vertices")) break;
      char *p = peek(&r);
      if (p && ((*p >= '0' && *p <= '9') || *p == '-' || *p == '.')) { mfail(&r, "vertex coordinates in a NURBS mesh are not expected"); break; }
    } else if (!strcmp(t, "patches")) {
      if (!dim) { mfail(&r, "'patches' before 'dimension'"); break; }
      have_patches = 1;
      read_patches(&r, m, (int)dim);
    } else if (!strcmp(t, "knotvectors")) {
      if (geti(&r, &T.nkv, "the number of knot vectors")) break;
      /* a knot vector takes at least 6 numbers (order, count, 4 knots) */
      if (T.nkv < 1 || T.nkv > 100000 || fits(&r, T.nkv, 6, "knot vectors")) { mfail(&r, "bad knot vector count %ld", T.nkv); break; }
      T.kvs = calloc((size_t)T.nkv, sizeof(kv_t));
      if (!T.kvs) { nomem(&r); break; }
      for (i = 0; i < T.nkv && !r.rc; i++) read_kv(&r, &T.kvs[i]);
    } else if (!strcmp(t, "weights")) {
      long cap = 1024;
      T.wdof = malloc(sizeof(double) * (size_t)cap);
      if (!T.wdof) { nomem(&r); break; }
      T.ndof = 0;
      while (!r.rc) {
        char *p = peek(&r);
        if (!p || !((*p >= '0' && *p <= '9') || *p == '.' || *p == '-' || *p == '+')) break;
        if (T.ndof == cap) { /* grows with the numbers read: at most twice what the file holds */
          double *nw = realloc(T.wdof, sizeof(double) * (size_t)cap * 2);
          if (!nw) { nomem(&r); break; }
          T.wdof = nw; cap *= 2;
        }
        if (getd(&r, &T.wdof[T.ndof], "a weight")) break;
        if (!(T.wdof[T.ndof] > 0)) { mfail(&r, "weight %ld is %g, not > 0", T.ndof, T.wdof[T.ndof]); break; }
        T.ndof++;
      }
    } else if (!strcmp(t, "FiniteElementSpace")) {
      long vdim = 0, ord = -1;
      char *k;
      while ((k = tok(&r)) && strcmp(k, "Ordering:")) {
        if (!strcmp(k, "VDim:")) { if (geti(&r, &vdim, "VDim")) break; }
        else if (!strcmp(k, "FiniteElementCollection:")) {
          /* "NURBS": every knot vector keeps its order; "NURBSp": MFEM raises
           * every one to order p (degree elevation, other control points) */
          char *c = tok(&r), *e;
          if (!c || strncmp(c, "NURBS", 5)) { mfail(&r, "FiniteElementCollection '%.40s': hovalid reads NURBS collections", c ? c : ""); break; }
          T.fec_line = r.tline;
          if (c[5]) {
            errno = 0;
            T.fec_order = strtol(c + 5, &e, 10);
            if (*e || errno || T.fec_order < 1) { mfail(&r, "FiniteElementCollection '%.40s': not NURBS or NURBS<order>", c); break; }
          }
        }
        else { mfail(&r, "unexpected '%.40s' in FiniteElementSpace", k); break; }
      }
      if (r.rc) break;
      if (!k) { mfail(&r, "FiniteElementSpace without 'Ordering:'"); break; }
      if (getr(&r, &ord, 0, 1, "the ordering")) break;
      if (vdim != dim) { mfail(&r, "VDim %ld differs from the dimension %ld", vdim, dim); break; }
      if (!T.wdof) { mfail(&r, "FiniteElementSpace before 'weights'"); break; }
      if (fits(&r, T.ndof, dim, "coordinates (one point per weight)")) break;
      T.xdof = malloc(sizeof(double) * (size_t)(T.ndof * dim + 1));
      if (!T.xdof) { nomem(&r); break; }
      for (i = 0; i < T.ndof && !r.rc; i++)
        for (c = 0; c < dim && !r.rc; c++) {
          double v;
          if (getd(&r, &v, "a control point coordinate")) break;
          if (ord == 1) T.xdof[i * dim + c] = v;           /* by vdim: x y per point */
          else T.xdof[((i * dim + c) % T.ndof) * dim + (i * dim + c) / T.ndof] = v; /* by nodes: all x, then all y */
        }
    } else if (!strcmp(t, "spacing") || !strcmp(t, "refinements") || !strcmp(t, "knotvector_refinements")) {
      /* v1.1: MFEM's knot spacing formulas and refinement factors, used only
       * when MFEM refines the mesh (the knots and control points given are the
       * geometry): read, checked, and not used */
      long k, n, q;
      if (!v11 && !(nc && !strcmp(t, "spacing"))) { mfail(&r, "section '%s' belongs to 'MFEM NURBS mesh v1.1' (this file says v1.0)", t); break; }
      if (!T.kvs) { mfail(&r, "section '%s' before 'knotvectors'", t); break; }
      if (!strcmp(t, "refinements")) {
        if (!dim) { mfail(&r, "'refinements' before 'dimension'"); break; }
        for (k = 0; k < dim; k++) if (getr(&r, &q, 1, INT_MAX, "a refinement factor")) break;
      } else if (!strcmp(t, "knotvector_refinements")) {
        for (k = 0; k < T.nkv && !r.rc; k++) {
          if (getr(&r, &n, 0, INT_MAX, "a number of refinement factors") || fits(&r, n, 1, "refinement factors")) break;
          for (q = 0; q < n; q++) { long f; if (getr(&r, &f, 1, INT_MAX, "a refinement factor")) break; }
        }
      } else {
        if (getr(&r, &n, 0, LONG_MAX / 2, "the number of spacing formulas") || fits(&r, n, 4, "spacing formulas")) break;
        if (nc && n) { mfail(&r, "%ld spacing formulas in an NC-patch mesh: not supported (hovalid reads 'spacing 0' there)", n); break; }
        for (k = 0; k < n && !r.rc; k++) {
          long ki, type, ni, nd;
          if (getr(&r, &ki, 0, T.nkv - 1, "a knot vector index") || getr(&r, &type, 0, 7, "a spacing type") ||
              getr(&r, &ni, 0, INT_MAX, "a number of integer parameters") ||
              getr(&r, &nd, 0, INT_MAX, "a number of real parameters") || fits(&r, ni + nd, 1, "spacing parameters")) break;
          for (q = 0; q < ni; q++) if (geti(&r, &type, "an integer spacing parameter")) break;
          for (q = 0; q < nd && !r.rc; q++) { double v; getd(&r, &v, "a real spacing parameter"); }
        }
      }
    } else if (!strcmp(t, "mesh_elements") || !strcmp(t, "mesh_edges")) {
      mfail(&r, "section '%s' is not supported", t);
    } else {
      mfail(&r, "unknown section '%.40s'", t);
    }
  }
  if (!r.rc && !dim) lfail(&r, 0, "no 'dimension' section");
  if (!r.rc && !have_patches && v11 && T.kvs && !seen[9])
    lfail(&r, 0, "an 'MFEM NURBS mesh v1.1' topology form needs a 'spacing' section after 'knotvectors' (MFEM requires one)");
  if (!r.rc && !have_patches) {
    if (!T.ev || !T.edges || !T.kvs || !T.wdof || !T.xdof || !seen[nc ? 13 : 4])
      lfail(&r, 0, nc ? "incomplete NURBS NC-patch mesh: it needs elements, vertex_to_knotspan, coordinates, edges, knotvectors, weights and FiniteElementSpace"
                      : "incomplete NURBS mesh: the topology form needs elements, edges, vertices, knotvectors, weights and FiniteElementSpace (or a 'patches' section)");
    else if (!read_topology(&r, m, &T))
      for (i = 0; i < T.nkv && T.fec_order; i++)
        if (T.kvs[i].order != T.fec_order) {
          lfail(&r, T.fec_line, "FiniteElementCollection NURBS%ld, but knot vector %ld has order %d: MFEM raises every knot vector "
                "to order %ld (degree elevation), which hovalid does not reproduce", T.fec_order, i, T.kvs[i].order, T.fec_order);
          break;
        }
  }
done:
  free(T.ev); free(T.eline); free(T.edges); free(T.wdof); free(T.xdof); free(T.v2k); free(T.v2kline);
  if (T.kvs) { for (i = 0; i < T.nkv; i++) free(T.kvs[i].k); free(T.kvs); }
  if (r.rc) { hv_nurbs_mesh_free(m); return r.rc; }
  m->dim = (int)dim;
  return 0;
}

void hv_nurbs_mesh_free(hv_nurbs_mesh *m) {
  int i, d;
  if (!m) return;
  for (i = 0; i < m->npatch; i++) {
    for (d = 0; d < 3; d++) free((double *)m->patch[i].knots[d]);
    free((double *)m->patch[i].xyz);
    free((double *)m->patch[i].weights);
  }
  free(m->patch);
  memset(m, 0, sizeof *m);
}
