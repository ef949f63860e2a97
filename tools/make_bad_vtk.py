#!/usr/bin/env python3
"""Make the hostile and broken VTK files of tests/data/bad and their table.

Each file is a small variation of a one-tetrahedron .vtu or legacy .vtk file
(or of a committed test file of tests/data/vtk) with one defect; the table
tests/data/bad/vtk_errors.txt gives the message each must end with
("FILE<TAB>FILE:LINE: text"), the line found from the defect's position.
It also writes a few files that must be read (ok-vtk-*.vtu, checked by
tests/test_io_vtk.c): ascii arrays under a compressor attribute, UInt64
binary headers, NaN coordinates, Lagrange counts hovalid does not certify.
Python standard library only.  Usage: python3 tools/make_bad_vtk.py
"""
import base64
import os
import re
import struct
import zlib

OUT = "tests/data/bad"
SRC = "tests/data/vtk"

XML = """<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="0.1" byte_order="LittleEndian" header_type="UInt32">
  <UnstructuredGrid>
    <Piece NumberOfPoints="4" NumberOfCells="1">
      <Points>
        <DataArray type="Float64" Name="Points" NumberOfComponents="3" format="ascii">
          0 0 0 1 0 0 0 1 0 0 0 1
        </DataArray>
      </Points>
      <Cells>
        <DataArray type="Int64" Name="connectivity" format="ascii">
          0 1 2 3
        </DataArray>
        <DataArray type="Int64" Name="offsets" format="ascii">
          4
        </DataArray>
        <DataArray type="UInt8" Name="types" format="ascii">
          10
        </DataArray>
      </Cells>
    </Piece>
  </UnstructuredGrid>
</VTKFile>
"""

LEGACY = """# vtk DataFile Version 3.0
one tetrahedron
ASCII
DATASET UNSTRUCTURED_GRID
POINTS 4 double
0 0 0
1 0 0
0 1 0
0 0 1
CELLS 1 5
4 0 1 2 3
CELL_TYPES 1
10
"""

POINTS = [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1]


def b64(data, hdr="<I", size=None):
    """VTK's inline binary: base64 of the byte count, then the bytes"""
    return base64.b64encode(struct.pack(hdr, len(data) if size is None else size) + data).decode()


def sub(text, old, new, count=1):
    assert old in text, old
    return text.replace(old, new, count)


def array_line(text, name):
    return text.index('Name="%s"' % name)


cases = []  # (file, text, position of the defect, message)


def case(name, text, at, msg):
    """at: an index into text, or a string whose first occurrence is the defect"""
    if isinstance(at, (str, bytes)):
        assert at in text, (name, at)
        at = text.index(at)
    cases.append((name, text, at, msg))


def xml_cases():
    x = XML
    # numbers in attributes: whole, fully parsed, in range
    case("vtk-npoints-1e15.vtu", sub(x, 'NumberOfPoints="4"', 'NumberOfPoints="1e15"'), "<Piece",
         'NumberOfPoints="1e15" is not a whole number')
    case("vtk-npoints-huge.vtu", sub(x, 'NumberOfPoints="4"', 'NumberOfPoints="18446744073709551615"'), "<Piece",
         'NumberOfPoints="18446744073709551615" is too large')
    case("vtk-npoints-neg.vtu", sub(x, 'NumberOfPoints="4"', 'NumberOfPoints="-4"'), "<Piece",
         'NumberOfPoints="-4" is not a whole number')
    case("vtk-npoints-missing.vtu", sub(x, 'NumberOfPoints="4" ', ''), "<Piece", "Piece without NumberOfPoints")
    # claimed counts beyond the data: an error naming the array, no allocation
    case("vtk-ncells-huge.vtu", sub(x, 'NumberOfCells="1"', 'NumberOfCells="1000000000"'), '<DataArray type="Int64" Name="offsets"',
         "offsets DataArray holds 1 values, 1000000000 expected")
    t = sub(x, "\n          4\n", "\n          2000000000\n")
    case("vtk-offsets-huge.vtu", t, '<DataArray type="Int64" Name="connectivity"',
         "connectivity DataArray holds 4 values, 2000000000 expected")
    t = sub(sub(sub(sub(x, 'NumberOfCells="1"', 'NumberOfCells="2"'), "0 1 2 3\n", "0 1 2 3 0 1 2 3\n"),
                "\n          4\n", "\n          4 3\n"), "\n          10\n", "\n          10 10\n")
    case("vtk-offsets-decrease.vtu", t, "4 3", "cell 2: offset 3 is below the one before (4)")
    case("vtk-offsets-negative.vtu", sub(x, "\n          4\n", "\n          -4\n"), "-4", "cell 1: offset -4 is below zero (0)")
    case("vtk-conn-neg.vtu", sub(x, "0 1 2 3\n", "0 1 -2 3\n"), "0 1 -2", "cell 1 refers to point -2, the file has 4 points")
    case("vtk-conn-range.vtu", sub(x, "0 1 2 3\n", "0 1 2 4\n"), "0 1 2 4", "cell 1 refers to point 4, the file has 4 points")
    case("vtk-conn-float.vtu", sub(sub(x, '"Int64" Name="connectivity"', '"Float64" Name="connectivity"'), "0 1 2 3\n", "0 1 2 3.5\n"),
         "0 1 2 3.5", "connectivity: '3.5' is not an integer within 64 bits")
    case("vtk-conn-int-token.vtu", sub(x, "0 1 2 3\n", "0 1 2 3.0\n"), "0 1 2 3.0",
         "connectivity: '3.0' is not an integer within 64 bits")
    # cell types outside VTK's unsigned char, malformed cells
    t = sub(x, '"UInt8" Name="types"', '"Int64" Name="types"')
    case("vtk-type-2e31.vtu", sub(t, "\n          10\n", "\n          2147483648\n"), "2147483648",
         "cell 1: cell type 2147483648 is outside VTK's 0..255")
    case("vtk-type-neg.vtu", sub(t, "\n          10\n", "\n          -4\n"), "-4\n", "cell 1: cell type -4 is outside VTK's 0..255")
    t = sub(sub(x, "0 1 2 3\n", "0 1 2 3 0\n"), "\n          4\n", "\n          5\n")
    case("vtk-tet5.vtu", t, "          5\n", "cell 1: VTK_TETRA needs 4 points, has 5")
    t = sub(sub(sub(x, "0 1 2 3\n", "0 1 2 3 0 1 2 3 0 1 2\n"), "\n          4\n", "\n          11\n"), "\n          10\n", "\n          71\n")
    case("vtk-lagrange-tet11.vtu", t, "          11\n", "cell 1: VTK_LAGRANGE_TETRAHEDRON has 11 points, the count of no order")
    t = sub(sub(sub(x, "0 1 2 3\n", "0 1 2 3 0 1 2 3 0 1 2 3\n"), "\n          4\n", "\n          12\n"), "\n          10\n", "\n          70\n")
    case("vtk-lagrange-quad12.vtu", t, "          12\n", "cell 1: VTK_LAGRANGE_QUADRILATERAL has 12 points, the count of no order")
    hod = ('      <CellData HigherOrderDegrees="HOD">\n        <DataArray type="Int32" Name="HOD" NumberOfComponents="3" format="ascii">\n'
           '          %s\n        </DataArray>\n      </CellData>\n      <Points>')
    q9 = sub(sub(sub(x, "0 1 2 3\n", "0 1 2 3 0 1 2 3 0\n"), "\n          4\n", "\n          9\n"), "\n          10\n", "\n          70\n")
    case("vtk-hod-mismatch.vtu", sub(q9, "      <Points>", hod % "2 3 1"), "          9\n",
         "cell 1: VTK_LAGRANGE_QUADRILATERAL of degrees 2 3 1 needs 12 points, has 9")
    case("vtk-hod-negative.vtu", sub(q9, "      <Points>", hod % "-1 2 1"), "-1 2 1",
         "cell 1: VTK_LAGRANGE_QUADRILATERAL with HigherOrderDegrees -1 2 1")
    case("vtk-hod-count.vtu", sub(q9, "      <Points>", hod % "2 2"), '<DataArray type="Int32" Name="HOD"',
         "HigherOrderDegrees DataArray holds 2 values, 3 expected")
    case("vtk-hod-missing.vtu", sub(q9, "      <Points>", '      <CellData HigherOrderDegrees="HOD">\n      </CellData>\n      <Points>'),
         "<CellData", "no cell DataArray named 'HOD' (HigherOrderDegrees)")
    # numbers in ascii arrays
    case("vtk-coord-overflow.vtu", sub(x, "0 0 0 1 0 0", "0 0 0 1e400 0 0"), "1e400",
         "Points: '1e400' is beyond the range of a double")
    case("vtk-coord-word.vtu", sub(x, "0 0 0 1 0 0", "0 0 0 one 0 0"), " one ", "not a number: 'one'")
    case("vtk-extra-values.vtu", sub(x, "0 0 0 1 0 0", "0 0 0 0 1 0 0"), '<DataArray type="Float64" Name="Points"',
         "Points DataArray holds 13 values, 12 expected")
    case("vtk-components.vtu", sub(x, 'NumberOfComponents="3"', 'NumberOfComponents="2"'), '<DataArray type="Float64" Name="Points"',
         'points with NumberOfComponents="2" (3 expected)')
    case("vtk-no-type.vtu", sub(x, 'type="Float64" ', 'type="Float128" '), '<DataArray type="Float128"',
         "Points DataArray without a known type")
    # base64 and binary headers
    pts = struct.pack("<12d", *POINTS)
    bx = sub(x, 'format="ascii">\n          0 0 0 1 0 0 0 1 0 0 0 1', 'format="binary">\n          %s')
    good = b64(pts)
    case("vtk-b64-badchar.vtu", bx % (good[:10] + "!" + good[10:]), "!", "byte 0x21 is not base64")
    case("vtk-b64-padding.vtu", bx % (good[:8] + "AA=A" + good[8:]), "AA=A", "base64 data after the padding '=' of its group")
    case("vtk-b64-pad-start.vtu", bx % (good[:8] + "A===" + good[8:]), "A===", "base64 padding '=' at the start of a group of 4")
    case("vtk-b64-partial.vtu", bx % (good + "QUJ"), "QUJ", "base64 data ends inside a group of 4 characters")
    case("vtk-b64-header-long.vtu", bx % b64(pts, size=1000), '<DataArray type="Float64" Name="Points"',
         "binary Points DataArray: its header announces 1000 bytes, 96 follow")
    case("vtk-b64-header-huge.vtu", sub(bx, 'header_type="UInt32"', 'header_type="UInt64"') % b64(pts, hdr="<Q", size=2**64 - 1),
         '<DataArray type="Float64" Name="Points"', "binary Points DataArray: its header announces 18446744073709551615 bytes, 96 follow")
    case("vtk-b64-header-short.vtu", bx % b64(pts, size=8), '<DataArray type="Float64" Name="Points"',
         "binary Points DataArray holds 1 values, 12 expected")
    case("vtk-b64-no-header.vtu", bx % base64.b64encode(b"\1\2").decode(), '<DataArray type="Float64" Name="Points"',
         "binary Points DataArray without its 4-byte header")
    t = sub(sub(x, 'header_type="UInt32"', 'header_type="UInt64"'), '"Int64" Name="connectivity" format="ascii">\n          0 1 2 3',
            '"UInt64" Name="connectivity" format="binary">\n          ' + b64(struct.pack("<4Q", 0, 1, 2, 2**63), hdr="<Q"))
    case("vtk-uint64-conn.vtu", t, 'Name="connectivity"', "connectivity: value 4 is not an integer within 64 bits")
    case("vtk-header-type.vtu", sub(x, 'header_type="UInt32"', 'header_type="UInt16"'), "<VTKFile",
         "header_type 'UInt16' is not supported (UInt32 or UInt64)")
    case("vtk-appended-format.vtu", sub(x, 'format="ascii">\n          0 0 0 1 0 0 0 1 0 0 0 1', 'format="appended" offset="0">'),
         '<DataArray type="Float64" Name="Points"', "appended Points DataArray, and the file has no <AppendedData>")
    case("vtk-format-other.vtu", sub(x, 'format="ascii">\n          0 0 0 1 0 0 0 1 0 0 0 1', 'format="hex">'),
         '<DataArray type="Float64" Name="Points"', "DataArray format 'hex' is not supported (ascii, binary and appended are)")
    # XML structure
    case("vtk-only-vtkfile.vtu", "<VTKFile", 0, "tag <VTKFile is not closed")
    case("vtk-unclosed-tag.vtu", sub(x, "<Points>", "<Points"), "<DataArray type=\"Float64\"", "unexpected '<' in a tag")
    case("vtk-unquoted.vtu", sub(x, 'NumberOfPoints="4"', "NumberOfPoints=4"), "<Piece",
         "the value of attribute NumberOfPoints is not in quotes")
    case("vtk-no-value.vtu", sub(x, 'NumberOfPoints="4"', "NumberOfPoints"), "<Piece", "attribute NumberOfPoints without a value")
    case("vtk-unclosed-quote.vtu", sub(x, 'NumberOfCells="1"', 'NumberOfCells="1'), "<Piece",
         "the quoted value of attribute NumberOfCells is not closed")
    case("vtk-mismatched-end.vtu", sub(x, "    </Piece>\n", ""), "</UnstructuredGrid>",
         "end tag </UnstructuredGrid> where <Piece> of line 4 ends")
    case("vtk-no-end.vtu", x[:x.index("  </UnstructuredGrid>")], "<UnstructuredGrid>",
         "<UnstructuredGrid> is not closed (the file ends first)")
    case("vtk-stray-end.vtu", x + "</VTKFile>\n", len(x), "end tag </VTKFile> closes no element")
    case("vtk-comment-open.vtu", sub(x, "      <Cells>", "      <!-- never closed\n      <Cells>"), "<!--", "comment not closed")
    deep = "<FieldData>" + "<a>" * 70 + "</a>" * 70 + "</FieldData>\n      <Points>"
    case("vtk-nested-deep.vtu", sub(x, "      <Points>", deep), "<a>" * 64 + "<a>", "elements nested deeper than 64")
    case("vtk-root.vtu", sub(x, "<VTKFile", "<Other/><VTKFile"), "<Other", "the root element is <Other>, not <VTKFile>")
    i = x.index("      <Cells>")
    case("vtk-repeated-points.vtu", x[:i] + x[x.index("      <Points>"):i] + x[i:], x.index("      <Cells>") + 1,
         "a second <Points> in the piece")
    j = x.index('        <DataArray type="Int64" Name="offsets"')
    k = x.index('        <DataArray type="Int64" Name="connectivity"')
    case("vtk-two-conn.vtu", x[:j] + x[k:j] + x[j:], j + 1, "a second connectivity DataArray")
    p0, p1 = x.index("    <Piece"), x.index("  </UnstructuredGrid>")
    case("vtk-two-pieces.vtu", x[:p1] + x[p0:p1] + x[p1:], p1 + 1, "several pieces are not supported")
    case("vtk-no-cells.vtu", x[:x.index("      <Cells>")] + x[x.index("    </Piece>"):], "<Piece", "no <Cells>")
    # a compressor in the header over uncompressed binary arrays: their
    # headers read as compression headers do not fit
    src = open(os.path.join(SRC, "lagrange-tet-p2-bin.vtu")).read()
    case("vtk-zlib-uncompressed.vtu", sub(src, 'type="UnstructuredGrid"', 'type="UnstructuredGrid" compressor="vtkZLibDataCompressor"'),
         '<DataArray type="Float64" Name="Points"', "compressed Points DataArray: its header of 1920 blocks is cut short (1924 bytes follow)")
    for comp in ("vtkLZ4DataCompressor", "vtkLZMADataCompressor"):
        case("vtk-compressor-%s.vtu" % comp[3:7].lower(), sub(src, 'type="UnstructuredGrid"', 'type="UnstructuredGrid" compressor="%s"' % comp),
             "<VTKFile", "compressor %s is not supported (vtkZLibDataCompressor is)" % comp)


def zblocks(data, hdr="<I", block=32768, nblocks=None, usizes=None, csizes=None, streams=None):
    """VTK's compressed array: nblocks, block size, last block size, the
    compressed sizes (each field replaceable by a lie), then the blocks"""
    parts = [data[i:i + block] for i in range(0, len(data), block)] or []
    if streams is None:
        streams = [zlib.compress(q) for q in parts]
    nb = len(streams) if nblocks is None else nblocks
    last = len(parts[-1]) if parts and len(parts[-1]) != block else 0
    bs, ls = (block, last) if usizes is None else usizes
    cs = [len(q) for q in streams] if csizes is None else csizes
    w = hdr[1]
    return struct.pack("<%d%s" % (3 + len(cs), w), nb, bs, ls, *cs), b"".join(streams)


ZXML = XML.replace('header_type="UInt32"', 'header_type="UInt32" compressor="vtkZLibDataCompressor"')
ARRAYS = [("Points", "Float64", struct.pack("<12d", *POINTS)), ("connectivity", "Int64", struct.pack("<4q", 0, 1, 2, 3)),
          ("offsets", "Int64", struct.pack("<q", 4)), ("types", "UInt8", b"\x0a")]
ASCII = {"Points": "0 0 0 1 0 0 0 1 0 0 0 1", "connectivity": "0 1 2 3", "offsets": "4", "types": "10"}


def zinline(lie=None, **kw):
    """the one-tetrahedron file, every array zlib-compressed inline; lie: the
    array that gets the keywords of zblocks"""
    t = ZXML
    for name, typ, data in ARRAYS:
        h, z = zblocks(data, **(kw if name == lie else {}))
        enc = base64.b64encode(h).decode() + base64.b64encode(z).decode()
        t = sub(t, 'Name="%s"%s format="ascii">\n          %s' % (name, ' NumberOfComponents="3"' if name == "Points" else "", ASCII[name]),
                'Name="%s"%s format="binary">\n          %s' % (name, ' NumberOfComponents="3"' if name == "Points" else "", enc))
    return t


def appended(encoding="raw", compressed=False, hdr="<I", order=None, offsets=None, cut=0, mangle=None):
    """the one-tetrahedron file with appended arrays (in the given order of
    ARRAYS' indices in the data; offsets: lies by name); bytes"""
    t = XML if not compressed else ZXML
    if hdr == "<Q":
        t = sub(t, 'header_type="UInt32"', 'header_type="UInt64"')
    blobs = {}
    for name, typ, data in ARRAYS:
        if compressed:
            h, z = zblocks(data, hdr=hdr)
        else:
            h, z = struct.pack(hdr, len(data)), data
        if mangle and name in mangle:
            h, z = mangle[name](h, z)
        blobs[name] = (base64.b64encode(h) + base64.b64encode(z)) if encoding == "base64" else h + z
    body, offs = b"", {}
    for i in (order or range(len(ARRAYS))):
        name = ARRAYS[i][0]
        offs[name] = len(body)
        body += blobs[name]
    for name, typ, data in ARRAYS:
        off = (offsets or {}).get(name, offs[name])
        t = sub(t, 'Name="%s"%s format="ascii">\n          %s\n        </DataArray>' % (name, ' NumberOfComponents="3"' if name == "Points" else "", ASCII[name]),
                'Name="%s"%s format="appended" offset="%s"/>' % (name, ' NumberOfComponents="3"' if name == "Points" else "", off))
    head = t[:t.index("</VTKFile>")].encode()
    data = head + b'  <AppendedData encoding="%s">\n   _' % encoding.encode() + body + b"\n  </AppendedData>\n</VTKFile>\n"
    return data[:len(data) - cut] if cut else data


def zlib_cases():
    pts = '<DataArray type="Float64" Name="Points"'
    t = zinline()
    assert "compressor" in t
    case("vtk-zlib-corrupt.vtu", zinline("Points", streams=[b"\x00" + zlib.compress(ARRAYS[0][2])[1:]]), pts,
         "compressed Points DataArray: block 1 is not a complete zlib stream (incorrect header check)")
    z = zlib.compress(ARRAYS[0][2])
    case("vtk-zlib-corrupt-data.vtu", zinline("Points", streams=[z[:2] + bytes([z[2] ^ 0xff]) + z[3:]]), pts,
         "compressed Points DataArray: block 1 is not a complete zlib stream")
    case("vtk-zlib-cut-stream.vtu", zinline("Points", streams=[z[:-6]]), pts,
         "compressed Points DataArray: block 1 is not a complete zlib stream (it ends first)")
    # sizes in the header that lie
    case("vtk-zlib-declares-more.vtu", zinline("Points", usizes=(4000000000, 0)), pts,
         "compressed Points DataArray: its header declares 4000000000 bytes uncompressed, 12 values of 8 bytes expected")
    case("vtk-zlib-declares-less.vtu", zinline("Points", usizes=(32768, 48)), pts,
         "compressed Points DataArray: its header declares 48 bytes uncompressed, 12 values of 8 bytes expected")
    case("vtk-zlib-last-block.vtu", zinline("Points", usizes=(64, 96)), pts, "compressed Points DataArray: block size 64, last block 96")
    case("vtk-zlib-nblocks-huge.vtu", zinline("Points", nblocks=2 ** 32 - 1), pts,
         "compressed Points DataArray: its header of 4294967295 blocks is cut short (34 bytes follow)")
    case("vtk-zlib-csize-long.vtu", zinline("Points", csizes=[5000]), pts,
         "compressed Points DataArray: its blocks take 5000 bytes, %d follow" % len(z))
    case("vtk-zlib-inflates-more.vtu", zinline("Points", streams=[zlib.compress(ARRAYS[0][2] * 2)]), pts,
         "compressed Points DataArray: block 1 inflates to more than its declared 96 bytes")
    case("vtk-zlib-inflates-less.vtu", zinline("Points", streams=[zlib.compress(ARRAYS[0][2][:50])]), pts,
         "compressed Points DataArray: block 1 inflates to 50 bytes, 96 declared")
    h, z = zblocks(ARRAYS[0][2])
    case("vtk-zlib-no-header.vtu", sub(zinline(), base64.b64encode(h).decode() + base64.b64encode(z).decode(), "AQAAAAAAAAA="), pts,
         "compressed Points DataArray without its 12-byte header")
    # a decompression bomb: 10^8 points (2.4 GB of coordinates) declared, one
    # block claiming all of them from 100 compressed bytes; then the same
    # size in blocks whose compressed sizes really are there but which
    # zlib could not inflate that far
    big = sub(zinline("Points", usizes=(2400000000, 0), csizes=[100], streams=[zlib.compress(b"\0" * 1000)[:8] * 13]),
              'NumberOfPoints="4"', 'NumberOfPoints="100000000"')
    case("vtk-zlib-bomb.vtu", big, pts,
         "compressed Points DataArray: block 1 claims 2400000000 bytes from 100 compressed (zlib gives at most 1032:1)")
    # appended data
    app = appended()
    p0 = pts.encode()
    case("vtk-app-offset-past.vtu", appended(offsets={"Points": 100000}), p0,
         "appended Points DataArray: offset 100000 is past the end of the appended data (%d bytes)" % (len(app) - app.index(b"   _") - 4))
    case("vtk-app-offset-huge.vtu", appended(offsets={"types": "99999999999999999999999"}), b'Name="types"',
         "appended types DataArray: offset 99999999999999999999999 is past the end of the appended data")
    case("vtk-app-offset-word.vtu", appended(offsets={"types": "ten"}), b'Name="types"',
         'appended types DataArray: offset="ten" is not a whole number')
    case("vtk-app-no-offset.vtu", re.sub(b'(Name="offsets" format="appended") offset="[0-9]+"', b"\\1", app),
         b'Name="offsets"', "appended offsets DataArray without offset")
    case("vtk-app-encoding.vtu", app.replace(b'encoding="raw"', b'encoding="zip"'), b"<AppendedData",
         "AppendedData encoding 'zip' is not supported (raw or base64)")
    case("vtk-app-no-mark.vtu", app.replace(b"   _", b"    "), b"<AppendedData", "<AppendedData> without the '_' that starts its data")
    # the last array cut short by the end of the file (types last: its 1 byte)
    case("vtk-app-truncated.vtu", appended(order=[1, 2, 3, 0], cut=60), p0,
         "appended Points DataArray: its header announces 96 bytes, 66 follow")
    case("vtk-app-b64-truncated.vtu", appended("base64", order=[1, 2, 3, 0], cut=80), p0,
         "appended Points DataArray: its header announces 96 bytes, 57 follow")
    t = appended("base64")
    i = t.index(b"   _") + 6
    case("vtk-app-b64-badchar.vtu", t[:i] + b"!" + t[i + 1:], i, "byte 0x21 is not base64")
    case("vtk-app-header-huge.vtu", appended(hdr="<Q", mangle={"Points": lambda h, z: (struct.pack("<Q", 2 ** 64 - 1), z)}), p0,
         "appended Points DataArray: its header announces 18446744073709551615 bytes")
    case("vtk-app-zlib-truncated.vtu", appended(compressed=True, order=[1, 2, 3, 0], cut=35), p0,
         "compressed Points DataArray: its blocks take")
    case("vtk-app-b64-zlib-truncated.vtu", appended("base64", compressed=True, order=[1, 2, 3, 0], cut=38), p0,
         "compressed Points DataArray: its blocks take")
    case("vtk-app-zlib-corrupt.vtu", appended(compressed=True, mangle={"connectivity": lambda h, z: (h, b"\x78\x9c\xff" + z[3:])}),
         b'Name="connectivity"', "compressed connectivity DataArray: block 1 is not a complete zlib stream")


def legacy_cases():
    v = LEGACY
    cells = "CELLS 1 5\n4 0 1 2 3\n"
    case("vtk-legacy-cells-neg.vtk", sub(v, "CELLS 1 5", "CELLS 1 -1"), "-1",
         "expected the size of the cell list (a whole number >= 0), found '-1'")
    case("vtk-legacy-types-first.vtk", sub(v, cells, "CELL_TYPES 1\n10\n" + cells), "CELL_TYPES", "CELL_TYPES before CELLS")
    t = sub(v, "CELL_TYPES", "CELLS 2 10\n4 0 1 2 3\n4 0 1 2 3\nCELL_TYPES")
    case("vtk-legacy-cells-twice.vtk", t, t.index("CELLS 2"), "a second CELLS section")
    t = sub(v, "CELLS", "POINTS 1 double\n0 0 0\nCELLS")
    case("vtk-legacy-points-twice.vtk", t, t.index("POINTS 1"), "a second POINTS section")
    t = v + "CELL_TYPES 1\n10\n"
    case("vtk-legacy-types-twice.vtk", t, t.rindex("CELL_TYPES"), "a second CELL_TYPES section")
    case("vtk-legacy-type-2e31.vtk", sub(v, "\n10\n", "\n2147483648\n"), "2147483648",
         "cell 1: cell type 2147483648 is outside VTK's 0..255")
    case("vtk-legacy-type-neg.vtk", sub(v, "\n10\n", "\n-4\n"), "-4", "cell 1: cell type -4 is outside VTK's 0..255")
    case("vtk-legacy-type-word.vtk", sub(v, "\n10\n", "\nTETRA\n"), "TETRA", "expected a cell type (a whole number), found 'TETRA'")
    case("vtk-legacy-tet5.vtk", sub(v, cells, "CELLS 1 6\n5 0 1 2 3 0\n"), "5 0 1 2 3 0", "cell 1: VTK_TETRA needs 4 points, has 5")
    t = sub(sub(v, cells, "CELLS 1 12\n11 0 1 2 3 0 1 2 3 0 1 2\n"), "\n10\n", "\n71\n")
    case("vtk-legacy-lagrange-tet11.vtk", t, "11 0 1", "cell 1: VTK_LAGRANGE_TETRAHEDRON has 11 points, the count of no order")
    case("vtk-legacy-huge-points.vtk", sub(v, "POINTS 4", "POINTS 1000000000000"), "POINTS",
         "POINTS: the file is too short for 3000000000000 numbers")
    case("vtk-legacy-huge-points2.vtk", sub(v, "POINTS 4", "POINTS 9223372036854775807"), "POINTS",
         "POINTS 9223372036854775807: too many points")
    case("vtk-legacy-huge-cells.vtk", sub(v, "CELLS 1 5", "CELLS 1 1000000000000"), "CELLS",
         "CELLS: the file is too short for 1000000000000 numbers")
    case("vtk-legacy-many-cells.vtk", sub(v, "CELLS 1 5", "CELLS 1000000000000 5"), "CELLS",
         "CELLS 1000000000000 5: a list of 1000000000000 cells holds at least 1000000000000 numbers")
    case("vtk-legacy-cell-count.vtk", sub(v, "4 0 1 2 3", "1000000 0 1 2 3"), "1000000",
         "cell 1: 1000000 points overflow the cell list of CELLS 1 5")
    case("vtk-legacy-cells-size.vtk", sub(v, "CELLS 1 5", "CELLS 1 7"), "CELLS", "CELLS 1 7: the cells hold 5 numbers, not 7")
    case("vtk-legacy-id-range.vtk", sub(v, "4 0 1 2 3", "4 0 1 2 9"), "4 0 1 2 9", "cell 1 refers to point 9, the file has 4 points")
    case("vtk-legacy-id-neg.vtk", sub(v, "4 0 1 2 3", "4 0 -1 2 3"), "4 0 -1", "cell 1 refers to point -1, the file has 4 points")
    case("vtk-legacy-id-float.vtk", sub(v, "4 0 1 2 3", "4 0 1 2 3.5"), "3.5", "expected a point id (a whole number), found '3.5'")
    case("vtk-legacy-coord-overflow.vtk", sub(v, "1 0 0", "1e400 0 0"), "1e400", "a coordinate '1e400' is beyond the range of a double")
    case("vtk-legacy-count-float.vtk", sub(v, "POINTS 4", "POINTS 4.0"), "4.0",
         "expected the number of points (a whole number >= 0), found '4.0'")
    case("vtk-legacy-no-datatype.vtk", sub(v, "POINTS 4 double", "POINTS 4"), "0 0 0", "POINTS 4: expected the data type")
    case("vtk-legacy-truncated.vtk", v[:v.index("0 1 0")], "POINTS", "POINTS: the file is too short for 12 numbers")
    case("vtk-legacy-end.vtk", sub(v, "\n10\n", "\n"), len(sub(v, "\n10\n", "\n")), "unexpected end of file: expected a cell type")
    case("vtk-legacy-no-cells.vtk", v[:v.index("CELLS")], len(v[:v.index("CELLS")]), "needs POINTS, CELLS and CELL_TYPES")
    case("vtk-legacy-binary.vtk", sub(v, "ASCII", "BINARY"), "POINTS", "POINTS: the file is too short for 12 binary values of 8 bytes")
    case("vtk-legacy-encoding.vtk", sub(v, "ASCII", "EBCDIC"), "EBCDIC", "expected ASCII or BINARY, found 'EBCDIC'")
    # the VTK 5.1 ASCII layout
    v51 = sub(v, "CELLS 1 5\n4 0 1 2 3\n", "CELLS 2 4\nOFFSETS vtktypeint64\n0 4\nCONNECTIVITY vtktypeint64\n0 1 2 3\n")
    case("vtk-legacy51-first-offset.vtk", sub(v51, "\n0 4\n", "\n1 4\n"), "1 4\n", "CELLS: the first offset is 1, not 0")
    case("vtk-legacy51-offset-end.vtk", sub(v51, "\n0 4\n", "\n0 3\n"), "CELLS", "CELLS 2 4: the offsets end at 3, not at the 4 point ids")
    t = sub(sub(sub(v51, "CELLS 2 4", "CELLS 3 4"), "\n0 4\n", "\n0 4 2\n"), "CELL_TYPES 1\n10", "CELL_TYPES 2\n10 10")
    case("vtk-legacy51-decrease.vtk", t, " 2\nCONN", "cell 2: offset 2 is below the one before (4)")
    case("vtk-legacy51-no-conn.vtk", sub(v51, "CONNECTIVITY", "CONNECTIONS"), "CONNECTIONS", "CELLS 2 4: expected CONNECTIVITY after the offsets")
    case("vtk-legacy51-huge.vtk", sub(v51, "CELLS 2 4", "CELLS 1000000000000 4"), "CELLS", "OFFSETS: the file is too short for 1000000000000 numbers")
    case("vtk-legacy51-id-range.vtk", sub(v51, "\n0 1 2 3\n", "\n0 1 2 7\n"), "7\n", "cell 1 refers to point 7, the file has 4 points")
    case("vtk-legacy51-types.vtk", sub(v51, "CELL_TYPES 1", "CELL_TYPES 2"), "CELL_TYPES", "CELL_TYPES 2 differs from CELLS 1")


def be(fmt, *vals):
    return struct.pack(">" + fmt, *vals)


def legacy_bin(version=51, npts=4, ptype="double", pts=None, cells=None, types=None, tail=b"", cut=0):
    """the one-tetrahedron legacy BINARY file (big-endian), bytes"""
    pfmt = {"double": "d", "float": "f"}.get(ptype, "d")
    out = b"# vtk DataFile Version %s\none tetrahedron\nBINARY\nDATASET UNSTRUCTURED_GRID\n" % (b"5.1" if version == 51 else b"4.2")
    out += b"POINTS %d %s\n" % (npts, ptype.encode()) + (pts if pts is not None else be("12" + pfmt, *POINTS)) + b"\n"
    if cells is not None:
        out += cells
    elif version == 51:
        out += b"CELLS 2 4\nOFFSETS vtktypeint64\n" + be("2q", 0, 4) + b"\nCONNECTIVITY vtktypeint64\n" + be("4q", 0, 1, 2, 3) + b"\n"
    else:
        out += b"CELLS 1 5\n" + be("5i", 4, 0, 1, 2, 3) + b"\n"
    out += types if types is not None else b"CELL_TYPES 1\n" + be("i", 10) + b"\n"
    out += tail
    return out[:len(out) - cut] if cut else out


def legacy_bin_cases():
    case("vtk-legacy-bin-truncated.vtk", legacy_bin(cut=3), b"CELL_TYPES",
         "CELL_TYPES: the file is too short for 1 binary values of 4 bytes (2 bytes left)")
    case("vtk-legacy-bin-points-cut.vtk", legacy_bin()[:150], b"POINTS",
         "POINTS: the file is too short for 12 binary values of 8 bytes (58 bytes left)")
    case("vtk-legacy-bin-huge-points.vtk", legacy_bin(npts=10 ** 12), b"POINTS",
         "POINTS: the file is too short for 3000000000000 binary values of 8 bytes")
    case("vtk-legacy-bin-int-points.vtk", legacy_bin(ptype="int", pts=be("12i", *POINTS)), b" int",
         "POINTS 4: binary data of type int is not read (float or double)")
    case("vtk-legacy-bin-same-line.vtk", legacy_bin().replace(b"double\n", b"double "), b"POINTS",
         "POINTS: binary data must start on the line after its keyword")
    case("vtk-legacy-bin-huge-cells.vtk", legacy_bin(cells=b"CELLS 1000000000000 4\nOFFSETS vtktypeint64\n" + be("2q", 0, 4)), b"CELLS",
         "OFFSETS: the file is too short for 1000000000000 binary values of 8 bytes")
    case("vtk-legacy-bin-huge-conn.vtk", legacy_bin(cells=b"CELLS 2 1000000000000\nOFFSETS vtktypeint64\n" + be("2q", 0, 4) +
                                                   b"\nCONNECTIVITY vtktypeint64\n" + be("4q", 0, 1, 2, 3) + b"\n"), b"CELLS",
         "CONNECTIVITY: the file is too short for 1000000000000 binary values of 8 bytes")
    case("vtk-legacy-bin-offsets-type.vtk", legacy_bin(cells=b"CELLS 2 4\nOFFSETS vtktypeuint8\n\x00\x04\n"), b"vtktypeuint8",
         "OFFSETS: binary data of type vtktypeuint8 is not read (int, vtktypeint32 or vtktypeint64)")
    case("vtk-legacy-bin-offset-end.vtk", legacy_bin(cells=b"CELLS 2 4\nOFFSETS vtktypeint64\n" + be("2q", 0, 2 ** 62) +
                                                    b"\nCONNECTIVITY vtktypeint64\n" + be("4q", 0, 1, 2, 3) + b"\n"), b"CELLS",
         "CELLS 2 4: the offsets end at 4611686018427387904, not at the 4 point ids")
    case("vtk-legacy-bin-old-count.vtk", legacy_bin(42, cells=b"CELLS 1 5\n" + be("5i", 2 ** 31 - 1, 0, 1, 2, 3) + b"\n"), b"CELLS",
         "cell 1: 2147483647 points overflow the cell list of CELLS 1 5")
    case("vtk-legacy-bin-old-neg.vtk", legacy_bin(42, cells=b"CELLS 1 5\n" + be("5i", -1, 0, 1, 2, 3) + b"\n"), b"CELLS",
         "cell 1: -1 points overflow the cell list of CELLS 1 5")
    case("vtk-legacy-bin-id-range.vtk", legacy_bin(42, cells=b"CELLS 1 5\n" + be("5i", 4, 0, 1, 2, 99) + b"\n"), b"CELLS",
         "cell 1 refers to point 99, the file has 4 points")
    case("vtk-legacy-bin-type.vtk", legacy_bin(types=b"CELL_TYPES 1\n" + be("i", -7) + b"\n"), b"CELL_TYPES",
         "cell 1: cell type -7 is outside VTK's 0..255")
    case("vtk-legacy-bin-tet5.vtk", legacy_bin(42, cells=b"CELLS 1 6\n" + be("6i", 5, 0, 1, 2, 3, 0) + b"\n"), b"CELLS",
         "cell 1: VTK_TETRA needs 4 points, has 5")


def rebinary64(text):
    """the same file with UInt64 binary headers"""
    def one(mo):
        raw = base64.b64decode(mo.group(2))
        (n,) = struct.unpack("<I", raw[:4])
        return mo.group(1) + base64.b64encode(struct.pack("<Q", n) + raw[4:4 + n]).decode()
    t = re.sub(r'(format="binary"[^>]*>\s*)([A-Za-z0-9+/=]+)', one, text)
    return sub(t, 'header_type="UInt32"', 'header_type="UInt64"')


def ok_files():
    """files that must be read (tests/test_io_vtk.c compares them with their sources)"""
    out = {}
    a = open(os.path.join(SRC, "lagrange-tet-p2-ascii.vtu")).read()
    out["ok-vtk-ascii-compressor.vtu"] = sub(a, 'type="UnstructuredGrid"', 'type="UnstructuredGrid" compressor="vtkZLibDataCompressor"')
    b = open(os.path.join(SRC, "lagrange-tet-p2-bin.vtu")).read()
    out["ok-vtk-uint64.vtu"] = rebinary64(b)
    # the two-stream layout: header and data encoded apart (padding inside the text)
    def split(mo):
        raw = base64.b64decode(mo.group(2))
        return mo.group(1) + base64.b64encode(raw[:4]).decode() + base64.b64encode(raw[4:]).decode()
    out["ok-vtk-b64-two-streams.vtu"] = re.sub(r'(format="binary"[^>]*>\s*)([A-Za-z0-9+/=]+)', split, b)
    out["ok-vtk-nan.vtu"] = sub(XML, "0 0 0 1 0 0", "0 0 0 nan 0 0")
    # Lagrange triangles: order 5 (21 points: Gmsh's tri21 since issue 9) and VTK's 7-point quadratic (read, skipped)
    t = sub(sub(sub(sub(XML, 'NumberOfCells="1"', 'NumberOfCells="2"'), "0 1 2 3\n", " ".join(["0 1 2"] * 7 + ["0 1 2 3 0 1 2"]) + "\n"),
                "\n          4\n", "\n          21 28\n"), "\n          10\n", "\n          69 69\n")
    out["ok-vtk-lagrange-skipped.vtu"] = t
    out["ok-vtk-legacy-tet.vtk"] = "\n" + LEGACY  # a blank line first, as hv_detect_format allows
    # appended arrays in another order than their DataArrays (offsets that go back)
    out["ok-vtk-app-backwards.vtu"] = appended(order=[3, 2, 1, 0])
    out["ok-vtk-app-b64-zlib-u64.vtu"] = appended("base64", compressed=True, hdr="<Q", order=[2, 0, 3, 1])
    # the legacy binary file with the data VTK writes after the cells: skipped
    meta = b"METADATA\nINFORMATION 0\n\n"
    out["ok-vtk-legacy-bin-tail.vtk"] = legacy_bin(tail=b"CELL_DATA 1\nSCALARS s float 1\nLOOKUP_TABLE default\n" + be("f", 1.5) + b"\n")
    out["ok-vtk-legacy-bin-meta.vtk"] = legacy_bin(pts=be("12d", *POINTS) + b"\n" + meta)
    out["ok-vtk-legacy42-bin-float.vtk"] = legacy_bin(42, ptype="float", pts=be("12f", *POINTS))
    return out


def line_of(text, at):
    return text[:at].count(b"\n" if isinstance(text, bytes) else "\n") + 1


def main():
    xml_cases()
    zlib_cases()
    legacy_cases()
    legacy_bin_cases()
    rows = []
    for name, text, at, msg in cases:
        with open(os.path.join(OUT, name), "wb" if isinstance(text, bytes) else "w") as f:
            f.write(text)
        rows.append("%s\t%s:%d: %s" % (name, name, line_of(text, at), msg))
    rows.append("vtk-truncated.vtu\tvtk-truncated.vtu:10: <DataArray> is not closed")
    rows.append("vtk-bad-point.vtu\tvtk-bad-point.vtu:47: cell 1 refers to point 9999, the file has 48 points")
    for name, text in ok_files().items():
        with open(os.path.join(OUT, name), "wb" if isinstance(text, bytes) else "w") as f:
            f.write(text)
    with open(os.path.join(OUT, "vtk_errors.txt"), "w") as f:
        f.write("# tests/data/bad VTK files (tools/make_bad_vtk.py) and what their message must contain\n")
        f.write("\n".join(rows) + "\n")


if __name__ == "__main__":
    main()
