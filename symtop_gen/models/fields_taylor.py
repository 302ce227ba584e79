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

State: (v, theta, u, Omega_x, Omega_y) (generated STATE): phi = v + W_phi t, psi = u + W_psi t,
and the body rate's x, y components; the axial body rate Omega_z is a constant (memo eq. 20;
every field's torque has no body-z part), a kernel parameter.  Generated from_plain_body and
to_plain_axial map plain states in and out.  Parameters: the kernel's own (``N_KERNEL[m]`` values, generated PARAMS[m]: ...,
W_phi, W_psi, Omega_z), then the packed fields of models.fields.pack_params.
"""
import math

import numba
import numpy as np

from symtop_gen.environment.noise import cell_polynomial
from symtop_gen.generated import scaled_state as GX
from symtop_gen.generated import shield_torque as GS
from symtop_gen.generated import taylor_fields as GTF
from symtop_gen.models.fields import EVENT_NAMES, HEADER, PER_FIELD, _data_offset, events_fields
from symtop_gen.models.spacecraft import THETA_MIN
from symtop_gen.models.fields import field_geom, pack_params
from symtop_gen.models.system import TaylorForm
from symtop_gen.propagators.taylor import USE_UNROLLED  # noqa: F401  (numba >= 0.68)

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
    W_phi, W_psi, Omega_z); the packed fields follow at p[nk:].  A field whose t_c already is
    its cell's start is left as it is (its cell's coefficients were written by an earlier call;
    taylor_form starts every t_c at NaN)."""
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
        tc = t0 + i * dt
        if p[kb + 2] == tc:             # the cell of the last step: its coefficients are set
            continue
        p[kb + 2] = tc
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
    """models.fields' events_fields at the plain angles of the detrended state y.  Where every
    field's cell set in p[:nk] (set_cells) holds t, each field's P and direction are taken
    from those cell polynomials (the interpolants events_fields evaluates, as
    environment.noise.cell_polynomial writes them) and the lit margins from generated
    validity_margins (memo eq. 33, psi-free): the same events without a second interpolation
    per field.  Else (no cell set yet, as at the start) events_fields itself."""
    q = p[nk:]
    m = int(q[2])
    inside = True
    for f in range(m):
        tc = p[2 + PER_KERNEL_FIELD * f + 2]
        dt = q[HEADER + PER_FIELD * f + 9]
        if not (t >= tc - CELL_TOL * dt and t <= tc + dt * (1.0 + CELL_TOL)):   # NaN: False
            inside = False
    a = np.empty(11)
    a[0] = y[0] + p[nk - 3] * t
    a[1] = y[1]
    a[2] = y[2] + p[nk - 2] * t
    if not inside:
        events_fields(t, a[:6], q, out)
        return
    out[0] = 1.0
    out[1] = 1.0
    for f in range(m):
        kb = 2 + PER_KERNEL_FIELD * f
        tau = t - p[kb + 2]
        P = p[kb + 3] + tau * (p[kb + 4] + tau * (p[kb + 5] + tau * p[kb + 6]))
        if P > 0.0:
            nrm = 0.0
            for c in range(3):
                j = kb + 7 + 4 * c
                v = p[j] + tau * (p[j + 1] + tau * (p[j + 2] + tau * p[j + 3]))
                a[5 + c] = v
                nrm += v * v
            nrm = math.sqrt(nrm)
            for c in range(3):
                a[5 + c] /= nrm
            base = HEADER + PER_FIELD * f
            GS.validity_margins(a[:2], a[5:8], q[base:base + 8], a[8:11])
            if a[8] < out[0]:
                out[0] = a[8]
            if a[9] < out[1]:
                out[1] = a[9]
    out[2] = abs(math.sin(y[1])) - THETA_MIN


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


@numba.njit(cache=True)
def coeffs_fields_2_15(t, y, p, order, C):
    """generated taylor_fields_2_15 (order 15 unrolled) with the cell polynomials at t."""
    set_cells(t, p, _NK2)
    GTF.taylor_fields_2_15(t, y, p[:_NK2], order, C)


@numba.njit(cache=True)
def coeffs_fields_2_16(t, y, p, order, C):
    """generated taylor_fields_2_16 (order 16 unrolled) with the cell polynomials at t."""
    set_cells(t, p, _NK2)
    GTF.taylor_fields_2_16(t, y, p[:_NK2], order, C)


@numba.njit(cache=True)
def coeffs_fields_2_18(t, y, p, order, C):
    """generated taylor_fields_2_18 (order 18 unrolled) with the cell polynomials at t."""
    set_cells(t, p, _NK2)
    GTF.taylor_fields_2_18(t, y, p[:_NK2], order, C)


#: (fields, order or None) -> the kernel wrapper; generated UNROLLED says which orders exist
_COEFFS = {(1, None): coeffs_fields_1, (2, None): coeffs_fields_2, (2, 15): coeffs_fields_2_15,
           (2, 16): coeffs_fields_2_16, (2, 18): coeffs_fields_2_18}
assert {(m, n) for m, ns in GTF.UNROLLED.items() for n in ns} == {k for k in _COEFFS if k[1]}
_FUNCS = {1: (stops_fields_1, events_fields_1), 2: (stops_fields_2, events_fields_2)}


def system(sc, env, y0, formulation, options):
    """models.fields' System, with the Taylor form (the extras "taylor" and "mean_rates") for
    the symmetric top in Euler angles under as many fields as a generated kernel serves."""
    from symtop_gen.models import fields as FM
    from symtop_gen.models.spacecraft import Spacecraft
    s = FM.system(sc, env, y0, formulation, options)
    if formulation == "euler" and isinstance(sc, Spacecraft) and len(env.series) in FIELD_COUNTS:
        y0 = np.asarray(s.y0, dtype=np.float64)
        s.extras["mean_rates"] = lambda: mean_rates(sc, y0)
        s.extras["taylor"] = lambda order, w: taylor_form(sc, env, env.series, y0, s.t0, w,
                                                          order)
    return s


def mean_rates(sc, y0):
    """(W_phi, W_psi), rad/s: y0's phi' and the axial integral's spin rate (memo eq. 20,
    generated spin_mean_rate).  The fields' pressure changes along the run, so no single
    eq. (57) rate is the mean; any constant rates are exact."""
    from symtop_gen.models.shield import _invariants
    w_phi = float(y0[3])
    return w_phi, float(GX.spin_mean_rate(float(y0[1]), float(_invariants(sc, y0)[0]), w_phi))


def _to_plain(wz):
    def to_plain(t, ys):
        if np.ndim(ys) == 1:
            out = np.empty(6)
            GTF.to_plain_axial(float(t), np.ascontiguousarray(ys, dtype=np.float64), wz, out)
            return out
        y = np.empty((6, ys.shape[1]))
        col = np.empty(6)
        for j in range(ys.shape[1]):
            GTF.to_plain_axial(float(t[j]), np.ascontiguousarray(ys[:, j]), wz, col)
            y[:, j] = col
        return y
    return to_plain


def taylor_form(sc, env, fields, y0, t0, w, order=None):
    """The Taylor form of the fields' fully lit form on the state (v, theta, u, Omega_x,
    Omega_y) with mean rates w, the axial body rate Omega_z of y0 (memo eq. 20) a parameter."""
    from symtop_gen.models.shield import _invariants
    m = len(fields)
    stops, events = _FUNCS[m]
    coeffs = _COEFFS.get((m, order) if USE_UNROLLED else (m, None), _COEFFS[(m, None)])
    w = np.asarray(w, dtype=np.float64)
    pk = np.zeros(N_KERNEL[m])
    pk[0:2] = (sc.I_xy, sc.I_z)
    k = np.empty(2)
    for f, s in enumerate(fields):
        GS.torque_coefficients(field_geom(sc, s), k)
        pk[2 + PER_KERNEL_FIELD * f:4 + PER_KERNEL_FIELD * f] = k
        pk[4 + PER_KERNEL_FIELD * f] = np.nan           # t_c: no cell set yet (set_cells)
    wz = np.array([w[0], w[1], _invariants(sc, np.asarray(y0, dtype=np.float64))[0]])
    pk[-3:] = wz
    p = np.concatenate([pk, pack_params(sc, fields, env.cubic)])
    ys0 = np.empty(5)
    GTF.from_plain_body(float(t0), np.asarray(y0, dtype=np.float64), w, ys0)
    return TaylorForm(coeffs, GTF.N_ROWS, events, EVENT_NAMES, p, ys0, w,
                      _to_plain(wz), rate_rows=(3, 4), stops=stops)
