# proofs/frama.mk: Frama-C on the kernel (included by the top-level Makefile).
#
#   make proofs-eva   Eva (absence of run-time errors) over every public entry point, two harness
#                     families: (a) the whole validated input domain, (b) any 64-bit pattern in
#                     every double (NaN, +-Inf included); alarms Eva leaves open are sent to WP.
#                     -> proofs/results/eva.json
#   make proofs-wp    WP on the ACSL contracts of every public function (and the internal ones
#                     they call), IEEE float model (-wp-model Typed+float), Qed + cvc5 + z3.
#                     -> proofs/results/wp.json
#   make proofs-wp-real-blends  the cosine blends on the real-number model (proofs/real/): in
#                     [0, 1], non-decreasing, Lipschitz; and broken copies not proved
#                     -> proofs/results/wp_real_blends.json (not float evidence)
#   make proofs-wp-real-skips   the scan's skip tests sound on the real-number model (orb,
#                     distance, SSM reach, far2, window box and seed); and broken copies not
#                     proved -> proofs/results/wp_real_skips.json (not float evidence)
#   make proofs-wp-real-scan    the scan's bookkeeping on the real-number model, from the skip
#                     lemmas of pg_real_skips.c: the extreme orb ratio, window psi and SSM gamma
#                     are at least every pair's, the minimum distance at most every pair's, the
#                     zone set if a pair is inside; and broken copies not proved
#                     -> proofs/results/wp_real_scan.json (not float evidence)
#   make proofs-wp-real-rounding  the scan's skip tests (orb, distance, far2, window box and
#                     seed, SSM reach) on IEEE doubles, each operation's rounding stated as a
#                     hypothesis (real-number model, rounding modelled); and broken copies not proved
#                     -> proofs/results/wp_real_rounding.json
#   make proofs-wp-real  the same contracts on the real-number model (rounding ignored: never
#                     float evidence) -> build/frama (not gated, not in PROOF_TARGETS)
#
# Each target fails when its result is not ok; proofs/summary.py then gates every result file.
# "ok" means: every alarm and every goal not proved is listed, with its reason, in
# proofs/wp/unproved.json or proofs/eva/known_alarms.json, and nothing else fails (a new alarm or
# unproved goal, or a listed one that no longer occurs, fails). PG_PROOFS_STRICT=1 (the default)
# makes "ok" require zero unproved goals and zero alarms, as the issue asks; PG_PROOFS_STRICT=0
# accepts a listed reason (development only). proofs/README.md says what is proved and trusted.
PG_PROOFS_STRICT ?= 1
export PG_PROOFS_STRICT

FRAMAC ?= frama-c
PG_FC_BUILD := $(BUILD)/frama
# the logic definitions are read before every kernel source; C compilers never see them
PG_FC_CPP := -cpp-extra-args="-Ikernel/include -Ikernel/src -Iproofs/eva -include proofs/acsl/pg_logic.h"
PG_FC_KERNEL := $(KERNEL_SRC)
# the sources whose functions carry proved contracts (every function of each source is in the run)
PG_WP_SOURCES ?= kernel/src/pg_check.c kernel/src/pg_config.c kernel/src/pg_orb.c \
  kernel/src/pg_window.c kernel/src/pg_fuse.c kernel/src/pg_ssm.c kernel/src/pg_phase.c \
  kernel/src/pg_status.c kernel/src/pg_version.c kernel/src/pg_input_clear.c \
  kernel/src/pg_path.c kernel/src/pg_input_check.c kernel/src/pg_step_checks.c \
  kernel/src/pg_step.c
# functions whose contracts the run does not prove (-wp-skip-fct; run_wp.py lists each in wp.json
# as not in the run, with its reason from proofs/wp/unproved.json, and wp.json is then not ok)
PG_WP_SKIP_FCT ?=
PG_WP_TIMEOUT ?= 5
PG_WP_PAR ?= 2
# WP sessions at once, each over a shard of PG_WP_SOURCES (-wp-par is shared out between them):
# WP builds a session's goals on one core, which is most of a replay from the cache
PG_WP_JOBS ?= 2
PG_WP_PROVERS ?= qed,cvc5,z3w
# WP cache (committed): prover results keyed by a digest of each goal, prover and limits, so a
# replay runs a prover only for goals that changed. replay: use it, never write it (CI);
# update: use it and add what was run (make proofs-wp PG_WP_CACHE=update, then commit it)
PG_WP_CACHE ?= replay
PG_WP_CACHE_DIR ?= proofs/wp/cache
# longer prover times for a few functions whose goals need them (cvc5 answers "unknown" when its
# per-check limit runs out): the IEEE quotients of fuse_weight and rate_used, proved in 9 to 20 s;
# the mean of two weights; pg_window_pair's loop invariants and one assertion of
# pg_phase_advance_valid (3 to 10 s); in pg_step's scan over pairs, pair_detail's state
# postcondition (30 s), pg_step's precondition of pg_step_advance after the laws' writes to *out
# (a frame proof, 35 s), the contact clauses' float steps (orb_may_exceed, point_reach, 5 to 10 s
# idle) and goals of 5 to 15 s in the other scan functions. The replay from the cache is not
# slower.
PG_WP_FCT_TIMEOUT ?= fuse_weight:30,rate_used:30,fuse_mean:20,pg_window_pair:20,pg_phase_advance_valid:20,pg_orb_blend:20,pg_orb_shaped:20,pg_window_blend:20,pg_orb_ratio:60,pg_orb_pair:20,pg_check_kappa:20,orb_thresholds_ok:20,pg_path_fill_point:20,pg_step_checks:30,pg_step_advance:20,pg_step:60,pair_detail:60,scan_point:60,scan_window:20,step_laws:30,window_psi_at:20,evaluate:30,pair_orb:30,point_reach:30,orb_may_exceed:30,maybe_closer:20,point_at_rest:20,keypoints_prepare:10,ssm_pair_hit:10,ssm_pair:10
PG_WP_COMMON := -wp -wp-rte -warn-special-float none -wp-prover $(PG_WP_PROVERS) \
  -wp-timeout $(PG_WP_TIMEOUT) -wp-fct-timeout $(PG_WP_FCT_TIMEOUT) -wp-par $(PG_WP_PAR) \
  $(if $(PG_WP_SKIP_FCT),-wp-skip-fct $(PG_WP_SKIP_FCT)) \
  -wp-no-warn-memory-model \
  -wp-cache $(PG_WP_CACHE) -wp-cache-dir $(PG_WP_CACHE_DIR)
PG_EVA_OPTS ?= -eva-precision 1 -eva-split-return auto -eva-warn-undefined-pointer-comparison none
# Eva sessions at once (one per core; CI has 2): the harnesses are independent
PG_EVA_JOBS ?= 2
export PG_EVA_JOBS

# Both are gated: Eva (0 alarms, 2.5 to 5 min on one core) and WP replayed from the committed
# cache (about 15 min in two sessions): every goal of every function of PG_WP_SOURCES proved.
PROOF_TARGETS += proofs-eva proofs-wp proofs-wp-real-blends proofs-wp-real-skips \
  proofs-wp-real-scan proofs-wp-real-rounding

.PHONY: proofs-eva proofs-wp proofs-wp-real proofs-wp-real-blends proofs-wp-real-skips \
  proofs-wp-real-scan proofs-wp-real-rounding proofs-frama-clean

proofs-eva:
	@mkdir -p $(PG_FC_BUILD) proofs/results
	@$(PY) proofs/eva/run_eva.py --frama-c $(FRAMAC) --out $(PG_FC_BUILD) \
	  --result proofs/results/eva.json --cpp '$(PG_FC_CPP)' --sources $(PG_FC_KERNEL) \
	  --eva-opts '$(PG_EVA_OPTS)'

proofs-wp:
	@mkdir -p $(PG_FC_BUILD) proofs/results $(PG_WP_CACHE_DIR)
	@$(PY) proofs/wp/run_wp.py --frama-c $(FRAMAC) --out $(PG_FC_BUILD) --model 'Typed+float' \
	  --result proofs/results/wp.json --cpp '$(PG_FC_CPP)' --sources $(PG_WP_SOURCES) \
	  --jobs $(PG_WP_JOBS) --wp-opts '$(PG_WP_COMMON)'

proofs-wp-real:
	@mkdir -p $(PG_FC_BUILD) $(PG_WP_CACHE_DIR)
	@$(PY) proofs/wp/run_wp.py --frama-c $(FRAMAC) --out $(PG_FC_BUILD) --model 'Typed+real' \
	  --result $(PG_FC_BUILD)/wp-real.json --cpp '$(PG_FC_CPP)' --sources $(PG_WP_SOURCES) \
	  --jobs $(PG_WP_JOBS) --wp-opts '$(PG_WP_COMMON)'

# the real-number proofs of proofs/real/ (lemmas and lemma functions, never compiled): every goal
# proved from the cache in seconds; the broken copies run without it (check_broken.py). First,
# the kernel code they restate must be unchanged since its tables were last read
# (model_sources.py: fingerprints in proofs/real/model_sources.json)
PG_WP_REAL_OPTS := -wp -wp-prover $(PG_WP_PROVERS) -wp-timeout 10 -wp-par $(PG_WP_PAR)
PG_WP_REAL_CACHE = -wp-cache $(PG_WP_CACHE) -wp-cache-dir $(PG_WP_CACHE_DIR)
PG_WP_REAL_NOTE_rounding := every operation's IEEE-754 binary64 rounding stated as a hypothesis \
  (rel, mono; proofs/real/pg_real_rounding.c)
# pg_real_scan.c includes pg_real_skips.c, whose lemma functions proofs-wp-real-skips proves: WP
# proves only the functions pg_real_scan.c defines (m_sqrt, declared only, is trusted)
PG_WP_REAL_FCT_scan = -wp-fct $(shell grep -E '^static [A-Za-z]+ [a-z_0-9]+' \
  proofs/real/pg_real_scan.c | grep -vE ';$$' | cut -d' ' -f3 | sed -E 's/[^a-z_0-9].*//' \
  | paste -sd, -)
proofs-wp-real-blends proofs-wp-real-skips proofs-wp-real-scan proofs-wp-real-rounding: proofs-wp-real-%:
	@mkdir -p $(PG_FC_BUILD)/real-$* proofs/results $(PG_WP_CACHE_DIR)
	@$(PY) proofs/real/model_sources.py --check
	@$(PY) proofs/wp/run_wp.py --frama-c $(FRAMAC) --out $(PG_FC_BUILD)/real-$* --model 'Typed+real' \
	  --result proofs/results/wp_real_$*.json --cpp '' --sources proofs/real/pg_real_$*.c \
	  --jobs 1 --standalone --model-note "$(PG_WP_REAL_NOTE_$*)" \
	  --wp-opts '$(PG_WP_REAL_OPTS) $(PG_WP_REAL_FCT_$*) $(PG_WP_REAL_CACHE)'
	@$(PY) proofs/real/check_broken.py --frama-c $(FRAMAC) --source proofs/real/pg_real_$*.c \
	  --out $(PG_FC_BUILD)/real-$* --result proofs/results/wp_real_$*.json --wp-opts '$(PG_WP_REAL_OPTS)'

proofs-frama-clean:
	rm -rf $(PG_FC_BUILD)
