# proofs/static.mk: MISRA C:2012, static analyzers, worst-case stack, coverage (statement,
# branch, MC/DC) and libFuzzer over the kernel (included by Makefile). Each target writes one
# proofs/results/<name>.json (schema: proofs/summary.py) and fails if anything regresses.
# See proofs/README.md, section "Static analysis, stack, coverage and fuzzing".

PROOF_TARGETS += proofs-misra proofs-analyzer proofs-scan-build proofs-stack proofs-coverage \
  proofs-fuzz

PG_GCC ?= gcc
PG_STATIC_PY := $(PY) proofs/static
# the kernel's own flags (kernel/kernel.mk): what is analysed is what ships
PG_ANALYSIS_FLAGS = $(PG_WARN) $(PG_FP) $(PG_OPT) -fPIC -Ikernel/include
# worst-case stack budget of every public entry point [bytes], kernel frames: 4 KiB, a small share
# of a real-time task's stack (16 KiB and up on common RTOS configurations, 8 MiB for a Linux
# thread). pg_step: 408 B before the pair skipping (e3c30f4), up to 4952 B with per-keypoint
# tables, 760 B since they are gone (a 128-bit mask remains); growth beyond the budget fails
PG_STACK_BUDGET ?= 4096
# coverage: the C tests of tests/c (tests/c/build.mk: one program per test_*.c, the golden folder
# as argument; other .c files there would be linked into each)
PG_COV_MAINS ?= $(sort $(wildcard tests/c/test_*.c))
PG_COV_SUPPORT ?= $(filter-out $(PG_COV_MAINS),$(sort $(wildcard tests/c/*.c)))
PG_COV_TEST_CFLAGS ?= $(PG_WARN) $(PG_FP) -Ikernel/include -Itests/c
PG_COV_TEST_ARGS ?= tests/data/golden
# bounded fuzzing campaign in `make proofs` / CI, and the on-demand long one
FUZZ_SECONDS ?= 60
FUZZ_RUNS ?= 0
FUZZ_LONG_SECONDS ?= 3600

.PHONY: proofs-misra proofs-analyzer proofs-scan-build proofs-stack proofs-coverage proofs-fuzz \
  fuzz-long fuzz-seeds proofs-static

# everything of this fragment at once
proofs-static: proofs-misra proofs-analyzer proofs-scan-build proofs-stack proofs-coverage \
  proofs-fuzz

proofs-misra:
	@$(PG_STATIC_PY)/misra.py $(BUILD)/misra

proofs-analyzer:
	@$(PG_STATIC_PY)/analyzers.py gcc $(BUILD)/analyzer $(PG_GCC) -- $(PG_ANALYSIS_FLAGS)

proofs-scan-build:
	@$(PG_STATIC_PY)/analyzers.py scan-build $(BUILD)/scan-build $(CLANG) -- \
	  $(PG_ANALYSIS_FLAGS)

proofs-stack:
	@$(PG_STATIC_PY)/stack.py $(BUILD)/stack $(PG_STACK_BUDGET) $(PG_GCC) -- $(PG_ANALYSIS_FLAGS)

# statement/branch (gcc --coverage, gcovr) and MC/DC (clang -fcoverage-mcdc, llvm-cov) in
# build/coverage and build/mcdc; gaps must be justified in proofs/coverage-justifications.md
proofs-coverage:
	@$(PG_STATIC_PY)/coverage.py $(BUILD) --gcc $(PG_GCC) --clang $(CLANG) \
	  --mains $(PG_COV_MAINS) --support $(PG_COV_SUPPORT) \
	  --cflags="$(PG_WARN) $(PG_FP) -Ikernel/include" --test-cflags="$(PG_COV_TEST_CFLAGS)" \
	  --test-args="$(PG_COV_TEST_ARGS)"

# ---- libFuzzer: clang, ASan + UBSan (no recovery), the kernel compiled in ----------------------
FUZZ_DIR := $(BUILD)/fuzz
FUZZ_BIN := $(FUZZ_DIR)/pg_fuzz
FUZZ_SAN := -fsanitize=fuzzer,address,undefined,float-divide-by-zero,unsigned-integer-overflow \
  -fno-sanitize-recover=all
FUZZ_SRC := proofs/fuzz/pg_fuzz.c
FUZZ_HDR := proofs/fuzz/pg_fuzz_baseline.h

$(FUZZ_BIN): $(FUZZ_SRC) $(FUZZ_HDR) $(KERNEL_SRC) $(KERNEL_HDR)
	@mkdir -p $(dir $@)
	$(CLANG) -std=c99 -g -O1 -Wall -Wextra -Werror $(PG_FP) $(FUZZ_SAN) -Ikernel/include \
	  -Iproofs/fuzz $(FUZZ_SRC) $(KERNEL_SRC) -lm -o $@

proofs-fuzz: $(FUZZ_BIN)
	@$(PG_STATIC_PY)/fuzz.py $(FUZZ_BIN) $(FUZZ_SECONDS) ci $(FUZZ_RUNS)

fuzz-long: $(FUZZ_BIN)
	@$(PG_STATIC_PY)/fuzz.py $(FUZZ_BIN) $(FUZZ_LONG_SECONDS) long

# the committed seed corpus (generated, do not edit by hand)
fuzz-seeds: $(LIB_STATIC)
	@mkdir -p $(FUZZ_DIR) proofs/fuzz/seeds
	$(CC) -std=c99 -Wall -Wextra -Werror -Ikernel/include -Iproofs/fuzz \
	  proofs/fuzz/make_seeds.c $(LIB_STATIC) -lm -o $(FUZZ_DIR)/make_seeds
	$(FUZZ_DIR)/make_seeds proofs/fuzz/seeds
