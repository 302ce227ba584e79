"""The shield's conical coordinates, memo eqs. (23)-(27).

The shield is the frustum of a cone whose axis is the body z axis.  It is defined here by
geometry alone: the cone's half-angle is alpha (alpha = pi/2 is a flat annulus), it sweeps back
(towards -z) from the rim of the flat top (radius a, height h above the centre of mass) out to
radius b.  A point is vertex + rho * rho_hat(gamma) with rho the slant distance from the vertex.
"""
from functools import lru_cache

import sympy as sp

from symtop_gen.derive import symbols as S

ca, sa = sp.cos(S.alpha), sp.sin(S.alpha)


def on_shield_range(expr):
    """Simplify using 0 < alpha <= pi/2 (so |sin alpha| = sin alpha)."""
    expr = sp.sympify(expr).subs(sp.Abs(sa), sa)
    return sp.simplify(sp.expand_trig(sp.simplify(expr)))


def slant_direction(gamma=S.gamma):
    """Unit vector along the cone's generator at azimuth gamma, away from the vertex (body)."""
    return sp.Matrix([sa * sp.cos(gamma), sa * sp.sin(gamma), -ca])


@lru_cache(maxsize=None)
def vertex_height():
    """z of the cone vertex, fixed by the generator passing through the rim (a, h)."""
    zv = sp.Symbol("z_v", real=True)
    rho_rim = sp.Symbol("rho_rim", positive=True)
    # rim point: radius rho_rim sin(alpha) = a and height zv - rho_rim cos(alpha) = h
    sol = sp.solve([rho_rim * sa - S.a, zv - rho_rim * ca - S.h], [zv, rho_rim], dict=True)[0]
    return sp.simplify(sol[zv])


def rim_slant_distances():
    """memo eq. (40) limits: rho at the inner rim (r = a) and outer rim (r = b)."""
    return S.a / sa, S.b / sa


@lru_cache(maxsize=None)
def point(rho=S.rho, gamma=S.gamma):
    """memo eq. (25): body coordinates of the cone point (rho, gamma)."""
    return sp.Matrix([0, 0, vertex_height()]) + rho * slant_direction(gamma)


def surface_residual():
    """memo eq. (24): x^2 + y^2 - [a + (h - z) tan(alpha)]^2, zero on the cone (returned at a point)."""
    p = point()
    return sp.simplify(p[0] ** 2 + p[1] ** 2 - (S.a + (S.h - p[2]) * sp.tan(S.alpha)) ** 2)


def tan_alpha_on_surface():
    """memo eq. (23): (r - a)/(h - z) at a cone point; equals tan(alpha)."""
    p = point()
    r = sp.sqrt(p[0] ** 2 + p[1] ** 2)
    return on_shield_range((on_shield_range(r) - S.a) / (S.h - p[2]))


@lru_cache(maxsize=None)
def conical_basis():
    """memo eq. (27): R(alpha, gamma) whose columns are rho_hat, gamma_hat, alpha_hat (body).

    rho_hat and gamma_hat are the normalised tangents dr/drho, dr/dgamma; alpha_hat =
    rho_hat x gamma_hat is the normal of the shield's top (Sun-facing) side."""
    p = point()
    t1 = p.diff(S.rho)
    t2 = p.diff(S.gamma)
    e1 = (t1 / sp.sqrt(sp.simplify(t1.dot(t1)))).applyfunc(on_shield_range)
    e2 = (t2 / sp.sqrt(sp.simplify(t2.dot(t2)))).applyfunc(on_shield_range)
    e3 = e1.cross(e2).applyfunc(on_shield_range)
    return sp.Matrix.hstack(e1, e2, e3)


def normal(gamma=S.gamma):
    """alpha_hat, the outward normal of the lit side, in body components."""
    return conical_basis()[:, 2].subs(S.gamma, gamma)


@lru_cache(maxsize=None)
def point_in_cone_frame():
    """memo eq. (42): r (from the centre of mass) in conical components R(alpha,gamma)^T r."""
    return (conical_basis().T * point()).applyfunc(on_shield_range)
