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
  int conv_den;           /* d: control point = (1/d) * sum_j A_ij node_j */
  const signed char *lattice; /* per node: dim ints, lattice point in units of 1/order */
  const int *conv_ptr, *conv_col, *conv_val; /* A in CSR, rows and columns in Gmsh node order */
} hv__gmsh_type;

#define HV__NGMSH 141 /* Gmsh type numbers are below this */
extern const hv__gmsh_type hv__gmsh_types[];
extern const int hv__gmsh_ntypes;

#endif
