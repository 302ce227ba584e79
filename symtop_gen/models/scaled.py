"""The detrended ("scaled") state of the memo's model, and its Taylor form.

generated/scaled_state.py's ``rhs_scaled`` is memo eqs. (18), (51)-(54) on the state
(v, theta, u, v', theta', u') with phi = v + W_phi t, psi = u + W_psi t (derive/scaled_state.py).
With the mean rates taken out the angles stay small, so the error norm is no longer swamped by
psi (~1.6e5 rad after a year for a 20-minute spinner) and the round-off no longer grows with it.
The fixed-Sun System (symtop_gen.models.fixed_sun) offers it as its fully lit form's emitted
detrended form (:func:`detrended_form`) and as its Taylor form (:func:`taylor_form`); the
propagators (DOP853(state="scaled"), Taylor) run them and report the plain state.

Default mean rates: W_phi = memo eq. (57) (``precession_rate``) at the initial state for the
specular model with P > 0 and the shield fully lit there, else the initial phi'; W_psi from the
axial integral (memo eq. 20).
Any constant rates are exact (the substitution is an identity); good ones keep v, u small.
"""

import numba
import numpy as np

from symtop_gen.generated import scaled_state as GX
from symtop_gen.generated import taylor_scaled as GT
from symtop_gen.models.shield import EVENT_NAMES, EVENT_REACH_Z, N_P, invariants, params_vector
from symtop_gen.design import precession_rate
from symtop_gen.models.spacecraft import THETA_MIN
from symtop_gen.models.system import Detrended, TaylorForm

__all__ = ["detrended_form", "taylor_form", "default_mean_rates", "plain_columns"]


@numba.njit(cache=True)
def scaled_events(t, y, p, out):
    """symtop_events at the plain state; p = PARAMS + (W_phi, W_psi) + geom."""
    GX.validity_margins_scaled(t, y, p[N_P:N_P + 2], p[2:5], p[N_P + 2:], out)
    if not p[5] > 0.0:
        out[0] = 1.0
        out[1] = 1.0
    out[2] -= THETA_MIN


def default_mean_rates(sc, y0, p_hat, P, fully_lit=None):
    """(W_phi, W_psi), rad/s: eq. (57) at y0 (specular, P > 0, the shield fully lit at y0;
    else y0's phi') and the axial integral's spin rate.  fully_lit: whether the shield is fully
    lit at y0 (None: found from y0 and p_hat)."""
    w_phi = float(y0[3])
    if fully_lit is None and P > 0:
        from symtop_gen.models.partly_lit import lit_state
        from symtop_gen.models.shield import body_direction
        fully_lit = lit_state(sc, body_direction(y0[0], y0[1], y0[2], p_hat)) == "fully_lit"
    if fully_lit and P > 0 and not (sc.diffuse_cone or sc.diffuse_top) and y0[5] != 0.0:
        w_phi = precession_rate(sc, y0[1], y0[5], p_hat, P, phi=y0[0])
    w_psi = float(GX.spin_mean_rate(float(y0[1]), float(invariants(sc, y0)[0]), w_phi))
    return w_phi, w_psi


def plain_columns(t, ys, w):
    """The plain states (6, k) of the scaled states ys (6, k) at the times t (k,)."""
    y = np.empty((6, np.shape(ys)[1]))
    _plain_many(np.ascontiguousarray(t, dtype=np.float64),
                np.ascontiguousarray(ys, dtype=np.float64),
                np.ascontiguousarray(w, dtype=np.float64), y)
    return y


@numba.njit(cache=True)
def _plain_many(t, ys, w, out):
    """generated to_plain of each column of ys at t[j], compiled."""
    y = np.empty(ys.shape[0])
    col = np.empty(6)
    for j in range(ys.shape[1]):
        for i in range(ys.shape[0]):
            y[i] = ys[i, j]
        GX.to_plain(t[j], y, w, col)
        for i in range(6):
            out[i, j] = col[i]


@numba.njit(cache=True)
def events_z(t, y, p, out):
    """The validity events of scaled_events for p_hat along Z, from generated
    validity_margins_z; p = PARAMS + (W_phi, W_psi) + (sin alpha, cos alpha)."""
    GT.validity_margins_z(y, p[2:5], p[N_P + 2:N_P + 4], out)
    if not p[5] > 0.0:
        out[0] = 1.0
        out[1] = 1.0
    out[2] -= THETA_MIN


def _to_plain_columns(w):
    def to_plain(t, ys):
        if np.ndim(ys) == 1:
            out = np.empty(6)
            GX.to_plain(float(t), np.ascontiguousarray(ys, dtype=np.float64), w, out)
            return out
        return plain_columns(t, ys, w)
    return to_plain


def _from_plain(w):
    def from_plain(t, y):
        out = np.empty(6)
        GX.from_plain(float(t), np.ascontiguousarray(y, dtype=np.float64), w, out)
        return out
    return from_plain


def detrended_form(sc, p_hat, P, w):
    """The fully lit form on the scaled state (generated rhs_scaled and its validity margins,
    memo eqs. 18, 51-54, 33): p = PARAMS + (W_phi, W_psi) + geom."""
    w = np.asarray(w, dtype=np.float64)
    pv = params_vector(sc, p_hat, P)
    p = np.concatenate([pv[:N_P], w, pv[N_P:]])
    return Detrended(GX.rhs_scaled, scaled_events, p, w, _to_plain_columns(w), _from_plain(w))


def taylor_form(sc, y0, p_hat, P, order, w):
    """The fully lit form's Taylor recurrences (generated/taylor_scaled.py, unrolled for the
    orders in generated/taylor_unrolled.py) on the scaled state with mean rates w: for p_hat
    along Z (or no pressure) the kernel with p_X = p_Y = 0 substituted (fewer operations) and
    its psi- and phi-free margins."""
    w = np.asarray(w, dtype=np.float64)
    pv = params_vector(sc, p_hat, P)
    p = np.concatenate([pv[:N_P], w, pv[N_P:]])
    ys0 = np.empty(6)
    GX.from_plain(0.0, np.asarray(y0, dtype=np.float64), w, ys0)
    name = "taylor_scaled_z" if (P == 0.0 or p_hat[0] == p_hat[1] == 0.0) else "taylor_scaled"
    from symtop_gen.generated import taylor_unrolled as GU   # ~200 kB: only when used
    kernel = (getattr(GU, f"{name}_{order}") if order in GU.UNROLLED.get(name, ())
              else getattr(GT, name))
    if name == "taylor_scaled_z" and p_hat[0] == p_hat[1] == 0.0:
        events = events_z
        g = np.empty(2)
        GT.alpha_trig(sc.geom, g)
        p = np.concatenate([p[:N_P + 2], g])
    else:
        events = scaled_events
    return TaylorForm(kernel, GT.N_ROWS, events, EVENT_NAMES, p, ys0, w, _to_plain_columns(w),
                      event_reach=EVENT_REACH_Z if events is events_z else ())


# ---------------------------------------------------------------------------------------------
# the partly lit shield (p_hat along Z): three Taylor forms and the bridge between them
# ---------------------------------------------------------------------------------------------
#: width of the bridge, in the cone's lit margin (min over the cone of cos chi, memo eq. 33):
#: where -BRIDGE_MARGIN < margin <= 0 (just inside the partly lit range) the fully lit
#: recurrences are used.  The partly lit torque has a square-root branch point on the boundary
#: (derive/taylor_partly_lit.py): its Taylor series cannot start there and converges only up to
#: it, while the fully lit one is analytic across it.  In the band the two torques differ by
#: O(margin^(3/2)) relative (the dark-arc correction, derive/partly_lit.py), ~3e-11 of the
#: torque at the band's far side: below the round-off of a step for FAME-like spacecraft.
BRIDGE_MARGIN = 1e-7
#: points of each step at which a form without event_reach evaluates its events (the three
#: forms below declare it, and the Taylor core then certifies each step's pieces instead): the
#: fully lit recurrences take steps (~100 s for FAME) longer than a short excursion into the
#: partly lit range or out of it, which an end-of-step check alone would miss
EVENT_SAMPLES = 8
BRIDGE_EVENT_NAMES = ("bridge_end", "shield_fully_lit", "top_unlit", "theta_singular")
PARTLY_LIT_TAYLOR_EVENT_NAMES = ("bridge_start", "top_unlit", "theta_singular")


@numba.njit(cache=True)
def bridge_events_z(t, y, p, out):
    """Events of the bridge (fully lit recurrences just inside the partly lit range), p as
    events_z: out[0] = margin + BRIDGE_MARGIN (<= 0: deep enough for the partly lit
    recurrences), out[1] = -margin (<= 0: fully lit again), out[2], out[3] = top lit margin and
    |sin theta| - THETA_MIN."""
    g = np.empty(3)
    GT.validity_margins_z(y, p[2:5], p[N_P + 2:N_P + 4], g)
    out[0] = g[0] + BRIDGE_MARGIN
    out[1] = -g[0]
    out[2] = g[1]
    out[3] = g[2] - THETA_MIN


@numba.njit(cache=True)
def partly_lit_events_z(t, y, p, out):
    """Events of the partly lit recurrences, p = PARAMS + (W_phi, W_psi) + geom: out[0] =
    -margin - BRIDGE_MARGIN (<= 0: the bridge begins), out[1], out[2] as bridge_events_z."""
    g = np.empty(3)
    GX.validity_margins_scaled(t, y, p[N_P:N_P + 2], p[2:5], p[N_P + 2:], g)
    out[0] = -g[0] - BRIDGE_MARGIN
    out[1] = g[1]
    out[2] = g[2] - THETA_MIN


def partly_lit_taylor_forms(sc, y0, p_hat, P, order, w):
    """The Taylor forms of the fixed-Sun top through the lit / partly-lit boundary, p_hat along
    Z (beyond the memo): {name: TaylorForm} and the start form's name.

    * "fully_lit": :func:`taylor_form` (memo eqs. 18, 51-54); its event shield_partly_lit
      (margin 0) starts the bridge and is the crossing "partly_lit";
    * "bridge": the same recurrences while -BRIDGE_MARGIN < margin <= 0; bridge_end starts
      "partly_lit", shield_fully_lit returns to "fully_lit" (the crossing "fully_lit");
    * "partly_lit": generated/taylor_partly_lit.py (the torque of derive/partly_lit.py);
      bridge_start (margin -BRIDGE_MARGIN) returns to the bridge.

    ``on_event`` of each form maps an event name to (next form, crossing or None).  Each form
    declares its events' reach (EVENT_REACH_Z: theta alone, Lipschitz 1), so the Taylor core
    certifies each step's pieces against every event and looks closer only where it cannot
    (down to step / REACH_SPLIT); the partly lit one also limits
    its steps by its sqrt rows' radii (generated BRANCH_ROWS: the branch point on the
    boundary)."""
    from symtop_gen.generated import taylor_partly_lit as GPT
    full = taylor_form(sc, y0, p_hat, P, order, w)
    pv = params_vector(sc, p_hat, P)
    w = np.asarray(w, dtype=np.float64)
    pp = np.concatenate([pv[:N_P], w, pv[N_P:]])
    import dataclasses
    forms = {
        "fully_lit": dataclasses.replace(
            full, on_event={"shield_partly_lit": ("bridge", "partly_lit")},
            event_samples=EVENT_SAMPLES, event_reach=EVENT_REACH_Z),
        "bridge": TaylorForm(full.kernel, full.n_rows, bridge_events_z, BRIDGE_EVENT_NAMES,
                             full.params, full.y0, w, full.to_plain,
                             on_event={"bridge_end": ("partly_lit", None),
                                       "shield_fully_lit": ("fully_lit", "fully_lit")},
                             event_samples=EVENT_SAMPLES, event_reach=EVENT_REACH_Z),
        "partly_lit": TaylorForm(GPT.taylor_partly_lit_z, GPT.N_ROWS, partly_lit_events_z,
                                 PARTLY_LIT_TAYLOR_EVENT_NAMES, pp, full.y0, w, full.to_plain,
                                 on_event={"bridge_start": ("bridge", None)},
                                 branch_rows=GPT.BRANCH_ROWS["taylor_partly_lit_z"],
                                 event_samples=EVENT_SAMPLES, event_reach=EVENT_REACH_Z),
    }
    g = np.empty(3)
    GX.validity_margins_scaled(0.0, full.y0, w, pv[2:5], pv[N_P:], g)
    start = ("fully_lit" if g[0] > 0.0 else "bridge" if g[0] > -BRIDGE_MARGIN
             else "partly_lit")
    return forms, start


# ---------------------------------------------------------------------------------------------
# any fixed p_hat: the same forms in p_hat's pole frame
# ---------------------------------------------------------------------------------------------
def _pole_start(sc, y0, p_hat, P):
    """(M, pole-frame y0, branch table) for a Taylor run in the frame whose Z axis is p_hat:
    M p_hat = e_z (pole_frame.rotation_to_pole), the nutation band from the exact solution's
    turning points (the motion is integrable with p_hat fixed), the branch of pole_frame."""
    from symtop_gen.models.exact import ExactMotion
    from symtop_gen.models.pole_frame import branch_table, rotation_to_pole, state_to_pole
    M, _ = rotation_to_pole(p_hat)
    yp0 = state_to_pole(y0, M)
    try:
        band = ExactMotion(sc, y0, p_hat, P).turning_points
        br = branch_table(M, band, yp0[:3], (y0[0], y0[2]))
    except ValueError as e:
        raise ValueError("st.Taylor() through the partly lit range with p_hat off the Z axis "
                         "runs in p_hat's pole frame, and reports phi and psi on the branch "
                         f"that the nutation band allows; here: {e}") from e
    return M, yp0, br


def pole_frame_mean_rates(sc, y0, p_hat, P):
    """The default mean rates (W_phi, W_psi) of :func:`pole_frame_taylor_forms`' state: those of
    default_mean_rates for the pole-frame state, p_hat = +Z (rad/s)."""
    from symtop_gen.models.pole_frame import rotation_to_pole, state_to_pole
    M, _ = rotation_to_pole(p_hat)
    return default_mean_rates(sc, state_to_pole(y0, M), np.array([0.0, 0.0, 1.0]), P)


def pole_frame_taylor_forms(sc, y0, p_hat, P, order, w):
    """:func:`partly_lit_taylor_forms` for any fixed p_hat (beyond the memo).  The torque depends
    on p_hat in body components only, so the motion in the frame whose Z axis is p_hat (R_pole =
    R_ref M^T) is the same motion: the forms run there with p_hat = +Z (w: that state's mean
    rates, :func:`pole_frame_mean_rates`), and each form's to_plain maps back to the reference
    frame (pole_frame.to_reference_columns, phi and psi on the continuous branch of y0).
    Raises ValueError where that branch does not exist (the nutation band reaches the reference
    Z axis)."""
    import dataclasses

    from symtop_gen.models.pole_frame import to_plain_in_reference
    M, yp0, br = _pole_start(sc, y0, p_hat, P)
    forms, start = partly_lit_taylor_forms(sc, yp0, np.array([0.0, 0.0, 1.0]), P, order, w)
    return {k: dataclasses.replace(f, to_plain=to_plain_in_reference(f.to_plain, M, br))
            for k, f in forms.items()}, start
