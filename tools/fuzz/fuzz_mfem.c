/* libFuzzer harness: the MFEM NURBS reader on a memory buffer; every patch it
 * returns must pass hv_patch_check, then all are certified together
 * (hv_certify_patches) with small budgets. */
#include "fuzz_common.h"

/* spans beyond this are not certified: the reader's bound is the file's size,
 * the run's time is ours */
#define MAX_SPANS 20000

/* an invalid span's witness holds patch parameters: inside that span's knot box */
static void check_witness(const hv_patch *p, size_t s, const hv_result *r) {
  int d;
  for (d = 0; d < p->dim; d++) {
    int q, nk = p->ncp[d] + p->degree[d] + 1, cnt = 0, ns = 0;
    for (q = 0; q + 1 < nk; q++) ns += p->knots[d][q] < p->knots[d][q + 1];
    size_t idx = s % (size_t)ns;
    s /= (size_t)ns;
    for (q = 0; q + 1 < nk; q++)
      if (p->knots[d][q] < p->knots[d][q + 1] && (size_t)cnt++ == idx) break;
    double u = r->witness_ref[d];
    FUZZ_CHECK(u >= p->knots[d][q] && u <= p->knots[d][q + 1], "span witness %.17g outside [%.17g, %.17g] (direction %d)",
               u, p->knots[d][q], p->knots[d][q + 1], d);
  }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  hv_nurbs_mesh m;
  char err[256];
  char *b = fuzz_buf(data, size);
  int rc = hv__read_mfem_nurbs_buf("fuzz.mesh", b, size, &m, err, sizeof err);
  free(b);
  FUZZ_CHECK(rc == 0 || rc == HV_EFORMAT || rc == HV_ENOMEM, "return code %d", rc);
  if (rc) { FUZZ_CHECK(!strncmp(err, "fuzz.mesh:", 10), "message without the file name: '%s'", err); return 0; }
  FUZZ_CHECK(m.npatch > 0 && m.patch, "success without patches");
  FUZZ_CHECK(m.dim == 2 || m.dim == 3, "dimension %d", m.dim);
  size_t *off = malloc(sizeof(size_t) * ((size_t)m.npatch + 1));
  if (!off) abort();
  off[0] = 0;
  int i, big = 0;
  for (i = 0; i < m.npatch; i++) {
    char msg[200];
    int ns[3];
    size_t tot;
    FUZZ_CHECK(m.patch[i].dim == m.dim, "patch %d: dimension %d in a %dD mesh", i, m.patch[i].dim, m.dim);
    FUZZ_CHECK(!hv_patch_check(&m.patch[i], msg, sizeof msg), "patch %d fails hv_patch_check: %s", i, msg);
    FUZZ_CHECK(!hv_patch_spans(&m.patch[i], ns, &tot), "patch %d: hv_patch_spans fails", i);
    off[i + 1] = off[i] + tot;
    if (off[i + 1] > MAX_SPANS) big = 1;
  }
  if (!big) {
    hv_result *res = malloc(sizeof(hv_result) * (off[m.npatch] + 1));
    if (!res) abort();
    hv_options o = fuzz_opts(HV_EXACT_AUTO);
    rc = hv_certify_patches(fuzz_ctx(), m.patch, m.npatch, &o, 1, off, res);
    FUZZ_CHECK(rc == 0 || rc == HV_ENOMEM, "hv_certify_patches on patches the reader accepted: %s", hv_strerror(rc));
    if (!rc)
      for (i = 0; i < m.npatch; i++)
        for (size_t k = off[i]; k < off[i + 1]; k++) {
          fuzz_check_result(&res[k], 0, "span");
          if (res[k].verdict == HV_INVALID) check_witness(&m.patch[i], k - off[i], &res[k]);
        }
    free(res);
  }
  free(off);
  hv_nurbs_mesh_free(&m);
  return 0;
}
