#!/bin/sh
# The floating-point flags the error bounds rest on survive a user's CFLAGS:
# `make CFLAGS="-O3 -ffast-math"` must still compile with -std=c11,
# -ffp-contract=off and -fno-fast-math after the user's flags (certify.c's
# #error refuses a build where -ffast-math is in force).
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
echo "build: $pass passed, $failn failed"
[ "$failn" = 0 ]
