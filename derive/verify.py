"""Derived vs printed: the verdict for every numbered equation of the memo.

For each row the derivation's result is compared with each printed reading
(derive.memo_printed).  A reading *agrees* when the difference vanishes at random points
(numeric spot checks, relative 1e-9) and SymPy simplifies it to zero.  When no reading agrees
the row is an *erratum*, and the exact correction is looked for among single edits of the
printed form: a constant or simple factor, one term with the wrong sign, one symbol written for
another; failing those, the exact difference printed - derived is given.  Rows whose printed
content is a statement or a condition are checked by the identity they state and say so.

An erratum is a finding, not a failure: ``verify`` fails only if the derivation itself fails.
"""
import math
import random
from dataclasses import dataclass, field

import sympy as sp

from symtop_gen.derive import symbols as S

TOL = 1e-9
N_POINTS = 6


@dataclass
class Row:
    eq: str
    quantity: str
    verdict: str = ""
    detail: str = ""
    readings: dict = field(default_factory=dict)   # label -> "agrees" / "differs"


# ---------------------------------------------------------------------------- numeric sampling
_UNIT_GROUPS = ((S.p_X, S.p_Y, S.p_Z), (S.p_bx, S.p_by, S.p_bz), (S.p_rho, S.p_gamma, S.p_alpha))


def _sample(symbols, rng):
    vals = {}
    for grp in _UNIT_GROUPS:
        if set(grp) & symbols:
            v = [rng.gauss(0, 1) for _ in range(3)]
            n = math.sqrt(sum(c * c for c in v))
            v = [c / n for c in v]
            if grp[2] in (S.p_alpha, S.p_bz):
                v[2] = -abs(v[2])           # the lit side (memo eq. 33)
            vals.update(dict(zip(grp, v)))
    for s in symbols:
        if s in vals:
            continue
        name = s.name
        if s in (S.alpha,):
            vals[s] = rng.uniform(0.4, 1.5)
        elif s in (S.a,):
            vals[s] = rng.uniform(0.2, 0.9)
        elif s in (S.b,):
            vals[s] = rng.uniform(1.0, 2.0)
        elif s in (S.A_C, S.A_T, S.A, S.D_C, S.D_T, S.D):
            vals[s] = rng.uniform(0.05, 0.6)
        elif s in (S.beta,):
            vals[s] = rng.uniform(-0.6, 0.6)
        elif s in (S.chi, S.gamma_N):
            vals[s] = rng.uniform(0.1, 1.4)
        elif name.startswith("I"):
            vals[s] = rng.uniform(1.0, 3.0)
        else:
            vals[s] = rng.uniform(0.3, 1.7) * rng.choice((1, 1, -1)) if s.is_real and not s.is_positive \
                else rng.uniform(0.3, 1.7)
    return vals


def _values(expr):
    if isinstance(expr, sp.MatrixBase):
        return list(expr)
    return [sp.sympify(expr)]


def _lam(syms, e):
    return sp.lambdify(syms, e, modules="mpmath")


def numerically_equal(e1, e2, point_subs=None, seed=1):
    """True if e1 == e2 at N_POINTS random points (after point_subs, symbol -> expression)."""
    import mpmath
    a, b = _values(e1), _values(e2)
    if len(a) != len(b):
        return False
    rng = random.Random(seed)
    dep = dict(point_subs or {})
    a = [sp.sympify(e).subs(dep) for e in a]
    b = [sp.sympify(e).subs(dep) for e in b]
    syms = set()
    for e in a + b:
        syms |= e.free_symbols
    order = sorted(syms, key=lambda s: s.name)
    fa = [_lam(order, e) for e in a]
    fb = [_lam(order, e) for e in b]
    with mpmath.workdps(30):
        for _ in range(N_POINTS):
            v = _sample(set(order), rng)
            args = [mpmath.mpf(v[s]) for s in order]
            for x, y in zip(fa, fb):
                xv, yv = complex(x(*args)), complex(y(*args))
                if abs(xv - yv) > TOL * max(1.0, abs(xv), abs(yv)):
                    return False
    return True


def trig_poly_zero(d):
    """Exact test that d == 0 when d is rational in sin, cos, tan of plain symbols: write
    s = sin(x), c = cos(x), take the numerator and reduce it modulo s^2 + c^2 - 1.
    Returns None when d is not of that form."""
    d = sp.expand(sp.expand_trig(sp.expand(d)))
    if d == 0:
        return True
    atoms = sorted({f.args[0] for f in d.atoms(sp.sin, sp.cos, sp.tan)}, key=sp.default_sort_key)
    if any(not a.is_Symbol for a in atoms):
        return None
    rep, pairs = {}, []
    for x in atoms:
        s_, c_ = sp.Dummy("s"), sp.Dummy("c")
        rep.update({sp.sin(x): s_, sp.cos(x): c_, sp.tan(x): s_ / c_})
        pairs.append((s_, c_))
    e = d.xreplace(rep)
    if e.atoms(sp.Function) - e.atoms(sp.Symbol):
        if any(isinstance(f, sp.Function) for f in e.atoms(sp.Function)):
            return None
    num = sp.expand(sp.numer(sp.together(e)))
    try:
        for s_, c_ in pairs:
            num = sp.expand(sp.rem(num, s_ ** 2 + c_ ** 2 - 1, s_))
    except sp.PolynomialError:
        return None
    return num == 0


def symbolically_equal(e1, e2, point_subs=None):
    """True if proved equal, False if SymPy could not prove it (never a disproof: numerics
    decide disagreement)."""
    a, b = _values(e1), _values(e2)
    for x, y in zip(a, b):
        d = sp.sympify(x) - sp.sympify(y)
        if point_subs:
            d = d.subs(point_subs)
        z = trig_poly_zero(d)
        if z:
            continue
        if sp.count_ops(d) > 300 or sp.simplify(d) != 0:
            return False
    return True


def equal(e1, e2, point_subs=None):
    """(equal?, how): numeric spot checks, then symbolic simplification."""
    if not numerically_equal(e1, e2, point_subs):
        return False, ""
    if symbolically_equal(e1, e2, point_subs):
        return True, "symbolic + numeric"
    return True, "numeric (SymPy could not simplify the difference to 0)"


# ---------------------------------------------------------------------------- edit search
_SWAPS = ((S.phi, S.psi), (S.psi, S.phi), (S.phi, S.theta), (S.theta, S.psi),
          (S.dphi, S.dpsi), (S.dpsi, S.dphi), (S.dphi, S.dtheta), (S.dtheta, S.dpsi))


def _pretty(e):
    return sp.sstr(e)


def find_erratum(derived, printed, point_subs=None, expand_subs=None):
    """The simplest single edit making ``printed`` agree with ``derived``, as text (or None).

    ``expand_subs``: substitutions (memo's auxiliaries -> their printed definitions) applied
    after the edit and before comparing."""
    def ok(target, candidate):
        c = candidate
        for s in expand_subs or ():
            c = c.subs(s)
        return numerically_equal(target, c, point_subs)

    items_d, items_p = _values(derived), _values(printed)
    # per component: find the components that differ
    diff_idx = []
    for i, (d, p) in enumerate(zip(items_d, items_p)):
        pe = p
        for s in expand_subs or ():
            pe = pe.subs(s)
        if not numerically_equal(d, pe, point_subs):
            diff_idx.append(i)
    where = lambda i: "" if len(items_d) == 1 else f" (component {i + 1})"  # noqa: E731
    fixes = []
    for i in diff_idx:
        d, p = items_d[i], sp.sympify(items_p[i])
        fix = None
        # 1. a constant or a simple factor
        pe = p
        for s in expand_subs or ():
            pe = pe.subs(s)
        try:
            ratio = sp.simplify((pe / d).subs(point_subs or {})) if d != 0 else None
        except Exception:  # pragma: no cover
            ratio = None
        state = set(S.ANGLES) | set(S.RATES) | {S.gamma, S.rho, S.chi, S.gamma_N}
        if (ratio is not None and ratio != 0 and sp.count_ops(ratio) <= 6
                and not ratio.free_symbols & state and numerically_equal(d * ratio, pe, point_subs)):
            fix = f"printed = derived x ({_pretty(ratio)}){where(i)}"
        # 2. one term of one sum with the wrong sign
        if fix is None:
            for node in sp.preorder_traversal(p):
                if isinstance(node, sp.Add):
                    for term in node.args:
                        cand = p.xreplace({node: node - 2 * term})
                        if ok(d, cand):
                            fix = f"sign of the term {_pretty(term)}{where(i)}: should be {_pretty(-term)}"
                            break
                if fix:
                    break
        # 3. one symbol written for another
        if fix is None:
            for s_from, s_to in _SWAPS:
                if s_from in p.free_symbols:
                    if ok(d, p.xreplace({s_from: s_to})):
                        fix = f"{s_from} should be {s_to}{where(i)}"
                        break
        # 4. the exact difference
        if fix is None:
            dd = sp.simplify((pe - d).subs(point_subs or {}))
            fix = f"printed - derived = {_pretty(dd)}{where(i)}"
        fixes.append(fix)
    if len(fixes) > 1 and len(fixes) == len(items_d):
        stripped = {f.rsplit(" (component", 1)[0] for f in fixes}
        if len(stripped) == 1:
            return stripped.pop() + " (every component)"
    return "; ".join(fixes) if fixes else None


# ---------------------------------------------------------------------------- the rows
def compare(eq, quantity, derived, readings, point_subs=None, expand_subs=None, note=""):
    """One row: does any reading agree with the derivation?  Else which erratum."""
    row = Row(eq, quantity)
    agree = []
    for label, pr in readings.items():
        pe = pr
        for s in expand_subs or ():
            pe = pe.subs(s)
        ok, how = equal(derived, pe, point_subs)
        row.readings[label] = "agrees" if ok else "differs"
        if ok:
            agree.append((label, how))
    if agree:
        labels = ", ".join(l for l, _ in agree)
        many = len(readings) > 1
        row.verdict = "agrees"
        row.detail = (f"reading {labels}" if many else "") + \
            ("; " if many else "") + agree[0][1] + (f"; {note}" if note else "")
        others = [l for l in readings if l not in [a for a, _ in agree]]
        if others:
            row.detail += "; reading(s) " + ", ".join(others) + " differ"
        return row
    fixes = []
    for label, pr in readings.items():
        fx = find_erratum(derived, pr, point_subs, expand_subs)
        fixes.append((f"reading {label}: " if len(readings) > 1 else "") + (fx or "?"))
    row.verdict = "erratum"
    row.detail = " | ".join(fixes) + (f"; {note}" if note else "")
    return row


def statement(eq, quantity, residual, what):
    """A printed statement checked by the identity it states (residual must vanish)."""
    vals = _values(residual)
    ok = all(sp.simplify(v) == 0 for v in vals)
    return Row(eq, quantity, "agrees" if ok else "erratum", what if ok else f"identity fails: {vals}")


def _sig(x, n):
    """x rounded to n significant figures, as an exact rational (for printed numbers)."""
    return sp.Rational(f"{float(x):.{n - 1}e}")


def not_comparable(eq, quantity, reason):
    return Row(eq, quantity, "not comparable", reason)


def rows():
    """Every row of the verdict table, in memo order."""
    from symtop_gen.derive import cone_geometry as CG
    from symtop_gen.derive import cone_torque as CT
    from symtop_gen.derive import equations_of_motion as EM
    from symtop_gen.derive import flattop_torque as FT
    from symtop_gen.derive import kinematics as KI
    from symtop_gen.derive import precession as PR
    from symtop_gen.derive import rigid_body as RB
    from symtop_gen.derive import rotations as RO
    from symtop_gen.derive import surface_force as SF
    from symtop_gen.derive.memo_printed import printed, R_ALPHA, R_GAMMA, R_RHO

    M = printed()
    out = []
    add = out.append

    # --- section 2: rigid body
    cross, tensor = RB.angular_momentum_density()
    add(compare("1", "L density r x (Omega x r)", cross, M["1"]["integrand"]))
    add(compare("1", "L density (r^2 delta - r r) . Omega", tensor, M["1"]["tensor"]))
    add(statement("2", "dL/dt = sum r x F", RB.newton_torque_identity(),
                  "d/dt(r x m v) - r x m a = 0 identically"))
    add(statement("3", "Euler's equations dL/dt + Omega x L = K (body)", RB.body_frame_balance(),
                  "R d/dt(R^T L_b) = L_b' + Omega x L_b, Omega from R itself"))
    add(compare("4", "Euler's equations, principal axes", RB.euler_equations(),
                M["4"]["residuals"]))
    add(statement("5", "rotating-frame balance dL/dt + zeta x L = K", RB.rotating_frame_balance(),
                  "R_y d/dt(R_y^T L) = L' + zeta x L with zeta = lambda' eta_hat"))
    add(compare("6", "R = Rz(psi) Rx(theta) Rz(phi)", RO.R_body(), M["6"]["R"]))
    Rb = RO.R_body()
    add(statement("7", "R maps ref -> body (orthonormal, det 1)",
                  sp.Matrix(list(sp.simplify(Rb * Rb.T - sp.eye(3))) + [sp.simplify(Rb.det() - 1)]),
                  "R R^T = 1, det R = 1; rows of R are the body axes in ref components"))
    add(compare("8", "Rz(kappa)", RO.R_z(S.kappa), M["8"]["Rz"]))
    add(compare("9", "Rx(kappa)", RO.R_x(S.kappa), M["9"]["Rx"]))
    add(compare("10", "R(phi, theta, psi) explicit", Rb, M["10"]["R"]))
    add(compare("11", "fixed -> rotating frame R_y(lambda)", RO.R_ref_from_fixed(S.lam),
                {"printed": M["12"]["Ry"]["printed"].subs(S.kappa, S.lam)}))
    add(compare("12", "Ry(kappa)", RO.R_y(S.kappa), M["12"]["Ry"]))
    parts = KI.omega_parts()
    for name in ("Omega_phi", "Omega_theta", "Omega_psi"):
        add(compare("13", name + " (body)", parts[name], M["13"][name]))
    add(compare("14", "Omega body = -skew(R' R^T)", KI.omega_body(), M["14"]["Omega"]))
    gb = RB.general_body_residuals()
    for i in range(3):
        add(compare("15", f"general body, line {i + 1}", gb[i], M["15"][f"line{i + 1}"]))
    add(compare("16", "beta", RB.beta_definition(), M["16"]["beta"]))
    st = RB.symmetric_top_residuals()
    for i in range(3):
        add(compare("17", f"symmetric top, line {i + 1}", st[i], M["17"][f"line{i + 1}"]))
    acc = RB.symmetric_top_accelerations()
    for i, q in enumerate(("phi''", "theta''", "psi''")):
        add(compare("18", f"first-order form, {q}", acc[i], M["18"][f"line{i + 4}"]))
    add(compare("19", "third of eqs 17 as d/dt(psi' + phi' cos theta)", st[2], M["19"]["residual"]))
    add(compare("20", "axial integral psi' + phi' cos theta", RB.axial_rate(), M["20"]["integral"],
                note="conserved: d/dt along eq 18 with K_z = 0 simplifies to "
                     f"{RB.axial_rate_derivative().subs(S.K_z, 0)}"))
    add(statement("21", "psi' + phi' cos theta = int K_z/((1-beta)I_xy) dt + const",
                  RB.axial_rate_derivative() - S.K_z / ((1 - S.beta) * S.I_xy),
                  "d/dt(psi' + phi' cos theta) = K_z/((1-beta) I_xy) along eq 18"))
    add(compare("22", "variational equation", RB.axial_rate_variation()[0], M["22"]["variation"]))

    # --- section 3.1: conical coordinates
    pt = CG.point()
    on_surface = {S.r_cyl: sp.sqrt(pt[0] ** 2 + pt[1] ** 2), S.z: pt[2], S.x: pt[0], S.y: pt[1]}
    add(compare("23", "tan(alpha) on the cone", sp.tan(S.alpha), M["23"]["tan_alpha"],
                point_subs=on_surface))
    add(compare("24", "cone surface residual (0 on the cone)", sp.Integer(0), M["24"]["residual"],
                point_subs=on_surface))
    add(compare("25", "body coordinates of a cone point", pt, M["25"]["xyz"]))
    add(not_comparable("26", "(x,y,z) = R(alpha,gamma)(rho,gamma,alpha)",
                       "relates vector components, not coordinates: the columns of R(alpha,gamma) "
                       "are rho_hat, gamma_hat, alpha_hat in body components (row 27)"))
    add(compare("27", "R(alpha, gamma) = [rho_hat gamma_hat alpha_hat]", CG.conical_basis(),
                M["27"]["R"]))

    # --- section 3.2: surface force
    chi_from_p = {S.gamma_N: sp.pi - S.chi}
    add(compare("28", "(dF_perp into the surface, dF_par along the tangent)",
                SF.normal_and_parallel(), M["28"]["dF"], point_subs=chi_from_p,
                note="gamma_N = pi - chi (eqs 29, 34)"))
    add(Row("29", "cos(gamma_N) = P . N", "agrees", "definition (adopted: cos gamma_N = p_hat . N)"))
    t1, t2 = SF.tangential_norm_identity()
    add(statement("30", "|P - (P.N)N| = |P x N| = P sin(gamma_N)", sp.Matrix([t1, t2]),
                  "as norms (the printed form equates a vector with a scalar: norm bars lost)"))
    pc = sp.Matrix([S.p_rho, S.p_gamma, S.p_alpha])
    F_c = SF.element_force(pc, sp.Matrix([0, 0, 1]), A=S.A)
    add(compare("31", "element force, conical frame", F_c, M["31"]["dF"],
                point_subs={S.gamma_N: sp.acos(S.p_alpha)}, note="cos gamma_N = p_alpha"))
    add(Row("32", "p_rho = P_rho/P, ...", "agrees", "definition (unit direction components)"))
    add(not_comparable("33", "full illumination P . N < 0",
                       "a condition; derived equivalent: min over the cone of cos chi = "
                       f"{_pretty(CT.lit_margin())} > 0, i.e. Sun angle < alpha; beyond it the "
                       "runtime switches to the partly lit form (derive/partly_lit.py), or stops "
                       "with partly_lit='stop'"))
    add(compare("34", "cos(chi) = -P.N = -cos(gamma_N)", -sp.cos(S.gamma_N), M["34"]["cos_chi"]))
    F35, _ = SF.element_force_conical(A=S.A)
    add(compare("35", "element force in chi", F35, M["35"]["dF"],
                point_subs={S.chi: sp.acos(-S.p_alpha)}))
    add(compare("3.2.2", "radiation pressure f_Sun/c at 1 AU (N/m^2)",
                _sig(SF.radiation_pressure_1au(), 2), M["3.2.2"]["P_rad"],
                note=f"derived {float(SF.radiation_pressure_1au()):.6e}, compared at the printed "
                     "2 significant figures"))
    chi_memo = SF.wind_aberration_angle(30 * 10 ** 3, 400 * 10 ** 3)
    add(compare("36", "wind aberration angle (deg), V_orb = 30, V_wind = 400 km/s",
                _sig(sp.deg(chi_memo), 2), M["36"]["chi_deg"],
                note=f"derived atan(V_orb/V_wind) = {float(sp.deg(chi_memo)):.4f} deg; with "
                     f"V_orb = 29.78 km/s: {float(sp.deg(SF.wind_aberration_angle())):.4f} deg"))

    # --- section 3.3: cone torque
    pcone = (CG.conical_basis().T * sp.Matrix([S.p_bx, S.p_by, S.p_bz]))
    cone_subs = {S.p_rho: pcone[0], S.p_gamma: pcone[1], S.p_alpha: pcone[2],
                 S.chi: sp.acos(-pcone[2])}
    add(Row("37", "conical components R(alpha,gamma)^-1 R p", "agrees",
            "definition (adopted: p_cone = R(alpha,gamma)^T p_body, p_body = R p_ref)"))
    add(compare("38", "cos(chi) in Euler angles", CT.to_ref(CT.cos_chi()), M["38"]["cos_chi"]))
    add(Row("39", "p_X = P_X/P, ...", "agrees", "definition"))
    RcT = CG.conical_basis().T
    add(compare("40", "force integrand (conical frame)", RcT * CT.force_density(S.A_C, 0),
                M["40"]["integrand"], point_subs=cone_subs))
    add(compare("40", "slant limits f, f + S", sp.Matrix(CG.rim_slant_distances()),
                M["40"]["limits"]))
    r_c = CG.point_in_cone_frame()
    add(compare("41", "torque integrand (conical frame)", RcT * CT.torque_density(S.A_C, 0),
                M["41"]["integrand"],
                point_subs={**cone_subs, R_RHO: r_c[0], R_GAMMA: r_c[1], R_ALPHA: r_c[2]}))
    add(compare("42", "r in conical components", r_c, M["42"]["r_cone"]))
    add(compare("42", "r in body coordinates", pt, M["42"]["xyz"]))
    d44 = [{S.B1: M["44"]["B1"]["printed"], S.B2: M["44"]["B2"]["printed"]},
           {S.Q: M["45"]["Q"]["printed"], S.U: M["45"]["U"]["printed"]}]
    add(compare("43", "rho-integrated torque integrand (conical)",
                CT.torque_rho_integrated_conical(S.A_C, 0), M["43"]["integrand"],
                point_subs=cone_subs, expand_subs=d44))
    f, fS = CG.rim_slant_distances()
    B1d = -sp.integrate(r_c[0] * CT.area_element(), (S.rho, f, fS)) / (S.b - S.a)
    B2d = (1 - S.A_C) * sp.integrate(r_c[2] * CT.area_element(), (S.rho, f, fS)) / (S.b - S.a)
    add(compare("44", "B1 = -int r_rho rho sin(alpha) drho/(b-a)", B1d, M["44"]["B1"],
                expand_subs=d44[1:]))
    add(compare("44", "B2 = Q int r_alpha rho sin(alpha) drho/(b-a)", B2d, M["44"]["B2"],
                expand_subs=d44[1:]))
    add(compare("45", "Q (absorbed fraction)", 1 - S.A_C, M["45"]["Q"]))
    add(compare("45", "U = alpha_hat . r", r_c[2], M["45"]["U"]))
    add(compare("46", "rho-integrated torque integrand (body)", CT.torque_rho_integrated(S.A_C, 0),
                M["46"]["integrand"], point_subs=cone_subs, expand_subs=d44))
    Kc = CT.cone_torque_full(S.A_C, 0)
    kc = CT.torque_scalar(Kc)
    add(compare("47", "cone torque K = V (z x p_body), given V", CT.to_ref(Kc), M["47"]["K"],
                expand_subs=[{S.V: CT.to_ref(kc)}]))
    add(compare("48", "V (cone torque scalar)", CT.to_ref(kc), M["48"]["V"], expand_subs=d44))
    Kt = FT.top_torque(S.A_T, 0)
    kt = CT.torque_scalar(Kt)
    add(compare("49", "flat-top torque K = W (z x p_body), given W", CT.to_ref(Kt), M["49"]["K"],
                expand_subs=[{S.W: CT.to_ref(kt)}]))
    add(compare("49", "flat top as the cone's limit a->0, b->a, alpha->pi/2", Kt,
                {"derived limit": FT.top_torque_as_cone_limit()}))
    add(compare("50", "W (flat-top torque scalar)", CT.to_ref(kt), M["50"]["W"]))
    Vp = M["48"]["V"]["printed"]
    for s in d44:
        Vp = Vp.subs(s)
    a_in = sp.Symbol("a_in", positive=True)
    Vlim = sp.limit(sp.limit(Vp.subs(S.a, a_in).subs(S.b, S.a).subs(S.A_C, S.A_T), S.alpha, sp.pi / 2), a_in, 0)
    add(compare("49-50", "printed eq 48 in the limit a->0, b->a, alpha->pi/2 vs printed W",
                M["50"]["W"]["printed"], {"limit of printed 48": Vlim},
                note="the memo's own route from eq 48 to eq 50"))

    # --- section 4: equations of motion
    lines13 = (sp.Matrix([S.dphi, S.dphi]), sp.Matrix([S.dtheta, S.dtheta]), sp.Matrix([S.dpsi, S.dpsi]))
    for i in range(3):
        add(compare("51", f"line {i + 1}: d/dt angle = rate", lines13[i], M["51"][f"line{i + 1}"]))
    accK = EM.accelerations_with_torque()
    for i, q in enumerate(("phi''", "theta''", "psi''")):
        add(compare("51", f"line {i + 4}: {q}", accK[i], M["51"][f"line{i + 4}"]))
    g = EM.g_functions()
    Gd = EM.G_total()
    gsub = [{S.g1: M["53"]["g1"]["printed"], S.g2: M["53"]["g2"]["printed"],
             S.g3: M["53"]["g3"]["printed"]}, {S.g1: M["53"]["g1"]["printed"]},
            {S.g0: M["53"]["g0"]["printed"]}, {S.G: Gd}]
    Kterms = EM.torque_terms()
    for i in range(3):
        add(compare("52", f"K_{i + 1} = G g_{i + 1}", Kterms[i], M["52"][f"K{i + 1}"],
                    expand_subs=gsub, note="K_i from the torque in eq 18; printed g_i of eq 53"))
    for i in range(4):
        add(compare("53", f"g_{i}", g[i], M["53"][f"g{i}"],
                    expand_subs=[{S.g1: M["53"]["g1"]["printed"]}, {S.g0: M["53"]["g0"]["printed"]}]))
    GC, GT = EM.G_parts()
    add(compare("54", "G_C (cone)", GC, M["54"]["G_C"]))
    add(compare("54", "G_T (flat top)", GT, M["54"]["G_T"]))

    # --- section 5: precession
    sd = PR.second_derivatives_first_order()
    st_ = sp.sin(S.theta)
    for i, q in enumerate(("Omega_phi''", "Omega_theta''", "Omega_psi''")):
        der = sd[i] / st_ if i != 1 else sd[i]
        add(compare("55", f"first-order {q}", der, M["55"][f"line{i + 1}"]))
    res56 = PR.nutation_solution_residual(M["56"]["Omega_theta"]["printed"])
    add(statement("56", "Omega_theta(t) solves line 2 of eq 55", res56,
                  "the printed solution satisfies the derived eq 55 (Omega_psi, K_1 constant); "
                  f"dsolve gives {_pretty(PR.nutation_general_solution())}"))
    add(compare("57", "precession rate", PR.precession_rate_first_order(), M["57"]["Omega_phi"]))
    add(compare("58", "precession rate, first order in p_X, p_Y", PR.precession_rate_near_axis(),
                M["58"]["Omega_phi"]))
    add(compare("59", "precession rate, p = Z, A_C = A_T, alpha = pi/2",
                PR.precession_rate_flat_axial(), M["59"]["Omega_phi"]))
    w57 = PR.precession_rate_explicit()
    add(statement("60", "nulling condition G = 0",
                  sp.Matrix([sp.simplify(w57.subs(S.P, 0)), sp.simplify(sp.diff(w57 / Gd, S.P))]),
                  "Omega_phi of eq 57 is G times a function of orientation only, so it vanishes "
                  "for every orientation iff G = 0"))
    res = PR.nulling_residual_scaled()
    add(compare("61", "nulling residual = G I_xy sin(alpha)/(pi P)", res, M["61"]["residual"],
                note="same roots as G on 0 < alpha <= pi/2"))
    return out


def table_markdown(rs):
    lines = ["| eq | quantity | verdict | detail |", "|---|---|---|---|"]
    for r in rs:
        det = r.detail.replace("|", "\\|")
        lines.append(f"| {r.eq} | {r.quantity} | {r.verdict} | {det} |")
    return "\n".join(lines) + "\n"
