/* hovalid: the command-line tool (start-up; the rest is in options.c, run.c, report.c). */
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
  hv__cli_args A;
  int status;
  passive_wait(argv);
  if ((status = hv__cli_parse(argc, argv, &A)) >= 0) return status;
  hv__cli_stats *S = calloc(1, sizeof *S);
  if (!S) { fputs("hovalid: out of memory\n", stderr); return 3; }
  status = hv__cli_run(&A, S);
  if (!status) {
    /* --elements=-: the CSV went to standard output, the summary goes to
     * standard error (its write checks below then check that stream) */
    int csv_stdout = A.csv && !strcmp(A.csv, "-");
    if (csv_stdout && dup2(STDERR_FILENO, STDOUT_FILENO) < 0) {
      fprintf(stderr, "hovalid: cannot send the summary to standard error: %s\n", strerror(errno));
      status = 3;
    } else hv__cli_report(&A, S);
    if (!status) status = S->n[1] ? 1 : S->n[2] ? 2 : 0;
    /* stdout on a full disk or a closed pipe: an error, not a success */
    if (fflush(stdout) || ferror(stdout)) {
      fprintf(stderr, "hovalid: cannot write the summary to standard %s: %s\n",
              csv_stdout ? "error" : "output", strerror(errno));
      status = 3;
    }
  }
  free(S->winv); free(S->wund); free(S->per_file);
  free(S);
  return status;
}
