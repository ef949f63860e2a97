/* Writes the Exodus II test files of tests/data/exodus/ with the Exodus
 * library itself (libexodusii-dev): the perturbed meshes of tests/data/ (.msh),
 * node for node, in Exodus order, so that tests/test_io_exodus.c can certify
 * the same geometry read from both formats.
 *
 * The Exodus order is not taken from the reader's tables: each Exodus node is
 * written here as the set of vertices it is the centre of, as the Exodus II
 * manual (Schoof & Yarberry, SAND92-2137, "element types") lists them, and
 * found among the Gmsh element's nodes by its reference position
 * (hv_type_node_lattice).  make -s build/libhovalid.a, then
 *   cc -std=c11 -Iinclude tools/make_exodus_testdata.c build/libhovalid.a -lexoIIv2c -lgmp -lm -fopenmp
 *   ./a.out tests/data/exodus   (run from the repository's top) */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <exodusII.h>
#include "hovalid.h"

/* vertices (1-based, as in the manual) whose centre each Exodus node is */
typedef struct { const char *name; int gmsh, nn, nv; const char *nodes[27]; } exo_el;
static const exo_el ELS[] = {
  {"QUAD9", 10, 9, 4, {"1", "2", "3", "4", "12", "23", "34", "41", "1234"}},
  {"QUAD8", 16, 8, 4, {"1", "2", "3", "4", "12", "23", "34", "41"}},
  {"TETRA10", 11, 10, 4, {"1", "2", "3", "4", "12", "23", "31", "14", "24", "34"}},
  {"HEX27", 12, 27, 8, {"1", "2", "3", "4", "5", "6", "7", "8", "12", "23", "34", "41", "15", "26", "37", "48",
                        "56", "67", "78", "85", "12345678", "1234", "5678", "1485", "2376", "1265", "3487"}},
  {"HEX20", 17, 20, 8, {"1", "2", "3", "4", "5", "6", "7", "8", "12", "23", "34", "41", "15", "26", "37", "48",
                        "56", "67", "78", "85"}},
  {"WEDGE18", 13, 18, 6, {"1", "2", "3", "4", "5", "6", "12", "23", "31", "14", "25", "36", "45", "56", "64",
                          "1254", "2365", "3146"}},
  {"WEDGE15", 18, 15, 6, {"1", "2", "3", "4", "5", "6", "12", "23", "31", "14", "25", "36", "45", "56", "64"}},
  {"PYRAMID13", 19, 13, 5, {"1", "2", "3", "4", "5", "12", "23", "34", "41", "15", "25", "35", "45"}},
};

/* perm[k] = the Gmsh node of Exodus node k, by reference position */
static void exo_perm(const exo_el *x, int *perm) {
  hv_elemtype t;
  int k, i, c, vtx[8][3];
  hv_type_from_gmsh(x->gmsh, &t);
  for (i = 0; i < x->nv; i++) hv_type_node_lattice(&t, i, vtx[i]); /* vertices: the same in both */
  for (k = 0; k < x->nn; k++) {
    int sum[3] = {0, 0, 0}, n = (int)strlen(x->nodes[k]);
    const char *s;
    for (s = x->nodes[k]; *s; s++) for (c = 0; c < 3; c++) sum[c] += vtx[*s - '1'][c];
    perm[k] = -1;
    for (i = 0; i < x->nn; i++) {
      int a[3];
      hv_type_node_lattice(&t, i, a);
      /* centre = sum / n, node at a (same order: both lattices of t's order) */
      if (a[0] * n == sum[0] && a[1] * n == sum[1] && a[2] * n == sum[2]) perm[k] = i;
    }
    if (perm[k] < 0) { fprintf(stderr, "%s node %d: no Gmsh node there\n", x->name, k + 1); exit(1); }
  }
}

static const exo_el *find(const char *name) {
  size_t i;
  for (i = 0; i < sizeof ELS / sizeof ELS[0]; i++) if (!strcmp(ELS[i].name, name)) return &ELS[i];
  return NULL;
}

static void chk(int rc, const char *what) {
  if (rc < 0) { fprintf(stderr, "exodus: %s failed\n", what); exit(1); }
}

/* One block: the elements of m of Gmsh type src (the first x->nn nodes of
 * each, Gmsh order), in Exodus order. */
typedef struct { const char *topo; int npe; size_t n; int *conn; } blk_t;

static blk_t block_of(const hv_mesh *m, int src, const char *exname) {
  const exo_el *x = find(exname);
  blk_t b = {exname, x->nn, 0, NULL};
  int perm[27];
  size_t e, k;
  exo_perm(x, perm);
  b.conn = malloc(sizeof(int) * m->nelem * 27 + 1);
  for (e = 0; e < m->nelem; e++) {
    if (m->gmsh_type[e] != src) continue;
    for (k = 0; k < (size_t)x->nn; k++) b.conn[b.n * (size_t)x->nn + k] = (int)m->conn[m->conn_ptr[e] + (size_t)perm[k]] + 1;
    b.n++;
  }
  return b;
}

/* a block of any topology, nodes given (1-based) */
static blk_t raw_block(const char *topo, int npe, size_t n, int first) {
  blk_t b = {topo, npe, n, malloc(sizeof(int) * n * (size_t)npe + 1)};
  size_t i;
  for (i = 0; i < n * (size_t)npe; i++) b.conn[i] = first + (int)(i % 13);
  return b;
}

/* how the coordinates are written: 2 (x, y), 3 as they are, 'z' (z = 0.5
 * everywhere), 't' (the plane tilted: (x, 0.6 y, 0.8 y)) */
static void write_exo(const char *path, const hv_mesh *m, int mode, blk_t *b, int nb, const int *idmap) {
  int cpu = 8, io = 8, i, ndim = mode == 2 ? 2 : 3;
  size_t n = m->nnodes, k, ne = 0;
  double *x = malloc(8 * n + 8), *y = malloc(8 * n + 8), *z = malloc(8 * n + 8);
  for (k = 0; k < n; k++) {
    x[k] = m->xyz[3 * k]; y[k] = m->xyz[3 * k + 1]; z[k] = m->xyz[3 * k + 2];
    if (mode == 'z') z[k] = 0.5;
    if (mode == 't') { double yy = y[k]; y[k] = 0.6 * yy; z[k] = 0.8 * yy; }
  }
  for (i = 0; i < nb; i++) ne += b[i].n;
  int ex = ex_create(path, EX_CLOBBER, &cpu, &io);
  chk(ex, path);
  chk(ex_put_init(ex, "hovalid test mesh (tools/make_exodus_testdata.c)", ndim, (int64_t)n, (int64_t)ne, nb, 0, 0), "init");
  chk(ex_put_coord(ex, x, y, ndim == 3 ? z : NULL), "coord");
  for (i = 0; i < nb; i++) {
    chk(ex_put_elem_block(ex, 10 * (i + 1), b[i].topo, (int64_t)b[i].n, b[i].npe, 0), "block");
    if (b[i].n) chk(ex_put_elem_conn(ex, 10 * (i + 1), b[i].conn), "conn");
  }
  if (idmap) chk(ex_put_elem_num_map(ex, idmap), "map");
  chk(ex_close(ex), "close");
  free(x); free(y); free(z);
}

static void read_msh(const char *path, hv_mesh *m) {
  char err[256];
  if (hv_read_msh(path, m, err, sizeof err)) { fprintf(stderr, "%s\n", err); exit(1); }
}

int main(int argc, char **argv) {
  const char *dir = argc > 1 ? argv[1] : "tests/data/exodus";
  char p[512];
  hv_mesh tet, hex, pri, qua, pyr;
  blk_t b[6];
  int i;
  read_msh("tests/data/box-tet10-perturbed.msh", &tet);
  read_msh("tests/data/cube-hex27-perturbed.msh", &hex);
  read_msh("tests/data/slab-prism18-perturbed.msh", &pri);
  read_msh("tests/data/square-quad9-perturbed.msh", &qua);
  /* Gmsh 13-node pyramids (Bedrosian's element, as Exodus's PYRAMID13) made by
   * tools/make_vtk_pyr13_testdata.py */
  read_msh("tests/data/vtk/pyr13-vtk-as-gmsh19.msh", &pyr);
#define OUT(name) (snprintf(p, sizeof p, "%s/%s", dir, name), p)
  b[0] = block_of(&tet, 11, "TETRA10"); write_exo(OUT("box-tet10.e"), &tet, 3, b, 1, NULL); free(b[0].conn);
  b[0] = block_of(&hex, 12, "HEX27"); write_exo(OUT("cube-hex27.e"), &hex, 3, b, 1, NULL); free(b[0].conn);
  b[0] = block_of(&hex, 12, "HEX20"); write_exo(OUT("cube-hex20.e"), &hex, 3, b, 1, NULL); free(b[0].conn);
  b[0] = block_of(&pri, 13, "WEDGE18"); write_exo(OUT("slab-wedge18.e"), &pri, 3, b, 1, NULL); free(b[0].conn);
  b[0] = block_of(&pri, 13, "WEDGE15"); write_exo(OUT("slab-wedge15.e"), &pri, 3, b, 1, NULL); free(b[0].conn);
  b[0] = block_of(&qua, 10, "QUAD9"); write_exo(OUT("square-quad9.e"), &qua, 2, b, 1, NULL);
  write_exo(OUT("square-quad9-z.e"), &qua, 'z', b, 1, NULL);
  write_exo(OUT("square-quad9-tilted.e"), &qua, 't', b, 1, NULL); free(b[0].conn);
  b[0] = block_of(&qua, 10, "QUAD8"); write_exo(OUT("square-quad8.e"), &qua, 2, b, 1, NULL); free(b[0].conn);
  b[0] = block_of(&pyr, 19, "PYRAMID13"); write_exo(OUT("pyr13.e"), &pyr, 3, b, 1, NULL); free(b[0].conn);
  /* several blocks, an element number map: the hexes (HEX27, then HEX20 in
   * its own block), shells, beams, and elements hovalid does not certify */
  {
    blk_t *h = b;
    size_t ne, k;
    h[0] = block_of(&hex, 12, "HEX27");
    h[1] = raw_block("SHELL4", 4, 3, 1);
    h[2] = block_of(&hex, 12, "HEX20");
    h[3] = raw_block("BEAM2", 2, 2, 5);
    h[4] = raw_block("TETRA14", 14, 4, 1);
    h[5] = raw_block("PYRAMID13", 13, 1, 2);
    for (ne = 0, i = 0; i < 6; i++) ne += h[i].n;
    int *map = malloc(sizeof(int) * ne);
    for (k = 0; k < ne; k++) map[k] = 1000 + 7 * (int)k;
    write_exo(OUT("mixed-blocks.e"), &hex, 3, h, 6, map);
    free(map);
    for (i = 0; i < 6; i++) free(h[i].conn);
  }
  hv_mesh_free(&tet); hv_mesh_free(&hex); hv_mesh_free(&pri); hv_mesh_free(&qua); hv_mesh_free(&pyr);
  return 0;
}
