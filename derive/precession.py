"""Fast-top precession and its nulling, memo eqs. (55)-(61).

The memo's procedure, carried out mechanically: take eq. 51 (lines 4-6, as derived in
equations_of_motion), differentiate once more along the flow, substitute the first-order
equations for every derivative that appears, and keep the terms of first order in the small
quantities Omega_phi, Omega_theta and the pressure terms K_i (Omega_psi is large, O(1)).
The bookkeeping is a parameter eps: Omega_phi -> eps Omega_phi, Omega_theta -> eps Omega_theta,
K_i -> eps K_i, then the coefficient of eps.
"""
from functools import lru_cache

import sympy as sp

from symtop_gen.derive import symbols as S
from symtop_gen.derive.equations_of_motion import G_total, g_functions

eps = sp.Symbol("epsilon", positive=True)
_K1f, _K2f, _K3f = (sp.Function(n)(S.phi, S.theta) for n in ("K_1", "K_2", "K_3"))


@lru_cache(maxsize=None)
def _flow():
    """State derivatives of eq. 51 with K_i as functions of (phi, theta)."""
    from symtop_gen.derive.equations_of_motion import accelerations_with_torque
    acc = accelerations_with_torque()
    sub = {S.K1: _K1f, S.K2: _K2f, S.K3: _K3f}
    return dict(zip(S.ANGLES + S.RATES, tuple(S.RATES) + tuple(a.subs(sub) for a in acc)))


def time_derivative(expr):
    """d/dt along eq. 51 (chain rule over the state, with K_i = K_i(phi, theta))."""
    flow = _flow()
    d = sum(sp.diff(expr, q) * flow[q] for q in S.ANGLES + S.RATES)
    return d.doit()


def _first_order(expr):
    """Coefficient of eps after the small-quantity scaling."""
    scale = {S.dphi: eps * S.dphi, S.dtheta: eps * S.dtheta,
             _K1f: eps * _K1f, _K2f: eps * _K2f, _K3f: eps * _K3f}
    e = expr.subs(scale, simultaneous=True)
    ser = sp.series(e, eps, 0, 2).removeO()
    return sp.simplify(ser.coeff(eps, 1))


@lru_cache(maxsize=None)
def second_derivatives_first_order():
    """memo eq. (55): (sin(theta) Omega_phi'', Omega_theta'', sin(theta) Omega_psi''), first
    order, with K_1, K_2 as symbols."""
    flow = _flow()
    st = sp.sin(S.theta)
    exprs = (st * time_derivative(flow[S.dphi]), time_derivative(flow[S.dtheta]),
             st * time_derivative(flow[S.dpsi]))
    back = {_K1f: S.K1, _K2f: S.K2, _K3f: S.K3}
    out = []
    for e in exprs:
        fo = _first_order(e)
        out.append(sp.factor(sp.simplify(fo.subs(back))))
    return tuple(out)


def nutation_solution_residual(printed_Omega_theta):
    """memo eq. (56): residual of Omega_theta(t) in the second line of eq. 55 with Omega_psi and
    K_1 constant; zero iff the expression solves it."""
    lhs2 = second_derivatives_first_order()[1]
    f = printed_Omega_theta
    return sp.simplify(sp.diff(f, S.t, 2) - lhs2.subs(S.dtheta, f))


def nutation_general_solution():
    """memo eq. (56) derived: the general solution of the second line of eq. 55."""
    fn = sp.Function("W")(S.t)
    lhs2 = second_derivatives_first_order()[1]
    sol = sp.dsolve(sp.Eq(fn.diff(S.t, 2), lhs2.subs(S.dtheta, fn)), fn)
    return sol.rhs


@lru_cache(maxsize=None)
def precession_rate_first_order():
    """memo eq. (57): Omega_phi for which sin(theta) Omega_psi'' = 0 in eq. 55 (K_2 symbol)."""
    third = second_derivatives_first_order()[2]
    sol = sp.solve(third, S.dphi)
    assert len(sol) == 1
    return sp.simplify(sol[0])


def precession_rate_explicit():
    """memo eq. (57) with K_2 = G g_2 (eqs. 52-54): a function of the geometry, phi, theta."""
    return precession_rate_first_order().subs(S.K2, G_total() * g_functions()[2])


def precession_rate_near_axis():
    """memo eq. (58): eq. 57 to first order in the transverse components p_X, p_Y."""
    w = precession_rate_first_order().subs(S.K2, S.G * g_functions()[2])
    e = w.subs({S.p_X: eps * S.p_X, S.p_Y: eps * S.p_Y}, simultaneous=True)
    return sp.simplify(sp.series(e, eps, 0, 2).removeO().subs(eps, 1))


def precession_rate_flat_axial():
    """memo eq. (59): eq. 57 for p_hat = +Z, A_C = A_T = A, alpha = pi/2."""
    w = precession_rate_explicit().subs({S.p_X: 0, S.p_Y: 0, S.p_Z: 1})
    w = w.subs({S.A_C: S.A, S.A_T: S.A}).subs(S.alpha, sp.pi / 2)
    return sp.factor(sp.simplify(w))


def nulling_function():
    """memo eq. (60)-(61): G(alpha); the precession (eq. 57) vanishes for every orientation iff
    G = 0, because g_2 is not identically zero."""
    return G_total()


def nulling_residual_scaled():
    """G I_xy sin(alpha) / (pi P): the same roots on 0 < alpha <= pi/2, free of P and I_xy."""
    return sp.expand(sp.simplify(G_total() * S.I_xy * sp.sin(S.alpha) / (sp.pi * S.P)))
