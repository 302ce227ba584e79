"""The memo's model: the symmetric top under a fixed pressure direction p_hat (memo eqs. 18,
51-54), compiled to a :class:`~symtop_gen.models.system.System`.

No physics here: the right-hand sides and events are generated (``fully_lit_functions``,
generated/partly_lit.py); this module validates the state against the model, picks the torque
form and says what happens at the lit / partly-lit boundary.

Forms of the System:

* ``fully_lit``  memo eqs. (18), (51)-(54) with the fully lit closed forms (eqs. 47, 49);
  events shield_partly_lit, top_unlit, theta_singular.
* ``partly_lit`` (with ``partly_lit="continue"``) the lit-arc closed form (generated
  rhs_symtop_any); events shield_fully_lit, top_unlit, theta_singular.

At the boundary (Sun angle = alpha) the torque is C^1 but not C^2 (derive/partly_lit.py), so the
run restarts there on the other form: no step straddles the kink.  Each crossing is reported as
(t, "partly_lit" | "fully_lit"), the state entered.  The top going dark (Sun angle >= 90 deg)
stops the run (``top_unlit``): the model assumes the body is shielded, which is false there.
Extras: ``taylor`` (the generated Taylor recurrences of the fully lit form, on the detrended
state), ``taylor_forms`` (with partly_lit "continue" and P > 0: the fully lit and partly lit
recurrences and the bridge between them, symtop_gen.models.scaled ``partly_lit_taylor_forms``;
p_hat off Z: the same in p_hat's pole frame, ``pole_frame_taylor_forms``, with its own mean
rates ``taylor_forms_mean_rates``), ``exact`` (the closed-form solution), ``mean_rates`` (memo eq. 57 and the axial
integral).
"""
import numpy as np

from symtop_gen.generated import partly_lit as GPL
from symtop_gen.models.shield import (EVENT_NAMES, _drift, body_direction, check_lit,
                                      fully_lit_functions, params_vector)
from symtop_gen.models.spacecraft import check_state
from symtop_gen.models.system import RESTART, Form, System, Transition

PARTLY_LIT_EVENT_NAMES = ("shield_fully_lit", "top_unlit", "theta_singular")


def system(sc, env, y0, options):
    """The System of the symmetric top ``sc`` under ``env`` (a FixedSun) from the Euler state
    y0 at t = 0 (memo eqs. 18, 51-54).

    Raises ValueError naming y0 when it is not a valid state or the model does not hold there
    (the top unlit; with partly_lit "stop", the shield not fully lit)."""
    from symtop_gen.models.partly_lit import lit_state, partly_lit_events
    y0 = check_state(y0, "y0")
    p_hat, P = env.p_hat, env.P
    cont = options.partly_lit == "continue"
    if P > 0:
        check_lit(sc, body_direction(y0[0], y0[1], y0[2], p_hat), "top" if cont else "total",
                  "y0 / p_hat")
    p = params_vector(sc, p_hat, P)
    rhs_fn, events_fn = fully_lit_functions(p_hat)
    forms = {"fully_lit": Form("fully_lit", rhs_fn, p, events=events_fn, event_names=EVENT_NAMES,
                               detrended=_detrended(sc, p_hat, P))}
    start = "fully_lit"
    if cont:
        forms["fully_lit"].on_event["shield_partly_lit"] = Transition(
            RESTART, "partly_lit", crossing="partly_lit", stall_reason="shield_boundary_grazing")
        forms["partly_lit"] = Form(
            "partly_lit", GPL.rhs_symtop_any, p, events=partly_lit_events,
            event_names=PARTLY_LIT_EVENT_NAMES,
            on_event={"shield_fully_lit": Transition(
                RESTART, "fully_lit", crossing="fully_lit",
                stall_reason="shield_boundary_grazing")})
        if P > 0 and lit_state(sc, body_direction(y0[0], y0[1], y0[2], p_hat)) != "fully_lit":
            start = "partly_lit"

    def drift(start_state, end_state, stats):
        return _drift(sc, start_state.y, end_state.y, P, p_hat)

    extras = {"exact": lambda: _exact_motion(sc, y0, p_hat, P),
              "mean_rates": lambda: _default_mean_rates(sc, y0, p_hat, P,
                                                        start == "fully_lit")}
    if start == "fully_lit":
        extras["taylor"] = lambda order, w: _taylor_form(sc, y0, p_hat, P, order, w)
    if cont and P > 0 and p_hat[0] == p_hat[1] == 0.0:
        extras["taylor_forms"] = lambda order, w: _taylor_forms(sc, y0, p_hat, P, order, w)
    elif cont and P > 0:
        extras["taylor_forms"] = lambda order, w: _pole_taylor_forms(sc, y0, p_hat, P, order, w)
        extras["taylor_forms_mean_rates"] = lambda: _pole_mean_rates(sc, y0, p_hat, P)
    return System(f"symmetric top in {env!r}", forms, start, y0, drift=drift, extras=extras,
                  crossing_message="crossed the lit / partly-lit boundary {n} times")


def _detrended(sc, p_hat, P):
    def build(w):
        from symtop_gen.models.scaled import detrended_form
        return detrended_form(sc, p_hat, P, w)
    return build


def _default_mean_rates(sc, y0, p_hat, P, fully_lit):
    from symtop_gen.models.scaled import default_mean_rates
    return default_mean_rates(sc, y0, p_hat, P, fully_lit)


def _taylor_form(sc, y0, p_hat, P, order, w):
    from symtop_gen.models.scaled import taylor_form
    return taylor_form(sc, y0, p_hat, P, order, w)


def _taylor_forms(sc, y0, p_hat, P, order, w):
    from symtop_gen.models.scaled import partly_lit_taylor_forms
    return partly_lit_taylor_forms(sc, y0, p_hat, P, order, w)


def _pole_taylor_forms(sc, y0, p_hat, P, order, w):
    from symtop_gen.models.scaled import pole_frame_taylor_forms
    return pole_frame_taylor_forms(sc, y0, p_hat, P, order, w)


def _pole_mean_rates(sc, y0, p_hat, P):
    from symtop_gen.models.scaled import pole_frame_mean_rates
    return pole_frame_mean_rates(sc, y0, p_hat, P)


def _exact_motion(sc, y0, p_hat, P):
    from symtop_gen.models.exact import exact_motion
    return exact_motion(sc, y0, p_hat, P)


__all__ = ["system", "PARTLY_LIT_EVENT_NAMES"]
