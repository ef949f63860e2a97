#!/usr/bin/env python3
"""Non-conforming MFEM meshes ("MFEM NC mesh v1.0") made and printed by MFEM
itself, with MFEM's own element maps recorded, for tests/test_io_mfem_mesh.c
(tests/data/mfem_nc/).

Needs PyMFEM (pip install mfem==4.10.0.1, in a venv: not in the repository);
make test does not: the .mesh and .expected files are committed.

Each mesh is a Cartesian grid (elements with random orientation-preserving
vertex rotations, as tools/make_mfem_testdata.py makes them) turned into an
NCMesh (EnsureNCMesh) and refined non-conformingly, a few rounds of random
elements with random refinement types (anisotropic ones for quadrilaterals,
hexahedra and prisms), so that the leaf order goes through MFEM's Hilbert
tables, root states and plain child orders, and vertices, edges and faces
hang.  Straight meshes have their top-level vertices moved a little; curved
ones get nodes of a collection (SetNodalFESpace), warped by a smooth map, and
the "-bad" ones some non-vertex dofs moved far (invalid elements).  Printed
with MFEM's Mesh.Print (which writes "MFEM NC mesh v1.0"), read back by MFEM,
and NAME.expected written as make_mfem_testdata.py's record() does: MFEM's
element map at the lattice points of every leaf element (MFEM's element
numbers) and the least det J on a lattice of order 2 p + 2.

OUTDIR/expected.txt: every file's valid and invalid counts by MFEM's sampled
det J (> 0: valid), for tests/cli_test.sh.

usage: make_mfem_nc_testdata.py [OUTDIR]
       make_mfem_nc_testdata.py --check HOVALID [OUTDIR]
  --check: hovalid's CSV on every mesh of OUTDIR (and on
  ../shared/corpus/mfem/amr-quad-q2.mesh, where present) against MFEM: the same
  verdicts with --exact=always and -j 2, every element MFEM's sampled det J
  says is invalid invalid, every valid element's proved lower bound at most
  MFEM's sampled minimum, and MFEM's det J at every invalid element's witness
  point <= 0 (to rounding)
"""
import os
import random
import subprocess
import sys
import tempfile

import mfem.ser as mfem

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import make_mfem_testdata as base  # noqa: E402

# refinement types MFEM refines each geometry with (Refinement: X=1, Y=2, Z=4)
TYPES = {2: [3], 3: [1, 2, 3], 4: [7], 5: [1, 2, 3, 4, 5, 6, 7], 6: [3, 4, 7]}


def refine(m, rng, rounds, frac, iso=False):
    for _ in range(rounds):
        refs = mfem.RefinementArray()
        for e in range(m.GetNE()):
            if rng.random() < frac:
                ts = TYPES[m.GetElementGeometry(e)]
                refs.Append(mfem.Refinement(e, ts[-1] if iso else rng.choice(ts)))
        if refs.Size():
            m.GeneralRefinement(refs, 1, 0)


def make(geoms, n, rng, rounds, frac, iso):
    m = base.rotated(geoms, n, rng)
    m.EnsureNCMesh(True)
    refine(m, rng, rounds, frac, iso)
    return m


def det_at(T, u, v, w):
    ip = mfem.IntegrationPoint()
    ip.Set3(u, v, w)
    T.SetIntPoint(ip)
    return T.Jacobian().Det()


def check(hv, out):
    bad = 0
    files = sorted(os.path.join(out, f) for f in os.listdir(out) if f.endswith(".mesh"))
    real = "../shared/corpus/mfem/amr-quad-q2.mesh"
    if os.path.exists(real):
        files.append(real)
    for path in files:
        m = mfem.Mesh(path, 1, 0, False)
        nodes = m.GetNodes()
        p = nodes.FESpace().GetMaxElementOrder() if nodes is not None else 1
        dmin, big = [], []
        for e in range(m.GetNE()):
            g = m.GetElementGeometry(e)
            T = m.GetElementTransformation(e)
            q = 2 * p + 2
            js = [det_at(T, a[0] / q, a[1] / q, a[2] / q) for a in base.lattice(g, q)]
            dmin.append(min(js))
            big.append(max(abs(j) for j in js))
        rows0 = None
        for extra in ([], ["--exact=always"], ["-j", "2"]):
            with tempfile.TemporaryDirectory() as d:
                csv = os.path.join(d, "e.csv")
                subprocess.run([hv, "--elements=" + csv] + extra + [path], stdout=subprocess.DEVNULL, check=False)
                rows = [line.rstrip("\n").split(",") for line in open(csv)][1:]
            if len(rows) != m.GetNE():
                print("%s: %d rows, MFEM has %d elements" % (path, len(rows), m.GetNE()))
                bad += 1
                break
            if rows0 is None:
                rows0 = rows
            elif [r[2] + r[6] for r in rows] != [r[2] + r[6] for r in rows0]:
                print("%s: verdicts differ with %s" % (path, extra))
                bad += 1
            for e, r in enumerate(rows):
                if int(r[0]) != e:
                    print("%s: row %d has element %s" % (path, e, r[0]))
                    bad += 1
                if dmin[e] <= 0 and r[2] != "invalid":
                    print("%s element %d: hovalid %s, MFEM's sampled det J %g" % (path, e, r[2], dmin[e]))
                    bad += 1
                if r[2] == "valid" and not float(r[3]) <= dmin[e] * (1 + 1e-12):
                    print("%s element %d: lower bound %s above MFEM's sample %g" % (path, e, r[3], dmin[e]))
                    bad += 1
                if r[2] == "invalid":
                    u, v, w = (float(x) for x in r[5].split(":")[0].split())
                    j = det_at(m.GetElementTransformation(e), u, v, w)
                    if j > 1e-9 * big[e]:
                        print("%s element %d: MFEM's det J at hovalid's witness (%g, %g, %g) is %g > 0"
                              % (path, e, u, v, w, j))
                        bad += 1
        nv = sum(1 for r in rows0 or [] if r[2] == "valid")
        print("%s: %d elements, hovalid %d valid %d invalid; MFEM's samples %d <= 0: %s" %
              (path, m.GetNE(), nv, m.GetNE() - nv, sum(1 for x in dmin if x <= 0),
               "agree, witnesses det J <= 0" if not bad else "%d disagreements so far" % bad))
    return 1 if bad else 0


def main():
    if len(sys.argv) >= 3 and sys.argv[1] == "--check":
        sys.exit(check(sys.argv[2], sys.argv[3] if len(sys.argv) > 3 else "tests/data/mfem_nc"))
    out = sys.argv[1] if len(sys.argv) > 1 else "tests/data/mfem_nc"
    os.makedirs(out, exist_ok=True)
    B, V = mfem.Ordering.byNODES, mfem.Ordering.byVDIM
    cases = [
        # name, geometries, grid, rounds, fraction refined, isotropic only, collection, ordering, perturb
        ("quad-straight", [3], 3, 3, 0.4, False, None, V, 0),
        ("quad-iso-straight", [3], 2, 3, 0.5, True, None, V, 0),
        ("quad-p2-o0", [3], 3, 3, 0.4, False, "H1_2D_P2", B, 0),
        ("quad-p2-o1", [3], 3, 3, 0.4, False, "H1_2D_P2", V, 0),
        ("quad-iso-p2", [3], 3, 3, 0.4, True, "H1_2D_P2", V, 0),
        ("quad-p3", [3], 2, 3, 0.4, False, "H1_2D_P3", B, 0),
        ("quad-p3-u", [3], 2, 3, 0.4, False, "H1@U_2D_P3", V, 0),
        ("quad-p2-pos", [3], 3, 3, 0.4, False, "H1Pos_2D_P2", V, 0),
        ("quad-p3-pos", [3], 2, 2, 0.4, False, "H1Pos_2D_P3", B, 0),
        ("quad-p2-bad", [3], 3, 3, 0.4, False, "H1_2D_P2", V, 0.3),
        ("tri-straight", [2], 3, 3, 0.4, False, None, V, 0),
        ("tri-p2", [2], 3, 3, 0.4, False, "H1_2D_P2", V, 0),
        ("tri-p3-pos", [2], 2, 2, 0.4, False, "H1Pos_2D_P3", B, 0),
        ("tri-p2-bad", [2], 3, 3, 0.4, False, "H1_2D_P2", B, 0.3),
        ("hex-straight", [5], 2, 2, 0.4, False, None, V, 0),
        ("hex-iso-p2", [5], 2, 2, 0.3, True, "H1_3D_P2", V, 0),
        ("hex-p2", [5], 2, 2, 0.4, False, "H1_3D_P2", B, 0),
        ("hex-p3-u", [5], 1, 2, 0.5, False, "H1@U_3D_P3", V, 0),
        ("hex-p2-pos", [5], 2, 2, 0.4, False, "H1Pos_3D_P2", V, 0),
        ("hex-p2-bad", [5], 2, 2, 0.4, False, "H1_3D_P2", V, 0.3),
        ("tet-straight", [4], 1, 2, 0.4, False, None, V, 0),
        ("tet-p2", [4], 1, 2, 0.4, False, "H1_3D_P2", V, 0),
        ("tet-p3-u", [4], 1, 1, 0.4, False, "H1@U_3D_P3", B, 0),
        ("tet-p2-bad", [4], 1, 2, 0.4, False, "H1_3D_P2", B, 0.3),
        ("prism-straight", [6], 1, 2, 0.5, False, None, V, 0),
        ("prism-p2", [6], 1, 2, 0.5, False, "H1_3D_P2", V, 0),
        ("prism-p2-bad", [6], 1, 2, 0.5, False, "H1_3D_P2", B, 0.3),
        ("mixed-3d-p2", [5, 6], 1, 2, 0.5, False, "H1_3D_P2", V, 0),
        # discontinuous nodes: one block of dofs per leaf, in MFEM's leaf order
        ("quad-l2-p2", [3], 3, 3, 0.5, False, "L2_T1_2D_P2", B, 0),
        ("hex-l2-p2", [5], 2, 2, 0.5, False, "L2_T1_3D_P2", V, 0),
    ]
    counts = ["# file valid invalid: MFEM's det J sampled on the lattice of order 2 p + 2 (tools/make_mfem_nc_testdata.py)"]
    for name, geoms, n, rounds, frac, iso, fec, ordering, bad in cases:
        rng = random.Random("nc-" + name.replace("-o0", "").replace("-o1", ""))
        m = make(geoms, n, rng, rounds, frac, iso)
        if fec is None:
            # straight: the top-level vertices are those of the NCMesh, moved
            # before the refinement so the hanging ones are their midpoints
            rng2 = random.Random("v-" + name)
            m = base.rotated(geoms, n, rng2)
            for i in range(m.GetNV()):
                v = m.GetVertexArray(i)
                for c in range(m.Dimension()):
                    v[c] = v[c] + rng2.uniform(-0.05, 0.05)
            m.EnsureNCMesh(True)
            refine(m, rng, rounds, frac, iso)
        else:
            base.set_nodes(m, fec, ordering)
            m.Transform(base.Warp(m.Dimension()))
            if bad:
                base.perturb(m, rng, bad)
        path = os.path.join(out, name + ".mesh")
        m.Print(path)
        base.record(path, os.path.join(out, name + ".expected"))
        with open(path) as f:
            head = f.readline().strip()
        print(name, m.GetNE(), "elements,", head)
        with open(os.path.join(out, name + ".expected")) as f:
            dm = [float(line.split()[5]) for line in f if line.startswith("E ")]
        counts.append("%s.mesh %d %d" % (name, sum(1 for x in dm if x > 0), sum(1 for x in dm if x <= 0)))
    with open(os.path.join(out, "expected.txt"), "w") as f:
        f.write("\n".join(counts) + "\n")


if __name__ == "__main__":
    main()
