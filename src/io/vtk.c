/* Reader of VTK unstructured grids: XML .vtu (ascii, inline base64 binary or
 * appended raw/base64 DataArrays; uncompressed or vtkZLibDataCompressor) and
 * legacy .vtk (ASCII or big-endian BINARY; CELLS in the old layout or VTK
 * 5.1's OFFSETS/CONNECTIVITY).  Cells are translated to
 * the Gmsh element of the same shape and order with the permutations of
 * io/vtk_gen.c, so the rest of hovalid sees a Gmsh-ordered mesh.
 *
 * Hostile input: the XML is read in one pass over its tags (each checked:
 * quoted attributes, closed tags, matching end tags), which notes where the
 * DataArrays the mesh needs are; every count the file claims is then compared
 * with the values really present (tokens counted, base64 decoded) before
 * anything is allocated for it, so time is linear in the file size and memory
 * bounded by it.  A compressed array must declare exactly the bytes the
 * counts need, and no block more than deflate's 1032:1 from compressed bytes
 * present in the file, before its buffer is allocated.  Every error is
 * "file:line: message". */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <stdarg.h>
#include <stdint.h>
#include <math.h>
#include "internal.h"
#ifdef HV_HAVE_ZLIB
#include <zlib.h>
#endif

typedef struct {
  const char *path;
  char *buf; size_t len;
  char *err; size_t errlen;
  int rc;
} vr_t;

/* only on an error: one scan from the start */
static long line_of(const vr_t *r, const char *at) {
  long l = 1;
  const char *p;
  for (p = r->buf; p < at && p < r->buf + r->len; p++) if (*p == '\n') l++;
  return l;
}

static int vfail(vr_t *r, const char *at, const char *fmt, ...) {
  va_list ap;
  if (r->rc) return r->rc; /* line_of() only for the first error */
  va_start(ap, fmt);
  hv__vfail(&r->rc, HV_EFORMAT, r->err, r->errlen, r->path, at ? line_of(r, at) : 1L, fmt, ap);
  va_end(ap);
  return r->rc;
}

static int is_ws(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

/* [s, s + n) for a message: at most 40 bytes, anything not printable as '?' */
static const char *show(char tmp[48], const char *s, size_t n) {
  size_t i;
  if (n > 40) n = 40;
  for (i = 0; i < n; i++) tmp[i] = s[i] >= 0x20 && s[i] < 0x7f ? s[i] : '?';
  tmp[n] = 0;
  return tmp;
}

/* the first occurrence of s in [p, e), or NULL (the buffer may hold NUL bytes) */
static const char *find(const char *p, const char *e, const char *s) {
  size_t k = strlen(s);
  while ((size_t)(e - p) >= k) {
    const char *q = memchr(p, s[0], (size_t)(e - p) - k + 1);
    if (!q) return NULL;
    if (!memcmp(q, s, k)) return q;
    p = q + 1;
  }
  return NULL;
}

static void *alloc_array(size_t n, size_t size) {
  size_t b;
  if (hv__array_ovf(n + 1, size, 0, &b)) return NULL;
  return malloc(b);
}

/* ---- numbers ----------------------------------------------------------------- */

/* a whole decimal number: optional sign, then digits only, within int64 */
static int parse_i64(const char *s, size_t n, int64_t *v) {
  size_t i = 0;
  int neg = 0;
  uint64_t x = 0;
  if (i < n && (s[i] == '-' || s[i] == '+')) neg = s[i++] == '-';
  if (i == n) return 0;
  for (; i < n; i++) {
    unsigned d = (unsigned)((unsigned char)s[i] - '0');
    if (d > 9 || x > (UINT64_MAX - d) / 10) return 0;
    x = x * 10 + d;
  }
  if (x > (uint64_t)INT64_MAX + (uint64_t)neg) return 0;
  *v = !neg ? (int64_t)x : x == (uint64_t)INT64_MAX + 1 ? INT64_MIN : -(int64_t)x;
  return 1;
}

/* a count: digits only; 1, 0 (not a whole number >= 0) or -1 (beyond int64) */
static int parse_count(const char *s, size_t n, size_t *v) {
  size_t i;
  uint64_t x = 0;
  if (!n) return 0;
  for (i = 0; i < n; i++) if (s[i] < '0' || s[i] > '9') return 0;
  for (i = 0; i < n; i++) {
    unsigned d = (unsigned)(s[i] - '0');
    if (x > ((uint64_t)INT64_MAX - d) / 10 || x * 10 + d > SIZE_MAX) return -1;
    x = x * 10 + d;
  }
  *v = (size_t)x;
  return 1;
}

/* a real: 1, 0 (not a number) or -1 (digits beyond the range of a double:
 * an error, while the words nan and inf are values, as VTK writes them) */
static int parse_real(const char *s, size_t n, double *v) {
  size_t i;
  if (!hv__parse_double(s, n, v)) return 0;
  if (isinf(*v)) for (i = 0; i < n; i++) if (s[i] >= '0' && s[i] <= '9') return -1;
  return 1;
}

/* ---- cell types ---------------------------------------------------------------- */

/* How many points a cell of a VTK type has (vtkCellType.h): exactly n, at
 * least n, an order-dependent count (Lagrange and Bezier), or anything (types
 * hovalid does not know, whose count it cannot check). */
enum { NP_ANY, NP_FIX, NP_MIN, NP_CURVE, NP_TRI, NP_QUAD, NP_TET, NP_HEX, NP_WEDGE };
typedef struct { int type; const char *name; int rule, n; } vtk_cell_t;
static const vtk_cell_t vtk_cells[] = {
  {0, "VTK_EMPTY_CELL", NP_FIX, 0}, {1, "VTK_VERTEX", NP_FIX, 1}, {2, "VTK_POLY_VERTEX", NP_MIN, 1},
  {3, "VTK_LINE", NP_FIX, 2}, {4, "VTK_POLY_LINE", NP_MIN, 2}, {5, "VTK_TRIANGLE", NP_FIX, 3},
  {6, "VTK_TRIANGLE_STRIP", NP_MIN, 3}, {7, "VTK_POLYGON", NP_MIN, 3}, {8, "VTK_PIXEL", NP_FIX, 4},
  {9, "VTK_QUAD", NP_FIX, 4}, {10, "VTK_TETRA", NP_FIX, 4}, {11, "VTK_VOXEL", NP_FIX, 8},
  {12, "VTK_HEXAHEDRON", NP_FIX, 8}, {13, "VTK_WEDGE", NP_FIX, 6}, {14, "VTK_PYRAMID", NP_FIX, 5},
  {15, "VTK_PENTAGONAL_PRISM", NP_FIX, 10}, {16, "VTK_HEXAGONAL_PRISM", NP_FIX, 12},
  {21, "VTK_QUADRATIC_EDGE", NP_FIX, 3}, {22, "VTK_QUADRATIC_TRIANGLE", NP_FIX, 6},
  {23, "VTK_QUADRATIC_QUAD", NP_FIX, 8}, {24, "VTK_QUADRATIC_TETRA", NP_FIX, 10},
  {25, "VTK_QUADRATIC_HEXAHEDRON", NP_FIX, 20}, {26, "VTK_QUADRATIC_WEDGE", NP_FIX, 15},
  {27, "VTK_QUADRATIC_PYRAMID", NP_FIX, 13}, {28, "VTK_BIQUADRATIC_QUAD", NP_FIX, 9},
  {29, "VTK_TRIQUADRATIC_HEXAHEDRON", NP_FIX, 27}, {30, "VTK_QUADRATIC_LINEAR_QUAD", NP_FIX, 6},
  {31, "VTK_QUADRATIC_LINEAR_WEDGE", NP_FIX, 12}, {32, "VTK_BIQUADRATIC_QUADRATIC_WEDGE", NP_FIX, 18},
  {33, "VTK_BIQUADRATIC_QUADRATIC_HEXAHEDRON", NP_FIX, 24}, {34, "VTK_BIQUADRATIC_TRIANGLE", NP_FIX, 7},
  {35, "VTK_CUBIC_LINE", NP_FIX, 4}, {36, "VTK_QUADRATIC_POLYGON", NP_MIN, 6},
  {37, "VTK_TRIQUADRATIC_PYRAMID", NP_FIX, 19},
  {68, "VTK_LAGRANGE_CURVE", NP_CURVE, 0}, {69, "VTK_LAGRANGE_TRIANGLE", NP_TRI, 0},
  {70, "VTK_LAGRANGE_QUADRILATERAL", NP_QUAD, 0}, {71, "VTK_LAGRANGE_TETRAHEDRON", NP_TET, 0},
  {72, "VTK_LAGRANGE_HEXAHEDRON", NP_HEX, 0}, {73, "VTK_LAGRANGE_WEDGE", NP_WEDGE, 0},
  {75, "VTK_BEZIER_CURVE", NP_CURVE, 0}, {76, "VTK_BEZIER_TRIANGLE", NP_TRI, 0},
  {77, "VTK_BEZIER_QUADRILATERAL", NP_QUAD, 0}, {78, "VTK_BEZIER_TETRAHEDRON", NP_TET, 0},
  {79, "VTK_BEZIER_HEXAHEDRON", NP_HEX, 0}, {80, "VTK_BEZIER_WEDGE", NP_WEDGE, 0},
};

static const vtk_cell_t *cell_rule(int type) {
  size_t i;
  for (i = 0; i < sizeof vtk_cells / sizeof vtk_cells[0]; i++) if (vtk_cells[i].type == type) return &vtk_cells[i];
  return NULL;
}

/* Whether n points fit an order of a Lagrange/Bezier type without
 * HigherOrderDegrees: (p+1)(p+2)/2 (triangle), (p+1)^2, (p+1)(p+2)(p+3)/6,
 * (p+1)^3, (p+1)^2(p+2)/2 for p >= 1, and VTK's quadratic cells with bubble
 * points: 7-point triangles, 15-point tetrahedra and 21-point wedges. */
static int order_count_ok(int rule, size_t n) {
  size_t p;
  if (rule == NP_CURVE) return n >= 2;
  if ((rule == NP_TRI && n == 7) || (rule == NP_TET && n == 15) || (rule == NP_WEDGE && n == 21)) return 1;
  for (p = 1; p <= n; p++) { /* the counts grow at least as fast as p + 1 */
    size_t q = p + 1, c;
    switch (rule) {
    case NP_TRI: c = q * (q + 1) / 2; break;
    case NP_QUAD: c = q * q; break;
    case NP_TET: c = q * (q + 1) * (q + 2) / 6; break;
    case NP_HEX: c = q * q * q; break;
    default: c = q * q * (q + 1) / 2; break;
    }
    if (c == n) return 1;
    if (c > n) return 0;
  }
  return 0;
}

/* ---- the mesh being built --------------------------------------------------- */

static const hv__vtk_type *vtk_find(int type, int npts) {
  int i;
  for (i = 0; i < hv__vtk_ntypes; i++)
    if (hv__vtk_types[i].vtk == type && (hv__vtk_types[i].npts == npts || hv__vtk_types[i].npts == 0))
      return &hv__vtk_types[i];
  return NULL;
}

/* Where, in the file, a value of the cell arrays is (for messages): the XML
 * reader's arrays or the legacy reader's lists, found again on an error. */
enum { W_TYPE, W_CELL, W_POINT, W_HOD };
typedef struct xarr xarr_t;
static const char *xarr_value(const xarr_t *x, size_t i);
typedef struct {
  const xarr_t *types, *off, *conn, *hod;  /* XML */
  const char *lcells, *ltypes, *end;       /* legacy: the first number of the CELLS and CELL_TYPES lists */
  const char *loff, *lconn;                /* legacy, VTK 5.1 layout: the first number of OFFSETS and CONNECTIVITY */
  const char *bcells, *btypes;             /* legacy binary: the CELLS and CELL_TYPES keywords */
} where_t;

static const char *skip_tokens(const char *p, const char *e, size_t k) {
  for (;;) {
    while (p < e && is_ws(*p)) p++;
    if (!k-- || p >= e) return p;
    while (p < e && !is_ws(*p)) p++;
  }
}

/* cell c; W_POINT: its point j, number i of the connectivity */
static const char *where(const where_t *w, int what, size_t c, size_t i, size_t j) {
  if (w->bcells) return what == W_TYPE ? w->btypes : w->bcells;
  if (w->loff)
    return what == W_TYPE ? skip_tokens(w->ltypes, w->end, c) : what == W_POINT ? skip_tokens(w->lconn, w->end, i)
                                                              : skip_tokens(w->loff, w->end, c + 1);
  if (w->lcells) {
    const char *p = w->lcells;
    size_t k;
    if (what == W_TYPE) return skip_tokens(w->ltypes, w->end, c);
    for (k = 0; k < c; k++) { /* cell k: its count, then that many ids */
      int64_t n;
      const char *s = skip_tokens(p, w->end, 0), *t = s;
      while (t < w->end && !is_ws(*t)) t++;
      if (!parse_i64(s, (size_t)(t - s), &n) || n < 0) return s;
      p = skip_tokens(t, w->end, (size_t)n);
    }
    return skip_tokens(p, w->end, what == W_POINT ? j + 1 : 0);
  }
  switch (what) {
  case W_TYPE: return xarr_value(w->types, c);
  case W_CELL: return xarr_value(w->off, c);
  case W_POINT: return xarr_value(w->conn, i);
  default: return xarr_value(w->hod, 3 * c);
  }
}

/* Cells -> Gmsh elements.  conn: VTK point ids; off[c]: end of cell c in conn
 * (checked by the callers: not decreasing, from 0 to nconn); hod: NULL
 * or 3 degrees per cell.  A cell whose point count no cell of its type can
 * have is an error; a cell of a type or order hovalid does not certify is
 * kept (gmsh_type of the same Gmsh element, else -(VTK type)) and skipped. */
/* VTK 8's numbering of Lagrange/Bezier hexahedra (files of XML version < 2.1,
 * legacy < 5.1, which VTK's readers convert: vtkUpdateCellsV8toV9): VTK 9's
 * point k of a hexahedron of degrees deg is VTK 8's point v8_point(k).  The
 * edges along k at corners (1,1) and (0,1) swap their blocks of deg[2] - 1
 * points (vtkHigherOrderHexahedron::NodeNumberingMappingFromVTK8To9: for
 * degrees 2,2,2 points 18 <-> 19; 3,3,3: 28,29 <-> 30,31; 2,3,4: 26..28 <-> 29..31). */
static size_t v8_point(size_t k, const int *deg) {
  size_t a = (size_t)deg[0] - 1, b = (size_t)deg[1] - 1, c = (size_t)deg[2] - 1, o = 8 + 4 * (a + b);
  if (deg[2] < 2 || k < o + 2 * c || k >= o + 4 * c) return k;
  return k < o + 3 * c ? k + c : k - c;
}

static int build_cells(vr_t *r, hv_mesh *m, const int64_t *conn, size_t nconn, const int64_t *off,
                       const int64_t *types, size_t ncell, const int64_t *hod, int v8, const where_t *w) {
  size_t c, k;
  m->nelem = ncell;
  m->gmsh_type = alloc_array(ncell, sizeof(int));
  m->tag = alloc_array(ncell, sizeof(int64_t));
  m->conn_ptr = alloc_array(ncell, sizeof(size_t));
  m->conn = alloc_array(nconn, sizeof(size_t));
  m->basis = alloc_array(ncell, sizeof(int));
  if (!m->gmsh_type || !m->tag || !m->conn_ptr || !m->conn || !m->basis) return r->rc = HV_ENOMEM;
  m->conn_ptr[0] = 0;
  for (c = 0; c < ncell; c++) {
    size_t b = c ? (size_t)off[c - 1] : 0, e = (size_t)off[c], n = e - b;
    int64_t t = types[c];
    const vtk_cell_t *rule;
    const int64_t *d = NULL;
    int uniform = 1;
    if (t < 0 || t > 255) /* VTK stores cell types in an unsigned char */
      return vfail(r, where(w, W_TYPE, c, 0, 0), "cell %zu: cell type %lld is outside VTK's 0..255", c + 1, (long long)t);
    for (k = b; k < e; k++)
      if (conn[k] < 0 || (uint64_t)conn[k] >= m->nnodes)
        return vfail(r, where(w, W_POINT, c, k, k - b), "cell %zu refers to point %lld, the file has %zu points", c + 1,
                     (long long)conn[k], m->nnodes);
    rule = cell_rule((int)t);
    if (rule && hod && rule->rule >= NP_CURVE) { /* the degrees of a Lagrange or Bezier cell */
      int nd = rule->rule == NP_CURVE ? 1 : rule->rule <= NP_QUAD ? 2 : 3, i;
      d = hod + 3 * c;
      for (i = 0; i < nd; i++)
        if (d[i] < 1 || (uint64_t)d[i] > n)
          return vfail(r, where(w, W_HOD, c, 0, 0), "cell %zu: %s with HigherOrderDegrees %lld %lld %lld", c + 1,
                       rule->name, (long long)d[0], (long long)d[1], (long long)d[2]);
      for (i = 1; i < nd; i++) if (d[i] != d[0]) uniform = 0;
    }
    if (rule) {
      int ok;
      size_t need = 0;
      switch (rule->rule) {
      case NP_FIX: ok = n == (size_t)rule->n; need = (size_t)rule->n; break;
      case NP_MIN: ok = n >= (size_t)rule->n; break;
      case NP_QUAD: case NP_HEX: case NP_WEDGE:
        if (d) { /* VTK sizes these by their degrees (d <= n: no overflow) */
          size_t d0 = (size_t)d[0] + 1, d1 = (size_t)d[1] + 1, d2 = (size_t)d[2] + 1;
          if (rule->rule == NP_WEDGE && d0 != d1)
            return vfail(r, where(w, W_HOD, c, 0, 0), "cell %zu: %s with triangle degrees %lld and %lld", c + 1,
                         rule->name, (long long)d[0], (long long)d[1]);
          if (rule->rule == NP_QUAD) ok = !hv__mul_ovf(d0, d1, &need);
          else if (rule->rule == NP_HEX) ok = !hv__mul_ovf(d0, d1, &need) && !hv__mul_ovf(need, d2, &need);
          else ok = !hv__mul_ovf(d0, d0 + 1, &need) && !hv__mul_ovf(need / 2, d2, &need);
          if (!ok) need = SIZE_MAX;
          ok = n == need || (rule->rule == NP_WEDGE && n == 21 && d0 == 3 && d2 == 3);
          if (!ok)
            return vfail(r, where(w, W_CELL, c, 0, 0), "cell %zu: %s of degrees %lld %lld %lld needs %zu points, has %zu",
                         c + 1, rule->name, (long long)d[0], (long long)d[1], (long long)d[2], need, n);
          break;
        }
        /* fall through */
      case NP_CURVE: case NP_TRI: case NP_TET:
        ok = order_count_ok(rule->rule, n);
        if (!ok) return vfail(r, where(w, W_CELL, c, 0, 0), "cell %zu: %s has %zu points, the count of no order", c + 1, rule->name, n);
        break;
      default: ok = 1;
      }
      if (!ok && rule->rule == NP_FIX)
        return vfail(r, where(w, W_CELL, c, 0, 0), "cell %zu: %s needs %zu points, has %zu", c + 1, rule->name, need, n);
      if (!ok)
        return vfail(r, where(w, W_CELL, c, 0, 0), "cell %zu: %s needs at least %d points, has %zu", c + 1, rule->name, rule->n, n);
    }
    const hv__vtk_type *vt = n <= 255 ? vtk_find((int)t, (int)n) : NULL;
    int deg[3] = {1, 1, 1}, old = 0;
    if (vt && vt->npts && !uniform) vt = NULL; /* non-uniform degrees: not supported, skipped */
    if (v8 && (t == 72 || t == 79) && n > 8) { /* the hexahedron's degrees (checked above) */
      if (d) { deg[0] = (int)d[0]; deg[1] = (int)d[1]; deg[2] = (int)d[2]; }
      else { int p = 1; while ((size_t)(p + 1) * (size_t)(p + 1) * (size_t)(p + 1) < n) p++; deg[0] = deg[1] = deg[2] = p; }
      old = 1;
    }
    m->tag[c] = (int64_t)c + 1;
    m->basis[c] = HV_LAGRANGE;
    if (vt && vt->npts) {
      m->gmsh_type[c] = vt->gmsh;
      m->basis[c] = vt->basis;
      for (k = 0; k < n; k++) m->conn[b + vt->perm[k]] = (size_t)conn[b + (old ? v8_point(k, deg) : k)];
    } else {
      m->gmsh_type[c] = vt && vt->gmsh ? vt->gmsh : -(int)t; /* kept, skipped and counted */
      for (k = 0; k < n; k++) m->conn[b + k] = (size_t)conn[b + (old ? v8_point(k, deg) : k)];
    }
    m->conn_ptr[c + 1] = e;
  }
  return 0;
}

static void finish(hv_mesh *m) {
  size_t i;
  int any_bezier = 0;
  m->dim = 0;
  for (i = 0; i < m->nelem; i++) {
    int d = 0;
    if (hv_gmsh_type_info(m->gmsh_type[i], &d, NULL, NULL)) continue;
    if (d > m->dim) m->dim = d;
    if (m->basis[i] == HV_BEZIER) any_bezier = 1;
  }
  m->planar = m->dim == 2;
  for (i = 1; i < m->nnodes && m->planar; i++) if (m->xyz[3 * i + 2] != m->xyz[2]) m->planar = 0;
  if (!any_bezier) { free(m->basis); m->basis = NULL; }
}

/* ---- XML --------------------------------------------------------------------- */

/* A DataArray: where its attributes and its text are. */
struct xarr {
  const char *tag;          /* its '<' (NULL: absent) */
  const char *attrs, *aend; /* its attributes: after the name, up to the '>' or "/>" */
  const char *body, *bend;  /* its text, up to the next '<' (NULL: <DataArray .../>) */
};

enum { S_POINTS, S_CELLS, S_PDATA, S_CDATA, S_N };
typedef struct {
  const char *vtkfile, *va, *vae;     /* <VTKFile and its attributes */
  const char *piece, *pa, *pae;
  const char *sec[S_N], *sa[S_N], *sae[S_N];
  const char *appended, *apa, *apae;  /* <AppendedData and its attributes */
  const char *app, *appe;             /* its data: after the '_', to the end of the file (raw) or the next '<' */
  int app_b64;                        /* encoding="base64" */
  const char *wname, *hname;          /* the RationalWeights and HigherOrderDegrees arrays' names */
  size_t wlen, hlen;
  xarr_t points, conn, off, types, hod, weights;
  int compressed, hb;                 /* a compressor named; bytes of a binary header */
  char compressor[48];
} xdoc_t;

/* One attribute at *pp: name="value" or name='value'.  Returns 1 (*pp past
 * it), 0 at the end of the tag (*pp at its '>' or "/>") or fails; t is the
 * tag (for messages). */
static int next_attr(vr_t *r, const char *t, const char **pp, const char *e, const char **nm, size_t *nl,
                     const char **v, size_t *vl) {
  const char *p = *pp, *s, *q;
  char tmp[48];
  while (p < e && is_ws(*p)) p++;
  if (p >= e) return vfail(r, t, "tag %s is not closed", show(tmp, t, strcspn(t, " \t\r\n")));
  if (*p == '>' || (*p == '/' && p + 1 < e && p[1] == '>')) { *pp = p; return 0; }
  s = p;
  while (p < e && !is_ws(*p) && !strchr("=<>/\"'", *p)) p++;
  if (p == s) return vfail(r, p, "unexpected '%c' in a tag", *p >= 0x20 && *p < 0x7f ? *p : '?');
  *nm = s; *nl = (size_t)(p - s);
  while (p < e && is_ws(*p)) p++;
  if (p >= e || *p != '=') return vfail(r, s, "attribute %s without a value", show(tmp, s, *nl));
  p++;
  while (p < e && is_ws(*p)) p++;
  if (p >= e || (*p != '"' && *p != '\'')) return vfail(r, s, "the value of attribute %s is not in quotes", show(tmp, s, *nl));
  q = memchr(p + 1, *p, (size_t)(e - p - 1));
  if (!q || memchr(p + 1, '<', (size_t)(q - p - 1)))
    return vfail(r, s, "the quoted value of attribute %s is not closed", show(tmp, s, *nl));
  *v = p + 1; *vl = (size_t)(q - p - 1);
  *pp = q + 1;
  return 1;
}

/* attribute name of an already checked tag (ae at its '>' or the '/' of
 * "/>"): 1 and its value, or 0.  The tag's end is inside the bound, so the
 * search ends there; dummy has no buffer, and its rc set keeps vfail() from
 * formatting a message for it (line_of() on a NULL buffer is undefined). */
static int xattr(const char *a, const char *ae, const char *name, const char **v, size_t *vl) {
  vr_t dummy = {0};
  const char *nm;
  size_t nl, l = strlen(name);
  dummy.rc = HV_EFORMAT;
  while (next_attr(&dummy, a, &a, ae + (*ae == '/' ? 2 : 1), &nm, &nl, v, vl) == 1)
    if (nl == l && !memcmp(nm, name, l)) return 1;
  return 0;
}

/* its value as a string (cut at n - 1 bytes, unprintable bytes as '?') */
static int xattr_str(const char *a, const char *ae, const char *name, char *out, size_t n) {
  const char *v;
  size_t vl, i;
  if (!xattr(a, ae, name, &v, &vl)) return 0;
  if (vl > n - 1) vl = n - 1;
  for (i = 0; i < vl; i++) out[i] = v[i] >= 0x20 && v[i] < 0x7f ? v[i] : '?';
  out[vl] = 0;
  return 1;
}

static int name_is(const char *s, size_t n, const char *w) { return strlen(w) == n && !memcmp(s, w, n); }

enum { K_OTHER, K_VTKFILE, K_GRID, K_PIECE, K_POINTS, K_CELLS, K_PDATA, K_CDATA };
#define XML_DEPTH 64

static int keep_array(vr_t *r, xarr_t *x, const char *t, const char *a, const char *ae, const char *body, int empty,
                      const char *e, const char *what) {
  if (x->tag) return vfail(r, t, "a second %s DataArray", what);
  x->tag = t; x->attrs = a; x->aend = ae;
  if (!empty) {
    const char *q = memchr(body, '<', (size_t)(e - body));
    x->body = body; x->bend = q ? q : e;
  }
  return 0;
}

/* One pass over the tags: checks the XML and notes what read_vtu needs. */
static int scan_xml(vr_t *r, xdoc_t *d) {
  const char *p = r->buf, *e = r->buf + r->len;
  struct { const char *name, *tag; size_t nl; int kind; } st[XML_DEPTH];
  int depth = 0;
  char tmp[48];
  while ((p = memchr(p, '<', (size_t)(e - p)))) {
    const char *t = p, *q, *nm, *ne, *a, *v;
    size_t nl, vl;
    int close, empty, kind = K_OTHER, parent, rc;
    if (e - p >= 4 && !memcmp(p, "<!--", 4)) {
      if (!(q = find(p + 4, e, "-->"))) return vfail(r, t, "comment not closed");
      p = q + 3; continue;
    }
    if (e - p >= 2 && p[1] == '?') {
      if (!(q = find(p + 2, e, "?>"))) return vfail(r, t, "<? not closed");
      p = q + 2; continue;
    }
    if (e - p >= 2 && p[1] == '!') {
      if (!(q = memchr(p, '>', (size_t)(e - p)))) return vfail(r, t, "<! not closed");
      p = q + 1; continue;
    }
    close = e - p >= 2 && p[1] == '/';
    nm = ne = p + 1 + close;
    while (ne < e && !is_ws(*ne) && !strchr("<>/=\"'", *ne)) ne++;
    nl = (size_t)(ne - nm);
    if (!nl) return vfail(r, t, "'<' not followed by a tag name");
    if (close) {
      q = ne;
      while (q < e && is_ws(*q)) q++;
      if (q >= e || *q != '>') return vfail(r, t, "end tag </%s not closed", show(tmp, nm, nl));
      if (!depth) return vfail(r, t, "end tag </%s> closes no element", show(tmp, nm, nl));
      if (st[depth - 1].nl != nl || memcmp(st[depth - 1].name, nm, nl)) {
        char tmp2[48];
        return vfail(r, t, "end tag </%s> where <%s> of line %ld ends", show(tmp, nm, nl),
                     show(tmp2, st[depth - 1].name, st[depth - 1].nl), line_of(r, st[depth - 1].tag));
      }
      depth--;
      p = q + 1;
      continue;
    }
    a = ne;
    { /* check the attributes */
      const char *an, *av;
      size_t anl, avl;
      q = a;
      while ((rc = next_attr(r, t, &q, e, &an, &anl, &av, &avl)) == 1) {}
      if (rc) return r->rc;
    }
    empty = *q == '/';
    p = q + (empty ? 2 : 1);
    parent = depth ? st[depth - 1].kind : -1;
    if (name_is(nm, nl, "AppendedData")) { /* raw bytes may follow: the tags end here */
      d->appended = t; d->apa = a; d->apae = q;
      if (!empty) d->app = memchr(p, '_', (size_t)(e - p));
      if (d->app) d->app++;
      d->appe = e;
      return 0;
    }
    if (parent < 0 && !d->vtkfile) {
      if (!name_is(nm, nl, "VTKFile")) return vfail(r, t, "the root element is <%s>, not <VTKFile>", show(tmp, nm, nl));
      d->vtkfile = t; d->va = a; d->vae = q; kind = K_VTKFILE;
    } else if (parent < 0) {
      return vfail(r, t, "element <%s> after the end of <VTKFile>", show(tmp, nm, nl));
    } else if (parent == K_VTKFILE && name_is(nm, nl, "UnstructuredGrid")) {
      kind = K_GRID;
    } else if (parent == K_GRID && name_is(nm, nl, "Piece")) {
      if (d->piece) return vfail(r, t, "several pieces are not supported");
      d->piece = t; d->pa = a; d->pae = q; kind = K_PIECE;
    } else if (parent == K_PIECE) {
      static const char *const secn[S_N] = {"Points", "Cells", "PointData", "CellData"};
      int s;
      for (s = 0; s < S_N; s++) if (name_is(nm, nl, secn[s])) break;
      if (s < S_N) {
        if (d->sec[s]) return vfail(r, t, "a second <%s> in the piece", secn[s]);
        d->sec[s] = t; d->sa[s] = a; d->sae[s] = q;
        kind = K_POINTS + s;
        if (s == S_PDATA && xattr(a, q, "RationalWeights", &v, &vl)) { d->wname = v; d->wlen = vl; }
        if (s == S_CDATA && xattr(a, q, "HigherOrderDegrees", &v, &vl)) { d->hname = v; d->hlen = vl; }
      }
    } else if (name_is(nm, nl, "DataArray") && parent >= K_POINTS) {
      int has = xattr(a, q, "Name", &v, &vl);
      xarr_t *x = NULL;
      const char *what = "";
      if (parent == K_POINTS) { x = &d->points; what = "Points"; }
      else if (parent == K_CELLS && has) {
        if (name_is(v, vl, "connectivity")) { x = &d->conn; what = "connectivity"; }
        else if (name_is(v, vl, "offsets")) { x = &d->off; what = "offsets"; }
        else if (name_is(v, vl, "types")) { x = &d->types; what = "types"; }
      } else if (parent == K_PDATA && has && d->wname && vl == d->wlen && !memcmp(v, d->wname, vl) && !d->weights.tag)
        x = &d->weights;
      else if (parent == K_CDATA && has && d->hname && vl == d->hlen && !memcmp(v, d->hname, vl) && !d->hod.tag)
        x = &d->hod;
      if (x && keep_array(r, x, t, a, q, p, empty, e, what)) return r->rc;
    }
    if (!empty) {
      if (depth == XML_DEPTH) return vfail(r, t, "elements nested deeper than %d", XML_DEPTH);
      st[depth].name = nm; st[depth].nl = nl; st[depth].tag = t; st[depth].kind = kind;
      depth++;
    }
  }
  if (depth) return vfail(r, st[depth - 1].tag, "<%s> is not closed (the file ends first)", show(tmp, st[depth - 1].name, st[depth - 1].nl));
  return 0;
}

static int b64val(int c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}

typedef struct { int kind, size; } vtype_t; /* kind: 0 int, 1 uint, 2 float */

static int vtype(const char *s, vtype_t *t) {
  static const struct { const char *n; int k, s; } tab[] = {
    {"Int8", 0, 1}, {"UInt8", 1, 1}, {"Int16", 0, 2}, {"UInt16", 1, 2}, {"Int32", 0, 4}, {"UInt32", 1, 4},
    {"Int64", 0, 8}, {"UInt64", 1, 8}, {"Float32", 2, 4}, {"Float64", 2, 8}};
  unsigned i;
  for (i = 0; i < sizeof tab / sizeof tab[0]; i++)
    if (!strcmp(s, tab[i].n)) { t->kind = tab[i].k; t->size = tab[i].s; return 1; }
  return 0;
}

static double get_num(const unsigned char *p, vtype_t t) {
  switch (t.kind * 16 + t.size) {
  case 1: { int8_t v; memcpy(&v, p, 1); return v; }
  case 2: { int16_t v; memcpy(&v, p, 2); return v; }
  case 4: { int32_t v; memcpy(&v, p, 4); return v; }
  case 8: { int64_t v; memcpy(&v, p, 8); return (double)v; }
  case 17: return *p;
  case 18: { uint16_t v; memcpy(&v, p, 2); return v; }
  case 20: { uint32_t v; memcpy(&v, p, 4); return v; }
  case 24: { uint64_t v; memcpy(&v, p, 8); return (double)v; }
  case 36: { float v; memcpy(&v, p, 4); return v; }
  default: { double v; memcpy(&v, p, 8); return v; }
  }
}

/* an integer value; 0 when it is not a whole number within int64 */
static int get_int(const unsigned char *p, vtype_t t, int64_t *v) {
  if (t.kind == 0 && t.size == 8) { memcpy(v, p, 8); return 1; }
  if (t.kind == 1 && t.size == 8) { uint64_t u; memcpy(&u, p, 8); *v = (int64_t)u; return u <= INT64_MAX; }
  double x = get_num(p, t);
  if (!(x == floor(x) && fabs(x) < 0x1p63)) return 0;
  *v = (int64_t)x;
  return 1;
}

/* the position of value i of an array, for a message (binary: its tag) */
static const char *xarr_value(const xarr_t *x, size_t i) {
  char fmt[16] = "ascii";
  xattr_str(x->attrs, x->aend, "format", fmt, sizeof fmt);
  if (!x->body || strcmp(fmt, "ascii")) return x->tag;
  return skip_tokens(x->body, x->bend, i);
}

/* ---- binary arrays: inline base64, appended raw or base64, zlib blocks ------- */

/* The bytes of a binary array from its start (header, then data): inline
 * base64 decoded whole; appended raw bytes where they are in the file;
 * appended base64 decoded on demand only as far as asked, so that what is
 * decoded is bounded both by the request and by the text present. */
typedef struct {
  const unsigned char *p; size_t n; /* the bytes known (all there are, or at least what was asked) */
  const char *b, *be;               /* appended base64: the text from the array's offset */
  unsigned char *own;               /* decoded bytes, freed by the caller */
} bsrc_t;

/* Strict base64 of [p, e) into a new buffer of *n bytes, until *n >= need or
 * the end: white space between the characters, '=' only as the padding of a
 * group of 4, which more groups may follow (VTK encodes a header and its data
 * apart).  need = SIZE_MAX: all of it, which must end on a whole group (an
 * appended array's prefix is cut where it is, its caller checks the size). */
static int b64_dec(vr_t *r, const char *p, const char *e, size_t need, unsigned char **out, size_t *n) {
  size_t cap = (size_t)(e - p) / 4 * 3 + 3, k = 0;
  const char *g = p; /* the group's start */
  unsigned v = 0;
  int ng = 0, pad = 0;
  unsigned char *o;
  if (need < cap - 3) cap = need + 3;
  if (!(o = malloc(cap))) return r->rc = HV_ENOMEM;
  for (; p < e && k < need; p++) {
    int c = (unsigned char)*p, x;
    if (is_ws((char)c)) continue;
    if (!ng) g = p;
    if (c == '=') {
      if (ng < 2) { free(o); return vfail(r, p, "base64 padding '=' at the start of a group of 4"); }
      pad++;
    } else {
      if ((x = b64val(c)) < 0) { free(o); return vfail(r, p, "byte 0x%02x is not base64", (unsigned)c); }
      if (pad) { free(o); return vfail(r, p, "base64 data after the padding '=' of its group"); }
      v = (v << 6) | (unsigned)x;
    }
    if (++ng == 4) {
      v <<= 6 * pad;
      o[k++] = (unsigned char)(v >> 16);
      if (pad < 2) o[k++] = (unsigned char)(v >> 8);
      if (pad < 1) o[k++] = (unsigned char)v;
      ng = pad = 0; v = 0;
    }
  }
  if (need == SIZE_MAX && ng) { free(o); return vfail(r, g, "base64 data ends inside a group of 4 characters"); }
  *out = o; *n = k;
  return 0;
}

/* at least need bytes in s->p, if the array has them (s->n tells) */
static int bsrc_need(vr_t *r, bsrc_t *s, size_t need) {
  if (!s->b || (s->own && s->n >= need)) return 0;
  free(s->own); s->own = NULL; s->p = NULL; s->n = 0;
  if (b64_dec(r, s->b, s->be, need, &s->own, &s->n)) return r->rc;
  s->p = s->own;
  return 0;
}

/* word i of a header of hb-byte words (the byte order is the host's: LittleEndian) */
static uint64_t hword(const unsigned char *p, size_t hb, size_t i) {
  if (hb == 8) { uint64_t v; memcpy(&v, p + 8 * i, 8); return v; }
  uint32_t v;
  memcpy(&v, p + 4 * i, 4);
  return v;
}

#ifdef HV_HAVE_ZLIB
/* Deflate gives at most 1032 bytes per compressed byte (258-byte matches in
 * 2-bit codes): a block claiming more is a lie, refused before allocating. */
#define ZLIB_MAX_RATIO 1032

/* The zlib-compressed array of s (header: nblocks, block size, last block
 * size, then the compressed size of each block) into a new buffer of exactly
 * want bytes, which the header must declare (the Piece's counts: the bound on
 * what a decompression may give), each block checked against 1032:1 and
 * present in the file before anything is allocated. */
static int inflate_blocks(vr_t *r, const xarr_t *x, bsrc_t *s, size_t hb, const char *what, size_t n, size_t want,
                          int vsize, unsigned char **out) {
  uint64_t nb, bs, ls, total, sum = 0;
  size_t hsz, i, upos = 0, cpos;
  unsigned char *o;
  z_stream z;
  if (bsrc_need(r, s, 3 * hb)) return r->rc;
  if (s->n < 3 * hb) return vfail(r, x->tag, "compressed %s DataArray without its %zu-byte header", what, 3 * hb);
  nb = hword(s->p, hb, 0); bs = hword(s->p, hb, 1); ls = hword(s->p, hb, 2);
  if (nb > SIZE_MAX / hb - 3 || bsrc_need(r, s, hsz = (3 + (size_t)nb) * hb)) {
    if (r->rc) return r->rc;
    hsz = SIZE_MAX;
  }
  if (s->n < hsz)
    return vfail(r, x->tag, "compressed %s DataArray: its header of %llu blocks is cut short (%zu bytes follow)", what,
                 (unsigned long long)nb, s->n);
  if (nb && (bs == 0 || ls > bs || bs > 0xffffffffu))
    return vfail(r, x->tag, "compressed %s DataArray: block size %llu, last block %llu", what, (unsigned long long)bs,
                 (unsigned long long)ls);
  total = !nb ? 0 : nb - 1 > (UINT64_MAX - bs) / bs ? UINT64_MAX : (nb - 1) * bs + (ls ? ls : bs);
  if (total != want || want == SIZE_MAX)
    return vfail(r, x->tag, "compressed %s DataArray: its header declares %llu bytes uncompressed, %zu values of %d bytes expected",
                 what, (unsigned long long)total, n, vsize);
  for (i = 0; i < (size_t)nb; i++) {
    uint64_t c = hword(s->p, hb, 3 + i), u = i + 1 == (size_t)nb && ls ? ls : bs;
    if (c > 0xffffffffu || u > c * ZLIB_MAX_RATIO)
      return vfail(r, x->tag, "compressed %s DataArray: block %zu claims %llu bytes from %llu compressed (zlib gives at most %d:1)",
                   what, i + 1, (unsigned long long)u, (unsigned long long)c, ZLIB_MAX_RATIO);
    sum += c; /* < 2^32 blocks of < 2^32 each: no wrap */
  }
  if (sum > SIZE_MAX - hsz || bsrc_need(r, s, hsz + (size_t)sum)) {
    if (r->rc) return r->rc;
    sum = UINT64_MAX;
  }
  if (s->n - hsz < sum)
    return vfail(r, x->tag, "compressed %s DataArray: its blocks take %llu bytes, %zu follow", what, (unsigned long long)sum, s->n - hsz);
  if (!(o = malloc(want + 1))) return r->rc = HV_ENOMEM;
  memset(&z, 0, sizeof z);
  if (inflateInit(&z) != Z_OK) { free(o); return r->rc = HV_ENOMEM; }
  for (i = 0, cpos = hsz; i < (size_t)nb; i++) {
    uint64_t c = hword(s->p, hb, 3 + i), u = i + 1 == (size_t)nb && ls ? ls : bs;
    int zr;
    inflateReset(&z);
    z.next_in = (Bytef *)(uintptr_t)(s->p + cpos); z.avail_in = (uInt)c;
    z.next_out = o + upos; z.avail_out = (uInt)u;
    zr = inflate(&z, Z_FINISH);
    if (zr == Z_MEM_ERROR) { r->rc = HV_ENOMEM; break; }
    if (zr == Z_STREAM_END && z.avail_out) {
      vfail(r, x->tag, "compressed %s DataArray: block %zu inflates to %llu bytes, %llu declared", what, i + 1,
            (unsigned long long)(u - z.avail_out), (unsigned long long)u);
      break;
    }
    if (zr != Z_STREAM_END && !z.avail_out) {
      vfail(r, x->tag, "compressed %s DataArray: block %zu inflates to more than its declared %llu bytes", what, i + 1,
            (unsigned long long)u);
      break;
    }
    if (zr != Z_STREAM_END) {
      vfail(r, x->tag, "compressed %s DataArray: block %zu is not a complete zlib stream (%s)", what, i + 1,
            z.msg ? z.msg : "it ends first");
      break;
    }
    upos += (size_t)u; cpos += (size_t)c;
  }
  inflateEnd(&z);
  if (r->rc) { free(o); return r->rc; }
  *out = o;
  return 0;
}
#endif

/* The want bytes of n values of vsize bytes of binary or appended array x (fmt):
 * *vals, valid until *tofree is freed.  Every header is checked against the
 * bytes that follow it in the file before anything is read or allocated. */
static int binary_values(vr_t *r, const xdoc_t *d, const xarr_t *x, const char *fmt, const char *what, size_t n,
                         int vsize, const unsigned char **vals, void **tofree) {
  bsrc_t s;
  size_t hb = (size_t)d->hb, want;
  uint64_t len;
  char tmp[48];
  memset(&s, 0, sizeof s);
  if (hv__mul_ovf(n, (size_t)vsize, &want)) want = SIZE_MAX; /* no header can match it: refused below */
  if (d->compressed && strcmp(d->compressor, "vtkZLibDataCompressor"))
    return vfail(r, d->vtkfile, "compressor %s is not supported (vtkZLibDataCompressor is)", d->compressor);
#ifndef HV_HAVE_ZLIB
  if (d->compressed)
    return vfail(r, d->vtkfile, "compressed data (%s), and this hovalid was built without zlib (make ZLIB=0)", d->compressor);
#endif
  if (fmt[0] == 'b') {
    unsigned char *raw = NULL;
    size_t nb = 0;
    if (x->body && b64_dec(r, x->body, x->bend, SIZE_MAX, &raw, &nb)) return r->rc;
    s.own = raw; s.p = raw; s.n = nb;
  } else {
    const char *o;
    size_t ol, off, have;
    int k;
    if (!d->appended) return vfail(r, x->tag, "appended %s DataArray, and the file has no <AppendedData>", what);
    if (!d->app) return vfail(r, d->appended, "<AppendedData> without the '_' that starts its data");
    have = (size_t)(d->appe - d->app);
    if (!xattr(x->attrs, x->aend, "offset", &o, &ol)) return vfail(r, x->tag, "appended %s DataArray without offset", what);
    if (!(k = parse_count(o, ol, &off))) return vfail(r, x->tag, "appended %s DataArray: offset=\"%s\" is not a whole number", what, show(tmp, o, ol));
    if (k < 0 || off > have)
      return vfail(r, x->tag, "appended %s DataArray: offset %s is past the end of the appended data (%zu %s)", what,
                   show(tmp, o, ol), have, d->app_b64 ? "base64 characters" : "bytes");
    if (d->app_b64) { s.b = d->app + off; s.be = d->appe; }
    else { s.p = (const unsigned char *)d->app + off; s.n = have - off; }
  }
  if (d->compressed) {
#ifdef HV_HAVE_ZLIB
    unsigned char *o = NULL;
    int rc = inflate_blocks(r, x, &s, hb, what, n, want, vsize, &o);
    free(s.own);
    if (rc) return rc;
    *vals = o; *tofree = o;
    return 0;
#endif
  }
  if (bsrc_need(r, &s, hb)) goto fail;
  if (s.n < hb) { vfail(r, x->tag, "%s %s DataArray without its %zu-byte header", fmt, what, hb); goto fail; }
  len = hword(s.p, hb, 0);
  if (bsrc_need(r, &s, len > SIZE_MAX - hb ? SIZE_MAX : hb + (size_t)len)) goto fail;
  if (len > s.n - hb) {
    vfail(r, x->tag, "%s %s DataArray: its header announces %llu bytes, %zu follow", fmt, what, (unsigned long long)len, s.n - hb);
    goto fail;
  }
  if (len != want) {
    vfail(r, x->tag, "%s %s DataArray holds %llu values, %zu expected", fmt, what, (unsigned long long)(len / (uint64_t)vsize), n);
    goto fail;
  }
  *vals = s.p + hb; *tofree = s.own;
  return 0;
fail:
  free(s.own);
  return r->rc;
}

/* The n values of DataArray x (what: its role, for messages), as doubles (*od)
 * or as integers (*oi: whole numbers within int64).  The count present must be
 * n; what is allocated is bounded by the size of the array's text. */
static int get_array(vr_t *r, const xdoc_t *d, const xarr_t *x, const char *what, size_t n, double **od, int64_t **oi) {
  char type[32], fmt[32] = "ascii", tmp[48];
  vtype_t vt;
  size_t i, cnt = 0;
  void *out;
  if (!xattr_str(x->attrs, x->aend, "type", type, sizeof type) || !vtype(type, &vt))
    return vfail(r, x->tag, "%s DataArray without a known type", what);
  xattr_str(x->attrs, x->aend, "format", fmt, sizeof fmt);
  if (!strcmp(fmt, "ascii")) {
    const char *p = x->body, *e = x->bend;
    if (p) for (;;) { /* count first: the count claimed may be anything */
      while (p < e && is_ws(*p)) p++;
      if (p >= e) break;
      cnt++;
      while (p < e && !is_ws(*p)) p++;
    }
    if (cnt != n) return vfail(r, x->tag, "%s DataArray holds %zu values, %zu expected", what, cnt, n);
    if (!(out = alloc_array(n, 8))) return r->rc = HV_ENOMEM;
    for (i = 0, p = x->body; i < n; i++) {
      const char *s;
      while (is_ws(*p)) p++;
      s = p;
      while (p < e && !is_ws(*p)) p++;
      if (oi) {
        double v;
        int64_t *o = out;
        int ok = vt.kind < 2 ? parse_i64(s, (size_t)(p - s), &o[i])
                             : parse_real(s, (size_t)(p - s), &v) == 1 && v == floor(v) && fabs(v) < 0x1p63;
        if (vt.kind == 2 && ok) o[i] = (int64_t)v;
        if (!ok) { free(out); return vfail(r, s, "%s: '%s' is not an integer within 64 bits", what, show(tmp, s, (size_t)(p - s))); }
      } else {
        int k = parse_real(s, (size_t)(p - s), &((double *)out)[i]);
        if (k == 0) { free(out); return vfail(r, s, "not a number: '%s'", show(tmp, s, (size_t)(p - s))); }
        if (k < 0) { free(out); return vfail(r, s, "%s: '%s' is beyond the range of a double", what, show(tmp, s, (size_t)(p - s))); }
      }
    }
  } else if (!strcmp(fmt, "binary") || !strcmp(fmt, "appended")) {
    const unsigned char *vals = NULL;
    void *tofree = NULL;
    if (binary_values(r, d, x, fmt, what, n, vt.size, &vals, &tofree)) return r->rc;
    if (!(out = alloc_array(n, 8))) { free(tofree); return r->rc = HV_ENOMEM; }
    for (i = 0; i < n; i++) {
      const unsigned char *q = vals + i * (size_t)vt.size;
      if (!oi) ((double *)out)[i] = get_num(q, vt);
      else if (!get_int(q, vt, &((int64_t *)out)[i])) {
        free(tofree); free(out);
        return vfail(r, x->tag, "%s: value %zu is not an integer within 64 bits", what, i + 1);
      }
    }
    free(tofree);
  } else {
    return vfail(r, x->tag, "DataArray format '%s' is not supported (ascii, binary and appended are)", fmt);
  }
  if (od) *od = out; else *oi = out;
  return 0;
}

/* a count attribute of the tag at t */
static int count_attr(vr_t *r, const char *t, const char *a, const char *ae, const char *name, size_t *v) {
  const char *s;
  size_t n;
  char tmp[48];
  int k;
  if (!xattr(a, ae, name, &s, &n)) return vfail(r, t, "Piece without %s", name);
  k = parse_count(s, n, v);
  if (k == 0) return vfail(r, t, "%s=\"%s\" is not a whole number", name, show(tmp, s, n));
  if (k < 0) return vfail(r, t, "%s=\"%s\" is too large", name, show(tmp, s, n));
  return 0;
}

static int read_vtu(vr_t *r, hv_mesh *m) {
  xdoc_t d;
  char v[64];
  size_t np, nc, n3, i, total;
  int64_t *conn = NULL, *off = NULL, *typ = NULL, *hod = NULL;
  double *wd = NULL;
  where_t w;
  memset(&d, 0, sizeof d);
  if (scan_xml(r, &d)) return r->rc;
  if (!d.vtkfile) return vfail(r, NULL, "no <VTKFile> element");
  if (d.appended) {
    if (xattr_str(d.apa, d.apae, "encoding", v, sizeof v) && strcmp(v, "raw")) {
      if (strcmp(v, "base64")) return vfail(r, d.appended, "AppendedData encoding '%s' is not supported (raw or base64)", v);
      d.app_b64 = 1;
    }
    if (d.app_b64 && d.app) { /* base64 text ends at the first '<' (of </AppendedData>) */
      const char *lt = memchr(d.app, '<', (size_t)(d.appe - d.app));
      if (lt) d.appe = lt;
    }
  }
  if (xattr_str(d.va, d.vae, "type", v, sizeof v) && strcmp(v, "UnstructuredGrid"))
    return vfail(r, d.vtkfile, "VTKFile type '%s': only UnstructuredGrid is read", v);
  if (xattr_str(d.va, d.vae, "compressor", d.compressor, sizeof d.compressor) && d.compressor[0]) d.compressed = 1;
  if (xattr_str(d.va, d.vae, "byte_order", v, sizeof v) && strcmp(v, "LittleEndian"))
    return vfail(r, d.vtkfile, "byte order %s is not supported", v);
  d.hb = 4;
  if (xattr_str(d.va, d.vae, "header_type", v, sizeof v)) {
    if (!strcmp(v, "UInt64")) d.hb = 8;
    else if (strcmp(v, "UInt32")) return vfail(r, d.vtkfile, "header_type '%s' is not supported (UInt32 or UInt64)", v);
  }
  if (!d.piece) return vfail(r, d.vtkfile, "no <Piece>");
  if (count_attr(r, d.piece, d.pa, d.pae, "NumberOfPoints", &np) || count_attr(r, d.piece, d.pa, d.pae, "NumberOfCells", &nc))
    return r->rc;
  if (hv__mul_ovf(np, 3, &n3)) return vfail(r, d.piece, "NumberOfPoints=\"%zu\" is too large", np);
  if (!d.sec[S_POINTS]) return vfail(r, d.piece, "no <Points>");
  if (!d.points.tag) return vfail(r, d.sec[S_POINTS], "no points DataArray");
  if (xattr_str(d.points.attrs, d.points.aend, "NumberOfComponents", v, sizeof v) && strcmp(v, "3"))
    return vfail(r, d.points.tag, "points with NumberOfComponents=\"%s\" (3 expected)", v);
  if (get_array(r, &d, &d.points, "Points", n3, &m->xyz, NULL)) return r->rc;
  m->nnodes = np;
  if (!d.sec[S_CELLS]) return vfail(r, d.piece, "no <Cells>");
  if (!d.conn.tag || !d.off.tag || !d.types.tag)
    return vfail(r, d.sec[S_CELLS], "Cells needs DataArrays named connectivity, offsets and types");
  if (get_array(r, &d, &d.off, "offsets", nc, NULL, &off) || get_array(r, &d, &d.types, "types", nc, NULL, &typ)) goto out;
  for (i = 0; i < nc; i++)
    if (off[i] < (i ? off[i - 1] : 0)) {
      vfail(r, xarr_value(&d.off, i), "cell %zu: offset %lld is below %s (%lld)", i + 1, (long long)off[i],
            i ? "the one before" : "zero", (long long)(i ? off[i - 1] : 0));
      goto out;
    }
  total = nc ? (size_t)off[nc - 1] : 0;
  if (get_array(r, &d, &d.conn, "connectivity", total, NULL, &conn)) goto out;
  /* optional: HigherOrderDegrees (cell data), RationalWeights (point data) */
  if (d.hname) {
    if (!d.hod.tag) { vfail(r, d.sec[S_CDATA], "no cell DataArray named '%s' (HigherOrderDegrees)", show(v, d.hname, d.hlen)); goto out; }
    if (hv__mul_ovf(nc, 3, &n3)) { vfail(r, d.piece, "NumberOfCells=\"%zu\" is too large", nc); goto out; }
    if (get_array(r, &d, &d.hod, "HigherOrderDegrees", n3, NULL, &hod)) goto out;
  }
  memset(&w, 0, sizeof w);
  w.types = &d.types; w.off = &d.off; w.conn = &d.conn; w.hod = &d.hod;
  { /* VTK 8's hexahedra below version 2.1 (no version: 0.0, as VTK takes it) */
    int major = 0, minor = 0;
    if (xattr_str(d.va, d.vae, "version", v, sizeof v)) sscanf(v, "%d.%d", &major, &minor);
    if (build_cells(r, m, conn, total, off, typ, nc, hod, major < 2 || (major == 2 && minor < 1), &w)) goto out;
  }
  if (d.wname) {
    if (!d.weights.tag) { vfail(r, d.sec[S_PDATA], "no point DataArray named '%s' (RationalWeights)", show(v, d.wname, d.wlen)); goto out; }
    if (get_array(r, &d, &d.weights, "RationalWeights", np, &wd, NULL)) goto out;
    m->weights = wd; wd = NULL;
  }
out:
  free(conn); free(off); free(typ); free(hod);
  return r->rc;
}

/* ---- legacy (ASCII and BINARY) -------------------------------------------------- */

typedef struct { vr_t *r; char *p, *e; int bin; } lg_t;

/* the next token: *n bytes at the result, or NULL at the end of the file */
static char *ltok(lg_t *L, size_t *n) {
  char *s;
  while (L->p < L->e && is_ws(*L->p)) L->p++;
  if (L->p >= L->e) return NULL;
  s = L->p;
  while (L->p < L->e && !is_ws(*L->p)) L->p++;
  *n = (size_t)(L->p - s);
  return s;
}

static int lword(lg_t *L, const char *w) {
  char *save = L->p, *t;
  size_t n;
  if ((t = ltok(L, &n)) && name_is(t, n, w)) return 1;
  L->p = save;
  return 0;
}

static int lcount(lg_t *L, size_t *v, const char *what) {
  size_t n;
  char tmp[48], *t = ltok(L, &n);
  int k;
  if (!t) return vfail(L->r, L->e, "unexpected end of file: expected %s", what);
  k = parse_count(t, n, v);
  if (k == 0) return vfail(L->r, t, "expected %s (a whole number >= 0), found '%s'", what, show(tmp, t, n));
  if (k < 0) return vfail(L->r, t, "%s %s is too large", what, show(tmp, t, n));
  return 0;
}

static int lint(lg_t *L, int64_t *v, const char *what) {
  size_t n;
  char tmp[48], *t = ltok(L, &n);
  if (!t) return vfail(L->r, L->e, "unexpected end of file: expected %s", what);
  if (!parse_i64(t, n, v)) return vfail(L->r, t, "expected %s (a whole number), found '%s'", what, show(tmp, t, n));
  return 0;
}

static int lreal(lg_t *L, double *v, const char *what) {
  size_t n;
  char tmp[48], *t = ltok(L, &n);
  int k;
  if (!t) return vfail(L->r, L->e, "unexpected end of file: expected %s", what);
  k = parse_real(t, n, v);
  if (k == 0) return vfail(L->r, t, "expected %s, found '%s'", what, show(tmp, t, n));
  if (k < 0) return vfail(L->r, t, "%s '%s' is beyond the range of a double", what, show(tmp, t, n));
  return 0;
}

/* ASCII: count numbers of at least 2 bytes each (digit and separator) must
 * fit in what is left.  BINARY: the data starts on the line after the
 * keyword's, count values of size bytes each, all in the file. */
static int lfits(lg_t *L, const char *at, size_t count, int size, const char *what) {
  size_t need;
  if (!L->bin) {
    if (hv__mul_ovf(count, 2, &need) || need > (size_t)(L->e - L->p) + 1)
      return vfail(L->r, at, "%s: the file is too short for %zu numbers", what, count);
    return 0;
  }
  while (L->p < L->e && (*L->p == ' ' || *L->p == '\t' || *L->p == '\r')) L->p++;
  if (L->p >= L->e || *L->p != '\n') return vfail(L->r, L->p, "%s: binary data must start on the line after its keyword", what);
  L->p++;
  if (hv__mul_ovf(count, (size_t)size, &need) || need > (size_t)(L->e - L->p))
    return vfail(L->r, at, "%s: the file is too short for %zu binary values of %d bytes (%zu bytes left)", what, count, size,
                 (size_t)(L->e - L->p));
  return 0;
}

/* the next big-endian binary value (lfits checked that it is there) */
static uint64_t lbe(lg_t *L, int size) {
  uint64_t v = 0;
  int i;
  for (i = 0; i < size; i++) v = v << 8 | (unsigned char)*L->p++;
  return v;
}
static int64_t lbe_int(lg_t *L, int size) {
  uint64_t v = lbe(L, size);
  return size == 4 ? (int64_t)(int32_t)(uint32_t)v : (int64_t)v;
}

/* the size of a binary value of the legacy type name t (4 or 8), 0 if not
 * one of those read: float and double (reals), int, vtktypeint32 and vtktypeint64 */
static int ltype(const char *t, size_t n, int real) {
  if (real) return name_is(t, n, "float") ? 4 : name_is(t, n, "double") ? 8 : 0;
  return name_is(t, n, "int") || name_is(t, n, "vtktypeint32") ? 4 : name_is(t, n, "vtktypeint64") ? 8 : 0;
}

/* count integers (ASCII tokens or binary values of size bytes) into v */
static int lints(lg_t *L, int64_t *v, size_t count, int size, const char *what) {
  size_t i;
  for (i = 0; i < count; i++) {
    if (L->bin) v[i] = lbe_int(L, size);
    else if (lint(L, &v[i], what)) return L->r->rc;
  }
  return 0;
}

/* the type word of a section: in a binary file, one whose values are read */
static int ltypeword(lg_t *L, const char *kw, int real, int *size) { /* kw: the section, for messages */
  size_t tn;
  char tmp[48], *t = ltok(L, &tn);
  if (!t || !((*t >= 'a' && *t <= 'z') || (*t >= 'A' && *t <= 'Z')))
    return vfail(L->r, t ? t : L->e, "%s: expected the data type (%s)", kw, real ? "float, double, ..." : "vtktypeint64, ...");
  *size = ltype(t, tn, real);
  if (L->bin && !*size)
    return vfail(L->r, t, "%s: binary data of type %s is not read (%s)", kw, show(tmp, t, tn),
                 real ? "float or double" : "int, vtktypeint32 or vtktypeint64");
  return 0;
}

/* The VTK 5.1 layout of CELLS noff nconn: OFFSETS type, noff offsets from 0
 * to nconn, CONNECTIVITY type, nconn point ids.  *off gets the end of each of
 * the noff - 1 cells. */
static int lcells51(lg_t *L, const char *kw, size_t noff, size_t nconn, int64_t **off, int64_t **conn, where_t *w) {
  vr_t *r = L->r;
  int size;
  size_t i, nc = noff ? noff - 1 : 0;
  int64_t *o;
  const char *at;
  if (ltypeword(L, "OFFSETS", 0, &size) || lfits(L, kw, noff, size, "OFFSETS")) return r->rc;
  if (!(o = *off = alloc_array(noff, sizeof(int64_t)))) return r->rc = HV_ENOMEM;
  w->loff = skip_tokens(L->p, L->e, 0);
  if (lints(L, o, noff, size, "an offset")) return r->rc;
  at = skip_tokens(L->p, L->e, 0);
  if (!lword(L, "CONNECTIVITY")) return vfail(r, at, "CELLS %zu %zu: expected CONNECTIVITY after the offsets", noff, nconn);
  if (ltypeword(L, "CONNECTIVITY", 0, &size) || lfits(L, kw, nconn, size, "CONNECTIVITY")) return r->rc;
  if (!(*conn = alloc_array(nconn, sizeof(int64_t)))) return r->rc = HV_ENOMEM;
  w->lconn = skip_tokens(L->p, L->e, 0);
  if (lints(L, *conn, nconn, size, "a point id")) return r->rc;
  if (L->bin) w->loff = w->lconn = NULL;
  if (noff && o[0] != 0) return vfail(r, L->bin ? kw : w->loff, "CELLS: the first offset is %lld, not 0", (long long)o[0]);
  for (i = 1; i < noff; i++)
    if (o[i] < o[i - 1])
      return vfail(r, L->bin ? kw : skip_tokens(w->loff, L->e, i), "cell %zu: offset %lld is below the one before (%lld)", i,
                   (long long)o[i], (long long)o[i - 1]);
  if ((noff ? (uint64_t)o[nc] : 0) != nconn)
    return vfail(r, kw, "CELLS %zu %zu: the offsets end at %lld, not at the %zu point ids", noff, nconn,
                 (long long)(noff ? o[nc] : 0), nconn);
  if (nc) memmove(o, o + 1, nc * sizeof *o);
  return 0;
}

/* METADATA (VTK 9 writes it after an array, in text even in a binary file):
 * up to and including the first empty line */
static void lskip_metadata(lg_t *L) {
  char *nl = memchr(L->p, '\n', (size_t)(L->e - L->p));
  while (nl) {
    char *s = nl + 1, *q = s;
    while (q < L->e && (*q == ' ' || *q == '\t' || *q == '\r')) q++;
    if (q >= L->e) { L->p = L->e; return; }
    if (*q == '\n') { L->p = q + 1; return; }
    nl = memchr(s, '\n', (size_t)(L->e - s));
  }
  L->p = L->e;
}

static int read_legacy(vr_t *r, hv_mesh *m, char *start) {
  lg_t L = {r, start, r->buf + r->len, 0};
  char *nl = memchr(start, '\n', (size_t)(L.e - start)), *kw;
  size_t np = 0, nc = 0, size = 0, nconn = 0, i, k, n;
  int64_t *conn = NULL, *off = NULL, *typ = NULL;
  char *types_at = NULL, tmp[48];
  where_t w;
  memset(&w, 0, sizeof w);
  if (!nl || !(nl = memchr(nl + 1, '\n', (size_t)(L.e - nl - 1)))) return vfail(r, NULL, "truncated header");
  L.p = nl + 1; /* past the version line and the title */
  if (lword(&L, "BINARY")) L.bin = 1;
  else if (!lword(&L, "ASCII"))
    return vfail(r, L.p, "expected ASCII or BINARY, found '%s'", show(tmp, L.p, strcspn(L.p, "\r\n")));
  if (!lword(&L, "DATASET") || !lword(&L, "UNSTRUCTURED_GRID")) return vfail(r, L.p, "expected DATASET UNSTRUCTURED_GRID");
  while ((kw = ltok(&L, &n))) {
    if (name_is(kw, n, "POINTS")) {
      int vs;
      if (m->xyz) { vfail(r, kw, "a second POINTS section"); break; }
      if (lcount(&L, &np, "the number of points")) break;
      snprintf(tmp, sizeof tmp, "POINTS %zu", np);
      if (ltypeword(&L, tmp, 1, &vs)) break;
      if (hv__mul_ovf(np, 3, &k)) { vfail(r, kw, "POINTS %zu: too many points", np); break; }
      if (lfits(&L, kw, k, vs, "POINTS")) break;
      if (!(m->xyz = alloc_array(k, sizeof(double)))) { r->rc = HV_ENOMEM; break; }
      m->nnodes = np;
      for (i = 0; i < k; i++) {
        if (!L.bin) { if (lreal(&L, &m->xyz[i], "a coordinate")) break; }
        else if (vs == 8) { uint64_t u = lbe(&L, 8); memcpy(&m->xyz[i], &u, 8); }
        else { uint32_t u = (uint32_t)lbe(&L, 4); float f; memcpy(&f, &u, 4); m->xyz[i] = f; }
      }
    } else if (name_is(kw, n, "CELLS")) {
      size_t pos = 0;
      if (conn) { vfail(r, kw, "a second CELLS section"); break; }
      if (lcount(&L, &nc, "the number of cells") || lcount(&L, &size, "the size of the cell list")) break;
      if (lword(&L, "OFFSETS")) { /* VTK 5.1: nc is the number of offsets, size that of the point ids */
        if (lcells51(&L, kw, nc, size, &off, &conn, &w)) break;
        nconn = size;
        nc = nc ? nc - 1 : 0;
        if (L.bin) w.bcells = kw;
        continue;
      }
      if (nc > size) { vfail(r, kw, "CELLS %zu %zu: a list of %zu cells holds at least %zu numbers", nc, size, nc, nc); break; }
      if (lfits(&L, kw, size, 4, "CELLS")) break;
      conn = alloc_array(size - nc, sizeof(int64_t)); off = alloc_array(nc, sizeof(int64_t));
      if (!conn || !off) { r->rc = HV_ENOMEM; break; }
      if (L.bin) w.bcells = kw; else w.lcells = L.p;
      for (i = 0; i < nc && !r->rc; i++) {
        int64_t cnt;
        char *at = L.p;
        if (L.bin) cnt = lbe_int(&L, 4);
        else if (lint(&L, &cnt, "a cell size")) break;
        /* this cell takes 1 + cnt numbers, the nc - i - 1 after it at least 1 each,
         * of the size - pos - i left (pos + nc <= size holds) */
        if (cnt < 0 || (uint64_t)cnt > size - nc - pos) {
          vfail(r, L.bin ? kw : skip_tokens(at, L.e, 0), "cell %zu: %lld points overflow the cell list of CELLS %zu %zu", i + 1,
                (long long)cnt, nc, size);
          break;
        }
        if (lints(&L, conn + pos, (size_t)cnt, 4, "a point id")) break;
        pos += (size_t)cnt;
        off[i] = (int64_t)pos;
      }
      if (!r->rc && pos + nc != size) vfail(r, kw, "CELLS %zu %zu: the cells hold %zu numbers, not %zu", nc, size, pos + nc, size);
      nconn = size - nc;
    } else if (name_is(kw, n, "CELL_TYPES")) {
      size_t nt;
      if (typ) { vfail(r, kw, "a second CELL_TYPES section"); break; }
      if (!conn) { vfail(r, kw, "CELL_TYPES before CELLS"); break; }
      if (lcount(&L, &nt, "the number of cell types")) break;
      if (nt != nc) { vfail(r, kw, "CELL_TYPES %zu differs from CELLS %zu", nt, nc); break; }
      if (lfits(&L, kw, nc, 4, "CELL_TYPES")) break;
      if (!(typ = alloc_array(nc, sizeof(int64_t)))) { r->rc = HV_ENOMEM; break; }
      types_at = L.p;
      if (L.bin) w.btypes = kw; else w.ltypes = types_at;
      if (lints(&L, typ, nc, 4, "a cell type")) break;
    } else if (name_is(kw, n, "METADATA")) {
      lskip_metadata(&L);
    } else {
      L.p = kw;
      break; /* POINT_DATA, CELL_DATA, FIELD...: not needed, not read */
    }
    if (r->rc) break;
  }
  if (!r->rc && (!m->xyz || !conn || !typ)) vfail(r, L.p, "needs POINTS, CELLS and CELL_TYPES");
  w.end = L.e;
  if (!r->rc) { /* VTK 8's hexahedra below version 5.1 ("# vtk DataFile Version X.Y") */
    int major = 0, minor = 0;
    sscanf(start + 14, " Version %d.%d", &major, &minor);
    build_cells(r, m, conn, nconn, off, typ, nc, NULL, major < 5 || (major == 5 && minor < 1), &w);
  }
  free(conn); free(off); free(typ);
  return r->rc;
}

int hv_vtk_cell_type(int vtk_type, int npts, int *gmsh_type, int *basis, int *perm) {
  const hv__vtk_type *vt;
  int k;
  if (npts < 1) return HV_EINVAL;
  vt = npts <= 255 ? vtk_find(vtk_type, npts) : NULL;
  if (!vt || !vt->npts) return HV_EUNSUPPORTED; /* no table: the reader skips these */
  if (gmsh_type) *gmsh_type = vt->gmsh;
  if (basis) *basis = vt->basis;
  if (perm) for (k = 0; k < npts; k++) perm[k] = vt->perm[k];
  return 0;
}

int hv_read_vtk(const char *path, hv_mesh *m, char *err, size_t errlen) {
  return hv__read_file(path, m, err, errlen, hv__read_vtk_buf, NULL);
}

int hv__read_vtk_buf(const char *path, char *buf, size_t len, hv_mesh *m, char *err, size_t errlen) {
  vr_t r;
  size_t i = 0;
  memset(m, 0, sizeof *m);
  memset(&r, 0, sizeof r);
  r.path = path; r.err = err; r.errlen = errlen;
  if (err && errlen) err[0] = 0;
  r.buf = buf; r.len = len;
  /* as hv_detect_format: a byte-order mark and blank lines may come first */
  if (len >= 3 && !memcmp(buf, "\xEF\xBB\xBF", 3)) i = 3;
  while (i < len && is_ws(buf[i])) i++;
  if (len - i >= 14 && !memcmp(buf + i, "# vtk DataFile", 14)) read_legacy(&r, m, buf + i);
  else if (find(buf, buf + len, "<VTKFile")) read_vtu(&r, m);
  else vfail(&r, NULL, "neither a legacy VTK file nor a VTK XML file");
  if (r.rc) { hv_mesh_free(m); return r.rc; }
  finish(m);
  return 0;
}
