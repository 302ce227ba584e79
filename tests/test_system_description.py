"""The system description (symtop_gen.models.system): what each model compiles to, and the runs
that only it made possible -- every formulation and the general body in the Sun-line frame and
under pressure fields, the detrended state in the Sun-line frame, parallel ensembles of every
model -- each checked against an independent run of the same physics."""
import math

import numpy as np
import pytest

import symtop_gen as st
from symtop_gen.environment.pressure import RadiationField, SolarWindField
from symtop_gen.models.system import (EULER, QUATERNION, RESTART, SWITCH, Form, Options, System,
                                      Transition)

P = 4.514e-6
SPIN = 2 * math.pi / st.FAME_SPIN_PERIOD
Y0 = [0.0, st.FAME_SUN_ANGLE, 0.0, 0.0, 0.0, SPIN]
DAY = 86400.0
Z = [0.0, 0.0, -1.0]
TIGHT = st.DOP853(1e-12, 1e-14)
KEPLER = st.SunLine(Z, P, orbit="kepler", mean_anomaly0=1.0)
TE = np.linspace(0.0, DAY, 25)


@pytest.fixture(scope="module")
def fields():
    rad = RadiationField().realize(0.0, 2 * DAY, 600.0, seed=11)
    wind = SolarWindField().realize(0.0, 2 * DAY, 600.0, seed=12)
    return st.PressureFields([rad, wind])


@pytest.fixture(scope="module")
def sunline_euler():
    return st.simulate(st.FAME, Y0, DAY, KEPLER, t_eval=TE, propagator=TIGHT)


# ------------------------------------------------------------------ what models compile to
def test_fixed_sun_compiles_to_two_forms_with_restarts_across_the_boundary():
    s = st.Model(st.FAME, st.FixedSun(Z, P)).system(Y0)
    assert set(s.forms) == {"fully_lit", "partly_lit"} and s.start == "fully_lit"
    tr = s.forms["fully_lit"].on_event["shield_partly_lit"]
    assert (tr.kind, tr.to, tr.crossing) == (RESTART, "partly_lit", "partly_lit")
    assert s.forms["partly_lit"].on_event["shield_fully_lit"].to == "fully_lit"
    assert s.first.layout is EULER and EULER.secular == ((0, 3), (2, 5))
    assert {"taylor", "exact", "mean_rates"} <= set(s.extras)
    stop = st.Model(st.FAME, st.FixedSun(Z, P)).system(Y0, options=Options("stop"))
    assert set(stop.forms) == {"fully_lit"} and not stop.first.on_event


def test_auto_compiles_to_euler_and_quaternion_forms_that_switch():
    for env in (st.FixedSun(Z, P), KEPLER):
        s = st.Model(st.FAME, env).system(Y0, "auto")
        assert s.forms["euler"].on_event["theta_singular"].kind == SWITCH
        assert s.forms["quaternion"].on_event["theta_safe"].to == "euler"
        assert s.forms["quaternion"].layout is QUATERNION and not QUATERNION.secular


def test_fields_are_tabulated_in_time_with_their_grid_nodes(fields):
    s = st.Model(st.FAME, fields).system(Y0)
    assert s.time.kind == "tabulated" and s.time.span == (0.0, 2 * DAY)
    assert s.time.nodes[0] == 0.0 and np.all(np.diff(s.time.nodes) > 0)
    assert st.Model(st.FAME, KEPLER).system(Y0).time.kind == "analytic"
    assert st.Model(st.FAME, st.FixedSun(Z, P)).system(Y0).time.kind == "autonomous"


def test_a_system_refuses_transitions_to_forms_it_does_not_have():
    f = Form("a", None, np.zeros(1), event_names=("e",),
             on_event={"e": Transition(RESTART, "b")})
    with pytest.raises(ValueError, match="leads to 'b'"):
        System("x", {"a": f}, "a", np.zeros(6))
    with pytest.raises(ValueError, match="start must name"):
        System("x", {"a": Form("a", None, np.zeros(1))}, "c", np.zeros(6))
    with pytest.raises(ValueError, match="kind must be"):
        Transition("jump", "a")
    with pytest.raises(ValueError, match="partly_lit must be"):
        Options("sometimes")


# ------------------------------------------------ the Sun-line frame in every formulation
@pytest.mark.parametrize("formulation", ["quaternion", "auto"])
def test_sunline_quaternion_formulations_follow_the_euler_run(sunline_euler, formulation):
    r = st.simulate(st.FAME, Y0, DAY, KEPLER, t_eval=TE, formulation=formulation,
                    propagator=TIGHT)
    assert r.status == 0 and r.method == "compiled-sunline-kepler"
    # two independent derivations (Euler angles from the turning frame, derive/sunline_frame;
    # q relative to it, derive/sunline_bodies): measured 3.1e-11 rad over a day, margin 30x
    assert np.max(np.abs(r.y - sunline_euler.y)) < 1e-9
    assert r.drift["axial_rate"] < 1e-13


def test_general_body_in_the_sunline_frame_reduces_to_the_symmetric_top(sunline_euler):
    g = st.GeneralSpacecraft.from_spacecraft(st.FAME)          # I_x = I_y: the symmetric top
    r = st.simulate(g, Y0, DAY, KEPLER, t_eval=TE, propagator=TIGHT)
    # eq. 4 solved for any body (derive/sunline_bodies) vs the symmetric top's frame terms
    # (derive/sunline_frame): measured 8.5e-13 rad, margin 60x
    assert np.max(np.abs(r.y - sunline_euler.y)) < 5e-11


def test_general_body_in_the_sunline_frame_euler_and_quaternion_agree():
    g = st.GeneralSpacecraft.from_spacecraft(st.FAME, I_x=100.0, I_y=118.0)
    r = st.simulate(g, Y0, DAY, KEPLER, t_eval=TE, propagator=TIGHT)
    q = st.simulate(g, Y0, DAY, KEPLER, t_eval=TE, formulation="quaternion", propagator=TIGHT)
    assert r.status == q.status == 0
    # measured 3.1e-11 rad, margin 30x; the body nutates (4.6e-6 rad/s in theta')
    assert np.max(np.abs(r.y - q.y)) < 1e-9
    assert np.ptp(r.y[4]) > 1e-6


def test_sunline_from_the_pole_in_auto():
    # an axis inertially fixed near the Sun-line frame's pole: the frame turns away from it at
    # lambda' (about +Y), so theta grows from 0.005 rad past twice the switch angle
    y0 = [0.0, 0.005, 0.0, 0.0, 0.0, SPIN]
    env = st.SunLine(Z, 0.0)
    te = np.linspace(0.0, 1.5 * DAY, 13)
    prop = st.DOP853(1e-12, 1e-14, switch_angle=0.01)
    r = st.simulate(st.FAME, y0, 1.5 * DAY, env, t_eval=te, formulation="auto", propagator=prop)
    q = st.simulate(st.FAME, y0, 1.5 * DAY, env, t_eval=te, formulation="quaternion",
                    propagator=prop)
    assert r.status == 0 and [k for _, _, k in r.segments] == ["quaternion", "euler"]
    assert r.y[1, -1] > 0.02
    from symtop_gen.models.general_body import attitude_difference
    # the attitudes of the switching run and the quaternion run: measured 2.1e-11 rad, 50x
    assert np.max(attitude_difference(r.y_quat, q.y_quat)) < 1e-9


def test_sunline_detrended_state_agrees_with_the_plain_one(sunline_euler):
    r = st.simulate(st.FAME, Y0, DAY, KEPLER, t_eval=TE,
                    propagator=st.DOP853(1e-13, 1e-15, state="scaled"))
    assert r.method == "compiled-scaled-sunline-kepler" and r.status == 0
    # the default mean rates: the Sun-line precession rate and the spin rate
    assert r.mean_rates[1] == SPIN and 0 < r.mean_rates[0] < 2 * math.pi / (5 * DAY)
    # measured 2.5e-11 rad against the plain run at rtol 1e-12: margin 40x
    assert np.max(np.abs(r.y - sunline_euler.y)) < 1e-9


# ------------------------------------------------------- pressure fields in every formulation
def test_fields_quaternion_and_general_body_follow_the_euler_run(fields):
    te = np.linspace(0.0, DAY, 13)
    e = st.simulate(st.FAME, Y0, DAY, fields, t_eval=te, propagator=TIGHT)
    q = st.simulate(st.FAME, Y0, DAY, fields, t_eval=te, formulation="quaternion",
                    propagator=TIGHT)
    g = st.simulate(st.GeneralSpacecraft.from_spacecraft(st.FAME), Y0, DAY, fields, t_eval=te,
                    propagator=TIGHT)
    assert e.status == q.status == g.status == 0
    assert q.method == "compiled-fields" and q.fields == e.fields
    # measured 9.3e-11 rad (quaternion) and 1.3e-12 rad (general body, I_x = I_y): 20x, 40x
    assert np.max(np.abs(q.y - e.y)) < 2e-9
    assert np.max(np.abs(g.y - e.y)) < 5e-11


def test_fields_refuse_a_run_beyond_their_grid(fields):
    with pytest.raises(ValueError, match="every series' grid"):
        st.simulate(st.FAME, Y0, 3 * DAY, fields, formulation="quaternion")


# ------------------------------------------------------------------ ensembles of every model
@pytest.mark.parametrize("which", ["sunline", "fields", "quaternion_fixed"])
def test_ensembles_of_every_model_are_their_single_runs(fields, which, monkeypatch):
    env = {"sunline": KEPLER, "fields": fields, "quaternion_fixed": st.FixedSun(Z, P)}[which]
    form = "quaternion" if which == "quaternion_fixed" else "euler"
    y0s = np.tile(Y0, (3, 1))
    y0s[:, 1] += [0.0, 0.005, 0.01]
    from symtop_gen.propagators import ensemble
    calls = []
    real = ensemble.integrate_many
    monkeypatch.setattr(ensemble, "integrate_many",
                        lambda *a, **k: calls.append(1) or real(*a, **k))
    te = np.linspace(0.0, 0.3 * DAY, 7)
    # DOP853 named: the Sun line's default is Taylor, which runs members one by one
    ens = st.simulate(st.FAME, y0s, 0.3 * DAY, env, t_eval=te, formulation=form,
                      propagator=st.DOP853())
    for i in range(3):
        one = st.simulate(st.FAME, y0s[i], 0.3 * DAY, env, t_eval=te, formulation=form,
                          propagator=st.DOP853())
        np.testing.assert_array_equal(ens.y[i], one.y)
        assert ens.member(i).drift == one.drift
    # Euler forms run in one parallel call; the quaternion form tracks angle branches through
    # every step, so its members run one by one
    assert len(calls) == (0 if which == "quaternion_fixed" else 1)


# ------------------------------------------------------------------ refusals by name
def test_propagators_refuse_what_a_system_does_not_bring(fields):
    # Taylor kernels are generated for one and two fields (generated/taylor_fields.py)
    three = st.PressureFields(list(fields.series) + [SolarWindField().realize(0.0, 2 * DAY, 600.0,
                                                                              seed=13)])
    with pytest.raises(ValueError, match="Taylor cannot run.*use DOP853"):
        st.simulate(st.FAME, Y0, DAY, three, propagator=st.Taylor())
    with pytest.raises(ValueError, match="Taylor cannot run.*'quaternion'.*use DOP853"):
        st.simulate(st.FAME, Y0, DAY, KEPLER, propagator=st.Taylor(), formulation="quaternion")
    with pytest.raises(ValueError, match="Exact cannot run.*Taylor"):
        st.simulate(st.FAME, Y0, DAY, fields, propagator=st.Exact())
    with pytest.raises(ValueError, match="scaled state.*quaternion"):
        st.simulate(st.FAME, Y0, DAY, Z, P, formulation="quaternion",
                    propagator=st.DOP853(state="scaled"))


def test_detrended_state_restarts_across_the_lit_boundary():
    # the fixed-Sun top's emitted detrended form while fully lit, the generic detrended wrapper
    # of the partly lit form beyond the boundary
    y0 = [0.0, st.FAME.alpha - 0.002, 0.0, 0.0, 2e-5, SPIN]
    te = np.linspace(0.0, DAY, 25)
    a = st.simulate(st.FAME, y0, DAY, Z, P, t_eval=te, propagator=TIGHT)
    b = st.simulate(st.FAME, y0, DAY, Z, P, t_eval=te, propagator=st.DOP853(1e-12, 1e-14,
                                                                            state="scaled"))
    assert len(a.crossings) == len(b.crossings) > 100
    assert [k for _, k in a.crossings] == [k for _, k in b.crossings]
    # measured 2.9e-10 rad over 192 crossings at rtol 1e-12: margin 7x
    assert np.max(np.abs(a.y - b.y)) < 2e-9
