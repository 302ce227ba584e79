"""The symbols every derivation module shares, and the memo's name for each.

One symbol, one meaning, for the whole of ``derive/``.  The memo calls the Euler angles
omega, psi, eta (printed ``w``, ``y``, ``h``); here they are phi, theta, psi (see the README's
Greek-letter table).  Time derivatives of the Euler angles are separate symbols so that the
printed equations (which are algebraic in them) can be compared term by term:

=================  =============================  ==========================
symbol             meaning                        memo
=================  =============================  ==========================
phi, theta, psi    node, inclination, spin angle  omega, psi, eta
dphi, ...          first time derivatives         Omega_omega, Omega_psi, ...
ddphi, ...         second time derivatives        d Omega / dt
dddphi, ...        third time derivatives         d^2 Omega / dt^2 (eq 55)
=================  =============================  ==========================

Frames are named, never implied:

* ``ref``  -- the reference frame the Euler angles are measured from ([xi, eta, zeta] of the memo,
  which is the fixed frame [X, Y, Z] when lambda = 0).  The pressure direction p_hat is given in it.
* ``body`` -- principal axes, z along the symmetry axis, origin at the centre of mass.
* ``cone`` -- the local conical frame (rho_hat, gamma_hat, alpha_hat) at a point of the shield.
"""
import sympy as sp

# time
t, t0 = sp.symbols("t t_0", real=True)

# Euler angles and their derivatives (phi = node, theta = inclination, psi = spin)
phi, theta, psi = sp.symbols("phi theta psi", real=True)
dphi, dtheta, dpsi = sp.symbols("Omega_phi Omega_theta Omega_psi", real=True)
ddphi, ddtheta, ddpsi = sp.symbols("dOmega_phi dOmega_theta dOmega_psi", real=True)
dddphi, dddtheta, dddpsi = sp.symbols("ddOmega_phi ddOmega_theta ddOmega_psi", real=True)
ANGLES = (phi, theta, psi)
RATES = (dphi, dtheta, dpsi)
ACCELS = (ddphi, ddtheta, ddpsi)
JERKS = (dddphi, dddtheta, dddpsi)

# body-frame angular velocity and its derivative
Om_x, Om_y, Om_z = sp.symbols("Omega_x Omega_y Omega_z", real=True)
dOm_x, dOm_y, dOm_z = sp.symbols("dOmega_x dOmega_y dOmega_z", real=True)

# inertia
I_x, I_y, I_z = sp.symbols("I_x I_y I_z", positive=True)
I_xy = sp.Symbol("I_xy", positive=True)
beta = sp.Symbol("beta", real=True)

# body-frame torque components
K_x, K_y, K_z = sp.symbols("K_x K_y K_z", real=True)

# generic angle of eqs 8, 9, 12 and the frame rotation angle of eq 11
kappa = sp.Symbol("kappa", real=True)
lam = sp.Symbol("lambda", real=True)
dlam, ddlam = sp.symbols("dlambda ddlambda", real=True)

# shield geometry: inner (top) radius a, outer radius b, height h of the top above the centre
# of mass, cone angle alpha (alpha = pi/2 is a flat annulus)
a, b = sp.symbols("a b", positive=True)
h = sp.Symbol("h", real=True)
alpha = sp.Symbol("alpha", positive=True)
A_C, A_T, A = sp.symbols("A_C A_T A", nonnegative=True)
# conical coordinates (slant distance from the vertex, azimuth)
rho = sp.Symbol("rho", positive=True)
gamma = sp.Symbol("gamma", real=True)
# cylindrical radius and body Cartesian coordinates
r_cyl = sp.Symbol("r", positive=True)
x, y, z = sp.symbols("x y z", real=True)

# pressure: magnitude and unit direction of momentum flow in the ref frame
P = sp.Symbol("P", positive=True)
p_X, p_Y, p_Z = sp.symbols("p_X p_Y p_Z", real=True)
# unit direction in the conical frame
p_rho, p_gamma, p_alpha = sp.symbols("p_rho p_gamma p_alpha", real=True)
# angle between pressure and normal (memo's "gamma", eq 29) and incidence angle (eq 34)
gamma_N = sp.Symbol("gamma_N", real=True)
chi = sp.Symbol("chi", real=True)
dS = sp.Symbol("dS", positive=True)

# memo's named auxiliaries (only the printed forms use them as symbols; the derivation
# computes the quantities they stand for)
B1, B2, Q, U, V, W = sp.symbols("B_1 B_2 Q U V W", real=True)
G, G_C, G_T = sp.symbols("G G_C G_T", real=True)
g0, g1, g2, g3 = sp.symbols("g_0 g_1 g_2 g_3", real=True)
K1, K2, K3 = sp.symbols("K_1 K_2 K_3", real=True)

# integration constants of eq 56
C_A, C_B = sp.symbols("A_1 B_1c", real=True)

# solar-wind quantities (eq 36 and section 3.2.3)
V_orb, V_wind = sp.symbols("V_orb V_wind", positive=True)
m_p, N_wind = sp.symbols("m_p N_wind", positive=True)

# pressure direction in body components (p_body = R p_ref)
p_bx, p_by, p_bz = sp.symbols("p_x p_y p_z", real=True)
# Lambertian diffuse reflection fractions (; the memo's model has them zero)
D_C, D_T, D = sp.symbols("D_C D_T D", nonnegative=True)
# polar radius on the flat top
r_top = sp.Symbol("r_top", nonnegative=True)
# variations of eq. 22
delta_Om_psi, delta_Om_phi, delta_theta = sp.symbols("delta_Omega_psi delta_Omega_phi delta_theta", real=True)
