"""The Taylor core's pass-through events (propagators.taylor.make_taylor_solver's n_pass, cross),
physics-free: x' = cos t (x = sin t) through cells of x of width H, the cell index carried in
the parameters and moved by cross at each edge, as a shape's shadow table is run."""
import math

import numba
import numpy as np
import pytest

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


# ----------------------------------------------------- certified steps, sampled otherwise
# reach_sample: the events are margins in x (Lipschitz 1 in row 0, event_reach = ((0,), 1)); a
# step the reach bound certifies is checked at its end only, any other at event_samples
# points.  The cells' edges sit at OFFSET + c H_WIDE, one just under the turning point x = 1,
# so that each excursion past it lasts 2 acos(0.998) = 0.13, about one step at order 3: an end
# check alone misses some, two samples per step see them all.  Every call of the events counts
# itself in p[3].
H_WIDE = 0.6
OFFSET = 0.998 - H_WIDE
ORDER_SHORT = 3


@numba.njit
def _wide_cell_events(t, x, p, out):
    c = p[0]
    out[0] = x[0] - (p[4] + c * H_WIDE)
    out[1] = (p[4] + (c + 1.0) * H_WIDE) - x[0]
    out[2] = 2.0 - x[0]
    p[3] += 1.0


def _wide_edge_crossings(t_end, offset=OFFSET):
    t = np.linspace(0.0, t_end, 4_000_001)
    cell = np.floor((np.sin(t) - offset) / H_WIDE)
    return int(np.count_nonzero(np.diff(cell)))


def _run_wide(t_end, samples, reach, chord=False, offset=OFFSET):
    """The run through the wide cells with their edges at offset + c H_WIDE; p[1] counts the
    crossings, p[3] the events' evaluations."""
    core = make_taylor_solver(_sine_coeffs, 1, _wide_cell_events, 3, n_pass=2, cross=_cross,
                              event_samples=samples, event_reach=((0,), 1.0) if reach else (),
                              reach_sample=reach, reach_chord=chord)
    p = np.array([math.floor(-offset / H_WIDE), 0.0, 0.0, 0.0, offset])
    y_fin = np.empty(1)
    te = np.empty(0)
    out = core(np.array([0.0]), 0.0, t_end, p, np.int64(ORDER_SHORT), np.ones(1), te,
               np.int64(10 ** 6), np.empty((1, 0)), y_fin)
    return out, p, y_fin


def test_a_certified_step_is_checked_at_its_end_only_and_any_other_at_every_sample():
    t_end = 400.0
    truth = _wide_edge_crossings(t_end)
    (st2, *_), p2, y2 = _run_wide(t_end, 2, reach=False)
    (str_, *_), pr, yr = _run_wide(t_end, 2, reach=True)
    (st1, *_), p1, y1 = _run_wide(t_end, 1, reach=False)
    assert st2 == str_ == st1 == SUCCESS
    # two samples per uncertified step see every excursion, as two samples per step do
    assert p2[1] == pr[1] == truth
    assert pr[0] == p2[0] and yr[0] == y2[0]
    # ... which one sample per step would not (so the comparison above can fail)
    assert p1[1] < truth
    # the certified steps (about 500 of the 3000 here: the cells are only 4 steps' reach
    # wide) skipped their interior sample: fewer evaluations of the events, the same run
    assert p2[3] - pr[3] > 200


@pytest.mark.parametrize("offset", [OFFSET, 0.9984 - H_WIDE])
def test_the_chord_bound_certifies_more_steps_and_the_run_still_sees_every_crossing(offset):
    # the margins are monotone in x, so a step is also certified when x's polynomial cannot
    # depart from its chord between the step's ends by the smaller of their margins.  With the
    # edge at 0.9984 each excursion past it is 0.11 long, 0.8 of a step: a step can hold one
    # with both its ends a few 1e-4 inside the cell, where x departs from its chord by
    # h^2 / 8 = 2.4e-3, and only the two samples see it
    t_end = 400.0
    truth = _wide_edge_crossings(t_end, offset)
    (str_, *_), pr, yr = _run_wide(t_end, 2, reach=True, offset=offset)
    (stc, *_), pc, yc = _run_wide(t_end, 2, reach=True, chord=True, offset=offset)
    (st1, *_), p1, _ = _run_wide(t_end, 1, reach=False, offset=offset)
    assert str_ == stc == st1 == SUCCESS
    # every excursion past an edge seen, the same run to the last bit
    assert pc[1] == pr[1] == truth
    assert pc[0] == pr[0] and yc[0] == yr[0]
    # ... which an end check alone would not (so the comparison can fail)
    assert p1[1] < truth
    # fewer steps sampled inside: the linear part of a step's motion does not count against
    # it (the majorant bound counts it whole)
    assert pr[3] - pc[3] > 200


def test_reach_chord_without_reach_sample_is_refused():
    import pytest
    with pytest.raises(ValueError, match="reach_chord needs reach_sample"):
        make_taylor_solver(_sine_coeffs, 1, _wide_cell_events, 3, n_pass=2, cross=_cross,
                           event_samples=2, event_reach=((0,), 1.0), reach_chord=True)


def test_reach_sample_without_event_reach_is_refused():
    import pytest
    with pytest.raises(ValueError, match="reach_sample needs event_reach"):
        make_taylor_solver(_sine_coeffs, 1, _wide_cell_events, 3, n_pass=2, cross=_cross,
                           event_samples=2, reach_sample=True)
