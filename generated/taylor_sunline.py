# GENERATED FILE -- DO NOT EDIT.
# Produced by `make derive` (python -m symtop_gen.derive) from: derive/codegen.py, derive/cone_geometry.py, derive/cone_torque.py, derive/earth_orbit.py, derive/emit_sunline.py, derive/equations_of_motion.py, derive/flattop_torque.py, derive/kinematics.py, derive/rigid_body.py, derive/rotations.py, derive/scaled_state.py, derive/sunline_frame.py, derive/surface_force.py, derive/taylor.py, derive/taylor_sunline.py, derive/verify.py, symtop_gen/codegen/emitter.py
# SymPy 1.14.0; total operation count after CSE: 472
# Derivation source hash: 905dc3f3fb84bd34
"""Taylor-method recurrences of the symmetric top in the Sun-line frame on the scaled state, circular and Kepler orbits (beyond the memo); see derive/taylor_sunline.py.  N_ROWS rows of work space serve every kernel."""
import math

import numba

STATE_CIRCULAR = ('v', 'theta', 'u', 'dv', 'dtheta')
STATE_KEPLER = ('v', 'theta', 'u', 'Omega_x', 'Omega_y', 'nu')
TAYLOR_SUNLINE_PARAMS = ('I_xy', 'I_z', 'p_X', 'p_Y', 'p_Z', 'P', 'k1', 'k0', 'W_phi', 'W_psi', 'n_orb', 'e_orb', 'Omega_z')
N_ROWS = 72
KERNEL_ORBIT = {'taylor_sunline_circular': 'circular', 'taylor_sunline_circular_z': 'circular', 'taylor_sunline_kepler': 'kepler', 'taylor_sunline_kepler_z': 'kepler'}
OPERATIONS = {'taylor_sunline_circular': (('div', 1), ('lin', 15), ('mul', 17), ('sincos', 2), ('sq', 3), ('time', 1)), 'taylor_sunline_circular_z': (('div', 1), ('lin', 15), ('mul', 10), ('sincos', 2), ('sq', 1), ('time', 1)), 'taylor_sunline_kepler': (('div', 1), ('lin', 28), ('mul', 27), ('sincos', 4), ('sq', 1), ('time', 1)), 'taylor_sunline_kepler_z': (('div', 1), ('lin', 21), ('mul', 22), ('sincos', 4), ('sq', 1), ('time', 1))}


@numba.njit(cache=True, fastmath={'reassoc', 'contract'}, error_model='numpy')
def taylor_sunline_circular(t, y, p, order, C):
    """memo eq. (18) with the Sun-line frame terms and memo eqs. (51)-(54) in the scaled state (beyond the memo; derive/taylor_sunline.py): the normalized Taylor coefficients C[i, k] = x_i^(k)(t)/k!, k = 0..order, of the state x = (v, theta, u, v', theta') at y, time t, p = TAYLOR_SUNLINE_PARAMS; circular orbit, any p_hat.

    C: float64[N_ROWS >= 46, >= order + 1], rows 0-4 the state, the rest the elementary operations' series (work space); order >= 1.  Nothing is allocated.
    Elementary operations per order: 1 div, 15 lin, 17 mul, 2 sincos, 3 sq; 38 operations on parameters once per call (op count 76).  The Cauchy-type sums of one level are fused into one loop.
    """
    R0 = C[0]
    R1 = C[1]
    R2 = C[2]
    R3 = C[3]
    R4 = C[4]
    R5 = C[5]
    R6 = C[6]
    R7 = C[7]
    R8 = C[8]
    R9 = C[9]
    R10 = C[10]
    R11 = C[11]
    R12 = C[12]
    R13 = C[13]
    R14 = C[14]
    R15 = C[15]
    R16 = C[16]
    R17 = C[17]
    R18 = C[18]
    R19 = C[19]
    R20 = C[20]
    R21 = C[21]
    R22 = C[22]
    R23 = C[23]
    R24 = C[24]
    R25 = C[25]
    R26 = C[26]
    R27 = C[27]
    R28 = C[28]
    R29 = C[29]
    R30 = C[30]
    R31 = C[31]
    R32 = C[32]
    R33 = C[33]
    R34 = C[34]
    R35 = C[35]
    R36 = C[36]
    R37 = C[37]
    R38 = C[38]
    R39 = C[39]
    R40 = C[40]
    R41 = C[41]
    R42 = C[42]
    R43 = C[43]
    R44 = C[44]
    R45 = C[45]
    _k0 = p[5]*p[6]
    _k1 = _k0*p[4]
    _k2 = _k0*p[2]
    _k3 = p[1]*p[12]
    _k4 = p[5]*p[7]
    _k5 = _k3*p[10] + _k4*p[3]
    _k6 = p[0]*p[10]*p[10]
    _k7 = p[2]*p[2]
    _k8 = p[3]*p[3]
    _k9 = _k1*p[2]
    _k10 = 2.0*p[3]
    _c0 = p[8]
    _c1 = 1.0
    _c2 = p[10]
    _c3 = _k1
    _c4 = _k2*p[3]
    _c5 = _k0
    _c6 = p[0]
    _c7 = _k3
    _c8 = 2.0*p[0]
    _c9 = -2.0
    _c10 = _k5
    _c11 = _k6
    _c12 = _k7 - _k8
    _c13 = -1.0
    _c14 = p[2]
    _c15 = _k4*p[2]
    _c16 = _k1*p[3]
    _c17 = 1.0/p[0]
    _c18 = p[12] - p[9]
    _c19 = -_k5
    _c20 = -_k4*p[4]
    _c21 = -_k0*p[4]*p[4]
    _c22 = -_k9
    _c23 = p[5]*_k8*p[6] - _k6
    _c24 = -_k10*_k2
    _c25 = -_k10
    _c26 = _k0*_k7
    _c27 = 2.0*_k9
    # order 0
    R0[0] = y[0]
    R1[0] = y[1]
    R2[0] = y[2]
    R3[0] = y[3]
    R4[0] = y[4]
    R9[0] = t
    for k in range(1, order + 1):
        R9[k] = 0.0
    R9[1] = 1.0
    R5[0] = math.sin(R1[0])
    R6[0] = math.cos(R1[0])
    R7[0] = R3[0] + _c0
    R8[0] = R6[0]*R7[0]
    R10[0] = _c0*R9[0] + R0[0]
    R11[0] = math.sin(R10[0])
    R12[0] = math.cos(R10[0])
    R13[0] = R12[0]*R5[0]
    R14[0] = _c2*R13[0]
    R15[0] = _c3*R12[0]
    R16[0] = R11[0]*R11[0]
    R17[0] = _c4*R5[0]
    R18[0] = R12[0]*R12[0]
    R19[0] = R11[0]*R13[0]
    R20[0] = _c5*R19[0]
    R21[0] = _c6*R8[0]
    R22[0] = _c8*R14[0] + _c7
    R23[0] = R5[0]*R6[0]
    R24[0] = R12[0]*R6[0]
    R25[0] = R6[0]*R6[0]
    R26[0] = R16[0]*R17[0]
    R27[0] = R22[0] + _c9*R21[0]
    R28[0] = R27[0]*R4[0]
    R29[0] = R17[0]*R18[0]
    R30[0] = R15[0]*R6[0]
    R31[0] = R11[0]*R6[0]
    R32[0] = R26[0] + R28[0] + _c10*R11[0] + _c11*R19[0] + _c12*R20[0] + _c13*R29[0] + _c14*R30[0] + _c15*R12[0] + _c16*R31[0]
    _i33 = 1.0/R5[0]
    R33[0] = R32[0]*_i33
    R34[0] = _c17*R33[0]
    R35[0] = R14[0] + _c13*R8[0] + _c18
    R36[0] = R22[0] + _c13*R21[0]
    R37[0] = R36[0]*R5[0]
    R38[0] = R37[0]*R7[0]
    R39[0] = R18[0]*R23[0]
    R40[0] = R19[0]*R6[0]
    R41[0] = R15[0]*R25[0]
    R42[0] = R16[0]*R23[0]
    R43[0] = R11[0]*R25[0]
    R44[0] = _c13*R38[0] + _c15*R31[0] + _c16*R12[0] + _c19*R24[0] + _c20*R5[0] + _c21*R23[0] + _c22*R11[0] + _c23*R39[0] + _c24*R40[0] + _c25*R41[0] + _c26*R42[0] + _c27*R43[0]
    R45[0] = _c17*R44[0]
    R0[1] = R3[0]
    R1[1] = R4[0]
    R2[1] = R35[0]
    R3[1] = R34[0]
    R4[1] = R45[0]
    for k in range(1, order):
        rk = 1.0/k
        rk1 = 1.0/(k + 1)
        R7[k] = R3[k]
        a5 = 0.0
        a6 = 0.0
        for j in range(1, k + 1):
            ja5 = R4[j - 1]
            a5 += ja5*R6[k - j]
            a6 -= ja5*R5[k - j]
        R5[k] = a5*rk
        R6[k] = a6*rk
        R10[k] = _c0*R9[k] + R0[k]
        R17[k] = _c4*R5[k]
        a25 = 0.0
        for j in range((k + 1)//2):
            a25 += R6[j]*R6[k - j]
        a25 = 2.0*a25
        if k % 2 == 0:
            a25 += R6[k//2]*R6[k//2]
        R25[k] = a25
        a8 = R6[0]*R7[k]
        a23 = R5[0]*R6[k]
        a11 = 0.0
        a12 = 0.0
        for j in range(1, k + 1):
            a8 += R6[j]*R7[k - j]
            a23 += R5[j]*R6[k - j]
            ja11 = j*R10[j]
            a11 += ja11*R12[k - j]
            a12 -= ja11*R11[k - j]
        R8[k] = a8
        R23[k] = a23
        R11[k] = a11*rk
        R12[k] = a12*rk
        R15[k] = _c3*R12[k]
        R21[k] = _c6*R8[k]
        a16 = 0.0
        for j in range((k + 1)//2):
            a16 += R11[j]*R11[k - j]
        a16 = 2.0*a16
        if k % 2 == 0:
            a16 += R11[k//2]*R11[k//2]
        R16[k] = a16
        a18 = 0.0
        for j in range((k + 1)//2):
            a18 += R12[j]*R12[k - j]
        a18 = 2.0*a18
        if k % 2 == 0:
            a18 += R12[k//2]*R12[k//2]
        R18[k] = a18
        a13 = R12[0]*R5[k]
        a24 = R12[0]*R6[k]
        a30 = R15[0]*R6[k]
        a31 = R11[0]*R6[k]
        a41 = R15[0]*R25[k]
        a43 = R11[0]*R25[k]
        for j in range(1, k + 1):
            a13 += R12[j]*R5[k - j]
            a24 += R12[j]*R6[k - j]
            a30 += R15[j]*R6[k - j]
            a31 += R11[j]*R6[k - j]
            a41 += R15[j]*R25[k - j]
            a43 += R11[j]*R25[k - j]
        R13[k] = a13
        R24[k] = a24
        R30[k] = a30
        R31[k] = a31
        R41[k] = a41
        R43[k] = a43
        R14[k] = _c2*R13[k]
        R22[k] = _c8*R14[k]
        R27[k] = R22[k] + _c9*R21[k]
        R35[k] = R14[k] + _c13*R8[k]
        R36[k] = R22[k] + _c13*R21[k]
        a19 = R11[0]*R13[k]
        a26 = R16[0]*R17[k]
        a28 = R27[0]*R4[k]
        a29 = R17[0]*R18[k]
        a37 = R36[0]*R5[k]
        a39 = R18[0]*R23[k]
        a42 = R16[0]*R23[k]
        for j in range(1, k + 1):
            a19 += R11[j]*R13[k - j]
            a26 += R16[j]*R17[k - j]
            a28 += R27[j]*R4[k - j]
            a29 += R17[j]*R18[k - j]
            a37 += R36[j]*R5[k - j]
            a39 += R18[j]*R23[k - j]
            a42 += R16[j]*R23[k - j]
        R19[k] = a19
        R26[k] = a26
        R28[k] = a28
        R29[k] = a29
        R37[k] = a37
        R39[k] = a39
        R42[k] = a42
        R20[k] = _c5*R19[k]
        R32[k] = R26[k] + R28[k] + _c10*R11[k] + _c11*R19[k] + _c12*R20[k] + _c13*R29[k] + _c14*R30[k] + _c15*R12[k] + _c16*R31[k]
        a38 = R37[0]*R7[k]
        a40 = R19[0]*R6[k]
        a33 = R32[k]
        for j in range(1, k + 1):
            a38 += R37[j]*R7[k - j]
            a40 += R19[j]*R6[k - j]
            a33 -= R5[j]*R33[k - j]
        R38[k] = a38
        R40[k] = a40
        R33[k] = a33*_i33
        R34[k] = _c17*R33[k]
        R44[k] = _c13*R38[k] + _c15*R31[k] + _c16*R12[k] + _c19*R24[k] + _c20*R5[k] + _c21*R23[k] + _c22*R11[k] + _c23*R39[k] + _c24*R40[k] + _c25*R41[k] + _c26*R42[k] + _c27*R43[k]
        R45[k] = _c17*R44[k]
        R0[k + 1] = R3[k]*rk1
        R1[k + 1] = R4[k]*rk1
        R2[k + 1] = R35[k]*rk1
        R3[k + 1] = R34[k]*rk1
        R4[k + 1] = R45[k]*rk1


@numba.njit(cache=True, fastmath={'reassoc', 'contract'}, error_model='numpy')
def taylor_sunline_circular_z(t, y, p, order, C):
    """memo eq. (18) with the Sun-line frame terms and memo eqs. (51)-(54) in the scaled state (beyond the memo; derive/taylor_sunline.py): the normalized Taylor coefficients C[i, k] = x_i^(k)(t)/k!, k = 0..order, of the state x = (v, theta, u, v', theta') at y, time t, p = TAYLOR_SUNLINE_PARAMS; circular orbit, p_hat along the Sun-line Z axis (p_X = p_Y = 0); p[2], p[3] are not read.

    C: float64[N_ROWS >= 37, >= order + 1], rows 0-4 the state, the rest the elementary operations' series (work space); order >= 1.  Nothing is allocated.
    Elementary operations per order: 1 div, 15 lin, 10 mul, 2 sincos, 1 sq; 14 operations on parameters once per call (op count 43).  The Cauchy-type sums of one level are fused into one loop.
    """
    R0 = C[0]
    R1 = C[1]
    R2 = C[2]
    R3 = C[3]
    R4 = C[4]
    R5 = C[5]
    R6 = C[6]
    R7 = C[7]
    R8 = C[8]
    R9 = C[9]
    R10 = C[10]
    R11 = C[11]
    R12 = C[12]
    R13 = C[13]
    R14 = C[14]
    R15 = C[15]
    R16 = C[16]
    R17 = C[17]
    R18 = C[18]
    R19 = C[19]
    R20 = C[20]
    R21 = C[21]
    R22 = C[22]
    R23 = C[23]
    R24 = C[24]
    R25 = C[25]
    R26 = C[26]
    R27 = C[27]
    R28 = C[28]
    R29 = C[29]
    R30 = C[30]
    R31 = C[31]
    R32 = C[32]
    R33 = C[33]
    R34 = C[34]
    R35 = C[35]
    R36 = C[36]
    _k0 = p[1]*p[12]
    _c0 = p[8]
    _c1 = 1.0
    _c2 = p[10]
    _c3 = p[0]
    _c4 = _k0
    _c5 = 2.0
    _c6 = p[5]
    _c7 = -2.0
    _c8 = 1.0/p[0]
    _c9 = p[12] - p[9]
    _c10 = -1.0
    _c11 = -_k0
    _c12 = -p[7]*p[4]
    _c13 = -p[6]*p[4]*p[4]
    _c14 = -p[0]*p[10]*p[10]
    # order 0
    R0[0] = y[0]
    R1[0] = y[1]
    R2[0] = y[2]
    R3[0] = y[3]
    R4[0] = y[4]
    R9[0] = t
    for k in range(1, order + 1):
        R9[k] = 0.0
    R9[1] = 1.0
    R5[0] = math.sin(R1[0])
    R6[0] = math.cos(R1[0])
    R7[0] = R3[0] + _c0
    R8[0] = R6[0]*R7[0]
    R10[0] = _c0*R9[0] + R0[0]
    R11[0] = math.sin(R10[0])
    R12[0] = math.cos(R10[0])
    R13[0] = _c2*R12[0]
    R14[0] = R13[0]*R5[0]
    R15[0] = _c3*R14[0]
    R16[0] = _c3*R8[0]
    R17[0] = _c5*R15[0] + _c4
    R18[0] = _c6*R5[0]
    R19[0] = R17[0] + _c7*R16[0]
    R20[0] = R19[0]*R4[0]
    R21[0] = R15[0] + _c4
    R22[0] = R11[0]*R21[0]
    R23[0] = R20[0] + _c2*R22[0]
    _i24 = 1.0/R5[0]
    R24[0] = R23[0]*_i24
    R25[0] = _c8*R24[0]
    R26[0] = R14[0] + _c10*R8[0] + _c9
    R27[0] = R13[0]*R6[0]
    R28[0] = R17[0] + _c10*R16[0]
    R29[0] = R28[0]*R5[0]
    R30[0] = R29[0]*R7[0]
    R31[0] = R18[0]*R6[0]
    R32[0] = R12[0]*R12[0]
    R33[0] = R32[0]*R5[0]
    R34[0] = R33[0]*R6[0]
    R35[0] = _c10*R30[0] + _c11*R27[0] + _c12*R18[0] + _c13*R31[0] + _c14*R34[0]
    R36[0] = _c8*R35[0]
    R0[1] = R3[0]
    R1[1] = R4[0]
    R2[1] = R26[0]
    R3[1] = R25[0]
    R4[1] = R36[0]
    for k in range(1, order):
        rk = 1.0/k
        rk1 = 1.0/(k + 1)
        R7[k] = R3[k]
        a5 = 0.0
        a6 = 0.0
        for j in range(1, k + 1):
            ja5 = R4[j - 1]
            a5 += ja5*R6[k - j]
            a6 -= ja5*R5[k - j]
        R5[k] = a5*rk
        R6[k] = a6*rk
        R10[k] = _c0*R9[k] + R0[k]
        R18[k] = _c6*R5[k]
        a8 = R6[0]*R7[k]
        a31 = R18[0]*R6[k]
        a11 = 0.0
        a12 = 0.0
        for j in range(1, k + 1):
            a8 += R6[j]*R7[k - j]
            a31 += R18[j]*R6[k - j]
            ja11 = j*R10[j]
            a11 += ja11*R12[k - j]
            a12 -= ja11*R11[k - j]
        R8[k] = a8
        R31[k] = a31
        R11[k] = a11*rk
        R12[k] = a12*rk
        R13[k] = _c2*R12[k]
        R16[k] = _c3*R8[k]
        a32 = 0.0
        for j in range((k + 1)//2):
            a32 += R12[j]*R12[k - j]
        a32 = 2.0*a32
        if k % 2 == 0:
            a32 += R12[k//2]*R12[k//2]
        R32[k] = a32
        a14 = R13[0]*R5[k]
        a27 = R13[0]*R6[k]
        for j in range(1, k + 1):
            a14 += R13[j]*R5[k - j]
            a27 += R13[j]*R6[k - j]
        R14[k] = a14
        R27[k] = a27
        R15[k] = _c3*R14[k]
        R17[k] = _c5*R15[k]
        R19[k] = R17[k] + _c7*R16[k]
        R21[k] = R15[k]
        R26[k] = R14[k] + _c10*R8[k]
        R28[k] = R17[k] + _c10*R16[k]
        a20 = R19[0]*R4[k]
        a22 = R11[0]*R21[k]
        a29 = R28[0]*R5[k]
        a33 = R32[0]*R5[k]
        for j in range(1, k + 1):
            a20 += R19[j]*R4[k - j]
            a22 += R11[j]*R21[k - j]
            a29 += R28[j]*R5[k - j]
            a33 += R32[j]*R5[k - j]
        R20[k] = a20
        R22[k] = a22
        R29[k] = a29
        R33[k] = a33
        R23[k] = R20[k] + _c2*R22[k]
        a30 = R29[0]*R7[k]
        a34 = R33[0]*R6[k]
        a24 = R23[k]
        for j in range(1, k + 1):
            a30 += R29[j]*R7[k - j]
            a34 += R33[j]*R6[k - j]
            a24 -= R5[j]*R24[k - j]
        R30[k] = a30
        R34[k] = a34
        R24[k] = a24*_i24
        R25[k] = _c8*R24[k]
        R35[k] = _c10*R30[k] + _c11*R27[k] + _c12*R18[k] + _c13*R31[k] + _c14*R34[k]
        R36[k] = _c8*R35[k]
        R0[k + 1] = R3[k]*rk1
        R1[k + 1] = R4[k]*rk1
        R2[k + 1] = R26[k]*rk1
        R3[k + 1] = R25[k]*rk1
        R4[k + 1] = R36[k]*rk1


@numba.njit(cache=True, fastmath={'reassoc', 'contract'}, error_model='numpy')
def taylor_sunline_kepler(t, y, p, order, C):
    """memo eq. (18) with the Sun-line frame terms and memo eqs. (51)-(54) in the scaled state (beyond the memo; derive/taylor_sunline.py): the normalized Taylor coefficients C[i, k] = x_i^(k)(t)/k!, k = 0..order, of the state x = (v, theta, u, Omega_x, Omega_y, nu), the body rate (Euler's equations) at y, time t, p = TAYLOR_SUNLINE_PARAMS; Kepler orbit, any p_hat.

    C: float64[N_ROWS >= 72, >= order + 1], rows 0-5 the state, the rest the elementary operations' series (work space); order >= 1.  Nothing is allocated.
    Elementary operations per order: 1 div, 28 lin, 27 mul, 4 sincos, 1 sq; 27 operations on parameters once per call (op count 88).  The Cauchy-type sums of one level are fused into one loop.
    """
    R0 = C[0]
    R1 = C[1]
    R2 = C[2]
    R3 = C[3]
    R4 = C[4]
    R5 = C[5]
    R6 = C[6]
    R7 = C[7]
    R8 = C[8]
    R9 = C[9]
    R10 = C[10]
    R11 = C[11]
    R12 = C[12]
    R13 = C[13]
    R14 = C[14]
    R15 = C[15]
    R16 = C[16]
    R17 = C[17]
    R18 = C[18]
    R19 = C[19]
    R20 = C[20]
    R21 = C[21]
    R22 = C[22]
    R23 = C[23]
    R24 = C[24]
    R25 = C[25]
    R26 = C[26]
    R27 = C[27]
    R28 = C[28]
    R29 = C[29]
    R30 = C[30]
    R31 = C[31]
    R32 = C[32]
    R33 = C[33]
    R34 = C[34]
    R35 = C[35]
    R36 = C[36]
    R37 = C[37]
    R38 = C[38]
    R39 = C[39]
    R40 = C[40]
    R41 = C[41]
    R42 = C[42]
    R43 = C[43]
    R44 = C[44]
    R45 = C[45]
    R46 = C[46]
    R47 = C[47]
    R48 = C[48]
    R49 = C[49]
    R50 = C[50]
    R51 = C[51]
    R52 = C[52]
    R53 = C[53]
    R54 = C[54]
    R55 = C[55]
    R56 = C[56]
    R57 = C[57]
    R58 = C[58]
    R59 = C[59]
    R60 = C[60]
    R61 = C[61]
    R62 = C[62]
    R63 = C[63]
    R64 = C[64]
    R65 = C[65]
    R66 = C[66]
    R67 = C[67]
    R68 = C[68]
    R69 = C[69]
    R70 = C[70]
    R71 = C[71]
    _k0 = p[11] + 1.0
    _k1 = p[11] - 1.0
    _k2 = p[0] - p[1]
    _c0 = 1.0
    _c1 = p[11]
    _c2 = p[10]/(_k0**((3.0/2.0))*(-_k1)**((3.0/2.0)))
    _c3 = 2.0*p[11]*p[10]*p[10]/(_k0*_k0*_k0*_k1*_k1*_k1)
    _c4 = 1.0/(_k0*_k0*_k1*_k1)
    _c5 = p[9]
    _c6 = p[8]
    _c7 = -1.0
    _c8 = p[12]
    _c9 = p[3]
    _c10 = p[2]
    _c11 = -p[2]
    _c12 = p[4]
    _c13 = p[7]
    _c14 = p[6]
    _c15 = p[5]
    _c16 = _k2
    _c17 = 1.0/p[0]
    _c18 = -p[8]
    _c19 = p[12] - p[9]
    _c20 = -_k2
    # order 0
    R0[0] = y[0]
    R1[0] = y[1]
    R2[0] = y[2]
    R3[0] = y[3]
    R4[0] = y[4]
    R5[0] = y[5]
    R18[0] = t
    for k in range(1, order + 1):
        R18[k] = 0.0
    R18[1] = 1.0
    R6[0] = math.sin(R5[0])
    R7[0] = math.cos(R5[0])
    R8[0] = _c1*R7[0] + _c0
    R9[0] = R8[0]*R8[0]
    R10[0] = _c2*R9[0]
    R11[0] = R8[0]*R9[0]
    R12[0] = R11[0]*R6[0]
    R13[0] = _c3*R12[0]
    R14[0] = _c4*R9[0]
    R15[0] = math.sin(R1[0])
    R16[0] = math.cos(R1[0])
    _i17 = 1.0/R15[0]
    R17[0] = _c0*_i17
    R19[0] = R2[0] + _c5*R18[0]
    R20[0] = math.sin(R19[0])
    R21[0] = math.cos(R19[0])
    R22[0] = R0[0] + _c6*R18[0]
    R23[0] = math.sin(R22[0])
    R24[0] = math.cos(R22[0])
    R25[0] = R21[0]*R23[0]
    R26[0] = R16[0]*R20[0]
    R27[0] = R24[0]*R26[0]
    R28[0] = R25[0] + R27[0]
    R29[0] = R10[0]*R28[0]
    R30[0] = R3[0] + _c7*R29[0]
    R31[0] = R20[0]*R23[0]
    R32[0] = R16[0]*R21[0]
    R33[0] = R24[0]*R32[0]
    R34[0] = R33[0] + _c7*R31[0]
    R35[0] = R10[0]*R34[0]
    R36[0] = R4[0] + _c7*R35[0]
    R37[0] = R21[0]*R36[0]
    R38[0] = R20[0]*R30[0]
    R39[0] = R37[0] + R38[0]
    R40[0] = _c8*R4[0]
    R41[0] = _c10*R24[0] + _c9*R23[0]
    R42[0] = _c11*R23[0] + _c9*R24[0]
    R43[0] = R16[0]*R42[0]
    R44[0] = R43[0] + _c12*R15[0]
    R45[0] = R15[0]*R42[0]
    R46[0] = _c12*R16[0] + _c7*R45[0]
    R47[0] = _c14*R46[0] + _c13
    R48[0] = R14[0]*R47[0]
    R49[0] = _c15*R48[0]
    R50[0] = _c8*R3[0]
    R51[0] = R20[0]*R41[0]
    R52[0] = R21[0]*R44[0]
    R53[0] = R51[0] + _c7*R52[0]
    R54[0] = R49[0]*R53[0]
    R55[0] = R54[0] + _c16*R40[0]
    R56[0] = _c17*R55[0]
    R57[0] = R17[0]*R39[0]
    R58[0] = R57[0] + _c18
    R59[0] = R21[0]*R30[0]
    R60[0] = R20[0]*R36[0]
    R61[0] = R59[0] + _c7*R60[0]
    R62[0] = R10[0]*R15[0]
    R63[0] = R24[0]*R62[0]
    R64[0] = R16[0]*R57[0]
    R65[0] = R63[0] + _c7*R64[0] + _c19
    R66[0] = R21[0]*R41[0]
    R67[0] = R20[0]*R44[0]
    R68[0] = R66[0] + R67[0]
    R69[0] = R49[0]*R68[0]
    R70[0] = R69[0] + _c20*R50[0]
    R71[0] = _c17*R70[0]
    R0[1] = R58[0]
    R1[1] = R61[0]
    R2[1] = R65[0]
    R3[1] = R56[0]
    R4[1] = R71[0]
    R5[1] = R10[0]
    for k in range(1, order):
        rk = 1.0/k
        rk1 = 1.0/(k + 1)
        R40[k] = _c8*R4[k]
        R50[k] = _c8*R3[k]
        a6 = 0.0
        a7 = 0.0
        a15 = 0.0
        a16 = 0.0
        for j in range(1, k + 1):
            ja6 = j*R5[j]
            a6 += ja6*R7[k - j]
            a7 -= ja6*R6[k - j]
            ja15 = j*R1[j]
            a15 += ja15*R16[k - j]
            a16 -= ja15*R15[k - j]
        R6[k] = a6*rk
        R7[k] = a7*rk
        R15[k] = a15*rk
        R16[k] = a16*rk
        R8[k] = _c1*R7[k]
        R19[k] = R2[k] + _c5*R18[k]
        R22[k] = R0[k] + _c6*R18[k]
        a9 = 0.0
        for j in range((k + 1)//2):
            a9 += R8[j]*R8[k - j]
        a9 = 2.0*a9
        if k % 2 == 0:
            a9 += R8[k//2]*R8[k//2]
        R9[k] = a9
        a17 = 0.0
        a20 = 0.0
        a21 = 0.0
        a23 = 0.0
        a24 = 0.0
        for j in range(1, k + 1):
            a17 -= R15[j]*R17[k - j]
            ja20 = j*R19[j]
            a20 += ja20*R21[k - j]
            a21 -= ja20*R20[k - j]
            ja23 = j*R22[j]
            a23 += ja23*R24[k - j]
            a24 -= ja23*R23[k - j]
        R17[k] = a17*_i17
        R20[k] = a20*rk
        R21[k] = a21*rk
        R23[k] = a23*rk
        R24[k] = a24*rk
        R10[k] = _c2*R9[k]
        R14[k] = _c4*R9[k]
        R41[k] = _c10*R24[k] + _c9*R23[k]
        R42[k] = _c11*R23[k] + _c9*R24[k]
        a11 = R8[0]*R9[k]
        a25 = R21[0]*R23[k]
        a26 = R16[0]*R20[k]
        a31 = R20[0]*R23[k]
        a32 = R16[0]*R21[k]
        a43 = R16[0]*R42[k]
        a45 = R15[0]*R42[k]
        a51 = R20[0]*R41[k]
        a62 = R10[0]*R15[k]
        a66 = R21[0]*R41[k]
        for j in range(1, k + 1):
            a11 += R8[j]*R9[k - j]
            a25 += R21[j]*R23[k - j]
            a26 += R16[j]*R20[k - j]
            a31 += R20[j]*R23[k - j]
            a32 += R16[j]*R21[k - j]
            a43 += R16[j]*R42[k - j]
            a45 += R15[j]*R42[k - j]
            a51 += R20[j]*R41[k - j]
            a62 += R10[j]*R15[k - j]
            a66 += R21[j]*R41[k - j]
        R11[k] = a11
        R25[k] = a25
        R26[k] = a26
        R31[k] = a31
        R32[k] = a32
        R43[k] = a43
        R45[k] = a45
        R51[k] = a51
        R62[k] = a62
        R66[k] = a66
        R44[k] = R43[k] + _c12*R15[k]
        R46[k] = _c12*R16[k] + _c7*R45[k]
        R47[k] = _c14*R46[k]
        a12 = R11[0]*R6[k]
        a27 = R24[0]*R26[k]
        a33 = R24[0]*R32[k]
        a48 = R14[0]*R47[k]
        a52 = R21[0]*R44[k]
        a63 = R24[0]*R62[k]
        a67 = R20[0]*R44[k]
        for j in range(1, k + 1):
            a12 += R11[j]*R6[k - j]
            a27 += R24[j]*R26[k - j]
            a33 += R24[j]*R32[k - j]
            a48 += R14[j]*R47[k - j]
            a52 += R21[j]*R44[k - j]
            a63 += R24[j]*R62[k - j]
            a67 += R20[j]*R44[k - j]
        R12[k] = a12
        R27[k] = a27
        R33[k] = a33
        R48[k] = a48
        R52[k] = a52
        R63[k] = a63
        R67[k] = a67
        R13[k] = _c3*R12[k]
        R28[k] = R25[k] + R27[k]
        R34[k] = R33[k] + _c7*R31[k]
        R49[k] = _c15*R48[k]
        R53[k] = R51[k] + _c7*R52[k]
        R68[k] = R66[k] + R67[k]
        a29 = R10[0]*R28[k]
        a35 = R10[0]*R34[k]
        a54 = R49[0]*R53[k]
        a69 = R49[0]*R68[k]
        for j in range(1, k + 1):
            a29 += R10[j]*R28[k - j]
            a35 += R10[j]*R34[k - j]
            a54 += R49[j]*R53[k - j]
            a69 += R49[j]*R68[k - j]
        R29[k] = a29
        R35[k] = a35
        R54[k] = a54
        R69[k] = a69
        R30[k] = R3[k] + _c7*R29[k]
        R36[k] = R4[k] + _c7*R35[k]
        R55[k] = R54[k] + _c16*R40[k]
        R56[k] = _c17*R55[k]
        R70[k] = R69[k] + _c20*R50[k]
        R71[k] = _c17*R70[k]
        a37 = R21[0]*R36[k]
        a38 = R20[0]*R30[k]
        a59 = R21[0]*R30[k]
        a60 = R20[0]*R36[k]
        for j in range(1, k + 1):
            a37 += R21[j]*R36[k - j]
            a38 += R20[j]*R30[k - j]
            a59 += R21[j]*R30[k - j]
            a60 += R20[j]*R36[k - j]
        R37[k] = a37
        R38[k] = a38
        R59[k] = a59
        R60[k] = a60
        R39[k] = R37[k] + R38[k]
        R61[k] = R59[k] + _c7*R60[k]
        a57 = R17[0]*R39[k]
        for j in range(1, k + 1):
            a57 += R17[j]*R39[k - j]
        R57[k] = a57
        R58[k] = R57[k]
        a64 = R16[0]*R57[k]
        for j in range(1, k + 1):
            a64 += R16[j]*R57[k - j]
        R64[k] = a64
        R65[k] = R63[k] + _c7*R64[k]
        R0[k + 1] = R58[k]*rk1
        R1[k + 1] = R61[k]*rk1
        R2[k + 1] = R65[k]*rk1
        R3[k + 1] = R56[k]*rk1
        R4[k + 1] = R71[k]*rk1
        R5[k + 1] = R10[k]*rk1


@numba.njit(cache=True, fastmath={'reassoc', 'contract'}, error_model='numpy')
def taylor_sunline_kepler_z(t, y, p, order, C):
    """memo eq. (18) with the Sun-line frame terms and memo eqs. (51)-(54) in the scaled state (beyond the memo; derive/taylor_sunline.py): the normalized Taylor coefficients C[i, k] = x_i^(k)(t)/k!, k = 0..order, of the state x = (v, theta, u, Omega_x, Omega_y, nu), the body rate (Euler's equations) at y, time t, p = TAYLOR_SUNLINE_PARAMS; Kepler orbit, p_hat along the Sun-line Z axis (p_X = p_Y = 0); p[2], p[3] are not read.

    C: float64[N_ROWS >= 60, >= order + 1], rows 0-5 the state, the rest the elementary operations' series (work space); order >= 1.  Nothing is allocated.
    Elementary operations per order: 1 div, 21 lin, 22 mul, 4 sincos, 1 sq; 30 operations on parameters once per call (op count 79).  The Cauchy-type sums of one level are fused into one loop.
    """
    R0 = C[0]
    R1 = C[1]
    R2 = C[2]
    R3 = C[3]
    R4 = C[4]
    R5 = C[5]
    R6 = C[6]
    R7 = C[7]
    R8 = C[8]
    R9 = C[9]
    R10 = C[10]
    R11 = C[11]
    R12 = C[12]
    R13 = C[13]
    R14 = C[14]
    R15 = C[15]
    R16 = C[16]
    R17 = C[17]
    R18 = C[18]
    R19 = C[19]
    R20 = C[20]
    R21 = C[21]
    R22 = C[22]
    R23 = C[23]
    R24 = C[24]
    R25 = C[25]
    R26 = C[26]
    R27 = C[27]
    R28 = C[28]
    R29 = C[29]
    R30 = C[30]
    R31 = C[31]
    R32 = C[32]
    R33 = C[33]
    R34 = C[34]
    R35 = C[35]
    R36 = C[36]
    R37 = C[37]
    R38 = C[38]
    R39 = C[39]
    R40 = C[40]
    R41 = C[41]
    R42 = C[42]
    R43 = C[43]
    R44 = C[44]
    R45 = C[45]
    R46 = C[46]
    R47 = C[47]
    R48 = C[48]
    R49 = C[49]
    R50 = C[50]
    R51 = C[51]
    R52 = C[52]
    R53 = C[53]
    R54 = C[54]
    R55 = C[55]
    R56 = C[56]
    R57 = C[57]
    R58 = C[58]
    R59 = C[59]
    _k0 = p[11] + 1.0
    _k1 = p[11] - 1.0
    _c0 = 1.0
    _c1 = p[11]
    _c2 = p[10]/(_k0**((3.0/2.0))*(-_k1)**((3.0/2.0)))
    _c3 = 2.0*p[11]*p[10]*p[10]/(_k0*_k0*_k0*_k1*_k1*_k1)
    _c4 = 1.0/(_k0*_k0*_k1*_k1)
    _c5 = p[9]
    _c6 = p[8]
    _c7 = -1.0
    _c8 = p[7]
    _c9 = p[6]*p[4]
    _c10 = p[5]*p[4]
    _c11 = p[12]
    _c12 = p[0]*p[12] - p[1]*p[12]
    _c13 = 1.0/p[0]
    _c14 = -p[8]
    _c15 = p[12] - p[9]
    _c16 = -p[0] + p[1]
    # order 0
    R0[0] = y[0]
    R1[0] = y[1]
    R2[0] = y[2]
    R3[0] = y[3]
    R4[0] = y[4]
    R5[0] = y[5]
    R18[0] = t
    for k in range(1, order + 1):
        R18[k] = 0.0
    R18[1] = 1.0
    R6[0] = math.sin(R5[0])
    R7[0] = math.cos(R5[0])
    R8[0] = _c1*R7[0] + _c0
    R9[0] = R8[0]*R8[0]
    R10[0] = _c2*R9[0]
    R11[0] = R8[0]*R9[0]
    R12[0] = R11[0]*R6[0]
    R13[0] = _c3*R12[0]
    R14[0] = _c4*R9[0]
    R15[0] = math.sin(R1[0])
    R16[0] = math.cos(R1[0])
    _i17 = 1.0/R15[0]
    R17[0] = _c0*_i17
    R19[0] = R2[0] + _c5*R18[0]
    R20[0] = math.sin(R19[0])
    R21[0] = math.cos(R19[0])
    R22[0] = R0[0] + _c6*R18[0]
    R23[0] = math.sin(R22[0])
    R24[0] = math.cos(R22[0])
    R25[0] = R21[0]*R23[0]
    R26[0] = R16[0]*R20[0]
    R27[0] = R24[0]*R26[0]
    R28[0] = R25[0] + R27[0]
    R29[0] = R10[0]*R28[0]
    R30[0] = R3[0] + _c7*R29[0]
    R31[0] = R20[0]*R23[0]
    R32[0] = R16[0]*R21[0]
    R33[0] = R24[0]*R32[0]
    R34[0] = R33[0] + _c7*R31[0]
    R35[0] = R10[0]*R34[0]
    R36[0] = R4[0] + _c7*R35[0]
    R37[0] = R21[0]*R36[0]
    R38[0] = R20[0]*R30[0]
    R39[0] = R37[0] + R38[0]
    R40[0] = _c9*R16[0] + _c8
    R41[0] = R14[0]*R15[0]
    R42[0] = R40[0]*R41[0]
    R43[0] = _c10*R42[0]
    R44[0] = _c11*R3[0]
    R45[0] = R21[0]*R43[0]
    R46[0] = _c12*R4[0] + _c7*R45[0]
    R47[0] = _c13*R46[0]
    R48[0] = R17[0]*R39[0]
    R49[0] = R48[0] + _c14
    R50[0] = R21[0]*R30[0]
    R51[0] = R20[0]*R36[0]
    R52[0] = R50[0] + _c7*R51[0]
    R53[0] = R10[0]*R15[0]
    R54[0] = R24[0]*R53[0]
    R55[0] = R16[0]*R48[0]
    R56[0] = R54[0] + _c7*R55[0] + _c15
    R57[0] = R20[0]*R43[0]
    R58[0] = R57[0] + _c16*R44[0]
    R59[0] = _c13*R58[0]
    R0[1] = R49[0]
    R1[1] = R52[0]
    R2[1] = R56[0]
    R3[1] = R47[0]
    R4[1] = R59[0]
    R5[1] = R10[0]
    for k in range(1, order):
        rk = 1.0/k
        rk1 = 1.0/(k + 1)
        R44[k] = _c11*R3[k]
        a6 = 0.0
        a7 = 0.0
        a15 = 0.0
        a16 = 0.0
        for j in range(1, k + 1):
            ja6 = j*R5[j]
            a6 += ja6*R7[k - j]
            a7 -= ja6*R6[k - j]
            ja15 = j*R1[j]
            a15 += ja15*R16[k - j]
            a16 -= ja15*R15[k - j]
        R6[k] = a6*rk
        R7[k] = a7*rk
        R15[k] = a15*rk
        R16[k] = a16*rk
        R8[k] = _c1*R7[k]
        R19[k] = R2[k] + _c5*R18[k]
        R22[k] = R0[k] + _c6*R18[k]
        R40[k] = _c9*R16[k]
        a9 = 0.0
        for j in range((k + 1)//2):
            a9 += R8[j]*R8[k - j]
        a9 = 2.0*a9
        if k % 2 == 0:
            a9 += R8[k//2]*R8[k//2]
        R9[k] = a9
        a17 = 0.0
        a20 = 0.0
        a21 = 0.0
        a23 = 0.0
        a24 = 0.0
        for j in range(1, k + 1):
            a17 -= R15[j]*R17[k - j]
            ja20 = j*R19[j]
            a20 += ja20*R21[k - j]
            a21 -= ja20*R20[k - j]
            ja23 = j*R22[j]
            a23 += ja23*R24[k - j]
            a24 -= ja23*R23[k - j]
        R17[k] = a17*_i17
        R20[k] = a20*rk
        R21[k] = a21*rk
        R23[k] = a23*rk
        R24[k] = a24*rk
        R10[k] = _c2*R9[k]
        R14[k] = _c4*R9[k]
        a11 = R8[0]*R9[k]
        a25 = R21[0]*R23[k]
        a26 = R16[0]*R20[k]
        a31 = R20[0]*R23[k]
        a32 = R16[0]*R21[k]
        a41 = R14[0]*R15[k]
        a53 = R10[0]*R15[k]
        for j in range(1, k + 1):
            a11 += R8[j]*R9[k - j]
            a25 += R21[j]*R23[k - j]
            a26 += R16[j]*R20[k - j]
            a31 += R20[j]*R23[k - j]
            a32 += R16[j]*R21[k - j]
            a41 += R14[j]*R15[k - j]
            a53 += R10[j]*R15[k - j]
        R11[k] = a11
        R25[k] = a25
        R26[k] = a26
        R31[k] = a31
        R32[k] = a32
        R41[k] = a41
        R53[k] = a53
        a12 = R11[0]*R6[k]
        a27 = R24[0]*R26[k]
        a33 = R24[0]*R32[k]
        a42 = R40[0]*R41[k]
        a54 = R24[0]*R53[k]
        for j in range(1, k + 1):
            a12 += R11[j]*R6[k - j]
            a27 += R24[j]*R26[k - j]
            a33 += R24[j]*R32[k - j]
            a42 += R40[j]*R41[k - j]
            a54 += R24[j]*R53[k - j]
        R12[k] = a12
        R27[k] = a27
        R33[k] = a33
        R42[k] = a42
        R54[k] = a54
        R13[k] = _c3*R12[k]
        R28[k] = R25[k] + R27[k]
        R34[k] = R33[k] + _c7*R31[k]
        R43[k] = _c10*R42[k]
        a29 = R10[0]*R28[k]
        a35 = R10[0]*R34[k]
        a45 = R21[0]*R43[k]
        a57 = R20[0]*R43[k]
        for j in range(1, k + 1):
            a29 += R10[j]*R28[k - j]
            a35 += R10[j]*R34[k - j]
            a45 += R21[j]*R43[k - j]
            a57 += R20[j]*R43[k - j]
        R29[k] = a29
        R35[k] = a35
        R45[k] = a45
        R57[k] = a57
        R30[k] = R3[k] + _c7*R29[k]
        R36[k] = R4[k] + _c7*R35[k]
        R46[k] = _c12*R4[k] + _c7*R45[k]
        R47[k] = _c13*R46[k]
        R58[k] = R57[k] + _c16*R44[k]
        R59[k] = _c13*R58[k]
        a37 = R21[0]*R36[k]
        a38 = R20[0]*R30[k]
        a50 = R21[0]*R30[k]
        a51 = R20[0]*R36[k]
        for j in range(1, k + 1):
            a37 += R21[j]*R36[k - j]
            a38 += R20[j]*R30[k - j]
            a50 += R21[j]*R30[k - j]
            a51 += R20[j]*R36[k - j]
        R37[k] = a37
        R38[k] = a38
        R50[k] = a50
        R51[k] = a51
        R39[k] = R37[k] + R38[k]
        R52[k] = R50[k] + _c7*R51[k]
        a48 = R17[0]*R39[k]
        for j in range(1, k + 1):
            a48 += R17[j]*R39[k - j]
        R48[k] = a48
        R49[k] = R48[k]
        a55 = R16[0]*R48[k]
        for j in range(1, k + 1):
            a55 += R16[j]*R48[k - j]
        R55[k] = a55
        R56[k] = R54[k] + _c7*R55[k]
        R0[k + 1] = R49[k]*rk1
        R1[k + 1] = R52[k]*rk1
        R2[k + 1] = R56[k]*rk1
        R3[k + 1] = R47[k]*rk1
        R4[k + 1] = R59[k]*rk1
        R5[k + 1] = R10[k]*rk1


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def true_anomaly_start(M_0, e_orb):
    """nu at t = 0 (rad) of the Kepler orbit with mean anomaly M_0 at t = 0 and eccentricity e_orb (continuous nu(E) of derive/earth_orbit.py at E(M_0) by unrolled Newton; 0 <= e_orb <= ECCENTRICITY_MAX of generated/sunline.py).

    Operation count after CSE: 56.
    """
    _x0 = e_orb*math.sin(M_0)
    _x1 = M_0 + _x0
    _x2 = (_x0 - e_orb*math.sin(_x1))/(-e_orb*math.cos(_x1) + 1.0)
    _x3 = _x1 - _x2
    _x4 = -_x0 + _x2
    _x5 = (-_x4 - e_orb*math.sin(_x3))/(-e_orb*math.cos(_x3) + 1.0)
    _x6 = _x3 - _x5
    _x7 = _x4 + _x5
    _x8 = _x7 + (-_x7 - e_orb*math.sin(_x6))/(-e_orb*math.cos(_x6) + 1.0)
    _x9 = -M_0 + _x8
    _x10 = _x9 + (-_x8 + e_orb*math.sin(_x9))/(-e_orb*math.cos(_x9) + 1.0)
    _x11 = e_orb/(math.sqrt(1.0 - e_orb*e_orb) + 1.0)
    return -_x10 - 2.0*math.atan(_x11*math.sin(_x10)/(-_x11*math.cos(_x10) + 1.0))


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def orbit_rates_nu(nu, orbit, out):
    """out = (lambda' (rad/s), lambda'' (rad/s^2), (1 AU/r)^2) at true anomaly nu: Kepler's second law with the focal equation (derive/taylor_sunline.py).

    Operation count after CSE: 29.
    """
    _x0 = orbit[1] + 1.0
    _x1 = orbit[1] - 1.0
    _x2 = orbit[1]*math.cos(nu) + 1.0
    _x3 = _x2*_x2
    out[0] = _x3*orbit[0]/(_x0**((3.0/2.0))*(-_x1)**((3.0/2.0)))
    out[1] = 2.0*_x2*_x2*_x2*orbit[1]*orbit[0]*orbit[0]*math.sin(nu)/(_x0*_x0*_x0*_x1*_x1*_x1)
    out[2] = _x3/(_x0*_x0*_x1*_x1)


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def to_plain_circular(t, y, p, out):
    """out = the plain state (phi, theta, psi, phi', theta', psi') of the circular kernels' state y at time t (p = TAYLOR_SUNLINE_PARAMS): psi' from the axial body rate Omega_z (memo eq. 20 in the Sun-line frame).

    Operation count after CSE: 13.
    """
    _x0 = p[8]*t + y[0]
    _x1 = p[8] + y[3]
    out[0] = _x0
    out[1] = y[1]
    out[2] = p[9]*t + y[2]
    out[3] = _x1
    out[4] = y[4]
    out[5] = p[12] - _x1*math.cos(y[1]) + p[10]*math.sin(y[1])*math.cos(_x0)


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def to_plain_kepler(t, y, p, out):
    """out = the plain state (phi, theta, psi, phi', theta', psi') of the kepler kernels' state y at time t (p = TAYLOR_SUNLINE_PARAMS): psi' from the axial body rate Omega_z (memo eq. 20 in the Sun-line frame).

    Operation count after CSE: 47.
    """
    _x0 = p[8]*t + y[0]
    _x1 = p[9]*t + y[2]
    _x2 = math.sin(y[1])
    _x3 = math.sin(_x1)
    _x4 = math.sin(_x0)
    _x5 = math.cos(_x1)
    _x6 = math.cos(y[1])
    _x7 = math.cos(_x0)
    _x8 = p[10]*(p[11]*math.cos(y[5]) + 1.0)*(p[11]*math.cos(y[5]) + 1.0)/((1.0 - p[11])**((3.0/2.0))*(p[11] + 1.0)**((3.0/2.0)))
    _x9 = y[3] - _x8*(_x3*_x6*_x7 + _x4*_x5)
    _x10 = y[4] - _x8*(-_x3*_x4 + _x5*_x6*_x7)
    _x11 = (_x10*_x5 + _x3*_x9)/_x2
    out[0] = _x0
    out[1] = y[1]
    out[2] = _x1
    out[3] = _x11
    out[4] = -_x10*_x3 + _x5*_x9
    out[5] = p[12] - _x11*_x6 + _x2*_x7*_x8


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def from_plain_kepler(t, y, p, nu, out):
    """out = the Kepler kernels' state (v, theta, u, Omega_x, Omega_y, nu) of the plain state y and true anomaly nu at time t (p = TAYLOR_SUNLINE_PARAMS): the inertial body rate of memo eq. (14) plus R (0, lambda', 0).

    Operation count after CSE: 41.
    """
    _x0 = math.cos(y[2])
    _x1 = math.sin(y[2])
    _x2 = y[3]*math.sin(y[1])
    _x3 = p[10]*(p[11]*math.cos(nu) + 1.0)*(p[11]*math.cos(nu) + 1.0)/((1.0 - p[11])**((3.0/2.0))*(p[11] + 1.0)**((3.0/2.0)))
    _x4 = _x3*math.sin(y[0])
    _x5 = _x3*math.cos(y[0])*math.cos(y[1])
    out[0] = -p[8]*t + y[0]
    out[1] = y[1]
    out[2] = -p[9]*t + y[2]
    out[3] = y[4]*_x0 + _x0*_x4 + _x1*_x2 + _x1*_x5
    out[4] = -y[4]*_x1 + _x0*_x2 + _x0*_x5 - _x1*_x4
    out[5] = nu
