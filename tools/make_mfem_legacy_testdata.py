#!/usr/bin/env python3
"""MFEM's legacy non-conforming meshes ("MFEM mesh v1.1" with vertex_parents
and, optionally, coarse_elements: what MFEM up to 4.0 wrote), made from MFEM's
own "MFEM NC mesh v1.0" output, with MFEM's element maps recorded, for
tests/test_io_mfem_mesh.c and tests/cli_test.sh (tests/data/mfem_legacy/).

Needs PyMFEM (pip install mfem==4.10.0.1, in a venv: not in the repository);
make test does not: the .mesh and .expected files are committed.

MFEM 4.10 writes only NC v1.0, so each case is an NC mesh made as
tools/make_mfem_nc_testdata.py makes them, printed by MFEM and converted by
legacy() below as NCMesh::LoadLegacyFormat reads the result:
  - 'elements': the leaves, in the order MFEM numbers the NC v1.0 mesh's
    elements (its leaf order: depth first from the roots, Hilbert order for
    quadrilaterals refined XY and hexahedra refined XYZ, root_state), so the
    legacy mesh, which keeps the file's leaf order, numbers them the same;
    vertex ids renumbered 0.. (the top-level ones keep theirs);
  - 'boundary', 'vertex_parents' as in the NC v1.0 file (renumbered);
  - 'coarse_elements' (unless the case has none): the refined elements, each
    after its children (a child is referenced after it is defined), rows
    "ref_type children";
  - 'vertices': every vertex by id (MFEM keeps the top-level ones and puts the
    others at their parents' midpoint), or 'nodes': the nodes of the legacy
    mesh itself -- MFEM numbers a legacy mesh's vertices in its own tree order,
    so the GridFunction is made on the mesh MFEM reads from the straight
    legacy file, element by element from the original's (same elements, same
    local vertex order).
The proof the converter is right: MFEM reads every legacy file back and its
element count and its map at the lattice points of every element (so every
node) equal the NC v1.0 original's (checked here, the run fails otherwise).
NAME.expected is written as make_mfem_testdata.py's record() does; then
expected.txt: valid/invalid counts by MFEM's sampled det J.

usage: make_mfem_legacy_testdata.py [OUTDIR]
       make_mfem_legacy_testdata.py --check HOVALID [OUTDIR]
         (make_mfem_nc_testdata.py's check on OUTDIR's meshes)
"""
import os
import random
import re
import sys
import tempfile

import mfem.ser as mfem

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import make_mfem_testdata as base  # noqa: E402
import make_mfem_nc_testdata as nc  # noqa: E402

NCH = [0, 2, 2, 4, 2, 4, 4, 8]
NV = {2: 3, 3: 4, 4: 4, 5: 8, 6: 6}


def tables():
    """MFEM's Hilbert child orders and states, from hovalid's own copy"""
    src = open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "src", "io", "mfem_mesh.c")).read()
    out = {}
    for name in ("quad_hord", "quad_hst", "hex_hord", "hex_hst"):
        body = re.search(name + r"\[\d+\]\[\d+\] = \{(.*?)\};", src, re.S).group(1)
        out[name] = [[int(x) for x in row.split(",")] for row in re.findall(r"\{([^{}]*)\}", body)]
    return out


TAB = tables()


def parse_nc(path):
    toks = []
    with open(path) as f:
        text = f.read()
    head, _, rest = text.partition("\nnodes\n") if "\nnodes\n" in text else (text, "", "")
    for line in head.split("\n"):
        line = line.split("#")[0]
        toks.append(line.split())
    flat = [(t, i) for i, ln in enumerate(toks) for t in ln]
    pos = [0]

    def nxt():
        pos[0] += 1
        return flat[pos[0] - 1][0]
    assert nxt() == "MFEM"
    while nxt() != "dimension":
        pass
    M = {"dim": int(nxt()), "boundary": [], "vp": [], "state": [], "coords": None}
    assert nxt() == "elements"
    ne = int(nxt())
    rows = []
    for _ in range(ne):
        li = flat[pos[0]][1]
        row = []
        while pos[0] < len(flat) and flat[pos[0]][1] == li:
            row.append(int(nxt()))
        rows.append(row)
    M["rows"] = rows
    while pos[0] < len(flat):
        s = nxt()
        if s == "boundary":
            for _ in range(int(nxt())):
                a, g = int(nxt()), int(nxt())
                M["boundary"].append([a, g] + [int(nxt()) for _ in range({1: 2, 2: 3, 3: 4}[g])])
        elif s == "vertex_parents":
            M["vp"] = [[int(nxt()) for _ in range(3)] for _ in range(int(nxt()))]
        elif s == "root_state":
            M["state"] = [int(nxt()) for _ in range(int(nxt()))]
        elif s == "coordinates":
            n = int(nxt())
            sd = int(nxt())
            M["sdim"] = sd
            M["coords"] = [[nxt() for _ in range(sd)] for _ in range(n)]
        elif s == "mfem_mesh_end":
            break
    M["nodes"] = rest
    return M


def leaf_order(M):
    rows = M["rows"]
    child = set()
    for r in rows:
        if r[2] >= 0 and r[3]:
            child.update(r[4:])
    roots = [i for i in range(len(rows)) if rows[i][2] >= 0 and i not in child]
    st = M["state"] + [0] * (len(roots) - len(M["state"]))
    out = []

    def walk(x, s):
        r = rows[x]
        g, rt, ch = r[2], r[3], r[4:]
        if not rt:
            out.append(x)
            return
        for j in range(NCH[rt]):
            c, s2 = j, s
            if g == 3 and rt == 3:
                c, s2 = TAB["quad_hord"][s][j], TAB["quad_hst"][s][j]
            elif g == 5 and rt == 7:
                c, s2 = TAB["hex_hord"][s][j], TAB["hex_hst"][s][j]
            walk(ch[c], s2)
    for i, x in enumerate(roots):
        walk(x, st[i])
    return out, roots


def legacy_text(M, coarse, coords_text):
    """the legacy file's text; coords_text: the 'vertices' section's tail"""
    rows = M["rows"]
    leaves, roots = leaf_order(M)
    top = {p[0] for p in M["vp"]}
    # renumber node ids: top-level ones keep theirs, the others follow
    ids = sorted({v for x in leaves for v in rows[x][4:]})
    ntop = [v for v in ids if v not in top]
    ren = {v: v for v in ntop}
    assert sorted(ntop) == list(range(len(ntop))), "top-level ids are 0.."
    for v in ids:
        if v not in ren:
            ren[v] = len(ren)
    M["ren"] = ren
    L = ["MFEM mesh v1.1", "", "#", "# MFEM Geometry Types (see mesh/geom.hpp):", "#", "# POINT       = 0",
         "# SEGMENT     = 1", "# TRIANGLE    = 2", "# SQUARE      = 3", "# TETRAHEDRON = 4", "# CUBE        = 5",
         "# PRISM       = 6", "#", "", "dimension", str(M["dim"]), "", "elements", str(len(leaves))]
    for x in leaves:
        r = rows[x]
        L.append(" ".join(str(c) for c in [r[1], r[2]] + [ren[v] for v in r[4:]]))
    L += ["", "boundary", str(len(M["boundary"]))]
    for b in M["boundary"]:
        L.append(" ".join(str(c) for c in b[:2] + [ren[v] for v in b[2:]]))
    L += ["", "vertex_parents", str(len(M["vp"]))]
    for v, a, b in sorted(M["vp"], key=lambda t: ren[t[0]]):
        L.append("%d %d %d" % (ren[v], ren[a], ren[b]))
    if coarse:
        num = {x: i for i, x in enumerate(leaves)}
        crow = []

        def post(x):
            r = rows[x]
            if not r[3]:
                return num[x]
            kids = [post(c) for c in r[4:]]
            num[x] = len(leaves) + len(crow)
            crow.append([r[3]] + kids)
            return num[x]
        for x in roots:
            post(x)
        L += ["", "coarse_elements", str(len(crow))]
        L += [" ".join(str(c) for c in row) for row in crow]
    L += ["", "vertices", str(len(ren))]
    return "\n".join(L) + "\n" + coords_text(ren)


def positions(M, ren):
    """every vertex by its new id: top-level from the file, others midpoints"""
    par = {v: (a, b) for v, a, b in M["vp"]}
    memo = {}

    def pos(v):
        if v not in memo:
            if v in par:
                a, b = pos(par[v][0]), pos(par[v][1])
                memo[v] = [(x + y) * 0.5 for x, y in zip(a, b)]
            else:
                memo[v] = [float(c) for c in M["coords"][v]]
        return memo[v]
    inv = sorted(ren, key=lambda v: ren[v])
    return [pos(v) for v in inv]


def mapped(m):
    nodes = m.GetNodes()
    p = nodes.FESpace().GetMaxElementOrder() if nodes is not None else 1
    out = []
    for e in range(m.GetNE()):
        g = m.GetElementGeometry(e)
        T = m.GetElementTransformation(e)
        for a in base.lattice(g, p):
            ip = mfem.IntegrationPoint()
            ip.Set3(a[0] / p, a[1] / p, a[2] / p)
            T.SetIntPoint(ip)
            out.append((e, [float(c) for c in T.Transform(ip, mfem.Vector(m.SpaceDimension()))]))
    return out


def legacy(ncpath, outpath, coarse):
    M = parse_nc(ncpath)
    orig = mfem.Mesh(ncpath, 1, 0, False)
    sd = M.get("sdim", orig.SpaceDimension())

    def straight(ren):
        return "%d\n" % sd + "".join(" ".join("%.17g" % c for c in x[:sd]) + "\n" for x in positions(M, ren))
    if M["coords"] is None:
        # curved: the straight legacy mesh at the original's vertices, then its
        # nodes, element by element
        V = {}
        for e in range(orig.GetNE()):
            r_leaf = leaf_order(M)[0][e]
            for k, v in enumerate(M["rows"][r_leaf][4:]):
                V[v] = list(orig.GetVertexArray(orig.GetElementVertices(e)[k]))
        M["coords"] = [V.get(i, [0.0] * sd) for i in range(max(V) + 1)]
        M["sdim"] = sd = orig.SpaceDimension()
        with tempfile.TemporaryDirectory() as d:
            tmp = os.path.join(d, "s.mesh")
            with open(tmp, "w") as f:
                f.write(legacy_text(M, coarse, straight))
            lm = mfem.Mesh(tmp, 1, 0, False)
        of = orig.GetNodes().FESpace()
        fec = mfem.FiniteElementCollection.New(of.FEColl().Name())
        lfes = mfem.FiniteElementSpace(lm, fec, of.GetVDim(), of.GetOrdering())
        lm.SetNodalFESpace(lfes)
        ln, on = lm.GetNodes(), orig.GetNodes()
        for e in range(orig.GetNE()):
            a, b = list(of.GetElementVDofs(e)), list(lfes.GetElementVDofs(e))
            assert len(a) == len(b)
            for i, j in zip(a, b):
                ln[j] = on[i]
        # the file holds the nodes in the old order MFEM reorders from
        # (GridFunction::LegacyNCReorder): vertex dofs by vertex id, edge dofs
        # oriented from the lower id to the higher
        F = [ln[i] for i in range(ln.Size())]
        leaves = leaf_order(M)[0]
        ren = M["ren"]
        vid = {}
        for e in range(lm.GetNE()):
            for k, v in enumerate(M["rows"][leaves[e]][4:]):
                vid[lm.GetElementVertices(e)[k]] = ren[v]
        vd = of.GetVDim()
        if of.FEColl().Name().startswith("L2"):
            vid = {}  # no vertex or edge dofs: nothing to reorder
        for v, i in vid.items():
            for j in range(vd):
                F[lfes.DofToVDof(i, j)] = ln[lfes.DofToVDof(v, j)]
        for ed in range(lm.GetNEdges() if vid else 0):
            ev = list(lm.GetEdgeVertices(ed))
            if vid[ev[0]] > vid[ev[1]]:
                dofs = list(lfes.GetEdgeInteriorDofs(ed))
                n = len(dofs)
                for k in range(n):
                    for j in range(vd):
                        F[lfes.DofToVDof(dofs[n - 1 - k], j)] = ln[lfes.DofToVDof(dofs[k], j)]
        for i in range(ln.Size()):
            ln[i] = F[i]
        with tempfile.TemporaryDirectory() as d:
            tmp = os.path.join(d, "c.mesh")
            lm.Print(tmp)
            text = open(tmp).read()
        tail = text[text.index("\nnodes\n") + 1:]
        tail = tail[:tail.index("mfem_mesh_end")].rstrip() + "\n"
        body = legacy_text(M, coarse, lambda ren: "\n" + tail)
    else:
        body = legacy_text(M, coarse, straight)
    with open(outpath, "w") as f:
        f.write(body)
    # the proof: MFEM reads the legacy file as the same mesh
    lm = mfem.Mesh(outpath, 1, 0, False)
    assert lm.GetNE() == orig.GetNE(), (outpath, lm.GetNE(), orig.GetNE())
    assert lm.Nonconforming()
    A, B = mapped(orig), mapped(lm)
    assert len(A) == len(B)
    worst = max(max(abs(x - y) for x, y in zip(a[1], b[1])) for a, b in zip(A, B))
    assert worst < 1e-12, (outpath, worst)
    return lm.GetNE(), worst


def conforming_gap(out):
    """a legacy file with coarse_elements but no vertex_parents (MFEM makes it
    a conforming mesh and reads its nodes as they are, no reordering) whose
    vertex ids skip one (8 is 10): 2 x 2 warped P3 quadrilaterals"""
    rows = ["1 3 0 1 4 3", "1 3 1 2 5 4", "1 3 3 4 7 6", "1 3 4 5 10 7"]
    head = ("MFEM mesh v1.1\n\ndimension\n2\n\nelements\n4\n%s\n\nboundary\n0\n\ncoarse_elements\n1\n"
            "3 0 1 3 2\n\nvertices\n9\n" % "\n".join(rows))
    xy = ["0 0", "0.5 0", "1 0", "0 0.5", "0.5 0.5", "1 0.5", "0 1", "0.5 1", "1 1"]
    with tempfile.TemporaryDirectory() as d:
        tmp = os.path.join(d, "s.mesh")
        with open(tmp, "w") as f:
            f.write(head.replace(" 10 ", " 8 ") + "2\n" + "\n".join(xy) + "\n")
        m = mfem.Mesh(tmp, 1, 0, False)
        assert not m.Nonconforming()
        base.set_nodes(m, "H1_2D_P3", mfem.Ordering.byVDIM)
        m.Transform(base.Warp(2))
        c = os.path.join(d, "c.mesh")
        m.Print(c)
        text = open(c).read()
    tail = text[text.index("\nnodes\n") + 1:].rstrip() + "\n"
    path = os.path.join(out, "conf-ce-gap.mesh")
    with open(path, "w") as f:
        f.write(head + "\n" + tail)
    lm = mfem.Mesh(path, 1, 0, False)
    A, B = mapped(m), mapped(lm)
    assert lm.GetNE() == 4 and max(max(abs(x - y) for x, y in zip(a[1], b[1])) for a, b in zip(A, B)) < 1e-12
    base.record(path, os.path.join(out, "conf-ce-gap.expected"))


def main():
    if len(sys.argv) >= 3 and sys.argv[1] == "--check":
        sys.exit(nc.check(sys.argv[2], sys.argv[3] if len(sys.argv) > 3 else "tests/data/mfem_legacy"))
    out = sys.argv[1] if len(sys.argv) > 1 else "tests/data/mfem_legacy"
    os.makedirs(out, exist_ok=True)
    B, V = mfem.Ordering.byNODES, mfem.Ordering.byVDIM
    cases = [
        # name, geometries, grid, rounds, fraction, iso, collection, ordering, perturb, coarse_elements
        ("quad-straight", [3], 3, 3, 0.4, False, None, V, 0, True),
        ("quad-straight-nc", [3], 3, 3, 0.4, False, None, V, 0, False),
        ("quad-iso-p2", [3], 3, 3, 0.4, True, "H1_2D_P2", V, 0, True),
        ("quad-p3", [3], 2, 3, 0.4, False, "H1_2D_P3", B, 0, True),
        ("quad-p3-nc", [3], 2, 3, 0.4, False, "H1_2D_P3", B, 0, False),
        ("quad-p2-bad", [3], 3, 3, 0.4, False, "H1_2D_P2", V, 0.3, True),
        ("tri-straight", [2], 3, 3, 0.4, False, None, V, 0, True),
        ("tri-p2", [2], 3, 3, 0.4, False, "H1_2D_P2", V, 0, True),
        ("hex-straight", [5], 2, 2, 0.4, False, None, V, 0, True),
        ("hex-iso-p2", [5], 2, 2, 0.3, True, "H1_3D_P2", V, 0, True),
        ("hex-p2", [5], 2, 2, 0.4, False, "H1_3D_P2", B, 0, True),
        ("hex-p3-nc", [5], 1, 3, 0.6, False, "H1_3D_P3", V, 0, False),
        # P3 faces: 4 dofs a quadrilateral face, oriented by the vertex
        # numbering (the tree's Hilbert order, root states included)
        ("hex-iso-p3", [5], 2, 1, 0.4, True, "H1_3D_P3", V, 0, True),
        ("hex-p2-bad", [5], 2, 2, 0.4, False, "H1_3D_P2", V, 0.3, True),
        ("tet-p2", [4], 1, 2, 0.6, False, "H1_3D_P2", V, 0, True),
        ("prism-p2", [6], 2, 2, 0.4, False, "H1_3D_P2", V, 0, True),
        ("prism-straight-nc", [6], 1, 2, 0.5, False, None, V, 0, False),
        ("quad-l2-p2", [3], 3, 3, 0.5, False, "L2_T1_2D_P2", B, 0, True),
    ]
    counts = ["# file valid invalid: MFEM's det J sampled on the lattice of order 2 p + 2 (tools/make_mfem_legacy_testdata.py)"]
    for name, geoms, n, rounds, frac, iso, fec, ordering, bad, coarse in cases:
        rng = random.Random("legacy-" + name)
        if fec is None:
            rng2 = random.Random("v-" + name)
            m = base.rotated(geoms, n, rng2)
            for i in range(m.GetNV()):
                v = m.GetVertexArray(i)
                for c in range(m.Dimension()):
                    v[c] = v[c] + rng2.uniform(-0.05, 0.05)
            m.EnsureNCMesh(True)
            nc.refine(m, rng, rounds, frac, iso)
        else:
            m = nc.make(geoms, n, rng, rounds, frac, iso)
            base.set_nodes(m, fec, ordering)
            m.Transform(base.Warp(m.Dimension()))
            if bad:
                base.perturb(m, rng, bad)
        with tempfile.TemporaryDirectory() as d:
            src = os.path.join(d, "nc.mesh")
            m.Print(src)
            path = os.path.join(out, name + ".mesh")
            ne, worst = legacy(src, path, coarse)
        base.record(path, os.path.join(out, name + ".expected"))
        print(name, ne, "elements, MFEM reads it as the NC v1.0 original (largest difference %g)" % worst)
        with open(os.path.join(out, name + ".expected")) as f:
            dm = [float(line.split()[5]) for line in f if line.startswith("E ")]
        counts.append("%s.mesh %d %d" % (name, sum(1 for x in dm if x > 0), sum(1 for x in dm if x <= 0)))
    conforming_gap(out)
    counts.append("conf-ce-gap.mesh 4 0")
    with open(os.path.join(out, "expected.txt"), "w") as f:
        f.write("\n".join(counts) + "\n")


if __name__ == "__main__":
    main()
