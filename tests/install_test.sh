#!/bin/sh
# make install into a temporary prefix, then build and run the README's library
# example against it: statically and dynamically with pkg-config, and with CMake's
# find_package(hovalid) (both targets) when cmake is there.  The installed header,
# libraries, soname, exported symbols, .pc and CMake package work.
set -e
P=$(mktemp -d)
trap 'rm -rf "$P"' EXIT
pass=0
make -s install PREFIX="$P" > /dev/null
test -x "$P/bin/hovalid"
test -f "$P/share/man/man1/hovalid.1" || { echo "install: no man page"; exit 1; }
check() { # $1: what, $2: the example's output
  echo "$2" | grep -q "^invalid (tangled)" || { echo "install: $1: unexpected output: $2"; exit 1; }
  pass=$((pass + 1))
}
# the shared library: its soname, and only the public API exported
readelf -d "$P/lib/libhovalid.so" 2>/dev/null | grep -q "SONAME.*libhovalid\.so\.[0-9]" || { echo "install: no soname"; exit 1; }
if nm -D --defined-only "$P/lib/libhovalid.so" | awk '{print $3}' | grep -v '^hv_[a-z]' | grep -q .; then
  echo "install: libhovalid.so exports more than hv_*:"; nm -D --defined-only "$P/lib/libhovalid.so" | grep -v ' hv_[a-z]' | head; exit 1
fi
pass=$((pass + 1))
# a sanitized build (make SAN=1 test passes SAN=1 down to this install): its
# shared library needs the sanitizer runtimes in the program that loads it
SANFLAGS=""
nm -D "$P/lib/libhovalid.so" 2>/dev/null | grep -q __asan_init && SANFLAGS="-fsanitize=address,undefined"
if command -v pkg-config > /dev/null; then
  export PKG_CONFIG_PATH="$P/lib/pkgconfig"
  # static: the archive by name (with both installed, -lhovalid means the shared one)
  cc -std=c11 $(pkg-config --cflags hovalid) examples/example.c -o "$P/ex-static" "$P/lib/libhovalid.a" \
    $(pkg-config --libs --static hovalid | sed 's/-lhovalid//')
  check "pkg-config --static" "$("$P/ex-static")"
  if ldd "$P/ex-static" | grep -q libhovalid; then echo "install: the static example links libhovalid.so"; exit 1; fi
  cc -std=c11 $SANFLAGS $(pkg-config --cflags hovalid) examples/example.c -o "$P/ex-shared" $(pkg-config --libs hovalid)
  check "pkg-config (shared)" "$(LD_LIBRARY_PATH="$P/lib" "$P/ex-shared")"
  LD_LIBRARY_PATH="$P/lib" ldd "$P/ex-shared" | grep -q "libhovalid.so.[0-9] => $P/lib" || { echo "install: the shared example does not use libhovalid.so"; exit 1; }
else
  echo "install: pkg-config not found, its checks skipped"
fi
if command -v cmake > /dev/null; then
  mkdir -p "$P/cm"
  cp examples/example.c "$P/cm/"
  cat > "$P/cm/CMakeLists.txt" <<'CM'
cmake_minimum_required(VERSION 3.13)
project(hvexample C)
find_package(hovalid 0.1 REQUIRED)
add_executable(ex-shared example.c)
target_link_libraries(ex-shared PRIVATE hovalid::hovalid)
add_executable(ex-static example.c)
target_link_libraries(ex-static PRIVATE hovalid::static)
CM
  cmake -S "$P/cm" -B "$P/cm/b" -DCMAKE_PREFIX_PATH="$P" -DCMAKE_C_FLAGS="$SANFLAGS" > "$P/cm.log" 2>&1 &&
    cmake --build "$P/cm/b" >> "$P/cm.log" 2>&1 || { echo "install: CMake build failed:"; tail -20 "$P/cm.log"; exit 1; }
  check "CMake hovalid::hovalid" "$("$P/cm/b/ex-shared")"
  check "CMake hovalid::static" "$("$P/cm/b/ex-static")"
else
  echo "install: cmake not found, its checks skipped"
fi
echo "install: $pass passed, 0 failed"
