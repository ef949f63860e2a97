#!/usr/bin/env python3
"""Check hovalid's .vtu of MFEM NURBS meshes against MFEM and VTK themselves.

    python3 -m venv /tmp/mfemvenv && /tmp/mfemvenv/bin/pip install mfem==4.10.0.1 vtk
    /tmp/mfemvenv/bin/python tools/check_nurbs_output.py [--hovalid build/hovalid] MESH...

For each MFEM NURBS mesh: hovalid --output=o.vtu and --fix-reversed=f.vtu with
--elements=o.csv; VTK (vtkXMLUnstructuredGridReader, its Bezier cells with
HigherOrderDegrees and RationalWeights) evaluates every cell at its corners and
at random parametric points, MFEM (mfem.ser.Mesh, the element transformation
of the same knot span) at the same reference points under the one symmetry of
the reference square / cube that maps the corners onto each other.  Checked:
positions agree (relative to the mesh size), cell k is the CSV's row k, VTK's
own Jacobian (finite differences of EvaluateLocation) is positive at the
sampled points of valid spans and negative for reversed ones, and in the
--fix-reversed file every valid or reversed span is positive.  Nothing here uses hovalid's
evaluation.  Prints one line per mesh; exit 1 on a mismatch."""
import argparse, itertools, os, random, subprocess, sys, tempfile

import mfem.ser as mfem
import vtk


def symmetries(dim):
    """maps of the reference box: permutation of the axes, then flips"""
    for perm in itertools.permutations(range(dim)):
        for flip in itertools.product((0, 1), repeat=dim):
            yield lambda p, perm=perm, flip=flip: [1 - p[perm[d]] if flip[d] else p[perm[d]] for d in range(dim)]


def mfem_point(mesh, e, ref):
    T = mesh.GetElementTransformation(e)
    ip = mfem.IntegrationPoint()
    if len(ref) == 2: ip.Set2(ref[0], ref[1])
    else: ip.Set3(ref[0], ref[1], ref[2])
    x = T.Transform(ip)
    return [float(v) for v in x] + [0.0] * (3 - len(x))


def vtk_point(cell, ref):
    p = list(ref) + [0.0] * (3 - len(ref))
    x = [0.0, 0.0, 0.0]
    w = [0.0] * cell.GetNumberOfPoints()
    cell.EvaluateLocation(vtk.reference(0), p, x, w)
    return x


def vtk_jac(cell, ref, dim, h=1e-6):
    """sign-carrying det of VTK's map by central differences"""
    cols = []
    for d in range(dim):
        a, b = list(ref), list(ref)
        a[d] -= h; b[d] += h
        xa, xb = vtk_point(cell, a), vtk_point(cell, b)
        cols.append([(xb[i] - xa[i]) / (2 * h) for i in range(dim)])
    if dim == 2:
        return cols[0][0] * cols[1][1] - cols[0][1] * cols[1][0]
    (a, b, c), (d, e, f), (g, hh, i) = cols
    return a * (e * i - f * hh) - b * (d * i - f * g) + c * (d * hh - e * g)


def read_vtu(path):
    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


def dist(a, b):
    return max(abs(a[i] - b[i]) for i in range(3))


def check(hv, path, rng):
    mesh = mfem.Mesh(path, 1, 1)
    dim = mesh.Dimension()
    with tempfile.TemporaryDirectory() as T:
        o, fx, csv = os.path.join(T, "o.vtu"), os.path.join(T, "f.vtu"), os.path.join(T, "o.csv")
        p = subprocess.run([hv, "--list=0", "--output=" + o, "--fix-reversed=" + fx, "--elements=" + csv, path],
                           capture_output=True, text=True)
        if p.returncode > 2:
            return "FAIL %s: hovalid exit %d: %s" % (path, p.returncode, p.stderr.strip())
        rows = [l.rstrip("\n").split(",") for l in open(csv)][1:]
        g, gf = read_vtu(o), read_vtu(fx)
    n = g.GetNumberOfCells()
    if n != mesh.GetNE() or n != len(rows) or gf.GetNumberOfCells() != n:
        return "FAIL %s: %d cells, MFEM %d elements, %d CSV rows" % (path, n, mesh.GetNE(), len(rows))
    lo = [min(mesh.GetVertexArray(i)[d] for i in range(mesh.GetNV())) for d in range(mesh.SpaceDimension())]
    hi = [max(mesh.GetVertexArray(i)[d] for i in range(mesh.GetNV())) for d in range(mesh.SpaceDimension())]
    size = max(h - l for h, l in zip(hi, lo))
    ids = g.GetCellData().GetArray("hovalid_id")
    corners = [list(c) for c in itertools.product((0.0, 1.0), repeat=dim)]
    worst, bad, nsym = 0.0, [], 0
    for c in range(n):
        if int(ids.GetValue(c)) != c + 1:
            bad.append("cell %d: hovalid_id %d" % (c, ids.GetValue(c)))
        for grid, fixed in ((g, 0), (gf, 1)):
            cell = grid.GetCell(c)
            mc = [mfem_point(mesh, c, r) for r in corners]
            sym = None
            for s in symmetries(dim):
                if all(dist(vtk_point(cell, s(r)), m) <= 1e-9 * size for r, m in zip(corners, mc)):
                    sym = s
                    break
            if sym is None:
                bad.append("cell %d%s: no symmetry maps VTK's corners on MFEM's" % (c, " (fixed)" if fixed else ""))
                continue
            nsym += sym(corners[1]) != corners[1]
            for k in range(6):
                r = [rng.uniform(0.05, 0.95) for _ in range(dim)]
                worst = max(worst, dist(vtk_point(cell, sym(r)), mfem_point(mesh, c, r)) / size)
                j = vtk_jac(cell, r, dim)
                # valid spans positive, reversed ones negative (positive once
                # fixed); tangled spans change sign: nothing to check
                rev = rows[c][6] == "reversed"
                want = 1 if rows[c][2] == "valid" or (fixed and rev) else -1 if rev else 0
                if want and j * want <= 0:
                    bad.append("cell %d%s: VTK's J %.3g at %s, CSV %s %s" % (c, " (fixed)" if fixed else "", j, r,
                                                                           rows[c][2], rows[c][6]))
    if worst > 1e-12:
        bad.append("positions differ by %.3g of the mesh size" % worst)
    if bad:
        return "FAIL %s: %s" % (path, "; ".join(bad[:5]))
    return "ok %s: %d spans, positions agree to %.2g of the mesh size, VTK's J signs match" % (path, n, worst)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--hovalid", default="build/hovalid")
    ap.add_argument("meshes", nargs="+")
    a = ap.parse_args()
    rng = random.Random(1)
    fails = 0
    for m in a.meshes:
        line = check(a.hovalid, m, rng)
        print(line)
        fails += line.startswith("FAIL")
    return 1 if fails else 0


sys.exit(main())
