"""Ensembles of the symmetric-top simulation: ``simulate_many`` (issue 3).

N members (initial states, spacecraft, pressures, pressure directions), integrated in parallel
on the machine's cores by :func:`symtop_gen.ensemble.integrate_many` with the generated
``rhs_symtop`` and the validity events of :func:`symtop_gen.dynamics.simulate`.  Member ``i``
is, bit for bit, what ``st.simulate(sc[i], y0s[i], t_end, p_hat[i], P[i], rtol, atol,
t_eval, partly_lit="stop")`` gives (same compiled core, same inputs); only the scheduling
differs.  Like that mode (the memo's fully lit model), a member stops where its shield stops
being fully lit; it does not continue through a partly lit phase.

No physics here: the right-hand side, events and invariants are the generated functions used by
:mod:`symtop_gen.models.fixed_sun`; this module validates, packs parameter vectors, and reports.
"""
from dataclasses import dataclass, field
from typing import List, Optional, Tuple

import numpy as np

from symtop_gen.models.shield import EVENT_NAMES, _drift, along_z, body_direction, check_lit, fully_lit_pair, params_vector
from symtop_gen.result import SimulationResult
from symtop_gen.models.spacecraft import (Spacecraft, check_pressure, check_state, check_t_end,
                                   check_t_eval, check_unit_vector)

__all__ = ["EnsembleSimulation", "simulate_many"]


@dataclass
class EnsembleSimulation:
    """Result of :func:`simulate_many` for N members.

    t (k,) the t_eval grid; y (N, 6, k) states there (NaN after a member stopped; n_filled[i]
    leading columns are filled); t_final (N,), y_final (N, 6) where each member stopped;
    status (N,) 0 reached t_end, 1 stopped at a validity event, < 0 integrator failure;
    stop_reason[i] the event name (``shield_partly_lit``, ``top_unlit``, ``theta_singular``)
    or None; message[i]; n_steps, n_rhs (N,); drift: dict name -> (N,) relative drifts of the
    conserved quantities (``axial_rate`` always; ``energy``, ``angular_momentum`` for members
    with P = 0, NaN for the others).  ``member(i)`` gives member i as a SimulationResult."""
    t: np.ndarray
    y: np.ndarray
    n_filled: np.ndarray
    t_final: np.ndarray
    y_final: np.ndarray
    status: np.ndarray
    stop_reason: List[Optional[str]]
    message: List[str]
    n_steps: np.ndarray
    n_rhs: np.ndarray
    drift: dict = field(default_factory=dict)
    t_end: float = 0.0
    _drifts: Tuple[dict, ...] = ()
    _y0: Optional[np.ndarray] = None

    def __len__(self):
        return self.status.shape[0]

    @property
    def success(self):
        return self.status >= 0

    def member(self, i):
        """Member i as the SimulationResult ``st.simulate`` returns (t, y: the t_eval points
        reached, or [0, t_final] and the end states without a grid)."""
        i = int(i)
        k = int(self.n_filled[i])
        if self.t.size:
            t, y = self.t[:k].copy(), self.y[i, :, :k].copy()
        else:
            t = np.array([0.0, float(self.t_final[i])])
            y = np.stack([self._y0[i], self.y_final[i]], axis=1)
        return SimulationResult(t, y, float(self.t_final[i]), self.y_final[i].copy(),
                                int(self.status[i]), self.message[i], self.stop_reason[i],
                                int(self.n_steps[i]), int(self.n_rhs[i]), "compiled",
                                dict(self._drifts[i]))


def _per_member(name, v, N, check):
    """A scalar / single value for all members, or a sequence of N values."""
    if isinstance(v, (list, tuple)) and name == "sc":
        if len(v) != N:
            raise ValueError(f"sc must be one Spacecraft or a list of N = {N} (as y0s), got {len(v)}")
        return [check(x) for x in v]
    return [check(v)] * N


def _check_sc(sc):
    if not isinstance(sc, Spacecraft):
        raise ValueError(f"sc must be a symtop_gen.Spacecraft (or a list of them), got "
                         f"{type(sc).__name__}")
    return sc


def _merge(parts, N):
    """One EnsembleResult of N members from [(member indices, EnsembleResult of those)]."""
    import dataclasses
    first = parts[0][1]
    fields = {}
    for f in dataclasses.fields(first):
        v = getattr(first, f.name)
        if isinstance(v, np.ndarray) and f.name != "t":
            out = np.empty((N,) + v.shape[1:], dtype=v.dtype)
            for idx, r in parts:
                out[idx] = getattr(r, f.name)
            fields[f.name] = out
        else:
            fields[f.name] = v
    return type(first)(**fields)


def simulate_many(sc, y0s, t_end, p_hat, P, t_eval=None, rtol=1e-10, atol=1e-12,
                  progress=False, max_steps=10 ** 8, chunk=None):
    """Integrate N members of memo eqs. (18), (51)-(54) from t = 0 to t_end (s) in parallel.

    sc      one Spacecraft for all members or a list of N
    y0s     (N, 6) initial states (phi, theta, psi, phi', theta', psi'), each valid as for simulate
    p_hat   (3,) unit vector for all members or (N, 3), reference frame, direction of momentum flow
    P       pressure, N/m^2, >= 0: scalar or (N,)
    t_eval  strictly increasing times in [0, t_end] (s) where states are stored, or None
    rtol, atol, max_steps as for :func:`symtop_gen.simulate`; progress: a tqdm bar;
    chunk   members per compiled parallel call (default: see ensemble.integrate_many)

    Every member stops where the model stops being valid (shield not fully lit, top unlit,
    theta at 0 or pi), with its own stop_reason; the others go on."""
    from symtop_gen.propagators.ensemble import integrate_many
    y0s = np.asarray(y0s, dtype=np.float64)
    if y0s.ndim != 2 or y0s.shape[1] != 6 or y0s.shape[0] < 1:
        raise ValueError(f"y0s must have shape (N, 6) with N >= 1, got {y0s.shape}")
    N = y0s.shape[0]
    for i in range(N):
        try:
            check_state(y0s[i])
        except ValueError as e:
            raise ValueError(f"y0s[{i}]: {e}") from None
    scs = _per_member("sc", sc, N, _check_sc)
    t_end = check_t_end(t_end)
    ph = np.asarray(p_hat, dtype=np.float64)
    if ph.shape == (3,):
        phs = [check_unit_vector("p_hat", ph)] * N
    elif ph.shape == (N, 3):
        phs = [check_unit_vector(f"p_hat[{i}]", ph[i]) for i in range(N)]
    else:
        raise ValueError(f"p_hat must have shape (3,) or (N, 3) = ({N}, 3), got {ph.shape}")
    Pa = np.asarray(P, dtype=np.float64)
    if Pa.ndim == 0:
        Ps = [check_pressure(float(Pa))] * N
    elif Pa.shape == (N,):
        Ps = []
        for i in range(N):
            try:
                Ps.append(check_pressure(Pa[i]))
            except ValueError as e:
                raise ValueError(f"P[{i}]: {e}") from None
    else:
        raise ValueError(f"P must be a scalar or have shape (N,) = ({N},), got {Pa.shape}")
    if t_eval is not None:
        t_eval = check_t_eval(t_eval, t_end)
    for i in range(N):
        if Ps[i] > 0:
            try:
                check_lit(scs[i], body_direction(y0s[i, 0], y0s[i, 1], y0s[i, 2], phs[i]))
            except ValueError as e:
                raise ValueError(f"member {i}: {e}") from None
    params = np.stack([params_vector(scs[i], phs[i], Ps[i]) for i in range(N)])

    # members with p_hat along Z and the others run with their own generated functions
    # (fully_lit_functions), so each member is bit for bit what st.simulate gives it
    z = np.array([along_z(ph) for ph in phs])
    parts = []
    for idx, group_z in ((np.flatnonzero(z), True), (np.flatnonzero(~z), False)):
        if idx.size:
            rhs_fn, events_fn = fully_lit_pair(group_z)
            parts.append((idx, integrate_many(
                rhs_fn, y0s[idx], params[idx], t_end, t_eval, rtol, atol, events=events_fn,
                n_events=3, progress=progress, chunk=chunk, max_steps=max_steps,
                event_names=EVENT_NAMES)))
    r = parts[0][1] if len(parts) == 1 else _merge(parts, N)
    members = [r.member(i) for i in range(N)]
    drifts = tuple(_drift(scs[i], y0s[i], r.y_final[i], Ps[i], phs[i]) for i in range(N))
    # energy: kinetic torque-free, T + V(u) under torque (exact integrals, derive/exact.py)
    keys = ("axial_rate", "energy", "angular_momentum", "L_p")
    drift = {k: np.array([d.get(k, np.nan) for d in drifts]) for k in keys}
    if all(p > 0 for p in Ps):
        del drift["angular_momentum"]
    out = EnsembleSimulation(r.t, r.y, r.n_filled, r.t_final, r.y_final, r.status,
                             [m.event_name for m in members], [m.message for m in members],
                             r.n_steps, r.n_rhs, drift, t_end, drifts, y0s.copy())
    return out
