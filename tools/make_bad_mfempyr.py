#!/usr/bin/env python3
"""Write the malformed files of tests/data/bad/ about hovalid's type number for
MFEM's order-2, 3 and 4 H1 pyramids (HV_TYPE_MFEM_PYR15 = 201,
HV_TYPE_MFEM_PYR37 = 205, HV_TYPE_MFEM_PYR77 = 206) and H1Pos pyramid
(HV_TYPE_MFEM_POS_PYR14 = 202), not Gmsh types: a .msh file may not use
them, or a 15-, 37-, 77- or 14-node
element would be read as MFEM's; and the
table tests/data/bad/mfempyr_errors.txt (FILE<TAB>text the message must
contain).  Python standard library only.  Run from the repository root:
python3 tools/make_bad_mfempyr.py"""
import os
import struct

OUT = "tests/data/bad"
T = 201
N = {201: 15, 202: 14, 205: 37, 206: 77}
# the 15 nodes of a straight pyramid (base [0,1]^2, apex (0,0,1)): Gmsh 14's,
# then the interior node (1/4, 1/4, 1/2)
NODES = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (.5, 0, 0), (0, .5, 0), (0, 0, .5),
         (1, .5, 0), (.5, 0, .5), (.5, 1, 0), (.5, .5, .5), (0, .5, .5), (.5, .5, 0), (.25, .25, .5)]
# 37 nodes for type 205 (MFEM's order-3 H1 pyramid): the type is refused before
# any position matters, so the last 22 are placeholders inside the pyramid
NODES += [(.1 + .01 * i, .1, .2) for i in range(22)]
# 77 for type 206 (the order-4 one), placeholders likewise
NODES += [(.1 + .01 * i, .2, .1) for i in range(40)]


def msh22_ascii(T):
    NN = N[T]
    s = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n%d\n" % NN
    s += "".join("%d %g %g %g\n" % ((i + 1,) + p) for i, p in enumerate(NODES[:NN]))
    s += "$EndNodes\n$Elements\n1\n1 %d 2 0 1 %s\n$EndElements\n" % (T, " ".join(str(i + 1) for i in range(NN)))
    return s.encode()


def msh41_ascii(T):
    NN = N[T]
    s = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 %d 1 %d\n3 1 0 %d\n" % (NN, NN, NN)
    s += "".join("%d\n" % (i + 1) for i in range(NN))
    s += "".join("%g %g %g\n" % p for p in NODES[:NN])
    s += "$EndNodes\n$Elements\n1 1 1 1\n3 1 %d 1\n1 %s\n$EndElements\n" % (T, " ".join(str(i + 1) for i in range(NN)))
    return s.encode()


def msh41_bin(T):
    NN = N[T]
    s = b"$MeshFormat\n4.1 1 8\n" + struct.pack("<i", 1) + b"\n$EndMeshFormat\n$Nodes\n"
    s += struct.pack("<4Q", 1, NN, 1, NN) + struct.pack("<iiiQ", 3, 1, 0, NN)
    s += struct.pack("<%dQ" % NN, *range(1, NN + 1)) + b"".join(struct.pack("<3d", *p) for p in NODES[:NN])
    s += b"\n$EndNodes\n$Elements\n" + struct.pack("<4Q", 1, 1, 1, 1) + struct.pack("<iiiQ", 3, 1, T, 1)
    s += struct.pack("<%dQ" % (NN + 1), 1, *range(1, NN + 1)) + b"\n$EndElements\n"
    return s


def main():
    rows = []
    for name, data, where in (("mfempyr-type201-v22.msh", msh22_ascii(201), ":24: unknown element type 201 (element 1)"),
                              ("mfempyr-type201-v41.msh", msh41_ascii(201), ":41: unknown element type 201 (element 1)"),
                              ("mfempyr-type201-v41-bin.msh", msh41_bin(201), ":9: unknown element type 201 (element 1)"),
                              ("mfempyr-type202-v22.msh", msh22_ascii(202), ":23: unknown element type 202 (element 1)"),
                              ("mfempyr-type202-v41.msh", msh41_ascii(202), ":39: unknown element type 202 (element 1)"),
                              ("mfempyr-type202-v41-bin.msh", msh41_bin(202), ":9: unknown element type 202 (element 1)"),
                              ("mfempyr-type205-v22.msh", msh22_ascii(205), ":46: unknown element type 205 (element 1)"),
                              ("mfempyr-type205-v41.msh", msh41_ascii(205), ":85: unknown element type 205 (element 1)"),
                              ("mfempyr-type205-v41-bin.msh", msh41_bin(205), ":9: unknown element type 205 (element 1)"),
                              ("mfempyr-type206-v22.msh", msh22_ascii(206), ":86: unknown element type 206 (element 1)"),
                              ("mfempyr-type206-v41.msh", msh41_ascii(206), ":165: unknown element type 206 (element 1)"),
                              ("mfempyr-type206-v41-bin.msh", msh41_bin(206), ":9: unknown element type 206 (element 1)")):
        with open(os.path.join(OUT, name), "wb") as f:
            f.write(data)
        rows.append((name, name + where))
    with open(os.path.join(OUT, "mfempyr_errors.txt"), "w") as f:
        f.write("# tests/data/bad files of tools/make_bad_mfempyr.py: element types 201, 202, 205 and 206 (hovalid's\n"
                "# numbers for MFEM's 15-node H1, 14-node H1Pos, 37- and 77-node H1 pyramids) are not Gmsh types, and a\n"
                "# .msh file may not use them\n")
        for name, want in rows:
            f.write("%s\t%s\n" % (name, want))


if __name__ == "__main__":
    main()
