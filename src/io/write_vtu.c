/* Writer of VTK XML unstructured grids (.vtu): the mesh with hovalid's
 * per-element results as CellData.  DataArrays are inline binary (base64 of
 * a UInt64 byte count and the values, native byte order, one line), which VTK,
 * ParaView and hovalid's own reader read. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <stdint.h>
#include <math.h>
#include "internal.h"

/* The file version: 2.2, VTK 9's numbering of Lagrange and Bezier hexahedra.
 * VTK reads files of versions below 2.1 in the numbering of VTK 8, where the
 * points of the edges along k at corners (1,1) and (0,1) come the other way
 * round (vtkUpdateCellsV8toV9): written as "1.0", every hexahedron of order
 * >= 2 would show in ParaView with those edges swapped. */
#define VTU_VERSION "2.2"

enum { VTK_VERTEX = 1, VTK_POLY_VERTEX = 2, VTK_LINE = 3, VTK_LAGRANGE_CURVE = 68, VTK_BEZIER_CURVE = 75 };

/* base64 of a stream of bytes, on one line (VTK's reader takes no line breaks inside) */
typedef struct {
  FILE *f;
  unsigned char in[3];
  int nin, col;
} b64_t;

static void b64_flush3(b64_t *b, int n) {
  static const char A[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  unsigned char *s = b->in;
  char o[4];
  o[0] = A[s[0] >> 2];
  o[1] = A[((s[0] & 3) << 4) | (n > 1 ? s[1] >> 4 : 0)];
  o[2] = n > 1 ? A[((s[1] & 15) << 2) | (n > 2 ? s[2] >> 6 : 0)] : '=';
  o[3] = n > 2 ? A[s[2] & 63] : '=';
  fwrite(o, 1, 4, b->f);
  b->col += 4;
  b->nin = 0;
}
static void b64_put(b64_t *b, const void *p, size_t n) {
  const unsigned char *c = p;
  while (n--) {
    b->in[b->nin++] = *c++;
    if (b->nin == 3) b64_flush3(b, 3);
  }
}
static void b64_end(b64_t *b) {
  if (b->nin) { memset(b->in + b->nin, 0, 3 - (size_t)b->nin); b64_flush3(b, b->nin); }
  if (b->col) fputc('\n', b->f);
  b->col = 0;
}

/* the VTK cell of element e: type, point count, and VTK point k = Gmsh node
 * perm[k] (NULL: the first np nodes in order) */
static void vtk_cell(const hv_mesh *m, size_t e, int *vt, int *np, const unsigned char **perm) {
  int g = m->gmsh_type[e], nn = (int)(m->conn_ptr[e + 1] - m->conn_ptr[e]);
  int basis = m->basis ? m->basis[e] : HV_LAGRANGE, i, best = -1;
  const hv__gmsh_type *gt = g > 0 ? hv__gmsh_find(g) : NULL;
  *perm = NULL;
  if (!gt || gt->nnodes != nn) { *vt = VTK_POLY_VERTEX; *np = nn; return; } /* a type hovalid does not know */
  if (gt->dim == 0) { *vt = VTK_VERTEX; *np = 1; return; }
  if (gt->dim == 1) { /* Gmsh's and VTK's curves: the ends, then the inner nodes in order */
    *vt = gt->order == 1 ? VTK_LINE : basis == HV_BEZIER ? VTK_BEZIER_CURVE : VTK_LAGRANGE_CURVE;
    *np = nn;
    return;
  }
  /* (Gauss-Lobatto nodes above order 2 are not VTK's equispaced Lagrange points) */
  if (basis != HV_NODES_OTHER && !(hv__basis_gl(basis) && gt->order > 2))
    for (i = 0; i < hv__vtk_ntypes; i++) {
      const hv__vtk_type *v = &hv__vtk_types[i];
      if (v->gmsh != g || v->npts != nn) continue;
      /* Bezier cells even of order 1: a rational one is not its straight cell */
      if (basis == HV_BEZIER) { if (v->basis == HV_BEZIER) { best = i; break; } }
      else if (v->basis != HV_BEZIER && (best < 0 || v->vtk < 68)) best = i; /* classic cells first */
    }
  if (best >= 0) { *vt = hv__vtk_types[best].vtk; *np = nn; *perm = hv__vtk_types[best].perm; return; }
  /* no VTK cell is this element (VTK's curved pyramids are not Gmsh's; nodes
   * not at equispaced points; orders VTK's tables here lack): the straight
   * cell of its corners, never a wrong curved one */
  {
    int lin, nc = hv__wcorners(gt, &lin);
    static const int vlin[16] = {0, VTK_LINE, 5, 9, 10, 12, 13, 14, 0, 0, 0, 0, 0, 0, 0, VTK_VERTEX};
    if (!nc) { *vt = VTK_POLY_VERTEX; *np = nn; return; }
    *vt = vlin[lin]; *np = nc;
  }
}

static const char *endian(void) {
  const uint16_t one = 1;
  return *(const unsigned char *)&one ? "LittleEndian" : "BigEndian";
}

static void head(FILE *f, const char *type, const char *name, int ncomp) {
  fprintf(f, "<DataArray type=\"%s\" Name=\"%s\"", type, name);
  if (ncomp > 1) fprintf(f, " NumberOfComponents=\"%d\"", ncomp);
  fprintf(f, " format=\"binary\">\n");
}

/* an inline binary DataArray: its header line and its
 * byte count (the UInt64 header of VTK's base64 blocks), then the values by
 * b64_put, then arr_end */
static void arr_begin(FILE *f, b64_t *b, const char *type, const char *name, int ncomp, uint64_t bytes) {
  head(f, type, name, ncomp);
  b64_put(b, &bytes, 8);
}
static void arr_end(FILE *f, b64_t *b) {
  b64_end(b);
  fprintf(f, "</DataArray>\n");
}

/* the file's first lines, up to the <Piece> of np points and nc cells */
static void begin(FILE *f, const char *what, size_t np, size_t nc) {
  fprintf(f, "<?xml version=\"1.0\"?>\n<!-- %s, written by hovalid %s -->\n"
             "<VTKFile type=\"UnstructuredGrid\" version=\"" VTU_VERSION "\" byte_order=\"%s\" header_type=\"UInt64\">\n"
             "<UnstructuredGrid>\n<Piece NumberOfPoints=\"%zu\" NumberOfCells=\"%zu\">\n",
          what, HV_VERSION, endian(), np, nc);
}

int hv_write_vtu(const char *path, const hv_mesh *m, const hv_result *res, const unsigned char *keep,
                 char *err, size_t errlen) {
  hv__wfile w;
  size_t *map = NULL, nn, ne, e, i, tot = 0;
  int rc, a, vt, np;
  const unsigned char *perm;
  b64_t b;
  FILE *f;
  if (err && errlen) err[0] = 0;
  if (!path) return HV_EINVAL;
  if ((rc = hv__wsubset(m, keep, &map, &nn, &ne))) return rc; /* checks the mesh too */
  for (e = 0; e < m->nelem; e++)
    if (!keep || keep[e]) { vtk_cell(m, e, &vt, &np, &perm); tot += (size_t)np; }
  if ((rc = hv__wopen(&w, path, err, errlen))) { free(map); return rc; }
  f = w.f;
  b.f = f; b.nin = 0; b.col = 0;
  begin(f, "a mesh and its certification", nn, ne);
  if (m->weights) {
    fprintf(f, "<PointData RationalWeights=\"RationalWeights\">\n");
    arr_begin(f, &b, "Float64", "RationalWeights", 1, (uint64_t)nn * 8);
    for (i = 0; i < m->nnodes; i++) if (map[i] != SIZE_MAX) b64_put(&b, &m->weights[i], 8);
    arr_end(f, &b);
    fprintf(f, "</PointData>\n");
  }
  fprintf(f, "<CellData Scalars=\"hovalid_verdict\">\n");
  for (a = 0; a <= HV__WNARR; a++) {
    int sz = a < 2 ? 1 : 8;
    arr_begin(f, &b, a < 2 ? "Int8" : a < HV__WNARR ? "Float64" : "Int64", hv__warr_name[a], 1, (uint64_t)ne * (uint64_t)sz);
    for (e = 0; e < m->nelem; e++) {
      double v[HV__WNARR];
      if (keep && !keep[e]) continue;
      hv__wvalues(res ? &res[e] : NULL, v);
      if (a < 2) { int8_t c = (int8_t)v[a]; b64_put(&b, &c, 1); }
      else if (a < HV__WNARR) b64_put(&b, &v[a], 8);
      else { int64_t id = m->tag[e]; b64_put(&b, &id, 8); }
    }
    arr_end(f, &b);
  }
  fprintf(f, "</CellData>\n<Points>\n");
  arr_begin(f, &b, "Float64", "Points", 3, (uint64_t)nn * 24);
  for (i = 0; i < m->nnodes; i++) if (map[i] != SIZE_MAX) b64_put(&b, &m->xyz[3 * i], 24);
  arr_end(f, &b);
  fprintf(f, "</Points>\n<Cells>\n");
  arr_begin(f, &b, "Int64", "connectivity", 1, (uint64_t)tot * 8);
  for (e = 0; e < m->nelem; e++) {
    const size_t *cn = m->conn + m->conn_ptr[e];
    if (keep && !keep[e]) continue;
    vtk_cell(m, e, &vt, &np, &perm);
    for (a = 0; a < np; a++) { int64_t k = (int64_t)map[cn[perm ? perm[a] : a]]; b64_put(&b, &k, 8); }
  }
  arr_end(f, &b);
  arr_begin(f, &b, "Int64", "offsets", 1, (uint64_t)ne * 8);
  tot = 0;
  for (e = 0; e < m->nelem; e++) {
    int64_t o;
    if (keep && !keep[e]) continue;
    vtk_cell(m, e, &vt, &np, &perm);
    tot += (size_t)np; o = (int64_t)tot;
    b64_put(&b, &o, 8);
  }
  arr_end(f, &b);
  arr_begin(f, &b, "UInt8", "types", 1, (uint64_t)ne);
  for (e = 0; e < m->nelem; e++) {
    uint8_t t;
    if (keep && !keep[e]) continue;
    vtk_cell(m, e, &vt, &np, &perm);
    t = (uint8_t)vt; b64_put(&b, &t, 1);
  }
  arr_end(f, &b);
  fprintf(f, "</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n");
  free(map);
  return hv__wclose(&w, 0, err, errlen);
}

int hv__write_witness_vtu(const char *path, const hv_mesh *m, const hv_result *res, char *err, size_t errlen) {
  hv__wfile w;
  size_t e, n = 0, k;
  int rc;
  b64_t b;
  FILE *f;
  for (e = 0; e < m->nelem; e++) n += res[e].verdict == HV_INVALID;
  if ((rc = hv__wopen(&w, path, err, errlen))) return rc;
  f = w.f;
  b.f = f; b.nin = 0; b.col = 0;
  begin(f, "witness points of invalid elements", n, n);
  fprintf(f, "<CellData>\n");
  arr_begin(f, &b, "Int64", "hovalid_id", 1, (uint64_t)n * 8);
  for (e = 0; e < m->nelem; e++)
    if (res[e].verdict == HV_INVALID) { int64_t id = m->tag[e]; b64_put(&b, &id, 8); }
  arr_end(f, &b);
  arr_begin(f, &b, "Int8", "hovalid_status", 1, (uint64_t)n);
  for (e = 0; e < m->nelem; e++)
    if (res[e].verdict == HV_INVALID) { int8_t s = (int8_t)res[e].status; b64_put(&b, &s, 1); }
  arr_end(f, &b);
  fprintf(f, "</CellData>\n<Points>\n");
  arr_begin(f, &b, "Float64", "Points", 3, (uint64_t)n * 24);
  for (e = 0; e < m->nelem; e++)
    if (res[e].verdict == HV_INVALID) { double x[3]; hv__witness_point(m, e, &res[e], x); b64_put(&b, x, 24); }
  arr_end(f, &b);
  fprintf(f, "</Points>\n<Cells>\n");
  arr_begin(f, &b, "Int64", "connectivity", 1, (uint64_t)n * 8);
  for (k = 0; k < n; k++) { int64_t v = (int64_t)k; b64_put(&b, &v, 8); }
  arr_end(f, &b);
  arr_begin(f, &b, "Int64", "offsets", 1, (uint64_t)n * 8);
  for (k = 0; k < n; k++) { int64_t v = (int64_t)k + 1; b64_put(&b, &v, 8); }
  arr_end(f, &b);
  arr_begin(f, &b, "UInt8", "types", 1, (uint64_t)n);
  for (k = 0; k < n; k++) { uint8_t t = VTK_VERTEX; b64_put(&b, &t, 1); }
  arr_end(f, &b);
  fprintf(f, "</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n");
  return hv__wclose(&w, 0, err, errlen);
}

/* ---- NURBS and B-spline patches: one rational Bezier cell per span ---------- */

/* VTK's numbering of a quadrilateral's lattice (vtkHigherOrderQuadrilateral::
 * PointIndexFromIJK): corners counter-clockwise, then the edges (i along
 * j = 0, j along i = deg0, i along j = deg1, j along i = 0, each in increasing
 * i or j), then the interior with i fastest */
int hv__vtk_quad_index(int i, int j, const int *deg) {
  int ib = i == 0 || i == deg[0], jb = j == 0 || j == deg[1];
  if (ib && jb) return i ? (j ? 2 : 1) : (j ? 3 : 0);
  if (jb) return 4 + (i - 1) + (j ? deg[0] - 1 + deg[1] - 1 : 0);
  if (ib) return 4 + (j - 1) + (i ? deg[0] - 1 : 2 * (deg[0] - 1) + deg[1] - 1);
  return 4 + 2 * (deg[0] - 1 + deg[1] - 1) + (i - 1) + (deg[0] - 1) * (j - 1);
}

/* the hexahedron's (vtkHigherOrderHexahedron::PointIndexFromIJK): corners of
 * k = 0 then k = deg2, the edges of those two faces, the edges along k (in
 * corner order), the faces i = 0, i = deg0, j = 0, j = deg1, k = 0, k = deg2,
 * then the interior, i fastest */
int hv__vtk_hex_index(int i, int j, int k, const int *deg) {
  int ib = i == 0 || i == deg[0], jb = j == 0 || j == deg[1], kb = k == 0 || k == deg[2];
  int a = deg[0] - 1, b = deg[1] - 1, c = deg[2] - 1, o = 8;
  int nb = ib + jb + kb;
  if (nb == 3) return (i ? (j ? 2 : 1) : (j ? 3 : 0)) + (k ? 4 : 0);
  if (nb == 2) {
    if (!ib) return o + (i - 1) + (j ? a + b : 0) + (k ? 2 * (a + b) : 0);
    if (!jb) return o + (j - 1) + (i ? a : 2 * a + b) + (k ? 2 * (a + b) : 0);
    return o + 4 * (a + b) + (k - 1) + c * (i ? (j ? 2 : 1) : (j ? 3 : 0));
  }
  o += 4 * (a + b + c);
  if (nb == 1) {
    if (ib) return o + (j - 1) + b * (k - 1) + (i ? b * c : 0);
    o += 2 * b * c;
    if (jb) return o + (i - 1) + a * (k - 1) + (j ? c * a : 0);
    o += 2 * c * a;
    return o + (i - 1) + a * (j - 1) + (k ? a * b : 0);
  }
  o += 2 * (b * c + c * a + a * b);
  return o + (i - 1) + a * ((j - 1) + b * (k - 1));
}

/* the spans of the patches, in hv_certify_patches' order: per patch its span
 * counts and points per span, with the totals of the kept ones */
typedef struct {
  int ns[3], deg[3], ncp;
  size_t nspan, first; /* spans, and the running number of the first one */
} pinfo_t;

static int patch_info(const hv_patch *P, int np, const unsigned char *keep, pinfo_t *pi, size_t *ncell,
                      size_t *npts, int *rational) {
  int i, d;
  size_t s, run = 0;
  *ncell = 0; *npts = 0; *rational = 0;
  for (i = 0; i < np; i++) {
    int rc = hv_patch_spans(&P[i], pi[i].ns, &pi[i].nspan);
    if (rc) return rc;
    if (P[i].dim != P[0].dim) return HV_EINVAL;
    pi[i].ncp = 1;
    for (d = 0; d < 3; d++) { pi[i].deg[d] = d < P[i].dim ? P[i].degree[d] : 0; pi[i].ncp *= pi[i].deg[d] + 1; }
    pi[i].first = run;
    for (s = 0; s < pi[i].nspan; s++)
      if (!keep || keep[run + s]) { *ncell += 1; *npts += (size_t)pi[i].ncp; }
    run += pi[i].nspan;
    *rational |= P[i].weights != NULL;
  }
  return 0;
}

/* VTK's order of a span's points: ord[v] is the net's point (tensor order)
 * at VTK point v of the cell; mirrored (mir 1), the cell has degrees 0 and 1
 * swapped and at lattice point (i, j, k) the net's point (j, i, k) */
static void vtk_order(int dim, const int *deg, int mir, int *ord) {
  int dg[3] = {deg[mir ? 1 : 0], deg[mir ? 0 : 1], deg[2]}, m0 = deg[0] + 1, m1 = deg[1] + 1, i, j, k;
  for (k = 0; k <= dg[2]; k++)
    for (j = 0; j <= dg[1]; j++)
      for (i = 0; i <= dg[0]; i++) {
        int v = dim == 2 ? hv__vtk_quad_index(i, j, dg) : hv__vtk_hex_index(i, j, k, dg);
        ord[v] = mir ? j + m0 * (i + m1 * k) : i + m0 * (j + m1 * k);
      }
}

/* one pass over every kept span's net: what = 0 weights, 1 points.  The
 * weights and the points are two DataArrays, so the extraction runs once
 * per pass and patch: memory stays one patch's nets, not the whole mesh's. */
static int put_nets(b64_t *b, const hv_patch *P, int np, const pinfo_t *pi, const unsigned char *keep,
                    const unsigned char *mirror, int what) {
  int i;
  for (i = 0; i < np; i++) {
    size_t s, nd = pi[i].nspan * (size_t)pi[i].ncp * 4;
    double *net = malloc(sizeof(double) * (nd ? nd : 1));
    int rc, v, ord[2][125]; /* degrees <= 4: at most 5^3 points */
    if (!net) return HV_ENOMEM;
    if ((rc = hv__patch_nets(&P[i], net))) { free(net); return rc; }
    vtk_order(P[i].dim, pi[i].deg, 0, ord[0]);
    vtk_order(P[i].dim, pi[i].deg, 1, ord[1]);
    for (s = 0; s < pi[i].nspan; s++) {
      size_t g = pi[i].first + s;
      const double *q = net + s * (size_t)pi[i].ncp * 4;
      const int *o = ord[mirror && mirror[g]];
      if (keep && !keep[g]) continue;
      for (v = 0; v < pi[i].ncp; v++) {
        const double *x = q + 4 * (size_t)o[v];
        if (what == 0) b64_put(b, &x[3], 8);
        else b64_put(b, x, 24);
      }
    }
    free(net);
  }
  return 0;
}

int hv_write_vtu_patches(const char *path, const hv_patch *patches, int npatch, const hv_result *res,
                         const unsigned char *keep, const unsigned char *mirror, char *err, size_t errlen) {
  hv__wfile w;
  pinfo_t *pi = NULL;
  size_t nc, npts, s, tot;
  int rc, rat, i, a;
  b64_t b;
  FILE *f;
  if (err && errlen) err[0] = 0;
  if (!path || npatch < 0 || (npatch > 0 && !patches)) return HV_EINVAL;
  if (!(pi = malloc(sizeof(pinfo_t) * (size_t)(npatch ? npatch : 1)))) return HV_ENOMEM;
  if ((rc = patch_info(patches, npatch, keep, pi, &nc, &npts, &rat))) { free(pi); return rc; }
  if ((rc = hv__wopen(&w, path, err, errlen))) { free(pi); return rc; }
  f = w.f;
  b.f = f; b.nin = 0; b.col = 0;
  begin(f, "patches and their certification, one Bezier cell per knot span", npts, nc);
  if (rat) {
    fprintf(f, "<PointData RationalWeights=\"RationalWeights\">\n");
    arr_begin(f, &b, "Float64", "RationalWeights", 1, (uint64_t)npts * 8);
    if ((rc = put_nets(&b, patches, npatch, pi, keep, mirror, 0))) goto out;
    arr_end(f, &b);
    fprintf(f, "</PointData>\n");
  }
  fprintf(f, "<CellData Scalars=\"hovalid_verdict\" HigherOrderDegrees=\"HigherOrderDegrees\">\n");
  for (a = 0; a < HV__WNARR + 4; a++) {
    /* the result arrays, hovalid_id (the span's running number from 1, as the
     * CSV's rows), hovalid_patch (from 1), hovalid_span (its indices from 0),
     * HigherOrderDegrees */
    static const char *const more[] = {"hovalid_patch", "hovalid_span", "HigherOrderDegrees"};
    int sz = a < 2 ? 1 : 8, ncomp = a == HV__WNARR + 2 || a == HV__WNARR + 3 ? 3 : 1;
    arr_begin(f, &b, a < 2 ? "Int8" : a < HV__WNARR ? "Float64" : "Int64", a <= HV__WNARR ? hv__warr_name[a] : more[a - HV__WNARR - 1], ncomp, (uint64_t)nc * (uint64_t)sz * (uint64_t)ncomp);
    for (i = 0; i < npatch; i++)
      for (s = 0; s < pi[i].nspan; s++) {
        size_t g = pi[i].first + s;
        double v[HV__WNARR];
        int64_t id[3];
        int mir = mirror && mirror[g];
        if (keep && !keep[g]) continue;
        hv__wvalues(res ? &res[g] : NULL, v);
        if (a < 2) { int8_t c = (int8_t)v[a]; b64_put(&b, &c, 1); continue; }
        if (a < HV__WNARR) { b64_put(&b, &v[a], 8); continue; }
        id[0] = a == HV__WNARR ? (int64_t)g + 1 : i + 1;
        if (a == HV__WNARR + 2) {
          id[0] = (int64_t)(s % (size_t)pi[i].ns[0]); id[1] = (int64_t)(s / (size_t)pi[i].ns[0] % (size_t)pi[i].ns[1]);
          id[2] = (int64_t)(s / ((size_t)pi[i].ns[0] * (size_t)pi[i].ns[1]));
        }
        if (a == HV__WNARR + 3) {
          id[0] = pi[i].deg[mir ? 1 : 0]; id[1] = pi[i].deg[mir ? 0 : 1]; id[2] = patches[i].dim == 3 ? pi[i].deg[2] : 1;
        }
        b64_put(&b, id, (size_t)ncomp * 8);
      }
    arr_end(f, &b);
  }
  fprintf(f, "</CellData>\n<Points>\n");
  arr_begin(f, &b, "Float64", "Points", 3, (uint64_t)npts * 24);
  if ((rc = put_nets(&b, patches, npatch, pi, keep, mirror, 1))) goto out;
  arr_end(f, &b);
  fprintf(f, "</Points>\n<Cells>\n");
  arr_begin(f, &b, "Int64", "connectivity", 1, (uint64_t)npts * 8);
  for (s = 0; s < npts; s++) { int64_t k = (int64_t)s; b64_put(&b, &k, 8); } /* each cell its own points */
  arr_end(f, &b);
  arr_begin(f, &b, "Int64", "offsets", 1, (uint64_t)nc * 8);
  tot = 0;
  for (i = 0; i < npatch; i++)
    for (s = 0; s < pi[i].nspan; s++) {
      int64_t o;
      if (keep && !keep[pi[i].first + s]) continue;
      tot += (size_t)pi[i].ncp; o = (int64_t)tot;
      b64_put(&b, &o, 8);
    }
  arr_end(f, &b);
  arr_begin(f, &b, "UInt8", "types", 1, (uint64_t)nc);
  for (i = 0; i < npatch; i++)
    for (s = 0; s < pi[i].nspan; s++) {
      uint8_t t = patches[i].dim == 2 ? 77 : 79; /* VTK_BEZIER_QUADRILATERAL, VTK_BEZIER_HEXAHEDRON */
      if (!keep || keep[pi[i].first + s]) b64_put(&b, &t, 1);
    }
  arr_end(f, &b);
  fprintf(f, "</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n");
out:
  free(pi);
  return hv__wclose(&w, rc, err, errlen);
}
