/* CGNS node positions of the unstructured element types, from the rules of
 * the CGNS SIDS, "Unstructured Grid Element Numbering Conventions"
 * (https://cgns.github.io/CGNS_docs_current/sids/conv.html#unstructgrid):
 * corners first, then the interior nodes of the edges in the SIDS edge order
 * (each from its first corner towards its second), then the interior nodes
 * of the faces in the SIDS face order, then the interior nodes of the volume.
 * A quad face's 4 interior nodes (cubic) run near its corners a, b, c, d in
 * the order its first edge a -> b starts it; a hex's 8 volume nodes (cubic)
 * are two such quads, the planes through the mounting edges' nodes.  The
 * same construction as Gmsh's CGNS reader (src/geo/CGNSConventions.cpp);
 * checked by hand against SU2's CGNS tables (fem_cgns_elements.cpp: HEXA_27,
 * HEXA_64 faces F1 and F5 and volume, TETRA_20, PENTA_18, PYRA_14, QUAD_16).
 *
 * Used by tools/make_cgns_testdata.c (to write .msh geometry in CGNS order)
 * and tests/test_io_cgns.c (to check src/io/cgns.c's tables), not by the
 * library: its tables are written out (make_cgns_testdata --tables). */
#ifndef CGNS_ORDER_H
#define CGNS_ORDER_H
#include <string.h>

/* the corners of each shape in hovalid's lattice (order 1); the corner
 * numbering of CGNS and Gmsh agree for every shape (SIDS figures) */
enum { CO_BAR, CO_TRI, CO_QUAD, CO_TET, CO_PYR, CO_PRISM, CO_HEX };

/* point k of the lattice of order p: x[3] integer coordinates in 0..p */
typedef struct { int x[3]; } co_pt;

static co_pt co_lerp(co_pt a, co_pt b, int i, int p) { /* a + (b - a) i / p, exact on the lattice */
  co_pt r;
  for (int d = 0; d < 3; d++) r.x[d] = a.x[d] + (b.x[d] - a.x[d]) * i / p;
  return r;
}

/* quad face a, b, c, d (a parallelogram of the lattice): its interior
 * nodes, order 2: the centre; order 3: near a, b, c, d in turn */
static int co_quad_face(co_pt a, co_pt b, co_pt c, co_pt d, int p, co_pt *out) {
  static const int uv[4][2] = {{1, 1}, {2, 1}, {2, 2}, {1, 2}};
  int n = 0;
  if (p == 2) { /* centre: (a + c) / 2 */
    for (int k = 0; k < 3; k++) out[0].x[k] = (a.x[k] + c.x[k]) / 2;
    return 1;
  }
  if (p != 3) return 0;
  for (int q = 0; q < 4; q++) {
    int u = uv[q][0], v = uv[q][1];
    co_pt r;
    for (int k = 0; k < 3; k++) /* bilinear with u, v in thirds: divide by 9 */
      r.x[k] = (a.x[k] * (3 - u) * (3 - v) + b.x[k] * u * (3 - v) + c.x[k] * u * v + d.x[k] * (3 - u) * v) / 9;
    out[n++] = r;
  }
  (void)d;
  return n;
}

/* triangle face a, b, c: its interior node (order 3: the centroid) */
static int co_tri_face(co_pt a, co_pt b, co_pt c, int p, co_pt *out) {
  if (p != 3) return 0;
  for (int k = 0; k < 3; k++) out[0].x[k] = (a.x[k] + b.x[k] + c.x[k]) / 3;
  return 1;
}

/* The positions of the nodes of a CGNS element: shape, order p, complete
 * (0: serendipity, corners and edges only).  Returns the node count. */
static int co_points(int shape, int p, int complete, co_pt *pt) {
  static const int e_bar[][2] = {{0, 1}};
  static const int e_tri[][2] = {{0, 1}, {1, 2}, {2, 0}};
  static const int e_quad[][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
  static const int e_tet[][2] = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}};
  static const int e_pyr[][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 4}, {1, 4}, {2, 4}, {3, 4}};
  static const int e_pri[][2] = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 4}, {2, 5}, {3, 4}, {4, 5}, {5, 3}};
  static const int e_hex[][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 4}, {1, 5}, {2, 6}, {3, 7},
                                 {4, 5}, {5, 6}, {6, 7}, {7, 4}};
  co_pt c[8];
  int nc = 0, ne = 0, n = 0, i, k;
  const int (*e)[2] = NULL;
  memset(c, 0, sizeof c);
#define C(i, a, b, z) (c[i].x[0] = (a) * p, c[i].x[1] = (b) * p, c[i].x[2] = (z) * p)
  switch (shape) {
  case CO_BAR: C(0, 0, 0, 0); C(1, 1, 0, 0); nc = 2; e = e_bar; ne = 1; break;
  case CO_TRI: C(0, 0, 0, 0); C(1, 1, 0, 0); C(2, 0, 1, 0); nc = 3; e = e_tri; ne = 3; break;
  case CO_QUAD: C(0, 0, 0, 0); C(1, 1, 0, 0); C(2, 1, 1, 0); C(3, 0, 1, 0); nc = 4; e = e_quad; ne = 4; break;
  case CO_TET: C(0, 0, 0, 0); C(1, 1, 0, 0); C(2, 0, 1, 0); C(3, 0, 0, 1); nc = 4; e = e_tet; ne = 6; break;
  case CO_PYR: /* hovalid's reference pyramid: apex over corner 0 (an affine image of CGNS's) */
    C(0, 0, 0, 0); C(1, 1, 0, 0); C(2, 1, 1, 0); C(3, 0, 1, 0); C(4, 0, 0, 1); nc = 5; e = e_pyr; ne = 8; break;
  case CO_PRISM: C(0, 0, 0, 0); C(1, 1, 0, 0); C(2, 0, 1, 0); C(3, 0, 0, 1); C(4, 1, 0, 1); C(5, 0, 1, 1);
    nc = 6; e = e_pri; ne = 9; break;
  case CO_HEX: C(0, 0, 0, 0); C(1, 1, 0, 0); C(2, 1, 1, 0); C(3, 0, 1, 0);
    C(4, 0, 0, 1); C(5, 1, 0, 1); C(6, 1, 1, 1); C(7, 0, 1, 1); nc = 8; e = e_hex; ne = 12; break;
  default: return 0;
  }
#undef C
  for (i = 0; i < nc; i++) pt[n++] = c[i];
  for (k = 0; k < ne; k++)
    for (i = 1; i < p; i++) pt[n++] = co_lerp(c[e[k][0]], c[e[k][1]], i, p);
  if (!complete) return n;
  switch (shape) {
  case CO_TRI: n += co_tri_face(c[0], c[1], c[2], p, pt + n); break;
  case CO_QUAD: n += co_quad_face(c[0], c[1], c[2], c[3], p, pt + n); break;
  case CO_TET: /* F1 (1,3,2) F2 (1,2,4) F3 (2,3,4) F4 (3,1,4): one centroid each */
    n += co_tri_face(c[0], c[1], c[2], p, pt + n);
    for (i = 0; i < 3; i++) n += co_tri_face(c[i], c[(i + 1) % 3], c[3], p, pt + n);
    break;
  case CO_PYR: /* order 2 (PYRA_14): the base's centre */
    n += co_quad_face(c[0], c[1], c[2], c[3], p, pt + n);
    break;
  case CO_PRISM: /* order 2 (PENTA_18): the centres of the quads (1,2,5,4) (2,3,6,5) (3,1,4,6) */
    for (i = 0; i < 3; i++) n += co_quad_face(c[i], c[(i + 1) % 3], c[(i + 1) % 3 + 3], c[i + 3], p, pt + n);
    break;
  case CO_HEX:
    n += co_quad_face(c[0], c[1], c[2], c[3], p, pt + n);
    for (i = 0; i < 4; i++) n += co_quad_face(c[i], c[(i + 1) % 4], c[(i + 1) % 4 + 4], c[i + 4], p, pt + n);
    n += co_quad_face(c[4], c[5], c[6], c[7], p, pt + n);
    if (p == 2) { for (k = 0; k < 3; k++) pt[n].x[k] = p / 2; n++; }
    else if (p == 3)
      for (i = 1; i < p; i++) /* planes through the i-th nodes of the mounting edges */
        n += co_quad_face(co_lerp(c[0], c[4], i, p), co_lerp(c[1], c[5], i, p), co_lerp(c[2], c[6], i, p),
                          co_lerp(c[3], c[7], i, p), p, pt + n);
    break;
  default: break;
  }
  return n;
}

/* The CGNS types hovalid maps to a Gmsh type: (CGNS ElementType_t value,
 * shape, order, complete, Gmsh type). */
static const int co_types[][5] = {
  {2, -1, 0, 1, 15},                                   /* NODE */
  {3, CO_BAR, 1, 1, 1}, {4, CO_BAR, 2, 1, 8}, {24, CO_BAR, 3, 1, 26}, {40, CO_BAR, 4, 1, 27},
  {5, CO_TRI, 1, 1, 2}, {6, CO_TRI, 2, 1, 9}, {26, CO_TRI, 3, 1, 21},
  {7, CO_QUAD, 1, 1, 3}, {8, CO_QUAD, 2, 0, 16}, {9, CO_QUAD, 2, 1, 10}, {28, CO_QUAD, 3, 1, 36},
  {10, CO_TET, 1, 1, 4}, {11, CO_TET, 2, 1, 11}, {30, CO_TET, 3, 1, 29},
  {12, CO_PYR, 1, 1, 7}, {13, CO_PYR, 2, 1, 14},
  {14, CO_PRISM, 1, 1, 6}, {15, CO_PRISM, 2, 0, 18}, {16, CO_PRISM, 2, 1, 13},
  {17, CO_HEX, 1, 1, 5}, {18, CO_HEX, 2, 0, 17}, {19, CO_HEX, 2, 1, 12}, {39, CO_HEX, 3, 1, 92},
};
#define CO_NTYPES ((int)(sizeof co_types / sizeof co_types[0]))
#endif
