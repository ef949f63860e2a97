/* libFuzzer harness: the Exodus II reader.  The Exodus library opens files by
 * name, so each input is written to one temporary file first (as the reader
 * itself does for standard input); then the mesh is certified.  Findings
 * inside libnetcdf are findings too: hovalid checks a classic file's header
 * against its size before the library reads it. */
#define _POSIX_C_SOURCE 200809L
#include "fuzz_common.h"
#include <unistd.h>

static const char *fuzz_path(const char *ext) {
  static char p[64];
  if (!p[0]) snprintf(p, sizeof p, "/tmp/hv-fuzz-%ld%s", (long)getpid(), ext);
  return p;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  hv_mesh m;
  char err[512];
  const char *path = fuzz_path(".e");
  FILE *f = fopen(path, "wb");
  if (!f) abort();
  if (size && fwrite(data, 1, size, f) != size) abort();
  fclose(f);
  char *b = fuzz_buf(data, size);
  memset(&m, 0, sizeof m);
  int rc = hv__read_exodus(path, b, size, &m, err, sizeof err);
  free(b);
  FUZZ_CHECK(rc == 0 || rc == HV_EFORMAT || rc == HV_ENOMEM || rc == HV_EUNSUPPORTED, "return code %d", rc);
  if (rc) { FUZZ_CHECK(!err[0] || !strncmp(err, path, strlen(path)), "message without the file name: '%s'", err); hv_mesh_free(&m); return 0; }
  fuzz_certify_mesh(&m);
  hv_mesh_free(&m);
  return 0;
}
