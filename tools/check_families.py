#!/usr/bin/env python3
"""Check hovalid's pyramids, serendipity elements and the orders of issue 9
(25 tri21, 37 quad25, 38 quad36, 31 tet56, 93 hex125) against Gmsh's own
shape functions (an independent evaluation: Gmsh's Bergot/serendipity/Lagrange
bases, not hovalid's tables).

For random curved elements of every such type (vertices of the reference
element, high-order nodes moved by up to AMP of the size), J is sampled on a
dense grid from Gmsh's basis-function gradients (getBasisFunctions
"GradLagrange"), and hovalid's verdicts are checked:
  - valid    => every sampled J >= jmin_lower > 0;
  - invalid  => J at the witness (evaluated by Gmsh) <= tol, and jmin_lower <=
                every sampled J;
  - a sampled J < 0 => hovalid says invalid.
J is compared on hovalid's reference elements (Gmsh's [-1,1] boxes: J_hv =
2^n J_gmsh; Gmsh's pyramid, base [-1,1]^2: J_hv = 4 J_gmsh).

Needs the gmsh Python package (pip install gmsh) and build/hovalid.
Usage: python3 tools/check_families.py [--n 300] [--amp 0.3] [--types 7,14,19,118,16,17,18]
       python3 tools/check_families.py --types 25,37,38,31,93 --amp 0.1  (the orders of issue 9)
       python3 tools/check_families.py --write tests/data   (families-3d.msh, quad8.msh:
       clear-cut elements; the counts it prints go to tests/data/expected.txt)
"""
import argparse
import csv
import os
import random
import subprocess
import sys
import tempfile

import gmsh

SCALE = {"pyr": 4.0, "quad": 4.0, "hex": 8.0, "prism": 2.0, "tri": 1.0, "tet": 1.0}
FAMILY = {7: "pyr", 14: "pyr", 19: "pyr", 118: "pyr", 119: "pyr", 16: "quad", 17: "hex", 18: "prism",
          25: "tri", 37: "quad", 38: "quad", 31: "tet", 93: "hex"}
try:  # only for speed (a hex125 has 125 x 3 gradients per sample)
    import numpy
except ImportError:
    numpy = None


def sample_points(fam, rng, n):
    pts = []
    while len(pts) < n:
        if fam == "pyr":
            w = rng.random() * 0.999
            u, v = rng.uniform(-1, 1), rng.uniform(-1, 1)
            pts.append([u * (1 - w), v * (1 - w), w])
        elif fam == "quad":
            pts.append([rng.uniform(-1, 1), rng.uniform(-1, 1), 0])
        elif fam == "hex":
            pts.append([rng.uniform(-1, 1) for _ in range(3)])
        elif fam in ("tri", "tet"):
            x = [rng.random() for _ in range(2 if fam == "tri" else 3)]
            if sum(x) > 1:
                continue
            pts.append((x + [0])[:3])
        else:
            a, b = rng.random(), rng.random()
            if a + b > 1:
                continue
            pts.append([a, b, rng.uniform(-1, 1)])
    return pts


def jac(t, nodes, pts, dim):
    flat = [c for p in pts for c in p]
    _, g, _ = gmsh.model.mesh.getBasisFunctions(t, flat, "GradLagrange")
    nn = len(nodes)
    if numpy is not None:
        G = numpy.array(g).reshape(len(pts), nn, 3)[:, :, :dim]
        M = numpy.einsum("ja,qjb->qab", numpy.array(nodes)[:, :dim], G)
        return [float(x) for x in numpy.linalg.det(M)]
    out = []
    for q in range(len(pts)):
        M = [[0.0] * dim for _ in range(dim)]
        for j in range(nn):
            for a in range(dim):      # physical component
                for b in range(dim):  # reference derivative
                    M[a][b] += nodes[j][a] * g[(q * nn + j) * 3 + b]
        if dim == 2:
            out.append(M[0][0] * M[1][1] - M[0][1] * M[1][0])
        else:
            out.append(M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1])
                       - M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0])
                       + M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]))
    return out


def write_clear_cut(path, types, per, rng, amp, samples):
    """A test mesh of elements of the given types whose verdict is clear-cut
    by dense sampling of Gmsh's J: invalid when some sample is below -5 % of
    the largest |J|, valid when every sample is above 25 % of it (re-drawn
    otherwise); per of each per type.  Prints the expected counts."""
    els = []
    for t in types:
        fam = FAMILY[t]
        name, dim, order, nn, ref, npri = gmsh.model.mesh.getElementProperties(t)
        refp = [[float(c) for c in ref[i * dim:(i + 1) * dim]] for i in range(nn)]  # (floats: repr of numpy 2 scalars is not a number)
        got = {"valid": 0, "invalid": 0}
        while min(got.values()) < per:
            first = npri if npri < nn else 0
            a = amp * rng.random() * (3 if first == 0 else 1)
            nodes = [[c + (a * rng.uniform(-1, 1) if i >= first else 0) for c in p] for i, p in enumerate(refp)]
            J = jac(t, nodes, sample_points(fam, rng, samples), dim)
            big = max(abs(x) for x in J)
            v = "invalid" if min(J) < -0.05 * big else "valid" if min(J) > 0.25 * big else None
            if v and got[v] < per:
                got[v] += 1
                els.append((t, nodes))
    dim = gmsh.model.mesh.getElementProperties(types[0])[1]
    with open(path, "w") as f:
        nn_tot = sum(len(n) for _, n in els)
        f.write("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n%d\n" % nn_tot)
        k = 1
        for t, nodes in els:
            for p in nodes:
                f.write("%d %s\n" % (k, " ".join("%.17g" % c for c in (p + [0])[:3])))
                k += 1
        f.write("$EndNodes\n$Elements\n%d\n" % len(els))
        k = 1
        for e, (t, nodes) in enumerate(els):
            f.write("%d %d 2 0 1 %s\n" % (e + 1, t, " ".join(str(k + i) for i in range(len(nodes)))))
            k += len(nodes)
        f.write("$EndElements\n")
    print("%s %d %d 0" % (os.path.basename(path), per * len(types), per * len(types)))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=300)
    ap.add_argument("--amp", type=float, default=0.3)
    ap.add_argument("--samples", type=int, default=4000)
    ap.add_argument("--types", default="7,14,19,118,119,16,17,18")
    ap.add_argument("--hovalid", default="build/hovalid")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--write", metavar="DIR", help="write the clear-cut test meshes of tests/data there and stop")
    ap.add_argument("--opts", default="", help="extra hovalid options, e.g. --exact=always")
    a = ap.parse_args()
    rng = random.Random(a.seed)
    gmsh.initialize()
    gmsh.option.setNumber("General.Verbosity", 0)
    if a.write:
        write_clear_cut(os.path.join(a.write, "families-3d.msh"), [7, 14, 19, 118, 17, 18], 5, rng, 0.4, a.samples)
        write_clear_cut(os.path.join(a.write, "quad8.msh"), [16], 6, rng, 0.6, a.samples)
        gmsh.finalize()
        return 0
    bad = 0
    for t in [int(x) for x in a.types.split(",")]:
        fam = FAMILY[t]
        name, dim, order, nn, ref, npri = gmsh.model.mesh.getElementProperties(t)
        refp = [[float(c) for c in ref[i * dim:(i + 1) * dim]] for i in range(nn)]  # (floats: repr of numpy 2 scalars is not a number)
        els = []
        for e in range(a.n):
            amp = a.amp * rng.random()
            first = npri if npri < nn else 0  # linear types: move the vertices
            nodes = [[c + (amp * rng.uniform(-1, 1) if i >= first else 0) for c in p] for i, p in enumerate(refp)]
            els.append(nodes)
        with tempfile.TemporaryDirectory() as d:
            msh, out = os.path.join(d, "m.msh"), os.path.join(d, "r.csv")
            with open(msh, "w") as f:
                f.write("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n%d\n" % (a.n * nn))
                for e, nodes in enumerate(els):
                    for i, p in enumerate(nodes):
                        f.write("%d %s\n" % (e * nn + i + 1, " ".join(repr(float(c)) for c in (p + [0])[:3])))
                f.write("$EndNodes\n$Elements\n%d\n" % a.n)
                for e in range(a.n):
                    f.write("%d %d 2 0 1 %s\n" % (e + 1, t, " ".join(str(e * nn + i + 1) for i in range(nn))))
                f.write("$EndElements\n")
            subprocess.run([a.hovalid] + a.opts.split() + ["--elements=" + out, msh], check=False, stdout=subprocess.DEVNULL)
            rows = list(csv.DictReader(open(out)))
        counts = {"valid": 0, "invalid": 0, "undecided": 0}
        for e, (nodes, r) in enumerate(zip(els, rows)):
            pts = sample_points(fam, rng, a.samples)
            J = [SCALE[fam] * j for j in jac(t, nodes, pts, dim)]
            jmin = min(J)
            lo = float(r["jmin_lower"])
            counts[r["verdict"]] += 1
            tol = 1e-9 * max(abs(x) for x in J)
            if lo > jmin + tol:
                print("type %d element %d: jmin_lower %.17g above a sampled J %.17g" % (t, e + 1, lo, jmin)); bad += 1
            if r["verdict"] == "valid" and jmin <= 0:
                print("type %d element %d: valid but sampled J %.3g" % (t, e + 1, jmin)); bad += 1
            if jmin < -tol and r["verdict"] != "invalid":
                print("type %d element %d: sampled J %.3g < 0 but %s" % (t, e + 1, jmin, r["verdict"])); bad += 1
            if r["verdict"] == "invalid":
                ref_w = [float(x) for x in r["witness"].split(":")[0].split()]
                if fam == "pyr":
                    uu, vv, ww = ref_w
                    ww = min(ww, 1 - 1e-7)  # Gmsh's gradients are singular at the apex: J there is a limit
                    g = [(2 * uu - 1) * (1 - ww), (2 * vv - 1) * (1 - ww), ww]
                elif fam in ("quad", "hex"):
                    g = [2 * x - 1 for x in ref_w]
                elif fam in ("tri", "tet"):
                    g = list(ref_w)
                else:
                    g = [ref_w[0], ref_w[1], 2 * ref_w[2] - 1]
                jw = SCALE[fam] * jac(t, nodes, [(g + [0])[:3]], dim)[0]
                if jw > 1e-6 * max(abs(x) for x in J):
                    print("type %d element %d: witness %s has J %.3g > 0" % (t, e + 1, ref_w, jw)); bad += 1
        print("type %3d %-16s %s" % (t, name, counts))
    gmsh.finalize()
    print("%d disagreements" % bad)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
