/* Internal declarations shared by the library's modules (not installed). */
#ifndef HV_INTERNAL_H
#define HV_INTERNAL_H

#include <stdarg.h>
#include <pthread.h>
#include <math.h>
#include <string.h>
#include "hovalid.h"
#include "tables.h"

#ifdef HV_HAVE_GMP
#include <gmp.h>
#endif

/* Largest degree of one simplex factor of a Bernstein space.  Rational P4 tet:
 * S has degree (n+1)(p-1) = 12; rational Q3 hex unreduced: 4p-1 = 11. */
#define HV__MAXDEG 16
#define HV__MAXF 3   /* factors of a space: hex = 3 segments */
/* Functions of the 4-lane path (lane l of entry j at A[4 j + l]) are also
 * built for AVX2 and for x86-64-v4 (AVX-512: the same 4-lane vectors, but 32
 * registers instead of 16, so the P2 tet kernel keeps its values in registers
 * instead of spilling a third of them: 1.04-1.10x on the benchmark meshes)
 * and chosen at load time (GCC, x86-64): the same operations, 4 lanes per
 * instruction; no FMA (-ffp-contract=off: the compiler never fuses, whatever
 * the ISA; `make test` checks that the library holds no FMA instruction), so
 * the same doubles in every clone. */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(HV_NO_CLONES)
#define HV__WIDE __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))
#else
#define HV__WIDE
#endif
/* inlined whatever its size: a lane function instantiated with constant
 * sizes inside an HV__WIDE one (and so built for AVX2 there too) */
#ifdef __GNUC__
#define HV__INLINE inline __attribute__((always_inline))
#else
#define HV__INLINE inline
#endif
#define HV__MAXK 4   /* size of the determinant: 4 for rational volumes */

/* Table of the multi-indices (a_0..a_m), |a| = d, of one simplex factor. */
typedef struct {
  int m, d, n;            /* dimension, degree, count = binom(d+m, m) */
  unsigned char *alpha;   /* n x 4: a_0..a_m */
  int *rank;              /* (d+1)^m entries: rank[a_1 + (d+1) a_2 + ...] */
  double *multinom;       /* n: d! / (a_0! ... a_m!) */
} hv__simplex;

/* A Bernstein space: tensor product of simplex factors (segment = 1-simplex).
 * Flat index = sum_f local_f * stride[f], factor 0 varying slowest. */
typedef struct {
  int nf;
  int fdim[HV__MAXF], fdeg[HV__MAXF];
  int stride[HV__MAXF];
  int n;
} hv__space;

/* The lines along which one edge split runs: for factor f and edge (i, j) of
 * that factor, every set of coefficients with all other indices fixed and
 * a_i + a_j = s, listed from the i end (a_i = s) to the j end. */
/* A generated straight-line split (splits_gen.c): the same doubles as the
 * table-driven hv__split_d on the same lines, and in st[0..3] the min (NaN
 * when a value is not finite) and the max |value| of left, then of right. */
typedef void (*hv__split_kernel)(const double *restrict in, double *restrict left, double *restrict right,
                                 double *restrict st);
hv__split_kernel hv__split_kernel_for(int gmsh_type, int split);

typedef struct {
  int f, vi, vj;          /* factor and edge */
  int nlines;
  int *off;               /* nlines + 1 offsets into idx */
  int *idx;               /* flat indices */
  hv__split_kernel kern;  /* NULL, or the generated split of these lines */
} hv__lines;

/* A bilinear product table A x B -> C: out[i * nb + j] = flat index in C. */
typedef struct {
  int na, nb;
  int *out;
} hv__prod;

/* A generated straight-line kernel (kernels_gen.c): normalized nodes X (Gmsh
 * order) -> control net Q and coefficients N, the same doubles as jacobian.c. */
typedef void (*hv__kernel)(const double *restrict X, double *restrict Q, double *restrict N);
hv__kernel hv__kernel_for(int gmsh_type);
/* The same for four elements at once: X, Q, N lane-major (entry i of element l at [4 i + l]). */
hv__kernel hv__kernel4_for(int gmsh_type);

/* Everything needed to compute the sign polynomial of one element type. */
typedef struct {
  const hv__gmsh_type *gt;  /* Gmsh facts (Lagrange conversion) */
  int shape, order, rational;
  int surface;              /* 1: a 2D type in 3D space; the sign polynomial is
                               S = det[x_xi, x_eta, n0] = n . n0 (jacobian.c) */
  int n;                    /* coordinates per point: the parametric dimension, 3 for surfaces */
  int pdim;                 /* parametric dimension */
  int k;                    /* determinant size: n, or n + 1 when rational */
  int nnodes;               /* input points (Gmsh nodes, or control points) */
  int ncp;                  /* rows of the conversion = cp.n (nnodes but for serendipity
                               types and pyramids) */
  hv__space cp;             /* control net */
  int *cp_of_row;           /* ncp: flat control index of conversion row i (Lagrange), or of
                               input point i (Bezier input: only where ncp == nnodes) */
  /* derivative vectors: D_v[t] = wt * (Q[plus] - Q[minus]) (minus < 0: no minus) */
  hv__space dsp[HV__MAXK];
  int *dplus[HV__MAXK], *dminus[HV__MAXK];
  double *dwt[HV__MAXK];
  /* determinant products: k = 2: p01 (D0 x D1 -> J);
   * k = 3: p12 (D1 x D2 -> S12), p0 (D0 x S12 -> J);
   * k = 4: p01 (D0 x D1 -> S01), p23 (D2 x D3 -> S23), p0 (S01 x S23 -> J) */
  hv__space s12sp, s23sp;
  hv__prod p01, p12, p23, p0;
  hv__space jsp;            /* space of J (or S) */
  double *jmul;             /* per coefficient: 1 / multinomial, as divisor C_gamma */
  double *jdiv;             /* C_gamma (exact integer in a double) */
  int ncorner;
  int *corner;              /* flat indices of the corner coefficients */
  int *corner_vtx;          /* per corner, per factor: vertex number (ncorner x nf) */
  int nsplit;               /* number of distinct edge splits */
  hv__lines *split;         /* per split */
  double dscale;            /* J_true = dscale * N / (den^n 2^(shift)) */
  double err_gamma;         /* gamma_K of the circuit from the control net (see jacobian.c) */
  double gabs;              /* max_g of the circuit's sum of |monomials| at |Q| = 1 */
  double conv_gamma;        /* Lagrange: |Q^ - Q| <= conv_gamma * Xmax_c */
  hv__kernel kernel;        /* Lagrange polynomial fast path, or NULL */
  hv__kernel kernel4;       /* the same, four elements at once */
  int vtx_node[64];         /* input point at vertex sum_f v_f 4^f of the element (v_f: the
                               barycentric coordinate of factor f that is 1), -1: none */
  size_t work;              /* hv__jacobian_work() */
  /* probe tables (certify.c): per factor f of jsp, the factor's Bernstein
   * basis at every point q/4 of the quarter lattice of its simplex (the points
   * of ctx->simp[m][4], in their order): probe_tab[f][p * n_f + loc] */
  double *probe_tab[HV__MAXF];
  /* Lagrange plans: the nodes' shape functions at the quarter-lattice points
   * of the control net's element (per factor the points of ctx->simp[m][4],
   * factor 0 slowest): wit_tab[p * nnodes + j] = L_j(point p), so that a
   * witness there (most interior ones: the probe's) is placed in nnodes
   * products instead of a conversion of the whole net.  NULL otherwise. */
  double *wit_tab;
  int nwit;                 /* its points */
  /* edge probes (certify.c), single-simplex plans (triangles, tetrahedra)
   * only, else nedge = 0: edge e runs from vertex edge_vtx[2 e] to vertex
   * edge_vtx[2 e + 1] of the reference simplex, and edge_idx[e (d + 1) + t]
   * is the flat index of its coefficient a_vi = d - t, a_vj = t (d = jsp's
   * degree); at the points s_p = edge_s[p] (dyadic, in (0, 1), coarse to
   * fine) edge_tab[p (d + 1) + t] = C(d, t) (1 - s_p)^(d - t) s_p^t, exact */
  int nedge, nepts;
  int *edge_vtx, *edge_idx;
  double *edge_s, *edge_tab;
  double scale0[2];         /* dscale / den^n for Bezier [0] and Lagrange [1] input */
#ifdef HV_HAVE_GMP
  mpz_t lcm;                /* L = lcm of C_gamma; N' = b * (L / C_gamma) is an integer */
  mpz_t *jint;              /* per coefficient: L / C_gamma */
#endif
} hv__plan;

/* a plan's state: no such plan, not built yet, built; or the (negative) HV_E...
 * error of a build that failed */
enum { HV__PLAN_NONE, HV__PLAN_TODO, HV__PLAN_BUILT };
/* A context's plans are built on first use (elements.c, plan_get): building
 * all of them took 20-40 ms, which every run of the tool paid for the one or
 * two types its mesh has.  Thread-safe: a plan's state is read with acquire
 * and set with release once it is whole, and it is built under the lock. */
struct hv_context {
  hv__simplex simp[4][HV__MAXDEG + 1]; /* [m][d], m = 1..3 */
  int nplan;                 /* 3 per entry of hv__gmsh_types: polynomial, rational, surface */
  hv__plan *plan;
  _Atomic int *state;        /* per plan: an HV__PLAN_... state, or a build's error */
  pthread_mutex_t *lock;     /* held while a plan is built */
};

/* Per-thread scratch; grows as needed, never shrinks. */
struct hv_workspace {
  const hv_context *ctx;
  double *buf;   size_t nbuf;      /* float pipeline */
  double *pool;  size_t npool;     /* float sub-domain nets, slot * nj */
  void *nodes;   size_t ncap;      /* sub-domain records (one per slot) */
  int *heap;                       /* ncap entries */
  int *freel;                      /* ncap entries: free slots */
#ifdef HV_HAVE_GMP
  mpz_t *zbuf;   size_t nzbuf;     /* exact pipeline */
  mpz_t *zpool;  size_t nzpool;    /* exact nets */
#endif
};

/* bernstein.c */
int hv__simplex_build(hv__simplex *s, int m, int d);
void hv__simplex_free(hv__simplex *s);
void hv__space_init(hv__space *sp, int nf, const int *fdim, const int *fdeg,
                    const hv_context *ctx);
/* decode flat -> per-factor multi-index (a[f][0..m]) */
void hv__space_alpha(const hv_context *ctx, const hv__space *sp, int flat, int a[HV__MAXF][4]);
int hv__space_rank(const hv_context *ctx, const hv__space *sp, int a[HV__MAXF][4]);
double hv__space_multinom(const hv_context *ctx, const hv__space *sp, int flat);
int hv__prod_build(const hv_context *ctx, const hv__space *a, const hv__space *b,
                   const hv__space *c, hv__prod *p);
int hv__lines_build(const hv_context *ctx, const hv__space *sp, int f, int vi, int vj,
                    hv__lines *l);
void hv__lines_free(hv__lines *l);
/* de Casteljau at t = 1/2 along every line: in -> left (near vi), right (near
 * vj), from the line tables (certify.c's float loop calls l->kern instead
 * when the lines have a generated kernel: the same doubles). */
void hv__split_d(const hv__lines *l, const double *in, double *left, double *right);
/* Evaluate a Bernstein polynomial of space sp (true coefficients) at a point
 * given per factor in barycentric coordinates lam[f][0..m]. */
double hv__space_eval(const hv_context *ctx, const hv__space *sp, const double *coef,
                      double lam[HV__MAXF][4]);

/* elements.c */
/* The plan of type t: variant 0 polynomial, 1 rational, 2 surface (a 2D type
 * in 3D, polynomial only), built now if it was not.  Returns 0 with *pl set,
 * HV_EUNSUPPORTED when the type has no such plan, or the error of its build
 * (HV_ENOMEM), again on every later call. */
int hv__plan_get(const hv_context *ctx, const hv_elemtype *t, int variant, const hv__plan **pl);
/* plan k (3 i + variant for entry i of hv__gmsh_types) built, or NULL: for
 * tests that walk every plan */
const hv__plan *hv__plan_at(const hv_context *ctx, int k);
/* the same, NULL when hv__plan_get fails */
const hv__plan *hv__plan_find(const hv_context *ctx, const hv_elemtype *t, int rational);
/* the surface plan of a 2D type (polynomial only), or NULL */
const hv__plan *hv__plan_find_surface(const hv_context *ctx, const hv_elemtype *t);
const hv__gmsh_type *hv__gmsh_find(int gmsh_type);
/* A plan for a Bezier box of degrees deg[0..dim-1], control points in tensor
 * order (direction 0 fastest); owned by the caller, free with hv__plan_free. */
int hv__plan_new_box(const hv_context *ctx, int dim, const int *deg, int rational, hv__plan **pl);
void hv__plan_free(hv__plan *pl);

/* jacobian.c: the float pipeline.
 * [in] xyz (Lagrange nodes or control points), weights (NULL or rational)
 * [out] N (jsp.n), *err (uniform proved bound), *scale and *sexp (J_true =
 * N * scale * 2^sexp, scale a normal double known within the rounding noted in
 * certify.c; the power of two apart, it may be outside the doubles).
 * Returns 0, or HV_ST_NONFINITE / HV_ST_BADWEIGHT as a positive status. */
int hv__jacobian_d(const hv__plan *pl, int lagrange, const double *xyz, const double *w,
                   double *N, double *err, double *scale, int *sexp, double *work);
size_t hv__jacobian_work(const hv__plan *pl);
/* The absolute term of the float net's bound (underflow; derived in the header
 * of jacobian.c) and the bound itself from pq = prod qmax_c and dp =
 * prod (qmax_c + delta_c) - prod qmax_c (part (b) there): jacobian.c's
 * paths and the 4-lane path of certify.c */
#define HV__TINY 0x1p-800
static inline double hv__bound_from(double gabs, double err_gamma, double pq, double dp) {
  return gabs * (err_gamma * pq + dp) * (1 + 16 * 0x1p-53) + HV__TINY;
}
static inline double hv__bound_of(const hv__plan *pl, double pq, double dp) {
  return hv__bound_from(pl->gabs, pl->err_gamma, pq, dp);
}
/* The 4-lane path (certify.c) for a run of groups of four consecutive
 * elements e0 + 4 g + l (g < ngroup) of pl's type in mesh m (no basis array):
 * the nodes, the net and the sufficient test in lanes, the same doubles as
 * element by element (hv_certify on each), results in res[4 g + l]; it stops
 * at the first group where the test does not prove all four valid (or their
 * types or node counts differ, or a lane is outside the common range) and
 * returns the number of groups done; *have = 1 when it stopped at a group
 * whose front it computed: that group's N4 (4 * 256 doubles), err4 and ok as
 * hv__lanes_front gives them.  Only for no jmax, not exact-always: the caller
 * checks. */
long long hv__lanes_run(const hv__plan *pl, const hv_mesh *m, long long e0, long long ngroup, hv_result *res,
                        double *N4, double *err4, int *ok, int *have);
/* the nodes to the net in lanes (what hv__lanes_run starts with): node i of
 * lane l at xyz + 3 cn[l][i]; X4, Q4, N4 lane-major, err4[l] the bound,
 * ok[l] = 1 when lane l is in the common case (no power of two, finite) */
void hv__lanes_front(const hv__plan *pl, const double *xyz, const size_t *const *cn, double *X4,
                     double *Q4, double *N4, double *err4, int *ok);
/* Steps 3-5 on a given control net Q (cp order, k components) known within
 * delta[c] per component: N and its proved error bound (work: jacobian_work). */
int hv__net_d(const hv__plan *pl, const double *Q, const double *delta, double *N, double *err,
              double *work);
/* dscale / den^n: J_true = N * scale0 * 2^(-shift) */
double hv__scale0(const hv__plan *pl, int lagrange);
/* The fixed vector n0 of a surface element, from its vertices: the vertex
 * triangle's normal (x1 - x0) x (x2 - x0), or for quads the cross product of
 * the diagonals (x2 - x0) x (x3 - x1) (the bilinear quad's area vector, times
 * 2), each operation rounded as if the exponent range were unbounded, and
 * when a component would then be outside the normal doubles, all three times
 * one power of two (n . n0 keeps its sign; no underflow to 0, no overflow):
 * the float and exact paths use these same doubles as exact data.  Returns 0,
 * or HV_ST_NONFINITE (a non-finite vertex difference). */
int hv__surface_normal(const hv__plan *pl, const double *xyz, double n0[3]);

/* exact.c */
#ifdef HV_HAVE_GMP
int hv__jacobian_z(const hv__plan *pl, int lagrange, const double *xyz, const double *w,
                   mpz_t *N, mpz_t *work, int *zexp);
size_t hv__jacobian_zwork(const hv__plan *pl);
/* steps 3-5 on an integer control net Q (cp order, k components); work: the
 * part of hv__jacobian_zwork() after 4 (nnodes + cp.n) entries */
int hv__net_z(const hv__plan *pl, mpz_t *Q, mpz_t *N, mpz_t *work);
void hv__split_z(const hv__lines *l, mpz_t *in, mpz_t *left, mpz_t *right, int deg, mpz_t *tmp);
#endif

/* an hv_elemtype.basis the certifying functions take (HV_NODES_OTHER is an
 * hv_mesh marker only) */
static inline int hv__basis_valid(int b) {
  return b == HV_LAGRANGE || b == HV_BEZIER || b == HV_SERENDIPITY || b == HV_GAUSS_LOBATTO ||
         b == HV_VTK_SERENDIPITY || b == HV_FUENTES || b == HV_BERGOT_POS || b == HV_CLOSED_GL;
}
/* nodes at irrational points, decided by gl.c's float net (HV_GAUSS_LOBATTO,
 * HV_CLOSED_GL) */
static inline int hv__basis_gl(int b) { return b == HV_GAUSS_LOBATTO || b == HV_CLOSED_GL; }
/* gl.c / gl_gen.c (tools/gen_gl_tables.py): MFEM Gauss-Lobatto nodes */
#define HV__GL_MAXN 128 /* rows (and nodes) of the largest table: the P4 pyramid's 125 rows; only the Gauss-Lobatto path's stack buffers (gl.c, hv__certify_gl) use it */
typedef struct {
  int gmsh, basis;          /* Gmsh type; its node set: HV_GAUSS_LOBATTO or HV_CLOSED_GL */
  int nnodes, nrows, maxnz; /* rows of C (nnodes, or a pyramid's
                                     (p+1)^3); non-zeros of the fullest row of C */
  double lsum;             /* max_i sum_j |C_ij|, rounded up */
  const double *C;         /* nrows x nnodes, row i: control point of node i's lattice (pyramids:
                              the plan's control point row i, cp_lattice order) */
} hv__gl_type;
extern const hv__gl_type hv__gl_types[];
extern const int hv__gl_ntypes;
const hv__gl_type *hv__gl_find(int gmsh_type, int basis); /* NULL: no such table */
/* The float control net of a Gauss-Lobatto element (xyz: pl->k coordinates per
 * node): Q (cp order, plus the n0 row of a surface) for the coordinates times
 * 2^s, each component within delta[c] of the exact net, *shift = k s; xb: the
 * Bezier control points in row order (approximate, for physical points;
 * complete types: node order, pyramids: the collapsed net's cp_lattice order).
 * Returns 0, HV_ST_NONFINITE or HV_EINVAL. */
int hv__gl_net(const hv__plan *pl, const hv__gl_type *g, const double *xyz, double *Q, double *delta,
               int *shift, double *xb);
/* hv_certify for such an element (plan of the Lagrange type of the same shape) */
int hv__certify_gl(hv_workspace *ws, const hv__plan *pl, int basis, const double *xyz, const hv_options *opt,
                   hv_result *res);

/* io/vtk_gen.c: VTK cell types (tools/gen_vtk_tables.py) */
typedef struct {
  int vtk, npts;            /* VTK cell type and its number of points (0: any, skipped) */
  int gmsh;                 /* the Gmsh type of the same element */
  int basis;                /* hv_basis; 0 with npts 0 */
  const unsigned char *perm;/* VTK point k is Gmsh node perm[k] */
} hv__vtk_type;
extern const hv__vtk_type hv__vtk_types[];
extern const int hv__vtk_ntypes;

/* nurbs.c: x(u, v[, w]) of a patch through its Bezier extraction */
int hv__patch_eval(const hv_patch *p, const double *uvw, double *xyz);
/* the homogeneous Bezier net of one span, tensor order (for tests) */
int hv__patch_span_net(const hv_patch *p, const int *span, double *Q);
/* every span's Bezier net, Cartesian points and weights (x, y, z, w), for the writers */
int hv__patch_nets(const hv_patch *p, double *out);
/* VTK's point number of lattice point (i, j[, k]) of a Lagrange/Bezier quadrilateral
 * or hexahedron of degrees deg (vtkHigherOrderQuadrilateral/Hexahedron::PointIndexFromIJK) */
int hv__vtk_quad_index(int i, int j, const int *deg);
int hv__vtk_hex_index(int i, int j, int k, const int *deg);

/* io/msh.c: decimal -> double, the same result as strtod (t need not be
 * NUL-terminated at n, but a separator or NUL must follow); 0 if not a number */
int hv__parse_double(const char *t, size_t n, double *v);
/* hv_read_msh() with the parallel ASCII path's segment size in lines (0: the
 * token parser alone) and, in *nfast if not NULL, the number of sections that
 * path read: for tests, which compare the two paths */
#define HV__MSH_SEG 4096
int hv__read_msh(const char *path, hv_mesh *m, char *err, size_t errlen, size_t seg, int *nfast);

/* certify.c: 0, or HV_EFPENV when the calling thread does not round to
 * nearest (every error bound assumes it) */
int hv__fpenv_check(void);
/* certify.c: 0, or HV_EINVAL for options outside their documented ranges */
int hv__options_check(const hv_options *o);
/* hv_certify() once the plan is known (no argument checks) */
int hv__certify_plan(hv_workspace *ws, const hv__plan *pl, int lagrange, const double *xyz,
                     const double *w, const hv_options *opt, hv_result *res);
/* The sufficient test alone on a float net (entry i at N[i * stride]): when
 * every coefficient exceeds err, fills res (valid) exactly as hv__certify_net
 * would and returns 1; else returns 0 and leaves res alone. */
int hv__sufficient(const hv__plan *pl, const double *N, int stride, double err, double scale,
                   int sexp, hv_result *res);
/* hv__sufficient for four nets in lanes (coefficient i of lane l at N4[4 i + l],
 * its bound err4[l]): lanes with use[l] = 0 are left alone; done[l] = the
 * return value of hv__sufficient for lane l (res[l] filled when 1). */
void hv__sufficient4(const hv__plan *pl, const double *N4, const double *err4, double scale,
                     const int *use, int jmax, int *done, hv_result *res);
/* max J <= the largest coefficient (J is a convex combination of them) + err,
 * rounded up and scaled up: +inf when a coefficient is not finite (the
 * hv_result.jmax_upper of every path) */
double hv__net_max_up(const double *N, int n, int stride, double err, double scale, int sexp);
/* st4[2 l], st4[2 l + 1]: min and max |.| of lane l's net, as net_min finds
 * them (hv__certify_net's tested) */
void hv__lanes_stats(const double *N4, int nj, double *st4);

/* A net that does not come from nodes (a NURBS span): how to get its exact
 * integer net (N' with J_true = N' * fz * 2^fze, fz > 0 a normal double known
 * within a relative 3u, the power of two apart since it may be far outside the
 * doubles; returns 0 or a negative code) and the physical point of a
 * reference point. */
typedef struct hv__netsrc {
#ifdef HV_HAVE_GMP
  int (*exact_net)(const struct hv__netsrc *src, const hv__plan *pl, mpz_t *N, mpz_t *work,
                   size_t nwork, double *fz, int *fze);
#endif
  void (*point)(const struct hv__netsrc *src, const double *ref, double *xyz);
  const void *data;
} hv__netsrc;

/* The same once the float net is known: N (jsp.n doubles), err, scale and
 * sexp; the element is xyz/w (lagrange: its basis), or src when src is not
 * NULL.  tested not NULL: the caller already ran the sufficient test on this
 * net and it failed (it is not run again), and tested[0] is min N (NaN when a
 * coefficient is not finite, as net_min gives it), tested[1] max |N|. */
int hv__certify_net(hv_workspace *ws, const hv__plan *pl, int lagrange, const double *xyz,
                    const double *w, const hv__netsrc *src, const hv_options *opt,
                    const double *N, double err, double scale, int sexp, const double *tested,
                    hv_result *res);
/* hv__certify_net's first step on a Lagrange element whose net failed the
 * sufficient test (tested as there, scale with sexp 0), when a corner alone
 * decides it (invalid, a witness at a vertex): for a net in lanes (coefficient
 * i at N[i stride]).  Returns the index of the element's input point at the
 * witness, with res filled as hv__certify_net fills it but witness_xyz, which
 * is that point's coordinates (zeros past the mesh's dimension); -1 with res
 * untouched when hv__certify_net has to go on (no such corner, or
 * exact = always, or tested NULL). */
int hv__root_corner_lane(const hv__plan *pl, const double *N, int stride, double err, double scale,
                         const double *tested, const hv_options *opt, hv_result *res);

/* io/write.c: what the mesh writers share */
#include <stdio.h>
typedef struct {
  FILE *f;
  char *tmp;        /* the file while written (renamed to path when complete), or NULL */
  const char *path;
  int direct;       /* not a regular file (a FIFO, /dev/stdout): written as it goes */
} hv__wfile;
/* Opens path ("-": standard output) for writing through a temporary file
 * beside it.  Returns 0, HV_EIO ("path: cannot write: why" in err), HV_ENOMEM. */
int hv__wopen(hv__wfile *w, const char *path, char *err, size_t errlen);
/* Closes w: with rc == 0, completes it (flush, rename); otherwise, or when
 * that fails, removes the temporary file.  Returns rc, or HV_EIO. */
int hv__wclose(hv__wfile *w, int rc, char *err, size_t errlen);
/* The nodes of the elements kept (keep NULL: all): map[i] is node i's new
 * 0-based index or SIZE_MAX (free() it); counts of nodes and elements kept. */
int hv__wsubset(const hv_mesh *m, const unsigned char *keep, size_t **map, size_t *nnodes, size_t *nelem);
/* the per-element arrays, named hv__warr_name[]: verdict, status, jmin_lower,
 * jmin_upper, jmin_ratio (then the id, named hv__warr_name[HV__WNARR]) */
#define HV__WNARR 5
extern const char *const hv__warr_name[HV__WNARR + 1];
void hv__wvalues(const hv_result *r, double v[HV__WNARR]);
/* jmin_lower / jmax_upper rounded down (NaN when jmax_upper is not a positive finite bound) */
double hv__jmin_ratio(const hv_result *r);
/* the corner count of a Gmsh type (its first nodes) and the linear type of
 * those corners; 0 for polygons, polyhedra, unknown types */
int hv__wcorners(const hv__gmsh_type *g, int *linear_gmsh);
/* the physical witness point of invalid element e (write_pos.c), and the
 * witnesses as VTK vertices (write_vtu.c, for hv_write_witnesses) */
void hv__witness_point(const hv_mesh *m, size_t e, const hv_result *r, double x[3]);
int hv__write_witness_vtu(const char *path, const hv_mesh *m, const hv_result *res, char *err, size_t errlen);

/* io/load.c: an input file into a fresh buffer (*buf, *len bytes, NUL after
 * them; free() it).  "-" reads standard input; a non-regular file is refused
 * without blocking.  Returns 0, HV_EIO (message "path: ..." in err) or
 * HV_ENOMEM. */
int hv__load_file(const char *path, char **buf, size_t *len, char *err, size_t errlen);
/* A reader of a loaded file (buf[len] == 0; it may write into buf). */
typedef int (*hv__buf_reader)(const char *path, char *buf, size_t len, hv_mesh *m, char *err, size_t errlen);
/* The public readers' frame: arguments checked, *m zeroed, the file loaded
 * and read by rd, freed.  notthis: NULL, or the message for a file rd declines
 * (HV_EUNSUPPORTED with no message), e.g. "not a CGNS file". */
int hv__read_file(const char *path, hv_mesh *m, char *err, size_t errlen, hv__buf_reader rd, const char *notthis);
/* The readers on a loaded file (buf[len] == 0; they may write into buf; the
 * caller frees it): what hv_read_msh / hv_read_vtk / hv_read_mfem_nurbs do
 * after hv__load_file.  path names the file in messages. */
int hv__read_msh_buf(const char *path, char *buf, size_t len, hv_mesh *m, char *err, size_t errlen,
                     size_t seg, int *nfast);
int hv__read_vtk_buf(const char *path, char *buf, size_t len, hv_mesh *m, char *err, size_t errlen);
int hv__read_mfem_mesh_buf(const char *path, char *buf, size_t len, hv_mesh *m, char *err, size_t errlen);
int hv__read_mfem_nurbs_buf(const char *path, char *buf, size_t len, hv_nurbs_mesh *m, char *err,
                            size_t errlen);
/* io/cgns.c: an HDF5 file already loaded (the CGNS library then opens it by
 * name; "-" through a temporary file).  HV_EUNSUPPORTED with err empty: not
 * a CGNS file (no CGNSLibraryVersion node); with err set: built without CGNS. */
int hv__read_cgns_buf(const char *path, char *buf, size_t len, hv_mesh *m, char *err, size_t errlen);
/* the Gmsh twin of a CGNS element type: returns its node count (0: none),
 * *gmsh_type, and *perm: perm[k] is the Gmsh node of CGNS node k */
int hv__cgns_map(int cgns_type, int *gmsh_type, const unsigned char **perm);
/* io/exodus.c: an Exodus file (the library opens path; buf, len: its bytes,
 * for the size bound and for standard input).  HV_EUNSUPPORTED with err empty:
 * a netCDF/HDF5 file that is not Exodus. */
int hv__read_exodus(const char *path, char *buf, size_t len, hv_mesh *m, char *err, size_t errlen);
/* io/exodus.c (EXODUS=1 builds): the walk of a classic netCDF header that
 * guards libnetcdf, alone (tools/fuzz/fuzz_exodus_header.c): 0, or
 * HV_EFORMAT/HV_ENOMEM with "path: message" in err */
int hv__exodus_check_header(const char *path, const char *buf, size_t len, char *err, size_t errlen);
/* io/medit.c: hv_read_medit() on a loaded file (HV_EUNSUPPORTED with err
 * empty: not a Medit file) */
int hv__read_medit_buf(const char *path, char *buf, size_t len, hv_mesh *m, char *err, size_t errlen);
/* io/load.c: a reader's message "path:line: message" ("path: message" when
 * line <= 0) into err (nothing when err is NULL or errlen 0) */
void hv__vmsg(char *err, size_t errlen, const char *path, long line, const char *fmt, va_list ap);
/* io/load.c: a reader's error state keeps its first error (later ones are its
 * consequences): when *rc is 0, the message as hv__vmsg and *rc = code;
 * returns *rc either way */
int hv__vfail(int *rc, int code, char *err, size_t errlen, const char *path, long line, const char *fmt, va_list ap);
/* ask for transparent huge pages on a large fresh buffer (advice only) */
void hv__hint_huge(void *p, size_t n);

/* Checked size arithmetic, the one place for it: *r = a + b or a * b;
 * returns 1 (and leaves *r unspecified) when the result does not fit. */
static inline int hv__add_ovf(size_t a, size_t b, size_t *r) { return __builtin_add_overflow(a, b, r); }
static inline int hv__mul_ovf(size_t a, size_t b, size_t *r) { return __builtin_mul_overflow(a, b, r); }
/* a * b bytes for an array of a elements of size b, refusing anything above
 * the limit (0: no limit but SIZE_MAX); returns 1 when too large */
static inline int hv__array_ovf(size_t a, size_t b, size_t limit, size_t *r) {
  return __builtin_mul_overflow(a, b, r) || (limit && *r > limit);
}

/* x^e for a small exponent e >= 0 (Bernstein monomials; cheaper than pow) */
static inline double hv__ipow(double x, int e) {
  double r = 1;
  while (e-- > 0) r *= x;
  return r;
}
/* rounding helpers: the next double toward +inf / -inf (nextafter, inline) */
static inline double hv__up(double x) {
  uint64_t b;
  if (x != x || x == (double)INFINITY) return x;
  if (x == 0) return 0x1p-1074;
  memcpy(&b, &x, 8);
  b = x > 0 ? b + 1 : b - 1;
  memcpy(&x, &b, 8);
  return x;
}
static inline double hv__down(double x) { return -hv__up(-x); }

#endif
