/* Reader of MFEM's "MFEM NURBS mesh v1.0" files, both forms:
 *  - patches: per patch "knotvectors", "dimension" and "controlpoints"
 *    (homogeneous: w x, w y, [w z,] w) or "controlpoints_cartesian" (x, y, [z,] w);
 *  - topology: "elements", "edges" (knot vector index, v0, v1), "knotvectors",
 *    "weights" and a "FiniteElementSpace" with one point per degree of freedom.
 * In the topology form the degrees of freedom are numbered vertices first, then
 * the interior points of every edge (from its lower-numbered vertex to the
 * higher one; the edge's knot vector runs from v0 to v1 as listed), then
 * (3D) faces, then the interior points of every element (direction 0
 * fastest).  An element direction that runs against an edge takes its points,
 * or its knot vector, reversed.  3D files whose faces carry
 * interior points are refused (their orientation rules are not implemented).
 * Every error says "file:line: message". */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <stdarg.h>
#include <errno.h>
#include <math.h>
#include "internal.h"

typedef struct {
  const char *path;
  char *buf;
  size_t len, pos;
  long line, tline;   /* current line; line of the last token read */
  char *err; size_t errlen;
  int rc;
} mr_t;

static int mfail(mr_t *r, const char *fmt, ...) {
  if (r->rc) return r->rc;
  if (r->err && r->errlen) {
    va_list ap;
    int n = snprintf(r->err, r->errlen, "%s:%ld: ", r->path, r->tline ? r->tline : r->line);
    va_start(ap, fmt);
    if (n >= 0 && (size_t)n < r->errlen) vsnprintf(r->err + n, r->errlen - (size_t)n, fmt, ap);
    va_end(ap);
  }
  return r->rc = HV_EFORMAT;
}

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
  if (r->pos < r->len && r->buf[r->pos] != '\n' && r->buf[r->pos] != '#') r->buf[r->pos++] = 0;
  else if (r->pos < r->len && r->buf[r->pos] == '\n') { r->buf[r->pos] = 0; r->pos++; r->line++; }
  return t;
}

/* peek: the next token without consuming it */
static char *peek(mr_t *r, long *line) {
  size_t p = r->pos; long l = r->line;
  while (p < r->len) {
    char c = r->buf[p];
    if (c == '#') { while (p < r->len && r->buf[p] != '\n') p++; continue; }
    if (c == '\n') l++;
    else if (c != ' ' && c != '\t' && c != '\r' && c != 0) break;
    p++;
  }
  if (line) *line = l;
  return p < r->len ? r->buf + p : NULL;
}

/* does the next token equal w? (not consumed) */
static int peek_is(mr_t *r, const char *w) {
  char *p = peek(r, NULL);
  size_t n = strlen(w);
  return p && !strncmp(p, w, n) && (p[n] == 0 || strchr(" \t\r\n#", p[n]));
}

static int geti(mr_t *r, long *v, const char *what) {
  char *t = tok(r), *e;
  if (!t) return mfail(r, "unexpected end of file: expected %s", what);
  errno = 0;
  *v = strtol(t, &e, 10);
  if (*e || errno) return mfail(r, "expected %s (an integer), found '%.40s'", what, t);
  return 0;
}

static int getd(mr_t *r, double *v, const char *what) {
  char *t = tok(r);
  if (!t) return mfail(r, "unexpected end of file: expected %s", what);
  if (!hv__parse_double(t, strlen(t), v)) return mfail(r, "expected %s (a number), found '%.40s'", what, t);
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
  if (geti(r, &o, "a knot vector order") || geti(r, &n, "a control point count")) return r->rc;
  if (o < 1 || o > 4) return mfail(r, "knot vector order %ld: hovalid supports 1..4", o);
  if (n <= o || n > 100000) return mfail(r, "knot vector with %ld control points for order %ld", n, o);
  kv->order = (int)o; kv->ncp = (int)n;
  kv->k = malloc(sizeof(double) * (size_t)(n + o + 1));
  if (!kv->k) return r->rc = HV_ENOMEM;
  for (i = 0; i < n + o + 1; i++) {
    char what[96];
    snprintf(what, sizeof what, "knot %ld of %ld (order %ld, %ld control points)", i + 1, n + o + 1, o, n);
    if (getd(r, &kv->k[i], what)) return r->rc;
  }
  for (i = 1; i < n + o + 1; i++)
    if (kv->k[i] < kv->k[i - 1]) return mfail(r, "knot vector is not non-decreasing (knot %ld)", i);
  return 0;
}

/* one patch appended to the mesh (takes ownership of knots and points) */
static int add_patch(mr_t *r, hv_nurbs_mesh *m, int dim, kv_t *kv, double *xyz, double *w, int homog) {
  hv_patch *p;
  int d;
  char msg[200];
  hv_patch *np = realloc(m->patch, sizeof(hv_patch) * (size_t)(m->npatch + 1));
  if (!np) return r->rc = HV_ENOMEM;
  m->patch = np;
  p = &m->patch[m->npatch++];
  memset(p, 0, sizeof *p);
  p->dim = dim;
  for (d = 0; d < dim; d++) { p->degree[d] = kv[d].order; p->ncp[d] = kv[d].ncp; p->knots[d] = kv[d].k; }
  p->xyz = xyz; p->weights = w; p->homogeneous = homog;
  if (hv_patch_check(p, msg, sizeof msg)) return mfail(r, "patch %d: %s", m->npatch, msg);
  return 0;
}

static int read_patches(mr_t *r, hv_nurbs_mesh *m, int dim) {
  while (peek_is(r, "knotvectors")) {
    kv_t kv[3] = {{0}};
    long nkv, d, sd, i, n = 1, c;
    tok(r);
    if (geti(r, &nkv, "the number of knot vectors")) return r->rc;
    if (nkv != dim) return mfail(r, "a patch of a %dD mesh needs %d knot vectors, not %ld", dim, dim, nkv);
    for (d = 0; d < nkv && !read_kv(r, &kv[d]); d++) n *= kv[d].ncp;
    if (!r->rc && (expect(r, "dimension") || geti(r, &sd, "the space dimension"))) {}
    if (!r->rc && sd != dim) mfail(r, "patch space dimension %ld differs from the mesh dimension %d", sd, dim);
    char *kind = r->rc ? NULL : tok(r);
    if (!r->rc && (!kind || (strcmp(kind, "controlpoints") && strcmp(kind, "controlpoints_homogeneous") &&
                             strcmp(kind, "controlpoints_cartesian"))))
      mfail(r, "expected 'controlpoints' or 'controlpoints_cartesian'");
    if (r->rc) { for (d = 0; d < 3; d++) free(kv[d].k); return r->rc; }
    int cart = !strcmp(kind, "controlpoints_cartesian");
    double *x = malloc(sizeof(double) * (size_t)(n * dim)), *w = malloc(sizeof(double) * (size_t)n);
    if (!x || !w) { free(x); free(w); return r->rc = HV_ENOMEM; }
    for (i = 0; i < n; i++) {
      for (c = 0; c < dim; c++) if (getd(r, &x[i * dim + c], "a control point coordinate")) break;
      if (r->rc || getd(r, &w[i], "a weight")) {
        free(x); free(w);
        for (d = 0; d < nkv; d++) free(kv[d].k);
        return r->rc;
      }
      if (!(w[i] > 0)) {
        double wi = w[i];
        free(x); free(w);
        for (d = 0; d < nkv; d++) free(kv[d].k);
        return mfail(r, "control point %ld: weight %g is not > 0", i, wi);
      }
    }
    /* homogeneous points stay as given: dividing by w would round them */
    if (add_patch(r, m, dim, kv, x, w, !cart)) return r->rc;
  }
  if (!m->npatch) return mfail(r, "'patches' holds no patch");
  return 0;
}

/* topology form */
typedef struct { int kv, v0, v1; } edge_t;

static int find_edge(const edge_t *e, int ne, int a, int b, int *rev) {
  int i;
  for (i = 0; i < ne; i++) {
    if (e[i].v0 == a && e[i].v1 == b) { *rev = 0; return i; }
    if (e[i].v0 == b && e[i].v1 == a) { *rev = 1; return i; }
  }
  return -1;
}

static int read_topology(mr_t *r, hv_nurbs_mesh *m, int dim, long nel, long *ev, long nedge, edge_t *edges,
                         long nv, long nkv, kv_t *kvs, double *wdof, long ndof, double *xdof) {
  /* local edges running along each direction, from the patch origin: (a, b) vertex slots */
  static const int e2[2][2] = {{0, 1}, {0, 3}};                  /* 2D: u along 0-1, v along 0-3 */
  static const int e3[3][2] = {{0, 1}, {0, 3}, {0, 4}};
  /* every edge of the patch as (direction, corner a, corner b) with the patch index
   * of corner a: 2D square corners 0..3, 3D cube corners 0..7 (MFEM order) */
  static const int sq_edges[4][3] = {{0, 0, 1}, {1, 1, 2}, {0, 3, 2}, {1, 0, 3}};
  static const int cube_edges[12][3] = {{0, 0, 1}, {1, 1, 2}, {0, 3, 2}, {1, 0, 3}, {0, 4, 5}, {1, 5, 6},
                                        {0, 7, 6}, {1, 4, 7}, {2, 0, 4}, {2, 1, 5}, {2, 2, 6}, {2, 3, 7}};
  int nvpe = dim == 2 ? 4 : 8, necc = dim == 2 ? 4 : 12;
  long *eoff = malloc(sizeof(long) * (size_t)(nedge + 1)), el, off;
  long i, c;
  if (!eoff) return r->rc = HV_ENOMEM;
  /* offsets of the edge interiors */
  off = nv;
  for (i = 0; i < nedge; i++) {
    if (edges[i].kv < 0 || edges[i].kv >= nkv) { free(eoff); return mfail(r, "edge %ld: knot vector %d does not exist", i, edges[i].kv); }
    eoff[i] = off;
    off += kvs[edges[i].kv].ncp - 2;
  }
  eoff[nedge] = off;
  for (el = 0; el < nel; el++) {
    kv_t kv[3] = {{0}};
    long *dof = NULL;
    double *x = NULL, *w = NULL;
    int d, n[3] = {1, 1, 1}, rev, a, b, ok = 1;
    long *V = ev + el * nvpe;
    for (d = 0; d < dim; d++) {
      a = dim == 2 ? e2[d][0] : e3[d][0]; b = dim == 2 ? e2[d][1] : e3[d][1];
      int ei = find_edge(edges, (int)nedge, (int)V[a], (int)V[b], &rev);
      if (ei < 0) { mfail(r, "element %ld: no edge joins vertices %ld and %ld", el, V[a], V[b]); goto bad; }
      kv_t *src = &kvs[edges[ei].kv];
      kv[d].order = src->order; kv[d].ncp = src->ncp;
      kv[d].k = malloc(sizeof(double) * (size_t)(src->ncp + src->order + 1));
      if (!kv[d].k) { r->rc = HV_ENOMEM; goto bad; }
      int nk = src->ncp + src->order + 1, q;
      for (q = 0; q < nk; q++) /* reversed edge: the knot vector read backwards */
        kv[d].k[q] = rev ? src->k[0] + src->k[nk - 1] - src->k[nk - 1 - q] : src->k[q];
      n[d] = src->ncp;
    }
    if (dim == 3) for (d = 0; d < 3; d++) {
      int other = (n[(d + 1) % 3] > 2) && (n[(d + 2) % 3] > 2);
      if (other) ok = 0;
    }
    if (!ok) {
      for (d = 0; d < dim; d++) free(kv[d].k);
      free(eoff);
      return mfail(r, "element %ld: 3D faces with interior control points are not supported in the topology form (use the 'patches' form)", el);
    }
    long np = (long)n[0] * n[1] * n[2];
    dof = malloc(sizeof(long) * (size_t)np);
    x = malloc(sizeof(double) * (size_t)(np * dim)); w = malloc(sizeof(double) * (size_t)np);
    if (!dof || !x || !w) { r->rc = HV_ENOMEM; goto bad; }
    for (i = 0; i < np; i++) dof[i] = -1;
#define PI(i, j, k) ((i) + (long)n[0] * ((j) + (long)n[1] * (k)))
    /* corners */
    for (c = 0; c < nvpe; c++) {
      int ci = (c == 1 || c == 2 || c == 5 || c == 6) ? n[0] - 1 : 0;
      int cj = (c == 2 || c == 3 || c == 6 || c == 7) ? n[1] - 1 : 0;
      int ck = c >= 4 ? n[2] - 1 : 0;
      dof[PI(ci, cj, ck)] = V[c];
    }
    /* edges */
    for (c = 0; c < necc; c++) {
      const int *E = dim == 2 ? sq_edges[c] : cube_edges[c];
      int dd = E[0], ca = E[1], cb = E[2], q;
      int ei = find_edge(edges, (int)nedge, (int)V[ca], (int)V[cb], &rev);
      if (ei < 0) { mfail(r, "element %ld: no edge joins vertices %ld and %ld", el, V[ca], V[cb]); goto bad; }
      int len = n[dd] - 2;
      if (eoff[ei + 1] - eoff[ei] != len) {
        mfail(r, "element %ld: edge %d has %ld interior points, the element needs %d", el, ei, eoff[ei + 1] - eoff[ei], len);
        goto bad;
      }
      int ci = (ca == 1 || ca == 2 || ca == 5 || ca == 6) ? n[0] - 1 : 0;
      int cj = (ca == 2 || ca == 3 || ca == 6 || ca == 7) ? n[1] - 1 : 0;
      int ck = ca >= 4 ? n[2] - 1 : 0;
      for (q = 1; q <= len; q++) {
        int ii = ci, jj = cj, kk = ck;
        if (dd == 0) ii = q; else if (dd == 1) jj = q; else kk = q;
        /* MFEM numbers an edge's interior from its lower vertex to its higher one */
        dof[PI(ii, jj, kk)] = eoff[ei] + (V[ca] > V[cb] ? len - q : q - 1);
      }
    }
#undef PI
    /* interiors: after all edges (2D) -- in 3D faces have none here */
    long inner = 1;
    for (d = 0; d < dim; d++) inner *= n[d] - 2;
    long base = off;
    for (i = 0; i < el; i++) {
      /* interiors of earlier elements: recomputed from their edges' sizes */
      long *V2 = ev + i * nvpe, s = 1;
      int dd;
      for (dd = 0; dd < dim; dd++) {
        int a2 = dim == 2 ? e2[dd][0] : e3[dd][0], b2 = dim == 2 ? e2[dd][1] : e3[dd][1], rv;
        int ei = find_edge(edges, (int)nedge, (int)V2[a2], (int)V2[b2], &rv);
        if (ei < 0) { mfail(r, "element %ld: no edge joins vertices %ld and %ld", i, V2[a2], V2[b2]); goto bad; }
        s *= kvs[edges[ei].kv].ncp - 2;
      }
      base += s;
    }
    long q2 = 0;
    for (i = 0; i < np; i++) if (dof[i] < 0) dof[i] = base + q2++;
    if (q2 != inner) { mfail(r, "element %ld: inconsistent interior count", el); goto bad; }
    for (i = 0; i < np; i++) {
      if (dof[i] < 0 || dof[i] >= ndof) { mfail(r, "element %ld: degree of freedom %ld beyond the %ld given", el, dof[i], ndof); goto bad; }
      for (c = 0; c < dim; c++) x[i * dim + c] = xdof[dof[i] * dim + c];
      w[i] = wdof[dof[i]];
    }
    free(dof); dof = NULL;
    if (add_patch(r, m, dim, kv, x, w, 0)) { free(eoff); return r->rc; }
    continue;
  bad:
    for (d = 0; d < 3; d++) free(kv[d].k);
    free(dof); free(x); free(w); free(eoff);
    return r->rc;
  }
  free(eoff);
  return 0;
}

int hv_read_mfem_nurbs(const char *path, hv_nurbs_mesh *m, char *err, size_t errlen) {
  char *buf;
  size_t len;
  int e;
  if (!m) return HV_EINVAL;
  memset(m, 0, sizeof *m);
  if (err && errlen) err[0] = 0;
  if ((e = hv__load_file(path, &buf, &len, err, errlen))) return e;
  e = hv__read_mfem_nurbs_buf(path, buf, len, m, err, errlen);
  free(buf);
  return e;
}

int hv__read_mfem_nurbs_buf(const char *path, char *buf, size_t len, hv_nurbs_mesh *m, char *err,
                            size_t errlen) {
  mr_t r;
  long dim = 0, nel = 0, nedge = 0, nv = 0, nkv = 0, ndof = 0, i, c;
  long *ev = NULL;
  edge_t *edges = NULL;
  kv_t *kvs = NULL;
  double *wdof = NULL, *xdof = NULL;
  int have_patches = 0;
  memset(m, 0, sizeof *m);
  memset(&r, 0, sizeof r);
  r.path = path; r.err = err; r.errlen = errlen; r.line = 1;
  if (err && errlen) err[0] = 0;
  r.buf = buf; r.len = len;
  if (strncmp(r.buf, "MFEM NURBS mesh v1.0", 20)) { mfail(&r, "not an MFEM NURBS mesh (first line must be 'MFEM NURBS mesh v1.0')"); goto done; }
  r.pos = 20;
  while (!r.rc) {
    char *t = tok(&r);
    if (!t) break;
    if (!strcmp(t, "dimension")) {
      if (geti(&r, &dim, "the dimension")) break;
      if (dim != 2 && dim != 3) { mfail(&r, "dimension %ld: hovalid reads 2D and 3D NURBS meshes", dim); break; }
    } else if (!strcmp(t, "elements")) {
      long k, a, g, nvpe;
      if (!dim) { mfail(&r, "'elements' before 'dimension'"); break; }
      if (geti(&r, &nel, "the number of elements")) break;
      if (nel < 0 || nel > (long)r.len) { mfail(&r, "bad element count %ld", nel); break; }
      nvpe = dim == 2 ? 4 : 8;
      ev = malloc(sizeof(long) * (size_t)(nel * nvpe + 1));
      if (!ev) { r.rc = HV_ENOMEM; break; }
      for (i = 0; i < nel && !r.rc; i++) {
        if (geti(&r, &a, "an element attribute") || geti(&r, &g, "an element geometry")) break;
        if (g != (dim == 2 ? 3 : 5)) { mfail(&r, "element %ld: geometry %ld is not a %s", i, g, dim == 2 ? "square (3)" : "cube (5)"); break; }
        for (k = 0; k < nvpe; k++) if (geti(&r, &ev[i * nvpe + k], "a vertex index")) break;
      }
    } else if (!strcmp(t, "boundary")) {
      long nb, k, a, g;
      if (geti(&r, &nb, "the number of boundary elements")) break;
      for (i = 0; i < nb && !r.rc; i++) {
        if (geti(&r, &a, "an attribute") || geti(&r, &g, "a geometry")) break;
        long nvb = g == 1 ? 2 : g == 3 ? 4 : -1;
        if (nvb < 0) { mfail(&r, "boundary element %ld: unknown geometry %ld", i, g); break; }
        for (k = 0; k < nvb; k++) if (geti(&r, &a, "a vertex index")) break;
      }
    } else if (!strcmp(t, "edges")) {
      if (geti(&r, &nedge, "the number of edges")) break;
      if (nedge < 0 || nedge > (long)r.len) { mfail(&r, "bad edge count %ld", nedge); break; }
      edges = malloc(sizeof(edge_t) * (size_t)(nedge + 1));
      if (!edges) { r.rc = HV_ENOMEM; break; }
      for (i = 0; i < nedge && !r.rc; i++) {
        long a, b, k;
        if (geti(&r, &k, "a knot vector index") || geti(&r, &a, "a vertex index") || geti(&r, &b, "a vertex index")) break;
        edges[i].kv = (int)k; edges[i].v0 = (int)a; edges[i].v1 = (int)b;
      }
    } else if (!strcmp(t, "vertices")) {
      if (geti(&r, &nv, "the number of vertices")) break;
      /* vertices carry no coordinates in NURBS meshes (the control points do) */
      char *p = peek(&r, NULL);
      if (p && ((*p >= '0' && *p <= '9') || *p == '-' || *p == '.')) { mfail(&r, "vertex coordinates in a NURBS mesh are not expected"); break; }
    } else if (!strcmp(t, "patches")) {
      if (!dim) { mfail(&r, "'patches' before 'dimension'"); break; }
      have_patches = 1;
      read_patches(&r, m, (int)dim);
    } else if (!strcmp(t, "knotvectors")) {
      if (geti(&r, &nkv, "the number of knot vectors")) break;
      if (nkv < 1 || nkv > 100000) { mfail(&r, "bad knot vector count %ld", nkv); break; }
      kvs = calloc((size_t)nkv, sizeof(kv_t));
      if (!kvs) { r.rc = HV_ENOMEM; break; }
      for (i = 0; i < nkv && !r.rc; i++) read_kv(&r, &kvs[i]);
    } else if (!strcmp(t, "weights")) {
      long cap = 1024;
      wdof = malloc(sizeof(double) * (size_t)cap);
      ndof = 0;
      while (!r.rc) {
        char *p = peek(&r, NULL);
        if (!p || !((*p >= '0' && *p <= '9') || *p == '.' || *p == '-' || *p == '+')) break;
        if (ndof == cap) { cap *= 2; double *nw = realloc(wdof, sizeof(double) * (size_t)cap); if (!nw) { r.rc = HV_ENOMEM; break; } wdof = nw; }
        if (getd(&r, &wdof[ndof], "a weight")) break;
        if (!(wdof[ndof] > 0)) { mfail(&r, "weight %ld is %g, not > 0", ndof, wdof[ndof]); break; }
        ndof++;
      }
    } else if (!strcmp(t, "FiniteElementSpace")) {
      long vdim = 0, ord = 1;
      char *k;
      while ((k = tok(&r)) && strcmp(k, "Ordering:")) {
        if (!strcmp(k, "VDim:")) { if (geti(&r, &vdim, "VDim")) break; }
        else if (!strcmp(k, "FiniteElementCollection:")) tok(&r);
      }
      if (r.rc) break;
      if (!k) { mfail(&r, "FiniteElementSpace without 'Ordering:'"); break; }
      if (geti(&r, &ord, "the ordering")) break;
      if (vdim != dim) { mfail(&r, "VDim %ld differs from the dimension %ld", vdim, dim); break; }
      if (!wdof) { mfail(&r, "FiniteElementSpace before 'weights'"); break; }
      xdof = malloc(sizeof(double) * (size_t)(ndof * dim + 1));
      if (!xdof) { r.rc = HV_ENOMEM; break; }
      for (i = 0; i < ndof && !r.rc; i++)
        for (c = 0; c < dim && !r.rc; c++) {
          double v;
          if (getd(&r, &v, "a control point coordinate")) break;
          if (ord == 1) xdof[i * dim + c] = v;           /* by vdim: x y per point */
          else xdof[((i * dim + c) % ndof) * dim + (i * dim + c) / ndof] = v; /* by nodes: all x, then all y */
        }
    } else if (!strcmp(t, "mesh_elements") || !strcmp(t, "mesh_edges")) {
      mfail(&r, "section '%s' is not supported", t);
    } else {
      mfail(&r, "unknown section '%.40s'", t);
    }
  }
  if (!r.rc && !have_patches) {
    if (!ev || !edges || !kvs || !wdof || !xdof) mfail(&r, "incomplete NURBS mesh: needs elements, edges, knotvectors, weights and FiniteElementSpace");
    else read_topology(&r, m, (int)dim, nel, ev, nedge, edges, nv, nkv, kvs, wdof, ndof, xdof);
  }
done:
  free(ev); free(edges); free(wdof); free(xdof);
  if (kvs) { for (i = 0; i < nkv; i++) free(kvs[i].k); free(kvs); }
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
