# analysis/golden.mk: golden vectors from the independent reference model (included by Makefile).
#   make golden             regenerate tests/data/golden/*.{json,txt} from analysis/reference.py
#   make test-golden-fresh  regenerate into $(BUILD)/golden-fresh and require byte equality with
#                           the committed files (and no stale committed file); then regenerate
#                           again with numpy's SIMD dispatch off and OpenBLAS's oldest x86-64
#                           kernel, and require the same bytes: the vectors must not depend on
#                           the CPU the generator runs on (BLAS kernels and numpy's SIMD
#                           transcendental functions differ in the last bit between CPUs)

GOLDEN_DIR := tests/data/golden
GOLDEN_FRESH := $(BUILD)/golden-fresh
GOLDEN_PORTABLE := $(BUILD)/golden-portable
GOLDEN_PORTABLE_ENV := NPY_DISABLE_CPU_FEATURES="X86_V3 X86_V4 AVX512_ICL AVX512_SPR" OPENBLAS_CORETYPE=Prescott

.PHONY: golden test-golden-fresh
golden:
	$(PY) -m analysis.golden --out $(GOLDEN_DIR)

test-golden-fresh:
	@rm -rf $(GOLDEN_FRESH)
	@$(PY) -m analysis.golden --out $(GOLDEN_FRESH)
	@pass=0; fail=0; \
	for f in $(GOLDEN_FRESH)/*.json $(GOLDEN_FRESH)/*.txt; do \
	  b=$$(basename $$f); \
	  if cmp -s $$f $(GOLDEN_DIR)/$$b; then pass=$$((pass+1)); \
	  else fail=$$((fail+1)); echo "FAIL $(GOLDEN_DIR)/$$b differs from a fresh regeneration (make golden)"; fi; \
	done; \
	for f in $(GOLDEN_DIR)/*.json $(GOLDEN_DIR)/*.txt; do \
	  [ -e $(GOLDEN_FRESH)/$$(basename $$f) ] || { fail=$$((fail+1)); echo "FAIL stale $$f"; }; \
	done; \
	echo "$$pass passed, $$fail failed"; [ $$fail -eq 0 ]
	@rm -rf $(GOLDEN_PORTABLE)
	@$(GOLDEN_PORTABLE_ENV) $(PY) -m analysis.golden --out $(GOLDEN_PORTABLE) > /dev/null
	@fail=0; for f in $(GOLDEN_FRESH)/*; do \
	  cmp -s $$f $(GOLDEN_PORTABLE)/$$(basename $$f) || { fail=$$((fail+1)); \
	    echo "FAIL $$(basename $$f) depends on the CPU: it differs with $(GOLDEN_PORTABLE_ENV)"; }; \
	done; \
	echo "golden: portable across CPUs ($(GOLDEN_PORTABLE_ENV)): $$fail files differ"; [ $$fail -eq 0 ]

TEST_TARGETS += test-golden-fresh
