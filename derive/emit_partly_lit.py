"""What ``python -m symtop_gen.derive`` emits into generated/partly_lit.py.

Layouts as in derive/codegen.py: ``pb`` body components of p_hat, ``geom`` = GEOM,
``p`` = PARAMS followed by GEOM (what ``symtop_gen.dynamics.params_vector`` builds).
"""
import sympy as sp

from symtop_gen.derive import symbols as S
from symtop_gen.derive.codegen import BETA, GEOM, P_BODY, PARAMS, KC0, KC1, STATE, _src


def _zxp():
    return sp.Matrix([-S.p_by, S.p_bx, 0])


def total_coefficient_any():
    """kappa with K_cone,any + K_top = kappa (z_hat x p_body): the fully lit branch written
    with the RHS parameters k1, k0 (= torque_coefficients, cone + top), as rhs_symtop does."""
    from symtop_gen.derive.cone_torque import lit_margin, torque_scalar
    from symtop_gen.derive.flattop_torque import top_torque
    from symtop_gen.derive.partly_lit import dark_half_width, dark_margin, gamma_d, partial_coefficient, q
    k_top = torque_scalar(top_torque(S.A_T, S.D_T))
    k_part = partial_coefficient(S.A_C, S.D_C).subs(gamma_d, dark_half_width()).subs(
        q, sp.sqrt(S.p_bx ** 2 + S.p_by ** 2))
    return sp.Piecewise((S.P * (KC1 * S.p_bz + KC0), lit_margin() >= 0),
                        (k_top, dark_margin() <= 0), (k_part + k_top, True))


def module_partly_lit():
    from symtop_gen.derive.cone_torque import to_ref
    from symtop_gen.derive.flattop_torque import top_torque
    from symtop_gen.derive.partly_lit import cone_torque_any, dark_half_width
    from symtop_gen.derive.rigid_body import symmetric_top_accelerations
    from symtop_gen.codegen.emitter import Function
    Kc = cone_torque_any(S.A_C, S.D_C)
    Kt = top_torque(S.A_T, S.D_T)
    gd = dark_half_width()
    acc = symmetric_top_accelerations().subs(BETA)
    K = to_ref(total_coefficient_any() * _zxp())
    acc_K = acc.subs({S.K_x: K[0], S.K_y: K[1], S.K_z: K[2]})
    fns = [
        Function("shadow_arc", "the cone's dark arc is gamma0 - "
                 "gamma_d < gamma < gamma0 + gamma_d; out = (gamma0, gamma_d, lit fraction of the "
                 "azimuth 1 - gamma_d/pi), rad.  gamma_d = 0: fully lit; pi: top side dark.",
                 [("pb", P_BODY), ("geom", GEOM)],
                 [sp.atan2(S.p_by, S.p_bx), gd, 1 - gd / sp.pi]),
        Function("torque_cone_partial", "torque on the cone frustum "
                 "for any lit fraction, body frame, N m: memo eq. (47) where fully lit, the "
                 "lit-arc closed form (derive/partly_lit.py) where partly lit, 0 where its top "
                 "side is dark.  Specular A_C, Lambertian D_C.",
                 [("pb", P_BODY), ("geom", GEOM), ("P", S.P)], list(Kc)),
        Function("torque_total_any", "torque_cone_partial + the flat top (memo eq. 49), "
                 "body frame, N m.  The top term is valid only while p_z < 0 (top lit; the model "
                 "assumes the body is shielded): the caller must check.",
                 [("pb", P_BODY), ("geom", GEOM), ("P", S.P)], list(Kc + Kt)),
        Function("rhs_symtop_any", "dy/dt of the symmetric top (memo eq. 18) with the "
                 "cone torque for any lit fraction plus the top; p = PARAMS followed by GEOM "
                 "(params_vector).  Fully lit: identical in form to rhs_symtop.  Valid while the "
                 "top is lit (p_z < 0).",
                 [("t", sp.Symbol("t_unused")), ("y", STATE), ("p", PARAMS + GEOM)],
                 list(S.RATES) + list(acc_K)),
    ]
    return ("Partly lit shield (beyond the memo): cone torque for any lit "
            "fraction and the right-hand side using it.", fns,
            _src("rotations", "kinematics", "rigid_body", "cone_geometry", "surface_force",
                 "cone_torque", "flattop_torque", "partly_lit", "emit_partly_lit", "codegen"))
