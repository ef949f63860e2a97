/* The Gmsh reader: the four encodings of one mesh read identically; every
 * malformed file gets HV_EFORMAT and "file:line: message" with the right line. */
#include "testutil.h"

#define D "tests/data/"

static void same_mesh(const hv_mesh *a, const hv_mesh *b) {
  size_t i;
  assert_int_equal(a->nnodes, b->nnodes);
  assert_int_equal(a->nelem, b->nelem);
  assert_int_equal(a->dim, b->dim);
  for (i = 0; i < a->nelem; i++) {
    size_t k;
    assert_int_equal(a->gmsh_type[i], b->gmsh_type[i]);
    assert_int_equal(a->tag[i], b->tag[i]);
    assert_int_equal(a->conn_ptr[i + 1] - a->conn_ptr[i], b->conn_ptr[i + 1] - b->conn_ptr[i]);
    for (k = a->conn_ptr[i]; k < a->conn_ptr[i + 1]; k++) {
      int c;
      /* ASCII files hold 16 significant digits, binary ones every bit */
      for (c = 0; c < 3; c++) assert_close(a->xyz[3 * a->conn[k] + c], b->xyz[3 * b->conn[k] + c], 1e-15);
    }
  }
}

static void test_four_encodings(void **s) {
  static const char *f[4] = {D "box-tet10-v22-ascii.msh", D "box-tet10-v22-bin.msh", D "box-tet10-v41-ascii.msh",
                             D "box-tet10-v41-bin.msh"};
  hv_mesh m[4];
  char err[256];
  int i;
  (void)s;
  for (i = 0; i < 4; i++) {
    int rc = hv_read_msh(f[i], &m[i], err, sizeof err);
    if (rc) print_error("%s\n", err);
    assert_int_equal(rc, 0);
  }
  assert_int_equal(m[0].dim, 3);
  assert_true(m[0].nelem > 100);
  for (i = 1; i < 4; i++) same_mesh(&m[0], &m[i]);
  for (i = 0; i < 4; i++) hv_mesh_free(&m[i]);
}

static void test_small_files(void **s) {
  hv_mesh m;
  char err[256];
  (void)s;
  assert_int_equal(hv_read_msh(D "bad/ok-v22.msh", &m, err, sizeof err), 0);
  assert_int_equal(m.nnodes, 4); assert_int_equal(m.nelem, 2); assert_int_equal(m.dim, 3);
  assert_int_equal(m.gmsh_type[0], 4); assert_int_equal(m.gmsh_type[1], 2);
  assert_true(m.xyz[3 * m.conn[3] + 2] == 1.0); /* node tag 7 */
  assert_int_equal(hv_mesh_skip_reason(&m, 0), 0);
  assert_int_equal(hv_mesh_skip_reason(&m, 1), HV_SKIP_LOWER_DIM);
  hv_mesh_free(&m);
  assert_int_equal(hv_read_msh(D "bad/ok-v41.msh", &m, err, sizeof err), 0);
  assert_int_equal(m.nnodes, 4); assert_int_equal(m.nelem, 1); assert_int_equal(m.tag[0], 5);
  hv_mesh_free(&m);
  /* 2D in a z = const plane is planar */
  assert_int_equal(hv_read_msh(D "disk-tri10-perturbed.msh", &m, err, sizeof err), 0);
  assert_int_equal(m.dim, 2); assert_int_equal(m.planar, 1);
  hv_mesh_free(&m);
}

static void expect_error(const char *file, int line, const char *needle) {
  hv_mesh m;
  char err[512], want[300];
  int rc = hv_read_msh(file, &m, err, sizeof err);
  assert_int_equal(rc, HV_EFORMAT);
  snprintf(want, sizeof want, "%s:%d: ", file, line);
  if (strncmp(err, want, strlen(want)) || !strstr(err, needle)) {
    print_error("got '%s', wanted '%s...%s'\n", err, want, needle);
    fail();
  }
}

static void test_malformed(void **s) {
  hv_mesh m;
  char err[256];
  (void)s;
  expect_error(D "bad/nonnumeric.msh", 9, "found 'abc'");
  expect_error(D "bad/truncated.msh", 9, "unexpected end of file");
  expect_error(D "bad/unknown-node.msh", 13, "node 99");
  expect_error(D "bad/unknown-type.msh", 13, "unknown element type 999");
  expect_error(D "bad/wrong-count.msh", 10, "fewer entries");
  expect_error(D "bad/bad-section.msh", 10, "$EndNodes");
  expect_error(D "bad/empty.msh", 1, "no $MeshFormat");
  expect_error(D "bad/bad-version.msh", 2, "not supported");
  expect_error(D "bad/v41-block-count.msh", 10, "more nodes");
  expect_error(D "bad/v41-unknown-node.msh", 23, "node 8");
  assert_int_equal(hv_read_msh(D "bad/no-such-file.msh", &m, err, sizeof err), HV_EIO);
  assert_non_null(strstr(err, "cannot open"));
  assert_int_equal(hv_read_msh(D "bad", &m, err, sizeof err), HV_EIO); /* a directory */
}

/* every prefix of a binary file either reads or fails cleanly (no crash, no hang) */
static void test_truncated_binary(void **s) {
  FILE *f = fopen(D "box-tet10-v41-bin.msh", "rb");
  char *buf, err[256];
  long n, cut;
  (void)s;
  assert_non_null(f);
  fseek(f, 0, SEEK_END); n = ftell(f); fseek(f, 0, SEEK_SET);
  buf = malloc((size_t)n);
  assert_int_equal(fread(buf, 1, (size_t)n, f), (size_t)n);
  fclose(f);
  for (cut = 0; cut < n; cut += 97) {
    hv_mesh m;
    FILE *g = fopen("build/trunc.msh", "wb");
    fwrite(buf, 1, (size_t)cut, g); fclose(g);
    assert_int_equal(hv_read_msh("build/trunc.msh", &m, err, sizeof err), HV_EFORMAT);
  }
  free(buf);
  remove("build/trunc.msh");
}

/* the fast decimal parser gives strtod's double, bit for bit */
static void test_parse_double(void **s) {
  static const char *fmt[] = {"%.16g", "%.17g", "%g", "%.3e", "%.15f", "%.20g", "%a"};
  static const char *odd[] = {"0", "-0", "1e22", "1e23", "9007199254740993", "123456789012345678901234",
                              "0.000000000000000000001", "1e-400", "1e400", "-inf", "nan", ".5", "5.", "+3"};
  char buf[64];
  int i, f;
  (void)s;
  for (i = 0; i < 200000; i++) {
    double x = ldexp(rng_sym(), (int)(rng_u64() % 80) - 40), y, z;
    if (i % 3 == 0) x = (double)(int64_t)(rng_u64() % 2000001) / 1000.0 - 1000;
    f = i % 7;
    snprintf(buf, sizeof buf, fmt[f], x);
    z = strtod(buf, NULL);
    assert_true(hv__parse_double(buf, strlen(buf), &y));
    if (memcmp(&y, &z, 8)) { print_error("'%s': %.17g != strtod %.17g\n", buf, y, z); fail(); }
  }
  for (i = 0; i < (int)(sizeof odd / sizeof odd[0]); i++) {
    double y, z = strtod(odd[i], NULL);
    assert_true(hv__parse_double(odd[i], strlen(odd[i]), &y));
    if (!(isnan(z) && isnan(y))) assert_true(memcmp(&y, &z, 8) == 0);
  }
  double y;
  assert_false(hv__parse_double("1.2.3", 5, &y));
  assert_false(hv__parse_double("abc", 3, &y));
  assert_false(hv__parse_double("1e", 2, &y));
}

int main(void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(test_parse_double),
    cmocka_unit_test(test_four_encodings),
    cmocka_unit_test(test_small_files),
    cmocka_unit_test(test_malformed),
    cmocka_unit_test(test_truncated_binary),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
