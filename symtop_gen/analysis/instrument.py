"""What the instrument sees: viewports, scan phase, star transits, timing and attitude errors.

Beyond the memo.  The geometry (viewport directions, scan phase, the transit
condition, ecliptic coordinates, the angle between two axes) is generated from
derive/instrument.py into generated/instrument.py; this module only validates, samples and
root-finds.

Frames.  The reference frame is the Sun-line frame (+Z toward the Sun, +Y ecliptic north,
X = Y x Z, orbital velocity along -X), which the dynamics treat as inertial (as the memo does:
the Sun's ~0.986 deg/day motion along the ecliptic is neglected over the runs here).  A
direction u has ecliptic latitude asin(u_Y) and ecliptic longitude
lambda = lambda_sun + atan2(u_X, u_Z): +Z is the Sun's longitude, +X is 90 deg east of it.

Transits are found on a *sampled* solution (t, y) with y = (angles, rates): between samples
the Euler angles are cubic Hermite interpolants (values and derivatives are both in y), and the
transit function g_k = s.(z x v_k) is root-found on them (bisection to 1e-9 s).  The samples
must be dense enough that the scan phase moves by less than pi/4 between them.

FAME's basic angle (between its two viewports) is 84.3 deg: :data:`FAME_BASIC_ANGLE`.
"""
import math

import numba
import numpy as np

from symtop_gen.generated import instrument as GI

FAME_BASIC_ANGLE = math.radians(84.3)


def _check_basic(basic_angle):
    b = float(basic_angle)
    if not (math.isfinite(b) and 0.0 < b < math.pi):
        raise ValueError(f"basic_angle must be in (0, pi) rad, got {basic_angle!r}")
    return b


def _check_samples(t, y):
    t = np.ascontiguousarray(t, dtype=np.float64)
    y = np.ascontiguousarray(y, dtype=np.float64)
    if t.ndim != 1 or t.size < 2 or np.any(np.diff(t) <= 0) or not np.all(np.isfinite(t)):
        raise ValueError("t must be a strictly increasing finite 1-D array of >= 2 times")
    if y.shape != (6, t.size) or not np.all(np.isfinite(y)):
        raise ValueError(f"y must be a finite array of shape (6, len(t)) = (6, {t.size}), got "
                         f"{y.shape}")
    dpsi = np.abs(y[5, :-1]) + np.abs(y[3, :-1])
    if np.any(dpsi * np.diff(t) > math.pi / 4):
        raise ValueError("t: samples too sparse for transit finding: the scan phase must move "
                         "by < pi/4 between samples (valid: dt < pi/(4 |psi' + phi'|))")
    return t, y


@numba.njit(cache=True)
def spin_axes(y):
    """(k, 3): spin axis (ref frame) at every sample of y (6, k)."""
    k = y.shape[1]
    out = np.empty((k, 3))
    a = np.empty(3)
    for j in range(k):
        a[0], a[1], a[2] = y[0, j], y[1, j], y[2, j]
        GI.spin_axis(a, out[j])
    return out


@numba.njit(cache=True)
def _viewports(y, basic):
    k = y.shape[1]
    out = np.empty((k, 6))
    a = np.empty(3)
    for j in range(k):
        a[0], a[1], a[2] = y[0, j], y[1, j], y[2, j]
        GI.viewports(a, basic, out[j])
    return out


def viewport_directions(y, basic_angle=FAME_BASIC_ANGLE):
    """(k, 2, 3): the two viewports' directions (ref frame) at every sample of y (6, k)."""
    basic = _check_basic(basic_angle)
    y = np.ascontiguousarray(y, dtype=np.float64)
    return _viewports(y, basic).reshape(-1, 2, 3)


def ecliptic(u):
    """(lambda - lambda_sun, beta) in rad, shape (..., 2), for unit vectors u (..., 3)."""
    u = np.asarray(u, dtype=np.float64)
    flat = u.reshape(-1, 3)
    out = np.empty((flat.shape[0], 2))
    for j in range(flat.shape[0]):
        GI.ecliptic_lonlat(flat[j], out[j])
    return out.reshape(u.shape[:-1] + (2,))


def star_direction(lon_rel, lat):
    """Unit vector (Sun-line frame) of a star at ecliptic longitude lambda_sun + lon_rel, lat."""
    for n, v in (("lon_rel", lon_rel), ("lat", lat)):
        if not math.isfinite(float(v)):
            raise ValueError(f"{n} must be finite rad, got {v!r}")
    if abs(float(lat)) > math.pi / 2:
        raise ValueError(f"lat must be in [-pi/2, pi/2] rad, got {lat!r}")
    out = np.empty(3)
    GI.star_direction(np.array([float(lon_rel), float(lat)]), out)
    return out


def scan_phases(y, basic_angle=FAME_BASIC_ANGLE):
    """(k, 2): the viewports' scan phases (rad, from the scan plane's ascending node)."""
    basic = _check_basic(basic_angle)
    y = np.ascontiguousarray(y, dtype=np.float64)
    out = np.empty((y.shape[1], 2))
    for j in range(y.shape[1]):
        GI.scan_phase(y[:3, j].copy(), basic, out[j])
    return out


@numba.njit(cache=True)
def attitude_angles(y_ref, y):
    """(k,): angle (rad) between the spin axes of two sampled solutions (6, k) each."""
    za = spin_axes(y_ref)
    zb = spin_axes(y)
    k = za.shape[0]
    out = np.empty(k)
    for j in range(k):
        out[j] = GI.angle_between(za[j], zb[j])
    return out


@numba.njit(cache=True)
def _hermite_angles(t, ta, tb, y, j, out):
    """Cubic Hermite interpolation of the Euler angles between samples j and j+1."""
    h = tb - ta
    s = (t - ta) / h
    h00 = (1 + 2 * s) * (1 - s) * (1 - s)
    h10 = s * (1 - s) * (1 - s)
    h01 = s * s * (3 - 2 * s)
    h11 = s * s * (s - 1)
    for i in range(3):
        out[i] = (h00 * y[i, j] + h10 * h * y[i + 3, j] + h01 * y[i, j + 1]
                  + h11 * h * y[i + 3, j + 1])


@numba.njit(cache=True)
def _g(t, tt, y, j, star, basic, k, ang, buf):
    _hermite_angles(t, tt[j], tt[j + 1], y, j, ang)
    GI.transit_functions(ang, star, basic, buf)
    return buf[k]


@numba.njit(cache=True)
def _transit_in(tt, y, j, star, basic, k, ang, buf, tol):
    """Root of g_k in [t_j, t_{j+1}] if g_k falls through 0 there with s.v_k > 0, else NaN."""
    a, b = tt[j], tt[j + 1]
    ga = _g(a, tt, y, j, star, basic, k, ang, buf)
    gb = _g(b, tt, y, j, star, basic, k, ang, buf)
    if not (ga > 0.0 and gb <= 0.0):
        return np.nan
    if buf[2 + k] <= 0.0:           # s.v_k at t_{j+1}: the star is behind the viewport
        return np.nan
    while b - a > tol:
        c = 0.5 * (a + b)
        gc = _g(c, tt, y, j, star, basic, k, ang, buf)
        if gc > 0.0:
            a = c
        else:
            b = c
    return 0.5 * (a + b)


@numba.njit(cache=True)
def _transits(tt, y, star, basic, sin_tol, tol):
    n = tt.shape[0]
    res = np.full((2, n), np.nan)
    cnt = np.zeros(2, np.int64)
    ang = np.empty(3)
    buf = np.empty(5)
    for j in range(n - 1):
        for k in range(2):
            r = _transit_in(tt, y, j, star, basic, k, ang, buf, tol)
            if r == r:
                _g(r, tt, y, j, star, basic, k, ang, buf)
                if abs(buf[4]) <= sin_tol:
                    res[k, cnt[k]] = r
                    cnt[k] += 1
    return res, cnt


def transit_times(t, y, star, basic_angle=FAME_BASIC_ANGLE, half_width=math.radians(0.5),
                  tol=1e-9):
    """Transit times (s) of a star (unit vector, ref frame) through viewport 1 and viewport 2.

    Returns (t1, t2): the times at which the star lies in the half-plane of the spin axis and
    that viewport, with its across-scan angle |asin(s.z)| <= half_width (rad, in (0, pi/2])."""
    t, y = _check_samples(t, y)
    basic = _check_basic(basic_angle)
    star = np.asarray(star, dtype=np.float64)
    if star.shape != (3,) or abs(np.linalg.norm(star) - 1) > 1e-9:
        raise ValueError("star must be a unit 3-vector (ref frame)")
    if not 0 < half_width <= math.pi / 2:
        raise ValueError(f"half_width must be in (0, pi/2] rad, got {half_width!r}")
    if not tol > 0:
        raise ValueError(f"tol must be > 0 s, got {tol!r}")
    res, cnt = _transits(t, y, star, basic, math.sin(half_width), float(tol))
    return res[0, :cnt[0]].copy(), res[1, :cnt[1]].copy()


@numba.njit(cache=True)
def _timing_errors(tt, y_ref, y, idx, basic, w, tol):
    m = idx.shape[0]
    out = np.full((m, 2), np.nan)
    ang = np.empty(3)
    buf = np.empty(5)
    vp = np.empty(6)
    star = np.empty(3)
    n = tt.shape[0]
    for i in range(m):
        j0 = idx[i]
        ang[0], ang[1], ang[2] = y_ref[0, j0], y_ref[1, j0], y_ref[2, j0]
        GI.viewports(ang, basic, vp)
        for k in range(2):
            star[0], star[1], star[2] = vp[3 * k], vp[3 * k + 1], vp[3 * k + 2]
            best = np.nan
            for j in range(max(0, j0 - w), min(n - 1, j0 + w)):
                r = _transit_in(tt, y, j, star, basic, k, ang, buf, tol)
                if r == r and (best != best or abs(r - tt[j0]) < abs(best - tt[j0])):
                    best = r
            out[i, k] = best - tt[j0]
    return out


def timing_errors(t, y_ref, y, every=1, basic_angle=FAME_BASIC_ANGLE, tol=1e-9):
    """Along-scan timing errors (s), shape (m, 2), of stars planted on the noise-free scan.

    At every ``every``-th sample time t_j a star is placed at each noise-free viewport
    direction v_k(t_j) (so its noise-free transit time is t_j exactly); the error is its
    transit time through the same viewport in the perturbed run y minus t_j.  Both runs must be
    sampled at the same times t; stars are planted from a quarter spin after the first sample to
    a quarter spin before the last.  Returns (t_stars, errors); NaN where no transit is found
    within a quarter spin period."""
    t, y_ref = _check_samples(t, y_ref)
    _, y = _check_samples(t, y)
    basic = _check_basic(basic_angle)
    if int(every) < 1:
        raise ValueError(f"every must be an int >= 1, got {every!r}")
    dt = float(np.min(np.diff(t)))
    spin = float(np.max(np.abs(y_ref[5]) + np.abs(y_ref[3])))
    w = max(2, int(math.ceil((math.pi / 2) / (spin * dt))))
    if t.size <= 2 * w:
        raise ValueError(f"t: need more than {2 * w} samples (half a spin period each side)")
    idx = np.arange(w, t.size - w, int(every), dtype=np.int64)
    return t[idx], _timing_errors(t, y_ref, y, idx, basic, w, float(tol))
