#!/usr/bin/env python3
"""Write the hostile and malformed Gmsh .msh files of tests/data/bad/ (Python
standard library only) and the tables tests/data/bad/msh_errors.txt (MSH 2.2
and 4.1) and tests/data/bad/msh40_errors.txt (MSH 4.0) of what the reader must
say about each: FILE<TAB>text the message must contain.

Run from the repository root:  python3 tools/make_bad_msh.py
Each file is small; the large inputs of the memory tests are generated at run
time by tests/cli_test.sh and tests/test_io_msh.c.  Files that must read
(sk-*.msh: supported elements beside skipped ones) get no line in the table.
"""
import os
import struct

OUT = "tests/data/bad"
TABLE = os.path.join(OUT, "msh_errors.txt")
TABLE40 = os.path.join(OUT, "msh40_errors.txt")
M64 = 2**64 - 1


class Bin:
    """binary fields of one byte order ('<' or '>')"""

    def __init__(self, order="<"):
        self.o = order

    def i32(self, *v):
        return struct.pack(self.o + "%di" % len(v), *v)

    def u64(self, *v):
        return struct.pack(self.o + "%dQ" % len(v), *v)

    def f64(self, *v):
        return struct.pack(self.o + "%dd" % len(v), *v)


class Bin4(Bin):
    """MSH 4.1 of data size 4 (a 32-bit writer's size_t): 4-byte counts and tags"""

    def u64(self, *v):
        return struct.pack(self.o + "%dI" % len(v), *v)


def head41(b, binary=1):
    s = b"$MeshFormat\n4.1 %d %d\n" % (binary, 4 if isinstance(b, Bin4) else 8)
    if binary:
        s += b.i32(1) + b"\n"
    return s + b"$EndMeshFormat\n"


def head22(b, binary=1):
    s = b"$MeshFormat\n2.2 %d 8\n" % binary
    if binary:
        s += b.i32(1) + b"\n"
    return s + b"$EndMeshFormat\n"


TET = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]


def nodes41(b, blocks, nn=None, lo=1, hi=None):
    """blocks: (dim, tag, parametric, tags, coords (flat), count or None)"""
    total = sum(len(t) for _, _, _, t, _, _ in blocks)
    s = b"$Nodes\n" + b.u64(len(blocks), total if nn is None else nn, lo, hi if hi is not None else total)
    for d, tag, par, tags, xyz, cnt in blocks:
        s += b.i32(d, tag, par) + b.u64(len(tags) if cnt is None else cnt) + b.u64(*tags) + b.f64(*xyz)
    return s + b"\n$EndNodes\n"


def elems41(b, blocks, ne=None):
    """blocks: (dim, tag, type, [(tag, nodes...)], count or None)"""
    total = sum(len(e) for _, _, _, e, _ in blocks)
    s = b"$Elements\n" + b.u64(len(blocks), total if ne is None else ne, 1, max(total, 1))
    for d, tag, typ, els, cnt in blocks:
        s += b.i32(d, tag, typ) + b.u64(len(els) if cnt is None else cnt)
        for e in els:
            s += b.u64(*e)
    return s + b"\n$EndElements\n"


def tet_nodes41(b, **kw):
    return nodes41(b, [(3, 1, 0, [1, 2, 3, 4], [c for p in TET for c in p], None)], **kw)


def tet_elems41(b, **kw):
    return elems41(b, [(3, 1, 4, [(1, 1, 2, 3, 4)], None)], **kw)


def ascii41(nodes, elems):
    return ("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n%s$EndNodes\n$Elements\n%s$EndElements\n"
            % (nodes, elems)).encode()


def ascii22(body):
    return ("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n" + body).encode()


N22 = "$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n$EndNodes\n"
N41 = "1 4 1 4\n3 1 0 4\n1\n2\n3\n4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"


def tet41(b, nodes_kw=None, elems_kw=None):
    return head41(b) + tet_nodes41(b, **(nodes_kw or {})) + tet_elems41(b, **(elems_kw or {}))


def v22b_nodes(b, recs, n=None):
    s = b"$Nodes\n%d\n" % (len(recs) if n is None else n)
    for t, x, y, z in recs:
        s += b.i32(t) + b.f64(x, y, z)
    return s + b"\n$EndNodes\n"


def v22b_elems(b, typ, els, ntags=0, cnt=None, ne=None):
    """one block: els = [(number, [tags], [nodes])]"""
    s = b"$Elements\n%d\n" % (len(els) if ne is None else ne)
    s += b.i32(typ, len(els) if cnt is None else cnt, ntags)
    for num, tags, nodes in els:
        s += b.i32(num, *tags) + b.i32(*nodes)
    return s + b"\n$EndElements\n"


TET22 = [(1, 0, 0, 0), (2, 1, 0, 0), (3, 0, 1, 0), (4, 0, 0, 1)]


def hex_nodes(n):
    """n^3 equispaced nodes of [0,1]^3 in any order (the elements are skipped)"""
    return [(i / (n - 1), j / (n - 1), k / (n - 1)) for k in range(n) for j in range(n) for i in range(n)]


def cases():
    """(file name, bytes, expected message or None when the file must read)"""
    le, be = Bin("<"), Bin(">")
    xyz = [c for p in TET for c in p]
    c = []

    def bad(name, data, msg, line):
        c.append((name, data, "%s:%d: %s" % (name, line, msg)))

    # ---- binary 4.1: counts against the data, and wrapping sums ----
    # a second node block of 2^64 - 1 nodes: total + count wrapped, heap overflow
    # (4096 more bytes of tags: the write went that far past the arrays)
    bad("v41b-node-block-wrap.msh",
        head41(le) + nodes41(le, [(3, 1, 0, [1], [0, 0, 0], None),
                                  (3, 1, 0, [2, 3, 4] + [5] * 512, xyz[3:], M64)], nn=4) + tet_elems41(le),
        "node blocks hold more nodes than the 4 announced", 6)
    bad("v41b-nodes-huge.msh", tet41(le, {"nn": 10**12}), "nodes: 1000000000000 announced, but the", 6)
    # data size 4: counts of 4 bytes, checked the same way; data sizes other than 8 and 4 refused
    z4 = Bin4("<")
    bad("v41z4-nodes-huge.msh", tet41(z4, {"nn": 2**32 - 1}), "nodes: 4294967295 announced, but the", 6)
    bad("v41z4-elems-short.msh", tet41(z4, elems_kw={"ne": 1})[:-22], "elements in the block: 1 announced, but", 9)
    bad("v41-data-size-16.msh", b"$MeshFormat\n4.1 1 16\n" + le.i32(1) + b"\n$EndMeshFormat\n",
        "data size must be 8 or 4, not 16", 2)
    bad("v41b-nodes-max.msh", tet41(le, {"nn": M64}), "nodes: 18446744073709551615 announced", 6)
    bad("v41b-node-blocks-max.msh",
        head41(le) + b"$Nodes\n" + le.u64(M64, 4, 1, 4) + le.i32(3, 1, 0) + le.u64(4, 1, 2, 3, 4) + le.f64(*xyz)
        + b"\n$EndNodes\n" + tet_elems41(le), "node blocks: 18446744073709551615 announced", 6)
    # parametric: 3 more coordinates a node, which the block lacks
    bad("v41b-node-block-short.msh", head41(le) + nodes41(le, [(3, 1, 1, [1, 2, 3, 4], xyz, None)]),
        "nodes in the block: 4 announced, but", 6)
    bad("v41b-elems-max.msh", tet41(le, elems_kw={"ne": M64}), "elements: 18446744073709551615 announced", 9)
    bad("v41b-elem-block-wrap.msh",
        head41(le) + tet_nodes41(le) + elems41(le, [(3, 1, 4, [(1, 1, 2, 3, 4)], None),
                                                   (3, 1, 4, [(2, 1, 2, 3, 4)] * 40, M64)], ne=2),
        "element blocks hold more elements than the 2 announced", 9)
    bad("v41b-elem-block-short.msh",
        head41(le) + tet_nodes41(le) + elems41(le, [(3, 1, 4, [(1, 1, 2, 3, 4)] * 3, 10)], ne=10),
        "elements in the block: 10 announced, but", 9)
    # 10^17 entities, 2^64 - 1 physical tags
    ent = b"$Entities\n" + le.u64(10**17, 0, 0, 0) + b"\n$EndEntities\n"
    bad("v41b-entities-huge.msh", head41(le) + ent + tet_nodes41(le) + tet_elems41(le),
        "entities: 100000000000000000 announced", 6)
    ent = b"$Entities\n" + le.u64(1, 0, 0, 0) + le.i32(1) + le.f64(0, 0, 0) + le.u64(M64) + b"\n$EndEntities\n"
    bad("v41b-physical-max.msh", head41(le) + ent + tet_nodes41(le) + tet_elems41(le),
        "physical tags: 18446744073709551615 announced", 6)
    bad("v41b-entity-dim.msh", head41(le) + nodes41(le, [(7, 1, 0, [1, 2, 3, 4], xyz, None)]) + tet_elems41(le),
        "entity dimension 7 out of range", 6)
    bad("v41b-unknown-type.msh", head41(le) + tet_nodes41(le) + elems41(le, [(3, 1, 999, [(1, 1, 2, 3, 4)], None)]),
        "unknown element type 999 (element 1)", 9)
    bad("v41b-unknown-node.msh", head41(le) + tet_nodes41(le) + elems41(le, [(3, 1, 4, [(1, 1, 2, 3, 99)], None)]),
        "element 1 refers to node 99, which is not defined", 9)
    bad("v41b-duplicate-node.msh", head41(le) + nodes41(le, [(3, 1, 0, [1, 2, 2, 4], xyz, None)]) + tet_elems41(le),
        "node tag 2 defined twice in $Nodes", 5)
    bad("v41b-big-endian-huge.msh", tet41(be, {"nn": 10**15}), "nodes: 1000000000000000 announced", 6)
    bad("v41b-bad-marker.msh", tet41(le).replace(le.i32(1) + b"\n", le.i32(2) + b"\n", 1),
        "bad endianness marker in binary file", 3)
    bad("v41b-cut-header.msh", (head41(le) + b"$Nodes\n" + le.u64(1, 4))[:-3],
        "unexpected end of file in binary data: expected the number of nodes", 6)

    # ---- binary 2.2 ----
    bad("v22b-nodes-huge.msh", head22(le) + v22b_nodes(le, TET22, n=10**9), "nodes: 1000000000 announced", 6)
    bad("v22b-negative-node.msh", head22(le) + v22b_nodes(le, TET22[:3] + [(-5, 0, 0, 1)])
        + v22b_elems(le, 4, [(1, [], [1, 2, 3, 4])]), "negative node number -5", 7)
    bad("v22b-tags-huge.msh", head22(le) + v22b_nodes(le, TET22) + v22b_elems(le, 4, [(1, [], [1, 2, 3, 4])],
                                                                          ntags=2**31 - 1),
        "elements in the block: 1 announced", 11)
    bad("v22b-element-negative-node.msh", head22(le) + v22b_nodes(le, TET22)
        + v22b_elems(le, 4, [(1, [0], [1, 2, 3, 4]), (2, [0], [1, 2, -3, 4])], ntags=1),
        "negative node number -3", 11)
    bad("v22b-negative-count.msh", head22(le) + v22b_nodes(le, TET22)
        + v22b_elems(le, 4, [(1, [], [1, 2, 3, 4])], cnt=-1), "an element count must not be negative (-1)", 11)
    bad("v22b-elems-huge.msh", head22(le) + v22b_nodes(le, TET22) + b"$Elements\n2000000000\n" + le.i32(4, 1, 0),
        "elements: 2000000000 announced", 10)

    # ---- ASCII ----
    # elements of 120 nodes (tetrahedra of order 7) on blank lines: the parallel
    # path sized its node array by the claim (960 bytes per line of 3 bytes)
    bad("a41-blank-elements.msh", ascii41(N41, "1 500 1 500\n3 1 72 500\n" + "  \n" * 500),
        "section ended early: expected an element tag, found '$EndElements'", 519)
    # the same in 2.2: lines claiming 120 nodes and holding none
    bad("a22-short-elements.msh", ascii22(N22 + "$Elements\n400\n" + "1 72 0\n" * 400 + "$EndElements\n"),
        "section ended early: expected a node tag, found '$EndElements'", 413)
    bad("a22-nodes-huge.msh", ascii22("$Nodes\n1000000000000\n1 0 0 0\n$EndNodes\n"),
        "nodes: 1000000000000 announced, but the 19 bytes left in the file hold at most 2", 5)
    bad("a41-node-blocks-huge.msh", ascii41("1000000000000 4 1 4\n" + N41.split("\n", 1)[1], "1 1 1 1\n3 1 4 1\n1 1 2 3 4\n"),
        "node blocks: 1000000000000 announced", 5)
    bad("a22-elems-huge.msh", ascii22(N22 + "$Elements\n999999999999\n1 4 0 1 2 3 4\n$EndElements\n"),
        "elements: 999999999999 announced", 12)
    bad("a22-negative-count.msh", ascii22("$Nodes\n-4\n" + N22.split("\n", 2)[2]), "the number of nodes must not be negative (-4)", 5)
    bad("a41-negative-block.msh", ascii41("1 4 1 4\n3 1 0 -1\n", "0 0 0 0\n"), "a node count must not be negative (-1)", 6)
    bad("a22-negative-node.msh", ascii22(N22 + "$Elements\n1\n1 4 0 1 2 3 -7\n$EndElements\n"),
        "a node tag must not be negative (-7)", 13)
    bad("a22-duplicate-node.msh", ascii22(N22.replace("4 0 0 1", "2 0 0 1") + "$Elements\n1\n1 4 0 1 2 3 2\n$EndElements\n"),
        "node tag 2 defined twice in $Nodes", 4)
    bad("a22-second-nodes.msh", ascii22("$Nodes\n0\n$EndNodes\n" + N22 + "$Elements\n1\n1 4 0 1 2 3 4\n$EndElements\n"),
        "a second $Nodes section", 7)
    bad("a41-zero-blocks.msh", ascii41("0 4 1 4\n", "0 0 0 0\n"), "node blocks hold 0 nodes, 4 announced", 5)
    bad("a22-zero-nodes.msh", ascii22("$Nodes\n0\n$EndNodes\n$Elements\n1\n1 4 0 1 2 3 4\n$EndElements\n"),
        "element 1 refers to node 1, which is not defined", 9)
    bad("a22-nul-number.msh", ascii22(N22.replace("3 0 1 0", "3 0 1\0.5 0") + "$Elements\n0\n$EndElements\n"),
        "a NUL byte where a coordinate was expected, in '1?.5'", 8)
    bad("a22-nul-header.msh", ascii22(N22.replace("$Nodes", "$Nodes\0x") + "$Elements\n0\n$EndElements\n"),
        "expected a section header ($Name), found '$Nodes?x'", 4)
    bad("a22-long-token.msh", ascii22(N22 + "$Elements\n1\n1 4 0 1 2 3 " + "4" * 5000 + "\n$EndElements\n"),
        "expected a node tag (an integer), found '4444", 13)

    # ---- files that read: types of more than 128 nodes are kept and skipped ----
    h = hex_nodes(10)  # 1000 nodes
    body = "$Nodes\n%d\n" % (4 + len(h)) + "".join("%d 0 0 0\n" % t for t in (1, 2, 3)) + "4 0 0 1\n"
    body += "".join("%d %.17g %.17g %.17g\n" % (i + 5, x, y, z) for i, (x, y, z) in enumerate(h)) + "$EndNodes\n"
    body = body.replace("2 0 0 0", "2 1 0 0", 1).replace("3 0 0 0", "3 0 1 0", 1)
    els = ["1 4 0 1 2 3 4", "2 93 0 " + " ".join(str(i + 5) for i in range(125)),
           "3 98 0 " + " ".join(str(i + 5) for i in range(1000)), "4 94 0 " + " ".join(str(i + 5) for i in range(216))]
    c.append(("sk-v22-big-types.msh", ascii22(body + "$Elements\n4\n" + "\n".join(els) + "\n$EndElements\n"), None))
    tags = list(range(1, 5 + len(h)))
    coords = xyz + [v for p in h for v in p]
    for name, bo in (("sk-v41b-big-types.msh", le), ("sk-v41b-big-types-be.msh", be)):
        c.append((name, head41(bo) + nodes41(bo, [(3, 1, 0, tags, coords, None)])
                  + elems41(bo, [(3, 1, 4, [(1, 1, 2, 3, 4)], None), (3, 1, 93, [(2,) + tuple(range(5, 130))], None),
                                 (3, 1, 98, [(3,) + tuple(range(5, 1005)), (5,) + tuple(range(5, 1005))], None),
                                 (3, 1, 4, [(4, 1, 2, 3, 4)], None)]), None))
    c.append(("sk-v22b-big-types.msh", head22(le) + v22b_nodes(le, TET22 + [(i + 5, x, y, z) for i, (x, y, z) in enumerate(h)])
              + b"$Elements\n3\n" + le.i32(4, 1, 1, 1, 7, 1, 2, 3, 4) + le.i32(98, 1, 1, 2, 7, *range(5, 1005))
              + le.i32(93, 1, 0, 3, *range(5, 130)) + b"\n$EndElements\n", None))
    # sparse and huge node tags (a sorted map, not a table of 10^18 entries)
    c.append(("ok-v41b-sparse-tags.msh", head41(le) + nodes41(le, [(3, 1, 0, [1, 10**18, 2**63, M64], xyz, None)])
              + elems41(le, [(3, 1, 4, [(1, 1, 10**18, 2**63, M64)], None)]), None))
    return c


# ---- MSH 4.0: the layout of Gmsh 4.0's writer (8-byte counts, 4-byte tags) ----

def head40(b, binary=1, size=8):
    s = b"$MeshFormat\n4 %d %d\n" % (binary, size)
    if binary:
        s += b.i32(1) + b"\n"
    return s + b"$EndMeshFormat\n"


def nodes40(b, blocks, nn=None, nb=None):
    """blocks: (entity tag, dim, parametric, [(tag, x, y, z, params...)], count or None)"""
    total = sum(len(r) for _, _, _, r, _ in blocks)
    s = b"$Nodes\n" + b.u64(len(blocks) if nb is None else nb, total if nn is None else nn)
    for tag, d, par, recs, cnt in blocks:
        s += b.i32(tag, d, par) + b.u64(len(recs) if cnt is None else cnt)
        for rec in recs:
            s += b.i32(rec[0]) + b.f64(*rec[1:])
    return s + b"\n$EndNodes\n"


def elems40(b, blocks, ne=None):
    """blocks: (entity tag, dim, type, [(tag, nodes...)], count or None)"""
    total = sum(len(e) for _, _, _, e, _ in blocks)
    s = b"$Elements\n" + b.u64(len(blocks), total if ne is None else ne)
    for tag, d, typ, els, cnt in blocks:
        s += b.i32(tag, d, typ) + b.u64(len(els) if cnt is None else cnt)
        for e in els:
            s += b.i32(*e)
    return s + b"\n$EndElements\n"


TET40 = [(i + 1,) + p for i, p in enumerate(TET)]


def tet_nodes40(b, recs=None, **kw):
    return nodes40(b, [(1, 3, 0, TET40 if recs is None else recs, None)], **kw)


def tet_elems40(b, nodes=(1, 2, 3, 4), **kw):
    return elems40(b, [(1, 3, 4, [(1,) + tuple(nodes)], None)], **kw)


def ascii40(nodes, elems, head="4 0 8"):
    return ("$MeshFormat\n%s\n$EndMeshFormat\n$Nodes\n%s$EndNodes\n$Elements\n%s$EndElements\n"
            % (head, nodes, elems)).encode()


N40 = "1 4\n1 3 0 4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n"
E40 = "1 1\n1 3 4 1\n1 1 2 3 4\n"


def cases40():
    """(file name, bytes, expected message) of MSH 4.0 files"""
    le, be = Bin("<"), Bin(">")
    c = []

    def bad(name, data, msg, line):
        c.append((name, data, "%s:%d: %s" % (name, line, msg)))

    h = head40(le)
    ok = h + tet_nodes40(le) + tet_elems40(le)
    # counts beyond the file: refused before anything is allocated by them
    bad("v40b-nodes-huge.msh", h + tet_nodes40(le, nn=10**12) + tet_elems40(le), "nodes: 1000000000000 announced, but the", 6)
    bad("v40b-nodes-max.msh", h + tet_nodes40(le, nn=M64) + tet_elems40(le), "nodes: 18446744073709551615 announced", 6)
    bad("v40b-node-blocks-huge.msh", h + tet_nodes40(le, nb=10**15) + tet_elems40(le),
        "node blocks: 1000000000000000 announced", 6)
    bad("v40b-big-endian-huge.msh", head40(be) + tet_nodes40(be, nn=10**15) + tet_elems40(be),
        "nodes: 1000000000000000 announced", 6)
    # a second block of 2^64 - 1 nodes: total + count would wrap
    bad("v40b-node-block-wrap.msh", h + nodes40(le, [(1, 3, 0, TET40[:1], None), (1, 3, 0, TET40[1:] * 40, M64)], nn=4)
        + tet_elems40(le), "node blocks hold more nodes than the 4 announced", 6)
    # truncated inside a block: 4 nodes announced, 2 there
    bad("v40b-node-block-cut.msh", (h + tet_nodes40(le))[:len(h) + 7 + 16 + 20 + 2 * 28],
        "nodes: 4 announced, but the 76 bytes left in the file hold at most 2", 6)
    # parametric nodes of a surface (u v each) written without them: the block overruns the file
    bad("v40b-parametric-short.msh", (h + nodes40(le, [(1, 2, 1, TET40, None)]))[:-len(b"\n$EndNodes\n")],
        "nodes in the block: 4 announced, but the 112 bytes left in the file hold at most 2", 6)
    bad("v40b-node-tag-zero.msh", h + tet_nodes40(le, [(0, 0, 0, 0)] + TET40[1:]) + tet_elems40(le, (0, 2, 3, 4)),
        "node tag 0 (Gmsh's node tags start at 1)", 6)
    bad("v40b-node-tag-negative.msh", h + tet_nodes40(le, TET40[:2] + [(-3, 0, 1, 0), TET40[3]]) + tet_elems40(le),
        "negative node tag -3", 6)
    bad("v40b-duplicate-node.msh", h + tet_nodes40(le, TET40[:2] + [(2, 0, 1, 0), TET40[3]]) + tet_elems40(le, (1, 2, 2, 4)),
        "node tag 2 defined twice in $Nodes", 5)
    bad("v40b-entity-dim.msh", h + nodes40(le, [(1, 7, 0, TET40, None)]) + tet_elems40(le),
        "entity dimension 7 out of range", 6)
    bad("v40b-data-size.msh", head40(le, size=4) + tet_nodes40(le) + tet_elems40(le), "data size must be 8, not 4", 2)
    bad("v40b-bad-marker.msh", ok.replace(le.i32(1) + b"\n", le.i32(3) + b"\n", 1), "bad endianness marker in binary file", 3)
    bad("v40b-cut-header.msh", (h + b"$Nodes\n" + le.u64(1, 4))[:-3],
        "unexpected end of file in binary data: expected the number of nodes", 6)
    # elements
    bad("v40b-elems-max.msh", h + tet_nodes40(le) + tet_elems40(le, ne=M64), "elements: 18446744073709551615 announced", 9)
    bad("v40b-elem-block-wrap.msh", h + tet_nodes40(le) + elems40(le, [(1, 3, 4, [(1, 1, 2, 3, 4)], None),
                                                                      (1, 3, 4, [(2, 1, 2, 3, 4)] * 40, M64)], ne=2),
        "element blocks hold more elements than the 2 announced", 9)
    bad("v40b-elem-block-short.msh", h + tet_nodes40(le) + elems40(le, [(1, 3, 4, [(1, 1, 2, 3, 4)] * 3, 10)], ne=10),
        "elements in the block: 10 announced, but", 9)
    bad("v40b-unknown-type.msh", h + tet_nodes40(le) + elems40(le, [(1, 3, 999, [(1, 1, 2, 3, 4)], None)]),
        "unknown element type 999 (element 1)", 9)
    bad("v40b-unknown-node.msh", h + tet_nodes40(le) + tet_elems40(le, (1, 2, 3, 99)),
        "element 1 refers to node 99, which is not defined", 9)
    bad("v40b-element-node-zero.msh", h + tet_nodes40(le) + tet_elems40(le, (1, 0, 3, 4)),
        "element 1 refers to node 0, which is not defined", 9)
    bad("v40b-element-negative-node.msh", h + tet_nodes40(le) + tet_elems40(le, (1, 2, -3, 4)), "negative node number -3", 9)
    # a wrong point count for the type: the next block header is read from element data, and then the end
    bad("v40b-short-element.msh", h + tet_nodes40(le) + elems40(le, [(1, 3, 11, [(1, 1, 2, 3, 4)], None)]),
        "elements in the block: 1 announced, but the 34 bytes left in the file hold at most 0", 9)
    # $Entities: 10^17 points; a point with 4.1's 3 coordinates (4.0 has a box of 6) reads past the section
    ent = b"$Entities\n" + le.u64(10**17, 0, 0, 0) + b"\n$EndEntities\n"
    bad("v40b-entities-huge.msh", h + ent + tet_nodes40(le) + tet_elems40(le), "entities: 100000000000000000 announced", 6)
    ent = b"$Entities\n" + le.u64(1, 0, 0, 0) + le.i32(1) + le.f64(0, 0, 0) + le.u64(0) + b"\n$EndEntities\n"
    bad("v40b-entities-41-point.msh", h + ent + tet_nodes40(le) + tet_elems40(le), "physical tags:", 6)

    # written where unsigned long has 4 bytes (Gmsh 4.0 on Windows): counts of 4 bytes, refused by a count
    u32 = lambda *v: struct.pack("<%dI" % len(v), *v)  # noqa: E731
    win = h + b"$Nodes\n" + u32(1, 4) + le.i32(1, 3, 0) + u32(4) + b"".join(le.i32(r[0]) + le.f64(*r[1:]) for r in TET40)
    win += b"\n$EndNodes\n$Elements\n" + u32(1, 1) + le.i32(1, 3, 4) + u32(1) + le.i32(1, 1, 2, 3, 4) + b"\n$EndElements\n"
    bad("v40b-windows-counts.msh", win, "nodes: 12884901889 announced, but the", 6)

    # ---- ASCII 4.0 ----
    bad("a40-nodes-huge.msh", ascii40("1 1000000000000\n1 3 0 1\n1 0 0 0\n", E40),
        "nodes: 1000000000000 announced, but the", 5)
    bad("a40-node-blocks-huge.msh", ascii40("1000000000000 4\n" + N40.split("\n", 1)[1], E40), "node blocks: 1000000000000 announced", 5)
    bad("a40-short-block.msh", ascii40(N40.replace("1 3 0 4", "1 3 0 5").replace("1 4", "1 5", 1), E40),
        "section ended early: expected a node tag, found '$EndNodes'", 11)
    bad("a40-node-tag-zero.msh", ascii40(N40.replace("1 0 0 0", "0 0 0 0"), E40.replace(" 1 2 3 4", " 0 2 3 4")),
        "node tag 0 (Gmsh's node tags start at 1)", 7)
    bad("a40-negative-node.msh", ascii40(N40.replace("2 1 0 0", "-2 1 0 0"), E40), "negative node tag -2", 8)
    bad("a40-entity-dim.msh", ascii40(N40.replace("1 3 0 4", "1 5 0 4"), E40), "entity dimension 5 out of range", 6)
    # a surface block flagged parametric whose nodes lack u v: node 1's u v are "2 1", node 2's tag "0"
    bad("a40-parametric-short.msh", ascii40(N40.replace("1 3 0 4", "1 2 1 4"), E40),
        "node tag 0 (Gmsh's node tags start at 1)", 8)
    bad("a40-short-element.msh", ascii40(N40, E40.replace("1 1 2 3 4", "1 1 2 3")),
        "section ended early: expected a node tag, found '$EndElements'", 16)
    bad("a40-unknown-node.msh", ascii40(N40, E40.replace("1 1 2 3 4", "1 1 2 3 99")),
        "element 1 refers to node 99, which is not defined", 15)
    bad("a40-elems-huge.msh", ascii40(N40, "1 999999999999\n1 3 4 1\n1 1 2 3 4\n"), "elements: 999999999999 announced, but the 32 bytes left", 13)
    bad("a40-data-size.msh", ascii40(N40, E40, "4 0 16"), "data size must be 8, not 16", 2)
    # a 4.1 section under a 4.0 header: "1 4" of "1 4 1 4" is 1 block of 4 nodes, "1 4 3 1" its header
    bad("a40-v41-body.msh", ascii40("1 4 1 4\n3 1 0 4\n1\n2\n3\n4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n", E40),
        "entity dimension 4 out of range", 6)
    return c


def main():
    os.makedirs(OUT, exist_ok=True)
    rows = ["# tests/data/bad files of the .msh reader and what their message must contain",
            "# (files of tools/make_bad_msh.py, which writes this table, and bad-section.msh)",
            "bad-section.msh\tbad-section.msh:10: expected $EndNodes"]
    for name, data, want in cases():
        with open(os.path.join(OUT, name), "wb") as f:
            f.write(data)
        if want is not None:
            rows.append("%s\t%s" % (name, want))
    with open(TABLE, "w") as f:
        f.write("\n".join(rows) + "\n")
    rows = ["# tests/data/bad files of the .msh reader in MSH 4.0 and what their message must contain",
            "# (tools/make_bad_msh.py writes the files and this table)"]
    for name, data, want in cases40():
        with open(os.path.join(OUT, name), "wb") as f:
            f.write(data)
        rows.append("%s\t%s" % (name, want))
    with open(TABLE40, "w") as f:
        f.write("\n".join(rows) + "\n")


if __name__ == "__main__":
    main()
