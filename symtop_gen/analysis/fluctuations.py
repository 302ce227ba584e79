"""Monte Carlo of pressure fluctuations: attitude perturbation and along-scan timing error.

Beyond the memo.  For each member i of an ensemble, seeded series of the radiation
field and the solar-wind field (symtop_gen.environment.pressure) drive the multi-field dynamics
(symtop_gen.models.fields); the same member is also run noise-free, and the instrument module
compares the two:

* attitude perturbation (rad) = angle between the perturbed and the noise-free spin axes,
* along-scan timing error (s) = transit time of a star in the perturbed run minus in the
  noise-free run, for stars planted on the noise-free scan of each viewport
  (symtop_gen.instrument.timing_errors); times the spin rate it is an along-scan angle.

Sources ("radiation", "wind", "both"): the noise-free run has sunlight at its mean
(RadiationField(fluctuations=False)) and the solar wind at its mean -- pressure
``SolarWindField.pressure_mean``, direction the field's own aberrated direction at the mean
speed, no scatter.  "radiation" makes the sunlight fluctuate (wind at its mean), "wind" the
wind (sunlight at its mean), "both" both.  Member i uses the same radiation seed and the same
wind seed for every source.  Seeds: member i of ensemble seed S has radiation seed
``SeedSequence([S, i, 0])`` and wind seed ``SeedSequence([S, i, 1])`` (first 63-bit word).

Section 6 as an attitude analyst would do it (:func:`run_attitude`): every member is also run
with its *own mean* fields (:func:`own_mean_series`), all runs are sampled densely
(:class:`AttitudeConfig`), and the generated attitude error (derive/linear_response.py) splits
the raw perturbation (against the ensemble's noise-free run) into a secular drift (own-mean run
against the noise-free run: what a scan-law model with per-member precession parameters
absorbs) and a stochastic remainder (the member against its own mean), whose cubic-spline
attitude-model residual (analysis.attitude_model) is what limits the astrometry;
:func:`cme_case` does the same for one CME-like event.  analysis.linear_response predicts the
remainder's PSD and spline residual without a Monte Carlo.

Runners: ``runner="local"`` integrates all members at once with
symtop_gen.ensemble.integrate_many (numba prange); ``runner="dask"`` hands chunks of members to a
``dask.distributed`` client, each task integrating its members one by one with
symtop_gen.integrator.integrate -- the same compiled core on the same inputs, so the results are
bit-identical to the local runner for the same seeds.
"""
import math
from dataclasses import dataclass, field, asdict
from typing import Optional

import numba
import numpy as np

from symtop_gen.generated import instrument as GIN
from symtop_gen.generated import linear_response as GLR
from symtop_gen.generated import shield_torque as GS
from symtop_gen.generated import symtop_rhs as GR
from symtop_gen.analysis import instrument as INS
from symtop_gen.models import fields as MF
from symtop_gen.models.shield import invariants
from symtop_gen.environment.pressure import DAY, PressureSeries, RadiationField, SolarWindField
from symtop_gen.models.spacecraft import FAME, FAME_SPIN_PERIOD, FAME_SUN_ANGLE, Spacecraft

SOURCES = ("radiation", "wind", "both")


@dataclass
class FluctuationConfig:
    """Ensemble set-up (SI).  Validated by :meth:`check`."""
    n_members: int = 16
    days: float = 4.0
    seed: int = 2026
    dt_series: float = 300.0        # s, grid of the pressure series
    dt_sample: float = 20.0         # s, sampling of the solution (transits, spectra)
    star_every: int = 3             # a planted star every this many samples
    basic_angle: float = INS.FAME_BASIC_ANGLE
    spin_period: float = FAME_SPIN_PERIOD
    sun_angle: float = FAME_SUN_ANGLE
    rtol: float = 1e-10
    atol: float = 1e-12

    def check(self):
        if isinstance(self.n_members, bool) or not isinstance(self.n_members, (int, np.integer)) \
                or not 1 <= self.n_members <= 100000:
            raise ValueError(f"n_members must be an int in [1, 100000], got {self.n_members!r}")
        if not (isinstance(self.seed, (int, np.integer)) and self.seed >= 0):
            raise ValueError(f"seed must be an int >= 0, got {self.seed!r}")
        for n, v, lo, hi in (("days", self.days, 0.0, 400.0),
                             ("dt_series", self.dt_series, 0.0, 86400.0),
                             ("dt_sample", self.dt_sample, 0.0, 3600.0),
                             ("spin_period", self.spin_period, 0.0, 1e6),
                             ("sun_angle", self.sun_angle, 0.0, math.pi / 2)):
            if not (math.isfinite(float(v)) and lo < float(v) <= hi):
                raise ValueError(f"{n} must be in ({lo:g}, {hi:g}], got {v!r}")
        if not (isinstance(self.star_every, (int, np.integer)) and self.star_every >= 1):
            raise ValueError(f"star_every must be an int >= 1, got {self.star_every!r}")
        INS._check_basic(self.basic_angle)
        if self.dt_sample * 2 * math.pi / self.spin_period > math.pi / 4:
            raise ValueError("dt_sample must be < spin_period / 8 (transit finding), got "
                             f"{self.dt_sample}")
        return self


def member_seeds(seed, i):
    """(radiation seed, wind seed) of member i."""
    r = int(np.random.SeedSequence([int(seed), int(i), 0]).generate_state(1, np.uint64)[0] >> 1)
    w = int(np.random.SeedSequence([int(seed), int(i), 1]).generate_state(1, np.uint64)[0] >> 1)
    return r, w


def mean_wind_series(wind, t0, t_end, dt):
    """The noise-free wind: constant pressure ``wind.pressure_mean`` along the field's own
    aberrated direction at its mean speed (no scatter)."""
    v = wind.speed_mean
    narrow = SolarWindField(speed_p05=v * (1 - 1e-12), speed_p95=v * (1 + 1e-12),
                            direction_sigma=0.0, v_orb=wind.v_orb, mean_ion_mass=wind.mean_ion_mass,
                            use_relative_speed=wind.use_relative_speed)
    s = narrow.realize(t0, t_end, dt, 0)
    return PressureSeries(s.t0, s.dt, np.full(s.n, wind.pressure_mean), s.p_hat, wind.name,
                          {"noise_free_of": wind.params()}, 0, absorbed=True, albedo_override=0.0)


def member_fields(cfg, source, i, radiation=None, wind=None):
    """The series of member i under ``source`` (or of the noise-free run if source is None)."""
    radiation = radiation or RadiationField()
    wind = wind or SolarWindField()
    T = cfg.days * DAY
    rs, ws = member_seeds(cfg.seed, i)
    if source in ("radiation", "both"):
        rad = radiation.realize(0.0, T, cfg.dt_series, rs)
    else:
        rad = RadiationField(P_1au=radiation.P_1au, r_au=radiation.r_au, fluctuations=False,
                             aberration=radiation.aberration, v_orb=radiation.v_orb
                             ).realize(0.0, T, cfg.dt_series, 0)
    if source in ("wind", "both"):
        wnd = wind.realize(0.0, T, cfg.dt_series, ws)
    else:
        wnd = mean_wind_series(wind, 0.0, T, cfg.dt_series)
    return [rad, wnd]


def torque_coeffs(geom):
    """(k1, k0) of the fully lit shield torque P (k1 p_z + k0)(z x p_body) for one field's geom
    (generated torque_coefficients, memo eqs. 47-50)."""
    out = np.empty(2)
    GS.torque_coefficients(np.ascontiguousarray(geom, dtype=float), out)
    return float(out[0]), float(out[1])


def mean_torque_coeffs(sc, fields):
    """Summed (k1, k0) = sum_f <P_f> (k1_f, k0_f) of a list of series at their mean pressures:
    the fused torque of collinear fields (memo eqs. 47-50)."""
    k1t = k0t = 0.0
    for s in fields:
        k1, k0 = torque_coeffs(MF.field_geom(sc, s))
        P0 = float(np.mean(s.P))
        k1t += P0 * k1
        k0t += P0 * k0
    return k1t, k0t


def _symtop_params(sc, P, k1, k0):
    return np.array([sc.I_xy, sc.I_z, 0.0, 0.0, -1.0, P, k1, k0])


def steady_state(sc, theta, omega_z, k1_tot, k0_tot, dphi0):
    """The steady precession (0, theta, 0, Omega, 0, Omega_z - Omega cos theta) with
    theta'' = 0 and the axial rate Omega_z held (memo eq. 14), p_hat along the Sun line (-Z),
    P = 1 and (k1, k0) the summed coefficients: Newton on the node rate, on the generated
    rhs_symtop_z and jacobian_symtop_z, started at dphi0 (memo eq. 57 is the fast-top
    approximation of this root).  Returns (y, |theta''| left)."""
    p = _symtop_params(sc, 1.0, k1_tot, k0_tot)
    om = float(dphi0)
    out = np.empty(6)
    Jf = np.empty(36)
    c = math.cos(theta)
    for _ in range(50):
        y = np.array([0.0, theta, 0.0, om, 0.0, omega_z - om * c])
        GR.rhs_symtop_z(0.0, y, p, out)
        GLR.jacobian_symtop_z(y, p, Jf)
        J = Jf.reshape(6, 6)
        d = J[4, 3] - c * J[4, 5]
        step = out[4] / d
        om -= step
        if abs(step) <= 1e-15 * abs(om):
            break
    y = np.array([0.0, theta, 0.0, om, 0.0, omega_z - om * c])
    GR.rhs_symtop_z(0.0, y, p, out)
    return y, float(abs(out[4]))


def initial_state(sc, cfg, ref_fields=None):
    """Spin axis at the Sun angle, axial rate Omega_z = 2 pi / spin_period + Omega_57 cos theta
    (Omega_57 the closed-form rate of memo eq. 57), and the node rate of the *exact* steady
    precession under the noise-free fields' summed mean torque (:func:`steady_state`), so that
    the runs start with no free nutation beyond what the wind's aberrated direction excites
    (the memo's eq. 57 start leaves a 0.1 arcsec nutation, which the fluctuations' slow
    spin-axis wander turns into a second-order along-scan signal).  ``ref_fields``: the
    noise-free series (default :func:`member_fields` (cfg, None, 0))."""
    from symtop_gen.design import precession_rate
    if ref_fields is None:
        ref_fields = member_fields(cfg, None, 0)
    w = 2 * math.pi / cfg.spin_period
    P_rad = float(ref_fields[0].P[0])
    dphi = precession_rate(sc, cfg.sun_angle, w, np.array([0.0, 0.0, -1.0]), P_rad)
    omz = w + dphi * math.cos(cfg.sun_angle)
    k1t, k0t = mean_torque_coeffs(sc, ref_fields)
    y, _ = steady_state(sc, cfg.sun_angle, omz, k1t, k0t, dphi)
    return y


def t_eval_of(cfg):
    T = cfg.days * DAY
    n = int(round(T / cfg.dt_sample))
    return np.linspace(0.0, T, n + 1)


def _params(sc, cfg, source, members, radiation, wind):
    ps = [MF.pack_params(sc, member_fields(cfg, source, i, radiation, wind)) for i in members]
    return np.stack(ps)


def _integrate_members(sc, cfg, source, members, radiation, wind, y0, use_many):
    """Sampled solutions (len(members), 6, k) and statuses of the given members."""
    from symtop_gen.propagators.ensemble import integrate_many
    from symtop_gen.propagators.dop853 import integrate
    te = t_eval_of(cfg)
    T = te[-1]
    P = _params(sc, cfg, source, members, radiation, wind)
    if use_many:
        r = integrate_many(MF.rhs_fields, np.tile(y0, (len(members), 1)), P, T, te, cfg.rtol,
                           cfg.atol, events=MF.events_fields, n_events=3,
                           event_names=MF.EVENT_NAMES)
        return r.y, r.status
    Y = np.empty((len(members), 6, te.size))
    stt = np.empty(len(members), np.int64)
    for j in range(len(members)):
        r = integrate(MF.rhs_fields, y0, (0.0, T), P[j], cfg.rtol, cfg.atol, t_eval=te,
                      events=MF.events_fields, n_events=3, event_names=MF.EVENT_NAMES)
        Y[j] = r.y if r.y.shape[1] == te.size else np.nan
        if r.y.shape[1] < te.size:
            Y[j, :, :r.y.shape[1]] = r.y
        stt[j] = r.status
    return Y, stt


def _metrics(cfg, te, y_ref, Y):
    """attitude (N, k) rad and timing errors (N, m, 2) s, and star times (m,)."""
    N = Y.shape[0]
    att = np.empty((N, te.size))
    tim = None
    ts = None
    for j in range(N):
        att[j] = INS.attitude_angles(y_ref, Y[j])
        ts, e = INS.timing_errors(te, y_ref, Y[j], every=cfg.star_every,
                                  basic_angle=cfg.basic_angle)
        if tim is None:
            tim = np.empty((N,) + e.shape)
        tim[j] = e
    return att, tim, ts


def _dask_task(sc_dict, cfg_dict, source, members, y0):
    sc = Spacecraft(**sc_dict)
    cfg = FluctuationConfig(**cfg_dict)
    return _integrate_members(sc, cfg, source, members, None, None, y0, use_many=False)


@dataclass
class SourceStats:
    """Per-source results: time grids, per-member series, and summary statistics."""
    source: str
    t: np.ndarray                 # (k,) sample times
    attitude: np.ndarray          # (N, k) rad
    t_stars: np.ndarray           # (m,) noise-free transit times of the planted stars
    timing: np.ndarray            # (N, m, 2) s
    status: np.ndarray            # (N,)

    def rms_attitude(self):
        return float(np.sqrt(np.nanmean(self.attitude ** 2)))

    def rms_timing(self):
        return float(np.sqrt(np.nanmean(self.timing ** 2)))

    def over_time(self, q=(5, 50, 95)):
        """RMS over members and percentiles at every time: attitude (rad), timing (s)."""
        a = {"rms": np.sqrt(np.nanmean(self.attitude ** 2, axis=0))}
        tm = {"rms": np.sqrt(np.nanmean(self.timing ** 2, axis=(0, 2)))}
        for p in q:
            a[f"p{p}"] = np.nanpercentile(self.attitude, p, axis=0)
            tm[f"p{p}"] = np.nanpercentile(np.abs(self.timing), p, axis=(0, 2))
        return a, tm


@dataclass
class EnsembleReport:
    config: FluctuationConfig
    spacecraft: Spacecraft
    y0: np.ndarray
    t: np.ndarray
    y_ref: np.ndarray
    stats: dict = field(default_factory=dict)     # source -> SourceStats
    runner: str = "local"


def run(sc=FAME, cfg: Optional[FluctuationConfig] = None, sources=SOURCES, runner="local",
        client=None, chunk=None):
    """Run the ensemble for each source; see the module docstring.

    runner "local" (integrate_many) or "dask" (needs ``client``, a dask.distributed.Client;
    ``chunk`` members per task, default 1/4 of them).  Returns an :class:`EnsembleReport`."""
    from symtop_gen.propagators.ensemble import integrate_many  # noqa: F401  (fail early if missing)
    from symtop_gen.propagators.dop853 import integrate
    if not isinstance(sc, Spacecraft):
        raise ValueError(f"sc must be a symtop_gen.Spacecraft, got {type(sc).__name__}")
    cfg = (cfg or FluctuationConfig()).check()
    sources = tuple(sources)
    for s in sources:
        if s not in SOURCES:
            raise ValueError(f"sources must be among {SOURCES}, got {s!r}")
    if runner not in ("local", "dask"):
        raise ValueError(f"runner must be 'local' or 'dask', got {runner!r}")
    if runner == "dask" and client is None:
        raise ValueError("runner='dask' needs client (a dask.distributed.Client)")
    ref_fields = member_fields(cfg, None, 0)
    y0 = initial_state(sc, cfg, ref_fields)
    te = t_eval_of(cfg)
    rr = integrate(MF.rhs_fields, y0, (0.0, te[-1]), MF.pack_params(sc, ref_fields), cfg.rtol,
                   cfg.atol, t_eval=te, events=MF.events_fields, n_events=3,
                   event_names=MF.EVENT_NAMES)
    if rr.status != 0:
        raise ValueError(f"the noise-free run stopped early: {rr.message}")
    y_ref = rr.y
    rep = EnsembleReport(cfg, sc, y0, te, y_ref, runner=runner)
    members = list(range(cfg.n_members))
    for s in sources:
        if runner == "local":
            Y, stt = _integrate_members(sc, cfg, s, members, None, None, y0, use_many=True)
        else:
            ch = chunk or max(1, math.ceil(cfg.n_members / 4))
            futs = [client.submit(_dask_task, sc.as_dict(), asdict(cfg), s,
                                  members[k:k + ch], y0, pure=False)
                    for k in range(0, len(members), ch)]
            parts = client.gather(futs)
            Y = np.concatenate([p[0] for p in parts])
            stt = np.concatenate([p[1] for p in parts])
        att, tim, ts = _metrics(cfg, te, y_ref, Y)
        rep.stats[s] = SourceStats(s, te, att, ts, tim, stt)
    return rep


def spectra(series, dt, nperseg=None):
    """Welch PSD averaged over members: (f Hz, PSD (unit^2/Hz)) of rows of ``series`` (N, k)."""
    from scipy.signal import welch
    x = np.asarray(series, dtype=float)
    x = np.nan_to_num(x - np.nanmean(x, axis=1, keepdims=True))
    nper = nperseg or min(x.shape[1], 4096)
    f, p = welch(x, fs=1.0 / dt, nperseg=nper, axis=-1)
    return f, p.mean(axis=0)


def characteristic_frequencies(sc, cfg, y0):
    """(spin, nutation, precession) frequencies, Hz: psi'/2pi, the torque-free coning rate
    (generated nutation_rate at theta_L -> 0)/2pi, and the steady precession rate /2pi."""
    w = float(y0[5])
    omz = float(invariants(sc, y0)[0])             # Omega_z (memo eq. 14)
    nut = GIN.nutation_rate(0.0, omz, sc.inertia)
    return w / (2 * math.pi), nut / (2 * math.pi), abs(float(y0[3])) / (2 * math.pi)


def numeric_checks():
    """`make check` rows: the compiled multi-field RHS against a Python evaluation of
    the same series and generated torques, and a transit on a torque-free scan at known phase."""
    from symtop_gen.generated import symtop_rhs as GR
    from symtop_gen.simulation import simulate
    from symtop_gen.models.shield import torque
    from symtop_gen.environment.pressure import RadiationField, SolarWindField
    sc = FAME
    series = [RadiationField().realize(0.0, 0.2 * DAY, 300.0, 1),
              SolarWindField().realize(0.0, 0.2 * DAY, 300.0, 2)]
    p = MF.pack_params(sc, series)
    rng = np.random.default_rng(5)
    worst = 0.0
    out = np.empty(6)
    w = 2 * math.pi / FAME_SPIN_PERIOD
    for _ in range(20):
        t = rng.uniform(0, series[0].t_end)
        y = np.array([rng.uniform(-3, 3), rng.uniform(0.3, 0.9), rng.uniform(-3, 3),
                      rng.normal() * 1e-5, rng.normal() * 1e-6, w])
        MF.rhs_fields(t, y, p, out)
        K = np.zeros(3)
        for s in series:
            P, ph = s.evaluate(np.array([t]), "cubic")
            scf = sc if s.albedo_override is None else sc.replace(
                albedo_cone=0.0, albedo_top=0.0, diffuse_cone=0.0, diffuse_top=0.0)
            K += torque(scf, y[0], y[1], y[2], ph[0], float(P[0]))
        acc = np.empty(3)
        GR.accel_symtop(y, K, sc.inertia, acc)
        worst = max(worst, float(np.max(np.abs(out[3:] - acc) / np.max(np.abs(acc)))))
    # transit of a star planted where viewport 1 points at psi = 2 on a torque-free scan
    T = 2 * FAME_SPIN_PERIOD
    te = np.arange(0.0, T + 5, 10.0)
    y0 = np.array([0.4, 0.7, 0.2, 0.0, 0.0, w])
    r = simulate(sc, y0, T, np.array([0.0, 0.0, -1.0]), 0.0, t_eval=te)
    vs = INS.viewport_directions(np.array([[0.4], [0.7], [2.0], [0.0], [0.0], [w]]))[0, 0]
    t1, _ = INS.transit_times(r.t, r.y, vs)
    err = float(abs(t1[0] - 1.8 / w)) if len(t1) else math.inf
    return [("pressure fields: rhs_fields vs Python reference (max rel)", worst, 1e-11, worst < 1e-11),
            ("instrument: transit time at known scan phase (s)", err, 1e-6, err < 1e-6)]


# ---------------------------------------------------------------------------------------------
# Section 6 as an attitude analyst would do it: secular vs stochastic, what a spline absorbs
# ---------------------------------------------------------------------------------------------
DELTAS = (10.0, 20.0, 30.0, 60.0, 120.0, 300.0, 600.0, 1200.0, 1800.0, 3600.0)
EPS_NAMES = ("spin axis (about the line of nodes)", "spin axis (about node y)", "along-scan")


@dataclass
class AttitudeConfig:
    """Dense sampling for the attitude-model analysis (SI).  dt_dense <= min(deltas)/5 (Gaia's
    >= 5 samples per knot interval); rtol tight enough that the integrator's own error in the
    spin phase psi (~ rtol |psi|, |psi| ~ 450 rad/day) stays far below the residuals."""
    dt_dense: float = 2.0
    rtol: float = 1e-13
    atol: float = 1e-14
    deltas: tuple = DELTAS
    welch_nperseg: int = 2 ** 15

    def check(self):
        if not (math.isfinite(self.dt_dense) and self.dt_dense > 0):
            raise ValueError(f"dt_dense must be > 0 s, got {self.dt_dense!r}")
        if min(self.deltas) < 5 * self.dt_dense * (1 - 1e-9):
            raise ValueError(f"deltas must be >= 5 dt_dense = {5 * self.dt_dense} s "
                             f"(>= 5 samples per knot interval), got {min(self.deltas)}")
        return self


def own_mean_series(s):
    """The member's own mean of one series: constant pressure <P>, constant direction
    <P p_hat>/|<P p_hat>| (the pressure-weighted mean direction, the one the mean torque sees),
    on the same grid and with the same optics."""
    q = (s.P[:, None] * s.p_hat).mean(axis=0)
    ph = q / np.linalg.norm(q)
    return PressureSeries(s.t0, s.dt, np.full(s.n, float(s.P.mean())), np.tile(ph, (s.n, 1)),
                          s.name, {"own_mean_of": s.params, "seed": s.seed}, s.seed,
                          absorbed=s.absorbed, albedo_override=s.albedo_override)


def attitude_errors(y_ref, y):
    """(3, k): the generated attitude error (node frame of y_ref; along-scan last) between two
    sampled solutions (6, k)."""
    return _attitude_errors(np.ascontiguousarray(y_ref[:3]), np.ascontiguousarray(y[:3]))


@numba.njit(cache=True)
def _attitude_errors(a_ref, a):
    k = a_ref.shape[1]
    out = np.empty((3, k))
    buf = np.empty(3)
    ar = np.empty(3)
    ap = np.empty(3)
    for j in range(k):
        for i in range(3):
            ar[i] = a_ref[i, j]
            ap[i] = a[i, j]
        GLR.attitude_error(ar, ap, buf)
        out[0, j] = buf[0]
        out[1, j] = buf[1]
        out[2, j] = buf[2]
    return out


def _dense_run(sc, fields, y0, te, acfg):
    from symtop_gen.propagators.dop853 import integrate
    p = MF.pack_params(sc, fields)
    r = integrate(MF.rhs_fields, y0, (0.0, te[-1]), p, acfg.rtol, acfg.atol, t_eval=te,
                  events=MF.events_fields, n_events=3, event_names=MF.EVENT_NAMES)
    if r.status != 0 or r.y.shape[1] != te.size:
        raise ValueError(f"a dense run stopped early: {r.message}")
    return r.y


@dataclass
class AttitudeStats:
    """Per source: the three attitude-error series split into secular and stochastic parts.

    raw[j]        eps(perturbed vs the ensemble's noise-free run), RMS over time (N, 3)
    secular[j]    eps(member's own-mean run vs the ensemble's noise-free run), RMS (N, 3)
    stochastic[j] eps(perturbed vs the member's own-mean run), RMS (N, 3)
    resid_raw / resid_stoch (N, n_delta, 3): RMS after the cubic-spline attitude model
    secular_t (N, 3, m) the secular series on a coarse time grid t_coarse; stoch_acf_time (N,)
    the 1/e time of the stochastic along-scan remainder's autocorrelation (after removing a
    quadratic); psd_f, psd (n_f, 3): Welch PSD of the stochastic remainder, member average."""
    source: str
    raw: np.ndarray
    secular: np.ndarray
    stochastic: np.ndarray
    resid_raw: np.ndarray
    resid_stoch: np.ndarray
    t_coarse: np.ndarray
    secular_t: np.ndarray
    stoch_t: np.ndarray
    stoch_acf_time: np.ndarray
    psd_f: np.ndarray
    psd: np.ndarray


@dataclass
class AttitudeReport:
    config: FluctuationConfig
    acfg: AttitudeConfig
    deltas: np.ndarray
    stats: dict = field(default_factory=dict)
    elapsed: float = 0.0


def _acf_time(x, dt):
    """1/e time (s) of the autocorrelation of x after removing a quadratic (FFT estimate)."""
    n = x.size
    tt = np.linspace(-1, 1, n)
    x = x - np.polyval(np.polyfit(tt, x, 2), tt)
    F = np.fft.rfft(x, 2 * n)
    ac = np.fft.irfft(np.abs(F) ** 2)[:n]
    if ac[0] <= 0:
        return math.nan
    ac /= ac[0]
    below = np.nonzero(ac < math.exp(-1))[0]
    return float(below[0] * dt) if below.size else math.nan


def _attitude_member(sc, cfg, acfg, s, i, radiation, wind, y0, y_ref, te, fits, ic, nper):
    """One member of one source: (raw, sec, sto RMS (3,) each, resid_raw, resid_stoch
    (n_delta, 3), secular and stochastic series at ic (3, m), acf time, (f, psd (n_f, 3)))."""
    from scipy.signal import welch
    from symtop_gen.analysis.attitude_model import SplineFit
    if fits is None or not isinstance(fits[0], SplineFit):
        fits = [SplineFit(te, d) for d in fits]
    flds = member_fields(cfg, s, i, radiation, wind)
    own = [own_mean_series(f) for f in flds]
    y_p = _dense_run(sc, flds, y0, te, acfg)
    y_m = _dense_run(sc, own, y0, te, acfg)
    e_raw = attitude_errors(y_ref, y_p)
    e_sec = attitude_errors(y_ref, y_m)
    e_sto = attitude_errors(y_m, y_p)
    rms = [np.sqrt(np.mean(e ** 2, axis=1)) for e in (e_raw, e_sec, e_sto)]
    rr = np.empty((len(fits), 3))
    rs = np.empty((len(fits), 3))
    for k, sf in enumerate(fits):
        m = sf.interior(1)
        r = sf.residual(np.vstack([e_raw, e_sto]))
        q = np.sqrt(np.mean(r[:, m] ** 2, axis=1))
        rr[k], rs[k] = q[:3], q[3:]
    acf = _acf_time(e_sto[2], acfg.dt_dense)
    fw, pw = welch(e_sto, fs=1.0 / acfg.dt_dense, nperseg=nper, detrend="linear", axis=-1)
    return rms[0], rms[1], rms[2], rr, rs, e_sec[:, ic], e_sto[:, ic], acf, fw, pw.T


def run_attitude(sc=FAME, cfg: Optional[FluctuationConfig] = None, sources=SOURCES,
                 acfg: Optional[AttitudeConfig] = None, radiation=None, wind=None,
                 n_coarse=200, client=None):
    """For every member of every source: the perturbed run, a run with the member's own mean
    pressure and direction (:func:`own_mean_series`, every field), and the ensemble's
    noise-free run, all from the same initial state, sampled every ``acfg.dt_dense``; the
    generated attitude error between them; cubic-spline attitude-model residuals for every
    knot interval in ``acfg.deltas`` (analysis.attitude_model).  ``client``: a
    dask.distributed Client to run the members on (one task per member; the same compiled
    core on the same inputs, so the same numbers).  Returns an AttitudeReport."""
    import time as _time
    from symtop_gen.analysis.attitude_model import SplineFit
    t_start = _time.time()
    cfg = (cfg or FluctuationConfig()).check()
    acfg = (acfg or AttitudeConfig()).check()
    radiation = radiation or RadiationField()
    wind = wind or SolarWindField()
    T = cfg.days * DAY
    te = np.linspace(0.0, T, int(round(T / acfg.dt_dense)) + 1)
    ref_fields = member_fields(cfg, None, 0, radiation, wind)
    y0 = initial_state(sc, cfg, ref_fields)
    y_ref = _dense_run(sc, ref_fields, y0, te, acfg)
    deltas = np.array([d for d in acfg.deltas if d <= T / 2], float)
    ic = np.linspace(0, te.size - 1, n_coarse).astype(int)
    rep = AttitudeReport(cfg, acfg, deltas)
    N = cfg.n_members
    nper = min(acfg.welch_nperseg, te.size)
    fits = None if client is not None else [SplineFit(te, d) for d in deltas]
    for s in sources:
        if client is None:
            parts = [_attitude_member(sc, cfg, acfg, s, i, radiation, wind, y0, y_ref, te, fits,
                                      ic, nper) for i in range(N)]
        else:
            y_ref_f, te_f = client.scatter([y_ref, te], broadcast=True)
            futs = [client.submit(_attitude_member, sc, cfg, acfg, s, i, radiation, wind, y0,
                                  y_ref_f, te_f, list(deltas), ic, nper, pure=False)
                    for i in range(N)]
            parts = client.gather(futs)
        col = list(zip(*parts))
        rep.stats[s] = AttitudeStats(s, np.array(col[0]), np.array(col[1]), np.array(col[2]),
                                     np.array(col[3]), np.array(col[4]), te[ic],
                                     np.array(col[5]), np.array(col[6]), np.array(col[7]),
                                     col[8][0], np.mean(np.array(col[9]), axis=0))
    rep.elapsed = _time.time() - t_start
    return rep


def cme_case(sc=FAME, cfg: Optional[FluctuationConfig] = None, acfg=None, event=None,
             member=0, radiation=None):
    """One CME-like event (environment.pressure.CMEEvent, default: starting at 40 % of the run,
    12 h, 1000 km/s, density x 4) on member ``member``'s wind ("both" fields): the attitude
    error of the run with the event against the same member without it (same seeds), sampled
    densely, and its spline residual for every knot interval.  Returns a dict."""
    from symtop_gen.analysis.attitude_model import SplineFit
    from symtop_gen.environment.pressure import CMEEvent
    cfg = (cfg or FluctuationConfig()).check()
    acfg = (acfg or AttitudeConfig()).check()
    T = cfg.days * DAY
    ev = event or CMEEvent(t_start=0.4 * T, duration=min(12 * 3600.0, 0.3 * T))
    te = np.linspace(0.0, T, int(round(T / acfg.dt_dense)) + 1)
    w0 = SolarWindField()
    w1 = SolarWindField(events=(ev,))
    base = member_fields(cfg, "both", member, radiation, w0)
    withe = member_fields(cfg, "both", member, radiation, w1)
    y0 = initial_state(sc, cfg, member_fields(cfg, None, 0, radiation, w0))
    y_b = _dense_run(sc, base, y0, te, acfg)
    y_e = _dense_run(sc, withe, y0, te, acfg)
    e = attitude_errors(y_b, y_e)
    deltas = np.array([d for d in acfg.deltas if d <= T / 2], float)
    res = np.empty((deltas.size, 3))
    during = (te >= ev.t_start) & (te <= ev.t_start + ev.duration)
    res_during = np.empty((deltas.size, 3))
    for k, d in enumerate(deltas):
        sf = SplineFit(te, d)
        r = sf.residual(e)
        m = sf.interior(1)
        res[k] = np.sqrt(np.mean(r[:, m] ** 2, axis=1))
        res_during[k] = np.sqrt(np.mean(r[:, during & m] ** 2, axis=1))
    Pb = base[1].P
    Pe = withe[1].P
    return {"event": ev, "t": te, "eps": e, "deltas": deltas, "residual_rms": res,
            "residual_rms_during": res_during, "series_t": base[1].t, "P_wind": Pe,
            "P_wind_base": Pb, "max_eps": np.max(np.abs(e), axis=1),
            "end_eps": e[:, -1].copy()}
