"""Force on a lit surface element and the two pressures, memo eqs. (28)-(36).

Momentum balance on an element dS with unit outward normal N (on its lit side) in a beam of
pressure P (momentum flux through a surface perpendicular to the beam) flowing along the unit
vector p_hat.  The element intercepts the flux through its projection, so per unit time it
receives momentum  P cos(chi) dS p_hat,  cos(chi) = -p_hat . N > 0  (memo eqs. 33, 34).
Of what arrives, a fraction A is mirrored (direction p_hat - 2 (p_hat . N) N), a fraction D is
re-emitted diffusely (Lambert's law: mean outgoing momentum 2/3 of the flux, along +N) and the
rest is absorbed.  The force is what arrives minus what leaves.
"""
import sympy as sp

from symtop_gen.derive import symbols as S

# physical constants (SI) and the memo's numbers (section 3.2.2, 3.2.3, eq. 36)
SPEED_OF_LIGHT = sp.Integer(299792458)                      # m/s, exact
ERG_PER_CM2_S = sp.Rational(1, 1000)                         # in W/m^2
SOLAR_FLUX_1AU_CGS = sp.Rational(13533, 10000) * 10 ** 6     # erg cm^-2 s^-1 (memo, Lang 1980)
SOLAR_FLUX_1AU = SOLAR_FLUX_1AU_CGS * ERG_PER_CM2_S          # W/m^2
PROTON_MASS = sp.Float("1.67262192595e-27", 20)              # kg (CODATA 2022)
WIND_DENSITY_MEMO = 10 * 10 ** 6                             # m^-3 (10 cm^-3, memo)
WIND_SPEED_MEMO = 400 * 10 ** 3                              # m/s (memo)
ORBITAL_SPEED = sp.Float("29.78e3", 20)                      # m/s, Earth's mean orbital speed
ASTRONOMICAL_UNIT = sp.Integer(149597870700)                 # m, exact (IAU 2012)
SIDEREAL_YEAR = sp.Float("365.256363004", 20) * 86400        # s


def reflect(p_hat, N):
    """Specular reflection of the direction p_hat in a surface of unit normal N."""
    return p_hat - 2 * p_hat.dot(N) * N


def element_force(p_hat, N, P=S.P, dS=S.dS, A=S.A, D=0):
    """memo eqs. (31), (35): force on dS, specular fraction A, Lambertian fraction D.

    Valid on the lit side only (cos chi > 0): the caller must keep to it (eq. 33)."""
    cos_chi = -p_hat.dot(N)
    arrives = P * cos_chi * dS * p_hat
    leaves = P * cos_chi * dS * (A * reflect(p_hat, N) + D * sp.Rational(2, 3) * N)
    return arrives - leaves


def element_force_conical(A=S.A, D=0):
    """memo eq. (35): element force in conical components (p_rho, p_gamma, p_alpha), N = alpha_hat.

    Expressed with cos(chi) = -p_alpha (eq. 34) as the symbol cos(chi) for comparison."""
    p = sp.Matrix([S.p_rho, S.p_gamma, S.p_alpha])
    F = element_force(p, sp.Matrix([0, 0, 1]), A=A, D=D)
    # p_alpha = -cos(chi) on the lit side (eq. 34): write the normal part through chi
    return F.applyfunc(lambda e: sp.expand(e.subs(S.p_alpha, -sp.cos(S.chi)))).applyfunc(
        lambda e: sp.collect(e, [S.p_rho, S.p_gamma])), p


def normal_and_parallel(A=S.A):
    """memo eq. (28): (dF_perp, dF_par) = force into the surface (along -N) and along the
    tangential unit vector (p - (p.N) N)/|p - (p.N) N|, in terms of chi."""
    # a concrete incidence geometry: N = z, p_hat in the x-z plane at incidence chi
    N = sp.Matrix([0, 0, 1])
    p = sp.Matrix([sp.sin(S.chi), 0, -sp.cos(S.chi)])
    F = element_force(p, N, A=A)
    tang = p - p.dot(N) * N
    t_hat = tang / sp.sin(S.chi)            # |tang| = sin(chi) for 0 < chi < pi/2
    return sp.Matrix([sp.simplify(-F.dot(N)), sp.simplify(F.dot(t_hat))])


def tangential_norm_identity():
    """memo eq. (30): |p - (p.N)N|^2 - |p x N|^2 and |p x N|^2 - sin^2(gamma_N), both zero
    for unit p, N with p.N = cos(gamma_N)."""
    N = sp.Matrix([0, 0, 1])
    p = sp.Matrix([sp.sin(S.gamma_N), 0, sp.cos(S.gamma_N)])
    tang = p - p.dot(N) * N
    return (sp.simplify(tang.dot(tang) - p.cross(N).dot(p.cross(N))),
            sp.simplify(p.cross(N).dot(p.cross(N)) - sp.sin(S.gamma_N) ** 2))


def radiation_pressure_1au():
    """Section 3.2.2: P = f_Sun / c for a perfect absorber facing the Sun, N/m^2."""
    return SOLAR_FLUX_1AU / SPEED_OF_LIGHT


def wind_pressure(m=PROTON_MASS, N=WIND_DENSITY_MEMO, V=WIND_SPEED_MEMO):
    """Section 3.2.3: P_wind = m N V^2 (momentum flux m N V times V), N/m^2."""
    return m * N * V ** 2


def wind_aberration_angle(V_orb=ORBITAL_SPEED, V_wind=WIND_SPEED_MEMO):
    """memo eq. (36): the wind's apparent direction, tilted by the orbital motion.

    The apparent wind velocity is V_wind (radial) - V_orb (transverse), so the angle from the
    Sun line is atan(V_orb / V_wind) (~ V_orb/V_wind for V_orb << V_wind)."""
    return sp.atan(V_orb / V_wind)
