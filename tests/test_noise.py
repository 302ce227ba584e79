"""Tests of symtop_gen.environment.noise: spectra, seeded synthesis statistics, PSD fitting, interpolation.

Statistical tolerances are derived, not guessed: for a stationary Gaussian series with
autocovariance C_m, Var(sample mean) = (1/n^2) sum_ij C_{i-j} and Var(mean x^2) =
(2/n^2) sum_ij C_{i-j}^2 (noise.sample_moment_errors, computed from the exact covariance of the
synthesis).  Assertions use 4 of those sigmas (two-sided false-alarm probability 6e-5 per
check; the seeds are fixed, so the outcome is deterministic anyway).
"""
import math

import numpy as np
import pytest
from scipy.integrate import quad

from symtop_gen.environment.noise import (GRID_TOL, PowerLawSpectrum, estimate_psd, fft_length, fit_slope,
                              gaussian_series, interp_uniform, interp_uniform_cubic,
                              interp_uniform_rows, interpolate, sample_moment_errors,
                              synthesis_variance)


def rng(seed):
    return np.random.Generator(np.random.PCG64(seed))


RED = PowerLawSpectrum((1e-3,), (0.0, -2.0), rms=1.5, band=(0.0, 0.5))          # flat, f^-2
KOLM = PowerLawSpectrum((2e-3,), (0.0, -5.0 / 3.0), level=3.0)                 # flat, f^-5/3
THREE = PowerLawSpectrum((1e-3, 2e-2), (0.0, -2.0, -1.0), level=1.0)


# ------------------------------------------------------------------ spectrum
def test_spectrum_continuous_with_requested_slopes():
    for S in (RED, KOLM, THREE):
        for fb in S.breaks:
            lo, hi = S(fb * (1 - 1e-12)), S(fb * (1 + 1e-12))
            assert hi == pytest.approx(lo, rel=1e-9)
        edges = (0.0,) + S.breaks + (1.0,)
        for k, s in enumerate(S.slopes):
            a = max(edges[k], 1e-6)
            b = edges[k + 1]
            f1, f2 = a * 1.01 + 0.0, a + 0.5 * (b - a)
            meas = math.log(S(f2) / S(f1)) / math.log(f2 / f1)
            assert meas == pytest.approx(s, abs=1e-9)
            assert S.slope_at(f2) == s


def test_band_variance_matches_quadrature():
    for S in (RED, KOLM, THREE):
        for lo, hi in ((1e-5, 0.3), (5e-4, 5e-3), (0.0, 1e-3), (3e-2, 0.4)):
            pts = [b for b in S.breaks if lo < b < hi]
            num = quad(S, lo, hi, points=pts or None, limit=400, epsabs=0, epsrel=1e-10)[0]
            assert S.band_variance(lo, hi) == pytest.approx(num, rel=1e-7)


def test_normalisation_by_rms_and_by_level():
    assert RED.band_rms(0.0, 0.5) == pytest.approx(1.5, rel=1e-12)
    assert KOLM(2e-3) == pytest.approx(3.0, rel=1e-12)
    assert KOLM(0.0) == pytest.approx(3.0, rel=1e-12)           # flat first segment
    S = PowerLawSpectrum((), (-1.0,), level=2.0, f_ref=0.1)
    assert S(0.1) == pytest.approx(2.0) and S(0.2) == pytest.approx(1.0)
    assert S.band_variance(0.1, 1.0) == pytest.approx(0.2 * math.log(10.0))
    assert RED.scaled(4.0).band_rms(0.0, 0.5) == pytest.approx(3.0)


def test_spectrum_dict_roundtrip():
    for S in (RED, KOLM, THREE):
        S2 = PowerLawSpectrum.from_dict(S.to_dict())
        assert S2 == S
        f = np.logspace(-6, 0, 50)
        np.testing.assert_allclose(S2(f), S(f), rtol=1e-13)


@pytest.mark.parametrize("kwargs, match", [
    (dict(breaks=(1e-3,), slopes=(0.0,), level=1.0), r"PowerLawSpectrum\.slopes"),
    (dict(breaks=(1e-2, 1e-3), slopes=(0, -1, -2), level=1.0), r"PowerLawSpectrum\.breaks"),
    (dict(breaks=(-1e-3,), slopes=(0, -1), level=1.0), r"PowerLawSpectrum\.breaks"),
    (dict(breaks=(1e-3,), slopes=(0, -1), level=-1.0), r"PowerLawSpectrum\.level"),
    (dict(breaks=(1e-3,), slopes=(0, -1), rms=1.0), r"PowerLawSpectrum\.band"),
    (dict(breaks=(1e-3,), slopes=(0, -1), rms=-1.0, band=(0, 1)), r"PowerLawSpectrum\.rms"),
    (dict(breaks=(1e-3,), slopes=(0, -1)), r"level .* rms"),
])
def test_spectrum_validation_names_parameter(kwargs, match):
    with pytest.raises(ValueError, match=match):
        PowerLawSpectrum(**kwargs)


def test_band_variance_divergence_is_reported():
    with pytest.raises(ValueError, match="diverges at high frequency"):
        THREE.band_variance(0.1, math.inf)
    with pytest.raises(ValueError, match="diverges at f = 0"):
        PowerLawSpectrum((), (-2.0,), level=1.0).band_variance(0.0, 1.0)


# ------------------------------------------------------------------ synthesis
def test_same_seed_identical_different_seed_different():
    a = gaussian_series(RED, 5000, 1.0, rng(7))
    b = gaussian_series(RED, 5000, 1.0, rng(7))
    c = gaussian_series(RED, 5000, 1.0, rng(8))
    assert np.array_equal(a, b)
    assert not np.allclose(a, c)
    assert abs(np.corrcoef(a, c)[0, 1]) < 0.5


def test_fft_length_pads_past_correlation_time():
    n, dt = 1000, 1.0
    N = fft_length(n, dt, RED, pad_factor=2.0, pad_cycles=4.0)
    assert N >= 2 * n and (N - n) * dt >= 4.0 / RED.breaks[0]


@pytest.mark.parametrize("S", [RED, KOLM, THREE], ids=["red", "kolmogorov", "three"])
def test_mean_and_variance_within_derived_sampling_error(S):
    n, dt = 2**17, 1.0
    expected_var = synthesis_variance(S, n, dt)
    s_mean, s_var = sample_moment_errors(S, n, dt)
    n_eff = 2 * expected_var**2 / s_var**2
    assert n_eff > 100                      # the test is meaningful
    for seed in range(4):
        x = gaussian_series(S, n, dt, rng(seed))
        assert abs(x.mean()) < 4 * s_mean
        assert abs(np.mean(x**2) - expected_var) < 4 * s_var
    # and the resolved variance is the band integral of the spectrum (up to the df grid)
    N = fft_length(n, dt, S)
    assert expected_var == pytest.approx(S.band_variance(0.5 / (N * dt), 0.5), rel=0.02)


def test_derived_sampling_errors_match_ensemble_spread():
    """The tolerance formula itself: spread over 400 seeds vs prediction (std of a std from
    400 samples is ~3.5 %; allow 15 %)."""
    n, dt = 2048, 1.0
    s_mean, s_var = sample_moment_errors(RED, n, dt)
    m, m2 = [], []
    for seed in range(400):
        x = gaussian_series(RED, n, dt, rng(1000 + seed))
        m.append(x.mean())
        m2.append(np.mean(x**2))
    assert np.std(m) == pytest.approx(s_mean, rel=0.15)
    assert np.std(m2) == pytest.approx(s_var, rel=0.15)


@pytest.mark.parametrize("pad_factor", [1.0, 2.0, 8.0])
def test_low_frequencies_are_represented(pad_factor):
    """Var(sample mean) of a long span -> G(0)/(2T), whatever the padding (DC half-bin), and
    the ensemble agrees (std of a std from 300 samples ~4 %; allow 15 %)."""
    n, dt = 20_000, 1.0
    T = n * dt
    s_mean, _ = sample_moment_errors(KOLM, n, dt, pad_factor=pad_factor)
    assert s_mean**2 == pytest.approx(KOLM(0.0) / (2 * T), rel=0.05)
    means = [gaussian_series(KOLM, n, dt, rng(5000 + s), pad_factor=pad_factor).mean()
             for s in range(300)]
    assert np.std(means) == pytest.approx(s_mean, rel=0.15)


def test_normalize_gives_unit_process_variance():
    n, dt = 50_000, 10.0
    s_mean, s_var = sample_moment_errors(KOLM, n, dt, normalize=True)
    x = gaussian_series(KOLM, n, dt, rng(3), normalize=True)
    assert abs(np.mean(x**2) - 1.0) < 4 * s_var


@pytest.mark.parametrize("S, band, slope", [
    (RED, (3e-3, 0.15), -2.0),
    (KOLM, (6e-3, 0.15), -5.0 / 3.0),
    (THREE, (3e-3, 7e-3), -2.0),
    (THREE, (6e-2, 0.2), -1.0),
], ids=["red-2", "kolm-5/3", "three-2", "three-1"])
def test_fitted_slope_matches(S, band, slope):
    x = gaussian_series(S, 2**20, 1.0, rng(11))
    f, G = estimate_psd(x, 1.0, nperseg=8192)
    assert fit_slope(f, G, *band) == pytest.approx(slope, abs=0.15)


def test_welch_level_of_white_noise():
    S = PowerLawSpectrum((), (0.0,), level=2e-3, f_ref=1.0)
    x = gaussian_series(S, 2**18, 0.5, rng(5))
    f, G = estimate_psd(x, 0.5, nperseg=1024)
    assert np.mean(G[5:-5]) == pytest.approx(2e-3, rel=0.03)
    assert np.var(x) == pytest.approx(S.band_variance(0, 1.0), rel=0.03)


# ------------------------------------------------------------------ interpolation
def test_interpolation_exact_at_grid_points():
    r = rng(0)
    v = r.standard_normal(101)
    # dyadic grid: (t - t0)/dt is exact, so grid values come back bit for bit
    t0, dt = 8.0, 0.25
    tg = t0 + dt * np.arange(101)
    for f in (interp_uniform, interp_uniform_cubic):
        assert all(f(t, t0, dt, v) == v[i] for i, t in enumerate(tg))
    # general grid: to rounding
    t0, dt = 1234.567, 600.1
    tg = t0 + dt * np.arange(101)
    for kind in ("linear", "cubic"):
        np.testing.assert_allclose(interpolate(tg, t0, dt, v, kind), v, rtol=0, atol=1e-11)


def test_linear_and_cubic_reproduce_polynomials():
    t0, dt = -3.0, 0.5
    tg = t0 + dt * np.arange(40)
    tt = np.linspace(tg[0], tg[-1], 997)
    lin = 2.0 - 0.7 * tg
    np.testing.assert_allclose(interpolate(tt, t0, dt, lin), 2.0 - 0.7 * tt, atol=1e-12)
    quad_ = 1.0 + 0.3 * tg - 0.2 * tg**2
    inner = (tt >= tg[1]) & (tt <= tg[-2])          # end intervals use linear ghost points
    got = interpolate(tt[inner], t0, dt, quad_, "cubic")
    np.testing.assert_allclose(got, 1.0 + 0.3 * tt[inner] - 0.2 * tt[inner]**2, atol=1e-11)


def test_cubic_is_c1_at_nodes():
    v = rng(4).standard_normal(30)
    t0, dt, h = 0.0, 1.0, 1e-6
    for i in range(1, 29):
        left = (interp_uniform_cubic(i - 0.0, t0, dt, v) - interp_uniform_cubic(i - h, t0, dt, v)) / h
        right = (interp_uniform_cubic(i + h, t0, dt, v) - interp_uniform_cubic(i + 0.0, t0, dt, v)) / h
        assert left == pytest.approx(right, abs=1e-4)
        assert right == pytest.approx(0.5 * (v[min(i + 1, 29)] - v[i - 1]), abs=1e-4)


def test_outside_grid_raises_in_wrapper_and_nan_in_kernel():
    v = np.arange(11.0)
    t0, dt = 100.0, 10.0
    with pytest.raises(ValueError, match=r"outside the grid .*\[100.0, 200.0\]"):
        interpolate([150.0, 200.5], t0, dt, v)
    with pytest.raises(ValueError, match="outside the grid"):
        interpolate(99.0, t0, dt, v, "cubic")
    assert math.isnan(interp_uniform(99.9, t0, dt, v))
    assert math.isnan(interp_uniform_cubic(200.1, t0, dt, v))
    assert math.isnan(interp_uniform(math.nan, t0, dt, v))
    out = np.empty(2)
    assert not interp_uniform_rows(201.0, t0, dt, np.stack([v, v], 1), out, False)
    assert np.all(np.isnan(out))
    # within GRID_TOL of the ends is accepted
    assert interp_uniform(200.0 + 0.5 * GRID_TOL * dt, t0, dt, v) == pytest.approx(10.0)
    assert interpolate(100.0, t0, dt, v) == 0.0


def test_rows_and_shapes():
    v = rng(2).standard_normal((20, 3))
    t = np.array([[0.3, 1.7], [5.5, 19.0]])
    got = interpolate(t, 0.0, 1.0, v)
    assert got.shape == (2, 2, 3)
    for c in range(3):
        np.testing.assert_allclose(got[..., c], np.interp(t, np.arange(20.0), v[:, c]), atol=1e-14)
    out = np.empty(3)
    assert interp_uniform_rows(5.5, 0.0, 1.0, v, out, True)
    np.testing.assert_allclose(out, [interp_uniform_cubic(5.5, 0.0, 1.0, v[:, c].copy())
                                     for c in range(3)], atol=1e-14)
    with pytest.raises(ValueError, match="kind"):
        interpolate(0.0, 0.0, 1.0, v, "spline")
