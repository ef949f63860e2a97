#!/usr/bin/env python3
"""Make the MSH 4.0 test meshes of tests/data/msh40/ and their expected verdicts.

Each mesh is written three ways from one Gmsh model:
  NAME-v41.msh       MSH 4.1 ASCII, by Gmsh (the twin the 4.0 files must equal)
  NAME-v40.msh       MSH 4.0 ASCII, by Gmsh (Mesh.MshFileVersion 4.0)
  NAME-v40-bin.msh   MSH 4.0 binary, by this script: Gmsh 4.1x writes (and reads)
                     4.0 in ASCII only, so the binary layout is that of Gmsh
                     4.0's writer (GModelIO_MSH4.cpp of 2018): counts as 8-byte
                     unsigned long, entity and node/element tags as 4-byte int,
                     a bounding box of 6 doubles for every entity, points too,
                     and in a parametric block u on curves, u v on surfaces and
                     nothing on points and volumes
and one more, tet10-v40-bin-be.msh, big-endian with a $Periodic section.

Checks, so that the files are what the writers mean: Gmsh reads every 4.0 ASCII
file back to the model's nodes and elements; meshio (when installed: pip install
meshio) reads every non-parametric 4.0 binary file back to them too.  Expected
verdicts (tests/data/msh40/expected.txt) by the method of tools/make_testdata.py
(Gmsh's sampled Jacobians and minDetJac).  Needs the gmsh Python package; `make
test` does not: it reads the committed files.  Run from the repository root:
    python3 tools/make_msh40_testdata.py
"""
import os
import random
import struct
import sys

import gmsh

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import make_testdata as mt  # noqa: E402  (classify, perturb, nskipped: one method for every expected count)

OUT = "tests/data/msh40"
random.seed(20261216)


def model_data():
    """nodes {tag: xyz} and elements [(type, tag, nodes)] of the current model"""
    tags, xyz, _ = gmsh.model.mesh.getNodes()
    nodes = {int(t): tuple(xyz[3 * i:3 * i + 3]) for i, t in enumerate(tags)}
    els = []
    for d in range(4):
        for _, tg in gmsh.model.getEntities(d):
            types, etags, enodes = gmsh.model.mesh.getElements(d, tg)
            for t, et, en in zip(types, etags, enodes):
                nn = len(en) // len(et)
                els += [(int(t), int(et[i]), tuple(int(x) for x in en[i * nn:(i + 1) * nn])) for i in range(len(et))]
    return nodes, els


def write_bin40(path, parametric, order="<", periodic=False):
    """the current model as MSH 4.0 binary, in the layout of Gmsh 4.0's writer"""
    def i32(*v):
        return struct.pack(order + "%di" % len(v), *v)

    def u64(*v):
        return struct.pack(order + "%dQ" % len(v), *v)

    def f64(*v):
        return struct.pack(order + "%dd" % len(v), *v)

    ents = [gmsh.model.getEntities(d) for d in range(4)]
    s = b"$MeshFormat\n4 1 8\n" + i32(1) + b"\n$EndMeshFormat\n"
    s += b"$Entities\n" + u64(*[len(e) for e in ents])
    for d in range(4):
        for _, tg in ents[d]:
            phys = gmsh.model.getPhysicalGroupsForEntity(d, tg)
            s += i32(tg) + f64(*gmsh.model.getBoundingBox(d, tg)) + u64(len(phys)) + i32(*phys)
            if d > 0:
                bnd = [t for _, t in gmsh.model.getBoundary([(d, tg)], combined=False, oriented=True)]
                s += u64(len(bnd)) + i32(*bnd)
    s += b"\n$EndEntities\n"
    blocks = []
    total = 0
    for d in range(4):
        for _, tg in ents[d]:
            nt, xyz, par = gmsh.model.mesh.getNodes(d, tg, includeBoundary=False, returnParametricCoord=True)
            if len(nt):
                blocks.append((d, tg, nt, xyz, par))
                total += len(nt)
    s += b"$Nodes\n" + u64(len(blocks), total)
    for d, tg, nt, xyz, par in blocks:
        npar = d if parametric and d in (1, 2) else 0
        if npar and len(par) != npar * len(nt):
            par = [0.0] * (npar * len(nt))
        s += i32(tg, d, 1 if parametric else 0) + u64(len(nt))
        for i, t in enumerate(nt):
            s += i32(int(t)) + f64(*xyz[3 * i:3 * i + 3]) + f64(*par[npar * i:npar * (i + 1)])
    s += b"\n$EndNodes\n"
    eblocks = []
    for d in range(4):
        for _, tg in ents[d]:
            types, etags, enodes = gmsh.model.mesh.getElements(d, tg)
            eblocks += [(d, tg, t, et, en) for t, et, en in zip(types, etags, enodes)]
    s += b"$Elements\n" + u64(len(eblocks), sum(len(b[3]) for b in eblocks))
    for d, tg, t, et, en in eblocks:
        nn = len(en) // len(et)
        s += i32(tg, d, int(t)) + u64(len(et))
        for i, e in enumerate(et):
            s += i32(int(e), *[int(x) for x in en[i * nn:(i + 1) * nn]])
    s += b"\n$EndElements\n"
    if periodic:  # one link of 2 node pairs, with an affine transform: skipped by the reader
        nt = [int(t) for t in gmsh.model.mesh.getNodes()[0][:4]]
        s += b"$Periodic\n" + i32(1) + i32(2, 1, 2) + struct.pack(order + "q", -1) + f64(*([1.0] + [0.0] * 15))
        s += struct.pack(order + "q", 2) + i32(nt[0], nt[1], nt[2], nt[3]) + b"\n$EndPeriodic\n"
    with open(path, "wb") as f:
        f.write(s)


def check_gmsh(path, want):
    """Gmsh reads the file back to the same nodes and elements"""
    gmsh.model.add("check")
    gmsh.merge(path)
    got = model_data()
    gmsh.model.remove()
    assert got[0].keys() == want[0].keys(), path
    assert all(max(abs(a - b) for a, b in zip(got[0][k], want[0][k])) < 1e-15 * 4 for k in want[0]), path
    assert sorted(got[1]) == sorted(want[1]), path


def check_meshio(path, want):
    """meshio's MSH 4.0 reader (not parametric) gives the same points and element node lists"""
    try:
        import meshio.gmsh._gmsh40 as g40
    except ImportError:
        print("note: meshio not installed, %s not cross-checked" % path, file=sys.stderr)
        return
    with open(path, "rb") as f:
        f.readline(); f.readline(); f.read(5); f.readline()  # $MeshFormat, "4 1 8", marker + newline, $End
        m = g40.read_buffer(f, False, 8)
    tags = sorted(want[0])
    assert len(m.points) == len(tags), path
    # meshio orders points as the file does and reindexes connectivity: compare as coordinate tuples
    pts = [tuple(p) for p in m.points]
    got = sorted(tuple(pts[i] for i in c) for b in m.cells for c in b.data)
    nxyz = want[0]
    ref = sorted(tuple(nxyz[n] for n in e[2]) for e in want[1])
    # meshio reorders some types' nodes to VTK's order: compare the node sets of each element
    assert sorted(tuple(sorted(x)) for x in got) == sorted(tuple(sorted(x)) for x in ref), path


expected = []


def emit(name, dim, parametric, big_endian=False):
    gmsh.option.setNumber("Mesh.SaveParametric", 1 if parametric else 0)
    want = model_data()
    r = mt.classify(dim)
    assert all(x != 0 for x in r.values()), name
    v = sum(1 for x in r.values() if x == 1)
    iv = sum(1 for x in r.values() if x == -1)
    sk = mt.nskipped(dim)
    for ver, fn in ((4.1, "%s-v41.msh"), (4.0, "%s-v40.msh")):
        gmsh.option.setNumber("Mesh.MshFileVersion", ver)
        gmsh.option.setNumber("Mesh.Binary", 0)
        gmsh.write(os.path.join(OUT, fn % name))
        expected.append("%s %d %d %d" % (fn % name, v, iv, sk))
    write_bin40(os.path.join(OUT, "%s-v40-bin.msh" % name), parametric)
    expected.append("%s-v40-bin.msh %d %d %d" % (name, v, iv, sk))
    if big_endian:
        write_bin40(os.path.join(OUT, "%s-v40-bin-be.msh" % name), parametric, ">", periodic=True)
        expected.append("%s-v40-bin-be.msh %d %d %d" % (name, v, iv, sk))
    gmsh.option.setNumber("Mesh.SaveParametric", 0)
    return want, parametric


def perturbed(dim, order, frac, need_valid=True):
    """re-draw perturbations of the high-order nodes until every element is clear-cut and some are invalid"""
    for _ in range(50):
        gmsh.model.mesh.setOrder(1)
        gmsh.model.mesh.setOrder(order)
        mt.perturb(dim, frac)
        r = mt.classify(dim)
        if all(x != 0 for x in r.values()) and any(x == -1 for x in r.values()) and \
                (not need_valid or any(x == 1 for x in r.values())):
            return
    raise SystemExit("no clear-cut perturbation")


def main():
    os.makedirs(OUT, exist_ok=True)
    gmsh.initialize()
    gmsh.option.setNumber("General.Verbosity", 0)
    gmsh.option.setNumber("General.NumThreads", 1)
    made = []

    # P1, P2 (parametric nodes) and P3 tets of a box
    for order, size, frac, name in ((1, 0.5, 0, "box-tet4"), (2, 0.45, 0.07, "box-tet10"), (3, 0.6, 0.05, "box-tet20")):
        gmsh.model.add(name)
        gmsh.model.occ.addBox(0, 0, 0, 1, 1, 1)
        gmsh.model.occ.synchronize()
        gmsh.option.setNumber("Mesh.MeshSizeMin", size); gmsh.option.setNumber("Mesh.MeshSizeMax", size)
        gmsh.model.mesh.generate(3)
        if frac:
            perturbed(3, order, frac)
        made.append((name, emit(name, 3, order == 2, big_endian=order == 2)))
        gmsh.model.remove()

    # P3 triangles of a disk (parametric nodes on its curve and surface)
    gmsh.model.add("disk")
    gmsh.model.occ.addDisk(0, 0, 0, 1, 1)
    gmsh.model.occ.synchronize()
    gmsh.option.setNumber("Mesh.MeshSizeMin", 0.5); gmsh.option.setNumber("Mesh.MeshSizeMax", 0.5)
    gmsh.model.mesh.generate(2)
    perturbed(2, 3, 0.03)
    made.append(("disk-tri10", emit("disk-tri10", 2, True)))
    gmsh.model.remove()

    # Q2 hexes of a transfinite cube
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
    perturbed(3, 2, 0.09)
    made.append(("cube-hex27", emit("cube-hex27", 3, False)))
    gmsh.model.remove()

    # P2 prisms of an extruded triangle mesh
    gmsh.model.add("prism")
    gmsh.model.occ.addRectangle(0, 0, 0, 1, 1)
    gmsh.model.occ.synchronize()
    gmsh.option.setNumber("Mesh.MeshSizeMin", 0.5); gmsh.option.setNumber("Mesh.MeshSizeMax", 0.5)
    gmsh.model.occ.extrude([(2, 1)], 0, 0, 0.5, [2], recombine=True)
    gmsh.model.occ.synchronize()
    gmsh.model.mesh.generate(3)
    perturbed(3, 2, 0.06)
    made.append(("slab-prism18", emit("slab-prism18", 3, False)))
    gmsh.model.remove()

    for name, (want, parametric) in made:
        check_gmsh(os.path.join(OUT, name + "-v40.msh"), want)
        check_gmsh(os.path.join(OUT, name + "-v41.msh"), want)
        if not parametric:
            check_meshio(os.path.join(OUT, name + "-v40-bin.msh"), want)
    gmsh.finalize()
    with open(os.path.join(OUT, "expected.txt"), "w") as f:
        f.write("# file valid invalid skipped -- by tools/make_msh40_testdata.py (the method of make_testdata.py)\n")
        f.write("\n".join(expected) + "\n")


if __name__ == "__main__":
    main()
