/* The MFEM mesh reader against MFEM itself: tests/data/mfem/NAME.mesh were
 * made and printed by MFEM (tools/make_mfem_testdata.py, PyMFEM 4.10), and
 * NAME.expected holds MFEM's own element map at every lattice point of every
 * element and the least Jacobian determinant MFEM finds on a finer lattice.
 * Checked here: tags, node positions (Lagrange nodes; Bernstein nets
 * evaluated), verdicts against MFEM's determinants, the two Orderings giving
 * the same mesh, and the real MFEM meshes in ../shared (skipped when absent). */
#include "testutil.h"
#include <unistd.h>

#define D "tests/data/mfem/"

typedef struct {
  long ne;
  int *geom, *order, *npts;
  double *dmin;
  double **pts; /* per element: npts x 3 */
} expect_t;

static void exp_free(expect_t *x) {
  long e;
  for (e = 0; e < x->ne; e++) free(x->pts[e]);
  free(x->geom); free(x->order); free(x->npts); free(x->dmin); free(x->pts);
}

static void exp_read(const char *path, expect_t *x) {
  FILE *f = fopen(path, "r");
  char line[512];
  long e, k, p;
  assert_non_null(f);
  assert_non_null(fgets(line, sizeof line, f)); /* comment */
  assert_int_equal(fscanf(f, " elements %ld order %ld", &x->ne, &p), 2);
  x->geom = calloc((size_t)x->ne, sizeof(int)); x->order = calloc((size_t)x->ne, sizeof(int));
  x->npts = calloc((size_t)x->ne, sizeof(int)); x->dmin = calloc((size_t)x->ne, sizeof(double));
  x->pts = calloc((size_t)x->ne, sizeof(double *));
  for (e = 0; e < x->ne; e++) {
    long ee;
    assert_int_equal(fscanf(f, " E %ld %d %d %d %lf", &ee, &x->geom[e], &x->order[e], &x->npts[e], &x->dmin[e]), 5);
    assert_int_equal(ee, e);
    x->pts[e] = malloc(sizeof(double) * 3 * (size_t)x->npts[e]);
    for (k = 0; k < 3 * x->npts[e]; k++) assert_int_equal(fscanf(f, "%lf", &x->pts[e][k]), 1);
  }
  fclose(f);
}

static const int mfem_shape[8] = {0, 0, HV_TRI, HV_QUAD, HV_TET, HV_HEX, HV_PRISM, HV_PYRAMID};

/* lattice points of a shape at order p in the generator's order (last coordinate slowest) */
static int lattice(int shape, int p, int (*a)[3]) {
  int n = 0, i, j, k, cz = hv_shape_dim(shape) == 3 ? p : 0;
  for (k = 0; k <= cz; k++)
    for (j = 0; j <= p; j++)
      for (i = 0; i <= p; i++) {
        int ok = shape == HV_TRI ? i + j <= p : shape == HV_TET ? i + j + k <= p : shape == HV_PRISM ? i + j <= p
                 : shape == HV_PYRAMID ? i <= p - k && j <= p - k : 1;
        if (ok) { a[n][0] = i; a[n][1] = j; a[n][2] = k; n++; }
      }
  return n;
}

static double binom(int n, int k) {
  double r = 1;
  int i;
  for (i = 1; i <= k; i++) r = r * (n - k + i) / i;
  return r;
}
static double fact(int n) { double r = 1; while (n > 1) r *= n--; return r; }

/* Bernstein basis function of multi-index al (lattice) at reference point x */
static double bern(int shape, int p, const int *al, const double *x) {
  int k;
  double r = 1;
  switch (shape) {
  case HV_TRI: case HV_TET: {
    int n = hv_shape_dim(shape), s = 0;
    double l0 = 1;
    for (k = 0; k < n; k++) { s += al[k]; l0 -= x[k]; r *= hv__ipow(x[k], al[k]) / fact(al[k]); }
    return r * hv__ipow(l0, p - s) / fact(p - s) * fact(p);
  }
  case HV_QUAD: case HV_HEX:
    for (k = 0; k < hv_shape_dim(shape); k++) r *= binom(p, al[k]) * hv__ipow(x[k], al[k]) * hv__ipow(1 - x[k], p - al[k]);
    return r;
  case HV_PRISM: {
    double t = bern(HV_TRI, p, al, x);
    return t * binom(p, al[2]) * hv__ipow(x[2], al[2]) * hv__ipow(1 - x[2], p - al[2]);
  }
  }
  return 0;
}

/* MFEM's H1Pos pyramid function of lattice point al (HV_BERGOT_POS) at the
 * reference point x (xi, eta, zeta): B^(p-k)_i(u) B^(p-k)_j(v) B^p_k(w) in the
 * collapsed coordinates (the apex: 1 for the apex's function) */
static double pos_pyr(int p, const int *al, const double *x) {
  double w = x[2], u, v;
  if (w >= 1) return al[2] == p;
  u = x[0] / (1 - w); v = x[1] / (1 - w);
  return binom(p - al[2], al[0]) * hv__ipow(u, al[0]) * hv__ipow(1 - u, p - al[2] - al[0]) *
         binom(p - al[2], al[1]) * hv__ipow(v, al[1]) * hv__ipow(1 - v, p - al[2] - al[1]) *
         binom(p, al[2]) * hv__ipow(w, al[2]) * hv__ipow(1 - w, p - al[2]);
}

static int (*lat)[3];

/* MFEM's order-3 and order-4 H1 pyramids (HV_TYPE_MFEM_PYR37, _PYR77:
 * HV_FUENTES at equispaced nodes, HV_GAUSS_LOBATTO at MFEM's default ones,
 * HV_CLOSED_GL at its closed Gauss-Legendre ones, order 3),
 * whose interior dofs are at no lattice point: the map at the reference point
 * ref through hovalid's own conversion (the exact table of tables_gen.c, or
 * src/gl_gen.c's) to the collapsed Q_p net, summed in Bernstein form */
static int fuentes_type(int gmsh) { return gmsh == HV_TYPE_MFEM_PYR37 || gmsh == HV_TYPE_MFEM_PYR77; }
/* gl: 0 (equispaced: the exact table) or the element's basis (HV_GAUSS_LOBATTO, HV_CLOSED_GL) */
static void fuentes_at(const hv_mesh *m, int type, const size_t *cn, int gl, const double *ref, double *v) {
  const hv__gmsh_type *g = hv__gmsh_find(type);
  const hv__gl_type *G = hv__gl_find(type, gl ? gl : HV_GAUSS_LOBATTO);
  double x[3] = {0, 0, ref[2]};
  int i, j, c, p, nn;
  assert_non_null(g); assert_non_null(G);
  p = g->order; nn = g->nnodes;
  if (ref[2] < 1) { x[0] = ref[0] / (1 - ref[2]); x[1] = ref[1] / (1 - ref[2]); }
  v[0] = v[1] = v[2] = 0;
  for (i = 0; i < g->ncp; i++) {
    const signed char *a = g->cp_lattice + 3 * i;
    double b = 1, q[3] = {0, 0, 0};
    for (c = 0; c < 3; c++) b *= binom(p, a[c]) * hv__ipow(x[c], a[c]) * hv__ipow(1 - x[c], p - a[c]);
    if (gl) {
      for (j = 0; j < nn; j++)
        for (c = 0; c < 3; c++) q[c] += G->C[(size_t)i * nn + j] * m->xyz[3 * cn[j] + c];
    } else {
      for (j = g->conv_ptr[i]; j < g->conv_ptr[i + 1]; j++)
        for (c = 0; c < 3; c++) q[c] += g->conv_val[j] * m->xyz[3 * cn[g->conv_col[j]] + c] / g->conv_den;
    }
    for (c = 0; c < 3; c++) v[c] += b * q[c];
  }
}

/* every element's nodes at MFEM's positions; returns the number of elements checked */
static long check_positions(const hv_mesh *m, const expect_t *x) {
  long e, checked = 0;
  assert_int_equal((long)m->nelem, x->ne);
  for (e = 0; e < x->ne; e++) {
    int shape = mfem_shape[x->geom[e]], p = x->order[e], k, i, n, al[3];
    hv_elemtype t;
    const size_t *cn = m->conn + m->conn_ptr[e];
    assert_int_equal(m->tag[e], e);
    if (hv_type_from_gmsh(m->gmsh_type[e], &t)) continue; /* a type hovalid lacks */
    assert_int_equal(t.shape, shape);
    assert_int_equal(t.order, p);
    n = hv_type_nnodes(&t);
    assert_int_equal((long)(m->conn_ptr[e + 1] - m->conn_ptr[e]), n);
    assert_int_equal(lattice(shape, p, lat), x->npts[e]);
    int basis = m->basis ? m->basis[e] : HV_LAGRANGE;
    for (k = 0; k < x->npts[e]; k++) {
      double v[3] = {0, 0, 0}, ref[3];
      const double *want = &x->pts[e][3 * k];
      int node = -1, c, vert = 1;
      for (c = 0; c < 3; c++) {
        ref[c] = (double)lat[k][c] / p;
        if (lat[k][c] != 0 && lat[k][c] != p) vert = 0;
      }
      for (i = 0; i < n; i++) {
        hv_type_node_lattice(&t, i, al);
        if (al[0] == lat[k][0] && al[1] == lat[k][1] && al[2] == lat[k][2]) node = i;
      }
      if (!fuentes_type(m->gmsh_type[e])) assert_true(node >= 0); /* (its interior: at no lattice point) */
      if (fuentes_type(m->gmsh_type[e])) fuentes_at(m, m->gmsh_type[e], cn, basis == HV_GAUSS_LOBATTO || basis == HV_CLOSED_GL ? basis : 0, ref, v);
      else if (t.basis == HV_BERGOT_POS) { /* MFEM's H1Pos pyramid: control points */
        for (i = 0; i < n; i++) {
          double b;
          hv_type_node_lattice(&t, i, al);
          b = pos_pyr(p, al, ref);
          for (c = 0; c < 3; c++) v[c] += b * m->xyz[3 * cn[i] + c];
        }
      } else if (basis == HV_BEZIER) {
        for (i = 0; i < n; i++) {
          double b;
          hv_type_node_lattice(&t, i, al);
          b = bern(shape, p, al, ref);
          for (c = 0; c < 3; c++) v[c] += b * m->xyz[3 * cn[i] + c];
        }
      } else if (basis == HV_GAUSS_LOBATTO || basis == HV_CLOSED_GL) {
        /* through hovalid's own conversion (src/gl_gen.c): control point i =
         * sum_j C_ij node_j, then the Bernstein sum at the lattice point:
         * MFEM's map there, to rounding */
        const hv__gl_type *g = hv__gl_find(m->gmsh_type[e], basis);
        int j;
        assert_non_null(g);
        for (i = 0; i < n; i++) {
          double b, q[3] = {0, 0, 0};
          hv_type_node_lattice(&t, i, al);
          b = bern(shape, p, al, ref);
          for (j = 0; j < n; j++)
            for (c = 0; c < 3; c++) q[c] += g->C[(size_t)i * n + j] * m->xyz[3 * cn[j] + c];
          for (c = 0; c < 3; c++) v[c] += b * q[c];
        }
      } else {
        if (basis == HV_NODES_OTHER && !vert) continue; /* only the vertices are at lattice points */
        for (c = 0; c < 3; c++) v[c] = m->xyz[3 * cn[node] + c];
      }
      for (c = 0; c < 3; c++) {
        if (!(fabs(v[c] - want[c]) <= 1e-12 * (1 + fabs(want[c])))) {
          print_error("element %ld, lattice point (%d %d %d) of order %d, coordinate %d: %.17g, MFEM %.17g\n", e,
                      lat[k][0], lat[k][1], lat[k][2], p, c, v[c], want[c]);
          fail();
        }
      }
    }
    checked++;
  }
  return checked;
}

/* hovalid's verdicts against MFEM's sampled determinants */
static void check_verdicts(const hv_mesh *m, const expect_t *x, long *nvalid, long *ninvalid) {
  hv_context *ctx;
  hv_result *res = calloc(m->nelem + 1, sizeof(hv_result));
  long e;
  assert_int_equal(hv_context_new(&ctx), 0);
  assert_int_equal(hv_certify_mesh(ctx, m, NULL, 1, res), 0);
  *nvalid = *ninvalid = 0;
  for (e = 0; e < x->ne; e++) {
    if (res[e].verdict == HV_VALID) {
      (*nvalid)++;
      if (!(x->dmin[e] > 0)) { print_error("element %ld: valid, but MFEM finds det J = %g\n", e, x->dmin[e]); fail(); }
    } else if (res[e].verdict == HV_INVALID) (*ninvalid)++;
    if (x->dmin[e] < 0 && res[e].verdict != HV_INVALID && res[e].verdict != HV_SKIPPED) {
      print_error("element %ld: MFEM finds det J = %g, hovalid says %s\n", e, x->dmin[e], hv_verdict_name(res[e].verdict));
      fail();
    }
  }
  free(res);
  hv_context_free(ctx);
}

/* a mesh of a directory, and what it must give: elements whose positions
 * match MFEM's, invalid ones (-1: some), skipped ones */
typedef struct { const char *name; int certified, invalid, skipped; } case_t;
static const case_t CASES[] = {
  /* certified = elements whose positions are checked against MFEM and whose
   * verdict is compared; invalid: how many MFEM's own maps make invalid */
  {"tri-straight", 18, 1, 0}, {"quad-straight", 9, 0, 0}, {"hex-straight", 8, 0, 0}, {"prism-straight", 16, 0, 0},
  {"tri-p2-o0", 18, 0, 0}, {"tri-p2-o1", 18, 0, 0}, {"tri-p3-u", 18, 0, 0}, {"tri-p4-pos", 8, 0, 0},
  {"tri-p3-gl", 8, 0, 0}, {"tri-p4-gl", 8, 0, 0}, {"quad-p3-gl", 4, 0, 0}, {"tet-p3-gl", 6, 0, 0},
  {"tet-p4-gl", 6, 0, 0}, {"hex-p3-gl", 1, 0, 0}, {"quad-p3-gl-bad", 9, -1, 0}, {"tet-p3-gl-bad", 6, -1, 0},
  {"tri-p4-gl-bad", 18, -1, 0}, {"quad-p3-cgl", 4, 0, 0},
  {"quad-p2", 9, 0, 0}, {"quad-p3-u", 9, 0, 0}, {"quad-p3-cubic", 4, 0, 0}, {"quad-p2-pos", 9, 0, 0},
  {"quad-l2-p2", 9, 0, 0}, {"quad-l2-p3-pos", 4, 0, 0}, {"mixed-2d-p2", 12, 0, 0}, {"quad-periodic-l2", 9, 0, 0},
  {"tet-p2", 48, 0, 0}, {"tet-p3-u", 6, 0, 0}, {"tet-p3-cubic", 6, 0, 0}, {"tet-p4-pos", 6, 0, 0},
  {"hex-p2", 8, 0, 0}, {"hex-p3-u", 8, 0, 0}, {"hex-p3-cubic", 8, 0, 0}, {"hex-p2-pos", 8, 0, 0},
  {"prism-p2", 16, 0, 0}, {"mixed-3d-p2", 9, 0, 0},
  /* MFEM's H1 pyramids share a face with a hexahedron whose face dofs are
   * checked: the pyramids' faces count in the numbering.  Order 2 is
   * certified (HV_TYPE_MFEM_PYR15: its 14 lattice nodes checked against
   * MFEM's map, its verdicts against MFEM's determinants), order 3 too
   * (HV_TYPE_MFEM_PYR37, equispaced and Gauss-Lobatto: its map at every
   * lattice point through hovalid's conversion, fuentes_at), order 4 too
   * (HV_TYPE_MFEM_PYR77, likewise) */
  {"hex-pyr-p2", 7, 0, 0}, {"hex-pyr-p3-u", 7, 0, 0}, {"hex-pyr-p3-gl", 7, 0, 0}, {"hex-pyr-p4-u", 7, 0, 0},
  {"hex-pyr-p4-gl", 7, 0, 0}, /* (its order-4 GL hexahedron: hex125, src/gl_gen.c's table) */
  {"hex-pyr-p3-cgl", 7, 0, 0}, /* closed GL (HV_CLOSED_GL): the pyramids and the hex64 */
  {"hex-pyr-p5-u", 0, 0, 7}, /* order 5: read, skipped (hex216 and the pyramids: no type) */
  /* H1Pos pyramids (pyr14pos, pyr30pos, pyr55pos): control points, evaluated (pos_pyr) */
  {"hex-pyr-p2-pos", 7, 0, 0}, {"hex-pyr-p3-pos", 7, 0, 0}, {"hex-pyr-p4-pos", 7, 0, 0},
  {"tri-p2-bad", 18, -1, 0}, {"quad-p3-u-bad", 9, -1, 0}, {"tet-p2-bad", 6, -1, 0}, {"hex-p2-bad", 8, -1, 0},
  {"prism-p2-bad", 16, -1, 0},
  /* prisms of orders 3-4 (prism40, prism75): equispaced nodes (orders 3, 4),
   * H1Pos control points (orders 3, 4: at order 4 the bottom face's dofs
   * transposed, mfem_mesh.c; before: skipped) and Gauss-Lobatto nodes
   * (orders 3 and 4, src/gl.c's tables: positions through them) certified */
  {"prism-p3-u", 16, 0, 0}, {"prism-p3-pos", 16, 0, 0}, {"prism-p4-u", 16, 0, 0}, {"prism-p4-pos", 16, 0, 0},
  {"prism-p3-gl", 2, 0, 0}, {"prism-p3-u-bad", 16, 6, 0}, {"prism-p4-pos-bad", 16, 4, 0},
  /* since tools/mfem_coverage.py's survey: Gauss-Lobatto quad25, hex125 and
   * prism75 (src/gl_gen.c's tables: before, skipped), the L2 positive prism75
   * (before: skipped with H1Pos's), closed Gauss-Legendre of order 3 on every
   * shape (HV_CLOSED_GL: before, skipped but for pyramids) */
  {"quad-p4-gl", 4, 0, 0}, {"quad-p4-gl-bad", 9, 3, 0}, {"hex-p4-gl", 8, 0, 0}, {"hex-p4-gl-bad", 8, 2, 0},
  {"prism-p4-gl", 16, 0, 0}, {"prism-p4-gl-bad", 16, 5, 0}, {"prism-l2-p4-gl", 2, 0, 0},
  {"prism-l2-p4-pos-bad", 16, 1, 0}, {"tri-p3-cgl", 8, 0, 0}, {"tri-p3-cgl-bad", 18, 8, 0},
  {"quad-p3-cgl-bad", 9, 3, 0}, {"tet-p3-cgl", 6, 0, 0}, {"tet-p3-cgl-bad", 6, 1, 0}, {"hex-p3-cgl", 8, 0, 0},
  {"hex-p3-cgl-bad", 8, 3, 0}, {"prism-p3-cgl", 16, 0, 0}, {"prism-p3-cgl-bad", 16, 10, 0},
  {"hex-l2-p3-cgl-bad", 1, 1, 0},
  /* L2_T2 (positive) pyramids, orders 1-4: H1Pos's pyramids (pyr5, pyr14pos,
   * pyr30pos, pyr55pos) with one lexicographic block of dofs per element
   * (before: refused); beside a hexahedron, and perturbed ones whose invalid
   * counts are MFEM's (the .expected files' least det J < 0) */
  {"hex-pyr-l2-p1-pos", 7, 0, 0}, {"hex-pyr-l2-p2-pos", 7, 0, 0}, {"hex-pyr-l2-p3-pos", 7, 0, 0},
  {"hex-pyr-l2-p4-pos", 7, 0, 0}, {"pyr-l2-p2-pos-bad", 48, 21, 0}, {"pyr-l2-p3-pos-bad", 6, 5, 0},
  {"pyr-l2-p4-pos-bad", 6, 4, 0},
  /* MFEM's other L2 pyramids ((p + 1)^3 dofs, L2_T1 here): read and skipped
   * (no type), the hexahedron after their blocks certified at MFEM's
   * positions (before: the mesh refused) */
  {"pyr-hex-l2-p2", 1, 0, 6}, {"pyr-hex-l2-p3", 1, 0, 6},
};

/* non-conforming meshes (tools/make_mfem_nc_testdata.py): MFEM's leaf
 * elements, in MFEM's order, at MFEM's positions */
static const case_t NC_CASES[] = {
  {"quad-straight", 30, 0, 0}, {"quad-iso-straight", 43, 0, 0}, {"quad-p2-o0", 78, 0, 0}, {"quad-p2-o1", 78, 0, 0},
  {"quad-iso-p2", 81, 0, 0}, {"quad-p3", 21, 0, 0}, {"quad-p3-u", 24, 0, 0}, {"quad-p2-pos", 42, 0, 0},
  {"quad-p3-pos", 8, 0, 0}, {"quad-p2-bad", 47, -1, 0}, {"tri-straight", 186, 0, 0}, {"tri-p2", 183, 0, 0},
  {"tri-p3-pos", 26, 0, 0}, {"tri-p2-bad", 234, -1, 0}, {"hex-straight", 65, 0, 0}, {"hex-iso-p2", 57, 0, 0},
  {"hex-p2", 52, 0, 0}, {"hex-p3-u", 18, 0, 0}, {"hex-p2-pos", 41, 0, 0}, {"hex-p2-bad", 38, -1, 0},
  {"tet-straight", 69, 0, 0}, {"tet-p2", 62, 0, 0}, {"tet-p3-u", 34, 0, 0}, {"tet-p2-bad", 90, -1, 0},
  {"prism-straight", 5, 0, 0}, {"prism-p2", 12, 0, 0}, {"prism-p2-bad", 33, -1, 0}, {"mixed-3d-p2", 14, 0, 0},
  {"quad-l2-p2", 70, 0, 0}, {"hex-l2-p2", 62, 0, 0},
};

/* legacy non-conforming meshes (MFEM mesh v1.1 with vertex_parents, made by
 * tools/make_mfem_legacy_testdata.py from MFEM's NC v1.0 output): MFEM's
 * elements (the file's leaf order) at MFEM's positions */
static const case_t LEGACY_CASES[] = {
  {"quad-straight", 55, 0, 0}, {"quad-straight-nc", 39, 0, 0}, {"quad-iso-p2", 99, 0, 0}, {"quad-p3", 20, 0, 0},
  {"quad-p3-nc", 15, 0, 0}, {"quad-p2-bad", 41, -1, 0}, {"tri-straight", 225, 0, 0}, {"tri-p2", 192, 0, 0},
  {"hex-straight", 37, 0, 0}, {"hex-iso-p2", 106, 0, 0}, {"hex-p2", 38, 0, 0}, {"hex-p3-nc", 6, 0, 0},
  {"hex-iso-p3", 50, 0, 0}, {"hex-p2-bad", 36, -1, 0}, {"tet-p2", 153, 0, 0}, {"prism-p2", 156, 0, 0}, {"prism-straight-nc", 16, 0, 0},
  {"quad-l2-p2", 51, 0, 0}, {"conf-ce-gap", 4, 0, 0},
};

static void run_case(const char *dir, const case_t *k) {
  char path[256], err[512];
  hv_mesh m;
  expect_t x;
  long nv, ni, skipped = 0;
  size_t e;
  snprintf(path, sizeof path, "%s%s.mesh", dir, k->name);
  if (hv_read_mfem(path, &m, err, sizeof err)) { print_error("%s\n", err); fail(); }
  snprintf(path, sizeof path, "%s%s.expected", dir, k->name);
  exp_read(path, &x);
  assert_int_equal(check_positions(&m, &x), k->certified);
  check_verdicts(&m, &x, &nv, &ni);
  for (e = 0; e < m.nelem; e++) skipped += hv_mesh_skip_reason(&m, e) != 0;
  assert_int_equal(skipped, k->skipped);
  if (k->invalid >= 0) assert_int_equal(ni, k->invalid);
  else assert_true(ni > 0); /* the perturbed meshes have invalid elements */
  if (!k->skipped) assert_int_equal(nv + ni, (long)m.nelem);
  exp_free(&x);
  hv_mesh_free(&m);
}

/* every case of a table, each named on stdout (label: "" or a prefix) */
static void run_table(const char *dir, const char *label, const case_t *cs, size_t n) {
  size_t c;
  lat = malloc(sizeof(int[3]) * 40000);
  for (c = 0; c < n; c++) {
    if (label) { printf("  %s%s\n", label, cs[c].name); fflush(stdout); }
    run_case(dir, &cs[c]);
  }
  free(lat);
}

static void test_nc_against_mfem(void **state) {
  (void)state;
  run_table("tests/data/mfem_nc/", "", NC_CASES, sizeof NC_CASES / sizeof NC_CASES[0]);
}

static void test_legacy_against_mfem(void **state) {
  (void)state;
  run_table("tests/data/mfem_legacy/", "legacy ", LEGACY_CASES, sizeof LEGACY_CASES / sizeof LEGACY_CASES[0]);
}

static void test_against_mfem(void **state) {
  (void)state;
  run_table(D, NULL, CASES, sizeof CASES / sizeof CASES[0]);
}

/* Ordering byNODES and byVDIM of one mesh: the same hv_mesh */
static void test_orderings(void **state) {
  (void)state;
  hv_mesh a, b;
  char err[512];
  assert_int_equal(hv_read_mfem(D "tri-p2-o0.mesh", &a, err, sizeof err), 0);
  assert_int_equal(hv_read_mfem(D "tri-p2-o1.mesh", &b, err, sizeof err), 0);
  assert_int_equal(a.nnodes, b.nnodes);
  assert_int_equal(a.nelem, b.nelem);
  assert_memory_equal(a.xyz, b.xyz, sizeof(double) * 3 * a.nnodes);
  assert_memory_equal(a.conn, b.conn, sizeof(size_t) * a.conn_ptr[a.nelem]);
  assert_memory_equal(a.gmsh_type, b.gmsh_type, sizeof(int) * a.nelem);
  hv_mesh_free(&a); hv_mesh_free(&b);
  /* and of a non-conforming mesh */
  assert_int_equal(hv_read_mfem("tests/data/mfem_nc/quad-p2-o0.mesh", &a, err, sizeof err), 0);
  assert_int_equal(hv_read_mfem("tests/data/mfem_nc/quad-p2-o1.mesh", &b, err, sizeof err), 0);
  assert_int_equal(a.nnodes, b.nnodes);
  assert_int_equal(a.nelem, b.nelem);
  assert_memory_equal(a.xyz, b.xyz, sizeof(double) * 3 * a.nnodes);
  assert_memory_equal(a.conn, b.conn, sizeof(size_t) * a.conn_ptr[a.nelem]);
  hv_mesh_free(&a); hv_mesh_free(&b);
}

/* a 2D mesh: planar like the other readers' (z = 0 for VDim 2) */
static void test_planar_and_args(void **state) {
  (void)state;
  hv_mesh m;
  char err[512];
  assert_int_equal(hv_read_mfem(D "quad-p2.mesh", &m, err, sizeof err), 0);
  assert_int_equal(m.dim, 2);
  assert_int_equal(m.planar, 1);
  assert_null(m.basis);
  hv_mesh_free(&m);
  assert_int_equal(hv_read_mfem(D "hex-p2-pos.mesh", &m, err, sizeof err), 0);
  assert_int_equal(m.dim, 3);
  assert_non_null(m.basis);
  assert_int_equal(m.basis[0], HV_BEZIER);
  hv_mesh_free(&m);
  assert_int_equal(hv_read_mfem(NULL, &m, err, sizeof err), HV_EINVAL);
  assert_int_equal(hv_read_mfem(D "quad-p2.mesh", NULL, err, sizeof err), HV_EINVAL);
  assert_int_equal(hv_read_mfem(D "no-such-file.mesh", &m, err, sizeof err), HV_EIO);
}

/* MFEM's own data meshes (../shared, read-only; skipped when absent): read,
 * and every certified element valid ("all valid except where stated") */
static void test_real(void **state) {
  (void)state;
  static const char *files[] = {
    "../shared/data/real/mfem-square-disc-p2.mesh", "../shared/data/real/mfem-star-q2.mesh",
    "../shared/corpus/mfem/fichera-mixed-p2.mesh", "../shared/corpus/mfem/star-mixed-p2.mesh",
    "../shared/corpus/set1/mfem-fichera-q3.mesh", "../shared/corpus/set1/mfem-escher-p3.mesh",
    "../shared/corpus/mfem/cube.mesh", "../shared/corpus/mfem/box-cylinder.mesh",
    /* MFEM NC mesh v1.0: 28 leaves, MFEM's sampled det J > 0 on all */
    "../shared/corpus/mfem/amr-quad-q2.mesh"};
  size_t i, e;
  hv_context *ctx;
  assert_int_equal(hv_context_new(&ctx), 0);
  for (i = 0; i < sizeof files / sizeof files[0]; i++) {
    hv_mesh m;
    char err[512];
    if (access(files[i], R_OK)) { printf("  (skipped: %s absent)\n", files[i]); continue; }
    if (hv_read_mfem(files[i], &m, err, sizeof err)) { print_error("%s\n", err); fail(); }
    hv_result *res = calloc(m.nelem + 1, sizeof(hv_result));
    assert_int_equal(hv_certify_mesh(ctx, &m, NULL, 1, res), 0);
    for (e = 0; e < m.nelem; e++) assert_int_equal(res[e].verdict, HV_VALID);
    free(res);
    hv_mesh_free(&m);
  }
  hv_context_free(ctx);
}

int main(void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(test_against_mfem),
    cmocka_unit_test(test_nc_against_mfem),
    cmocka_unit_test(test_legacy_against_mfem),
    cmocka_unit_test(test_orderings),
    cmocka_unit_test(test_planar_and_args),
    cmocka_unit_test(test_real),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
