"""Any rigid body with the shield torques: memo eq. (15) with I_x != I_y (beyond the memo).

The memo derives eq. (15) for principal moments (I_x, I_y, I_z) and then specialises at once to
the symmetric top (eqs. 16-18).  Here eq. (15) itself, solved for (phi'', theta'', psi'')
(``general_accelerations``), is fused with the same fully lit shield + top torque
as the symmetric-top right-hand side (``codegen.module_symtop_rhs``):

    K = P (k1 p_z + k0) (z_hat x p_body),   p_body = R(phi, theta, psi) p_ref  (memo eq. 37)

with (k1, k0) = ``codegen.torque_coefficients()`` (memo eqs. 47-50).  The shield is
axisymmetric about the body z axis, so its torque does not depend on I_x, I_y.

Checks (``make check``, table "Beyond the memo"):

* the fused torque P (k1 p_z + k0)(z_hat x p_body) equals the cone + top torques of
  ``cone_torque.cone_torque_full`` + ``flattop_torque.top_torque`` identically;
* with I_x = I_y = I_xy the general accelerations equal the symmetric top's (eq. 18) for any
  body torque, and the fused general RHS equals ``rhs_symtop``'s expressions, identically.
"""
from functools import lru_cache

import sympy as sp

from symtop_gen.derive import symbols as S

INERTIA3 = (S.I_x, S.I_y, S.I_z)
Z_HAT = sp.Matrix([0, 0, 1])


def fused_torque_body(p_body=None):
    """K = P (k1 p_z + k0) (z_hat x p_body), body frame; k1, k0 as symbols (codegen.KC1, KC0)."""
    from symtop_gen.derive.codegen import KC0, KC1
    pb = sp.Matrix([S.p_bx, S.p_by, S.p_bz]) if p_body is None else sp.Matrix(p_body)
    return S.P * (KC1 * pb[2] + KC0) * Z_HAT.cross(pb)


def fused_torque_residual():
    """fused_torque_body with (k1, k0) = torque_coefficients() minus the derived cone + top
    torque (memo eqs. 47 + 49, diffuse parts included); vanishes identically."""
    from symtop_gen.derive.codegen import KC0, KC1, torque_coefficients
    from symtop_gen.derive.cone_torque import cone_torque_full
    from symtop_gen.derive.flattop_torque import top_torque
    k1, k0 = torque_coefficients()
    K = fused_torque_body().subs({KC1: k1, KC0: k0})
    return (K - cone_torque_full(S.A_C, S.D_C) - top_torque(S.A_T, S.D_T)).applyfunc(
        lambda e: sp.simplify(sp.expand(e)))


def _no_tan(expr):
    """tan and cot written as quotients of sin and cos."""
    return expr.replace(sp.tan, lambda u: sp.sin(u) / sp.cos(u)).replace(
        sp.cot, lambda u: sp.cos(u) / sp.sin(u))


def trig_normal(expr):
    """The numerator of expr as a polynomial in sin and cos of phi, theta, psi, reduced modulo
    cos^2 + sin^2 - 1 (remainder in cos): zero iff expr vanishes identically (sin(theta) != 0)."""
    expr = _no_tan(expr)
    e = sp.expand(sp.expand_trig(sp.numer(sp.together(sp.expand(sp.expand_trig(expr))))))
    cs = {a: sp.symbols(f"c_{a} s_{a}", real=True) for a in S.ANGLES}
    e = e.subs({sp.cos(a): c for a, (c, _) in cs.items()}).subs(
        {sp.sin(a): s_ for a, (_, s_) in cs.items()})
    for c, s_ in cs.values():
        e = sp.expand(sp.rem(e, c ** 2 + s_ ** 2 - 1, c))
    return e


def _torque_subs(K):
    return {S.K_x: K[0], S.K_y: K[1], S.K_z: K[2]}


@lru_cache(maxsize=None)
def general_accelerations():
    """memo eq. (15) solved for (phi'', theta'', psi''), any principal moments, body torque
    (K_x, K_y, K_z).  Eq. (15) (rigid_body.general_body_residuals) is linear in the
    accelerations, A acc + b = 0, with A depending on (theta, psi) only; acc = -A^-1 b, with the
    3 x 3 inverse simplified entry by entry.  (Same solution as
    rigid_body.general_body_accelerations, which simplifies the whole solved expressions -- slow
    and order-dependent in SymPy; this form is what is emitted.)"""
    from symtop_gen.derive.rigid_body import general_body_residuals
    res = general_body_residuals()
    A = res.jacobian(list(S.ACCELS))
    b = res.subs({a: 0 for a in S.ACCELS})
    assert not A.free_symbols - {S.theta, S.psi}
    Ainv = A.inv(method="LU").applyfunc(lambda e: _no_tan(sp.trigsimp(sp.simplify(e))))
    return (Ainv * (-b)).applyfunc(sp.expand)


def general_solution_residual():
    """general_body_residuals() (eq. 15) with general_accelerations() substituted; vanishes."""
    from symtop_gen.derive.rigid_body import general_body_residuals
    r = general_body_residuals().subs(dict(zip(S.ACCELS, general_accelerations())))
    return r.applyfunc(trig_normal)


@lru_cache(maxsize=None)
def general_rhs_accelerations():
    """memo eq. (15) solved for (phi'', theta'', psi'') with the fused shield torque (p_body in
    terms of phi, theta, psi and p_ref)."""
    from symtop_gen.derive.cone_torque import to_ref
    acc = general_accelerations()
    return acc.subs(_torque_subs(to_ref(fused_torque_body())))


def symmetric_reduction_residual():
    """general_accelerations at I_x = I_y = I_xy minus symmetric_top_accelerations (beta =
    (I_xy - I_z)/I_xy), for a symbolic body torque; vanishes identically."""
    from symtop_gen.derive.rigid_body import symmetric_top_accelerations
    gen = general_accelerations().subs({S.I_x: S.I_xy, S.I_y: S.I_xy})
    sym = symmetric_top_accelerations().subs(S.beta, (S.I_xy - S.I_z) / S.I_xy)
    return (gen - sym).applyfunc(trig_normal)


def symmetric_rhs_residual():
    """The fused general RHS at I_x = I_y = I_xy minus the expressions emitted as rhs_symtop
    (codegen.module_symtop_rhs); vanishes identically."""
    from symtop_gen.derive.codegen import module_symtop_rhs
    fns = {f.name: f for f in module_symtop_rhs()[1]}
    symtop = sp.Matrix(fns["rhs_symtop"].outputs[3:])
    gen = general_rhs_accelerations().subs({S.I_x: S.I_xy, S.I_y: S.I_xy})
    return (gen - symtop).applyfunc(trig_normal)


def check_rows():
    """Rows for `make check` (derive/registry.py CHECK_ROWS)."""
    from symtop_gen.derive.verify import statement
    return [
        statement("general body", "eq. 15 solved for (phi'', theta'', psi''): satisfies eq. 15",
                  general_solution_residual(), "identical, any I_x, I_y, I_z and K"),
        statement("general body", "fused torque P (k1 p_z + k0)(z x p_body) = eqs. 47 + 49",
                  fused_torque_residual(), "identical (cone + top, specular and diffuse)"),
        statement("general body", "eq. 15 solved, I_x = I_y: = eq. 18 (any torque K)",
                  symmetric_reduction_residual(), "identical for symbolic K_x, K_y, K_z"),
        statement("general body", "rhs_general at I_x = I_y: = rhs_symtop expressions",
                  symmetric_rhs_residual(), "identical (fused shield torque)"),
    ]
