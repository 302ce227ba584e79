"""Ensembles of the memo's model in parallel: ``run_many``.

N members (initial states, spacecraft, pressures, pressure directions), integrated on the
machine's cores by :func:`symtop_gen.propagators.ensemble.integrate_many` with the generated
fully lit right-hand side and validity events of :mod:`symtop_gen.models.fixed_sun`.  Member
``i`` is, bit for bit, the single run ``st.simulate(sc[i], y0s[i], t_end, p_hat[i], P[i],
rtol=, atol=, t_eval=, partly_lit="stop")`` (same compiled core, same inputs); only the
scheduling differs.  A member stops where its shield stops being fully lit (the DOP853
propagator then continues it through the boundary as its single run, if asked to).

No physics here: this module checks the members against the model, packs parameter vectors,
and reports.
"""
import numpy as np

from symtop_gen.models.shield import (EVENT_NAMES, _drift, along_z, body_direction, check_lit,
                                      fully_lit_pair, params_vector)
from symtop_gen.models.spacecraft import check_state, check_t_end, check_t_eval
from symtop_gen.result import SimulationResult

__all__ = ["run_many"]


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


def run_many(scs, y0s, t_end, phs, Ps, t_eval, rtol, atol, progress=False, max_steps=10 ** 8,
             chunk=None):
    """Integrate N members of memo eqs. (18), (51)-(54) from t = 0 to t_end (s) in parallel.

    scs, phs, Ps: one validated Spacecraft, p_hat (3,) and P per member; y0s (N, 6).  Returns
    the ensemble SimulationResult: t the t_eval grid, y (N, 6, k) (NaN after a member stopped;
    n_filled[i] leading columns filled), t_final, status, n_steps, n_rhs (N,), y_final (N, 6),
    message and stop_reason lists, drift name -> (N,), and ``members``: each member's own
    SimulationResult."""
    from symtop_gen.propagators.ensemble import integrate_many
    y0s = np.asarray(y0s, dtype=np.float64)
    N = y0s.shape[0]
    for i in range(N):
        try:
            check_state(y0s[i])
        except ValueError as e:
            raise ValueError(f"y0s[{i}]: {e}") from None
    t_end = check_t_end(t_end)
    if t_eval is not None:
        t_eval = check_t_eval(t_eval, t_end)
    for i in range(N):
        if Ps[i] > 0:
            try:
                check_lit(scs[i], body_direction(y0s[i, 0], y0s[i, 1], y0s[i, 2], phs[i]),
                          name="y0s / p_hat")
            except ValueError as e:
                raise ValueError(f"member {i}: {e}") from None
    params = np.stack([params_vector(scs[i], phs[i], Ps[i]) for i in range(N)])

    # members with p_hat along Z and the others run with their own generated functions
    # (fully_lit_functions), so each member is bit for bit its single run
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
    members = []
    for i in range(N):
        m = r.member(i)
        k = int(r.n_filled[i])
        if r.t.size:
            t, y = r.t[:k].copy(), r.y[i, :, :k].copy()
        else:
            t = np.array([0.0, float(r.t_final[i])])
            y = np.stack([y0s[i], r.y_final[i]], axis=1)
        members.append(SimulationResult(
            t, y, float(r.t_final[i]), r.y_final[i].copy(), int(r.status[i]), m.message,
            m.event_name, int(r.n_steps[i]), int(r.n_rhs[i]), "compiled",
            _drift(scs[i], y0s[i], r.y_final[i], Ps[i], phs[i])))
    keys = sorted({k for m in members for k in m.drift})
    drift = {k: np.array([m.drift.get(k, np.nan) for m in members]) for k in keys}
    return SimulationResult(r.t, r.y, r.t_final, r.y_final, r.status,
                            [m.message for m in members], [m.stop_reason for m in members],
                            r.n_steps, r.n_rhs, "compiled", drift,
                            crossings=[[] for _ in members], n_filled=r.n_filled,
                            members=members)
