"""st.simulate_scaled (the state with the mean rates of phi, psi taken out):
same dynamics as st.simulate, same events, validation.  Correctness only."""
import math

import numpy as np
import pytest

import symtop_gen as st
from symtop_gen.generated import scaled_state as GX
from symtop_gen.generated import symtop_rhs as GR
from symtop_gen.models.shield import N_P, params_vector


def test_generated_rhs_is_the_plain_rhs_in_scaled_variables(fame):
    sc, y0, p, P, w = fame
    rng = np.random.default_rng(3)
    pv = params_vector(sc, p, P)
    for _ in range(20):
        W = np.array([rng.normal(scale=1e-5), w * rng.uniform(0.5, 1.5)])
        t = rng.uniform(0, 3e7)
        ys = np.array([rng.normal(), rng.uniform(0.3, 0.9), rng.normal(), 1e-6 * rng.normal(),
                       1e-6 * rng.normal(), 1e-5 * rng.normal()])
        yp = np.empty(6)
        GX.to_plain(t, ys, W, yp)
        back = np.empty(6)
        GX.from_plain(t, yp, W, back)
        np.testing.assert_allclose(back, ys, rtol=0, atol=1e-9 * (1 + abs(W[1] * t)))
        fs, fp = np.empty(6), np.empty(6)
        GX.rhs_scaled(t, ys, np.concatenate([pv[:N_P], W]), fs)
        GR.rhs_symtop(t, yp, pv, fp)
        np.testing.assert_allclose(fs[3:], fp[3:], rtol=3e-14, atol=0)   # measured 1.5e-15, margin 20x
        np.testing.assert_allclose(fs[:3] + [W[0], 0, W[1]], fp[:3], rtol=1e-12, atol=0)


def test_agrees_with_simulate(fame):
    sc, y0, p, P, w = fame
    T = 2 * 86400.0
    te = np.linspace(0, T, 9)
    a = st.simulate(sc, y0, T, p, P, rtol=1e-12, atol=1e-14, t_eval=te)
    b = st.simulate_scaled(sc, y0, T, p, P, t_eval=te)
    assert b.status == 0 and b.method == "compiled-scaled"
    np.testing.assert_allclose(b.y, a.y, rtol=0, atol=1e-9)
    np.testing.assert_array_equal(b.y[:, 0], y0)
    assert b.drift["axial_rate"] <= 1e-12
    wphi, wpsi = b.mean_rates
    assert wphi == st.precession_rate(sc, y0[1], w, p, P)
    assert math.isclose(wpsi, w - wphi * math.cos(y0[1]), rel_tol=1e-14)


def test_mean_rates_do_not_change_the_solution(fame):
    sc, y0, p, P, w = fame
    a = st.simulate_scaled(sc, y0, 86400.0, p, P)
    b = st.simulate_scaled(sc, y0, 86400.0, p, P, mean_rates=(0.0, w))
    np.testing.assert_allclose(a.y_final, b.y_final, rtol=0, atol=1e-9)


def test_event_stops_partly_lit(fame):
    sc, y0, p, P, w = fame
    sc2 = sc.replace(alpha=y0[1] + 1e-4, h=3.0)
    y = y0.copy()
    y[4] = 1e-5
    a = st.simulate_many(sc2, y[None], 3600.0, p, P).member(0)     # stops at the boundary
    b = st.simulate_scaled(sc2, y, 3600.0, p, P)
    assert a.stop_reason == "shield_partly_lit"
    assert b.status == 1 and b.stop_reason == "shield_partly_lit"
    assert abs(b.t_final - a.t_final) < 1e-6


def test_partly_lit_start_detrends_with_the_initial_rates(fame):
    """A start with the shield partly lit (alpha = 30 deg at the 35 deg Sun angle): eq. (57)
    does not hold there, so the default mean rates take y0's phi' (it used to raise); the
    scaled run agrees with the plain one at rtol 1e-13 (measured over 6 h: 5e-12 rad)."""
    sc, y0, p, P, w = fame
    sc2 = sc.replace(alpha=math.radians(30.0))
    a = st.simulate(sc2, y0, 6 * 3600.0, p, P, propagator=st.DOP853(1e-13, 1e-15))
    b = st.simulate(sc2, y0, 6 * 3600.0, p, P, propagator=st.DOP853(1e-12, 1e-14,
                                                                    state="scaled"))
    assert a.status == b.status == 0 and a.crossings == b.crossings == []
    assert b.mean_rates == (0.0, pytest.approx(w, rel=1e-3))
    np.testing.assert_allclose(b.y_final[:3], a.y_final[:3], rtol=0, atol=1e-8)


@pytest.mark.parametrize("kw,match", [
    (dict(mean_rates=(1.0,)), "mean_rates must be"),
    (dict(mean_rates=(float("nan"), 1.0)), "W_phi"),
    (dict(t_end=0.0), "t_end must be > 0"),
    (dict(P=-1.0), "P must be >= 0"),
])
def test_validation(fame, kw, match):
    sc, y0, p, P, w = fame
    args = dict(sc=sc, y0=y0, t_end=100.0, p_hat=p, P=P)
    args.update(kw)
    with pytest.raises(ValueError, match=match):
        st.simulate_scaled(**args)
