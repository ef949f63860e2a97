#!/usr/bin/env python3
"""Hostile and broken non-conforming MFEM meshes ("MFEM NC mesh v1.0") for
hovalid's reader src/io/mfem_mesh.c (Python standard library only).

  python3 tools/make_bad_mfem_nc.py      writes tests/data/bad/mfemnc-*.mesh and
                                         tests/data/bad/mfemnc_errors.txt
  python3 tools/make_bad_mfem_nc.py --deep N OUT [ok]
                                         a refinement tree N deep (a chain of
                                         X-refined quadrilaterals) whose leaves
                                         hang on a vertex_parents chain N deep;
                                         its last leaf has rank 1 (refused after
                                         both walks) unless 'ok'
"""
import os
import sys

OUT = "tests/data/bad"

# one square refined XY (element 0) into four leaves, hanging vertices 4..8
ELEMENTS = ("5\n-1 1 3 3 1 2 3 4\n0 1 3 0 0 4 8 7\n0 1 3 0 4 1 5 8\n0 1 3 0 8 5 2 6\n"
            "0 1 3 0 7 8 6 3\n")
PARENTS = "5\n4 0 1\n5 1 2\n6 2 3\n7 0 3\n8 4 6\n"
COORDS = "4\n2\n0 0\n1 0\n1 1\n0 1\n"
# H1_2D_P2 on the four leaves: 9 vertices + 12 edges + 4 interiors = 25 dofs
P2 = "FiniteElementSpace\nFiniteElementCollection: H1_2D_P2\nVDim: 2\nOrdering: 1\n\n"


def mesh(dim=2, elements=ELEMENTS, boundary="0\n", parents=PARENTS, extra="", coords=COORDS, nodes=None,
         head="MFEM NC mesh v1.0\n", tail="\nmfem_mesh_end\n"):
    out = [head, "\n# NCMesh\n\ndimension\n%d\n" % dim, extra, "\n# rank attr geom ref_type nodes/children\nelements\n"
           + elements]
    if boundary is not None:
        out.append("\nboundary\n" + boundary)
    if parents is not None:
        out.append("\nvertex_parents\n" + parents)
    if nodes is not None:
        out.append("\nnodes\n" + nodes)
    elif coords is not None:
        out.append("\ncoordinates\n" + coords)
    out.append(tail)
    return "".join(out)


def p2values(n):
    return "".join("%g %g\n" % (0.01 * i, 0.02 * i) for i in range(n))


PAD = "\n# " + "padding " * 20 + "\n"

CASES = [
    # name, text, what the message must contain (after "name:")
    ("mfemnc-version.mesh", mesh(head="MFEM NC mesh v2.0\n"),
     "1: 'MFEM NC mesh v2.0': hovalid reads non-conforming MFEM meshes of version 1.0 (MFEM NC mesh v1.0)"),
    ("mfemnc-child-range.mesh", mesh(elements=ELEMENTS.replace("-1 1 3 3 1 2 3 4", "-1 1 3 3 1 2 3 9")),
     "11: child index 9 is out of range (0..4)"),
    ("mfemnc-child-negative.mesh", mesh(elements=ELEMENTS.replace("-1 1 3 3 1 2 3 4", "-1 1 3 3 1 2 3 -1")),
     "11: child index -1 is out of range (0..4)"),
    ("mfemnc-own-child.mesh", mesh(elements=ELEMENTS.replace("-1 1 3 3 1 2 3 4", "-1 1 3 3 1 2 3 0")),
     "11: element 0 is its own child (a cycle in the refinement tree)"),
    ("mfemnc-leaf-twice.mesh", mesh(elements=ELEMENTS.replace("-1 1 3 3 1 2 3 4", "-1 1 3 3 1 2 3 1")),
     "11: element 0: child 1 is already a child of element 0"),
    # elements 5 and 6 children of each other: each has one parent, no root reaches them
    ("mfemnc-tree-cycle.mesh", mesh(elements=ELEMENTS.replace("5\n", "9\n", 1)
                                    + "-1 1 3 1 6 7\n-1 1 3 1 5 8\n0 1 3 0 0 4 8 7\n0 1 3 0 4 1 5 8\n"),
     "16: element 5 is not reached from any root (a cycle in the refinement tree)"),
    ("mfemnc-unused-child.mesh", mesh(elements=ELEMENTS.replace("5\n", "6\n", 1).replace("1 2 3 4", "1 2 3 5")
                                      + "0 1 -1\n"), "11: element 0: child 5 is an unused element"),
    ("mfemnc-root-late.mesh", mesh(elements=ELEMENTS.replace("5\n", "6\n", 1) + "0 1 3 0 0 1 2 3\n"),
     "16: element 5 has no parent, but is not among the first elements (MFEM: the roots come first)"),
    ("mfemnc-ref-type.mesh", mesh(elements=ELEMENTS.replace("-1 1 3 3 1 2 3 4", "-1 1 3 4 1 2")),
     "11: element 0: refinement type 4 is not one MFEM makes for a quadrilateral"),
    ("mfemnc-ref-type-tri.mesh", mesh(elements="3\n-1 1 2 1 1 2\n0 1 2 0 0 1 2\n0 1 2 0 0 2 3\n", parents=None),
     "11: element 0: refinement type 1 is not one MFEM makes for a triangle"),
    ("mfemnc-ref-range.mesh", mesh(elements=ELEMENTS.replace("-1 1 3 3 1 2 3 4", "-1 1 3 8 1 2 3 4")),
     "11: refinement type 8 is out of range (0..7)"),
    ("mfemnc-pyramid.mesh", mesh(dim=3, elements="1\n0 1 7 0 0 1 2 3 4\n", parents=None),
     "11: element 0: pyramids in non-conforming MFEM meshes are not read"),
    ("mfemnc-geometry-dim.mesh", mesh(elements="1\n0 1 5 0 0 1 2 3 4 5 6 7\n", parents=None),
     "11: element 0: a hexahedron (geometry 5) in a 2D mesh"),
    ("mfemnc-row-short.mesh", mesh(elements=ELEMENTS.replace("0 1 3 0 0 4 8 7", "0 1 3 0 0 4 8")),
     "12: element 1: the line ends before its vertex index"),
    ("mfemnc-row-long.mesh", mesh(elements=ELEMENTS.replace("0 1 3 0 0 4 8 7", "0 1 3 0 0 4 8 7 1")),
     "12: element 1: more numbers on its line than its row has"),
    ("mfemnc-rank.mesh", mesh(extra="\nrank\n2\n"), "9: rank 2: a part of a parallel non-conforming mesh (hovalid reads serial ones: rank 0)"),
    ("mfemnc-leaf-rank.mesh", mesh(elements=ELEMENTS.replace("0 1 3 0 8 5 2 6", "1 1 3 0 8 5 2 6")),
     "14: element 3: a leaf of rank 1 (a part of a parallel mesh; hovalid reads serial ones)"),
    ("mfemnc-elements-claims.mesh", mesh(elements="1000000000\n-1 1 3 3 1 2 3 4\n"),
     "10: 1000000000 elements claimed, but the"),
    ("mfemnc-parents-claims.mesh", mesh(parents="1000000000000\n4 0 1\n"),
     "21: 1000000000000 vertex parents claimed, but the"),
    ("mfemnc-parent-unknown.mesh", mesh(parents=PARENTS.replace("8 4 6", "8 4 12")),
     "26: vertex_parents: parent 12 is not a vertex of any leaf element"),
    ("mfemnc-vertex-unknown.mesh", mesh(parents=PARENTS.replace("8 4 6", "9 4 6")),
     "26: vertex_parents: vertex 9 is not a vertex of any leaf element"),
    ("mfemnc-parents-cycle.mesh", mesh(parents=PARENTS.replace("4 0 1", "4 0 8")),
     "26: vertex_parents: vertex 8 depends on itself (a cycle)"),
    ("mfemnc-parents-self.mesh", mesh(parents=PARENTS.replace("4 0 1", "4 4 1")),
     "22: vertex_parents: vertex 4 with parents 4 and 1 (a vertex is the midpoint of two others)"),
    ("mfemnc-parents-twice.mesh", mesh(parents=PARENTS.replace("5\n", "6\n", 1) + "4 2 3\n"),
     "27: vertex_parents: vertex 4 is given parents twice (also line 22)"),
    ("mfemnc-parents-pair.mesh", mesh(parents=PARENTS.replace("5 1 2", "5 1 0")),
     "23: vertex_parents: parents (1, 0) already given to another vertex"),
    ("mfemnc-coords-missing.mesh", mesh(coords="3\n2\n0 0\n1 0\n1 1\n"),
     "28: top-level vertex 3 has no coordinates (3 given)"),
    ("mfemnc-no-coords.mesh", mesh(coords=None, tail="\n"), "28: unexpected end of file: expected 'coordinates' or 'nodes'"),
    ("mfemnc-root-state.mesh", mesh(extra="", parents=PARENTS + "\nroot_state\n1\n8\n"),
     "30: a root state 8 is out of range (0..7)"),
    ("mfemnc-nodes-short.mesh", mesh(nodes=P2 + p2values(24), tail="\n"),
     "59: unexpected end of file: the nodes have 48 values, 50 expected (25 degrees of freedom x VDim 2)"),
    ("mfemnc-nodes-long.mesh", mesh(nodes=P2 + p2values(26), tail="\n"),
     "59: unexpected '0.25' after the node values (more values than the space has, or a section hovalid does not"),
    ("mfemnc-nodes-claims.mesh", mesh(elements=ELEMENTS, nodes=P2.replace("P2", "P9") + "0 0\n", tail="\n"),
     "34: the space H1_2D_P9 on this mesh has 361 degrees of freedom x VDim 2, more values than the 7 bytes left"),
]


def deep(n, path, ok=False):
    """refined k (k < n): children k + 1 (or the last leaf) and leaf n + k;
    leaf n + k uses vertex 4 + k, whose parents are 3 + k and 0"""
    with open(path, "w") as f:
        f.write("MFEM NC mesh v1.0\n\ndimension\n2\n\nelements\n%d\n" % (2 * n + 1))
        for k in range(n):
            f.write("-1 1 3 1 %d %d\n" % (k + 1 if k + 1 < n else 2 * n, n + k))
        for k in range(n):
            f.write("0 1 3 0 0 1 %d 3\n" % (4 + k))
        f.write("%d 1 3 0 0 1 2 3\n" % (0 if ok else 1))
        f.write("\nvertex_parents\n%d\n" % n)
        for k in range(n):
            f.write("%d %d 0\n" % (4 + k, 3 + k))
        f.write("\ncoordinates\n4\n2\n0 0\n1 0\n1 1\n0 1\n\nmfem_mesh_end\n")


def main():
    if len(sys.argv) >= 4 and sys.argv[1] == "--deep":
        deep(int(sys.argv[2]), sys.argv[3], len(sys.argv) > 4 and sys.argv[4] == "ok")
        return
    os.makedirs(OUT, exist_ok=True)
    tab = ["# tests/data/bad files of the MFEM NC mesh reader (tools/make_bad_mfem_nc.py) and what their message must contain"]
    for name, text, want in CASES:
        with open(os.path.join(OUT, name), "w", newline="") as f:
            f.write(text)
        tab.append("%s\t%s:%s" % (name, name, want))
    with open(os.path.join(OUT, "mfemnc_errors.txt"), "w") as f:
        f.write("\n".join(tab) + "\n")


if __name__ == "__main__":
    main()
