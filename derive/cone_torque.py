"""Force and torque of the pressure on the cone frustum, memo eqs. (37)-(48).

The torque is K = integral over the lit shield of r x dF, with r from the centre of mass
(cone_geometry.point), dF the element force (surface_force.element_force) and the area element
|dr/drho x dr/dgamma| drho dgamma = rho sin(alpha) drho dgamma.  The pressure direction enters
through its body components p_body = (p_x, p_y, p_z) = R(phi, theta, psi) p_ref (memo eq. 37).

The integrand is a polynomial in rho and in (cos gamma, sin gamma) of degree <= 3, so both
integrals are done exactly: rho by SymPy, gamma monomial by monomial.
"""
from functools import lru_cache

import sympy as sp

from symtop_gen.derive import symbols as S
from symtop_gen.derive.cone_geometry import conical_basis, on_shield_range, point, rim_slant_distances
from symtop_gen.derive.rotations import R_body
from symtop_gen.derive.surface_force import element_force

p_body = sp.Matrix([S.p_bx, S.p_by, S.p_bz])
p_ref = sp.Matrix([S.p_X, S.p_Y, S.p_Z])
_c, _s = sp.symbols("c_gamma s_gamma", real=True)     # cos(gamma), sin(gamma) placeholders


def to_ref(expr):
    """Substitute the body components of p_hat by R(phi, theta, psi) p_ref (memo eq. 37)."""
    pb = R_body() * p_ref
    return expr.subs({S.p_bx: pb[0], S.p_by: pb[1], S.p_bz: pb[2]})


@lru_cache(maxsize=None)
def area_element():
    """|dr/drho x dr/dgamma|: the memo's rho sin(alpha) (eq. 40)."""
    p = point()
    n = p.diff(S.rho).cross(p.diff(S.gamma))
    return on_shield_range(sp.sqrt(sp.simplify(n.dot(n))))


def cos_chi(N=None):
    """memo eqs. (34), (38): cos(chi) = -p_hat . alpha_hat, in body components."""
    N = conical_basis()[:, 2] if N is None else N
    return -p_body.dot(N)


def pressure_conical():
    """memo eq. (37): conical components R(alpha, gamma)^-1 p_body."""
    return (conical_basis().T * p_body).applyfunc(sp.expand)


@lru_cache(maxsize=None)
def force_density(A=S.A_C, D=S.D_C):
    """memo eq. (40): dF / (drho dgamma) in body components (lit side)."""
    N = conical_basis()[:, 2]
    return element_force(p_body, N, A=A, D=D, dS=area_element())


@lru_cache(maxsize=None)
def torque_density(A=S.A_C, D=S.D_C):
    """memo eq. (41): (r x dF) / (drho dgamma) in body components."""
    return point().cross(force_density(A, D))


def _trig_poly(expr):
    """expr as a polynomial in (c_gamma, s_gamma)."""
    e = sp.expand(expr).subs({sp.cos(S.gamma): _c, sp.sin(S.gamma): _s})
    return sp.Poly(e, _c, _s)


@lru_cache(maxsize=None)
def torque_rho_integrated(A=S.A_C, D=S.D_C):
    """memo eq. (46) integrand: integral over rho of the torque density, body components,
    as a function of gamma (still to be integrated over the lit gamma range)."""
    f, fS = rim_slant_distances()
    out = []
    for e in torque_density(A, D):
        out.append(sp.expand(sp.integrate(sp.expand(e), (S.rho, f, fS))))
    return sp.Matrix(out)


def torque_rho_integrated_conical(A=S.A_C, D=S.D_C):
    """memo eq. (43) integrand: the same in conical components R(alpha, gamma)^T K."""
    return (conical_basis().T * torque_rho_integrated(A, D)).applyfunc(sp.expand)


def tidy_alpha(expr):
    """Write an expression in sin(alpha), cos(alpha) only, factored, with no tan(alpha):
    finite and smooth at alpha = pi/2 (the flat shield)."""
    e = sp.expand(sp.expand_trig(expr)).subs(sp.tan(S.alpha), sp.sin(S.alpha) / sp.cos(S.alpha))
    return sp.factor(sp.cancel(sp.together(e)))


def _full_circle(m, n):
    """Integral over 0..2 pi of cos^m sin^n."""
    return sp.integrate(sp.cos(S.gamma) ** m * sp.sin(S.gamma) ** n, (S.gamma, 0, 2 * sp.pi))


def integrate_full_circle(expr):
    """Integral over gamma in [0, 2 pi] of a polynomial in cos(gamma), sin(gamma)."""
    poly = _trig_poly(expr)
    return sp.expand(sum(coef * _full_circle(m, n) for (m, n), coef in poly.terms()))


@lru_cache(maxsize=None)
def cone_torque_full(A=S.A_C, D=S.D_C):
    """memo eq. (47): torque on the fully lit cone frustum, body components.

    Valid only where cos(chi) > 0 all round the cone (eq. 33): see lit_margin()."""
    return torque_rho_integrated(A, D).applyfunc(
        lambda e: tidy_alpha(integrate_full_circle(e)))


@lru_cache(maxsize=None)
def cone_force_full(A=S.A_C, D=S.D_C):
    """memo eq. (40) integrated: total force on the fully lit cone, body components."""
    f, fS = rim_slant_distances()
    out = []
    for e in force_density(A, D):
        er = sp.integrate(sp.expand(e), (S.rho, f, fS))
        out.append(tidy_alpha(integrate_full_circle(er)))
    return sp.Matrix(out)


def lit_margin():
    """min over gamma of cos(chi): the cone is fully lit (memo eq. 33) iff this is > 0.

    cos(chi)(gamma) = -sin(alpha) p_z - cos(alpha) (p_x cos gamma + p_y sin gamma), whose
    minimum over gamma is -sin(alpha) p_z - cos(alpha) sqrt(p_x^2 + p_y^2) = sin(alpha - xi)
    with xi the Sun angle from the body z axis."""
    poly = _trig_poly(cos_chi())
    c0 = poly.coeff_monomial(1)
    cc = poly.coeff_monomial(_c)
    cs = poly.coeff_monomial(_s)
    assert sp.expand(poly.as_expr() - c0 - cc * _c - cs * _s) == 0
    # cos(alpha) >= 0 on the shield's range 0 < alpha <= pi/2
    return c0 - sp.sqrt(sp.factor(cc ** 2 + cs ** 2)).subs(sp.Abs(sp.cos(S.alpha)), sp.cos(S.alpha))


def torque_scalar(K):
    """k with K = k (z_hat x p_body) (memo eq. 47's structure), checked exactly."""
    k = sp.factor(K[1] / S.p_bx)
    zxp = sp.Matrix([-S.p_by, S.p_bx, 0])
    assert (K - k * zxp).applyfunc(lambda e: sp.simplify(e)) == sp.zeros(3, 1)
    return k
