"""Any rigid body (memo eq. 15) with the shield torques."""
import math

import numpy as np
import pytest
import sympy as sp

import symtop_gen as st
from symtop_gen.models import general_body as G


def test_reduces_to_symmetric_top_identically():
    from symtop_gen.derive.general_body import symmetric_reduction_residual, symmetric_rhs_residual
    assert symmetric_reduction_residual() == sp.zeros(3, 1)
    assert symmetric_rhs_residual() == sp.zeros(3, 1)


def test_rhs_general_equals_rhs_symtop_numerically(fame):
    sc, y0, p, P, w = fame
    body = st.GeneralSpacecraft.from_spacecraft(sc)
    rng = np.random.default_rng(3)
    for _ in range(20):
        y = y0 + np.concatenate([rng.normal(scale=0.1, size=3), rng.normal(scale=1e-4, size=3)])
        a, b = st.rhs(0.0, y, sc, p, P), G.rhs_general(0.0, y, body, p, P)
        assert np.max(np.abs(a - b)) <= 1e-12 * np.max(np.abs(a))


def test_run_with_equal_moments_matches_simulate(fame):
    sc, y0, p, P, w = fame
    T = 2 * 86400
    te = np.linspace(0, T, 201)
    r0 = st.simulate(sc, y0, T, p, P, t_eval=te)
    r1 = st.simulate_general(st.GeneralSpacecraft.from_spacecraft(sc), y0, T, p, P, t_eval=te)
    assert r1.status == 0
    assert np.max(np.abs(r1.y[:3] - r0.y[:3])) <= 1e-9
    assert np.max(np.abs(r1.y[3:] - r0.y[3:])) <= 1e-9 * w


def test_asymmetric_body_torque_free_invariants_and_quaternion_agreement(fame):
    sc, y0, p, P, w = fame
    body = st.GeneralSpacecraft.from_spacecraft(sc, I_x=95.0, I_y=120.0)
    y = y0.copy()
    y[3], y[4] = 1e-4, 2e-5
    T = 86400.0
    te = np.linspace(0, T, 97)
    re = st.simulate_general(body, y, T, p, 0.0, rtol=1e-12, atol=1e-14, t_eval=te)
    rq = st.simulate_general(body, y, T, p, 0.0, rtol=1e-12, atol=1e-14, t_eval=te,
                             formulation="quaternion")
    assert re.status == 0 and rq.status == 0
    for r in (re, rq):
        assert r.drift["energy"] <= 1e-10 and r.drift["angular_momentum"] <= 1e-10
        assert r.drift["L_direction"] <= 1e-10
    assert np.max(G.attitude_difference(re.y_quat, rq.y_quat)) <= 1e-8
    # the asymmetric body's Omega_z is not conserved (it is for the symmetric top)
    wz = re.y_quat[6]
    assert np.ptp(wz) > 1e-9 * abs(wz[0])


def test_asymmetric_body_with_torque_keeps_its_integrals(fame):
    """An asymmetric body under the shield torque, p_hat fixed: E = T + V(u) and L . p_hat are
    integrals for any rigid body (K = -V'(u) z_hat x p_hat does work -dV/dt and has no component
    along p_hat), checked along the run from the body's own invariants_general.  Measured over
    the day: E drift 1.6e-13 of E (1.4e-10 of V; limit 2e-12 of E, margin 12x), L . p_hat
    drift 1.3e-10 of itself (limit 1e-9, margin 7x); the Sun angle stays within 9.5e-4 rad of
    the symmetric top's (the unequal transverse moments' nutation; limit 3e-3, margin 3x)."""
    from symtop_gen.generated import exact as GE
    from symtop_gen.generated import general_body as GG
    from symtop_gen.generated import shield_torque as GS
    sc, y0, p, P, w = fame
    body = st.GeneralSpacecraft.from_spacecraft(sc, I_x=100.0, I_y=118.0)
    t = np.linspace(0.0, 86400.0, 49)
    r = st.simulate_general(body, y0, 86400.0, p, P, t_eval=t)
    assert r.status == 0 and np.all(np.isfinite(r.y))
    rs = st.simulate(sc, y0, 86400.0, p, P, t_eval=t)
    assert np.max(np.abs(r.y[1] - rs.y[1])) < 3e-3
    k = np.empty(2)
    GS.torque_coefficients(sc.geom, k)
    kk = np.array([P, k[0], k[1]])
    inv = np.empty(8)
    E, Lp = [], []
    for y in r.y.T:
        GG.invariants_general(y, np.array([100.0, 118.0, sc.I_z]), inv)
        E.append(inv[3] + GE.potential_fully_lit(st.body_direction(*y[:3], p)[2], kk))
        Lp.append(inv[5:8] @ p)
    E, Lp = np.array(E), np.array(Lp)
    assert np.max(np.abs(E - E[0])) < 2e-12 * abs(E[0])
    assert np.max(np.abs(Lp - Lp[0])) < 1e-9 * abs(Lp[0])


@pytest.mark.parametrize("kw, name", [
    (dict(I_x=-1.0), "I_x"), (dict(I_y=0.0), "I_y"), (dict(I_z=300.0), "I_z"),
    (dict(I_x=10.0, I_y=10.0, I_z=25.0), "I_z"), (dict(I_x=40.0, I_y=10.0, I_z=25.0), "I_x"),
    (dict(a=-1.0), "a"), (dict(alpha=2.0), "alpha"), (dict(albedo_cone=1.5), "albedo_cone"),
])
def test_validation_names_parameter(kw, name):
    d = dict(a=0.8, b=1.6, h=0.5, alpha=math.radians(80), albedo_cone=0.3, albedo_top=0.1,
             I_x=109.1, I_y=109.1, I_z=145.5)
    d.update(kw)
    with pytest.raises(ValueError, match=name):
        st.GeneralSpacecraft(**d)


def test_entry_points_validate(fame):
    sc, y0, p, P, w = fame
    with pytest.raises(ValueError, match="sc"):
        st.simulate_general("FAME", y0, 10.0, p, P)
    with pytest.raises(ValueError, match="formulation"):
        st.simulate_general(sc, y0, 10.0, p, P, formulation="matrix")
    with pytest.raises(ValueError, match="switch_angle"):
        st.simulate_general(sc, y0, 10.0, p, P, formulation="auto", switch_angle=1.0)
    with pytest.raises(ValueError, match="t_end"):
        st.simulate_general(sc, y0, -1.0, p, P)
    with pytest.raises(ValueError, match="p_hat"):
        st.simulate_general(sc, y0, 10.0, [0, 0, 2.0], P)
    with pytest.raises(ValueError, match="theta"):
        st.simulate_general(sc, [0, 0, 0, 0, 0, w], 10.0, p, 0.0)


@pytest.mark.parametrize("frame", ["fixed", "sunline"])
def test_compiled_state_conversions_are_the_per_sample_ones(frame):
    """The frames' compiled conversions of whole segments (to_euler_many, to_quaternion_many,
    what the reports call) give the per-sample to_euler / to_quaternion bit for bit: random
    quaternions (not normalised) and branch references (some undefined), states at the pole
    (NaN angles), random Euler states and times."""
    from symtop_gen.models.sunline import SunLineFrame
    fr = G.FixedFrame if frame == "fixed" else SunLineFrame(
        np.array([2 * math.pi / (365.25 * 86400.0), 0.0167, 0.3]))
    rng = np.random.default_rng(5)
    n = 400
    t = rng.uniform(0.0, 3e7, n)
    qs = rng.normal(size=(7, n))
    qs[:4, ::13] = np.array([1.0, 1e-9, -2e-9, 0.0])[:, None]      # at the pole
    near = rng.normal(scale=30.0, size=(2, n))
    near[0, ::7] = np.nan
    near[1, ::5] = np.nan
    a = fr.to_euler_many(t, qs, near)
    b = np.stack([fr.to_euler(t[k], qs[:, k], near[:, k]) for k in range(n)], axis=1)
    assert np.array_equal(np.isnan(a), np.isnan(b)) and np.isnan(a[0, ::13]).all()
    assert np.array_equal(np.nan_to_num(a), np.nan_to_num(b))
    es = np.concatenate([rng.uniform(-10.0, 10.0, size=(3, n)),
                         rng.normal(scale=1e-3, size=(3, n))])
    a = fr.to_quaternion_many(t, es)
    b = np.stack([fr.to_quaternion(t[k], es[:, k]) for k in range(n)], axis=1)
    assert np.array_equal(a, b)
