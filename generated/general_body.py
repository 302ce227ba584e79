# GENERATED FILE -- DO NOT EDIT.
# Produced by `make derive` (python -m symtop_gen.derive) from: derive/codegen.py, derive/cone_geometry.py, derive/cone_torque.py, derive/emit_general_body.py, derive/flattop_torque.py, derive/general_body.py, derive/kinematics.py, derive/rigid_body.py, derive/rotations.py, derive/surface_force.py, symtop_gen/codegen/emitter.py
# SymPy 1.14.0; total operation count after CSE: 628
# Derivation source hash: bf139b841781903e
"""Any rigid body with the shield torques, memo eq. (15) (beyond the memo)."""
import math

import numba

PARAMS_GENERAL = ('I_x', 'I_y', 'I_z', 'p_X', 'p_Y', 'p_Z', 'P', 'k1', 'k0')
STATE = ('phi', 'theta', 'psi', 'dphi', 'dtheta', 'dpsi')


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def rhs_general(t, y, p, out):
    """memo eq. (15) solved, with the fully lit shield and top (eqs. 47, 49): dy/dt of any rigid body (principal moments I_x, I_y, I_z), y = (phi, theta, psi, phi', theta', psi'), p = PARAMS_GENERAL.

    Operation count after CSE: 324.
    """
    _x0 = y[3]*y[5]
    _x1 = p[2]*_x0
    _x2 = math.sin(y[2])
    _x3 = math.cos(y[2])
    _x4 = 1.0/p[0]
    _x5 = _x3*_x4
    _x6 = _x2*_x5
    _x7 = _x1*_x6
    _x8 = 1.0/p[1]
    _x9 = _x2*_x8
    _x10 = _x3*_x9
    _x11 = p[0]*_x10
    _x12 = _x0*_x11
    _x13 = _x2*_x2
    _x14 = math.sin(y[1])
    _x15 = 1.0/_x14
    _x16 = _x3*_x3
    _x17 = math.cos(y[1])
    _x18 = y[4]*_x15
    _x19 = y[3]*_x18
    _x20 = _x13*_x19
    _x21 = _x17*_x20
    _x22 = _x16*_x17
    _x23 = _x19*_x22
    _x24 = y[3]*y[3]
    _x25 = _x17*_x24
    _x26 = p[2]*_x6
    _x27 = y[5]*_x13
    _x28 = _x18*_x27
    _x29 = y[5]*_x16
    _x30 = _x18*_x29
    _x31 = p[1]*_x4
    _x32 = p[0]*_x8
    _x33 = math.sin(y[0])
    _x34 = math.cos(y[0])
    _x35 = p[8] + p[7]*(_x14*_x33*p[3] - _x14*_x34*p[4] + _x17*p[5])
    _x36 = _x14*p[5]
    _x37 = _x3*_x33
    _x38 = _x2*_x34
    _x39 = _x2*_x33
    _x40 = _x2*_x36 + p[3]*(-_x17*_x39 + _x3*_x34) + p[4]*(_x17*_x38 + _x37)
    _x41 = p[6]*_x35
    _x42 = _x41*(_x3*_x36 + p[3]*(-_x17*_x37 - _x38) + p[4]*(_x17*_x3*_x34 - _x39))
    _x43 = _x15*_x2*_x4*_x42
    _x44 = y[3]*_x14
    _x45 = _x27*_x44
    _x46 = _x29*_x44
    _x47 = p[1]*_x2
    _x48 = _x47*_x5
    _x49 = y[5]*y[4]
    _x50 = p[2]*_x10
    _x51 = p[2]*_x4
    _x52 = p[2]*_x8
    _x53 = y[3]*y[4]*_x17
    _x54 = _x40*_x41
    _x55 = y[4]*_x44
    _x56 = 1.0/p[2]
    _x57 = _x3*_x56
    _x58 = y[4]*y[4]*_x57
    _x59 = p[0]*_x2
    _x60 = _x55*_x56
    _x61 = p[0]*_x60
    _x62 = p[1]*_x60
    _x63 = _x17*_x28
    _x64 = _x17*_x30
    _x65 = _x17*_x17
    _x66 = _x20*_x65
    _x67 = _x16*_x19*_x65
    _x68 = _x24*_x65
    _x69 = _x14*_x14*_x24*_x57
    out[0] = y[3]
    out[1] = y[4]
    out[2] = y[5]
    out[3] = -p[0]*_x10*_x25 - p[0]*_x30*_x8 + p[1]*y[3]*y[5]*_x2*_x3*_x4 + p[1]*_x17*_x2*_x24*_x3*_x4 - p[1]*_x28*_x4 + p[2]*y[3]*y[5]*_x2*_x3*_x8 + p[2]*y[3]*y[4]*_x13*_x15*_x17*_x4 + p[2]*y[3]*y[4]*_x15*_x16*_x17*_x8 + p[2]*y[5]*y[4]*_x13*_x15*_x4 + p[2]*y[5]*y[4]*_x15*_x16*_x8 + p[2]*_x17*_x2*_x24*_x3*_x8 + y[5]*y[4]*_x13*_x15 + y[5]*y[4]*_x15*_x16 + p[6]*_x15*_x3*_x35*_x40*_x8 - _x12 - _x21*_x31 - _x21 - _x23*_x32 - _x23 - _x25*_x26 - _x43 - _x7
    out[4] = p[0]*y[3]*y[5]*_x13*_x14*_x8 + p[0]*y[3]*y[4]*_x17*_x2*_x3*_x8 + p[0]*y[5]*y[4]*_x2*_x3*_x8 + p[0]*_x13*_x14*_x17*_x24*_x8 + p[1]*y[3]*y[5]*_x14*_x16*_x4 + p[1]*_x14*_x16*_x17*_x24*_x4 + p[2]*y[3]*y[4]*_x17*_x2*_x3*_x4 + p[2]*y[5]*y[4]*_x2*_x3*_x4 - _x13*_x14*_x25*_x52 - _x14*_x22*_x24*_x51 - _x42*_x5 - _x45*_x52 - _x45 - _x46*_x51 - _x46 - _x48*_x49 - _x48*_x53 - _x49*_x50 - _x50*_x53 - _x54*_x9
    out[5] = -_x0*_x17*_x48 - _x1*_x10*_x17 + _x11*_x68 + _x12*_x17 - _x13*_x61 + _x13*_x62 - _x15*_x17*_x3*_x54*_x8 + _x16*_x61 - _x16*_x62 + _x17*_x43 + _x17*_x7 + _x26*_x68 + _x31*_x63 + _x31*_x66 + _x32*_x64 + _x32*_x67 + _x47*_x58 - _x47*_x69 - _x48*_x68 - _x50*_x68 - _x51*_x63 - _x51*_x66 - _x52*_x64 - _x52*_x67 + _x55 - _x58*_x59 + _x59*_x69 - _x63 - _x64 + _x66 + _x67


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def accel_general(y, K, inertia3, out):
    """memo eq. (15) solved: (phi'', theta'', psi'') of any rigid body for a given body-frame torque K (N m), inertia3 = (I_x, I_y, I_z).

    Operation count after CSE: 233.
    """
    _x0 = math.sin(y[2])
    _x1 = math.sin(y[1])
    _x2 = 1.0/_x1
    _x3 = 1.0/inertia3[0]
    _x4 = K[0]*_x0*_x2*_x3
    _x5 = math.cos(y[2])
    _x6 = 1.0/inertia3[1]
    _x7 = K[1]*_x6
    _x8 = _x2*_x5*_x7
    _x9 = y[4]*_x2
    _x10 = _x0*_x0
    _x11 = y[5]*_x10
    _x12 = _x11*_x9
    _x13 = _x5*_x5
    _x14 = y[5]*_x13
    _x15 = _x14*_x9
    _x16 = inertia3[1]*_x3
    _x17 = _x0*_x5
    _x18 = y[5]*_x17
    _x19 = y[3]*_x18
    _x20 = _x16*_x19
    _x21 = inertia3[2]*_x6
    _x22 = _x19*_x21
    _x23 = inertia3[2]*_x3
    _x24 = _x19*_x23
    _x25 = inertia3[0]*_x6
    _x26 = _x19*_x25
    _x27 = math.cos(y[1])
    _x28 = y[3]*_x9
    _x29 = _x10*_x28
    _x30 = _x27*_x29
    _x31 = _x13*_x27
    _x32 = _x28*_x31
    _x33 = y[3]*y[3]
    _x34 = _x27*_x33
    _x35 = _x17*_x34
    _x36 = y[3]*_x1
    _x37 = _x11*_x36
    _x38 = _x14*_x36
    _x39 = y[4]*_x18
    _x40 = y[3]*y[4]*_x17*_x27
    _x41 = _x23*_x33
    _x42 = 1.0/inertia3[2]
    _x43 = y[4]*_x36
    _x44 = inertia3[1]*_x42
    _x45 = y[4]*y[4]*_x17
    _x46 = inertia3[0]*_x42
    _x47 = _x43*_x46
    _x48 = _x43*_x44
    _x49 = _x12*_x27
    _x50 = _x15*_x27
    _x51 = _x27*_x27
    _x52 = _x29*_x51
    _x53 = _x13*_x28*_x51
    _x54 = _x17*_x51
    _x55 = _x17*_x33
    _x56 = _x51*_x55
    _x57 = _x1*_x1*_x55
    out[0] = -_x12*_x16 + _x12*_x23 + _x12 + _x15*_x21 - _x15*_x25 + _x15 - _x16*_x30 + _x16*_x35 + _x20 + _x21*_x32 + _x21*_x35 + _x22 + _x23*_x30 - _x23*_x35 - _x24 - _x25*_x32 - _x25*_x35 - _x26 - _x30 - _x32 + _x4 + _x8
    out[1] = inertia3[0]*y[3]*y[5]*_x1*_x10*_x6 + inertia3[0]*y[3]*y[4]*_x0*_x27*_x5*_x6 + inertia3[0]*y[5]*y[4]*_x0*_x5*_x6 + inertia3[0]*_x1*_x10*_x27*_x33*_x6 + inertia3[1]*y[3]*y[5]*_x1*_x13*_x3 + inertia3[1]*_x1*_x13*_x27*_x3*_x33 + inertia3[2]*y[3]*y[4]*_x0*_x27*_x3*_x5 + inertia3[2]*y[5]*y[4]*_x0*_x3*_x5 + K[0]*_x3*_x5 - _x0*_x7 - _x1*_x10*_x21*_x34 - _x1*_x31*_x41 - _x16*_x39 - _x16*_x40 - _x21*_x37 - _x21*_x39 - _x21*_x40 - _x23*_x38 - _x37 - _x38
    out[2] = K[2]*_x42 - _x10*_x47 + _x10*_x48 + _x13*_x47 - _x13*_x48 - _x16*_x33*_x54 + _x16*_x49 + _x16*_x52 - _x20*_x27 - _x21*_x50 - _x21*_x53 - _x21*_x56 - _x22*_x27 - _x23*_x49 - _x23*_x52 + _x24*_x27 + _x25*_x50 + _x25*_x53 + _x25*_x56 + _x26*_x27 - _x27*_x4 - _x27*_x8 + _x41*_x54 + _x43 + _x44*_x45 - _x44*_x57 - _x45*_x46 + _x46*_x57 - _x49 - _x50 + _x52 + _x53


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def invariants_general(y, inertia3, out):
    """memo eqs. (1), (14): out = (Omega_x, Omega_y, Omega_z, kinetic energy (J), |L| (kg m^2/s), L_ref x, y, z) at y, any principal moments.

    Operation count after CSE: 71.
    """
    _x0 = math.cos(y[2])
    _x1 = math.sin(y[2])
    _x2 = math.sin(y[1])
    _x3 = y[3]*_x2
    _x4 = y[4]*_x0 + _x1*_x3
    _x5 = -y[4]*_x1 + _x0*_x3
    _x6 = math.cos(y[1])
    _x7 = y[3]*_x6 + y[5]
    _x8 = _x7*_x7
    _x9 = _x4*_x4
    _x10 = _x5*_x5
    _x11 = math.sin(y[0])
    _x12 = inertia3[2]*_x7
    _x13 = _x12*_x2
    _x14 = math.cos(y[0])
    _x15 = _x1*_x11
    _x16 = inertia3[0]*_x4
    _x17 = _x1*_x14
    _x18 = _x0*_x11
    _x19 = inertia3[1]*_x5
    out[0] = _x4
    out[1] = _x5
    out[2] = _x7
    out[3] = ((1.0/2.0))*inertia3[0]*_x9 + ((1.0/2.0))*inertia3[1]*_x10 + ((1.0/2.0))*inertia3[2]*_x8
    out[4] = math.sqrt(inertia3[0]*inertia3[0]*_x9 + inertia3[1]*inertia3[1]*_x10 + inertia3[2]*inertia3[2]*_x8)
    out[5] = _x11*_x13 + _x16*(_x0*_x14 - _x15*_x6) + _x19*(-_x17 - _x18*_x6)
    out[6] = -_x13*_x14 + _x16*(_x17*_x6 + _x18) + _x19*(_x0*_x14*_x6 - _x15)
    out[7] = _x0*_x19*_x2 + _x1*_x16*_x2 + _x12*_x6
