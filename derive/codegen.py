"""What ``python -m symtop_gen.derive`` emits into ``generated/`` -- every function from a derivation.

Parameter layouts (also written into the generated modules as constants):

* ``geom``    = (a, b, h, alpha, A_C, A_T, D_C, D_T)  shield geometry and optics
* ``inertia`` = (I_xy, I_z)
* ``p``       = inertia + (p_X, p_Y, p_Z, P, k1, k0)   the fused right-hand side's parameters,
  with K = P (k1 p_z + k0) (z_hat x p_body) the fully lit torque (k1, k0 from
  ``torque_coefficients(geom)``)
* ``y``       = (phi, theta, psi, phi', theta', psi')
"""
from pathlib import Path

import sympy as sp

from symtop_gen.derive import symbols as S

DERIVE_DIR = Path(__file__).resolve().parent
#: where `make derive` writes: the repository's generated/ (installed as symtop_gen.generated)
GENERATED_DIR = DERIVE_DIR.parent / "generated"
GEOM = (S.a, S.b, S.h, S.alpha, S.A_C, S.A_T, S.D_C, S.D_T)
GEOM_NAMES = ("a", "b", "h", "alpha", "A_C", "A_T", "D_C", "D_T")
INERTIA = (S.I_xy, S.I_z)
P_REF = (S.p_X, S.p_Y, S.p_Z)
P_BODY = (S.p_bx, S.p_by, S.p_bz)
# the fused right-hand side's parameters: the fully lit torque is exactly
# K = P (k1 p_z + k0) (z_hat x p_body), k1, k0 functions of geom only (torque_coefficients)
KC1, KC0 = sp.symbols("k_1 k_0", real=True)
PARAMS = INERTIA + P_REF + (S.P, KC1, KC0)
PARAM_NAMES = ("I_xy", "I_z", "p_X", "p_Y", "p_Z", "P", "k1", "k0")
STATE = S.ANGLES + S.RATES
BETA = {S.beta: (S.I_xy - S.I_z) / S.I_xy}

LAYOUT = {"GEOM": GEOM_NAMES, "INERTIA": ("I_xy", "I_z"), "PARAMS": PARAM_NAMES,
          "STATE": ("phi", "theta", "psi", "dphi", "dtheta", "dpsi")}


def _src(*mods):
    """The derivation sources of a generated module as (label, path): labels are the
    repository paths, the same in a checkout and in an installed copy."""
    from symtop_gen.codegen import emitter
    return ([("derive/%s.py" % m, DERIVE_DIR / (m + ".py")) for m in mods]
            + [("symtop_gen/codegen/emitter.py", Path(emitter.__file__).resolve())])


def torque_coefficients():
    """(k1, k0): the fully lit cone + top torque per unit pressure is (k1 p_z + k0)(z x p_body),
    exactly; k0 comes from diffuse reflection only."""
    from symtop_gen.derive.cone_torque import cone_torque_full, torque_scalar
    from symtop_gen.derive.flattop_torque import top_torque
    k = sp.expand(torque_scalar(cone_torque_full(S.A_C, S.D_C) + top_torque(S.A_T, S.D_T)) / S.P)
    k1 = k.coeff(S.p_bz, 1)
    k0 = k.coeff(S.p_bz, 0)
    assert sp.expand(k - k1 * S.p_bz - k0) == 0 and not (k1.free_symbols | k0.free_symbols) & set(P_BODY)
    return sp.factor(k1), sp.factor(k0)


def module_shield_torque():
    from symtop_gen.derive.cone_torque import cone_torque_full, lit_margin
    from symtop_gen.derive.equations_of_motion import G_parts
    from symtop_gen.derive.flattop_torque import top_torque
    from symtop_gen.derive.rotations import R_body
    from symtop_gen.codegen.emitter import Function
    Kc = cone_torque_full(S.A_C, S.D_C)
    Kt = top_torque(S.A_T, S.D_T)
    pb = R_body() * sp.Matrix(P_REF)
    GC, GT = G_parts()
    fns = [
        Function("body_direction", "memo eq. (37): p_body = R(phi, theta, psi) p_ref.",
                 [("angles", S.ANGLES), ("p_ref", P_REF)], list(pb)),
        Function("torque_cone", "memo eq. (47): torque on the fully lit cone frustum, body "
                 "frame, N m (specular A_C and Lambertian D_C; memo: D_C = 0).",
                 [("pb", P_BODY), ("geom", GEOM), ("P", S.P)], list(Kc)),
        Function("torque_top", "memo eq. (49): torque on the lit flat top, body frame, N m.",
                 [("pb", P_BODY), ("geom", GEOM), ("P", S.P)], list(Kt)),
        Function("torque_total", "memo eqs. (47) + (49): cone + flat top, body frame, N m.",
                 [("pb", P_BODY), ("geom", GEOM), ("P", S.P)], list(Kc + Kt)),
        Function("lit_margins", "memo eq. (33): out[0] = min over the cone of cos(chi) "
                 "(> 0 iff fully lit), out[1] = cos(chi) of the flat top (> 0 iff lit).",
                 [("pb", P_BODY), ("geom", GEOM)], [lit_margin(), -S.p_bz]),
        Function("validity_margins", "memo eq. (33) at the state: out = (min over the cone of "
                 "cos(chi), cos(chi) of the flat top, |sin(theta)|); the shield is fully lit iff "
                 "out[0] > 0 and out[1] > 0, and Euler angles are singular where out[2] -> 0.  "
                 "Exactly independent of psi (proved in derive.codegen.validity_margins), "
                 "emitted at psi = 0.",
                 [("y", STATE), ("p_ref", P_REF), ("geom", GEOM)], validity_margins()),
        Function("validity_margins_z", "memo eq. (33): validity_margins for p_hat along the "
                 "reference Z axis (p_X = p_Y = 0 substituted; p_ref[0], p_ref[1] are not read).",
                 [("y", STATE), ("p_ref", P_REF), ("geom", GEOM)],
                 [e.subs({S.p_X: 0, S.p_Y: 0}) for e in validity_margins()]),
        Function("torque_coefficients", "out = (k1, k0) with the fully lit torque "
                 "K = P (k1 p_z + k0) (z_hat x p_body), m^3 (memo eqs. 47-50; k0 = 0 if D = 0).",
                 [("geom", GEOM)], list(torque_coefficients())),
        Function("G_parts", "memo eq. (54): out = (G_C, G_T), 1/s^2 (specular model, D = 0).",
                 [("geom", GEOM), ("inertia", INERTIA), ("P", S.P)], [GC, GT]),
    ]
    return ("Shield torques, memo eqs. (37)-(54), body frame.", fns,
            _src("rotations", "cone_geometry", "surface_force", "cone_torque", "flattop_torque",
                 "equations_of_motion", "codegen", "verify"))


def fused_accelerations_any_psi():
    """memo eqs. (18), (51)-(54): (phi'', theta'', psi'') of the symmetric top under the fully lit
    torque K = P (k1 p_z + k0)(z_hat x p_body), as the derivation gives them (psi appears)."""
    from symtop_gen.derive.cone_torque import to_ref
    from symtop_gen.derive.rigid_body import symmetric_top_accelerations
    acc = symmetric_top_accelerations().subs(BETA)
    zxp = sp.Matrix([-S.p_by, S.p_bx, 0])
    K = to_ref(S.P * (KC1 * S.p_bz + KC0) * zxp)
    return acc.subs({S.K_x: K[0], S.K_y: K[1], S.K_z: K[2]})


def spin_phase_free_residual():
    """d/dpsi of each fused acceleration: identically zero (checked by ``spin_phase_free``)."""
    return [sp.diff(e, S.psi) for e in fused_accelerations_any_psi()]


def fused_accelerations():
    """memo eqs. (18), (51)-(54): the fused accelerations with psi set to 0.

    They do not depend on the spin phase psi at all: z_hat x p_body is z_hat x p in the node frame
    rotated about z_hat by psi, p_z is unchanged by that rotation, and the symmetric top's
    equations use the torque only through its node-frame components.  This is proved here (each
    d/dpsi reduces to 0 modulo sin^2 + cos^2 = 1, derive.verify.trig_poly_zero; also a row of
    `make check`), so psi = 0 is exact and drops sin(psi), cos(psi) from the right-hand side
    (111/112/247 -> 42/49/102 operations before CSE); tan and sin(2 theta) are then
    written with sin(theta), cos(theta), leaving four libm calls; psi'' is taken from the
    axial integral (``_psi_from_axial_integral``)."""
    from symtop_gen.derive.verify import trig_poly_zero
    res = spin_phase_free_residual()
    proved = [trig_poly_zero(sp.together(d)) for d in res]
    if proved != [True, True, True]:
        raise AssertionError(f"fused accelerations depend on psi: {proved}")
    acc = fused_accelerations_any_psi().subs(S.psi, 0)
    # one sin/cos pair per angle: tan and the double angle in terms of them (exact identities)
    acc = acc.replace(sp.tan, lambda x: sp.sin(x) / sp.cos(x))
    acc = acc.replace(lambda e: isinstance(e, sp.sin) and (e.args[0] / 2).is_Symbol,
                      lambda e: 2 * sp.sin(e.args[0] / 2) * sp.cos(e.args[0] / 2))
    return _psi_from_axial_integral(acc)


def _psi_from_axial_integral(acc):
    """psi'' from the axial integral (memo eqs. 19-20): the fused torque has no body-z component,
    so Omega_z = psi' + phi' cos(theta) is constant along these accelerations (proved below,
    exactly) and d Omega_z/dt = 0 gives psi'' through phi'' -- a few operations instead of the
    solved form's ~100, with phi'' shared by CSE."""
    from symtop_gen.derive.rigid_body import axial_rate
    from symtop_gen.derive.verify import trig_poly_zero
    w = axial_rate()
    dw = sum(sp.diff(w, q) * dq for q, dq in zip(S.ANGLES, S.RATES))
    dw += sp.diff(w, S.dphi) * acc[0] + sp.diff(w, S.dtheta) * acc[1] + sp.diff(w, S.dpsi) * S.ddpsi
    if trig_poly_zero(sp.together(dw.subs(S.ddpsi, acc[2]))) is not True:
        raise AssertionError("the fused accelerations do not conserve Omega_z")
    # dw is linear in psi'': solve it without simplifying, so phi'' stays a shared subexpression
    coeff = sp.diff(dw, S.ddpsi)
    assert not coeff.has(S.ddpsi) and coeff != 0
    return sp.Matrix([acc[0], acc[1], -dw.subs(S.ddpsi, 0) / coeff])


def validity_margins():
    """memo eq. (33) as functions of the state: (cone lit margin, top lit margin, |sin theta|)
    with p_body = R(phi, theta, psi) p_ref (memo eq. 37), proved independent of psi and taken at
    psi = 0 (the cone margin depends on p_body through p_z and p_x^2 + p_y^2 only)."""
    from symtop_gen.derive.cone_torque import lit_margin
    from symtop_gen.derive.rotations import R_body
    from symtop_gen.derive.verify import trig_poly_zero
    pb = R_body() * sp.Matrix(P_REF)
    out = [lit_margin().xreplace(dict(zip(P_BODY, pb))), -pb[2]]
    proved = [trig_poly_zero(sp.together(sp.diff(e, S.psi))) for e in out]
    if proved != [True, True]:
        raise AssertionError(f"lit margins depend on psi: {proved}")
    return [e.subs(S.psi, 0) for e in out] + [sp.Abs(sp.sin(S.theta))]


def check_rows():
    """Beyond the memo: the fused right-hand side is independent of the spin phase psi."""
    from symtop_gen.derive.verify import Row, trig_poly_zero
    proved = [trig_poly_zero(sp.together(d)) for d in spin_phase_free_residual()]
    ok = proved == [True, True, True]
    return [Row("spin-phase", "fused accelerations (memo eqs. 18, 51-54) independent of psi "
                "(generated RHS evaluated at psi = 0)", "agrees" if ok else "erratum",
                "d/dpsi = 0 identically (mod sin^2 + cos^2 = 1)" if ok else f"not proved: {proved}")]


def module_symtop_rhs():
    from symtop_gen.derive.rigid_body import symmetric_top_accelerations
    from symtop_gen.codegen.emitter import Function
    acc = symmetric_top_accelerations().subs(BETA)
    acc_K = fused_accelerations()
    Ks = (S.K_x, S.K_y, S.K_z)
    fns = [
        Function("rhs_symtop", "memo eqs. (18), (51)-(54): dy/dt of the symmetric top with the "
                 "fully lit shield and top, y = (phi, theta, psi, phi', theta', psi'), "
                 "p = PARAMS.", [("t", sp.Symbol("t_unused")), ("y", STATE), ("p", PARAMS)],
                 list(S.RATES) + list(acc_K)),
        Function("accel_symtop", "memo eq. (18): (phi'', theta'', psi'') of the symmetric top "
                 "for a given body-frame torque K (N m).",
                 [("y", STATE), ("K", Ks), ("inertia", INERTIA)], list(acc)),
        Function("rhs_symtop_z", "memo eqs. (18), (51)-(54): rhs_symtop for p_hat along the "
                 "reference Z axis (the Sun-line frame's default): p_X = p_Y = 0 substituted, "
                 "so phi drops out (p = PARAMS; p[2], p[3] are not read).",
                 [("t", sp.Symbol("t_unused")), ("y", STATE), ("p", PARAMS)],
                 [e.subs({S.p_X: 0, S.p_Y: 0}) for e in list(S.RATES) + list(acc_K)]),
    ]
    return ("Symmetric-top right-hand sides, memo eqs. (18) and (51)-(54).", fns,
            _src("rotations", "kinematics", "rigid_body", "cone_geometry", "surface_force",
                 "cone_torque", "flattop_torque", "codegen", "verify"))


def module_invariants():
    from symtop_gen.derive.kinematics import omega_body
    from symtop_gen.derive.rotations import R_body
    from symtop_gen.codegen.emitter import Function
    w = omega_body()
    I = sp.diag(S.I_xy, S.I_xy, S.I_z)
    Lb = I * w
    Lr = R_body().T * Lb
    T = (w.T * I * w)[0] / 2
    fns = [Function("invariants", "memo eqs. (14), (20): out = (Omega_z = psi' + phi' cos(theta),"
                    " kinetic energy (J), |L| (kg m^2/s), L_ref x, y, z).",
                    [("y", STATE), ("inertia", INERTIA)],
                    [w[2], T, sp.sqrt(Lb.dot(Lb)), Lr[0], Lr[1], Lr[2]])]
    return ("Conserved and monitored quantities, memo eqs. (14) and (19)-(22).", fns,
            _src("rotations", "kinematics", "codegen"))


def module_precession():
    from symtop_gen.derive.precession import nulling_residual_scaled, precession_rate_explicit
    from symtop_gen.codegen.emitter import Function
    w = precession_rate_explicit().subs(BETA)
    res = nulling_residual_scaled()
    fns = [
        Function("precession_rate", "memo eq. (57): fast-top precession rate Omega_phi (rad/s) "
                 "for spin rate Omega_psi = psi' (rad/s); specular model.",
                 [("theta", S.theta), ("phi", S.phi), ("spin_rate", S.dpsi), ("geom", GEOM),
                  ("inertia", INERTIA), ("p_ref", P_REF), ("P", S.P)], [w], scalar=True),
        Function("nulling_residual", "memo eq. (61): out = (G I_xy sin(alpha)/(pi P), its "
                 "derivative in alpha); geom[3] (alpha) is ignored in favour of the argument.",
                 [("alpha", S.alpha), ("geom", (S.a, S.b, S.h, None, S.A_C, S.A_T))],
                 [res, sp.diff(res, S.alpha)]),
    ]
    return ("Fast-top precession and its nulling, memo eqs. (55)-(61).", fns,
            _src("rigid_body", "cone_torque", "flattop_torque", "equations_of_motion",
                 "precession", "codegen"))


def module_constants():
    from symtop_gen.derive import surface_force as F
    consts = {
        "SOLAR_FLUX_1AU": float(F.SOLAR_FLUX_1AU),
        "SPEED_OF_LIGHT": float(F.SPEED_OF_LIGHT),
        "RADIATION_PRESSURE_1AU": float(F.radiation_pressure_1au()),
        "PROTON_MASS": float(F.PROTON_MASS),
        "WIND_DENSITY_MEMO": float(F.WIND_DENSITY_MEMO),
        "WIND_SPEED_MEMO": float(F.WIND_SPEED_MEMO),
        "WIND_PRESSURE_MEMO": float(F.wind_pressure()),
        "WIND_ABERRATION_MEMO": float(F.wind_aberration_angle()),
        "ORBITAL_SPEED": float(F.ORBITAL_SPEED),
        "ASTRONOMICAL_UNIT": float(F.ASTRONOMICAL_UNIT),
        "SIDEREAL_YEAR": float(F.SIDEREAL_YEAR),
    }
    for k, v in LAYOUT.items():
        consts[k] = v
    return ("Physical constants and parameter layouts (memo sections 3.2.2-3.2.3, eq. 36).",
            [], _src("surface_force", "codegen"), consts)


def _resolve(ref):
    import importlib
    mod, fn = ref.split(":")
    return getattr(importlib.import_module(mod), fn)


#: seed of SymPy's global random generator during a derivation (factorisation is unique, but
#: Wang's algorithm picks random evaluation points, and a rare unseeded draw is very slow)
SYMPY_SEED = 20261215


def render_all():
    """{file name: text} for every generated module listed in derive/registry.py."""
    from symtop_gen.derive.registry import GENERATED
    from symtop_gen.codegen.emitter import render_module
    import sympy.core.random as sympy_random
    out = {}
    for name, ref in GENERATED.items():
        # SymPy's factor/gcd draw evaluation points from its global generator: seeded per
        # module, every derivation takes the same path (and time) in every process
        sympy_random.seed(SYMPY_SEED)
        spec = _resolve(ref)()
        doc, fns, sources = spec[:3]
        consts = spec[3] if len(spec) > 3 else None
        out[name + ".py"] = render_module(doc, fns, sources, consts)
    out["__init__.py"] = ('"""Generated by `make derive` -- DO NOT EDIT.  See derive/codegen.py."""\n')
    return out
