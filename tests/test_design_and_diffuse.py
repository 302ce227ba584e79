"""Design inversion (cone_angle_for) and diffuse reflection."""
import math

import numpy as np
import pytest

import symtop_gen as st
from symtop_gen.generated.constants import RADIATION_PRESSURE_1AU as P
from symtop_gen.verify.check import quadrature_torque

W = 2 * math.pi / st.FAME_SPIN_PERIOD
PH = np.array([0.0, 0.0, -1.0])


@pytest.mark.parametrize("days", [7.0, 10.0, 25.0, -40.0])
def test_cone_angle_for_inverts_precession_rate(days):
    al = st.cone_angle_for(st.FAME, days * 86400, st.FAME_SUN_ANGLE, W, PH, P)
    r = st.precession_rate(st.FAME.replace(alpha=al), st.FAME_SUN_ANGLE, W, PH, P)
    flat = st.precession_rate(st.FAME.replace(alpha=math.pi / 2), st.FAME_SUN_ANGLE, W, PH, P)
    assert 2 * math.pi / r * math.copysign(1, flat) == pytest.approx(days * 86400, rel=1e-10)
    assert st.FAME_SUN_ANGLE < al <= math.pi / 2


def test_long_period_tends_to_nulling_angle():
    al = st.cone_angle_for(st.FAME, 1e6 * 86400, st.FAME_SUN_ANGLE, W, PH, P)
    assert al == pytest.approx(st.nulling_angle(st.FAME), abs=1e-5)


def test_cone_angle_for_unreachable():
    with pytest.raises(ValueError, match="precession_period: no cone angle"):
        st.cone_angle_for(st.FAME, 60.0, st.FAME_SUN_ANGLE, W, PH, P)   # a 1-minute precession
    with pytest.raises(ValueError, match="precession_period must be nonzero"):
        st.cone_angle_for(st.FAME, 0.0, st.FAME_SUN_ANGLE, W, PH, P)


def test_diffuse_torque_matches_quadrature_and_reduces():
    sc = st.FAME.replace(diffuse_cone=0.4, diffuse_top=0.3, albedo_cone=0.2)
    pb = st.body_direction(0.2, 0.5, 0.7, PH)
    K = st.torque(sc, 0.2, 0.5, 0.7, PH, P)
    Kq = quadrature_torque(sc, pb, P, "total")
    assert np.linalg.norm(K - Kq) <= 1e-10 * np.linalg.norm(Kq)
    K0 = st.torque(sc.replace(diffuse_cone=0.0, diffuse_top=0.0), 0.2, 0.5, 0.7, PH, P)
    assert not np.allclose(K, K0)
    Ktop = st.torque(sc, 0.2, 0.5, 0.7, PH, P, part="top")
    Ktop0 = st.torque(sc.replace(diffuse_top=0.0), 0.2, 0.5, 0.7, PH, P, part="top")
    assert np.allclose(Ktop, Ktop0, rtol=1e-14, atol=0)


def test_diffuse_rows_agree():
    from symtop_gen.derive.diffuse import check_rows
    assert all(r.verdict == "agrees" for r in check_rows())
