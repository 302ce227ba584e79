"""The assembled equations of motion, memo eqs. (51)-(54).

The body-frame torque of the lit shield plus the lit top is K = k (z_hat x p_body) (checked
exactly in cone_torque.torque_scalar), with k proportional to p_z for the memo's surface model.
Writing k = I_xy G g0 with g0 = -p_z (the memo's normalisation of eq. 53) defines G = G_C + G_T
(eq. 54); substituting K into the symmetric-top accelerations (rigid_body, eq. 18) gives eq. 51,
whose torque terms are K_i = G g_i (eqs. 52-53).
"""
from functools import lru_cache

import sympy as sp

from symtop_gen.derive import symbols as S
from symtop_gen.derive.cone_torque import cone_torque_full, tidy_alpha, to_ref, torque_scalar
from symtop_gen.derive.flattop_torque import top_torque
from symtop_gen.derive.rigid_body import symmetric_top_accelerations


@lru_cache(maxsize=None)
def total_torque_body(diffuse=False):
    """K_cone + K_top in body components, functions of p_body (fully lit, memo eq. 47 + 49)."""
    if diffuse:
        return cone_torque_full(S.A_C, S.D_C) + top_torque(S.A_T, S.D_T)
    return cone_torque_full(S.A_C, 0) + top_torque(S.A_T, 0)


def g0_body():
    """memo eq. (53) g0 in body components: -p_z (the cosine of the Sun angle)."""
    return -S.p_bz


@lru_cache(maxsize=None)
def G_parts():
    """memo eq. (54): (G_C, G_T) with k = I_xy (G_C + G_T) g0."""
    kC = torque_scalar(cone_torque_full(S.A_C, 0))
    kT = torque_scalar(top_torque(S.A_T, 0))
    GC = tidy_alpha(kC / (S.I_xy * g0_body()))
    GT = sp.factor(kT / (S.I_xy * g0_body()))
    assert not (GC.free_symbols | GT.free_symbols) & {S.p_bx, S.p_by, S.p_bz}
    return GC, GT


def G_total():
    """memo eq. (54): G = G_C + G_T."""
    GC, GT = G_parts()
    return GC + GT


_k = sp.Symbol("k", real=True)       # the torque scalar of K = k (z_hat x p_body)


@lru_cache(maxsize=None)
def _torque_term_factors():
    """c_i with K_i = k c_i: the torque parts of sin(theta) phi'', theta'', sin(theta) psi''
    for K = k (z_hat x p_body), p_body = R p_ref (small expressions, simplified once)."""
    acc = symmetric_top_accelerations()
    zxp = to_ref(sp.Matrix([-S.p_by, S.p_bx, 0]))
    subs = {S.K_x: _k * zxp[0], S.K_y: _k * zxp[1], S.K_z: _k * zxp[2]}
    free = {S.K_x: 0, S.K_y: 0, S.K_z: 0}
    st = sp.sin(S.theta)
    parts = (st * (acc[0].subs(subs) - acc[0].subs(free)),
             acc[1].subs(subs) - acc[1].subs(free),
             st * (acc[2].subs(subs) - acc[2].subs(free)))
    return tuple(sp.factor(sp.trigsimp(sp.expand(sp.expand(p).coeff(_k)))) for p in parts)


def torque_terms():
    """memo eq. (52): (K_1, K_2, K_3), the torque terms of eq. 51 lines 4-6 (the torque parts
    of sin(theta) phi'', theta'' and sin(theta) psi''), as G g_i."""
    G = G_total()
    return tuple(G * gi for gi in g_functions()[1:])


@lru_cache(maxsize=None)
def g_functions():
    """memo eq. (53): g0 and g_i = K_i / G, functions of (phi, theta) only.

    With k = I_xy G g0: K_i = k c_i = G (I_xy g0 c_i), so g_i = I_xy g0 c_i."""
    g0 = sp.simplify(to_ref(g0_body()))
    g = [g0]
    for c in _torque_term_factors():
        gi = S.I_xy * c
        assert S.psi not in gi.free_symbols and S.I_xy not in gi.free_symbols
        g.append(g0 * gi)
    return tuple(g)


@lru_cache(maxsize=None)
def accelerations_with_torque():
    """memo eq. (51), lines 4-6: (phi'', theta'', psi'') with the shield and top torques, written
    with K_1, K_2, K_3 as symbols (K_i as in eq. 52)."""
    acc = symmetric_top_accelerations()
    free = {S.K_x: 0, S.K_y: 0, S.K_z: 0}
    st = sp.sin(S.theta)
    return (acc[0].subs(free) + S.K1 / st, acc[1].subs(free) + S.K2, acc[2].subs(free) + S.K3 / st)
