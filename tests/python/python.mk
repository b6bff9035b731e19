# tests/python/python.mk: the Python tests of the bindings and the laws (pytest + Hypothesis).
# `make test-py` runs tests/python (less the files other targets run) with the bounded,
# deterministic `ci` Hypothesis profile and writes $(OUT)/junit/pytest.xml.
# Knobs: PG_TEST_SEED, PG_TEST_COUNT, PG_HYPOTHESIS_PROFILE=dev (see tests/python/conftest.py),
# PYTEST_FLAGS (extra pytest arguments). `make lint-py` runs ruff over the Python sources.

# run by their own targets: test-reach (analysis/reach/reach.mk), test-report (analysis/report.mk)
PY_TEST_IGNORE := tests/python/test_reach.py tests/python/test_report.py
PYTEST_FLAGS ?=

.PHONY: test-py lint-py
test-py:
	@mkdir -p $(OUT)/junit
	$(PY) -m pytest -q -p no:cacheprovider tests/python $(addprefix --ignore=,$(PY_TEST_IGNORE)) \
	  --junitxml=$(OUT)/junit/pytest.xml $(PYTEST_FLAGS)

lint-py:
	.venv/bin/ruff check bindings analysis sim tests bench && echo "lint-py: ruff clean"

TEST_TARGETS += test-py lint-py
