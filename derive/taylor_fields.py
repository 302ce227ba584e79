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

The state is the body rate, not the Euler rates.  The kernels integrate
(v, theta, u, Omega_x, Omega_y): the Euler angles on the scaled state and the body components
of the angular velocity (``body_rate_form``), with

* (phi', theta', psi') from the body rate by memo eq. (14) solved (``euler_rates``);
* (Omega_x', Omega_y') from Euler's equations (memo eq. 4, I = diag(I_xy, I_xy, I_z)) with the
  summed body-frame torque sum_f K_f, K_f = P_f (k1_f u_f + k0_f)(z_hat x p_body,f) and
  p_body,f = R(phi, theta, psi) p_hat_f (memo eq. 37) applied as R_z(psi) R_x(theta) R_z(phi)
  in turn (three plane rotations: 12 series products per field, against 27 for the matrix).

Every field's torque has no body-z part, so Omega_z' = 0 (``check_rows`` proves it) and the
axial body rate Omega_z is a parameter (memo eqs. 19-20), not a state.  The form is proved to be
the fields' right-hand side above (``equivalence_residuals``): along the Euler-rate form built
from generated rhs_scaled (``outputs``, with psi' from Omega_z, ``spin_rate_axial``), the body
rate of memo eq. (14) changes exactly as Euler's equations say, and the angles exactly as the
body rate says.

Why the body rate.  Both forms are the same ODE, but the Taylor method's truncation error is
not the same in them.  Measured on the fields bench's engineering run (30 days, sunlight and
the solar wind, tol 1e-12, the same 17280 steps in every variant, errors against a long-double
heyoka reference): theta's error is 1.2e-10 rad in the Euler-rate state (heyoka.py on that
state: 1.2e-10 as well) and 2.2e-12 rad in the body-rate state (heyoka.py, on its own model).
Earlier still, carrying u' as a state let its truncation error integrate into the phase (3.5e-10
rad over 30 days at tol 1e-15).

Kernels (FIELD_COUNTS): one per number of fields m, 1 and 2 (sunlight, and sunlight plus the
solar wind of the memo's section 6).

Parameters (``params(m)``): I_xy, I_z, then per field f (k1_f, k0_f, t_f, a_P0..3, a_X0..3,
a_Y0..3, a_Z0..3), then W_phi, W_psi, Omega_z.  State: STATE = (v, theta, u, Omega_x,
Omega_y).
"""
from functools import lru_cache

import sympy as sp

from symtop_gen.derive import symbols as S
from symtop_gen.derive.codegen import INERTIA, KC0, KC1, _src
from symtop_gen.derive.scaled_state import MEAN_RATES, SCALED_STATE, substitution

#: the kernels' state: the scaled angles and the body rate's x, y components
STATE = SCALED_STATE[:3] + (S.Om_x, S.Om_y)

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


@lru_cache(maxsize=None)
def euler_rates():
    """(phi', theta', psi') in the body rate (Omega_x, Omega_y, Omega_z) and the angles: memo
    eq. (14) (derive/kinematics.omega_body) solved for the Euler rates, its first two rows for
    (phi', theta') (psi' is not in them), then the third for psi' = Omega_z - phi' cos(theta)
    with phi' kept as the expression of the first (one shared subexpression)."""
    from symtop_gen.derive.kinematics import omega_body
    w = omega_body()
    sol = sp.solve([sp.Eq(w[0], S.Om_x), sp.Eq(w[1], S.Om_y)], [S.dphi, S.dtheta], dict=True)
    if len(sol) != 1:
        raise AssertionError(f"Euler rates from the body rate: {sol}")
    dphi, dth = (sp.factor(sp.trigsimp(sol[0][r])) for r in (S.dphi, S.dtheta))
    sol = sp.solve(sp.Eq(w[2], S.Om_z), S.dpsi)
    if len(sol) != 1:
        raise AssertionError(f"psi' from Omega_z: {sol}")
    return dphi, dth, sol[0].xreplace({S.dphi: dphi})


def body_direction(f):
    """p_body,f = R(phi, theta, psi) p_hat_f (memo eq. 37) as three plane rotations in turn,
    R_z(phi), then R_x(theta), then R_z(psi) (derive/rotations.R_euler's factors), field f's
    direction as its series symbols."""
    from symtop_gen.derive.rotations import R_x, R_z
    _, (_, pX, pY, pZ) = field_symbols(f)
    q = sp.Matrix([pX, pY, pZ])
    for R in (R_z(S.phi), R_x(S.theta), R_z(S.psi)):
        q = R * q
    return q


def body_torque(m):
    """The summed fully lit shield torque of m fields, body components, N m:
    sum_f P_f (k1_f u_f + k0_f)(z_hat x p_body,f), u_f = z_hat . p_body,f (memo eqs. 47 + 49 as
    derive/codegen.torque_coefficients writes them)."""
    K = sp.zeros(3, 1)
    z = sp.Matrix([0, 0, 1])
    for f in range(m):
        pars, (P, _, _, _) = field_symbols(f)
        pb = body_direction(f)
        K += P * (pars[0] * pb[2] + pars[1]) * z.cross(pb)
    return K


@lru_cache(maxsize=None)
def body_rate_accelerations(m):
    """(Omega_x', Omega_y', Omega_z'): Euler's equations (memo eq. 4, derive/rigid_body) of the
    symmetric top I = diag(I_xy, I_xy, I_z) solved for the body rate's derivative, then the
    torque ``body_torque(m)`` put in (after the solve, so that it keeps its factored form)."""
    from symtop_gen.derive.rigid_body import euler_equations
    res = euler_equations((S.I_xy, S.I_xy, S.I_z))
    dOm = (S.dOm_x, S.dOm_y, S.dOm_z)
    sol = sp.solve(list(res), list(dOm), dict=True)
    if len(sol) != 1:
        raise AssertionError(f"Euler's equations: {sol}")
    K = body_torque(m)
    return tuple(sol[0][d].xreplace({S.K_x: K[0], S.K_y: K[1], S.K_z: K[2]}) for d in dOm)


@lru_cache(maxsize=None)
def body_rate_form(m):
    """d/dt STATE under m fields (module docstring): (v', theta', u') from ``euler_rates`` less
    the mean rates, (Omega_x', Omega_y') from ``body_rate_accelerations``; on the scaled state
    (phi = v + W_phi t, psi = u + W_psi t), Omega_z a parameter."""
    from symtop_gen.derive.scaled_state import W_phi, W_psi
    rep = substitution()
    rates = euler_rates()
    acc = body_rate_accelerations(m)
    out = [rates[0] - W_phi, rates[1], rates[2] - W_psi, acc[0], acc[1]]
    return tuple(e.xreplace(rep) for e in out)


def to_plain_body():
    """(phi, theta, psi, phi', theta', psi') of STATE at time t, Omega_z a parameter."""
    from symtop_gen.derive.scaled_state import to_plain
    rep = substitution()
    return to_plain()[:3] + [e.xreplace(rep) for e in euler_rates()]


def from_plain_body():
    """STATE of the plain state (phi, theta, psi, phi', theta', psi') at time t: the scaled
    angles (derive/scaled_state.from_plain) and the body rate of memo eq. (14)."""
    from symtop_gen.derive.kinematics import omega_body
    from symtop_gen.derive.scaled_state import from_plain
    return from_plain()[:3] + list(omega_body()[:2])


def _plain(e):
    """e on the scaled state back in the plain angles (phi, psi): sin(v + W_phi t) -> sin(phi)."""
    from symtop_gen.derive.scaled_state import W_phi, W_psi, dv, u, v
    return sp.sympify(e).xreplace({v: S.phi - W_phi * S.t, u: S.psi - W_psi * S.t,
                                   dv: S.dphi - W_phi})


def reference(m):
    """d/dt (v, theta, u, v', theta') under m fields from outputs(m), the Euler-rate form built
    from generated rhs_scaled (u' = spin_rate_axial())."""
    ax = {SCALED_STATE[5]: spin_rate_axial()}
    return [e.xreplace(ax) for e in outputs(m)[:5]]


@lru_cache(maxsize=None)
def equivalence_residuals(m):
    """The body-rate form against the Euler-rate form ``reference(m)``, in the plain angles:
    with Omega = memo eq. (14) at the Euler-rate state, (1) the angles' rates of
    ``body_rate_form`` equal reference's, and (2) d Omega_x/dt, d Omega_y/dt along reference
    equal ``body_rate_form``'s.  Five booleans (each proved modulo sin^2 + cos^2 = 1, or None)."""
    from symtop_gen.derive.kinematics import omega_body
    from symtop_gen.derive.scaled_state import dv, u, v
    from symtop_gen.derive.verify import trig_poly_zero
    ref = [_plain(e) for e in reference(m)]          # (phi', theta', psi', phi'', theta'')
    psi_rate = ref[2] + MEAN_RATES[1]
    w = [e.xreplace({S.dpsi: psi_rate}) for e in omega_body()[:2]]
    at = {S.Om_x: w[0], S.Om_y: w[1]}
    form = [_plain(e).xreplace(at) for e in body_rate_form(m)]
    out = [trig_poly_zero(sp.together(form[i] - ref[i])) for i in range(3)]
    # d/dt of Omega_x, Omega_y (psi' = psi_rate) along the reference: chain rule in
    # (phi, theta, psi, phi', theta') and t (Omega_z, the fields' series are parameters here)
    xs = (S.phi, S.theta, S.psi, S.dphi, S.dtheta)
    flows = [ref[0] + MEAN_RATES[0], ref[1], psi_rate, ref[3], ref[4]]
    for i in range(2):
        d = sum(sp.diff(w[i], x) * fx for x, fx in zip(xs, flows))
        out.append(trig_poly_zero(sp.together(d - form[3 + i])))
    return tuple(out)


@lru_cache(maxsize=None)
def taylor_form(m):
    """(phi_dd, expressions): ``body_rate_form(m)`` for the decomposition (phi_dd is not used:
    the form has no Euler-angle acceleration)."""
    return sp.Symbol("phi_dd", real=True), list(body_rate_form(m))


@lru_cache(maxsize=None)
def decomposition(m):
    from symtop_gen.derive.taylor import decompose
    return decompose(*taylor_form(m), STATE, params(m), aux=tuple(series_expressions(m)))


def kernel(m):
    from symtop_gen.derive.taylor import TaylorKernel
    doc = ("Euler's equations (memo eq. 4) and the kinematics of memo eq. (14) under the "
           f"summed fully lit shield torques of m = {m} tabulated fields (memo eqs. 47 + 49 for "
           "each; beyond the memo, derive/taylor_fields.py): the normalized Taylor "
           "coefficients C[i, k] = x_i^(k)(t)/k!, k = 0..order, of the state x = (v, theta, "
           "u, Omega_x, Omega_y) at y, time t, p = PARAMS[m] (Omega_z a parameter); each "
           "field's P and direction the polynomials in t - t_f of its grid cell")
    return TaylorKernel(name(m), lambda: decomposition(m), STATE, params(m), doc)


def unrolled_kernels():
    """The kernels of UNROLLED as straight-line code (derive.taylor.UnrolledTaylorKernel)."""
    from symtop_gen.derive.taylor import UnrolledTaylorKernel
    return [UnrolledTaylorKernel(name(m), n, lambda m=m: decomposition(m), STATE, params(m),
                                 f"Euler's equations (memo eq. 4) with the summed torques "
                                 f"of {m} tabulated fields; beyond the memo")
            for m, orders in UNROLLED.items() for n in orders]


def module_taylor_fields():
    """generated/taylor_fields.py: the fields' Taylor recurrences, one kernel per field count
    (and the unrolled ones of UNROLLED)."""
    ks = [kernel(m) for m in FIELD_COUNTS]
    for m, k in zip(FIELD_COUNTS, ks):
        k.render()
        res = equivalence_residuals(m)
        if res != (True,) * 5:
            raise AssertionError(f"{k.name}: the body-rate form differs from the fields' RHS: "
                                 f"{res}")
    from symtop_gen.codegen.emitter import Function
    consts = {"STATE": ("v", "theta", "u", "Omega_x", "Omega_y"),
              "FIELD_COUNTS": FIELD_COUNTS,
              "FIELD_PARAMS": FIELD_PARAM_NAMES,
              "PARAMS": {m: param_names(m) for m in FIELD_COUNTS},
              "UNROLLED": UNROLLED,
              "N_ROWS": max(k.n_rows for k in ks),
              "OPERATIONS": {k.name: tuple(sorted(k.counts.items())) for k in ks}}
    return ("Taylor-method recurrences of the symmetric top under m tabulated pressure fields "
            "(memo eq. 18 with the summed torques of eqs. 47 + 49, beyond the memo) on the "
            "scaled angles and the body rate; see derive/taylor_fields.py.  N_ROWS rows of "
            "work space serve every kernel.", ks + [
                Function("to_plain_axial", "out = the plain state (phi, theta, psi, phi', "
                         "theta', psi') of the kernels' state y at time t, w = (W_phi, W_psi, "
                         "Omega_z): the Euler rates from the body rate (memo eq. 14 solved).",
                         [("t", S.t), ("y", STATE), ("w", MEAN_RATES + (S.Om_z,))],
                         to_plain_body()),
                Function("from_plain_body", "out = the kernels' state (v, theta, u, Omega_x, "
                         "Omega_y) of the plain state y at time t, w = (W_phi, W_psi): the body "
                         "rate of memo eq. (14).", [("t", S.t), ("y", S.ANGLES + S.RATES),
                                                    ("w", MEAN_RATES)], from_plain_body())]
            + unrolled_kernels(),
            _src("rotations", "kinematics", "rigid_body", "cone_geometry", "surface_force",
                 "cone_torque", "flattop_torque", "codegen", "verify", "scaled_state",
                 "emit_scaled_state", "taylor", "taylor_fields"),
            consts)


def check_rows():
    """make check rows (beyond the memo): superposition holds (the accelerations are affine in
    the torque), Omega_z is constant under the fields' torques (in the Euler-rate form and in
    Euler's equations), and each kernel's body-rate form equals the Euler-rate form."""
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
    ok = all(body_rate_accelerations(m)[2] == 0 for m in FIELD_COUNTS)
    rows.append(Row("taylor-fields-axial-body", "Omega_z' = 0 in Euler's equations (memo eq. 4) "
                    "under the summed fields' torques: Omega_z is a parameter of the body-rate "
                    "kernels", "agrees" if ok else "erratum",
                    "identically" if ok else "does not vanish"))
    res = {m: equivalence_residuals(m) for m in FIELD_COUNTS}
    ok = all(r == (True,) * 5 for r in res.values())
    rows.append(Row("taylor-fields", "the fields' Taylor form in the body rate (Euler's "
                    "equations, memo eq. 4, and eq. 14) = the fields' RHS on the scaled state "
                    "(memo eq. 18 with the summed torques of eqs. 47 + 49)",
                    "agrees" if ok else "erratum",
                    "identically (mod sin^2 + cos^2 = 1)" if ok else f"differs: {res}"))
    return rows
