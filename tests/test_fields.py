"""Tests of symtop_gen.environment.pressure: radiation and solar-wind pressure series against their parameters.

Tolerances.  Means and variances: 4 sigma, with sigma from noise.sample_moment_errors (exact
covariance of the synthesis; see tests/test_noise.py).  Percentiles: the standard error of the
q-quantile of n_eff independent samples of ln x ~ N(mu, s^2) is
s sqrt(q (1-q) / n_eff) / phi(z_q); n_eff = var / Var(mean) from the same covariance (for a
tail indicator the correlation is weaker than for the process, so this is conservative); 4 SE
is used, and it is below a few per cent for the realisations used here.  Spectral slopes:
+-0.15 (the brief's tolerance).
"""
import math

import numpy as np
import pytest
from scipy.stats import norm

from symtop_gen.environment.pressure import (AU, C_LIGHT, DAY, HOUR, M_PROTON, MINUTE, V_ORB, WEEK, CMEEvent,
                               PressureSeries, RadiationField, SolarWindField,
                               default_tsi_spectrum, eval_packed, evaluate_fields, kepler_r_au,
                               lognormal_from_percentiles, pack_series, pressure_at,
                               wind_log_spectrum)
from symtop_gen.environment.noise import estimate_psd, fit_slope, sample_moment_errors, synthesis_variance

YEAR = 365.25 * DAY


@pytest.fixture(scope="module")
def rad20():
    """20 years of radiation at 1 h."""
    return RadiationField().realize(0.0, 20 * YEAR, HOUR, seed=101)


@pytest.fixture(scope="module")
def wind20():
    """20 years of solar wind at 10 min (1.05e6 samples)."""
    return SolarWindField().realize(0.0, 20 * YEAR, 600.0, seed=202)


def angles(p_hat):
    """In-plane (X-Z) aberration angle toward +X and transverse (Y-Z) angle toward +Y, rad."""
    return np.arctan2(p_hat[:, 0], -p_hat[:, 2]), np.arctan2(p_hat[:, 1], -p_hat[:, 2])


# ------------------------------------------------------------------ TSI spectrum
def test_default_tsi_spectrum_meets_its_published_levels():
    S = default_tsi_spectrum()
    assert S.breaks == pytest.approx((1 / WEEK, 1 / (12 * HOUR)))
    assert S.slopes[:2] == (0.0, -2.0)
    assert -2.0 < S.slopes[2] < -1.0                       # flatter "floor" above 12 h
    assert S.band_rms(1 / (28 * DAY), 1 / DAY) == pytest.approx(1e-3, rel=1e-9)
    assert S.band_rms(1 / HOUR, 1 / MINUTE) == pytest.approx(1e-4, rel=1e-9)
    with pytest.raises(ValueError, match=r"default_tsi_spectrum\.rms_short"):
        default_tsi_spectrum(rms_short=1e-2)
    with pytest.raises(ValueError, match=r"default_tsi_spectrum\.f_flat"):
        default_tsi_spectrum(f_flat=1e-7)


# ------------------------------------------------------------------ radiation
def test_radiation_mean_and_variance_match_within_sampling_error(rad20):
    rf = RadiationField()
    n, dt = rad20.n, rad20.dt
    var_rel = synthesis_variance(rf.tsi_spectrum, n, dt)
    s_mean, s_var = sample_moment_errors(rf.tsi_spectrum, n, dt)
    P = rad20.P
    assert abs(P.mean() - rf.P_1au) < 4 * s_mean * rf.P_1au
    assert abs(np.mean((P / rf.P_1au - 1.0) ** 2) - var_rel) < 4 * s_var
    # the tolerance is informative: ~1e3 independent samples, sigma(var)/var ~ 4-5 %
    assert s_var / var_rel < 0.06
    assert np.sqrt(var_rel) == pytest.approx(1.1e-3, rel=0.1)


def test_radiation_f2_band_slope(rad20):
    d = rad20.P / rad20.params["P_1au"] - 1.0
    f, G = estimate_psd(d, rad20.dt, nperseg=int(8 * WEEK / rad20.dt))
    assert fit_slope(f, G, 1.5 / WEEK, 1 / (18 * HOUR)) == pytest.approx(-2.0, abs=0.15)
    # flat below the knee
    assert fit_slope(f, G, 1 / (8 * WEEK) * 1.5, 1 / (2 * WEEK)) == pytest.approx(0.0, abs=0.3)


def test_radiation_minute_band_rms():
    """Resolved at dt = 20 s: RMS over periods 1 min .. 1 h is the requested 1e-4."""
    s = RadiationField().realize(0.0, 10 * DAY, 20.0, seed=5)
    d = s.extras["delta"]
    f, G = estimate_psd(d, s.dt, nperseg=int(4 * HOUR / s.dt))
    m = (f >= 1 / HOUR) & (f <= 1 / MINUTE)
    rms = math.sqrt(np.trapezoid(G[m], f[m]))
    assert rms == pytest.approx(1e-4, rel=0.1)


def test_radiation_direction_and_distance():
    s = RadiationField().realize(0.0, 2 * DAY, 600.0, seed=1)
    b = math.atan(V_ORB / C_LIGHT)
    np.testing.assert_allclose(s.p_hat, np.tile([math.sin(b), 0.0, -math.cos(b)], (s.n, 1)),
                               rtol=0, atol=1e-15)
    np.testing.assert_allclose(np.linalg.norm(s.p_hat, axis=1), 1.0, atol=1e-15)
    assert math.degrees(b) * 3600 == pytest.approx(20.49, abs=0.01)
    s0 = RadiationField(aberration=False).realize(0.0, 2 * DAY, 600.0, seed=1)
    assert np.array_equal(s0.p_hat, np.tile([0.0, 0.0, -1.0], (s0.n, 1)))
    # 1/r^2 with a Keplerian r(t); no fluctuations
    r_of_t = kepler_r_au()
    s = RadiationField(r_au=r_of_t, fluctuations=False, P_1au=4.56e-6).realize(
        0.0, YEAR, DAY, seed=0)
    np.testing.assert_allclose(s.P, 4.56e-6 / r_of_t(s.t) ** 2, rtol=1e-14)
    assert s.P[0] == pytest.approx(4.56e-6 / (1.000001018 * (1 - 0.0167086)) ** 2, rel=1e-12)
    assert s.extras["r_au"].min() == pytest.approx(0.98329, abs=1e-4)
    assert s.extras["r_au"].max() == pytest.approx(1.01671, abs=1e-4)
    with pytest.raises(ValueError, match=r"RadiationField\.r_au"):
        RadiationField(r_au=lambda t: -np.ones_like(t)).realize(0.0, DAY, HOUR, seed=0)


# ------------------------------------------------------------------ solar wind marginals
def test_lognormal_fit_to_percentiles():
    mu, s = lognormal_from_percentiles(320e3, 710e3)
    assert math.exp(mu + s * norm.ppf(0.05)) == pytest.approx(320e3, rel=1e-12)
    assert math.exp(mu + s * norm.ppf(0.95)) == pytest.approx(710e3, rel=1e-12)
    wf = SolarWindField()
    # how well the fitted means match the nominal 470 km/s and 9 cm^-3 (reported, not tuned)
    assert wf.speed_mean == pytest.approx(470e3, rel=0.05)        # 490.8 km/s, +4.4 %
    assert wf.density_mean == pytest.approx(9e6, rel=0.03)        # 9.15 cm^-3, +1.6 %


def _quantile_tol(sigma_ln, q, n_eff):
    return 4 * sigma_ln * math.sqrt(q * (1 - q) / n_eff) / norm.pdf(norm.ppf(q))


def test_wind_percentiles_match_targets(wind20):
    wf = SolarWindField()
    spec = wind_log_spectrum(wf.f_corr, wf.slope)
    s_mean, _ = sample_moment_errors(spec, wind20.n, wind20.dt, normalize=True)
    n_eff = 1.0 / s_mean**2                # unit process variance
    assert n_eff > 1e4
    (_, sv), (_, sn) = wf.speed_lognormal, wf.density_lognormal
    V, N = wind20.extras["V"], wind20.extras["N"]
    for x, sig, (lo, hi) in ((V, sv, (320e3, 710e3)), (N, sn, (3e6, 20e6))):
        p5, p50, p95 = np.percentile(x, [5, 50, 95])
        tol5, tol95 = _quantile_tol(sig, 0.05, n_eff), _quantile_tol(sig, 0.95, n_eff)
        assert max(tol5, tol95) < 0.03
        assert abs(math.log(p5 / lo)) < tol5
        assert abs(math.log(p95 / hi)) < tol95
        assert abs(math.log(p50 / math.sqrt(lo * hi))) < _quantile_tol(sig, 0.5, n_eff)


def test_wind_log_moments_and_means(wind20):
    wf = SolarWindField()
    spec = wind_log_spectrum(wf.f_corr, wf.slope)
    s_mean, s_var = sample_moment_errors(spec, wind20.n, wind20.dt, normalize=True)
    for x, (mu, sig), mean in ((wind20.extras["V"], wf.speed_lognormal, wf.speed_mean),
                               (wind20.extras["N"], wf.density_lognormal, wf.density_mean)):
        g = (np.log(x) - mu) / sig                  # unit-variance Gaussian process
        assert abs(g.mean()) < 4 * s_mean
        assert abs(np.mean(g**2) - 1.0) < 4 * s_var
        # linear-space mean vs the log-normal mean exp(mu + s^2/2); delta method:
        # sd(mean x) ~ mean * sqrt(exp(s^2) - 1) / sqrt(n_eff)  (n_eff of the log process is
        # an upper bound for x; use 6 sigma for that approximation)
        sd = mean * math.sqrt(math.expm1(sig**2)) * s_mean
        assert abs(x.mean() - mean) < 6 * sd
    P = wind20.P
    assert P.mean() == pytest.approx(wf.pressure_mean, rel=0.03)
    assert np.array_equal(P, M_PROTON * wind20.extras["N"] * wind20.extras["V"] ** 2)


def test_wind_minus_five_thirds_slope():
    wf = SolarWindField()
    s = wf.realize(0.0, 2 * YEAR, 600.0, seed=9)
    mu, sig = wf.speed_lognormal
    for g in ((np.log(s.extras["V"]) - mu) / sig, np.log(s.extras["N"]),
              s.extras["theta_x"]):
        f, G = estimate_psd(g, s.dt, nperseg=int(8 * DAY / s.dt))
        assert fit_slope(f, G, 3 * wf.f_corr, 1 / (3 * 2 * s.dt)) == pytest.approx(-5 / 3, abs=0.15)
        f, G = estimate_psd(g, s.dt, nperseg=int(64 * DAY / s.dt))
        assert fit_slope(f, G, 3 / (64 * DAY), wf.f_corr / 3) == pytest.approx(0.0, abs=0.3)


def test_wind_density_speed_correlation():
    s = SolarWindField(rho_ln=-0.5).realize(0.0, 10 * YEAR, 1800.0, seed=3)
    r = np.corrcoef(np.log(s.extras["V"]), np.log(s.extras["N"]))[0, 1]
    # sd of a sample correlation ~ (1 - rho^2)/sqrt(n_eff); n_eff ~ 5 f_corr T ~ 1.8e4
    assert r == pytest.approx(-0.5, abs=4 * 0.75 / math.sqrt(1.8e4))


# ------------------------------------------------------------------ solar wind direction
def test_wind_aberration_exact_without_scatter():
    s = SolarWindField(direction_sigma=0.0).realize(0.0, 30 * DAY, 600.0, seed=4)
    ax, ay = angles(s.p_hat)
    np.testing.assert_allclose(ax, np.arctan(V_ORB / s.extras["V"]), rtol=1e-13, atol=0)
    assert np.all(ay == 0.0)
    assert math.degrees(math.atan(V_ORB / 400e3)) == pytest.approx(4.26, abs=0.01)


def test_wind_aberration_mean_and_scatter(wind20):
    wf = SolarWindField()
    spec = wind_log_spectrum(wf.f_corr, wf.slope)
    s_mean, s_var = sample_moment_errors(spec, wind20.n, wind20.dt, normalize=True)
    sig = wf.direction_sigma
    ax, ay = angles(wind20.p_hat)
    expect = np.arctan(V_ORB / wind20.extras["V"])
    # alpha = theta + eps cos(theta) + O(eps^2): bias of the mean ~ -eps sigma^2/2 ~ 2e-4 rad
    bias = np.mean(expect) * sig**2 / 2
    assert abs(ax.mean() - expect.mean()) < 4 * sig * s_mean + 2 * bias
    assert math.degrees(ax.mean()) == pytest.approx(3.69, abs=0.05)
    # transverse angle toward +Y is exactly theta_y; its rms is the requested 5 deg
    np.testing.assert_allclose(ay, wind20.extras["theta_y"], atol=1e-12)
    assert abs(np.mean((ay / sig) ** 2) - 1.0) < 4 * s_var
    assert abs(np.mean((wind20.extras["theta_x"] / sig) ** 2) - 1.0) < 4 * s_var
    np.testing.assert_allclose(np.linalg.norm(wind20.p_hat, axis=1), 1.0, atol=1e-14)


def test_direction_scatter_does_not_change_speed_and_density():
    a = SolarWindField().realize(0.0, 5 * DAY, 600.0, seed=8)
    b = SolarWindField(direction_sigma=0.0).realize(0.0, 5 * DAY, 600.0, seed=8)
    assert np.array_equal(a.P, b.P)
    assert not np.array_equal(a.p_hat, b.p_hat)


def test_relative_speed_option():
    s = SolarWindField(direction_sigma=0.0, use_relative_speed=True).realize(
        0.0, DAY, 600.0, seed=1)
    V, N = s.extras["V"], s.extras["N"]
    np.testing.assert_allclose(s.P, M_PROTON * N * (V**2 + V_ORB**2), rtol=1e-13)


def test_cme_event_superposed():
    ev = CMEEvent(t_start=3 * DAY, duration=20 * HOUR, peak_speed=1.8e6, density_factor=5.0,
                  rise_fraction=0.1)
    kw = dict(t0=0.0, t_end=6 * DAY, dt=300.0, seed=12)
    quiet = SolarWindField().realize(**kw)
    storm = SolarWindField(events=[ev]).realize(**kw)
    t = storm.t
    out = (t < ev.t_start) | (t > ev.t_start + ev.duration)
    assert np.array_equal(storm.P[out], quiet.P[out])
    k = int(round((ev.t_start + ev.rise_fraction * ev.duration) / kw["dt"]))   # envelope peak
    assert storm.extras["V"][k] == pytest.approx(1.8e6, rel=1e-12)
    assert storm.extras["N"][k] == pytest.approx(5.0 * quiet.extras["N"][k], rel=1e-12)
    assert storm.P[k] > 20 * quiet.P[k]
    ax, _ = angles(storm.p_hat)
    assert abs(ax[k] - math.atan(V_ORB / 1.8e6)) < 4 * SolarWindField().direction_sigma
    w = ev.envelope(t)
    assert w.min() == 0.0 and w.max() == pytest.approx(1.0)
    assert np.max(np.abs(np.diff(w))) < 0.15           # smooth at this sampling
    with pytest.raises(ValueError, match=r"CMEEvent\.peak_speed"):
        CMEEvent(t_start=0.0, peak_speed=5e6)
    with pytest.raises(ValueError, match=r"CMEEvent\.duration"):
        CMEEvent(t_start=0.0, duration=-1.0)


def test_absorbed_and_albedo():
    assert SolarWindField.absorbed is True and SolarWindField().albedo_override == 0.0
    assert RadiationField.absorbed is False and RadiationField().albedo_override is None
    s = SolarWindField().realize(0.0, DAY, HOUR, seed=0)
    assert s.absorbed and s.albedo_override == 0.0


# ------------------------------------------------------------------ seeds, storage, evaluation
@pytest.mark.parametrize("F", [RadiationField, SolarWindField])
def test_seed_determinism(F):
    a = F().realize(0.0, 20 * DAY, 600.0, seed=42)
    b = F().realize(0.0, 20 * DAY, 600.0, seed=42)
    c = F().realize(0.0, 20 * DAY, 600.0, seed=43)
    assert np.array_equal(a.P, b.P) and np.array_equal(a.p_hat, b.p_hat)
    assert not np.array_equal(a.P, c.P)
    assert a.seed == 42 and a.n == int(20 * DAY / 600.0) + 1 and a.t_end == 20 * DAY


@pytest.mark.parametrize("F", [RadiationField, SolarWindField])
def test_save_load_roundtrip(F, tmp_path):
    kw = {"events": [CMEEvent(t_start=DAY)]} if F is SolarWindField else {"r_au": kepler_r_au()}
    s = F(**kw).realize(10.0, 3 * DAY, 450.0, seed=7)
    path = tmp_path / "series.npz"
    s.save(path)
    r = PressureSeries.load(path)
    assert (r.t0, r.dt, r.name, r.seed, r.absorbed, r.albedo_override) == \
        (s.t0, s.dt, s.name, s.seed, s.absorbed, s.albedo_override)
    assert np.array_equal(r.P, s.P) and np.array_equal(r.p_hat, s.p_hat)
    assert r.params == s.params
    assert set(r.extras) == set(s.extras)
    for k in s.extras:
        assert np.array_equal(r.extras[k], s.extras[k])
    tt = np.linspace(s.t0, s.t_end, 77)
    for kind in ("linear", "cubic"):
        np.testing.assert_array_equal(r.evaluate(tt, kind)[0], s.evaluate(tt, kind)[0])


def test_evaluate_and_compiled_paths_agree():
    rad = RadiationField().realize(0.0, 5 * DAY, 600.0, seed=1)
    wind = SolarWindField().realize(-HOUR, 4 * DAY, 300.0, seed=2)
    P, ph = wind.evaluate(wind.t)
    np.testing.assert_allclose(P, wind.P, rtol=1e-12)
    np.testing.assert_allclose(ph, wind.p_hat, atol=1e-12)
    tt = np.linspace(0.0, 4 * DAY, 501)
    samples = evaluate_fields([rad, wind], tt, "cubic")
    assert [x.name for x in samples] == ["radiation", "solar_wind"]
    assert samples[1].absorbed and samples[1].albedo_override == 0.0
    packed = pack_series([rad, wind])
    outP, outph = np.empty(2), np.empty((2, 3))
    one = np.empty(3)
    for kind in ("linear", "cubic"):
        samples = evaluate_fields([rad, wind], tt, kind)
        cubic = kind == "cubic"
        for j, t in enumerate(tt):
            assert eval_packed(t, packed.t0, packed.dt, packed.n, packed.P, packed.p_hat,
                               outP, outph, cubic)
            for i, smp in enumerate(samples):
                assert outP[i] == pytest.approx(smp.P[j], rel=1e-12)
                np.testing.assert_allclose(outph[i], smp.p_hat[j], atol=1e-12)
            p = pressure_at(t, *wind.arrays(), one, cubic)
            assert p == pytest.approx(samples[1].P[j], rel=1e-12)
            assert np.linalg.norm(one) == pytest.approx(1.0, abs=1e-14)
    # directions differ between fields; they are kept per field, never summed
    assert np.max(np.abs(samples[0].p_hat - samples[1].p_hat)) > 0.01
    # outside any grid
    with pytest.raises(ValueError, match="outside the grid"):
        wind.evaluate([4 * DAY + 1000.0])
    assert not eval_packed(5 * DAY, packed.t0, packed.dt, packed.n, packed.P, packed.p_hat,
                           outP, outph, False)
    assert math.isnan(outP[1]) and not math.isnan(outP[0])
    assert math.isnan(pressure_at(-2 * HOUR, *wind.arrays(), one, False))


# ------------------------------------------------------------------ validation
@pytest.mark.parametrize("F, kwargs, match", [
    (RadiationField, dict(P_1au=-1.0), r"RadiationField\.P_1au must be in \(0, 0.0001\]"),
    (RadiationField, dict(P_1au=1.0), r"RadiationField\.P_1au"),
    (RadiationField, dict(v_orb=-5.0), r"RadiationField\.v_orb"),
    (RadiationField, dict(r_au=1.0), r"RadiationField\.r_au"),
    (RadiationField, dict(tsi_spectrum="flat"), r"RadiationField\.tsi_spectrum"),
    (SolarWindField, dict(speed_p05=800e3), r"SolarWindField\.speed_p05 must be in \(0, 710000\)"),
    (SolarWindField, dict(speed_p95=1e7), r"SolarWindField\.speed_p95"),
    (SolarWindField, dict(density_p05=0.0), r"SolarWindField\.density_p05"),
    (SolarWindField, dict(rho_ln=1.0), r"SolarWindField\.rho_ln"),
    (SolarWindField, dict(f_corr=0.0), r"SolarWindField\.f_corr"),
    (SolarWindField, dict(slope=-6.0), r"SolarWindField\.slope must be in \[-4, -0.5\]"),
    (SolarWindField, dict(direction_sigma=2.0), r"SolarWindField\.direction_sigma"),
    (SolarWindField, dict(mean_ion_mass=1e-30), r"SolarWindField\.mean_ion_mass"),
    (SolarWindField, dict(events=[1.0]), r"SolarWindField\.events"),
])
def test_parameter_validation_names_parameter(F, kwargs, match):
    with pytest.raises(ValueError, match=match):
        F(**kwargs)


@pytest.mark.parametrize("args, match", [
    ((0.0, 1e5, 0.0, 1), r"\.dt must be in"),
    ((0.0, -1.0, 60.0, 1), r"\.t_end must be in"),
    ((0.0, 1e5, 60.0, -3), r"\.seed must be an int"),
    ((0.0, 1e5, 60.0, 1.5), r"\.seed must be an int"),
])
def test_realize_validation(args, match):
    for F in (RadiationField, SolarWindField):
        with pytest.raises(ValueError, match=F.__name__ + match):
            F().realize(*args)
