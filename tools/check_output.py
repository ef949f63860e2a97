#!/usr/bin/env python3
"""Open hovalid's annotated outputs with the real VTK and Gmsh and compare
what they see with the CSV of the same run (needs the vtk and gmsh Python
packages; not part of make test, which uses tests/output_check.py).

Usage: check_output.py [--hovalid build/hovalid] MESH...
For each mesh: hovalid --output=OUT.vtu, OUT.msh (ASCII) and OUT.msh --binary
with --elements=RUN.csv; then VTK's vtkXMLUnstructuredGridReader reads the
.vtu (point and cell counts, the six CellData arrays against the CSV, and
VTK's own volume of every valid 3D cell positive: a check of the node order) and Gmsh reads the .msh files
(element count, the six views' values against the CSV)."""
import argparse, math, os, subprocess, sys, tempfile

VERDICTS = ["valid", "invalid", "undecided", "skipped"]
STATUSES = ["ok", "tangled", "reversed", "collapsed", "budget", "inexact", "nonfinite", "badweight",
            "unsupported", "degenerate", "depth"]
NAMES = ["hovalid_verdict", "hovalid_status", "hovalid_jmin_lower", "hovalid_jmin_upper",
         "hovalid_jmin_ratio", "hovalid_id"]


def compare(label, per_id, rows):
    """per_id: id -> dict name -> value; rows: CSV rows. Returns the number of mismatches."""
    bad = 0
    seen = set()
    for r in rows:
        d = per_id.get(int(r[0]))
        if d is None:
            print("  %s: element %s missing" % (label, r[0])); bad += 1; continue
        seen.add(int(r[0]))
        ok = (VERDICTS[int(d["hovalid_verdict"])] == r[2] and STATUSES[int(d["hovalid_status"])] == r[6]
              and d["hovalid_jmin_lower"] == float(r[3]) and d["hovalid_jmin_upper"] == float(r[4]))
        lo, hi, q = float(r[3]), float(r[4]), d["hovalid_jmin_ratio"]
        if lo > 0:
            ok = ok and 0 < q <= lo / hi * (1 + 1e-15)
        if not ok:
            bad += 1
            if bad < 5:
                print("  %s: element %s: %s vs CSV %s" % (label, r[0], d, r))
    for i, d in per_id.items():
        if i not in seen and int(d["hovalid_verdict"]) != 3:
            print("  %s: element %d not in the CSV but not skipped" % (label, i)); bad += 1
    return bad


def check_vtu(path, rows):
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    g = r.GetOutput()
    cd = g.GetCellData()
    arrs = {n: vtk_to_numpy(cd.GetArray(n)) for n in NAMES}
    per_id = {}
    for c in range(g.GetNumberOfCells()):
        per_id[int(arrs["hovalid_id"][c])] = {n: float(arrs[n][c]) for n in NAMES}
    types = {}
    for c in range(g.GetNumberOfCells()):
        cell = g.GetCell(c)
        types[cell.GetCellType()] = types.get(cell.GetCellType(), 0) + 1
    bad = compare("vtk " + os.path.basename(path), per_id, rows)
    # VTK's own geometry, independently of hovalid's tables: every valid 3D cell
    # has a positive volume (VTK integrates its own shape functions), which a
    # wrong node order would rarely give
    cs = vtk.vtkCellSizeFilter()
    cs.SetInputData(g)
    cs.SetComputeVertexCount(False); cs.SetComputeLength(False); cs.SetComputeArea(False)
    cs.Update()
    vol = vtk_to_numpy(cs.GetOutput().GetCellData().GetArray("Volume"))
    nvol = nneg = 0
    for c in range(g.GetNumberOfCells()):
        if int(arrs["hovalid_verdict"][c]) == 0 and g.GetCell(c).GetCellDimension() == 3:
            nvol += 1
            nneg += not vol[c] > 0
    bad += nneg
    print("  VTK %s: %d points, %d cells (types %s), %d mismatches; %d valid 3D cells, %d without a positive VTK volume" % (
        vtk.vtkVersion.GetVTKVersion(), g.GetNumberOfPoints(), g.GetNumberOfCells(),
        dict(sorted(types.items())), bad - nneg, nvol, nneg))
    return bad


def check_msh(path, rows):
    import gmsh
    gmsh.initialize(["-noenv"], readConfigFiles=False)
    gmsh.option.setNumber("General.Terminal", 0)
    try:
        gmsh.open(path)
        etypes, etags, _ = gmsh.model.mesh.getElements()
        nel = sum(len(t) for t in etags)
        per_id = {}
        tag_of = {}
        views = {}
        for v in gmsh.view.getTags():
            name = gmsh.option.getString("View[%d].Name" % gmsh.view.getIndex(v))
            kind, tags, data, _, _ = gmsh.view.getModelData(v, 0)
            views[name] = dict(zip((int(t) for t in tags), (d[0] for d in data)))
        missing = [n for n in NAMES if n not in views]
        if missing:
            print("  Gmsh %s: views missing: %s" % (path, missing)); return 1
        for t, idv in views["hovalid_id"].items():
            per_id[int(idv)] = {n: views[n][t] for n in NAMES}
        bad = compare("gmsh " + os.path.basename(path), per_id, rows)
        print("  Gmsh %s: %d elements (types %s), %d views, %d mismatches" % (
            gmsh.__version__, nel, dict(zip(etypes, (len(t) for t in etags))), len(views), bad))
        return bad
    finally:
        gmsh.finalize()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--hovalid", default="build/hovalid")
    ap.add_argument("meshes", nargs="+")
    a = ap.parse_args()
    bad = 0
    with tempfile.TemporaryDirectory() as d:
        for m in a.meshes:
            print(m)
            csv = os.path.join(d, "run.csv")
            outs = [os.path.join(d, "out.vtu"), os.path.join(d, "out.msh"), os.path.join(d, "outb.msh")]
            for o in outs:
                cmd = [a.hovalid, "--list=0", "--elements=" + csv, "--output=" + o] + (["--binary"] if "outb" in o else []) + [m]
                rc = subprocess.run(cmd, stdout=subprocess.DEVNULL).returncode
                if rc == 3:
                    print("  hovalid failed on", m); bad += 1; break
            else:
                rows = [l.rstrip("\n").split(",") for l in open(csv)][1:]
                bad += check_vtu(outs[0], rows)
                bad += check_msh(outs[1], rows)
                bad += check_msh(outs[2], rows)
    print("check_output: %s" % ("all agree" if not bad else "%d mismatches" % bad))
    return 1 if bad else 0


sys.exit(main())
