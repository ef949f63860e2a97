#!/usr/bin/env python3
"""Write the malformed files of tests/data/bad/ about hovalid's type number for
VTK's 13-node pyramid (HV_TYPE_VTK_PYR13 = 200, not a Gmsh type) and the table
tests/data/bad/pyra_errors.txt (FILE<TAB>text the message must contain).
Python standard library only.  Run from the repository root:
python3 tools/make_bad_pyra.py"""
import os
import struct

OUT = "tests/data/bad"
# the 13 nodes of a straight pyramid (base [0,1]^2, apex (0,0,1), Gmsh 19 order)
NODES = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (.5, 0, 0), (0, .5, 0), (0, 0, .5),
         (1, .5, 0), (.5, 0, .5), (.5, 1, 0), (.5, .5, .5), (0, .5, .5)]


def msh22_ascii(t):
    s = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n13\n"
    s += "".join("%d %g %g %g\n" % ((i + 1,) + p) for i, p in enumerate(NODES))
    s += "$EndNodes\n$Elements\n1\n1 %d 2 0 1 %s\n$EndElements\n" % (t, " ".join(str(i + 1) for i in range(13)))
    return s.encode()


def msh41_ascii(t):
    s = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 13 1 13\n3 1 0 13\n"
    s += "".join("%d\n" % (i + 1) for i in range(13))
    s += "".join("%g %g %g\n" % p for p in NODES)
    s += "$EndNodes\n$Elements\n1 1 1 1\n3 1 %d 1\n1 %s\n$EndElements\n" % (t, " ".join(str(i + 1) for i in range(13)))
    return s.encode()


def msh41_bin(t):
    s = b"$MeshFormat\n4.1 1 8\n" + struct.pack("<i", 1) + b"\n$EndMeshFormat\n$Nodes\n"
    s += struct.pack("<4Q", 1, 13, 1, 13) + struct.pack("<iiiQ", 3, 1, 0, 13)
    s += struct.pack("<13Q", *range(1, 14)) + b"".join(struct.pack("<3d", *p) for p in NODES)
    s += b"\n$EndNodes\n$Elements\n" + struct.pack("<4Q", 1, 1, 1, 1) + struct.pack("<iiiQ", 3, 1, t, 1)
    s += struct.pack("<14Q", 1, *range(1, 14)) + b"\n$EndElements\n"
    return s


def main():
    rows = []
    for name, data, where in (("pyra-type200-v22.msh", msh22_ascii(200), "pyra-type200-v22.msh:22: unknown element type 200 (element 1)"),
                              ("pyra-type200-v41.msh", msh41_ascii(200), "pyra-type200-v41.msh:37: unknown element type 200 (element 1)"),
                              ("pyra-type200-v41-bin.msh", msh41_bin(200), "pyra-type200-v41-bin.msh:9: unknown element type 200 (element 1)")):
        with open(os.path.join(OUT, name), "wb") as f:
            f.write(data)
        rows.append((name, where))
    with open(os.path.join(OUT, "pyra_errors.txt"), "w") as f:
        f.write("# tests/data/bad files of tools/make_bad_pyra.py: element type 200 (hovalid's number for VTK's\n"
                "# 13-node pyramid) is not a Gmsh type, and a .msh file may not use it\n")
        for name, want in rows:
            f.write("%s\t%s\n" % (name, want))


if __name__ == "__main__":
    main()
