"""What ``python -m symtop_gen.derive`` emits as generated/quaternion.py (beyond the memo).

* ``STATE_QUAT`` y = (q0, q1, q2, q3, Omega_x, Omega_y, Omega_z): the ref -> body quaternion
  (scalar first) and the body angular velocity (rad/s);
* ``p`` = emit_general_body.PARAMS_GENERAL (I_x, I_y, I_z, p_X, p_Y, p_Z, P, k1, k0), geom
  appended by the runtime.
"""
import sympy as sp

from symtop_gen.derive import symbols as S
from symtop_gen.derive.codegen import P_REF, _src
from symtop_gen.derive.emit_general_body import INERTIA3, PARAMS_GENERAL, PARAMS_GENERAL_NAMES


def module_quaternion():
    from symtop_gen.derive import quaternion as DQ
    from symtop_gen.derive.kinematics import omega_body
    from symtop_gen.codegen.emitter import Function
    rhs = DQ.rhs_quaternion()
    fns = [
        Function("rhs_quat", "dy/dt, y = (q0..q3, Omega_x, Omega_y, Omega_z): "
                 "q' = (1/2) q (x) (0, Omega) and Euler's equations (memo eq. 4), any principal "
                 "moments, fully lit shield + top torque of p_body = R(q) p_ref (eqs. 37, 47, "
                 "49); p = PARAMS_GENERAL.  R(q) is divided by |q|^2 (exact for any q != 0).",
                 [("t", sp.Symbol("t_unused")), ("y", DQ.STATE), ("p", PARAMS_GENERAL)], list(rhs)),
        Function("body_direction_quat", "memo eq. (37) with R(q): p_body = R(q) p_ref / |q|^2.",
                 [("q", DQ.Q), ("p_ref", P_REF)], list(DQ.body_direction_quat())),
        Function("sin_theta_quat", "|sin(theta)| of R(q) (distance of body z from the ref pole).",
                 [("q", DQ.Q)], [DQ.sin_theta_quat()], scalar=True),
        Function("euler_to_quat", "q_E = q_z(phi) (x) q_x(theta) (x) q_z(psi): R(q_E) = memo "
                 "eq. (10); angles = (phi, theta, psi).",
                 [("angles", S.ANGLES)], list(DQ.euler_quaternion())),
        Function("rates_to_omega", "memo eq. (14): body angular velocity from y = (phi, theta, "
                 "psi, phi', theta', psi').", [("y", S.ANGLES + S.RATES)], list(omega_body())),
        Function("quat_to_euler", "(phi, theta, psi) of R(q): phi, psi in (-pi, pi] (atan2), "
                 "theta in [0, pi]; phi and psi are undefined where sin(theta) = 0.",
                 [("q", DQ.Q)], DQ.euler_from_quaternion()),
        Function("omega_to_rates", "memo eq. (14) inverted: (phi', theta', psi') from Omega at "
                 "angles (phi, theta, psi); singular at sin(theta) = 0.",
                 [("angles", S.ANGLES), ("omega", DQ.OMEGA)], list(DQ.rates_from_omega())),
        Function("quat_accel", "d/dt (q, Omega) for a given body-frame torque K (N m): "
                 "q' = (1/2) q (x) (0, Omega) and Euler's equations (memo eq. 4), inertia3 = "
                 "(I_x, I_y, I_z); for models that compose their own torque.",
                 [("y", DQ.STATE), ("K", (S.K_x, S.K_y, S.K_z)), ("inertia3", INERTIA3)],
                 list(DQ.rhs_torque())),
        Function("invariants_quat", "out = (kinetic energy (J), |L| (kg m^2/s), L_ref x, y, z, "
                 "|q|) at y = (q, Omega), inertia3 = (I_x, I_y, I_z).",
                 [("y", DQ.STATE), ("inertia3", INERTIA3)], DQ.invariants_quaternion()),
    ]
    consts = {"PARAMS_GENERAL": PARAMS_GENERAL_NAMES,
              "STATE_QUAT": ("q0", "q1", "q2", "q3", "Omega_x", "Omega_y", "Omega_z")}
    return ("Quaternion + body-rate equations of motion, no Euler-angle singularity "
            "(beyond the memo).", fns,
            _src("rotations", "kinematics", "rigid_body", "cone_geometry", "surface_force",
                 "cone_torque", "flattop_torque", "codegen", "general_body", "quaternion",
                 "emit_general_body", "emit_quaternion"), consts)
