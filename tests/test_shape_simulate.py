"""A shape of bands (st.AxisymmetricSpacecraft) through the one door: st.simulate under a fixed
Sun in every formulation and in the Sun-line frame, ensembles included, with no propagator code
of its own.  The reference is st.FAME's own model (the cone-and-top closed forms of memo eqs.
47, 49 and the partly lit arc form), an independent derivation of the same torque."""
import math

import numpy as np
import pytest

import symtop_gen as st
from symtop_gen.models.shape import from_spacecraft

P = 4.514e-6
SPIN = 2 * math.pi / st.FAME_SPIN_PERIOD
Y0 = [0.0, st.FAME_SUN_ANGLE, 0.0, 0.0, 0.0, SPIN]
DAY = 86400.0
TILT = [math.sin(0.2), 0.0, -math.cos(0.2)]
Z = [0.0, 0.0, -1.0]
TIGHT = st.DOP853(1e-12, 1e-14)
TE = np.linspace(0.0, 2 * DAY, 25)
BANDS = from_spacecraft(st.FAME)


@pytest.fixture(scope="module")
def fame_tilt():
    return st.simulate(st.FAME, Y0, 2 * DAY, TILT, P, t_eval=TE, propagator=TIGHT)


def test_fame_from_bands_follows_fame_under_a_fixed_sun(fame_tilt):
    r = st.simulate(BANDS, Y0, 2 * DAY, TILT, P, t_eval=TE, propagator=TIGHT)
    assert r.status == 0 and r.method == "compiled"
    # measured 3.1e-12 rad: margin 30x
    assert np.max(np.abs(r.y - fame_tilt.y)) < 1e-10
    # the exact integrals with p_hat fixed (energy with the shape's own V(u)): measured 1e-14
    assert r.drift["energy"] < 1e-12 and r.drift["L_p"] < 1e-12 and r.drift["axial_rate"] < 1e-13


@pytest.mark.parametrize("formulation", ["quaternion", "auto"])
def test_fame_from_bands_in_the_quaternion_formulations(fame_tilt, formulation):
    r = st.simulate(BANDS, Y0, 2 * DAY, TILT, P, t_eval=TE, propagator=TIGHT,
                    formulation=formulation)
    assert r.status == 0 and r.y_quat is not None
    # measured 6.6e-11 rad (quaternion), 3.1e-12 (auto, Euler throughout): margin 15x
    assert np.max(np.abs(r.y - fame_tilt.y)) < 1e-9


def test_fame_from_bands_across_the_partly_lit_boundary():
    y0 = [0.0, st.FAME.alpha - 0.002, 0.0, 0.0, 2e-5, SPIN]
    te = TE / 2
    a = st.simulate(st.FAME, y0, DAY, Z, P, t_eval=te, propagator=TIGHT)
    b = st.simulate(BANDS, y0, DAY, Z, P, t_eval=te, propagator=TIGHT)
    assert len(a.crossings) > 100 and b.status == 0
    # the shape's Euler form restarts at every breakpoint of k, as st.FAME's model restarts at
    # the lit / partly-lit boundary: the same crossings
    assert len(b.crossings) == len(a.crossings)
    assert {c for _, c in b.crossings} == {"breakpoint"}
    # measured: crossing times within 2e-8 s, states within 1.3e-12 rad (margin 40x)
    assert np.allclose([t for t, _ in a.crossings], [t for t, _ in b.crossings], rtol=0,
                       atol=1e-6)
    assert np.max(np.abs(a.y - b.y)) < 5e-11
    # the single-form kernel (k_of_u: the pieces searched, steps straddling the kink) holds
    # both sides too, less tightly: measured 6e-10 rad (margin 8x)
    q = st.simulate(BANDS, y0, DAY, Z, P, t_eval=te, propagator=TIGHT, formulation="auto")
    assert q.status == 0 and not q.crossings
    assert np.max(np.abs(q.y - b.y)) < 5e-9


def test_fame_from_bands_in_the_sunline_frame():
    env = st.SunLine(Z, P, orbit="kepler", mean_anomaly0=1.0)
    a = st.simulate(st.FAME, Y0, 2 * DAY, env, t_eval=TE, propagator=TIGHT)
    b = st.simulate(BANDS, Y0, 2 * DAY, env, t_eval=TE, propagator=TIGHT)
    assert b.method == "compiled-sunline-kepler"
    # measured 1.6e-12 rad: margin 60x
    assert np.max(np.abs(a.y - b.y)) < 1e-10


@pytest.mark.parametrize("formulation", ["quaternion", "auto"])
def test_fame_from_bands_in_the_sunline_quaternion_formulations(formulation):
    """The shape's quaternion state relative to the Sun-line frame (its kernel k(u), the frame's
    rate through generated relative_rate_sunline) against st.FAME's own Sun-line quaternion
    form (generated rhs_quat_sunline: the cone-and-top closed forms fused by the derivation),
    on a Kepler orbit, and against the shape's Euler run."""
    env = st.SunLine(Z, P, orbit="kepler", mean_anomaly0=1.0)
    a = st.simulate(st.FAME, Y0, 2 * DAY, env, t_eval=TE, propagator=TIGHT,
                    formulation=formulation)
    b = st.simulate(BANDS, Y0, 2 * DAY, env, t_eval=TE, propagator=TIGHT,
                    formulation=formulation)
    e = st.simulate(BANDS, Y0, 2 * DAY, env, t_eval=TE, propagator=TIGHT)
    assert a.status == 0 and b.status == 0 and b.y_quat is not None
    # measured 4.5e-13 rad (quaternion) and 1.6e-12 (auto: Euler throughout) against st.FAME,
    # 8.8e-11 against the shape's Euler run: margins 11x or more
    assert np.max(np.abs(a.y - b.y)) < 2e-11
    assert np.max(np.abs(b.y - e.y)) < 1e-9
    # K_z = 0 exactly: Omega_z held to round-off; |q| drifts 4.0e-12 over the two days
    assert b.drift["axial_rate"] < 1e-14 and b.drift["quaternion_norm"] < 4e-11


def test_a_shape_through_the_pole_in_the_sunline_frame():
    """The axis cones to within 1e-4 rad of the frame's pole (p_hat along -Z: Sun angle =
    theta).  "auto" starts in Euler angles and hands over to quaternions near the pole; it
    follows the quaternion-only run."""
    env = st.SunLine(Z, P)
    y0 = [0.3, 0.15, 0.0, 0.0104, 0.0, SPIN]
    te = np.linspace(0.0, 1200.0, 49)
    q = st.simulate(BANDS, y0, 1200.0, env, t_eval=te, propagator=TIGHT, formulation="quaternion")
    a = st.simulate(BANDS, y0, 1200.0, env, t_eval=te, propagator=TIGHT, formulation="auto")
    assert q.status == 0 and a.status == 0
    assert [s[2] for s in a.segments][:2] == ["euler", "quaternion"]
    fine = st.simulate(BANDS, y0, 1200.0, env, t_eval=np.linspace(0.0, 1200.0, 2401),
                       propagator=TIGHT, formulation="quaternion")
    assert np.min(fine.y[1]) < 2e-4               # measured 9.3e-5 rad from the pole
    # measured 1.0e-13: margin 100x
    assert np.max(np.abs(a.y_quat - q.y_quat)) < 1e-11


def test_an_ensemble_of_a_shape_is_its_single_runs():
    Ps = P * np.array([0.9, 1.1])
    te = TE / 4
    ens = st.simulate(BANDS, np.tile(Y0, (2, 1)), 0.5 * DAY, Z, Ps, t_eval=te)
    for i in range(2):
        one = st.simulate(BANDS, Y0, 0.5 * DAY, Z, Ps[i], t_eval=te)
        np.testing.assert_array_equal(ens.y[i], one.y)


def test_a_shape_stops_where_it_would_shade_itself():
    """With shadows=False the spinner stops where its closed forms end (the body shaded by the
    shield beyond 33.7 deg), and a start past it is refused; with the shadow table (the
    default) the same run goes on."""
    from symtop_gen.models import shape_presets as SP
    from symtop_gen.models.shape import AxisymmetricSpacecraft
    shaded = SP.spinner_with_flared_shield()
    sc = AxisymmetricSpacecraft(shaded.shape, shaded.I_xy, shaded.I_z, shadows=False)
    lo_deg, hi_deg = np.degrees(sc.sun_angle_range)
    xi = math.radians(hi_deg) - 0.01          # just inside the range, tilting out of it
    y0 = [0.0, xi, 0.0, 0.0, 2e-4, 2 * math.pi / 600]
    r = st.simulate(sc, y0, DAY, Z, P)
    assert r.status == 1 and r.stop_reason == "sun_angle_above_range"
    with pytest.raises(ValueError, match="outside the shape's range"):
        st.simulate(sc, [0.0, math.radians(hi_deg) + 0.05, 0.0, 0.0, 0.0, 0.01], DAY, Z, P)
    on = st.simulate(shaded, y0, DAY, Z, P)
    assert on.status == 0 and on.t_final == DAY, on.message


@pytest.mark.parametrize("where, formulation", [("fixed", "euler"), ("fixed", "quaternion"),
                                                 ("fixed", "auto"), ("sunline", "euler"),
                                                 ("sunline", "quaternion")])
def test_a_run_leaving_the_range_stops_at_its_end(where, formulation):
    """FAME from bands nutating across Sun angle 90 deg (the end of its range, u = 0): the run
    stops there by its event, in every formulation and frame -- the crossing step completes
    (the right-hand side holds k at the range's end beyond it) instead of shrinking forever on
    k's NaN."""
    y0 = [0.0, math.radians(89.5), 0.0, 0.0, 2e-4, SPIN]
    env = (Z, P) if where == "fixed" else (st.SunLine(Z, P),)
    r = st.simulate(BANDS, y0, DAY, *env, formulation=formulation, propagator=TIGHT)
    assert r.status == 1 and r.stop_reason == "sun_angle_above_range"
    assert 40.0 < r.t_final < 50.0                     # measured 44.32 s
    u = st.body_direction(*r.y_final[:3], np.array(Z))[2]
    assert abs(u) < 1e-12, u                           # measured 6e-17


def test_what_a_shape_does_not_run_is_refused_by_name():
    # Taylor: only in Euler angles (on a piece where k is linear in u)
    with pytest.raises(ValueError, match="Taylor cannot run"):
        st.simulate(BANDS, Y0, DAY, Z, P, propagator=st.Taylor(), formulation="quaternion")
    with pytest.raises(ValueError, match="Taylor cannot run"):
        st.simulate(BANDS, Y0, DAY, st.SunLine(Z, P), propagator=st.Taylor(), formulation="auto")
    with pytest.raises(ValueError, match="Exact cannot run"):
        st.simulate(BANDS, Y0, DAY, Z, P, propagator=st.Exact(), formulation="quaternion")
