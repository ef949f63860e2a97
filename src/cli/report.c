/* hovalid: the summary of a run, as text or JSON. */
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

static void fmt_g(char *b, size_t n, double x) {
  if (isinf(x)) snprintf(b, n, x > 0 ? "inf" : "-inf");
  else snprintf(b, n, "%.17g", x);
}
/* MFEM's geometry numbers (Geometry::Type) */
const char *hv__cli_mfem_geom_name(int g) {
  static const char *nm[8] = {"point", "segment", "triangle", "square", "tetrahedron", "cube", "prism", "pyramid"};
  return g >= 0 && g < 8 ? nm[g] : "?";
}


/* a JSON string: quotes, backslashes and control characters escaped */
static void json_str(const char *t) {
  putchar('"');
  for (; *t; t++) {
    unsigned char c = (unsigned char)*t;
    if (c == '"' || c == '\\') printf("\\%c", c);
    else if (c < 0x20) printf("\\u%04x", c);
    else putchar(c);
  }
  putchar('"');
}

static void json_num(double x) {
  char b[40];
  if (!isfinite(x)) { fputs("null", stdout); return; }
  fmt_g(b, sizeof b, x);
  fputs(b, stdout);
}

/* the worst elements, invalid then undecided, at most list of them, then how many more */
static void report_worst(const hv__cli_args *A, const hv__cli_stats *S, int json) {
  long long more = S->n[HV_INVALID] + S->n[HV_UNDECIDED];
  int k, shown = 0;
  for (k = 0; k < S->nwinv + S->nwund && shown < A->list; k++, shown++) {
    const struct hv__cli_worst *w = k < S->nwinv ? &S->winv[k] : &S->wund[k - S->nwinv];
    char lo[40], hi[40];
    fmt_g(lo, sizeof lo, w->lo); fmt_g(hi, sizeof hi, w->hi);
    if (json) {
      printf("%s{", k ? ", " : "");
      if (A->nfiles > 1) { printf("\"file\": "); json_str(A->files[w->file]); printf(", "); }
      printf("\"id\": "); json_str(w->id);
      printf(", \"type\": \"%s\", \"verdict\": \"%s\", \"status\": \"%s\", \"jmin_lower\": ", w->type,
             hv_verdict_name(w->verdict), hv_status_name(w->status));
      json_num(w->lo); printf(", \"jmin_upper\": "); json_num(w->hi);
      if (w->verdict == HV_INVALID) {
        printf(", \"witness\": ["); json_num(w->xyz[0]); printf(", "); json_num(w->xyz[1]); printf(", ");
        json_num(w->xyz[2]); printf("]");
      }
      printf("}");
    } else {
      if (!k) printf("  worst elements (invalid, then undecided, in file order):\n");
      printf("    %s%s%s %s %s, min J in [%s, %s]", A->nfiles > 1 ? A->files[w->file] : "", A->nfiles > 1 ? ": " : "",
             w->id, w->type, hv_status_name(w->status), lo, hi);
      if (w->verdict == HV_INVALID) printf(", J <= 0 at (%.17g, %.17g, %.17g)", w->xyz[0], w->xyz[1], w->xyz[2]);
      printf("\n");
    }
  }
  more -= shown;
  if (json) printf("], \"worst_more\": %lld", more);
  else if (shown && more > 0) printf("    ... and %lld more\n", more);
}

void hv__cli_report(const hv__cli_args *A, const hv__cli_stats *S) {
  int json = A->json, nfiles = A->nfiles;
  const char *csv = A->csv;
  long long total = S->n[0] + S->n[1] + S->n[2] + S->n[3], cert = total - S->n[3];
  int g;
  char lo[40], hi[40];
  fmt_g(lo, sizeof lo, cert ? S->jlo : NAN); fmt_g(hi, sizeof hi, cert ? S->jhi : NAN);
  if (json) {
    printf("{\"schema\": \"hovalid-summary/1\", \"elements\": %lld, \"certified\": %lld, \"valid\": %lld, \"invalid\": %lld, \"undecided\": %lld, \"skipped\": %lld",
           total, cert, S->n[0], S->n[1], S->n[2], S->n[3]);
    printf(", \"reversed\": %lld, \"tangled\": %lld, \"collapsed\": %lld, \"degenerate\": %lld",
           S->st[HV_ST_REVERSED], S->st[HV_ST_TANGLED], S->st[HV_ST_COLLAPSED], S->st[HV_ST_DEGENERATE]);
    printf(", \"undecided_budget\": %lld, \"undecided_depth\": %lld, \"undecided_inexact\": %lld, \"nonfinite\": %lld",
           S->st[HV_ST_BUDGET], S->st[HV_ST_DEPTH], S->st[HV_ST_INEXACT], S->st[HV_ST_NONFINITE]);
    printf(", \"subdivided\": %lld, \"exact\": %lld, \"surface_elements\": %lld", S->subdivided, S->exact, S->surface);
    if (A->fix) printf(", \"fixed_reversed\": %lld, \"fixed_valid\": %lld", S->fixed, S->fixed_valid);
    if (cert) printf(", \"jmin_lower\": %s, \"jmin_upper\": %s",
                     isinf(S->jlo) ? "null" : lo, isinf(S->jhi) ? "null" : hi);
    printf(", \"read_seconds\": %.6f, \"certify_seconds\": %.6f, \"csv_seconds\": %.6f", S->tread, S->tcert, S->tcsv);
    printf(", \"types\": {");
    int first = 1;
    for (g = 0; g < NTYPE; g++) {
      const long long *b = S->by_type[g];
      if (!(b[0] + b[1] + b[2])) continue;
      hv_elemtype t; hv_type_from_gmsh(g, &t);
      printf("%s\"%s\": {\"gmsh_type\": %d, \"valid\": %lld, \"invalid\": %lld, \"undecided\": %lld}",
             first ? "" : ", ", hv_type_name(&t), g, b[0], b[1], b[2]);
      first = 0;
    }
    for (g = 0; g < S->nkind; g++) {
      const long long *b = S->by_kind[g];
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
    /* the skipped types without a Gmsh number, named as the text summary names them */
    for (g = 0; g < NTYPE; g++)
      if (S->skip_vtk[g]) {
        printf("%s\"VTK cell type %d\": {\"name\": \"VTK cell type %d\", \"lower_dimension\": 0, \"unsupported\": %lld, "
               "\"not_planar\": 0, \"other_nodes\": 0}", first ? "" : ", ", g, g, S->skip_vtk[g]);
        first = 0;
      }
    for (g = 0; g < 8; g++) {
      int p;
      for (p = 0; p <= 32; p++)
        if (S->skip_mfem[g][p]) {
          printf("%s\"MFEM %s of order %d\": {\"name\": \"MFEM %s of order %d\", \"lower_dimension\": 0, "
                 "\"unsupported\": %lld, \"not_planar\": 0, \"other_nodes\": 0}", first ? "" : ", ",
                 hv__cli_mfem_geom_name(g), p, hv__cli_mfem_geom_name(g), p, S->skip_mfem[g][p]);
          first = 0;
        }
    }
    for (g = 0; g < NTYPE; g++)
      if (S->skip_cgns[g]) {
        const char *nm = hv_cgns_skip_name(-HV_CGNS_SKIP_BASE - g);
        printf("%s\"CGNS %s\": {\"name\": \"CGNS %s\", \"lower_dimension\": 0, \"unsupported\": %lld, "
               "\"not_planar\": 0, \"other_nodes\": 0}", first ? "" : ", ", nm, nm, S->skip_cgns[g]);
        first = 0;
      }
    for (g = 0; g < 256; g++)
      if (S->skip_medit[g]) {
        const char *nm = hv_medit_type_name(-HV_MEDIT_TYPE0 - g);
        printf("%s\"Medit %s\": {\"name\": \"Medit %s\", \"lower_dimension\": 0, \"unsupported\": %lld, "
               "\"not_planar\": 0, \"other_nodes\": 0}", first ? "" : ", ", nm, nm, S->skip_medit[g]);
        first = 0;
      }
    for (g = 0; g < S->nexo; g++) {
      int low;
      const char *nm = hv_exodus_type_name(S->exo_type[g], &low);
      printf("%s\"Exodus %s\": {\"name\": \"Exodus %s\", \"lower_dimension\": %lld, \"unsupported\": %lld, "
             "\"not_planar\": 0, \"other_nodes\": 0}", first ? "" : ", ", nm ? nm : "?", nm ? nm : "?",
             low ? S->exo_n[g] : 0, low ? 0 : S->exo_n[g]);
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
        printf("%s\"%s order %d\": %lld", first ? "" : ", ", hv__cli_mfem_geom_name(g), p, S->skip_mfem[g][p]);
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
    printf("}, \"skipped_medit_types\": {");
    first = 1;
    for (g = 0; g < 256; g++) {
      if (!S->skip_medit[g]) continue;
      printf("%s\"%s\": %lld", first ? "" : ", ", hv_medit_type_name(-HV_MEDIT_TYPE0 - g), S->skip_medit[g]);
      first = 0;
    }
    printf("}, \"skipped_exodus_types\": {");
    for (g = 0; g < S->nexo; g++) {
      int low;
      const char *nm = hv_exodus_type_name(S->exo_type[g], &low);
      printf("%s\"%s\": {\"lower_dimension\": %lld, \"unsupported\": %lld}", g ? ", " : "", nm ? nm : "?",
             low ? S->exo_n[g] : 0, low ? 0 : S->exo_n[g]);
    }
    if (S->per_file) {
      printf("}, \"files\": [");
      for (g = 0; g < nfiles; g++) {
        const struct hv__cli_file *pf = &S->per_file[g];
        long long t = pf->n[0] + pf->n[1] + pf->n[2] + pf->n[3], c = t - pf->n[3];
        printf("%s{\"file\": ", g ? ", " : "");
        json_str(A->files[g]);
        printf(", \"elements\": %lld, \"certified\": %lld, \"valid\": %lld, \"invalid\": %lld, \"undecided\": %lld, "
               "\"skipped\": %lld", t, c, pf->n[0], pf->n[1], pf->n[2], pf->n[3]);
        if (c) { printf(", \"jmin_lower\": "); json_num(pf->jlo); printf(", \"jmin_upper\": "); json_num(pf->jhi); }
        printf("}");
      }
      printf("]");
    } else printf("}");
    printf(", \"worst\": [");
    report_worst(A, S, 1);
    printf("}\n");
  } else {
    printf("hovalid %s: %d file%s, %lld elements: %lld certified, %lld skipped\n", HV_VERSION, nfiles,
           nfiles > 1 ? "s" : "", total, cert, S->n[3]);
    printf("  valid      %lld\n", S->n[0]);
    printf("  invalid    %lld (reversed %lld, tangled %lld, collapsed %lld, degenerate %lld)\n", S->n[1],
           S->st[HV_ST_REVERSED], S->st[HV_ST_TANGLED], S->st[HV_ST_COLLAPSED], S->st[HV_ST_DEGENERATE]);
    printf("  undecided  %lld (budget %lld, depth %lld, inexact %lld, non-finite input %lld)\n", S->n[2],
           S->st[HV_ST_BUDGET], S->st[HV_ST_DEPTH], S->st[HV_ST_INEXACT], S->st[HV_ST_NONFINITE]);
    {
      int wd = 8; /* the type column: as wide as the longest name it shows (pyr37mfem is 9) */
      for (g = 0; g < NTYPE; g++) {
        const long long *b = S->by_type[g];
        hv_elemtype t;
        if (!(b[0] + b[1] + b[2]) || hv_type_from_gmsh(g, &t)) continue;
        if ((int)strlen(hv_type_name(&t)) > wd) wd = (int)strlen(hv_type_name(&t));
      }
      for (g = 0; g < NTYPE; g++) {
        const long long *b = S->by_type[g];
        if (!(b[0] + b[1] + b[2])) continue;
        hv_elemtype t; hv_type_from_gmsh(g, &t);
        if (g == HV_TYPE_VTK_PYR13) /* hovalid's number for a VTK cell, not Gmsh's */
          printf("  %-*s (VTK 27): %lld valid, %lld invalid, %lld undecided\n", wd, hv_type_name(&t), b[0], b[1], b[2]);
        else if (g == HV_TYPE_MFEM_PYR15 || g == HV_TYPE_MFEM_PYR37 || g == HV_TYPE_MFEM_PYR77) /* and for MFEM's H1 and H1Pos pyramids */
          printf("  %-*s (MFEM H1): %lld valid, %lld invalid, %lld undecided\n", wd, hv_type_name(&t), b[0], b[1], b[2]);
        else if (g == HV_TYPE_MFEM_POS_PYR14 || g == HV_TYPE_MFEM_POS_PYR30 || g == HV_TYPE_MFEM_POS_PYR55)
          printf("  %-*s (MFEM H1Pos): %lld valid, %lld invalid, %lld undecided\n", wd, hv_type_name(&t), b[0], b[1], b[2]);
        else printf("  %-*s (gmsh %2d): %lld valid, %lld invalid, %lld undecided\n", wd, hv_type_name(&t), g, b[0], b[1], b[2]);
      }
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
          printf("  skipped MFEM %s of order %d: %lld (no element hovalid certifies)\n", hv__cli_mfem_geom_name(g), p,
                 S->skip_mfem[g][p]);
    }
    for (g = 0; g < NTYPE; g++)
      if (S->skip_cgns[g])
        printf("  skipped CGNS %s: %lld (%s)\n", hv_cgns_skip_name(-HV_CGNS_SKIP_BASE - g), S->skip_cgns[g],
               g == HV_CGNS_STRUCTURED ? "structured zones are not read" : "type not supported");
    for (g = 0; g < 256; g++)
      if (S->skip_medit[g])
        printf("  skipped Medit %s: %lld (no node order known without its Ordering keyword, or no element hovalid certifies)\n",
               hv_medit_type_name(-HV_MEDIT_TYPE0 - g), S->skip_medit[g]);
    for (g = 0; g < S->nexo; g++) {
      int low;
      const char *nm = hv_exodus_type_name(S->exo_type[g], &low);
      printf("  skipped Exodus %s: %lld (%s)\n", nm ? nm : "?", S->exo_n[g],
             low ? "lower-dimensional or not a volume/face element" : "no element hovalid certifies");
    }
    if (A->fix)
      printf("  --fix-reversed: %lld reversed element%s renumbered to the mirror image, %lld valid after it"
             " (certified again), written to %s\n", S->fixed, S->fixed == 1 ? "" : "s", S->fixed_valid, A->fix);
    else if (cert > 0 && S->st[HV_ST_REVERSED] == cert)
      printf("  every certified element is reversed (nodes numbered the other way round, e.g. clockwise):"
             " --fix-reversed=OUT.msh writes them renumbered\n");
    if (S->surface)
      printf("  surface elements %lld: certified n . n0 > 0 (n = x_xi x x_eta, n0 the vertex normal);\n"
             "    their bounds below are of n . n0\n", S->surface);
    if (cert) printf("  global min J in [%s, %s] (proved)\n", lo, hi);
    printf("  subdivided %lld, exact arithmetic %lld\n", S->subdivided, S->exact);
    printf("  time: read %.3f s, certify %.3f s", S->tread, S->tcert);
    if (S->tcert > 0 && cert) printf(" (%.3g elements/s)", (double)cert / S->tcert);
    if (csv) printf(", CSV %.3f s", S->tcsv);
    printf("\n");
    report_worst(A, S, 0);
  }
}
