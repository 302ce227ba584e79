"""The one way in: :func:`simulate`.

A run is a **model** (a spacecraft in an environment: :class:`~symtop_gen.FixedSun`,
:class:`~symtop_gen.SunLine`, :class:`~symtop_gen.PressureFields`), a **propagator**
(:class:`~symtop_gen.DOP853`, :class:`~symtop_gen.Taylor`, :class:`~symtop_gen.SciPy`,
:class:`~symtop_gen.Exact`) and a **formulation** ("euler", "quaternion", "auto")::

    st.simulate(st.FAME, y0, t_end, p_hat, P)                        # the memo's model, DOP853
    st.simulate(st.FAME, y0, t_end, st.SunLine(p_hat, P, orbit="kepler"))   # Taylor (default)
    st.simulate(st.FAME, y0, t_end, p_hat, P, propagator=st.Taylor(tol=1e-15))
    st.simulate(st.FAME, y0s, t_end, p_hat, Ps)                      # an ensemble: y0s (N, 6)

Every run returns a :class:`~symtop_gen.SimulationResult`.  The older entry points
(``simulate_many``, ``simulate_scaled``, ``simulate_taylor``, ``simulate_sunline``,
``simulate_general``, ``simulate_fields``) are kept below as documented aliases of this call.
"""
import math

import numpy as np

from symtop_gen.models.model import Environment, FixedSun, Model, PressureFields, SunLine, as_model
from symtop_gen.models.spacecraft import Spacecraft, check_pressure, check_unit_vector
from symtop_gen.propagation import DOP853, FORMULATIONS, Propagator, SciPy, Taylor

METHODS = ("compiled", "scipy")

#: tolerance of the default Taylor propagator on the Sun line: Taylor()'s own, machine epsilon
#: (order 20).  Measured over a sidereal year for FAME against Taylor(tol=1e-18)
#: (docs/background/integrators.md, "The default propagator"): axis 1.3e-11 rad, spin phase
#: 8.7e-11 rad on the circular orbit, 1.2e-11 / 8.7e-11 rad on the Kepler orbit.
DEFAULT_TAYLOR_TOL = 2.0 ** -52
#: the default DOP853's tolerances (those of the memo-style call)
DEFAULT_RTOL, DEFAULT_ATOL = 1e-10, 1e-12
#: where the default rule and the accuracy of the defaults are documented
DEFAULTS_DOC = "docs/background/integrators.md, 'The default propagator'"


def default_propagator(models, formulation):
    """The propagator st.simulate runs when given neither ``propagator`` nor a memo-style
    option, and why: ``(propagator, reason)``.

    The rule: Taylor(tol=DEFAULT_TAYLOR_TOL) for a model in the Sun-line frame whose System
    brings Taylor kernels (a Spacecraft, formulation "euler"; for an ensemble: every member),
    where the DOP853 default would stop at the same partly-lit boundary; else DOP853(rtol=1e-10,
    atol=1e-12, partly_lit="continue"), the memo-style default: the fixed Sun (whose default
    runs on through the partly lit shield for any p_hat and state; Taylor there needs p_hat along Z or a
    nutation band clear of the reference Z axis), pressure fields, general bodies,
    shapes of bands and the quaternion formulations."""
    models = list(models) if isinstance(models, (list, tuple)) else [models]
    # the memo's Spacecraft only: a shape's Taylor form holds on one piece of k(u) and stops at
    # its breakpoints, which DOP853 runs through
    if models and all(isinstance(m.environment, SunLine) and isinstance(m.spacecraft, Spacecraft)
                      and "taylor" in m.extras(formulation) for m in models):
        return (Taylor(tol=DEFAULT_TAYLOR_TOL),
                "default: Taylor on the Sun line (its System brings Taylor kernels; see "
                f"{DEFAULTS_DOC})")
    if models and all(isinstance(m.environment, FixedSun) and isinstance(m.spacecraft, Spacecraft)
                      and "taylor" in m.extras(formulation) for m in models):
        why = ("the fixed Sun: DOP853 runs on through a partly lit shield for any p_hat, "
               "Taylor there needs p_hat along Z or a nutation band clear of the reference Z axis")
    else:
        why = "no Taylor form for this model and formulation"
    return (_legacy_propagator(None, None, None, None, None, None),
            f"default: DOP853 ({why}; see {DEFAULTS_DOC})")


def _spin_axis(y):
    """The body z axis in reference components (memo eq. (10), third row)."""
    f, t = float(y[0]), float(y[1])
    return np.array([math.sin(t) * math.sin(f), -math.sin(t) * math.cos(f), math.cos(t)])


def closed_form_error(model, y0, res):
    """(axis, spin phase) error of ``res`` at its t_final against the closed form (st.Exact),
    rad: the angle between the spin axes and |d psi|; None where the closed form is not the
    model that ran (not the fixed-Sun symmetric top in Euler angles, a partly lit start or a
    lit / partly-lit crossing) or does not cover the state."""
    from symtop_gen.models.system import Options
    if res.crossings or res.formulation != "euler" or not isinstance(model.environment, FixedSun):
        return None
    if "exact" not in model.extras("euler") or not np.all(np.isfinite(res.y_final)):
        return None
    try:
        system = model.system(y0, "euler", Options())
        if system.first.name != "fully_lit" or "exact" not in system.extras:
            return None
        y_ex = system.extras["exact"]().state(np.array([float(res.t_final)]))[:, 0]
    except (ValueError, ArithmeticError, RuntimeError):
        return None
    if not np.all(np.isfinite(y_ex)):
        return None
    axis = float(np.linalg.norm(np.cross(_spin_axis(res.y_final), _spin_axis(y_ex))))
    return axis, abs(float(res.y_final[2] - y_ex[2]))


def dop853_default_accuracy():
    """(long, short) statements of what a default DOP853 result holds: that DOP853 controls the
    local error only, with the figures measured for FAME (docs).  The result's global_error()
    measures its error against the closed form where that is the model that ran."""
    head = f"default DOP853(rtol={DEFAULT_RTOL:g}, atol={DEFAULT_ATOL:g})"
    long = (f"{head} controls each step's local error only and does not estimate the global "
            "error, which grows with the span (measured for FAME over 365 days: fixed Sun, "
            "phi 3.5e-6, theta 5.2e-7, psi 2.1e-5 rad; Sun line, axis 2.0e-6 rad, spin phase "
            f"1.6e-5 rad; {DEFAULTS_DOC}); res.global_error() measures it against the closed "
            "form on the fixed Sun while fully lit; pass propagator= for a stated accuracy")
    short = (f"{head}: local error control only, global error not estimated (FAME, 365 days: "
             "axis ~2e-6 rad, spin phase ~2e-5 rad; see .accuracy)")
    return long, short


def _legacy_propagator(rtol, atol, method, max_steps, partly_lit, switch_angle):
    """The propagator of the memo-style call simulate(..., rtol=, atol=, method=, ...)."""
    if method is None:
        method = "compiled"
    if method not in METHODS:
        raise ValueError(f"method must be 'compiled' or 'scipy', got {method!r} (or pass "
                         "propagator=DOP853(...), SciPy(...), Taylor(...), Exact())")
    cls = DOP853 if method == "compiled" else SciPy
    kw = dict(rtol=1e-10 if rtol is None else rtol, atol=1e-12 if atol is None else atol,
              max_steps=10 ** 8 if max_steps is None else max_steps,
              partly_lit="continue" if partly_lit is None else partly_lit)
    if switch_angle is not None:
        kw["switch_angle"] = switch_angle
    return cls(**kw)


def _spacecraft_per_member(sc, N):
    if isinstance(sc, (list, tuple)):
        if len(sc) != N:
            raise ValueError(f"sc must be one Spacecraft or a list of N = {N} (as y0s), got "
                             f"{len(sc)}")
        return list(sc)
    return [sc] * N


def _members(model, p_hat, P, N):
    """One Model per member from per-member arrays (sc list, p_hat (N, 3), P (N,)) or a list
    of Models / environments."""
    if isinstance(model, (list, tuple)) and model and isinstance(model[0], Model):
        if len(model) != N:
            raise ValueError(f"model must be one Model or a list of N = {N} (as y0s), got "
                             f"{len(model)}")
        return [as_model(m, p_hat, P) for m in model]
    scs = _spacecraft_per_member(model, N)
    for sc in scs:
        if not (isinstance(sc, Spacecraft) or type(sc).__name__ == "GeneralSpacecraft"
                or getattr(sc, "is_axisymmetric_shape", False)):
            raise ValueError("sc must be a symtop_gen.Spacecraft, GeneralSpacecraft or "
                             f"AxisymmetricSpacecraft (or a list of them), got {type(sc).__name__}")
    if isinstance(p_hat, Environment) or (isinstance(p_hat, (list, tuple)) and p_hat
                                          and isinstance(p_hat[0], Environment)):
        envs = list(p_hat) if isinstance(p_hat, (list, tuple)) else [p_hat] * N
        if len(envs) != N:
            raise ValueError(f"environment must be one or a list of N = {N}, got {len(envs)}")
        if P is not None:
            raise TypeError("P must not be given with an environment (it has its own)")
        return [Model(s, e) for s, e in zip(scs, envs)]
    if p_hat is None or P is None:
        raise TypeError("give a Model, (spacecraft, environment) or (spacecraft, p_hat, P)")
    ph = np.asarray(p_hat, dtype=np.float64)
    if ph.shape == (3,):
        phs = [check_unit_vector("p_hat", ph)] * N
    elif ph.shape == (N, 3):
        phs = [check_unit_vector(f"p_hat[{i}]", ph[i]) for i in range(N)]
    else:
        raise ValueError(f"p_hat must have shape (3,) or (N, 3) = ({N}, 3), got {ph.shape}")
    Pa = np.asarray(P, dtype=np.float64) if not isinstance(P, str) else None
    if Pa is not None and Pa.ndim == 0:
        Ps = [check_pressure(float(Pa))] * N
    elif Pa is not None and Pa.shape == (N,):
        Ps = []
        for i in range(N):
            try:
                Ps.append(check_pressure(Pa[i]))
            except ValueError as e:
                raise ValueError(f"P[{i}]: {e}") from None
    else:
        raise ValueError(f"P must be a scalar or have shape (N,) = ({N},), got "
                         f"{getattr(Pa, 'shape', P)!r}")
    return [Model(s, FixedSun(h, p)) for s, h, p in zip(scs, phs, Ps)]


def _check_sc_type(sc):
    if isinstance(sc, (Model, Spacecraft)) or type(sc).__name__ == "GeneralSpacecraft" or \
            getattr(sc, "is_axisymmetric_shape", False):
        return
    raise ValueError("sc must be a symtop_gen.Spacecraft, GeneralSpacecraft, "
                     f"AxisymmetricSpacecraft or Model, got {type(sc).__name__}")


def simulate(model, y0, t_end, p_hat=None, P=None, rtol=None, atol=None, t_eval=None,
             method=None, max_steps=None, partly_lit=None, formulation="euler", *,
             propagator=None, switch_angle=None, progress=False):
    """Run a model from y0 at t = 0 (PressureFields: its t0) to t_end (s).

    model       a :class:`Model`, or a Spacecraft / GeneralSpacecraft with the environment
                given next: ``p_hat, P`` (the memo's fixed Sun: unit direction of momentum flow
                in reference components, pressure in N/m^2 >= 0) or an Environment
                (``FixedSun``, ``SunLine``, ``PressureFields``) as the fourth argument
    y0          (6,) (phi, theta, psi, phi', theta', psi') in rad, rad/s; formulations
                "quaternion" / "auto" also take (7,) (q0..q3, Omega_x, Omega_y, Omega_z).
                (N, 6) or (N, 7): an ensemble of N members; then model may be a list of N,
                p_hat (N, 3) and P (N,)
    t_end       end time, s, > t0
    t_eval      strictly increasing output times in [t0, t_end], or None (start and end)
    propagator  DOP853(), Taylor(), SciPy() or Exact(); a propagator that cannot run the model
                says which can.  Default (neither propagator nor a memo-style option):
                Taylor() (tol machine epsilon) in the Sun-line frame (a Spacecraft, Euler
                angles), else DOP853(rtol=1e-10, atol=1e-12) (:func:`default_propagator`); the
                result says which ran and why (``choice``) and what accuracy it holds
                (``accuracy``; a default DOP853 run also at the end of its message;
                ``global_error()`` where the closed form is the model that ran)
    formulation "euler" (default), "quaternion" or "auto" (Euler angles, quaternions near the
                poles)
    progress    a progress bar over the members of an ensemble

    Memo-style options, kept for existing scripts (each sets the DOP853 / SciPy propagator; do
    not combine them with ``propagator``): rtol, atol, method ("compiled" = DOP853, "scipy" =
    SciPy), max_steps, partly_lit ("continue" / "stop"), switch_angle.

    Returns a :class:`SimulationResult` (an ensemble's has y (N, 6, k) and ``member(i)``).
    Raises ValueError / TypeError naming the parameter for any invalid input, and the run
    stops with a stop_reason where the model stops holding (never extrapolated)."""
    _check_sc_type(model if not isinstance(model, (list, tuple)) else
                   (model[0] if model else None))
    legacy = dict(rtol=rtol, atol=atol, method=method, max_steps=max_steps,
                  partly_lit=partly_lit)
    choice = None
    if propagator is None:
        if any(v is not None for v in legacy.values()) or switch_angle is not None:
            propagator = _legacy_propagator(rtol, atol, method, max_steps, partly_lit,
                                            switch_angle)
            choice = "memo-style options"
    else:
        if not isinstance(propagator, Propagator):
            raise TypeError("propagator must be DOP853(...), Taylor(...), SciPy(...) or "
                            f"Exact(), got {type(propagator).__name__}")
        given = [k for k, v in legacy.items() if v is not None]
        if switch_angle is not None:
            given.append("switch_angle")
        if given:
            raise ValueError(f"{given[0]}: set it on the propagator (e.g. DOP853({given[0]}=...)),"
                             " not beside it")
        choice = "given"
    if formulation not in FORMULATIONS:
        raise ValueError(f"formulation must be one of {FORMULATIONS}, got {formulation!r}")
    if not isinstance(progress, (bool, np.bool_)):
        raise TypeError(f"progress must be True or False, got {progress!r}")
    try:
        y = np.asarray(y0, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError(f"y0 must be an array of numbers, got {y0!r}") from None
    if y.ndim == 2:
        if y.shape[0] < 1 or y.shape[1] not in (6, 7):
            raise ValueError(f"y0s must have shape (N, 6) (or (N, 7) for quaternion states) "
                             f"with N >= 1, got {y.shape}")
        models = _members(model, p_hat, P, y.shape[0])
        if propagator is None:
            propagator, choice = default_propagator(models, formulation)
        res = propagator.propagate_many(models, y, t_end, t_eval, formulation, bool(progress))
        for m, r, yi in zip(models, res.members, y):
            _label(r, m, propagator, formulation, choice, yi)
        res.message = [r.message for r in res.members]
        if choice is not None and choice.startswith("default"):
            res.accuracy = [r.accuracy for r in res.members]
        return _label(res, models[0] if len({id(m) for m in models}) == 1 else models,
                      propagator, formulation, choice, None)
    if isinstance(model, (list, tuple)):
        raise ValueError("model: a list of models needs y0 of shape (N, 6), one row per member")
    if y.shape == (7,) and formulation == "euler":
        raise ValueError("y0: a quaternion state (shape (7,)) needs formulation 'quaternion' or "
                         "'auto'")
    m = as_model(model, p_hat, P)
    if propagator is None:
        propagator, choice = default_propagator(m, formulation)
    return _label(propagator.propagate(m, y0, t_end, t_eval, formulation), m, propagator,
                  formulation, choice, y)


def _label(res, model, propagator, formulation, choice, y0):
    """Record what ran and why (res.choice).  A default run says what accuracy it holds
    (res.accuracy); a default DOP853 run also at the end of its message.  y0: None for the
    ensemble's own result (its members carry the statements)."""
    res.model, res.propagator, res.formulation = model, propagator, formulation
    res.choice = choice
    if choice is None or not choice.startswith("default") or y0 is None:
        return res
    if isinstance(propagator, Taylor):
        res.accuracy = (f"default Taylor(tol={DEFAULT_TAYLOR_TOL:.3g}): local error per step at "
                        "machine precision (measured for FAME over a sidereal year on the Sun "
                        f"line: axis 1.3e-11 rad, spin phase 8.7e-11 rad; {DEFAULTS_DOC})")
    else:
        res.accuracy, short = dop853_default_accuracy()
        res.message = f"{res.message}; {short}"
    # for res.global_error(): the function travels with the result (the result layer imports
    # no model or simulation code); module-level, so the result still pickles
    res._global_error = (closed_form_error, model, np.array(y0, dtype=np.float64))
    return res


# ---------------------------------------------------------------- aliases kept for scripts
def simulate_many(sc, y0s, t_end, p_hat, P, t_eval=None, rtol=1e-10, atol=1e-12,
                  progress=False, max_steps=10 ** 8, chunk=None):
    """Alias of ``simulate(sc, y0s, t_end, p_hat, P, t_eval=t_eval, progress=progress,
    propagator=DOP853(rtol, atol, max_steps, partly_lit="stop", chunk=chunk))``: an ensemble
    of the memo's fully lit model, in parallel (y0s (N, 6)).

    Raises ValueError / TypeError as st.simulate, naming the argument (y0s[i], P[i], p_hat[i],
    member i for a member outside the model)."""
    if np.ndim(y0s) != 2:
        raise ValueError(f"y0s must have shape (N, 6) with N >= 1, got {np.shape(y0s)}")
    return simulate(sc, y0s, t_end, p_hat, P, t_eval=t_eval, progress=progress,
                    propagator=DOP853(rtol, atol, max_steps, partly_lit="stop", chunk=chunk))


def simulate_scaled(sc, y0, t_end, p_hat, P, rtol=1e-13, atol=1e-15, t_eval=None,
                    mean_rates=None, max_steps=10 ** 8):
    """Alias of ``simulate(sc, y0, t_end, p_hat, P, t_eval=t_eval, propagator=DOP853(rtol,
    atol, max_steps, partly_lit="stop", state="scaled", mean_rates=mean_rates))``.

    Raises ValueError / TypeError as st.simulate."""
    return simulate(sc, y0, t_end, p_hat, P, t_eval=t_eval, propagator=DOP853(
        rtol, atol, max_steps, partly_lit="stop", state="scaled", mean_rates=mean_rates))


def simulate_taylor(sc, y0, t_end, p_hat, P, tol=2.0 ** -52, t_eval=None, mean_rates=None,
                    max_steps=10 ** 8, time_unit=1.0, partly_lit="stop"):
    """Alias of ``simulate(sc, y0, t_end, p_hat, P, t_eval=t_eval, propagator=Taylor(tol,
    mean_rates, time_unit, max_steps, partly_lit))``: as simulate_scaled, the memo's fully lit
    model by default (stopping at the lit / partly-lit boundary).

    Raises ValueError / TypeError as st.simulate."""
    return simulate(sc, y0, t_end, p_hat, P, t_eval=t_eval,
                    propagator=Taylor(tol, mean_rates, time_unit, max_steps, partly_lit))


def simulate_sunline(sc, y0, t_end, p_hat, P, orbit="circular", eccentricity=None,
                     mean_anomaly0=0.0, year=None, rtol=1e-10, atol=1e-12, t_eval=None,
                     max_steps=10 ** 8):
    """Alias of ``simulate(sc, y0, t_end, SunLine(p_hat, P, orbit, eccentricity,
    mean_anomaly0, year), t_eval=t_eval, propagator=DOP853(rtol, atol, max_steps))``.

    Raises ValueError / TypeError as st.simulate."""
    return simulate(sc, y0, t_end, SunLine(p_hat, P, orbit, eccentricity, mean_anomaly0, year),
                    t_eval=t_eval, propagator=DOP853(rtol, atol, max_steps))


def simulate_general(sc, y0, t_end, p_hat, P, rtol=1e-10, atol=1e-12, t_eval=None,
                     formulation="euler", switch_angle=0.1, max_steps=10 ** 8):
    """Alias of ``simulate(sc, y0, t_end, p_hat, P, t_eval=t_eval, formulation=formulation,
    propagator=DOP853(rtol, atol, max_steps, partly_lit="stop", switch_angle=switch_angle))``
    (the fully lit model; a GeneralSpacecraft or quaternion states).

    Raises ValueError / TypeError as st.simulate."""
    _check_sc_type(sc)
    return simulate(sc, y0, t_end, p_hat, P, t_eval=t_eval, formulation=formulation,
                    propagator=DOP853(rtol, atol, max_steps, partly_lit="stop",
                                      switch_angle=switch_angle))


def simulate_fields(sc, y0, t_end, fields, t0=0.0, rtol=1e-10, atol=1e-12, t_eval=None,
                    cubic=True, max_steps=10 ** 8):
    """Alias of ``simulate(sc, y0, t_end, PressureFields(fields, t0, cubic), t_eval=t_eval,
    propagator=DOP853(rtol, atol, max_steps))``.

    Raises ValueError / TypeError as st.simulate ([t0, t_end] outside a series' grid too)."""
    return simulate(sc, y0, t_end, PressureFields(fields, t0, cubic), t_eval=t_eval,
                    propagator=DOP853(rtol, atol, max_steps))


__all__ = ["simulate", "default_propagator", "simulate_many", "simulate_scaled", "simulate_taylor",
           "simulate_sunline", "simulate_general", "simulate_fields", "Model", "FixedSun",
           "SunLine", "PressureFields"]
