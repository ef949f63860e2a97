#!/usr/bin/env python3
"""Generate src/io/vtk_gen.c: VTK cell types -> Gmsh types and node permutations.

Needs the vtk Python package (pip install vtk): VTK itself is the authority on
its point orderings (GetParametricCoords).  For every supported VTK cell type
and order, perm[k] is the Gmsh node index of VTK point k (same reference
element up to the map [-1,1] -> [0,1] that gen_tables.py applies), so that a
VTK cell becomes the Gmsh element of the same shape and order; Bezier cells keep
their control points in the same positions (hovalid's HV_BEZIER convention).
Usage: python3 tools/gen_vtk_tables.py > src/io/vtk_gen.c
"""
import os
import sys
import vtk
import gmsh

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import gen_tables  # noqa: E402  (Gmsh's prism nodes of orders 3-4)

# (vtk type, vtk class, orders, gmsh types by order, basis) ; classic types have one order
LAGRANGE = [
    (vtk.VTK_LAGRANGE_TRIANGLE, vtk.vtkLagrangeTriangle, {1: 2, 2: 9, 3: 21, 4: 23, 5: 25}),
    (vtk.VTK_LAGRANGE_QUADRILATERAL, vtk.vtkLagrangeQuadrilateral, {1: 3, 2: 10, 3: 36, 4: 37, 5: 38}),
    (vtk.VTK_LAGRANGE_TETRAHEDRON, vtk.vtkLagrangeTetra, {1: 4, 2: 11, 3: 29, 4: 30, 5: 31}),
    (vtk.VTK_LAGRANGE_HEXAHEDRON, vtk.vtkLagrangeHexahedron, {1: 5, 2: 12, 3: 92, 4: 93}),
    (vtk.VTK_LAGRANGE_WEDGE, vtk.vtkLagrangeWedge, {1: 6, 2: 13, 3: 90, 4: 91}),
]
BEZIER = [
    (vtk.VTK_BEZIER_TRIANGLE, vtk.vtkBezierTriangle, {1: 2, 2: 9, 3: 21, 4: 23, 5: 25}),
    (vtk.VTK_BEZIER_QUADRILATERAL, vtk.vtkBezierQuadrilateral, {1: 3, 2: 10, 3: 36, 4: 37, 5: 38}),
    (vtk.VTK_BEZIER_TETRAHEDRON, vtk.vtkBezierTetra, {1: 4, 2: 11, 3: 29, 4: 30, 5: 31}),
    (vtk.VTK_BEZIER_HEXAHEDRON, vtk.vtkBezierHexahedron, {1: 5, 2: 12, 3: 92, 4: 93}),
    (vtk.VTK_BEZIER_WEDGE, vtk.vtkBezierWedge, {1: 6, 2: 13, 3: 90, 4: 91}),
]
CLASSIC = [
    (vtk.VTK_TRIANGLE, vtk.vtkTriangle, 2), (vtk.VTK_QUAD, vtk.vtkQuad, 3), (vtk.VTK_TETRA, vtk.vtkTetra, 4),
    (vtk.VTK_HEXAHEDRON, vtk.vtkHexahedron, 5), (vtk.VTK_WEDGE, vtk.vtkWedge, 6),
    (vtk.VTK_QUADRATIC_TRIANGLE, vtk.vtkQuadraticTriangle, 9), (vtk.VTK_BIQUADRATIC_QUAD, vtk.vtkBiQuadraticQuad, 10),
    (vtk.VTK_QUADRATIC_TETRA, vtk.vtkQuadraticTetra, 11), (vtk.VTK_TRIQUADRATIC_HEXAHEDRON, vtk.vtkTriQuadraticHexahedron, 12),
    (vtk.VTK_BIQUADRATIC_QUADRATIC_WEDGE, vtk.vtkBiQuadraticQuadraticWedge, 13),
    # serendipity cells: VTK's shape functions span the same spaces as Gmsh's
    # (checked: VTK's InterpolateFunctions fitted in the Gmsh type's space at
    # random points, residual 1e-14), so the same nodes make the same element
    (vtk.VTK_QUADRATIC_QUAD, vtk.vtkQuadraticQuad, 16), (vtk.VTK_QUADRATIC_HEXAHEDRON, vtk.vtkQuadraticHexahedron, 17),
    (vtk.VTK_QUADRATIC_WEDGE, vtk.vtkQuadraticWedge, 18),
    # VTK's parametric pyramid is the collapsed cube (apex listed at (0,0,1)),
    # its linear functions are Gmsh's P1 pyramid's
    (vtk.VTK_PYRAMID, vtk.vtkPyramid, 7),
    # VTK's 13-node pyramid is not Gmsh's 13-node pyramid (its shape functions
    # lie in the collapsed cube's Q2 but not in Gmsh's 13-node space: fitted
    # residual 0.04): hovalid's type VTK_PYR13 (HV_TYPE_VTK_PYR13), on the
    # nodes of Gmsh's type 19 in Gmsh's order, with VTK's functions
    # (tools/gen_tables.py)
    (vtk.VTK_QUADRATIC_PYRAMID, vtk.vtkQuadraticPyramid, 200),
]
VTK_PYR13 = 200
# VTK types hovalid skips, with the Gmsh type of the same element (for the
# summary), or 0 when no Gmsh type is the same element: VTK's Lagrange/Bezier
# pyramids are not Gmsh's; those stay VTK types (summary: "VTK type N")
SKIPPED = [(vtk.VTK_VERTEX, 15), (vtk.VTK_LINE, 1), (vtk.VTK_QUADRATIC_EDGE, 8),
           (vtk.VTK_LAGRANGE_CURVE, 8), (vtk.VTK_BEZIER_CURVE, 8),
           (vtk.VTK_LAGRANGE_PYRAMID, 0), (vtk.VTK_BEZIER_PYRAMID, 0)]


def gmsh_lattice(t):
    if t in gen_tables.GMSH_PRISM_NEW:  # Gmsh 4.15 cannot describe its 40- and 75-node prisms
        return gen_tables.gmsh_prism_monomials(gen_tables.GMSH_PRISM_NEW[t][1]), 3
    name, dim, order, nn, ref, npri = gmsh.model.mesh.getElementProperties(19 if t == VTK_PYR13 else t)
    out = []
    for i in range(nn):
        x = ref[i * dim:(i + 1) * dim]
        if name.startswith(("Quadrilateral", "Hexahedron")):
            x = [(v + 1) / 2 for v in x]
        elif name.startswith("Prism"):
            x = [x[0], x[1], (x[2] + 1) / 2]
        elif name.startswith("Pyramid"):  # hovalid's corner pyramid (gen_tables.py)
            x = [(x[0] + 1 - x[2]) / 2, (x[1] + 1 - x[2]) / 2, x[2]]
        out.append(tuple(round(v * order) for v in x))
    return out, dim


def ref_coords(cls, n):
    """VTK's parametric coordinates of the n points of a cell of class cls"""
    c = cls()
    c.GetPointIds().SetNumberOfIds(n)
    c.GetPoints().SetNumberOfPoints(n)
    if hasattr(c, "SetUniformOrderFromNumPoints"):
        c.SetUniformOrderFromNumPoints(n)
    if hasattr(c, "Initialize"):
        c.Initialize()
    pc = c.GetParametricCoords()
    return [(pc[3 * k], pc[3 * k + 1], pc[3 * k + 2]) for k in range(n)]


def vtk_lattice(cls, npts, order, dim):
    out = []
    for p in ref_coords(cls, npts):
        x = p[:dim]
        if cls in (vtk.vtkPyramid, vtk.vtkQuadraticPyramid):  # VTK's (r, s, t) is the collapsed cube's (u, v, w)
            x = (x[0] * (1 - x[2]), x[1] * (1 - x[2]), x[2])
        lv = [v * order for v in x]
        assert all(abs(v - round(v)) < 1e-9 for v in lv), (cls, order, x)
        out.append(tuple(round(v) for v in lv))
    return out


def main():
    gmsh.initialize()
    gmsh.option.setNumber("General.Verbosity", 0)
    rows = []
    for basis, group in (("HV_LAGRANGE", LAGRANGE), ("HV_BEZIER", BEZIER)):
        for vt, cls, orders in group:
            for order, gt in orders.items():
                glat, dim = gmsh_lattice(gt)
                vlat = vtk_lattice(cls, len(glat), order, dim)
                perm = [glat.index(v) for v in vlat]
                rows.append((vt, len(glat), gt, basis, perm))
    for vt, cls, gt in CLASSIC:
        glat, dim = gmsh_lattice(gt)
        order = gmsh.model.mesh.getElementProperties(19 if gt == VTK_PYR13 else gt)[2]
        vlat = vtk_lattice(cls, len(glat), order, dim)
        perm = [glat.index(v) for v in vlat]
        rows.append((vt, len(glat), gt, "HV_LAGRANGE", perm))
    gmsh.finalize()
    w = print
    w("/* generated by tools/gen_vtk_tables.py from VTK %s -- do not edit */" % vtk.vtkVersion.GetVTKVersion())
    w('#include "internal.h"\n')
    w("/* Wedges: VTK's parametric coordinates put points 0, 1, 2 at (0,0,0), (1,0,0),\n"
      " * (0,1,0) and 3, 4, 5 above them at t = 1, as Gmsh's prism, so the corners map\n"
      " * one to one.  VTK itself agrees (9.7.2): its vtkWedge interpolation has\n"
      " * det dx/d(r,s,t) > 0 and vtkMeshQuality / vtkCellSizeFilter a positive volume\n"
      " * for such a wedge; its documentation says (0,2,1) is the base whose normal\n"
      " * points away from (3,4,5).  MFEM's legacy .vtk writer puts MFEM's (valid) prism\n"
      " * vertices 0..5 at VTK points 0, 2, 1, 3, 5, 4 (fichera-mixed-p2): VTK gives those\n"
      " * wedges a negative volume too, and hovalid calls them reversed; MFEM's VTU writer\n"
      " * and libMesh's PRISM18 through VTK's Exodus reader agree with VTK. */")
    for i, (vt, n, gt, basis, perm) in enumerate(rows):
        w("static const unsigned char perm_%d[] = {%s};" % (i, ",".join(map(str, perm))))
    w("\nconst hv__vtk_type hv__vtk_types[] = {")
    for i, (vt, n, gt, basis, perm) in enumerate(rows):
        w("  {%d, %d, %d, %s, perm_%d}," % (vt, n, gt, basis, i))
    for vt, gt in SKIPPED:
        w("  {%d, 0, %d, 0, 0}," % (vt, gt))
    w("};\nconst int hv__vtk_ntypes = %d;" % (len(rows) + len(SKIPPED)))


if __name__ == "__main__":
    main()
