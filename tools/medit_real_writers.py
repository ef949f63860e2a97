#!/usr/bin/env python3
"""Medit files written by real tools, certified against the .msh of the same mesh.

Needs the gmsh Python package, and meshio (pip install meshio, e.g. in a venv:
python3 -m venv /tmp/medit-venv && /tmp/medit-venv/bin/pip install meshio;
run this script with that venv's python, with gmsh importable).  Not run by
`make test`.  For each case Gmsh meshes a shape, the interior nodes are moved
by a seeded fraction of the mesh size (some elements tangle), and the mesh is
saved as .msh (MSH 4.1) and by Gmsh's own Medit writer (.mesh); linear meshes
also go through meshio (.msh read by meshio, written as .mesh and .meshb:
meshio writes linear elements only).  Every file is certified by the hovalid
given and its valid/invalid counts must equal the .msh's.
With --write DIR the small files are kept in DIR (tests/data/medit/real/) with
DIR/expected.txt (file valid invalid) for tests/cli_test.sh.
Usage: python3 tools/medit_real_writers.py build/hovalid [--write tests/data/medit/real]
"""
import json
import os
import random
import subprocess
import sys
import tempfile

import gmsh

try:
    import meshio
except ImportError:
    meshio = None

CASES = [  # name, dim, order, shape, recombine, mesh size, perturbation (fraction of the size), Gmsh's writer
    ("box-tet4", 3, 1, "box", False, 0.25, 0.9, 1),
    ("box-tet10", 3, 2, "box", False, 0.5, 0.25, 1),
    ("box-tet20", 3, 3, "box", False, 0.7, 0.04, 1),
    ("disk-tri6", 2, 2, "disk", False, 0.3, 0.15, 1),
    ("disk-tri10", 2, 3, "disk", False, 0.4, 0.08, 1),
    ("disk-tri15", 2, 4, "disk", False, 0.5, 0.02, 1),
    ("square-quad4", 2, 1, "square", True, 0.3, 0.9, 1),
    # Gmsh 4.15's Medit writer puts 9-node quadrilaterals under "Quadrilaterals"
    # (nine numbers where the keyword has four: hovalid refuses the file) and
    # writes no prisms at all: those cases go through meshio only
    ("slab-prism6", 3, 1, "slab", False, 0.4, 0.9, 0),
]


def build(name, dim, order, shape, recombine, h, frac, rnd):
    gmsh.clear()
    gmsh.model.add(name)
    occ = gmsh.model.occ
    if shape == "box":
        occ.addBox(0, 0, 0, 1, 1, 1)
    elif shape == "disk":
        occ.addDisk(0, 0, 0, 1, 1)
    elif shape == "square":
        occ.addRectangle(0, 0, 0, 1, 1)
    elif shape == "slab":
        s = occ.addRectangle(0, 0, 0, 1, 1)
        occ.extrude([(2, s)], 0, 0, 0.5, numElements=[2], recombine=True)
    occ.synchronize()
    gmsh.option.setNumber("Mesh.MeshSizeMax", h)
    gmsh.option.setNumber("Mesh.MeshSizeMin", h)
    gmsh.option.setNumber("Mesh.RecombineAll", 1 if recombine else 0)
    gmsh.option.setNumber("Mesh.SecondOrderIncomplete", 0)
    gmsh.model.mesh.generate(dim)
    gmsh.model.mesh.setOrder(order)
    # move the nodes inside the domain (dim-dimensional entities), seeded
    for d, t in gmsh.model.getEntities(dim):
        tags, xyz, _ = gmsh.model.mesh.getNodes(d, t, includeBoundary=False)
        for k, tag in enumerate(tags):
            p = [xyz[3 * k + c] + (rnd.uniform(-1, 1) * frac * h if c < dim else 0) for c in range(3)]
            gmsh.model.mesh.setNode(int(tag), p, [])


def counts(hv, path):
    out = subprocess.run([hv, "--json", path], capture_output=True, text=True)
    if out.returncode == 3:
        return None, out.stderr.strip()
    d = json.loads(out.stdout)
    return (d["valid"], d["invalid"], d["undecided"]), ""


def main():
    hv = sys.argv[1]
    keep = sys.argv[sys.argv.index("--write") + 1] if "--write" in sys.argv else None
    rnd = random.Random(20261216)
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    tmp = tempfile.mkdtemp()
    bad = 0
    rows = []
    for name, dim, order, shape, rec, h, frac, with_gmsh in CASES:
        build(name, dim, order, shape, rec, h, frac, rnd)
        msh = os.path.join(tmp, name + ".msh")
        gmsh.write(msh)
        files = []
        if with_gmsh:
            g = os.path.join(keep or tmp, name + "-gmsh.mesh")
            gmsh.write(g)
            files.append(g)
        if meshio and order == 1:
            m = meshio.read(msh)
            m.point_data, m.cell_data = {}, {}  # meshio 5.3 takes gmsh:dim_tags (2 columns) for the labels
            for ext in (".mesh", ".meshb"):
                f = os.path.join(keep or tmp, name + "-meshio" + ext)
                meshio.write(f, m)
                files.append(f)
        ref, _ = counts(hv, msh)
        for f in files:
            got, err = counts(hv, f)
            ok = got == ref
            bad += not ok
            print("%-28s %s  .msh %s%s" % (os.path.basename(f), got if got else err, ref, "" if ok else "   DIFFERENT"))
            rows.append((os.path.basename(f), got))
    gmsh.finalize()
    if keep:
        with open(os.path.join(keep, "expected.txt"), "w") as out:
            out.write("# file valid invalid -- by tools/medit_real_writers.py (Gmsh %s, meshio %s): the .msh's counts\n"
                      % (gmsh.__version__, meshio.__version__ if meshio else "-"))
            for f, c in rows:
                if c:
                    out.write("%s %d %d\n" % (f, c[0], c[1]))
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
