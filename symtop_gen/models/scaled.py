"""The detrended ("scaled") state of the memo's model, and its Taylor form.

generated/scaled_state.py's ``rhs_scaled`` is memo eqs. (18), (51)-(54) on the state
(v, theta, u, v', theta', u') with phi = v + W_phi t, psi = u + W_psi t (derive/scaled_state.py).
With the mean rates taken out the angles stay small, so the error norm is no longer swamped by
psi (~1.6e5 rad after a year for a 20-minute spinner) and the round-off no longer grows with it.
The fixed-Sun System (symtop_gen.models.fixed_sun) offers it as its fully lit form's emitted
detrended form (:func:`detrended_form`) and as its Taylor form (:func:`taylor_form`); the
propagators (DOP853(state="scaled"), Taylor) run them and report the plain state.

Default mean rates: W_phi = memo eq. (57) (``precession_rate``) at the initial state for the
specular model with P > 0, else the initial phi'; W_psi from the axial integral (memo eq. 20).
Any constant rates are exact (the substitution is an identity); good ones keep v, u small.
"""

import numba
import numpy as np

from symtop_gen.generated import scaled_state as GX
from symtop_gen.generated import taylor_scaled as GT
from symtop_gen.models.shield import EVENT_NAMES, N_P, invariants, params_vector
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


def default_mean_rates(sc, y0, p_hat, P, fully_lit=True):
    """(W_phi, W_psi), rad/s: eq. (57) at y0 (specular, P > 0, the shield fully lit at y0;
    else y0's phi') and the axial integral's spin rate."""
    w_phi = float(y0[3])
    if fully_lit and P > 0 and not (sc.diffuse_cone or sc.diffuse_top) and y0[5] != 0.0:
        w_phi = precession_rate(sc, y0[1], y0[5], p_hat, P, phi=y0[0])
    w_psi = float(GX.spin_mean_rate(float(y0[1]), float(invariants(sc, y0)[0]), w_phi))
    return w_phi, w_psi


def plain_columns(t, ys, w):
    """The plain states (6, k) of the scaled states ys (6, k) at the times t (k,)."""
    y = np.empty_like(ys)
    col = np.empty(6)
    for j in range(ys.shape[1]):
        GX.to_plain(float(t[j]), np.ascontiguousarray(ys[:, j]), w, col)
        y[:, j] = col
    return y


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
    return TaylorForm(kernel, GT.N_ROWS, events, EVENT_NAMES, p, ys0, w, _to_plain_columns(w))
