/* hovalid._core: the CPython extension over the public C API (include/hovalid.h).
 *
 * Only the CPython C API and the buffer protocol (PEP 3118): numpy arrays come
 * in and go out as buffers, made and checked by the Python layer
 * (hovalid/__init__.py), so the extension is built without numpy's headers and
 * does not depend on numpy's ABI (numpy 1 or 2, any version at run time).
 * Certification and reading run with the GIL released. */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include "hovalid.h"

static hv_context *g_ctx; /* read-only after creation: shared by every call and thread */

/* results per block: a small reused buffer whatever the mesh's size */
#define BLOCK 65536

/* the 8 output buffers of a Results: verdict, status (int32), jmin_lower,
 * jmin_upper (float64), witness_ref, witness_xyz (n x 3 float64), subdomains
 * (int32), exact (uint8) */
enum { O_VERDICT, O_STATUS, O_LO, O_HI, O_WREF, O_WXYZ, O_SUB, O_EXACT, O_N };
static const Py_ssize_t out_size[O_N] = {4, 4, 8, 8, 24, 24, 4, 1};

typedef struct {
  Py_buffer b[O_N];
  int held;
} outs_t;

static void outs_release(outs_t *o) {
  int i;
  for (i = 0; i < o->held; i++) PyBuffer_Release(&o->b[i]);
  o->held = 0;
}

/* the tuple of output buffers, each writable, contiguous and n entries long */
static int outs_get(PyObject *tup, size_t n, outs_t *o) {
  int i;
  o->held = 0;
  if (!PyTuple_Check(tup) || PyTuple_GET_SIZE(tup) != O_N) {
    PyErr_SetString(PyExc_TypeError, "outputs: a tuple of 8 buffers");
    return -1;
  }
  for (i = 0; i < O_N; i++) {
    if (PyObject_GetBuffer(PyTuple_GET_ITEM(tup, i), &o->b[i], PyBUF_WRITABLE | PyBUF_C_CONTIGUOUS)) {
      outs_release(o);
      return -1;
    }
    o->held++;
    if ((size_t)o->b[i].len != n * (size_t)out_size[i]) {
      outs_release(o);
      PyErr_Format(PyExc_ValueError, "output %d: %zd bytes, %zu needed", i, o->b[i].len, n * (size_t)out_size[i]);
      return -1;
    }
  }
  return 0;
}

static void outs_put(outs_t *o, size_t at, const hv_result *r, size_t n) {
  size_t i;
  int32_t *v = (int32_t *)o->b[O_VERDICT].buf + at, *st = (int32_t *)o->b[O_STATUS].buf + at;
  int32_t *sub = (int32_t *)o->b[O_SUB].buf + at;
  double *lo = (double *)o->b[O_LO].buf + at, *hi = (double *)o->b[O_HI].buf + at;
  double *wr = (double *)o->b[O_WREF].buf + 3 * at, *wx = (double *)o->b[O_WXYZ].buf + 3 * at;
  uint8_t *ex = (uint8_t *)o->b[O_EXACT].buf + at;
  for (i = 0; i < n; i++) {
    v[i] = r[i].verdict; st[i] = r[i].status; sub[i] = r[i].subdomains;
    lo[i] = r[i].jmin_lower; hi[i] = r[i].jmin_upper;
    memcpy(wr + 3 * i, r[i].witness_ref, sizeof r[i].witness_ref);
    memcpy(wx + 3 * i, r[i].witness_xyz, sizeof r[i].witness_xyz);
    ex[i] = (uint8_t)(r[i].exact != 0);
  }
}

static int set_options(hv_options *opt, int budget, int depth, int exact, int classify) {
  hv_options_default(opt);
  opt->max_subdomains = budget;
  opt->max_depth = depth;
  opt->exact = exact;
  opt->classify = classify;
  if (budget < 1 || depth < 0 || depth > 1000 || exact < 0 || exact > 2) {
    PyErr_SetString(PyExc_ValueError, "budget must be >= 1, max_depth 0..1000");
    return -1;
  }
  return 0;
}

static PyObject *hv_error(int rc) {
  if (rc == HV_ENOMEM) return PyErr_NoMemory();
  if (rc == HV_EINVAL || rc == HV_EUNSUPPORTED) PyErr_Format(PyExc_ValueError, "hovalid: %s", hv_strerror(rc));
  else PyErr_Format(PyExc_RuntimeError, "hovalid: %s", hv_strerror(rc));
  return NULL;
}

/* an optional read-only buffer (None: absent) of exactly len bytes */
static int opt_buffer(PyObject *obj, Py_buffer *b, size_t len, const char *what) {
  if (obj == Py_None) { b->obj = NULL; b->buf = NULL; return 0; }
  if (PyObject_GetBuffer(obj, b, PyBUF_C_CONTIGUOUS)) return -1;
  if ((size_t)b->len != len) {
    PyErr_Format(PyExc_ValueError, "%s: %zd bytes, %zu needed", what, b->len, len);
    PyBuffer_Release(b);
    b->obj = NULL;
    return -1;
  }
  return 0;
}

static void opt_release(Py_buffer *b) { if (b->obj) PyBuffer_Release(b); }

/* certify(xyz, dim, planar, gmsh_type, conn_ptr, conn, basis, weights,
 *         budget, max_depth, exact, classify, nthreads, outputs)
 * xyz: nnodes x 3 float64; gmsh_type: nelem int32; conn_ptr: nelem + 1 int64;
 * conn: int64; basis: None or nelem int32; weights: None or nnodes float64.
 * The Python layer has checked everything with messages naming the element;
 * what is checked again here only keeps a careless caller from a crash. */
static PyObject *py_certify(PyObject *self, PyObject *args) {
  Py_buffer bx, bt, bp, bc, bb = {0}, bw = {0};
  PyObject *basis, *weights, *outs_t_obj;
  int dim, planar, budget, depth, exact, classify, nthreads, rc = 0;
  hv_options opt;
  outs_t o;
  hv_mesh m;
  size_t i, ncon, *cp = NULL, *cc = NULL;
  hv_result *res = NULL;
  PyObject *ret = NULL;
  (void)self;
  if (!PyArg_ParseTuple(args, "y*iiy*y*y*OOiiiiiO", &bx, &dim, &planar, &bt, &bp, &bc, &basis, &weights,
                        &budget, &depth, &exact, &classify, &nthreads, &outs_t_obj))
    return NULL;
  memset(&m, 0, sizeof m);
  o.held = 0;
  m.nnodes = (size_t)bx.len / 24;
  m.nelem = (size_t)bt.len / 4;
  ncon = (size_t)bc.len / 8;
  if ((size_t)bx.len % 24 || (size_t)bt.len % 4 || (size_t)bc.len % 8 || (size_t)bp.len != 8 * (m.nelem + 1)) {
    PyErr_SetString(PyExc_ValueError, "certify: array sizes disagree");
    goto out;
  }
  if (set_options(&opt, budget, depth, exact, classify)) goto out;
  if (opt_buffer(basis, &bb, 4 * m.nelem, "basis") || opt_buffer(weights, &bw, 8 * m.nnodes, "weights")) goto out;
  if (outs_get(outs_t_obj, m.nelem, &o)) goto out;
  cp = malloc(sizeof(size_t) * (m.nelem + 1));
  cc = malloc(sizeof(size_t) * (ncon ? ncon : 1));
  res = malloc(sizeof(hv_result) * BLOCK);
  if (!cp || !cc || !res) { PyErr_NoMemory(); goto out; }
  {
    const int64_t *p = bp.buf, *c = bc.buf;
    if (p[0] != 0 || (size_t)p[m.nelem] != ncon) { PyErr_SetString(PyExc_ValueError, "certify: bad offsets"); goto out; }
    for (i = 0; i < m.nelem; i++) {
      if (p[i + 1] < p[i]) { PyErr_Format(PyExc_ValueError, "element %zu: bad offsets", i); goto out; }
      cp[i] = (size_t)p[i];
    }
    cp[m.nelem] = ncon;
    for (i = 0; i < m.nelem; i++) {
      size_t k;
      for (k = cp[i]; k < cp[i + 1]; k++) {
        if (c[k] < 0 || (uint64_t)c[k] >= m.nnodes) {
          PyErr_Format(PyExc_ValueError, "element %zu: node index %lld out of range", i, (long long)c[k]);
          goto out;
        }
        cc[k] = (size_t)c[k];
      }
    }
  }
  m.dim = dim;
  m.planar = planar;
  m.xyz = bx.buf;
  m.gmsh_type = bt.buf;
  m.conn_ptr = cp;
  m.conn = cc;
  m.basis = bb.buf;
  m.weights = bw.buf;
  /* tags are not read by hv_certify_mesh: none are made */
  Py_BEGIN_ALLOW_THREADS
  for (i = 0; i < m.nelem && !rc; i += BLOCK) {
    size_t nb = m.nelem - i < BLOCK ? m.nelem - i : BLOCK;
    rc = hv_certify_mesh_range(g_ctx, &m, &opt, nthreads, i, nb, res);
    if (!rc) outs_put(&o, i, res, nb);
  }
  Py_END_ALLOW_THREADS
  if (rc) { hv_error(rc); goto out; }
  ret = Py_None;
  Py_INCREF(ret);
out:
  free(cp); free(cc); free(res);
  outs_release(&o);
  opt_release(&bb); opt_release(&bw);
  PyBuffer_Release(&bx); PyBuffer_Release(&bt); PyBuffer_Release(&bp); PyBuffer_Release(&bc);
  return ret;
}

/* ---- files ------------------------------------------------------------------ */

static const char *NURBS_CAPSULE = "hovalid.nurbs_mesh";

static void nurbs_capsule_free(PyObject *cap) {
  hv_nurbs_mesh *nm = PyCapsule_GetPointer(cap, NURBS_CAPSULE);
  if (nm) { hv_nurbs_mesh_free(nm); free(nm); }
}

static PyObject *bytes_of(const void *p, size_t n) {
  return PyByteArray_FromStringAndSize(p ? (const char *)p : "", p ? (Py_ssize_t)n : 0);
}

/* read(path) -> (rc, format, message) on failure;
 * (0, format, "mesh", dim, planar, xyz, gmsh_type, tag, conn_ptr, conn, basis, weights)
 * with bytearrays (float64, int32, int64, int64, int64, int32 or None, float64 or None);
 * (0, format, "nurbs", capsule) for an MFEM NURBS mesh. */
static PyObject *py_read(PyObject *self, PyObject *args) {
  PyObject *pathb = NULL, *ret = NULL;
  hv_mesh m;
  hv_nurbs_mesh nm;
  int fmt = 0, rc;
  char err[1024];
  (void)self;
  if (!PyArg_ParseTuple(args, "O&", PyUnicode_FSConverter, &pathb)) return NULL;
  err[0] = 0;
  {
    const char *path = PyBytes_AS_STRING(pathb);
    Py_BEGIN_ALLOW_THREADS
    rc = hv_read_mesh(path, &m, &nm, &fmt, err, sizeof err);
    Py_END_ALLOW_THREADS
  }
  Py_DECREF(pathb);
  if (rc) return Py_BuildValue("(iis)", rc, fmt, err[0] ? err : hv_strerror(rc));
  if (fmt == HV_FMT_MFEM_NURBS) {
    hv_nurbs_mesh *p = malloc(sizeof *p);
    PyObject *cap;
    hv_mesh_free(&m);
    if (!p) { hv_nurbs_mesh_free(&nm); return PyErr_NoMemory(); }
    *p = nm;
    cap = PyCapsule_New(p, NURBS_CAPSULE, nurbs_capsule_free);
    if (!cap) { hv_nurbs_mesh_free(p); free(p); return NULL; }
    ret = Py_BuildValue("(iisN)", 0, fmt, "nurbs", cap);
    return ret;
  }
  hv_nurbs_mesh_free(&nm);
  {
    size_t i, nc = m.conn_ptr ? m.conn_ptr[m.nelem] : 0;
    int64_t *cp = malloc(8 * (m.nelem + 1)), *cc = malloc(8 * (nc ? nc : 1));
    PyObject *a[8] = {0};
    int k, bad = 0;
    if (!cp || !cc) { free(cp); free(cc); hv_mesh_free(&m); return PyErr_NoMemory(); }
    for (i = 0; i <= m.nelem; i++) cp[i] = m.conn_ptr ? (int64_t)m.conn_ptr[i] : 0;
    for (i = 0; i < nc; i++) cc[i] = (int64_t)m.conn[i];
    a[0] = bytes_of(m.xyz, 24 * m.nnodes);
    a[1] = bytes_of(m.gmsh_type, 4 * m.nelem);
    a[2] = bytes_of(m.tag, 8 * m.nelem);
    a[3] = bytes_of(cp, 8 * (m.nelem + 1));
    a[4] = bytes_of(cc, 8 * nc);
    if (m.basis) a[5] = bytes_of(m.basis, 4 * m.nelem); else { a[5] = Py_None; Py_INCREF(Py_None); }
    if (m.weights) a[6] = bytes_of(m.weights, 8 * m.nnodes); else { a[6] = Py_None; Py_INCREF(Py_None); }
    free(cp); free(cc);
    for (k = 0; k < 7; k++) if (!a[k]) bad = 1;
    if (!bad) ret = Py_BuildValue("(iisiiOOOOOOO)", 0, fmt, "mesh", m.dim, m.planar, a[0], a[1], a[2], a[3], a[4], a[5], a[6]);
    for (k = 0; k < 7; k++) Py_XDECREF(a[k]);
    hv_mesh_free(&m);
    return ret;
  }
}

static hv_nurbs_mesh *nurbs_of(PyObject *cap) {
  return PyCapsule_GetPointer(cap, NURBS_CAPSULE);
}

/* nurbs_info(capsule) -> [(dim, degrees, spans, total, rational, homogeneous), ...] */
static PyObject *py_nurbs_info(PyObject *self, PyObject *args) {
  PyObject *cap, *list;
  hv_nurbs_mesh *nm;
  int i;
  (void)self;
  if (!PyArg_ParseTuple(args, "O", &cap) || !(nm = nurbs_of(cap))) return NULL;
  if (!(list = PyList_New(nm->npatch))) return NULL;
  for (i = 0; i < nm->npatch; i++) {
    const hv_patch *p = &nm->patch[i];
    int ns[3], rc;
    size_t tot = 0;
    PyObject *t;
    if ((rc = hv_patch_spans(p, ns, &tot))) { Py_DECREF(list); return hv_error(rc); }
    t = Py_BuildValue("(i(iii)(iii)nii)", p->dim, p->degree[0], p->degree[1], p->degree[2], ns[0], ns[1], ns[2],
                      (Py_ssize_t)tot, p->weights != NULL, p->homogeneous);
    if (!t) { Py_DECREF(list); return NULL; }
    PyList_SET_ITEM(list, i, t);
  }
  return list;
}

/* certify_nurbs(capsule, budget, max_depth, exact, classify, nthreads, outputs):
 * every span of every patch, in order (hv_certify_patches) */
static PyObject *py_certify_nurbs(PyObject *self, PyObject *args) {
  PyObject *cap, *outs_obj;
  hv_nurbs_mesh *nm;
  int budget, depth, exact, classify, nthreads, i, rc = 0;
  hv_options opt;
  outs_t o;
  size_t *off;
  hv_result *res;
  (void)self;
  if (!PyArg_ParseTuple(args, "OiiiiiO", &cap, &budget, &depth, &exact, &classify, &nthreads, &outs_obj) ||
      !(nm = nurbs_of(cap)))
    return NULL;
  if (set_options(&opt, budget, depth, exact, classify)) return NULL;
  if (!(off = malloc(sizeof(size_t) * ((size_t)nm->npatch + 1)))) return PyErr_NoMemory();
  off[0] = 0;
  for (i = 0; i < nm->npatch; i++) {
    int ns[3];
    size_t tot = 0;
    if ((rc = hv_patch_spans(&nm->patch[i], ns, &tot))) { free(off); return hv_error(rc); }
    off[i + 1] = off[i] + tot;
  }
  if (outs_get(outs_obj, off[nm->npatch], &o)) { free(off); return NULL; }
  if (!(res = malloc(sizeof(hv_result) * (off[nm->npatch] + 1)))) { free(off); outs_release(&o); return PyErr_NoMemory(); }
  Py_BEGIN_ALLOW_THREADS
  rc = hv_certify_patches(g_ctx, nm->patch, nm->npatch, &opt, nthreads, off, res);
  if (!rc) outs_put(&o, 0, res, off[nm->npatch]);
  Py_END_ALLOW_THREADS
  free(res); free(off);
  outs_release(&o);
  if (rc) return hv_error(rc);
  Py_RETURN_NONE;
}

/* ---- tables ----------------------------------------------------------------- */

/* gmsh_types() -> [(gmsh_type, dim, nnodes, gmsh_name, supported, shape, order, basis, hv_name), ...]
 * for every Gmsh type hovalid knows of */
static PyObject *py_gmsh_types(PyObject *self, PyObject *noargs) {
  PyObject *list = PyList_New(0);
  int g;
  (void)self; (void)noargs;
  if (!list) return NULL;
  for (g = 1; g < 1000; g++) {
    int dim = 0, nn = 0, sup;
    const char *name = NULL;
    hv_elemtype t = {0, 0, 0};
    PyObject *row;
    if (hv_gmsh_type_info(g, &dim, &nn, &name)) continue;
    sup = hv_type_from_gmsh(g, &t) == 0;
    row = Py_BuildValue("(iiisiiiis)", g, dim, nn, name ? name : "?", sup, t.shape, t.order, t.basis,
                        sup ? hv_type_name(&t) : "");
    if (!row || PyList_Append(list, row)) { Py_XDECREF(row); Py_DECREF(list); return NULL; }
    Py_DECREF(row);
  }
  return list;
}

/* vtk_cell_type(vtk_type, npts) -> (gmsh_type, basis, perm) or None (hv_vtk_cell_type) */
static PyObject *py_vtk_cell_type(PyObject *self, PyObject *args) {
  int vt, n, g, b, k, perm[256];
  PyObject *t;
  (void)self;
  if (!PyArg_ParseTuple(args, "ii", &vt, &n)) return NULL;
  if (n < 1 || n > 256 || hv_vtk_cell_type(vt, n, &g, &b, perm)) Py_RETURN_NONE;
  if (!(t = PyTuple_New(n))) return NULL;
  for (k = 0; k < n; k++) PyTuple_SET_ITEM(t, k, PyLong_FromLong(perm[k]));
  return Py_BuildValue("(iiN)", g, b, t);
}

static PyObject *py_names(PyObject *self, PyObject *noargs) {
  PyObject *v = PyList_New(4), *s = PyList_New(11);
  int i;
  (void)self; (void)noargs;
  if (!v || !s) { Py_XDECREF(v); Py_XDECREF(s); return NULL; }
  for (i = 0; i < 4; i++) PyList_SET_ITEM(v, i, PyUnicode_FromString(hv_verdict_name(i)));
  for (i = 0; i < 11; i++) PyList_SET_ITEM(s, i, PyUnicode_FromString(hv_status_name(i)));
  return Py_BuildValue("(NN)", v, s);
}

static PyObject *py_have_gmp(PyObject *self, PyObject *noargs) {
  (void)self; (void)noargs;
  return PyBool_FromLong(hv_have_gmp());
}

static PyObject *py_have_exodus(PyObject *self, PyObject *noargs) {
  (void)self; (void)noargs;
  return PyBool_FromLong(hv_have_exodus());
}

static PyObject *py_strerror(PyObject *self, PyObject *args) {
  int rc;
  (void)self;
  if (!PyArg_ParseTuple(args, "i", &rc)) return NULL;
  return PyUnicode_FromString(hv_strerror(rc));
}

static PyMethodDef methods[] = {
  {"certify", py_certify, METH_VARARGS, "certify(...): see hovalid.certify_mesh"},
  {"read", py_read, METH_VARARGS, "read(path): see hovalid.read"},
  {"nurbs_info", py_nurbs_info, METH_VARARGS, "patches of an MFEM NURBS mesh"},
  {"certify_nurbs", py_certify_nurbs, METH_VARARGS, "certify every span of every patch"},
  {"gmsh_types", py_gmsh_types, METH_NOARGS, "the Gmsh types hovalid knows"},
  {"vtk_cell_type", py_vtk_cell_type, METH_VARARGS, "hv_vtk_cell_type"},
  {"names", py_names, METH_NOARGS, "verdict and status names"},
  {"have_gmp", py_have_gmp, METH_NOARGS, "1 when built with GMP"},
  {"have_exodus", py_have_exodus, METH_NOARGS, "1 when built with Exodus II"},
  {"strerror", py_strerror, METH_VARARGS, "hv_strerror"},
  {NULL, NULL, 0, NULL}
};

static void core_free(void *mod) {
  (void)mod;
  hv_context_free(g_ctx);
  g_ctx = NULL;
}

static struct PyModuleDef moddef = {PyModuleDef_HEAD_INIT, "_core", "hovalid's C library", -1, methods,
                                    NULL, NULL, NULL, core_free};

PyMODINIT_FUNC PyInit__core(void) {
  PyObject *m;
  int rc;
  if (!g_ctx && (rc = hv_context_new(&g_ctx))) return hv_error(rc);
  if (!(m = PyModule_Create(&moddef))) return NULL;
  if (PyModule_AddStringConstant(m, "VERSION", HV_VERSION)) { Py_DECREF(m); return NULL; }
  return m;
}
