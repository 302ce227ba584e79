"""Taylor-mode recurrences of the symmetric top under the partly lit shield, p_hat along the
reference Z axis, on the scaled state (beyond the memo): what ``python -m symtop_gen.derive``
emits into generated/taylor_partly_lit.py.

The right-hand side is memo eq. (18) with the torque of derive/partly_lit.py for a cone whose
top side is partly in shade (the lit-arc closed form) plus the flat top (memo eq. 49), as
generated rhs_symtop_any (derive/emit_partly_lit.py) emits it, on the scaled state of
derive/scaled_state.py (phi = v + W_phi t, psi = u + W_psi t).

Form.  Every torque here is kappa (z_hat x p_body) (derive/partly_lit.py: the lit arc is
symmetric about the Sun side), so the accelerations are rhs_scaled's with the fully lit
coefficient P (k1 p_z + k0) replaced by kappa; they are rewritten exactly as the fully lit ones
(derive/taylor.py ``rewrite``, proved by ``rewrite_residuals``) with kappa a symbol, and kappa is
one auxiliary series.  With p_hat = (0, 0, p_Z), |p_Z| = 1, the body components are
p_z = p_Z cos(theta) and q = sqrt(p_x^2 + p_y^2) = sin(theta) (0 < theta < pi), so kappa is a
function of theta alone:

    c* = -tan(alpha) p_z / q = cos(gamma_d),   gamma_d = acos(c*),
    sin(gamma_d) = sqrt(cos^2(alpha) q^2 - sin^2(alpha) p_z^2) / (cos(alpha) q),
    kappa = (1 - gamma_d/pi) k_full + sin(gamma_d) (B0 + B1 cos(gamma_d) + B2 sin^2(gamma_d)) + k_top

(derive/partly_lit.py's partial_terms and full_coefficient, flattop_torque's top term).  Its
decomposition needs the elementary operations sqrt and asin (acos = pi/2 - asin) of
derive/taylor.py.  Valid strictly inside the partly lit range (0 < gamma_d < pi, the top lit):
at the boundary Sun angle = alpha, sin(gamma_d) = 0 is a square-root branch point (the torque
is C^1 there, not analytic), so the series' radius of convergence is the distance to it; the
Taylor propagator therefore never starts this kernel on the boundary (see
symtop_gen/models/scaled.py ``partly_lit_taylor_forms``), and limits its steps by the radius of
convergence of each sqrt row (BRANCH_ROWS: both vanish on the boundary), not only by the
state's: the dark-arc correction is so small a part of the state that the state's coefficients
alone would let a step run past the branch point.

Parameters: TAYLOR_PARTLY_LIT_PARAMS = SCALED_PARAMS + GEOM (p_X, p_Y, k1, k0 not read).
"""
from functools import lru_cache

import sympy as sp

from symtop_gen.derive import symbols as S
from symtop_gen.derive.codegen import GEOM, GEOM_NAMES, KC0, KC1, _src
from symtop_gen.derive.emit_scaled_state import SCALED_PARAM_NAMES, SCALED_PARAMS, scaled_rhs_outputs
from symtop_gen.derive.scaled_state import SCALED_STATE

KAPPA = sp.Symbol("kappa", real=True)
TAYLOR_PARTLY_LIT_PARAMS = SCALED_PARAMS + GEOM
TAYLOR_PARTLY_LIT_PARAM_NAMES = SCALED_PARAM_NAMES + GEOM_NAMES
NAME = "taylor_partly_lit_z"


def accelerations_with_kappa():
    """rhs_scaled's six expressions, p_hat along Z, with the torque coefficient P (k1 p_z + k0)
    replaced by the symbol KAPPA (memo eqs. 18, 51-54 for a torque kappa (z_hat x p_body))."""
    sub = {S.p_X: 0, S.p_Y: 0}
    out = [sp.sympify(e).xreplace(sub) for e in scaled_rhs_outputs()]
    # P enters rhs_scaled only through the torque P (k1 p_z + k0): P -> 1, k1 -> 0, k0 -> kappa
    rep = {S.P: 1, KC1: 0, KC0: KAPPA}
    return [sp.expand(e.xreplace(rep)) if i >= 3 else e.xreplace(rep) for i, e in enumerate(out)]


def kappa_z():
    """kappa(theta) of the partly lit cone plus the lit flat top for p_hat = (0, 0, p_Z),
    |p_Z| = 1 (derive/partly_lit.py partial_coefficient with gamma_d = acos(c*), plus the top's
    coefficient, memo eq. 49)."""
    from symtop_gen.derive.cone_torque import torque_scalar
    from symtop_gen.derive.flattop_torque import top_torque
    from symtop_gen.derive.partly_lit import full_coefficient, partial_terms, q
    th = SCALED_STATE[1]
    pz, qq = S.p_Z * sp.cos(th), sp.sin(th)
    ca, sa = sp.cos(S.alpha), sp.sin(S.alpha)
    cstar = -sp.tan(S.alpha) * pz / qq
    sd = sp.sqrt(ca ** 2 * qq ** 2 - sa ** 2 * pz ** 2) / (ca * qq)
    gd = sp.acos(cstar)
    B0, B1, B2 = partial_terms(S.A_C, S.D_C)
    body = {S.p_bz: pz, q: qq}
    kfull = full_coefficient(S.A_C, S.D_C)
    k_part = ((1 - gd / sp.pi) * kfull.xreplace(body)
              + sd * (B0.xreplace(body) + B1.xreplace(body) * cstar + B2.xreplace(body) * sd ** 2))
    k_top = torque_scalar(top_torque(S.A_T, S.D_T)).xreplace({S.p_bx: 0, S.p_by: 0}).xreplace(body)
    k = k_part + k_top
    left = k.free_symbols - set(TAYLOR_PARTLY_LIT_PARAMS) - {th}
    if left:
        raise AssertionError(f"kappa depends on {left}")
    return k


@lru_cache(maxsize=None)
def taylor_form():
    """(phi_dd, [6 expressions]) with KAPPA a symbol: the exact rewrite of derive/taylor.py of
    accelerations_with_kappa (memo eqs. 18, 51-54 with kappa for the torque coefficient; psi''
    via the axial integral, memo eq. 20; beyond the memo)."""
    from symtop_gen.derive.taylor import rewrite
    return rewrite(accelerations_with_kappa(), params=SCALED_PARAMS + (KAPPA,))


def check_rewrite():
    """True when the rewritten outputs equal accelerations_with_kappa (exactly, mod
    sin^2 + cos^2 = 1)."""
    from symtop_gen.derive.taylor import rewrite_residuals
    res = rewrite_residuals(*taylor_form(), accelerations_with_kappa())
    return res == [True] * 6, res


@lru_cache(maxsize=None)
def decomposition():
    """(Decomposition, output handles) of the partly lit RHS (beyond the memo): KAPPA = kappa_z()
    decomposed first (sqrt, asin, products, quotients), then the rewritten accelerations."""
    from symtop_gen.derive.taylor import decompose
    phi_dd, outs = taylor_form()
    return decompose(phi_dd, outs, SCALED_STATE, TAYLOR_PARTLY_LIT_PARAMS,
                     aux=[(KAPPA, kappa_z())])


def module_taylor_partly_lit():
    """generated/taylor_partly_lit.py: the partly lit Taylor recurrences (p_hat along Z)."""
    from symtop_gen.derive.taylor import TaylorKernel
    k = TaylorKernel(NAME, decomposed=decomposition, state=SCALED_STATE,
                     params=TAYLOR_PARTLY_LIT_PARAMS,
                     doc="memo eq. (18) with the partly lit cone torque (derive/partly_lit.py) "
                         "and the flat top (memo eq. 49), p_hat = (0, 0, p_Z) along the "
                         "reference Z axis, in the scaled state (beyond the memo): the "
                         "normalized Taylor coefficients C[i, k] = x_i^(k)(t)/k!, k = 0..order, "
                         "of x = (v, theta, u, v', theta', u') at y, time t, p = "
                         "TAYLOR_PARTLY_LIT_PARAMS (p[2], p[3], p[6], p[7] not read); valid "
                         "strictly inside the partly lit range (Sun angle between alpha and "
                         "90 deg)")
    k.render()
    ok, res = check_rewrite()
    if not ok:
        raise AssertionError(f"{NAME}: Taylor rewrite differs from rhs_scaled: {res}")
    d, _ = decomposition()
    consts = {"SCALED_STATE": ("v", "theta", "u", "dv", "dtheta", "du"),
              "TAYLOR_PARTLY_LIT_PARAMS": TAYLOR_PARTLY_LIT_PARAM_NAMES,
              "N_ROWS": k.n_rows,
              "BRANCH_ROWS": {k.name: tuple(rows[0] for kind, _, rows in d.nodes
                                            if kind == "sqrt")},
              "OPERATIONS": {k.name: tuple(sorted(k.counts.items()))}}
    return ("Taylor-method recurrences of the symmetric top under the partly lit shield, p_hat "
            "along Z, in the scaled state: memo eq. (18) with the torque of derive/partly_lit.py "
            "(beyond the memo); see derive/taylor_partly_lit.py.", [k],
            _src("rotations", "kinematics", "rigid_body", "cone_geometry", "surface_force",
                 "cone_torque", "flattop_torque", "codegen", "verify", "scaled_state",
                 "emit_scaled_state", "partly_lit", "taylor", "taylor_partly_lit"),
            consts)


def check_rows():
    """The rewrite used for the partly lit recurrences is exact (make check, beyond the memo)."""
    from symtop_gen.derive.verify import Row
    ok, res = check_rewrite()
    return [Row("taylor-pl", "partly lit Taylor form (memo eq. 18, torque kappa (z_hat x p_body) "
                "of derive/partly_lit.py) = rhs_scaled with kappa for P (k1 p_z + k0)",
                "agrees" if ok else "erratum",
                "identically (mod sin^2 + cos^2 = 1)" if ok else f"differs: {res}")]
