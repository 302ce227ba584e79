"""Torque of the pressure on one band of an axisymmetric shape: fully lit, partly lit, dark.

Beyond the memo: the memo's cone (eqs. 40-48) and flat top (eqs. 49-50) are two special bands.

A band is the thin two-sided surface swept about the body z axis by the straight segment from
(r0, z0) to (r1, z1) (metres; origin at the centre of mass).  With s in [0, 1] along the segment
and the azimuth gamma, its points are

    X(s, gamma) = (r cos gamma, r sin gamma, z),   r = r0 + s dr,  z = z0 + s dz,
    dr = r1 - r0,  dz = z1 - z0,  L = sqrt(dr^2 + dz^2),

and dX/ds x dX/dgamma = r (-dz cos gamma, -dz sin gamma, dr) = r L n_hat: the area element is
dS = r L ds dgamma and n_hat = (-dz cos gamma, -dz sin gamma, dr)/L is the normal of the band's
*front* face (the left of the segment's direction in the (r, z) half-plane: a segment drawn
outwards, dr > 0, has its front facing +z).  The back face has normal -n_hat.  Face sigma
(+1 front, -1 back) has the unit normal N = sigma n_hat.

Force on an element (derive/surface_force.py, memo eqs. 31, 35, with the Lambertian term): on a
lit face (cos chi = -p_hat . N > 0) a fraction A is mirrored, D re-emitted diffusely, the rest
1 - A - D absorbed.  Thermal re-emission of the absorbed part (McInnes, Solar Sailing, 1999,
sec. 2.6.2, the non-ideal sail): in steady state the sheet re-radiates the absorbed power from
its two faces in the ratio of their emissivities; both emit as Lambertian surfaces (McInnes's
B_f = B_b = 2/3), so the reaction on the element is

    - P cos(chi) dS (1 - A - D) (2/3) (eps_lit - eps_other) / (eps_lit + eps_other) N,

with eps_lit the emissivity of the lit face and eps_other that of the other one.  It acts along
N like the Lambertian reflection: the derivation carries it as its own coefficient
E = (1 - A - D) (eps_lit - eps_other)/(eps_lit + eps_other) (``thermal_coefficient``).

Lit arc (closed form).  Axial symmetry lets p_hat_body be rotated about z to p = (q, 0, u),
u = z_hat . p_hat_body, q = sqrt(1 - u^2) >= 0 (derive/partly_lit.py proves the rotation
identity for the cone; it holds for any band by the same argument).  Then

    cos chi(gamma) = sigma (dz q cos gamma - dr u) / L,

independent of s: a whole generator is lit or not.  Face sigma is lit on the arc centred on
gamma_c = 0 (epsilon = +1) when sigma dz > 0, on gamma = pi (epsilon = -1) when sigma dz < 0,
of half-width

    g = atan2(sqrt(max(dz^2 q^2 - dr^2 u^2, 0)), sigma dr u)    (0: dark, pi: fully lit),

since on it cos(gamma - gamma_c) > cos g = sigma dr u / (|dz| q).  For dz = 0 (an annulus or
disk) g is 0 or pi: all or nothing.  Substituting gamma = gamma_c + delta (cos gamma =
epsilon cos delta, sin gamma = epsilon sin delta), the torque is the integral over delta in
[-g, g] of a trigonometric polynomial, exact.  The arc is symmetric about gamma_c, so the x and z
components vanish and the torque is k (z_hat x p) with k = K_y / q.

Regimes and breakpoints.  dz^2 q^2 - dr^2 u^2 > 0 iff |u| < u_b = |dz| / L: both faces partly
lit.  For |u| >= u_b one face is fully lit (the one with sigma dr u < 0) and the other dark.
So a band's k(u) is a polynomial in u on [-1, -u_b] and on [u_b, 1] (``k_face_full``) and the
lit-arc closed form on (-u_b, u_b) (``k_face_partial``).  At u = +-u_b the arc integrand
vanishes (every element force is proportional to cos chi), so k is C^1 there, with a
(|u| - u_b)^(3/2) term; an annulus (u_b = 0) has a cusp at u = 0 (cos chi = |u|).  On the
partial range q > |dr| / L > 0 unless dr = 0: the cylinder (g = pi/2 for every q > 0) is its
own closed form (``k_face_cylinder``), valid on the whole of [-1, 1].

This module derives the band on its own, without shadows: which faces are lit and unshadowed
is the shape's business (symtop_gen/models/shape.py).
"""
from functools import lru_cache

import sympy as sp

from symtop_gen.derive.surface_force import element_force

r0, z0, r1, z1 = sp.symbols("r_0 z_0 r_1 z_1", real=True)
s, gamma, delta = sp.symbols("s gamma delta", real=True)
u = sp.Symbol("u", real=True)                    # z_hat . p_hat_body
q = sp.Symbol("q", nonnegative=True)             # sqrt(1 - u^2)
sigma = sp.Symbol("sigma", real=True)            # +1 front face, -1 back face
epsilon = sp.Symbol("epsilon", real=True)        # +1 lit arc centred on gamma = 0, -1 on pi
g = sp.Symbol("g", nonnegative=True)             # half-width of the lit arc
A, D, E = sp.symbols("A D E", real=True)         # specular, Lambertian, thermal coefficient
eps_lit, eps_other = sp.symbols("epsilon_lit epsilon_other", nonnegative=True)
P = sp.Symbol("P", positive=True)

BAND = (r0, z0, r1, z1)
FACE = (sigma, A, D, E)
dr, dz = r1 - r0, z1 - z0
L = sp.sqrt(dr ** 2 + dz ** 2)
# working symbols (the derivation is done in these; dr, dz, L are substituted at the end)
Dr, Dz = sp.symbols("Delta_r Delta_z", real=True)
Ls = sp.Symbol("L", positive=True)
tz = sp.Symbol("t_z", real=True)                 # sign(dz) for the cylinder (t_z^2 = 1)
_c, _s = sp.symbols("c_g s_g", real=True)       # cos, sin placeholders


def thermal_coefficient():
    """E = (1 - A - D)(eps_lit - eps_other)/(eps_lit + eps_other): the thermal re-emission of
    the absorbed part along the lit face's normal, in units of the Lambertian term's 2/3
    (McInnes 1999, sec. 2.6.2, with B_f = B_b = 2/3).  0 when both emissivities are 0."""
    return sp.Piecewise((0, eps_lit + eps_other <= 0),
                        ((1 - A - D) * (eps_lit - eps_other) / (eps_lit + eps_other), True))


def band_point():
    r = r0 + s * dr
    return sp.Matrix([r * sp.cos(gamma), r * sp.sin(gamma), z0 + s * dz])


@lru_cache(maxsize=None)
def area_vector():
    """dX/ds x dX/dgamma = r (-dz cos gamma, -dz sin gamma, dr) = r L n_hat (front face)."""
    X = band_point()
    return X.diff(s).cross(X.diff(gamma)).applyfunc(sp.factor)


def element_force_thermal(p, N, dS, A=A, D=D, E=E):
    """The element force of derive/surface_force.py (memo eqs. 31, 35 + Lambertian D) plus the
    thermal re-emission reaction -(2/3) E P cos(chi) dS N (McInnes 1999, sec. 2.6.2)."""
    cos_chi = -p.dot(N)
    return element_force(p, N, P=P, dS=dS, A=A, D=D) - sp.Rational(2, 3) * E * P * cos_chi * dS * N


@lru_cache(maxsize=None)
def torque_density_s_integrated():
    """Integral over s in [0, 1] of X x dF / (ds dgamma) for face sigma, p = (q, 0, u), per unit
    pressure: a polynomial in cos gamma, sin gamma (valid where the face is lit).  In the working
    symbols Delta_r, Delta_z, L (= sqrt(Delta_r^2 + Delta_z^2)), sigma^2 = 1 reduced."""
    r = r0 + s * Dr
    X = sp.Matrix([r * sp.cos(gamma), r * sp.sin(gamma), z0 + s * Dz])
    # the area vector is r L n_hat (area_vector): dS = r L, N = sigma n_hat
    N = sigma * sp.Matrix([-Dz * sp.cos(gamma), -Dz * sp.sin(gamma), Dr]) / Ls
    p = sp.Matrix([q, 0, u])
    F = element_force_thermal(p, N, r * Ls) / P
    out = []
    for e in X.cross(F):
        e = _reduce_signs(sp.expand(e))
        pol = sp.Poly(e, s)
        out.append(sp.expand(pol.integrate().as_expr().subs(s, 1)
                             - pol.integrate().as_expr().subs(s, 0)))
    return sp.Matrix(out)


def to_band(expr):
    """Working symbols -> the band's points: Delta_r = r1 - r0, Delta_z = z1 - z0,
    L = sqrt(Delta_r^2 + Delta_z^2)."""
    return expr.subs({Dr: dr, Dz: dz, Ls: L})


def _trig_poly(expr):
    e = sp.expand(expr).subs({sp.cos(gamma): _c, sp.sin(gamma): _s})
    return sp.Poly(e, _c, _s)


@lru_cache(maxsize=None)
def _arc_monomial(m, n):
    """Integral over delta in [-g, g] of cos^m sin^n (odd n: 0)."""
    return sp.expand(sp.integrate(sp.cos(delta) ** m * sp.sin(delta) ** n, (delta, -g, g)))


def _reduce_signs(expr):
    """sigma^2 = epsilon^2 = t_z^2 = 1."""
    e = sp.expand(expr)
    for v in (sigma, epsilon, tz):
        if e.has(v):
            e = sp.expand(sp.rem(sp.Poly(e, v).as_expr(), v ** 2 - 1, v))
    return e


@lru_cache(maxsize=None)
def arc_torque():
    """Torque (per unit pressure) of face sigma lit on the arc gamma_c + [-g, g],
    cos gamma_c = epsilon, p = (q, 0, u): body components (x, z vanish identically).
    Working symbols (to_band gives the band's points)."""
    out = []
    for e in torque_density_s_integrated():
        poly = _trig_poly(e)
        tot = 0
        for (m, n), coef in poly.terms():
            tot += coef * epsilon ** (m + n) * _arc_monomial(m, n)
        out.append(_reduce_signs(tot))
    return sp.Matrix(out)


def _tidy(e):
    return sp.collect(sp.expand(e), [sp.sin(g), sp.cos(g), g, u, q], sp.factor)


@lru_cache(maxsize=None)
def k_face_partial_working():
    """k of face sigma on its lit arc, K = k (z_hat x p_hat) (m^3 per unit pressure): K_y / q as
    a function of u, q, g and epsilon (q > 0), in the working symbols."""
    return _tidy(arc_torque()[1] / q)


def k_face_partial():
    """k_face_partial_working in the band's points."""
    return to_band(k_face_partial_working())


def _q_even_to_u(expr):
    pol = sp.Poly(sp.expand(expr), q)
    res = 0
    for (m,), c in pol.terms():
        assert m % 2 == 0, "odd power of q"
        res += c * (1 - u ** 2) ** (m // 2)
    return sp.expand(res)


@lru_cache(maxsize=None)
def k_face_full_working():
    """k of face sigma fully lit (g = pi): a polynomial in u (q^2 = 1 - u^2 eliminated),
    exact, finite at u = +-1 (working symbols)."""
    ky = sp.expand(arc_torque()[1].subs(g, sp.pi))
    kq = sp.expand(sp.cancel(ky / q))
    assert not sp.denom(sp.together(kq)).has(q), "fully lit k is not a polynomial in q"
    res = _reduce_signs(_q_even_to_u(kq))
    assert not res.has(epsilon)
    return sp.collect(res, [u], sp.factor)


def k_face_full():
    return to_band(k_face_full_working())


@lru_cache(maxsize=None)
def k_face_cylinder_working():
    """k of face sigma of a cylinder (Delta_r = 0, L = t_z Delta_z, t_z = sign(Delta_z)): lit on
    the half circle g = pi/2 for every q > 0, centred where epsilon = sigma t_z; finite at q = 0
    (checked: no 1/q is left), so valid on the whole of [-1, 1]."""
    k = arc_torque()[1].subs(Dr, 0).subs(Ls, tz * Dz).subs(g, sp.pi / 2).subs(epsilon, sigma * tz)
    k = sp.expand(k).replace(lambda e: e.is_Pow and e.base == tz, lambda e: tz ** (e.exp % 2))
    k = _reduce_signs(k)
    k = sp.expand(sp.cancel(k / q))
    assert not sp.denom(sp.together(k)).has(q), "cylinder k has 1/q"
    return sp.collect(k, [u, q], sp.factor)


def k_face_cylinder():
    """k_face_cylinder_working for the band (r0, z0)-(r0, z1): t_z = sign(z1 - z0)."""
    return k_face_cylinder_working().subs({Dz: dz, tz: sp.Piecewise((1, dz >= 0), (-1, True))})


def lit_half_width():
    """g = atan2(sqrt(max(dz^2 q^2 - dr^2 u^2, 0)), sigma dr u), q = sqrt(1 - u^2)."""
    qq = sp.sqrt(sp.Max(1 - u ** 2, 0))
    return sp.atan2(sp.sqrt(sp.Max(dz ** 2 * qq ** 2 - dr ** 2 * u ** 2, 0)), sigma * dr * u)


def arc_centre():
    """epsilon = +1 if sigma dz >= 0 (arc centred on gamma = 0), else -1."""
    return sp.Piecewise((1, sigma * dz >= 0), (-1, True))


def breakpoint():
    """u_b = |dz| / L: |u| < u_b both faces partly lit, |u| >= u_b one fully lit, one dark."""
    return sp.Abs(dz) / L


def k_face_any():
    """k of face sigma at any u in [-1, 1], no shadows: the cylinder's form where dr = 0; else
    the fully lit polynomial where sigma dr u < 0 and |u| >= u_b, 0 where the face is dark, the
    lit-arc closed form in between (there q > |dr|/L > 0)."""
    qq = sp.sqrt(sp.Max(1 - u ** 2, 0))
    S2 = dz ** 2 * (1 - u ** 2) - dr ** 2 * u ** 2
    part = k_face_partial().subs({epsilon: arc_centre()}).subs(g, lit_half_width()).subs(q, qq)
    cyl = k_face_cylinder().subs(q, qq)
    return sp.Piecewise((cyl, sp.Eq(dr, 0)),
                        (k_face_full(), sp.And(S2 <= 0, sigma * dr * u < 0)),
                        (0, S2 <= 0), (part, True))


# ---------------------------------------------------------------------------- packed form
# Per face, everything that does not depend on u is computed once (band_face_coefficients);
# the runtime then evaluates short polynomials.  Layout of the coefficient vector c:
#   c[0] kind (1 cylinder, 0 otherwise), c[1] u_b, c[2] sigma dr, c[3] dz^2, c[4] L^2,
#   c[5], c[6]   fully lit:  k = c5 + c6 u
#   c[7..9]      cylinder:   k = c7 + c8 u + c9 q
#   c[10..17]    partly lit: k = g (c10 u + c11) + sin g [c12 sin^2 g q + cos g (c13 u + c14)
#                                 + (c15 u^2 + c16 u)/q + c17 q]
N_COEF = 18
C = sp.symbols("c_0:%d" % N_COEF, real=True)
_sg, _cg = sp.symbols("s_gw c_gw", real=True)
_PART_MONOMIALS = ((1, 0, 0, 1, 1), (1, 0, 0, 0, 1), (0, 3, 0, 0, 2), (0, 1, 1, 1, 1),
                   (0, 1, 1, 0, 1), (0, 1, 0, 2, 0), (0, 1, 0, 1, 0), (0, 1, 0, 0, 2))


def _coeffs_working():
    """(full [2], cylinder [3], partial [8]) coefficients in the working symbols, epsilon kept."""
    full = sp.Poly(sp.expand(k_face_full_working()), u)
    assert full.degree() <= 1
    fc = [full.coeff_monomial(1), full.coeff_monomial(u)]
    cyl = sp.Poly(sp.expand(k_face_cylinder_working()), u, q)
    assert set(cyl.monoms()) <= {(0, 0), (1, 0), (0, 1)}
    cc = [cyl.coeff_monomial(1), cyl.coeff_monomial(u), cyl.coeff_monomial(q)]
    kp = sp.expand(k_face_partial_working() * q).subs({sp.sin(g): _sg, sp.cos(g): _cg})
    pol = sp.Poly(kp, g, _sg, _cg, u, q)
    assert set(pol.monoms()) <= set(_PART_MONOMIALS), pol.monoms()
    pc = [pol.coeff_monomial(g ** a * _sg ** b * _cg ** c_ * u ** d * q ** e)
          for a, b, c_, d, e in _PART_MONOMIALS]
    return fc, cc, pc


def face_coefficients():
    """The coefficient vector c of one face (layout above) from band = (r0, z0, r1, z1) and
    face = (sigma, A, D, E): derive/band_torque.py's closed forms with their u-independent
    parts evaluated once (epsilon = arc_centre())."""
    fc, cc, pc = _coeffs_working()
    kind = sp.Piecewise((1, sp.Eq(dr, 0)), (0, True))
    cyl = [e.subs({Dz: dz, tz: sp.Piecewise((1, dz >= 0), (-1, True))}) for e in cc]
    head = [kind, breakpoint(), sigma * dr, dz ** 2, dr ** 2 + dz ** 2]
    full = [to_band(e) for e in fc]
    part = [to_band(e).subs(epsilon, arc_centre()) for e in pc]
    return head + full + cyl + part


def packed_regime():
    """0 dark, 1 fully lit, 2 partly lit, 3 cylinder, at u for the coefficient vector c."""
    S2 = C[3] - C[4] * u ** 2
    return sp.Piecewise((3, C[0] > sp.Rational(1, 2)), (1, sp.And(S2 <= 0, C[2] * u < 0)),
                        (0, S2 <= 0), (2, True))


def packed_full():
    return C[5] + C[6] * u


def packed_cylinder():
    return C[7] + C[8] * u + C[9] * sp.sqrt(sp.Max(1 - u ** 2, 0))


def packed_partial():
    """The lit-arc closed form from c: g = atan2(S, sigma dr u), S = sqrt(dz^2 - L^2 u^2),
    sin g = S / R, cos g = sigma dr u / R with R = sqrt(S^2 + (sigma dr u)^2) = |dz| q."""
    qq = sp.sqrt(sp.Max(1 - u ** 2, 0))
    S = sp.sqrt(sp.Max(C[3] - C[4] * u ** 2, 0))
    x = C[2] * u
    R = sp.sqrt(S ** 2 + x ** 2)
    sg, cg, gg = S / R, x / R, sp.atan2(S, x)
    return (gg * (C[10] * u + C[11])
            + sg * (C[12] * sg ** 2 * qq + cg * (C[13] * u + C[14])
                    + (C[15] * u ** 2 + C[16] * u) / qq + C[17] * qq))


def packed_form_residuals():
    """(full, cylinder, partial): packed form with c = face_coefficients() minus the closed
    forms, in the working symbols with sin g, cos g, q symbolic: identically 0 (check row)."""
    fc, cc, pc = _coeffs_working()
    rf = sp.expand(fc[0] + fc[1] * u - k_face_full_working())
    rc = sp.expand(cc[0] + cc[1] * u + cc[2] * q - k_face_cylinder_working())
    mono = [g * u * q, g * q, _sg ** 3 * q ** 2, _sg * _cg * u * q, _sg * _cg * q, _sg * u ** 2,
            _sg * u, _sg * q ** 2]
    kp = sp.expand(k_face_partial_working() * q).subs({sp.sin(g): _sg, sp.cos(g): _cg})
    rp = sp.expand(sum(cf * m for cf, m in zip(pc, mono)) - kp)
    return rf, rc, rp


def zxp(pb):
    """z_hat x p_hat_body: the direction of every band's torque (the arc integral's x, z
    components vanish, check row)."""
    return sp.Matrix([-pb[1], pb[0], 0])


# ---------------------------------------------------------------------------- checks
def _num(expr, vals, dps=40):
    """expr at vals (symbol -> number), evaluated with dps digits."""
    import mpmath
    with mpmath.workdps(dps):
        rep = {k: sp.Float(v, dps) for k, v in vals.items()}
        return mpmath.mpf(sp.N(sp.sympify(expr).xreplace(rep), dps))


def check_rows():
    """Rows of `make check`: the memo's cone (eqs. 40-48) and flat top (eqs. 49-50), and the
    partly lit shield (derive/partly_lit.py), are special bands."""
    import random

    import mpmath

    from symtop_gen.derive import symbols as S
    from symtop_gen.derive.cone_torque import cone_torque_full, torque_scalar
    from symtop_gen.derive.flattop_torque import top_torque
    from symtop_gen.derive.partly_lit import gamma_d, partial_coefficient, q as q_pl
    from symtop_gen.derive.verify import Row
    rng = random.Random(20261216)
    rows = []
    k_cone = torque_scalar(cone_torque_full(S.A_C, S.D_C)) / S.P
    k_top = torque_scalar(top_torque(S.A_T, S.D_T)) / S.P
    k_cone_part = partial_coefficient(S.A_C, S.D_C) / S.P
    full, part = k_face_full(), k_face_partial()
    worst = {"cone": 0, "top": 0, "partial": 0}
    mpmath.mp.dps = 40
    for _ in range(12):
        a_, b_ = mpmath.mpf(rng.uniform(0.2, 1.0)), mpmath.mpf(rng.uniform(1.1, 2.5))
        h_, al = mpmath.mpf(rng.uniform(-0.5, 1.5)), mpmath.mpf(rng.uniform(0.3, 1.5))
        A_, D_ = mpmath.mpf(rng.uniform(0, 0.6)), mpmath.mpf(rng.uniform(0, 0.3))
        cone_band = {r0: a_, z0: h_, r1: b_, z1: h_ - (b_ - a_) * mpmath.cot(al),
                     sigma: 1, A: A_, D: D_, E: 0}
        cv = {S.a: a_, S.b: b_, S.h: h_, S.alpha: al, S.A_C: A_, S.D_C: D_, S.P: 1}
        # fully lit: Sun angle below alpha, u = p_z in [-1, -cos(alpha))
        uu = -(mpmath.cos(al) + (1 - mpmath.cos(al)) * mpmath.mpf(rng.uniform(1e-3, 1.0)))
        qq = mpmath.sqrt(1 - uu * uu)
        pb = {S.p_bz: uu, S.p_bx: qq, S.p_by: 0}
        ref = _num(k_cone, {**pb, **cv})
        got = _num(full, {**cone_band, u: uu})
        worst["cone"] = max(worst["cone"], abs(got - ref) / abs(ref))
        top_band = {r0: 0, z0: h_, r1: a_, z1: h_, sigma: 1, A: A_, D: D_, E: 0}
        ref = _num(k_top, {**pb, S.a: a_, S.h: h_, S.A_T: A_, S.D_T: D_, S.P: 1})
        got = _num(full, {**top_band, u: uu})
        worst["top"] = max(worst["top"], abs(got - ref) / abs(ref))
        # partly lit: Sun angle between alpha and 90 deg
        uu = -mpmath.cos(al) * mpmath.mpf(rng.uniform(1e-3, 1 - 1e-3))
        qq = mpmath.sqrt(1 - uu * uu)
        gd = mpmath.acos(-mpmath.tan(al) * uu / qq)          # the cone's dark half-width
        ref = _num(k_cone_part, {S.p_bz: uu, q_pl: qq, gamma_d: gd, **cv})
        # the band's lit arc: centred on gamma = pi (sigma dz < 0), half-width pi - gamma_d
        got = _num(part, {**cone_band, u: uu, q: qq, epsilon: -1, g: mpmath.pi - gd})
        worst["partial"] = max(worst["partial"], abs(got - ref) / abs(ref))
    mpmath.mp.dps = 15
    tol = 1e-30
    v = lambda x: "agrees" if x < tol else "erratum"  # noqa: E731
    rows.append(Row("band / 40-48", "band (a, h)-(b, h - (b - a) cot alpha), front lit, == the "
                    "memo's fully lit cone k (eq. 47, with D_C)", v(worst["cone"]),
                    f"12 random shields and Sun angles < alpha, 40 digits: max rel "
                    f"{float(worst['cone']):.1e}"))
    rows.append(Row("band / 49-50", "band (0, h)-(a, h), front lit, == the memo's flat top k "
                    "(eqs. 49-50, with D_T)", v(worst["top"]),
                    f"12 random tops, 40 digits: max rel {float(worst['top']):.1e}"))
    rows.append(Row("band / partly lit", "lit-arc band k (arc centred on gamma = pi, half-width "
                    "pi - gamma_d) == the partly lit cone k (derive/partly_lit.py)", v(worst["partial"]),
                    f"12 random shields, Sun angle in (alpha, 90 deg), 40 digits: max rel "
                    f"{float(worst['partial']):.1e}"))
    K = arc_torque()
    rows.append(Row("band", "lit-arc band torque is along z_hat x p (x, z components 0)",
                    "agrees" if K[0] == 0 and K[2] == 0 else "erratum",
                    "identically in the band, optics, q, u, g, epsilon"))
    # on the terminator cos chi = 0: sigma (dz q cos g - dr u) = 0, i.e. u = dz q cos(g) / dr
    edge = torque_density_s_integrated()[1].subs(gamma, g)
    edge0 = sp.simplify(sp.expand(edge.subs(u, Dz * q * sp.cos(g) / Dr)))
    rows.append(Row("band", "integrand 0 on the terminator (cos chi = 0): k is C^1 at the "
                    "regime breakpoints u = +-|dz|/L", "agrees" if edge0 == 0 else "erratum",
                    "every element force is proportional to cos chi"))
    dark = sp.simplify(arc_torque()[1].subs(g, 0))
    rows.append(Row("band", "lit arc of zero width (g = 0) gives 0", "agrees" if dark == 0 else "erratum",
                    "identically"))
    full_w = k_face_full_working()
    part_pi = sp.expand(arc_torque()[1].subs(g, sp.pi) / q)
    diff = sp.simplify(_reduce_signs(_q_even_to_u(sp.expand(sp.cancel(part_pi)))) - full_w)
    rows.append(Row("band", "lit arc of full width (g = pi) == the fully lit polynomial k",
                    "agrees" if diff == 0 else "erratum", "identically (q^2 = 1 - u^2)"))
    cyl = k_face_cylinder_working()
    lim = sp.expand(k_face_partial_working().subs(Dr, 0).subs(Ls, tz * Dz).subs(g, sp.pi / 2)
                    .subs(epsilon, sigma * tz))
    lim = _reduce_signs(lim.replace(lambda e: e.is_Pow and e.base == tz, lambda e: tz ** (e.exp % 2)))
    rows.append(Row("band", "cylinder (dr = 0) k == the lit-arc k at g = pi/2, and has no 1/q",
                    "agrees" if sp.simplify(lim - cyl) == 0 else "erratum",
                    "identically: valid at u = +-1 (q = 0)"))
    rf, rc, rp = packed_form_residuals()
    rows.append(Row("band", "packed per-face coefficients (computed once per shape) reproduce the "
                    "fully lit, cylinder and lit-arc closed forms", "agrees" if (rf, rc, rp) == (0, 0, 0)
                    else "erratum", "identically: k = c5 + c6 u; c7 + c8 u + c9 q; the lit-arc "
                    "polynomial in g, sin g, cos g, u, q"))
    return rows
