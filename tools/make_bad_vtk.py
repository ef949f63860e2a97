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
    if isinstance(at, str):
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
         '<DataArray type="Float64" Name="Points"', "DataArray format 'appended' is not supported")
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
    # a compressor in the header with a binary array: still refused
    src = open(os.path.join(SRC, "lagrange-tet-p2-bin.vtu")).read()
    case("vtk-compressed-binary.vtu", sub(src, 'type="UnstructuredGrid"', 'type="UnstructuredGrid" compressor="vtkZLibDataCompressor"'),
         "<VTKFile", "compressed .vtu files (vtkZLibDataCompressor) are not supported: write them uncompressed")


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
    case("vtk-legacy-binary.vtk", sub(v, "ASCII", "BINARY"), "BINARY", "only ASCII legacy VTK files are read")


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
    # Lagrange triangles: order 5 (21 points) and VTK's 7-point quadratic: read, skipped
    t = sub(sub(sub(sub(XML, 'NumberOfCells="1"', 'NumberOfCells="2"'), "0 1 2 3\n", " ".join(["0 1 2"] * 7 + ["0 1 2 3 0 1 2"]) + "\n"),
                "\n          4\n", "\n          21 28\n"), "\n          10\n", "\n          69 69\n")
    out["ok-vtk-lagrange-skipped.vtu"] = t
    out["ok-vtk-legacy-tet.vtk"] = "\n" + LEGACY  # a blank line first, as hv_detect_format allows
    return out


def line_of(text, at):
    return text[:at].count("\n") + 1


def main():
    xml_cases()
    legacy_cases()
    rows = []
    for name, text, at, msg in cases:
        with open(os.path.join(OUT, name), "w") as f:
            f.write(text)
        rows.append("%s\t%s:%d: %s" % (name, name, line_of(text, at), msg))
    rows.append("vtk-truncated.vtu\tvtk-truncated.vtu:10: <DataArray> is not closed")
    rows.append("vtk-bad-point.vtu\tvtk-bad-point.vtu:47: cell 1 refers to point 9999, the file has 48 points")
    for name, text in ok_files().items():
        with open(os.path.join(OUT, name), "w") as f:
            f.write(text)
    with open(os.path.join(OUT, "vtk_errors.txt"), "w") as f:
        f.write("# tests/data/bad VTK files (tools/make_bad_vtk.py) and what their message must contain\n")
        f.write("\n".join(rows) + "\n")


if __name__ == "__main__":
    main()
