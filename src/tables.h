/* Gmsh element-type facts and exact Lagrange->Bezier conversion (tables_gen.c). */
#ifndef HV_TABLES_H
#define HV_TABLES_H
#include "hovalid.h"

typedef struct {
  int gmsh;               /* Gmsh element type number */
  const char *name;       /* Gmsh family name ("Triangle", ...) */
  int dim;                /* parametric dimension */
  int order;
  int nnodes;
  int shape;              /* hv_shape, 0 when hovalid does not support the type */
  int serendipity;        /* 1: a serendipity type (8-node quad, 20-node hex, 15-node
                             prism, 13-node pyramid) on the complete type's control net;
                             2: VTK's 13-node pyramid (HV_VTK_SERENDIPITY);
                             3: MFEM's 15-, 37- and 77-node H1 pyramids (HV_FUENTES);
                             4: MFEM's H1Pos pyramids (HV_BERGOT_POS) */
  int conv_den;           /* d: control point = (1/d) * sum_j A_ij node_j */
  const signed char *lattice; /* per node: dim ints, lattice point in units of 1/order
                             (negative: a node at no lattice point, HV_FUENTES's interior
                             ones: -(i, j, k) for the collapsed point (i, j, k) / order, so
                             that hv_mirror_perm's swap of the first two maps them too) */
  const int *conv_ptr, *conv_col, *conv_val; /* A in CSR: rows = control points (cp_lattice
                             order), columns = Gmsh nodes */
  int ncp;                /* control points: nnodes, except for serendipity types (the
                             complete type's) and pyramids ((order+1)^3: see below) */
  const signed char *cp_lattice; /* per control point: dim ints, its multi-index in units of
                             1/order (== lattice for complete non-pyramid types: row i is node
                             i's).  Pyramids: the tensor net of the collapsed cube, see
                             elements.c */
} hv__gmsh_type;

#define HV__NGMSH 207 /* type numbers are below this: Gmsh's (1-140) and hovalid's own (200-206) */
#define HV__MAXNODES 125 /* nodes (and ncp) of the largest supported type, hex125: callers
                            size node buffers by it (tools/gen_tables.py asserts it) */
extern const hv__gmsh_type hv__gmsh_types[];
extern const int hv__gmsh_ntypes;

#endif
