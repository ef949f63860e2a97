#!/bin/sh
# Make sure the build dependencies are there: a C compiler with OpenMP, GMP, cmocka,
# the CGNS library and HDF5 (not with CGNS=0 in the environment, as make check-deps passes it),
# zlib (not with ZLIB=0);
# and, optional (make EXODUS=0 builds without it), Debian's Exodus II library.
# Installs the missing Debian packages with apt-get when run as root; otherwise
# says exactly what to run.
missing=""
[ -f /usr/include/gmp.h ] || [ -f /usr/include/x86_64-linux-gnu/gmp.h ] || missing="$missing libgmp-dev"
[ -f /usr/include/cmocka.h ] || missing="$missing libcmocka-dev"
[ "${CGNS:-1}" = 0 ] || [ -f /usr/include/cgnslib.h ] || missing="$missing libcgns-dev"
[ "${CGNS:-1}" = 0 ] || [ -f /usr/include/hdf5/serial/hdf5.h ] || [ -f /usr/include/hdf5.h ] || missing="$missing libhdf5-dev"
[ "${ZLIB:-1}" = 0 ] || [ -f /usr/include/zlib.h ] || missing="$missing zlib1g-dev"
cc=${CC:-cc}
if ! command -v "$cc" >/dev/null 2>&1; then missing="$missing gcc make"; fi
if command -v "$cc" >/dev/null 2>&1 && ! echo 'int main(void){return 0;}' | "$cc" -fopenmp -x c - -o /dev/null 2>/dev/null; then
  missing="$missing libgomp1"
fi
optional=""
[ -f /usr/include/exodusII.h ] || optional="libexodusii-dev"
if [ -z "$missing" ] && { [ -z "$optional" ] || [ "$(id -u)" != 0 ] || ! command -v apt-get >/dev/null 2>&1; }; then
  [ -n "$optional" ] && echo "hovalid: building without Exodus II support (for it, as root: apt-get install $optional)"
  exit 0
fi
missing="$missing $optional"
if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
  echo "hovalid: installing missing build dependencies:$missing"
  apt-get update -q >/dev/null && DEBIAN_FRONTEND=noninteractive apt-get install -y -q $missing >/dev/null || {
    echo "hovalid: apt-get failed; run: apt-get install$missing" >&2; exit 1; }
else
  echo "hovalid: missing build dependencies. Run (as root): apt-get install$missing" >&2
  exit 1
fi
