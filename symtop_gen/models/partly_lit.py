"""Runtime for the partly lit shield: which torque form holds at a state, the shadow arc, and
the events of a partly lit segment.

No physics here: the torques and right-hand sides are generated (generated/partly_lit.py from
derive/partly_lit.py).  The fixed-Sun System (symtop_gen.models.fixed_sun) has a partly lit form
built from these; a propagator restarts at every crossing of the boundary Sun angle = alpha
(located on the dense output to 1e-12 max(1, |t|) s), so no step straddles the kink (the torque
is C^1 but not C^2 across it: derive/partly_lit.py).  Each crossing is reported in
``SimulationResult.crossings`` as (t, "partly_lit" | "fully_lit"), the state entered.
"""

import numba
import numpy as np

from symtop_gen.generated import partly_lit as GPL
from symtop_gen.generated import shield_torque as GS
from symtop_gen.models.shield import N_P, validity_events



def shadow_arc(sc, pb):
    """(gamma0, gamma_d, lit fraction): the cone's dark arc is gamma0 -+ gamma_d (rad)."""
    out = np.empty(3)
    GPL.shadow_arc(np.asarray(pb, dtype=np.float64), sc.geom, out)
    return out


def lit_state(sc, pb):
    """"fully_lit", "partly_lit" or "top_unlit" (the flat top dark: outside the model)."""
    m = np.empty(2)
    GS.lit_margins(np.asarray(pb, dtype=np.float64), sc.geom, m)
    if m[1] <= 0.0:
        return "top_unlit"
    return "fully_lit" if m[0] > 0.0 else "partly_lit"


@numba.njit(cache=True)
def partly_lit_events(t, y, p, out):
    """Events of a partly lit segment (> 0 while it goes on): out[0] = -(min cos chi over the
    cone) (<= 0: fully lit again), out[1] = cos chi of the top, out[2] = |sin theta| - THETA_MIN."""
    validity_events(y, p[2:5], p[5], p[N_P:], out)
    out[0] = -out[0]
