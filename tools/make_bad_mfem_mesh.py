#!/usr/bin/env python3
"""Hostile and broken MFEM meshes ("MFEM mesh v1.x", not NURBS) for hovalid's
reader src/io/mfem_mesh.c (Python standard library only).

  python3 tools/make_bad_mfem_mesh.py      writes tests/data/bad/mm-*.mesh and
                                           tests/data/bad/mfem_mesh_errors.txt
  python3 tools/make_bad_mfem_mesh.py --big N OUT
                                           a valid straight mesh of 2 N^2 triangles
                                           (timing and memory checks)
"""
import os
import sys

OUT = "tests/data/bad"


PAD = "\n# " + "padding " * 20 + "\n"  # bytes left: the count checks pass, the line check speaks


def mesh(dim=2, elements=None, boundary=None, vertices=None, nodes=None, version="1.0", tail="", head=None,
         sets=False):
    """an MFEM mesh; every section a string or None (the default one)"""
    if elements is None:
        elements = "2\n1 2 0 1 2\n1 2 0 2 3\n" if dim == 2 else "1\n1 4 0 1 2 3\n"
    if boundary is None:
        boundary = "0\n"
    if vertices is None:
        if nodes is None:
            vertices = "4\n2\n0 0\n1 0\n1 1\n0 1\n" if dim == 2 else "4\n3\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
        else:
            vertices = "4\n"
    out = [head if head is not None else "MFEM mesh v%s\n" % version, "\n#\n# a comment\n#\n\ndimension\n%d\n" % dim,
           "\nelements\n" + elements]
    if sets:
        out.append("\nattribute_sets\n0\n")
    out.append("\nboundary\n" + boundary)
    if sets:
        out.append("\nbdr_attribute_sets\n0\n")
    out.append("\nvertices\n" + vertices)
    if nodes is not None:
        out.append("\nnodes\n" + nodes)
    out.append(tail)
    return "".join(out)


# P2 nodes of the two triangles above (4 vertices + 5 edges = 9 dofs), byVDIM
P2 = ("FiniteElementSpace\nFiniteElementCollection: H1_2D_P2\nVDim: 2\nOrdering: 1\n\n"
      "0 0\n1 0\n1 1\n0 1\n0.5 0\n0.5 0.5\n0 0.5\n1 0.5\n0.5 1\n")


def fes(name="H1_2D_P2", vdim=2, ordering=1, values=None):
    return ("FiniteElementSpace\nFiniteElementCollection: %s\nVDim: %d\nOrdering: %d\n\n" % (name, vdim, ordering)
            + (values if values is not None else "0 0\n1 0\n1 1\n0 1\n0.5 0\n0.5 0.5\n0 0.5\n1 0.5\n0.5 1\n"))


CASES = [
    # name, text, what the message must contain (after "name:")
    ("mm-bad-header.mesh", mesh(head="MFEM mesh v9.9\n"), "1: 'MFEM mesh v9.9' is not an MFEM mesh format hovalid reads"),
    # an ordinary mesh's rows under the NC header: read as NC rows (rank attr geom ...)
    ("mm-nc.mesh", mesh(head="MFEM NC mesh v1.0\n"), "12: element 0: a point (geometry 0) in a 2D mesh"),
    # (v1.1 with vertex_parents, MFEM's legacy non-conforming format, is read:
    # its hostile files are tools/make_bad_mfem_legacy.py's)
    ("mm-no-dimension.mesh", "MFEM mesh v1.0\n\nelements\n0\n", "3: section 'elements' repeated or out of order (expected 'dimension')"),
    ("mm-dimension-range.mesh", mesh(dim=4), "8: the dimension 4 is out of range (1..3)"),
    ("mm-1d.mesh", mesh(dim=1), "8: a 1D mesh: hovalid certifies 2D and 3D elements"),
    ("mm-elements-claims.mesh", mesh(elements="1000000000000\n1 2 0 1 2\n"),
     "11: 1000000000000 elements claimed, but the"),
    ("mm-elements-negative.mesh", mesh(elements="-1\n"), "11: an element count -1 is out of range"),
    ("mm-elements-huge.mesh", mesh(elements="18446744073709551615\n"),
     "11: expected an element count (an integer), found '18446744073709551615'"),
    ("mm-element-short.mesh", mesh(elements="2\n1 2 0 1 2\n1 2 0 2\n"),
     "13: element 1: a triangle has 3 vertices, this line has 2"),
    ("mm-element-long.mesh", mesh(elements="2\n1 2 0 1 2 3\n1 2 0 2 3\n"),
     "12: element 0: a triangle has 3 vertices, this line has more numbers"),
    ("mm-element-attr-only.mesh", mesh(elements="2\n1\n2 0 1 2\n1 2 0 2 3\n"),
     "12: element 0: the line ends after its attribute"),
    ("mm-element-geometry.mesh", mesh(elements="1\n1 9 0 1 2\n"), "12: a geometry type 9 is out of range (0..7)"),
    ("mm-element-dim.mesh", mesh(elements="1\n1 4 0 1 2 3\n"), "12: element 0: a tetrahedron (geometry 4) in a 2D mesh"),
    ("mm-element-nonnumeric.mesh", mesh(elements="1\n1 2 0 x 2\n"),
     "12: element 0: expected a vertex index (an integer), found 'x'"),
    ("mm-vertex-index.mesh", mesh(elements="2\n1 2 0 1 2\n1 2 0 2 99\n"),
     "13: vertex index 99 is out of range (the mesh has 4 vertices)"),
    ("mm-vertex-negative.mesh", mesh(elements="1\n1 2 0 -1 2\n"), "12: element 0: vertex index -1 is out of range"),
    ("mm-boundary-claims.mesh", mesh(boundary="99999999999\n1 1 0 1\n"), "16: 99999999999 boundary elements claimed"),
    ("mm-boundary-dim.mesh", mesh(boundary="1\n1 2 0 1 2\n"),
     "17: boundary element 0: a triangle (geometry 2) in a 2D mesh"),
    ("mm-boundary-index.mesh", mesh(boundary="1\n1 1 0 7\n"),
     "17: vertex index 7 is out of range (the mesh has 4 vertices)"),
    ("mm-repeat-elements.mesh", mesh(boundary="0\n\nelements\n0\n"),
     "18: section 'elements' repeated or out of order (expected 'vertices')"),
    ("mm-missing-boundary.mesh", "MFEM mesh v1.0\ndimension\n2\nelements\n0\nvertices\n0\n2\n",
     "6: section 'vertices' repeated or out of order (expected 'boundary')"),
    ("mm-vertices-claims.mesh", mesh(vertices="4000000000\n2\n0 0\n"), "19: 4000000000 vertices claimed"),
    ("mm-vertex-short.mesh", mesh(vertices="4\n2\n0 0\n1 0\n1\n0 1\n", tail=PAD),
     "23: vertex 2: expected 2 coordinates on its line, found 1"),
    ("mm-vertex-long.mesh", mesh(vertices="4\n2\n0 0\n1 0 0\n1 1\n0 1\n"), "22: vertex 1: more than 2 coordinates"),
    ("mm-vertex-nonnumeric.mesh", mesh(vertices="4\n2\n0 0\n1 abc\n1 1\n0 1\n"),
     "22: expected a vertex coordinate (a number), found 'abc'"),
    ("mm-vertex-truncated.mesh", mesh(vertices="4\n2\n0 0\n1 0\n", tail=PAD), "22: unexpected end of file: vertex 2 of 4 is missing"),
    ("mm-vdim.mesh", mesh(vertices="4\n1\n0\n1\n1\n0\n"), "20: expected the vertex dimension (2..3) or 'nodes', found '1'"),
    ("mm-after-vertices.mesh", mesh(tail="\njunk\n"), "26: unexpected 'junk' after the vertices"),
    ("mm-v13-no-end.mesh", mesh(version="1.3", sets=True), "31: unexpected end of file: expected 'mfem_mesh_end'"),
    ("mm-after-end.mesh", mesh(version="1.3", sets=True, tail="\nmfem_mesh_end\nmore\n"),
     "33: unexpected 'more' after mfem_mesh_end"),
    ("mm-attr-set-name.mesh", mesh(version="1.3", elements="1\n1 2 0 1 2\n\nattribute_sets\n1\nfoo\n1\n1\n"),
     "16: expected a quoted set name, found 'foo'"),
    ("mm-attr-sets-claims.mesh", mesh(version="1.3", elements="1\n1 2 0 1 2\n\nattribute_sets\n100000000\n"),
     "15: 100000000 attribute sets claimed"),
    ("mm-fes-missing.mesh", mesh(nodes="FiniteElementCollection: H1_2D_P2\n"),
     "22: expected 'FiniteElementSpace', found 'FiniteElementCollection:'"),
    ("mm-fec-unknown.mesh", mesh(nodes=fes("ND_2D_P1")), "23: FiniteElementCollection 'ND_2D_P1' is not one hovalid reads"),
    ("mm-fec-serendipity.mesh", mesh(nodes=fes("H1Ser_2D_P2")), "23: FiniteElementCollection 'H1Ser_2D_P2' is not one"),
    ("mm-fec-dim.mesh", mesh(nodes=fes("H1_3D_P2")), "23: FiniteElementCollection 'H1_3D_P2' is 3D, the mesh 2D"),
    ("mm-fec-order.mesh", mesh(nodes=fes("H1_2D_P99")), "23: FiniteElementCollection 'H1_2D_P99': order 99 (hovalid reads 1..32)"),
    ("mm-fec-order0.mesh", mesh(nodes=fes("L2_T1_2D_P0")), "23: FiniteElementCollection 'L2_T1_2D_P0': order 0 (hovalid reads 1..32)"),
    ("mm-vdim-nodes.mesh", mesh(nodes=fes(vdim=1)), "24: VDim 1 is out of range (2..3)"),
    ("mm-ordering.mesh", mesh(nodes=fes(ordering=2)), "25: Ordering (0 byNODES, 1 byVDIM) 2 is out of range (0..1)"),
    ("mm-variable-order.mesh", mesh(nodes=fes(values="\nelement_orders\n2\n2 2\n")),
     "28: 'element_orders' in a FiniteElementSpace: variable-order or other spaces are not read"),
    ("mm-nodes-short.mesh", mesh(nodes=fes(values="0 0\n1 0\n1 1\n0 1\n0.5 0\n0.5 0.5\n0 0.5\n1 0.5\n0.5\n")),
     "36: unexpected end of file: the nodes have 17 values, 18 expected (9 degrees of freedom x VDim 2)"),
    ("mm-nodes-long.mesh", mesh(nodes=fes(values="0 0\n1 0\n1 1\n0 1\n0.5 0\n0.5 0.5\n0 0.5\n1 0.5\n0.5 1\n7\n")),
     "36: unexpected '7' after the node values"),
    ("mm-nodes-nonnumeric.mesh", mesh(nodes=fes(values="0 0\n1 0\n1 1\n0 1\n0.5 0\n0.5 zz\n"), tail=PAD),
     "32: expected a node value (a number), found 'zz'"),
    ("mm-nodes-claims.mesh", mesh(dim=3, elements="1\n1 5 0 1 2 3 4 5 6 7\n", vertices="8\n",
                                  nodes=fes("H1_3D_P32", 3, 1, "0 0 0\n")),
     "26: the space H1_3D_P32 on this mesh has 35937 degrees of freedom x VDim 3, more values than the"),
    ("mm-repeated-vertex.mesh", mesh(elements="2\n1 2 0 1 1\n1 2 0 2 3\n", nodes=fes()),
     "12: element 0 names vertex 1 twice (no H1 space of order 2 exists on it)"),
    # MFEM's legacy Quadratic collection has no pyramid element: MFEM itself refuses the mesh
    ("mm-quadratic-pyramid.mesh", mesh(dim=3, elements="1\n1 7 0 1 2 3 4\n", boundary="0\n", vertices="5\n",
                                       nodes=fes("Quadratic", 3, 1, "0 0 0\n" * 15)),
     "22: FiniteElementCollection Quadratic has no pyramid element (MFEM refuses such a mesh)"),
    ("mm-empty.mesh", "MFEM mesh v1.0\n", "2: unexpected end of file: expected 'dimension'"),
    ("mm-truncated.mesh", mesh()[:60], "11: 2 elements claimed, but the 4 bytes left in the file cannot hold them"),
]


def big(n, path):
    """a straight mesh of 2 n^2 triangles on an (n+1)^2 grid"""
    with open(path, "w") as f:
        f.write("MFEM mesh v1.0\n\ndimension\n2\n\nelements\n%d\n" % (2 * n * n))
        for j in range(n):
            for i in range(n):
                a = j * (n + 1) + i
                f.write("1 2 %d %d %d\n1 2 %d %d %d\n" % (a, a + 1, a + n + 2, a, a + n + 2, a + n + 1))
        f.write("\nboundary\n0\n\nvertices\n%d\n2\n" % ((n + 1) ** 2))
        for j in range(n + 1):
            for i in range(n + 1):
                f.write("%.17g %.17g\n" % (i / n, j / n))


def main():
    if len(sys.argv) == 4 and sys.argv[1] == "--big":
        big(int(sys.argv[2]), sys.argv[3])
        return
    os.makedirs(OUT, exist_ok=True)
    tab = ["# tests/data/bad files of the MFEM mesh reader (tools/make_bad_mfem_mesh.py) and what their message must contain"]
    for name, text, want in CASES:
        with open(os.path.join(OUT, name), "w", newline="") as f:
            f.write(text)
        tab.append("%s\t%s:%s" % (name, name, want))
    with open(os.path.join(OUT, "mfem_mesh_errors.txt"), "w") as f:
        f.write("\n".join(tab) + "\n")


if __name__ == "__main__":
    main()
