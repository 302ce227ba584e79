"""The exact solution of the memo's model with p_hat fixed: ``exact_motion(sc, y0, p_hat, P)``.

Beyond the memo.  The derivation is derive/exact.py (summary in docs/background/exact_solution.md):

* every shield torque is K = -V'(u) (z_hat x p_hat), u = z_hat . p_hat, so with p_hat fixed the
  model is a generalised Lagrange top with the integrals Omega_z, L_p = L . p_hat and
  E = T + V(u) (proved in `make check`);
* in the pole frame (reference Z along p_hat) c = cos(theta) = u obeys (dc/dt)^2 = f(c); fully
  lit, V(u) = -P (k1 u^2/2 + k0 u) and f is a quartic, emitted about the initial state as
  f(c0 + x) = sum a_i x^i (generated/exact.py quartic_coefficients);
* f = (x - x1)(x2 - x) g(x) with the bracketing roots x1 <= 0 <= x2 found as the quadratic
  factor (Bairstow's Newton iteration on (s, p) = (x1 + x2, x1 x2), well conditioned even when
  x1 -> x2, steady precession); then y = 1/(x - x1) and the standard cubic reductions give
  c(t) in Jacobi functions (three real roots: sn^2, one real root: cn; see derive/exact.py);
* phi' = (L_p/I_xy - (I_z/I_xy) Omega_z c)/(1 - c^2), psi' = Omega_z - c phi' are rational in
  sn^2 (cn): phi, psi are elliptic integrals of the third kind.  They are evaluated as the
  exact mean rate times t plus a periodic part, both from the Fourier series in u of the
  integrands (analytic and periodic in u: the trapezoidal rule on N points is exact to
  round-off once N exceeds the decay of the series; N is doubled until the tail is < 1e-16).
  The three-real-roots case also has the closed form with Carlson's R_J
  (``ExactMotion.closed_form_rates``), a cross-check.
* partly lit (the whole nutation beyond alpha, top lit): V(u) is not a polynomial; f(c) from the
  same integrals with V(c0) - V(c) = int k du by Gauss-Legendre in w = sqrt(u - u_b) (the torque's
  (u - u_b)^(3/2) term made smooth), turning points by Brent's method, and the substitution
  x = x1 + D (1 - cos chi)/2 removing the square-root end-point singularities: dt/dchi,
  phi' dt/dchi, psi' dt/dchi are even, analytic and periodic in chi, so their cosine series from
  the trapezoidal rule give the period and mean rates exactly and t(chi), phi(chi), psi(chi) to
  round-off; chi(t) by Newton per sample.
* a nutation crossing alpha (_init_crossing): the torque is only C^1 at u_b, so one Fourier series
  would converge algebraically; instead half a period is split at chi_b into a fully lit
  Chebyshev piece in chi and a partly lit piece in s, chi = chi_b + (pi - chi_b) s^2 (analytic:
  (u - u_b)^(3/2) -> s^3), integrated exactly as Chebyshev antiderivatives.

Time: t = n T + tau (T the nutation period); phi = phi0 + n Delta_phi + W_phi tau + periodic,
with n Delta_phi formed exactly (Dekker's two-product) and added with a compensated sum, so the
error does not grow with t beyond the round-off of t itself.

The compiled elliptic functions: Jacobi sn, cn, dn by the descending Landen / AGM scheme
(Cephes ellpj), Carlson's R_F, R_C, R_J by duplication (Carlson 1995); tested against
scipy.special and mpmath (tests/test_exact.py).
"""
import math

import numba
import numpy as np

from symtop_gen.generated import exact as GE
from symtop_gen.generated import partly_lit as GPL
from symtop_gen.generated import shield_torque as GS
from symtop_gen.models.shape import HEADER as _SHAPE_HEADER
from symtop_gen.models.shape import PIECE_STRIDE as _SHAPE_PIECE
from symtop_gen.models.shape import k_of_u as _shape_k
from symtop_gen.models.pole_frame import N_BRANCH, branch_table
from symtop_gen.models.pole_frame import rotation_to_pole as _rotation_to_pole
from symtop_gen.models.pole_frame import state_to_pole
from symtop_gen.models.pole_frame import to_reference as _to_reference_m
from symtop_gen.models.shield import _check_sc
from symtop_gen.models.spacecraft import check_pressure, check_state, check_unit_vector

MACHEP = 1.11022302462515654042e-16


# ---------------------------------------------------------------------------- elliptic functions
@numba.njit(cache=True)
def ellpj(u, m):
    """Jacobi elliptic functions (sn, cn, dn, am) of u, parameter m in [0, 1]: descending
    Landen transformation / arithmetic-geometric mean (Cephes ellpj)."""
    if m < 1e-9:
        t = math.sin(u)
        b = math.cos(u)
        ai = 0.25 * m * (u - t * b)
        return t - ai * b, b + ai * t, 1.0 - 0.5 * m * t * t, u - ai
    if m >= 0.9999999999:
        ai = 0.25 * (1.0 - m)
        b = math.cosh(u)
        t = math.tanh(u)
        phi = 1.0 / b
        twon = b * math.sinh(u)
        sn = t + ai * (twon - u) / (b * b)
        ph = 2.0 * math.atan(math.exp(u)) - math.pi / 2 + ai * (twon - u) / b
        ai *= t * phi
        return sn, phi - ai * (twon - u), phi + ai * (twon + u), ph
    a = np.empty(10)
    cc = np.empty(10)
    a[0] = 1.0
    b = math.sqrt(1.0 - m)
    cc[0] = math.sqrt(m)
    twon = 1.0
    i = 0
    while abs(cc[i] / a[i]) > MACHEP and i < 8:
        ai = a[i]
        i += 1
        cc[i] = (ai - b) / 2.0
        t = math.sqrt(ai * b)
        a[i] = (ai + b) / 2.0
        b = t
        twon *= 2.0
    phi = twon * a[i] * u
    b = phi
    while i > 0:
        t = cc[i] * math.sin(phi) / a[i]
        b = phi
        phi = (math.asin(t) + phi) / 2.0
        i -= 1
    t = math.cos(phi)
    sn = math.sin(phi)
    if m < 0.9:      # dn = sqrt(1 - m sn^2): no cancellation where cn -> 0
        return sn, t, math.sqrt(1.0 - m * sn * sn), phi
    return sn, t, t / math.cos(phi - b), phi


@numba.njit(cache=True)
def carlson_rf(x, y, z):
    """Carlson's R_F(x, y, z) = 1/2 int_0^inf dt / sqrt((t+x)(t+y)(t+z)), x, y, z >= 0, at most
    one zero (duplication, Carlson 1995)."""
    for _ in range(100):
        sx, sy, sz = math.sqrt(x), math.sqrt(y), math.sqrt(z)
        lam = sx * (sy + sz) + sy * sz
        x, y, z = 0.25 * (x + lam), 0.25 * (y + lam), 0.25 * (z + lam)
        mu = (x + y + z) / 3.0
        dx, dy, dz = 1.0 - x / mu, 1.0 - y / mu, 1.0 - z / mu
        if max(abs(dx), abs(dy), abs(dz)) < 1e-4:
            break
    e2 = dx * dy - dz * dz
    e3 = dx * dy * dz
    return (1.0 + (e2 / 24.0 - 0.1 - 3.0 * e3 / 44.0) * e2 + e3 / 14.0) / math.sqrt(mu)


@numba.njit(cache=True)
def carlson_rc(x, y):
    """Carlson's R_C(x, y) = R_F(x, y, y), y > 0."""
    for _ in range(100):
        lam = 2.0 * math.sqrt(x) * math.sqrt(y) + y
        x, y = 0.25 * (x + lam), 0.25 * (y + lam)
        mu = (x + 2.0 * y) / 3.0
        s = (y - mu) / mu
        if abs(s) < 1e-4:
            break
    return (1.0 + s * s * (0.3 + s * (1.0 / 7.0 + s * (0.375 + s * 9.0 / 22.0)))) / math.sqrt(mu)


@numba.njit(cache=True)
def carlson_rj(x, y, z, p):
    """Carlson's R_J(x, y, z, p) = 3/2 int_0^inf dt / ((t+p) sqrt((t+x)(t+y)(t+z))), p > 0
    (duplication, Carlson 1995)."""
    s = 0.0
    fac = 1.0
    for _ in range(100):
        sx, sy, sz = math.sqrt(x), math.sqrt(y), math.sqrt(z)
        lam = sx * (sy + sz) + sy * sz
        alpha = (p * (sx + sy + sz) + sx * sy * sz) ** 2
        beta = p * (p + lam) ** 2
        s += fac * carlson_rc(alpha, beta)
        fac *= 0.25
        x, y, z, p = 0.25 * (x + lam), 0.25 * (y + lam), 0.25 * (z + lam), 0.25 * (p + lam)
        mu = (x + y + z + 2.0 * p) / 5.0
        dx, dy, dz, dp = 1.0 - x / mu, 1.0 - y / mu, 1.0 - z / mu, 1.0 - p / mu
        if max(abs(dx), abs(dy), abs(dz), abs(dp)) < 1e-4:
            break
    ea = dx * (dy + dz) + dy * dz
    eb = dx * dy * dz
    ec = dp * dp
    ed = ea - 3.0 * ec
    ee = eb + 2.0 * dp * (ea - ec)
    # Carlson's series: 1 + ed(-C1 + C5 ed - C6 ee) + eb(C7 + dp(-C8 + dp C4))
    #                   + dp ea (C2 - dp C3) - C2 dp ec
    c1, c2, c3, c4 = 3.0 / 14.0, 1.0 / 3.0, 3.0 / 22.0, 3.0 / 26.0
    c5, c6, c7, c8 = 0.75 * c3, 1.5 * c4, 0.5 * c2, 2.0 * c3
    sm = (1.0 + ed * (-c1 + c5 * ed - c6 * ee) + eb * (c7 + dp * (-c8 + dp * c4))
          + dp * ea * (c2 - dp * c3) - c2 * dp * ec)
    return 3.0 * s + fac * sm / (mu * math.sqrt(mu))


@numba.njit(cache=True)
def ellipk(m):
    """Complete elliptic integral of the first kind K(m) = R_F(0, 1 - m, 1)."""
    return carlson_rf(0.0, 1.0 - m, 1.0)


@numba.njit(cache=True)
def ellipf(phi, m):
    """Incomplete F(phi | m) for phi in [0, pi]: sin(phi) R_F(cos^2, 1 - m sin^2, 1), reflected
    about pi/2."""
    if phi > math.pi / 2:
        return 2.0 * ellipk(m) - ellipf(math.pi - phi, m)
    s = math.sin(phi)
    c = math.cos(phi)
    return s * carlson_rf(c * c, 1.0 - m * s * s, 1.0)


@numba.njit(cache=True)
def ellippi(n, m):
    """Complete Pi(n | m) = K(m) + n/3 R_J(0, 1 - m, 1, 1 - n), n < 1."""
    return ellipk(m) + n / 3.0 * carlson_rj(0.0, 1.0 - m, 1.0, 1.0 - n)


# ---------------------------------------------------------------------------- c(u)
# pr layout (float64 vector built by ExactMotion)
(I_CASE, I_M, I_NU, I_U0, I_PU, I_T, I_X1, I_D, I_Z3, I_C0, I_S0SQ, I_PHI0, I_PSI0, I_WPHI,
 I_WPSI, I_DPHI, I_DPSI, I_PP0, I_PS0, I_LAM, I_MU, I_W3, I_SPHI, I_STH, I_OPHI, I_OTH, I_OPSI,
 I_GEN, I_M0) = range(29)
I_REF0 = I_M0 + 9          # the branch table of the general mapping (pole_frame.branch_table)
I_AGM = I_REF0 + N_BRANCH         # n, 2^n a_n, m_n, then c_i / a_i, i = 1..n (agm_table)
N_PR = I_AGM + 3 + 9


def agm_table(m):
    """The descending Landen / AGM sequence of parameter m (Cephes ellpj's forward sweep),
    stopped as soon as the parameter m_n = (c_n/a_n)^2 is below 1e-9, where the amplitude is
    v - m_n (v - sin v cos v)/4 to O(m_n^2) < 1e-18: (n, 2^n a_n, m_n, [c_i / a_i, i = 1..n]) --
    constant for a motion, so computed once."""
    a, b, c = 1.0, math.sqrt(1.0 - m), math.sqrt(m)
    ratios = []
    twon = 1.0
    while (c / a) ** 2 >= 1e-9 and len(ratios) < 8:
        ai = a
        c = (ai - b) / 2.0
        t = math.sqrt(ai * b)
        a = (ai + b) / 2.0
        b = t
        twon *= 2.0
        ratios.append(c / a)
    return len(ratios), twon * a, (c / a) ** 2, ratios


@numba.njit(cache=True)
def ellpj_pre(u, m, pr):
    """(sn, cn, dn) of u with the AGM of m precomputed in pr[I_AGM:] (agm_table): the
    amplitude at the last level from the small-parameter expansion, then ellpj's backward
    sweep phi_{i-1} = (asin((c_i/a_i) sin phi_i) + phi_i)/2; no allocation, n + 4 libm calls."""
    n = int(pr[I_AGM])
    mn = pr[I_AGM + 2]
    v = pr[I_AGM + 1] * u
    sv = math.sin(v)
    cv = math.cos(v)
    ai = 0.25 * mn * (v - sv * cv)
    if n == 0:
        return sv - ai * cv, cv + ai * sv, 1.0 - 0.5 * m * sv * sv
    phi = v - ai
    sphi = sv - ai * cv                        # sin(v - ai) to O(ai^2)
    b = phi
    for i in range(n, 0, -1):
        if i < n:
            sphi = math.sin(phi)
        t = pr[I_AGM + 2 + i] * sphi
        b = phi
        # asin(t) = t (1 + t^2/6 + ...): exact in double precision for |t| < 1e-8
        phi = ((math.asin(t) if abs(t) > 1e-8 else t) + phi) / 2.0
    sn = math.sin(phi)
    cn = math.cos(phi)
    if m < 0.9:
        return sn, cn, math.sqrt(1.0 - m * sn * sn)
    return sn, cn, cn / math.cos(phi - b)

@numba.njit(cache=True)
def x_of_u(u, pr):
    """(x = c - c0, dx/du) on the exact orbit at Jacobi argument u."""
    m = pr[I_M]
    D = pr[I_D]
    if m >= 0.9999999999:
        sn, cn, dn, _ = ellpj(u, m)
    else:
        sn, cn, dn = ellpj_pre(u, m, pr)
    if pr[I_CASE] == 0.0:                     # three real roots of the cubic: sn^2
        z3 = pr[I_Z3]
        den = 1.0 - z3 * cn * cn
        return pr[I_X1] + D * sn * sn / den, 2.0 * D * sn * cn * dn * (1.0 - z3) / (den * den)
    rho = pr[I_Z3]                             # one real root: cn
    den = (1.0 - cn) + rho * (1.0 + cn)
    return pr[I_X1] + D * (1.0 - cn) / den, 2.0 * rho * D * sn * dn / (den * den)


@numba.njit(cache=True)
def rates_at_x(x, pr):
    """(phi', psi') at c = c0 + x (pole frame): phi' = (L_p/I_xy - (I_z/I_xy) Omega_z c)/(1-c^2),
    numerator phi0' s0^2 - mu x and 1 - c^2 = s0^2 - 2 c0 x - x^2 (no cancellation)."""
    c0 = pr[I_C0]
    one_m_c2 = pr[I_S0SQ] - 2.0 * c0 * x - x * x
    dphi = (pr[I_LAM] - pr[I_MU] * x) / one_m_c2
    return dphi, pr[I_W3] - (c0 + x) * dphi


@numba.njit(cache=True)
def sine_series(b, th):
    """sum_{k=1}^{len(b)} b[k-1] sin(k th) (Clenshaw)."""
    return sine_series_cs(b, 2.0 * math.cos(th), math.sin(th))


@numba.njit(cache=True)
def sine_series_cs(b, c2, s):
    """sine_series with c2 = 2 cos(th), s = sin(th) given (shared between series)."""
    y1 = 0.0
    y2 = 0.0
    for k in range(b.size - 1, -1, -1):
        y0 = b[k] + c2 * y1 - y2
        y2 = y1
        y1 = y0
    return y1 * s


@numba.njit(cache=True)
def _two_prod(a, b):
    """a*b = p + e exactly (Dekker)."""
    p = a * b
    sp_ = 134217729.0
    ah = a * sp_
    ah = ah - (ah - a)
    al = a - ah
    bh = b * sp_
    bh = bh - (bh - b)
    bl = b - bh
    e = ((ah * bh - p) + ah * bl + al * bh) + al * bl
    return p, e


@numba.njit(cache=True)
def _secular(a0, n, d, lin, per):
    """a0 + n d + lin + per, with n d exact and the sum compensated (Kahan-Babuska)."""
    p, e = _two_prod(n, d)
    s = a0 + p
    bb = s - a0
    err = (a0 - (s - bb)) + (p - bb)
    t = s + lin
    bb = t - s
    err += (s - (t - bb)) + (lin - bb)
    s = t + per
    bb = s - t
    err += (t - (s - bb)) + (per - bb)
    return s + (err + e)


@numba.njit(cache=True)
def exact_kernel(t, pr, bphi, bpsi, out):
    """The exact state at times t (s): out[:, j] = (phi, theta, psi, phi', theta', psi') in the
    caller's reference frame.  Pure function of (pr, bphi, bpsi), O(len(bphi)) per sample."""
    T = pr[I_T]
    nu = pr[I_NU]
    Pu = pr[I_PU]
    om = 2.0 * math.pi / Pu
    for j in range(t.size):
        tj = t[j]
        n = math.floor(tj / T)
        tau = tj - n * T
        if tau < 0.0:
            tau = 0.0
        u = pr[I_U0] + nu * tau
        if u >= Pu:
            u -= Pu
        x, dxdu = x_of_u(u, pr)
        dphi, dpsi = rates_at_x(x, pr)
        c = pr[I_C0] + x
        s2 = pr[I_S0SQ] - 2.0 * pr[I_C0] * x - x * x
        s = math.sqrt(s2)
        th = math.atan2(s, c)
        dth = -dxdu * nu / s
        c2 = 2.0 * math.cos(om * u)
        sw = math.sin(om * u)
        perphi = sine_series_cs(bphi, c2, sw) - pr[I_PP0]
        perpsi = sine_series_cs(bpsi, c2, sw) - pr[I_PS0]
        ph = _secular(pr[I_PHI0], n, pr[I_DPHI], pr[I_WPHI] * tau, perphi)
        ps = _secular(pr[I_PSI0], n, pr[I_DPSI], pr[I_WPSI] * tau, perpsi)
        if pr[I_GEN] == 0.0:                   # p_hat along +-Z: a linear map of the angles
            out[0, j] = pr[I_SPHI] * ph + pr[I_OPHI]
            out[1, j] = pr[I_STH] * th + pr[I_OTH]
            out[2, j] = ps + pr[I_OPSI]
            out[3, j] = pr[I_SPHI] * dphi
            out[4, j] = pr[I_STH] * dth
            out[5, j] = dpsi
        else:
            _to_reference(ph, th, ps, dphi, dth, dpsi, pr, out, j)


@numba.njit(cache=True)
def _to_reference(ph, th, ps, dph, dth, dps, pr, out, j):
    """Pole-frame Euler angles and rates -> reference frame (general p_hat): R_ref = R_pole M,
    rates through the body angular velocity (memo eq. 14).  phi, psi on the continuous branch
    of the start state (pole_frame.reference_branch with the table in pr)."""
    _to_reference_m(ph, th, ps, dph, dth, dps, pr[I_M0:I_M0 + 9],
                    pr[I_REF0:I_REF0 + N_BRANCH], out, j)


@numba.njit(cache=True)
def _sample_rates(pr, n):
    """phi', psi', c on n equispaced points of one period in u (the Fourier sampling)."""
    Pu = pr[I_PU]
    hp = np.empty(n)
    hs = np.empty(n)
    for j in range(n):
        x, _ = x_of_u(j * Pu / n, pr)
        hp[j], hs[j] = rates_at_x(x, pr)
    return hp, hs



# ---------------------------------------------------------------------------- partly lit
# V is no longer a polynomial: c(t) is represented through chi, x = x1 + D (1 - cos chi)/2, with
# dt = h(chi) dchi, h = 1/sqrt(g), g = f/((x - x1)(x2 - x)) (the square-root end-point
# singularities removed by the substitution); h, phi' h, psi' h are even, analytic and periodic
# in chi: cosine series from the trapezoidal rule.  pq layout:
(J_T, J_X1, J_D, J_C0, J_S0SQ, J_CHI0, J_HBAR, J_TCHI0, J_PHI0, J_PSI0, J_FBAR, J_GBAR, J_DPHI,
 J_DPSI, J_SF0, J_SG0, J_LAM, J_MU, J_W3, J_SPHI, J_STH, J_OPHI, J_OTH, J_OPSI, J_GEN, J_M0) = range(26)
J_REF0 = J_M0 + 9
N_PQ = J_REF0 + N_BRANCH
GAUSS_X, GAUSS_W = np.polynomial.legendre.leggauss(24)


@numba.njit(cache=True)
def k_of_u(u, geom, P, k1, k0):
    """The torque scalar k(u) of K = k (z x p_body) (N m): fully lit P (k1 u + k0) (memo eqs.
    47, 49), partly lit the generated lit-arc closed form (torque_total_any).  With k1 = NaN,
    geom is an axisymmetric shape's packed k_params() and k = P k_shape(u) (models.shape)."""
    if k1 != k1:
        return P * _shape_k(u, geom)
    if u <= -math.cos(geom[3]):
        return P * (k1 * u + k0)
    q = math.sqrt(max(1.0 - u * u, 0.0))
    pb = np.array([q, 0.0, u])
    out = np.empty(3)
    GPL.torque_total_any(pb, geom, P, out)
    return out[1] / q


@numba.njit(cache=True)
def _shape_delta_v(c0, x, q, P, gx, gw):
    """int_{c0}^{c0+x} P k du (J) for the packed shape q: Gauss-Legendre on each piece between
    its breakpoints (q's piece ends) in t, u = a + (b - a)(1 - cos t)/2, which makes the
    (|u| - u_b)^(3/2) terms at the breakpoints smooth; one piece: b - a = x as given (no
    cancellation)."""
    a, b = c0, c0 + x
    sgn = 1.0
    if b < a:
        a, b = b, a
        sgn = -1.0
    tot = 0.0
    lo = a
    n = int(q[3])
    for j in range(n + 1):
        hi = b if j == n else min(b, q[_SHAPE_HEADER + _SHAPE_PIECE * j])
        if hi <= lo:
            continue
        d = hi - lo
        if lo == a and hi == b:
            d = x if sgn > 0 else -x
        acc = 0.0
        for i in range(gx.size):
            t = math.pi * (gx[i] + 1.0) / 2.0
            uu = min(max(lo + d * (1.0 - math.cos(t)) / 2.0, lo), hi)
            acc += gw[i] * _shape_k(uu, q) * math.sin(t)
        tot += P * acc * d * math.pi / 4.0
        lo = hi
        if lo >= b:
            break
    return sgn * tot


@numba.njit(cache=True)
def _int_partly(w0, dw, geom, P, k1, k0, gx, gw):
    """int k du over u = u_b + w^2, w in [w0, w0 + dw] (du = 2 w dw; k ~ (u - u_b)^(3/2) is
    smooth in w): 24-point Gauss-Legendre.  dw is passed, not w1 - w0 (no cancellation)."""
    ub = -math.cos(geom[3])
    acc = 0.0
    for i in range(gx.size):
        w = w0 + dw * (gx[i] + 1.0) / 2.0
        acc += gw[i] * k_of_u(ub + w * w, geom, P, k1, k0) * 2.0 * w
    return acc * dw / 2.0


@numba.njit(cache=True)
def delta_v(c0, x, geom, P, k1, k0, gx, gw):
    """V(c0) - V(c0 + x) = int_{c0}^{c0+x} k du (J), without cancellation: polynomial on the
    fully lit side, Gauss in w = sqrt(u - u_b) on the partly lit side."""
    if k1 != k1:
        return _shape_delta_v(c0, x, geom, P, gx, gw)
    ub = -math.cos(geom[3])
    a, b = c0, c0 + x
    sgn = 1.0
    if b < a:
        a, b = b, a
        sgn = -1.0
    tot = 0.0
    if a < ub:
        hi = min(b, ub)
        d = (x if sgn > 0 else -x) if hi == b else hi - a
        tot += P * d * (k1 * (hi + a) / 2.0 + k0)
    if b > ub:
        lo = max(a, ub)
        w0 = math.sqrt(lo - ub)
        wb = math.sqrt(b - ub)
        d = (x if sgn > 0 else -x) if lo == a else b - lo
        tot += _int_partly(w0, d / (wb + w0) if wb + w0 > 0 else 0.0, geom, P, k1, k0, gx, gw)
    return sgn * tot


@numba.njit(cache=True)
def f_general(x, st, inertia, geom, kk, gx, gw):
    """(f(c0 + x), f'(c0 + x)) for any V (derive/exact.py's f(c) with the constant part
    s0^2 A0 - (phi0' s0^2)^2 = s0^2 theta0'^2 cancelled exactly); st = (c0, s0, theta0', phi0',
    Omega_z)."""
    c0, s0, dth0, dph0, w3 = st[0], st[1], st[2], st[3], st[4]
    I1, I3 = inertia[0], inertia[1]
    P, k1, k0 = kk[0], kk[1], kk[2]
    mu = I3 * w3 / I1
    A0 = dth0 * dth0 + dph0 * dph0 * s0 * s0
    W = 2.0 * delta_v(c0, x, geom, P, k1, k0, gx, gw) / I1
    Wp = 2.0 * k_of_u(c0 + x, geom, P, k1, k0) / I1
    s2 = s0 * s0
    f = (s2 * dth0 * dth0 + s2 * W - (2.0 * c0 * x + x * x) * (A0 + W)
         + 2.0 * dph0 * s2 * mu * x - mu * mu * x * x)
    fp = s2 * Wp - (2.0 * c0 + 2.0 * x) * (A0 + W) - (2.0 * c0 * x + x * x) * Wp \
        + 2.0 * dph0 * s2 * mu - 2.0 * mu * mu * x
    return f, fp


@numba.njit(cache=True)
def g_of_x(x, x1, x2, st, inertia, geom, kk, gx, gw):
    """g(x) = f/((x - x1)(x2 - x)) without the round-off amplification next to the turning
    points: with r the nearer turning point (f(r) = 0), f(x) = (x - r) S(x, r) and
    S = s0^2 M - (2 c0 + x + r)(A0 + W(x)) - (2 c0 r + r^2) M + 2 phi0' s0^2 mu - mu^2 (x + r),
    M = (W(x) - W(r))/(x - r) = (2/I_xy) mean of k over [c0 + r, c0 + x] (a direct quadrature)."""
    c0, s0, dth0, dph0, w3 = st[0], st[1], st[2], st[3], st[4]
    I1, I3 = inertia[0], inertia[1]
    P, k1, k0 = kk[0], kk[1], kk[2]
    mu = I3 * w3 / I1
    A0 = dth0 * dth0 + dph0 * dph0 * s0 * s0
    s2 = s0 * s0
    r = x1 if (x - x1) <= (x2 - x) else x2
    if x == r:
        M = 2.0 * k_of_u(c0 + r, geom, P, k1, k0) / I1
    else:
        M = 2.0 * delta_v(c0 + r, x - r, geom, P, k1, k0, gx, gw) / (I1 * (x - r))
    W = 2.0 * delta_v(c0, x, geom, P, k1, k0, gx, gw) / I1
    S = (s2 * M - (2.0 * c0 + x + r) * (A0 + W) - (2.0 * c0 * r + r * r) * M
         + 2.0 * dph0 * s2 * mu - mu * mu * (x + r))
    if r == x1:
        return S / (x2 - x)
    return -S / (x - x1)


@numba.njit(cache=True)
def cos_series_cs(a, c2, cs, ss):
    """sum_{k=1}^{len(a)} a[k-1] cos(k th) with c2 = 2 cos th, cs = cos th (Clenshaw)."""
    y1 = 0.0
    y2 = 0.0
    for k in range(a.size - 1, -1, -1):
        y0 = a[k] + c2 * y1 - y2
        y2 = y1
        y1 = y0
    return y1 * cs - y2


@numba.njit(cache=True)
def chi_kernel(t, pq, ah, bt, bf, bg, out):
    """The partly lit exact state at times t: chi from t(chi) = tbar chi + sum bt_k sin(k chi)
    by Newton (dt/dchi = h = hbar + sum ah_k cos(k chi)), then x(chi), and phi, psi from their
    chi-series; secular parts carried as in exact_kernel."""
    T = pq[J_T]
    hbar = pq[J_HBAR]
    for j in range(t.size):
        tj = t[j]
        n = math.floor(tj / T)
        tau = tj - n * T
        if tau < 0.0:
            tau = 0.0
        target = pq[J_TCHI0] + tau
        chi = pq[J_CHI0] + tau / hbar
        for _ in range(60):
            cs, sn_ = math.cos(chi), math.sin(chi)
            c2 = 2.0 * cs
            tc = hbar * chi + sine_series_cs(bt, c2, sn_)
            h = hbar + cos_series_cs(ah, c2, cs, sn_)
            d = (tc - target) / h
            chi -= d
            if abs(d) <= 1e-15 * (1.0 + abs(chi)):
                break
        cs, sn_ = math.cos(chi), math.sin(chi)
        c2 = 2.0 * cs
        h = hbar + cos_series_cs(ah, c2, cs, sn_)
        D = pq[J_D]
        x = pq[J_X1] + D * (1.0 - cs) / 2.0
        dxdt = D * sn_ / (2.0 * h)
        c0 = pq[J_C0]
        s2 = pq[J_S0SQ] - 2.0 * c0 * x - x * x
        dphi = (pq[J_LAM] - pq[J_MU] * x) / s2
        dpsi = pq[J_W3] - (c0 + x) * dphi
        s = math.sqrt(s2)
        th = math.atan2(s, c0 + x)
        dth = -dxdt / s
        dchi = chi - pq[J_CHI0]
        perphi = sine_series_cs(bf, c2, sn_) - pq[J_SF0]
        perpsi = sine_series_cs(bg, c2, sn_) - pq[J_SG0]
        ph = _secular(pq[J_PHI0], n, pq[J_DPHI], pq[J_FBAR] * dchi, perphi)
        ps = _secular(pq[J_PSI0], n, pq[J_DPSI], pq[J_GBAR] * dchi, perpsi)
        if pq[J_GEN] == 0.0:
            out[0, j] = pq[J_SPHI] * ph + pq[J_OPHI]
            out[1, j] = pq[J_STH] * th + pq[J_OTH]
            out[2, j] = ps + pq[J_OPSI]
            out[3, j] = pq[J_SPHI] * dphi
            out[4, j] = pq[J_STH] * dth
            out[5, j] = dpsi
        else:
            _to_reference_m(ph, th, ps, dphi, dth, dpsi, pq[J_M0:J_M0 + 9],
                            pq[J_REF0:J_REF0 + N_BRANCH], out, j)


@numba.njit(cache=True)
def _chi_samples(N, x1, D, st, inertia, geom, kk, gx, gw):
    """h = 1/sqrt(g), phi', psi' at chi_j = 2 pi j / N (g at the end points from f'/D)."""
    h = np.empty(N)
    fp_ = np.empty(N)
    gp_ = np.empty(N)
    c0, s0, dph0, w3 = st[0], st[1], st[3], st[4]
    mu = inertia[1] * w3 / inertia[0]
    for j in range(N):
        chi = 2.0 * math.pi * j / N
        if j == 0:
            x = x1
        elif 2 * j == N:
            x = x1 + D
        else:
            sn_ = math.sin(chi / 2.0)
            x = x1 + D * sn_ * sn_
        g = g_of_x(x, x1, x1 + D, st, inertia, geom, kk, gx, gw)
        h[j] = 1.0 / math.sqrt(g)
        s2 = s0 * s0 - 2.0 * c0 * x - x * x
        dphi = (dph0 * s0 * s0 - mu * x) / s2
        fp_[j] = dphi * h[j]
        gp_[j] = (w3 - (c0 + x) * dphi) * h[j]
    return h, fp_, gp_



# ---------------------------------------------------------------------------- crossing alpha
# A nutation crossing the lit / partly lit boundary u_b: h, phi' h, psi' h are analytic on the
# fully lit side chi in [0, chi_b] (piece A, Chebyshev in chi) and, on the partly lit side, in
# s with chi = chi_b + (pi - chi_b) s^2 (piece B: the torque's (u - u_b)^(3/2) becomes s^3).
# Half a period is chi in [0, pi]; the other half by symmetry.  pc layout (after the shared
# mapping slots, as pq):  T, x1, D, c0, s0^2, chi_b, t_A(chi_b), phi0, psi0, Phi(pi), Psi(pi),
# t_off, Phi(chi0), Psi(chi0), lam, mu, w3, then the mapping.
(K_T, K_X1, K_D, K_C0, K_S0SQ, K_CHIB, K_TAB, K_PHI0, K_PSI0, K_FPI, K_GPI, K_TOFF, K_F0, K_G0,
 K_LAM, K_MU, K_W3, K_SPHI, K_STH, K_OPHI, K_OTH, K_OPSI, K_GEN, K_M0) = range(24)
K_REF0 = K_M0 + 9
N_PC = K_REF0 + N_BRANCH


@numba.njit(cache=True)
def cheb_eval(c, a, b, x):
    """sum c_k T_k(y), y = (2x - a - b)/(b - a) (Clenshaw)."""
    y = (2.0 * x - a - b) / (b - a)
    y2 = 2.0 * y
    b1 = 0.0
    b2 = 0.0
    for k in range(c.size - 1, 0, -1):
        b0 = c[k] + y2 * b1 - b2
        b2 = b1
        b1 = b0
    return c[0] + y * b1 - b2


@numba.njit(cache=True)
def _half_state(tau, pc, hA, tA, fA, gA, hB, tB, fB, gB):
    """chi in [0, pi], h(chi), Phi(chi), Psi(chi) at time tau in [0, T/2] from the turning point
    x1 (bracketed Newton on the piece's t series)."""
    chib = pc[K_CHIB]
    tab = pc[K_TAB]
    if tau <= tab:
        lo, hi = 0.0, chib
        v = chib * tau / tab if tab > 0 else 0.0
        for _ in range(100):
            fv = cheb_eval(tA, 0.0, chib, v) - tau
            if fv > 0:
                hi = v
            else:
                lo = v
            d = cheb_eval(hA, 0.0, chib, v)
            nv = v - fv / d
            if not (lo < nv < hi):
                nv = 0.5 * (lo + hi)
            if abs(nv - v) <= 1e-16 * (1.0 + abs(v)):
                v = nv
                break
            v = nv
        return (v, cheb_eval(hA, 0.0, chib, v), cheb_eval(fA, 0.0, chib, v),
                cheb_eval(gA, 0.0, chib, v))
    L = math.pi - chib
    lo, hi = 0.0, 1.0
    v = math.sqrt(max((tau - tab) / (0.5 * pc[K_T] - tab), 0.0))
    for _ in range(100):
        fv = cheb_eval(tB, 0.0, 1.0, v) - tau
        if fv > 0:
            hi = v
        else:
            lo = v
        d = cheb_eval(hB, 0.0, 1.0, v) * 2.0 * L * v
        nv = v - fv / d if d > 0 else 0.5 * (lo + hi)
        if not (lo < nv < hi):
            nv = 0.5 * (lo + hi)
        if abs(nv - v) <= 1e-16:
            v = nv
            break
        v = nv
    return (chib + L * v * v, cheb_eval(hB, 0.0, 1.0, v), cheb_eval(fB, 0.0, 1.0, v),
            cheb_eval(gB, 0.0, 1.0, v))


@numba.njit(cache=True)
def cross_kernel(t, pc, hA, tA, fA, gA, hB, tB, fB, gB, out):
    """The exact state at times t for a nutation crossing alpha (pieces A and B, see above)."""
    T = pc[K_T]
    for j in range(t.size):
        trel = t[j] + pc[K_TOFF]
        n = math.floor(trel / T)
        tau = trel - n * T
        if tau < 0.0:
            tau = 0.0
        back = tau > 0.5 * T
        if back:
            tau = T - tau
        chi, h, Fi, Gi = _half_state(tau, pc, hA, tA, fA, gA, hB, tB, fB, gB)
        if back:
            Fi = 2.0 * pc[K_FPI] - Fi
            Gi = 2.0 * pc[K_GPI] - Gi
        D = pc[K_D]
        x = pc[K_X1] + D * (1.0 - math.cos(chi)) / 2.0
        dxdt = D * math.sin(chi) / (2.0 * h)
        if back:
            dxdt = -dxdt
        c0 = pc[K_C0]
        s2 = pc[K_S0SQ] - 2.0 * c0 * x - x * x
        dphi = (pc[K_LAM] - pc[K_MU] * x) / s2
        dpsi = pc[K_W3] - (c0 + x) * dphi
        s = math.sqrt(s2)
        th = math.atan2(s, c0 + x)
        dth = -dxdt / s
        ph = _secular(pc[K_PHI0], n, 2.0 * pc[K_FPI], 0.0, Fi - pc[K_F0])
        ps = _secular(pc[K_PSI0], n, 2.0 * pc[K_GPI], 0.0, Gi - pc[K_G0])
        if pc[K_GEN] == 0.0:
            out[0, j] = pc[K_SPHI] * ph + pc[K_OPHI]
            out[1, j] = pc[K_STH] * th + pc[K_OTH]
            out[2, j] = ps + pc[K_OPSI]
            out[3, j] = pc[K_SPHI] * dphi
            out[4, j] = pc[K_STH] * dth
            out[5, j] = dpsi
        else:
            _to_reference_m(ph, th, ps, dphi, dth, dpsi, pc[K_M0:K_M0 + 9],
                            pc[K_REF0:K_REF0 + N_BRANCH], out, j)


@numba.njit(cache=True)
def _cross_points(y, piece, chib, x1, D, st, inertia, geom, kk, gx, gw):
    """(h, phi' h, psi' h) at the Chebyshev nodes y of piece A (chi = chib (y + 1)/2) or B
    (chi = chib + (pi - chib) s^2, s = (y + 1)/2)."""
    out = np.empty((y.size, 3))
    for i in range(y.size):
        v = (y[i] + 1.0) / 2.0
        chi = chib * v if piece == 0 else chib + (math.pi - chib) * v * v
        out[i, 0], out[i, 1], out[i, 2] = _chi_point(chi, x1, D, st, inertia, geom, kk, gx, gw)
    return out


@numba.njit(cache=True)
def _chi_point(chi, x1, D, st, inertia, geom, kk, gx, gw):
    """(h, phi' h, psi' h) at one chi in (0, pi) (g = f/((x - x1)(x2 - x))), or at the ends
    from f'/D."""
    c0, s0, dph0, w3 = st[0], st[1], st[3], st[4]
    mu = inertia[1] * w3 / inertia[0]
    sn_ = math.sin(chi / 2.0)
    x = x1 + D * sn_ * sn_
    if chi <= 0.0:
        x = x1
    elif chi >= math.pi:
        x = x1 + D
    h = 1.0 / math.sqrt(g_of_x(x, x1, x1 + D, st, inertia, geom, kk, gx, gw))
    s2 = s0 * s0 - 2.0 * c0 * x - x * x
    dphi = (dph0 * s0 * s0 - mu * x) / s2
    return h, dphi * h, (w3 - (c0 + x) * dphi) * h

# ---------------------------------------------------------------------------- across breakpoints
# A shape's nutation crossing breakpoints of k(u) (where k is continuous but a face changes
# regime: its terms go as (u - u_b)^(3/2) or |u - u_b| on one side).  Half a period, chi in
# [0, pi], is cut at the breakpoints' chi_j; on each piece chi = chi_j + L_j (1 - cos(pi s))/2,
# s = (y + 1)/2 in [0, 1], so chi - chi_j and chi_{j+1} - chi go as s^2 and (1 - s)^2 at the
# ends: the (chi - chi_b)^(5/2) of h (V has (u - u_b)^(5/2)) becomes analytic in y.  Per piece
# four Chebyshev series in y: h, and t, Phi, Psi (antiderivatives of h, phi' h, psi' h in chi,
# each started at its value at chi_j).  The pc layout is the crossing's (K_ slots; K_CHIB and
# K_TAB unused).


@numba.njit(cache=True)
def _piece_chi(y, c0, L):
    s = (y + 1.0) / 2.0
    return c0 + L * (1.0 - math.cos(math.pi * s)) / 2.0, L * math.pi * math.sin(math.pi * s) / 4.0


@numba.njit(cache=True)
def _pieces_half_state(tau, meta, tstart, ser):
    """chi in [0, pi], h(chi), Phi(chi), Psi(chi) at time tau in [0, T/2] from the turning
    point x1: the sub-piece by bisection on the start times, y by bracketed Newton on its t
    series.  meta[j] = (chi at the piece's start, its width L, the sub-piece's y range)."""
    m = meta.shape[0]
    lo_j, hi_j = 0, m - 1
    while lo_j < hi_j:
        mid = (lo_j + hi_j + 1) // 2
        if tstart[mid] <= tau:
            lo_j = mid
        else:
            hi_j = mid - 1
    j = lo_j
    c0, L, ya, yb = meta[j, 0], meta[j, 1], meta[j, 2], meta[j, 3]
    ta, tb = tstart[j], tstart[j + 1]
    lo, hi = ya, yb
    v = ya + (yb - ya) * (tau - ta) / (tb - ta) if tb > ta else ya
    for _ in range(100):
        fv = cheb_eval(ser[j, 1], ya, yb, v) - tau
        if fv == 0.0:
            break
        if fv > 0:
            hi = v
        else:
            lo = v
        chi, dchi = _piece_chi(v, c0, L)
        d = cheb_eval(ser[j, 0], ya, yb, v) * dchi
        nv = v - fv / d if d > 0 else 0.5 * (lo + hi)
        if not (lo < nv < hi):
            nv = 0.5 * (lo + hi)
        # Newton's error after a step of 1e-11 is ~1e-22 where it converges quadratically;
        # at a piece's end (dt/dy = 0 there) it halves per step, but chi moves by
        # dchi/dy ~ (1 - |y|) times the step, below round-off
        step = abs(nv - v)
        v = nv
        if step <= 1e-11:
            break
    chi, dchi = _piece_chi(v, c0, L)
    return (chi, cheb_eval(ser[j, 0], ya, yb, v), cheb_eval(ser[j, 2], ya, yb, v),
            cheb_eval(ser[j, 3], ya, yb, v))


@numba.njit(cache=True)
def pieces_kernel(t, pc, meta, tstart, ser, out):
    """The exact state at times t for a shape's nutation across breakpoints of k (see above)."""
    T = pc[K_T]
    for j in range(t.size):
        trel = t[j] + pc[K_TOFF]
        n = math.floor(trel / T)
        tau = trel - n * T
        if tau < 0.0:
            tau = 0.0
        back = tau > 0.5 * T
        if back:
            tau = T - tau
        chi, h, Fi, Gi = _pieces_half_state(tau, meta, tstart, ser)
        if back:
            Fi = 2.0 * pc[K_FPI] - Fi
            Gi = 2.0 * pc[K_GPI] - Gi
        D = pc[K_D]
        x = pc[K_X1] + D * (1.0 - math.cos(chi)) / 2.0
        dxdt = D * math.sin(chi) / (2.0 * h)
        if back:
            dxdt = -dxdt
        c0 = pc[K_C0]
        s2 = pc[K_S0SQ] - 2.0 * c0 * x - x * x
        dphi = (pc[K_LAM] - pc[K_MU] * x) / s2
        dpsi = pc[K_W3] - (c0 + x) * dphi
        s = math.sqrt(s2)
        th = math.atan2(s, c0 + x)
        dth = -dxdt / s
        ph = _secular(pc[K_PHI0], n, 2.0 * pc[K_FPI], 0.0, Fi - pc[K_F0])
        ps = _secular(pc[K_PSI0], n, 2.0 * pc[K_GPI], 0.0, Gi - pc[K_G0])
        if pc[K_GEN] == 0.0:
            out[0, j] = pc[K_SPHI] * ph + pc[K_OPHI]
            out[1, j] = pc[K_STH] * th + pc[K_OTH]
            out[2, j] = ps + pc[K_OPSI]
            out[3, j] = pc[K_SPHI] * dphi
            out[4, j] = pc[K_STH] * dth
            out[5, j] = dpsi
        else:
            _to_reference_m(ph, th, ps, dphi, dth, dpsi, pc[K_M0:K_M0 + 9],
                            pc[K_REF0:K_REF0 + N_BRANCH], out, j)


@numba.njit(cache=True)
def _piece_points(y, c0, L, x1, D, st, inertia, geom, kk, gx, gw):
    """(h, phi' h dchi/dy, psi' h dchi/dy, h dchi/dy) at the Chebyshev nodes y of one piece."""
    out = np.empty((y.size, 4))
    for i in range(y.size):
        chi, dchi = _piece_chi(y[i], c0, L)
        h, fh, gh = _chi_point(chi, x1, D, st, inertia, geom, kk, gx, gw)
        out[i, 0], out[i, 1], out[i, 2], out[i, 3] = h, fh * dchi, gh * dchi, h * dchi
    return out


# ---------------------------------------------------------------------------- set-up
def _bairstow(a, s, p, iters=60):
    """Quadratic factor x^2 - s x + p of the quartic sum a_i x^i (Newton on (s, p)), with
    f = -(x^2 - s x + p)(g2 x^2 + g1 x + g0).  Returns (s, p, (g0, g1, g2), converged)."""
    a0, a1, a2, a3, a4 = a
    g2 = -a4
    scale = max(abs(v) for v in a) or 1.0
    ok = False
    for _ in range(iters):
        g1 = s * g2 - a3
        g0 = s * g1 - p * g2 - a2
        R1 = s * g0 - p * g1 - a1
        R0 = p * g0 + a0
        J = np.array([[g0 + s * (g1 + s * g2) - p * g2, -s * g2 - g1],
                      [p * (g1 + s * g2), g0 - p * g2]])
        try:
            ds, dp = np.linalg.solve(J, [-R1, -R0])
        except np.linalg.LinAlgError:
            break
        s += ds
        p += dp
        if abs(ds) <= 1e-17 * max(abs(s), 1e-300) + 1e-300 and abs(dp) <= 1e-17 * max(abs(p), 1e-300) + 1e-300:
            ok = True
            break
        if abs(R1) + abs(R0) == 0.0:
            ok = True
            break
    g1 = s * g2 - a3
    g0 = s * g1 - p * g2 - a2
    res = abs(s * g0 - p * g1 - a1) + abs(p * g0 + a0)
    return s, p, (g0, g1, g2), ok or res <= 1e-13 * scale


class ExactMotion:
    """The exact motion of the shielded top with p_hat fixed (beyond the memo); regime
    "fully lit" (elliptic closed form), "partly lit" (quadrature, see _init_partly_lit) or
    "crossing" (piecewise Chebyshev, _init_crossing).

    Attributes: nutation_period (s); mean_precession_rate, mean_spin_rate (rad/s: the exact
    Delta phi / T, Delta psi / T per nutation period, in the caller's frame when p_hat is along
    +-Z, else of the pole-frame angles); turning_points (theta_min, theta_max) in the caller's
    frame (+-Z) or the pole frame; nutation_amplitude = (theta_max - theta_min)/2;
    elliptic_parameter m; case ("three real roots" / "one real root"); stop_time (inf: the
    closed form holds for all t -- construction refuses otherwise) and validity (a note).
    ``state(t)`` -> (6, len(t)) array (phi, theta, psi, phi', theta', psi') at any times;
    ValueError (naming y0 / p_hat) where p_hat is off Z and the nutation band reaches the
    reference Z axis, so that phi and psi have no branch to follow (pole_frame.branch_table):
    the motion's figures (period, rates, turning points) are still given.

    Raises ValueError (from the constructor) naming the argument, or the regime that is not
    covered; state(t) raises ValueError for non-finite times."""

    def __init__(self, sc, y0, p_hat, P):
        _check_sc(sc)
        y0 = check_state(y0)
        p_hat = check_unit_vector("p_hat", p_hat)
        P = check_pressure(P)
        self.sc, self.y0, self.p_hat, self.P = sc, y0.copy(), p_hat.copy(), P
        M, sf, sth, ph0, th0, ps0, dph0, dth0, c0, s0, w3, ext = self._to_pole(y0, p_hat)
        I1, I3 = sc.I_xy, sc.I_z
        k = np.empty(2)
        GS.torque_coefficients(sc.geom, k)
        self.k1, self.k0 = float(k[0]), float(k[1])
        ov = getattr(self, "_override_k", (None, None))    # design sensitivities (design.py)
        if ov[0] is not None:
            self.k1 = float(ov[0])
        if ov[1] is not None:
            self.k0 = float(ov[1])
        self._st = np.array([c0, s0, dth0, dph0, w3])
        self._map = (sf, sth, ext, M, ph0, th0, ps0)
        a = np.empty(5)
        GE.quartic_coefficients(self._st, sc.inertia, np.array([P, self.k1, self.k0]), a)
        self.quartic = a.copy()
        # the initial state: top lit (else ValueError); fully lit -> the closed form, unless the
        # nutation reaches the partly lit side (then the quadrature representation)
        if not self._check_lit_c(c0, "y0"):
            self._init_partly_lit()
            return
        try:
            x1, x2, g = self._bracket(a)
        except ValueError:
            if P > 0:
                self._init_partly_lit()
                return
            raise
        D = x2 - x1
        g0, g1, g2 = g
        gam0 = g0 + g1 * x1 + g2 * x1 * x1            # g(x1)
        gam1 = g1 + 2 * g2 * x1                       # g'(x1)
        gx2 = g0 + g1 * x2 + g2 * x2 * x2
        if not (gam0 > 0 and gx2 > 0):
            raise ValueError("y0: the motion is not a bounded nutation between two turning "
                             "points (f(c) = (c-c1)(c2-c)g(c) with g <= 0 at a turning point)")
        c1, c2 = c0 + x1, c0 + x2
        for cc in (c1, c2):
            if not -1.0 + 1e-12 < cc < 1.0 - 1e-12:
                raise ValueError("y0: the nutation reaches theta = 0 or pi (the symmetry axis "
                                 "along p_hat), where the Euler-angle solution is singular")
        if not (self._check_lit_c(c2, "y0", turning=True)
                and self._check_lit_c(c1, "y0", turning=True)):
            self._init_partly_lit()
            return
        self.regime = "fully lit"
        # Jacobi form
        disc = gam1 * gam1 - 4 * gam0 * g2 * 1.0
        pr = np.zeros(N_PR)
        if disc >= 0.0:                              # three real roots of the cubic in y
            # z = D e: roots of gam0 z^2 + gam1 D z + g2 D^2 (stable formula)
            bq, cq = gam1 * D, g2 * D * D
            dq = math.sqrt(max(bq * bq - 4 * gam0 * cq, 0.0))
            qq = -0.5 * (bq + math.copysign(dq, bq) if bq != 0 else dq)
            if qq != 0.0:
                za, zb = qq / gam0, cq / qq
            else:
                za = zb = 0.0
            z2, z3 = max(za, zb), min(za, zb)
            if not z2 < 1.0:
                raise ValueError("y0: unbounded motion (a root of the reduced cubic beyond the "
                                 "turning point)")
            m = (z2 - z3) / (1.0 - z3)
            nu = math.sqrt(gam0 * (1.0 - z3)) / 2.0
            case, zpar = 0.0, z3
            self.case = "three real roots"
        else:
            rho2m1 = D * (gam1 + g2 * D) / gam0
            rho = math.sqrt(1.0 + rho2m1)
            m = (rho2m1 / (rho + 1.0) - D * gam1 / (2 * gam0)) / (2 * rho)
            nu = (gam0 * gx2) ** 0.25
            case, zpar = 1.0, rho
            self.case = "one real root"
        m = min(max(m, 0.0), 1.0)
        n_agm, ta, m_n, ratios = agm_table(m)
        pr[I_AGM], pr[I_AGM + 1], pr[I_AGM + 2] = n_agm, ta, m_n
        pr[I_AGM + 3:I_AGM + 3 + n_agm] = ratios
        if m > 1.0 - 1e-12:
            raise ValueError("y0: the motion is (numerically) on a separatrix (elliptic "
                             "parameter m -> 1, infinite nutation period)")
        K = float(ellipk(m))
        Pu = 2 * K if case == 0.0 else 4 * K
        T = Pu / nu
        # phase at t = 0
        xi0, eta0 = -x1, x2
        if D > 0:
            if case == 0.0:
                am = math.atan2(math.sqrt(max(xi0 * (1.0 - zpar), 0.0)), math.sqrt(max(eta0, 0.0)))
            else:
                am = 2.0 * math.atan2(math.sqrt(max(zpar * xi0, 0.0)), math.sqrt(max(eta0, 0.0)))
            u0 = float(ellipf(am, m))
            dc0 = -s0 * dth0
            if dc0 < 0:
                u0 = Pu - u0
            if u0 >= Pu:
                u0 -= Pu
        else:
            u0 = 0.0
        pr[I_CASE], pr[I_M], pr[I_NU], pr[I_U0], pr[I_PU], pr[I_T] = case, m, nu, u0, Pu, T
        pr[I_X1], pr[I_D], pr[I_Z3], pr[I_C0], pr[I_S0SQ] = x1, D, zpar, c0, s0 * s0
        pr[I_PHI0], pr[I_PSI0] = ph0, ps0
        pr[I_LAM], pr[I_MU], pr[I_W3] = dph0 * s0 * s0, I3 * w3 / I1, w3
        # Fourier series in u of phi', psi' (even in u: cosine series -> sine series of the
        # integrals); N doubled until the tail is below round-off
        N = 16
        while True:
            hp, hs = _sample_rates(pr, N)
            Fp = np.fft.rfft(hp) / N
            Fs = np.fft.rfft(hs) / N
            # round-off floor of the coefficients: a few eps times the samples' size
            noise_p = 16 * MACHEP * np.abs(hp).max()
            noise_s = 16 * MACHEP * np.abs(hs).max()
            if ((np.abs(Fp[N // 4:]).max() <= noise_p and np.abs(Fs[N // 4:]).max() <= noise_s)
                    or N >= 1 << 16):
                break
            N *= 2
        self.n_fourier = N
        om = 2 * math.pi / Pu
        kk = np.arange(1, N // 2)
        sig = (np.abs(Fp[1:N // 2]) > noise_p / 16) | (np.abs(Fs[1:N // 2]) > noise_s / 16)
        keep = int(np.nonzero(sig)[0].max()) + 1 if sig.any() else 1
        bphi = (2 * Fp[1:N // 2].real / (kk * om * nu))[:keep].copy()
        bpsi = (2 * Fs[1:N // 2].real / (kk * om * nu))[:keep].copy()
        wphi, wpsi = float(Fp[0].real), float(Fs[0].real)
        pr[I_WPHI], pr[I_WPSI] = wphi, wpsi
        pr[I_DPHI], pr[I_DPSI] = wphi * T, wpsi * T
        pr[I_PP0] = sine_series(bphi, om * u0)
        pr[I_PS0] = sine_series(bpsi, om * u0)
        self._fill_mapping(pr, (I_GEN, I_SPHI, I_OPHI, I_STH, I_OTH, I_OPSI, I_M0, I_REF0),
                           (c1, c2))
        self._pr, self._bphi, self._bpsi = pr, bphi, bpsi
        self.nutation_period = T
        self.elliptic_parameter = m
        self._finish(c1, c2, wphi, wpsi, pr[I_STH], pr[I_OTH])
        self.validity = ("fully lit for the whole nutation range (Sun angle between "
                         f"{math.degrees(math.acos(min(1.0, -c1))):.6f} and "
                         f"{math.degrees(math.acos(min(1.0, -c2))):.6f} deg < alpha = "
                         f"{math.degrees(sc.alpha):.6f} deg): the closed form holds for all t")

    def _to_pole(self, y0, p_hat):
        """The state y0 in the frame whose Z axis is p_hat (theta in (0, pi)): sets _lin and
        _yp0; returns (M, s_phi, s_theta, phi0, theta0, psi0, phi0', theta0', c0, s0, Omega_z,
        ext).  ValueError where the symmetry axis is along p_hat."""
        M, (lin, sf, sth, of, oth, ops) = _rotation_to_pole(p_hat)
        if lin:
            yp = np.array([sf * y0[0] + of, sth * y0[1] + oth, y0[2] + ops,
                           sf * y0[3], sth * y0[4], y0[5]])
            # theta into (0, pi): Rz(psi) Rx(-th) Rz(phi) = Rz(psi + pi) Rx(th) Rz(phi + pi)
            th = math.remainder(yp[1], 2 * math.pi)
            ext = 0.0
            if th < 0:
                yp = np.array([yp[0] + math.pi, -th, yp[2] + math.pi, yp[3], -yp[4], yp[5]])
                ext = math.pi
            else:
                yp[1] = th
            self._lin = True
        else:
            yp = state_to_pole(y0, M)
            ext = 0.0
            self._lin = False
        self._yp0 = yp
        ph0, th0, ps0, dph0, dth0, dps0 = yp
        if not 0.0 < th0 < math.pi or math.sin(th0) < 1e-6:
            raise ValueError("y0: the symmetry axis is along p_hat (theta = 0 or pi from the Sun "
                             "line); the Euler-angle solution is singular there")
        c0, s0 = math.cos(th0), math.sin(th0)
        w3 = dps0 + dph0 * c0
        return M, sf, sth, ph0, th0, ps0, dph0, dth0, c0, s0, w3, ext

    # ------------------------------------------------------------------ helpers
    def _fill_mapping(self, arr, idx, c_band):
        """The pole -> caller frame map into arr at idx = (gen, s_phi, o_phi, s_theta, o_theta,
        o_psi, M, ref0).  p_hat = +-Z: phi = s_phi phi_p + o_phi, theta = s_theta theta_p +
        o_theta, psi = psi_p + o_psi, the offsets taken from y0 itself so that state(0)
        reproduces y0; else the rotation M (R_ref = R_pole M) and the branch table of the
        nutation band c_band = (cos theta_p at the turning points) (pole_frame.branch_table:
        ValueError where the band reaches the reference Z axis)."""
        sf, sth, ext, M, ph0, th0, ps0 = self._map
        y0 = self.y0
        i_gen, i_sf, i_of, i_st, i_ot, i_op, i_m, i_ref = idx
        if self._lin:
            arr[i_sf] = sf
            arr[i_of] = y0[0] - sf * ph0
            arr[i_st] = sth * (1.0 if ext == 0.0 else -1.0)
            arr[i_ot] = y0[1] - arr[i_st] * th0
            arr[i_op] = y0[2] - ps0
            arr[i_gen] = 0.0
        else:
            arr[i_gen] = 1.0
            arr[i_st], arr[i_ot] = 1.0, 0.0
            arr[i_m:i_m + 9] = M.ravel()
            band = [math.acos(min(1.0, max(-1.0, c))) for c in c_band]
            try:
                arr[i_ref:i_ref + N_BRANCH] = branch_table(M, band, (ph0, th0, ps0),
                                                           (y0[0], y0[2]))
            except ValueError as e:
                # the motion's figures (period, rates, turning points) stand; its
                # reference-frame phi and psi do not: state() says so
                self._branch_error = str(e)

    def _finish(self, c1, c2, wphi, wpsi, s_th, o_th):
        th_a, th_b = math.atan2(math.sqrt(1 - c1 * c1), c1), math.atan2(math.sqrt(1 - c2 * c2), c2)
        if self._lin:
            th_a, th_b = s_th * th_a + o_th, s_th * th_b + o_th
            self.mean_precession_rate = self._map[0] * wphi
        else:
            self.mean_precession_rate = wphi
        self.turning_points = (min(th_a, th_b), max(th_a, th_b))
        self.nutation_amplitude = (self.turning_points[1] - self.turning_points[0]) / 2
        self.mean_spin_rate = wpsi
        self.stop_time = math.inf

    def _init_partly_lit(self):
        """The partly lit shield (Sun angle above alpha over part of the nutation): V(u) is not
        a polynomial; the turning points by Brent's method on f (generated torque_total_any
        through k_of_u, V by Gauss quadrature), then the chi representation (chi_kernel)."""
        from scipy.optimize import brentq
        sc, P = self.sc, self.P
        st_ = self._st
        c0, s0, dth0, dph0, w3 = (float(v) for v in st_)
        shape = getattr(self, "_shape_q", None)        # an axisymmetric shape (ShapeExactMotion)
        kk = np.array([P, math.nan, math.nan] if shape is not None else [P, self.k1, self.k0])
        geom, inertia = (shape if shape is not None else sc.geom), sc.inertia

        def f(x):
            return f_general(x, st_, inertia, geom, kk, GAUSS_X, GAUSS_W)

        f0, fp0 = f(0.0)
        a = self.quartic
        step0 = max(abs(a[1]) / max(abs(a[2]), 1e-300), math.sqrt(abs(a[0]) / max(abs(a[2]), 1e-300)),
                    1e-12)
        u_lo, u_hi = getattr(self, "_u_limits", (-1.0, 0.0))
        lim = {1.0: min(u_hi - c0 - 1e-12, 1.0 - c0 - 1e-12), -1.0: max(-1.0, u_lo) - c0 + 1e-12}

        def root(sgn):
            if a[0] == 0.0 and (fp0 * sgn <= 0.0):
                return 0.0
            lo, step = 0.0, step0
            while True:
                x = sgn * min(step, abs(lim[sgn]))
                if f(x)[0] < 0.0:
                    if lo == 0.0 and f0 == 0.0:
                        # x = 0 is itself a turning point (f(0) = 0): bracket the other one
                        # from just inside, where f > 0, not from 0 (Brent would return 0)
                        lo = x * 1e-6
                        while f(lo)[0] <= 0.0 and abs(lo) > 1e-300:
                            lo *= 1e-3
                    return brentq(lambda v: f(v)[0], lo, x, xtol=1e-300, rtol=8.9e-16)
                if abs(x) >= abs(lim[sgn]):
                    if shape is not None:
                        raise ValueError("y0: the nutation leaves the shape's range of Sun "
                                         "angles (where part of it would shade another) or "
                                         "reaches theta = 0 or pi about p_hat; exact_motion "
                                         "needs the whole nutation inside that range")
                    if sgn > 0:
                        raise ValueError("y0: the nutation reaches the Sun angle of 90 deg (the "
                                         "flat top unlit); exact_motion supports the lit top "
                                         "only (Sun angle < 90 deg over the whole nutation)")
                    raise ValueError("y0: the nutation reaches theta = 0 or pi about p_hat, "
                                     "where the Euler-angle solution is singular")
                lo = x
                step *= 2.0

        x2, x1 = root(1.0), root(-1.0)
        if a[0] == 0.0 and fp0 == 0.0:
            raise ValueError("y0: a steady precession on the partly lit shield (a double root "
                             "of f); the partly lit exact form needs a nutation (theta' != 0 or "
                             "phi' off the steady value)")
        D = x2 - x1
        c1, c2 = c0 + x1, c0 + x2
        for cc in (c1, c2):
            if not -1.0 + 1e-12 < cc < 1.0 - 1e-12:
                raise ValueError("y0: the nutation reaches theta = 0 or pi (the symmetry axis "
                                 "along p_hat), where the Euler-angle solution is singular")
            self._check_lit_c(cc, "y0", turning=True)
        if shape is not None:
            inside = [b for b in sc.breakpoints() if c1 < b < c2]
            if inside:
                self._init_pieces(x1, x2, c1, c2, inside)
                return
        else:
            ub = -math.cos(sc.alpha)
            if c1 < ub < c2:
                self._init_crossing(x1, x2, c1, c2, ub)
                return
        N = 32
        while True:
            h, F, G = _chi_samples(N, x1, D, st_, inertia, geom, kk, GAUSS_X, GAUSS_W)
            if not np.all(np.isfinite(h)):
                raise ValueError("y0: the motion is not a bounded nutation (f <= 0 inside the "
                                 "turning points)")
            H, FF, GG = (np.fft.rfft(v).real / N for v in (h, F, G))
            # round-off floor of the coefficients (g_of_x: no amplification at the ends)
            noise = [16 * MACHEP * np.abs(v).max() for v in (h, F, G)]
            tail = [np.abs(v[N // 4:]).max() for v in (H, FF, GG)]
            if all(t_ <= n_ for t_, n_ in zip(tail, noise)) or N >= 1 << 14:
                break
            N *= 2
        self.n_fourier = N
        kx = np.arange(1, N // 2)
        sig = np.zeros(N // 2 - 1, dtype=bool)
        for v, n_ in zip((H, FF, GG), noise):
            sig |= np.abs(v[1:N // 2]) > n_ / 16
        keep = int(np.nonzero(sig)[0].max()) + 1 if sig.any() else 1
        ah = (2 * H[1:N // 2])[:keep].copy()
        bt = (ah / kx[:keep]).copy()
        bf = (2 * FF[1:N // 2] / kx)[:keep].copy()
        bg = (2 * GG[1:N // 2] / kx)[:keep].copy()
        hbar, fbar, gbar = float(H[0]), float(FF[0]), float(GG[0])
        T = 2 * math.pi * hbar
        chi0 = 2.0 * math.atan2(math.sqrt(max(-x1, 0.0)), math.sqrt(max(x2, 0.0)))
        if -s0 * dth0 < 0:
            chi0 = 2 * math.pi - chi0
        pq = np.zeros(N_PQ)
        pq[J_T], pq[J_X1], pq[J_D], pq[J_C0], pq[J_S0SQ] = T, x1, D, c0, s0 * s0
        pq[J_CHI0], pq[J_HBAR] = chi0, hbar
        pq[J_TCHI0] = hbar * chi0 + sine_series(bt, chi0)
        pq[J_PHI0], pq[J_PSI0] = self._map[4], self._map[6]
        pq[J_FBAR], pq[J_GBAR] = fbar, gbar
        pq[J_DPHI], pq[J_DPSI] = 2 * math.pi * fbar, 2 * math.pi * gbar
        pq[J_SF0], pq[J_SG0] = sine_series(bf, chi0), sine_series(bg, chi0)
        pq[J_LAM], pq[J_MU], pq[J_W3] = dph0 * s0 * s0, sc.I_z * w3 / sc.I_xy, w3
        self._fill_mapping(pq, (J_GEN, J_SPHI, J_OPHI, J_STH, J_OTH, J_OPSI, J_M0, J_REF0),
                           (c1, c2))
        self._pq, self._chi_series = pq, (ah, bt, bf, bg)
        self.regime = "partly lit"
        self.case = "partly lit (quadrature, chi series)"
        self.nutation_period = T
        self.elliptic_parameter = math.nan
        self._finish(c1, c2, fbar / hbar, gbar / hbar, pq[J_STH], pq[J_OTH])
        if shape is not None:
            self.regime = "partly lit"
            self.case = "shape (quadrature, chi series)"
            self.validity = ("the whole nutation between two breakpoints of k(u), inside the "
                             "shape's range (Sun angle between "
                             f"{math.degrees(math.acos(min(1.0, -c1))):.6f} and "
                             f"{math.degrees(math.acos(min(1.0, -c2))):.6f} deg): the quadrature "
                             "representation holds for all t")
            return
        self.validity = ("partly lit over part of the nutation (Sun angle between "
                         f"{math.degrees(math.acos(min(1.0, -c1))):.6f} and "
                         f"{math.degrees(math.acos(min(1.0, -c2))):.6f} deg, alpha = "
                         f"{math.degrees(sc.alpha):.6f} deg; top lit throughout): the quadrature "
                         "representation holds for all t")

    def _init_crossing(self, x1, x2, c1, c2, ub):
        """A nutation crossing alpha: Chebyshev pieces A (fully lit, in chi) and B (partly lit,
        in s, chi = chi_b + (pi - chi_b) s^2); their antiderivatives give t, Phi, Psi."""
        from numpy.polynomial import chebyshev as Ch
        sc, P = self.sc, self.P
        st_ = self._st
        c0, s0, dth0, dph0, w3 = (float(v) for v in st_)
        kk = np.array([P, self.k1, self.k0])
        geom, inertia = sc.geom, sc.inertia
        D = x2 - x1
        xb = ub - c0
        chib = 2.0 * math.asin(math.sqrt(min(max((xb - x1) / D, 0.0), 1.0)))
        L = math.pi - chib

        def fit(piece):
            for deg in (16, 32, 64, 128, 256):
                k = np.arange(deg + 1)
                y = np.cos(math.pi * (k + 0.5) / (deg + 1))          # Chebyshev-Gauss nodes
                v = _cross_points(y, piece, chib, x1, D, st_, inertia, geom, kk, GAUSS_X,
                                  GAUSS_W)
                cs = [Ch.chebfit(y, v[:, i], deg) for i in range(3)]
                # round-off floor: f's round-off amplified ~ deg^2 next to the turning points
                tail = max(np.abs(c[-deg // 4:]).max() / max(np.abs(c).max(), 1e-300) for c in cs)
                if tail < 2e-14:      # the torque's own round-off floor is ~5e-15
                    break
            return cs

        hA, FA, GA = fit(0)
        hB, FB, GB = fit(1)
        # antiderivatives: d/dchi on A; d/ds = (.)(chi(s)) 2 L s on B
        sc_A = chib / 2.0
        tA = Ch.chebint(hA, lbnd=-1, scl=sc_A)
        fA = Ch.chebint(FA, lbnd=-1, scl=sc_A)
        gA = Ch.chebint(GA, lbnd=-1, scl=sc_A)
        # 2 L s as a Chebyshev series in y (s = (y + 1)/2): L (y + 1)
        two_ls = np.array([L, L])
        tB0 = Ch.chebint(Ch.chebmul(hB, two_ls), lbnd=-1, scl=0.5)
        fB0 = Ch.chebint(Ch.chebmul(FB, two_ls), lbnd=-1, scl=0.5)
        gB0 = Ch.chebint(Ch.chebmul(GB, two_ls), lbnd=-1, scl=0.5)
        tab, fab, gab = (float(Ch.chebval(1.0, c)) for c in (tA, fA, gA))
        tB = Ch.chebadd(tB0, [tab])
        fB = Ch.chebadd(fB0, [fab])
        gB = Ch.chebadd(gB0, [gab])
        half_T, fpi, gpi = (float(Ch.chebval(1.0, c)) for c in (tB, fB, gB))
        T = 2.0 * half_T
        pc = np.zeros(N_PC)
        pc[K_T], pc[K_X1], pc[K_D], pc[K_C0], pc[K_S0SQ] = T, x1, D, c0, s0 * s0
        pc[K_CHIB], pc[K_TAB] = chib, tab
        pc[K_PHI0], pc[K_PSI0] = self._map[4], self._map[6]
        pc[K_FPI], pc[K_GPI] = fpi, gpi
        pc[K_LAM], pc[K_MU], pc[K_W3] = dph0 * s0 * s0, sc.I_z * w3 / sc.I_xy, w3
        ser = tuple(np.ascontiguousarray(c, dtype=np.float64)
                    for c in (hA, tA, fA, gA, hB, tB, fB, gB))
        # the initial phase: chi0 on [0, pi] and the time since the turning point x1
        chi0 = 2.0 * math.atan2(math.sqrt(max(-x1, 0.0)), math.sqrt(max(x2, 0.0)))
        if chi0 <= chib:
            t0, f0, g0 = (float(cheb_eval(c, 0.0, chib, chi0)) for c in (ser[1], ser[2], ser[3]))
        else:
            sv = math.sqrt((chi0 - chib) / L)
            t0, f0, g0 = (float(cheb_eval(c, 0.0, 1.0, sv)) for c in (ser[5], ser[6], ser[7]))
        if -s0 * dth0 < 0:                              # on the way back: chi = 2 pi - chi0
            t0, f0, g0 = T - t0, 2 * fpi - f0, 2 * gpi - g0
        pc[K_TOFF], pc[K_F0], pc[K_G0] = t0, f0, g0
        self._fill_mapping(pc, (K_GEN, K_SPHI, K_OPHI, K_STH, K_OTH, K_OPSI, K_M0, K_REF0),
                           (c1, c2))
        self._pc, self._cross_series = pc, ser
        self.n_fourier = max(len(c) for c in ser)
        self.regime = "crossing"
        self.case = "crossing alpha (piecewise Chebyshev)"
        self.nutation_period = T
        self.elliptic_parameter = math.nan
        self._finish(c1, c2, 2 * fpi / T, 2 * gpi / T, pc[K_STH], pc[K_OTH])
        self.validity = ("the nutation crosses the lit / partly lit boundary (Sun angle between "
                         f"{math.degrees(math.acos(min(1.0, -c1))):.6f} and "
                         f"{math.degrees(math.acos(min(1.0, -c2))):.6f} deg, alpha = "
                         f"{math.degrees(sc.alpha):.6f} deg; top lit throughout): piecewise "
                         "Chebyshev representation, valid for all t")

    def _init_pieces(self, x1, x2, c1, c2, inside):
        """A shape's nutation across the breakpoints ``inside`` of k(u): Chebyshev pieces in y
        between the breakpoints' chi (see pieces_kernel); their antiderivatives give t, Phi,
        Psi."""
        from numpy.polynomial import chebyshev as Ch
        sc, P = self.sc, self.P
        st_ = self._st
        c0, s0, dth0, dph0, w3 = (float(v) for v in st_)
        kk = np.array([P, math.nan, math.nan])
        geom, inertia = self._shape_q, sc.inertia
        D = x2 - x1
        chis = [0.0]
        for b in sorted(inside):
            chis.append(2.0 * math.asin(math.sqrt(min(max((b - c0 - x1) / D, 0.0), 1.0))))
        chis.append(math.pi)
        cuts = np.array(chis)
        pieces, meta = [], []
        start = np.zeros(3)
        starts = [start.copy()]

        def fit(a, L, ya, yb, depth):
            # degree <= 20 per sub-piece (the cost of a sample is a few Clenshaw sums of
            # it); a sub-piece that needs more is halved in y
            for deg in (12, 20):
                z = np.cos(math.pi * (np.arange(deg + 1) + 0.5) / (deg + 1))
                y = ya + (yb - ya) * (z + 1.0) / 2.0
                v = _piece_points(y, a, L, x1, D, st_, inertia, geom, kk, GAUSS_X, GAUSS_W)
                if not np.all(np.isfinite(v)):
                    raise ValueError("y0: the motion is not a bounded nutation (f <= 0 inside "
                                     "the turning points)")
                cs = [Ch.chebfit(z, v[:, i], deg) for i in range(4)]
                tail = max(np.abs(c[-deg // 4:]).max() / max(np.abs(c).max(), 1e-300)
                           for c in cs)
                if tail < 2e-14:
                    return [(ya, yb, cs)]
            if depth >= 12:
                raise ValueError("y0: the exact representation did not converge (a Chebyshev "
                                 "piece of the nutation needs more than 2^12 sub-pieces)")
            ym = 0.5 * (ya + yb)
            return fit(a, L, ya, ym, depth + 1) + fit(a, L, ym, yb, depth + 1)

        for j in range(len(cuts) - 1):
            a, L = float(cuts[j]), float(cuts[j + 1] - cuts[j])
            for ya, yb, (hs, fs, gs, ts) in fit(a, L, -1.0, 1.0, 0):
                half = (yb - ya) / 2.0                 # dy/dz
                tser = Ch.chebadd(Ch.chebint(ts, lbnd=-1, scl=half), [start[0]])
                fser = Ch.chebadd(Ch.chebint(fs, lbnd=-1, scl=half), [start[1]])
                gser = Ch.chebadd(Ch.chebint(gs, lbnd=-1, scl=half), [start[2]])
                pieces.append((hs, tser, fser, gser))
                meta.append((a, L, ya, yb))
                start = np.array([float(Ch.chebval(1.0, c)) for c in (tser, fser, gser)])
                starts.append(start.copy())
        width = max(len(c) for pc_ in pieces for c in pc_)
        ser = np.zeros((len(pieces), 4, width))
        for j, pc_ in enumerate(pieces):
            for i, c in enumerate(pc_):
                ser[j, i, :len(c)] = c
        meta = np.array(meta)
        starts = np.array(starts)
        half_T, fpi, gpi = starts[-1]
        T = 2.0 * half_T
        pc = np.zeros(N_PC)
        pc[K_T], pc[K_X1], pc[K_D], pc[K_C0], pc[K_S0SQ] = T, x1, D, c0, s0 * s0
        pc[K_PHI0], pc[K_PSI0] = self._map[4], self._map[6]
        pc[K_FPI], pc[K_GPI] = fpi, gpi
        pc[K_LAM], pc[K_MU], pc[K_W3] = dph0 * s0 * s0, sc.I_z * w3 / sc.I_xy, w3
        # the initial phase: chi0 on [0, pi], its piece and y there, the time since x1
        chi0 = 2.0 * math.atan2(math.sqrt(max(-x1, 0.0)), math.sqrt(max(x2, 0.0)))
        jc = int(min(np.searchsorted(cuts, chi0, side="right") - 1, len(cuts) - 2))
        L = cuts[jc + 1] - cuts[jc]
        y0 = 2.0 * math.acos(min(max(1.0 - 2.0 * (chi0 - cuts[jc]) / L, -1.0), 1.0)) / math.pi - 1.0
        j = next(i for i, mt in enumerate(meta) if mt[0] == cuts[jc] and mt[2] <= y0 <= mt[3])
        t0, f0, g0 = (float(cheb_eval(ser[j, i], meta[j, 2], meta[j, 3], y0)) for i in (1, 2, 3))
        if -s0 * dth0 < 0:                              # on the way back: chi = 2 pi - chi0
            t0, f0, g0 = T - t0, 2 * fpi - f0, 2 * gpi - g0
        pc[K_TOFF], pc[K_F0], pc[K_G0] = t0, f0, g0
        self._fill_mapping(pc, (K_GEN, K_SPHI, K_OPHI, K_STH, K_OTH, K_OPSI, K_M0, K_REF0),
                           (c1, c2))
        self._pc = pc
        self._piece_series = (np.ascontiguousarray(meta), np.ascontiguousarray(starts[:, 0]),
                              np.ascontiguousarray(ser))
        self.n_fourier = width
        self.n_pieces = len(pieces)
        self.regime = "across breakpoints"
        self.case = "shape across breakpoints (piecewise Chebyshev)"
        self.nutation_period = T
        self.elliptic_parameter = math.nan
        self._finish(c1, c2, 2 * fpi / T, 2 * gpi / T, pc[K_STH], pc[K_OTH])
        self.validity = (f"the nutation crosses {len(inside)} breakpoint(s) of k(u) inside the "
                         "shape's range (Sun angle between "
                         f"{math.degrees(math.acos(min(1.0, -c1))):.6f} and "
                         f"{math.degrees(math.acos(min(1.0, -c2))):.6f} deg): piecewise "
                         "Chebyshev representation, valid for all t")

    def _check_lit_c(self, c, name, turning=False):
        """At u = c (pole frame): ValueError if the flat top is unlit (the model assumes the
        body shielded); True if the shield is fully lit (memo eq. 33), False if partly lit.
        No pressure: no torque, True."""
        if self.P == 0.0:
            return True
        pb = np.array([math.sqrt(max(1 - c * c, 0.0)), 0.0, c])
        mg = np.empty(2)
        GS.lit_margins(pb, self.sc.geom, mg)
        xi = math.degrees(math.acos(max(-1.0, min(1.0, -c))))
        where = "the nutation's turning point" if turning else "the initial state"
        if mg[1] <= 0.0:
            raise ValueError(f"{name}: the flat top is unlit at {where} (Sun angle {xi:.4f} deg "
                             ">= 90 deg); exact_motion needs it lit over the whole nutation "
                             "(Sun angle in [0, 90) deg: fully lit below alpha = "
                             f"{math.degrees(self.sc.alpha):.4f} deg, partly lit above), where "
                             "the memo's model holds")
        return bool(mg[0] > 0.0)

    @staticmethod
    def _bracket(a):
        """(x1, x2, g): the roots of f bracketing x = 0 and the quadratic cofactor."""
        a = [float(v) for v in a]
        coeffs = a[::-1]
        while len(coeffs) > 1 and coeffs[0] == 0.0:
            coeffs = coeffs[1:]
        r = np.roots(coeffs) if len(coeffs) > 1 else np.array([])
        scale = max(abs(v) for v in a[:3]) or 1.0
        tol = 1e-7 * max(1.0, max((abs(z) for z in r), default=1.0))
        real = sorted(z.real for z in r if abs(z.imag) <= tol * max(1.0, abs(z.real)))
        if a[0] == 0.0 and a[1] == 0.0:
            if a[2] >= 0.0:
                raise ValueError("y0: an unstable steady precession (f(c) >= 0 on both sides of "
                                 "a double root); the exact form needs a bounded nutation")
            s, p = 0.0, 0.0
        else:
            lo = [z for z in real if z <= 0.0]
            hi = [z for z in real if z >= 0.0]
            if a[0] == 0.0:          # x = 0 is a turning point: the motion goes the way of f'(0)
                if a[1] > 0:
                    lo, hi = [0.0], [z for z in real if z > tol * 1e-3] or hi
                else:
                    lo, hi = [z for z in real if z < -tol * 1e-3] or lo, [0.0]
            if not lo or not hi:
                raise ValueError("y0: the motion is unbounded in theta (f(c) has no root on one "
                                 "side of the initial state)")
            x1, x2 = max(lo), min(hi)
            s, p = x1 + x2, x1 * x2
        s, p, g, ok = _bairstow(a, s, p)
        if not ok:
            raise ValueError("y0: could not resolve the turning points of the nutation")
        d2 = s * s / 4 - p
        d = math.sqrt(max(d2, 0.0))
        if a[0] == 0.0:
            # one root is x = 0 exactly (p = -a0/g0 = 0): keep it exact
            if s >= 0:
                return 0.0, s, g
            return s, 0.0, g
        x1 = s / 2 - d
        x2 = s / 2 + d
        # the product form is better conditioned for the smaller root
        if abs(x1) < abs(x2) and x2 != 0:
            x1 = p / x2
        elif x1 != 0:
            x2 = p / x1
        return min(x1, 0.0), max(x2, 0.0), g

    # ------------------------------------------------------------------ API
    def state(self, t):
        """(6, len(t)) array: (phi, theta, psi, phi', theta', psi') at times t (s, scalar or array,
        any real t >= 0; t < 0 is accepted too: the motion is reversible)."""
        ta = np.atleast_1d(np.asarray(t, dtype=np.float64))
        if ta.ndim != 1 or not np.all(np.isfinite(ta)):
            raise ValueError("t must be a finite scalar or 1-D array of times (s)")
        if getattr(self, "_branch_error", None):
            raise ValueError(self._branch_error)
        out = np.empty((6, ta.size))
        if self.regime == "partly lit":
            ah, bt, bf, bg = self._chi_series
            chi_kernel(ta, self._pq, ah, bt, bf, bg, out)
        elif self.regime == "crossing":
            cross_kernel(ta, self._pc, *self._cross_series, out)
        elif self.regime == "across breakpoints":
            pieces_kernel(ta, self._pc, *self._piece_series, out)
        else:
            exact_kernel(ta, self._pr, self._bphi, self._bpsi, out)
        return out

    def invariants(self, y):
        """(Omega_z, E = T + V, L . p_hat) at a state y (caller's frame)."""
        from symtop_gen.models.shield import energy_invariants, invariants
        E, Lp = energy_invariants(self.sc, y, self.p_hat, self.P)
        return float(invariants(self.sc, y)[0]), E, Lp

    def closed_form_rates(self):
        """(W_phi, W_psi) of the pole-frame angles from complete elliptic integrals of the third
        kind (Carlson R_J), three-real-roots case only (None otherwise): a cross-check of the
        spectral mean rates.  1/(1 -+ c) = (1/kap)(1 +- (D/kap) w/(a + b w)), w = sn^2."""
        if self.regime != "fully lit":
            return None
        pr = self._pr
        if pr[I_CASE] != 0.0 or pr[I_D] == 0.0:
            return None
        m, nu, D, z3, x1, c0 = pr[I_M], pr[I_NU], pr[I_D], pr[I_Z3], pr[I_X1], pr[I_C0]
        K = float(ellipk(m))
        c1 = c0 + x1
        a_ = 1.0 - z3
        lam = pr[I_LAM] + pr[I_MU] * c0          # L_p / I_xy
        mu = pr[I_MU]
        tot = 0.0
        for sgn, kap, coef in ((-1.0, 1.0 - c1, lam - mu), (1.0, 1.0 + c1, lam + mu)):
            bprime = z3 + sgn * D / kap
            n = -bprime / a_
            rj = float(carlson_rj(0.0, 1.0 - m, 1.0, 1.0 - n))
            integral = (2 * K - sgn * 2 * D / (kap * a_) * rj / 3.0) / kap
            tot += 0.5 * coef * integral
        wphi = tot / (2 * K)
        # psi' = w3 - c phi' = w3 - (lam - mu c) c/(1 - c^2); c/(1-c^2) = (1/2)(1/(1-c) - 1/(1+c))
        tot_c = 0.0
        for sgn, kap, coef in ((-1.0, 1.0 - c1, 0.5 * (lam - mu)), (1.0, 1.0 + c1, -0.5 * (lam + mu))):
            bprime = z3 + sgn * D / kap
            n = -bprime / a_
            rj = float(carlson_rj(0.0, 1.0 - m, 1.0, 1.0 - n))
            tot_c += coef * (2 * K - sgn * 2 * D / (kap * a_) * rj / 3.0) / kap
        # c phi' = (lam - mu c) c/(1-c^2) = mu + (lam - mu)/(2(1-c)) - (lam + mu)/(2(1+c))
        wpsi = pr[I_W3] - (mu + tot_c / (2 * K))
        return wphi, wpsi


class ShapeExactMotion(ExactMotion):
    """The exact motion of any axisymmetric shape (symtop_gen.AxisymmetricSpacecraft) with
    p_hat fixed (beyond the memo): K = P k(u) (z_hat x p_hat_body) has the potential
    V(u) = -P int k du, so the motion reduces to quadratures as for the partly lit shield
    (ExactMotion's chi representation), with k the shape's closed forms and V by Gauss
    quadrature between its breakpoints.  Attributes and state(t) as ExactMotion's; regime
    "partly lit" (the quadrature representation) or "across breakpoints" (Chebyshev pieces).

    Supported: the whole nutation inside the shape's range -- between two breakpoints of k
    (where k is analytic: the chi series) or across breakpoints (regime "across
    breakpoints": Chebyshev pieces between the breakpoints' chi, see pieces_kernel) --, a
    bounded nutation with theta' or phi' off the steady value, theta
    away from 0 and pi about p_hat, P > 0.  Otherwise ValueError naming y0."""

    def __init__(self, sc, y0, p_hat, P):
        from symtop_gen.models.shape import AxisymmetricSpacecraft
        if not isinstance(sc, AxisymmetricSpacecraft):
            raise ValueError(f"sc must be a symtop_gen.AxisymmetricSpacecraft, got "
                             f"{type(sc).__name__}")
        y0 = check_state(y0)
        p_hat = check_unit_vector("p_hat", p_hat)
        P = check_pressure(P)
        if P == 0.0:
            raise ValueError("P must be > 0 for the exact motion of a shape (P = 0: the free "
                             "top, use st.FAME's exact_motion or a propagator)")
        self.sc, self.y0, self.p_hat, self.P = sc, y0.copy(), p_hat.copy(), P
        M, sf, sth, ph0, th0, ps0, dph0, dth0, c0, s0, w3, ext = self._to_pole(y0, p_hat)
        self._shape_q = sc.k_params()
        self._u_limits = sc.u_range
        self._check_lit_c(c0, "y0")
        # the quartic of the tangent torque P (k1 u + k0) at u = c0: only the scale of the
        # first bracketing step of the turning points
        h = 1e-7
        lo, hi = sc.u_range
        ua, ub = max(lo, c0 - h), min(hi, c0 + h)
        self.k1 = float((sc.k(ub, 1.0) - sc.k(ua, 1.0)) / (ub - ua))
        self.k0 = float(sc.k(c0, 1.0) - self.k1 * c0)
        self._st = np.array([c0, s0, dth0, dph0, w3])
        self._map = (sf, sth, ext, M, ph0, th0, ps0)
        a = np.empty(5)
        GE.quartic_coefficients(self._st, sc.inertia, np.array([P, self.k1, self.k0]), a)
        self.quartic = a.copy()
        self._init_partly_lit()

    def _check_lit_c(self, c, name, turning=False):
        lo, hi = self.sc.u_range
        if not lo <= c <= hi:
            where = "the nutation's turning point" if turning else "the initial state"
            raise ValueError(f"{name}: u = {c:.9g} at {where} is outside the shape's range "
                             f"[{lo:.9g}, {hi:.9g}], where part of it would shade another")
        return False

    def invariants(self, y):
        """(Omega_z, E = T + V, L . p_hat) at a state y (caller's frame), V the shape's
        potential (AxisymmetricSpacecraft.potential)."""
        from symtop_gen.generated import invariants as GI
        from symtop_gen.models.shield import body_direction
        y = np.ascontiguousarray(y, dtype=np.float64)
        inv = np.empty(6)
        GI.invariants(y, self.sc.inertia, inv)
        lo, hi = self.sc.u_range
        u = min(max(float(body_direction(y[0], y[1], y[2], self.p_hat)[2]), lo), hi)
        return float(inv[0]), float(inv[1] + self.sc.potential(u, self.P)), \
            float(np.dot(inv[3:6], self.p_hat))

    def closed_form_rates(self):
        return None


def exact_motion(sc, y0, p_hat, P):
    """The exact solution of the memo's model with p_hat fixed (beyond the memo): an
    ExactMotion (nutation_period, mean_precession_rate, mean_spin_rate, turning_points,
    state(t), regime, stop_time, validity).

    Supported: a nutation wholly fully lit (Sun angle < alpha at both turning points: the
    elliptic closed form), wholly partly lit (Sun angle between alpha and 90 deg: quadrature
    representation) or crossing alpha (piecewise Chebyshev), the flat top lit, theta away from 0 and pi about p_hat, a bounded
    nutation; specular and diffuse optics; any fixed p_hat; P >= 0.  Otherwise ValueError naming
    the parameter and what is supported.  A nutation crossing the lit / partly lit boundary
    is represented piecewise (regime "crossing").  For an axisymmetric shape
    (st.AxisymmetricSpacecraft): ShapeExactMotion."""
    from symtop_gen.models.shape import AxisymmetricSpacecraft
    if isinstance(sc, AxisymmetricSpacecraft):
        return ShapeExactMotion(sc, y0, p_hat, P)
    return ExactMotion(sc, y0, p_hat, P)
