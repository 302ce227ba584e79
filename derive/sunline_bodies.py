"""Any rigid body and the quaternion state in the Sun-line frame (beyond the memo).

derive/sunline_frame.py measures the symmetric top's Euler angles from the Sun-line frame, which
turns at lambda' about its +Y axis.  Here the same frame carries

* any rigid body in Euler angles: memo eq. (4) with the Sun-line body rate
  Omega = Omega_euler + R (0, lambda', 0) (``sunline_frame.omega_sunline``) and its exact time
  derivative, principal moments I_x, I_y, I_z, solved for (phi'', theta'', psi'')
  (``general_accelerations_sunline``).  The accelerations enter only through Omega_euler', so
  the matrix A of the linear system is the fixed-frame one (general_body.general_accelerations)
  and only the rest changes;
* the quaternion state (q, Omega): q is the attitude relative to the Sun-line frame
  (R(q): Sun-line -> body components) and Omega the body's inertial angular velocity in body
  components.  The body's rate relative to the frame is Omega - R(q) w_f, with w_f the frame's
  own angular velocity in its own components (``frame_rate``: the term sunline_frame adds to
  eq. 14), so the kinematics of quaternion.kinematics_solution hold with that relative rate:
  q' = (1/2) q (x) (0, Omega - R(q) w_f) (``kinematics_rotating``); Euler's equations for
  Omega are those of a fixed frame (quaternion.body_rate_derivatives).

The pressure direction p_hat is fixed in the Sun-line frame, the torque the fully lit fused
shield + top torque (general_body.fused_torque_body) scaled by (1 AU/r)^2 from the orbit
(earth_orbit.orbit_outputs), as in emit_sunline.

Checks (the tests and ``make check``): at I_x = I_y the general accelerations are the symmetric
top's of sunline_frame (numerically, on the generated functions, at random states); at
lambda' = 0 the quaternion kinematics are quaternion.kinematics_solution's; a run in quaternions
follows the Euler-angle run of the same body.
"""
from functools import lru_cache

import sympy as sp

from symtop_gen.derive import symbols as S


@lru_cache(maxsize=None)
def frame_rate():
    """w_f: the Sun-line frame's angular velocity in its own components, read off
    sunline_frame.omega_sunline = eq. 14 + R w_f (the difference, rotated back to the frame);
    it must not depend on the Euler angles or rates."""
    from symtop_gen.derive.kinematics import omega_body
    from symtop_gen.derive.rotations import R_body
    from symtop_gen.derive.sunline_frame import omega_sunline
    w = (R_body().T * (omega_sunline() - omega_body())).applyfunc(
        lambda e: sp.simplify(sp.expand(e)))
    assert not w.free_symbols & set(S.ANGLES + S.RATES), w
    return w


@lru_cache(maxsize=None)
def general_accelerations_sunline():
    """(phi'', theta'', psi'') of any rigid body (I_x, I_y, I_z), Euler angles from the
    Sun-line frame, body torque (K_x, K_y, K_z): memo eq. (4) with omega_sunline and its time
    derivative, A acc + b = 0 solved with the fixed frame's simplified A^-1."""
    from symtop_gen.derive.general_body import _no_tan
    from symtop_gen.derive.rigid_body import euler_equations
    from symtop_gen.derive.sunline_frame import omega_dot_sunline, omega_sunline
    w, dw = omega_sunline(), omega_dot_sunline()
    subs = {S.Om_x: w[0], S.Om_y: w[1], S.Om_z: w[2],
            S.dOm_x: dw[0], S.dOm_y: dw[1], S.dOm_z: dw[2]}
    res = euler_equations().subs(subs).applyfunc(sp.expand)
    res = sp.Matrix([sp.expand(res[i] / Ii) for i, Ii in enumerate((S.I_x, S.I_y, S.I_z))])
    A = res.jacobian(list(S.ACCELS))
    b = res.subs({a: 0 for a in S.ACCELS})
    assert not A.free_symbols - {S.theta, S.psi}
    Ainv = A.inv(method="LU").applyfunc(lambda e: _no_tan(sp.trigsimp(sp.simplify(e))))
    return (Ainv * (-b)).applyfunc(sp.expand)


def omega_sunline_body():
    """The body's inertial angular velocity (body components) from the Euler state in the
    Sun-line frame: sunline_frame.omega_sunline (eq. 14 + R w_f)."""
    from symtop_gen.derive.sunline_frame import omega_sunline
    return omega_sunline()


def relative_rate():
    """Omega - R(q) w_f: the body's angular velocity relative to the Sun-line frame (body
    components), for the quaternion state (q, Omega)."""
    from symtop_gen.derive.quaternion import OMEGA, R_quat
    return sp.Matrix(OMEGA) - R_quat() * frame_rate()


@lru_cache(maxsize=None)
def kinematics_rotating():
    """q' of the attitude relative to the Sun-line frame: quaternion.kinematics_solution (the
    kinematics of R(q(t)) for a body rate omega relative to the frame whose components R maps
    from) with omega = relative_rate()."""
    from symtop_gen.derive.quaternion import OMEGA, kinematics_solution
    rel = relative_rate()
    return kinematics_solution().subs({o: r for o, r in zip(OMEGA, rel)}, simultaneous=True)


def rhs_quaternion_sunline():
    """d/dt (q, Omega) in the Sun-line frame: kinematics_rotating with lambda' from the orbit,
    Euler's equations (quaternion.body_rate_derivatives) with the fused fully lit torque of
    p_body = R(q) p_ref scaled by (1 AU/r)^2."""
    from symtop_gen.derive.earth_orbit import orbit_outputs
    from symtop_gen.derive.general_body import fused_torque_body
    from symtop_gen.derive.quaternion import body_direction_quat, body_rate_derivatives
    _, _, dlam, _, scale = orbit_outputs()
    K = fused_torque_body(body_direction_quat()) * scale
    dw = body_rate_derivatives().subs({S.K_x: K[0], S.K_y: K[1], S.K_z: K[2]})
    dq = kinematics_rotating().subs(S.dlam, dlam)
    return sp.Matrix(list(dq) + list(dw))


def rhs_general_sunline_accelerations():
    """general_accelerations_sunline with the fused fully lit torque of p_body =
    R(phi, theta, psi) p_ref scaled by (1 AU/r)^2 and lambda', lambda'' from the orbit."""
    from symtop_gen.derive.cone_torque import to_ref
    from symtop_gen.derive.earth_orbit import orbit_outputs
    from symtop_gen.derive.general_body import fused_torque_body
    _, _, dlam, ddlam, scale = orbit_outputs()
    K = to_ref(fused_torque_body() * scale)
    acc = general_accelerations_sunline()
    return acc.subs({S.K_x: K[0], S.K_y: K[1], S.K_z: K[2]}).subs(
        {S.dlam: dlam, S.ddlam: ddlam})


def check_rows():
    """Symbolic checks (derive/registry.py CHECK_ROWS)."""
    from symtop_gen.derive.quaternion import kinematics_solution
    from symtop_gen.derive.verify import statement
    w = frame_rate()
    at_rest = (kinematics_rotating().subs(S.dlam, 0) - kinematics_solution()).applyfunc(
        sp.simplify)
    return [
        statement("Sun-line bodies", "frame rate w_f = (0, lambda', 0) (from omega_sunline)",
                  w - sp.Matrix([0, S.dlam, 0]), "identical: the frame turns about its +Y"),
        statement("Sun-line bodies", "quaternion kinematics at lambda' = 0: q' = q (x) "
                  "(0, Omega) / 2", at_rest, "identical"),
    ]
