/* Mutation fuzzing of the readers and what follows them, for ASan/UBSan builds:
 * every input file is mutated (byte changes, cuts, deletions) N times, then read
 * and, when it reads, certified.  A crash, a sanitizer report or a hang is a bug.
 * Usage: make fuzz  (or build/fuzz_readers N FILE...; the file type is taken
 * from the name: .msh, .mesh (MFEM NURBS), anything else VTK) */
#include "hovalid.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
static unsigned long long st = 0x2545F4914F6CDD1Dull;
static unsigned long long rnd(void) { st ^= st << 13; st ^= st >> 7; st ^= st << 17; return st; }
int main(int argc, char **argv) {
  hv_context *ctx; hv_context_new(&ctx);
  hv_workspace *ws; hv_workspace_new(ctx, &ws);
  if (argc < 3) { fprintf(stderr, "usage: fuzz_readers N FILE...\n"); return 2; }
  int iters = atoi(argv[1]);
  const char *tmp = "build/fuzz.in";
  for (int f = 2; f < argc; f++) {
    FILE *fp = fopen(argv[f], "rb"); fseek(fp, 0, SEEK_END); long n = ftell(fp); fseek(fp, 0, SEEK_SET);
    char *buf = malloc(n + 1); fread(buf, 1, n, fp); fclose(fp);
    for (int it = 0; it < iters; it++) {
      char *b = malloc(n + 1); memcpy(b, buf, n); long m = n;
      int k = 1 + rnd() % 4;
      for (int q = 0; q < k; q++) {
        long pos = rnd() % n; int op = rnd() % 4;
        if (op == 0) b[pos] = (char)rnd();
        else if (op == 1) b[pos] = "0123456789-.e $\n"[rnd() % 16];
        else if (op == 2) m = pos;
        else { long l = rnd() % 20; if (pos + l < m) memmove(b + pos, b + pos + l, m - pos - l), m -= l; }
      }
      FILE *o = fopen(tmp, "wb"); fwrite(b, 1, m, o); fclose(o); free(b);
      char err[512]; hv_mesh mesh; hv_nurbs_mesh nm;
      if (strstr(argv[f], ".msh")) { if (!hv_read_msh(tmp, &mesh, err, sizeof err)) { hv_result *r = malloc(sizeof(hv_result) * (mesh.nelem + 1)); hv_certify_mesh(ctx, &mesh, NULL, 1, r); free(r); hv_mesh_free(&mesh); } }
      else if (strstr(argv[f], ".mesh")) { if (!hv_read_mfem_nurbs(tmp, &nm, err, sizeof err)) { for (int i = 0; i < nm.npatch; i++) { int ns[3]; size_t t; hv_patch_spans(&nm.patch[i], ns, &t); hv_result *r = malloc(sizeof(hv_result) * (t + 1)); hv_certify_patch(ws, &nm.patch[i], NULL, r, NULL); free(r); } hv_nurbs_mesh_free(&nm); } }
      else { if (!hv_read_vtk(tmp, &mesh, err, sizeof err)) { hv_result *r = malloc(sizeof(hv_result) * (mesh.nelem + 1)); hv_certify_mesh(ctx, &mesh, NULL, 1, r); free(r); hv_mesh_free(&mesh); } }
    }
    free(buf);
  }
  printf("fuzz done\n");
  hv_workspace_free(ws); hv_context_free(ctx);
}
