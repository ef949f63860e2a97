/* The CGNS reader (built with CGNS=1 only): its node permutations against
 * the SIDS construction (tools/cgns_order.h) and against positions read off
 * SU2's CGNS tables by hand; every element of a .msh file and of the same
 * geometry written in CGNS order by the CGNS library
 * (tools/make_cgns_testdata.c) gets the same result; MIXED sections, two
 * zones, a structured zone, skipped types, 2-coordinate zones, ADF files, standard
 * input, a NaN coordinate, HDF5 files that are not CGNS, every prefix of a
 * good file.  The hostile files are in tests/data/bad/cgns_errors.txt. */
#define _POSIX_C_SOURCE 200809L
#include "testutil.h"
#include <unistd.h>
#include <fcntl.h>
#include "../tools/cgns_order.h"

#define D "tests/data/"

static void read_ok(const char *path, hv_mesh *m) {
  char err[512];
  int rc = hv_read_cgns(path, m, err, sizeof err);
  if (rc) print_error("%s\n", err);
  assert_int_equal(rc, 0);
}

static void test_args(void **s) {
  hv_mesh m;
  char err[256];
  (void)s;
  assert_int_equal(hv_read_cgns(NULL, &m, err, sizeof err), HV_EINVAL);
  assert_int_equal(hv_read_cgns(D "cgns/hex64.cgns", NULL, err, sizeof err), HV_EINVAL);
  assert_int_equal(hv_read_cgns(D "bad/cgns-node-out.cgns", &m, NULL, 0), HV_EFORMAT);
  assert_int_equal(hv_read_cgns(D "no-such-file.cgns", &m, err, sizeof err), HV_EIO);
  assert_int_equal(hv_read_cgns(D "cube-hex27-perturbed.msh", &m, err, sizeof err), HV_EUNSUPPORTED);
  assert_non_null(strstr(err, "not a CGNS file"));
  assert_null(hv_cgns_skip_name(11));
  assert_null(hv_cgns_skip_name(-11));
  assert_string_equal(hv_cgns_skip_name(-(HV_CGNS_SKIP_BASE + 25)), "TRI_9");
  assert_string_equal(hv_cgns_skip_name(-(HV_CGNS_SKIP_BASE + HV_CGNS_STRUCTURED)), "structured zone");
}

/* found by fuzz_cgns: an HDF5 signature and "CGNSLibraryVersion" in 30 bytes,
 * not an HDF5 file; opened as ADF for the tree check, the ADF core asserted
 * (abort) in the fuzzer's process -- after other inputs: alone, in a fresh
 * process, it did not (the assert reads state an earlier failed open left),
 * so this test pins the answer, not the abort; the fix is that nothing but
 * an ADF file (cgio_check_file) is opened as ADF.  Now: an error. */
static void test_not_hdf5_not_adf(void **s) {
  static const unsigned char bytes[30] = {0x89, 'H', 'D', 'F', 'C', 'G', 'N', 'S', 'L', 'i', 'b', 'r', 'a', 'r', 'y',
                                          'V', 'e', 'r', 's', 'i', 'o', 'n', 0xe2, 0xff, 0x34, 0xdb, 0xff, 0xff, 0xff, 0};
  char path[] = "/tmp/hv-test-cgns-XXXXXX", err[512];
  hv_mesh m;
  int fd = mkstemp(path);
  (void)s;
  assert_true(fd >= 0);
  assert_int_equal(write(fd, bytes, sizeof bytes), (int)sizeof bytes);
  close(fd);
  assert_int_equal(hv_read_cgns(path, &m, err, sizeof err), HV_EFORMAT);
  assert_non_null(strstr(err, "not a readable CGNS file"));
  unlink(path);
}

/* the Gmsh node of CGNS node k of a mapped type, and its lattice point */
static void lattice_of(int cgns, int k, int a[3]) {
  int g = 0, n;
  const unsigned char *perm;
  hv_elemtype t;
  n = hv__cgns_map(cgns, &g, &perm);
  assert_true(k < n);
  assert_int_equal(hv_type_from_gmsh(g, &t), 0);
  assert_int_equal(hv_type_node_lattice(&t, perm[k], a), 0);
}

static void test_tables(void **s) {
  int r, k;
  (void)s;
  /* every table against the SIDS construction */
  for (r = 0; r < CO_NTYPES; r++) {
    const int *t = co_types[r];
    co_pt pt[64];
    int g = 0, n, nn;
    const unsigned char *perm;
    hv_elemtype et;
    n = hv__cgns_map(t[0], &g, &perm);
    assert_int_equal(g, t[4]);
    if (t[1] < 0 || t[1] == CO_BAR) { /* points and bars: the identity */
      for (k = 0; k < n; k++) assert_int_equal(perm[k], k);
      continue;
    }
    nn = co_points(t[1], t[2], t[3], pt);
    assert_int_equal(nn, n);
    assert_int_equal(hv_type_from_gmsh(g, &et), 0);
    assert_int_equal(hv_type_nnodes(&et), n);
    int seen[64] = {0};
    for (k = 0; k < n; k++) {
      int a[3];
      assert_int_equal(hv_type_node_lattice(&et, perm[k], a), 0);
      assert_int_equal(a[0], pt[k].x[0]); assert_int_equal(a[1], pt[k].x[1]); assert_int_equal(a[2], pt[k].x[2]);
      assert_int_equal(seen[perm[k]]++, 0); /* a permutation */
    }
  }
  /* positions read off SU2's CGNS tables (Common/src/fem/fem_cgns_elements.cpp,
   * lexicographic node -> CGNS node), independent of the construction */
  static const struct { int type, node, a[3]; } su2[] = {
    {39, 32, {1, 1, 0}}, {39, 33, {2, 1, 0}}, {39, 34, {2, 2, 0}}, {39, 35, {1, 2, 0}}, /* HEXA_64 F1 */
    {39, 48, {0, 2, 1}}, {39, 49, {0, 1, 1}}, {39, 50, {0, 1, 2}}, {39, 51, {0, 2, 2}}, /* HEXA_64 F5 */
    {39, 56, {1, 1, 1}}, {39, 58, {2, 2, 1}}, {39, 63, {1, 2, 2}}, {39, 16, {0, 0, 1}}, /* volume, edges E5, */
    {39, 15, {0, 1, 0}}, {39, 14, {0, 2, 0}}, {39, 28, {2, 3, 3}},                     /* E4 (N4 -> N1), E11 */
    {19, 20, {1, 1, 0}}, {19, 21, {1, 0, 1}}, {19, 24, {0, 1, 1}}, {19, 25, {1, 1, 2}}, {19, 26, {1, 1, 1}},
    {19, 11, {0, 1, 0}}, {19, 12, {0, 0, 1}},
    {30, 16, {1, 1, 0}}, {30, 17, {1, 0, 1}}, {30, 18, {1, 1, 1}}, {30, 19, {0, 1, 1}}, {30, 9, {0, 1, 0}},
    {30, 10, {0, 0, 1}}, {30, 11, {0, 0, 2}}, {30, 14, {0, 2, 1}}, {30, 15, {0, 1, 2}},
    {11, 8, {1, 0, 1}}, {11, 9, {0, 1, 1}},
    {16, 15, {1, 0, 1}}, {16, 16, {1, 1, 1}}, {16, 17, {0, 1, 1}}, {16, 8, {0, 1, 0}},
    {13, 13, {1, 1, 0}}, {13, 9, {0, 0, 1}}, {13, 11, {1, 1, 1}},
    {28, 12, {1, 1, 0}}, {28, 13, {2, 1, 0}}, {28, 14, {2, 2, 0}}, {28, 15, {1, 2, 0}}, {28, 11, {0, 1, 0}},
    {26, 9, {1, 1, 0}}, {26, 8, {0, 1, 0}},
  };
  for (k = 0; k < (int)(sizeof su2 / sizeof su2[0]); k++) {
    int a[3];
    lattice_of(su2[k].type, su2[k].node, a);
    if (a[0] != su2[k].a[0] || a[1] != su2[k].a[1] || a[2] != su2[k].a[2])
      fail_msg("CGNS type %d node %d at (%d,%d,%d), SU2 says (%d,%d,%d)", su2[k].type, su2[k].node, a[0], a[1],
               a[2], su2[k].a[0], su2[k].a[1], su2[k].a[2]);
  }
  /* the types without a Gmsh twin */
  static const int none[] = {21, 25, 27, 29, 31, 33, 35, 36, 37, 38, 56, 20, 22, 23};
  for (k = 0; k < (int)(sizeof none / sizeof none[0]); k++) {
    int g = 0;
    const unsigned char *perm;
    assert_int_equal(hv__cgns_map(none[k], &g, &perm), 0);
  }
}

static hv_result *certify(const hv_mesh *m) {
  hv_context *ctx;
  hv_result *res = calloc(m->nelem ? m->nelem : 1, sizeof *res);
  assert_int_equal(hv_context_new(&ctx), 0);
  assert_int_equal(hv_certify_mesh(ctx, m, NULL, 0, res), 0);
  hv_context_free(ctx);
  return res;
}

/* every element of type g in a (in order) and in b: the same result, bit for bit */
static int same_results(const hv_mesh *a, const hv_result *ra, const hv_mesh *b, const hv_result *rb, size_t b0,
                        size_t b1) {
  int checked = 0, g;
  for (g = 1; g < 200; g++) {
    size_t i = 0, j = b0;
    int dim = 0;
    if (hv_gmsh_type_info(g, &dim, NULL, NULL) || dim != a->dim) continue;
    while (1) {
      while (i < a->nelem && a->gmsh_type[i] != g) i++;
      while (j < b1 && b->gmsh_type[j] != g) j++;
      if (i == a->nelem || j == b1) break;
      assert_int_equal(ra[i].verdict, rb[j].verdict);
      assert_int_equal(ra[i].status, rb[j].status);
      assert_true(ra[i].jmin_lower == rb[j].jmin_lower || (ra[i].jmin_lower != ra[i].jmin_lower));
      assert_true(ra[i].jmin_upper == rb[j].jmin_upper || (ra[i].jmin_upper != ra[i].jmin_upper));
      checked++;
      i++; j++;
    }
    if (j < b1) { /* the CGNS file has no more of them than the .msh file */
      while (j < b1 && b->gmsh_type[j] != g) j++;
      assert_int_equal(j, b1);
    }
  }
  return checked;
}

static void test_same_as_msh(void **s) {
  static const struct { const char *msh, *cgns; int n; } pairs[] = {
    {D "box-tet10-perturbed.msh", D "cgns/box-tet10.cgns", 184},
    {D "cube-hex27-perturbed.msh", D "cgns/cube-hex27.cgns", 8},
    {D "cube-hex27-perturbed.msh", D "cgns/cube-hex27-adf.cgns", 8},
    {D "slab-prism18-perturbed.msh", D "cgns/slab-prism18.cgns", 28},
    {D "square-quad9-perturbed.msh", D "cgns/square-quad9.cgns", 21},
    {D "disk-tri10-perturbed.msh", D "cgns/disk-tri10.cgns", 64},
    {D "families-3d.msh", D "cgns/families-3d.cgns", 40}, /* all but its pyr13s and pyr30s */
    {D "quad8.msh", D "cgns/quad8.cgns", 12},
    {D "cgns/hex64.msh", D "cgns/hex64.cgns", 2},
    {D "cgns/tet20.msh", D "cgns/tet20.cgns", 2},
    {D "cgns/quad16.msh", D "cgns/quad16.cgns", 2},
    {D "cgns/tri10.msh", D "cgns/tri10.cgns", 2},
    {D "box-tet10-perturbed.msh", D "cgns/mixed.cgns", 184},
    {D "cube-hex27-perturbed.msh", D "cgns/structured.cgns", 8},
  };
  size_t k;
  (void)s;
  for (k = 0; k < sizeof pairs / sizeof pairs[0]; k++) {
    hv_mesh a, b;
    char err[512];
    assert_int_equal(hv_read_msh(pairs[k].msh, &a, err, sizeof err), 0);
    read_ok(pairs[k].cgns, &b);
    assert_int_equal(a.dim, b.dim);
    assert_int_equal(a.planar, b.planar);
    hv_result *ra = certify(&a), *rb = certify(&b);
    int n = same_results(&a, ra, &b, rb, 0, b.nelem);
    if (n != pairs[k].n) fail_msg("%s: %d elements compared, %d expected", pairs[k].cgns, n, pairs[k].n);
    free(ra); free(rb);
    hv_mesh_free(&a); hv_mesh_free(&b);
  }
}

/* two zones: every element of each, CGNS numbers from 1 in each zone, nodes of the second after the first's */
static void test_two_zones(void **s) {
  hv_mesh a, b, z;
  char err[512];
  size_t i, cut = 0;
  (void)s;
  assert_int_equal(hv_read_msh(D "cube-hex27-perturbed.msh", &a, err, sizeof err), 0);
  assert_int_equal(hv_read_msh(D "slab-prism18-perturbed.msh", &b, err, sizeof err), 0);
  read_ok(D "cgns/two-zones.cgns", &z);
  assert_int_equal(z.nnodes, a.nnodes + b.nnodes);
  assert_int_equal(z.nelem, a.nelem + b.nelem);
  for (i = 1; i < z.nelem; i++) if (z.tag[i] == 1 && z.gmsh_type[i] == 13) { cut = i; break; }
  assert_int_equal(cut, a.nelem); /* the slab's prisms come first in its zone: number 1 */
  assert_int_equal(z.tag[0], 1);
  for (i = z.conn_ptr[cut]; i < z.conn_ptr[z.nelem]; i++) assert_true(z.conn[i] >= a.nnodes);
  hv_result *ra = certify(&a), *rb = certify(&b), *rz = certify(&z);
  assert_int_equal(same_results(&a, ra, &z, rz, 0, cut), 8);
  assert_int_equal(same_results(&b, rb, &z, rz, cut, z.nelem), 28);
  free(ra); free(rb); free(rz);
  hv_mesh_free(&a); hv_mesh_free(&b); hv_mesh_free(&z);
}

static size_t count_name(const hv_mesh *m, const char *name) {
  size_t i, n = 0;
  for (i = 0; i < m->nelem; i++) {
    const char *nm = hv_cgns_skip_name(m->gmsh_type[i]);
    if (nm && !strcmp(nm, name)) n++;
  }
  return n;
}

static void test_skipped(void **s) {
  hv_mesh m;
  size_t i;
  (void)s;
  read_ok(D "cgns/mixed.cgns", &m);
  assert_int_equal(count_name(&m, "TETRA_16"), 2);
  assert_int_equal(count_name(&m, "PYRA_13"), 1);
  assert_int_equal(count_name(&m, "TRI_9"), 3);
  assert_int_equal(count_name(&m, "NGON_n"), 2);
  assert_int_equal(count_name(&m, "NFACE_n"), 1);
  for (i = 0; i < m.nelem; i++) { /* every skipped type is skipped; MIXED numbers run 1, 2, ... */
    if (hv_cgns_skip_name(m.gmsh_type[i])) assert_int_equal(hv_mesh_skip_reason(&m, i), HV_SKIP_UNSUPPORTED);
    if (i < 340 && !hv_cgns_skip_name(m.gmsh_type[i])) assert_int_equal(m.tag[i], (int64_t)i + 1);
  }
  hv_mesh_free(&m);
  read_ok(D "cgns/structured.cgns", &m);
  assert_int_equal(count_name(&m, "structured zone"), 1);
  assert_int_equal(m.conn_ptr[1], 0); /* the zone's element has no nodes */
  hv_mesh_free(&m);
}

/* 2D: x, y only (z = 0) and a planar tri10 disk are planar 2D meshes */
static void test_2d(void **s) {
  hv_mesh m;
  size_t i;
  (void)s;
  read_ok(D "cgns/square-quad9.cgns", &m);
  assert_int_equal(m.dim, 2);
  assert_int_equal(m.planar, 1);
  for (i = 0; i < m.nnodes; i++) assert_true(m.xyz[3 * i + 2] == 0);
  hv_mesh_free(&m);
  read_ok(D "cgns/disk-tri10.cgns", &m);
  assert_int_equal(m.dim, 2);
  assert_int_equal(m.planar, 1);
  hv_mesh_free(&m);
}

/* hv_read_mesh dispatches; standard input through a temporary file */
static void test_read_mesh_and_stdin(void **s) {
  hv_mesh a, b;
  hv_nurbs_mesh nm;
  int fmt, fd, saved;
  char err[512];
  (void)s;
  assert_int_equal(hv_read_mesh(D "cgns/hex64.cgns", &a, &nm, &fmt, err, sizeof err), 0);
  assert_int_equal(fmt, HV_FMT_HDF5);
  assert_int_equal(a.nelem, 2);
  saved = dup(0);
  fd = open(D "cgns/hex64.cgns", 0);
  assert_true(fd >= 0 && saved >= 0);
  dup2(fd, 0); close(fd);
  int rc = hv_read_cgns("-", &b, err, sizeof err);
  dup2(saved, 0); close(saved);
  assert_int_equal(rc, 0);
  assert_int_equal(a.nnodes, b.nnodes);
  assert_true(!memcmp(a.xyz, b.xyz, sizeof(double) * 3 * a.nnodes));
  assert_true(!memcmp(a.conn, b.conn, sizeof(size_t) * a.conn_ptr[a.nelem]));
  hv_mesh_free(&a); hv_mesh_free(&b);
  hv_nurbs_mesh_free(&nm);
}

/* a NaN coordinate is data: its element is undecided (non-finite input) */
static void test_nan(void **s) {
  hv_mesh m;
  (void)s;
  read_ok(D "bad/ok-cgns-nan.cgns", &m);
  assert_int_equal(m.nelem, 3);
  hv_result *r = certify(&m);
  assert_int_equal(r[2].verdict, HV_UNDECIDED);
  assert_int_equal(r[2].status, HV_ST_NONFINITE);
  free(r);
  hv_mesh_free(&m);
}

/* every prefix of a good file (and an HDF5 file that is not CGNS) is read or
 * refused with "file: message", never anything else */
static void test_prefixes(void **s) {
  (void)s;
  check_prefixes(D "bad/ok-cgns.cgns", 997);
}

int main(void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(test_args),
    cmocka_unit_test(test_tables),
    cmocka_unit_test(test_same_as_msh),
    cmocka_unit_test(test_two_zones),
    cmocka_unit_test(test_skipped),
    cmocka_unit_test(test_2d),
    cmocka_unit_test(test_read_mesh_and_stdin),
    cmocka_unit_test(test_nan),
    cmocka_unit_test(test_prefixes),
    cmocka_unit_test(test_not_hdf5_not_adf),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
