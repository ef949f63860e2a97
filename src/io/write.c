/* What the mesh writers (write_vtu.c, write_msh.c) share: a file written
 * beside its destination and renamed there when complete, the nodes of the
 * kept elements, and the per-element values of the results. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <errno.h>
#include <math.h>
#include <unistd.h>
#include <sys/stat.h>
#include "internal.h"

static void wfail(char *err, size_t errlen, const char *path, int e) {
  if (err && errlen) snprintf(err, errlen, "%s: cannot write: %s", path, strerror(e));
}

int hv__wopen(hv__wfile *w, const char *path, char *err, size_t errlen) {
  struct stat st;
  size_t n = strlen(path);
  int fd;
  memset(w, 0, sizeof *w);
  w->path = path;
  if (!strcmp(path, "-")) { w->f = stdout; return 0; }
  if (!stat(path, &st) && !S_ISREG(st.st_mode)) { /* /dev/stdout, a FIFO: written as it goes */
    if (!(w->f = fopen(path, "wb"))) { wfail(err, errlen, path, errno); return HV_EIO; }
    w->direct = 1;
    return 0;
  }
  if (!(w->tmp = malloc(n + 16))) return HV_ENOMEM;
  snprintf(w->tmp, n + 16, "%s.tmp-XXXXXX", path);
  if ((fd = mkstemp(w->tmp)) < 0 || !(w->f = fdopen(fd, "wb"))) {
    int e = errno;
    if (fd >= 0) { close(fd); unlink(w->tmp); }
    free(w->tmp); w->tmp = NULL;
    wfail(err, errlen, path, e);
    return HV_EIO;
  }
  { mode_t m = umask(022); umask(m); fchmod(fd, 0666 & ~m); } /* the mode fopen would give */
  setvbuf(w->f, NULL, _IOFBF, 1 << 20);
  return 0;
}

int hv__wclose(hv__wfile *w, int rc, char *err, size_t errlen) {
  int e = 0;
  if (!w->f) return rc;
  if (w->f == stdout) {
    if (!rc && (fflush(stdout) || ferror(stdout))) { wfail(err, errlen, w->path, errno); rc = HV_EIO; }
    w->f = NULL;
    return rc;
  }
  if (!rc && ferror(w->f)) { e = errno ? errno : EIO; rc = HV_EIO; }
  if (fclose(w->f) && !rc) { e = errno; rc = HV_EIO; }
  w->f = NULL;
  if (w->tmp) {
    if (!rc && rename(w->tmp, w->path)) { e = errno; rc = HV_EIO; }
    if (rc) unlink(w->tmp);
    free(w->tmp); w->tmp = NULL;
  }
  if (rc == HV_EIO && e) wfail(err, errlen, w->path, e);
  return rc;
}

int hv__wsubset(const hv_mesh *m, const unsigned char *keep, size_t **map, size_t *nnodes, size_t *nelem) {
  size_t e, i, nn = 0, ne = 0, *mp;
  /* the writers' argument checks, in one place: a mesh whose arrays are there
   * and whose offsets do not go backwards */
  if (!m || (m->nelem && (!m->conn_ptr || !m->gmsh_type || !m->tag)) || (m->nnodes && !m->xyz)) return HV_EINVAL;
  for (e = 0; e < m->nelem; e++)
    if (m->conn_ptr[e + 1] < m->conn_ptr[e]) return HV_EINVAL;
  if (!(mp = malloc(sizeof(size_t) * (m->nnodes ? m->nnodes : 1)))) return HV_ENOMEM;
  for (i = 0; i < m->nnodes; i++) mp[i] = keep ? SIZE_MAX : i;
  for (e = 0; e < m->nelem; e++) {
    if (keep && !keep[e]) continue;
    ne++;
    if (keep)
      for (i = m->conn_ptr[e]; i < m->conn_ptr[e + 1]; i++) {
        if (m->conn[i] >= m->nnodes) { free(mp); return HV_EINVAL; }
        mp[m->conn[i]] = 0;
      }
  }
  if (!keep) /* every node index in range: a hand-built mesh could have others */
    for (i = 0; i < (m->nelem ? m->conn_ptr[m->nelem] : 0); i++)
      if (m->conn[i] >= m->nnodes) { free(mp); return HV_EINVAL; }
  if (keep) { /* numbered in the input's order */
    for (i = 0; i < m->nnodes; i++) if (mp[i] != SIZE_MAX) mp[i] = nn++;
  } else nn = m->nnodes;
  *map = mp; *nnodes = nn; *nelem = ne;
  return 0;
}

double hv__jmin_ratio(const hv_result *r) {
  double q;
  if (r->verdict == HV_SKIPPED || !(r->jmax_upper > 0) || r->jmax_upper == INFINITY || isnan(r->jmin_lower))
    return NAN;
  q = r->jmin_lower / r->jmax_upper;
  /* rounded down: a lower bound of min J / max J when positive */
  return q > 0 ? nextafter(q, 0) : q;
}

void hv__wvalues(const hv_result *r, double v[HV__WNARR]) {
  v[0] = r ? r->verdict : HV_SKIPPED;
  v[1] = r ? r->status : HV_ST_UNSUPPORTED;
  v[2] = r ? r->jmin_lower : -INFINITY;
  v[3] = r ? r->jmin_upper : INFINITY;
  v[4] = r ? hv__jmin_ratio(r) : NAN;
}

const char *const hv__warr_name[HV__WNARR + 1] = {"hovalid_verdict", "hovalid_status", "hovalid_jmin_lower",
                                                  "hovalid_jmin_upper", "hovalid_jmin_ratio", "hovalid_id"};

int hv__wcorners(const hv__gmsh_type *g, int *linear_gmsh) {
  static const struct { const char *pre; int n, gm; } sh[] = {
    {"Triangle", 3, 2}, {"Quadrilateral", 4, 3}, {"Tetrahedron", 4, 4},
    {"Hexahedron", 8, 5}, {"Prism", 6, 6}, {"Pyramid", 5, 7}, {"Line", 2, 1}, {"Point", 1, 15}};
  unsigned i;
  for (i = 0; g && i < sizeof sh / sizeof sh[0]; i++)
    if (!strncmp(g->name, sh[i].pre, strlen(sh[i].pre)) && g->nnodes >= sh[i].n) {
      if (linear_gmsh) *linear_gmsh = sh[i].gm;
      return sh[i].n;
    }
  return 0;
}

/* n elements of sz bytes (at least one), NULL when that overflows */
static void *nalloc(size_t n, size_t sz, int zero) {
  size_t b;
  if (hv__array_ovf(n ? n : 1, sz, 0, &b)) return NULL;
  return zero ? calloc(1, b) : malloc(b);
}

int hv_patches_mesh(const hv_patch *patches, int npatch, hv_mesh *m) {
  size_t total = 0, nn = 0, e = 0, s;
  int i, rc = 0;
  if (!m) return HV_EINVAL;
  memset(m, 0, sizeof *m);
  if (npatch < 0 || (npatch > 0 && !patches)) return HV_EINVAL;
  for (i = 0; i < npatch; i++) { /* spans, and the corner lattice's points */
    int ns[3];
    size_t t, c;
    if ((rc = hv_patch_spans(&patches[i], ns, &t))) return rc;
    if (patches[i].dim != patches[0].dim) return HV_EINVAL;
    c = (size_t)(ns[0] + 1) * (size_t)(ns[1] + 1) * (size_t)(patches[i].dim == 3 ? ns[2] + 1 : 1);
    if (hv__add_ovf(total, t, &total) || hv__add_ovf(nn, c, &nn)) return HV_ENOMEM;
  }
  int dim = npatch ? patches[0].dim : 2, nc = dim == 2 ? 4 : 8;
  m->dim = dim; m->planar = dim == 2; m->nnodes = nn; m->nelem = total;
  m->xyz = nalloc(nn, 3 * sizeof(double), 1);
  m->gmsh_type = nalloc(total, sizeof(int), 0);
  m->tag = nalloc(total, sizeof(int64_t), 0);
  m->conn_ptr = total < SIZE_MAX ? nalloc(total + 1, sizeof(size_t), 0) : NULL;
  m->conn = nalloc(total, (size_t)nc * sizeof(size_t), 0);
  if (!m->xyz || !m->gmsh_type || !m->tag || !m->conn_ptr || !m->conn) { hv_mesh_free(m); return HV_ENOMEM; }
  m->conn_ptr[0] = 0;
  nn = 0;
  for (i = 0; i < npatch; i++) {
    const hv_patch *p = &patches[i];
    int ns[3], d, deg[3] = {p->degree[0], p->degree[1], dim == 3 ? p->degree[2] : 0}, ncp = 1;
    size_t t;
    hv_patch_spans(p, ns, &t);
    for (d = 0; d < 3; d++) ncp *= deg[d] + 1;
    double *net = nalloc(t, (size_t)ncp * 4 * sizeof(double), 0);
    if (!net || (rc = hv__patch_nets(p, net))) { free(net); hv_mesh_free(m); return rc ? rc : HV_ENOMEM; }
    for (s = 0; s < t; s++, e++) {
      /* Gmsh's corner order: (0,0), (1,0), (1,1), (0,1), then the same at k = 1 */
      static const int C[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
      int a = (int)(s % (size_t)ns[0]), b = (int)(s / (size_t)ns[0] % (size_t)ns[1]), c = (int)(s / ((size_t)ns[0] * ns[1])), k;
      for (k = 0; k < nc; k++) {
        size_t node = nn + (size_t)(a + C[k][0]) + (size_t)(ns[0] + 1) * ((size_t)(b + C[k][1]) + (size_t)(ns[1] + 1) * (size_t)(c + C[k][2]));
        int q = C[k][0] * deg[0] + (deg[0] + 1) * (C[k][1] * deg[1] + (deg[1] + 1) * C[k][2] * deg[2]);
        memcpy(m->xyz + 3 * node, net + (s * (size_t)ncp + (size_t)q) * 4, 3 * sizeof(double));
        m->conn[e * (size_t)nc + (size_t)k] = node;
      }
      m->gmsh_type[e] = dim == 2 ? 3 : 5;
      m->tag[e] = (int64_t)e + 1;
      m->conn_ptr[e + 1] = (e + 1) * (size_t)nc;
    }
    nn += (size_t)(ns[0] + 1) * (size_t)(ns[1] + 1) * (size_t)(dim == 3 ? ns[2] + 1 : 1);
    free(net);
  }
  return 0;
}
