#!/bin/sh
# End-to-end tests of the command-line tool.  Expected verdict counts were
# established independently with Gmsh's own code (tools/make_testdata.py:
# getJacobians on a dense grid of points proves invalid, and Gmsh's minDetJac
# bound with all samples positive gives valid; generated meshes are re-drawn
# until every element is clear-cut by that method).
# Usage: sh tests/cli_test.sh build/hovalid
HV=${1:-build/hovalid}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
pass=0; failn=0
ok() { pass=$((pass + 1)); }
ko() { failn=$((failn + 1)); echo "FAIL: $*"; }
field() { # json key: its first occurrence (the top-level count, before the per-type ones)
  grep -o "\"$1\": [^,}]*" "$2" | head -n 1 | sed 's/.*: //'
}

check_counts() { # file valid invalid skipped
  f=$1; v=$2; i=$3; s=$4
  "$HV" --json "$f" > "$T/out.json"; rc=$?
  gv=$(field valid "$T/out.json"); gi=$(field invalid "$T/out.json"); gs=$(field skipped "$T/out.json")
  gu=$(field undecided "$T/out.json")
  if [ "$gv $gi $gs $gu" = "$v $i $s 0" ]; then ok; else ko "$f: got valid $gv invalid $gi skipped $gs undecided $gu, expected $v $i $s 0"; fi
  want=0; [ "$i" -gt 0 ] && want=1
  if [ "$rc" = "$want" ]; then ok; else ko "$f: exit status $rc, expected $want"; fi
}

while read -r f v i s; do
  case "$f" in "#"*|"") continue;; esac
  check_counts "tests/data/$f" "$v" "$i" "$s"
done < tests/data/expected.txt
# the orders of issue 9 (tri21, quad25, quad36, tet56, hex125): tools/make_order5_testdata.py
while read -r f v i s; do
  case "$f" in "#"*|"") continue;; esac
  check_counts "tests/data/order5/$f" "$v" "$i" "$s"
done < tests/data/order5/expected.txt
# Gmsh's prisms of orders 3-4 (types 90, 91): tools/make_prism3_testdata.py
while read -r f v i s; do
  case "$f" in "#"*|"") continue;; esac
  check_counts "tests/data/prism3/$f" "$v" "$i" "$s"
done < tests/data/prism3/expected.txt

REAL=../shared/data/real
if [ -d "$REAL" ]; then
  while read -r f v i s; do
    case "$f" in "#"*|"") continue;; esac
    case "$f" in ../../corpus/*) [ -f "$REAL/$f" ] || continue;; esac  # ../shared/corpus, where present
    check_counts "$REAL/$f" "$v" "$i" "$s"
  done < tests/data/real_expected.txt
else
  echo "note: $REAL not found, real meshes not checked"
fi
CORPUS=../shared/corpus
if [ -d "$CORPUS" ]; then
  while read -r f v i s; do
    case "$f" in "#"*|"") continue;; esac
    check_counts "$CORPUS/$f" "$v" "$i" "$s"
  done < tests/data/corpus_expected.txt
  # an MFEM element with no Gmsh type is named as MFEM's (it was "VTK cell type 0")
  "$HV" "$CORPUS/mfem/quad-spiral-q20.mesh" > "$T/q20.txt" 2>&1
  if grep -q "skipped MFEM square of order 20: 1" "$T/q20.txt" && ! grep -q "VTK cell type" "$T/q20.txt"; then ok
  else ko "quad-spiral-q20: $(grep skipped "$T/q20.txt")"; fi
else
  echo "note: $CORPUS not found, corpus meshes not checked"
fi

# MSH 4.0 (tools/make_msh40_testdata.py: Gmsh's 4.0 ASCII, our 4.0 binary in
# Gmsh 4.0's layout, Gmsh's 4.1 twin): counts by Gmsh's own method, and every
# element's verdict and status the same in the three files and on 1 and 2 threads
while read -r f v i s; do
  case "$f" in "#"*|"") continue;; esac
  check_counts "tests/data/msh40/$f" "$v" "$i" "$s"
done < tests/data/msh40/expected.txt
for f in tests/data/msh40/*-v41.msh; do
  "$HV" --elements="$T/t41.csv" "$f" > /dev/null
  for g in "${f%-v41.msh}-v40.msh" "${f%-v41.msh}-v40-bin.msh"; do
    "$HV" -j 1 --elements="$T/t40.csv" "$g" > /dev/null; "$HV" -j 2 --elements="$T/t40j.csv" "$g" > /dev/null
    if [ "$(cut -d, -f1-3,7 "$T/t41.csv")" = "$(cut -d, -f1-3,7 "$T/t40.csv")" ] && cmp -s "$T/t40.csv" "$T/t40j.csv" &&
       [ "$(wc -l < "$T/t40.csv")" -gt 5 ]; then ok; else ko "$g: verdicts differ from $f's or between -j 1 and -j 2"; fi
  done
done
# MSH 4.1 binary of data size 4 (tools/msh41_z4.py from the Gmsh file): the same
# rows, bit for bit, on 1 and 2 threads
"$HV" -j 1 --elements="$T/z8.csv" tests/data/box-tet10-v41-bin.msh > /dev/null
"$HV" -j 2 --elements="$T/z4.csv" tests/data/box-tet10-v41-bin-z4.msh > /dev/null
if head -2 tests/data/box-tet10-v41-bin-z4.msh | grep -q '^4.1 1 4$' && cmp -s "$T/z8.csv" "$T/z4.csv" &&
   [ "$(wc -l < "$T/z4.csv")" -gt 100 ]; then ok; else ko "box-tet10-v41-bin-z4.msh: rows differ from box-tet10-v41-bin.msh's"; fi
# MSH 1 and MSH 3: refused, saying which versions are read and how to convert
printf '$NOD\n1\n1 0 0 0\n$ENDNOD\n$ELM\n0\n$ENDELM\n' > "$T/v1.msh"
printf '$MeshFormat\n3 0 8\n$EndMeshFormat\n' > "$T/v3.msh"
for spec in "v1.msh: this looks like a Gmsh MSH 1 file (Gmsh converts it: gmsh FILE -save -format msh41)" \
            "v3.msh:2: MSH version 3 is not supported (hovalid reads 2.2, 4.0 and 4.1;"; do
  "$HV" "$T/${spec%%:*}" > "$T/out" 2> "$T/err"; rc=$?
  if [ $rc = 3 ] && grep -qF -- "$spec" "$T/err" && grep -q "4.0 and 4.1" "$T/err" && [ ! -s "$T/out" ]; then ok
  else ko "${spec%%:*}: exit $rc, $(cat "$T/err")"; fi
done

# VTK files (tools/make_vtk_testdata.py): expected counts from VTK's own shape
# functions (EvaluateLocation, sampled J), Lagrange, Bezier, rational Bezier,
# ascii and inline binary; then the legacy .vtk files of ../shared/data/real
# A build without zlib (make ZLIB=0) says so for the compressed ones.
zlib=1; "$HV" tests/data/vtk/enc-zlib-lagrange-tet-p2-bin.vtu 2>&1 | grep -q "built without zlib" && zlib=0
check_vtk() { # file valid invalid
  if [ $zlib = 0 ] && grep -q 'compressor="vtkZLibDataCompressor"' "$1"; then
    "$HV" "$1" > "$T/v.out" 2> "$T/v.err"; rc=$?
    if [ $rc = 3 ] && grep -q "built without zlib (make ZLIB=0)" "$T/v.err" && [ ! -s "$T/v.out" ]; then ok
    else ko "$1 without zlib: exit $rc, $(head -c 300 "$T/v.err")"; fi
    return
  fi
  "$HV" --json "$1" > "$T/v.json"; rc=$?
  gv=$(field valid "$T/v.json"); gi=$(field invalid "$T/v.json")
  want=0; [ "$3" -gt 0 ] && want=1
  if [ "$gv $gi $rc" = "$2 $3 $want" ]; then ok; else ko "$1: got valid $gv invalid $gi exit $rc, expected $2 $3 $want"; fi
}
while read -r f v i; do
  case "$f" in "#"*|"") continue;; esac
  check_vtk "tests/data/vtk/$f" "$v" "$i"
done < tests/data/vtk/expected.txt
# the same cells written by VTK compressed, appended, as legacy binary (tools/make_vtk_variants.py)
while read -r f v i; do
  case "$f" in "#"*|"") continue;; esac
  check_vtk "tests/data/vtk/$f" "$v" "$i"
done < tests/data/vtk/variants_expected.txt
# Lagrange/Bezier cells of the orders of issue 9 (tools/make_vtk_order5_testdata.py)
while read -r f v i; do
  case "$f" in "#"*|"") continue;; esac
  check_vtk "tests/data/vtk/$f" "$v" "$i"
done < tests/data/vtk/order5_expected.txt
# Lagrange/Bezier wedges of orders 3-4, prism40 / prism75 (tools/make_vtk_prism3_testdata.py)
while read -r f v i; do
  case "$f" in "#"*|"") continue;; esac
  check_vtk "tests/data/vtk/$f" "$v" "$i"
done < tests/data/vtk/prism3_expected.txt
if [ -d "$REAL" ]; then
  while read -r f v i; do
    case "$f" in "#"*|"") continue;; esac
    [ -f "$REAL/$f" ] || continue  # the ../shared/corpus wedges, where present
    check_vtk "$REAL/$f" "$v" "$i"
  done < tests/data/vtk/real_expected.txt
fi
# VTK's 13-node pyramid (tools/make_vtk_pyr13_testdata.py: counts from J
# sampled from VTK's own functions) and the same nodes as Gmsh's 13-node
# pyramid (Bedrosian's functions), 4 cells invalid as one and valid as the
# other; the summary names the type; --exact=always and -j 2 give the same
# verdicts; a .vtu written back (VTK_QUADRATIC_PYRAMID) reads the same
while read -r f v i; do
  case "$f" in "#"*|"") continue;; esac
  check_vtk "tests/data/vtk/$f" "$v" "$i"
done < tests/data/vtk/pyr13_expected.txt
P13=tests/data/vtk/pyr13-vtk.vtu
if "$HV" "$P13" | grep -q '^  pyr13vtk (VTK 27): 8 valid, 12 invalid, 0 undecided$' &&
   "$HV" --json "$P13" | grep -q '"types": {"pyr13vtk": {"gmsh_type": 200, "valid": 8, "invalid": 12, "undecided": 0}}' &&
   "$HV" tests/data/vtk/pyr13-vtk-as-gmsh19.msh | grep -q '^  pyr13    (gmsh 19): 12 valid, 8 invalid, 0 undecided$'; then ok
else ko "pyr13 summaries: $("$HV" "$P13" | sed -n 5p)"; fi
"$HV" --elements="$T/p1.csv" -j 1 "$P13" > /dev/null; "$HV" --elements="$T/p2.csv" -j 2 "$P13" > /dev/null
x13=--exact=always; "$HV" --version | grep -q "no GMP" && x13=--exact=auto  # (refused without GMP)
"$HV" --elements="$T/p3.csv" $x13 "$P13" > /dev/null
if [ "$(cut -d, -f1-3,6,7 "$T/p1.csv")" = "$(cut -d, -f1-3,6,7 "$T/p2.csv")" ] &&
   [ "$(cut -d, -f1-3,7 "$T/p1.csv")" = "$(cut -d, -f1-3,7 "$T/p3.csv")" ] && [ "$(wc -l < "$T/p1.csv")" = 21 ]; then ok
else ko "$P13: -j 1, -j 2 and --exact=always differ"; fi
"$HV" --output="$T/p13.vtu" "$P13" > /dev/null; "$HV" --elements="$T/p4.csv" "$T/p13.vtu" > /dev/null
if grep -q '<DataArray type="UInt8" Name="types"' "$T/p13.vtu" && [ "$(cut -d, -f1-5,7 "$T/p1.csv")" = "$(cut -d, -f1-5,7 "$T/p4.csv")" ]; then ok
else ko "$P13 written back as .vtu: other verdicts"; fi
# wedges written as .vtu (VTK's point order) and as .msh (Gmsh's): the same
# verdict and status for every cell (tools/make_vtk_testdata.py)
for f in tests/data/vtk/pair-*.vtu; do
  "$HV" --elements="$T/pv.csv" "$f" > /dev/null; "$HV" --elements="$T/pm.csv" "${f%.vtu}.msh" > /dev/null
  if [ "$(cut -d, -f3,7 "$T/pv.csv")" = "$(cut -d, -f3,7 "$T/pm.csv")" ] && [ "$(wc -l < "$T/pv.csv")" -gt 5 ]; then ok
  else ko "$f and ${f%.vtu}.msh: verdicts differ"; fi
done
# hostile VTK files (tests/data/bad/vtk_errors.txt, below) again in 2 GB of
# address space: claimed counts never size an allocation (skipped where the
# tool cannot start so, as under ASan)
if (ulimit -v 2000000 && "$HV" --version) > /dev/null 2>&1; then
  while IFS='	' read -r f want; do
    case "$f" in "#"*|"") continue;; esac
    (ulimit -v 2000000; timeout 60 "$HV" "tests/data/bad/$f") > /dev/null 2> "$T/err"; rc=$?
    case "$zlib:$f" in 0:*zlib*) want="built without zlib";; esac
    if [ $rc = 3 ] && grep -qF -- "$want" "$T/err"; then ok; else ko "bad VTK $f in 2 GB: exit $rc, $(head -c 300 "$T/err")"; fi
  done < tests/data/bad/vtk_errors.txt
else
  echo "note: $HV does not start under ulimit -v, VTK memory bounds not checked"
fi

# MFEM NURBS meshes: every span valid (cross-checked in tests/test_nurbs.c by
# Cox-de Boor sampling), rows named patch:i:j[:k]
if [ -d "$REAL" ]; then
  for spec in "mfem-square-disc-nurbs.mesh 4" "mfem-square-disc-nurbs-patch.mesh 9" "mfem-beam-quad-nurbs.mesh 8" \
              "mfem-beam-hex-nurbs.mesh 8" "mfem-3patch-nurbs.mesh 3" "mfem-plus-nurbs.mesh 5"; do
    set -- $spec
    "$HV" --json --elements="$T/n.csv" "$REAL/$1" > "$T/n.json"; rc=$?
    if [ $rc = 0 ] && [ "$(field valid "$T/n.json")" = "$2" ] && [ "$(field elements "$T/n.json")" = "$2" ]; then ok; else ko "$1: exit $rc, $(cat "$T/n.json")"; fi
    if sed -n 2p "$T/n.csv" | grep -q "^patch:1:0:0"; then ok; else ko "$1: CSV ids: $(sed -n 2p "$T/n.csv")"; fi
  done
fi
if [ -d "$REAL" ]; then
  "$HV" -j 1 --elements="$T/a.csv" "$REAL/mfem-square-disc-nurbs-patch.mesh" > /dev/null
  "$HV" -j 2 --elements="$T/b.csv" "$REAL/mfem-square-disc-nurbs-patch.mesh" > /dev/null
  if cmp -s "$T/a.csv" "$T/b.csv"; then ok; else ko "NURBS CSV differs between -j 1 and -j 2"; fi
fi
# MFEM NURBS v1.1 (spacing sections read, not used); NC-patch meshes
# (tools/make_mfem_ncnurbs_testdata.py, MFEM's numbering; ../shared's two in
# real_expected.txt): counts, and the witnesses of the moved control point
"$HV" --json tests/data/mfem-v11-spacing.mesh > "$T/n.json"; rc=$?
if [ $rc = 0 ] && [ "$(field valid "$T/n.json")" = 2 ]; then ok; else ko "mfem-v11-spacing.mesh: exit $rc, $(cat "$T/n.json")"; fi
for spec in "nc2d 12 0" "nc2d-b 12 0" "nc3d 16 0" "nc3d-b 16 0" "nc3d-p1 8 0" "bad2d 10 2"; do
  set -- $spec
  check_counts "tests/data/mfemnc/$1.mesh" "$2" "$3" 0
done
"$HV" --elements="$T/n.csv" tests/data/mfemnc/bad2d.mesh > /dev/null
if [ "$(grep -c '^patch:1:0:[01],nurbs2x2,invalid,.*,0.25 0.7 0 :' "$T/n.csv")" = 2 ]; then ok; else ko "bad2d witnesses: $(grep invalid "$T/n.csv")"; fi
"$HV" tests/data/bad/mfem-bad-knots.mesh > /dev/null 2> "$T/err"; rc=$?
if [ $rc = 3 ] && grep -q "mfem-bad-knots.mesh:34: " "$T/err"; then ok; else ko "bad MFEM file: exit $rc, $(cat "$T/err")"; fi

# the same verdicts whatever the arithmetic mode and the thread count
gmp=1; "$HV" --version | grep -q "no GMP" && gmp=0
exo=1; "$HV" --version | grep -q "no Exodus" && exo=0

# Exodus II (tools/make_exodus_testdata.c, written by the Exodus library from
# the perturbed .msh meshes: the same counts; ../shared/corpus's libMesh and
# MFEM files, permutations checked against VTK's reader on the _derived .vtu).
# Without Exodus (make EXODUS=0) a netCDF file is refused, saying so.
if [ $exo = 1 ]; then
  while read -r f v i s; do
    case "$f" in "#"*|"") continue;; esac
    case "$f" in ../*) [ -d "$CORPUS" ] || continue;; esac
    check_counts "tests/data/exodus/$f" "$v" "$i" "$s"
  done < tests/data/exodus/expected.txt
  "$HV" --json tests/data/exodus/mixed-blocks.e > "$T/x.json"
  # (its PYRAMID13 is certified: Gmsh's 13-node pyramid, Bedrosian's element)
  if grep -q '"skipped_exodus_types": {"SHELL": {"lower_dimension": 3, "unsupported": 0}, "BEAM": {"lower_dimension": 2, "unsupported": 0}, "TETRA14": {"lower_dimension": 0, "unsupported": 4}}' "$T/x.json" &&
     grep -q '"pyr13": {"gmsh_type": 19, "valid": 0, "invalid": 1, "undecided": 0}' "$T/x.json"; then ok
  else ko "mixed-blocks.e: $(grep -o '"skipped_exodus_types": {[^]]*' "$T/x.json" | head -c 300)"; fi
  "$HV" --elements="$T/x.csv" tests/data/exodus/mixed-blocks.e > /dev/null
  if [ "$(sed -n '2p;17p' "$T/x.csv" | cut -d, -f1-2 | tr '\n' ' ')" = "1000,hex27 1126,hex20 " ]; then ok; else ko "mixed-blocks.e ids: $(sed -n '2p;17p' "$T/x.csv")"; fi
  "$HV" --json - < tests/data/exodus/cube-hex27.e > "$T/x.json"; rc=$?
  if [ $rc = 1 ] && [ "$(field valid "$T/x.json")" = 3 ] && [ -z "$(ls "${TMPDIR:-/tmp}" | grep hovalid-exo-)" ]; then ok; else ko "Exodus on stdin: exit $rc"; fi
  # NaN / infinite coordinates: the elements on them undecided (nonfinite), the others certified
  for f in ok-exo-nan.e ok-exo-inf.e; do
    "$HV" --json "tests/data/bad/$f" > "$T/n.json"; rc=$?
    if [ $rc = 2 ] && [ "$(field nonfinite "$T/n.json")" = 1 ] && [ "$(field valid "$T/n.json")" = 1 ]; then ok; else ko "$f: exit $rc, $(head -c 300 "$T/n.json")"; fi
  done
  if (ulimit -v 2000000 && "$HV" --version) > /dev/null 2>&1; then
    for f in exo-huge-nodes.e exo-huge-elems.e exo-name-length.e exo-attr-length.e; do
      (ulimit -v 2000000; timeout 60 "$HV" "tests/data/bad/$f") > /dev/null 2> "$T/err"; rc=$?
      if [ $rc = 3 ] && grep -qF "$(grep "^$f	" tests/data/bad/exodus_errors.txt | cut -f2)" "$T/err"; then ok; else ko "$f under ulimit -v: exit $rc, $(head -c 200 "$T/err")"; fi
    done
  fi
else
  "$HV" tests/data/exodus/cube-hex27.e > "$T/out" 2> "$T/err"; rc=$?
  if [ $rc = 3 ] && grep -qF "cube-hex27.e: this looks like a netCDF file (Exodus II?), but hovalid was built without Exodus support (make EXODUS=1 with libexodusii-dev)" "$T/err" && [ ! -s "$T/out" ]; then ok
  else ko "Exodus file without Exodus support: exit $rc, $(cat "$T/err")"; fi
fi

# MFEM NURBS (tools/make_bad_mfem.py): homogeneous control points are
# certified as written: the collinear patch has J(0,0) = 0 (invalid), one ulp
# more is valid (without GMP: never the wrong verdict); CRLF reads the same; a
# weight of 1e-300 gives no impossible bound; reading and extraction in linear
# time (before: 67 s and 19 s); hostile sizes end with file:line under ulimit -v
for spec in "mfem-homog-collinear.mesh 0 1" "mfem-homog-ulp.mesh 1 0" "mfem-homog-ulp-crlf.mesh 1 0"; do
  set -- $spec
  for mode in auto always; do
    [ $gmp = 0 ] && [ $mode = always ] && continue
    "$HV" --json --exact=$mode "tests/data/$1" > "$T/h.json"
    gv=$(field valid "$T/h.json"); gi=$(field invalid "$T/h.json")
    if [ $gmp = 1 ] && [ "$gv $gi" = "$2 $3" ]; then ok
    elif [ $gmp = 0 ] && { [ "$3" = 0 ] || [ "$gv" = 0 ]; } && { [ "$2" = 0 ] || [ "$gi" = 0 ]; }; then ok
    else ko "$1 --exact=$mode: valid $gv invalid $gi, expected $2 $3"; fi
  done
done
for mode in auto always never; do
  [ $gmp = 0 ] && [ $mode = always ] && continue
  "$HV" --exact=$mode tests/data/mfem-tiny-weight.mesh > "$T/tw" 2>&1; rc=$?
  if [ $rc = 0 ] && ! grep -q "in \[inf" "$T/tw"; then ok; else ko "1e-300 weight --exact=$mode: exit $rc, $(grep global "$T/tw")"; fi
done
if command -v python3 > /dev/null; then
  python3 tools/make_bad_mfem.py --grid 65 "$T/grid.mesh"
  timeout 10 "$HV" --json "$T/grid.mesh" > "$T/g.json"; rc=$?
  if [ $rc = 0 ] && [ "$(field valid "$T/g.json")" = 4225 ]; then ok; else ko "65 x 65 topology grid: exit $rc (timeout 10 s)"; fi
  # 3D topology form (edge and face interiors, hash tables): 16^3 triquadratic
  # hexahedra certified, and 30^3 read up to the last element in linear time
  python3 tools/make_bad_mfem.py --grid3 16 "$T/grid3.mesh"
  timeout 60 "$HV" --json "$T/grid3.mesh" > "$T/g.json"; rc=$?
  if [ $rc = 0 ] && [ "$(field valid "$T/g.json")" = 4096 ]; then ok; else ko "16^3 topology grid: exit $rc (timeout 60 s)"; fi
  python3 tools/make_bad_mfem.py --grid3 30 "$T/grid3b.mesh" bad
  timeout 10 "$HV" "$T/grid3b.mesh" > "$T/out" 2> "$T/err"; rc=$?
  if [ $rc = 3 ] && grep -q "grid3b.mesh:27007: element 26999: vertex 99999999 does not exist" "$T/err" && [ ! -s "$T/out" ]; then ok
  else ko "30^3 topology grid, bad last element: exit $rc (timeout 10 s), $(head -c 300 "$T/err")"; fi
  # NC-patch: 5000 master edges (2 MB) in linear time (0.1 s here)
  python3 tools/make_bad_mfem.py --ncgrid 5000 "$T/ncgrid.mesh"
  timeout 10 "$HV" --json "$T/ncgrid.mesh" > "$T/g.json"; rc=$?
  if [ $rc = 0 ] && [ "$(field valid "$T/g.json")" = 20000 ]; then ok; else ko "NC-patch grid of 5000 blocks: exit $rc (timeout 10 s)"; fi
  python3 tools/make_bad_mfem.py --long 20000 "$T/long.mesh"
  timeout 10 "$HV" --json "$T/long.mesh" > "$T/l.json"; rc=$?
  if [ $rc = 0 ] && [ "$(field valid "$T/l.json")" = 19998 ]; then ok; else ko "patch of 19998 spans: exit $rc (timeout 10 s)"; fi
  if ldd "$HV" 2>/dev/null | grep -q libasan; then :; else # ASan reserves more than any ulimit -v
    python3 tools/make_bad_mfem.py --big "$T"
    for spec in "mfem-big-patch.mesh:27: 1000000000000000 control points claimed" $(cut -f1 tests/data/bad/mfem_errors.txt | grep -v "^#"); do
      f=${spec%%:*}; [ -f "$T/$f" ] && path="$T/$f" || path="tests/data/bad/$f"
      want=${spec#*:}; [ "$want" = "$spec" ] && want=$(grep "^$f	" tests/data/bad/mfem_errors.txt | cut -f2 | sed "s/^$f://")
      (ulimit -v 2000000; "$HV" "$path" > /dev/null 2> "$T/err"); rc=$?
      if [ $rc = 3 ] && grep -qF -- "$f:$want" "$T/err"; then ok; else ko "$f under ulimit -v 2000000: exit $rc, $(head -c 300 "$T/err")"; fi
    done
  fi
else
  echo "note: python3 not found, MFEM timing and memory checks skipped"
fi
for f in tests/data/box-tet10-perturbed.msh tests/data/disk-tri10-perturbed.msh tests/data/cube-hex27-perturbed.msh \
         tests/data/order5/*.msh tests/data/prism3/*.msh; do
  "$HV" -j 1 --elements="$T/a.csv" "$f" > /dev/null
  "$HV" -j 2 --elements="$T/b.csv" "$f" > /dev/null
  if cmp -s "$T/a.csv" "$T/b.csv"; then ok; else ko "$f: CSV differs between -j 1 and -j 2"; fi
  if [ $gmp = 1 ]; then
    "$HV" --exact=always --elements="$T/c.csv" "$f" > /dev/null
    cut -d, -f1-3,7 "$T/a.csv" > "$T/a3"; cut -d, -f1-3,7 "$T/c.csv" > "$T/c3"
    if cmp -s "$T/a3" "$T/c3"; then ok; else ko "$f: verdicts or statuses differ between --exact=auto and always"; fi
    # hex125s decide in double (certify.c loop_d's escalation rule; all 8 went to GMP before it)
    case $f in *hex125*)
      if [ "$(cut -d, -f9 "$T/a.csv" | sed 1d | sort -u)" = 0 ]; then ok; else ko "$f: hex125 elements went to exact arithmetic"; fi;;
    esac
  else
    "$HV" --exact=always "$f" > /dev/null 2>&1; rc=$?
    if [ $rc = 3 ]; then ok; else ko "--exact=always without GMP: exit $rc, expected 3"; fi
  fi
done

# CSV: header, one row per certified element, ids are Gmsh tags, witness for invalid rows
f=tests/data/box-tet10-perturbed.msh
"$HV" --elements="$T/e.csv" "$f" > /dev/null
if [ "$(head -1 "$T/e.csv" | cut -d, -f1-6)" = "element,type,verdict,jmin_lower,jmin_upper,witness" ]; then ok; else ko "CSV header"; fi
rows=$(($(wc -l < "$T/e.csv") - 1))
if [ "$rows" = 184 ]; then ok; else ko "CSV rows: $rows, expected 184"; fi
bad=$(awk -F, 'NR > 1 && $3 == "invalid" && $6 == "" {n++} NR > 1 && $3 == "valid" && $4 <= 0 {n++} END {print n + 0}' "$T/e.csv")
if [ "$bad" = 0 ]; then ok; else ko "CSV: $bad rows without witness or with lower <= 0 for valid"; fi
if awk -F, 'NR > 1 && $2 != "tet10" {exit 1}' "$T/e.csv"; then ok; else ko "CSV type column"; fi

# CSV numbers: the shortest digits that read back (those of Python's repr) in
# printf %.17g's layout; rows formatted in parallel chunks (20 000 P2 triangles,
# 3 % invalid: witnesses): the same bytes for -j 1, 2 and 3
if command -v python3 > /dev/null; then
  python3 tools/bench_csv.py --make-mesh 20000 "$T/p2.msh" > /dev/null
  for j in 1 2 3; do "$HV" -j $j --elements="$T/p$j.csv" "$T/p2.msh" > /dev/null; done
  if cmp -s "$T/p1.csv" "$T/p2.csv" && cmp -s "$T/p1.csv" "$T/p3.csv" && [ "$(wc -l < "$T/p1.csv")" = 20001 ]; then ok
  else ko "20 000 rows: CSV differs between -j 1, 2 and 3 (or not 20 001 lines)"; fi
  "$HV" --elements="$T/nf.csv" tests/data/bad/nonfinite.msh > /dev/null
  "$HV" --elements="$T/nu.csv" "$REAL/mfem-square-disc-nurbs-patch.mesh" > /dev/null 2>&1
  msg=$(python3 - "$T/p1.csv" "$T/e.csv" "$T/nf.csv" "$T/nu.csv" <<'EOF'
import csv, math, sys
def layout(x):  # repr's digits in %.17g's layout: fixed for exponents -4..16
    if math.isinf(x) or x == 0:
        return ("-" if math.copysign(1, x) < 0 else "") + ("inf" if math.isinf(x) else "0")
    r = repr(abs(x))
    m, e = (r.split("e") + ["0"])[:2]
    ip, fp = (m.split(".") + [""])[:2]
    d = (ip + fp).lstrip("0")
    X = int(e) + len(ip) - 1 - (len(ip + fp) - len((ip + fp).lstrip("0")))
    d = d.rstrip("0")
    s = "-" if x < 0 else ""
    if X < -4 or X >= 17:
        return s + d[0] + ("." + d[1:] if len(d) > 1 else "") + "e%s%02d" % ("-" if X < 0 else "+", abs(X))
    if X < 0:
        return s + "0." + "0" * (-X - 1) + d
    if len(d) <= X + 1:
        return s + d + "0" * (X + 1 - len(d))
    return s + d[:X + 1] + "." + d[X + 1:]
n = 0
for path in sys.argv[1:]:
    try:
        rows = list(csv.reader(open(path)))
    except OSError:
        continue
    for row in rows[1:]:
        for t in row[3:5] + row[5].replace(" : ", " ").split():
            if t != layout(float(t)):
                print("%s: %s is not %s" % (path, t, layout(float(t))))
                sys.exit()
            n += 1
print(n)
EOF
)
  if [ "$msg" -gt 40000 ] 2> /dev/null; then ok; else ko "CSV numbers not shortest in %.17g layout: $msg"; fi
fi

# a reversed element is flagged as such
"$HV" --elements="$T/r.csv" tests/data/bad/reversed-v22.msh > /dev/null; rc=$?
if [ $rc = 1 ] && grep -q ",invalid,.*,reversed," "$T/r.csv"; then ok; else ko "reversed element (rc $rc)"; fi

# non-finite coordinates: undecided (exit 2), never valid
"$HV" --json tests/data/bad/nonfinite.msh > "$T/n.json"; rc=$?
if [ $rc = 2 ] && [ "$(field nonfinite "$T/n.json")" = 1 ]; then ok; else ko "non-finite input (rc $rc)"; fi

# bad usage and unreadable input: exit 3 with a message naming file and line
for args in "--bogus x.msh" "" "--exact=sometimes x.msh" "-j 0 x.msh" "--budget=0 x.msh" "no-such-file.msh"; do
  # shellcheck disable=SC2086
  "$HV" $args > /dev/null 2> "$T/err"; rc=$?
  if [ $rc = 3 ] && [ -s "$T/err" ]; then ok; else ko "'hovalid $args': exit $rc, stderr '$(cat "$T/err")'"; fi
done
"$HV" tests/data/bad/nonnumeric.msh > /dev/null 2> "$T/err"; rc=$?
if [ $rc = 3 ] && grep -q "nonnumeric.msh:9: " "$T/err"; then ok; else ko "malformed file message: $(cat "$T/err")"; fi
"$HV" --help | grep -q "Exit status" && ok || ko "--help"

# input by content: stdin as '-', FIFOs and directories refused without
# blocking, other formats named (never a message about .msh syntax)
"$HV" --json - < tests/data/box-tet10-v41-bin.msh > "$T/s.json"; rc=$?
if [ $rc = 0 ] && [ "$(field valid "$T/s.json")" = 184 ]; then ok; else ko "stdin: exit $rc"; fi
mkfifo "$T/fifo" 2>/dev/null && {
  timeout 10 "$HV" "$T/fifo" > /dev/null 2> "$T/err"; rc=$?
  if [ $rc = 3 ] && grep -q "fifo: cannot read: a FIFO" "$T/err"; then ok; else ko "FIFO: exit $rc, $(cat "$T/err")"; fi
}
"$HV" "$T" > /dev/null 2> "$T/err"; rc=$?
if [ $rc = 3 ] && grep -q "a directory" "$T/err"; then ok; else ko "directory: exit $rc, $(cat "$T/err")"; fi
for spec in "CDF\001:a netCDF file" "\211HDF\r\n\032\n:an HDF5 file" \
            "\037\213:a gzip" "<?xml version=\"1.0\"?><Other/>:an XML file"; do
  printf "${spec%%:*}\nrest\n" > "$T/other"
  "$HV" "$T/other" > /dev/null 2> "$T/err"; rc=$?
  if [ $rc = 3 ] && grep -q "other: this looks like ${spec#*:}" "$T/err"; then ok; else ko "format '${spec#*:}': exit $rc, $(cat "$T/err")"; fi
done

# CGNS (tests/data/cgns/, tools/make_cgns_testdata.c): the counts of the .msh
# files they were written from; skipped CGNS types and structured zones by
# name; CSV ids are CGNS element numbers, zone by zone; standard input; a
# NaN coordinate is non-finite input.  A build without CGNS (make CGNS=0)
# says so for CGNS files and reads nothing.
cgns=1; "$HV" tests/data/bad/ok-cgns.cgns 2>&1 | grep -q "built without CGNS support" && cgns=0
if [ $cgns = 1 ]; then
  for spec in "box-tet10 54 130 200" "cube-hex27 3 5 56" "cube-hex27-adf 3 5 56" "slab-prism18 7 21 76" "square-quad9 7 14 20" \
              "disk-tri10 30 34 17" "families-3d 20 20 0" "hex64 1 1 0" "two-zones 10 26 132" "mixed 54 130 165" \
              "structured 3 5 57"; do
    set -- $spec
    check_counts "tests/data/cgns/$1.cgns" "$2" "$3" "$4"
  done
  "$HV" --json tests/data/cgns/mixed.cgns > "$T/c.json"
  if grep -qF '"skipped_cgns_types": {"PYRA_13": 1, "NGON_n": 2, "NFACE_n": 1, "TRI_9": 3, "TETRA_16": 2}' "$T/c.json"; then ok
  else ko "mixed.cgns: $(grep -o '"skipped_cgns_types": {[^}]*' "$T/c.json")"; fi
  "$HV" tests/data/cgns/structured.cgns | grep -q "skipped CGNS structured zone: 1 (structured zones are not read)" && ok || ko "structured zone not reported"
  "$HV" --elements="$T/z.csv" tests/data/cgns/two-zones.cgns > /dev/null
  if [ "$(cut -d, -f1 "$T/z.csv" | sed -n '2p;10p')" = "1
1" ] && [ "$(wc -l < "$T/z.csv")" = 37 ]; then ok; else ko "two-zones.cgns CSV ids: $(cut -d, -f1 "$T/z.csv" | head -12 | tr '\n' ' ')"; fi
  "$HV" - < tests/data/cgns/hex64.cgns > "$T/s.out"; rc=$?
  if [ $rc = 1 ] && grep -q "hex64    (gmsh 92): 1 valid, 1 invalid" "$T/s.out"; then ok; else ko "CGNS on standard input: exit $rc"; fi
  "$HV" --json tests/data/bad/ok-cgns-nan.cgns > "$T/n.json"; rc=$?
  if [ $rc = 1 ] && [ "$(field nonfinite "$T/n.json")" = 1 ]; then ok; else ko "ok-cgns-nan.cgns: exit $rc, $(cat "$T/n.json")"; fi
  # a link into another file that is a FIFO: the CGNS library opened it and
  # waited forever; hovalid refuses links into other files before it reads
  mkdir -p "$T/lnk" && cp tests/data/bad/cgns-link-hdf5.cgns tests/data/bad/cgns-link-adf.cgns "$T/lnk/" &&
  mkfifo "$T/lnk/cgns-link-target.cgns" 2>/dev/null && for f in cgns-link-hdf5.cgns cgns-link-adf.cgns; do
    hva=$(cd "$(dirname "$HV")" && pwd)/$(basename "$HV")
    (cd "$T/lnk" && timeout 20 "$hva" "$f") > /dev/null 2> "$T/err"; rc=$?
    if [ $rc = 3 ] && grep -q "$f: the CGNS node /Base/Zone/GridCoordinates is a link to another file" "$T/err"; then ok
    else ko "CGNS link to a FIFO ($f): exit $rc, $(head -c 300 "$T/err")"; fi
  done
  # the hostile files again in 2 GB of address space (not under ASan)
  if ! grep -q __asan_init "$HV" 2>/dev/null; then
    while IFS='	' read -r f want; do
      (ulimit -v 2000000; timeout 60 "$HV" "tests/data/bad/$f") > /dev/null 2> "$T/err"; rc=$?
      if [ $rc = 3 ] && grep -qF -- "$want" "$T/err"; then ok; else ko "bad CGNS $f in 2 GB: exit $rc, $(head -c 300 "$T/err")"; fi
    done < tests/data/bad/cgns_errors.txt
  fi
else
  "$HV" tests/data/cgns/hex64.cgns > "$T/out" 2> "$T/err"; rc=$?
  if [ $rc = 3 ] && grep -q "hex64.cgns: a CGNS file, but hovalid was built without CGNS support" "$T/err" && [ ! -s "$T/out" ]; then ok
  else ko "CGNS file without CGNS support: exit $rc, $(cat "$T/err")"; fi
fi

# Medit (tests/data/medit/, tools/make_medit_testdata.py): the counts of the
# .msh files they were written from, every version, both byte orders, the
# files' own Ordering keywords; skipped keywords by name; ids by position; the
# hostile files (tests/data/bad/medit_errors.txt, below) again in 2 GB of
# address space; HOHQMesh/HORSES3D .mesh files (../shared, skipped when absent)
# are not Medit files and are named so.
for f in tests/data/medit/box-tet10-*; do check_counts "$f" 54 130 192; done
for spec in "cube-hex27-v2.mesh 3 5 48" "cube-hex27-v4-le.meshb 3 5 48" "disk-tri10-v2.mesh 30 34 16" \
            "disk-tri10-ordering-v3-le.meshb 30 34 16" "disk-tri10-bezier.mesh 64 0 16" "slab-prism18-v3-be.meshb 7 21 68" \
            "slab-prism18-ordering.mesh 7 21 68" "square-quad9-ordering-v3-le.meshb 7 14 16" "square-quad9-v2.mesh 7 14 16"; do
  set -- $spec
  check_counts "tests/data/medit/$1" "$2" "$3" "$4"
done
# nan / inf coordinates in Medit files: values, their element undecided (non-finite)
for f in ok-medit-nan.mesh ok-medit-b-nan.meshb ok-medit-b-inf-v1.meshb; do
  "$HV" --json "tests/data/bad/$f" > "$T/n.json"; rc=$?
  if [ $rc = 2 ] && [ "$(field nonfinite "$T/n.json")" = 1 ]; then ok; else ko "$f: exit $rc, $(head -c 300 "$T/n.json")"; fi
done
# written by Gmsh's and meshio's Medit writers (tools/medit_real_writers.py): the .msh's counts
while read -r f v i; do
  case "$f" in "#"*|"") continue;; esac
  "$HV" --json "tests/data/medit/real/$f" > "$T/r.json"
  if [ "$(field valid "$T/r.json") $(field invalid "$T/r.json") $(field undecided "$T/r.json")" = "$v $i 0" ]; then ok
  else ko "medit/real/$f: valid $(field valid "$T/r.json") invalid $(field invalid "$T/r.json"), expected $v $i"; fi
done < tests/data/medit/real/expected.txt
printf 'MeshVersionFormatted 2\nDimension 3\nVertices\n27\n' > "$T/hq.mesh"
for i in $(seq 0 26); do echo "$((i % 3)) $((i / 3 % 3)) $((i / 9)) 0" >> "$T/hq.mesh"; done
printf "Tetrahedra\n1\n1 2 4 10 0\nHexahedraQ2\n1\n$(seq -s ' ' 1 27) 0\nTetrahedra\n1\n1 4 2 10 0\nEnd\n" >> "$T/hq.mesh"
"$HV" --elements="$T/hq.csv" "$T/hq.mesh" > "$T/hq.out"; rc=$?
if [ $rc = 1 ] && grep -q "skipped Medit HexahedraQ2: 1 (no node order known" "$T/hq.out" && [ "$(cut -d, -f1 "$T/hq.csv" | tail -n +2 | tr '\n' ' ')" = "1 3 " ]; then ok
else ko "Medit HexahedraQ2 without Ordering: exit $rc, $(cat "$T/hq.out"), ids $(cut -d, -f1 "$T/hq.csv" | tr '\n' ' ')"; fi
"$HV" --json "$T/hq.mesh" | grep -q '"skipped_medit_types": {"HexahedraQ2": 1}' && ok || ko "Medit skipped types in --json"
# PrismsP3 / P4 without their Ordering (tools/make_medit_prism3_testdata.py): skipped, by keyword
medit_no_ordering() {
  "$HV" "tests/data/medit/cyl-$1-no-ordering.mesh" > "$T/po.out"; rc=$?
  if [ $rc = 0 ] && grep -q "skipped Medit $2: $3 (no node order known" "$T/po.out"; then ok
  else ko "Medit $2 without Ordering: exit $rc, $(cat "$T/po.out")"; fi
}
medit_no_ordering prism40 PrismsP3 50
medit_no_ordering prism75 PrismsP4 30
if (ulimit -v 2000000 && "$HV" --version) > /dev/null 2>&1; then
  while IFS='	' read -r f want; do
    case "$f" in "#"*|"") continue;; esac
    (ulimit -v 2000000; timeout 60 "$HV" "tests/data/bad/$f") > /dev/null 2> "$T/err"; rc=$?
    if [ $rc = 3 ] && grep -qF -- "$want" "$T/err"; then ok; else ko "bad Medit $f in 2 GB: exit $rc, $(head -c 300 "$T/err")"; fi
  done < tests/data/bad/medit_errors.txt
fi
for f in ../shared/corpus/hohqmesh/RotatedEllipseWithSubregions.mesh ../shared/corpus/horses3d/BoxAroundCircle3D_extended_pol3.mesh; do
  [ -f "$f" ] || continue
  "$HV" "$f" > "$T/out" 2> "$T/err"; rc=$?
  if [ $rc = 3 ] && grep -q "this looks like a file of unknown format" "$T/err" && [ ! -s "$T/out" ]; then ok; else ko "$f: exit $rc, $(head -c 200 "$T/err")"; fi
done

# hostile and broken inputs: tests/data/bad/*_errors.txt list, one per line,
# "FILE<TAB>text the message must contain"; each must end with that message on
# stderr and exit 3 within 60 s, print nothing on stdout and write no CSV
for tab in tests/data/bad/*_errors.txt; do
  [ -f "$tab" ] || continue
  case "$tab" in *exodus_errors.txt) [ $exo = 1 ] || continue;; esac
  while IFS='	' read -r f want; do
    case "$f" in "#"*|"") continue;; esac
    rm -f "$T/bad.csv"
    timeout 60 "$HV" --elements="$T/bad.csv" "tests/data/bad/$f" > "$T/out" 2> "$T/err"; rc=$?
    # without CGNS support, the CGNS files all say so (or, cut before the CGNS
    # root, that they are HDF5 files)
    case "$cgns:$tab" in 0:*cgns_errors.txt) grep -q "built without CGNS support\|looks like an HDF5 file" "$T/err" && want="$f: ";; esac
    case "$zlib:$tab:$f" in 0:*vtk_errors.txt:*zlib*) want="built without zlib";; esac
    if [ $rc = 3 ] && grep -qF -- "$want" "$T/err" && [ ! -s "$T/out" ] && [ ! -e "$T/bad.csv" ]; then ok
    else ko "bad input $f: exit $rc, stderr '$(head -c 300 "$T/err")', expected '$want'$([ -e "$T/bad.csv" ] && echo ', CSV written')"; fi
  done < "$tab"
done

# Gmsh types of more than 128 nodes (hexahedra of 216, 1000) beside tets and a
# hex125: read, skipped and counted by type (tools/make_bad_msh.py); the hex125
# (the first 125 nodes of a 1000-node hex's list) is certified, tangled:
# file valid skipped n1000
for spec in "sk-v22-big-types.msh 1 2 1" "sk-v22b-big-types.msh 1 1 1" "sk-v41b-big-types.msh 2 2 2" \
            "sk-v41b-big-types-be.msh 2 2 2"; do
  set -- $spec
  check_counts "tests/data/bad/$1" "$2" 1 "$3"
  "$HV" --json "tests/data/bad/$1" > "$T/sk.json"
  if grep -q "\"98\": {\"name\": \"Hexahedron 1000\", \"lower_dimension\": 0, \"unsupported\": $4," "$T/sk.json" &&
     ! grep -q '"93": {"name": "Hexahedron 125"' "$T/sk.json"; then ok
  else ko "$1: skipped_types $(grep -o '"skipped_types": {[^]]*' "$T/sk.json" | head -c 300)"; fi
done

# .msh claims the data cannot hold, in 2-16 MB files made here: file:line and
# exit 3 in a 2 GB address space, not "out of memory" (they asked for 2.1-2.2 GB:
# 120-node elements on empty lines, on lines of blanks, on lines of 3 fields).
# Not for ASan builds, whose shadow memory needs more address space.
if ! grep -q __asan_init "$HV" 2>/dev/null; then
  H='$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 4 1 4\n3 1 0 4\n1\n2\n3\n4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n$EndNodes\n'
  H="$H"'$Elements\n1 2200000 1 2200000\n3 1 72 2200000\n'
  { printf "$H"; head -c 2200000 /dev/zero | tr '\0' '\n'; printf '$EndElements\n'; } > "$T/m1.msh"
  { printf "$H"; yes '  ' | head -n 2200000; printf '$EndElements\n'; } > "$T/m2.msh"
  { printf '$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n$EndNodes\n'
    printf '$Elements\n2300000\n'; yes '1 72 0' | head -n 2300000; printf '$EndElements\n'; } > "$T/m3.msh"
  H='$MeshFormat\n4 0 8\n$EndMeshFormat\n$Nodes\n1 4\n1 3 0 4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n$EndNodes\n'
  H="$H"'$Elements\n1 2200000\n1 3 72 2200000\n'
  { printf "$H"; head -c 2200000 /dev/zero | tr '\0' '\n'; printf '$EndElements\n'; } > "$T/m4.msh" # MSH 4.0
  { printf "$H"; yes '  ' | head -n 2200000; printf '$EndElements\n'; } > "$T/m5.msh"
  for spec in "m1.msh:17: elements: 2200000 announced" "m2.msh:2200019: section ended early" \
              "m3.msh:2300013: section ended early" "m4.msh:13: elements: 2200000 announced" \
              "m5.msh:2200015: section ended early"; do
    f=${spec%%:*}
    (ulimit -v 2000000; timeout 60 "$HV" "$T/$f" > "$T/out" 2> "$T/err"); rc=$?
    if [ $rc = 3 ] && grep -qF "$spec" "$T/err" && [ ! -s "$T/out" ]; then ok; else ko "memory bound $f: exit $rc, $(head -c 200 "$T/err")"; fi
  done
  rm -f "$T"/m?.msh
fi

# MFEM meshes (src/io/mfem_mesh.c; tests/data/mfem made by MFEM itself, see
# tests/test_io_mfem_mesh.c): read, not refused as another format; summary,
# skipped counts and CSV (tags are MFEM's 0-based element numbers)
printf 'MFEM mesh v1.0\nrest\n' > "$T/m.mesh"
"$HV" "$T/m.mesh" > /dev/null 2> "$T/err"; rc=$?
if [ $rc = 3 ] && grep -q "m.mesh:2: expected 'dimension', found 'rest'" "$T/err"; then ok; else ko "MFEM mesh header: exit $rc, $(cat "$T/err")"; fi
for spec in "hex-p2-bad.mesh 5 3 0" "tet-p3-cubic.mesh 6 0 0" "quad-periodic-l2.mesh 9 0 0" "tri-p3-gl.mesh 8 0 0" "tri-p4-gl-bad.mesh 11 7 0" "quad-p3-cgl.mesh 4 0 0" \
            "mixed-3d-p2.mesh 9 0 0" "tri-straight.mesh 17 1 0" \
            "pyr-tet-h1pos-p1.mesh 2 0 0" "pyr-tet-h1pos-p2.mesh 2 0 0" "pyr-tet-h1pos-p3.mesh 2 0 0" "pyr-tet-h1pos-p4.mesh 2 0 0" "pyr-tet-h1-p2.mesh 2 0 0" \
            "pyr-tet-h1-p3.mesh 2 0 0" "hex-pyr-p2-pos.mesh 7 0 0" "hex-pyr-p3-pos.mesh 7 0 0" "hex-pyr-p3-u.mesh 7 0 0" \
            "hex-pyr-p3-gl.mesh 7 0 0" "hex-pyr-p4-u.mesh 7 0 0" "hex-pyr-p4-gl.mesh 7 0 0" "pyr-tet-h1-p4.mesh 2 0 0" \
            "hex-pyr-p5-u.mesh 0 0 7" "hex-pyr-p3-cgl.mesh 7 0 0"; do
  set -- $spec
  check_counts "tests/data/mfem/$1" "$2" "$3" "$4"
done
"$HV" --elements="$T/m.csv" tests/data/mfem/tri-p2-bad.mesh > "$T/out"; rc=$?
if [ $rc = 1 ] && grep -q "tri6     (gmsh  9): 10 valid, 8 invalid, 0 undecided" "$T/out" &&
   [ "$(sed -n 2p "$T/m.csv" | cut -d, -f1-3)" = "0,tri6,invalid" ] && [ "$(tail -1 "$T/m.csv" | cut -d, -f1)" = 17 ]; then ok
else ko "MFEM summary/CSV: exit $rc, $(head -c 300 "$T/out") / $(head -3 "$T/m.csv")"; fi
# MFEM's non-conforming meshes (tools/make_mfem_nc_testdata.py: MFEM's own
# refinements, counts by MFEM's sampled det J; its --check compares every
# verdict and witness with MFEM): the counts, MFEM's element numbers as tags,
# and the same verdicts with -j 2 and --exact=always
while read -r f v i; do
  case "$f" in "#"*|"") continue;; esac
  check_counts "tests/data/mfem_nc/$f" "$v" "$i" 0
done < tests/data/mfem_nc/expected.txt
for f in tests/data/mfem_nc/quad-p2-bad.mesh tests/data/mfem_nc/hex-p2-bad.mesh tests/data/mfem_nc/tet-p2-bad.mesh \
         tests/data/mfem_nc/prism-p2-bad.mesh tests/data/mfem_nc/tri-p2-bad.mesh; do
  "$HV" --elements="$T/c1.csv" -j 1 "$f" > /dev/null; "$HV" --elements="$T/c2.csv" -j 2 "$f" > /dev/null
  "$HV" --elements="$T/c3.csv" $x13 "$f" > /dev/null
  n=$(grep -c "^E " "${f%.mesh}.expected")
  if [ "$(cut -d, -f1-3,6,7 "$T/c1.csv")" = "$(cut -d, -f1-3,6,7 "$T/c2.csv")" ] &&
     [ "$(cut -d, -f1-3,7 "$T/c1.csv")" = "$(cut -d, -f1-3,7 "$T/c3.csv")" ] &&
     [ "$(tail -1 "$T/c1.csv" | cut -d, -f1)" = $((n - 1)) ] && [ "$(sed -n 2p "$T/c1.csv" | cut -d, -f1)" = 0 ]; then ok
  else ko "$f: -j 1, -j 2 and --exact=always differ, or the tags are not 0..$((n - 1))"; fi
done
# a refinement tree and a vertex_parents chain 10^6 deep (60 MB, made here):
# walked without recursion, in linear time and bounded memory
if command -v python3 > /dev/null 2>&1; then
  python3 tools/make_bad_mfem_nc.py --deep 1000000 "$T/deep.mesh"
  if ldd "$HV" 2>/dev/null | grep -q libasan; then lim=unlimited; else lim=2000000; fi # ASan reserves more than any ulimit -v
  (ulimit -v $lim; timeout 60 "$HV" "$T/deep.mesh" > "$T/out" 2> "$T/err"); rc=$?
  if [ $rc = 3 ] && grep -q "deep.mesh:2000008: element 2000000: a leaf of rank 1" "$T/err" && [ ! -s "$T/out" ]; then ok
  else ko "NC tree 10^6 deep: exit $rc, $(head -c 300 "$T/err")"; fi
  rm -f "$T/deep.mesh"
fi
# MFEM's legacy non-conforming meshes ("MFEM mesh v1.1" with vertex_parents,
# coarse_elements; tools/make_mfem_legacy_testdata.py converts MFEM's NC v1.0
# output and checks MFEM reads the result as the original): the counts by
# MFEM's sampled det J, MFEM's element numbers as tags, the same verdicts with
# -j 2 and --exact=always; a tree and a vertex_parents chain 10^6 deep (54 MB,
# made here) in linear time and bounded memory: refused after both walks, or
# at the first (a cycle)
while read -r f v i; do
  case "$f" in "#"*|"") continue;; esac
  check_counts "tests/data/mfem_legacy/$f" "$v" "$i" 0
done < tests/data/mfem_legacy/expected.txt
check_counts tests/data/mfem_legacy/square4.mesh 4 0 0
# vertex_parents rows in any order (a parent's own parents given later)
"$HV" --elements="$T/c1.csv" tests/data/mfem_legacy/square4.mesh > /dev/null
"$HV" --elements="$T/c2.csv" tests/data/mfem_legacy/square4-vp-reversed.mesh > /dev/null
if [ -s "$T/c1.csv" ] && cmp -s "$T/c1.csv" "$T/c2.csv"; then ok; else ko "legacy vertex_parents reversed: other results"; fi
for f in tests/data/mfem_legacy/quad-p2-bad.mesh tests/data/mfem_legacy/hex-p2-bad.mesh; do
  "$HV" --elements="$T/c1.csv" -j 1 "$f" > /dev/null; "$HV" --elements="$T/c2.csv" -j 2 "$f" > /dev/null
  "$HV" --elements="$T/c3.csv" $x13 "$f" > /dev/null
  n=$(grep -c "^E " "${f%.mesh}.expected")
  if [ "$(cut -d, -f1-3,6,7 "$T/c1.csv")" = "$(cut -d, -f1-3,6,7 "$T/c2.csv")" ] &&
     [ "$(cut -d, -f1-3,7 "$T/c1.csv")" = "$(cut -d, -f1-3,7 "$T/c3.csv")" ] &&
     [ "$(cut -d, -f1 "$T/c1.csv" | sed 1d | tr '\n' ' ')" = "$(seq 0 $((n - 1)) | tr '\n' ' ')" ]; then ok
  else ko "$f: -j 1, -j 2 and --exact=always differ, or the tags are not 0..$((n - 1))"; fi
done
if command -v python3 > /dev/null 2>&1; then
  if ldd "$HV" 2>/dev/null | grep -q libasan; then lim=unlimited; else lim=2000000; fi
  python3 tools/make_bad_mfem_legacy.py --deep 1000000 "$T/deep.mesh"
  (ulimit -v $lim; timeout 60 "$HV" "$T/deep.mesh" > "$T/out" 2> "$T/err"); rc=$?
  if [ $rc = 3 ] && grep -q "deep.mesh: vertex id 1000004: a curved legacy mesh's vertex ids are 0..1000003" "$T/err" &&
     [ ! -s "$T/out" ]; then ok
  else ko "legacy NC tree 10^6 deep: exit $rc, $(head -c 300 "$T/err")"; fi
  python3 tools/make_bad_mfem_legacy.py --deep 1000000 "$T/deep.mesh" bad
  (ulimit -v $lim; timeout 60 "$HV" "$T/deep.mesh" > "$T/out" 2> "$T/err"); rc=$?
  if [ $rc = 3 ] && grep -q "deep.mesh:1000016: vertex_parents: vertex 5 depends on itself (a cycle)" "$T/err" && [ ! -s "$T/out" ]; then ok
  else ko "legacy NC vertex_parents cycle 10^6 long: exit $rc, $(head -c 300 "$T/err")"; fi
  rm -f "$T/deep.mesh"
fi
# MFEM's pyramids hovalid lacks (H1 of order 5: (p - 1)^3 interior dofs) are
# read and skipped by name
"$HV" tests/data/mfem/hex-pyr-p5-u.mesh > "$T/out"
if grep -q "skipped MFEM pyramid of order 5: 6 (no element hovalid certifies)" "$T/out"; then ok; else ko "MFEM H1 P5 pyramid: $(cat "$T/out")"; fi
# the summary's type column is as wide as its longest name (pyr77mfem, 9:
# hex125's row padded to it; it was %-8s, one column off)
"$HV" tests/data/mfem/hex-pyr-p4-u.mesh > "$T/out"
if grep -q '^  hex125    (gmsh 93): 1 valid' "$T/out" && grep -q '^  pyr77mfem (MFEM H1): 6 valid' "$T/out" &&
   "$HV" tests/data/mfem/pyr-h1-p2-bad.mesh | grep -q '^  pyr15mfem (MFEM H1): ' &&
   "$HV" tests/data/box-tet10-perturbed.msh | grep -q '^  tet10    (gmsh 11): '; then ok
else ko "summary type column: $(cat "$T/out")"; fi
# MFEM's H1 pyramids of orders 2, 3 and 4 (pyr15mfem, pyr37mfem, pyr77mfem: equispaced
# exactly, Gauss-Lobatto in floating point) and H1Pos pyramids of orders 2-4
# (pyr14pos, pyr30pos, pyr55pos; tools/make_mfem_pyramid_testdata.py: counts from MFEM's
# det J sampled, --check compares element by element): the summaries name the
# types, --exact=always and -j 2 give the same verdicts
while read -r f v i; do
  case "$f" in "#"*|"") continue;; esac
  check_counts "tests/data/mfem/$f" "$v" "$i" 0
done < tests/data/mfem/pyr_expected.txt
# L2_T2 pyramids: pyr-l2pos-* hold pyr-h1pos-*'s control points in MFEM's L2 layout
# (tools/make_mfem_pyramid_testdata.py): the same element CSV, byte for byte
for p in p2 p2-bad p3 p3-bad p4 p4-bad; do
  rm -f "$T/q1.csv" "$T/q2.csv"
  "$HV" --elements="$T/q1.csv" "tests/data/mfem/pyr-h1pos-$p.mesh" > /dev/null; "$HV" --elements="$T/q2.csv" "tests/data/mfem/pyr-l2pos-$p.mesh" > /dev/null
  if [ -s "$T/q1.csv" ] && cmp -s "$T/q1.csv" "$T/q2.csv"; then ok; else ko "pyr-l2pos-$p: not pyr-h1pos-$p's verdicts"; fi
done
PB=tests/data/mfem/pyr-h1-p2-bad.mesh
if "$HV" "$PB" | grep -q '^  pyr15mfem (MFEM H1): 8 valid, 4 invalid, 0 undecided$' &&
   "$HV" --json "$PB" | grep -q '"types": {"pyr15mfem": {"gmsh_type": 201, "valid": 8, "invalid": 4, "undecided": 0}}'; then ok
else ko "pyr15mfem summaries: $("$HV" "$PB" | sed -n 5p)"; fi
if "$HV" tests/data/mfem/pyr-h1pos-p2-bad.mesh | grep -q '^  pyr14pos (MFEM H1Pos): 9 valid, 3 invalid, 0 undecided$' &&
   "$HV" --json tests/data/mfem/pyr-h1pos-p3-bad.mesh | grep -q '"types": {"pyr30pos": {"gmsh_type": 203, "valid": 5, "invalid": 7, "undecided": 0}}' &&
   "$HV" --json tests/data/mfem/pyr-h1pos-p4-bad.mesh | grep -q '"types": {"pyr55pos": {"gmsh_type": 204, "valid": 6, "invalid": 6, "undecided": 0}}' &&
   "$HV" tests/data/mfem/pyr-h1pos-p4-bad.mesh | grep -q '^  pyr55pos (MFEM H1Pos): 6 valid, 6 invalid, 0 undecided$'; then ok
else ko "pyr14pos/pyr30pos/pyr55pos summaries: $("$HV" tests/data/mfem/pyr-h1pos-p2-bad.mesh | sed -n 5p)"; fi
if "$HV" tests/data/mfem/pyr-h1u-p3-bad.mesh | grep -q '^  pyr37mfem (MFEM H1): 5 valid, 7 invalid, 0 undecided$' &&
   "$HV" --json tests/data/mfem/pyr-h1-p3-bad.mesh | grep -q '"types": {"pyr37mfem": {"gmsh_type": 205, "valid": 6, "invalid": 6, "undecided": 0}}' &&
   { "$HV" --elements="$T/q1.csv" tests/data/mfem/pyr-h1-p3-bad.mesh > /dev/null; [ $? = 1 ]; } &&
   [ "$(cut -d, -f2,9 "$T/q1.csv" | sort -u | tr '\n' ' ')" = "pyr37mfem,0 type,exact " ]; then ok
else ko "pyr37mfem summaries: $("$HV" tests/data/mfem/pyr-h1-p3-bad.mesh | sed -n 5p)"; fi
if "$HV" tests/data/mfem/pyr-h1u-p4-bad.mesh | grep -q '^  pyr77mfem (MFEM H1): 8 valid, 4 invalid, 0 undecided$' &&
   "$HV" --json tests/data/mfem/pyr-h1-p4-bad.mesh | grep -q '"types": {"pyr77mfem": {"gmsh_type": 206, "valid": 6, "invalid": 6, "undecided": 0}}' &&
   { "$HV" --elements="$T/q1.csv" tests/data/mfem/pyr-h1-p4-bad.mesh > /dev/null; [ $? = 1 ]; } &&
   [ "$(cut -d, -f2,9 "$T/q1.csv" | sort -u | tr '\n' ' ')" = "pyr77mfem,0 type,exact " ]; then ok
else ko "pyr77mfem summaries: $("$HV" tests/data/mfem/pyr-h1-p4-bad.mesh | sed -n 5p)"; fi
# MFEM's closed Gauss-Legendre (H1@c_) order-3 pyramid: pyr37mfem in floating point (exact column 0)
if { "$HV" --elements="$T/q1.csv" tests/data/mfem/pyr-h1c-p3-bad.mesh > /dev/null; [ $? = 1 ]; } &&
   [ "$(cut -d, -f2,9 "$T/q1.csv" | sort -u | tr '\n' ' ')" = "pyr37mfem,0 type,exact " ]; then ok
else ko "pyr37mfem closed GL: $("$HV" tests/data/mfem/pyr-h1c-p3-bad.mesh | sed -n 5p)"; fi
for PB in tests/data/mfem/pyr-h1-p2-bad.mesh tests/data/mfem/pyr-h1pos-p2-bad.mesh tests/data/mfem/pyr-h1pos-p3-bad.mesh \
          tests/data/mfem/pyr-h1pos-p4-bad.mesh tests/data/mfem/pyr-h1u-p3-bad.mesh tests/data/mfem/pyr-h1-p3-bad.mesh \
          tests/data/mfem/pyr-h1u-p4-bad.mesh tests/data/mfem/pyr-h1-p4-bad.mesh tests/data/mfem/pyr-h1c-p3-bad.mesh; do
  "$HV" --elements="$T/q1.csv" -j 1 "$PB" > /dev/null; "$HV" --elements="$T/q2.csv" -j 2 "$PB" > /dev/null
  "$HV" --elements="$T/q3.csv" $x13 "$PB" > /dev/null
  if [ "$(cut -d, -f1-3,6,7 "$T/q1.csv")" = "$(cut -d, -f1-3,6,7 "$T/q2.csv")" ] &&
     [ "$(cut -d, -f1-3,7 "$T/q1.csv")" = "$(cut -d, -f1-3,7 "$T/q3.csv")" ] && [ "$(wc -l < "$T/q1.csv")" = 13 ]; then ok
  else ko "$PB: -j 1, -j 2 and --exact=always differ"; fi
done
# MFEM's Gauss-Lobatto order 4 (quad25, hex125, prism75), closed Gauss-Legendre order 3
# (every shape) and H1Pos / L2 positive prism75 (tools/make_mfem_testdata.py NEW_CASES:
# counts by its --check, every verdict and witness against MFEM's det J); the -bad
# ones give the same verdicts with -j 2, the GL ones exact 0 with --exact=always
while read -r mf v i; do
  case "$mf" in "#"*|"") continue;; esac
  check_counts "tests/data/mfem/$mf" "$v" "$i" 0
  case "$mf" in *-bad.mesh)
    rm -f "$T/q1.csv" "$T/q2.csv"
    "$HV" --elements="$T/q1.csv" -j 1 "tests/data/mfem/$mf" > /dev/null; "$HV" --elements="$T/q2.csv" -j 2 "tests/data/mfem/$mf" > /dev/null
    if [ -s "$T/q1.csv" ] && [ "$(cut -d, -f1-3,6,7 "$T/q1.csv")" = "$(cut -d, -f1-3,6,7 "$T/q2.csv")" ]; then ok; else ko "$mf: -j 1 and -j 2 differ"; fi;;
  esac
done < tests/data/mfem/mfemall_expected.txt
# MFEM's L2_T1 pyramids (L2_FuentesPyramidElement, (p + 1)^3 dofs): read, the 6 pyramids
# skipped and counted, the hexahedron after their dofs certified (tools/make_mfem_testdata.py)
for spec in "pyr-hex-l2-p2 2" "pyr-hex-l2-p3 3"; do
  set -- $spec
  check_counts "tests/data/mfem/$1.mesh" 1 0 6
  if "$HV" "tests/data/mfem/$1.mesh" | grep -q "^  skipped MFEM pyramid of order $2: 6 (no element hovalid certifies)\$"; then ok
  else ko "$1: the skipped pyramids' line"; fi
done
if [ $gmp = 1 ]; then xa=--exact=always; else xa=--exact=auto; fi
for spec in "quad-p3-cgl quad16" "hex-p4-gl-bad hex125" "prism-p4-gl-bad prism75" "quad-p4-gl-bad quad25" "prism-p3-cgl-bad prism40"; do
  set -- $spec
  "$HV" $xa --elements="$T/q1.csv" "tests/data/mfem/$1.mesh" > /dev/null
  if [ "$(sed 1d "$T/q1.csv" | cut -d, -f2,9 | sort -u)" = "$2,0" ]; then ok; else ko "$1: types/exact column $(sed 1d "$T/q1.csv" | cut -d, -f2,9 | sort -u | tr '\n' ' ')"; fi
done
# Gauss-Lobatto nodes: certified in floating point only (never exact), also with --exact=always
# (without GMP --exact=always is refused, exit 3: the default mode there)
if [ $gmp = 1 ]; then xa=--exact=always; else xa=--exact=auto; fi
"$HV" $xa --json tests/data/mfem/tet-p4-gl.mesh > "$T/g.json"; rc=$?
if [ $rc = 0 ] && [ "$(field valid "$T/g.json")" = 6 ] && [ "$(field exact "$T/g.json")" = 0 ]; then ok; else ko "MFEM GL P4 tets: exit $rc, $(head -c 300 "$T/g.json")"; fi
# hostile MFEM meshes again in 2 GB of address space, and a large straight
# mesh (180 000 triangles, 5 MB) read and certified in bounded time and memory
if command -v python3 > /dev/null 2>&1 && ! grep -q __asan_init "$HV" 2>/dev/null; then
  for f in mm-elements-claims.mesh mm-nodes-claims.mesh mm-vertices-claims.mesh mm-attr-sets-claims.mesh; do
    want=$(grep "^$f	" tests/data/bad/mfem_mesh_errors.txt | cut -f2)
    (ulimit -v 2000000; timeout 60 "$HV" "tests/data/bad/$f" > /dev/null 2> "$T/err"); rc=$?
    if [ $rc = 3 ] && grep -qF -- "$want" "$T/err"; then ok; else ko "$f under ulimit -v 2000000: exit $rc, $(head -c 300 "$T/err")"; fi
  done
  python3 tools/make_bad_mfem_mesh.py --big 300 "$T/big.mesh"
  (ulimit -v 2000000; timeout 60 "$HV" --json "$T/big.mesh" > "$T/big.json" 2> "$T/err"); rc=$?
  if [ $rc = 0 ] && [ "$(field valid "$T/big.json")" = 180000 ]; then ok; else ko "big MFEM mesh: exit $rc, $(head -c 300 "$T/err")"; fi
  rm -f "$T/big.mesh"
fi

# output errors are errors: a full disk on stdout or on the CSV exits 3
if [ -w /dev/full ]; then
  "$HV" tests/data/box-tet10-v41-bin.msh > /dev/full 2> "$T/err"; rc=$?
  if [ $rc = 3 ] && grep -q "standard output" "$T/err"; then ok; else ko "stdout on /dev/full: exit $rc"; fi
  "$HV" --elements=/dev/full tests/data/box-tet10-v41-bin.msh > /dev/null 2> "$T/err"; rc=$?
  if [ $rc = 3 ] && grep -q "cannot write /dev/full" "$T/err"; then ok; else ko "CSV on /dev/full: exit $rc"; fi
  if [ -f "$T/p2.msh" ]; then # rows written a block at a time, past stdio's buffer
    "$HV" --elements=/dev/full "$T/p2.msh" > /dev/null 2> "$T/err"; rc=$?
    if [ $rc = 3 ] && grep -q "cannot write /dev/full" "$T/err"; then ok; else ko "20 000 rows on /dev/full: exit $rc"; fi
  fi
  if [ -d "$REAL" ]; then
    "$HV" --elements=/dev/full "$REAL/mfem-square-disc-nurbs-patch.mesh" > /dev/null 2> "$T/err"; rc=$?
    if [ $rc = 3 ] && grep -q "cannot write /dev/full" "$T/err"; then ok; else ko "NURBS CSV on /dev/full: exit $rc"; fi
  fi
fi
# --elements=-: the CSV on standard output (the same bytes as in a file, NURBS
# spans too), the summary on standard error, no file named '-'
for f in tests/data/box-tet10-perturbed.msh "$REAL/mfem-square-disc-nurbs-patch.mesh"; do
  [ -f "$f" ] || continue
  had=0; [ -e ./- ] && had=1
  "$HV" --elements=- "$f" > "$T/so.csv" 2> "$T/se.txt"; rc=$?
  "$HV" --elements="$T/sf.csv" "$f" > "$T/sf.txt" 2>&1; rc2=$?
  if [ $rc = $rc2 ] && cmp -s "$T/so.csv" "$T/sf.csv" && grep -q "^hovalid .*elements" "$T/se.txt" &&
     { [ $had = 1 ] || [ ! -e ./- ]; }; then ok
  else ko "--elements=- on $f: exit $rc (file: $rc2), $(head -c 200 "$T/se.txt")"; fi
done
if [ -w /dev/full ]; then
  "$HV" --elements=- tests/data/box-tet10-perturbed.msh > /dev/full 2> "$T/err"; rc=$?
  if [ $rc = 3 ] && grep -q "cannot write the CSV to standard output" "$T/err"; then ok; else ko "--elements=- on /dev/full: exit $rc"; fi
fi
# a later bad file: exit 3 and the CSV of an earlier run left as it was
echo keep > "$T/k.csv"
"$HV" --elements="$T/k.csv" tests/data/box-tet10-v41-bin.msh tests/data/bad/truncated.msh > /dev/null 2>&1; rc=$?
if [ $rc = 3 ] && [ "$(cat "$T/k.csv")" = keep ] && [ -z "$(ls "$T" | grep 'k.csv.tmp')" ]; then ok; else ko "later bad file: exit $rc, CSV '$(head -c 80 "$T/k.csv")'"; fi

# --output, --extract, --witnesses, --list (tests/output_test.sh)
. tests/output_test.sh

# --fix-reversed: each mesh written by --output, mirrored in x (tests/flip_msh.py: valid
# elements become reversed), then fixed; the fixed file certifies every element
# that was valid or reversed as valid (tangled ones untouched), row by row
if command -v python3 > /dev/null 2>&1; then
  for f in disk-tri10-perturbed square-quad9-perturbed box-tet10-perturbed cube-hex27-perturbed \
           slab-prism18-perturbed families-3d quad8; do
    "$HV" --output="$T/fo.msh" "tests/data/$f.msh" > /dev/null 2>&1
    "$HV" --elements="$T/fo.csv" "$T/fo.msh" > /dev/null 2>&1
    python3 tests/flip_msh.py "$T/fo.msh" "$T/ff.msh"
    "$HV" --json --fix-reversed="$T/fx.msh" "$T/ff.msh" > "$T/fx.json" 2> "$T/fx.err"; rc=$?
    "$HV" --elements="$T/fx.csv" "$T/fx.msh" > /dev/null 2>&1
    if python3 - "$T/fo.csv" "$T/fx.csv" "$T/fx.json" <<'PY'
import csv, json, sys
a = list(csv.DictReader(open(sys.argv[1]))); b = list(csv.DictReader(open(sys.argv[2])))
d = json.load(open(sys.argv[3]))
assert len(a) == len(b), (len(a), len(b))
nv = sum(r["verdict"] == "valid" for r in a)
assert d["fixed_reversed"] == nv and d["fixed_valid"] == nv, (d["fixed_reversed"], d["fixed_valid"], nv)
for x, y in zip(a, b):
    if x["verdict"] == "valid" or x["status"] == "reversed":
        assert y["verdict"] == "valid", (x, y)
    if x["verdict"] == "valid":  # the same J values: both brackets hold the same min J
        lo, up = float(y["jmin_lower"]), float(y["jmin_upper"])
        xl, xu = float(x["jmin_lower"]), float(x["jmin_upper"])
        assert lo <= xu * (1 + 1e-9) + 1e-300 and xl <= up * (1 + 1e-9) + 1e-300, (x, y)
    if x["status"] == "tangled":
        assert y["status"] == "tangled", (x, y)
PY
    then ok; else ko "--fix-reversed on $f: exit $rc, $(head -c 300 "$T/fx.err")"; fi
  done
  "$HV" "$T/ff.msh" 2>/dev/null | grep -q "every certified element is reversed" && ko "the all-reversed hint on a mixed mesh" || ok
  "$HV" --output="$T/fo.msh" tests/data/mfem/quad-p2.mesh > /dev/null 2>&1
  python3 tests/flip_msh.py "$T/fo.msh" "$T/ff.msh"
  "$HV" "$T/ff.msh" | grep -q "every certified element is reversed .* --fix-reversed=OUT.msh" && ok || ko "the all-reversed hint"
fi
"$HV" --fix-reversed="$T/x.txt" tests/data/quad8.msh > /dev/null 2> "$T/err"; rc=$?
if [ $rc = 3 ] && grep -q "fix-reversed" "$T/err"; then ok; else ko "--fix-reversed=x.txt: exit $rc, $(cat "$T/err")"; fi

# progress: on a terminal only (script gives one), after HOVALID_PROGRESS_AFTER seconds,
# erased before the summary; never in a pipe or a file; --quiet: none
HOVALID_PROGRESS_AFTER=0 "$HV" tests/data/box-tet10-perturbed.msh 2> "$T/p.err" > /dev/null
if [ ! -s "$T/p.err" ]; then ok; else ko "progress written to a file: $(head -c 200 "$T/p.err")"; fi
if command -v script > /dev/null 2>&1 && script -qc true /dev/null > /dev/null 2>&1; then
  HOVALID_PROGRESS_AFTER=0 script -qc "$HV tests/data/box-tet10-perturbed.msh" /dev/null > "$T/p.tty" 2>&1
  if grep -q "box-tet10-perturbed.msh: [0-9]* / [0-9]* elements" "$T/p.tty" && grep -q "valid" "$T/p.tty"; then ok; else ko "no progress on a terminal: $(head -c 300 "$T/p.tty")"; fi
  HOVALID_PROGRESS_AFTER=0 script -qc "$HV --quiet tests/data/box-tet10-perturbed.msh" /dev/null > "$T/p.tty" 2>&1
  if ! grep -q " / [0-9]* elements (" "$T/p.tty"; then ok; else ko "progress despite --quiet"; fi
fi

# the man page (docs/hovalid.1) describes every option --help lists
for o in $("$HV" --help | grep -oE -- '--[a-z][a-z-]*' | sort -u); do
  if grep -q -- "$(echo "$o" | sed 's/-/\\\\-/g')" docs/hovalid.1; then ok; else ko "man page lacks $o"; fi
done

echo "cli: $pass passed, $failn failed"
[ "$failn" = 0 ]
