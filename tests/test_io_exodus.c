/* The Exodus II reader (built with EXODUS=1): the files of tests/data/exodus/,
 * written by the Exodus library (tools/make_exodus_testdata.c) from the
 * perturbed .msh meshes, must give every element the same result (verdict,
 * status, both bounds, bit for bit) as the .msh element they were made from;
 * serendipity blocks (HEX20, WEDGE15, QUAD8) against the .msh elements cut to
 * their first nodes (Gmsh's serendipity nodes are the complete element's
 * first ones).  Also: 2D as 2D (num_dim 2, or 3 with z constant), a tilted
 * plane as a surface, several blocks with an element number map, skipped
 * topologies by name, argument and format errors. */
#define _POSIX_C_SOURCE 200809L
#include "testutil.h"
#include <unistd.h>

#define D "tests/data/"

static hv_context *ctx;

static int setup(void **s) { (void)s; return hv_context_new(&ctx); }
static int teardown(void **s) { (void)s; hv_context_free(ctx); return 0; }

static void read_exo(const char *path, hv_mesh *m) {
  char err[256];
  int rc = hv_read_exodus(path, m, err, sizeof err);
  if (rc) print_error("%s\n", err);
  assert_int_equal(rc, 0);
}

/* the elements of a .msh file of Gmsh type src, as type dst with its node count */
static void msh_elements(const char *path, int src, int dst, hv_mesh *out) {
  hv_mesh m;
  char err[256];
  size_t e, k, n = 0, c = 0;
  int nn;
  assert_int_equal(hv_read_msh(path, &m, err, sizeof err), 0);
  assert_int_equal(hv_gmsh_type_info(dst, NULL, &nn, NULL), 0);
  *out = m;
  out->gmsh_type = malloc(sizeof(int) * m.nelem + 1);
  out->tag = malloc(sizeof(int64_t) * m.nelem + 1);
  out->conn_ptr = malloc(sizeof(size_t) * (m.nelem + 1));
  out->conn = malloc(sizeof(size_t) * m.nelem * (size_t)nn + 1);
  out->conn_ptr[0] = 0;
  for (e = 0; e < m.nelem; e++) {
    if (m.gmsh_type[e] != src) continue;
    for (k = 0; k < (size_t)nn; k++) out->conn[c++] = m.conn[m.conn_ptr[e] + k];
    out->gmsh_type[n] = dst; out->tag[n] = (int64_t)n + 1;
    out->conn_ptr[++n] = c;
  }
  out->nelem = n;
  free(m.gmsh_type); free(m.tag); free(m.conn_ptr); free(m.conn); free(m.basis); free(m.weights);
  out->basis = NULL; out->weights = NULL;
}

static hv_result *certify(const hv_mesh *m) {
  hv_result *r = malloc(sizeof(hv_result) * m->nelem + 1);
  assert_int_equal(hv_certify_mesh(ctx, m, NULL, 1, r), 0);
  return r;
}

/* every element of the Exodus file (from element `first`, count of them) as the .msh one */
static void same_results(const hv_mesh *a, size_t first, const hv_mesh *b, int bounds) {
  hv_result *ra = certify(a), *rb = certify(b);
  size_t i;
  int nv = 0;
  for (i = 0; i < b->nelem; i++) {
    const hv_result *x = &ra[first + i], *y = &rb[i];
    assert_int_equal(a->gmsh_type[first + i], b->gmsh_type[i]);
    assert_int_equal(x->verdict, y->verdict);
    assert_int_equal(x->status, y->status);
    if (bounds) {
      assert_true(x->jmin_lower == y->jmin_lower);
      assert_true(x->jmin_upper == y->jmin_upper);
    }
    nv += x->verdict == HV_VALID;
  }
  assert_true(nv > 0 && nv < (int)b->nelem); /* both verdicts occur: the comparison can fail */
  free(ra); free(rb);
}

static void pair(const char *exo, const char *msh, int src, int dst, int dim, int planar, int bounds) {
  hv_mesh a, b;
  read_exo(exo, &a);
  msh_elements(msh, src, dst, &b);
  assert_int_equal(a.nelem, b.nelem);
  assert_int_equal(a.nnodes, b.nnodes);
  assert_int_equal(a.dim, dim);
  assert_int_equal(a.planar, planar);
  same_results(&a, 0, &b, bounds);
  hv_mesh_free(&a); hv_mesh_free(&b);
}

static void test_same_as_msh(void **s) {
  (void)s;
  pair(D "exodus/box-tet10.e", D "box-tet10-perturbed.msh", 11, 11, 3, 0, 1);
  pair(D "exodus/cube-hex27.e", D "cube-hex27-perturbed.msh", 12, 12, 3, 0, 1);
  pair(D "exodus/cube-hex20.e", D "cube-hex27-perturbed.msh", 12, 17, 3, 0, 1);
  pair(D "exodus/slab-wedge18.e", D "slab-prism18-perturbed.msh", 13, 13, 3, 0, 1);
  pair(D "exodus/slab-wedge15.e", D "slab-prism18-perturbed.msh", 13, 18, 3, 0, 1);
  pair(D "exodus/square-quad9.e", D "square-quad9-perturbed.msh", 10, 10, 2, 1, 1);
  pair(D "exodus/square-quad8.e", D "square-quad9-perturbed.msh", 10, 16, 2, 1, 1);
  /* num_dim 3, every z = 0.5: a planar 2D mesh, the same J */
  pair(D "exodus/square-quad9-z.e", D "square-quad9-perturbed.msh", 10, 10, 2, 1, 1);
  /* the plane tilted (x, 0.6 y, 0.8 y): surfaces, the same verdicts (other bounds: n . n0) */
  pair(D "exodus/square-quad9-tilted.e", D "square-quad9-perturbed.msh", 10, 10, 2, 0, 0);
}

static void test_blocks_and_map(void **s) {
  hv_mesh a, h27, h20;
  size_t i;
  int low;
  (void)s;
  read_exo(D "exodus/mixed-blocks.e", &a);
  msh_elements(D "cube-hex27-perturbed.msh", 12, 12, &h27);
  msh_elements(D "cube-hex27-perturbed.msh", 12, 17, &h20);
  assert_int_equal(a.nelem, 8 + 3 + 8 + 2 + 4 + 1);
  assert_int_equal(a.dim, 3);
  for (i = 0; i < a.nelem; i++) assert_int_equal(a.tag[i], 1000 + 7 * (int64_t)i); /* the number map */
  same_results(&a, 0, &h27, 1);
  same_results(&a, 11, &h20, 1);
  assert_string_equal(hv_exodus_type_name(a.gmsh_type[8], &low), "SHELL"); assert_int_equal(low, 1);
  assert_string_equal(hv_exodus_type_name(a.gmsh_type[19], &low), "BEAM"); assert_int_equal(low, 1);
  assert_string_equal(hv_exodus_type_name(a.gmsh_type[21], &low), "TETRA14"); assert_int_equal(low, 0);
  assert_int_equal(a.gmsh_type[25], 19); /* PYRAMID13: Gmsh's 13-node pyramid (Bedrosian's element) */
  assert_null(hv_exodus_type_name(12, &low));
  assert_null(hv_exodus_type_name(-42, NULL)); /* a VTK type */
  hv_result *r = certify(&a);
  for (i = 8; i < 11; i++) assert_int_equal(r[i].verdict, HV_SKIPPED);
  for (i = 19; i < a.nelem - 1; i++) assert_int_equal(r[i].verdict, HV_SKIPPED);
  assert_int_not_equal(r[25].verdict, HV_SKIPPED);
  free(r);
  hv_mesh_free(&a); hv_mesh_free(&h27); hv_mesh_free(&h20);
}

static void test_errors(void **s) {
  hv_mesh m;
  char err[512];
  (void)s;
  assert_int_equal(hv_read_exodus(D "exodus/cube-hex27.e", NULL, err, sizeof err), HV_EINVAL);
  assert_int_equal(hv_read_exodus(D "no-such-file.e", &m, err, sizeof err), HV_EIO);
  assert_non_null(strstr(err, "no-such-file.e: cannot open"));
  /* not netCDF at all, or HDF5: not an Exodus file, nothing allocated */
  assert_int_equal(hv_read_exodus(D "cube-hex27-perturbed.msh", &m, err, sizeof err), HV_EUNSUPPORTED);
  assert_non_null(strstr(err, "not an Exodus II file"));
  assert_null(m.xyz);
  /* hv_read_mesh dispatches by content */
  hv_nurbs_mesh nm;
  int fmt;
  assert_int_equal(hv_read_mesh(D "exodus/cube-hex27.e", &m, &nm, &fmt, err, sizeof err), 0);
  assert_int_equal(fmt, HV_FMT_NETCDF);
  assert_int_equal(m.nelem, 8);
  hv_mesh_free(&m); hv_nurbs_mesh_free(&nm);
}

/* every prefix of a good file is refused, nothing left allocated: the netCDF
 * library itself reads a classic file's missing data as zeros */
static void test_prefixes(void **s) {
  FILE *f = fopen(D "exodus/cube-hex27.e", "rb");
  char *buf, tmp[] = "/tmp/hv-exo-prefix-XXXXXX", err[512];
  long len, n;
  int fd, nfail = 0;
  (void)s;
  assert_non_null(f);
  fseek(f, 0, SEEK_END); len = ftell(f); rewind(f);
  buf = malloc((size_t)len);
  assert_int_equal(fread(buf, 1, (size_t)len, f), (size_t)len);
  fclose(f);
  fd = mkstemp(tmp);
  assert_true(fd >= 0);
  close(fd);
  for (n = 0; n < len; n += n < 64 ? 1 : 41) {
    hv_mesh m;
    FILE *o = fopen(tmp, "wb");
    fwrite(buf, 1, (size_t)n, o); fclose(o);
    int rc = hv_read_exodus(tmp, &m, err, sizeof err);
    if (rc == 0) print_error("prefix of %ld bytes read\n", n);
    nfail += rc == 0;
    assert_true(rc == HV_EFORMAT || rc == HV_EUNSUPPORTED || rc == 0);
    assert_null(m.xyz); assert_null(m.conn);
    if (!rc) hv_mesh_free(&m);
  }
  assert_int_equal(nfail, 0);
  unlink(tmp);
  free(buf);
}

int main(void) {
  const struct CMUnitTest t[] = {
    cmocka_unit_test(test_same_as_msh),
    cmocka_unit_test(test_blocks_and_map),
    cmocka_unit_test(test_errors),
    cmocka_unit_test(test_prefixes),
  };
  return cmocka_run_group_tests(t, setup, teardown);
}
