"""Judges one piece of evidence: a requirement's claim against one artefact.

Outcomes: PASS, FAIL, MISSING (the artefact, or what the claim needs inside it, is not there).
By artefact format:

- ``proof-result`` (proofs/summary.py schema): PASS iff ``ok`` is true and every item whose name
  matches a ``select`` pattern (all items if none given) is ok; no matching item: MISSING.
- ``junit``: the test cases whose ``<module>::<name>`` matches a ``select`` pattern; any failed
  or errored: FAIL; none run (none matched, or all skipped): MISSING.
- ``json``: every ``expect`` expression holds; one is false: FAIL; one names a key the file does
  not have: MISSING.
- ``step``: the step that produces the artefact ended ok.

``expect`` expressions read ``<path> <op> <value>`` with spaces around the operator (``~``: the
value, as text, matches a regular expression), where the
path is dotted keys, ``[3]`` an index, ``[*]`` every element, ``[key=value]`` the elements whose
key has that value; ``max(...)``, ``min(...)``, ``len(...)``, ``sum(...)``, ``all(...)`` and
``any(...)`` wrap a path; the value is a JSON literal or ``@table.key`` of the configuration,
or ``$path`` of the artefact itself, optionally scaled (``@robot.user_budget_us * 1000``). A
comparison with a list of values holds if it holds for every element (and the list is not empty).
"""

from __future__ import annotations

import fnmatch
import json
import operator
import re
from dataclasses import dataclass, field
from typing import Any

PASS, FAIL, MISSING = "PASS", "FAIL", "MISSING"

_OPS = {"==": operator.eq, "!=": operator.ne, "<=": operator.le, ">=": operator.ge,
        "<": operator.lt, ">": operator.gt,
        "~": lambda value, pattern: re.search(pattern, str(value)) is not None}
_FUNCS = {"max": max, "min": min, "len": len, "sum": sum, "all": all, "any": any}
_TOKEN = re.compile(r"\[([^\]]*)\]|\.?([^.\[]+)")


class KeyMissingError(LookupError):
    """The path names something the artefact does not hold."""


@dataclass
class Outcome:
    """The judgement of one piece of evidence."""

    status: str
    detail: str
    observed: dict[str, Any] = field(default_factory=dict)


def _literal(text: str, config: dict[str, Any], data: Any = None) -> Any:
    text = text.strip()
    scaled = re.fullmatch(r"(.+?)\s+([*/])\s+([-+0-9.eE]+)", text)
    if scaled:  # "<value> * <number>" or "<value> / <number>", e.g. a unit conversion
        base = _literal(scaled.group(1), config, data)
        factor = float(scaled.group(3))
        return base * factor if scaled.group(2) == "*" else base / factor
    if text.startswith("$"):  # a value of the artefact itself
        return resolve(data, text[1:])
    if text.startswith("@"):
        table, _, key = text[1:].partition(".")
        try:
            return config[table][key]
        except KeyError:
            raise KeyMissingError(f"configuration has no {text[1:]}") from None
    return json.loads(text)


def resolve(data: Any, path: str) -> Any:
    """The value at ``path`` (a list when the path holds ``[*]`` or a filter)."""
    values, many = [data], False
    for m in _TOKEN.finditer(path.strip()):
        index, key = m.group(1), m.group(2)
        nxt: list[Any] = []
        for v in values:
            if key is not None:
                if not isinstance(v, dict) or key not in v:
                    raise KeyMissingError(f"no key {key!r} at {path!r}")
                nxt.append(v[key])
            elif index == "*":
                if not isinstance(v, list):
                    raise KeyMissingError(f"not a list at {path!r}")
                nxt.extend(v)
                many = True
            elif "=" in index:
                # a filter: on a list, its matching elements; on an element, itself if it matches
                k, _, want = index.partition("=")
                pool = v if isinstance(v, list) else [v]
                nxt.extend(e for e in pool
                           if isinstance(e, dict) and str(e.get(k.strip())) == want.strip())
            else:
                try:
                    nxt.append(v[int(index)])
                except (IndexError, KeyError, TypeError, ValueError):
                    raise KeyMissingError(f"no element [{index}] at {path!r}") from None
        if index is not None and "=" in index:
            if not nxt:
                raise KeyMissingError(f"no element with {index} at {path!r}")
            many = many or len(nxt) > 1
        values = nxt
    return values if many else values[0]


def evaluate(data: Any, expr: str, config: dict[str, Any]) -> tuple[bool, Any]:
    """(holds, observed value) of one ``expect`` expression; KeyMissingError if a key is absent."""
    for op in ("==", "!=", "<=", ">=", "<", ">", "~"):
        left, sep, right = expr.partition(f" {op} ")
        if sep:
            break
    else:
        raise ValueError(f"expression {expr!r} has no ' <op> ' (==, !=, <=, >=, <, >, ~)")
    left = left.strip()
    fm = re.fullmatch(r"(\w+)\((.*)\)", left)
    if fm and fm.group(1) in _FUNCS:
        inner = resolve(data, fm.group(2))
        inner = inner if isinstance(inner, list) else [inner]
        if not inner and fm.group(1) in ("max", "min"):
            raise KeyMissingError(f"{left}: no values")
        observed = _FUNCS[fm.group(1)](inner)
    else:
        observed = resolve(data, left)
    want = right.strip() if op == "~" else _literal(right, config, data)
    fn = _OPS[op]
    try:
        if isinstance(observed, list) and not isinstance(want, list):
            return (bool(observed) and all(v is not None and fn(v, want) for v in observed),
                    observed)
        return (observed is not None and fn(observed, want)) or \
            (observed is None and want is None and op == "=="), observed
    except TypeError:
        return False, observed


def _selected(names: list[str], patterns: list[str]) -> list[str]:
    if not patterns:
        return names
    return [n for n in names if any(fnmatch.fnmatchcase(n, p) for p in patterns)]


def item_ok(item: dict[str, Any]) -> bool:
    """A proof result's item is ok unless it says otherwise: "ok" false, or (a WP function)
    "all_proved" false."""
    return item.get("ok", True) is True and item.get("all_proved", True) is True


def judge_proof(data: dict[str, Any], select: list[str]) -> Outcome:
    items = data.get("items", [])
    names = [str(i.get("name", "")) for i in items]
    chosen = set(_selected(names, select))
    if select and not chosen:
        return Outcome(MISSING, f"no item matches {select}")
    bad = [i.get("name") for i in items if i.get("name") in chosen and not item_ok(i)]
    summary = ", ".join(f"{k}={v}" for k, v in data.get("summary", {}).items())
    obs = {"items": len(chosen), "not_ok": bad[:10], "summary": data.get("summary", {})}
    if data.get("ok") is not True and not select and not bad:
        return Outcome(FAIL, f"result not ok ({summary})", obs)
    if bad:
        names = ", ".join(map(str, bad[:5]))
        return Outcome(FAIL, f"{len(bad)} of {len(chosen)} items not ok: {names}", obs)
    scope = f"{len(chosen)} items" + (f" matching {', '.join(select)}" if select else "")
    note = "" if data.get("ok") is True else "; the file as a whole is not ok"
    return Outcome(PASS, f"{scope} ok ({summary}){note}", obs)


def judge_junit(data: dict[str, Any], select: list[str]) -> Outcome:
    names = [c["name"] for c in data["cases"]]
    chosen = set(_selected(names, select))
    cases = [c for c in data["cases"] if c["name"] in chosen]
    bad = [c for c in cases if c["outcome"] in ("failed", "error")]
    ran = [c for c in cases if c["outcome"] != "skipped"]
    obs = {"matched": len(cases), "passed": len(ran) - len(bad), "failed": [c["name"] for c in bad],
           "skipped": len(cases) - len(ran)}
    if bad:
        first = bad[0]
        return Outcome(FAIL, f"{len(bad)} of {len(cases)} tests failed, e.g. {first['name']}: "
                       f"{first['message'][:120]}", obs)
    if not ran:
        what = "no test matches" if not cases else f"all {len(cases)} matching tests skipped:"
        return Outcome(MISSING, f"{what} {', '.join(select) or '*'}", obs)
    skipped = f", {obs['skipped']} skipped" if obs["skipped"] else ""
    return Outcome(PASS, f"{len(ran)} tests passed{skipped}", obs)


def judge_json(data: Any, expect: list[str], config: dict[str, Any]) -> Outcome:
    observed: dict[str, Any] = {}
    missing, false = [], []
    for expr in expect:
        try:
            holds, value = evaluate(data, expr, config)
        except KeyMissingError as exc:
            if str(exc) not in missing:
                missing.append(str(exc))
            continue
        except ValueError as exc:  # a malformed expression in requirements.toml
            missing.append(f"cannot evaluate {expr!r}: {exc}")
            continue
        observed[expr] = value if not isinstance(value, list) or len(value) <= 20 else \
            value[:20] + ["..."]
        if not holds:
            false.append(f"{expr} (observed {_short(value)})")
    if false:
        return Outcome(FAIL, "does not hold: " + "; ".join(false), observed)
    if missing:
        return Outcome(MISSING, "artefact lacks: " + "; ".join(missing), observed)
    return Outcome(PASS, "; ".join(f"{e} (observed {_short(v)})" for e, v in observed.items()),
                   observed)


def _short(value: Any) -> str:
    if isinstance(value, float):
        return f"{value:.4g}"
    if isinstance(value, list):
        if value and all(isinstance(v, int | float) and not isinstance(v, bool) for v in value):
            return f"{len(value)} values in [{min(value):.4g}, {max(value):.4g}]"
        return f"{len(value)} values"
    return json.dumps(value)[:60]
