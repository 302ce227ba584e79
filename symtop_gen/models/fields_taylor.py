"""The Taylor form of the symmetric top under tabulated pressure fields (symtop_gen.models.fields).

No physics here: the recurrences are generated (generated/taylor_fields.py, derive/taylor_fields.py:
memo eq. (18) with the summed fully lit torques of memo eqs. 47 + 49, one kernel per number of
fields).  This module only feeds them the fields' grid cells:

* a field's series is, on each grid cell, a polynomial of degree <= 3 in tau = t - t_i (linear or
  Catmull-Rom, ``environment.noise.cell_polynomial``: the same polynomial the right-hand side of
  models.fields evaluates).  Before each step, ``coeffs_fields_<m>`` writes the cell's
  coefficients (and its start t_i) into the kernel's parameters for the cell the step starts in;
* ``stops_fields`` is the next grid node of any field, which no step passes (the Taylor core's
  ``stops``), so each step's series are exact;
* the validity events are models.fields' (the lit margins of every field, memo eq. 33, and
  |sin theta| - THETA_MIN) at the plain angles of the detrended state.

A time within CELL_TOL grid steps below a node counts as that node: a step that ends on a node
(up to the rounding of t) starts the next cell rather than a step of ~1e-16 s.

Parameters: the kernel's own (``N_KERNEL[m]`` values, generated PARAMS[m]), then the packed
fields of models.fields.pack_params.
"""
import math

import numba
import numpy as np

from symtop_gen.environment.noise import cell_polynomial
from symtop_gen.generated import scaled_state as GX
from symtop_gen.generated import shield_torque as GS
from symtop_gen.generated import taylor_fields as GTF
from symtop_gen.models.fields import EVENT_NAMES, HEADER, PER_FIELD, _data_offset, events_fields
from symtop_gen.models.fields import field_geom, pack_params
from symtop_gen.models.system import TaylorForm

FIELD_COUNTS = GTF.FIELD_COUNTS
PER_KERNEL_FIELD = len(GTF.FIELD_PARAMS)
N_KERNEL = {m: len(GTF.PARAMS[m]) for m in FIELD_COUNTS}
CELL_TOL = 1e-9


@numba.njit(cache=True, nogil=True)
def _cell(t, t0, dt, n):
    """The grid cell index (0..n-2) a step starting at t uses (CELL_TOL below a node: the next)."""
    if n < 2:
        return 0
    i = int(math.floor((t - t0) / dt + CELL_TOL))
    if i < 0:
        return 0
    if i > n - 2:
        return n - 2
    return i


@numba.njit(cache=True, nogil=True)
def set_cells(t, p, nk):
    """Write each field's cell polynomials at t into the kernel parameters p[:nk] (layout of
    generated PARAMS: I_xy, I_z, per field (k1, k0, t_c, a_P0..3, a_X0..3, a_Y0..3, a_Z0..3),
    W_phi, W_psi); the packed fields follow at p[nk:]."""
    q = p[nk:]
    m = int(q[2])
    buf = np.empty(4)
    for f in range(m):
        base = HEADER + PER_FIELD * f
        t0 = q[base + 8]
        dt = q[base + 9]
        n = int(q[base + 10])
        off = _data_offset(q, f)
        i = _cell(t, t0, dt, n)
        kb = 2 + PER_KERNEL_FIELD * f
        p[kb + 2] = t0 + i * dt
        cell_polynomial(q[off:off + n], i, dt, n, q[3] != 0.0, buf)
        for j in range(4):
            p[kb + 3 + j] = buf[j]
        ph = q[off + n:off + 4 * n].reshape((n, 3))
        for c in range(3):
            cell_polynomial(ph[:, c], i, dt, n, q[3] != 0.0, buf)
            for j in range(4):
                p[kb + 7 + 4 * c + j] = buf[j]


@numba.njit(cache=True, nogil=True)
def _next_node(t, q):
    m = int(q[2])
    nxt = math.inf
    for f in range(m):
        base = HEADER + PER_FIELD * f
        t0 = q[base + 8]
        dt = q[base + 9]
        n = int(q[base + 10])
        if n < 2:
            continue
        i = _cell(t, t0, dt, n)
        tn = t0 + (i + 1) * dt
        if tn < nxt:
            nxt = tn
    return nxt


@numba.njit(cache=True, nogil=True)
def _scaled_events(t, y, p, nk, out):
    a = np.empty(6)
    a[0] = y[0] + p[nk - 2] * t
    a[1] = y[1]
    a[2] = y[2] + p[nk - 1] * t
    events_fields(t, a, p[nk:], out)


_NK1, _NK2 = N_KERNEL[1], N_KERNEL[2]


@numba.njit(cache=True)
def coeffs_fields_1(t, y, p, order, C):
    """generated taylor_fields_1 with the cell polynomials of the step starting at t."""
    set_cells(t, p, _NK1)
    GTF.taylor_fields_1(t, y, p[:_NK1], order, C)


@numba.njit(cache=True)
def coeffs_fields_2(t, y, p, order, C):
    """generated taylor_fields_2 with the cell polynomials of the step starting at t."""
    set_cells(t, p, _NK2)
    GTF.taylor_fields_2(t, y, p[:_NK2], order, C)


@numba.njit(cache=True)
def stops_fields_1(t_hi, t_lo, p):
    """The next grid node of any field after t_hi + t_lo."""
    return _next_node(t_hi + t_lo, p[_NK1:])


@numba.njit(cache=True)
def stops_fields_2(t_hi, t_lo, p):
    """The next grid node of any field after t_hi + t_lo."""
    return _next_node(t_hi + t_lo, p[_NK2:])


@numba.njit(cache=True)
def events_fields_1(t, y, p, out):
    """models.fields' events_fields at the plain angles of the detrended state y."""
    _scaled_events(t, y, p, _NK1, out)


@numba.njit(cache=True)
def events_fields_2(t, y, p, out):
    """models.fields' events_fields at the plain angles of the detrended state y."""
    _scaled_events(t, y, p, _NK2, out)


_FUNCS = {1: (coeffs_fields_1, stops_fields_1, events_fields_1),
          2: (coeffs_fields_2, stops_fields_2, events_fields_2)}


def system(sc, env, y0, formulation, options):
    """models.fields' System, with the Taylor form (the extras "taylor" and "mean_rates") for
    the symmetric top in Euler angles under as many fields as a generated kernel serves."""
    from symtop_gen.models import fields as FM
    from symtop_gen.models.spacecraft import Spacecraft
    s = FM.system(sc, env, y0, formulation, options)
    if formulation == "euler" and isinstance(sc, Spacecraft) and len(env.series) in FIELD_COUNTS:
        y0 = np.asarray(s.y0, dtype=np.float64)
        s.extras["mean_rates"] = lambda: mean_rates(sc, y0)
        s.extras["taylor"] = lambda order, w: taylor_form(sc, env, env.series, y0, s.t0, w)
    return s


def mean_rates(sc, y0):
    """(W_phi, W_psi), rad/s: y0's phi' and the axial integral's spin rate (memo eq. 20,
    generated spin_mean_rate).  The fields' pressure changes along the run, so no single
    eq. (57) rate is the mean; any constant rates are exact."""
    from symtop_gen.models.shield import _invariants
    w_phi = float(y0[3])
    return w_phi, float(GX.spin_mean_rate(float(y0[1]), float(_invariants(sc, y0)[0]), w_phi))


def taylor_form(sc, env, fields, y0, t0, w):
    """The Taylor form of the fields' fully lit form on the detrended state with mean rates w."""
    from symtop_gen.models.scaled import _to_plain_columns
    m = len(fields)
    coeffs, stops, events = _FUNCS[m]
    w = np.asarray(w, dtype=np.float64)
    pk = np.zeros(N_KERNEL[m])
    pk[0:2] = (sc.I_xy, sc.I_z)
    k = np.empty(2)
    for f, s in enumerate(fields):
        GS.torque_coefficients(field_geom(sc, s), k)
        pk[2 + PER_KERNEL_FIELD * f:4 + PER_KERNEL_FIELD * f] = k
    pk[-2:] = w
    p = np.concatenate([pk, pack_params(sc, fields, env.cubic)])
    ys0 = np.empty(6)
    GX.from_plain(float(t0), np.asarray(y0, dtype=np.float64), w, ys0)
    return TaylorForm(coeffs, GTF.N_ROWS, events, EVENT_NAMES, p, ys0, w, _to_plain_columns(w),
                      stops=stops)
