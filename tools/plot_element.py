#!/usr/bin/env python3
"""Draw one element of a Gmsh mesh as hovalid sees it: a PNG of the element
with its curved edges (2D) or curved faces (3D), coloured by the Jacobian
determinant J sampled over it (for looking only: the proof is hovalid's), the
nodes and the Bezier control net faint, and hovalid's witness point -- where J
<= 0 is proved -- marked.  hovalid's verdict and bounds go in the title.

Needs the gmsh, numpy and matplotlib Python packages (tools/ may use PyPI; make
test does not run this).  Gmsh reads the file and evaluates the element's
shape functions; hovalid (built) certifies it.

Usage: plot_element.py MESH.msh ELEMENT_ID [-o out.png] [--hovalid build/hovalid]"""
import argparse
import csv
import math
import os
import subprocess
import sys
import tempfile

import numpy as np
import gmsh
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib import colors  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402,F401


def hovalid_row(hv, mesh, eid):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "e.csv")
        subprocess.run([hv, "--elements=" + out, mesh], stdout=subprocess.DEVNULL, check=False)
        for r in csv.DictReader(open(out)):
            if int(r["element"]) == eid:
                return r
    sys.exit("element %d: not in hovalid's CSV (not an element of %s?)" % (eid, mesh))


# hovalid's reference elements are Gmsh's for simplices and prisms; Gmsh's
# quadrangles and hexahedra are [-1, 1]^n where hovalid's are [0, 1]^n
def to_gmsh(ref, family):
    return [2 * x - 1 for x in ref] if family in ("Quadrangle", "Hexahedron") else list(ref)


def from_gmsh(uvw, family):
    return [(x + 1) / 2 for x in uvw] if family in ("Quadrangle", "Hexahedron") else list(uvw)


class Element:
    def __init__(self, eid):
        etype, nodes, _, _ = gmsh.model.mesh.getElement(eid)
        self.etype = etype
        name, self.dim, self.order, self.nn, self.local, _ = gmsh.model.mesh.getElementProperties(etype)
        self.family = gmsh.model.mesh.getElementProperties(etype)[0].split()[0]
        self.xyz = np.array([gmsh.model.mesh.getNode(t)[0] for t in nodes])
        self.local = np.array(self.local).reshape(self.nn, -1)
        self.name = name

    def eval(self, uvw):
        """x and J at Gmsh reference points uvw (m x 3)"""
        uvw = np.asarray(uvw, float)
        flat = list(uvw.reshape(-1))
        _, f, _ = gmsh.model.mesh.getBasisFunctions(self.etype, flat, "Lagrange")
        _, g, _ = gmsh.model.mesh.getBasisFunctions(self.etype, flat, "GradLagrange")
        m = len(uvw)
        f = np.array(f).reshape(m, self.nn)
        g = np.array(g).reshape(m, self.nn, 3)
        x = f @ self.xyz
        D = np.einsum("mnk,nc->mck", g, self.xyz)  # dx_c / du_k
        d = self.dim
        if d == 2 and np.ptp(self.xyz[:, 2]) == 0:
            J = D[:, 0, 0] * D[:, 1, 1] - D[:, 0, 1] * D[:, 1, 0]
        elif d == 2:  # a surface: |n| with the sign of n . n0 (n0: the vertex normal)
            n = np.cross(D[:, :, 0], D[:, :, 1])
            v = self.xyz
            n0 = np.cross(v[1] - v[0], v[2] - v[0]) if self.family == "Triangle" else np.cross(v[2] - v[0], v[3] - v[1])
            J = n @ n0 / (np.linalg.norm(n0) or 1)
        else:
            J = np.linalg.det(D[:, :, :3])
        return x, J


def control_net(el):
    """the Bezier control points of a 2D Lagrange element (solve the Bernstein
    collocation at its nodes) and the unit steps of their lattice, for the faint net"""
    p = el.order
    if el.family == "Triangle":
        lat = [tuple(int(round(p * c)) for c in el.local[i][:2]) for i in range(el.nn)]
        def B(a, u, v):
            i, j = a
            kk = p - i - j
            return math.factorial(p) / (math.factorial(i) * math.factorial(j) * math.factorial(kk)) * u ** i * v ** j * (1 - u - v) ** kk
        uv = [(el.local[i][0], el.local[i][1]) for i in range(el.nn)]
    else:
        lat = [tuple(int(round(p * (c + 1) / 2)) for c in el.local[i][:2]) for i in range(el.nn)]
        def B(a, u, v):
            return math.comb(p, a[0]) * u ** a[0] * (1 - u) ** (p - a[0]) * math.comb(p, a[1]) * v ** a[1] * (1 - v) ** (p - a[1])
        uv = [((el.local[i][0] + 1) / 2, (el.local[i][1] + 1) / 2) for i in range(el.nn)]
    if len(set(lat)) != el.nn:  # serendipity: no net of its own
        return None, []
    V = np.array([[B(a, u, v) for a in lat] for (u, v) in uv])
    C = np.linalg.solve(V, el.xyz)
    where = {a: i for i, a in enumerate(lat)}
    steps = [(1, 0), (0, 1)] + ([(1, -1)] if el.family == "Triangle" else [])
    edges = [(i, where[(a[0] + d[0], a[1] + d[1])]) for a, i in where.items() for d in steps
             if (a[0] + d[0], a[1] + d[1]) in where]
    return C, edges


def ref_samples(family, k):
    """sample points and triangles over the reference element (Gmsh coordinates, 2D)"""
    if family == "Triangle":
        pts = [(i / k, j / k, 0) for j in range(k + 1) for i in range(k + 1 - j)]
    else:
        pts = [(-1 + 2 * i / k, -1 + 2 * j / k, 0) for j in range(k + 1) for i in range(k + 1)]
    return np.array(pts)


def boundary(family, k):
    if family == "Triangle":
        t = np.linspace(0, 1, k)
        return np.concatenate([np.c_[t, 0 * t, 0 * t], np.c_[1 - t, t, 0 * t], np.c_[0 * t, 1 - t, 0 * t]])
    t = np.linspace(-1, 1, k)
    o = np.ones_like(t)
    return np.concatenate([np.c_[t, -o, 0 * t], np.c_[o, t, 0 * t], np.c_[-t, o, 0 * t], np.c_[-o, -t, 0 * t]])


def faces3d(family, k):
    """each face of a 3D reference element as a grid of Gmsh reference points (list of (P, tris))"""
    out = []

    def tri_face(a, b, c):
        P, T = [], []
        idx = {}
        for j in range(k + 1):
            for i in range(k + 1 - j):
                idx[i, j] = len(P)
                P.append(np.array(a) + (np.array(b) - a) * i / k + (np.array(c) - a) * j / k)
        for j in range(k):
            for i in range(k - j):
                T.append((idx[i, j], idx[i + 1, j], idx[i, j + 1]))
                if i + j + 1 < k:
                    T.append((idx[i + 1, j], idx[i + 1, j + 1], idx[i, j + 1]))
        return np.array(P), T

    def quad_face(a, b, c, d):
        P, T = [], []
        for j in range(k + 1):
            for i in range(k + 1):
                s, t = i / k, j / k
                P.append((1 - s) * (1 - t) * np.array(a) + s * (1 - t) * np.array(b) + s * t * np.array(c) + (1 - s) * t * np.array(d))
        for j in range(k):
            for i in range(k):
                q = j * (k + 1) + i
                T += [(q, q + 1, q + k + 2), (q, q + k + 2, q + k + 1)]
        return np.array(P), T

    if family == "Tetrahedron":
        v = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
        for f in ((0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)):
            out.append(tri_face(*[v[i] for i in f]))
    elif family == "Hexahedron":
        v = [(-1, -1, -1), (1, -1, -1), (1, 1, -1), (-1, 1, -1), (-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]
        for f in ((0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)):
            out.append(quad_face(*[v[i] for i in f]))
    elif family == "Prism":
        v = [(0, 0, -1), (1, 0, -1), (0, 1, -1), (0, 0, 1), (1, 0, 1), (0, 1, 1)]
        out.append(tri_face(v[0], v[2], v[1]))
        out.append(tri_face(v[3], v[4], v[5]))
        for f in ((0, 1, 4, 3), (1, 2, 5, 4), (2, 0, 3, 5)):
            out.append(quad_face(*[v[i] for i in f]))
    else:
        sys.exit("plot_element.py draws triangles, quadrangles, tetrahedra, hexahedra and prisms")
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("mesh")
    ap.add_argument("element", type=int)
    ap.add_argument("-o", "--output")
    ap.add_argument("--hovalid", default=os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "build", "hovalid"))
    a = ap.parse_args()
    row = hovalid_row(a.hovalid, a.mesh, a.element)
    gmsh.initialize(["-v", "0"] if hasattr(gmsh, "initialize") else None)
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.open(a.mesh)
    el = Element(a.element)
    title = "element %d (%s): %s%s, min J in [%.4g, %.4g]" % (
        a.element, row["type"], row["verdict"], " (%s)" % row["status"] if row["verdict"] == "invalid" else "",
        float(row["jmin_lower"]), float(row["jmin_upper"]))
    wit = None
    if row["witness"]:
        ref = [float(v) for v in row["witness"].split(":")[0].split()]
        wit = [float(v) for v in row["witness"].split(":")[1].split()]
    k = 40
    fig = plt.figure(figsize=(6.4, 5.2), dpi=90)
    if el.dim == 2:
        ax = fig.add_subplot(111)
        P = ref_samples(el.family, k)
        x, J = el.eval(P)
        lim = max(abs(J).max(), 1e-300)
        norm = colors.TwoSlopeNorm(vcenter=0, vmin=min(J.min(), -lim * 1e-3), vmax=max(J.max(), lim * 1e-3))
        tc = ax.tripcolor(x[:, 0], x[:, 1], J, shading="gouraud", cmap="RdBu", norm=norm)
        xb, _ = el.eval(boundary(el.family, 120))
        ax.plot(xb[:, 0], xb[:, 1], "k-", lw=1.2)
        C, edges = control_net(el)
        if C is not None:
            for i, j in edges:
                ax.plot(C[[i, j], 0], C[[i, j], 1], "-", color="0.5", lw=0.6, alpha=0.45)
            ax.plot(C[:, 0], C[:, 1], "s", color="0.5", ms=2.5, alpha=0.45, label="Bezier control net")
        ax.plot(el.xyz[:, 0], el.xyz[:, 1], "o", color="0.2", ms=3, alpha=0.7, label="nodes")
        if wit:
            ax.plot([wit[0]], [wit[1]], "*", color="gold", mec="k", ms=15, label="witness: J <= 0 proved")
        ax.set_aspect("equal")
        ax.legend(loc="best", fontsize=8)
        fig.colorbar(tc, ax=ax, label="J (sampled)")
    else:
        ax = fig.add_subplot(111, projection="3d")
        allJ, polys = [], []
        for P, T in faces3d(el.family, 14):
            x, J = el.eval(P)
            for t in T:
                polys.append(x[list(t)])
                allJ.append(J[list(t)].mean())
        allJ = np.array(allJ)
        lim = max(abs(allJ).max(), 1e-300)
        norm = colors.TwoSlopeNorm(vcenter=0, vmin=min(allJ.min(), -lim * 1e-3), vmax=max(allJ.max(), lim * 1e-3))
        cm = plt.get_cmap("RdBu")
        pc = Poly3DCollection(polys, facecolors=cm(norm(allJ)), edgecolors="none", alpha=0.55)
        ax.add_collection3d(pc)
        ax.scatter(el.xyz[:, 0], el.xyz[:, 1], el.xyz[:, 2], s=6, c="0.3", alpha=0.6)
        if wit:
            ax.scatter([wit[0]], [wit[1]], [wit[2]], marker="*", s=250, c="gold", edgecolors="k")
        lo, hi = el.xyz.min(0), el.xyz.max(0)
        c, r = (lo + hi) / 2, (hi - lo).max() / 2 or 1
        ax.set_xlim(c[0] - r, c[0] + r); ax.set_ylim(c[1] - r, c[1] + r); ax.set_zlim(c[2] - r, c[2] + r)
        m = plt.cm.ScalarMappable(norm=norm, cmap=cm)
        fig.colorbar(m, ax=ax, label="J on the faces (sampled)", shrink=0.7)
    ax.set_title(title, fontsize=9)
    out = a.output or "element-%d.png" % a.element
    fig.tight_layout()
    fig.savefig(out)
    gmsh.finalize()
    print(out)


if __name__ == "__main__":
    main()
