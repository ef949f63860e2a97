/* Shared parts of the libFuzzer harnesses (tools/fuzz/fuzz_*.c): the input as
 * a reader buffer, the invariants every hv_result must meet, and certification
 * of what a reader produced.  A violated invariant calls abort(), which
 * libFuzzer reports as a crash with its input saved. */
#ifndef HV_FUZZ_COMMON_H
#define HV_FUZZ_COMMON_H
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <unistd.h> /* getpid */
#include "internal.h"

#define FUZZ_CHECK(cond, ...)                                       \
  do {                                                              \
    if (!(cond)) {                                                  \
      fprintf(stderr, "fuzz invariant violated: %s (%s:%d): ", #cond, __FILE__, __LINE__); \
      fprintf(stderr, __VA_ARGS__);                                 \
      fprintf(stderr, "\n");                                        \
      abort();                                                      \
    }                                                               \
  } while (0)

/* the readers' contract: a fresh buffer, NUL after the bytes, theirs to write */
static inline char *fuzz_buf(const uint8_t *data, size_t size) {
  char *b = malloc(size + 1);
  if (!b) abort();
  if (size) memcpy(b, data, size);
  b[size] = 0;
  return b;
}

/* one context for the whole run (read-only; reachable, so not a leak) */
static inline hv_context *fuzz_ctx(void) {
  static hv_context *ctx;
  if (!ctx && hv_context_new(&ctx)) abort();
  return ctx;
}

/* small budgets: each run stays fast, the certifier still sees every path */
static inline hv_options fuzz_opts(int exact) {
  hv_options o;
  hv_options_default(&o);
  o.max_subdomains = 64;
  o.max_depth = 30;
  o.exact = exact;
  return o;
}

/* is ref inside the reference element of shape (include/hovalid.h)? */
static inline int fuzz_in_ref(int shape, const double *x) {
  int i, n = hv_shape_dim(shape);
  for (i = 0; i < n; i++) if (!(x[i] >= 0 && x[i] <= 1)) return 0;
  switch (shape) {
  case HV_TRI: case HV_PRISM: return x[0] + x[1] <= 1;
  case HV_TET: return x[0] + x[1] + x[2] <= 1;
  default: return 1;
  }
}

/* Invariants of one result that hold whatever the input:
 * - verdict and status agree (hovalid.h's table);
 * - bounds are not NaN and jmin_lower <= jmin_upper;
 * - valid: jmin_lower >= 0 and jmin_upper > 0.  jmin_lower is > 0 except
 *   that certify.c's mul_down() rounds a positive bound that underflows
 *   (below 2^-1000) or whose scale is outside [2^-900, 2^900] to 0, which is
 *   still a true lower bound;
 * - invalid: J <= 0 at the witness, so jmin_upper <= 0; the witness is in the
 *   reference element (shape > 0; for patches in the parameter box, not checked here). */
static inline void fuzz_check_result(const hv_result *r, int shape, const char *what) {
  int v = r->verdict, s = r->status;
  FUZZ_CHECK(v == HV_VALID || v == HV_INVALID || v == HV_UNDECIDED, "%s: verdict %d", what, v);
  if (v == HV_VALID) FUZZ_CHECK(s == HV_ST_OK, "%s: valid with status %d", what, s);
  if (v == HV_INVALID)
    FUZZ_CHECK(s == HV_ST_TANGLED || s == HV_ST_REVERSED || s == HV_ST_COLLAPSED || s == HV_ST_DEGENERATE,
               "%s: invalid with status %d", what, s);
  if (v == HV_UNDECIDED)
    FUZZ_CHECK(s == HV_ST_BUDGET || s == HV_ST_DEPTH || s == HV_ST_INEXACT || s == HV_ST_NONFINITE || s == HV_ST_BADWEIGHT,
               "%s: undecided with status %d", what, s);
  FUZZ_CHECK(!isnan(r->jmin_lower) && !isnan(r->jmin_upper), "%s: NaN bound [%g, %g]", what,
             r->jmin_lower, r->jmin_upper);
  FUZZ_CHECK(r->jmin_lower <= r->jmin_upper, "%s: jmin_lower %.17g > jmin_upper %.17g (verdict %d status %d)",
             what, r->jmin_lower, r->jmin_upper, v, s);
  if (v == HV_VALID) {
    FUZZ_CHECK(r->jmin_lower >= 0, "%s: valid with jmin_lower %.17g", what, r->jmin_lower);
    FUZZ_CHECK(r->jmin_upper > 0, "%s: valid with jmin_upper %.17g", what, r->jmin_upper);
  }
  if (v == HV_INVALID) {
    FUZZ_CHECK(r->jmin_upper <= 0, "%s: invalid with jmin_upper %.17g", what, r->jmin_upper);
    if (shape > 0)
      FUZZ_CHECK(fuzz_in_ref(shape, r->witness_ref), "%s: witness (%.17g, %.17g, %.17g) outside the reference %s",
                 what, r->witness_ref[0], r->witness_ref[1], r->witness_ref[2], hv_type_name(&(hv_elemtype){shape, 1, 0}));
  }
}

/* The readers' promises about a mesh (include/hovalid.h, hv_mesh), then every
 * element certified with small budgets and its result checked. */
static inline void fuzz_certify_mesh(const hv_mesh *m) {
  size_t e, k;
  if (!m->nelem) return; /* the arrays may be NULL then */
  FUZZ_CHECK(m->conn_ptr && m->gmsh_type, "mesh without arrays");
  FUZZ_CHECK(m->conn_ptr[0] == 0, "conn_ptr[0] = %zu", m->conn_ptr[0]);
  for (e = 0; e < m->nelem; e++) {
    int nn;
    FUZZ_CHECK(m->conn_ptr[e + 1] >= m->conn_ptr[e], "conn_ptr decreases at %zu", e);
    /* skipped cells may have any count (VTK vertices, poly-lines: io/vtk.c keeps them) */
    if (!hv_mesh_skip_reason(m, e) && !hv_gmsh_type_info(m->gmsh_type[e], NULL, &nn, NULL))
      FUZZ_CHECK(m->conn_ptr[e + 1] - m->conn_ptr[e] == (size_t)nn, "element %zu (type %d): %zu nodes, not %d",
                 e, m->gmsh_type[e], m->conn_ptr[e + 1] - m->conn_ptr[e], nn);
    for (k = m->conn_ptr[e]; k < m->conn_ptr[e + 1]; k++)
      FUZZ_CHECK(m->conn[k] < m->nnodes, "element %zu: node %zu of %zu", e, m->conn[k], m->nnodes);
    if (m->basis)
      FUZZ_CHECK(m->basis[e] == HV_LAGRANGE || m->basis[e] == HV_BEZIER || m->basis[e] == HV_NODES_OTHER ||
                 m->basis[e] == HV_GAUSS_LOBATTO || m->basis[e] == HV_CLOSED_GL,
                 "element %zu: basis %d", e, m->basis[e]);
  }
  hv_result *res = malloc(sizeof(hv_result) * (m->nelem + 1));
  if (!res) abort();
  hv_options o = fuzz_opts(HV_EXACT_AUTO);
  int rc = hv_certify_mesh(fuzz_ctx(), m, &o, 1, res);
  FUZZ_CHECK(rc == 0 || rc == HV_ENOMEM, "hv_certify_mesh on a mesh the reader accepted: %s", hv_strerror(rc));
  if (!rc)
    for (e = 0; e < m->nelem; e++) {
      hv_elemtype t;
      int shape = 0;
      if (res[e].verdict == HV_SKIPPED) continue;
      if (!hv_type_from_gmsh(m->gmsh_type[e], &t)) shape = t.shape;
      fuzz_check_result(&res[e], shape, "mesh element");
    }
  free(res);
}

/* the harnesses of readers built on libraries that open files by name
 * (Exodus, CGNS): each input through one temporary file per process, the
 * reader's contract checked, then what it read certified */
typedef int (*fuzz_file_reader)(const char *path, char *buf, size_t len, hv_mesh *m, char *err, size_t errlen);
static inline void fuzz_through_file(const uint8_t *data, size_t size, const char *ext, fuzz_file_reader rd) {
  static char path[64];
  hv_mesh m;
  char err[512];
  if (!path[0]) snprintf(path, sizeof path, "/tmp/hv-fuzz-%ld%s", (long)getpid(), ext);
  FILE *f = fopen(path, "wb");
  if (!f) abort();
  if (size && fwrite(data, 1, size, f) != size) abort();
  fclose(f);
  char *b = fuzz_buf(data, size);
  memset(&m, 0, sizeof m);
  int rc = rd(path, b, size, &m, err, sizeof err);
  free(b);
  FUZZ_CHECK(rc == 0 || rc == HV_EFORMAT || rc == HV_ENOMEM || rc == HV_EUNSUPPORTED, "return code %d", rc);
  if (rc) {
    FUZZ_CHECK(!err[0] || !strncmp(err, path, strlen(path)), "message without the file name: '%s'", err);
    hv_mesh_free(&m);
    return;
  }
  fuzz_certify_mesh(&m);
  hv_mesh_free(&m);
}

#endif
