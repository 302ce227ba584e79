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
