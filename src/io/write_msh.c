/* Writer of Gmsh MSH 4.1 files (ASCII or binary): the mesh, one entity per
 * dimension, and one $ElementData view per result array, so that Gmsh opens
 * the file with the views ready. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <stdint.h>
#include <limits.h>
#include <math.h>
#include "internal.h"

/* the Gmsh type and node count element e is written as: its own, except for
 * nodes Gmsh would read as something else (Bezier control points, rational or
 * not; nodes not at the equispaced points; VTK's 13-node pyramid and MFEM's
 * pyramids, which are not Gmsh's): the straight element of its corners.  0: none (a type Gmsh does not
 * have). */
static int msh_type(const hv_mesh *m, size_t e, int *np) {
  int g = m->gmsh_type[e], nn = (int)(m->conn_ptr[e + 1] - m->conn_ptr[e]), lin, nc;
  int basis = m->basis ? m->basis[e] : HV_LAGRANGE;
  const hv__gmsh_type *gt = g > 0 ? hv__gmsh_find(g) : NULL;
  if (!gt || gt->nnodes != nn || gt->nnodes == 0) return 0;
  /* (.msh has no weights either; Gauss-Lobatto nodes above order 2 are not
   * Gmsh's equispaced ones) */
  if (basis == HV_BEZIER || (basis == HV_NODES_OTHER && gt->order > 1) ||
      (hv__basis_gl(basis) && gt->order > 2) || gt->serendipity >= 2) {
    if (!(nc = hv__wcorners(gt, &lin))) return 0;
    *np = nc;
    return lin;
  }
  *np = nn;
  return g;
}

static int type_dim(int g) {
  const hv__gmsh_type *gt = hv__gmsh_find(g);
  return gt ? gt->dim : 0;
}

static void put_size(FILE *f, int bin, size_t v, const char *sep) {
  if (bin) fwrite(&v, sizeof v, 1, f);
  else fprintf(f, "%zu%s", v, sep);
}
static void put_int(FILE *f, int bin, int v, const char *sep) {
  if (bin) fwrite(&v, sizeof v, 1, f);
  else fprintf(f, "%d%s", v, sep);
}
static void put_dbl(FILE *f, int bin, double v, const char *sep) {
  if (bin) fwrite(&v, sizeof v, 1, f);
  else if (isnan(v)) fprintf(f, "nan%s", sep);
  else if (isinf(v)) fprintf(f, "%s%s", v > 0 ? "inf" : "-inf", sep);
  else fprintf(f, "%.17g%s", v, sep);
}

int hv_write_msh(const char *path, const hv_mesh *m, const hv_result *res, const unsigned char *keep,
                 int binary, char *err, size_t errlen) {
  hv__wfile w;
  size_t *map = NULL, nn, ne, e, i, nout = 0, nblk = 0, *cnt = NULL;
  int rc, a, d, np, usetag = 1, bin = binary != 0, ents[4] = {0, 0, 0, 0}, topdim = 0;
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  int64_t prev = 0, first = 0;
  FILE *f;
  if (err && errlen) err[0] = 0;
  if (!path) return HV_EINVAL;
  if ((rc = hv__wsubset(m, keep, &map, &nn, &ne))) return rc; /* checks the mesh too */
  /* per Gmsh type, the elements written; the input's ids as element tags when
   * they can be (increasing, 1..INT_MAX: binary data sections hold an int),
   * else the 1-based positions (hovalid_id keeps the ids either way) */
  if (!(cnt = calloc(HV__NGMSH, sizeof *cnt))) { free(map); return HV_ENOMEM; }
  for (e = 0; e < m->nelem; e++) {
    int g;
    if (keep && !keep[e]) continue;
    if (!(g = msh_type(m, e, &np)) || g >= HV__NGMSH) continue;
    if (!cnt[g]++) nblk++;
    if (m->tag[e] <= prev || m->tag[e] > INT_MAX) usetag = 0;
    if (!nout++) first = m->tag[e];
    prev = m->tag[e];
    d = type_dim(g);
    ents[d] = 1;
    if (d > topdim) topdim = d;
  }
  if (!usetag && nout > INT_MAX) { free(map); free(cnt); return HV_EUNSUPPORTED; } /* int tags in data sections */
  if (!nout) topdim = m->dim > 0 && m->dim <= 3 ? m->dim : 0;
  ents[topdim] = 1; /* the nodes' entity */
  for (i = 0; i < m->nnodes; i++) {
    int c;
    if (map[i] == SIZE_MAX) continue;
    for (c = 0; c < 3; c++) {
      double x = m->xyz[3 * i + c];
      if (map[i] == 0 || x < lo[c]) lo[c] = x;
      if (map[i] == 0 || x > hi[c]) hi[c] = x;
    }
  }
  if ((rc = hv__wopen(&w, path, err, errlen))) { free(map); free(cnt); return rc; }
  f = w.f;
  fprintf(f, "$MeshFormat\n4.1 %d %zu\n", bin, sizeof(size_t));
  if (bin) { int one = 1; fwrite(&one, sizeof one, 1, f); fputc('\n', f); }
  fprintf(f, "$EndMeshFormat\n$Entities\n");
  for (d = 0; d < 4; d++) put_size(f, bin, (size_t)ents[d], d < 3 ? " " : "\n");
  for (d = 0; d < 4; d++) {
    int c;
    if (!ents[d]) continue;
    put_int(f, bin, 1, " ");
    if (d == 0) for (c = 0; c < 3; c++) put_dbl(f, bin, lo[c], " ");
    else for (c = 0; c < 6; c++) put_dbl(f, bin, c < 3 ? lo[c] : hi[c - 3], " ");
    put_size(f, bin, 0, d ? " " : "\n"); /* no physical tags */
    if (d) put_size(f, bin, 0, "\n");    /* no bounding entities */
  }
  if (bin) fputc('\n', f);
  fprintf(f, "$EndEntities\n$Nodes\n");
  put_size(f, bin, nn ? 1 : 0, " "); put_size(f, bin, nn, " ");
  put_size(f, bin, nn ? 1 : 0, " "); put_size(f, bin, nn, "\n");
  if (nn) {
    put_int(f, bin, topdim, " "); put_int(f, bin, 1, " "); put_int(f, bin, 0, " "); put_size(f, bin, nn, "\n");
    for (i = 1; i <= nn; i++) put_size(f, bin, i, "\n");
    for (i = 0; i < m->nnodes; i++)
      if (map[i] != SIZE_MAX) {
        put_dbl(f, bin, m->xyz[3 * i], " "); put_dbl(f, bin, m->xyz[3 * i + 1], " ");
        put_dbl(f, bin, m->xyz[3 * i + 2], "\n");
      }
  }
  if (bin) fputc('\n', f);
  fprintf(f, "$EndNodes\n$Elements\n");
  put_size(f, bin, nblk, " "); put_size(f, bin, nout, " ");
  put_size(f, bin, nout ? (usetag ? (size_t)first : 1) : 0, " ");
  put_size(f, bin, nout ? (usetag ? (size_t)prev : nout) : 0, "\n");
  {
    int g;
    size_t pos;
    for (g = 1; g < HV__NGMSH; g++) {
      if (!cnt[g]) continue;
      put_int(f, bin, type_dim(g), " "); put_int(f, bin, 1, " "); put_int(f, bin, g, " ");
      put_size(f, bin, cnt[g], "\n");
      for (e = 0, pos = 0; e < m->nelem; e++) {
        int k;
        if (keep && !keep[e]) continue;
        if (!msh_type(m, e, &np)) continue;
        pos++;
        if (msh_type(m, e, &np) != g) continue;
        put_size(f, bin, usetag ? (size_t)m->tag[e] : pos, " ");
        for (k = 0; k < np; k++) put_size(f, bin, map[m->conn[m->conn_ptr[e] + (size_t)k]] + 1, k + 1 < np ? " " : "\n");
      }
    }
  }
  if (bin) fputc('\n', f);
  fprintf(f, "$EndElements\n");
  for (a = 0; a <= HV__WNARR && nout; a++) {
    size_t pos = 0;
    fprintf(f, "$ElementData\n1\n\"%s\"\n1\n0\n3\n0\n1\n%zu\n", hv__warr_name[a], nout);
    for (e = 0; e < m->nelem; e++) {
      double v[HV__WNARR];
      if (keep && !keep[e]) continue;
      if (!msh_type(m, e, &np)) continue;
      pos++;
      hv__wvalues(res ? &res[e] : NULL, v);
      put_int(f, bin, usetag ? (int)m->tag[e] : (int)pos, " ");
      put_dbl(f, bin, a < HV__WNARR ? v[a] : (double)m->tag[e], "\n");
    }
    if (bin) fputc('\n', f);
    fprintf(f, "$EndElementData\n");
  }
  free(map); free(cnt);
  return hv__wclose(&w, 0, err, errlen);
}
