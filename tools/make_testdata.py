#!/usr/bin/env python3
"""Make the small meshes of tests/data with Gmsh, and their expected verdicts.

Needs the gmsh Python package (pip install gmsh); `make test` does not: it reads
the committed files.  Run from the repository root:  python3 tools/make_testdata.py

Expected verdicts come from an independent method, Gmsh's own code:
  * J sampled with gmsh.model.mesh.getJacobians on a dense grid of reference
    points (vertices included): a sample < 0 proves the element invalid;
  * Gmsh's minDetJac quality (its own Bezier-based bound) > 0 together with
    every sample > 0 is taken as valid (for 2D elements Gmsh's value ignores
    orientation, so the sign comes from the samples).
The generator re-draws perturbations until every element is clear-cut by that
method (|J| well away from 0), so the expected counts do not depend on where
exactly the boundary lies.  tests/data/expected.txt lists
  file valid invalid skipped
"""
import random
import sys
import gmsh

OUT = "tests/data"
random.seed(20261213)


def grid(dim, shape, n=6):
    pts = []
    rng = [i / n for i in range(n + 1)]
    for a in rng:
        for b in rng:
            for c in (rng if dim == 3 else [0.0]):
                if shape in ("tri", "tet") and a + b + c > 1 + 1e-12:
                    continue
                if shape == "prism" and a + b > 1 + 1e-12:
                    continue
                if shape in ("quad", "hex"):
                    pts += [2 * a - 1, 2 * b - 1, (2 * c - 1) if dim == 3 else 0.0]
                elif shape == "prism":
                    pts += [a, b, 2 * c - 1]
                else:
                    pts += [a, b, c]
    return pts


SHAPE = {2: "tri", 9: "tri", 21: "tri", 23: "tri", 3: "quad", 10: "quad", 36: "quad",
         4: "tet", 11: "tet", 29: "tet", 30: "tet", 5: "hex", 12: "hex", 92: "hex", 6: "prism", 13: "prism"}


def classify(dim):
    """per element tag: +1 valid, -1 invalid, 0 unclear (by Gmsh's code)"""
    res = {}
    types, tags, _ = gmsh.model.mesh.getElements(dim)
    for t, tg in zip(types, tags):
        if t not in SHAPE:
            continue
        pts = grid(dim, SHAPE[t])
        jac, det, _ = gmsh.model.mesh.getJacobians(t, pts)
        npt = len(pts) // 3
        q = gmsh.model.mesh.getElementQualities(list(tg), "minDetJac")
        for e, tag in enumerate(tg):
            vals = []
            for p in range(npt):
                J = jac[(e * npt + p) * 9:(e * npt + p + 1) * 9]
                if dim == 2:  # 2x2 minor: dx/du dy/dv - dx/dv dy/du
                    vals.append(J[0] * J[4] - J[3] * J[1])
                else:
                    vals.append(det[e * npt + p])
            scale = max(abs(v) for v in vals) or 1.0
            if min(vals) < -1e-3 * scale:
                res[tag] = -1
            elif min(vals) > 1e-3 * scale and q[e] > 1e-3 * scale:
                res[tag] = 1
            else:
                res[tag] = 0
    return res


def perturb(dim, frac, nonlinear_only=True):
    """move high-order nodes by frac * local size, seeded"""
    tags, coord, _ = gmsh.model.mesh.getNodes()
    types, etags, enodes = gmsh.model.mesh.getElements(dim)
    ho = set()
    for t, en in zip(types, enodes):
        npri = gmsh.model.mesh.getElementProperties(t)[5]
        nn = gmsh.model.mesh.getElementProperties(t)[3]
        for e in range(len(en) // nn):
            ho.update(en[e * nn + npri:(e + 1) * nn])
    for i, t in enumerate(tags):
        if nonlinear_only and t not in ho:
            continue
        x = list(coord[3 * i:3 * i + 3])
        for c in range(dim):
            x[c] += frac * (2 * random.random() - 1)
        gmsh.model.mesh.setNode(t, x, [])


def save(name, version=4.1, binary=0):
    gmsh.option.setNumber("Mesh.MshFileVersion", version)
    gmsh.option.setNumber("Mesh.Binary", binary)
    gmsh.write(f"{OUT}/{name}")


def counts(dim):
    r = classify(dim)
    return r


expected = []


def record(name, dim, r, skipped):
    v = sum(1 for x in r.values() if x == 1)
    iv = sum(1 for x in r.values() if x == -1)
    unclear = sum(1 for x in r.values() if x == 0)
    assert unclear == 0, (name, unclear)
    expected.append(f"{name} {v} {iv} {skipped}")
    print(name, v, iv, skipped, file=sys.stderr)


def nskipped(dim):
    n = 0
    for d in range(dim):
        for tg in gmsh.model.mesh.getElements(d)[1]:
            n += len(tg)
    return n


def main():
    gmsh.initialize()
    gmsh.option.setNumber("General.Verbosity", 0)
    gmsh.option.setNumber("General.NumThreads", 1)

    # 1. P2 tets of a box, every file format
    gmsh.model.add("box")
    gmsh.model.occ.addBox(0, 0, 0, 1, 1, 1)
    gmsh.model.occ.synchronize()
    gmsh.option.setNumber("Mesh.MeshSizeMin", 0.45); gmsh.option.setNumber("Mesh.MeshSizeMax", 0.45)
    gmsh.model.mesh.generate(3)
    gmsh.model.mesh.setOrder(2)
    r = classify(3)
    sk = nskipped(3)
    for (v, b, nm) in ((2.2, 0, "box-tet10-v22-ascii.msh"), (2.2, 1, "box-tet10-v22-bin.msh"),
                       (4.1, 0, "box-tet10-v41-ascii.msh"), (4.1, 1, "box-tet10-v41-bin.msh")):
        save(nm, v, b)
        record(nm, 3, r, sk)
    # perturbed: some invalid; re-draw until clear-cut
    for attempt in range(50):
        gmsh.model.mesh.setOrder(1)
        gmsh.model.mesh.setOrder(2)
        perturb(3, 0.07)
        r = classify(3)
        if all(x != 0 for x in r.values()) and any(x == -1 for x in r.values()):
            break
    save("box-tet10-perturbed.msh", 4.1, 0)
    record("box-tet10-perturbed.msh", 3, r, sk)
    gmsh.model.remove()

    # 2. P3 triangles of a disk, perturbed, MSH 2.2
    gmsh.model.add("disk")
    gmsh.model.occ.addDisk(0, 0, 0, 1, 1)
    gmsh.model.occ.synchronize()
    gmsh.option.setNumber("Mesh.MeshSizeMin", 0.4); gmsh.option.setNumber("Mesh.MeshSizeMax", 0.4)
    gmsh.model.mesh.generate(2)
    gmsh.model.mesh.setOrder(3)
    for attempt in range(50):
        gmsh.model.mesh.setOrder(1)
        gmsh.model.mesh.setOrder(3)
        perturb(2, 0.03)
        r = classify(2)
        if all(x != 0 for x in r.values()) and any(x == -1 for x in r.values()):
            break
    save("disk-tri10-perturbed.msh", 2.2, 0)
    record("disk-tri10-perturbed.msh", 2, r, nskipped(2))
    gmsh.model.remove()

    # 3. Q2 quads (recombined square), 4.1 binary
    gmsh.model.add("sq")
    gmsh.model.occ.addRectangle(0, 0, 0, 1, 1)
    gmsh.model.occ.synchronize()
    gmsh.option.setNumber("Mesh.MeshSizeMin", 0.34); gmsh.option.setNumber("Mesh.MeshSizeMax", 0.34)
    gmsh.option.setNumber("Mesh.RecombineAll", 1)
    gmsh.option.setNumber("Mesh.SecondOrderIncomplete", 0)
    gmsh.model.mesh.generate(2)
    gmsh.model.mesh.setOrder(2)
    for attempt in range(50):
        gmsh.model.mesh.setOrder(1)
        gmsh.model.mesh.setOrder(2)
        perturb(2, 0.05)
        r = classify(2)
        if all(x != 0 for x in r.values()) and any(x == -1 for x in r.values()):
            break
    save("square-quad9-perturbed.msh", 4.1, 1)
    record("square-quad9-perturbed.msh", 2, r, nskipped(2))
    gmsh.model.remove()
    gmsh.option.setNumber("Mesh.RecombineAll", 0)

    # 4. Q2 hexes: transfinite cube, 2.2 binary
    gmsh.model.add("hex")
    gmsh.model.occ.addBox(0, 0, 0, 1, 1, 1)
    gmsh.model.occ.synchronize()
    for c in gmsh.model.getEntities(1):
        gmsh.model.mesh.setTransfiniteCurve(c[1], 3)
    for s in gmsh.model.getEntities(2):
        gmsh.model.mesh.setTransfiniteSurface(s[1])
        gmsh.model.mesh.setRecombine(2, s[1])
    gmsh.model.mesh.setTransfiniteVolume(1)
    gmsh.model.mesh.generate(3)
    gmsh.model.mesh.setOrder(2)
    for attempt in range(50):
        gmsh.model.mesh.setOrder(1)
        gmsh.model.mesh.setOrder(2)
        perturb(3, 0.09)
        r = classify(3)
        if all(x != 0 for x in r.values()) and any(x == -1 for x in r.values()) and any(x == 1 for x in r.values()):
            break
    save("cube-hex27-perturbed.msh", 2.2, 1)
    record("cube-hex27-perturbed.msh", 3, r, nskipped(3))
    gmsh.model.remove()

    # 5. P2 prisms: an extruded triangle mesh, 4.1 ASCII
    gmsh.model.add("prism")
    gmsh.model.occ.addRectangle(0, 0, 0, 1, 1)
    gmsh.model.occ.synchronize()
    gmsh.option.setNumber("Mesh.MeshSizeMin", 0.5); gmsh.option.setNumber("Mesh.MeshSizeMax", 0.5)
    gmsh.model.occ.extrude([(2, 1)], 0, 0, 0.5, [2], recombine=True)
    gmsh.model.occ.synchronize()
    gmsh.model.mesh.generate(3)
    gmsh.model.mesh.setOrder(2)
    for attempt in range(50):
        gmsh.model.mesh.setOrder(1)
        gmsh.model.mesh.setOrder(2)
        perturb(3, 0.06)
        r = classify(3)
        if all(x != 0 for x in r.values()) and any(x == -1 for x in r.values()):
            break
    save("slab-prism18-perturbed.msh", 4.1, 0)
    record("slab-prism18-perturbed.msh", 3, r, nskipped(3))
    gmsh.model.remove()

    # 6. the real meshes of ../shared/data/real (written by others): same method
    import glob
    import os
    real = []
    for path in sorted(glob.glob("../shared/data/real/*.msh")):
        gmsh.open(path)
        dim = gmsh.model.getDimension()
        r = classify(dim)
        v = sum(1 for x in r.values() if x == 1)
        iv = sum(1 for x in r.values() if x == -1)
        assert all(x != 0 for x in r.values()), path
        real.append(f"{os.path.basename(path)} {v} {iv} {nskipped(dim)}")
        gmsh.model.remove()
    with open(f"{OUT}/real_expected.txt", "w") as f:
        f.write("# ../shared/data/real: file valid invalid skipped -- by tools/make_testdata.py (same method)\n")
        f.write("\n".join(real) + "\n")
    gmsh.finalize()
    with open(f"{OUT}/expected.txt", "w") as f:
        f.write("# file valid invalid skipped -- by tools/make_testdata.py (Gmsh's getJacobians samples + minDetJac)\n")
        f.write("\n".join(expected) + "\n")


if __name__ == "__main__":
    main()
