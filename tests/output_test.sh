# The annotated outputs (--output, --extract, --witnesses) and the worst-element
# list (--list, --json's "worst").  Sourced by tests/cli_test.sh: uses its $HV,
# $T, ok and ko.  Needs python3 (standard library: tests/output_check.py reads
# the arrays); without it only the checks by hovalid itself run.
PY=; command -v python3 > /dev/null && PY=python3

# file, then 1 when re-certifying the .vtu / .msh must give the same rows
# (0 where an element is written as the straight cell of its corners: curved
# pyramids in .vtu, Bezier elements in .msh, MFEM Gauss-Lobatto nodes)
while read -r f vx mx; do
  for out in vtu msh mshb; do
    ext=$out; bin=; exact=$vx
    [ $out = mshb ] && { ext=msh; bin=--binary; }
    [ $ext = msh ] && exact=$mx
    rm -f "$T/o.csv" "$T/o.$ext" "$T/b.csv"
    "$HV" --list=0 $bin --elements="$T/o.csv" --output="$T/o.$ext" "$f" > "$T/o.out" 2> "$T/err"; rc=$?
    if [ $rc -le 2 ] && [ -s "$T/o.$ext" ] && [ -z "$(ls "$T" | grep 'tmp-')" ]; then ok; else ko "$f --output=.$ext $bin: exit $rc, $(head -c 300 "$T/err")"; continue; fi
    # the same summary as without --output
    "$HV" --list=0 "$f" 2>&1 | grep -v '^  time:' > "$T/plain.out"
    if grep -v '^  time:' "$T/o.out" | cmp -s - "$T/plain.out"; then ok; else ko "$f --output=.$ext: the summary differs"; fi
    if [ -n "$PY" ]; then
      if $PY tests/output_check.py "$T/o.$ext" "$T/o.csv" > "$T/chk" 2>&1; then ok; else ko "$f .$ext $bin arrays: $(head -c 400 "$T/chk")"; fi
    fi
    # read back by hovalid: the same certified rows (ids: .vtu positions and
    # .msh tags may differ from the input's ids, hovalid_id keeps them)
    if [ "$exact" = 1 ]; then
      "$HV" --list=0 --elements="$T/b.csv" "$T/o.$ext" > /dev/null 2> "$T/err"; rc2=$?
      # .msh: elements in blocks by type; the ids (tags, or positions) keep the input's order
      tail -n +2 "$T/o.csv" | sort -t, -k1,1n -s | cut -d, -f2- > "$T/o.cut"
      tail -n +2 "$T/b.csv" | sort -t, -k1,1n -s | cut -d, -f2- > "$T/b.cut"
      if [ $rc2 = $rc ] && cmp -s "$T/o.cut" "$T/b.cut"; then ok
      else ko "$f: re-certified .$ext $bin differs (exit $rc2 vs $rc): $(diff "$T/o.cut" "$T/b.cut" | head -4)"; fi
    fi
  done
  # --extract: the invalid and undecided elements only, their rows unchanged
  for ext in vtu msh; do
    rm -f "$T/x.$ext"
    "$HV" --list=0 --elements="$T/o.csv" --extract="$T/x.$ext" "$f" > /dev/null 2> "$T/err"; rc=$?
    grep -E ',(invalid|undecided),' "$T/o.csv" > "$T/bad.rows"
    if [ -s "$T/bad.rows" ]; then
      if [ $rc -le 2 ] && [ -s "$T/x.$ext" ]; then ok; else ko "$f --extract=.$ext: exit $rc, $(head -c 300 "$T/err")"; continue; fi
      if [ -n "$PY" ]; then
        { head -n 1 "$T/o.csv"; cat "$T/bad.rows"; } > "$T/bad.csv"
        if $PY tests/output_check.py "$T/x.$ext" "$T/bad.csv" --subset > "$T/chk" 2>&1; then ok; else ko "$f --extract=.$ext arrays: $(head -c 400 "$T/chk")"; fi
      fi
      if [ "$vx" = 1 ] && [ $ext = vtu ] || [ "$mx" = 1 ] && [ $ext = msh ]; then
        "$HV" --list=0 --elements="$T/b.csv" "$T/x.$ext" > /dev/null 2>&1
        sort -t, -k1,1n -s "$T/bad.rows" | cut -d, -f2- > "$T/o.cut"; tail -n +2 "$T/b.csv" | sort -t, -k1,1n -s | cut -d, -f2- > "$T/b.cut"
        if cmp -s "$T/o.cut" "$T/b.cut"; then ok; else ko "$f: re-certified extract .$ext differs"; fi
      fi
    fi
  done
  # --witnesses: one point per invalid element
  ninv=$(grep -c ',invalid,' "$T/o.csv")
  "$HV" --list=0 --witnesses="$T/w.pos" "$f" > /dev/null 2>&1
  if [ "$(grep -c '^SP(' "$T/w.pos")" = "$ninv" ]; then ok; else ko "$f --witnesses=.pos: $(grep -c '^SP(' "$T/w.pos") points, $ninv invalid"; fi
  "$HV" --list=0 --witnesses="$T/w.vtu" "$f" > /dev/null 2>&1
  "$HV" --json "$T/w.vtu" > "$T/w.json" 2>&1
  if [ "$(field skipped "$T/w.json")" = "$ninv" ]; then ok; else ko "$f --witnesses=.vtu: $(head -c 200 "$T/w.json")"; fi
done <<EOF2
tests/data/box-tet10-perturbed.msh 1 1
tests/data/cube-hex27-perturbed.msh 1 1
tests/data/slab-prism18-perturbed.msh 1 1
tests/data/disk-tri10-perturbed.msh 1 1
tests/data/square-quad9-perturbed.msh 1 1
tests/data/quad8.msh 1 1
tests/data/families-3d.msh 0 1
tests/data/vtk/bezier-tri-p3-bin-rational.vtu 1 0
tests/data/vtk/bezier-hex-p2-ascii.vtu 1 0
tests/data/vtk/bezier-wedge-p2-bin-rational.vtu 1 0
tests/data/vtk/lagrange-tet-p3-bin.vtu 1 1
tests/data/vtk/lagrange-tri-p4-ascii.vtu 1 1
tests/data/mfem/mixed-3d-p2.mesh 1 1
tests/data/mfem/quad-p2-pos.mesh 1 0
tests/data/mfem/hex-p3-u.mesh 0 0
EOF2

# the worst elements: 10 by default, then how many more; --list=0: none
"$HV" tests/data/box-tet10-perturbed.msh > "$T/l.out" 2>&1
if [ "$(grep -c '^    [0-9]* tet10 tangled, min J in \[' "$T/l.out")" = 10 ] && grep -q '^    \.\.\. and 120 more$' "$T/l.out" \
   && grep '^    204 tet10 tangled' "$T/l.out" | grep -q 'J <= 0 at ('; then ok; else ko "--list default: $(grep -A3 worst "$T/l.out")"; fi
"$HV" --list=0 tests/data/box-tet10-perturbed.msh > "$T/l.out" 2>&1
if ! grep -q 'worst' "$T/l.out"; then ok; else ko "--list=0 still lists"; fi
"$HV" --list=200 tests/data/box-tet10-perturbed.msh > "$T/l.out" 2>&1
if [ "$(grep -c '^    [0-9]* tet10 tangled' "$T/l.out")" = 130 ] && ! grep -q 'more$' "$T/l.out"; then ok; else ko "--list=200"; fi
"$HV" --json --list=3 tests/data/box-tet10-perturbed.msh tests/data/disk-tri10-perturbed.msh > "$T/l.json" 2>&1
if grep -q '^{"schema": "hovalid-summary/1", ' "$T/l.json" && [ "$(grep -o '"verdict": "invalid"' "$T/l.json" | wc -l)" = 3 ] \
   && grep -q '"file": "tests/data/box-tet10-perturbed.msh", "id": "204"' "$T/l.json" && grep -q '"worst_more": ' "$T/l.json"; then ok
else ko "--json worst: $(grep -o '"worst.*' "$T/l.json" | head -c 400)"; fi
if [ -n "$PY" ] && $PY -c 'import json,sys; json.load(open(sys.argv[1]))' "$T/l.json"; then ok; else [ -z "$PY" ] || ko "--json: not JSON"; fi
"$HV" tests/data/mfem/quad-p2.mesh > "$T/l.out" 2>&1  # all valid: no list
if ! grep -q 'worst' "$T/l.out"; then ok; else ko "a valid mesh lists worst elements"; fi

# usage errors: exit 3, a message, nothing on stdout, nothing written
for a in --output=x.txt --output=x --extract=x.pos --witnesses=x.msh --list=-1 --list=x; do
  (HVA=$(cd "$(dirname "$HV")" && pwd)/$(basename "$HV"); D=$(pwd); cd "$T" && "$HVA" "$a" "$D/tests/data/quad8.msh") > "$T/u.out" 2> "$T/err"; rc=$?
  if [ $rc = 3 ] && [ ! -s "$T/u.out" ] && [ -s "$T/err" ] && [ ! -e "$T/x" ] && [ ! -e "$T/x.txt" ]; then ok; else ko "$a: exit $rc, $(head -c 200 "$T/err")"; fi
done
"$HV" --output=x.txt tests/data/quad8.msh 2> "$T/err"
if grep -q "^hovalid: --output needs a file name ending in .vtu or .msh, not 'x.txt'$" "$T/err"; then ok; else ko "--output=x.txt message: $(cat "$T/err")"; fi
"$HV" --output="$T/two.vtu" tests/data/quad8.msh tests/data/quad8.msh > "$T/u.out" 2> "$T/err"; rc=$?
if [ $rc = 3 ] && [ ! -s "$T/u.out" ] && grep -q 'take one input file, not 2' "$T/err" && [ ! -e "$T/two.vtu" ]; then ok; else ko "two files + --output: exit $rc"; fi
rm -f "$T/oute.csv"
# MFEM NURBS (tests/data/mfem3d: MFEM's own files, 2D and 3D, valid and reversed
# spans): one Bezier cell per span in the .vtu, straight corner cells in the .msh
for f in tests/data/mfem3d/square.mesh tests/data/mfem3d/reflected.mesh; do
  "$HV" --list=0 --elements="$T/n.csv" "$f" > "$T/plain.out" 2>&1
  nrow=$(($(wc -l < "$T/n.csv") - 1)); ninv=$(grep -c ',invalid,' "$T/n.csv")
  for out in vtu msh mshb; do
    ext=$out; bin=; [ $out = mshb ] && { ext=msh; bin=--binary; }
    rm -f "$T/n.$ext"
    "$HV" --list=0 $bin --output="$T/n.$ext" "$f" > "$T/o.out" 2> "$T/err"; rc=$?
    if [ $rc -le 2 ] && [ -s "$T/n.$ext" ] && [ "$(grep -v time: "$T/o.out")" = "$(grep -v time: "$T/plain.out")" ]; then ok
    else ko "$f --output=.$ext $bin: exit $rc, $(head -c 300 "$T/err")"; continue; fi
    if [ -n "$PY" ]; then
      if $PY tests/output_check.py "$T/n.$ext" "$T/n.csv" > "$T/chk" 2>&1; then ok; else ko "$f .$ext $bin arrays: $(head -c 400 "$T/chk")"; fi
    fi
  done
  # the .vtu read back by hovalid's VTK reader (its own tables of VTK's order):
  # rational Bezier cells of degree 2 with the same verdicts and statuses row by row
  "$HV" --list=0 --elements="$T/b.csv" "$T/n.vtu" > /dev/null 2>&1
  cut -d, -f3,7 "$T/n.csv" > "$T/o.cut"; cut -d, -f3,7 "$T/b.csv" > "$T/b.cut"
  if [ "$(wc -l < "$T/b.csv")" = "$(wc -l < "$T/n.csv")" ] && cmp -s "$T/o.cut" "$T/b.cut"; then ok
  else ko "$f: the NURBS .vtu re-certified differs: $(diff "$T/o.cut" "$T/b.cut" | head -4)"; fi
  # --extract: the invalid spans only, with their rows' numbers
  for ext in vtu msh; do
    rm -f "$T/x.$ext"
    "$HV" --list=0 --extract="$T/x.$ext" "$f" > /dev/null 2> "$T/err"; rc=$?
    if [ $rc -le 2 ] && [ -s "$T/x.$ext" ]; then ok; else ko "$f --extract=.$ext: exit $rc, $(head -c 300 "$T/err")"; continue; fi
    if [ -n "$PY" ]; then
      { head -n 1 "$T/n.csv"; grep -E ',(invalid|undecided),' "$T/n.csv"; } > "$T/bad.csv"
      tail -n +2 "$T/n.csv" | grep -n -E ',(invalid|undecided),' | cut -d: -f1 > "$T/bad.ids"
      if $PY tests/output_check.py "$T/x.$ext" "$T/bad.csv" --subset --row-ids "$T/bad.ids" > "$T/chk" 2>&1; then ok; else ko "$f --extract=.$ext arrays: $(head -c 400 "$T/chk")"; fi
    fi
  done
  "$HV" --list=0 --witnesses="$T/w.pos" "$f" > /dev/null 2>&1
  if [ "$(grep -c '^SP(' "$T/w.pos")" = "$ninv" ] && [ "$ninv" -gt 0 ]; then ok; else ko "$f --witnesses=.pos: $(grep -c '^SP(' "$T/w.pos") points, $ninv invalid"; fi
  # --fix-reversed: every reversed span mirrored; certified again all valid
  for ext in vtu msh; do
    "$HV" --list=0 --fix-reversed="$T/fx.$ext" "$f" > "$T/o.out" 2> "$T/err"; rc=$?
    if [ $rc -le 2 ] && grep -q -- "--fix-reversed: $ninv reversed elements renumbered to the mirror image, $ninv valid after it" "$T/o.out"; then ok
    else ko "$f --fix-reversed=.$ext: exit $rc, $(grep fix "$T/o.out") $(head -c 200 "$T/err")"; fi
    "$HV" --json "$T/fx.$ext" > "$T/fx.json" 2>&1
    if [ "$(field valid "$T/fx.json")" = "$nrow" ]; then ok; else ko "$f: fixed .$ext: $(head -c 300 "$T/fx.json")"; fi
  done
done
# a span of degrees 2 x 1 (made here): HigherOrderDegrees 2 1, 6 points; hovalid
# reads it back skipped (non-uniform degrees), VTK draws it
cat > "$T/aniso.mesh" <<'EOF3'
MFEM NURBS mesh v1.0

dimension
2

elements
1
1 3 0 1 2 3

boundary
0

edges
4
0 0 1
0 3 2
1 0 3
1 1 2

vertices
4

patches

knotvectors
2
2 3 0 0 0 1 1 1
1 2 0 0 1 1

dimension
2

controlpoints_cartesian
0 0 1
0.5 -0.2 0.8
1 0 1
0 1 1
0.5 1.2 0.8
1 1 1
EOF3
"$HV" --list=0 --output="$T/an.vtu" --elements="$T/an.csv" "$T/aniso.mesh" > /dev/null 2> "$T/err"; rc=$?
"$HV" --json "$T/an.vtu" > "$T/an.json" 2>&1
if [ $rc = 0 ] && grep -q '"skipped": 1' "$T/an.json" && grep -q 'NumberOfPoints="6" NumberOfCells="1"' "$T/an.vtu"; then ok
else ko "anisotropic NURBS span .vtu: exit $rc, $(head -c 300 "$T/an.json") $(cat "$T/err")"; fi
if [ -n "$PY" ]; then
  if $PY - "$T/an.vtu" <<'EOF3'
import base64, re, struct, sys
t = open(sys.argv[1]).read()
m = re.search(r'Name="HigherOrderDegrees" NumberOfComponents="3" format="binary">\s*(\S+)', t)
raw = base64.b64decode(m.group(1))
sys.exit(0 if struct.unpack("<Q3q", raw[:32])[1:] == (2, 1, 1) else 1)
EOF3
  then ok; else ko "anisotropic NURBS span: HigherOrderDegrees not 2 1 1"; fi
fi
# an output that cannot be written: exit 3, no summary, no CSV, nothing left
ln -s /dev/full "$T/full.vtu" 2> /dev/null
for o in "$T/no/dir/o.vtu" "$T/no/dir/o.msh" "$T/full.vtu"; do
  "$HV" --elements="$T/oute.csv" --output="$o" tests/data/quad8.msh > "$T/u.out" 2> "$T/err"; rc=$?
  if [ $rc = 3 ] && [ ! -s "$T/u.out" ] && grep -q 'cannot write' "$T/err" && [ ! -e "$T/oute.csv" ] && [ -z "$(ls "$T" | grep 'tmp-')" ]; then ok; else ko "--output=$o: exit $rc, $(head -c 200 "$T/err")"; fi
done
rm -f "$T/full.vtu"

# --json: skipped types without a Gmsh number in skipped_types, by the text summary's names
"$HV" --json tests/data/mfem/hex-pyr-p5-u.mesh > "$T/s.json" 2>&1
if grep -q '"skipped_types": {.*"MFEM pyramid of order 5": {"name": "MFEM pyramid of order 5", "lower_dimension": 0, "unsupported": [1-9]' "$T/s.json"; then ok; else ko "MFEM skipped_types: $(grep -o '"skipped_types.*' "$T/s.json" | head -c 300)"; fi
if "$HV" --json tests/data/cgns/mixed.cgns > "$T/s.json" 2> /dev/null || [ $? -le 2 ]; then
  if grep -q '"skipped_types": {.*"CGNS TRI_9": {"name": "CGNS TRI_9"' "$T/s.json"; then ok; else ko "CGNS skipped_types: $(grep -o '"skipped_types.*' "$T/s.json" | head -c 300)"; fi
fi
# several files: one summary each
"$HV" --json --list=0 tests/data/box-tet10-perturbed.msh tests/data/quad8.msh > "$T/f.json" 2>&1
if grep -q '"files": \[{"file": "tests/data/box-tet10-perturbed.msh", "elements": 384, "certified": 184, "valid": 54, "invalid": 130, "undecided": 0, "skipped": 200, "jmin_lower": ' "$T/f.json" \
   && grep -q '}, {"file": "tests/data/quad8.msh", "elements": ' "$T/f.json" && grep -q '"worst": \[\], "worst_more": 136}$' "$T/f.json"; then ok
else ko "--json several files: $(grep -o '"files.*' "$T/f.json" | head -c 400)"; fi
"$HV" --json --list=0 tests/data/quad8.msh > "$T/f.json" 2>&1
if ! grep -q '"files"' "$T/f.json"; then ok; else ko "--json one file has \"files\""; fi
# MFEM's Gauss-Lobatto nodes of order 3 are no Gmsh / VTK Lagrange element:
# written as the straight cells of their corners (tet4, VTK_TETRA),
# never as a curved element on the wrong points (they were tet20 / VTK 71)
"$HV" --quiet --output="$T/gl.msh" tests/data/mfem/tet-p3-gl.mesh > /dev/null 2>&1
if [ "$(awk '/^\$Elements/{f=1;getline;next} /^\$EndElements/{f=0} f && NF==4 && $1==3 {print $3}' "$T/gl.msh" | sort -u)" = 4 ]; then ok
else ko "GL tets in .msh: types $(awk '/^\$Elements/{f=1;getline;next} /^\$EndElements/{f=0} f && NF==4 && $1==3 {print $3}' "$T/gl.msh" | sort -u)"; fi
if [ -n "$PY" ]; then
  "$HV" --quiet --output="$T/gl.vtu" tests/data/mfem/tet-p3-gl.mesh > /dev/null 2>&1
  t=$($PY -c "
import base64, re, sys
s = open(sys.argv[1]).read()
m = re.search(r'Name=\"types\" format=\"binary\">\s*(\S+)', s)
print(sorted(set(base64.b64decode(m.group(1))[8:])) if m else 'none')" "$T/gl.vtu")
  if [ "$t" = "[10]" ]; then ok; else ko "GL tets in .vtu: cell types $t"; fi
fi
