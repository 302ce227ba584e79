"""What an attitude model absorbs: least-squares cubic B-splines in time, uniform knots.

Beyond the memo (its section 6).  An astrometric reduction does not see the attitude
perturbation itself but what is left of it after the attitude is *modelled*: Gaia's AGIS fits
each attitude component with a cubic B-spline of knot interval Delta (Lindegren et al. 2012,
A&A 538, A78; Risquez et al. 2013, A&A 551, A19, who study the residual modelling noise against
Delta and use >= 5 observations per knot interval).  This module does the same least-squares
fit to a sampled series and gives the residual.

Fit.  On [t_0, t_1] the knots are uniform with n_int = max(1, round((t_1 - t_0)/Delta))
intervals (effective knot interval (t_1 - t_0)/n_int), clamped at both ends (multiplicity 4), so
the spline space contains every cubic polynomial and a polynomial of degree <= 3 is absorbed
exactly.  The normal equations (banded, bandwidth 3) are solved once per knot set for all rows
together (scipy.linalg.solveh_banded).  Residual RMS figures leave out ``edge`` knot intervals
at each end (default 1), where a clamped least-squares spline is less constrained.

Residual of a stationary process (for the linear-response prediction).  For a dense,
effectively infinite record the least-squares projector onto uniform cubic splines commutes with
shifts by Delta, and the time-averaged fraction of a sinusoid of frequency f that it leaves is

    W(x) = 1 - sinc(x)^8 / sum_k sinc(x + k)^8,      x = f Delta,  sinc(x) = sin(pi x)/(pi x)

(the cubic B-spline's Fourier transform is sinc^4; the denominator is the Gram matrix'
symbol, sum over the aliases x + k).  W ~ x^8 at low frequency (cubics are absorbed) and -> 1
above the knot frequency.  The residual variance of a process with one-sided PSD S(f) is then
integral S(f) W(f Delta) df (:func:`residual_variance`).
"""
import math

import numpy as np
from scipy.interpolate import BSpline
from scipy.linalg import solveh_banded

DEGREE = 3
#: Gaia's figure (Risquez et al. 2013): at least this many samples per knot interval
MIN_SAMPLES_PER_KNOT = 5


def knots(t0, t1, delta):
    """Clamped cubic knot vector on [t0, t1] with uniform interior spacing ~ delta (module
    docstring) and the effective spacing."""
    if not (math.isfinite(t0) and math.isfinite(t1) and t1 > t0):
        raise ValueError(f"need finite t0 < t1, got {t0}, {t1}")
    if not (math.isfinite(delta) and delta > 0):
        raise ValueError(f"delta must be a finite knot interval > 0 s, got {delta!r}")
    n_int = max(1, int(round((t1 - t0) / delta)))
    inner = np.linspace(t0, t1, n_int + 1)
    return np.concatenate([[t0] * DEGREE, inner, [t1] * DEGREE]), (t1 - t0) / n_int


class SplineFit:
    """Least-squares cubic B-spline fit with knot interval ~ delta on the sample times t.

    ``fit(X)`` returns the fitted values for every row of X (m, len(t)); ``residual(X)`` X - fit.
    The design matrix and the banded normal matrix are built once."""

    def __init__(self, t, delta, min_per_knot=MIN_SAMPLES_PER_KNOT):
        t = np.array(t, dtype=np.float64, order="C")      # a writable copy (the B-spline kernel needs it)
        if t.ndim != 1 or t.size < 8 or np.any(np.diff(t) <= 0):
            raise ValueError("t must be a strictly increasing 1-D array of >= 8 times")
        self.t = t
        self.k, self.delta = knots(float(t[0]), float(t[-1]), float(delta))
        per = self.delta / float(np.max(np.diff(t)))
        if per < min_per_knot * (1 - 1e-3):
            raise ValueError(f"delta = {delta} s gives {per:.2f} samples per knot interval; "
                             f"need >= {min_per_knot} (sample more densely or raise delta)")
        self.n_coef = len(self.k) - DEGREE - 1
        X = BSpline.design_matrix(t, self.k, DEGREE).tocsc()
        self._X = X
        G = (X.T @ X).todia()
        ab = np.zeros((DEGREE + 1, self.n_coef))
        for off, row in zip(G.offsets, G.data):
            if 0 <= off <= DEGREE:
                ab[DEGREE - off, off:] = row[off:]
        self._ab = ab

    def coefficients(self, Y):
        Y = np.atleast_2d(np.asarray(Y, dtype=float))
        rhs = (self._X.T @ Y.T)
        return solveh_banded(self._ab, rhs, lower=False)

    def fit(self, Y):
        Y2 = np.atleast_2d(np.asarray(Y, dtype=float))
        c = self.coefficients(Y2)
        out = (self._X @ c).T
        return out.reshape(np.shape(Y))

    def residual(self, Y):
        return np.asarray(Y, dtype=float) - self.fit(Y)

    def interior(self, edge=1):
        """Mask of the samples more than ``edge`` knot intervals from either end."""
        lo, hi = self.t[0] + edge * self.delta, self.t[-1] - edge * self.delta
        m = (self.t >= lo) & (self.t <= hi)
        return m if m.any() else np.ones_like(m)


def residual_rms(t, Y, delta, edge=1):
    """RMS over the interior samples of each row's residual after the fit: shape Y.shape[:-1]."""
    sf = SplineFit(t, delta)
    r = sf.residual(Y)
    m = sf.interior(edge)
    return np.sqrt(np.mean(r[..., m] ** 2, axis=-1))


def sinc8_alias_sum(x, n_alias=24):
    """sum_{k=-n..n} sinc(x + k)^8 (the Gram symbol of the cubic B-spline basis)."""
    x = np.asarray(x, dtype=float)
    k = np.arange(-n_alias, n_alias + 1)
    return np.sum(np.sinc(x[..., None] + k) ** 8, axis=-1)


def gram_symbol(x):
    """sum_k sinc(x + k)^8 in closed form: the cubic B-spline's Gram sequence (the degree-7
    B-spline at the integers, (1, 120, 1191, 2416, 1191, 120, 1)/5040) as a cosine series."""
    c = 2 * math.pi * np.asarray(x, dtype=float)
    return (2416.0 + 2382.0 * np.cos(c) + 240.0 * np.cos(2 * c) + 2.0 * np.cos(3 * c)) / 5040.0


def rejection(f, delta):
    """W(f Delta): time-averaged fraction of a sinusoid's power left by the least-squares cubic
    spline of knot interval delta on a dense, long record (module docstring)."""
    x = np.abs(np.asarray(f, dtype=float)) * float(delta)
    g = gram_symbol(x)
    w = 1.0 - np.sinc(x) ** 8 / g
    small = x < 0.25          # there 1 - ... cancels: sum the aliases k != 0 directly (~ x^8)
    if np.any(small):
        xs = x[small]
        k = np.concatenate([np.arange(-16, 0), np.arange(1, 17)])
        num = (np.sin(math.pi * xs) / math.pi) ** 8 * np.sum(1.0 / (xs[:, None] + k) ** 8, axis=1)
        w = np.array(w, dtype=float)
        w[small] = num / g[small]
    return np.maximum(w, 0.0)


def residual_variance(f, S, delta):
    """integral S(f) W(f delta) df (trapezoid on the given, possibly non-uniform grid f)."""
    f = np.asarray(f, dtype=float)
    return float(np.trapezoid(np.asarray(S) * rejection(f, delta), f))
