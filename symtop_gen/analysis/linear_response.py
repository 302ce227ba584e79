"""Linear response of the attitude to pressure and direction fluctuations (memo section 6).

Beyond the memo.  No Monte Carlo: the derivation's variational equations
(derive/linear_response.py -> generated/linear_response.py: ``jacobian_symtop_z``,
``sensitivity_symtop``, ``attitude_error_jacobian``) about the steady precession give the
transfer functions, and the fields' own spectra give the PSDs of the attitude and along-scan
perturbations and the residual a cubic-spline attitude model leaves.

Linearisation point.  p_hat along the Sun line (-Z, momentum flowing away from the Sun), every
field at its mean pressure: the fused right-hand side with P = 1, k1 = sum_f P_f k1_f,
k0 = sum_f P_f k0_f (exact for collinear fields: the fully lit torque of each field is
P_f (k1_f p_z + k0_f)(z x p_body), memo eqs. 47-50).  The steady state keeps theta = theta_0,
theta' = 0 and the axial rate Omega_z of the run's initial state (memo eq. 14, conserved
exactly) and solves theta'' = 0 for the node rate (Newton on the generated right-hand side and
Jacobian; the memo's eq. 57 is its fast-top approximation).  There J and df/dP are constant
(J has zero phi and psi columns; proved: `make check` rows "linear response"), so

    dy' = J dy + sum_f [ b_P,f dP_f + b_1,f u_1,f + b_2,f u_2,f ],    eps = C dy,

with u_f = d(P_f p_hat_f)_transverse / P_f in the *precessing node frame* (R_z(phi(t)) of the
reference-frame components; the sensitivities rotate with the node, also proved), eps = (spin
axis about the line of nodes, spin axis about node y, along-scan) from the generated attitude
error's Jacobian.  The linearisation uses the pressure *vector* q_f = P_f p_hat_f: to first
order dP = -dq_Z and u = (dq_X, dq_Y)/P_f, which keeps the wind's 4.3 deg mean aberration in
the inputs (a fluctuation of its pressure along the tilted direction is partly a transverse
input) rather than in the linearisation point.

Input spectra (one-sided PSDs, from the field models themselves, environment/pressure.py):

* radiation: dP = P_1au delta, delta with the TSI spectrum (f^-2 between 1/week and 1/(12 h),
  f^-1.71 floor); its 20" aberration tilt (a transverse input 1e-4 of dP) is neglected;
* solar wind: P = m N V^2 exactly log-normal, ln V, ln N Gaussian with a common normalised
  autocorrelation r(tau) (the -5/3 spectrum, flat below f_corr):
  Cov P = <P>^2 (exp(s_P^2 r) - 1), s_P^2 = s_N^2 + 4 s_V^2 + 4 rho s_N s_V (exact for
  log-normals); transverse q_X = P theta_x + m N V v_orb, q_Y = P theta_y (first order in the
  flow angles and v_orb/V), Cov(P theta) = <P>^2 exp(s_P^2 r) sigma_dir^2 r,
  Cov(m N V) = <m N V>^2 (exp(s_Q^2 r) - 1), s_Q^2 = s_N^2 + s_V^2 + 2 rho s_N s_V.
  In the node frame each transverse component gets (S_X + S_Y)/2, and the cross-spectra of
  dP with the transverse inputs average out over a precession period (the node turns the
  reference X, Y into the node axes; the 1.2e-6 Hz frequency shift this causes is neglected).

Two versions of every input spectrum: ``"physical"`` (the continuous spectra, the answer for
FAME) and ``"simulated"`` (what the Monte Carlo actually applies: the series synthesised on the
dt_series grid with its FFT length -- spectral lines at k/(N dt), nothing above the grid's
Nyquist frequency -- and interpolated by Catmull-Rom, whose kernel response |H_CR(f dt)|^2 and
images are applied; the kernel is measured from the project's own interpolator).  The latter is
what the Monte Carlo comparison uses.

Undamped modes.  A rigid body has no damping: J's eigenvalues are 0 (x4: node, spin phase,
axial integral, cone) and one imaginary pair, the nutation (coning, ~I_z/I_xy x spin rate).  A
run started at rest answers an input component at frequency f with the forced response H(f) at
f *and* a free nutation at f_n of amplitude |M(f)|, M = R/(i omega - lambda) the modal part
(R = (C v)(w . b), v, w right and left eigenvectors), which never decays; near f_n the two
merge into a nutation whose amplitude random-walks (variance ~ T).  :func:`predict` takes the
exact time average over the run (see there); the spline leaves the fraction W(f Delta) of the
forced part and W(f_n Delta) of the nutation.

Spline residual: var = integral S(f) [W(f Delta) |H|^2 + W(f_n Delta) |M|^2] df (regularised
around f_n), W the time-averaged rejection of the least-squares cubic spline of a dense record
(:mod:`symtop_gen.analysis.attitude_model`).

Second order, along-scan (:func:`second_order_along_scan`, on by default in :func:`predict`).
The attitude error is the rotation vector of R_ref^T R; a slow spin-axis offset d (the node
wander against the member's own-mean run, up to minutes of arc over 20 days) composed with the
free nutation a adds (d x a)/2, whose along-scan part is comparable with the first-order
along-scan nutation (only Omega_phi sin theta / omega_n ~ 6e-4 of the spin-axis nutation).  Its
variance, (1/4) <E d_1^2 E a_2^2 + E d_2^2 E a_1^2>_t, takes the slow wander from the same
emitted equations in the time domain (:func:`slow_wander`, with the own-mean subtraction) and
the nutation's variance from the first-order prediction; ``Prediction.along_scan_total`` adds it
in quadrature.
"""
import math
from dataclasses import dataclass, field

import numpy as np

from symtop_gen.generated import linear_response as GL
from symtop_gen.analysis.fluctuations import _symtop_params as _params
from symtop_gen.analysis.fluctuations import steady_state, torque_coeffs  # noqa: F401 (re-exported)
from symtop_gen.generated import symtop_rhs as GR

OUTPUTS = ("spin_axis_1", "spin_axis_2", "along_scan")
INPUTS = ("P", "u1", "u2")


@dataclass
class FieldInput:
    """One field at the linearisation point: mean pressure, its (k1, k0), and the columns
    b_P (per N/m^2), b_1, b_2 (per rad of transverse direction, node frame)."""
    name: str
    P0: float
    k1: float
    k0: float
    b: np.ndarray = None          # (6, 3): columns P, u1, u2


@dataclass
class LinearModel:
    y_s: np.ndarray
    J: np.ndarray
    C: np.ndarray                 # (3, 6)
    fields: dict = field(default_factory=dict)
    theta_residual: float = 0.0
    modes: list = field(default_factory=list)   # (f_mode Hz, v (6,), w (6,), lam)

    def deflated(self):
        """(J_d, P_n): the Jacobian without the nutation pair, J_d = J - sum_pairs lambda v w^T,
        and the projector P_n = sum_pairs v w^T onto that pair (complex, 6 x 6)."""
        Jd = self.J.astype(complex)
        Pn = np.zeros((6, 6), complex)
        for _, v, w, lam in self.modes:
            for ll, vv, ww in ((lam, v, w), (np.conj(lam), np.conj(v), np.conj(w))):
                Jd = Jd - ll * np.outer(vv, ww)
                Pn = Pn + np.outer(vv, ww)
        return Jd, Pn

    def transfer(self, f, name):
        """H(f) (len(f), 3 outputs, 3 inputs) for field ``name``, complex, and its modal part at
        the positive-frequency nutation pole, M = (C v)(w . B)/(i omega - lambda).  H - M is
        computed without cancellation (deflation: J_d = J - sum_pairs lambda v w^T, applied to
        (I - P_n) B, plus the conjugate pole), so both stay accurate at the pole."""
        f = np.asarray(f, dtype=float)
        s = 2j * math.pi * f
        B = self.fields[name].b.astype(complex)
        Jd, Pn = self.deflated()
        Bd = (np.eye(6) - Pn) @ B
        A = s[:, None, None] * np.eye(6)[None] - Jd[None]
        X = np.linalg.solve(A, np.broadcast_to(Bd, (f.size, 6, 3)))
        Hr = np.einsum("oj,fji->foi", self.C, X)
        M = np.zeros_like(Hr)
        for fm, v, w, lam in self.modes:
            M += np.outer(self.C @ v, w @ B)[None] / (s - lam)[:, None, None]
            Hr += (np.outer(self.C @ np.conj(v), np.conj(w) @ B)[None]
                   / (s - np.conj(lam))[:, None, None])
        return Hr + M, M

    def transfer_rest(self, f, name):
        H, M = self.transfer(f, name)
        return H - M


def build(sc, theta, omega_z, dphi0, fields_mean):
    """The linear model about the steady precession.  fields_mean: [(name, P0, geom)]."""
    ks = [(n, P0) + torque_coeffs(g) for n, P0, g in fields_mean]
    k1t = sum(P0 * k1 for _, P0, k1, _ in ks)
    k0t = sum(P0 * k0 for _, P0, _, k0 in ks)
    y_s, res = steady_state(sc, theta, omega_z, k1t, k0t, dphi0)
    Jf = np.empty(36)
    GL.jacobian_symtop_z(y_s, _params(sc, 1.0, k1t, k0t), Jf)
    J = Jf.reshape(6, 6).copy()
    Cf = np.empty(9)
    GL.attitude_error_jacobian(y_s[:3].copy(), Cf)
    C = np.zeros((3, 6))
    C[:, :3] = Cf.reshape(3, 3)
    m = LinearModel(y_s, J, C, theta_residual=res)
    Bf = np.empty(36)
    for n, P0, k1, k0 in ks:
        GL.sensitivity_symtop(y_s, _params(sc, P0, k1, k0), Bf)
        Bm = Bf.reshape(6, 6)
        m.fields[n] = FieldInput(n, P0, k1, k0, np.stack([Bm[:, 0], Bm[:, 1], Bm[:, 2]], axis=1))
    lam, V = np.linalg.eig(J)
    lamT, W = np.linalg.eig(J.T)
    scale = np.max(np.abs(lam))
    for j in np.argsort(-lam.imag):
        if lam[j].imag > 1e-9 * scale:
            k = int(np.argmin(np.abs(lamT - lam[j])))
            v, w = V[:, j], W[:, k]
            w = w / (w @ v)
            m.modes.append((lam[j].imag / (2 * math.pi), v, w, lam[j]))
    return m


# ------------------------------------------------------------------------- input spectra
def _cr_response(x):
    """|H_CR(x)|, x = f dt: Fourier transform of the Catmull-Rom kernel, measured by
    interpolating a unit impulse with the project's interpolator (environment.noise)."""
    from symtop_gen.environment.noise import interp_uniform_cubic
    global _CR
    if _CR is None:
        imp = np.zeros(9)
        imp[4] = 1.0
        s = np.linspace(-2.0, 2.0, 513)
        h = np.array([interp_uniform_cubic(4.0 + si, 0.0, 1.0, imp) for si in s])
        xs = np.linspace(0.0, 40.0, 8001)
        ds = s[1] - s[0]
        w = np.full(s.size, ds)
        w[0] = w[-1] = ds / 2
        Hx = (np.cos(2 * math.pi * xs[:, None] * s[None]) * (w * h)[None]).sum(axis=1)
        _CR = (xs, Hx)
    xs, Hx = _CR
    return np.interp(np.abs(x), xs, Hx, right=0.0)


_CR = None


def _lines_to_density(lines_var, df):
    """Periodic-stationary line variances (one-sided, k = 0..N/2) -> density on k df."""
    return lines_var / df


def _fold(f, dt):
    """Frequency folded into [0, 1/(2 dt)] (the sampled sequence's spectrum is even and
    periodic with period 1/dt)."""
    fs = 1.0 / dt
    g = np.mod(f, fs)
    return np.where(g > fs / 2, fs - g, g)


def _periodic_lines(C):
    """One-sided line variances of a periodic stationary sequence with covariance C (N,)."""
    N = C.size
    X = np.fft.rfft(C).real / N
    w = X.copy()
    w[1:] *= 2.0
    if N % 2 == 0:
        w[-1] = X[-1]
    return np.maximum(w, 0.0)


def _lognormal_covs(r, wind):
    """Autocovariances (same lags as r) of P, of P theta_x (= P theta_y), of m N V v_orb."""
    mv, sv = wind.speed_lognormal
    mn, sn = wind.density_lognormal
    rho = wind.rho_ln
    sP2 = sn * sn + 4 * sv * sv + 4 * rho * sn * sv
    sQ2 = sn * sn + sv * sv + 2 * rho * sn * sv
    EP = wind.pressure_mean
    EQ = wind.mean_ion_mass * math.exp(mn + mv + 0.5 * sQ2)
    CP = EP * EP * np.expm1(sP2 * r)
    CPt = EP * EP * np.exp(sP2 * r) * wind.direction_sigma ** 2 * r
    CQ = (EQ * wind.v_orb) ** 2 * np.expm1(sQ2 * r)
    return CP, CPt, CQ


@dataclass
class InputSpectra:
    """One-sided PSDs of each field's inputs (dP in (N/m^2)^2/Hz, u1 = u2 in rad^2/Hz) as
    callables of f (Hz)."""
    funcs: dict           # field name -> (S_P(f), S_u(f))
    kind: str


def input_spectra(radiation, wind, kind="physical", n=None, dt_series=300.0):
    """Input PSDs (module docstring).  kind "simulated" needs the series length n (samples on
    the dt_series grid) to reproduce the synthesis' FFT length."""
    from symtop_gen.environment.noise import fft_length, synthesis_bin_variances
    from symtop_gen.environment.pressure import wind_log_spectrum
    wspec = wind_log_spectrum(wind.f_corr, wind.slope)
    tsi = radiation.tsi_spectrum
    P1 = radiation.P_1au
    out = {}
    if kind == "physical":
        dtf = 2.0                   # lags of 2 s, 2^20 of them: 0.25 Hz, 24 days
        N = 2 ** 20
        df = 1.0 / (N * dtf)
        fk = df * np.arange(N // 2 + 1)
        G = np.empty(fk.size)
        G[1:] = wspec(fk[1:])
        G[0] = wspec(fk[1])
        var = wspec.band_variance(0.0, math.inf)
        r = np.fft.irfft(G * df / var * (N / 2.0), N)    # autocorrelation on lags m dtf
        r = r / r[0]
        CP, CPt, CQ = _lognormal_covs(r, wind)
        SP = _periodic_lines(CP) / df
        SU = (_periodic_lines(CPt) + 0.5 * _periodic_lines(CQ)) / df / wind.pressure_mean ** 2

        def rad_P(f):
            return P1 * P1 * tsi(np.maximum(np.asarray(f, float), 1e-12))
        out[radiation.name] = (rad_P, lambda f: np.zeros(np.shape(f)))
        out[wind.name] = (lambda f: np.interp(f, fk, SP), lambda f: np.interp(f, fk, SU))
        return InputSpectra(out, kind)
    if kind != "simulated":
        raise ValueError(f"kind must be 'physical' or 'simulated', got {kind!r}")
    if n is None:
        raise ValueError("kind='simulated' needs n, the number of series samples")
    dt = float(dt_series)
    Nt = fft_length(n, dt, tsi)
    ft, vt = synthesis_bin_variances(tsi, Nt, dt)
    dft = 1.0 / (Nt * dt)
    Dt = P1 * P1 * vt / dft
    Nw = fft_length(n, dt, wspec)
    fw, vw = synthesis_bin_variances(wspec, Nw, dt)
    vw = vw / vw.sum()
    dfw = 1.0 / (Nw * dt)
    X = vw * (Nw / 2.0)
    X[0] = vw[0] * Nw
    if Nw % 2 == 0:
        X[-1] = vw[-1] * Nw
    r = np.fft.irfft(X, Nw)
    CP, CPt, CQ = _lognormal_covs(r, wind)
    DP = _periodic_lines(CP) / dfw
    DU = (_periodic_lines(CPt) + 0.5 * _periodic_lines(CQ)) / dfw / wind.pressure_mean ** 2

    def shaped(fgrid, D):
        def S(f):
            f = np.asarray(f, float)
            return np.interp(_fold(f, dt), fgrid, D) * _cr_response(f * dt) ** 2
        return S
    out[radiation.name] = (shaped(ft, Dt), lambda f: np.zeros(np.shape(f)))
    out[wind.name] = (shaped(fw, DP), shaped(fw, DU))
    return InputSpectra(out, kind)


# ------------------------------------------------------------------------- predictions
DELTAS = (10.0, 20.0, 30.0, 60.0, 120.0, 300.0, 600.0, 1200.0, 1800.0, 3600.0)


@dataclass
class Prediction:
    f: np.ndarray                     # (nf,) Hz
    psd: dict                         # source -> (nf, 3) forced PSD of eps, rad^2/Hz (NaN in the
    #                                   window around the nutation, where there is none)
    psd_full: dict                    # source -> (nf, 3) forced PSD everywhere (for plots)
    mode_var: dict                    # source -> (1, 3) time-averaged free-nutation variance
    mode_f: list                      # mode frequencies, Hz
    deltas: np.ndarray
    residual_rms: dict                # source -> (n_delta, 3) rad, first order
    model: LinearModel
    T: float
    mode_var_parts: dict = field(default_factory=dict)   # source -> (constant (3,), growing (3,))
    second_order: dict = field(default_factory=dict)     # source -> (n_delta,) rad, along-scan
    slow_wander: dict = field(default_factory=dict)      # source -> (t (n,), E d_j^2 (n, 2))
    nutation_rejection: np.ndarray = None                # (n_delta,) W(f_n Delta)

    def along_scan_total(self, s):
        """(n_delta,) rad: the along-scan spline residual with the second-order term
        (:func:`second_order_along_scan`) added in quadrature; the first-order figure where it
        was not computed."""
        r = self.residual_rms[s][:, 2]
        if s not in self.second_order:
            return r
        return np.sqrt(r ** 2 + self.second_order[s] ** 2)


def _avg_factors(dw, T):
    """Time averages over [0, T] of (1 - e^{-i dw t}) and |1 - e^{-i dw t}|^2 (dw in rad/s)."""
    x = np.asarray(dw, float) * T
    small = np.abs(x) < 1e-6
    xs = np.where(small, 1.0, x)
    A1 = 1.0 - (1.0 - np.exp(-1j * xs)) / (1j * xs)
    A2 = 2.0 - 2.0 * np.sin(xs) / xs
    A1 = np.where(small, 0.5j * x, A1)
    A2 = np.where(small, x * x / 3.0, A2)
    return A1, A2


def _channels(model, name, spec, f):
    """Per input channel i (P, u1, u2): S_i(f), H_i(f) (nf, 3 outputs), M_i(f) (modal part at
    the positive-frequency nutation pole, nf, 3)."""
    SPf, SUf = spec.funcs[name]
    H, M = model.transfer(f, name)
    S = (SPf(f), SUf(f), SUf(f))
    return [(S[i], H[:, :, i], M[:, :, i]) for i in range(3)]


def frequency_grid(T, f_mode, f_lo=1e-7, f_hi=0.25, n=6000, n_win=3001, win=60.0):
    """Log grid plus a dense linear window of +-win/(2 pi T) around the nutation frequency
    (resolves the finite-run resonance, width ~1/T).  Returns (f, in_window mask)."""
    fl = np.geomspace(f_lo, f_hi, n)
    if f_mode is None:
        return fl, np.zeros(fl.size, bool)
    hw = win / (2 * math.pi * T)
    fw = np.linspace(f_mode - hw, f_mode + hw, n_win)
    keep = (fl < fw[0]) | (fl > fw[-1])
    f = np.concatenate([fl[keep & (fl < f_mode)], fw, fl[keep & (fl > f_mode)]])
    return f, (f >= fw[0]) & (f <= fw[-1])


SOURCE_FIELDS = {"radiation": ("radiation",), "wind": ("solar_wind",),
                 "both": ("radiation", "solar_wind")}


def predict(model, spec, T, deltas=DELTAS, f=None, second_order=True):
    """Predicted PSDs and spline residual RMS (rad) of eps for the sources radiation, wind,
    both.  T: run length (s), started at rest.

    The response from rest to an input component at frequency f is the forced part H(f) at f
    plus a free nutation at f_n (the undamped pole, modal part M(f) = R/(i omega - lambda)),
    which persists.  Time-averaged over [0, T], per input channel:
    outside a window around f_n, W(f)|H|^2 (forced, at f) + W(f_n)|M|^2 (free, at f_n); inside
    it (|f - f_n| T <~ 10, where the two are not separable and their sum stays finite,
    growing ~ T: the random walk of the nutation amplitude), W(f_n) times the exact average
    |H - M|^2 + 2 Re[(H - M)* M A1] + |M|^2 A2, A1 = <1 - e^{-i dw t}>, A2 = <|1 - e^{-i dw
    t}|^2>.  Frequency integrals on a log grid plus a dense window (frequency_grid).
    ``second_order``: also add the along-scan second-order term (:func:`second_order_along_scan`)
    as ``Prediction.second_order``."""
    from symtop_gen.analysis.attitude_model import rejection
    fm = model.modes[0][0] if model.modes else None
    lam = model.modes[0][3] if model.modes else 0.0
    if f is None:
        f, win = frequency_grid(T, fm)
    else:
        f = np.asarray(f, float)
        win = np.zeros(f.size, bool)
    dw = 2 * math.pi * f - lam.imag if model.modes else np.zeros(f.size)
    A1, A2 = _avg_factors(dw, T)
    chans = {n: _channels(model, n, spec, f) for n in model.fields}
    Wd = {d: rejection(f, d) for d in deltas}
    Wn = {d: float(rejection(np.array([fm]), d)[0]) if fm else 0.0 for d in deltas}
    psd, psd_full, mode_var, res, parts = {}, {}, {}, {}, {}
    for s, names in SOURCE_FIELDS.items():
        forced = np.zeros((f.size, 3))
        free = np.zeros((f.size, 3))
        joint = np.zeros((f.size, 3))
        for n in names:
            for Si, Hi, Mi in chans[n]:
                Hr = Hi - Mi
                forced += np.abs(Hi) ** 2 * Si[:, None]
                free += np.abs(Mi) ** 2 * Si[:, None]
                joint += (np.abs(Hr) ** 2 + 2 * np.real(np.conj(Hr) * Mi * A1[:, None])
                          + np.abs(Mi) ** 2 * A2[:, None]) * Si[:, None]
        out_w = ~win
        psd_full[s] = forced
        psd[s] = np.where(out_w[:, None], forced, np.nan)
        mv = np.trapezoid(np.where(out_w[:, None], free, 0.0), f, axis=0)
        mv_win = np.trapezoid(np.where(win[:, None], joint, 0.0), f, axis=0)
        mode_var[s] = (mv + mv_win)[None]
        parts[s] = (mv, mv_win)
        rr = []
        for d in deltas:
            v = np.trapezoid(np.where(out_w[:, None], forced * Wd[d][:, None], 0.0), f, axis=0)
            v = v + Wn[d] * (mv + mv_win)
            rr.append(np.sqrt(np.maximum(v, 0.0)))
        res[s] = np.array(rr)
    pr = Prediction(f, psd, psd_full, mode_var, [fm] if fm else [], np.array(deltas, float),
                    res, model, T, mode_var_parts=parts,
                    nutation_rejection=np.array([Wn[d] for d in deltas], float))
    if second_order and model.modes:
        second_order_along_scan(pr, spec)
    return pr


def _cell_covariance(S, ds, n):
    """Covariances of the cell averages of a stationary input with one-sided PSD S(f) on n
    cells of width ds: R_m = integral S(f) sinc^2(f ds) cos(2 pi f m ds) df, m = 0..n-1, on
    the frequency grid k / (K n ds), K = 16, up to 12/ds; cos(2 pi k m / (K n)) is periodic in
    k, so the lines are folded modulo K n and summed by one FFT."""
    K = 16
    L = K * n
    k = np.arange(1, 12 * L + 1)
    f = k / (L * ds)
    w = S(f) * np.sinc(f * ds) ** 2 / (L * ds)
    folded = np.bincount(k % L, weights=w, minlength=L)
    return np.fft.fft(folded).real[:n]


def slow_wander(model, spec, T, names, n=400):
    """E d_j(t)^2 (j: the two spin-axis components) of the slow spin-axis wander of a member
    against its *own-mean* run: d(t) = C int_0^t exp(J_d (t - s)) (I - P_n) B (u(s) - <u>) ds,
    <u> the input's mean over [0, T] (the own-mean run's input), J_d the Jacobian without the
    nutation pair (the undamped mode enters the second-order term separately), summed over the
    fields ``names`` and their independent channels (P, u1, u2).  Cell averages of the inputs
    on n cells (covariances from the spectra, :func:`_cell_covariance`).  Returns (t (n,),
    (n, 2))."""
    from scipy.linalg import expm, toeplitz
    ds = T / n
    tc = (np.arange(n) + 1.0) * ds            # end of each cell
    Jd, Pn = model.deflated()
    Jd = Jd.real
    Q = (np.eye(6) - Pn).real
    # h(tau) for tau = (k + 1/2) ds: the cell midpoint rule of the convolution
    E = expm(Jd * ds)
    Eh = expm(Jd * ds / 2)
    hs = np.empty((n, 6, 6))
    cur = Eh
    for k in range(n):
        hs[k] = cur
        cur = E @ cur
    out = np.zeros((n, 2))
    idx = np.subtract.outer(np.arange(n), np.arange(n))
    low = idx >= 0
    for nm in names:
        SPf, SUf = spec.funcs[nm]
        B = Q @ model.fields[nm].b
        covs = {}
        for i, Sf in enumerate((SPf, SUf, SUf)):
            key = id(Sf)
            if key not in covs:
                R = _cell_covariance(Sf, ds, n)
                covs[key] = toeplitz(R) if np.any(R) else None
            Su = covs[key]
            if Su is None:
                continue
            g = np.einsum("jk,nkl,l->nj", model.C[:2], hs, B[:, i]) * ds      # (n, 2)
            for j in range(2):
                L = np.where(low, g[np.clip(idx, 0, n - 1), j], 0.0)
                L -= L.sum(axis=1, keepdims=True) / n       # the record mean subtracted
                out[:, j] += np.einsum("ij,ij->i", L @ Su, L)
    return tc, out


def second_order_along_scan(pred, spec, n=400):
    """The along-scan term a first-order theory leaves out, per source, added to ``pred``
    (``pred.second_order``, ``pred.slow_wander``).

    The attitude error eps is the rotation vector of R_ref^T R; a slow spin-axis offset d
    composed with the nutation a gives, to second order (Baker-Campbell-Hausdorff),
    eps = d + a + (d x a)/2, whose along-scan part (d_1 a_2 - d_2 a_1)/2 oscillates at the
    nutation frequency with the amplitude of the slow wander: the spline leaves it as it leaves
    the nutation, W(f_n Delta).  d: the member's slow wander against its own-mean run
    (:func:`slow_wander`); a: the free nutation, variance c + g t (c the part excited at the
    start, g t the random walk, from ``pred.mode_var_parts``).  With d and a independent
    (different frequency bands) the term's variance is
    (1/4) <E d_1^2 E a_2^2 + E d_2^2 E a_1^2>_t, the time average over the run."""
    T = pred.T
    per_field = {}
    for s, names in SOURCE_FIELDS.items():
        if s not in pred.mode_var_parts:
            continue
        for nm in names:                 # independent fields: their variances add
            if nm not in per_field:
                per_field[nm] = slow_wander(pred.model, spec, T, (nm,), n)
        t = per_field[names[0]][0]
        d2 = sum(per_field[nm][1] for nm in names)
        c, g = pred.mode_var_parts[s]
        a2 = c[None, :2] + (2.0 * g[None, :2] / T) * t[:, None]        # E a_k(t)^2
        v = 0.25 * np.mean(d2[:, 0] * a2[:, 1] + d2[:, 1] * a2[:, 0])
        pred.second_order[s] = np.sqrt(np.maximum(v * pred.nutation_rejection, 0.0))
        pred.slow_wander[s] = (t, d2)
    return pred


def model_for(sc, cfg, radiation=None, wind=None):
    """The linear model of a fluctuation run's configuration (analysis.fluctuations)."""
    from symtop_gen.analysis import fluctuations as FL
    from symtop_gen.environment.pressure import RadiationField, SolarWindField
    from symtop_gen.models.fields import field_geom
    from symtop_gen.models.shield import invariants
    radiation = radiation or RadiationField()
    wind = wind or SolarWindField()
    ref = FL.member_fields(cfg, None, 0, radiation, wind)
    y0 = FL.initial_state(sc, cfg, ref)
    omz = float(invariants(sc, y0)[0])
    fm = [(radiation.name, radiation.P_1au, field_geom(sc, ref[0])),
          (wind.name, wind.pressure_mean, field_geom(sc, ref[1]))]
    return build(sc, cfg.sun_angle, omz, y0[3], fm)


def predict_for(sc, cfg, kind="physical", radiation=None, wind=None, deltas=DELTAS):
    """model_for + input_spectra + predict for a fluctuation configuration."""
    from symtop_gen.environment.pressure import DAY, RadiationField, SolarWindField
    radiation = radiation or RadiationField()
    wind = wind or SolarWindField()
    m = model_for(sc, cfg, radiation, wind)
    T = cfg.days * DAY
    n = int(math.ceil(T / cfg.dt_series - 1e-9)) + 1
    spec = input_spectra(radiation, wind, kind, n=n, dt_series=cfg.dt_series)
    return predict(m, spec, T, deltas)


# ------------------------------------------------------------------------- make check rows
def numeric_checks(sympy_too=True):
    """`make check` rows: the emitted Jacobian and sensitivities against central finite
    differences of the generated rhs_symtop, and (``sympy_too``) against the SymPy expressions
    (lambdified; re-derives them, ~1 min)."""
    from symtop_gen.models.spacecraft import FAME
    rng = np.random.default_rng(11)
    k1, k0 = torque_coeffs(FAME.geom)
    worst_fd, worst_sym = 0.0, 0.0
    out_p, out_m = np.empty(6), np.empty(6)
    Jf, Bf = np.empty(36), np.empty(36)
    pts = []
    for _ in range(8):
        y = np.array([rng.uniform(-3, 3), rng.uniform(0.3, 0.9), rng.uniform(-3, 3),
                      rng.normal() * 1e-4, rng.normal() * 1e-4, 2 * math.pi / 1200])
        ph = rng.normal(size=3) * 0.1
        ph[2] = -1.0
        ph /= np.linalg.norm(ph)
        p = np.array([FAME.I_xy, FAME.I_z, ph[0], ph[1], ph[2], 4.5e-6, k1, k0])
        pts.append((y, p))
        GL.jacobian_symtop(y, p, Jf)
        GL.sensitivity_symtop(y, p, Bf)
        J, B = Jf.reshape(6, 6), Bf.reshape(6, 6)
        for j in range(6):
            h = 1e-6 * (abs(y[j]) if j >= 3 else 1.0)
            yp, ym = y.copy(), y.copy()
            yp[j] += h
            ym[j] -= h
            GR.rhs_symtop(0.0, yp, p, out_p)
            GR.rhs_symtop(0.0, ym, p, out_m)
            fd = (out_p - out_m) / (2 * h)
            sc_ = np.max(np.abs(J[3:, j])) + 1e-300
            worst_fd = max(worst_fd, float(np.max(np.abs(fd[3:] - J[3:, j])) / sc_))
        for j, pi in enumerate((5, 2, 3, 4, 6, 7)):
            h = 1e-6 * (abs(p[6]) if pi == 7 else max(1e-6, abs(p[pi])))   # k0 = 0: k1's scale
            pp, pm = p.copy(), p.copy()
            pp[pi] += h
            pm[pi] -= h
            GR.rhs_symtop(0.0, y, pp, out_p)
            GR.rhs_symtop(0.0, y, pm, out_m)
            fd = (out_p - out_m) / (2 * h)
            sc_ = np.max(np.abs(B[3:, j])) + 1e-300
            worst_fd = max(worst_fd, float(np.max(np.abs(fd[3:] - B[3:, j])) / sc_))
    fd_row = ("section 6: emitted Jacobian/sensitivities vs finite differences of rhs_symtop "
              "(max rel)", worst_fd, 1e-6, worst_fd < 1e-6)
    if not sympy_too:
        return [fd_row]
    import sympy as sp
    from symtop_gen.derive import linear_response as DL
    from symtop_gen.derive import symbols as S
    from symtop_gen.derive.codegen import PARAMS, STATE
    syms = list(STATE) + list(PARAMS)
    fJ = sp.lambdify(syms, DL.jacobian_state(), "numpy")
    fB = sp.lambdify(syms, DL.jacobian_params(), "numpy")
    del S
    for y, p in pts[:3]:
        GL.jacobian_symtop(y, p, Jf)
        GL.sensitivity_symtop(y, p, Bf)
        Js = np.array(fJ(*y, *p), float)
        Bs = np.array(fB(*y, *p), float)
        worst_sym = max(worst_sym,
                        float(np.max(np.abs(Js - Jf.reshape(6, 6))) / np.max(np.abs(Js))),
                        float(np.max(np.abs(Bs - Bf.reshape(6, 6))) / np.max(np.abs(Bs))))
    return [fd_row,
            ("section 6: emitted Jacobian/sensitivities vs the SymPy expressions (max rel)",
             worst_sym, 1e-12, worst_sym < 1e-12)]


def main(argv=None):
    """``python -m symtop_gen.analysis.linear_response [--days D] [--kind physical|simulated]``:
    the predicted spline residuals (mas) against the knot interval, FAME-like spacecraft."""
    import argparse
    import time as _time
    from symtop_gen.analysis import fluctuations as FL
    from symtop_gen.models.spacecraft import FAME
    ap = argparse.ArgumentParser(prog="python -m symtop_gen.analysis.linear_response")
    ap.add_argument("--days", type=float, default=4.0, help="run length (the nutation grows)")
    ap.add_argument("--kind", choices=("physical", "simulated"), default="physical")
    a = ap.parse_args(argv)
    if not 0 < a.days <= 400:
        raise SystemExit(f"--days must be in (0, 400], got {a.days}")
    cfg = FL.FluctuationConfig(days=a.days)
    t0 = _time.process_time()
    pr = predict_for(FAME, cfg, a.kind)
    dt = _time.process_time() - t0
    mas = math.degrees(1) * 3.6e6
    print(f"linear response ({a.kind} spectra, {a.days:g} days, {dt:.2f} s CPU): RMS residual "
          "after a cubic-spline attitude model, mas (along: first order with the second-order "
          "term added in quadrature; 2nd: that term alone)")
    print("Delta (s)      " + "".join(f"{d:>10g}" for d in pr.deltas))
    for s in SOURCE_FIELDS:
        print(f"{s:9s} along" + "".join(f"{x:10.3g}" for x in pr.along_scan_total(s) * mas))
        print(f"{s:9s} 2nd  " + "".join(f"{x:10.3g}" for x in pr.second_order[s] * mas))
        ax = np.hypot(pr.residual_rms[s][:, 0], pr.residual_rms[s][:, 1]) * mas
        print(f"{s:9s} axis " + "".join(f"{x:10.3g}" for x in ax))
    return 0


if __name__ == "__main__":
    import sys
    sys.exit(main())
