/* Reader of Gmsh .msh files: MSH 2.2, 4.0 and 4.1, ASCII and binary.
 * The whole file is read into memory and parsed with a cursor that counts
 * lines, so that every error says "file:line: message"; the $Nodes and
 * $Elements of an ASCII file go first to a parallel path (below) that falls
 * back on that parser whenever it is not sure. */
#define _POSIX_C_SOURCE 200809L
#define _DEFAULT_SOURCE /* madvise, MADV_HUGEPAGE */
#include <stdio.h>
#include <sys/stat.h>
#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>
#include <stdlib.h>
#include <string.h>
#include <stdarg.h>
#include <errno.h>
#include "internal.h"
#ifdef __SSE2__
#include <emmintrin.h>
#endif

typedef struct {
  const char *path;
  char *buf;
  size_t len, pos;
  long line;
  int binary, swap, version; /* version: 22, 40 or 41 */
  int zs;          /* bytes of a size_t field: the data size, 8 (4 in some 4.1 files) */
  size_t seg;      /* lines per segment of the parallel ASCII path; 0: token parser only */
  int nfast;       /* sections read by that path */
  char *err; size_t errlen;
  int rc;
} rd_t;

static int fail(rd_t *r, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  hv__vfail(&r->rc, HV_EFORMAT, r->err, r->errlen, r->path, r->line, fmt, ap);
  va_end(ap);
  return r->rc;
}
/* HV_ENOMEM, with the place in the file (the CLI prints the message) */
static int nomem(rd_t *r, const char *what) {
  if (r->rc) return r->rc;
  if (r->err && r->errlen) snprintf(r->err, r->errlen, "%s:%ld: out of memory for %s", r->path, r->line, what);
  return r->rc = HV_ENOMEM;
}

/* A claimed count of entries of at least `per` bytes each must fit in what is
 * left of the file: no allocation is sized by a count the data cannot hold. */
static int need(rd_t *r, size_t count, size_t per, const char *what) {
  size_t left = r->len - r->pos, bytes;
  if (!hv__mul_ovf(count, per, &bytes) && bytes <= left) return 0;
  return fail(r, "%s: %zu announced, but the %zu bytes left in the file hold at most %zu", what, count, left,
              left / per);
}

static inline void skip_ws(rd_t *r) {
  const char *b = r->buf;
  size_t p = r->pos, n = r->len;
  while (p < n) {
    char c = b[p];
    if (c == '\n') r->line++;
    else if (c != ' ' && c != '\t' && c != '\r') break;
    p++;
  }
  r->pos = p;
}

/* a NUL byte is not a separator: it is part of a token, which it makes invalid */
static inline int is_sep(char c) { return c == ' ' || c == '\n' || c == '\t' || c == '\r'; }

/* next whitespace-delimited token (not NUL-terminated): returns its length */
static inline size_t token(rd_t *r, const char **tok) {
  size_t s, p;
  skip_ws(r);
  s = p = r->pos;
  while (p < r->len && !is_sep(r->buf[p])) p++;
  r->pos = p;
  *tok = r->buf + s;
  return p - s;
}

/* Decimal -> double.  Fast path (Clinger): at most 19 significant digits
 * forming an integer m < 2^53 and a power of ten 10^|e| with |e| <= 22 are both
 * exact doubles, so m * 10^e or m / 10^-e is one correctly rounded operation:
 * the same result as strtod.  Anything else goes to strtod.  Returns 0 when
 * the token is not a number. */
static const double hv__p10[23] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
                                   1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

/* m * 10^ex rounded to the nearest double (ties to even), as strtod does, in
 * the two cases that need no big numbers; 0 otherwise (the caller uses strtod).
 * - m < 2^53 and |ex| <= 22 (Clinger): m and 10^|ex| are exact doubles, so one
 *   product or quotient is the one rounding.
 * - -21 <= ex <= 0 and m >= 2^53 (Gmsh's 16-17 digit coordinates): with D =
 *   10^-ex and s chosen so that q = floor(m 2^s / D) has 55 bits (2^54 <= q <
 *   2^55), q is computed exactly in 128-bit integers (m 2^s < 2^55 D < 2^125
 *   as D < 2^70); the double is then q's top 53 bits rounded with q's next bit
 *   as the rounding bit and (q's last bit or a nonzero remainder) as the sticky
 *   bit, times 2^(2 - s): normal, since m / D > 2^53 / 10^21. */
static int dec_to_double(uint64_t m, int ex, double *v) {
  if (m < (1ull << 53) && ex >= -22 && ex <= 22) {
    double d = (double)m;
    *v = ex >= 0 ? d * hv__p10[ex] : d / hv__p10[-ex];
    return 1;
  }
#ifdef __SIZEOF_INT128__
  if (ex <= 0 && ex >= -21 && m >= (1ull << 53)) {
    unsigned __int128 D = 1, num, q;
    uint64_t mant;
    int i, lm = 63 - __builtin_clzll(m), ld, sh;
    for (i = 0; i < -ex; i++) D *= 10;
    ld = (uint64_t)(D >> 64) ? 127 - __builtin_clzll((uint64_t)(D >> 64)) : 63 - __builtin_clzll((uint64_t)D);
    sh = 54 - lm + ld; /* m 2^sh / D in [2^53, 2^55) */
    if (sh < 0) return 0;
    num = (unsigned __int128)m << sh;
    q = num / D;
    if (q < ((unsigned __int128)1 << 54)) { sh++; num <<= 1; q = num / D; }
    mant = (uint64_t)(q >> 2);
    if (((uint64_t)q & 2) && (((uint64_t)q & 1) || num % D != 0 || (mant & 1))) mant++;
    *v = ldexp((double)mant, 2 - sh);
    return 1;
  }
#endif
  return 0;
}

int hv__parse_double(const char *t, size_t n, double *v) {
  const char *p = t, *e = t + n;
  int neg = 0, nd = 0, ex = 0, any = 0, dropped = 0;
  uint64_t m = 0;
  if (p < e && (*p == '-' || *p == '+')) neg = *p++ == '-';
  while (p < e && *p >= '0' && *p <= '9') {
    if (nd < 19) { m = m * 10 + (uint64_t)(*p - '0'); if (m) nd++; } else { ex++; dropped = 1; }
    p++; any = 1;
  }
  if (p < e && *p == '.') {
    p++;
    while (p < e && *p >= '0' && *p <= '9') {
      if (nd < 19) { m = m * 10 + (uint64_t)(*p - '0'); if (m) nd++; ex--; } else dropped = 1;
      p++; any = 1;
    }
  }
  if (any && p < e && (*p == 'e' || *p == 'E')) {
    const char *q = p + 1;
    int eneg = 0, ev = 0, dig = 0;
    if (q < e && (*q == '-' || *q == '+')) eneg = *q++ == '-';
    while (q < e && *q >= '0' && *q <= '9') { if (ev < 100000) ev = ev * 10 + (*q - '0'); q++; dig = 1; }
    if (dig) { ex += eneg ? -ev : ev; p = q; }
  }
  /* an m with digits past the 19th dropped is >= 10^18: dec_to_double would
   * round it as if exact, and only its exact branch could take it */
  if (any && p == e && !dropped && dec_to_double(m, ex, v)) {
    if (neg) *v = -*v;
    return 1;
  }
  char *end;
  *v = strtod(t, &end);  /* the buffer is NUL-terminated past its end */
  return end == e;
}

/* Decimal integer; returns 0 when the token is not one (or overflows). */
static int parse_int(const char *t, size_t n, long long *v) {
  const char *p = t, *e = t + n;
  int neg = 0;
  unsigned long long x = 0;
  if (p < e && (*p == '-' || *p == '+')) neg = *p++ == '-';
  if (p == e || e - p > 18) {
    char *end;
    errno = 0;
    *v = strtoll(t, &end, 10);
    return end == e && !errno && n > 0;
  }
  for (; p < e; p++) {
    if (*p < '0' || *p > '9') return 0;
    x = x * 10 + (unsigned)(*p - '0');
  }
  *v = neg ? -(long long)x : (long long)x;
  return 1;
}

/* the first 40 bytes of a token for a message, other bytes than printable ASCII as '?' */
static void show(char *out, const char *t, size_t n) {
  size_t i;
  if (n > 40) n = 40;
  for (i = 0; i < n; i++) out[i] = t[i] >= 0x20 && t[i] < 0x7f ? t[i] : '?';
  out[n] = 0;
}

/* the message for a token that is not `what` (kind: "an integer", "a number") */
static int bad_token(rd_t *r, const char *t, size_t n, const char *what, const char *kind) {
  char tmp[48];
  show(tmp, t, n);
  if (memchr(t, 0, n)) return fail(r, "a NUL byte where %s was expected, in '%s' (binary data in an ASCII file?)", what, tmp);
  if (t[0] == '$') return fail(r, "section ended early: expected %s, found '%s' (fewer entries than announced?)", what, tmp);
  return fail(r, "expected %s (%s), found '%s'", what, kind, tmp);
}

static int read_i64(rd_t *r, long long *v, const char *what) {
  const char *t; size_t n = token(r, &t);
  if (!n) return fail(r, "unexpected end of file: expected %s", what);
  if (!parse_int(t, n, v)) return bad_token(r, t, n, what, "an integer");
  return 0;
}

static int read_count(rd_t *r, size_t *v, const char *what) {
  long long x;
  if (read_i64(r, &x, what)) return r->rc;
  if (x < 0) return fail(r, "%s must not be negative (%lld)", what, x);
  *v = (size_t)x;
  return 0;
}

static int read_f64(rd_t *r, double *v, const char *what) {
  const char *t; size_t n = token(r, &t);
  if (!n) return fail(r, "unexpected end of file: expected %s", what);
  if (!hv__parse_double(t, n, v)) return bad_token(r, t, n, what, "a number");
  return 0;
}

/* binary fields */
static int bin_take(rd_t *r, void *out, size_t sz, const char *what) {
  if (r->len - r->pos < sz) return fail(r, "unexpected end of file in binary data: expected %s", what);
  memcpy(out, r->buf + r->pos, sz);
  if (r->swap) {
    unsigned char *b = out; size_t i;
    for (i = 0; i < sz / 2; i++) { unsigned char c = b[i]; b[i] = b[sz - 1 - i]; b[sz - 1 - i] = c; }
  }
  r->pos += sz;
  return 0;
}
static int get_int(rd_t *r, long long *v, const char *what) {
  if (!r->binary) return read_i64(r, v, what);
  int32_t x; if (bin_take(r, &x, 4, what)) return r->rc;
  *v = x; return 0;
}
static int get_size(rd_t *r, size_t *v, const char *what) {
  if (!r->binary) return read_count(r, v, what);
  if (r->version == 22) {
    int32_t x; if (bin_take(r, &x, 4, what)) return r->rc;
    if (x < 0) return fail(r, "%s must not be negative (%d)", what, (int)x);
    *v = (size_t)x; return 0;
  }
  if (r->zs == 4) {
    uint32_t x; if (bin_take(r, &x, 4, what)) return r->rc;
    *v = x; return 0;
  }
  uint64_t x; if (bin_take(r, &x, 8, what)) return r->rc;
  if (x > SIZE_MAX) return fail(r, "%s too large (%llu)", what, (unsigned long long)x);
  *v = (size_t)x; return 0;
}

/* fields of bulk binary data, in the file's byte order */
static inline uint64_t ld_u64(const char *p, int swap) {
  uint64_t x;
  memcpy(&x, p, 8);
  return swap ? __builtin_bswap64(x) : x;
}
static inline int32_t ld_i32(const char *p, int swap) {
  uint32_t x;
  memcpy(&x, p, 4);
  return (int32_t)(swap ? __builtin_bswap32(x) : x);
}
/* a size_t field of zs (8 or 4) bytes */
static inline uint64_t ld_uz(const char *p, int zs, int swap) {
  return zs == 8 ? ld_u64(p, swap) : (uint64_t)(uint32_t)ld_i32(p, swap);
}
static inline double ld_f64(const char *p, int swap) {
  uint64_t x = ld_u64(p, swap);
  double d;
  memcpy(&d, &x, 8);
  return d;
}
/* bulk binary loops run on every thread when they are this long */
#define HV__BIN_PAR 50000
static int get_f64(rd_t *r, double *v, const char *what) {
  if (!r->binary) return read_f64(r, v, what);
  return bin_take(r, v, 8, what);
}

/* the rest of the current line (after binary data: the newline that ends it) */
static void end_line(rd_t *r) {
  while (r->pos < r->len && r->buf[r->pos] != '\n') r->pos++;
  if (r->pos < r->len) { r->pos++; r->line++; }
}

static int expect(rd_t *r, const char *word) {
  const char *t; size_t n = token(r, &t);
  char tmp[48];
  if (n == strlen(word) && !memcmp(t, word, n)) return 0;
  if (!n) return fail(r, "unexpected end of file: expected %s", word);
  show(tmp, t, n);
  return fail(r, "expected %s, found '%s'", word, tmp);
}

/* skip a section we do not need, up to its $End line */
static int skip_section(rd_t *r, const char *name) {
  char end[80];
  snprintf(end, sizeof end, "\n$End%s", name);
  size_t el = strlen(end);
  while (r->pos + el <= r->len) {
    if (r->buf[r->pos] == '\n') {
      if (!memcmp(r->buf + r->pos, end, el)) { r->pos += el; r->line++; return 0; }
      r->line++;
    }
    r->pos++;
  }
  return fail(r, "unexpected end of file: section $%s has no $End%s", name, name);
}

/* node tag -> index */
typedef struct { size_t tag, idx; } tagmap_t;
static int cmp_tag(const void *a, const void *b) {
  const tagmap_t *x = a, *y = b;
  return x->tag < y->tag ? -1 : x->tag > y->tag;
}

typedef struct {
  hv_mesh *m;
  size_t *ntag;            /* per node: its tag */
  long *eline;             /* per element: its line in the file (for errors) */
  size_t cap_e, cap_c;
  long nodes_line;         /* the line of $Nodes (for duplicate tags) */
  int have_nodes;
} build_t;

/* room for ne more elements and nc more node references; the callers have
 * checked that the file holds them (need()), so the sizes are bounded by its size */
static int reserve(rd_t *r, build_t *b, size_t ne, size_t nc) {
  hv_mesh *m = b->m;
  size_t want, off = m->nelem ? m->conn_ptr[m->nelem] : 0, bytes;
  if (hv__add_ovf(m->nelem, ne, &want)) return nomem(r, "the elements");
  if (want > b->cap_e) {
    size_t c = b->cap_e ? 2 * b->cap_e : 1024;
    if (c < want) c = want;
    if (hv__array_ovf(c + 1, sizeof(size_t), 0, &bytes)) return nomem(r, "the elements");
    int *t = realloc(m->gmsh_type, sizeof(int) * c);
    if (t) m->gmsh_type = t;
    int64_t *g = realloc(m->tag, sizeof(int64_t) * c);
    if (g) m->tag = g;
    size_t *p = realloc(m->conn_ptr, sizeof(size_t) * (c + 1));
    if (p) m->conn_ptr = p;
    long *l = realloc(b->eline, sizeof(long) * c);
    if (l) b->eline = l;
    if (!t || !g || !p || !l) return nomem(r, "the elements");
    b->cap_e = c;
    if (m->nelem == 0) m->conn_ptr[0] = 0;
  }
  if (hv__add_ovf(off, nc, &want)) return nomem(r, "the element nodes");
  if (want > b->cap_c || !m->conn) { /* never NULL: conn + offset is taken for types of 0 nodes too */
    size_t c = b->cap_c ? 2 * b->cap_c : 8192;
    if (c < want) c = want;
    if (hv__array_ovf(c, sizeof(size_t), 0, &bytes)) return nomem(r, "the element nodes");
    size_t *cn = realloc(m->conn, bytes);
    if (!cn) return nomem(r, "the element nodes");
    m->conn = cn; b->cap_c = c;
  }
  return 0;
}

/* the element after the reserved room, its nn node tags already at m->conn[conn_ptr[nelem]..] */
static void add_elem(rd_t *r, build_t *b, int type, long long tag, int nn) {
  hv_mesh *m = b->m;
  b->eline[m->nelem] = r->line;
  m->gmsh_type[m->nelem] = type;
  m->tag[m->nelem] = tag;
  m->conn_ptr[m->nelem + 1] = m->conn_ptr[m->nelem] + (size_t)nn;
  m->nelem++;
}

/* a Gmsh element type this reader knows (*nn: its node count), as read_elements
 * checks it; the parallel path makes the same check */
static int known_type(long long type, int *nn) {
  /* (HV_TYPE_VTK_PYR13 and above are hovalid's numbers for VTK's and MFEM's
   * elements, not Gmsh's) */
  return type == (int)type && type < HV_TYPE_VTK_PYR13 && !hv_gmsh_type_info((int)type, NULL, nn, NULL);
}

/* the parametric coordinates of a 4.0 node in a block of that flag and entity
 * dimension: Gmsh 4.0 writes u on curves and u v on surfaces, and none on
 * points and volumes (its reader reads them so); 4.1 writes dim of them */
static int npar40(long long par, long long dim) { return par && (dim == 1 || dim == 2) ? (int)dim : 0; }

/* ---- The parallel path for ASCII $Nodes and $Elements ----
 * Gmsh writes one entry per line: a node ("tag x y z" in 2.2; a tag, or
 * "x y z", in 4.1) or an element ("tag n1 .. nn"; 2.2: "num type ntags tags..
 * nodes..").  A sequential pass walks the section's line structure (block
 * headers parsed strictly, data lines counted by skip_lines) and cuts it into
 * segments of at most r->seg lines whose first entry and file line are known;
 * threads then parse the segments with strict line parsers that accept
 * exactly the expected fields on each line.  Anything else (fields split over
 * lines, a bad number, a count that does not match, a check of the token
 * parser) sends the whole section back to the token parser above, from its
 * start, which reads it or reports the error with its line.  The strict
 * parsers convert the common forms of numbers in one pass into the same m and
 * exponent as the token parser (dec_to_double rounds both), hand every other
 * form to parse_int and hv__parse_double, and make the same checks, so this
 * path changes the speed, never the mesh or a message:
 * tests/test_io_msh.c compares the two on every prefix of the ASCII test files
 * and on random mutations of them. */

/* the line parsers are inlined into parse_seg: a call costs as much as a short number */
#ifdef __GNUC__
#define HV__ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define HV__ALWAYS_INLINE inline
#endif

enum { SG_NODE22, SG_TAG, SG_XYZ, SG_ELEM41, SG_ELEM22 };
typedef struct {
  const char *s;  /* its first line */
  size_t first;   /* index of its first node or element */
  size_t count;   /* its lines */
  size_t cbase;   /* elements: conn offset of its first element (SG_ELEM22: after the count pass) */
  long line0;     /* file line of its first line */
  int kind;
  int aux;        /* SG_XYZ: parametric coordinates per line; SG_ELEM41: the Gmsh type */
  int nn;         /* SG_ELEM41: nodes per element */
  int lo;         /* SG_NODE22: the lowest valid node tag (4.0: 1) */
} seg_t;

typedef struct { seg_t *v; size_t n, cap; } segs_t;

static inline int ln_sep(char c) { return c == ' ' || c == '\t' || c == '\r'; }

/* the next field of the line at *pp (never crosses '\n'); its length, 0 at the end of the line */
static inline size_t ln_field(const char **pp, const char *e, const char **tok) {
  const char *p = *pp;
  while (p < e && ln_sep(*p)) p++;
  *tok = p;
  while (p < e && !ln_sep(*p) && *p != '\n') p++;
  *pp = p;
  return (size_t)(p - *tok);
}
/* The decimal digits at p (before e), appended to *m (modulo 2^64: callers
 * use m only when the count is small enough); returns how many.  Eight bytes
 * at a time as one little-endian word where that is the byte order: a byte is
 * a digit iff (byte ^ '0') < 10, i.e. the high bit of ((t & 0x7f) + 0x76) | t
 * is clear (no carry between bytes: 0x7f + 0x76 < 0x100); the k leading digits
 * are moved to the top bytes and combined pairwise (x 10, x 100, x 10^4, the
 * multiply-shift steps of Lemire's fast_float). */
static HV__ALWAYS_INLINE size_t ln_digits(const char *p, const char *e, uint64_t *m) {
  static const uint64_t p10u[9] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000};
  const char *s = p;
  uint64_t x = *m;
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
  while (e - p >= 8) {
    uint64_t w, t, nd, v;
    int k;
    memcpy(&w, p, 8);
    t = w ^ 0x3030303030303030ull;
    nd = (((t & 0x7f7f7f7f7f7f7f7full) + 0x7676767676767676ull) | t) & 0x8080808080808080ull;
    k = nd ? __builtin_ctzll(nd) >> 3 : 8;
    if (!k) break;
    v = k == 8 ? t : t << (8 * (8 - k));
    v = (v * 10 + (v >> 8)) & 0x00ff00ff00ff00ffull;
    v = (v * 100 + (v >> 16)) & 0x0000ffff0000ffffull;
    v = (v * 10000 + (v >> 32)) & 0xffffffffull;
    x = x * p10u[k] + v;
    p += k;
    if (k < 8) { *m = x; return (size_t)(p - s); }
  }
#endif
  while (p < e && (unsigned)(*p - '0') < 10) x = x * 10 + (uint64_t)(*p++ - '0');
  *m = x;
  return (size_t)(p - s);
}

/* an integer field; plain digits (at most 18: no overflow) in one pass,
 * anything else through parse_int */
static HV__ALWAYS_INLINE int ln_int(const char **pp, const char *e, long long *v) {
  const char *p = *pp, *t;
  uint64_t x = 0;
  size_t nd;
  while (p < e && ln_sep(*p)) p++;
  t = p;
  nd = ln_digits(p, e, &x);
  p += nd;
  if (nd && nd <= 18 && (p == e || ln_sep(*p) || *p == '\n')) { *v = (long long)x; *pp = p; return 1; }
  {
    size_t n;
    *pp = t;
    n = ln_field(pp, e, &t);
    return n && parse_int(t, n, v);
  }
}
/* a non-negative integer, as read_count accepts it */
static HV__ALWAYS_INLINE int ln_size(const char **pp, const char *e, size_t *v) {
  long long x;
  if (!ln_int(pp, e, &x) || x < 0) return 0;
  *v = (size_t)x;
  return 1;
}
/* A number in one pass for the common form [-]digits[.digits][(e|E)[+-]digits]
 * with at most 19 digits: then hv__parse_double accumulates every digit, so
 * the same m and exponent give the same correctly rounded double
 * (dec_to_double).  Any other token goes to hv__parse_double itself. */
static HV__ALWAYS_INLINE int ln_f64(const char **pp, const char *e, double *v) {
  const char *p = *pp, *t;
  uint64_t m = 0;
  size_t nd, f = 0;
  int neg = 0, ex;
  while (p < e && ln_sep(*p)) p++;
  t = p;
  if (p < e && *p == '-') { neg = 1; p++; }
  nd = ln_digits(p, e, &m);
  p += nd;
  if (p < e && *p == '.') { f = ln_digits(p + 1, e, &m); p += 1 + f; nd += f; }
  ex = f <= 19 ? -(int)f : 0; /* f > 19 means nd > 19: not taken below */
  if (nd && p < e && (*p == 'e' || *p == 'E')) {
    int eneg = 0, ev = 0, dig = 0;
    p++;
    if (p < e && (*p == '-' || *p == '+')) eneg = *p++ == '-';
    while (p < e && (unsigned)(*p - '0') < 10 && dig < 4) { ev = ev * 10 + (*p - '0'); p++; dig++; }
    ex += eneg ? -ev : ev;
    if (!dig) nd = 99;
  }
  if (nd && nd <= 19 && (p == e || ln_sep(*p) || *p == '\n') && dec_to_double(m, ex, v)) {
    if (neg) *v = -*v;
    *pp = p;
    return 1;
  }
  {
    size_t n;
    *pp = t;
    n = ln_field(pp, e, &t);
    return n && hv__parse_double(t, n, v);
  }
}
/* only separators left on the line: the next line's start, or NULL */
static inline const char *ln_end(const char *p, const char *e) {
  while (p < e && ln_sep(*p)) p++;
  return p < e && *p == '\n' ? p + 1 : NULL;
}

/* the rest of the line at r->pos holds exactly n integers (no message: a
 * failure only means "not the fast path") */
static int ln_header(rd_t *r, long long *v, int n) {
  const char *p = r->buf + r->pos, *e = r->buf + r->len;
  int i;
  for (i = 0; i < n; i++) if (!ln_int(&p, e, &v[i])) return 0;
  if (!(p = ln_end(p, e))) return 0;
  r->pos = (size_t)(p - r->buf); r->line++;
  return 1;
}

/* just after the k-th newline from p (k >= 1), NULL if there are fewer: 64
 * and 16 bytes at a time where SSE2 is there (x86-64), memchr elsewhere */
static const char *skip_lines(const char *p, const char *e, size_t k) {
#ifdef __SSE2__
  const __m128i nl = _mm_set1_epi8('\n');
  while (e - p >= 64) { /* 64 bytes: one 64-bit mask of their newlines */
    uint64_t mask = 0;
    unsigned c;
    int i;
    for (i = 0; i < 4; i++)
      mask |= (uint64_t)(unsigned)_mm_movemask_epi8(
                  _mm_cmpeq_epi8(_mm_loadu_si128((const __m128i *)(const void *)(p + 16 * i)), nl)) << (16 * i);
    c = (unsigned)__builtin_popcountll(mask);
    if (c < k) { k -= c; p += 64; continue; }
    while (--k) mask &= mask - 1;
    return p + __builtin_ctzll(mask) + 1;
  }
  while (e - p >= 16) {
    unsigned mask = (unsigned)_mm_movemask_epi8(_mm_cmpeq_epi8(_mm_loadu_si128((const __m128i *)(const void *)p), nl));
    unsigned c = mask - ((mask >> 1) & 0x5555u); /* popcount of 16 bits */
    c = (c & 0x3333u) + ((c >> 2) & 0x3333u);
    c = (c + (c >> 4)) & 0x0f0fu;
    c = (c + (c >> 8)) & 0x1fu;
    if (c < k) { k -= c; p += 16; continue; }
    while (--k) mask &= mask - 1; /* keep the k-th newline */
    return p + __builtin_ctz(mask) + 1;
  }
#endif
  for (; k; k--) {
    const char *q = memchr(p, '\n', (size_t)(e - p));
    if (!q) return NULL;
    p = q + 1;
  }
  return p;
}

/* the next `count` lines from r->pos as segments like proto; 0 if the file ends first */
static int cut(rd_t *r, segs_t *S, size_t count, seg_t proto) {
  const char *p = r->buf + r->pos, *e = r->buf + r->len;
  while (count) {
    size_t k = count < r->seg ? count : r->seg;
    seg_t s = proto;
    s.s = p; s.count = k; s.line0 = r->line;
    if (!(p = skip_lines(p, e, k))) return 0;
    if (S->n == S->cap) {
      size_t c = S->cap ? 2 * S->cap : 64;
      seg_t *v = realloc(S->v, sizeof *v * c);
      if (!v) { nomem(r, "the segments"); return 0; }
      S->v = v; S->cap = c;
    }
    S->v[S->n++] = s;
    proto.first += k;
    proto.cbase += k * (size_t)proto.nn;
    r->line += (long)k; count -= k;
    r->pos = (size_t)(p - r->buf);
  }
  return 1;
}

/* the first three fields of a 2.2 element line; 0 unless read_elements would accept them */
static inline int elem22_head(const char **pp, const char *e, long long *tag, int *type, int *nn, long long *ntags) {
  long long t;
  if (!ln_int(pp, e, tag) || !ln_int(pp, e, &t) || !ln_int(pp, e, ntags)) return 0;
  if (*ntags < 0 || *ntags > 1000 || !known_type(t, nn)) return 0;
  *type = (int)t;
  return 1;
}

/* parse one segment; pass 0 of SG_ELEM22 only counts its nodes (into cbase).  1 on a mismatch. */
static int parse_seg(seg_t *s, build_t *b, const char *e, int pass) {
  hv_mesh *m = b->m;
  const char *p = s->s;
  size_t i, j = s->first, c = s->cbase;
  int k;
  for (i = 0; i < s->count; i++, j++) {
    double *x = s->kind <= SG_XYZ ? m->xyz + 3 * j : NULL; /* elements may come before nodes: xyz NULL */
    long long t, ntags;
    int type, nn;
    switch (s->kind) {
    case SG_NODE22: /* also 4.0's "tag x y z [u [v]]" */
      if (!ln_int(&p, e, &t) || t < s->lo || !ln_f64(&p, e, &x[0]) || !ln_f64(&p, e, &x[1]) || !ln_f64(&p, e, &x[2]))
        return 1;
      for (k = 0; k < s->aux; k++) { double u; if (!ln_f64(&p, e, &u)) return 1; }
      b->ntag[j] = (size_t)t;
      break;
    case SG_TAG:
      if (!ln_size(&p, e, &b->ntag[j])) return 1;
      break;
    case SG_XYZ:
      if (!ln_f64(&p, e, &x[0]) || !ln_f64(&p, e, &x[1]) || !ln_f64(&p, e, &x[2])) return 1;
      for (k = 0; k < s->aux; k++) { double u; if (!ln_f64(&p, e, &u)) return 1; }
      break;
    case SG_ELEM41: {
      size_t tg, *cn = m->conn + s->cbase + i * (size_t)s->nn;
      if (!ln_size(&p, e, &tg)) return 1;
      for (k = 0; k < s->nn; k++) if (!ln_size(&p, e, &cn[k])) return 1;
      m->tag[j] = (int64_t)tg; m->gmsh_type[j] = s->aux;
      m->conn_ptr[j + 1] = s->cbase + (i + 1) * (size_t)s->nn;
      b->eline[j] = s->line0 + (long)i;
      break;
    }
    default: /* SG_ELEM22 */
      if (!elem22_head(&p, e, &t, &type, &nn, &ntags)) return 1;
      if (pass == 0) {
        const char *q = memchr(p, '\n', (size_t)(e - p));
        /* ntags + nn more fields of 2 bytes at least: else the conn array
         * would be sized by claims (the token parser grows it as it reads) */
        if (!q || (size_t)(q - p) < 2 * ((size_t)ntags + (size_t)nn)) return 1;
        c += (size_t)nn; p = q + 1;
        continue;
      }
      for (k = 0; k < ntags; k++) { long long y; if (!ln_int(&p, e, &y)) return 1; }
      for (k = 0; k < nn; k++) if (!ln_size(&p, e, &m->conn[c + (size_t)k])) return 1;
      c += (size_t)nn;
      m->tag[j] = t; m->gmsh_type[j] = type; m->conn_ptr[j + 1] = c;
      b->eline[j] = s->line0 + (long)i;
      break;
    }
    if (!(p = ln_end(p, e))) return 1;
  }
  if (s->kind == SG_ELEM22 && pass == 0) s->cbase = c;
  return 0;
}

/* every segment, in parallel; 1 if one of them does not match */
static int parse_segs(segs_t *S, build_t *b, const rd_t *r, int pass) {
  long i, n = (long)S->n;
  int bad = 0;
#pragma omp parallel for schedule(dynamic, 1) reduction(| : bad) if (n > 1)
  for (i = 0; i < n; i++)
    if (!bad) bad |= parse_seg(&S->v[i], b, r->buf + r->len, pass);
  return bad;
}

/* past the end of the section's header line, when nothing else is on it */
static int end_header(rd_t *r) {
  const char *p = ln_end(r->buf + r->pos, r->buf + r->len);
  if (!p) return 0;
  r->pos = (size_t)(p - r->buf); r->line++;
  return 1;
}

/* $Nodes after its header (nb blocks, nn nodes; arrays sized): 1 if read
 * here, 0 if not taken (r->pos and r->line as they were; r->rc on ENOMEM) */
static int fast_nodes(rd_t *r, build_t *b, size_t nb, size_t nn) {
  size_t pos = r->pos, i, total = 0;
  long line = r->line;
  segs_t S = {0};
  seg_t proto = {0};
  int ok = end_header(r);
  if (ok && r->version == 22) { proto.kind = SG_NODE22; ok = cut(r, &S, nn, proto); total = nn; }
  for (i = 0; ok && r->version >= 40 && i < nb; i++) {
    long long h[4]; /* entity dimension, entity tag (4.0: tag, dimension), parametric, count */
    long long d;
    ok = ln_header(r, h, 4);
    d = r->version == 41 ? h[0] : h[1];
    ok = ok && d >= 0 && d <= 3 && h[3] >= 0 && (size_t)h[3] <= nn - total;
    if (!ok) break;
    proto.first = total;
    if (r->version == 40) { /* one line a node */
      proto.kind = SG_NODE22; proto.aux = npar40(h[2], d); proto.lo = 1;
      ok = cut(r, &S, (size_t)h[3], proto);
      total += (size_t)h[3];
      continue;
    }
    proto.kind = SG_TAG; proto.aux = 0;
    ok = cut(r, &S, (size_t)h[3], proto);
    proto.kind = SG_XYZ; proto.aux = h[2] ? (int)h[0] : 0;
    ok = ok && cut(r, &S, (size_t)h[3], proto);
    total += (size_t)h[3];
  }
  ok = ok && total == nn && !parse_segs(&S, b, r, 1);
  free(S.v);
  if (!ok) { r->pos = pos; r->line = line; }
  return ok;
}

static void drop_elements(build_t *b) {
  hv_mesh *m = b->m;
  free(m->gmsh_type); free(m->tag); free(m->conn_ptr); free(m->conn); free(b->eline);
  m->gmsh_type = NULL; m->tag = NULL; m->conn_ptr = NULL; m->conn = NULL; b->eline = NULL;
  m->nelem = 0; b->cap_e = b->cap_c = 0;
}

/* $Elements after its header (nb blocks, ne elements): as fast_nodes */
static int fast_elements(rd_t *r, build_t *b, size_t nb, size_t ne) {
  hv_mesh *m = b->m;
  size_t pos = r->pos, i, total = 0, nconn = 0;
  long line = r->line;
  segs_t S = {0};
  seg_t proto = {0};
  int ok = end_header(r);
  if (ok && r->version == 22) {
    proto.kind = SG_ELEM22;
    ok = cut(r, &S, ne, proto) && !parse_segs(&S, b, r, 0);
    for (i = 0; ok && i < S.n; i++) { size_t c = S.v[i].cbase; S.v[i].cbase = nconn; nconn += c; }
    total = ne;
  }
  for (i = 0; ok && r->version >= 40 && i < nb && total < ne; i++) {
    long long h[4]; /* entity dimension, entity tag (4.0: tag, dimension), type, count */
    int nn = 0;
    const char *s;
    ok = ln_header(r, h, 4) && h[3] >= 0 && (size_t)h[3] <= ne - total && /* the type is checked per element: */
         (!h[3] || known_type(h[2], &nn));
    if (!ok) break;
    proto.kind = SG_ELEM41; proto.aux = (int)h[2]; proto.nn = nn;
    proto.first = total; proto.cbase = nconn;
    s = r->buf + r->pos;
    ok = cut(r, &S, (size_t)h[3], proto) &&
         /* 1 + nn fields of 2 bytes at least a line: else conn would be sized by the claim */
         (size_t)(r->buf + r->pos - s) / (2 * (1 + (size_t)nn)) >= (size_t)h[3];
    total += (size_t)h[3]; nconn += (size_t)h[3] * (size_t)nn;
  }
  ok = ok && total == ne;
  if (ok) {
    /* ne lines and nconn node fields of at least 2 bytes each are there (cut, the checks above) */
    m->gmsh_type = malloc(sizeof(int) * (ne ? ne : 1));
    m->tag = malloc(sizeof(int64_t) * (ne ? ne : 1));
    m->conn_ptr = malloc(sizeof(size_t) * (ne + 1));
    m->conn = malloc(sizeof(size_t) * (nconn ? nconn : 1));
    b->eline = malloc(sizeof(long) * (ne ? ne : 1));
    if (!m->gmsh_type || !m->tag || !m->conn_ptr || !m->conn || !b->eline) { nomem(r, "the elements"); ok = 0; }
    hv__hint_huge(m->conn, sizeof(size_t) * nconn);
    hv__hint_huge(m->conn_ptr, sizeof(size_t) * (ne + 1));
  }
  if (ok) {
    m->conn_ptr[0] = 0;
    ok = !parse_segs(&S, b, r, 1);
  }
  free(S.v);
  if (ok) { m->nelem = ne; b->cap_e = ne; b->cap_c = nconn; }
  else { drop_elements(b); r->pos = pos; r->line = line; }
  return ok;
}

static int read_format(rd_t *r) {
  double v; long long ft, ds;
  if (read_f64(r, &v, "the format version")) return r->rc;
  if (v >= 2.0 && v < 3.0) r->version = 22;
  else if (v >= 4.0 && v < 4.1) r->version = 40;
  else if (v >= 4.1 && v < 5.0) r->version = 41;
  else return fail(r, "MSH version %g is not supported (hovalid reads 2.2, 4.0 and 4.1; Gmsh converts others:"
                   " gmsh FILE -save -format msh41)", v);
  if (read_i64(r, &ft, "the file type") || read_i64(r, &ds, "the data size")) return r->rc;
  if (ft != 0 && ft != 1) return fail(r, "file type must be 0 (ASCII) or 1 (binary), not %lld", ft);
  /* the data size: sizeof(double) in 2.2, sizeof(size_t) of the writer in 4.1
   * (4 from 32-bit writers: PETSc's gmsh-3d-binary-32.msh; Gmsh itself reads
   * only its own machine's size_t; 4.0 files: 8 only); it matters in binary
   * files only */
  if (ds != 8 && !(ds == 4 && r->version == 41))
    return fail(r, "data size must be 8%s, not %lld", r->version == 41 ? " or 4" : "", ds);
  r->zs = (int)ds;
  r->binary = (int)ft;
  if (r->binary) {
    end_line(r);
    int32_t one;
    if (bin_take(r, &one, 4, "the endianness marker")) return r->rc;
    if (one != 1) {
      unsigned char *b = (unsigned char *)&one;
      if (b[0] == 0 && b[3] == 1) r->swap = 1;
      else return fail(r, "bad endianness marker in binary file");
    }
  }
  return expect(r, "$EndMeshFormat");
}

static int read_entities_bin(rd_t *r) {
  size_t cnt[4], i, k, n;
  int d;
  for (d = 0; d < 4; d++) if (get_size(r, &cnt[d], "an entity count")) return r->rc;
  /* 4.1 gives a point entity its coordinates, 4.0 a bounding box like the others */
  size_t pbox = r->version == 41 ? 3 : 6;
  /* the fewest bytes of an entity: tag, bounding box, 0 physical tags (and 0 bounding entities) */
  size_t z = (size_t)r->zs;
  for (d = 0; d < 4; d++) if (need(r, cnt[d], d ? 4 + 48 + 2 * z : 4 + 8 * pbox + z, "entities")) return r->rc;
  for (d = 0; d < 4; d++)
    for (i = 0; i < cnt[d]; i++) {
      long long tag; double x;
      if (get_int(r, &tag, "an entity tag")) return r->rc;
      for (k = 0; k < (d == 0 ? pbox : 6u); k++) if (get_f64(r, &x, "an entity bounding box")) return r->rc;
      if (get_size(r, &n, "a physical tag count") || need(r, n, 4, "physical tags")) return r->rc;
      r->pos += 4 * n;
      if (d > 0) {
        if (get_size(r, &n, "a bounding entity count") || need(r, n, 4, "bounding entities")) return r->rc;
        r->pos += 4 * n;
      }
    }
  end_line(r);
  return expect(r, "$EndEntities");
}

static int grow_nodes(rd_t *r, build_t *b, size_t n) {
  hv_mesh *m = b->m;
  size_t bx, bt;
  if (hv__array_ovf(n ? n : 1, 3 * sizeof(double), 0, &bx) || hv__array_ovf(n ? n : 1, sizeof(size_t), 0, &bt))
    return nomem(r, "the nodes");
  double *x = realloc(m->xyz, bx);
  size_t *t = realloc(b->ntag, bt);
  if (x) m->xyz = x;
  if (t) b->ntag = t;
  if (!x || !t) return nomem(r, "the nodes");
  hv__hint_huge(x, bx);
  hv__hint_huge(t, bt);
  return 0;
}

/* a binary 4.1 node block after its header: cnt tags, then cnt records of x, y,
 * z and npar parametric coordinates, into nodes first.. */
static int bin_nodes41(rd_t *r, build_t *b, size_t first, size_t cnt, int npar) {
  hv_mesh *m = b->m;
  size_t rec = 8 * (3 + (size_t)npar), z = (size_t)r->zs;
  long long j, n = (long long)cnt;
  if (need(r, cnt, z + rec, "nodes in the block")) return r->rc;
  const char *tg = r->buf + r->pos, *xs = tg + z * cnt;
  int sw = r->swap, zs = r->zs;
#pragma omp parallel for schedule(static) if (n > HV__BIN_PAR)
  for (j = 0; j < n; j++) {
    const char *p = xs + rec * (size_t)j;
    double *x = m->xyz + 3 * (first + (size_t)j);
    b->ntag[first + (size_t)j] = (size_t)ld_uz(tg + z * (size_t)j, zs, sw);
    x[0] = ld_f64(p, sw); x[1] = ld_f64(p + 8, sw); x[2] = ld_f64(p + 16, sw);
  }
  r->pos += cnt * (z + rec);
  return 0;
}

/* binary 2.2 and 4.0 nodes: cnt records of a 4-byte tag, x, y, z and npar
 * parametric coordinates (4.0), into nodes first..; tags below lo (2.2: 0,
 * 4.0: 1, as Gmsh numbers them) are refused */
static int bin_nodes_i32(rd_t *r, build_t *b, size_t first, size_t cnt, int npar, int32_t lo) {
  hv_mesh *m = b->m;
  size_t rec = 4 + 8 * (3 + (size_t)npar);
  long long j, n = (long long)cnt, bad = n;
  const char *s = r->buf + r->pos;
  int sw = r->swap;
  if (need(r, cnt, rec, r->version == 22 ? "nodes" : "nodes in the block")) return r->rc;
#pragma omp parallel for schedule(static) reduction(min : bad) if (n > HV__BIN_PAR)
  for (j = 0; j < n; j++) {
    const char *p = s + rec * (size_t)j;
    double *x = m->xyz + 3 * (first + (size_t)j);
    int32_t t = ld_i32(p, sw);
    if (t < lo && j < bad) bad = j;
    b->ntag[first + (size_t)j] = (size_t)(uint32_t)t;
    x[0] = ld_f64(p + 4, sw); x[1] = ld_f64(p + 12, sw); x[2] = ld_f64(p + 20, sw);
  }
  if (bad < n) {
    int32_t t = ld_i32(s + rec * (size_t)bad, sw);
    if (t < 0) return fail(r, "negative node %s %d", r->version == 22 ? "number" : "tag", (int)t);
    return fail(r, "node tag 0 (Gmsh's node tags start at 1)");
  }
  r->pos += rec * cnt;
  return 0;
}

static int read_nodes(rd_t *r, build_t *b) {
  hv_mesh *m = b->m;
  size_t nb = 1, nn, i, j, total = 0, lo, hi;
  if (b->have_nodes++) return fail(r, "a second $Nodes section");
  if (r->version == 41) {
    if (get_size(r, &nb, "the number of node blocks") || get_size(r, &nn, "the number of nodes") ||
        get_size(r, &lo, "the minimum node tag") || get_size(r, &hi, "the maximum node tag")) return r->rc;
  } else if (r->version == 40) {
    if (get_size(r, &nb, "the number of node blocks") || get_size(r, &nn, "the number of nodes")) return r->rc;
  } else if (read_count(r, &nn, "the number of nodes")) return r->rc;
  /* the fewest bytes of a node: a tag and 3 coordinates (ASCII: 2 bytes a
   * number, with its separator), and of a 4.x block header */
  if (need(r, nn, r->binary ? (r->version == 41 ? 32 : 28) : 8, "nodes")) return r->rc;
  if (r->version >= 40 && need(r, nb, r->binary ? 20 : 8, "node blocks")) return r->rc;
  if (r->version == 22 && r->binary) end_line(r);
  if (grow_nodes(r, b, nn)) return r->rc;
  if (!r->binary && r->seg) {
    if (fast_nodes(r, b, nb, nn)) { m->nnodes = nn; r->nfast++; return expect(r, "$EndNodes"); }
    if (r->rc) return r->rc;
  }
  if (r->binary && r->version == 22) {
    if (bin_nodes_i32(r, b, 0, nn, 0, 0)) return r->rc;
    total = nn; nb = 0;
  }
  for (i = 0; i < nb; i++) {
    size_t cnt = nn;
    long long edim = 0, etag, par = 0;
    int npar = 0;
    if (r->version == 41) {
      if (get_int(r, &edim, "an entity dimension") || get_int(r, &etag, "an entity tag") ||
          get_int(r, &par, "the parametric flag") || get_size(r, &cnt, "a node count")) return r->rc;
    } else if (r->version == 40) {
      if (get_int(r, &etag, "an entity tag") || get_int(r, &edim, "an entity dimension") ||
          get_int(r, &par, "the parametric flag") || get_size(r, &cnt, "a node count")) return r->rc;
    }
    if (r->version >= 40) {
      if (edim < 0 || edim > 3) return fail(r, "entity dimension %lld out of range", edim);
      if (cnt > nn - total) return fail(r, "node blocks hold more nodes than the %zu announced", nn);
      npar = r->version == 41 ? (par ? (int)edim : 0) : npar40(par, edim);
    }
    if (r->binary) {
      if (r->version == 41 ? bin_nodes41(r, b, total, cnt, npar) : bin_nodes_i32(r, b, total, cnt, npar, 1))
        return r->rc;
      total += cnt;
      continue;
    }
    if (r->version == 41)
      for (j = 0; j < cnt; j++)
        if (get_size(r, &b->ntag[total + j], "a node tag")) return r->rc;
    for (j = 0; j < cnt; j++) {
      double *x = m->xyz + 3 * (total + j);
      int k;
      if (r->version == 22) {
        long long t;
        if (get_int(r, &t, "a node number")) return r->rc;
        if (t < 0) return fail(r, "negative node number %lld", t);
        b->ntag[total + j] = (size_t)t;
      } else if (r->version == 40) {
        long long t;
        if (get_int(r, &t, "a node tag")) return r->rc;
        if (t < 0) return fail(r, "negative node tag %lld", t);
        if (t == 0) return fail(r, "node tag 0 (Gmsh's node tags start at 1)");
        b->ntag[total + j] = (size_t)t;
      }
      if (get_f64(r, &x[0], "a coordinate") || get_f64(r, &x[1], "a coordinate") ||
          get_f64(r, &x[2], "a coordinate")) return r->rc;
      for (k = 0; k < npar; k++) { double u; if (get_f64(r, &u, "a parametric coordinate")) return r->rc; }
    }
    total += cnt;
  }
  if (total != nn) return fail(r, "node blocks hold %zu nodes, %zu announced", total, nn);
  m->nnodes = nn;
  if (r->binary) end_line(r);
  return expect(r, "$EndNodes");
}

/* a binary element block after its header: cnt elements of the Gmsh type
 * (4.1: tag and node tags of the data size, 8 or 4 bytes; 2.2: 4-byte
 * number, ntags tags, node numbers; 4.0: 4-byte tag and node tags, i.e.
 * 2.2's with ntags 0) */
static int bin_elements(rd_t *r, build_t *b, long long type, size_t cnt, size_t ntags) {
  hv_mesh *m = b->m;
  int nn, sw = r->swap, v41 = r->version == 41, zs = r->zs;
  size_t per, base, e0 = m->nelem, nc;
  long long j, n = (long long)cnt, bad = n;
  if (!cnt) return 0;
  if (!known_type(type, &nn)) {
    long long tag = 0;
    if (v41) { size_t t; if (get_size(r, &t, "an element tag")) return r->rc; tag = (long long)t; }
    else if (get_int(r, &tag, "an element number")) return r->rc;
    return fail(r, "unknown element type %lld (element %lld)", type, tag);
  }
  if (v41) per = (size_t)r->zs * (1 + (size_t)nn);
  else if (hv__add_ovf(ntags, 1 + (size_t)nn, &per) || hv__mul_ovf(per, 4, &per)) per = SIZE_MAX;
  if (need(r, cnt, per, "elements in the block")) return r->rc;
  nc = cnt * (size_t)nn; /* no overflow: cnt * per fits */
  if (reserve(r, b, cnt, nc)) return r->rc;
  base = m->conn_ptr[e0];
  const char *s = r->buf + r->pos;
  long line = r->line;
#pragma omp parallel for schedule(static) reduction(min : bad) if (n > HV__BIN_PAR)
  for (j = 0; j < n; j++) {
    const char *p = s + per * (size_t)j;
    size_t e = e0 + (size_t)j, *cn = m->conn + base + (size_t)j * (size_t)nn;
    int k;
    if (v41) {
      m->tag[e] = (int64_t)ld_uz(p, zs, sw);
      for (k = 0; k < nn; k++) cn[k] = (size_t)ld_uz(p + zs + zs * (size_t)k, zs, sw);
    } else {
      const char *q = p + 4 * (1 + ntags);
      m->tag[e] = ld_i32(p, sw);
      for (k = 0; k < nn; k++) {
        int32_t x = ld_i32(q + 4 * (size_t)k, sw);
        if (x < 0 && j < bad) bad = j;
        cn[k] = (size_t)(uint32_t)x;
      }
    }
    m->gmsh_type[e] = (int)type;
    m->conn_ptr[e + 1] = base + ((size_t)j + 1) * (size_t)nn;
    b->eline[e] = line;
  }
  if (bad < n) {
    const char *q = s + per * (size_t)bad + 4 * (1 + ntags);
    while (ld_i32(q, sw) >= 0) q += 4;
    return fail(r, "negative node number %d", (int)ld_i32(q, sw));
  }
  m->nelem += cnt;
  r->pos += cnt * per;
  return 0;
}

static int read_elements(rd_t *r, build_t *b) {
  hv_mesh *m = b->m;
  size_t nb = 1, ne, i, j, total = 0, lo, hi;
  if (r->version == 41) {
    if (get_size(r, &nb, "the number of element blocks") || get_size(r, &ne, "the number of elements") ||
        get_size(r, &lo, "the minimum element tag") || get_size(r, &hi, "the maximum element tag")) return r->rc;
  } else if (r->version == 40) {
    if (get_size(r, &nb, "the number of element blocks") || get_size(r, &ne, "the number of elements")) return r->rc;
  } else if (read_count(r, &ne, "the number of elements")) return r->rc;
  /* the fewest bytes of an element (of a type without nodes): its tag; 2.2
   * ASCII: number, type, tag count */
  if (need(r, ne, r->binary ? (r->version == 41 ? 8 : 4) : (r->version >= 40 ? 2 : 6), "elements")) return r->rc;
  if (r->version == 22 && r->binary) end_line(r);
  if (!r->binary && r->seg) {
    if (fast_elements(r, b, nb, ne)) { r->nfast++; return expect(r, "$EndElements"); }
    if (r->rc) return r->rc;
  }
  if (r->version == 22) nb = ne; /* upper bound: ASCII elements come one by one */
  for (i = 0; i < nb && total < ne; i++) {
    long long edim, etag, type, ntags = 0;
    size_t cnt = 1;
    if (r->version == 41) {
      if (get_int(r, &edim, "an entity dimension") || get_int(r, &etag, "an entity tag") ||
          get_int(r, &type, "an element type") || get_size(r, &cnt, "an element count")) return r->rc;
    } else if (r->version == 40) {
      if (get_int(r, &etag, "an entity tag") || get_int(r, &edim, "an entity dimension") ||
          get_int(r, &type, "an element type") || get_size(r, &cnt, "an element count")) return r->rc;
    } else if (r->binary) {
      size_t c2, nt;
      if (get_int(r, &type, "an element type") || get_size(r, &c2, "an element count") ||
          get_size(r, &nt, "a tag count")) return r->rc;
      cnt = c2; ntags = (long long)nt;
    }
    if (cnt > ne - total) return fail(r, "element blocks hold more elements than the %zu announced", ne);
    if (r->binary) {
      if (bin_elements(r, b, type, cnt, (size_t)ntags)) return r->rc;
      total += cnt;
      continue;
    }
    for (j = 0; j < cnt; j++) {
      long long tag, k;
      int nn;
      size_t *cn;
      if (r->version >= 40) {
        size_t t;
        if (get_size(r, &t, "an element tag")) return r->rc;
        tag = (long long)t;
      } else {
        if (read_i64(r, &tag, "an element number") || read_i64(r, &type, "an element type") ||
            read_i64(r, &ntags, "a tag count")) return r->rc;
        if (ntags < 0 || ntags > 1000) return fail(r, "bad tag count %lld", ntags);
        for (k = 0; k < ntags; k++) { long long x; if (read_i64(r, &x, "an element tag")) return r->rc; }
      }
      if (!known_type(type, &nn))
        return fail(r, "unknown element type %lld (element %lld)", type, tag);
      /* any node count (up to Gmsh's 1000): types this tool does not
       * certify are kept and skipped; room for one element is bounded */
      if (reserve(r, b, 1, (size_t)nn)) return r->rc;
      cn = m->conn + m->conn_ptr[m->nelem];
      for (k = 0; k < nn; k++) if (get_size(r, &cn[k], "a node tag")) return r->rc;
      add_elem(r, b, (int)type, tag, nn);
    }
    total += cnt;
  }
  if (total != ne) return fail(r, "found %zu elements, %zu announced", total, ne);
  if (r->binary) end_line(r);
  return expect(r, "$EndElements");
}

/* node tags -> indices; errors name the element.  Gmsh's tags are nearly
 * contiguous: a dense table when the largest tag allows it, else binary search. */
static int resolve(rd_t *r, build_t *b) {
  hv_mesh *m = b->m;
  size_t i, n = m->nnodes, maxtag = 0;
  for (i = 0; i < n; i++) if (b->ntag[i] > maxtag) maxtag = b->ntag[i];
  if (maxtag <= 4 * n + 65536) { /* at most 4 entries a node (and 512 KiB) */
    size_t *dense = malloc(sizeof(size_t) * (maxtag + 1)), none = (size_t)-1;
    long long e, ne = (long long)m->nelem, bad = ne;
    if (!dense) return nomem(r, "the node tags");
    hv__hint_huge(dense, sizeof(size_t) * (maxtag + 1));
    memset(dense, 0xff, sizeof(size_t) * (maxtag + 1)); /* every entry none */
    for (i = 0; i < n; i++) {
      if (dense[b->ntag[i]] != none) {
        size_t t = b->ntag[i];
        free(dense);
        r->line = b->nodes_line;
        return fail(r, "node tag %zu defined twice in $Nodes", t);
      }
      dense[b->ntag[i]] = i;
    }
    /* in parallel: an element with an undefined node is left as it is, and
     * the first such element is the one reported, as by a sequential loop */
#pragma omp parallel for schedule(static) reduction(min : bad) if (ne > 100000)
    for (e = 0; e < ne; e++) {
      size_t k, a = m->conn_ptr[e], z = m->conn_ptr[e + 1];
      for (k = a; k < z && m->conn[k] <= maxtag && dense[m->conn[k]] != none; k++) continue;
      if (k < z) { if (e < bad) bad = e; continue; }
      for (k = a; k < z; k++) m->conn[k] = dense[m->conn[k]];
    }
    if (bad < ne) {
      size_t k = m->conn_ptr[bad];
      while (m->conn[k] <= maxtag && dense[m->conn[k]] != none) k++;
      free(dense);
      r->line = b->eline[bad];
      return fail(r, "element %lld refers to node %zu, which is not defined", (long long)m->tag[bad], m->conn[k]);
    }
    free(dense);
    return 0;
  }
  tagmap_t *map = malloc(sizeof(tagmap_t) * (n ? n : 1));
  if (!map) return nomem(r, "the node tags");
  for (i = 0; i < n; i++) { map[i].tag = b->ntag[i]; map[i].idx = i; }
  qsort(map, n, sizeof *map, cmp_tag);
  for (i = 1; i < n; i++)
    if (map[i].tag == map[i - 1].tag) {
      size_t t = map[i].tag;
      free(map);
      r->line = b->nodes_line;
      return fail(r, "node tag %zu defined twice in $Nodes", t);
    }
  for (i = 0; i < m->nelem; i++) {
    size_t k;
    for (k = m->conn_ptr[i]; k < m->conn_ptr[i + 1]; k++) {
      tagmap_t key = {m->conn[k], 0}, *f = bsearch(&key, map, n, sizeof *map, cmp_tag);
      if (!f) {
        size_t t = m->conn[k];
        free(map);
        r->line = b->eline[i];
        return fail(r, "element %lld refers to node %zu, which is not defined", (long long)m->tag[i], t);
      }
      m->conn[k] = f->idx;
    }
  }
  free(map);
  return 0;
}

int hv_read_msh(const char *path, hv_mesh *m, char *err, size_t errlen) {
  return hv__read_msh(path, m, err, errlen, HV__MSH_SEG, NULL);
}

int hv__read_msh(const char *path, hv_mesh *m, char *err, size_t errlen, size_t seg, int *nfast) {
  char *buf;
  size_t len;
  int e;
  if (!m) return HV_EINVAL;
  memset(m, 0, sizeof *m);
  if (nfast) *nfast = 0;
  if (err && errlen) err[0] = 0;
  if ((e = hv__load_file(path, &buf, &len, err, errlen))) return e;
  e = hv__read_msh_buf(path, buf, len, m, err, errlen, seg, nfast);
  free(buf);
  return e;
}

int hv__read_msh_buf(const char *path, char *buf, size_t len, hv_mesh *m, char *err, size_t errlen,
                     size_t seg, int *nfast) {
  rd_t r;
  build_t b;
  size_t i;
  memset(m, 0, sizeof *m);
  memset(&r, 0, sizeof r);
  memset(&b, 0, sizeof b);
  r.path = path; r.err = err; r.errlen = errlen; r.line = 1; r.seg = seg;
  if (nfast) *nfast = 0;
  if (err && errlen) err[0] = 0;
  r.buf = buf; r.len = len;
  b.m = m;
  int have_format = 0, have_nodes = 0, have_elems = 0;
  while (!r.rc) {
    const char *t; size_t n = token(&r, &t);
    char name[64];
    long hline;
    if (!n) break;
    if (t[0] != '$' || n > 60 || memchr(t, 0, n)) {
      show(name, t, n); fail(&r, "expected a section header ($Name), found '%s'", name); break;
    }
    memcpy(name, t + 1, n - 1); name[n - 1] = 0;
    hline = r.line;
    if (r.binary && r.version >= 40) end_line(&r); /* binary data starts on the next line */
    if (!have_format && (!strcmp(name, "NOD") || !strcmp(name, "ENDNOD"))) {
      fail(&r, "a Gmsh MSH 1 file ($%s): not supported (hovalid reads MSH 2.2, 4.0 and 4.1; Gmsh converts it:"
           " gmsh FILE -save -format msh41)", name);
      break;
    }
    if (!have_format && strcmp(name, "MeshFormat")) { fail(&r, "the file must start with $MeshFormat"); break; }
    if (!strcmp(name, "MeshFormat")) { if (have_format++) fail(&r, "a second $MeshFormat"); else read_format(&r); }
    else if (!strcmp(name, "Nodes")) { have_nodes = 1; b.nodes_line = hline; read_nodes(&r, &b); }
    else if (!strcmp(name, "Elements")) { if (have_elems++) fail(&r, "a second $Elements section"); else read_elements(&r, &b); }
    else if (!strcmp(name, "Entities") && r.binary) read_entities_bin(&r);
    else if (!strcmp(name, "PartitionedEntities")) fail(&r, "partitioned meshes ($PartitionedEntities) are not supported");
    else if (!strncmp(name, "End", 3)) fail(&r, "unexpected $%s", name);
    else skip_section(&r, name);
  }
  if (!r.rc && !have_format) fail(&r, "empty file: no $MeshFormat");
  if (!r.rc && !have_nodes) fail(&r, "no $Nodes section");
  if (!r.rc && !have_elems) fail(&r, "no $Elements section");
  if (!r.rc) resolve(&r, &b);
  free(b.ntag);
  free(b.eline);
  if (nfast) *nfast = r.nfast;
  if (r.rc) { hv_mesh_free(m); return r.rc; }
  m->dim = 0;
  for (i = 0; i < m->nelem; i++) {
    int d = 0;
    if (i && m->gmsh_type[i] == m->gmsh_type[i - 1]) continue; /* types come in runs */
    hv_gmsh_type_info(m->gmsh_type[i], &d, NULL, NULL);
    if (d > m->dim) m->dim = d;
  }
  m->planar = m->dim == 2;
  for (i = 1; i < m->nnodes && m->planar; i++) if (m->xyz[3 * i + 2] != m->xyz[2]) m->planar = 0;
  if (!m->conn_ptr) {
    m->conn_ptr = calloc(1, sizeof(size_t));
    if (!m->conn_ptr) { nomem(&r, "the elements"); hv_mesh_free(m); return HV_ENOMEM; }
  }
  return 0;
}

void hv_mesh_free(hv_mesh *m) {
  if (!m) return;
  free(m->xyz); free(m->gmsh_type); free(m->tag); free(m->conn_ptr); free(m->conn);
  free(m->basis); free(m->weights);
  memset(m, 0, sizeof *m);
}
