"""``make results`` / ``symtop results``: the memo's missing section 6, as a report.

Writes ``build/results/report.md`` with PNG plots and tables:

1. precession rate against cone angle and Sun angle, closed form (memo eq. 57) vs integrated;
2. the nulling cone angle (memo eqs. 60-61) against the geometry;
3. nutation amplitude against the initial node rate;
4. the solar-wind / radiation torque ratio;
5. fluctuation ensembles (radiation alone, solar wind alone, both): attitude perturbation and
   along-scan timing error, RMS and percentiles over time;
6. power spectra of the attitude perturbation and the timing error, with the spin, nutation and
   precession frequencies marked.

Every section states the command and the seed that made it.  Sizes: default (a few minutes on
2 cores), ``--full`` (larger ensembles, longer runs), ``--quick`` (a smoke test).

    python -m symtop_gen.analysis.report [--quick | --full] [--out DIR] [--seed N] [--members N] [--days D]
"""
import argparse
import json
import math
import sys
import time
from pathlib import Path

import numpy as np

ARCSEC = math.degrees(1) * 3600.0

SIZES = {
    "quick": dict(n_members=2, days=0.5, sweep=4, nut=3, sweep_days=0.25),
    "default": dict(n_members=16, days=4.0, sweep=9, nut=7, sweep_days=1.0),
    "full": dict(n_members=64, days=20.0, sweep=17, nut=13, sweep_days=2.0),
}


def _plt():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def _fame_y0(sc, theta, P, phi_rate_factor=1.0, spin_period=None):
    import symtop_gen as st
    w = 2 * math.pi / (spin_period or st.FAME_SPIN_PERIOD)
    rate = st.precession_rate(sc, theta, w, np.array([0.0, 0.0, -1.0]), P)
    return np.array([0.0, theta, 0.0, phi_rate_factor * rate, 0.0, w]), rate


def _integrated_rate(sc, y0, P, T, n=400):
    """Mean node rate over [0, T]: least-squares slope of phi(t) (nutation averages out)."""
    import symtop_gen as st
    t = np.linspace(0.0, T, n)
    r = st.simulate(sc, y0, T, np.array([0.0, 0.0, -1.0]), P, t_eval=t)
    if r.status != 0:
        return math.nan
    return float(np.polyfit(r.t, r.y[0], 1)[0])


def section_precession(out, size, P, plt):
    import symtop_gen as st
    sc = st.FAME
    T = size["sweep_days"] * 86400.0
    n = size["sweep"]
    alphas = np.radians(np.linspace(45.0, 90.0, n))
    suns = np.radians(np.linspace(10.0, 70.0, n))
    rows = []
    ca, ia = [], []
    for al in alphas:
        s = sc.replace(alpha=float(al))
        y0, rate = _fame_y0(s, st.FAME_SUN_ANGLE, P)
        ca.append(rate)
        ia.append(_integrated_rate(s, y0, P, T))
        rows.append(("alpha", math.degrees(al), 35.0, rate, ia[-1]))
    cs, is_ = [], []
    for th in suns:
        y0, rate = _fame_y0(sc, float(th), P)
        cs.append(rate)
        is_.append(_integrated_rate(sc, y0, P, T))
        rows.append(("sun", 80.0, math.degrees(th), rate, is_[-1]))
    day = 86400.0 / (2 * math.pi)       # rad/s -> rev/day
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    ax[0].plot(np.degrees(alphas), np.array(ca) * day, "-", label="closed form (eq. 57)")
    ax[0].plot(np.degrees(alphas), np.array(ia) * day, "o", label="integrated")
    ax[0].set_xlabel("cone angle alpha (deg)  [Sun angle 35 deg]")
    ax[0].set_ylabel("precession rate (rev/day)")
    ax[0].axhline(0, color="k", lw=0.5)
    ax[0].legend()
    ax[1].plot(np.degrees(suns), np.array(cs) * day, "-", label="closed form (eq. 57)")
    ax[1].plot(np.degrees(suns), np.array(is_) * day, "o", label="integrated")
    ax[1].set_xlabel("Sun angle (deg)  [alpha 80 deg]")
    ax[1].legend()
    fig.suptitle("FAME-like spacecraft, 20-min spin, 1 AU radiation pressure")
    fig.tight_layout()
    fig.savefig(out / "precession.png", dpi=110)
    plt.close(fig)
    rel = [abs(r[4] / r[3] - 1) for r in rows if r[3] != 0 and math.isfinite(r[4])]
    tab = ["| sweep | alpha (deg) | Sun angle (deg) | closed form (deg/day) | integrated (deg/day) |",
           "|---|---|---|---|---|"]
    for r in rows:
        tab.append(f"| {r[0]} | {r[1]:.1f} | {r[2]:.1f} | {math.degrees(r[3]) * 86400:.4f} | "
                   f"{math.degrees(r[4]) * 86400:.4f} |")
    return ["## 1. Precession rate against cone angle and Sun angle", "",
            f"Closed form: `st.precession_rate` (memo eq. 57).  Integrated: mean slope of phi(t) "
            f"over {size['sweep_days']:g} days of `st.simulate` from the steady-precession state "
            f"(rtol 1e-10).  Largest relative difference {max(rel):.2e} (the fast-top result "
            "drops terms of relative order Omega_phi/Omega_psi).  Deterministic (no seed).", "",
            "![precession](precession.png)", ""] + tab + [""]


def section_nulling(out, size, plt):
    import symtop_gen as st
    sc = st.FAME
    n = size["sweep"] * 2
    hs = np.linspace(-0.5, 1.5, n)
    bas = np.linspace(1.2, 3.0, n)
    res_h = {}
    for At in (0.0, 0.1, 0.5):
        vals = []
        for h in hs:
            try:
                vals.append(math.degrees(st.nulling_angle(sc.replace(h=float(h), albedo_top=At))))
            except ValueError:
                vals.append(math.nan)
        res_h[At] = vals
    vb = []
    for ba in bas:
        try:
            vb.append(math.degrees(st.nulling_angle(sc.replace(b=float(ba) * sc.a))))
        except ValueError:
            vb.append(math.nan)
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    for At, v in res_h.items():
        ax[0].plot(hs, v, "-o", ms=3, label=f"top albedo A_T = {At}")
    ax[0].set_xlabel("height h of the top above the centre of mass (m)")
    ax[0].set_ylabel("nulling cone angle (deg)")
    ax[0].legend()
    ax[1].plot(bas, vb, "-o", ms=3)
    ax[1].set_xlabel("outer / inner radius b/a  [a = 0.8 m]")
    fig.suptitle("Cone angle that nulls the precession (memo eqs. 60-61)")
    fig.tight_layout()
    fig.savefig(out / "nulling.png", dpi=110)
    plt.close(fig)
    try:
        a0 = f"{math.degrees(st.nulling_angle(sc)):.3f} deg"
    except ValueError:
        a0 = "none"
    return ["## 2. Nulling angle against geometry", "",
            f"`st.nulling_angle` (memo eqs. 60-61) for the FAME-like spacecraft with h (and the top "
            f"albedo) or b varied; gaps: no nulling angle in (0, 90] deg.  FAME-like default: {a0}.  "
            "Deterministic (no seed).", "", "![nulling](nulling.png)", ""]


def section_nutation(out, size, P, plt):
    import symtop_gen as st
    sc = st.FAME
    facs = np.linspace(0.0, 2.0, size["nut"])
    T = 0.5 * 86400.0
    amps = []
    t = np.linspace(0.0, T, 6000)
    for f in facs:
        y0, rate = _fame_y0(sc, st.FAME_SUN_ANGLE, P, phi_rate_factor=float(f))
        r = st.simulate(sc, y0, T, np.array([0.0, 0.0, -1.0]), P, t_eval=t)
        th = r.y[1]
        amps.append(0.5 * (th.max() - th.min()))
    dth = np.radians(np.array([0.0, 0.01, 0.03, 0.1]))
    amps2 = []
    for d in dth:
        y0, rate = _fame_y0(sc, st.FAME_SUN_ANGLE, P)
        y0[4] = d * 2 * math.pi / st.FAME_SPIN_PERIOD
        r = st.simulate(sc, y0, T, np.array([0.0, 0.0, -1.0]), P, t_eval=t)
        amps2.append(0.5 * (r.y[1].max() - r.y[1].min()))
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    ax[0].plot(facs, np.array(amps) * ARCSEC, "-o")
    ax[0].set_xlabel("initial node rate / steady precession rate")
    ax[0].set_ylabel("nutation half-amplitude in theta (arcsec)")
    ax[1].plot(np.degrees(dth) , np.array(amps2) * ARCSEC, "-o")
    ax[1].set_xlabel("initial theta' / spin rate (as an angle, deg)")
    fig.suptitle("Nutation excited by the initial conditions (FAME-like, 0.5 day)")
    fig.tight_layout()
    fig.savefig(out / "nutation.png", dpi=110)
    plt.close(fig)
    return ["## 3. Nutation amplitude against initial conditions", "",
            "Half the peak-to-peak of theta over 0.5 day of `st.simulate` (1 AU radiation), "
            "started at the 35 deg Sun angle with the node rate a multiple of the closed-form "
            "steady precession rate (left), or with an initial theta' (right).  Deterministic "
            "(no seed).", "", "![nutation](nutation.png)", ""]


def section_ratio(out, size, seed, plt):
    import symtop_gen as st
    from symtop_gen.analysis import fluctuations as FL
    from symtop_gen.environment.pressure import RadiationField, SolarWindField
    sc = st.FAME
    wind = SolarWindField()
    rad = RadiationField(fluctuations=False)
    T = 10 * 86400.0
    ws = wind.realize(0.0, T, 600.0, seed)
    wm = FL.mean_wind_series(wind, 0.0, 600.0, 600.0)
    rs = rad.realize(0.0, 600.0, 600.0, 0)
    sc_abs = sc.replace(albedo_cone=0.0, albedo_top=0.0, diffuse_cone=0.0, diffuse_top=0.0)
    suns = np.radians(np.linspace(5.0, 75.0, 15))
    ratio_m = {}
    for phi_deg in (0.0, 90.0):
        v = []
        for th in suns:
            kr = st.torque(sc, math.radians(phi_deg), float(th), 0.0, rs.p_hat[0], rs.P[0])
            kw = st.torque(sc_abs, math.radians(phi_deg), float(th), 0.0, wm.p_hat[0], wm.P[0])
            v.append(np.linalg.norm(kw) / np.linalg.norm(kr))
        ratio_m[phi_deg] = v
    th = st.FAME_SUN_ANGLE
    kr = np.linalg.norm(st.torque(sc, 0.0, th, 0.0, rs.p_hat[0], rs.P[0]))
    rt = np.array([np.linalg.norm(st.torque(sc_abs, 0.0, th, 0.0, ws.p_hat[k], ws.P[k])) / kr
                   for k in range(ws.n)])
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    for phi_deg, v in ratio_m.items():
        ax[0].semilogy(np.degrees(suns), v, "-o", ms=3, label=f"node phi = {phi_deg:g} deg")
    ax[0].set_xlabel("Sun angle (deg)")
    ax[0].set_ylabel("|K_wind| / |K_radiation|  (mean wind)")
    ax[0].legend()
    ax[1].semilogy(ws.t / 86400.0, rt, lw=0.6)
    ax[1].set_xlabel("time (days)")
    ax[1].set_ylabel("|K_wind| / |K_radiation|  at 35 deg, phi = 0")
    fig.suptitle("Solar-wind vs radiation torque (wind absorbed: albedo 0)")
    fig.tight_layout()
    fig.savefig(out / "torque_ratio.png", dpi=110)
    plt.close(fig)
    q = np.percentile(rt, [5, 50, 95])
    return ["## 4. Solar-wind vs radiation torque ratio", "",
            f"Left: the mean wind (P = {wm.P[0]:.3g} N/m^2 = `SolarWindField().pressure_mean`, "
            f"aberrated {math.degrees(math.atan2(wm.p_hat[0][0], -wm.p_hat[0][2])):.2f} deg toward "
            f"+X; absorbed) against mean sunlight (P = {rs.P[0]:.3g} N/m^2, the spacecraft's "
            "optics).  Right: one 10-day wind realisation (seed "
            f"{seed}, 600 s grid).  At the 35 deg Sun angle the ratio's 5/50/95 % percentiles are "
            f"{q[0]:.2e} / {q[1]:.2e} / {q[2]:.2e}.", "", "![torque ratio](torque_ratio.png)", ""]


def _fmt(x, unit):
    return f"{x:.3g} {unit}"


def section_fluctuations(out, size, seed, plt, runner, client, cmd):
    import symtop_gen as st
    from symtop_gen.analysis import fluctuations as FL
    cfg = FL.FluctuationConfig(n_members=size["n_members"], days=size["days"], seed=seed)
    t0 = time.time()
    rep = FL.run(st.FAME, cfg, runner=runner, client=client)
    elapsed = time.time() - t0
    w = 2 * math.pi / cfg.spin_period
    (out / "series").mkdir(exist_ok=True)
    for s in FL.SOURCES:
        for f in FL.member_fields(cfg, s, 0):
            f.save(out / "series" / f"member0_{s}_{f.name}.npz")
    tab = ["| source | RMS attitude perturbation | 95 % attitude at end | RMS along-scan timing "
           "error | as along-scan angle | 95 % abs timing error at end | members ok |",
           "|---|---|---|---|---|---|---|"]
    headline = {}
    for s, v in rep.stats.items():
        a, tm = v.over_time()
        ra, rtm = v.rms_attitude(), v.rms_timing()
        headline[s] = {"rms_attitude_arcsec": ra * ARCSEC, "rms_timing_s": rtm,
                       "rms_along_scan_mas": rtm * w * ARCSEC * 1e3}
        tab.append(f"| {s} | {ra * ARCSEC:.3g} arcsec | {a['p95'][-1] * ARCSEC:.3g} arcsec | "
                   f"{rtm * 1e3:.3g} ms | {rtm * w * ARCSEC * 1e3:.3g} mas | "
                   f"{np.nanmax(tm['p95'][-5:]) * 1e3:.3g} ms | "
                   f"{int(np.sum(v.status == 0))}/{len(v.status)} |")
    # over time
    fig, ax = plt.subplots(2, 1, figsize=(9, 7), sharex=True)
    cols = {"radiation": "C1", "wind": "C0", "both": "C3"}
    for s, v in rep.stats.items():
        a, tm = v.over_time()
        td = v.t / 86400.0
        ax[0].plot(td, a["rms"] * ARCSEC, color=cols[s], label=f"{s}: RMS")
        ax[0].fill_between(td, a["p5"] * ARCSEC, a["p95"] * ARCSEC, color=cols[s], alpha=0.15)
        ts = v.t_stars / 86400.0
        ax[1].semilogy(ts, tm["rms"] * 1e3, color=cols[s], lw=0.7, label=f"{s}: RMS")
        ax[1].fill_between(ts, np.maximum(tm["p5"], 1e-9) * 1e3, tm["p95"] * 1e3, color=cols[s],
                           alpha=0.12)
    ax[0].set_ylabel("attitude perturbation (arcsec)")
    ax[0].legend(fontsize=8)
    ax[1].set_ylabel("|along-scan timing error| (ms)")
    ax[1].set_xlabel("time (days)")
    ax[1].legend(fontsize=8)
    fig.suptitle(f"FAME-like: {cfg.n_members} members/source, seed {seed}; bands 5-95 %")
    fig.tight_layout()
    fig.savefig(out / "fluctuations.png", dpi=110)
    plt.close(fig)
    # spectra
    f_spin, f_nut, f_prec = FL.characteristic_frequencies(st.FAME, cfg, rep.y0)
    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    for s, v in rep.stats.items():
        f, pa = FL.spectra(v.attitude * ARCSEC, cfg.dt_sample, nperseg=v.t.size // 2)
        ax[0].loglog(f[1:], pa[1:], color=cols[s], lw=0.8, label=s)
        dts = cfg.dt_sample * cfg.star_every
        e = np.nan_to_num(v.timing[:, :, 0]) * 1e3
        f2, pt = FL.spectra(e, dts, nperseg=e.shape[1] // 2)
        ax[1].loglog(f2[1:], pt[1:], color=cols[s], lw=0.8, label=s)
    for a_ in ax:
        for fr, nm, ls in ((f_spin, "spin", "--"), (f_nut, "nutation", ":"),
                           (f_prec, "precession", "-.")):
            a_.axvline(fr, color="k", ls=ls, lw=0.8, label=nm)
        a_.set_xlabel("frequency (Hz)")
        a_.legend(fontsize=7)
    ax[0].set_ylabel("PSD of attitude perturbation (arcsec^2/Hz)")
    ax[1].set_ylabel("PSD of timing error, viewport 1 (ms^2/Hz)")
    fig.tight_layout()
    fig.savefig(out / "spectra.png", dpi=110)
    plt.close(fig)
    np.savez_compressed(out / "fluctuations.npz", t=rep.t, y_ref=rep.y_ref, y0=rep.y0, **{
        f"{s}_{k}": getattr(v, k) for s, v in rep.stats.items()
        for k in ("attitude", "timing", "t_stars", "status")})
    (out / "headline.json").write_text(json.dumps(
        {"seed": seed, "n_members": cfg.n_members, "days": cfg.days, "command": cmd,
         "sources": headline}, indent=2) + "\n")
    lines = ["## 5. Fluctuations: attitude perturbation and along-scan timing error", "",
             f"`symtop_gen.fluctuations.run` ({runner} runner, {elapsed:.0f} s): {cfg.n_members} "
             f"members per source, {cfg.days:g} days, seed {seed} (member i: radiation seed "
             f"SeedSequence([{seed}, i, 0]), wind seed SeedSequence([{seed}, i, 1])), pressure "
             f"series on a {cfg.dt_series:g} s grid (Catmull-Rom), solution sampled every "
             f"{cfg.dt_sample:g} s, a star planted on each noise-free viewport every "
             f"{cfg.dt_sample * cfg.star_every:g} s, basic angle "
             f"{math.degrees(cfg.basic_angle):.1f} deg.  Noise-free run: mean sunlight and the "
             "mean wind; 'radiation' makes the sunlight fluctuate (TSI spectrum: 0.1 % over days "
             "to weeks, 0.01 % over minutes), 'wind' the wind (log-normal speed and density, "
             "-5/3 spectrum, +-5 deg direction scatter, aberration), 'both' both.  Along-scan "
             f"angle = timing error x spin rate ({w * ARCSEC:.0f} arcsec/s).  Member-0 series are "
             "in `series/`, all per-member results in `fluctuations.npz`.", "", *tab, "",
             "![fluctuations](fluctuations.png)", "",
             "## 6. Power spectra", "",
             f"Welch spectra averaged over the members (same runs as section 5).  Marked: spin "
             f"{f_spin:.3e} Hz (20 min), torque-free nutation (coning) {f_nut:.3e} Hz "
             f"(I_z/I_xy x spin rate, generated `nutation_rate`), steady precession {f_prec:.3e} "
             f"Hz ({1 / f_prec / 86400:.1f} d; below the lowest resolved frequency of a "
             f"{cfg.days:g}-day run unless --full).", "", "![spectra](spectra.png)", ""]
    return lines, headline


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m symtop_gen.analysis.report",
                                 description="Write build/results/report.md with plots and tables.")
    g = ap.add_mutually_exclusive_group()
    g.add_argument("--quick", action="store_true", help="tiny sizes (a smoke test)")
    g.add_argument("--full", action="store_true", help="larger ensembles and longer runs")
    ap.add_argument("--out", default="build/results",
                    help="output folder, relative to the current one (default build/results)")
    ap.add_argument("--seed", type=int, default=2026)
    ap.add_argument("--members", type=int, default=None, help="members per source")
    ap.add_argument("--days", type=float, default=None, help="length of the ensemble runs")
    ap.add_argument("--dask", default=None, metavar="ADDRESS",
                    help="run the ensembles on this dask.distributed scheduler ('local' for a "
                         "2-worker LocalCluster)")
    args = ap.parse_args(argv)
    if args.seed < 0:
        raise ValueError(f"--seed must be >= 0, got {args.seed}")
    size = dict(SIZES["quick" if args.quick else "full" if args.full else "default"])
    if args.members is not None:
        if args.members < 1:
            raise ValueError(f"--members must be >= 1, got {args.members}")
        size["n_members"] = args.members
    if args.days is not None:
        if not (0 < args.days <= 400):
            raise ValueError(f"--days must be in (0, 400], got {args.days}")
        size["days"] = args.days
    cmd = "python -m symtop_gen.analysis.report " + " ".join(argv if argv is not None else sys.argv[1:])
    cmd = cmd.strip()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    plt = _plt()
    from symtop_gen.environment.pressure import RadiationField
    P = float(RadiationField(fluctuations=False).P_1au)
    t0 = time.time()
    client = cluster = None
    runner = "local"
    if args.dask:
        from dask.distributed import Client, LocalCluster
        if args.dask == "local":
            cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                   dashboard_address=None)
            client = Client(cluster)
        else:
            client = Client(args.dask)
        runner = "dask"
    try:
        lines = ["# symtop-gen results: solar wind plus radiation, fluctuations, what the "
                 "instrument sees", "",
                 f"Made by `{cmd}` (seed {args.seed}; `make results` = the default size).  "
                 "Spacecraft: `st.FAME` (20-min spin, 35 deg Sun angle, ~10-day precession).  "
                 "Frame: Sun-line (+Z to the Sun, +Y ecliptic north).", ""]
        flu, head = section_fluctuations(out, size, args.seed, plt, runner, client, cmd)
        lines += section_precession(out, size, P, plt)
        lines += section_nulling(out, size, plt)
        lines += section_nutation(out, size, P, plt)
        lines += section_ratio(out, size, args.seed, plt)
        lines += flu
        lines += [f"Total time {time.time() - t0:.0f} s."]
    finally:
        if client is not None:
            client.close()
        if cluster is not None:
            cluster.close()
    (out / "report.md").write_text("\n".join(lines) + "\n")
    print(f"wrote {out / 'report.md'}")
    for s, h in head.items():
        print(f"  {s:9s}: RMS attitude {h['rms_attitude_arcsec']:.3g} arcsec, RMS along-scan "
              f"timing {h['rms_timing_s'] * 1e3:.3g} ms ({h['rms_along_scan_mas']:.3g} mas)")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except ValueError as e:
        print(f"symtop results: error: {e}", file=sys.stderr)
        sys.exit(2)
