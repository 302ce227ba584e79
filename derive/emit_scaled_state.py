"""What ``python -m symtop_gen.derive`` emits into generated/scaled_state.py (the accuracy lever).

Layouts (written into the generated module as constants):

* ``y``  = SCALED_STATE = (v, theta, u, v', theta', u') with phi = v + W_phi t, psi = u + W_psi t
* ``p``  = codegen.PARAMS + (W_phi, W_psi): the fused RHS's parameters and the two mean rates
"""
from functools import lru_cache

from symtop_gen.derive import symbols as S
from symtop_gen.derive.codegen import GEOM, P_REF, PARAM_NAMES, PARAMS, STATE, _src, validity_margins
from symtop_gen.derive.scaled_state import (MEAN_RATES, SCALED_STATE, from_plain, scaled_rhs,
                                 spin_mean_rate, substitution, to_plain)

SCALED_PARAMS = PARAMS + MEAN_RATES
SCALED_PARAM_NAMES = PARAM_NAMES + ("W_phi", "W_psi")


@lru_cache(maxsize=None)
def scaled_rhs_outputs():
    """memo eqs. (18), (51)-(54) in the scaled state: the six expressions generated rhs_scaled
    emits (d/dt of SCALED_STATE in t, SCALED_STATE, SCALED_PARAMS), built from generated
    rhs_symtop's own outputs; shared with derive/taylor.py (Taylor recurrences)."""
    from symtop_gen.derive.codegen import module_symtop_rhs
    plain = module_symtop_rhs()[1][0].outputs          # exactly generated rhs_symtop's outputs
    return tuple(scaled_rhs(plain))


def module_scaled_state():
    from symtop_gen.codegen.emitter import Function
    fns = [
        Function("rhs_scaled", "memo eqs. (18), (51)-(54) in the scaled state (beyond the memo): "
                 "d/dt (v, theta, u, v', theta', u'), phi = v + W_phi t, "
                 "psi = u + W_psi t; p = SCALED_PARAMS.",
                 [("t", S.t), ("y", SCALED_STATE), ("p", SCALED_PARAMS)],
                 list(scaled_rhs_outputs())),
        Function("validity_margins_scaled", "memo eq. (33) at the scaled state: as "
                 "generated/shield_torque.py's validity_margins (cone and top lit margins, "
                 "|sin(theta)|) with phi = v + W_phi t.",
                 [("t", S.t), ("y", SCALED_STATE), ("w", MEAN_RATES), ("p_ref", P_REF),
                  ("geom", GEOM)],
                 [e.xreplace(substitution()) for e in validity_margins()]),
        Function("to_plain", "the plain state (phi, theta, psi, phi', theta', psi') of the "
                 "scaled state y at time t; w = (W_phi, W_psi).",
                 [("t", S.t), ("y", SCALED_STATE), ("w", MEAN_RATES)], to_plain()),
        Function("from_plain", "the scaled state of the plain state y at time t; "
                 "w = (W_phi, W_psi).", [("t", S.t), ("y", STATE), ("w", MEAN_RATES)],
                 from_plain()),
        Function("spin_mean_rate", "W_psi = Omega_z - W_phi cos(theta), the axial integral "
                 "(memo eq. 20) with phi' = W_phi.",
                 [("theta", S.theta), ("Omega_z", S.Om_z), ("W_phi", MEAN_RATES[0])],
                 [spin_mean_rate()], scalar=True),
    ]
    consts = {"SCALED_STATE": ("v", "theta", "u", "dv", "dtheta", "du"),
              "SCALED_PARAMS": SCALED_PARAM_NAMES}
    return ("Better-scaled state for long runs: phi and psi with their mean rates taken out "
            "(beyond the memo).", fns,
            _src("rotations", "kinematics", "rigid_body", "cone_geometry", "surface_force",
                 "cone_torque", "flattop_torque", "codegen", "verify", "scaled_state", "emit_scaled_state"),
            consts)
