#!/usr/bin/env python3
"""Check hovalid's annotated output files against the CSV of the same run
(Python standard library only; used by tests/output_test.sh).

Usage: output_check.py FILE.vtu|FILE.msh RUN.csv [--subset] [--row-ids FILE]
Reads the per-element arrays (a .vtu's inline-binary CellData, a .msh's
$ElementData views, ASCII or binary) and checks, for every CSV row, that the
element with that hovalid_id has the same verdict, status and bounds (the same
doubles), and a hovalid_jmin_ratio consistent with them; every other element
must be skipped (verdict 3), unless --subset (an --extract file: only invalid
and undecided elements, each with a row).  MFEM NURBS rows (ids
patch:P:I:J[:K]) are the cells whose hovalid_id is the row's number (from 1;
--row-ids: a file of the numbers of an extract's rows in the whole CSV), and
in a .vtu their hovalid_patch and hovalid_span must be the id's numbers.
Prints one line; exit 1 on a mismatch."""
import base64, math, re, struct, sys

VERDICTS = ["valid", "invalid", "undecided", "skipped"]
STATUSES = ["ok", "tangled", "reversed", "collapsed", "budget", "inexact", "nonfinite", "badweight",
            "unsupported", "degenerate", "depth"]
NAMES = ["hovalid_verdict", "hovalid_status", "hovalid_jmin_lower", "hovalid_jmin_upper",
         "hovalid_jmin_ratio", "hovalid_id"]
FMT = {"Int8": "b", "UInt8": "B", "Int64": "q", "Float64": "d", "Int32": "i", "UInt64": "Q"}


def read_vtu(path):
    text = open(path, "rb").read().decode("latin-1")
    end = "<" if 'byte_order="LittleEndian"' in text else ">"
    assert 'header_type="UInt64"' in text
    cd = text[text.index("<CellData"):text.index("</CellData>")]
    arrays = {}
    for m in re.finditer(r'<DataArray type="(\w+)" Name="(\w+)"[^>]*format="binary">\s*([^<]*)</DataArray>', cd):
        raw = base64.b64decode("".join(m.group(3).split()))
        (n,) = struct.unpack(end + "Q", raw[:8])
        f = FMT[m.group(1)]
        k = n // struct.calcsize(f)
        arrays[m.group(2)] = list(struct.unpack(end + f * k, raw[8:8 + n]))
    return arrays


def read_msh(path):
    data = open(path, "rb").read()
    head = data[:data.index(b"$EndMeshFormat")].split()
    binary = head[2] == b"1"
    arrays = {}
    pos = 0
    while True:
        i = data.find(b"$ElementData\n", pos)
        if i < 0:
            break
        p = i + len(b"$ElementData\n")
        lines = []
        while len(lines) < 8:  # string tag count, name, real count, time, int count, 3 ints
            j = data.index(b"\n", p)
            lines.append(data[p:j].decode())
            p = j + 1
        name = lines[1].strip('"')
        n = int(lines[7])
        vals, ids = [], []
        if binary:
            for k in range(n):
                t, v = struct.unpack("<id", data[p:p + 12])
                ids.append(t); vals.append(v); p += 12
        else:
            for k in range(n):
                j = data.index(b"\n", p)
                t, v = data[p:j].split()
                ids.append(int(t)); vals.append(float(v)); p = j + 1
        arrays[name] = vals
        arrays["_tags"] = ids
        pos = p
    return arrays


def main():
    path, csvp = sys.argv[1], sys.argv[2]
    subset = "--subset" in sys.argv
    arr = read_vtu(path) if path.endswith(".vtu") else read_msh(path)
    missing = [n for n in NAMES if n not in arr]
    if missing:
        print("FAIL %s: no arrays %s" % (path, missing)); return 1
    ncell = len(arr["hovalid_id"])
    if any(len(arr[n]) != ncell for n in NAMES):
        print("FAIL %s: arrays of different lengths" % path); return 1
    by_id = {}
    for c in range(ncell):
        by_id.setdefault(int(arr["hovalid_id"][c]), []).append(c)
    rows = [l.rstrip("\n").split(",") for l in open(csvp)][1:]
    row_ids = None
    if "--row-ids" in sys.argv:  # the rows' numbers in the full CSV, one per line
        row_ids = [int(l) for l in open(sys.argv[sys.argv.index("--row-ids") + 1])]
    if "hovalid_span" in arr and len(arr.get("HigherOrderDegrees", [])) != 3 * ncell:
        print("FAIL %s: patch cells without HigherOrderDegrees" % path); return 1
    seen = set()
    bad = 0
    for k, r in enumerate(rows):
        # MFEM NURBS: ids patch:P:I:J[:K]; the cells' hovalid_id is the row's
        # number in the CSV of the whole mesh (an extract's rows keep theirs:
        # its CSV is the whole run's rows filtered, --row-ids gives them)
        patch = r[0].startswith("patch:")
        want = (row_ids[k] if row_ids else k + 1) if patch else int(r[0])
        cells = by_id.get(want, [])
        if len(cells) != 1:
            print("FAIL %s: element %s: %d cells" % (path, r[0], len(cells))); bad += 1; continue
        c = cells[0]
        seen.add(c)
        if patch and "hovalid_span" in arr:
            ps = [int(x) for x in r[0].split(":")[1:]]
            span = arr["hovalid_span"][3 * c:3 * c + 3]
            if arr["hovalid_patch"][c] != ps[0] or span[:len(ps) - 1] != ps[1:] or any(span[len(ps) - 1:]):
                print("FAIL %s: row %s: cell of patch %d span %s" % (path, r[0], arr["hovalid_patch"][c], span)); bad += 1

        v, s = int(arr["hovalid_verdict"][c]), int(arr["hovalid_status"][c])
        lo, hi, q = arr["hovalid_jmin_lower"][c], arr["hovalid_jmin_upper"][c], arr["hovalid_jmin_ratio"][c]
        ok = VERDICTS[v] == r[2] and STATUSES[s] == r[6] and lo == float(r[3]) and hi == float(r[4])
        if lo > 0:  # lo <= min J <= hi <= max J <= jmax_upper
            ok = ok and 0 < q <= lo / hi * (1 + 1e-15)
        elif not math.isnan(q):
            ok = ok and q <= 0
        if not ok:
            print("FAIL %s: element %s: file %s %s [%r, %r] ratio %r, CSV %s" % (path, r[0], v, s, lo, hi, q, r)); bad += 1
    for c in range(ncell):
        if c not in seen and (subset or int(arr["hovalid_verdict"][c]) != 3):
            print("FAIL %s: cell %d (id %d) has no CSV row" % (path, c, arr["hovalid_id"][c])); bad += 1
    if subset and any(int(arr["hovalid_verdict"][c]) not in (1, 2) for c in range(ncell)):
        print("FAIL %s: a valid or skipped element in an extract" % path); bad += 1
    if not bad:
        print("ok %s: %d cells, %d certified rows match" % (path, ncell, len(rows)))
    return 1 if bad else 0


sys.exit(main())
