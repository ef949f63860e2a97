/* hovalid: the command line -- options and --help. */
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

static const char *usage =
  "usage: hovalid [options] FILE...\n"
  "\n"
  "Certify the geometric validity of curved (high-order) finite elements: for every\n"
  "element, prove that the Jacobian determinant J is > 0 on the whole reference element\n"
  "(valid), or exhibit a point where J <= 0 (invalid, with the witness), or -- only when\n"
  "the per-element budget runs out -- say undecided with proved bounds on min J.\n"
  "\n"
  "Input, recognised by content (FILE '-' is standard input): Gmsh .msh files\n"
  "(MSH 2.2, 4.0 and 4.1, ASCII and binary); VTK unstructured grids\n"
  "(.vtu XML: ascii, binary, appended, zlib; legacy .vtk, ASCII and BINARY) with Lagrange, Bezier (rational\n"
  "with RationalWeights) and quadratic cells; MFEM meshes (v1.0-v1.3, non-conforming\n"
  "NC v1.0 and legacy v1.1 with vertex_parents, straight and curved: H1, H1Pos, L2 and\n"
  "legacy nodes; ids are MFEM's 0-based element numbers, for NC meshes those of its leaf\n"
  "elements); MFEM NURBS\n"
  "meshes (every knot span of every patch is certified; CSV rows patch:i:j[:k]); Exodus II\n"
  "files (through the Exodus library, when built with it); CGNS files\n"
  "(unstructured zones, through the CGNS library; CSV rows are CGNS element numbers, zone\n"
  "by zone); Medit .mesh and .meshb files (versions 1-4; ids are positions in the file).\n"
  "Triangles, tets and quads of order 1-5, hexes and prisms of order 1-4,\n"
  "pyramids of order 1-4, serendipity quad8, hex20, prism15, pyr13 (Gmsh's, Exodus's),\n"
  "pyr13vtk (VTK_QUADRATIC_PYRAMID, another element on the same nodes), pyr15mfem,\n"
  "pyr37mfem, pyr77mfem (MFEM's order-2, 3 and 4 H1 pyramids), pyr14pos, pyr30pos, pyr55pos (MFEM's\n"
  "H1Pos pyramids); MFEM's Gauss-Lobatto\n"
  "nodes of order 3-4 and closed Gauss-Legendre ones of order 3 (in floating point only,\n"
  "with proved bounds); 2D elements off a\n"
  "z = const plane are certified as surfaces (n . n0 > 0).  Elements of lower dimension\n"
  "than the mesh (boundary faces), unsupported types and nodes hovalid has no conversion\n"
  "for (MFEM's open bases, closed Gauss-Legendre of order >= 4) are skipped and\n"
  "counted by type.\n"
  "\n"
  "Options:\n"
  "  --json               print a machine-readable summary (JSON) instead of text\n"
  "  --elements=OUT.csv   write one row per certified element:\n"
  "                       element,type,verdict,jmin_lower,jmin_upper,witness,status,subdomains,exact\n"
  "                       (witness: reference coordinates, then ':' and the physical point;\n"
  "                       numbers with the fewest digits that read back as the same double;\n"
  "                       OUT '-': standard output, and the summary goes to standard error)\n"
  "  --output=OUT.vtu|OUT.msh  write the mesh with per-element arrays hovalid_verdict,\n"
  "                       hovalid_status, hovalid_jmin_lower, hovalid_jmin_upper,\n"
  "                       hovalid_jmin_ratio, hovalid_id (VTK XML for ParaView, or\n"
  "                       MSH 4.1 with one view per array for Gmsh; one input file;\n"
  "                       MFEM NURBS: one Bezier cell per knot span in a .vtu, the\n"
  "                       spans' straight corner cells in a .msh)\n"
  "  --binary             binary .msh outputs (default ASCII)\n"
  "  --extract=OUT.vtu|OUT.msh  the same, only the invalid and undecided elements\n"
  "  --fix-reversed=OUT.msh|OUT.vtu  the mesh with every reversed element (J < 0 on the\n"
  "                       whole element: numbered the other way round) renumbered to its\n"
  "                       mirror image, certified again and written with its arrays;\n"
  "                       tangled elements are never touched\n"
  "  --witnesses=OUT.vtu|OUT.pos  the witness points of invalid elements (VTK vertices\n"
  "                       with hovalid_id, or a Gmsh list-based view)\n"
  "  --list=N             list the first N invalid, then undecided, elements in the\n"
  "                       summary (id, type, status, min J bounds, witness; default 10)\n"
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
  "  --quiet              no progress line (one is shown on stderr, when it is a\n"
  "                       terminal, for runs longer than about two seconds)\n"
  "  -h, --help           this help;  --version  the version\n"
  "\n"
  "J is d x / d xi on hovalid's reference elements: unit simplex, [0,1]^n for quads and\n"
  "hexes, unit triangle x [0,1] for prisms (Gmsh's [-1,1] boxes give J / 2^n).\n"
  "\n"
  "Exit status: 0 all valid, 1 some invalid, 2 some undecided and none invalid,\n"
  "3 bad usage, unreadable input or unwritable output (then no CSV is left).\n"
  "\n"
  "Examples:  hovalid -j 2 --elements=report.csv mesh.msh\n"
  "           hovalid --output=checked.vtu --extract=bad.msh mesh.msh\n";


static int parse_int(const char *s, int *v, int lo, int hi) {
  char *e;
  long x = strtol(s, &e, 10);
  if (!*s || *e || x < lo || x > hi) return -1;
  *v = (int)x;
  return 0;
}

/* an output file name of option opt must end in one of two extensions */
static int out_ext(const char *opt, const char *f, const char *x1, const char *x2) {
  size_t n = strlen(f);
  if (n > 4 && (!strcmp(f + n - 4, x1) || !strcmp(f + n - 4, x2))) return 0;
  fprintf(stderr, "hovalid: %.*s needs a file name ending in %s or %s, not '%s'\n", (int)(strchr(opt, '=') - opt),
          opt, x1, x2, f);
  return -1;
}

int hv__cli_parse(int argc, char **argv, hv__cli_args *A) {
  hv_options opt;
  int json = 0, nthreads = 0, i, nfiles = 0;
  const char *csv = NULL;
  char **files = argv; /* file arguments are compacted in place: no allocation */
  hv_options_default(&opt);
  memset(A, 0, sizeof *A);
  A->list = 10;
  for (i = 1; i < argc; i++) {
    const char *a = argv[i];
    if (!strcmp(a, "-h") || !strcmp(a, "--help")) { fputs(usage, stdout); return 0; }
    else if (!strcmp(a, "--version")) { printf("hovalid %s (%s, %s)\n", HV_VERSION, hv_have_gmp() ? "GMP" : "no GMP", hv_have_exodus() ? "Exodus" : "no Exodus"); return 0; }
    else if (!strcmp(a, "--json")) json = 1;
    else if (!strcmp(a, "--no-classify")) opt.classify = 0;
    else if (!strncmp(a, "--elements=", 11)) csv = a + 11;
    else if (!strncmp(a, "--output=", 9)) { if (out_ext(a, a + 9, ".vtu", ".msh")) return 3; A->output = a + 9; }
    else if (!strncmp(a, "--extract=", 10)) { if (out_ext(a, a + 10, ".vtu", ".msh")) return 3; A->extract = a + 10; }
    else if (!strncmp(a, "--fix-reversed=", 15)) { if (out_ext(a, a + 15, ".vtu", ".msh")) return 3; A->fix = a + 15; }
    else if (!strncmp(a, "--witnesses=", 12)) { if (out_ext(a, a + 12, ".vtu", ".pos")) return 3; A->witnesses = a + 12; }
    else if (!strcmp(a, "--binary")) A->binary = 1;
    else if (!strcmp(a, "--quiet")) A->quiet = 1;
    else if (!strncmp(a, "--list=", 7)) {
      if (parse_int(a + 7, &A->list, 0, 1000000)) { fprintf(stderr, "hovalid: --list needs a count >= 0, not '%s'\n", a + 7); return 3; }
    }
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
  if (nfiles > 1 && (A->output || A->extract || A->witnesses || A->fix)) {
    fprintf(stderr, "hovalid: --output, --extract, --witnesses and --fix-reversed take one input file, not %d\n", nfiles);
    return 3;
  }

  opt.jmax = A->output || A->extract || A->fix; /* the writers' hovalid_jmin_ratio needs max J */
  A->opt = opt; A->json = json; A->nthreads = nthreads; A->nfiles = nfiles;
  A->csv = csv; A->files = files;
  return -1;
}
