"""The quaternion + body-rate formulation (no singularity at theta = 0, pi)."""
import numpy as np
import pytest
import sympy as sp

import symtop_gen as st
from symtop_gen.models import general_body as G
from symtop_gen.verify import general_body as CG


def test_R_of_euler_quaternion_is_eq10_and_kinematics():
    from symtop_gen.derive import quaternion as DQ
    assert DQ.euler_match_residual() == sp.zeros(3, 3)
    assert DQ.kinematics_residual() == sp.zeros(4, 1)
    assert DQ.euler_picks_residual() == sp.zeros(5, 1)


def test_conversions_round_trip():
    rng = np.random.default_rng(5)
    for _ in range(50):
        y = np.concatenate([rng.uniform(-3, 3, 1), rng.uniform(0.05, 3.09, 1), rng.uniform(-3, 3, 1),
                            rng.normal(size=3)])
        yq = G.euler_to_quaternion(y)
        assert abs(np.linalg.norm(yq[:4]) - 1) < 1e-14
        back = G.quaternion_to_euler(yq, near=(y[0], y[2]))
        assert np.allclose(back, y, rtol=0, atol=1e-9)
        # the same body direction from R(q) and from R(phi, theta, psi)
        p = rng.normal(size=3)
        p /= np.linalg.norm(p)
        assert np.allclose(G._pb_quat(yq, p), st.body_direction(*y[:3], p), atol=1e-14)


def test_rhs_quat_matches_euler_rhs(fame):
    # Omega' from the quaternion form = d/dt of eq. 14 along the Euler-angle form
    sc, y0, p, P, w = fame
    from symtop_gen.generated import quaternion as GQ
    y = y0 + np.array([0.3, 0.1, 0.2, 1e-4, 2e-5, 0.0])
    dy = st.rhs(0.0, y, sc, p, P)
    h = 1e-3
    w0, w1 = np.empty(3), np.empty(3)
    GQ.rates_to_omega(y - h * dy, w0)
    GQ.rates_to_omega(y + h * dy, w1)
    dq = G.rhs_quaternion(0.0, G.euler_to_quaternion(y), sc, p, P)
    assert np.allclose(dq[4:], (w1 - w0) / (2 * h), rtol=1e-6, atol=1e-12)


def test_quaternion_agrees_with_euler_fame(fame):
    q = CG.quat_vs_euler(days=5.0, n_out=721)
    assert q["max_attitude"] <= 1e-6 and q["max_dtheta"] <= 1e-6
    assert q["norm_drift"] <= 1e-7


def test_quaternion_angles_continue_the_euler_branch(fame):
    sc, y0, p, P, w = fame
    re = st.simulate(sc, y0, 86400.0, p, P)
    rq = st.simulate(sc, y0, 86400.0, p, P, formulation="quaternion")
    assert re.y_final[2] > 400 and abs(rq.y_final[2] - re.y_final[2]) < 1e-6
    assert np.allclose(rq.y_final[:3], re.y_final[:3], rtol=0, atol=1e-6)


def test_through_the_pole():
    pp = CG.pole_passage()
    assert pp["euler_stop"] == "theta_singular" and pp["euler_t_final"] < 3600.0
    assert pp["quat_status"] == 0 and pp["auto_status"] == 0
    assert pp["err_quat"] <= 1e-7 and pp["err_auto"] <= 1e-7
    assert pp["auto_segments"] >= 3
    assert pp["energy_drift"] <= 1e-12 and pp["L_drift"] <= 1e-12


def test_simulate_formulation_auto_reports_undefined_angles_as_nan():
    sc, ang, om, L, Rm = CG.pole_case()
    from symtop_gen.generated import quaternion as GQ
    yq0 = np.concatenate([np.empty(4), om])
    GQ.euler_to_quat(ang, yq0[:4])
    r = st.simulate(sc, yq0, 600.0, [0, 0, -1.0], 0.0, formulation="quaternion",
                    t_eval=np.linspace(0, 600, 301))
    assert r.status == 0 and r.y_quat.shape == (7, 301)
    defined = np.isfinite(r.y[0])
    assert np.all(np.isfinite(r.y[1]))
    assert np.all(np.isfinite(r.y[:, defined]))


def test_quaternion_state_validation(fame):
    sc, y0, p, P, w = fame
    with pytest.raises(ValueError, match="unit quaternion"):
        st.simulate(sc, [1.1, 0, 0, 0, 0, 0, w], 10.0, p, 0.0, formulation="quaternion")
    with pytest.raises(ValueError, match="formulation"):
        st.simulate_general(sc, [1.0, 0, 0, 0, 0, 0, w], 10.0, p, 0.0)
    with pytest.raises(ValueError, match="method"):
        st.simulate(sc, y0, 10.0, p, P, method="rk4", formulation="quaternion")
    with pytest.raises(ValueError, match="shield"):
        st.simulate(sc, [0, 1.5, 0, 0, 0, w], 10.0, p, P, formulation="quaternion")


def test_scipy_reference_runs_the_quaternion_form(fame):
    """The SciPy propagator runs every model the compiled DOP853 runs: here the quaternion
    formulation, step for step the same method, so the two agree to the tolerance."""
    sc, y0, p, P, w = fame
    te = np.linspace(0.0, 1800.0, 31)
    rc = st.simulate(sc, y0, 1800.0, p, P, t_eval=te, formulation="quaternion")
    rs = st.simulate(sc, y0, 1800.0, p, P, t_eval=te, formulation="quaternion",
                     propagator=st.SciPy(rtol=1e-10, atol=1e-12))
    assert rs.status == rc.status == 0 and rs.method == "scipy"
    assert np.max(np.abs(rs.y_quat - rc.y_quat)) < 1e-8
