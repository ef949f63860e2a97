#!/usr/bin/env python3
"""Make the VTK test files of the orders of issue 9 (Lagrange and Bezier
triangles of order 5, quadrilaterals of 4 and 5, tetrahedra of 5, hexahedra
of 4): tests/data/vtk/{lagrange,bezier}-*-p{4,5}-*.vtu and
tests/data/vtk/order5_expected.txt (file valid invalid).

The same method as tools/make_vtk_testdata.py (whose make() this calls, with
a seed of its own so that the older files stay as they are): a few cells from
the reference cell by a random affine map plus seeded noise, Bezier ones with
rational weights in the binary files; expected verdicts from VTK's own shape
functions (central differences of vtkCell.EvaluateLocation), here on a grid
of 3p + 1 points per direction (J has degree up to 12), re-drawn until
clear-cut.  Needs vtk (9.7) and gmsh.  Usage: python3 tools/make_vtk_order5_testdata.py
"""
import os
import sys
import vtk

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import make_vtk_testdata as mv  # noqa: E402

KINDS = [  # name, vtk type, class, dim, orders
    ("lagrange-tri", vtk.VTK_LAGRANGE_TRIANGLE, vtk.vtkLagrangeTriangle, 2, [5]),
    ("lagrange-quad", vtk.VTK_LAGRANGE_QUADRILATERAL, vtk.vtkLagrangeQuadrilateral, 2, [4, 5]),
    ("lagrange-tet", vtk.VTK_LAGRANGE_TETRAHEDRON, vtk.vtkLagrangeTetra, 3, [5]),
    ("lagrange-hex", vtk.VTK_LAGRANGE_HEXAHEDRON, vtk.vtkLagrangeHexahedron, 3, [4]),
    ("bezier-tri", vtk.VTK_BEZIER_TRIANGLE, vtk.vtkBezierTriangle, 2, [5]),
    ("bezier-quad", vtk.VTK_BEZIER_QUADRILATERAL, vtk.vtkBezierQuadrilateral, 2, [4, 5]),
    ("bezier-tet", vtk.VTK_BEZIER_TETRAHEDRON, vtk.vtkBezierTetra, 3, [5]),
    ("bezier-hex", vtk.VTK_BEZIER_HEXAHEDRON, vtk.vtkBezierHexahedron, 3, [4]),
]


def main():
    mv.make_set(KINDS, 20261216, "order5_expected.txt", "make_vtk_order5_testdata.py")


if __name__ == "__main__":
    main()
