#!/usr/bin/env python3
"""MFEM NURBS NC-patch test files, numbered by MFEM itself, and a check of hovalid's
reading of every NC-patch file against MFEM's element transformation.

    python3 -m venv /tmp/mfemvenv && /tmp/mfemvenv/bin/pip install mfem==4.10.0.1
    make && /tmp/mfemvenv/bin/python tools/make_mfem_ncnurbs_testdata.py [--check-only] [MESH...]

Writing (unless --check-only): for each case a layout of patches is described here in
global logical coordinates (boxes, knot vectors per axis, a random rotation of every
patch's local frame); a coarse patch meets finer ones non-conformingly (a master edge
in 2D, a master face in 3D, its knot vectors C0 where the finer patches meet).  The
script writes the NC-patch topology (elements with rank/ref_type, vertex_to_knotspan,
coordinates, edges in MFEM's order, one knot vector per distinct edge knot vector),
with placeholder control points; MFEM loads it and GetPatchDofs tells, for every
patch, which degree of freedom each of its control points is (MFEM's NCNURBSExtension
numbering, not derived from hovalid); the script puts on every degree of freedom the
image of its patch-local Greville point under one smooth rational map (shared degrees
of freedom must agree), writes the file again and records MFEM's element
transformation (point and det J at the corners and centre of every element, MFEM's
elements patch by patch, direction 0 fastest):

    tests/data/mfemnc/<case>.mesh   .txt   (the format of tests/data/mfem3d)

'bad2d' is nc2d with one control point of the coarse patch moved across the patch.

Checking (always): for the written files, ../shared's two NC-patch files and any MESH
given, hovalid reads the file (build/libhovalid.so, hv_read_mfem_nurbs), this script
evaluates every patch (de Boor, rational) at the corners, centre and two inner points
of every knot span and compares with MFEM's element transformation there (1e-10);
for the invalid file it runs the CLI and checks that MFEM's det J is negative at the
witness of every invalid span.  Exit 1 on any mismatch.
"""
import ctypes
import csv
import itertools
import math
import os
import random
import subprocess
import sys
import tempfile

import mfem
import mfem.ser as M

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
OUT = os.path.join(ROOT, "tests", "data", "mfemnc")
SHARED = [os.path.join(ROOT, "..", "shared", "corpus", "mfem", "nc3-nurbs.mesh"),
          os.path.join(ROOT, "..", "shared", "corpus", "set1", "mfem-nc-nurbs3d.mesh")]

QE = [(0, 1), (1, 2), (2, 3), (3, 0)]  # MFEM's square edges
HE = [(0, 1), (1, 2), (3, 2), (0, 3), (4, 5), (5, 6), (7, 6), (4, 7), (0, 4), (1, 5), (2, 6), (3, 7)]
HF = [(3, 2, 1, 0), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7), (4, 5, 6, 7)]
SQ = [(0, 0), (1, 0), (1, 1), (0, 1)]


def phys(P):
    """a smooth curved map of the logical block (mild: J stays > 0) and a weight"""
    if len(P) == 2:
        X, Y = P
        return (X + 0.06 * math.sin(1.3 * Y), Y + 0.05 * math.sin(0.9 * X) + 0.03 * X * X), 1 + 0.2 * math.sin(0.9 * X + 1.4 * Y) ** 2
    X, Y, Z = P
    return ((X + 0.06 * math.sin(1.3 * Y + 0.7 * Z), Y + 0.05 * math.sin(1.1 * Z + 0.9 * X) + 0.03 * X * X,
             Z + 0.04 * math.cos(0.8 * X + 1.7 * Y)), 1 + 0.2 * math.sin(0.9 * X + 1.4 * Y + 0.6 * Z) ** 2)


def flip(k):
    return [k[0] + k[-1] - x for x in reversed(k)]


def greville(deg, k, t):
    return sum(k[t + 1:t + deg + 1]) / deg


def rotations(dim):
    out = []
    for ax in itertools.permutations(range(dim)):
        inv = sum(1 for i in range(dim) for j in range(i + 1, dim) if ax[i] > ax[j])
        for sg in itertools.product((1, -1), repeat=dim):
            if (-1) ** inv * math.prod(sg) > 0:
                out.append((ax, sg))
    return out


# a case: dim, patches [(lo corner, hi corner, [(deg, knots on [0,1]) per global axis])],
# the hanging structure is found from the geometry
CASES = {
    # name: dim, seed, patches, how vertex_to_knotspan lists the parent (0: as MFEM
    # writes it; 1: 2D from the higher vertex, 3D reflected, starting at w1)
    "nc2d": (2, 5, 1, [
        ((0, 0), (1, 2), [(2, [0, 0, 0, .3, 1, 1, 1]), (2, [0, 0, 0, .5, .5, .7, 1, 1, 1])]),
        ((1, 0), (2, 1), [(2, [0, 0, 0, .7, 1, 1, 1]), (2, [0, 0, 0, 1, 1, 1])]),
        ((1, 1), (2, 2), [(2, [0, 0, 0, .7, 1, 1, 1]), (2, [0, 0, 0, .4, 1, 1, 1])]),
    ]),
    "nc3d": (3, 11, 1, [
        ((0, 0, 1), (2, 2, 2), [(2, [0, 0, 0, .5, .5, 1, 1, 1]), (3, [0, 0, 0, 0, .5, .5, .5, 1, 1, 1, 1]),
                                (2, [0, 0, 0, .3, 1, 1, 1])]),
    ] + [((i, j, 0), (i + 1, j + 1, 1), [(2, [0, 0, 0, 1, 1, 1]), (3, [0, 0, 0, 0, 1, 1, 1, 1]), (2, [0, 0, 0, .6, 1, 1, 1])])
         for j in range(2) for i in range(2)]),
}
CASES["nc2d-b"] = (2, 9, 0, CASES["nc2d"][3])
# order 1 (small: tools/make_bad_mfem.py derives hostile files from it)
CASES["nc3d-p1"] = (3, 2, 0, [((0, 0, 1), (2, 2, 2), [(1, [0, 0, .5, 1, 1])] * 2 + [(1, [0, 0, 1, 1])])] +
                    [((i, j, 0), (i + 1, j + 1, 1), [(1, [0, 0, 1, 1])] * 3) for j in range(2) for i in range(2)])
CASES["nc3d-b"] = (3, 4, 0, CASES["nc3d"][3])


def layout(dim, seed, boxes):
    """elements (MFEM corner order), per element its local frame and knots, vertex positions"""
    rng = random.Random(seed)
    rot = rotations(dim)
    corner = SQ if dim == 2 else [c + (0,) for c in SQ] + [c + (1,) for c in SQ]
    vid, vpos, elems = {}, [], []
    for lo, hi, kv in boxes:
        ax, sg = rng.choice(rot)
        vs = []
        for l in corner:
            g = list(lo)
            for d in range(dim):
                g[ax[d]] = (lo[ax[d]] if (l[d] if sg[d] > 0 else 1 - l[d]) == 0 else hi[ax[d]])
            g = tuple(g)
            if g not in vid:
                vid[g] = len(vpos)
                vpos.append(g)
            vs.append(vid[g])
        elems.append((vs, ax, sg, lo, hi, kv))
    # vertex numbers increasing along every axis (z, y, x): MFEM's CheckPatches wants
    # the parallel edges of a patch to run its knot vector the same way, and an edge
    # runs it from its lower vertex to its higher
    order = sorted(range(len(vpos)), key=lambda v: tuple(reversed(vpos[v])))
    new = {v: i for i, v in enumerate(order)}
    elems = [([new[v] for v in e[0]],) + e[1:] for e in elems]
    return elems, [vpos[v] for v in order]


def edge_kv(el, a, b, vpos):
    """the knot vector of element edge (a, b) from its lower vertex to its higher"""
    vs, ax, sg, lo, hi, kv = el
    pa, pb = vpos[vs[a]], vpos[vs[b]]
    axis = [d for d in range(len(pa)) if pa[d] != pb[d]][0]
    deg, k = kv[axis]
    lo_v, hi_v = (pa, pb) if vs[a] < vs[b] else (pb, pa)
    return deg, tuple(k if lo_v[axis] < hi_v[axis] else flip(k))


def on_segment(p, a, b):
    """p strictly inside the axis-parallel segment a-b?"""
    d = [i for i in range(len(a)) if a[i] != b[i]]
    if len(d) != 1:
        return False
    i = d[0]
    return all(p[j] == a[j] for j in range(len(a)) if j != i) and min(a[i], b[i]) < p[i] < max(a[i], b[i])


def topology(dim, elems, vpos, variant):
    """MFEM's edges (first appearance), knot vectors, vertex_to_knotspan rows, and the
    number of degrees of freedom (masters have none of their own)"""
    LE = QE if dim == 2 else HE
    edges, eidx, kvs, kvidx = [], {}, [], {}
    for el in elems:
        for a, b in LE:
            key = frozenset((el[0][a], el[0][b]))
            deg, k = edge_kv(el, a, b, vpos)
            if key in eidx:
                assert edges[eidx[key]][3] == (deg, k), "edge knot vectors disagree"
                continue
            if (deg, k) not in kvidx:
                kvidx[(deg, k)] = len(kvs)
                kvs.append((deg, k))
            eidx[key] = len(edges)
            edges.append((kvidx[(deg, k)], min(el[0][a], el[0][b]), max(el[0][a], el[0][b]), (deg, k)))
    rows, masters, mfaces = [], set(), set()
    if dim == 2:
        for kv, a, b, _ in edges:
            inside = [v for v in range(len(vpos)) if on_segment(vpos[v], vpos[a], vpos[b])]
            if inside:
                masters.add(frozenset((a, b)))
                p0, p1 = (max(a, b), min(a, b)) if variant else (a, b)  # from the higher vertex: MFEM reverses the pieces
                i = [d for d in range(2) if vpos[a][d] != vpos[b][d]][0]
                inside.sort(key=lambda v: abs(vpos[v][i] - vpos[p0][i]))
                deg, k = kvs[kv]
                kk = k if p0 < p1 else flip(k)  # from p0
                spans = sorted(set(kk))
                for v in inside:
                    t = abs(vpos[v][i] - vpos[p0][i]) / abs(vpos[p1][i] - vpos[p0][i])
                    rows.append("%d %d %d %d" % (v, spans.index(min(spans, key=lambda s: abs(s - t))), p0, p1))
    else:
        seenf = set()
        for el in elems:
            w = [el[0][c] for c in HF[0]]
            for f in HF:
                w = [el[0][c] for c in f]
                key = frozenset(w)
                if key in seenf:
                    continue
                seenf.add(key)
                P = [vpos[v] for v in w]
                lo = [min(p[d] for p in P) for d in range(3)]
                hi = [max(p[d] for p in P) for d in range(3)]
                inside = [v for v in range(len(vpos)) if v not in w and all(lo[d] <= vpos[v][d] <= hi[d] for d in range(3))]
                # a parent face has a hanging vertex strictly inside (one on its edge only
                # belongs to the face that has it inside)
                if not any(sum(lo[d] < vpos[v][d] < hi[d] for d in range(3)) == 2 for v in inside):
                    continue
                mfaces.add(key)
                # the face's own frame (variant 0), or reflected, not transposed (MFEM's Reorder2D: s0 = (1, 0))
                pv = [w[1], w[0], w[3], w[2]] if variant else [w[2], w[3], w[0], w[1]]
                for q in range(4):
                    masters.add(frozenset((pv[q], pv[(q + 1) % 4])))
                o, e1, e2 = vpos[pv[0]], vpos[pv[1]], vpos[pv[3]]
                d1 = [d for d in range(3) if o[d] != e1[d]][0]
                d2 = [d for d in range(3) if o[d] != e2[d]][0]
                got = []
                for v in inside:
                    if (vpos[v][d1], vpos[v][d2]) in ((o[d1], o[d2]), (e1[d1], o[d2]), (o[d1], e2[d2]), (e1[d1], e2[d2])):
                        continue
                    got.append((round(abs(vpos[v][d1] - o[d1])), round(abs(vpos[v][d2] - o[d2])), v))
                for k1, k2, v in sorted(got):
                    rows.append("%d %d %d %d %d %d %d" % (v, k1, k2, *pv))
    ndof = len(vpos)
    for kv, a, b, (deg, k) in edges:
        if frozenset((a, b)) not in masters:
            ndof += len(k) - deg - 1 - 2
    ncp = lambda el, d: len(el[5][d][1]) - el[5][d][0] - 1
    if dim == 3:
        seenf = set()
        for el in elems:
            for f in HF:
                w = [el[0][c] for c in f]
                key = frozenset(w)
                if key in seenf:
                    continue
                seenf.add(key)
                if key not in mfaces:
                    n = [edge_kv(el, f[0], f[1], vpos), edge_kv(el, f[0], f[3], vpos)]
                    ndof += (len(n[0][1]) - n[0][0] - 3) * (len(n[1][1]) - n[1][0] - 3)
    for el in elems:
        ndof += math.prod(ncp(el, d) - 2 for d in range(dim))
    return edges, kvs, rows, ndof


FEC = "NURBS"  # variable order: MFEM keeps the knot vectors' orders (NURBSp elevates every one to p)


def write(path, dim, elems, vpos, edges, kvs, rows, wts, pts):
    out = ["MFEM NURBS NC-patch mesh v1.0\ndimension\n%d\n\n# rank attr geom ref_type nodes/children\nelements\n%d\n" % (dim, len(elems))]
    out.extend("0 1 %d 0 %s\n" % (3 if dim == 2 else 5, " ".join(map(str, e[0]))) for e in elems)
    out.append("\nboundary\n0\n\nvertex_to_knotspan\n%d\n" % len(rows))
    out.extend(r + "\n" for r in rows)
    out.append("\ncoordinates\n%d\n%d\n" % (len(vpos), dim))
    out.extend(" ".join("%.17g" % c for c in phys(p)[0]) + "\n" for p in vpos)
    out.append("\nedges\n%d\n" % len(edges))
    out.extend("%d %d %d\n" % e[:3] for e in edges)
    out.append("\nknotvectors\n%d\n" % len(kvs))
    out.extend("%d %d %s\n" % (deg, len(k) - deg - 1, " ".join(repr(float(x)) for x in k)) for deg, k in kvs)
    out.append("\nspacing\n0\n\nweights\n")
    out.extend("%.17g\n" % w for w in wts)
    out.append("\nFiniteElementSpace\nFiniteElementCollection: %s\nVDim: %d\nOrdering: 1\n\n" % (FEC, dim))
    out.extend(" ".join("%.17g" % c for c in p) + "\n" for p in pts)
    out.append("mfem_mesh_end\n")
    with open(path, "w") as f:
        f.write("".join(out))


def patch_dofs(path, npatch):
    m = M.Mesh(path, 1, 1)
    fes = m.GetNodalFESpace()
    a, res = M.intArray(), []
    for p in range(npatch):
        fes.GetPatchDofs(p, a)
        res.append(a.ToList())
    return res


def make_case(name, dim, seed, variant, boxes, moved=None):
    elems, vpos = layout(dim, seed, boxes)
    edges, kvs, rows, ndof = topology(dim, elems, vpos, variant)
    path = os.path.join(OUT, name + ".mesh")
    write(path, dim, elems, vpos, edges, kvs, rows, [1.0] * ndof, [(0.0,) * dim] * ndof)
    dofs = patch_dofs(path, len(elems))
    X = [None] * ndof
    for e, el in enumerate(elems):
        vs, ax, sg, lo, hi, kv = el
        n = [len(kv[ax[d]][1]) - kv[ax[d]][0] - 1 for d in range(dim)]
        for t, idx in enumerate(itertools.product(*[range(q) for q in reversed(n)])):
            idx = tuple(reversed(idx))  # direction 0 fastest
            G = list(map(float, lo))
            for d in range(dim):
                deg, k = kv[ax[d]]
                g = greville(deg, k, idx[d] if sg[d] > 0 else n[d] - 1 - idx[d])
                G[ax[d]] = lo[ax[d]] + (hi[ax[d]] - lo[ax[d]]) * g
            x, w = phys(G)
            if moved and moved == (e, idx):
                x = tuple(c + (2.5 if i == 0 else 0) for i, c in enumerate(x))
            q = dofs[e][t]
            if X[q] is not None and max(abs(a - b) for a, b in zip(X[q][0], x)) > 1e-12:
                sys.exit("%s: degree of freedom %d at two places (patch %d): %s %s" % (name, q, e, X[q][0], x))
            X[q] = (x, w)
    assert all(v is not None for v in X), "a degree of freedom in no patch"
    write(path, dim, elems, vpos, edges, kvs, rows, [v[1] for v in X], [v[0] for v in X])
    m = M.Mesh(path, 1, 1)
    neg = record(m, os.path.join(OUT, name + ".txt"))
    print("%s: %d patches, %d MFEM elements, %d degrees of freedom, %d samples with det J < 0" % (name, len(elems), m.GetNE(), ndof, neg))


def record(mesh, path):
    """MFEM's element transformation at the corners and the centre (tests/data/mfem3d format)"""
    dim = mesh.Dimension()
    pts = list(itertools.product((0.0, 1.0), repeat=dim)) + [(0.5,) * dim]
    neg = 0
    with open(path, "w") as f:
        f.write("# element %s %s detJ (MFEM %s element transformation)\n" %
                ("xi eta zeta" if dim == 3 else "xi eta", "x y z" if dim == 3 else "x y", mfem.__version__))
        for e in range(mesh.GetNE()):
            T = mesh.GetElementTransformation(e)
            for r in pts:
                ip = M.IntegrationPoint()
                ip.Set3(*r) if dim == 3 else ip.Set2(*r)
                T.SetIntPoint(ip)
                x = T.Transform(ip)
                dj = T.Weight()
                neg += dj < 0
                f.write("%d %s %s %.13g\n" % (e, " ".join("%g" % v for v in r), " ".join("%.13g" % x[c] for c in range(dim)), dj))
    return neg


# ---- the check: hovalid's patches (through the C library) against MFEM ----------

class Patch(ctypes.Structure):
    _fields_ = [("dim", ctypes.c_int), ("degree", ctypes.c_int * 3), ("ncp", ctypes.c_int * 3),
                ("knots", ctypes.POINTER(ctypes.c_double) * 3), ("xyz", ctypes.POINTER(ctypes.c_double)),
                ("weights", ctypes.POINTER(ctypes.c_double)), ("homogeneous", ctypes.c_int)]


class NMesh(ctypes.Structure):
    _fields_ = [("dim", ctypes.c_int), ("npatch", ctypes.c_int), ("patch", ctypes.POINTER(Patch))]


def hv_patches(lib, path):
    m = NMesh()
    err = ctypes.create_string_buffer(400)
    rc = lib.hv_read_mfem_nurbs(path.encode(), ctypes.byref(m), err, 400)
    if rc:
        return None, err.value.decode()
    out = []
    for i in range(m.npatch):
        P = m.patch[i]
        dim = P.dim
        ncp = [P.ncp[d] for d in range(dim)]
        n = math.prod(ncp)
        knots = [[P.knots[d][j] for j in range(ncp[d] + P.degree[d] + 1)] for d in range(dim)]
        xyz = [P.xyz[j] for j in range(n * dim)]
        w = [P.weights[j] for j in range(n)] if P.weights else [1.0] * n
        out.append((dim, [P.degree[d] for d in range(dim)], ncp, knots, xyz, w, P.homogeneous))
    lib.hv_nurbs_mesh_free(ctypes.byref(m))
    return out, None


def basis(deg, k, u):
    """the B-spline basis functions of degree deg at u (Cox-de Boor, right-continuous but
    closed at the last knot)"""
    n = len(k) - deg - 1
    N = [0.0] * (len(k) - 1)
    for i in range(len(k) - 1):
        if k[i] <= u < k[i + 1] or (u == k[-1] and k[i] < k[i + 1] == k[-1]):
            N[i] = 1.0
            if u == k[-1]:
                break
    for p in range(1, deg + 1):
        for i in range(len(k) - 1 - p):
            a = (u - k[i]) / (k[i + p] - k[i]) * N[i] if k[i + p] > k[i] else 0.0
            b = (k[i + p + 1] - u) / (k[i + p + 1] - k[i + 1]) * N[i + 1] if k[i + p + 1] > k[i + 1] else 0.0
            N[i] = a + b
    return N[:n]


def evaluate(P, uvw):
    dim, deg, ncp, knots, xyz, w, homog = P
    B = [basis(deg[d], knots[d], uvw[d]) for d in range(dim)]
    num, den = [0.0] * dim, 0.0
    for idx in itertools.product(*[range(q) for q in reversed(ncp)]):
        idx = tuple(reversed(idx))
        b = math.prod(B[d][idx[d]] for d in range(dim))
        if b == 0:
            continue
        j = sum(idx[d] * math.prod(ncp[:d]) for d in range(dim))
        wx = [xyz[j * dim + c] * (1 if homog else w[j]) for c in range(dim)]
        num = [num[c] + b * wx[c] for c in range(dim)]
        den += b * w[j]
    return [c / den for c in num]


def spans(knots, deg, ncp):
    return [(knots[i], knots[i + 1]) for i in range(deg, ncp) if knots[i] < knots[i + 1]]


def check(lib, path, hv):
    pats, err = hv_patches(lib, path)
    if pats is None:
        print("FAIL %s: hovalid refuses it: %s" % (path, err))
        return 1
    m = M.Mesh(path, 1, 1)
    dim = m.Dimension()
    refs = list(itertools.product((0.0, 1.0), repeat=dim)) + [(0.5,) * dim, (0.2, 0.7, 0.4)[:dim], (0.9, 0.35, 0.6)[:dim]]
    e, worst, bad = 0, 0.0, 0
    for P in pats:
        sp = [spans(P[3][d], P[1][d], P[2][d]) for d in range(dim)]
        for idx in itertools.product(*[range(len(s)) for s in reversed(sp)]):
            idx = tuple(reversed(idx))
            T = m.GetElementTransformation(e)
            for r in refs:
                ip = M.IntegrationPoint()
                ip.Set3(*r) if dim == 3 else ip.Set2(*r)
                T.SetIntPoint(ip)
                x = T.Transform(ip)
                u = [sp[d][idx[d]][0] + (sp[d][idx[d]][1] - sp[d][idx[d]][0]) * r[d] for d in range(dim)]
                y = evaluate(P, u)
                dev = max(abs(x[c] - y[c]) / (1 + abs(x[c])) for c in range(dim))
                worst = max(worst, dev)
                bad += dev > 1e-10
            e += 1
    if e != m.GetNE():
        print("FAIL %s: hovalid has %d spans, MFEM %d elements" % (path, e, m.GetNE()))
        return 1
    print("%s %s: %d patches, %d spans = MFEM elements, %d points, largest relative difference %.2g" %
          ("FAIL" if bad else "ok  ", os.path.relpath(path, ROOT), len(pats), e, e * len(refs), worst))
    nbad = bad
    # invalid spans: MFEM's det J at hovalid's witness
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "e.csv")
        subprocess.run([hv, "--elements=" + out, path], stdout=subprocess.DEVNULL)
        rows = list(csv.DictReader(open(out)))
    first, e = [], 0
    for P in pats:
        first.append(e)
        e += math.prod(len(spans(P[3][d], P[1][d], P[2][d])) for d in range(dim))
    for r in rows:
        if r["verdict"] != "invalid":
            continue
        f = r["element"].split(":")
        p, idx = int(f[1]) - 1, [int(v) for v in f[2:]]
        P = pats[p]
        sp = [spans(P[3][d], P[1][d], P[2][d]) for d in range(dim)]
        el = first[p] + sum(idx[d] * math.prod(len(sp[q]) for q in range(d)) for d in range(dim))
        u = [float(v) for v in r["witness"].split(":")[0].split()]
        ref = [(u[d] - sp[d][idx[d]][0]) / (sp[d][idx[d]][1] - sp[d][idx[d]][0]) for d in range(dim)]
        T = m.GetElementTransformation(el)
        ip = M.IntegrationPoint()
        ip.Set3(*ref) if dim == 3 else ip.Set2(*ref)
        T.SetIntPoint(ip)
        dj = T.Weight()
        print("     invalid %s: witness (%s) = MFEM element %d at %s, MFEM det J %.6g%s" %
              (r["element"], " ".join("%.6g" % v for v in u), el, " ".join("%.6g" % v for v in ref), dj, "" if dj < 0 else "  FAIL"))
        nbad += dj >= 0
    return 1 if nbad else 0


def main():
    args = sys.argv[1:]
    only = "--check-only" in args
    args = [a for a in args if a != "--check-only"]
    written = []
    if not only:
        os.makedirs(OUT, exist_ok=True)
        for name, (dim, seed, variant, boxes) in CASES.items():
            make_case(name, dim, seed, variant, boxes)
            written.append(os.path.join(OUT, name + ".mesh"))
        dim, seed, variant, boxes = CASES["nc2d"]
        make_case("bad2d", dim, seed, variant, boxes, moved=(0, (1, 2)))
        written.append(os.path.join(OUT, "bad2d.mesh"))
    else:
        written = [os.path.join(OUT, f) for f in sorted(os.listdir(OUT)) if f.endswith(".mesh")]
    lib = ctypes.CDLL(os.path.join(ROOT, "build", "libhovalid.so"))
    hv = os.path.join(ROOT, "build", "hovalid")
    bad = 0
    for path in written + [p for p in SHARED if os.path.exists(p)] + args:
        bad += check(lib, path, hv)
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
