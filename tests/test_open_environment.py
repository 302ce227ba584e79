"""A new environment (tests/open_environment.py, a Sun turning at an arbitrary rate) defined in
one module runs through DOP853, SciPy and the quaternion and auto formulations without a line
of propagator code knowing it, and its physics holds: in the frame turning with the Sun the
motion is autonomous, so the Jacobi integral J = T + V(u) - Omega_s L_Z is conserved."""
import math

import numpy as np
import pytest

import symtop_gen as st
from open_environment import RotatingSun
from symtop_gen.models.shield import energy_invariants

P = 4.514e-6
SPIN = 2 * math.pi / st.FAME_SPIN_PERIOD
Y0 = [0.0, st.FAME_SUN_ANGLE, 0.0, 0.0, 0.0, SPIN]
DAY = 86400.0
ENV = RotatingSun(b=0.05, Omega_s=2 * math.pi / (3 * DAY), P=P)
TE = np.linspace(0.0, DAY, 25)
TIGHT = dict(rtol=1e-12, atol=1e-14)


def jacobi(env, t, y):
    E, _ = energy_invariants(st.FAME, y, env.p_hat(t), env.P)
    return E - env.Omega_s * st.invariants(st.FAME, y)[5]


@pytest.fixture(scope="module")
def euler_run():
    return st.simulate(st.FAME, Y0, DAY, ENV, t_eval=TE, propagator=st.DOP853(**TIGHT))


def test_runs_with_the_compiled_dop853_and_keeps_its_jacobi_integral(euler_run):
    r = euler_run
    assert r.status == 0 and r.method == "compiled-rotating-sun"
    J = np.array([jacobi(ENV, t, r.y[:, k]) for k, t in enumerate(r.t)])
    # measured 2.1e-14 relative at rtol 1e-12 over a day: margin 50x
    assert np.max(np.abs(J - J[0])) / abs(J[0]) < 1e-12
    # and the axis does move with the Sun: the Sun angle changes by more than the tilt b / 2
    u = [st.body_direction(*r.y[:3, k], ENV.p_hat(t))[2] for k, t in enumerate(r.t)]
    assert np.ptp(np.arccos(-np.array(u))) > ENV.b / 2


@pytest.mark.parametrize("formulation", ["quaternion", "auto"])
def test_runs_in_the_quaternion_formulations(euler_run, formulation):
    r = st.simulate(st.FAME, Y0, DAY, ENV, t_eval=TE, formulation=formulation,
                    propagator=st.DOP853(**TIGHT))
    assert r.status == 0 and r.y_quat.shape == (7, TE.size)
    # measured 3.3e-11 rad (quaternion; margin 30x) and 0 (auto: Euler throughout, far from
    # the poles)
    assert np.max(np.abs(r.y - euler_run.y)) < 1e-9
    assert r.drift["quaternion_norm"] < 1e-10


def test_runs_with_scipy_and_agrees_with_the_compiled_core(euler_run):
    T = 0.1 * DAY
    te = TE[TE <= T]
    r = st.simulate(st.FAME, Y0, T, ENV, t_eval=te, propagator=st.SciPy(**TIGHT))
    assert r.status == 0 and r.method == "scipy-rotating-sun"
    # the same DOP853 steps up to round-off: measured 1.4e-14 rad, margin 70x
    assert np.max(np.abs(r.y - euler_run.y[:, :te.size])) < 1e-12


def test_a_sun_at_rest_is_the_fixed_sun_model():
    env = RotatingSun(b=0.05, Omega_s=0.0, P=P)
    r = st.simulate(st.FAME, Y0, DAY, env, t_eval=TE, propagator=st.DOP853(**TIGHT))
    rf = st.simulate(st.FAME, Y0, DAY, env.p_hat(0.0), P, t_eval=TE, propagator=st.DOP853(**TIGHT))
    # composed from the generated parts vs the fused generated rhs_symtop: measured 5e-13 rad,
    # margin 20x
    assert np.max(np.abs(r.y - rf.y)) < 1e-11


def test_an_ensemble_of_the_new_environment_runs_in_parallel_bit_for_bit(euler_run):
    envs = [ENV, RotatingSun(b=0.04, Omega_s=ENV.Omega_s, P=P)]
    ens = st.simulate([st.Model(st.FAME, e) for e in envs], np.tile(Y0, (2, 1)), DAY,
                      t_eval=TE, propagator=st.DOP853(**TIGHT))
    np.testing.assert_array_equal(ens.member(0).y, euler_run.y)


def test_propagators_that_need_more_refuse_it_by_name():
    with pytest.raises(ValueError, match="Taylor cannot run.*DOP853"):
        st.simulate(st.FAME, Y0, DAY, ENV, propagator=st.Taylor())
    with pytest.raises(ValueError, match="Exact cannot run"):
        st.simulate(st.FAME, Y0, DAY, ENV, propagator=st.Exact())
