"""What ``python -m symtop_gen.derive`` emits as generated/sunline_bodies.py: any rigid body and
the quaternion state in the Sun-line frame (derive/sunline_bodies.py; beyond the memo).

Parameter layout (written into the generated module as a constant):

* ``SUNLINE_GENERAL_PARAMS`` = emit_general_body.PARAMS_GENERAL + emit_sunline.ORBIT =
  (I_x, I_y, I_z, p_X, p_Y, p_Z, P, k1, k0, n_orb, e_orb, M_0): p_hat fixed in the Sun-line
  frame, P the pressure at 1 AU, the torque P (1 AU/r)^2 (k1 p_z + k0)(z_hat x p_body); the
  runtime appends its event tail.
"""
import sympy as sp

from symtop_gen.derive import symbols as S
from symtop_gen.derive.codegen import STATE, _src
from symtop_gen.derive.emit_general_body import INERTIA3, PARAMS_GENERAL, PARAMS_GENERAL_NAMES
from symtop_gen.derive.emit_sunline import ORBIT, ORBIT_NAMES

SUNLINE_GENERAL_PARAMS = PARAMS_GENERAL + ORBIT
SUNLINE_GENERAL_PARAM_NAMES = PARAMS_GENERAL_NAMES + ORBIT_NAMES


def module_sunline_bodies():
    from symtop_gen.codegen.emitter import Function
    from symtop_gen.derive import quaternion as DQ
    from symtop_gen.derive import sunline_bodies as D
    fns = [
        Function("rhs_general_sunline", "dy/dt of any rigid body (principal moments I_x, I_y, "
                 "I_z), Euler angles from the Sun-line frame (memo eq. 4 with the Sun-line body "
                 "rate, derive/sunline_bodies.py), the fully lit shield and top (eqs. 47, 49), "
                 "p_hat fixed in that frame, pressure P (1 AU/r)^2; p = SUNLINE_GENERAL_PARAMS.",
                 [("t", S.t), ("y", STATE), ("p", SUNLINE_GENERAL_PARAMS)],
                 list(S.RATES) + list(D.rhs_general_sunline_accelerations())),
        Function("rhs_quat_sunline", "d/dt (q, Omega): q the attitude relative to the Sun-line "
                 "frame, q' = (1/2) q (x) (0, Omega - R(q) (0, lambda', 0)), Omega the inertial "
                 "body rate by Euler's equations (memo eq. 4), the fully lit shield and top "
                 "torque of p_body = R(q) p_ref (eqs. 37, 47, 49) scaled by (1 AU/r)^2; "
                 "p = SUNLINE_GENERAL_PARAMS.",
                 [("t", S.t), ("y", DQ.STATE), ("p", SUNLINE_GENERAL_PARAMS)],
                 list(D.rhs_quaternion_sunline())),
        Function("relative_rate_sunline", "Omega - R(q) (0, lambda', 0): the body's angular "
                 "velocity relative to the Sun-line frame (body components) at y = (q, Omega).",
                 [("y", DQ.STATE), ("dlam", S.dlam)], list(D.relative_rate())),
        Function("omega_sunline_body", "the inertial body rate Omega (body components) of the "
                 "Euler state y measured from the Sun-line frame: memo eq. (14) + R (0, "
                 "lambda', 0).", [("y", STATE), ("dlam", S.dlam)],
                 list(D.omega_sunline_body())),
    ]
    consts = {"SUNLINE_GENERAL_PARAMS": SUNLINE_GENERAL_PARAM_NAMES}
    return ("Any rigid body and the quaternion state in the Sun-line frame (beyond the memo).",
            fns, _src("rotations", "kinematics", "rigid_body", "cone_geometry", "surface_force",
                      "cone_torque", "flattop_torque", "codegen", "general_body", "quaternion",
                      "sunline_frame", "earth_orbit", "emit_general_body", "emit_sunline",
                      "sunline_bodies", "emit_sunline_bodies"), consts)
