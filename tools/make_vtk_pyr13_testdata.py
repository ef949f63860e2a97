#!/usr/bin/env python3
"""Make tests/data/vtk/pyr13-vtk.vtu (and .vtk): curved VTK_QUADRATIC_PYRAMID
cells, valid and invalid, with their verdicts from VTK itself; --check HOVALID
compares hovalid's verdicts and witnesses with VTK's J.

Needs the vtk Python package.  VTK's 13-node pyramid is its own element (not
Gmsh's 13-node pyramid: docs/method.md, "Pyramids"), so the expectation must
come from VTK's shape functions, not from a Gmsh-type evaluation: the map is
VTK's x(r, s, t) = sum_k N_k X_k (vtkQuadraticPyramid.InterpolationFunctions,
what EvaluateLocation and ParaView use), J its determinant by central
differences of those functions (exact up to rounding: degree 2 in each
variable), in VTK's parametric coordinates (r, s, t), which are the collapsed
cube's (u, v, w) (the apex is listed at (0, 0, 1)).  Not VTK's
InterpolationDerivs: in VTK 9.7 they are not the derivatives of its
InterpolationFunctions (printed when the files are made).  det d x / d(r, s, t) = (1 - t)^2 J_ref, so J_ref = det / (1 - t)^2
is sampled on a 21^3 grid, t <= 0.99.  Cells whose sampled minimum is near 0
(|min| < 5% of the largest |J|) are drawn again, so that every verdict is
clear-cut: valid when every sample is > 0, invalid when one is < 0.

Each cell: the nodes of the reference pyramid (corner pyramid, base [0,1]^2,
apex (0,0,1)) through a random affine map (sometimes a mirror, which makes the
cell reversed), plus a seeded perturbation of every node (small for the valid
ones, large for the tangled ones).

--check HOVALID: runs HOVALID --elements on the file; every cell must get
VTK's verdict, and at every witness (u, v, w) of an invalid cell VTK's J_ref
must be <= 0 (to 1e-9 of the cell's J scale; at w = 1, the apex direction,
J_ref is taken at w = 1 - 1e-7).  Also the same with --exact=always and -j 2.
The same nodes are also written as Gmsh 13-node pyramids (type 19, Bedrosian's
element: pyr13-vtk-as-gmsh19.msh, verdicts from Bedrosian's functions), and
some cells are drawn so that the two elements disagree: a reader that took
one element for the other fails on them.
Usage: python3 tools/make_vtk_pyr13_testdata.py [--check build/hovalid]
"""
import os
import random
import subprocess
import sys
import tempfile
import vtk

OUT = "tests/data/vtk"
NAME = "pyr13-vtk"
rnd = random.Random(20261216)


def ref_nodes():
    c = vtk.vtkQuadraticPyramid()
    pc = c.GetParametricCoords()
    return [(pc[3 * k] * (1 - pc[3 * k + 2]), pc[3 * k + 1] * (1 - pc[3 * k + 2]), pc[3 * k + 2]) for k in range(13)]


CELL = vtk.vtkQuadraticPyramid()


def shape(p):
    w = [0.0] * 13
    CELL.InterpolationFunctions(p, w)
    return w


def gmsh19(p):
    """Gmsh's 13-node pyramid (type 19), which is Bedrosian's (libMesh's
    PYRAMID13 and Intrepid2's HGRAD_PYR_I2 formulas), at collapsed (u, v, w),
    in VTK's point order: the other element on the same nodes"""
    u, v, w = p
    x, y, z = (2 * u - 1) * (1 - w), (2 * v - 1) * (1 - w), w
    d = 1 - z
    return [0.25 * (-x - y - 1) * ((1 - x) * (1 - y) - z + x * y * z / d),
            0.25 * (-y + x - 1) * ((1 + x) * (1 - y) - z - x * y * z / d),
            0.25 * (x + y - 1) * ((1 + x) * (1 + y) - z + x * y * z / d),
            0.25 * (y - x - 1) * ((1 - x) * (1 + y) - z - x * y * z / d), z * (2 * z - 1),
            (1 + x - z) * (1 - x - z) * (1 - y - z) / d / 2, (1 + y - z) * (1 - y - z) * (1 + x - z) / d / 2,
            (1 + x - z) * (1 - x - z) * (1 + y - z) / d / 2, (1 + y - z) * (1 - y - z) * (1 - x - z) / d / 2,
            z * (1 - x - z) * (1 - y - z) / d, z * (1 + x - z) * (1 - y - z) / d,
            z * (1 + x - z) * (1 + y - z) / d, z * (1 - x - z) * (1 + y - z) / d]


H = 1e-3


def jref(X, r, s, t, shape=shape):
    """J_ref at VTK parametric point (r, s, t), t < 1, from VTK's functions (or
    gmsh19's): central differences, exact up to rounding for VTK's functions
    (degree 2 in each of r, s, t), to O(H^2) for gmsh19's"""
    G = [[0.0] * 3 for _ in range(3)]
    for a in range(3):
        p0, p1 = [r, s, t], [r, s, t]
        p0[a] -= H
        p1[a] += H
        w0, w1 = shape(p0), shape(p1)
        for c in range(3):
            G[c][a] = sum(X[k][c] * (w1[k] - w0[k]) for k in range(13)) / (2 * H)
    det = (G[0][0] * (G[1][1] * G[2][2] - G[1][2] * G[2][1]) - G[0][1] * (G[1][0] * G[2][2] - G[1][2] * G[2][0])
           + G[0][2] * (G[1][0] * G[2][1] - G[1][1] * G[2][0]))
    return det / (1 - t) ** 2


def derivs_gap():
    """VTK 9.7's InterpolationDerivs of this cell are not the derivatives of
    its InterpolationFunctions (the lateral edges' are, the corners' and base
    edges' are not): the largest difference at random points, for the record"""
    d, gap = [0.0] * 39, 0.0
    for _ in range(20):
        p = [rnd.random(), rnd.random(), 0.95 * rnd.random()]
        CELL.InterpolationDerivs(p, d)
        for a in range(3):
            q0, q1 = list(p), list(p)
            q0[a] -= H
            q1[a] += H
            w0, w1 = shape(q0), shape(q1)
            gap = max(gap, max(abs((w1[k] - w0[k]) / (2 * H) - d[13 * a + k]) for k in range(13)))
    return gap


GRID = [i / 20 for i in range(21)]
TGRID = [0.99 * i / 20 for i in range(21)]


def sampled_min(X, f=shape, step=1):
    lo, big = float("inf"), 0.0
    for t in TGRID[::step]:
        for s in GRID[::step]:
            for r in GRID[::step]:
                j = jref(X, r, s, t, f)
                lo = min(lo, j)
                big = max(big, abs(j))
    return lo, big


def make_cell(want_valid):
    ref = ref_nodes()
    while True:
        A = [[rnd.uniform(-0.3, 0.3) + (i == j) * rnd.uniform(0.8, 1.5) for j in range(3)] for i in range(3)]
        if rnd.random() < 0.3:
            A[0] = [-a for a in A[0]]  # a mirror: reversed when the rest stays small
        b = [rnd.uniform(-2, 2) for _ in range(3)]
        eps = rnd.uniform(0.02, 0.12) if want_valid or rnd.random() < 0.3 else rnd.uniform(0.3, 0.6)
        X = []
        for p in ref:
            x = [sum(A[i][j] * p[j] for j in range(3)) + b[i] for i in range(3)]
            X.append([c + eps * rnd.uniform(-1, 1) for c in x])
        lo, big = sampled_min(X)
        if abs(lo) < 0.05 * big:
            continue
        if (lo > 0) == want_valid:
            return X, lo, big


def write(cells, path, legacy):
    pts = vtk.vtkPoints()
    pts.SetDataTypeToDouble()
    grid = vtk.vtkUnstructuredGrid()
    for X in cells:
        ids = vtk.vtkIdList()
        for x in X:
            ids.InsertNextId(pts.InsertNextPoint(x))
        grid.InsertNextCell(vtk.VTK_QUADRATIC_PYRAMID, ids)
    grid.SetPoints(pts)
    w = vtk.vtkUnstructuredGridWriter() if legacy else vtk.vtkXMLUnstructuredGridWriter()
    w.SetFileName(path)
    w.SetInputData(grid)
    if legacy:
        w.SetFileTypeToASCII()
    else:
        w.SetDataModeToAscii()
        w.SetCompressorTypeToNone()  # (no compressor attribute: read by builds without zlib too)
    w.Write()


def write_msh(cells, path):
    """the same nodes as Gmsh 13-node pyramids (MSH 2.2), Gmsh's node order
    from the positions (not from hovalid's tables)"""
    ref = ref_nodes()
    # Gmsh 19's nodes: corners, then the edges 01 03 04 12 14 23 24 34 (its
    # reference pyramid, base [-1,1]^2: the same points as VTK's)
    corner = [0, 1, 2, 3, 4]
    edges = [(0, 1), (0, 3), (0, 4), (1, 2), (1, 4), (2, 3), (2, 4), (3, 4)]
    gm = corner + [next(k for k in range(5, 13) if all(abs(ref[k][c] - (ref[a][c] + ref[b][c]) / 2) < 1e-12
                                                        for c in range(3))) for a, b in edges]
    with open(path, "w") as f:
        f.write("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n%d\n" % (13 * len(cells)))
        for i, X in enumerate(cells):
            for k in range(13):
                f.write("%d %.17g %.17g %.17g\n" % (13 * i + k + 1, X[k][0], X[k][1], X[k][2]))
        f.write("$EndNodes\n$Elements\n%d\n" % len(cells))
        for i in range(len(cells)):
            f.write("%d 19 2 0 1 %s\n" % (i + 1, " ".join(str(13 * i + k + 1) for k in gm)))
        f.write("$EndElements\n")


def read_cells(path):
    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    g = r.GetOutput()
    out = []
    for c in range(g.GetNumberOfCells()):
        cell = g.GetCell(c)
        assert cell.GetCellType() == vtk.VTK_QUADRATIC_PYRAMID
        out.append([list(g.GetPoint(cell.GetPointId(k))) for k in range(13)])
    return out


def check(hv):
    path = os.path.join(OUT, NAME + ".vtu")
    cells = read_cells(path)
    want = []
    for X in cells:
        lo, big = sampled_min(X)
        want.append(("valid" if lo > 0 else "invalid", big))
    bad = 0
    rows0 = None
    for extra in ([], ["--exact=always"], ["-j", "2"]):
        with tempfile.TemporaryDirectory() as d:
            csv = os.path.join(d, "e.csv")
            subprocess.run([hv, "--elements=" + csv] + extra + [path], stdout=subprocess.DEVNULL, check=False)
            rows = [l.rstrip("\n").split(",") for l in open(csv)][1:]
        assert len(rows) == len(cells), (len(rows), len(cells))
        if rows0 is None:
            rows0 = rows
        elif [r[2] + r[6] for r in rows] != [r[2] + r[6] for r in rows0]:
            print("verdicts differ with", extra)
            bad += 1
        for i, r in enumerate(rows):
            if r[1] != "pyr13vtk" or r[2] != want[i][0]:
                print("cell %d: hovalid %s %s, VTK %s" % (i + 1, r[1], r[2], want[i][0]))
                bad += 1
            if r[2] == "invalid":
                u, v, w = (float(x) for x in r[5].split(":")[0].split())
                j = jref(cells[i], u, v, min(w, 1 - 1e-7))
                if j > 1e-9 * want[i][1]:
                    print("cell %d: VTK's J at hovalid's witness (%g, %g, %g) is %g > 0" % (i + 1, u, v, w, j))
                    bad += 1
    # the same nodes as Gmsh's 13-node pyramid: Bedrosian's verdicts
    with tempfile.TemporaryDirectory() as d:
        csv = os.path.join(d, "e.csv")
        subprocess.run([hv, "--elements=" + csv, os.path.join(OUT, NAME + "-as-gmsh19.msh")],
                       stdout=subprocess.DEVNULL, check=False)
        rows = [l.rstrip("\n").split(",") for l in open(csv)][1:]
    ndiff = 0
    for i, (r, X) in enumerate(zip(rows, cells)):
        g = "valid" if sampled_min(X, gmsh19)[0] > 0 else "invalid"
        ndiff += g != want[i][0]
        if r[1] != "pyr13" or r[2] != g:
            print("cell %d as Gmsh 19: hovalid %s %s, Bedrosian's J %s" % (i + 1, r[1], r[2], g))
            bad += 1
    print("the same nodes as Gmsh's 13-node pyramid: hovalid agrees with Bedrosian's J on %d cells, "
          "%d of them with the other verdict than VTK's element" % (len(rows), ndiff))
    nv = sum(1 for w in want if w[0] == "valid")
    print("%s: %d cells (%d valid, %d invalid by VTK's J), %s" % (path, len(cells), nv, len(cells) - nv,
                                                                 "hovalid agrees, witnesses J <= 0" if not bad else
                                                                 "%d disagreements" % bad))
    return 1 if bad else 0


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "--check":
        sys.exit(check(sys.argv[2]))
    print("VTK's InterpolationDerivs differ from the derivatives of its InterpolationFunctions by up to %.3g"
          % derivs_gap())
    cells = []
    for i in range(16):
        cells.append(make_cell(i % 2 == 0)[0])
    # cells on which the two elements disagree: VTK's invalid and Gmsh's valid
    # (4), VTK's valid and Gmsh's invalid (as many as 400 draws find, at most 2)
    ref, want, tries = ref_nodes(), {False: 4, True: 2}, 0
    while any(want.values()) and tries < 2000:
        tries += 1
        eps = rnd.uniform(0.1, 0.35)
        X = [[c + eps * rnd.uniform(-1, 1) for c in p] for p in ref]
        a, ba = sampled_min(X, shape, 2)  # screened on the 11^3 grid, then decided on the full one
        if not want[a > 0] or abs(a) < 0.05 * ba or (a > 0 and tries > 400):
            continue
        b, bb = sampled_min(X, gmsh19, 2)
        if (b > 0) == (a > 0) or abs(b) < 0.05 * bb:
            continue
        a, ba = sampled_min(X)
        b, bb = sampled_min(X, gmsh19)
        if (b > 0) != (a > 0) and abs(b) > 0.05 * bb and abs(a) > 0.05 * ba and want[a > 0]:
            cells.append(X)
            want[a > 0] -= 1
    nv = sum(1 for X in cells if sampled_min(X)[0] > 0)
    ng = sum(1 for X in cells if sampled_min(X, gmsh19)[0] > 0)
    write(cells, os.path.join(OUT, NAME + ".vtu"), False)
    write(cells, os.path.join(OUT, NAME + ".vtk"), True)
    write_msh(cells, os.path.join(OUT, NAME + "-as-gmsh19.msh"))
    with open(os.path.join(OUT, "pyr13_expected.txt"), "w") as f:
        f.write("# file valid invalid -- by tools/make_vtk_pyr13_testdata.py (J sampled from VTK's functions; the\n"
                "# .msh: the same nodes as Gmsh's 13-node pyramid, J sampled from Bedrosian's functions)\n")
        for ext in (".vtu", ".vtk"):
            f.write("%s%s %d %d\n" % (NAME, ext, nv, len(cells) - nv))
        f.write("%s-as-gmsh19.msh %d %d\n" % (NAME, ng, len(cells) - ng))
    print("%d cells, VTK's element: %d valid; Gmsh's on the same nodes: %d valid" % (len(cells), nv, ng))


if __name__ == "__main__":
    main()
