"""The time-dependent multi-field right-hand side (symtop_gen.models.fields)."""
import math

import numpy as np
import pytest

import symtop_gen as st
from symtop_gen.generated import symtop_rhs as GR
from symtop_gen.models import fields as MF
from symtop_gen.environment.pressure import DAY, PressureSeries, RadiationField, SolarWindField

SC = st.FAME
W = 2 * math.pi / st.FAME_SPIN_PERIOD


@pytest.fixture(scope="module")
def series():
    T = 0.5 * DAY
    return [RadiationField().realize(0.0, T, 300.0, 11), SolarWindField().realize(0.0, T, 300.0, 12)]


def reference_rhs(t, y, fields):
    """Python evaluation: PressureSeries.evaluate + st.torque per field + generated accel."""
    K = np.zeros(3)
    for s in fields:
        P, ph = s.evaluate(np.array([t]), "cubic")
        sc = SC if s.albedo_override is None else SC.replace(
            albedo_cone=0.0, albedo_top=0.0, diffuse_cone=0.0, diffuse_top=0.0)
        K += st.torque(sc, y[0], y[1], y[2], ph[0], float(P[0]))
    acc = np.empty(3)
    GR.accel_symtop(y, K, SC.inertia, acc)
    return np.concatenate([y[3:], acc])


def test_rhs_fields_matches_reference(series):
    p = MF.pack_params(SC, series)
    rng = np.random.default_rng(3)
    out = np.empty(6)
    for _ in range(20):
        t = rng.uniform(0, series[0].t_end)
        y = np.array([rng.uniform(-3, 3), rng.uniform(0.3, 0.9), rng.uniform(-3, 3),
                      rng.normal() * 1e-5, rng.normal() * 1e-6, W * rng.uniform(0.5, 2)])
        MF.rhs_fields(t, y, p, out)
        ref = reference_rhs(t, y, series)
        np.testing.assert_allclose(out, ref, rtol=1e-11, atol=1e-22)
        assert np.any(out[3:] != 0)


def test_wind_uses_absorbed_optics(series):
    p = MF.pack_params(SC, series)
    g_rad = p[MF.HEADER:MF.HEADER + 8]
    g_wind = p[MF.HEADER + MF.PER_FIELD:MF.HEADER + MF.PER_FIELD + 8]
    np.testing.assert_array_equal(g_rad, SC.geom)
    np.testing.assert_array_equal(g_wind[:4], SC.geom[:4])
    np.testing.assert_array_equal(g_wind[4:], 0.0)


def test_constant_single_field_equals_fused_rhs():
    n = 50
    s = PressureSeries(0.0, 100.0, np.full(n, 4.5e-6), np.tile([0.0, 0.0, -1.0], (n, 1)),
                       "radiation", {}, 0)
    p = MF.pack_params(SC, [s])
    y = np.array([0.3, 0.6, 1.0, 1e-5, 2e-7, W])
    out = np.empty(6)
    MF.rhs_fields(1234.5, y, p, out)
    np.testing.assert_allclose(out, st.rhs(0.0, y, SC, np.array([0.0, 0.0, -1.0]), 4.5e-6),
                               rtol=1e-12, atol=1e-24)


def test_simulate_fields_runs_and_validates(series):
    y0 = np.array([0.0, st.FAME_SUN_ANGLE, 0.0, 0.0, 0.0, W])
    r = st.simulate_fields(SC, y0, 3600.0, series, t_eval=np.linspace(0, 3600.0, 5))
    assert r.status == 0 and r.stop_reason is None and r.y.shape == (6, 5)
    with pytest.raises(ValueError, match="within every series' grid"):
        st.simulate_fields(SC, y0, series[0].t_end + 1.0, series)
    with pytest.raises(ValueError, match="non-empty"):
        st.simulate_fields(SC, y0, 100.0, [])
    with pytest.raises(ValueError, match="t_end"):
        st.simulate_fields(SC, y0, -1.0, series)


def test_beyond_grid_is_nan_not_extrapolated(series):
    p = MF.pack_params(SC, series)
    out = np.empty(6)
    y = np.array([0.0, 0.6, 0.0, 0.0, 0.0, W])
    MF.rhs_fields(series[0].t_end + 10.0, y, p, out)
    assert np.all(np.isnan(out[3:]))


def test_stops_when_shield_partly_lit():
    # the flow direction turns away from the Sun line: the Sun angle grows past alpha = 80 deg
    n = 200
    ang = np.radians(np.linspace(0.0, 70.0, n))
    ph = np.stack([np.zeros(n), -np.sin(ang), -np.cos(ang)], axis=1)   # Sun toward +Y
    s = PressureSeries(0.0, 60.0, np.full(n, 4.5e-6), ph, "radiation", {}, 0)
    y0 = np.array([0.0, math.radians(35.0), 0.0, 0.0, 0.0, W])   # axis tilted toward -Y
    r = st.simulate_fields(SC, y0, s.t_end, [s])
    assert r.status == 1 and r.stop_reason == "shield_partly_lit"
    assert r.t_final < s.t_end
