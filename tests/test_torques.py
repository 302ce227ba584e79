"""Generated torques vs an independent 2-D quadrature, and their structure."""
import math

import numpy as np
import pytest

import symtop_gen as st
from symtop_gen.verify.check import quadrature_torque, random_lit_case


@pytest.mark.parametrize("seed", range(5))
def test_generated_torque_matches_quadrature(seed):
    rng = np.random.default_rng(100 + seed)
    for _ in range(20):
        sc, ang, p = random_lit_case(rng)
        pb = st.body_direction(*ang, p)
        for part in ("cone", "top", "total"):
            K = st.torque(sc, *ang, p, 2e-6, part)
            Kq = quadrature_torque(sc, pb, 2e-6, part)
            assert np.linalg.norm(K - Kq) <= 1e-10 * np.linalg.norm(Kq)


def test_torque_is_perpendicular_to_axis_and_pressure(fame):
    sc, y0, p, P, w = fame
    K = st.torque(sc, 0.3, 0.5, 1.1, p, P)
    pb = st.body_direction(0.3, 0.5, 1.1, p)
    assert abs(K[2]) < 1e-20 and abs(K @ pb) < 1e-12 * np.linalg.norm(K)


def test_nulling_angle_zeroes_torque(fame):
    sc, y0, p, P, w = fame
    al = st.nulling_angle(sc)
    assert 0.5 < al < math.pi / 2
    K = st.torque(sc.replace(alpha=al), 0.2, st.FAME_SUN_ANGLE, 0.4, p, P)
    K0 = st.torque(sc.replace(alpha=math.pi / 2), 0.2, st.FAME_SUN_ANGLE, 0.4, p, P)
    assert np.linalg.norm(K) < 1e-12 * np.linalg.norm(K0)


def test_flat_shield_limit_continuous():
    sc = st.FAME.replace(alpha=math.pi / 2)
    sc2 = st.FAME.replace(alpha=math.pi / 2 - 1e-7)
    p = np.array([0.0, 0.0, -1.0])
    K1 = st.torque(sc, 0.1, 0.6, 0.2, p, 1.0)
    K2 = st.torque(sc2, 0.1, 0.6, 0.2, p, 1.0)
    assert np.allclose(K1, K2, rtol=1e-5)
