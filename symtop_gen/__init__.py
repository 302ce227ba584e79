"""symtop-gen: the spin dynamics of a conically shielded spinning spacecraft (Murison 1999).

Everything numerical comes from ``symtop_gen.generated`` (written by ``make derive`` from
``symtop_gen.derive``); this package is the thin runtime over it:

* :func:`simulate` -- the one way in: a model (spacecraft + environment), a propagator, a
  formulation; returns a :class:`SimulationResult`;
* models: :class:`Spacecraft` (the memo's symmetric top), :class:`GeneralSpacecraft`,
  :class:`AxisymmetricSpacecraft` (any shape of revolution made of :class:`Band`), and the
  environments :class:`FixedSun`, :class:`SunLine`, :class:`PressureFields`;
* propagators: :class:`DOP853`, :class:`Taylor`, :class:`SciPy`, :class:`Exact`;
* the memo's closed forms: :func:`torque`, :func:`rhs`, :func:`precession_rate` (eq. 57),
  :func:`nulling_angle` (eq. 61), :func:`cone_angle_for`.

Subpackages: ``models`` (runtime over generated code), ``propagators`` (physics-free numba
cores), ``environment`` (pressure fields and noise), ``analysis`` (instrument, fluctuations,
the ``make results`` report), ``verify`` (``make check``), ``codegen`` (the emitter),
``derive`` and ``generated``.
"""
from symtop_gen._version import __version__
from symtop_gen.models.spacecraft import FAME, FAME_SPIN_PERIOD, FAME_SUN_ANGLE, Spacecraft
from symtop_gen.models.model import FixedSun, Model, PressureFields, SunLine
from symtop_gen.models.shield import body_direction, invariants, rhs, torque
from symtop_gen.models.sunline import orbit_state
from symtop_gen.design import (cone_angle_for, eq57_error_table, exact_nutation,
                               exact_precession_rate, nulling_angle,
                               precession_period_sensitivities, precession_rate)
from symtop_gen.propagation import DOP853, Exact, Propagator, SciPy, Taylor
from symtop_gen.result import EnsembleSimulation, SimulationResult
from symtop_gen.simulation import (simulate, simulate_fields, simulate_general, simulate_many,
                                   simulate_scaled, simulate_sunline, simulate_taylor)

__all__ = ["FAME", "FAME_SPIN_PERIOD", "FAME_SUN_ANGLE", "Spacecraft", "GeneralSpacecraft",
           "Model", "FixedSun", "SunLine", "PressureFields",
           "DOP853", "Taylor", "SciPy", "Exact", "Propagator",
           "SimulationResult", "EnsembleSimulation",
           "simulate", "torque", "rhs", "body_direction", "invariants", "orbit_state",
           "precession_rate", "nulling_angle", "cone_angle_for",
           "exact_motion", "ExactMotion", "exact_precession_rate", "exact_nutation",
           "precession_period_sensitivities", "eq57_error_table",
           "Band", "Optics", "Shape", "AxisymmetricSpacecraft",
           # kept for existing scripts: each is an alias of simulate(...)
           "simulate_many", "simulate_scaled", "simulate_taylor", "simulate_sunline",
           "simulate_general", "simulate_fields"]

# loaded on first use, so that `import symtop_gen` stays light (a first result in under a second)
_LAZY = {"GeneralSpacecraft": "symtop_gen.models.general_body",
         "ExactMotion": "symtop_gen.models.exact", "exact_motion": "symtop_gen.models.exact",
         "Band": "symtop_gen.models.shape", "Optics": "symtop_gen.models.shape",
         "Shape": "symtop_gen.models.shape",
         "AxisymmetricSpacecraft": "symtop_gen.models.shape"}


def __getattr__(name):
    if name in _LAZY:
        import importlib
        value = getattr(importlib.import_module(_LAZY[name]), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'symtop_gen' has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(_LAZY))
