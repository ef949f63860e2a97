#!/usr/bin/env python3
"""Which MFEM curved meshes hovalid reads and certifies: for every geometry x
every collection MFEM writes for mesh nodes x order 1..4, a small curved mesh
made by MFEM (a Cartesian grid of that element type with randomly rotated
elements, the nodes in that collection, warped by a smooth map; a second one
with some nodes moved far, "-bad"), printed by MFEM to a temporary directory
and given to hovalid (--elements=CSV).  Each case is one of
  ok V/I        read and certified: V valid, I invalid elements, every verdict
                equal to MFEM's own det J sampled on the lattice of order
                2p + 2 (clear-cut elements only; MFEM's min det J < 0 and
                hovalid valid, or > 0 and invalid, is WRONG)
  skip NAME     read, elements skipped (the type hovalid names)
  refused MSG   exit status 3 (the message)
  WRONG ...     a verdict against MFEM's
Needs PyMFEM (/tmp/mfemvenv/bin/python); writes nothing into the repository.
usage: tools/mfem_coverage.py [build/hovalid] [FILTER]   (FILTER: substring of
the case name, e.g. "prism H1Pos")"""
import csv
import json
import math
import os
import random
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mfem.ser as mfem  # noqa: E402
from make_mfem_testdata import rotated, set_nodes, Warp, perturb, lattice  # noqa: E402

GEOMS = [(2, "triangle"), (3, "square"), (4, "tet"), (5, "cube"), (6, "prism"), (7, "pyramid")]
# collection name patterns (%d: dim, order)
COLLS = [("H1", "H1_%dD_P%d"), ("H1@U", "H1@U_%dD_P%d"), ("H1@c", "H1@c_%dD_P%d"), ("H1Pos", "H1Pos_%dD_P%d"),
         ("L2", "L2_%dD_P%d"), ("L2_T1", "L2_T1_%dD_P%d"), ("L2_T2", "L2_T2_%dD_P%d"),
         ("L2_T4", "L2_T4_%dD_P%d"), ("L2_T7", "L2_T7_%dD_P%d")]


def mfem_min_det(path, rows, k=2):
    """per element, MFEM's least det J on the lattice of order k p + 2 and max
    |det J|; and MFEM's det J at the witness of each invalid row"""
    sys.stdout.flush()
    keep = os.dup(1)
    os.dup2(os.open(os.devnull, os.O_WRONLY), 1)  # MFEM's "Elements with wrong orientation" notes
    try:
        m = mfem.Mesh(path, 1, 0, False)
    finally:
        os.dup2(keep, 1)
        os.close(keep)
    p = m.GetNodes().FESpace().GetMaxElementOrder()
    q = k * p + 2
    out = []
    for e in range(m.GetNE()):
        g = m.GetElementGeometry(e)
        T = m.GetElementTransformation(e)
        lo, hi = math.inf, 0.0
        for a in lattice(g, q):
            ip = mfem.IntegrationPoint()
            ip.Set3(a[0] / q, a[1] / q, a[2] / q)
            T.SetIntPoint(ip)
            d = T.Jacobian().Det()
            lo, hi = min(lo, d), max(hi, abs(d))
        out.append((lo, hi))
    wit = {}
    for r in rows:
        if r["verdict"] == "invalid":
            x = [float(c) for c in r["witness"].split(":")[0].split()] + [0.0, 0.0]
            T = m.GetElementTransformation(int(r["element"]))
            if T.GetGeometryType() == mfem.Geometry.PYRAMID:
                # hovalid's pyramid witness is in the collapsed cube (u, v, w);
                # at the apex, J's limit in direction (u, v): MFEM just below
                w = min(x[2], 1 - 1e-7)
                x = [x[0] * (1 - w), x[1] * (1 - w), w]
            ip = mfem.IntegrationPoint()
            ip.Set3(x[0], x[1], x[2])
            T.SetIntPoint(ip)
            wit[int(r["element"])] = T.Jacobian().Det()
    return out, wit


def run(hv, path):
    with tempfile.TemporaryDirectory() as d:
        csvp = os.path.join(d, "e.csv")
        r = subprocess.run([hv, "-j", "1", "--json", "--elements=" + csvp, path], capture_output=True, text=True)
        if r.returncode == 3 or r.returncode not in (0, 1, 2):
            return "refused", r.stderr.strip().splitlines()[-1] if r.stderr.strip() else "rc %d" % r.returncode, None
        js = json.loads(r.stdout)
        rows = list(csv.DictReader(open(csvp))) if os.path.exists(csvp) else []
        return "read", js, rows


def case(hv, g, dim, fecname, p, bad, rng):
    m = rotated([g], 2 if g in (2, 3) else 1, rng)
    set_nodes(m, fecname, mfem.Ordering.byVDIM if rng.random() < 0.5 else mfem.Ordering.byNODES)
    m.Transform(Warp(dim))
    if bad:
        if p > 1:
            perturb(m, rng, 0.5)
        else:  # no dof but the vertices': move one vertex far
            nodes = m.GetNodes()
            nodes[rng.randrange(nodes.Size())] += 0.9
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "m.mesh")
        m.Print(path)
        kind, info, rows = run(hv, path)
        if kind == "refused":
            return "refused " + info.split(": ", 1)[-1]
        js = info
        if js["skipped"]:
            names = set()
            for k in ("skipped_types", "skipped_mfem_types"):
                for t, v in js.get(k, {}).items():
                    names.add(v.get("name", t) if isinstance(v, dict) else t)
            return "skip " + ",".join(sorted(names))
        ref, wit = mfem_min_det(path, rows)
        wrong = []
        for r in rows:
            e = int(r["element"])
            lo, hi = ref[e]
            if r["verdict"] == "invalid" and wit[e] > 1e-9 * hi:
                wrong.append("e%d invalid, MFEM's det J at the witness %.3g" % (e, wit[e]))
            if abs(lo) < 1e-6 * hi:
                continue  # not clear-cut
            # (invalid where MFEM's lattice sample is positive is right when
            # MFEM's det J at the witness is <= 0, checked above)
            if (lo <= 0 and r["verdict"] == "valid") or r["verdict"] == "undecided":
                wrong.append("e%d %s mfem %.3g" % (e, r["verdict"], lo))
        if wrong:
            return "WRONG " + "; ".join(wrong[:3])
        return "ok %d/%d" % (js["valid"], js["invalid"])


def main():
    hv = sys.argv[1] if len(sys.argv) > 1 else "build/hovalid"
    filt = sys.argv[2].split() if len(sys.argv) > 2 else []
    print("%-9s %-6s %s" % ("geometry", "coll", "  ".join("P%d (valid mesh | perturbed)" % p for p in range(1, 5))))
    for g, gn in GEOMS:
        dim = 2 if g in (2, 3) else 3
        for cn, pat in COLLS:
            if filt and not all(f in gn + " " + cn for f in filt):
                continue
            cells = []
            for p in range(1, 5):
                rng = random.Random("%d %s %d" % (g, cn, p))
                try:
                    a = case(hv, g, dim, pat % (dim, p), p, False, rng)
                    b = case(hv, g, dim, pat % (dim, p), p, True, rng)
                except Exception as ex:  # MFEM itself refuses the collection
                    a, b = "mfem: %s" % str(ex).splitlines()[0][:40], ""
                cells.append(a if a == b or not b else a + " | " + b)
            print("%-9s %-6s %s" % (gn, cn, "  ;  ".join("P%d %s" % (p + 1, c) for p, c in enumerate(cells))), flush=True)


if __name__ == "__main__":
    main()
