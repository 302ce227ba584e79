"""st.simulate's default propagator: the documented rule (Taylor on the Sun line, else DOP853),
what the result records about the choice (choice, accuracy, message), and the accuracy the
default holds, against references not run by the default itself (DOP853 on the detrended state
at rtol 1e-14, the closed form).  Correctness only, no timings."""
import math
import pickle

import numpy as np
import pytest

import symtop_gen as st
from symtop_gen.generated.constants import RADIATION_PRESSURE_1AU as P
from symtop_gen.simulation import DEFAULT_TAYLOR_TOL, closed_form_error, default_propagator

DAY = 86400.0
Z = np.array([0.0, 0.0, -1.0])
KEPLER = dict(orbit="kepler", eccentricity=0.0167, mean_anomaly0=0.9)


def axis(y):
    f, t = y[0], y[1]
    return np.array([math.sin(t) * math.sin(f), -math.sin(t) * math.cos(f), math.cos(t)])


def axis_error(a, b):
    return float(np.linalg.norm(np.cross(axis(a), axis(b))))


@pytest.mark.parametrize("orbit", ["circular", "kepler"])
def test_sunline_default_is_taylor_and_holds_the_axis(fame, orbit):
    """30 days on the Sun line: the default is Taylor() and its final state is within 1e-10 rad
    (axis) and 1e-9 rad (spin phase) of DOP853 on the detrended state at rtol 1e-14.  Measured
    (circular): axis ~3e-11 rad, phase ~6e-11 rad, most of it the reference's; the former
    default DOP853(rtol 1e-10) was 1.6e-7 / 1.5e-7 rad off.  The year figures are measured by
    scripts/bench_defaults.py and quoted in docs/background/integrators.md."""
    sc, y0, _, _, _ = fame
    env = st.SunLine(Z, P, **(KEPLER if orbit == "kepler" else {}))
    T = 30 * DAY
    r = st.simulate(sc, y0, T, env)
    assert isinstance(r.propagator, st.Taylor) and r.propagator.tol == DEFAULT_TAYLOR_TOL
    assert r.method == f"taylor-scaled-sunline-{orbit}"
    assert r.choice.startswith("default: Taylor on the Sun line")
    assert "axis 1.3e-11 rad" in r.accuracy and r.message == "reached t_end=2592000.0"
    assert r.status == 0 and r.t.tolist() == [0.0, T] and r.y.shape == (6, 2)
    ref = st.simulate(sc, y0, T, env, propagator=st.DOP853(1e-14, 1e-16, state="scaled"))
    assert axis_error(r.y_final, ref.y_final) <= 1e-10
    assert abs(r.y_final[2] - ref.y_final[2]) <= 1e-9
    # bit for bit the explicit Taylor(), which is what the default is
    e = st.simulate(sc, y0, T, env, propagator=st.Taylor())
    np.testing.assert_array_equal(r.y_final, e.y_final)
    assert e.choice == "given" and e.accuracy is None
    if orbit == "circular":
        old = st.simulate(sc, y0, T, env, propagator=st.DOP853())
        assert axis_error(old.y_final, ref.y_final) > 1e-8      # what the change is for


def test_sunline_default_keeps_the_output_grid_and_the_stop(fame):
    """Same t_eval grid and shapes as the former default, and the same stop where the shield
    goes partly lit (both run the fully lit model)."""
    sc, y0, _, _, _ = fame
    env = st.SunLine(Z, P)
    te = np.linspace(0.0, DAY, 25)
    a = st.simulate(sc, y0, DAY, env, t_eval=te)
    b = st.simulate(sc, y0, DAY, env, t_eval=te, propagator=st.DOP853())
    assert np.array_equal(a.t, te) and a.y.shape == b.y.shape == (6, 25)
    np.testing.assert_allclose(a.y, b.y, rtol=0, atol=1e-8)
    sc2 = sc.replace(alpha=y0[1] + 1e-4, h=3.0)
    y = y0.copy()
    y[4] = 1e-5
    a = st.simulate(sc2, y, 3600.0, env)
    b = st.simulate(sc2, y, 3600.0, env, propagator=st.DOP853())
    assert a.choice.startswith("default: Taylor")
    assert a.status == b.status == 1 and a.stop_reason == b.stop_reason == "shield_partly_lit"
    assert abs(a.t_final - b.t_final) < 1e-3


def test_fixed_sun_default_is_dop853_bit_for_bit_with_a_closed_form_error(fame):
    """The fixed-Sun default is the memo-style DOP853(1e-10, 1e-12): the same t, y, crossings
    and method as before; the message ends with what it holds, and global_error() is its error
    at t_final against an independent Exact run."""
    sc, y0, p, _, _ = fame
    T = 2 * DAY
    te = np.linspace(0.0, T, 9)
    r = st.simulate(sc, y0, T, p, P, t_eval=te)
    e = st.simulate(sc, y0, T, p, P, t_eval=te, rtol=1e-10, atol=1e-12)
    assert r.choice.startswith("default: DOP853") and e.choice == "memo-style options"
    assert r.method == e.method == "compiled" and e.accuracy is None
    np.testing.assert_array_equal(r.t, e.t)
    np.testing.assert_array_equal(r.y, e.y)
    assert r.crossings == e.crossings == []
    assert r.message == e.message + ("; default DOP853(rtol=1e-10, atol=1e-12): local error "
                                     "control only, global error not estimated (FAME, 365 days:"
                                     " axis ~2e-6 rad, spin phase ~2e-5 rad; see .accuracy)")
    assert "does not estimate the global error" in r.accuracy
    assert e.global_error() is None
    x = st.simulate(sc, y0, T, p, P, propagator=st.Exact())
    ax, ph = r.global_error()
    assert ax == pytest.approx(axis_error(r.y_final, x.y_final), rel=1e-6, abs=1e-15)
    assert ph == pytest.approx(abs(r.y_final[2] - x.y_final[2]), rel=1e-6, abs=1e-15)
    assert 1e-12 < ax < 1e-7 and 1e-12 < ph < 1e-7
    assert pickle.loads(pickle.dumps(r)).global_error() == (ax, ph)     # the result pickles


def test_default_dop853_through_the_partly_lit_shield_says_local_error_only(fame):
    """Across the lit / partly-lit boundary the closed form is not the model that ran: the
    message says DOP853 estimates no global error, and the crossings are unchanged."""
    sc, y0, p, _, _ = fame
    sc2 = sc.replace(alpha=y0[1] + 1e-4, h=3.0)
    y = y0.copy()
    y[4] = 1e-5
    r = st.simulate(sc2, y, 3600.0, p, P)
    e = st.simulate(sc2, y, 3600.0, p, P, propagator=st.DOP853())
    assert r.crossings == e.crossings and len(r.crossings) >= 2
    assert closed_form_error(r.model, y, r) is None and r.global_error() is None
    assert r.message.startswith(e.message + "; default DOP853(rtol=1e-10, atol=1e-12): local "
                                "error control only, global error not estimated")
    assert "does not estimate the global error" in r.accuracy and e.accuracy is None


@pytest.mark.parametrize("case", ["general", "quaternion", "fields"])
def test_no_taylor_form_keeps_dop853(fame, case):
    sc, y0, p, _, _ = fame
    env = st.SunLine(Z, P)
    if case == "general":
        m = st.Model(st.GeneralSpacecraft.from_spacecraft(sc), env)
        prop, why = default_propagator(m, "euler")
    elif case == "quaternion":
        prop, why = default_propagator(st.Model(sc, env), "quaternion")
    else:
        prop, why = default_propagator([st.Model(sc, env), st.Model(sc, st.FixedSun(p, P))],
                                       "euler")
    assert isinstance(prop, st.DOP853) and (prop.rtol, prop.atol) == (1e-10, 1e-12)
    assert prop.partly_lit == "continue" and why.startswith("default: DOP853")


def test_sunline_default_ensemble_is_member_by_member_taylor(fame):
    sc, y0, _, _, _ = fame
    env = st.SunLine(Z, P)
    y0s = np.tile(y0, (2, 1))
    y0s[1, 1] += 0.01
    te = np.linspace(0.0, 0.2 * DAY, 5)
    ens = st.simulate(sc, y0s, 0.2 * DAY, env, t_eval=te)
    assert ens.choice.startswith("default: Taylor") and ens.y.shape == (2, 6, 5)
    for i in range(2):
        one = st.simulate(sc, y0s[i], 0.2 * DAY, env, t_eval=te)
        np.testing.assert_array_equal(ens.member(i).y, one.y)
        assert ens.member(i).accuracy == one.accuracy == ens.accuracy[i]


def test_a_shape_defaults_to_dop853_which_runs_through_its_breakpoints():
    # a shape's Taylor form holds on one piece of k(u) and stops at a breakpoint: the default
    # stays DOP853, which restarts there and runs on
    from symtop_gen.models.shape import from_spacecraft
    bands = from_spacecraft(st.FAME)
    spin = 2 * math.pi / st.FAME_SPIN_PERIOD
    y0 = [0.0, st.FAME.alpha - 0.002, 0.0, 0.0, 2e-5, spin]     # nutating across a breakpoint
    for env in (st.FixedSun(Z, P), st.SunLine(Z, P)):
        r = st.simulate(bands, y0, 3600.0, env)
        assert isinstance(r.propagator, st.DOP853) and r.choice.startswith("default: DOP853")
        assert r.status == 0 and r.t_final == 3600.0
