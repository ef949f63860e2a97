#!/usr/bin/env python3
"""What MFEM's pyramids are, measured with MFEM itself (PyMFEM): for the H1_
(Fuentes et al., nodal at Gauss-Lobatto points) and H1Pos_ (Bernstein)
collections of orders 1-3, the number of dofs, and whether the span of the
element's shape functions lies in
  * the tensor space Q_p of degree p in each collapsed coordinate
    (u, v, w) = (x / (1 - z), y / (1 - z), z) (MFEM's reference pyramid is
    hovalid's corner pyramid: base [0,1]^2, apex (0,0,1)), and
  * Bergot's space, Gmsh's pyramids: u^i v^j (1 - w)^max(i,j) w^k,
    k <= p - max(i, j),
by least squares on 500 random points (residual ~1e-13: inside; ~0.5: not);
and whether the fitted polynomials are constant on the top face w = 1 (the
apex), which makes the map a collapsed hexahedron whose top layer is the apex
(docs/method.md, "Pyramids").  H1's node positions are printed for order 2
(rational: then an exact conversion exists).  This is the evidence of
docs/method.md's "MFEM's pyramids"; hovalid certifies H1 of orders 2 and 3 (pyr15mfem, pyr37mfem;
the space of the latter: tools/fuentes_pyramid.py).
Usage: /tmp/mfemvenv/bin/python tools/mfem_pyramid_space.py
"""
from fractions import Fraction
import numpy as np
import mfem.ser as mfem


def main():
    rng = np.random.default_rng(1)
    for kind in ("H1", "H1Pos"):
        for p in (1, 2, 3):
            # the collection must outlive the element (PyMFEM frees it with the collection)
            fec = mfem.H1_FECollection(p, 3) if kind == "H1" else mfem.H1Pos_FECollection(p, 3)
            fe = fec.FiniteElementForGeometry(mfem.Geometry.PYRAMID)
            nd = fe.GetDof()
            P, S = [], []
            for _ in range(500):
                u, v, w = rng.random(3)
                w *= 0.97
                ip = mfem.IntegrationPoint()
                ip.Set3(u * (1 - w), v * (1 - w), w)
                s = mfem.Vector(nd)
                fe.CalcShape(ip, s)
                P.append((u, v, w))
                S.append(s.GetDataArray().copy())
            S = np.array(S)
            q = [(a, b, c) for a in range(p + 1) for b in range(p + 1) for c in range(p + 1)]
            BQ = np.array([[u ** a * v ** b * w ** c for a, b, c in q] for u, v, w in P])
            berg = [(i, j, k) for i in range(p + 1) for j in range(p + 1) for k in range(p - max(i, j) + 1)]
            BB = np.array([[u ** i * v ** j * (1 - w) ** max(i, j) * w ** k for i, j, k in berg] for u, v, w in P])
            cq = np.linalg.lstsq(BQ, S, rcond=None)[0]
            cb = np.linalg.lstsq(BB, S, rcond=None)[0]
            top = np.array([[u ** a * v ** b for a, b, c in q] for u, v in rng.random((20, 2))]) @ cq
            print("%-5s order %d: %2d dofs; Q%d residual %.1e, Bergot (%d functions) residual %.1e; "
                  "on w = 1 the fitted functions vary by %.1e over 20 directions"
                  % (kind, p, nd, p, np.abs(BQ @ cq - S).max(), len(berg), np.abs(BB @ cb - S).max(),
                     np.abs(top - top[0]).max()))
            if kind == "H1" and p == 2:
                ir = fe.GetNodes()
                pts = [(ir.IntPoint(i).x, ir.IntPoint(i).y, ir.IntPoint(i).z) for i in range(ir.GetNPoints())]
                print("      nodes (x, y, z):", " ".join("(%s)" % ",".join(str(Fraction(c).limit_denominator(100))
                                                                      for c in x) for x in pts))


if __name__ == "__main__":
    main()
