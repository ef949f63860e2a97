#!/usr/bin/env python3
"""MFEM meshes made and printed by MFEM itself, with MFEM's own element maps
recorded, for tests/test_io_mfem_mesh.c (tests/data/mfem/).

Needs PyMFEM (pip install mfem==4.10.0.1, in a venv: not in the repository);
make test does not: the .mesh files and the .expected files are committed.

Each mesh is built from a Cartesian grid whose elements get random
orientation-preserving vertex rotations (so that edges and faces meet with
every orientation), given nodes of a finite element collection, warped by a
smooth map (and for the "-bad" meshes some nodes then moved to make invalid
elements), printed with MFEM's Mesh.Print, and read back by MFEM
(refine = 0, fix_orientation = False: the elements as written).  For every
element of the mesh MFEM read, NAME.expected holds MFEM's element map at the
lattice points a / p (a integer, lexicographic: last coordinate slowest) of
the element at the collection's order p, and the least Jacobian determinant
MFEM finds on the lattice of order 2 p + 2.

usage: make_mfem_testdata.py OUTDIR          every mesh
       make_mfem_testdata.py --only NAME...  those (into tests/data/mfem)
       make_mfem_testdata.py --check HOVALID [NAME...]  hovalid against MFEM
         (default: NEW_CASES), from the repository root
"""
import itertools
import math
import os
import random
import sys

import mfem.ser as mfem

GEOM_DIM = {2: 2, 3: 2, 4: 3, 5: 3, 6: 3, 7: 3}
VERT = {
    2: [(0, 0, 0), (1, 0, 0), (0, 1, 0)],
    3: [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)],
    4: [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)],
    5: [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)],
    6: [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (0, 1, 1)],
}


def lattice(g, p):
    """lattice points of geometry g at order p, c slowest, a fastest"""
    out = []
    cz = p if GEOM_DIM[g] == 3 else 0
    for c in range(cz + 1):
        for b in range(p + 1):
            for a in range(p + 1):
                ok = {2: a + b <= p, 3: True, 4: a + b + c <= p, 5: True, 6: a + b <= p,
                      7: a <= p - c and b <= p - c}[g]
                if ok:
                    out.append((a, b, c))
    return out


def parity(perm):
    s = 0
    for i in range(len(perm)):
        for j in range(i + 1, len(perm)):
            s += perm[i] > perm[j]
    return s % 2


def rotations(g):
    """orientation-preserving vertex permutations of a reference element"""
    if g == 2:
        return [(0, 1, 2), (1, 2, 0), (2, 0, 1)]
    if g == 3:
        return [(0, 1, 2, 3), (1, 2, 3, 0), (2, 3, 0, 1), (3, 0, 1, 2)]
    if g == 4:
        return [q for q in itertools.permutations(range(4)) if parity(q) == 0]
    if g == 7:
        return [(0, 1, 2, 3, 4), (1, 2, 3, 0, 4), (2, 3, 0, 1, 4), (3, 0, 1, 2, 4)]
    if g == 6:
        tri = [(0, 1, 2), (1, 2, 0), (2, 0, 1)]
        out = [t + tuple(x + 3 for x in t) for t in tri]
        # flip z with a reflection of the triangle: orientation kept
        out += [tuple(x + 3 for x in (t[0], t[2], t[1])) + (t[0], t[2], t[1]) for t in tri]
        return out
    if g == 5:
        out = []
        V = VERT[5]
        for perm in itertools.permutations(range(3)):
            for signs in itertools.product((1, -1), repeat=3):
                R = [[0] * 3 for _ in range(3)]
                for i in range(3):
                    R[i][perm[i]] = signs[i]
                det = (R[0][0] * (R[1][1] * R[2][2] - R[1][2] * R[2][1]) - R[0][1] * (R[1][0] * R[2][2] - R[1][2] * R[2][0])
                       + R[0][2] * (R[1][0] * R[2][1] - R[1][1] * R[2][0]))
                if det != 1:
                    continue
                q = []
                for k in range(8):
                    c = [2 * x - 1 for x in V[k]]
                    rc = tuple((sum(R[i][j] * c[j] for j in range(3)) + 1) // 2 for i in range(3))
                    q.append(V.index(rc))
                out.append(tuple(q))
        return out
    raise ValueError(g)


def cartesian(g, n):
    if g == 2:
        return mfem.Mesh.MakeCartesian2D(n, n, mfem.Element.TRIANGLE, True, 1.0, 1.0)
    if g == 3:
        return mfem.Mesh.MakeCartesian2D(n, n, mfem.Element.QUADRILATERAL, True, 1.0, 1.0)
    t = {4: mfem.Element.TETRAHEDRON, 5: mfem.Element.HEXAHEDRON, 6: mfem.Element.WEDGE, 7: mfem.Element.PYRAMID}[g]
    return mfem.Mesh.MakeCartesian3D(n, n, n, t, 1.0, 1.0, 1.0)


def rotated(geoms, n, rng, flip0=False):
    """a Cartesian grid (several geometries: one block each, side by side)
    whose elements have random rotations"""
    verts, elems = [], []
    for bi, g in enumerate(geoms):
        src = cartesian(g, n)
        base = len(verts)
        for i in range(src.GetNV()):
            v = list(src.GetVertexArray(i))
            v = v + [0.0] * (3 - len(v))
            v[0] += 1.0 * bi  # blocks side by side, sharing a face
            verts.append(v)
        for e in range(src.GetNE()):
            vl = [base + x for x in src.GetElementVertices(e)]
            q = rng.choice(rotations(g))
            vl = [vl[k] for k in q]
            if flip0 and not elems:  # inside out
                vl[0], vl[1] = vl[1], vl[0]
            elems.append((src.GetElementGeometry(e), vl))
    # merge vertices shared by neighbouring blocks
    key = {}
    remap = []
    uniq = []
    for v in verts:
        k = tuple(round(x, 9) for x in v)
        if k not in key:
            key[k] = len(uniq)
            uniq.append(v)
        remap.append(key[k])
    dim = GEOM_DIM[geoms[0]]
    m = mfem.Mesh(dim, len(uniq), len(elems), 0, dim)
    for v in uniq:
        m.AddVertex(v[:dim])
    for g, vl in elems:
        vl = [remap[x] for x in vl]
        if g == 2: m.AddTriangle(vl, 1)
        elif g == 3: m.AddQuad(vl, 1)
        elif g == 4: m.AddTet(vl, 1)
        elif g == 5: m.AddHex(vl, 1)
        elif g == 6: m.AddWedge(vl, 1)
        elif g == 7: m.AddPyramid(vl, 1)
    m.FinalizeTopology()
    m.Finalize(False, False)
    return m


class Warp(mfem.VectorPyCoefficient):
    def __init__(self, dim):
        mfem.VectorPyCoefficient.__init__(self, dim)
        self.dim = dim

    def EvalValue(self, x):
        if self.dim == 2:
            return [x[0] + 0.06 * math.sin(math.pi * x[1]) + 0.03 * x[0] * x[1],
                    x[1] + 0.05 * math.sin(2.0 * x[0]) - 0.02 * x[0] * x[0]]
        return [x[0] + 0.05 * math.sin(math.pi * x[1]) + 0.02 * x[2] * x[2],
                x[1] + 0.04 * math.sin(2.0 * x[2]) - 0.02 * x[0] * x[0],
                x[2] + 0.05 * math.cos(1.5 * x[0]) * x[1]]


KEEP = []  # collections and spaces must outlive the meshes


def set_nodes(m, fecname, ordering):
    dim = m.Dimension()
    fec = mfem.FiniteElementCollection.New(fecname)
    fes = mfem.FiniteElementSpace(m, fec, dim, ordering)
    KEEP.extend([fec, fes])
    m.SetNodalFESpace(fes)


def shape_perm(fe_to, fe_from, rng):
    """local dof i of fe_to is local dof perm[i] of fe_from: the same function
    (CalcShape at 40 random points, the match asserted to 1e-14).  Found from
    the functions, not from GetNodes: MFEM 4.10's L2_T2 pyramid reports every
    node with z = 0."""
    g = fe_to.GetGeomType()
    pts = []
    for _ in range(40):
        u, v, w = rng.random(), rng.random(), rng.random()
        pts.append((u * (1 - w), v * (1 - w), w) if g == mfem.Geometry.PYRAMID else (u, v, w))
    def shapes(fe):
        out = []
        for x in pts:
            ip = mfem.IntegrationPoint()
            ip.Set3(*x)
            s = mfem.Vector(fe.GetDof())
            fe.CalcShape(ip, s)
            out.append(list(s.GetDataArray()))
        return out
    st, sf = shapes(fe_to), shapes(fe_from)
    n = fe_to.GetDof()
    assert fe_from.GetDof() == n
    perm = []
    for i in range(n):
        j = min(range(n), key=lambda j: max(abs(st[t][i] - sf[t][j]) for t in range(len(pts))))
        assert max(abs(st[t][i] - sf[t][j]) for t in range(len(pts))) < 1e-14, (i, j)
        perm.append(j)
    assert sorted(perm) == list(range(n))
    return perm


def copy_to_l2(m, l2name, ordering, rng):
    """m's nodes (an H1Pos space) copied, element by element, into the L2_T2
    space of the same order (the same Bernstein functions: shape_perm), which
    becomes m's nodal space.  Not SetNodalFESpace's own projection: with
    MFEM 4.10's L2_T2 pyramids (their GetNodes z = 0) it makes even a straight
    pyramid flat (det J = 0 at (0.2, 0.2, 0.3); H1Pos: 0.5).  MFEM's map of every
    element is asserted to be the H1Pos one at 20 random points."""
    old = m.GetNodes()
    fh = old.FESpace()
    sdim = m.SpaceDimension()
    vals, maps = [], []
    for e in range(m.GetNE()):
        vd = fh.GetElementVDofs(e)
        nd = len(vd) // sdim
        vals.append([[old[vd[k + c * nd]] for c in range(sdim)] for k in range(nd)])
        T = m.GetElementTransformation(e)
        pts = []
        for _ in range(20):
            u, v, w = rng.random(), rng.random(), rng.random()
            x = (u * (1 - w), v * (1 - w), w) if m.GetElementGeometry(e) == 7 else (u, v, w)
            ip = mfem.IntegrationPoint()
            ip.Set3(*x)
            T.SetIntPoint(ip)
            pts.append((x, list(T.Transform(ip, mfem.Vector(sdim))), T.Jacobian().Det()))
        maps.append(pts)
    fec = mfem.FiniteElementCollection.New(l2name)
    fes = mfem.FiniteElementSpace(m, fec, sdim, ordering)
    KEEP.extend([fec, fes])
    perms = {}
    for e in range(m.GetNE()):
        g = m.GetElementGeometry(e)
        if g not in perms:
            perms[g] = shape_perm(fes.GetFE(e), fh.GetFE(e), rng)
    m.SetNodalFESpace(fes)
    nodes = m.GetNodes()
    for e in range(m.GetNE()):
        vd = fes.GetElementVDofs(e)
        nd = len(vd) // sdim
        perm = perms[m.GetElementGeometry(e)]
        for k in range(nd):
            for c in range(sdim):
                nodes[vd[k + c * nd]] = vals[e][perm[k]][c]
    for e in range(m.GetNE()):
        T = m.GetElementTransformation(e)
        for x, X, dj in maps[e]:
            ip = mfem.IntegrationPoint()
            ip.Set3(*x)
            T.SetIntPoint(ip)
            Y = list(T.Transform(ip, mfem.Vector(sdim)))
            assert max(abs(a - b) for a, b in zip(X, Y)) < 1e-13, (e, x, X, Y)
            assert abs(T.Jacobian().Det() - dj) <= 1e-12 * (1 + abs(dj)), (e, x)


def record(path, out):
    m = mfem.Mesh(path, 1, 0, False)
    nodes = m.GetNodes()
    p = nodes.FESpace().GetMaxElementOrder() if nodes is not None else 1
    dim, sdim = m.Dimension(), m.SpaceDimension()
    lines = ["# MFEM %s: element geometry order points min-det, then MFEM's map at every lattice point" % "4.10 (PyMFEM 4.10.0.1)",
             "elements %d order %d" % (m.GetNE(), p)]
    for e in range(m.GetNE()):
        g = m.GetElementGeometry(e)
        T = m.GetElementTransformation(e)
        pts = lattice(g, p)
        vals = []
        for a in pts:
            ip = mfem.IntegrationPoint()
            ip.Set3(a[0] / p, a[1] / p, a[2] / p)
            T.SetIntPoint(ip)
            v = mfem.Vector(sdim)
            x = T.Transform(ip, v)  # PyMFEM returns the point (v is left alone)
            vals.append([float(c) for c in x] + [0.0] * (3 - sdim))
        q = 2 * p + 2
        dmin = math.inf
        for a in lattice(g, q):
            ip = mfem.IntegrationPoint()
            ip.Set3(a[0] / q, a[1] / q, a[2] / q)
            T.SetIntPoint(ip)
            dj = T.Jacobian().Det()
            dmin = dj if dj < dmin else dmin
        lines.append("E %d %d %d %d %.17g" % (e, g, p, len(pts), dmin))
        for v in vals:
            lines.append("%.17g %.17g %.17g" % tuple(v))
    with open(out, "w") as f:
        f.write("\n".join(lines) + "\n")


def perturb(m, rng, frac):
    """move some non-vertex dofs of some elements far: invalid elements"""
    nodes = m.GetNodes()
    fes = nodes.FESpace()
    ne = m.GetNE()
    nv = m.GetNV() if fes.FEColl().Name().startswith("H1") else 0
    picked = sorted(rng.sample(range(ne), max(1, int(frac * ne))))
    for e in picked:
        vd = fes.GetElementVDofs(e)
        nd = len(vd) // m.SpaceDimension()
        # a dof that is not a vertex dof
        cand = [k for k in range(nd) if fes.GetElementDofs(e)[k] >= nv]
        k = rng.choice(cand)
        for c in range(m.SpaceDimension()):
            i = vd[k + c * nd]
            i = i if i >= 0 else -1 - i
            nodes[i] = nodes[i] + rng.choice((-1, 1)) * 0.9
    return picked


B_, V_ = 0, 1  # Ordering byNODES, byVDIM
# the cases certified since tools/mfem_coverage.py's survey (positions checked
# by tests/test_io_mfem_mesh.c, verdicts and witnesses by --check)
NEW_CASES = [
    # Gauss-Lobatto (MFEM's default H1_) of order 4 on quadrilaterals,
    # hexahedra and prisms: quad25, hex125, prism75 with HV_GAUSS_LOBATTO
    ("quad-p4-gl", [3], 2, "H1_2D_P4", V_, 0), ("quad-p4-gl-bad", [3], 3, "H1_2D_P4", B_, 0.3),
    ("hex-p4-gl", [5], 2, "H1_3D_P4", B_, 0), ("hex-p4-gl-bad", [5], 2, "H1_3D_P4", V_, 0.3),
    ("prism-p4-gl", [6], 2, "H1_3D_P4", V_, 0), ("prism-p4-gl-bad", [6], 2, "H1_3D_P4", B_, 0.3),
    ("prism-l2-p4-gl", [6], 1, "L2_T1_3D_P4", V_, 0),
    # H1Pos / L2 positive prisms of order 4 (the bottom face's dofs transposed)
    ("prism-l2-p4-pos-bad", [6], 2, "L2_T2_3D_P4", B_, 0.3),
    # closed Gauss-Legendre of order 3 (H1@c_, L2_T7): HV_CLOSED_GL
    ("tri-p3-cgl", [2], 2, "H1@c_2D_P3", B_, 0), ("tri-p3-cgl-bad", [2], 3, "H1@c_2D_P3", V_, 0.3),
    ("quad-p3-cgl-bad", [3], 3, "H1@c_2D_P3", B_, 0.3),
    ("tet-p3-cgl", [4], 1, "H1@c_3D_P3", V_, 0), ("tet-p3-cgl-bad", [4], 1, "H1@c_3D_P3", B_, 0.3),
    ("hex-p3-cgl", [5], 2, "H1@c_3D_P3", V_, 0), ("hex-p3-cgl-bad", [5], 2, "H1@c_3D_P3", B_, 0.3),
    ("prism-p3-cgl", [6], 2, "H1@c_3D_P3", B_, 0), ("prism-p3-cgl-bad", [6], 2, "H1@c_3D_P3", V_, 0.3),
    ("hex-l2-p3-cgl-bad", [5], 1, "L2_T7_3D_P3", V_, 0.3),
    # L2_T2 (positive) pyramids beside hexahedra, orders 1-4: hovalid's pyr5,
    # pyr14pos, pyr30pos, pyr55pos; the nodes of the H1Pos mesh copied in
    ("hex-pyr-l2-p1-pos", [7, 5], 1, "H1Pos_3D_P1>L2_T2_3D_P1", V_, 0),
    ("hex-pyr-l2-p2-pos", [5, 7], 1, "H1Pos_3D_P2>L2_T2_3D_P2", B_, 0),
    ("hex-pyr-l2-p3-pos", [7, 5], 1, "H1Pos_3D_P3>L2_T2_3D_P3", V_, 0),
    ("hex-pyr-l2-p4-pos", [5, 7], 1, "H1Pos_3D_P4>L2_T2_3D_P4", B_, 0),
    ("pyr-l2-p2-pos-bad", [7], 2, "H1Pos_3D_P2>L2_T2_3D_P2", V_, 0.3),
    ("pyr-l2-p3-pos-bad", [7], 1, "H1Pos_3D_P3>L2_T2_3D_P3", B_, 0.5),
    ("pyr-l2-p4-pos-bad", [7], 1, "H1Pos_3D_P4>L2_T2_3D_P4", V_, 0.5),
    # MFEM's other L2 pyramids (L2_FuentesPyramidElement, (p + 1)^3 dofs):
    # read and skipped, the hexahedron after them certified (its dofs after
    # the pyramids' blocks)
    ("pyr-hex-l2-p2", [7, 5], 1, "L2_T1_3D_P2", V_, 0), ("pyr-hex-l2-p3", [7, 5], 1, "L2_T1_3D_P3", B_, 0),
]


def check(hv, names):
    """hovalid on tests/data/mfem/NAME.mesh against MFEM: every element's
    verdict that of MFEM's det J sampled on the lattice of order 4p + 2 (each
    element clear-cut: |min| > 1e-6 max |det J|), MFEM's det J <= 0 at every
    witness, the same verdicts with --exact=always and -j 2.  Returns the
    number of disagreements and prints "name valid invalid" per mesh."""
    import csv
    import subprocess
    import tempfile
    from mfem_coverage import mfem_min_det
    bad = 0
    for name in names:
        path = os.path.join("tests/data/mfem", name + ".mesh")
        runs = []
        for extra in ([], ["--exact=always"], ["-j", "2"]):
            with tempfile.TemporaryDirectory() as d:
                c = os.path.join(d, "e.csv")
                subprocess.run([hv, "--elements=" + c] + extra + [path], stdout=subprocess.DEVNULL, check=False)
                runs.append(list(csv.DictReader(open(c))))
        rows = runs[0]
        if any([(r["verdict"], r["status"]) for r in x] != [(r["verdict"], r["status"]) for r in rows] for x in runs[1:]):
            print("%s: verdicts differ with --exact=always or -j 2" % name)
            bad += 1
        ref, wit = mfem_min_det(path, rows, 4)
        for r in rows:
            e = int(r["element"])
            lo, hi = ref[e]
            if abs(lo) <= 1e-6 * hi:
                print("%s element %d: not clear-cut (MFEM's min det J %g)" % (name, e, lo))
                bad += 1
            if r["verdict"] != ("valid" if lo > 0 else "invalid"):
                print("%s element %d: hovalid %s, MFEM's sampled det J %g" % (name, e, r["verdict"], lo))
                bad += 1
            if r["verdict"] == "valid" and not float(r["jmin_lower"]) <= lo * (1 + 1e-12):
                print("%s element %d: lower bound %s above MFEM's sample %g" % (name, e, r["jmin_lower"], lo))
                bad += 1
            if r["verdict"] == "invalid" and wit[e] > 1e-9 * hi:
                print("%s element %d: MFEM's det J at the witness %s is %g" % (name, e, r["witness"], wit[e]))
                bad += 1
        nv = sum(1 for r in rows if r["verdict"] == "valid")
        print("%s.mesh %d %d" % (name, nv, len(rows) - nv))
    return bad


def main():
    if len(sys.argv) > 2 and sys.argv[1] == "--check":
        sys.exit(1 if check(sys.argv[2], sys.argv[3:] or [c[0] for c in NEW_CASES]) else 0)
    only = sys.argv[2:] if len(sys.argv) > 2 and sys.argv[1] == "--only" else None
    out = "tests/data/mfem" if only is not None or len(sys.argv) < 2 else sys.argv[1]
    os.makedirs(out, exist_ok=True)
    B, V = mfem.Ordering.byNODES, mfem.Ordering.byVDIM
    cases = [
        # name, geometries, grid, collection (None: straight), ordering, perturb
        ("tri-straight", [2], 3, None, V, 0),
        ("quad-straight", [3], 3, None, V, 0),
        ("hex-straight", [5], 2, None, V, 0),
        ("prism-straight", [6], 2, None, V, 0),
        ("tri-p2-o0", [2], 3, "H1_2D_P2", B, 0),
        ("tri-p2-o1", [2], 3, "H1_2D_P2", V, 0),
        ("tri-p3-u", [2], 3, "H1@U_2D_P3", V, 0),
        ("tri-p4-pos", [2], 2, "H1Pos_2D_P4", B, 0),
        ("tri-p3-gl", [2], 2, "H1_2D_P3", V, 0),
        ("quad-p2", [3], 3, "H1_2D_P2", V, 0),
        ("quad-p3-u", [3], 3, "H1@U_2D_P3", B, 0),
        ("quad-p3-cubic", [3], 2, "Cubic", V, 0),
        ("quad-p2-pos", [3], 3, "H1Pos_2D_P2", V, 0),
        ("quad-l2-p2", [3], 3, "L2_T1_2D_P2", B, 0),
        ("quad-l2-p3-pos", [3], 2, "L2_T2_2D_P3", V, 0),
        ("mixed-2d-p2", [2, 3], 2, "H1_2D_P2", V, 0),
        ("tet-p2", [4], 2, "H1_3D_P2", V, 0),
        ("tet-p3-u", [4], 1, "H1@U_3D_P3", B, 0),
        ("tet-p3-cubic", [4], 1, "Cubic", V, 0),
        ("tet-p4-pos", [4], 1, "H1Pos_3D_P4", V, 0),
        ("hex-p2", [5], 2, "H1_3D_P2", B, 0),
        ("hex-p3-u", [5], 2, "H1@U_3D_P3", V, 0),
        ("hex-p3-cubic", [5], 2, "Cubic", V, 0),
        ("hex-p2-pos", [5], 2, "H1Pos_3D_P2", V, 0),
        ("prism-p2", [6], 2, "H1_3D_P2", V, 0),
        ("mixed-3d-p2", [5, 6, 4], 1, "H1_3D_P2", V, 0),
        # pyramids (MFEM's own H1 pyramid: orders 2-4 certified; the order-4
        # Gauss-Lobatto hexahedron is skipped: no table) beside hexahedra
        ("hex-pyr-p2", [5, 7], 1, "H1_3D_P2", V, 0),
        ("hex-pyr-p3-u", [7, 5], 1, "H1@U_3D_P3", B, 0),
        ("hex-pyr-p3-gl", [5, 7], 1, "H1_3D_P3", V, 0),
        ("hex-pyr-p4-u", [7, 5], 1, "H1@U_3D_P4", B, 0),
        ("hex-pyr-p4-gl", [5, 7], 1, "H1_3D_P4", V, 0),
        ("hex-pyr-p3-cgl", [7, 5], 1, "H1@c_3D_P3", B, 0),  # closed GL: the pyramids only (HV_CLOSED_GL)
        ("hex-pyr-p5-u", [7, 5], 1, "H1@U_3D_P5", B, 0),  # order 5: read, skipped by name
        # MFEM's H1Pos pyramids (hovalid's pyr14pos, pyr30pos, pyr55pos) beside hexahedra
        ("hex-pyr-p2-pos", [5, 7], 1, "H1Pos_3D_P2", V, 0),
        ("hex-pyr-p3-pos", [7, 5], 1, "H1Pos_3D_P3", B, 0),
        ("hex-pyr-p4-pos", [5, 7], 1, "H1Pos_3D_P4", V, 0),
        ("tri-p2-bad", [2], 3, "H1_2D_P2", V, 0.3),
        ("quad-p3-u-bad", [3], 3, "H1@U_2D_P3", V, 0.3),
        ("tet-p2-bad", [4], 1, "H1_3D_P2", B, 0.3),
        ("hex-p2-bad", [5], 2, "H1_3D_P2", V, 0.3),
        ("prism-p2-bad", [6], 2, "H1_3D_P2", V, 0.3),
        # prisms of orders 3-4 (Gmsh's prism40 / prism75 node sets): equispaced and
        # H1Pos certified, Gauss-Lobatto (no table in src/gl_gen.c) kept and skipped
        ("prism-p3-u", [6], 2, "H1@U_3D_P3", V, 0),
        ("prism-p3-pos", [6], 2, "H1Pos_3D_P3", B, 0),
        ("prism-p4-u", [6], 2, "H1@U_3D_P4", B, 0),
        ("prism-p4-pos", [6], 2, "H1Pos_3D_P4", V, 0),
        ("prism-p3-gl", [6], 1, "H1_3D_P3", V, 0),
        ("prism-p3-u-bad", [6], 2, "H1@U_3D_P3", V, 0.3),
        ("prism-p4-pos-bad", [6], 2, "H1Pos_3D_P4", B, 0.3),
        # Gauss-Lobatto nodes of order 3 and 4 (MFEM's H1_ default): HV_GAUSS_LOBATTO
        ("tri-p4-gl", [2], 2, "H1_2D_P4", B, 0),
        ("quad-p3-gl", [3], 2, "H1_2D_P3", V, 0),
        ("tet-p3-gl", [4], 1, "H1_3D_P3", V, 0),
        ("tet-p4-gl", [4], 1, "H1_3D_P4", B, 0),
        ("hex-p3-gl", [5], 1, "H1_3D_P3", V, 0),
        ("quad-p3-gl-bad", [3], 3, "H1_2D_P3", V, 0.3),
        ("tet-p3-gl-bad", [4], 1, "H1_3D_P3", B, 0.3),
        ("tri-p4-gl-bad", [2], 3, "H1_2D_P4", V, 0.3),
        # closed Gauss-Legendre nodes of order 3 (H1@c_): HV_CLOSED_GL, src/gl_gen.c's tables
        ("quad-p3-cgl", [3], 2, "H1@c_2D_P3", V, 0),
    ] + NEW_CASES
    for name, geoms, n, fec, ordering, bad in cases:
        if only is not None and name not in only:
            continue
        # the -o0 / -o1 pair: the same mesh in both Orderings
        rng = random.Random(name.replace("-o0", "").replace("-o1", ""))
        m = rotated(geoms, n, rng, name == "tri-straight")
        if fec is None:
            # straight: vertices moved a little, one element turned inside out
            for i in range(m.GetNV()):
                v = m.GetVertexArray(i)
                for c in range(m.Dimension()):
                    v[c] = v[c] + rng.uniform(-0.05, 0.05)
        else:
            # "H1Pos_3D_P2>L2_T2_3D_P2": made in the first, copied into the second
            fec, l2 = fec.split(">") if ">" in fec else (fec, None)
            set_nodes(m, fec, ordering)
            m.Transform(Warp(m.Dimension()))
            if bad:
                perturb(m, rng, bad)
            if l2:
                copy_to_l2(m, l2, ordering, rng)
        path = os.path.join(out, name + ".mesh")
        m.Print(path)
        record(path, os.path.join(out, name + ".expected"))
        print(name, m.GetNE(), "elements")
    if only is not None:
        return
    # periodic: L2 nodes on a mesh whose vertices are identified
    src = mfem.Mesh.MakeCartesian2D(3, 3, mfem.Element.QUADRILATERAL, True, 1.0, 1.0)
    src.SetCurvature(2, True, 2, mfem.Ordering.byVDIM)
    t = [mfem.Vector([1.0, 0.0]), mfem.Vector([0.0, 1.0])]
    per = mfem.Mesh.MakePeriodic(src, src.CreatePeriodicVertexMapping(t))
    per.Transform(Warp(2))
    path = os.path.join(out, "quad-periodic-l2.mesh")
    per.Print(path)
    record(path, os.path.join(out, "quad-periodic-l2.expected"))
    print("quad-periodic-l2", per.GetNE(), "elements")


if __name__ == "__main__":
    main()
