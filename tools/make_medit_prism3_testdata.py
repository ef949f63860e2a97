#!/usr/bin/env python3
"""Write the Medit PrismsP3 / PrismsP4 test files of tests/data/medit/:
the prisms of tests/data/prism3/cyl-prism40.msh and cyl-prism75.msh (Gmsh
types 90 and 91; their lower-dimensional elements left out) again as Medit
files with a shuffled PrismsP3Ordering / PrismsP4Ordering (libMeshb fixes no
node order for them: hovalid reads them only with one), and once without it
(skipped, counted by keyword).  Gmsh's node lattice of types 90 and 91 is
tools/gen_tables.py's gmsh_prism_monomials (checked there against Gmsh's
mesher: Gmsh cannot report these types' nodes itself); the rest (MSH
reading, the Medit layouts) is tools/make_medit_testdata.py's.
tests/test_io_medit.c certifies each file against its .msh.
Needs the gmsh Python package (gen_tables imports it).
Usage: python3 tools/make_medit_prism3_testdata.py
"""
import os
import random
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import make_medit_testdata as mm  # noqa: E402
from gen_tables import gmsh_prism_monomials  # noqa: E402


def main():
    mm.KW[90] = ("PrismsP3", 102, 40)
    mm.KW[91] = ("PrismsP4", 103, 75)
    mm.ORDCODE["PrismsP3"] = 138
    mm.ORDCODE["PrismsP4"] = 152
    mm.NO_DEFAULT |= {90, 91}
    mm.NN[90], mm.NN[91] = 40, 75
    for t, nn in ((21, 10), (23, 15), (27, 5), (36, 16), (37, 25)):  # read, then left out
        mm.NN.setdefault(t, nn)
    lat = {90: (3, gmsh_prism_monomials(3)), 91: (4, gmsh_prism_monomials(4))}
    lattice0, bezier0 = mm.lattice, mm.bezier_index
    mm.lattice = lambda t: lat[t] if t in lat else lattice0(t)
    # a prism node's Bezier indices: barycentric in the triangle, then the layer
    mm.bezier_index = lambda t, p, a: (p - a[0] - a[1], a[0], a[1], a[2]) if t in lat else bezier0(t, p, a)
    rnd = random.Random(20261218)
    for name, t in (("cyl-prism40", 90), ("cyl-prism75", 91)):
        nodes, elems = mm.read_msh("tests/data/prism3/%s.msh" % name)
        m = mm.Mesh(nodes, [e for e in elems if e[0] == t], 3)
        kws = mm.layout(m, [t], rnd)
        mm.write_ascii("%s/%s-ordering.mesh" % (mm.OUT, name), m, 2, kws)
        mm.write_binary("%s/%s-ordering-v3-le.meshb" % (mm.OUT, name), m, 3, kws, False)
        # without the Ordering: no order to read them in
        mm.write_ascii("%s/%s-no-ordering.mesh" % (mm.OUT, name), m, 2, [k for k in kws if not k[0].endswith("Ordering")])


if __name__ == "__main__":
    main()
