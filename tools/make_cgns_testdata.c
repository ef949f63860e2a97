/* Writes the CGNS test files of tests/data/cgns/ with the CGNS library
 * (Debian's libcgns-dev): the geometry of committed .msh files with their
 * nodes reordered to CGNS order (tools/cgns_order.h), so that every element
 * must get the same verdict from both files; small .msh + .cgns pairs for
 * the cubic types no committed .msh has; a MIXED section, two zones, a
 * structured zone and the types hovalid skips.  `make cgns-testdata` runs
 * it; `make_cgns_testdata --tables` prints src/io/cgns.c's permutations.
 *
 *   make_cgns_testdata OUTDIR BADDIR   (run from the top directory: reads tests/data/ .msh files)
 *
 * BADDIR gets ok-cgns.cgns, the small file tools/make_bad_cgns.py damages:
 * its numbers are chosen so that each array is a byte pattern found once;
 * and the hostile files only a library can write: links to another file
 * (HDF5 and ADF), an HDF5 dataset claiming 2^31 values in a small file
 * (chunked, no chunk written), a UserDefinedData_t node that is its own child
 * (an HDF5 hard link: the CGNS library recursed into it forever). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cgnslib.h>
#include <hdf5.h>
#include "hovalid.h"
#include "cgns_order.h"

static void die(const char *what) {
  fprintf(stderr, "make_cgns_testdata: %s: %s\n", what, cg_get_error());
  exit(1);
}
#define CK(x) do { if (x) die(#x); } while (0)

/* perm[k] = the Gmsh node at CGNS node k's position; -1 for types without a Gmsh lattice */
static int co_perm(int row, int *perm) {
  const int *t = co_types[row];
  co_pt pt[64];
  hv_elemtype et;
  int n, k, j, nn;
  if (t[1] < 0 || t[1] == CO_BAR) { /* NODE, bars: Gmsh and CGNS both go end, end, then along */
    int nnodes = 0;
    hv_gmsh_type_info(t[4], NULL, &nnodes, NULL);
    for (k = 0; k < nnodes; k++) perm[k] = k;
    return nnodes;
  }
  n = co_points(t[1], t[2], t[3], pt);
  if (hv_type_from_gmsh(t[4], &et)) return -1;
  nn = hv_type_nnodes(&et);
  if (nn != n) { fprintf(stderr, "type %d: %d CGNS nodes, %d Gmsh nodes\n", t[0], n, nn); exit(1); }
  for (k = 0; k < n; k++) {
    perm[k] = -1;
    for (j = 0; j < nn; j++) {
      int a[3];
      hv_type_node_lattice(&et, j, a);
      if (a[0] == pt[k].x[0] && a[1] == pt[k].x[1] && a[2] == pt[k].x[2]) { perm[k] = j; break; }
    }
    if (perm[k] < 0) { fprintf(stderr, "type %d: CGNS node %d has no Gmsh node\n", t[0], k); exit(1); }
  }
  return n;
}

static int row_of_gmsh(int g) {
  for (int r = 0; r < CO_NTYPES; r++) if (co_types[r][4] == g) return r;
  return -1;
}

static void print_tables(void) {
  for (int r = 0; r < CO_NTYPES; r++) {
    int perm[64], n = co_perm(r, perm), k;
    printf("  {%2d, %3d, %2d, {", co_types[r][0], co_types[r][4], n);
    for (k = 0; k < n; k++) printf("%s%d", k ? ", " : "", perm[k]);
    printf("}},\n");
  }
}

/* A written zone: the mesh's nodes, then its elements one section per
 * Gmsh type (in order of first appearance), in CGNS order.  Elements of a
 * type with no CGNS twin here are left out. */
static void write_zone(int fn, int B, const char *name, const hv_mesh *m, int phys) {
  cgsize_t size[3] = {(cgsize_t)m->nnodes, 0, 0};
  int Z, C, S, g, done[256] = {0};
  size_t e, i, k;
  double *x = malloc(sizeof(double) * (m->nnodes ? m->nnodes : 1));
  for (e = 0; e < m->nelem; e++) {
    int dim = 0;
    hv_gmsh_type_info(m->gmsh_type[e], &dim, NULL, NULL);
    if (dim == m->dim) size[1]++;
  }
  CK(cg_zone_write(fn, B, name, size, CGNS_ENUMV(Unstructured), &Z));
  static const char *cn[3] = {"CoordinateX", "CoordinateY", "CoordinateZ"};
  for (int d = 0; d < phys; d++) {
    for (i = 0; i < m->nnodes; i++) x[i] = m->xyz[3 * i + d];
    CK(cg_coord_write(fn, B, Z, CGNS_ENUMV(RealDouble), cn[d], x, &C));
  }
  free(x);
  cgsize_t next = 1;
  /* the elements of the mesh's dimension first (their CGNS numbers are then 1..ncell) */
  for (int pass = 0; pass < 2; pass++)
    for (e = 0; e < m->nelem; e++) {
      int dim = 0, r, perm[64], n;
      g = m->gmsh_type[e];
      hv_gmsh_type_info(g, &dim, NULL, NULL);
      if ((pass == 0) != (dim == m->dim) || g < 0 || g >= 256 || done[g]) continue;
      done[g] = 1;
      if ((r = row_of_gmsh(g)) < 0) continue;
      n = co_perm(r, perm);
      size_t cnt = 0;
      for (i = e; i < m->nelem; i++) if (m->gmsh_type[i] == g) cnt++;
      cgsize_t *conn = malloc(sizeof(cgsize_t) * cnt * (size_t)n), *c = conn;
      for (i = e; i < m->nelem; i++) {
        if (m->gmsh_type[i] != g) continue;
        for (k = 0; k < (size_t)n; k++) *c++ = (cgsize_t)m->conn[m->conn_ptr[i] + (size_t)perm[k]] + 1;
      }
      char sn[40];
      snprintf(sn, sizeof sn, "%s", cg_ElementTypeName((CGNS_ENUMT(ElementType_t))co_types[r][0]));
      CK(cg_section_write(fn, B, Z, sn, (CGNS_ENUMT(ElementType_t))co_types[r][0], next, next + (cgsize_t)cnt - 1,
                          0, conn, &S));
      next += (cgsize_t)cnt;
      free(conn);
    }
}

static void read_msh(const char *path, hv_mesh *m) {
  char err[512];
  if (hv_read_msh(path, m, err, sizeof err)) { fprintf(stderr, "%s\n", err); exit(1); }
}

static int open_out(const char *dir, const char *name, int cell, int phys, int *B) {
  char p[1024];
  int fn;
  snprintf(p, sizeof p, "%s/%s", dir, name);
  remove(p);
  CK(cg_open(p, CG_MODE_WRITE, &fn));
  CK(cg_base_write(fn, "Base", cell, phys, B));
  return fn;
}

/* A .msh file (MSH 2.2 ASCII) of nel elements of Gmsh type g whose nodes
 * are the type's lattice mapped to a box and moved by a pseudo-random
 * perturbation of size amp[e] (element e has its own nodes). */
static unsigned long rng = 12345;
static double urand(void) { rng = rng * 6364136223846793005ul + 1442695040888963407ul; return (double)(rng >> 11) / 9007199254740992.0 - 0.5; }
static void write_lattice_msh(const char *path, int g, int nel, const double *amp) {
  hv_elemtype t;
  int n, e, i, dim;
  FILE *f = fopen(path, "w");
  if (!f || hv_type_from_gmsh(g, &t)) { fprintf(stderr, "cannot write %s\n", path); exit(1); }
  n = hv_type_nnodes(&t);
  dim = hv_shape_dim(t.shape);
  fprintf(f, "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n%d\n", n * nel);
  for (e = 0; e < nel; e++)
    for (i = 0; i < n; i++) {
      int a[3];
      double x[3];
      hv_type_node_lattice(&t, i, a);
      for (int d = 0; d < 3; d++)
        x[d] = d < dim ? (double)a[d] / t.order + (d == 0 ? 2.0 * e : 0) + amp[e] * urand() : 0;
      fprintf(f, "%d %.17g %.17g %.17g\n", e * n + i + 1, x[0], x[1], x[2]);
    }
  fprintf(f, "$EndNodes\n$Elements\n%d\n", nel);
  for (e = 0; e < nel; e++) {
    fprintf(f, "%d %d 2 1 1", e + 1, g);
    for (i = 0; i < n; i++) fprintf(f, " %d", e * n + i + 1);
    fprintf(f, "\n");
  }
  fprintf(f, "$EndElements\n");
  fclose(f);
}

int main(int argc, char **argv) {
  if (argc == 2 && !strcmp(argv[1], "--tables")) { print_tables(); return 0; }
  if (argc != 3) { fprintf(stderr, "usage: make_cgns_testdata OUTDIR BADDIR | --tables\n"); return 2; }
  const char *dir = argv[1];
  char p[1024];
  int fn, B, Z, S, C;
  hv_mesh m;
  CK(cg_set_file_type(CG_FILE_HDF5));

  /* the perturbed meshes, each in its own file */
  static const struct { const char *msh, *cgns; int phys; } conv[] = {
    {"tests/data/box-tet10-perturbed.msh", "box-tet10.cgns", 3},
    {"tests/data/cube-hex27-perturbed.msh", "cube-hex27.cgns", 3},
    {"tests/data/slab-prism18-perturbed.msh", "slab-prism18.cgns", 3},
    {"tests/data/square-quad9-perturbed.msh", "square-quad9.cgns", 2}, /* 2 coordinates: x, y */
    {"tests/data/disk-tri10-perturbed.msh", "disk-tri10.cgns", 3},
    {"tests/data/families-3d.msh", "families-3d.cgns", 3},         /* pyr5, pyr14, hex20, prism15; pyr13 skipped */
    {"tests/data/quad8.msh", "quad8.cgns", 3},
  };
  for (size_t k = 0; k < sizeof conv / sizeof conv[0]; k++) {
    read_msh(conv[k].msh, &m);
    fn = open_out(dir, conv[k].cgns, m.dim, conv[k].phys, &B);
    write_zone(fn, B, "Zone", &m, conv[k].phys);
    CK(cg_close(fn));
    hv_mesh_free(&m);
  }

  /* the cube again as an ADF file (CGNS's older storage) */
  CK(cg_set_file_type(CG_FILE_ADF));
  read_msh("tests/data/cube-hex27-perturbed.msh", &m);
  fn = open_out(dir, "cube-hex27-adf.cgns", 3, 3, &B);
  write_zone(fn, B, "Zone", &m, 3);
  CK(cg_close(fn));
  hv_mesh_free(&m);
  CK(cg_set_file_type(CG_FILE_HDF5));

  /* cubic types: a valid (small perturbation) and an invalid (large) element each */
  static const struct { int g; const char *name; double amp[2]; } cub[] = {
    {92, "hex64", {0.05, 0.9}}, {29, "tet20", {0.03, 0.6}}, {36, "quad16", {0.05, 0.9}}, {21, "tri10", {0.03, 0.6}},
  };
  for (size_t k = 0; k < sizeof cub / sizeof cub[0]; k++) {
    char q[1024];
    snprintf(q, sizeof q, "%s/%s.msh", dir, cub[k].name);
    write_lattice_msh(q, cub[k].g, 2, cub[k].amp);
    read_msh(q, &m);
    snprintf(q, sizeof q, "%s.cgns", cub[k].name);
    fn = open_out(dir, q, m.dim, 3, &B);
    write_zone(fn, B, "Zone", &m, 3);
    CK(cg_close(fn));
    hv_mesh_free(&m);
  }

  /* two zones in one base: the hex27 cube and the prism18 slab, numbers from 1 in each */
  read_msh("tests/data/cube-hex27-perturbed.msh", &m);
  fn = open_out(dir, "two-zones.cgns", 3, 3, &B);
  write_zone(fn, B, "Cube", &m, 3);
  hv_mesh_free(&m);
  read_msh("tests/data/slab-prism18-perturbed.msh", &m);
  write_zone(fn, B, "Slab", &m, 3);
  hv_mesh_free(&m);
  CK(cg_close(fn));

  /* a structured zone (skipped) before an unstructured one */
  read_msh("tests/data/cube-hex27-perturbed.msh", &m);
  fn = open_out(dir, "structured.cgns", 3, 3, &B);
  {
    cgsize_t sz[9] = {3, 3, 3, 2, 2, 2, 0, 0, 0};
    double x[27], y[27], z[27];
    for (int i = 0; i < 27; i++) { x[i] = i % 3; y[i] = (i / 3) % 3; z[i] = i / 9; }
    CK(cg_zone_write(fn, B, "Block", sz, CGNS_ENUMV(Structured), &Z));
    CK(cg_coord_write(fn, B, Z, CGNS_ENUMV(RealDouble), "CoordinateX", x, &C));
    CK(cg_coord_write(fn, B, Z, CGNS_ENUMV(RealDouble), "CoordinateY", y, &C));
    CK(cg_coord_write(fn, B, Z, CGNS_ENUMV(RealDouble), "CoordinateZ", z, &C));
  }
  write_zone(fn, B, "Cube", &m, 3);
  CK(cg_close(fn));
  hv_mesh_free(&m);

  /* a MIXED section (the box's tet10s with its boundary tri6s between them),
   * then sections of the types hovalid skips: TETRA_16, PYRA_13, TRI_9, NGON_n, NFACE_n */
  read_msh("tests/data/box-tet10-perturbed.msh", &m);
  fn = open_out(dir, "mixed.cgns", 3, 3, &B);
  {
    cgsize_t sz[3] = {(cgsize_t)m.nnodes, 0, 0};
    static const char *cn[3] = {"CoordinateX", "CoordinateY", "CoordinateZ"};
    double *x = malloc(sizeof(double) * m.nnodes);
    int ptet[64], ptri[64], ntet = co_perm(row_of_gmsh(11), ptet), ntri = co_perm(row_of_gmsh(9), ptri);
    size_t e, i, n = 0, nel = 0;
    for (e = 0; e < m.nelem; e++) if (m.gmsh_type[e] == 11) sz[1]++;
    CK(cg_zone_write(fn, B, "Box", sz, CGNS_ENUMV(Unstructured), &Z));
    for (int d = 0; d < 3; d++) {
      for (i = 0; i < m.nnodes; i++) x[i] = m.xyz[3 * i + d];
      CK(cg_coord_write(fn, B, Z, CGNS_ENUMV(RealDouble), cn[d], x, &C));
    }
    free(x);
    cgsize_t *conn = malloc(sizeof(cgsize_t) * m.nelem * 12), *off = malloc(sizeof(cgsize_t) * (m.nelem + 1));
    off[0] = 0;
    for (e = 0; e < m.nelem; e++) {
      int g = m.gmsh_type[e], *pp = g == 11 ? ptet : ptri, np = g == 11 ? ntet : ntri;
      if (g != 11 && g != 9) continue;
      conn[n++] = g == 11 ? CGNS_ENUMV(TETRA_10) : CGNS_ENUMV(TRI_6);
      for (int k = 0; k < np; k++) conn[n++] = (cgsize_t)m.conn[m.conn_ptr[e] + (size_t)pp[k]] + 1;
      off[++nel] = (cgsize_t)n;
    }
    CK(cg_poly_section_write(fn, B, Z, "Mixed", CGNS_ENUMV(MIXED), 1, (cgsize_t)nel, 0, conn, off, &S));
    cgsize_t start = (cgsize_t)nel + 1;
    /* node lists of the right lengths (these types are skipped, never certified) */
    for (i = 0; i < 2 * 16; i++) conn[i] = (cgsize_t)(i % m.nnodes) + 1;
    CK(cg_section_write(fn, B, Z, "Tet16", CGNS_ENUMV(TETRA_16), start, start + 1, 0, conn, &S)); start += 2;
    CK(cg_section_write(fn, B, Z, "Pyr13", CGNS_ENUMV(PYRA_13), start, start, 0, conn, &S)); start += 1;
    CK(cg_section_write(fn, B, Z, "Tri9", CGNS_ENUMV(TRI_9), start, start + 2, 0, conn, &S)); start += 3;
    cgsize_t ng[] = {1, 2, 3, 4, 5, 6, 7}, ngo[] = {0, 3, 7};
    CK(cg_poly_section_write(fn, B, Z, "Faces", CGNS_ENUMV(NGON_n), start, start + 1, 0, ng, ngo, &S));
    cgsize_t nf[] = {start, start + 1}, nfo[] = {0, 2};
    start += 2;
    CK(cg_poly_section_write(fn, B, Z, "Cells", CGNS_ENUMV(NFACE_n), start, start, 0, nf, nfo, &S));
    free(conn); free(off);
  }
  CK(cg_close(fn));
  hv_mesh_free(&m);
  /* the file the hostile ones are made from: 37 vertices (zone size 37, 3, 0),
   * TETRA_10 section 'Tets' with range 1001..1002, MIXED section 'Mix' with
   * one TETRA_4 (type code 10, then nodes 21, 22, 23, 37) at 1003; vertex 37 at x = 1.2345678901234567 */
  fn = open_out(argv[2], "ok-cgns.cgns", 3, 3, &B);
  {
    cgsize_t sz[3] = {37, 3, 0};
    double x[37], y[37], z[37];
    static const double cx[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int i = 0; i < 37; i++) { /* three straight unit tets, vertices 1-4 and their 6 midpoints, ... */
      int c = i % 10, t = i / 10;
      double px, py, pz;
      if (c < 4) { px = cx[c][0]; py = cx[c][1]; pz = cx[c][2]; }
      else {
        static const int ed[6][2] = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}};
        px = (cx[ed[c - 4][0]][0] + cx[ed[c - 4][1]][0]) / 2; py = (cx[ed[c - 4][0]][1] + cx[ed[c - 4][1]][1]) / 2;
        pz = (cx[ed[c - 4][0]][2] + cx[ed[c - 4][1]][2]) / 2;
      }
      x[i] = px + 2 * t; y[i] = py; z[i] = pz;
    }
    x[36] = 1.2345678901234567; /* vertex 37 (of the MIXED tet) carries the marked value */
    CK(cg_zone_write(fn, B, "Tiny", sz, CGNS_ENUMV(Unstructured), &Z));
    CK(cg_coord_write(fn, B, Z, CGNS_ENUMV(RealDouble), "CoordinateX", x, &C));
    CK(cg_coord_write(fn, B, Z, CGNS_ENUMV(RealDouble), "CoordinateY", y, &C));
    CK(cg_coord_write(fn, B, Z, CGNS_ENUMV(RealDouble), "CoordinateZ", z, &C));
    /* tets 1 and 2 (vertices 1-10, 11-20) in CGNS order (edge 2-4 before 3-4); the MIXED tet 21, 22, 23, 37 */
    cgsize_t tets[20];
    for (int e = 0; e < 2; e++)
      for (int k = 0; k < 10; k++) tets[10 * e + k] = 10 * e + (k == 8 ? 10 : k == 9 ? 9 : k + 1);
    CK(cg_section_write(fn, B, Z, "Tets", CGNS_ENUMV(TETRA_10), 1001, 1002, 0, tets, &S));
    cgsize_t mix[5] = {CGNS_ENUMV(TETRA_4), 21, 22, 23, 37}, moff[2] = {0, 5};
    CK(cg_poly_section_write(fn, B, Z, "Mix", CGNS_ENUMV(MIXED), 1003, 1003, 0, mix, moff, &S));
  }
  CK(cg_close(fn));

  /* links to another file (its name is a file hovalid's tests make a FIFO
   * of: the library would open it and wait forever) */
  for (int adf = 0; adf < 2; adf++) {
    cgsize_t sz[3] = {4, 1, 0};
    CK(cg_set_file_type(adf ? CG_FILE_ADF : CG_FILE_HDF5));
    fn = open_out(argv[2], adf ? "cgns-link-adf.cgns" : "cgns-link-hdf5.cgns", 3, 3, &B);
    CK(cg_zone_write(fn, B, "Zone", sz, CGNS_ENUMV(Unstructured), &Z));
    CK(cg_goto(fn, B, "Zone_t", Z, NULL));
    CK(cg_link_write("GridCoordinates", "cgns-link-target.cgns", "/Base/Zone/GridCoordinates"));
    CK(cg_close(fn));
  }
  CK(cg_set_file_type(CG_FILE_HDF5));
  /* HDF5 edits of ok-cgns.cgns's tree, where the CGNS library cannot go */
  for (int k = 0; k < 2; k++) {
    char q[1024], o[1024];
    const char *nm = k ? "cgns-hdf5-cycle.cgns" : "cgns-hdf5-huge.cgns";
    snprintf(q, sizeof q, "%s/ok-cgns.cgns", argv[2]);
    snprintf(o, sizeof o, "%s/%s", argv[2], nm);
    FILE *fi = fopen(q, "rb"), *fo = fopen(o, "wb");
    int ch;
    if (!fi || !fo) die(o);
    while ((ch = getc(fi)) != EOF) putc(ch, fo);
    fclose(fi); fclose(fo);
    if (k == 1) { /* a UserDefinedData_t node (the schema nests these) in zone 'Tiny' */
      CK(cg_open(o, CG_MODE_MODIFY, &fn));
      CK(cg_goto(fn, 1, "Zone_t", 1, NULL));
      CK(cg_user_data_write("Loop"));
      CK(cg_close(fn));
    }
    hid_t f = H5Fopen(o, H5F_ACC_RDWR, H5P_DEFAULT);
    if (f < 0) die(o);
    if (k == 0) { /* ElementRange of 'Tets': 2^31 int32 values, chunked, no chunk written */
      hsize_t dims = 2147483648ull, chunk = 1024;
      hid_t sp = H5Screate_simple(1, &dims, NULL), dc = H5Pcreate(H5P_DATASET_CREATE);
      if (H5Ldelete(f, "/Base/Tiny/Tets/ElementRange/ data", H5P_DEFAULT) < 0 || H5Pset_chunk(dc, 1, &chunk) < 0) die(o);
      hid_t d = H5Dcreate2(f, "/Base/Tiny/Tets/ElementRange/ data", H5T_NATIVE_INT, sp, H5P_DEFAULT, dc, H5P_DEFAULT);
      if (d < 0) die(o);
      H5Dclose(d); H5Pclose(dc); H5Sclose(sp);
    } else if (H5Lcreate_hard(f, "/Base/Tiny/Loop", f, "/Base/Tiny/Loop/Again", H5P_DEFAULT, H5P_DEFAULT) < 0) die(o);
    H5Fclose(f);
  }
  snprintf(p, sizeof p, "%s", dir);
  printf("make_cgns_testdata: wrote the CGNS files of %s\n", p);
  return 0;
}
