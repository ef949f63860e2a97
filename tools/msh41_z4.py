#!/usr/bin/env python3
"""Rewrite a binary MSH 4.1 file of data size 8 (Gmsh's) with data size 4.

MSH 4.1's data size is sizeof(size_t) of the writer: every count and every
node and element tag of $Entities, $Nodes and $Elements takes that many bytes
(entity tags, dimensions and types stay 4-byte ints, coordinates 8-byte
doubles).  Writers on 32-bit size_t (PETSc's test file gmsh-3d-binary-32.msh)
write 4; Gmsh 4.15 refuses such files, PETSc and meshio read them.  This makes
the same mesh in that layout from a Gmsh file, so that the test compares
hovalid's results on both.  Little-endian input; sections other than the three
are copied as they are, and refused when they hold size_t fields.
Standard library only.  Usage:
    python3 tools/msh41_z4.py IN.msh OUT.msh
"""
import struct
import sys

# node counts of the Gmsh types this converter meets in test files
NODES = {1: 2, 2: 3, 4: 4, 8: 3, 9: 6, 11: 10, 15: 1, 21: 10, 26: 4, 29: 20}


def convert(b):
    out = bytearray()
    pos = 0

    def take(n):
        nonlocal pos
        v = b[pos:pos + n]
        assert len(v) == n, "truncated"
        pos += n
        return v

    def size_t():
        return struct.unpack("<Q", take(8))[0]

    def z4(v):
        assert v < 2 ** 32
        return struct.pack("<I", v)

    def line():
        nonlocal pos
        e = b.index(b"\n", pos) + 1
        v = b[pos:e]
        pos = e
        return v

    while pos < len(b):
        head = line()
        name = head.strip()
        if name == b"$MeshFormat":
            assert line().split() == [b"4.1", b"1", b"8"], "not a binary MSH 4.1 file of data size 8"
            out += head + b"4.1 1 4\n" + take(4) + line()  # the endianness marker, then the newline
            assert line().strip() == b"$EndMeshFormat"
            out += b"$EndMeshFormat\n"
        elif name == b"$Entities":
            out += head
            cnt = [size_t() for _ in range(4)]
            out += b"".join(z4(c) for c in cnt)
            for d in range(4):
                for _ in range(cnt[d]):
                    out += take(4 + 8 * (3 if d == 0 else 6))
                    n = size_t(); out += z4(n) + take(4 * n)
                    if d:
                        n = size_t(); out += z4(n) + take(4 * n)
        elif name in (b"$Nodes", b"$Elements"):
            # both: 4 counts, then blocks of 3 ints and a count; nodes: tags then
            # coordinates, elements: records of a tag and the node tags
            out += head
            counts = [size_t() for _ in range(4)]
            out += b"".join(z4(c) for c in counts)
            for _ in range(counts[0]):
                dim, _tag, third = struct.unpack("<3i", b[pos:pos + 12])
                out += take(12)
                c = size_t(); out += z4(c)
                if name == b"$Nodes":  # third: the parametric flag
                    out += b"".join(z4(size_t()) for _ in range(c)) + take(8 * c * (3 + (dim if third else 0)))
                else:  # third: the element type
                    out += b"".join(z4(size_t()) for _ in range(c * (1 + NODES[third])))
        elif name in (b"$Periodic", b"$PartitionedEntities", b"$GhostElements", b"$Parametrizations"):
            raise SystemExit("%s holds size_t fields: not converted" % name.decode())
        else:  # an ASCII section ($PhysicalNames, ...) or the $End line of one converted above
            out += head
    return bytes(out)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    with open(sys.argv[1], "rb") as f:
        b = f.read()
    with open(sys.argv[2], "wb") as f:
        f.write(convert(b))


if __name__ == "__main__":
    main()
