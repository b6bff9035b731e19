"""The float gap of the real-number blend proofs (proofs/real/pg_real_blends.c).

WP proves, on real numbers, that the orb's and the window's cosine blends are in [0, 1],
non-decreasing and Lipschitz (make proofs-wp-real-blends). Here the same definitions, transcribed
with 40-digit decimals and pi itself, are (1) compared with the kernel's doubles (pg_orb_blend,
pg_window_blend through the bindings): the gap between what was proved and what runs, measured;
and (2) checked for the proved properties on samples, which a broken transcription (a blend
falling as 1 + cos) fails, so that the comparison in (1) is against the proved shape.
Seeded loops (PG_TEST_SEED); no timing.
"""

from __future__ import annotations

import decimal
import os
from decimal import Decimal

import numpy as np
import phaseguard as pg
import pytest

CTX = decimal.Context(prec=40)
PI = Decimal("3.141592653589793238462643383279502884197")
WIDTH_MIN = Decimal("1.0842021724855044e-19")  # PG_ORB_WIDTH_MIN
GAP = 1e-14  # the largest difference accepted between the doubles and the real blend


def cos_pi_t(t: Decimal) -> Decimal:
    """cos(pi t) to 40 digits (Taylor series; t in [0, 1])."""
    x = CTX.multiply(PI, t)
    x2 = CTX.multiply(x, x)
    term, total, k = Decimal(1), Decimal(1), 0
    while abs(term) > Decimal("1e-45"):
        k += 2
        term = CTX.divide(CTX.multiply(-term, x2), Decimal(k * (k - 1)))
        total = CTX.add(total, term)
    return total


def clamp(x: Decimal, lo: Decimal, hi: Decimal) -> Decimal:
    return lo if x < lo else (hi if x > hi else x)


def cos_blend(t: Decimal, sign: int = -1) -> Decimal:
    """r_cos_blend; sign = +1 is the broken blend 0.5 (1 + cos(pi t))."""
    tc = clamp(t, Decimal(0), Decimal(1))
    if tc < 1:
        return clamp(Decimal("0.5") * (1 + sign * cos_pi_t(tc)), Decimal(0), Decimal(1))
    return Decimal(1)


def ramp(x: Decimal, lo: Decimal, hi: Decimal, sign: int = -1) -> Decimal:
    """r_ramp"""
    if x < lo:
        return Decimal(0)
    return cos_blend(CTX.divide(x - lo, hi - lo), sign) if x < hi else Decimal(1)


def orb_blend(u: Decimal, kappa_in: Decimal, kappa_out: Decimal, sign: int = -1) -> Decimal:
    """r_orb_blend"""
    hi, lo = CTX.divide(Decimal("0.5"), kappa_in), CTX.divide(Decimal("0.5"), kappa_out)
    if u >= hi:
        return Decimal(1)
    if u < lo:
        return Decimal(0)
    return cos_blend(CTX.divide(u - lo, hi - lo), sign) if hi - lo >= WIDTH_MIN else Decimal(1)


def window_blend(psi: Decimal, psi_in: Decimal, psi_out: Decimal) -> Decimal:
    """r_window_blend"""
    return ramp(psi, psi_out if psi_out < psi_in else psi_in, psi_in)


def kappas(rng: np.random.Generator) -> tuple[float, float]:
    kin = float(rng.uniform(0.2, 20.0))
    return kin, kin * float(rng.uniform(1.0001, 10.0))


def test_orb_blend_gap() -> None:
    rng = np.random.default_rng(pg_seed())
    worst = 0.0
    for _ in range(400):
        kin, kout = kappas(rng)
        lo, hi = 0.5 / kout, 0.5 / kin
        u = float(rng.uniform(lo - 0.1 * (hi - lo), hi + 0.1 * (hi - lo)))
        exact = orb_blend(Decimal(u), Decimal(kin), Decimal(kout))
        worst = max(worst, abs(float(exact) - pg.orb_blend(u, kin, kout)))
    print(f"orb blend: largest |double - real| over 400 samples = {worst:.3g}")
    assert worst <= GAP


def test_window_blend_gap() -> None:
    rng = np.random.default_rng(pg_seed() + 1)
    worst = 0.0
    for _ in range(400):
        psi_out = float(rng.uniform(0.1, 50.0))
        psi_in = psi_out * float(rng.uniform(1.0001, 10.0))
        psi = float(rng.uniform(0.9 * psi_out, 1.1 * psi_in))
        exact = window_blend(Decimal(psi), Decimal(psi_in), Decimal(psi_out))
        worst = max(worst, abs(float(exact) - pg.window_blend(psi, psi_in, psi_out)))
    print(f"window blend: largest |double - real| over 400 samples = {worst:.3g}")
    assert worst <= GAP


def shape_holds(sign: int, rng: np.random.Generator) -> bool:
    """The proved shape on sorted samples: in [0, 1], non-decreasing, and rising by at most
    (pi / 2) times the rise of the normalised argument (orb_blend_lipschitz)."""
    kin, kout = kappas(rng)
    lo, hi = CTX.divide(Decimal("0.5"), Decimal(kout)), CTX.divide(Decimal("0.5"), Decimal(kin))
    us = sorted(Decimal(float(v)) for v in rng.uniform(float(lo) * 0.9, float(hi) * 1.1, 60))
    gs = [orb_blend(u, Decimal(kin), Decimal(kout), sign) for u in us]
    for i in range(len(us) - 1):
        u, w, g, h = us[i], us[i + 1], gs[i], gs[i + 1]
        rise = CTX.divide(w - u, hi - lo)
        if not (0 <= g <= 1 and g <= h and h - g <= PI / 2 * rise + Decimal("1e-30")):
            return False
    return True


def test_real_blend_shape() -> None:
    rng = np.random.default_rng(pg_seed() + 2)
    assert all(shape_holds(-1, rng) for _ in range(20))


def test_broken_blend_fails_shape() -> None:
    rng = np.random.default_rng(pg_seed() + 3)
    assert not all(shape_holds(+1, rng) for _ in range(20))


def pg_seed() -> int:
    return int(os.environ.get("PG_TEST_SEED", "20190724"))


if __name__ == "__main__":
    raise SystemExit(pytest.main([__file__, "-q", "-s"]))
