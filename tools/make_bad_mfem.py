#!/usr/bin/env python3
"""MFEM NURBS test files of hovalid's MFEM reader (Python standard library only).

  python3 tools/make_bad_mfem.py            writes the small files into tests/data
                                            (homogeneous patches) and tests/data/bad
                                            (hostile files, listed in mfem_errors.txt)
  python3 tools/make_bad_mfem.py --grid N OUT
                                            an N x N topology-form grid of biquadratic
                                            elements (N = 50: about 390 KB; the reader
                                            used to take O(elements^2) time on it)
  python3 tools/make_bad_mfem.py --long N OUT
                                            one patch of N - 2 spans (extraction used to be
                                            quadratic: N = 20000, 490 KB, took 19 s)
  python3 tools/make_bad_mfem.py --grid3 N OUT
                                            an N x N x N topology-form grid of triquadratic
                                            hexahedra (every edge, face and element has an
                                            interior point; N = 20: 2.6 MB)
  python3 tools/make_bad_mfem.py --ncgrid N OUT
                                            N copies of the NC-patch mesh NC2 side by side
                                            (3N patches, N master edges; N = 5000: 2 MB)
  python3 tools/make_bad_mfem.py --big DIR  a hostile file too large to commit (600 KB of
                                            knots claiming 10^15 control points)
"""
import os
import sys

HEAD = "MFEM NURBS mesh v1.0\n"


def patch_file(kvs, points, kind="controlpoints", dim=2):
    """a 'patches' form file with one patch: kvs = [(order, ncp, knots)], points = rows"""
    out = [HEAD, "\ndimension\n%d\n" % dim]
    if dim == 2:
        out.append("\nelements\n1\n1 3 0 1 2 3\n\nboundary\n0\n\nedges\n4\n0 0 1\n0 3 2\n1 0 3\n1 1 2\n\nvertices\n4\n")
    else:
        out.append("\nelements\n1\n1 5 0 1 2 3 4 5 6 7\n\nboundary\n0\n\nvertices\n8\n")
    out.append("\npatches\n\nknotvectors\n%d\n" % len(kvs))
    for o, n, k in kvs:
        out.append("%d %d %s\n" % (o, n, " ".join(k)))
    out.append("\ndimension\n%d\n\n%s\n" % (dim, kind))
    out.extend(" ".join(r) + "\n" for r in points)
    return "".join(out)


def grid(n, m, deg=2, weight=None, bad=None):
    """topology form: n x m elements of degree deg on [0, n] x [0, m], one span each.
    weight(i, j) gives the weight of dof at grid position (i, j) (units of 1/deg)."""
    V = lambda i, j: i + (n + 1) * j
    elems = [(V(i, j), V(i + 1, j), V(i + 1, j + 1), V(i, j + 1)) for j in range(m) for i in range(n)]
    edges = []  # (kv, a, b): u-edges use kv 0, v-edges kv 1
    for j in range(m + 1):
        for i in range(n):
            edges.append((0, V(i, j), V(i + 1, j)))
    for j in range(m):
        for i in range(n + 1):
            edges.append((1, V(i, j), V(i, j + 1)))
    # dofs: vertices, then edge interiors (from the lower vertex), then element interiors
    pos = [((k % (n + 1)) * deg, (k // (n + 1)) * deg) for k in range((n + 1) * (m + 1))]
    for kv, a, b in edges:
        (ax, ay), (bx, by) = pos[a], pos[b]
        lo, hi = ((ax, ay), (bx, by)) if a < b else ((bx, by), (ax, ay))
        for q in range(1, deg):
            pos.append((lo[0] + (hi[0] - lo[0]) * q // deg, lo[1] + (hi[1] - lo[1]) * q // deg))
    for j in range(m):
        for i in range(n):
            for b in range(1, deg):
                for a in range(1, deg):
                    pos.append((i * deg + a, j * deg + b))
    knots = " ".join(["0"] * (deg + 1) + ["1"] * (deg + 1))
    out = [HEAD, "\ndimension\n2\n\nelements\n%d\n" % len(elems)]
    out.extend("1 3 %d %d %d %d\n" % e for e in elems)
    out.append("\nboundary\n0\n\nedges\n%d\n" % len(edges))
    out.extend("%d %d %d\n" % e for e in edges)
    out.append("\nvertices\n%d\n\nknotvectors\n2\n%d %d %s\n%d %d %s\n" % ((n + 1) * (m + 1), deg, deg + 1, knots, deg, deg + 1, knots))
    out.append("\nweights\n")
    out.extend("%s\n" % (weight(x, y) if weight else "1") for x, y in pos)
    out.append("\nFiniteElementSpace\nFiniteElementCollection: NURBS%d\nVDim: 2\nOrdering: 1\n\n" % deg)
    out.extend("%g %g\n" % (x / deg, y / deg) for x, y in pos)
    return "".join(out)


# MFEM's hexahedron: corners as (i, j, k) offsets, and the corners of its faces
HEX = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
HEX_FACES = [(3, 2, 1, 0), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7), (4, 5, 6, 7)]


def grid3(n, deg=2, head=HEAD, extra=""):
    """topology form: n^3 hexahedra of degree deg on [0, n]^3, one span each,
    numbered as MFEM's NURBSExtension does: vertices, edge interiors (from the
    lower vertex), face interiors (faces in order of first appearance, points
    from the first element's corner w0 toward w1 fastest, then toward w3),
    element interiors.  extra: text put after 'knotvectors' (v1.1 sections)."""
    V = lambda i, j, k: i + (n + 1) * (j + (n + 1) * k)
    elems = []
    for k in range(n):
        for j in range(n):
            for i in range(n):
                elems.append([V(i + a, j + b, k + c) for a, b, c in HEX])
    P = [((v % (n + 1)) * deg, (v // (n + 1) % (n + 1)) * deg, (v // (n + 1) ** 2) * deg) for v in range((n + 1) ** 3)]
    pos = list(P)
    edges = []
    for a in range(3):
        for k in range(n + (a != 2)):
            for j in range(n + (a != 1)):
                for i in range(n + (a != 0)):
                    g = [i, j, k]
                    g[a] += 1
                    edges.append((a, V(i, j, k), V(*g)))
    for _, a, b in edges:  # a < b
        for q in range(1, deg):
            pos.append(tuple(P[a][c] + (P[b][c] - P[a][c]) * q // deg for c in range(3)))
    seen = set()
    for e in elems:
        for f in HEX_FACES:
            w = [e[c] for c in f]
            key = tuple(sorted(w))
            if key in seen:
                continue
            seen.add(key)
            for b in range(1, deg):
                for a in range(1, deg):
                    pos.append(tuple(P[w[0]][c] + (P[w[1]][c] - P[w[0]][c]) * a // deg + (P[w[3]][c] - P[w[0]][c]) * b // deg
                                     for c in range(3)))
    for e in elems:
        o = P[e[0]]
        for c3 in range(1, deg):
            for b in range(1, deg):
                for a in range(1, deg):
                    pos.append((o[0] + a, o[1] + b, o[2] + c3))
    knots = " ".join(["0"] * (deg + 1) + ["1"] * (deg + 1))
    out = [head, "\ndimension\n3\n\nelements\n%d\n" % len(elems)]
    out.extend("1 5 %s\n" % " ".join(map(str, e)) for e in elems)
    out.append("\nboundary\n0\n\nedges\n%d\n" % len(edges))
    out.extend("%d %d %d\n" % e for e in edges)
    out.append("\nvertices\n%d\n\nknotvectors\n3\n" % len(P))
    out.extend("%d %d %s\n" % (deg, deg + 1, knots) for _ in range(3))
    out.append(extra)
    out.append("\nweights\n")
    out.extend("1\n" for _ in pos)
    out.append("\nFiniteElementSpace\nFiniteElementCollection: NURBS%d\nVDim: 3\nOrdering: 1\n\n" % deg)
    out.extend("%g %g %g\n" % (x / deg, y / deg, z / deg) for x, y, z in pos)
    return "".join(out)


# the degree 1x1 patch (0,0,1), (1,3,3), (-3,-9,3), (-3,1,1) in homogeneous form:
# P00, P10 = (1/3, 1), P01 = (-1, -3) on y = 3x, J(0,0) = 0 exactly (invalid;
# hovalid said valid after rounding 1/3).  (0,0,1), (1,3,5), (-3,-9,7), (-3,1,1)
# is collinear too; one ulp more on w y of P10 (3 -> 3.0000000000000004) makes
# it valid (hovalid said invalid after rounding 1/5 up)
KV11 = [(1, 2, ["0", "0", "1", "1"])] * 2
COLLINEAR = [["0", "0", "1"], ["1", "3", "3"], ["-3", "-9", "3"], ["-3", "1", "1"]]
ULP = [["0", "0", "1"], ["1", repr(float.fromhex("0x1.8000000000001p+1")), "5"], ["-3", "-9", "7"], ["-3", "1", "1"]]


# an NC-patch mesh (order 1): patch 0 5 6 1 is [0,1] x [0,2] in two spans along
# its edge 1-6, where patches 1 2 4 3 and 3 4 7 6 meet it (hanging vertex 3);
# checked with PyMFEM 4.10 (9 degrees of freedom: the vertices and the
# interior point of edge 0-5; MFEM's edge order; spans 4, all valid)
NC2 = """MFEM NURBS NC-patch mesh v1.0
dimension
2

# rank attr geom ref_type nodes/children
elements
3
0 1 3 0 0 1 6 5
0 1 3 0 1 2 4 3
0 1 3 0 3 4 7 6

boundary
0

vertex_to_knotspan
1
3 1 1 6

coordinates
8
2
0 0
1 0
2 0
1 1
2 1
0 2
1 2
2 2

edges
11
0 0 1
1 1 6
0 5 6
1 0 5
0 1 2
2 2 4
0 3 4
2 1 3
2 4 7
0 6 7
2 3 6

knotvectors
3
1 2 0 0 1 1
1 3 0 0 0.5 1 1
1 2 0 0 1 1

spacing
0

weights
1 1 1 1 1 1 1 1 1

FiniteElementSpace
FiniteElementCollection: NURBS1
VDim: 2
Ordering: 1

0 0
1 0
2 0
1 1
2 1
0 2
1 2
2 2
0 1
mfem_mesh_end
"""


def section_span(text, name):
    """start and end of section `name` (its header line to the next blank line)"""
    a = text.index("\n" + name + "\n") + 1
    b = text.index("\n\n", a)
    return a, b + 1


def replace_section(text, name, new):
    a, b = section_span(text, name)
    return text[:a] + new + text[b:]


def line_of(text, needle, nth=1):
    pos = -1
    for _ in range(nth):
        pos = text.index(needle, pos + 1)
    return text.count("\n", 0, pos) + 1


def bad_files():
    """(name, content, message) of every hostile file"""
    files = []
    ok = grid(1, 1)  # a valid biquadratic square, topology form
    # a repeated section: the second one is an error naming its line
    for sec in ["elements", "edges", "knotvectors", "weights", "FiniteElementSpace", "boundary", "vertices"]:
        a, b = section_span(ok, sec)
        t = ok + "\n" + ok[a:b]
        files.append(("mfem-repeat-%s.mesh" % sec.lower(), t,
                      "%d: section '%s' repeated (first at line %d)" % (line_of(t, "\n" + sec + "\n", 2) + 1, sec, line_of(t, "\n" + sec + "\n") + 1)))
    # dimension 2, elements read with 4 vertices, then dimension 3 (used to read 8 per element)
    t = ok.replace("\nboundary\n", "\ndimension\n3\n\nboundary\n", 1)
    files.append(("mfem-dimension-twice.mesh", t, "%d: section 'dimension' repeated (first at line 3)" % (line_of(t, "\ndimension\n3") + 1)))
    p = patch_file(KV11, COLLINEAR)
    t = p + "\npatches\n" + p[p.index("knotvectors"):]
    files.append(("mfem-repeat-patches.mesh", t, "%d: section 'patches' repeated" % (line_of(t, "\npatches\n", 2) + 1)))
    # claimed sizes beyond the bytes left
    kv = ["0"] * 1000 + ["1"] * 2  # order 1, 1000 control points (interior knots checked later)
    t = patch_file([(1, 1000, kv)] * 3, [], dim=3)
    files.append(("mfem-patch-claims.mesh", t, "%d: 1000000000 control points claimed, but the" % line_of(t, "controlpoints")))
    t = ok.replace("elements\n1\n", "elements\n100000000\n", 1)
    files.append(("mfem-elements-claims.mesh", t, "7: 100000000 elements claimed"))
    t = ok.replace("edges\n4\n", "edges\n4000000000\n", 1)
    files.append(("mfem-edges-claims.mesh", t, "%d: 4000000000 edges claimed" % (line_of(t, "\nedges\n") + 2)))
    t = ok.replace("knotvectors\n2\n", "knotvectors\n99999\n", 1)
    files.append(("mfem-knotvectors-claims.mesh", t, "%d: 99999 knot vectors claimed" % (line_of(t, "\nknotvectors\n") + 2)))
    t = ok.replace("boundary\n0\n", "boundary\n123456789\n", 1)
    files.append(("mfem-boundary-claims.mesh", t, "%d: 123456789 boundary elements claimed" % (line_of(t, "\nboundary\n") + 2)))
    a, b = section_span(ok, "FiniteElementSpace")
    t = ok[:a] + "FiniteElementSpace\nFiniteElementCollection: NURBS2\nVDim: 2\nOrdering: 1\n\n0 0\n"
    files.append(("mfem-fes-truncated.mesh", t, "%d: 9 coordinates (one point per weight) claimed" % line_of(t, "Ordering: 1")))
    # a topology element on a knot vector of 10000 control points per direction:
    # 10^8 points were allocated (3.2 GB) before the degrees of freedom were counted
    kvb = " ".join(["0"] * 10000 + ["1"] * 2)
    t = replace_section(ok, "knotvectors", "knotvectors\n1\n1 10000 %s\n" % kvb)
    t = replace_section(t, "edges", "edges\n4\n0 0 1\n0 2 3\n0 0 2\n0 1 3\n")
    files.append(("mfem-topology-claims.mesh", t, "%d: the vertices and edges need 39996 degrees of freedom, the weights give 9" % (line_of(t, "\nedges\n") + 1)))
    # one element repeated: every copy used to get its own 996 control points
    n = 498
    kvl = " ".join(["0"] * 3 + [str(q) for q in range(1, n - 2)] + [str(n - 2)] * 3)
    t = replace_section(ok, "knotvectors", "knotvectors\n2\n2 %d %s\n1 2 0 0 1 1\n" % (n, kvl))
    nd = 4 + 2 * (n - 2)  # vertices and the interiors of the two long edges
    t = replace_section(t, "weights", "weights\n" + "1\n" * nd)
    a = t.index("Ordering: 1\n\n") + len("Ordering: 1\n\n")
    t = t[:a] + "".join("%d 0\n" % (q % 7) for q in range(nd))
    t = replace_section(t, "elements", "elements\n30\n" + "1 3 0 1 3 2\n" * 30)
    limit, k = 8 * nd + 4 * 30, 0
    while 2 * n * (k + 1) <= limit:
        k += 1
    files.append(("mfem-repeated-element.mesh", t, "%d: element %d: the elements hold more than %d control points in all" % (line_of(t, "\nelements\n") + 3 + k, k, limit)))
    # counts, indices and numbers out of range
    files.append(("mfem-negative-count.mesh", ok.replace("elements\n1\n", "elements\n-1\n", 1), "7: bad element count -1"))
    files.append(("mfem-knot-order.mesh", ok.replace("knotvectors\n2\n2 3", "knotvectors\n2\n1000000 3", 1),
                  "%d: knot vector order 1000000: hovalid supports 1..4" % (line_of(ok, "\nknotvectors\n") + 3)))
    t = ok.replace("edges\n4\n0 0 1\n", "edges\n4\n0 0 77\n", 1)
    files.append(("mfem-edge-vertex.mesh", t, "%d: edge 0: vertices 0 and 77 (there are 4 vertices)" % (line_of(t, "\nedges\n") + 1)))
    t = ok.replace("edges\n4\n0 0 1\n", "edges\n4\n0 0 99999999999999999999\n", 1)
    files.append(("mfem-edge-overflow.mesh", t, "%d: expected a vertex index (an integer), found '99999999999999999999'" % (line_of(t, "\nedges\n") + 3)))
    t = ok.replace("edges\n4\n0 0 1\n0 2 3\n", "edges\n4\n0 0 1\n0 1 0\n", 1)
    files.append(("mfem-duplicate-edge.mesh", t, "%d: edge 1 joins the same vertices as edge 0" % (line_of(t, "\nedges\n") + 1)))
    t = ok.replace("1 3 0 1 3 2\n", "1 3 0 1 3 9\n", 1)
    files.append(("mfem-element-vertex.mesh", t, "8: element 0: vertex 9 does not exist (there are 4)"))
    t = ok.replace("2 3 0 0 0 1 1 1\n", "2 3 0 0 0 nan 1 1\n", 1)
    files.append(("mfem-nan-knot.mesh", t, "%d: knot 4 of 6 (order 2, 3 control points) 'nan' is not a finite number" % (line_of(ok, "\nknotvectors\n") + 3)))
    a = ok.index("weights\n") + len("weights\n")
    t = ok[:a] + "1e999\n" + ok[a + 2:]
    files.append(("mfem-inf-weight.mesh", t, "%d: a weight '1e999' is not a finite number" % (line_of(ok, "weights\n") + 1)))
    a = ok.index("Ordering: 1\n\n") + len("Ordering: 1\n\n")
    t = ok[:a] + "inf" + ok[a + 1:]
    files.append(("mfem-inf-coordinate.mesh", t, "%d: a control point coordinate 'inf' is not a finite number" % line_of(t, "inf 0")))
    t = ok.replace("Ordering: 1", "Ordering: 7")
    files.append(("mfem-ordering.mesh", t, "%d: the ordering 7 is out of range (0..1)" % line_of(t, "Ordering: 7")))
    a, b = section_span(ok, "FiniteElementSpace")
    files.append(("mfem-missing-section.mesh", ok[:a], "mfem-missing-section.mesh: incomplete NURBS mesh"))
    t = ok[:ok.index("Ordering: 1\n\n") + 13 + 40]
    files.append(("mfem-truncated.mesh", t, "%d: unexpected end of file: expected a control point coordinate" % (t.count("\n") + 1)))
    files.append(("mfem-version.mesh", "MFEM NURBS mesh v1.2\n" + ok[len(HEAD):], "mfem-version.mesh:1: unsupported MFEM NURBS format"))
    # MFEM's non-conforming patches: refused, saying why
    files.extend(nc_files())
    # v1.1: spacing formulas (read, checked, unused)
    v11 = "MFEM NURBS mesh v1.1\n" + ok[len(HEAD):]
    files.append(("mfem-v11-no-spacing.mesh", v11, "mfem-v11-no-spacing.mesh: an 'MFEM NURBS mesh v1.1' topology form needs a 'spacing' section"))
    sp = lambda body: v11.replace("\nweights\n", "\nspacing\n%s\n\nweights\n" % body, 1)
    t = sp("1\n0 1 1000000000 0")
    files.append(("mfem-v11-spacing-claims.mesh", t, "%d: 1000000000 spacing parameters claimed, but the" % (line_of(t, "\nspacing\n") + 3)))
    t = sp("99999999999")
    files.append(("mfem-v11-spacing-count.mesh", t, "%d: 99999999999 spacing formulas claimed" % (line_of(t, "\nspacing\n") + 2)))
    t = sp("1\n5 1 0 0")
    files.append(("mfem-v11-spacing-kv.mesh", t, "%d: a knot vector index 5 is out of range (0..1)" % (line_of(t, "\nspacing\n") + 3)))
    t = sp("1\n0 9 0 0")
    files.append(("mfem-v11-spacing-type.mesh", t, "%d: a spacing type 9 is out of range (0..7)" % (line_of(t, "\nspacing\n") + 3)))
    t = sp("1\n0 1 1 1\n3 nan")
    files.append(("mfem-v11-spacing-nan.mesh", t, "%d: a real spacing parameter 'nan' is not a finite number" % (line_of(t, "\nspacing\n") + 4)))
    t = ok.replace("\nweights\n", "\nspacing\n0\n\nweights\n", 1)
    files.append(("mfem-v10-spacing.mesh", t, "%d: section 'spacing' belongs to 'MFEM NURBS mesh v1.1' (this file says v1.0)" % (line_of(t, "\nspacing\n") + 1)))
    t = v11.replace("\nknotvectors\n", "\nspacing\n0\n\nknotvectors\n", 1)
    files.append(("mfem-v11-spacing-early.mesh", t, "%d: section 'spacing' before 'knotvectors'" % (line_of(t, "\nspacing\n") + 1)))
    t = sp("0\n\nrefinements\n2 0")
    files.append(("mfem-v11-refinements.mesh", t, "%d: a refinement factor 0 is out of range" % (line_of(t, "\nrefinements\n") + 2)))
    t = sp("0\n\nknotvector_refinements\n2000000000 1")
    files.append(("mfem-v11-kvref-claims.mesh", t, "%d: 2000000000 refinement factors claimed" % (line_of(t, "\nknotvector_refinements\n") + 2)))
    # 3D topology form: faces
    ok3 = grid3(1, deg=1)  # one trilinear cube, no interior points
    e0 = "1 5 0 1 3 2 4 5 7 6\n"  # vertex i + 2 j + 4 k
    t = ok3.replace("elements\n1\n" + e0, "elements\n3\n" + e0 * 3, 1)
    files.append(("mfem-face-three.mesh", t, "%d: element 2: face 2 3 1 0 belongs to more than two elements" % (line_of(t, "\nelements\n") + 5)))
    t = ok3.replace(e0, "1 5 0 1 3 2 4 5 7 0\n", 1)
    files.append(("mfem-vertex-twice.mesh", t, "%d: element 0: vertex 0 appears twice" % (line_of(t, "\nelements\n") + 3)))

    def two(second, more_edges, nv):
        """ok3 and a second trilinear element, its extra edges and vertex count"""
        u = ok3.replace("elements\n1\n" + e0, "elements\n2\n" + e0 + second + "\n", 1)
        a, b = section_span(u, "edges")
        old = u[a:b].split("\n")[2:-1]
        u = u[:a] + "edges\n%d\n" % (len(old) + len(more_edges)) + "".join(r + "\n" for r in old) + "".join("0 %d %d\n" % q for q in more_edges) + u[b:]
        u = u.replace("\nvertices\n8\n", "\nvertices\n%d\n" % nv, 1)
        u = replace_section(u, "weights", "weights\n" + "1\n" * nv)
        a = u.index("Ordering: 1\n\n") + len("Ordering: 1\n\n")
        return u[:a] + "".join("%d %d %d\n" % (q % 2, q // 2 % 2, q // 4) for q in range(nv))
    # the bottom face's vertices in another quadrilateral (0 3 1 2 around it, not 0 1 3 2)
    t = two("1 5 0 3 1 2 8 9 10 11", [(0, 3), (1, 2), (8, 9), (9, 10), (11, 10), (8, 11), (0, 8), (3, 9), (1, 10), (2, 11)], 12)
    files.append(("mfem-face-twisted.mesh", t, "%d: element 1: its face 2 1 3 0 is not the quadrilateral 2 3 1 0 of element 0" % (line_of(t, "\nelements\n") + 4)))
    # a face with the three lowest vertices of another and a different fourth
    t = two("1 5 0 1 8 2 9 10 11 12", [(1, 8), (2, 8), (9, 10), (10, 11), (12, 11), (9, 12), (0, 9), (1, 10), (8, 11), (2, 12)], 13)
    files.append(("mfem-face-three-vertices.mesh", t, "%d: element 1: face 2 8 1 0 shares three vertices with face 2 3 1 0 of element 0" % (line_of(t, "\nelements\n") + 4)))
    # the degrees of freedom and the weights disagree
    t = grid3(1)
    t = t.replace("\nweights\n", "\nweights\n1\n", 1) + "0 0 0\n"
    files.append(("mfem-dof-count.mesh", t, "mfem-dof-count.mesh: the mesh has 27 degrees of freedom, the weights give 28"))
    # faces of 298 x 298 interior points, 2392 degrees of freedom given (enough for the edges)
    n = 300
    kvl = " ".join(["0"] * 2 + [str(q) for q in range(1, n - 1)] + [str(n - 1)] * 2)
    t = replace_section(ok3, "knotvectors", "knotvectors\n2\n1 %d %s\n1 2 0 0 1 1\n" % (n, kvl))
    a, b = section_span(t, "edges")
    rows = t[a:b].split("\n")[2:-1]
    rows = [("1" if r.split()[1:] in (["0", "4"], ["1", "5"], ["2", "6"], ["3", "7"]) else "0") + r[1:] for r in rows]
    t = t[:a] + "edges\n%d\n" % len(rows) + "".join(r + "\n" for r in rows) + t[b:]
    nd = 8 + 8 * (n - 2)
    t = replace_section(t, "weights", "weights\n" + "1\n" * nd)
    a = t.index("Ordering: 1\n\n") + len("Ordering: 1\n\n")
    t = t[:a] + "".join("%d 0 0\n" % (q % 7) for q in range(nd))
    files.append(("mfem-face-claims.mesh", t, "%d: element 0: the interior points of its faces go beyond the %d degrees of freedom given" % (line_of(t, "\nelements\n") + 3, nd)))
    files.append(("mfem-nodim.mesh", HEAD + "\nboundary\n0\n", "mfem-nodim.mesh: no 'dimension' section"))
    t = patch_file(KV11, [["0", "0", "1"], ["1", "3", "3"], ["-3", "-9", "3"], ["-3", "1", "nan"]])
    files.append(("mfem-nan-patch-weight.mesh", t, "%d: a weight 'nan' is not a finite number" % line_of(t, "-3 1 nan")))
    return files


def ncgrid(n):
    """n copies of NC2, block b's vertices 8b..8b+7 at x + 3b (edges in MFEM's order)"""
    sec = lambda name, k: NC2.split("\n" + name + "\n")[1].split("\n\n")[0].split("\n")[k:]
    els, edges = sec("elements", 1), sec("edges", 1)
    coords = [tuple(map(float, r.split())) for r in sec("coordinates", 2)]
    sh = lambda row, lo, b: " ".join(w if i < lo else str(int(w) + 8 * b) for i, w in enumerate(row.split()))
    out = [NC2.split("elements\n")[0], "elements\n%d\n" % (3 * n)]
    out += [sh(r, 4, b) + "\n" for b in range(n) for r in els]
    out.append("\nboundary\n0\n\nvertex_to_knotspan\n%d\n" % n)
    out += ["%d 1 %d %d\n" % (3 + 8 * b, 1 + 8 * b, 6 + 8 * b) for b in range(n)]
    out.append("\ncoordinates\n%d\n2\n" % (8 * n))
    out += ["%g %g\n" % (x + 3 * b, y) for b in range(n) for x, y in coords]
    out.append("\nedges\n%d\n" % (11 * n))
    out += [sh(r, 1, b) + "\n" for b in range(n) for r in edges]
    out.append("\nknotvectors" + NC2.split("knotvectors")[1].split("weights")[0] + "weights\n")
    out += ["1\n"] * (9 * n)
    out.append("\nFiniteElementSpace\nFiniteElementCollection: NURBS1\nVDim: 2\nOrdering: 1\n\n")
    out += ["%g %g\n" % (x + 3 * b, y) for b in range(n) for x, y in coords]
    out += ["%g 1\n" % (3 * b) for b in range(n)]
    return "".join(out)


def nc_files():
    """hostile NC-patch files: NC2 and tests/data/mfemnc/nc3d-p1.mesh (written by
    tools/make_mfem_ncnurbs_testdata.py) with one thing changed"""
    f = []
    L = lambda t, needle: line_of(t, needle)
    t = NC2.replace("0 1 3 0 1 2 4 3", "0 1 3 1 1 2 4 3")
    f.append(("mfem-nc-reftype.mesh", t, "%d: element 1: ref_type 1 (a refined patch, its children listed instead of vertices): not supported" % L(t, "0 1 3 1 1")))
    t = NC2.replace("vertex_to_knotspan\n1\n", "vertex_to_knotspan\n1000000000\n")
    f.append(("mfem-nc-v2k-claims.mesh", t, "%d: 1000000000 vertex_to_knotspan rows claimed, but the" % (L(t, "vertex_to_knotspan") + 1)))
    t = NC2.replace("\n3 1 1 6\n", "\n3 2 1 6\n")
    f.append(("mfem-nc-knotspan.mesh", t, "%d: vertex_to_knotspan: knot span index 2 on edge 1 6: MFEM needs them ascending within 1..1" % L(t, "3 2 1 6")))
    t = NC2.replace("\n3 1 1 6\n", "\n3 1000000 1 6\n")
    f.append(("mfem-nc-knotspan-range.mesh", t, "%d: a knot-span index 1000000 is out of range (0..100000)" % L(t, "3 1000000 1 6")))
    t = NC2.replace("\n3 1 1 6\n", "\n7 1 1 6\n")
    f.append(("mfem-nc-auxedge.mesh", t, "%d: vertices 1 and 7 on master edge 1 are not joined by an edge of any patch (an auxiliary edge in MFEM): not supported" % L(t, "7 1 1 6")))
    t = NC2.replace("\n3 1 1 6\n", "\n3 1 0 7\n")
    f.append(("mfem-nc-parent.mesh", t, "%d: vertex_to_knotspan: no edge joins the parent vertices 0 and 7" % L(t, "3 1 0 7")))
    t = NC2.replace("\n0 0 1\n1 1 6\n", "\n1 1 6\n0 0 1\n")
    f.append(("mfem-nc-edge-order.mesh", t, "%d: element 0: its edge 0 1 is edge 1 in 'edges', but MFEM numbers it 0" % L(t, "0 1 3 0 0 1 6 5")))
    # the master edge's knot vector gains a span: its two interior points against one hanging vertex
    t = NC2.replace("1 3 0 0 0.5 1 1", "1 4 0 0 0.3 0.6 1 1").replace("1 1 1 1 1 1 1 1 1\n", "1 1 1 1 1 1 1 1 1 1\n").replace("0 1\nmfem_mesh_end", "0 1\n0 1.5\nmfem_mesh_end")
    f.append(("mfem-nc-master-count.mesh", t, "%d: master edge 1 (1 6) has 2 interior control points, its pieces and hanging vertices give 1 (MFEM needs them equal)" % L(t, "3 1 1 6")))
    t = NC2.replace("vertex_to_knotspan\n1\n3 1 1 6\n", "vertex_to_knotspan\n0\n")
    f.append(("mfem-nc-no-v2k.mesh", t, "mfem-nc-no-v2k.mesh: an NC-patch mesh without 'vertex_to_knotspan' rows (MFEM requires them)"))
    t = NC2.replace("spacing\n0\n", "spacing\n1\n0 0 0 0\n")
    f.append(("mfem-nc-spacing.mesh", t, "%d: 1 spacing formulas in an NC-patch mesh: not supported" % (L(t, "spacing") + 1)))
    t = NC2.replace("boundary\n0\n", "boundary\n0\n\nvertices\n8\n")
    f.append(("mfem-nc-vertices.mesh", t, "%d: section 'vertices' does not belong in an NC-patch mesh" % L(t, "vertices")))
    t = NC2[:NC2.index("3 1 1 6") + 3]  # cut in its row: the count cannot be met
    f.append(("mfem-nc-truncated.mesh", t, "%d: 1 vertex_to_knotspan rows claimed, but the 3 bytes left" % (L(t, "vertex_to_knotspan") + 1)))
    t = NC2.replace("coordinates\n8\n2\n", "coordinates\n8\n3\n")
    f.append(("mfem-nc-coordinates.mesh", t, "%d: the space dimension 3 is out of range (2..2)" % (L(t, "coordinates") + 2)))
    t = NC2.replace("FiniteElementCollection: NURBS1", "FiniteElementCollection: NURBS2")
    f.append(("mfem-nc-fec.mesh", t, "%d: FiniteElementCollection NURBS2, but knot vector 0 has order 1: MFEM raises every knot vector to order 2" % L(t, "NURBS2")))
    t = NC2.replace("FiniteElementCollection: NURBS1", "FiniteElementCollection: H1_2D_P1")
    f.append(("mfem-nc-fec-h1.mesh", t, "%d: FiniteElementCollection 'H1_2D_P1': hovalid reads NURBS collections" % L(t, "H1_2D")))
    t = NC2.replace("v1.0", "v2.0", 1)
    f.append(("mfem-nc-version.mesh", t, "mfem-nc-version.mesh:1: unsupported MFEM NURBS NC-patch format"))
    nc3 = open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "data", "mfemnc", "nc3d-p1.mesh")).read()
    rows = ["14 0 1 11 9 15 17", "10 1 0 11 9 15 17", "13 1 1 11 9 15 17", "16 1 2 11 9 15 17", "12 2 1 11 9 15 17"]
    assert "vertex_to_knotspan\n5\n" + "\n".join(rows) + "\n" in nc3, "nc3d-p1.mesh changed: update tools/make_bad_mfem.py"
    sub = lambda new: nc3.replace("vertex_to_knotspan\n5\n" + "\n".join(rows) + "\n", "vertex_to_knotspan\n%d\n" % len(new) + "\n".join(new) + "\n")
    t = sub(rows[:4])
    f.append(("mfem-nc3-partial.mesh", t, "%d: vertex_to_knotspan: master face 11 9 15 17: 4 rows for its 5 inner knot-span corners" % L(t, rows[0])))
    t = sub([r.replace("11 9 15 17", "11 17 15 9") for r in rows])
    f.append(("mfem-nc3-transposed.mesh", t, "%d: vertex_to_knotspan: face 11 17 15 9 runs across its own frame (15 17 11 9; MFEM transposes it): not supported" % L(t, "14 0 1 11 17")))
    t = sub([r.replace("11 9 15 17", "11 9 15 16") for r in rows])
    f.append(("mfem-nc3-notface.mesh", t, "%d: vertex_to_knotspan: 11 9 15 16 is not a face of a patch" % L(t, "14 0 1 11 9 15 16")))
    # a sixth patch whose face 9 18 17 19 has the diagonal 9-17 of the master face 15 17 11 9
    V = [19, 17, 18, 9, 20, 21, 14, 16]
    el = nc3.split("\nelements\n")[1].split("\n\n")[0].split("\n")
    ed = nc3.split("\nedges\n")[1].split("\n\n")[0].split("\n")
    have = {frozenset(map(int, r.split()[1:])) for r in ed[1:]}
    new = []
    for a_, b_ in [(0, 1), (1, 2), (3, 2), (0, 3), (4, 5), (5, 6), (7, 6), (4, 7), (0, 4), (1, 5), (2, 6), (3, 7)]:
        k = frozenset((V[a_], V[b_]))
        if k not in have:
            have.add(k)
            new.append("1 %d %d" % (min(k), max(k)))
    t = nc3.replace("\nelements\n" + "\n".join(el), "\nelements\n%d\n" % (int(el[0]) + 1) + "\n".join(el[1:] + ["0 1 5 0 " + " ".join(map(str, V))]))
    t = t.replace("\nedges\n" + "\n".join(ed), "\nedges\n%d\n" % (len(ed) - 1 + len(new)) + "\n".join(ed[1:] + new))
    f.append(("mfem-nc3-diagonal.mesh", t, "%d: faces 9 18 17 19 and 15 17 11 9 have the same diagonal 9 17 (MFEM looks NC-patch faces up by it): not supported" % L(t, "0 1 5 0 19 17")))
    t = sub(rows[:4] + ["12 1 2 11 9 15 17"])
    f.append(("mfem-nc3-twice.mesh", t, "%d: vertex_to_knotspan: knot-span corner (1, 2) of face 11 9 15 17 is outside it, a corner, or given twice" % L(t, "12 1 2")))
    return f


def main():
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
    if len(sys.argv) == 4 and sys.argv[1] == "--grid":
        n = int(sys.argv[2])
        with open(sys.argv[3], "w") as f:
            f.write(grid(n, n))
        return
    if len(sys.argv) in (4, 5) and sys.argv[1] == "--grid3":
        # with "bad": the last element names a vertex that does not exist, so
        # the reader stops after the faces of all the others (no certification)
        t = grid3(int(sys.argv[2]))
        if len(sys.argv) == 5:
            a = t.index("\n\nboundary\n")
            t = t[:t.rindex(" ", 0, a)] + " 99999999" + t[a:]
        with open(sys.argv[3], "w") as f:
            f.write(t)
        return
    if len(sys.argv) == 4 and sys.argv[1] == "--long":
        # one patch of n x 2 control points, degree 2 x 1, n - 2 spans (every
        # knot inserted into the whole grid made the extraction quadratic)
        n = int(sys.argv[2])
        kv = ["0"] * 3 + [str(q) for q in range(1, n - 2)] + [str(n - 2)] * 3
        pts = [[str(i), str(j), "1"] for j in range(2) for i in range(n)]
        with open(sys.argv[3], "w") as f:
            f.write(patch_file([(2, n, kv), (1, 2, ["0", "0", "1", "1"])], pts))
        return
    if len(sys.argv) == 4 and sys.argv[1] == "--ncgrid":
        with open(sys.argv[3], "w") as f:
            f.write(ncgrid(int(sys.argv[2])))
        return
    if len(sys.argv) == 3 and sys.argv[1] == "--big":
        # a 3D patch of 3 x 100000 knots claiming 10^15 control points, and a
        # topology element of 10^5 x 10^5 points (both need far more memory than
        # the file can justify); checked under ulimit -v in tests/cli_test.sh
        kv = ["0"] * 100000 + ["1"] * 2
        with open(os.path.join(sys.argv[2], "mfem-big-patch.mesh"), "w") as f:
            f.write(patch_file([(1, 100000, kv)] * 3, [], dim=3))
        return
    data = os.path.join(root, "tests", "data")
    bad = os.path.join(data, "bad")
    with open(os.path.join(data, "mfem-homog-collinear.mesh"), "w") as f:
        f.write(patch_file(KV11, COLLINEAR))
    with open(os.path.join(data, "mfem-homog-ulp.mesh"), "w") as f:
        f.write(patch_file(KV11, ULP))
    with open(os.path.join(data, "mfem-homog-ulp-crlf.mesh"), "w", newline="") as f:
        f.write(patch_file(KV11, ULP).replace("\n", "\r\n"))
    # a weight of 1e-300 on one control point (a valid biquadratic square)
    with open(os.path.join(data, "mfem-tiny-weight.mesh"), "w") as f:
        f.write(grid(1, 1, weight=lambda x, y: "1e-300" if (x, y) == (1, 1) else "1"))
    # a v1.1 file (MFEM's knot spacing sections, which change nothing here)
    with open(os.path.join(data, "mfem-v11-spacing.mesh"), "w") as f:
        f.write(("MFEM NURBS mesh v1.1\n" + grid(2, 1)[len(HEAD):]).replace(
            "\nweights\n", "\nrefinements\n2 1\n\nknotvector_refinements\n1 2\n0\n\n"
            "spacing\n2\n0 1 1 1\n3 0.5\n1 6 3 2\n1 2 0\n0.5 2.0\n\nweights\n", 1))
    table = ["# tests/data/bad files of the MFEM NURBS reader (tools/make_bad_mfem.py) and what their message must contain"]
    for name, text, msg in bad_files():
        with open(os.path.join(bad, name), "w") as f:
            f.write(text)
        table.append("%s\t%s" % (name, msg if msg.startswith(name) else name + ":" + msg))
    with open(os.path.join(bad, "mfem_errors.txt"), "w") as f:
        f.write("\n".join(table) + "\n")


if __name__ == "__main__":
    main()
