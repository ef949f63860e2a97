#!/usr/bin/env python3
"""Write tests/data/mfem/pyr-tet-{h1pos-p2,h1pos-p3,h1-p2}.mesh with MFEM itself
(PyMFEM): one pyramid and one tetrahedron on its face (1, 2, 4), curved by
MFEM's H1Pos_ (Bernstein) or H1_ collection of that order (nodes: MFEM's
interpolation of the straight mesh).  hovalid reads them, certifies the
tetrahedron and skips the pyramid (counted as an MFEM pyramid of order p):
MFEM's pyramids have no conversion in hovalid yet (docs/method.md, "MFEM's
pyramids").  The H1Pos pyramid has Bergot's dof count (14, 30: the lattice
points), the H1 one p^3 + 3p + 1 (15 at p = 2).
Usage: /tmp/mfemvenv/bin/python tools/make_mfem_pyramid_testdata.py"""
import mfem.ser as mfem

OUT = "tests/data/mfem"


def make(kind, p, path):
    m = mfem.Mesh(3, 6, 2, 0, 3)
    for v in [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1.2, 0.8, 0.9)]:
        m.AddVertex(float(v[0]), float(v[1]), float(v[2]))
    m.AddPyramid(0, 1, 2, 3, 4, 1)
    m.AddTet(1, 2, 4, 5, 2)
    m.FinalizeTopology()
    m.Finalize(True, True)
    fec = mfem.H1_FECollection(p, 3) if kind == "h1" else mfem.H1Pos_FECollection(p, 3)
    fes = mfem.FiniteElementSpace(m, fec, 3, mfem.Ordering.byVDIM)
    m.SetNodalFESpace(fes)
    m.Print(path)


def main():
    for kind, p in (("h1pos", 2), ("h1pos", 3), ("h1", 2)):
        make(kind, p, "%s/pyr-tet-%s-p%d.mesh" % (OUT, kind, p))


if __name__ == "__main__":
    main()
