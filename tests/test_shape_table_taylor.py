"""The Taylor method on a piece of a shape's shadow table (generated/taylor_table.py, run by
models.shape_taylor cell to cell inside the compiled core): the kernel's first coefficients
against the fully lit kernel fed the table's value, runs against the exact motion (fixed Sun)
and DOP853 at tight tolerance (Sun-line frame), a nutation across cell edges, the stop a hair
before a piece's end, a turn a hair short of one, and the refusals.  The same kernels on a closed-form piece that is not
linear in u (a partly lit face), fitted as a table: FAME from bands against st.FAME's exact
partly lit motion."""
import math

import numpy as np
import pytest

import symtop_gen as st
from symtop_gen.generated import scaled_state as GX
from symtop_gen.generated import taylor_scaled as GT
from symtop_gen.generated import taylor_table as GTT
from symtop_gen.models import shape_presets as SP
from symtop_gen.models import shape_taylor as STY
from symtop_gen.models.shadow_table import table_value
from symtop_gen.models.shape import PIECE_BLOCK_HEAD

P = 4.514e-6
SPIN = 2 * math.pi / st.FAME_SPIN_PERIOD
Z = np.array([0.0, 0.0, -1.0])
DAY = 86400.0
SC = SP.spinner_with_flared_shield()
Y60 = [0.0, math.radians(60.0), 0.0, 0.0, 0.0, SPIN]      # k(u) from the shadow table


def _table_piece(u):
    blocks = SC.piece_blocks()
    j = STY.start_piece(blocks, u)
    assert blocks[j][3][5] < 0.0
    return blocks, j


def _zeta(block, u):
    rb = block[PIECE_BLOCK_HEAD:]
    m = rb[3]
    w = (u - rb[0]) * rb[2]
    return math.sqrt(w) * math.sqrt(2) * m if w <= 0.5 else 2 * m - math.sqrt(1 - w) * math.sqrt(2) * m


def test_the_table_kernel_is_the_fully_lit_kernel_with_the_tables_k():
    """Orders 0 and 1 (the state and its rate) of taylor_table_z, the cell loaded by
    load_cell, against taylor_scaled_z with k1 = 0, k0 = table_value(u): both halves of the
    piece, cells at random."""
    blocks, j = _table_piece(-0.5)
    lo, hi, _, block = blocks[j]
    rng = np.random.default_rng(11)
    w = np.array([1e-3, 5e-3])
    for u in np.concatenate([rng.uniform(lo + 1e-6, hi - 1e-6, 40), [lo + 1e-7, hi - 1e-7]]):
        th = math.acos(-u)                                      # u = p_Z cos(theta), p_Z = -1
        y = np.array([0.3, th, 0.1, 2e-6, 3e-5, SPIN])
        ys = np.empty(6)
        GX.from_plain(0.0, y, w, ys)
        form = STY.fixed_sun_table_form(SC, y, Z, P, blocks, j, 20, w)
        C1 = np.zeros((GTT.N_ROWS, 3))
        GTT.taylor_table_z(0.0, ys, form.params, 2, C1)
        k = table_value(u, block, PIECE_BLOCK_HEAD)
        p = np.concatenate([SC.inertia, Z, [P, 0.0, k], w])
        C2 = np.zeros((GT.N_ROWS, 3))
        GT.taylor_scaled_z(0.0, ys, p, 2, C2)
        scale = np.max(np.abs(C2[:6, 1]))
        # measured 2.2e-16 of the largest first coefficient
        # (order 2 differs: it holds dk/du, which the constant k0 has not)
        assert np.max(np.abs(C1[:6, :2] - C2[:6, :2])) <= 1e-14 * scale, u


def test_a_shadowed_shape_in_taylor_against_its_exact_motion():
    te = np.linspace(0.0, 30 * DAY, 31)
    r = st.simulate(SC, Y60, 30 * DAY, Z, P, t_eval=te, propagator=st.Taylor(tol=1e-15))
    assert r.status == 0 and r.method.startswith("taylor")
    ye = st.exact_motion(SC, Y60, Z, P).state(te)
    e = np.max(np.abs(r.y[:3] - ye[:3]), axis=1)
    # measured 3.6e-14, 3.5e-14, 1.1e-11 rad (DOP853 at rtol 1e-13: 2.9e-10, 2.6e-10, 8e-10)
    assert e[0] < 1e-12 and e[1] < 1e-12 and e[2] < 5e-11, e


def test_a_nutation_across_cell_edges_in_taylor_against_its_exact_motion():
    """theta' = 3e-4 rad/s at the start: the nutation spans several cells of the table, so the
    run moves cell to cell (pass-through events) twice a nutation."""
    y0 = [0.0, math.radians(60.0), 0.0, 0.0, 3e-4, SPIN]
    ex = st.exact_motion(SC, y0, Z, P)
    blocks, j = _table_piece(-0.5)
    zs = [_zeta(blocks[j][3], -math.cos(th)) for th in ex.turning_points]
    assert math.floor(max(zs)) - math.floor(min(zs)) >= 2, zs      # at least two cell edges
    te = np.linspace(0.0, 5 * DAY, 51)
    r = st.simulate(SC, y0, 5 * DAY, Z, P, t_eval=te, propagator=st.Taylor(tol=1e-15))
    assert r.status == 0, r.message
    e = np.max(np.abs(r.y[:3] - ex.state(te)[:3]), axis=1)
    assert np.max(e) < 1e-10, e


@pytest.mark.parametrize("orbit", ["circular", "kepler"])
def test_a_shadowed_shape_in_taylor_in_the_sun_line_frame_against_dop853(orbit):
    env = st.SunLine(Z, P, orbit=orbit)
    te = np.linspace(0.0, 30 * DAY, 31)
    r = st.simulate(SC, Y60, 30 * DAY, env, t_eval=te, propagator=st.Taylor(tol=1e-15))
    d = st.simulate(SC, Y60, 30 * DAY, env, t_eval=te, propagator=st.DOP853(1e-14, 1e-16))
    assert r.status == 0 and r.method.startswith("taylor") and f"sunline-{orbit}" in r.method
    # the frame turns: u sweeps from -0.502 to -0.462, across cells of the table
    blocks, j = _table_piece(-0.5)
    us = -np.cos(d.y[1])
    assert _zeta(blocks[j][3], us.max()) - _zeta(blocks[j][3], us.min()) > 2.0
    # measured 3e-11 (phi, theta) and 0.8e-10 / 2.2e-10 (psi): DOP853's own error
    e = np.max(np.abs(r.y[:3] - d.y[:3]), axis=1)
    assert e[0] < 1e-9 and e[1] < 1e-9 and e[2] < 5e-9, e


def test_taylor_with_partly_lit_stop_stops_just_before_the_end_of_a_table_piece():
    """Nutating across the piece's upper end u = 5/13 with partly_lit="stop": the run stops
    TABLE_W_EPS of the piece's width before it, where DOP853 crosses it."""
    lo, hi = _table_piece(-0.5)[0][_table_piece(-0.5)[1]][:2]
    y0 = [0.0, math.acos(-(hi - 2e-4)), 0.0, 0.0, -2e-4, SPIN]
    r = st.simulate(SC, y0, 3600.0, Z, P, propagator=st.Taylor(partly_lit="stop"))
    d = st.simulate(SC, y0, 3600.0, Z, P, propagator=st.DOP853(1e-13, 1e-15))
    assert r.status == 1 and r.stop_reason == "breakpoint_above", r.message
    assert d.crossings and d.crossings[0][1] == "breakpoint"
    u = -math.cos(r.y_final[1])
    assert 0.0 < hi - u <= 2 * STY.TABLE_W_EPS * (hi - lo)
    assert abs(r.t_final - d.crossings[0][0]) < 1e-4


def test_a_nutation_turning_a_hair_short_of_a_piece_end_keeps_its_accuracy():
    """Starting at rest 1e-8 of the piece's width below its upper end (P a hundred times the
    Sun's at 1 AU), the axis turns back there: the cell's sqrt is near its branch point, and its
    own radius limits the steps (the core's branch_near).  Three hours against DOP853 at rtol
    1e-14: 1.1e-13 rad measured; 1e-11 when only the state's coefficients limit the steps."""
    blocks, j = _table_piece(-0.5)
    lo, hi = blocks[j][:2]
    u0 = hi - 1e-8 * (hi - lo)
    y0 = [0.0, math.acos(-u0), 0.0, 0.0, 0.0, SPIN]
    te = np.linspace(0.0, 3 * 3600.0, 41)
    r = st.simulate(SC, y0, te[-1], Z, 100 * P, t_eval=te, propagator=st.Taylor(tol=1e-15))
    assert r.status == 0 and r.method.startswith("taylor"), r.message
    d = st.simulate(SC, y0, te[-1], Z, 100 * P, t_eval=te, propagator=st.DOP853(1e-14, 1e-17))
    assert np.max(np.abs(r.y[:3] - d.y[:3])) < 1e-12


def test_a_table_piece_with_p_hat_off_z_runs_in_the_pole_frame_as_dop853_does():
    """p_hat tilted off Z: the table kernels run in p_hat's pole frame (shape_taylor.PoleFrame)
    and the states map back; against DOP853 in the reference frame (the shape's rhs there)."""
    tilt = np.array([math.sin(0.3), 0.0, -math.cos(0.3)])
    te = np.linspace(0.0, 3600.0, 13)
    r = st.simulate(SC, Y60, te[-1], tilt, P, t_eval=te, propagator=st.Taylor())
    d = st.simulate(SC, Y60, te[-1], tilt, P, t_eval=te, propagator=st.DOP853(1e-13, 1e-15))
    assert r.status == d.status == 0 and r.method.startswith("taylor"), r.message
    assert np.max(np.abs(r.y[:3] - d.y[:3])) < 1e-10
    assert np.max(np.abs(r.y[3:] - d.y[3:])) < 1e-13


def test_a_closed_form_piece_fitted_as_a_table_meets_its_closed_form():
    """FAME from bands at 85 deg, the shield partly lit: the piece's runtime form against the
    closed form k_piece, then the run against st.FAME's exact partly lit motion."""
    from symtop_gen.models.shape import from_spacecraft, k_piece
    bands = from_spacecraft(st.FAME)
    u0 = -math.cos(math.radians(85.0))
    blocks = bands.piece_blocks()
    j = STY.start_piece(blocks, u0)
    lo, hi, poly, block = blocks[j]
    assert not poly and block[5] > 0.0                   # a partly lit face there
    fitted, acc = STY.closed_form_table_block(bands, blocks, j)
    assert acc < 1e-13                                   # measured 1.8e-14 of max|k|
    us = np.linspace(lo, hi, 201)[1:-1]
    kc = np.array([k_piece(u, block, 0) for u in us])
    kt = np.array([table_value(u, fitted, PIECE_BLOCK_HEAD) for u in us])
    assert np.max(np.abs(kt - kc)) <= 1e-13 * np.max(np.abs(kc))
    y0 = [0.0, math.radians(85.0), 0.0, 0.0, 0.0, SPIN]
    te = np.linspace(0.0, 30 * DAY, 31)
    r = st.simulate(bands, y0, 30 * DAY, Z, P, t_eval=te, propagator=st.Taylor(tol=1e-15))
    assert r.status == 0 and r.method.startswith("taylor"), r.message
    e = np.max(np.abs(r.y[:3] - st.exact_motion(st.FAME, y0, Z, P).state(te)[:3]), axis=1)
    # measured 2.0e-14, 6.7e-16, 1.8e-12 rad
    assert e[0] < 1e-12 and e[1] < 1e-12 and e[2] < 5e-11, e


def test_a_partly_lit_shape_in_the_sun_line_frame_with_partly_lit_stop_runs_to_its_breakpoint():
    """FAME from bands at 85 deg on the circular Sun line: the Sun angle drifts to the shield's
    80 deg breakpoint after ~11 days; with partly_lit="stop" the Taylor run stops there and
    agrees with DOP853 (which runs through) until then."""
    from symtop_gen.models.shape import from_spacecraft
    bands = from_spacecraft(st.FAME)
    y0 = [0.0, math.radians(85.0), 0.0, 0.0, 0.0, SPIN]
    env = st.SunLine(Z, P)
    te = np.linspace(0.0, 30 * DAY, 31)
    r = st.simulate(bands, y0, 30 * DAY, env, t_eval=te,
                    propagator=st.Taylor(tol=1e-15, partly_lit="stop"))
    assert r.status == 1 and r.stop_reason == "breakpoint_below", r.message
    assert abs(math.cos(r.y_final[1]) - math.cos(st.FAME.alpha)) < 1e-11
    d = st.simulate(bands, y0, 30 * DAY, env, t_eval=te, propagator=st.DOP853(1e-14, 1e-16))
    n = r.y.shape[1]
    assert n >= 10
    # measured 5e-12 rad (phi, theta), 2.7e-11 (psi)
    assert np.max(np.abs(r.y[:3] - d.y[:3, :n])) < 1e-9


# the lowest unrolled order only: every order is written by the same generator, and each
# compiles for about 20 s (numba 0.68; the runtime does not use them before it)
@pytest.mark.skipif(not __import__("symtop_gen.propagators.taylor", fromlist=["x"]).USE_UNROLLED,
                    reason="numba before 0.68: the unrolled kernels are not used (they compile "
                    "about ten times slower)")
@pytest.mark.parametrize("orbit", ["kepler", "circular"])
def test_the_unrolled_sunline_table_kernel_is_the_looped_one_and_a_run_picks_it(orbit):
    """Both orbits' table kernels integrate the body rate (state v, theta, u, Omega_x,
    Omega_y, nu; on the circular orbit nu' = n and the orbit's series constants)."""
    from symtop_gen.propagators.taylor import taylor_order
    name = f"taylor_table_sunline_{orbit}_z"
    order = min(GTT.UNROLLED[name])
    tol = next(10.0 ** -k for k in range(8, 20) if taylor_order(10.0 ** -k) == order)
    env = st.SunLine(Z, P, orbit=orbit)
    blocks, j = _table_piece(-0.5)
    from symtop_gen.models.sunline import orbit_vector
    orb = orbit_vector(env.orbit, env.eccentricity, env.mean_anomaly0, env.year)
    w = np.array([1e-7, SPIN])
    tf = STY.sunline_table_form(SC, Y60, env.p_hat, env.P, orb, blocks, j, w, order)
    assert tf.kernel is getattr(GTT, f"{name}_{order}")
    assert STY.sunline_table_form(SC, Y60, env.p_hat, env.P, orb, blocks, j, w,
                                  order + 100).kernel is getattr(GTT, name)
    rng = np.random.default_rng(3)
    for _ in range(3):
        y = np.asarray(tf.y0, dtype=np.float64) + np.array(
            [rng.normal(), 1e-3 * rng.normal(), rng.normal(), 1e-5 * rng.normal(),
             1e-5 * rng.normal(), rng.normal()])
        t = rng.uniform(0.0, 30 * DAY)
        a = np.full((GTT.N_ROWS, order + 1), np.nan)
        b = np.full((GTT.N_ROWS, order + 1), np.nan)
        getattr(GTT, name)(t, y, tf.params, order, a)
        getattr(GTT, f"{name}_{order}")(t, y, tf.params, order, b)
        # the state's coefficients 0..order, and the sqrt row's 0..order - 1 (the branch limit
        # reads them)
        np.testing.assert_allclose(b[:6], a[:6], rtol=1e-12, atol=1e-300)
        for r in GTT.BRANCH_ROWS[name]:
            np.testing.assert_allclose(b[r, :order], a[r, :order], rtol=1e-12, atol=1e-300)
    # and a run at that order (tol 1e-12 Kepler, 1e-11 circular) against DOP853 at tight
    # tolerance (measured on the circular orbit 6.4e-11 / 2.5e-11 / 1.4e-10 rad: DOP853's own)
    te = np.linspace(0.0, 30 * DAY, 31)
    r = st.simulate(SC, Y60, 30 * DAY, env, t_eval=te, propagator=st.Taylor(tol=tol))
    d = st.simulate(SC, Y60, 30 * DAY, env, t_eval=te, propagator=st.DOP853(1e-14, 1e-16))
    assert r.status == 0, r.message
    e = np.max(np.abs(r.y[:3] - d.y[:3]), axis=1)
    assert e[0] < 1e-9 and e[1] < 1e-9 and e[2] < 1e-8, e
