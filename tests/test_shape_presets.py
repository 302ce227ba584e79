"""Preset shapes, curved profiles as bands, and the TOML form of a shape."""
import math

import numpy as np
import pytest
import sympy as sp

import symtop_gen as st
from symtop_gen.models import shape_presets as SP
from symtop_gen.models.shape import from_spacecraft, profile_bands
from symtop_gen.models.shape_config import load_spacecraft, spacecraft_from_table


def test_presets_build_and_state_their_ranges():
    deg = {k: math.degrees(math.acos(-f().closed_form_range[1])) for k, f in SP.PRESETS.items()}
    assert deg["fame"] == pytest.approx(90.0) and deg["spherical_cap_shield"] == pytest.approx(90.0)
    assert 45.0 < deg["gaia_like_sunshield"] < 50.0         # covers Gaia's 45 deg Sun angle
    assert deg["spinner_with_flared_shield"] == pytest.approx(math.degrees(math.atan(1 / 1.5)))
    g = SP.gaia_like_sunshield()
    u = -math.cos(SP.GAIA_SUN_ANGLE)
    assert math.isfinite(g.k(u, 4.56e-6)) and SP.GAIA_SPIN_PERIOD == 21600.0
    K = st.torque(SP.fame(), 0.0, 0.6, 0.2, [0, 0, -1.0], 4.56e-6)
    assert np.allclose(K, st.torque(st.FAME, 0.0, 0.6, 0.2, [0, 0, -1.0], 4.56e-6), rtol=1e-13, atol=0)


def test_profile_bands_state_their_error_and_converge():
    z = sp.Symbol("z", real=True)
    devs, ks = [], []
    for n in (8, 16, 32, 64):
        sc = SP.spherical_cap_shield(n)
        devs.append(SP.spherical_cap_deviation(n))
        ks.append(sc.k(-0.5, 1.0))
    assert all(0.2 < devs[i + 1] / devs[i] < 0.3 for i in range(3))   # chord sagitta ~ 1/n^2
    d = np.abs(np.diff(ks))
    assert all(0.2 < d[i + 1] / d[i] < 0.3 for i in range(2))         # k converges as 1/n^2
    bands, dev = profile_bands(0.5 * sp.sqrt(z + 1.0), z, (-1.0, 1.0), tolerance=1e-3)
    assert dev <= 1e-3 and len(bands) >= 4
    bands, dev = profile_bands(lambda x: 1.0 + 0.0 * x, None, (0.5, -0.5), n=1)
    assert dev < 1e-15 and bands[0].p0 == (1.0, 0.5)


@pytest.mark.parametrize("kw, match", [
    ({"r": sp.sqrt(sp.Symbol("z", real=True) - 0.5), "z_range": (0.0, 1.0), "n": 4}, "a function r"),
    ({"r": -sp.Symbol("z", real=True), "z_range": (0.2, 1.0), "n": 4}, ">= 0"),
    ({"r": sp.Symbol("z", real=True), "z_range": (1.0, 1.0), "n": 4}, "z_start != z_end"),
    ({"r": sp.Symbol("z", real=True), "z_range": (0.1, 1.0), "n": 0}, "n must be an integer"),
    ({"r": sp.Symbol("z", real=True), "z_range": (0.1, 1.0)}, "exactly one"),
    ({"r": sp.Symbol("z", real=True) * sp.Symbol("a"), "z_range": (0.1, 1.0), "n": 3}, "depend on z only"),
])
def test_profile_bands_refuse_bad_input(kw, match):
    z = sp.Symbol("z", real=True)
    with pytest.raises(ValueError, match=match):
        profile_bands(kw.pop("r"), z, **kw)


FAME_TOML = """
[shape]
I_xy = 109.1
I_z = 145.5

[[shape.band]]
p0 = [0.0, 0.5]
p1 = [0.8, 0.5]
specular = 0.1

[[shape.band]]
p0 = [0.8, 0.5]
p1 = [1.6, {zb!r}]
specular = 0.3
"""


def test_toml_form_gives_the_same_spacecraft(tmp_path):
    f = st.FAME
    zb = f.h - (f.b - f.a) * math.cos(f.alpha) / math.sin(f.alpha)
    p = tmp_path / "fame.toml"
    p.write_text(FAME_TOML.format(zb=zb))
    sc = load_spacecraft(p)
    assert sc.shape.digest() == from_spacecraft(f).shape.digest()
    assert (sc.I_xy, sc.I_z) == (f.I_xy, f.I_z)
    g = spacecraft_from_table({"preset": "gaia_like_sunshield", "I_z": 3100})
    assert g.I_z == 3100.0 and g.I_xy == SP.gaia_like_sunshield().I_xy
    e = spacecraft_from_table({"I_xy": 1.0, "I_z": 1.0, "band": [
        {"p0": [0, 0.2], "p1": [1, 0.2], "emissivity": 0.8,
         "back": {"specular": 0.1, "emissivity": 0.3}}, {"p0": [1, 0.2], "p1": [0, -0.2]}]})
    assert e.shape.bands[0].back.emissivity == 0.3


@pytest.mark.parametrize("table, match", [
    ({"I_xy": 1.0, "I_z": 1.0, "band": [{"p0": [0, 0], "p1": [1, 0], "specularr": 0.1}]},
     r"shape.band\[0\]: unknown key"),
    ({"I_xy": 1.0, "I_z": 1.0, "band": [{"p0": [0, 0]}]}, r"shape.band\[0\].p1 is missing"),
    ({"I_xy": 1.0, "I_z": 1.0, "band": [{"p0": [0, 0], "p1": [1, 0, 3]}]}, r"p1 must be \[r, z\]"),
    ({"I_xy": 1.0, "I_z": 1.0, "band": [{"p0": [0, 0], "p1": [1, "x"]}]}, r"p1\[1\] must be a number"),
    ({"I_xy": 1.0, "I_z": 1.0, "band": [{"p0": [-1, 0], "p1": [1, 0]}]}, r"shape.band\[0\]: p0: the radius"),
    ({"I_xy": 1.0, "I_z": 1.0, "band": [{"p0": [0, 0], "p1": [1, 0], "back": {"diffuse": 2.0}}]},
     r"shape.band\[0\].back: diffuse must be in"),
    ({"I_xy": 1.0, "I_z": 1.0}, "at least one"),
    ({"I_z": 1.0, "band": [{"p0": [0, 0], "p1": [1, 0]}]}, "shape.I_xy is missing"),
    ({"preset": "hubble"}, "shape.preset must be one of"),
    ({"preset": "fame", "band": []}, "not both"),
    ({"I_xy": 1.0, "I_z": 1.0, "colour": "red"}, "unknown key"),
])
def test_toml_form_names_every_bad_key(table, match):
    with pytest.raises(ValueError, match=match):
        spacecraft_from_table(table)


def test_toml_file_errors(tmp_path):
    p = tmp_path / "x.toml"
    p.write_text("[shape\n")
    with pytest.raises(ValueError, match="not valid TOML"):
        load_spacecraft(p)
    p.write_text("[model]\n")
    with pytest.raises(ValueError, match=r"no \[shape\] table"):
        load_spacecraft(p)
