# libwindshear -- plain make, no configure step.
#
#   make            libwindshear.a, libwindshear.so, tools
#   make demo       fly the demo (needs only a C compiler and make)
#   make test       install test dependencies if missing, run every test
#   make fortran    the Fortran module and example (when gfortran is found)
#   make asan       the C and Fortran tests again under AddressSanitizer + UBSan
#   make valgrind   the C and Fortran tests under valgrind memcheck
#   make fuzz       bounded libFuzzer run of the grid loader (needs clang)
#   make bench      benchmarks (figures go in doc/performance.md)
#   make install PREFIX=/usr/local
#   make config     print the detected features and flags
#
# Options: WITH_CVODE=auto|1|0  WITH_NETCDF=auto|1|0  WITH_FORTRAN=auto|1|0
# (1 fails loudly when the dependency is missing; auto degrades silently).
# SUNDIALS_PREFIX=DIR builds CVODE against a SUNDIALS installed under DIR
# (6.x or 7.x).

CC           ?= cc
CFLAGS       ?= -O2 -g
PREFIX       ?= /usr/local
LIBDIR       ?= $(PREFIX)/lib
INCLUDEDIR   ?= $(PREFIX)/include
BINDIR       ?= $(PREFIX)/bin
PKGCONFIGDIR ?= $(LIBDIR)/pkgconfig
DATADIR      ?= $(PREFIX)/share/windshear
PKG_CONFIG   ?= pkg-config
WITH_CVODE   ?= auto
WITH_NETCDF  ?= auto
BUILD        ?= build
PYTHON       ?= python3
# make's built-in FC is f77: use gfortran unless FC was set by the user.
ifeq ($(origin FC),default)
  FC := gfortran
endif
FFLAGS       ?= -O2 -g
WITH_FORTRAN ?= auto

WS_WARN   = -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes \
            -Wmissing-prototypes -Wwrite-strings
# -ffp-contract=off: every a*b+c is two roundings, as written (clang and
# -march=haswell would fuse them into FMAs): results, the Q16 writer's
# bytes and the bundled grids are then the same on every compiler and CPU.
# The AVX2 kernels use explicit FMA intrinsics and are unaffected.
WS_CFLAGS = -std=c99 $(WS_WARN) -Iinclude -Isrc -fPIC -fvisibility=hidden \
            -fno-math-errno -ffp-contract=off

# The module is Fortran 2003 (ISO_C_BINDING); the test and the example
# use c_sizeof and norm2 of Fortran 2008.
WS_FFLAGS = -Wall -Wextra -pedantic -fimplicit-none -ffp-contract=off

VERSION := $(shell sed -n 's/^\#define WS_VERSION_STRING "\(.*\)"/\1/p' include/windshear.h)
MAJOR   := $(firstword $(subst ., ,$(VERSION)))
MINOR   := $(word 2,$(subst ., ,$(VERSION)))
# Before 1.0 every minor version may change the ABI (structs grow), so the
# soname carries it: libwindshear.so.0.2; from 1.0 on, the major alone.
ABI     := $(if $(filter 0,$(MAJOR)),$(MAJOR).$(MINOR),$(MAJOR))

# ---- optional features ----------------------------------------------------
# NetCDF-C ships netcdf.pc.
ifeq ($(WITH_NETCDF),auto)
  WITH_NETCDF := $(shell $(PKG_CONFIG) --exists netcdf 2>/dev/null && echo 1 || echo 0)
endif
ifeq ($(WITH_NETCDF),1)
  ifneq ($(shell $(PKG_CONFIG) --exists netcdf 2>/dev/null && echo ok),ok)
    $(error WITH_NETCDF=1 but pkg-config cannot find netcdf (apt-get install libnetcdf-dev))
  endif
  NETCDF_CFLAGS := $(shell $(PKG_CONFIG) --cflags netcdf)
  NETCDF_LIBS   := $(shell $(PKG_CONFIG) --libs netcdf)
endif

# SUNDIALS 6.x or 7.x.  Debian's 6.4 ships no .pc file for CVODE (nor does
# SUNDIALS 7's own install), so try pkg-config and then probe for the
# header and libraries by compiling and linking.  SUNDIALS_PREFIX=DIR uses
# a SUNDIALS installed under DIR (DIR/include, DIR/lib or DIR/lib64, with
# an rpath); CVODE_CFLAGS and CVODE_LIBS override everything.  7.x moved
# the core objects (SUNContext, ...) into libsundials_core, which is then
# added: the major version is read from sundials/sundials_config.h.
HASH := \#
SUNDIALS_PREFIX ?=
ifneq ($(SUNDIALS_PREFIX),)
  SUNDIALS_LIBDIR ?= $(if $(wildcard $(SUNDIALS_PREFIX)/lib64/libsundials_cvode.*),$(SUNDIALS_PREFIX)/lib64,$(SUNDIALS_PREFIX)/lib)
  CVODE_CFLAGS ?= -I$(SUNDIALS_PREFIX)/include
  CVODE_LDFLAGS := -L$(SUNDIALS_LIBDIR) -Wl,-rpath,$(SUNDIALS_LIBDIR)
  # else the probes would quietly find a system SUNDIALS instead
  ifeq ($(wildcard $(SUNDIALS_PREFIX)/include/cvode/cvode.h),)
    ifneq ($(WITH_CVODE),0)
      $(error SUNDIALS_PREFIX=$(SUNDIALS_PREFIX) has no include/cvode/cvode.h)
    endif
  endif
endif
CVODE_CFLAGS ?=
SUNDIALS_MAJOR := $(shell printf '$(HASH)include <sundials/sundials_config.h>\nSUNDIALS_VERSION_MAJOR\n' | \
    $(CC) $(CVODE_CFLAGS) -E -P -x c - 2>/dev/null | sed -n 's/^ *\([0-9][0-9]*\) *$$/\1/p' | tail -n 1)
CVODE_LIBS ?= $(strip $(CVODE_LDFLAGS) -lsundials_cvode -lsundials_nvecserial \
    $(if $(filter-out 0 1 2 3 4 5 6,$(SUNDIALS_MAJOR)),-lsundials_core))
CVODE_PROBE := $(CC) $(CVODE_CFLAGS) -x c - -o /dev/null $(CVODE_LIBS)
ifeq ($(WITH_CVODE),auto)
  WITH_CVODE := $(shell $(PKG_CONFIG) --exists sundials-cvode 2>/dev/null && echo 1 || \
      (printf '$(HASH)include <cvode/cvode.h>\nint main(void){return CVodeCreate(CV_BDF,0)!=0;}\n' | \
       $(CVODE_PROBE) >/dev/null 2>&1 && echo 1 || echo 0))
endif
ifeq ($(WITH_CVODE),1)
  ifneq ($(shell printf '$(HASH)include <cvode/cvode.h>\nint main(void){return 0;}\n' | \
       $(CVODE_PROBE) >/dev/null 2>&1 && echo ok),ok)
    $(error WITH_CVODE=1 but cvode/cvode.h or $(CVODE_LIBS) not found (apt-get install libsundials-dev, or SUNDIALS_PREFIX=DIR))
  endif
endif

# Fortran: a compiler that builds an ISO_C_BINDING program.
FORTRAN_PROBE = printf 'program p\nuse, intrinsic :: iso_c_binding\nend program\n' | \
    $(FC) -x f95 - -o /dev/null >/dev/null 2>&1
ifeq ($(WITH_FORTRAN),auto)
  WITH_FORTRAN := $(shell $(FORTRAN_PROBE) && echo 1 || echo 0)
endif
ifeq ($(WITH_FORTRAN),1)
  ifneq ($(shell $(FORTRAN_PROBE) && echo ok),ok)
    $(error WITH_FORTRAN=1 but $(FC) cannot build a Fortran 2003 program (apt-get install gfortran))
  endif
endif

FEATURE_CFLAGS :=
FEATURE_LIBS   :=
OPT_SRCS       := src/ws_cvode.c src/ws_netcdf.c
LIB_SRCS       := $(filter-out $(OPT_SRCS),$(sort $(wildcard src/*.c)))
ifeq ($(WITH_CVODE),1)
  LIB_SRCS       += src/ws_cvode.c
  FEATURE_CFLAGS += $(strip -DWS_HAVE_CVODE=1 $(CVODE_CFLAGS))
  FEATURE_LIBS   += $(CVODE_LIBS)
endif
ifeq ($(WITH_NETCDF),1)
  LIB_SRCS       += $(wildcard src/ws_netcdf.c)
  FEATURE_CFLAGS += -DWS_HAVE_NETCDF=1 $(NETCDF_CFLAGS)
  FEATURE_LIBS   += $(NETCDF_LIBS)
endif

LIB_OBJS  := $(patsubst src/%.c,$(BUILD)/obj/%.o,$(LIB_SRCS))
STATIC    := $(BUILD)/libwindshear.a
SHARED    := $(BUILD)/libwindshear.so.$(VERSION)
SONAME    := libwindshear.so.$(ABI)
LIBS      := $(FEATURE_LIBS) -lm -lpthread

TOOL_SRCS := $(wildcard tools/*.c)
TOOLS     := $(patsubst tools/%.c,$(BUILD)/bin/%,$(TOOL_SRCS))
EX_SRCS   := $(wildcard examples/*.c)
EXAMPLES  := $(patsubst examples/%.c,$(BUILD)/examples/%,$(EX_SRCS))
TEST_SRCS := $(sort $(wildcard tests/test_*.c))
TESTS     := $(patsubst tests/%.c,$(BUILD)/tests/%,$(TEST_SRCS))
BENCH_SRCS:= $(wildcard bench/*.c)
BENCHES   := $(patsubst bench/%.c,$(BUILD)/bench/%,$(BENCH_SRCS))

.PHONY: FORCE all lib tools examples demo test test-c test-python deps asan \
        valgrind tsan fuzz bench install uninstall config print-libs clean \
        check-symbols fortran test-fortran

all: lib tools

lib: $(STATIC) $(SHARED)

# Objects depend on the flags they were built with: switching WITH_CVODE or
# CFLAGS rebuilds them instead of linking stale objects.
FLAGS_STAMP := $(BUILD)/.flags
FLAGS_NOW   := $(CC) $(CFLAGS) $(WS_CFLAGS) $(FEATURE_CFLAGS)
ifneq ($(FLAGS_NOW),$(shell cat $(FLAGS_STAMP) 2>/dev/null))
  $(shell mkdir -p $(BUILD) && echo '$(FLAGS_NOW)' > $(FLAGS_STAMP))
endif

FFLAGS_STAMP := $(BUILD)/.fflags
FFLAGS_NOW   := $(FC) $(FFLAGS) $(WS_FFLAGS)
ifneq ($(FFLAGS_NOW),$(shell cat $(FFLAGS_STAMP) 2>/dev/null))
  $(shell mkdir -p $(BUILD) && echo '$(FFLAGS_NOW)' > $(FFLAGS_STAMP))
endif

$(BUILD)/obj/%.o: src/%.c $(FLAGS_STAMP)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) $(WS_CFLAGS) $(FEATURE_CFLAGS) -MMD -MP -c $< -o $@

$(STATIC): $(LIB_OBJS)
	@mkdir -p $(dir $@)
	rm -f $@
	ar rcs $@ $^

$(SHARED): $(LIB_OBJS)
	$(CC) $(CFLAGS) -shared -Wl,-soname,$(SONAME) -o $@ $^ $(LDFLAGS) $(LIBS)
	ln -sf libwindshear.so.$(VERSION) $(BUILD)/$(SONAME)
	ln -sf libwindshear.so.$(VERSION) $(BUILD)/libwindshear.so

# Programs link the static library so they run from the tree.
$(BUILD)/bin/%: tools/%.c tools/ws_tool_file.h $(STATIC)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) $(WS_CFLAGS) $< -o $@ $(STATIC) $(LDFLAGS) $(LIBS)

$(BUILD)/examples/%: examples/%.c $(STATIC)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) $(WS_CFLAGS) $< -o $@ $(STATIC) $(LDFLAGS) $(LIBS)

$(BUILD)/bench/%: bench/%.c $(wildcard bench/*.h) $(STATIC)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) $(WS_CFLAGS) $< -o $@ $(STATIC) $(LDFLAGS) $(LIBS) -lpthread

tools: $(TOOLS)
examples: $(EXAMPLES) $(if $(filter 1,$(WITH_FORTRAN)),fortran)

# ---- Fortran: module (bindings/fortran), example, test ----------------------
# windshear.mod goes to $(BUILD)/fortran (-J); a host compiles windshear.f90
# itself (doc/fortran.md).  The programs link the static library.
FBUILD    := $(BUILD)/fortran
FMOD_OBJ  := $(FBUILD)/windshear.o
FEXAMPLE  := $(BUILD)/examples/legacy_host_f
FTEST     := $(FBUILD)/test_fortran

$(FMOD_OBJ): bindings/fortran/windshear.f90 $(FFLAGS_STAMP)
	@mkdir -p $(dir $@)
	$(FC) $(FFLAGS) $(WS_FFLAGS) -std=f2003 -J$(FBUILD) -c $< -o $@

$(FEXAMPLE): examples/legacy_host.f90 $(FMOD_OBJ) $(STATIC)
	@mkdir -p $(dir $@) $(FBUILD)/ex
	$(FC) $(FFLAGS) $(WS_FFLAGS) -std=f2008 -I$(FBUILD) -J$(FBUILD)/ex $< \
	    $(FMOD_OBJ) -o $@ $(STATIC) $(LDFLAGS) $(LIBS)

$(FBUILD)/layout.o: tests/fortran/layout.c include/windshear.h $(FLAGS_STAMP)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) $(WS_CFLAGS) -c $< -o $@

$(FTEST): tests/fortran/test_fortran.f90 $(FMOD_OBJ) $(FBUILD)/layout.o $(STATIC)
	@mkdir -p $(FBUILD)/t
	$(FC) $(FFLAGS) $(WS_FFLAGS) -std=f2008 -I$(FBUILD) -J$(FBUILD)/t $< \
	    $(FMOD_OBJ) $(FBUILD)/layout.o -o $@ $(STATIC) $(LDFLAGS) $(LIBS)

ifeq ($(WITH_FORTRAN),1)
fortran: $(FMOD_OBJ) $(FEXAMPLE)

# The test program, then the Fortran example against the C one: the same
# final x and h (printed to 1 m; a difference of more than 1 m fails).
test-fortran: $(FTEST) $(FEXAMPLE) $(BUILD)/examples/legacy_host
	@echo "== $(FTEST)"; $(TEST_WRAP) $(abspath $(FTEST)) data $(FBUILD)
	@echo "== $(FEXAMPLE) against $(BUILD)/examples/legacy_host"; \
	f=$$($(TEST_WRAP) $(abspath $(FEXAMPLE))) && \
	c=$$($(abspath $(BUILD))/examples/legacy_host) && echo "$$f" && \
	{ echo "$$f"; echo "$$c"; } | grep -o -- '= *-*[0-9][0-9]*' | tr -d '= ' | \
	awk '{ v[NR] = $$1 } END { if (NR != 12) { \
	    print "test-fortran: expected 6 numbers from each example, got " NR; exit 1 } \
	  for (i = 1; i <= 6; i++) { d = v[i] - v[i + 6]; if (d > 1 || d < -1) { \
	    print "test-fortran: legacy_host.f90 differs from legacy_host.c: " \
	      v[i] " vs " v[i + 6]; exit 1 } } \
	  print "legacy_host.f90 prints the numbers of legacy_host.c (to 1 m)" }'
else
fortran test-fortran:
	@echo "$@: skipped: no Fortran 2003 compiler ($(FC)) found (apt-get install gfortran, or FC=...)"
endif

# ---- demo: built-in aircraft, bundled data, RK4; a C compiler is enough ----
demo: $(BUILD)/examples/demo
	$(abspath $(BUILD))/examples/demo

# ---- tests ------------------------------------------------------------------
SUDO := $(shell [ "$$(id -u)" = 0 ] && echo "" || (command -v sudo >/dev/null 2>&1 && echo sudo || echo NONE))
APT_PKGS := libcmocka-dev libsundials-dev libnetcdf-dev netcdf-bin pkg-config

deps:
	@missing=""; \
	[ -f /usr/include/cmocka.h ] || missing="$$missing libcmocka-dev"; \
	[ -n "$(SUNDIALS_PREFIX)" ] || [ -f /usr/include/cvode/cvode.h ] || missing="$$missing libsundials-dev"; \
	[ -f /usr/include/netcdf.h ] || missing="$$missing libnetcdf-dev"; \
	command -v ncgen >/dev/null 2>&1 || missing="$$missing netcdf-bin"; \
	command -v pkg-config >/dev/null 2>&1 || missing="$$missing pkg-config"; \
	if [ -n "$$missing" ]; then \
	  if [ "$(SUDO)" = "NONE" ]; then \
	    echo "make test needs:$$missing"; \
	    echo "run: sudo apt-get install -y$$missing"; exit 1; \
	  fi; \
	  echo "installing:$$missing"; \
	  $(SUDO) apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq $$missing; \
	fi
	@$(PYTHON) -c 'import numpy, pytest, matplotlib' 2>/dev/null || \
	  { echo "installing numpy, pytest and matplotlib for the Python tests and plots"; \
	    $(PYTHON) -m pip install -q numpy pytest matplotlib 2>/dev/null || \
	    $(PYTHON) -m pip install -q --break-system-packages numpy pytest matplotlib; }

# The dependencies are installed first, then make runs again so that the
# feature probes see them.
test: deps
	@$(MAKE) --no-print-directory test-c test-fortran test-python

$(BUILD)/tests/%: tests/%.c tests/test_util.h $(STATIC)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) $(WS_CFLAGS) $(FEATURE_CFLAGS) \
	    -DWS_TEST_OUTDIR='"$(BUILD)"' $< -o $@ $(STATIC) \
	    $(LDFLAGS) -lcmocka $(LIBS)

# examples that check themselves (exit 1 when their comparison fails)
CHECKED_EXAMPLES := $(BUILD)/examples/own_equations

test-c: $(TESTS) $(TOOLS) $(SHARED) $(CHECKED_EXAMPLES)
	@fail=0; for t in $(TESTS) $(CHECKED_EXAMPLES); do \
	  case $$t in /*) p=$$t ;; *) p=./$$t ;; esac; \
	  echo "== $$t"; $(TEST_WRAP) $$p || fail=1; \
	done; \
	if [ $$fail -ne 0 ]; then echo "C TESTS FAILED"; exit 1; fi; \
	echo "all C test programs passed"

test-python: $(SHARED)
	@if [ -d tests/python ]; then \
	  WS_LIBRARY=$(abspath $(SHARED)) $(PYTHON) -m pytest -q tests/python; \
	fi

# test-fortran too (skipped without gfortran): a Fortran mirror smaller than
# the C struct would show up as a stack-buffer overflow here.
# float-cast-overflow is not in GCC's "undefined": a NaN or huge double
# converted to an integer (a grid or table index) is UB all the same.
ASAN_SAN := address,undefined,float-cast-overflow
ASAN_FLAGS := -O1 -g -fsanitize=$(ASAN_SAN) -fno-sanitize-recover=all -fno-omit-frame-pointer
asan:
	@$(MAKE) --no-print-directory BUILD=build-asan \
	  CFLAGS="$(ASAN_FLAGS)" FFLAGS="$(ASAN_FLAGS)" \
	  LDFLAGS="-fsanitize=$(ASAN_SAN)" test-c test-fortran

# ThreadSanitizer over the programs that run sims on several threads (the
# sweep's pool, ws-study -j 2): one handle per thread and read-only
# shared winds must show no data race.
TSAN_TESTS := test_sweep test_study
tsan:
	@$(MAKE) --no-print-directory BUILD=build-tsan \
	  CFLAGS="-O1 -g -fsanitize=thread" LDFLAGS="-fsanitize=thread" \
	  TESTS="$(addprefix build-tsan/tests/,$(TSAN_TESTS))" \
	  TEST_WRAP="env TSAN_OPTIONS=halt_on_error=1" test-c

valgrind:
	@$(MAKE) --no-print-directory BUILD=build-vg CFLAGS="-O1 -g" FFLAGS="-O1 -g" \
	  TEST_WRAP="valgrind -q --error-exitcode=99 --leak-check=full" test-c test-fortran

# ---- fuzzing (clang / libFuzzer) ---------------------------------------------
FUZZ_SECONDS ?= 60
fuzz:
	@if [ -f tests/fuzz/Makefile.inc ]; then \
	  $(MAKE) --no-print-directory -f Makefile -f tests/fuzz/Makefile.inc fuzz-run \
	    FUZZ_SECONDS=$(FUZZ_SECONDS); \
	else echo "no fuzz targets yet"; fi

# ---- benchmarks ---------------------------------------------------------------
bench: $(BENCHES)
	@for b in $(BENCHES); do ./$$b || exit 1; done

# ---- symbols: the library must not print, exit or abort -----------------------
check-symbols: $(STATIC)
	@bad=$$(nm -u $(LIB_OBJS) | grep -E ' (printf|puts|putchar|fprintf|fputs|perror|exit|_exit|abort|setlocale|signal)$$' || true); \
	if [ -n "$$bad" ]; then echo "forbidden calls in library objects:"; echo "$$bad"; exit 1; fi; \
	echo "check-symbols: no printing, exiting or aborting in the library"

# ---- install ------------------------------------------------------------------
# Regenerated on every install: it records PREFIX, which may differ per call.
$(BUILD)/windshear.pc: windshear.pc.in include/windshear.h FORCE
	@mkdir -p $(dir $@)
	sed -e 's|@PREFIX@|$(PREFIX)|' -e 's|@LIBDIR@|$(LIBDIR)|' \
	    -e 's|@INCLUDEDIR@|$(INCLUDEDIR)|' -e 's|@VERSION@|$(VERSION)|' \
	    -e 's|@DATADIR@|$(DATADIR)|' \
	    -e 's|@LIBS_PRIVATE@|$(LIBS)|' $< > $@

install: lib tools $(BUILD)/windshear.pc
	install -d $(DESTDIR)$(INCLUDEDIR) $(DESTDIR)$(LIBDIR) $(DESTDIR)$(PKGCONFIGDIR) $(DESTDIR)$(BINDIR)
	install -m 644 include/windshear.h $(DESTDIR)$(INCLUDEDIR)/
	install -m 644 bindings/fortran/windshear.f90 $(DESTDIR)$(INCLUDEDIR)/
	install -m 644 $(STATIC) $(DESTDIR)$(LIBDIR)/
	install -m 755 $(SHARED) $(DESTDIR)$(LIBDIR)/
	ln -sf libwindshear.so.$(VERSION) $(DESTDIR)$(LIBDIR)/$(SONAME)
	ln -sf libwindshear.so.$(VERSION) $(DESTDIR)$(LIBDIR)/libwindshear.so
	install -m 644 $(BUILD)/windshear.pc $(DESTDIR)$(PKGCONFIGDIR)/
	$(if $(TOOLS),install -m 755 $(TOOLS) $(DESTDIR)$(BINDIR)/)
	# the bundled SYNTHETIC grids and aircraft files, for the tools' -d and
	# --aircraft-file (pkg-config --variable=datadir windshear)
	install -d $(DESTDIR)$(DATADIR)/aircraft
	install -m 644 data/README.md $(wildcard data/*.wsg) $(DESTDIR)$(DATADIR)/
	install -m 644 $(wildcard data/aircraft/*.txt) $(DESTDIR)$(DATADIR)/aircraft/

uninstall:
	rm -f $(DESTDIR)$(INCLUDEDIR)/windshear.h $(DESTDIR)$(INCLUDEDIR)/windshear.f90 \
	      $(DESTDIR)$(LIBDIR)/libwindshear.* \
	      $(DESTDIR)$(PKGCONFIGDIR)/windshear.pc \
	      $(addprefix $(DESTDIR)$(BINDIR)/,$(notdir $(TOOLS)))
	rm -rf $(DESTDIR)$(DATADIR)

# The link line for a program against build/libwindshear.a:
#   cc -std=c99 -Iinclude ex.c build/libwindshear.a $(make -s print-libs)
print-libs:
	@echo "$(LIBS)"

config:
	@echo "version      $(VERSION) (soname $(SONAME))"
	@echo "CC           $(CC)"
	@echo "CFLAGS       $(CFLAGS) $(WS_CFLAGS) $(FEATURE_CFLAGS)"
	@echo "WITH_CVODE   $(WITH_CVODE)$(if $(filter 1,$(WITH_CVODE)), (SUNDIALS $(or $(SUNDIALS_MAJOR),?).x$(if $(SUNDIALS_PREFIX), under $(SUNDIALS_PREFIX))))"
	@echo "WITH_NETCDF  $(WITH_NETCDF)"
	@echo "WITH_FORTRAN $(WITH_FORTRAN) (FC $(FC))"
	@echo "LIBS         $(LIBS)"

clean:
	rm -rf build build-asan build-vg build-tsan build-fuzz

FORCE:

-include $(LIB_OBJS:.o=.d)
