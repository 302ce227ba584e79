"""Independent references for the emitted formulas, and the table that names one per module.

Every test here checks generated code or the runtime against something not built from derive/:
a surface-force quadrature written below from the memo's physics, Kepler's equation solved by
SciPy, a closed form of the literature.  symtop_gen/verify/references.py maps each generated
module to its references (printed by `make check`); the last tests hold that table to the
registry and to the test files.
"""
import ast
import math
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import brentq

import symtop_gen as st
from symtop_gen.generated import shield_torque as GS
from symtop_gen.generated import sunline as GL
from symtop_gen.generated.constants import RADIATION_PRESSURE_1AU as P1
from symtop_gen.generated.constants import SIDEREAL_YEAR

ROOT = Path(__file__).resolve().parent.parent
W = 2 * math.pi / st.FAME_SPIN_PERIOD
E_EARTH = 0.0167
N_ORB = 2 * math.pi / SIDEREAL_YEAR


# ------------------------------------------------------------------ surface-force quadrature
def surface_torque(sc, pb, P, n_r=12, n_g=192, surfaces=("cone", "top")):
    """Torque (body frame, N m) of pressure P flowing along the body-frame unit vector pb on the
    shield (a cone frustum from radius a at height h outwards to radius b, half-opening alpha)
    and its flat top (a disk of radius a at height h), by quadrature of r x dF.

    Written from the physics, not from derive/: a point of the surface r(R, gamma), its
    tangents by complex-step differentiation, the normal N = dr/dR x dr/dgamma / |..| (the Sun side, +z),
    dS = |dr/dR x dr/dgamma| dR dgamma.  An element is lit where pb . N < 0; it intercepts
    P cos(chi) dS of momentum along pb (cos(chi) = -pb . N), mirrors the fraction A (outgoing
    along pb - 2 (pb . N) N), re-emits the fraction D by Lambert's law (mean momentum 2/3 of
    the flux, along +N) and absorbs the rest: dF = P cos(chi) dS (pb - A (pb - 2 (pb.N) N)
    - (2/3) D N).  Gauss-Legendre in R, the periodic trapezoid rule in gamma."""
    pb = np.asarray(pb, float)
    xg, wg = np.polynomial.legendre.leggauss(n_r)
    gam = np.linspace(0.0, 2 * np.pi, n_g, endpoint=False)
    dg = 2 * np.pi / n_g
    cot = math.cos(sc.alpha) / math.sin(sc.alpha)

    def cone(R, g):
        return np.stack([R * np.cos(g), R * np.sin(g), sc.h - (R - sc.a) * cot + 0 * g], -1)

    def disk(R, g):
        return np.stack([R * np.cos(g), R * np.sin(g), sc.h + 0 * R * g], -1)

    K = np.zeros(3)
    for name, surf, r0, r1, A, Dl in (("cone", cone, sc.a, sc.b, sc.albedo_cone, sc.diffuse_cone),
                                      ("top", disk, 0.0, sc.a, sc.albedo_top, sc.diffuse_top)):
        if name not in surfaces:
            continue
        R = 0.5 * (r1 - r0) * xg + 0.5 * (r1 + r0)
        wR = 0.5 * (r1 - r0) * wg
        RR, GG = np.meshgrid(R, gam, indexing="ij")
        d = 1e-30                                         # complex-step derivatives
        tR = surf(RR + 1j * d, GG).imag / d
        tG = surf(RR, GG + 1j * d).imag / d
        cr = np.cross(tR, tG)
        dS = np.linalg.norm(cr, axis=-1)
        N = cr / dS[..., None]
        assert np.all(N[..., 2] > 0)                      # the Sun side faces body +z
        pn = N @ pb
        cos_chi = np.where(pn < 0, -pn, 0.0)              # lit where pb . N < 0
        refl = pb - 2 * pn[..., None] * N
        dF = (P * cos_chi * dS)[..., None] * (pb - A * refl - (2.0 / 3.0) * Dl * N)
        w = (wR[:, None] * dg) * np.ones_like(GG)
        K += np.einsum("ij,ijk->k", w, np.cross(surf(RR, GG), dF))
    return K


def random_optics_case(rng):
    """A random spacecraft with every optics option on (specular and diffuse, cone and top),
    random angles and p_hat with the shield and top fully lit (margins > 0.05)."""
    while True:
        a = rng.uniform(0.3, 1.2)
        Ac, At = rng.uniform(0.05, 0.6, 2)
        sc = st.Spacecraft(a=a, b=a + rng.uniform(0.3, 1.8), h=rng.uniform(-0.4, 1.2),
                           alpha=rng.uniform(0.5, 1.5), albedo_cone=Ac, albedo_top=At,
                           diffuse_cone=rng.uniform(0.05, 0.35), diffuse_top=rng.uniform(0.05, 0.35),
                           I_xy=(ixy := rng.uniform(60, 250)), I_z=rng.uniform(0.3, 1.8) * ixy)
        ang = rng.uniform(0.1, 3.0, 3)
        v = rng.normal(size=3)
        p = v / np.linalg.norm(v)
        pb = st.body_direction(*ang, p)
        m = np.empty(2)
        GS.lit_margins(pb, sc.geom, m)
        if m[0] > 0.05 and m[1] > 0.05:
            return sc, ang, p, pb


def test_quadrature_is_converged():
    """The quadrature's own error: doubling both grids changes it by 3.8e-15 relative at most
    (measured; limit 1e-13, margin 26x)."""
    rng = np.random.default_rng(21)
    for _ in range(5):
        sc, ang, p, pb = random_optics_case(rng)
        k1 = surface_torque(sc, pb, P1)
        k2 = surface_torque(sc, pb, P1, n_r=24, n_g=384)
        assert np.linalg.norm(k1 - k2) <= 1e-13 * np.linalg.norm(k2)


def test_k1_u_plus_k0_against_torque_and_quadrature():
    """The fully lit torque every propagator, the exact solution and the energy share,
    K = P (k1 u + k0)(z_hat x p_body), u = p_body,z (generated torque_coefficients), against
    st.torque (generated torque_total) and against the surface quadrature above, with specular
    and diffuse reflection on the cone and the top.  Measured over the 40 cases: generated vs
    quadrature 2.7e-14 relative at worst (limit 3e-13, margin 11x); k1 u + k0 vs st.torque
    2.2e-15 (limit 5e-14, margin 22x).  k0 is at least 1.9 % of k1 u + k0 in every case, so a
    1 % error in k0 alone moves K by >= 1.9e-4 relative, 600x the limit."""
    rng = np.random.default_rng(17)
    k = np.empty(2)
    worst_q = worst_t = 0.0
    min_k0_share = math.inf
    for _ in range(40):
        sc, ang, p, pb = random_optics_case(rng)
        GS.torque_coefficients(sc.geom, k)
        zxp = np.array([-pb[1], pb[0], 0.0])
        K_fused = P1 * (k[0] * pb[2] + k[1]) * zxp
        K_gen = st.torque(sc, *ang, p, P1)
        K_quad = surface_torque(sc, pb, P1)
        scale = np.linalg.norm(K_quad)
        worst_q = max(worst_q, np.linalg.norm(K_fused - K_quad) / scale,
                      np.linalg.norm(K_gen - K_quad) / scale)
        worst_t = max(worst_t, np.linalg.norm(K_fused - K_gen) / scale)
        min_k0_share = min(min_k0_share, abs(k[1]) / abs(k[0] * pb[2] + k[1]))
    assert worst_q < 3e-13, worst_q
    assert worst_t < 5e-14, worst_t
    assert min_k0_share > 1e-2                 # k0 is a visible part of every case


def test_k0_is_the_diffuse_cone_term_of_the_quadrature():
    """k0 alone: the quadrature's torque coefficient k = K_y / (z_hat x p_body)_y, and its
    change when D_C goes from 0.2 to 0, against the generated k1 u + k0 and its change: all of
    the change is in k0 (diffuse reflection is k0's only source).  Measured 2.9e-15 and 5.6e-15
    relative (limits 1e-13, margins 34x and 18x)."""
    sc = st.FAME.replace(diffuse_cone=0.2, diffuse_top=0.1, albedo_cone=0.3, albedo_top=0.2)
    pb = np.array([math.sin(0.4), 0.0, -math.cos(0.4)])
    zxp = np.array([-pb[1], pb[0], 0.0])
    k = np.empty(2)
    GS.torque_coefficients(sc.geom, k)
    kq = surface_torque(sc, pb, 1.0)[1] / zxp[1]
    assert kq == pytest.approx(k[0] * pb[2] + k[1], rel=1e-13)
    s0 = sc.replace(diffuse_cone=0.0)
    k00 = np.empty(2)
    GS.torque_coefficients(s0.geom, k00)
    dq = (kq - surface_torque(s0, pb, 1.0)[1] / zxp[1])
    dg = (k[0] - k00[0]) * pb[2] + (k[1] - k00[1])
    assert dq == pytest.approx(dg, rel=1e-13)
    assert k[0] == k00[0] and abs(k[1] - k00[1]) == pytest.approx(abs(dg), rel=1e-15)


def test_G_parts_and_nulling_residual_against_the_quadrature():
    """memo eq. (54): the specular torque scalar of each surface is k = I_xy G g0, g0 = -p_z, so
    G_C and G_T (generated G_parts) are the quadrature's cone and top torques divided by
    I_xy (-p_z) (z_hat x p_body); eq. (61)'s residual is G I_xy sin(alpha) / (pi P) and its
    derivative is the central difference of the residual in alpha.  Measured 3.7e-15, 6.7e-16
    and 5.2e-11 relative (limits 1e-13, 1e-13, 1e-9: margins 27x, 150x, 19x)."""
    from symtop_gen.generated import precession as GP
    rng = np.random.default_rng(31)
    G = np.empty(2)
    res, res_p, res_m = np.empty(2), np.empty(2), np.empty(2)
    for _ in range(6):
        sc, ang, p, pb = random_optics_case(rng)
        sc = sc.replace(diffuse_cone=0.0, diffuse_top=0.0)
        GS.G_parts(sc.geom, sc.inertia, P1, G)
        zxp_y = pb[0]
        for i, part in enumerate(("cone", "top")):
            kq = surface_torque(sc, pb, P1, surfaces=(part,))[1] / zxp_y
            assert G[i] == pytest.approx(kq / (sc.I_xy * -pb[2]), rel=1e-13), part
        geom = sc.geom[:6]
        GP.nulling_residual(sc.alpha, geom, res)
        assert res[0] == pytest.approx(G.sum() * sc.I_xy * math.sin(sc.alpha) / (math.pi * P1),
                                       rel=1e-13)
        h = 1e-5
        GP.nulling_residual(sc.alpha + h, geom, res_p)
        GP.nulling_residual(sc.alpha - h, geom, res_m)
        fd = (res_p[0] - res_m[0]) / (2 * h)
        assert res[1] == pytest.approx(fd, rel=1e-9)


# ------------------------------------------------------------------ Kepler orbit and pressure
def kepler(t, M0=0.0, e=E_EARTH):
    """(E, r/a, true anomaly) at t from Kepler's equation solved by SciPy's brentq."""
    M = N_ORB * t + M0
    E = brentq(lambda x: x - e * math.sin(x) - M, M - 1.0, M + 1.0, xtol=1e-15)
    nu = 2 * math.atan2(math.sqrt(1 + e) * math.sin(E / 2), math.sqrt(1 - e) * math.cos(E / 2))
    return E, 1 - e * math.cos(E), nu


def _sunline_params(sc, p_hat, P, e, M0):
    k = np.empty(2)
    GS.torque_coefficients(sc.geom, k)
    vals = dict(I_xy=sc.I_xy, I_z=sc.I_z, p_X=p_hat[0], p_Y=p_hat[1], p_Z=p_hat[2], P=P,
                k1=k[0], k0=k[1], n_orb=N_ORB, e_orb=e, M_0=M0)
    return np.array([vals[n] for n in GL.SUNLINE_PARAMS])


@pytest.mark.parametrize("where, t, r_au", [
    ("perihelion", 0.0, 1 - E_EARTH), ("aphelion", SIDEREAL_YEAR / 2, 1 + E_EARTH),
    ("between", 0.23 * SIDEREAL_YEAR, None)])
def test_sunline_pressure_is_inverse_square_of_the_distance(where, t, r_au):
    """The torque part of the generated Sun-line right-hand side (rhs at P minus rhs at P = 0)
    is (1 AU/r)^2 times that of the torque at 1 AU, st.torque, put through the same
    accelerations: the scale (1 AU/r)^2 = 1/(1 -+ e)^2 at perihelion / aphelion (closed form),
    and from Kepler's equation solved by SciPy between.  Signed and sized: the ratio is 1.0343
    at perihelion, 0.9674 at aphelion; measured agreement 8.9e-16 (limit 2e-14, margin 22x),
    while (r/1 AU)^2 would be off by 6.7 %."""
    sc = st.FAME.replace(diffuse_cone=0.1, diffuse_top=0.05)
    p_hat = np.array([0.3, -0.2, -math.sqrt(1 - 0.13)])      # every acceleration feels it
    if r_au is None:
        r_au = kepler(t)[1]
    y = np.array([0.4, 0.6, 1.1, 2e-6, -3e-6, W])
    out_p, out_0 = np.empty(6), np.empty(6)
    GL.rhs_symtop_sunline(t, y, _sunline_params(sc, p_hat, P1, E_EARTH, 0.0), out_p)
    GL.rhs_symtop_sunline(t, y, _sunline_params(sc, p_hat, 0.0, E_EARTH, 0.0), out_0)
    K = st.torque(sc, *y[:3], p_hat, P1)
    a_k, a_0 = np.empty(3), np.empty(3)
    lam = np.array([1e-7, 1e-15])                 # the torque part does not depend on lambda'
    GL.accel_symtop_sunline(y, K, sc.inertia, lam, a_k)
    GL.accel_symtop_sunline(y, np.zeros(3), sc.inertia, lam, a_0)
    ratio = (out_p[3:] - out_0[3:]) / (a_k - a_0)
    assert np.all(np.abs(ratio - 1 / r_au ** 2) < 2e-14), (where, ratio, 1 / r_au ** 2)


@pytest.mark.parametrize("where, M0", [("perihelion", 0.0), ("aphelion", math.pi)])
def test_sunline_precession_modulation_follows_the_orbit(where, M0):
    """The annual modulation of the precession on Earth's orbit against its closed form.  In the
    Sun-line frame the slow motion of the axis is set by Omega_p (proportional to the pressure,
    P (1 AU/r)^2) and the frame rate lambda' = n sqrt(1 - e^2) (a/r)^2 (Kepler's second law):
    both carry (a/r)^2, so the Kepler motion is the circular-orbit motion run on the clock
    tau(t) = int (a/r)^2 dt = (nu(t) - nu(0)) / (n sqrt(1 - e^2)), nu the true anomaly (from
    SciPy's Kepler solution).  Over 10 days from perihelion phi runs 0.204 rad ahead of the
    circular orbit's (0.196 rad behind from aphelion); the Kepler run matches the circular run
    at tau(t) to 2.1e-3 rad (the sqrt(1 - e^2) and nutation-phase terms; limit 5e-3, margin
    2.4x), while a pressure without (1 AU/r)^2 is off by 0.2 rad and (r/1 AU)^2 by 0.4 rad."""
    sc, p = st.FAME, [0.0, 0.0, -1.0]
    y0 = np.array([0.0, st.FAME_SUN_ANGLE, 0.0, 0.0, 0.0, W])
    T = 10 * 86400.0
    t = np.linspace(0.0, T, 11)
    nu0 = kepler(0.0, M0)[2]
    tau = np.array([((kepler(x, M0)[2] - nu0 + math.pi) % (2 * math.pi) - math.pi)
                    / (N_ORB * math.sqrt(1 - E_EARTH ** 2)) for x in t])
    rk = st.simulate(sc, y0, T, st.SunLine(p, P1, orbit="kepler", eccentricity=E_EARTH,
                                           mean_anomaly0=M0), t_eval=t)
    rc = st.simulate(sc, y0, tau[-1], st.SunLine(p, P1, orbit="circular"), t_eval=tau)
    rc_t = st.simulate(sc, y0, T, st.SunLine(p, P1, orbit="circular"), t_eval=t)
    assert rk.status == 0 and rc.status == 0 and rc_t.status == 0
    ahead = rk.y[0, -1] - rc_t.y[0, -1]
    expect = rc.y[0, -1] - rc_t.y[0, -1]
    assert (ahead > 0.15) if M0 == 0.0 else (ahead < -0.15), ahead          # signed
    assert abs(ahead - expect) < 5e-3, (ahead, expect)                      # sized
    assert np.max(np.abs(rk.y[0] - rc.y[0])) < 5e-3


# ------------------------------------------------------------------ the reference table
def _test_names(path):
    tree = ast.parse(path.read_text())
    return {n.name for n in ast.walk(tree) if isinstance(n, ast.FunctionDef)
            and n.name.startswith("test_")}


def test_every_generated_module_has_an_independent_reference():
    from symtop_gen.derive.registry import GENERATED
    from symtop_gen.verify.references import REFERENCES
    assert set(REFERENCES) == set(GENERATED)
    for module, refs in REFERENCES.items():
        assert refs, module
        for reference, node in refs:
            assert reference, module
            file, _, name = node.partition("::")
            path = ROOT / file
            assert path.exists(), (module, node)
            assert name.split("[")[0] in _test_names(path), (module, node)


# ------------------------------------------------------------------ Euler's equations
def _Rz(a):          # passive (frame) rotations; complex angles for complex-step derivatives
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, s, 0 * c], [-s, c, 0 * c], [0 * c, 0 * c, 1 + 0 * c]])


def _Rx(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[1 + 0 * c, 0 * c, 0 * c], [0 * c, c, s], [0 * c, -s, c]])


def euler_matrix(ang):
    """ref -> body, R = Rz(psi) Rx(theta) Rz(phi) (the convention), from elementary rotations."""
    return _Rz(ang[2]) @ _Rx(ang[1]) @ _Rz(ang[0])


def body_rate(ang, rates, acc, t, h=1e-30):
    """Body angular velocity at time t along angles(t) = ang + rates t + acc t^2/2: [w]x =
    -R' R^T (v_body = R v_ref), R' by a complex step."""
    a = np.asarray(ang) + np.asarray(rates) * t + 0.5 * np.asarray(acc) * t * t
    da = np.asarray(rates) + np.asarray(acc) * t
    R = euler_matrix(a)
    Rd = euler_matrix(a + 1j * h * da).imag / h
    Wx = -Rd @ R.T
    return np.array([Wx[2, 1], Wx[0, 2], Wx[1, 0]])


def test_euler_matrix_is_scipy_rotation():
    """The convention of the helpers against SciPy: the passive Rz(psi) Rx(theta) Rz(phi) is the
    transpose of the active intrinsic 'ZXZ' rotation by (phi, theta, psi); and the generated
    body_direction is that matrix times p_ref (measured 1.1e-16; limit 1e-14)."""
    from scipy.spatial.transform import Rotation
    rng = np.random.default_rng(8)
    out = np.empty(3)
    for _ in range(20):
        ang = rng.uniform(-3, 3, 3)
        M = Rotation.from_euler("ZXZ", ang).as_matrix().T
        assert np.max(np.abs(M - euler_matrix(ang))) < 1e-15
        p = rng.normal(size=3)
        p /= np.linalg.norm(p)
        GS.body_direction(ang, p, out)
        assert np.max(np.abs(out - M @ p)) < 1e-14


@pytest.mark.parametrize("body", ["symmetric", "symmetric, p_hat along Z", "asymmetric"])
def test_accelerations_satisfy_eulers_equations_with_the_quadrature_torque(body):
    """The generated equations of motion (rhs_symtop, rhs_symtop_z, rhs_general; accel_symtop
    given the quadrature's torque: the same accelerations to 1e-11) against
    Euler's equations I w' + w x (I w) = K, with w from the rotation matrices above (not from
    memo eq. 14) and K from the surface quadrature (not from memo eq. 47), every optics option
    on; T = w.I w/2 and |L| = |I w| against the generated invariants.  Measured residual
    1.5e-11 of |K| at worst (limit 1e-10, margin 6.7x; the finite-difference step for w' sets
    it); a wrong sign or factor in any torque or gyroscopic term is of order 1."""
    from symtop_gen.generated import general_body as GGB
    from symtop_gen.generated import invariants as GI
    from symtop_gen.generated import symtop_rhs as GR
    rng = np.random.default_rng({"symmetric": 3, "symmetric, p_hat along Z": 4, "asymmetric": 5}[body])
    k = np.empty(2)
    worst = 0.0
    for _ in range(8):
        sc, ang, p, pb = random_optics_case(rng)
        if body == "symmetric, p_hat along Z":
            p = np.array([0.0, 0.0, -1.0])
            ang[1] = rng.uniform(0.1, sc.alpha - 0.05)
            pb = st.body_direction(*ang, p)
        GS.torque_coefficients(sc.geom, k)
        P = 10 * P1
        rates = rng.normal(scale=1e-4, size=3)      # gyroscopic terms ~ 1e-3 of K: no cancellation
        y = np.concatenate([ang, rates])
        f = np.empty(6)
        if body == "asymmetric":
            I = np.array([sc.I_xy * 0.8, sc.I_xy * 1.1, sc.I_z])
            GGB.rhs_general(0.0, y, np.concatenate([I, p, [P, k[0], k[1]]]), f)
        else:
            I = np.array([sc.I_xy, sc.I_xy, sc.I_z])
            fn = GR.rhs_symtop_z if body.endswith("Z") else GR.rhs_symtop
            fn(0.0, y, np.concatenate([[sc.I_xy, sc.I_z], p, [P, k[0], k[1]]]), f)
        assert np.all(f[:3] == rates)
        acc = f[3:]
        hs = 0.2                                  # w' by the fourth-order central difference
        w = body_rate(ang, rates, acc, 0.0)
        wd = (8 * (body_rate(ang, rates, acc, hs) - body_rate(ang, rates, acc, -hs))
              - (body_rate(ang, rates, acc, 2 * hs) - body_rate(ang, rates, acc, -2 * hs))) / (12 * hs)
        K_euler = I * wd + np.cross(w, I * w)
        K_quad = surface_torque(sc, pb, P)
        worst = max(worst, np.linalg.norm(K_euler - K_quad) / np.linalg.norm(K_quad))
        if body == "asymmetric":
            # accel_general with the quadrature's torque: the same accelerations
            acc_g = np.empty(3)
            GGB.accel_general(y, K_quad, I, acc_g)
            assert np.max(np.abs(acc_g - acc)) < 1e-11 * np.max(np.abs(acc))
        if body != "asymmetric":
            # accel_symtop with the quadrature's torque: the same accelerations
            acc_k = np.empty(3)
            GR.accel_symtop(y, K_quad, np.array([sc.I_xy, sc.I_z]), acc_k)
            assert np.max(np.abs(acc_k - acc)) < 1e-11 * np.max(np.abs(acc))
            inv = np.empty(6)
            GI.invariants(y, np.array([sc.I_xy, sc.I_z]), inv)
            assert inv[0] == pytest.approx(w[2], rel=1e-13)
            assert inv[1] == pytest.approx(0.5 * w @ (I * w), rel=1e-13)
            assert inv[2] == pytest.approx(np.linalg.norm(I * w), rel=1e-13)
            assert np.allclose(inv[3:], euler_matrix(ang).T @ (I * w), rtol=0,
                               atol=1e-13 * np.linalg.norm(I * w))
    assert worst < 1e-10, worst


@pytest.mark.parametrize("body", ["symmetric", "asymmetric"])
def test_accelerations_for_an_arbitrary_torque_with_an_axial_part(body):
    """accel_general and accel_symtop (memo eq. 15 solved for the angles' second derivatives)
    given an arbitrary body torque K with all three components of one size -- an axial part
    K_z too, which the shield's torque never has -- against Euler's equations I w' + w x (I w)
    = K with w from the rotation matrices (as above, not from memo eq. 14).  Measured residual
    1.4e-12 (symmetric) and 4.8e-12 (asymmetric) of |K| (limit 1e-10, margin 21x; the
    finite-difference step for w' sets it); a wrong sign or factor on any component of K, K_z
    included, is of order 1."""
    from symtop_gen.generated import general_body as GGB
    from symtop_gen.generated import symtop_rhs as GR
    rng = np.random.default_rng({"symmetric": 11, "asymmetric": 12}[body])
    worst = 0.0
    for _ in range(8):
        ang = np.array([rng.uniform(-3, 3), rng.uniform(0.3, 2.8), rng.uniform(-3, 3)])
        rates = rng.normal(scale=1e-3, size=3)
        I = np.array([100.0, 100.0, 140.0]) if body == "symmetric" else \
            np.array([80.0, 115.0, 140.0])
        K = rng.normal(scale=1e-4, size=3)
        y = np.concatenate([ang, rates])
        acc = np.empty(3)
        if body == "symmetric":
            GR.accel_symtop(y, K, np.array([I[0], I[2]]), acc)
        else:
            GGB.accel_general(y, K, I, acc)
        hs = 0.2
        w = body_rate(ang, rates, acc, 0.0)
        wd = (8 * (body_rate(ang, rates, acc, hs) - body_rate(ang, rates, acc, -hs))
              - (body_rate(ang, rates, acc, 2 * hs) - body_rate(ang, rates, acc, -2 * hs))) / (12 * hs)
        K_euler = I * wd + np.cross(w, I * w)
        worst = max(worst, np.linalg.norm(K_euler - K) / np.linalg.norm(K))
    assert worst < 1e-10, worst


def test_quaternion_module_against_scipy_rotation_and_eulers_equations():
    """generated/quaternion.py against SciPy's rotations and Euler's equations: R(q) of
    euler_to_quat is the Euler matrix (q* v q: the transpose of SciPy's active matrix);
    body_direction_quat, rates_to_omega (w from -R' R^T), quat_to_euler (round trip) and
    rhs_quat (q' from the complex-step R', Omega' from Euler's equations with the quadrature
    torque).  Measured 3e-15 relative at worst (limits 1e-12)."""
    from scipy.spatial.transform import Rotation
    from symtop_gen.generated import quaternion as GQ
    rng = np.random.default_rng(12)
    k = np.empty(2)
    for _ in range(8):
        sc, ang, p, pb = random_optics_case(rng)
        q = np.empty(4)
        GQ.euler_to_quat(ang, q)
        Rq = Rotation.from_quat([q[1], q[2], q[3], q[0]]).as_matrix().T
        assert np.max(np.abs(Rq - euler_matrix(ang))) < 1e-14
        out = np.empty(3)
        GQ.body_direction_quat(2.0 * q, p, out)                 # |q| != 1 is divided out
        assert np.max(np.abs(out - pb)) < 1e-14
        back = np.empty(3)
        GQ.quat_to_euler(q, back)
        assert np.max(np.abs(euler_matrix(back) - euler_matrix(ang))) < 1e-13
        rates = rng.normal(scale=1e-3, size=3)
        om = np.empty(3)
        GQ.rates_to_omega(np.concatenate([ang, rates]), om)
        w = body_rate(ang, rates, np.zeros(3), 0.0)
        assert np.max(np.abs(om - w)) < 1e-12 * np.linalg.norm(w)
        GS.torque_coefficients(sc.geom, k)
        I = np.array([sc.I_xy * 0.9, sc.I_xy * 1.05, sc.I_z])
        P = 10 * P1
        f = np.empty(7)
        GQ.rhs_quat(0.0, np.concatenate([q, w]), np.concatenate([I, p, [P, k[0], k[1]]]), f)
        qq = q + 1j * 1e-30 * f[:4]                             # R(q + q' dt), complex step
        a, b, c, d = qq
        Rc = Rotation  # noqa: F841  (the matrix of q* v q written out, complex-safe)
        M = np.array([[a*a + b*b - c*c - d*d, 2*(b*c + a*d), 2*(b*d - a*c)],
                      [2*(b*c - a*d), a*a - b*b + c*c - d*d, 2*(c*d + a*b)],
                      [2*(b*d + a*c), 2*(c*d - a*b), a*a - b*b - c*c + d*d]])
        assert np.max(np.abs(M.real - Rq)) < 1e-14
        Wx = -(M.imag / 1e-30) @ Rq.T
        assert np.max(np.abs(np.array([Wx[2, 1], Wx[0, 2], Wx[1, 0]]) - w)) < 1e-12 * np.linalg.norm(w)
        K_quad = surface_torque(sc, pb, P)
        K_euler = I * f[4:] + np.cross(w, I * w)
        assert np.linalg.norm(K_euler - K_quad) < 1e-12 * np.linalg.norm(K_quad)


def test_constants_against_scipy_codata_and_the_memo():
    """generated/constants.py against SciPy's CODATA constants and the memo's numbers: c, the
    astronomical unit (IAU 2012), the proton mass (CODATA 2022 printed: SciPy's may be an older
    adjustment, so to 1e-9), the sidereal year 365.256363004 d, P = f_Sun / c with the memo's
    f_Sun = 1.3533e6 erg cm^-2 s^-1, the memo wind m_p N V^2 (N = 10 cm^-3, V = 400 km/s) and
    its aberration atan(29.78 / 400)."""
    import scipy.constants as sc_
    from symtop_gen.generated import constants as C
    assert C.SPEED_OF_LIGHT == sc_.c
    assert C.ASTRONOMICAL_UNIT == sc_.astronomical_unit
    assert C.PROTON_MASS == pytest.approx(sc_.m_p, rel=1e-9)
    assert C.SIDEREAL_YEAR == pytest.approx(365.256363004 * 86400, rel=1e-15)
    assert C.RADIATION_PRESSURE_1AU == pytest.approx(1.3533e6 * 1e-3 / sc_.c, rel=1e-15)
    assert C.WIND_PRESSURE_MEMO == pytest.approx(C.PROTON_MASS * 1e7 * 4e5 ** 2, rel=1e-15)
    assert C.WIND_ABERRATION_MEMO == pytest.approx(math.atan(29.78 / 400), rel=1e-15)


def test_invariants_of_the_other_formulations_against_rotation_matrices():
    """invariants_general, invariants_quat and invariants_sunline against w from the rotation
    matrices (-R' R^T, complex step): (w, T = w.I w/2, |I w|, L_ref = R^T I w); the Sun-line
    body rate adds R (0, lambda', 0), the frame's turn about +Y.  Measured 1.0e-15 relative
    at worst (limit 1e-13, margin 100x)."""
    from symtop_gen.generated import general_body as GGB
    from symtop_gen.generated import quaternion as GQ
    rng = np.random.default_rng(41)
    for _ in range(6):
        ang = rng.uniform(0.2, 2.9, 3)
        rates = rng.normal(scale=1e-3, size=3)
        y = np.concatenate([ang, rates])
        I = np.array([rng.uniform(50, 150), rng.uniform(50, 150), rng.uniform(50, 250)])
        w = body_rate(ang, rates, np.zeros(3), 0.0)
        R = euler_matrix(ang)
        T, L = 0.5 * w @ (I * w), I * w
        out = np.empty(8)
        GGB.invariants_general(y, I, out)
        ref = np.concatenate([w, [T, np.linalg.norm(L)], R.T @ L])
        assert np.max(np.abs(out - ref) / np.maximum(np.abs(ref), 1e-30)) < 1e-13
        q = np.empty(4)
        GQ.euler_to_quat(ang, q)
        oq = np.empty(6)
        GQ.invariants_quat(np.concatenate([q, w]), I, oq)
        refq = np.concatenate([[T, np.linalg.norm(L)], R.T @ L, [1.0]])
        assert np.max(np.abs(oq - refq) / np.abs(refq)) < 1e-13
        Is = np.array([I[0], I[2]])
        dlam = 2e-7
        ws = w + R @ np.array([0.0, dlam, 0.0])
        Ls = np.array([I[0], I[0], I[2]]) * ws
        os_ = np.empty(6)
        GL.invariants_sunline(y, Is, dlam, os_)
        refs = np.concatenate([[ws[2], 0.5 * ws @ Ls, np.linalg.norm(Ls)], R.T @ Ls])
        assert np.max(np.abs(os_ - refs) / np.abs(refs)) < 1e-13


def test_attitude_error_against_rotation_matrices_and_differences():
    """generated attitude_error: the skew part's vee of N Rp^T R N^T (N = Rx(theta) Rz(phi), the
    node frame) built from the rotation matrices above; attitude_error_jacobian against central
    differences of attitude_error.  Measured 9e-17 and 1.5e-10 (limits 1e-14 and 1e-9: margins
    100x, 7x; the difference quotient's round-off)."""
    from symtop_gen.generated import linear_response as GLR
    rng = np.random.default_rng(43)
    for _ in range(6):
        ang = rng.uniform(0.3, 2.8, 3)
        angp = ang + rng.normal(scale=1e-3, size=3)
        e = np.empty(3)
        GLR.attitude_error(ang, angp, e)
        N = _Rx(ang[1]) @ _Rz(ang[0])
        Dn = N @ euler_matrix(angp).T @ euler_matrix(ang) @ N.T
        A = (Dn - Dn.T) / 2
        assert np.max(np.abs(e - [A[2, 1], A[0, 2], A[1, 0]])) < 1e-14
        J = np.empty(9)
        GLR.attitude_error_jacobian(ang, J)
        h = 1e-6
        fd = np.empty((3, 3))
        for j in range(3):
            ep, em = np.empty(3), np.empty(3)
            d = np.zeros(3)
            d[j] = h
            GLR.attitude_error(ang, ang + d, ep)
            GLR.attitude_error(ang, ang - d, em)
            fd[:, j] = (ep - em) / (2 * h)
        assert np.max(np.abs(J.reshape(3, 3) - fd)) < 1e-9


@pytest.mark.parametrize("which", ["jacobian_symtop", "jacobian_symtop_z"])
def test_whole_jacobians_against_central_differences(which):
    """Every entry of the emitted Jacobians (the kinematic rows too) against central
    differences of rhs_symtop: measured 1.6e-8 (general p_hat) and 7.3e-11 (along Z) of each
    column's largest entry (limit 1e-7, margin 6x; the difference quotient's truncation and
    round-off), while the kinematic rows' entries are 0 or 1."""
    from symtop_gen.generated import linear_response as GLR
    from symtop_gen.generated import symtop_rhs as GR
    rng = np.random.default_rng(47)
    k = np.empty(2)
    sc = st.FAME.replace(diffuse_cone=0.1)
    GS.torque_coefficients(sc.geom, k)
    J = np.empty(36)
    fp, fm = np.empty(6), np.empty(6)
    worst = 0.0
    for _ in range(5):
        y = np.array([rng.uniform(-3, 3), rng.uniform(0.3, 0.9), rng.uniform(-3, 3),
                      rng.normal() * 1e-4, rng.normal() * 1e-4, W])
        ph = np.array([0.0, 0.0, -1.0]) if which.endswith("_z") else np.array([0.1, -0.05, -1.0])
        ph /= np.linalg.norm(ph)
        p = np.array([sc.I_xy, sc.I_z, *ph, 4.5e-6, k[0], k[1]])
        getattr(GLR, which)(y, p, J)
        Jm = J.reshape(6, 6)
        for j in range(6):
            h = 1e-6 * (abs(y[j]) if j >= 3 else 1.0)
            yp, ym = y.copy(), y.copy()
            yp[j] += h
            ym[j] -= h
            GR.rhs_symtop(0.0, yp, p, fp)
            GR.rhs_symtop(0.0, ym, p, fm)
            fd = (fp - fm) / (2 * h)
            worst = max(worst, float(np.max(np.abs(fd - Jm[:, j])) / (np.max(np.abs(Jm[:, j])) + 1e-300)))
    assert worst < 1e-7, worst


def test_nutation_rate_is_the_coning_rate_of_the_axis_about_L():
    """generated nutation_rate against the torque-free kinematics: with w from the rotation
    matrices, the symmetry axis moves at |w x z| and circles L at the angle theta_L, so it
    cones about L at |w x z| / sin(theta_L); and along a torque-free run (st.simulate, P = 0)
    the axis' azimuth about L advances at that rate (a line fitted over 600 s: measured 5.5e-13
    relative, limit 1e-11, margin 18x)."""
    from symtop_gen.generated import instrument as GIN
    rng = np.random.default_rng(53)
    sc = st.FAME
    for _ in range(5):
        ang = rng.uniform(0.3, 2.8, 3)
        rates = np.array([rng.normal() * 2e-3, rng.normal() * 2e-3, W])
        w = body_rate(ang, rates, np.zeros(3), 0.0)
        L = np.array([sc.I_xy, sc.I_xy, sc.I_z]) * w
        th_L = math.atan2(math.hypot(L[0], L[1]), L[2])
        cone = math.hypot(w[0], w[1]) / math.sin(th_L)
        assert GIN.nutation_rate(th_L, w[2], sc.inertia) == pytest.approx(cone, rel=1e-13)
    # along a run: the axis z_ref(t) = R^T e_z circles the fixed L at that rate
    y0 = np.array([0.3, 0.6, 0.0, 1e-3, 5e-4, W])
    w = body_rate(y0[:3], y0[3:], np.zeros(3), 0.0)
    Lb = np.array([sc.I_xy, sc.I_xy, sc.I_z]) * w
    Lr = euler_matrix(y0[:3]).T @ Lb
    Lh = Lr / np.linalg.norm(Lr)
    th_L = math.atan2(math.hypot(Lb[0], Lb[1]), Lb[2])
    rate = GIN.nutation_rate(th_L, w[2], sc.inertia)
    t = np.linspace(0.0, 600.0, 61)
    r = st.simulate(sc, y0, t[-1], [0.0, 0.0, -1.0], 0.0, rtol=1e-12, atol=1e-14, t_eval=t)
    e1 = np.cross(Lh, [1.0, 0.0, 0.0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(Lh, e1)
    az = np.unwrap([math.atan2(euler_matrix(y[:3]).T[:, 2] @ e2, euler_matrix(y[:3]).T[:, 2] @ e1)
                    for y in r.y.T])
    slope = np.polyfit(t, az, 1)[0]
    assert slope == pytest.approx(rate, rel=1e-11)


def test_partly_lit_potential_is_minus_the_integral_of_the_torque():
    """The energy's potential where the shield is partly lit (Gauss-Legendre in
    symtop_gen/models/shield.py) against the torque it integrates, st.torque (Romberg-checked
    lit-arc form): at rest (T = 0) the energy of (0, theta, 0, 0, 0, 0) is V(u), u = -cos(theta)
    for p_hat = -Z, so dE/dtheta = V'(u) sin(theta) = -k sin(theta) with K = k (z_hat x p_body).
    Central differences in theta, 6 Sun angles between alpha and 80 deg: measured 2.1e-10
    relative (limit 3e-9, margin 14x; the difference quotient), while a factor 2 in the
    quadrature's Jacobian or a wrong substitution is of order 1."""
    from symtop_gen.models.shield import energy_invariants
    sc = st.FAME.replace(alpha=math.radians(30), diffuse_cone=0.1, diffuse_top=0.05)
    p = np.array([0.0, 0.0, -1.0])
    worst = 0.0
    for deg in (30.5, 33.0, 36.0, 45.0, 60.0, 80.0):
        th = math.radians(deg)
        h = 1e-5
        Ep = energy_invariants(sc, np.array([0.0, th + h, 0.0, 0.0, 0.0, 0.0]), p, P1)[0]
        Em = energy_invariants(sc, np.array([0.0, th - h, 0.0, 0.0, 0.0, 0.0]), p, P1)[0]
        pb = st.body_direction(0.0, th, 0.0, p)
        zxp = np.array([-pb[1], pb[0], 0.0])
        k = st.torque(sc, 0.0, th, 0.0, p, P1) @ zxp / (zxp @ zxp)
        dE = (Ep - Em) / (2 * h)
        worst = max(worst, abs(dE + k * math.sin(th)) / abs(k * math.sin(th)))
    assert worst < 3e-9, worst


def test_validity_margins_against_the_surface_normals():
    """memo eq. (33): the margins the runs' events watch (validity_margins, validity_margins_z)
    against cos(chi) = -p_body . N over the surface normals of the quadrature above (the cone's
    minimum over 4096 azimuths: the grid misses the minimum by < 3e-7) and |sin(theta)|.  A run
    whose margin starts negative never fires its event, so a wrong sign would go unnoticed by
    the runs themselves."""
    rng = np.random.default_rng(59)
    g = np.linspace(0.0, 2 * np.pi, 4096, endpoint=False)
    for along_z in (False, True):
        for _ in range(6):
            sc, ang, p, pb = random_optics_case(rng)
            if along_z:
                p = np.array([0.0, 0.0, -1.0])
                ang[1] = rng.uniform(0.1, sc.alpha - 0.05)
                pb = st.body_direction(*ang, p)
            N = np.stack([math.cos(sc.alpha) * np.cos(g), math.cos(sc.alpha) * np.sin(g),
                          np.full_like(g, math.sin(sc.alpha))], -1)
            y = np.concatenate([ang, [0.0, 0.0, 0.0]])
            out = np.empty(3)
            (GS.validity_margins_z if along_z else GS.validity_margins)(y, p, sc.geom, out)
            assert out[0] == pytest.approx(np.min(-(N @ pb)), abs=3e-7)
            assert out[1] == pytest.approx(-pb[2], rel=1e-14)
            assert out[2] == pytest.approx(abs(math.sin(ang[1])), rel=1e-14)
