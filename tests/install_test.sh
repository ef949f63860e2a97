#!/bin/sh
# make install into a temporary prefix, then build and run the README's library
# example against it with pkg-config: the installed header, library and .pc work.
set -e
P=$(mktemp -d)
trap 'rm -rf "$P"' EXIT
make -s install PREFIX="$P" > /dev/null
export PKG_CONFIG_PATH="$P/lib/pkgconfig"
command -v pkg-config > /dev/null || { echo "install: pkg-config not found, skipped"; exit 0; }
cc -std=c11 $(pkg-config --cflags hovalid) examples/example.c -o "$P/example" $(pkg-config --libs --static hovalid)
out=$("$P/example")
echo "$out" | grep -q "^invalid (tangled)" || { echo "install: unexpected output: $out"; exit 1; }
test -x "$P/bin/hovalid"
echo "install: 1 passed, 0 failed"
