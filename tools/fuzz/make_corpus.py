#!/usr/bin/env python3
"""Seed inputs for the libFuzzer harnesses (tools/fuzz/fuzz_*.c), written to
OUT/<harness>/: small files of this repository's tests/data, and files made
here (Gmsh meshes in the four encodings, legacy VTK, MFEM NURBS meshes in both
forms, 2D and 3D, MFEM meshes (one prism per collection of orders 3-4),
Medit meshes (ASCII and binary, both byte orders),
format-detection heads, encoded hv_certify inputs, classic netCDF headers).
`make fuzz-corpus` runs this and merges (libFuzzer -merge=1) the result into
tools/fuzz/corpus/<harness>/, the committed corpus.
Usage: make_corpus.py OUT"""
import math
import os
import shutil
import struct
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
MAXSIZE = 8192  # repository files larger than this are left out (small seeds only)

# ---- Gmsh ----------------------------------------------------------------------

DIM = {15: 0, 1: 1, 8: 1, 2: 2, 3: 2, 9: 2, 10: 2, 21: 2, 4: 3, 5: 3, 6: 3, 11: 3, 90: 3, 91: 3}


def tet10(o, push=0.0):
    x, y, z = o
    v = [(x, y, z), (x + 1, y, z), (x, y + 1, z), (x, y, z + 1)]
    mid = lambda a, b: tuple((p + q) / 2 for p, q in zip(v[a], v[b]))
    e = [mid(0, 1), mid(1, 2), mid(2, 0), mid(3, 0), mid(3, 2), mid(3, 1)]
    e[1] = (e[1][0] - push, e[1][1] - push, e[1][2] - push)  # push the 1-2 node inside
    return v + e


def quad9(o):
    x, y = o
    c = [(x, y), (x + 1, y), (x + 1, y + 1), (x, y + 1)]
    mid = lambda a, b: tuple((p + q) / 2 for p, q in zip(c[a], c[b]))
    return c + [mid(0, 1), mid(1, 2), mid(2, 3), mid(3, 0), (x + 0.5, y + 0.5)]


def tri6(o):
    x, y = o
    return [(x, y), (x + 1, y), (x, y + 1), (x + 0.5, y), (x + 0.5, y + 0.5), (x, y + 0.5)]


class Mesh:
    def __init__(self):
        self.nodes = []  # (tag, x, y, z)
        self.elems = []  # (tag, type, [node tags])

    def add(self, gtype, pts):
        tags = []
        for p in pts:
            p = tuple(p) + (0.0,) * (3 - len(p))
            tag = len(self.nodes) + 1
            self.nodes.append((tag,) + p)
            tags.append(tag)
        self.elems.append((len(self.elems) + 1, gtype, tags))
        return tags

    def ref(self, gtype, tags):
        self.elems.append((len(self.elems) + 1, gtype, list(tags)))


def mesh3d():
    m = Mesh()
    t = m.add(11, tet10((0, 0, 0)))
    m.add(11, tet10((2, 0, 0), push=0.4))  # tangled
    m.add(4, [(4, 0, 0), (5, 0, 0), (4, 1, 0), (4, 0, 1)])
    m.add(5, [(6, 0, 0), (7, 0, 0), (7, 1, 0), (6, 1, 0), (6, 0, 1), (7, 0, 1), (7, 1, 1), (6, 1, 1)])
    m.add(6, [(8, 0, 0), (9, 0, 0), (8, 1, 0), (8, 0, 1), (9, 0, 1), (8, 1, 1)])
    m.ref(2, t[:3])   # a face: lower dimension, skipped
    m.ref(1, t[:2])
    m.ref(15, t[:1])
    return m


def mesh2d():
    m = Mesh()
    m.add(9, tri6((0, 0)))
    m.add(10, quad9((2, 0)))
    m.add(3, [(4, 0), (5, 0), (5, 1), (4, 1)])
    m.add(2, [(6, 0), (6, 1), (7, 0)])  # reversed
    t = m.add(8, [(8, 0), (9, 0), (8.5, 0.2)])
    m.ref(15, t[:1])
    return m


def gmsh_prism_nodes(p):
    """Gmsh's node points of its prism of order p (types 90, 91 for p = 3, 4),
    (u, v, w) in units of 1/p: tools/gen_tables.py's, which needs no Gmsh for
    them (a stand-in module is enough to import it)"""
    import types
    sys.path.insert(0, os.path.join(ROOT, "tools"))
    sys.modules.setdefault("gmsh", types.ModuleType("gmsh"))
    import gen_tables
    return gen_tables.gmsh_prism_monomials(p)


def mesh_prism_ho():
    """one straight P3 prism (type 90) and one P4 (type 91), and a P3 whose
    top-face nodes are pushed below its bottom (tangled), with a triangle face"""
    m = Mesh()
    for k, (gt, p) in enumerate(((90, 3), (91, 4), (90, 3))):
        lat = gmsh_prism_nodes(p)
        pts = [(2 * k + a / p + 0.25 * b / p, b / p, 0.8 * c / p) for a, b, c in lat]
        if k == 2:
            pts = [(x, y, z - 1.2 if i >= 6 and z > 0.7 else z) for i, (x, y, z) in enumerate(pts)]
        t = m.add(gt, pts)
    m.ref(2, t[:3])
    return m


def msh22(m, binary):
    out = [b"$MeshFormat\n2.2 %d 8\n" % binary]
    if binary:
        out.append(struct.pack("<i", 1) + b"\n")
    out.append(b"$EndMeshFormat\n$Nodes\n%d\n" % len(m.nodes))
    for n in m.nodes:
        out.append(struct.pack("<i3d", *n) if binary else b"%d %r %r %r\n" % (n[0], n[1], n[2], n[3]))
    if binary:
        out.append(b"\n")
    out.append(b"$EndNodes\n$Elements\n%d\n" % len(m.elems))
    for tag, gt, nodes in m.elems:
        if binary:
            out.append(struct.pack("<3i", gt, 1, 2) + struct.pack("<%di" % (3 + len(nodes)), tag, 1, 1, *nodes))
        else:
            out.append(("%d %d 2 1 1 " % (tag, gt) + " ".join(map(str, nodes)) + "\n").encode())
    if binary:
        out.append(b"\n")
    out.append(b"$EndElements\n")
    return b"".join(out)


def msh41(m, binary):
    P = lambda fmt, *a: struct.pack("<" + fmt, *a)
    out = [b"$MeshFormat\n4.1 %d 8\n" % binary]
    if binary:
        out.append(P("i", 1) + b"\n")
    out.append(b"$EndMeshFormat\n$Entities\n")
    out.append(P("4Q", 0, 0, 0, 0) + b"\n" if binary else b"0 0 0 0\n")
    out.append(b"$EndEntities\n$Nodes\n")
    nn = len(m.nodes)
    if binary:
        out.append(P("4Q", 1, nn, 1, nn) + P("3iQ", 3, 1, 0, nn))
        out.append(b"".join(P("Q", n[0]) for n in m.nodes) + b"".join(P("3d", *n[1:]) for n in m.nodes) + b"\n")
    else:
        out.append(b"1 %d 1 %d\n3 1 0 %d\n" % (nn, nn, nn))
        out.append(b"".join(b"%d\n" % n[0] for n in m.nodes))
        out.append(b"".join(b"%r %r %r\n" % n[1:] for n in m.nodes))
    out.append(b"$EndNodes\n$Elements\n")
    blocks = {}
    for e in m.elems:
        blocks.setdefault(e[1], []).append(e)
    ne = len(m.elems)
    out.append(P("4Q", len(blocks), ne, 1, ne) if binary else b"%d %d 1 %d\n" % (len(blocks), ne, ne))
    for gt, es in blocks.items():
        if binary:
            out.append(P("3iQ", DIM[gt], 1, gt, len(es)))
            out.append(b"".join(P("%dQ" % (1 + len(n)), tag, *n) for tag, _, n in es))
        else:
            out.append(b"%d 1 %d %d\n" % (DIM[gt], gt, len(es)))
            out.append(b"".join(("%d " % tag + " ".join(map(str, n)) + "\n").encode() for tag, _, n in es))
    if binary:
        out.append(b"\n")
    out.append(b"$EndElements\n")
    return b"".join(out)


# ---- legacy VTK -------------------------------------------------------------------

def vtk_legacy():
    pts = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1), (0.5, 0, 0), (0.5, 0.5, 0), (0, 0.5, 0),
           (0, 0, 0.5), (0.5, 0, 0.5), (0, 0.5, 0.5)]
    # VTK quadratic tet (24): vertices, then edges 01 12 20 03 13 23
    cells = [(24, [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]), (10, [0, 1, 2, 3]), (5, [0, 1, 2]), (3, [0, 1]), (1, [0])]
    s = "# vtk DataFile Version 3.0\nhovalid fuzz seed\nASCII\nDATASET UNSTRUCTURED_GRID\n"
    s += "POINTS %d double\n" % len(pts) + "\n".join("%r %r %r" % p for p in pts) + "\n"
    s += "CELLS %d %d\n" % (len(cells), sum(1 + len(c[1]) for c in cells))
    s += "".join("%d %s\n" % (len(c[1]), " ".join(map(str, c[1]))) for c in cells)
    s += "CELL_TYPES %d\n" % len(cells) + "".join("%d\n" % c[0] for c in cells)
    s += "CELL_DATA %d\nSCALARS id int 1\nLOOKUP_TABLE default\n" % len(cells) + " ".join("0" * len(cells)) + "\n"
    return s.encode()


def vtk_legacy_2d():
    pts = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0.5, 0, 0), (0.5, 0.5, 0), (0, 0.5, 0)]
    s = "# vtk DataFile Version 2.0\nquadratic triangle\nASCII\n\nDATASET UNSTRUCTURED_GRID\n"
    s += "POINTS 6 float\n" + " ".join("%g %g %g" % p for p in pts) + "\n"
    s += "CELLS 2 11\n6 0 1 2 3 4 5\n3 0 2 1\nCELL_TYPES 2\n22\n5\n"
    return s.encode()


def vtu_first_cell(path):
    """an ASCII .vtu of tests/data cut to its first cell and that cell's points
    (which must be the file's first ones, as in tools/make_vtk_testdata.py's
    files): a small seed for the element types of big test files"""
    import re
    with open(path) as f:
        s = f.read()
    arr = r'(<DataArray[^>]*Name="([^"]+)"[^>]*>)([^<]*)'
    vals = {m.group(2): m.group(3).split() for m in re.finditer(arr, s)}
    n = int(vals["offsets"][0])
    assert sorted(int(c) for c in vals["connectivity"][:n]) == list(range(n)), path
    npts = int(re.search(r'NumberOfPoints="(\d+)"', s).group(1))
    ncells = int(re.search(r'NumberOfCells="(\d+)"', s).group(1))

    def cut(m):
        v = m.group(3).split()
        sec = max(("Point", s.rfind("<Point", 0, m.start())), ("Cell", s.rfind("<Cell", 0, m.start())),
                  key=lambda t: t[1])[0]
        if m.group(2) == "connectivity":
            keep = n
        elif sec == "Point":
            keep = len(v) // npts * n
        else:
            keep = len(v) // ncells
        return m.group(1) + "\n" + " ".join(v[:keep]) + "\n"
    s = re.sub(arr, cut, s)
    s = re.sub(r' Range(Min|Max)="[^"]*"', "", s)
    s = re.sub(r"(?s)\s*<InformationKey.*?</InformationKey>", "", s)
    s = s.replace('NumberOfPoints="%d"' % npts, 'NumberOfPoints="%d"' % n)
    s = s.replace('NumberOfCells="%d"' % ncells, 'NumberOfCells="1"')
    return s.encode()


# ---- MFEM meshes (MFEM mesh v1.x, MFEM NC mesh) ------------------------------------

def mfem_prism_one(fec, p, ordering, bad=False):
    """one prism with the FiniteElementSpace fec of order p: its (p+1)^2(p+2)/2
    nodes at the affine image of the lattice (lexicographic, a fastest), which
    is L2's order; the H1 spaces lay dofs out otherwise (vertices, edges, faces,
    interior), so theirs is some other element of the right size"""
    lat = [(a, b, c) for c in range(p + 1) for b in range(p + 1) for a in range(p + 1 - b)]
    pts = [(a / p + 0.3 * b / p, b / p, c / p * (-1 if bad and a + b == 0 and c == p else 1)) for a, b, c in lat]
    s = "MFEM mesh v1.0\n\ndimension\n3\n\nelements\n1\n1 6 0 1 2 3 4 5\n\nboundary\n2\n1 2 0 2 1\n2 2 3 4 5\n\n"
    s += "vertices\n6\n\nnodes\nFiniteElementSpace\nFiniteElementCollection: %s\nVDim: 3\nOrdering: %d\n\n" % (fec, ordering)
    if ordering:
        s += "".join("%.17g %.17g %.17g\n" % q for q in pts)
    else:
        s += "".join("%.17g\n" % q[c] for c in range(3) for q in pts)
    return s.encode()


def mfem_mesh_seeds():
    out = {}
    for p in (3, 4):
        for i, fec in enumerate(("H1_3D_P%d", "H1@U_3D_P%d", "H1Pos_3D_P%d", "H1@c_3D_P%d", "L2_T1_3D_P%d",
                                 "L2_T4_3D_P%d", "L2_T2_3D_P%d")):
            f = fec % p
            out["gen-prism-%s.mesh" % f.replace("@", "")] = mfem_prism_one(f, p, (i + p) % 2)
        out["gen-prism-L2_T4_3D_P%d-bad.mesh" % p] = mfem_prism_one("L2_T4_3D_P%d" % p, p, 1, bad=True)
    return out


# ---- MFEM NURBS ---------------------------------------------------------------------

def kv(order, ncp, knots):
    assert len(knots) == ncp + order + 1
    return "%d %d %s" % (order, ncp, " ".join("%g" % k for k in knots))


def fmt_pts(pts):
    return "\n".join(" ".join("%.17g" % c for c in p) for p in pts)


def annulus_cp(w3d=None, radii=(2, 1)):
    """quarter annulus, radii 2 then 1 (valid; 1 then 2: reversed): degree 2
    around, 1 across (homogeneous x, y[, z], w)"""
    s = math.sqrt(0.5)
    pts = []
    for r in radii:
        for (x, y, w) in ((r, 0, 1), (r, r, s), (0, r, 1)):
            pts.append((x, y, w))
    if w3d is None:
        return [(w * x, w * y, w) for x, y, w in pts]
    return [(w * x, w * y, w * z, w) for z in w3d for x, y, w in pts]


HEAD = "MFEM NURBS mesh v1.0\n\n"


def mfem_patches_2d(full):
    s = HEAD + "dimension\n2\n\n"
    if full:
        s += "elements\n1\n1 3 0 1 2 3\n\nboundary\n4\n1 1 0 1\n1 1 1 2\n1 1 2 3\n1 1 3 0\n\n"
        s += "edges\n4\n0 0 1\n1 1 2\n0 3 2\n1 0 3\n\nvertices\n4\n\n"
    s += "patches\n\n# quarter annulus\nknotvectors\n2\n" + kv(2, 3, [0, 0, 0, 1, 1, 1]) + "\n" + kv(1, 2, [0, 0, 1, 1])
    s += "\n\ndimension\n2\n\ncontrolpoints\n" + fmt_pts(annulus_cp(radii=(2, 1) if full else (1, 2))) + "\n"
    return s.encode()


def mfem_patches_2d_multi():
    # two patches: a wavy degree-3 patch with repeated knots (cartesian form), and a folded one
    U = [0, 0, 0, 0, 0.3, 0.7, 1, 1, 1, 1]
    V = [0, 0, 0.5, 1, 1]
    pts = []
    for j in range(3):
        for i in range(6):
            pts.append((i / 5 + 0.05 * (j % 2), j / 2 + 0.05 * (i % 2), 1 + 0.25 * ((i + j) % 3)))
    s = HEAD + "dimension\n2\n\npatches\n\nknotvectors\n2\n" + kv(3, 6, U) + "\n" + kv(1, 3, V)
    s += "\n\ndimension\n2\n\ncontrolpoints_cartesian\n" + fmt_pts(pts) + "\n"
    folded = [(0, 0, 1), (1, 0, 1), (0.2, 0.2, 1), (0, 1, 1), (1.5, 1.5, 1), (1, 0.1, 1), (0, 2, 1), (1, 2, 1), (2, 2, 1)]
    s += "\nknotvectors\n2\n" + kv(2, 3, [0, 0, 0, 1, 1, 1]) + "\n" + kv(2, 3, [0, 0, 0, 1, 1, 1])
    s += "\n\ndimension\n2\n\ncontrolpoints\n" + fmt_pts(folded) + "\n"
    return s.encode()


def mfem_patches_3d():
    s = HEAD + "dimension\n3\n\npatches\n\nknotvectors\n3\n" + kv(2, 3, [0, 0, 0, 1, 1, 1]) + "\n"
    s += kv(1, 2, [0, 0, 1, 1]) + "\n" + kv(2, 4, [0, 0, 0, 0.5, 1, 1, 1])
    s += "\n\ndimension\n3\n\ncontrolpoints\n" + fmt_pts(annulus_cp([0, 0.4, 0.6, 1])) + "\n"
    return s.encode()


def mfem_topology_2d(two):
    """unit square(s) of degree 2 in the topology form; two: a second element
    to the right whose shared edge runs the other way"""
    if not two:
        elements = ["1 3 0 1 2 3"]
        edges = ["0 0 1", "1 1 2", "0 3 2", "1 0 3"]
        verts = [(0, 0), (1, 0), (1, 1), (0, 1)]
    else:
        elements = ["1 3 0 1 2 3", "1 3 1 4 5 2"]
        edges = ["0 0 1", "1 1 2", "0 3 2", "1 0 3", "0 1 4", "1 4 5", "0 2 5"]
        verts = [(0, 0), (1, 0), (1, 1), (0, 1), (2, 0), (2, 1)]
    kvs = [kv(2, 3, [0, 0, 0, 1, 1, 1]), kv(2, 3, [0, 0, 0, 1, 1, 1])]
    pts, w = list(verts), [1.0] * len(verts)
    for e in edges:  # one interior point per edge, at its middle
        _, a, b = map(int, e.split())
        pts.append(tuple((p + q) / 2 for p, q in zip(verts[a], verts[b])))
        w.append(0.9)
    for el in elements:
        v = [verts[int(t)] for t in el.split()[2:]]
        pts.append(tuple(sum(c) / 4 for c in zip(*v)))
        w.append(1.1)
    s = HEAD + "dimension\n2\n\nelements\n%d\n%s\n\nboundary\n0\n\n" % (len(elements), "\n".join(elements))
    s += "edges\n%d\n%s\n\nvertices\n%d\n\n" % (len(edges), "\n".join(edges), len(verts))
    s += "knotvectors\n%d\n%s\n\nweights\n%s\n\n" % (len(kvs), "\n".join(kvs), "\n".join("%g" % x for x in w))
    s += "FiniteElementSpace\nFiniteElementCollection: NURBS2\nVDim: 2\nOrdering: 1\n\n" + fmt_pts(pts) + "\n"
    return s.encode()


def mfem_topology_3d():
    """a unit cube, degree 1 in u and v and 2 in w (no face interiors), by nodes"""
    verts = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
    edges = [(0, 0, 1), (1, 1, 2), (0, 3, 2), (1, 0, 3), (0, 4, 5), (1, 5, 6), (0, 7, 6), (1, 4, 7),
             (2, 0, 4), (2, 1, 5), (2, 2, 6), (2, 3, 7)]
    kvs = [kv(1, 2, [0, 0, 1, 1]), kv(1, 2, [0, 0, 1, 1]), kv(2, 3, [0, 0, 0, 1, 1, 1])]
    pts, w = list(verts), [1.0] * 8
    for k, a, b in edges:
        if k == 2:
            p = tuple((x + y) / 2 for x, y in zip(verts[a], verts[b]))
            pts.append((p[0] + 0.1, p[1], p[2]))
            w.append(0.8)
    s = HEAD + "dimension\n3\n\nelements\n1\n1 5 0 1 2 3 4 5 6 7\n\nboundary\n1\n1 3 0 1 2 3\n\n"
    s += "edges\n12\n%s\n\nvertices\n8\n\n" % "\n".join("%d %d %d" % e for e in edges)
    s += "knotvectors\n3\n%s\n\nweights\n%s\n\n" % ("\n".join(kvs), "\n".join("%g" % x for x in w))
    # Ordering 0: all x, then all y, then all z
    s += "FiniteElementSpace\nFiniteElementCollection: NURBS2\nVDim: 3\nOrdering: 0\n\n"
    s += "\n".join("%.17g" % p[c] for c in range(3) for p in pts) + "\n"
    return s.encode()


# ---- Medit ----------------------------------------------------------------------

def medit_seeds():
    """one P2 tetrahedron and a triangle (tools/make_bad_medit.py's good file) in
    ASCII versions 1-4 and binary versions 1-4, both byte orders, with and without
    an Ordering table; a BezierBasis file; the small files of tests/data/medit"""
    sys.path.insert(0, os.path.join(ROOT, "tools"))
    import make_bad_medit as mb
    out = {}
    for ver in (1, 2, 3, 4):
        out["gen-v%d.mesh" % ver] = mb.ascii(ver=ver).encode()
        for big in (0, 1):
            out["gen-v%d-%s.meshb" % (ver, "be" if big else "le")] = mb.binary(ver=ver, big=bool(big))
    out["gen-ordering.mesh"] = mb.ascii(ordering=mb.ORD[::-1]).encode()
    out["gen-ordering-v4-be.meshb"] = mb.binary(ver=4, big=True, ordering=mb.ORD[::-1])
    out["gen-ordering-v2-le.meshb"] = mb.binary(ver=2, ordering=mb.ORD)
    out["gen-bezier-2d.mesh"] = (b"MeshVersionFormatted 2\nDimension 2\nBezierBasis\n1\nVertices\n6\n"
                                 b"0 0 0\n1 0 0\n0 1 0\n0.5 -0.1 0\n0.6 0.6 0\n0 0.5 0\n"
                                 b"TrianglesP2\n1\n1 2 3 4 5 6 0\nQuadrilaterals\n1\n1 2 5 3 0\n"
                                 b"Edges\n1\n1 2 0\nCorners\n1\n1\n# a comment\nEnd\n")
    return out


# ---- hv_certify inputs (the layout of fuzz_certify.c) -----------------------------

NTYPES = 21


def certify_seeds():
    out = []
    for ti in range(NTYPES):
        for kind in (0, 1, 2):
            for mode in range(8):
                if (ti + kind + mode) % 3 and mode not in (1, 2):
                    continue  # every type with modes 1 and 2, a third of the rest
                wmode = (ti + mode) % 4
                v = kind | mode << 2 | wmode << 6
                body = bytes((37 * i + 11 * ti + mode) % 256 for i in range(48 if mode in (0, 6, 7) else 24))
                out.append(bytes([ti, v, 0, 0, 3]) + body)
    out.append(bytes([1, 2 | 3 << 2, 0x81, 0xC5, 250]) + bytes(range(64)))  # scaled, shifted, specials
    out.append(bytes([3, 3]))  # Lagrange with weights
    return out


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    dirs = {h: os.path.join(out, h) for h in ("msh", "vtk", "mfem", "mfem_mesh", "detect", "certify", "exodus", "cgns", "medit", "exodus_header")}
    for d in dirs.values():
        shutil.rmtree(d, ignore_errors=True)
        os.makedirs(d)

    def put(h, name, data):
        with open(os.path.join(dirs[h], name), "wb") as f:
            f.write(data)

    def copy(h, path, maxsize=MAXSIZE):
        if os.path.getsize(path) <= maxsize:
            shutil.copy(path, os.path.join(dirs[h], os.path.basename(path)))

    data = os.path.join(ROOT, "tests", "data")
    for d in (data, os.path.join(data, "bad"), os.path.join(data, "vtk")):
        for f in sorted(os.listdir(d)):
            p = os.path.join(d, f)
            h = {".msh": "msh", ".vtu": "vtk", ".vtk": "vtk", ".mesh": "mfem"}.get(os.path.splitext(f)[1])
            if h:
                copy(h, p)
                copy("detect", p) if os.path.getsize(p) <= 1024 else None
    # files of the library readers (written by libexodusii / libcgns: HDF5 files
    # are never small, so these seeds may be larger)
    for d in (os.path.join(data, "exodus"), os.path.join(data, "cgns"), os.path.join(data, "bad")):
        for f in sorted(os.listdir(d)):
            h = {".e": "exodus", ".cgns": "cgns"}.get(os.path.splitext(f)[1])
            if h:
                copy(h, os.path.join(d, f), 65536)
    # exodus_header: the classic netCDF files without their "CDF" (the harness
    # puts it back), also with the version byte of the other two classic forms
    for d in (os.path.join(data, "exodus"), os.path.join(data, "bad")):
        for f in sorted(os.listdir(d)):
            if f.endswith(".e"):
                with open(os.path.join(d, f), "rb") as fh:
                    b = fh.read()
                if b[:3] == b"CDF" and len(b) <= 65536:
                    put("exodus_header", f, b[3:])
                    if f == "exo-ok.e":
                        for v in (1, 5):
                            put("exodus_header", "exo-ok-v%d" % v, bytes([v]) + b[4:])
    for name, m in (("gen3d", mesh3d()), ("gen2d", mesh2d())):
        for b in (0, 1):
            put("msh", "%s-v22-%s.msh" % (name, "bin" if b else "ascii"), msh22(m, b))
            put("msh", "%s-v41-%s.msh" % (name, "bin" if b else "ascii"), msh41(m, b))
    put("msh", "gen2d-v22-crlf.msh", msh22(mesh2d(), 0).replace(b"\n", b"\r\n"))
    put("vtk", "gen-legacy-3d.vtk", vtk_legacy())
    put("vtk", "gen-legacy-2d.vtk", vtk_legacy_2d())
    mf = {"patches-2d.mesh": mfem_patches_2d(False), "patches-2d-full.mesh": mfem_patches_2d(True),
          "patches-2d-multi.mesh": mfem_patches_2d_multi(), "patches-3d.mesh": mfem_patches_3d(),
          "topology-2d.mesh": mfem_topology_2d(False), "topology-2d-two.mesh": mfem_topology_2d(True),
          "topology-3d.mesh": mfem_topology_3d()}
    for n, b in mf.items():
        put("mfem", n, b)
        put("detect", n, b[:64])
    heads = [b"CDF\x01\0\0\0\0", b"CDF\x02", b"\x89HDF\r\n\x1a\n\0\0", b"\x1f\x8b\x08\0", b"PK\x03\x04\x14\0",
             b"\xEF\xBB\xBF\r\n  $MeshFormat\n", b"MFEM mesh v1.0\n", b"MFEM NURBS NC-patch mesh\n",
             b"# vtk DataFile Version 3.0\n", b"<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\">",
             b"<?xml version=\"1.0\"?>\n<Xdmf>", b"MeshVersionFormatted 2\n", b"\x01\0\0\0\x02\0\0\0",
             b"\0\0\0\x01\0\0\0\x02", b"$NOD\n", b""]
    for i, h in enumerate(heads):
        put("detect", "head-%02d" % i, h)
    # mfem_mesh: the MFEM meshes (not NURBS) of tests/data and its subdirectories,
    # small ones, and up to 16 kB those of the legacy non-conforming form,
    # pyramids and prisms of orders 3-4 (their smallest files)
    for d, _, files in sorted(os.walk(data)):
        for f in sorted(files):
            p = os.path.join(d, f)
            with open(p, "rb") as fh:
                head = fh.read(16)
            if head.startswith(b"MFEM mesh v1") or head.startswith(b"MFEM NC mesh"):
                new = "legacy" in p or "pyr" in f or "prism-p3" in f or "prism-p4" in f or "-nc" in f
                if os.path.getsize(p) <= (16384 if new else MAXSIZE):
                    rel = os.path.relpath(p, data).replace(os.sep, "-")
                    shutil.copy(p, os.path.join(dirs["mfem_mesh"], rel))
    for n, b in mfem_mesh_seeds().items():
        put("mfem_mesh", n, b)
    # msh: prisms of orders 3-4 (types 90, 91) in the four encodings
    for b in (0, 1):
        put("msh", "gen-prism-ho-v22-%s.msh" % ("bin" if b else "ascii"), msh22(mesh_prism_ho(), b))
        put("msh", "gen-prism-ho-v41-%s.msh" % ("bin" if b else "ascii"), msh41(mesh_prism_ho(), b))
    # vtk: the wedges of orders 3-4 cut to one cell
    for kind in ("lagrange", "bezier"):
        for p in (3, 4):
            f = "%s-wedge-p%d-ascii.vtu" % (kind, p)
            put("vtk", "cut-" + f, vtu_first_cell(os.path.join(data, "vtk", f)))
    for n, b in medit_seeds().items():
        put("medit", n, b)
    md = os.path.join(data, "medit")
    for d in (md, os.path.join(md, "real"), os.path.join(data, "bad")):
        for f in sorted(os.listdir(d)):
            if os.path.splitext(f)[1] in (".mesh", ".meshb") and (d != os.path.join(data, "bad") or "medit" in f):
                copy("medit", os.path.join(d, f), 10000)
    for i, s in enumerate(certify_seeds()):
        put("certify", "seed-%03d" % i, s)


if __name__ == "__main__":
    main()
