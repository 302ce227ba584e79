"""The system description: what a model (spacecraft x environment x formulation) compiles to,
and all that a propagator needs to run it.

No physics and no integration here: this module only names the parts.  Each environment builds
its :class:`System` from generated functions (``Environment.system``, in the environment's own
module); each propagator (symtop_gen.propagation) runs any System whose parts it needs, and
nothing else.  The flow is

    Model --Environment.system(spacecraft, y0, formulation, options)--> System
          --Propagator.propagate--> SimulationResult

A System holds

=============  ==============================================================================
forms          the named right-hand sides it can run on (:class:`Form`: generated rhs, packed
               parameters, state layout, named validity events, and what happens at each:
               stop, restart across a kink, switch formulation -- :class:`Transition`)
start          the form the run starts on and the state there (in that form's layout)
t0             the start time, s
time           its time dependence (:class:`TimeDependence`): autonomous, analytic in t, or
               tabulated (nodes the run stops at; never extrapolated beyond ``span``)
drift          the invariants that feed the drift report: ``drift(start, end, stats)`` of the
               reported states at the start and the end (``Report``)
extras         what some propagators need beyond that, by name: ``"taylor"`` (Taylor-
               coefficient kernels), ``"exact"`` (the integrable form), ``"mean_rates"`` (the
               default mean rates of the secular angles, for a detrended state);
               ``"taylor_mean_rates"`` / ``"taylor_forms_mean_rates"``: the mean rates of the
               Taylor form(s) where their state is another frame's (a pole frame)
unavailable    extra name -> why this System does not bring it from its start (said in a
               propagator's refusal)
label          the suffix of the result's ``method`` ("-sunline-circular", "-fields", ...)
=============  ==============================================================================

A form's :class:`StateLayout` names the components and their units and says which are angles
with a secular rate (and where their rates are), so that any propagator can take those rates out
(the detrended, or "scaled", state) without knowing the model.
"""
import math
from dataclasses import dataclass, field
from typing import Any, Callable, Optional

import numpy as np

STOP = "stop"
RESTART = "restart"           # the same state on another form: across a kink of the torque
SWITCH = "switch"             # another formulation: the state converted
TIME_KINDS = ("autonomous", "analytic", "tabulated")


@dataclass(frozen=True)
class StateLayout:
    """The state vector of a form: component names and units, and the angles with a secular
    rate as (angle index, rate index) pairs (phi and psi of the Euler state)."""
    kind: str
    names: tuple
    units: tuple
    secular: tuple = ()

    @property
    def size(self):
        return len(self.names)


#: the Euler-angle state y = (phi, theta, psi, phi', theta', psi') (memo eqs. 6-10); phi and psi
#: turn at the mean precession and spin rates
EULER = StateLayout("euler", ("phi", "theta", "psi", "dphi", "dtheta", "dpsi"),
                    ("rad",) * 3 + ("rad/s",) * 3, ((0, 3), (2, 5)))
#: the quaternion state (q0..q3, Omega_x, Omega_y, Omega_z): attitude and body-frame rate
QUATERNION = StateLayout("quaternion", ("q0", "q1", "q2", "q3", "Omega_x", "Omega_y", "Omega_z"),
                         ("1",) * 4 + ("rad/s",) * 3, ())


@dataclass(frozen=True)
class TimeDependence:
    """How the right-hand side depends on t: "autonomous", "analytic" (a closed form in t) or
    "tabulated" (interpolated data: ``nodes`` are the grid nodes, ``span`` = (lo, hi) where it is
    defined; a run that leaves it stops with stop_reason ``left_series_grid``)."""
    kind: str = "autonomous"
    span: tuple = (-math.inf, math.inf)
    nodes: Optional[np.ndarray] = None
    span_name: str = "the model's time span"

    def __post_init__(self):
        if self.kind not in TIME_KINDS:
            raise ValueError(f"kind must be one of {TIME_KINDS}, got {self.kind!r}")


AUTONOMOUS = TimeDependence()


@dataclass(frozen=True)
class Transition:
    """What a named event does when it fires before t_end: go on from the event's state on the
    form ``to`` of the same System.  kind RESTART: the same state (the torque has a kink there,
    so no step may straddle it); SWITCH: another formulation, the state converted by
    ``convert(t, y)``.  ``crossing``: recorded in the result's ``crossings`` as (t, crossing);
    ``stall_limit``: this many firings in a row without progress in t stop the run with
    ``stall_reason`` (a state grazing the boundary)."""
    kind: str
    to: str
    convert: Optional[Callable] = None
    crossing: Optional[str] = None
    stall_limit: int = 100
    stall_reason: str = "boundary_grazing"

    def __post_init__(self):
        if self.kind not in (RESTART, SWITCH):
            raise ValueError(f"kind must be {RESTART!r} or {SWITCH!r}, got {self.kind!r}")


@dataclass(frozen=True)
class ReportedState:
    """A state as the drift report sees it: the time t (s), the Euler state y (6,) (NaN where
    undefined, at a pole) and the quaternion state y_quat (7,) where the run has one."""
    t: float
    y: np.ndarray
    y_quat: Optional[np.ndarray] = None


@dataclass(frozen=True)
class Segment:
    """One integration segment in reported form: t (k,), the Euler states y (6, k), the
    quaternion states y_quat (7, k) or None, the final Euler and quaternion states, and the
    carry handed to the next segment's report (branch references, the quaternion-norm drift)."""
    t: np.ndarray
    y: np.ndarray
    y_quat: Optional[np.ndarray]
    y_final: np.ndarray
    y_final_quat: Optional[np.ndarray]
    carry: dict


@dataclass(eq=False)
class Form:
    """One right-hand side a System can run on.

    rhs, params  the generated (numba) rhs(t, y, p, out) and its packed parameter vector
    layout       the state layout (EULER, QUATERNION, ...)
    events       numba events(t, y, p, out), > 0 while the form is valid, or None
    event_names  one name per event value
    on_event     event name -> Transition; an event not named here stops the run
    report       report(t, y, y_final, steps, carry) -> Segment: the segment in reported form
                 (default: the Euler state as it is); ``needs_steps``: report wants every
                 accepted step (branch tracking of angles computed from a quaternion)
    detrended    optional builder detrended(w) -> (rhs, events, params, to_plain, from_plain)
                 of an emitted detrended form with mean rates w of layout.secular (else a
                 propagator detrends generically)
    kind         a short word for the result's ``segments`` ("euler", "quaternion")
    """
    name: str
    rhs: Any
    params: np.ndarray
    layout: StateLayout = EULER
    events: Any = None
    event_names: tuple = ()
    on_event: dict = field(default_factory=dict)
    report: Optional[Callable] = None
    needs_steps: bool = False
    detrended: Optional[Callable] = None
    kind: str = "euler"

    @property
    def n_events(self):
        return len(self.event_names)


@dataclass(eq=False)
class System:
    """A model compiled for one run: see the module docstring."""
    description: str
    forms: dict
    start: str
    y0: np.ndarray
    t0: float = 0.0
    time: TimeDependence = AUTONOMOUS
    drift: Optional[Callable] = None
    extras: dict = field(default_factory=dict)
    label: str = ""
    record_segments: bool = False
    result_attrs: dict = field(default_factory=dict)
    crossing_message: str = "{n} crossings"
    initial_carry: dict = field(default_factory=dict)
    start_report: Optional[tuple] = None
    unavailable: dict = field(default_factory=dict)

    def __post_init__(self):
        if self.start not in self.forms:
            raise ValueError(f"start must name one of the forms {sorted(self.forms)}, got "
                             f"{self.start!r}")
        for f in self.forms.values():
            for ev, tr in f.on_event.items():
                if ev not in f.event_names:
                    raise ValueError(f"form {f.name!r}: on_event names {ev!r}, which is not one "
                                     f"of its events {f.event_names}")
                if tr.to not in self.forms:
                    raise ValueError(f"form {f.name!r}: event {ev!r} leads to {tr.to!r}, which "
                                     f"is not one of the forms {sorted(self.forms)}")

    @property
    def first(self):
        """The form the run starts on."""
        return self.forms[self.start]

    def needs(self, extra):
        """True when the System brings the extra ``extra`` ("taylor", "exact", ...)."""
        return extra in self.extras


@dataclass(frozen=True)
class Detrended:
    """A form on the detrended state: the secular angles a_i = a_i' t-trend taken out,
    a_i = v_i + w_i t, a_i' = v_i' + w_i (w: the mean rates).  rhs, events and params as a
    Form's; to_plain(t, V) and from_plain(t, Y) convert columns (n, k) of states at the times t
    (k,) (a scalar t with a single state (n,))."""
    rhs: Any
    events: Any
    params: np.ndarray
    w: np.ndarray
    to_plain: Callable
    from_plain: Callable


@dataclass(frozen=True)
class TaylorForm:
    """What the Taylor propagator needs of a form: the generated Taylor-coefficient kernel
    (n_rows rows of recurrences), its events (> 0 while valid) and parameters, the start
    state on the detrended state (mean rates w) and to_plain as Detrended's.  The state may
    carry auxiliary components after the Euler ones (e.g. an orbit's true anomaly), which
    to_plain drops; ``rate_rows``: the rows weighted by the time unit in the step-size norm
    (the rates); ``on_event``: {event name: (form name, crossing or None)}, the events after
    which the run goes on from the event's state on another Taylor form of the same System
    (the extra "taylor_forms"), recording (t, crossing) when it is not None; ``branch_rows``:
    rows of the kernel's work space (series of square roots) whose own radius of convergence
    also limits the step; ``event_samples``: points of each step (its end included) at which
    the events are evaluated on the step polynomial; ``stops``: None, or a compiled
    ``stops(t_hi, t_lo, params)`` giving the first time after t_hi + t_lo that no step may pass
    (where the kernel's series stop being valid, e.g. a tabulated field's grid node);
    ``event_reach``: () or (rows, lipschitz) when every event is a function of those state rows
    with |d event| <= lipschitz * max |d row|: a step whose polynomial cannot bring any event to
    zero is then checked at its end only, not at its event_samples interior points; ``n_pass``,
    ``cross``: the first n_pass events pass through inside the compiled run: at such a crossing
    ``cross(k, t, y, params)`` moves the parameters on in place (the next cell of a table) and
    the run goes on; ``branch_near``: the branch rows limit a step only where it may bring
    them near their zero; ``reach_sample``: with event_reach, a step the bound does not
    certify is checked at its event_samples points instead of being subdivided;
    ``reach_chord``: with reach_sample, the events are monotone or concave along the reach
    rows, so a step is certified also by how far the rows can depart from their chord between
    its ends (propagators.taylor.make_taylor_solver)."""
    kernel: Any
    n_rows: int
    events: Any
    event_names: tuple
    params: np.ndarray
    y0: np.ndarray
    w: np.ndarray
    to_plain: Callable
    rate_rows: tuple = (3, 4, 5)
    on_event: dict = field(default_factory=dict)
    branch_rows: tuple = ()
    event_samples: int = 1
    stops: Any = None
    event_reach: tuple = ()
    n_pass: int = 0
    cross: Any = None
    branch_near: bool = False
    reach_sample: bool = False
    reach_chord: bool = False


PARTLY_LIT_MODES = ("continue", "stop")


@dataclass(frozen=True)
class Options:
    """The model options a propagator passes when it compiles a model: partly_lit "continue"
    (through the lit / partly-lit boundary where the model has a form beyond it) or "stop";
    switch_angle (rad): formulation "auto" hands over from Euler angles to quaternions this close
    to a pole."""
    partly_lit: str = "continue"
    switch_angle: float = 0.1

    def __post_init__(self):
        if self.partly_lit not in PARTLY_LIT_MODES:
            raise ValueError(f"partly_lit must be one of {PARTLY_LIT_MODES}, got "
                             f"{self.partly_lit!r}")


def euler_report(t, y, y_final, steps, carry):
    """The default report of an Euler-layout form: the states as they are."""
    return Segment(np.asarray(t), np.asarray(y), None, np.array(y_final, dtype=np.float64),
                   None, carry)


__all__ = ["System", "Form", "Options", "ReportedState", "Detrended", "TaylorForm", "Transition", "StateLayout", "TimeDependence", "Segment",
           "EULER", "QUATERNION", "AUTONOMOUS", "STOP", "RESTART", "SWITCH", "euler_report"]
