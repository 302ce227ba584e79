"""What ``python -m symtop_gen.derive`` emits into generated/sunline.py.

Parameter layouts (written into the generated module as constants):

* ``orbit``   = (n_orb, e_orb, M_0): mean motion (rad/s), eccentricity (0 = circular), mean
  anomaly at t = 0 (rad); semi-major axis 1 AU.
* ``p``       = codegen.PARAMS + orbit = (I_xy, I_z, p_X, p_Y, p_Z, P, k1, k0, n_orb, e_orb, M_0)
  for the fused right-hand side: p_hat fixed in the Sun-line frame, P the pressure at 1 AU,
  the torque P (1 AU/r)^2 (k1 p_z + k0) (z_hat x p_body) (the fully lit shield and top, as in
  codegen.module_symtop_rhs).
"""
import sympy as sp

from symtop_gen.derive import symbols as S
from symtop_gen.derive.codegen import BETA, GEOM, INERTIA, KC0, KC1, P_REF, PARAMS, PARAM_NAMES, STATE, _src
from symtop_gen.derive.earth_orbit import (ECCENTRICITY_MAX, EARTH_ECCENTRICITY, M0, NEWTON_ITERATIONS,
                                e_orb, n_orb, orbit_outputs)

ORBIT = (n_orb, e_orb, M0)
ORBIT_NAMES = ("n_orb", "e_orb", "M_0")
SUNLINE_PARAMS = PARAMS + ORBIT
SUNLINE_PARAM_NAMES = PARAM_NAMES + ORBIT_NAMES


def _precession_expectation():
    """(Omega_57, dOmega/dtheta, d2Omega/dtheta2, rate to 1st order, rate to 2nd order) in the
    Sun-line frame, from symtop_gen.derive.sunline_frame.precession_shift with Omega_p = memo eq. 57."""
    from symtop_gen.derive.precession import precession_rate_explicit
    from symtop_gen.derive.sunline_frame import omega_p_function, phi_i, precession_shift, theta_i
    w = precession_rate_explicit().subs(BETA)
    d1 = sp.diff(w, S.theta)
    d2 = sp.diff(d1, S.theta)
    O = omega_p_function()(theta_i)
    o0, o1, o2 = sp.symbols("o0 o1 o2")
    _, r1, r2 = precession_shift()
    rep = lambda e: e.subs({O.diff(theta_i, 2): o2}).subs({O.diff(theta_i): o1}).subs({O: o0}) \
        .subs({theta_i: S.theta, phi_i: S.phi})  # noqa: E731
    r1, r2 = rep(r1), rep(r2)
    vals = {o0: w, o1: d1, o2: d2}
    return [w, d1, d2, (o0 + r1).subs(vals), (o0 + r1 + r2).subs(vals)]


def fused_accelerations_sunline(scale):
    """(phi'', theta'', psi'') of the symmetric top, Euler angles from the Sun-line frame
    (memo eq. (18) plus derive/sunline_frame.py's frame terms), under the fully lit torque
    K = P scale (k1 p_z + k0)(z_hat x p_body) of memo eqs. (51)-(54) with the pressure scaled
    by ``scale`` ((1 AU/r)^2); lambda', lambda'' still the symbols S.dlam, S.ddlam."""
    from symtop_gen.derive.cone_torque import to_ref
    from symtop_gen.derive.sunline_frame import symmetric_top_accelerations_sunline
    acc = symmetric_top_accelerations_sunline().subs(BETA)
    zxp = sp.Matrix([-S.p_by, S.p_bx, 0])
    K = to_ref(S.P * scale * (KC1 * S.p_bz + KC0) * zxp)
    return acc.subs({S.K_x: K[0], S.K_y: K[1], S.K_z: K[2]})


def module_sunline():
    from symtop_gen.derive.kinematics import omega_body  # noqa: F401  (cached by sunline_frame)
    from symtop_gen.derive.rotations import R_body
    from symtop_gen.derive.sunline_frame import omega_sunline, symmetric_top_accelerations_sunline
    from symtop_gen.codegen.emitter import Function
    acc = symmetric_top_accelerations_sunline().subs(BETA)
    E, lam, dlam, ddlam, scale = orbit_outputs()
    acc_K = fused_accelerations_sunline(scale).subs({S.dlam: dlam, S.ddlam: ddlam})
    Ks = (S.K_x, S.K_y, S.K_z)
    w = omega_sunline()
    I = sp.diag(S.I_xy, S.I_xy, S.I_z)
    Lb = I * w
    Lr = R_body().T * Lb
    T = (w.T * I * w)[0] / 2
    fns = [
        Function("orbit_state", "Earth's orbit (derive/earth_orbit.py): out = (E, lambda(t) - "
                 "lambda(0), lambda' (rad/s), lambda'' (rad/s^2), (1 AU/r)^2) at t (s); orbit = "
                 "(n_orb, e_orb, M_0); E by %d unrolled Newton steps on Kepler's equation "
                 "(0 <= e_orb <= %g)." % (NEWTON_ITERATIONS, ECCENTRICITY_MAX),
                 [("t", S.t), ("orbit", ORBIT)], [E, lam, dlam, ddlam, scale]),
        Function("accel_symtop_sunline", "(phi'', theta'', psi'') of the symmetric "
                 "top, Euler angles from the Sun-line frame turning at lambda' about its +Y axis; "
                 "K = body-frame torque (N m), lam_rates = (lambda', lambda''). lambda' = lambda'' "
                 "= 0 is memo eq. (18).",
                 [("y", STATE), ("K", Ks), ("inertia", INERTIA), ("lam_rates", (S.dlam, S.ddlam))],
                 list(acc)),
        Function("rhs_symtop_sunline", "dy/dt of the symmetric top in the Sun-line "
                 "frame with the fully lit shield and top, p_hat fixed in that frame, pressure "
                 "P (1 AU/r)^2, lambda', lambda'' and r from the orbit at t; p = SUNLINE_PARAMS.",
                 [("t", S.t), ("y", STATE), ("p", SUNLINE_PARAMS)], list(S.RATES) + list(acc_K)),
        Function("invariants_sunline", "out = (Omega_z, kinetic energy (J), |L| "
                 "(kg m^2/s), L in Sun-line components x, y, z) with the full body rate "
                 "(eq. 14 + R (0, lambda', 0)).",
                 [("y", STATE), ("inertia", INERTIA), ("dlam", S.dlam)],
                 [w[2], T, sp.sqrt(Lb.dot(Lb)), Lr[0], Lr[1], Lr[2]]),
        Function("precession_rate_sunline", "out = (Omega_p of memo eq. 57, "
                 "dOmega_p/dtheta, d2Omega_p/dtheta2, mean precession rate 2 pi/period in the "
                 "Sun-line frame to first order in lambda', the same to second order) for an axis "
                 "starting at Sun angle theta, node phi (derive.sunline_frame.precession_shift).",
                 [("theta", S.theta), ("phi", S.phi), ("spin_rate", S.dpsi), ("dlam", S.dlam),
                  ("geom", GEOM), ("inertia", INERTIA), ("p_ref", P_REF), ("P", S.P)],
                 _precession_expectation()),
    ]
    consts = {"ORBIT": ORBIT_NAMES, "SUNLINE_PARAMS": SUNLINE_PARAM_NAMES,
              "NEWTON_ITERATIONS": NEWTON_ITERATIONS, "ECCENTRICITY_MAX": ECCENTRICITY_MAX,
              "EARTH_ECCENTRICITY": EARTH_ECCENTRICITY}
    return ("Sun-line frame and Earth's orbit (beyond the memo).", fns,
            _src("rotations", "kinematics", "rigid_body", "cone_geometry", "surface_force",
                 "cone_torque", "flattop_torque", "equations_of_motion", "precession",
                 "sunline_frame", "earth_orbit", "emit_sunline", "codegen"), consts)
