"""Torque of the pressure on the flat top, memo eqs. (49)-(50).

The flat top is the disk of radius a in the plane z = h, normal +z (its lit side faces the Sun
when p_z < 0).  Derived two ways: as its own disk integral, and as the memo does it, as the limit
of the cone result with inner radius -> 0, outer radius -> a, alpha -> pi/2 (text before eq. 49).
"""
from functools import lru_cache

import sympy as sp

from symtop_gen.derive import symbols as S
from symtop_gen.derive.cone_torque import p_body, integrate_full_circle, cone_torque_full
from symtop_gen.derive.surface_force import element_force


def disk_point():
    return sp.Matrix([S.r_top * sp.cos(S.gamma), S.r_top * sp.sin(S.gamma), S.h])


@lru_cache(maxsize=None)
def top_torque(A=S.A_T, D=S.D_T):
    """memo eq. (49): torque on the lit flat top by direct integration over the disk."""
    pt = disk_point()
    n = pt.diff(S.r_top).cross(pt.diff(S.gamma))
    dA = sp.sqrt(sp.simplify(n.dot(n)))                # = r_top
    N = sp.Matrix([0, 0, 1])
    dK = pt.cross(element_force(p_body, N, A=A, D=D, dS=dA))
    out = []
    for e in dK:
        er = sp.integrate(sp.expand(e), (S.r_top, 0, S.a))
        out.append(sp.factor(integrate_full_circle(er)))
    return sp.Matrix(out)


@lru_cache(maxsize=None)
def top_force(A=S.A_T, D=S.D_T):
    """Total force on the lit flat top."""
    N = sp.Matrix([0, 0, 1])
    dF = element_force(p_body, N, A=A, D=D, dS=S.r_top)
    return dF.applyfunc(lambda e: sp.factor(integrate_full_circle(sp.integrate(sp.expand(e), (S.r_top, 0, S.a)))))


def top_torque_as_cone_limit(A=S.A_T):
    """memo's route to eq. (49): the cone torque with a -> 0, b -> a, alpha -> pi/2."""
    K = cone_torque_full(S.A_C, 0)
    a_in = sp.Symbol("a_in", positive=True)
    K = K.subs({S.a: a_in}).subs({S.b: S.a}).subs({S.A_C: A})
    return K.applyfunc(lambda e: sp.factor(sp.limit(sp.limit(e, S.alpha, sp.pi / 2), a_in, 0)))
