/* hovalid: the run over the input files -- read, certify, tally, write the CSV. */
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
#include "cli.h"
#include "fmt.h"

/* the process's umask (read by setting it back): the CSV gets the mode fopen would give */
static mode_t old_umask(void) {
  mode_t m = umask(022);
  umask(m);
  return m;
}

/* the CSV's destination in messages ('-' is standard output) */
static const char *csv_name(const char *csv) { return strcmp(csv, "-") ? csv : "the CSV to standard output"; }

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}


/* the verdict of one certified element or span into the totals */
static void tally(hv__cli_stats *S, const hv_result *r) {
  S->n[r->verdict]++;
  S->st[r->status]++;
  if (r->jmin_lower < S->jlo) S->jlo = r->jmin_lower;
  if (r->jmin_upper < S->jhi) S->jhi = r->jmin_upper;
  if (r->subdomains > 1) S->subdivided++;
  if (r->exact) S->exact++;
  if (S->cur) {
    if (r->jmin_lower < S->cur->jlo) S->cur->jlo = r->jmin_lower;
    if (r->jmin_upper < S->cur->jhi) S->cur->jhi = r->jmin_upper;
  }
}

/* one more invalid or undecided element for the summary's list */
static void note_worst(hv__cli_stats *S, int list, int file, const char *id, const char *type, const hv_result *r) {
  struct hv__cli_worst *w;
  if (r->verdict == HV_INVALID && S->nwinv < list) w = &S->winv[S->nwinv++];
  else if (r->verdict == HV_UNDECIDED && S->nwund < list) w = &S->wund[S->nwund++];
  else return;
  snprintf(w->id, sizeof w->id, "%s", id);
  snprintf(w->type, sizeof w->type, "%s", type);
  w->file = file; w->verdict = r->verdict; w->status = r->status;
  w->lo = r->jmin_lower; w->hi = r->jmin_upper;
  memcpy(w->xyz, r->witness_xyz, sizeof w->xyz);
}

/* whether an output file is a .vtu: options.c allows one other extension per
 * option (.msh, or .pos for --witnesses), of at least 4 characters */
static int is_vtu(const char *path) {
  size_t n = strlen(path);
  return n >= 4 && !strcmp(path + n - 4, ".vtu");
}

/* a mesh with its results, as .vtu or .msh by the name's extension */
static int write_mesh(const hv__cli_args *A, const char *path, const hv_mesh *m, const hv_result *r,
                      const unsigned char *keep, char *err, size_t errlen) {
  return is_vtu(path) ? hv_write_vtu(path, m, r, keep, err, errlen)
                      : hv_write_msh(path, m, r, keep, A->binary, err, errlen);
}

/* element e's nodes `from` numbered the other way round (hv_mirror_perm) into
 * `to` (another array); 0 when its type has no mirror or e another node count */
static int mirror_nodes(const hv_mesh *m, size_t e, const size_t *from, size_t *to) {
  int perm[128], n = hv_mirror_perm(m->gmsh_type[e], perm, 128), k;
  if (n <= 0 || (size_t)n != m->conn_ptr[e + 1] - m->conn_ptr[e]) return 0;
  for (k = 0; k < n; k++) to[k] = from[perm[k]];
  return 1;
}

/* --fix-reversed: the mesh with every reversed element renumbered to its
 * mirror image (hv_mirror_perm: J(xi) -> -J(S xi), so J < 0 everywhere becomes
 * J > 0 everywhere), certified again and written with those results; tangled
 * and other elements are left as they are */
static int write_fixed(const hv__cli_args *A, const hv_context *ctx, const hv_mesh *m, const hv_result *all,
                       int nthreads, hv__cli_stats *S, char *err, size_t errlen) {
  hv_mesh f = *m;
  size_t e, nc = m->conn_ptr[m->nelem];
  int rc;
  size_t *conn = malloc(sizeof(size_t) * (nc ? nc : 1));
  hv_result *r2 = malloc(sizeof(hv_result) * (m->nelem ? m->nelem : 1));
  if (!conn || !r2) { free(conn); free(r2); return HV_ENOMEM; }
  memcpy(conn, m->conn, sizeof(size_t) * nc);
  for (e = 0; e < m->nelem; e++)
    if (all[e].verdict == HV_INVALID && all[e].status == HV_ST_REVERSED &&
        mirror_nodes(m, e, m->conn + m->conn_ptr[e], conn + m->conn_ptr[e]))
      S->fixed++;
  f.conn = conn;
  /* the written file's arrays are its own: certified again (the same options);
   * a reversed element valid now is one that was renumbered */
  if (!(rc = hv_certify_mesh(ctx, &f, &A->opt, nthreads, r2))) {
    for (e = 0; e < m->nelem; e++)
      S->fixed_valid += all[e].status == HV_ST_REVERSED && r2[e].verdict == HV_VALID;
    rc = write_mesh(A, A->fix, &f, r2, NULL, err, errlen);
  }
  free(conn); free(r2);
  return rc;
}

/* --output, --extract, --witnesses, --fix-reversed of one mesh and its results */
static int write_outputs(const hv__cli_args *A, const hv_context *ctx, const hv_mesh *m, const hv_result *all,
                         int nthreads, hv__cli_stats *S) {
  char err[600];
  int rc = 0;
  unsigned char *keep = NULL;
  size_t e;
  err[0] = 0;
  if (A->output) rc = write_mesh(A, A->output, m, all, NULL, err, sizeof err);
  if (!rc && A->extract) {
    if (!(keep = malloc(m->nelem ? m->nelem : 1))) rc = HV_ENOMEM;
    for (e = 0; !rc && e < m->nelem; e++) keep[e] = all[e].verdict == HV_INVALID || all[e].verdict == HV_UNDECIDED;
    if (!rc) rc = write_mesh(A, A->extract, m, all, keep, err, sizeof err);
    free(keep);
  }
  if (!rc && A->witnesses) rc = hv_write_witnesses(A->witnesses, !is_vtu(A->witnesses), m, all, err, sizeof err);
  if (!rc && A->fix) rc = write_fixed(A, ctx, m, all, nthreads, S, err, sizeof err);
  if (rc == HV_ENOMEM) fputs("hovalid: out of memory\n", stderr);
  else if (rc) fprintf(stderr, "hovalid: %s\n", err[0] ? err : hv_strerror(rc));
  return rc;
}

/* A patch with directions 0 and 1 swapped (the mirror of hv_mirror_perm for
 * patches: J -> -J); its arrays are allocated here, freed with free_swapped.
 * Span (a, b, c) of the original is span (b, a, c) of this one. */
static int swap_patch(const hv_patch *p, hv_patch *q) {
  int n0 = p->ncp[0], n1 = p->ncp[1], n2 = p->dim == 3 ? p->ncp[2] : 1, k = p->dim, i, j, l, c;
  size_t n = (size_t)n0 * (size_t)n1 * (size_t)n2;
  double *x = malloc(sizeof(double) * n * (size_t)k), *w = p->weights ? malloc(sizeof(double) * n) : NULL;
  *q = *p;
  if (!x || (p->weights && !w)) { free(x); free(w); return HV_ENOMEM; }
  q->degree[0] = p->degree[1]; q->degree[1] = p->degree[0];
  q->ncp[0] = n1; q->ncp[1] = n0;
  q->knots[0] = p->knots[1]; q->knots[1] = p->knots[0];
  for (l = 0; l < n2; l++)
    for (j = 0; j < n1; j++)
      for (i = 0; i < n0; i++) {
        size_t from = (size_t)i + (size_t)n0 * ((size_t)j + (size_t)n1 * (size_t)l);
        size_t to = (size_t)j + (size_t)n1 * ((size_t)i + (size_t)n0 * (size_t)l);
        for (c = 0; c < k; c++) x[to * (size_t)k + (size_t)c] = p->xyz[from * (size_t)k + (size_t)c];
        if (w) w[to] = p->weights[from];
      }
  q->xyz = x; q->weights = w;
  return 0;
}

/* --output, --extract, --witnesses, --fix-reversed of MFEM NURBS patches: .vtu
 * files get one rational Bezier cell per span (hv_write_vtu_patches), .msh
 * files and witnesses the straight cells of the spans' corners (hv_patches_mesh) */
static int write_patch_outputs(const hv__cli_args *A, hv_workspace *ws, const hv_nurbs_mesh *nm, const size_t *off,
                               const hv_result *all, hv__cli_stats *S) {
  char err[600];
  int rc = 0, i;
  size_t tot = off[nm->npatch], g;
  unsigned char *keep = NULL, *mir = NULL;
  hv_result *r2 = NULL;
  hv_mesh cm;
  memset(&cm, 0, sizeof cm);
  err[0] = 0;
  if ((A->output && !is_vtu(A->output)) || (A->extract && !is_vtu(A->extract)) || A->witnesses ||
      (A->fix && !is_vtu(A->fix)))
    rc = hv_patches_mesh(nm->patch, nm->npatch, &cm);
  if (!rc && A->output)
    rc = is_vtu(A->output) ? hv_write_vtu_patches(A->output, nm->patch, nm->npatch, all, NULL, NULL, err, sizeof err)
                           : hv_write_msh(A->output, &cm, all, NULL, A->binary, err, sizeof err);
  if (!rc && A->extract) {
    if (!(keep = malloc(tot ? tot : 1))) rc = HV_ENOMEM;
    for (g = 0; !rc && g < tot; g++) keep[g] = all[g].verdict == HV_INVALID || all[g].verdict == HV_UNDECIDED;
    if (!rc)
      rc = is_vtu(A->extract) ? hv_write_vtu_patches(A->extract, nm->patch, nm->npatch, all, keep, NULL, err, sizeof err)
                              : hv_write_msh(A->extract, &cm, all, keep, A->binary, err, sizeof err);
  }
  if (!rc && A->witnesses)
    rc = hv_write_witnesses(A->witnesses, !is_vtu(A->witnesses), &cm, all, err, sizeof err);
  if (!rc && A->fix) {
    /* every reversed span mirrored; the patches holding one certified again
     * with directions 0 and 1 swapped (exactly the same numbers), and those
     * spans' results taken from there */
    if (!(mir = calloc(tot ? tot : 1, 1)) || !(r2 = malloc(sizeof(hv_result) * (tot ? tot : 1)))) rc = HV_ENOMEM;
    if (!rc) memcpy(r2, all, sizeof(hv_result) * tot);
    for (i = 0; !rc && i < nm->npatch; i++) {
      int ns[3], any = 0;
      size_t t, s;
      hv_patch q;
      hv_result *rt;
      for (g = off[i]; g < off[i + 1]; g++) any |= all[g].verdict == HV_INVALID && all[g].status == HV_ST_REVERSED;
      if (!any) continue;
      hv_patch_spans(&nm->patch[i], ns, &t);
      if ((rc = swap_patch(&nm->patch[i], &q))) break;
      if (!(rt = malloc(sizeof(hv_result) * t))) { free((void *)q.xyz); free((void *)q.weights); rc = HV_ENOMEM; break; }
      rc = hv_certify_patch(ws, &q, &A->opt, rt, NULL);
      for (s = 0; !rc && s < t; s++) {
        size_t a = s % (size_t)ns[0], b = s / (size_t)ns[0] % (size_t)ns[1], c = s / ((size_t)ns[0] * (size_t)ns[1]);
        const hv_result *r = &all[off[i] + s];
        if (r->verdict != HV_INVALID || r->status != HV_ST_REVERSED) continue;
        mir[off[i] + s] = 1;
        r2[off[i] + s] = rt[b + (size_t)ns[1] * (a + (size_t)ns[0] * c)];
        S->fixed++;
        S->fixed_valid += r2[off[i] + s].verdict == HV_VALID;
      }
      free(rt); free((void *)q.xyz); free((void *)q.weights);
    }
    if (!rc && is_vtu(A->fix)) rc = hv_write_vtu_patches(A->fix, nm->patch, nm->npatch, r2, NULL, mir, err, sizeof err);
    else if (!rc) { /* the corner cells mirrored as a mesh's would be */
      for (g = 0; g < tot; g++)
        if (mir[g]) {
          size_t c0[8], *c = cm.conn + cm.conn_ptr[g];
          memcpy(c0, c, sizeof(size_t) * (cm.conn_ptr[g + 1] - cm.conn_ptr[g]));
          mirror_nodes(&cm, g, c0, c);
        }
      rc = hv_write_msh(A->fix, &cm, r2, NULL, A->binary, err, sizeof err);
    }
  }
  free(keep); free(mir); free(r2);
  hv_mesh_free(&cm);
  if (rc == HV_ENOMEM) fputs("hovalid: out of memory\n", stderr);
  else if (rc) fprintf(stderr, "hovalid: %s\n", err[0] ? err : hv_strerror(rc));
  return rc;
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
static int run_nurbs(const hv__cli_args *A, const char *path, hv_nurbs_mesh *pnm, hv_workspace *ws, const hv_options *opt,
                     int nthreads, hv__cli_stats *S, FILE *out, chunk_t *ch, const char *csv, int multi, int list, int file) {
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
      if (r->verdict == HV_INVALID || r->verdict == HV_UNDECIDED) {
        int a = (int)(sidx % (size_t)ns[0]), b = (int)(sidx / (size_t)ns[0] % (size_t)ns[1]), c = (int)(sidx / ((size_t)ns[0] * ns[1]));
        char id[48];
        if (p->dim == 2) snprintf(id, sizeof id, "patch:%d:%d:%d", i + 1, a, b);
        else snprintf(id, sizeof id, "patch:%d:%d:%d:%d", i + 1, a, b, c);
        note_worst(S, list, file, id, kname, r);
      }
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
  else if (rc == HV_EIO) fprintf(stderr, "hovalid: cannot write %s: %s\n", csv_name(csv), strerror(errno));
  if (!rc && (A->output || A->extract || A->witnesses || A->fix)) rc = write_patch_outputs(A, ws, &nm, off, all, S);
  free(all); free(off);
  hv_nurbs_mesh_free(&nm);
  return rc;
}

/* The progress line: on stderr when it is a terminal, never in files or pipes,
 * after about two seconds of a run (HOVALID_PROGRESS_AFTER=seconds moves
 * that: the tests use 0), at most four times a second; erased at the end. */
typedef struct { int on, shown; double start, last, after; } progress_t;
static void progress_init(progress_t *P, const hv__cli_args *A) {
  const char *e = getenv("HOVALID_PROGRESS_AFTER");
  memset(P, 0, sizeof *P);
  P->on = !A->quiet && isatty(STDERR_FILENO);
  P->after = e && *e ? atof(e) : 2.0;
  P->start = now();
}
static void progress_tick(progress_t *P, const char *file, size_t done, size_t total) {
  double t;
  if (!P->on) return;
  t = now();
  if (t - P->start < P->after || (P->shown && t - P->last < 0.25)) return;
  double el = t - P->start, rate = el > 0 ? (double)done / el : 0;
  fprintf(stderr, "\r\033[Khovalid: %s: %zu / %zu elements (%.0f %%), %.3g elements/s, %.0f s left", file, done,
          total, total ? 100.0 * (double)done / (double)total : 100.0, rate,
          rate > 0 ? (double)(total - done) / rate : 0.0);
  P->shown = 1; P->last = t;
}
static void progress_end(progress_t *P) {
  if (P->shown) fputs("\r\033[K", stderr);
  P->shown = 0;
}

int hv__cli_run(const hv__cli_args *A, hv__cli_stats *S) {
  hv_options opt = A->opt;
  int nthreads = A->nthreads, i, nfiles = A->nfiles, rc;
  const char *csv = A->csv;
  char **files = A->files;
  hv_context *ctx = NULL;
  hv_workspace *ws = NULL;
  FILE *out = NULL;
  char *tmpcsv = NULL; /* the CSV while it is written */
  hv_result *res_blk = NULL;  /* one block of results, reused */
  chunk_t *ch = NULL;     /* the CSV's rows of one block */
  const char *tname[NTYPE]; /* type names by Gmsh type */
  int status = 3;
  progress_t P;
  progress_init(&P, A);
  if ((rc = hv_context_new(&ctx))) { fprintf(stderr, "hovalid: %s\n", hv_strerror(rc)); goto done; }
  if (csv) {
    /* the CSV is written beside its destination and renamed there only when
     * every file was read and every row written: a failed run leaves no
     * partial CSV (and an older one stays as it was) */
    size_t cl = strlen(csv);
    struct stat cst;
    if (!strcmp(csv, "-")) out = stdout; /* standard output (main.c sends the summary to stderr) */
    else if (!stat(csv, &cst) && !S_ISREG(cst.st_mode)) { /* /dev/stdout, a FIFO: written as it goes */
      out = fopen(csv, "w");
      if (!out) { fprintf(stderr, "hovalid: cannot write %s: %s\n", csv_name(csv), strerror(errno)); goto done; }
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
  res_blk = malloc(sizeof(hv_result) * HV_CLI_BLOCK);
  if (!res_blk || (A->list && (!(S->winv = calloc((size_t)A->list, sizeof *S->winv)) || !(S->wund = calloc((size_t)A->list, sizeof *S->wund)))) || (csv && !(ch = calloc(CSV_CHUNKS, sizeof *ch)))) { fputs("hovalid: out of memory\n", stderr); goto done; }
  for (i = 0; i < NTYPE; i++) {
    hv_elemtype t = {0, 0, 0};
    hv_type_from_gmsh(i, &t);
    tname[i] = hv_type_name(&t);
  }
  /* Set-up, outside the certification time: fault the result buffer in and
   * start the OpenMP threads now (they are reused by every certification) */
  memset(res_blk, 1, sizeof(hv_result) * HV_CLI_BLOCK); /* not 0: GCC turns malloc + zeroing into calloc, which touches nothing */
#ifdef _OPENMP
  if (nthreads > 0) omp_set_num_threads(nthreads); /* -j holds for reading too */
#pragma omp parallel
  { (void)0; }
#endif
  S->jlo = INFINITY; S->jhi = INFINITY;
  if ((rc = hv_workspace_new(ctx, &ws))) { fprintf(stderr, "hovalid: %s\n", hv_strerror(rc)); goto done; }
  if (nfiles > 1 && !(S->per_file = calloc((size_t)nfiles, sizeof *S->per_file))) {
    fputs("hovalid: out of memory\n", stderr); goto done;
  }
  for (i = 0; i < nfiles; i++) {
    hv_mesh m;
    hv_nurbs_mesh nm;
    char err[512];
    long long n0[4] = {S->n[0], S->n[1], S->n[2], S->n[3]};
    if (S->per_file) { S->cur = &S->per_file[i]; S->cur->jlo = S->cur->jhi = INFINITY; }
    double t0 = now();
    int fmt;
    if ((rc = hv_read_mesh(files[i], &m, &nm, &fmt, err, sizeof err))) {
      fprintf(stderr, "%s\n", err[0] ? err : hv_strerror(rc));
      goto done;
    }
    double t1 = now();
    S->tread += t1 - t0;
    if (fmt == HV_FMT_MFEM_NURBS) {
      if (run_nurbs(A, files[i], &nm, ws, &opt, nthreads, S, out, ch, csv, nfiles > 1, A->list, i)) goto done;
      if (S->cur) { int k; for (k = 0; k < 4; k++) S->cur->n[k] = S->n[k] - n0[k]; }
      continue;
    }
    /* blocks of results through one reused buffer: memory stays small and
     * the buffer stays in cache (a buffer of every result costs page faults) */
    size_t nblk = nthreads == 1 ? HV_CLI_BLOCK1 : HV_CLI_BLOCK, b0, e;
    hv_result *all = NULL; /* every result, for the output files */
    if ((A->output || A->extract || A->witnesses || A->fix) && !(all = malloc(sizeof(hv_result) * (m.nelem ? m.nelem : 1)))) {
      fputs("hovalid: out of memory\n", stderr);
      hv_mesh_free(&m); goto done;
    }
    /* the tables of the mesh's types, before the timer (as when the context
     * built every type's) */
    if ((rc = hv_context_prepare(ctx, &m))) {
      free(all);
      fprintf(stderr, "hovalid: %s: %s\n", files[i], hv_strerror(rc));
      hv_mesh_free(&m); goto done;
    }
    for (b0 = 0; b0 < m.nelem; b0 += nblk) {
      size_t nb = m.nelem - b0 < nblk ? m.nelem - b0 : nblk;
      hv_result *res = all ? all + b0 : res_blk;
      t1 = now();
      if ((rc = hv_certify_mesh_range(ctx, &m, &opt, nthreads, b0, nb, res))) {
        free(all);
        fprintf(stderr, "hovalid: %s: %s\n", files[i], hv_strerror(rc));
        hv_mesh_free(&m); goto done;
      }
      S->tcert += now() - t1;
      progress_tick(&P, files[i], b0 + nb, m.nelem);
      for (e = b0; e < b0 + nb; e++) {
        const hv_result *r = &res[e - b0];
        int gt = m.gmsh_type[e] < NTYPE && m.gmsh_type[e] >= 0 ? m.gmsh_type[e] : 0;
        if (r->verdict == HV_SKIPPED && hv_cgns_skip_name(m.gmsh_type[e])) { /* a CGNS type with no Gmsh twin */
          S->n[HV_SKIPPED]++;
          S->skip_cgns[(-m.gmsh_type[e] - HV_CGNS_SKIP_BASE) % NTYPE]++;
          continue;
        }
        if (r->verdict == HV_SKIPPED && hv_medit_type_name(m.gmsh_type[e])) { /* a Medit keyword's (before Exodus's range) */
          S->n[HV_SKIPPED]++;
          S->skip_medit[(-m.gmsh_type[e] - HV_MEDIT_TYPE0) & 255]++;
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
        if (r->verdict == HV_INVALID || r->verdict == HV_UNDECIDED) {
          char id[48];
          hv_elemtype t = {0, 0, 0};
          hv_type_from_gmsh(m.gmsh_type[e], &t);
          snprintf(id, sizeof id, "%lld", (long long)m.tag[e]);
          note_worst(S, A->list, i, id, hv_type_name(&t), r);
        }
        if (m.dim == 2 && !m.planar) S->surface++;
      }
      t1 = now();
      if (out && (rc = csv_block(out, ch, &m, b0, nb, res, tname, nfiles > 1 ? files[i] : NULL))) {
        if (rc == HV_ENOMEM) fputs("hovalid: out of memory\n", stderr);
        else fprintf(stderr, "hovalid: cannot write %s: %s\n", csv_name(csv), strerror(errno));
        free(all); hv_mesh_free(&m); goto done;
      }
      if (out) S->tcsv += now() - t1;
    }
    if (all) {
      rc = write_outputs(A, ctx, &m, all, nthreads, S);
      free(all);
      if (rc) { hv_mesh_free(&m); goto done; }
    }
    hv_mesh_free(&m);
    if (S->cur) { int k; for (k = 0; k < 4; k++) S->cur->n[k] = S->n[k] - n0[k]; }
  }
  S->cur = NULL;
  if (out) {
    double tc = now();
    FILE *o = out;
    int bad = ferror(o);
    out = NULL;
    if (o == stdout) bad |= fflush(o) != 0 || ferror(o); /* (stays open for the summary's checks) */
    else bad |= fclose(o) != 0;
    if (bad) { fprintf(stderr, "hovalid: cannot write %s: %s\n", csv_name(csv), strerror(errno)); goto done; }
    if (tmpcsv && rename(tmpcsv, csv)) { fprintf(stderr, "hovalid: cannot write %s: %s\n", csv, strerror(errno)); goto done; }
    free(tmpcsv); tmpcsv = NULL;
    S->tcsv += now() - tc;
  }
  status = 0;
done:
  progress_end(&P);
  hv_workspace_free(ws);
  if (out && out != stdout) fclose(out);
  if (tmpcsv) { unlink(tmpcsv); free(tmpcsv); }
  hv_context_free(ctx);
  free(res_blk);
  if (ch)
    for (i = 0; i < CSV_CHUNKS; i++) free(ch[i].buf);
  free(ch);
  return status;
}
