"""Bad input is rejected with a ValueError naming the parameter and its range."""
import math

import numpy as np
import pytest

import symtop_gen as st

P = 4.5e-6
PH = np.array([0.0, 0.0, -1.0])


@pytest.mark.parametrize("field,value,msg", [
    ("a", -1.0, "a must be > 0"), ("a", float("nan"), "a must be finite"),
    ("b", 0.5, "b must be > a"), ("h", float("inf"), "h must be finite"),
    ("alpha", 0.0, "alpha must be in (0, pi/2]"), ("alpha", 1.6, "alpha must be in (0, pi/2]"),
    ("albedo_cone", 1.2, "albedo_cone must be in [0, 1]"), ("albedo_top", -0.1, "albedo_top"),
    ("I_xy", 0.0, "I_xy must be > 0"), ("I_z", 1000.0, "I_z must be <= 2 I_xy"),
    ("diffuse_cone", 0.8, "albedo_cone + diffuse_cone must be <= 1"),
])
def test_spacecraft_rejects(field, value, msg):
    with pytest.raises(ValueError) as e:
        st.FAME.replace(**{field: value})
    assert msg in str(e.value)


def test_h_may_be_zero_or_negative():
    st.FAME.replace(h=0.0)
    st.FAME.replace(h=-0.3)


def test_p_hat_must_be_unit():
    with pytest.raises(ValueError, match="p_hat must be a unit vector"):
        st.torque(st.FAME, 0, 0.5, 0, [0, 0, -2.0], P)


def test_states_rejected(fame):
    sc, y0, p, P_, w = fame
    with pytest.raises(ValueError, match="y must be finite"):
        st.rhs(0.0, [0, float("nan"), 0, 0, 0, w], sc, p, P)
    with pytest.raises(ValueError, match="theta"):
        st.rhs(0.0, [0, 0.0, 0, 0, 0, w], sc, p, P)
    with pytest.raises(ValueError, match="theta"):
        st.simulate(sc, [0, math.pi, 0, 0, 0, w], 10.0, p, P)


def test_partly_lit_shield_detected():
    """Sun angle 35 deg > alpha = 30 deg: detected and given the partly lit closed form (issue
    4.2) instead of an error; what is derived only for the fully lit shield still refuses."""
    from symtop_gen.verify.check import quadrature_torque
    from symtop_gen.models.partly_lit import lit_state
    sc = st.FAME.replace(alpha=math.radians(30))   # Sun angle 35 deg > alpha
    pb = st.body_direction(0, st.FAME_SUN_ANGLE, 0, PH)
    assert lit_state(sc, pb) == "partly_lit"
    K = st.torque(sc, 0, st.FAME_SUN_ANGLE, 0, PH, P)
    Kq = quadrature_torque(sc, pb, P, "total", n_gamma=2 ** 14)     # O(h^2) at the shadow line
    assert np.linalg.norm(K - Kq) <= 1e-7 * np.linalg.norm(Kq)
    y = [0, st.FAME_SUN_ANGLE, 0, 0, 0, 0.005]
    assert np.all(np.isfinite(st.rhs(0.0, y, sc, PH, P)))
    st.torque(sc, 0, st.FAME_SUN_ANGLE, 0, PH, P, part="top")
    with pytest.raises(ValueError, match="p_hat: the shield is not fully lit"):
        st.precession_rate(sc, st.FAME_SUN_ANGLE, 0.005, PH, P)     # eq. 57: fully lit only
    with pytest.raises(ValueError, match="not fully lit"):
        st.simulate(sc, y, 10.0, PH, P, partly_lit="stop")           # the memo's model only
    with pytest.raises(ValueError, match="partly_lit must be"):
        st.simulate(sc, y, 10.0, PH, P, partly_lit="extrapolate")


def test_top_unlit_detected():
    with pytest.raises(ValueError, match="flat top is unlit"):
        st.torque(st.FAME, 0, math.radians(100), 0, PH, P)


def test_other_entry_points():
    with pytest.raises(ValueError, match="part must be one of"):
        st.torque(st.FAME, 0, 0.5, 0, PH, P, part="skirt")
    with pytest.raises(ValueError, match="P must be >= 0"):
        st.torque(st.FAME, 0, 0.5, 0, PH, -1.0)
    with pytest.raises(ValueError, match="spin_rate must be nonzero"):
        st.precession_rate(st.FAME, 0.5, 0.0, PH, P)
    with pytest.raises(ValueError, match="t_end must be > 0"):
        st.simulate(st.FAME, [0, 0.6, 0, 0, 0, 0.005], -1.0, PH, P)
    with pytest.raises(ValueError, match="sc must be"):
        st.nulling_angle("FAME")
    with pytest.raises(ValueError, match="method must be"):
        st.simulate(st.FAME, [0, 0.6, 0, 0, 0, 0.005], 1.0, PH, P, method="rk4")
