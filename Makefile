# phaseguard: the one entry point. Each target is a thin dispatcher; the work lives in the
# fragments beside the code it builds (kernel/kernel.mk, tests/tests.mk, proofs/proofs.mk, ...).
# Fragments append their test targets to TEST_TARGETS; `make test` runs them all in order.

.DEFAULT_GOAL := help
SHELL := /bin/bash
export PYTHONDONTWRITEBYTECODE := 1

PY := .venv/bin/python
BUILD ?= build
OUT ?= out
CLANG ?= $(shell command -v clang-19 || command -v clang)
TEST_TARGETS :=

# each fragment belongs to the code beside it
include kernel/kernel.mk
-include tests/tests.mk
-include tests/python/python.mk
-include analysis/golden.mk
-include analysis/demo.mk
-include analysis/reach/reach.mk
-include analysis/report.mk
-include proofs/frama.mk
-include proofs/static.mk
-include proofs/proofs.mk
-include sim/sim.mk
-include bindings/bindings.mk

.PHONY: help setup test clean
help:
	@echo "phaseguard make targets:"
	@echo "  setup   install Debian packages (as root), .venv, pinned pip packages, the package"
	@echo "  lib     build the kernel (static + shared) and check it uses no heap/stdio/exit"
	@echo "  test    every test: $(TEST_TARGETS)"
	@echo "  evidence  the main job: certification evidence report (out/evidence)"
	@echo "  proofs  Frama-C, MISRA, analyzers, stack, coverage, libFuzzer (proofs/results)"
	@echo "  demo    the paper's experiments replayed kinematically through the kernel"
	@echo "  reach / reach-full   CasADi worst-case search, bounds, parameter synthesis"
	@echo "  test-sim / experiments-sim / fuzz-sim / hypothesis-sim / replay-sim / bench-sim"
	@echo "  install PREFIX=... / examples / bench / bench-instr BASE=rev / test-wcet / kernel-equiv BASE=rev"
	@echo "  clean   remove build outputs"

setup:
	@bash tools/setup.sh

test: setup lib
	@set -e; for t in $(TEST_TARGETS); do echo "== make $$t"; $(MAKE) --no-print-directory $$t; done
	@echo "== all test targets passed: $(TEST_TARGETS)"

clean:
	rm -rf $(BUILD) build-* $(OUT)
