"""Design figures of the fully lit, specular shield: the fast-top precession rate (memo eq. 57),
the nulling cone angle (eqs. 60-61) and the cone angle for a wanted precession period."""
import math

import numpy as np

from symtop_gen.generated import precession as GP
from symtop_gen.models.shield import _check_sc, body_direction, check_lit, sun_angle
from symtop_gen.models.spacecraft import check_pressure, check_theta, check_unit_vector, _finite


def nulling_angle(sc, tol=1e-13):
    """memo eqs. (60)-(61): the cone angle alpha (rad) nulling the precession, the root of
    G(alpha) = 0 nearest below pi/2.  Raises ValueError when there is none in (0, pi/2]."""
    _check_sc(sc)
    if sc.diffuse_cone or sc.diffuse_top:
        raise ValueError("sc: nulling_angle (memo eq. 61) is derived for the specular model; "
                         "diffuse_cone and diffuse_top must be 0")
    g = sc.geom[[0, 1, 2, 3, 4, 5]]
    out = np.empty(2)

    def f(al):
        GP.nulling_residual(al, g, out)
        return out[0], out[1]

    grid = np.linspace(math.pi / 2, 1e-6, 4001)
    prev = f(grid[0])[0]
    if prev == 0.0:
        return math.pi / 2
    for lo, hi in zip(grid[1:], grid[:-1]):
        cur = f(lo)[0]
        if cur == 0.0 or (cur > 0) != (prev > 0):
            from scipy.optimize import brentq
            root = brentq(lambda al: f(al)[0], lo, hi, xtol=tol, rtol=4 * np.finfo(float).eps)
            return float(root)
        prev = cur
    raise ValueError("sc: no cone angle alpha in (0, pi/2] nulls the precession for this "
                     "geometry (G(alpha) of memo eq. 61 has no root there)")


def precession_rate(sc, theta, spin_rate, p_hat, P, phi=0.0):
    """memo eq. (57): the fast-top precession rate Omega_phi (rad/s) at inclination theta,
    node phi, spin rate Omega_psi = psi' (rad/s), for the fully lit shield (specular model)."""
    _check_sc(sc)
    theta = check_theta(theta)
    spin_rate = _finite("spin_rate", spin_rate)
    if spin_rate == 0.0:
        raise ValueError("spin_rate must be nonzero (the fast-top result, memo eq. 57, divides by it)")
    p_hat = check_unit_vector("p_hat", p_hat)
    P = check_pressure(P)
    phi = _finite("phi", phi)
    pb = body_direction(phi, theta, 0.0, p_hat)
    check_lit(sc, pb, name="theta, phi / p_hat")
    if sc.diffuse_cone or sc.diffuse_top:
        raise ValueError("sc: precession_rate (memo eq. 57) is derived for the specular model; "
                         "diffuse_cone and diffuse_top must be 0")
    return float(GP.precession_rate(theta, phi, spin_rate, sc.geom, sc.inertia, p_hat, P))


def cone_angle_for(sc, precession_period, theta, spin_rate, p_hat, P, phi=0.0):
    """The cone angle alpha (rad) giving a wanted precession period (s) by memo eq. (57)
    (beyond the memo): the inverse of precession_rate in alpha.

    precession_period is signed: > 0 for precession in the sense of the flat shield's
    (alpha = pi/2), < 0 for the opposite sense; the nulling angle is the infinite-period case.
    Only shields fully lit at this Sun angle are considered (alpha above the Sun angle); of
    several solutions the one nearest pi/2 is returned.  ValueError when none exists."""
    _check_sc(sc)
    T = _finite("precession_period", precession_period)
    if T == 0.0:
        raise ValueError("precession_period must be nonzero (s); use nulling_angle for an "
                         "infinite period")
    theta = check_theta(theta)
    spin_rate = _finite("spin_rate", spin_rate)
    if spin_rate == 0.0:
        raise ValueError("spin_rate must be nonzero")
    p_hat = check_unit_vector("p_hat", p_hat)
    P = check_pressure(P)
    if P == 0.0:
        raise ValueError("P must be > 0 N/m^2 for cone_angle_for: with no pressure there is no "
                         "precession to set")
    pb = body_direction(phi, theta, 0.0, p_hat)
    xi = sun_angle(pb)
    if xi >= math.pi / 2:
        raise ValueError("theta/p_hat: the flat top is unlit at this Sun angle "
                         f"({math.degrees(xi):.3f} deg >= 90 deg)")
    flat_sense = math.copysign(1.0, precession_rate(sc.replace(alpha=math.pi / 2), theta,
                                                   spin_rate, p_hat, P, phi))
    want = flat_sense * 2 * math.pi / T
    g = sc.geom.copy()

    def f(al):
        g[3] = al
        return GP.precession_rate(theta, phi, spin_rate, g, sc.inertia, p_hat, P) - want

    lo_lim = xi + 1e-9
    grid = np.linspace(math.pi / 2, lo_lim, 2001)
    prev = f(grid[0])
    if prev == 0.0:
        return math.pi / 2
    from scipy.optimize import brentq
    for lo, hi in zip(grid[1:], grid[:-1]):
        cur = f(lo)
        if (cur > 0) != (prev > 0):
            return float(brentq(f, lo, hi, xtol=1e-14, rtol=4 * np.finfo(float).eps))
        prev = cur
    raise ValueError(
        f"precession_period: no cone angle alpha in ({math.degrees(xi):.3f}, 90] deg (fully lit at "
        f"this Sun angle) gives a precession period of {T:.6g} s; at this spin_rate, theta and P "
        f"the reachable rates span "
        f"[{min(f(a) + want for a in grid):.4g}, {max(f(a) + want for a in grid):.4g}] rad/s "
        "(signed, flat-shield sense positive)")
