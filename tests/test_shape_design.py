"""Design figures of any axisymmetric shape, each against an independent computation: the
fast-top precession rate (memo eq. 57) of FAME built from bands against st.FAME's generated
eq. 57 (the cone-and-top closed forms), the nulling Sun angles against brute-force sampling of
k(u), and the period sensitivities against the memo geometry's own derivative in h."""
import math

import numpy as np
import pytest

import symtop_gen as st
from symtop_gen import design
from symtop_gen.models import shape_presets as SP
from symtop_gen.models.shape import AxisymmetricSpacecraft, Band, Shape, from_spacecraft

P = 4.514e-6
SPIN = 2 * math.pi / st.FAME_SPIN_PERIOD
Z = np.array([0.0, 0.0, -1.0])
TILT = np.array([math.sin(0.3), 0.0, -math.cos(0.3)])


@pytest.mark.parametrize("p_hat", [Z, TILT])
@pytest.mark.parametrize("theta_deg", [10.0, 35.0, 70.0])
def test_fast_top_rate_of_fame_from_bands_is_eq57(p_hat, theta_deg):
    th = math.radians(theta_deg)
    ref = design.precession_rate(st.FAME, th, SPIN, p_hat, P, phi=0.4)
    got = design.shape_precession_rate(from_spacecraft(st.FAME), th, SPIN, p_hat, P, phi=0.4)
    assert got == pytest.approx(ref, rel=1e-12)


def test_fast_top_rate_is_the_simulated_mean_precession():
    # an independent route for a non-FAME shape: the mean phi' of a simulated fast top
    sc = SP.gaia_like_sunshield()
    th = math.radians(45.0)
    w = 2 * math.pi / 600.0
    rate = design.shape_precession_rate(sc, th, w, Z, P)
    T = 20 * 2 * math.pi / ((sc.I_z / sc.I_xy) * w)        # 20 nutation periods
    r = st.simulate(sc, [0.0, th, 0.0, 0.0, 0.0, w], T, Z, P, propagator=st.DOP853(1e-12, 1e-14))
    # the mean rate of the cycloid is eq. 57's to O(Omega_phi / Omega_psi)
    assert r.y_final[0] / T == pytest.approx(rate, rel=1e-3)


def _brute_roots(sc, n=200001):
    lo, hi = sc.u_range                  # the shadow table's part too, where there is one
    u = np.linspace(lo, hi, n)
    k = sc.k(u, 1.0)
    i = np.nonzero(np.sign(k[:-1]) * np.sign(k[1:]) < 0)[0]
    return np.sort(np.arccos(-(u[i] + u[i + 1]) / 2)), (hi - lo) / (n - 1)


@pytest.mark.parametrize("make, n_roots", [
    # the diffuse cone's k0 against the cone and top's k1 u: one root each, at 53.8 and 25.5 deg
    (lambda: from_spacecraft(st.FAME.replace(diffuse_cone=0.6, albedo_cone=0.0, h=0.2)), 1),
    (lambda: from_spacecraft(st.FAME.replace(diffuse_cone=0.3, albedo_cone=0.5, h=0.4)), 1),
    (lambda: AxisymmetricSpacecraft(Shape([Band((0.0, 0.3), (1.0, 0.3), specular=0.6),
                                           Band((1.0, 0.3), (1.0, -1.0), diffuse=0.4),
                                           Band((0.0, -1.0), (1.0, -1.0), specular=0.1)]),
                                    I_xy=10.0, I_z=12.0), 0),
    # no root on the closed-form range; two past it, in the shadow table (measured: Sun
    # angles 65.2 and 111.6 deg)
    (SP.gaia_like_sunshield, 2)])
def test_nulling_sun_angles_are_the_sign_changes_of_k(make, n_roots):
    sc = make()
    got = design.nulling_sun_angles(sc)
    ref, du = _brute_roots(sc)
    assert len(got) == len(ref) == n_roots
    # a root within the sampling interval (dxi = du / sin xi)
    assert np.all(np.abs(got - ref) <= du / np.sin(ref))
    for xi in got:
        assert abs(sc.k(-math.cos(xi), 1.0)) < 1e-12 * np.max(np.abs(sc.k(np.linspace(*sc.u_range, 99), 1.0)))


def test_period_sensitivities_follow_the_memo_geometry():
    # moving the memo's shield radius b moves the shield's rim vertex (b, z_b) along the cone,
    # z_b = h - (b - a) cot(alpha): dT/db of st.FAME's eq. 57 (generated precession_rate) is
    # dT/dr - cot(alpha) dT/dz of that vertex
    th = math.radians(35.0)
    fame = from_spacecraft(st.FAME)
    sens = design.shape_period_sensitivities(fame, th, SPIN, Z, P)
    top, cone = fame.shape.bands

    def T_fame(**kw):
        return 2 * math.pi / abs(design.precession_rate(st.FAME.replace(**kw), th, SPIN, Z, P))
    db = 1e-5
    ref = (T_fame(b=st.FAME.b + db) - T_fame(b=st.FAME.b - db)) / (2 * db)
    got = sens[(cone.p1, "r")] - sens[(cone.p1, "z")] / math.tan(st.FAME.alpha)
    assert sens["T"] == pytest.approx(T_fame(), rel=1e-12)
    assert got == pytest.approx(ref, rel=1e-6)
    # the cone's specular fraction: st.FAME's albedo_cone
    dA = 1e-5
    refA = (T_fame(albedo_cone=st.FAME.albedo_cone + dA)
            - T_fame(albedo_cone=st.FAME.albedo_cone - dA)) / (2 * dA)
    assert sens[(1, "specular")] == pytest.approx(refA, rel=1e-6)
    assert np.isfinite(sens[(0, "specular")])
    assert (top.p0, "r") not in sens               # the top's centre stays on the axis
    # raising the rim (a, h) makes the top a dish that lets sunlight into the hull: that move
    # leaves the shape's exact range, NaN
    assert math.isnan(sens[(top.p1, "z")])


def test_design_figures_refuse_bad_input_by_name():
    sc = from_spacecraft(st.FAME)
    with pytest.raises(ValueError, match="sc must be a symtop_gen.AxisymmetricSpacecraft"):
        design.shape_precession_rate(st.FAME, 0.5, SPIN, Z, P)
    with pytest.raises(ValueError, match="spin_rate"):
        design.shape_precession_rate(sc, 0.5, 0.0, Z, P)
    with pytest.raises(ValueError, match="u \\(from theta, phi and p_hat\\)"):
        design.shape_precession_rate(sc, math.radians(100.0), SPIN, Z, P)


def test_band_parameter_for_a_period_inverts_the_memo_geometry():
    # independent route: st.FAME's generated eq. 57 (cone and top closed forms) with the changed
    # parameter gives the wanted period; inverting over the bands' parameter must recover it
    th = math.radians(35.0)
    fame = from_spacecraft(st.FAME)
    top, cone = fame.shape.bands
    # the cone's specular fraction is st.FAME's albedo_cone
    w = design.precession_rate(st.FAME.replace(albedo_cone=0.5), th, SPIN, Z, P)
    x, sc = design.shape_parameter_for(fame, 2 * math.pi / w, (1, "specular"), (0.0, 0.9),
                                       th, SPIN, Z, P)
    assert x == pytest.approx(0.5, abs=1e-10)
    assert sc.shape.bands[1].front.specular == x
    # moving the rim vertex (b, z_b) out in r: the same shape as st.FAME with radius b' and the
    # cone angle atan((b' - a) / (h - z_b))
    b2 = 1.1 * st.FAME.b
    al2 = math.atan2(b2 - st.FAME.a, st.FAME.h - cone.p1[1])
    w = design.precession_rate(st.FAME.replace(b=b2, alpha=al2), th, SPIN, Z, P)
    x, sc = design.shape_parameter_for(fame, 2 * math.pi / w, (cone.p1, "r"),
                                       (st.FAME.a + 0.05, 2.0 * st.FAME.b), th, SPIN, Z, P)
    assert x == pytest.approx(b2, rel=1e-10)
    assert design.shape_precession_rate(sc, th, SPIN, Z, P) == pytest.approx(w, rel=1e-10)


def test_band_parameter_for_a_period_refuses_by_name():
    th = math.radians(35.0)
    fame = from_spacecraft(st.FAME)
    T = 2 * math.pi / design.shape_precession_rate(fame, th, SPIN, Z, P)
    with pytest.raises(ValueError, match="no value of"):
        design.shape_parameter_for(fame, -T, (1, "specular"), (0.0, 0.9), th, SPIN, Z, P)
    with pytest.raises(ValueError, match="not a vertex"):
        design.shape_parameter_for(fame, T, ((9.0, 9.0), "r"), (0.0, 1.0), th, SPIN, Z, P)
    with pytest.raises(ValueError, match="band index"):
        design.shape_parameter_for(fame, T, (5, "diffuse"), (0.0, 1.0), th, SPIN, Z, P)
    with pytest.raises(ValueError, match="lo < hi"):
        design.shape_parameter_for(fame, T, (1, "diffuse"), (0.5, 0.1), th, SPIN, Z, P)
    with pytest.raises(ValueError, match="on the axis"):
        design.shape_parameter_for(fame, T, (fame.shape.bands[0].p0, "r"), (0.0, 1.0), th,
                                   SPIN, Z, P)
    with pytest.raises(ValueError, match="precession_period must be nonzero"):
        design.shape_parameter_for(fame, 0.0, (1, "diffuse"), (0.0, 0.5), th, SPIN, Z, P)


def test_no_round_off_roots_where_k_vanishes_identically():
    # a closed can symmetric about its centre of mass with the same optics everywhere: every
    # force's line of action is balanced by its mirror image, k(u) = 0 up to round-off
    can = AxisymmetricSpacecraft(Shape([Band((0.0, 1.0), (1.0, 1.0), specular=0.3, diffuse=0.2),
                                        Band((1.0, 1.0), (1.0, -1.0), specular=0.3, diffuse=0.2),
                                        Band((1.0, -1.0), (0.0, -1.0), specular=0.3, diffuse=0.2)]),
                                 I_xy=10.0, I_z=12.0)
    k = can.k(np.linspace(-1, 1, 101), 1.0)
    assert np.max(np.abs(k)) < 1e-13
    assert design.nulling_sun_angles(can).size == 0
    # the same can with its centre of mass moved: k keeps its sign, no root either; moved and
    # given a diffuse top against a specular side, the roots are the brute-force ones
    lifted = AxisymmetricSpacecraft(Shape([Band((0.0, 0.7), (1.0, 0.7), diffuse=0.6),
                                           Band((1.0, 0.7), (1.0, -1.3), specular=0.8),
                                           Band((1.0, -1.3), (0.0, -1.3), diffuse=0.6)]),
                                    I_xy=10.0, I_z=12.0)
    got = design.nulling_sun_angles(lifted)
    ref, du = _brute_roots(lifted)
    assert len(got) == len(ref)
    assert np.all(np.abs(got - ref) <= du / np.sin(ref))
