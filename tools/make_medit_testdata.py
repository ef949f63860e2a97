#!/usr/bin/env python3
"""Write tests/data/medit/: the perturbed meshes of tests/data/*.msh again as
Medit files, in the layout libMeshb writes (sources/libmeshb7.c: GmfSetKwd,
GmfSetLin, RecWrd/RecDblWrd/SetPos), ASCII .mesh and binary .meshb of every
version (1: float32 reals, int32 integers and positions; 2: float64 reals;
3: 64-bit positions; 4: 64-bit integers too), little- and big-endian.

Python standard library only.  The .msh files are read here (MSH 2.2 ASCII or
binary, MSH 4.1 ASCII or binary); their nodes become the Medit vertices in
tag order, their elements (points dropped) the Medit element keywords, one
keyword per Gmsh type in order of first appearance and the elements of each
in file order.  tests/test_io_medit.c certifies each file and the .msh and
compares every element's verdict and bounds (version 1 files: against the
.msh with its coordinates rounded to float32, which is what they hold).

Node orders written (the reader's defaults, src/io/medit.c): Gmsh's, but the
P2 tetrahedron's nodes 8 and 9 swapped and the P2 prism in Gmsh's
meditPrism18 order; HexahedraQ2 (no default order) always with a
HexahedraQ2Ordering, and some files with a shuffled ...Ordering of their
own (the nodes written in that shuffled order).
Usage: python3 tools/make_medit_testdata.py
"""
import os
import random
import struct

OUT = "tests/data/medit"

# Gmsh type -> (Medit keyword, its code in libMeshb's table, nodes)
KW = {1: ("Edges", 5, 2), 8: ("EdgesP2", 25, 3), 26: ("EdgesP3", 92, 4),
      2: ("Triangles", 6, 3), 9: ("TrianglesP2", 24, 6), 21: ("TrianglesP3", 90, 10),
      3: ("Quadrilaterals", 7, 4), 10: ("QuadrilateralsQ2", 27, 9),
      4: ("Tetrahedra", 8, 4), 11: ("TetrahedraP2", 30, 10), 29: ("TetrahedraP3", 96, 20),
      6: ("Prisms", 9, 6), 13: ("PrismsP2", 86, 18), 5: ("Hexahedra", 10, 8), 12: ("HexahedraQ2", 33, 27)}
ORDCODE = {"TetrahedraP2": 133, "HexahedraQ2": 139, "TrianglesP3": 130, "QuadrilateralsQ2": 131, "PrismsP2": 137}
# Medit node j is Gmsh node PERM[t][j] (defaults of the reader)
PERM = {11: [0, 1, 2, 3, 4, 5, 6, 7, 9, 8], 13: [0, 1, 2, 3, 4, 5, 6, 9, 7, 12, 14, 13, 8, 10, 11, 15, 17, 16]}
NO_DEFAULT = {12}
# nodes of the Gmsh types of the .msh files
NN = {15: 1, 1: 2, 8: 3, 26: 4, 2: 3, 9: 6, 21: 10, 3: 4, 10: 9, 4: 4, 11: 10, 29: 20, 6: 6, 13: 18, 5: 8, 12: 27}

# Gmsh nodes' lattice points (order p; units 1/p) for the Ordering keywords
def lattice(t):
    if t == 11:
        v = [(0, 0, 0), (2, 0, 0), (0, 2, 0), (0, 0, 2)]
        e = [(0, 1), (1, 2), (2, 0), (3, 0), (3, 2), (3, 1)]
        return 2, v + [tuple((v[a][k] + v[b][k]) // 2 for k in range(3)) for a, b in e]
    if t == 21:
        return 3, [(0, 0), (3, 0), (0, 3), (1, 0), (2, 0), (2, 1), (1, 2), (0, 2), (0, 1), (1, 1)]
    if t == 10:
        return 2, [(0, 0), (2, 0), (2, 2), (0, 2), (1, 0), (2, 1), (1, 2), (0, 1), (1, 1)]
    if t == 12:
        v = [(0, 0, 0), (2, 0, 0), (2, 2, 0), (0, 2, 0), (0, 0, 2), (2, 0, 2), (2, 2, 2), (0, 2, 2)]
        e = [(0, 1), (0, 3), (0, 4), (1, 2), (1, 5), (2, 3), (2, 6), (3, 7), (4, 5), (4, 7), (5, 6), (6, 7)]
        f = [(0, 3, 2, 1), (0, 1, 5, 4), (0, 4, 7, 3), (1, 2, 6, 5), (2, 3, 7, 6), (4, 5, 6, 7)]
        pts = v + [tuple((v[a][k] + v[b][k]) // 2 for k in range(3)) for a, b in e]
        pts += [tuple(sum(v[i][k] for i in q) // 4 for k in range(3)) for q in f] + [(1, 1, 1)]
        return 2, pts
    if t == 13:
        v = [(0, 0, 0), (2, 0, 0), (0, 2, 0), (0, 0, 2), (2, 0, 2), (0, 2, 2)]
        e = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 4), (2, 5), (3, 4), (3, 5), (4, 5)]
        f = [(0, 1, 4, 3), (0, 2, 5, 3), (1, 2, 5, 4)]
        pts = v + [tuple((v[a][k] + v[b][k]) // 2 for k in range(3)) for a, b in e]
        return 2, pts + [tuple(sum(v[i][k] for i in q) // 4 for k in range(3)) for q in f]
    raise ValueError(t)


def bezier_index(t, p, a):
    """libMeshb's Bezier indices of the node at lattice point a"""
    if t in (11,):
        return (p - a[0] - a[1] - a[2], a[0], a[1], a[2])
    if t in (21,):
        return (p - a[0] - a[1], a[0], a[1])
    if t in (13,):
        return (p - a[0] - a[1], a[0], a[1], a[2])
    return tuple(a)


# ---- MSH -------------------------------------------------------------------
def read_msh(path):
    data = open(path, "rb").read()
    def section(name):
        i = data.index(b"$" + name + b"\n") + len(name) + 2
        return i, data.index(b"$End" + name, i)
    fs, fe = section(b"MeshFormat")
    ver, ft, _ = data[fs:fe].split(b"\n")[0].split()
    binary = ft == b"1"
    i = fs + len(data[fs:fe].split(b"\n")[0]) + 1
    if binary:
        i += 4  # the int 1
    ns, ne_ = section(b"Nodes")
    es, ee = section(b"Elements")
    nodes, elems = {}, []
    if ver.startswith(b"2"):
        if not binary:
            L = data[ns:ne_].split(b"\n")
            for l in L[1:1 + int(L[0])]:
                w = l.split()
                nodes[int(w[0])] = tuple(float(x) for x in w[1:4])
            L = data[es:ee].split(b"\n")
            for l in L[1:1 + int(L[0])]:
                w = [int(x) for x in l.split()]
                elems.append((w[1], w[3 + w[2]:]))
        else:
            nl = data.index(b"\n", ns)
            n = int(data[ns:nl]); p = nl + 1
            for _ in range(n):
                t, x, y, z = struct.unpack_from("<iddd", data, p); p += 28
                nodes[t] = (x, y, z)
            nl = data.index(b"\n", es)
            n = int(data[es:nl]); p = nl + 1
            while n:
                t, cnt, ntag = struct.unpack_from("<iii", data, p); p += 12
                nn = NN[t]
                for _ in range(cnt):
                    w = struct.unpack_from("<%di" % (1 + ntag + nn), data, p); p += 4 * (1 + ntag + nn)
                    elems.append((t, list(w[1 + ntag:])))
                n -= cnt
    else:
        if not binary:
            tok = data[ns:ne_].split()
            q = 0
            def nxt():
                nonlocal q
                q += 1
                return tok[q - 1]
            nb = int(nxt()); nxt(); nxt(); nxt()
            for _ in range(nb):
                nxt(); nxt(); nxt(); cnt = int(nxt())
                tags = [int(nxt()) for _ in range(cnt)]
                for tg in tags:
                    nodes[tg] = (float(nxt()), float(nxt()), float(nxt()))
            tok = data[es:ee].split(); q = 0
            nb = int(nxt()); nxt(); nxt(); nxt()
            for _ in range(nb):
                nxt(); nxt(); t = int(nxt()); cnt = int(nxt())
                for _ in range(cnt):
                    nxt()
                    elems.append((t, [int(nxt()) for _ in range(NN[t])]))
        else:
            p = ns
            nb, _, _, _ = struct.unpack_from("<4Q", data, p); p += 32
            for _ in range(nb):
                _, _, _, cnt = struct.unpack_from("<iiiQ", data, p); p += 20
                tags = struct.unpack_from("<%dQ" % cnt, data, p); p += 8 * cnt
                xyz = struct.unpack_from("<%dd" % (3 * cnt), data, p); p += 24 * cnt
                for k, tg in enumerate(tags):
                    nodes[tg] = xyz[3 * k:3 * k + 3]
            p = es
            nb, _, _, _ = struct.unpack_from("<4Q", data, p); p += 32
            for _ in range(nb):
                _, _, t, cnt = struct.unpack_from("<iiiQ", data, p); p += 20
                nn = NN[t]
                for _ in range(cnt):
                    w = struct.unpack_from("<%dQ" % (1 + nn), data, p); p += 8 * (1 + nn)
                    elems.append((t, list(w[1:])))
    return nodes, elems


# ---- Medit -------------------------------------------------------------------
def f32(x):
    return struct.unpack("<f", struct.pack("<f", x))[0]


class Mesh:
    def __init__(self, nodes, elems, dim):
        self.tags = sorted(nodes)
        idx = {t: i + 1 for i, t in enumerate(self.tags)}
        self.xyz = [nodes[t] for t in self.tags]
        self.dim = dim
        self.blocks = []  # (gmsh type, [node lists in Medit order (1-based)])
        order = []
        for t, _ in elems:
            if t != 15 and t not in order:
                order.append(t)
        for t in order:
            self.blocks.append((t, [[idx[v] for v in ns] for tt, ns in elems if tt == t]))


def medit_lines(m, t, ns, perm):
    return [[ns[g] for g in perm] for ns in ns]


def layout(m, shuffle, rnd):
    """the keywords to write: list of (name, code, lines, kind) with kind 'i' ints or 'r'"""
    out = []
    for t, els in m.blocks:
        name, code, nn = KW[t]
        perm = PERM.get(t, list(range(nn)))
        ordering = None
        if t in NO_DEFAULT or (t in shuffle):
            perm = list(range(nn))
            if t in shuffle:
                rnd.shuffle(perm)
            p, lat = lattice(t)
            ordering = [list(bezier_index(t, p, lat[g])) for g in perm]
        if ordering:
            out.append((name + "Ordering", ORDCODE[name], ordering, "i"))
        out.append((name, code, [[ns[g] for g in perm] + [1] for ns in els], "i"))
    return out


def write_ascii(path, m, ver, kws, extra=True, bezier=False):
    fmt = (lambda x: "%.9g" % f32(x)) if ver == 1 else repr
    with open(path, "w") as f:
        f.write("MeshVersionFormatted %d\n\nDimension %d\n\n" % (ver, m.dim))
        if extra:  # keywords hovalid skips: by their layout, and an unknown name
            f.write("# a comment line\nCorners\n2\n1\n2\n\nComments\n1\n written by make_medit_testdata.py\n\n")
            f.write("HovalidUnknownKeyword 3 1 2 3\n\n")
        if bezier:
            f.write("BezierBasis\n1\n\n")
        f.write("Vertices\n%d\n" % len(m.xyz))
        for p in m.xyz:
            f.write(" ".join(fmt(x) for x in p[:m.dim]) + " 0\n")
        for name, code, lines, _ in kws:
            f.write("\n%s\n%d\n" % (name, len(lines)))
            for l in lines:
                f.write(" ".join(str(v) for v in l) + "\n")
        if extra:
            f.write("\nRequiredVertices\n1\n1\n")
        f.write("\nEnd\n")


def write_binary(path, m, ver, kws, big, extra=True, bezier=False):
    e = ">" if big else "<"
    I = "q" if ver == 4 else "i"
    P = "q" if ver >= 3 else "i"
    R = "f" if ver == 1 else "d"
    buf = bytearray(struct.pack(e + "ii", 1, ver))

    def kw(code, count, payload):
        # code, the next keyword's position, the count, the lines
        start = len(buf)
        head = struct.pack(e + "i", code)
        nxt_len = len(head) + struct.calcsize(e + P) + (struct.calcsize(e + I) if count is not None else 0) + len(payload)
        buf.extend(head + struct.pack(e + P, start + nxt_len))
        if count is not None:
            buf.extend(struct.pack(e + I, count))
        buf.extend(payload)

    kw(3, None, struct.pack(e + "i", m.dim))  # Dimension: an int32 in every version
    if extra:
        kw(13, 2, struct.pack(e + "2" + I, 1, 2))  # Corners
        kw(250, None, b"\x07" * 12)  # a code beyond libMeshb's table: skipped by its position
    if bezier:
        kw(125, None, struct.pack(e + I, 1))
    pay = bytearray()
    for p in m.xyz:
        pay += struct.pack(e + str(m.dim) + R, *p[:m.dim]) + struct.pack(e + I, 0)
    kw(4, len(m.xyz), bytes(pay))
    for name, code, lines, _ in kws:
        pay = bytearray()
        for l in lines:
            pay += struct.pack(e + str(len(l)) + I, *l)
        kw(code, len(lines), bytes(pay))
    # End: libMeshb writes its position field as 0
    buf.extend(struct.pack(e + "i", 54) + struct.pack(e + P, 0))
    open(path, "wb").write(bytes(buf))


def main():
    os.makedirs(OUT, exist_ok=True)
    rnd = random.Random(20261216)
    specs = [  # source .msh, dimension, versions ascii, binary (version, big), shuffled types, bezier copy
        ("box-tet10-perturbed", 3, [1, 2, 4], [(1, 0), (1, 1), (2, 0), (3, 1), (4, 0), (4, 1)], [11]),
        ("disk-tri10-perturbed", 2, [2], [(2, 0)], [21]),
        ("slab-prism18-perturbed", 3, [2], [(3, 1)], [13]),
        ("cube-hex27-perturbed", 3, [2], [(4, 0)], []),
        ("square-quad9-perturbed", 2, [2], [(2, 1)], [10]),
    ]
    for name, dim, av, bv, shuf in specs:
        nodes, elems = read_msh("tests/data/%s.msh" % name)
        m = Mesh(nodes, elems, dim)
        base = name.replace("-perturbed", "")
        kws = layout(m, [], rnd)
        for v in av:
            write_ascii("%s/%s-v%d.mesh" % (OUT, base, v), m, v, kws)
        for v, big in bv:
            write_binary("%s/%s-v%d-%s.meshb" % (OUT, base, v, "be" if big else "le"), m, v, kws, big)
        if shuf:  # the file's own node order, through its ...Ordering keyword
            kws = layout(m, shuf, rnd)
            write_ascii("%s/%s-ordering.mesh" % (OUT, base), m, 2, kws)
            write_binary("%s/%s-ordering-v3-le.meshb" % (OUT, base), m, 3, kws, False)
    # Bezier control points: the disk's nodes read as a Bezier net
    nodes, elems = read_msh("tests/data/disk-tri10-perturbed.msh")
    m = Mesh(nodes, elems, 2)
    write_ascii("%s/disk-tri10-bezier.mesh" % OUT, m, 2, layout(m, [], rnd), extra=False, bezier=True)
    write_binary("%s/disk-tri10-bezier-v2-le.meshb" % OUT, m, 2, layout(m, [], rnd), False, extra=False, bezier=True)


if __name__ == "__main__":
    main()
