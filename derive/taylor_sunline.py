"""Taylor-mode recurrences of the symmetric top in the Sun-line frame on the detrended state
(beyond the memo): what ``python -m symtop_gen.derive`` emits into generated/taylor_sunline.py.

The right-hand side is generated rhs_symtop_sunline's (derive/emit_sunline.py: memo eq. (18) plus
the exact frame terms of derive/sunline_frame.py, the fully lit torque of memo eqs. (51)-(54)
scaled by (1 AU/r)^2) on the scaled state of derive/scaled_state.py, phi = v + W_phi t,
psi = u + W_psi t.  The orbit enters through lambda', lambda'' and (1 AU/r)^2.  rhs_symtop_sunline
takes them from the eccentric anomaly E(t), Newton's method on Kepler's equation at every call:
a Taylor method cannot differentiate that.  Here they are functions of the true anomaly nu
instead, carried as a seventh state with its own differential equation:

* the focal equation r = a (1 - e^2)/(1 + e cos nu) and Kepler's second law r^2 lambda' = h
  with h = r(E)^2 lambda'(E) from derive/earth_orbit.py's rates (E-free: checked there and here),
  so lambda' = nu' = h / r(nu)^2;
* lambda'' = d lambda'/d nu * nu' (chain rule);
* (1 AU/r)^2 = (a / r(nu))^2 (a = 1 AU).

``orbit_rates_nu`` derives them and ``check_rows`` proves they are earth_orbit's functions of E
at nu = nu(E) (derive/earth_orbit.true_anomaly).  The circular orbit is e = 0 of the same
expressions: lambda' = n, lambda'' = 0, (1 AU/r)^2 = 1, the equations autonomous in the Sun-line
frame apart from phi = v + W_phi t, and nu is not needed (six states).

The spin rate is no state: K_z = 0, so the axial body rate Omega_z (inertial, body z) is
constant (memo eqs. (19)-(20) with the Sun-line body rate of derive/sunline_frame.py), and
psi' = Omega_z - phi' cos(theta) - lambda' (R e_Y)_z follows from the others
(``spin_rate_axial``).  The state is (v, theta, u, v', theta'[, nu]) with Omega_z a parameter:
the phase psi = u + W_psi t then drifts only through phi' and theta (a truncation error in a
carried psi' would integrate into the phase), and psi'' is never computed.

The Kepler kernels integrate the body rate.  Their state is (v, theta, u, Omega_x, Omega_y, nu)
with Omega the inertial body rate in body components (``body_rate_form``: Euler's equations,
memo eq. 4, and the Euler rates from Omega - lambda' R e_Y by memo eq. 14 solved), proved equal
to the Euler-rate form above (``body_rate_residuals``, a ``make check`` row).  Both forms take
the same steps, but the body rate's truncation errors are smaller (measured on the pressure
fields, derive/taylor_fields.py: 50 times in theta over 30 days at tol 1e-12, the errors
heyoka.py has on its body-rate model), so a grade is met one tolerance step looser, at the same
cost per step on the Kepler orbit (22 series products plus one square against 20 plus three;
measured 1.00-1.04 times the Euler-rate kernel per call).  The frame's turn enters the Euler
rates as lambda' times the Euler rates of a unit turn about e_Y (``frame_turn_rates``, in phi and
theta only) instead of through Omega - lambda' R e_Y: 16 series products, not 22, in the Kepler
kernel for p_hat along Z.  The circular kernels keep the Euler
rates: there the equations do not depend on psi at all, and the body rate (psi in every
rotation) costs 15-18 % more per call.

Kernels (VARIANTS): circular and Kepler, each for any p_hat fixed in the Sun-line frame and for
p_hat along its Z axis (p_X = p_Y = 0, e.g. radiation (0, 0, -1): fewer operations).  The
recurrences are built by derive/taylor.py (``rewrite``, ``decompose``, ``TaylorKernel``), the
rewrite proved exact (``rewrite_residuals``).

Parameter layout TAYLOR_SUNLINE_PARAMS = codegen.PARAMS + (W_phi, W_psi) + (n_orb, e_orb) +
(Omega_z,) (e_orb not read by the circular kernels).  State: STATE_CIRCULAR = (v, theta, u, v',
theta') or STATE_KEPLER = (v, theta, u, Omega_x, Omega_y, nu).
"""
from functools import lru_cache

import sympy as sp

from symtop_gen.derive import symbols as S
from symtop_gen.derive.codegen import KC0, KC1, PARAM_NAMES, PARAMS, _src
from symtop_gen.derive.earth_orbit import E_an, a_orb, e_orb, n_orb, rates, true_anomaly
from symtop_gen.derive.scaled_state import MEAN_RATES, SCALED_STATE, scaled_rhs, substitution

nu = sp.Symbol("nu", real=True)
ORBIT_TAYLOR = (n_orb, e_orb)
TAYLOR_SUNLINE_PARAMS = PARAMS + MEAN_RATES + ORBIT_TAYLOR + (S.Om_z,)
TAYLOR_SUNLINE_PARAM_NAMES = PARAM_NAMES + ("W_phi", "W_psi", "n_orb", "e_orb", "Omega_z")
STATE_CIRCULAR = SCALED_STATE[:5]
#: the Kepler kernels integrate the body rate (``body_rate_outputs``), the circular ones the
#: Euler rates (module docstring)
STATE_KEPLER = SCALED_STATE[:3] + (S.Om_x, S.Om_y, nu)
ORBITS = ("circular", "kepler")
#: kernel name -> (orbit, p_hat substitution, what it is for)
VARIANTS = {
    "taylor_sunline_circular": ("circular", (), "circular orbit, any p_hat"),
    "taylor_sunline_circular_z": ("circular", ((S.p_X, 0), (S.p_Y, 0)),
                                  "circular orbit, p_hat along the Sun-line Z axis "
                                  "(p_X = p_Y = 0); p[2], p[3] are not read"),
    "taylor_sunline_kepler": ("kepler", (), "Kepler orbit, any p_hat"),
    "taylor_sunline_kepler_z": ("kepler", ((S.p_X, 0), (S.p_Y, 0)),
                                "Kepler orbit, p_hat along the Sun-line Z axis "
                                "(p_X = p_Y = 0); p[2], p[3] are not read"),
}

#: kernel -> the orders it is also emitted unrolled for (straight-line code,
#: derive.taylor.UnrolledTaylorKernel): the Kepler orbit with p_hat along Z at the orders of the
#: tolerances 1e-12 and 1e-14 (the bench's two grades) and machine eps (the default); 1.14-1.22
#: times faster per call than the looped kernel, 10-22 s of compile each at first use (the
#: circular kernels gain 1.05-1.15 and are not unrolled)
UNROLLED = {"taylor_sunline_kepler_z": (15, 18, 20)}


def focal_radius():
    """r(nu) = a (1 - e^2)/(1 + e cos nu), the focal equation (checked against r(E) in
    derive/earth_orbit.check_rows)."""
    return a_orb * (1 - e_orb ** 2) / (1 + e_orb * sp.cos(nu))


@lru_cache(maxsize=None)
def areal_constant():
    """h = r^2 lambda' from earth_orbit's r(E) = a (1 - e cos E) and lambda'(E) (Kepler's second
    law: E-free)."""
    h = sp.simplify((a_orb * (1 - e_orb * sp.cos(E_an))) ** 2 * rates()[0])
    if E_an in h.free_symbols:
        raise AssertionError(f"r^2 lambda' depends on E: {h}")
    return h


@lru_cache(maxsize=None)
def orbit_rates_nu():
    """(lambda', lambda'', (1 AU/r)^2) as functions of the true anomaly nu (a = 1 AU):
    lambda' = h / r(nu)^2 (Kepler's second law with the focal equation), lambda'' = d lambda'/d nu
    * lambda' (nu' = lambda'), (a/r(nu))^2."""
    r = focal_radius()
    dlam = sp.factor(areal_constant() / r ** 2)
    ddlam = sp.factor(sp.diff(dlam, nu) * dlam)
    scale = sp.factor((a_orb / r) ** 2)
    out = (dlam, ddlam, scale)
    if any(a_orb in e.free_symbols for e in out):
        raise AssertionError("the orbit rates depend on the semi-major axis")
    return out


def orbit_rates(orbit):
    """(lambda', lambda'', (1 AU/r)^2) of the orbit: orbit_rates_nu, at e = 0 for "circular"."""
    out = orbit_rates_nu()
    if orbit == "circular":
        out = tuple(sp.simplify(e.subs(e_orb, 0)) for e in out)
        if any(nu in e.free_symbols for e in out):
            raise AssertionError("circular orbit rates depend on nu")
    return out


@lru_cache(maxsize=None)
def plain_accelerations():
    """(phi'', theta'', psi'') of generated rhs_symtop_sunline with lambda', lambda'' and the
    pressure scale left as symbols (S.dlam, S.ddlam, scale), at psi = 0 (exact: they do not depend
    on psi, proved here as derive.codegen.fused_accelerations does for memo eq. 18), tan and the
    double angles written with sin and cos of phi and theta."""
    from symtop_gen.derive.emit_sunline import fused_accelerations_sunline
    from symtop_gen.derive.verify import trig_poly_zero
    scale = sp.Symbol("scale", positive=True)
    acc = fused_accelerations_sunline(scale)
    proved = [trig_poly_zero(sp.together(sp.diff(e, S.psi))) for e in acc]
    if proved != [True] * 3:
        raise AssertionError(f"Sun-line accelerations depend on psi: {proved}")
    acc = acc.subs(S.psi, 0).replace(sp.tan, lambda x: sp.sin(x) / sp.cos(x))
    acc = [sp.expand(sp.expand_trig(e)) for e in acc]
    return scale, tuple(acc)


@lru_cache(maxsize=None)
def spin_rate_axial():
    """psi' from the axial body rate: Omega_z of derive/sunline_frame.omega_sunline (memo eq. 14
    plus the frame's rate R (0, lambda', 0)) = S.Om_z, solved for psi' (memo eq. 20 in the
    Sun-line frame)."""
    from symtop_gen.derive.sunline_frame import omega_sunline
    sol = sp.solve(sp.Eq(omega_sunline()[2], S.Om_z), S.dpsi)
    if len(sol) != 1:
        raise AssertionError(f"psi' from Omega_z: {sol}")
    return sp.expand(sol[0])


def axial_integral_residual():
    """d Omega_z/dt along the Sun-line equations of motion (derive/sunline_frame.py) with
    K_z = 0: must vanish (Omega_z is then a constant of the motion, memo eq. 19)."""
    from symtop_gen.derive.sunline_frame import omega_sunline, symmetric_top_accelerations_sunline
    from symtop_gen.derive.verify import trig_poly_zero
    w = omega_sunline()[2]
    acc = symmetric_top_accelerations_sunline().subs(S.K_z, 0)
    d = (sum(sp.diff(w, a) * r for a, r in zip(S.ANGLES, S.RATES))
         + sum(sp.diff(w, r) * x for r, x in zip(S.RATES, acc)) + sp.diff(w, S.dlam) * S.ddlam)
    return trig_poly_zero(sp.together(sp.expand(d)))


#: lambda', lambda'', (1 AU/r)^2 by name in the Kepler kernels' rewrite: each one series of
#: nu, computed once per order (derive.taylor.decompose's aux)
ORBIT_SYMBOLS = sp.symbols("L_1 L_2 Q_r", real=True)


def _orbit_subs(variant, named):
    """{dlam, ddlam, scale symbol: value}: the orbit's expressions (circular: constants), or
    for the Kepler orbit with ``named`` the ORBIT_SYMBOLS."""
    orbit = VARIANTS[variant][0]
    scale = plain_accelerations()[0]
    vals = ORBIT_SYMBOLS if (named and orbit == "kepler") else orbit_rates(orbit)
    return dict(zip((S.dlam, S.ddlam, scale), vals))


@lru_cache(maxsize=None)
def outputs(variant, named=False):
    """d/dt of the state (v, theta, u, v', theta'[, nu]) of the variant: generated
    rhs_symtop_sunline's accelerations with psi' = spin_rate_axial() on the scaled state
    (derive.scaled_state.scaled_rhs; u' = psi' - W_psi) with
    the orbit's lambda', lambda'', (1 AU/r)^2 of ``orbit_rates`` (``named``: the Kepler orbit's
    as ORBIT_SYMBOLS) and, on the Kepler orbit, nu' = lambda'."""
    sub = VARIANTS[variant][1]
    acc = plain_accelerations()[1]
    rep = _orbit_subs(variant, named)
    ax = {S.dpsi: spin_rate_axial()}
    plain = [S.dphi, S.dtheta, ax[S.dpsi]] + [e.xreplace(ax) for e in acc]
    plain = [e.xreplace(rep).xreplace(dict(sub)) for e in plain]
    out = scaled_rhs(plain)[:5]              # psi'' not needed: psi' is no state
    if VARIANTS[variant][0] == "kepler":
        out.append(rep[S.dlam])
    return tuple(out)


def _rotated(v):
    """R(phi, theta, psi) v (memo eq. 10) as the three plane rotations of R_euler in turn."""
    from symtop_gen.derive.rotations import R_x, R_z
    q = sp.Matrix(v)
    for R in (R_z(S.phi), R_x(S.theta), R_z(S.psi)):
        q = R * q
    return q


@lru_cache(maxsize=None)
def frame_turn_rates():
    """The Euler rates (phi', theta', psi') of a body turning with the Sun-line frame at unit
    rate about its e_Y axis: memo eq. (14) solved (derive/taylor_fields.euler_rates) at the body
    rate R e_Y (memo eq. 10), simplified (sin^2 + cos^2 = 1) to functions of phi and theta alone.
    Checked here: equal to the unsimplified rates (``verify.trig_poly_zero``), and free of psi."""
    from symtop_gen.derive.taylor_fields import euler_rates
    from symtop_gen.derive.verify import trig_poly_zero
    eY = _rotated([0, 1, 0])
    at = {S.Om_x: eY[0], S.Om_y: eY[1], S.Om_z: eY[2]}
    full = [e.xreplace(at) for e in euler_rates()]
    out = []
    for e in full:
        f = sp.trigsimp(sp.together(e)).replace(sp.tan, lambda x: sp.sin(x) / sp.cos(x))
        if trig_poly_zero(sp.together(f - e)) is not True or f.has(S.psi):
            raise AssertionError(f"the frame's turn rates: {e} -> {f}")
        out.append(f)
    return tuple(out)


@lru_cache(maxsize=None)
def body_rate_form(p_sub=()):
    """d/dt (phi, theta, psi, Omega_x, Omega_y) in the plain angles, Omega the inertial body
    rate (body components; Omega_z a parameter), lambda' = S.dlam and the pressure scale the
    symbol of ``plain_accelerations`` (module docstring):

    * the Euler rates from the body rate relative to the Sun-line frame,
      Omega - lambda' R e_Y (derive/sunline_frame.omega_sunline: memo eq. 14 plus the frame's
      turn), by memo eq. (14) solved (derive/taylor_fields.euler_rates).  They are linear in
      the rate, so they are those of Omega less lambda' times the Euler rates of the frame's
      unit turn about e_Y (``frame_turn_rates``, which depend on phi and theta only): the
      recurrences then rotate Omega by psi once, not R e_Y's nine terms;
    * Euler's equations (memo eq. 4) of the symmetric top solved for (Omega_x', Omega_y'), with
      K = P scale (k1 p_bz + k0)(z_hat x p_body), p_body = R p_hat (memo eqs. 37, 51-54);
    p_sub: the p_hat substitution of a _z variant."""
    from symtop_gen.derive.rigid_body import euler_equations
    from symtop_gen.derive.taylor_fields import euler_rates
    scale = plain_accelerations()[0]
    pb = _rotated([S.p_X, S.p_Y, S.p_Z]).xreplace(dict(p_sub))
    rates = [e - S.dlam * f for e, f in zip(euler_rates(), frame_turn_rates())]
    res = euler_equations((S.I_xy, S.I_xy, S.I_z))
    sol = sp.solve(list(res), [S.dOm_x, S.dOm_y, S.dOm_z], dict=True)
    if len(sol) != 1:
        raise AssertionError(f"Euler's equations: {sol}")
    K = S.P * scale * (KC1 * pb[2] + KC0) * sp.Matrix([0, 0, 1]).cross(pb)
    acc = [sol[0][d].xreplace({S.K_x: K[0], S.K_y: K[1], S.K_z: K[2]})
           for d in (S.dOm_x, S.dOm_y, S.dOm_z)]
    if sp.simplify(acc[2]) != 0:
        raise AssertionError("Omega_z' does not vanish")
    return tuple(rates) + tuple(acc[:2])


@lru_cache(maxsize=None)
def body_rate_residuals():
    """The body-rate form against the Euler-rate one (``plain_accelerations``, psi' =
    ``spin_rate_axial``), lambda', lambda'' and the scale symbolic, any p_hat: with Omega =
    omega_sunline at the Euler-rate state, (1) the form's Euler rates are the state's, and
    (2) d Omega_x/dt, d Omega_y/dt along the Euler-rate form (chain rule, lambda'' the rate of
    lambda') equal the form's.  Five booleans (modulo sin^2 + cos^2 = 1)."""
    from symtop_gen.derive.sunline_frame import omega_sunline
    from symtop_gen.derive.verify import trig_poly_zero
    psi_rate = spin_rate_axial()
    # (phi'', theta'') at psi = 0 (they do not depend on psi), psi' from Omega_z
    acc = [e.xreplace({S.dpsi: psi_rate}) for e in plain_accelerations()[1][:2]]
    w = [e.xreplace({S.dpsi: psi_rate}) for e in omega_sunline()[:2]]
    at = {S.Om_x: w[0], S.Om_y: w[1]}
    form = [e.xreplace(at) for e in body_rate_form()]
    out = [trig_poly_zero(sp.together(form[i] - r))
           for i, r in enumerate((S.dphi, S.dtheta, psi_rate))]
    xs = (S.phi, S.theta, S.psi, S.dphi, S.dtheta, S.dlam)
    flows = (S.dphi, S.dtheta, psi_rate, acc[0], acc[1], S.ddlam)
    for i in range(2):
        d = sum(sp.diff(w[i], x) * f for x, f in zip(xs, flows))
        out.append(trig_poly_zero(sp.together(d - form[3 + i])))
    return tuple(out)


@lru_cache(maxsize=None)
def body_rate_outputs(variant):
    """d/dt STATE_KEPLER of a Kepler variant: ``body_rate_form`` on the scaled state
    (v' = phi' - W_phi, u' = psi' - W_psi; phi = v + W_phi t, psi = u + W_psi t) with the
    orbit's lambda' and (1 AU/r)^2 as ORBIT_SYMBOLS, and nu' = lambda'."""
    from symtop_gen.derive.scaled_state import W_phi, W_psi
    rep = _orbit_subs(variant, True)
    sub = substitution()
    f = body_rate_form(VARIANTS[variant][1])
    out = [f[0] - W_phi, f[1], f[2] - W_psi, f[3], f[4]]
    out = [e.xreplace(rep).xreplace(sub) for e in out]
    return tuple(out) + (rep[S.dlam],)


def _aux(variant):
    if VARIANTS[variant][0] != "kepler":
        return ()
    return tuple(zip(ORBIT_SYMBOLS, orbit_rates("kepler")))


def _state(variant):
    return STATE_KEPLER if VARIANTS[variant][0] == "kepler" else STATE_CIRCULAR


@lru_cache(maxsize=None)
def taylor_form(variant):
    """(phi_dd, expressions): the variant's outputs rewritten exactly for the recurrences
    (derive.taylor.rewrite; two accelerations: psi' is no state)."""
    from symtop_gen.derive.taylor import rewrite
    if VARIANTS[variant][0] == "kepler":
        return sp.Symbol("phi_dd", real=True), list(body_rate_outputs(variant))
    return rewrite(outputs(variant, True), _state(variant),
                   TAYLOR_SUNLINE_PARAMS + tuple(s for s, _ in _aux(variant)),
                   angles=(nu,) if VARIANTS[variant][0] == "kepler" else (), spin_rate=False)


def check_rewrite(variant):
    """(ok, residuals): each rewritten output equals ``outputs`` exactly (a Kepler variant:
    ``body_rate_residuals``, the body-rate form equals the Euler-rate one)."""
    from symtop_gen.derive.taylor import rewrite_residuals
    if VARIANTS[variant][0] == "kepler":
        res = list(body_rate_residuals())
        return res == [True] * 5, res
    out = outputs(variant)
    phi_dd, new = taylor_form(variant)
    back = dict(_aux(variant))
    res = rewrite_residuals(phi_dd, [e.xreplace(back) for e in new], out)
    return res == [True] * len(out), res


@lru_cache(maxsize=None)
def decomposition(variant):
    from symtop_gen.derive.taylor import decompose
    return decompose(*taylor_form(variant), _state(variant), TAYLOR_SUNLINE_PARAMS,
                     aux=_aux(variant))


def kernel(variant):
    """The TaylorKernel of a variant."""
    from symtop_gen.derive.taylor import TaylorKernel
    state = ("(v, theta, u, Omega_x, Omega_y, nu), the body rate (Euler's equations)"
             if VARIANTS[variant][0] == "kepler" else "(v, theta, u, v', theta')")
    doc = ("memo eq. (18) with the Sun-line frame terms and memo eqs. (51)-(54) in the scaled "
           "state (beyond the memo; derive/taylor_sunline.py): the normalized Taylor "
           "coefficients C[i, k] = x_i^(k)(t)/k!, k = 0..order, of the state x = "
           f"{state} at y, time t, p = TAYLOR_SUNLINE_PARAMS; {VARIANTS[variant][2]}")
    return TaylorKernel(variant, lambda: decomposition(variant), _state(variant),
                        TAYLOR_SUNLINE_PARAMS, doc)


def unrolled_kernels():
    """The kernels of UNROLLED as straight-line code (derive.taylor.UnrolledTaylorKernel)."""
    from symtop_gen.derive.taylor import UnrolledTaylorKernel
    return [UnrolledTaylorKernel(v, n, lambda v=v: decomposition(v), _state(v),
                                 TAYLOR_SUNLINE_PARAMS,
                                 "memo eq. (18) with the Sun-line frame terms and memo eqs. "
                                 f"(51)-(54), {VARIANTS[v][2]}; beyond the memo")
            for v, orders in UNROLLED.items() for n in orders]


def initial_true_anomaly():
    """nu at t = 0 from the mean anomaly M_0: derive/earth_orbit.py's continuous nu(E) at
    E(M_0) by its unrolled Newton solution of Kepler's equation (the start state only)."""
    from symtop_gen.derive.earth_orbit import M0, eccentric_anomaly
    return true_anomaly().subs(E_an, eccentric_anomaly(M0))


def plain_state(orbit):
    """(phi, theta, psi, phi', theta', psi') of the kernels' state at time t: phi = v + W_phi t,
    psi = u + W_psi t (derive.scaled_state.to_plain); circular: phi' = v' + W_phi and psi' =
    spin_rate_axial() with the orbit's lambda'; Kepler: the Euler rates of body_rate_form from
    the body rate, lambda' of nu."""
    from symtop_gen.derive.scaled_state import to_plain
    dlam = orbit_rates(orbit)[0]
    if orbit == "kepler":
        rates = body_rate_form()[:3]
        return to_plain()[:3] + [e.xreplace({S.dlam: dlam}).xreplace(substitution())
                                 for e in rates]
    psi_rate = spin_rate_axial().xreplace({S.dlam: dlam}).xreplace(substitution())
    return to_plain()[:5] + [psi_rate]


def kepler_state():
    """STATE_KEPLER of the plain state (phi, theta, psi, phi', theta', psi') and nu at time t:
    the scaled angles (derive.scaled_state.from_plain), the inertial body rate of
    derive/sunline_frame.omega_sunline (memo eq. 14 plus R (0, lambda', 0)) with lambda' of nu,
    and nu."""
    from symtop_gen.derive.scaled_state import from_plain
    from symtop_gen.derive.sunline_frame import omega_sunline
    dlam = orbit_rates("kepler")[0]
    w = [e.xreplace({S.dlam: dlam}) for e in omega_sunline()[:2]]
    return from_plain()[:3] + w + [nu]


def module_taylor_sunline():
    """generated/taylor_sunline.py: the Sun-line Taylor recurrences and the start anomaly."""
    from symtop_gen.codegen.emitter import Function
    from symtop_gen.derive.earth_orbit import M0
    ks = [kernel(v) for v in VARIANTS]
    for k in ks:
        k.render()                 # fixes n_rows and counts for the constants below
        ok, res = check_rewrite(k.name)
        if not ok:
            raise AssertionError(f"{k.name}: Taylor rewrite differs from the Sun-line RHS: {res}")
    dlam, ddlam, scale = orbit_rates_nu()
    consts = {"STATE_CIRCULAR": ("v", "theta", "u", "dv", "dtheta"),
              "STATE_KEPLER": ("v", "theta", "u", "Omega_x", "Omega_y", "nu"),
              "TAYLOR_SUNLINE_PARAMS": TAYLOR_SUNLINE_PARAM_NAMES,
              "N_ROWS": max(k.n_rows for k in ks),
              "KERNEL_ORBIT": {v: VARIANTS[v][0] for v in VARIANTS},
              "UNROLLED": UNROLLED,
              "OPERATIONS": {k.name: tuple(sorted(k.counts.items())) for k in ks}}
    fns = [Function("true_anomaly_start", "nu at t = 0 (rad) of the Kepler orbit with mean "
                    "anomaly M_0 at t = 0 and eccentricity e_orb (continuous nu(E) of "
                    "derive/earth_orbit.py at E(M_0) by unrolled Newton; 0 <= e_orb <= "
                    "ECCENTRICITY_MAX of generated/sunline.py).",
                    [("M_0", M0), ("e_orb", e_orb)], [initial_true_anomaly()], scalar=True),
           Function("orbit_rates_nu", "out = (lambda' (rad/s), lambda'' (rad/s^2), (1 AU/r)^2) "
                    "at true anomaly nu: Kepler's second law with the focal equation "
                    "(derive/taylor_sunline.py).", [("nu", nu), ("orbit", ORBIT_TAYLOR)],
                    [dlam, ddlam, scale])]
    for orbit, state in (("circular", STATE_CIRCULAR), ("kepler", STATE_KEPLER)):
        fns.append(Function(f"to_plain_{orbit}", "out = the plain state (phi, theta, psi, phi', "
                            f"theta', psi') of the {orbit} kernels' state y at time t "
                            "(p = TAYLOR_SUNLINE_PARAMS): psi' from the axial body rate Omega_z "
                            "(memo eq. 20 in the Sun-line frame).",
                            [("t", S.t), ("y", state), ("p", TAYLOR_SUNLINE_PARAMS)],
                            plain_state(orbit)))
    fns.append(Function("from_plain_kepler", "out = the Kepler kernels' state (v, theta, u, "
                        "Omega_x, Omega_y, nu) of the plain state y and true anomaly nu at time "
                        "t (p = TAYLOR_SUNLINE_PARAMS): the inertial body rate of memo eq. (14) "
                        "plus R (0, lambda', 0).",
                        [("t", S.t), ("y", S.ANGLES + S.RATES), ("p", TAYLOR_SUNLINE_PARAMS),
                         ("nu", nu)], kepler_state()))
    return ("Taylor-method recurrences of the symmetric top in the Sun-line frame on the scaled "
            "state, circular and Kepler orbits (beyond the memo); see derive/taylor_sunline.py.  "
            "N_ROWS rows of work space serve every kernel (and the unrolled ones of UNROLLED).",
            ks + fns + unrolled_kernels(),
            _src("rotations", "kinematics", "rigid_body", "cone_geometry", "surface_force",
                 "cone_torque", "flattop_torque", "codegen", "verify", "scaled_state",
                 "equations_of_motion", "sunline_frame", "earth_orbit", "emit_sunline", "taylor",
                 "taylor_sunline"),
            consts)


def check_rows():
    """make check rows (beyond the memo): the orbit rates in nu are earth_orbit's in E at
    nu = nu(E), and each kernel's rewrite is exact."""
    from symtop_gen.derive.verify import Row, numerically_equal
    rows = []
    nu_E = true_anomaly()
    for name, a, b in zip(("lambda'", "lambda''", "(a/r)^2"), orbit_rates_nu(), rates()):
        # numeric spot checks only: SymPy's simplification of the atan form of nu(E) takes
        # minutes without concluding
        ok = numerically_equal(a.subs(nu, nu_E), b, {e_orb: sp.Rational(1, 7)})
        rows.append(Row("taylor-sunline-orbit", f"{name}(nu) at nu = nu(E) = {name}(E) "
                        "(focal equation + Kepler II; at e = 1/7)",
                        "agrees" if ok else "erratum", "numeric" if ok else "differs"))
    ok = axial_integral_residual()
    rows.append(Row("taylor-sunline-axial", "d Omega_z/dt = 0 along the Sun-line equations with "
                    "K_z = 0 (psi' from Omega_z; memo eqs. 19-20)", "agrees" if ok else "erratum",
                    "identically (mod sin^2 + cos^2 = 1)" if ok else "does not vanish"))
    res = {v: check_rewrite(v) for v in VARIANTS}
    ok = all(r[0] for r in res.values())
    rows.append(Row("taylor-sunline", "Taylor form of the Sun-line RHS on the scaled state "
                    "(memo eq. 18 + frame terms, eqs. 51-54; the Kepler kernels' in the body "
                    "rate, Euler's equations of memo eq. 4) = the RHS it was built from",
                    "agrees" if ok else "erratum",
                    "identically (mod sin^2 + cos^2 = 1)" if ok else f"differs: {res}"))
    return rows
