/* The Gmsh reader: the four encodings of one mesh read identically; every
 * malformed file gets HV_EFORMAT and "file:line: message" with the right line;
 * the parallel ASCII path reads and refuses exactly what the token parser does. */
#include "testutil.h"
#ifdef _OPENMP
#include <omp.h>
#endif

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

static void identical(const hv_mesh *a, const hv_mesh *b);

/* MSH 4.0 (tools/make_msh40_testdata.py): Gmsh's 4.0 ASCII and our 4.0
 * binary of each mesh read to the mesh of Gmsh's 4.1 twin (types, tags,
 * connectivity, coordinates), bit for bit where the digits are the same */
static void test_v40_twins(void **s) {
  static const char *name[] = {"box-tet4", "box-tet10", "box-tet20", "disk-tri10", "cube-hex27", "slab-prism18"};
  size_t i;
  (void)s;
  for (i = 0; i < sizeof name / sizeof *name; i++) {
    static const char *suf[] = {"-v41.msh", "-v40.msh", "-v40-bin.msh", "-v40-bin-be.msh"};
    hv_mesh m[4];
    char path[4][128], err[256];
    int k, nk = i == 1 ? 4 : 3; /* box-tet10 has a big-endian file too */
    for (k = 0; k < nk; k++) {
      int rc;
      snprintf(path[k], sizeof path[k], D "msh40/%s%s", name[i], suf[k]);
      rc = hv_read_msh(path[k], &m[k], err, sizeof err);
      if (rc) print_error("%s\n", err);
      assert_int_equal(rc, 0);
    }
    assert_true(m[0].nelem > 20);
    assert_int_equal(m[0].dim, i == 3 ? 2 : 3);
    identical(&m[0], &m[1]); /* Gmsh prints the same digits in 4.0 and 4.1 */
    same_mesh(&m[0], &m[2]);
    if (nk == 4) identical(&m[2], &m[3]);
    for (k = 0; k < nk; k++) hv_mesh_free(&m[k]);
  }
}

/* the 4.0 and 4.1 files of one mesh that Nektar++ keeps (../shared/corpus, when present) */
static void test_v40_corpus_twin(void **s) {
  const char *a = "../shared/corpus/nektar/v4.0_cube_prism.msh", *b = "../shared/corpus/nektar/v4.1_cube_prism.msh";
  hv_mesh m[2];
  char err[256];
  FILE *f = fopen(a, "rb");
  (void)s;
  if (!f) { print_message("note: %s not found, not checked\n", a); return; }
  fclose(f);
  assert_int_equal(hv_read_msh(a, &m[0], err, sizeof err), 0);
  assert_int_equal(hv_read_msh(b, &m[1], err, sizeof err), 0);
  assert_int_equal(m[0].nnodes, 125); assert_int_equal(m[0].nelem, 48);
  same_mesh(&m[0], &m[1]);
  hv_mesh_free(&m[0]); hv_mesh_free(&m[1]);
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
  expect_error(D "bad/truncated.msh", 5, "nodes: 4 announced, but the 25 bytes left in the file hold at most 3");
  expect_error(D "bad/unknown-node.msh", 13, "node 99");
  expect_error(D "bad/unknown-type.msh", 13, "unknown element type 999");
  expect_error(D "bad/wrong-count.msh", 10, "fewer entries");
  expect_error(D "bad/bad-section.msh", 10, "$EndNodes");
  expect_error(D "bad/empty.msh", 1, "no $MeshFormat");
  expect_error(D "bad/bad-version.msh", 2, "MSH version 3 is not supported (hovalid reads 2.2, 4.0 and 4.1;");
  { /* MSH 1 has no $MeshFormat: named, not "the file must start with $MeshFormat" */
    FILE *g = fopen("build/v1.msh", "wb");
    assert_non_null(g);
    fputs("$NOD\n1\n1 0 0 0\n$ENDNOD\n$ELM\n0\n$ENDELM\n", g);
    fclose(g);
    expect_error("build/v1.msh", 1, "a Gmsh MSH 1 file ($NOD): not supported (hovalid reads MSH 2.2, 4.0 and 4.1;");
    remove("build/v1.msh");
  }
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
  /* 16 to 19 digits (m >= 2^53: the exact 128-bit branch), and decimal
   * values exactly halfway between two doubles (ties to even) */
  for (i = 0; i < 100000; i++) {
    double x = ldexp(1.0 + rng_unit(), (int)(rng_u64() % 110) - 60), y, z;
    uint64_t j = (1ull << 52) + (rng_u64() >> 12), k = (1ull << 51) + (rng_u64() >> 13);
    switch (i % 9) {
    case 8: snprintf(buf, sizeof buf, "%llu.50000000000001", (unsigned long long)(j & ~1ull)); break; /* past 19 digits */
    case 0: snprintf(buf, sizeof buf, "%.17g", x); break;
    case 1: snprintf(buf, sizeof buf, "%.18g", x); break;
    case 2: snprintf(buf, sizeof buf, "%.19g", -x); break;
    case 3: snprintf(buf, sizeof buf, "%.16g", x); break;
    case 4: snprintf(buf, sizeof buf, "%llu.5", (unsigned long long)j); break;       /* ulp 1 */
    case 5: snprintf(buf, sizeof buf, "%llu.%s", (unsigned long long)k, i % 16 < 8 ? "25" : "75"); break;
    case 6: snprintf(buf, sizeof buf, "%llu", (unsigned long long)(2 * j + 1)); break; /* ulp 2 */
    default: snprintf(buf, sizeof buf, "%llu.0000", (unsigned long long)(2 * j + 1)); break;
    }
    z = strtod(buf, NULL);
    assert_true(hv__parse_double(buf, strlen(buf), &y));
    if (memcmp(&y, &z, 8)) { print_error("'%s': %.17g != strtod %.17g\n", buf, y, z); fail(); }
  }
  double y;
  assert_false(hv__parse_double("1.2.3", 5, &y));
  assert_false(hv__parse_double("abc", 3, &y));
  assert_false(hv__parse_double("1e", 2, &y));
}

/* ---- the parallel ASCII path against the token parser ---- */

static char *slurp(const char *path, size_t *n) {
  FILE *f = fopen(path, "rb");
  char *b;
  long k;
  assert_non_null(f);
  fseek(f, 0, SEEK_END); k = ftell(f); fseek(f, 0, SEEK_SET);
  b = malloc((size_t)k + 1);
  assert_non_null(b);
  assert_int_equal(fread(b, 1, (size_t)k, f), (size_t)k);
  fclose(f);
  *n = (size_t)k;
  return b;
}
static void spit(const char *path, const char *b, size_t n) {
  FILE *f = fopen(path, "wb");
  assert_non_null(f);
  assert_int_equal(fwrite(b, 1, n, f), n);
  fclose(f);
}

static void identical(const hv_mesh *a, const hv_mesh *b) {
  size_t nc = a->conn_ptr[a->nelem];
  assert_int_equal(a->nnodes, b->nnodes);
  assert_int_equal(a->nelem, b->nelem);
  assert_int_equal(a->dim, b->dim);
  assert_int_equal(a->planar, b->planar);
  assert_true(a->nnodes == 0 || memcmp(a->xyz, b->xyz, sizeof(double) * 3 * a->nnodes) == 0);
  assert_true(a->nelem == 0 || memcmp(a->gmsh_type, b->gmsh_type, sizeof(int) * a->nelem) == 0);
  assert_true(a->nelem == 0 || memcmp(a->tag, b->tag, sizeof(int64_t) * a->nelem) == 0);
  assert_true(memcmp(a->conn_ptr, b->conn_ptr, sizeof(size_t) * (a->nelem + 1)) == 0);
  assert_true(nc == 0 || memcmp(a->conn, b->conn, sizeof(size_t) * nc) == 0);
}

/* path read by the token parser alone and by the parallel path with
 * segments of seg lines: the same return code, the same message, the same
 * mesh bit for bit.  Returns the number of sections the parallel path read
 * (so that a test can check it was not bypassed), or -1 if the file is refused. */
static int both_ways(const char *path, size_t seg) {
  hv_mesh a, b;
  char ea[512], eb[512];
  int na, nb, ra, rb;
  ra = hv__read_msh(path, &a, ea, sizeof ea, 0, &na);
  rb = hv__read_msh(path, &b, eb, sizeof eb, seg, &nb);
  assert_int_equal(na, 0);
  if (ra != rb || strcmp(ea, eb)) {
    print_error("%s, segments of %zu lines: token parser %d '%s', parallel path %d '%s'\n", path, seg, ra, ea, rb, eb);
    fail();
  }
  if (ra) return -1;
  identical(&a, &b);
  hv_mesh_free(&a); hv_mesh_free(&b);
  return nb;
}

static void test_fast_path_files(void **s) {
  static const char *ascii[] = {D "box-tet10-perturbed.msh", D "box-tet10-v22-ascii.msh", D "box-tet10-v41-ascii.msh",
                                D "disk-tri10-perturbed.msh", D "slab-prism18-perturbed.msh", D "bad/ok-v22.msh", D "bad/ok-v41.msh",
                                D "bad/reversed-v22.msh", D "bad/nonfinite.msh", D "msh40/box-tet10-v40.msh",
                                D "msh40/disk-tri10-v40.msh", D "msh40/slab-prism18-v40.msh"};
  static const char *other[] = {D "box-tet10-v22-bin.msh", D "box-tet10-v41-bin.msh", D "cube-hex27-perturbed.msh",
                                D "square-quad9-perturbed.msh", D "bad/bad-section.msh",
                                D "bad/bad-version.msh", D "bad/empty.msh", D "bad/nonnumeric.msh", D "bad/truncated.msh",
                                D "bad/unknown-node.msh", D "bad/unknown-type.msh", D "bad/v41-block-count.msh",
                                D "bad/v41-unknown-node.msh", D "bad/wrong-count.msh", D "msh40/box-tet10-v40-bin.msh",
                                D "msh40/box-tet10-v40-bin-be.msh"};
  static const size_t segs[] = {1, 3, HV__MSH_SEG};
  size_t i, k;
  (void)s;
  for (i = 0; i < sizeof ascii / sizeof *ascii; i++)
    for (k = 0; k < 3; k++) {
      int nf = both_ways(ascii[i], segs[k]);
      if (nf != 2) { print_error("%s: %d sections by the parallel path, 2 expected\n", ascii[i], nf); fail(); }
    }
  for (i = 0; i < sizeof other / sizeof *other; i++)
    for (k = 0; k < 3; k++) assert_true(both_ways(other[i], segs[k]) <= 0); /* binary, or refused */
}

/* the same mesh written differently: CRLF, tabs, trailing blanks (parallel
 * path), a node split over two lines and a blank line (token parser) */
static void test_fast_path_layouts(void **s) {
  static const char *src[] = {D "box-tet10-v22-ascii.msh", D "box-tet10-v41-ascii.msh"};
  const char *tmp = "build/layout.msh";
  hv_mesh ref, m;
  char err[256];
  size_t f;
  (void)s;
  for (f = 0; f < 2; f++) {
    size_t n, i, k, v;
    char *b = slurp(src[f], &n), *o = malloc(3 * n + 16);
    assert_int_equal(hv_read_msh(src[f], &ref, err, sizeof err), 0);
    for (v = 0; v < 5; v++) {
      size_t nl = 0, target = 0, split = 0;
      /* the line of the 200th node's coordinates, well inside $Nodes */
      for (i = 0; i < n; i++) if (b[i] == '\n' && ++nl == (f ? 260 : 220)) { target = i + 1; break; }
      for (i = k = 0; i < n; i++) {
        char c = b[i];
        if (v == 0 && c == '\n') o[k++] = '\r';
        if (v == 1 && c == ' ') { o[k++] = '\t'; continue; }
        if (v == 2 && c == '\n') { o[k++] = ' '; o[k++] = '\t'; }
        if (v == 3 && i > target && c == ' ' && !split) { o[k++] = '\n'; split = 1; continue; }
        if (v == 4 && i == target) o[k++] = '\n';
        o[k++] = c;
      }
      spit(tmp, o, k);
      assert_int_equal(both_ways(tmp, 3), v < 3 ? 2 : 1);
      assert_int_equal(hv_read_msh(tmp, &m, err, sizeof err), 0);
      same_mesh(&ref, &m);
      hv_mesh_free(&m);
    }
    hv_mesh_free(&ref);
    free(b); free(o);
  }
  remove(tmp);
}

/* block headers and line contents the parallel path must check as the token
 * parser does: parametric coordinates, dimensions, counts, types, tags */
static void test_fast_path_headers(void **s) {
  static const struct { const char *nodes, *elems; int want; } c[] = {
    /* parametric coordinates: edim of them per node */
    {"2 5 1 7\n0 1 0 1\n1\n0 0 0\n3 1 1 4\n2\n3\n7\n4\n1 0 0 .5 .5 .5\n0 1 0 .1 .2 .3\n0 0 1 1 1 1\n2 2 2 1 1 1\n",
     "1 1 5 5\n3 1 4 1\n5 1 2 3 7\n", 2},
    {"1 4 1 7\n2 1 1 4\n1\n2\n3\n7\n0 0 0 .5 .5\n1 0 0 .5 .5\n0 1 0 .5 .5\n0 0 1 .5 .5\n",
     "1 1 5 5\n3 1 4 1\n5 1 2 3 7\n", 2},
    {"1 4 1 7\n2 1 1 4\n1\n2\n3\n7\n0 0 0 .5\n1 0 0 .5\n0 1 0 .5\n0 0 1 .5\n", /* one too few */
     "1 1 5 5\n3 1 4 1\n5 1 2 3 7\n", -1},
    {"1 4 1 7\n4 1 0 4\n1\n2\n3\n7\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n", "1 1 5 5\n3 1 4 1\n5 1 2 3 7\n", -1}, /* edim 4 */
    {"1 4 1 7\n3 1 0 -4\n", "1 1 5 5\n3 1 4 1\n5 1 2 3 7\n", -1},
    {"1 4 1 7\n3 1 0 5\n1\n2\n3\n7\n8\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n0 0 2\n", "1 1 5 5\n3 1 4 1\n5 1 2 3 7\n", -1},
    {"1 4 1 7\n3 1 0 4\n1\n2\n-3\n7\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n", "1 1 5 5\n3 1 4 1\n5 1 2 3 7\n", -1},
    {"1 4 1 7\n3 1 0 4\n1\n2\n3\n7\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n", "2 1 5 5\n3 1 999 0\n3 1 4 1\n5 1 2 3 7\n", 2},
    {"1 4 1 7\n3 1 0 4\n1\n2\n3\n7\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n", "1 1 5 5\n3 1 999 1\n5 1 2 3 7\n", -1},
    {"1 4 1 7\n3 1 0 4\n1\n2\n3\n7\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n", "1 1 5 5\n3 1 4 1\n5 1 2 3 -7\n", -1},
    {"1 4 1 7\n3 1 0 4\n1\n2\n3\n7\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n", "1 1 5 5\n3 1 4 2\n5 1 2 3 7\n", -1},
    {"1 4 1 7\n3 1 0 4\n1\n2\n3\n7\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n", "2 1 5 5\n3 1 4 1\n5 1 2 3 7\n3 1 4 0\n", -1},
    {"1 4 1 7 \n3 1 0 4\t\n1\n2\n3\n7\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n", "1 1 5 5  \n3 1 4 1\n5 1 2 3 7\n", 2},
    {"1 4 1 7 x\n3 1 0 4\n1\n2\n3\n7\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n", "1 1 5 5\n3 1 4 1\n5 1 2 3 7\n", -1},
  };
  static const struct { const char *body; int want; } c22[] = {
    {"$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n7 0 0 1\n$EndNodes\n$Elements\n2\n1 4 2 0 1 1 2 3 7\n2 2 0 1 2 3\n$EndElements\n", 2},
    {"$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n7 0 0 1\n$EndNodes\n$Elements\n1\n1 4 1001 0 1 1 2 3 7\n$EndElements\n", -1},
    {"$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n7 0 0 1\n$EndNodes\n$Elements\n1\n1 4 -1 0 1 1 2 3 7\n$EndElements\n", -1},
    {"$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n-7 0 0 1\n$EndNodes\n$Elements\n1\n1 4 0 1 2 3 7\n$EndElements\n", -1},
    {"$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n7 0 0 1\n$EndNodes\n$Elements\n1\n-1 4 0 1 2 3 7\n$EndElements\n", 2},
    {"$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n7 0 0 1\n$EndNodes\n$Elements\n1\n1 4294967300 0 1 2 3 7\n$EndElements\n", -1},
    {"$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n7 0 0 1\n$EndNodes\n$Elements\n2\n1 4 0 1 2 3 7\n$EndElements\n", -1},
    {"$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n99999999999999999999 0 0 1\n$EndNodes\n$Elements\n0\n$EndElements\n", -1},
    {"$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n000000000000000000007 0 0 1\n$EndNodes\n$Elements\n1\n"
     "1 4 0 1 2 3 0000000000000000000000007\n$EndElements\n", 2},
  };
  const char *tmp = "build/headers.msh";
  char buf[1024];
  size_t i;
  (void)s;
  for (i = 0; i < sizeof c / sizeof *c; i++) {
    int n = snprintf(buf, sizeof buf,
                     "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n%s$EndNodes\n$Elements\n%s$EndElements\n",
                     c[i].nodes, c[i].elems);
    spit(tmp, buf, (size_t)n);
    if ((n = both_ways(tmp, 1)) != c[i].want) { print_error("4.1 case %zu: %d\n", i, n); fail(); }
  }
  for (i = 0; i < sizeof c22 / sizeof *c22; i++) {
    int n = snprintf(buf, sizeof buf, "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n%s", c22[i].body);
    spit(tmp, buf, (size_t)n);
    if ((n = both_ways(tmp, 1)) != c22[i].want) { print_error("2.2 case %zu: %d\n", i, n); fail(); }
  }
  { /* a 2.2 element with 1001 tags on its line: refused by both */
    char *big = malloc(8192);
    int n = snprintf(big, 8192, "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n"
                     "7 0 0 1\n$EndNodes\n$Elements\n1\n1 4 1001");
    for (i = 0; i < 1001; i++) n += snprintf(big + n, 8192 - (size_t)n, " 0");
    n += snprintf(big + n, 8192 - (size_t)n, " 1 2 3 7\n$EndElements\n");
    spit(tmp, big, (size_t)n);
    assert_int_equal(both_ways(tmp, 1), -1);
    free(big);
  }
  remove(tmp);
}

/* node coordinates written in many ways (the parallel path converts the
 * common forms itself): the same doubles as the token parser, bit for bit */
static void test_fast_path_numbers(void **s) {
  static const char *fmt[] = {"%.16g", "%.17g", "%g", "%.3e", "%.15f", "%.20g", "%a", "%.0f", "%.19g", "%E"};
  static const char *odd[] = {"0", "-0", "1e22", "1e23", "9007199254740993", "123456789012345678901234", "+3",
                              "0.000000000000000000001", "1e-400", "1e400", "-inf", "nan", ".5", "5.", "-.5e-3",
                              "1234567890123456789", "12345678901234567890", "1e+0005", "1e00000022", "00000000000000000001.5"};
  const char *tmp = "build/numbers.msh";
  size_t cap = 1 << 22, n = 0;
  char *b = malloc(cap);
  int i, nn = 30000;
  (void)s;
  n += (size_t)snprintf(b + n, cap - n, "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n%d\n", nn);
  for (i = 0; i < nn; i++) {
    int c;
    n += (size_t)snprintf(b + n, cap - n, "%d", i + 1);
    for (c = 0; c < 3; c++) {
      double x = ldexp(rng_sym(), (int)(rng_u64() % 100) - 50);
      if (rng_u64() % 3 == 0) x = (double)(int64_t)(rng_u64() % 2000001) / 1000.0 - 1000;
      if (i % 50 == 49 && c == 1) n += (size_t)snprintf(b + n, cap - n, " %s", odd[(i / 50) % (int)(sizeof odd / sizeof *odd)]);
      else { b[n++] = ' '; n += (size_t)snprintf(b + n, cap - n, fmt[rng_u64() % (sizeof fmt / sizeof *fmt)], x); }
    }
    b[n++] = '\n';
  }
  n += (size_t)snprintf(b + n, cap - n, "$EndNodes\n$Elements\n0\n$EndElements\n");
  assert_true(n < cap);
  spit(tmp, b, n);
  assert_int_equal(both_ways(tmp, 7), 2);
  free(b);
  remove(tmp);
}

/* a file large enough for the parallel node-tag resolution, with two
 * elements naming undefined nodes: the first one is reported, with its line */
static void test_large_undefined_node(void **s) {
  const char *tmp = "build/large.msh";
  size_t cap = 1 << 23, n = 0;
  char *b = malloc(cap), want[128];
  int i, ne = 150000, k;
  hv_mesh m;
  char err[512];
  (void)s;
  for (k = 0; k < 2; k++) {
    n = (size_t)snprintf(b, cap, "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n"
                         "4 0 0 1\n$EndNodes\n$Elements\n%d\n", ne);
    for (i = 0; i < ne; i++)
      n += (size_t)snprintf(b + n, cap - n, "%d 4 0 1 2 3 %d\n", i + 1, k && (i == 90000 || i == 140000) ? 9 : 4);
    n += (size_t)snprintf(b + n, cap - n, "$EndElements\n");
    spit(tmp, b, n);
    if (!k) {
      assert_int_equal(both_ways(tmp, HV__MSH_SEG), 2);
      assert_int_equal(hv_read_msh(tmp, &m, err, sizeof err), 0);
      assert_int_equal(m.nelem, (size_t)ne);
      assert_int_equal(m.conn[4 * 140000 + 3], 3);
      hv_mesh_free(&m);
    } else {
      assert_int_equal(both_ways(tmp, HV__MSH_SEG), -1);
      snprintf(want, sizeof want, "%s:%d: element 90001 refers to node 9", tmp, 90001 + 12);
      assert_int_equal(hv_read_msh(tmp, &m, err, sizeof err), HV_EFORMAT);
      if (strncmp(err, want, strlen(want))) { print_error("got '%s', wanted '%s'\n", err, want); fail(); }
    }
  }
  free(b);
  remove(tmp);
}

/* every prefix, and thousands of random edits, of ASCII 2.2, 4.1 and 4.0 files: the
 * parallel path reads what the token parser reads and fails with its message */
static void test_fast_path_mutations(void **s) {
  static const char *src[] = {D "box-tet10-v22-ascii.msh", D "box-tet10-v41-ascii.msh", D "msh40/disk-tri10-v40.msh"};
  static const char edit[] = " \n\t\r-+.e$x09";
  const char *tmp = "build/mutant.msh";
  size_t f;
  int read = 0, refused = 0, fast = 0, i;
  (void)s;
  for (f = 0; f < sizeof src / sizeof *src; f++) {
    size_t n, cut, k;
    char *b = slurp(src[f], &n), *o = malloc(n + 8);
    for (cut = 0; cut < n; cut += 13) { spit(tmp, b, cut); both_ways(tmp, 3); }
    for (i = 0; i < 2500; i++) {
      size_t len = n;
      int ne = 1 + (int)(rng_u64() % 3), j;
      memcpy(o, b, n);
      for (j = 0; j < ne; j++) {
        size_t at = (size_t)(rng_u64() % len);
        int kind = (int)(rng_u64() % 4);
        if (kind == 0 && len > 1) { memmove(o + at, o + at + 1, len - at - 1); len--; }     /* delete */
        else if (kind == 1 && len < n + 8) { memmove(o + at + 1, o + at, len - at); len++; /* insert */
          o[at] = edit[rng_u64() % (sizeof edit - 1)]; }
        else o[at] = edit[rng_u64() % (sizeof edit - 1)];                                   /* replace */
      }
      spit(tmp, o, len);
      k = (size_t)(i % 2 ? 1 : 5);
      j = both_ways(tmp, k);
      if (j < 0) refused++; else { read++; fast += j; }
    }
    free(b); free(o);
  }
  /* both outcomes occur, and the parallel path read most of the accepted ones */
  assert_true(read > 500 && refused > 500);
  assert_true(fast > read);
  remove(tmp);
}

/* ---- hostile input (tools/make_bad_msh.py writes the files and the table) ---- */

/* every line of tests/data/bad/msh_errors.txt: HV_EFORMAT and the message
 * given there (with its file:line), by the token parser and the parallel path
 * alike, with err NULL too (no crash), and under ASan/UBSan in `make SAN=1 test` */
static int hostile_table(const char *table) {
  FILE *f = fopen(table, "r");
  char line[1024];
  int n = 0;
  assert_non_null(f);
  while (fgets(line, sizeof line, f)) {
    char path[1100], *tab = strchr(line, '\t'), err[512];
    hv_mesh m;
    if (line[0] == '#' || !tab) continue;
    *tab = 0;
    tab[strcspn(tab + 1, "\n") + 1] = 0;
    snprintf(path, sizeof path, D "bad/%s", line);
    assert_int_equal(hv_read_msh(path, &m, err, sizeof err), HV_EFORMAT);
    if (!strstr(err, tab + 1)) { print_error("%s: got '%s', wanted '%s'\n", path, err, tab + 1); fail(); }
    both_ways(path, 1);
    both_ways(path, 3);
    both_ways(path, HV__MSH_SEG);
    assert_int_equal(hv_read_msh(path, &m, NULL, 0), HV_EFORMAT);
    assert_int_equal(hv_read_msh(path, &m, err, 0), HV_EFORMAT);
    n++;
  }
  fclose(f);
  return n;
}
static void test_hostile_table(void **s) {
  (void)s;
  assert_true(hostile_table(D "bad/msh_errors.txt") >= 39);
  assert_true(hostile_table(D "bad/msh40_errors.txt") >= 20); /* tools/make_bad_msh.py, MSH 4.0 */
}

static void put32(char **p, int32_t v);
static void put64(char **p, uint64_t v);
static void putd(char **p, double v);

/* the reader on bytes in memory (no file: thousands of cases stay fast) */
static int read_bytes(const char *b, size_t n, hv_mesh *m, char *err, size_t errlen) {
  char *c = malloc(n + 1);
  int rc;
  assert_non_null(c);
  memcpy(c, b, n); c[n] = 0;
  rc = hv__read_msh_buf("mem.msh", c, n, m, err, errlen, HV__MSH_SEG, NULL);
  free(c);
  return rc;
}

/* every prefix of the small binary files (little- and big-endian) fails with
 * "file:line: message"; a change to any byte of their first 300 fails or
 * reads (ASan and UBSan check the rest in `make SAN=1 test`) */
static void test_truncated_binary_small(void **s) {
  static const char *f[] = {D "bad/sk-v41b-big-types.msh", D "bad/sk-v41b-big-types-be.msh", D "bad/sk-v22b-big-types.msh",
                            D "bad/ok-v41b-sparse-tags.msh", D "box-tet10-v22-bin.msh", D "msh40/box-tet4-v40-bin.msh",
                            D "msh40/cube-hex27-v40-bin.msh"};
  size_t i, n, cut;
  (void)s;
  for (i = 0; i < sizeof f / sizeof *f; i++) {
    char *b = slurp(f[i], &n), err[512];
    hv_mesh m;
    assert_int_equal(read_bytes(b, n, &m, err, sizeof err), 0);
    hv_mesh_free(&m);
    for (cut = 0; cut + 1 < n; cut += n > 4000 ? 7 : 1) { /* n - 1: all but the last newline */
      assert_int_equal(read_bytes(b, cut, &m, err, sizeof err), HV_EFORMAT);
      assert_true(strncmp(err, "mem.msh:", 8) == 0);
    }
    for (cut = 0; cut < n && cut < 300; cut++) { /* the headers: counts, types, the first tags */
      int k;
      for (k = 0; k < 3; k++) {
        char o = b[cut];
        int rc;
        b[cut] = k == 0 ? (char)0xff : k == 1 ? (char)0x7f : (char)(o ^ 0x40);
        rc = read_bytes(b, n, &m, err, sizeof err);
        b[cut] = o;
        assert_true(rc == 0 || rc == HV_EFORMAT);
        if (!rc) hv_mesh_free(&m);
      }
    }
    free(b);
  }
}

/* a second binary node block of 2^64 - 1 nodes followed by 160 kB of data:
 * total + count wrapped to 0 and the reader wrote the data past its arrays
 * (SIGSEGV in the release build); now refused at the block */
static void test_node_block_wrap(void **s) {
  size_t cap = 200000, n, i;
  char *b = malloc(cap), *p = b, err[512];
  hv_mesh m;
  (void)s;
  assert_non_null(b);
  p += sprintf(p, "$MeshFormat\n4.1 1 8\n");
  put32(&p, 1);
  p += sprintf(p, "\n$EndMeshFormat\n$Nodes\n");
  put64(&p, 2); put64(&p, 4); put64(&p, 1); put64(&p, 4);
  put32(&p, 3); put32(&p, 1); put32(&p, 0); put64(&p, 1); put64(&p, 1); putd(&p, 0); putd(&p, 0); putd(&p, 0);
  put32(&p, 3); put32(&p, 1); put32(&p, 0); put64(&p, UINT64_MAX);
  for (i = 0; i < 20000; i++) put64(&p, i + 2);
  p += sprintf(p, "\n$EndNodes\n");
  n = (size_t)(p - b);
  assert_int_equal(read_bytes(b, n, &m, err, sizeof err), HV_EFORMAT);
  if (!strstr(err, "mem.msh:6: node blocks hold more nodes than the 4 announced")) { print_error("%s\n", err); fail(); }
  free(b);
}

/* elements of more than 128 nodes (Gmsh hexahedra of 216 and 1000 nodes) are
 * kept with their nodes and skipped as unsupported, in all encodings, beside a
 * hex125 (supported) */
static void test_big_types(void **s) {
  static const char *f[] = {D "bad/sk-v41b-big-types.msh", D "bad/sk-v41b-big-types-be.msh"};
  hv_mesh m, m2;
  char err[512];
  size_t i;
  (void)s;
  assert_int_equal(hv_read_msh(D "bad/sk-v22-big-types.msh", &m, err, sizeof err), 0);
  assert_int_equal(m.nelem, 4); assert_int_equal(m.nnodes, 1004); assert_int_equal(m.dim, 3);
  assert_int_equal(m.gmsh_type[1], 93); assert_int_equal(m.gmsh_type[2], 98); assert_int_equal(m.gmsh_type[3], 94);
  assert_int_equal(m.conn_ptr[2] - m.conn_ptr[1], 125);
  assert_int_equal(m.conn_ptr[3] - m.conn_ptr[2], 1000);
  assert_int_equal(m.conn_ptr[4] - m.conn_ptr[3], 216);
  assert_int_equal(m.conn[m.conn_ptr[2] + 999], 1003);
  assert_int_equal(hv_mesh_skip_reason(&m, 0), 0);
  assert_int_equal(hv_mesh_skip_reason(&m, 1), 0); /* hex125: supported since issue 9 */
  for (i = 2; i < 4; i++) assert_int_equal(hv_mesh_skip_reason(&m, i), HV_SKIP_UNSUPPORTED);
  assert_int_equal(hv_read_msh(D "bad/sk-v22b-big-types.msh", &m2, err, sizeof err), 0);
  assert_int_equal(m2.nelem, 3);
  assert_int_equal(m2.gmsh_type[1], 98); assert_int_equal(m2.gmsh_type[2], 93);
  assert_true(memcmp(m.conn + m.conn_ptr[2], m2.conn + m2.conn_ptr[1], 1000 * sizeof(size_t)) == 0);
  assert_true(memcmp(m.xyz, m2.xyz, 3 * 1004 * sizeof(double)) == 0);
  hv_mesh_free(&m2);
  hv_mesh_free(&m);
  for (i = 0; i < 2; i++) {
    hv_mesh *p = i ? &m2 : &m;
    assert_int_equal(hv_read_msh(f[i], p, err, sizeof err), 0);
    assert_int_equal(p->nelem, 5);
    assert_int_equal(p->gmsh_type[2], 98); assert_int_equal(p->gmsh_type[3], 98);
    assert_int_equal(p->tag[3], 5);
    assert_int_equal(p->conn_ptr[4] - p->conn_ptr[3], 1000);
    assert_true(p->xyz[3 * 3 + 2] == 1.0 && p->xyz[3 * 1003] == 1.0);
  }
  identical(&m, &m2); /* little- and big-endian */
  hv_mesh_free(&m); hv_mesh_free(&m2);
  both_ways(D "bad/sk-v22-big-types.msh", 1);
  assert_int_equal(both_ways(D "bad/sk-v22-big-types.msh", HV__MSH_SEG), 2);
}

/* node tags up to 2^64 - 1 are mapped by sorting, not by a table of that size */
static void test_sparse_tags(void **s) {
  hv_mesh m;
  char err[512];
  (void)s;
  assert_int_equal(hv_read_msh(D "bad/ok-v41b-sparse-tags.msh", &m, err, sizeof err), 0);
  assert_int_equal(m.nnodes, 4); assert_int_equal(m.nelem, 1);
  assert_int_equal(m.conn[0], 0); assert_int_equal(m.conn[1], 1); assert_int_equal(m.conn[2], 2);
  assert_int_equal(m.conn[3], 3);
  hv_mesh_free(&m);
}

/* the arguments: no mesh is HV_EINVAL; err may be NULL or of length 0 */
static void test_arguments(void **s) {
  hv_mesh m;
  char err[64] = "x";
  (void)s;
  assert_int_equal(hv_read_msh(D "bad/ok-v22.msh", NULL, err, sizeof err), HV_EINVAL);
  assert_int_equal(hv_read_msh(NULL, &m, err, sizeof err), HV_EINVAL);
  assert_int_equal(hv_read_msh(D "bad/ok-v22.msh", &m, NULL, 0), 0);
  hv_mesh_free(&m);
  assert_int_equal(hv_read_msh(D "bad/nonnumeric.msh", &m, NULL, 0), HV_EFORMAT);
  assert_int_equal(hv_read_msh(D "bad/nonnumeric.msh", &m, err, 1), HV_EFORMAT);
  assert_int_equal(err[0], 0);
  assert_int_equal(hv_read_msh(D "bad/nonnumeric.msh", &m, err, sizeof err), HV_EFORMAT); /* truncated message */
  assert_int_equal(strlen(err), sizeof err - 1);
}

/* sections in other orders: $Elements before $Nodes reads the same mesh;
 * no elements and no nodes is an empty mesh */
static void test_section_order(void **s) {
  const char *tmp = "build/order.msh";
  static const char *nodes = "$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n7 0 0 1\n$EndNodes\n",
                    *elems = "$Elements\n2\n1 4 2 0 1 1 2 3 7\n2 2 2 0 1 1 2 3\n$EndElements\n";
  char buf[512], err[512];
  hv_mesh a, b;
  int n;
  (void)s;
  n = snprintf(buf, sizeof buf, "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Comments\n$Nodes\n$EndComments\n%s%s", elems, nodes);
  spit(tmp, buf, (size_t)n);
  assert_int_equal(hv_read_msh(tmp, &a, err, sizeof err), 0);
  assert_int_equal(hv_read_msh(D "bad/ok-v22.msh", &b, err, sizeof err), 0);
  identical(&a, &b);
  hv_mesh_free(&a); hv_mesh_free(&b);
  assert_int_equal(both_ways(tmp, 1), 2);
  n = snprintf(buf, sizeof buf, "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n0 0 0 0\n$EndNodes\n$Elements\n0 0 0 0\n$EndElements\n");
  spit(tmp, buf, (size_t)n);
  assert_int_equal(hv_read_msh(tmp, &a, err, sizeof err), 0);
  assert_int_equal(a.nnodes, 0); assert_int_equal(a.nelem, 0); assert_non_null(a.conn_ptr);
  hv_mesh_free(&a);
  assert_int_equal(both_ways(tmp, 1), 2);
  /* elements before nodes, of a type without nodes (133), no node at all: the
   * parallel path took xyz + 3 j of a NULL xyz, the token parser conn + 0 of a
   * NULL conn (UB that clang's -fsanitize=undefined reports) */
  n = snprintf(buf, sizeof buf, "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Elements\n2\n1 133 0\n2 133 0\n$EndElements\n"
               "$Nodes\n0\n$EndNodes\n");
  spit(tmp, buf, (size_t)n);
  assert_int_equal(both_ways(tmp, 1), 2);
  assert_int_equal(hv__read_msh(tmp, &a, err, sizeof err, 0, NULL), 0);
  assert_int_equal(a.nelem, 2); assert_int_equal(a.conn_ptr[2], 0); assert_non_null(a.conn);
  assert_int_equal(hv_mesh_skip_reason(&a, 1), HV_SKIP_UNSUPPORTED);
  hv_mesh_free(&a);
  remove(tmp);
}

/* binary 4.1, 4.0 and 2.2 files large enough for the parallel bulk loops (tet10
 * elements on a lattice of nodes, tags shuffled): the same mesh on 1 and 2
 * threads, the same as the ASCII file of the same data, and the same message
 * for a bad node number found by either thread */
static void put32(char **p, int32_t v) { memcpy(*p, &v, 4); *p += 4; }
static void put64(char **p, uint64_t v) { memcpy(*p, &v, 8); *p += 8; }
static void putd(char **p, double v) { memcpy(*p, &v, 8); *p += 8; }
static size_t make_big(char *b, int version, int binary, size_t nn, size_t ne, long bad) {
  char *p = b;
  size_t i, k;
  p += sprintf(p, "$MeshFormat\n%s %d 8\n", version == 41 ? "4.1" : version == 40 ? "4" : "2.2", binary);
  if (binary) { put32(&p, 1); *p++ = '\n'; }
  p += sprintf(p, "$EndMeshFormat\n$Nodes\n");
  if (version == 41) {
    if (binary) { put64(&p, 2); put64(&p, nn); put64(&p, 1); put64(&p, 3 * nn); }
    else p += sprintf(p, "2 %zu 1 %zu\n", nn, 3 * nn);
  } else if (version == 40) {
    if (binary) { put64(&p, 2); put64(&p, nn); }
    else p += sprintf(p, "2 %zu\n", nn);
  } else p += sprintf(p, "%zu\n", nn);
  for (k = 0; k < 2; k++) {
    size_t a = k ? nn / 3 : 0, z = k ? nn : nn / 3;
    if (version == 41) {
      if (binary) { put32(&p, 3); put32(&p, 1); put32(&p, 0); put64(&p, z - a); }
      else p += sprintf(p, "3 1 0 %zu\n", z - a);
      for (i = a; i < z; i++) {
        if (binary) put64(&p, 3 * (nn - i));
        else p += sprintf(p, "%zu\n", 3 * (nn - i));
      }
    } else if (version == 40) { /* tag, dimension, parametric, count */
      if (binary) { put32(&p, 1); put32(&p, 3); put32(&p, 0); put64(&p, z - a); }
      else p += sprintf(p, "1 3 0 %zu\n", z - a);
    }
    for (i = a; i < z; i++) {
      double x = (double)(i % 97) * 0.25, y = (double)((i / 97) % 89) * 0.5, zz = (double)i * 0x1p-20;
      if (version != 41 && binary) { put32(&p, (int32_t)(3 * (nn - i))); putd(&p, x); putd(&p, y); putd(&p, zz); }
      else if (version != 41) p += sprintf(p, "%zu %.17g %.17g %.17g\n", 3 * (nn - i), x, y, zz);
      else if (binary) { putd(&p, x); putd(&p, y); putd(&p, zz); }
      else p += sprintf(p, "%.17g %.17g %.17g\n", x, y, zz);
    }
  }
  if (binary) *p++ = '\n';
  p += sprintf(p, "$EndNodes\n$Elements\n");
  if (version == 41) {
    if (binary) { put64(&p, 1); put64(&p, ne); put64(&p, 1); put64(&p, ne); put32(&p, 3); put32(&p, 1); put32(&p, 11); put64(&p, ne); }
    else p += sprintf(p, "1 %zu 1 %zu\n3 1 11 %zu\n", ne, ne, ne);
  } else if (version == 40) {
    if (binary) { put64(&p, 1); put64(&p, ne); put32(&p, 1); put32(&p, 3); put32(&p, 11); put64(&p, ne); }
    else p += sprintf(p, "1 %zu\n1 3 11 %zu\n", ne, ne);
  } else {
    p += sprintf(p, "%zu\n", ne);
    if (binary) { put32(&p, 11); put32(&p, (int32_t)ne); put32(&p, 2); }
  }
  for (i = 0; i < ne; i++) {
    if (version == 22 && !binary) p += sprintf(p, "%zu 11 2 0 1", i + 1);
    else if (version == 22) { put32(&p, (int32_t)(i + 1)); put32(&p, 0); put32(&p, 1); }
    else if (version == 40 && binary) put32(&p, (int32_t)(i + 1));
    else if (binary) put64(&p, i + 1);
    else p += sprintf(p, "%zu", i + 1);
    for (k = 0; k < 10; k++) {
      size_t t = 3 * (nn - (i * 7 + k * 13) % nn);
      long v = (long)i == bad && k == 5 ? -4 : (long)t;
      if (binary && version != 41) put32(&p, (int32_t)v);
      else if (binary) put64(&p, (uint64_t)v);
      else p += sprintf(p, " %ld", v);
    }
    if (!binary) *p++ = '\n';
  }
  if (binary) *p++ = '\n';
  p += sprintf(p, "$EndElements\n");
  return (size_t)(p - b);
}

static void read_threads(const char *path, int nt, hv_mesh *m, int want, const char *msg) {
  char err[512];
  int rc;
#ifdef _OPENMP
  omp_set_num_threads(nt);
#else
  (void)nt;
#endif
  rc = hv_read_msh(path, m, err, sizeof err);
#ifdef _OPENMP
  omp_set_num_threads(omp_get_num_procs());
#endif
  if (rc != want || (msg && !strstr(err, msg))) { print_error("%s on %d threads: %d '%s'\n", path, nt, rc, err); fail(); }
}

static void test_binary_threads(void **s) {
  const char *tmp = "build/bigbin.msh", *tmpa = "build/bigascii.msh";
  size_t nn = 120000, ne = 90000, n;
  char *b = malloc(200 << 20);
  int v, t;
  (void)s;
  assert_non_null(b);
  for (v = 0; v < 3; v++) {
    int version = v == 2 ? 40 : v ? 41 : 22;
    hv_mesh m[3], ma;
    n = make_big(b, version, 1, nn, ne, -1);
    spit(tmp, b, n);
    n = make_big(b, version, 0, nn, ne, -1);
    spit(tmpa, b, n);
    for (t = 0; t < 2; t++) read_threads(tmp, t + 1, &m[t], 0, NULL);
    read_threads(tmpa, 2, &ma, 0, NULL);
    assert_int_equal(m[0].nnodes, nn); assert_int_equal(m[0].nelem, ne);
    assert_int_equal(m[0].conn[0], 0); /* tag 3 nn, the first node */
    identical(&m[0], &m[1]);
    identical(&m[0], &ma);
    hv_mesh_free(&m[0]); hv_mesh_free(&m[1]); hv_mesh_free(&ma);
    if (v != 1) { /* a negative node number in the second half: reported by whichever thread finds it */
      n = make_big(b, version, 1, nn, ne, 70000);
      spit(tmp, b, n);
      for (t = 0; t < 2; t++) read_threads(tmp, t + 1, &m[2], HV_EFORMAT, "negative node number -4");
    }
  }
  free(b);
  remove(tmp); remove(tmpa);
}

int main(void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(test_parse_double),
    cmocka_unit_test(test_four_encodings),
    cmocka_unit_test(test_v40_twins),
    cmocka_unit_test(test_v40_corpus_twin),
    cmocka_unit_test(test_small_files),
    cmocka_unit_test(test_malformed),
    cmocka_unit_test(test_truncated_binary),
    cmocka_unit_test(test_fast_path_files),
    cmocka_unit_test(test_fast_path_layouts),
    cmocka_unit_test(test_fast_path_headers),
    cmocka_unit_test(test_fast_path_numbers),
    cmocka_unit_test(test_large_undefined_node),
    cmocka_unit_test(test_fast_path_mutations),
    cmocka_unit_test(test_hostile_table),
    cmocka_unit_test(test_truncated_binary_small),
    cmocka_unit_test(test_node_block_wrap),
    cmocka_unit_test(test_big_types),
    cmocka_unit_test(test_sparse_tags),
    cmocka_unit_test(test_arguments),
    cmocka_unit_test(test_section_order),
    cmocka_unit_test(test_binary_threads),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
