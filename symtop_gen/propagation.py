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
Taylor         compiled adaptive Taylor method on the scaled state, tol   fixed Sun or Sun line
                                                                          (circular, Kepler):
                                                                          symmetric top, euler;
                                                                          fully lit, and partly
                                                                          lit for a fixed Sun
                                                                          along Z
Exact          the closed-form solution of the memo's model (elliptic     fixed Sun, symmetric
               functions; no error growth)                                top, euler
=============  ========================================================  ======================

A propagator asked to run a model it cannot handle raises ValueError saying which can.
"""
import math

import numpy as np

from symtop_gen.models.model import Model
from symtop_gen.models.spacecraft import _finite, check_t_end, check_t_eval
from symtop_gen.models.system import (PARTLY_LIT_MODES, RESTART, SWITCH, Options, ReportedState,
                                      euler_report)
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
    """DOP853 on a given core (the compiled one or SciPy's): runs any System, on its plain or
    its detrended state."""
    STATES = ("plain", "scaled")

    def __init__(self, rtol=1e-10, atol=1e-12, max_steps=10 ** 8, partly_lit="continue",
                 state="plain", mean_rates=None, switch_angle=0.1):
        self.rtol = _check_tol("rtol", rtol, 1e-16, 1.0)
        self.atol = _check_atol(atol)
        self.max_steps = _check_int("max_steps", max_steps)
        if partly_lit not in PARTLY_LIT_MODES:
            raise ValueError(f"partly_lit must be 'continue' or 'stop', got {partly_lit!r}")
        if state not in self.STATES:
            raise ValueError(f"state must be one of {self.STATES}, got {state!r}")
        self.partly_lit = partly_lit
        self.state = state
        self.mean_rates = None if mean_rates is None else _check_mean_rates(mean_rates)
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

    def model_options(self):
        """The options this propagator compiles models with."""
        return Options(self.partly_lit, self.switch_angle)

    def _integrate(self):
        raise NotImplementedError

    def check(self, model, formulation):
        if formulation not in FORMULATIONS:
            raise ValueError(f"formulation must be one of {FORMULATIONS}, got {formulation!r}")
        if self.state == "scaled" and formulation != "euler":
            _refuse(self, model, formulation, "the scaled state detrends the secular Euler "
                    "angles; a quaternion state has none", f"{type(self).__name__}(state="
                    "'plain') or formulation='euler'")

    def propagate(self, model, y0, t_end, t_eval=None, formulation="euler"):
        self.check(model, formulation)
        system = model.system(y0, formulation, self.model_options())
        return self.run(system, t_end, t_eval)

    def run(self, system, t_end, t_eval=None, first=None):
        """Run a System (symtop_gen.models.system) from its start to t_end (s): every segment
        integrated with this propagator's core, restarting or switching where the System says
        so.  ``first``: the first segment's integration result, if already computed (the
        parallel ensemble's)."""
        return run_segments(system, t_end, t_eval, self._integrate(), self.method, self.rtol,
                            self.atol, self.max_steps,
                            detrend=self.state == "scaled", mean_rates=self.mean_rates,
                            first=first)


def _check_mean_rates(mean_rates):
    w = tuple(np.asarray(mean_rates, dtype=np.float64).ravel())
    if len(w) != 2:
        raise ValueError(f"mean_rates must be (W_phi, W_psi) in rad/s, got {mean_rates!r}")
    return (_finite("mean_rates[0] (W_phi)", w[0]), _finite("mean_rates[1] (W_psi)", w[1]))


def _check_times(system, t_end, t_eval):
    t0 = system.t0
    t_end = check_t_end(t_end, t0)
    lo, hi = system.time.span
    if t0 < lo or t_end > hi:
        raise ValueError(f"[t0, t_end] = [{t0}, {t_end}] s must lie within "
                         f"{system.time.span_name}, valid range [{lo}, {hi}] s")
    return t_end, check_t_eval(t_eval, t_end, t0)


def _mean_rates(system, mean_rates, own=None):
    """The mean rates given, else the System's extra ``own`` (a form's state whose rates differ
    from the System's, e.g. a pole frame's), else its extra ``mean_rates``, else the initial
    rates of the secular angles."""
    if mean_rates is not None:
        return np.array(mean_rates, dtype=np.float64)
    if own is not None and own in system.extras:
        return np.array(system.extras[own](), dtype=np.float64)
    if "mean_rates" in system.extras:
        return np.array(system.extras["mean_rates"](), dtype=np.float64)
    y0 = system.y0
    return np.array([y0[i] for _, i in system.first.layout.secular], dtype=np.float64)


class _Detrended:
    """A form on its detrended state: its own emitted one (Form.detrended) or the generic one
    of symtop_gen.propagators.detrend (the secular angles of the layout)."""

    def __init__(self, form, w):
        if form.detrended is not None:
            d = form.detrended(w)
        else:
            from symtop_gen.propagators.detrend import detrended
            if not form.layout.secular:
                raise ValueError(f"state='scaled': the form {form.name!r} has no angles with a "
                                 "secular rate to detrend")
            d = detrended(form.rhs, form.events, form.params, form.layout.secular, w)
        self.d = d

    def __getattr__(self, k):
        return getattr(self.d, k)


def _segment_times(t_eval, t0, first):
    if t_eval is None:
        return None
    return t_eval[t_eval >= t0] if first else t_eval[t_eval > t0]


def run_segments(system, t_end, t_eval, integrate, method, rtol, atol, max_steps,
                 detrend=False, mean_rates=None, first=None):
    """The one driver of the Runge-Kutta propagators: integrate ``system`` from its start to
    t_end with ``integrate`` (the compiled DOP853's or SciPy's call), one segment per form
    visited.  A terminal event that the form maps to a Transition restarts (or switches) on the
    form it names, from the event's state; any other event, or t_end, ends the run.  With
    ``detrend`` every form runs on its detrended state (mean rates: ``mean_rates``, else the
    System's extra ``mean_rates``, else the initial rates) and is reported in the plain state.
    Returns the SimulationResult."""
    t_end, t_eval = _check_times(system, t_end, t_eval)
    form = system.first
    y, t0 = np.asarray(system.y0, dtype=np.float64), float(system.t0)
    w = _mean_rates(system, mean_rates) if detrend else None
    dforms = {}
    ts, ys, yqs, segs, crossings = [], [], [], [], []
    carry = dict(system.initial_carry)
    n_steps = n_rhs = stalled = 0
    is_first = True
    start = system.start_report
    start = ReportedState(t0, *(start if start is not None else (y, None)))
    while True:
        te = _segment_times(t_eval, t0, is_first)
        if detrend:
            d = dforms.get(form.name) or dforms.setdefault(form.name, _Detrended(form, w))
            rhs, events, params, state0 = d.rhs, d.events, d.params, d.from_plain(t0, y)
        else:
            rhs, events, params, state0 = form.rhs, form.events, form.params, y
        if first is not None and is_first:
            r = first
        else:
            r = integrate(rhs, state0, (t0, t_end), params, rtol=rtol, atol=atol, t_eval=te,
                          events=events, n_events=form.n_events, event_names=form.event_names,
                          max_steps=max(max_steps - n_steps, 1), keep_steps=form.needs_steps)
        rt, ry, ry_final = r.t, r.y, r.y_final
        if detrend:
            ry = d.to_plain(rt, ry)
            ry_final = d.to_plain(r.t_final, ry_final)
            if t_eval is None and is_first:
                ry[:, 0] = y
        steps = (r.t_steps, r.y_steps) if form.needs_steps else None
        carry = dict(carry, t_final=float(r.t_final))
        seg = (form.report or euler_report)(rt, ry, ry_final, steps, carry)
        carry = seg.carry
        k0 = 0 if (is_first or t_eval is not None) else 1     # drop the repeated restart point
        ts.append(np.asarray(seg.t)[k0:])
        ys.append(np.asarray(seg.y)[:, k0:])
        if seg.y_quat is not None:
            yqs.append(np.asarray(seg.y_quat)[:, k0:])
        segs.append((t0, r.t_final, form.kind))
        n_steps += r.n_steps
        n_rhs += r.n_rhs
        is_first = False
        name = r.event_name if r.status == 1 else None
        tr = form.on_event.get(name) if name is not None else None
        if tr is not None and r.t_final < t_end:
            stalled = stalled + 1 if r.t_final <= t0 else 0
            if tr.crossing is not None:
                crossings.append((float(r.t_final), tr.crossing))
            t0 = float(r.t_final)
            # RESTART: the same state on the other form; SWITCH: converted to its layout
            y = np.array(tr.convert(t0, ry_final, seg) if tr.kind == SWITCH else ry_final,
                         dtype=np.float64)
            form = system.forms[tr.to]
            if stalled < tr.stall_limit:
                continue
            status, reason = 1, tr.stall_reason
            msg = (f"stopped at t={t0}: {stalled} boundary crossings without progress in t "
                   "(the state grazes the boundary of the form)")
            break
        status, reason, msg = int(r.status), name, r.message
        if reason is None and status < 0 and system.time.kind == "tabulated" and \
                r.t_final >= system.time.span[1] * (1 - 1e-12) - 1e-9:
            reason = "left_series_grid"
        if crossings:
            msg += "; " + system.crossing_message.format(n=len(crossings))
        break
    res = SimulationResult(
        np.concatenate(ts), np.concatenate(ys, axis=1), float(r.t_final),
        np.array(seg.y_final), status, msg, reason, n_steps, n_rhs,
        method + ("-scaled" if detrend else "") + system.label, crossings=crossings)
    if yqs:
        res.y_quat = np.concatenate(yqs, axis=1)
        res.y_final_quat = seg.y_final_quat
    if system.record_segments:
        res.segments = segs
    end = ReportedState(res.t_final, res.y_final, seg.y_final_quat)
    res.drift = system.drift(start, end, carry) if system.drift is not None else {}
    if detrend:
        res.mean_rates = (float(w[0]), float(w[1]))
    for k, v in system.result_attrs.items():
        setattr(res, k, v)
    return res


class DOP853(_RungeKutta):
    """The compiled Dormand-Prince 8(5,3) integrator (symtop_gen.propagators.dop853).

    rtol       relative tolerance, [1e-16, 1)
    atol       absolute tolerance, > 0 (scalar or one per state component)
    max_steps  accepted steps at most, integer >= 1
    partly_lit "continue" (default): through the lit / partly-lit boundary with the torque that
               holds on each side; "stop": the memo's fully lit model, stopping at the boundary
    state      "plain" (default) or "scaled": the state with the mean rates of the secular
               angles (phi and psi) taken out, for long accurate runs, in any model with Euler
               angles (the fixed-Sun top's emitted form derive/scaled_state.py, else the generic
               one of symtop_gen.propagators.detrend); mean_rates = (W_phi, W_psi) rad/s,
               default the model's (fixed Sun: memo eq. (57) and the axial integral; y0's phi'
               where eq. (57) does not hold: a diffuse shield, a partly lit start)
    switch_angle  formulation "auto": distance from the poles (rad, [1e-3, pi/4]) at which
               the Euler angles hand over to quaternions

    Ensembles run in parallel on all cores (numba prange) for every model, each member bit for
    bit its single run.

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
        """An ensemble in parallel: the members' Systems are grouped by their first form's
        compiled core (rhs, events, state and parameter sizes, start time); each group's first
        segments run in one parallel call, and every member then goes on as its single run would
        (restarts, switches), so that each member is bit for bit its single run.  Forms that
        need every step (quaternion branch tracking) or a detrended state run one by one."""
        from symtop_gen.propagators.ensemble import integrate_many
        for m in models:
            self.check(m, formulation)
        systems = []
        for i, (m, y) in enumerate(zip(models, y0s)):
            try:
                systems.append(m.system(y, formulation, self.model_options()))
            except ValueError as e:
                raise ValueError(f"y0s[{i}] (member {i}): {e}") from None
        groups = {}
        if self.state == "plain":
            for i, s in enumerate(systems):
                f = s.first
                if f.needs_steps:
                    continue
                key = (f.rhs, f.events, f.n_events, f.event_names, len(s.y0), f.params.size,
                       s.t0)
                groups.setdefault(key, []).append(i)
        firsts = {}
        for key, idx in groups.items():
            if len(idx) < 2:
                continue
            s0 = systems[idx[0]]
            t_end_c, t_eval_c = _check_times(s0, t_end, t_eval)
            f = s0.first
            ens = integrate_many(f.rhs, np.stack([systems[i].y0 for i in idx]),
                                 np.stack([systems[i].first.params for i in idx]), t_end_c,
                                 t_eval_c, self.rtol, self.atol, events=f.events,
                                 n_events=f.n_events, progress=progress, chunk=self.chunk,
                                 t0=s0.t0, max_steps=self.max_steps, event_names=f.event_names)
            for j, i in enumerate(idx):
                r = ens.member(j)
                if t_eval_c is None:
                    r.t = np.array([s0.t0, r.t_final])
                    r.y = np.stack([systems[i].y0, r.y_final], axis=1)
                firsts[i] = r
        runs = [self.run(s, t_end, t_eval, first=firsts.get(i))
                for i, s in enumerate(_iter_progress(systems, progress and not firsts))]
        return stack_members(runs, t_eval)


class SciPy(_RungeKutta):
    """scipy.integrate.solve_ivp(method="DOP853") on the same generated functions: the
    reference the compiled integrators are checked against (slow).  Options as DOP853.

    Raises ValueError naming the option and its valid range, as DOP853."""
    method = "scipy"

    def _integrate(self):
        from symtop_gen.propagators.scipy_reference import integrate
        return integrate


class Taylor(Propagator):
    """The compiled adaptive Taylor method on the detrended state (recurrences generated from
    the derivation, symtop_gen.propagators.taylor): astrometry-grade accuracy for long runs.

    tol        local tolerance, in TOL_RANGE (sets the order ceil(-ln(tol)/2 + 1))
    mean_rates (W_phi, W_psi), rad/s, as DOP853(state="scaled")
    time_unit  s, > 0: the time unit of the step-size norm
    max_steps  integer >= 1 (all segments together)
    partly_lit "continue" (default) or "stop", as DOP853's

    Runs any System that brings Taylor-coefficient kernels (the extra "taylor", or "taylor_forms"
    for several forms): the symmetric top in Euler angles under a fixed Sun, and in the Sun-line
    frame on the circular and the Kepler orbit, and under one or two tabulated pressure fields
    (PressureFields; each step starts on a grid node's cell and stops at the next node, so the
    fields' interpolants are exact polynomials within it) (fully lit: the run stops where it is
    not), and a shape of bands (st.AxisymmetricSpacecraft) on a piece of its k(u) that is linear
    in u or, p_hat along Z (under a fixed Sun any p_hat: in its pole frame, mapped back), on any
    other piece (its shadow table, or its closed form fitted as one; cell to cell): with partly_lit "continue" the run goes on across each breakpoint
    between two pieces that have kernels (located where u is the breakpoint and reported in
    ``crossings`` as (t, "breakpoint"); a table's side bridged, models.shape_taylor
    ThroughForms), and stops at any other piece end (with partly_lit "stop", at every one).
    Under a fixed Sun along the reference Z axis (p_X = p_Y = 0, P > 0) with partly_lit
    "continue", the run goes through the lit / partly-lit boundary (Sun angle = alpha) as
    DOP853's does: the crossing is located on the step polynomial to 1e-12 max(1, |t|) s and
    reported in ``crossings`` as (t, "partly_lit" | "fully_lit"), the partly lit recurrences
    (generated/taylor_partly_lit.py) run inside the partly lit range, and a thin band just
    inside it (lit margin above -BRIDGE_MARGIN, symtop_gen.models.scaled) is bridged with the
    fully lit ones: the partly lit torque has a square-root branch point on the boundary, where
    its series cannot start (its steps are also limited by the radius of its square-root series,
    and each form evaluates its events at EVENT_SAMPLES points of every step).  Another fixed
    p_hat: fully lit only.

    Raises ValueError naming the option (tol, time_unit, max_steps, partly_lit) and its valid
    range; propagate raises ValueError for a model whose System has no Taylor form."""
    method = "taylor-scaled"

    def __init__(self, tol=2.0 ** -52, mean_rates=None, time_unit=1.0, max_steps=10 ** 8,
                 partly_lit="continue"):
        from symtop_gen.propagators.taylor import _check_tol as check
        self.tol = check(tol)
        self.mean_rates = None if mean_rates is None else _check_mean_rates(mean_rates)
        self.time_unit = _finite("time_unit", time_unit)
        if not self.time_unit > 0:
            raise ValueError(f"time_unit must be > 0 s (valid range (0, inf)), got {time_unit!r}")
        self.max_steps = _check_int("max_steps", max_steps)
        if partly_lit not in PARTLY_LIT_MODES:
            raise ValueError(f"partly_lit must be 'continue' or 'stop', got {partly_lit!r}")
        self.partly_lit = partly_lit

    def _options(self):
        d = dict(tol=self.tol)
        if self.partly_lit != "continue":
            d["partly_lit"] = self.partly_lit
        return d

    def check(self, model, formulation):
        _needs_extra(self, model, formulation, "taylor", "DOP853() or SciPy()")

    def propagate(self, model, y0, t_end, t_eval=None, formulation="euler"):
        self.check(model, formulation)
        system = model.system(y0, formulation, Options(self.partly_lit))
        if not (system.needs("taylor") or self._through(system)):
            why = system.unavailable.get(
                "taylor", "the shield is not fully lit at y0, and with partly_lit='stop' only "
                "the fully lit recurrences run")
            _refuse(self, model, formulation, "its System brings no Taylor-coefficient kernels "
                    f"from this state ({why})", "DOP853(), Exact() or SciPy()"
                    if system.needs("exact") else "DOP853() or SciPy()")
        return self.run(system, t_end, t_eval)

    def _through(self, system):
        return self.partly_lit == "continue" and system.needs("taylor_forms")

    def run(self, system, t_end, t_eval=None):
        """Run a System's Taylor form(s) from its start to t_end (s).  One form: it stops at the
        first event (the form's validity).  Several (the extra "taylor_forms", with partly_lit
        "continue"): an event a form maps to another (TaylorForm.on_event) restarts there from
        the event's state; any other event, or t_end, ends the run."""
        from symtop_gen.propagators.taylor import (EVENT, make_taylor_solver, status_message,
                                                   taylor_order)
        t_end, t_eval = _check_times(system, t_end, t_eval)
        order = taylor_order(self.tol)
        w = _mean_rates(system, self.mean_rates,
                        "taylor_forms_mean_rates" if self._through(system)
                        else "taylor_mean_rates")
        if self._through(system):
            forms, name = system.extras["taylor_forms"](order, w)
        else:
            forms, name = {"taylor": system.extras["taylor"](order, w)}, "taylor"
        tf = forms[name]
        n = tf.y0.size
        te = np.empty(0) if t_eval is None else np.ascontiguousarray(t_eval, dtype=np.float64)
        t0 = float(system.t0)
        x = tf.y0.copy()
        t_seg = t0
        ys, ts, crossings = [], [], []
        n_steps_all, h_lo, h_hi, stalled = 0, math.inf, 0.0, 0
        first = True
        while True:
            weights = np.ones(n)
            weights[list(tf.rate_rows)] = self.time_unit
            core = make_taylor_solver(tf.kernel, tf.n_rows, tf.events, len(tf.event_names),
                                      tf.branch_rows, tf.event_samples, tf.stops,
                                      tf.event_reach, tf.n_pass, tf.cross, tf.branch_near,
                                      tf.reach_sample, tf.reach_chord)
            # the output times of this segment (a view: a run through many breakpoints has
            # thousands of segments), and room for them: only the n_filled columns the core
            # writes are read
            seg_te = te[np.searchsorted(te, t_seg, side="left" if first else "right"):]
            y_eval = np.empty((n, seg_te.size))
            y_fin = np.empty(n)
            # a form with pass-through events moves its parameters on in place (the cell of
            # a table): each segment runs on its own copy
            params = tf.params.copy() if tf.n_pass else tf.params
            status, t_final, n_filled, n_steps, ev, h_min, h_max = core(
                x, t_seg, t_end, params, np.int64(order), weights, seg_te,
                np.int64(max(self.max_steps - n_steps_all, 1)), y_eval, y_fin)
            status, t_final = int(status), float(t_final)
            n_steps_all += int(n_steps)
            if n_steps:
                h_lo, h_hi = min(h_lo, float(h_min)), max(h_hi, float(h_max))
            ts.append(seg_te[:n_filled])
            ys.append(y_eval[:, :n_filled])
            reason = tf.event_names[ev] if status == EVENT else None
            nxt = tf.on_event.get(reason) if reason is not None else None
            if nxt is not None and t_final < t_end:
                stalled = stalled + 1 if t_final <= t_seg else 0
                to, crossing = nxt
                if crossing is not None:
                    crossings.append((t_final, crossing))
                x, t_seg, tf, first = y_fin.copy(), t_final, forms[to], False
                if stalled < 100:
                    continue
                status, reason = 1, "shield_boundary_grazing"
                msg = (f"stopped at t={t_seg}: {stalled} boundary crossings without progress "
                       "in t (the state grazes the boundary of the form)")
                break
            msg = status_message(status, t_final, reason, self.max_steps, t_end)
            break
        if crossings:
            msg += "; " + system.crossing_message.format(n=len(crossings))
        y_final = tf.to_plain(t_final, y_fin)
        y0 = np.asarray(system.y0, dtype=np.float64)
        if t_eval is None:
            t_out = np.array([t0, t_final])
            y = np.stack([y0, y_final], axis=1)
        else:
            t_out = np.concatenate(ts)
            y = tf.to_plain(t_out, np.concatenate(ys, axis=1)) if t_out.size else \
                np.empty((6, 0))
        res = SimulationResult(t_out, y, t_final, y_final, status, msg, reason, n_steps_all,
                               n_steps_all, self.method + system.label, crossings=crossings)
        res.drift = system.drift(ReportedState(t0, y0), ReportedState(t_final, y_final), {})
        res.mean_rates = (float(tf.w[0]), float(tf.w[1]))
        res.order = order
        res.h_range = (float(h_lo), float(h_hi))
        return res


def _needs_extra(prop, model, formulation, extra, use):
    """Refuse, by name, a model whose System cannot bring ``extra`` (known without compiling:
    the model says which extras its Systems can bring)."""
    if formulation not in FORMULATIONS:
        raise ValueError(f"formulation must be one of {FORMULATIONS}, got {formulation!r}")
    if extra not in model.extras(formulation):
        _refuse(prop, model, formulation, f"it needs the {_EXTRA_WHAT[extra]}, which this "
                "model's System does not bring", use)


_EXTRA_WHAT = {"taylor": "Taylor-coefficient kernels of the model",
               "exact": "integrable form of the model (the fixed-Sun symmetric top in Euler "
                        "angles)"}


class Exact(Propagator):
    """The exact solution of the memo's model (symtop_gen.models.exact): with p_hat fixed the
    shielded top is a generalised Lagrange top, solved in elliptic functions; the state at any
    time with no error growth.  Runs any System that brings its integrable form (the extra
    "exact"): the fixed-Sun symmetric top in Euler angles.

    propagate raises ValueError for a model whose System has no integrable form, or a state the
    closed form does not cover (see st.exact_motion)."""
    method = "exact"

    def check(self, model, formulation):
        _needs_extra(self, model, formulation, "exact", "DOP853(), Taylor() or SciPy()")

    def propagate(self, model, y0, t_end, t_eval=None, formulation="euler"):
        self.check(model, formulation)
        return self.run(model.system(y0, formulation, Options()), t_end, t_eval)

    def run(self, system, t_end, t_eval=None):
        """The System's integrable form sampled at t_eval (or its start and t_end)."""
        t_end, t_eval = _check_times(system, t_end, t_eval)
        motion = system.extras["exact"]()
        t = np.array([system.t0, t_end]) if t_eval is None else t_eval
        y = motion.state(t) if t.size else np.empty((6, 0))
        y_final = motion.state(np.array([t_end]))[:, 0]
        res = SimulationResult(t, y, t_end, y_final, 0, f"reached t_end={t_end!r} (closed form)",
                               None, 0, 0, self.method + system.label)
        res.drift = system.drift(ReportedState(system.t0, np.asarray(system.y0, float)),
                                 ReportedState(t_end, y_final), {})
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
