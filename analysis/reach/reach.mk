# analysis/reach/reach.mk: worst-case search, proved bounds and parameter synthesis (issue 4).
# `make reach` is the default run (structured falsifier grid through the kernel, one ipopt run
# seeded by its best candidate per problem; about 2-3 minutes on 2 idle cores), `make reach-full`
# the exhaustive one (every scenario x objective, finer grid, 4 seeded + 2 random ipopt starts on
# the 5 ms optimiser grid; long); outputs under $(OUT)/reach[-full].
REACH_JOBS ?= 2
REACH_SEED ?= 0

.PHONY: reach reach-full test-reach
reach: setup
	$(PY) -m analysis.reach.run --out $(OUT)/reach --jobs $(REACH_JOBS) --seed $(REACH_SEED)

reach-full: setup
	$(PY) -m analysis.reach.run --full --out $(OUT)/reach-full --jobs $(REACH_JOBS) \
	  --seed $(REACH_SEED)

test-reach:
	$(PY) -m pytest -q tests/python/test_reach.py

TEST_TARGETS += test-reach
