"""The Taylor method for an axisymmetric shape on a piece of u_range where its k(u) is linear,
on a piece of its shadow table, or on a closed-form piece fitted as one.

No physics here.  Between two breakpoints where every exposed face is fully lit or dark and
none is a cylinder, the shape's k(u) is a0 + a1 u (the sum of the faces' generated fully lit
polynomials, derive/band_torque.py; ``AxisymmetricSpacecraft.piece_blocks`` marks such a piece
``polynomial``).  That is the memo's fully lit torque form K = P (k1 u + k0) (z_hat x p_hat_body)
with k1 = a1, k0 = a0 (memo eqs. 47 + 49 written in u = z_hat . p_hat_body), whose Taylor
recurrences are generated already: generated/taylor_scaled.py under a fixed Sun and
generated/taylor_sunline.py in the Sun-line frame (derive/taylor.py, derive/taylor_sunline.py),
on the detrended state.  So a shape's run on such a piece is that kernel with the piece's
(k1, k0), and its events stop the run where u leaves the piece (``breakpoint_below`` /
``breakpoint_above``, or the ends of the shape's range) or |sin theta| falls to THETA_MIN.

Parameters: the kernel's own (p[:n]), then (u_lo, u_hi) of the piece (an end at -1 or 1 is
never an event).

On a piece of the shadow table (p_hat along Z) the kernels are generated/taylor_table.py's
(derive/taylor_table.py: the same equations with the coefficient P k(u), k one cell's
polynomial of the table's runtime form); the run goes from cell to cell inside the compiled
core (the cell edges are pass-through events, ``table_cross`` loads the next cell) and stops
TABLE_W_EPS of the piece's width before the piece's ends (see the comment above
``TABLE_EVENT_PASS``).  The events are margins in u, so a step whose theta polynomial cannot
bring any of them to zero is checked at its end only (the core's event_reach), and so is a
step whose theta polynomial departs from its chord between the step's ends by too little to
bring the smaller of their margins to zero (the core's reach_chord: every margin is monotone
in theta on (0, pi), |sin theta| concave there, so on the chord none is lower than at the
nearer end); any other step is checked at TABLE_EVENT_SAMPLES points (the core's
reach_sample): an excursion past a cell's edge and back between two of them (near a turning
point of the nutation) runs on the cell's polynomial a little beyond its cell.  There it still meets k: the
cells interpolate an analytic function, and one cell's polynomial a tenth of a cell beyond its
edge meets its neighbour's to 1.5e-13 of max|k| (8e-15 at a hundredth; the spinner's table,
measured), the table's own accuracy against the direct integral.  Nothing runs beyond a piece:
its ends are events of every cell.  The sqrt row of the kernels limits a step only near its
zero (the core's branch_near), i.e. near the piece's ends.

A closed-form piece that is not linear in u (a partly lit face, a lit cylinder) runs the same
kernels on its closed form fitted as the shadow table is (``closed_form_table_block``).
"""
import math
import weakref

import numba
import numpy as np

from symtop_gen.generated import band_torque as GBT
from symtop_gen.generated import scaled_state as GX
from symtop_gen.generated import taylor_scaled as GT
from symtop_gen.models.shape import PIECE_BLOCK_HEAD, k_piece
from symtop_gen.models.shadow_table import CELL_TERMS as ST_CELL_TERMS
from symtop_gen.models.shadow_table import RUNTIME_HEAD as ST_RUNTIME_HEAD
from symtop_gen.models.shield import EVENT_REACH_Z
from symtop_gen.models.spacecraft import THETA_MIN
from symtop_gen.models.system import TaylorForm

N_FIXED = 10        # taylor_scaled's parameters: I_xy, I_z, p_X, p_Y, p_Z, P, k1, k0, W_phi, W_psi


@numba.njit(cache=True)
def _piece_margins(u, lo, hi, out):
    out[0] = u - lo if lo > -1.0 else 1.0
    out[1] = hi - u if hi < 1.0 else 1.0


@numba.njit(cache=True)
def piece_events(t, y, p, out):
    """Events on the detrended state (v, theta, ...) with phi = v + W_phi t: u = z_hat .
    p_hat_body (generated axis_cosine, memo eq. 37) against the piece's ends p[-2:], and
    |sin theta| - THETA_MIN.  p[8] is W_phi, p[2:5] p_hat."""
    a = np.empty(2)
    a[0] = y[0] + p[8] * t
    a[1] = y[1]
    n = p.size
    _piece_margins(GBT.axis_cosine(a, p[2:5]), p[n - 2], p[n - 1], out)
    out[2] = abs(math.sin(y[1])) - THETA_MIN


@numba.njit(cache=True)
def piece_events_z(t, y, p, out):
    """piece_events for p_hat along Z (generated axis_cosine_z: u = p_Z cos theta)."""
    n = p.size
    _piece_margins(GBT.axis_cosine_z(y, p[2:5]), p[n - 2], p[n - 1], out)
    out[2] = abs(math.sin(y[1])) - THETA_MIN


def event_names(blocks, j):
    last = len(blocks) - 1
    return ("sun_angle_below_range" if j == 0 else "breakpoint_below",
            "sun_angle_above_range" if j == last else "breakpoint_above", "theta_singular")


def no_kernel_reason(sc, blocks, j, p_hat, u0):
    """Why the shape has no Taylor form from u0 on piece j of ``blocks`` (piece_blocks): in
    words, for the propagator's refusal."""
    lo, hi, _, block = blocks[j]
    where = (f"u = z_hat . p_hat_body = {u0:.6g} at y0 is on the piece [{lo:.6g}, {hi:.6g}] of "
             "the shape's k(u), where ")
    if block[5] < 0.0:
        return where + table_start_ok(sc, blocks, j, p_hat, u0)
    what = ("a face is partly lit there" if block[5] > 0.0
            else "a lit cylinder adds a sqrt(1 - u^2) term to k")
    if not p_hat[0] == p_hat[1] == 0.0:
        return (where + f"{what}; the Taylor kernels for such a piece (its closed form fitted "
                "as a table) take p_hat along the Z axis only")
    return (where + f"{what}, and its closed form did not fit as a table in one piece (the "
            "Taylor kernels run a piece where k is linear in u, or a table's)")


class PoleFrame:
    """A fixed-Sun shape's Taylor run in p_hat's pole frame (beyond the memo), for p_hat off the
    reference Z axis: the table kernels take p_hat along Z, and the torque depends on p_hat in
    body components only, so the motion in the frame whose Z axis is p_hat (R_pole = R_ref M^T,
    M p_hat = e_z: pole_frame.rotation_to_pole) is the same motion with p_hat = +Z.  The forms
    run there from ``y0`` (the pole-frame start, pole_frame.state_to_pole), their mean rates
    ``mean_rates()`` those of that state, and ``wrap(form)`` makes a form's to_plain map back to
    the reference frame (pole_frame.to_reference_columns: phi and psi on the continuous branch
    of the reference start).  The branch needs the nutation band, from the exact motion's
    turning points (the motion is integrable with p_hat fixed); built on first use, ValueError
    (naming y0 / p_hat) where it does not exist: the band reaches the reference Z axis, or the
    exact motion cannot be built."""

    P_HAT = np.array([0.0, 0.0, 1.0])

    def __init__(self, sc, y0, p_hat, P):
        from symtop_gen.models.pole_frame import rotation_to_pole, state_to_pole
        self.sc, self.y_ref, self.p_hat, self.P = sc, np.asarray(y0, dtype=np.float64), p_hat, P
        self.M, _ = rotation_to_pole(p_hat)
        self.y0 = state_to_pole(self.y_ref, self.M)
        self._branch = None

    def branch(self):
        if self._branch is None:
            from symtop_gen.models.exact import exact_motion
            from symtop_gen.models.pole_frame import branch_table
            try:
                band = exact_motion(self.sc, self.y_ref, self.p_hat, self.P).turning_points
                self._branch = branch_table(self.M, band, self.y0[:3],
                                            (self.y_ref[0], self.y_ref[2]))
            except ValueError as e:
                raise ValueError(
                    "st.Taylor() on a shape with p_hat off the Z axis runs in p_hat's pole "
                    "frame, and reports phi and psi on the branch that the nutation band "
                    f"allows (from the exact motion's turning points); here: {e}") from e
        return self._branch

    def mean_rates(self):
        return fixed_sun_mean_rates(self.sc, self.y0, self.P_HAT, self.P)

    def wrap(self, form):
        import dataclasses

        from symtop_gen.models.pole_frame import to_plain_in_reference
        return dataclasses.replace(
            form, to_plain=to_plain_in_reference(form.to_plain, self.M, self.branch()))


def needs_pole_frame(blocks, p_hat):
    """True when a fixed-Sun Taylor run of the shape goes to p_hat's pole frame (PoleFrame):
    p_hat off the Z axis and a piece of k(u) that is not linear in u (its kernels, the table's,
    take p_hat along Z; the linear pieces' take any p_hat)."""
    return not p_hat[0] == p_hat[1] == 0.0 and not all(poly for _, _, poly, _ in blocks)


def start_piece(blocks, u0):
    j = 0
    while j < len(blocks) - 1 and u0 > blocks[j][1]:
        j += 1
    return j


def fixed_sun_mean_rates(sc, y0, p_hat, P):
    """(W_phi, W_psi), rad/s: memo eq. (57) for the shape (design.shape_precession_rate) at y0
    when P > 0 and psi' != 0, else y0's phi'; W_psi from the axial integral (memo eq. 20,
    generated spin_mean_rate)."""
    from symtop_gen.design import shape_precession_rate
    from symtop_gen.generated import invariants as GI
    w_phi = float(y0[3])
    if P > 0.0 and y0[5] != 0.0:
        w_phi = shape_precession_rate(sc, y0[1], y0[5], p_hat, P, phi=y0[0])
    inv = np.empty(6)
    GI.invariants(np.asarray(y0, dtype=np.float64), sc.inertia, inv)
    return w_phi, float(GX.spin_mean_rate(float(y0[1]), float(inv[0]), w_phi))


def fixed_sun_taylor_form(sc, y0, p_hat, P, block, names, order, w):
    """The Taylor form of the shape's piece ``block`` (piece_blocks, polynomial) under a fixed
    Sun: generated taylor_scaled (taylor_scaled_z for p_hat along Z) with k1 = a1, k0 = a0."""
    from symtop_gen.generated import taylor_unrolled as GU
    from symtop_gen.models.scaled import _to_plain_columns
    w = np.asarray(w, dtype=np.float64)
    lo, hi, a0, a1 = (float(v) for v in block[:4])
    p = np.concatenate([sc.inertia, p_hat, [P, a1, a0], w, [lo, hi]])
    ys0 = np.empty(6)
    GX.from_plain(0.0, np.asarray(y0, dtype=np.float64), w, ys0)
    z = p_hat[0] == p_hat[1] == 0.0
    name = "taylor_scaled_z" if z else "taylor_scaled"
    kernel = (getattr(GU, f"{name}_{order}") if order in GU.UNROLLED.get(name, ())
              else getattr(GT, name))
    return TaylorForm(kernel, GT.N_ROWS, piece_events_z if z else piece_events, names, p, ys0,
                      w, _to_plain_columns(w), event_reach=EVENT_REACH_Z if z else ())


def sunline_taylor_form(sc, y0, p_hat, P, orb, block, names, w, order=None, body=False):
    """The Taylor form of the shape's piece ``block`` (piece_blocks, polynomial) in the
    Sun-line frame: generated taylor_sunline (circular or Kepler orbit, _z for p_hat along Z)
    with k1 = a1, k0 = a0, on the state of models.sunline.taylor_form (psi' from the constant
    axial body rate, the true anomaly a state on the Kepler orbit).  ``body``: on the circular
    orbit too the Kepler kernels (at e_orb = 0) on the body-rate state of the table kernels
    (body_rate_start), so that a run through the breakpoints keeps one state."""
    from symtop_gen.generated import sunline as GL
    from symtop_gen.generated import taylor_sunline as GTS
    from symtop_gen.models.sunline import N_TP, _plain_columns, kernel_start, taylor_kernel
    w = np.asarray(w, dtype=np.float64)
    y0 = np.asarray(y0, dtype=np.float64)
    lo, hi, a0, a1 = (float(v) for v in block[:4])
    s0, inv = np.empty(5), np.empty(6)
    GL.orbit_state(0.0, orb, s0)
    GL.invariants_sunline(y0, sc.inertia, s0[2], inv)
    p = np.concatenate([sc.inertia, p_hat, [P, a1, a0], w, orb[:2], [inv[0]], [lo, hi]])
    kepler = orb[1] != 0.0 or body
    ys0 = body_rate_start(y0, w, p, orb) if kepler else kernel_start(y0, w, p, orb)
    z = p_hat[0] == p_hat[1] == 0.0
    name = "taylor_sunline_" + ("kepler" if kepler else "circular") + ("_z" if z else "")
    to_plain = _plain_columns(GTS.to_plain_kepler if kepler else GTS.to_plain_circular, p[:N_TP])
    return TaylorForm(taylor_kernel(name, order), GTS.N_ROWS,
                      piece_events_z if z else piece_events,
                      names, p, ys0, w, to_plain, rate_rows=(3, 4),
                      event_reach=EVENT_REACH_Z if z else ())


# ---------------------------------------------------------------- a piece of the shadow table
# The runtime form of a table piece (models.shadow_table.runtime_block) is cut into 2 m cells,
# numbered c = 0 .. 2 m - 1 in increasing u: zeta = sqrt(w) sqrt(2) m on the lower half and
# 2 m - sqrt(1 - w) sqrt(2) m on the upper (w = (u - a)/(b - a)), cell c = [c, c + 1] in zeta.
# On a cell, generated/taylor_table.py's kernels take k as the cell's polynomial (its TABLE_SLOTS:
# lambda_1, lambda_0, alpha, gamma, c_0 .. c_7).  Parameters: the kernel's own (the slots
# last), then (c, lower end is an event, upper end is an event), the runtime block, and at the
# very end the TABLE_THRESHOLDS thresholds in u of the events' margins (load_cell) and the
# offset o of c.  The cell edges are pass-through events (the Taylor core moves to
# the next cell, table_cross, and goes on); the piece's ends stop the run TABLE_W_EPS of the
# piece's width short of the end, where the square root's branch point is (k has its
# (u - a)^(1/2) and (u - a)^(3/2) terms there): the kernels' sqrt row limits the steps by its
# radius of convergence, so the end itself would only be approached.
TABLE_EVENT_PASS = ("cell_below", "cell_above")
#: floats before the last parameter: the current cell's edges in u and the piece's stops in u
#: (load_cell), so that the events compare u with them and compute nothing else
TABLE_THRESHOLDS = 4
#: the events are evaluated at this many points (its end included) of each step that their
#: reach bound does not certify (EVENT_REACH_Z: every event is a margin in u; a step that cannot
#: bring any to zero is checked at its end only): an excursion past a cell's edge and back that
#: escapes them is a quarter as deep as one between step ends
TABLE_EVENT_SAMPLES = 2
#: the run stops this far (in w, of the piece's width) before a piece's end
TABLE_W_EPS = 1e-12
_SQRT2 = math.sqrt(2.0)


@numba.njit(cache=True)
def table_edge_u(c, p, ob):
    """u at zeta = c (0 <= c <= 2 m, an edge of the cells) on the runtime block at p[ob]:
    w = (c / (sqrt 2 m))^2 on the lower half, 1 - ((2 m - c) / (sqrt 2 m))^2 on the upper (both
    1/2 at c = m), u = a + (b - a) w.  No square root: the events compare u itself with it."""
    m = p[ob + 3]
    if c <= m:
        s = c / (_SQRT2 * m)
        w = s * s
    else:
        s = (2.0 * m - c) / (_SQRT2 * m)
        w = 1.0 - s * s
    return p[ob] + (p[ob + 1] - p[ob]) * w


@numba.njit(cache=True)
def load_cell(p, o):
    """Write cell p[o]'s (lambda_1, lambda_0, alpha, gamma, c_0 .. c_7) into the kernel's
    TABLE_SLOTS, the 12 floats before p[o], and the thresholds in u of table_events_z's four
    margins into the TABLE_THRESHOLDS floats before the last (module comment above): the
    cell's edges (table_edge_u; -2 / 2, below / above any u, where the cell is the piece's
    first / last) and the stops p[o + 1] / p[o + 2] of the piece's width inside its ends (-2 /
    2 where the stop is 0: that end is no event)."""
    ob = o + 3
    c = int(p[o])
    m = int(p[ob + 3])
    s = o - 12
    inv = p[ob + 2]
    if c < m:                            # lower half: s = sqrt(w), cell j = c
        half, j = 0, c
        p[s], p[s + 1] = inv, -p[ob] * inv
    else:                                # upper half: s = sqrt(1 - w), cell j from s = 0 up
        half, j = 1, 2 * m - 1 - c
        p[s], p[s + 1] = -inv, 1.0 + p[ob] * inv
    p[s + 2] = 2.0 * _SQRT2 * m
    p[s + 3] = -(2.0 * j + 1.0)
    b = ob + ST_RUNTIME_HEAD + (half * m + j) * ST_CELL_TERMS
    for i in range(ST_CELL_TERMS):
        p[s + 4 + i] = p[b + i]
    n = p.size
    lo, hi = p[ob], p[ob + 1]
    p[n - 5] = table_edge_u(float(c), p, ob) if c > 0 else -2.0
    p[n - 4] = table_edge_u(float(c + 1), p, ob) if c < 2 * m - 1 else 2.0
    p[n - 3] = lo + p[o + 1] * (hi - lo) if p[o + 1] > 0.0 else -2.0
    p[n - 2] = hi - p[o + 2] * (hi - lo) if p[o + 2] > 0.0 else 2.0


@numba.njit(cache=True)
def table_events_z(t, y, p, out):
    """Events of a table piece, p_hat along Z (u = p_Z cos theta, theta = y[1] in every
    kernel's state), each a margin in u (|d/dtheta| <= 1, so the core certifies a step that
    cannot reach one: EVENT_REACH_Z) against its threshold, which load_cell writes when the run
    enters the cell: the current cell's edges (pass-through), the piece's ends p[o + 1] /
    p[o + 2] of its width short of them (TABLE_W_EPS, or half a bridge's width where the run
    goes on across the end; 0: the end is no event), |sin theta| - THETA_MIN."""
    n = p.size
    u = p[4] * math.cos(y[1])
    out[0] = u - p[n - 5]
    out[1] = p[n - 4] - u
    out[2] = u - p[n - 3]
    out[3] = p[n - 2] - u
    out[4] = abs(math.sin(y[1])) - THETA_MIN


@numba.njit(cache=True)
def table_cross(k, t, y, p):
    """At a cell edge (event k = 0: the lower, 1: the upper) move to the next cell."""
    o = int(p[p.size - 1])
    p[o] += -1.0 if k == 0 else 1.0
    load_cell(p, o)


def _table_params(head, block, u0, stops=(TABLE_W_EPS, TABLE_W_EPS)):
    """The parameter vector of a table form: head (the kernel's own, TABLE_SLOTS not yet
    included), the slots, (c, lower stop, upper stop), the runtime block, o; the stops are how
    far (in w) short of the piece's ends the run stops (``stops``; 0 at an end -1 or 1: no
    event there); None when u0 is within TABLE_W_EPS of the piece's end (no Taylor start
    there)."""
    rb = np.asarray(block[PIECE_BLOCK_HEAD:], dtype=np.float64)
    a, inv, m = float(rb[0]), float(rb[2]), int(rb[3])
    w = (u0 - a) * inv
    if not TABLE_W_EPS < w < 1.0 - TABLE_W_EPS:
        return None
    z = math.sqrt(w) * _SQRT2 * m if w <= 0.5 else 2 * m - math.sqrt(1.0 - w) * _SQRT2 * m
    c = min(max(int(z), 0), 2 * m - 1)
    # the cell whose edges (table_edge_u, as the events compute them) hold u0: z's round-off
    # could otherwise start the run just outside its cell, where the edge event would never
    # fall through zero
    while c > 0 and u0 < table_edge_u(float(c), rb, 0):
        c -= 1
    while c < 2 * m - 1 and u0 > table_edge_u(float(c + 1), rb, 0):
        c += 1
    o = len(head) + 12
    p = np.concatenate([head, np.zeros(12), [float(c), stops[0] * float(block[0] > -1.0),
                                             stops[1] * float(block[1] < 1.0)], rb,
                        np.zeros(TABLE_THRESHOLDS), [float(o)]])
    load_cell(p, o)
    return p


def table_event_names(blocks, j):
    return TABLE_EVENT_PASS + event_names(blocks, j)[:2] + ("theta_singular",)


def fixed_sun_table_form(sc, y0, p_hat, P, blocks, j, order, w, u_start=None,
                         stops=(TABLE_W_EPS, TABLE_W_EPS)):
    """The Taylor form of the shape's table piece j (piece_blocks) under a fixed Sun along Z:
    generated taylor_table_z with the cell's polynomial, cell to cell inside the run, starting
    on the cell of u_start (default: u at y0), stopping ``stops`` (in w) short of the ends."""
    from symtop_gen.generated import taylor_table as GTT
    from symtop_gen.models.scaled import _to_plain_columns
    w = np.asarray(w, dtype=np.float64)
    y0 = np.asarray(y0, dtype=np.float64)
    head = np.concatenate([sc.inertia, p_hat, [P, 0.0, 0.0], w])
    p = _table_params(head, blocks[j][3], float(p_hat[2] * math.cos(y0[1])) if u_start is None
                      else u_start, stops)
    ys0 = np.empty(6)
    GX.from_plain(0.0, y0, w, ys0)
    return TaylorForm(GTT.taylor_table_z, GTT.N_ROWS, table_events_z,
                      table_event_names(blocks, j), p, ys0, w, _to_plain_columns(w),
                      branch_rows=GTT.BRANCH_ROWS["taylor_table_z"], n_pass=2,
                      cross=table_cross, event_samples=TABLE_EVENT_SAMPLES, branch_near=True,
                      event_reach=EVENT_REACH_Z, reach_sample=True, reach_chord=True)


def table_kernel(name, order=None):
    """Generated taylor_table's kernel ``name``, or its unrolled form at ``order`` where one is
    generated (UNROLLED) and numba compiles it in good time (propagators.taylor's
    USE_UNROLLED)."""
    from symtop_gen.generated import taylor_table as GTT
    from symtop_gen.propagators.taylor import USE_UNROLLED
    if USE_UNROLLED and order in GTT.UNROLLED.get(name, ()):
        return getattr(GTT, f"{name}_{order}")
    return getattr(GTT, name)


def body_rate_start(y0, w, p, orb):
    """The body-rate state (v, theta, u, Omega_x, Omega_y, nu) of the plain y0 at t = 0 on
    either orbit (models.sunline.kernel_start's Kepler state; nu = 0 on the circular orbit)."""
    from symtop_gen.generated import taylor_sunline as GTS
    from symtop_gen.models.sunline import N_TP, kernel_start
    if orb[1] != 0.0:
        return kernel_start(y0, w, p, orb)
    ys0 = np.empty(6)
    GTS.from_plain_kepler(0.0, y0, p[:N_TP], 0.0, ys0)
    return ys0


def sunline_table_form(sc, y0, p_hat, P, orb, blocks, j, w, order=None, u_start=None,
                       stops=(TABLE_W_EPS, TABLE_W_EPS)):
    """The Taylor form of the shape's table piece j in the Sun-line frame, p_hat along its Z
    axis: generated taylor_table_sunline_circular_z / _kepler_z (unrolled at ``order`` where
    generated: table_kernel), cell to cell inside the run, starting on the cell of u_start
    (default: u at y0), stopping ``stops`` (in w) short of the ends.  On both orbits the state
    is the Kepler kernels' of models.sunline.taylor_form, (v, theta, u, Omega_x, Omega_y, nu)
    with the inertial body rate (derive/taylor_table.py says why); on the circular orbit nu
    starts at 0 (only the orbit's rates read it, and they are constant there)."""
    from symtop_gen.generated import sunline as GL
    from symtop_gen.generated import taylor_sunline as GTS
    from symtop_gen.generated import taylor_table as GTT
    from symtop_gen.models.sunline import N_TP, _plain_columns
    w = np.asarray(w, dtype=np.float64)
    y0 = np.asarray(y0, dtype=np.float64)
    s0, inv = np.empty(5), np.empty(6)
    GL.orbit_state(0.0, orb, s0)
    GL.invariants_sunline(y0, sc.inertia, s0[2], inv)
    head = np.concatenate([sc.inertia, p_hat, [P, 0.0, 0.0], w, orb[:2], [inv[0]]])
    p = _table_params(head, blocks[j][3], float(p_hat[2] * math.cos(y0[1])) if u_start is None
                      else u_start, stops)
    kepler = orb[1] != 0.0
    ys0 = body_rate_start(y0, w, p, orb)
    name = "taylor_table_sunline_" + ("kepler_z" if kepler else "circular_z")
    to_plain = _plain_columns(GTS.to_plain_kepler, p[:N_TP])
    return TaylorForm(table_kernel(name, order), GTT.N_ROWS, table_events_z,
                      table_event_names(blocks, j), p, ys0, w, to_plain, rate_rows=(3, 4),
                      branch_rows=GTT.BRANCH_ROWS[name], n_pass=2, cross=table_cross,
                      event_samples=TABLE_EVENT_SAMPLES, branch_near=True,
                      event_reach=EVENT_REACH_Z, reach_sample=True, reach_chord=True)


def table_start_ok(sc, blocks, j, p_hat, u0):
    """None when a table form can start at u0 on piece j, else why not (in words)."""
    if not p_hat[0] == p_hat[1] == 0.0:
        return ("k(u) there is the shadow table, whose Taylor kernels take p_hat along the Z "
                "axis only")
    rb = blocks[j][3][PIECE_BLOCK_HEAD:]
    w = (u0 - rb[0]) * rb[2]
    if not TABLE_W_EPS < w < 1.0 - TABLE_W_EPS:
        return (f"u = {u0:.17g} at y0 is within {TABLE_W_EPS:g} of the piece's width of its "
                "end, a singular point of the shadow table")
    return None


# -------------------------------------------- a closed-form piece that is not linear in u
# A piece with a partly lit face (or a lit cylinder) has k(u) in closed form (generated
# face_k_partial, derive/band_torque.py) but not a polynomial: its Taylor form runs the same
# table-cell kernels on a runtime form of that closed form, fitted when the run is made as the
# shadow table is (models.shadow_table.fit_pieces with the closed form for the direct
# integral: a Chebyshev series in t, u = a + (b - a) sin^2(pi t / 2), to TOL max|k|, then the
# cells of runtime_block to RUNTIME_TOL); its largest miss at the check points is kept.


@numba.njit(cache=True)
def _k_piece_many(us, block):
    """k_piece at each u of us on the piece's block (the closed forms, P = 1)."""
    out = np.empty(us.shape[0])
    for i in range(us.shape[0]):
        out[i] = k_piece(us[i], block, 0)
    return out


def closed_form_table_block(sc, blocks, j):
    """(block, accuracy) of piece j (piece_blocks; a closed-form piece not linear in u): a
    block of the shadow table's layout (u_lo, u_hi, 0, 0, 0, -1, runtime block) holding the
    piece's closed-form k as a runtime form, and its largest miss against the closed form, of
    max|k| on the piece; None when the piece's series needs splitting (then it has no Taylor
    form).  Kept on the spacecraft: each piece is fitted once."""
    from symtop_gen.models import shadow_table as ST
    memo = sc.__dict__.setdefault("_closed_form_taylor_blocks", {})
    if j in memo:
        return memo[j]
    lo, hi, _, block = blocks[j]
    block = np.ascontiguousarray(block, dtype=np.float64)
    pieces, kmax, checks = ST.fit_pieces(None, np.array([lo, hi]),
                                         k_at=lambda us: _k_piece_many(us, block))
    out = None
    if len(pieces) == 1 and kmax > 0.0:
        a, b, c = pieces[0]
        rb, err = ST.runtime_block(a, b, c, kmax)
        out = (np.concatenate([[lo, hi, 0.0, 0.0, 0.0, -1.0], rb]),
               max(m for _, _, m in checks) + err)
    memo[j] = out
    return out


def taylor_piece(sc, blocks, j, p_hat, u0):
    """How a Taylor run of the shape starts on piece j at u0: ("linear", blocks) on a piece
    where k is linear in u (fixed_sun_taylor_form / sunline_taylor_form), ("table", blocks')
    on a piece of the shadow table or a closed-form piece fitted as one (blocks' with that
    piece's block replaced by its runtime form: fixed_sun_table_form / sunline_table_form),
    or (None, why) in words."""
    lo, hi, poly, block = blocks[j]
    if poly:
        return "linear", blocks
    if block[5] < 0.0:
        why = table_start_ok(sc, blocks, j, p_hat, u0)
        return ("table", blocks) if why is None else (None, no_kernel_reason(sc, blocks, j,
                                                                              p_hat, u0))
    if not p_hat[0] == p_hat[1] == 0.0:
        return None, no_kernel_reason(sc, blocks, j, p_hat, u0)
    fitted = closed_form_table_block(sc, blocks, j)
    if fitted is None:
        return None, no_kernel_reason(sc, blocks, j, p_hat, u0)
    b2 = list(blocks)
    b2[j] = (lo, hi, False, fitted[0])
    why = table_start_ok(sc, b2, j, p_hat, u0)
    return ("table", b2) if why is None else (None, no_kernel_reason(sc, b2, j, p_hat, u0))


# ------------------------------------------------------------- through the breakpoints of k(u)
# With partly_lit "continue" a Taylor run goes on across a breakpoint of k(u) (a piece's end)
# as DOP853's piecewise forms do.  A piece where k is linear in u stops exactly at its ends
# (piece_events) and restarts on the other side at the crossing.  A table piece (or a closed
# form fitted as one) cannot: k has its (u - a)^(1/2), (u - a)^(3/2) terms at the end, where
# the kernels' series stop converging (their steps shrink geometrically towards it) and cannot
# start.  So on a table side the breakpoint a is bridged: over a band from a to a -/+ d (d a
# fraction BRIDGE_WIDTHS of that piece's width) the fully lit kernels run with k the chord of
# the piece's k over the band, and the table form stops d/2 short of a.  d is the widest of
# BRIDGE_WIDTHS whose chord meets k to BRIDGE_MISS of k's scale at BRIDGE_CHECKS points of the
# band, else BRIDGE_W: the chord then holds k to the table's own accuracy (the spinner's and a
# Gaia-like sunshield's tables have (u - a)^(3/2) leading, so the miss falls as d^(3/2): at
# d = 1e-8 it is 1e-16 .. 2e-13 of max|k|, at 1e-6 up to 2e-10).  The wider the band, the fewer
# steps the table's series take to approach and leave the end.  The crossing is located where
# u = a (the bridge's two halves meet there), as DOP853's restart is, and recorded as
# (t, "breakpoint").
#: the narrowest bridge, in w of the piece's width: beyond the table forms' stop at TABLE_W_EPS
BRIDGE_W = 2.0 * TABLE_W_EPS
#: the bridge widths tried, widest first (in w of the piece's width)
BRIDGE_WIDTHS = (1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11)
#: the chord's largest miss of k over its band, of max|k| over the two pieces
BRIDGE_MISS = 1e-15
BRIDGE_CHECKS = 41
BRIDGE_BELOW_EVENT_NAMES = ("bridge_end_below", "breakpoint_above", "theta_singular")
BRIDGE_ABOVE_EVENT_NAMES = ("breakpoint_below", "bridge_end_above", "theta_singular")


def taylor_pieces(sc, blocks, p_hat):
    """[(kind, blocks')] per piece j of ``blocks`` (piece_blocks): ("linear", blocks),
    ("table", blocks' with piece j's block its runtime form: a piece of the shadow table, or a
    closed form fitted as one), or (None, None) where no Taylor kernel takes that piece (as
    taylor_piece, without a start point)."""
    z = p_hat[0] == p_hat[1] == 0.0
    out = []
    for j, (lo, hi, poly, block) in enumerate(blocks):
        if poly:
            out.append(("linear", blocks))
        elif not z:
            out.append((None, None))
        elif block[5] < 0.0:
            out.append(("table", blocks))
        else:
            fitted = closed_form_table_block(sc, blocks, j)
            if fitted is None:
                out.append((None, None))
            else:
                b2 = list(blocks)
                b2[j] = (lo, hi, False, fitted[0])
                out.append(("table", b2))
    return out


def _piece_k(kind, tb, j, u):
    """k(u) on piece j's own form, P = 1 (a table's runtime form holds w in [0, 1], so its
    ends are its one-sided limits)."""
    from symtop_gen.models.shadow_table import table_value
    block = tb[j][3]
    if kind == "linear":
        return float(block[2] + block[3] * u)
    return float(table_value(u, np.ascontiguousarray(block[PIECE_BLOCK_HEAD:]), 0))


def _chord_block(kind, tb, j, u_a, u_b):
    """A linear block (u_a, u_b, k0, k1) of the chord of piece j's k over [u_a, u_b]."""
    ka, kb = _piece_k(kind, tb, j, u_a), _piece_k(kind, tb, j, u_b)
    k1 = (kb - ka) / (u_b - u_a)
    return np.array([u_a, u_b, ka - k1 * u_a, k1])


def chord_miss(kind, tb, j, u_a, u_b):
    """The chord's largest miss of piece j's k at BRIDGE_CHECKS points of [u_a, u_b]."""
    block = _chord_block(kind, tb, j, u_a, u_b)
    return max(abs(block[2] + block[3] * u - _piece_k(kind, tb, j, u))
               for u in np.linspace(u_a, u_b, BRIDGE_CHECKS))


class ThroughForms(dict):
    """The Taylor forms of a shape's run through the breakpoints of k(u), built when the run
    first enters them (a dict: name -> TaylorForm; the propagator's on_event names them):

    * "piece_j": piece j where k is linear in u, or the start piece (a table's from u0);
    * "piece_j_from_below" / "piece_j_from_above": table piece j entered from its bridge at its
      lower / upper end;
    * "bridge_j_below" / "bridge_j_above": the bridge of breakpoint j (between pieces j and
      j + 1, at u = blocks[j][1]) on the side of piece j / j + 1, where that piece is a table.

    A breakpoint between two pieces that both have Taylor kernels is crossed; at any other the
    run stops (the event names the breakpoint).  ``linear(block, names)`` and
    ``table(blocks', j, u_start, stops)`` build one piece's TaylorForm (the frame's kernels)."""

    def __init__(self, blocks, pieces, linear, table, start, u0):
        super().__init__()
        self.blocks, self.pieces = blocks, pieces
        self.linear, self.table = linear, table
        self.start, self.u0 = start, u0
        self._widths = {}

    def passable(self, j):
        """Breakpoint j (between pieces j and j + 1) is crossed."""
        return (0 <= j < len(self.blocks) - 1 and self.pieces[j][0] is not None
                and self.pieces[j + 1][0] is not None)

    def _runtime(self, k):
        return self.pieces[k][1][k][3][PIECE_BLOCK_HEAD:]

    def bridge_width(self, j, side):
        """d (in w of the piece's width) of breakpoint j's bridge on piece j (side 0) or j + 1
        (side 1), a table piece: the widest of BRIDGE_WIDTHS whose chord meets k to BRIDGE_MISS
        of the two pieces' max|k|, else BRIDGE_W."""
        key = (j, side)
        if key not in self._widths:
            k = j + side
            kind, tb = self.pieces[k]
            rb = self._runtime(k)
            width = float(rb[1]) - float(rb[0])
            a = self.blocks[j][1]
            scale = max(abs(_piece_k(*self.pieces[i], i, u)) for i in (j, j + 1)
                        for u in np.linspace(self.blocks[i][0], self.blocks[i][1], 17))
            d = BRIDGE_W
            for f in BRIDGE_WIDTHS:
                far = a - f * width if side == 0 else a + f * width
                if chord_miss(kind, tb, k, min(far, a), max(far, a)) <= BRIDGE_MISS * scale:
                    d = f
                    break
            self._widths[key] = d
        return self._widths[key]

    def band_end(self, j, side):
        """u at the far end of breakpoint j's bridge on piece j (side 0) or j + 1 (side 1)."""
        rb = self._runtime(j + side)
        d = self.bridge_width(j, side) * (float(rb[1]) - float(rb[0]))
        a = self.blocks[j][1]
        return a - d if side == 0 else a + d

    def table_stops(self, k):
        """(lower, upper) stops in w of table piece k: half its bridge's width at an end the
        run crosses, else TABLE_W_EPS."""
        return (0.5 * self.bridge_width(k - 1, 1) if self.passable(k - 1) else TABLE_W_EPS,
                0.5 * self.bridge_width(k, 0) if self.passable(k) else TABLE_W_EPS)

    def entry_above(self, j):
        """The form that takes a run crossing breakpoint j upwards at u = a."""
        return f"bridge_{j}_above" if self.pieces[j + 1][0] == "table" else f"piece_{j + 1}"

    def entry_below(self, j):
        """The form that takes a run crossing breakpoint j downwards at u = a."""
        return f"bridge_{j}_below" if self.pieces[j][0] == "table" else f"piece_{j}"

    def start_form(self):
        """The name of the form the run starts on: piece_j of the start piece, or one of its
        bridges when u0 lies in one (a table's series cannot start there)."""
        j = self.start
        if self.pieces[j][0] == "table":
            if self.passable(j - 1) and self.u0 <= self.band_end(j - 1, 1):
                return f"bridge_{j - 1}_above"
            if self.passable(j) and self.u0 >= self.band_end(j, 0):
                return f"bridge_{j}_below"
        return f"piece_{j}"

    def _piece_on_event(self, j):
        on = {}
        table = self.pieces[j][0] == "table"
        if self.passable(j - 1):
            on["breakpoint_below"] = ((f"bridge_{j - 1}_above", None) if table
                                      else (self.entry_below(j - 1), "breakpoint"))
        if self.passable(j):
            on["breakpoint_above"] = ((f"bridge_{j}_below", None) if table
                                      else (self.entry_above(j), "breakpoint"))
        return on

    def __missing__(self, name):
        import dataclasses
        parts = name.split("_")
        j = int(parts[1])
        if parts[0] == "piece":
            kind, tb = self.pieces[j]
            if kind == "linear":
                f = self.linear(tb[j][3], event_names(self.blocks, j))
            else:
                u = (self.u0 if len(parts) == 2 else self.band_end(j - 1, 1)
                     if parts[3] == "below" else self.band_end(j, 0))
                f = self.table(tb, j, u, self.table_stops(j))
            f = dataclasses.replace(f, on_event=self._piece_on_event(j))
        else:                                         # bridge_j_below / bridge_j_above
            side = 0 if parts[2] == "below" else 1
            a = self.blocks[j][1]
            far = self.band_end(j, side)
            kind, tb = self.pieces[j + side]
            lo, hi = (far, a) if side == 0 else (a, far)
            block = _chord_block(kind, tb, j + side, lo, hi)
            if side == 0:
                f = self.linear(block, BRIDGE_BELOW_EVENT_NAMES)
                on = {"bridge_end_below": (f"piece_{j}_from_above", None),
                      "breakpoint_above": (self.entry_above(j), "breakpoint")}
            else:
                f = self.linear(block, BRIDGE_ABOVE_EVENT_NAMES)
                on = {"breakpoint_below": (self.entry_below(j), "breakpoint"),
                      "bridge_end_above": (f"piece_{j + 1}_from_below", None)}
            f = dataclasses.replace(f, on_event=on)
        self[name] = f
        return f


#: spacecraft -> {p_hat along Z: ThroughForms' bridge widths}, for as long as the spacecraft
#: lives (its k(u) does not change)
_BRIDGE_WIDTHS = weakref.WeakKeyDictionary()


def through_forms(sc, blocks, p_hat, u0, linear, table):
    """The extra "taylor_forms" of a shape's run from u0 (``taylor_piece`` must have found a
    start there): ``(order, w) -> (ThroughForms, start form name)``, with ``linear(order, w)``
    and ``table(order, w)`` giving ThroughForms' builders; None when no breakpoint of the shape
    can be crossed (the single form, which stops at its piece's ends, is then the run)."""
    pieces = taylor_pieces(sc, blocks, p_hat)
    j0 = start_piece(blocks, u0)
    probe = ThroughForms(blocks, pieces, None, None, j0, u0)
    # the bands depend on the shape's k(u) and on which pieces have kernels (p_hat along Z or
    # not) only: kept with the spacecraft, so that a run does not search them anew (283
    # evaluations of k, about 1 ms, on the spinner)
    probe._widths = _BRIDGE_WIDTHS.setdefault(sc, {}).setdefault(
        p_hat[0] == p_hat[1] == 0.0, {})
    if not any(probe.passable(j) for j in range(len(blocks) - 1)):
        return None

    def forms(order, w):
        f = ThroughForms(blocks, pieces, linear(order, w), table(order, w), j0, u0)
        f._widths = probe._widths                # the same bands for every run from here
        return f, f.start_form()
    return forms
