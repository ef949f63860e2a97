#!/usr/bin/env python3
"""Hostile and broken legacy non-conforming MFEM meshes ("MFEM mesh v1.1" with
vertex_parents and coarse_elements, NCMesh::LoadLegacyFormat) for hovalid's
reader src/io/mfem_mesh.c, and NC v1.0 files whose boundary names vertices no
leaf has (Python standard library only).

  python3 tools/make_bad_mfem_legacy.py   writes tests/data/bad/mfemlegacy-*.mesh
                                          and tests/data/bad/mfemlegacy_errors.txt
  python3 tools/make_bad_mfem_legacy.py --deep N OUT [bad]
                                          a legacy mesh whose coarse_elements are a
                                          chain N deep (X-refined quadrilaterals)
                                          and whose vertex_parents are a chain N
                                          deep; 'bad': its last vertex_parents row
                                          closes a cycle (refused after the walk)
"""
import os
import sys

OUT = "tests/data/bad"

# one square refined XY into four leaves (the file's order), hanging vertices 4..8
ELEMENTS = "4\n1 3 0 4 8 7\n1 3 4 1 5 8\n1 3 8 5 2 6\n1 3 7 8 6 3\n"
BOUNDARY = "4\n1 1 0 4\n1 1 4 1\n2 1 1 5\n2 1 5 2\n"
PARENTS = "5\n4 0 1\n5 1 2\n6 2 3\n7 0 3\n8 4 6\n"
COARSE = "1\n3 0 1 2 3\n"
VERTICES = "9\n2\n0 0\n1 0\n1 1\n0 1\n0.5 0\n1 0.5\n0.5 1\n0 0.5\n0.5 0.5\n"
# H1_2D_P2 on the four leaves: 9 vertices + 12 edges + 4 interiors = 25 dofs
P2 = "FiniteElementSpace\nFiniteElementCollection: H1_2D_P2\nVDim: 2\nOrdering: 1\n\n"


def mesh(dim=2, elements=ELEMENTS, boundary=BOUNDARY, parents=PARENTS, coarse=COARSE, vertices=VERTICES,
         head="MFEM mesh v1.1\n"):
    out = [head, "\ndimension\n%d\n" % dim, "\nelements\n" + elements]
    if boundary is not None:
        out.append("\nboundary\n" + boundary)
    if parents is not None:
        out.append("\nvertex_parents\n" + parents)
    if coarse is not None:
        out.append("\ncoarse_elements\n" + coarse)
    out.append("\nvertices\n" + vertices)
    return "".join(out)


def nc10(boundary):
    """an NC v1.0 mesh (the same square) with the given boundary section"""
    return ("MFEM NC mesh v1.0\n\ndimension\n2\n\nelements\n5\n-1 1 3 3 1 2 3 4\n0 1 3 0 0 4 8 7\n"
            "0 1 3 0 4 1 5 8\n0 1 3 0 8 5 2 6\n0 1 3 0 7 8 6 3\n\nboundary\n" + boundary +
            "\nvertex_parents\n" + PARENTS + "\ncoordinates\n4\n2\n0 0\n1 0\n1 1\n0 1\n\nmfem_mesh_end\n")


def p2values(n):
    return "".join("%g %g\n" % (0.01 * i, 0.02 * i) for i in range(n))


PAD = "\n# " + "padding " * 20 + "\n"

CASES = [
    # name, text, what the message must contain (after "name:")
    # vertex_parents
    ("mfemlegacy-vp-cycle.mesh", mesh(parents="5\n4 0 8\n5 1 2\n6 2 3\n7 0 3\n8 4 6\n"),
     "26: vertex_parents: vertex 8 depends on itself (a cycle)"),
    ("mfemlegacy-vp-self.mesh", mesh(parents=PARENTS.replace("8 4 6", "8 8 6")),
     "26: vertex_parents: vertex 8 with parents 8 and 6 (a vertex is the midpoint of two others)"),
    ("mfemlegacy-vp-unknown.mesh", mesh(parents=PARENTS.replace("8 4 6", "8 4 60")),
     "26: vertex_parents: parent 60 is not a vertex of any leaf element"),
    ("mfemlegacy-vp-twice.mesh", mesh(parents="6\n4 0 1\n5 1 2\n6 2 3\n7 0 3\n8 4 6\n4 1 0\n"),
     "27: vertex_parents: vertex 4 is given parents twice (also line 22)"),
    ("mfemlegacy-vp-claims.mesh", mesh(parents="99999999999\n4 0 1\n"), "21: 99999999999 vertex parents claimed, but the 98 bytes left in the file cannot hold them"),
    ("mfemlegacy-vp-short.mesh", mesh(parents=PARENTS.replace("8 4 6", "8 4")),
     "26: vertex_parents row 4: the line ends before its second parent"),
    # coarse_elements
    ("mfemlegacy-ce-forward.mesh", mesh(coarse="1\n3 0 1 2 4\n"),
     "30: coarse element 0 (element 4): child 4 is not an element defined before it"),
    ("mfemlegacy-ce-forward2.mesh", mesh(elements=ELEMENTS, coarse="2\n1 5 3\n1 0 1\n"),
     "30: coarse element 0 (element 4): child 5 is not an element defined before it"),
    ("mfemlegacy-ce-range.mesh", mesh(coarse="1\n3 0 1 2 99999999999\n"),
     "30: child index 99999999999 is out of range (0..2147483647)"),
    ("mfemlegacy-ce-negative.mesh", mesh(coarse="1\n3 0 1 -2 3\n"), "30: child index -2 is out of range (0..2147483647)"),
    ("mfemlegacy-ce-leaf-twice.mesh", mesh(coarse="1\n3 0 1 1 3\n"),
     "30: element 4: child 1 is already a child of element 4"),
    ("mfemlegacy-ce-two-parents.mesh", mesh(coarse="2\n3 0 1 2 3\n1 0 3\n"),
     "31: element 5: child 0 is already a child of element 4"),
    ("mfemlegacy-ce-reftype0.mesh", mesh(coarse="1\n0 0 1 2 3\n"),
     "30: coarse element 0: refinement type 0 (a coarse element has children)"),
    ("mfemlegacy-ce-reftype.mesh", mesh(coarse="1\n4 0 1\n"),
     "30: coarse element 0: refinement type 4 is not one MFEM makes for a quadrilateral"),
    ("mfemlegacy-ce-reftype-range.mesh", mesh(coarse="1\n9 0 1\n"), "30: a refinement type 9 is out of range (0..7)"),
    ("mfemlegacy-ce-mixed.mesh", mesh(elements=ELEMENTS.replace("4\n", "5\n", 1) + "1 2 1 2 5\n",
                                      coarse="1\n3 0 1 2 4\n"),
     "31: coarse element 0: child 4 is a triangle, its first child a quadrilateral"),
    ("mfemlegacy-ce-short.mesh", mesh(coarse="1\n3 0 1 2\n"),
     "30: coarse element 0: the line ends before its child index"),
    ("mfemlegacy-ce-long.mesh", mesh(coarse="1\n3 0 1 2 3 0\n"), "30: coarse element 0: more than 4 children on its line"),
    ("mfemlegacy-ce-claims.mesh", mesh(coarse="999999999\n3 0 1 2 3\n"), "29: 999999999 coarse elements claimed, but the 73 bytes left in the file cannot hold them"),
    ("mfemlegacy-ce-missing.mesh", mesh(coarse="2\n3 0 1 2 3\n" + PAD),
     "34: expected a refinement type (an integer), found 'vertices'"),
    # elements, counts against bytes
    ("mfemlegacy-elements-claims.mesh", mesh(elements="1000000000\n1 3 0 4 8 7\n"), "7: 1000000000 elements claimed"),
    ("mfemlegacy-element-short.mesh", mesh(elements=ELEMENTS.replace("1 3 4 1 5 8", "1 3 4 1 5")),
     "9: element 1: a quadrilateral has 4 vertices, this line has 3"),
    ("mfemlegacy-pyramid.mesh", mesh(dim=3, elements="1\n1 7 0 1 2 3 4\n", boundary="0\n", parents="0\n", coarse=None,
                                     vertices="5\n3\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n"),
     "8: element 0: pyramids in non-conforming MFEM meshes are not read"),
    ("mfemlegacy-no-boundary.mesh", mesh(boundary=None), "13: expected 'boundary', found 'vertex_parents'"),
    # vertices
    ("mfemlegacy-vertices-many.mesh", mesh(vertices="10\n2\n" + "0 0\n" * 10),
     "32: 10 vertices, the leaf elements have 9 (MFEM gives the others no position)"),
    ("mfemlegacy-vertices-few.mesh", mesh(vertices="3\n2\n0 0\n1 0\n1 1\n"),
     "34: top-level vertex 3 has no coordinates (3 given)"),
    ("mfemlegacy-vertices-claims.mesh", mesh(vertices="9\n2\n0 0\n"), "34: 9 vertex coordinates claimed"),
    ("mfemlegacy-no-vertices.mesh", mesh(vertices="").replace("\nvertices\n", "\ncoordinates\n4\n2\n0 0\n1 0\n1 1\n0 1\n"),
     "32: expected 'vertices', found 'coordinates'"),
    # curved: the nodes are reordered by vertex id, which must be 0..n-1
    ("mfemlegacy-curved-ids.mesh",
     mesh(elements=ELEMENTS.replace(" 8", " 18"), parents=PARENTS.replace("8 4 6", "18 4 6"),
          vertices="9\n\nnodes\n" + P2 + p2values(25)),
     " vertex id 18: a curved legacy mesh's vertex ids are 0..8 (MFEM reorders its nodes by them)"),
    # boundary elements name leaf vertices (legacy and NC v1.0: MFEM looks
    # their faces up by them)
    ("mfemlegacy-bdr-vertex.mesh", mesh(boundary="1\n1 1 0 99\n"),
     "15: boundary element 0: vertex 99 is not a vertex of any leaf element"),
    ("mfemnc-bdr-vertex.mesh", nc10("2\n1 1 0 4\n1 1 4 9\n"),
     "17: boundary element 1: vertex 9 is not a vertex of any leaf element"),
    ("mfemnc-bdr-vertex-big.mesh", nc10("1\n1 1 0 2147483647\n"),
     "16: boundary element 0: vertex 2147483647 is not a vertex of any leaf element"),
]


def deep(n, path, bad):
    """coarse_elements: a chain n deep of X-refined quadrilaterals, coarse
    element j the parent of leaf j and of coarse element j - 1 (leaf n for the
    first); vertex_parents: vertex k + 4 the midpoint of vertices 0 and k + 3
    (a chain n deep), leaf k on vertices 0 1 2 k+3.  Refused after both walks:
    the mesh is curved ('nodes') and its last vertex is n + 4, not n + 3 (a
    curved legacy mesh's ids are 0..n-1).  'bad': vertex 4's parents are 0
    and n + 4 instead, closing a cycle through the whole chain (refused at the
    first walk)"""
    last = n + 4
    with open(path, "w") as f:
        f.write("MFEM mesh v1.1\n\ndimension\n2\n\nelements\n%d\n" % (n + 1))
        for k in range(n + 1):
            f.write("1 3 0 1 2 %d\n" % (k + 3 if k < n else last))
        f.write("\nboundary\n0\n\nvertex_parents\n%d\n" % n)
        for k in range(n):
            v, p = k + 4 if k + 4 < n + 3 else last, k + 3
            f.write("%d 0 %d\n" % (v, last if bad and k == 0 else p))
        f.write("\ncoarse_elements\n%d\n" % n)
        prev = n
        for j in range(n):
            f.write("1 %d %d\n" % (j, prev))
            prev = n + 1 + j
        f.write("\nvertices\n%d\n\nnodes\n" % (n + 4))


def main():
    if len(sys.argv) >= 4 and sys.argv[1] == "--deep":
        deep(int(sys.argv[2]), sys.argv[3], len(sys.argv) > 4)
        return
    os.makedirs(OUT, exist_ok=True)
    tab = ["# tests/data/bad files of the legacy NC MFEM mesh reader (tools/make_bad_mfem_legacy.py) and what their message must contain"]
    for name, text, want in CASES:
        with open(os.path.join(OUT, name), "w", newline="") as f:
            f.write(text)
        tab.append("%s\t%s:%s" % (name, name, want))
    with open(os.path.join(OUT, "mfemlegacy_errors.txt"), "w") as f:
        f.write("\n".join(tab) + "\n")
    # the valid base mesh, for the CLI's check that it is read, and the same
    # with its vertex_parents rows reversed (a row may name a parent whose own
    # parents come later: MFEM reads them in any order)
    with open(os.path.join("tests", "data", "mfem_legacy", "square4.mesh"), "w") as f:
        f.write(mesh())
    rows = PARENTS.split("\n")[1:-1]
    with open(os.path.join("tests", "data", "mfem_legacy", "square4-vp-reversed.mesh"), "w") as f:
        f.write(mesh(parents="5\n" + "\n".join(reversed(rows)) + "\n"))


if __name__ == "__main__":
    main()
