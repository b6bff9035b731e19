# proofs/proofs.mk: `make proofs` runs every proof target the proof fragments register in
# PROOF_TARGETS (proofs/frama.mk: Frama-C Eva and WP; proofs/static.mk: MISRA, analyzers, stack,
# coverage, fuzzing), every one even when an earlier one fails, then fails unless every
# proofs/results/*.json reports "ok": true.

.PHONY: proofs proofs-summary
proofs: setup lib
	@rc=0; for t in $(PROOF_TARGETS); do echo "== make $$t"; \
	  $(MAKE) --no-print-directory $$t || { echo "== make $$t FAILED"; rc=1; }; done; \
	  $(MAKE) --no-print-directory proofs-summary || rc=1; exit $$rc

proofs-summary:
	@$(PY) proofs/summary.py proofs/results
