"""Integrated dynamics: conserved quantities, precession vs eq 57, nulling, integrator backends."""
import math

import numpy as np

import symtop_gen as st


def test_axial_integral_over_30_days(fame):
    sc, y0, p, P, w = fame
    r = st.simulate(sc, y0, 30 * 86400, p, P)
    assert r.status == 0 and r.drift["axial_rate"] <= 1e-10


def test_torque_free_energy_and_momentum(fame):
    sc, y0, p, P, w = fame
    y = y0.copy()
    y[3], y[4] = 1e-4, 2e-5
    r = st.simulate(sc, y, 30 * 86400, p, 0.0, rtol=1e-12, atol=1e-14)
    assert r.drift["energy"] <= 1e-10 and r.drift["angular_momentum"] <= 1e-10


def test_mean_precession_matches_eq57(fame):
    sc, y0, p, P, w = fame
    T = 20 * 86400
    r = st.simulate(sc, y0, T, p, P)
    pred = st.precession_rate(sc, y0[1], w, p, P)
    bound = 3 * abs(pred / ((1 - sc.beta) * w))
    assert abs((r.y_final[0] - y0[0]) / T - pred) <= bound * abs(pred)
    assert 9.5 < 2 * math.pi / pred / 86400 < 10.5       # FAME: ~10-day precession


def test_nulling_angle_stops_precession(fame):
    sc, y0, p, P, w = fame
    al = st.nulling_angle(sc)
    T = 10 * 86400
    rn = st.simulate(sc.replace(alpha=al), y0, T, p, P)
    rf = st.simulate(sc.replace(alpha=math.pi / 2), y0, T, p, P)
    assert abs(rn.y_final[0] - y0[0]) <= 1e-3 * abs(rf.y_final[0] - y0[0])


def test_compiled_agrees_with_scipy(fame):
    sc, y0, p, P, w = fame
    T = 2 * 86400
    te = np.linspace(0, T, 50)
    a = st.simulate(sc, y0, T, p, P, t_eval=te)
    b = st.simulate(sc, y0, T, p, P, t_eval=te, method="scipy")
    assert np.allclose(a.y, b.y, rtol=1e-8, atol=1e-9)


def test_event_stops_run_when_shield_goes_partly_lit(fame):
    """A cone angle just above the Sun angle: nutation carries the Sun past alpha.  By default
    the run goes on through the boundary with the partly lit torque and reports each
    crossing; partly_lit="stop" keeps the memo's model and stops there."""
    sc, y0, p, P, w = fame
    sc2 = sc.replace(alpha=y0[1] + 1e-4, h=3.0)
    y = y0.copy()
    y[4] = 1e-5                       # nod towards the Sun line's far side
    r = st.simulate(sc2, y, 3600.0, p, P, partly_lit="stop")
    assert r.status == 1 and r.stop_reason == "shield_partly_lit"
    pb = st.body_direction(*r.y_final[:3], p)
    assert abs(st.models.shield.lit_margins(sc2, pb)[0]) < 1e-9
    rc = st.simulate(sc2, y, 3600.0, p, P)
    assert rc.status == 0 and rc.stop_reason is None and rc.t_final == 3600.0
    assert len(rc.crossings) >= 2 and rc.crossings[0] == (r.t_final, "partly_lit")
    assert [k for _, k in rc.crossings[:2]] == ["partly_lit", "fully_lit"]
    assert "crossed the lit / partly-lit boundary" in rc.message
    assert rc.drift["axial_rate"] <= 1e-10          # K_z = 0 on the partly lit shield too
