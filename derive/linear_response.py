"""Variational equations of the fused right-hand side, and the attitude error (beyond the memo).

The memo's section 6 (solar wind plus radiation, with fluctuations) asks how fluctuations of
the pressure P and of its direction p_hat move the attitude.  To first order that is the
linearisation of the fused right-hand side f(y; p) of memo eqs. (18), (51)-(54)
(``derive.codegen.fused_accelerations``, psi = 0 exactly):

    d(dy)/dt = J(y; p) dy + B(y; p) dp,
    J = df/dy (6 x 6),   B = df/d(P, p_X, p_Y, p_Z, k1, k0) (6 x 6).

Everything here is derived from the same expressions the generated ``rhs_symtop`` is emitted
from (one differentiation, no hand formulas).  Proved below (rows of `make check`):

* J has zero columns for phi and psi wherever p_X = p_Y = 0 (p_hat along the reference Z axis,
  the Sun line): f is psi-free everywhere, and phi enters only through p_hat's node-frame
  components (p_X cos phi + p_Y sin phi, -p_X sin phi + p_Y cos phi, p_Z).  So about the steady
  precession with p_hat along Z (phi = Omega t, psi = w t, theta, rates constant) J and
  dB/dP are constant: the linearised system is *time-invariant* in dy.
* The direction sensitivities rotate with the node: with p_hat along Z,
  df/dp_X (phi) = cos(phi) df/dp_X (0) - sin(phi) df/dp_Y (0),
  df/dp_Y (phi) = sin(phi) df/dp_X (0) + cos(phi) df/dp_Y (0),
  i.e. the system is time-invariant for direction fluctuations taken in the precessing node
  frame, dp_n = R_z(phi(t)) dp_ref.

Attitude error (instrument frame).  The perturbed body attitude R' = R(phi', theta', psi') and
the reference R = R(phi, theta, psi) (memo eq. 10, ref -> body) differ by the small rotation
D = R'^T R (perturbed body axes = D x reference body axes, reference-frame components).  Its
rotation vector, taken in the reference's *node frame* N = R_x(theta) R_z(phi) (whose z axis is
the spin axis, x the line of nodes), is

    eps = vee((D_n - D_n^T) / 2),   D_n = N D N^T      (|eps| sin-exact: O(|eps|^3) relative).

eps_3 is the rotation about the spin axis: the *along-scan* attitude error of any viewport in
the scan plane (a viewport v moves by eps x v, whose component along the scan direction
z x v is eps . z).  (eps_1, eps_2) is the spin axis' displacement, rad (about the line of nodes
and about the node-frame y axis).  Linearised: eps = C (dphi, dtheta, dpsi) with
C = (d theta, sin(theta) d phi, d psi + cos(theta) d phi) up to the signs proved below.
"""
from functools import lru_cache

import sympy as sp

from symtop_gen.derive import symbols as S
from symtop_gen.derive.codegen import PARAMS, STATE, KC0, KC1

#: the perturbed Euler angles of the attitude error
phi_p, theta_p, psi_p = sp.symbols("phi_p theta_p psi_p", real=True)
ANGLES_P = (phi_p, theta_p, psi_p)
SENS = (S.P, S.p_X, S.p_Y, S.p_Z, KC1, KC0)
SENS_NAMES = ("P", "p_X", "p_Y", "p_Z", "k1", "k0")


@lru_cache(maxsize=None)
def fused_rhs():
    """f(y; p): the fused right-hand side of memo eqs. (18), (51)-(54) (derive.codegen)."""
    from symtop_gen.derive.codegen import fused_accelerations
    return sp.Matrix(list(S.RATES) + list(fused_accelerations()))


@lru_cache(maxsize=None)
def jacobian_state():
    """J = df/dy (6 x 6), y = (phi, theta, psi, phi', theta', psi')."""
    return fused_rhs().jacobian(list(STATE))


@lru_cache(maxsize=None)
def jacobian_params():
    """B = df/d(P, p_X, p_Y, p_Z, k1, k0) (6 x 6)."""
    return fused_rhs().jacobian(list(SENS))


def _node_frame():
    from symtop_gen.derive.rotations import R_x, R_z
    return R_x(S.theta) * R_z(S.phi)


@lru_cache(maxsize=None)
def attitude_error():
    """eps (3): the small rotation from the reference attitude (phi, theta, psi) to the perturbed
    one (phi_p, theta_p, psi_p), in the reference's node frame (module docstring)."""
    from symtop_gen.derive.rotations import R_euler
    R = R_euler(S.phi, S.theta, S.psi)
    Rp = R_euler(phi_p, theta_p, psi_p)
    N = _node_frame()
    Dn = N * Rp.T * R * N.T
    A = (Dn - Dn.T) / 2
    return sp.Matrix([A[2, 1], A[0, 2], A[1, 0]])


@lru_cache(maxsize=None)
def attitude_error_linear():
    """C = d eps / d(phi_p, theta_p, psi_p) at the reference (3 x 3), simplified."""
    e = attitude_error()
    at = dict(zip(ANGLES_P, S.ANGLES))
    return e.jacobian(list(ANGLES_P)).subs(at).applyfunc(
        lambda x: sp.simplify(sp.expand_trig(x)))


def lti_residuals():
    """What must vanish for the linearisation about p_hat along Z to be time-invariant:
    dJ/dphi, dJ/dpsi, d(df/dP)/dphi at p_X = p_Y = 0, and the node rotation of the direction
    sensitivities."""
    z = {S.p_X: 0, S.p_Y: 0}
    J = jacobian_state().subs(z)
    B = jacobian_params()
    BP = B[:, 0].subs(z)
    BX, BY = B[:, 1].subs(z), B[:, 2].subs(z)
    BX0, BY0 = BX.subs(S.phi, 0), BY.subs(S.phi, 0)
    c, s = sp.cos(S.phi), sp.sin(S.phi)
    return {"dJ/dphi": list(J.diff(S.phi)), "dJ/dpsi": list(jacobian_state().diff(S.psi)),
            "d(df/dP)/dphi": list(BP.diff(S.phi)),
            "df/dp_X rotates with the node": list(BX - (c * BX0 - s * BY0)),
            "df/dp_Y rotates with the node": list(BY - (s * BX0 + c * BY0))}


def check_rows():
    """`make check`: the linearisation about p_hat along Z is time-invariant (node frame), and
    the attitude error's linear part is (d theta, sin(theta) d phi, d psi + cos(theta) d phi)."""
    from symtop_gen.derive.verify import Row, trig_poly_zero
    rows = []
    for name, res in lti_residuals().items():
        proved = [trig_poly_zero(sp.together(r)) for r in res]
        ok = all(p is True for p in proved)
        rows.append(Row("sect. 6", f"linear response: {name} = 0 for p_hat along Z",
                        "agrees" if ok else "erratum",
                        "exact (mod sin^2 + cos^2 = 1)" if ok else f"not proved: {proved}"))
    C = attitude_error_linear()
    want = sp.Matrix([[0, 1, 0], [sp.sin(S.theta), 0, 0], [sp.cos(S.theta), 0, 1]])
    d = (C - want).applyfunc(sp.simplify)
    ok = d == sp.zeros(3, 3)
    rows.append(Row("sect. 6", "attitude error, linear: (d theta, sin(theta) d phi, "
                    "d psi + cos(theta) d phi) in the node frame", "agrees" if ok else "erratum",
                    "exact" if ok else f"C = {C}"))
    return rows


def module_linear_response():
    from symtop_gen.codegen.emitter import Function
    from symtop_gen.derive.codegen import _src
    J = jacobian_state()
    B = jacobian_params()
    zero = {S.p_X: 0, S.p_Y: 0}
    fns = [
        Function("jacobian_symtop", "memo eqs. (18), (51)-(54), linearised: out = df/dy "
                 "(6 x 6, row-major) of rhs_symtop's f(y; p), y = STATE, p = PARAMS (sect. 6).",
                 [("y", STATE), ("p", PARAMS)], list(J)),
        Function("jacobian_symtop_z", "jacobian_symtop for p_hat along the reference Z axis "
                 "(p_X = p_Y = 0 substituted): independent of phi and psi (sect. 6).",
                 [("y", STATE), ("p", PARAMS)], list(J.subs(zero))),
        Function("sensitivity_symtop", "memo eqs. (18), (51)-(54), linearised: out = "
                 "df/d(P, p_X, p_Y, p_Z, k1, k0) (6 x 6, row-major; column j = parameter j) of "
                 "rhs_symtop's f(y; p) (sect. 6).", [("y", STATE), ("p", PARAMS)], list(B)),
        Function("attitude_error", "Small rotation (rad) from the reference attitude `angles` "
                 "to the perturbed `angles_p` (memo eq. 10), in the reference node frame: "
                 "out = (about the line of nodes, about node y, about the spin axis = "
                 "along-scan); sin-exact vee of the skew part (sect. 6).",
                 [("angles", S.ANGLES), ("angles_p", ANGLES_P)], list(attitude_error())),
        Function("attitude_error_jacobian", "d attitude_error / d angles_p at angles_p = "
                 "angles (3 x 3, row-major): the output matrix of the linear response "
                 "(sect. 6).", [("angles", S.ANGLES)], list(attitude_error_linear())),
    ]
    return ("Variational equations of the fused right-hand side and the attitude error "
            "(beyond the memo: section 6, linear response).", fns,
            _src("rotations", "kinematics", "rigid_body", "cone_geometry", "surface_force",
                 "cone_torque", "flattop_torque", "codegen", "verify", "linear_response"),
            {"SENSITIVITY_PARAMS": SENS_NAMES})
