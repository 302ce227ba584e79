"""Properties nobody wrote as cases, searched by Hypothesis over valid spacecraft, states,
pressure directions and configurations (bounded: see the settings profile in conftest.py)."""
import math

import numpy as np
from hypothesis import assume, given
from hypothesis import strategies as hs

import symtop_gen as st
from symtop_gen.models.partly_lit import lit_state
from symtop_gen.models.shield import energy_invariants

P1 = 4.514e-6


# ------------------------------------------------------------------ strategies
@hs.composite
def spacecraft(draw, diffuse=True):
    a = draw(hs.floats(0.2, 2.0))
    b = a * draw(hs.floats(1.1, 3.0))
    A_C = draw(hs.floats(0.0, 0.9))
    A_T = draw(hs.floats(0.0, 0.9))
    D_C = draw(hs.floats(0.0, 1.0 - A_C)) if diffuse else 0.0
    D_T = draw(hs.floats(0.0, 1.0 - A_T)) if diffuse else 0.0
    I_xy = draw(hs.floats(10.0, 1000.0))
    I_z = I_xy * draw(hs.floats(0.2, 1.9))
    return st.Spacecraft(a=a, b=b, h=draw(hs.floats(-1.0, 2.0)),
                         alpha=draw(hs.floats(math.radians(40.0), math.pi / 2)),
                         albedo_cone=A_C, albedo_top=A_T, I_xy=I_xy, I_z=I_z,
                         diffuse_cone=D_C, diffuse_top=D_T)


@hs.composite
def unit_vectors(draw):
    v = np.array([draw(hs.floats(-1, 1)) for _ in range(3)])
    assume(np.linalg.norm(v) > 0.1)
    return v / np.linalg.norm(v)


def _angles():
    return hs.tuples(hs.floats(0.0, 2 * math.pi), hs.floats(0.05, math.pi - 0.05),
                     hs.floats(0.0, 2 * math.pi))


@hs.composite
def lit_cases(draw, regime=None):
    """(sc, (phi, theta, psi), p_hat) with the top lit, in the given regime (or any)."""
    sc = draw(spacecraft())
    ang = draw(_angles())
    p = draw(unit_vectors())
    state = lit_state(sc, st.body_direction(*ang, p))
    assume(state != "top_unlit" and (regime is None or state == regime))
    return sc, ang, p


# ------------------------------------------------------------------ the torque
@given(lit_cases())
def test_torque_is_k_times_z_cross_p(case):
    """Every lit regime: the torque is orthogonal to the body z axis and to p_hat (it is
    k(u) z_hat x p_body), so it has no axial component and does no work against p_hat."""
    sc, ang, p = case
    K = st.torque(sc, *ang, p, P1)
    pb = st.body_direction(*ang, p)
    scale = max(np.linalg.norm(K), 1e-300)
    assert abs(K[2]) <= 1e-12 * scale
    assert abs(float(K @ pb)) <= 1e-12 * scale
    zxp = np.array([-pb[1], pb[0], 0.0])
    if np.linalg.norm(zxp) > 1e-6:
        k = float(K @ zxp) / float(zxp @ zxp)
        assert np.linalg.norm(K - k * zxp) <= 1e-12 * scale


@given(spacecraft(), hs.floats(0.0, 2 * math.pi), hs.floats(1e-10, 1e-7))
def test_torque_continuous_across_the_lit_boundary(sc, psi, d):
    """Sun angle alpha -+ d: the fully lit and the partly lit closed forms meet.  The step
    across the boundary, K(alpha + d) - K(alpha - d), is the fully lit side's own step over the
    same 2d, K(alpha - d) - K(alpha - 3d), to within the partly lit torque's (u - u_b)^(3/2)
    term: measured within 7.3 % of the step over 400 examples (limit 25 %, margin 3.4x), while
    a jump of the torque at the boundary makes the two steps differ by the jump itself."""
    p = np.array([0.0, 0.0, -1.0])
    assume(sc.alpha + d < math.pi / 2 - 1e-6)
    lo3 = st.torque(sc, 0.0, sc.alpha - 3 * d, psi, p, P1)
    lo = st.torque(sc, 0.0, sc.alpha - d, psi, p, P1)
    hi = st.torque(sc, 0.0, sc.alpha + d, psi, p, P1)
    assert (np.linalg.norm((hi - lo) - (lo - lo3))
            <= 0.25 * np.linalg.norm(hi - lo) + 1e-13 * np.linalg.norm(lo))


# ------------------------------------------------------------------ conserved quantities
@hs.composite
def fully_lit_runs(draw):
    sc = draw(spacecraft())
    theta = draw(hs.floats(0.2, sc.alpha - 0.1))
    assume(theta > 0.2)
    spin = draw(hs.floats(1e-3, 2e-2)) * draw(hs.sampled_from([1.0, -1.0]))
    y0 = np.array([draw(hs.floats(0, 6.28)), theta, draw(hs.floats(0, 6.28)),
                   draw(hs.floats(-1e-5, 1e-5)), draw(hs.floats(-1e-6, 1e-6)), spin])
    return sc, y0


@given(fully_lit_runs(), hs.sampled_from([1e-8, 1e-10, 1e-12]))
def test_short_run_keeps_axial_rate_energy_and_momentum_along_p(run, rtol):
    """Under the shield torque (K_z = 0, K . p_hat = 0, K = -V'(u) z x p_hat): Omega_z, the
    energy T + V(u) and L . p_hat are held by a short run, to a tolerance that scales with
    rtol."""
    sc, y0 = run
    p = np.array([0.0, 0.0, -1.0])
    r = st.simulate(sc, y0, 2 * 3600.0, p, P1, propagator=st.DOP853(rtol=rtol, atol=rtol * 1e-3,
                                                                     partly_lit="stop"))
    assume(r.status == 0)
    i0, i1 = st.invariants(sc, y0), st.invariants(sc, r.y_final)
    assert abs(i1[0] - i0[0]) <= 1e3 * rtol * abs(i0[0])
    Lp0, Lp1 = float(i0[3:] @ p), float(i1[3:] @ p)
    assert abs(Lp1 - Lp0) <= 1e3 * rtol * i0[2]
    E0, _ = energy_invariants(sc, y0, p, P1)
    E1, _ = energy_invariants(sc, r.y_final, p, P1)
    assert abs(E1 - E0) <= 1e3 * rtol * abs(E0)
    assert r.drift["energy"] <= 1e3 * rtol and r.drift["L_p"] <= 1e3 * rtol


@given(fully_lit_runs(), hs.sampled_from([1e-8, 1e-10, 1e-12]))
def test_torque_free_run_keeps_energy_and_momentum(run, rtol):
    sc, y0 = run
    r = st.simulate(sc, y0, 3600.0, [0.0, 0.0, -1.0], 0.0,
                    propagator=st.DOP853(rtol=rtol, atol=rtol * 1e-3))
    assume(r.status == 0)
    i0, i1 = st.invariants(sc, y0), st.invariants(sc, r.y_final)
    assert abs(i1[1] - i0[1]) <= 1e3 * rtol * abs(i0[1])
    assert np.linalg.norm(i1[3:] - i0[3:]) <= 1e3 * rtol * i0[2]


# ------------------------------------------------------------------ one backend against another
@given(fully_lit_runs())
def test_general_body_with_equal_moments_is_the_symmetric_top(run):
    sc, y0 = run
    body = st.GeneralSpacecraft.from_spacecraft(sc)
    p = [0.0, 0.0, -1.0]
    te = np.linspace(0.0, 1800.0, 7)
    a = st.simulate(sc, y0, 1800.0, p, P1, t_eval=te,
                    propagator=st.DOP853(rtol=1e-12, atol=1e-14, partly_lit="stop"))
    b = st.simulate(body, y0, 1800.0, p, P1, t_eval=te,
                    propagator=st.DOP853(rtol=1e-12, atol=1e-14, partly_lit="stop"))
    assume(a.status == 0 and b.status == 0)
    assert np.max(np.abs(a.y - b.y)) <= 1e-7


@given(fully_lit_runs())
def test_quaternion_and_euler_forms_agree(run):
    sc, y0 = run
    p = [0.0, 0.0, -1.0]
    te = np.linspace(0.0, 1800.0, 7)
    kw = dict(t_eval=te, propagator=st.DOP853(rtol=1e-12, atol=1e-14, partly_lit="stop"))
    e = st.simulate(sc, y0, 1800.0, p, P1, **kw)
    q = st.simulate(sc, y0, 1800.0, p, P1, formulation="quaternion", **kw)
    assume(e.status == 0 and q.status == 0)
    # compare attitudes (angles mod 2 pi) and rates
    d = np.abs(np.angle(np.exp(1j * (e.y[:3] - q.y[:3]))))
    assert np.max(d) <= 1e-7 and np.max(np.abs(e.y[3:] - q.y[3:])) <= 1e-9
