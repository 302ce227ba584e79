"""st.exact_motion: the exact solution of the fully lit model (derive/exact.py), its elliptic
functions, and the exact design figures (symtop_gen/design.py)."""
import math

import mpmath
import numpy as np
import pytest
import scipy.special as ss

import symtop_gen as st
from symtop_gen import design
from symtop_gen.generated.constants import RADIATION_PRESSURE_1AU as P1
from symtop_gen.models import exact as X

W = 2 * math.pi / st.FAME_SPIN_PERIOD
MZ = np.array([0.0, 0.0, -1.0])


def fame_y0(**kw):
    y = dict(phi=0.3, theta=st.FAME_SUN_ANGLE, psi=0.2, dphi=0.0, dtheta=0.0, dpsi=W)
    y.update(kw)
    return np.array([y[k] for k in ("phi", "theta", "psi", "dphi", "dtheta", "dpsi")])


# ---------------------------------------------------------------------------- elliptic functions
def test_jacobi_against_mpmath():
    rng = np.random.default_rng(3)
    worst = 0.0
    for _ in range(300):
        m = float(rng.choice([rng.uniform(0, 1), 10 ** rng.uniform(-12, -1),
                              1 - 10 ** rng.uniform(-9, -1)]))
        u = float(rng.uniform(0, 4 * float(ss.ellipk(m))) if m < 0.999 else rng.uniform(0, 8))
        sn, cn, dn, _ = X.ellpj(u, m)
        with mpmath.workdps(30):
            ref = [float(mpmath.ellipfun(f, u, m=m)) for f in ("sn", "cn", "dn")]
        worst = max(worst, abs(sn - ref[0]), abs(cn - ref[1]), abs(dn - ref[2]))
    assert worst < 5e-14


def test_jacobi_against_scipy_and_amplitude():
    u = np.linspace(0.0, 7.0, 101)
    for m in (0.0, 1e-10, 1e-4, 0.3, 0.8, 0.99):
        ref = ss.ellipj(u, m)
        got = np.array([X.ellpj(float(v), m) for v in u]).T
        assert np.max(np.abs(got - np.array(ref))) < 5e-14


def test_truncated_agm_jacobi_used_by_the_kernel():
    rng = np.random.default_rng(6)
    for _ in range(300):
        m = float(rng.choice([rng.uniform(0, 0.999), 10 ** rng.uniform(-14, -1)]))
        pr = np.zeros(X.N_PR)
        n, ta, mn, r = X.agm_table(m)
        pr[X.I_AGM], pr[X.I_AGM + 1], pr[X.I_AGM + 2] = n, ta, mn
        pr[X.I_AGM + 3:X.I_AGM + 3 + n] = r
        u = float(rng.uniform(0, 4 * X.ellipk(m)))
        got = X.ellpj_pre(u, m, pr)
        with mpmath.workdps(30):
            ref = [float(mpmath.ellipfun(f, u, m=m)) for f in ("sn", "cn", "dn")]
        assert max(abs(g - r_) for g, r_ in zip(got, ref)) < 5e-14


def test_carlson_and_complete_integrals():
    rng = np.random.default_rng(4)
    for _ in range(100):
        x, y, z, p = rng.uniform(0.0, 3.0, 4) + [0, 0.01, 0.01, 0.01]
        assert X.carlson_rf(x, y, z) == pytest.approx(float(mpmath.elliprf(x, y, z)), rel=2e-15)
        assert X.carlson_rj(x, y, z, p) == pytest.approx(float(mpmath.elliprj(x, y, z, p)),
                                                         rel=5e-15)
        m, n, ph = rng.uniform(0, 0.99), rng.uniform(-3, 0.9), rng.uniform(0, math.pi)
        assert X.ellipk(m) == pytest.approx(float(ss.ellipk(m)), rel=2e-15)
        assert X.ellipf(ph, m) == pytest.approx(float(ss.ellipkinc(ph, m)), rel=2e-15, abs=1e-16)
        assert X.ellippi(n, m) == pytest.approx(float(mpmath.ellippi(n, m)), rel=5e-15)


def test_carlson_rj_to_round_off():
    """Carlson's R_J against mpmath (30 digits) at 400 points: measured 5.0e-16 relative at
    worst (limit 5e-15, margin 10x); a coefficient of its series off by 7 % (3/14 -> 3/13)
    moves it by up to 1e-13 there."""
    rng = np.random.default_rng(9)
    worst = 0.0
    for _ in range(400):
        x, y, z, p = rng.uniform(0.0, 3.0, 4) + [0, 0.01, 0.01, 0.01]
        with mpmath.workdps(30):
            ref = float(mpmath.elliprj(x, y, z, p))
        worst = max(worst, abs(X.carlson_rj(x, y, z, p) - ref) / abs(ref))
    assert worst < 5e-15, worst


# ---------------------------------------------------------------------------- the solution
CASES = {
    "fame, axis at rest": (st.FAME, fame_y0(), MZ, P1),
    "theta' != 0": (st.FAME, fame_y0(dphi=2e-6, dtheta=3e-5), MZ, P1),
    "general p_hat": (st.FAME, fame_y0(theta=0.9, dphi=1e-6, dtheta=1e-5),
                      np.array([0.3, 0.2, -math.sqrt(1 - 0.13)]), P1),
    "p_hat = +Z": (st.FAME, fame_y0(theta=math.pi - 0.6, dphi=1e-6, dtheta=1e-5),
                   np.array([0.0, 0.0, 1.0]), P1),
    "diffuse": (st.FAME.replace(diffuse_cone=0.2, diffuse_top=0.3), fame_y0(theta=0.5), MZ, P1),
    "one real root (k1 > 0)": (st.FAME.replace(alpha=math.radians(45)),
                               fame_y0(theta=0.5, dtheta=1e-5), MZ, P1),
    "torque-free": (st.FAME, fame_y0(theta=0.5, dphi=1e-4, dtheta=1e-3), MZ, 0.0),
    "slow top, large nutation": (st.FAME, fame_y0(theta=0.3, dpsi=W / 10), MZ, 5 * P1),
    "partly lit, at rest": (st.FAME, fame_y0(theta=math.radians(82)), MZ, P1),
    "partly lit, theta' != 0": (st.FAME, fame_y0(theta=math.radians(86), dtheta=2e-5), MZ, P1),
    "crossing alpha": (st.FAME, fame_y0(theta=math.radians(79.99)), MZ, P1),
}
BIG_CROSSING = (st.FAME, fame_y0(theta=math.radians(79.9), dtheta=-1e-3), MZ, P1)


@pytest.mark.parametrize("name", list(CASES))
def test_against_compiled_dop853(name):
    sc, y0, p, P = CASES[name]
    ex = st.exact_motion(sc, y0, p, P)
    T = ex.nutation_period
    tt = np.linspace(0.0, min(12 * T, 2 * 86400.0), 7)
    r = st.simulate(sc, y0, tt[-1], p, P, rtol=1e-13, atol=1e-15, t_eval=tt)
    assert r.status == 0
    d = np.abs(ex.state(tt) - r.y)
    scale = max(1.0, float(np.max(np.abs(r.y[2]))) * 1e-3)
    assert np.max(d[:3]) < 1e-10 * scale, (name, d.max(axis=1))
    assert np.max(d[3:]) < 1e-13, (name, d.max(axis=1))
    assert np.max(np.abs(ex.state(0.0)[:, 0] - y0)) < 1e-15


def _samples_between_turning_points(ex, n_periods=(0, 3, 8, 11)):
    """Times where |theta'| is at least 60 % of its largest value over a nutation period (away
    from the turning points, where theta' = 0 and a wrong theta' would not show), in the
    periods n_periods."""
    T = ex.nutation_period
    tau = np.linspace(0.0, T, 401)[:-1]
    dth = ex.state(tau)[4]
    big = tau[np.abs(dth) >= 0.6 * np.max(np.abs(dth))]
    picks = big[[0, len(big) // 3, (2 * len(big)) // 3, -1]]
    return np.sort(np.array([p + k * T for p, k in zip(picks, n_periods)])), np.max(np.abs(dth))


# measured worst (the integrator's error, rtol 1e-13), nutations crossing alpha and the slow top /
# the others: angles 3.2e-10 / 6.3e-13 rad, theta' 9.8e-9 / 2.4e-9 of its amplitude, phi' and
# psi' 4.4e-13 / 4.4e-15 rad/s; limits 3e-9 / 6e-12 rad, 1e-7 / 2.5e-8 amplitudes, 5e-12 /
# 5e-14 rad/s (margins 9-11x)
LIMITS_WIDE = (3e-9, 1e-7, 5e-12)
LIMITS = (6e-12, 2.5e-8, 5e-14)
@pytest.mark.parametrize("name", [n for n in CASES if n != "torque-free"] + ["big crossing"])
def test_state_and_rates_between_turning_points(name):
    """The exact state against the compiled DOP853 (rtol 1e-13) at times where theta' is large
    (>= 60 % of its amplitude, every case including those started at rest, whose samples at
    multiples of the period are all turning points): phi, theta, psi and all three rates.  A
    wrong sign of theta' would be off by >= 1.2 amplitudes, 1e7 times the limit."""
    sc, y0, p, P = BIG_CROSSING if name == "big crossing" else CASES[name]
    ex = st.exact_motion(sc, y0, p, P)
    tt, amp = _samples_between_turning_points(ex)
    r = st.simulate(sc, y0, tt[-1], p, P, rtol=1e-13, atol=1e-15, t_eval=tt)
    assert r.status == 0
    ye = ex.state(tt)
    assert np.all(np.abs(ye[4]) >= 0.6 * amp) and amp > 0
    d = np.abs(ye - r.y)
    lim = LIMITS_WIDE if ex.regime == "crossing" or name.startswith("slow") else LIMITS
    assert np.max(d[:3]) < lim[0], (name, d.max(axis=1))
    assert np.max(d[4]) < lim[1] * amp, (name, d[4].max() / amp)
    assert np.max(d[[3, 5]]) < lim[2], (name, d.max(axis=1))


def test_against_taylor_reference_10_days():
    sc, y0, p, P = CASES["fame, axis at rest"]
    ex = st.exact_motion(sc, y0, p, P)
    T = 10 * 86400.0
    ref = st.simulate_taylor(sc, y0, T, p, P, tol=1e-19)
    d = np.abs(ex.state(T)[:, 0] - ref.y_final)
    assert d[0] < 1e-12 and d[1] < 1e-12 and d[2] < 1e-10, d


@pytest.mark.parametrize("name", ["theta' != 0", "partly lit, theta' != 0", "big crossing"])
def test_periodicity_and_secular_parts(name):
    sc, y0, p, P = BIG_CROSSING if name == "big crossing" else CASES[name]
    ex = st.exact_motion(sc, y0, p, P)
    T = ex.nutation_period
    tau = np.linspace(0.0, T, 5)
    n = 35000                                    # ~ a year of nutation periods
    a, b = ex.state(tau), ex.state(tau + n * T)
    # "the round-off of t itself": t ~ 3e7 s is known to eps t, i.e. eps t |theta'| in theta
    t_round = 4 * np.finfo(float).eps * (n * T) * np.max(np.abs(a[3:5]))
    assert np.max(np.abs(b[1] - a[1])) < 1e-12 + t_round
    assert np.max(np.abs(b[3:] - a[3:])) < 1e-15 + t_round
    dphi = ex.mean_precession_rate * T
    t_round_phi = 4 * np.finfo(float).eps * (n * T) * np.max(np.abs(a[3]))
    assert np.max(np.abs(b[0] - a[0] - n * dphi)) < 1e-12 + 4e-16 * abs(n * dphi) + t_round_phi
    assert np.max(np.abs(b[2] - a[2] - n * ex.mean_spin_rate * T)) < 1e-10
    # the turning points bound theta and are reached
    th = ex.state(np.linspace(0, T, 2001))[1]
    lo, hi = ex.turning_points
    assert th.min() >= lo - 1e-13 and th.max() <= hi + 1e-13
    tol = 1e-9 + 1e-5 * (hi - lo)                # the 2001-point grid misses the extremes by ~ (pi/2000)^2/2
    assert th.min() - lo < tol and hi - th.max() < tol


@pytest.mark.parametrize("name", ["fame, axis at rest", "general p_hat", "diffuse",
                                  "one real root (k1 > 0)", "slow top, large nutation",
                                  "partly lit, theta' != 0", "crossing alpha", "big crossing"])
def test_invariants_conserved(name):
    sc, y0, p, P = BIG_CROSSING if name == "big crossing" else CASES[name]
    ex = st.exact_motion(sc, y0, p, P)
    i0 = np.array(ex.invariants(y0))
    ys = ex.state(np.random.default_rng(5).uniform(0, 365 * 86400.0, 50))
    for y in ys.T:
        i1 = np.array(ex.invariants(y))
        assert np.all(np.abs(i1 - i0) <= 1e-11 * np.abs(i0) + 1e-18), (i0, i1)


def test_closed_form_mean_rates_agree():
    for name in ("fame, axis at rest", "theta' != 0", "diffuse"):
        ex = st.exact_motion(*CASES[name])
        wphi, wpsi = ex.closed_form_rates()
        assert wphi == pytest.approx(ex._pr[X.I_WPHI], rel=1e-10)
        assert wpsi == pytest.approx(ex._pr[X.I_WPSI], rel=1e-13)


def test_mean_rate_against_eq57():
    """The exact mean rate against memo eq. 57 (first order in Omega_phi/Omega_psi).  Its speed
    (set-up < 10 ms, < 2 us per sample) is reported by `make bench` (scripts/bench.py --exact)."""
    sc, y0, p, P = CASES["fame, axis at rest"]
    ex = st.exact_motion(sc, y0, p, P)
    e57 = st.precession_rate(sc, y0[1], W, p, P)
    rel = abs(e57 - ex.mean_precession_rate) / abs(ex.mean_precession_rate)
    assert rel < 10 * abs(ex.mean_precession_rate / W)


def test_drift_reports_energy_and_L_p_under_torque():
    sc, y0, p, P = CASES["fame, axis at rest"]
    r = st.simulate(sc, y0, 86400.0, p, P)
    assert {"axial_rate", "energy", "L_p"} <= set(r.drift)
    assert r.drift["energy"] < 1e-10 and r.drift["L_p"] < 1e-10


# ---------------------------------------------------------------------------- validation
def test_validation_errors():
    sc, y0, p, P = CASES["fame, axis at rest"]
    with pytest.raises(ValueError, match="theta"):
        st.exact_motion(sc, fame_y0(theta=0.0), p, P)
    with pytest.raises(ValueError, match="p_hat"):
        st.exact_motion(sc, y0, [0, 0, 2.0], P)
    with pytest.raises(ValueError, match="P must be"):
        st.exact_motion(sc, y0, p, -1.0)
    with pytest.raises(ValueError, match="sc must be"):
        st.exact_motion("FAME", y0, p, P)
    assert st.exact_motion(sc, fame_y0(theta=math.radians(82)), p, P).regime == "partly lit"
    with pytest.raises(ValueError, match="flat top is unlit"):
        st.exact_motion(sc, fame_y0(theta=math.radians(100)), p, P)
    # the nutation crosses alpha: the piecewise representation
    assert st.exact_motion(*BIG_CROSSING).regime == "crossing"
    with pytest.raises(ValueError, match="theta"):
        st.exact_motion(sc, fame_y0(theta=math.pi), p, P)
    # general p_hat along the symmetry axis: the pole-frame Euler angles are singular
    with pytest.raises(ValueError, match="along p_hat"):
        st.exact_motion(sc, fame_y0(theta=0.7, phi=0.0), [0.0, math.sin(0.7), -math.cos(0.7)],
                        0.0)
    ex = st.exact_motion(sc, y0, p, P)
    with pytest.raises(ValueError, match="t must be"):
        ex.state(np.array([0.0, np.nan]))
    assert ex.stop_time == math.inf and "fully lit" in ex.validity


# ---------------------------------------------------------------------------- design figures
def test_exact_design_figures():
    sc = st.FAME
    th = st.FAME_SUN_ANGLE
    rate = design.exact_precession_rate(sc, th, W, MZ, P1)
    e57 = st.precession_rate(sc, th, W, MZ, P1)
    assert abs(rate - e57) / abs(rate) < 10 * abs(rate / W)
    T, amp = design.exact_nutation(sc, th, W, MZ, P1)
    assert T == pytest.approx(2 * math.pi / ((1 - sc.beta) * W), rel=1e-2)
    assert 0 < amp < 1e-3
    rows = design.eq57_error_table(spin_periods_min=(20.0, 60.0), sun_angles_deg=(25.0, 35.0))
    assert len(rows) == 4 and all(r[4] < 10 * r[5] for r in rows)
    # cone angle for a 10-day period, exact: close to eq. 57's, and reproduces the period
    Tp = 2 * math.pi / rate
    al = st.cone_angle_for(sc, Tp, th, W, MZ, P1, exact=True)
    assert al == pytest.approx(sc.alpha, abs=1e-9)
    al57 = st.cone_angle_for(sc, Tp, th, W, MZ, P1)
    assert abs(al57 - al) < 1e-3


def test_period_sensitivities_against_finite_differences():
    sc = st.FAME
    th = st.FAME_SUN_ANGLE
    sens = design.precession_period_sensitivities(sc, th, W, MZ, P1)
    for name, h in (("h", 1e-4), ("alpha", 1e-6), ("albedo_cone", 1e-5), ("albedo_top", 1e-5),
                    ("I_xy", 1e-3), ("I_z", 1e-3)):
        v = getattr(sc, name)
        Tp = [2 * math.pi / abs(design.exact_precession_rate(sc.replace(**{name: v + s * h}),
                                                            th, W, MZ, P1)) for s in (1, -1)]
        fd = (Tp[0] - Tp[1]) / (2 * h)
        assert sens[name] == pytest.approx(fd, rel=1e-5), name
    assert sens["T"] == pytest.approx(2 * math.pi / abs(design.exact_precession_rate(sc, th, W, MZ, P1)),
                                      rel=1e-15)
    # the tolerances hold the period to 1 %: one at a time |dT/dx| dx = 0.01 T, and the
    # equal shares combined in quadrature sqrt(sum (dT/dx dx)^2) = 0.01 T
    tol = design.period_tolerances(sens)
    assert set(tol) == set(design.SENSITIVITY_PARAMS)
    one = [abs(sens[k]) * tol[k][0] for k in tol if sens[k]]
    assert np.allclose(one, 0.01 * sens["T"], rtol=1e-14)
    rss = math.sqrt(sum((sens[k] * tol[k][1]) ** 2 for k in tol if sens[k]))
    assert rss == pytest.approx(0.01 * sens["T"], rel=1e-14)


# ---------------------------------------------------------------------------- nulling at pi/2
def test_nulling_angle_root_at_the_closed_end():
    sc = st.FAME.replace(h=0.0, alpha=math.pi / 2)
    assert st.nulling_angle(sc) == math.pi / 2
    # an interior root is still found as before
    al = st.nulling_angle(st.FAME)
    assert 0 < al < math.pi / 2
