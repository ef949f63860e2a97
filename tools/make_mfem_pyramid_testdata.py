#!/usr/bin/env python3
"""MFEM meshes with pyramids, made and printed by MFEM itself (PyMFEM 4.10),
for the CLI tests (tests/data/mfem/), and the check of hovalid's verdicts on
them against MFEM's own det J.

Written:
  * pyr-tet-{h1pos-p1,h1pos-p2,h1pos-p3,h1pos-p4,h1-p2}.mesh: one pyramid and one tetrahedron on
    its face (1, 2, 4), nodes of MFEM's H1Pos_ (Bernstein) or H1_ collection of
    that order (MFEM's interpolation of the straight mesh).  The H1Pos pyramid
    has Bergot's dof count (14, 30, 55: the lattice points), the H1 one
    p^3 + 3p + 1 (15 at p = 2).
  * pyr-{h1-p2,h1pos-p2,h1pos-p3,h1pos-p4}{,-bad}.mesh: two unit cubes, each cut into
    six pyramids with the apex at the cube's centre (bases rotated at random,
    so that every vertex of a base is the first one somewhere; the cubes'
    common face is a base in both, seen in two orientations), nodes (H1_3D_P2)
    or control points (H1Pos_3D_P2, _P3, _P4) warped by a smooth map; the -bad mesh
    also has every dof (the interior ones too) moved by random noise, so that
    some pyramids tangle.
  * pyr-l2pos-{p2,p3,p4}{,-bad}.mesh: the pyr-h1pos meshes (the same seeds
    and noise), their control points copied into L2_T2_3D_Pp (Positive) (MFEM's
    SetNodalFESpace onto it flattens pyramids: tools/mfem_l2_pyramid.py).
  * pyr_expected.txt: per mesh, the valid and invalid counts by MFEM's det J
    (ElementTransformation::Jacobian sampled on the 17^3 grid of the collapsed
    cube, w < 1, and at w = 1 - 1e-7 for the apex directions; the mesh is drawn again until no element's least sample is
    within 2% of its largest |det J| of 0).
MFEM's H1 pyramids of orders 2, 3 and 4 are hovalid's pyr15mfem, pyr37mfem and pyr77mfem
(H1_ at the Gauss-Lobatto points, H1@U_ at equispaced ones, H1@c_ at the closed
Gauss-Legendre ones, order 3),
its H1Pos pyramids of orders 2, 3 and 4 pyr14pos, pyr30pos and pyr55pos (order 1: pyr5);
the other orders are read and skipped.

--check HOVALID: hovalid's verdicts on the pyr-{h1,h1pos}-p* meshes against MFEM's
sampled det J (the same verdict for every element; a valid element's proved
lower bound below every sample; MFEM's det J <= 0 at every invalid element's
witness (u, v, w), taken as xi = u (1 - w), eta = v (1 - w), zeta = w), with
the default options, --exact=always and -j 2, which must give the same
verdicts.
--only NAME...: write only those meshes (CASES' names, pyr-tet-h1-p4, ...) and
their lines of pyr_expected.txt.
Usage: /tmp/mfemvenv/bin/python tools/make_mfem_pyramid_testdata.py [--check build/hovalid | --only NAME...]"""
import math
import os
import random
import subprocess
import sys
import tempfile

import mfem.ser as mfem

OUT = "tests/data/mfem"
N = 16  # the sampling grid: (i/N, j/N, k/N), k < N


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


def cube_pyramids(rnd):
    """two unit cubes side by side, each cut into 6 pyramids (apex: its centre)"""
    verts = [(x, y, z) for z in (0, 1) for y in (0, 1) for x in (0, 1, 2)]
    vid = {v: i for i, v in enumerate(verts)}
    elems = []
    for cx in (0, 1):
        c = (cx + 0.5, 0.5, 0.5)
        verts.append(c)
        apex = len(verts) - 1
        for axis in range(3):
            for side in (0, 1):
                # the face's corners, in cyclic order
                q = []
                for a, b in ((0, 0), (1, 0), (1, 1), (0, 1)):
                    pnt = [0, 0, 0]
                    o = [k for k in range(3) if k != axis]
                    pnt[axis] = side
                    pnt[o[0]], pnt[o[1]] = a, b
                    pnt[0] += cx
                    q.append(vid[tuple(pnt)])
                # base counterclockwise seen from the apex: J > 0 on the straight pyramid
                P = [verts[i] for i in q]
                e1 = [P[1][k] - P[0][k] for k in range(3)]
                e2 = [P[3][k] - P[0][k] for k in range(3)]
                h = [c[k] - P[0][k] for k in range(3)]
                n = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]]
                if sum(n[k] * h[k] for k in range(3)) < 0:
                    q = [q[0], q[3], q[2], q[1]]
                r = rnd.randrange(4)
                elems.append(q[r:] + q[:r] + [apex])
    return verts, elems


def warp(x, y, z):
    return (x + 0.06 * math.sin(1.7 * y + 0.4) * math.cos(1.3 * z),
            y + 0.05 * math.sin(1.1 * x + 0.9 * z),
            z + 0.07 * math.cos(0.8 * x + 1.5 * y) * z)


def make_cubes(path, seed, noise, fecname):
    rnd = random.Random(seed)
    verts, elems = cube_pyramids(rnd)
    m = mfem.Mesh(3, len(verts), len(elems), 0, 3)
    for v in verts:
        m.AddVertex(float(v[0]), float(v[1]), float(v[2]))
    for i, e in enumerate(elems):
        m.AddPyramid(*e, i % 3 + 1)
    m.FinalizeTopology()
    m.Finalize(True, True)
    # "H1Pos_3D_P2>L2_T2_3D_P2": made in the first, then copied into the
    # second (make_mfem_testdata.copy_to_l2: the same map, asserted)
    fecname, l2 = fecname.split(">") if ">" in fecname else (fecname, None)
    fec = mfem.FiniteElementCollection.New(fecname)
    fes = mfem.FiniteElementSpace(m, fec, 3, mfem.Ordering.byVDIM)
    m.SetNodalFESpace(fes)
    nodes = m.GetNodes()
    a = nodes.GetDataArray()
    for d in range(len(a) // 3):
        X = warp(a[3 * d], a[3 * d + 1], a[3 * d + 2])
        for k in range(3):
            a[3 * d + k] = X[k] + (noise * rnd.uniform(-1, 1) if noise else 0.0)
    if l2:
        from make_mfem_testdata import KEEP, copy_to_l2
        KEEP.extend([fec, fes])
        copy_to_l2(m, l2, mfem.Ordering.byVDIM, random.Random(seed))
    m.Print(path)


def sampled(path, n=N):
    """per element: (least det J on the grid, largest |det J|); MFEM reads the file as written"""
    m = mfem.Mesh(path, 1, 0, False)
    out = []
    for e in range(m.GetNE()):
        assert m.GetElementBaseGeometry(e) == mfem.Geometry.PYRAMID
        T = m.GetElementTransformation(e)
        lo, big = float("inf"), 0.0
        # w = 1 - 1e-7: the apex directions, where J_ref is the limit of J
        # along the ray of direction (u, v) (an H1Pos P4 pyramid of the -bad
        # mesh has J > 0 up to w = 0.99 and < 0 in the last 1%)
        for w in [k / n for k in range(n)] + [1 - 1e-7]:
            for j in range(n + 1):
                for i in range(n + 1):
                    u, v = i / n, j / n
                    d = det_at(T, u, v, w)
                    lo, big = min(lo, d), max(big, abs(d))
        out.append((lo, big))
    return m, out


def det_at(T, u, v, w):
    ip = mfem.IntegrationPoint()
    ip.Set3(u * (1 - w), v * (1 - w), w)
    T.SetIntPoint(ip)
    return T.Jacobian().Det()


# name, noise, collection (hovalid's type: TYPE)
CASES = [("pyr-h1-p2", 0.0, "H1_3D_P2"), ("pyr-h1-p2-bad", 0.06, "H1_3D_P2"),
         ("pyr-h1pos-p2", 0.0, "H1Pos_3D_P2"), ("pyr-h1pos-p2-bad", 0.2, "H1Pos_3D_P2"),
         ("pyr-h1pos-p3", 0.0, "H1Pos_3D_P3"), ("pyr-h1pos-p3-bad", 0.14, "H1Pos_3D_P3"),
         ("pyr-h1pos-p4", 0.0, "H1Pos_3D_P4"), ("pyr-h1pos-p4-bad", 0.1, "H1Pos_3D_P4"),
         ("pyr-h1u-p3", 0.0, "H1@U_3D_P3"), ("pyr-h1u-p3-bad", 0.008, "H1@U_3D_P3"),
         ("pyr-h1-p3", 0.0, "H1_3D_P3"), ("pyr-h1-p3-bad", 0.01, "H1_3D_P3"),
         ("pyr-h1u-p4", 0.0, "H1@U_3D_P4"), ("pyr-h1u-p4-bad", 0.0015, "H1@U_3D_P4"),
         ("pyr-h1-p4", 0.0, "H1_3D_P4"), ("pyr-h1-p4-bad", 0.003, "H1_3D_P4"),
         ("pyr-h1c-p3", 0.0, "H1@c_3D_P3"), ("pyr-h1c-p3-bad", 0.01, "H1@c_3D_P3"),
         # L2_T2 (Positive) pyramids: the H1Pos meshes' control points copied
         # (the same seeds and noise draw the same maps as pyr-h1pos-p*)
         ("pyr-l2pos-p2", 0.0, "H1Pos_3D_P2>L2_T2_3D_P2"), ("pyr-l2pos-p2-bad", 0.2, "H1Pos_3D_P2>L2_T2_3D_P2"),
         ("pyr-l2pos-p3", 0.0, "H1Pos_3D_P3>L2_T2_3D_P3"), ("pyr-l2pos-p3-bad", 0.14, "H1Pos_3D_P3>L2_T2_3D_P3"),
         ("pyr-l2pos-p4", 0.0, "H1Pos_3D_P4>L2_T2_3D_P4"), ("pyr-l2pos-p4-bad", 0.1, "H1Pos_3D_P4>L2_T2_3D_P4")]
TYPE = {"H1_3D_P2": "pyr15mfem", "H1Pos_3D_P2": "pyr14pos", "H1Pos_3D_P3": "pyr30pos", "H1Pos_3D_P4": "pyr55pos",
        "H1@U_3D_P3": "pyr37mfem", "H1_3D_P3": "pyr37mfem", "H1@U_3D_P4": "pyr77mfem", "H1_3D_P4": "pyr77mfem",
        "H1@c_3D_P3": "pyr37mfem", "H1Pos_3D_P2>L2_T2_3D_P2": "pyr14pos", "H1Pos_3D_P3>L2_T2_3D_P3": "pyr30pos",
        "H1Pos_3D_P4>L2_T2_3D_P4": "pyr55pos"}


def write_all(only=None):
    """every file, or (only: a list of case names) those cases' meshes and
    their lines of pyr_expected.txt, the other lines kept"""
    for kind, p in (("h1pos", 1), ("h1pos", 2), ("h1pos", 3), ("h1pos", 4), ("h1", 2), ("h1", 3), ("h1", 4)):
        name = "pyr-tet-%s-p%d" % (kind, p)
        if only is None or name in only:
            make(kind, p, "%s/%s.mesh" % (OUT, name))
    lines = []
    if only is not None:

        keep = {l.split()[0][:-5]: l.rstrip("\n") for l in open(os.path.join(OUT, "pyr_expected.txt"))
                if not l.startswith("#")}
    for name, noise, fecname in CASES:
        if only is not None and name not in only:
            if name in keep:
                lines.append(keep[name])
            continue
        path = "%s/%s.mesh" % (OUT, name)
        for seed in range(1, 200):
            make_cubes(path, seed, noise, fecname)
            # no element near 0 (sampling decides them), and the bad one has
            # both verdicts: screened on the 7^3 grid, then the full one
            ok = lambda s: all(abs(lo) > 0.02 * big for lo, big in s) and (
                all(lo > 0 for lo, _ in s) if noise == 0 else 3 <= sum(1 for lo, _ in s if lo > 0) <= len(s) - 3)
            if ok(sampled(path, 6)[1]) and ok(sampled(path)[1]):
                s = sampled(path)[1]
                nv = sum(1 for lo, _ in s if lo > 0)
                break
        else:
            sys.exit("no seed found for " + name)
        lines.append("%s.mesh %d %d" % (name, nv, len(s) - nv))
        print("%s: seed %d, %d pyramids, %d valid by MFEM's det J" % (path, seed, len(s), nv))
    with open(os.path.join(OUT, "pyr_expected.txt"), "w") as f:
        f.write("# file valid invalid -- by tools/make_mfem_pyramid_testdata.py (MFEM's det J sampled on the\n"
                "# 17^3 grid of the collapsed cube and at w = 1 - 1e-7)\n")
        f.write("\n".join(lines) + "\n")


def check(hv):
    bad = 0
    for name, _, fecname in CASES:
        path = "%s/%s.mesh" % (OUT, name)
        m, s = sampled(path)
        rows0 = None
        for extra in ([], ["--exact=always"], ["-j", "2"]):
            with tempfile.TemporaryDirectory() as d:
                csv = os.path.join(d, "e.csv")
                subprocess.run([hv, "--elements=" + csv] + extra + [path], stdout=subprocess.DEVNULL, check=False)
                rows = [l.rstrip("\n").split(",") for l in open(csv)][1:]
            assert len(rows) == len(s), (len(rows), len(s))
            if rows0 is None:
                rows0 = rows
            elif [r[2] + r[6] for r in rows] != [r[2] + r[6] for r in rows0]:
                print("%s: verdicts differ with %s" % (name, extra))
                bad += 1
            for e, (r, (lo, big)) in enumerate(zip(rows, s)):
                want = "valid" if lo > 0 else "invalid"
                if int(r[0]) != e or r[1] != TYPE[fecname] or r[2] != want:
                    print("%s element %s: hovalid %s %s, MFEM's sampled det J %g" % (name, r[0], r[1], r[2], lo))
                    bad += 1
                if r[2] == "valid" and not float(r[3]) <= lo * (1 + 1e-12):
                    print("%s element %d: lower bound %s above MFEM's sample %g" % (name, e, r[3], lo))
                    bad += 1
                if r[2] == "invalid":
                    u, v, w = (float(x) for x in r[5].split(":")[0].split())
                    j = det_at(m.GetElementTransformation(e), u, v, min(w, 1 - 1e-7))
                    if j > 1e-9 * big:
                        print("%s element %d: MFEM's det J at hovalid's witness (%g, %g, %g) is %g > 0"
                              % (name, e, u, v, w, j))
                        bad += 1
        nv = sum(1 for lo, _ in s if lo > 0)
        print("%s: %d pyramids (%d valid, %d invalid by MFEM's det J): %s" %
              (path, len(s), nv, len(s) - nv, "hovalid agrees, witnesses det J <= 0" if not bad else
               "%d disagreements so far" % bad))
    return 1 if bad else 0


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "--check":
        sys.exit(check(sys.argv[2]))
    if len(sys.argv) > 2 and sys.argv[1] == "--only":
        sys.exit(write_all(sys.argv[2:]))
    write_all()


if __name__ == "__main__":
    main()
