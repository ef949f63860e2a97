/* Reader of VTK unstructured grids: XML .vtu (ascii or inline base64 binary
 * DataArrays, no compression) and legacy ASCII .vtk.  Cells are translated to
 * the Gmsh element of the same shape and order with the permutations of
 * vtk_gen.c, so the rest of hovalid sees a Gmsh-ordered mesh. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <stdarg.h>
#include <errno.h>
#include <stdint.h>
#include <sys/stat.h>
#include "internal.h"

typedef struct {
  const char *path;
  char *buf; size_t len;
  char *err; size_t errlen;
  int rc;
} vr_t;

static long line_of(const vr_t *r, const char *at) {
  long l = 1;
  const char *p;
  for (p = r->buf; p < at && p < r->buf + r->len; p++) if (*p == '\n') l++;
  return l;
}

static int vfail(vr_t *r, const char *at, const char *fmt, ...) {
  if (r->rc) return r->rc;
  if (r->err && r->errlen) {
    va_list ap;
    int n = snprintf(r->err, r->errlen, "%s:%ld: ", r->path, at ? line_of(r, at) : 1L);
    va_start(ap, fmt);
    if (n >= 0 && (size_t)n < r->errlen) vsnprintf(r->err + n, r->errlen - (size_t)n, fmt, ap);
    va_end(ap);
  }
  return r->rc = HV_EFORMAT;
}

/* ---- the mesh being built --------------------------------------------------- */

static const hv__vtk_type *vtk_find(int type, int npts) {
  int i;
  for (i = 0; i < hv__vtk_ntypes; i++)
    if (hv__vtk_types[i].vtk == type && (hv__vtk_types[i].npts == npts || hv__vtk_types[i].npts == 0))
      return &hv__vtk_types[i];
  return NULL;
}

/* cells -> Gmsh elements; conn: VTK point ids; off: npts per cell via offsets */
static int build_cells(vr_t *r, hv_mesh *m, const int64_t *conn, const int64_t *off, const int64_t *types,
                       size_t ncell, const int64_t *hod, const char *at) {
  size_t c, total = ncell ? (size_t)off[ncell - 1] : 0, k;
  m->nelem = ncell;
  m->gmsh_type = malloc(sizeof(int) * (ncell + 1));
  m->tag = malloc(sizeof(int64_t) * (ncell + 1));
  m->conn_ptr = malloc(sizeof(size_t) * (ncell + 1));
  m->conn = malloc(sizeof(size_t) * (total + 1));
  m->basis = malloc(sizeof(int) * (ncell + 1));
  if (!m->gmsh_type || !m->tag || !m->conn_ptr || !m->conn || !m->basis) return r->rc = HV_ENOMEM;
  m->conn_ptr[0] = 0;
  for (c = 0; c < ncell; c++) {
    size_t b = c ? (size_t)off[c - 1] : 0, e = (size_t)off[c], n = e - b;
    if (off[c] < (c ? off[c - 1] : 0) || e > total) return vfail(r, at, "cell %zu: offsets decrease or exceed the connectivity", c + 1);
    for (k = b; k < e; k++)
      if (conn[k] < 0 || (size_t)conn[k] >= m->nnodes)
        return vfail(r, at, "cell %zu refers to point %lld of %zu", c + 1, (long long)conn[k], m->nnodes);
    const hv__vtk_type *vt = vtk_find((int)types[c], (int)n);
    m->tag[c] = (int64_t)c + 1;
    m->basis[c] = HV_LAGRANGE;
    if (vt && vt->npts && hod) { /* non-uniform degrees: not supported, skipped */
      const int64_t *d = hod + 3 * c;
      int dim = 0;
      hv_gmsh_type_info(vt->gmsh, &dim, NULL, NULL);
      if ((dim >= 2 && d[0] != d[1]) || (dim == 3 && vt->vtk != 73 && vt->vtk != 80 && d[0] != d[2])) vt = NULL;
    }
    if (vt && vt->npts) {
      m->gmsh_type[c] = vt->gmsh;
      m->basis[c] = vt->basis;
      for (k = 0; k < n; k++) m->conn[b + vt->perm[k]] = (size_t)conn[b + k];
    } else {
      m->gmsh_type[c] = vt ? vt->gmsh : -(int)types[c]; /* kept, skipped and counted */
      for (k = 0; k < n; k++) m->conn[b + k] = (size_t)conn[b + k];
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

/* value of attribute name in the tag starting at t (up to '>'), copied to out */
static int attr(const char *t, const char *name, char *out, size_t n) {
  const char *end = strchr(t, '>'), *p = t;
  size_t l = strlen(name);
  while (p && end && p < end) {
    p = strstr(p, name);
    if (!p || p >= end) return 0;
    if ((p[-1] == ' ' || p[-1] == '\n' || p[-1] == '\t') && p[l] == '=' && (p[l + 1] == '"' || p[l + 1] == '\'')) {
      char q = p[l + 1];
      const char *v = p + l + 2, *e = strchr(v, q);
      if (!e) return 0;
      size_t k = (size_t)(e - v) < n - 1 ? (size_t)(e - v) : n - 1;
      memcpy(out, v, k); out[k] = 0;
      return 1;
    }
    p += l;
  }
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

/* decode base64 between p and e into a new buffer */
static unsigned char *b64(const char *p, const char *e, size_t *n) {
  unsigned char *o = malloc((size_t)(e - p) * 3 / 4 + 4);
  size_t k = 0;
  unsigned v = 0;
  int bits = 0;
  if (!o) return NULL;
  for (; p < e; p++) {
    int d = b64val((unsigned char)*p);
    if (*p == '=') break;
    if (d < 0) continue; /* white space */
    v = (v << 6) | (unsigned)d; bits += 6;
    if (bits >= 8) { bits -= 8; o[k++] = (unsigned char)(v >> bits); v &= (1u << bits) - 1; }
  }
  *n = k;
  return o;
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

/* read the DataArray whose tag starts at t: n values into out (doubles) */
static int data_array(vr_t *r, const char *t, size_t n, double *out, int header64) {
  char type[32], fmt[32] = "ascii";
  vtype_t vt;
  const char *body = strchr(t, '>'), *end;
  size_t i;
  if (!body) return vfail(r, t, "unterminated DataArray tag");
  if (body[-1] == '/') return n ? vfail(r, t, "empty DataArray, %zu values expected", n) : 0;
  body++;
  end = strstr(body, "</DataArray>");
  if (!end) return vfail(r, t, "DataArray without </DataArray>");
  if (!attr(t, "type", type, sizeof type) || !vtype(type, &vt)) return vfail(r, t, "DataArray without a known type");
  attr(t, "format", fmt, sizeof fmt);
  if (!strcmp(fmt, "ascii")) {
    const char *p = body;
    for (i = 0; i < n; i++) {
      while (p < end && strchr(" \t\r\n", *p)) p++;
      const char *s = p;
      while (p < end && !strchr(" \t\r\n", *p)) p++;
      if (s == p) return vfail(r, s, "DataArray holds %zu values, %zu expected", i, n);
      if (!hv__parse_double(s, (size_t)(p - s), &out[i])) return vfail(r, s, "not a number: '%.*s'", (int)(p - s < 40 ? p - s : 40), s);
    }
    return 0;
  }
  if (!strcmp(fmt, "binary")) {
    size_t nb, hb = header64 ? 8 : 4;
    unsigned char *raw = b64(body, end, &nb);
    if (!raw) return r->rc = HV_ENOMEM;
    uint64_t len = 0;
    if (nb >= hb) { if (header64) memcpy(&len, raw, 8); else { uint32_t l32; memcpy(&l32, raw, 4); len = l32; } }
    if (nb < hb || len < (uint64_t)n * (uint64_t)vt.size || nb - hb < (size_t)n * (size_t)vt.size) {
      free(raw);
      return vfail(r, body, "binary DataArray holds fewer than the %zu values expected", n);
    }
    for (i = 0; i < n; i++) out[i] = get_num(raw + hb + i * (size_t)vt.size, vt);
    free(raw);
    return 0;
  }
  return vfail(r, t, "DataArray format '%s' is not supported (ascii and inline binary are)", fmt);
}

/* the first <DataArray ... Name="name"> inside [from, to) (name NULL: the first one) */
static const char *find_array(const char *from, const char *to, const char *name) {
  const char *p = from;
  char nm[128];
  while ((p = strstr(p, "<DataArray")) && p < to) {
    if (!name || (attr(p, "Name", nm, sizeof nm) && !strcmp(nm, name))) return p;
    p += 10;
  }
  return NULL;
}

static int read_vtu(vr_t *r, hv_mesh *m) {
  char v[128];
  const char *vf = strstr(r->buf, "<VTKFile"), *piece, *sec, *secend;
  int header64 = 0;
  size_t np, nc, i;
  if (!vf) return vfail(r, NULL, "no <VTKFile> element");
  if (attr(vf, "type", v, sizeof v) && strcmp(v, "UnstructuredGrid")) return vfail(r, vf, "VTKFile type '%s': only UnstructuredGrid is read", v);
  if (attr(vf, "compressor", v, sizeof v) && v[0]) return vfail(r, vf, "compressed .vtu files (%s) are not supported: write them uncompressed", v);
  if (attr(vf, "byte_order", v, sizeof v) && strcmp(v, "LittleEndian")) return vfail(r, vf, "byte order %s is not supported", v);
  if (attr(vf, "header_type", v, sizeof v)) header64 = !strcmp(v, "UInt64");
  if (strstr(r->buf, "<AppendedData")) return vfail(r, strstr(r->buf, "<AppendedData"), "appended data is not supported: write DataArrays inline (ascii or binary)");
  piece = strstr(vf, "<Piece");
  if (!piece) return vfail(r, vf, "no <Piece>");
  if (strstr(piece + 6, "<Piece")) return vfail(r, strstr(piece + 6, "<Piece"), "several pieces are not supported");
  if (!attr(piece, "NumberOfPoints", v, sizeof v)) return vfail(r, piece, "Piece without NumberOfPoints");
  np = strtoull(v, NULL, 10);
  if (!attr(piece, "NumberOfCells", v, sizeof v)) return vfail(r, piece, "Piece without NumberOfCells");
  nc = strtoull(v, NULL, 10);
  if (np > r->len || nc > r->len) return vfail(r, piece, "implausible point or cell count");
  m->nnodes = np;
  m->xyz = malloc(sizeof(double) * 3 * (np + 1));
  if (!m->xyz) return r->rc = HV_ENOMEM;
  sec = strstr(piece, "<Points");
  if (!sec) return vfail(r, piece, "no <Points>");
  const char *pa = find_array(sec, r->buf + r->len, NULL);
  if (!pa || data_array(r, pa, 3 * np, m->xyz, header64)) return r->rc ? r->rc : vfail(r, sec, "no points DataArray");
  sec = strstr(piece, "<Cells");
  if (!sec) return vfail(r, piece, "no <Cells>");
  secend = strstr(sec, "</Cells>");
  if (!secend) return vfail(r, sec, "no </Cells>");
  double *offd = malloc(sizeof(double) * (nc + 1)), *typd = malloc(sizeof(double) * (nc + 1)), *hodd = NULL;
  double *connd = NULL, *wd = NULL;
  int64_t *conn = NULL, *off = NULL, *typ = NULL, *hod = NULL;
  if (!offd || !typd) { free(offd); free(typd); return r->rc = HV_ENOMEM; }
  const char *ca = find_array(sec, secend, "connectivity"), *oa = find_array(sec, secend, "offsets"),
             *ta = find_array(sec, secend, "types");
  if (!ca || !oa || !ta) { vfail(r, sec, "Cells needs DataArrays named connectivity, offsets and types"); goto out; }
  if (data_array(r, oa, nc, offd, header64) || data_array(r, ta, nc, typd, header64)) goto out;
  size_t total = nc ? (size_t)offd[nc - 1] : 0;
  if (nc && !(offd[nc - 1] >= 0 && offd[nc - 1] <= 1e12)) { vfail(r, oa, "bad offsets"); goto out; }
  connd = malloc(sizeof(double) * (total + 1));
  conn = malloc(sizeof(int64_t) * (total + 1)); off = malloc(sizeof(int64_t) * (nc + 1)); typ = malloc(sizeof(int64_t) * (nc + 1));
  if (!connd || !conn || !off || !typ) { r->rc = HV_ENOMEM; goto out; }
  if (data_array(r, ca, total, connd, header64)) goto out;
  for (i = 0; i < total; i++) conn[i] = (int64_t)connd[i];
  for (i = 0; i < nc; i++) { off[i] = (int64_t)offd[i]; typ[i] = (int64_t)typd[i]; }
  /* optional: HigherOrderDegrees (cell data), RationalWeights (point data) */
  const char *cd = strstr(piece, "<CellData");
  if (cd && attr(cd, "HigherOrderDegrees", v, sizeof v)) {
    const char *ha = find_array(cd, r->buf + r->len, v);
    if (!ha) { vfail(r, cd, "no cell DataArray named '%s' (HigherOrderDegrees)", v); goto out; }
    hodd = malloc(sizeof(double) * 3 * (nc + 1)); hod = malloc(sizeof(int64_t) * 3 * (nc + 1));
    if (!hodd || !hod) { r->rc = HV_ENOMEM; goto out; }
    if (data_array(r, ha, 3 * nc, hodd, header64)) goto out;
    for (i = 0; i < 3 * nc; i++) hod[i] = (int64_t)hodd[i];
  }
  if (build_cells(r, m, conn, off, typ, nc, hod, sec)) goto out;
  const char *pd = strstr(piece, "<PointData");
  if (pd && attr(pd, "RationalWeights", v, sizeof v)) {
    const char *wa = find_array(pd, r->buf + r->len, v);
    if (!wa) { vfail(r, pd, "no point DataArray named '%s' (RationalWeights)", v); goto out; }
    wd = malloc(sizeof(double) * (np + 1));
    if (!wd) { r->rc = HV_ENOMEM; goto out; }
    if (data_array(r, wa, np, wd, header64)) goto out;
    m->weights = wd; wd = NULL;
  }
out:
  free(offd); free(typd); free(hodd); free(connd); free(wd); free(conn); free(off); free(typ); free(hod);
  return r->rc;
}

/* ---- legacy ASCII ------------------------------------------------------------ */

typedef struct { vr_t *r; char *p; } lg_t;

static char *ltok(lg_t *L) {
  char *e = L->r->buf + L->r->len;
  while (L->p < e && strchr(" \t\r\n", *L->p)) L->p++;
  if (L->p >= e) return NULL;
  return L->p;
}

static int lnum(lg_t *L, double *v, const char *what) {
  char *t = ltok(L), *s;
  if (!t) return vfail(L->r, L->p, "unexpected end of file: expected %s", what);
  s = t;
  while (L->p < L->r->buf + L->r->len && !strchr(" \t\r\n", *L->p)) L->p++;
  if (!hv__parse_double(s, (size_t)(L->p - s), v)) return vfail(L->r, s, "expected %s, found '%.*s'", what, (int)(L->p - s < 40 ? L->p - s : 40), s);
  return 0;
}

static int lword(lg_t *L, const char *w) {
  char *t = ltok(L);
  size_t n = strlen(w);
  if (t && !strncmp(t, w, n) && (t[n] == 0 || strchr(" \t\r\n", t[n]))) { L->p += n; return 1; }
  return 0;
}

static int read_legacy(vr_t *r, hv_mesh *m) {
  lg_t L = {r, r->buf};
  char *nl = strchr(r->buf, '\n');
  double v;
  size_t np = 0, nc = 0, i, k;
  int64_t *conn = NULL, *off = NULL, *typ = NULL;
  if (!nl || !(nl = strchr(nl + 1, '\n'))) return vfail(r, NULL, "truncated header");
  L.p = nl + 1; /* past the version line and the title */
  if (!lword(&L, "ASCII")) return vfail(r, L.p, "only ASCII legacy VTK files are read (found %.10s)", L.p);
  if (!lword(&L, "DATASET") || !lword(&L, "UNSTRUCTURED_GRID")) return vfail(r, L.p, "expected DATASET UNSTRUCTURED_GRID");
  while (ltok(&L)) {
    if (lword(&L, "POINTS")) {
      if (lnum(&L, &v, "the number of points")) break;
      np = (size_t)v;
      if (np > r->len) { vfail(r, L.p, "implausible number of points"); break; }
      ltok(&L); while (L.p < r->buf + r->len && !strchr(" \t\r\n", *L.p)) L.p++; /* the data type */
      m->nnodes = np;
      m->xyz = malloc(sizeof(double) * 3 * (np + 1));
      if (!m->xyz) { r->rc = HV_ENOMEM; break; }
      for (i = 0; i < 3 * np; i++) if (lnum(&L, &m->xyz[i], "a coordinate")) break;
    } else if (lword(&L, "CELLS")) {
      double a, b;
      if (lnum(&L, &a, "the number of cells") || lnum(&L, &b, "the size of the cell list")) break;
      if (lword(&L, "OFFSETS")) { vfail(r, L.p, "the VTK 5.1 legacy layout (OFFSETS/CONNECTIVITY) is not supported; use .vtu"); break; }
      nc = (size_t)a;
      if (nc > r->len || b > (double)r->len) { vfail(r, L.p, "implausible cell counts"); break; }
      conn = malloc(sizeof(int64_t) * ((size_t)b + 1)); off = malloc(sizeof(int64_t) * (nc + 1));
      if (!conn || !off) { r->rc = HV_ENOMEM; break; }
      size_t pos = 0;
      for (i = 0; i < nc && !r->rc; i++) {
        double n;
        if (lnum(&L, &n, "a cell size")) break;
        if (n < 0 || pos + (size_t)n + i + 1 > (size_t)b) { vfail(r, L.p, "cell %zu overflows the cell list", i + 1); break; }
        for (k = 0; k < (size_t)n; k++) { double id; if (lnum(&L, &id, "a point id")) break; conn[pos++] = (int64_t)id; }
        off[i] = (int64_t)pos;
      }
    } else if (lword(&L, "CELL_TYPES")) {
      double n;
      if (lnum(&L, &n, "the number of cell types")) break;
      if ((size_t)n != nc) { vfail(r, L.p, "CELL_TYPES %zu differs from CELLS %zu", (size_t)n, nc); break; }
      typ = malloc(sizeof(int64_t) * (nc + 1));
      if (!typ) { r->rc = HV_ENOMEM; break; }
      for (i = 0; i < nc; i++) { double t; if (lnum(&L, &t, "a cell type")) break; typ[i] = (int64_t)t; }
    } else {
      break; /* POINT_DATA, CELL_DATA, ...: not needed */
    }
    if (r->rc) break;
  }
  if (!r->rc && (!m->xyz || !conn || !typ)) vfail(r, L.p, "needs POINTS, CELLS and CELL_TYPES");
  if (!r->rc) build_cells(r, m, conn, off, typ, nc, NULL, L.p);
  free(conn); free(off); free(typ);
  return r->rc;
}

int hv_read_vtk(const char *path, hv_mesh *m, char *err, size_t errlen) {
  char *buf;
  size_t len;
  int e;
  if (!m) return HV_EINVAL;
  memset(m, 0, sizeof *m);
  if (err && errlen) err[0] = 0;
  if ((e = hv__load_file(path, &buf, &len, err, errlen))) return e;
  e = hv__read_vtk_buf(path, buf, len, m, err, errlen);
  free(buf);
  return e;
}

int hv__read_vtk_buf(const char *path, char *buf, size_t len, hv_mesh *m, char *err, size_t errlen) {
  vr_t r;
  memset(m, 0, sizeof *m);
  memset(&r, 0, sizeof r);
  r.path = path; r.err = err; r.errlen = errlen;
  if (err && errlen) err[0] = 0;
  r.buf = buf; r.len = len;
  if (!strncmp(r.buf, "# vtk DataFile", 14)) read_legacy(&r, m);
  else if (strstr(r.buf, "<VTKFile")) read_vtu(&r, m);
  else vfail(&r, NULL, "neither a legacy VTK file nor a VTK XML file");
  if (r.rc) { hv_mesh_free(m); return r.rc; }
  finish(m);
  return 0;
}
