"""Section 6: the cubic-spline attitude model on synthetic signals with known answers."""
import math

import numpy as np
import pytest

from symtop_gen.analysis import attitude_model as AM


def test_cubic_polynomial_is_absorbed_exactly():
    t = np.arange(0.0, 20000.0 + 1, 4.0)
    x = 0.3 - 2e-4 * t + 5e-9 * t ** 2 - 7e-13 * t ** 3
    for d in (20.0, 300.0, 3600.0):
        r = AM.SplineFit(t, d).residual(x)
        assert np.max(np.abs(r)) < 1e-12 * np.max(np.abs(x))


def test_white_noise_leaves_one_minus_coefficients_over_samples():
    """Least squares onto m basis functions leaves E[sum r^2] = sigma^2 (n - m)."""
    rng = np.random.default_rng(3)
    t = np.arange(0.0, 40000.0, 2.0)
    x = rng.standard_normal((4, t.size))
    for d in (10.0, 100.0):
        sf = AM.SplineFit(t, d)
        r = sf.residual(x)
        got = np.mean(r ** 2)
        want = 1.0 - sf.n_coef / t.size
        # sum r^2 / sigma^2 is chi^2 with 4 (n - m) dof: relative s.d. sqrt(2 / (4 (n - m)))
        assert abs(got / want - 1) < 4 * math.sqrt(2.0 / (4 * (t.size - sf.n_coef)))


def test_rejection_matches_the_fit_for_random_phase_sinusoids():
    """W(f Delta) is the time-averaged fraction of a sinusoid's power the fit leaves."""
    rng = np.random.default_rng(5)
    d = 100.0
    t = np.arange(0.0, 400000.0, 5.0)
    sf = AM.SplineFit(t, d)
    m = sf.interior(1)
    for x in (0.3, 0.7, 1.3):          # 2x not an integer (there f and -f alias together)
        f = x / d
        got = []
        for _ in range(6):
            y = math.sqrt(2) * np.cos(2 * math.pi * f * t + rng.uniform(0, 2 * math.pi))
            got.append(np.mean(sf.residual(y)[m] ** 2))
        want = float(AM.rejection(f, d))
        assert abs(np.mean(got) - want) < 0.02 * want + 1e-6, (x, np.mean(got), want)


def test_rejection_limits():
    assert AM.rejection(1e-3 / 100.0, 100.0) < 1e-15      # ~ x^8: cubics absorbed
    assert abs(AM.rejection(3.7 / 100.0, 100.0) - 1) < 1e-3
    # a white spectrum up to f_max = 1/(2 dt) keeps 1 - 1/(2 f_max Delta) of its power: the
    # fraction m/n of the white-noise test in the continuous limit
    f = np.linspace(0.0, 0.25, 200001)
    v = AM.residual_variance(f, np.ones_like(f) / 0.25, 20.0)
    assert abs(v - (1 - 1 / (2 * 0.25 * 20.0))) < 2e-3


def test_validation():
    t = np.arange(0.0, 1000.0, 10.0)
    with pytest.raises(ValueError, match="samples per knot"):
        AM.SplineFit(t, 20.0)
    with pytest.raises(ValueError, match="delta"):
        AM.SplineFit(t, -1.0)
    with pytest.raises(ValueError, match="increasing"):
        AM.SplineFit(t[::-1], 100.0)


def test_gram_symbol_closed_form_equals_the_alias_sum():
    x = np.linspace(0.0, 3.0, 301)
    np.testing.assert_allclose(AM.gram_symbol(x), AM.sinc8_alias_sum(x, 200), rtol=1e-12)
