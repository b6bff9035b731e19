"""Impulse Orb properties: continuity, monotonicity, rest, the shaped fixed point.

Oracle: docs/semantics.md section 1, used as invariants (the values themselves are compared with
the reference model in test_reference.py).
Invariants:
- continuity: moving the keypoint across the outer sphere (u = 0.5/kappa_out) or the inner
  sphere (u = 0.5/kappa_in) changes gamma_io by less than 1e-6 (kappa_out >= 1.05 kappa_in;
  equal kappas are a documented step);
- monotonicity: moving a keypoint closer to the robot point along any fixed direction never
  lowers gamma_io (nominal and shaped);
- a robot at rest (v = 0) gives gamma_io = 0, wherever the keypoints are, pair and pg_step;
- contact: a keypoint on a moving robot point, or within its margin of it and approached, gives
  the nominal gamma_io = 1 for every valid kappa pair, from kappa_in = PG_KAPPA_MIN (1e-3 s) up
  to 1e3 s;
- the shaped gamma solves gamma = blend((1 - gamma) u) to the bisection's 2^-64: the equation's
  left minus right side is >= 0 at gamma and < 0 just below it; 0 when blend(u) = 0.
Broken variants: PrintedOrb (Eq. (7) as printed), ContactDropsOrb (also caught by contact),
ContactBeforeDirection,
RelativeVelocityOrb, ShapedFewSteps.
Random: Hypothesis (PG_TEST_SEED, PG_TEST_COUNT, profile; see conftest.py).
"""

from __future__ import annotations

import math

import broken
import numpy as np
from hypothesis import given
from hypothesis import strategies as st
from impls import KERNEL, Tick
from phaseguard import Config, Status
from regressions import ORB_CONTINUITY, ORB_MONOTONE, ORB_REST, examples
from support import caught, finite, holds, kappas, prop_settings, unit3, vec3

SOURCES = st.sampled_from(["nominal", "shaped"])
JUMP = 1e-6  # largest change of gamma allowed across a sphere


def _approach(direction: np.ndarray, data: st.DataObject) -> np.ndarray:
    """A unit vector at most ~84 degrees away from ``direction``."""
    return data.draw(unit3().filter(lambda e: float(e @ direction) > 0.1))


def check_orb_continuity(impl) -> None:
    @prop_settings(impl)
    @given(k=kappas(min_ratio=1.05), speed=finite(0.01, 2.0), dv=unit3(),
           margin=finite(0.0, 0.3), boundary=st.sampled_from(["in", "out"]), data=st.data())
    @examples(ORB_CONTINUITY, data=None)
    def prop(k, speed, dv, margin, boundary, data):
        dv = np.asarray(dv, float) / np.linalg.norm(dv)
        dp = dv if data is None else _approach(dv, data)
        x = np.array([0.1, -0.2, 0.3])
        v = min(speed, 10.0 / k[1]) * dv  # the outer sphere within 20 m: positions stay valid
        approach = float(v @ dp)  # speed toward the keypoint: u = approach / (s - margin)
        b = 0.5 / (k[0] if boundary == "in" else k[1])
        g = []
        for u in (b * (1.0 - 1e-9), b * (1.0 + 1e-9)):
            gamma, status = impl.orb(x, v, x + (approach / u + margin) * dp, k[0], k[1], margin)
            assert status == Status.PG_OK, status.name
            g.append(gamma)
        assert abs(g[1] - g[0]) < JUMP, f"jump {g[1] - g[0]:.3g} across the {boundary}er sphere"

    prop()


def check_orb_monotone(impl) -> None:
    @prop_settings(impl)
    @given(k=kappas(), v=st.one_of(vec3(1.0), st.just(np.zeros(3))), dp=unit3(),
           margin=finite(0.0, 0.3), s=st.tuples(finite(0.0, 1.5), finite(0.0, 1.5)),
           source=SOURCES)
    @examples(ORB_MONOTONE)
    def prop(k, v, dp, margin, s, source):
        near, far = sorted(s)
        x = np.array([0.0, 0.5, -0.5])
        g_near, st_near = impl.orb(x, v, x + near * np.asarray(dp), k[0], k[1], margin, source)
        g_far, st_far = impl.orb(x, v, x + far * np.asarray(dp), k[0], k[1], margin, source)
        assert st_near == st_far == Status.PG_OK
        assert g_near >= g_far, f"closer ({near}) gives {g_near}, farther ({far}) {g_far}"

    prop()


def check_orb_rest(impl) -> None:
    @prop_settings(impl)
    @given(x=vec3(), xh=st.one_of(vec3(), st.just(None)), margin=finite(0.0, 0.3),
           k=kappas(), source=SOURCES, offset=st.tuples(finite(0.0, 0.3), unit3()))
    @examples(ORB_REST, offset=None)
    def prop(x, xh, margin, k, source, offset):
        x = np.asarray(x, float)
        if xh is None:  # near the point, often inside the margin
            xh = x + offset[0] * offset[1]
        gamma, status = impl.orb(x, np.zeros(3), xh, k[0], k[1], margin, source)
        assert status == Status.PG_OK
        assert gamma == 0.0, f"robot at rest: gamma_io = {gamma} ({source})"

    prop()


def check_orb_contact(impl) -> None:
    @prop_settings(impl)
    @given(x=vec3(), v=vec3(1.0).filter(lambda a: float(a @ a) > 1e-12),
           log_k=st.tuples(finite(-3.0, 3.0), finite(-3.0, 3.0)), margin=finite(0.0, 0.3),
           depth=finite(0.0, 0.999), on_point=st.booleans(), data=st.data())
    def prop(x, v, log_k, margin, depth, on_point, data):
        k_in, k_out = sorted(10.0 ** np.asarray(log_k))
        x = np.asarray(x, float)
        v = np.asarray(v, float)
        # on the robot point, or inside the margin in a direction the point moves toward
        dp = np.zeros(3) if on_point else _approach(v / np.linalg.norm(v), data)
        xh = x + depth * margin * dp
        gamma, status = impl.orb(x, v, xh, float(k_in), float(k_out), margin, "nominal")
        assert status == Status.PG_OK, status.name
        assert gamma == 1.0, f"contact at kappa ({k_in:.3g}, {k_out:.3g}): gamma_io = {gamma}"

    prop()


def check_step_rest(impl) -> None:
    @prop_settings(impl)
    @given(n_robot=st.integers(1, 4), humans=st.lists(vec3(0.5), min_size=1, max_size=6),
           radius=finite(0.0, 0.2), shaped=st.booleans(), moving=st.booleans(), data=st.data())
    def prop(n_robot, humans, radius, shaped, moving, data):
        robots = np.array([data.draw(vec3(0.5)) for _ in range(n_robot)])
        # measured keypoint velocities, if any, must not matter: the robot's intent sizes the orb
        vel = [data.draw(vec3(2.0)) for _ in humans] if moving else None
        cfg = Config(orb_source="shaped" if shaped else "nominal", beta_pw=0.0)
        out = impl.step(cfg, Tick.make(robots, np.zeros_like(robots), None, humans, radius,
                                       human_vel=vel))
        assert out.status == Status.PG_OK, out.status.name
        assert out.gamma_io == 0.0 and out.gamma == 0.0, f"at rest: {out.gamma_io}, {out.gamma}"

    prop()


# ---- the shaped fixed point -----------------------------------------------------------------
U_VALUES = st.one_of(finite(-10.0, 10.0), st.floats(1e-3, 1e9).map(float),
                     st.just(1e9))  # 1e9 = PG_ORB_RATIO_MAX (contact)


def check_shaped_fixed_point(impl) -> None:
    @prop_settings(impl)
    @given(u=U_VALUES, k=kappas())
    def prop(u, k):
        g = impl.orb_shaped(u, k[0], k[1])

        def h(gamma: float) -> float:  # left minus right side of the fixed-point equation
            return gamma - impl.orb_blend((1.0 - gamma) * u, k[0], k[1])

        assert 0.0 <= g <= 1.0
        if impl.orb_blend(u, k[0], k[1]) <= 0.0:
            assert g == 0.0, f"blend(u) = 0 but shaped gamma {g}"
            return
        below = min(g - 2.0**-56, math.nextafter(g, 0.0))
        assert h(g) >= 0.0, f"gamma {g!r} is below the fixed point (h = {h(g)!r})"
        assert below < 0.0 or h(below) < 0.0, \
            f"gamma {g!r} is above the fixed point: h({below!r}) = {h(below)!r} >= 0"

    prop()


def test_orb_continuity_kernel():
    holds(check_orb_continuity, KERNEL)


def test_orb_continuity_catches_printed_eq7():
    err = caught(check_orb_continuity, broken.PrintedOrb())
    assert "jump" in str(err)


def test_orb_monotone_kernel():
    holds(check_orb_monotone, KERNEL)


def test_orb_monotone_catches_contact_gives_zero():
    caught(check_orb_monotone, broken.ContactDropsOrb())


def test_orb_rest_kernel():
    holds(check_orb_rest, KERNEL)


def test_orb_rest_catches_contact_before_direction():
    caught(check_orb_rest, broken.ContactBeforeDirection())


def test_orb_contact_kernel():
    holds(check_orb_contact, KERNEL)


def test_orb_contact_catches_contact_gives_zero():
    caught(check_orb_contact, broken.ContactDropsOrb())


def test_step_rest_kernel():
    holds(check_step_rest, KERNEL)


def test_step_rest_catches_relative_velocity_orb():
    caught(check_step_rest, broken.RelativeVelocityOrb())


def test_shaped_fixed_point_kernel():
    holds(check_shaped_fixed_point, KERNEL)


def test_shaped_fixed_point_catches_20_steps():
    err = caught(check_shaped_fixed_point, broken.ShapedFewSteps())
    assert "above the fixed point" in str(err)
