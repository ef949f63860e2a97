/* The VTK reader: argument checks; files that must be read (compressor
 * attribute over ascii data, UInt64 headers, base64 in two streams, NaN,
 * Lagrange counts of orders hovalid skips); linear time on many DataArrays;
 * every prefix and random edits of good files read or refused with
 * "file:line: message" (run under ASan + UBSan by make SAN=1 test).
 * The hostile files themselves are in tests/data/bad/vtk_errors.txt. */
#define _POSIX_C_SOURCE 200809L
#include "testutil.h"
#include <time.h>

#define D "tests/data/"

static void same_mesh(const hv_mesh *a, const hv_mesh *b) {
  size_t i;
  assert_int_equal(a->nnodes, b->nnodes);
  assert_int_equal(a->nelem, b->nelem);
  assert_int_equal(a->dim, b->dim);
  assert_int_equal(a->conn_ptr[a->nelem], b->conn_ptr[b->nelem]);
  assert_true(!memcmp(a->xyz, b->xyz, sizeof(double) * 3 * a->nnodes));
  assert_true(!memcmp(a->gmsh_type, b->gmsh_type, sizeof(int) * a->nelem));
  assert_true(!memcmp(a->conn_ptr, b->conn_ptr, sizeof(size_t) * (a->nelem + 1)));
  assert_true(!memcmp(a->conn, b->conn, sizeof(size_t) * a->conn_ptr[a->nelem]));
  for (i = 0; i < a->nelem; i++) assert_int_equal(a->tag[i], b->tag[i]);
}

static void read_ok(const char *path, hv_mesh *m) {
  char err[256];
  int rc = hv_read_vtk(path, m, err, sizeof err);
  if (rc) print_error("%s\n", err);
  assert_int_equal(rc, 0);
}

static void test_args(void **s) {
  hv_mesh m;
  char err[128];
  (void)s;
  assert_int_equal(hv_read_vtk(NULL, &m, err, sizeof err), HV_EINVAL);
  assert_int_equal(hv_read_vtk(D "bad/ok-vtk-legacy-tet.vtk", NULL, err, sizeof err), HV_EINVAL);
  assert_int_equal(hv_read_vtk(D "bad/vtk-tet5.vtu", &m, NULL, 0), HV_EFORMAT);
  assert_int_equal(hv_read_vtk(D "bad/vtk-tet5.vtu", &m, err, 0), HV_EFORMAT);
  assert_int_equal(hv_read_vtk(D "bad/vtk-tet5.vtu", &m, err, 8), HV_EFORMAT); /* cut, still terminated */
  assert_int_equal(strlen(err), 7);
  assert_int_equal(hv_read_vtk(D "bad/ok-vtk-legacy-tet.vtk", &m, NULL, 0), 0);
  assert_int_equal(m.nelem, 1);
  assert_int_equal(m.gmsh_type[0], 4);
  hv_mesh_free(&m);
}

/* the same mesh as the file it was made from (tools/make_bad_vtk.py) */
static void test_same_as_source(void **s) {
  static const char *pairs[][2] = {
    {D "vtk/lagrange-tet-p2-ascii.vtu", D "bad/ok-vtk-ascii-compressor.vtu"},
    {D "vtk/lagrange-tet-p2-bin.vtu", D "bad/ok-vtk-uint64.vtu"},
    {D "vtk/lagrange-tet-p2-bin.vtu", D "bad/ok-vtk-b64-two-streams.vtu"}};
  size_t i;
  (void)s;
  for (i = 0; i < sizeof pairs / sizeof pairs[0]; i++) {
    hv_mesh a, b;
    read_ok(pairs[i][0], &a);
    read_ok(pairs[i][1], &b);
    same_mesh(&a, &b);
    hv_mesh_free(&a); hv_mesh_free(&b);
  }
}

/* Files of XML version < 2.1 and legacy < 5.1 number Lagrange and Bezier
 * hexahedra as VTK 8 did, and VTK's readers convert them
 * (vtkUpdateCellsV8toV9; vtkHigherOrderHexahedron::NodeNumberingMappingFromVTK8To9
 * gives, for degree 2, VTK 9's points 18 and 19 = VTK 8's 19 and 18): copies
 * of 2.3 / 5.1 files with only the version edited read to the same mesh with
 * those two points of every hexahedron swapped; 2.1 and later do not. */
static void edited_copy(const char *src, const char *dst, const char *from, const char *to) {
  FILE *f = fopen(src, "rb"), *g;
  static char buf[1 << 20];
  size_t n;
  char *at;
  assert_non_null(f);
  n = fread(buf, 1, sizeof buf - 1, f);
  fclose(f);
  buf[n] = 0;
  at = strstr(buf, from);
  assert_non_null(at);
  assert_non_null(g = fopen(dst, "wb"));
  fwrite(buf, 1, (size_t)(at - buf), g);
  fputs(to, g);
  fwrite(at + strlen(from), 1, n - (size_t)(at - buf) - strlen(from), g);
  fclose(g);
}

static void test_vtk8_hexes(void **s) {
  static const struct { const char *src, *from, *to; int vtk, swapped; } C[] = {
    {D "vtk/lagrange-hex-p2-ascii.vtu", "version=\"2.3\"", "version=\"1.0\"", 72, 1},
    {D "vtk/lagrange-hex-p2-ascii.vtu", "version=\"2.3\"", "version=\"2.0\"", 72, 1},
    {D "vtk/lagrange-hex-p2-ascii.vtu", "version=\"2.3\"", "", 72, 1}, /* no version: 0.0 */
    {D "vtk/lagrange-hex-p2-ascii.vtu", "version=\"2.3\"", "version=\"2.1\"", 72, 0},
    {D "vtk/bezier-hex-p2-ascii.vtu", "version=\"2.3\"", "version=\"0.1\"", 79, 1},
    {D "vtk/enc-legacy-ascii-lagrange-hex-p2-bin.vtk", "Version 5.1", "Version 4.2", 72, 1},
    {D "vtk/enc-legacy-ascii-lagrange-hex-p2-bin.vtk", "Version 5.1", "Version 5.2", 72, 0}};
  size_t i, e;
  int perm[27], gt, basis, k;
  (void)s;
  for (i = 0; i < sizeof C / sizeof C[0]; i++) {
    hv_mesh a, b;
    const char *dst = strstr(C[i].src, ".vtk") ? "build/test_vtk8.vtk" : "build/test_vtk8.vtu";
    assert_int_equal(hv_vtk_cell_type(C[i].vtk, 27, &gt, &basis, perm), 0);
    edited_copy(C[i].src, dst, C[i].from, C[i].to);
    read_ok(C[i].src, &a);
    read_ok(dst, &b);
    assert_int_equal(a.nelem, b.nelem);
    assert_true(a.nelem > 0);
    for (e = 0; e < a.nelem; e++) {
      const size_t *ca = a.conn + a.conn_ptr[e], *cb = b.conn + b.conn_ptr[e];
      assert_int_equal(a.gmsh_type[e], gt);
      for (k = 0; k < 27; k++) {
        int j = C[i].swapped && (k == 18 || k == 19) ? 37 - k : k; /* VTK 9 point k = VTK 8 point j */
        assert_int_equal(cb[perm[k]], ca[perm[j]]);
      }
    }
    hv_mesh_free(&a); hv_mesh_free(&b);
  }
}

/* the same mesh down to weights and bases (coordinates: within rel, 0 for
 * bit for bit), and the same verdict for every element */
static void same_mesh_and_verdicts(const hv_mesh *a, const hv_mesh *b, double rel) {
  hv_context *ctx;
  hv_result *ra, *rb;
  size_t i;
  if (rel > 0) {
    hv_mesh c = *b;
    for (i = 0; i < 3 * a->nnodes; i++) assert_close(b->xyz[i], a->xyz[i], rel);
    c.xyz = a->xyz;
    same_mesh(a, &c);
  } else {
    same_mesh(a, b);
  }
  assert_int_equal(a->planar, b->planar);
  assert_int_equal(!a->weights, !b->weights);
  if (a->weights) assert_true(!memcmp(a->weights, b->weights, sizeof(double) * a->nnodes));
  assert_int_equal(!a->basis, !b->basis);
  if (a->basis) assert_true(!memcmp(a->basis, b->basis, sizeof(int) * a->nelem));
  ra = calloc(a->nelem + 1, sizeof *ra); rb = calloc(a->nelem + 1, sizeof *rb);
  assert_non_null(ra); assert_non_null(rb);
  assert_int_equal(hv_context_new(&ctx), 0);
  assert_int_equal(hv_certify_mesh(ctx, a, NULL, 1, ra), 0);
  assert_int_equal(hv_certify_mesh(ctx, b, NULL, 1, rb), 0);
  for (i = 0; i < a->nelem; i++) {
    assert_int_equal(ra[i].verdict, rb[i].verdict);
    assert_int_equal(ra[i].status, rb[i].status);
  }
  hv_context_free(ctx);
  free(ra); free(rb);
}

/* Every file of tests/data/vtk/variants_pairs.txt (tools/make_vtk_variants.py:
 * VTK's writers, zlib-compressed inline, appended raw and base64, UInt64
 * headers, legacy binary in both layouts, legacy ASCII in the 5.1 layout)
 * reads to the mesh of the uncompressed file it was written from. */
static void test_variants(void **s) {
  FILE *f = fopen(D "vtk/variants_pairs.txt", "r");
  char line[512], a[256], b[256];
  int n = 0;
  (void)s;
  assert_non_null(f);
  while (fgets(line, sizeof line, f)) {
    char pa[300], pb[300];
    hv_mesh ma, mb;
    if (line[0] == '#' || sscanf(line, "%255s %255s", a, b) != 2) continue;
#ifndef HV_HAVE_ZLIB
    if (strstr(b, "zlib")) continue;
#endif
    snprintf(pa, sizeof pa, D "vtk/%s", a); snprintf(pb, sizeof pb, D "vtk/%s", b);
    read_ok(pa, &ma);
    read_ok(pb, &mb);
    /* VTK's legacy ASCII writer prints 11 significant digits */
    same_mesh_and_verdicts(&ma, &mb, strstr(b, "legacy-ascii") ? 1e-9 : 0);
    hv_mesh_free(&ma); hv_mesh_free(&mb);
    n++;
  }
  fclose(f);
  assert_true(n >= 30);
}

/* the one tetrahedron of tools/make_bad_vtk.py in other encodings: appended
 * arrays whose offsets go back, base64 zlib appended, legacy binary with
 * float points, METADATA and CELL_DATA after the cells */
static void test_one_tet_encodings(void **s) {
  static const char *files[] = {
    D "bad/ok-vtk-app-backwards.vtu",
#ifdef HV_HAVE_ZLIB
    D "bad/ok-vtk-app-b64-zlib-u64.vtu",
#endif
    D "bad/ok-vtk-legacy-bin-tail.vtk", D "bad/ok-vtk-legacy-bin-meta.vtk", D "bad/ok-vtk-legacy42-bin-float.vtk"};
  hv_mesh ref;
  size_t i;
  (void)s;
  read_ok(D "bad/ok-vtk-legacy-tet.vtk", &ref);
  for (i = 0; i < sizeof files / sizeof files[0]; i++) {
    hv_mesh m;
    read_ok(files[i], &m);
    same_mesh_and_verdicts(&ref, &m, 0);
    hv_mesh_free(&m);
  }
  hv_mesh_free(&ref);
}

/* NaN coordinates are read; the element is undecided (non-finite), never valid */
static void test_nan(void **s) {
  hv_mesh m;
  hv_context *ctx;
  hv_result r;
  (void)s;
  read_ok(D "bad/ok-vtk-nan.vtu", &m);
  assert_true(isnan(m.xyz[3]));
  assert_int_equal(hv_context_new(&ctx), 0);
  assert_int_equal(hv_certify_mesh(ctx, &m, NULL, 1, &r), 0);
  assert_int_equal(r.verdict, HV_UNDECIDED);
  assert_int_equal(r.status, HV_ST_NONFINITE);
  hv_context_free(ctx);
  hv_mesh_free(&m);
}

/* 21-point (order 5) and 7-point Lagrange triangles: the first is Gmsh's
 * tri21 since issue 9; the second a valid count of no order hovalid
 * certifies, kept as a skipped VTK cell */
static void test_skipped_orders(void **s) {
  hv_mesh m;
  (void)s;
  read_ok(D "bad/ok-vtk-lagrange-skipped.vtu", &m);
  assert_int_equal(m.nelem, 2);
  assert_int_equal(m.gmsh_type[0], 25);
  assert_int_equal(m.gmsh_type[1], -69);
  assert_int_equal(m.conn_ptr[1], 21);
  assert_int_equal(m.conn_ptr[2], 28);
  hv_mesh_free(&m);
}

static double now(void) {
  struct timespec t;
  timespec_get(&t, TIME_UTC);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static const char *ONE_TET =
  "<VTKFile type=\"UnstructuredGrid\">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\"4\" NumberOfCells=\"1\">\n"
  "<PointData RationalWeights=\"W\">\n%s<DataArray type=\"Float64\" Name=\"W\">1 1 1 1</DataArray>\n</PointData>\n"
  "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\">0 0 0 1 0 0 0 1 0 0 0 1</DataArray></Points>\n"
  "<Cells>\n%s<DataArray type=\"Int32\" Name=\"connectivity\">0 1 2 3</DataArray>\n"
  "<DataArray type=\"Int32\" Name=\"offsets\">4</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\">10</DataArray>\n"
  "</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";

/* Many unnamed DataArrays before the named ones took quadratic time (each
 * attribute search ran to the end of the file): 128 000 took over 20 s. */
static void test_many_arrays_linear(void **s) {
  const char *one = "<DataArray type=\"Int32\" format=\"ascii\">0</DataArray>\n";
  size_t k = 200000, l1 = strlen(one), i, n;
  char *arrays = malloc(k * l1 + 1), *buf;
  hv_mesh m;
  char err[256];
  double t0;
  int rc;
  (void)s;
  assert_non_null(arrays);
  for (i = 0; i < k; i++) memcpy(arrays + i * l1, one, l1);
  arrays[k * l1] = 0;
  n = strlen(ONE_TET) + 2 * k * l1;
  buf = malloc(n + 1);
  assert_non_null(buf);
  snprintf(buf, n + 1, ONE_TET, arrays, arrays);
  t0 = now();
  rc = hv__read_vtk_buf("many.vtu", buf, strlen(buf), &m, err, sizeof err);
  if (rc) print_error("%s\n", err);
  assert_int_equal(rc, 0);
  assert_int_equal(m.nelem, 1);
  assert_non_null(m.weights);
  assert_true(now() - t0 < 5.0); /* about 0.1 s (1 s under ASan); quadratic: minutes */
  hv_mesh_free(&m);
  free(buf); free(arrays);
}

/* Empty-element tags ("<PointData/>", "<DataArray .../>"): the attribute
 * search of such a tag ran past its "/" and failed there through a vr_t
 * without a buffer (fuzz_vtk under clang's UBSan: "applying zero offset to
 * null pointer" in line_of, on tests/data/bad/vtk-app-no-offset.vtu; GCC's
 * UBSan does not report it).  The file reads, or is refused with its line. */
static void test_empty_element_tags(void **s) {
  static const char *const doc[] = {
    "<VTKFile type=\"UnstructuredGrid\">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\"4\" NumberOfCells=\"1\">\n"
    "<PointData/>\n<CellData/>\n"
    "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\">0 0 0 1 0 0 0 1 0 0 0 1</DataArray></Points>\n"
    "<Cells>\n<DataArray type=\"Int32\" Name=\"connectivity\">0 1 2 3</DataArray>\n"
    "<DataArray type=\"Int32\" Name=\"offsets\">4</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\">10</DataArray>\n"
    "</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n",
    "<VTKFile type=\"UnstructuredGrid\">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\"4\" NumberOfCells=\"1\">\n"
    "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"appended\"/></Points>\n"
    "</Piece>\n</UnstructuredGrid>\n<AppendedData encoding=\"raw\">_</AppendedData>\n</VTKFile>\n"};
  hv_mesh m;
  char err[256], buf[1024];
  int rc;
  (void)s;
  snprintf(buf, sizeof buf, "%s", doc[0]);
  rc = hv__read_vtk_buf("empty.vtu", buf, strlen(buf), &m, err, sizeof err);
  if (rc) print_error("%s\n", err);
  assert_int_equal(rc, 0);
  assert_int_equal(m.nelem, 1);
  hv_mesh_free(&m);
  snprintf(buf, sizeof buf, "%s", doc[1]);
  rc = hv__read_vtk_buf("empty.vtu", buf, strlen(buf), &m, err, sizeof err);
  assert_int_equal(rc, HV_EFORMAT);
  assert_non_null(strstr(err, "empty.vtu:4: appended Points DataArray without offset"));
}

/* every prefix (from a stride on) and random one-byte edits of a good file:
 * read, or refused as "name:line: ..." with HV_EFORMAT; nothing else */
static void check_edits(const char *path, size_t stride, int nedit) {
  char *src, *buf, err[256];
  size_t len, n, i;
  hv_mesh m;
  static const char edits[] = "<>/=\"' \n0-9e.A+x\0";
  assert_int_equal(hv__load_file(path, &src, &len, err, sizeof err), 0);
  buf = malloc(len + 1);
  assert_non_null(buf);
  for (n = 0; n < len; n += n < 512 ? 1 : stride) {
    int rc;
    memcpy(buf, src, n); buf[n] = 0;
    rc = hv__read_vtk_buf("x", buf, n, &m, err, sizeof err);
    if (rc) { assert_int_equal(rc, HV_EFORMAT); assert_true(!strncmp(err, "x:", 2)); }
    hv_mesh_free(&m);
  }
  for (i = 0; i < (size_t)nedit; i++) {
    int rc;
    memcpy(buf, src, len + 1);
    buf[rng_u64() % len] = edits[rng_u64() % (sizeof edits - 1)];
    rc = hv__read_vtk_buf("x", buf, len, &m, err, sizeof err);
    if (rc) { assert_int_equal(rc, HV_EFORMAT); assert_true(!strncmp(err, "x:", 2)); }
    hv_mesh_free(&m);
  }
  free(buf); free(src);
}

/* hv_vtk_cell_type: the reader's table, public (the Python package's node_order="vtk") */
static void test_vtk_cell_type(void **s) {
  int g = -1, b = -1, perm[64], k, t, n, seen[64];
  (void)s;
  assert_int_equal(hv_vtk_cell_type(24, 10, &g, &b, perm), 0); /* quadratic tetra: 8 and 9 swap */
  assert_int_equal(g, 11);
  assert_int_equal(b, HV_LAGRANGE);
  for (k = 0; k < 10; k++) assert_int_equal(perm[k], k == 8 ? 9 : k == 9 ? 8 : k);
  assert_int_equal(hv_vtk_cell_type(78, 10, &g, &b, NULL), 0); /* Bezier tetra */
  assert_int_equal(g, 11);
  assert_int_equal(b, HV_BEZIER);
  assert_int_equal(hv_vtk_cell_type(29, 27, &g, NULL, perm), 0); /* triquadratic hex */
  assert_int_equal(g, 12);
  assert_int_equal(perm[8], 8); assert_int_equal(perm[9], 11); assert_int_equal(perm[26], 26);
  assert_int_equal(hv_vtk_cell_type(14, 5, &g, NULL, NULL), 0);
  assert_int_equal(g, 7);
  assert_int_equal(hv_vtk_cell_type(24, 0, &g, &b, perm), HV_EINVAL);
  assert_int_equal(hv_vtk_cell_type(24, 11, &g, &b, perm), HV_EUNSUPPORTED);
  assert_int_equal(hv_vtk_cell_type(71, 1000, NULL, NULL, NULL), HV_EUNSUPPORTED);
  assert_int_equal(hv_vtk_cell_type(3, 2, &g, &b, perm), HV_EUNSUPPORTED); /* a line: skipped */
  assert_int_equal(hv_vtk_cell_type(999, 4, &g, &b, perm), HV_EUNSUPPORTED);
  /* every type the table has gives a permutation of 0..npts-1 and its Gmsh type's count */
  for (t = 1; t <= 81; t++)
    for (n = 1; n <= 64; n++) {
      int nn = 0;
      if (hv_vtk_cell_type(t, n, &g, &b, perm)) continue;
      assert_int_equal(hv_gmsh_type_info(g, NULL, &nn, NULL), 0);
      assert_int_equal(nn, n);
      memset(seen, 0, sizeof seen);
      for (k = 0; k < n; k++) { assert_true(perm[k] >= 0 && perm[k] < n); seen[perm[k]]++; }
      for (k = 0; k < n; k++) assert_int_equal(seen[k], 1);
    }
}

static void test_prefixes_and_edits(void **s) {
  (void)s;
  check_edits(D "bad/ok-vtk-legacy-tet.vtk", 1, 2000);
  check_edits(D "vtk/lagrange-tet-p2-bin.vtu", 97, 2000);
  check_edits(D "vtk/bezier-tri-p2-ascii.vtu", 97, 2000);
  check_edits(D "vtk/bezier-wedge-p2-bin-rational.vtu", 97, 2000);
  check_edits(D "vtk/enc-app-raw-lagrange-tet-p2-bin.vtu", 97, 2000);
  check_edits(D "vtk/enc-app-b64-bezier-tri-p3-bin-rational.vtu", 97, 2000);
  check_edits(D "vtk/enc-legacy-bin-lagrange-tet-p2-bin.vtk", 13, 2000);
  check_edits(D "vtk/enc-legacy42-bin-pair-wedge18.vtk", 13, 2000);
  check_edits(D "vtk/enc-legacy-ascii-lagrange-tet-p2-bin.vtk", 13, 2000);
  check_edits(D "bad/ok-vtk-legacy-bin-meta.vtk", 1, 2000);
#ifdef HV_HAVE_ZLIB
  check_edits(D "vtk/enc-zlib-lagrange-hex-p2-bin.vtu", 97, 2000);
  check_edits(D "vtk/enc-app-raw-zlib-lagrange-tet-p2-bin.vtu", 97, 2000);
  check_edits(D "vtk/enc-app-b64-zlib-bezier-wedge-p2-bin-rational.vtu", 97, 2000);
  check_edits(D "bad/ok-vtk-app-b64-zlib-u64.vtu", 1, 2000);
#endif
}

int main(void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(test_args),
    cmocka_unit_test(test_same_as_source),
    cmocka_unit_test(test_variants),
    cmocka_unit_test(test_one_tet_encodings),
    cmocka_unit_test(test_nan),
    cmocka_unit_test(test_skipped_orders),
    cmocka_unit_test(test_many_arrays_linear),
    cmocka_unit_test(test_empty_element_tags),
    cmocka_unit_test(test_prefixes_and_edits),
    cmocka_unit_test(test_vtk_cell_type),
    cmocka_unit_test(test_vtk8_hexes),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
