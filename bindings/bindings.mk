# bindings/bindings.mk: the installable C library (install), the C++17 wrapper and its tests
# (test-install, test-cpp), the numbered C++ examples (examples), the benchmark (bench) and the
# worst-case timing test (test-wcet). Included by the top Makefile.

PREFIX ?= /usr/local
DESTDIR ?=
CXX_GCC ?= g++
CXX_CLANG ?= $(shell command -v clang++-19 || command -v clang++)
EIGEN_INC ?= $(shell pkg-config --cflags-only-I eigen3 2>/dev/null | sed 's/^-I//' || echo /usr/include/eigen3)

# version and soname from the one header that states them; before 1.0 a minor release may change
# the structs' layout, so the soname carries MAJOR.MINOR
PG_VERSION := $(shell sed -n 's/^\#define PG_VERSION_STRING "\([0-9.]*\)".*/\1/p' kernel/include/phaseguard/phaseguard.h)
PG_VERSION_MAJOR := $(word 1,$(subst ., ,$(PG_VERSION)))
PG_VERSION_MINOR := $(word 2,$(subst ., ,$(PG_VERSION)))
PG_SONAME := libphaseguard.so.$(PG_VERSION_MAJOR).$(PG_VERSION_MINOR)
LIB_VERSIONED := $(BUILD)/lib/libphaseguard.so.$(PG_VERSION)
PG_PUBLIC_HDR := $(sort $(wildcard kernel/include/phaseguard/*.h))
PG_CPP_HDR := $(sort $(wildcard bindings/cpp/include/phaseguard/*.hpp))
PG_PREFIX = $(abspath $(PREFIX))
PG_SIZEOF_VOID_P := $(shell echo __SIZEOF_POINTER__ | $(CC) -E -P - 2>/dev/null | tail -1)

# C++ flags of the wrapper's tests and the examples: exception- and RTTI-free, warnings are errors
PG_CXXWARN := -std=c++17 -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow \
  -Wold-style-cast -Werror
PG_CXXFLAGS := $(PG_CXXWARN) -fno-exceptions -fno-rtti $(PG_FP) -O2 -Ibindings/cpp/include \
  -Ikernel/include -isystem $(EIGEN_INC)

$(LIB_VERSIONED): $(KERNEL_OBJ)
	@mkdir -p $(dir $@)
	$(CC) -shared -Wl,-soname,$(PG_SONAME) -o $@ $^ -lm

.PHONY: install test-install test-cpp
# installs headers (C and C++), the static and the versioned shared library with its links, a
# pkg-config file and a CMake package (find_package(phaseguard), phaseguard::phaseguard)
install: lib $(LIB_VERSIONED)
	@test -n "$(PG_VERSION)" || { echo "install: no PG_VERSION_STRING in phaseguard.h"; exit 1; }
	install -d $(DESTDIR)$(PG_PREFIX)/include/phaseguard $(DESTDIR)$(PG_PREFIX)/lib/pkgconfig \
	  $(DESTDIR)$(PG_PREFIX)/lib/cmake/phaseguard
	install -m 644 $(PG_PUBLIC_HDR) $(PG_CPP_HDR) $(DESTDIR)$(PG_PREFIX)/include/phaseguard/
	install -m 644 $(LIB_STATIC) $(DESTDIR)$(PG_PREFIX)/lib/
	install -m 755 $(LIB_VERSIONED) $(DESTDIR)$(PG_PREFIX)/lib/
	ln -sf libphaseguard.so.$(PG_VERSION) $(DESTDIR)$(PG_PREFIX)/lib/$(PG_SONAME)
	ln -sf $(PG_SONAME) $(DESTDIR)$(PG_PREFIX)/lib/libphaseguard.so
	sed -e 's|@PREFIX@|$(PG_PREFIX)|' -e 's|@VERSION@|$(PG_VERSION)|' \
	  bindings/install/phaseguard.pc.in > $(DESTDIR)$(PG_PREFIX)/lib/pkgconfig/phaseguard.pc
	sed -e 's|@VERSION@|$(PG_VERSION)|' -e 's|@SONAME_FILE@|$(PG_SONAME)|' \
	  -e 's|@REAL_FILE@|libphaseguard.so.$(PG_VERSION)|' bindings/install/phaseguardConfig.cmake.in \
	  > $(DESTDIR)$(PG_PREFIX)/lib/cmake/phaseguard/phaseguardConfig.cmake
	sed -e 's|@VERSION@|$(PG_VERSION)|' -e 's|@VERSION_MAJOR@|$(PG_VERSION_MAJOR)|' \
	  -e 's|@VERSION_MINOR@|$(PG_VERSION_MINOR)|' -e 's|@SIZEOF_VOID_P@|$(PG_SIZEOF_VOID_P)|' \
	  bindings/install/phaseguardConfigVersion.cmake.in \
	  > $(DESTDIR)$(PG_PREFIX)/lib/cmake/phaseguard/phaseguardConfigVersion.cmake

# installs into a temporary prefix and builds consumers against it with pkg-config and CMake
test-install: lib
	@tmp=$$(mktemp -d) && trap 'rm -rf "$$tmp"' EXIT && \
	  $(MAKE) --no-print-directory install PREFIX="$$tmp/prefix" >/dev/null && \
	  bash tests/install/test_install.sh "$$tmp/prefix" $(PG_VERSION) $(PG_SONAME)

# the wrapper's tests, built by g++ and clang++ with warnings as errors, run against the static lib
test-cpp: lib
	@mkdir -p $(BUILD)/cpp
	@set -e; for cxx in $(CXX_GCC) $(CXX_CLANG); do \
	  name=$$(basename $$cxx); echo "-- $$name"; \
	  $$cxx $(PG_CXXFLAGS) tests/cpp/test_wrapper.cpp $(LIB_STATIC) -lm -o $(BUILD)/cpp/test_wrapper_$$name; \
	  $(BUILD)/cpp/test_wrapper_$$name; \
	done

TEST_TARGETS += test-install test-cpp

# ---- numbered C++ examples ---------------------------------------------------------------------
# MuJoCo's C library comes from the mujoco wheel (headers in its include/, libmujoco.so.* beside
# them), found through the venv's python at build time and linked with an rpath to it
PG_MUJOCO_DIR = $(shell $(PY) -c "import mujoco, os; print(os.path.dirname(mujoco.__file__))" 2>/dev/null)
PG_MUJOCO_LIB = $(firstword $(wildcard $(PG_MUJOCO_DIR)/libmujoco.so.*))
PG_FRANKA_DIR = $(shell $(PY) -c "import gymnasium_robotics, os; print(os.path.join(os.path.dirname(gymnasium_robotics.__file__), 'envs', 'assets', 'kitchen_franka', 'franka_assets'))" 2>/dev/null)
PG_EXAMPLES := $(patsubst examples/%/main.cpp,%,$(sort $(wildcard examples/[0-9][0-9]_*/main.cpp)))

.PHONY: examples
# builds every examples/NN_name/main.cpp (g++, the wrapper's warning flags) and runs it; an
# example with a scene.xml.in gets that scene, with @FRANKA@ filled in, as its argument
examples: lib
	@test -n "$(PG_MUJOCO_LIB)" || { echo "examples: no libmujoco.so.* in the mujoco wheel (make setup)"; exit 1; }
	@set -e; for ex in $(PG_EXAMPLES); do \
	  dir=$(BUILD)/examples/$$ex; mkdir -p $$dir; echo "-- $$ex"; \
	  $(CXX_GCC) $(PG_CXXFLAGS) -isystem $(PG_MUJOCO_DIR)/include examples/$$ex/main.cpp \
	    $(LIB_STATIC) $(PG_MUJOCO_LIB) -Wl,-rpath,$(PG_MUJOCO_DIR) -lm -o $$dir/$$ex; \
	  args=; if [ -f examples/$$ex/scene.xml.in ]; then \
	    sed 's|@FRANKA@|$(PG_FRANKA_DIR)|g' examples/$$ex/scene.xml.in > $$dir/scene.xml; args=$$dir/scene.xml; fi; \
	  $$dir/$$ex $$args; \
	done

TEST_TARGETS += examples

# ---- kernel equivalence across revisions -------------------------------------------------------
# make kernel-equiv BASE=<rev>: pg_step of the working tree against pg_step of revision BASE on
# EQUIV_COUNT seeded random cases; every output field must be bit-identical. For changes of the
# kernel's internals (speed work) that must not change any result.
BASE ?= HEAD
EQUIV_SEED ?= 1
EQUIV_COUNT ?= 200000
PG_EQUIV := $(BUILD)/equiv

.PHONY: kernel-equiv
kernel-equiv: lib
	@rm -rf $(PG_EQUIV) && mkdir -p $(PG_EQUIV)/base/obj
	@git archive $(BASE) kernel | tar -x -C $(PG_EQUIV)/base
	@for f in $(PG_EQUIV)/base/kernel/src/*.c; do \
	  $(CC) $(PG_FP) $(PG_OPT) -std=c99 -I$(PG_EQUIV)/base/kernel/include -c $$f \
	    -o $(PG_EQUIV)/base/obj/$$(basename $$f .c).o || exit 1; done
	@ld -r -o $(PG_EQUIV)/base.o $(PG_EQUIV)/base/obj/*.o
	@nm --defined-only -g $(PG_EQUIV)/base.o | awk '$$3 ~ /^pg_/ {print $$3, "base_" $$3}' > $(PG_EQUIV)/rename.txt
	@objcopy --redefine-syms=$(PG_EQUIV)/rename.txt $(PG_EQUIV)/base.o
	@$(CC) -std=c99 -O2 -Wall -Wextra -Werror -Ikernel/include tests/equiv/kernel_equiv.c \
	  $(PG_EQUIV)/base.o $(LIB_STATIC) -lm -o $(PG_EQUIV)/kernel_equiv
	@echo "kernel-equiv: working tree against $(BASE) ($$(git rev-parse --short $(BASE)))"
	@$(PG_EQUIV)/kernel_equiv $(EQUIV_SEED) $(EQUIV_COUNT)

# ---- worst-case execution time -----------------------------------------------------------------
.PHONY: test-wcet
# pg_step at the maximum capacities with nothing to skip (docs/wcet.md): checked, timed, reported
test-wcet: lib
	@mkdir -p $(BUILD)/wcet
	@$(CC) -std=c99 $(PG_OPT) $(PG_FP) -Wall -Wextra -Werror -D_POSIX_C_SOURCE=199309L -Ikernel/include \
	  tests/wcet/wcet.c $(LIB_STATIC) -lm -o $(BUILD)/wcet/wcet
	@$(BUILD)/wcet/wcet 2000

TEST_TARGETS += test-wcet

# ---- benchmark ---------------------------------------------------------------------------------
.PHONY: bench
# printed figures (not a test): ns per pg_step beside the floor, the numpy reference and the
# CasADi-generated code measured in the same run, and the binding's overhead; $(OUT)/bench/bench.json
bench: setup lib
	@$(PY) bench/bench.py --build $(BUILD) --out $(OUT) --cc $(CC) --opt="$(PG_OPT)" --lib $(LIB_STATIC)

.PHONY: bench-instr
# instructions per pg_step tick (callgrind), working tree against revision BASE: counts that do not
# depend on the machine's load (bench/instr.py); $(OUT)/bench/instr.json
bench-instr: setup lib
	@$(PY) bench/instr.py --build $(BUILD) --out $(OUT) --cc $(CC) --opt="$(PG_OPT)" --base $(BASE)
