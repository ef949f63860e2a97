/* Reader of Exodus II files (netCDF classic, 64-bit offset or netCDF-4/HDF5)
 * through Debian's Exodus library (libexodusii-dev, 6.02, which reads no
 * netCDF-4/HDF5 files: hv_read_mesh sends only netCDF classic ones here, and
 * this reader refuses HDF5 ones before the library prints about them): hovalid reads what
 * the Exodus library reads, not what we guess it writes.  Element blocks whose
 * element is a Gmsh type hovalid certifies become that type, nodes permuted
 * from the Exodus order (the Exodus II manual, Schoof & Yarberry, SAND92-2137,
 * "element types"; seacas's element documentation gives the same) to Gmsh's;
 * the others are kept, skipped and counted by Exodus topology name
 * (gmsh_type = -(HV_EXODUS_TYPE0 + k), hv_exodus_type_name()).
 *
 * The library reads the file from its path: the bytes hv__load_file read serve
 * for detection and for the memory bound below; standard input is written to a
 * temporary file first.  Hostile input: every count the file claims is
 * checked against the file's size before anything is allocated for it (a
 * netCDF classic file stores every value uncompressed: count * bytes <= size),
 * node indices against the node count (not finite coordinates are kept: their
 * elements are undecided, nonfinite, as in every format), each
 * block's node count against its topology. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <stdarg.h>
#include <stdint.h>
#include <ctype.h>
#include <math.h>
#include <unistd.h>
#include "internal.h"
#ifdef HV_HAVE_EXODUS
#include <exodusII.h>
#include <dlfcn.h>
#include <pthread.h>
#endif

/* Exodus topologies: base name (upper case, as the file names it without its
 * node count), aliases, dimension (0: not a volume or face element hovalid
 * knows), the node counts Exodus elements of it have (0-terminated; none: any)
 * and, per count, the Gmsh type of the same element (0: none) with the
 * permutation perm[k] = Gmsh node of Exodus node k (NULL: the same order). */
typedef struct {
  int nodes, gmsh;
  const unsigned char *perm;
} exo_count;
typedef struct {
  const char *name, *alias[3];
  int dim;
  exo_count count[12];
} exo_topo;

/* TETRA10: Exodus edges 5-10 are 12, 23, 31, 14, 24, 34 (1-based); Gmsh's 4-9
 * are 01, 12, 20, 30, 32, 31: the last two swapped */
static const unsigned char P_TET10[10] = {0, 1, 2, 3, 4, 5, 6, 7, 9, 8};
/* HEX20: Exodus 9-20 are the bottom edges 12 23 34 41, the vertical ones 15 26
 * 37 48, the top ones 56 67 78 85; Gmsh's 8-19 are 01 03 04 12 15 23 26 37 45
 * 47 56 67 */
static const unsigned char P_HEX20[20] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 11, 13, 9, 10, 12, 14, 15, 16, 18, 19, 17};
/* HEX27: the HEX20 edges, then 21 the centre, 22-27 the face centres of
 * faces -z (1432), +z (5678), -x (1584), +x (2376), -y (1265), +y (3487);
 * Gmsh's 20-25 are -z, -y, -x, +x, +y, +z and 26 the centre */
static const unsigned char P_HEX27[27] = {0,  1,  2,  3,  4,  5,  6,  7,  8,  11, 13, 9,  10, 12,
                                          14, 15, 16, 18, 19, 17, 26, 20, 25, 22, 23, 21, 24};
/* WEDGE15: Exodus 7-15 are 12 23 31, 14 25 36, 45 56 64; Gmsh's 6-14 are 01 02
 * 03 12 14 25 34 35 45 */
static const unsigned char P_WEDGE15[15] = {0, 1, 2, 3, 4, 5, 6, 9, 7, 8, 10, 11, 12, 14, 13};
/* WEDGE18: then the quadrilateral face centres 1254, 2365, 3146; Gmsh's 15-17
 * are 0143, 0253, 1254 */
static const unsigned char P_WEDGE18[18] = {0, 1, 2, 3, 4, 5, 6, 9, 7, 8, 10, 11, 12, 14, 13, 15, 17, 16};

/* PYRAMID13: Exodus 6-13 (shards' Pyramid<13>, libMesh's Pyramid13) are the
 * edges 12 23 34 41 15 25 35 45; Gmsh's 5-12 are 01 03 04 12 14 23 24 34.  The
 * element is Bedrosian's rational serendipity pyramid (libMesh's
 * fe_lagrange_shape_3D.C and Intrepid2's HGRAD_PYR_I2, the finite element codes
 * that write and read PYRAMID13), whose 13 functions are Gmsh's type 19's:
 * equal to 3e-16 at random points (gmsh.model.mesh.getBasisFunctions).  VTK's
 * Exodus reader makes it a VTK_QUADRATIC_PYRAMID, which is another element
 * (HV_VTK_SERENDIPITY): hovalid takes the element of the codes that compute
 * with it. */
static const unsigned char P_PYRAMID13[13] = {0, 1, 2, 3, 4, 5, 8, 10, 6, 7, 9, 11, 12};

/* Not mapped (a different element, or none hovalid certifies): TRI7, TETRA14,
 * TETRA15 (P2 with face/centre bubbles), TRI4, QUAD5, TETRA8, HEX9 (extra
 * centre or face nodes), PYRAMID14 (Exodus defines no shape functions for it
 * and its users differ: not known to be Gmsh's Bergot pyramid), the cubic and
 * higher ones. */
static const exo_topo topos[] = {
  {"TRI", {"TRIANGLE", NULL}, 2, {{3, 2, NULL}, {4, 0, NULL}, {6, 9, NULL}, {7, 0, NULL}, {9, 0, NULL}, {13, 0, NULL}}},
  {"QUAD", {"QUADRILATERAL", NULL}, 2,
   {{4, 3, NULL}, {5, 0, NULL}, {8, 16, NULL}, {9, 10, NULL}, {12, 0, NULL}, {16, 0, NULL}}},
  {"TETRA", {"TET", "TETRAHEDRON", NULL}, 3,
   {{4, 4, NULL}, {5, 0, NULL}, {8, 0, NULL}, {10, 11, P_TET10}, {11, 0, NULL}, {14, 0, NULL}, {15, 0, NULL},
    {16, 0, NULL}, {40, 0, NULL}}},
  {"HEX", {"HEXAHEDRON", NULL}, 3,
   {{8, 5, NULL}, {9, 0, NULL}, {16, 0, NULL}, {20, 17, P_HEX20}, {27, 12, P_HEX27}, {32, 0, NULL}, {64, 0, NULL}}},
  {"WEDGE", {NULL}, 3,
   {{6, 6, NULL}, {12, 0, NULL}, {15, 18, P_WEDGE15}, {16, 0, NULL}, {18, 13, P_WEDGE18}, {20, 0, NULL},
    {21, 0, NULL}, {24, 0, NULL}, {52, 0, NULL}}},
  {"PYRAMID", {"PYRA", NULL}, 3, {{5, 7, NULL}, {13, 19, P_PYRAMID13}, {14, 0, NULL}, {18, 0, NULL}, {19, 0, NULL}}},
  /* lower-dimensional or not finite elements of a shape: skipped, any count */
  {"SHELL", {"TRISHELL", "QUADSHELL", NULL}, 0, {{0, 0, NULL}}},
  {"BEAM", {"BAR", "TRUSS", NULL}, 0, {{0, 0, NULL}}},
  {"ROD", {"EDGE", "STRAIGHT", NULL}, 0, {{0, 0, NULL}}},
  {"SPHERE", {"CIRCLE", "POINT", NULL}, 0, {{0, 0, NULL}}},
  {"NSIDED", {"NFACED", "SUPERELEMENT", NULL}, 0, {{0, 0, NULL}}},
  {"HEXSHELL", {NULL}, 0, {{0, 0, NULL}}},
  {"BEX", {NULL}, 0, {{0, 0, NULL}}}, /* libMesh's Bezier extraction elements, BEX_QUAD... */
  {"NULL", {NULL}, 0, {{0, 0, NULL}}} /* a block of no elements */
};
#define NTOPO (int)(sizeof topos / sizeof topos[0])
#define NCOUNT 12

/* The names of skipped elements: one per (topology, count) slot. */
static const char *const names[NTOPO][NCOUNT] = {
  {"TRI3", "TRI4", "TRI6", "TRI7", "TRI9", "TRI13"},
  {"QUAD4", "QUAD5", "QUAD8", "QUAD9", "QUAD12", "QUAD16"},
  {"TETRA4", "TETRA5", "TETRA8", "TETRA10", "TETRA11", "TETRA14", "TETRA15", "TETRA16", "TETRA40"},
  {"HEX8", "HEX9", "HEX16", "HEX20", "HEX27", "HEX32", "HEX64"},
  {"WEDGE6", "WEDGE12", "WEDGE15", "WEDGE16", "WEDGE18", "WEDGE20", "WEDGE21", "WEDGE24", "WEDGE52"},
  {"PYRAMID5", "PYRAMID13", "PYRAMID14", "PYRAMID18", "PYRAMID19"},
  {"SHELL"}, {"BEAM"}, {"ROD"}, {"SPHERE"}, {"NSIDED"}, {"HEXSHELL"}, {"BEX"}, {"NULL"}};

const char *hv_exodus_type_name(int gmsh_type, int *lower) {
  int k = -gmsh_type - HV_EXODUS_TYPE0, t, c;
  if (lower) *lower = 0;
  if (gmsh_type > -HV_EXODUS_TYPE0 || k >= NTOPO * NCOUNT) return NULL;
  t = k / NCOUNT; c = k % NCOUNT;
  if (!names[t][c]) return NULL;
  if (lower) *lower = topos[t].dim == 0;
  return names[t][c];
}

#ifndef HV_HAVE_EXODUS
int hv_have_exodus(void) { return 0; }
int hv__read_exodus(const char *path, char *buf, size_t len, hv_mesh *m, char *err, size_t errlen) {
  memset(m, 0, sizeof *m);
  if (err && errlen) err[0] = 0;
  if (err && errlen && len >= 4 && !memcmp(buf, "CDF", 3)) /* an HDF5 file may be another format's */
    snprintf(err, errlen, "%s: this looks like a netCDF file (Exodus II?), but hovalid was built without Exodus "
             "support (make EXODUS=1 with libexodusii-dev)", path);
  return HV_EUNSUPPORTED;
}
#else
int hv_have_exodus(void) { return 1; }

/* The Exodus library is loaded when the first Exodus file is read, not
 * linked: it brings 50 shared libraries (netCDF, HDF5, MPI, curl...) whose
 * loading cost every run of the tool 10-50 ms, twice with passive_wait's
 * restart (tests/cli_test.sh took 66 s linked, against 21 s without).  Its
 * header gives the prototypes; the calls below go through these pointers.
 * The library is not thread-safe (exerrval is a global): one reader at a
 * time. */
#define HV__EXO_SONAME "libexoIIv2c.so.5"
static struct {
  __typeof__(ex_open_int) *open_int;
  __typeof__(ex_opts) *opts;
  __typeof__(ex_close) *close;
  __typeof__(ex_set_int64_status) *set_int64_status;
  __typeof__(ex_get_init_ext) *get_init_ext;
  __typeof__(ex_get_coord) *get_coord;
  __typeof__(ex_get_ids) *get_ids;
  __typeof__(ex_get_block) *get_block;
  __typeof__(ex_get_conn) *get_conn;
  __typeof__(ex_get_id_map) *get_id_map;
  int *errval;
} X;
static char x_err[256];
static pthread_once_t x_once = PTHREAD_ONCE_INIT;
static pthread_mutex_t x_lock = PTHREAD_MUTEX_INITIALIZER;
static void x_load(void) {
  void *h = dlopen(HV__EXO_SONAME, RTLD_NOW | RTLD_LOCAL);
  const char *miss = NULL;
  if (!h) h = dlopen("libexoIIv2c.so", RTLD_NOW | RTLD_LOCAL);
  if (!h) { const char *d = dlerror(); snprintf(x_err, sizeof x_err, "%s", d ? d : HV__EXO_SONAME); return; }
#define X_SYM(f, n) do { if (!miss && !(*(void **)&X.f = dlsym(h, n))) miss = n; } while (0)
  X_SYM(open_int, "ex_open_int"); X_SYM(opts, "ex_opts"); X_SYM(close, "ex_close");
  X_SYM(set_int64_status, "ex_set_int64_status"); X_SYM(get_init_ext, "ex_get_init_ext");
  X_SYM(get_coord, "ex_get_coord"); X_SYM(get_ids, "ex_get_ids"); X_SYM(get_block, "ex_get_block");
  X_SYM(get_conn, "ex_get_conn"); X_SYM(get_id_map, "ex_get_id_map"); X_SYM(errval, "exerrval");
#undef X_SYM
  if (miss) { snprintf(x_err, sizeof x_err, "%s has no %s", HV__EXO_SONAME, miss); X.open_int = NULL; }
}
#define ex_open_int (*X.open_int)
#define ex_opts (*X.opts)
#define ex_close (*X.close)
#define ex_set_int64_status (*X.set_int64_status)
#define ex_get_init_ext (*X.get_init_ext)
#define ex_get_coord (*X.get_coord)
#define ex_get_ids (*X.get_ids)
#define ex_get_block (*X.get_block)
#define ex_get_conn (*X.get_conn)
#define ex_get_id_map (*X.get_id_map)
#undef exerrval
#define exerrval (*X.errval)

typedef struct {
  const char *path;
  char *err; size_t errlen;
  int rc;
  int hdf5; /* the file is HDF5 (netCDF-4, or another format's) */
  /* The value counts of the variables the library reads into hovalid's
   * arrays, from the header walk (UINT64_MAX: absent): the library sizes
   * each read by the variable's own dimensions, not by the counts it
   * reports (num_nodes, num_el_in_blk...), so a variable on other
   * dimensions overflowed the buffer (found by fuzz_exodus).  coord: coordx,
   * coordy, coordz, coord; conn[k - 1]: connect<k>, k <= nconn. */
  uint64_t coord[4], prop, map, *conn;
  size_t nconn;
} xr_t;

static int xfail(xr_t *r, int rc, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  hv__vfail(&r->rc, rc, r->err, r->errlen, r->path, 0, fmt, ap);
  va_end(ap);
  return r->rc;
}

/* A topology name, as the file gives it: base (letters, '_'), then digits.
 * Returns the slot k (topology * NCOUNT + count) and, for a mapped element,
 * *ct; -1 with a message for an unknown name or a node count that no element
 * of the topology has (or that its digits contradict). */
static int classify(xr_t *r, const char *blk, const char *topo, int64_t npe, const exo_count **ct) {
  char up[64], show[48];
  size_t n = 0, i, nd;
  int t, c, a;
  long digits = -1;
  *ct = NULL;
  while (topo[n] && n < sizeof up - 1) { up[n] = (char)toupper((unsigned char)topo[n]); n++; }
  while (n && up[n - 1] == ' ') n--; /* Fortran-style blank padding */
  up[n] = 0;
  for (i = 0; i < n && i < 40; i++) show[i] = up[i] >= 0x20 && up[i] < 0x7f ? up[i] : '?';
  show[i] = 0;
  for (nd = n; nd > 0 && isdigit((unsigned char)up[nd - 1]); nd--) {}
  if (nd < n && n - nd < 6) digits = atol(up + nd);
  for (t = 0; t < NTOPO; t++) {
    const exo_topo *tp = &topos[t];
    size_t bl = strlen(tp->name);
    int hit = tp->count[0].nodes == 0 ? !strncmp(up, tp->name, bl) : (nd == bl && !memcmp(up, tp->name, bl));
    for (a = 0; !hit && a < 3 && tp->alias[a]; a++) {
      bl = strlen(tp->alias[a]);
      hit = tp->count[0].nodes == 0 ? !strncmp(up, tp->alias[a], bl) : (nd == bl && !memcmp(up, tp->alias[a], bl));
    }
    if (!hit) continue;
    if (tp->count[0].nodes == 0) return t * NCOUNT; /* any count */
    if (digits >= 0 && digits != npe)
      return xfail(r, HV_EFORMAT, "%s: topology '%s' with %lld nodes per element", blk, show, (long long)npe), -1;
    for (c = 0; c < NCOUNT && tp->count[c].nodes; c++)
      if (tp->count[c].nodes == npe) {
        if (tp->count[c].gmsh) *ct = &tp->count[c];
        return t * NCOUNT + c;
      }
    return xfail(r, HV_EFORMAT, "%s: %lld nodes per element, but no Exodus %s element has that many", blk,
                 (long long)npe, tp->name), -1;
  }
  return xfail(r, HV_EFORMAT, "%s: unknown element topology '%s'", blk, show), -1;
}

/* a netCDF status (exerrval) in words, for the common ones */
static const char *nc_word(int e) {
  switch (e) {
  case -51: return "not a netCDF file, or a truncated one";
  case -101: return "HDF5 error";
  case -43: return "an attribute is missing";
  case -49: return "a variable is missing";
  case -40: return "an index is out of range (truncated or inconsistent file)";
  case -36: return "invalid data (a truncated or malformed file)";
  default: return "the netCDF library refused it";
  }
}

/* The netCDF library trusts a classic file's header: a truncated file's
 * missing values read as zeros (or fill values) without a word, and a name or
 * attribute length of 2^31 is allocated before anything checks it against
 * the file (a 1.4 kB file made libnetcdf allocate 3.7 GB: found by
 * tools/fuzz/fuzz_exodus.c).  So hovalid walks the header first (CDF-1, CDF-2
 * 64-bit offsets, CDF-5 64-bit counts), every length bounded by the bytes
 * left, and refuses a header it cannot follow to its end, and a file shorter
 * than the end of any variable's data.  Memory: the dimension lengths, at
 * most one per 8 header bytes. */
typedef struct { const unsigned char *p, *e; int v; int bad; } cdf_t;
static uint64_t cdf_u(cdf_t *c, int n8) { /* a big-endian 4- or 8-byte count */
  uint64_t x = 0;
  int k, n = n8 ? 8 : 4;
  if (c->e - c->p < n) { c->bad = 1; c->p = c->e; return 0; }
  for (k = 0; k < n; k++) x = x << 8 | c->p[k];
  c->p += n;
  return x;
}
static void cdf_skip(cdf_t *c, uint64_t n) {
  if ((uint64_t)(c->e - c->p) < n) { c->bad = 1; c->p = c->e; } else c->p += n;
}
static const unsigned char *cdf_name(cdf_t *c, uint64_t *len) {
  uint64_t n = cdf_u(c, c->v == 5);
  const unsigned char *s = c->p;
  *len = 0;
  if (n > (uint64_t)(c->e - c->p)) { c->bad = 1; c->p = c->e; return s; }
  cdf_skip(c, n + (-n & 3));
  *len = n;
  return s;
}
/* a list's tag and count: ABSENT (0, 0) or tag `want` with a count whose
 * entries (at least `per` bytes each) fit in the bytes left */
static uint64_t cdf_list(cdf_t *c, uint64_t want, uint64_t per) {
  uint64_t tag = cdf_u(c, 0), n = cdf_u(c, c->v == 5);
  if (c->bad || (tag != want && !(tag == 0 && n == 0)) || n > (uint64_t)(c->e - c->p) / per) { c->bad = 1; return 0; }
  return n;
}
static const int cdf_size[] = {0, 1, 1, 2, 4, 4, 8, 1, 2, 4, 8, 8}; /* by nc_type */
/* ex_open (ex_open_int, SEACAS 2023) reads these global attributes into one
 * variable each (int64_status into an int on its stack, the versions into
 * floats, the word sizes...) with nc_get_att_*, which writes every value the
 * attribute has: one of more than one value overflows the library's stack
 * (fuzz_exodus found it: int64_status of 101 ints, 'stack smashing detected'
 * in release builds).  So each must hold at most one value before the library
 * opens the file (hovalid reads classic files only: their header is walked
 * here). */
static const char *const EX_SCALAR_ATTS[] = {
  "version", "api_version", "api version", "floating_point_word_size", "floating point word size",
  "file_size", "maximum_name_length", "int64_status", "nemesis_api_version", "nemesis_file_version",
  "last_written_time"};
typedef struct { const unsigned char *name; uint64_t len, count; } cdf_att_t;
/* an attribute list; *multi (global attributes only, else NULL): the first of
 * EX_SCALAR_ATTS with more than one value (name NULL: none) */
static void cdf_atts(cdf_t *c, cdf_att_t *multi) {
  uint64_t n = cdf_list(c, 0x0C /* NC_ATTRIBUTE */, 12), i;
  size_t a;
  for (i = 0; i < n && !c->bad; i++) {
    uint64_t t, k, nl;
    const unsigned char *nm = cdf_name(c, &nl);
    t = cdf_u(c, 0); k = cdf_u(c, c->v == 5);
    if (c->bad || t < 1 || t > 11 || k > (uint64_t)(c->e - c->p)) { c->bad = 1; return; }
    if (multi && !multi->name && k > 1)
      for (a = 0; a < sizeof EX_SCALAR_ATTS / sizeof *EX_SCALAR_ATTS; a++)
        if (strlen(EX_SCALAR_ATTS[a]) == nl && !memcmp(nm, EX_SCALAR_ATTS[a], nl)) {
          multi->name = nm; multi->len = nl; multi->count = k;
        }
    k *= (uint64_t)cdf_size[t];
    cdf_skip(c, k + (-k & 3));
  }
}
static int check_header(xr_t *r, const char *buf, size_t len) {
  cdf_t c = {(const unsigned char *)buf + 4, (const unsigned char *)buf + len, len > 3 ? buf[3] : 0, 0};
  uint64_t numrecs, ndims, nvars, i, j, *dl = NULL, need = 0, recdim = UINT64_MAX;
  const char *why = NULL;
  cdf_att_t multi = {NULL, 0, 0};
  if (len < 4 || (c.v != 1 && c.v != 2 && c.v != 5)) return 0; /* not classic: the library says what it is */
  numrecs = cdf_u(&c, c.v == 5);
  if (numrecs == (c.v == 5 ? UINT64_MAX : 0xFFFFFFFFu)) numrecs = 0; /* streaming: unknown */
  ndims = cdf_list(&c, 0x0A /* NC_DIMENSION */, 8);
  if (!c.bad && !(dl = malloc(ndims * sizeof *dl + 1))) return xfail(r, HV_ENOMEM, "out of memory for %llu dimensions", (unsigned long long)ndims);
  for (i = 0; i < ndims && !c.bad; i++) {
    uint64_t nl;
    cdf_name(&c, &nl);
    dl[i] = cdf_u(&c, c.v == 5);
    if (!dl[i]) { if (recdim != UINT64_MAX) why = "two unlimited dimensions"; recdim = i; }
  }
  cdf_atts(&c, &multi);
  nvars = cdf_list(&c, 0x0B /* NC_VARIABLE */, 16);
  if (!c.bad && !(r->conn = malloc(nvars * sizeof *r->conn + 1))) {
    free(dl);
    return xfail(r, HV_ENOMEM, "out of memory for %llu variables", (unsigned long long)nvars);
  }
  r->nconn = nvars;
  for (i = 0; i < nvars; i++) r->conn[i] = UINT64_MAX;
  for (i = 0; i < nvars && !c.bad && !why; i++) {
    uint64_t nd, t, begin, n = 1, d0 = UINT64_MAX, d, nl, cnt, *slot = NULL;
    int ovf = 0;
    const char *nm = (const char *)cdf_name(&c, &nl);
    if (nl == 6 && !memcmp(nm, "coord", 5) && nm[5] >= 'x' && nm[5] <= 'z') slot = &r->coord[nm[5] - 'x'];
    else if (nl == 5 && !memcmp(nm, "coord", 5)) slot = &r->coord[3];
    else if (nl == 8 && !memcmp(nm, "eb_prop1", 8)) slot = &r->prop;
    else if (nl == 12 && !memcmp(nm, "elem_num_map", 12)) slot = &r->map;
    else if (nl > 7 && nl < 17 && !memcmp(nm, "connect", 7) && nm[7] != '0') {
      uint64_t k = 0, q;
      for (q = 7; q < nl && nm[q] >= '0' && nm[q] <= '9'; q++) k = 10 * k + (uint64_t)(nm[q] - '0');
      if (q == nl && k >= 1 && k <= nvars) slot = &r->conn[k - 1];
    }
    nd = cdf_u(&c, c.v == 5);
    if (nd > (uint64_t)(c.e - c.p) / 4) { c.bad = 1; break; }
    for (j = 0; j < nd && !c.bad; j++) {
      d = cdf_u(&c, c.v == 5);
      if (d >= ndims) { why = "a variable on a dimension that does not exist"; break; }
      if (j == 0) d0 = d;
      if (d != recdim) ovf |= __builtin_mul_overflow(n, dl[d], &n);
    }
    cdf_atts(&c, NULL);
    t = cdf_u(&c, 0);
    cdf_u(&c, c.v == 5); /* vsize (capped in CDF-1): recomputed */
    begin = cdf_u(&c, c.v != 1);
    if (c.bad || why) break;
    if (t < 1 || t > 11) { why = "a variable of an unknown type"; break; }
    cnt = n;
    if (d0 == recdim && recdim != UINT64_MAX && __builtin_mul_overflow(cnt, numrecs, &cnt)) cnt = UINT64_MAX - 1;
    if (slot) *slot = ovf ? UINT64_MAX - 1 : cnt;
    ovf |= __builtin_mul_overflow(n, (uint64_t)cdf_size[t], &n);
    if (d0 == recdim && recdim != UINT64_MAX) ovf |= __builtin_mul_overflow(n, numrecs, &n); /* a lower bound */
    if (n && (ovf || __builtin_add_overflow(begin, n, &n))) n = UINT64_MAX; /* n: the end of its data */
    if (n > need) need = n;
  }
  free(dl);
  if (c.bad || why)
    return xfail(r, HV_EFORMAT, "this looks like a netCDF file, but its header is malformed (%s)",
                 why ? why : "a length or count beyond the end of the file");
  if (need > len)
    return xfail(r, HV_EFORMAT, "truncated or inconsistent: its netCDF header places data up to byte %llu, the "
                 "file has %zu bytes", (unsigned long long)need, len);
  if (multi.name)
    return xfail(r, HV_EFORMAT, "the global attribute '%.*s' holds %llu values: Exodus defines one (the Exodus "
                 "library would read them all into one variable)", (int)multi.len, (const char *)multi.name,
                 (unsigned long long)multi.count);
  return 0;
}

int hv__exodus_check_header(const char *path, const char *buf, size_t len, char *err, size_t errlen) {
  xr_t r = {path, err, errlen, 0, 0, {UINT64_MAX, UINT64_MAX, UINT64_MAX, UINT64_MAX}, UINT64_MAX, UINT64_MAX, NULL, 0};
  int rc;
  if (err && errlen) err[0] = 0;
  rc = check_header(&r, buf, len);
  free(r.conn);
  return rc;
}

/* a variable the library is about to read into n values: it must hold n */
static int var_fits(xr_t *r, const char *what, const char *var, uint64_t have, size_t n) {
  if (have == UINT64_MAX || have == (uint64_t)n) return 0;
  return xfail(r, HV_EFORMAT, "%s: the netCDF variable %s holds %llu values, but %zu are expected (its dimensions "
               "are not the ones the counts come from)", what, var, (unsigned long long)have, n);
}

static int read_exodus(xr_t *r, const char *file, size_t cap, hv_mesh *m) {
  int cpu_ws = 8, io_ws = 0, exoid, rc = 0;
  float version = 0;
  ex_init_params par;
  int64_t *ids = NULL, *conn = NULL, *map = NULL;
  double *x = NULL, *y = NULL, *z = NULL;
  size_t i, bytes, nn, ne, nb, e = 0, nconn = 0;
  char blk[96];

  ex_opts(0); /* no messages from the library on stderr: ours names the file */
  exoid = ex_open(file, EX_READ, &cpu_ws, &io_ws, &version);
  if (exoid < 0) {
    /* a netCDF file without Exodus's attributes is not ours: the caller says what it looks like */
    if (exerrval == -43 || exerrval == -49 || r->hdf5) return HV_EUNSUPPORTED;
    return xfail(r, HV_EFORMAT, "this looks like a %s file, but the Exodus library cannot open it: %s (netCDF error %d)",
                 r->hdf5 ? "netCDF-4/HDF5" : "netCDF", nc_word(exerrval), exerrval);
  }
  ex_set_int64_status(exoid, EX_ALL_INT64_API);
  memset(&par, 0, sizeof par);
  if (ex_get_init_ext(exoid, &par) < 0) { xfail(r, HV_EFORMAT, "cannot read the Exodus header: %s", nc_word(exerrval)); goto out; }
  if (par.num_dim < 2 || par.num_dim > 3) {
    xfail(r, HV_EFORMAT, "num_dim is %lld: hovalid certifies 2D and 3D meshes", (long long)par.num_dim); goto out;
  }
  if (par.num_nodes < 0 || par.num_elem < 0 || par.num_elem_blk < 0) {
    xfail(r, HV_EFORMAT, "negative counts (%lld nodes, %lld elements, %lld blocks)", (long long)par.num_nodes,
          (long long)par.num_elem, (long long)par.num_elem_blk); goto out;
  }
  nn = (size_t)par.num_nodes; ne = (size_t)par.num_elem; nb = (size_t)par.num_elem_blk;
  if (io_ws != 4 && io_ws != 8) io_ws = 8;
  /* every claim against the bytes the file has */
  if (hv__array_ovf(nn, (size_t)par.num_dim * (size_t)io_ws, cap, &bytes)) {
    xfail(r, HV_EFORMAT, "%lld nodes claimed, more than the file's %zu bytes can hold", (long long)par.num_nodes, cap); goto out;
  }
  if (hv__array_ovf(ne, 4, cap, &bytes) || hv__array_ovf(nb, 8, cap, &bytes)) {
    xfail(r, HV_EFORMAT, "%lld elements in %lld blocks claimed, more than the file's %zu bytes can hold",
          (long long)par.num_elem, (long long)par.num_elem_blk, cap); goto out;
  }
  m->nnodes = nn; m->nelem = ne;
  m->xyz = malloc(nn * 3 * sizeof(double) + 1);
  x = malloc(nn * sizeof(double) + 1); y = malloc(nn * sizeof(double) + 1); z = malloc(nn * sizeof(double) + 1);
  m->gmsh_type = malloc(ne * sizeof(int) + 1);
  m->tag = malloc(ne * sizeof(int64_t) + 1);
  m->conn_ptr = malloc((ne + 1) * sizeof(size_t));
  ids = malloc(nb * sizeof(int64_t) + 1);
  map = malloc(ne * sizeof(int64_t) + 1);
  if (!m->xyz || !x || !y || !z || !m->gmsh_type || !m->tag || !m->conn_ptr || !ids || !map) {
    xfail(r, HV_ENOMEM, "out of memory for %zu nodes and %zu elements", nn, ne); goto out;
  }
  memset(z, 0, nn * sizeof(double));
  if (var_fits(r, "the node coordinates", "coordx", r->coord[0], nn) || var_fits(r, "the node coordinates", "coordy", r->coord[1], nn) ||
      (par.num_dim == 3 && var_fits(r, "the node coordinates", "coordz", r->coord[2], nn)) ||
      var_fits(r, "the node coordinates", "coord", r->coord[3], (size_t)par.num_dim * nn) ||
      (nb && var_fits(r, "the element block ids", "eb_prop1", r->prop, nb)) ||
      (ne && var_fits(r, "the element number map", "elem_num_map", r->map, ne)))
    goto out;
  if (nn && ex_get_coord(exoid, x, y, par.num_dim == 3 ? z : NULL) < 0) {
    xfail(r, HV_EFORMAT, "cannot read the node coordinates: %s", nc_word(exerrval)); goto out;
  }
  /* NaN and infinite coordinates are kept, as every reader does: the elements
   * on them get the status nonfinite (undecided), the others their verdict */
  for (i = 0; i < nn; i++) { m->xyz[3 * i] = x[i]; m->xyz[3 * i + 1] = y[i]; m->xyz[3 * i + 2] = z[i]; }
  if (nb && ex_get_ids(exoid, EX_ELEM_BLOCK, ids) < 0) {
    xfail(r, HV_EFORMAT, "cannot read the element block ids: %s", nc_word(exerrval)); goto out;
  }
  /* the blocks' sizes first: their sum must be num_elem, and the connectivity fit the file */
  m->conn_ptr[0] = 0;
  for (i = 0; i < nb; i++) {
    char topo[MAX_STR_LENGTH + 64], vn[32];
    int64_t nel = 0, npe = 0, ned = 0, nfa = 0, nat = 0;
    const exo_count *ct;
    size_t k, j, nk;
    int slot;
    memset(topo, 0, sizeof topo);
    snprintf(blk, sizeof blk, "element block %zu (id %lld)", i + 1, (long long)ids[i]);
    if (ex_get_block(exoid, EX_ELEM_BLOCK, ids[i], topo, &nel, &npe, &ned, &nfa, &nat) < 0) {
      xfail(r, HV_EFORMAT, "%s: cannot read it: %s", blk, nc_word(exerrval)); goto out;
    }
    topo[sizeof topo - 1] = 0;
    if (nel < 0 || npe < 0 || (size_t)nel > ne - e) {
      xfail(r, HV_EFORMAT, "%s: %lld elements, but the file has %zu in all and %zu before this block", blk,
            (long long)nel, ne, e); goto out;
    }
    if ((slot = classify(r, blk, topo, npe, &ct)) < 0) goto out;
    nk = (size_t)nel;
    if (topos[slot / NCOUNT].dim == 0 || !nk || !npe) {
      /* lower-dimensional, polyhedral or empty: the elements are kept, no nodes */
      for (k = 0; k < nk; k++, e++) { m->gmsh_type[e] = -(HV_EXODUS_TYPE0 + slot); m->conn_ptr[e + 1] = nconn; }
      continue;
    }
    if (hv__array_ovf(nk, (size_t)npe * 4, cap, &bytes) || hv__add_ovf(nconn, nk * (size_t)npe, &j)) {
      xfail(r, HV_EFORMAT, "%s: %lld elements of %lld nodes, more than the file's %zu bytes can hold", blk,
            (long long)nel, (long long)npe, cap); goto out;
    }
    size_t *nc = realloc(m->conn, j * sizeof(size_t) + 1);
    int64_t *cb = realloc(conn, nk * (size_t)npe * sizeof(int64_t) + 1);
    if (nc) m->conn = nc;
    if (cb) conn = cb;
    if (!nc || !cb) { xfail(r, HV_ENOMEM, "%s: out of memory for its connectivity", blk); goto out; }
    snprintf(vn, sizeof vn, "connect%zu", i + 1);
    if (var_fits(r, blk, vn, i < r->nconn ? r->conn[i] : UINT64_MAX, nk * (size_t)npe)) goto out;
    if (ex_get_conn(exoid, EX_ELEM_BLOCK, ids[i], conn, NULL, NULL) < 0) {
      xfail(r, HV_EFORMAT, "%s: cannot read its connectivity: %s", blk, nc_word(exerrval)); goto out;
    }
    for (k = 0; k < nk; k++, e++) {
      const int64_t *en = conn + k * (size_t)npe;
      size_t *out = m->conn + nconn;
      for (j = 0; j < (size_t)npe; j++)
        if (en[j] < 1 || (uint64_t)en[j] > nn) {
          xfail(r, HV_EFORMAT, "%s: element %zu: node %lld out of range 1..%zu", blk, k + 1, (long long)en[j], nn);
          goto out;
        }
      for (j = 0; j < (size_t)npe; j++) out[ct && ct->perm ? ct->perm[j] : j] = (size_t)(en[j] - 1);
      m->gmsh_type[e] = ct ? ct->gmsh : -(HV_EXODUS_TYPE0 + slot);
      nconn += (size_t)npe;
      m->conn_ptr[e + 1] = nconn;
    }
  }
  if (e != ne) { xfail(r, HV_EFORMAT, "the element blocks hold %zu elements, num_elem says %zu", e, ne); goto out; }
  /* element ids: the element number map (the library gives 1..n when there is none) */
  if (ne && ex_get_id_map(exoid, EX_ELEM_MAP, map) < 0) {
    xfail(r, HV_EFORMAT, "cannot read the element number map: %s", nc_word(exerrval)); goto out;
  }
  for (i = 0; i < ne; i++) m->tag[i] = map[i];
  if (!m->conn) m->conn = malloc(1);
  if (!m->conn) { xfail(r, HV_ENOMEM, "out of memory"); goto out; }
out:
  rc = r->rc;
  ex_close(exoid);
  free(ids); free(conn); free(map); free(x); free(y); free(z);
  return rc;
}

int hv__read_exodus(const char *path, char *buf, size_t len, hv_mesh *m, char *err, size_t errlen) {
  xr_t r = {path, err, errlen, 0, !(len >= 4 && !memcmp(buf, "CDF", 3)),
            {UINT64_MAX, UINT64_MAX, UINT64_MAX, UINT64_MAX}, UINT64_MAX, UINT64_MAX, NULL, 0};
  char tmp[64] = "";
  const char *file = path;
  size_t i, cap;
  int rc;
  memset(m, 0, sizeof *m);
  if (err && errlen) err[0] = 0;
  if (r.hdf5) return HV_EUNSUPPORTED;
  cap = len; /* netCDF classic stores every value as it is */
  if (check_header(&r, buf, len)) { free(r.conn); return r.rc; }
  if (!strcmp(path, "-")) { /* the library reads files by name */
    const char *td = getenv("TMPDIR");
    int fd;
    size_t off = 0;
    snprintf(tmp, sizeof tmp, "%s/hovalid-exo-XXXXXX", td && strlen(td) < 40 ? td : "/tmp");
    if ((fd = mkstemp(tmp)) < 0) { free(r.conn); return xfail(&r, HV_EIO, "cannot write a temporary file for the Exodus library"); }
    while (off < len) {
      ssize_t k = write(fd, buf + off, len - off);
      if (k <= 0) { close(fd); unlink(tmp); free(r.conn); return xfail(&r, HV_EIO, "cannot write a temporary file for the Exodus library"); }
      off += (size_t)k;
    }
    close(fd);
    file = tmp;
  }
  pthread_once(&x_once, x_load);
  if (!X.open_int) rc = xfail(&r, HV_EUNSUPPORTED, "an Exodus II file, but the Exodus library cannot be loaded: %s "
                              "(apt-get install libexodusii-dev)", x_err);
  else {
    pthread_mutex_lock(&x_lock);
    rc = read_exodus(&r, file, cap, m);
    pthread_mutex_unlock(&x_lock);
  }
  free(r.conn);
  if (tmp[0]) unlink(tmp);
  if (rc) { hv_mesh_free(m); memset(m, 0, sizeof *m); if (rc == HV_EUNSUPPORTED && err && errlen) err[0] = 0; return rc; }
  m->dim = 0;
  for (i = 0; i < m->nelem; i++) {
    int d = 0;
    if (i && m->gmsh_type[i] == m->gmsh_type[i - 1]) continue;
    if (!hv_gmsh_type_info(m->gmsh_type[i], &d, NULL, NULL) && d > m->dim) m->dim = d;
  }
  m->planar = m->dim == 2;
  for (i = 1; i < m->nnodes && m->planar; i++) if (m->xyz[3 * i + 2] != m->xyz[2]) m->planar = 0;
  return 0;
}
#endif

int hv_read_exodus(const char *path, hv_mesh *m, char *err, size_t errlen) {
  return hv__read_file(path, m, err, errlen, hv__read_exodus, "not an Exodus II file");
}
