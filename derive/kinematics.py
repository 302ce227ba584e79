"""Body-frame angular velocity in Euler angles, memo eqs. (13)-(14).

The body angular velocity is read off the rotation matrix itself: with R taking reference-frame
components to body components (eq. 6), the rows of R are the body axes, each turning as
``e_i' = omega x e_i``, so ``R' R^T = -[omega_body]x``.  No angular-velocity formula is assumed.
"""
from functools import lru_cache

import sympy as sp

from symtop_gen.derive import symbols as S
from symtop_gen.derive.rotations import R_euler

_phi_t, _theta_t, _psi_t = (sp.Function(n, real=True)(S.t) for n in ("phi", "theta", "psi"))


def time_functions():
    """(phi(t), theta(t), psi(t)) used when R has to be differentiated."""
    return _phi_t, _theta_t, _psi_t


def to_symbols(expr):
    """Replace phi(t), phi'(t), phi''(t), ... by the plain symbols of derive.symbols."""
    subs = {}
    for f, s, ds, dds, ddds in zip(time_functions(), S.ANGLES, S.RATES, S.ACCELS, S.JERKS):
        subs[f.diff(S.t, 3)] = ddds
        subs[f.diff(S.t, 2)] = dds
        subs[f.diff(S.t)] = ds
    expr = expr.subs(subs)
    return expr.subs(dict(zip(time_functions(), S.ANGLES)))


def omega_from_rotation(Rt):
    """Body angular velocity of a time-dependent ref->body matrix: [w]x = -R' R^T."""
    Wx = -(Rt.diff(S.t) * Rt.T)
    Wx = Wx.applyfunc(lambda e: sp.simplify(sp.expand(e)))
    w = sp.Matrix([Wx[2, 1], Wx[0, 2], Wx[1, 0]])
    # the skew part is exact only if W is antisymmetric: check it
    assert sp.simplify(Wx + Wx.T) == sp.zeros(3, 3)
    return w


@lru_cache(maxsize=None)
def omega_body():
    """memo eq. (14): (Omega_x, Omega_y, Omega_z) in Euler angles and rates."""
    w = omega_from_rotation(R_euler(*time_functions()))
    return to_symbols(w).applyfunc(sp.simplify)


@lru_cache(maxsize=None)
def omega_parts():
    """memo eq. (13): the parts of omega_body carried by each Euler rate."""
    w = omega_body()
    return {name: w.applyfunc(lambda e, r=rate: sp.expand(e).coeff(r) * r)
            for name, rate in zip(("Omega_phi", "Omega_theta", "Omega_psi"), S.RATES)}


@lru_cache(maxsize=None)
def omega_dot_body():
    """Time derivative of omega_body, in Euler angles, rates and accelerations."""
    w = omega_from_rotation(R_euler(*time_functions()))
    return to_symbols(w.diff(S.t)).applyfunc(sp.expand)
