/* hovalid: the command-line tool. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <time.h>
#include <errno.h>
#include <unistd.h>
#include <sys/stat.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#include "hovalid.h"
#include "fmt.h"

static const char *usage =
  "usage: hovalid [options] FILE...\n"
  "\n"
  "Certify the geometric validity of curved (high-order) finite elements: for every\n"
  "element, prove that the Jacobian determinant J is > 0 on the whole reference element\n"
  "(valid), or exhibit a point where J <= 0 (invalid, with the witness), or -- only when\n"
  "the per-element budget runs out -- say undecided with proved bounds on min J.\n"
  "\n"
  "Input, recognised by content (FILE '-' is standard input): Gmsh .msh files\n"
  "(MSH 2.2 and 4.1, ASCII and binary); VTK unstructured grids\n"
  "(.vtu XML, ascii or inline binary; legacy ASCII .vtk) with Lagrange, Bezier (rational\n"
  "with RationalWeights) and quadratic cells; MFEM meshes (v1.0-v1.3, straight and curved:\n"
  "H1, H1Pos, L2 and legacy nodes; ids are MFEM's 0-based element numbers); MFEM NURBS\n"
  "meshes (every knot span of every patch is certified; CSV rows patch:i:j[:k]); Exodus II\n"
  "files (through the Exodus library, when built with it); CGNS files\n"
  "(unstructured zones, through the CGNS library; CSV rows are CGNS element numbers, zone\n"
  "by zone).  Triangles and tets of order 1-4, quads and hexes of order 1-3, prisms of\n"
  "order 1-2, pyramids of order 1-4, serendipity quad8, hex20, prism15, pyr13; 2D elements\n"
  "off a z = const plane are certified as surfaces (n . n0 > 0).  Elements of lower\n"
  "dimension than the mesh (boundary faces), unsupported types and nodes at neither\n"
  "equispaced nor MFEM Gauss-Lobatto points (MFEM's open and closed Gauss-Legendre\n"
  "bases of order >= 3) are skipped and counted by type.\n"
  "\n"
  "Options:\n"
  "  --json               print a machine-readable summary (JSON) instead of text\n"
  "  --elements=OUT.csv   write one row per certified element:\n"
  "                       element,type,verdict,jmin_lower,jmin_upper,witness,status,subdomains,exact\n"
  "                       (witness: reference coordinates, then ':' and the physical point;\n"
  "                       numbers with the fewest digits that read back as the same double)\n"
  "  -j N, --threads=N    threads for reading and certifying (default: all cores);\n"
  "                       results do not depend on N\n"
  "  --exact=MODE         auto (default): GMP integers only where the double-precision\n"
  "                       filter cannot decide; always: exact for every element; never:\n"
  "                       double only (an undecidable sign gives undecided, never a guess)\n"
  "  --budget=N           sub-domains examined per element before undecided (default 4096)\n"
  "  --max-depth=N        smallest piece: sub-domains 2^-N the size of the element are not\n"
  "                       split further (default 50, at most 1000); undecided pieces are\n"
  "                       reported as 'depth', a spent budget as 'budget'\n"
  "  --no-classify        do not tell reversed from tangled (saves work on invalid elements)\n"
  "  -h, --help           this help;  --version  the version\n"
  "\n"
  "J is d x / d xi on hovalid's reference elements: unit simplex, [0,1]^n for quads and\n"
  "hexes, unit triangle x [0,1] for prisms (Gmsh's [-1,1] boxes give J / 2^n).\n"
  "\n"
  "Exit status: 0 all valid, 1 some invalid, 2 some undecided and none invalid,\n"
  "3 bad usage, unreadable input or unwritable output (then no CSV is left).\n"
  "\n"
  "Example:  hovalid -j 2 --elements=report.csv mesh.msh\n";


/* the process's umask (read by setting it back): the CSV gets the mode fopen would give */
static mode_t old_umask(void) {
  mode_t m = umask(022);
  umask(m);
  return m;
}

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static void fmt_g(char *b, size_t n, double x) {
  if (isinf(x)) snprintf(b, n, x > 0 ? "inf" : "-inf");
  else snprintf(b, n, "%.17g", x);
}

#define NTYPE 256
/* elements certified per block (results through one reused buffer of this
 * size, 5 MB, allocated and touched before reading).  Every block is one
 * OpenMP region whose end waits for every thread: with passive waiting (see
 * passive_wait) each region costs a wake-up, and a descheduled thread on a busy
 * machine delays it, so fewer blocks are better -- but the results should stay
 * in the cache: 2e5 P2 triangles, one thread, 9.1 ms with blocks of 16 384,
 * 8.9 ms with 65 536, 10.1 ms with 262 144; two threads with passive waiting
 * 1.33x, 1.66x and 1.89x faster than one. */
#ifndef HV_CLI_BLOCK
#define HV_CLI_BLOCK 65536
#endif
/* MFEM's geometry numbers (Geometry::Type) */
static const char *mfem_geom_name(int g) {
  static const char *nm[8] = {"point", "segment", "triangle", "square", "tetrahedron", "cube", "prism", "pyramid"};
  return g >= 0 && g < 8 ? nm[g] : "?";
}

typedef struct {
  long long n[4];            /* per verdict */
  long long st[16];          /* per status */
  long long by_type[NTYPE][4];
  long long skip[5][NTYPE]; /* per hv_mesh_skip_reason, per Gmsh type */
  long long skip_vtk[NTYPE]; /* VTK cell types without a Gmsh twin */
  long long skip_mfem[8][33]; /* MFEM elements without a Gmsh type: [geometry][order] (hv_read_mfem) */
  long long skip_cgns[NTYPE]; /* CGNS element types without a Gmsh twin, structured zones */
  int nexo, exo_type[64];    /* Exodus topologies without a Gmsh twin (hv_exodus_type_name) */
  long long exo_n[64];
  double jlo, jhi;
  long long subdivided, exact;
  long long surface;         /* 2D elements certified as surfaces (n . n0 > 0) */
  double tread, tcert, tcsv; /* tcsv: formatting and writing the CSV's rows */
  /* patch spans, by kind and degrees ("nurbs2x2", "bspline1x1x1") */
  int nkind;
  char kind[64][24];
  long long by_kind[64][4];
} stats_t;

/* the verdict of one certified element or span into the totals */
static void tally(stats_t *S, const hv_result *r) {
  S->n[r->verdict]++;
  S->st[r->status]++;
  if (r->jmin_lower < S->jlo) S->jlo = r->jmin_lower;
  if (r->jmin_upper < S->jhi) S->jhi = r->jmin_upper;
  if (r->subdomains > 1) S->subdivided++;
  if (r->exact) S->exact++;
}

/* CSV rows: formatted with fmt.c's shortest round-trip digits into memory
 * (no stdio per field), a block's rows in parallel chunks, written in order:
 * the bytes do not depend on the thread count. */
#define CSV_ROW_MAX 400   /* a row but its file column: id <= 64, type <= 24, 8 doubles, ... */
#define CSV_CHUNKS 64     /* chunks per block (each one task) */
typedef struct {
  char *buf;
  size_t len, cap;
} chunk_t;

static char *put_str(char *p, const char *s) {
  size_t n = strlen(s);
  memcpy(p, s, n);
  return p + n;
}

/* room for one more row of at most need bytes (the buffer is kept for the next block) */
static int chunk_room(chunk_t *c, size_t need) {
  if (c->cap - c->len >= need) return 0;
  size_t cap = c->cap < 65536 ? 65536 : c->cap;
  while (cap - c->len < need) {
    if (cap > SIZE_MAX / 2) return -1;
    cap *= 2;
  }
  char *b = realloc(c->buf, cap);
  if (!b) return -1;
  c->buf = b; c->cap = cap;
  return 0;
}

/* one row, the id already written at p: ",type,verdict,lo,hi,witness,status,subdomains,exact[,file]\n" */
static char *csv_rest(char *p, const char *type, const hv_result *r, const char *file) {
  int i;
  *p++ = ','; p = put_str(p, type);
  *p++ = ','; p = put_str(p, hv_verdict_name(r->verdict));
  *p++ = ','; p = hv__fmt_double(p, r->jmin_lower);
  *p++ = ','; p = hv__fmt_double(p, r->jmin_upper);
  *p++ = ',';
  if (r->verdict == HV_INVALID) {
    for (i = 0; i < 3; i++) { p = hv__fmt_double(p, r->witness_ref[i]); *p++ = ' '; }
    *p++ = ':';
    for (i = 0; i < 3; i++) { *p++ = ' '; p = hv__fmt_double(p, r->witness_xyz[i]); }
  }
  *p++ = ','; p = put_str(p, hv_status_name(r->status));
  *p++ = ','; p = hv__fmt_i64(p, r->subdomains);
  *p++ = ','; p = hv__fmt_i64(p, r->exact);
  if (file) { *p++ = ','; p = put_str(p, file); }
  *p++ = '\n';
  return p;
}

/* the rows of one block of certified mesh elements (skipped ones have none):
 * chunks formatted in parallel, each written when the ones before it are (an
 * ordered loop: writing overlaps formatting).  Returns 0, HV_ENOMEM, or
 * HV_EIO when a write failed (errno says why). */
static int csv_block(FILE *out, chunk_t *ch, const hv_mesh *m, size_t b0, size_t nb, const hv_result *res,
                     const char *const *tname, const char *file) {
  size_t per = (nb + CSV_CHUNKS - 1) / CSV_CHUNKS, rowmax = CSV_ROW_MAX + (file ? strlen(file) : 0);
  int c, rc = 0, werr = 0;
#pragma omp parallel for ordered schedule(dynamic, 1) if (nb >= 2 * CSV_CHUNKS)
  for (c = 0; c < CSV_CHUNKS; c++) {
    chunk_t *k = &ch[c];
    size_t e, lo = (size_t)c * per, hi = lo + per < nb ? lo + per : nb;
    int fail = 0;
    k->len = 0;
    for (e = lo; e < hi; e++) {
      const hv_result *r = &res[e];
      int g = m->gmsh_type[b0 + e];
      if (r->verdict == HV_SKIPPED) continue;
      if (chunk_room(k, rowmax)) { fail = 1; break; }
      char *p = k->buf + k->len;
      p = hv__fmt_i64(p, m->tag[b0 + e]);
      if (g >= 0 && g < NTYPE) p = csv_rest(p, tname[g], r, file);
      else {
        hv_elemtype t = {0, 0, 0};
        hv_type_from_gmsh(g, &t);
        p = csv_rest(p, hv_type_name(&t), r, file);
      }
      k->len = (size_t)(p - k->buf);
    }
#pragma omp ordered
    {
      /* after a failure nothing more is written (the CSV is dropped anyway) */
      if (!rc && fail) rc = HV_ENOMEM;
      if (!rc && k->len && fwrite(k->buf, 1, k->len, out) != k->len) { rc = HV_EIO; werr = errno; }
    }
  }
  if (rc == HV_EIO) errno = werr; /* errno is per thread */
  return rc;
}

/* an MFEM NURBS file: every non-empty span of every patch is a row */
static int run_nurbs(const char *path, hv_nurbs_mesh *pnm, hv_workspace *ws, const hv_options *opt, int nthreads,
                     stats_t *S, FILE *out, chunk_t *ch, const char *csv, int multi) {
  hv_nurbs_mesh nm = *pnm;
  int rc, i;
  /* every span of every patch, in one array; patches certified in parallel */
  size_t *off = malloc(sizeof(size_t) * (size_t)(nm.npatch + 1));
  hv_result *all = NULL;
  if (!off) { hv_nurbs_mesh_free(&nm); return HV_ENOMEM; }
  off[0] = 0;
  for (i = 0; i < nm.npatch; i++) {
    int ns[3];
    size_t tot;
    hv_patch_spans(&nm.patch[i], ns, &tot);
    off[i + 1] = off[i] + tot;
  }
  all = malloc(sizeof(hv_result) * (off[nm.npatch] + 1));
  if (!all) { free(off); hv_nurbs_mesh_free(&nm); return HV_ENOMEM; }
  double c0 = now();
  rc = hv_certify_patches(hv_workspace_context(ws), nm.patch, nm.npatch, opt, nthreads, off, all);
  S->tcert += now() - c0;
  if (rc) fprintf(stderr, "hovalid: %s: %s\n", path, hv_strerror(rc));
  c0 = now(); /* the rows' time, their tally included (it is small) */
  for (i = 0; i < nm.npatch && !rc; i++) {
    const hv_patch *p = &nm.patch[i];
    int ns[3], kd;
    size_t tot, sidx;
    char kname[24];
    hv_patch_spans(p, ns, &tot);
    const hv_result *res = all + off[i];
    if (p->dim == 2) snprintf(kname, sizeof kname, "%s%dx%d", p->weights ? "nurbs" : "bspline", p->degree[0], p->degree[1]);
    else snprintf(kname, sizeof kname, "%s%dx%dx%d", p->weights ? "nurbs" : "bspline", p->degree[0], p->degree[1], p->degree[2]);
    for (kd = 0; kd < S->nkind && strcmp(S->kind[kd], kname); kd++) {}
    if (kd == S->nkind && kd < 64) { strcpy(S->kind[kd], kname); S->nkind++; }
    for (sidx = 0; sidx < tot; sidx++) {
      const hv_result *r = &res[sidx];
      tally(S, r);
      if (kd < 64) S->by_kind[kd][r->verdict]++;
      if (out) { /* rows one after another into one buffer, written every 1 MB */
        int a = (int)(sidx % (size_t)ns[0]), b = (int)(sidx / (size_t)ns[0] % (size_t)ns[1]), c = (int)(sidx / ((size_t)ns[0] * ns[1]));
        char *q;
        if (chunk_room(ch, CSV_ROW_MAX + (multi ? strlen(path) : 0))) { rc = HV_ENOMEM; break; }
        q = ch->buf + ch->len;
        if (p->dim == 2) q += sprintf(q, "patch:%d:%d:%d", i + 1, a, b);
        else q += sprintf(q, "patch:%d:%d:%d:%d", i + 1, a, b, c);
        q = csv_rest(q, kname, r, multi ? path : NULL);
        ch->len = (size_t)(q - ch->buf);
        if (ch->len >= (1 << 20)) {
          if (fwrite(ch->buf, 1, ch->len, out) != ch->len) { rc = HV_EIO; break; }
          ch->len = 0;
        }
      }
    }
  }
  if (out && !rc && ch->len && fwrite(ch->buf, 1, ch->len, out) != ch->len) rc = HV_EIO;
  if (out) S->tcsv += now() - c0;
  if (out) ch->len = 0;
  if (rc == HV_ENOMEM) fputs("hovalid: out of memory\n", stderr);
  else if (rc == HV_EIO) fprintf(stderr, "hovalid: cannot write %s: %s\n", csv, strerror(errno));
  free(all); free(off);
  hv_nurbs_mesh_free(&nm);
  return rc;
}

static int parse_int(const char *s, int *v, int lo, int hi) {
  char *e;
  long x = strtol(s, &e, 10);
  if (!*s || *e || x < lo || x > hi) return -1;
  *v = (int)x;
  return 0;
}


/* OpenMP threads that wait by spinning (libgomp's default for a while after
 * each parallel region) fight any other process for the cores: on a 2-core
 * machine with one busy process, -j 2 certified 200 000 P2 triangles 9 times
 * slower than -j 1 (0.225 s against 0.026 s, one region per block of
 * results), and as fast as -j 1 with OMP_WAIT_POLICY=PASSIVE (0.026 s).  The
 * runtime reads the policy when it is loaded, before main, so the tool
 * restarts itself once with the variable set, unless the user set it or
 * GOMP_SPINCOUNT (then theirs holds), or it runs under valgrind (its
 * preloaded vgpreload library is in LD_PRELOAD: a restarted child would run
 * outside the tool).  Nothing else changes: results do not depend on the
 * policy. */
static void passive_wait(char **argv) {
#if defined(_OPENMP) && defined(__linux__)
  char self[4096];
  ssize_t n;
  const char *pre = getenv("LD_PRELOAD");
  if (getenv("OMP_WAIT_POLICY") || getenv("GOMP_SPINCOUNT") || (pre && strstr(pre, "vgpreload"))) return;
  n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0 || (size_t)n >= sizeof self - 1) return;
  self[n] = 0;
  if (setenv("OMP_WAIT_POLICY", "PASSIVE", 0)) return;
  execv(self, argv); /* returns only on failure: go on as we are */
#else
  (void)argv;
#endif
}

int main(int argc, char **argv) {
  hv_options opt;
  int json = 0, nthreads = 0, i, nfiles = 0, rc;
  passive_wait(argv);
  const char *csv = NULL;
  char **files = argv; /* file arguments are compacted in place: no allocation */
  hv_options_default(&opt);
  for (i = 1; i < argc; i++) {
    const char *a = argv[i];
    if (!strcmp(a, "-h") || !strcmp(a, "--help")) { fputs(usage, stdout); return 0; }
    else if (!strcmp(a, "--version")) { printf("hovalid %s (%s, %s)\n", HV_VERSION, hv_have_gmp() ? "GMP" : "no GMP", hv_have_exodus() ? "Exodus" : "no Exodus"); return 0; }
    else if (!strcmp(a, "--json")) json = 1;
    else if (!strcmp(a, "--no-classify")) opt.classify = 0;
    else if (!strncmp(a, "--elements=", 11)) csv = a + 11;
    else if (!strcmp(a, "-j") && i + 1 < argc) {
      if (parse_int(argv[++i], &nthreads, 1, 1024)) { fprintf(stderr, "hovalid: -j needs a thread count >= 1, not '%s'\n", argv[i]); return 3; }
    } else if (!strncmp(a, "-j", 2) && a[2]) {
      if (parse_int(a + 2, &nthreads, 1, 1024)) { fprintf(stderr, "hovalid: bad thread count '%s'\n", a + 2); return 3; }
    } else if (!strncmp(a, "--threads=", 10)) {
      if (parse_int(a + 10, &nthreads, 1, 1024)) { fprintf(stderr, "hovalid: bad thread count '%s'\n", a + 10); return 3; }
    } else if (!strncmp(a, "--exact=", 8)) {
      const char *m = a + 8;
      if (!strcmp(m, "auto")) opt.exact = HV_EXACT_AUTO;
      else if (!strcmp(m, "always")) opt.exact = HV_EXACT_ALWAYS;
      else if (!strcmp(m, "never")) opt.exact = HV_EXACT_NEVER;
      else { fprintf(stderr, "hovalid: --exact must be auto, always or never, not '%s'\n", m); return 3; }
      if (opt.exact == HV_EXACT_ALWAYS && !hv_have_gmp()) {
        fprintf(stderr, "hovalid: --exact=always: %s\n", hv_strerror(HV_ENOGMP)); return 3;
      }
    } else if (!strncmp(a, "--budget=", 9)) {
      if (parse_int(a + 9, &opt.max_subdomains, 1, 100000000)) { fprintf(stderr, "hovalid: --budget needs a count >= 1, not '%s'\n", a + 9); return 3; }
    } else if (!strncmp(a, "--max-depth=", 12)) {
      if (parse_int(a + 12, &opt.max_depth, 0, 1000)) { fprintf(stderr, "hovalid: --max-depth must be 0..1000, not '%s'\n", a + 12); return 3; }
    } else if (a[0] == '-' && a[1]) {
      fprintf(stderr, "hovalid: unknown option '%s' (see hovalid --help)\n", a); return 3;
    } else files[nfiles++] = argv[i];
  }
  if (!nfiles) { fputs("hovalid: no input file (see hovalid --help)\n", stderr); return 3; }

  hv_context *ctx = NULL;
  hv_workspace *ws = NULL;
  FILE *out = NULL;
  char *tmpcsv = NULL; /* the CSV while it is written */
  stats_t *S = NULL;
  hv_result *res = NULL;  /* one block of results, reused */
  chunk_t *ch = NULL;     /* the CSV's rows of one block */
  const char *tname[NTYPE]; /* type names by Gmsh type */
  int status = 3;
  if ((rc = hv_context_new(&ctx))) { fprintf(stderr, "hovalid: %s\n", hv_strerror(rc)); goto done; }
  if (csv) {
    /* the CSV is written beside its destination and renamed there only when
     * every file was read and every row written: a failed run leaves no
     * partial CSV (and an older one stays as it was) */
    size_t cl = strlen(csv);
    struct stat cst;
    if (!stat(csv, &cst) && !S_ISREG(cst.st_mode)) { /* /dev/stdout, a FIFO: written as it goes */
      out = fopen(csv, "w");
      if (!out) { fprintf(stderr, "hovalid: cannot write %s: %s\n", csv, strerror(errno)); goto done; }
    } else {
      tmpcsv = malloc(cl + 16);
      if (!tmpcsv) { fputs("hovalid: out of memory\n", stderr); goto done; }
      snprintf(tmpcsv, cl + 16, "%s.tmp-XXXXXX", csv);
      int fd = mkstemp(tmpcsv);
      if (fd < 0 || !(out = fdopen(fd, "w"))) {
        fprintf(stderr, "hovalid: cannot write %s: %s\n", csv, strerror(errno));
        if (fd >= 0) { close(fd); unlink(tmpcsv); }
        free(tmpcsv); tmpcsv = NULL;
        goto done;
      }
      fchmod(fd, 0666 & ~old_umask());
    }
    fprintf(out, "element,type,verdict,jmin_lower,jmin_upper,witness,status,subdomains,exact%s\n",
            nfiles > 1 ? ",file" : "");
  }
  S = calloc(1, sizeof *S);
  res = malloc(sizeof(hv_result) * HV_CLI_BLOCK);
  if (!S || !res || (csv && !(ch = calloc(CSV_CHUNKS, sizeof *ch)))) { fputs("hovalid: out of memory\n", stderr); goto done; }
  for (i = 0; i < NTYPE; i++) {
    hv_elemtype t = {0, 0, 0};
    hv_type_from_gmsh(i, &t);
    tname[i] = hv_type_name(&t);
  }
  /* Set-up, outside the certification time: fault the result buffer in and
   * start the OpenMP threads now (they are reused by every certification) */
  memset(res, 1, sizeof(hv_result) * HV_CLI_BLOCK); /* not 0: GCC turns malloc + zeroing into calloc, which touches nothing */
#ifdef _OPENMP
  if (nthreads > 0) omp_set_num_threads(nthreads); /* -j holds for reading too */
#pragma omp parallel
  { (void)0; }
#endif
  S->jlo = INFINITY; S->jhi = INFINITY;
  if ((rc = hv_workspace_new(ctx, &ws))) { fprintf(stderr, "hovalid: %s\n", hv_strerror(rc)); goto done; }
  for (i = 0; i < nfiles; i++) {
    hv_mesh m;
    hv_nurbs_mesh nm;
    char err[512];
    double t0 = now();
    int fmt;
    if ((rc = hv_read_mesh(files[i], &m, &nm, &fmt, err, sizeof err))) {
      fprintf(stderr, "%s\n", err[0] ? err : hv_strerror(rc));
      goto done;
    }
    double t1 = now();
    S->tread += t1 - t0;
    if (fmt == HV_FMT_MFEM_NURBS) {
      if (run_nurbs(files[i], &nm, ws, &opt, nthreads, S, out, ch, csv, nfiles > 1)) goto done;
      continue;
    }
    /* blocks of results through one reused buffer: memory stays small and
     * the buffer stays in cache (a buffer of every result costs page faults) */
    size_t nblk = HV_CLI_BLOCK, b0, e;
    for (b0 = 0; b0 < m.nelem; b0 += nblk) {
      size_t nb = m.nelem - b0 < nblk ? m.nelem - b0 : nblk;
      t1 = now();
      if ((rc = hv_certify_mesh_range(ctx, &m, &opt, nthreads, b0, nb, res))) {
        fprintf(stderr, "hovalid: %s: %s\n", files[i], hv_strerror(rc));
        hv_mesh_free(&m); goto done;
      }
      S->tcert += now() - t1;
      for (e = b0; e < b0 + nb; e++) {
        const hv_result *r = &res[e - b0];
        int gt = m.gmsh_type[e] < NTYPE && m.gmsh_type[e] >= 0 ? m.gmsh_type[e] : 0;
        if (r->verdict == HV_SKIPPED && hv_cgns_skip_name(m.gmsh_type[e])) { /* a CGNS type with no Gmsh twin */
          S->n[HV_SKIPPED]++;
          S->skip_cgns[(-m.gmsh_type[e] - HV_CGNS_SKIP_BASE) % NTYPE]++;
          continue;
        }
        if (r->verdict == HV_SKIPPED && m.gmsh_type[e] <= -HV_EXODUS_TYPE0) { /* an Exodus block's */
          int k;
          for (k = 0; k < S->nexo && S->exo_type[k] != m.gmsh_type[e]; k++) {}
          if (k == S->nexo && k < 64) S->exo_type[S->nexo++] = m.gmsh_type[e];
          S->n[HV_SKIPPED]++;
          if (k < 64) S->exo_n[k]++;
          continue;
        }
        if (r->verdict == HV_SKIPPED && m.gmsh_type[e] <= -100 && m.gmsh_type[e] > -1000 &&
            fmt == HV_FMT_MFEM) { /* -(100 g + p): MFEM geometry g, order p, no Gmsh type */
          int c = -m.gmsh_type[e], g2 = c / 100, p = c % 100;
          S->n[HV_SKIPPED]++;
          S->skip_mfem[g2 < 8 ? g2 : 0][p <= 32 ? p : 0]++;
          continue;
        }
        if (r->verdict == HV_SKIPPED && m.gmsh_type[e] < 0) { /* a VTK cell type with no Gmsh twin */
          int vt = -m.gmsh_type[e];
          S->n[HV_SKIPPED]++;
          S->skip_vtk[vt < NTYPE ? vt : 0]++;
          continue;
        }
        if (r->verdict == HV_SKIPPED) {
          S->n[HV_SKIPPED]++;
          { int why = hv_mesh_skip_reason(&m, e); S->skip[why >= 0 && why < 5 ? why : 0][gt]++; }
          continue;
        }
        tally(S, r);
        S->by_type[gt][r->verdict]++;
        if (m.dim == 2 && !m.planar) S->surface++;
      }
      t1 = now();
      if (out && (rc = csv_block(out, ch, &m, b0, nb, res, tname, nfiles > 1 ? files[i] : NULL))) {
        if (rc == HV_ENOMEM) fputs("hovalid: out of memory\n", stderr);
        else fprintf(stderr, "hovalid: cannot write %s: %s\n", csv, strerror(errno));
        hv_mesh_free(&m); goto done;
      }
      if (out) S->tcsv += now() - t1;
    }
    hv_mesh_free(&m);
  }
  if (out) {
    double tc = now();
    FILE *o = out;
    int bad = ferror(o);
    out = NULL;
    if (fclose(o) || bad) { fprintf(stderr, "hovalid: cannot write %s: %s\n", csv, strerror(errno)); goto done; }
    if (tmpcsv && rename(tmpcsv, csv)) { fprintf(stderr, "hovalid: cannot write %s: %s\n", csv, strerror(errno)); goto done; }
    free(tmpcsv); tmpcsv = NULL;
    S->tcsv += now() - tc;
  }
  long long total = S->n[0] + S->n[1] + S->n[2] + S->n[3], cert = total - S->n[3];
  int g;
  char lo[40], hi[40];
  fmt_g(lo, sizeof lo, cert ? S->jlo : NAN); fmt_g(hi, sizeof hi, cert ? S->jhi : NAN);
  if (json) {
    printf("{\"elements\": %lld, \"certified\": %lld, \"valid\": %lld, \"invalid\": %lld, \"undecided\": %lld, \"skipped\": %lld",
           total, cert, S->n[0], S->n[1], S->n[2], S->n[3]);
    printf(", \"reversed\": %lld, \"tangled\": %lld, \"collapsed\": %lld, \"degenerate\": %lld",
           S->st[HV_ST_REVERSED], S->st[HV_ST_TANGLED], S->st[HV_ST_COLLAPSED], S->st[HV_ST_DEGENERATE]);
    printf(", \"undecided_budget\": %lld, \"undecided_depth\": %lld, \"undecided_inexact\": %lld, \"nonfinite\": %lld",
           S->st[HV_ST_BUDGET], S->st[HV_ST_DEPTH], S->st[HV_ST_INEXACT], S->st[HV_ST_NONFINITE]);
    printf(", \"subdivided\": %lld, \"exact\": %lld, \"surface_elements\": %lld", S->subdivided, S->exact, S->surface);
    if (cert) printf(", \"jmin_lower\": %s, \"jmin_upper\": %s",
                     isinf(S->jlo) ? "null" : lo, isinf(S->jhi) ? "null" : hi);
    printf(", \"read_seconds\": %.6f, \"certify_seconds\": %.6f, \"csv_seconds\": %.6f", S->tread, S->tcert, S->tcsv);
    printf(", \"types\": {");
    int first = 1;
    for (g = 0; g < NTYPE; g++) {
      long long *b = S->by_type[g];
      if (!(b[0] + b[1] + b[2])) continue;
      hv_elemtype t; hv_type_from_gmsh(g, &t);
      printf("%s\"%s\": {\"gmsh_type\": %d, \"valid\": %lld, \"invalid\": %lld, \"undecided\": %lld}",
             first ? "" : ", ", hv_type_name(&t), g, b[0], b[1], b[2]);
      first = 0;
    }
    for (g = 0; g < S->nkind; g++) {
      long long *b = S->by_kind[g];
      printf("%s\"%s\": {\"valid\": %lld, \"invalid\": %lld, \"undecided\": %lld}", first ? "" : ", ",
             S->kind[g], b[0], b[1], b[2]);
      first = 0;
    }
    printf("}, \"skipped_types\": {");
    first = 1;
    for (g = 0; g < NTYPE; g++) {
      if (!(S->skip[1][g] + S->skip[2][g] + S->skip[3][g] + S->skip[4][g])) continue;
      const char *nm = "?"; hv_gmsh_type_info(g, NULL, NULL, &nm);
      printf("%s\"%d\": {\"name\": \"%s\", \"lower_dimension\": %lld, \"unsupported\": %lld, \"not_planar\": %lld, \"other_nodes\": %lld}",
             first ? "" : ", ", g, nm, S->skip[1][g], S->skip[2][g], S->skip[3][g], S->skip[4][g]);
      first = 0;
    }
    printf("}, \"skipped_vtk_types\": {");
    first = 1;
    for (g = 0; g < NTYPE; g++) {
      if (!S->skip_vtk[g]) continue;
      printf("%s\"%d\": %lld", first ? "" : ", ", g, S->skip_vtk[g]);
      first = 0;
    }
    printf("}, \"skipped_mfem_types\": {");
    first = 1;
    for (g = 0; g < 8; g++) {
      int p;
      for (p = 0; p <= 32; p++) {
        if (!S->skip_mfem[g][p]) continue;
        printf("%s\"%s order %d\": %lld", first ? "" : ", ", mfem_geom_name(g), p, S->skip_mfem[g][p]);
        first = 0;
      }
    }
    printf("}, \"skipped_cgns_types\": {");
    first = 1;
    for (g = 0; g < NTYPE; g++) {
      if (!S->skip_cgns[g]) continue;
      printf("%s\"%s\": %lld", first ? "" : ", ", hv_cgns_skip_name(-HV_CGNS_SKIP_BASE - g), S->skip_cgns[g]);
      first = 0;
    }
    printf("}, \"skipped_exodus_types\": {");
    for (g = 0; g < S->nexo; g++) {
      int low;
      const char *nm = hv_exodus_type_name(S->exo_type[g], &low);
      printf("%s\"%s\": {\"lower_dimension\": %lld, \"unsupported\": %lld}", g ? ", " : "", nm ? nm : "?",
             low ? S->exo_n[g] : 0, low ? 0 : S->exo_n[g]);
    }
    printf("}}\n");
  } else {
    printf("hovalid %s: %d file%s, %lld elements: %lld certified, %lld skipped\n", HV_VERSION, nfiles,
           nfiles > 1 ? "s" : "", total, cert, S->n[3]);
    printf("  valid      %lld\n", S->n[0]);
    printf("  invalid    %lld (reversed %lld, tangled %lld, collapsed %lld, degenerate %lld)\n", S->n[1],
           S->st[HV_ST_REVERSED], S->st[HV_ST_TANGLED], S->st[HV_ST_COLLAPSED], S->st[HV_ST_DEGENERATE]);
    printf("  undecided  %lld (budget %lld, depth %lld, inexact %lld, non-finite input %lld)\n", S->n[2],
           S->st[HV_ST_BUDGET], S->st[HV_ST_DEPTH], S->st[HV_ST_INEXACT], S->st[HV_ST_NONFINITE]);
    for (g = 0; g < NTYPE; g++) {
      long long *b = S->by_type[g];
      if (!(b[0] + b[1] + b[2])) continue;
      hv_elemtype t; hv_type_from_gmsh(g, &t);
      printf("  %-8s (gmsh %2d): %lld valid, %lld invalid, %lld undecided\n", hv_type_name(&t), g, b[0], b[1], b[2]);
    }
    for (g = 0; g < S->nkind; g++)
      printf("  %-12s spans: %lld valid, %lld invalid, %lld undecided\n", S->kind[g], S->by_kind[g][0],
             S->by_kind[g][1], S->by_kind[g][2]);
    for (g = 0; g < NTYPE; g++) {
      static const char *why[5] = {"", "lower dimension than the mesh", "type not supported",
                                   "rational 2D elements not in a z = const plane",
                                   "nodes not at equispaced points and not at a Gauss-Lobatto table's (MFEM's open or closed Gauss-Legendre bases): not certified"};
      int k;
      const char *nm = "?"; hv_gmsh_type_info(g, NULL, NULL, &nm);
      for (k = 1; k < 5; k++)
        if (S->skip[k][g]) printf("  skipped %s (gmsh %d): %lld (%s)\n", nm, g, S->skip[k][g], why[k]);
    }
    for (g = 0; g < NTYPE; g++)
      if (S->skip_vtk[g]) printf("  skipped VTK cell type %d: %lld (type not supported)\n", g, S->skip_vtk[g]);
    for (g = 0; g < 8; g++) {
      int p;
      for (p = 0; p <= 32; p++)
        if (S->skip_mfem[g][p])
          printf("  skipped MFEM %s of order %d: %lld (no element hovalid certifies)\n", mfem_geom_name(g), p,
                 S->skip_mfem[g][p]);
    }
    for (g = 0; g < NTYPE; g++)
      if (S->skip_cgns[g])
        printf("  skipped CGNS %s: %lld (%s)\n", hv_cgns_skip_name(-HV_CGNS_SKIP_BASE - g), S->skip_cgns[g],
               g == HV_CGNS_STRUCTURED ? "structured zones are not read" : "type not supported");
    for (g = 0; g < S->nexo; g++) {
      int low;
      const char *nm = hv_exodus_type_name(S->exo_type[g], &low);
      printf("  skipped Exodus %s: %lld (%s)\n", nm ? nm : "?", S->exo_n[g],
             low ? "lower-dimensional or not a volume/face element" : "no element hovalid certifies");
    }
    if (S->surface)
      printf("  surface elements %lld: certified n . n0 > 0 (n = x_xi x x_eta, n0 the vertex normal);\n"
             "    their bounds below are of n . n0\n", S->surface);
    if (cert) printf("  global min J in [%s, %s] (proved)\n", lo, hi);
    printf("  subdivided %lld, exact arithmetic %lld\n", S->subdivided, S->exact);
    printf("  time: read %.3f s, certify %.3f s", S->tread, S->tcert);
    if (S->tcert > 0 && cert) printf(" (%.3g elements/s)", (double)cert / S->tcert);
    if (csv) printf(", CSV %.3f s", S->tcsv);
    printf("\n");
  }
  status = S->n[1] ? 1 : S->n[2] ? 2 : 0;
  /* stdout on a full disk or a closed pipe: an error, not a success */
  if (fflush(stdout) || ferror(stdout)) {
    fprintf(stderr, "hovalid: cannot write the summary to standard output: %s\n", strerror(errno));
    status = 3;
  }
done:
  hv_workspace_free(ws);
  if (out) fclose(out);
  if (tmpcsv) { unlink(tmpcsv); free(tmpcsv); }
  hv_context_free(ctx);
  free(S);
  free(res);
  if (ch)
    for (i = 0; i < CSV_CHUNKS; i++) free(ch[i].buf);
  free(ch);
  return status;
}
