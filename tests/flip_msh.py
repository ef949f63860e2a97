#!/usr/bin/env python3
"""x -> -x on every node of an ASCII MSH 4.1 file (as hovalid's --output writes
them): every element's Jacobian changes sign, so valid elements become
reversed and reversed ones valid, tangled ones stay tangled.  For the
--fix-reversed checks of tests/cli_test.sh (standard library only).
Usage: flip_msh.py IN.msh OUT.msh"""
import sys


def main():
    src, dst = sys.argv[1], sys.argv[2]
    lines = open(src).read().split("\n")
    out, i = [], 0
    while i < len(lines):
        out.append(lines[i])
        if lines[i] == "$Nodes":
            nblocks = int(lines[i + 1].split()[0])
            out.append(lines[i + 1])
            i += 2
            for _ in range(nblocks):
                hdr = lines[i].split()
                n = int(hdr[3])
                out.append(lines[i])
                out += lines[i + 1:i + 1 + n]  # the node tags
                for k in range(n):
                    c = lines[i + 1 + n + k].split()
                    c[0] = repr(-float(c[0]))
                    out.append(" ".join(c))
                i += 1 + 2 * n
            continue
        i += 1
    open(dst, "w").write("\n".join(out))


if __name__ == "__main__":
    main()
