#!/usr/bin/env python3
"""Make tests/data/order5/: one small curved mesh per element type of issue 9
(Gmsh 25 tri21, 37 quad25, 38 quad36, 31 tet56, 93 hex125), with the expected
verdicts, and (--compare DIR) larger meshes of the same kinds for a comparison
with Gmsh's minDetJac.

Needs the gmsh Python package; `make test` does not (it reads the committed
files).  Run from the repository root:
  python3 tools/make_order5_testdata.py               # tests/data/order5/*
  python3 tools/make_order5_testdata.py --compare DIR # DIR/*.msh, DIR/*.gmsh.csv

Expected verdicts by Gmsh's own code, as tools/make_testdata.py does: J sampled
with getJacobians on a reference grid of 3p + 1 points per direction (vertices
included; a sample < 0 proves the element invalid), and Gmsh's minDetJac > 0
with every sample > 0 taken as valid.  The small meshes are re-drawn until
every element is clear-cut (|J| away from 0 at the 1e-3 level) and both verdicts
occur.  tests/data/order5/expected.txt lists  file valid invalid skipped.
--compare writes per element  tag,mindetjac,min_sample  (no re-drawing, every
element kept).
"""
import os
import random
import sys
import gmsh

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from make_testdata import grid, nskipped  # noqa: E402  (one grid and one skipped count for every generator)

OUT = "tests/data/order5"
SHAPE = {25: "tri", 37: "quad", 38: "quad", 31: "tet", 93: "hex"}


def measure(dim):
    """per element tag: (minDetJac, min sampled J, max |sampled J|)"""
    out = {}
    types, tags, _ = gmsh.model.mesh.getElements(dim)
    for t, tg in zip(types, tags):
        if t not in SHAPE:
            continue
        order = gmsh.model.mesh.getElementProperties(t)[2]
        pts = grid(dim, SHAPE[t], 3 * order)
        jac, det, _ = gmsh.model.mesh.getJacobians(t, pts)
        npt = len(pts) // 3
        q = gmsh.model.mesh.getElementQualities(list(tg), "minDetJac")
        for e, tag in enumerate(tg):
            vals = []
            for p in range(npt):
                J = jac[(e * npt + p) * 9:(e * npt + p + 1) * 9]
                vals.append(J[0] * J[4] - J[3] * J[1] if dim == 2 else det[e * npt + p])
            out[tag] = (q[e], min(vals), max(abs(v) for v in vals) or 1.0)
    return out


def classify(m):
    res = {}
    for tag, (q, mn, scale) in m.items():
        if mn < -1e-3 * scale:
            res[tag] = -1
        elif mn > 1e-3 * scale and q > 1e-3 * scale:
            res[tag] = 1
        else:
            res[tag] = 0
    return res


def perturb(dim, frac, rng):
    """move every high-order node by up to frac (seeded); corners stay"""
    tags, coord, _ = gmsh.model.mesh.getNodes()
    types, _, enodes = gmsh.model.mesh.getElements(dim)
    ho = set()
    for t, en in zip(types, enodes):
        props = gmsh.model.mesh.getElementProperties(t)
        nn, npri = props[3], props[5]
        for e in range(len(en) // nn):
            ho.update(en[e * nn + npri:(e + 1) * nn])
    for i, t in enumerate(tags):
        if t not in ho:
            continue
        x = list(coord[3 * i:3 * i + 3])
        for c in range(dim):
            x[c] += frac * (2 * rng.random() - 1)
        gmsh.model.mesh.setNode(t, x, [])


def build(kind, order, size):
    """a curved domain: a disk (tri, quad), a sphere (tet), a cube (hex,
    transfinite); meshed, then raised to the order (nodes on the curves)"""
    gmsh.model.add(kind)
    gmsh.option.setNumber("Mesh.SecondOrderIncomplete", 0)
    gmsh.option.setNumber("Mesh.RecombineAll", 1 if kind == "quad" else 0)
    gmsh.option.setNumber("Mesh.MeshSizeMin", size)
    gmsh.option.setNumber("Mesh.MeshSizeMax", size)
    if kind in ("tri", "quad"):
        gmsh.model.occ.addDisk(0, 0, 0, 1, 1)
    elif kind == "tet":
        gmsh.model.occ.addSphere(0, 0, 0, 1)
    else:
        gmsh.model.occ.addBox(0, 0, 0, 1, 1, 1)
    gmsh.model.occ.synchronize()
    if kind == "hex":
        n = max(2, int(round(1 / size)) + 1)
        for c in gmsh.model.getEntities(1):
            gmsh.model.mesh.setTransfiniteCurve(c[1], n)
        for s in gmsh.model.getEntities(2):
            gmsh.model.mesh.setTransfiniteSurface(s[1])
            gmsh.model.mesh.setRecombine(2, s[1])
        gmsh.model.mesh.setTransfiniteVolume(1)
    dim = 3 if kind in ("tet", "hex") else 2
    gmsh.model.mesh.generate(dim)
    gmsh.model.mesh.setOrder(order)
    gmsh.option.setNumber("Mesh.RecombineAll", 0)
    return dim


# name, kind, order, mesh size (small test mesh), perturbation, MSH version, binary
CASES = [("disk-tri21.msh", "tri", 5, 0.6, 0.012, 4.1, 0),
         ("disk-quad25.msh", "quad", 4, 0.6, 0.008, 2.2, 0),
         ("disk-quad36.msh", "quad", 5, 0.6, 0.005, 4.1, 1),
         ("ball-tet56.msh", "tet", 5, 0.9, 0.008, 4.1, 0),
         ("cube-hex125.msh", "hex", 4, 0.5, 0.012, 2.2, 1)]
# larger meshes for --compare (hex125: Gmsh's minDetJac takes ~0.7 s per element)
BIG = {"tri": 0.15, "quad": 0.2, "tet": 0.35, "hex": 0.25}
BIG_FRAC = {"disk-quad25.msh": 2.5}  # more noise there: some invalid elements to compare


def main():
    compare = sys.argv[1] if len(sys.argv) > 2 and sys.argv[1] == "--compare" else None
    gmsh.initialize()
    gmsh.option.setNumber("General.Verbosity", 0)
    gmsh.option.setNumber("General.NumThreads", 1)
    rng = random.Random(20261216)
    if compare:
        d = sys.argv[2]
        os.makedirs(d, exist_ok=True)
        for name, kind, order, _, frac, ver, binary in CASES:
            dim = build(kind, order, BIG[kind])
            perturb(dim, frac * BIG[kind] / 0.6 * BIG_FRAC.get(name, 1), rng)
            m = measure(dim)
            gmsh.option.setNumber("Mesh.MshFileVersion", 4.1)
            gmsh.option.setNumber("Mesh.Binary", 1)
            gmsh.write(os.path.join(d, name))
            with open(os.path.join(d, name[:-4] + ".gmsh.csv"), "w") as f:
                f.write("tag,mindetjac,min_sample\n")
                for tag in sorted(m):
                    f.write("%d,%.17g,%.17g\n" % (tag, m[tag][0], m[tag][1]))
            print(name, len(m), "elements", file=sys.stderr)
            gmsh.model.remove()
        gmsh.finalize()
        return
    os.makedirs(OUT, exist_ok=True)
    lines = []
    for name, kind, order, size, frac, ver, binary in CASES:
        dim = build(kind, order, size)
        for attempt in range(100):
            gmsh.model.mesh.setOrder(1)
            gmsh.model.mesh.setOrder(order)
            perturb(dim, frac, rng)
            r = classify(measure(dim))
            if all(x != 0 for x in r.values()) and -1 in r.values() and 1 in r.values():
                break
        else:
            raise SystemExit("%s: no clear-cut draw" % name)
        gmsh.option.setNumber("Mesh.MshFileVersion", ver)
        gmsh.option.setNumber("Mesh.Binary", binary)
        gmsh.write(os.path.join(OUT, name))
        v = sum(1 for x in r.values() if x == 1)
        iv = sum(1 for x in r.values() if x == -1)
        lines.append("%s %d %d %d" % (name, v, iv, nskipped(dim)))
        print(lines[-1], "(attempt %d)" % attempt, file=sys.stderr)
        gmsh.model.remove()
    gmsh.finalize()
    with open(os.path.join(OUT, "expected.txt"), "w") as f:
        f.write("# file valid invalid skipped -- by tools/make_order5_testdata.py "
                "(Gmsh's getJacobians samples + minDetJac)\n")
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
