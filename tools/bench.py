#!/usr/bin/env python3
"""make bench: hovalid against Gmsh's minDetJac, same machine, same run, same files.

Generates (once, cached in build/bench/) reproducible perturbed meshes of about
2e5 elements with the gmsh Python package: P2 tets, P3 tets, P2 triangles, Q2
hexes, and invalid-heavy P3 tets (p3tet_bad).  High-order nodes are moved by a seeded random fraction of the local
element size, so that some elements are invalid and some need subdivision.
Times, on one thread and certification only:
  * hovalid (certify_seconds of --json, -j 1), best of --hv-repeat runs;
  * gmsh.model.mesh.getElementQualities(tags, "minDetJac") with
    General.NumThreads = 1, best of --repeat runs;
and hovalid -j 2 against -j 1: runs interleaved, -j 1 then -j 2; the speed-up
is the median over these pairs of the ratio of their certify_seconds (and,
for comparison, best -j 1 over best -j 2), and
hovalid's reading speed on the ASCII file with 1 and 2 threads (best read_seconds
of the -j 1 runs and of the -j 2 runs).
The machine is shared: the best of many short runs is the estimate least
disturbed by other load.
Usage: python3 tools/bench.py [--hovalid build/hovalid] [--repeat 3] [--hv-repeat 15] [--only p2tet,...]
                              [--baseline OTHER/hovalid]
"""
import argparse
import json
import os
import statistics
import random
import subprocess
import sys
import time

try:
    import gmsh
except ImportError:
    sys.exit("make bench needs the gmsh Python package: pip install gmsh")

CASES = {  # name: (dim, order, builder, target count, perturbation fraction)
    "p2tet": (3, 2, "box", 2e5, 0.10),
    "p3tet": (3, 3, "box", 2e5, 0.03),
    "p2tri": (2, 2, "square", 2e5, 0.12),
    "q2hex": (3, 2, "hexbox", 2e5, 0.08),
    # invalid-heavy: P3 tets whose high-order nodes move by 10 % of the local
    # size (about 58 % invalid): the speed of finding the negative
    "p3tet_bad": (3, 3, "box", 2e5, 0.10),
}


def build(name, out):
    dim, order, kind, target, frac = CASES[name]
    # a fixed seed per case (str hash() is salted per process: not reproducible)
    rnd = random.Random(sum(ord(ch) * 131 ** i for i, ch in enumerate(name)))
    gmsh.model.add(name)
    if kind == "box":
        gmsh.model.occ.addBox(0, 0, 0, 1, 1, 1)
        gmsh.model.occ.synchronize()
        h = (5.0 / target) ** (1 / 3)  # about 5 tets per h^3
        gmsh.option.setNumber("Mesh.MeshSizeMin", h)
        gmsh.option.setNumber("Mesh.MeshSizeMax", h)
        gmsh.model.mesh.generate(3)
    elif kind == "square":
        gmsh.model.occ.addRectangle(0, 0, 0, 1, 1)
        gmsh.model.occ.synchronize()
        h = (2.3 / target) ** 0.5
        gmsh.option.setNumber("Mesh.MeshSizeMin", h)
        gmsh.option.setNumber("Mesh.MeshSizeMax", h)
        gmsh.model.mesh.generate(2)
    else:
        n = round(target ** (1 / 3))
        gmsh.model.occ.addBox(0, 0, 0, 1, 1, 1)
        gmsh.model.occ.synchronize()
        for c in gmsh.model.getEntities(1):
            gmsh.model.mesh.setTransfiniteCurve(c[1], n + 1)
        for s in gmsh.model.getEntities(2):
            gmsh.model.mesh.setTransfiniteSurface(s[1])
            gmsh.model.mesh.setRecombine(2, s[1])
        gmsh.model.mesh.setTransfiniteVolume(1)
        gmsh.model.mesh.generate(3)
    gmsh.model.mesh.setOrder(order)
    ntags, coord, _ = gmsh.model.mesh.getNodes()
    types, etags, enodes = gmsh.model.mesh.getElements(dim)
    t, et, en = types[0], list(etags[0]), list(enodes[0])
    props = gmsh.model.mesh.getElementProperties(t)
    nn, npri = props[3], props[5]
    index = {tag: i for i, tag in enumerate(ntags)}
    coord = list(coord)
    size = {}
    for e in range(len(et)):
        nodes = en[e * nn:(e + 1) * nn]
        v = [coord[3 * index[x]:3 * index[x] + 3] for x in nodes[:npri]]
        hmin = min(sum((a - b) ** 2 for a, b in zip(v[i], v[j])) ** 0.5
                   for i in range(npri) for j in range(i + 1, npri))
        for x in nodes[npri:]:
            size[x] = min(size.get(x, hmin), hmin)
    for x in sorted(size):
        i = index[x]
        for c in range(dim):
            coord[3 * i + c] += frac * size[x] * (2 * rnd.random() - 1)
    gmsh.model.remove()
    gmsh.model.add(name + "-p")
    gmsh.model.addDiscreteEntity(dim, 1)
    gmsh.model.mesh.addNodes(dim, 1, list(ntags), coord)
    gmsh.model.mesh.addElementsByType(1, t, et, en)
    gmsh.option.setNumber("Mesh.MshFileVersion", 4.1)
    gmsh.option.setNumber("Mesh.Binary", 0)
    gmsh.write(out)
    gmsh.model.remove()
    return len(et)


def gmsh_time(path, dim, repeat):
    gmsh.open(path)
    types, etags, _ = gmsh.model.mesh.getElements(dim)
    tags = list(etags[0])
    best = 1e300
    for _ in range(repeat):
        t0 = time.perf_counter()
        q = gmsh.model.mesh.getElementQualities(tags, "minDetJac")
        best = min(best, time.perf_counter() - t0)
    ninv = sum(1 for x in q if x <= 0)
    gmsh.model.remove()
    return len(tags), best, ninv


def hv_run(hv, path, threads):
    out = subprocess.run([hv, "--json", "-j", str(threads), path], capture_output=True, text=True)
    if out.returncode not in (0, 1, 2):
        sys.exit(f"hovalid failed on {path}: {out.stderr}")
    return json.loads(out.stdout)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--hovalid", default="build/hovalid")
    ap.add_argument("--repeat", type=int, default=3, help="Gmsh timings: best of this many")
    ap.add_argument("--hv-repeat", type=int, default=15, help="hovalid runs per thread count (best taken; as many -j 1 / -j 2 pairs)")
    ap.add_argument("--only", default=",".join(CASES))
    ap.add_argument("--baseline", default=None,
                    help="another hovalid binary (e.g. a build of the previous commit): its one-thread "
                         "runs are interleaved with the -j 1 runs and its speed and the ratio printed")
    a = ap.parse_args()
    gmsh.initialize()
    gmsh.option.setNumber("General.Verbosity", 1)
    gmsh.option.setNumber("General.NumThreads", 1)
    os.makedirs("build/bench", exist_ok=True)
    rows = []
    for name in a.only.split(","):
        path = f"build/bench/{name}.msh"
        if not os.path.exists(path):
            print(f"generating {path} ...", file=sys.stderr)
            build(name, path)
        dim = CASES[name][0]
        n, tg, ginv = gmsh_time(path, dim, a.repeat)
        # hovalid runs are short (tens of ms of certification): many of them,
        # one and two threads interleaved, so that both see the same machine
        runs = {1: [], 2: []}
        base = []
        for _ in range(a.hv_repeat):
            for th in (1, 2):
                runs[th].append(hv_run(a.hovalid, path, th))
            if a.baseline:
                base.append(hv_run(a.baseline, path, 1))
        r1 = min(runs[1], key=lambda d: d["certify_seconds"])
        r2 = min(runs[2], key=lambda d: d["certify_seconds"])
        # speed-up per pair of consecutive -j 1 / -j 2 runs (same machine state),
        # median over the pairs: a best-of-N favours the one-thread runs, which
        # need one quiet core where a two-thread run needs two at once
        pairs = sorted(a["certify_seconds"] / b["certify_seconds"] for a, b in zip(runs[1], runs[2]))
        med = statistics.median(pairs)
        tread1 = min(d["read_seconds"] for d in runs[1])
        tread2 = min(d["read_seconds"] for d in runs[2])
        mb = os.path.getsize(path) / 1e6
        if base:
            b1 = min(d["certify_seconds"] for d in base)
            binv = min(base, key=lambda d: d["certify_seconds"])["invalid"]
            print("%s: baseline %.3g el/s (invalid %d), this build %.3g el/s (invalid %d): %.2fx"
                  % (name, n / b1, binv, n / r1["certify_seconds"], r1["invalid"], b1 / r1["certify_seconds"]),
                  file=sys.stderr)
        rows.append((name, n, r1["invalid"], r1["undecided"], r1["subdivided"], r1["exact"], ginv,
                     n / r1["certify_seconds"], n / tg, tg / r1["certify_seconds"],
                     med, r1["certify_seconds"] / r2["certify_seconds"], mb / tread1, mb / tread2))
    gmsh.finalize()
    print("| mesh | elements | invalid | undecided | subdivided | exact | gmsh minDetJac<=0 "
          "| hovalid el/s (1 thread) | gmsh el/s (1 thread) | ratio | 2 threads (median of pairs) "
          "| 2 threads (best / best) | read MB/s (1 thread) | read MB/s (2 threads) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print("| %s | %d | %d | %d | %d | %d | %d | %.3g | %.3g | %.1fx | %.2fx | %.2fx | %.0f | %.0f |" % r)


if __name__ == "__main__":
    main()
