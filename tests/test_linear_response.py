"""Section 6: the emitted variational equations and the linear-response prediction."""
import math

import numpy as np
import pytest

from symtop_gen.analysis import fluctuations as FL
from symtop_gen.analysis import linear_response as LR
from symtop_gen.generated import linear_response as GL
from symtop_gen.generated import symtop_rhs as GR
from symtop_gen.models.spacecraft import FAME


def test_emitted_jacobian_against_finite_differences():
    """(make check also compares with the SymPy expressions.)"""
    for name, value, limit, ok in LR.numeric_checks(sympy_too=False):
        assert ok, (name, value, limit)


def test_jacobian_z_is_free_of_phi_and_psi():
    k1, k0 = LR.torque_coeffs(FAME.geom)
    p = np.array([FAME.I_xy, FAME.I_z, 0.0, 0.0, -1.0, 4.5e-6, k1, k0])
    y = np.array([0.3, 0.6, -1.2, 7e-6, 1e-6, 5e-3])
    a, b = np.empty(36), np.empty(36)
    GL.jacobian_symtop_z(y, p, a)
    for phi, psi in ((2.0, 0.4), (-1.0, 3.0)):
        y2 = y.copy()
        y2[0], y2[2] = phi, psi
        GL.jacobian_symtop_z(y2, p, b)
        np.testing.assert_array_equal(a, b)
    GL.jacobian_symtop(y, p, b)                 # the general form agrees at p_X = p_Y = 0
    np.testing.assert_allclose(a, b, rtol=1e-13, atol=1e-300)


def test_steady_state_and_modes():
    cfg = FL.FluctuationConfig(days=1.0)
    m = LR.model_for(FAME, cfg)
    out = np.empty(6)
    k1, k0 = LR.torque_coeffs(FAME.geom)
    P = sum(f.P0 * f.k1 for f in m.fields.values())
    GR.rhs_symtop_z(0.0, m.y_s, np.array([FAME.I_xy, FAME.I_z, 0, 0, -1.0, 1.0, P, 0.0]), out)
    assert abs(out[4]) < 1e-22 and abs(out[3]) < 1e-22
    # one oscillatory pair: the torque-free nutation, I_z Omega_z / (I_xy cos theta_L) ~ 1.1 mHz
    assert len(m.modes) == 1
    assert abs(m.modes[0][0] / 1.111e-3 - 1) < 2e-3
    # along-scan output = d psi + cos(theta) d phi (the spin-axis rotation)
    np.testing.assert_allclose(m.C[2, :3], [math.cos(m.y_s[1]), 0, 1], rtol=1e-14)


@pytest.fixture(scope="module")
def small_mc():
    cfg = FL.FluctuationConfig(n_members=8, days=0.5, seed=11)
    dl = (450.0, 900.0, 1800.0)
    rep = FL.run_attitude(FAME, cfg, sources=("wind",), acfg=FL.AttitudeConfig(deltas=dl))
    return cfg, dl, rep


def test_predicted_psd_against_a_small_monte_carlo(small_mc):
    """The stochastic remainder's PSD in the band 2e-4 .. 9e-4 Hz (below the nutation line,
    where the series are resolved, and several cycles within the half-day run): the members'
    Welch estimate (one Hann segment each, ~2 dof per two bins) against the prediction, band
    power within 4 standard errors + 15 %."""
    cfg, dl, rep = small_mc
    v = rep.stats["wind"]
    pr = LR.predict_for(FAME, cfg, "simulated", deltas=dl)
    band = (v.psd_f > 2e-4) & (v.psd_f < 9e-4)
    df = v.psd_f[1] - v.psd_f[0]
    for comp in (0, 1, 2):
        mc = v.psd[band, comp].sum() * df
        want = np.interp(v.psd_f[band], pr.f, pr.psd["wind"][:, comp]).sum() * df
        nb = band.sum() * cfg.n_members / 2        # Hann: about every other bin independent
        assert abs(mc / want - 1) < 4 / math.sqrt(nb) + 0.15, (comp, mc, want)


def test_predicted_residual_against_a_small_monte_carlo(small_mc):
    """The spline residual (nutation-dominated at these knot intervals: each member's residual^2
    is then ~ the prediction x an exponential variate, so the mean of 8 lies within a factor
    [0.2, 3] of the prediction with probability > 99.8 %)."""
    cfg, dl, rep = small_mc
    v = rep.stats["wind"]
    pr = LR.predict_for(FAME, cfg, "simulated", deltas=dl)
    for comp in (0, 2):                    # spin axis (line of nodes), along-scan
        r = (v.resid_stoch[:, :, comp] ** 2).mean(axis=0) / pr.residual_rms["wind"][:, comp] ** 2
        assert np.all((0.2 < r) & (r < 3.0)), (comp, r)
    # the secular part is far larger than the stochastic remainder's spline residual
    assert np.all(v.secular[:, 2] > 100 * v.resid_stoch[:, -1, 2])


def test_along_scan_error_is_the_timing_error_times_the_scan_rate():
    """The generated attitude error's spin-axis rotation against the instrument's transit
    timing (planted stars, analysis.instrument) for a short run: to first order
    dt = -eps_3 / (psi' + phi' cos theta)."""
    from symtop_gen.analysis import instrument as INS
    cfg = FL.FluctuationConfig(days=0.1)
    ac = FL.AttitudeConfig()
    te = np.arange(0.0, 0.1 * 86400 + 1, 20.0)
    ref = FL.member_fields(cfg, None, 0)
    y0 = FL.initial_state(FAME, cfg, ref)
    yr = FL._dense_run(FAME, ref, y0, te, ac)
    y = FL._dense_run(FAME, FL.member_fields(cfg, "wind", 0), y0, te, ac)
    ts, e = INS.timing_errors(te, yr, y, every=3)
    eps = FL.attitude_errors(yr, y)
    j = np.searchsorted(te, ts)
    w = yr[5, j] + yr[3, j] * np.cos(yr[1, j])
    ang = np.abs(eps[:, j]).max()
    for k in range(2):
        assert np.max(np.abs(e[:, k] * w + eps[2, j])) < 5 * ang ** 2 + 1e-10


def test_second_order_along_scan_term_of_the_attitude_error():
    """A node shift d (rotation about the reference Z, the slow wander's form) and the
    nutation mode a, composed: the generated attitude error's along-scan part is
    eps_3(d) + eps_3(a) + (eps(d) x eps(a))_3 / 2 (Baker-Campbell-Hausdorff), to third order;
    the term linear_response.second_order_along_scan adds to the prediction."""
    m = LR.model_for(FAME, FL.FluctuationConfig(days=1.0))
    ys = m.y_s[:3].copy()
    v = m.modes[0][1]

    def eps(y):
        return FL.attitude_errors(ys[:, None].copy(), np.asarray(y, float)[:, None].copy())[:, 0]

    for dphi in (1e-3, -3e-4):
        d = np.array([dphi, 0.0, 0.0])
        for ph in (0.4, 1.7, 2.9, 4.4):
            a = (v * np.exp(1j * ph)).real[:3]
            a *= 1e-5 / np.abs(m.C[:, :3] @ a).max()
            ed, ea, et = eps(ys + d), eps(ys + a), eps(ys + d + a)
            cross = 0.5 * np.cross(ed, ea)[2]
            assert abs(cross) > 1e-10
            assert abs((et - ed - ea)[2] - cross) < 2e-3 * abs(cross), (dphi, ph)


def test_slow_wander_is_the_bridge_of_the_integrated_pressure():
    """Radiation alone: the slow spin-axis wander against the own-mean run is the node-rate
    gain G times int_0^t (dP - <dP>), whose variance is the bridge
    V(t) - (t/T)(V(t) + V(T) - V(T - t)) + (t/T)^2 V(T), V(t) = 2 int_0^t (t - tau) R(tau),
    R the covariance of dP computed here independently (QUADPACK's Fourier integral of the
    spectrum)."""
    from scipy.integrate import quad
    from scipy.linalg import expm
    cfg = FL.FluctuationConfig(days=8.0)
    m = LR.model_for(FAME, cfg)
    T = cfg.days * 86400.0
    from symtop_gen.environment.pressure import RadiationField, SolarWindField
    spec = LR.input_spectra(RadiationField(), SolarWindField(), "physical")
    t, d2 = LR.slow_wander(m, spec, T, ("radiation",), n=300)
    # the node-rate gain: the deflated impulse response of the line-of-nodes-y output, late
    Jd, Pn = m.deflated()
    B = ((np.eye(6) - Pn) @ m.fields["radiation"].b[:, 0]).real
    G = float(m.C[1] @ expm(Jd.real * 86400.0) @ B)
    SP = spec.funcs["radiation"][0]
    taus = np.linspace(0.0, T, 241)
    edges = np.concatenate([[0.0], np.geomspace(1e-7, 0.25, 31)])   # QAWO piece by piece

    def R_of(tau):
        g = lambda f: float(SP(np.array([f]))[0])        # noqa: E731
        return sum(quad(g, a, b, weight="cos", wvar=2 * math.pi * tau, limit=200)[0]
                   for a, b in zip(edges[:-1], edges[1:]))
    R = np.array([R_of(tau) for tau in taus])

    def V(x):
        s = taus[taus <= x + 1e-9]
        w = (x - s) * R[: s.size]
        return 2.0 * np.trapezoid(w, s)

    VT = V(T)
    for k in (49, 149, 224):
        tk = t[k]
        want = G * G * (V(tk) - tk / T * (V(tk) + VT - V(T - tk)) + (tk / T) ** 2 * VT)
        assert abs(d2[k, 1] / want - 1) < 0.03, (tk, d2[k, 1], want)
    assert np.all(d2[:, 0] < 1e-6 * d2[:, 1].max())      # the cone does not wander under dP


def test_second_order_term_grows_with_the_run():
    """The slow wander and the nutation both grow, so the second-order share of the
    along-scan residual beyond half the nutation period grows with the run length."""
    dl = (900.0,)
    share = []
    for days in (2.0, 8.0):
        pr = LR.predict_for(FAME, FL.FluctuationConfig(days=days), "physical", deltas=dl)
        share.append(pr.second_order["radiation"][0] / pr.along_scan_total("radiation")[0])
        assert pr.along_scan_total("radiation")[0] > pr.residual_rms["radiation"][0, 2]
    assert share[1] > 2 * share[0] > 0, share
