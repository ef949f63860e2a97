# hovalid -- see README.md.  `make` builds build/hovalid and build/libhovalid.a.
# Options: GMP=0 (no exact arithmetic), CGNS=0 (no CGNS reader), ZLIB=0 (no compressed .vtu), EXODUS=0 (no Exodus II
# reader; default 1 when /usr/include/exodusII.h exists, Debian's libexodusii-dev), OPENMP=0,
# SAN=1 (ASan + UBSan), PREFIX=/usr/local,
# CLI_BLOCK=n (elements per result block of the command-line tool; tests use a tiny one)
CC      ?= cc
PREFIX  ?= /usr/local
GMP     ?= 1
CGNS    ?= 1
ZLIB    ?= 1
EXODUS  ?= $(if $(wildcard /usr/include/exodusII.h),1,0)
OPENMP  ?= 1
SAN     ?= 0
OPT     ?= -O2
# Your CFLAGS / LDFLAGS (make CFLAGS=...) come first; the project's own flags
# (HVC / HVL) follow them and cannot be dropped by them: -std=c11 and
# -ffp-contract=off (GNU modes fuse multiply-adds, and the error bounds assume
# none) and -fno-fast-math (it reassociates and flushes subnormals).
CFLAGS  ?= $(OPT) -g
HVC     = -std=c11 -Wall -Wextra -ffp-contract=off -fno-fast-math -Iinclude -Isrc
HVL     =
LDLIBS  = -lm -pthread # -pthread: a context's plans are built on first use under a mutex (src/elements.c)
B       = build
ifeq ($(GMP),1)
  HVC += -DHV_HAVE_GMP
  LDLIBS += -lgmp
endif
ifeq ($(CGNS),1)
  # HDF5 (libhdf5-dev, which libcgns is built on): src/io/cgns.c checks an HDF5 file's tree before the CGNS library reads it
  HDF5_CFLAGS ?= $(shell pkg-config --cflags hdf5 2>/dev/null || echo -I/usr/include/hdf5/serial)
  HDF5_LIBS ?= $(shell pkg-config --libs hdf5 2>/dev/null || echo -lhdf5_serial)
  HVC += -DHV_HAVE_CGNS $(HDF5_CFLAGS)
  LDLIBS += -lcgns $(HDF5_LIBS)
endif
ifeq ($(ZLIB),1)
  HVC += -DHV_HAVE_ZLIB
  LDLIBS += -lz
endif
ifeq ($(EXODUS),1)
  HVC += -DHV_HAVE_EXODUS
  LDLIBS += -ldl # libexoIIv2c is loaded when needed (src/io/exodus.c)
endif
ifeq ($(OPENMP),1)
  HVC += -fopenmp
  HVL += -fopenmp
else
  HVC += -Wno-unknown-pragmas
endif
ifdef CLI_BLOCK
  HVC += -DHV_CLI_BLOCK=$(CLI_BLOCK)
endif
ifeq ($(SAN),1)
  B = build-san
  HVC += -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
  HVL += -fsanitize=address,undefined
endif

# the engine in src/, the readers in src/io/ (one file per format; src/io/detect.c
# tells formats apart and holds the format -> reader table)
LIBSRC = src/bernstein.c src/elements.c src/jacobian.c src/exact.c src/certify.c \
         src/batch.c src/error.c src/tables_gen.c src/kernels_gen.c src/nurbs.c src/splits_gen.c src/gl.c src/gl_gen.c \
         src/io/load.c src/io/detect.c src/io/msh.c src/io/vtk.c src/io/vtk_gen.c \
         src/io/mfem_nurbs.c src/io/mfem_mesh.c src/io/cgns.c src/io/exodus.c src/io/medit.c \
         src/io/write.c src/io/write_vtu.c src/io/write_msh.c src/io/write_pos.c
LIBOBJ = $(LIBSRC:src/%.c=$(B)/obj/%.o)
TESTS  = test_bernstein test_jacobian test_certify test_io_msh test_nurbs test_io_vtk test_families test_io_mfem_mesh test_fmt test_gl test_io_medit test_io_write
ifeq ($(CGNS),1)
  TESTS += test_io_cgns
endif
ifeq ($(EXODUS),1)
  TESTS += test_io_exodus
endif
TESTBIN = $(TESTS:%=$(B)/tests/%)

.PHONY: all test test-python cgns-testdata check-deps demo bench install clean sanitize kernels splits fmt-tables fuzz fuzz-long fuzz-build fuzz-corpus locality-probe
all: $(B)/hovalid $(B)/libhovalid.a $(B)/libhovalid.so

# One set of objects for both libraries: position-independent (as Debian's
# default PIE code already is: callgrind counts the same instructions), and
# -fno-semantic-interposition keeps the library's calls to its own public
# functions direct in the shared one.
space := $(empty) $(empty)
VERSION = $(shell sed -n 's/^\#define HV_VERSION "\(.*\)"/\1/p' include/hovalid.h)
SOMAJOR = $(firstword $(subst ., ,$(VERSION)))
LIBPIC  = -fPIC -fno-semantic-interposition
$(B)/obj/%.o: src/%.c include/hovalid.h src/internal.h src/tables.h
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) $(HVC) $(LIBPIC) -c $< -o $@

$(B)/libhovalid.a: $(LIBOBJ)
	rm -f $@
	ar rcs $@ $^

# the shared library: soname libhovalid.so.<major>, only hv_* exported (tools/hovalid.map).
# Linked with $(HVC) after your CFLAGS too: a link with -ffast-math (or -Ofast) in
# force adds GCC's crtfastmath.o, whose constructor sets flush-to-zero in every
# program that loads the library; -fno-fast-math last keeps it out.
$(B)/libhovalid.so: $(LIBOBJ) tools/hovalid.map
	$(CC) $(CFLAGS) $(HVC) -shared -Wl,-soname,libhovalid.so.$(SOMAJOR) -Wl,--version-script=tools/hovalid.map \
	  -o $(B)/libhovalid.so.$(VERSION) $(LIBOBJ) $(LDFLAGS) $(HVL) $(LDLIBS)
	ln -sf libhovalid.so.$(VERSION) $(B)/libhovalid.so.$(SOMAJOR)
	ln -sf libhovalid.so.$(SOMAJOR) $@

CLISRC = src/cli/main.c src/cli/options.c src/cli/run.c src/cli/report.c src/cli/fmt.c
CLIHDR = src/cli/cli.h src/cli/fmt.h src/cli/fmt_tables.h
$(B)/hovalid: $(CLISRC) $(CLIHDR) $(B)/libhovalid.a
	$(CC) $(CFLAGS) $(HVC) $(CLISRC) -o $@ $(B)/libhovalid.a $(LDFLAGS) $(HVL) $(LDLIBS)

# the CLI's number formatter on its own (the library does not use it)
$(B)/tests/test_fmt: tests/test_fmt.c src/cli/fmt.c $(CLIHDR)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) $(HVC) -Isrc/cli $< src/cli/fmt.c -o $@ $(LDFLAGS) $(HVL) $(LDLIBS) -lcmocka

$(B)/tests/%: tests/%.c tests/testutil.h $(B)/libhovalid.a
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) $(HVC) $< -o $@ $(B)/libhovalid.a $(LDFLAGS) $(HVL) $(LDLIBS) -lcmocka

# Rewrite tests/data/cgns/ and the CGNS files of tests/data/bad/ with the CGNS
# library (tools/make_cgns_testdata.c, then tools/make_bad_cgns.py).
cgns-testdata: $(B)/libhovalid.a
	$(CC) $(CFLAGS) $(HVC) -Itools tools/make_cgns_testdata.c -o $(B)/make_cgns_testdata $(B)/libhovalid.a $(LDFLAGS) $(HVL) $(LDLIBS)
	mkdir -p tests/data/cgns && $(B)/make_cgns_testdata tests/data/cgns tests/data/bad
	python3 tools/make_bad_cgns.py tests/data/bad

# Installs the build dependencies when they are missing (as root, with apt-get).
check-deps:
	@CGNS=$(CGNS) ZLIB=$(ZLIB) sh tools/deps.sh

test: check-deps
	$(MAKE) all $(TESTBIN)
	@mkdir -p build # the unit tests' scratch files (build/*.msh), in a SAN=1 build too
	@set -e; for t in $(TESTBIN); do echo "== $$t"; $$t; done
	@sh tests/cli_test.sh $(B)/hovalid
	@echo "== without GMP, CGNS, Exodus and zlib (make GMP=0 CGNS=0 EXODUS=0 ZLIB=0), results in blocks of 5 elements: the CLI tests again"
	@$(MAKE) -s GMP=0 CGNS=0 EXODUS=0 ZLIB=0 CLI_BLOCK=5 B=$(B)-nogmp $(B)-nogmp/hovalid > /dev/null
	@sh tests/cli_test.sh $(B)-nogmp/hovalid
	@sh tests/install_test.sh
	@sh tests/build_test.sh

# The Python package (python/): a venv with numpy, meshio, pytest (and gmsh when pip can
# install it), the package built from this checkout, its tests.  PyPI packages: not in test.
PYTHON ?= python3
test-python:
	$(PYTHON) -m venv $(B)/venv-python
	$(B)/venv-python/bin/pip install -q numpy meshio pytest
	$(B)/venv-python/bin/pip install -q gmsh || echo "note: gmsh not installed: its tests are skipped"
	$(B)/venv-python/bin/pip install -q ./python
	$(B)/venv-python/bin/python -m pytest -q python/tests

sanitize:
	$(MAKE) SAN=1 test

demo: check-deps all
	@sh tools/demo.sh $(B)/hovalid

# Regenerate the straight-line kernels from the plans (needs only the compiler).
kernels: $(B)/libhovalid.a
	$(CC) $(CFLAGS) $(HVC) tools/gen_kernels.c -o $(B)/gen_kernels $(B)/libhovalid.a $(LDFLAGS) $(HVL) $(LDLIBS)
	$(B)/gen_kernels > src/kernels_gen.c.new && mv src/kernels_gen.c.new src/kernels_gen.c

# Regenerate the straight-line splits (needs only the compiler); the generator
# links the library, so it is built with an empty splits_gen.c's worth of
# lookups first time round (any existing file works: it only adds speed).
splits: $(B)/libhovalid.a
	$(CC) $(CFLAGS) $(HVC) tools/gen_splits.c -o $(B)/gen_splits $(B)/libhovalid.a $(LDFLAGS) $(HVL) $(LDLIBS)
	$(B)/gen_splits > src/splits_gen.c.new && mv src/splits_gen.c.new src/splits_gen.c

# Regenerate the powers of ten of the CSV's number formatter (Python, standard library).
fmt-tables:
	python3 tools/gen_fmt_tables.py > src/cli/fmt_tables.h.new && mv src/cli/fmt_tables.h.new src/cli/fmt_tables.h

# Mutation fuzzing of the readers under ASan + UBSan (about 10 s with the build; not part of test).
fuzz:
	$(MAKE) SAN=1 build-san/libhovalid.a
	$(CC) -std=c11 -g -ffp-contract=off -fno-fast-math -fsanitize=address,undefined -fno-sanitize-recover=undefined -Iinclude tools/fuzz_readers.c \
	  -o build-san/fuzz_readers build-san/libhovalid.a -fopenmp $(LDLIBS)
	mkdir -p build && build-san/fuzz_readers 500 tests/data/bad/ok-v22.msh tests/data/bad/ok-v41.msh \
	  tests/data/box-tet10-v41-bin.msh tests/data/box-tet10-v22-bin.msh \
	  tests/data/box-tet10-v41-ascii.msh tests/data/box-tet10-v22-ascii.msh tests/data/vtk/bezier-tri-p2-bin-rational.vtu \
	  tests/data/vtk/lagrange-tet-p2-ascii.vtu ../shared/data/real/mfem-square-disc-nurbs.mesh \
	  ../shared/data/real/mfem-3patch-nurbs.mesh ../shared/data/real/mfem-star-q2.vtk

# libFuzzer harnesses (tools/fuzz/, clang): the readers on memory buffers, format
# detection, hv_certify's soundness invariants.  Each runs FUZZ_SECONDS on its seed
# corpus tools/fuzz/corpus/<harness>/ (new inputs go to build-fuzz/corpus/<harness>/),
# one at a time; any crash, leak, timeout or out-of-memory fails the target and
# leaves its input in build-fuzz/artifacts/.  FUZZ_ARGS adds libFuzzer options;
# tools/fuzz/<harness>.dict, where there is one, is passed with -dict=.
# certify runs with -entropic=0: with its ~10^5 features the entropic schedule's
# bookkeeping (UpdateFeatureFrequency, AddRareFeature) took 89% of the time (perf:
# 56 inputs/s with it, 1,014 without, the machine loaded); the inputs and checks are the same.
# Built without OpenMP: one thread, reproducible runs.
FUZZ_SECONDS ?= 60
FUZZ_CC ?= clang
FUZZ_ARGS ?=
FUZZ_HARNESSES = msh vtk mfem mfem_mesh medit detect certify
FUZZ_FLAGS = -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer \
  -std=c11 -Wall -Wextra -Wno-unknown-pragmas -ffp-contract=off -fno-fast-math -Iinclude -Isrc -DHV_HAVE_GMP -DHV_HAVE_ZLIB
FUZZ_LIBS = -lgmp -lz -lm
# the readers built on libraries (their harnesses write each input to a temporary file)
ifeq ($(CGNS),1)
  FUZZ_HARNESSES += cgns
  FUZZ_FLAGS += -DHV_HAVE_CGNS $(HDF5_CFLAGS)
  FUZZ_LIBS += -lcgns $(HDF5_LIBS)
endif
ifeq ($(EXODUS),1)
  FUZZ_HARNESSES += exodus exodus_header
  FUZZ_FLAGS += -DHV_HAVE_EXODUS
  FUZZ_LIBS += -ldl -pthread
endif
FUZZ_OBJ = $(LIBSRC:src/%.c=build-fuzz/obj/%.o)
.SECONDARY: $(FUZZ_OBJ)
# The engine (src/*.c, not the readers in src/io/) without trace-cmp: its integer
# comparisons are loop bounds over coefficients and limbs, useless as mutation
# hints, and tracing them took 2/3 of fuzz_certify's time (perf); edge coverage,
# ASan and UBSan are the same.
build-fuzz/obj/%.o: src/%.c include/hovalid.h src/internal.h src/tables.h
	@mkdir -p $(dir $@)
	$(FUZZ_CC) $(FUZZ_FLAGS) $(if $(findstring /io/,$@),,-fno-sanitize-coverage=trace-cmp) -c $< -o $@
build-fuzz/fuzz_%: tools/fuzz/fuzz_%.c tools/fuzz/fuzz_common.h $(FUZZ_OBJ)
	$(FUZZ_CC) $(FUZZ_FLAGS) $< $(FUZZ_OBJ) -o $@ $(FUZZ_LIBS)
fuzz-build: $(FUZZ_HARNESSES:%=build-fuzz/fuzz_%)
# Regenerate the seeds (tools/fuzz/make_corpus.py) and merge them into the committed corpus.
fuzz-corpus: fuzz-build
	python3 tools/fuzz/make_corpus.py build-fuzz/seeds
	@for h in $(FUZZ_HARNESSES); do mkdir -p tools/fuzz/corpus/$$h; \
	  build-fuzz/fuzz_$$h -merge=1 tools/fuzz/corpus/$$h build-fuzz/seeds/$$h 2>&1 | grep -E "MERGE-OUTER: [0-9]+ new files" || true; done
fuzz-long: fuzz-build
	@mkdir -p build-fuzz/artifacts; fail=""; \
	for h in $(FUZZ_HARNESSES); do \
	  mkdir -p build-fuzz/corpus/$$h; echo "== fuzz_$$h ($(FUZZ_SECONDS) s)"; \
	  build-fuzz/fuzz_$$h -max_total_time=$(FUZZ_SECONDS) -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048 \
	    -print_final_stats=1 -artifact_prefix=build-fuzz/artifacts/$$h- $$(test $$h = certify && echo -entropic=0) $$(test -f tools/fuzz/$$h.dict && echo -dict=tools/fuzz/$$h.dict) $(FUZZ_ARGS) \
	    build-fuzz/corpus/$$h tools/fuzz/corpus/$$h > build-fuzz/fuzz_$$h.log 2>&1 \
	    || { fail="$$fail $$h"; grep -E -A12 "^==[0-9]+==ERROR|^SUMMARY|violated|^=+$$" build-fuzz/fuzz_$$h.log | head -30; }; \
	  grep -E "^stat::number_of_executed_units|^Done" build-fuzz/fuzz_$$h.log || true; \
	done; \
	if [ -n "$$fail" ]; then echo "fuzz-long: findings in:$$fail (see build-fuzz/artifacts/, build-fuzz/fuzz_*.log)"; exit 1; fi

bench: all
	python3 tools/bench.py --hovalid $(B)/hovalid

# The cost of node loads in certification, and what cache-friendlier layouts
# would buy and cost (tools/locality_probe.c): make locality-probe MESH=build/bench/p2tri.msh
$(B)/locality_probe: tools/locality_probe.c $(B)/libhovalid.a
	$(CC) $(CFLAGS) $(HVC) tools/locality_probe.c -o $@ $(B)/libhovalid.a $(LDFLAGS) $(HVL) $(LDLIBS)
locality-probe: $(B)/locality_probe
	$(B)/locality_probe $(MESH)

install: all
	install -d $(DESTDIR)$(PREFIX)/include $(DESTDIR)$(PREFIX)/lib $(DESTDIR)$(PREFIX)/bin $(DESTDIR)$(PREFIX)/lib/pkgconfig \
	  $(DESTDIR)$(PREFIX)/lib/cmake/hovalid
	install -m 644 include/hovalid.h $(DESTDIR)$(PREFIX)/include/
	install -m 644 $(B)/libhovalid.a $(DESTDIR)$(PREFIX)/lib/
	install -m 755 $(B)/libhovalid.so.$(VERSION) $(DESTDIR)$(PREFIX)/lib/
	ln -sf libhovalid.so.$(VERSION) $(DESTDIR)$(PREFIX)/lib/libhovalid.so.$(SOMAJOR)
	ln -sf libhovalid.so.$(SOMAJOR) $(DESTDIR)$(PREFIX)/lib/libhovalid.so
	for f in hovalid-config hovalid-config-version; do \
	  sed -e 's|@VERSION@|$(VERSION)|g' -e 's|@SOMAJOR@|$(SOMAJOR)|g' \
	      -e 's|@LIBS@|$(subst $(space),;,$(strip $(LDLIBS) $(LDFLAGS) $(HVL)))|' \
	      tools/$$f.cmake.in > $(DESTDIR)$(PREFIX)/lib/cmake/hovalid/$$f.cmake; done
	install -m 755 $(B)/hovalid $(DESTDIR)$(PREFIX)/bin/
	install -d $(DESTDIR)$(PREFIX)/share/man/man1
	install -m 644 docs/hovalid.1 $(DESTDIR)$(PREFIX)/share/man/man1/
	sed -e 's|@PREFIX@|$(PREFIX)|' -e 's|@LIBS@|$(LDLIBS) $(LDFLAGS) $(HVL)|' tools/hovalid.pc.in > $(DESTDIR)$(PREFIX)/lib/pkgconfig/hovalid.pc

clean:
	rm -rf build build-san build-nogmp build-san-nogmp build-fuzz
