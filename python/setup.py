"""Builds hovalid._core (the CPython extension over include/hovalid.h) and the
command-line tool hovalid/bin/hovalid from this repository's C sources, with
the project's own flags: -std=c11 -ffp-contract=off -fno-fast-math (the
library's error bounds assume no fused or reassociated arithmetic and refuses a
fast-math build), OpenMP, and the system's GMP (Debian libgmp-dev; a build
without it is refused, since undecided results would replace exact ones).
CGNS, Exodus II and zlib follow the Makefile: used when their Debian headers
exist (CGNS with HDF5's, found by pkg-config; HOVALID_CGNS=0 / HOVALID_EXODUS=0 /
HOVALID_ZLIB=0 turn them off)."""
import glob
import os
import shutil

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
if not os.path.isfile(os.path.join(ROOT, "include", "hovalid.h")):
    raise SystemExit("hovalid: build from the repository checkout (pip install ./python): "
                     "the C sources are in ../src and ../include")

FLAGS = ["-std=c11", "-ffp-contract=off", "-fno-fast-math", "-fopenmp", "-O2", "-Wall", "-Wextra"]
# links last with -fno-fast-math too: a -ffast-math in the environment's flags would
# add GCC's crtfastmath.o, which turns on flush-to-zero when the module is loaded
LINKFLAGS = ["-fopenmp", "-fno-fast-math"]
LIBSRC = sorted(glob.glob(os.path.join(ROOT, "src", "*.c")) + glob.glob(os.path.join(ROOT, "src", "io", "*.c")))
CLISRC = sorted(glob.glob(os.path.join(ROOT, "src", "cli", "*.c")))
HEADERS = sorted(glob.glob(os.path.join(ROOT, "include", "*.h")) + glob.glob(os.path.join(ROOT, "src", "**", "*.h"),
                                                                              recursive=True))


def has_header(name):
    dirs = ["/usr/include", "/usr/local/include"] + glob.glob("/usr/include/*-linux-gnu*")  # Debian multiarch
    dirs += [d for d in os.environ.get("CPATH", "").split(os.pathsep) if d]
    return any(os.path.isfile(os.path.join(d, name)) for d in dirs)


def env_on(var, default):
    return os.environ.get(var, "1" if default else "0") not in ("0", "", "no")


if not has_header("gmp.h"):
    raise SystemExit("hovalid: gmp.h not found: install GMP (Debian: apt-get install libgmp-dev)")
MACROS = [("HV_HAVE_GMP", None)]
LIBS = ["gmp", "m", "pthread"]  # pthread: plans built on first use under a mutex (src/elements.c)
INCDIRS, LIBDIRS = [], []


def hdf5():
    """HDF5's include and library directories and library (src/io/cgns.c checks
    an HDF5 file's tree itself): pkg-config's, else Debian's serial HDF5"""
    import subprocess
    try:
        c = subprocess.run(["pkg-config", "--cflags", "--libs", "hdf5"], capture_output=True, text=True, check=True)
        w = c.stdout.split()
        return ([x[2:] for x in w if x.startswith("-I")], [x[2:] for x in w if x.startswith("-L")],
                [x[2:] for x in w if x.startswith("-l")] or ["hdf5"])
    except (OSError, subprocess.CalledProcessError):
        if os.path.isfile("/usr/include/hdf5/serial/hdf5.h"):
            return ["/usr/include/hdf5/serial"], [], ["hdf5_serial"]
        return None


H5 = hdf5() if env_on("HOVALID_CGNS", has_header("cgnslib.h")) else None
if H5 and (has_header("hdf5.h") or any(os.path.isfile(os.path.join(d, "hdf5.h")) for d in H5[0])):
    MACROS.append(("HV_HAVE_CGNS", None))
    LIBS.append("cgns")
    INCDIRS += H5[0]
    LIBDIRS += H5[1]
    LIBS += H5[2]
if env_on("HOVALID_ZLIB", has_header("zlib.h")):
    MACROS.append(("HV_HAVE_ZLIB", None))  # compressed .vtu (src/io/vtk.c)
    LIBS.append("z")
if env_on("HOVALID_EXODUS", has_header("exodusII.h")):
    MACROS.append(("HV_HAVE_EXODUS", None))
    LIBS += ["dl"]  # libexoIIv2c is loaded when needed (src/io/exodus.c)


class BuildExt(build_ext):
    """The library's objects once, linked into the extension and the CLI."""

    def build_extensions(self):
        cc = self.compiler
        tmp = os.path.join(self.build_temp, "hvlib")
        incs = [os.path.join(ROOT, "include"), os.path.join(ROOT, "src")] + INCDIRS
        lib_objs = cc.compile(LIBSRC, output_dir=tmp, macros=MACROS, include_dirs=incs, extra_postargs=FLAGS)
        for ext in self.extensions:
            ext.extra_objects = lib_objs
        super().build_extensions()
        # the command-line tool beside the extension (python -m hovalid runs it)
        cli_objs = cc.compile(CLISRC, output_dir=tmp, macros=MACROS,
                              include_dirs=incs + [os.path.join(ROOT, "src", "cli")], extra_postargs=FLAGS)
        pkgdir = os.path.dirname(self.get_ext_fullpath("hovalid._core"))
        bindir = os.path.join(pkgdir, "bin")
        os.makedirs(bindir, exist_ok=True)
        exe = os.path.join(self.build_temp, "hovalid-cli")
        cc.link_executable(cli_objs + lib_objs, "hovalid-cli", output_dir=self.build_temp,
                           libraries=LIBS, library_dirs=LIBDIRS, extra_postargs=LINKFLAGS)
        shutil.copy2(exe, os.path.join(bindir, "hovalid"))


setup(
    # depends: the extension is rebuilt when any library source or header changed
    ext_modules=[Extension("hovalid._core", sources=["hovalid/_core.c"], depends=LIBSRC + CLISRC + HEADERS,
                           include_dirs=[os.path.join(ROOT, "include")], define_macros=MACROS,
                           libraries=LIBS, library_dirs=LIBDIRS, extra_compile_args=FLAGS,
                           extra_link_args=LINKFLAGS)],
    cmdclass={"build_ext": BuildExt},
)
