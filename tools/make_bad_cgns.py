#!/usr/bin/env python3
"""Hostile CGNS files for tests/data/bad/, made from ok-cgns.cgns (written by
tools/make_cgns_testdata.c with the CGNS library) by truncating it or by
overwriting one array's bytes in place: HDF5 stores a small contiguous
dataset's values as they are, and ok-cgns.cgns's arrays were chosen so that
each one's bytes occur once in the file; and from cube-hex27-adf.cgns by
overwriting a field of an ADF node header.  Writes the files and
cgns_errors.txt (FILE<TAB>text the message must contain).  Python stdlib only.

    python3 tools/make_bad_cgns.py tests/data/bad
"""
import os
import struct
import sys


def i32(*v):
    return struct.pack("<%di" % len(v), *v)


def main():
    d = sys.argv[1] if len(sys.argv) > 1 else "tests/data/bad"
    ok = open(os.path.join(d, "ok-cgns.cgns"), "rb").read()

    def patch(old, new):
        assert ok.count(old) == 1, ("pattern not found once", old.hex())
        return ok.replace(old, new)

    zone = i32(37, 3, 0)                    # Zone_t: vertices, cells, boundary vertices
    rng = i32(1001, 1002)                   # ElementRange of 'Tets'
    tets = i32(1, 2, 3, 4, 5, 6, 7, 8, 10, 9)  # the first TETRA_10 of 'Tets'
    mix = i32(10, 21, 22, 23, 37)           # MIXED: TETRA_4, its 4 nodes
    x37 = struct.pack("<d", 1.2345678901234567)
    out = {}
    errs = []

    def add(name, data, msg):
        out[name] = data
        errs.append((name, msg.replace("@", name)))

    add("cgns-truncated-half.cgns", ok[: len(ok) // 2], "@: not a readable CGNS file (truncated or damaged?)")
    add("cgns-truncated-tail.cgns", ok[: len(ok) - 100], "@: not a readable CGNS file (truncated or damaged?)")
    add("cgns-vertices-short.cgns", patch(zone, i32(36, 3, 0)),
        "@: not a readable CGNS file (truncated or damaged?): the CGNS library says: Invalid coordinates array dimension")
    add("cgns-vertices-huge.cgns", patch(zone, i32(0x7FFFFFFF, 3, 0)),
        "@: not a readable CGNS file (truncated or damaged?): the CGNS library says: Invalid coordinates array dimension")
    add("cgns-node-out.cgns", patch(tets, i32(1, 2, 3, 4, 5, 6, 7, 8, 10, 38)),
        "@: zone 'Tiny', section 'Tets': element 1001: node 10 is 38, outside the zone's vertices 1..37")
    add("cgns-node-zero.cgns", patch(tets, i32(0, 2, 3, 4, 5, 6, 7, 8, 10, 9)),
        "@: zone 'Tiny', section 'Tets': element 1001: node 1 is 0, outside the zone's vertices 1..37")
    add("cgns-node-negative.cgns", patch(tets, i32(1, 2, 3, -5, 5, 6, 7, 8, 10, 9)),
        "@: zone 'Tiny', section 'Tets': element 1001: node 4 is -5, outside")
    add("cgns-range-long.cgns", patch(rng, i32(1001, 1004)),
        "@: zone 'Tiny', section 'Tets': 4 TETRA_10 elements need 40 node indices, the section has 20")
    add("cgns-range-huge.cgns", patch(rng, i32(1001, 0x7FFFFFF0)),
        "@: zone 'Tiny', section 'Tets': 2147482632 elements with 20 connectivity entries claimed, which the file's")
    add("cgns-range-backwards.cgns", patch(rng, i32(1002, 1001)),
        "@: zone 'Tiny', section 'Tets': element range 1002..1001 is empty")
    add("cgns-mixed-type-unknown.cgns", patch(mix, i32(99, 21, 22, 23, 37)),
        "@: zone 'Tiny', section 'Mix': element 1003: type 99 is not a CGNS element type a MIXED section may hold")
    add("cgns-mixed-type-mixed.cgns", patch(mix, i32(20, 21, 22, 23, 37)),
        "@: zone 'Tiny', section 'Mix': element 1003: type 20 is not a CGNS element type a MIXED section may hold")
    add("cgns-mixed-npe.cgns", patch(mix, i32(11, 21, 22, 23, 37)),
        "@: zone 'Tiny', section 'Mix': element 1003: TETRA_10 has 10 nodes, the section gives 4")
    add("cgns-mixed-node-out.cgns", patch(mix, i32(10, 21, 22, 23, 99)),
        "@: zone 'Tiny', section 'Mix': element 1003: node 4 is 99, outside the zone's vertices 1..37")
    # ADF (cube-hex27-adf.cgns): node headers are ASCII ("NoDe", name, label,
    # child count in 8 hex digits at +68, table size at +76, data type at +96,
    # dimension count at +128, 12 dimensions of 8 hex digits from +130)
    adf = open(os.path.join(d, "..", "cgns", "cube-hex27-adf.cgns"), "rb").read()

    def adf_patch(node, off, new):  # the first header of that name; its byte offset goes into the message
        i = adf.find(b"NoDe" + node.ljust(32))
        assert i >= 0 and adf[i + 242:i + 246] == b"TaiL", node
        return adf[:i + off] + new + adf[i + off + len(new):], i
    # the CGNS library allocated 8 bytes per claimed child (8 GB) and exit(1)ed without a word when it could not
    kids = "@: the ADF node 'GridCoordinates' (byte %d) claims %d children, a file of %d bytes holds at most %d"
    f, i = adf_patch(b"GridCoordinates", 68, b"40000002")
    add("cgns-adf-children.cgns", f, kids % (i, 0x40000002, len(adf), len(adf) // 44))
    f, i = adf_patch(b"GridCoordinates", 76, b"FFFFFFF0")
    add("cgns-adf-table.cgns", f, kids % (i, 0xFFFFFFF0, len(adf), len(adf) // 44))
    f, i = adf_patch(b"ElementRange", 130, b"7FFFFFFF")
    add("cgns-adf-data.cgns", f, "@: the ADF node 'ElementRange' (byte %d) claims more data than a file of %d bytes holds"
        % (i, len(adf)))
    # written by tools/make_cgns_testdata.c (the CGNS and HDF5 libraries)
    link = "the CGNS node /Base/Zone/GridCoordinates is a link to another file (cgns-link-target.cgns, node " \
           "/Base/Zone/GridCoordinates): hovalid does not follow links into other files"
    errs.append(("cgns-link-hdf5.cgns", "cgns-link-hdf5.cgns: " + link))
    errs.append(("cgns-link-adf.cgns", "cgns-link-adf.cgns: " + link))
    errs.append(("cgns-hdf5-huge.cgns", "cgns-hdf5-huge.cgns: the HDF5 dataset /Base/Tiny/Tets/ElementRange/ data claims "
                 "2147483648 values of 4 bytes, more than the file's"))
    errs.append(("cgns-hdf5-cycle.cgns", "cgns-hdf5-cycle.cgns: the HDF5 object /Base/Tiny/Loop has 2 hard links"))
    # not an error: a NaN coordinate is data (as in the .msh and VTK readers)
    # and makes its element (the MIXED tet) undecided, non-finite input
    out["ok-cgns-nan.cgns"] = patch(x37, struct.pack("<d", float("nan")))
    for name, data in out.items():
        with open(os.path.join(d, name), "wb") as f:
            f.write(data)
    with open(os.path.join(d, "cgns_errors.txt"), "w") as f:
        for name, msg in errs:
            f.write("%s\t%s\n" % (name, msg))


if __name__ == "__main__":
    main()
