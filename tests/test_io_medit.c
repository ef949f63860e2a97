/* The Medit reader: every element of the perturbed .msh files and of the same
 * geometry written as Medit files of every version, ASCII and binary, both
 * byte orders (tools/make_medit_testdata.py, in libMeshb's layout) gets the
 * same nodes and the same result; the files' own ...Ordering keywords;
 * BezierBasis; element ids; kept-but-skipped keywords; hv_read_mesh and
 * standard input; every prefix of a good file is refused with "file...:".
 * The hostile files are in tests/data/bad/medit_errors.txt. */
#define _POSIX_C_SOURCE 200809L
#include "testutil.h"
#include <unistd.h>

#define D "tests/data/"

static void read_ok(const char *path, hv_mesh *m) {
  char err[512];
  int rc = hv_read_medit(path, m, err, sizeof err);
  if (rc) print_error("%s\n", err);
  assert_int_equal(rc, 0);
}

static hv_result *certify(const hv_mesh *m) {
  hv_context *ctx;
  hv_result *res = calloc(m->nelem ? m->nelem : 1, sizeof *res);
  assert_int_equal(hv_context_new(&ctx), 0);
  assert_int_equal(hv_certify_mesh(ctx, m, NULL, 0, res), 0);
  hv_context_free(ctx);
  return res;
}

/* every element of a (a .msh file, points aside; only those of Gmsh type
 * only when only > 0) and of b in turn: the same type, the same node
 * coordinates in the same order, the same result bit for bit; returns the
 * number of certified ones */
static int same_elements(const hv_mesh *a, const hv_result *ra, const hv_mesh *b, const hv_result *rb, int only) {
  int checked = 0, g, order[64], no = 0, k;
  size_t i, j, c;
  for (i = 0; i < a->nelem; i++) { /* the generator writes the types in order of first appearance */
    g = a->gmsh_type[i];
    if (g == 15 || (only > 0 && g != only)) continue;
    for (k = 0; k < no && order[k] != g; k++) {}
    if (k == no) order[no++] = g;
  }
  j = 0;
  for (k = 0; k < no; k++)
    for (i = 0; i < a->nelem; i++) {
      if (a->gmsh_type[i] != order[k]) continue;
      assert_true(j < b->nelem);
      assert_int_equal(b->gmsh_type[j], a->gmsh_type[i]);
      assert_int_equal(b->conn_ptr[j + 1] - b->conn_ptr[j], a->conn_ptr[i + 1] - a->conn_ptr[i]);
      for (c = 0; c < a->conn_ptr[i + 1] - a->conn_ptr[i]; c++) {
        const double *p = a->xyz + 3 * a->conn[a->conn_ptr[i] + c], *q = b->xyz + 3 * b->conn[b->conn_ptr[j] + c];
        if (p[0] != q[0] || p[1] != q[1] || p[2] != q[2])
          fail_msg("element %zu node %zu: (%g %g %g) in the .msh, (%g %g %g) in the Medit file", j + 1, c, p[0], p[1], p[2],
                   q[0], q[1], q[2]);
      }
      assert_int_equal(b->tag[j], (int64_t)j + 1);
      assert_int_equal(ra[i].verdict, rb[j].verdict);
      assert_int_equal(ra[i].status, rb[j].status);
      assert_true(ra[i].jmin_lower == rb[j].jmin_lower);
      assert_true(ra[i].jmin_upper == rb[j].jmin_upper || ra[i].jmin_upper != ra[i].jmin_upper);
      if (ra[i].verdict != HV_SKIPPED) checked++;
      j++;
    }
  assert_int_equal(j, b->nelem);
  return checked;
}

static void test_args(void **s) {
  hv_mesh m;
  char err[256];
  (void)s;
  assert_int_equal(hv_read_medit(NULL, &m, err, sizeof err), HV_EINVAL);
  assert_int_equal(hv_read_medit(D "medit/box-tet10-v2.mesh", NULL, err, sizeof err), HV_EINVAL);
  assert_int_equal(hv_read_medit(D "no-such-file.mesh", &m, err, sizeof err), HV_EIO);
  assert_int_equal(hv_read_medit(D "cube-hex27-perturbed.msh", &m, err, sizeof err), HV_EUNSUPPORTED);
  assert_non_null(strstr(err, "not a Medit file"));
  assert_null(hv_medit_type_name(12));
  assert_null(hv_medit_type_name(-(HV_MEDIT_TYPE0 + 4))); /* Vertices: no element */
  assert_string_equal(hv_medit_type_name(-(HV_MEDIT_TYPE0 + 33)), "HexahedraQ2");
  assert_string_equal(hv_medit_type_name(-(HV_MEDIT_TYPE0 + 87)), "PyramidsP2");
}

static void test_same_as_msh(void **s) {
  static const struct { const char *msh, *medit; int n, f32, bezier, only; } pairs[] = {
    {"box-tet10-perturbed", "box-tet10-v1.mesh", 184, 1, 0, 0},
    {"box-tet10-perturbed", "box-tet10-v2.mesh", 184, 0, 0, 0},
    {"box-tet10-perturbed", "box-tet10-v4.mesh", 184, 0, 0, 0},
    {"box-tet10-perturbed", "box-tet10-v1-le.meshb", 184, 1, 0, 0},
    {"box-tet10-perturbed", "box-tet10-v1-be.meshb", 184, 1, 0, 0},
    {"box-tet10-perturbed", "box-tet10-v2-le.meshb", 184, 0, 0, 0},
    {"box-tet10-perturbed", "box-tet10-v3-be.meshb", 184, 0, 0, 0},
    {"box-tet10-perturbed", "box-tet10-v4-le.meshb", 184, 0, 0, 0},
    {"box-tet10-perturbed", "box-tet10-v4-be.meshb", 184, 0, 0, 0},
    {"box-tet10-perturbed", "box-tet10-ordering.mesh", 184, 0, 0, 0},
    {"box-tet10-perturbed", "box-tet10-ordering-v3-le.meshb", 184, 0, 0, 0},
    {"disk-tri10-perturbed", "disk-tri10-v2.mesh", 64, 0, 0, 0},
    {"disk-tri10-perturbed", "disk-tri10-v2-le.meshb", 64, 0, 0, 0},
    {"disk-tri10-perturbed", "disk-tri10-ordering.mesh", 64, 0, 0, 0},
    {"disk-tri10-perturbed", "disk-tri10-ordering-v3-le.meshb", 64, 0, 0, 0},
    {"disk-tri10-perturbed", "disk-tri10-bezier.mesh", 64, 0, 1, 0},
    {"disk-tri10-perturbed", "disk-tri10-bezier-v2-le.meshb", 64, 0, 1, 0},
    {"slab-prism18-perturbed", "slab-prism18-v2.mesh", 28, 0, 0, 0},
    {"slab-prism18-perturbed", "slab-prism18-v3-be.meshb", 28, 0, 0, 0},
    {"slab-prism18-perturbed", "slab-prism18-ordering.mesh", 28, 0, 0, 0},
    {"slab-prism18-perturbed", "slab-prism18-ordering-v3-le.meshb", 28, 0, 0, 0},
    {"cube-hex27-perturbed", "cube-hex27-v2.mesh", 8, 0, 0, 0},
    {"cube-hex27-perturbed", "cube-hex27-v4-le.meshb", 8, 0, 0, 0},
    {"square-quad9-perturbed", "square-quad9-v2.mesh", 21, 0, 0, 0},
    {"square-quad9-perturbed", "square-quad9-v2-be.meshb", 21, 0, 0, 0},
    {"square-quad9-perturbed", "square-quad9-ordering.mesh", 21, 0, 0, 0},
    {"square-quad9-perturbed", "square-quad9-ordering-v3-le.meshb", 21, 0, 0, 0},
    /* QuadrilateralsQ4, HexahedraQ4: read only with their Ordering (tools/make_medit_q4_testdata.py) */
    {"order5/disk-quad25", "disk-quad25-q4-ordering.mesh", 20, 0, 0, 0},
    {"order5/disk-quad25", "disk-quad25-q4-ordering-v3-le.meshb", 20, 0, 0, 0},
    {"order5/cube-hex125", "cube-hex125-q4-ordering.mesh", 8, 0, 0, 0},
    {"order5/cube-hex125", "cube-hex125-q4-ordering-v3-le.meshb", 8, 0, 0, 0},
    /* PrismsP3 / P4: the same, only the prisms written (tools/make_medit_prism3_testdata.py) */
    {"prism3/cyl-prism40", "cyl-prism40-ordering.mesh", 50, 0, 0, 90},
    {"prism3/cyl-prism40", "cyl-prism40-ordering-v3-le.meshb", 50, 0, 0, 90},
    {"prism3/cyl-prism75", "cyl-prism75-ordering.mesh", 30, 0, 0, 91},
    {"prism3/cyl-prism75", "cyl-prism75-ordering-v3-le.meshb", 30, 0, 0, 91},
  };
  size_t k, i;
  (void)s;
  for (k = 0; k < sizeof pairs / sizeof pairs[0]; k++) {
    hv_mesh a, b;
    char err[512], pa[256], pb[256];
    snprintf(pa, sizeof pa, D "%s.msh", pairs[k].msh);
    snprintf(pb, sizeof pb, D "medit/%s", pairs[k].medit);
    assert_int_equal(hv_read_msh(pa, &a, err, sizeof err), 0);
    read_ok(pb, &b);
    if (pairs[k].f32) /* version 1 holds float32 coordinates */
      for (i = 0; i < 3 * a.nnodes; i++) a.xyz[i] = (float)a.xyz[i];
    if (pairs[k].bezier) {
      a.basis = calloc(a.nelem, sizeof(int));
      for (i = 0; i < a.nelem; i++) a.basis[i] = HV_BEZIER;
      assert_non_null(b.basis);
    } else
      assert_null(b.basis);
    assert_int_equal(a.dim, b.dim);
    assert_int_equal(a.planar, b.planar);
    hv_result *ra = certify(&a), *rb = certify(&b);
    int n = same_elements(&a, ra, &b, rb, pairs[k].only);
    if (n != pairs[k].n) fail_msg("%s: %d elements compared, %d expected", pb, n, pairs[k].n);
    free(ra); free(rb);
    hv_mesh_free(&a); hv_mesh_free(&b);
  }
}

static void write_file(const char *path, const char *text) {
  FILE *f = fopen(path, "w");
  assert_non_null(f);
  fputs(text, f);
  fclose(f);
}

/* keywords kept and skipped: HexahedraQ2 without its Ordering, PyramidsP2;
 * ids count every element keyword in file order */
static void test_skipped_and_ids(void **s) {
  char tmp[] = "/tmp/hv-medit-XXXXXX", path[64], hex[2048];
  hv_mesh m;
  int fd = mkstemp(tmp), i, n = 0;
  (void)s;
  assert_true(fd >= 0);
  close(fd);
  unlink(tmp);
  snprintf(path, sizeof path, "%s.mesh", tmp);
  n += snprintf(hex + n, sizeof hex - (size_t)n, "MeshVersionFormatted 2\nDimension 3\nVertices\n27\n");
  for (i = 0; i < 27; i++) n += snprintf(hex + n, sizeof hex - (size_t)n, "%d %d %d 0\n", i % 3, i / 3 % 3, i / 9);
  n += snprintf(hex + n, sizeof hex - (size_t)n, "Edges\n1\n1 2 0\nHexahedraQ2\n1\n");
  for (i = 1; i <= 27; i++) n += snprintf(hex + n, sizeof hex - (size_t)n, "%d ", i);
  n += snprintf(hex + n, sizeof hex - (size_t)n, "0\nTetrahedra\n1\n1 2 4 10 0\nPyramidsP2\n1\n");
  for (i = 1; i <= 14; i++) n += snprintf(hex + n, sizeof hex - (size_t)n, "%d ", i);
  snprintf(hex + n, sizeof hex - (size_t)n, "7\nEnd\n");
  write_file(path, hex);
  read_ok(path, &m);
  assert_int_equal(m.nelem, 4);
  assert_int_equal(m.dim, 3);
  assert_int_equal(m.gmsh_type[0], 1);
  assert_int_equal(m.gmsh_type[1], -(HV_MEDIT_TYPE0 + 33));
  assert_int_equal(m.gmsh_type[2], 4);
  assert_int_equal(m.gmsh_type[3], -(HV_MEDIT_TYPE0 + 87));
  for (i = 0; i < 4; i++) assert_int_equal(m.tag[i], i + 1);
  assert_int_equal(m.conn_ptr[2] - m.conn_ptr[1], 27);
  hv_result *r = certify(&m);
  assert_int_equal(r[0].verdict, HV_SKIPPED);
  assert_int_equal(r[1].verdict, HV_SKIPPED);
  assert_int_equal(r[2].verdict, HV_VALID);
  assert_int_equal(r[3].verdict, HV_SKIPPED);
  free(r);
  hv_mesh_free(&m);
  unlink(path);
}

/* An element keyword with 0 lines first (no element read yet): the
 * connectivity arrays did not exist, and the block's end was stored through a
 * NULL pointer (found by tools/fuzz/fuzz_medit.c: a crash, UBSan's "zero
 * offset to null pointer").  ASCII and binary (version 2, little-endian). */
static void test_empty_first_block(void **s) {
  static const char text[] = "MeshVersionFormatted 2\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n"
                             "TrianglesP2\n0\nTetrahedra\n1\n1 2 3 4 0\nEdges\n0\nEnd\n";
  unsigned char bin[256];
  size_t n = 0, at;
  int i, k;
  hv_mesh m;
#define I32(v) do { int32_t x_ = (int32_t)(v); memcpy(bin + n, &x_, 4); n += 4; } while (0)
#define F64(v) do { double x_ = (v); memcpy(bin + n, &x_, 8); n += 8; } while (0)
#define NEXT(v) do { int32_t x_ = (int32_t)(v); memcpy(bin + at, &x_, 4); } while (0)
  (void)s;
  write_file("build/medit-empty-first.mesh", text);
  I32(1); I32(2);
  I32(3); at = n; I32(0); I32(3); NEXT(n);                    /* Dimension 3 */
  I32(4); at = n; I32(0); I32(4);                             /* Vertices 4 */
  for (i = 0; i < 4; i++) { for (k = 0; k < 3; k++) F64(k == i - 1); I32(0); }
  NEXT(n);
  I32(24); at = n; I32(0); I32(0); NEXT(n);                   /* TrianglesP2, 0 lines */
  I32(8); at = n; I32(0); I32(1); I32(1); I32(2); I32(3); I32(4); I32(0); NEXT(n); /* Tetrahedra 1 */
  I32(5); at = n; I32(0); I32(0); NEXT(n);                    /* Edges, 0 lines */
  I32(54); I32(0);                                            /* End */
#undef I32
#undef F64
#undef NEXT
  FILE *f = fopen("build/medit-empty-first.meshb", "wb");
  assert_non_null(f);
  assert_int_equal(fwrite(bin, 1, n, f), n);
  fclose(f);
  for (k = 0; k < 2; k++) {
    read_ok(k ? "build/medit-empty-first.meshb" : "build/medit-empty-first.mesh", &m);
    assert_int_equal(m.nelem, 1);
    assert_int_equal(m.gmsh_type[0], 4);
    assert_int_equal(m.conn_ptr[0], 0);
    assert_int_equal(m.conn_ptr[1], 4);
    for (i = 0; i < 4; i++) assert_int_equal(m.conn[i], i);
    hv_result *r = certify(&m);
    assert_int_equal(r[0].verdict, HV_VALID);
    free(r);
    hv_mesh_free(&m);
  }
  unlink("build/medit-empty-first.mesh");
  unlink("build/medit-empty-first.meshb");
}

/* hv_read_mesh tells both kinds by content, also on standard input */
static void test_read_mesh(void **s) {
  hv_mesh m;
  hv_nurbs_mesh nm;
  int fmt;
  char err[512];
  (void)s;
  assert_int_equal(hv_read_mesh(D "medit/box-tet10-v4-be.meshb", &m, &nm, &fmt, err, sizeof err), 0);
  assert_int_equal(fmt, HV_FMT_MEDIT);
  assert_int_equal(m.nelem, 376);
  hv_mesh_free(&m);
  assert_non_null(freopen(D "medit/disk-tri10-v2.mesh", "r", stdin));
  assert_int_equal(hv_read_mesh("-", &m, &nm, &fmt, err, sizeof err), 0);
  assert_int_equal(fmt, HV_FMT_MEDIT);
  assert_int_equal(m.nelem, 80);
  assert_int_equal(m.dim, 2);
  assert_int_equal(m.planar, 1);
  hv_mesh_free(&m);
}

/* every prefix of a good file is refused with "file: ..." or "file:line: ..." (check_prefixes) */
static void test_prefixes(void **s) {
  (void)s;
  check_prefixes(D "medit/square-quad9-ordering.mesh", 101);
  check_prefixes(D "medit/square-quad9-ordering-v3-le.meshb", 101);
  check_prefixes(D "medit/square-quad9-v2-be.meshb", 101);
}

int main(void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(test_args),
    cmocka_unit_test(test_same_as_msh),
    cmocka_unit_test(test_skipped_and_ids),
    cmocka_unit_test(test_empty_first_block),
    cmocka_unit_test(test_read_mesh),
    cmocka_unit_test(test_prefixes),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
