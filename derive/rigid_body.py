"""Euler's equations and the symmetric top, memo eqs. (1)-(5) and (15)-(22).

The chain of reasoning, each step computed:

* eq. (1)  L = sum m r x (Omega x r) = I . Omega, with I = sum m (r^2 delta - r r);
* eq. (2)  dL/dt = sum r x F = K for a system of point masses (Newton);
* eq. (3)  the same balance in body components: R maps ref -> body, so with
  L_ref = R^T L_body, dL_ref/dt = R^T (dL_body/dt + Omega x L_body);
* eq. (4)  eq. (3) with the principal inertia tensor diag(I_x, I_y, I_z);
* eq. (15) eq. (4) with Omega from eq. (14) (kinematics), divided by I_i;
* eqs. (16)-(18) the symmetric top I_x = I_y = I_xy, I_z = (1 - beta) I_xy, solved for the
  Euler-angle accelerations;
* eqs. (19)-(22) the axial angular-momentum integral.
"""
from functools import lru_cache

import sympy as sp

from symtop_gen.derive import symbols as S
from symtop_gen.derive.kinematics import omega_body, omega_dot_body, time_functions, to_symbols
from symtop_gen.derive.rotations import R_euler, skew

r_vec = sp.Matrix([S.x, S.y, S.z])
Omega_vec = sp.Matrix([S.Om_x, S.Om_y, S.Om_z])
K_vec = sp.Matrix([S.K_x, S.K_y, S.K_z])


def angular_momentum_density():
    """memo eq. (1): r x (Omega x r) per unit mass, and the inertia-tensor form."""
    cross_form = r_vec.cross(Omega_vec.cross(r_vec))
    tensor = (r_vec.dot(r_vec)) * sp.eye(3) - r_vec * r_vec.T
    return cross_form, tensor * Omega_vec


def newton_torque_identity():
    """memo eq. (2): d/dt (r x m v) - r x m a, which vanishes identically (returned)."""
    rt = sp.Matrix([sp.Function(f"r{i}", real=True)(S.t) for i in range(3)])
    L = rt.cross(rt.diff(S.t))
    return (L.diff(S.t) - rt.cross(rt.diff(S.t, 2))).applyfunc(sp.simplify)


def body_frame_balance():
    """memo eq. (3): R (d/dt)(R^T L_b) - (L_b' + Omega x L_b), which must vanish.

    Derived with a general time-dependent L_body and Omega from the rotation itself."""
    Lb = sp.Matrix([sp.Function(f"L{i}", real=True)(S.t) for i in "xyz"])
    Rt = R_euler(*time_functions())
    lhs = Rt * (Rt.T * Lb).diff(S.t)
    w = sp.Matrix(omega_body())
    subs = dict(zip(S.ANGLES, time_functions()))
    w_t = w.subs({S.dphi: time_functions()[0].diff(S.t), S.dtheta: time_functions()[1].diff(S.t),
                  S.dpsi: time_functions()[2].diff(S.t)}).subs(subs)
    rhs = Lb.diff(S.t) + w_t.cross(Lb)
    return (lhs - rhs).applyfunc(lambda e: sp.simplify(sp.expand(e)))


def rotating_frame_balance():
    """memo eq. (5): in a frame turning at zeta = lambda' about its eta (= Y) axis,
    R_y (d/dt)(R_y^T L) - (L' + zeta x L), which must vanish."""
    from symtop_gen.derive.rotations import R_y
    lt = sp.Function("lambda", real=True)(S.t)
    Lr = sp.Matrix([sp.Function(f"L{i}", real=True)(S.t) for i in ("xi", "eta", "zeta")])
    Ry = R_y(lt)
    zeta = sp.Matrix([0, lt.diff(S.t), 0])
    return (Ry * (Ry.T * Lr).diff(S.t) - Lr.diff(S.t) - zeta.cross(Lr)).applyfunc(sp.simplify)


def euler_equations(I_diag=(S.I_x, S.I_y, S.I_z)):
    """memo eq. (4): I Omega' + Omega x (I Omega) - K = 0 (residuals), Omega' = (dOm_x, ...)."""
    I = sp.diag(*I_diag)
    dOm = sp.Matrix([S.dOm_x, S.dOm_y, S.dOm_z])
    return I * dOm + Omega_vec.cross(I * Omega_vec) - K_vec


def _in_euler_angles(residuals):
    """Substitute Omega and Omega' by their Euler-angle forms (eq. 14 and its derivative)."""
    w = omega_body()
    dw = omega_dot_body()
    subs = {S.Om_x: w[0], S.Om_y: w[1], S.Om_z: w[2],
            S.dOm_x: dw[0], S.dOm_y: dw[1], S.dOm_z: dw[2]}
    return residuals.subs(subs).applyfunc(sp.expand)


@lru_cache(maxsize=None)
def general_body_residuals():
    """memo eq. (15): eq. (4) in Euler angles, row i divided by I_i (each = 0)."""
    res = _in_euler_angles(euler_equations())
    return sp.Matrix([sp.expand(res[i] / Ii) for i, Ii in enumerate((S.I_x, S.I_y, S.I_z))])


def beta_definition():
    """memo eq. (16): beta = (I_xy - I_z)/I_xy, i.e. I_z = (1 - beta) I_xy."""
    return (S.I_xy - S.I_z) / S.I_xy


SYMMETRIC = {S.I_x: S.I_xy, S.I_y: S.I_xy, S.I_z: (1 - S.beta) * S.I_xy}


@lru_cache(maxsize=None)
def symmetric_top_residuals():
    """memo eq. (17): eq. (15) with I_x = I_y = I_xy and I_z = (1 - beta) I_xy."""
    return general_body_residuals().subs(SYMMETRIC).applyfunc(lambda e: sp.expand(sp.simplify(e)))


def _solve_accels(res):
    sol = sp.solve(list(res), list(S.ACCELS), dict=True)
    assert len(sol) == 1
    return sp.Matrix([sp.simplify(sol[0][q]) for q in S.ACCELS])


@lru_cache(maxsize=None)
def symmetric_top_accelerations():
    """memo eq. (18): (phi'', theta'', psi'') of the symmetric top, torque in body components."""
    return _solve_accels(symmetric_top_residuals())


@lru_cache(maxsize=None)
def general_body_accelerations():
    """memo eq. (15) solved for (phi'', theta'', psi''): any rigid body, principal axes."""
    res = _in_euler_angles(euler_equations())
    return _solve_accels(res)


def axial_rate():
    """memo eqs. (19)-(20): Omega_z = psi' + phi' cos(theta) (eq. 14, third row)."""
    return omega_body()[2]


def axial_rate_derivative(accels=None):
    """d/dt (psi' + phi' cos theta) along the symmetric-top equations (eq. 19's left side)."""
    acc = symmetric_top_accelerations() if accels is None else accels
    w = axial_rate()
    d = sum(sp.diff(w, q) * dq for q, dq in zip(S.ANGLES, S.RATES))
    d += sum(sp.diff(w, dq) * ddq for dq, ddq in zip(S.RATES, acc))
    return sp.simplify(d)


def axial_rate_variation():
    """memo eq. (22): first variation of psi' + phi' cos theta in (psi', phi', theta)."""
    d_psi, d_phi, d_theta = S.delta_Om_psi, S.delta_Om_phi, S.delta_theta
    w = axial_rate()
    var = (sp.diff(w, S.dpsi) * d_psi + sp.diff(w, S.dphi) * d_phi + sp.diff(w, S.theta) * d_theta)
    return sp.expand(var), (d_psi, d_phi, d_theta)
