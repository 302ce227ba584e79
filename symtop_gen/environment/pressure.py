"""Seeded, time-dependent pressure fields acting on the spacecraft: sunlight and solar wind.

This module makes *pressure series* only -- a scalar pressure ``P(t)`` (N/m^2) and a unit
direction ``p_hat(t)`` on a uniform time grid.  Torques and dynamics are elsewhere.

Sun-line frame
--------------
All directions are components in the **Sun-line frame**:

* ``+Z`` points from the spacecraft toward the (geometric) Sun,
* ``+Y`` is the ecliptic north pole,
* ``X = Y x Z`` (right-handed), so the spacecraft's (Earth's) orbital velocity is along ``-X``.

A pressure direction ``p_hat`` is the unit vector along which momentum *flows* (away from the
Sun), in the spacecraft's rest frame.  Unaberrated radiation has ``p_hat = (0, 0, -1)``.  Any
flux that moves radially outward in the Sun's frame with speed ``u`` is seen from the
spacecraft, which moves with ``-V_orb X``, with velocity ``u (0, 0, -1) + V_orb (1, 0, 0)``:
tilted toward ``+X`` by ``atan(V_orb / u)`` -- ``V_orb / c = 1e-4 rad = 20.5"`` for light,
``~4.3 deg`` for a 400 km/s wind.

Combining fields
----------------
A torque model's torque is linear in ``P`` but depends on ``p_hat`` (and, through the surface
optics, on whether the flux is reflected).  So fields are kept **separate**: evaluate every
series at the same ``t`` (:func:`evaluate_fields`, or the compiled :func:`eval_packed`) and sum
the per-field torques ``sum_f tau(P_f, p_hat_f)``.  Never add pressures along different
directions into one vector.

Each field's ``realize(t0, t_end, dt, seed)`` returns a :class:`PressureSeries`; the grid is
``t_k = t0 + k dt``, ``k = 0..n-1``, with ``n = ceil((t_end - t0)/dt) + 1`` so that it covers
``t_end``.  The random numbers come from ``numpy.random.Generator(PCG64(seed))`` in a fixed
order, so the same seed gives the same series bit for bit.  Use different seeds for
different fields.  ``t`` is in seconds from an epoch of the caller's choice (it only matters
for ``r_au(t)`` and event times).
"""
from __future__ import annotations

import dataclasses
import json
import math
from dataclasses import dataclass, field
from typing import Callable, ClassVar, NamedTuple, Optional, Sequence

import numpy as np
from numba import njit

from symtop_gen.environment.noise import (PowerLawSpectrum, gaussian_series, interp_uniform, interp_uniform_cubic,
                    interp_uniform_rows, interpolate, synthesis_variance)

__all__ = [
    "AU", "C_LIGHT", "M_PROTON", "V_ORB", "DAY", "HOUR", "MINUTE", "WEEK",
    "P_RAD_1AU_DEFAULT",
    "default_tsi_spectrum", "wind_log_spectrum", "lognormal_from_percentiles",
    "kepler_r_au",
    "PressureSeries", "RadiationField", "SolarWindField", "CMEEvent",
    "FieldSample", "evaluate_fields", "PackedSeries", "pack_series", "pressure_at",
    "eval_packed",
]

# ---------------------------------------------------------------------------------------------
# constants (SI)
# ---------------------------------------------------------------------------------------------
AU = 1.495978707e11            # m (IAU 2012 exact)
C_LIGHT = 299_792_458.0        # m/s (exact)
M_PROTON = 1.67262192369e-27   # kg (CODATA 2018)
V_ORB = 29.78e3                # m/s, mean orbital speed of the Earth (and of FAME near it)
MINUTE, HOUR, DAY = 60.0, 3600.0, 86400.0
WEEK = 7.0 * DAY
P_RAD_1AU_DEFAULT = 4.5e-6
"""N/m^2: momentum flux of sunlight at 1 AU, TSI/c = 1361 W m^-2 / c = 4.54e-6 N/m^2
(TSI = 1360.8 +- 0.5 W/m^2: Kopp & Lean 2011, GRL 38, L01706).  The pressure on a surface
element is this times a factor (1 + albedo-ish) set by its optics, which is the torque model's
business."""


def _check(owner: str, name: str, value, lo: float, hi: float, *, lo_open: bool = True,
           hi_open: bool = False, unit: str = "") -> float:
    """Raise ValueError naming ``owner.name`` and its valid range unless value is inside."""
    try:
        v = float(value)
    except (TypeError, ValueError):
        v = math.nan
    ok = math.isfinite(v) and (v > lo if lo_open else v >= lo) and (v < hi if hi_open else v <= hi)
    if not ok:
        rng = f"{'(' if lo_open else '['}{lo:g}, {hi:g}{')' if hi_open else ']'}"
        raise ValueError(f"{owner}.{name} must be in {rng}{' ' + unit if unit else ''}, "
                         f"got {value!r}")
    return v


def _grid(owner: str, t0, t_end, dt, seed) -> tuple[float, float, int, int]:
    t0 = _check(owner, "t0", t0, -1e12, 1e12, lo_open=False, unit="s")
    dt = _check(owner, "dt", dt, 0.0, 1e9, unit="s")
    t_end = _check(owner, "t_end", t_end, t0, 1e12, unit="s (t_end > t0)")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"{owner}.seed must be an int >= 0, got {seed!r}")
    n = int(math.ceil((t_end - t0) / dt - 1e-9)) + 1
    if n > 200_000_000:
        raise ValueError(f"{owner}.dt: (t_end - t0)/dt = {n - 1} steps exceeds the limit of "
                         f"2e8 samples; increase dt")
    return t0, dt, n, int(seed)


# ---------------------------------------------------------------------------------------------
# spectra and marginals
# ---------------------------------------------------------------------------------------------
def default_tsi_spectrum(rms_long: float = 1e-3,
                         long_band: tuple[float, float] = (1 / (28 * DAY), 1 / DAY),
                         rms_short: float = 1e-4,
                         short_band: tuple[float, float] = (1 / HOUR, 1 / MINUTE),
                         f_knee: float = 1 / WEEK, f_flat: float = 1 / (12 * HOUR),
                         ) -> PowerLawSpectrum:
    r"""One-sided PSD (1/Hz) of the *relative* total-solar-irradiance fluctuation ``dS/S``.

    Shape (continuous piecewise power law, :class:`~symtop_gen.noise.PowerLawSpectrum`):

        G(f) = G_0                                  f < f_knee   = 1/week
             = G_0 (f_knee/f)^2                     f_knee <= f < f_flat = 1/(12 h)
             = G_0 (f_knee/f_flat)^2 (f_flat/f)^q   f >= f_flat  ("flatter floor", q < 2)

    ``G_0`` is set so that the RMS over ``long_band`` (periods 1 day .. 4 weeks, "days to
    weeks": sunspot-group passages, active-region evolution) is ``rms_long`` = 1e-3 (0.1 %),
    and the floor slope ``-q`` is then solved (brentq) so that the RMS over ``short_band``
    (periods 1 min .. 1 h, "minutes": granulation, p modes, mesogranulation) is ``rms_short``
    = 1e-4 (0.01 %).  With the defaults ``G_0 = 0.376 /Hz`` and ``q = 1.714`` (see
    ``spectrum.slopes``).  Keeping the spectrum continuous means the "floor" is a flatter power
    law rather than a white level: a white floor meeting the f^-2 segment at 12 h would put
    ~5e-3 RMS in the minute band, 50x too much.  Note the band actually resolved by a series is
    ``(1/(N dt), 1/(2 dt)]``: at dt = 600 s only periods >= 20 min are present, and the
    minute-band RMS 1e-4 is realised only for dt <~ 30 s.

    Sources for the levels and shape:

    * Fröhlich, C. & Lean, J. (2004), "Solar radiative output and its variability: evidence and
      mechanisms", Astron. Astrophys. Rev. 12, 273 -- TSI varies by ~0.1 % over days to weeks
      (sunspot darkening / facular brightening) and over the 11-yr cycle, and by ~0.01 % on
      time scales of minutes to hours.
    * Fröhlich, C. et al. (1997), "First results from VIRGO, the experiment for helioseismology
      and solar irradiance monitoring on SOHO", Sol. Phys. 170, 1.
    * Willson, R. C. (ACRIM on SMM / UARS / ACRIMSAT), e.g. Willson, R. C. & Hudson, H. S. (1991),
      "The Sun's luminosity over a complete solar cycle", Nature 351, 42.
    * Woodard, M. & Hudson, H. S. (1983), "Frequencies, amplitudes and linewidths of solar
      oscillations from total solar irradiance observations", Nature 305, 589 -- the TSI power
      spectrum: red (roughly f^-2) from days down to hours, flattening toward the
      granulation / p-mode range at mHz.

    The numbers (0.1 %, 0.01 %, 1/week, 1/(12 h)) are round values of the kind these papers
    quote, not a fit to their data; every one of them is a parameter.
    """
    owner = "default_tsi_spectrum"
    _check(owner, "rms_long", rms_long, 0.0, 0.1)
    _check(owner, "rms_short", rms_short, 0.0, 0.1)
    _check(owner, "f_knee", f_knee, 0.0, 1.0, unit="Hz")
    _check(owner, "f_flat", f_flat, f_knee, 1.0, unit="Hz (> f_knee)")
    for nm, band in (("long_band", long_band), ("short_band", short_band)):
        if not (len(band) == 2 and 0 <= band[0] < band[1]):
            raise ValueError(f"{owner}.{nm} must be (f_lo, f_hi) with 0 <= f_lo < f_hi Hz, "
                             f"got {band!r}")

    def build(q: float) -> PowerLawSpectrum:
        return PowerLawSpectrum((f_knee, f_flat), (0.0, -2.0, -q), rms=rms_long, band=long_band)

    def resid(q: float) -> float:
        return math.log(build(q).band_rms(*short_band)) - math.log(rms_short)

    q_lo, q_hi = 1e-3, 8.0          # floor slope -q in [-8, -0.001]
    r_lo, r_hi = resid(q_lo), resid(q_hi)
    if not (r_lo > 0 > r_hi):
        lo_rms = build(q_hi).band_rms(*short_band)
        hi_rms = build(q_lo).band_rms(*short_band)
        raise ValueError(f"{owner}.rms_short must be in ({lo_rms:.3g}, {hi_rms:.3g}) for this "
                         f"rms_long and these bands (floor slope in (-8, 0)), got {rms_short!r}")
    from scipy.optimize import brentq     # here, not at import: scipy.optimize costs ~0.25 s
    q = brentq(resid, q_lo, q_hi, xtol=1e-12)
    return build(q)


def wind_log_spectrum(f_corr: float = 1 / DAY, slope: float = -5.0 / 3.0) -> PowerLawSpectrum:
    r"""Unit-level shape of the solar-wind log-fluctuation PSD: flat below ``f_corr``, ``f^slope``
    above (Kolmogorov-like inertial range, slope -5/3: Goldstein, M. L., Roberts, D. A. &
    Matthaeus, W. H. (1995), "Magnetohydrodynamic turbulence in the solar wind", Annu. Rev.
    Astron. Astrophys. 33, 283; see also Bruno, R. & Carbone, V. (2013), Living Rev. Solar
    Phys. 10, 2).  The overall level is irrelevant: series are normalised to unit process
    variance and then scaled (see :class:`SolarWindField`)."""
    return PowerLawSpectrum((f_corr,), (0.0, slope), level=1.0)


def lognormal_from_percentiles(x_lo: float, x_hi: float, q_lo: float = 0.05,
                               q_hi: float = 0.95) -> tuple[float, float]:
    r"""``(mu, sigma)`` of the log-normal ``ln x ~ N(mu, sigma^2)`` with quantiles ``x_lo``
    at ``q_lo`` and ``x_hi`` at ``q_hi``:

        mu = (z_hi ln x_lo - z_lo ln x_hi) / (z_hi - z_lo),
        sigma = (ln x_hi - ln x_lo) / (z_hi - z_lo),        z = Phi^{-1}(q).

    Its mean is ``exp(mu + sigma^2 / 2)``, median ``exp(mu)``.
    """
    if not (0 < x_lo < x_hi):
        raise ValueError(f"lognormal_from_percentiles: need 0 < x_lo < x_hi, got {x_lo}, {x_hi}")
    if not (0 < q_lo < q_hi < 1):
        raise ValueError(f"lognormal_from_percentiles: need 0 < q_lo < q_hi < 1, "
                         f"got {q_lo}, {q_hi}")
    from scipy.stats import norm          # here, not at import: scipy.stats costs ~0.3 s
    z_lo, z_hi = norm.ppf(q_lo), norm.ppf(q_hi)
    sigma = (math.log(x_hi) - math.log(x_lo)) / (z_hi - z_lo)
    mu = (z_hi * math.log(x_lo) - z_lo * math.log(x_hi)) / (z_hi - z_lo)
    return float(mu), float(sigma)


def kepler_r_au(e: float = 0.0167086, t_perihelion: float = 0.0,
                period: float = 365.256363004 * DAY, a_au: float = 1.000001018
                ) -> Callable[[np.ndarray], np.ndarray]:
    r"""A ``r_au(t)`` for :class:`RadiationField`: heliocentric distance of a Keplerian orbit in AU.

    ``r/a = 1 - e cos E`` with ``E - e sin E = M = 2 pi (t - t_perihelion) / period``, evaluated
    by the generated orbit of derive/earth_orbit.py (``generated.sunline.orbit_state``, which
    returns (a/r)^2; valid for 0 <= e <= its ECCENTRICITY_MAX).  Defaults: the Earth's orbit
    (J2000 e, anomalistic year, a).
    """
    from symtop_gen.generated import sunline as GL
    _check("kepler_r_au", "e", e, 0.0, GL.ECCENTRICITY_MAX, lo_open=False)
    _check("kepler_r_au", "period", period, 0.0, 1e12, unit="s")
    _check("kepler_r_au", "a_au", a_au, 0.0, 1e3)
    orbit = np.array([2.0 * np.pi / period, e, -2.0 * np.pi * t_perihelion / period])

    def r_au(t):
        tt = np.asarray(t, dtype=float)
        res = np.empty(tt.shape)
        st = np.empty(5)
        for i, ti in enumerate(tt.flat):
            GL.orbit_state(float(ti), orbit, st)
            res.flat[i] = a_au / math.sqrt(st[4])
        return res

    r_au.__qualname__ = f"kepler_r_au(e={e}, t_perihelion={t_perihelion}, period={period}, a_au={a_au})"
    return r_au


# ---------------------------------------------------------------------------------------------
# the series container
# ---------------------------------------------------------------------------------------------
@dataclass
class PressureSeries:
    r"""One field's pressure on a uniform grid ``t_k = t0 + k dt``.

    Attributes
    ----------
    t0, dt : float
        Grid start and spacing, s.
    P : ndarray (n,)
        Pressure, N/m^2 (momentum flux through a surface normal to ``p_hat``).
    p_hat : ndarray (n, 3)
        Unit direction of momentum flow, Sun-line frame (module docstring).
    name : str
        Field name (``'radiation'``, ``'solar_wind'``, ...).
    params : dict
        The generating field's parameters (JSON-able).
    seed : int
    absorbed : bool
        True when the flux is absorbed whatever the surface optics (solar wind).
    albedo_override : float or None
        Effective albedo to use instead of the surface's optical properties (0 for the wind);
        None means "use the surface optics" (sunlight).
    extras : dict of ndarray (n,)
        Diagnostics on the same grid (e.g. ``V``, ``N``, ``delta``).
    """
    t0: float
    dt: float
    P: np.ndarray
    p_hat: np.ndarray
    name: str
    params: dict
    seed: int
    absorbed: bool = False
    albedo_override: Optional[float] = None
    extras: dict = field(default_factory=dict)

    def __post_init__(self):
        self.P = np.ascontiguousarray(self.P, dtype=float)
        self.p_hat = np.ascontiguousarray(self.p_hat, dtype=float)
        if self.P.ndim != 1 or self.p_hat.shape != (self.P.shape[0], 3):
            raise ValueError(f"PressureSeries: P must have shape (n,) and p_hat (n, 3), got "
                             f"{self.P.shape} and {self.p_hat.shape}")

    @property
    def n(self) -> int:
        return int(self.P.shape[0])

    @property
    def t(self) -> np.ndarray:
        return self.t0 + self.dt * np.arange(self.n)

    @property
    def t_end(self) -> float:
        return self.t0 + (self.n - 1) * self.dt

    def evaluate(self, t, kind: str = "linear") -> tuple[np.ndarray, np.ndarray]:
        """``(P, p_hat)`` at times ``t`` (vectorised), shapes ``t.shape`` and ``t.shape + (3,)``.

        ``kind`` = ``'linear'`` or ``'cubic'`` (Catmull-Rom, C1).  The interpolated direction is
        renormalised to unit length.  ``ValueError`` if any ``t`` is outside the grid.
        """
        P = interpolate(t, self.t0, self.dt, self.P, kind)
        ph = interpolate(t, self.t0, self.dt, self.p_hat, kind)
        ph = ph / np.linalg.norm(ph, axis=-1, keepdims=True)
        return P, ph

    def arrays(self) -> tuple[float, float, np.ndarray, np.ndarray]:
        """``(t0, dt, P, p_hat)`` for the compiled :func:`pressure_at`."""
        return float(self.t0), float(self.dt), self.P, self.p_hat

    def save(self, path) -> None:
        """Write to ``path`` (.npz, no pickles)."""
        np.savez(path, t0=np.float64(self.t0), dt=np.float64(self.dt), P=self.P,
                 p_hat=self.p_hat, name=np.str_(self.name),
                 params_json=np.str_(json.dumps(self.params, sort_keys=True)),
                 seed=np.int64(self.seed), absorbed=np.bool_(self.absorbed),
                 albedo_override=np.float64(np.nan if self.albedo_override is None
                                            else self.albedo_override),
                 **{f"extra__{k}": np.asarray(v) for k, v in self.extras.items()})

    @classmethod
    def load(cls, path) -> "PressureSeries":
        with np.load(path, allow_pickle=False) as z:
            alb = float(z["albedo_override"])
            return cls(t0=float(z["t0"]), dt=float(z["dt"]), P=z["P"], p_hat=z["p_hat"],
                       name=str(z["name"]), params=json.loads(str(z["params_json"])),
                       seed=int(z["seed"]), absorbed=bool(z["absorbed"]),
                       albedo_override=None if math.isnan(alb) else alb,
                       extras={k[len("extra__"):]: z[k] for k in z.files
                               if k.startswith("extra__")})


def _jsonable(v):
    if isinstance(v, PowerLawSpectrum):
        return v.to_dict()
    if dataclasses.is_dataclass(v) and not isinstance(v, type):
        return {f.name: _jsonable(getattr(v, f.name)) for f in dataclasses.fields(v)}
    if isinstance(v, (list, tuple)):
        return [_jsonable(x) for x in v]
    if callable(v):
        return f"<callable {getattr(v, '__qualname__', repr(v))}>"
    if isinstance(v, (np.floating, np.integer, np.bool_)):
        return v.item()
    return v


# ---------------------------------------------------------------------------------------------
# sunlight
# ---------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class RadiationField:
    r"""Solar radiation pressure field.

        P(t) = P_1au (1 + delta(t)) / r(t)^2,      r in AU,
        p_hat = (sin b, 0, -cos b),   b = atan(v_orb / c) = 9.93e-5 rad  (aberration, toward +X)

    Parameters
    ----------
    P_1au : float
        Radiation momentum flux at 1 AU, N/m^2, in (0, 1e-4].  Default 4.5e-6
        (:data:`P_RAD_1AU_DEFAULT`, TSI / c).
    r_au : callable or None
        ``r_au(t) -> r / AU`` for an array of times (s); None means r = 1 AU.  E.g.
        :func:`kepler_r_au` for the Earth's orbit (r from 0.983 to 1.017, +-3.4 % in P).
    tsi_spectrum : PowerLawSpectrum
        One-sided PSD (1/Hz) of the relative TSI fluctuation ``delta``; default
        :func:`default_tsi_spectrum` (flat below 1/week, f^-2 to 1/(12 h), f^-1.71 above;
        0.1 % RMS over 1 d-4 wk, 0.01 % over 1 min-1 h; Fröhlich & Lean 2004, Fröhlich et al.
        1997, Willson (ACRIM), Woodard & Hudson 1983).  ``delta`` is a zero-mean stationary
        Gaussian series (noise module), so ``<P> = P_1au`` at 1 AU.
    fluctuations : bool
        False gives ``delta = 0`` (no random numbers drawn).
    aberration : bool
        True (default) tilts ``p_hat`` by ``atan(v_orb/c)`` toward +X (the spacecraft moves
        along -X); False gives exactly (0, 0, -1).
    v_orb : float
        Orbital speed, m/s, in [0, 1e5].  Default 29.78e3.
    name : str

    The 1 - 2 v_r/c Doppler factor (|v_r| <~ 0.5 km/s, < 4e-6) and the 1/r^2 light-time effect
    are neglected.  ``absorbed = False``, ``albedo_override = None``: what happens to the light
    depends on the surface optics (the torque model's business).
    """
    P_1au: float = P_RAD_1AU_DEFAULT
    r_au: Optional[Callable[[np.ndarray], np.ndarray]] = None
    tsi_spectrum: PowerLawSpectrum = field(default_factory=default_tsi_spectrum)
    fluctuations: bool = True
    aberration: bool = True
    v_orb: float = V_ORB
    name: str = "radiation"

    absorbed: ClassVar[bool] = False
    albedo_override: ClassVar[Optional[float]] = None

    def __post_init__(self):
        o = "RadiationField"
        _check(o, "P_1au", self.P_1au, 0.0, 1e-4, unit="N/m^2")
        _check(o, "v_orb", self.v_orb, 0.0, 1e5, lo_open=False, unit="m/s")
        if self.r_au is not None and not callable(self.r_au):
            raise ValueError(f"{o}.r_au must be None or a callable t -> r/AU, "
                             f"got {type(self.r_au).__name__}")
        if not isinstance(self.tsi_spectrum, PowerLawSpectrum):
            raise ValueError(f"{o}.tsi_spectrum must be a PowerLawSpectrum, "
                             f"got {type(self.tsi_spectrum).__name__}")

    @property
    def aberration_angle(self) -> float:
        """``atan(v_orb / c)`` if ``aberration`` else 0, rad."""
        return math.atan2(self.v_orb, C_LIGHT) if self.aberration else 0.0

    def params(self) -> dict:
        d = _jsonable(self)
        d["aberration_angle"] = self.aberration_angle
        return d

    def realize(self, t0: float, t_end: float, dt: float, seed: int) -> PressureSeries:
        """Pressure series on ``t0 + k dt`` covering ``[t0, t_end]`` (module docstring)."""
        o = "RadiationField"
        t0, dt, n, seed = _grid(o, t0, t_end, dt, seed)
        t = t0 + dt * np.arange(n)
        if self.fluctuations:
            rng = np.random.Generator(np.random.PCG64(seed))
            delta = gaussian_series(self.tsi_spectrum, n, dt, rng)
        else:
            delta = np.zeros(n)
        if self.r_au is None:
            r = np.ones(n)
        else:
            r = np.broadcast_to(np.asarray(self.r_au(t), dtype=float), (n,)).copy()
            if not np.all(np.isfinite(r) & (r > 0) & (r < 1e3)):
                raise ValueError(f"{o}.r_au(t) must return finite r/AU in (0, 1000] for every "
                                 f"grid time; got min {np.nanmin(r)!r}, max {np.nanmax(r)!r}")
        P = self.P_1au * np.maximum(1.0 + delta, 0.0) / r**2
        b = self.aberration_angle
        p_hat = np.empty((n, 3))
        p_hat[:] = (math.sin(b), 0.0, -math.cos(b))
        return PressureSeries(t0, dt, P, p_hat, self.name, self.params(), seed,
                              absorbed=self.absorbed, albedo_override=self.albedo_override,
                              extras={"delta": delta, "r_au": r})


# ---------------------------------------------------------------------------------------------
# solar wind
# ---------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class CMEEvent:
    r"""A CME-like disturbance superposed on the ambient wind.

    Envelope ``w(t)`` in [0, 1] (C1): ``w = sin^2(pi tau / (2 t_r))`` for ``0 <= tau < t_r``,
    ``w = cos^2(pi (tau - t_r) / (2 (D - t_r)))`` for ``t_r <= tau <= D``, 0 otherwise, with
    ``tau = t - t_start``, ``D = duration``, ``t_r = rise_fraction * D`` (fast shock-like rise,
    slow decay).  Then

        V <- V + w (peak_speed - V),      N <- N (1 + (density_factor - 1) w).

    Parameters (SI): ``t_start`` (s), ``duration`` (s, in (0, 7 d]; typically hours to ~1 day
    at 1 AU), ``peak_speed`` (m/s, in (0, 3.5e6]; fast CMEs reach ~2000 km/s),
    ``density_factor`` (in (0, 100]; sheath compressions are typically a few),
    ``rise_fraction`` (in (0, 1)).  Overlapping events are applied in order.
    """
    t_start: float
    duration: float = 12 * HOUR
    peak_speed: float = 1.0e6
    density_factor: float = 4.0
    rise_fraction: float = 0.1

    def __post_init__(self):
        o = "CMEEvent"
        _check(o, "t_start", self.t_start, -1e12, 1e12, unit="s")
        _check(o, "duration", self.duration, 0.0, 7 * DAY, unit="s")
        _check(o, "peak_speed", self.peak_speed, 0.0, 3.5e6, unit="m/s")
        _check(o, "density_factor", self.density_factor, 0.0, 100.0)
        _check(o, "rise_fraction", self.rise_fraction, 0.0, 1.0, hi_open=True)

    def envelope(self, t) -> np.ndarray:
        tau = np.asarray(t, dtype=float) - self.t_start
        tr = self.rise_fraction * self.duration
        w = np.zeros(tau.shape)
        rise = (tau >= 0) & (tau < tr)
        fall = (tau >= tr) & (tau <= self.duration)
        w[rise] = np.sin(0.5 * np.pi * tau[rise] / tr) ** 2
        w[fall] = np.cos(0.5 * np.pi * (tau[fall] - tr) / (self.duration - tr)) ** 2
        return w


@dataclass(frozen=True)
class SolarWindField:
    r"""Solar-wind dynamic-pressure field.

    Model (SI):

        P = m_ion N V^2                          (m_ion N |v_rel|^2 if use_relative_speed)
        ln V = mu_V + sigma_V g_V(t),   ln N = mu_N + sigma_N (rho g_V + sqrt(1-rho^2) g_N),
        v_rel = V n_w + V_orb (1, 0, 0),         p_hat = v_rel / |v_rel|,
        n_w  = (tan th_x, tan th_y, -1) / |.|,   th_x = sigma_dir g_x(t),  th_y = sigma_dir g_y(t),

    where ``g_V, g_N, g_x, g_y`` are independent zero-mean, unit-variance stationary Gaussian
    processes with PSD shape :func:`wind_log_spectrum` (flat below ``f_corr``, ``f^slope``
    above), drawn in that order from one ``Generator(PCG64(seed))``.  So ``V`` and ``N`` are
    exactly log-normal at every instant (the unit variance is that of the resolved band, see
    :mod:`symtop_gen.environment.noise`), ``n_w`` is the wind's direction in the Sun's frame (radial, -Z,
    plus non-radial flow angles ``th_x`` toward +X and ``th_y`` toward +Y) and ``p_hat`` is its
    direction relative to the spacecraft, which moves along -X at ``v_orb``: with no scatter
    the aberration angle is exactly ``atan(v_orb / V)`` toward +X (4.26 deg at 400 km/s).

    ``(mu, sigma)`` are fitted exactly to the 5 % and 95 % percentiles
    (:func:`lognormal_from_percentiles`).  The default targets (speed 320-710 km/s, density
    3-20 cm^-3 at 1 AU, means ~470 km/s and ~9 cm^-3) are the usual 1-AU statistics of the
    OMNI / Wind / ACE hourly data (King, J. H. & Papitashvili, N. E. (2005), "Solar wind
    spatial scales in and comparisons of hourly Wind and ACE plasma and magnetic field data",
    J. Geophys. Res. 110, A02104; also e.g. Schwenn, R. (2006), Space Sci. Rev. 124, 51) as
    round numbers; they were not re-derived from the data here.  The fit gives mean V =
    491 km/s (4.4 % above the nominal 470: two percentiles fix both log-normal parameters, and
    the observed speed distribution is skewed/bimodal slow + fast wind) and mean N = 9.14 cm^-3
    (1.6 % above 9).  See :attr:`speed_lognormal`, :attr:`density_lognormal`.

    Parameters
    ----------
    speed_p05, speed_p95 : float
        5 % / 95 % speed percentiles, m/s; 0 < p05 < p95 <= 3e6.  Defaults 320e3, 710e3.
    density_p05, density_p95 : float
        5 % / 95 % proton density percentiles, m^-3; 0 < p05 < p95 <= 1e10.  Defaults 3e6, 20e6.
    rho_ln : float
        Correlation of ``ln V`` and ``ln N``, in (-1, 1).  Default 0 (independent).  The
        observed wind is anti-correlated (fast wind is tenuous), which lowers and narrows the
        pressure distribution; set e.g. -0.4 to model it.
    f_corr : float
        Correlation frequency, Hz, in (0, 0.01]: flat spectrum below, ``f^slope`` above.
        Default 1/day.
    slope : float
        Inertial-range log-log slope, in [-4, -0.5].  Default -5/3 (Goldstein, Roberts &
        Matthaeus 1995).
    direction_sigma : float
        1-sigma non-radial flow angle, rad, in [0, 0.5], for each transverse axis, with the
        same time correlation.  Default 5 deg.
    v_orb : float
        Spacecraft orbital speed, m/s, in [0, 1e5].  Default 29.78e3.
    events : sequence of CMEEvent
        Superposed CME-like events (default none).
    mean_ion_mass : float
        Mass per proton, kg, in [m_p, 4 m_p].  Default m_p; ~1.16 m_p includes 4 % He++ by number.
    use_relative_speed : bool
        False (default): ``P = m N V^2`` with the Sun-frame speed V.  True: use ``|v_rel|^2``
        (larger by ``1 + (v_orb/V)^2`` ~ 1.0055 at 400 km/s, plus the transverse terms).
    name : str

    ``absorbed = True`` and ``albedo_override = 0.0``: the wind's protons (~1 keV) are stopped
    within ~10 nm of the surface and stay there (implanted and neutralised); they are not
    mirrored the way photons are specularly reflected, so they deliver their momentum along
    ``p_hat`` only, whatever the surface's optical reflectivity.  Back-scattered and sputtered
    particles are neglected.
    """
    speed_p05: float = 320e3
    speed_p95: float = 710e3
    density_p05: float = 3e6
    density_p95: float = 20e6
    rho_ln: float = 0.0
    f_corr: float = 1.0 / DAY
    slope: float = -5.0 / 3.0
    direction_sigma: float = math.radians(5.0)
    v_orb: float = V_ORB
    events: Sequence[CMEEvent] = ()
    mean_ion_mass: float = M_PROTON
    use_relative_speed: bool = False
    name: str = "solar_wind"

    absorbed: ClassVar[bool] = True
    albedo_override: ClassVar[Optional[float]] = 0.0

    def __post_init__(self):
        o = "SolarWindField"
        _check(o, "speed_p95", self.speed_p95, 0.0, 3e6, unit="m/s")
        _check(o, "speed_p05", self.speed_p05, 0.0, self.speed_p95, hi_open=True,
               unit="m/s (below speed_p95)")
        _check(o, "density_p95", self.density_p95, 0.0, 1e10, unit="m^-3")
        _check(o, "density_p05", self.density_p05, 0.0, self.density_p95, hi_open=True,
               unit="m^-3 (below density_p95)")
        _check(o, "rho_ln", self.rho_ln, -1.0, 1.0, hi_open=True)
        _check(o, "f_corr", self.f_corr, 0.0, 0.01, unit="Hz")
        _check(o, "slope", self.slope, -4.0, -0.5, lo_open=False)
        _check(o, "direction_sigma", self.direction_sigma, 0.0, 0.5, lo_open=False, unit="rad")
        _check(o, "v_orb", self.v_orb, 0.0, 1e5, lo_open=False, unit="m/s")
        _check(o, "mean_ion_mass", self.mean_ion_mass, M_PROTON * (1 - 1e-9),
               4 * M_PROTON, lo_open=False, unit="kg")
        ev = tuple(self.events)
        if not all(isinstance(e, CMEEvent) for e in ev):
            raise ValueError(f"{o}.events must be a sequence of CMEEvent")
        object.__setattr__(self, "events", ev)

    @property
    def speed_lognormal(self) -> tuple[float, float]:
        """``(mu_V, sigma_V)`` of ``ln(V / (m/s))``."""
        return lognormal_from_percentiles(self.speed_p05, self.speed_p95)

    @property
    def density_lognormal(self) -> tuple[float, float]:
        """``(mu_N, sigma_N)`` of ``ln(N / m^-3)``."""
        return lognormal_from_percentiles(self.density_p05, self.density_p95)

    @property
    def speed_mean(self) -> float:
        mu, s = self.speed_lognormal
        return math.exp(mu + 0.5 * s * s)

    @property
    def density_mean(self) -> float:
        mu, s = self.density_lognormal
        return math.exp(mu + 0.5 * s * s)

    @property
    def pressure_mean(self) -> float:
        r"""``E[m N V^2] = m exp(mu_N + 2 mu_V + (s_N^2 + 4 s_V^2 + 4 rho s_N s_V)/2)``, N/m^2
        (no events, ``use_relative_speed=False``)."""
        mv, sv = self.speed_lognormal
        mn, sn = self.density_lognormal
        return self.mean_ion_mass * math.exp(
            mn + 2 * mv + 0.5 * (sn * sn + 4 * sv * sv + 4 * self.rho_ln * sn * sv))

    def params(self) -> dict:
        d = _jsonable(self)
        d["speed_lognormal"] = list(self.speed_lognormal)
        d["density_lognormal"] = list(self.density_lognormal)
        d["speed_mean"], d["density_mean"] = self.speed_mean, self.density_mean
        return d

    def realize(self, t0: float, t_end: float, dt: float, seed: int) -> PressureSeries:
        """Pressure series on ``t0 + k dt`` covering ``[t0, t_end]`` (class docstring)."""
        o = "SolarWindField"
        t0, dt, n, seed = _grid(o, t0, t_end, dt, seed)
        t = t0 + dt * np.arange(n)
        rng = np.random.Generator(np.random.PCG64(seed))
        spec = wind_log_spectrum(self.f_corr, self.slope)
        gV, gN, gx, gy = (gaussian_series(spec, n, dt, rng, normalize=True) for _ in range(4))
        mv, sv = self.speed_lognormal
        mn, sn = self.density_lognormal
        rho = self.rho_ln
        V = np.exp(mv + sv * gV)
        N = np.exp(mn + sn * (rho * gV + math.sqrt(1.0 - rho * rho) * gN))
        for ev in self.events:
            w = ev.envelope(t)
            V = V + w * (ev.peak_speed - V)
            N = N * (1.0 + (ev.density_factor - 1.0) * w)
        th_x = self.direction_sigma * gx
        th_y = self.direction_sigma * gy
        nw = np.stack([np.tan(th_x), np.tan(th_y), -np.ones(n)], axis=1)
        nw /= np.linalg.norm(nw, axis=1, keepdims=True)
        v_rel = V[:, None] * nw
        v_rel[:, 0] += self.v_orb
        speed_rel = np.linalg.norm(v_rel, axis=1)
        p_hat = v_rel / speed_rel[:, None]
        P = self.mean_ion_mass * N * (speed_rel**2 if self.use_relative_speed else V**2)
        return PressureSeries(t0, dt, P, p_hat, self.name, self.params(), seed,
                              absorbed=self.absorbed, albedo_override=self.albedo_override,
                              extras={"V": V, "N": N, "theta_x": th_x, "theta_y": th_y})


# ---------------------------------------------------------------------------------------------
# combining fields
# ---------------------------------------------------------------------------------------------
class FieldSample(NamedTuple):
    """One field evaluated at times ``t``: ``P`` (``t.shape``), ``p_hat`` (``t.shape + (3,)``)."""
    name: str
    P: np.ndarray
    p_hat: np.ndarray
    absorbed: bool
    albedo_override: Optional[float]


def evaluate_fields(series: Sequence[PressureSeries], t, kind: str = "linear"
                    ) -> list[FieldSample]:
    """Evaluate every series at the same ``t``; one :class:`FieldSample` per field, in order.

    The caller sums per-field torques ``tau(P_f, p_hat_f)``; the directions are never summed.
    """
    out = []
    for s in series:
        P, ph = s.evaluate(t, kind)
        out.append(FieldSample(s.name, P, ph, s.absorbed, s.albedo_override))
    return out


class PackedSeries(NamedTuple):
    """Several series as plain arrays for :func:`eval_packed` (zero-padded to the longest)."""
    names: tuple
    t0: np.ndarray       # (m,)
    dt: np.ndarray       # (m,)
    n: np.ndarray        # (m,) int64
    P: np.ndarray        # (m, n_max)
    p_hat: np.ndarray    # (m, n_max, 3)
    absorbed: np.ndarray  # (m,) bool
    albedo_override: np.ndarray  # (m,) float, NaN = use surface optics


def pack_series(series: Sequence[PressureSeries]) -> PackedSeries:
    m = len(series)
    if m == 0:
        raise ValueError("pack_series: series must not be empty")
    nmax = max(s.n for s in series)
    P = np.zeros((m, nmax))
    ph = np.zeros((m, nmax, 3))
    for i, s in enumerate(series):
        P[i, :s.n] = s.P
        ph[i, :s.n] = s.p_hat
    return PackedSeries(tuple(s.name for s in series),
                        np.array([s.t0 for s in series], float),
                        np.array([s.dt for s in series], float),
                        np.array([s.n for s in series], np.int64), P, ph,
                        np.array([s.absorbed for s in series], bool),
                        np.array([np.nan if s.albedo_override is None else s.albedo_override
                                  for s in series], float))


@njit(cache=True, nogil=True)
def pressure_at(t, t0, dt, P, p_hat, out, cubic):
    """Compiled single-field evaluator: returns ``P(t)`` and writes unit ``p_hat(t)`` to ``out``.

    Uses :func:`~symtop_gen.noise.interp_uniform` / ``interp_uniform_cubic`` /
    ``interp_uniform_rows``; returns NaN (and NaN direction) outside the grid.
    """
    if cubic:
        p = interp_uniform_cubic(t, t0, dt, P)
    else:
        p = interp_uniform(t, t0, dt, P)
    ok = interp_uniform_rows(t, t0, dt, p_hat, out, cubic)
    if ok:
        nrm = math.sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2])
        out[0] /= nrm
        out[1] /= nrm
        out[2] /= nrm
    return p


@njit(cache=True, nogil=True)
def eval_packed(t, t0, dt, n, P, p_hat, out_P, out_phat, cubic):
    """Compiled multi-field evaluator over a :class:`PackedSeries`' arrays.

    Fills ``out_P`` (m,) and ``out_phat`` (m, 3); returns True when ``t`` is on every grid,
    False otherwise (the offending fields get NaN).
    """
    allok = True
    for i in range(t0.shape[0]):
        k = n[i]
        p = pressure_at(t, t0[i], dt[i], P[i, :k], p_hat[i, :k, :], out_phat[i], cubic)
        out_P[i] = p
        if p != p:
            allok = False
    return allok
