"""What is simulated: a :class:`Model` is a spacecraft plus its pressure environment.

The spacecraft is a :class:`symtop_gen.Spacecraft` (the memo's symmetric top) or a
:class:`symtop_gen.GeneralSpacecraft` (any principal moments).  The environment is one of

* :class:`FixedSun` (p_hat, P): the memo's model, the pressure direction fixed in the
  reference frame;
* :class:`SunLine` (p_hat, P, orbit, ...): Euler angles measured from the rotating Sun-line
  frame of a circular or Keplerian orbit (the pressure scales as (1 AU/r)^2);
* :class:`PressureFields` (series, t0): time-varying pressure fields (sunlight with
  fluctuations, the solar wind, CMEs) summed in compiled code.

Each validates its values on construction (ValueError naming the parameter and its valid
range), so a model that exists is a model that can run.
"""
from dataclasses import dataclass, field
from typing import Optional, Sequence

import numpy as np

from symtop_gen.models.spacecraft import (Spacecraft, _finite, check_pressure,
                                          check_unit_vector)


def _check_spacecraft(sc):
    from symtop_gen.models.general_body import GeneralSpacecraft
    if not (isinstance(sc, (Spacecraft, GeneralSpacecraft)) or _is_shape(sc)):
        raise TypeError("spacecraft must be a symtop_gen.Spacecraft, GeneralSpacecraft or "
                        f"AxisymmetricSpacecraft, got {type(sc).__name__}")
    return sc


def _is_shape(sc):
    return getattr(sc, "is_axisymmetric_shape", False)


class Environment:
    """Base of the pressure environments (FixedSun, SunLine, PressureFields).

    A new environment is one subclass (in one module) that validates its values on construction
    and implements :meth:`system`: it compiles a spacecraft in it to a System
    (symtop_gen.models.system) from generated functions, and every propagator then runs it.
    :meth:`extras` says, without compiling, which propagator extras its Systems can bring."""
    #: the environment's name as the CLI's ``[model] environment`` key spells it
    kind = ""

    def system(self, spacecraft, y0, formulation, options):
        """The System of ``spacecraft`` in this environment from y0 (validated: ValueError
        naming y0 outside the model), in ``formulation`` with ``options`` (a
        symtop_gen.models.system.Options)."""
        raise NotImplementedError(f"{type(self).__name__}.system")

    def extras(self, spacecraft, formulation):
        """The names of the extras ("taylor", "exact", ...) a System of this environment can
        bring for this spacecraft and formulation."""
        return frozenset()


@dataclass(frozen=True, eq=False)
class FixedSun(Environment):
    """The memo's environment: pressure P (N/m^2, >= 0) flowing along the fixed unit vector
    p_hat (reference-frame components, away from the Sun).

    Raises ValueError naming p_hat (not a unit 3-vector) or P (outside [0, 1] N/m^2)."""
    p_hat: np.ndarray
    P: float
    kind = "fixed_sun"

    def __post_init__(self):
        object.__setattr__(self, "p_hat", check_unit_vector("p_hat", self.p_hat))
        object.__setattr__(self, "P", check_pressure(self.P))

    def __repr__(self):
        return f"FixedSun(p_hat={list(map(float, self.p_hat))}, P={self.P!r})"

    def system(self, spacecraft, y0, formulation, options):
        if _is_shape(spacecraft):
            from symtop_gen.models import shape_systems
            return shape_systems.fixed_sun_system(spacecraft, self, y0, formulation, options)
        if formulation == "euler" and isinstance(spacecraft, Spacecraft):
            from symtop_gen.models import fixed_sun
            return fixed_sun.system(spacecraft, self, y0, options)
        from symtop_gen.models import general_body
        return general_body.system(spacecraft, self, y0, formulation, options)

    def extras(self, spacecraft, formulation):
        if formulation == "euler" and isinstance(spacecraft, Spacecraft):
            return frozenset(("taylor", "exact", "mean_rates"))
        if formulation == "euler" and _is_shape(spacecraft):
            return frozenset(("taylor", "exact", "mean_rates"))
        return frozenset()


@dataclass(frozen=True, eq=False)
class SunLine(Environment):
    """Euler angles from the Sun-line frame (+Z toward the Sun, rotating with the orbit).

    p_hat, P     as FixedSun, at t = 0 and 1 AU (P scales as (1 AU/r)^2 on a Kepler orbit)
    orbit        "circular" or "kepler"
    eccentricity kepler only: [0, ECCENTRICITY_MAX], default the Earth's
    mean_anomaly0 kepler only: mean anomaly at t = 0, rad
    year         orbital period, s, > 0 (default the sidereal year)

    Raises ValueError naming the parameter (p_hat, P, orbit, eccentricity, mean_anomaly0, year)
    and its valid range."""
    p_hat: np.ndarray
    P: float
    orbit: str = "circular"
    eccentricity: Optional[float] = None
    mean_anomaly0: float = 0.0
    year: Optional[float] = None
    kind = "sunline"

    def __post_init__(self):
        from symtop_gen.models.sunline import orbit_vector
        object.__setattr__(self, "p_hat", check_unit_vector("p_hat", self.p_hat))
        object.__setattr__(self, "P", check_pressure(self.P))
        orbit_vector(self.orbit, self.eccentricity, self.mean_anomaly0, self.year)   # validates

    def __repr__(self):
        return (f"SunLine(p_hat={list(map(float, self.p_hat))}, P={self.P!r}, "
                f"orbit={self.orbit!r}, eccentricity={self.eccentricity!r}, "
                f"mean_anomaly0={self.mean_anomaly0!r}, year={self.year!r})")

    def system(self, spacecraft, y0, formulation, options):
        if _is_shape(spacecraft):
            from symtop_gen.models import shape_systems
            return shape_systems.sunline_system(spacecraft, self, y0, formulation, options)
        from symtop_gen.models import sunline
        return sunline.system(spacecraft, self, y0, formulation, options)

    def extras(self, spacecraft, formulation):
        if formulation == "euler" and isinstance(spacecraft, Spacecraft):
            return frozenset(("mean_rates", "taylor"))
        if formulation == "euler" and _is_shape(spacecraft):
            return frozenset(("taylor",))
        return frozenset()


@dataclass(frozen=True, eq=False)
class PressureFields(Environment):
    """Time-varying pressure fields: PressureSeries (``RadiationField().realize(...)``,
    ``SolarWindField().realize(...)``, symtop_gen.environment.pressure) summed in compiled
    code.  The run starts at t0 (s) and may not leave any series' grid (no extrapolation);
    cubic: Catmull-Rom interpolation of the series (else linear).

    Raises ValueError (an empty or invalid series list, a non-finite t0) or TypeError (cubic
    not a bool), naming the parameter."""
    series: Sequence = field(default_factory=list)
    t0: float = 0.0
    cubic: bool = True
    kind = "fields"

    def __post_init__(self):
        from symtop_gen.models.fields import _check_series
        object.__setattr__(self, "series", list(_check_series(self.series)))
        object.__setattr__(self, "t0", _finite("t0", self.t0))
        if not isinstance(self.cubic, (bool, np.bool_)):
            raise TypeError(f"cubic must be True or False, got {self.cubic!r}")

    def __repr__(self):
        names = [getattr(s, "name", "?") for s in self.series]
        return f"PressureFields(series={names}, t0={self.t0!r}, cubic={self.cubic!r})"

    def system(self, spacecraft, y0, formulation, options):
        if _is_shape(spacecraft):
            from symtop_gen.models import shape_fields
            return shape_fields.system(spacecraft, self, y0, formulation, options)
        from symtop_gen.models import fields_taylor
        return fields_taylor.system(spacecraft, self, y0, formulation, options)

    def extras(self, spacecraft, formulation):
        if formulation == "euler" and isinstance(spacecraft, Spacecraft):
            from symtop_gen.models.fields_taylor import FIELD_COUNTS
            if len(self.series) in FIELD_COUNTS:
                return frozenset(("taylor", "mean_rates"))
        return frozenset()


@dataclass(frozen=True, eq=False)
class Model:
    """A spacecraft in an environment: what a propagator integrates.

    >>> Model(FAME, FixedSun([0, 0, -1.0], 4.5e-6))           # doctest: +SKIP

    Raises TypeError when spacecraft is not a Spacecraft / GeneralSpacecraft or environment not
    an Environment.
    """
    spacecraft: object
    environment: Environment

    def __post_init__(self):
        _check_spacecraft(self.spacecraft)
        if not isinstance(self.environment, Environment):
            raise TypeError("environment must be a FixedSun, SunLine or PressureFields, got "
                            f"{type(self.environment).__name__}")

    @property
    def symmetric(self):
        """True for a symmetric top (a Spacecraft or a shape of bands), False for a
        GeneralSpacecraft."""
        return isinstance(self.spacecraft, Spacecraft) or _is_shape(self.spacecraft)

    @property
    def t0(self):
        """Start time of a run, s (PressureFields may start later than 0)."""
        return getattr(self.environment, "t0", 0.0)

    def system(self, y0, formulation="euler", options=None):
        """The System (symtop_gen.models.system) this model compiles to for a run from y0:
        what every propagator runs.  options: a symtop_gen.models.system.Options (default:
        partly_lit "continue", switch_angle 0.1 rad)."""
        from symtop_gen.models.system import Options
        return self.environment.system(self.spacecraft, y0, formulation,
                                       Options() if options is None else options)

    def extras(self, formulation="euler"):
        """The names of the propagator extras this model's Systems can bring."""
        return self.environment.extras(self.spacecraft, formulation)

    def describe(self):
        """One line: which body in which environment."""
        body = "symmetric top" if self.symmetric else "general body"
        return f"{body} in {self.environment!r}"


def as_model(sc, p_hat=None, P=None):
    """The Model of st.simulate's first arguments: (Model), (spacecraft, Environment) or the
    memo's (spacecraft, p_hat, P)."""
    if isinstance(sc, Model):
        if p_hat is not None or P is not None:
            raise TypeError("p_hat and P must not be given with a Model (it has its environment)")
        return sc
    if isinstance(p_hat, Environment):
        if P is not None:
            raise TypeError("P must not be given with an environment (it has its own)")
        return Model(sc, p_hat)
    if p_hat is None or P is None:
        raise TypeError("give a Model, (spacecraft, environment) or (spacecraft, p_hat, P)")
    return Model(sc, FixedSun(p_hat, P))


__all__ = ["Environment", "FixedSun", "SunLine", "PressureFields", "Model", "as_model"]
