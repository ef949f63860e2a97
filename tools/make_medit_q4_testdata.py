#!/usr/bin/env python3
"""Write the Medit QuadrilateralsQ4 / HexahedraQ4 test files of tests/data/medit/:
tests/data/order5/disk-quad25.msh and cube-hex125.msh again as Medit files
with a shuffled QuadrilateralsQ4Ordering / HexahedraQ4Ordering (libMeshb
fixes no node order for them: hovalid reads them only with one).  Gmsh's
node lattice of types 37 and 93 comes from Gmsh itself
(getElementProperties' local node coordinates on [-1, 1]^d, an independent
source from hovalid's tables); the rest (MSH reading, the Medit layouts) is
tools/make_medit_testdata.py's.  Needs the gmsh Python package.
Usage: python3 tools/make_medit_q4_testdata.py
"""
import os
import random
import sys

import gmsh

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import make_medit_testdata as mm  # noqa: E402


def gmsh_lattice(t):
    """Gmsh node g's lattice point (units 1/p) for type t, from Gmsh"""
    _, dim, order, nn, loc, _ = gmsh.model.mesh.getElementProperties(t)
    pts = [tuple(int(round((loc[dim * g + k] + 1) / 2 * order)) for k in range(dim)) for g in range(nn)]
    for g in range(nn):  # the points are the lattice's (no rounding hides a wrong one)
        assert all(abs((loc[dim * g + k] + 1) / 2 * order - pts[g][k]) < 1e-12 for k in range(dim))
    assert len(set(pts)) == nn
    return order, pts


def main():
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    mm.KW[37] = ("QuadrilateralsQ4", 89, 25)
    mm.KW[93] = ("HexahedraQ4", 99, 125)
    mm.KW[27] = ("EdgesP4", 93, 5)  # the boundary lines of the order-4 files
    mm.ORDCODE["QuadrilateralsQ4"] = 146
    mm.ORDCODE["HexahedraQ4"] = 154
    mm.NO_DEFAULT |= {37, 93}
    mm.NN[37], mm.NN[93], mm.NN[27] = 25, 125, 5
    lat = {t: gmsh_lattice(t) for t in (37, 93)}
    mm.lattice = lambda t: lat[t]
    gmsh.finalize()
    rnd = random.Random(20261217)
    for name, dim, t in (("disk-quad25", 2, 37), ("cube-hex125", 3, 93)):
        nodes, elems = mm.read_msh("tests/data/order5/%s.msh" % name)
        m = mm.Mesh(nodes, elems, dim)
        # the other types of the file (its boundary lines) keep their default orders
        kws = mm.layout(m, [t], rnd)
        mm.write_ascii("%s/%s-q4-ordering.mesh" % (mm.OUT, name), m, 2, kws)
        mm.write_binary("%s/%s-q4-ordering-v3-le.meshb" % (mm.OUT, name), m, 3, kws, False)


if __name__ == "__main__":
    main()
