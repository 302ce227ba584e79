"""``symtop`` command line: ``symtop simulate``, ``symtop check``, ``symtop results``.

``symtop simulate --config run.toml --days 30 --out run.npz [--plot run.png]`` runs any model
with any propagator the TOML file names (see :data:`SCHEMA` and the documentation's CLI page).
The output format follows the extension: ``.npz`` or ``.csv`` (a header naming each column and
its unit).  Bad input (a malformed TOML file, an unknown table or key, a value out of range)
gives a one-line message naming the key on stderr and exit status 2, and writes nothing.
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
    """An invalid configuration or command-line value (exit status 2)."""


# ------------------------------------------------------------------ the configuration schema
def _real(lo=-math.inf, hi=math.inf, lo_open=False, hi_open=False):
    def check(key, v):
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise ConfigError(f"{key} must be a number, got {v!r}")
        v = float(v)
        bad = (not math.isfinite(v) or v < lo or v > hi or (lo_open and v == lo)
               or (hi_open and v == hi))
        if bad:
            rng = f"{'(' if lo_open else '['}{lo:g}, {hi:g}{')' if hi_open else ']'}"
            raise ConfigError(f"{key} must be in {rng}, got {v!r}")
        return v
    return check


def _integer(lo, hi):
    def check(key, v):
        if isinstance(v, bool) or not isinstance(v, int) or not lo <= v <= hi:
            raise ConfigError(f"{key} must be an integer in [{lo}, {hi}], got {v!r}")
        return v
    return check


def _choice(*options):
    def check(key, v):
        if v not in options:
            raise ConfigError(f"{key} must be one of {list(options)}, got {v!r}")
        return v
    return check


def _boolean(key, v):
    if not isinstance(v, bool):
        raise ConfigError(f"{key} must be true or false, got {v!r}")
    return v


def _vector3(key, v):
    if not (isinstance(v, list) and len(v) == 3):
        raise ConfigError(f"{key} must be a list of 3 numbers, got {v!r}")
    return [_real()(f"{key}[{i}]", x) for i, x in enumerate(v)]


def _sources(key, v):
    ok = ("radiation", "wind")
    if not (isinstance(v, list) and v and all(s in ok for s in v) and len(set(v)) == len(v)):
        raise ConfigError(f"{key} must be a non-empty list of distinct names from {list(ok)}, "
                          f"got {v!r}")
    return v


_ANY = _real()
_POS = _real(0.0, math.inf, lo_open=True)
_FRACTION = _real(0.0, 1.0)
SCHEMA = {
    "model": {"environment": _choice("fixed_sun", "sunline", "fields"),
              "formulation": _choice("euler", "quaternion", "auto")},
    "spacecraft": {"preset": _choice("FAME"), "a": _POS, "b": _POS, "h": _ANY,
                   "alpha": _real(0.0, math.pi / 2, lo_open=True), "albedo_cone": _FRACTION,
                   "albedo_top": _FRACTION, "diffuse_cone": _FRACTION, "diffuse_top": _FRACTION,
                   "I_xy": _POS, "I_z": _POS, "I_x": _POS, "I_y": _POS},
    "initial": {"phi_deg": _ANY, "theta_deg": _real(0.0, 180.0), "psi_deg": _ANY,
                "dphi": _ANY, "dtheta": _ANY, "dpsi": _ANY,
                "spin_period": _real(0.0, math.inf, lo_open=True)},
    "pressure": {"p_hat": _vector3, "P": _real(0.0, 1.0)},
    "orbit": {"type": _choice("circular", "kepler"), "eccentricity": _real(0.0, 0.9),
              "mean_anomaly0": _ANY, "year": _POS},
    "fields": {"sources": _sources, "seed": _integer(0, 2 ** 63 - 1),
               "dt": _real(1.0, 86400.0), "cubic": _boolean},
    "ensemble": {"members": _integer(1, 100000), "seed": _integer(0, 2 ** 63 - 1),
                 "theta_sigma_deg": _real(0.0, 10.0), "P_sigma": _real(0.0, 0.5)},
    "integrator": {"propagator": _choice("dop853", "taylor", "scipy", "exact"),
                   "rtol": _real(1e-16, 1.0, hi_open=True), "atol": _real(1e-30, 1.0),
                   "tol": _real(1e-19, 1e-3), "max_steps": _integer(1, 10 ** 10),
                   "partly_lit": _choice("continue", "stop"), "state": _choice("plain", "scaled"),
                   "n_out": _integer(2, 10 ** 6)},
}


def read_config(path):
    """The TOML file as validated tables {table: {key: value}} (ConfigError naming the key)."""
    try:
        cfg = tomllib.loads(Path(path).read_text())
    except FileNotFoundError:
        raise ConfigError(f"config: no such file {path}") from None
    except (OSError, UnicodeDecodeError) as e:
        raise ConfigError(f"config: cannot read {path}: {e}") from None
    except tomllib.TOMLDecodeError as e:
        raise ConfigError(f"config: malformed TOML in {path}: {e}") from None
    shape = cfg.pop("shape", None)          # a spacecraft of bands: shape_config checks it
    unknown = sorted(set(cfg) - set(SCHEMA))
    if unknown:
        raise ConfigError(f"config: unknown table [{unknown[0]}]; valid: {sorted(SCHEMA)}")
    out = {}
    for table, keys in SCHEMA.items():
        got = cfg.get(table, {})
        if not isinstance(got, dict):
            raise ConfigError(f"config: {table} must be a table [{table}], got {got!r}")
        bad = sorted(set(got) - set(keys))
        if bad:
            raise ConfigError(f"config: unknown key [{table}] {bad[0]}; valid: {sorted(keys)}")
        out[table] = {k: keys[k](f"[{table}] {k}", v) for k, v in got.items()}
    out["shape"] = shape
    return out


def build_run(cfg, days):
    """(model or models, y0 or y0s, t_end, t_eval, propagator, formulation) of a config."""
    import symtop_gen as st
    from symtop_gen.generated.constants import RADIATION_PRESSURE_1AU
    scd = dict(cfg["spacecraft"])
    scd.pop("preset", None)
    I_x, I_y = scd.pop("I_x", None), scd.pop("I_y", None)
    if cfg.get("shape") is not None:
        if cfg["spacecraft"]:
            raise ConfigError("config: give the spacecraft as [spacecraft] (the memo's shield) "
                              "or as [shape] (bands), not both")
        from symtop_gen.models.shape_config import spacecraft_from_table
        try:
            sc = spacecraft_from_table(cfg["shape"])
        except ValueError as e:
            raise ConfigError(f"config: [shape] {e}") from None
    else:
        try:
            sc = st.FAME.replace(**scd)
            if I_x is not None or I_y is not None:
                sc = st.GeneralSpacecraft.from_spacecraft(sc, I_x=I_x, I_y=I_y)
        except ValueError as e:
            raise ConfigError(f"config: [spacecraft] {e}") from None
    ini = cfg["initial"]
    spin = 2 * math.pi / ini.get("spin_period", st.FAME_SPIN_PERIOD)
    y0 = np.array([math.radians(ini.get("phi_deg", 0.0)),
                   math.radians(ini.get("theta_deg", math.degrees(st.FAME_SUN_ANGLE))),
                   math.radians(ini.get("psi_deg", 0.0)), ini.get("dphi", 0.0),
                   ini.get("dtheta", 0.0), ini.get("dpsi", spin)])
    pr = cfg["pressure"]
    p_hat = np.array(pr.get("p_hat", [0.0, 0.0, -1.0]))
    P = pr.get("P", RADIATION_PRESSURE_1AU)
    T = days * 86400.0
    it = cfg["integrator"]
    kind = it.get("propagator", "dop853")
    opts = {k: it[k] for k in ("rtol", "atol", "max_steps", "partly_lit", "state") if k in it}
    if kind in ("taylor", "exact") and opts:
        raise ConfigError(f"config: [integrator] {sorted(opts)[0]} does not apply to propagator "
                          f"{kind!r}")
    if "tol" in it and kind != "taylor":
        raise ConfigError("config: [integrator] tol applies to propagator 'taylor' only")
    env_kind = cfg["model"].get("environment", "fixed_sun")
    for table, needs in (("orbit", "sunline"), ("fields", "fields")):
        if cfg[table] and env_kind != needs:
            raise ConfigError(f"config: [{table}] applies to [model] environment = {needs!r}, "
                              f"got {env_kind!r}")
    try:
        prop = {"dop853": lambda: st.DOP853(**opts), "scipy": lambda: st.SciPy(**opts),
                "taylor": lambda: st.Taylor(**({"tol": it["tol"]} if "tol" in it else {})),
                "exact": lambda: st.Exact()}[kind]()
    except ValueError as e:
        raise ConfigError(f"config: [integrator] {e}") from None
    ens = cfg["ensemble"]
    N = ens.get("members", 1)
    rng = np.random.default_rng(ens.get("seed", 0))
    y0s = np.tile(y0, (N, 1))
    Ps = np.full(N, P)
    if N > 1:
        y0s[:, 1] += np.radians(ens.get("theta_sigma_deg", 0.0)) * rng.standard_normal(N)
        Ps *= 1.0 + ens.get("P_sigma", 0.0) * rng.standard_normal(N)
        Ps = np.maximum(Ps, 0.0)

    def environment(i):
        if env_kind == "fixed_sun":
            return st.FixedSun(p_hat, Ps[i])
        if env_kind == "sunline":
            o = cfg["orbit"]
            return st.SunLine(p_hat, Ps[i], orbit=o.get("type", "circular"),
                              eccentricity=o.get("eccentricity"),
                              mean_anomaly0=o.get("mean_anomaly0", 0.0), year=o.get("year"))
        from symtop_gen.environment.pressure import RadiationField, SolarWindField
        f = cfg["fields"]
        dt, seed = f.get("dt", 60.0), f.get("seed", 0) + i
        series = []
        for k, s in enumerate(f.get("sources", ["radiation", "wind"])):
            field_ = RadiationField(P_1au=Ps[i]) if s == "radiation" else SolarWindField()
            series.append(field_.realize(0.0, T + 2 * dt, dt, seed * 2 + k))
        return st.PressureFields(series, cubic=f.get("cubic", True))

    try:
        models = [st.Model(sc, environment(i)) for i in range(N)]
    except ValueError as e:
        raise ConfigError(f"config: {e}") from None
    t_eval = np.linspace(0.0, T, it.get("n_out", 1000))
    form = cfg["model"].get("formulation", "euler")
    if N == 1:
        return models[0], y0, T, t_eval, prop, form
    return models, y0s, T, t_eval, prop, form


OUTPUTS = (".npz", ".csv")


def cmd_simulate(args):
    import symtop_gen as st
    if not (math.isfinite(args.days) and args.days > 0):
        raise ConfigError(f"--days must be a finite number > 0, got {args.days}")
    out = Path(args.out)
    if out.suffix.lower() not in OUTPUTS:
        raise ConfigError(f"--out must end in one of {list(OUTPUTS)}, got {out}")
    if args.plot is not None and Path(args.plot).suffix.lower() not in (".png", ".pdf", ".svg"):
        raise ConfigError(f"--plot must end in .png, .pdf or .svg, got {args.plot}")
    model, y0, T, t_eval, prop, form = build_run(read_config(args.config), args.days)
    progress = bool(np.ndim(y0) == 2 and sys.stderr.isatty())
    try:
        r = st.simulate(model, y0, T, t_eval=t_eval, propagator=prop, formulation=form,
                        progress=progress)
    except ValueError as e:
        raise ConfigError(f"config: {e}") from None
    out.parent.mkdir(parents=True, exist_ok=True)
    (r.to_csv if out.suffix.lower() == ".csv" else r.to_npz)(out)
    if args.plot is not None:
        Path(args.plot).parent.mkdir(parents=True, exist_ok=True)
        r.plot(args.plot)
    msg = r.message if not r.is_ensemble else f"{len(r)} members, {int(np.sum(r.status == 0))} reached t_end"
    print(f"{msg}; {r.propagator!r}; wrote {out}" + (f" and {args.plot}" if args.plot else ""))
    return 0 if np.all(np.asarray(r.status) >= 0) else 1


def cmd_cache(args):
    """``symtop cache [--clear | --prune DAYS | --precompile [--only NAME ...]]``."""
    from symtop_gen.propagators import specialise as SP
    if args.precompile:
        from symtop_gen.precompile import precompile
        print("compiling the cores of the documented models (symtop_gen/precompile.py):")
        t = sum(dt for _, dt in precompile(only=args.only))
        print(f"done in {t:.0f} s")
    elif args.only:
        raise ValueError("--only goes with --precompile")
    elif args.clear:
        n, b = SP.clear_cache()
        print(f"removed {n} cached cores ({b / 1e6:.1f} MB)")
    elif args.prune is not None:
        if not (math.isfinite(args.prune) and args.prune >= 0):
            raise ValueError(f"--prune must be a number of days >= 0, got {args.prune}")
        n, b = SP.prune_cache(max_age_days=args.prune)
        print(f"removed {n} cached cores unused for {args.prune:g} days ({b / 1e6:.1f} MB)")
    info = SP.cache_info()
    print(f"cache {info['dir']}: {info['modules']} cores, {info['bytes'] / 1e6:.1f} MB "
          f"(cores unused for {SP.MAX_AGE_DAYS:g} days are removed automatically)")
    return 0


def cmd_check_shape(args):
    """``symtop check --spacecraft my.toml``: the checks of that [shape] (verify.shapes.
    shape_checks), printed and written to OUT/shape_check_report.md; exit 0 iff all pass."""
    from symtop_gen.models.shape_config import load_spacecraft
    from symtop_gen.verify.shapes import shape_checks, shape_checks_markdown
    sc = load_spacecraft(args.spacecraft)
    rows = shape_checks(sc)
    text = "\n".join(shape_checks_markdown(sc, rows, f"`{args.spacecraft}`"))
    print(text)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "shape_check_report.md").write_text(text)
    return 0 if all(r[3] for r in rows) else 1


def version_text():
    """``symtop --version``: the package's version (symtop_gen/_version.py, the one place it is
    written) and the versions of what it runs on, read from the installed metadata (nothing is
    imported)."""
    import platform
    from importlib import metadata

    from symtop_gen._version import __version__

    def ver(name):
        try:
            return metadata.version(name)
        except metadata.PackageNotFoundError:
            return "not installed"
    deps = ", ".join(f"{n} {ver(n)}" for n in ("numpy", "scipy", "numba", "llvmlite", "sympy"))
    return f"symtop-gen {__version__}\n({deps}; Python {platform.python_version()})"


class _Version(argparse.Action):
    def __call__(self, parser, namespace, values, option_string=None):
        print(version_text())
        parser.exit()


def main(argv=None):
    ap = argparse.ArgumentParser(prog="symtop", description="symtop-gen: derive, verify and "
                                 "simulate the spin dynamics of a conically shielded spacecraft")
    ap.add_argument("--version", action=_Version, nargs=0,
                    help="print the version of symtop-gen and of what it runs on, and exit")
    sub = ap.add_subparsers(dest="cmd", required=True)
    c = sub.add_parser("check", help="verify the memo's equations and the dynamics (make check)")
    c.add_argument("--out", default="build", help="folder for check_report.md (default ./build)")
    c.add_argument("--spacecraft", default=None, metavar="TOML",
                   help="check this file's [shape] instead: closed form vs direct quadrature, "
                   "the torque's direction, k continuous at the breakpoints, energy along a "
                   "run; writes OUT/shape_check_report.md")
    s = sub.add_parser("simulate", help="run a model from a TOML file")
    s.add_argument("--config", required=True, help="TOML file (model, spacecraft, initial, "
                   "pressure, orbit, fields, ensemble, integrator)")
    s.add_argument("--days", type=float, required=True, help="length of the run, days")
    s.add_argument("--out", required=True, help="output file: .npz or .csv")
    s.add_argument("--plot", default=None, help="also write the quick-look figure (.png)")
    k = sub.add_parser("cache", help="show the cache of compiled cores (--clear empties it, "
                       "--prune removes what was not used for N days, --precompile fills it)")
    g = k.add_mutually_exclusive_group()
    g.add_argument("--clear", action="store_true", help="remove every cached core")
    g.add_argument("--prune", type=float, default=None, metavar="DAYS",
                   help="remove the cores not used for DAYS days")
    g.add_argument("--precompile", action="store_true",
                   help="compile and cache the cores of the documented models (make check does)")
    k.add_argument("--only", nargs="+", default=None, metavar="NAME",
                   help="with --precompile: only these runs of symtop_gen.precompile.CATALOGUE")
    r = sub.add_parser("results", help="write build/results/report.md (make results; --quick, "
                       "--full, --seed N, ...)", add_help=False)
    r.add_argument("rest", nargs=argparse.REMAINDER)
    argv = sys.argv[1:] if argv is None else list(argv)
    if argv[:1] == ["results"]:     # its options go to symtop_gen.analysis.report unparsed
        argv = ["results", "--"] + argv[1:]
    args = ap.parse_args(argv)
    try:
        if args.cmd == "check" and args.spacecraft is not None:
            return cmd_check_shape(args)
        if args.cmd == "check":
            from symtop_gen.verify.check import main as check_main
            return check_main(["--out", args.out])
        if args.cmd == "cache":
            return cmd_cache(args)
        if args.cmd == "results":
            from symtop_gen.analysis.report import main as results_main
            return results_main(args.rest[1:] if args.rest[:1] == ["--"] else args.rest)
        return cmd_simulate(args)
    except (ConfigError, ValueError, TypeError) as e:
        print(f"symtop: error: {e}".splitlines()[0], file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
