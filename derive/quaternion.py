"""Quaternion + body-rate equations of motion, free of the Euler-angle singularity at theta = 0, pi
(beyond the memo).

The attitude is a quaternion q = (q0, q1, q2, q3), scalar first, with the quaternion product

    (a0, a) (x) (b0, b) = (a0 b0 - a . b,  a0 b + b0 a + a x b).

Every step is computed, nothing is typed in element by element:

* ref -> body matrix: the body components of a vector v are those of q* (x) (0, v) (x) q,
  divided by |q|^2 (so R(q) is a rotation for any q != 0 and equals the unit-quaternion matrix
  when |q| = 1).  ``R_quat`` is that map's Jacobian in v.
* axis-angle: q = (cos(k/2), sin(k/2) n) gives R(q) = rotations.frame_rotation(n, k) (memo
  eqs. 8, 9, 12), checked;  R(a (x) b) = R(b) R(a), so the memo's R(phi, theta, psi) =
  R_z(psi) R_x(theta) R_z(phi) (eq. 6/10) is R(q_E) with
  q_E = q_z(phi) (x) q_x(theta) (x) q_z(psi), checked identically.
* kinematics: the body angular velocity is read off R(q(t)) exactly as kinematics.py does for
  the Euler angles ([omega]x = -R' R^T), together with d|q|^2/dt = 0; solving those four linear
  equations for q' gives q' = (1/2) q (x) (0, omega_body), checked.
* dynamics: Euler's equations (rigid_body.euler_equations, memo eq. 4) solved for the body
  rates' derivatives, any principal moments;
* torque: the fully lit shield + top torque of general_body.fused_torque_body (memo eqs. 47,
  49, i.e. cone_torque.cone_torque_full + flattop_torque.top_torque, checked there) as a
  function of p_body = R(q) p_ref (memo eq. 37).
* conversions: q_E (Euler -> quaternion), omega_body (eq. 14; rates -> omega), its inverse
  (omega -> rates, solved, singular at sin(theta) = 0), and quaternion -> Euler angles read off
  the entries R[2, 0] = sin(theta) sin(phi), -R[2, 1] = sin(theta) cos(phi),
  R[0, 2] = sin(theta) sin(psi), R[1, 2] = sin(theta) cos(psi), R[2, 2] = cos(theta) of
  eq. (10) (checked: with q = q_E each pair is sin(theta) times (sin, cos) of the angle).
"""
from functools import lru_cache

import sympy as sp

from symtop_gen.derive import symbols as S
from symtop_gen.derive.rotations import R_body, frame_rotation

# quaternion (scalar first), its time derivative, and a generic vector
q0, q1, q2, q3 = sp.symbols("q_0 q_1 q_2 q_3", real=True)
dq0, dq1, dq2, dq3 = sp.symbols("dq_0 dq_1 dq_2 dq_3", real=True)
Q = (q0, q1, q2, q3)
DQ = (dq0, dq1, dq2, dq3)
OMEGA = (S.Om_x, S.Om_y, S.Om_z)
DOMEGA = (S.dOm_x, S.dOm_y, S.dOm_z)
STATE = Q + OMEGA
_v = sp.symbols("v_1 v_2 v_3", real=True)
_k = sp.Symbol("kappa_q", real=True)


def qmul(a, b):
    """Quaternion product a (x) b, scalar first (Hamilton)."""
    a0, av = a[0], sp.Matrix(a[1:])
    b0, bv = b[0], sp.Matrix(b[1:])
    vec = a0 * bv + b0 * av + av.cross(bv)
    return sp.Matrix([a0 * b0 - av.dot(bv)] + list(vec))


def qconj(a):
    return sp.Matrix([a[0], -a[1], -a[2], -a[3]])


def R_quat(q=Q):
    """ref -> body components: v_body = vec(q* (x) (0, v) (x) q) / |q|^2, as a matrix."""
    q = sp.Matrix(q)
    n2 = q.dot(q)
    img = qmul(qmul(qconj(q), [0, *_v]), q)
    M = sp.Matrix(img[1:]).jacobian(sp.Matrix(_v))
    assert sp.expand(img[0]) == 0
    return M.applyfunc(lambda e: sp.expand(e) / n2)


def axis_quaternion(axis, angle):
    """q = (cos(angle/2), sin(angle/2) axis)."""
    return sp.Matrix([sp.cos(angle / 2)] + [sp.sin(angle / 2) * c for c in axis])


@lru_cache(maxsize=None)
def euler_quaternion():
    """q_E(phi, theta, psi) = q_z(phi) (x) q_x(theta) (x) q_z(psi): R(q_E) = memo eq. (10)."""
    z, x = (0, 0, 1), (1, 0, 0)
    q = qmul(qmul(axis_quaternion(z, S.phi), axis_quaternion(x, S.theta)), axis_quaternion(z, S.psi))
    return q.applyfunc(lambda e: sp.simplify(sp.expand_trig(e)))


def _half(expr):
    """Rewrite phi, theta, psi as twice half angles and expand: polynomials in half-angle
    sines and cosines (for identical comparison)."""
    h = sp.symbols("hphi htheta hpsi", real=True)
    e = sp.expand(sp.expand_trig(expr.subs({S.phi: 2 * h[0], S.theta: 2 * h[1], S.psi: 2 * h[2]})))
    subs = {sp.cos(hi) ** 2: 1 - sp.sin(hi) ** 2 for hi in h}
    for _ in range(3):
        e = sp.expand(e.subs(subs))
    return e


def axis_angle_residual():
    """R(axis_quaternion(n, k)) - frame_rotation(n, k) for the three coordinate axes."""
    out = []
    for n in ((1, 0, 0), (0, 1, 0), (0, 0, 1)):
        d = R_quat(axis_quaternion(n, _k)) - frame_rotation(n, _k)
        out.extend(sp.simplify(sp.expand_trig(sp.simplify(e))) for e in d)
    return sp.Matrix(out)


def euler_match_residual():
    """R(q_E(phi, theta, psi)) - R(phi, theta, psi) (memo eq. 10), entry by entry."""
    qe = euler_quaternion()
    Rq = R_quat(qe)
    n2 = sp.simplify(qe.dot(qe))
    assert n2 == 1
    Rq = Rq.applyfunc(lambda e: sp.expand(e * sp.expand(qe.dot(qe))))   # |q_E| = 1
    return (Rq - R_body()).applyfunc(_half)


@lru_cache(maxsize=None)
def kinematics_solution():
    """Solve [omega]x = -R(q)' R(q)^T together with q . q' = 0 for q' (memo eq. 14's method)."""
    from symtop_gen.derive.kinematics import omega_from_rotation
    qt = [sp.Function(f"q{i}", real=True)(S.t) for i in range(4)]
    Rt = R_quat(qt)
    w = omega_from_rotation(Rt)
    back = {qt[i].diff(S.t): DQ[i] for i in range(4)}
    back2 = {qt[i]: Q[i] for i in range(4)}
    w = w.subs(back).subs(back2)
    eqs = [sp.together(w[i] - OMEGA[i]) for i in range(3)]
    eqs = [sp.numer(e) for e in eqs] + [sum(qi * dqi for qi, dqi in zip(Q, DQ))]
    sol = sp.solve(eqs, DQ, dict=True)
    assert len(sol) == 1
    return sp.Matrix([sp.factor(sol[0][d]) for d in DQ])


def kinematics_residual():
    """kinematics_solution() - (1/2) q (x) (0, omega): vanishes for any q (not only |q| = 1)."""
    target = qmul(Q, [0, *OMEGA]) / 2
    return (kinematics_solution() - target).applyfunc(sp.simplify)


@lru_cache(maxsize=None)
def body_rate_derivatives():
    """memo eq. (4) solved for Omega': any principal moments, body torque (K_x, K_y, K_z)."""
    from symtop_gen.derive.rigid_body import euler_equations
    res = euler_equations()
    sol = sp.solve(list(res), list(DOMEGA), dict=True)
    assert len(sol) == 1
    return sp.Matrix([sp.expand(sol[0][d]) for d in DOMEGA])


def body_direction_quat():
    """memo eq. (37) with R(q): p_body = R(q) p_ref."""
    return R_quat() * sp.Matrix([S.p_X, S.p_Y, S.p_Z])


@lru_cache(maxsize=None)
def rhs_quaternion():
    """dy/dt for y = (q0, q1, q2, q3, Omega_x, Omega_y, Omega_z) with the fused shield torque."""
    from symtop_gen.derive.general_body import fused_torque_body
    K = fused_torque_body(body_direction_quat())
    dw = body_rate_derivatives().subs({S.K_x: K[0], S.K_y: K[1], S.K_z: K[2]})
    return sp.Matrix(list(kinematics_solution()) + list(dw))


def rhs_torque():
    """dy/dt for y = (q, Omega) with a symbolic body torque (K_x, K_y, K_z): the kinematics and
    Euler's equations of rhs_quaternion before the shield torque is put in."""
    return sp.Matrix(list(kinematics_solution()) + list(body_rate_derivatives()))


# --- conversions ------------------------------------------------------------------------------
EULER_PICKS = {"sin_theta_sin_phi": (2, 0, 1), "sin_theta_cos_phi": (2, 1, -1),
               "sin_theta_sin_psi": (0, 2, 1), "sin_theta_cos_psi": (1, 2, 1),
               "cos_theta": (2, 2, 1)}


def _pick(R, name):
    i, j, s = EULER_PICKS[name]
    return s * R[i, j]


def euler_from_quaternion():
    """(phi, theta, psi) of R(q): phi, psi by atan2 of the picked entries, theta in [0, pi]."""
    R = R_quat()
    st = sp.sqrt(_pick(R, "sin_theta_sin_phi") ** 2 + _pick(R, "sin_theta_cos_phi") ** 2)
    return [sp.atan2(_pick(R, "sin_theta_sin_phi"), _pick(R, "sin_theta_cos_phi")),
            sp.atan2(st, _pick(R, "cos_theta")),
            sp.atan2(_pick(R, "sin_theta_sin_psi"), _pick(R, "sin_theta_cos_psi"))]


def sin_theta_quat():
    """|sin(theta)| of R(q) (>= 0): the distance of the body z axis from the ref pole."""
    R = R_quat()
    return sp.sqrt(_pick(R, "sin_theta_sin_phi") ** 2 + _pick(R, "sin_theta_cos_phi") ** 2)


def euler_picks_residual():
    """Each picked entry of R(q_E) minus what its name says (memo eq. 10)."""
    expect = {"sin_theta_sin_phi": sp.sin(S.theta) * sp.sin(S.phi),
              "sin_theta_cos_phi": sp.sin(S.theta) * sp.cos(S.phi),
              "sin_theta_sin_psi": sp.sin(S.theta) * sp.sin(S.psi),
              "sin_theta_cos_psi": sp.sin(S.theta) * sp.cos(S.psi),
              "cos_theta": sp.cos(S.theta)}
    R = R_body()
    return sp.Matrix([sp.simplify(_pick(R, k) - v) for k, v in expect.items()])


@lru_cache(maxsize=None)
def rates_from_omega():
    """memo eq. (14) inverted: (phi', theta', psi') from Omega_body (singular at sin theta = 0)."""
    from symtop_gen.derive.kinematics import omega_body
    w = omega_body()
    sol = sp.solve([w[i] - OMEGA[i] for i in range(3)], list(S.RATES), dict=True)
    assert len(sol) == 1
    return sp.Matrix([sp.simplify(sol[0][r]) for r in S.RATES])


def rates_roundtrip_residual():
    from symtop_gen.derive.kinematics import omega_body
    w = omega_body()
    r = rates_from_omega().subs({OMEGA[i]: w[i] for i in range(3)})
    return (r - sp.Matrix(S.RATES)).applyfunc(sp.simplify)


def invariants_quaternion():
    """(kinetic energy, |L|, L_ref x, y, z, |q|) at y = (q, Omega), principal moments."""
    w = sp.Matrix(OMEGA)
    I = sp.diag(S.I_x, S.I_y, S.I_z)
    Lb = I * w
    Lr = R_quat().T * Lb
    return [(w.T * I * w)[0] / 2, sp.sqrt(Lb.dot(Lb)), Lr[0], Lr[1], Lr[2],
            sp.sqrt(sum(qi ** 2 for qi in Q))]


def check_rows():
    """Rows for `make check` (derive/registry.py CHECK_ROWS)."""
    from symtop_gen.derive.verify import statement
    return [
        statement("quaternion", "R(q) of (cos k/2, sin k/2 n) = memo eqs. 8, 9, 12",
                  axis_angle_residual(), "identical for n = x, y, z"),
        statement("quaternion", "R(q_z(phi) q_x(theta) q_z(psi)) = R(phi, theta, psi), eq. 10",
                  euler_match_residual(), "identical, all 9 entries"),
        statement("quaternion", "q' from [omega]x = -R' R^T, q.q' = 0: = (1/2) q (x) (0, omega)",
                  kinematics_residual(), "identical for any q != 0"),
        statement("quaternion", "quaternion -> Euler: picked entries of eq. 10",
                  euler_picks_residual(), "R[2,0], -R[2,1], R[0,2], R[1,2], R[2,2]"),
        statement("quaternion", "omega -> Euler rates inverts eq. 14",
                  rates_roundtrip_residual(), "identical (sin(theta) != 0)"),
    ]
