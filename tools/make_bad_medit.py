#!/usr/bin/env python3
"""Write the hostile Medit files of tests/data/bad/ (medit-*) and their table
tests/data/bad/medit_errors.txt (FILE<TAB>text the message must contain).

Python standard library only.  Each file is a small good mesh (one P2
tetrahedron and a triangle; binary files in libMeshb's layout, see
tools/make_medit_testdata.py) with one thing wrong: truncated, counts beyond
the file or of 2^63, node indices 0 or beyond the vertices, NaN and infinite
coordinates, unknown versions, Dimension missing or not 2/3, bad Ordering
tables, binary next-keyword positions that go backwards, to themselves or
past the end, no End.
Usage: python3 tools/make_bad_medit.py
"""
import os
import struct

OUT = "tests/data/bad"
TABLE = []

XYZ = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1), (.5, 0, 0), (.5, .5, 0), (0, .5, 0), (0, 0, .5), (.5, 0, .5),
       (0, .5, .5)]
TET = [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]  # Medit P2 order: edges 01 12 20 03 13 23
ORD = [(2, 0, 0, 0), (0, 2, 0, 0), (0, 0, 2, 0), (0, 0, 0, 2), (1, 1, 0, 0), (0, 1, 1, 0), (1, 0, 1, 0),
       (1, 0, 0, 1), (0, 1, 0, 1), (0, 0, 1, 1)]


def ascii(ver=2, dim="Dimension 3\n", xyz=None, tet=None, count=None, ordering=None, tail="End\n", pre="", mid=""):
    xyz = xyz or ["%r %r %r 0" % p for p in XYZ]
    tet = tet or TET
    s = "MeshVersionFormatted %s\n%s%sVertices\n%d\n" % (ver, dim, pre, len(xyz)) + "\n".join(xyz) + "\n" + mid
    if ordering is not None:
        s += "TetrahedraP2Ordering\n%d\n" % len(ordering) + "\n".join(" ".join(str(v) for v in r) for r in ordering) + "\n"
    s += "TetrahedraP2\n%s\n%s 0\nTriangles\n1\n1 2 3 0\n" % (count or "1", " ".join(str(v) for v in tet))
    return s + tail


def bad(name, text, want, line=None):
    path = os.path.join(OUT, name)
    with open(path, "wb") as f:
        f.write(text.encode() if isinstance(text, str) else text)
    TABLE.append((name, ("%s:%d: " % (name, line) if line else "%s: " % name) + want))


def ok(name, text):
    """a file that must be read: its non-finite coordinates are values"""
    with open(os.path.join(OUT, name), "wb") as f:
        f.write(text.encode() if isinstance(text, str) else text)


def binary(ver=3, big=False, dim=3, first=3, xyz=None, tet=None, count=None, ordering=None, end=True, nexts=None):
    """keywords as libMeshb writes them; nexts: {keyword index: forced next position}"""
    e = ">" if big else "<"
    I = "q" if ver == 4 else "i"
    P = "q" if ver >= 3 else "i"
    R = "f" if ver == 1 else "d"
    buf = bytearray(struct.pack(e + "ii", 1, ver))
    kws = [(first, None, struct.pack(e + "i", dim))]
    pay = b"".join(struct.pack(e + "3" + R, *p) + struct.pack(e + I, 0) for p in (xyz or XYZ))
    kws.append((4, len(xyz or XYZ), pay))
    if ordering is not None:
        kws.append((133, len(ordering), b"".join(struct.pack(e + "4" + I, *r) for r in ordering)))
    kws.append((30, count if count is not None else 1, struct.pack(e + "11" + I, *((tet or TET) + [0]))))
    kws.append((6, 1, struct.pack(e + "4" + I, 1, 2, 3, 0)))
    for k, (code, cnt, pay) in enumerate(kws):
        start = len(buf)
        n = 4 + struct.calcsize(e + P) + (struct.calcsize(e + I) if cnt is not None else 0) + len(pay)
        nx = (nexts or {}).get(k, start + n)
        if k == len(kws) - 1 and not end and not nexts:
            nx = 0
        buf += struct.pack(e + "i", code) + struct.pack(e + P, nx)
        if cnt is not None:
            buf += struct.pack(e + I, cnt)
        buf += pay
    if end:
        buf += struct.pack(e + "i", 54) + struct.pack(e + P, 0)
    return bytes(buf)


def main():
    good = ascii()
    # ---- ASCII
    bad("medit-truncated.mesh", good[:good.index("0.5 0.5")], "unexpected end of file", None)
    TABLE[-1] = (TABLE[-1][0], "medit-truncated.mesh:4: Vertices: 10 lines claimed, but the 43 bytes left in the file cannot hold them")
    bad("medit-truncated-end.mesh", good[:good.index("End")], "unexpected end of file: no End keyword (a truncated file?)", 21)
    bad("medit-no-end.mesh", ascii(tail=""), "unexpected end of file: no End keyword (a truncated file?)", 21)
    bad("medit-vertices-huge.mesh", ascii().replace("Vertices\n10\n", "Vertices\n1000000000000\n"),
        "Vertices: 1000000000000 lines claimed, but the", 4)
    bad("medit-count-2e63.mesh", ascii(count="9223372036854775808"), "a count 9223372036854775808 is out of range", 16)
    bad("medit-count-neg.mesh", ascii(count="-1"), "a count -1 is out of range", 16)
    bad("medit-count-short.mesh", ascii().replace("Vertices\n10\n", "Vertices\n9\n"),
        "expected a keyword after Vertices, found '0' (more lines than its count, or more numbers per line than its 4?)", 14)
    bad("medit-count-long.mesh", ascii(count="2"), "TetrahedraP2 2: expected a vertex index, found 'Triangles'", 18)
    bad("medit-node-zero.mesh", ascii(tet=[0] + TET[1:]), "TetrahedraP2 1: vertex index 0 is out of range (1..10)", 17)
    bad("medit-node-big.mesh", ascii(tet=TET[:9] + [11]), "TetrahedraP2 1: vertex index 11 is out of range (1..10)", 17)
    bad("medit-node-2e63.mesh", ascii(tet=TET[:9] + [2 ** 63]),
        "TetrahedraP2 1: expected a vertex index, found '9223372036854775808'", 17)
    x = ["%r %r %r 0" % p for p in XYZ]
    # nan is a value (ok-medit-nan.mesh: its elements undecided); 1e999 is beyond a double
    ok("ok-medit-nan.mesh", ascii(xyz=x[:3] + ["0 nan 1 0"] + x[4:]))
    bad("medit-inf.mesh", ascii(xyz=x[:3] + ["0 1e999 1 0"] + x[4:]), "vertex 4: coordinate '1e999' is beyond the range of a double", 8)
    bad("medit-version-5.mesh", ascii(ver=5), "unknown Medit version 5 (hovalid reads 1 to 4)", 1)
    bad("medit-version-word.mesh", ascii(ver="two"), "expected the version (an integer), found 'two'", 1)
    bad("medit-no-dimension.mesh", ascii(dim=""), "Vertices before Dimension", 2)
    bad("medit-dimension-4.mesh", ascii(dim="Dimension\n4\n"), "Dimension must be 2 or 3, found 4", 3)
    bad("medit-dimension-twice.mesh", ascii(dim="Dimension 3\nDimension 3\n"), "a second Dimension keyword", 3)
    bad("medit-vertices-twice.mesh", ascii(mid="Vertices\n1\n0 0 0 0\n"), "a second Vertices keyword", 15)
    bad("medit-elements-first.mesh", ascii(pre="Triangles\n1\n1 2 3 0\n"),
        "Triangles before Vertices (hovalid reads files that give the vertices first)", 3)
    bad("medit-skip-short.mesh", ascii(pre="Corners\n3\n1 2\n"), "Corners: expected a number, found 'Vertices' (fewer lines than its count)", 6)
    bad("medit-ordering-repeat.mesh", ascii(ordering=ORD[:9] + [ORD[0]]),
        "TetrahedraP2Ordering: row 10 repeats the Bezier index of row 1", 16)
    bad("medit-ordering-index.mesh", ascii(ordering=ORD[:9] + [(1, 1, 1, 1)]),
        "TetrahedraP2Ordering: row 10 (1 1 ...) is not the Bezier index of a node of TetrahedraP2", 16)
    bad("medit-ordering-rows.mesh", ascii(ordering=ORD[:4]), "TetrahedraP2Ordering: 4 rows, but TetrahedraP2 has 10 nodes", 16)
    bad("medit-ordering-big.mesh", ascii(ordering=ORD[:9] + [(99999, 0, 0, 0)]), "a Bezier index 99999 is out of range (-1000..1000)", 26)
    # ---- binary
    bad("medit-b-version-9.meshb", binary(ver=9), "unknown Medit version 9 (hovalid reads 1 to 4)")
    bad("medit-b-version-0-be.meshb", binary(ver=0, big=True), "unknown Medit version 0 (hovalid reads 1 to 4)")
    g = binary()
    bad("medit-b-truncated.meshb", g[:len(g) - 30], "truncated")
    TABLE[-1] = (TABLE[-1][0], "medit-b-truncated.meshb: keyword at byte 380: next keyword at byte 412 is past the end of the file (394 bytes)")
    bad("medit-b-cut-header.meshb", g[:10], "keyword at byte 8: truncated (the file ends inside its header)")
    bad("medit-b-backwards.meshb", binary(nexts={2: 8}), "keyword at byte 320: next keyword at byte 8 goes backwards (positions must increase)")
    bad("medit-b-self.meshb", binary(nexts={1: 24}), "keyword at byte 24: next keyword at byte 24 goes backwards")
    bad("medit-b-past-end.meshb", binary(nexts={1: 1 << 40}), "keyword at byte 24: next keyword at byte 1099511627776 is past the end of the file (424 bytes)")
    bad("medit-b-negative-pos.meshb", binary(nexts={1: -8}), "keyword at byte 24: next keyword at byte -8 goes backwards")
    bad("medit-b-no-end.meshb", binary(end=False), "Triangles at byte")
    TABLE[-1] = (TABLE[-1][0], "medit-b-no-end.meshb: Triangles at byte 380: the last keyword, but not End (a truncated file?)")
    bad("medit-b-count-2e63.meshb", binary(ver=4, count=2 ** 63 - 1),
        "TetrahedraP2 at byte")
    TABLE[-1] = (TABLE[-1][0], "medit-b-count-2e63.meshb: TetrahedraP2 at byte 364: 9223372036854775807 lines claimed, but the 88 bytes of the keyword cannot hold them")
    bad("medit-b-count-neg.meshb", binary(ver=2, count=-1), "TetrahedraP2 at byte 312: negative count -1")
    bad("medit-b-count-big-v1.meshb", binary(ver=1, count=100), "TetrahedraP2 at byte")
    TABLE[-1] = (TABLE[-1][0], "medit-b-count-big-v1.meshb: TetrahedraP2 at byte 192: 100 lines claimed, but the 44 bytes of the keyword cannot hold them")
    bad("medit-b-node-zero.meshb", binary(tet=[0] + TET[1:]), "TetrahedraP2 at byte 320: element 1: vertex index 0 is out of range (1..10)")
    bad("medit-b-node-big-v4-be.meshb", binary(ver=4, big=True, tet=TET[:9] + [2 ** 62]),
        "TetrahedraP2 at byte 364: element 1: vertex index 4611686018427387904 is out of range (1..10)")
    ok("ok-medit-b-nan.meshb", binary(xyz=XYZ[:3] + [(0, float("nan"), 1)] + XYZ[4:]))
    ok("ok-medit-b-inf-v1.meshb", binary(ver=1, xyz=XYZ[:3] + [(0, float("inf"), 1)] + XYZ[4:]))
    bad("medit-b-first-vertices.meshb", binary(first=4), "the first keyword is Vertices (code 4), not Dimension")
    bad("medit-b-dimension-1.meshb", binary(dim=1), "Dimension must be 2 or 3, found 1")
    bad("medit-b-ordering-repeat.meshb", binary(ordering=ORD[:9] + [ORD[1]]),
        "TetrahedraP2Ordering: row 10 repeats the Bezier index of row 2")
    bad("medit-b-ordering-rows.meshb", binary(ordering=ORD[:3]), "TetrahedraP2Ordering at byte 320: 3 rows, but TetrahedraP2 has 10 nodes")
    with open(os.path.join(OUT, "medit_errors.txt"), "w") as f:
        f.write("# tests/data/bad Medit files (tools/make_bad_medit.py) and what their message must contain\n")
        for n, w in TABLE:
            f.write("%s\t%s\n" % (n, w))


if __name__ == "__main__":
    main()
