#!/usr/bin/env python3
"""MFEM's L2 pyramids, measured with MFEM itself (PyMFEM 4.10): what
src/io/mfem_mesh.c relies on for L2 spaces on pyramids.  Asserts, and prints
the measured errors:

 1. L2_T2_3D_Pp (Positive), p = 1..4: the functions (CalcShape at 200 random
    points) are H1Pos_3D_Pp's, dof i of the L2 element being the H1Pos dof
    of the i-th point (i, j, k) of Bergot's lattice in lexicographic order
    (i fastest, then j, then k; i, j <= p - k): so the reader certifies it as
    H1Pos's pyramid with the L2 layout.  (MFEM's GetNodes of this element
    has z = 0 at every node, and SetNodalFESpace onto it makes a straight
    pyramid flat: measured below.)
 2. The other bases (L2_T1 Gauss-Lobatto, L2_T4 closed uniform, L2_
    Gauss-Legendre), p = 1..4: L2_FuentesPyramidElement, (p + 1)^3 dofs
    (i, j, k), i fastest, at (op_i (1 - a op_k), op_j (1 - a op_k), a op_k),
    op the basis' 1D points, a = 1 for the open basis and the largest
    Gauss-Legendre point of p + 1 for the closed ones (no dof at the apex);
    the functions are l_i(u) l_j(v) L_k(w) in the collapsed coordinates
    (u = x / (1 - z), v = y / (1 - z), w = z; l at op, L at a op): the
    collapsed cube's Q_p, nodal; at the apex itself MFEM evaluates the mean
    over (u, v) of the w = 1 slice.
 3. What that means for a mesh: SetCurvature(p, true) (L2_T1) of a straight
    pyramid mesh, warped by MFEM's Transform: x(u, v, w) has a different limit
    in every direction (u, v) at the apex (the slice x(u, v, 1) is not one
    point) and MFEM's own det J runs to +-infinity there (printed: det J at
    w = 1 - 1e-7); unwarped, the map is the straight one (det J = 0.5 up to
    rounding).  So hovalid reads these pyramids and skips them.

Usage: /tmp/mfemvenv/bin/python tools/mfem_l2_pyramid.py"""
import math
import random

import numpy
import mfem.ser as mfem

PYR = mfem.Geometry.PYRAMID


def shape(fe, x):
    ip = mfem.IntegrationPoint()
    ip.Set3(*x)
    s = mfem.Vector(fe.GetDof())
    fe.CalcShape(ip, s)
    return list(s.GetDataArray())


def nodes(fe):
    ir = fe.GetNodes()
    return [(ir.IntPoint(i).x, ir.IntPoint(i).y, ir.IntPoint(i).z) for i in range(ir.GetNPoints())]


def lag(pts, i, t):
    r = 1.0
    for j, q in enumerate(pts):
        if j != i:
            r *= (t - q) / (pts[i] - q)
    return r


def bergot_pos(p, a, x):
    """H1Pos's pyramid function of lattice point a = (i, j, k) at x (docs/method.md)"""
    i, j, k = a
    w = x[2]
    u, v = x[0] / (1 - w), x[1] / (1 - w)
    b = lambda n, r, t: math.comb(n, r) * t ** r * (1 - t) ** (n - r)
    return b(p - k, i, u) * b(p - k, j, v) * b(p, k, w)


def collapsed(rnd):
    u, v, w = rnd.random(), rnd.random(), rnd.random()
    return (u * (1 - w), v * (1 - w), w)


def positive(rnd):
    for p in range(1, 5):
        l2, h1 = mfem.L2_FECollection(p, 3, mfem.BasisType.Positive), mfem.H1Pos_FECollection(p, 3)
        fl, fh = l2.FiniteElementForGeometry(PYR), h1.FiniteElementForGeometry(PYR)
        lat = [(i, j, k) for k in range(p + 1) for j in range(p + 1 - k) for i in range(p + 1 - k)]
        assert fl.GetDof() == len(lat) == fh.GetDof()
        pts = [collapsed(rnd) for _ in range(200)]
        SL, SH = [shape(fl, x) for x in pts], [shape(fh, x) for x in pts]
        # L2 dof i against the analytic function of lattice point i (lexicographic)
        err = max(abs(SL[t][o] - bergot_pos(p, a, pts[t])) for t in range(len(pts)) for o, a in enumerate(lat))
        # H1Pos: the same functions (matched by value: MFEM's GetNodes are not reliable here)
        perm = [min(range(len(lat)), key=lambda j: max(abs(SL[t][i] - SH[t][j]) for t in range(len(pts))))
                for i in range(len(lat))]
        eh = max(abs(SL[t][i] - SH[t][perm[i]]) for t in range(len(pts)) for i in range(len(lat)))
        assert err < 1e-14 and eh < 1e-14 and sorted(perm) == list(range(len(lat))), (p, err, eh)
        zs = sorted(set(x[2] for x in nodes(fl)))
        print("%s: %d dofs, |dof i - B^(p-k)_i(u) B^(p-k)_j(v) B^p_k(w) of lattice point i (lexicographic)| <= %.1e,"
              " |L2_T2 - H1Pos (matched)| <= %.1e at 200 points; GetNodes' z values %s" % (l2.Name(), fl.GetDof(), err, eh, zs))
    for name in ("H1Pos_3D_P2", "L2_T2_3D_P2"):
        m = mfem.Mesh.MakeCartesian3D(1, 1, 1, mfem.Element.PYRAMID, 1.0, 1.0, 1.0)
        fec = mfem.FiniteElementCollection.New(name)
        fes = mfem.FiniteElementSpace(m, fec, 3, mfem.Ordering.byVDIM)
        m.SetNodalFESpace(fes)
        lo = min(det(m, e, (0.2, 0.2, 0.3)) for e in range(m.GetNE()))
        print("  straight 6-pyramid cube after SetNodalFESpace(%s): least det J at (0.2, 0.2, 0.3) %g" % (name, lo))


def det(m, e, x):
    T = m.GetElementTransformation(e)
    ip = mfem.IntegrationPoint()
    ip.Set3(*x)
    T.SetIntPoint(ip)
    return T.Jacobian().Det()


def fuentes(rnd):
    for bt, nm, closed in ((mfem.BasisType.GaussLobatto, "L2_T1", True), (mfem.BasisType.ClosedUniform, "L2_T4", True),
                           (mfem.BasisType.GaussLegendre, "L2_", False)):
        for p in range(1, 5):
            fec = mfem.L2_FECollection(p, 3, bt)
            fe = fec.FiniteElementForGeometry(PYR)
            N = nodes(fe)
            assert len(N) == (p + 1) ** 3
            gl = list(0.5 * (1 + numpy.polynomial.legendre.leggauss(p + 1)[0]))
            op = [N[i][0] for i in range(p + 1)] if closed else gl
            a = gl[-1] if closed else 1.0
            wn = [a * q for q in op]
            idx = [(i, j, k) for k in range(p + 1) for j in range(p + 1) for i in range(p + 1)]
            ne = max(max(abs(c - d) for c, d in zip((op[i] * (1 - wn[k]), op[j] * (1 - wn[k]), wn[k]), N[o]))
                     for o, (i, j, k) in enumerate(idx))
            fe_err = 0.0
            for _ in range(100):
                u, v, w = rnd.random(), rnd.random(), rnd.random()
                s = shape(fe, (u * (1 - w), v * (1 - w), w))
                fe_err = max(fe_err, max(abs(s[o] - lag(op, i, u) * lag(op, j, v) * lag(wn, k, w))
                                         for o, (i, j, k) in enumerate(idx)))
            gx, gw = numpy.polynomial.legendre.leggauss(p + 2)
            gx, gw = 0.5 * (1 + gx), 0.5 * gw
            mean = [sum(gw[q] * lag(op, i, gx[q]) for q in range(p + 2)) for i in range(p + 1)]
            s = shape(fe, (0, 0, 1))
            ap = max(abs(s[o] - mean[i] * mean[j] * lag(wn, k, 1)) for o, (i, j, k) in enumerate(idx))
            assert ne < 1e-15 and fe_err < 1e-13 and ap < 1e-13, (nm, p, ne, fe_err, ap)
            print("%s: %d dofs; node formula %.1e, a = %.16g; |shape - l_i(u) l_j(v) L_k(w)| <= %.1e at 100"
                  " points; apex: the mean over (u, v), %.1e" % (fec.Name(), len(N), ne, a, fe_err, ap))


class Warp(mfem.VectorPyCoefficient):
    def __init__(self):
        mfem.VectorPyCoefficient.__init__(self, 3)

    def EvalValue(self, x):
        return [x[0] + 0.05 * math.sin(math.pi * x[1]) + 0.02 * x[2] * x[2],
                x[1] + 0.04 * math.sin(2.0 * x[2]) - 0.02 * x[0] * x[0],
                x[2] + 0.05 * math.cos(1.5 * x[0]) * x[1]]


def apex():
    for p in (1, 2, 3):
        for warp in (False, True):
            m = mfem.Mesh.MakeCartesian3D(1, 1, 1, mfem.Element.PYRAMID, 1.0, 1.0, 1.0)
            m.SetCurvature(p, True, 3, mfem.Ordering.byVDIM)
            name = m.GetNodes().FESpace().FEColl().Name()
            if warp:
                m.Transform(Warp())
            spread, dets = 0.0, []
            w = 1 - 1e-7
            for e in range(m.GetNE()):
                T = m.GetElementTransformation(e)
                pts = []
                for u, v in ((0, 0), (1, 0), (0, 1), (1, 1), (0.5, 0.3)):
                    ip = mfem.IntegrationPoint()
                    ip.Set3(u * (1 - w), v * (1 - w), w)
                    T.SetIntPoint(ip)
                    pts.append(list(T.Transform(ip, mfem.Vector(3))))
                    dets.append(T.Jacobian().Det())
                spread = max(spread, max(max(abs(a[c] - b[c]) for c in range(3)) for a in pts for b in pts))
            print("SetCurvature(%d, true) -> %s, %s: at w = 1 - 1e-7 the points of 5 directions %.1e apart, det J in"
                  " [%.3g, %.3g]" % (p, name, "warped" if warp else "straight", spread, min(dets), max(dets)))


def main():
    rnd = random.Random(1)
    positive(rnd)
    fuentes(rnd)
    apex()


if __name__ == "__main__":
    main()
