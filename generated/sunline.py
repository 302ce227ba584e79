# GENERATED FILE -- DO NOT EDIT.
# Produced by `make derive` (python -m symtop_gen.derive) from: derive/codegen.py, derive/cone_geometry.py, derive/cone_torque.py, derive/earth_orbit.py, derive/emit_sunline.py, derive/equations_of_motion.py, derive/flattop_torque.py, derive/kinematics.py, derive/precession.py, derive/rigid_body.py, derive/rotations.py, derive/sunline_frame.py, derive/surface_force.py, symtop_gen/codegen/emitter.py
# SymPy 1.14.0; total operation count after CSE: 886
# Derivation source hash: aea2d29eebebd434
"""Sun-line frame and Earth's orbit (beyond the memo)."""
import math

import numba

ORBIT = ('n_orb', 'e_orb', 'M_0')
SUNLINE_PARAMS = ('I_xy', 'I_z', 'p_X', 'p_Y', 'p_Z', 'P', 'k1', 'k0', 'n_orb', 'e_orb', 'M_0')
NEWTON_ITERATIONS = 4
ECCENTRICITY_MAX = 0.2
EARTH_ECCENTRICITY = 0.0167


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def orbit_state(t, orbit, out):
    """Earth's orbit (derive/earth_orbit.py): out = (E, lambda(t) - lambda(0), lambda' (rad/s), lambda'' (rad/s^2), (1 AU/r)^2) at t (s); orbit = (n_orb, e_orb, M_0); E by 4 unrolled Newton steps on Kepler's equation (0 <= e_orb <= 0.2).

    Operation count after CSE: 137.
    """
    _x0 = -orbit[2]
    _x1 = orbit[0]*t
    _x2 = orbit[2] + _x1
    _x3 = math.sin(_x2)
    _x4 = _x3*orbit[1]
    _x5 = _x2 + _x4
    _x6 = (_x4 - orbit[1]*math.sin(_x5))/(-orbit[1]*math.cos(_x5) + 1.0)
    _x7 = -_x6
    _x8 = _x5 + _x7
    _x9 = -_x3*orbit[1] + _x6
    _x10 = (-_x9 - orbit[1]*math.sin(_x8))/(-orbit[1]*math.cos(_x8) + 1.0)
    _x11 = -_x10
    _x12 = _x11 + _x8
    _x13 = _x10 + _x9
    _x14 = (-_x13 - orbit[1]*math.sin(_x12))/(-orbit[1]*math.cos(_x12) + 1.0)
    _x15 = -_x14
    _x16 = _x12 + _x15
    _x17 = _x13 + _x14
    _x18 = (-_x17 - orbit[1]*math.sin(_x16))/(-orbit[1]*math.cos(_x16) + 1.0)
    _x19 = _x0 + _x17 + _x18 - orbit[0]*t
    _x20 = orbit[1]*math.sin(orbit[2])
    _x21 = orbit[2] + _x20
    _x22 = (_x20 - orbit[1]*math.sin(_x21))/(-orbit[1]*math.cos(_x21) + 1.0)
    _x23 = _x21 - _x22
    _x24 = -_x20 + _x22
    _x25 = (-_x24 - orbit[1]*math.sin(_x23))/(-orbit[1]*math.cos(_x23) + 1.0)
    _x26 = _x23 - _x25
    _x27 = _x24 + _x25
    _x28 = _x27 + (-_x27 - orbit[1]*math.sin(_x26))/(-orbit[1]*math.cos(_x26) + 1.0)
    _x29 = _x0 + _x28
    _x30 = (-_x28 + orbit[1]*math.sin(_x29))/(-orbit[1]*math.cos(_x29) + 1.0)
    _x31 = math.sqrt(1.0 - orbit[1]*orbit[1])
    _x32 = 1.0/(_x31 + 1.0)
    _x33 = orbit[1]*math.cos(_x19)
    _x34 = math.sin(_x19)
    _x35 = _x32*orbit[1]
    _x36 = _x29 + _x30
    _x37 = _x33 - 1.0
    _x38 = 1.0/(_x37*_x37)
    out[0] = -_x19
    out[1] = _x1 + _x11 + _x15 - _x18 + _x28 + _x30 + _x4 + _x7 - 2.0*math.atan(_x34*_x35/(-_x32*_x33 + 1.0)) + 2.0*math.atan(_x35*math.sin(_x36)/(-_x35*math.cos(_x36) + 1.0))
    out[2] = _x31*_x38*orbit[0]
    out[3] = 2.0*_x31*_x34*orbit[1]*orbit[0]*orbit[0]/(_x37*_x37*_x37*_x37)
    out[4] = _x38


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def accel_symtop_sunline(y, K, inertia, lam_rates, out):
    """(phi'', theta'', psi'') of the symmetric top, Euler angles from the Sun-line frame turning at lambda' about its +Y axis; K = body-frame torque (N m), lam_rates = (lambda', lambda''). lambda' = lambda'' = 0 is memo eq. (18).

    Operation count after CSE: 167.
    """
    _x0 = 1.0/math.tan(y[1])
    _x1 = math.cos(y[0])
    _x2 = _x1*lam_rates[1]
    _x3 = 1.0/inertia[0]
    _x4 = lam_rates[0]*lam_rates[0]
    _x5 = 2.0*y[0]
    _x6 = inertia[0] - inertia[1]
    _x7 = _x3*_x6
    _x8 = math.sin(y[0])
    _x9 = 1.0 - _x7
    _x10 = -_x9
    _x11 = _x10*_x8*lam_rates[0]
    _x12 = _x0*_x11
    _x13 = math.sin(y[1])
    _x14 = 1.0/_x13
    _x15 = math.sin(y[2])
    _x16 = math.cos(y[2])
    _x17 = math.cos(y[1])
    _x18 = y[3]*y[4]
    _x19 = _x17*_x18
    _x20 = y[5]*y[4]*_x6
    _x21 = y[3]*_x13
    _x22 = _x4*_x7
    _x23 = _x1*lam_rates[0]
    _x24 = _x6*_x6
    out[0] = -y[3]*_x12 - y[5]*_x11*_x14 + y[4]*_x1*lam_rates[0]*(_x7 + 1.0) - _x0*_x2 + _x14*_x3*(inertia[0]*y[5]*y[4] - inertia[0]*_x19 + K[0]*_x15 + K[1]*_x16 - _x19*_x6 - _x20) + ((1.0/2.0))*_x3*_x4*_x6*math.sin(_x5)
    out[1] = K[0]*_x16*_x3 - K[1]*_x15*_x3 + ((1.0/2.0))*y[3]*y[3]*_x3*_x6*math.sin(2.0*y[1]) + y[3]*y[5]*_x13*_x3*_x6 - y[3]*_x23*(2.0*_x13*_x13*_x7 + _x9) + y[5]*_x1*_x10*_x17*lam_rates[0] - y[5]*_x21 - _x1*_x1*_x13*_x17*_x22 - _x8*lam_rates[1]
    out[2] = y[3]*_x14*_x8*lam_rates[0]*(_x17*_x17*_x3*_x6 - 1.0) + y[5]*_x12 - y[4]*_x17*_x23*_x7 + _x14*_x2 - (1.0/4.0)*_x22*(math.sin(_x5 - y[1]) + math.sin(_x5 + y[1])) + _x3*(inertia[0]*y[5]*y[4]*_x0 - inertia[0]*_x14*_x18 - K[0]*_x0*_x15*_x7 + K[0]*_x0*_x15 - K[1]*_x0*_x16*_x7 + K[1]*_x0*_x16 - K[2] + y[3]*y[4]*_x13*_x6 + y[3]*y[4]*_x14*_x24*_x3 + y[5]*y[4]*_x0*_x24*_x3 - y[4]*_x21*_x24*_x3 - 2.0*_x0*_x20)/_x10


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def rhs_symtop_sunline(t, y, p, out):
    """dy/dt of the symmetric top in the Sun-line frame with the fully lit shield and top, p_hat fixed in that frame, pressure P (1 AU/r)^2, lambda', lambda'' and r from the orbit at t; p = SUNLINE_PARAMS.

    Operation count after CSE: 268.
    """
    _x0 = 1.0/p[0]
    _x1 = p[8]*p[8]
    _x2 = 2.0*y[0]
    _x3 = p[0] - p[1]
    _x4 = 1.0 - p[9]*p[9]
    _x5 = p[8]*t
    _x6 = p[10] + _x5
    _x7 = p[9]*math.sin(_x6)
    _x8 = _x6 + _x7
    _x9 = (_x7 - p[9]*math.sin(_x8))/(-p[9]*math.cos(_x8) + 1.0)
    _x10 = _x8 - _x9
    _x11 = -_x7 + _x9
    _x12 = (-_x11 - p[9]*math.sin(_x10))/(-p[9]*math.cos(_x10) + 1.0)
    _x13 = _x10 - _x12
    _x14 = _x11 + _x12
    _x15 = (-_x14 - p[9]*math.sin(_x13))/(-p[9]*math.cos(_x13) + 1.0)
    _x16 = _x13 - _x15
    _x17 = _x14 + _x15
    _x18 = -p[10] + _x17 - _x5 + (-_x17 - p[9]*math.sin(_x16))/(-p[9]*math.cos(_x16) + 1.0)
    _x19 = p[9]*math.cos(_x18) - 1.0
    _x20 = 1.0/(_x19*_x19*_x19*_x19)
    _x21 = math.cos(y[0])
    _x22 = math.sqrt(_x4)
    _x23 = _x0*_x3
    _x24 = 1.0/(_x19*_x19)
    _x25 = 1.0/math.tan(y[1])
    _x26 = 1.0 - _x23
    _x27 = -_x26
    _x28 = _x24*p[8]
    _x29 = math.sin(y[0])
    _x30 = _x22*_x29
    _x31 = _x27*_x28*_x30
    _x32 = _x25*_x31
    _x33 = math.sin(y[1])
    _x34 = 1.0/_x33
    _x35 = 2.0*_x25
    _x36 = _x21*_x22
    _x37 = _x1*_x20
    _x38 = _x37*p[9]*math.sin(_x18)
    _x39 = math.cos(y[1])
    _x40 = y[3]*y[4]
    _x41 = _x39*_x40
    _x42 = y[5]*y[4]
    _x43 = _x3*_x42
    _x44 = math.cos(y[2])
    _x45 = p[7] + p[6]*(-_x21*_x33*p[3] + _x29*_x33*p[2] + _x39*p[4])
    _x46 = math.sin(y[2])
    _x47 = _x33*p[4]
    _x48 = _x29*_x44
    _x49 = _x21*_x46
    _x50 = _x29*_x46
    _x51 = _x46*_x47 + p[2]*(_x21*_x44 - _x39*_x50) + p[3]*(_x39*_x49 + _x48)
    _x52 = p[5]*_x24*_x45
    _x53 = _x52*(_x44*_x47 + p[2]*(-_x39*_x48 - _x49) + p[3]*(_x21*_x39*_x44 - _x50))
    _x54 = _x46*_x53
    _x55 = y[3]*_x33
    _x56 = _x23*_x37*_x4
    _x57 = _x28*_x36
    _x58 = _x51*_x52
    _x59 = 2.0*_x38
    _x60 = y[4]*_x55
    _x61 = _x3*_x3
    _x62 = _x0*_x61
    _x63 = _x25*_x44*_x58
    _x64 = _x25*_x54
    out[0] = y[3]
    out[1] = y[4]
    out[2] = y[5]
    out[3] = -y[3]*_x32 - y[5]*_x31*_x34 + y[4]*_x21*_x22*_x24*p[8]*(_x23 + 1.0) + ((1.0/2.0))*_x0*_x1*_x20*_x3*_x4*math.sin(_x2) + _x0*_x34*(p[0]*y[5]*y[4] - p[0]*_x41 + p[5]*_x24*_x44*_x45*_x51 - _x3*_x41 - _x43 - _x54) - _x35*_x36*_x38
    out[4] = ((1.0/2.0))*y[3]*y[3]*_x0*_x3*math.sin(2.0*y[1]) + y[3]*y[5]*_x0*_x3*_x33 - y[3]*_x57*(2.0*_x23*_x33*_x33 + _x26) + y[5]*_x21*_x22*_x24*_x27*_x39*p[8] - y[5]*_x55 - _x0*_x44*_x53 - _x0*_x46*_x58 - _x21*_x21*_x33*_x39*_x56 - _x30*_x59
    out[5] = y[3]*_x28*_x30*_x34*(_x0*_x3*_x39*_x39 - 1.0) + y[5]*_x32 - y[4]*_x23*_x39*_x57 + _x0*(p[0]*_x25*_x42 - p[0]*_x34*_x40 + _x0*_x34*_x40*_x61 - _x23*_x63 + _x23*_x64 + _x25*_x42*_x62 + _x3*_x60 - _x35*_x43 - _x60*_x62 + _x63 - _x64)/_x27 + _x34*_x36*_x59 - (1.0/4.0)*_x56*(math.sin(_x2 - y[1]) + math.sin(_x2 + y[1]))


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def invariants_sunline(y, inertia, dlam, out):
    """out = (Omega_z, kinetic energy (J), |L| (kg m^2/s), L in Sun-line components x, y, z) with the full body rate (eq. 14 + R (0, lambda', 0)).

    Operation count after CSE: 82.
    """
    _x0 = math.cos(y[1])
    _x1 = math.cos(y[0])
    _x2 = math.sin(y[1])
    _x3 = _x1*_x2
    _x4 = y[3]*_x0 + y[5] - _x3*dlam
    _x5 = _x4*_x4
    _x6 = math.cos(y[2])
    _x7 = math.sin(y[2])
    _x8 = y[3]*_x2
    _x9 = math.sin(y[0])
    _x10 = _x6*_x9
    _x11 = _x1*_x7
    _x12 = _x0*_x11
    _x13 = y[4]*_x6 + _x10*dlam + _x12*dlam + _x7*_x8
    _x14 = _x13*_x13
    _x15 = ((1.0/2.0))*inertia[0]
    _x16 = _x7*_x9
    _x17 = -y[4]*_x7 + _x0*_x1*_x6*dlam - _x16*dlam + _x6*_x8
    _x18 = _x17*_x17
    _x19 = inertia[0]*inertia[0]
    _x20 = inertia[1]*_x4
    _x21 = inertia[0]*_x13
    _x22 = inertia[0]*_x17
    out[0] = _x4
    out[1] = ((1.0/2.0))*inertia[1]*_x5 + _x14*_x15 + _x15*_x18
    out[2] = math.sqrt(inertia[1]*inertia[1]*_x5 + _x14*_x19 + _x18*_x19)
    out[3] = _x2*_x20*_x9 + _x21*(-_x0*_x16 + _x1*_x6) + _x22*(-_x0*_x10 - _x11)
    out[4] = -_x20*_x3 + _x21*(_x10 + _x12) + _x22*(_x0*_x1*_x6 - _x16)
    out[5] = _x0*_x20 + _x2*_x21*_x7 + _x2*_x22*_x6


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def precession_rate_sunline(theta, phi, spin_rate, dlam, geom, inertia, p_ref, P, out):
    """out = (Omega_p of memo eq. 57, dOmega_p/dtheta, d2Omega_p/dtheta2, mean precession rate 2 pi/period in the Sun-line frame to first order in lambda', the same to second order) for an axis starting at Sun angle theta, node phi (derive.sunline_frame.precession_shift).

    Operation count after CSE: 232.
    """
    _x0 = math.cos(theta)
    _x1 = math.sin(theta)
    _x2 = math.sin(phi)
    _x3 = _x2*p_ref[0]
    _x4 = math.cos(phi)
    _x5 = _x0*p_ref[2] + _x1*_x3 - _x1*_x4*p_ref[1]
    _x6 = -_x5
    _x7 = _x1*p_ref[2]
    _x8 = _x0*_x4*p_ref[1]
    _x9 = -_x0*_x2*p_ref[0] + _x7 + _x8
    _x10 = -_x9
    _x11 = 1.0/_x1
    _x12 = 1.0/spin_rate
    _x13 = 1.0/inertia[0]
    _x14 = _x13*(inertia[0] - inertia[1]) - 1.0
    _x15 = 1.0/_x14
    _x16 = geom[0]*geom[0]
    _x17 = math.pi*P*_x13
    _x18 = math.sin(geom[3])
    _x19 = geom[1]*geom[1]
    _x20 = math.cos(geom[3])
    _x21 = _x19*_x20
    _x22 = 3.0*_x18*geom[2]
    _x23 = _x20*_x20*_x20
    _x24 = 4.0*geom[4]*_x18*_x18
    _x25 = _x20*_x24
    _x26 = _x20*_x20
    _x27 = -_x16*_x17*geom[2]*(geom[5] - 1.0) - (1.0/3.0)*_x17*(geom[0] - geom[1])*(2.0*geom[4]*_x16*_x23 + 6.0*geom[4]*_x18*_x26*geom[0]*geom[2] + 6.0*geom[4]*_x18*_x26*geom[1]*geom[2] + 3.0*geom[4]*_x19*_x20 - 4.0*geom[4]*_x19*_x23 - geom[4]*_x22*geom[0] - geom[4]*_x22*geom[1] + 2.0*geom[4]*_x23*geom[0]*geom[1] - _x16*_x25 + 3.0*_x18*geom[0]*geom[2] + 3.0*_x18*geom[1]*geom[2] - _x21*_x24 - 3.0*_x21 - _x25*geom[0]*geom[1])/_x18
    _x28 = _x12*_x15*_x27
    _x29 = _x11*_x28
    _x30 = _x10*_x29
    _x31 = _x30*_x6
    _x32 = -_x31
    _x33 = _x6*_x6
    _x34 = 1.0/(_x1*_x1)
    _x35 = _x0*_x10*_x12*_x15*_x27*_x34*_x6 - _x29*_x33 - _x30*_x9
    _x36 = _x29*_x6
    _x37 = _x1*_x1*_x1
    _x38 = -2.0*_x0*_x0*_x10*_x28*_x6/_x37 + 2.0*_x0*_x10*_x12*_x15*_x27*_x34*_x9 + 2.0*_x0*_x12*_x15*_x27*_x33*_x34 - _x30*_x5 - _x31 - _x36*_x9 - _x36*(-2.0*_x0*_x3 + 2.0*_x7 + 2.0*_x8)
    _x39 = 1.0/_x6
    _x40 = 1.0/_x10
    _x41 = 1.0/_x27
    _x42 = _x35*_x35
    _x43 = _x4*_x4
    _x44 = 2.0*_x43
    _x45 = 1.0/math.tan(theta)
    _x46 = _x31*_x38
    out[0] = _x32
    out[1] = _x35
    out[2] = _x38
    out[3] = spin_rate*_x1*_x14*_x35*_x39*_x4*_x40*_x41*dlam + _x32
    out[4] = -(1.0/4.0)*spin_rate*spin_rate*spin_rate*_x14*_x14*_x14*_x37*dlam*dlam*(2.0*_x10*_x11*_x12*_x15*_x27*_x35*_x43*_x45*_x6 - 5.0*_x31*_x35*_x45 - _x42*_x44 - 3.0*_x42 - _x44*_x46 - _x46 + 2.0*_x10*_x10*_x27*_x27*_x33*_x34/(spin_rate*spin_rate*_x14*_x14))/(_x10*_x10*_x10*_x27*_x27*_x27*_x6*_x6*_x6) + spin_rate*_x1*_x14*_x35*_x39*_x4*_x40*_x41*dlam - _x31
