/* Reader of Medit / Gamma Mesh Format files: ASCII .mesh and binary .meshb,
 * versions 1 to 4, both endiannesses.  Hand-written: libMeshb (INRIA's
 * library for the format) is not packaged by Debian.
 *
 * Where the facts come from:
 *  - keyword codes, names and per-line layouts: libMeshb's keyword table
 *    GmfKwdFmt (sources/libmeshb7.c, github.com/LoicMarechal/libMeshb; the
 *    codes are the table's indices, checked against libmeshb7_mod.f90 up to
 *    81); the binary layout from the same file (GmfOpenMesh, ScaKwdTab,
 *    ScaKwdHdr, ExpFmt, GetPos): int32 code 1 (its byte order is the file's),
 *    int32 version, then per keyword int32 code, the next keyword's position
 *    (int32 for versions 1-2, int64 from 3), the line count if the keyword
 *    has one (int32, int64 in version 4) and the lines: integers int32 (int64
 *    in version 4), reals float32 in version 1 and float64 otherwise (a
 *    FloatingPointPrecision keyword of 32 or 64 overrides that); Dimension's
 *    value is an int32 in every version; ASCII files are whitespace-separated
 *    tokens, '#' to the end of the line a comment.
 *  - node orders: libMeshb fixes none (its documentation: as many orders as
 *    programmers); a file may say its own with the ...Ordering keywords
 *    (libMeshb7.tex: per node, its Bezier indices: barycentric (i, j, k) for
 *    triangles, (i, j, k, l) for tetrahedra, (i, j) for quadrilaterals,
 *    (i, j, k) for hexahedra, (i, j, k) barycentric and the layer l for
 *    prisms), which are matched to Gmsh's nodes by their lattice point
 *    (index i of vertex v = p times v's barycentric coordinate; for boxes
 *    i, j, k = p xi, p eta, p zeta; prism layer l = p zeta).  Without one,
 *    the order Gmsh's own Medit reader and writer use (GModelIO_MESH.cpp,
 *    MElement::writeMESH): Gmsh's order, but the P2 tetrahedron's nodes 8
 *    and 9 swapped (edges 01 12 20 03 13 23) and the P2 prism in Gmsh's
 *    meditPrism18 order (corners, bottom edges 01 12 20, top edges 34 45 53,
 *    vertical edges 03 14 25, faces 0143 1254 0253).  QuadrilateralsQ3/Q4,
 *    HexahedraQ2/Q3/Q4 and PrismsP3/P4 have no such default: read only with
 *    their Ordering, otherwise kept and skipped (gmsh_type -(HV_MEDIT_TYPE0 +
 *    code)), as are P2-P4 pyramids (libMeshb's three Bezier indices of a
 *    pyramid node are not pinned down: hovalid would have to guess).
 *
 * Reals of version 1 are float32 in ASCII files too (libMeshb reads them with
 * "%f"): they are rounded to float as it does.
 *
 * Elements: every element keyword in file order, the elements of each in
 * their order; the tag is the 1-based position among all of them (edges and
 * the lower-dimensional ones included).  References (the last integer of a
 * line) are read and ignored.  BezierBasis 1 makes every element's nodes
 * Bezier control points (HV_BEZIER).
 *
 * Hostile input: counts must fit in the bytes left (ASCII: 2 bytes per
 * number; binary: the line size) before anything is allocated; node indices
 * are checked against the vertex count (Vertices must come before the
 * elements, as libMeshb and Gmsh write them); nan and inf coordinates are
 * values (their elements undecided, non-finite), a decimal beyond the range
 * an error; binary next-keyword positions must go forward and stay in the
 * file (no loop); a file must end with End (both kinds: a cut file is an
 * error, not a smaller mesh).  ASCII keywords of libMeshb's table that hovalid does not
 * read are skipped by their layout (line count times numbers per line), those
 * with strings or solution headers, and names not in the table, by skipping
 * numbers up to the next name, as libMeshb's own scan does. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <stdarg.h>
#include <stdint.h>
#include <math.h>
#include "internal.h"

/* ---- libMeshb's keyword table (code = index): name, has a line count,
 * layout ('i' integer, 'r' real, 'd' dimension times the next letter, 'c'
 * string, 's'/'h' solution fields, 'n' nothing in ASCII) ------------------ */
typedef struct { const char *name; char count; const char *fmt; } kw_t;
static const kw_t kwtab[] = {
  {"Reserved", 0, ""}, {"MeshVersionFormatted", 0, "i"}, {"Reserved", 0, ""}, {"Dimension", 0, "i"},
  {"Vertices", 1, "dri"}, {"Edges", 1, "iii"}, {"Triangles", 1, "iiii"}, {"Quadrilaterals", 1, "iiiii"},
  {"Tetrahedra", 1, "iiiii"}, {"Prisms", 1, "iiiiiii"}, {"Hexahedra", 1, "iiiiiiiii"}, {"Reserved", 0, ""},
  {"Reserved", 0, ""}, {"Corners", 1, "i"}, {"Ridges", 1, "i"}, {"RequiredVertices", 1, "i"},
  {"RequiredEdges", 1, "i"}, {"RequiredTriangles", 1, "i"}, {"RequiredQuadrilaterals", 1, "i"},
  {"TangentAtEdgeVertices", 1, "iii"}, {"NormalAtVertices", 1, "ii"}, {"NormalAtTriangleVertices", 1, "iii"},
  {"NormalAtQuadrilateralVertices", 1, "iiii"}, {"AngleOfCornerBound", 0, "r"}, {"TrianglesP2", 1, "#7"},
  {"EdgesP2", 1, "#4"}, {"SolAtPyramids", 1, "sr"}, {"QuadrilateralsQ2", 1, "#10"}, {"ISolAtPyramids", 1, "iiiii"},
  {"SubDomainFromGeom", 1, "iii"}, {"TetrahedraP2", 1, "#11"}, {"Fault_NearTri", 1, "i"}, {"Fault_Inter", 1, "i"},
  {"HexahedraQ2", 1, "#28"}, {"ExtraVerticesAtEdges", 1, "in"}, {"ExtraVerticesAtTriangles", 1, "in"},
  {"ExtraVerticesAtQuadrilaterals", 1, "in"}, {"ExtraVerticesAtTetrahedra", 1, "in"},
  {"ExtraVerticesAtPrisms", 1, "in"}, {"ExtraVerticesAtHexahedra", 1, "in"},
  {"VerticesOnGeometricVertices", 1, "ii"}, {"VerticesOnGeometricEdges", 1, "iirr"},
  {"VerticesOnGeometricTriangles", 1, "iirrr"}, {"VerticesOnGeometricQuadrilaterals", 1, "iirrr"},
  {"EdgesOnGeometricEdges", 1, "ii"}, {"Fault_FreeEdge", 1, "i"}, {"Polyhedra", 1, "#33"}, {"Polygons", 0, "#9"},
  {"Fault_Overlap", 1, "i"}, {"Pyramids", 1, "iiiiii"}, {"BoundingBox", 0, "drdr"}, {"Reserved", 0, ""},
  {"PrivateTable", 1, "i"}, {"Fault_BadShape", 1, "i"}, {"End", 0, ""},
  {"TrianglesOnGeometricTriangles", 1, "ii"}, {"TrianglesOnGeometricQuadrilaterals", 1, "ii"},
  {"QuadrilateralsOnGeometricTriangles", 1, "ii"}, {"QuadrilateralsOnGeometricQuadrilaterals", 1, "ii"},
  {"Tangents", 1, "dr"}, {"Normals", 1, "dr"}, {"TangentAtVertices", 1, "ii"}, {"SolAtVertices", 1, "sr"},
  {"SolAtEdges", 1, "sr"}, {"SolAtTriangles", 1, "sr"}, {"SolAtQuadrilaterals", 1, "sr"},
  {"SolAtTetrahedra", 1, "sr"}, {"SolAtPrisms", 1, "sr"}, {"SolAtHexahedra", 1, "sr"},
  {"DSolAtVertices", 1, "sr"}, {"ISolAtVertices", 1, "i"}, {"ISolAtEdges", 1, "ii"},
  {"ISolAtTriangles", 1, "iii"}, {"ISolAtQuadrilaterals", 1, "iiii"}, {"ISolAtTetrahedra", 1, "iiii"},
  {"ISolAtPrisms", 1, "iiiiii"}, {"ISolAtHexahedra", 1, "iiiiiiii"}, {"Iterations", 0, "i"}, {"Time", 0, "r"},
  {"Fault_SmallTri", 1, "i"}, {"CoarseHexahedra", 1, "i"}, {"Comments", 1, "c"}, {"PeriodicVertices", 1, "ii"},
  {"PeriodicEdges", 1, "ii"}, {"PeriodicTriangles", 1, "ii"}, {"PeriodicQuadrilaterals", 1, "ii"},
  {"PrismsP2", 1, "#19"}, {"PyramidsP2", 1, "#15"}, {"QuadrilateralsQ3", 1, "#17"}, {"QuadrilateralsQ4", 1, "#26"},
  {"TrianglesP3", 1, "#11"}, {"TrianglesP4", 1, "#16"}, {"EdgesP3", 1, "#5"}, {"EdgesP4", 1, "#6"},
  {"IRefGroups", 1, "ciii"}, {"DRefGroups", 1, "iii"}, {"TetrahedraP3", 1, "#21"}, {"TetrahedraP4", 1, "#36"},
  {"HexahedraQ3", 1, "#65"}, {"HexahedraQ4", 1, "#126"}, {"PyramidsP3", 1, "#31"}, {"PyramidsP4", 1, "#56"},
  {"PrismsP3", 1, "#41"}, {"PrismsP4", 1, "#76"},
  {"HOSolAtEdgesP1", 1, "hr"}, {"HOSolAtEdgesP2", 1, "hr"}, {"HOSolAtEdgesP3", 1, "hr"},
  {"HOSolAtTrianglesP1", 1, "hr"}, {"HOSolAtTrianglesP2", 1, "hr"}, {"HOSolAtTrianglesP3", 1, "hr"},
  {"HOSolAtQuadrilateralsQ1", 1, "hr"}, {"HOSolAtQuadrilateralsQ2", 1, "hr"}, {"HOSolAtQuadrilateralsQ3", 1, "hr"},
  {"HOSolAtTetrahedraP1", 1, "hr"}, {"HOSolAtTetrahedraP2", 1, "hr"}, {"HOSolAtTetrahedraP3", 1, "hr"},
  {"HOSolAtPyramidsP1", 1, "hr"}, {"HOSolAtPyramidsP2", 1, "hr"}, {"HOSolAtPyramidsP3", 1, "hr"},
  {"HOSolAtPrismsP1", 1, "hr"}, {"HOSolAtPrismsP2", 1, "hr"}, {"HOSolAtPrismsP3", 1, "hr"},
  {"HOSolAtHexahedraQ1", 1, "hr"}, {"HOSolAtHexahedraQ2", 1, "hr"}, {"HOSolAtHexahedraQ3", 1, "hr"},
  {"BezierBasis", 0, "i"}, {"ByteFlow", 1, "i"},
  {"EdgesP2Ordering", 1, "i"}, {"EdgesP3Ordering", 1, "i"}, {"TrianglesP2Ordering", 1, "iii"},
  {"TrianglesP3Ordering", 1, "iii"}, {"QuadrilateralsQ2Ordering", 1, "ii"}, {"QuadrilateralsQ3Ordering", 1, "ii"},
  {"TetrahedraP2Ordering", 1, "iiii"}, {"TetrahedraP3Ordering", 1, "iiii"}, {"PyramidsP2Ordering", 1, "iii"},
  {"PyramidsP3Ordering", 1, "iii"}, {"PrismsP2Ordering", 1, "iiii"}, {"PrismsP3Ordering", 1, "iiii"},
  {"HexahedraQ2Ordering", 1, "iii"}, {"HexahedraQ3Ordering", 1, "iii"}, {"EdgesP1Ordering", 1, "i"},
  {"EdgesP4Ordering", 1, "i"}, {"TrianglesP1Ordering", 1, "iii"}, {"TrianglesP4Ordering", 1, "iii"},
  {"QuadrilateralsQ1Ordering", 1, "ii"}, {"QuadrilateralsQ4Ordering", 1, "ii"},
  {"TetrahedraP1Ordering", 1, "iiii"}, {"TetrahedraP4Ordering", 1, "iiii"}, {"PyramidsP1Ordering", 1, "iii"},
  {"PyramidsP4Ordering", 1, "iii"}, {"PrismsP1Ordering", 1, "iiii"}, {"PrismsP4Ordering", 1, "iiii"},
  {"HexahedraQ1Ordering", 1, "iii"}, {"HexahedraQ4Ordering", 1, "iii"},
  {"HOSolAtEdgesP4", 1, "hr"}, {"HOSolAtTrianglesP4", 1, "hr"}, {"HOSolAtQuadrilateralsQ4", 1, "hr"},
  {"HOSolAtTetrahedraP4", 1, "hr"}, {"HOSolAtPyramidsP4", 1, "hr"}, {"HOSolAtPrismsP4", 1, "hr"},
  {"HOSolAtHexahedraQ4", 1, "hr"}, {"FloatingPointPrecision", 0, "i"},
  {"HOSolAtEdgesP1NodesPositions", 1, "rr"}, {"HOSolAtEdgesP2NodesPositions", 1, "rr"},
  {"HOSolAtEdgesP3NodesPositions", 1, "rr"}, {"HOSolAtEdgesP4NodesPositions", 1, "rr"},
  {"HOSolAtTrianglesP1NodesPositions", 1, "rrr"}, {"HOSolAtTrianglesP2NodesPositions", 1, "rrr"},
  {"HOSolAtTrianglesP3NodesPositions", 1, "rrr"}, {"HOSolAtTrianglesP4NodesPositions", 1, "rrr"},
  {"HOSolAtQuadrilateralsQ1NodesPositions", 1, "rr"}, {"HOSolAtQuadrilateralsQ2NodesPositions", 1, "rr"},
  {"HOSolAtQuadrilateralsQ3NodesPositions", 1, "rr"}, {"HOSolAtQuadrilateralsQ4NodesPositions", 1, "rr"},
  {"HOSolAtTetrahedraP1NodesPositions", 1, "rrrr"}, {"HOSolAtTetrahedraP2NodesPositions", 1, "rrrr"},
  {"HOSolAtTetrahedraP3NodesPositions", 1, "rrrr"}, {"HOSolAtTetrahedraP4NodesPositions", 1, "rrrr"},
  {"HOSolAtPyramidsP1NodesPositions", 1, "rrr"}, {"HOSolAtPyramidsP2NodesPositions", 1, "rrr"},
  {"HOSolAtPyramidsP3NodesPositions", 1, "rrr"}, {"HOSolAtPyramidsP4NodesPositions", 1, "rrr"},
  {"HOSolAtPrismsP1NodesPositions", 1, "rrrr"}, {"HOSolAtPrismsP2NodesPositions", 1, "rrrr"},
  {"HOSolAtPrismsP3NodesPositions", 1, "rrrr"}, {"HOSolAtPrismsP4NodesPositions", 1, "rrrr"},
  {"HOSolAtHexahedraQ1NodesPositions", 1, "rrr"}, {"HOSolAtHexahedraQ2NodesPositions", 1, "rrr"},
  {"HOSolAtHexahedraQ3NodesPositions", 1, "rrr"}, {"HOSolAtHexahedraQ4NodesPositions", 1, "rrr"},
  {"EdgesReferenceElement", 0, "rr"}, {"TriangleReferenceElement", 0, "#6r"},
  {"QuadrilateralReferenceElement", 0, "#8r"}, {"TetrahedronReferenceElement", 0, "#12r"},
  {"PyramidReferenceElement", 0, "#15r"}, {"PrismReferenceElement", 0, "#18r"},
  {"HexahedronReferenceElement", 0, "#24r"}};
#define NKW ((int)(sizeof kwtab / sizeof *kwtab))
enum { K_VERSION = 1, K_DIMENSION = 3, K_VERTICES = 4, K_END = 54, K_BEZIER = 125, K_FLOATPREC = 162 };

/* ---- element keywords ------------------------------------------------------- */
#define EDGE 0
/* Gmsh's meditPrism18 (GModelIO_MESH.cpp): Medit PrismsP2 node j is Gmsh node pri18[j] */
static const unsigned char pri18[18] = {0, 1, 2, 3, 4, 5, 6, 9, 7, 12, 14, 13, 8, 10, 11, 15, 17, 16};
static const unsigned char tet10[10] = {0, 1, 2, 3, 4, 5, 6, 7, 9, 8};
typedef struct {
  int code;      /* keyword code */
  int shape;     /* hv_shape, EDGE for edges */
  int nn;        /* nodes per element */
  int gmsh;      /* Gmsh type, 0: none hovalid certifies */
  int ordcode;   /* its ...Ordering keyword, 0: none read */
  int dflt;      /* 1: a default order is known (perm, or Gmsh's when NULL) */
  const unsigned char *perm;
} kind_t;
static const kind_t kinds[] = {
  {5, EDGE, 2, 1, 0, 1, NULL}, {25, EDGE, 3, 8, 0, 1, NULL}, {92, EDGE, 4, 26, 0, 1, NULL},
  {93, EDGE, 5, 27, 0, 1, NULL},
  {6, HV_TRI, 3, 2, 143, 1, NULL}, {24, HV_TRI, 6, 9, 129, 1, NULL}, {90, HV_TRI, 10, 21, 130, 1, NULL},
  {91, HV_TRI, 15, 23, 144, 1, NULL},
  {7, HV_QUAD, 4, 3, 145, 1, NULL}, {27, HV_QUAD, 9, 10, 131, 1, NULL}, {88, HV_QUAD, 16, 36, 132, 0, NULL},
  {89, HV_QUAD, 25, 37, 146, 0, NULL},
  {8, HV_TET, 4, 4, 147, 1, NULL}, {30, HV_TET, 10, 11, 133, 1, tet10}, {96, HV_TET, 20, 29, 134, 1, NULL},
  {97, HV_TET, 35, 30, 148, 1, NULL},
  {49, HV_PYRAMID, 5, 7, 0, 1, NULL}, {87, HV_PYRAMID, 14, 0, 0, 0, NULL}, {100, HV_PYRAMID, 30, 0, 0, 0, NULL},
  {101, HV_PYRAMID, 55, 0, 0, 0, NULL},
  {9, HV_PRISM, 6, 6, 151, 1, NULL}, {86, HV_PRISM, 18, 13, 137, 1, pri18}, {102, HV_PRISM, 40, 90, 138, 0, NULL},
  {103, HV_PRISM, 75, 91, 152, 0, NULL},
  {10, HV_HEX, 8, 5, 153, 1, NULL}, {33, HV_HEX, 27, 12, 139, 0, NULL}, {98, HV_HEX, 64, 92, 140, 0, NULL},
  {99, HV_HEX, 125, 93, 154, 0, NULL}};
#define NKIND ((int)(sizeof kinds / sizeof *kinds))
#define MAXNN 125

static int kind_of(int code) {
  int k;
  for (k = 0; k < NKIND; k++) if (kinds[k].code == code) return k;
  return -1;
}
static int kind_of_ordering(int code) {
  int k;
  for (k = 0; k < NKIND; k++) if (kinds[k].ordcode && kinds[k].ordcode == code) return k;
  return -1;
}
static int shape_dim(int s) { return s == EDGE ? 1 : hv_shape_dim(s); }
/* Bezier indices per node in an Ordering keyword */
static int ncrd(int s) { return s == HV_TRI || s == HV_PYRAMID || s == HV_HEX ? 3 : s == HV_QUAD ? 2 : 4; }

const char *hv_medit_type_name(int gmsh_type) {
  int c = -gmsh_type - HV_MEDIT_TYPE0;
  if (gmsh_type > -HV_MEDIT_TYPE0 || kind_of(c) < 0) return NULL;
  return kwtab[c].name;
}

/* ---- the reader's state ----------------------------------------------------- */
typedef struct { int kind; size_t first, count; } block_t;
typedef struct {
  const char *path;
  char *buf;
  size_t len, pos;
  long line, tline;
  char *err; size_t errlen;
  int rc;
  int ver, dim, bezier;
  int bin, swap, isz, rsz, psz; /* binary: sizes of integers, reals, positions */
  size_t nv; double *xyz;
  size_t ne, ecap, nconn, ccap;
  int *type; int64_t *tag; size_t *ptr; size_t *conn;
  block_t *blk; size_t nblk, bcap;
  unsigned char sorted[NKW]; int nsorted; /* keyword codes by name (ASCII), "Reserved" left out */
  unsigned char ord[NKIND][MAXNN]; /* from the ...Ordering keywords */
  int have_ord[NKIND];
} rd_t;

static int vfail(rd_t *r, int code, long line, const char *fmt, va_list ap) {
  return hv__vfail(&r->rc, code, r->err, r->errlen, r->path, line, fmt, ap);
}
/* a format error at a line (0: none, binary files) */
static int lfail(rd_t *r, long line, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vfail(r, HV_EFORMAT, line, fmt, ap);
  va_end(ap);
  return r->rc;
}
static int nomem(rd_t *r) { if (!r->rc) r->rc = HV_ENOMEM; return r->rc; }

/* room for n more elements of nn nodes each (n already checked against the file size) */
static int grow(rd_t *r, size_t n, size_t nn) {
  size_t want, c, bytes;
  if (hv__add_ovf(r->ne, n, &want)) return nomem(r);
  /* also for a first keyword of 0 lines: its callers store ptr[ne] */
  if (want > r->ecap || !r->ptr) {
    c = r->ecap ? r->ecap : 64;
    while (c < want) c = c > SIZE_MAX / 2 ? want : 2 * c;
    void *a, *b, *p;
    if (hv__array_ovf(c + 1, sizeof(size_t), 0, &bytes)) return nomem(r);
    if (!(a = realloc(r->type, c * sizeof(int)))) return nomem(r);
    r->type = a;
    if (!(b = realloc(r->tag, c * sizeof(int64_t)))) return nomem(r);
    r->tag = b;
    if (!(p = realloc(r->ptr, bytes))) return nomem(r);
    r->ptr = p;
    r->ecap = c;
  }
  if (hv__mul_ovf(n, nn, &want) || hv__add_ovf(r->nconn, want, &want)) return nomem(r);
  if (want > r->ccap) {
    c = r->ccap ? r->ccap : 256;
    while (c < want) c = c > SIZE_MAX / 2 ? want : 2 * c;
    if (hv__array_ovf(c, sizeof(size_t), 0, &bytes)) return nomem(r);
    void *q = realloc(r->conn, bytes);
    if (!q) return nomem(r);
    r->conn = q; r->ccap = c;
  }
  if (r->nblk == r->bcap) {
    size_t nb = r->bcap ? 2 * r->bcap : 16;
    void *q = realloc(r->blk, nb * sizeof(block_t));
    if (!q) return nomem(r);
    r->blk = q; r->bcap = nb;
  }
  return 0;
}

/* the Ordering of kind k from rows[nn][ncrd] (file values), at line (0: binary) */
static int set_ordering(rd_t *r, int k, const long long *rows, long line) {
  const kind_t *K = &kinds[k];
  hv_elemtype t;
  int j, g, c, nc = ncrd(K->shape), a[3], tup[MAXNN][4], p;
  unsigned char used[MAXNN];
  const char *nm = kwtab[K->ordcode].name;
  if (hv_type_from_gmsh(K->gmsh, &t)) return lfail(r, line, "%s: no such element in hovalid", nm);
  p = t.order;
  for (g = 0; g < K->nn; g++) { /* Gmsh node g's Bezier indices */
    if (hv_type_node_lattice(&t, g, a)) return lfail(r, line, "%s: no lattice", nm);
    if (K->shape == HV_TRI) { tup[g][0] = p - a[0] - a[1]; tup[g][1] = a[0]; tup[g][2] = a[1]; }
    else if (K->shape == HV_TET) { tup[g][0] = p - a[0] - a[1] - a[2]; tup[g][1] = a[0]; tup[g][2] = a[1]; tup[g][3] = a[2]; }
    else if (K->shape == HV_PRISM) { tup[g][0] = p - a[0] - a[1]; tup[g][1] = a[0]; tup[g][2] = a[1]; tup[g][3] = a[2]; }
    else for (c = 0; c < 3; c++) tup[g][c] = a[c];
  }
  memset(used, 0, sizeof used);
  for (j = 0; j < K->nn; j++) {
    const long long *v = rows + (size_t)j * nc;
    for (g = 0; g < K->nn; g++) {
      for (c = 0; c < nc && v[c] == tup[g][c]; c++) {}
      if (c == nc) break;
    }
    if (g == K->nn)
      return lfail(r, line, "%s: row %d (%lld %lld%s%s) is not the Bezier index of a node of %s", nm, j + 1, v[0], v[1],
                   nc > 2 ? " ..." : "", "", kwtab[K->code].name);
    if (used[g]) return lfail(r, line, "%s: row %d repeats the Bezier index of row %d", nm, j + 1, used[g]);
    used[g] = (unsigned char)(j + 1);
    r->ord[k][j] = (unsigned char)g;
  }
  r->have_ord[k] = 1;
  return 0;
}

/* ---- ASCII ------------------------------------------------------------------ */
static int issep(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == 0 || c == '\f' || c == '\v'; }

/* next token (t, n); 0 at the end of the file.  '#' starts a comment. */
static int next(rd_t *r, const char **t, size_t *n) {
  size_t p = r->pos;
  while (p < r->len) {
    char c = r->buf[p];
    if (c == '#') { while (p < r->len && r->buf[p] != '\n') p++; continue; }
    if (!issep(c)) break;
    if (c == '\n') r->line++;
    p++;
  }
  r->tline = r->line;
  r->pos = p;
  if (p >= r->len) { *t = r->buf + r->len; *n = 0; return 0; }
  while (r->pos < r->len && !issep(r->buf[r->pos])) r->pos++;
  *t = r->buf + p; *n = r->pos - p;
  return 1;
}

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

#define SHOW(t, n) (int)((n) < 40 ? (n) : 40), (t)
/* an integer in [lo, hi] */
static int geti(rd_t *r, long long *v, long long lo, long long hi, const char *what) {
  const char *t; size_t n;
  if (!next(r, &t, &n)) return lfail(r, r->tline, "unexpected end of file: expected %s", what);
  if (!parse_ll(t, n, v)) {
    size_t i = t[0] == '-' || t[0] == '+';
    while (i < n && t[i] >= '0' && t[i] <= '9') i++;
    if (i == n && n > 1) return lfail(r, r->tline, "%s %.*s is out of range (%lld..%lld)", what, SHOW(t, n), lo, hi);
    return lfail(r, r->tline, "expected %s (an integer), found '%.*s'", what, SHOW(t, n));
  }
  if (*v < lo || *v > hi) return lfail(r, r->tline, "%s %lld is out of range (%lld..%lld)", what, *v, lo, hi);
  return 0;
}
static int getd(rd_t *r, double *v, const char *what, size_t k) {
  const char *t; size_t n;
  if (!next(r, &t, &n)) return lfail(r, r->tline, "unexpected end of file: expected %s", what);
  if (!hv__parse_double(t, n, v)) return lfail(r, r->tline, "expected %s (a number), found '%.*s'", what, SHOW(t, n));
  if (r->ver == 1 && n < 64) { /* version 1 holds float32 reals: libMeshb reads them with "%f" */
    char tb[64];
    memcpy(tb, t, n); tb[n] = 0;
    *v = strtof(tb, NULL);
  }
  /* the words nan and inf are values, as in the other readers (their elements
   * are undecided, non-finite); a decimal beyond the range is an error */
  if (!isfinite(*v)) {
    size_t i = (n && (t[0] == '-' || t[0] == '+')) ? 1 : 0;
    if (!(i < n && ((t[i] | 0x20) == 'n' || (t[i] | 0x20) == 'i')))
      return lfail(r, r->tline, "vertex %zu: coordinate '%.*s' is beyond the range of a %s", k, SHOW(t, n),
                   r->ver == 1 ? "float (version 1)" : "double");
  }
  return 0;
}
/* a line count of a keyword: numbers per line, 2 bytes each at least */
static int getcount(rd_t *r, long long *c, size_t per, const char *kw) {
  size_t need;
  if (geti(r, c, 0, INT64_MAX, "a count")) return r->rc;
  if (hv__mul_ovf((size_t)*c, per, &need) || hv__mul_ovf(need, 2, &need) || need > r->len - r->pos)
    return lfail(r, r->tline, "%s: %lld lines claimed, but the %zu bytes left in the file cannot hold them", kw, *c,
                 r->len - r->pos);
  return 0;
}

static int isname(const char *t) { return (t[0] >= 'A' && t[0] <= 'Z') || (t[0] >= 'a' && t[0] <= 'z'); }
/* names by (length, bytes), for a binary search: a file of short words costs
 * a few comparisons per word, not one per keyword of the table */
static int kwcmp(const char *a, size_t na, const char *b, size_t nb) {
  if (na != nb) return na < nb ? -1 : 1;
  return memcmp(a, b, na);
}
static int bysize(const void *x, const void *y) {
  const char *a = kwtab[*(const unsigned char *)x].name, *b = kwtab[*(const unsigned char *)y].name;
  return kwcmp(a, strlen(a), b, strlen(b));
}
static int lookup(const rd_t *r, const char *t, size_t n) {
  int lo = 0, hi = r->nsorted - 1;
  while (lo <= hi) {
    int mid = (lo + hi) / 2, k = r->sorted[mid], c = kwcmp(kwtab[k].name, strlen(kwtab[k].name), t, n);
    if (!c) return k;
    if (c < 0) lo = mid + 1; else hi = mid - 1;
  }
  return -1;
}

/* numbers per line of a plain layout (i, r, d, #n), -1 for the others */
static long layout_size(const char *f, int dim) {
  long s = 0;
  if (f[0] == '#') return strtol(f + 1, NULL, 10);
  for (; *f; f++) {
    if (*f == 'i' || *f == 'r') s++;
    else if (*f == 'd') { s += dim; f++; }
    else return -1;
  }
  return s;
}

/* the data of a keyword hovalid does not read */
static int skip_kw(rd_t *r, int code) {
  const kw_t *K = &kwtab[code];
  long per = layout_size(K->fmt, r->dim);
  long long c = 1, i;
  const char *t; size_t n;
  if (per < 0) { /* strings, solutions: up to the next name, as libMeshb's scan */
    size_t save; long sl;
    while (1) {
      save = r->pos; sl = r->line;
      if (!next(r, &t, &n)) return 0;
      if (isname(t)) { r->pos = save; r->line = sl; return 0; }
    }
  }
  if (K->count && getcount(r, &c, (size_t)per, K->name)) return r->rc;
  for (i = 0; i < c * per; i++) {
    if (!next(r, &t, &n)) return lfail(r, r->tline, "unexpected end of file in %s", K->name);
    if (isname(t)) return lfail(r, r->tline, "%s: expected a number, found '%.*s' (fewer lines than its count)", K->name, SHOW(t, n));
  }
  return 0;
}

static int a_vertices(rd_t *r) {
  long long c, ref;
  size_t i, bytes;
  int d;
  if (!r->dim) return lfail(r, r->tline, "Vertices before Dimension");
  if (r->xyz) return lfail(r, r->tline, "a second Vertices keyword");
  if (getcount(r, &c, (size_t)r->dim + 1, "Vertices")) return r->rc;
  if (hv__array_ovf((size_t)c ? (size_t)c : 1, 3 * sizeof(double), 0, &bytes) || !(r->xyz = calloc(1, bytes))) return nomem(r);
  r->nv = (size_t)c;
  for (i = 0; i < r->nv; i++) {
    for (d = 0; d < r->dim; d++) if (getd(r, &r->xyz[3 * i + d], "a coordinate", i + 1)) return r->rc;
    if (geti(r, &ref, INT64_MIN + 1, INT64_MAX, "a vertex reference")) return r->rc;
  }
  return 0;
}

/* element kind k: count, then lines of nn indices and a reference */
static int a_elements(rd_t *r, int k) {
  const kind_t *K = &kinds[k];
  long long c, v, ref;
  size_t i;
  int j;
  if (!r->xyz) return lfail(r, r->tline, "%s before Vertices (hovalid reads files that give the vertices first)", kwtab[K->code].name);
  if (getcount(r, &c, (size_t)K->nn + 1, kwtab[K->code].name) || grow(r, (size_t)c, (size_t)K->nn)) return r->rc;
  r->blk[r->nblk].kind = k; r->blk[r->nblk].first = r->ne; r->blk[r->nblk].count = (size_t)c; r->nblk++;
  for (i = 0; i < (size_t)c; i++) {
    r->ptr[r->ne] = r->nconn;
    for (j = 0; j < K->nn; j++) {
      const char *t; size_t n;
      if (!next(r, &t, &n)) return lfail(r, r->tline, "unexpected end of file in %s", kwtab[K->code].name);
      if (!parse_ll(t, n, &v)) return lfail(r, r->tline, "%s %zu: expected a vertex index, found '%.*s'", kwtab[K->code].name, i + 1, SHOW(t, n));
      if (v < 1 || (unsigned long long)v > r->nv)
        return lfail(r, r->tline, "%s %zu: vertex index %lld is out of range (1..%zu)", kwtab[K->code].name, i + 1, v, r->nv);
      r->conn[r->nconn++] = (size_t)(v - 1);
    }
    if (geti(r, &ref, INT64_MIN + 1, INT64_MAX, "an element reference")) return r->rc;
    r->type[r->ne] = K->gmsh ? K->gmsh : -(HV_MEDIT_TYPE0 + K->code);
    r->tag[r->ne] = (int64_t)r->ne + 1;
    r->ne++;
  }
  r->ptr[r->ne] = r->nconn;
  return 0;
}

static int a_ordering(rd_t *r, int k) {
  const kind_t *K = &kinds[k];
  long long c, rows[MAXNN * 4];
  int j, nc = ncrd(K->shape);
  long line;
  if (getcount(r, &c, (size_t)nc, kwtab[K->ordcode].name)) return r->rc;
  line = r->tline;
  if (c != K->nn) return lfail(r, line, "%s: %lld rows, but %s has %d nodes", kwtab[K->ordcode].name, c, kwtab[K->code].name, K->nn);
  for (j = 0; j < nc * K->nn; j++) if (geti(r, &rows[j], -1000, 1000, "a Bezier index")) return r->rc;
  return set_ordering(r, k, rows, line);
}

static int read_ascii(rd_t *r) {
  const char *t; size_t n;
  long long v;
  int code, k, last = 0;
  r->line = 1;
  for (k = 1; k < NKW; k++) if (strcmp(kwtab[k].name, "Reserved")) r->sorted[r->nsorted++] = (unsigned char)k;
  qsort(r->sorted, (size_t)r->nsorted, 1, bysize);
  if (!next(r, &t, &n) || n != 20 || memcmp(t, "MeshVersionFormatted", 20)) return lfail(r, r->tline, "expected MeshVersionFormatted");
  if (geti(r, &v, INT64_MIN + 1, INT64_MAX, "the version")) return r->rc;
  if (v < 1 || v > 4) return lfail(r, r->tline, "unknown Medit version %lld (hovalid reads 1 to 4)", v);
  r->ver = (int)v;
  while (next(r, &t, &n)) {
    if (!isname(t)) {
      if (last > 0) /* e.g. Gmsh 4.15 writes 9-node quadrilaterals as "Quadrilaterals" */
        return lfail(r, r->tline, "expected a keyword after %s, found '%.*s' (more lines than its count, or more numbers per line than its %ld?)",
                     kwtab[last].name, SHOW(t, n), layout_size(kwtab[last].fmt, r->dim));
      return lfail(r, r->tline, "expected a keyword, found '%.*s'", SHOW(t, n));
    }
    code = lookup(r, t, n);
    if (code < 0) { /* not in libMeshb's table: its numbers up to the next name */
      size_t save; long sl;
      while (1) {
        save = r->pos; sl = r->line;
        if (!next(r, &t, &n)) break;
        if (isname(t)) { r->pos = save; r->line = sl; break; }
      }
      continue;
    }
    if (code == K_END) return 0;
    last = layout_size(kwtab[code].fmt, 3) > 0 ? code : 0;
    if (code == K_DIMENSION) {
      if (r->dim) return lfail(r, r->tline, "a second Dimension keyword");
      if (geti(r, &v, INT64_MIN + 1, INT64_MAX, "the dimension")) return r->rc;
      if (v != 2 && v != 3) return lfail(r, r->tline, "Dimension must be 2 or 3, found %lld", v);
      r->dim = (int)v;
    } else if (code == K_VERTICES) { if (a_vertices(r)) return r->rc; }
    else if (code == K_BEZIER) {
      if (geti(r, &v, INT64_MIN + 1, INT64_MAX, "the BezierBasis flag")) return r->rc;
      r->bezier = v == 1;
    } else if ((k = kind_of(code)) >= 0) { if (a_elements(r, k)) return r->rc; }
    else if ((k = kind_of_ordering(code)) >= 0 && kinds[k].gmsh) { if (a_ordering(r, k)) return r->rc; }
    else if (code == K_VERSION) return lfail(r, r->tline, "a second MeshVersionFormatted");
    else if (skip_kw(r, code)) return r->rc;
  }
  /* libMeshb and Gmsh end every file with End: without it, the file was cut */
  return lfail(r, r->line, "unexpected end of file: no End keyword (a truncated file?)");
}

/* ---- binary ----------------------------------------------------------------- */
static uint64_t get_u(const rd_t *r, size_t p, int sz) {
  uint64_t v = 0;
  int i;
  for (i = 0; i < sz; i++) {
    unsigned char b = (unsigned char)r->buf[p + (r->swap ? (size_t)i : (size_t)(sz - 1 - i))];
    v = v << 8 | b;
  }
  return v;
}
static int64_t get_i(const rd_t *r, size_t p, int sz) {
  uint64_t u = get_u(r, p, sz);
  if (sz == 4) return (int32_t)(uint32_t)u;
  return (int64_t)u;
}
static double get_r(const rd_t *r, size_t p, int sz) {
  uint64_t u = get_u(r, p, sz);
  if (sz == 4) { uint32_t w = (uint32_t)u; float f; memcpy(&f, &w, 4); return f; }
  { double d; memcpy(&d, &u, 8); return d; }
}

/* one keyword's frame: at p the code; *data where its header ends, *lim the
 * end of its bytes (next keyword or end of file), *nextp the next keyword
 * (0: none) */
static int frame(rd_t *r, size_t p, int *code, size_t *data, size_t *lim, size_t *nextp) {
  int64_t nx;
  if (r->len - p < (size_t)(4 + r->psz)) return lfail(r, 0, "keyword at byte %zu: truncated (the file ends inside its header)", p);
  *code = (int)get_i(r, p, 4);
  nx = get_i(r, p + 4, r->psz);
  *data = p + 4 + (size_t)r->psz;
  if (nx < 0 || (nx > 0 && (uint64_t)nx <= p))
    return lfail(r, 0, "keyword at byte %zu: next keyword at byte %lld goes backwards (positions must increase)", p, (long long)nx);
  if (nx > 0 && (uint64_t)nx > r->len)
    return lfail(r, 0, "keyword at byte %zu: next keyword at byte %lld is past the end of the file (%zu bytes)", p, (long long)nx, r->len);
  if (nx > 0 && (size_t)nx < *data)
    return lfail(r, 0, "keyword at byte %zu: next keyword at byte %lld is inside this keyword's header", p, (long long)nx);
  *nextp = (size_t)nx;
  *lim = nx > 0 ? (size_t)nx : r->len;
  return 0;
}

static const char *kwname(int code) { return code > 0 && code < NKW ? kwtab[code].name : "an unknown keyword"; }

/* a line count at q, lines of `lb` bytes that must fit before lim */
static int b_count(rd_t *r, int code, size_t p, size_t *q, size_t lim, size_t lb, size_t *c) {
  int64_t v;
  size_t need;
  int csz = r->ver == 4 ? 8 : 4;
  if (lim - *q < (size_t)csz) return lfail(r, 0, "%s at byte %zu: truncated (no line count)", kwname(code), p);
  v = get_i(r, *q, csz);
  *q += (size_t)csz;
  if (v < 0) return lfail(r, 0, "%s at byte %zu: negative count %lld", kwname(code), p, (long long)v);
  if (hv__mul_ovf((size_t)v, lb, &need) || need > lim - *q)
    return lfail(r, 0, "%s at byte %zu: %lld lines claimed, but the %zu bytes of the keyword cannot hold them", kwname(code), p,
                 (long long)v, lim - *q);
  *c = (size_t)v;
  return 0;
}

static int b_keyword(rd_t *r, int code, size_t p, size_t q, size_t lim) {
  size_t c, i, lb;
  int j, k;
  if (code == K_VERTICES) {
    if (r->xyz) return lfail(r, 0, "Vertices at byte %zu: a second Vertices keyword", p);
    lb = (size_t)r->dim * (size_t)r->rsz + (size_t)r->isz;
    if (b_count(r, code, p, &q, lim, lb, &c)) return r->rc;
    size_t bytes;
    if (hv__array_ovf(c ? c : 1, 3 * sizeof(double), 0, &bytes) || !(r->xyz = calloc(1, bytes))) return nomem(r);
    r->nv = c;
    for (i = 0; i < c; i++, q += lb)
      for (j = 0; j < r->dim; j++) {
        double x = get_r(r, q + (size_t)j * (size_t)r->rsz, r->rsz);
        r->xyz[3 * i + (size_t)j] = x;
      }
    return 0;
  }
  if (code == K_BEZIER) {
    if (lim - q < (size_t)r->isz) return lfail(r, 0, "BezierBasis at byte %zu: truncated", p);
    r->bezier = get_i(r, q, r->isz) == 1;
    return 0;
  }
  if ((k = kind_of(code)) >= 0) {
    const kind_t *K = &kinds[k];
    if (!r->xyz) return lfail(r, 0, "%s at byte %zu: elements before Vertices (hovalid reads files that give the vertices first)", kwname(code), p);
    lb = ((size_t)K->nn + 1) * (size_t)r->isz;
    if (b_count(r, code, p, &q, lim, lb, &c) || grow(r, c, (size_t)K->nn)) return r->rc;
    r->blk[r->nblk].kind = k; r->blk[r->nblk].first = r->ne; r->blk[r->nblk].count = c; r->nblk++;
    for (i = 0; i < c; i++, q += lb) {
      r->ptr[r->ne] = r->nconn;
      for (j = 0; j < K->nn; j++) {
        int64_t v = get_i(r, q + (size_t)j * (size_t)r->isz, r->isz);
        if (v < 1 || (uint64_t)v > r->nv)
          return lfail(r, 0, "%s at byte %zu: element %zu: vertex index %lld is out of range (1..%zu)", kwname(code), p, i + 1,
                       (long long)v, r->nv);
        r->conn[r->nconn++] = (size_t)(v - 1);
      }
      r->type[r->ne] = K->gmsh ? K->gmsh : -(HV_MEDIT_TYPE0 + K->code);
      r->tag[r->ne] = (int64_t)r->ne + 1;
      r->ne++;
    }
    r->ptr[r->ne] = r->nconn;
    return 0;
  }
  if ((k = kind_of_ordering(code)) >= 0 && kinds[k].gmsh) {
    const kind_t *K = &kinds[k];
    long long rows[MAXNN * 4];
    int nc = ncrd(K->shape);
    lb = (size_t)nc * (size_t)r->isz;
    if (b_count(r, code, p, &q, lim, lb, &c)) return r->rc;
    if (c != (size_t)K->nn) return lfail(r, 0, "%s at byte %zu: %zu rows, but %s has %d nodes", kwname(code), p, c, kwname(K->code), K->nn);
    for (j = 0; j < nc * K->nn; j++) rows[j] = get_i(r, q + (size_t)j * (size_t)r->isz, r->isz);
    return set_ordering(r, k, rows, 0);
  }
  return 0;
}

static int read_binary(rd_t *r) {
  size_t p, q, lim, nx;
  int code, pass, d;
  if (r->len < 8) return lfail(r, 0, "truncated binary Medit file (%zu bytes)", r->len);
  r->swap = r->buf[0] == 0; /* code 1 big-endian */
  r->ver = (int)get_i(r, 4, 4);
  if (r->ver < 1 || r->ver > 4) return lfail(r, 0, "unknown Medit version %d (hovalid reads 1 to 4)", r->ver);
  r->isz = r->ver == 4 ? 8 : 4;
  r->rsz = r->ver == 1 ? 4 : 8;
  r->psz = r->ver >= 3 ? 8 : 4;
  /* pass 0: the chain of keywords (Dimension first, positions forward) and
   * FloatingPointPrecision, which sets the size of every real; pass 1: the data */
  for (pass = 0; pass < 2; pass++) {
    p = 8;
    if (frame(r, p, &code, &q, &lim, &nx)) return r->rc;
    if (code != K_DIMENSION) return lfail(r, 0, "the first keyword is %s (code %d), not Dimension", kwname(code), code);
    if (lim - q < 4) return lfail(r, 0, "Dimension at byte %zu: truncated", p);
    d = (int)get_i(r, q, 4);
    if (d != 2 && d != 3) return lfail(r, 0, "Dimension must be 2 or 3, found %d", d);
    r->dim = d;
    while (1) {
      if (!nx) return lfail(r, 0, "%s at byte %zu: the last keyword, but not End (a truncated file?)", kwname(code), p);
      p = nx;
      if (frame(r, p, &code, &q, &lim, &nx)) return r->rc;
      if (code == K_END) break;
      if (pass == 0 && code == K_FLOATPREC) {
        if (lim - q < (size_t)r->isz) return lfail(r, 0, "FloatingPointPrecision at byte %zu: truncated", p);
        int64_t f = get_i(r, q, r->isz);
        if (f == 32 || f == 64) r->rsz = (int)f / 8;
      }
      if (pass == 1 && b_keyword(r, code, p, q, lim)) return r->rc;
    }
  }
  return 0;
}

/* ---- the mesh ----------------------------------------------------------------- */
static int finish(rd_t *r, hv_mesh *m) {
  size_t b, e, i;
  size_t tmp[MAXNN];
  for (b = 0; b < r->nblk; b++) {
    int k = r->blk[b].kind;
    const kind_t *K = &kinds[k];
    const unsigned char *perm = r->have_ord[k] ? r->ord[k] : K->perm;
    int known = r->have_ord[k] || K->dflt;
    for (e = r->blk[b].first; e < r->blk[b].first + r->blk[b].count; e++) {
      size_t *c = r->conn + r->ptr[e];
      if (!K->gmsh || !known) { r->type[e] = -(HV_MEDIT_TYPE0 + K->code); continue; }
      if (!perm) continue;
      for (i = 0; i < (size_t)K->nn; i++) tmp[perm[i]] = c[i];
      memcpy(c, tmp, (size_t)K->nn * sizeof(size_t));
    }
  }
  if (!r->xyz) return lfail(r, 0, "no Vertices keyword");
  m->nnodes = r->nv; m->xyz = r->xyz; r->xyz = NULL;
  m->nelem = r->ne;
  if (!r->ptr && !(r->ptr = calloc(1, sizeof(size_t)))) return nomem(r);
  m->gmsh_type = r->type; m->tag = r->tag; m->conn_ptr = r->ptr; m->conn = r->conn;
  r->type = NULL; r->tag = NULL; r->ptr = NULL; r->conn = NULL;
  m->dim = 0;
  for (b = 0; b < r->nblk; b++) {
    int d = shape_dim(kinds[r->blk[b].kind].shape);
    if (r->blk[b].count && d > m->dim) m->dim = d;
  }
  if (r->bezier && m->nelem) {
    if (!(m->basis = calloc(m->nelem, sizeof(int)))) return nomem(r);
    for (e = 0; e < m->nelem; e++) {
      hv_elemtype t;
      /* pyramids have no Bezier form in hovalid: linear ones are the same either way */
      if (m->gmsh_type[e] > 0 && !hv_type_from_gmsh(m->gmsh_type[e], &t) && t.shape != HV_PYRAMID) m->basis[e] = HV_BEZIER;
    }
  }
  m->planar = m->dim == 2;
  for (i = 1; i < m->nnodes && m->planar; i++) if (m->xyz[3 * i + 2] != m->xyz[2]) m->planar = 0;
  return 0;
}

int hv__read_medit_buf(const char *path, char *buf, size_t len, hv_mesh *m, char *err, size_t errlen) {
  rd_t r;
  const char *b = buf;
  size_t i = 0;
  memset(&r, 0, sizeof r);
  r.path = path; r.buf = buf; r.len = len; r.err = err; r.errlen = errlen;
  if (len >= 3 && !memcmp(buf, "\xEF\xBB\xBF", 3)) i = 3;
  while (i < len && issep(b[i]) && b[i]) i++;
  if (len >= 8 && (!memcmp(buf, "\x01\0\0\0", 4) || !memcmp(buf, "\0\0\0\x01", 4))) { r.bin = 1; read_binary(&r); }
  else if (len - i >= 20 && !memcmp(b + i, "MeshVersionFormatted", 20)) read_ascii(&r);
  else return HV_EUNSUPPORTED;
  if (!r.rc) finish(&r, m);
  free(r.xyz); free(r.type); free(r.tag); free(r.ptr); free(r.conn); free(r.blk);
  if (r.rc) { hv_mesh_free(m); return r.rc; }
  return 0;
}

int hv_read_medit(const char *path, hv_mesh *m, char *err, size_t errlen) {
  return hv__read_file(path, m, err, errlen, hv__read_medit_buf, "not a Medit file (no MeshVersionFormatted, no binary code 1)");
}
