#!/usr/bin/env python3
"""Write tests/data/vtk/ files in VTK's other encodings, with VTK's own writers.

Each source is a committed uncompressed file of tests/data/vtk (made by
tools/make_vtk_testdata.py); vtkXMLUnstructuredGridReader reads it and
vtkXMLUnstructuredGridWriter / vtkUnstructuredGridWriter write it again
(S: the source's name without .vtu):
  enc-zlib-S.vtu     inline base64, zlib-compressed, UInt32 headers
  enc-zlib-u64-S.vtu inline base64, zlib-compressed, UInt64 headers
  enc-app-raw-S.vtu  appended raw, uncompressed
  enc-app-b64-S.vtu  appended base64, uncompressed, UInt64 headers
  enc-app-raw-zlib-S.vtu appended raw, zlib-compressed, UInt64 headers
  enc-app-b64-zlib-S.vtu appended base64, zlib-compressed, UInt32 headers
  enc-legacy-bin-S.vtk legacy BINARY, VTK 5.1 layout (OFFSETS/CONNECTIVITY)
  enc-legacy42-bin-S.vtk legacy BINARY, VTK 4.2 layout (counts inline)
  enc-legacy-ascii-S.vtk legacy ASCII, VTK 5.1 layout
(legacy files only for sources without rational weights: hovalid's legacy
reader does not read point data).  Small compression blocks, so that arrays
take several blocks and a shorter last one.  tests/test_io_vtk.c reads every
variant to the same mesh as its source; tests/data/vtk/variants_expected.txt
repeats the source's verdict counts for tests/cli_test.sh.
Needs the vtk Python package (pip install vtk).
Usage: python3 tools/make_vtk_variants.py
"""
import os
import vtk

OUT = "tests/data/vtk"
SOURCES = ["lagrange-tet-p2-bin.vtu", "lagrange-hex-p2-bin.vtu", "lagrange-quad-p3-bin.vtu",
           "bezier-tri-p3-bin-rational.vtu", "bezier-wedge-p2-bin-rational.vtu", "pair-wedge18.vtu"]
XML = [  # suffix, appended, encode appended, compressed, UInt64 headers, block size
    ("zlib", False, False, True, False, 256),
    ("zlib-u64", False, False, True, True, 200),
    ("app-raw", True, False, False, False, 0),
    ("app-b64", True, True, False, True, 0),
    ("app-raw-zlib", True, False, True, True, 128),
    ("app-b64-zlib", True, True, True, False, 512),
]
LEGACY = [("legacy-bin", True, 51), ("legacy42-bin", True, 42), ("legacy-ascii", False, 51)]


def expected():
    out = {}
    for line in open(os.path.join(OUT, "expected.txt")):
        f = line.split()
        if f and not f[0].startswith("#"):
            out[f[0]] = (f[1], f[2])
    return out


def main():
    exp = expected()
    rows = ["# file valid invalid -- by tools/make_vtk_variants.py (the counts of the source each is written from)"]
    pairs = []
    for src in SOURCES:
        r = vtk.vtkXMLUnstructuredGridReader()
        r.SetFileName(os.path.join(OUT, src))
        r.Update()
        grid = r.GetOutput()
        base = src[:-4]
        names = []
        for suffix, appended, encode, compressed, u64, block in XML:
            name = "enc-%s-%s.vtu" % (suffix, base)
            w = vtk.vtkXMLUnstructuredGridWriter()
            w.SetInputData(grid)
            w.SetFileName(os.path.join(OUT, name))
            if appended:
                w.SetDataModeToAppended()
                w.SetEncodeAppendedData(1 if encode else 0)
            else:
                w.SetDataModeToBinary()
            if compressed:
                w.SetCompressorTypeToZLib()
                w.SetBlockSize(block)
            else:
                w.SetCompressorTypeToNone()
            w.SetHeaderTypeToUInt64() if u64 else w.SetHeaderTypeToUInt32()
            assert w.Write() == 1, name
            names.append(name)
        if "rational" not in src:
            for suffix, binary, version in LEGACY:
                if version == 42 and "hex" in src:
                    # VTK 9's legacy writer writes a 4.2 file in VTK 9's
                    # numbering of Lagrange hexahedra, which VTK's reader (and
                    # hovalid's) reads in VTK 8's (below 5.1): not the source's
                    # mesh.  The VTK 8 numbering is tested on version-edited
                    # copies in tests/test_io_vtk.c.
                    continue
                name = "enc-%s-%s.vtk" % (suffix, base)
                w = vtk.vtkUnstructuredGridWriter()
                w.SetInputData(grid)
                w.SetFileName(os.path.join(OUT, name))
                w.SetFileTypeToBinary() if binary else w.SetFileTypeToASCII()
                if version == 42:
                    w.SetFileVersion(42)
                assert w.Write() == 1, name
                names.append(name)
        for name in names:
            # VTK reads it back to the same number of cells and points
            rr = (vtk.vtkXMLUnstructuredGridReader if name.endswith(".vtu") else vtk.vtkUnstructuredGridReader)()
            rr.SetFileName(os.path.join(OUT, name))
            rr.Update()
            g = rr.GetOutput()
            assert (g.GetNumberOfCells(), g.GetNumberOfPoints()) == (grid.GetNumberOfCells(), grid.GetNumberOfPoints()), name
            rows.append("%s %s %s" % (name, exp[src][0], exp[src][1]))
            pairs.append("%s %s" % (src, name))
    with open(os.path.join(OUT, "variants_expected.txt"), "w") as f:
        f.write("\n".join(rows) + "\n")
    with open(os.path.join(OUT, "variants_pairs.txt"), "w") as f:
        f.write("# source variant -- by tools/make_vtk_variants.py (tests/test_io_vtk.c reads both)\n")
        f.write("\n".join(pairs) + "\n")


if __name__ == "__main__":
    main()
