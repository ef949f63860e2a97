/* The command-line tool's rooms: options.c (parsing, --help), run.c (the run
 * over the input files: reading, certifying, the CSV), report.c (the text or
 * JSON summary), main.c (start-up).  Internal to the tool. */
#ifndef HV_CLI_H
#define HV_CLI_H
#include "hovalid.h"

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
/* One thread waits for nobody: its blocks are smaller, so that its results
 * (88 bytes each) stay in L2 between the stores and the tally and leave L2 to
 * the nodes, which the certification reads in the mesh's order (Gmsh's 2D
 * meshes: in no spatial order, so mostly L2 misses).  2e5 P2 triangles at
 * -j 1: 1.17x faster with 8192 than with 65 536 (interleaved best of 11);
 * then, each pass after L2 was flushed (as after reading), best of 40
 * interleaved: 2048 (180 kB) 1.07x faster than 8192 (P2 tets 1.03x), 1024
 * and 4096 the same as 2048, 512 slower (tools/bench.py: see README) */
#define HV_CLI_BLOCK1 (HV_CLI_BLOCK < 2048 ? HV_CLI_BLOCK : 2048)
/* MFEM's geometry numbers (Geometry::Type) */

typedef struct {
  long long n[4];            /* per verdict */
  long long st[16];          /* per status */
  long long by_type[NTYPE][4];
  long long skip[5][NTYPE]; /* per hv_mesh_skip_reason, per Gmsh type */
  long long skip_vtk[NTYPE]; /* VTK cell types without a Gmsh twin */
  long long skip_mfem[8][33]; /* MFEM elements without a Gmsh type: [geometry][order] (hv_read_mfem) */
  long long skip_cgns[NTYPE]; /* CGNS element types without a Gmsh twin, structured zones */
  long long skip_medit[256]; /* Medit keywords without a known node order or certified twin, by code */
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
  /* the worst elements (--list): the first `list` invalid and undecided ones, in file order */
  struct hv__cli_worst {
    char id[48], type[24];
    int file, verdict, status;
    double lo, hi, xyz[3];
  } *winv, *wund;
  int nwinv, nwund;
  /* per input file (with several): counts by verdict and the bounds of min J */
  struct hv__cli_file {
    long long n[4];
    double jlo, jhi;
  } *per_file, *cur;
  long long fixed, fixed_valid; /* --fix-reversed: elements renumbered, and valid after it */
} hv__cli_stats;

/* what the command line asks for */
typedef struct {
  hv_options opt;
  int json, nthreads, nfiles;
  const char *csv; /* --elements=, or NULL */
  const char *output, *extract, *witnesses; /* --output=, --extract=, --witnesses=, or NULL */
  const char *fix;  /* --fix-reversed=, or NULL */
  int quiet;        /* --quiet: no progress line */
  int binary;      /* --binary: .msh outputs in binary */
  int list;        /* --list=N: worst elements in the summary */
  char **files;    /* nfiles input files (compacted in argv) */
} hv__cli_args;

/* Parses the command line into a (files compacted in place in argv).
 * Returns -1 to go on, else the exit status (--help, --version: 0; bad usage: 3,
 * message printed). */
int hv__cli_parse(int argc, char **argv, hv__cli_args *a);
/* Reads and certifies every file into S (zeroed by the caller), writes the CSV.
 * Returns 0, or 3 after a message on stderr. */
int hv__cli_run(const hv__cli_args *a, hv__cli_stats *S);
/* The summary on stdout (text, or JSON with a->json). */
void hv__cli_report(const hv__cli_args *a, const hv__cli_stats *S);
/* MFEM's geometry numbers (Geometry::Type) */
const char *hv__cli_mfem_geom_name(int g);
#endif
