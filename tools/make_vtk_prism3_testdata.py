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
import sys
import vtk

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import make_vtk_testdata as mv  # noqa: E402

KINDS = [  # name, vtk type, class, dim, orders
    ("lagrange-wedge", vtk.VTK_LAGRANGE_WEDGE, vtk.vtkLagrangeWedge, 3, [3, 4]),
    ("bezier-wedge", vtk.VTK_BEZIER_WEDGE, vtk.vtkBezierWedge, 3, [3, 4]),
]


def main():
    mv.make_set(KINDS, 20261217, "prism3_expected.txt", "make_vtk_prism3_testdata.py")


if __name__ == "__main__":
    main()
