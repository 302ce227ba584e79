"""``symtop`` command line: ``symtop check`` and ``symtop simulate``.

Bad input (a malformed or invalid TOML file, out-of-range parameters) gives a one-line message
on stderr and exit status 2, and writes nothing.
"""
import argparse
import math
import sys
from pathlib import Path

import numpy as np

try:
    import tomllib
except ImportError:  # pragma: no cover - Python < 3.11
    import tomli as tomllib


class ConfigError(ValueError):
    pass


def load_config(path):
    """Spacecraft, initial state, pressure from a TOML file (see README, 'Configuration')."""
    import symtop_gen as st
    from symtop_gen.generated.constants import RADIATION_PRESSURE_1AU
    try:
        cfg = tomllib.loads(Path(path).read_text())
    except FileNotFoundError:
        raise ConfigError(f"config: no such file {path}") from None
    except tomllib.TOMLDecodeError as e:
        raise ConfigError(f"config: malformed TOML in {path}: {e}") from None
    known = {"spacecraft", "initial", "pressure", "integrator"}
    unknown = set(cfg) - known
    if unknown:
        raise ConfigError(f"config: unknown table(s) {sorted(unknown)}; valid: {sorted(known)}")
    scd = cfg.get("spacecraft", {})
    base = st.FAME.as_dict() if scd.pop("preset", "FAME") == "FAME" else {}
    unknown = set(scd) - set(st.FAME.as_dict())
    if unknown:
        raise ConfigError(f"config: unknown spacecraft key(s) {sorted(unknown)}")
    base.update(scd)
    sc = st.Spacecraft(**base)
    ini = cfg.get("initial", {})
    spin = 2 * math.pi / float(ini.get("spin_period", st.FAME_SPIN_PERIOD))
    y0 = np.array([math.radians(float(ini.get("phi_deg", 0.0))),
                   math.radians(float(ini.get("theta_deg", math.degrees(st.FAME_SUN_ANGLE)))),
                   math.radians(float(ini.get("psi_deg", 0.0))),
                   float(ini.get("dphi", 0.0)), float(ini.get("dtheta", 0.0)),
                   float(ini.get("dpsi", spin))])
    pr = cfg.get("pressure", {})
    p_hat = np.array(pr.get("p_hat", [0.0, 0.0, -1.0]), dtype=float)
    P = float(pr.get("P", RADIATION_PRESSURE_1AU))
    it = cfg.get("integrator", {})
    return sc, y0, p_hat, P, float(it.get("rtol", 1e-10)), float(it.get("atol", 1e-12)), \
        int(it.get("n_out", 1000))


def cmd_simulate(args):
    import symtop_gen as st
    sc, y0, p_hat, P, rtol, atol, n_out = load_config(args.config)
    if not (args.days > 0 and math.isfinite(args.days)):
        raise ConfigError(f"--days must be > 0, got {args.days}")
    T = args.days * 86400.0
    out = Path(args.out)
    if out.suffix != ".npz":
        raise ConfigError(f"--out must end in .npz, got {out}")
    t_eval = np.linspace(0.0, T, max(2, n_out))
    r = st.simulate(sc, y0, T, p_hat, P, rtol=rtol, atol=atol, t_eval=t_eval)
    out.parent.mkdir(parents=True, exist_ok=True)
    np.savez(out, t=r.t, y=r.y, status=r.status, message=r.message,
             spacecraft=str(sc.as_dict()), p_hat=p_hat, P=P)
    print(f"{r.message}; {r.n_steps} steps; wrote {out}")
    return 0 if r.status >= 0 else 1


def main(argv=None):
    ap = argparse.ArgumentParser(prog="symtop")
    sub = ap.add_subparsers(dest="cmd", required=True)
    sub.add_parser("check", help="verify the memo's equations and the dynamics (make check)")
    s = sub.add_parser("simulate", help="integrate the equations of motion")
    s.add_argument("--config", required=True, help="TOML file")
    s.add_argument("--days", type=float, required=True)
    s.add_argument("--out", required=True, help="output .npz")
    r = sub.add_parser("results", help="write build/results/report.md (make results; --quick, "
                       "--full, --seed N, ...)", add_help=False)
    r.add_argument("rest", nargs=argparse.REMAINDER)
    argv = sys.argv[1:] if argv is None else list(argv)
    if argv[:1] == ["results"]:     # its options go to symtop_gen.analysis.report unparsed
        argv = ["results", "--"] + argv[1:]
    args = ap.parse_args(argv)
    try:
        if args.cmd == "check":
            from symtop_gen.verify.check import main as check_main
            return check_main([])
        if args.cmd == "results":
            from symtop_gen.analysis.report import main as results_main
            return results_main(args.rest[1:] if args.rest[:1] == ["--"] else args.rest)
        return cmd_simulate(args)
    except (ConfigError, ValueError, TypeError) as e:
        print(f"symtop: error: {e}".splitlines()[0], file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
