"""The Taylor core's pass-through events (propagators.taylor.make_taylor_solver's n_pass, cross),
physics-free: x' = cos t (x = sin t) through cells of x of width H, the cell index carried in
the parameters and moved by cross at each edge, as a shape's shadow table is run."""
import math

import numba
import numpy as np

from symtop_gen.propagators.taylor import EVENT, SUCCESS, make_taylor_solver

H = 0.3          # no cell edge at the turning points x = +-1


@numba.njit
def _sine_coeffs(t, x, p, order, C):
    s, c = math.sin(t), math.cos(t)
    d = (s, c, -s, -c)
    f = 1.0
    C[0, 0] = x[0]
    for k in range(1, order + 1):
        f *= k
        C[0, k] = d[k % 4] / f


@numba.njit
def _cell_events(t, x, p, out):
    c = p[0]
    out[0] = x[0] - c * H
    out[1] = (c + 1.0) * H - x[0]
    out[2] = p[2] - x[0]             # a stop: x reaches p[2]


@numba.njit
def _cross(k, t, x, p):
    p[0] += -1.0 if k == 0 else 1.0
    p[1] += 1.0


def _edge_crossings(t_end):
    """How often sin t crosses a multiple of H on (0, t_end), from a fine grid."""
    t = np.linspace(0.0, t_end, 2_000_001)
    cell = np.floor(np.sin(t) / H)
    return int(np.count_nonzero(np.diff(cell)))


def _run(t_end, stop_at=2.0):
    core = make_taylor_solver(_sine_coeffs, 1, _cell_events, 3, n_pass=2, cross=_cross)
    p = np.array([0.0, 0.0, stop_at])
    y_fin = np.empty(1)
    te = np.linspace(0.0, t_end, 101)
    y_eval = np.full((1, te.size), np.nan)
    out = core(np.array([0.0]), 0.0, t_end, p, np.int64(20), np.ones(1), te, np.int64(10 ** 6),
               y_eval, y_fin)
    return out, p, y_fin, te, y_eval


def test_the_run_passes_every_cell_edge_and_reaches_t_end():
    t_end = 40.0
    (status, t_final, n_filled, *_), p, y_fin, te, y_eval = _run(t_end)
    assert status == SUCCESS and t_final == t_end and n_filled == te.size
    assert abs(y_fin[0] - math.sin(t_end)) < 1e-13
    assert np.max(np.abs(y_eval[0] - np.sin(te))) < 1e-13
    # the carried cell is the state's, and every edge was crossed once, each way
    assert p[0] == math.floor(math.sin(t_end) / H)
    assert p[1] == _edge_crossings(t_end)


def test_an_event_that_does_not_pass_through_still_stops_the_run():
    (status, t_final, _, _, event, *_), p, y_fin, _, _ = _run(40.0, stop_at=0.45)
    assert status == EVENT and event == 2
    assert abs(t_final - math.asin(0.45)) < 1e-12 and abs(y_fin[0] - 0.45) < 1e-13
    # one edge (x = H) passed on the way
    assert p[0] == 1 and p[1] == 1
