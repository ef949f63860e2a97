#!/usr/bin/env python3
"""Generate src/tables_gen.c: Gmsh element-type facts and exact Lagrange->Bezier
conversion matrices.

Needs the gmsh Python package (pip install gmsh): Gmsh itself is the authority on
its node ordering (gmsh.model.mesh.getElementProperties gives every node's
reference coordinates).  The inverse of the Bernstein collocation matrix is
computed exactly with fractions.Fraction and written as an integer matrix A over
a common denominator d:  control point = (1/d) * sum_j A[i][j] * node_j.

VTK's 13-node pyramid (VTK_QUADRATIC_PYRAMID), a different element from
Gmsh's 13-node one, has a row of its own under a number no Gmsh type uses
(VTK_PYR13 below); its shape functions are checked against VTK's own
(the vtk Python package) at random points.  MFEM's H1_ pyramid of order 2
(Fuentes et al.; 15 nodes) likewise (MFEM_PYR15), checked against MFEM's own
CalcShape (PyMFEM) when the mfem package is importable (it is optional: a
note on stderr says when the check did not run; the output is the same), and
so are MFEM's H1Pos pyramids of orders 2 to 4 (MFEM_POS).

Usage: python3 tools/gen_tables.py > src/tables_gen.c
(with PyMFEM's site-packages on PYTHONPATH for the MFEM checks, e.g.
PYTHONPATH=/path/to/venv/lib/python3.11/site-packages: the same output)
"""
import sys
from fractions import Fraction
from math import comb, factorial
import gmsh
import fuentes_pyramid

SUPPORTED = {  # gmsh type -> (shape name, order)
    2: ("HV_TRI", 1), 9: ("HV_TRI", 2), 21: ("HV_TRI", 3), 23: ("HV_TRI", 4), 25: ("HV_TRI", 5),
    4: ("HV_TET", 1), 11: ("HV_TET", 2), 29: ("HV_TET", 3), 30: ("HV_TET", 4), 31: ("HV_TET", 5),
    3: ("HV_QUAD", 1), 10: ("HV_QUAD", 2), 36: ("HV_QUAD", 3), 37: ("HV_QUAD", 4), 38: ("HV_QUAD", 5),
    5: ("HV_HEX", 1), 12: ("HV_HEX", 2), 92: ("HV_HEX", 3), 93: ("HV_HEX", 4),
    6: ("HV_PRISM", 1), 13: ("HV_PRISM", 2), 90: ("HV_PRISM", 3), 91: ("HV_PRISM", 4),
    7: ("HV_PYRAMID", 1), 14: ("HV_PYRAMID", 2), 118: ("HV_PYRAMID", 3), 119: ("HV_PYRAMID", 4),
    16: ("HV_QUAD", 2), 17: ("HV_HEX", 2), 18: ("HV_PRISM", 2), 19: ("HV_PYRAMID", 2),
    200: ("HV_PYRAMID", 2), 201: ("HV_PYRAMID", 2), 202: ("HV_PYRAMID", 2), 203: ("HV_PYRAMID", 3),
    204: ("HV_PYRAMID", 4), 205: ("HV_PYRAMID", 3), 206: ("HV_PYRAMID", 4),
}
# Serendipity types: the complete type of the same shape and order whose
# control net (space and lattice order) they use.
SERENDIPITY = {16: 10, 17: 12, 18: 13, 19: 14}
# VTK's 13-node pyramid (HV_TYPE_VTK_PYR13 in include/hovalid.h; serendipity
# flag 2): the nodes of Gmsh's 13-node pyramid (type 19), in Gmsh's order, but
# VTK's shape functions (vtkQuadraticPyramid::InterpolationFunctions; also
# OpenGeoSys's ShapePyra13).  Gmsh's 13-node pyramid is Bedrosian's
# (libMesh's and Intrepid2's PYRAMID13, checked to 3e-16 at random points);
# VTK's is not: its space holds u^2 v w (1 - w), Gmsh's does not.
VTK_PYR13 = 200


def vtk_pyr13(x):
    """VTK's 13 shape functions at collapsed coordinates x = (u, v, w) (VTK's
    parametric coordinates r, s, t are these: its apex is listed at (0, 0, 1)),
    in VTK's point order: corners 0-3 of the base, apex 4, then the midpoints
    of edges 01 12 23 30 04 14 24 34.  Exact on Fractions; fitted to VTK's
    values at the 27 points of the collapsed cube's lattice and checked
    against VTK at random points in main()."""
    u, v, w = x
    return [(u - 1) * (v - 1) * (w - 1) * (8 * u * v * w - 2 * u * w + 2 * u - 2 * v * w + 2 * v + 2 * w - 1),
            u * (v - 1) * (w - 1) * (8 * u * v * w - 2 * u * w + 2 * u - 6 * v * w - 2 * v - 1),
            u * v * (w - 1) * (8 * u * v * w - 6 * u * w - 2 * u - 6 * v * w - 2 * v + 6 * w + 3),
            v * (u - 1) * (w - 1) * (8 * u * v * w - 6 * u * w - 2 * u - 2 * v * w + 2 * v - 1),
            w * (2 * w - 1),
            -4 * u * (u - 1) * (v - 1) * (w - 1) * (2 * v * w - w + 1),
            -4 * u * v * (v - 1) * (w - 1) * (2 * u * w - w - 1),
            -4 * u * v * (u - 1) * (w - 1) * (2 * v * w - w - 1),
            -4 * v * (u - 1) * (v - 1) * (w - 1) * (2 * u * w - w + 1),
            -4 * w * (u - 1) * (v - 1) * (w - 1),
            4 * u * w * (v - 1) * (w - 1),
            -4 * u * v * w * (w - 1),
            4 * v * w * (u - 1) * (w - 1)]


# MFEM's H1_ pyramid of order 2 (H1_FuentesPyramidElement; HV_TYPE_MFEM_PYR15
# in include/hovalid.h, basis HV_FUENTES, serendipity flag 3): 15 nodes, Gmsh
# 14's in Gmsh's order (vertices, edge midpoints, base centre: MFEM's own dofs
# there), then the interior node at (1/4, 1/4, 1/2).  MFEM's functions lie in
# Q_2 of the collapsed coordinates (tools/mfem_pyramid_space.py), so they are
# their values at the 27 collapsed lattice points, which mfem_pyr15_row gives
# exactly (measured with MFEM, checked against it in check_mfem_pyr15).
MFEM_PYR15 = 201
MFEM_PYR15_INTERIOR = (Fraction(1, 4), Fraction(1, 4), Fraction(1, 2))


def mfem_pyr15_row(l, nodes):
    """MFEM's 15 order-2 H1 pyramid functions at the collapsed lattice point l
    (units 1/2), hovalid's node order; nodes: the 15 nodes' (xi, eta, zeta).
    At a node: 1 there; on w = 1: the apex; the other four points, (u, v, w) =
    the middles of the lateral faces, xi = (B0 + B1)/4 + apex/2 with B0, B1 the
    face's base corners: -1/8 at B0 and B1, 1/4 at their edge's midpoint, 1/2
    at the midpoints of the lateral edges B0-apex and B1-apex (MFEM's
    CalcShape there, to the last bit)."""
    u, v, w = (Fraction(c, 2) for c in l)
    x = (u * (1 - w), v * (1 - w), w) if w != 1 else (Fraction(0), Fraction(0), Fraction(1))
    row = [Fraction(0)] * len(nodes)
    if x in nodes:
        row[nodes.index(x)] = Fraction(1)
        return row
    assert w == Fraction(1, 2) and (u in (0, 1)) != (v in (0, 1)), l
    apex = (Fraction(0), Fraction(0), Fraction(1))
    if u in (0, 1):
        b0, b1 = (u, Fraction(0), Fraction(0)), (u, Fraction(1), Fraction(0))
    else:
        b0, b1 = (Fraction(0), v, Fraction(0)), (Fraction(1), v, Fraction(0))
    mid = lambda a, b: tuple((s + t) / 2 for s, t in zip(a, b))
    assert x == tuple(s / 4 + t / 4 + a / 2 for s, t, a in zip(b0, b1, apex))
    for pt, val in ((b0, Fraction(-1, 8)), (b1, Fraction(-1, 8)), (mid(b0, b1), Fraction(1, 4)),
                    (mid(b0, apex), Fraction(1, 2)), (mid(b1, apex), Fraction(1, 2))):
        row[nodes.index(pt)] = val
    return row


def mfem_pyr15_element():
    """MFEM's order-2 H1 pyramid and, per hovalid node, its MFEM dof; None
    without PyMFEM"""
    try:
        import mfem.ser as mfem
    except ImportError:
        return None
    fec = mfem.H1_FECollection(2, 3)
    fe = fec.FiniteElementForGeometry(mfem.Geometry.PYRAMID)
    return mfem, fec, fe


def check_mfem_pyr15(nodes, cpl, V, rng):
    """The exact rows against MFEM's CalcShape at the 27 lattice points and at
    random points; returns [(x, 15 values)] at the random points for main()'s
    check of the Bernstein form, or None without PyMFEM."""
    el = mfem_pyr15_element()
    if el is None:
        sys.stderr.write("gen_tables.py: PyMFEM (mfem) not importable: MFEM's H1 pyramid (type %d) "
                         "not checked against MFEM this time\n" % MFEM_PYR15)
        return None
    mfem, fec, fe = el
    nd = fe.GetDof()
    assert nd == 15
    ir = fe.GetNodes()
    mpos = [tuple(Fraction(c).limit_denominator(8) for c in (ir.IntPoint(i).x, ir.IntPoint(i).y, ir.IntPoint(i).z))
            for i in range(nd)]
    perm = [mpos.index(x) for x in nodes]  # hovalid node j is MFEM dof perm[j]

    def shape(x):
        ip = mfem.IntegrationPoint()
        ip.Set3(float(x[0]), float(x[1]), float(x[2]))
        s = mfem.Vector(nd)
        fe.CalcShape(ip, s)
        a = s.GetDataArray()
        return [float(a[perm[j]]) for j in range(nd)]
    for l, row in zip(cpl, V):
        u, v, w = (Fraction(c, 2) for c in l)
        s = shape((u * (1 - w), v * (1 - w), w))
        assert max(abs(a - float(b)) for a, b in zip(s, row)) < 1e-13, (l, s, row)
    out = []
    for _ in range(50):
        u, v, w = rng.random(), rng.random(), 0.99 * rng.random()
        out.append(((u, v, w), shape((u * (1 - w), v * (1 - w), w))))
    return out


# MFEM's H1Pos pyramids of orders 2 to 4 (H1Pos_PyramidElement; basis
# HV_BERGOT_POS, serendipity flag 4): the Bernstein basis of Bergot's space, one
# function per lattice point, Gmsh 14's / 118's / 119's nodes in Gmsh's order.  The
# function of lattice point (i, j, k) (units 1/p of xi, eta, zeta) is, in the
# collapsed coordinates,
#     B^(p-k)_i(u) B^(p-k)_j(v) B^p_k(w)
# (B^n_i the Bernstein polynomials of [0, 1]; measured with MFEM: 3e-16 at
# random points, checked in check_mfem_pos).  Order 1 is Gmsh's type 7.
MFEM_POS = {202: 14, 203: 118, 204: 119}


def mfem_pos_fun(p, l, x):
    """MFEM's H1Pos pyramid function of lattice point l at collapsed x (exact)"""
    i, j, k = l
    b = lambda n, a, t: comb(n, a) * t ** a * (1 - t) ** (n - a)
    return b(p - k, i, x[0]) * b(p - k, j, x[1]) * b(p, k, x[2])


def check_mfem_pos(t, p, lat, rng):
    """MFEM's CalcShape against mfem_pos_fun at random points; returns
    [(x, values)] for main()'s check of the Bernstein form, or None"""
    try:
        import mfem.ser as mfem
    except ImportError:
        sys.stderr.write("gen_tables.py: PyMFEM (mfem) not importable: MFEM's H1Pos pyramid (type %d) "
                         "not checked against MFEM this time\n" % t)
        return None
    fec = mfem.H1Pos_FECollection(p, 3)
    fe = fec.FiniteElementForGeometry(mfem.Geometry.PYRAMID)
    nd = fe.GetDof()
    assert nd == len(lat)
    out = []
    for _ in range(50):
        u, v, w = rng.random(), rng.random(), 0.99 * rng.random()
        ip = mfem.IntegrationPoint()
        ip.Set3(u * (1 - w), v * (1 - w), w)
        s = mfem.Vector(nd)
        fe.CalcShape(ip, s)
        a = list(s.GetDataArray())
        f = [float(mfem_pos_fun(p, l, [Fraction(u), Fraction(v), Fraction(w)])) for l in lat]
        # MFEM's dof order is hovalid's node order up to the interior dofs
        # (GetNodes misplaces them at order 3): match every function by value
        vals = []
        for fj in f:
            d = min(range(nd), key=lambda q: abs(a[q] - fj))
            assert abs(a[d] - fj) < 1e-13, (t, fj, a[d])
            vals.append(a[d])
        assert sorted(vals) == sorted(a)
        out.append(((u, v, w), vals))
    return out


# MFEM's H1 pyramid of order 3 (HV_TYPE_MFEM_PYR37, basis HV_FUENTES,
# serendipity flag 3 like MFEM_PYR15; hovalid's numbers): 37 dofs, the 29
# surface lattice points of Gmsh 118 in Gmsh's order, then the 8 interior dofs
# (lattice entries (-i, -j, -k): the collapsed point (i, j, k) / 3, MFEM's
# order).  At equispaced points (MFEM's H1@U_3D_P3) its nodal functions are
# rational: tools/fuentes_pyramid.py gives the space and the nodes, exactly;
# checked against MFEM's CalcShape when PyMFEM is importable.  At MFEM's
# Gauss-Lobatto points (H1_3D_P3) the same element has irrational nodes:
# tools/gen_gl_tables.py converts those in floating point.
MFEM_PYR37 = 205
# MFEM's H1 pyramid of order 4 (HV_TYPE_MFEM_PYR77), the same construction:
# Gmsh 119's 50 surface lattice points in Gmsh's order, then the 27 interior
# dofs.  MFEM_FUENTES: hovalid type -> (Gmsh type of its surface nodes, order)
MFEM_PYR77 = 206
MFEM_FUENTES = {MFEM_PYR37: (118, 3), MFEM_PYR77: (119, 4)}


def fuentes_interior(p, l):
    """a lattice point of Gmsh's order-p pyramid strictly inside it (MFEM's H1
    pyramid has its own interior dofs instead)"""
    a, b, c = l
    return 0 < c < p and 0 < a < p - c and 0 < b < p - c


def check_mfem_fuentes(p, lat, rng):
    """MFEM's H1@U_3D_Pp CalcShape against the exact nodal functions of
    fuentes_pyramid at random points; returns [(x, values)] for main()'s
    check of the Bernstein form, or None without PyMFEM"""
    try:
        import mfem.ser as mfem
    except ImportError:
        sys.stderr.write("gen_tables.py: PyMFEM (mfem) not importable: MFEM's H1 pyramid (type %d) "
                         "not checked against MFEM this time\n" % {3: MFEM_PYR37, 4: MFEM_PYR77}[p])
        return None
    fec = mfem.FiniteElementCollection.New("H1@U_3D_P%d" % p)
    fe = fec.FiniteElementForGeometry(mfem.Geometry.PYRAMID)
    nd = fe.GetDof()
    assert nd == len(lat)
    ir = fe.GetNodes()
    cp = [Fraction(i, p) for i in range(p + 1)]
    one = Fraction(1)
    mine = []
    for l in lat:  # hovalid node -> MFEM dof, by position
        u, v, w = fuentes_pyramid.node_collapsed(p, l, cp, one)
        mine.append((float(u * (1 - w)), float(v * (1 - w)), float(w)))
    perm = []
    for x in mine:
        d = [q for q in range(nd) if max(abs(a - b) for a, b in zip(x, (ir.IntPoint(q).x, ir.IntPoint(q).y, ir.IntPoint(q).z))) < 1e-12]
        assert len(d) == 1, (x, d)
        perm.append(d[0])
    pts = []
    for _ in range(50):
        pts.append((Fraction(rng.random()), Fraction(rng.random()), Fraction(0.99 * rng.random())))
    V = fuentes_pyramid.nodal_values(p, lat, cp, pts, Fraction, one)
    out = []
    for x, row in zip(pts, V):
        ip = mfem.IntegrationPoint()
        ip.Set3(float(x[0] * (1 - x[2])), float(x[1] * (1 - x[2])), float(x[2]))
        s = mfem.Vector(nd)
        fe.CalcShape(ip, s)
        a = s.GetDataArray()
        vals = [float(a[perm[j]]) for j in range(nd)]
        assert max(abs(float(r) - m) for r, m in zip(row, vals)) < 1e-12, (x, row, vals)
        out.append(((float(x[0]), float(x[1]), float(x[2])), vals))
    return out


# Gmsh's prisms of orders 3 and 4 (types 90, 91: "Prism 40", "Prism 75"):
# Gmsh 4.15 writes them (gmsh -3 -order 3 on a mesh with prisms) but cannot
# describe them (getElementProperties, getBasisFunctions and getJacobians all
# fail: "FaceClosureFull not implemented for prisms of order 3"), so their
# nodes are Gmsh's own rule re-implemented: gmshGenerateMonomialsPrism
# (src/numeric/pointsGenerators.cpp) with MPrism's edge and face tables
# (src/geo/MPrism.h).  main() checks it against getElementProperties at orders
# 1 and 2 and against the nodes Gmsh's mesher writes at orders 3 and 4
# (gmsh_prism_mesher_check), and the tables against the tensor Lagrange
# functions of those nodes (prism_lagrange) instead of Gmsh's.
GMSH_PRISM_NEW = {90: ("Prism 40", 3), 91: ("Prism 75", 4)}
PRISM_EDGES = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 4), (2, 5), (3, 4), (3, 5), (4, 5)]
PRISM_FACES = [(0, 2, 1, -1), (3, 4, 5, -1), (0, 1, 4, 3), (0, 3, 5, 2), (1, 2, 5, 4)]


def gmsh_line_monomials(p):
    return [0] if p == 0 else [0, p] + list(range(1, p))


def gmsh_edges_then_inner(corners, edges, p, inner):
    m = list(corners)
    for i0, i1 in edges:
        u = [(b - a) // p for a, b in zip(m[i0], m[i1])]
        m += [tuple(a + i * d for a, d in zip(m[i0], u)) for i in range(1, p)]
    return m + [tuple(c + 1 for c in x) for x in inner]


def gmsh_tri_monomials(p):
    if p == 0:
        return [(0, 0)]
    if p == 1:
        return [(0, 0), (1, 0), (0, 1)]
    return gmsh_edges_then_inner([(0, 0), (p, 0), (0, p)], [(0, 1), (1, 2), (2, 0)], p,
                                 gmsh_tri_monomials(p - 3) if p > 2 else [])


def gmsh_quad_monomials(p):
    if p == 0:
        return [(0, 0)]
    if p == 1:
        return [(0, 0), (1, 0), (1, 1), (0, 1)]
    return gmsh_edges_then_inner([(0, 0), (p, 0), (p, p), (0, p)], [(0, 1), (1, 2), (2, 3), (3, 0)], p,
                                 gmsh_quad_monomials(p - 2))


def gmsh_prism_monomials(p):
    """Gmsh's prism nodes of order p >= 1 as integer (u, v, w) in units of 1/p
    (w from the bottom face): corners, edges (PRISM_EDGES, each from its first
    corner), then faces (PRISM_FACES: the quadrilateral ones spanned by corners
    0 -> 1 and 0 -> 3 of the face, the triangles by 0 -> 1 and 0 -> 2), then the
    interior (the inner triangle's nodes, each with the inner line's, Gmsh's
    line order: ends first)."""
    m = [(0, 0, 0), (p, 0, 0), (0, p, 0), (0, 0, p), (p, 0, p), (0, p, p)]
    if p == 1:
        return m
    m = gmsh_edges_then_inner(m, PRISM_EDGES, p, [])
    dq = [(a + 1, b + 1) for a, b in gmsh_quad_monomials(p - 2)]
    dt = [(a + 1, b + 1) for a, b in gmsh_tri_monomials(p - 3)] if p > 2 else []
    for f in PRISM_FACES:
        if f[3] != -1:
            i2, dd = f[3], dq
        elif p > 2:
            i2, dd = f[2], dt
        else:
            continue
        u = [(b - a) // p for a, b in zip(m[f[0]], m[f[1]])]
        v = [(b - a) // p for a, b in zip(m[f[0]], m[i2])]
        m += [tuple(c + uc * a + vc * b for c, uc, vc in zip(m[f[0]], u, v)) for a, b in dd]
    if p > 2:
        m += [(1 + a, 1 + b, 1 + c) for a, b in gmsh_tri_monomials(p - 3) for c in gmsh_line_monomials(p - 2)]
    assert len(m) == (p + 1) ** 2 * (p + 2) // 2 and len(set(m)) == len(m)
    return m


def gmsh_prism_ref(p):
    """Gmsh's reference coordinates of gmsh_prism_monomials(p), flat"""
    return [c for a, b, k in gmsh_prism_monomials(p) for c in (a / p, b / p, 2 * k / p - 1)]


def gmsh_prism_mesher_check(p, t):
    """Gmsh's mesher, order p, on an extruded box of unstructured triangles
    (straight prisms, so affine): every type-t element's nodes, mapped back
    by its corners, must be gmsh_prism_monomials(p)'s points in that order."""
    gmsh.model.add("prism%d" % p)
    r = gmsh.model.occ.addRectangle(0, 0, 0, 1, 0.7)
    gmsh.model.occ.extrude([(2, r)], 0, 0, 0.5, numElements=[3], recombine=True)
    gmsh.model.occ.synchronize()
    gmsh.option.setNumber("Mesh.MeshSizeMax", 0.3)
    gmsh.model.mesh.generate(3)
    gmsh.model.mesh.setOrder(p)
    et, tags = gmsh.model.mesh.getElementsByType(t)
    tags = [int(x) for x in tags]
    nn = len(tags) // len(et)
    mine = gmsh_prism_monomials(p)
    assert nn == len(mine) and len(et) > 100, (t, nn, len(et))
    xyz = {}
    nt, nc, _ = gmsh.model.mesh.getNodes()
    for q, tag in enumerate(nt):
        xyz[int(tag)] = [float(c) for c in nc[3 * q:3 * q + 3]]
    for e in range(len(et)):
        X = [xyz[tg] for tg in tags[e * nn:(e + 1) * nn]]
        o = X[0]
        M = [[X[c][r] - o[r] for c in (1, 2, 3)] for r in range(3)]  # columns: the edges from corner 0
        det = lambda A: (A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) - A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0])
                         + A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]))
        dm = det(M)
        for x, l in zip(X, mine):
            b = [x[r] - o[r] for r in range(3)]
            for c in range(3):  # Cramer
                Mc = [[b[r] if cc == c else M[r][cc] for cc in range(3)] for r in range(3)]
                assert abs(det(Mc) / dm * p - l[c]) < 1e-8, (t, e, l)
    gmsh.model.remove()


def prism_lagrange(p, lat, x):
    """The Lagrange functions of the prism lattice nodes lat (units 1/p) at x
    (Fractions): triangle Lagrange x segment Lagrange, products of lines"""
    u, v, w = x
    l0 = 1 - u - v

    def ln(n, t):  # prod_{m < n} (p t - m) / (n - m)
        r = Fraction(1)
        for mm in range(n):
            r *= (p * t - mm) / Fraction(n - mm)
        return r

    def seg(c, t):
        r = Fraction(1)
        for mm in range(p + 1):
            if mm != c:
                r *= (p * t - mm) / Fraction(c - mm)
        return r
    return [ln(a, u) * ln(b, v) * ln(p - a - b, l0) * seg(c, w) for a, b, c in lat]


# VTK point k of its 13-node pyramid is Gmsh 19's node VTK_PYR13_PERM[k]
VTK_PYR13_PERM = [0, 1, 2, 3, 4, 5, 8, 10, 6, 7, 9, 11, 12]


def lattice(shape, p, ref):
    """Reference coordinates (Gmsh) -> integer lattice point in units of 1/p on
    hovalid's reference element (unit simplex, [0,1]^n, triangle x [0,1])."""
    out = []
    if shape == "HV_PYRAMID":
        # Gmsh: base [-1,1]^2 x {0}, apex (0,0,1); hovalid: base [0,1]^2, apex
        # (0,0,1), the affine image xi = (x + 1 - z) / 2, eta = (y + 1 - z) / 2
        ref = [(ref[0] + 1 - ref[2]) / 2, (ref[1] + 1 - ref[2]) / 2, ref[2]]
    for k, x in enumerate(ref):
        if shape in ("HV_QUAD", "HV_HEX") or (shape == "HV_PRISM" and k == 2):
            v = (x + 1.0) / 2.0 * p
        else:
            v = x * p
        iv = round(v)
        assert abs(v - iv) < 1e-9, (shape, p, ref)
        out.append(iv)
    return out


def multinom(p, a):
    r = factorial(p)
    for x in a:
        r //= factorial(x)
    return r


def bern(shape, p, alpha, xi):
    """Bernstein polynomial of multi-index alpha (lattice ints) at xi (Fractions)."""
    def simplex(alp, x):
        a0 = p - sum(alp)
        l0 = 1 - sum(x)
        v = Fraction(multinom(p, [a0] + list(alp))) * l0 ** a0
        for a, t in zip(alp, x):
            v *= t ** a
        return v

    def seg(i, t):
        return comb(p, i) * t ** i * (1 - t) ** (p - i)
    if shape in ("HV_TRI", "HV_TET"):
        return simplex(alpha, xi)
    if shape in ("HV_QUAD", "HV_HEX"):
        v = Fraction(1)
        for i, t in zip(alpha, xi):
            v *= seg(i, t)
        return v
    return simplex(alpha[:2], xi[:2]) * seg(alpha[2], xi[2])


def inverse(m):
    n = len(m)
    a = [row[:] + [Fraction(int(i == j)) for j in range(n)] for i, row in enumerate(m)]
    for c in range(n):
        piv = next(r for r in range(c, n) if a[r][c] != 0)
        a[c], a[piv] = a[piv], a[c]
        f = a[c][c]
        a[c] = [x / f for x in a[c]]
        for r in range(n):
            if r != c and a[r][c] != 0:
                g = a[r][c]
                a[r] = [x - g * y for x, y in zip(a[r], a[c])]
    return [row[n:] for row in a]


def lcm(a, b):
    from math import gcd
    return a * b // gcd(a, b)


def monomials(t, shape, p):
    """The polynomial space of a type that is not a complete Lagrange space of
    its shape's control net, as functions of hovalid's reference coordinates
    (pyramids: of the collapsed cube coordinates (u, v, w), see cp_point)."""
    F = []
    if shape == "HV_PYRAMID":
        # Bergot-Cohen-Durufle (Gmsh's BergotBasis): L_i(u) L_j(v) (1-w)^max(i,j)
        # P_k(w), k <= p - max(i,j), i, j <= p; Gmsh's 13-node pyramid keeps
        # i + j <= p, or i + j = p + 1 with i == 1 or j == 1.  The span is that
        # of u^i v^j (1-w)^max(i,j) w^k over the same (i, j, k) (the set of
        # (i, j) is closed downwards).
        ser = t in SERENDIPITY
        for i in range(p + 1):
            for j in range(p + 1):
                if ser and not (i + j <= p or (i + j == p + 1 and (i == 1 or j == 1))):
                    continue
                m = max(i, j)
                for k in range(p - m + 1):
                    F.append(lambda x, i=i, j=j, k=k, m=m: x[0] ** i * x[1] ** j * (1 - x[2]) ** m * x[2] ** k)
    elif t == 16:  # 8-node quad: Q2 without u^2 v^2
        for a in range(3):
            for b in range(3):
                if (a, b) != (2, 2):
                    F.append(lambda x, a=a, b=b: x[0] ** a * x[1] ** b)
    elif t == 17:  # 20-node hex: Q2 monomials of superlinear degree <= 2
        for a in range(3):
            for b in range(3):
                for c in range(3):
                    if a + b + c - [a, b, c].count(1) <= 2:
                        F.append(lambda x, a=a, b=b, c=c: x[0] ** a * x[1] ** b * x[2] ** c)
    elif t == 18:  # 15-node prism: P2(u,v) x {1, w} + P1(u,v) w^2
        for a in range(3):
            for b in range(3 - a):
                for c in range(3):
                    if c <= 1 or a + b <= 1:
                        F.append(lambda x, a=a, b=b, c=c: x[0] ** a * x[1] ** b * x[2] ** c)
    return F


def node_point(shape, p, lat):
    x = [Fraction(v, p) for v in lat]
    if shape == "HV_PYRAMID":
        if x[2] == 1:
            return [Fraction(0), Fraction(0), Fraction(1)]
        return [x[0] / (1 - x[2]), x[1] / (1 - x[2]), x[2]]
    return x


def to_hovalid(shape, g):
    """Gmsh reference coordinates -> hovalid's (pyramids: collapsed (u, v, w))."""
    if shape in ("HV_QUAD", "HV_HEX"):
        return [(x + 1) / 2 for x in g]
    if shape == "HV_PRISM":
        return [g[0], g[1], (g[2] + 1) / 2]
    if shape == "HV_PYRAMID":
        xi, eta, z = (g[0] + 1 - g[2]) / 2, (g[1] + 1 - g[2]) / 2, g[2]
        return [xi / (1 - z), eta / (1 - z), z]
    return list(g)


def bern_cp(shape, p, alpha, x):
    return bern("HV_HEX" if shape == "HV_PYRAMID" else shape, p, alpha, x)


def main():
    gmsh.initialize()
    gmsh.option.setNumber("General.Verbosity", 0)
    infos = []
    for t in range(1, 141):
        try:
            name, dim, order, nn, ref, npri = gmsh.model.mesh.getElementProperties(t)
        except Exception:
            if t in GMSH_PRISM_NEW:  # Gmsh writes them but cannot describe them
                name, order = GMSH_PRISM_NEW[t]
                gmsh_prism_mesher_check(order, t)
                ref = gmsh_prism_ref(order)
                infos.append((t, name, 3, order, len(ref) // 3, ref))
            continue
        infos.append((t, name, dim, order, nn, list(ref)))
    info = {x[0]: x for x in infos}
    for t, p in ((6, 1), (13, 2), (90, 3), (91, 4)):  # gmsh_prism_ref is Gmsh's rule (90, 91: as Gmsh
        assert max(abs(a - b) for a, b in zip(info[t][5], gmsh_prism_ref(p))) < 1e-12, t  # tells, if it can)
    # VTK's 13-node pyramid: Gmsh 19's nodes (the same points), VTK's functions
    assert VTK_PYR13 not in info
    infos.append((VTK_PYR13, "Pyramid 13 (VTK)", 3, 2, 13, info[19][5]))
    # MFEM's 15-node pyramid: Gmsh 14's nodes, then the interior one (Gmsh's
    # coordinates: x = 2 xi - 1 + zeta, ...)
    assert MFEM_PYR15 not in info
    xi = MFEM_PYR15_INTERIOR
    infos.append((MFEM_PYR15, "Pyramid 15 (MFEM H1)", 3, 2, 15,
                  info[14][5] + [float(2 * xi[0] - 1 + xi[2]), float(2 * xi[1] - 1 + xi[2]), float(xi[2])]))
    for t, g in sorted(MFEM_POS.items()):  # MFEM's H1Pos pyramids: Gmsh's lattice nodes
        assert t not in info
        infos.append((t, "Pyramid %d (MFEM H1Pos)" % info[g][4], 3, info[g][3], info[g][4], info[g][5]))
    # MFEM's 37- and 77-node pyramids: Gmsh 118's / 119's surface nodes, then
    # the interior ones (Gmsh coordinates of their equispaced positions)
    for t, (g, p) in sorted(MFEM_FUENTES.items()):
        assert t not in info
        ng = info[g][4]
        ref = [c for i in range(ng) for c in info[g][5][3 * i:3 * i + 3]
               if not fuentes_interior(p, lattice("HV_PYRAMID", p, info[g][5][3 * i:3 * i + 3]))]
        for l in fuentes_pyramid.interior(p):
            u, v, w = (Fraction(-c, p) for c in l)
            ref += [float(2 * u * (1 - w) - 1 + w), float(2 * v * (1 - w) - 1 + w), float(w)]
        nn = len(ref) // 3
        assert nn == p ** 3 + 3 * p + 1
        infos.append((t, "Pyramid %d (MFEM H1)" % nn, 3, p, nn, ref))
    # hv__gmsh_find (elements.c) searches the table by bisection
    assert [x[0] for x in infos] == sorted(x[0] for x in infos)
    import vtk
    vcell = vtk.vtkQuadraticPyramid()
    pc = vcell.GetParametricCoords()
    for k in range(13):  # VTK's (r, s, t) = (u, v, w) -> hovalid's lattice, as Gmsh 19's
        r, s_, t_ = (Fraction(pc[3 * k + c]).limit_denominator(2) for c in range(3))
        lk = [int(2 * r * (1 - t_)), int(2 * s_ * (1 - t_)), int(2 * t_)]
        g = info[19][5][3 * VTK_PYR13_PERM[k]:3 * VTK_PYR13_PERM[k] + 3]
        assert lattice("HV_PYRAMID", 2, g) == lk, (k, lk)
    w = sys.stdout.write
    w("/* generated by tools/gen_tables.py from Gmsh %s and VTK %s -- do not edit */\n"
      % (gmsh.__version__, vtk.vtkVersion.GetVTKVersion()))
    w('#include "tables.h"\n\n')
    sup = {}
    import random
    rng = random.Random(1)
    for (t, name, dim, order, nn, ref) in infos:
        if t not in SUPPORTED:
            continue
        shape, p = SUPPORTED[t]
        assert order == p
        ndim = len(ref) // nn
        assert nn <= 125, t  # HV__MAXNODES (tables.h): the callers' node buffers
        if t == MFEM_PYR15:  # the interior node is no lattice point: (-1, -1, -1)
            lat = [lattice(shape, p, ref[i * ndim:(i + 1) * ndim]) for i in range(nn - 1)] + [[-1, -1, -1]]
        elif t in MFEM_FUENTES:  # the interior dofs (i, j, k) / p collapsed: (-i, -j, -k)
            ni = len(fuentes_pyramid.interior(p))
            lat = [lattice(shape, p, ref[i * ndim:(i + 1) * ndim]) for i in range(nn - ni)] + \
                [list(l) for l in fuentes_pyramid.interior(p)]
        else:
            lat = [lattice(shape, p, ref[i * ndim:(i + 1) * ndim]) for i in range(nn)]
        assert len(set(map(tuple, lat))) == nn
        # the control net: its lattice points (rows of A) and, at each, the
        # values of the type's Lagrange basis (V[i][j] = L_j(control point i))
        if shape == "HV_PYRAMID":
            cpl = [[a, b, c] for c in range(p + 1) for b in range(p + 1) for a in range(p + 1)]
        elif t in SERENDIPITY:
            ct = info[SERENDIPITY[t]]
            cpl = [lattice(shape, p, ct[5][i * ndim:(i + 1) * ndim]) for i in range(ct[4])]
        else:
            cpl = lat
        ncp = len(cpl)
        if cpl is lat:
            V = [[Fraction(int(i == j)) for j in range(nn)] for i in range(nn)]
        elif t == MFEM_PYR15:
            nodes = [tuple(Fraction(c, p) for c in l) for l in lat[:-1]] + [MFEM_PYR15_INTERIOR]
            V = [mfem_pyr15_row(l, nodes) for l in cpl]
            mfem_pts = check_mfem_pyr15(nodes, cpl, V, rng)
        elif t in MFEM_FUENTES:
            cp = [Fraction(i, p) for i in range(p + 1)]
            pts = [(Fraction(l[0], p), Fraction(l[1], p), Fraction(l[2], p)) for l in cpl]
            V = fuentes_pyramid.nodal_values(p, [tuple(l) for l in lat], cp, pts, Fraction, Fraction(1))
            # the nodal property, exactly: node j's function is 1 at node j, 0 at the others
            X = [fuentes_pyramid.node_collapsed(p, tuple(l), cp, Fraction(1)) for l in lat]
            VX = fuentes_pyramid.nodal_values(p, [tuple(l) for l in lat], cp, X, Fraction, Fraction(1))
            assert all(VX[i][j] == (1 if i == j else 0) for i in range(nn) for j in range(nn))
            mfem_pts = check_mfem_fuentes(p, [tuple(l) for l in lat], rng)
        elif t in MFEM_POS:
            V = [[mfem_pos_fun(p, lj, [Fraction(c, p) for c in l]) for lj in lat] for l in cpl]
            mfem_pts = check_mfem_pos(t, p, lat, rng)
        elif t == VTK_PYR13:
            V = []
            for l in cpl:
                fv = vtk_pyr13([Fraction(v, p) for v in l])
                row = [Fraction(0)] * nn
                for k in range(nn):
                    row[VTK_PYR13_PERM[k]] = fv[k]
                V.append(row)
        else:
            F = monomials(t, shape, p)
            assert len(F) == nn, (t, len(F))
            vdm = [[f(node_point(shape, p, lat[i])) for f in F] for i in range(nn)]
            C = inverse(vdm)  # L_j = sum_f C[f][j] F_f
            V = []
            for l in cpl:
                x = [Fraction(v, p) for v in l]
                fv = [f(x) for f in F]
                V.append([sum(fv[a] * C[a][j] for a in range(nn)) for j in range(nn)])
        xi = [[Fraction(v, p) for v in l] for l in cpl]
        m = [[bern_cp(shape, p, cpl[j], xi[i]) for j in range(ncp)] for i in range(ncp)]
        binv = inverse(m)
        inv = [[sum(binv[i][a] * V[a][j] for a in range(ncp)) for j in range(nn)] for i in range(ncp)]
        d = 1
        for row in inv:
            for x in row:
                d = lcm(d, x.denominator)
        A = [[int(x * d) for x in row] for row in inv]
        if shape == "HV_PYRAMID":
            # soundness of the division by (1 - w) (elements.c, deriv_build):
            # the top layer of the collapsed net is the apex, exactly
            apex = [i for i, l in enumerate(lat) if l[2] == p]
            assert len(apex) == 1
            for r, l in zip(A, cpl):
                if l[2] == p:
                    assert r == [d if j == apex[0] else 0 for j in range(nn)], (t, l)
        assert max(abs(x) for row in A for x in row) < 2 ** 31
        # check against Gmsh's own shape functions at random points:
        # L_j(x) = (1/d) sum_i A_ij B_i(x)
        pts = []
        while len(pts) < 20:
            g = [rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0, 1)][:dim]
            if shape in ("HV_TRI", "HV_TET", "HV_PRISM"):
                g = [rng.uniform(0, 1) for _ in range(dim)]
                if shape == "HV_PRISM":
                    g[2] = 2 * g[2] - 1
                if sum(g[:2 if shape == "HV_PRISM" else dim]) >= 1:
                    continue
            if shape == "HV_PYRAMID":
                g = [rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0, 0.99)]
                g[0] *= 1 - g[2]
                g[1] *= 1 - g[2]
            pts.append(g)
        flat = [c for g in pts for c in (g + [0, 0, 0])[:3]]
        if t == MFEM_PYR15 or t in MFEM_FUENTES or t in MFEM_POS:  # MFEM's own functions at MFEM's random points
            pts, bf = [], []
            for x, sv in mfem_pts or []:
                g = [2 * x[0] * (1 - x[2]) - 1 + x[2], 2 * x[1] * (1 - x[2]) - 1 + x[2], x[2]]
                pts.append(g)
                bf += sv
        elif t == VTK_PYR13:  # VTK's own functions at the same points
            bf, wk = [0.0] * (len(pts) * nn), [0.0] * nn
            for q, g in enumerate(pts):
                vcell.InterpolationFunctions(to_hovalid(shape, g), wk)
                ex = vtk_pyr13([Fraction(c) for c in to_hovalid(shape, g)])
                for k in range(nn):
                    assert abs(float(ex[k]) - wk[k]) < 1e-12, (k, float(ex[k]), wk[k])
                    bf[q * nn + VTK_PYR13_PERM[k]] = wk[k]
        elif t in GMSH_PRISM_NEW:  # Gmsh cannot evaluate them: the tensor Lagrange functions
            bf = [float(y) for g in pts for y in prism_lagrange(p, lat, [Fraction(c) for c in to_hovalid(shape, g)])]
        else:
            _, bf, _ = gmsh.model.mesh.getBasisFunctions(t, flat, "Lagrange")
        for q, g in enumerate(pts):
            x = [Fraction(v) for v in to_hovalid(shape, g)]
            b = [bern_cp(shape, p, cpl[i], x) for i in range(ncp)]
            for j in range(nn):
                v = float(sum(A[i][j] * b[i] for i in range(ncp)) / d)
                assert abs(v - bf[q * nn + j]) < 1e-9, (t, j, v, bf[q * nn + j])
        w("static const signed char lat_%d[] = {%s};\n" % (t, ",".join(str(v) for l in lat for v in l)))
        if cpl is not lat:
            w("static const signed char cplat_%d[] = {%s};\n" % (t, ",".join(str(v) for l in cpl for v in l)))
        ptr, col, val = [0], [], []
        for row in A:
            for j, x in enumerate(row):
                if x != 0:
                    col.append(j)
                    val.append(x)
            ptr.append(len(col))
        w("static const int conv_ptr_%d[] = {%s};\n" % (t, ",".join(map(str, ptr))))
        w("static const int conv_col_%d[] = {%s};\n" % (t, ",".join(map(str, col))))
        w("static const int conv_val_%d[] = {%s};\n\n" % (t, ",".join(map(str, val))))
        sup[t] = (shape, p, nn, d, ncp, "cplat_%d" % t if cpl is not lat else "lat_%d" % t)
    gmsh.finalize()
    w("const hv__gmsh_type hv__gmsh_types[] = {\n")
    for (t, name, dim, order, nn, ref) in infos:
        if t in sup:
            shape, p, nn, d, ncp, cpn = sup[t]
            w('  {%d, "%s", %d, %d, %d, %s, %d, %d, lat_%d, conv_ptr_%d, conv_col_%d, conv_val_%d, %d, %s},\n'
              % (t, name, dim, order, nn, shape, 2 if t == VTK_PYR13 else 3 if t == MFEM_PYR15 or t in MFEM_FUENTES else 4 if t in MFEM_POS else int(t in SERENDIPITY), d, t, t, t, t, ncp, cpn))
        else:
            w('  {%d, "%s", %d, %d, %d, 0, 0, 0, 0, 0, 0, 0, 0, 0},\n' % (t, name, dim, order, nn))
    w("};\nconst int hv__gmsh_ntypes = %d;\n" % len(infos))


if __name__ == "__main__":
    main()
