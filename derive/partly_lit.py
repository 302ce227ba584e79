"""The partly lit shield: cone torque when part of its top side is in shade.

Beyond the memo.  The memo's eq. (47) integrates the element torque over the
whole circle 0 <= gamma < 2 pi, which is right only while cos(chi) > 0 all round the cone
(eq. 33): Sun angle xi (from body +z) below the cone angle alpha.  Past that, part of the top
side faces away from the Sun and receives nothing.

Lit side.  With p_body = (p_x, p_y, p_z) (memo eq. 37) the incidence on the cone at azimuth
gamma is (cone_torque.cos_chi)

    cos chi(gamma) = -sin(alpha) p_z - cos(alpha) (p_x cos gamma + p_y sin gamma).

Write the transverse part of p_body as q (cos gamma0, sin gamma0), q = sqrt(p_x^2 + p_y^2),
gamma0 = atan2(p_y, p_x) (the azimuth the momentum flows *towards*; the Sun is at gamma0 + pi).
Then cos chi = -sin(alpha) p_z - cos(alpha) q cos(gamma - gamma0) > 0 iff
cos(gamma - gamma0) < c* = -tan(alpha) p_z / q.  So

* c* >= 1  : the whole circle is lit (the memo's case; Sun angle <= alpha),
* |c*| < 1 : the dark arc is gamma0 - gamma_d < gamma < gamma0 + gamma_d, gamma_d = arccos(c*),
             and the lit arc is its complement, gamma0 + gamma_d .. gamma0 + 2 pi - gamma_d
             (centred on the Sun side gamma0 + pi),
* c* <= -1 : the whole cone top is dark (only possible with p_z > 0).

gamma_d is evaluated as atan2(sqrt(max(cos^2(alpha) q^2 - sin^2(alpha) p_z^2, 0)),
-sin(alpha) p_z), which equals arccos(c*) on |c*| < 1, is 0 when fully lit, pi when fully dark,
and never divides by q or cos(alpha) (alpha = pi/2, the flat annulus, is all or nothing).

No mutual shadowing.  The lit top surface (flat top + cone, seen from the Sun's side) is the
graph z = f(x, y) over the disk r <= b of the concave function f = h for r <= a,
f = h - (r - a) cot(alpha) for a <= r <= b (a cone opening downwards, alpha <= pi/2).  A ray
from the Sun reaching a point of that graph from above cannot have crossed the graph before: the
region below the graph of a concave function is convex, so the segment between two of its points
stays in it, and a ray that entered the region and left again would have to leave through the
graph -- it cannot re-enter to hit a point of the graph further on.  Hence a surface element of
the top side is lit iff it faces the Sun locally (cos chi > 0), and the torque is the memo's
integrand integrated over the lit gamma range only.

Closed form.  By axial symmetry (checked: K(gamma + g0; Rz(g0) p') = Rz(g0) K(gamma; p')), the
integral over the lit arc equals Rz(gamma0) times the integral, with p' = (q, 0, p_z), over
gamma_d .. 2 pi - gamma_d.  That arc is symmetric about gamma = pi, so the x and z components
(odd in sin gamma) vanish identically and the torque is k (z_hat x p_body) with
k = K'_y / q, still of the memo's form (eq. 47) but with k depending on p_z, q and gamma_d.
The integrand is a cubic in cos gamma; its integral over the arc is exact (SymPy).  At
gamma_d = 0 it reduces identically to cone_torque.cone_torque_full (check row), at gamma_d = pi
to 0.  Every element force is proportional to cos chi, which vanishes on the shadow line, so
the derivative of the arc integral with respect to its end points vanishes there: the torque is
continuous *and* once differentiable across the boundary (the dark-arc correction grows as
(xi - alpha)^(3/2)); only the second derivative jumps.

The flat top going dark.  The top's cos chi is -p_z: it is lit iff p_z < 0 (Sun angle < 90 deg).
At p_z >= 0 the Sun is level with or behind the top; the cone formula above still gives the
torque on the cone's top side (for p_z > 0 only an arc, or nothing, of it is lit), but the model
*assumes the cylindrical body below the shield is in the shield's shadow*, and that is then false
(the Sun shines on the body and on the cone's underside, which the model does not contain).  So
the runtime must stop (event ``top_unlit``) or raise there; it must not extrapolate.
"""
from functools import lru_cache

import sympy as sp

from symtop_gen.derive import symbols as S
from symtop_gen.derive.cone_torque import (_trig_poly, cone_torque_full, cos_chi, lit_margin,
                                tidy_alpha, torque_rho_integrated)

q = sp.Symbol("q_perp", positive=True)           # sqrt(p_x^2 + p_y^2), the transverse part
gamma_d = sp.Symbol("gamma_d", nonnegative=True)  # half-width of the dark arc
gamma0 = sp.Symbol("gamma_0", real=True)          # azimuth of the transverse part of p_body
ca, sa = sp.cos(S.alpha), sp.sin(S.alpha)
P_BODY = sp.Matrix([S.p_bx, S.p_by, S.p_bz])


def Rz(g):
    return sp.Matrix([[sp.cos(g), -sp.sin(g), 0], [sp.sin(g), sp.cos(g), 0], [0, 0, 1]])


def c_star():
    """cos of the dark half-width: cos(gamma - gamma0) < c* on the lit side."""
    return -sp.tan(S.alpha) * S.p_bz / q


def cos_chi_rotated(g=S.gamma):
    """cos chi at azimuth g for p_body = (q, 0, p_z)."""
    return cos_chi().subs({S.p_bx: q, S.p_by: 0}).subs(S.gamma, g)


@lru_cache(maxsize=None)
def _arc_monomial(m, n):
    """Integral of cos^m sin^n over the lit arc gamma_d .. 2 pi - gamma_d."""
    return sp.expand(sp.integrate(sp.cos(S.gamma) ** m * sp.sin(S.gamma) ** n,
                                  (S.gamma, gamma_d, 2 * sp.pi - gamma_d)))


def integrate_lit_arc(expr):
    """Integral over the lit arc of a polynomial in cos(gamma), sin(gamma)."""
    poly = _trig_poly(expr)
    return sp.expand(sum(coef * _arc_monomial(m, n) for (m, n), coef in poly.terms()))


@lru_cache(maxsize=None)
def lit_arc_torque_rotated(A=S.A_C, D=S.D_C):
    """Torque on the lit arc for p_body = (q, 0, p_z), body components (x, z are 0)."""
    fr = torque_rho_integrated(A, D).subs({S.p_bx: q, S.p_by: 0})
    return fr.applyfunc(integrate_lit_arc)


def _sd_cd():
    return sp.symbols("S_d C_d", real=True)


@lru_cache(maxsize=None)
def partial_coefficient_raw(A=S.A_C, D=S.D_C):
    """k(p_z, q, gamma_d) = K'_y / q with K = k (z_hat x p_body) on the partly lit cone
    (valid for q > 0): the lit-arc integral as it comes."""
    return sp.expand(lit_arc_torque_rotated(A, D)[1] / q)


def full_coefficient(A=S.A_C, D=S.D_C):
    """k of the fully lit cone, K = k (z_hat x p_body) (memo eq. 47)."""
    from symtop_gen.derive.cone_torque import torque_scalar
    return torque_scalar(cone_torque_full(A, D))


@lru_cache(maxsize=None)
def partial_terms(A=S.A_C, D=S.D_C):
    """(B0, B1, B2) of k = (1 - gamma_d/pi) k_full + sin(gamma_d) (B0 + B1 cos gamma_d
    + B2 sin^2 gamma_d): the lit fraction of the full torque plus the shadow-line terms.
    Checked identically against partial_coefficient_raw (check row)."""
    SD, CD = _sd_cd()
    kk = sp.expand(partial_coefficient_raw(A, D).subs({sp.sin(gamma_d): SD, sp.cos(gamma_d): CD}))
    pol = sp.Poly(kk, gamma_d, SD, CD)
    assert set(pol.monoms()) <= {(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 1, 1), (0, 3, 0)}
    return tuple(tidy_alpha(pol.coeff_monomial(m)) for m in ((0, 1, 0), (0, 1, 1), (0, 3, 0)))


def partial_coefficient(A=S.A_C, D=S.D_C):
    """k(p_z, q, gamma_d) with K = k (z_hat x p_body) on the partly lit cone (q > 0)."""
    B0, B1, B2 = partial_terms(A, D)
    return ((1 - gamma_d / sp.pi) * full_coefficient(A, D)
            + sp.sin(gamma_d) * (B0 + B1 * sp.cos(gamma_d) + B2 * sp.sin(gamma_d) ** 2))


def dark_half_width():
    """gamma_d as a function of p_body: arccos(c*) on |c*| < 1, 0 fully lit, pi fully dark."""
    qq = sp.sqrt(S.p_bx ** 2 + S.p_by ** 2)
    return sp.atan2(sp.sqrt(sp.Max(ca ** 2 * qq ** 2 - sa ** 2 * S.p_bz ** 2, 0)), -sa * S.p_bz)


def dark_margin():
    """max over gamma of cos chi: the cone's top side is entirely dark iff this is <= 0."""
    return -sa * S.p_bz + ca * sp.sqrt(S.p_bx ** 2 + S.p_by ** 2)


def cone_torque_partial_expr(A=S.A_C, D=S.D_C):
    """The partly lit cone torque in body components, for any p_body with q > 0."""
    k = partial_coefficient(A, D).subs(gamma_d, dark_half_width()).subs(
        q, sp.sqrt(S.p_bx ** 2 + S.p_by ** 2))
    return sp.Matrix([-S.p_by, S.p_bx, 0]) * k


def cone_torque_any(A=S.A_C, D=S.D_C):
    """Cone torque for any lit fraction: the memo's eq. (47) where fully lit, the lit-arc
    closed form where partly lit, 0 where the top side is entirely dark."""
    full = cone_torque_full(A, D)
    part = cone_torque_partial_expr(A, D)
    m_lo, m_hi = lit_margin(), dark_margin()
    return sp.Matrix([sp.Piecewise((full[i], m_lo >= 0), (0, m_hi <= 0), (part[i], True))
                      for i in range(3)])


# ---------------------------------------------------------------------------- checks
def _zero(e):
    e = sp.expand(sp.expand_trig(sp.sympify(e)))
    return e == 0 or tidy_alpha(e) == 0


def _zero_mod_circle(e, pairs):
    """e == 0 modulo cos^2 + sin^2 = 1 for each (cos symbol, sin symbol) pair."""
    e = sp.expand(e)
    for C, Sn in pairs:
        e = sp.expand(sp.rem(e, Sn ** 2 + C ** 2 - 1, Sn))
    return e == 0


def axial_symmetry_ok(A=S.A_C, D=S.D_C):
    """K(gamma + g0; Rz(g0) p') - Rz(g0) K(gamma; p') == 0 for the rho-integrated density."""
    f = torque_rho_integrated(A, D)
    p_rot = Rz(gamma0) * sp.Matrix([q, 0, S.p_bz])
    lhs = f.subs({S.p_bx: p_rot[0], S.p_by: p_rot[1], S.p_bz: p_rot[2]}).subs(
        S.gamma, S.gamma + gamma0)
    rhs = Rz(gamma0) * f.subs({S.p_bx: q, S.p_by: 0})
    C, Sn, c, s = sp.symbols("C_0 S_0 c_g s_g", real=True)
    rep = {sp.cos(gamma0): C, sp.sin(gamma0): Sn, sp.cos(S.gamma): c, sp.sin(S.gamma): s}
    return all(_zero_mod_circle(sp.expand(sp.expand_trig(e)).subs(rep), [(C, Sn), (c, s)])
               for e in lhs - rhs)


def check_rows():
    """Symbolic checks of the partly lit derivation (rows of `make check`, 'Beyond the memo')."""
    from symtop_gen.derive.verify import Row
    rows = []
    A, D = S.A_C, S.D_C
    v = lambda ok: "agrees" if ok else "erratum"  # noqa: E731
    rows.append(Row("partly lit", "axial symmetry: K(gamma+g0; Rz(g0)p') = Rz(g0) K(gamma; p')",
                    v(axial_symmetry_ok(A, D)), "rho-integrated torque density, identically"))
    # the shadow line: cos chi = 0 at gamma = +-gamma_d when cos gamma_d = c*; lit side
    cc = [cos_chi_rotated(g).subs(sp.cos(gamma_d), c_star()) for g in (gamma_d, -gamma_d)]
    mid = sp.expand(cos_chi_rotated(sp.pi) - cos_chi_rotated(0) - 2 * ca * q)
    rows.append(Row("partly lit", "shadow line cos chi(gamma0 +- arccos c*) = 0, "
                    "c* = -tan(alpha) p_z/q; lit arc centred on the Sun side (gamma0 + pi)",
                    v(all(_zero(e) for e in cc) and mid == 0),
                    "cos chi(gamma0 + pi) - cos chi(gamma0) = 2 cos(alpha) q >= 0"))
    K = lit_arc_torque_rotated(A, D)
    rows.append(Row("partly lit", "lit-arc torque is along z_hat x p_body (x', z' components 0)",
                    v(K[0] == 0 and K[2] == 0), "identically in q, p_z, gamma_d, geometry"))
    raw = partial_coefficient_raw(A, D)
    red = (sp.Matrix([-S.p_by, S.p_bx, 0]) * raw.subs(gamma_d, 0)).subs(
        q, sp.sqrt(S.p_bx ** 2 + S.p_by ** 2)) - cone_torque_full(A, D)
    rows.append(Row("partly lit / 47", "partly lit cone torque at gamma_d = 0 (whole circle lit) "
                    "== fully lit eq. 47", v(all(_zero(e) for e in red)),
                    "identically, all p_body (specular A_C and Lambertian D_C)"))
    rows.append(Row("partly lit", "partly lit cone torque at gamma_d = pi (top side dark) == 0",
                    v(_zero(raw.subs(gamma_d, sp.pi))), "identically"))
    SD, CD = _sd_cd()
    diff = (partial_coefficient(A, D) - raw).subs({sp.sin(gamma_d): SD, sp.cos(gamma_d): CD})
    rows.append(Row("partly lit", "k = (1 - gamma_d/pi) k_full + sin(gamma_d) (B0 + B1 cos gamma_d "
                    "+ B2 sin^2 gamma_d)", v(_zero(diff)), "the emitted form == the arc integral"))
    fy = torque_rho_integrated(A, D).subs({S.p_bx: q, S.p_by: 0})[1].subs(S.gamma, gamma_d)
    fy = sp.expand(fy).subs(sp.cos(gamma_d), c_star())
    rows.append(Row("partly lit", "integrand 0 on the shadow line, so dK/d(gamma_d) = 0 there: "
                    "torque C^1 across the lit/partly-lit boundary", v(_zero(fy)),
                    "every element force is proportional to cos chi"))
    return rows
