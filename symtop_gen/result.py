"""The one result type of every run: :class:`SimulationResult`.

Every propagator, every model and every ensemble returns it, with the same fields:

=============  ==============================================================================
t              (k,) output times, s (the ``t_eval`` points reached; without ``t_eval`` the
               start and end, or the step points)
y              (6, k) states (phi, theta, psi, phi', theta', psi') in rad and rad/s; an
               ensemble of N members has (N, 6, k), NaN after a member stopped
t_final        where the run stopped, s ((N,) for an ensemble)
y_final        the state there ((6,) or (N, 6))
status         0 reached t_end, 1 stopped where the model stops holding, < 0 integrator failure
message        why it stopped, in words (a list for an ensemble)
stop_reason    the validity event that stopped it (``shield_partly_lit``, ``top_unlit``,
               ``theta_singular``, ...) or None (a list for an ensemble)
n_steps        accepted steps (Taylor: steps; exact: 0), n_rhs right-hand-side evaluations
drift          relative change of the conserved quantities from y0 to y_final
crossings      [(t, "partly_lit" | "fully_lit")]: lit / partly-lit boundary crossings
model          the :class:`symtop_gen.Model` that ran (spacecraft and environment)
propagator     the propagator that ran it (``DOP853(...)``, ``Taylor(...)``, ...)
formulation    "euler", "quaternion" or "auto"
choice         why that propagator ran: "given" (``propagator=``), "memo-style options"
               (rtol, atol, method, ...) or "default: ..." (st.simulate's default rule,
               :func:`symtop_gen.simulation.default_propagator`)
accuracy       a default run's accuracy in words (None when a propagator or options were
               given); a default DOP853 run also ends its message with it.
               :meth:`SimulationResult.global_error` measures a default run's error where an
               independent solution is cheap
=============  ==============================================================================

Some runs add fields of their own (documented where they are made): ``y_quat`` and
``segments`` (quaternion formulations), ``mean_rates`` (scaled state, Taylor), ``order`` and
``h_range`` (Taylor), ``fields`` (pressure-field runs), ``n_filled`` (ensembles).

Output: :meth:`SimulationResult.to_npz`, :meth:`SimulationResult.to_csv` (a header line naming
each column and its unit) and :meth:`SimulationResult.plot` (a quick-look figure).
"""
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Optional

import numpy as np

#: the state's columns and units, in the order of y
STATE_COLUMNS = (("phi", "rad"), ("theta", "rad"), ("psi", "rad"),
                 ("dphi", "rad/s"), ("dtheta", "rad/s"), ("dpsi", "rad/s"))


@dataclass
class SimulationResult:
    """The result of one run or an ensemble of runs (see the module docstring for the fields)."""
    t: np.ndarray
    y: np.ndarray
    t_final: Any
    y_final: np.ndarray
    status: Any
    message: Any
    stop_reason: Any
    n_steps: Any
    n_rhs: Any
    method: str
    drift: dict = field(default_factory=dict)
    crossings: list = field(default_factory=list)
    model: Any = None
    propagator: Any = None
    formulation: str = "euler"
    y_quat: Optional[np.ndarray] = None
    y_final_quat: Optional[np.ndarray] = None
    segments: list = field(default_factory=list)
    n_filled: Optional[np.ndarray] = None
    members: Optional[list] = None
    choice: Optional[str] = None
    accuracy: Optional[str] = None
    _global_error: Any = field(default=None, repr=False, compare=False)

    # ------------------------------------------------------------------ ensembles
    @property
    def is_ensemble(self):
        """True for the result of an ensemble (y has a leading member axis)."""
        return self.members is not None

    def __len__(self):
        """Number of members (1 for a single run)."""
        return len(self.members) if self.is_ensemble else 1

    def member(self, i):
        """Member i of an ensemble as its own SimulationResult (a single run: itself, i = 0)."""
        if not self.is_ensemble:
            if int(i) != 0:
                raise IndexError(f"i must be 0 for a single run, got {i}")
            return self
        return self.members[int(i)]

    def global_error(self):
        """(axis, spin phase) error at t_final, rad, of a default run (st.simulate without
        ``propagator=`` or memo-style options) against an independent solution, where one is
        cheap: the closed form (st.Exact) of a fixed-Sun symmetric top in Euler angles that
        started fully lit and crossed no lit / partly-lit boundary.  Axis: the angle between
        the spin axes; spin phase: |d psi|.  None elsewhere (and for an ensemble: ask its
        members).  The first call in a process loads the closed form (~1 s); then ~1 ms."""
        if self._global_error is None:
            return None
        error_of, model, y0 = self._global_error      # simulation.closed_form_error
        return error_of(model, y0, self)

    @property
    def success(self):
        """status >= 0 (an array for an ensemble)."""
        return np.asarray(self.status) >= 0 if self.is_ensemble else self.status >= 0

    # ------------------------------------------------------------------ output
    def to_npz(self, path):
        """Write t, y, t_final, y_final, status, message, stop_reason, the drift and what ran
        (model, propagator, formulation as text) to ``path`` (.npz)."""
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        extra = {f"drift_{k}": np.asarray(v) for k, v in self.drift.items()}
        if self.y_quat is not None:
            extra["y_quat"] = self.y_quat
        np.savez(path, t=self.t, y=self.y, t_final=np.asarray(self.t_final),
                 y_final=self.y_final, status=np.asarray(self.status),
                 message=np.asarray(self.message, dtype=str),
                 stop_reason=np.asarray(self.stop_reason if self.stop_reason is not None
                                        else "", dtype=str),
                 model=repr(self.model), propagator=repr(self.propagator),
                 formulation=self.formulation, columns=np.array([c for c, _ in STATE_COLUMNS]),
                 units=np.array([u for _, u in STATE_COLUMNS]), **extra)
        return path

    def to_csv(self, path):
        """Write the trajectory as CSV: a header naming each column and its unit
        (``t [s], phi [rad], ...``); an ensemble adds a leading ``member`` column (rows of
        each member up to where it stopped)."""
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        head = ["t [s]"] + [f"{c} [{u}]" for c, u in STATE_COLUMNS]
        if self.is_ensemble:
            rows = []
            for i, m in enumerate(self.members):
                rows.append(np.column_stack([np.full(m.t.size, i), m.t, m.y.T]))
            data = np.concatenate(rows) if rows else np.empty((0, 8))
            head = ["member"] + head
            fmt = ["%d"] + ["%.17g"] * 7
        else:
            data = np.column_stack([self.t, self.y.T])
            fmt = "%.17g"
        np.savetxt(path, data, delimiter=",", header=",".join(head), comments="", fmt=fmt)
        return path

    def plot(self, path=None):
        """A quick-look figure: phi, theta, psi' against time and the spin-axis path (the body
        z axis in reference components, projected on the reference X-Y plane).  Returns the
        matplotlib Figure; with ``path`` also writes it (PNG by the extension)."""
        import matplotlib
        if path is not None:
            matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from symtop_gen.generated.instrument import spin_axis      # memo eq. (10), third row
        runs = self.members if self.is_ensemble else [self]
        fig, ax = plt.subplots(2, 2, figsize=(10, 7))
        for m in runs:
            if m.t.size == 0:
                continue
            days = m.t / 86400.0
            ax[0, 0].plot(days, np.degrees(m.y[0]), lw=0.8)
            ax[0, 1].plot(days, np.degrees(m.y[1]), lw=0.8)
            ax[1, 0].plot(days, m.y[5], lw=0.8)
            z = np.empty((m.t.size, 3))
            for j in range(m.t.size):
                spin_axis(np.ascontiguousarray(m.y[:3, j]), z[j])
            ax[1, 1].plot(z[:, 0], z[:, 1], lw=0.8)
        ax[0, 0].set(xlabel="t (d)", ylabel="phi (deg)", title="node (precession)")
        ax[0, 1].set(xlabel="t (d)", ylabel="theta (deg)", title="inclination (nutation)")
        ax[1, 0].set(xlabel="t (d)", ylabel="psi' (rad/s)", title="spin rate")
        ax[1, 1].set(xlabel="X", ylabel="Y", title="spin axis (reference X-Y)")
        ax[1, 1].set_aspect("equal", adjustable="datalim")
        fig.suptitle(f"{self.method}: {self.message if not self.is_ensemble else len(runs)} "
                     + ("" if not self.is_ensemble else "members"), fontsize=9)
        fig.tight_layout()
        if path is not None:
            Path(path).parent.mkdir(parents=True, exist_ok=True)
            fig.savefig(path, dpi=110)
            plt.close(fig)
        return fig


#: the result of an ensemble is the same type (kept for scripts that name it)
EnsembleSimulation = SimulationResult
