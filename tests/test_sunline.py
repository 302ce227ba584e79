"""Sun-line frame and Earth's orbit."""
import math

import numpy as np
import pytest
import sympy as sp

import symtop_gen as st
from symtop_gen.generated import sunline as GL
from symtop_gen.generated import symtop_rhs as GR
from symtop_gen.generated.constants import SIDEREAL_YEAR
from symtop_gen.models import sunline as SLR


# ------------------------------------------------------------------ symbolic
def test_reduces_to_eq18_identically():
    from symtop_gen.derive.sunline_frame import reduction_residual
    assert all(e == 0 for e in reduction_residual())


def test_frame_terms_vanish_term_by_term_without_rotation():
    from symtop_gen.derive import symbols as S
    from symtop_gen.derive.sunline_frame import frame_terms
    for e in frame_terms():
        assert sp.expand(e.subs({S.dlam: 0, S.ddlam: 0})) == 0
        assert e != 0


def test_sun_line_sign_and_omega():
    from symtop_gen.derive.sunline_frame import omega_rotation_residual, sun_line_checks
    for res in sun_line_checks().values():
        assert all(sp.simplify(x) == 0 for x in res)
    assert all(x == 0 for x in omega_rotation_residual())


def test_first_order_precession_shift_formula():
    from symtop_gen.derive import symbols as S
    from symtop_gen.derive.sunline_frame import omega_p_function, phi_i, precession_shift, theta_i
    _, r1, r2 = precession_shift()
    O = omega_p_function()(theta_i)
    assert sp.simplify(r1 + S.dlam * sp.cos(phi_i) * O.diff(theta_i) / O) == 0
    # constant Omega_p: the axis circles Omega Z - lambda' Y at sqrt(Omega^2 + lambda'^2)
    w = sp.Symbol("w", positive=True)
    r2c = r2.subs(O.diff(theta_i, 2), 0).subs(O.diff(theta_i), 0).subs(O, w)
    assert sp.simplify(r2c - S.dlam ** 2 / (2 * w)) == 0


def test_emitter_parenthesizes_power_denominators():
    from symtop_gen.codegen.emitter import ArrayArgPrinter
    a, b, c = sp.symbols("a b c")
    p = ArrayArgPrinter({a: "a", b: "b", c: "c"})
    env = {"a": 1.3, "b": 1.7, "c": 0.4, "math": math}
    for e in (a / b ** 2, a / b ** 4, -a * c / b ** 3, a / (2 * b ** 2), a / (b + c) ** 2):
        assert eval(p.doprint(e), env) == pytest.approx(float(e.subs({a: 1.3, b: 1.7, c: 0.4})),
                                                        rel=1e-14)


# ------------------------------------------------------------------ generated vs SymPy
def test_generated_accel_matches_sympy():
    from symtop_gen.derive import symbols as S
    from symtop_gen.derive.sunline_frame import symmetric_top_accelerations_sunline
    acc = symmetric_top_accelerations_sunline().subs(S.beta, 1 - S.I_z / S.I_xy)
    args = list(S.ANGLES + S.RATES) + [S.K_x, S.K_y, S.K_z, S.I_xy, S.I_z, S.dlam, S.ddlam]
    f = sp.lambdify(args, list(acc), "mpmath")
    rng = np.random.default_rng(5)
    out = np.empty(3)
    for _ in range(20):
        y = np.concatenate([rng.uniform(0.2, 2.9, 3), rng.normal(scale=1e-2, size=3)])
        K = rng.normal(size=3)
        inertia = np.array([rng.uniform(1, 3), rng.uniform(0.5, 2)])
        lr = rng.normal(size=2) * 1e-2
        GL.accel_symtop_sunline(y, K, inertia, lr, out)
        ref = np.array([float(v) for v in f(*y, *K, *inertia, *lr)])
        assert np.max(np.abs(out - ref)) <= 1e-12 * np.max(np.abs(ref))


def test_sunline_rhs_equals_fixed_rhs_without_rotation(fame):
    """n_orb -> 0: the fused Sun-line RHS is the fixed-frame rhs_symtop (memo eq. 18, 51)."""
    sc, y0, p, P, w = fame
    pv = st.models.shield.params_vector(sc, p, P)
    ps = SLR.params_vector_sunline(sc, p, P, np.array([0.0, 0.0, 0.0]))
    rng = np.random.default_rng(2)
    a, b = np.empty(6), np.empty(6)
    for _ in range(10):
        y = y0 + np.concatenate([rng.normal(scale=0.1, size=3), rng.normal(scale=1e-4, size=3)])
        GR.rhs_symtop(0.0, y, pv, a)
        GL.rhs_symtop_sunline(123.0, y, ps, b)
        assert np.allclose(a, b, rtol=1e-13, atol=1e-25)


def test_orbit_state_against_kepler():
    from scipy.optimize import brentq
    e, M0 = 0.0167, 0.7
    n = 2 * math.pi / SIDEREAL_YEAR
    for t in (0.0, 1e6, 9.9e6, 2.5e7, 3.1e7):
        E_ref = brentq(lambda E: E - e * math.sin(E) - (n * t + M0), -10, 20, xtol=1e-15)
        s = st.orbit_state(t, "kepler", e, M0)
        assert s[0] == pytest.approx(E_ref, abs=1e-13)
        r = 1 - e * math.cos(E_ref)
        assert s[4] == pytest.approx(1 / r ** 2, rel=1e-14)
        assert s[2] == pytest.approx(n * math.sqrt(1 - e * e) / r ** 2, rel=1e-14)
        # lambda'' by finite differences of lambda'
        h = 1e3
        d = (st.orbit_state(t + h, "kepler", e, M0)[2] - st.orbit_state(t - h, "kepler", e, M0)[2]) / (2 * h)
        assert s[3] == pytest.approx(d, rel=1e-6, abs=1e-22)
        # lambda(t) - lambda(0): integral of lambda'
        nu = lambda E: 2 * math.atan2(math.sqrt(1 + e) * math.sin(E / 2), math.sqrt(1 - e) * math.cos(E / 2))  # noqa: E731
        E0 = brentq(lambda E: E - e * math.sin(E) - M0, -10, 20, xtol=1e-15)
        dl = (nu(E_ref) - nu(E0) + math.pi) % (2 * math.pi) - math.pi
        assert (s[1] - dl + math.pi) % (2 * math.pi) - math.pi == pytest.approx(0.0, abs=1e-12)
    c = st.orbit_state(1e7)
    assert c[2] == n and c[3] == 0.0 and c[4] == 1.0 and c[1] == pytest.approx(n * 1e7, rel=1e-15)


def test_newton_converges_to_roundoff():
    from symtop_gen.derive.earth_orbit import newton_convergence
    assert newton_convergence(n=2001) < 8.0


# ------------------------------------------------------------------ dynamics
def test_torque_free_momentum_fixed_inertially(fame):
    sc, y0, p, P, w = fame
    y = y0.copy()
    y[3], y[4] = 1e-4, -3e-5
    T = 2 * 86400.0
    r = st.simulate_sunline(sc, y, T, p, 0.0, orbit="kepler", mean_anomaly0=2.0,
                            rtol=1e-12, atol=1e-14)
    assert r.status == 0 and r.drift["axial_rate"] < 1e-12
    s0 = st.orbit_state(0.0, "kepler", None, 2.0)
    s1 = st.orbit_state(T, "kepler", None, 2.0)
    i0 = SLR.invariants_sunline(sc, y, s0[2])
    i1 = SLR.invariants_sunline(sc, r.y_final, s1[2])
    c, s = math.cos(s1[1]), math.sin(s1[1])
    Ry = np.array([[c, 0, -s], [0, 1, 0], [s, 0, c]])
    assert np.linalg.norm(Ry @ i0[3:] - i1[3:]) < 1e-11 * np.linalg.norm(i0[3:])
    assert abs(i1[1] - i0[1]) < 1e-11 * i0[1]


def test_precession_period_shift_matches_expectation():
    from symtop_gen.verify.sunline import precession_period_shift
    r = precession_period_shift()
    eps = r["eps"]
    assert 0.017 < r["shift_vs_fixed"] < 0.019          # the Sun-line period is ~1.8 % shorter
    assert abs(r["shift_vs_fixed"] - r["expected_1st"]) <= 3 * eps ** 2
    assert abs(r["shift_vs_fixed"] - r["expected_2nd"]) <= 10 * eps ** 3 + abs(r["fixed_vs_eq57"])
    assert abs(r["fixed_vs_eq57"]) < 2e-3


def test_kepler_run_differs_from_circular(fame):
    sc, y0, p, P, w = fame
    T = 86400.0
    rc = st.simulate_sunline(sc, y0, T, p, P)
    rk = st.simulate_sunline(sc, y0, T, p, P, orbit="kepler")     # perihelion: more pressure
    assert rc.success and rk.success
    # signed: the node runs ahead near perihelion (sized in tests/test_references.py,
    # test_sunline_precession_modulation_follows_the_orbit)
    assert rk.y_final[0] - rc.y_final[0] > 0


# ------------------------------------------------------------------ validation
@pytest.mark.parametrize("kw, name", [
    (dict(orbit="elliptic"), "orbit"),
    (dict(orbit="kepler", eccentricity=0.5), "eccentricity"),
    (dict(orbit="kepler", eccentricity=-0.1), "eccentricity"),
    (dict(orbit="circular", eccentricity=0.0167), "eccentricity"),
    (dict(orbit="kepler", mean_anomaly0=float("nan")), "mean_anomaly0"),
    (dict(year=-1.0), "year"),
])
def test_validation(fame, kw, name):
    sc, y0, p, P, w = fame
    with pytest.raises(ValueError, match=name):
        st.simulate_sunline(sc, y0, 100.0, p, P, **kw)


def test_validation_common(fame):
    sc, y0, p, P, w = fame
    with pytest.raises(ValueError, match="t_end"):
        st.simulate_sunline(sc, y0, -1.0, p, P)
    with pytest.raises(ValueError, match="p_hat"):
        st.simulate_sunline(sc, y0, 1.0, [0, 0, -2.0], P)
    with pytest.raises(ValueError, match="theta"):
        st.simulate_sunline(sc, [0, 0, 0, 0, 0, w], 1.0, p, P)
    with pytest.raises(ValueError, match="p_hat"):          # shield not fully lit
        st.simulate_sunline(sc, [0, math.radians(85), 0, 0, 0, w], 1.0, p, P)
    with pytest.raises(ValueError, match="t"):
        st.orbit_state(float("inf"))
