"""The exact solution of the memo's model (beyond the memo): integrals, f(c), the elliptic form.

1. Potential.  Every shield torque the project emits is K = k(u) (z_hat x p_body) with
   u = z_hat . p_hat = p_body,z (memo eqs. 47, 49; the partly lit and diffuse forms too: k
   depends on p_body only through p_z and p_x^2 + p_y^2 = 1 - p_z^2, proved by
   ``partly_lit_depends_on_u_only``).  A small body rotation eps changes u by
   eps . (z_hat x p_hat), so K . eps = -dV with V(u) = -int k du: the torque is -V'(u)
   (z_hat x p_hat).  Fully lit, k = P (k1 u + k0) (derive.codegen.torque_coefficients) and

       V(u) = -P (k1 u^2 / 2 + k0 u).

2. Integrals (p_hat fixed).  Along the equations of motion (memo eq. 18 with this torque)

       Omega_z = psi' + phi' cos(theta)          (memo eq. 20: K_z = 0),
       L_p     = L . p_hat                       (dL/dt = K is perpendicular to p_hat),
       E       = T + V(u),  T = (I_xy (Omega_x^2 + Omega_y^2) + I_z Omega_z^2) / 2,

   proved exactly below (``conservation_residuals``: d/dt of each, with the accelerations
   substituted, reduces to 0 modulo sin^2 + cos^2 = 1) for a generic k(u) -- which covers every
   torque form -- and for the generated fully lit right-hand side itself.

3. f(c).  In the pole frame (reference Z along p_hat; the runtime rotates the frame), u = cos
   theta =: c and the Lagrangian is a generalised Lagrange top.  Eliminating phi' and psi' with
   L_p, Omega_z and E:

       (dc/dt)^2 = f(c) = (1 - c^2) (2 (E - I_z Omega_z^2 / 2 - V(c)) / I_xy)
                          - (L_p - I_z Omega_z c)^2 / I_xy^2,

   a quartic in c for the fully lit shield (V quadratic).  Written about the initial value
   c = c0 + x with the constants of motion replaced by the initial state, its coefficients
   a_0 .. a_4 (``quartic_in_x``) have no cancelling terms: a_0 = sin^2(theta0) theta0'^2 exactly.

4. Elliptic form (runtime, symtop_gen/models/exact.py).  With the two roots x1 <= 0 <= x2
   bracketing the motion, f = (x - x1)(x2 - x) g(x), g quadratic and > 0 on [x1, x2].  The
   substitution y = 1/(x - x1) turns dt = dx / sqrt(f) into the cubic form
   dt = -dy / sqrt((D y - 1)(g(x1) y^2 + g'(x1) y + g2)), D = x2 - x1, whose largest root is 1/D;
   then the standard reductions (Byrd & Friedman 236.00 / 239.00) give

   * three real roots (1/D > e2 >= e3):  x = x1 + D sn^2(u) / (1 - D e3 cn^2(u)),
     u = t sqrt(g(x1)(1 - D e3)) / 2, m = D (e2 - e3) / (1 - D e3), period 2K(m) in u;
   * one real root (e2,3 complex):  x = x1 + D (1 - cn(u)) / ((1 - cn u) + rho (1 + cn u)),
     rho = sqrt(g(x2)/g(x1)), u = t (g(x1) g(x2))^(1/4), period 4K(m) in u,
     m = (rho - 1 - D g'(x1)/(2 g(x1))) / (2 rho).

   Both are smooth as D -> 0 (steady precession), and the nutation period is
   T = 2 K / (sqrt(g(x1)(1 - D e3))/2) resp. 4 K / (g(x1) g(x2))^(1/4).
   phi and psi follow from phi' = (L_p/I_xy - (I_z Omega_z/I_xy) c) / (1 - c^2),
   psi' = Omega_z - phi' c: elliptic integrals of the third kind in u (c is a Moebius function of
   sn^2 or cn); the runtime evaluates them spectrally in u (their integrands are analytic and
   periodic in u, so the trapezoidal rule converges geometrically to round-off).
"""
from functools import lru_cache

import sympy as sp
import sympy.core.random as sympy_random

from symtop_gen.derive import symbols as S
from symtop_gen.derive.codegen import GEOM, INERTIA, KC0, KC1, P_BODY, P_REF, STATE, SYMPY_SEED, _src

# the torque scalar at the current state (K = k_u (z_hat x p_body)) and V'(u) = -k_u
k_u = sp.Symbol("k_u", real=True)
c0, s0 = sp.symbols("c_0 s_0", real=True)          # cos, sin of theta0 (pole frame)
x = sp.Symbol("x", real=True)                      # c - c0
w3 = sp.Symbol("omega_3", real=True)               # Omega_z
dth0, dph0 = sp.symbols("dtheta_0 dphi_0", real=True)
c = sp.Symbol("c", real=True)


def u_state():
    """u = p_body,z as a function of the state (memo eq. 37)."""
    from symtop_gen.derive.rotations import R_body
    return (R_body() * sp.Matrix(P_REF))[2]


def kinetic_energy():
    from symtop_gen.derive.kinematics import omega_body
    w = omega_body()
    I = sp.diag(S.I_xy, S.I_xy, S.I_z)
    return sp.expand((w.T * I * w)[0] / 2)


def angular_momentum_ref():
    from symtop_gen.derive.kinematics import omega_body
    from symtop_gen.derive.rotations import R_body
    I = sp.diag(S.I_xy, S.I_xy, S.I_z)
    return R_body().T * (I * omega_body())


U_SYM = sp.Symbol("u", real=True)


def potential_fully_lit(u=None):
    """V(u) = -int k du with k = P (k1 u + k0): the fully lit shield + top (memo eqs. 47, 49)."""
    u = u_state() if u is None else u
    return -S.P * (KC1 * u ** 2 / 2 + KC0 * u)


def energy_and_Lp():
    """(E = T + V(u), L_p = L . p_hat) as functions of the state, fully lit."""
    Lr = angular_momentum_ref()
    return (kinetic_energy() + potential_fully_lit(), sp.expand(Lr.dot(sp.Matrix(P_REF))))


def _d_dt(expr, acc):
    d = sum(sp.diff(expr, q) * dq for q, dq in zip(S.ANGLES, S.RATES))
    return d + sum(sp.diff(expr, dq) * a for dq, a in zip(S.RATES, acc))


def _unit_p(e):
    """Impose |p_hat| = 1 (p_Z^2 = 1 - p_X^2 - p_Y^2) on a polynomial in p_Z."""
    e = sp.expand(e)
    return sp.expand(sp.rem(e, S.p_Z ** 2 + S.p_X ** 2 + S.p_Y ** 2 - 1, S.p_Z)) if e.has(S.p_Z) else e


@lru_cache(maxsize=None)
def conservation_residuals():
    """{name: d/dt of the invariant along the equations of motion} (all must reduce to 0).

    generic k(u): the symmetric top (memo eq. 18) under K = k_u (z_hat x p_body), with
    dV/dt = V'(u) du/dt = -k_u du/dt -- every torque form the project emits (fully lit specular
    + diffuse, partly lit; see ``partly_lit_depends_on_u_only``).  "fused": generated
    rhs_symtop's own accelerations (derive.codegen.fused_accelerations_any_psi) with
    V = potential_fully_lit()."""
    from symtop_gen.derive.codegen import fused_accelerations_any_psi
    from symtop_gen.derive.cone_torque import to_ref
    from symtop_gen.derive.rigid_body import symmetric_top_accelerations
    from symtop_gen.derive.rotations import R_body
    acc = symmetric_top_accelerations().subs(S.beta, (S.I_xy - S.I_z) / S.I_xy)
    pb = R_body() * sp.Matrix(P_REF)
    zxp = to_ref(sp.Matrix([-S.p_by, S.p_bx, 0]))
    accK = acc.subs({S.K_x: k_u * zxp[0], S.K_y: k_u * zxp[1], S.K_z: k_u * zxp[2]})
    accK = accK.subs(dict(zip(P_BODY, pb)))
    u = u_state()
    T = kinetic_energy()
    Lr = angular_momentum_ref()
    Lp = Lr.dot(sp.Matrix(P_REF))
    out = {
        "energy (generic k(u))": _d_dt(T, accK) - k_u * _d_dt(u, accK),
        "L_p (generic k(u))": _d_dt(Lp, accK),
    }
    fused = fused_accelerations_any_psi().subs(dict(zip(P_BODY, pb))).subs(S.beta, (S.I_xy - S.I_z) / S.I_xy)
    E_f, Lp_f = energy_and_Lp()
    out["energy (generated rhs_symtop)"] = _d_dt(E_f, fused)
    out["L_p (generated rhs_symtop)"] = _d_dt(Lp_f, fused)
    return out


def _zero(e):
    from symtop_gen.derive.verify import trig_poly_zero
    num = sp.numer(sp.together(sp.expand(e)))
    num = _unit_p(num)
    return trig_poly_zero(num)


def partly_lit_depends_on_u_only():
    """True if the emitted torque scalars (fully lit k1 p_z + k0, partly lit cone + top) depend on
    p_body only through p_z: substitute p_x = q cos g, p_y = q sin g; d/dg = 0."""
    from symtop_gen.derive.emit_partly_lit import total_coefficient_any
    kap = total_coefficient_any()
    q, g = sp.symbols("q_t g_t", positive=True)
    ok = True
    for expr, cond in kap.args:
        e = expr.subs({S.p_bx: q * sp.cos(g), S.p_by: q * sp.sin(g)})
        e = sp.simplify(sp.diff(e, g))
        ok = ok and e == 0
    return ok


# ---------------------------------------------------------------------------- f(c)
def f_of_c():
    """(dc/dt)^2 = f(c) from the three integrals (pole frame, u = c), E, L_p, Omega_z symbols."""
    E, Lp = sp.symbols("E L_p", real=True)
    V = potential_fully_lit(c)
    return (1 - c ** 2) * 2 * (E - S.I_z * w3 ** 2 / 2 - V) / S.I_xy - (Lp - S.I_z * w3 * c) ** 2 / S.I_xy ** 2, E, Lp


@lru_cache(maxsize=None)
def quartic_in_x():
    """a_0 .. a_4 with f(c0 + x) = sum a_i x^i, constants of motion from the initial state
    (pole frame: theta0 with c0 = cos, s0 = sin > 0, theta0', phi0', Omega_z; k1, k0, P)."""
    f, E, Lp = f_of_c()
    V0 = potential_fully_lit(c0)
    E0 = S.I_xy * (dth0 ** 2 + dph0 ** 2 * s0 ** 2) / 2 + S.I_z * w3 ** 2 / 2 + V0
    Lp0 = S.I_xy * dph0 * s0 ** 2 + S.I_z * w3 * c0
    fx = sp.expand(f.subs({E: E0, Lp: Lp0}).subs(c, c0 + x))
    fx = sp.expand(fx.subs(c0 ** 2, 1 - s0 ** 2))
    fx = sp.expand(fx.subs(c0 ** 2, 1 - s0 ** 2))
    # sp.factor of these multivariate polynomials runs Wang's algorithm, whose evaluation points
    # come from SymPy's global random generator: unseeded, a rare draw took over 10 minutes.
    # Seeded, the path (and its time, 0.1 s) is the same in every run; the factors are unique.
    sympy_random.seed(SYMPY_SEED)
    coeffs = [sp.factor(sp.expand(fx.coeff(x, i))) for i in range(5)]
    return coeffs


def quartic_checks():
    """(f(c0) = sin^2 theta0 theta0'^2, f from E and L_p satisfies d(c'^2)/dt = f'(c) c' along the
    equations of motion -- checked via c'' = f'(c)/2 against the generated accelerations)."""
    a = quartic_in_x()
    ok0 = sp.simplify(a[0] - s0 ** 2 * dth0 ** 2) == 0
    # c'' = f'(c)/2 along the fused accelerations (pole frame: p_ref = (0, 0, 1))
    from symtop_gen.derive.codegen import fused_accelerations_any_psi
    acc = fused_accelerations_any_psi().subs({S.p_bx: 0, S.p_by: 0, S.p_bz: 0})
    from symtop_gen.derive.rotations import R_body
    pb = R_body() * sp.Matrix([0, 0, 1])
    acc = fused_accelerations_any_psi().subs(dict(zip(P_BODY, pb))).subs(
        {S.p_X: 0, S.p_Y: 0, S.p_Z: 1, S.beta: (S.I_xy - S.I_z) / S.I_xy})
    cc = sp.cos(S.theta)
    cdd = _d_dt(_d_dt(cc, acc), acc)
    f, E, Lp = f_of_c()
    Ew, Lpw = energy_and_Lp()
    Ew = Ew.subs({S.p_X: 0, S.p_Y: 0, S.p_Z: 1})
    Lpw = Lpw.subs({S.p_X: 0, S.p_Y: 0, S.p_Z: 1})
    fp = sp.diff(f, c).subs({E: Ew, Lp: Lpw, w3: S.dpsi + S.dphi * cc}).subs(c, cc) / 2
    ok1 = _zero(cdd - fp)
    return ok0, ok1


def check_rows():
    """Beyond the memo: the exact solution's integrals and f(c) (rows of `make check`)."""
    from symtop_gen.derive.verify import Row
    v = lambda ok: "agrees" if ok else "erratum"  # noqa: E731
    rows = []
    for name, res in conservation_residuals().items():
        ok = _zero(res)
        what, form = name.split(" (", 1)
        form = form[:-1]
        rows.append(Row("exact", f"{what} {'T + V(u)' if what == 'energy' else '= L . p_hat'} "
                        f"conserved along {form}, fixed p_hat",
                        v(ok), "d/dt = 0 identically (mod sin^2 + cos^2 = 1, |p_hat| = 1)"))
    rows.append(Row("exact", "every emitted torque scalar (fully lit k1 p_z + k0, partly lit "
                    "cone + top) depends on p_body only through u = p_z: K = -V'(u) z x p",
                    v(partly_lit_depends_on_u_only()), "d/d(azimuth of p_perp) = 0 identically"))
    ok0, ok1 = quartic_checks()
    rows.append(Row("exact", "f(c) = (1-c^2) 2(E - I_z w^2/2 - V)/I_xy - (L_p - I_z w c)^2/I_xy^2: "
                    "c'' = f'(c)/2 along generated rhs_symtop (pole frame); f(c0) = sin^2 theta0 "
                    "theta0'^2", v(ok0 and ok1), "identically"))
    return rows


# ---------------------------------------------------------------------------- emitted
DESIGN_PARAMS = (S.a, S.b, S.h, S.alpha, S.A_C, S.A_T)


def coefficient_gradients():
    """d k1 / d(a, b, h, alpha, A_C, A_T) then d k0 / d(same): the torque's dependence on the
    shield (k1, k0 from derive.codegen.torque_coefficients; the period depends on the geometry
    only through P k1, P k0)."""
    from symtop_gen.derive.codegen import torque_coefficients
    k1, k0 = torque_coefficients()
    return [sp.diff(k1, g) for g in DESIGN_PARAMS] + [sp.diff(k0, g) for g in DESIGN_PARAMS]


def module_exact():
    from symtop_gen.codegen.emitter import Function
    a = quartic_in_x()
    k1, k0 = KC1, KC0
    E, Lp = energy_and_Lp()
    fns = [
        Function("quartic_coefficients", "beyond the memo (exact solution): out = a_0..a_4 with "
                 "(dc/dt)^2 = f(c0 + x) = sum a_i x^i, the fully lit shield (V(u) = -P(k1 u^2/2 "
                 "+ k0 u)), pole frame (Z along p_hat), from the initial theta0 (c0, s0 = cos, "
                 "sin), theta0', phi0' and Omega_z.  derive/exact.py.",
                 [("st", (c0, s0, dth0, dph0, w3)), ("inertia", INERTIA), ("k", (S.P, k1, k0))],
                 a),
        Function("energy_Lp", "beyond the memo (exact solution): out = (E = T + V(u), L . p_hat) "
                 "at state y for the fully lit shield, V(u) = -P (k1 u^2/2 + k0 u), u = p_body,z "
                 "(memo eqs. 14, 37, 47, 49); J and kg m^2/s.",
                 [("y", STATE), ("inertia", INERTIA), ("p_ref", P_REF), ("k", (S.P, k1, k0))],
                 [E, Lp]),
        Function("potential_fully_lit", "beyond the memo (exact solution): V(u) = -int k du (J) "
                 "of the fully lit shield + top, k = P (k1 u + k0), u = z_hat . p_hat (memo eqs. "
                 "47, 49): the torque is -V'(u) (z_hat x p_hat).",
                 [("u", U_SYM), ("k", (S.P, k1, k0))], [potential_fully_lit(U_SYM)], scalar=True),
        Function("torque_coefficient_gradients", "beyond the memo (exact solution, design "
                 "sensitivities): out = (dk1/dg for g in a, b, h, alpha, A_C, A_T, then dk0/dg), "
                 "the derivatives of torque_coefficients (memo eqs. 47-50) by SymPy.",
                 [("geom", GEOM)], coefficient_gradients()),
    ]
    return ("Exact solution of the memo's model (beyond the memo): the quartic f(c) and the "
            "integrals E = T + V, L . p_hat.", fns, _src("rotations", "kinematics", "cone_geometry", "surface_force", "cone_torque",
                      "flattop_torque", "exact", "codegen"))
