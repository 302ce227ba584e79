"""Euler angles measured from the Sun-line frame (beyond the memo).

The memo sets up a frame [xi, eta, zeta] turning with the spacecraft-Sun direction about the
ecliptic normal (eqs. 5, 11-12: ``[xi, eta, zeta] = R_y(lambda) [X, Y, Z]``), but its equations
of motion (15)-(18), (51) are those of a fixed frame.  Here the Euler angles are measured from
the Sun-line frame itself and the equations of motion are derived exactly, with the lambda' and
lambda'' terms.

Frames.  Fixed (inertial) [X, Y, Z] = the Sun-line frame at t = 0.  Sun-line frame: +Z toward the
Sun, +Y ecliptic north, X = Y x Z.  Seen from ecliptic north the Earth moves counterclockwise,
so the Sun direction turns at +lambda' about +Y, and so does the whole frame:
``[xi, eta, zeta] = R_y(lambda) [X, Y, Z]`` with R_y of memo eq. 12 (a frame turned
counterclockwise by lambda about Y), frame angular velocity zeta = lambda' eta_hat (memo eq. 5).
``sun_line_checks`` proves the sign: with the Earth at -r (sin lambda, 0, cos lambda) (orbital
angular momentum along +Y for lambda' > 0), the Sun stays at (0, 0, 1) in the Sun-line frame and
the Earth's velocity is along -X.

Body angular velocity.  R(phi, theta, psi) R_y(lambda) maps fixed -> body components, so
Omega = Omega_euler + R (0, lambda', 0)^T (eq. 14 plus the frame's rate seen in the body); this is
checked against [Omega]x = -(d/dt)(R R_y) (R R_y)^T.  Euler's equations (memo eq. 4) with this
Omega and its exact time derivative (lambda'' enters) give the symmetric-top accelerations;
with lambda' = lambda'' = 0 they are memo eq. 18 identically.

Fast-precession expectation (``precession_shift``): see its docstring.
"""
from functools import lru_cache

import sympy as sp

from symtop_gen.derive import symbols as S
from symtop_gen.derive.kinematics import omega_body, omega_from_rotation, time_functions, to_symbols
from symtop_gen.derive.rigid_body import SYMMETRIC, euler_equations, symmetric_top_accelerations
from symtop_gen.derive.rotations import R_body, R_euler, R_y, active_rotation

_lam_t = sp.Function("lambda", real=True)(S.t)
Y_HAT = sp.Matrix([0, 1, 0])


def lam_to_symbols(expr):
    """lambda(t), lambda'(t), lambda''(t) -> lam, dlam, ddlam; then the Euler angles."""
    expr = expr.subs({_lam_t.diff(S.t, 2): S.ddlam, _lam_t.diff(S.t): S.dlam}).subs(_lam_t, S.lam)
    return to_symbols(expr)


def _to_time(expr):
    """Euler angles, rates and lambda' as functions of t (inverse of lam_to_symbols)."""
    f = time_functions()
    subs = {}
    for fi, s, ds in zip(f, S.ANGLES, S.RATES):
        subs[ds] = fi.diff(S.t)
        subs[s] = fi
    subs[S.dlam] = _lam_t.diff(S.t)
    subs[S.lam] = _lam_t
    return expr.subs(subs)


def sun_line_checks():
    """Residuals (each must vanish): the Sun at +Z of the Sun-line frame, orbital angular
    momentum along +Y (counterclockwise seen from ecliptic north), Earth's velocity along -X,
    frame angular velocity lambda' Y from [w]x = -R_y' R_y^T."""
    lam = _lam_t
    sun_fixed = active_rotation((0, 1, 0), lam) * sp.Matrix([0, 0, 1])
    r = sp.Symbol("r_E", positive=True)
    earth = -r * sun_fixed                       # Earth position, Sun at the origin
    v = earth.diff(S.t)
    h = earth.cross(v)
    v_sun = R_y(lam) * v                         # velocity in Sun-line components
    w = omega_from_rotation(R_y(lam))            # frame rate, Sun-line components
    return {
        "Sun direction in Sun-line frame - (0,0,1)":
            (R_y(lam) * sun_fixed - sp.Matrix([0, 0, 1])).applyfunc(sp.simplify),
        "orbital angular momentum - r^2 lambda' Y":
            (h - r ** 2 * lam.diff(S.t) * Y_HAT).applyfunc(sp.simplify),
        "Earth velocity - (-r lambda', 0, 0)":
            (v_sun - sp.Matrix([-r * lam.diff(S.t), 0, 0])).applyfunc(sp.simplify),
        "frame angular velocity - lambda' Y":
            (w - lam.diff(S.t) * Y_HAT).applyfunc(sp.simplify),
    }


@lru_cache(maxsize=None)
def omega_sunline():
    """Body angular velocity, Euler angles from the Sun-line frame: eq. 14 + R (0, lambda', 0)."""
    return (omega_body() + R_body() * sp.Matrix([0, S.dlam, 0])).applyfunc(sp.expand)


@lru_cache(maxsize=None)
def omega_dot_sunline():
    """Exact time derivative of omega_sunline (Euler accelerations and lambda'' appear)."""
    w = _to_time(omega_sunline())
    return lam_to_symbols(w.diff(S.t)).applyfunc(sp.expand)


@lru_cache(maxsize=None)
def symmetric_top_residuals_sunline():
    """Memo eq. (4) with the Sun-line Omega, row i / I_i, symmetric top (memo eqs. 16-17)."""
    w, dw = omega_sunline(), omega_dot_sunline()
    subs = {S.Om_x: w[0], S.Om_y: w[1], S.Om_z: w[2],
            S.dOm_x: dw[0], S.dOm_y: dw[1], S.dOm_z: dw[2]}
    res = euler_equations().subs(subs)
    res = sp.Matrix([sp.expand(res[i] / Ii) for i, Ii in enumerate((S.I_x, S.I_y, S.I_z))])
    return res.subs(SYMMETRIC).applyfunc(sp.expand)


_FRAME_MONOMIALS = (S.ddlam, S.dlam ** 2, S.dlam * S.dphi, S.dlam * S.dtheta, S.dlam * S.dpsi)


@lru_cache(maxsize=None)
def frame_terms():
    """(phi'', theta'', psi'')_sunline - memo eq. (18): the exact lambda', lambda'' terms.

    The residuals are linear in the accelerations, A(theta, psi) acc = b; solved exactly, the
    difference from eq. 18 is collected on lambda'', lambda'^2, lambda' phi', lambda' theta',
    lambda' psi' (each coefficient simplified; accelerations_residual_check proves the result)."""
    res = symmetric_top_residuals_sunline()
    A, b = sp.linear_eq_to_matrix(list(res), list(S.ACCELS))
    A = A.applyfunc(sp.trigsimp)
    acc = (A.inv().applyfunc(sp.trigsimp) * b).applyfunc(sp.expand)
    d = (acc - symmetric_top_accelerations()).applyfunc(lambda e: sp.expand(sp.expand_trig(e)))
    out = []
    for e in d:
        parts = sp.collect(e, list(_FRAME_MONOMIALS), evaluate=False)
        rest = parts.pop(sp.Integer(1), sp.Integer(0))
        assert _zero(rest) and set(parts) <= set(_FRAME_MONOMIALS), parts.keys()
        out.append(sum((m * sp.factor(sp.trigsimp(sp.factor(parts[m])))
                        for m in _FRAME_MONOMIALS if m in parts), sp.Integer(0)))
    return sp.Matrix(out)


@lru_cache(maxsize=None)
def symmetric_top_accelerations_sunline():
    """(phi'', theta'', psi''): memo eq. (18) + frame_terms(), torque K in body components."""
    return symmetric_top_accelerations() + frame_terms()


def _zero(e):
    from symtop_gen.derive.verify import trig_poly_zero
    z = trig_poly_zero(e)
    return bool(z) if z is not None else sp.simplify(e) == 0


def reduction_residual():
    """At lambda' = lambda'' = 0: (Sun-line residuals - memo eq. 17 residuals, Sun-line
    accelerations - memo eq. 18).  Both must vanish."""
    from symtop_gen.derive.rigid_body import symmetric_top_residuals
    z = {S.dlam: 0, S.ddlam: 0}
    r = symmetric_top_residuals_sunline().subs(z) - symmetric_top_residuals()
    a = symmetric_top_accelerations_sunline().subs(z) - symmetric_top_accelerations()
    return sp.Matrix([0 if _zero(e) else e for e in list(r) + list(a)])


def accelerations_residual_check():
    """Substitute the tidy accelerations back into the residuals: must vanish (exactly, by
    reduction modulo sin^2 + cos^2 = 1)."""
    acc = symmetric_top_accelerations_sunline()
    res = symmetric_top_residuals_sunline().subs(dict(zip(S.ACCELS, acc)))
    return sp.Matrix([0 if _zero(e) else e for e in res])


def omega_rotation_residual():
    """[Omega]x + (R R_y)' (R R_y)^T with Omega = omega_sunline(): must vanish (the body rate
    is eq. 14 plus the frame's rate seen in the body)."""
    from symtop_gen.derive.rotations import skew
    Rt = R_euler(*time_functions()) * R_y(_lam_t)
    W = lam_to_symbols(Rt.diff(S.t) * Rt.T)
    d = skew(omega_sunline()) + W
    return sp.Matrix(3, 3, [0 if _zero(e) else e for e in d])


# ------------------------------------------------------------ fast-precession expectation
_Om = sp.Function("Omega_p")           # precession rate as a function of the Sun angle
eps = sp.Symbol("epsilon", real=True)  # bookkeeping: lambda' -> eps lambda'
phi_i = sp.Symbol("phi_i", real=True)  # initial node of the (momentum) axis
theta_i = sp.Symbol("theta_i", real=True)


def reduced_flow():
    """Averaged motion of the axis u = (sin th sin ph, -sin th cos ph, cos th) in the Sun-line
    frame: inertially u' = Omega_p(th) Z x u (the fast-top result, memo eq. 57), and in the frame
    turning at lambda' Y the extra -lambda' Y x u.  Returns (theta', phi') derived from
    u' = (Omega_p Z - lambda' Y) x u:  theta' = -lambda' sin ph, phi' = Omega_p - lambda' cot th cos ph."""
    th, ph = S.theta, S.phi
    u = sp.Matrix([sp.sin(th) * sp.sin(ph), -sp.sin(th) * sp.cos(ph), sp.cos(th)])
    w = sp.Matrix([0, -S.dlam, _Om(th)])
    du = w.cross(u)
    dth, dph = sp.symbols("dth dph")
    ut = u.diff(th) * dth + u.diff(ph) * dph
    sol = sp.solve([ut[2] - du[2], ut[0] - du[0]], [dth, dph], dict=True)[0]
    out = (sp.simplify(sol[dth]), sp.simplify(sol[dph]))
    # the third (redundant) component must agree as well
    assert sp.simplify(ut[1].subs(sol) - du[1]) == 0
    return out


@lru_cache(maxsize=None)
def precession_shift():
    """Mean precession rate in the Sun-line frame, 2 pi / period, to second order in lambda'.

    The axis follows theta(phi) from (theta_i, phi_i): d theta/d phi = theta'/phi' of
    reduced_flow, expanded theta = theta_i + eps th1 + eps^2 th2; the period is
    T = integral over one turn of d phi / phi'.  Result: (rate, first-order part,
    second-order part) as functions of theta_i, phi_i, lambda' and Omega_p(theta_i) with its
    derivatives.  First order:

        2 pi / T = Omega_p(theta_i) - lambda' cos(phi_i) Omega_p'(theta_i) / Omega_p(theta_i)

    i.e. a shift of order lambda': in the Sun-line frame the axis no longer keeps its Sun
    angle; it circles the direction Omega_p Z - lambda' Y, so its Sun angle oscillates by
    ~ lambda'/Omega_p about a mean displaced from theta_i by -lambda' cos(phi_i)/Omega_p, and the
    precession rate, a function of the Sun angle, is shifted accordingly.  (The periodic
    part -lambda' cot(theta) cos(phi) of phi' averages out at first order.)"""
    dth, dph = reduced_flow()
    ph = S.phi
    O0 = _Om(theta_i)
    th1f, th2f = sp.Function("th1")(ph), sp.Function("th2")(ph)
    th_exp = theta_i + eps * th1f + eps ** 2 * th2f
    ratio = (dth / dph).subs(S.dlam, eps * S.dlam).subs(S.theta, th_exp)
    ser = sp.series(ratio, eps, 0, 3).removeO().doit()
    c1 = sp.simplify(ser.coeff(eps, 1))
    th1 = sp.integrate(c1, (ph, phi_i, ph))
    c2 = ser.coeff(eps, 2).subs(th1f, th1).doit()
    th2 = sp.integrate(sp.expand(sp.simplify(c2)), (ph, phi_i, ph))
    inv = (1 / dph).subs(S.dlam, eps * S.dlam).subs(S.theta, th_exp)
    inv = sp.series(inv, eps, 0, 3).removeO().doit()
    inv = inv.subs({th2f: th2, th1f: th1}).doit()
    T = [sp.integrate(sp.expand(sp.simplify(inv.coeff(eps, k))), (ph, phi_i, phi_i + 2 * sp.pi))
         for k in range(3)]
    T = [sp.simplify(x) for x in T]
    assert sp.simplify(T[0] - 2 * sp.pi / O0) == 0
    # 2 pi / T to second order
    rate = sp.series(2 * sp.pi / (T[0] + eps * T[1] + eps ** 2 * T[2]), eps, 0, 3).removeO()
    r1 = sp.simplify(rate.coeff(eps, 1))
    r2 = sp.simplify(rate.coeff(eps, 2))
    return sp.simplify(rate.subs(eps, 1)), r1, r2


def omega_p_function():
    """The function symbol Omega_p used in precession_shift (to substitute a rate law)."""
    return _Om


def check_rows():
    """Symbolic checks for make check (derive/registry.py CHECK_ROWS)."""
    from symtop_gen.derive.verify import Row, statement
    rows = []
    for what, res in sun_line_checks().items():
        rows.append(statement("Sun-line frame", what, res, "Sun-line frame sign: holds identically"))
    rows.append(statement("Sun-line frame", "Omega = eq 14 + R (0, lambda', 0) vs -(R R_y)' (R R_y)^T",
                          omega_rotation_residual(), "holds identically"))
    rows.append(statement("Sun-line frame", "Sun-line accelerations satisfy eq 4 (back-substituted)",
                          accelerations_residual_check(), "holds identically"))
    rows.append(statement("Sun-line frame", "Sun-line EOM with lambda' = lambda'' = 0 == eq 18",
                          reduction_residual(), "reduces to memo eq 18 identically"))
    _, r1, _ = precession_shift()
    expect = -S.dlam * sp.cos(phi_i) * _Om(theta_i).diff(theta_i) / _Om(theta_i)
    rows.append(statement("Sun-line frame", "first-order precession shift = -lambda' cos(phi_i) "
                          "Omega_p'/Omega_p", sp.simplify(r1.doit() - expect),
                          "derived from the averaged flow"))
    return rows
