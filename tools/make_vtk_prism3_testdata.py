#!/usr/bin/env python3
"""Make the VTK test files of the order-3 and order-4 wedges (Lagrange and
Bezier; hovalid's prism40 / prism75): tests/data/vtk/{lagrange,bezier}-wedge-p{3,4}-*.vtu
and tests/data/vtk/prism3_expected.txt (file valid invalid).

The method of tools/make_vtk_order5_testdata.py (make() of
tools/make_vtk_testdata.py, a seed of its own so that the other files stay as
they are): expected verdicts from VTK's own shape functions (central
differences of vtkCell.EvaluateLocation) on a grid of 3p + 1 points per
direction, re-drawn until clear-cut; Bezier ones with rational weights in the
binary files.  Needs vtk (9.7) and gmsh.  Usage: python3 tools/make_vtk_prism3_testdata.py
"""
import os
import random
import sys
import vtk

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import make_vtk_testdata as mv  # noqa: E402

KINDS = [  # name, vtk type, class, dim, orders
    ("lagrange-wedge", vtk.VTK_LAGRANGE_WEDGE, vtk.vtkLagrangeWedge, 3, [3, 4]),
    ("bezier-wedge", vtk.VTK_BEZIER_WEDGE, vtk.vtkBezierWedge, 3, [3, 4]),
]


def main():
    mv.rnd = random.Random(20261217)
    base = mv.samples
    lines = []
    for kind, vt, cls, dim, orders in KINDS:
        for order in orders:
            mv.samples = lambda t, d, m=3 * order: base(t, d, m)
            for binary in (0, 1):
                rational = kind.startswith("bezier") and binary == 1
                lines.append("%s %d %d" % mv.make(kind, vt, cls, dim, order, 8, binary, rational))
                print(lines[-1], file=sys.stderr)
    with open(os.path.join(mv.OUT, "prism3_expected.txt"), "w") as f:
        f.write("# file valid invalid -- by tools/make_vtk_prism3_testdata.py (VTK's EvaluateLocation, sampled J)\n")
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
