"""What ``python -m symtop_gen.derive`` emits into generated/band_torque.py.

Layouts: ``band`` = (r0, z0, r1, z1) in m (the segment swept about body z); ``face`` =
(sigma, A, D, E): sigma = +1 front face (normal (-dz, dr)/L in the (r, z) half-plane), -1 back
face, A specular and D Lambertian fractions, E the thermal re-emission coefficient
(``thermal_coefficient``); ``pb`` body components of p_hat.
"""
import sympy as sp

from symtop_gen.derive.codegen import _src


def precession_scalar_k(Pk):
    """memo eq. (57), Omega_phi = -K_2 / (Omega_psi (beta - 1) sin theta) (derive/precession.py),
    with K_2 = Pk c_2 the torque term of eq. 52 for K = Pk (z_hat x p_body)
    (derive/equations_of_motion.py) and beta = (I_xy - I_z)/I_xy (memo eq. 16)."""
    from symtop_gen.derive import symbols as S
    from symtop_gen.derive.codegen import BETA
    from symtop_gen.derive.equations_of_motion import _torque_term_factors
    from symtop_gen.derive.precession import precession_rate_first_order
    w = precession_rate_first_order().subs(S.K2, Pk * _torque_term_factors()[1])
    return sp.simplify(w.subs(BETA))


def module_band_torque():
    from symtop_gen.codegen.emitter import Function
    from symtop_gen.derive import band_torque as B
    from symtop_gen.derive import symbols as S
    from symtop_gen.derive.codegen import INERTIA, KC0, KC1, P_REF, STATE, fused_accelerations
    from symtop_gen.derive.cone_torque import to_ref
    Pk = sp.Symbol("Pk", real=True)
    pb = sp.symbols("p_x p_y p_z", real=True)
    k = sp.Symbol("k", real=True)
    optics_raw = (B.A, B.D, B.eps_lit, B.eps_other)
    fns = [
        Function("band_face_k", "k(u) of one face of one band, m^3 per unit pressure, with the "
                 "torque K = P k(u) (z_hat x p_hat_body), u = z_hat . p_hat_body in [-1, 1]: the "
                 "fully lit polynomial, the lit-arc closed form (partly lit) or 0 (dark), the "
                 "cylinder's form when r1 == r0 (derive/band_torque.py; the memo's cone, eqs. "
                 "40-48, and flat top, eqs. 49-50, are special bands).  No shadows: the caller "
                 "decides which faces are lit and unshadowed.",
                 [("u", B.u), ("band", B.BAND), ("face", B.FACE)], [B.k_face_any()], scalar=True),
        Function("band_face_coefficients", "the coefficient vector c (derive/band_torque.py, "
                 "N_COEF = %d) of one face: c[0] kind (1 cylinder), c[1] u_b, c[2] sigma dr, "
                 "c[3] dz^2, c[4] L^2, c[5:7] fully lit, c[7:10] cylinder, c[10:18] lit-arc "
                 "coefficients; everything of band_face_k that does not depend on u, computed "
                 "once per shape." % B.N_COEF,
                 [("band", B.BAND), ("face", B.FACE)], B.face_coefficients()),
        Function("face_regime", "0 dark, 1 fully lit, 2 partly lit, 3 cylinder: which form of "
                 "k holds at u for the face with coefficient vector c.",
                 [("u", B.u), ("c", B.C)], [B.packed_regime()], scalar=True),
        Function("face_k_full", "k of a fully lit face from c, m^3 (k = c5 + c6 u; the memo's "
                 "eqs. 47, 49 for the cone and the top).", [("u", B.u), ("c", B.C)],
                 [B.packed_full()], scalar=True),
        Function("face_k_cylinder", "k of a cylinder's face from c, m^3 (lit on half its "
                 "circumference at every u).", [("u", B.u), ("c", B.C)], [B.packed_cylinder()],
                 scalar=True),
        Function("face_k_partial", "k of a partly lit face from c, m^3: the lit-arc closed "
                 "form (valid where face_regime is 2: there q > 0).", [("u", B.u), ("c", B.C)],
                 [B.packed_partial()], scalar=True),
        Function("band_breakpoint", "u_b = |z1 - z0| / L: for |u| < u_b both faces of the band "
                 "are partly lit, for |u| >= u_b one is fully lit and the other dark "
                 "(derive/band_torque.py).", [("band", B.BAND)], [B.breakpoint()], scalar=True),
        Function("thermal_coefficient", "E = (1 - A - D)(eps_lit - eps_other)/(eps_lit + "
                 "eps_other) of a lit face, 0 if both emissivities are 0: thermal re-emission "
                 "of the absorbed part along the face's normal, in units of the Lambertian "
                 "term (McInnes 1999, sec. 2.6.2, B_f = B_b = 2/3).  optics = (A, D, eps_lit, "
                 "eps_other).", [("optics", optics_raw)], [B.thermal_coefficient()], scalar=True),
        Function("torque_from_k", "K = P k (z_hat x p_hat_body), body frame, N m, for the "
                 "scalar k (m^3) of an axisymmetric shape (derive/band_torque.py: the band "
                 "torque is along z_hat x p_hat).", [("pb", pb), ("k", k), ("P", B.P)],
                 list(B.P * k * B.zxp(pb))),
        Function("accel_symtop_scalar_k", "memo eqs. (18), (51)-(54) fused for a torque "
                 "K = Pk (z_hat x p_hat_body) with the scalar Pk = P k(u) (N m) given: "
                 "(phi'', theta'', psi'') of the symmetric top, psi-free (codegen."
                 "fused_accelerations with k1 = 0, P k0 = Pk); y the Euler state, p_ref the "
                 "reference-frame p_hat, inertia = (I_xy, I_z).",
                 [("y", STATE), ("p_ref", P_REF), ("inertia", INERTIA), ("Pk", Pk)],
                 [e.subs({KC1: 0, KC0: Pk, S.P: 1}) for e in fused_accelerations()]),
        Function("accel_symtop_scalar_k_z", "accel_symtop_scalar_k for p_hat along the "
                 "reference Z axis (p_X = p_Y = 0 substituted, so phi drops out; p_ref[0], "
                 "p_ref[1] are not read): memo eqs. (18), (51)-(54) fused for K = Pk "
                 "(z_hat x p_hat_body).",
                 [("y", STATE), ("p_ref", P_REF), ("inertia", INERTIA), ("Pk", Pk)],
                 [e.subs({KC1: 0, KC0: Pk, S.P: 1}).subs({S.p_X: 0, S.p_Y: 0})
                  for e in fused_accelerations()]),
        Function("axis_cosine_z", "axis_cosine for p_hat along the reference Z axis (memo eq. "
                 "37, p_X = p_Y = 0): u = cos theta p_Z.",
                 [("y", STATE), ("p_ref", P_REF)],
                 [to_ref(sp.Matrix([S.p_bx, S.p_by, S.p_bz]))[2].subs(S.psi, 0)
                  .subs({S.p_X: 0, S.p_Y: 0})], scalar=True),
        Function("precession_rate_scalar_k", "memo eq. (57) for a torque K = Pk (z_hat x "
                 "p_hat_body) with the scalar Pk = P k(u) (N m) given: the fast-top precession "
                 "rate Omega_phi (rad/s) at inclination theta, node phi, spin rate Omega_psi = "
                 "psi' (rad/s); K_2 = Pk c_2 (derive/equations_of_motion.py, memo eq. 52).",
                 [("theta", S.theta), ("phi", S.phi), ("spin_rate", S.dpsi), ("Pk", Pk),
                  ("inertia", INERTIA), ("p_ref", P_REF)], [precession_scalar_k(Pk)],
                 scalar=True),
        Function("axis_cosine", "u = z_hat . p_hat_body (memo eq. 37, its z component): "
                 "cos theta p_Z + sin theta (sin phi p_X - cos phi p_Y), psi-free.",
                 [("y", STATE), ("p_ref", P_REF)],
                 [to_ref(sp.Matrix([S.p_bx, S.p_by, S.p_bz]))[2].subs(S.psi, 0)], scalar=True),
    ]
    consts = {"N_COEF": B.N_COEF}
    return ("Torque of the pressure on one band of an axisymmetric shape (beyond the memo; the "
            "memo's cone and flat top are special bands).", fns,
            _src("surface_force", "band_torque", "emit_band_torque", "codegen", "rotations",
                 "kinematics", "rigid_body", "cone_geometry", "cone_torque", "flattop_torque",
                 "equations_of_motion", "precession", "verify"), consts)
