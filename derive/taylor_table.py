"""Taylor-mode recurrences of a body of revolution whose k(u) is a cell of a table (beyond the
memo): what ``python -m symtop_gen.derive`` emits into generated/taylor_table.py.

A shape's shadowed k(u) (symtop_gen/models/shadow_table.py) is tabulated per piece of u between
singular points, and at run time each piece is cut into cells: with w = (u - a)/(b - a) the
lower half of the piece takes s = sqrt(w), the upper half s = sqrt(1 - w), each half is cut into
equal cells of s, and on a cell k is a degree-7 polynomial in the cell's x in [-1, 1].  Within
one cell that is

    k(u) = sum_{j=0..7} c_j X^j,   X = alpha sqrt(lambda_1 u + lambda_0) + gamma,

with (lambda_1, lambda_0) = (1/(b - a), -a/(b - a)) on the lower half and the negatives plus
(0, 1) on the upper, alpha = 2 sqrt(2) m (m cells per half) and gamma = -(2 j + 1) for cell j:
an analytic function of u on the cell and beyond it, up to the square root's branch point at
the piece's end (where k itself has its (u - a)^(1/2), (u - a)^(3/2) terms).  The torque is
K = P k(u) (z_hat x p_hat_body) (a body of revolution: none about its axis and none along p), so
the equations of motion are the memo's fully lit ones with the coefficient P (k1 u + k0)
replaced by kappa = P k(u):

* under a fixed Sun: derive/taylor_partly_lit.py's rewrite of memo eq. (18), (51)-(54) with the
  coefficient a symbol kappa (``taylor_partly_lit.taylor_form``, proved exact there);
* in the Sun-line frame: derive/taylor_sunline.py's body-rate form (the Kepler kernels' state
  v, theta, u, Omega_x, Omega_y and the true anomaly nu), whose equality with the Euler-rate
  form holds for every value of the parameters P, k1, k0 and every lambda'(t) (proved there,
  ``body_rate_residuals``), so P -> 1, k1 -> 0, k0 -> kappa in it is the torque
  kappa (1 AU / r)^2 (z_hat x p_body) exactly.  On the circular orbit the orbit's series
  lambda', lambda'', (1 AU/r)^2 are their e = 0 values n, 0, 1 (taylor_sunline.orbit_rates),
  constants, and nu' = n.  The body rate, not the Euler rates that the fully lit circular
  kernels integrate: for the spinner's shadowed Sun-line year its truncation errors are 10-20
  times smaller at the same tolerance and steps (tol 1e-13: 8.6e-10 / 5.3e-10 / 9.0e-9 rad in
  phi / theta / psi against 1.0e-8 / 5.8e-9 / 5.1e-7), so the grades are met one tolerance
  step looser (heyoka.py's body-rate model meets them at the same tolerances), for 14 series
  products and 3 sin/cos pairs per order against 13 and 2 (19 products before the Euler rates
  took the frame's turn in the nodal frame, taylor_sunline.frame_turn_rates).

kappa is one auxiliary series (Estrin's scheme on series, one sqrt), and u = p_Z cos(theta) for
p_hat = (0, 0, p_Z) along the (reference or Sun-line) Z axis, the only p_hat these kernels take.
The sqrt row is a BRANCH_ROW: the propagator limits each step by its radius of convergence, so
no step passes the piece's end.  The cell's coefficients are parameters: the runtime
(symtop_gen/models/shape_taylor.py) writes the current cell's into TABLE_SLOTS before each step
and moves to the next cell at its edges.

Parameters: the fully lit kernel's own (SCALED_PARAMS, TAYLOR_SUNLINE_PARAMS), then TABLE_SLOTS
= (lambda_1, lambda_0, alpha, gamma, c_0 .. c_7); P, k1, k0 of the head: P read, k1, k0 not.
"""
from functools import lru_cache

import sympy as sp

from symtop_gen.derive import symbols as S
from symtop_gen.derive.codegen import KC0, KC1, _src
from symtop_gen.derive.emit_scaled_state import SCALED_PARAM_NAMES, SCALED_PARAMS
from symtop_gen.derive.scaled_state import SCALED_STATE

LAM1, LAM0, ALPHA, GAMMA = sp.symbols("lambda_1 lambda_0 alpha_x gamma_x", real=True)
CELL = sp.symbols("c_0:8", real=True)
TABLE_SLOTS = (LAM1, LAM0, ALPHA, GAMMA) + CELL
TABLE_SLOT_NAMES = ("lambda_1", "lambda_0", "alpha_x", "gamma_x") + tuple(f"c_{j}" for j in
                                                                        range(8))
#: kernel name -> (the model, what it is for)
VARIANTS = {
    "taylor_table_z": ("fixed", "under a fixed Sun, p_hat = (0, 0, p_Z) along the reference Z "
                                "axis, on the scaled state (v, theta, u, v', theta', u')"),
    "taylor_table_sunline_circular_z": ("taylor_sunline_kepler_z",
                                        "in the Sun-line frame on the circular orbit, p_hat "
                                        "along its Z axis, state (v, theta, u, Omega_x, "
                                        "Omega_y, nu), the body rate (nu' = n_orb; e_orb not "
                                        "read)"),
    "taylor_table_sunline_kepler_z": ("taylor_sunline_kepler_z",
                                      "in the Sun-line frame on the Kepler orbit, p_hat along "
                                      "its Z axis, state (v, theta, u, Omega_x, Omega_y, nu)"),
}

#: kernel -> the orders it is also emitted unrolled for (straight-line code,
#: derive.taylor.UnrolledTaylorKernel, the sqrt row written to C too for the propagator's branch
#: limit): at the orders of the tolerances the bench's two grades need (Kepler orbit 1e-12 and
#: 1e-13, circular 1e-11 and 1e-13) and machine eps (the default).  A Kepler Sun-line year at
#: tol 1e-13 takes 0.72 of the looped kernel's time, after 21 s of compile at first use
UNROLLED = {"taylor_table_sunline_kepler_z": (15, 16, 20),
            "taylor_table_sunline_circular_z": (14, 16, 20)}


def circular(variant):
    """The Sun-line variant runs on the circular orbit (its orbit series constants)."""
    return variant == "taylor_table_sunline_circular_z"


def cell_polynomial(u):
    """k(u) on one cell of the table's runtime form (module docstring), by Estrin's scheme in X
    as the runtime's table_value sums it: (c_0 + c_1 X) + X^2 (c_2 + c_3 X) + X^4 ((c_4 + c_5 X)
    + X^2 (c_6 + c_7 X)).  On series that is 2 squares (X^2, X^4) and 3 products, where Horner's
    scheme takes 7 products: the linear factors c + c' X cost no product."""
    X = ALPHA * sp.sqrt(LAM1 * u + LAM0) + GAMMA
    c = CELL
    X2 = X ** 2
    X4 = X ** 4
    return ((c[0] + c[1] * X) + X2 * (c[2] + c[3] * X)
            + X4 * ((c[4] + c[5] * X) + X2 * (c[6] + c[7] * X)))


def kappa():
    """kappa = P k(u) at u = p_Z cos(theta) (p_hat along Z; theta is row 1 of every state)."""
    return S.P * cell_polynomial(S.p_Z * sp.cos(SCALED_STATE[1]))


def _sunline(variant):
    from symtop_gen.derive import taylor_sunline as TS
    return TS, VARIANTS[variant][0]


def params(variant):
    if VARIANTS[variant][0] == "fixed":
        return SCALED_PARAMS + TABLE_SLOTS, SCALED_PARAM_NAMES + TABLE_SLOT_NAMES
    from symtop_gen.derive.taylor_sunline import TAYLOR_SUNLINE_PARAM_NAMES, TAYLOR_SUNLINE_PARAMS
    return TAYLOR_SUNLINE_PARAMS + TABLE_SLOTS, TAYLOR_SUNLINE_PARAM_NAMES + TABLE_SLOT_NAMES


def state(variant):
    if VARIANTS[variant][0] == "fixed":
        return SCALED_STATE
    TS, base = _sunline(variant)
    return TS._state(base)


#: the fully lit coefficient P (k1 u + k0) -> kappa (P enters the kernels only there)
def _to_kappa(KAPPA):
    return {S.P: 1, KC1: 0, KC0: KAPPA}


@lru_cache(maxsize=None)
def taylor_form(variant):
    """(phi_dd, expressions, KAPPA): the variant's rewritten outputs with the torque
    coefficient the symbol KAPPA (module docstring)."""
    from symtop_gen.derive import taylor_partly_lit as TPL
    if VARIANTS[variant][0] == "fixed":
        phi_dd, outs = TPL.taylor_form()
        return phi_dd, list(outs), TPL.KAPPA
    TS, base = _sunline(variant)
    phi_dd, outs = TS.taylor_form(base)
    rep = _to_kappa(TPL.KAPPA)
    if circular(variant):             # lambda', lambda'', (1 AU/r)^2 at e = 0: n, 0, 1
        rep.update(zip(TS.ORBIT_SYMBOLS, TS.orbit_rates("circular")))
    return phi_dd, [sp.sympify(e).xreplace(rep) for e in outs], TPL.KAPPA


def check_rewrite(variant):
    """(ok, residuals): the kappa form equals the RHS it comes from with P (k1 u + k0) -> kappa:
    under a fixed Sun taylor_partly_lit's proof; in the Sun-line frame the body-rate form
    checked against the Euler-rate one (taylor_sunline.body_rate_residuals, which hold for every
    P, k1, k0 and every lambda'(t)), and on the circular orbit its orbit series the e = 0 values
    of the Kepler orbit's (lambda' = n, lambda'' = 0, (1 AU/r)^2 = 1, free of nu)."""
    from symtop_gen.derive import taylor_partly_lit as TPL
    if VARIANTS[variant][0] == "fixed":
        return TPL.check_rewrite()
    TS, base = _sunline(variant)
    ok, res = TS.check_rewrite(base)
    if circular(variant):
        from symtop_gen.derive.earth_orbit import e_orb, n_orb
        kepler = [sp.simplify(e.subs(e_orb, 0)) for e in TS.orbit_rates_nu()]
        res = list(res) + [kepler == [n_orb, 0, 1]]
        ok = ok and res[-1]
    return ok, res


@lru_cache(maxsize=None)
def decomposition(variant):
    """(Decomposition, output handles): kappa (the cell's polynomial, one sqrt) decomposed
    first, then the rewritten outputs (and on the Kepler orbit the orbit's series)."""
    from symtop_gen.derive.taylor import decompose
    phi_dd, outs, KAPPA = taylor_form(variant)
    aux = [(KAPPA, kappa())]
    if VARIANTS[variant][0] != "fixed" and not circular(variant):
        TS, base = _sunline(variant)
        aux = list(TS._aux(base)) + aux
    return decompose(phi_dd, outs, state(variant), params(variant)[0], aux=aux)


def kernel(variant):
    from symtop_gen.derive.taylor import TaylorKernel
    names = ", ".join(str(s) for s in state(variant))
    doc = ("memo eq. (18) with the torque P k(u) (z_hat x p_hat_body), k a cell of a shape's "
           "table (derive/taylor_table.py; memo eqs. 51-54 with P (k1 u + k0) -> P k(u)), beyond "
           f"the memo: the normalized Taylor coefficients C[i, k] = x_i^(k)(t)/k!, k = 0..order, "
           f"of x = ({names}) at y, time t, p = the variant's PARAMS; "
           f"{VARIANTS[variant][1]}")
    return TaylorKernel(variant, lambda: decomposition(variant), state(variant),
                        params(variant)[0], doc)


def unrolled_kernels():
    """The kernels of UNROLLED as straight-line code, their sqrt row written to C too."""
    from symtop_gen.derive.taylor import UnrolledTaylorKernel
    out = []
    for v, orders in UNROLLED.items():
        d, _ = decomposition(v)
        rows = tuple(r[0] for kind, _, r in d.nodes if kind == "sqrt")
        out += [UnrolledTaylorKernel(v, n, lambda v=v: decomposition(v), state(v), params(v)[0],
                                     "memo eq. (18) with the torque P k(u) (z_hat x p_hat_body), "
                                     f"k a cell of a shape's table, {VARIANTS[v][1]}; beyond the "
                                     "memo", extra_rows=rows)
                for n in orders]
    return out


def module_taylor_table():
    """generated/taylor_table.py: the table-cell Taylor recurrences."""
    ks = [kernel(v) for v in VARIANTS]
    branch = {}
    for k in ks:
        k.render()
        ok, res = check_rewrite(k.name)
        if not ok:
            raise AssertionError(f"{k.name}: Taylor rewrite differs from its RHS: {res}")
        d, _ = decomposition(k.name)
        branch[k.name] = tuple(rows[0] for kind, _, rows in d.nodes if kind == "sqrt")
        if len(branch[k.name]) != 1:
            raise AssertionError(f"{k.name}: expected one sqrt row, got {branch[k.name]}")
    consts = {"PARAMS": {v: params(v)[1] for v in VARIANTS},
              "TABLE_SLOTS": TABLE_SLOT_NAMES,
              "SLOTS_AT": {v: len(params(v)[0]) - len(TABLE_SLOTS) for v in VARIANTS},
              "N_ROWS": max(k.n_rows for k in ks),
              "BRANCH_ROWS": branch,
              "UNROLLED": UNROLLED,
              "OPERATIONS": {k.name: tuple(sorted(k.counts.items())) for k in ks}}
    return ("Taylor-method recurrences of a body of revolution with k(u) a cell of its table "
            "(k a degree-7 polynomial in alpha sqrt(lambda_1 u + lambda_0) + gamma), p_hat "
            "along Z, under a fixed Sun and in the Sun-line frame (beyond the memo); see "
            "derive/taylor_table.py.", ks + unrolled_kernels(),
            _src("rotations", "kinematics", "rigid_body", "cone_geometry", "surface_force",
                 "cone_torque", "flattop_torque", "codegen", "verify", "scaled_state",
                 "emit_scaled_state", "partly_lit", "equations_of_motion", "sunline_frame",
                 "earth_orbit", "emit_sunline", "taylor", "taylor_partly_lit", "taylor_sunline",
                 "taylor_table"),
            consts)


def check_rows():
    """The table kernels' rewrites are exact (make check, beyond the memo)."""
    from symtop_gen.derive.verify import Row
    res = {v: check_rewrite(v) for v in VARIANTS}
    ok = all(r[0] for r in res.values())
    return [Row("taylor-table", "table-cell Taylor forms (memo eq. 18, fixed Sun and Sun-line "
                "frame, torque P k(u) (z_hat x p_body)) = the fully lit RHS with P (k1 u + k0) "
                "-> P k(u)", "agrees" if ok else "erratum",
                "identically (mod sin^2 + cos^2 = 1)" if ok else f"differs: {res}")]
