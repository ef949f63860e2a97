#!/usr/bin/env python3
"""Hostile and broken Exodus II files for tests/data/bad/ (Python stdlib only).

A small netCDF classic (CDF-1) writer lays out an Exodus II file the way the
Exodus library does (dimensions num_dim, num_nodes, num_elem, num_el_blk,
num_el_in_blk1, num_nod_per_el1; variables coordx/y/z, eb_prop1 with its
"ID" attribute, connect1 with its elem_type attribute, elem_num_map; the
global attributes version, api_version, floating_point_word_size,
file_size), then one thing is broken per file.  Each file's expected message
goes to tests/data/bad/exodus_errors.txt (tests/cli_test.sh runs it when the
tool is built with Exodus).  Usage: python3 tools/make_bad_exodus.py [outdir]
"""
import math
import os
import struct
import sys

NC_CHAR, NC_INT, NC_FLOAT, NC_DOUBLE = 2, 4, 5, 6
SIZE = {NC_CHAR: 1, NC_INT: 4, NC_FLOAT: 4, NC_DOUBLE: 8}
FMT = {NC_INT: ">i", NC_FLOAT: ">f", NC_DOUBLE: ">d"}


def pad4(b):
    return b + b"\0" * (-len(b) % 4)


def name(s):
    s = s.encode()
    return struct.pack(">i", len(s)) + pad4(s)


def values(t, v):
    if t == NC_CHAR:
        return pad4(v.encode() if isinstance(v, str) else v)
    return pad4(b"".join(struct.pack(FMT[t], x) for x in v))


def attrs(al):
    if not al:
        return struct.pack(">ii", 0, 0)
    out = struct.pack(">ii", 12, len(al))
    for n, t, v in al:
        cnt = len(v.encode() if isinstance(v, str) else v)
        out += name(n) + struct.pack(">ii", t, cnt) + values(t, v)
    return out


def cdf(dims, gatts, variables):
    """dims: [(name, length)]; variables: [(name, [dim names], type, [attrs], values)]
    (no record variables); returns the bytes of a CDF-1 file."""
    dl = dict(dims)
    dix = {n: i for i, (n, _) in enumerate(dims)}

    def header(begins):
        h = b"CDF\x01" + struct.pack(">i", 0)
        h += struct.pack(">ii", 10, len(dims)) + b"".join(name(n) + struct.pack(">i", l) for n, l in dims)
        h += attrs(gatts)
        h += struct.pack(">ii", 11, len(variables))
        for (n, dn, t, va, _), b in zip(variables, begins):
            cnt = 1
            for d in dn:
                cnt *= dl[d]
            vsize = min(cnt * SIZE[t] + (-cnt * SIZE[t]) % 4, 2 ** 31 - 1)
            h += name(n) + struct.pack(">i", len(dn)) + b"".join(struct.pack(">i", dix[d]) for d in dn)
            h += attrs(va) + struct.pack(">iii", t, vsize, b)
        return h

    data = [values(t, v) for (_, _, t, _, v) in variables]
    off = len(header([0] * len(variables)))
    begins = []
    for d in data:
        begins.append(off)
        off += len(d)
    return header(begins) + b"".join(data)


# one HEX8 cube split in 2 x 1 x 1: 12 nodes, 2 elements
NODES = [(x, y, z) for z in (0.0, 1.0) for y in (0.0, 1.0) for x in (0.0, 1.0, 2.0)]


def exodus(num_dim=3, nodes=None, num_nodes=None, num_elem=None, topo="HEX8", npe=8, conn=None,
           nelb=None, idmap=True, gatts=None, drop=(), coords_last=False, big_dim=None):
    """big_dim: (variable, dimension names) puts that variable on other
    dimensions, among them num_big (40), filled with 1s"""
    nodes = NODES if nodes is None else nodes
    if conn is None:
        def n(x, y, z):
            return 1 + x + 3 * y + 6 * z
        conn = []
        for x0 in (0, 1):
            conn += [n(x0, 0, 0), n(x0 + 1, 0, 0), n(x0 + 1, 1, 0), n(x0, 1, 0),
                     n(x0, 0, 1), n(x0 + 1, 0, 1), n(x0 + 1, 1, 1), n(x0, 1, 1)][:npe]
            conn += [conn[-1]] * (npe - 8)
    ne = len(conn) // npe
    nn = len(nodes) if num_nodes is None else num_nodes
    dims = [("len_string", 33), ("len_line", 81), ("four", 4), ("len_name", 33), ("num_dim", num_dim),
            ("num_nodes", nn), ("num_elem", ne if num_elem is None else num_elem), ("num_el_blk", 1),
            ("num_el_in_blk1", ne if nelb is None else nelb), ("num_nod_per_el1", npe)]
    if big_dim:
        dims.append(("num_big", 40))
    g = [("api_version", NC_FLOAT, [6.02]), ("version", NC_FLOAT, [6.02]),
         ("floating_point_word_size", NC_INT, [8]), ("file_size", NC_INT, [1]),
         ("title", NC_CHAR, "hovalid hostile test (tools/make_bad_exodus.py)")]
    if gatts is not None:
        g = gatts
    v = [("eb_status", ["num_el_blk"], NC_INT, [], [1]),
         ("eb_prop1", ["num_el_blk"], NC_INT, [("name", NC_CHAR, "ID")], [10])]
    for c, cn in enumerate("xyz"[:num_dim]):
        v.append(("coord" + cn, ["num_nodes"], NC_DOUBLE, [], [p[c] for p in nodes]))
    v.append(("connect1", ["num_el_in_blk1", "num_nod_per_el1"], NC_INT, [("elem_type", NC_CHAR, topo)], conn))
    if idmap:
        v.append(("elem_num_map", ["num_elem"], NC_INT, [], [100 + i for i in range(ne)]))
    v = [x for x in v if x[0] not in drop]
    if big_dim:
        dl = dict(dims)
        cnt = 1
        for d in big_dim[1]:
            cnt *= dl[d]
        v = [(x[0], big_dim[1], x[2], x[3], [1] * cnt) if x[0] == big_dim[0] else x for x in v]
    if coords_last:  # a layout netCDF allows: then a cut loses coordinates, which read as zeros
        v = [x for x in v if not x[0].startswith("coord")] + [x for x in v if x[0].startswith("coord")]
    return cdf(dims, g, v)


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "tests", "data", "bad")
    B = "element block 1 (id 10)"
    ok = exodus()
    files = [
        ("exo-ok.e", ok, None),
        ("exo-truncated.e", ok[:len(ok) - 100],
         "exo-truncated.e: truncated or inconsistent: its netCDF header places data up to byte %d, the file has %d bytes"
         % (len(ok), len(ok) - 100)),
        ("exo-truncated-coords.e", exodus(coords_last=True)[:-40],
         "exo-truncated-coords.e: truncated or inconsistent: its netCDF header places data up to byte %d, the file has %d bytes"
         % (len(ok), len(ok) - 40)),
        ("exo-truncated-header.e", ok[:300], "exo-truncated-header.e: this looks like a netCDF file, but its header is malformed (a length or count beyond the end of the file)"),
        ("exo-num-elem.e", exodus(num_elem=3, idmap=False), "exo-num-elem.e: the element blocks hold 2 elements, num_elem says 3"),
        ("exo-block-count.e", exodus(nelb=2, num_elem=1, conn=list(range(1, 17)), idmap=False),
         "exo-block-count.e: %s: 2 elements, but the file has 1 in all and 0 before this block" % B),
        ("exo-unknown-topology.e", exodus(topo="FOO8"), "exo-unknown-topology.e: %s: unknown element topology 'FOO8'" % B),
        ("exo-binary-topology.e", exodus(topo="\x01\x02HEX"), "exo-binary-topology.e: %s: unknown element topology '??HEX'" % B),
        ("exo-npe-digits.e", exodus(topo="HEX27", npe=8), "exo-npe-digits.e: %s: topology 'HEX27' with 8 nodes per element" % B),
        ("exo-npe-none.e", exodus(topo="TETRA", npe=7),
         "exo-npe-none.e: %s: 7 nodes per element, but no Exodus TETRA element has that many" % B),
        # not finite coordinates are coordinates, as in every format: the elements
        # on them are undecided (nonfinite), not a file error
        ("ok-exo-nan.e", exodus(nodes=NODES[:5] + [(math.nan, 0.0, 0.0)] + NODES[6:]), None),
        ("ok-exo-inf.e", exodus(nodes=NODES[:2] + [(0.0, 0.0, math.inf)] + NODES[3:]), None),
        ("exo-node-zero.e", exodus(conn=[0] + list(range(2, 17))),
         "exo-node-zero.e: %s: element 1: node 0 out of range 1..12" % B),
        ("exo-node-big.e", exodus(conn=list(range(1, 16)) + [13]),
         "exo-node-big.e: %s: element 2: node 13 out of range 1..12" % B),
        ("exo-num-dim.e", exodus(num_dim=1), "exo-num-dim.e: num_dim is 1: hovalid certifies 2D and 3D meshes"),
        ("exo-not-exodus.e", cdf([("x", 3)], [("title", NC_CHAR, "plain netCDF")], [("v", ["x"], NC_INT, [], [1, 2, 3])]),
         "exo-not-exodus.e: this looks like a netCDF file (Exodus II?), not a mesh hovalid reads"),
        ("exo-no-coords.e", exodus(drop=("coordx", "coordy", "coordz")),
         "exo-no-coords.e: cannot read the node coordinates"),
        ("exo-no-connect.e", exodus(drop=("connect1",)), "exo-no-connect.e: %s" % B),
    ]
    # a variable on other dimensions than the counts the library reports: it
    # read the whole variable into arrays sized by those counts (a heap
    # overflow inside libnetcdf; found by tools/fuzz/fuzz_exodus.c)
    W = "are expected (its dimensions are not the ones the counts come from)"
    files += [
        ("exo-connect-dims.e", exodus(big_dim=("connect1", ["num_el_in_blk1", "num_big"])),
         "exo-connect-dims.e: %s: the netCDF variable connect1 holds 80 values, but 16 %s" % (B, W)),
        ("exo-coord-dims.e", exodus(big_dim=("coordy", ["num_big"])),
         "exo-coord-dims.e: the node coordinates: the netCDF variable coordy holds 40 values, but 12 %s" % W),
        ("exo-map-dims.e", exodus(big_dim=("elem_num_map", ["num_big"])),
         "exo-map-dims.e: the element number map: the netCDF variable elem_num_map holds 40 values, but 2 %s" % W),
        ("exo-prop-dims.e", exodus(big_dim=("eb_prop1", ["num_big"])),
         "exo-prop-dims.e: the element block ids: the netCDF variable eb_prop1 holds 40 values, but 1 %s" % W),
    ]
    # counts no file of this size could hold, in a few hundred bytes: 2^31 - 1 nodes (their
    # coordinates placed beyond the end), 2^31 - 1 elements that no variable stores
    big = 2 ** 31 - 1
    # a first dimension name 1.8 GB long in a 1.4 kB file: libnetcdf allocates
    # what the header says before it reads (found by tools/fuzz/fuzz_exodus.c)
    files.append(("exo-name-length.e", ok[:16] + struct.pack(">I", 0x6E000000) + ok[20:],
                  "exo-name-length.e: this looks like a netCDF file, but its header is malformed (a length or count beyond the end of the file)"))
    # an attribute of 2^31 - 256 characters announced in a small file
    att = cdf([("x", 3)], [("title", NC_CHAR, "abc")], [("v", ["x"], NC_INT, [], [1, 2, 3])])
    k = att.index(b"title") + 8 + 4
    files.append(("exo-attr-length.e", att[:k] + struct.pack(">I", 0x7FFFFF00) + att[k + 4:],
                  "exo-attr-length.e: this looks like a netCDF file, but its header is malformed (a length or count beyond the end of the file)"))
    files.append(("exo-huge-nodes.e", exodus(num_nodes=big),
                  "exo-huge-nodes.e: truncated or inconsistent: its netCDF header places data up to byte"))
    files.append(("exo-huge-elems.e", exodus(num_elem=big, idmap=False),
                  "exo-huge-elems.e: 2147483647 elements in 1 blocks claimed, more than the file's"))
    # a global attribute the library reads into one variable, with more values:
    # ex_open wrote them all over its stack (found by tools/fuzz/fuzz_exodus.c:
    # int64_status of 101 ints, "stack smashing detected")
    G = [("api_version", NC_FLOAT, [6.02]), ("version", NC_FLOAT, [6.02]),
         ("floating_point_word_size", NC_INT, [8]), ("file_size", NC_INT, [1]),
         ("title", NC_CHAR, "hovalid hostile test (tools/make_bad_exodus.py)")]
    A = "holds %d values: Exodus defines one (the Exodus library would read them all into one variable)"
    files.append(("exo-int64-status.e", exodus(gatts=G + [("int64_status", NC_INT, list(range(101)))]),
                  "exo-int64-status.e: the global attribute 'int64_status' " + A % 101))
    files.append(("exo-version-array.e", exodus(gatts=[("api_version", NC_FLOAT, [6.02]), ("version", NC_FLOAT, [6.02] * 64)] + G[2:]),
                  "exo-version-array.e: the global attribute 'version' " + A % 64))
    files.append(("exo-word-size-array.e", exodus(gatts=G[:2] + [("floating_point_word_size", NC_INT, [8] * 40)] + G[3:]),
                  "exo-word-size-array.e: the global attribute 'floating_point_word_size' " + A % 40))
    with open(os.path.join(out, "exodus_errors.txt"), "w") as t:
        t.write("# tools/make_bad_exodus.py: FILE<TAB>text the message must contain (run when built with Exodus)\n")
        for fn, data, msg in files:
            with open(os.path.join(out, fn), "wb") as f:
                f.write(data)
            if msg:
                t.write("%s\t%s\n" % (fn, msg))


if __name__ == "__main__":
    main()
