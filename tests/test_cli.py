import subprocess
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent


def run(*args, cwd):
    return subprocess.run([sys.executable, "-m", "symtop_gen.cli", *args], cwd=cwd,
                          capture_output=True, text=True)


def test_simulate_writes_npz(tmp_path):
    cfg = tmp_path / "c.toml"
    cfg.write_text('[spacecraft]\nalpha = 1.5\n[initial]\ntheta_deg = 35.0\n[integrator]\nn_out = 11\n')
    out = tmp_path / "o.npz"
    r = run("simulate", "--config", str(cfg), "--days", "0.5", "--out", str(out), cwd=ROOT)
    assert r.returncode == 0, r.stderr
    d = np.load(out)
    assert d["y"].shape == (6, 11)


def test_malformed_toml_exit_2_writes_nothing(tmp_path):
    cfg = tmp_path / "c.toml"
    cfg.write_text("[spacecraft\nalpha = ")
    out = tmp_path / "o.npz"
    r = run("simulate", "--config", str(cfg), "--days", "1", "--out", str(out), cwd=ROOT)
    assert r.returncode == 2 and not out.exists()
    assert len(r.stderr.strip().splitlines()) == 1 and "malformed TOML" in r.stderr


def test_invalid_parameter_exit_2(tmp_path):
    cfg = tmp_path / "c.toml"
    cfg.write_text("[spacecraft]\nalbedo_cone = 3.0\n")
    out = tmp_path / "o.npz"
    r = run("simulate", "--config", str(cfg), "--days", "1", "--out", str(out), cwd=ROOT)
    assert r.returncode == 2 and not out.exists() and "albedo_cone must be in [0, 1]" in r.stderr


# ------------------------------------------------------------------ configs searched by Hypothesis
from hypothesis import given  # noqa: E402
from hypothesis import strategies as hs  # noqa: E402

from symtop_gen.cli import SCHEMA, ConfigError, build_run, read_config  # noqa: E402

TOML_VALUE = hs.one_of(hs.booleans(), hs.integers(-10 ** 6, 10 ** 12),
                       hs.floats(allow_nan=False, allow_infinity=False, width=64),
                       hs.text(alphabet="abcxyz_", max_size=8),
                       hs.lists(hs.floats(-2, 2), max_size=4),
                       hs.sampled_from(["fixed_sun", "sunline", "fields", "euler", "quaternion",
                                        "kepler", "circular", "taylor", "exact", "scipy", "stop"]))


def _toml(cfg):
    def val(v):
        if isinstance(v, bool):
            return "true" if v else "false"
        if isinstance(v, str):
            return '"%s"' % v
        if isinstance(v, list):
            return "[" + ", ".join(val(x) for x in v) + "]"
        return repr(v)
    return "".join(f"[{t}]\n" + "".join(f"{k} = {val(v)}\n" for k, v in kv.items())
                   for t, kv in cfg.items())


@hs.composite
def configs(draw):
    tables = draw(hs.lists(hs.sampled_from(sorted(SCHEMA) + ["bogus"]), max_size=4, unique=True))
    cfg = {}
    for t in tables:
        keys = sorted(SCHEMA.get(t, {})) + ["nonsense"]
        cfg[t] = {k: draw(TOML_VALUE) for k in draw(hs.lists(hs.sampled_from(keys), max_size=3,
                                                              unique=True))}
    return cfg


@given(configs())
def test_any_config_is_accepted_or_names_the_key(tmp_path_factory, cfg):
    """Any config either builds a run or raises ConfigError naming a table or key it has."""
    path = tmp_path_factory.mktemp("cfg") / "c.toml"
    path.write_text(_toml(cfg))
    try:
        build_run(read_config(path), 0.01)
    except ConfigError as e:
        msg = str(e)
        named = [t for t in cfg if t in msg] + [k for kv in cfg.values() for k in kv if k in msg]
        assert named, msg


def test_hostile_config_values_exit_2_and_write_nothing(tmp_path):
    out = tmp_path / "o.npz"
    for body in ("[initial]\nspin_period = 0.0\n", "[integrator]\nn_out = 1e12\n",
                 "[integrator]\nrtol = -1.0\n", "[pressure]\np_hat = [0, 0, 2.0]\n",
                 "[model]\nenvironment = \"moon\"\n", "[orbit]\ntype = \"kepler\"\n",
                 "[integrator]\npropagator = \"exact\"\nrtol = 1e-10\n", "[spacecraft]\nb = 0.1\n"):
        cfg = tmp_path / "c.toml"
        cfg.write_text(body)
        r = run("simulate", "--config", str(cfg), "--days", "1", "--out", str(out), cwd=tmp_path)
        assert r.returncode == 2 and not out.exists(), (body, r.stderr)
        assert len(r.stderr.strip().splitlines()) == 1, r.stderr


def test_csv_output_and_plot_and_sunline_model(tmp_path):
    cfg = tmp_path / "c.toml"
    cfg.write_text('[model]\nenvironment = "sunline"\n[orbit]\ntype = "kepler"\n'
                   '[integrator]\nn_out = 21\n')
    out, png = tmp_path / "o.csv", tmp_path / "o.png"
    r = run("simulate", "--config", str(cfg), "--days", "2", "--out", str(out), "--plot",
            str(png), cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    head = out.read_text().splitlines()[0]
    assert head == "t [s],phi [rad],theta [rad],psi [rad],dphi [rad/s],dtheta [rad/s],dpsi [rad/s]"
    assert np.loadtxt(out, delimiter=",", skiprows=1).shape == (21, 7)
    assert png.stat().st_size > 10000


def test_taylor_ensemble_from_config(tmp_path):
    cfg = tmp_path / "c.toml"
    cfg.write_text('[integrator]\npropagator = "taylor"\ntol = 1e-14\nn_out = 5\n'
                   '[ensemble]\nmembers = 3\ntheta_sigma_deg = 0.01\n')
    out = tmp_path / "o.npz"
    r = run("simulate", "--config", str(cfg), "--days", "1", "--out", str(out), cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert np.load(out)["y"].shape == (3, 6, 5)


SHAPE_TOML = """
[shape]
I_xy = 109.1
I_z = 145.5
[[shape.band]]
p0 = [0.0, 0.5]
p1 = [0.8, 0.5]
specular = 0.1
[[shape.band]]
p0 = [0.8, 0.5]
p1 = [1.6, 0.3589384154332279]
specular = 0.3
[initial]
theta_deg = 35.0
[integrator]
n_out = 11
"""


def test_simulate_a_shape_from_its_shape_table(tmp_path):
    """[shape] with [[shape.band]] tables: FAME built from bands runs as st.FAME does."""
    cfg = tmp_path / "s.toml"
    cfg.write_text(SHAPE_TOML)
    ref = tmp_path / "f.toml"
    ref.write_text("[initial]\ntheta_deg = 35.0\n[integrator]\nn_out = 11\n")
    out, out_ref = tmp_path / "s.npz", tmp_path / "f.npz"
    r = run("simulate", "--config", str(cfg), "--days", "0.5", "--out", str(out), cwd=ROOT)
    assert r.returncode == 0, r.stderr
    r = run("simulate", "--config", str(ref), "--days", "0.5", "--out", str(out_ref), cwd=ROOT)
    assert r.returncode == 0, r.stderr
    # the band kernel vs the cone-and-top closed forms at the default tolerance 1e-10: measured
    # 2e-13 rad over half a day (margin 5000x: the bound is the run's tolerance)
    assert np.max(np.abs(np.load(out)["y"] - np.load(out_ref)["y"])) < 1e-9


def test_a_bad_shape_table_is_named(tmp_path):
    cfg = tmp_path / "s.toml"
    cfg.write_text(SHAPE_TOML.replace("p1 = [0.8, 0.5]", "p1 = [0.0, 0.5]"))
    out = tmp_path / "s.npz"
    r = run("simulate", "--config", str(cfg), "--days", "0.5", "--out", str(out), cwd=ROOT)
    assert r.returncode == 2 and not out.exists() and "[shape]" in r.stderr
    assert "band[0]" in r.stderr
    both = tmp_path / "b.toml"
    both.write_text("[spacecraft]\nalpha = 1.0\n" + SHAPE_TOML)
    r = run("simulate", "--config", str(both), "--days", "0.5", "--out", str(out), cwd=ROOT)
    assert r.returncode == 2 and "not both" in r.stderr


def test_check_a_shape_writes_its_checks(tmp_path):
    """symtop check --spacecraft: the closed form against a direct quadrature, the torque's
    direction, k continuous at the breakpoints and the energy along a run, printed and written."""
    cfg = tmp_path / "s.toml"
    cfg.write_text(SHAPE_TOML)
    r = run("check", "--spacecraft", str(cfg), "--out", str(tmp_path / "rep"), cwd=ROOT)
    assert r.returncode == 0, r.stderr
    text = (tmp_path / "rep" / "shape_check_report.md").read_text()
    assert text.rstrip("\n") == r.stdout.rstrip("\n") and "all checks pass" in text
    for what in ("direct quadrature of every exposed face", "z_hat x p_body",
                 "continuous at the 1 interior breakpoint", "energy T + V(u)",
                 "shadow table", "vs the direct integral with ray tests"):
        assert what in text
    # 6 checks of the closed forms and the run, 2 of the shadow table past 90 deg (a shape of
    # bands models its shadows unless shadows = false)
    assert text.count("| ok |") == 8
    bad = tmp_path / "b.toml"
    bad.write_text(SHAPE_TOML.replace("specular = 0.3", "specular = 1.3"))
    r = run("check", "--spacecraft", str(bad), "--out", str(tmp_path / "rep2"), cwd=ROOT)
    assert r.returncode == 2 and "shape.band[1]" in r.stderr and "specular" in r.stderr
    assert not (tmp_path / "rep2").exists()
