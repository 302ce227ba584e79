"""What ``python -m symtop_gen.derive`` emits as generated/general_body.py (beyond the memo).

Parameter layout (written into the generated module as constants):

* ``PARAMS_GENERAL`` = (I_x, I_y, I_z, p_X, p_Y, p_Z, P, k1, k0); the runtime appends geom
  (codegen.GEOM) for its events.  K = P (k1 p_z + k0)(z_hat x p_body), (k1, k0) from
  generated shield_torque.torque_coefficients(geom), exactly as rhs_symtop.
* ``y`` = (phi, theta, psi, phi', theta', psi') as for the symmetric top.
"""
import sympy as sp

from symtop_gen.derive import symbols as S
from symtop_gen.derive.codegen import KC0, KC1, P_REF, STATE, _src

INERTIA3 = (S.I_x, S.I_y, S.I_z)
PARAMS_GENERAL = INERTIA3 + P_REF + (S.P, KC1, KC0)
PARAMS_GENERAL_NAMES = ("I_x", "I_y", "I_z", "p_X", "p_Y", "p_Z", "P", "k1", "k0")


def module_general_body():
    from symtop_gen.derive.general_body import general_accelerations, general_rhs_accelerations
    from symtop_gen.derive.kinematics import omega_body
    from symtop_gen.derive.rotations import R_body
    from symtop_gen.codegen.emitter import Function
    acc = general_accelerations()
    acc_K = general_rhs_accelerations()
    w = omega_body()
    I = sp.diag(*INERTIA3)
    Lb = I * w
    Lr = R_body().T * Lb
    fns = [
        Function("rhs_general", "memo eq. (15) solved, with the fully lit shield and top (eqs. "
                 "47, 49): dy/dt of any rigid body (principal moments I_x, I_y, I_z), "
                 "y = (phi, theta, psi, phi', theta', psi'), p = PARAMS_GENERAL.",
                 [("t", sp.Symbol("t_unused")), ("y", STATE), ("p", PARAMS_GENERAL)],
                 list(S.RATES) + list(acc_K)),
        Function("accel_general", "memo eq. (15) solved: (phi'', theta'', psi'') of any rigid "
                 "body for a given body-frame torque K (N m), inertia3 = (I_x, I_y, I_z).",
                 [("y", STATE), ("K", (S.K_x, S.K_y, S.K_z)), ("inertia3", INERTIA3)], list(acc)),
        Function("invariants_general", "memo eqs. (1), (14): out = (Omega_x, Omega_y, Omega_z, "
                 "kinetic energy (J), |L| (kg m^2/s), L_ref x, y, z) at y, any principal moments.",
                 [("y", STATE), ("inertia3", INERTIA3)],
                 list(w) + [(w.T * I * w)[0] / 2, sp.sqrt(Lb.dot(Lb)), Lr[0], Lr[1], Lr[2]]),
    ]
    consts = {"PARAMS_GENERAL": PARAMS_GENERAL_NAMES,
              "STATE": ("phi", "theta", "psi", "dphi", "dtheta", "dpsi")}
    return ("Any rigid body with the shield torques, memo eq. (15) (beyond the memo).",
            fns, _src("rotations", "kinematics", "rigid_body", "cone_geometry", "surface_force",
                      "cone_torque", "flattop_torque", "codegen", "general_body",
                      "emit_general_body"), consts)
