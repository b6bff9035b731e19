"""Campaigns: deterministic cases, resume, the Dask backend gives the local results, and a
corpus file replays to its recorded outcome."""

import json

import pytest

from sim import campaign, corpus, cpu_fingerprint

LAWS = ["fused_max", "rsz"]


def _rows(path):
    return sorted(json.dumps(r, sort_keys=True) for r in campaign.read_rows(path))


def test_resume_and_dask_matches_local(tmp_path):
    a = tmp_path / "a.jsonl"
    campaign.run(a, seed=3, cases=1, laws=LAWS, duration=(1.0, 1.0), progress=False,
                 corpus_dir=tmp_path / "c")
    s = campaign.run(a, seed=3, cases=2, laws=LAWS, duration=(1.0, 1.0), progress=False,
                     corpus_dir=tmp_path / "c")
    assert len(campaign.read_rows(a)) == 2 * len(LAWS)       # the first case was not rerun
    assert s["laws"]["rsz"]["cases"] == 2
    for f in corpus.files(tmp_path / "c"):
        assert corpus.load(f)["fingerprint"] == cpu_fingerprint.current()
    b = tmp_path / "b.jsonl"
    campaign.run(b, seed=3, cases=2, laws=LAWS, backend="dask", jobs=2, duration=(1.0, 1.0),
                 progress=False, corpus_dir=tmp_path / "c2")
    assert _rows(a) == _rows(b)


def test_corpus_case_replays():
    files = corpus.files()
    assert files, "sim/corpus ships failing cases"
    f = min(files, key=lambda p: corpus.load(p)["scenario"]["duration"])
    ok, want, got = corpus.replay(f)
    assert want["violations"] >= 1
    assert ok, (want, got)


def test_replay_tolerates_last_bits_not_counts():
    want = {k: 1.0 for k in corpus.OUTCOME_KEYS} | {"violations": 2, "contacts": 3}
    assert corpus.match(want, dict(want)) == "exact"
    assert corpus.match(want, want | {"worst_onset_speed": 1.004}) == "close"
    assert corpus.match(want, want | {"worst_onset_speed": 1.05}) == "differs"
    assert corpus.match(want, want | {"violations": 3}) == "differs"
    # recorded with this machine's fingerprint: nothing but bit for bit passes
    assert corpus.match(want, dict(want), same_cpu=True) == "exact"
    assert corpus.match(want, want | {"worst_onset_speed": 1.004}, same_cpu=True) == "differs"


def test_replay_is_exact_on_the_recording_fingerprint(tmp_path):
    f = min(corpus.files(), key=lambda p: corpus.load(p)["scenario"]["duration"])
    doc = corpus.load(f)
    doc.pop("fingerprint", None)
    doc["outcome"]["worst_onset_speed"] *= 1.004  # within PORTABLE_REL
    g = tmp_path / f.name
    g.write_text(json.dumps(doc))
    ok, _, _ = corpus.replay(g)
    assert ok                                     # no fingerprint: tolerated as another CPU's
    corpus.stamp(g)
    assert corpus.load(g)["fingerprint"] == cpu_fingerprint.current()
    ok, _, _ = corpus.replay(g)
    assert not ok                                 # this machine's: must be bit for bit


def test_fingerprint_sees_numpy_dispatch_and_openblas_kernel():
    import subprocess
    import sys
    code = "import json; from sim import cpu_fingerprint as c; print(json.dumps(c.current()))"
    env = {**__import__("os").environ, "NPY_DISABLE_CPU_FEATURES": "X86_V3 X86_V4 AVX512_ICL "
           "AVX512_SPR", "OPENBLAS_CORETYPE": "Prescott"}
    here = cpu_fingerprint.current()
    there = json.loads(subprocess.run([sys.executable, "-c", code], env=env, check=True,
                                      capture_output=True, text=True).stdout)
    assert there["openblas_core"] != here["openblas_core"]  # OpenBLAS names it Katmai
    if "X86_V3" in here["numpy_dispatch"]:
        assert "X86_V3" not in there["numpy_dispatch"]
    assert there != here


def test_replay_detects_a_changed_outcome(tmp_path):
    f = min(corpus.files(), key=lambda p: corpus.load(p)["scenario"]["duration"])
    doc = corpus.load(f)
    doc["outcome"]["worst_onset_speed"] += 0.01
    g = tmp_path / f.name
    g.write_text(json.dumps(doc))
    ok, _, _ = corpus.replay(g)
    assert not ok


@pytest.mark.parametrize("seed", [11])
def test_case_is_deterministic(seed):
    a = campaign.case_task((seed, ("window",), (1.0, 1.0)))
    b = campaign.case_task((seed, ("window",), (1.0, 1.0)))
    assert json.dumps(a, sort_keys=True) == json.dumps(b, sort_keys=True)
