/* hovalid -- certify the geometric validity of curved (high-order) finite elements.
 *
 * For every element, hovalid proves that the Jacobian determinant J is strictly
 * positive on the whole reference element (valid), or exhibits a point where
 * J <= 0 (invalid, with the witness), or -- only when the per-element work
 * budget runs out -- says undecided with proved bounds on min J.
 *
 * Conventions
 * - Functions return 0 or a negative HV_E... code; hv_strerror() names it.
 *   A verdict is a result, never an error code.  Arguments are checked: a NULL
 *   pointer where an object or an output is required, a count or index out of
 *   range, an option outside its range give HV_EINVAL, never a crash.
 * - All buffers are owned by the caller unless a function says otherwise; every
 *   object allocated by hovalid has exactly one free function.
 * - An hv_context can be shared between threads: its tables are built on first
 *   use under a lock and read-only afterwards.
 *   An hv_workspace is scratch memory for one thread at a time.
 * - Reference elements: unit simplex (vertices 0, e_1, ..., e_n) for triangles
 *   and tetrahedra, [0,1]^n for quadrilaterals and hexahedra, unit triangle x
 *   [0,1] for prisms, and for pyramids the square base [0,1]^2 x {0} with the
 *   apex (0,0,1).  Jacobian values and bounds are d x / d xi on these
 *   reference elements (Gmsh's [-1,1] boxes give 2^-n times these values, its
 *   pyramid, base [-1,1]^2, 1/4 of them).
 * - Pyramids are certified in the collapsed cube (u, v, w) in [0,1]^3,
 *   xi = u (1 - w), eta = v (1 - w), zeta = w: there J is a polynomial (the
 *   map's Jacobian in (u, v, w) divided by (1 - w)^2, docs/method.md), and its
 *   limits at the apex (w = 1) depend on the direction (u, v): valid means
 *   J > 0 on the whole closed cube, apex directions included.  A pyramid's
 *   witness_ref is (u, v, w), exact; witness_xyz is the physical point.
 */
#ifndef HOVALID_H
#define HOVALID_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define HV_VERSION "0.1.0"

/* Error codes (negative).  One table, see hv_strerror(). */
enum {
  HV_OK = 0,
  HV_EINVAL = -1,       /* invalid argument */
  HV_ENOMEM = -2,       /* out of memory */
  HV_EUNSUPPORTED = -3, /* element type or feature not supported */
  HV_EIO = -4,          /* cannot open or read a file */
  HV_EFORMAT = -5,      /* malformed input file */
  HV_ENOGMP = -6,       /* exact arithmetic requested but built without GMP */
  HV_EFPENV = -7        /* the calling thread's floating-point environment is not IEEE
                           round-to-nearest with subnormals: another rounding mode
                           (fesetround), or flush-to-zero / denormals-are-zero (set at
                           start-up in programs linked with -ffast-math or -Ofast):
                           every error bound assumes it */
};

/* [in] code: a return value of a hovalid function.  Returns a static string. */
const char *hv_strerror(int code);

/* Element shapes. */
typedef enum { HV_TRI = 1, HV_QUAD = 2, HV_TET = 3, HV_HEX = 4, HV_PRISM = 5, HV_PYRAMID = 6 } hv_shape;

/* How the node coordinates of an element are to be read. */
typedef enum {
  HV_LAGRANGE = 0, /* equispaced Lagrange nodes in Gmsh order */
  HV_BEZIER = 1,   /* Bezier control points, in the same order: the control point of
                      multi-index alpha stands where the Lagrange node at alpha/p does
                      (not for pyramids) */
  HV_SERENDIPITY = 2 /* the nodes of the serendipity element of that shape and order
                      (order 2: 8-node quad, 20-node hex, 15-node prism, 13-node
                      pyramid), Gmsh order */,
  HV_NODES_OTHER = 3, /* (hv_mesh.basis only) interpolation nodes in Gmsh order but not at
                      the equispaced points, and not HV_GAUSS_LOBATTO's (MFEM's open bases,
                      closed Gauss-Legendre...): read and kept, skipped by hv_certify_mesh
                      (HV_SKIP_NODES) */
  HV_GAUSS_LOBATTO = 4 /* Lagrange nodes in Gmsh order at MFEM's Gauss-Lobatto points (its H1_
                      default): the node of lattice index alpha (barycentric for simplices)
                      at x_d = g[alpha_d] / sum_k g[alpha_k] (simplices) or x_d = g[alpha_d]
                      (boxes; prisms: the triangle's x, y times the segment's z = g[alpha_3]),
                      g the p + 1 Gauss-Lobatto points of [0, 1].  Orders 3 and 4 of
                      triangles, quadrilaterals, tetrahedra, hexahedra and prisms, and
                      {HV_PYRAMID, 3} and {HV_PYRAMID, 4}: MFEM's H1_3D_P3 / H1_3D_P4
                      pyramids, HV_FUENTES's 37 / 77 nodes at MFEM's Gauss-Lobatto
                      positions (types HV_TYPE_MFEM_PYR37, HV_TYPE_MFEM_PYR77).  Their
                      Bezier conversion is irrational: decided in floating point with proved
                      bounds (exact arithmetic does not apply, whatever hv_options.exact says;
                      res->exact is 0), undecided HV_ST_INEXACT where that cannot decide */,
  HV_VTK_SERENDIPITY = 5 /* order-2 pyramids only: the 13 nodes of Gmsh's 13-node pyramid, in
                      Gmsh's order, interpolated by VTK's shape functions (VTK_QUADRATIC_PYRAMID):
                      another element than HV_SERENDIPITY's
                      (Gmsh's, which is Bedrosian's, libMesh's and Intrepid2's).  Its Gmsh-style
                      number is HV_TYPE_VTK_PYR13 */,
  HV_FUENTES = 6   /* pyramids of orders 2-4: MFEM's H1_ pyramid (Fuentes et al.) at equispaced
                      points.  Order 2, 15 nodes: Gmsh's 14-node pyramid's, in Gmsh's order,
                      then the interior node at (1/4, 1/4, 1/2) (MFEM's H1_, H1@U_, H1@c_
                      alike).  Order 3, 37 nodes (MFEM's H1@U_3D_P3): Gmsh's 30-node
                      pyramid's but its interior one, in Gmsh's order, then the 8 interior
                      dofs at the collapsed points (i, j, k) / 3, 1 <= i, j, k <= 2, i
                      fastest (xi = u (1 - w), eta = v (1 - w), zeta = w).  Order 4, 77
                      nodes (H1@U_3D_P4): Gmsh's 55-node pyramid's 50 surface nodes, in
                      Gmsh's order, then the 27 interior dofs at (i, j, k) / 4, 1 <= i, j,
                      k <= 3, i fastest.  The functions are polynomials of degree p in each
                      collapsed coordinate (docs/method.md).  Type numbers
                      HV_TYPE_MFEM_PYR15, HV_TYPE_MFEM_PYR37, HV_TYPE_MFEM_PYR77 */,
  HV_BERGOT_POS = 7 /* pyramids of orders 2-4: MFEM's H1Pos_ pyramid, the Bernstein basis of
                      Bergot's space (Gmsh's pyramids' space): one control point per lattice
                      point, in Gmsh's node order; the function of lattice point (i, j, k) is
                      B^(p-k)_i(u) B^(p-k)_j(v) B^p_k(w) in the collapsed coordinates.  Type
                      numbers HV_TYPE_MFEM_POS_PYR14, HV_TYPE_MFEM_POS_PYR30,
                      HV_TYPE_MFEM_POS_PYR55 (order 1 is the Lagrange pyramid, Gmsh's 7) */,
  HV_CLOSED_GL = 8 /* HV_GAUSS_LOBATTO's nodes and rules with MFEM's closed Gauss-Legendre
                      points (its H1@c_ bases: 0, 1 and the midpoints of the p
                      Gauss-Legendre points of [0, 1]) for g.  Order 3 only, g = 0,
                      1/2 -+ sqrt(15)/20, 1: triangles, quadrilaterals, tetrahedra,
                      hexahedra, prisms and MFEM's H1@c_3D_P3 pyramid (type
                      HV_TYPE_MFEM_PYR37's 37 nodes); decided in floating point as
                      HV_GAUSS_LOBATTO (res->exact 0, undecided HV_ST_INEXACT where the
                      proved bound cannot decide) */
} hv_basis;
/* The type number (hv_mesh.gmsh_type, hv_type_from_gmsh) of VTK's 13-node
 * pyramid (HV_VTK_SERENDIPITY): not a Gmsh type (Gmsh's stop at 140); a .msh
 * file may not use it */
#define HV_TYPE_VTK_PYR13 200
/* The type number of MFEM's order-2 H1 pyramid (HV_FUENTES), 15 nodes: not a
 * Gmsh type either; a .msh file may not use it */
#define HV_TYPE_MFEM_PYR15 201
/* The type numbers of MFEM's H1Pos pyramids of orders 2, 3 and 4 (HV_BERGOT_POS):
 * not Gmsh types; a .msh file may not use them.  In an hv_mesh these types'
 * elements have basis HV_LAGRANGE (the type says what the nodes are) */
#define HV_TYPE_MFEM_POS_PYR14 202
#define HV_TYPE_MFEM_POS_PYR30 203
#define HV_TYPE_MFEM_POS_PYR55 204
/* The type number of MFEM's order-3 H1 pyramid (HV_FUENTES at equispaced points,
 * HV_GAUSS_LOBATTO at MFEM's default ones), 37 nodes: not a Gmsh type; a .msh
 * file may not use it */
#define HV_TYPE_MFEM_PYR37 205
/* The type number of MFEM's order-4 H1 pyramid (HV_FUENTES / HV_GAUSS_LOBATTO as
 * for _PYR37), 77 nodes: not a Gmsh type; a .msh file may not use it */
#define HV_TYPE_MFEM_PYR77 206

/* An element type: shape, polynomial order, basis. */
typedef struct {
  int shape; /* hv_shape */
  int order; /* 1..5 for simplices and quadrilaterals, 1..4 for hexahedra, prisms and pyramids;
                2 for the serendipity types */
  int basis; /* hv_basis */
} hv_elemtype;

/* Number of nodes (control points) of a type, or a negative HV_E... code. */
int hv_type_nnodes(const hv_elemtype *type);
/* Parametric (= physical) dimension of a shape: 2 or 3; 0 for an unknown shape. */
int hv_shape_dim(int shape);
/* Short name of a type, e.g. "tet10"; "?" for a type hovalid does not
 * certify (hv_type_nnodes < 0: e.g. {HV_PYRAMID, 2, HV_GAUSS_LOBATTO}). */
const char *hv_type_name(const hv_elemtype *type);

/* Gmsh element types.
 * [in]  gmsh_type  Gmsh element type number (e.g. 11 for the 10-node tetrahedron)
 * [out] type       the matching Lagrange hv_elemtype
 * Returns 0, HV_EINVAL (type NULL) or HV_EUNSUPPORTED (orders hovalid lacks).
 * The serendipity types 16, 17, 18, 19 come with basis HV_SERENDIPITY,
 * HV_TYPE_VTK_PYR13 with HV_VTK_SERENDIPITY, HV_TYPE_MFEM_PYR15, _PYR37 and _PYR77 with HV_FUENTES,
 * HV_TYPE_MFEM_POS_PYR14, _PYR30 and _PYR55 with HV_BERGOT_POS. */
int hv_type_from_gmsh(int gmsh_type, hv_elemtype *type);
/* Facts about any Gmsh type hovalid knows of (supported or not).
 * [out] dim, nnodes, name (static string); any may be NULL.  Returns 0 or HV_EINVAL. */
int hv_gmsh_type_info(int gmsh_type, int *dim, int *nnodes, const char **name);
/* The lattice point of node i of a type: alpha[k] in 0..order such that the node
 * sits at xi_k = alpha[k] / order on the reference element.  Returns 0, HV_EINVAL, or
 * HV_EUNSUPPORTED for a node at no lattice point (HV_FUENTES's interior nodes: alpha
 * is then -(i, j, k), the node at the collapsed point (i, j, k) / order, i.e.
 * xi = i/p (1 - k/p), eta = j/p (1 - k/p), zeta = k/p: -1s at order 2; with
 * HV_GAUSS_LOBATTO (HV_CLOSED_GL) the Gauss-Lobatto (closed Gauss-Legendre) points g[i], g[j], g[k] take the place of
 * i/p, j/p, k/p, as for every other index). */
int hv_type_node_lattice(const hv_elemtype *type, int i, int alpha[3]);
/* The renumbering that mirrors an element of a Gmsh type (xi_1 <-> xi_2 on the
 * reference element): new_conn[i] = conn[perm[i]] gives the element whose
 * Jacobian takes the same values with the other sign, so a "reversed" element
 * (J < 0 everywhere) becomes valid with the same min J bounds; the same perm
 * applies to Bezier control points and rational weights.  It is an involution.
 * Surfaces (hv_certify_surface) keep their verdict: n0 comes from the element's
 * own corners and changes sign with the mirror, so n . n0 keeps its values.
 * [in]  gmsh_type  a type hovalid certifies (hv_type_from_gmsh succeeds)
 * [out] perm       caller array of cap >= the type's node count
 * Returns the node count, HV_EINVAL (perm NULL, cap too small) or HV_EUNSUPPORTED. */
int hv_mirror_perm(int gmsh_type, int *perm, int cap);

/* Verdicts and statuses. */
typedef enum { HV_VALID = 0, HV_INVALID = 1, HV_UNDECIDED = 2, HV_SKIPPED = 3 } hv_verdict;
typedef enum {
  HV_ST_OK = 0,        /* valid */
  HV_ST_TANGLED = 1,   /* invalid: J <= 0 at the witness, J > 0 elsewhere or not proved otherwise */
  HV_ST_REVERSED = 2,  /* invalid: J < 0 proved everywhere (nodes numbered the other way round) */
  HV_ST_COLLAPSED = 3, /* invalid: J = 0 identically (all nodes on a lower-dimensional set) */
  HV_ST_BUDGET = 4,    /* undecided: the work budget ran out */
  HV_ST_INEXACT = 5,   /* undecided: only exact arithmetic could decide (--exact=never or no GMP) */
  HV_ST_NONFINITE = 6, /* undecided: a coordinate is NaN or infinite */
  HV_ST_BADWEIGHT = 7, /* undecided: a weight is <= 0 or not finite */
  HV_ST_UNSUPPORTED = 8, /* skipped: type not supported or lower-dimensional */
  HV_ST_DEGENERATE = 9,  /* invalid: J <= 0 at the witness; neither reversed nor J > 0 proved anywhere */
  HV_ST_DEPTH = 10       /* undecided: pieces were left that are too small to split (max_depth
                            halvings of the diameter, or their midpoints are no longer exact
                            doubles), and none of the rest showed J <= 0 */
} hv_status;
const char *hv_verdict_name(int verdict);
const char *hv_status_name(int status);

typedef enum { HV_EXACT_AUTO = 0, HV_EXACT_ALWAYS = 1, HV_EXACT_NEVER = 2 } hv_exact_mode;

/* Options; initialise with hv_options_default(). */
typedef struct {
  int max_subdomains; /* per-element budget: sub-domains examined, >= 1 (default 4096) */
  int max_depth;      /* smallest piece: a sub-domain whose diameter is 2^-max_depth of the
                         reference element's or less is not split (0..1000, default 50);
                         pieces left unsplit do not stop the search elsewhere */
  int exact;          /* hv_exact_mode (default HV_EXACT_AUTO) */
  int classify;       /* nonzero: tell reversed from tangled for invalid elements (default 1) */
  int jmax;           /* 1: fill hv_result.jmax_upper (a pass over each element's net: about
                         7 % more work on the fastest elements); 0 (default): +inf */
} hv_options;
/* [out] opt: the defaults (nothing happens when opt is NULL).  The functions
 * taking options return HV_EINVAL for values outside the ranges above. */
void hv_options_default(hv_options *opt);

/* The result for one element. */
typedef struct {
  int verdict;           /* hv_verdict */
  int status;            /* hv_status */
  /* bounds of J, or for rational elements and NURBS spans of the sign polynomial
   * S = det[dX/dxi..., X] (the sign of J, not its size) */
  double jmin_lower;     /* proved: min J >= jmin_lower (-inf when nothing is proved) */
  double jmin_upper;     /* proved: min J <= jmin_upper (J at a point; +inf when none) */
  double jmax_upper;     /* proved: max J <= jmax_upper: the largest control (Bernstein)
                            coefficient of the element's net, rounded up (+inf when a
                            coefficient is not finite, or none was computed: skipped,
                            non-finite input, bad weight, or hv_options.jmax 0).  jmin_lower / jmax_upper, when
                            both are positive, bounds min J / max J from below (the
                            .vtu / .msh writers' hovalid_jmin_ratio) */
  double witness_ref[3]; /* invalid: reference coordinates (exact dyadic) where J <= 0 */
  double witness_xyz[3]; /* invalid: physical point there (rounded evaluation) */
  int subdomains;        /* sub-domains examined */
  int exact;             /* 1 when GMP arithmetic was used */
} hv_result;

typedef struct hv_context hv_context;
typedef struct hv_workspace hv_workspace;

/* [out] ctx: the tables of the supported types, each built on its first use
 * (thread-safe; hv_context_prepare() builds a mesh's now).  Free with
 * hv_context_free().  Returns 0, HV_EINVAL (ctx NULL) or HV_ENOMEM. */
int hv_context_new(hv_context **ctx);
void hv_context_free(hv_context *ctx);
/* 1 when this build has exact (GMP) arithmetic. */
int hv_have_gmp(void);

/* [in] ctx  [out] ws: per-thread scratch; free with hv_workspace_free().
 * Returns 0, HV_EINVAL (ctx or ws NULL) or HV_ENOMEM. */
int hv_workspace_new(const hv_context *ctx, hv_workspace **ws);
void hv_workspace_free(hv_workspace *ws);
/* the context a workspace was made for */
const hv_context *hv_workspace_context(const hv_workspace *ws);

/* Certify one element.
 * [in]  ws       a workspace (not shared with a concurrent call)
 * [in]  type     element type
 * [in]  xyz      nnodes points, dim = hv_shape_dim(type->shape) doubles each
 * [in]  weights  NULL (polynomial element) or nnodes weights > 0 (rational Bezier:
 *                requires type->basis == HV_BEZIER)
 * [in]  opt      options, or NULL for the defaults
 * [out] res      the verdict and its evidence
 * Returns 0 (whatever the verdict) or a negative HV_E... code. */
int hv_certify(hv_workspace *ws, const hv_elemtype *type, const double *xyz,
               const double *weights, const hv_options *opt, hv_result *res);

/* Certify a surface element: a triangle or quadrilateral (any order, Lagrange,
 * Bezier or serendipity; not rational) in 3D space.  What is proved is that
 * the normal n = x_xi x x_eta never vanishes and stays on one side of a fixed
 * vector n0 taken from the vertices: n . n0 > 0 on the whole element (valid),
 * or a point where n . n0 <= 0 (invalid: the normal vanishes there or has
 * turned by 90 degrees or more from n0).  n0 is (x1 - x0) x (x2 - x0) for
 * triangles and (x2 - x0) x (x3 - x1) for quadrilaterals (the straight
 * element's normal), computed in double (times a power of two when a
 * component would underflow or overflow) and then taken as exact data.
 * [in]  xyz  nnodes points, 3 doubles each;  other arguments as hv_certify()
 * [out] res  bounds are those of n . n0 (its sign, in units of no meaning);
 *            statuses as for volumes (reversed: n . n0 < 0 everywhere)
 * Returns 0 or a negative HV_E... code (HV_EINVAL for a 3D type). */
int hv_certify_surface(hv_workspace *ws, const hv_elemtype *type, const double *xyz,
                       const hv_options *opt, hv_result *res);

/* Bernstein (control) coefficients of the sign polynomial of an element, in
 * hovalid's internal order, as computed by the floating-point path.
 * [out] coef  caller buffer of at least *ncoef doubles (call with coef = NULL to
 *             get the count); [out] err: proved bound on |coef_i - exact_i|.
 * The coefficients are those of J (polynomial elements) or of
 * S = det[dX/dxi..., X] (rational elements) scaled by a positive constant. */
int hv_control_coefficients(hv_workspace *ws, const hv_elemtype *type, const double *xyz,
                            const double *weights, double *coef, int *ncoef, double *err);

/* ---- B-spline and NURBS patches --------------------------------------------- */

/* A tensor-product B-spline (weights NULL) or NURBS patch.  All arrays are the
 * caller's.  Control points are numbered with direction 0 fastest:
 * point (i, j, k) is at index i + ncp[0] (j + ncp[1] k). */
typedef struct {
  int dim;               /* 2 (planar patch, x in R^2) or 3 (volume, x in R^3) */
  int degree[3];         /* per direction, 1..4 */
  int ncp[3];            /* control points per direction (> degree) */
  const double *knots[3];/* per direction: ncp + degree + 1 non-decreasing values,
                            clamped (first and last repeated degree + 1 times);
                            interior multiplicity at most degree (C^0) */
  const double *xyz;     /* dim doubles per control point: the point x, or
                            when homogeneous is 1 its weighted form w x */
  const double *weights; /* NULL, or one weight w > 0 per control point */
  int homogeneous;       /* 0: xyz holds Cartesian points x; 1: xyz holds w x
                            (MFEM's 'controlpoints'; weights required).  The
                            patch is the same map either way; with 1 nothing is
                            divided, so exactly the given numbers are certified */
} hv_patch;

/* Check a patch.
 * [in]  p       the patch
 * [out] err     NULL, or a buffer of errlen bytes for a sentence naming what is
 *               wrong: knot vector not non-decreasing, wrong knot count,
 *               unclamped ends, a weight <= 0 or not finite, a non-finite
 *               coordinate, homogeneous without weights or not 0/1, sizes
 *               whose arrays could not exist (more than 2^28 control points
 *               after Bezier extraction)
 * Returns 0, or HV_EINVAL (also for p == NULL). */
int hv_patch_check(const hv_patch *p, char *err, size_t errlen);

/* Number of non-empty knot spans per direction (zero-length spans do not
 * count).
 * [in]  p      the patch
 * [out] nspan  spans per direction (1 beyond dim)
 * [out] total  NULL, or their product
 * Returns 0, HV_EINVAL (p or nspan NULL, or p fails hv_patch_check) or HV_ENOMEM. */
int hv_patch_spans(const hv_patch *p, int nspan[3], size_t *total);

/* Certify every non-empty span (Bezier extraction in homogeneous coordinates,
 * then the element procedure on each rational Bezier box).
 * [in]  ws     a workspace; [in] p the patch; [in] opt options, or NULL
 * [out] res    caller array of `total` results (hv_patch_spans), span (i, j, k)
 *              at i + nspan[0] (j + nspan[1] k); witness_ref holds the patch
 *              parameters (u, v, w) of the witness
 * [out] worst  NULL, or the patch verdict: the worst span's
 * For B-splines the bounds are those of J; for NURBS those of
 * S = det[dX/du, dX/dv, (dX/dw,) X] with X = (w x, w) (the sign of J).
 * Returns 0 or a negative HV_E... code (HV_EINVAL for a bad patch, or ws or
 * res NULL). */
int hv_certify_patch(hv_workspace *ws, const hv_patch *p, const hv_options *opt,
                     hv_result *res, int *worst);

/* Certify several patches with OpenMP (one patch per task; results identical
 * for any thread count).
 * [in]  off     npatch + 1 offsets: patch i's spans go to res[off[i] .. off[i+1])
 *               (off[i+1] - off[i] = its hv_patch_spans() total)
 * [in]  ctx, patches (npatch >= 0 of them), opt (NULL: defaults), nthreads (0: OpenMP's default)
 * [out] res     caller array of off[npatch] results
 * Returns 0, HV_EINVAL (ctx NULL, npatch < 0, or patches, off or res NULL
 * while npatch > 0) or the first negative HV_E... code met. */
int hv_certify_patches(const hv_context *ctx, const hv_patch *patches, int npatch,
                       const hv_options *opt, int nthreads, const size_t *off, hv_result *res);

/* A set of patches read from a file (owns every array it points to). */
typedef struct {
  int dim;
  int npatch;
  hv_patch *patch;
} hv_nurbs_mesh;

/* Read an MFEM NURBS mesh ("MFEM NURBS mesh v1.0" or "v1.1"): the 'patches' form and
 * the topology form (elements, edges, knotvectors, weights, FiniteElementSpace);
 * "MFEM NURBS NC-patch mesh v1.0" (vertex_to_knotspan) as MFEM 4.10 numbers it.
 * Patches keep the file's numbers: 'controlpoints' (w x, w) as homogeneous
 * points (homogeneous = 1), 'controlpoints_cartesian' (x, w) and the topology
 * form's degrees of freedom (MFEM keeps those Cartesian) as Cartesian ones.
 * [in]  path  a file, or "-" for standard input
 * [out] m     free with hv_nurbs_mesh_free() (zeroed on failure)
 * [out] err   NULL, or a buffer of errlen bytes: "file:line: message"
 * Returns 0, HV_EINVAL (path or m NULL), HV_EIO, HV_EFORMAT or HV_ENOMEM. */
int hv_read_mfem_nurbs(const char *path, hv_nurbs_mesh *m, char *err, size_t errlen);
void hv_nurbs_mesh_free(hv_nurbs_mesh *m);

/* ---- Input files ------------------------------------------------------------ */

/* File formats, as told by content (never by file name). */
typedef enum {
  HV_FMT_UNKNOWN = 0, HV_FMT_MSH = 1, HV_FMT_VTK_LEGACY = 2, HV_FMT_VTK_XML = 3,
  HV_FMT_MFEM_NURBS = 4, HV_FMT_MFEM = 5, HV_FMT_NETCDF = 6, HV_FMT_HDF5 = 7,
  HV_FMT_GZIP = 8, HV_FMT_ZIP = 9, HV_FMT_MEDIT = 10, HV_FMT_XML = 11,
  HV_FMT_ADF = 12 /* CGNS files of the older ADF kind */
} hv_format;
/* What a file looks like from its first bytes.
 * [in]  head, n  the file's first n bytes (512 are plenty; fewer at its end)
 * [out] name     NULL, or a static phrase for messages ("an MFEM mesh",
 *                "an HDF5 file (CGNS or Exodus II?)", ...)
 * Returns an hv_format.  The readers are hv_read_msh (HV_FMT_MSH),
 * hv_read_vtk (HV_FMT_VTK_LEGACY, HV_FMT_VTK_XML), hv_read_mfem_nurbs
 * (HV_FMT_MFEM_NURBS), hv_read_mfem (HV_FMT_MFEM), hv_read_cgns (HV_FMT_HDF5
 * with a CGNS root, HV_FMT_ADF), hv_read_exodus (HV_FMT_NETCDF), hv_read_medit
 * (HV_FMT_MEDIT); hv_read_mesh picks one of them by this answer (the table of
 * src/io/detect.c).  Every reader takes "-" as standard input and refuses
 * a FIFO or other non-regular file without blocking. */
int hv_detect_format(const char *head, size_t n, const char **name);

/* ---- Meshes ---------------------------------------------------------------- */

/* A mesh as read from a file: nodes and elements of any Gmsh type. */
typedef struct {
  int dim;             /* mesh dimension: largest dimension of its elements */
  size_t nnodes;
  double *xyz;         /* 3 doubles per node */
  size_t nelem;
  int *gmsh_type;      /* per element: Gmsh type number */
  int64_t *tag;        /* per element: id in the file */
  size_t *conn_ptr;    /* nelem + 1 offsets into conn; element e has its type's node count */
  size_t *conn;        /* 0-based node indices, each < nnodes */
  int planar;          /* 1 when dim == 2 and every node has the same z (a z = const plane) */
  int *basis;          /* NULL (all Lagrange), or per element hv_basis */
  double *weights;     /* NULL, or per node: rational weights of Bezier elements */
} hv_mesh;

/* Why hv_certify_mesh() skips element e: 0 (it does not), or one of these. */
enum { HV_SKIP_LOWER_DIM = 1, HV_SKIP_UNSUPPORTED = 2,
       HV_SKIP_NOT_PLANAR = 3, /* a rational 2D element of a surface mesh */
       HV_SKIP_NODES = 4 /* basis HV_NODES_OTHER: no exact conversion to hovalid's forms */ };
int hv_mesh_skip_reason(const hv_mesh *mesh, size_t e); /* HV_EINVAL: e >= nelem */

/* Read a Gmsh .msh file (MSH 2.2 or 4.1, ASCII or binary).  The file is read,
 * and the $Nodes and $Elements sections of an ASCII file parsed, by OpenMP's
 * default number of threads (omp_set_num_threads, OMP_NUM_THREADS; one when
 * called inside a parallel region); the mesh and every message are the same
 * for any thread count.
 * [in]  path
 * [out] mesh     filled on success; free with hv_mesh_free()
 * [out] err      NULL, or a buffer receiving "file:line: message" on failure
 * [in]  errlen   size of err
 * Returns 0, HV_EIO, HV_EFORMAT or HV_ENOMEM. */
int hv_read_msh(const char *path, hv_mesh *mesh, char *err, size_t errlen);
void hv_mesh_free(hv_mesh *mesh);

/* Read a VTK unstructured grid: XML .vtu (DataArrays ascii, inline base64
 * binary or appended raw/base64, uncompressed or zlib-compressed when built
 * with zlib) or legacy .vtk (ASCII or BINARY).  Lagrange cells (69-73), Bezier
 * cells (76-80, with the point array named by the RationalWeights attribute as
 * weights) and the classic linear and quadratic cells become the Gmsh element
 * of the same shape and order (gmsh_type; nodes in Gmsh order); element ids are
 * 1-based positions.  Other cells are kept and skipped (pyramids, serendipity,
 * curves; unknown types get gmsh_type = -(VTK type)); a cell with a point count
 * no cell of its type has is a format error.
 * Same contract as hv_read_msh(). */
int hv_read_vtk(const char *path, hv_mesh *mesh, char *err, size_t errlen);

/* A VTK cell type as hv_read_vtk() reads it: for callers holding cells in VTK
 * node order (meshio, pyvista) that want a Gmsh-ordered hv_mesh.
 * [in]  vtk_type   VTK cell type number (e.g. 24 quadratic tetra, 71 Lagrange tetra,
 *                  78 Bezier tetra)
 * [in]  npts       its number of points
 * [out] gmsh_type  NULL, or the Gmsh type of the same element
 * [out] basis      NULL, or its hv_basis (HV_BEZIER for VTK's Bezier cells 76-80)
 * [out] perm       NULL, or a caller array of npts ints: VTK point k is Gmsh node
 *                  perm[k] (gmsh_conn[perm[k]] = vtk_conn[k])
 * Returns 0, HV_EINVAL (npts < 1) or HV_EUNSUPPORTED (a cell, or a point count,
 * that hv_read_vtk() keeps but skips or refuses). */
int hv_vtk_cell_type(int vtk_type, int npts, int *gmsh_type, int *basis, int *perm);

/* Read an MFEM mesh ("MFEM mesh v1.0" to v1.3; not NURBS, not non-conforming):
 * straight meshes (vertices) and curved ones (a 'nodes' GridFunction of an H1_,
 * H1@U_, H1@c_, H1Pos_, L2_T<b>_, Linear, Quadratic or Cubic collection, either
 * Ordering).  One node per degree of freedom; elements become the Gmsh element of
 * the same shape and order, nodes in Gmsh order, tag = MFEM's 0-based element
 * number; H1Pos_ and L2_T2_ (Bernstein) elements get basis HV_BEZIER, nodes
 * not at the equispaced points (Gauss-Lobatto of order >= 3, open bases)
 * HV_NODES_OTHER (skipped).  Orders and shapes hovalid lacks keep their Gmsh
 * type (or -(100 g + p) for MFEM geometry g and order p when Gmsh has none) and
 * are skipped; boundary elements are checked and dropped.
 * Same contract as hv_read_msh(); also HV_EUNSUPPORTED for what hovalid does not
 * read (non-conforming meshes, 1D meshes, other collections). */
int hv_read_mfem(const char *path, hv_mesh *mesh, char *err, size_t errlen);

/* Read a CGNS file (HDF5 or ADF) through the CGNS library (not in a build
 * made with CGNS=0: then HV_EUNSUPPORTED and a message saying so).  Every
 * unstructured zone of every base: its vertices (CoordinateX, Y and Z, or X
 * and Y with z = 0 for a physical dimension of 2) and its element sections,
 * MIXED ones included; element ids (tag) are the CGNS element numbers, which
 * start again in each zone.  Elements of a CGNS type with a Gmsh twin get
 * that Gmsh type, nodes in Gmsh order; the others (TRI_9, TETRA_16, PYRA_13,
 * NGON_n, NFACE_n, ...) get gmsh_type -(HV_CGNS_SKIP_BASE + CGNS type) and
 * are skipped, and each structured zone is one skipped element of gmsh_type
 * -(HV_CGNS_SKIP_BASE + HV_CGNS_STRUCTURED) (hv_cgns_skip_name names both).
 * Same contract as hv_read_msh() ("file: message", naming the zone and
 * section); not concurrent with another CGNS read (one critical section). */
int hv_read_cgns(const char *path, hv_mesh *mesh, char *err, size_t errlen);
#define HV_CGNS_SKIP_BASE 1000
#define HV_CGNS_STRUCTURED 100
/* [in] gmsh_type  an hv_mesh element type.  Returns the CGNS name of a
 * skipped CGNS element ("TRI_9", "NGON_n", "structured zone"), or NULL
 * when gmsh_type is not one of those. */
const char *hv_cgns_skip_name(int gmsh_type);

/* Read an Exodus II file (netCDF classic or 64-bit offset; Debian's Exodus 6.02
 * reads no netCDF-4/HDF5 ones) through the Exodus library (a build with
 * EXODUS=1; otherwise HV_EUNSUPPORTED and a message saying so).  Element blocks of TRI3/6, QUAD4/8/9, TETRA4/10,
 * HEX8/20/27, WEDGE6/15/18 and PYRAMID5 become the Gmsh element of the same
 * shape functions (gmsh_type; nodes in Gmsh order); other blocks are kept and
 * skipped with gmsh_type = -(HV_EXODUS_TYPE0 + k) (hv_exodus_type_name), as
 * are shells, beams and other lower-dimensional blocks.  Element ids: the
 * element number map, else 1-based positions.  A node count no element of the
 * block's topology has, an unknown topology, a node index out of range,
 * counts that disagree or that the file's size cannot hold are errors
 * "file: element block i (id n): message"; not finite coordinates are kept
 * (their elements certify as HV_ST_NONFINITE, as with every reader).
 * Same contract as hv_read_msh() (also HV_EUNSUPPORTED: not an Exodus file). */
int hv_read_exodus(const char *path, hv_mesh *mesh, char *err, size_t errlen);
#define HV_EXODUS_TYPE0 2000 /* apart from CGNS (1000..1100) and MFEM (< 1000) */
/* The Exodus topology of a kept but skipped element of hv_read_exodus
 * ("PYRAMID13", "SHELL"), or NULL when gmsh_type is not one.
 * [in]  gmsh_type  an element's gmsh_type
 * [out] lower      NULL, or 1 for lower-dimensional topologies (shells, beams...) */
const char *hv_exodus_type_name(int gmsh_type, int *lower);
/* 1 when this build reads Exodus II files (make EXODUS=1). */
int hv_have_exodus(void);

/* Read a Medit / Gamma Mesh Format file (libMeshb's format, read without
 * libMeshb): ASCII .mesh or binary .meshb, versions 1 to 4, either byte order.
 * Vertices, Edges, Triangles, Quadrilaterals, Tetrahedra, Pyramids, Prisms,
 * Hexahedra and the high-order keywords (TrianglesP2-P4, QuadrilateralsQ2-Q3,
 * TetrahedraP2-P4, PrismsP2, HexahedraQ2-Q3) become the Gmsh element of the
 * same shape and order (nodes in Gmsh order: through the file's ...Ordering
 * keyword when it has one, else the order Gmsh reads and writes); BezierBasis 1
 * gives basis HV_BEZIER.  Keywords without a known node order
 * (QuadrilateralsQ3, HexahedraQ2/Q3 without their Ordering) and kinds hovalid
 * does not certify (P2-P4 pyramids, P3-P4 prisms, Q4) are kept and skipped with
 * gmsh_type -(HV_MEDIT_TYPE0 + keyword code) (hv_medit_type_name names them).
 * Element ids: the 1-based position of the element among all element keywords
 * of the file, in file order.  Same contract as hv_read_msh() ("file:line:
 * message" for ASCII files, "file: message" naming the keyword and its byte
 * offset for binary ones). */
int hv_read_medit(const char *path, hv_mesh *mesh, char *err, size_t errlen);
#define HV_MEDIT_TYPE0 3000 /* apart from CGNS (1000..1100) and Exodus (2000..) */
/* [in] gmsh_type  an hv_mesh element type.  Returns the Medit keyword of a
 * kept but skipped Medit element ("HexahedraQ2"), or NULL when gmsh_type is
 * not one. */
const char *hv_medit_type_name(int gmsh_type);

/* Read any mesh file hovalid reads, chosen by its content (hv_detect_format).
 * [in]  path    a file, or "-" for standard input
 * [out] mesh    filled (free with hv_mesh_free) for .msh, VTK, MFEM and CGNS files
 * [out] nurbs   filled (free with hv_nurbs_mesh_free) for MFEM NURBS files;
 *               the one not filled is zeroed (freeing it is harmless)
 * [out] format  the hv_format found
 * [out] err     "file:line: message", or for another format "file: this looks
 *               like ..., not a mesh hovalid reads (...)"
 * Returns 0, HV_EINVAL, HV_EIO, HV_EFORMAT, HV_EUNSUPPORTED (a format hovalid
 * does not read) or HV_ENOMEM. */
int hv_read_mesh(const char *path, hv_mesh *mesh, hv_nurbs_mesh *nurbs, int *format, char *err,
                 size_t errlen);

/* ---- Output files ----------------------------------------------------------- */

/* Write a mesh with its results as a VTK XML unstructured grid (.vtu) for
 * ParaView / VTK.  Cells in VTK's node order: the classic linear and quadratic
 * cells where VTK has the same element, Lagrange cells (69-73) for the higher
 * orders, Bezier cells (76-80) for basis HV_BEZIER, with the point array
 * RationalWeights when the mesh has weights.  An element no VTK cell is (a
 * curved pyramid -- VTK's are not Gmsh's --, nodes not at equispaced points,
 * orders VTK's tables lack) becomes the straight cell of its corners; a type
 * hovalid does not know, a poly-vertex of its nodes.  Per cell (CellData):
 * hovalid_verdict (Int8: hv_verdict), hovalid_status (Int8: hv_status),
 * hovalid_jmin_lower, hovalid_jmin_upper, hovalid_jmin_ratio (Float64:
 * jmin_lower / jmax_upper rounded down, a proved lower bound of
 * min J / max J when positive; NaN for skipped elements), hovalid_id (Int64:
 * the element's tag).  DataArrays inline binary (base64, UInt64 headers).
 * [in]  path  the file ("-": standard output); written beside itself and
 *             renamed when complete: a failure leaves no partial file
 * [in]  mesh  the mesh;  res: NULL (no results: skipped everywhere) or
 *             mesh->nelem results (hv_certify_mesh)
 * [in]  keep  NULL (every element), or per element nonzero to write it (then
 *             only the nodes of written elements, in their order)
 * [out] err   NULL, or a buffer of errlen bytes: "path: cannot write: why"
 * Returns 0, HV_EINVAL (path or mesh NULL, a node index out of range),
 * HV_EIO or HV_ENOMEM. */
int hv_write_vtu(const char *path, const hv_mesh *mesh, const hv_result *res, const unsigned char *keep,
                 char *err, size_t errlen);

/* Write a mesh with its results as a Gmsh MSH 4.1 file: one entity per
 * dimension, the elements with their tags (the mesh's tags when increasing
 * and in 1..INT_MAX, else 1-based positions), and one $ElementData view per
 * array of hv_write_vtu(), named the same.  Elements whose nodes Gmsh would
 * read as another element (basis HV_BEZIER, rational or not: .msh has no
 * weights; HV_NODES_OTHER of order >= 2) are written as the straight element
 * of their corners; elements of a type Gmsh lacks are left out.
 * [in]  binary  0: ASCII, 1: binary (native byte order, size_t of 8 bytes)
 * [in]  path, mesh, res, keep; [out] err: as hv_write_vtu()
 * Returns 0, HV_EINVAL, HV_EIO, HV_ENOMEM, or HV_EUNSUPPORTED (more than
 * INT_MAX elements without usable tags). */
int hv_write_msh(const char *path, const hv_mesh *mesh, const hv_result *res, const unsigned char *keep,
                 int binary, char *err, size_t errlen);

/* Write the witness points of the invalid elements (witness_xyz; in the
 * plane's z for a planar 2D mesh).
 * [in]  pos   0: a .vtu of VTK vertices with CellData hovalid_id (Int64, the
 *             element's tag) and hovalid_status (Int8); 1: a Gmsh list-based
 *             view "hovalid_witnesses" of scalar points SP whose value is the
 *             element's tag
 * [in]  path, mesh; res: mesh->nelem results; [out] err: as hv_write_vtu()
 * Returns 0, HV_EINVAL, HV_EIO or HV_ENOMEM. */
int hv_write_witnesses(const char *path, int pos, const hv_mesh *mesh, const hv_result *res, char *err,
                       size_t errlen);

/* Write B-spline/NURBS patches with their results as a .vtu: one VTK Bezier
 * quadrilateral (77) or hexahedron (79) per non-empty knot span, its control
 * points the span's Bezier extraction (rounded; the certification used the
 * exact one), its degrees in the CellData array HigherOrderDegrees (a span of
 * degrees 2 x 1 stays 2 x 1), the weights as the point array RationalWeights
 * when any patch is rational (1 for a B-spline's points).  Every cell has
 * its own points.  CellData: the arrays of hv_write_vtu(), hovalid_id the
 * span's running number from 1 (the order of hv_certify_patches: patch by
 * patch, direction 0 fastest), hovalid_patch (Int64, from 1) and hovalid_span
 * (Int64, 3 components: the span's indices from 0, as the CLI's
 * "patch:P:I:J[:K]" ids).
 * [in]  path      as hv_write_vtu()
 * [in]  patches   npatch >= 0 patches, all of one dim
 * [in]  res       NULL, or one result per span (hv_certify_patches' order)
 * [in]  keep      NULL, or per span nonzero to write it
 * [in]  mirror    NULL, or per span nonzero to write that cell mirrored:
 *                 directions 0 and 1 swapped (degrees too), its orientation
 *                 reversed (J -> -J): what --fix-reversed writes
 * [out] err       as hv_write_vtu()
 * Returns 0, HV_EINVAL (path NULL, npatch < 0, patches NULL with npatch > 0,
 * a patch failing hv_patch_check, patches of two dims), HV_EIO or HV_ENOMEM. */
int hv_write_vtu_patches(const char *path, const hv_patch *patches, int npatch, const hv_result *res,
                         const unsigned char *keep, const unsigned char *mirror, char *err, size_t errlen);

/* The spans of patches as a mesh of straight quadrilaterals (2D) or hexahedra
 * (3D) through the spans' corners, one element per span in the order of
 * hv_certify_patches' results, tags from 1: what hv_write_msh() (Gmsh has no
 * rational elements) and hv_write_witnesses() write for patches.  Corners are
 * shared within a patch, not between patches.
 * [in]  patches  npatch >= 0 patches, all of one dim
 * [out] mesh     free with hv_mesh_free() (zeroed on failure)
 * Returns 0, HV_EINVAL (mesh NULL, npatch < 0, patches NULL with npatch > 0, a
 * patch failing hv_patch_check, patches of two dims) or HV_ENOMEM. */
int hv_patches_mesh(const hv_patch *patches, int npatch, hv_mesh *mesh);

/* Certify every element of a mesh with OpenMP (identical results for any
 * thread count).  Elements whose dimension is below mesh->dim, or whose type is
 * not supported, get verdict HV_SKIPPED.  The 2D elements of a mesh that is not
 * in a plane z = const (mesh->planar 0) are certified as surfaces
 * (hv_certify_surface); rational ones are skipped (HV_SKIP_NOT_PLANAR).
 * [in]  ctx, mesh, opt (NULL: defaults)
 * [in]  nthreads  0: OpenMP's default
 * [out] res       caller array of mesh->nelem results
 * Returns 0 or a negative HV_E... code: HV_EINVAL when a certified element's
 * node count (conn_ptr) is not its type's, or when basis says HV_BEZIER for a
 * pyramid or serendipity type (Lagrange nodes only) (node indices are not
 * checked: the readers give indices < nnodes, a caller building a mesh must
 * too). */
int hv_certify_mesh(const hv_context *ctx, const hv_mesh *mesh, const hv_options *opt,
                    int nthreads, hv_result *res);

/* hv_certify_mesh() on elements first .. first + count - 1 only: res[i] is the
 * result of element first + i, the same as hv_certify_mesh() gives it.  Lets a
 * caller certify a large mesh in blocks through one small, reused result
 * buffer (the command-line tool does: less memory, no page faults on a buffer
 * of mesh->nelem results).
 * [in]  first, count  a range within [0, mesh->nelem)
 * [out] res           caller array of count results
 * Returns 0, HV_EINVAL (range outside the mesh) or a negative HV_E... code. */
int hv_certify_mesh_range(const hv_context *ctx, const hv_mesh *mesh, const hv_options *opt,
                          int nthreads, size_t first, size_t count, hv_result *res);

/* Build now the tables of the element types that hv_certify_mesh() would
 * certify in this mesh.  A context builds each type's tables on first use
 * (inside the first certification of that type: 0.1 ms for a P2 tet, a few
 * ms for the largest types; thread-safe either way); call this to have that
 * done before a timed or latency-bound certification, or to see an allocation
 * failure before it.  The command-line tool does, before its timer starts.
 * [in]  ctx, mesh
 * Returns 0, HV_EINVAL (ctx or mesh NULL) or HV_ENOMEM. */
int hv_context_prepare(const hv_context *ctx, const hv_mesh *mesh);

#ifdef __cplusplus
}
#endif
#endif
