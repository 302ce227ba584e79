"""symtop-gen: the spin dynamics of a conically shielded spinning spacecraft (Murison 1999).

Everything numerical comes from generated/ (``make derive``); this package is the thin runtime.
"""
from symtop_gen.models.spacecraft import FAME, FAME_SPIN_PERIOD, FAME_SUN_ANGLE, Spacecraft
from symtop_gen.result import SimulationResult
from symtop_gen.models.shield import body_direction, invariants, rhs, torque
from symtop_gen.design import cone_angle_for, nulling_angle, precession_rate
from symtop_gen.models.fixed_sun import simulate

__all__ = ["FAME", "FAME_SPIN_PERIOD", "FAME_SUN_ANGLE", "Spacecraft", "SimulationResult",
           "body_direction", "cone_angle_for", "invariants", "nulling_angle", "precession_rate", "rhs", "simulate",
           "torque"]

from symtop_gen.models.fixed_sun_ensemble import EnsembleSimulation, simulate_many  # issue 3
__all__ += ["EnsembleSimulation", "simulate_many"]
from symtop_gen.models.scaled import simulate_scaled  # issue 3
__all__ += ["simulate_scaled"]
from symtop_gen.propagators.taylor import simulate_taylor  # issue 3: Taylor recurrences from the derivation
__all__ += ["simulate_taylor"]
from symtop_gen.models.sunline import orbit_state, simulate_sunline  # issue 4.1
__all__ += ["orbit_state", "simulate_sunline"]
from symtop_gen.models.general_body import GeneralSpacecraft, simulate_general  # issue 4.4-4.5
__all__ += ["GeneralSpacecraft", "simulate_general"]
from symtop_gen.models.fields import simulate_fields  # issue 5
__all__ += ["simulate_fields"]
from symtop_gen.models.exact import ExactMotion, exact_motion  # exact solution (fully lit, p_hat fixed)
