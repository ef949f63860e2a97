#!/usr/bin/env python3
"""Adversarial check of the Gauss-Lobatto path (src/gl.c) against an exact
evaluation, independent of hovalid's floating point: for triangles of order 3
and 4 and quadrilaterals of order 3 at MFEM's Gauss-Lobatto nodes (the conversion computed exactly in
Q(sqrt 5) / Q(sqrt 21) with tools/gen_gl_tables.py's field class), elements
whose J at vertex 0 is +-1e-10 ... +-3e-16 (relative) or 0, at scales 1,
2^-664, 2^664 and anisotropic (x 2^330 / y 2^-330, x 2^400 / y 2^-600), and
surfaces (slivers, planes tilted almost onto an edge, a curved graph with
J(v0) ~ +-a), are certified through the C API (a small driver compiled here
against build/libhovalid.a) and checked exactly: "valid" must not come with
a vertex where J <= 0, "invalid" must have J <= 0 at its witness and not
all Bezier coefficients of J > 0.  Prints the verdict counts and the number
of disagreements (0 expected).

usage: python3 tools/check_gl_exact.py   (after make; needs a C compiler)"""
import math
import os
import subprocess
import sys
import tempfile
from fractions import Fraction as F

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tools"))
import gen_gl_tables as G  # noqa: E402

DRIVER = r"""
#include <stdio.h>
#include "hovalid.h"
int main(void) {
  hv_context *c; hv_workspace *w;
  int surf, shape, order, n, nn, i;
  if (hv_context_new(&c) || hv_workspace_new(c, &w)) return 1;
  while (scanf("%d %d %d %d %d", &surf, &shape, &order, &n, &nn) == 5) {
    double x[64 * 3];
    hv_elemtype t = {(hv_shape)shape, order, HV_GAUSS_LOBATTO};
    hv_result r;
    for (i = 0; i < nn * n; i++) if (scanf("%la", &x[i]) != 1) return 1;
    int rc = surf ? hv_certify_surface(w, &t, x, NULL, &r) : hv_certify(w, &t, x, NULL, NULL, &r);
    if (rc) { printf("rc %d\n", rc); continue; }
    printf("%d %d %a %a %a %a\n", r.verdict, r.status, r.jmin_lower, r.jmin_upper, r.witness_ref[0], r.witness_ref[1]);
  }
  return 0;
}
"""
TMP = tempfile.mkdtemp()
DRV = os.path.join(TMP, "drv")
with open(DRV + ".c", "w") as fh:
    fh.write(DRIVER)
subprocess.run(["cc", "-std=c11", "-I" + os.path.join(ROOT, "include"), DRV + ".c", os.path.join(ROOT, "build", "libhovalid.a"),
                "-lgmp", "-lm", "-fopenmp", "-ldl", "-o", DRV], check=True)
Qf = G.Q

def sgn(x):
    a, b, D = x.a, x.b, Qf.D
    if b == 0: return (a > 0) - (a < 0)
    if a == 0: return (b > 0) - (b < 0)
    if (a > 0) == (b > 0): return 1 if a > 0 else -1
    # a, b opposite signs: sign of a + b sqrt D
    if a * a > D * b * b: return 1 if a > 0 else -1
    return 1 if b > 0 else -1

def mult(a):  # multinomial for tuple a (full barycentric)
    s = sum(a); r = math.factorial(s)
    for v in a: r //= math.factorial(v)
    return r

LAT = G.lattices()
def setup(g, p):
    cp = G.gl_points(p)
    L = LAT[g]; nn = len(L) // 2
    al = [tuple(L[2*i:2*i+2]) for i in range(nn)]
    pos = [G.node_position("tri", 2, p, a, cp) for a in al]
    V = [[G.bernstein("tri", 2, p, b, pos[i]) for b in al] for i in range(nn)]
    C = G.invert(V)
    return cp, al, pos, C

def lagrange_deriv_v0(g, p, C, al):
    # d/du of each nodal basis function at vertex 0: N_i = sum_b C[b][i] B_b ; dB_b/du at 0
    # B_(i,j) = mult * u^i v^j l^r : at (0,0), d/du nonzero only for (1,0) (=p) and (0,0) (=-p)
    idx = {a: k for k, a in enumerate(al)}
    r = []
    for i in range(len(al)):
        r.append(C[idx[(1, 0)]][i] * p - C[idx[(0, 0)]][i] * p)
    return r

def jnet(p, al, C, X):  # exact Bezier coefficients of J (tri), X nodal doubles [(x,y)]
    nn = len(al)
    Qn = {}
    for b, a in enumerate(al):
        Qn[a] = [sum((C[b][i] * F(X[i][c]) for i in range(nn)), Qf(0)) for c in range(2)]
    n = p - 1
    dU, dV = {}, {}
    for i in range(n + 1):
        for j in range(n + 1 - i):
            q0 = Qn[(i, j)]
            dU[(i, j)] = [p * (Qn[(i + 1, j)][c] - q0[c]) for c in range(2)]
            dV[(i, j)] = [p * (Qn[(i, j + 1)][c] - q0[c]) for c in range(2)]
    out = {}
    for b, a in dU.items():
        for g2, bb in dV.items():
            d = (b[0] + g2[0], b[1] + g2[1])
            w = F(mult((b[0], b[1], n - b[0] - b[1])) * mult((g2[0], g2[1], n - g2[0] - g2[1])),
                  mult((d[0], d[1], 2 * n - d[0] - d[1])))
            v = (a[0] * bb[1] - a[1] * bb[0]) * w
            out[d] = out.get(d, Qf(0)) + v
    return out

def jat(p, J, u, v):
    n = 2 * (p - 1); l = 1 - u - v; s = Qf(0)
    for (i, j), c in J.items():
        s = s + c * (mult((i, j, n - i - j)) * u ** i * v ** j * l ** (n - i - j))
    return s

def run(cases, surface=0, shape=1):
    inp = "".join("%d %d %d %d %d %s\n" % (surface, shape, p, 3 if surface else 2, len(X), " ".join(float.hex(v) for pt in X for v in pt))
                  for (p, X) in cases)
    out = subprocess.run([DRV], input=inp, capture_output=True, text=True, check=True).stdout.split("\n")
    return [l.split() for l in out if l]


bad = 0
counts = {}
for g, p in ((21, 3), (23, 4)):
    cp, al, pos, C = setup(g, p)
    dN = lagrange_deriv_v0(g, p, C, al)
    # the node on edge 0-1 nearest vertex 0: lattice (1, 0)
    m = [i for i, a in enumerate(al) if a == (1, 0)][0]
    cases, meta = [], []
    for eps in (1e-13, -1e-13, 1e-15, -1e-15, 3e-16, -3e-16, 1e-10, -1e-10, 0.0):
        for sc, (ax, ay) in (("unit", (0, 0)), ("1e-200", (-664, -664)), ("1e200", (664, 664)), ("aniso", (330, -330)), ("aniso2", (400, -600))):
            for rep in range(3):
                # the identity at the (double) GL nodes, bent by rep, then node m's x moved
                X = []
                for i in range(len(al)):
                    xu = G.enclose(pos[i][0]); yv = G.enclose(pos[i][1])
                    x, y = float(xu[0]), float(yv[0])
                    X.append([x + 0.05 * rep * x * y, y + 0.04 * rep * x * y * (1 - x - y)])
                J0 = jnet(p, al, C, X)
                j00 = J0[(0, 0)]
                dn = dN[m]
                # J(v0) is affine in node m's x, slope dn (x_v = (0, 1) there): J(v0) ~ eps
                t = (eps - float(G.enclose(j00)[0])) / float(G.enclose(dn)[0])
                X[m][0] += t
                X = [[math.ldexp(x, ax), math.ldexp(y, ay)] for x, y in X]
                cases.append((p, X)); meta.append((eps, sc))
    res = run(cases)
    for (pp, X), (eps, sc), r in zip(cases, meta, res):
        J = jnet(p, al, C, X)
        v0 = sgn(J[(0, 0)])
        allpos = all(sgn(c) > 0 for c in J.values())
        verdict, status = int(r[0]), int(r[1])
        key = (g, eps, sc, verdict)
        counts[key] = counts.get(key, 0) + 1
        if verdict == 0 and (v0 <= 0):
            bad += 1; print("WRONG VALID", g, eps, sc, r)
        if verdict == 1:
            wu, wv = F(float.fromhex(r[4])), F(float.fromhex(r[5]))
            if sgn(jat(p, J, wu, wv)) > 0:
                bad += 1; print("WRONG INVALID (witness J > 0)", g, eps, sc, r)
            if allpos:
                bad += 1; print("WRONG INVALID (all coefficients > 0)", g, eps, sc, r)

def snet(p, al, C, X, n0):
    nn = len(al); Qn = {}
    for b, a in enumerate(al):
        Qn[a] = [sum((C[b][i] * F(X[i][c]) for i in range(nn)), Qf(0)) for c in range(3)]
    n = p - 1; dU, dV = {}, {}
    for i in range(n + 1):
        for j in range(n + 1 - i):
            q0 = Qn[(i, j)]
            dU[(i, j)] = [p * (Qn[(i + 1, j)][c] - q0[c]) for c in range(3)]
            dV[(i, j)] = [p * (Qn[(i, j + 1)][c] - q0[c]) for c in range(3)]
    out = {}
    N = [F(v) for v in n0]
    for b, a in dU.items():
        for g2, bb in dV.items():
            d = (b[0] + g2[0], b[1] + g2[1])
            w = F(mult((b[0], b[1], n - b[0] - b[1])) * mult((g2[0], g2[1], n - g2[0] - g2[1])), mult((d[0], d[1], 2 * n - d[0] - d[1])))
            cr = [a[1] * bb[2] - a[2] * bb[1], a[2] * bb[0] - a[0] * bb[2], a[0] * bb[1] - a[1] * bb[0]]
            v = (cr[0] * N[0] + cr[1] * N[1] + cr[2] * N[2]) * w
            out[d] = out.get(d, Qf(0)) + v
    return out

for g, p in ((21, 3), (23, 4)):
    cp, al, pos, C = setup(g, p)
    cases, meta = [], []
    for kind in ("sliver", "fold", "tilt"):
        for a in (1e-3, 1e-6, 1e-9, 1e-12, 1e-15):
            for sgn_ in (1, -1):
                for sc in (0, -600, 600):
                    X = []
                    for i in range(len(al)):
                        u, v = float(G.enclose(pos[i][0])[0]), float(G.enclose(pos[i][1])[0])
                        if kind == "sliver":   # a sliver: third vertex almost on the first edge, curved out of plane
                            X.append([u + 0.5 * v, a * v, 0.3 * u * v + sgn_ * 0.5 * v * (1 - u - v)])
                        elif kind == "fold":   # J2D(v0) ~ +-a, lifted onto a curved graph z = h(x, y)
                            X.append([u, v, 0])
                        else:                  # the plane tilted almost onto its edge
                            X.append([u, v * a, v * (1 - a) + sgn_ * a * u * v])
                    if kind == "fold":
                        m_ = [i for i, al_ in enumerate(al) if al_ == (1, 0)][0]
                        dN = lagrange_deriv_v0(g, p, C, al)
                        j00 = jnet(p, al, C, [pt[:2] for pt in X])[(0, 0)]
                        X[m_][0] += (sgn_ * a - float(G.enclose(j00)[0])) / float(G.enclose(dN[m_])[0])
                        for pt in X: pt[2] = 0.3 * pt[0] + 0.2 * pt[1] + 0.5 * pt[0] * pt[1]
                    X = [[math.ldexp(c, sc) for c in pt] for pt in X]
                    cases.append((p, X)); meta.append((kind, a, sgn_, sc))
    res = run(cases, 1)
    for (pp, X), m, r in zip(cases, meta, res):
        if r[0] == 'rc': print("rc", m, r); continue
        # hovalid's n0: the corners' cross product in double (normal range here)
        e = [X[1][c] - X[0][c] for c in range(3)]; f = [X[2][c] - X[0][c] for c in range(3)]
        n0 = []
        for i in range(3):  # hv__surface_normal: v_i 2^E_i from the mantissas (a common positive factor aside)
            j, k = (i + 1) % 3, (i + 2) % 3
            (m1, x1), (m2, x2) = math.frexp(e[j]), math.frexp(f[k])
            (m3, y1), (m4, y2) = math.frexp(e[k]), math.frexp(f[j])
            pp, qq = m1 * m2, m3 * m4; P, Qe = x1 + x2, y1 + y2
            E = Qe if pp == 0 else P if qq == 0 else max(P, Qe)
            v = math.ldexp(pp, P - E) - math.ldexp(qq, Qe - E)
            n0.append(F(v) * F(2) ** E)
        S = snet(p, al, C, X, n0)
        verdict = int(r[0])
        counts[(g, m[0], verdict)] = counts.get((g, m[0], verdict), 0) + 1
        v0 = min(sgn(S[(0, 0)]), sgn(S[(2*p-2, 0)]), sgn(S[(0, 2*p-2)]))
        allpos = all(sgn(c) > 0 for c in S.values())
        if verdict == 0 and v0 <= 0: bad += 1; print("WRONG VALID", g, m, r)
        if verdict == 1:
            if sgn(jat(p, S, F(float.fromhex(r[4])), F(float.fromhex(r[5])))) > 0: bad += 1; print("WRONG INVALID witness", g, m, r)
            if allpos: bad += 1; print("WRONG INVALID allpos", g, m, r)


# quadrilaterals of order 3 (Gmsh 36): the tensor conversion, J of bidegree (2p - 1, 2p - 1)
def qnet(p, al, C1, X):
    nn = len(al)
    return {a: [sum((C1[a[0]][al[i][0]] * C1[a[1]][al[i][1]] * F(X[i][c]) for i in range(nn)), Qf(0)) for c in range(2)]
            for a in al}

def qjac(p, al, C1, X):
    Qn = qnet(p, al, C1, X)
    out = {}
    for i1 in range(p):
        for j1 in range(p + 1):
            a = [p * (Qn[(i1 + 1, j1)][c] - Qn[(i1, j1)][c]) for c in range(2)]
            for i2 in range(p + 1):
                for j2 in range(p):
                    b = [p * (Qn[(i2, j2 + 1)][c] - Qn[(i2, j2)][c]) for c in range(2)]
                    d = (i1 + i2, j1 + j2)
                    w = F(math.comb(p - 1, i1) * math.comb(p, i2), math.comb(2 * p - 1, d[0])) * \
                        F(math.comb(p, j1) * math.comb(p - 1, j2), math.comb(2 * p - 1, d[1]))
                    out[d] = out.get(d, Qf(0)) + (a[0] * b[1] - a[1] * b[0]) * w
    return out

def qat(p, J, u, v):
    n = 2 * p - 1
    return sum((c * (math.comb(n, i) * u ** i * (1 - u) ** (n - i) * math.comb(n, j) * v ** j * (1 - v) ** (n - j))
                for (i, j), c in J.items()), Qf(0))

p = 3
cp = G.gl_points(p)
C1 = G.kron1d(p, cp)
L = LAT[36]
al = [tuple(L[2 * i:2 * i + 2]) for i in range(len(L) // 2)]
m = al.index((1, 0))
cases, meta = [], []
for eps in (1e-13, -1e-13, 1e-15, -1e-15, 3e-16, -3e-16, 1e-10, -1e-10, 0.0):
    for sc, (ax, ay) in (("unit", (0, 0)), ("1e-200", (-664, -664)), ("1e200", (664, 664)), ("aniso", (330, -330))):
        for rep in range(3):
            X = []
            for a in al:
                x, y = float(G.enclose(cp[a[0]])[0]), float(G.enclose(cp[a[1]])[0])
                X.append([x + 0.05 * rep * x * y * (1 - y), y - 0.04 * rep * x * y * (1 - x)])
            j0 = qjac(p, al, C1, X)[(0, 0)]
            X1 = [pt[:] for pt in X]; X1[m][0] += 1
            slope = qjac(p, al, C1, X1)[(0, 0)] - j0  # J(v0) is affine in node m's x
            X[m][0] += (eps - float(G.enclose(j0)[0])) / float(G.enclose(slope)[0])
            X = [[math.ldexp(x, ax), math.ldexp(y, ay)] for x, y in X]
            cases.append((p, X)); meta.append((eps, sc))
res = run(cases, 0, 2)
for (pp, X), (eps, sc), r in zip(cases, meta, res):
    J = qjac(p, al, C1, X)
    verdict = int(r[0])
    counts[(36, eps, sc, verdict)] = counts.get((36, eps, sc, verdict), 0) + 1
    corners = [J[(0, 0)], J[(2 * p - 1, 0)], J[(0, 2 * p - 1)], J[(2 * p - 1, 2 * p - 1)]]
    if verdict == 0 and min(sgn(c) for c in corners) <= 0:
        bad += 1; print("WRONG VALID", 36, eps, sc, r)
    if verdict == 1:
        if sgn(qat(p, J, F(float.fromhex(r[4])), F(float.fromhex(r[5])))) > 0:
            bad += 1; print("WRONG INVALID (witness J > 0)", 36, eps, sc, r)
        if all(sgn(c) > 0 for c in J.values()):
            bad += 1; print("WRONG INVALID (all coefficients > 0)", 36, eps, sc, r)

for k in sorted(counts, key=str): print(k, counts[k])
print("disagreements:", bad)
