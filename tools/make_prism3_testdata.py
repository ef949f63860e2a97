#!/usr/bin/env python3
"""Make tests/data/prism3/: curved meshes of Gmsh's prisms of orders 3 and 4
(types 90 "Prism 40" and 91 "Prism 75"), valid ones and perturbed invalid ones,
with the expected verdicts.

Needs the gmsh Python package and numpy; `make test` does not (it reads the
committed files).  Run from the repository root:
  python3 tools/make_prism3_testdata.py [build/hovalid]

Gmsh 4.15 writes these types but cannot evaluate them (getJacobians fails:
"FaceClosureFull not implemented for prisms of order 3"), so the verdicts come
from an evaluation of our own that shares nothing with hovalid's tables: per
element, the interpolant in the monomials u^a v^b w^c (a + b <= p, c <= p)
fitted to the nodes at Gmsh's node points (tools/gen_tables.py's
gmsh_prism_monomials, checked there against Gmsh's mesher), and its exact
derivatives, J sampled on a (4p + 1)-point grid per direction of the triangle
and of the segment plus 200 random points: a sample < 0 proves an element
invalid; every sample > 0 is taken as valid.  The meshes are re-drawn until
every element is clear-cut (min |J| sample away from 0 at the 1e-3 level of
max |J|) and both verdicts occur.  With a hovalid binary given, its CSV must
agree element by element and each witness must have J <= 0 in this
evaluation (to 1e-9 of the element's scale).
tests/data/prism3/expected.txt lists  file valid invalid skipped.
"""
import csv
import os
import random
import subprocess
import sys
import tempfile
import gmsh
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from gen_tables import gmsh_prism_monomials  # noqa: E402
from make_testdata import nskipped  # noqa: E402

OUT = "tests/data/prism3"
TYPES = {3: 90, 4: 91}


def mono(p):
    return [(a, b, c) for a in range(p + 1) for b in range(p + 1 - a) for c in range(p + 1)]


def vand(p, X):
    """monomial values and their three derivatives at points X (n x 3,
    hovalid's u, v in the triangle, w in [0, 1])"""
    M = mono(p)
    u, v, w = X[:, 0:1], X[:, 1:2], X[:, 2:3]
    A = np.array([a for a, _, _ in M]); B = np.array([b for _, b, _ in M]); C = np.array([c for _, _, c in M])
    pw = lambda t, e: np.where(e >= 0, t ** np.maximum(e, 0), 0.0)
    V = pw(u, A) * pw(v, B) * pw(w, C)
    Du = A * pw(u, A - 1) * pw(v, B) * pw(w, C)
    Dv = B * pw(u, A) * pw(v, B - 1) * pw(w, C)
    Dw = C * pw(u, A) * pw(v, B) * pw(w, C - 1)
    return V, Du, Dv, Dw


class Evaluator:
    def __init__(self, p):
        self.p = p
        nodes = np.array(gmsh_prism_monomials(p), dtype=float) / p
        V, _, _, _ = vand(p, nodes)
        self.Vinv = np.linalg.inv(V)  # coefficients = Vinv @ node values

    def jac(self, xyz, X):
        """J at points X of the element with nodes xyz (n x 3, Gmsh's order)"""
        coef = self.Vinv @ xyz
        _, Du, Dv, Dw = vand(self.p, X)
        G = np.stack([Du @ coef, Dv @ coef, Dw @ coef], axis=1)  # points x (d/du, d/dv, d/dw) x xyz
        return np.linalg.det(G)


def samples(p, rng):
    n = 4 * p
    pts = [(i / n, j / n, k / n) for i in range(n + 1) for j in range(n + 1 - i) for k in range(n + 1)]
    while len(pts) < (n + 1) * (n + 2) // 2 * (n + 1) + 200:
        u, v = rng.random(), rng.random()
        if u + v <= 1:
            pts.append((u, v, rng.random()))
    return np.array(pts)


def elements():
    """[(tag, p, node tags)] of the prisms of order 3-4 in the model"""
    out = []
    for p, t in TYPES.items():
        try:
            et, nt = gmsh.model.mesh.getElementsByType(t)
        except Exception:
            continue
        nn = len(nt) // max(len(et), 1)
        out += [(int(e), p, [int(x) for x in nt[i * nn:(i + 1) * nn]]) for i, e in enumerate(et)]
    return out


def measure(ev, pts):
    tags, coord, _ = gmsh.model.mesh.getNodes()
    xyz = {int(t): coord[3 * i:3 * i + 3] for i, t in enumerate(tags)}
    out = {}
    for tag, p, nodes in elements():
        J = ev[p].jac(np.array([xyz[n] for n in nodes]), pts[p])
        out[tag] = (J.min(), np.abs(J).max() or 1.0)
    return out


def classify(m):
    return {t: (-1 if mn < -1e-3 * s else 1 if mn > 1e-3 * s else 0) for t, (mn, s) in m.items()}


def perturb(frac, rng):
    """move every high-order node of the prisms by up to frac (seeded); the 6 corners stay"""
    tags, coord, _ = gmsh.model.mesh.getNodes()
    ho, corner = set(), set()
    for _, _, nodes in elements():
        corner.update(nodes[:6])
        ho.update(nodes[6:])
    for i, t in enumerate(tags):
        if int(t) in ho and int(t) not in corner:
            x = [float(c) + frac * (2 * rng.random() - 1) for c in coord[3 * i:3 * i + 3]]
            gmsh.model.mesh.setNode(t, x, [])


def build(order, size, layers):
    """a cylinder: a disk of triangles extruded in layers (prisms; the lateral
    face curved), raised to the order"""
    gmsh.model.add("cyl%d" % order)
    gmsh.option.setNumber("Mesh.MeshSizeMin", size)
    gmsh.option.setNumber("Mesh.MeshSizeMax", size)
    d = gmsh.model.occ.addDisk(0, 0, 0, 1, 1)
    gmsh.model.occ.extrude([(2, d)], 0, 0, 0.6, numElements=[layers], recombine=True)
    gmsh.model.occ.synchronize()
    gmsh.model.mesh.generate(3)
    gmsh.model.mesh.setOrder(order)


# name, order, mesh size, layers, perturbation, MSH version, binary
CASES = [("cyl-prism40.msh", 3, 0.6, 2, 0.018, 4.1, 0),
         ("cyl-prism40-v22.msh", 3, 0.6, 1, 0.03, 2.2, 1),
         ("cyl-prism75.msh", 4, 0.7, 2, 0.0085, 4.1, 1)]


def check_hovalid(hv, path, m, ev, pts_unused):
    """hovalid's verdict per element equals ours; its witnesses have J <= 0 here"""
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "e.csv")
        subprocess.run([hv, "-j", "1", "--elements=" + out, path], stdout=subprocess.DEVNULL, check=False)
        rows = list(csv.DictReader(open(out)))
    tags, coord, _ = gmsh.model.mesh.getNodes()
    xyz = {int(t): coord[3 * i:3 * i + 3] for i, t in enumerate(tags)}
    el = {tag: (p, nodes) for tag, p, nodes in elements()}
    seen = 0
    for r in rows:
        tag = int(r["element"])
        if tag not in el:
            continue
        seen += 1
        mine = classify({tag: m[tag]})[tag]
        assert (r["verdict"] == "valid") == (mine == 1), (path, tag, r["verdict"], m[tag])
        if r["verdict"] == "invalid":
            x = np.array([[float(c) for c in r["witness"].split(":")[0].split()]])
            p, nodes = el[tag]
            j = ev[p].jac(np.array([xyz[n] for n in nodes]), x)[0]
            assert j <= 1e-9 * m[tag][1], (path, tag, r["witness"], j)
    assert seen == len(el), (path, seen, len(el))


def main():
    hv = sys.argv[1] if len(sys.argv) > 1 else None
    gmsh.initialize()
    gmsh.option.setNumber("General.Verbosity", 0)
    gmsh.option.setNumber("General.NumThreads", 1)
    rng = random.Random(20261217)
    ev = {p: Evaluator(p) for p in TYPES}
    pts = {p: samples(p, rng) for p in TYPES}
    os.makedirs(OUT, exist_ok=True)
    lines = []
    for name, order, size, layers, frac, ver, binary in CASES:
        build(order, size, layers)
        for attempt in range(200):
            gmsh.model.mesh.setOrder(1)
            gmsh.model.mesh.setOrder(order)
            perturb(frac, rng)
            m = measure(ev, pts)
            r = classify(m)
            if all(x != 0 for x in r.values()) and -1 in r.values() and 1 in r.values():
                break
        else:
            raise SystemExit("%s: no clear-cut draw" % name)
        gmsh.option.setNumber("Mesh.MshFileVersion", ver)
        gmsh.option.setNumber("Mesh.Binary", binary)
        path = os.path.join(OUT, name)
        gmsh.write(path)
        if hv:
            check_hovalid(hv, path, m, ev, pts)
        v = sum(1 for x in r.values() if x == 1)
        iv = sum(1 for x in r.values() if x == -1)
        lines.append("%s %d %d %d" % (name, v, iv, nskipped(3)))
        print(lines[-1], "(attempt %d)" % attempt, file=sys.stderr)
        gmsh.model.remove()
    gmsh.finalize()
    with open(os.path.join(OUT, "expected.txt"), "w") as f:
        f.write("# file valid invalid skipped -- by tools/make_prism3_testdata.py "
                "(our own J of Gmsh's nodes sampled densely; Gmsh cannot evaluate these types)\n")
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
