"""Taylor-mode recurrences of the symmetric top under several tabulated pressure fields at once,
on the scaled state (beyond the memo; the memo's empty section 6): what ``python -m
symtop_gen.derive`` emits into generated/taylor_fields.py.

The right-hand side is that of symtop_gen.models.fields (``rhs_fields``): memo eq. (18) with
K = sum_f K_f, each field's fully lit shield torque (memo eqs. 47 + 49, written
K_f = P_f (k1_f u_f + k0_f)(z_hat x p_hat_body,f) with u_f = z_hat . p_hat_body,f) taken at the
field's own pressure P_f(t), direction p_hat_f(t) and optics (k1_f, k0_f), on the scaled state
of derive/scaled_state.py (phi = v + W_phi t, psi = u + W_psi t).

Superposition.  Euler's equations are linear in the torque, and the torque enters generated
rhs_scaled only through P (k1 p_z + k0)(z_hat x p_body).  So rhs_scaled's accelerations are
affine in P (``linearity_residuals`` proves d^2/dP^2 = 0 exactly), and for m fields

    a(K_1 + ... + K_m) = a(0) + sum_f (a(K_f) - a(0)),

each a(K_f) rhs_scaled's expression with (p_X, p_Y, p_Z, P, k1, k0) -> field f's.  Nothing of
the memo is typed here: the expressions are generated rhs_scaled's own.

The fields in time.  Between two grid nodes a field's series is a polynomial in
tau_f = t - t_f of degree <= 3 (linear or Catmull-Rom interpolation,
symtop_gen.environment.noise): P_f = a_P0 + a_P1 tau + a_P2 tau^2 + a_P3 tau^3, and its
direction the normalized polynomial vector q_f(tau)/|q_f(tau)| (symtop_gen.environment.pressure
normalizes the interpolated direction).  These are auxiliary series of the kernel
(derive.taylor.decompose's aux): tau^2 and tau^3 are two Cauchy products shared by the four
polynomials, |q_f| a square root.  The coefficients are parameters, set for the cell the step
starts in by the runtime (symtop_gen.models.fields_taylor); the Taylor propagator never steps
over a node (its ``stops``), so within a step the series are exact.

The spin rate is no state.  Every field's torque has no body-z part, so the axial body rate
Omega_z = psi' + phi' cos(theta) is a constant of the motion (memo eqs. 19-20;
``axial_integral_residual`` proves d Omega_z/dt = 0 along these equations) and
u' = psi' - W_psi follows from it (``spin_rate_axial``), as in derive/taylor_sunline.py: the
phase psi = u + W_psi t then drifts only through phi' and theta.  Carrying u' as a state let its
truncation error integrate into the phase: over 30 days at tol 1e-15 the phase error was
3.5e-10 rad with u' carried (heyoka.py, on the body rate, 7e-14 rad in the same steps).

Kernels (FIELD_COUNTS): one per number of fields m, 1 and 2 (sunlight, and sunlight plus the
solar wind of the memo's section 6).

Parameters (``params(m)``): I_xy, I_z, then per field f (k1_f, k0_f, t_f, a_P0..3, a_X0..3,
a_Y0..3, a_Z0..3), then W_phi, W_psi, Omega_z.  State: STATE = (v, theta, u, v', theta').
"""
from functools import lru_cache

import sympy as sp

from symtop_gen.derive import symbols as S
from symtop_gen.derive.codegen import INERTIA, KC0, KC1, P_REF, _src
from symtop_gen.derive.scaled_state import MEAN_RATES, SCALED_STATE, substitution

STATE = SCALED_STATE[:5]

FIELD_COUNTS = (1, 2)
#: field count -> the orders its kernel is also emitted unrolled for (straight-line code, about
#: 2x faster per step; each order compiles for 20-35 s at its first use): those of the
#: tolerances 1e-12, 1e-13 and 1e-14, for sunlight and the solar wind together
UNROLLED = {2: (15, 16, 18)}
#: the per-field parameter names, in order (the cell's polynomial coefficients in tau = t - t_f)
FIELD_PARAM_NAMES = (("k1", "k0", "t_c") + tuple(f"a_P{j}" for j in range(4))
                     + tuple(f"a_{c}{j}" for c in "XYZ" for j in range(4)))
PER_FIELD = len(FIELD_PARAM_NAMES)


def name(m):
    return f"taylor_fields_{m}"


@lru_cache(maxsize=None)
def field_symbols(f):
    """Field f's parameters (as FIELD_PARAM_NAMES) and its series symbols (P, p_X, p_Y, p_Z)."""
    pars = tuple(sp.Symbol(f"{n}_f{f}", real=True) for n in FIELD_PARAM_NAMES)
    series = tuple(sp.Symbol(f"{n}_f{f}", real=True) for n in ("P", "p_X", "p_Y", "p_Z"))
    return pars, series


def params(m):
    """The kernel's parameter symbols for m fields: INERTIA, the fields', MEAN_RATES, Omega_z."""
    return INERTIA + sum((field_symbols(f)[0] for f in range(m)), ()) + MEAN_RATES + (S.Om_z,)


def param_names(m):
    return (("I_xy", "I_z") + tuple(f"{n}[{f}]" for f in range(m) for n in FIELD_PARAM_NAMES)
            + ("W_phi", "W_psi", "Omega_z"))


@lru_cache(maxsize=None)
def spin_rate_axial():
    """u' = psi' - W_psi on the scaled state, psi' solved from the axial body rate
    Omega_z = S.Om_z (derive/rigid_body.axial_rate, memo eqs. 19-20)."""
    from symtop_gen.derive.rigid_body import axial_rate
    sol = sp.solve(sp.Eq(axial_rate(), S.Om_z), S.dpsi)
    if len(sol) != 1:
        raise AssertionError(f"psi' from Omega_z: {sol}")
    return sp.expand(sol[0].xreplace(substitution()) - MEAN_RATES[1])


def axial_integral_residual(m):
    """d Omega_z/dt along outputs(m) (six expressions, u' a state): must vanish identically
    (every field's torque has no body-z part)."""
    from symtop_gen.derive.rigid_body import axial_rate
    from symtop_gen.derive.verify import trig_poly_zero
    w = axial_rate().xreplace(substitution())
    out = outputs(m)
    d = sum(sp.diff(w, x) * e for x, e in zip(SCALED_STATE, out)) + sp.diff(w, S.t)
    return trig_poly_zero(sp.together(sp.expand(d)))


def _single():
    from symtop_gen.derive.emit_scaled_state import scaled_rhs_outputs
    return [sp.sympify(e) for e in scaled_rhs_outputs()]


def linearity_residuals():
    """d^2/dP^2 of each of rhs_scaled's six expressions, brought over one denominator: each
    numerator must vanish identically (the accelerations are affine in the torque)."""
    return [sp.expand(sp.fraction(sp.together(sp.diff(e, S.P, 2)))[0]) for e in _single()]


@lru_cache(maxsize=None)
def outputs(m, named=True):
    """d/dt SCALED_STATE under m fields: a(0) + sum_f (a(K_f) - a(0)) of rhs_scaled's
    expressions (module docstring).  ``named``: each field's P, p_hat as its series symbols
    (field_symbols); else as their expressions in t (``series_expressions``)."""
    single = _single()
    zero = [e.xreplace({S.P: 0}) for e in single]
    out = list(zero)
    for f in range(m):
        pars, (P, pX, pY, pZ) = field_symbols(f)
        rep = {S.p_X: pX, S.p_Y: pY, S.p_Z: pZ, S.P: P, KC1: pars[0], KC0: pars[1]}
        for i in range(3, 6):
            out[i] = out[i] + (single[i].xreplace(rep) - zero[i])
    if not named:
        sub = dict(series_expressions(m))
        out = [e.xreplace(sub) for e in out]
    return tuple(out)


def series_expressions(m):
    """[(series symbol, expression in t)]: each field's P and normalized direction as
    polynomials in tau = t - t_f (module docstring)."""
    out = []
    for f in range(m):
        pars, (P, pX, pY, pZ) = field_symbols(f)
        tau = S.t - pars[2]
        a = pars[3:]

        def poly(c):
            return a[4 * c] + a[4 * c + 1] * tau + a[4 * c + 2] * tau ** 2 + a[4 * c + 3] * tau ** 3

        qX, qY, qZ = poly(1), poly(2), poly(3)
        nrm = sp.sqrt(qX ** 2 + qY ** 2 + qZ ** 2)
        out += [(P, poly(0)), (pX, qX / nrm), (pY, qY / nrm), (pZ, qZ / nrm)]
    return out


def _series_symbols(m):
    return tuple(s for f in range(m) for s in field_symbols(f)[1])


def _pieces(m):
    """[(name, five expressions)]: d/dt STATE split into the summands of outputs(m): the
    torque-free part (rhs_scaled at P = 0, with u' = spin_rate_axial()) and, per field, its
    torque's part a(K_f) - a(0) of (v'', theta'') (0 for the angles)."""
    single = _single()
    du = SCALED_STATE[5]
    ax = {du: spin_rate_axial()}
    zero = [e.xreplace({S.P: 0}) for e in single]
    out = [("torque_free", tuple(e.xreplace(ax) for e in zero[:5]))]
    for f in range(m):
        pars, (P, pX, pY, pZ) = field_symbols(f)
        rep = {S.p_X: pX, S.p_Y: pY, S.p_Z: pZ, S.P: P, KC1: pars[0], KC0: pars[1]}
        out.append((f"field_{f}", (sp.S.Zero,) * 3 + tuple(
            (single[i].xreplace(rep) - zero[i]).xreplace(ax) for i in (3, 4))))
    return out


@lru_cache(maxsize=None)
def _rewritten(m):
    """Each piece of ``_pieces`` rewritten exactly for the recurrences (derive.taylor.rewrite,
    two accelerations: u' is no state).  Rewritten apart, the pieces keep each field's torque
    its own factored form (rewritten as one sum they are brought over one denominator, which
    costs products between the fields' series)."""
    from symtop_gen.derive.taylor import rewrite
    pars = params(m) + _series_symbols(m)
    return [rewrite(list(e), STATE, pars, spin_rate=False)[1] for _, e in _pieces(m)]


@lru_cache(maxsize=None)
def taylor_form(m):
    """(phi_dd, expressions): d/dt STATE as the sum of the rewritten pieces (``_rewritten``),
    the fields' series as symbols (phi_dd is not used: no psi'')."""
    parts = _rewritten(m)
    out = list(parts[0][:3]) + [sp.Add(*(e[i] for e in parts)) for i in (3, 4)]
    return sp.Symbol("phi_dd", real=True), out


def reference(m):
    """d/dt STATE under m fields from outputs(m) (u' = spin_rate_axial())."""
    ax = {SCALED_STATE[5]: spin_rate_axial()}
    return [e.xreplace(ax) for e in outputs(m)[:5]]


def check_rewrite(m):
    """(ok, residuals): each rewritten piece equals its piece exactly, the pieces sum to
    ``reference(m)``, and the assembled form equals it."""
    res = []
    for new, (_, old) in zip(_rewritten(m), _pieces(m)):
        res += _residuals(new, old)
    ref = reference(m)
    res += [sp.expand(sum(p[1][i] for p in _pieces(m)) - ref[i]) == 0 for i in range(5)]
    res += _residuals(taylor_form(m)[1], ref)
    return all(r is True for r in res), res


def _residuals(new, old):
    """derive.taylor.rewrite_residuals for five expressions (no phi_dd)."""
    from symtop_gen.derive.taylor import rewrite_residuals
    pad = [sp.S.Zero]
    return rewrite_residuals(sp.Symbol("phi_dd", real=True), list(new) + pad,
                             list(old) + pad)[:5]


@lru_cache(maxsize=None)
def decomposition(m):
    from symtop_gen.derive.taylor import decompose
    return decompose(*taylor_form(m), STATE, params(m), aux=tuple(series_expressions(m)))


def kernel(m):
    from symtop_gen.derive.taylor import TaylorKernel
    doc = ("memo eq. (18) with the summed fully lit shield torques of m = "
           f"{m} tabulated fields (memo eqs. 47 + 49 for each) in the scaled state (beyond the "
           "memo; derive/taylor_fields.py): the normalized Taylor coefficients C[i, k] = "
           "x_i^(k)(t)/k!, k = 0..order, of the state x = (v, theta, u, v', theta') at y, "
           "time t, p = PARAMS[m] (psi' from the axial body rate Omega_z); each field's P and "
           "direction the polynomials in t - t_f of its grid cell")
    return TaylorKernel(name(m), lambda: decomposition(m), STATE, params(m), doc)


def unrolled_kernels():
    """The kernels of UNROLLED as straight-line code (derive.taylor.UnrolledTaylorKernel)."""
    from symtop_gen.derive.taylor import UnrolledTaylorKernel
    return [UnrolledTaylorKernel(name(m), n, lambda m=m: decomposition(m), STATE, params(m),
                                 f"memo eq. (18) with the summed torques of {m} tabulated "
                                 "fields; beyond the memo")
            for m, orders in UNROLLED.items() for n in orders]


def module_taylor_fields():
    """generated/taylor_fields.py: the fields' Taylor recurrences, one kernel per field count
    (and the unrolled ones of UNROLLED)."""
    ks = [kernel(m) for m in FIELD_COUNTS]
    for m, k in zip(FIELD_COUNTS, ks):
        k.render()
        ok, res = check_rewrite(m)
        if not ok:
            raise AssertionError(f"{k.name}: Taylor rewrite differs from the fields' RHS: {res}")
    from symtop_gen.codegen.emitter import Function
    from symtop_gen.derive.scaled_state import to_plain
    consts = {"STATE": ("v", "theta", "u", "dv", "dtheta"),
              "FIELD_COUNTS": FIELD_COUNTS,
              "FIELD_PARAMS": FIELD_PARAM_NAMES,
              "PARAMS": {m: param_names(m) for m in FIELD_COUNTS},
              "UNROLLED": UNROLLED,
              "N_ROWS": max(k.n_rows for k in ks),
              "OPERATIONS": {k.name: tuple(sorted(k.counts.items())) for k in ks}}
    return ("Taylor-method recurrences of the symmetric top under m tabulated pressure fields "
            "(memo eq. 18 with the summed torques of eqs. 47 + 49, beyond the memo) on the "
            "scaled state; see derive/taylor_fields.py.  N_ROWS rows of work space serve every "
            "kernel.", ks + [
                Function("to_plain_axial", "out = the plain state (phi, theta, psi, phi', "
                         "theta', psi') of the kernels' state y at time t, w = (W_phi, W_psi, "
                         "Omega_z): psi' from the axial body rate (memo eq. 20).",
                         [("t", S.t), ("y", STATE), ("w", MEAN_RATES + (S.Om_z,))],
                         to_plain()[:5] + [spin_rate_axial() + MEAN_RATES[1]])]
            + unrolled_kernels(),
            _src("rotations", "kinematics", "rigid_body", "cone_geometry", "surface_force",
                 "cone_torque", "flattop_torque", "codegen", "verify", "scaled_state",
                 "emit_scaled_state", "taylor", "taylor_fields"),
            consts)


def check_rows():
    """make check rows (beyond the memo): superposition holds (the accelerations are affine in
    the torque) and each kernel's rewrite is exact."""
    from symtop_gen.derive.verify import Row
    lin = linearity_residuals()
    ok = all(r == 0 for r in lin)
    rows = [Row("taylor-fields-superposition", "rhs_scaled's accelerations are affine in the "
                "pressure P (d^2/dP^2 = 0): the torques of several fields add (memo eq. 18 with "
                "K = sum_f K_f)", "agrees" if ok else "erratum",
                "identically" if ok else "does not vanish")]
    ok = all(axial_integral_residual(m) for m in FIELD_COUNTS)
    rows.append(Row("taylor-fields-axial", "d Omega_z/dt = 0 under the summed fields' torques "
                    "(psi' from Omega_z; memo eqs. 19-20)", "agrees" if ok else "erratum",
                    "identically (mod sin^2 + cos^2 = 1)" if ok else "does not vanish"))
    res = {m: check_rewrite(m) for m in FIELD_COUNTS}
    ok = all(r[0] for r in res.values())
    rows.append(Row("taylor-fields", "Taylor form of the fields' RHS on the scaled state (memo "
                    "eq. 18 with the summed torques of eqs. 47 + 49) = the RHS it was built from",
                    "agrees" if ok else "erratum",
                    "identically (mod sin^2 + cos^2 = 1)" if ok else f"differs: {res}"))
    return rows
