"""The spacecraft description and the validation every entry point applies.

Validation follows Basilisk's SRP module: every path into the numerics (constructor, torque,
rhs, simulate, the CLI) checks its inputs and raises ValueError naming the parameter and its
valid range.  Nothing is extrapolated: a state outside a formula's validity is an error.
"""
import math
from dataclasses import dataclass, fields

import numpy as np


def _finite(name, v):
    if isinstance(v, (bool, np.bool_)):
        raise ValueError(f"{name} must be a real number, got {v!r}")
    try:
        v = float(v)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a real number, got {v!r}") from None
    if not math.isfinite(v):
        raise ValueError(f"{name} must be finite, got {v}")
    return v


def as_float_array(name, v):
    """v as a float64 array, or ValueError naming the parameter (not numbers, ragged, ...)."""
    if isinstance(v, (str, bytes)) or v is None or np.iscomplexobj(v):
        raise ValueError(f"{name} must be an array of real numbers, got {v!r}")
    try:
        a = np.asarray(v, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be an array of real numbers, got {v!r}") from None
    return a


def check_positive(name, v):
    v = _finite(name, v)
    if not v > 0:
        raise ValueError(f"{name} must be > 0 (valid range (0, inf)), got {v}")
    return v


def check_fraction(name, v):
    v = _finite(name, v)
    if not 0.0 <= v <= 1.0:
        raise ValueError(f"{name} must be in [0, 1], got {v}")
    return v


@dataclass(frozen=True)
class Spacecraft:
    """A symmetric top with a cone-frustum sun shield (memo section 3, Figure 2).  SI units.

    a            radius of the flat top and inner radius of the shield, m, > 0
    b            outer radius of the shield, m, > a
    h            height of the flat top above the centre of mass, m (any finite value)
    alpha        cone angle, rad, in (0, pi/2]; pi/2 is a flat annulus
    albedo_cone  specular reflectance A_C of the shield's lit side, [0, 1]
    albedo_top   specular reflectance A_T of the flat top, [0, 1]
    I_xy         transverse principal moment, kg m^2, > 0
    I_z          axial principal moment, kg m^2, in (0, 2 I_xy] (triangle inequality)
    diffuse_cone Lambertian fraction D_C of the shield (the memo's model: 0); A_C + D_C <= 1
    diffuse_top  Lambertian fraction D_T of the top; A_T + D_T <= 1

    Raises ValueError naming the field and its valid range (each bound above).
    """
    a: float
    b: float
    h: float
    alpha: float
    albedo_cone: float
    albedo_top: float
    I_xy: float
    I_z: float
    diffuse_cone: float = 0.0
    diffuse_top: float = 0.0

    def __post_init__(self):
        set_ = lambda k, v: object.__setattr__(self, k, v)  # noqa: E731 (frozen dataclass)
        set_("a", check_positive("a", self.a))
        set_("b", check_positive("b", self.b))
        if not self.b > self.a:
            raise ValueError(f"b must be > a (outer radius beyond the top's radius a={self.a}), got {self.b}")
        set_("h", _finite("h", self.h))
        al = _finite("alpha", self.alpha)
        if not 0.0 < al <= math.pi / 2:
            raise ValueError(f"alpha must be in (0, pi/2] rad, got {al}")
        set_("alpha", al)
        for k in ("albedo_cone", "albedo_top", "diffuse_cone", "diffuse_top"):
            set_(k, check_fraction(k, getattr(self, k)))
        if self.albedo_cone + self.diffuse_cone > 1.0:
            raise ValueError("albedo_cone + diffuse_cone must be <= 1, got "
                             f"{self.albedo_cone + self.diffuse_cone}")
        if self.albedo_top + self.diffuse_top > 1.0:
            raise ValueError("albedo_top + diffuse_top must be <= 1, got "
                             f"{self.albedo_top + self.diffuse_top}")
        set_("I_xy", check_positive("I_xy", self.I_xy))
        set_("I_z", check_positive("I_z", self.I_z))
        if self.I_z > 2 * self.I_xy:
            raise ValueError(f"I_z must be <= 2 I_xy = {2 * self.I_xy} (triangle inequality of a "
                             f"rigid body's moments), got {self.I_z}")

    @property
    def geom(self):
        """The generated code's GEOM layout (a, b, h, alpha, A_C, A_T, D_C, D_T)."""
        return np.array([self.a, self.b, self.h, self.alpha, self.albedo_cone, self.albedo_top,
                         self.diffuse_cone, self.diffuse_top], dtype=np.float64)

    @property
    def inertia(self):
        return np.array([self.I_xy, self.I_z], dtype=np.float64)

    @property
    def beta(self):
        """memo eq. (16): (I_xy - I_z)/I_xy."""
        return (self.I_xy - self.I_z) / self.I_xy

    def replace(self, **changes):
        d = {f.name: getattr(self, f.name) for f in fields(self)}
        d.update(changes)
        return Spacecraft(**d)

    def as_dict(self):
        return {f.name: getattr(self, f.name) for f in fields(self)}


# FAME-like default.  Published (FAME mission descriptions, 1999): spin period 20 minutes, Sun
# angle 35 degrees (spin axis to Sun line), precession about the Sun line in about 10 days.
# Assumed, chosen to reproduce those (the memo gives no dimensions): a 0.8 m flat top, a shield
# out to 1.6 m at a cone angle of 80 degrees, the top 0.5 m above the centre of mass, solar-cell
# top albedo 0.1, shield albedo 0.3 (specular, no diffuse part), and moments of inertia making
# the precession period 10.0 days at the 35 degree Sun angle under 1 AU radiation pressure
# (I_z/I_xy = 4/3, an oblate spinner: stable about its major axis).
FAME_SPIN_PERIOD = 20 * 60.0
FAME_SUN_ANGLE = math.radians(35.0)
FAME = Spacecraft(a=0.8, b=1.6, h=0.5, alpha=math.radians(80.0), albedo_cone=0.3,
                  albedo_top=0.1, I_xy=109.1, I_z=145.5)


def check_unit_vector(name, p, tol=1e-9):
    p = as_float_array(name, p)
    if p.shape != (3,):
        raise ValueError(f"{name} must be a 3-vector, got shape {p.shape}")
    if not np.all(np.isfinite(p)):
        raise ValueError(f"{name} must be finite, got {p}")
    n = float(np.linalg.norm(p))
    if abs(n - 1.0) > tol:
        raise ValueError(f"{name} must be a unit vector (|{name}| = 1 within {tol}), got |{name}| = {n}")
    return p


#: the largest pressure accepted, N/m^2 (2e5 times sunlight at 1 AU; 1 is the unit pressure)
P_MAX = 1.0
#: the largest |phi'|, |theta'|, |psi'| accepted, rad/s (160 turns a second)
RATE_MAX = 1e3
#: the longest run accepted, s (about 3000 years)
T_END_MAX = 1e11


def check_pressure(P):
    P = _finite("P", P)
    if not 0.0 <= P <= P_MAX:
        raise ValueError(f"P must be >= 0 N/m^2 and <= {P_MAX:g} (valid range [0, {P_MAX:g}]), "
                         f"got {P}")
    return P


THETA_MIN = 1e-6   # rad: the Euler form (memo eq. 18) divides by sin(theta)


def check_state(y, name="y"):
    y = as_float_array(name, y)
    if y.shape != (6,):
        raise ValueError(f"{name} must have shape (6,) = (phi, theta, psi, phi', theta', psi'), "
                         f"got {y.shape}")
    if not np.all(np.isfinite(y)):
        raise ValueError(f"{name} must be finite (no NaN/inf), got {y}")
    if np.any(np.abs(y[3:]) > RATE_MAX):
        raise ValueError(f"{name}: the rates (phi', theta', psi') must be within "
                         f"[-{RATE_MAX:g}, {RATE_MAX:g}] rad/s, got {y[3:]}")
    check_theta(y[1], f"{name}[1] (theta)" if name != "y" else "theta")
    return y


def check_theta(theta, name="theta"):
    theta = _finite(name, theta)
    if abs(math.sin(theta)) < THETA_MIN:
        raise ValueError(f"{name} must keep |sin(theta)| >= {THETA_MIN} (the Euler-angle equations, "
                         f"memo eq. 18, are singular at theta = 0 and pi), got {theta}")
    return theta


def check_t_end(t_end, t0=0.0):
    """A run's end time, s: finite and > t0."""
    t_end = _finite("t_end", t_end)
    if not t0 < t_end <= T_END_MAX:
        raise ValueError(f"t_end must be > {t0} s and <= {T_END_MAX:g} s (valid range "
                         f"({t0}, {T_END_MAX:g}]), got {t_end}")
    return t_end


def check_t_eval(t_eval, t_end, t0=0.0):
    """Output times: None, or a strictly increasing 1-D array within [t0, t_end]."""
    if t_eval is None:
        return None
    t_eval = as_float_array("t_eval", t_eval)
    if (t_eval.ndim != 1 or not np.all(np.isfinite(t_eval)) or np.any(np.diff(t_eval) <= 0)
            or (t_eval.size and (t_eval[0] < t0 or t_eval[-1] > t_end))):
        raise ValueError(f"t_eval must be a strictly increasing 1-D array within [{t0}, t_end = {t_end}]")
    return t_eval
