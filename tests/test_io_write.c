/* The mesh writers: every VTK cell hovalid writes, read back by hovalid's
 * own readers, gives the element it was (type, basis, nodes in Gmsh order,
 * weights); .msh (ASCII, binary) the same; subsets, bad arguments and
 * unwritable paths. */
#define _POSIX_C_SOURCE 200809L
#include "testutil.h"
#include <unistd.h>
#include <dirent.h>

static char dir[64];

static int setup(void **s) {
  (void)s;
  snprintf(dir, sizeof dir, "/tmp/hv-write-XXXXXX");
  return mkdtemp(dir) ? 0 : -1;
}
static int teardown(void **s) {
  DIR *d = opendir(dir);
  struct dirent *e;
  char p[512];
  (void)s;
  while (d && (e = readdir(d)))
    if (e->d_name[0] != '.') { snprintf(p, sizeof p, "%s/%s", dir, e->d_name); unlink(p); }
  if (d) closedir(d);
  rmdir(dir);
  return 0;
}

/* a mesh of one element of Gmsh type g with nn distinct nodes (node i at
 * (i, i^2 mod 7, 3i mod 11) + 0.5), basis b, weights when rational */
static void one_element(hv_mesh *m, int g, int nn, int b, int rational) {
  int i;
  memset(m, 0, sizeof *m);
  hv_gmsh_type_info(g, &m->dim, NULL, NULL);
  m->nnodes = (size_t)nn; m->nelem = 1;
  m->xyz = malloc(sizeof(double) * 3 * (size_t)nn);
  m->gmsh_type = malloc(sizeof(int)); m->gmsh_type[0] = g;
  m->tag = malloc(sizeof(int64_t)); m->tag[0] = 7;
  m->conn_ptr = malloc(2 * sizeof(size_t)); m->conn_ptr[0] = 0; m->conn_ptr[1] = (size_t)nn;
  m->conn = malloc(sizeof(size_t) * (size_t)nn);
  for (i = 0; i < nn; i++) {
    m->conn[i] = (size_t)(nn - 1 - i); /* not the identity: the writer must follow conn */
    m->xyz[3 * i] = i + 0.5; m->xyz[3 * i + 1] = (i * i) % 7 + 0.5;
    m->xyz[3 * i + 2] = m->dim == 2 ? 0 : (3 * i) % 11 + 0.5;
  }
  if (b != HV_LAGRANGE) { m->basis = malloc(sizeof(int)); m->basis[0] = b; }
  if (rational) {
    m->weights = malloc(sizeof(double) * (size_t)nn);
    for (i = 0; i < nn; i++) m->weights[i] = 1 + 0.125 * i;
  }
}

/* element 0 of a and b: the same type and the same node points in order */
static void same_element(const hv_mesh *a, const hv_mesh *b, int nn) {
  int i, c;
  assert_int_equal(b->nelem, 1);
  assert_int_equal(b->gmsh_type[0], a->gmsh_type[0]);
  assert_int_equal((int)(b->conn_ptr[1] - b->conn_ptr[0]), nn);
  for (i = 0; i < nn; i++)
    for (c = 0; c < 3; c++)
      assert_true(a->xyz[3 * a->conn[i] + c] == b->xyz[3 * b->conn[i] + c]);
  if (a->weights) {
    assert_non_null(b->weights);
    for (i = 0; i < nn; i++) assert_true(a->weights[a->conn[i]] == b->weights[b->conn[i]]);
  }
}

/* every VTK cell of the table (Lagrange, Bezier with and without weights,
 * classic): written, read back as the same Gmsh element */
static void test_vtu_every_cell(void **s) {
  int i, k;
  char path[128], err[256];
  (void)s;
  snprintf(path, sizeof path, "%s/one.vtu", dir);
  for (i = 0; i < hv__vtk_ntypes; i++) {
    const hv__vtk_type *v = &hv__vtk_types[i];
    if (!v->npts) continue;
    for (k = 0; k < (v->basis == HV_BEZIER ? 2 : 1); k++) {
      hv_mesh m, r;
      hv_result res;
      memset(&res, 0, sizeof res);
      one_element(&m, v->gmsh, v->npts, v->basis, k);
      assert_int_equal(hv_write_vtu(path, &m, &res, NULL, err, sizeof err), 0);
      assert_int_equal(hv_read_vtk(path, &r, err, sizeof err), 0);
      same_element(&m, &r, v->npts);
      if (v->basis == HV_BEZIER) { assert_non_null(r.basis); assert_int_equal(r.basis[0], HV_BEZIER); }
      hv_mesh_free(&m); hv_mesh_free(&r);
    }
  }
}

/* .msh, ASCII and binary: every Gmsh type hovalid certifies, read back the same */
static void test_msh_every_type(void **s) {
  int g, bin;
  char path[128], err[256];
  (void)s;
  snprintf(path, sizeof path, "%s/one.msh", dir);
  for (g = 1; g < HV__NGMSH; g++) {
    hv_elemtype t;
    int nn;
    if (hv_type_from_gmsh(g, &t) || hv_gmsh_type_info(g, NULL, &nn, NULL)) continue;
    if (g >= HV_TYPE_VTK_PYR13) continue; /* hovalid's own, not Gmsh's: test_straight_fallbacks */
    for (bin = 0; bin < 2; bin++) {
      hv_mesh m, r;
      hv_result res;
      memset(&res, 0, sizeof res);
      one_element(&m, g, nn, HV_LAGRANGE, 0);
      assert_int_equal(hv_write_msh(path, &m, &res, NULL, bin, err, sizeof err), 0);
      assert_int_equal(hv_read_msh(path, &r, err, sizeof err), 0);
      same_element(&m, &r, nn);
      assert_int_equal(r.tag[0], 7);
      hv_mesh_free(&m); hv_mesh_free(&r);
    }
  }
}

/* what VTK or Gmsh has no cell for becomes the straight cell of its corners:
 * a curved pyramid in .vtu, a Bezier element in .msh */
static void test_straight_fallbacks(void **s) {
  char path[128], err[256];
  hv_mesh m, r;
  hv_result res;
  (void)s;
  memset(&res, 0, sizeof res);
  snprintf(path, sizeof path, "%s/pyr.vtu", dir);
  one_element(&m, 14, 14, HV_LAGRANGE, 0);
  assert_int_equal(hv_write_vtu(path, &m, &res, NULL, err, sizeof err), 0);
  assert_int_equal(hv_read_vtk(path, &r, err, sizeof err), 0);
  m.gmsh_type[0] = 7;
  same_element(&m, &r, 5);
  hv_mesh_free(&m); hv_mesh_free(&r);
  snprintf(path, sizeof path, "%s/bez.msh", dir);
  one_element(&m, 11, 10, HV_BEZIER, 0);
  assert_int_equal(hv_write_msh(path, &m, &res, NULL, 0, err, sizeof err), 0);
  assert_int_equal(hv_read_msh(path, &r, err, sizeof err), 0);
  m.gmsh_type[0] = 4;
  same_element(&m, &r, 4);
  hv_mesh_free(&m); hv_mesh_free(&r);
  /* VTK's 13-node pyramid: its own cell in .vtu (type 27, read back as itself),
   * the straight pyramid of its corners in .msh (Gmsh has no such element) */
  snprintf(path, sizeof path, "%s/pyr13vtk.vtu", dir);
  one_element(&m, HV_TYPE_VTK_PYR13, 13, HV_LAGRANGE, 0);
  assert_int_equal(hv_write_vtu(path, &m, &res, NULL, err, sizeof err), 0);
  assert_int_equal(hv_read_vtk(path, &r, err, sizeof err), 0);
  same_element(&m, &r, 13);
  hv_mesh_free(&r);
  snprintf(path, sizeof path, "%s/pyr13vtk.msh", dir);
  assert_int_equal(hv_write_msh(path, &m, &res, NULL, 0, err, sizeof err), 0);
  assert_int_equal(hv_read_msh(path, &r, err, sizeof err), 0);
  m.gmsh_type[0] = 7;
  same_element(&m, &r, 5);
  hv_mesh_free(&m); hv_mesh_free(&r);
  /* MFEM's 15-node pyramid (and its H1Pos ones, 202-203, the same code): no
   * VTK cell and no Gmsh element is it, the straight pyramid of its corners
   * in both */
  snprintf(path, sizeof path, "%s/pyr15mfem.vtu", dir);
  one_element(&m, HV_TYPE_MFEM_PYR15, 15, HV_LAGRANGE, 0);
  assert_int_equal(hv_write_vtu(path, &m, &res, NULL, err, sizeof err), 0);
  assert_int_equal(hv_read_vtk(path, &r, err, sizeof err), 0);
  hv_mesh_free(&r);
  snprintf(path, sizeof path, "%s/pyr15mfem.msh", dir);
  assert_int_equal(hv_write_msh(path, &m, &res, NULL, 0, err, sizeof err), 0);
  assert_int_equal(hv_read_msh(path, &r, err, sizeof err), 0);
  m.gmsh_type[0] = 7;
  same_element(&m, &r, 5);
  hv_mesh_free(&r);
  snprintf(path, sizeof path, "%s/pyr15mfem.vtu", dir);
  assert_int_equal(hv_read_vtk(path, &r, err, sizeof err), 0);
  same_element(&m, &r, 5);
  hv_mesh_free(&m); hv_mesh_free(&r);
}

/* keep: only the kept elements and their nodes */
static void test_subset(void **s) {
  char path[128], err[256];
  hv_mesh m, r;
  const unsigned char keep[] = {0, 1, 0, 1};
  hv_result res[4];
  int f;
  (void)s;
  memset(res, 0, sizeof res);
  assert_int_equal(hv_read_msh("tests/data/disk-tri10-perturbed.msh", &m, err, sizeof err), 0);
  assert_true(m.nelem >= 4);
  hv_mesh sub = m;
  sub.nelem = 4;
  for (f = 0; f < 2; f++) {
    snprintf(path, sizeof path, "%s/sub.%s", dir, f ? "msh" : "vtu");
    assert_int_equal(f ? hv_write_msh(path, &sub, res, keep, 1, err, sizeof err)
                       : hv_write_vtu(path, &sub, res, keep, err, sizeof err), 0);
    assert_int_equal(f ? hv_read_msh(path, &r, err, sizeof err) : hv_read_vtk(path, &r, err, sizeof err), 0);
    assert_int_equal(r.nelem, 2);
    {
      size_t want = 0, i, j, e;
      /* the distinct nodes of elements 1 and 3 */
      for (e = 1; e < 4; e += 2)
        for (i = m.conn_ptr[e]; i < m.conn_ptr[e + 1]; i++) {
          int dup = 0;
          for (j = m.conn_ptr[1]; j < i && !dup; j++)
            if ((j < m.conn_ptr[2] || j >= m.conn_ptr[3]) && m.conn[j] == m.conn[i]) dup = 1;
          want += !dup;
        }
      assert_int_equal(r.nnodes, want);
      for (e = 0; e < 2; e++)
        for (i = 0; i < m.conn_ptr[2 * e + 2] - m.conn_ptr[2 * e + 1]; i++) {
          int c;
          for (c = 0; c < 3; c++)
            assert_true(m.xyz[3 * m.conn[m.conn_ptr[2 * e + 1] + i] + c] == r.xyz[3 * r.conn[r.conn_ptr[e] + i] + c]);
        }
    }
    hv_mesh_free(&r);
  }
  hv_mesh_free(&m);
}

/* bad arguments and unwritable paths: an error, nothing left behind */
static void test_errors(void **s) {
  char path[128], err[256];
  hv_mesh m;
  hv_result res;
  DIR *d;
  struct dirent *e;
  int n = 0;
  (void)s;
  memset(&res, 0, sizeof res);
  teardown(NULL); setup(NULL);
  one_element(&m, 2, 3, HV_LAGRANGE, 0);
  assert_int_equal(hv_write_vtu(NULL, &m, &res, NULL, err, sizeof err), HV_EINVAL);
  assert_int_equal(hv_write_msh("x.msh", NULL, &res, NULL, 0, err, sizeof err), HV_EINVAL);
  m.conn[1] = 3; /* out of range */
  snprintf(path, sizeof path, "%s/bad.vtu", dir);
  assert_int_equal(hv_write_vtu(path, &m, &res, NULL, err, sizeof err), HV_EINVAL);
  assert_int_equal(hv_write_msh(path, &m, &res, NULL, 0, err, sizeof err), HV_EINVAL);
  m.conn[1] = 1;
  snprintf(path, sizeof path, "%s/no/such/dir.vtu", dir);
  assert_int_equal(hv_write_vtu(path, &m, &res, NULL, err, sizeof err), HV_EIO);
  assert_non_null(strstr(err, "cannot write"));
  assert_int_equal(hv_write_witnesses(path, 1, &m, &res, err, sizeof err), HV_EIO);
  if (!access("/dev/full", W_OK)) {
    assert_int_equal(hv_write_msh("/dev/full", &m, &res, NULL, 0, err, sizeof err), HV_EIO);
    assert_int_equal(hv_write_vtu("/dev/full", &m, &res, NULL, err, sizeof err), HV_EIO);
  }
  d = opendir(dir);
  while (d && (e = readdir(d))) n += e->d_name[0] != '.';
  if (d) closedir(d);
  assert_int_equal(n, 0); /* no temporary file left */
  hv_mesh_free(&m);
}

/* patches: argument checks, the corner mesh (hv_patches_mesh) at the spans'
 * corners as hv__patch_eval gives them, one .vtu cell per kept span */
int hv__patch_eval(const hv_patch *p, const double *uvw, double *xyz);
static void test_patches(void **s) {
  /* a quadratic x linear NURBS patch, 2 spans along u (knot 0.4) */
  static const double ku[] = {0, 0, 0, 0.4, 1, 1, 1}, kv[] = {0, 0, 1, 1};
  static const double xy[] = {0, 0, 0.3, -0.1, 0.7, 0.1, 1, 0, 0, 1, 0.3, 1.2, 0.7, 0.9, 1, 1};
  static const double w[] = {1, 0.8, 1.2, 1, 1, 0.9, 1.1, 1};
  hv_patch p, q[2];
  hv_mesh m;
  hv_result res[2];
  unsigned char keep[2] = {0, 1};
  char path[128], err[256], buf[4096];
  FILE *f;
  size_t e, n;
  int k;
  (void)s;
  memset(&p, 0, sizeof p);
  memset(res, 0, sizeof res);
  p.dim = 2; p.degree[0] = 2; p.degree[1] = 1; p.ncp[0] = 4; p.ncp[1] = 2;
  p.knots[0] = ku; p.knots[1] = kv; p.xyz = xy; p.weights = w;
  assert_int_equal(hv_patches_mesh(&p, 1, NULL), HV_EINVAL);
  assert_int_equal(hv_patches_mesh(&p, -1, &m), HV_EINVAL);
  assert_int_equal(hv_patches_mesh(NULL, 1, &m), HV_EINVAL);
  q[0] = p; q[1] = p; q[1].dim = 3; /* two dims */
  assert_int_equal(hv_patches_mesh(q, 2, &m), HV_EINVAL);
  assert_int_equal(hv_write_vtu_patches(NULL, &p, 1, res, NULL, NULL, err, sizeof err), HV_EINVAL);
  assert_int_equal(hv_write_vtu_patches("x.vtu", NULL, 1, res, NULL, NULL, err, sizeof err), HV_EINVAL);
  assert_int_equal(hv_patches_mesh(&p, 1, &m), 0);
  assert_int_equal(m.nelem, 2);
  assert_int_equal(m.nnodes, 6);
  for (e = 0; e < 2; e++) {
    static const double C[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    assert_int_equal(m.gmsh_type[e], 3);
    assert_int_equal(m.tag[e], (int64_t)e + 1);
    for (k = 0; k < 4; k++) {
      double uv[2] = {(e ? 0.4 : 0) + C[k][0] * (e ? 0.6 : 0.4), C[k][1]}, x[3];
      const double *y = m.xyz + 3 * m.conn[4 * e + (size_t)k];
      assert_int_equal(hv__patch_eval(&p, uv, x), 0);
      assert_true(fabs(x[0] - y[0]) < 1e-15 && fabs(x[1] - y[1]) < 1e-15 && y[2] == 0);
    }
  }
  assert_int_equal(m.conn[1], m.conn[4]); /* the corner the spans share */
  hv_mesh_free(&m);
  teardown(NULL); setup(NULL);
  snprintf(path, sizeof path, "%s/p.vtu", dir);
  assert_int_equal(hv_write_vtu_patches(path, &p, 1, res, keep, NULL, err, sizeof err), 0);
  assert_non_null(f = fopen(path, "r"));
  n = fread(buf, 1, sizeof buf - 1, f);
  buf[n] = 0;
  fclose(f);
  assert_non_null(strstr(buf, "version=\"2.2\""));
  assert_non_null(strstr(buf, "NumberOfPoints=\"6\" NumberOfCells=\"1\""));
  assert_non_null(strstr(buf, "RationalWeights"));
  assert_non_null(strstr(buf, "Name=\"HigherOrderDegrees\" NumberOfComponents=\"3\""));
  unlink(path);
}

int main(void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(test_vtu_every_cell),
    cmocka_unit_test(test_msh_every_type),
    cmocka_unit_test(test_straight_fallbacks),
    cmocka_unit_test(test_subset),
    cmocka_unit_test(test_errors),
    cmocka_unit_test(test_patches),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
