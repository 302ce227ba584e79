# GENERATED FILE -- DO NOT EDIT.
# Produced by `make derive` (python -m symtop_gen.derive) from: derive/codegen.py, derive/cone_geometry.py, derive/cone_torque.py, derive/emit_general_body.py, derive/emit_quaternion.py, derive/flattop_torque.py, derive/general_body.py, derive/kinematics.py, derive/quaternion.py, derive/rigid_body.py, derive/rotations.py, derive/surface_force.py, symtop_gen/codegen/emitter.py
# SymPy 1.14.0; total operation count after CSE: 410
# Derivation source hash: eab797c86906aecc
"""Quaternion + body-rate equations of motion, no Euler-angle singularity (beyond the memo)."""
import math

import numba

PARAMS_GENERAL = ('I_x', 'I_y', 'I_z', 'p_X', 'p_Y', 'p_Z', 'P', 'k1', 'k0')
STATE_QUAT = ('q0', 'q1', 'q2', 'q3', 'Omega_x', 'Omega_y', 'Omega_z')


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def rhs_quat(t, y, p, out):
    """dy/dt, y = (q0..q3, Omega_x, Omega_y, Omega_z): q' = (1/2) q (x) (0, Omega) and Euler's equations (memo eq. 4), any principal moments, fully lit shield + top torque of p_body = R(q) p_ref (eqs. 37, 47, 49); p = PARAMS_GENERAL.  R(q) is divided by |q|^2 (exact for any q != 0).

    Operation count after CSE: 110.
    """
    _x0 = p[1]*y[5]
    _x1 = 1.0/p[0]
    _x2 = y[6]*_x1
    _x3 = 2.0*y[0]
    _x4 = _x3*y[3]
    _x5 = y[1]*y[1]
    _x6 = y[2]*y[2]
    _x7 = y[0]*y[0]
    _x8 = y[3]*y[3]
    _x9 = _x7 + _x8
    _x10 = 1.0/(_x5 + _x6 + _x9)
    _x11 = _x10*p[3]
    _x12 = _x3*y[1]
    _x13 = 2.0*y[3]
    _x14 = _x10*p[5]
    _x15 = -_x5
    _x16 = _x7 - _x8
    _x17 = _x10*p[4]
    _x18 = _x3*y[2]
    _x19 = -_x6
    _x20 = p[6]*(p[8] + p[7]*(_x11*(_x13*y[1] + _x18) + _x14*(_x15 + _x19 + _x9) + _x17*(-_x12 + 2.0*y[2]*y[3])))
    _x21 = 1.0/p[1]
    _x22 = y[4]*y[6]*_x21
    _x23 = y[4]/p[2]
    out[0] = -(1.0/2.0)*(y[4]*y[1] + y[5]*y[2] + y[6]*y[3])
    out[1] = ((1.0/2.0))*(y[4]*y[0] - y[5]*y[3] + y[6]*y[2])
    out[2] = ((1.0/2.0))*(y[4]*y[3] + y[5]*y[0] - y[6]*y[1])
    out[3] = -(1.0/2.0)*(y[4]*y[2] - y[5]*y[1] - y[6]*y[0])
    out[4] = -p[2]*y[5]*_x2 + _x0*_x2 + _x1*_x20*(-_x11*(-_x4 + 2.0*y[1]*y[2]) - _x14*(_x12 + _x13*y[2]) - _x17*(_x15 + _x16 + _x6))
    out[5] = -p[0]*_x22 + p[2]*_x22 + _x20*_x21*(_x11*(_x16 + _x19 + _x5) + _x14*(-_x18 + 2.0*y[1]*y[3]) + _x17*(_x4 + 2.0*y[1]*y[2]))
    out[6] = p[0]*y[5]*_x23 - _x0*_x23


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def body_direction_quat(q, p_ref, out):
    """memo eq. (37) with R(q): p_body = R(q) p_ref / |q|^2.

    Operation count after CSE: 56.
    """
    _x0 = 2.0*q[0]
    _x1 = _x0*q[3]
    _x2 = 2.0*q[1]
    _x3 = q[2]*q[2]
    _x4 = q[3]*q[3]
    _x5 = q[0]*q[0]
    _x6 = q[1]*q[1]
    _x7 = _x5 + _x6
    _x8 = 1.0/(_x3 + _x4 + _x7)
    _x9 = _x8*p_ref[1]
    _x10 = _x0*q[2]
    _x11 = _x8*p_ref[2]
    _x12 = -_x3
    _x13 = -_x4
    _x14 = _x8*p_ref[0]
    _x15 = _x0*q[1]
    _x16 = _x5 - _x6
    out[0] = _x11*(-_x10 + 2.0*q[1]*q[3]) + _x14*(_x12 + _x13 + _x7) + _x9*(_x1 + _x2*q[2])
    out[1] = _x11*(_x15 + 2.0*q[2]*q[3]) + _x14*(-_x1 + 2.0*q[1]*q[2]) + _x9*(_x13 + _x16 + _x3)
    out[2] = _x11*(_x12 + _x16 + _x4) + _x14*(_x10 + _x2*q[3]) + _x9*(-_x15 + 2.0*q[2]*q[3])


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def sin_theta_quat(q):
    """|sin(theta)| of R(q) (distance of body z from the ref pole).

    Operation count after CSE: 25.
    """
    _x0 = 2.0*q[0]
    _x1 = 1.0/((q[0]*q[0] + q[1]*q[1] + q[2]*q[2] + q[3]*q[3])*(q[0]*q[0] + q[1]*q[1] + q[2]*q[2] + q[3]*q[3]))
    return math.sqrt(_x1*(-_x0*q[1] + 2.0*q[2]*q[3])*(-_x0*q[1] + 2.0*q[2]*q[3]) + _x1*(_x0*q[2] + 2.0*q[1]*q[3])*(_x0*q[2] + 2.0*q[1]*q[3]))


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def euler_to_quat(angles, out):
    """q_E = q_z(phi) (x) q_x(theta) (x) q_z(psi): R(q_E) = memo eq. (10); angles = (phi, theta, psi).

    Operation count after CSE: 15.
    """
    _x0 = ((1.0/2.0))*angles[1]
    _x1 = math.cos(_x0)
    _x2 = ((1.0/2.0))*angles[0]
    _x3 = ((1.0/2.0))*angles[2]
    _x4 = _x2 + _x3
    _x5 = math.sin(_x0)
    _x6 = _x2 - _x3
    out[0] = _x1*math.cos(_x4)
    out[1] = _x5*math.cos(_x6)
    out[2] = _x5*math.sin(_x6)
    out[3] = _x1*math.sin(_x4)


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def rates_to_omega(y, out):
    """memo eq. (14): body angular velocity from y = (phi, theta, psi, phi', theta', psi').

    Operation count after CSE: 13.
    """
    _x0 = math.cos(y[2])
    _x1 = math.sin(y[2])
    _x2 = y[3]*math.sin(y[1])
    out[0] = y[4]*_x0 + _x1*_x2
    out[1] = -y[4]*_x1 + _x0*_x2
    out[2] = y[3]*math.cos(y[1]) + y[5]


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def quat_to_euler(q, out):
    """(phi, theta, psi) of R(q): phi, psi in (-pi, pi] (atan2), theta in [0, pi]; phi and psi are undefined where sin(theta) = 0.

    Operation count after CSE: 42.
    """
    _x0 = 2.0*q[0]
    _x1 = _x0*q[2]
    _x2 = 2.0*q[3]
    _x3 = _x1 + _x2*q[1]
    _x4 = q[1]*q[1]
    _x5 = q[2]*q[2]
    _x6 = q[0]*q[0] + q[3]*q[3]
    _x7 = _x4 + _x5 + _x6
    _x8 = 1.0/_x7
    _x9 = _x0*q[1]
    _x10 = -_x9 + 2.0*q[2]*q[3]
    _x11 = 1.0/(_x7*_x7)
    out[0] = math.atan2(_x3*_x8, -_x10*_x8)
    out[1] = math.atan2(math.sqrt(_x10*_x10*_x11 + _x11*_x3*_x3), _x8*(-_x4 - _x5 + _x6))
    out[2] = math.atan2(_x8*(-_x1 + 2.0*q[1]*q[3]), _x8*(_x2*q[2] + _x9))


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def omega_to_rates(angles, omega, out):
    """memo eq. (14) inverted: (phi', theta', psi') from Omega at angles (phi, theta, psi); singular at sin(theta) = 0.

    Operation count after CSE: 16.
    """
    _x0 = math.sin(angles[2])
    _x1 = omega[0]*_x0
    _x2 = math.cos(angles[2])
    _x3 = omega[1]*_x2
    _x4 = 1.0/math.tan(angles[1])
    out[0] = (_x1 + _x3)/math.sin(angles[1])
    out[1] = omega[0]*_x2 - omega[1]*_x0
    out[2] = omega[2] - _x1*_x4 - _x3*_x4


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def quat_accel(y, K, inertia3, out):
    """d/dt (q, Omega) for a given body-frame torque K (N m): q' = (1/2) q (x) (0, Omega) and Euler's equations (memo eq. 4), inertia3 = (I_x, I_y, I_z); for models that compose their own torque.

    Operation count after CSE: 51.
    """
    _x0 = 1.0/inertia3[0]
    _x1 = inertia3[1]*y[5]
    _x2 = y[6]*_x0
    _x3 = 1.0/inertia3[1]
    _x4 = y[4]*y[6]*_x3
    _x5 = 1.0/inertia3[2]
    _x6 = y[4]*_x5
    out[0] = -(1.0/2.0)*(y[4]*y[1] + y[5]*y[2] + y[6]*y[3])
    out[1] = ((1.0/2.0))*(y[4]*y[0] - y[5]*y[3] + y[6]*y[2])
    out[2] = ((1.0/2.0))*(y[4]*y[3] + y[5]*y[0] - y[6]*y[1])
    out[3] = -(1.0/2.0)*(y[4]*y[2] - y[5]*y[1] - y[6]*y[0])
    out[4] = -inertia3[2]*y[5]*_x2 + K[0]*_x0 + _x1*_x2
    out[5] = -inertia3[0]*_x4 + inertia3[2]*_x4 + K[1]*_x3
    out[6] = inertia3[0]*y[5]*_x6 + K[2]*_x5 - _x1*_x6


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def invariants_quat(y, inertia3, out):
    """out = (kinetic energy (J), |L| (kg m^2/s), L_ref x, y, z, |q|) at y = (q, Omega), inertia3 = (I_x, I_y, I_z).

    Operation count after CSE: 82.
    """
    _x0 = y[4]*y[4]
    _x1 = y[5]*y[5]
    _x2 = y[6]*y[6]
    _x3 = 2.0*y[0]
    _x4 = _x3*y[3]
    _x5 = y[2]*y[2]
    _x6 = y[3]*y[3]
    _x7 = y[0]*y[0]
    _x8 = y[1]*y[1]
    _x9 = _x7 + _x8
    _x10 = _x5 + _x6 + _x9
    _x11 = 1.0/_x10
    _x12 = inertia3[1]*y[5]*_x11
    _x13 = _x3*y[2]
    _x14 = 2.0*y[1]
    _x15 = inertia3[2]*y[6]*_x11
    _x16 = -_x5
    _x17 = -_x6
    _x18 = inertia3[0]*y[4]*_x11
    _x19 = _x3*y[1]
    _x20 = _x7 - _x8
    out[0] = ((1.0/2.0))*inertia3[0]*_x0 + ((1.0/2.0))*inertia3[1]*_x1 + ((1.0/2.0))*inertia3[2]*_x2
    out[1] = math.sqrt(inertia3[0]*inertia3[0]*_x0 + inertia3[1]*inertia3[1]*_x1 + inertia3[2]*inertia3[2]*_x2)
    out[2] = _x12*(-_x4 + 2.0*y[1]*y[2]) + _x15*(_x13 + _x14*y[3]) + _x18*(_x16 + _x17 + _x9)
    out[3] = _x12*(_x17 + _x20 + _x5) + _x15*(-_x19 + 2.0*y[2]*y[3]) + _x18*(_x14*y[2] + _x4)
    out[4] = _x12*(_x19 + 2.0*y[2]*y[3]) + _x15*(_x16 + _x20 + _x6) + _x18*(-_x13 + 2.0*y[1]*y[3])
    out[5] = math.sqrt(_x10)
