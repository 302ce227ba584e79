"""Seeded stationary Gaussian noise with a prescribed power spectral density.

Everything here is generic (no solar physics); :mod:`symtop_gen.environment.pressure` builds the pressure
fields on top of it.  SI units: time in s, frequency in Hz, a PSD of a quantity ``x`` in
``[x]^2 / Hz``.

Conventions
-----------
*One-sided PSD.*  ``G(f)`` is defined for ``f >= 0`` with

    var x = integral_0^inf G(f) df ,

which is what :func:`scipy.signal.welch` returns for real input (``return_onesided=True``,
``scaling='density'``).

*Spectral synthesis.*  A series of ``n`` samples at spacing ``dt`` is the first ``n`` samples
of a periodic series of length ``N >= n`` (the FFT length, see :func:`fft_length`):

    x_j = A_0 + sum_{k=1}^{N/2} [ A_k cos(2 pi k j / N) + B_k sin(2 pi k j / N) ],
    A_k, B_k ~ N(0, v_k)  independent,   v_k = G(f_k) df,   f_k = k df,   df = 1 / (N dt),
    A_0 ~ N(0, v_0),   v_0 = integral_0^{df/2} G df  (= G(0) df / 2 for a flat lowest segment).

It is realised with one ``irfft`` of ``X_k = (N/2) sqrt(v_k) (a_k - i b_k)`` (the Nyquist bin,
which has no sine partner, gets ``X = N sqrt(v) a``; the DC bin ``X_0 = N sqrt(v_0) a_0``),
``a, b ~ N(0, 1)`` drawn from the caller's ``numpy.random.Generator`` in a fixed order, so a seed
fixes the series bit for bit.  The process is exactly stationary and Gaussian with
autocovariance

    C(tau_m) = v_0 + sum_{k>=1} v_k cos(2 pi k m / N)       (periodic with period N dt),

so its variance is ``sum_k v_k`` (:func:`synthesis_variance`) -- the midpoint-rule integral of
``G`` over ``[0, f_Nyq]``, i.e. the band the grid resolves: power above the Nyquist frequency
``1/(2 dt)`` is *not* aliased in.  The DC half-bin matters: without it the series would average
to exactly zero over the period ``N dt``, which makes the variance of an ``n``-sample mean too
small by the factor ``1 - n/N`` (a factor 2 for ``N = 2n``); with it,
``Var(mean) -> G(0)/(2 T)`` as for the continuous-spectrum process.  (It is 0 when
``G(0) = inf``, i.e. for a lowest slope <= -1; then power below ``df/2`` is missing.)  Because
the periodic covariance is ``C(tau) + C(N dt - tau) + ...``, using ``N`` comfortably larger
than ``n`` (``N dt - n dt`` several correlation times) removes the wrap-around correlation
between the start and end of the span; :func:`fft_length` does this.

*Interpolation.*  :func:`interp_uniform` (linear) and :func:`interp_uniform_cubic`
(Catmull-Rom, C1) are numba-jitted so a series can be evaluated inside a compiled ODE
right-hand side.  The compiled kernels return NaN outside the grid; the Python wrapper
:func:`interpolate` raises ``ValueError`` instead.
"""
from __future__ import annotations

import math
from typing import Sequence

import numpy as np
from numba import njit

__all__ = [
    "PowerLawSpectrum",
    "fft_length",
    "synthesis_bin_variances",
    "synthesis_variance",
    "gaussian_series",
    "sample_moment_errors",
    "estimate_psd",
    "fit_slope",
    "interp_uniform",
    "interp_uniform_cubic",
    "interp_uniform_rows",
    "interpolate",
    "GRID_TOL",
]


# ---------------------------------------------------------------------------------------------
# piecewise power-law spectrum
# ---------------------------------------------------------------------------------------------
class PowerLawSpectrum:
    r"""Continuous piecewise power-law one-sided PSD.

    With breakpoints ``f_1 < ... < f_{K-1}`` and slopes ``s_0, ..., s_{K-1}``

        G(f) = c_k f^{s_k}     for  f_k <= f < f_{k+1}   (f_0 = 0, f_K = inf),

    with the ``c_k`` fixed by continuity at every breakpoint,
    ``c_k = c_{k-1} f_k^{s_{k-1} - s_k}``, and one overall factor set by exactly one of

    * ``level``: the PSD value at ``f_ref`` (default: the first breakpoint, or 1 Hz when there
      is none), ``G(f_ref) = level``; or
    * ``rms`` and ``band=(f_lo, f_hi)``: ``integral_{f_lo}^{f_hi} G df = rms**2``.

    Parameters
    ----------
    breaks : sequence of float
        Breakpoint frequencies in Hz, strictly increasing, all > 0 (may be empty).
    slopes : sequence of float
        ``len(breaks) + 1`` log-log slopes, from lowest to highest frequency.
    level, f_ref, rms, band :
        Normalisation, see above.

    Notes
    -----
    The band integral is analytic (:meth:`band_variance`):
    ``integral_a^b c f^s df = c (b^{s+1} - a^{s+1}) / (s + 1)``, or ``c ln(b / a)`` for
    ``s = -1``.  At ``f = 0`` the PSD is ``c_0`` for ``s_0 = 0``, 0 for ``s_0 > 0`` and ``inf``
    for ``s_0 < 0`` (the synthesis never evaluates ``f = 0``).
    """

    def __init__(self, breaks: Sequence[float] = (), slopes: Sequence[float] = (0.0,), *,
                 level: float | None = None, f_ref: float | None = None,
                 rms: float | None = None, band: tuple[float, float] | None = None):
        breaks = tuple(float(b) for b in breaks)
        slopes = tuple(float(s) for s in slopes)
        if len(slopes) != len(breaks) + 1:
            raise ValueError(f"PowerLawSpectrum.slopes must have len(breaks) + 1 = "
                             f"{len(breaks) + 1} entries, got {len(slopes)}")
        if any(not math.isfinite(s) or abs(s) > 20 for s in slopes):
            raise ValueError(f"PowerLawSpectrum.slopes must be finite and in [-20, 20], "
                             f"got {slopes}")
        if any(not (math.isfinite(b) and b > 0) for b in breaks):
            raise ValueError(f"PowerLawSpectrum.breaks must be finite and > 0 Hz, got {breaks}")
        if any(b2 <= b1 for b1, b2 in zip(breaks, breaks[1:])):
            raise ValueError(f"PowerLawSpectrum.breaks must be strictly increasing, got {breaks}")
        self.breaks = breaks
        self.slopes = slopes
        # unnormalised log coefficients: log g = s_k log f + b_k, continuous at the breaks
        logc = [0.0]
        for k, fk in enumerate(breaks, start=1):
            logc.append(logc[-1] + (slopes[k - 1] - slopes[k]) * math.log(fk))
        self._logc_shape = tuple(logc)
        if (level is None) == (rms is None):
            raise ValueError("PowerLawSpectrum: give exactly one of level (PSD value at f_ref) "
                             "or rms (with band)")
        if level is not None:
            if band is not None:
                raise ValueError("PowerLawSpectrum.band is only used with rms, not with level")
            if not (math.isfinite(level) and level > 0):
                raise ValueError(f"PowerLawSpectrum.level must be finite and > 0, got {level}")
            if f_ref is None:
                f_ref = breaks[0] if breaks else 1.0
            if not (math.isfinite(f_ref) and f_ref > 0):
                raise ValueError(f"PowerLawSpectrum.f_ref must be finite and > 0 Hz, got {f_ref}")
            self._logscale = 0.0
            self._logscale = math.log(level) - math.log(float(self(f_ref)))
        else:
            if band is None:
                raise ValueError("PowerLawSpectrum.band=(f_lo, f_hi) is required with rms")
            if f_ref is not None:
                raise ValueError("PowerLawSpectrum.f_ref is only used with level, not with rms")
            if not (math.isfinite(rms) and rms > 0):
                raise ValueError(f"PowerLawSpectrum.rms must be finite and > 0, got {rms}")
            self._logscale = 0.0
            v = self.band_variance(*band)
            self._logscale = 2.0 * math.log(rms) - math.log(v)

    # -- evaluation --------------------------------------------------------------------------
    @property
    def log_coeffs(self) -> np.ndarray:
        """``log c_k`` of every segment (natural log, SI)."""
        return np.asarray(self._logc_shape) + self._logscale

    def __call__(self, f) -> np.ndarray:
        """``G(f)`` in ``[x]^2/Hz``; ``f`` in Hz (scalar or array, ``f >= 0``)."""
        f0 = np.asarray(f, dtype=float)
        f = np.atleast_1d(f0)
        if np.any(f < 0) or np.any(np.isnan(f)):
            raise ValueError("PowerLawSpectrum: frequency f must be >= 0 Hz")
        seg = np.searchsorted(np.asarray(self.breaks), f, side="right") if self.breaks \
            else np.zeros(f.shape, dtype=int)
        s = np.asarray(self.slopes)[seg]
        logc = self.log_coeffs[seg]
        zero = f == 0
        with np.errstate(divide="ignore", invalid="ignore"):
            out = np.exp(logc + s * np.log(np.where(zero, 1.0, f)))
        if np.any(zero):
            s0 = self.slopes[0]
            out[zero] = math.exp(self.log_coeffs[0]) if s0 == 0 else (0.0 if s0 > 0 else np.inf)
        return out.reshape(f0.shape)

    def slope_at(self, f: float) -> float:
        """Log-log slope of the segment containing ``f``."""
        return self.slopes[int(np.searchsorted(np.asarray(self.breaks), f, side="right"))]

    def band_variance(self, f_lo: float, f_hi: float) -> float:
        """``integral_{f_lo}^{f_hi} G(f) df`` (analytic, see class notes)."""
        if not (0 <= f_lo < f_hi):
            raise ValueError(f"PowerLawSpectrum.band must satisfy 0 <= f_lo < f_hi, "
                             f"got ({f_lo}, {f_hi})")
        edges = (0.0,) + self.breaks + (math.inf,)
        logc = self.log_coeffs
        total = 0.0
        for k, s in enumerate(self.slopes):
            a, b = max(edges[k], f_lo), min(edges[k + 1], f_hi)
            if a >= b:
                continue
            c = math.exp(logc[k])
            if math.isinf(b) and s >= -1:
                raise ValueError(f"PowerLawSpectrum: variance diverges at high frequency "
                                 f"(last slope {s} >= -1); give a finite f_hi")
            if a == 0 and s <= -1:
                raise ValueError(f"PowerLawSpectrum: variance diverges at f = 0 "
                                 f"(first slope {s} <= -1); give f_lo > 0")
            if s == -1:
                total += c * math.log(b / a)
            else:
                hi = 0.0 if math.isinf(b) else b ** (s + 1)
                lo = 0.0 if a == 0 else a ** (s + 1)
                total += c * (hi - lo) / (s + 1)
        return total

    def band_rms(self, f_lo: float, f_hi: float) -> float:
        """``sqrt(band_variance(f_lo, f_hi))``."""
        return math.sqrt(self.band_variance(f_lo, f_hi))

    def scaled(self, factor: float) -> "PowerLawSpectrum":
        """The same shape with ``G`` multiplied by ``factor`` (> 0)."""
        if not (math.isfinite(factor) and factor > 0):
            raise ValueError(f"PowerLawSpectrum.scaled: factor must be finite and > 0, "
                             f"got {factor}")
        out = object.__new__(PowerLawSpectrum)
        out.breaks, out.slopes, out._logc_shape = self.breaks, self.slopes, self._logc_shape
        out._logscale = self._logscale + math.log(factor)
        return out

    @property
    def lowest_break(self) -> float | None:
        return self.breaks[0] if self.breaks else None

    # -- (de)serialisation -------------------------------------------------------------------
    def to_dict(self) -> dict:
        """JSON-able description; ``PowerLawSpectrum.from_dict`` inverts it exactly."""
        f_ref = self.breaks[0] if self.breaks else 1.0
        return {"type": "PowerLawSpectrum", "breaks": list(self.breaks),
                "slopes": list(self.slopes), "f_ref": f_ref, "level": float(self(f_ref))}

    @classmethod
    def from_dict(cls, d: dict) -> "PowerLawSpectrum":
        return cls(d["breaks"], d["slopes"], level=d["level"], f_ref=d["f_ref"])

    def __repr__(self) -> str:
        d = self.to_dict()
        return (f"PowerLawSpectrum(breaks={d['breaks']}, slopes={d['slopes']}, "
                f"level={d['level']:.6g}, f_ref={d['f_ref']:.6g})")

    def __eq__(self, other) -> bool:
        return (isinstance(other, PowerLawSpectrum) and self.breaks == other.breaks
                and self.slopes == other.slopes
                and np.allclose(self.log_coeffs, other.log_coeffs, rtol=0, atol=1e-12))


# ---------------------------------------------------------------------------------------------
# spectral synthesis
# ---------------------------------------------------------------------------------------------
def fft_length(n: int, dt: float, spectrum: PowerLawSpectrum | None = None, *,
               pad_factor: float = 2.0, pad_cycles: float = 4.0) -> int:
    """FFT length ``N`` for an ``n``-sample series (see module notes on wrap-around).

    ``N >= pad_factor * n`` and, when the spectrum has a lowest breakpoint ``f_1`` (below which
    it is typically flat, i.e. correlation time ~ ``1/(2 pi f_1)``),
    ``(N - n) dt >= pad_cycles / f_1``; rounded up to a fast FFT length.  For a
    flat-then-falling spectrum the covariance decays ~ ``exp(-2 pi f_1 tau)``, so the wrapped
    correlation is ``<~ exp(-2 pi pad_cycles) ~ 1e-11``.
    """
    if n < 1:
        raise ValueError(f"n must be >= 1, got {n}")
    if not (dt > 0 and math.isfinite(dt)):
        raise ValueError(f"dt must be finite and > 0 s, got {dt}")
    if not pad_factor >= 1:
        raise ValueError(f"pad_factor must be >= 1, got {pad_factor}")
    N = int(math.ceil(pad_factor * n))
    if spectrum is not None and spectrum.lowest_break is not None:
        N = max(N, n + int(math.ceil(pad_cycles / (spectrum.lowest_break * dt))))
    N = max(N, 2)
    import scipy.fft      # scipy.fft and scipy.signal are imported where used (import time)
    return int(scipy.fft.next_fast_len(N, real=True))


def synthesis_bin_variances(spectrum: PowerLawSpectrum, N: int, dt: float):
    """Frequencies ``f_k = k/(N dt)`` and variances ``v_k``, ``k = 0..N//2`` (module notes):
    ``v_k = G(f_k) df`` for ``k >= 1``; ``v_0 = integral_0^{df/2} G df`` (0 if divergent)."""
    df = 1.0 / (N * dt)
    f = df * np.arange(0, N // 2 + 1)
    v = np.empty(f.shape)
    v[1:] = spectrum(f[1:]) * df
    try:
        v[0] = spectrum.band_variance(0.0, 0.5 * df)
    except ValueError:                  # G(0) = inf with a non-integrable lowest slope
        v[0] = 0.0
    return f, v


def synthesis_variance(spectrum: PowerLawSpectrum, n: int, dt: float, **pad) -> float:
    """Exact variance ``sum_k v_k`` of :func:`gaussian_series` (same ``pad`` keywords)."""
    N = fft_length(n, dt, spectrum, **pad)
    return float(synthesis_bin_variances(spectrum, N, dt)[1].sum())


def gaussian_series(spectrum: PowerLawSpectrum, n: int, dt: float, rng: np.random.Generator,
                    *, normalize: bool = False, pad_factor: float = 2.0,
                    pad_cycles: float = 4.0) -> np.ndarray:
    """Zero-mean stationary Gaussian series with one-sided PSD ``spectrum`` (module notes).

    Parameters
    ----------
    spectrum : PowerLawSpectrum
    n : int
        Number of samples.
    dt : float
        Sample spacing, s.
    rng : numpy.random.Generator
        E.g. ``np.random.Generator(np.random.PCG64(seed))``.  Exactly ``2 * (N//2 + 1)``
        standard normals are drawn, so successive calls on one generator are reproducible.
    normalize : bool
        If True, the spectrum is rescaled so that the *process* variance (not the sample
        variance) is exactly 1: ``x -> x / sqrt(sum_k v_k)``.
    pad_factor, pad_cycles :
        Passed to :func:`fft_length`.
    """
    N = fft_length(n, dt, spectrum, pad_factor=pad_factor, pad_cycles=pad_cycles)
    _, v = synthesis_bin_variances(spectrum, N, dt)
    if normalize:
        v = v / v.sum()
    M = N // 2
    z = rng.standard_normal((2, M + 1))
    X = 0.5 * N * np.sqrt(v) * (z[0] - 1j * z[1])
    X[0] = N * math.sqrt(v[0]) * z[0, 0]      # DC: real, variance v_0
    if N % 2 == 0:                            # Nyquist bin: real, carries the full v_M
        X[M] = N * math.sqrt(v[M]) * z[0, M]
    import scipy.fft
    x = scipy.fft.irfft(X, N)
    return np.ascontiguousarray(x[:n])


def sample_moment_errors(spectrum: PowerLawSpectrum, n: int, dt: float, *,
                         normalize: bool = False, **pad) -> tuple[float, float]:
    r"""Standard deviations of the sample mean and sample variance of an ``n``-sample series.

    For a zero-mean stationary Gaussian series with autocovariance ``C_m`` (the exact one of the
    synthesis, ``C_m = v_0 + sum_{k>=1} v_k cos(2 pi k m / N)``):

        Var(mean)     = (1/n^2) sum_{i,j} C_{i-j}     = (1/n^2) [n C_0 + 2 sum_{m>=1} (n-m) C_m]
        Var(mean x^2) = (2/n^2) sum_{i,j} C_{i-j}^2   (Isserlis),

    and the sample variance ``mean (x - mean x)^2 = mean x^2 - (mean x)^2`` has, to leading
    order, the standard deviation of ``mean x^2``.  Equivalently ``n_eff = 2 C_0^2 /
    Var(mean x^2)`` independent samples.  Tests use a few of these sigmas as the tolerance.
    """
    N = fft_length(n, dt, spectrum, **pad)
    _, v = synthesis_bin_variances(spectrum, N, dt)
    if normalize:
        v = v / v.sum()
    V = v.copy()
    V[0] *= 2.0                         # irfft weights bins 0 (and N/2) once, others twice
    if N % 2 == 0:
        V[-1] *= 2.0
    import scipy.fft
    C = scipy.fft.irfft(V, N) * (N / 2.0)    # C_m = v_0 + sum_{k>=1} v_k cos(2 pi k m / N)
    C = C[:n]
    w = 2.0 * (n - np.arange(n, dtype=float))
    w[0] = n
    var_mean = float(np.dot(w, C)) / n**2
    var_x2 = 2.0 * float(np.dot(w, C**2)) / n**2
    return math.sqrt(max(var_mean, 0.0)), math.sqrt(var_x2)


# ---------------------------------------------------------------------------------------------
# estimation (for tests and diagnostics)
# ---------------------------------------------------------------------------------------------
def estimate_psd(x, dt: float, nperseg: int | None = None, *, detrend: str = "linear"):
    """Welch estimate of the one-sided PSD: ``(f, G)``, Hann window, 50 % overlap."""
    x = np.asarray(x, dtype=float)
    if nperseg is None:
        nperseg = min(len(x), max(256, len(x) // 16))
    import scipy.signal
    return scipy.signal.welch(x, fs=1.0 / dt, window="hann", nperseg=nperseg,
                              detrend=detrend, scaling="density", return_onesided=True)


def fit_slope(f, psd, f_lo: float, f_hi: float, nbins: int = 20) -> float:
    """Least-squares log-log slope of ``psd`` over ``f_lo <= f <= f_hi``.

    The estimate is first averaged in ``nbins`` logarithmically spaced bins (so each decade
    weighs the same, not each FFT bin), then ``log G = s log f + c`` is fitted.
    """
    f = np.asarray(f)
    psd = np.asarray(psd)
    m = (f >= f_lo) & (f <= f_hi) & (psd > 0)
    if m.sum() < 3:
        raise ValueError(f"fit_slope: fewer than 3 PSD points in [{f_lo}, {f_hi}] Hz")
    lf, lp = np.log(f[m]), np.log(psd[m])
    edges = np.linspace(lf.min(), lf.max() + 1e-12, nbins + 1)
    idx = np.digitize(lf, edges) - 1
    bx, by = [], []
    for b in range(nbins):
        sel = idx == b
        if sel.any():
            bx.append(lf[sel].mean())
            by.append(np.log(np.exp(lp[sel]).mean()))
    if len(bx) < 2:
        raise ValueError("fit_slope: not enough populated bins")
    return float(np.polyfit(bx, by, 1)[0])


# ---------------------------------------------------------------------------------------------
# compiled interpolation on a uniform grid
# ---------------------------------------------------------------------------------------------
GRID_TOL = 1e-9
"""Tolerance, in units of ``dt``, by which ``t`` may lie beyond either end of the grid and
still be accepted (it is then treated as lying on the end point)."""


@njit(cache=True, nogil=True)
def _locate(t, t0, dt, n):
    """Interval index ``i`` in ``[0, n-2]`` and fraction ``s`` for ``t``; ``i = -1`` outside."""
    u = (t - t0) / dt
    if not (u >= -GRID_TOL and u <= (n - 1) + GRID_TOL):   # also catches NaN
        return -1, 0.0
    if n == 1:
        return 0, 0.0
    i = int(math.floor(u))
    if i < 0:
        i = 0
    elif i > n - 2:
        i = n - 2
    return i, u - i


@njit(cache=True, nogil=True)
def interp_uniform(t, t0, dt, values):
    """Linear interpolation of ``values[k]`` given at ``t0 + k dt`` (numba, nopython).

    ``x(t) = (1 - s) v_i + s v_{i+1}``, ``i = floor((t - t0)/dt)``, ``s = (t - t0)/dt - i``.
    Exact at grid points (up to the rounding of ``(t - t0)/dt``).  Returns NaN when ``t`` is
    outside ``[t0, t0 + (n-1) dt]`` (beyond :data:`GRID_TOL`).
    """
    n = values.shape[0]
    i, s = _locate(t, t0, dt, n)
    if i < 0:
        return np.nan
    if n == 1:
        return values[0]
    return values[i] + s * (values[i + 1] - values[i])


@njit(cache=True, nogil=True)
def _catmull_rom(values, i, s, n):
    p1 = values[i]
    p2 = values[i + 1]
    p0 = values[i - 1] if i > 0 else 2.0 * p1 - p2          # linear ghost points at the ends
    p3 = values[i + 2] if i + 2 < n else 2.0 * p2 - p1
    m1 = 0.5 * (p2 - p0)
    m2 = 0.5 * (p3 - p1)
    s2 = s * s
    s3 = s2 * s
    return ((2.0 * s3 - 3.0 * s2 + 1.0) * p1 + (s3 - 2.0 * s2 + s) * m1
            + (-2.0 * s3 + 3.0 * s2) * p2 + (s3 - s2) * m2)


@njit(cache=True, nogil=True)
def cell_polynomial(values, i, dt, n, cubic, out):
    """The interpolant on the grid cell ``[t_i, t_{i+1}]`` as a polynomial in
    ``tau = t - t_i``: ``out[j]`` is the coefficient of ``tau^j``, j = 0..3 (numba, nopython).

    The same polynomials :func:`interp_uniform` and :func:`interp_uniform_cubic` evaluate,
    expanded in powers of ``s = tau / dt``: linear ``v_i + (v_{i+1} - v_i) s``; Catmull-Rom
    (``_catmull_rom``'s Hermite form, the same tangents and end ghost points)
    ``v_i + m_i s + (3 (v_{i+1} - v_i) - 2 m_i - m_{i+1}) s^2 + (2 (v_i - v_{i+1}) + m_i + m_{i+1}) s^3``.
    A one-point grid is the constant ``v_0``.  Requires 0 <= i <= n - 2 (n >= 2)."""
    out[0] = values[i] if n >= 1 else np.nan
    out[1] = 0.0
    out[2] = 0.0
    out[3] = 0.0
    if n < 2:
        return
    p1 = values[i]
    p2 = values[i + 1]
    if not cubic:
        out[1] = (p2 - p1) / dt
        return
    p0 = values[i - 1] if i > 0 else 2.0 * p1 - p2
    p3 = values[i + 2] if i + 2 < n else 2.0 * p2 - p1
    m1 = 0.5 * (p2 - p0)
    m2 = 0.5 * (p3 - p1)
    out[1] = m1 / dt
    out[2] = (3.0 * (p2 - p1) - 2.0 * m1 - m2) / (dt * dt)
    out[3] = (2.0 * (p1 - p2) + m1 + m2) / (dt * dt * dt)


@njit(cache=True, nogil=True)
def interp_uniform_cubic(t, t0, dt, values):
    """Catmull-Rom (cubic Hermite, C1) interpolation on a uniform grid (numba, nopython).

    On ``[t_i, t_{i+1}]`` with ``s`` as in :func:`interp_uniform`:

        x = h00(s) v_i + h10(s) m_i + h01(s) v_{i+1} + h11(s) m_{i+1},
        m_i = (v_{i+1} - v_{i-1}) / 2            (tangent per grid step),
        h00 = 2s^3 - 3s^2 + 1, h10 = s^3 - 2s^2 + s, h01 = -2s^3 + 3s^2, h11 = s^3 - s^2.

    The tangent at a node is shared by both adjacent intervals, so ``x`` is C1; it reproduces
    quadratics exactly away from the end intervals, where the ghost points
    ``v_{-1} = 2 v_0 - v_1``, ``v_n = 2 v_{n-1} - v_{n-2}`` are used.  NaN outside the grid.
    """
    n = values.shape[0]
    i, s = _locate(t, t0, dt, n)
    if i < 0:
        return np.nan
    if n == 1:
        return values[0]
    return _catmull_rom(values, i, s, n)


@njit(cache=True, nogil=True)
def interp_uniform_rows(t, t0, dt, values, out, cubic):
    """Interpolate every column of ``values`` (shape ``(n, k)``) at ``t`` into ``out`` (k,).

    Linear (``cubic=False``) or Catmull-Rom (``cubic=True``).  Returns False (and fills
    ``out`` with NaN) when ``t`` is outside the grid, True otherwise.
    """
    n = values.shape[0]
    k = values.shape[1]
    i, s = _locate(t, t0, dt, n)
    if i < 0:
        for c in range(k):
            out[c] = np.nan
        return False
    for c in range(k):
        col = values[:, c]
        if n == 1:
            out[c] = col[0]
        elif cubic:
            out[c] = _catmull_rom(col, i, s, n)
        else:
            out[c] = col[i] + s * (col[i + 1] - col[i])
    return True


@njit(cache=True, nogil=True)
def _interp_many(ts, t0, dt, values2d, cubic, out):
    bad = -1
    row = np.empty(values2d.shape[1])
    for j in range(ts.shape[0]):
        ok = interp_uniform_rows(ts[j], t0, dt, values2d, row, cubic)
        if not ok and bad < 0:
            bad = j
        out[j, :] = row
    return bad


def interpolate(t, t0: float, dt: float, values, kind: str = "linear") -> np.ndarray:
    """Vectorised Python wrapper of the compiled interpolators.

    ``values`` has shape ``(n,)`` or ``(n, k)``; the result has shape ``t.shape`` or
    ``t.shape + (k,)``.  ``kind`` is ``'linear'`` or ``'cubic'`` (Catmull-Rom).  Raises
    ``ValueError`` naming the grid when any ``t`` lies outside ``[t0, t0 + (n-1) dt]``.
    """
    if kind not in ("linear", "cubic"):
        raise ValueError(f"kind must be 'linear' or 'cubic', got {kind!r}")
    values = np.asarray(values, dtype=float)
    if values.ndim not in (1, 2) or values.shape[0] < 1:
        raise ValueError(f"values must have shape (n,) or (n, k) with n >= 1, got {values.shape}")
    t = np.asarray(t, dtype=float)
    v2 = np.ascontiguousarray(values.reshape(values.shape[0], -1))
    ts = np.ascontiguousarray(t.reshape(-1))
    out = np.empty((ts.size, v2.shape[1]))
    bad = _interp_many(ts, float(t0), float(dt), v2, kind == "cubic", out)
    if bad >= 0:
        n = values.shape[0]
        raise ValueError(f"t = {float(ts[bad])!r} s is outside the grid [t0, t0 + (n-1) dt] = "
                         f"[{t0!r}, {t0 + (n - 1) * dt!r}] s (n = {n}, dt = {dt!r} s)")
    return out.reshape(t.shape + values.shape[1:])
