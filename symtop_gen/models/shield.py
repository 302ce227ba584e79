"""What every symmetric-top model shares, over generated/: the pressure direction in body
components (memo eq. 37), the lit margins (eq. 33) and the checks built on them, the torque
(eqs. 47, 49, and the partly lit closed form), the fused right-hand side (eqs. 18, 51-54), its
parameter vector and validity events, and the invariants (eqs. 14, 20).

No physics is written here: every formula is a generated function (``make derive``).  Frames:
``p_hat`` is the unit direction of momentum flow (away from the Sun) in reference-frame
components; torques are in body components; y = (phi, theta, psi, phi', theta', psi').
"""
import math

import numba
import numpy as np

from symtop_gen.generated import constants as C
from symtop_gen.generated import exact as GE
from symtop_gen.generated import invariants as GI
from symtop_gen.generated import partly_lit as GPL
from symtop_gen.generated import shield_torque as GS
from symtop_gen.generated import symtop_rhs as GR
from symtop_gen.models.spacecraft import (THETA_MIN, Spacecraft, as_float_array, check_pressure,
                                          check_state, check_unit_vector, _finite)


PARTS = ("cone", "top", "total")
N_P = len(C.PARAMS)          # the fused RHS's own parameters; geom follows them
EVENT_NAMES = ("shield_partly_lit", "top_unlit", "theta_singular")


def _check_sc(sc):
    if not isinstance(sc, Spacecraft):
        raise ValueError(f"sc must be a symtop_gen.Spacecraft, got {type(sc).__name__}")
    return sc


def body_direction(phi, theta, psi, p_hat):
    """memo eq. (37): p_hat (unit vector, reference components) in body components at the
    Euler angles (phi, theta, psi), rad.  Returns shape (3,), a unit vector.

    Raises ValueError when an angle is not finite or p_hat is not a finite unit 3-vector."""
    angles = np.array([_finite("phi", phi), _finite("theta", theta), _finite("psi", psi)])
    out = np.empty(3)
    GS.body_direction(angles, check_unit_vector("p_hat", p_hat), out)
    return out


def lit_margins(sc, pb):
    """(min cos chi over the cone, cos chi of the top), memo eq. (33)."""
    out = np.empty(2)
    GS.lit_margins(pb, sc.geom, out)
    return out


def sun_angle(pb):
    """Angle between the body z axis and the Sun (-p_hat), rad."""
    return math.acos(max(-1.0, min(1.0, -float(pb[2]))))


def check_lit(sc, pb, part="total", name="p_hat"):
    """Raise ValueError if the closed forms of memo eqs. (47), (49) do not hold at this state.
    ``name``: what sets the Sun angle at the caller (its state and p_hat), named in the error."""
    m = lit_margins(sc, pb)
    xi = sun_angle(pb)
    if m[1] <= 0.0:
        raise ValueError(
            f"{name}: the flat top is unlit (Sun angle {math.degrees(xi):.3f} deg >= 90 deg); the "
            "model assumes the body is shielded, valid range: Sun angle in [0, 90) deg")
    if part != "top" and m[0] <= 0.0:
        raise ValueError(
            f"{name}: the shield is not fully lit (Sun angle {math.degrees(xi):.4f} deg >= cone "
            f"angle alpha = {math.degrees(sc.alpha):.4f} deg); the fully lit closed form (memo "
            "eqs. 33, 47) is valid for Sun angle < alpha")


def torque(sc, phi, theta, psi, p_hat, P, part="total"):
    """Body-frame torque (N m, shape (3,)) of pressure P (N/m^2) flowing along p_hat (ref frame).

    part: "cone" (memo eq. 47), "top" (eq. 49) or "total".  A partly lit shield (Sun angle >
    alpha) uses the lit-arc closed form (generated/partly_lit.py).  Raises ValueError
    where the model is invalid: the flat top unlit (the body is no longer shielded).
    An AxisymmetricSpacecraft (a shape of bands) gives its own torque (sc.torque)."""
    if getattr(sc, "is_axisymmetric_shape", False):
        return sc.torque(phi, theta, psi, p_hat, P, part)
    _check_sc(sc)
    if part not in PARTS:
        raise ValueError(f"part must be one of {PARTS}, got {part!r}")
    phi, theta, psi = (_finite(n, v) for n, v in (("phi", phi), ("theta", theta), ("psi", psi)))
    p_hat = check_unit_vector("p_hat", p_hat)
    P = check_pressure(P)
    pb = body_direction(phi, theta, psi, p_hat)
    check_lit(sc, pb, "top", "phi, theta, psi / p_hat")
    out = np.empty(3)
    fn = {"cone": GS.torque_cone, "top": GS.torque_top, "total": GS.torque_total}[part]
    if part != "top" and lit_margins(sc, pb)[0] <= 0.0:        # partly lit
        fn = {"cone": GPL.torque_cone_partial, "total": GPL.torque_total_any}[part]
    fn(pb, sc.geom, P, out)
    return out


def params_vector(sc, p_hat, P):
    """Parameters of generated rhs_symtop (constants.PARAMS) followed by geom (for events).

    Returns a float array of shape (16,): I_xy, I_z (kg m^2), p_X, p_Y, p_Z (unit vector,
    reference components), P (N/m^2), k1, k0 (the torque coefficients, m^3, so that the fully
    lit torque is P (k1 p_z + k0)(z x p_body)), then sc.geom (constants.GEOM: a, b, h in m,
    alpha in rad, A_C, A_T, D_C, D_T).  It does not validate p_hat or P (st.simulate does)."""
    k = np.empty(2)
    GS.torque_coefficients(sc.geom, k)
    head = np.array([sc.I_xy, sc.I_z, p_hat[0], p_hat[1], p_hat[2], P, k[0], k[1]])
    return np.concatenate([head, sc.geom])


def rhs(t, y, sc, p_hat, P):
    """dy/dt, shape (6,): memo eqs. (18), (51)-(54) with the shield and top (partly lit shield:
    generated rhs_symtop_any; the top must be lit).

    Raises ValueError naming the argument (sc, t, y, p_hat, P) for invalid input, and when the
    flat top is unlit at y (outside the model)."""
    _check_sc(sc)
    _finite("t", t)
    y = check_state(y)
    p_hat = check_unit_vector("p_hat", p_hat)
    P = check_pressure(P)
    fn = fully_lit_functions(p_hat)[0]
    if P > 0:
        pb = body_direction(y[0], y[1], y[2], p_hat)
        check_lit(sc, pb, "top", "y / p_hat")
        if lit_margins(sc, pb)[0] <= 0.0:                      # partly lit
            fn = GPL.rhs_symtop_any
    out = np.empty(6)
    fn(float(t), y, params_vector(sc, p_hat, P), out)
    return out


#: what the Taylor forms' validity events for p_hat along Z depend on (generated
#: validity_margins_z, and validity_margins_scaled with p_X = p_Y = 0: memo eq. 33 either way;
#: |p_Z| = 1; the fixed-Sun forms and the Sun-line ones, whose state also has theta in row 1;
#: and a shape's piece events u - lo, hi - u with u = p_Z cos(theta), shape_taylor):
#: theta only, with Lipschitz constant 1 (tests/test_taylor_partly_lit.py checks both claims).
#: The cone margin -p_Z cos(theta) sin(alpha) - cos(alpha) |p_Z sin(theta)| has |d/dtheta| <=
#: sin(alpha) |sin(theta)| + cos(alpha) |cos(theta)| <= 1 (Cauchy-Schwarz, 0 < alpha < pi/2);
#: the top margin -p_Z cos(theta) and |sin(theta)| - THETA_MIN have |d/dtheta| <= 1.  So the
#: Taylor core (event_reach) certifies a step whose theta polynomial cannot reach any margin,
#: and looks closer only near the boundary, where an excursion shorter than a step can hide.
EVENT_REACH_Z = ((1,), 1.0)


@numba.njit(cache=True)
def validity_events(y, p_ref, P, geom, out):
    """out = (min cos chi on the cone, cos chi of the top, |sin theta| - THETA_MIN): the fully
    lit Euler-angle model holds while all three are > 0 (the lit ones only matter if P > 0)."""
    GS.validity_margins(y, p_ref, geom, out)        # generated: memo eq. (33), |sin theta|
    if not P > 0.0:
        out[0] = 1.0
        out[1] = 1.0
    out[2] -= THETA_MIN


@numba.njit(cache=True)
def symtop_events(t, y, p, out):
    """Validity events of the fully lit Euler-angle model (> 0 while valid), p as rhs_symtop's."""
    validity_events(y, p[2:5], p[5], p[N_P:], out)


@numba.njit(cache=True)
def symtop_events_z(t, y, p, out):
    """symtop_events for p_hat along Z (p[2] = p[3] = 0): the generated margins with
    p_X = p_Y = 0 substituted (no phi, two libm calls fewer)."""
    GS.validity_margins_z(y, p[2:5], p[N_P:], out)
    if not p[5] > 0.0:
        out[0] = 1.0
        out[1] = 1.0
    out[2] -= THETA_MIN


def along_z(p_hat):
    """True when p_hat is exactly along the reference Z axis (p_X = p_Y = 0)."""
    return float(p_hat[0]) == 0.0 and float(p_hat[1]) == 0.0


def fully_lit_functions(p_hat):
    """(rhs, events) of the fully lit model (memo eqs. 18, 51-54) for this p_hat: generated
    rhs_symtop_z / validity_margins_z (p_X = p_Y = 0 substituted: phi drops out, 41 operations
    and two libm calls instead of 59 and four) when p_hat is along Z, else rhs_symtop.  Chosen
    here, per run, not by a branch inside compiled code (which would keep the compiler from
    inlining either)."""
    return fully_lit_pair(along_z(p_hat))


def fully_lit_pair(p_along_z):
    """(rhs, events): the p_hat-along-Z pair if p_along_z, else the general one."""
    return (GR.rhs_symtop_z, symtop_events_z) if p_along_z else (GR.rhs_symtop, symtop_events)


def invariants(sc, y):
    """(Omega_z, kinetic energy, |L|, L_ref x, y, z) at state y (memo eqs. 14, 20).

    y is (phi, theta, psi, phi', theta', psi') in rad, rad/s.  Returns shape (6,): Omega_z in
    rad/s, the kinetic energy in J, |L| and the angular momentum's reference-frame components
    in kg m^2/s.  Raises ValueError for a y that is not a finite (6,) state, TypeError for an
    sc that is not a Spacecraft."""
    _check_sc(sc)
    y = as_float_array("y", y)
    if y.shape != (6,) or not np.all(np.isfinite(y)):
        raise ValueError(f"y must be a finite state of shape (6,) = (phi, theta, psi, phi', "
                         f"theta', psi'), got {y!r}")
    return _invariants(sc, y)


def _invariants(sc, y):
    out = np.empty(6)
    GI.invariants(np.ascontiguousarray(y, dtype=np.float64), sc.inertia, out)
    return out


def potential(sc, u, P):
    """V(u) = -int k du (J), the potential of the shield torque K = -V'(u) (z_hat x p_hat),
    u = z_hat . p_hat (beyond the memo; derive/exact.py proves K has this form and that
    E = T + V is conserved).  Fully lit (u < -cos(alpha)): generated potential_fully_lit,
    -P (k1 u^2/2 + k0 u) exactly (memo eqs. 47, 49); partly lit: that value at the boundary u_b = -cos(alpha) plus
    -int_{u_b}^{u} k_any du by 24-point Gauss-Legendre in s, u = u_b + (u - u_b) s^2 (k_any from
    generated torque_total_any has a (u - u_b)^(3/2) term at the boundary, derive/partly_lit.py;
    the substitution makes the integrand smooth).  Valid while the top is lit (u < 0)."""
    k = np.empty(2)
    GS.torque_coefficients(sc.geom, k)
    kk = np.array([P, k[0], k[1]])
    ub = -math.cos(sc.alpha)
    if u <= ub or P == 0.0:
        return float(GE.potential_fully_lit(u, kk))
    v = GE.potential_fully_lit(ub, kk)
    xg, wg = np.polynomial.legendre.leggauss(24)
    out = np.empty(3)
    acc = 0.0
    for xi, wi in zip(xg, wg):
        sq = (xi + 1) / 2                         # s in (0, 1), weight wi / 2
        uu = ub + (u - ub) * sq * sq
        q = math.sqrt(max(1.0 - uu * uu, 0.0))
        GPL.torque_total_any(np.array([q, 0.0, uu]), sc.geom, P, out)
        acc += wi / 2 * (out[1] / q) * 2 * sq     # K = k (z x p): K_y = k p_x; du = 2 (u-u_b) s ds
    return v - acc * (u - ub)


def energy_invariants(sc, y, p_hat, P):
    """(E = T + V(u), L . p_hat) at state y (J, kg m^2/s): conserved along every run with p_hat
    fixed (beyond the memo, derive/exact.py; memo eqs. 14, 37, 47, 49)."""
    y = np.asarray(y, dtype=np.float64)
    p_hat = np.asarray(p_hat, dtype=np.float64)
    k = np.empty(2)
    GS.torque_coefficients(sc.geom, k)
    out = np.empty(2)
    kk = np.array([P, k[0], k[1]])
    GE.energy_Lp(y, sc.inertia, p_hat, kk, out)
    u = float(body_direction(y[0], y[1], y[2], p_hat)[2])
    if P > 0 and u > -math.cos(sc.alpha):        # partly lit: V by quadrature replaces the fully lit V
        out[0] += potential(sc, u, P) - GE.potential_fully_lit(u, kk)
    return float(out[0]), float(out[1])


def _drift(sc, y0, y1, P, p_hat=None):
    """Relative drifts of the run's integrals: axial_rate (Omega_z, eq. 20); torque-free:
    energy (kinetic) and angular_momentum (|L|); under torque with p_hat given: energy
    (T + V(u)) and L_p (L . p_hat, relative to |L|) -- exact integrals of the model
    (derive/exact.py)."""
    i0, i1 = _invariants(sc, y0), _invariants(sc, y1)
    rel = lambda a, b: abs(b - a) / max(abs(a), 1e-300)  # noqa: E731
    d = {"axial_rate": rel(i0[0], i1[0])}          # K_z = 0 for the shield torques (eq. 20)
    if P == 0.0:
        d["energy"] = rel(i0[1], i1[1])
        d["angular_momentum"] = rel(i0[2], i1[2])
    if p_hat is not None:
        E0, L0 = energy_invariants(sc, y0, p_hat, P)
        E1, L1 = energy_invariants(sc, y1, p_hat, P)
        if P != 0.0:
            d["energy"] = rel(E0, E1)
        d["L_p"] = abs(L1 - L0) / max(abs(i0[2]), 1e-300)
    return d
