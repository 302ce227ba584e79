"""A shape's Taylor run through the breakpoints of its k(u) (models.shape_taylor.ThroughForms,
with partly_lit "continue", the default): across a singular point of the shadow table (both
sides tables, each bridged), across a lit / partly lit boundary of FAME built from bands (a
linear piece and a closed form fitted as a table), against the exact motion under a fixed Sun
and DOP853 in the Sun-line frame; each crossing located where u is the breakpoint; the bridges'
geometry and links; no bridge where a side has no kernel."""
import dataclasses
import math

import numpy as np
import pytest

import symtop_gen as st
from symtop_gen.models import shape_presets as SP
from symtop_gen.models import shape_taylor as STY
from symtop_gen.models.shape import from_spacecraft
from symtop_gen.propagators.taylor import taylor_order

P = 4.514e-6
SPIN = 2 * math.pi / st.FAME_SPIN_PERIOD
Z = np.array([0.0, 0.0, -1.0])
DAY = 86400.0
SPINNER = SP.spinner_with_flared_shield()
BANDS = from_spacecraft(st.FAME)
A = -5.0 / 13.0                       # a singular point of the spinner's shadow table


@dataclasses.dataclass
class _Built:
    """What a ThroughForms builder was asked for (in place of a TaylorForm)."""
    what: tuple
    on_event: dict = dataclasses.field(default_factory=dict)


def _builders():
    return (lambda o, w: lambda b, n: _Built(("linear", b, n)),
            lambda o, w: lambda tb, j, u, stops: _Built(("table", tb, j, u, stops)))


def _crossing_u(ex, crossings):
    tc = np.array([t for t, _ in crossings])
    return -np.cos(ex.state(tc)[1])


def test_taylor_crosses_a_singular_point_of_the_shadow_table_and_meets_the_exact_motion():
    """The spinner nutating across u = -5/13, where both pieces are shadow-table pieces: six
    hours, 45 crossings, against the exact motion (which has no breakpoints to cross)."""
    y0 = [0.0, math.acos(-A) + 5e-4, 0.0, 0.0, 0.0, SPIN]
    te = np.linspace(0.0, 6 * 3600.0, 241)
    ex = st.exact_motion(SPINNER, y0, Z, P)
    r = st.simulate(SPINNER, y0, te[-1], Z, P, t_eval=te, propagator=st.Taylor())
    d = st.simulate(SPINNER, y0, te[-1], Z, P, t_eval=te, propagator=st.DOP853(1e-13, 1e-15))
    assert r.status == 0 and r.method.startswith("taylor"), r.message
    assert "crossed a breakpoint of k(u)" in r.message
    assert len(r.crossings) == len(d.crossings) >= 40
    assert all(c == "breakpoint" for _, c in r.crossings)
    e = np.max(np.abs(r.y - ex.state(te)), axis=1)
    # measured 3.0e-14 / 1.1e-14 / 7.2e-12 rad; DOP853 at rtol 1e-13 misses by ~1e-10
    assert e[0] < 1e-12 and e[1] < 1e-12 and e[2] < 1e-10, e
    assert np.max(e[3:]) < 1e-15, e
    # each crossing where u = -5/13 on the exact motion (measured 5e-15), and at DOP853's
    # crossing times to its own error (measured 3e-5 s: 1e-10 rad at u' ~ 5e-6 /s)
    assert np.max(np.abs(_crossing_u(ex, r.crossings) - A)) < 1e-12
    assert np.max(np.abs(np.array([t for t, _ in r.crossings])
                         - np.array([t for t, _ in d.crossings]))) < 1e-3


def test_taylor_crosses_a_lit_boundary_of_a_shape_built_from_bands():
    """FAME from bands nutating across the shield's lit / partly lit breakpoint u = -cos(alpha):
    a piece where k is linear in u and a closed form fitted as a table.  Six hours against
    st.FAME's exact motion (fully and partly lit)."""
    y0 = [0.0, st.FAME.alpha - 0.002, 0.0, 0.0, 2e-5, SPIN]
    te = np.linspace(0.0, 6 * 3600.0, 241)
    ex = st.exact_motion(st.FAME, y0, Z, P)
    r = st.simulate(BANDS, y0, te[-1], Z, P, t_eval=te, propagator=st.Taylor())
    assert r.status == 0 and len(r.crossings) >= 40, r.message
    e = np.max(np.abs(r.y - ex.state(te)), axis=1)
    # measured 9.5e-15 / 6.0e-15 / 4.3e-14 rad (DOP853 at rtol 1e-13: 3.7e-11 / 1.8e-11 / 1e-11)
    assert e[0] < 1e-12 and e[1] < 1e-12 and e[2] < 1e-11, e
    # measured 5e-15
    assert np.max(np.abs(_crossing_u(ex, r.crossings) + math.cos(st.FAME.alpha))) < 1e-12


def test_a_shape_in_the_sun_line_frame_crosses_its_breakpoint_in_taylor():
    """FAME from bands at 85 deg on the circular Sun line: the Sun angle drifts to the shield's
    80 deg breakpoint after ~11 days and the run goes on through it (3 crossings in 30 days)."""
    y0 = [0.0, math.radians(85.0), 0.0, 0.0, 0.0, SPIN]
    env = st.SunLine(Z, P)
    te = np.linspace(0.0, 30 * DAY, 31)
    r = st.simulate(BANDS, y0, 30 * DAY, env, t_eval=te, propagator=st.Taylor(tol=1e-15))
    assert r.status == 0 and r.t[-1] == 30 * DAY, r.message
    assert len(r.crossings) >= 1 and "crossed a breakpoint of k(u)" in r.message
    d = st.simulate(BANDS, y0, 30 * DAY, env, t_eval=te, propagator=st.DOP853(1e-14, 1e-16))
    # measured 2.3e-11 / 2.5e-11 / 2.1e-10 rad: DOP853's own error (it steps over the kink)
    e = np.max(np.abs(r.y[:3] - d.y[:3]), axis=1)
    assert e[0] < 1e-9 and e[1] < 1e-9 and e[2] < 5e-9, e


def test_the_bridges_reach_over_the_table_stops_and_meet_k_there():
    """Each breakpoint of the spinner between two table pieces: the bridge halves meet at the
    breakpoint, reach past the table forms' stops on their side, carry a chord of the side's k
    that meets it to BRIDGE_MISS over the band, and link the forms as ThroughForms says."""
    blocks = SPINNER.piece_blocks()
    u0 = -math.cos(math.radians(60.0))
    make = STY.through_forms(SPINNER, blocks, Z, u0, *_builders())
    forms, start = make(taylor_order(1e-12), np.zeros(2))
    assert start == f"piece_{STY.start_piece(blocks, u0)}"
    pieces = forms.pieces
    kmax = max(abs(STY._piece_k(pieces[j][0], pieces[j][1], j, u)) for j in range(len(blocks))
               for u in np.linspace(blocks[j][0], blocks[j][1], 17) if pieces[j][0])
    n_bridged, widths = 0, set()
    for j in range(len(blocks) - 1):
        if not (forms.passable(j) and pieces[j][0] == pieces[j + 1][0] == "table"):
            continue
        n_bridged += 1
        a = blocks[j][1]
        for side in (0, 1):
            k = j + side
            rb = pieces[k][1][k][3][6:]
            width = rb[1] - rb[0]
            d = forms.bridge_width(j, side)
            widths.add(d)
            assert STY.BRIDGE_W <= d <= max(STY.BRIDGE_WIDTHS)
            stop = forms.table_stops(k)[1 - side]
            assert stop == 0.5 * d and stop > STY.TABLE_W_EPS
            u_stop = a - stop * width if side == 0 else a + stop * width
            far = forms.band_end(j, side)
            assert (far < u_stop < a) if side == 0 else (a < u_stop < far)
            lo, hi = min(far, a), max(far, a)
            assert STY.chord_miss(pieces[k][0], pieces[k][1], k, lo, hi) <= STY.BRIDGE_MISS * kmax
            block = STY._chord_block(pieces[k][0], pieces[k][1], k, lo, hi)
            for u in (far, a):
                assert abs(block[2] + block[3] * u - STY._piece_k(pieces[k][0], pieces[k][1],
                                                                   k, u)) < 1e-15 * kmax
            # the table form entered from this bridge starts at the band's far end
            entered = forms[f"piece_{k}_from_" + ("above" if side == 0 else "below")]
            assert entered.what[3] == far and entered.what[4] == forms.table_stops(k)
        # k is continuous at the breakpoint: the two sides' chords meet there
        kl = STY._piece_k("table", pieces[j][1], j, a)
        kh = STY._piece_k("table", pieces[j + 1][1], j + 1, a)
        assert abs(kl - kh) < 1e-12 * kmax, (j, kl, kh)
        # the links: a table piece enters its bridge silently, the crossing is at u = a
        assert forms._piece_on_event(j)["breakpoint_above"] == (f"bridge_{j}_below", None)
        assert forms.entry_above(j) == f"bridge_{j}_above"
    assert n_bridged >= 5
    # the widths follow each end's k: some bands are wider than others (measured 1e-8 .. 1e-6)
    assert len(widths) >= 2 and max(widths) >= 1e-8


def test_a_run_starting_inside_a_bridge_starts_on_it():
    """u0 within a bridge's band (a table's series cannot start there; here 1.9e-11 above
    u = -5/13): the run starts on the bridge, and meets the exact motion as the others
    (measured 5.0e-14 / 9.5e-15 / 8.2e-12 rad over an hour, 7 crossings)."""
    blocks = SPINNER.piece_blocks()
    j = next(i for i in range(len(blocks) - 1) if abs(blocks[i][1] - A) < 1e-15)
    make = STY.through_forms(SPINNER, blocks, Z, A + 1e-3, *_builders())
    forms, _ = make(20, np.zeros(2))
    u0 = 0.5 * (A + forms.band_end(j, 1))
    y0 = [0.0, math.acos(-u0), 0.0, 0.0, 2e-5, SPIN]
    make = STY.through_forms(SPINNER, blocks, Z, u0, *_builders())
    assert make(20, np.zeros(2))[1] == f"bridge_{j}_above"
    te = np.linspace(0.0, 3600.0, 61)
    r = st.simulate(SPINNER, y0, te[-1], Z, P, t_eval=te, propagator=st.Taylor())
    assert r.status == 0 and len(r.crossings) >= 5, r.message
    e = np.max(np.abs(r.y - st.exact_motion(SPINNER, y0, Z, P).state(te)), axis=1)
    assert e[0] < 1e-12 and e[1] < 1e-12 and e[2] < 1e-10, e


def test_no_bridge_where_a_side_has_no_kernel():
    """With p_hat off the Z axis the table pieces have no Taylor kernel: the spinner has no
    breakpoint to cross (the single form's stop stands), FAME from bands none between its
    linear piece and its partly lit one."""
    tilt = np.array([math.sin(0.3), 0.0, -math.cos(0.3)])
    blocks = SPINNER.piece_blocks()
    assert STY.through_forms(SPINNER, blocks, tilt, -0.5, None, None) is None
    bb = BANDS.piece_blocks()
    pieces = STY.taylor_pieces(BANDS, bb, tilt)
    assert [k for k, _ in pieces].count(None) >= 1
    forms = STY.ThroughForms(bb, pieces, None, None, 0, -0.9)
    for j in range(len(bb) - 1):
        assert forms.passable(j) == (pieces[j][0] is not None and pieces[j + 1][0] is not None)
