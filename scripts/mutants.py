"""The curated mutation list of ``make mutate`` (scripts/mutate.py).

Each mutant replaces the snippet ``old`` by ``new`` once in ``file`` (inside function ``scope``
when given; the snippet must occur exactly once there).  A derive/ mutant is followed by the
regeneration of every generated module whose header names the file.  ``first``: the test files
expected to kill it, run first (then every other numerical test).

Kinds: sign (a flipped sign or operator), factor (a changed constant factor), exponent, swap
(exchanged arguments or components), drop (a term or factor removed).
"""
from dataclasses import dataclass


@dataclass(frozen=True)
class Mutant:
    id: str
    file: str
    old: str
    new: str
    why: str
    first: tuple = ()
    scope: str = None


T_SUN = "tests/test_sunline.py"
T_EXACT = "tests/test_exact.py"
T_REF = "tests/test_references.py"
T_TORQ = "tests/test_torques.py"
T_DIFF = "tests/test_design_and_diffuse.py"
T_RHS = "tests/test_rhs.py"
T_DYN = "tests/test_dynamics.py"
T_PL = "tests/test_partly_lit.py"
T_SC = "tests/test_scaled.py"
T_TAY = "tests/test_taylor.py"
T_INT = "tests/test_integrator.py"
T_GB = "tests/test_general_body.py"
T_Q = "tests/test_quaternion.py"
T_INS = "tests/test_instrument.py"
T_LR = "tests/test_linear_response.py"
T_PROP = "tests/test_properties.py"
T_FLD = "tests/test_fields.py"
T_NOISE = "tests/test_noise.py"
T_MF = "tests/test_multifield.py"

D = []      # derive/: regenerated
G = []      # generated/ edited directly
R = []      # the runtime's own formulas


def _d(id, file, old, new, why, first=(), scope=None):
    D.append(Mutant(id, file, old, new, why, tuple(first), scope))


def _g(id, file, scope, old, new, why, first=()):
    G.append(Mutant(id, file, old, new, why, tuple(first), scope))


def _r(id, file, old, new, why, first=(), scope=None):
    R.append(Mutant(id, file, old, new, why, tuple(first), scope))


# ------------------------------------------------------------------------------- derive/
_d("sunline-pressure-exponent", "derive/emit_sunline.py",
   "K = to_ref(S.P * scale * (KC1", "K = to_ref(S.P / scale * (KC1",
   "exponent: Sun-line torque P (1 AU/r)^2 -> P (r/1 AU)^2", [T_SUN, T_REF])
_d("orbit-pressure-scale-exponent", "derive/earth_orbit.py",
   "scale = sp.simplify((a_orb / r) ** 2)", "scale = sp.simplify((a_orb / r) ** 3)",
   "exponent: (a/r)^2 -> (a/r)^3 in the orbit's pressure scale", [T_SUN, T_REF])
_d("orbit-true-anomaly-sign", "derive/earth_orbit.py",
   "b = e_orb / (1 + sp.sqrt(1 - e_orb ** 2))", "b = e_orb / (1 - sp.sqrt(1 - e_orb ** 2) / 2)",
   "factor: the continuous true anomaly's b = e/(1 + sqrt(1-e^2)) changed", [T_SUN])
_d("orbit-lambda-rate-swap", "derive/earth_orbit.py",
   "dlam = sp.simplify((p[0] * v[1] - p[1] * v[0]) / r ** 2)",
   "dlam = sp.simplify((p[0] * v[1] - p[1] * v[0]) / r ** 2 * (1 - e_orb ** 2))",
   "factor: lambda' times (1 - e^2)", [T_SUN])
_d("diffuse-lambert-factor", "derive/surface_force.py",
   "D * sp.Rational(2, 3) * N", "D * sp.Rational(1, 3) * N",
   "factor: Lambertian reaction 2/3 D -> 1/3 D (k0 and every diffuse torque)", [T_REF, T_DIFF])
_d("torque-coefficient-k0-sign", "derive/codegen.py",
   "    return sp.factor(k1), sp.factor(k0)\n", "    return sp.factor(k1), -sp.factor(k0)\n",
   "sign: k0 (the diffuse-cone coefficient) flipped where it is emitted", [T_REF, T_DIFF])
_d("precession-eq57-factor", "derive/precession.py",
   "return precession_rate_first_order().subs(S.K2, G_total() * g_functions()[2])",
   "return precession_rate_first_order().subs(S.K2, 2 * G_total() * g_functions()[2])",
   "factor: eq. 57's K_2 = G g_2 -> 2 G g_2 (precession_rate, precession_rate_sunline)",
   [T_REF, T_DYN])
_d("nulling-residual-exponent", "derive/precession.py",
   "G_total() * S.I_xy * sp.sin(S.alpha) / (sp.pi * S.P)",
   "G_total() * S.I_xy * sp.sin(S.alpha) ** 2 / (sp.pi * S.P) + S.h / 100",
   "drop/shift: eq. 61's residual G I sin(alpha)/(pi P) gets + h/100", [T_REF, T_DYN])
_d("sunline-precession-shift-sign", "derive/emit_sunline.py",
   "return [w, d1, d2, (o0 + r1).subs(vals), (o0 + r1 + r2).subs(vals)]",
   "return [w, d1, d2, (o0 - r1).subs(vals), (o0 - r1 + r2).subs(vals)]",
   "sign: first-order Sun-line precession shift", [T_SUN])
_d("instrument-viewport-swap", "derive/instrument.py",
   "return R_body().T * sp.Matrix([sp.cos(g), sp.sin(g), 0])",
   "return R_body().T * sp.Matrix([sp.sin(g), sp.cos(g), 0])",
   "swap: viewport body azimuth (cos g, sin g) -> (sin g, cos g)", [T_INS])
_d("instrument-ecliptic-swap", "derive/instrument.py",
   "return [sp.atan2(u_X, u_Z), sp.asin(u_Y)]", "return [sp.atan2(u_Z, u_X), sp.asin(u_Y)]",
   "swap: atan2 arguments of the ecliptic longitude", [T_INS])
_d("instrument-emit-nutation", "derive/emit_instrument.py",
   "[I.nutation_rate()], scalar=True", "[2 * I.nutation_rate()], scalar=True",
   "factor: torque-free coning rate doubled where it is emitted", [T_INS])
_d("partly-lit-emit-top", "derive/emit_partly_lit.py",
   "(k_top, dark_margin() <= 0), (k_part + k_top, True))",
   "(k_top, dark_margin() <= 0), (k_part - k_top, True))",
   "sign: the flat top's torque in the partly lit branch", [T_PL, T_REF])
_d("scaled-state-rate-sign", "derive/scaled_state.py",
   "return [out[0] - W_phi, out[1], out[2] - W_psi, out[3], out[4], out[5]]",
   "return [out[0] - W_phi, out[1], out[2] + W_psi, out[3], out[4], out[5]]",
   "sign: u' = psi' - W_psi -> psi' + W_psi (rhs_scaled, Taylor)", [T_SC, T_TAY])
_d("general-body-fused-sign", "derive/general_body.py",
   "return S.P * (KC1 * pb[2] + KC0) * Z_HAT.cross(pb)",
   "return S.P * (KC1 * pb[2] - KC0) * Z_HAT.cross(pb)",
   "sign: k0 in the general body's (and quaternion's) fused torque", [T_GB, T_REF])
_d("quaternion-euler-psi-swap", "derive/quaternion.py",
   'sp.atan2(_pick(R, "sin_theta_sin_psi"), _pick(R, "sin_theta_cos_psi"))]',
   'sp.atan2(_pick(R, "sin_theta_cos_psi"), _pick(R, "sin_theta_sin_psi"))]',
   "swap: atan2 arguments of psi from R(q) (a wrong conjugate is refused by the derivation's "
   "own assertion, so it cannot be regenerated)", [T_Q])
_d("taylor-cos-recurrence-sign", "derive/taylor.py",
   'ind + f"    a{c_} -= ja{s_}*R{s_}[k - j]"]', 'ind + f"    a{c_} += ja{s_}*R{s_}[k - j]"]',
   "sign: Taylor recurrence of cos (looped kernels)", [T_TAY])
_d("taylor-unrolled-cos-sign", "derive/taylor.py",
   'L.append(f"    x{c_}_{k} = -" + pairwise_sum(', 'L.append(f"    x{c_}_{k} = " + pairwise_sum(',
   "sign: Taylor recurrence of cos (unrolled kernels; they hold no square, so the square's "
   "factor would change nothing)", [T_TAY])
_d("taylor-unrolled-pairwise-sum-drops-a-term", "derive/taylor.py",
   'return f"({pairwise_sum(parts[:m])} + {pairwise_sum(parts[m:])})"',
   'return f"({pairwise_sum(parts[:m])} + {pairwise_sum(parts[m + 1:])})"',
   "dropped: one term of each written-out sum of two or more in the unrolled kernels' "
   "pairwise sums", [T_TAY])
_d("taylor-table-cell-offset-sign", "derive/taylor_table.py",
   "X = ALPHA * sp.sqrt(LAM1 * u + LAM0) + GAMMA", "X = ALPHA * sp.sqrt(LAM1 * u + LAM0) - GAMMA",
   "sign: the cell offset gamma in the table kernels' x = alpha sqrt(lambda_1 u + lambda_0) + "
   "gamma", ["tests/test_shape_table_taylor.py"])
_d("taylor-sqrt-recurrence-sign", "derive/taylor.py",
   'ind + f"    a{r} -= R{r}[j]*R{r}[k - j]",', 'ind + f"    a{r} += R{r}[j]*R{r}[k - j]",',
   "sign: Taylor recurrence of sqrt (the partly lit kernel's)",
   ["tests/test_taylor_partly_lit.py"])
_d("dop853-error-norm-factor", "derive/dop853_kernels.py",
   '"    return abs(h) * e5sq / math.sqrt((e5sq + 0.01 * e3sq) * n)"',
   '"    return abs(h) * e5sq / math.sqrt((e5sq + 0.01 * e3sq) * n) / 3.0"',
   "factor: DOP853 error norm / 3 (steps too long for the tolerance)", [T_INT])
_d("exact-quartic-energy-factor", "derive/exact.py",
   "E0 = S.I_xy * (dth0 ** 2 + dph0 ** 2 * s0 ** 2) / 2 + S.I_z * w3 ** 2 / 2 + V0",
   "E0 = S.I_xy * (dth0 ** 2 + dph0 ** 2 * s0 ** 2) / 2 + S.I_z * w3 ** 2 / 2 - V0",
   "sign: the potential in the exact solution's energy (quartic coefficients)", [T_EXACT])
_d("exact-potential-factor", "derive/exact.py",
   "return -S.P * (KC1 * u ** 2 / 2 + KC0 * u)", "return -S.P * (KC1 * u ** 2 + KC0 * u)",
   "factor: V(u) = -P (k1 u^2/2 + k0 u) -> -P (k1 u^2 + k0 u)", [T_EXACT, T_PROP])
_d("linear-response-error-swap", "derive/linear_response.py",
   "return sp.Matrix([A[2, 1], A[0, 2], A[1, 0]])", "return sp.Matrix([A[2, 1], A[1, 0], A[0, 2]])",
   "swap: attitude error components about node-y and spin axis", [T_LR])
_d("linear-response-jacobian-swap", "derive/linear_response.py",
   "return fused_rhs().jacobian(list(STATE))",
   "return fused_rhs().jacobian([S.phi, S.theta, S.psi, S.dphi, S.dpsi, S.dtheta])",
   "swap: the Jacobian's theta' and psi' columns", [T_LR])

# ------------------------------------------------------------------------------- generated/
GS = "generated/shield_torque.py"
_g("gen-body-direction-sign", GS, "body_direction", "out[2] = _x1*_x3*p_ref[0] - _x1*_x7*p_ref[1]",
   "out[2] = _x1*_x3*p_ref[0] + _x1*_x7*p_ref[1]", "sign: p_body,z's p_Y term", [T_TORQ])
_g("gen-torque-cone-sign", GS, "torque_cone", "out[1] = _x18*pb[0]", "out[1] = -_x18*pb[0]",
   "sign: cone torque y component", [T_TORQ])
_g("gen-torque-top-factor", GS, "torque_top", "out[1] = _x0*pb[0]", "out[1] = 1.01*_x0*pb[0]",
   "factor: top torque y component x 1.01", [T_TORQ])
_g("gen-torque-total-drop", GS, "torque_total", "out[0] = -_x1*_x21 - _x1*_x3",
   "out[0] = -_x1*_x21", "drop: the top's part of the total torque's x component", [T_TORQ])
_g("gen-lit-margins-swap", GS, "lit_margins",
   "out[0] = -pb[2]*math.sin(geom[3]) - math.sqrt(pb[0]*pb[0] + pb[1]*pb[1])*math.cos(geom[3])",
   "out[0] = -pb[2]*math.cos(geom[3]) - math.sqrt(pb[0]*pb[0] + pb[1]*pb[1])*math.sin(geom[3])",
   "swap: sin/cos of alpha in the cone's lit margin", [T_TORQ, T_PL])
_g("gen-validity-margins-z-sign", GS, "validity_margins_z", "out[1] = -_x0", "out[1] = _x0",
   "sign: top lit margin (p_hat along Z)", [T_DYN, T_PL])
_g("gen-k0-sign", GS, "torque_coefficients", "out[1] = -(1.0/9.0)*math.pi", "out[1] = (1.0/9.0)*math.pi",
   "sign: k0", [T_REF, T_DIFF])
_g("gen-k1-factor", GS, "torque_coefficients", "out[0] = ((1.0/3.0))*math.pi", "out[0] = ((1.0/3.1))*math.pi",
   "factor: k1 x 3/3.1", [T_REF])
_g("gen-G-parts-top-sign", GS, "G_parts", "out[1] = -_x10*_x6*geom[2]*(geom[5] - 1.0)",
   "out[1] = -_x10*_x6*geom[2]*(geom[5] + 1.0)", "sign: (A_T - 1) -> (A_T + 1) in G_T", [T_REF, T_DYN])
GR = "generated/symtop_rhs.py"
_g("gen-rhs-theta-torque-sign", GR, "rhs_symtop", "- p[5]*_x0*_x9*(_x1*p[4]", "+ p[5]*_x0*_x9*(_x1*p[4]",
   "sign: the torque term of theta''", [T_RHS, T_DYN])
_g("gen-rhs-k0-drop", GR, "rhs_symtop", "_x9 = p[7] + p[6]*", "_x9 = p[6]*",
   "drop: k0 in the fused right-hand side", [T_RHS, T_REF])
_g("gen-rhs-psi-sign", GR, "rhs_symtop", "out[5] = y[4]*_x11 - _x10*_x2", "out[5] = y[4]*_x11 + _x10*_x2",
   "sign: psi'' = theta' phi' sin - phi'' cos", [T_RHS, T_DYN])
_g("gen-rhs-z-inertia-swap", GR, "rhs_symtop_z", "_x4 = p[0] - p[1]", "_x4 = p[1] - p[0]",
   "swap: I_xy - I_z -> I_z - I_xy (p_hat along Z)", [T_RHS, T_DYN])
_g("gen-rhs-z-k0-sign", GR, "rhs_symtop_z", "(_x2*p[6]*p[4] + p[7])", "(_x2*p[6]*p[4] - p[7])",
   "sign: k0 (p_hat along Z)", [T_RHS, T_REF])
_g("gen-accel-symtop-sign", GR, "accel_symtop", "out[1] = K[0]*_x1*_x6 - K[1]*_x0*_x6",
   "out[1] = K[0]*_x1*_x6 + K[1]*_x0*_x6", "sign: K_y in theta''", [T_RHS, T_FLD])
_g("gen-invariants-energy-factor", "generated/invariants.py", "invariants",
   "out[1] = ((1.0/2.0))*inertia[1]*_x2", "out[1] = inertia[1]*_x2", "factor: I_z Omega_z^2/2 -> I_z Omega_z^2",
   [T_DYN, T_PROP])
_g("gen-precession-factor", "generated/precession.py", "precession_rate", "return -(-_x5*_x6*geom[2]*(geom[5] - 1.0)",
   "return -(-_x5*_x6*geom[2]*(geom[5] - 1.1)", "factor: (A_T - 1) -> (A_T - 1.1) in eq. 57", [T_REF, T_DYN])
_g("gen-nulling-derivative-sign", "generated/precession.py", "nulling_residual", "out[1] = -geom[5]*_x23",
   "out[1] = geom[5]*_x23", "sign: a term of dG/dalpha (Newton/bracketing of eq. 61)", [T_DYN, T_EXACT])
GX = "generated/exact.py"
_g("gen-quartic-a0-factor", GX, "quartic_coefficients", "out[0] = _x0*_x1", "out[0] = 1.1*_x0*_x1",
   "factor: a_0 = s0^2 theta0'^2 x 1.1", [T_EXACT])
_g("gen-quartic-a2-factor", GX, "quartic_coefficients", "- 5.0*_x1*_x9", "- 4.0*_x1*_x9",
   "factor: a term of a_2", [T_EXACT])
_g("gen-energy-potential-sign", GX, "energy_Lp", "- k[0]*(((1.0/2.0))*_x20*_x20*k[1] + _x20*k[2])",
   "+ k[0]*(((1.0/2.0))*_x20*_x20*k[1] + _x20*k[2])", "sign: V(u) in E = T + V", [T_EXACT, T_PROP])
_g("gen-potential-swap", GX, "potential_fully_lit", "return -k[0]*(k[2]*u + ((1.0/2.0))*k[1]*u*u)",
   "return -k[0]*(k[1]*u + ((1.0/2.0))*k[2]*u*u)", "swap: k1 and k0 in V(u)", [T_PROP, T_EXACT])
_g("gen-k-gradient-factor", GX, "torque_coefficient_gradients", "out[2] = _x18*(-geom[4]*_x25",
   "out[2] = 1.01*_x18*(-geom[4]*_x25", "factor: dk1/dh x 1.01", [T_EXACT])
GG = "generated/general_body.py"
_g("gen-general-accel-sign", GG, "accel_general", "out[2] = K[2]*_x42", "out[2] = -K[2]*_x42",
   "sign: K_z in psi'' (any body)", [T_GB])
_g("gen-general-rhs-drop", GG, "rhs_general", "out[3] = -p[0]*_x10*_x25 - p[0]*_x30*_x8",
   "out[3] = -p[0]*_x10*_x25", "drop: a term of phi'' (any body)", [T_GB])
_g("gen-general-invariants-swap", GG, "invariants_general", "out[1] = _x5", "out[1] = _x4",
   "swap: Omega_y reported as Omega_x", [T_GB])
GQ = "generated/quaternion.py"
_g("gen-quat-kinematics-sign", GQ, "rhs_quat", "out[1] = ((1.0/2.0))*(y[4]*y[0] - y[5]*y[3]",
   "out[1] = ((1.0/2.0))*(y[4]*y[0] + y[5]*y[3]", "sign: q' = q (x) omega / 2, q1 row", [T_Q, T_GB])
_g("gen-quat-euler-eq-swap", GQ, "rhs_quat", "out[6] = p[0]*y[5]*_x23 - _x0*_x23",
   "out[6] = p[1]*y[5]*_x23 - _x0*_x23", "swap: I_x -> I_y in Omega_z'", [T_Q, T_GB])
_g("gen-quat-body-direction-factor", GQ, "body_direction_quat", "+ _x14*(-_x1 + 2.0*q[1]*q[2])",
   "+ _x14*(-_x1 + 2.1*q[1]*q[2])", "factor: a rotation-matrix entry of R(q)", [T_Q])
_g("gen-quat-to-euler-swap", GQ, "quat_to_euler", "out[0] = math.atan2(_x3*_x8, -_x10*_x8)",
   "out[0] = math.atan2(-_x10*_x8, _x3*_x8)", "swap: atan2 arguments of phi", [T_Q])
_g("gen-rates-to-omega-sign", GQ, "rates_to_omega", "out[1] = -y[4]*_x1 + _x0*_x2",
   "out[1] = y[4]*_x1 + _x0*_x2", "sign: theta' term of Omega_y (eq. 14)", [T_Q])
_g("gen-omega-to-rates-sign", GQ, "omega_to_rates", "out[1] = omega[0]*_x2 - omega[1]*_x0",
   "out[1] = omega[0]*_x2 + omega[1]*_x0", "sign: eq. 14 inverted, theta'", [T_Q])
_g("gen-invariants-quat-factor", GQ, "invariants_quat", "+ ((1.0/2.0))*inertia3[2]*_x2",
   "+ inertia3[2]*_x2", "factor: I_z Omega_z^2/2 -> I_z Omega_z^2", [T_Q, T_GB])
GI = "generated/instrument.py"
_g("gen-spin-axis-sign", GI, "spin_axis", "out[1] = -_x0*math.cos(angles[0])",
   "out[1] = _x0*math.cos(angles[0])", "sign: spin axis Y component", [T_INS])
_g("gen-scan-phase-sign", GI, "scan_phase", "out[1] = -_x0 + angles[2]", "out[1] = _x0 + angles[2]",
   "sign: the following viewport's phase", [T_INS])
_g("gen-transit-functions-swap", GI, "transit_functions", "- star[0]*(_x6 + _x7*_x9)",
   "- star[1]*(_x6 + _x7*_x9)", "swap: star component in g_1", [T_INS])
_g("gen-star-direction-swap", GI, "star_direction", "out[0] = _x0*math.sin(lonlat[0])",
   "out[0] = _x0*math.cos(lonlat[0])", "swap: sin -> cos of the longitude", [T_INS])
_g("gen-angle-between-swap", GI, "angle_between", "return math.atan2(math.sqrt(",
   "return math.atan2(0.5*math.sqrt(", "factor: |u x v| / 2 in the angle", [T_INS])
GL = "generated/linear_response.py"
_g("gen-jacobian-entry-factor", GL, "jacobian_symtop", "out[3] = 1.0", "out[3] = 1.01",
   "factor: d phi'/d phi' = 1 -> 1.01", [T_LR])
_g("gen-attitude-jacobian-factor", GL, "attitude_error_jacobian", "out[1] = 1.0", "out[1] = -1.0",
   "sign: an entry of the attitude error's Jacobian", [T_LR])
GP = "generated/partly_lit.py"
_g("gen-shadow-arc-sign", GP, "shadow_arc", "out[2] = -_x1/math.pi + 1.0", "out[2] = _x1/math.pi",
   "sign: the lit fraction 1 - gamma_d/pi -> gamma_d/pi", [T_PL])
_g("gen-partial-lit-fraction-factor", GP, "torque_cone_partial", "_x60 = _x33*(-math.atan2(_x42, -_x8)/math.pi + 1.0)",
   "_x60 = _x33*(-math.atan2(_x42, -_x8)/math.pi + 1.01)", "factor: the specular part's lit fraction",
   [T_PL])
_g("gen-partial-rhs-theta-sign", GP, "rhs_symtop_any", "- y[5]*_x85 - _x6*_x80*_x82",
   "- y[5]*_x85 + _x6*_x80*_x82", "sign: the torque term of theta'' (any lit fraction)", [T_PL])
GSC = "generated/scaled_state.py"
_g("gen-scaled-rhs-sign", GSC, "rhs_scaled", "out[5] = y[4]*_x14 - _x13*_x3", "out[5] = y[4]*_x14 + _x13*_x3",
   "sign: u'' in the scaled state", [T_SC])
_g("gen-scaled-to-plain-sign", GSC, "to_plain", "out[2] = w[1]*t + y[2]", "out[2] = -w[1]*t + y[2]",
   "sign: psi = u + W_psi t", [T_SC])
_g("gen-spin-mean-rate-sign", GSC, "spin_mean_rate", "return Omega_z - W_phi*math.cos(theta)",
   "return Omega_z + W_phi*math.cos(theta)", "sign: W_psi = Omega_z - W_phi cos(theta)", [T_SC, T_TAY])
GL2 = "generated/sunline.py"
_g("gen-sunline-pressure-drop", GL2, "rhs_symtop_sunline", "p[5]*_x24*_x44*_x45*_x51",
   "p[5]*_x44*_x45*_x51", "drop: (1 AU/r)^2 in phi''s torque term", [T_SUN, T_REF])
_g("gen-orbit-scale-exponent", GL2, "orbit_state", "out[4] = _x38", "out[4] = 1.0/_x38",
   "exponent: (1 AU/r)^2 -> (r/1 AU)^2 in orbit_state", [T_SUN])
_g("gen-sunline-accel-rate-sign", GL2, "accel_symtop_sunline", "+ y[4]*_x1*lam_rates[0]*(_x7 + 1.0)",
   "- y[4]*_x1*lam_rates[0]*(_x7 + 1.0)", "sign: lambda' Coriolis-like term of phi''", [T_SUN])
_g("gen-sunline-invariants-factor", GL2, "invariants_sunline", "out[1] = ((1.0/2.0))*inertia[1]*_x5",
   "out[1] = inertia[1]*_x5", "factor: I_z Omega_z^2/2 in the Sun-line energy", [T_SUN])
_g("gen-sunline-precession-shift-factor", GL2, "precession_rate_sunline", "_x39 = 1.0/_x6", "_x39 = 1.1/_x6",
   "factor: the first-order shift x 1.1", [T_SUN])
GT = "generated/taylor_scaled.py"
_g("gen-taylor-alpha-trig-swap", GT, "alpha_trig", "out[0] = math.sin(geom[3])", "out[0] = math.cos(geom[3])",
   "swap: sin(alpha) -> cos(alpha) in the Taylor lit margin", [T_TAY])
_g("gen-taylor-partly-lit-asin-factor", "generated/taylor_partly_lit.py", "taylor_partly_lit_z",
   "a35 += j*R35[j]*R34[k - j]", "a35 += 2*j*R35[j]*R34[k - j]",
   "factor: the sum of the asin recurrence (the dark half-width gamma_d) doubled",
   ["tests/test_taylor_partly_lit.py"])
_g("gen-taylor-z-constant-factor", GT, "taylor_scaled_z", "_c5 = 2.0*p[0]", "_c5 = 2.1*p[0]",
   "factor: a constant of the Taylor recurrences", [T_TAY])
_g("gen-dop853-weight-factor", "generated/dop853_kernels.py", "step_stages_6",
   "y_new[3] = y[3] + ((((0.054293734116568765 * k0[3]", "y_new[3] = y[3] + ((((0.05429373 * k0[3]",
   "factor: one weight of the 6-state DOP853 step to 7 digits", [T_INT])
_g("gen-dop853-7-weight-factor", "generated/dop853_kernels.py", "step_stages_7",
   "y_new[4] = y[4] + ((((0.054293734116568765 * k0[4]", "y_new[4] = y[4] + ((((0.05429 * k0[4]",
   "factor: one weight of the 7-state DOP853 step (quaternion state)", [T_INT, T_Q])

# ------------------------------------------------------------------------------- runtime
RX = "symtop_gen/models/exact.py"
_r("shape-exact-piece-map-rate", RX, "L * math.pi * math.sin(math.pi * s) / 4.0",
   "L * math.pi * math.sin(math.pi * s) / 3.9",
   "factor: dchi/dy of the cosine map of a piece of the nutation across breakpoints",
   ["tests/test_shape_exact.py"], "_piece_chi")
_r("shape-taylor-coefficients-swap", "symtop_gen/models/shape_taylor.py", "[P, a1, a0], w, [lo, hi]",
   "[P, a0, a1], w, [lo, hi]", "swap: the piece's (a1, a0) into the Taylor kernel's (k1, k0)",
   ["tests/test_shape_taylor.py"], "fixed_sun_taylor_form")
TT = "tests/test_shape_table_taylor.py"
_r("table-taylor-cross-direction", "symtop_gen/models/shape_taylor.py",
   "p[o] += -1.0 if k == 0 else 1.0", "p[o] += 1.0 if k == 0 else -1.0",
   "swap: the cell a Taylor run moves to at a cell edge of the shadow table", [TT],
   "table_cross")
_r("table-taylor-upper-half-offset", "symtop_gen/models/shape_taylor.py",
   "p[s], p[s + 1] = -inv, 1.0 + p[ob] * inv", "p[s], p[s + 1] = -inv, 1.0 - p[ob] * inv",
   "sign: lambda_0 of the table's upper half (1 - w = lambda_1 u + lambda_0)", [TT], "load_cell")
_r("table-taylor-cell-offset", "symtop_gen/models/shape_taylor.py",
   "p[s + 3] = -(2.0 * j + 1.0)", "p[s + 3] = -(2.0 * j + 0.9)",
   "offset: gamma of the cell's x = alpha s + gamma", [TT], "load_cell")
_r("table-taylor-end-margin-sign", "symtop_gen/models/shape_taylor.py",
   "p[n - 2] = hi - p[o + 2] * (hi - lo)", "p[n - 2] = hi + p[o + 2] * (hi - lo)",
   "sign: the stop short of a table piece's upper end moved past the end", [TT],
   "load_cell")
_r("table-taylor-edge-upper-half", "symtop_gen/models/shape_taylor.py",
   "s = (2.0 * m - c) / (_SQRT2 * m)", "s = (2.0 * m - c) / m",
   "factor: the u of a cell edge on the table's upper half (the events' margins in u)", [TT],
   "table_edge_u")
TPE = "tests/test_taylor_pass_events.py"
_r("taylor-reach-sample-never-samples", "symtop_gen/propagators/taylor.py",
   "2.0 * reach_lip * chord):\n                        m_sub = n_sub",
   "2.0 * reach_lip * chord):\n                        m_sub = 1",
   "dropped: with reach_sample, a step the bound does not certify is checked at its end only",
   [TPE])
_r("taylor-reach-sample-always-samples", "symtop_gen/propagators/taylor.py",
   "                m_sub = 1\n                for k in range(n_events):",
   "                m_sub = n_sub\n                for k in range(n_events):",
   "dropped: with reach_sample, a certified step is still sampled (the certification unused)",
   [TPE])
_r("taylor-reach-chord-factor", "symtop_gen/propagators/taylor.py",
   "                chord *= 0.125", "                chord *= 0.0125",
   "factor: the chord bound's h^2/8 a tenth of itself (steps certified that hold an excursion)",
   [TPE])
_r("table-taylor-threshold-upper-edge", "symtop_gen/models/shape_taylor.py",
   "table_edge_u(float(c + 1), p, ob) if c < 2 * m - 1",
   "table_edge_u(float(c + 2), p, ob) if c < 2 * m - 1",
   "offset: the upper cell edge load_cell writes for the events is the next cell's", [TT],
   "load_cell")
_r("shape-pole-frame-p-hat-sign", "symtop_gen/models/shape_taylor.py",
   "P_HAT = np.array([0.0, 0.0, 1.0])", "P_HAT = np.array([0.0, 0.0, -1.0])",
   "sign: p_hat of a shape's pole-frame Taylor run (-Z instead of +Z, where M p_hat = e_z)",
   ["tests/test_shape_taylor_pole_frame.py"])
TTB = "tests/test_shape_taylor_through_breakpoints.py"
_r("through-breakpoint-crossing-unrecorded", "symtop_gen/models/shape_taylor.py",
   '"breakpoint_above": (self.entry_above(j), "breakpoint")}',
   '"breakpoint_above": (self.entry_above(j), None)}',
   "dropped: the crossing a bridge makes upwards at u = a is not recorded", [TTB])
_r("through-bridge-enters-the-wrong-end", "symtop_gen/models/shape_taylor.py",
   'on = {"bridge_end_below": (f"piece_{j}_from_above", None),',
   'on = {"bridge_end_below": (f"piece_{j}_from_below", None),',
   "swap: a run leaving a bridge downwards restarts on the table piece's first cell, not its "
   "last", [TTB])
_r("through-bridge-inside-the-table-stop", "symtop_gen/models/shape_taylor.py",
   "0.5 * self.bridge_width(k, 0) if self.passable(k)",
   "1.5 * self.bridge_width(k, 0) if self.passable(k)",
   "factor: a table piece stops short of its bridge's band (the stop then lies outside it)",
   [TTB])
_r("through-bridge-width-test-inverted", "symtop_gen/models/shape_taylor.py",
   "<= BRIDGE_MISS * scale:", ">= BRIDGE_MISS * scale:",
   "inverted: a bridge takes the widest band whose chord misses k", [TTB])
_r("through-linear-piece-restarts-on-its-own-side", "symtop_gen/models/shape_taylor.py",
   "else (self.entry_above(j), \"breakpoint\"))",
   "else (self.entry_below(j), \"breakpoint\"))",
   "swap: a linear piece reaching its upper end restarts below the breakpoint", [TTB])
_r("through-sunline-circular-linear-euler", "symtop_gen/models/shape_taylor.py",
   "kepler = orb[1] != 0.0 or body", "kepler = orb[1] != 0.0",
   "dropped: on the circular Sun line a run through the breakpoints runs its linear pieces on "
   "the Euler-rate state, its table pieces on the body rate", [TTB])
_d("taylor-unrolled-extra-rows-dropped", "derive/taylor.py",
   'L += [f"    C[{r}, {k}] = x{r}_{k}" for r in self.extra_rows for k in range(N)]',
   "L += []",
   "dropped: the unrolled table kernel's sqrt row in C (the propagator's branch limit reads it)",
   ["tests/test_shape_table_taylor.py"])
_d("taylor-table-estrin-swap", "derive/taylor_table.py",
   "X4 * ((c[4] + c[5] * X) + X2 * (c[6] + c[7] * X))",
   "X4 * ((c[4] + c[6] * X) + X2 * (c[5] + c[7] * X))",
   "swap: c_5 and c_6 in the table kernels' Estrin scheme of the cell polynomial", [TT])
_r("taylor-branch-near-threshold", "symtop_gen/propagators/taylor.py",
   "if sb * h < 0.5 * abs(C[r, 0]):", "if sb * h < 1e30 * abs(C[r, 0]):",
   "threshold: a branch row with branch_near never limits the step (not even at its zero)",
   [TT])
_r("shadow-direct-torque-to-k", "symtop_gen/models/shadow.py", "    return K / q\n",
   "    return K / (q * (1.0 + 1e-6))\n", "factor: k = K_y / q of the ray-tested direct integral",
   ["tests/test_shadowing.py"], "k_direct_arrays")
_r("shadow-s-breakpoints-skipped", "symtop_gen/models/shadow.py",
   "    bp = face_breakpoints(i, sigma, u, q, bands, verts)\n    cap = ",
   "    bp = np.array([0.0, 1.0])\n    cap = ",
   "dropped: the s-breakpoints of the direct integral (one adaptive quadrature over each band)",
   ["tests/test_shadowing.py"], "_face_integral")
_r("shadow-own-band-skipped", "symtop_gen/models/shadow.py",
   "    for j in range(bands.shape[0]):\n        r0, z0, r1, z1 = bands[j, 0], bands[j, 1], bands[j, 2], bands[j, 3]\n        dzj = z1 - z0\n        if dzj == 0.0:\n            if u == 0.0:",
   "    for j in range(bands.shape[0]):\n        if j == own:\n            continue\n        r0, z0, r1, z1 = bands[j, 0], bands[j, 1], bands[j, 2], bands[j, 3]\n        dzj = z1 - z0\n        if dzj == 0.0:\n            if u == 0.0:",
   "dropped: the ray test against the point's own band (the inside of a can shades itself)",
   ["tests/test_shadowing.py"], "_hits")
_r("shadow-own-band-root-computed", "symtop_gen/models/shadow.py",
   "        C = 0.0 if j == own else x * x + y * y - c0 * c0\n",
   "        C = x * x + y * y - c0 * c0\n",
   "dropped: C = 0 exactly for the ray's own band (its computed round-off as a root at t ~ eps)",
   ["tests/test_shadow_table.py"], "_hits")
_r("shadow-hit-threshold", "symtop_gen/models/shadow.py", "EPS_T = 1e-13\n", "EPS_T = 1e-11\n",
   "constant: the ray test's own-point threshold 1e-13 scale -> 1e-11 (a lit strip at joints)",
   ["tests/test_shadow_table.py"])
_r("shadow-ring-end-sine", "symtop_gen/models/shadow.py",
   "        sb = 0.0 if gb >= math.pi else math.sin(gb)\n", "        sb = math.sin(gb)\n",
   "dropped: sin(pi) = 0 exactly for the ring's cos g part (its rounding as eps/q noise in k)",
   ["tests/test_shadow_table.py"], "_ring")
_r("shadow-tangent-point-heights-dropped", "symtop_gen/models/shadow.py",
   "        for k in (2, 3, 4, 7, 8, 9, 10):\n", "        for k in (2, 3, 4):\n",
   "dropped: the tangent points' heights among the direct integral's s-breakpoints",
   ["tests/test_shadowing.py"], "face_breakpoints")
_r("shadow-table-map-exponent", "symtop_gen/models/shadow_table.py",
   "    t = (2.0 / math.pi) * np.arcsin(s)\n",
   "    t = (2.0 / math.pi) * np.arcsin(s * s)\n",
   "exponent: the square-root map of the shadow table's runtime form, as fitted",
   ["tests/test_shadow_table.py"], "_half_series")
_r("shadow-table-upper-half-variable", "symtop_gen/models/shadow_table.py",
   "        z = math.sqrt(1.0 - w) * (SQRT2 * m)\n",
   "        z = math.sqrt(w) * (SQRT2 * m)\n",
   "swap: s = sqrt(1 - w) on the upper half of a runtime block, as evaluated",
   ["tests/test_shadow_table.py"], "table_value")
_r("shadow-table-euler-form-factor", "symtop_gen/models/shape_systems.py",
   "                                p[5] * table_value(u, p, HEAD + PIECE_BLOCK_HEAD), out[3:])",
   "                                p[5] * table_value(u, p, HEAD + PIECE_BLOCK_HEAD) * 1.000001, out[3:])",
   "factor: k of a shadow-table piece in the fixed-Sun Euler form (p_hat along Z)",
   ["tests/test_shadow_table.py"], "rhs_piece_table_z")
_r("pole-frame-root-side", "symtop_gen/models/pole_frame.py", "if br[k + 3 * j + 2] > 0.0:",
   "if br[k + 3 * j + 2] < 0.0:",
   "swap: the sides of the unit circle in the winding of the reference-frame phi, psi (p_hat off Z)",
   ["tests/test_pole_frame.py"], "_lift")
_r("taylor-reach-certify-factor", "symtop_gen/propagators/taylor.py",
   "if not g_lo[k] > 2.0 * reach_lip * bound:", "if not g_lo[k] > 0.0 * reach_lip * bound:",
   "factor: the certified subdivision of a Taylor step against its events (every piece certified)",
   ["tests/test_taylor_partly_lit.py"])
_r("shield-event-reach-lipschitz", "symtop_gen/models/shield.py", "EVENT_REACH_Z = ((1,), 1.0)",
   "EVENT_REACH_Z = ((1,), 0.5)",
   "factor: the declared Lipschitz constant of the Taylor forms' validity events (p_hat along Z)",
   ["tests/test_taylor_partly_lit.py"])
_r("pole-frame-taylor-p-hat-sign", "symtop_gen/models/scaled.py",
   "partly_lit_taylor_forms(sc, yp0, np.array([0.0, 0.0, 1.0]), P, order, w)",
   "partly_lit_taylor_forms(sc, yp0, np.array([0.0, 0.0, -1.0]), P, order, w)",
   "sign: p_hat in the pole frame of the fixed-Sun Taylor forms (p_hat off Z)",
   ["tests/test_taylor_partly_lit.py"], "pole_frame_taylor_forms")
_r("exact-theta-rate-sign", RX, "dth = -dxdu * nu / s", "dth = dxdu * nu / s",
   "sign: theta' of the exact solution", [T_EXACT])
_r("exact-one-root-factor", RX, "den = (1.0 - cn) + rho * (1.0 + cn)", "den = (1.0 - cn) + 1.01 * rho * (1.0 + cn)",
   "factor: one-real-root branch's denominator, rho x 1.01", [T_EXACT])
_r("exact-one-root-rate-drop", RX, "2.0 * rho * D * sn * dn / (den * den)", "2.0 * D * sn * dn / (den * den)",
   "drop: rho in dx/du of the one-real-root branch", [T_EXACT])
_r("exact-three-root-swap", RX, "den = 1.0 - z3 * cn * cn", "den = 1.0 - z3 * sn * sn",
   "swap: cn -> sn in the three-real-roots branch", [T_EXACT])
_r("exact-sin2-sign", RX, "one_m_c2 = pr[I_S0SQ] - 2.0 * c0 * x - x * x",
   "one_m_c2 = pr[I_S0SQ] - 2.0 * c0 * x + x * x", "sign: 1 - c^2 = s0^2 - 2 c0 x - x^2", [T_EXACT])
_r("exact-psi-rate-sign", RX, "return dphi, pr[I_W3] - (c0 + x) * dphi",
   "return dphi, pr[I_W3] + (c0 + x) * dphi", "sign: psi' = Omega_z - c phi'", [T_EXACT])
_r("exact-landen-sign", RX, "phi = (math.asin(t) + phi) / 2.0", "phi = (math.asin(t) - phi) / 2.0",
   "sign: descending Landen sweep of the Jacobi functions", [T_EXACT], scope="ellpj")
_r("exact-carlson-rj-factor", RX, "c1, c2, c3, c4 = 3.0 / 14.0,", "c1, c2, c3, c4 = 3.0 / 13.0,",
   "factor: the first coefficient of Carlson's R_J series, 3/14 -> 3/13", [T_EXACT])
RS = "symtop_gen/models/shield.py"
_r("partly-lit-potential-jacobian", RS, "acc += wi / 2 * (out[1] / q) * 2 * sq",
   "acc += wi / 2 * (out[1] / q) * sq", "drop: the factor 2 s of du = 2 (u - u_b) s ds", [T_PL, T_PROP])
_r("partly-lit-potential-substitution", RS, "uu = ub + (u - ub) * sq * sq", "uu = ub + (u - ub) * sq",
   "exponent: u = u_b + (u - u_b) s^2 -> s", [T_PL, T_PROP])
_r("partly-lit-potential-sign", RS, "return v - acc * (u - ub)", "return v + acc * (u - ub)",
   "sign: V(u) = V(u_b) - int k du", [T_PL, T_PROP])
RP = "symtop_gen/environment/pressure.py"
_r("pressure-inverse-square", RP, "P = self.P_1au * np.maximum(1.0 + delta, 0.0) / r**2",
   "P = self.P_1au * np.maximum(1.0 + delta, 0.0) * r**2", "exponent: P (1 AU/r)^2 -> P (r/1 AU)^2",
   [T_FLD, T_MF])
_r("pressure-wind-speed-exponent", RP, "(speed_rel**2 if self.use_relative_speed else V**2)",
   "(speed_rel**3 / V if self.use_relative_speed else V**2)", "exponent: m N v^2 -> m N v^3/V",
   [T_FLD, T_MF])
_r("pressure-aberration-sign", RP, "v_rel[:, 0] += self.v_orb", "v_rel[:, 0] -= self.v_orb",
   "sign: the wind's aberration by the orbital speed", [T_FLD, T_MF])
_r("pressure-kepler-distance", RP, "res.flat[i] = a_au / math.sqrt(st[4])", "res.flat[i] = a_au * math.sqrt(st[4])",
   "exponent: r/a = 1/sqrt((a/r)^2) -> sqrt", [T_FLD, T_MF])
RD = "symtop_gen/design.py"
_r("design-sensitivity-index", RD, "float(dTdk[0] * grad[i] + dTdk[1] * grad[6 + i])",
   "float(dTdk[0] * grad[i] + dTdk[1] * grad[i])", "swap: dk0/dg -> dk1/dg in the period sensitivity",
   [T_EXACT])
_r("design-sensitivity-inertia-step", RD, "period(sc_=sc.replace(**{name: v - h}))) / (2 * h)",
   "period(sc_=sc.replace(**{name: v - h}))) / h", "factor: central difference / (2h) -> / h (I_xy, I_z)",
   [T_EXACT])
_r("design-tolerance-rss", RD, "fraction * T / (abs(sens[k]) * math.sqrt(n))",
   "fraction * T / (abs(sens[k]) * n)", "exponent: equal-share RSS tolerance / sqrt(n) -> / n", [T_EXACT])
_r("design-cone-angle-period", RD, "want = flat_sense * 2 * math.pi / T", "want = flat_sense * math.pi / T",
   "factor: 2 pi / T -> pi / T in cone_angle_for", [T_EXACT])

# ------------------------------------------------------------ the Sun-line bodies and the shapes
T_SD = "tests/test_system_description.py"
T_SHS = "tests/test_shape_simulate.py"
T_SH = "tests/test_shapes.py"
DSB = "derive/sunline_bodies.py"
_d("sunline-bodies-frame-rate-sign", DSB, "(R_body().T * (omega_sunline() - omega_body()))",
   "(R_body().T * (omega_body() - omega_sunline()))",
   "sign: the Sun-line frame's rate w_f (quaternions and any body in the Sun-line frame)",
   [T_REF, T_SD], "frame_rate")
_d("sunline-bodies-domega-sign", DSB, "S.dOm_x: dw[0], ", "S.dOm_x: -dw[0], ",
   "sign: Omega_x' in Euler's equations of any body in the Sun-line frame",
   [T_REF, T_SD], "general_accelerations_sunline")
_d("sunline-bodies-quat-pressure-scale", DSB, "K = fused_torque_body(body_direction_quat()) * scale",
   "K = fused_torque_body(body_direction_quat()) / scale",
   "exponent: quaternion Sun-line torque P (1 AU/r)^2 -> P (r/1 AU)^2 (1 on a circular orbit)",
   [T_REF, T_SD], "rhs_quaternion_sunline")
DBT = "derive/band_torque.py"
_d("band-thermal-emissivity-swap", DBT, "* (eps_lit - eps_other) / (eps_lit + eps_other)",
   "* (eps_other - eps_lit) / (eps_lit + eps_other)",
   "swap: lit and other face's emissivities in the thermal re-emission", [T_REF, T_SH], "thermal_coefficient")
_d("band-thermal-factor", DBT, "- sp.Rational(2, 3) * E * P", "- sp.Rational(1, 3) * E * P",
   "factor: thermal re-emission reaction 2/3 E -> 1/3 E", [T_REF, T_SH], "element_force_thermal")
_d("band-lit-arc-sign", DBT, "sigma * dr * u)", "-sigma * dr * u)",
   "sign: the lit arc's half width g (partly lit rings)", [T_SH, T_REF], "lit_half_width")
_d("band-breakpoint-swap", DBT, "return sp.Abs(dz) / L", "return sp.Abs(dr) / L",
   "swap: the regime breakpoint |dz|/L -> |dr|/L", [T_REF, T_SH], "breakpoint")
_d("sunline-frame-rate-sign", "derive/sunline_frame.py", "R_body() * sp.Matrix([0, S.dlam, 0])",
   "R_body() * sp.Matrix([0, -S.dlam, 0])",
   "sign: the Sun-line frame's rate in Omega = eq. 14 + R (0, lambda', 0)", [T_SUN, T_REF], "omega_sunline")
_d("cone-area-factor", "derive/cone_torque.py", "return on_shield_range(sp.sqrt(sp.simplify(n.dot(n))))",
   "return on_shield_range(sp.Rational(101, 100) * sp.sqrt(sp.simplify(n.dot(n))))",
   "factor: the cone's area element dS x 1.01 (memo eqs. 40-47)", [T_REF, T_DIFF], "area_element")
_d("flattop-radius-factor", "derive/flattop_torque.py", "er = sp.integrate(sp.expand(e), (S.r_top, 0, S.a))",
   "er = sp.integrate(sp.expand(e), (S.r_top, 0, sp.Rational(101, 100) * S.a))",
   "factor: the flat top's radius a -> 1.01 a in its torque integral (memo eq. 49)", [T_REF, T_TORQ], "top_torque")
_d("emit-general-energy-factor", "derive/emit_general_body.py", "[(w.T * I * w)[0] / 2, ",
   "[(w.T * I * w)[0], ", "factor: kinetic energy w.I w/2 -> w.I w (any body's invariants)", [T_REF, T_GB])
_d("emit-quaternion-rates-swap", "derive/emit_quaternion.py",
   '[("y", S.ANGLES + S.RATES)], list(omega_body())),',
   '[("y", S.ANGLES + S.RATES)], list(omega_body())[::-1]),',
   "swap: Omega_x <-> Omega_z in rates_to_omega", [T_REF, T_Q])
_d("emit-scaled-spin-rate-sign", "derive/emit_scaled_state.py", "[spin_mean_rate()], scalar=True)",
   "[-spin_mean_rate()], scalar=True)", "sign: the spin mean rate W_psi of the scaled state", [T_SC, T_TAY])
_d("emit-sunline-bodies-omega-drop", "derive/emit_sunline_bodies.py", "list(D.omega_sunline_body())",
   "list(D.omega_sunline_body().subs(S.dlam, 0))",
   "drop: the frame's rate in the Sun-line Euler state's inertial Omega", [T_REF, T_SD])
_d("emit-band-axis-cosine-swap", "derive/emit_band_torque.py",
   "[to_ref(sp.Matrix([S.p_bx, S.p_by, S.p_bz]))[2].subs(S.psi, 0)], scalar=True)",
   "[to_ref(sp.Matrix([S.p_bx, S.p_by, S.p_bz]))[0].subs(S.psi, 0)], scalar=True)", "swap: u = z . p_body -> x . p_body", [T_REF, T_SHS])
GSB = "generated/sunline_bodies.py"
_g("gen-sunline-relative-rate-sign", GSB, "relative_rate_sunline",
   "out[1] = y[5] - _x4*(-_x1 - _x2 + _x3)", "out[1] = y[5] + _x4*(-_x1 - _x2 + _x3)",
   "sign: the frame's rate in Omega - R(q) w_f, y row", [T_REF, T_SD])
_g("gen-sunline-omega-body-sign", GSB, "omega_sunline_body",
   "out[2] = y[3]*_x5 + y[5] - _x2*_x6", "out[2] = y[3]*_x5 + y[5] + _x2*_x6",
   "sign: lambda' in the inertial Omega_z of the Sun-line Euler state", [T_REF, T_SD])
GBT_ = "generated/band_torque.py"
_g("gen-band-torque-direction-sign", GBT_, "torque_from_k", "out[0] = -_x0*pb[1]", "out[0] = _x0*pb[1]",
   "sign: x component of K = P k (z x p_body)", [T_REF, T_SHS])
_g("gen-band-scalar-accel-sign", GBT_, "accel_symtop_scalar_k", "- Pk*_x0*(_x1*p_ref[2]",
   "+ Pk*_x0*(_x1*p_ref[2]", "sign: the torque term of theta'' for a scalar k", [T_REF, T_SHS])
_g("gen-band-axis-cosine-sign", GBT_, "axis_cosine", "+ p_ref[2]*math.cos(y[1])",
   "- p_ref[2]*math.cos(y[1])", "sign: p_Z cos(theta) in u = z . p_body", [T_REF, T_SHS])
RSS = "symtop_gen/models/shape_systems.py"
_r("shape-energy-potential-sign", RSS, "return inv[0] + V, ", "return inv[0] - V, ",
   "sign: the drift report's energy T + V(u) -> T - V(u) for a shape", [T_SHS], "_drift")
_r("shape-sunline-pressure-exponent", RSS, "_torque(pb, p[5] * orb[4], p[HEAD_SUNLINE:], K)",
   "_torque(pb, p[5] / orb[4], p[HEAD_SUNLINE:], K)",
   "exponent: a shape's Sun-line pressure P (1 AU/r)^2 -> P (r/1 AU)^2", [T_SHS], "rhs_shape_sunline")

_d("taylor-sunline-scale-exponent", "derive/taylor_sunline.py", "scale = sp.factor((a_orb / r) ** 2)",
   "scale = sp.factor((a_orb / r) ** 3)",
   "exponent: the Sun-line Taylor method's pressure scale (1 AU/r)^2 -> (1 AU/r)^3",
   ["tests/test_taylor_sunline.py"], "orbit_rates_nu")
_g("gen-taylor-sunline-ddlam-factor", "generated/taylor_sunline.py", "orbit_rates_nu",
   "out[1] = 2.0*_x2*_x2*_x2", "out[1] = 3.0*_x2*_x2*_x2",
   "factor: lambda'' of the true anomaly (the Sun-line Taylor method's orbit)",
   ["tests/test_taylor_sunline.py"])
# the frame's turn in the body-rate form's Euler rates cannot be mutated in derive/: the
# derivation's own proof (taylor_sunline.body_rate_residuals) refuses any change to it
_g("gen-taylor-sunline-kepler-frame-turn-sign", "generated/taylor_sunline.py",
   "taylor_sunline_kepler_z", "R44[0] = R41[0] + _c11*R42[0] + _c11*R43[0]",
   "R44[0] = R41[0] + _c11*R42[0] - _c11*R43[0]",
   "sign: the frame's turn -lambda' sin(phi) in theta' of the Kepler kernel (looped)",
   ["tests/test_taylor_sunline.py"])
_g("gen-taylor-sunline-kepler-frame-rate-sign", "generated/taylor_sunline.py",
   "from_plain_kepler", "out[3] = y[4]*_x0 + _x0*_x4 + _x1*_x2 + _x1*_x5",
   "out[3] = y[4]*_x0 - _x0*_x4 + _x1*_x2 + _x1*_x5",
   "sign: part of the frame's turn lambda' R e_Y in the Kepler kernels' start body rate",
   ["tests/test_taylor_sunline.py"])
T_FT = "tests/test_fields_taylor.py"
_d("taylor-fields-direction-norm-factor", "derive/taylor_fields.py",
   "nrm = sp.sqrt(qX ** 2 + qY ** 2 + qZ ** 2)", "nrm = sp.sqrt(qX ** 2 + qY ** 2 + 2 * qZ ** 2)",
   "factor: the norm of a field's interpolated direction in the fields' Taylor recurrences",
   [T_FT], "series_expressions")
_g("gen-fields-taylor-body-rate-sign", "generated/taylor_fields.py", "from_plain_body",
   "out[4] = -y[4]*_x1 + _x0*_x2", "out[4] = y[4]*_x1 + _x0*_x2",
   "sign: the theta' part of the body rate's y component (the fields' Taylor start state)",
   [T_FT])
_r("fields-taylor-cell-events-tau", "symtop_gen/models/fields_taylor.py",
   "tau = t - p[kb + 2]", "tau = (t - p[kb + 2]) * 1.001",
   "factor: the time in the cell at which the Taylor form's events read a field", [T_FT],
   "_scaled_events")
_r("fields-taylor-next-node", "symtop_gen/models/fields_taylor.py", "tn = t0 + (i + 1) * dt",
   "tn = t0 + (i + 2) * dt", "factor: the grid node no Taylor step under pressure fields passes",
   [T_FT], "_next_node")
_r("cell-polynomial-quadratic-sign", "symtop_gen/environment/noise.py",
   "out[2] = (3.0 * (p2 - p1) - 2.0 * m1 - m2) / (dt * dt)",
   "out[2] = (3.0 * (p2 - p1) - 2.0 * m1 + m2) / (dt * dt)",
   "sign: the s^2 coefficient of a Catmull-Rom cell polynomial", [T_FT], "cell_polynomial")
RSH = "symtop_gen/models/shape.py"
_r("shape-piece-linear-sign", RSH, "k = p[b + 1] + p[b + 2] * u", "k = p[b + 1] - p[b + 2] * u",
   "sign: the linear term of a piece's summed polynomial (the searching kernel)", [T_SH, T_SHS],
   "k_of_u_at")
_r("shape-piece-sqrt-drop", RSH, "k = p[o + 2] + p[o + 3] * u + p[o + 4] * math.sqrt(max(0.0, 1.0 - u * u))",
   "k = p[o + 2] + p[o + 3] * u", "drop: the cylinder faces' sqrt(1 - u^2) term of a piece",
   [T_SHS, T_SH], "k_piece")
_r("shape-exact-energy-sign", "symtop_gen/models/exact.py",
   "float(inv[1] + self.sc.potential(u, self.P))", "float(inv[1] - self.sc.potential(u, self.P))",
   "sign: a shape's exact-motion energy T + V -> T - V", ["tests/test_shape_exact.py"])
_r("shape-precession-factor", RD, "Pk = sc.k(sc._check_u(u, \"u (from theta, phi and p_hat)\"), P)",
   "Pk = 2 * sc.k(sc._check_u(u, \"u (from theta, phi and p_hat)\"), P)",
   "factor: the shape's torque in its eq. 57 precession rate", ["tests/test_shape_design.py"],
   "shape_precession_rate")
_r("shape-nulling-sign", RD, "np.arccos(np.clip(-sc.k_roots(), -1.0, 1.0))",
   "np.arccos(np.clip(sc.k_roots(), -1.0, 1.0))", "sign: cos xi = -u for the nulling Sun angles",
   ["tests/test_shape_design.py"], "nulling_sun_angles")
_r("shape-parameter-sense", RD, "    want = 2 * math.pi / T\n", "    want = -2 * math.pi / T\n",
   "sign: the signed period's sense (Omega_phi > 0 for T > 0) in the band-parameter inversion",
   ["tests/test_shape_design.py"], "shape_parameter_for")

MUTANTS = D + G + R

# ------------------------------------------------------------------------------- first tests
# The likely killer of each mutant as a test node (run first, alone: a killed mutant costs one
# test, not a file); the mutant's files above stay as the fallback before the rest.
R_ = "tests/test_references.py::"
N_TORQUE = R_ + "test_k1_u_plus_k0_against_torque_and_quadrature"
N_EULER = R_ + "test_accelerations_satisfy_eulers_equations_with_the_quadrature_torque"
N_INV = R_ + "test_invariants_of_the_other_formulations_against_rotation_matrices"
N_QUAT = R_ + "test_quaternion_module_against_scipy_rotation_and_eulers_equations"
N_G = R_ + "test_G_parts_and_nulling_residual_against_the_quadrature"
N_ATT = R_ + "test_attitude_error_against_rotation_matrices_and_differences"
N_SUNP = R_ + "test_sunline_pressure_is_inverse_square_of_the_distance"
N_ORBIT = "tests/test_sunline.py::test_orbit_state_against_kepler"
N_SHIFT = "tests/test_sunline.py::test_precession_period_shift_matches_expectation"
N_EXACT = "tests/test_exact.py::test_state_and_rates_between_turning_points"
N_E57 = "tests/test_exact.py::test_mean_rate_against_eq57"
N_SENS = "tests/test_exact.py::test_period_sensitivities_against_finite_differences"
N_DESIGN = "tests/test_exact.py::test_exact_design_figures"
N_ROMBERG = "tests/test_partly_lit.py::test_vs_romberg_quadrature"
N_TAYLOR = "tests/test_taylor.py::test_agrees_with_simulate_scaled"
N_SCALED = "tests/test_scaled.py::test_generated_rhs_is_the_plain_rhs_in_scaled_variables"
N_JAC = "tests/test_linear_response.py::test_emitted_jacobian_against_finite_differences"
FIRST = {
    "taylor-fields-direction-norm-factor": [T_FT + "::test_first_coefficients_are_the_fields_rhs"],
    "fields-taylor-next-node": [T_FT + "::test_stops_are_the_next_grid_node"],
    "gen-fields-taylor-body-rate-sign": [T_FT + "::test_first_coefficients_are_the_fields_rhs"],
    "fields-taylor-cell-events-tau": [T_FT + "::test_events_from_the_cell_are_the_fields_events"],
    "cell-polynomial-quadratic-sign": [T_FT + "::test_cell_polynomial_is_the_interpolant"],
    "shadow-tangent-point-heights-dropped": ["tests/test_shadowing.py::test_each_face_s_breakpoints_bound_pieces_of_one_arc_structure"],
    "shadow-table-map-exponent": ["tests/test_shadow_table.py::test_the_table_meets_the_direct_integral"],
    "shadow-table-upper-half-variable": ["tests/test_shadow_table.py::test_the_runtime_form_meets_each_piece_series"],
    "shadow-table-euler-form-factor": ["tests/test_shadow_table.py::test_a_shadowed_run_holds_its_integrals"],
    "shadow-s-breakpoints-skipped": ["tests/test_shadowing.py::test_the_direct_integral_is_continuous_where_light_first_enters_under_the_shield"],
    "shadow-direct-torque-to-k": ["tests/test_shadowing.py::test_direct_integral_equals_the_closed_forms_where_no_light_enters_the_hull"],
    "taylor-branch-near-threshold": [TT + "::test_a_nutation_turning_a_hair_short_of_a_piece_end_keeps_its_accuracy"],
    "table-taylor-cross-direction": [TT + "::test_a_nutation_across_cell_edges_in_taylor_against_its_exact_motion"],
    "table-taylor-upper-half-offset": [TT + "::test_the_table_kernel_is_the_fully_lit_kernel_with_the_tables_k"],
    "table-taylor-cell-offset": [TT + "::test_the_table_kernel_is_the_fully_lit_kernel_with_the_tables_k"],
    "table-taylor-end-margin-sign": [TT + "::test_taylor_with_partly_lit_stop_stops_just_before_the_end_of_a_table_piece"],
    "taylor-table-cell-offset-sign": [TT + "::test_the_table_kernel_is_the_fully_lit_kernel_with_the_tables_k"],
    "shape-taylor-coefficients-swap": ["tests/test_shape_taylor.py::test_a_sunshield_disk_in_taylor_against_its_exact_motion"],
    "shape-exact-piece-map-rate": ["tests/test_shape_exact.py::test_a_nutation_across_a_breakpoint_is_fames_crossing_solution"],
    "shape-parameter-sense": ["tests/test_shape_design.py::test_band_parameter_for_a_period_inverts_the_memo_geometry"],
    "sunline-pressure-exponent": [N_SUNP], "orbit-pressure-scale-exponent": [N_ORBIT],
    "orbit-true-anomaly-sign": [N_ORBIT], "orbit-lambda-rate-swap": [N_ORBIT],
    "diffuse-lambert-factor": [N_TORQUE], "torque-coefficient-k0-sign": [N_TORQUE],
    "precession-eq57-factor": [N_E57], "nulling-residual-exponent": [N_G],
    "sunline-precession-shift-sign": [N_SHIFT], "partly-lit-emit-top": [N_ROMBERG],
    "scaled-state-rate-sign": [N_SCALED], "general-body-fused-sign": [N_EULER],
    "quaternion-euler-psi-swap": [N_QUAT], "taylor-cos-recurrence-sign": [N_TAYLOR],
    "taylor-sqrt-recurrence-sign": ["tests/test_taylor_partly_lit.py::test_new_recurrences_match_mpmath"],
    "gen-taylor-partly-lit-asin-factor": ["tests/test_taylor_partly_lit.py::test_agrees_with_exact_solution"],
    "taylor-unrolled-cos-sign": [N_TAYLOR, "tests/test_taylor.py::test_unrolled_kernels_are_the_looped_ones"],
    "dop853-error-norm-factor": ["tests/test_integrator.py::test_harmonic_oscillator_matches_scipy_and_exact"],
    "exact-quartic-energy-factor": [N_EXACT], "exact-potential-factor": [N_EXACT],
    "linear-response-error-swap": [N_ATT], "linear-response-jacobian-swap": [N_JAC],
    "gen-body-direction-sign": [R_ + "test_euler_matrix_is_scipy_rotation"],
    "gen-torque-cone-sign": [N_TORQUE], "gen-torque-top-factor": [N_TORQUE],
    "gen-torque-total-drop": [N_TORQUE], "gen-k0-sign": [N_TORQUE], "gen-k1-factor": [N_TORQUE],
    "gen-G-parts-top-sign": [N_G],
    "gen-validity-margins-z-sign": [R_ + "test_validity_margins_against_the_surface_normals"], "gen-nulling-derivative-sign": [N_G],
    "gen-rhs-theta-torque-sign": [N_EULER], "gen-rhs-k0-drop": [N_EULER],
    "gen-rhs-psi-sign": [N_EULER], "gen-rhs-z-inertia-swap": [N_EULER], "gen-rhs-z-k0-sign": [N_EULER],
    "gen-accel-symtop-sign": [N_EULER], "gen-invariants-energy-factor": [N_EULER],
    "gen-precession-factor": [N_E57],
    "gen-quartic-a0-factor": [N_EXACT], "gen-quartic-a2-factor": [N_EXACT],
    "gen-energy-potential-sign": [N_EXACT], "gen-potential-swap": [N_EXACT],
    "gen-k-gradient-factor": [N_SENS],
    "gen-general-accel-sign": [R_ + "test_accelerations_for_an_arbitrary_torque_with_an_axial_part[asymmetric]"], "gen-general-rhs-drop": [N_EULER],
    "gen-general-invariants-swap": [N_INV],
    "gen-quat-kinematics-sign": [N_QUAT], "gen-quat-euler-eq-swap": [N_QUAT],
    "gen-quat-body-direction-factor": [N_QUAT], "gen-quat-to-euler-swap": [N_QUAT],
    "gen-rates-to-omega-sign": [N_QUAT], "gen-omega-to-rates-sign": ["tests/test_quaternion.py"],
    "gen-invariants-quat-factor": [N_INV],
    "gen-jacobian-entry-factor": [R_ + "test_whole_jacobians_against_central_differences"], "gen-attitude-jacobian-factor": [N_ATT],
    "gen-partial-lit-fraction-factor": [N_ROMBERG], "gen-partial-rhs-theta-sign": ["tests/test_partly_lit.py"],
    "instrument-emit-nutation": [R_ + "test_nutation_rate_is_the_coning_rate_of_the_axis_about_L"],
    "gen-scaled-rhs-sign": [N_SCALED], "gen-sunline-pressure-drop": [N_SUNP],
    "gen-orbit-scale-exponent": [N_ORBIT], "gen-sunline-invariants-factor": [N_INV],
    "gen-sunline-precession-shift-factor": [N_SHIFT],
    "gen-sunline-accel-rate-sign": ["tests/test_sunline.py::test_torque_free_momentum_fixed_inertially"],
    "gen-taylor-z-constant-factor": [N_TAYLOR],
    "gen-dop853-weight-factor": ["tests/test_dynamics.py::test_compiled_agrees_with_scipy"],
    "gen-dop853-7-weight-factor": ["tests/test_quaternion.py::test_quaternion_agrees_with_euler_fame"],
    "exact-theta-rate-sign": [N_EXACT], "exact-one-root-factor": [N_EXACT],
    "exact-one-root-rate-drop": [N_EXACT], "exact-three-root-swap": [N_EXACT],
    "exact-sin2-sign": [N_EXACT], "exact-psi-rate-sign": [N_EXACT],
    "exact-landen-sign": ["tests/test_exact.py::test_jacobi_against_mpmath"],
    "exact-carlson-rj-factor": ["tests/test_exact.py::test_carlson_rj_to_round_off"],
    "partly-lit-potential-jacobian": [R_ + "test_partly_lit_potential_is_minus_the_integral_of_the_torque"],
    "partly-lit-potential-substitution": [R_ + "test_partly_lit_potential_is_minus_the_integral_of_the_torque"],
    "partly-lit-potential-sign": [R_ + "test_partly_lit_potential_is_minus_the_integral_of_the_torque"],
    "design-sensitivity-index": [N_SENS], "design-sensitivity-inertia-step": [N_SENS],
    "design-tolerance-rss": [N_SENS], "design-cone-angle-period": [N_DESIGN],
    "band-lit-arc-sign": ["tests/test_shapes.py::test_fame_from_bands_equals_st_fame"],
}
from dataclasses import replace as _replace  # noqa: E402

MUTANTS = [_replace(m, first=tuple(FIRST.get(m.id, ())) + tuple(m.first)) for m in MUTANTS]
