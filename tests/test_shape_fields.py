"""A shape of bands under several pressure fields at once (symtop_gen.models.shape_fields):
st.simulate with PressureFields in every formulation.  The reference is st.FAME under the same
fields (the cone-and-top closed forms of memo eqs. 47, 49 with the wind's absorbed optics, an
independent derivation of the same torques) and, for the right-hand side, the shape's own
st.torque summed over the fields in Python."""
import math

import numpy as np
import pytest

import symtop_gen as st
from symtop_gen.environment.pressure import PressureSeries, RadiationField, SolarWindField
from symtop_gen.generated import symtop_rhs as GR
from symtop_gen.models import shape_fields as SF
from symtop_gen.models.shape import from_spacecraft

SPIN = 2 * math.pi / st.FAME_SPIN_PERIOD
Y0 = [0.0, st.FAME_SUN_ANGLE, 0.0, 0.0, 0.0, SPIN]
DAY = 86400.0
TIGHT = st.DOP853(1e-12, 1e-14)
TE = np.linspace(0.0, DAY, 13)
BANDS = from_spacecraft(st.FAME)


@pytest.fixture(scope="module")
def fields():
    rad = RadiationField().realize(0.0, 1.5 * DAY, 600.0, seed=21)
    wind = SolarWindField().realize(0.0, 1.5 * DAY, 600.0, seed=22)
    return st.PressureFields([rad, wind])


@pytest.fixture(scope="module")
def fame_fields(fields):
    return st.simulate(st.FAME, Y0, DAY, fields, t_eval=TE, propagator=TIGHT)


def test_rhs_is_the_sum_of_the_shapes_torques_over_the_fields(fields):
    """rhs_shape_fields against Python: each series evaluated (PressureSeries.evaluate), the
    shape's st.torque (the absorbing shape for the wind), generated accel_symtop."""
    p = SF.pack_params(BANDS, fields.series, True, 1e-6, 2.0)
    rng = np.random.default_rng(5)
    out = np.empty(6)
    for _ in range(20):
        t = rng.uniform(0.0, fields.series[0].t_end)
        y = np.array([rng.uniform(-3, 3), rng.uniform(0.3, 1.2), rng.uniform(-3, 3),
                      rng.normal() * 1e-5, rng.normal() * 1e-6, SPIN])
        K = np.zeros(3)
        for s in fields.series:
            P, ph = s.evaluate(np.array([t]), "cubic")
            sc = BANDS if s.albedo_override is None else SF.absorbing(BANDS)
            K += st.torque(sc, y[0], y[1], y[2], ph[0], float(P[0]))
        acc = np.empty(3)
        GR.accel_symtop(y, K, BANDS.inertia, acc)
        SF.rhs_shape_fields(t, y, p, out)
        np.testing.assert_allclose(out, np.concatenate([y[3:], acc]), rtol=1e-12, atol=1e-24)
        assert np.all(out[3:5] != 0)


def test_the_wind_sees_absorbing_bands():
    """The absorbing shape: no specular, diffuse or thermal part on any face; the geometry and
    range unchanged; its k(u) is the cone-and-top shield's with all albedos 0."""
    dark = SF.absorbing(BANDS)
    for b in dark.shape.bands:
        for o in (b.front, b.back):
            assert (o.specular, o.diffuse, o.emissivity) == (0.0, 0.0, None)
    assert dark.u_range == BANDS.u_range
    black = st.FAME.replace(albedo_cone=0.0, albedo_top=0.0, diffuse_cone=0.0, diffuse_top=0.0)
    u = np.linspace(-0.99, -0.05, 9)
    ref = np.array([np.linalg.norm(st.torque(black, 0.0, math.acos(-x), 0.0, [0, 0, -1.0], 1.0))
                    for x in u])
    assert np.allclose(np.abs(dark.k(u, 1.0)) * np.sqrt(1 - u * u), ref, rtol=1e-12, atol=0)


@pytest.mark.parametrize("formulation", ["euler", "quaternion", "auto"])
def test_fame_from_bands_follows_fame_under_the_fields(fields, fame_fields, formulation):
    r = st.simulate(BANDS, Y0, DAY, fields, t_eval=TE, propagator=TIGHT, formulation=formulation)
    assert r.status == 0 and r.method.endswith("-fields")
    # measured 1.0e-12 rad (euler, auto: Euler throughout) and 3.6e-11 (quaternion): margin 5x
    assert np.max(np.abs(r.y - fame_fields.y)) < 2e-10
    assert r.drift["axial_rate"] < 1e-13


def test_a_shape_runs_on_where_the_shield_model_stops():
    """The flow turns the Sun angle past the cone's half-angle: st.FAME's fields model stops
    at shield_partly_lit, the band kernel holds the partly lit shield in closed form and runs
    on, until the Sun angle leaves the shape's range (90 deg: the underside would be lit)."""
    n = 400
    ang = np.radians(np.linspace(0.0, 70.0, n))
    ph = np.stack([np.zeros(n), -np.sin(ang), -np.cos(ang)], axis=1)      # Sun toward +Y
    s = PressureSeries(0.0, 60.0, np.full(n, 4.5e-6), ph, "radiation", {}, 0)
    env = st.PressureFields([s])
    y0 = [0.0, math.radians(35.0), 0.0, 0.0, 0.0, SPIN]                    # axis toward -Y
    a = st.simulate(st.FAME, y0, s.t_end, env)
    b = st.simulate(BANDS, y0, s.t_end, env)
    assert a.status == 1 and a.stop_reason == "shield_partly_lit"
    assert b.status == 1 and b.stop_reason == "sun_angle_above_range"
    assert b.t_final > a.t_final
    # where it stops the Sun angle is the range's end, 90 deg: u = z . p_body = 0
    _, ph_end = s.evaluate(np.array([b.t_final]), "cubic")
    u_end = st.body_direction(*b.y_final[:3], ph_end[0])[2]
    assert abs(u_end) < 1e-9, u_end              # measured 2.6e-14


def test_a_start_outside_the_range_and_a_bad_override_are_refused(fields):
    with pytest.raises(ValueError, match="y0: some field's Sun angle"):
        st.simulate(BANDS, [0.0, math.radians(95.0), 0.0, 0.0, 0.0, SPIN], 100.0, fields)
    bad = PressureSeries(0.0, 60.0, np.full(5, 1e-9), np.tile([0.0, 0.0, -1.0], (5, 1)),
                         "wind", {}, 0, albedo_override=0.5)
    with pytest.raises(ValueError, match="albedo_override must be None or 0"):
        SF.pack_params(BANDS, [bad], True, 1e-6, 2.0)


def test_beyond_the_grid_is_nan_not_extrapolated(fields):
    p = SF.pack_params(BANDS, fields.series, True, 1e-6, 2.0)
    out = np.empty(6)
    SF.rhs_shape_fields(fields.series[0].t_end + 10.0, np.array(Y0), p, out)
    assert np.all(np.isnan(out[3:]))
    with pytest.raises(ValueError, match="within every series' grid"):
        st.simulate(BANDS, Y0, 2 * DAY, fields)
