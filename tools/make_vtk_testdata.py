#!/usr/bin/env python3
"""Make the VTK test files of tests/data/vtk and their expected verdicts.

Needs the vtk and gmsh Python packages (pip install vtk gmsh: it shares the cell
set-up of tools/gen_vtk_tables.py); `make test` only reads the
committed files.  For every Lagrange and Bezier cell type and order hovalid
reads (and the classic quadratic cells), a few cells are made from the
reference cell by a random affine map plus a seeded perturbation of the
control points; Bezier files also get rational weights (point array "W",
declared as RationalWeights) and HigherOrderDegrees.  Files are written
uncompressed, ascii and inline binary.

Expected verdicts come from VTK's own shape functions, independently of
hovalid: J by central differences of vtkCell.EvaluateLocation (which applies
the rational weights) on a dense grid of parametric points; a sample < 0 makes
the cell invalid, all samples > 0 valid; cells whose smallest sample is near 0
are re-drawn, so that every expectation is clear-cut.
Wedges also come in pairs, the same cells written as .vtu and as .msh (MSH 2.2):
VTK_WEDGE, VTK_BIQUADRATIC_QUADRATIC_WEDGE and Lagrange wedges of order 1 and 2.
Each cell is a smooth map F (random affine part, sometimes a mirror, plus a
seeded nonlinear term) interpolated at its nodes: the .vtu takes F at VTK's own
parametric coordinates of its points, the .msh takes F at Gmsh's own reference
nodes (z in [-1, 1] -> [0, 1]), so neither file goes through hovalid's
permutation tables; both must give VTK's sampled verdicts.
Writes tests/data/vtk/*.vtu, *.msh and tests/data/vtk/expected.txt (file valid invalid).
Usage: python3 tools/make_vtk_testdata.py
"""
import math
import os
import random
import sys
import vtk

from gen_vtk_tables import ref_coords  # the same cell set-up as the permutation tables

OUT = "tests/data/vtk"
rnd = random.Random(20261213)

KINDS = [  # name, vtk type, class, dim, orders
    ("lagrange-tri", vtk.VTK_LAGRANGE_TRIANGLE, vtk.vtkLagrangeTriangle, 2, [2, 3, 4]),
    ("lagrange-quad", vtk.VTK_LAGRANGE_QUADRILATERAL, vtk.vtkLagrangeQuadrilateral, 2, [2, 3]),
    ("lagrange-tet", vtk.VTK_LAGRANGE_TETRAHEDRON, vtk.vtkLagrangeTetra, 3, [2, 3]),
    ("lagrange-hex", vtk.VTK_LAGRANGE_HEXAHEDRON, vtk.vtkLagrangeHexahedron, 3, [2]),
    ("lagrange-wedge", vtk.VTK_LAGRANGE_WEDGE, vtk.vtkLagrangeWedge, 3, [2]),
    ("bezier-tri", vtk.VTK_BEZIER_TRIANGLE, vtk.vtkBezierTriangle, 2, [2, 3]),
    ("bezier-quad", vtk.VTK_BEZIER_QUADRILATERAL, vtk.vtkBezierQuadrilateral, 2, [2, 3]),
    ("bezier-tet", vtk.VTK_BEZIER_TETRAHEDRON, vtk.vtkBezierTetra, 3, [2]),
    ("bezier-hex", vtk.VTK_BEZIER_HEXAHEDRON, vtk.vtkBezierHexahedron, 3, [2]),
    ("bezier-wedge", vtk.VTK_BEZIER_WEDGE, vtk.vtkBezierWedge, 3, [2]),
]
NPTS = {  # points of a cell of each order
    vtk.VTK_LAGRANGE_TRIANGLE: lambda p: (p + 1) * (p + 2) // 2, vtk.VTK_BEZIER_TRIANGLE: lambda p: (p + 1) * (p + 2) // 2,
    vtk.VTK_LAGRANGE_QUADRILATERAL: lambda p: (p + 1) ** 2, vtk.VTK_BEZIER_QUADRILATERAL: lambda p: (p + 1) ** 2,
    vtk.VTK_LAGRANGE_TETRAHEDRON: lambda p: (p + 1) * (p + 2) * (p + 3) // 6,
    vtk.VTK_BEZIER_TETRAHEDRON: lambda p: (p + 1) * (p + 2) * (p + 3) // 6,
    vtk.VTK_LAGRANGE_HEXAHEDRON: lambda p: (p + 1) ** 3, vtk.VTK_BEZIER_HEXAHEDRON: lambda p: (p + 1) ** 3,
    vtk.VTK_LAGRANGE_WEDGE: lambda p: (p + 1) ** 2 * (p + 2) // 2, vtk.VTK_BEZIER_WEDGE: lambda p: (p + 1) ** 2 * (p + 2) // 2,
}

# cells whose first two parametric coordinates lie in the unit triangle
TRI_BASED = (vtk.VTK_LAGRANGE_TRIANGLE, vtk.VTK_BEZIER_TRIANGLE, vtk.VTK_LAGRANGE_WEDGE, vtk.VTK_BEZIER_WEDGE,
             vtk.VTK_WEDGE, vtk.VTK_BIQUADRATIC_QUADRATIC_WEDGE, vtk.VTK_QUADRATIC_WEDGE)


def samples(vt, dim, m=7):
    out = []
    for i in range(m + 1):
        for j in range(m + 1):
            for k in (range(m + 1) if dim == 3 else [0]):
                x = (i / m, j / m, k / m if dim == 3 else 0)
                if vt in TRI_BASED:
                    if x[0] + x[1] > 1: continue
                if vt in (vtk.VTK_LAGRANGE_TETRAHEDRON, vtk.VTK_BEZIER_TETRAHEDRON):
                    if x[0] + x[1] + x[2] > 1: continue
                out.append(x)
    return out


def cell_minJ(ug, cid, vt, dim):
    cell = ug.GetCell(cid)
    h = 1e-6
    w = [0.0] * cell.GetNumberOfPoints()
    best = 1e300
    big = 0
    for x in samples(vt, dim):
        # keep x +- h inside the reference cell
        x = [min(max(v, 2 * h), 1 - 2 * h) for v in x]
        if vt in TRI_BASED and x[0] + x[1] > 1 - 4 * h:
            s = (1 - 4 * h) / (x[0] + x[1]); x[0] *= s; x[1] *= s
        if vt in (vtk.VTK_LAGRANGE_TETRAHEDRON, vtk.VTK_BEZIER_TETRAHEDRON) and sum(x) > 1 - 4 * h:
            s = (1 - 4 * h) / sum(x); x = [v * s for v in x]
        G = []
        for d in range(dim):
            a = list(x); b = list(x)
            a[d] += h; b[d] -= h
            pa = [0.0] * 3; pb = [0.0] * 3
            cell.EvaluateLocation(vtk.reference(0), a, pa, w)
            cell.EvaluateLocation(vtk.reference(0), b, pb, w)
            G.append([(pa[c] - pb[c]) / (2 * h) for c in range(3)])
        if dim == 2:
            J = G[0][0] * G[1][1] - G[0][1] * G[1][0]
        else:
            (a0, a1, a2), (b0, b1, b2), (c0, c1, c2) = G
            J = a0 * (b1 * c2 - b2 * c1) - a1 * (b0 * c2 - b2 * c0) + a2 * (b0 * c1 - b1 * c0)
        best = min(best, J)
        big = max(big, abs(J))
    return best, big


def make(kind, vt, cls, dim, order, ncell, binary, rational):
    n = NPTS[vt](order)
    ref = ref_coords(cls, n)
    for attempt in range(200):
        pts = vtk.vtkPoints()
        pts.SetDataTypeToDouble()
        ug = vtk.vtkUnstructuredGrid()
        weights = vtk.vtkDoubleArray(); weights.SetName("W")
        hod = vtk.vtkIntArray(); hod.SetName("HigherOrderDegrees"); hod.SetNumberOfComponents(3)
        for c in range(ncell):
            A = [[(1.0 if i == j else 0.0) + 0.3 * (2 * rnd.random() - 1) for j in range(3)] for i in range(3)]
            off = [3.0 * c, 0.5 * c, 0.0]
            eps = [0.0, 0.05, 0.15, 0.3][c % 4]
            ids = vtk.vtkIdList()
            for k in range(n):
                p = ref[k]
                x = [off[i] + sum(A[i][j] * p[j] for j in range(3)) + eps * (2 * rnd.random() - 1) for i in range(3)]
                if dim == 2:
                    x[2] = 0.0
                ids.InsertNextId(pts.InsertNextPoint(x))
                weights.InsertNextValue(0.6 + 0.8 * rnd.random() if rational else 1.0)
            ug.InsertNextCell(vt, ids)
            hod.InsertNextTuple3(order, order, order if dim == 3 else 1)
        ug.SetPoints(pts)
        if rational:
            ug.GetPointData().SetRationalWeights(weights)
        if kind.startswith("bezier"):
            ug.GetCellData().SetHigherOrderDegrees(hod)
        verdicts = []
        clear = True
        for c in range(ncell):
            mj, big = cell_minJ(ug, c, vt, dim)
            if abs(mj) < 1e-3 * big:
                clear = False
                break
            verdicts.append(mj > 0)
        if clear:
            break
    name = "%s-p%d-%s%s.vtu" % (kind, order, "bin" if binary else "ascii", "-rational" if rational else "")
    wr = vtk.vtkXMLUnstructuredGridWriter()
    wr.SetFileName(os.path.join(OUT, name))
    wr.SetInputData(ug)
    wr.SetCompressorTypeToNone()
    if binary:
        wr.SetDataModeToBinary()
    else:
        wr.SetDataModeToAscii()
    wr.Write()
    return name, sum(verdicts), len(verdicts) - sum(verdicts)


# wedge pairs: (name, vtk type, vtk class, points, gmsh type)
WEDGE_PAIRS = [
    ("wedge6", vtk.VTK_WEDGE, vtk.vtkWedge, 6, 6),
    ("wedge18", vtk.VTK_BIQUADRATIC_QUADRATIC_WEDGE, vtk.vtkBiQuadraticQuadraticWedge, 18, 13),
    ("lagrange-wedge-p1", vtk.VTK_LAGRANGE_WEDGE, vtk.vtkLagrangeWedge, 6, 6),
    ("lagrange-wedge-p2", vtk.VTK_LAGRANGE_WEDGE, vtk.vtkLagrangeWedge, 18, 13),
]


def gmsh_ref(gt):
    """Gmsh's reference nodes of element type gt, with z mapped to [0, 1]"""
    import gmsh
    gmsh.initialize()
    gmsh.option.setNumber("General.Verbosity", 0)
    name, dim, order, nn, ref, npri = gmsh.model.mesh.getElementProperties(gt)
    gmsh.finalize()
    return [(ref[3 * i], ref[3 * i + 1], (ref[3 * i + 2] + 1) / 2) for i in range(nn)]


def make_pair(name, vt, cls, n, gt, ncell):
    vref, gref = ref_coords(cls, n), gmsh_ref(gt)
    assert sorted((round(a, 9), round(b, 9), round(c, 9)) for a, b, c in vref) == \
        sorted((round(a, 9), round(b, 9), round(c, 9)) for a, b, c in gref), name  # the same node set
    for attempt in range(200):
        maps = []
        for c in range(ncell):
            A = [[(1.0 if i == j else 0.0) + 0.3 * (2 * rnd.random() - 1) for j in range(3)] for i in range(3)]
            if c % 3 == 2:  # a mirror image: J < 0 everywhere
                A[0] = [-v for v in A[0]]
            eps = [0.0, 0.1, 0.25, 0.45][c % 4]
            ph = [rnd.random() * 6 for _ in range(9)]
            maps.append((A, [3.0 * c, 0.5 * c, 0.0], eps, ph))

        def F(m, p):
            A, off, eps, ph = m
            r, s, t = p
            return [off[i] + sum(A[i][j] * p[j] for j in range(3)) +
                    eps * math.sin(2.1 * r + 1.3 * s + 1.7 * t + ph[3 * i]) * math.cos(1.1 * r - 2.3 * t + ph[3 * i + 1])
                    for i in range(3)]
        pts = vtk.vtkPoints()
        pts.SetDataTypeToDouble()
        ug = vtk.vtkUnstructuredGrid()
        for m in maps:
            ids = vtk.vtkIdList()
            for p in vref:
                ids.InsertNextId(pts.InsertNextPoint(F(m, p)))
            ug.InsertNextCell(vt, ids)
        ug.SetPoints(pts)
        verdicts, clear = [], True
        for c in range(ncell):
            mj, big = cell_minJ(ug, c, vt, 3)
            if abs(mj) < 1e-3 * big:
                clear = False
                break
            verdicts.append(mj > 0)
        if clear:
            break
    wr = vtk.vtkXMLUnstructuredGridWriter()
    wr.SetFileName(os.path.join(OUT, "pair-%s.vtu" % name))
    wr.SetInputData(ug)
    wr.SetCompressorTypeToNone()
    wr.SetDataModeToAscii()
    wr.Write()
    with open(os.path.join(OUT, "pair-%s.msh" % name), "w") as f:
        f.write("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n%d\n" % (ncell * n))
        for c, m in enumerate(maps):
            for k, p in enumerate(gref):
                f.write("%d %.17g %.17g %.17g\n" % ((c * n + k + 1,) + tuple(F(m, p))))
        f.write("$EndNodes\n$Elements\n%d\n" % ncell)
        for c in range(ncell):
            f.write("%d %d 2 1 1 %s\n" % (c + 1, gt, " ".join(str(c * n + k + 1) for k in range(n))))
        f.write("$EndElements\n")
    v, iv = sum(verdicts), len(verdicts) - sum(verdicts)
    return ["pair-%s.vtu %d %d" % (name, v, iv), "pair-%s.msh %d %d" % (name, v, iv)]


def make_set(kinds, seed, expected, script):
    """the files of kinds (name, vtk type, class, dim, orders), ASCII and
    binary (Bezier ones rational in binary), on a grid of 3p + 1 points per
    direction, with a seed of their own (the other files stay as they are);
    their counts in OUT/expected"""
    global rnd, samples
    rnd = random.Random(seed)
    base = samples
    lines = []
    try:
        for kind, vt, cls, dim, orders in kinds:
            for order in orders:
                samples = lambda t, d, m=3 * order: base(t, d, m)
                for binary in (0, 1):
                    rational = kind.startswith("bezier") and binary == 1
                    lines.append("%s %d %d" % make(kind, vt, cls, dim, order, 8, binary, rational))
                    print(lines[-1], file=sys.stderr)
    finally:
        samples = base
    with open(os.path.join(OUT, expected), "w") as f:
        f.write("# file valid invalid -- by tools/%s (VTK's EvaluateLocation, sampled J)\n" % script)
        f.write("\n".join(lines) + "\n")


def main():
    os.makedirs(OUT, exist_ok=True)
    lines = []
    for kind, vt, cls, dim, orders in KINDS:
        for order in orders:
            for binary in (0, 1):
                rational = kind.startswith("bezier") and binary == 1
                lines.append("%s %d %d" % make(kind, vt, cls, dim, order, 8, binary, rational))
    for name, vt, cls, n, gt in WEDGE_PAIRS:
        lines.extend(make_pair(name, vt, cls, n, gt, 9))
    # the legacy .vtk files of ../shared/data/real, by the same method
    import glob
    real = []
    # and the wedges of ../shared/corpus (paths from ../shared/data/real): MFEM's
    # legacy writer, MFEM's VTU writer and libMesh's PRISM18 through VTK's Exodus reader
    corpus = ["../shared/corpus/mfem/fichera-mixed-p2.vtk", "../shared/corpus/_derived/mfem_fichera-mixed-p2.vtu",
              "../shared/corpus/_derived/read_exodus_PRISM18.vtu"]
    for path in sorted(glob.glob("../shared/data/real/*.vtk")) + [c for c in corpus if os.path.exists(c)]:
        rd = vtk.vtkUnstructuredGridReader() if path.endswith(".vtk") else vtk.vtkXMLUnstructuredGridReader()
        rd.SetFileName(path)
        rd.Update()
        ug = rd.GetOutput()
        dim = 3 if any(ug.GetCellType(c) in (10, 24, 12, 29, 13, 32, 71, 72, 73) for c in range(ug.GetNumberOfCells())) else 2
        v = iv = 0
        for c in range(ug.GetNumberOfCells()):
            vt = ug.GetCellType(c)
            mj, big = cell_minJ(ug, c, {22: vtk.VTK_LAGRANGE_TRIANGLE, 24: vtk.VTK_LAGRANGE_TETRAHEDRON}.get(vt, vt), dim)
            assert abs(mj) > 1e-3 * big, path
            v += mj > 0
            iv += mj <= 0
        real.append("%s %d %d" % (os.path.basename(path) if "/data/real/" in path else "../.." + path[len("../shared"):], v, iv))
    with open(os.path.join(OUT, "real_expected.txt"), "w") as f:
        f.write("# ../shared/data/real legacy VTK: file valid invalid -- by tools/make_vtk_testdata.py\n")
        f.write("\n".join(real) + "\n")
    print("\n".join(real))
    with open(os.path.join(OUT, "expected.txt"), "w") as f:
        f.write("# file valid invalid -- by tools/make_vtk_testdata.py (VTK's EvaluateLocation, sampled J)\n")
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
