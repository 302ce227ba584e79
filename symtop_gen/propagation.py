"""Propagators: how a model is carried forward in time.

Each propagator is a small class holding its options (validated on construction) that declares
which models it can handle (:meth:`Propagator.check`) and offers :meth:`Propagator.propagate`
(one run) and :meth:`Propagator.propagate_many` (an ensemble).  The numerics are in
``symtop_gen.propagators`` (physics-free cores on plain arrays); the models' generated
right-hand sides are picked in ``symtop_gen.models``.

=============  ========================================================  ======================
propagator     what it is                                                handles
=============  ========================================================  ======================
DOP853         compiled Dormand-Prince 8(5,3), rtol/atol; state="scaled"  every model;
               integrates with the mean rates taken out (long runs)       ensembles in parallel
SciPy          scipy.integrate.solve_ivp(method="DOP853") on the same     every model (slow:
               generated functions: the reference                         for checking)
Taylor         compiled adaptive Taylor method on the scaled state, tol   fixed Sun, symmetric
                                                                          top, fully lit, euler
Exact          the closed-form solution of the memo's model (elliptic     fixed Sun, symmetric
               functions; no error growth)                                top, euler
=============  ========================================================  ======================

A propagator asked to run a model it cannot handle raises ValueError saying which can.
"""
import math

import numpy as np

from symtop_gen.models.model import FixedSun, Model, PressureFields, SunLine
from symtop_gen.models.spacecraft import _finite
from symtop_gen.result import SimulationResult

FORMULATIONS = ("euler", "quaternion", "auto")
#: smallest absolute tolerance: below it the error weights 1/atol overflow for zero components
ATOL_MIN = 1e-30


def _check_int(name, v, lo=1):
    if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < lo:
        raise ValueError(f"{name} must be an integer >= {lo}, got {v!r}")
    return int(v)


def _check_tol(name, v, lo, hi):
    if isinstance(v, bool):
        raise ValueError(f"{name} must be a real number, got {v!r}")
    v = _finite(name, v)
    if not lo <= v < hi:
        raise ValueError(f"{name} must be in [{lo:g}, {hi:g}), got {v!r}")
    return v


def _check_atol(atol):
    try:
        a = np.asarray(atol, dtype=np.float64) if not isinstance(atol, str) else None
    except (TypeError, ValueError):
        a = None
    if a is None or a.ndim > 1 or not np.all(np.isfinite(a)) or not np.all(a >= ATOL_MIN):
        raise ValueError(f"atol must be a finite float >= {ATOL_MIN:g} (or one per state "
                         f"component), got {atol!r}")
    return float(a) if a.ndim == 0 else a


class Propagator:
    """Base class: a propagator's options and the models it handles."""
    name = ""

    def check(self, model, formulation):
        """Raise ValueError (naming a propagator that works) unless this one can run ``model``
        with ``formulation``."""
        raise NotImplementedError

    def propagate(self, model, y0, t_end, t_eval=None, formulation="euler"):
        """One run of ``model`` from y0 at model.t0 to t_end (s): a SimulationResult."""
        raise NotImplementedError

    def propagate_many(self, models, y0s, t_end, t_eval=None, formulation="euler",
                       progress=False):
        """An ensemble: member i runs models[i] from y0s[i].  This default runs the members one
        after another; DOP853 runs the memo's model in parallel."""
        runs = [self.propagate(m, y, t_end, t_eval, formulation)
                for m, y in zip(models, _iter_progress(y0s, progress))]
        return stack_members(runs, t_eval)

    def __repr__(self):
        opts = ", ".join(f"{k}={v!r}" for k, v in self._options().items())
        return f"{type(self).__name__}({opts})"

    def _options(self):
        return {}


def _iter_progress(y0s, progress):
    if not progress:
        return y0s
    from tqdm.auto import tqdm
    return tqdm(y0s, desc="members", unit="member")


def _refuse(prop, model, formulation, why, use):
    raise ValueError(f"propagator: {type(prop).__name__} cannot run the {model.describe()} "
                     f"with formulation {formulation!r} ({why}); use {use}")


class _RungeKutta(Propagator):
    """DOP853 on a given core (the compiled one or SciPy's)."""
    STATES = ("plain", "scaled")

    def __init__(self, rtol=1e-10, atol=1e-12, max_steps=10 ** 8, partly_lit="continue",
                 state="plain", mean_rates=None, switch_angle=0.1):
        self.rtol = _check_tol("rtol", rtol, 1e-16, 1.0)
        self.atol = _check_atol(atol)
        self.max_steps = _check_int("max_steps", max_steps)
        if partly_lit not in ("continue", "stop"):
            raise ValueError(f"partly_lit must be 'continue' or 'stop', got {partly_lit!r}")
        if state not in self.STATES:
            raise ValueError(f"state must be one of {self.STATES}, got {state!r}")
        self.partly_lit = partly_lit
        self.state = state
        self.mean_rates = mean_rates
        self.switch_angle = _finite("switch_angle", switch_angle)
        if not 1e-3 <= self.switch_angle <= math.pi / 4:
            raise ValueError(f"switch_angle must be in [1e-3, pi/4] rad, got {switch_angle!r}")
        if state == "plain" and mean_rates is not None:
            raise ValueError("mean_rates applies to state='scaled' only")

    def _options(self):
        d = dict(rtol=self.rtol, atol=self.atol)
        if self.state != "plain":
            d["state"] = self.state
        if self.partly_lit != "continue":
            d["partly_lit"] = self.partly_lit
        return d

    def _integrate(self):
        raise NotImplementedError

    def check(self, model, formulation):
        env = model.environment
        if formulation not in FORMULATIONS:
            raise ValueError(f"formulation must be one of {FORMULATIONS}, got {formulation!r}")
        quat = formulation != "euler" or not model.symmetric
        if self.state == "scaled" and (quat or not isinstance(env, FixedSun)):
            _refuse(self, model, formulation, "the scaled state is the fixed-Sun symmetric "
                    "top's in Euler angles", f"{type(self).__name__}(state='plain')")
        if quat and not isinstance(env, FixedSun):
            _refuse(self, model, formulation, "the general body and the quaternion forms are "
                    "built for a fixed Sun", "formulation='euler' with a symmetric Spacecraft")

    def propagate(self, model, y0, t_end, t_eval=None, formulation="euler"):
        self.check(model, formulation)
        sc, env = model.spacecraft, model.environment
        integ, method = self._integrate(), self.method
        o = dict(rtol=self.rtol, atol=self.atol, t_eval=t_eval, max_steps=self.max_steps)
        if isinstance(env, FixedSun):
            if formulation != "euler" or not model.symmetric:
                from symtop_gen.models.general_body import simulate_general
                return simulate_general(sc, y0, t_end, env.p_hat, env.P, formulation=formulation,
                                        switch_angle=self.switch_angle, integrate=integ,
                                        method=method, **o)
            if self.state == "scaled":
                from symtop_gen.models.scaled import simulate_scaled
                return simulate_scaled(sc, y0, t_end, env.p_hat, env.P,
                                       mean_rates=self.mean_rates, integrate=integ,
                                       method=method, **o)
            from symtop_gen.models.fixed_sun import run
            return run(sc, y0, t_end, env.p_hat, env.P, integ, self.rtol, self.atol, t_eval,
                       self.max_steps, self.partly_lit, method)
        if isinstance(env, SunLine):
            from symtop_gen.models.sunline import simulate_sunline
            return simulate_sunline(sc, y0, t_end, env.p_hat, env.P, orbit=env.orbit,
                                    eccentricity=env.eccentricity,
                                    mean_anomaly0=env.mean_anomaly0, year=env.year,
                                    integrate=integ, method=method, **o)
        if isinstance(env, PressureFields):
            from symtop_gen.models.fields import simulate_fields
            return simulate_fields(sc, y0, t_end, env.series, t0=env.t0, cubic=env.cubic,
                                   integrate=integ, method=method, **o)
        raise TypeError(f"model: unknown environment {type(env).__name__}")  # pragma: no cover


class DOP853(_RungeKutta):
    """The compiled Dormand-Prince 8(5,3) integrator (symtop_gen.propagators.dop853).

    rtol       relative tolerance, [1e-16, 1)
    atol       absolute tolerance, > 0 (scalar or one per state component)
    max_steps  accepted steps at most, integer >= 1
    partly_lit "continue" (default): through the lit / partly-lit boundary with the torque that
               holds on each side; "stop": the memo's fully lit model, stopping at the boundary
    state      "plain" (default) or "scaled": the state with the mean rates of phi and psi
               taken out (derive/scaled_state.py), for long accurate runs (fully lit, fixed
               Sun, symmetric top; stops at the boundary); mean_rates = (W_phi, W_psi) rad/s,
               default memo eq. (57) and the axial integral
    switch_angle  formulation "auto": distance from the poles (rad, [1e-3, pi/4]) at which
               the Euler angles hand over to quaternions

    Ensembles of the fixed-Sun symmetric top run in parallel on all cores (numba prange), each
    member bit for bit its single run.

    Raises ValueError naming the option (rtol, atol, max_steps, partly_lit, state, mean_rates,
    switch_angle, chunk) and its valid range; propagate raises ValueError for a model it cannot
    run, naming the propagators that can."""
    method = "compiled"

    def __init__(self, rtol=1e-10, atol=1e-12, max_steps=10 ** 8, partly_lit="continue",
                 state="plain", mean_rates=None, switch_angle=0.1, chunk=None):
        super().__init__(rtol, atol, max_steps, partly_lit, state, mean_rates, switch_angle)
        self.chunk = None if chunk is None else _check_int("chunk", chunk)

    def _integrate(self):
        from symtop_gen.propagators.dop853 import integrate
        return integrate

    def propagate_many(self, models, y0s, t_end, t_eval=None, formulation="euler",
                       progress=False):
        parallel = (self.state == "plain" and formulation == "euler"
                    and all(m.symmetric and isinstance(m.environment, FixedSun) for m in models))
        if not parallel:
            return super().propagate_many(models, y0s, t_end, t_eval, formulation, progress)
        for m in models:
            self.check(m, formulation)
        from symtop_gen.models.fixed_sun_ensemble import run_many
        ens = run_many([m.spacecraft for m in models], y0s, t_end,
                       [m.environment.p_hat for m in models], [m.environment.P for m in models],
                       t_eval, self.rtol, self.atol, progress, self.max_steps, self.chunk)
        if self.partly_lit == "continue":
            # members stopped by the boundary go on through it, each as its single run
            redo = [i for i, r in enumerate(ens.stop_reason) if r == "shield_partly_lit"]
            if redo:
                runs = list(ens.members)
                for i in redo:
                    runs[i] = self.propagate(models[i], y0s[i], t_end, t_eval, formulation)
                return stack_members(runs, t_eval)
        return ens


class SciPy(_RungeKutta):
    """scipy.integrate.solve_ivp(method="DOP853") on the same generated functions: the
    reference the compiled integrators are checked against (slow).  Options as DOP853.

    Raises ValueError naming the option and its valid range, as DOP853."""
    method = "scipy"

    def _integrate(self):
        from symtop_gen.propagators.scipy_reference import integrate
        return integrate


def _fixed_sun_symmetric_only(prop, model, formulation, use):
    if formulation not in FORMULATIONS:
        raise ValueError(f"formulation must be one of {FORMULATIONS}, got {formulation!r}")
    if not (isinstance(model.environment, FixedSun) and model.symmetric
            and formulation == "euler"):
        _refuse(prop, model, formulation, "it is built for the memo's model: the symmetric top "
                "under a fixed Sun, in Euler angles", use)


class Taylor(Propagator):
    """The compiled adaptive Taylor method on the scaled state (recurrences generated from the
    derivation, symtop_gen.propagators.taylor): astrometry-grade accuracy for long runs.

    tol        local tolerance, in TOL_RANGE (sets the order ceil(-ln(tol)/2 + 1))
    mean_rates (W_phi, W_psi), rad/s, as DOP853(state="scaled")
    time_unit  s, > 0: the time unit of the step-size norm
    max_steps  integer >= 1

    Handles the fixed-Sun symmetric top in Euler angles with the shield fully lit (the run
    stops where it is not).

    Raises ValueError naming the option (tol, time_unit, max_steps) and its valid range;
    propagate raises ValueError for a model other than the fixed-Sun symmetric top."""
    method = "taylor-scaled"

    def __init__(self, tol=2.0 ** -52, mean_rates=None, time_unit=1.0, max_steps=10 ** 8):
        from symtop_gen.propagators.taylor import _check_tol as check
        self.tol = check(tol)
        self.mean_rates = mean_rates
        self.time_unit = _finite("time_unit", time_unit)
        if not self.time_unit > 0:
            raise ValueError(f"time_unit must be > 0 s (valid range (0, inf)), got {time_unit!r}")
        self.max_steps = _check_int("max_steps", max_steps)

    def _options(self):
        return dict(tol=self.tol)

    def check(self, model, formulation):
        _fixed_sun_symmetric_only(self, model, formulation, "DOP853() or SciPy()")

    def propagate(self, model, y0, t_end, t_eval=None, formulation="euler"):
        self.check(model, formulation)
        from symtop_gen.models.scaled import run_taylor
        env = model.environment
        return run_taylor(model.spacecraft, y0, t_end, env.p_hat, env.P, tol=self.tol,
                          t_eval=t_eval, mean_rates=self.mean_rates,
                          max_steps=self.max_steps, time_unit=self.time_unit)


class Exact(Propagator):
    """The exact solution of the memo's model (symtop_gen.models.exact): with p_hat fixed the
    shielded top is a generalised Lagrange top, solved in elliptic functions; the state at any
    time with no error growth.  Handles the fixed-Sun symmetric top in Euler angles.

    propagate raises ValueError for a model other than the fixed-Sun symmetric top in Euler
    angles, or a state the closed form does not cover (see st.exact_motion)."""
    method = "exact"

    def check(self, model, formulation):
        _fixed_sun_symmetric_only(self, model, formulation, "DOP853(), Taylor() or SciPy()")

    def propagate(self, model, y0, t_end, t_eval=None, formulation="euler"):
        self.check(model, formulation)
        from symtop_gen.models.exact import exact_motion
        from symtop_gen.models.shield import _drift
        from symtop_gen.models.spacecraft import check_t_end, check_t_eval
        env = model.environment
        t_end = check_t_end(t_end)
        t_eval = check_t_eval(t_eval, t_end)
        motion = exact_motion(model.spacecraft, y0, env.p_hat, env.P)
        t = np.array([0.0, t_end]) if t_eval is None else t_eval
        y = motion.state(t) if t.size else np.empty((6, 0))
        y_final = motion.state(np.array([t_end]))[:, 0]
        res = SimulationResult(t, y, t_end, y_final, 0, f"reached t_end={t_end!r} (closed form)",
                               None, 0, 0, self.method)
        res.drift = _drift(model.spacecraft, np.asarray(y0, float), y_final, env.P, env.p_hat)
        res.motion = motion
        return res


def stack_members(runs, t_eval):
    """One ensemble SimulationResult from the members' own results: y (N, 6, k) on the common
    t_eval grid (NaN after a member stopped), the rest member by member."""
    N = len(runs)
    t = np.empty(0) if t_eval is None else np.asarray(t_eval, dtype=np.float64)
    y = np.full((N, 6, t.size), np.nan)
    n_filled = np.zeros(N, dtype=np.int64)
    for i, r in enumerate(runs):
        if t.size:
            k = r.t.size
            y[i, :, :k] = r.y[:6]
            n_filled[i] = k
    keys = sorted({k for r in runs for k in r.drift})
    drift = {k: np.array([r.drift.get(k, math.nan) for r in runs]) for k in keys}
    return SimulationResult(
        t, y, np.array([r.t_final for r in runs]), np.stack([r.y_final for r in runs]),
        np.array([r.status for r in runs]), [r.message for r in runs],
        [r.stop_reason for r in runs], np.array([r.n_steps for r in runs]),
        np.array([r.n_rhs for r in runs]), runs[0].method if runs else "", drift,
        crossings=[r.crossings for r in runs], n_filled=n_filled, members=list(runs))


__all__ = ["Propagator", "DOP853", "SciPy", "Taylor", "Exact", "FORMULATIONS", "Model"]
