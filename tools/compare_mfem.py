#!/usr/bin/env python3
"""Compare hovalid's verdicts and proved lower bounds of min J with MFEM's own
det J, sampled at the points of a 20th-order quadrature rule of each element
(PyMFEM: pip install mfem; not run by make test).  For volume and planar
meshes every proved lower bound must be <= MFEM's sampled minimum (exit 1 if
not); surfaces (n . n0) are only reported by verdict.
Usage: compare_mfem.py [--hovalid build/hovalid] MESH..."""
import csv
import os
import subprocess
import sys
import tempfile

import mfem.ser as mfem


def main():
    args, hv = sys.argv[1:], "build/hovalid"
    if args[:1] == ["--hovalid"]:
        hv, args = args[1], args[2:]
    if not args:
        sys.exit(__doc__)
    bad = tot = 0
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "e.csv")
        for path in args:
            subprocess.run([hv, "--elements=" + out, path], stdout=subprocess.DEVNULL)
            rows = {int(r["element"]): r for r in csv.DictReader(open(out))}
            m = mfem.Mesh(path, 1, 0, False)  # as written: no reorientation
            vol = m.Dimension() == m.SpaceDimension()
            verdicts = {}
            for e in range(m.GetNE()):
                T = m.GetElementTransformation(e)
                ir = mfem.IntRules.Get(m.GetElementBaseGeometry(e), 20)
                best = float("inf")
                for q in range(ir.GetNPoints()):
                    T.SetIntPoint(ir.IntPoint(q))
                    best = min(best, T.Jacobian().Det() if vol else T.Weight())
                r = rows[e]
                verdicts[r["verdict"]] = verdicts.get(r["verdict"], 0) + 1
                tot += 1
                if vol and not float(r["jmin_lower"]) <= best * (1 + 1e-12):
                    bad += 1
                    print("VIOLATION %s element %d: proved lower bound %s > MFEM's sampled %r" % (path, e, r["jmin_lower"], best))
            print("%s: %d elements, %s%s" % (os.path.basename(path), m.GetNE(), verdicts, "" if vol else " (surface)"))
    print("total %d elements, %d violations" % (tot, bad))
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
