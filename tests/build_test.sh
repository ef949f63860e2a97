#!/bin/sh
# The floating-point flags the error bounds rest on survive a user's CFLAGS:
# `make CFLAGS="-O3 -ffast-math"` must still compile with -std=c11,
# -ffp-contract=off and -fno-fast-math after the user's flags (certify.c's
# #error refuses a build where -ffast-math is in force), and link without
# GCC's crtfastmath.o.
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
pass=0; failn=0
line=$(make -s -n -B CFLAGS="-O3 -ffast-math -ffp-contract=fast" B="$T" "$T/obj/certify.o" | grep -- "-c src/certify.c")
case "$line" in
  *"-ffast-math -ffp-contract=fast -std=c11"*"-ffp-contract=off -fno-fast-math"*) pass=$((pass + 1));;
  *) failn=$((failn + 1)); echo "FAIL: project flags not after the user's: $line";;
esac
if make -s CFLAGS="-O2 -ffast-math -ffp-contract=fast" B="$T" "$T/obj/certify.o" > "$T/log" 2>&1; then pass=$((pass + 1))
else failn=$((failn + 1)); echo "FAIL: certify.c with CFLAGS=-ffast-math: $(head -3 "$T/log")"; fi
# the links too: with -ffast-math in force at link time GCC adds crtfastmath.o,
# whose constructor turns on flush-to-zero in every program that loads the
# shared library (or runs the tool); the project's -fno-fast-math must come last
make -s CFLAGS="-O2 -ffast-math" B="$T" "$T/libhovalid.so" "$T/hovalid" > "$T/log" 2>&1 ||
  { failn=$((failn + 1)); echo "FAIL: the build with CFLAGS=-ffast-math: $(head -3 "$T/log")"; }
for f in "$T/libhovalid.so" "$T/hovalid"; do
  if [ -f "$f" ] && ! nm "$f" 2>/dev/null | grep -q set_fast_math; then pass=$((pass + 1))
  else failn=$((failn + 1)); echo "FAIL: $f carries crtfastmath (flush-to-zero at start-up) or was not built"; fi
done
# no fused multiply-add anywhere in the library, even in its AVX-512 clones
# (x86-64-v4 has FMA) and with the user's -ffp-contract=fast: every bound
# assumes each product and sum is rounded on its own
if command -v objdump > /dev/null 2>&1 && [ -f "$T/libhovalid.so" ]; then
  nf=$(objdump -d --no-show-raw-insn "$T/libhovalid.so" | grep -c -E '[[:space:]]vf(n)?m(add|sub)')
  nc=$(objdump -d --no-show-raw-insn "$T/libhovalid.so" | grep -c -E '(arch_x86_64_v4|avx2)>:')
  if [ "$nf" = 0 ] && [ "$nc" -gt 0 ]; then pass=$((pass + 1))
  else failn=$((failn + 1)); echo "FAIL: $nf FMA instructions in libhovalid.so (clones found: $nc)"; fi
else echo "note: no objdump (binutils): the FMA check is skipped"; fi
echo "build: $pass passed, $failn failed"
[ "$failn" = 0 ]
