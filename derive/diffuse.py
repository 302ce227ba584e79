"""Diffuse (Lambertian) reflection, beyond the memo.

The surface model of derive.surface_force already carries a Lambertian fraction D next to the
specular fraction A (absorbed: 1 - A - D).  A Lambertian surface re-emits what it does not absorb
or mirror with the cosine law; the mean momentum of the re-emitted flux is 2/3 of it, along +N,
so the reaction on the surface is -(2/3) D P cos(chi) dS N.  These rows show the model is the
usual form and that it reduces to the memo's when D = 0, for the element force, the cone and the
flat top; the torque integrals with D are checked against quadrature in `make check`.
"""
import sympy as sp

from symtop_gen.derive import symbols as S


def check_rows():
    from symtop_gen.derive.cone_torque import cone_torque_full
    from symtop_gen.derive.flattop_torque import top_torque
    from symtop_gen.derive.surface_force import element_force
    from symtop_gen.derive.verify import compare, statement
    N = sp.Matrix([S.p_rho, S.p_gamma, S.p_alpha])       # a generic unit normal
    p = sp.Matrix([S.p_bx, S.p_by, S.p_bz])
    cos_chi = -p.dot(N)
    usual = S.P * cos_chi * S.dS * ((1 - S.A) * p - (2 * S.A * cos_chi + sp.Rational(2, 3) * S.D) * N)
    rows = [
        compare("diffuse-1", "element force: absorbed + specular A + Lambertian D vs the usual "
                "form P cos(chi) dS [(1-A) p - (2 A cos(chi) + 2D/3) N]",
                element_force(p, N, A=S.A, D=S.D), {"usual form": usual}),
        statement("diffuse-2", "element force with D = 0 is the memo's (eq 35)",
                  element_force(p, N, A=S.A, D=S.D).subs(S.D, 0) - element_force(p, N, A=S.A),
                  "identically"),
        statement("diffuse-3", "cone torque with D_C = 0 is the memo's (eq 47)",
                  (cone_torque_full(S.A_C, S.D_C).subs(S.D_C, 0) - cone_torque_full(S.A_C, 0)).applyfunc(sp.simplify),
                  "identically"),
        statement("diffuse-4", "flat-top torque does not depend on D_T",
                  sp.diff(top_torque(S.A_T, S.D_T), S.D_T),
                  "identically: the diffuse reaction is along the top's normal, through the axis"),
    ]
    return rows
