"""``make results`` / ``symtop results``: the memo's missing section 6, as a report.

Writes ``build/results/report.md`` with PNG plots and tables:

1. precession rate against cone angle and Sun angle, closed form (memo eq. 57) vs integrated;
2. the nulling cone angle (memo eqs. 60-61) against the geometry;
3. nutation amplitude against the initial node rate;
4. the solar-wind / radiation torque ratio;
5. fluctuation ensembles (radiation alone, solar wind alone, both): the attitude error split
   into the secular drift (each member's own mean fields against the ensemble's noise-free run)
   and the stochastic remainder (the member against its own mean), spin axis and along-scan;
6. what a cubic-spline attitude model of knot interval Delta leaves of the stochastic part
   (Monte Carlo percentiles against the linear-response prediction from the emitted
   variational equations, with its second-order along-scan term), and the PSDs of both;
7. one CME-like event: its effect and what the attitude model leaves of it.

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
    "default": dict(n_members=32, days=4.0, sweep=9, nut=7, sweep_days=1.0),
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


def _q(x, p):
    return float(np.nanpercentile(x, p)) if np.size(x) else math.nan


HEADLINE_DELTA = 60.0     # s: the knot interval the headline is stated at
MAS = ARCSEC * 1e3


def _rms_members(x, axis=0):
    """Ensemble RMS over members and its standard error (from the spread of the squares)."""
    x2 = np.asarray(x, float) ** 2
    n = x2.shape[axis]
    m = np.nanmean(x2, axis=axis)
    se = np.nanstd(x2, axis=axis, ddof=1) / math.sqrt(n) if n > 1 else np.full(np.shape(m), np.nan)
    r = np.sqrt(m)
    return r, se / (2 * np.maximum(r, 1e-300))


def _growth_exponent(t, rms):
    """Slope of log RMS against log t over the run's second half (secular growth law)."""
    m = (t > 0.5 * t[-1]) & (rms > 0)
    if m.sum() < 3:
        return math.nan
    return float(np.polyfit(np.log(t[m]), np.log(rms[m]), 1)[0])


def section_attitude(out, size, seed, plt, cmd, client=None):
    """Sections 5-7: secular vs stochastic, the attitude-model residual against the knot
    interval (Monte Carlo and linear response), and a CME."""
    import symtop_gen as st
    from symtop_gen.analysis import fluctuations as FL
    from symtop_gen.analysis import linear_response as LR
    sc = st.FAME
    cfg = FL.FluctuationConfig(n_members=size["n_members"], days=size["days"], seed=seed)
    acfg = FL.AttitudeConfig()
    rep = FL.run_attitude(sc, cfg, acfg=acfg, client=client)
    t0 = time.time()
    pred_sim = LR.predict_for(sc, cfg, "simulated")
    t_sim = time.time() - t0
    t0 = time.time()
    pred_phys = LR.predict_for(sc, cfg, "physical")
    t_phys = time.time() - t0
    deltas = rep.deltas
    di = {float(d): k for k, d in enumerate(deltas)}
    kh = di.get(HEADLINE_DELTA, 0)
    w = 2 * math.pi / cfg.spin_period
    cols = {"radiation": "C1", "wind": "C0", "both": "C3"}
    (out / "series").mkdir(exist_ok=True)
    for s in FL.SOURCES:
        for f in FL.member_fields(cfg, s, 0):
            f.save(out / "series" / f"member0_{s}_{f.name}.npz")
    # ---- section 5: secular and stochastic
    tab5 = ["| source | part | spin axis RMS | along-scan RMS | along-scan RMS at end | time scale |",
            "|---|---|---|---|---|---|"]
    headline = {}
    fig, ax = plt.subplots(2, 1, figsize=(9, 7), sharex=True)
    for s, v in rep.stats.items():
        ax_sec = np.hypot(v.secular_t[:, 0], v.secular_t[:, 1])
        ax_sto = np.hypot(v.stoch_t[:, 0], v.stoch_t[:, 1])
        rs_sec = np.sqrt(np.mean(ax_sec ** 2, axis=0))
        rs_sto = np.sqrt(np.mean(ax_sto ** 2, axis=0))
        ra_sec = np.sqrt(np.mean(v.secular_t[:, 2] ** 2, axis=0))
        ra_sto = np.sqrt(np.mean(v.stoch_t[:, 2] ** 2, axis=0))
        td = v.t_coarse / 86400.0
        ax[0].semilogy(td[1:], rs_sec[1:] * ARCSEC, color=cols[s], label=f"{s}: secular")
        ax[0].semilogy(td[1:], rs_sto[1:] * ARCSEC, color=cols[s], ls="--", label=f"{s}: stochastic")
        ax[1].semilogy(td[1:], ra_sec[1:] * MAS, color=cols[s], label=f"{s}: secular")
        ax[1].semilogy(td[1:], ra_sto[1:] * MAS, color=cols[s], ls="--", label=f"{s}: stochastic")
        g_sec = _growth_exponent(v.t_coarse, ra_sec)
        acf = float(np.nanmedian(v.stoch_acf_time))
        axis_raw = np.sqrt(np.mean(v.raw[:, 0] ** 2 + v.raw[:, 1] ** 2))
        axis_sec = np.sqrt(np.mean(v.secular[:, 0] ** 2 + v.secular[:, 1] ** 2))
        axis_sto = np.sqrt(np.mean(v.stochastic[:, 0] ** 2 + v.stochastic[:, 1] ** 2))
        a_raw = np.sqrt(np.mean(v.raw[:, 2] ** 2))
        a_sec = np.sqrt(np.mean(v.secular[:, 2] ** 2))
        a_sto = np.sqrt(np.mean(v.stochastic[:, 2] ** 2))
        tab5.append(f"| {s} | raw (vs the ensemble's noise-free run) | {axis_raw * ARCSEC:.3g}\" | "
                    f"{a_raw * MAS:.3g} mas | | |")
        tab5.append(f"| {s} | secular (own-mean run vs noise-free) | {axis_sec * ARCSEC:.3g}\" | "
                    f"{a_sec * MAS:.3g} mas | {ra_sec[-1] * MAS:.3g} mas | grows ~ t^{g_sec:.2f}: "
                    f"the node drifts at the member's own precession rate (period "
                    f"{2 * math.pi / abs(rep_prec(pred_sim)) / 86400:.1f} d) |")
        tab5.append(f"| {s} | stochastic (perturbed vs own-mean run) | {axis_sto * ARCSEC:.3g}\" | "
                    f"{a_sto * MAS:.3g} mas | {ra_sto[-1] * MAS:.3g} mas | along-scan "
                    f"autocorrelation 1/e time {acf / 3600:.2g} h (median over members, "
                    "quadratic removed) |")
        rr, se = _rms_members(v.resid_stoch[:, :, 2])
        rraw, _ = _rms_members(v.resid_raw[:, :, 2])
        headline[s] = {
            "raw_along_scan_mas": a_raw * MAS, "secular_along_scan_mas": a_sec * MAS,
            "stochastic_along_scan_mas": a_sto * MAS,
            "raw_spin_axis_arcsec": axis_raw * ARCSEC,
            "headline_delta_s": float(deltas[kh]),
            "residual_along_scan_mas": float(rr[kh] * MAS),
            "residual_along_scan_raw_mas": float(rraw[kh] * MAS),
            "predicted_physical_at_headline_mas": float(pred_phys.along_scan_total(s)[kh] * MAS),
            "predicted_second_order_at_headline_mas": float(pred_phys.second_order[s][kh] * MAS),
            "residual_along_scan_mas_by_delta": {f"{d:g}": float(x * MAS) for d, x in zip(deltas, rr)},
            "predicted_simulated_mas_by_delta": {
                f"{d:g}": float(x * MAS) for d, x in zip(pred_sim.deltas, pred_sim.along_scan_total(s))},
            "predicted_physical_mas_by_delta": {
                f"{d:g}": float(x * MAS) for d, x in zip(pred_phys.deltas, pred_phys.along_scan_total(s))},
            "predicted_physical_first_order_mas_by_delta": {
                f"{d:g}": float(x * MAS) for d, x in zip(pred_phys.deltas, pred_phys.residual_rms[s][:, 2])},
            # the pre-section-6 names, kept for the callers of headline.json
            "rms_attitude_arcsec": axis_raw * ARCSEC, "rms_timing_s": a_raw / w,
            "rms_along_scan_mas": a_raw * MAS}
    ax[0].set_ylabel("spin-axis error, ensemble RMS (arcsec)")
    ax[1].set_ylabel("along-scan error, ensemble RMS (mas)")
    ax[1].set_xlabel("time (days)")
    for a_ in ax:
        a_.legend(fontsize=7, ncol=3)
    fig.suptitle(f"FAME-like: secular (solid) and stochastic (dashed) parts, {cfg.n_members} "
                 f"members/source, seed {seed}")
    fig.tight_layout()
    fig.savefig(out / "fluctuations.png", dpi=110)
    plt.close(fig)
    # ---- section 6: attitude-model residual vs knot interval
    fig, ax = plt.subplots(1, 2, figsize=(12, 4.5))
    for j, (a_, name, unit, fac) in enumerate(((ax[0], "spin axis (about the line of nodes)", "mas", MAS),
                                               (ax[1], "along-scan", "mas", MAS))):
        comp = 0 if j == 0 else 2
        for s, v in rep.stats.items():
            r = v.resid_stoch[:, :, comp] * fac
            rr, se = _rms_members(v.resid_stoch[:, :, comp])
            a_.fill_between(deltas, np.percentile(r, 5, axis=0), np.percentile(r, 95, axis=0),
                            color=cols[s], alpha=0.15)
            a_.errorbar(deltas, rr * fac, yerr=2 * se * fac, fmt="o", ms=3, color=cols[s],
                        label=f"{s}: Monte Carlo RMS (+-2 s.e.), 5-95 %")
            ps = pred_sim.along_scan_total(s) if comp == 2 else pred_sim.residual_rms[s][:, comp]
            pp = pred_phys.along_scan_total(s) if comp == 2 else pred_phys.residual_rms[s][:, comp]
            a_.plot(pred_sim.deltas, ps * fac, "-", color=cols[s],
                    label=f"{s}: linear response (+ second order), as simulated")
            a_.plot(pred_phys.deltas, pp * fac, ":", color=cols[s],
                    label=f"{s}: linear response (+ second order), physical spectra")
        a_.set_xscale("log")
        a_.set_yscale("log")
        a_.set_ylim(bottom=1e-6)
        a_.set_xlabel("knot interval Delta (s)")
        a_.set_ylabel(f"RMS residual after the spline, {name} ({unit})")
        a_.axvline(1 / (2 * pred_sim.mode_f[0]) if pred_sim.mode_f else 1, color="k", lw=0.6,
                   ls="--")
    ax[1].legend(fontsize=6)
    fig.suptitle("What a cubic-spline attitude model of knot interval Delta leaves (stochastic "
                 "part); dashed line: half the nutation period")
    fig.tight_layout()
    fig.savefig(out / "attitude_model.png", dpi=110)
    plt.close(fig)
    tab6 = ["| source | Delta (s) | along-scan residual: MC RMS +- s.e. | MC 5 / 50 / 95 % | "
            "predicted (as simulated) | of which second order | predicted (physical spectra) | "
            "MC raw (vs noise-free) | spin-axis residual (both components) MC / predicted |",
            "|---|---|---|---|---|---|---|---|---|"]
    for s, v in rep.stats.items():
        rr, se = _rms_members(v.resid_stoch[:, :, 2])
        rraw, _ = _rms_members(v.resid_raw[:, :, 2])
        rax, _ = _rms_members(np.hypot(v.resid_stoch[:, :, 0], v.resid_stoch[:, :, 1]))
        pax = np.hypot(pred_sim.residual_rms[s][:, 0], pred_sim.residual_rms[s][:, 1])
        for k, d in enumerate(deltas):
            r = v.resid_stoch[:, k, 2] * MAS
            tab6.append(f"| {s} | {d:g} | {rr[k] * MAS:.3g} +- {se[k] * MAS:.2g} mas | "
                        f"{_q(r, 5):.3g} / {_q(r, 50):.3g} / {_q(r, 95):.3g} | "
                        f"{pred_sim.along_scan_total(s)[k] * MAS:.3g} mas | "
                        f"{pred_sim.second_order[s][k] * MAS:.3g} mas | "
                        f"{pred_phys.along_scan_total(s)[k] * MAS:.3g} mas | {rraw[k] * MAS:.3g} mas | "
                        f"{rax[k] * MAS:.3g} / {pax[k] * MAS:.3g} mas |")
    # agreement: MC against the prediction where the residual is above the integration floor
    agree = []
    for s, v in rep.stats.items():
        for comp, nm in ((2, "along-scan"), (0, "spin axis, line of nodes")):
            x2 = v.resid_stoch[:, :, comp] ** 2
            mc2 = x2.mean(axis=0)
            se2 = x2.std(axis=0, ddof=1) / math.sqrt(x2.shape[0]) if x2.shape[0] > 1 else \
                np.full(mc2.shape, np.nan)
            pr2 = (pred_sim.along_scan_total(s) if comp == 2 else
                   pred_sim.residual_rms[s][:, comp]) ** 2
            nm_ = x2.shape[0]
            floor = 3 * math.sqrt(mc2[0])       # the integration floor shows at the shortest Delta
            ok = (np.sqrt(mc2) > floor) & (np.sqrt(mc2) > 1e-6 / MAS)
            if not ok.any():
                continue
            z = np.abs((mc2 - pr2) / se2)[ok]
            cv = x2.std(axis=0, ddof=1) / np.maximum(mc2, 1e-300) if nm_ > 1 else \
                np.full(mc2.shape, np.nan)
            zc = np.abs((mc2 - pr2) / (cv * pr2 / math.sqrt(nm_)))[ok]
            zs = f"{np.max(z):.1f}" if np.all(np.isfinite(z)) else "n/a (one member)"
            agree.append(f"{s}, {nm}: MC/predicted RMS "
                         + ", ".join(f"{np.sqrt(mc2[k] / pr2[k]):.2f} ({deltas[k]:g} s)"
                                     for k in np.nonzero(ok)[0])
                         + f"; largest |MC^2 - pred^2| / s.e.(MC^2) = {zs} with the members' "
                         "own spread, " + (f"{np.max(zc):.1f}" if np.all(np.isfinite(zc))
                                           else "n/a (one member)")
                         + " with that relative spread about the predicted mean")
    # spectra: MC Welch of the stochastic part vs the prediction
    fig, ax = plt.subplots(1, 2, figsize=(12, 4.5))
    for j, comp in enumerate((0, 2)):
        for s, v in rep.stats.items():
            f = v.psd_f[1:]
            ax[j].loglog(f, v.psd[1:, comp] * MAS ** 2, color=cols[s], lw=0.6, alpha=0.8,
                         label=f"{s}: Monte Carlo (Welch, members' mean)")
            ax[j].loglog(pred_sim.f, pred_sim.psd_full[s][:, comp] * MAS ** 2, color=cols[s],
                         lw=1.2, ls="--", label=f"{s}: linear response, as simulated")
            ax[j].loglog(pred_phys.f, pred_phys.psd_full[s][:, comp] * MAS ** 2, color=cols[s],
                         lw=1.0, ls=":", label=f"{s}: physical spectra")
        for fr, nm, ls in ((1 / cfg.spin_period, "spin", "-."),
                           (pred_sim.mode_f[0] if pred_sim.mode_f else np.nan, "nutation", ":"),
                           (1 / (2 * cfg.dt_series), "series Nyquist", "--")):
            ax[j].axvline(fr, color="k", ls=ls, lw=0.7, label=nm)
        ax[j].set_xlim(1e-5, 0.25)
        # the undamped pole of the forced PSD is infinite at f_n: clip the axis at the MC's
        # own line (the window's time-averaged nutation is what the residuals use)
        top = max(float(np.nanmax(v.psd[1:, comp])) for v in rep.stats.values()) * MAS ** 2
        ax[j].set_ylim(bottom=max(1e-12, top * 1e-24), top=top * 1e2)
        ax[j].set_xlabel("frequency (Hz)")
    ax[0].set_ylabel("PSD of the spin-axis error about the line of nodes (mas^2/Hz)")
    ax[1].set_ylabel("PSD of the along-scan error (mas^2/Hz)")
    ax[1].legend(fontsize=6)
    fig.suptitle("Stochastic part: Monte Carlo against the linear response (the nutation line "
                 "grows ~ t: no stationary PSD there)")
    fig.tight_layout()
    fig.savefig(out / "spectra.png", dpi=110)
    plt.close(fig)
    # ---- section 7: a CME
    cme = FL.cme_case(sc, cfg, acfg)
    ev = cme["event"]
    fig, ax = plt.subplots(3, 1, figsize=(9, 8), sharex=True)
    ax[0].semilogy(cme["series_t"] / 86400, cme["P_wind_base"], lw=0.6, label="wind, member 0")
    ax[0].semilogy(cme["series_t"] / 86400, cme["P_wind"], lw=0.8, label="with the CME")
    ax[0].set_ylabel("wind pressure (N/m^2)")
    ax[0].legend(fontsize=7)
    ax[1].plot(cme["t"] / 86400, np.hypot(cme["eps"][0], cme["eps"][1]) * ARCSEC)
    ax[1].set_ylabel("spin-axis change (arcsec)")
    ax[2].plot(cme["t"] / 86400, cme["eps"][2] * MAS)
    ax[2].set_ylabel("along-scan change (mas)")
    ax[2].set_xlabel("time (days)")
    fig.suptitle("One CME-like event: the run with it minus the same member without it")
    fig.tight_layout()
    fig.savefig(out / "cme.png", dpi=110)
    plt.close(fig)
    tab7 = ["| Delta (s) | along-scan residual, whole run | during the event | spin-axis residual "
            "(line of nodes), during the event |", "|---|---|---|---|"]
    for k, d in enumerate(cme["deltas"]):
        tab7.append(f"| {d:g} | {cme['residual_rms'][k, 2] * MAS:.3g} mas | "
                    f"{cme['residual_rms_during'][k, 2] * MAS:.3g} mas | "
                    f"{cme['residual_rms_during'][k, 0] * MAS:.3g} mas |")
    npz = {}
    for s, v in rep.stats.items():
        for k in ("raw", "secular", "stochastic", "resid_raw", "resid_stoch", "t_coarse",
                  "secular_t", "stoch_t", "stoch_acf_time", "psd_f", "psd"):
            npz[f"{s}_{k}"] = getattr(v, k)
        npz[f"{s}_pred_sim"] = pred_sim.residual_rms[s]
        npz[f"{s}_pred_phys"] = pred_phys.residual_rms[s]
    np.savez_compressed(out / "fluctuations.npz", deltas=deltas, **npz)
    hs = headline
    hd = f"{deltas[kh]:g}"
    k600 = di.get(600.0, len(deltas) - 1)
    (out / "headline.json").write_text(json.dumps(
        {"seed": seed, "n_members": cfg.n_members, "days": cfg.days, "command": cmd,
         "headline_delta_s": float(deltas[kh]), "sources": headline}, indent=2) + "\n")
    nut = pred_sim.mode_f[0] if pred_sim.mode_f else math.nan
    m = pred_sim.model
    lines = [
        "## 5. Fluctuations: the secular drift and the stochastic remainder, apart", "",
        f"`symtop_gen.analysis.fluctuations.run_attitude` ({'dask' if client is not None else 'local'}, {rep.elapsed:.0f} s): {cfg.n_members} "
        f"members per source, {cfg.days:g} days, seed {seed} (member i: radiation seed "
        f"SeedSequence([{seed}, i, 0]), wind seed SeedSequence([{seed}, i, 1])), pressure series "
        f"on a {cfg.dt_series:g} s grid (Catmull-Rom).  Every member is run three ways from the "
        "same initial state: with its fluctuating fields; with its *own mean* fields (each field's "
        "time-mean pressure <P> along its pressure-weighted mean direction <P p_hat>/|<P p_hat>|, "
        "constant); and the ensemble's noise-free run (mean sunlight, mean wind).  "
        f"Sampled every {acfg.dt_dense:g} s, DOP853 rtol {acfg.rtol:g} (the integrator's own "
        "spin-phase error ~ rtol |psi| stays below 1e-3 mas).  The attitude error is the "
        "generated small rotation between two attitudes in the reference's node frame "
        "(derive/linear_response.py): its spin-axis part (two components; the table gives their "
        "quadrature sum) and its rotation about the spin axis, which is the **along-scan** error "
        "of every viewport in the scan plane (= timing error x spin rate, "
        f"{w * ARCSEC:.0f} arcsec/s).  *Secular* = own-mean run vs noise-free run: what a "
        "scan-law model with per-member precession parameters absorbs.  *Stochastic* = "
        "perturbed vs own-mean run.", "", *tab5, "",
        "![secular and stochastic](fluctuations.png)", "",
        "Along-scan, the secular drift is "
        + "; ".join(f"{'larger' if h['secular_along_scan_mas'] > h['stochastic_along_scan_mas'] else 'smaller'}"
                    f" than the stochastic remainder for {s} ({h['secular_along_scan_mas']:.3g} "
                    f"against {h['stochastic_along_scan_mas']:.3g} mas)" for s, h in headline.items())
        + f" over these {cfg.days:g} days.  Each realisation's own mean pressure and "
        "direction set its own precession rate and cone, so the node runs away steadily from "
        "the ensemble's.  Along-scan, the conserved axial rate Omega_z = psi' + phi' cos theta "
        "(memo eq. 14; the fully lit torque has no body-z part) makes the rotation about the "
        "spin axis obey, to first order, d(eps_along)/dt = Omega_phi sin(theta) d theta: the "
        "along-scan error is the integral of the cone-angle error times the precession rate "
        "(~1/10 day).  A constant cone offset (radiation: the member's mean pressure against the "
        "initial node rate set for the ensemble's) gives growth ~ t; a cone drifting ~ t (wind: "
        "the member's mean flow direction and aberration tilt the mean torque) gives ~ t^2.  "
        "Both are smooth on the precession time scale: a scan-law model absorbs them.  The "
        "stochastic remainder is what fluctuates about the member's own mean, with the "
        "correlation time in the table.", "",
        "## 6. What an attitude model cannot absorb", "",
        "Cubic B-spline attitude model (`symtop_gen.analysis.attitude_model`: least squares, "
        f"uniform knots every Delta, clamped ends, >= 5 samples per knot; Delta from "
        f"{deltas[0]:g} s to {deltas[-1]:g} s) fitted to each error component of each member; "
        "RMS of the residual over the run without the first and last knot interval.  "
        "Linear response (`symtop_gen.analysis.linear_response`, no Monte Carlo): the emitted "
        "variational equations (generated/linear_response.py) about the steady precession "
        f"(theta = {math.degrees(m.y_s[1]):.1f} deg, node rate {m.y_s[3]:.4e} rad/s, spin "
        f"{m.y_s[5]:.4e} rad/s; theta'' residual {m.theta_residual:.1e}) are time-invariant "
        "with p_hat along the Sun line and the direction inputs in the precessing node frame "
        "(proved: `make check` rows 'linear response'); J's eigenvalues are 0 (x4) and "
        f"+-i 2 pi x {nut:.4e} Hz (the nutation).  Transfer functions x the fields' own spectra "
        "(TSI f^-2 and f^-1.71 floor; wind log-normal P = m N V^2 with the -5/3 spectrum, exact "
        "log-normal covariance; +-5 deg flow angles and the aberration modulated by the "
        "pressure) give the PSDs; the spline residual is integral S(f) W(f Delta) df with "
        "W(x) = 1 - sinc^8(x) / sum_k sinc^8(x + k), the time-averaged rejection of the "
        "least-squares cubic spline (exact for a dense, long record; method: the spline "
        "projector's response in frequency).  The nutation is undamped: a run started at rest "
        "answers each input frequency with the forced response and a free nutation that "
        "persists, and near the nutation frequency the two merge into a nutation whose "
        "amplitude random-walks (variance ~ t); the prediction takes the exact time average "
        "over the run (modal residue, a dense frequency window there).  'As simulated' applies what the Monte Carlo applies (the series' "
        f"spectral lines up to the grid's Nyquist frequency 1/{2 * cfg.dt_series:g} Hz, "
        "Catmull-Rom images); 'physical' uses the continuous spectra (the answer for FAME).  "
        f"Prediction time: {t_sim:.2f} s (as simulated), {t_phys:.2f} s (physical).", "",
        "**Second order, along-scan.**  The attitude error is the rotation vector of "
        "R_ref^T R.  A slow spin-axis offset d composed with the nutation a gives "
        "eps = d + a + (d x a)/2 (Baker-Campbell-Hausdorff): an along-scan term "
        "(d_1 a_2 - d_2 a_1)/2 at the nutation frequency, as large as the slow wander times "
        "the nutation.  The fluctuations move the node against the member's own-mean run by "
        "up to "
        + ", ".join(f"{s} {math.sqrt(np.max(pred_sim.slow_wander[s][1][:, 1])) * ARCSEC:.2g}\""
                    for s in pred_sim.slow_wander)
        + " (RMS at the worst time: a bridge, zero at both ends, since the own-mean run has the "
        "same mean rate), so this term is comparable with the first-order along-scan nutation "
        "(Omega_phi sin theta / omega_n ~ 6e-4 of the spin-axis nutation).  The prediction "
        "adds it (`linear_response.second_order_along_scan`: the slow wander's variance "
        "E d_j(t)^2 from the emitted variational equations in the time domain, with the "
        "own-mean subtraction, times the free nutation's variance c + g t, time-averaged, "
        "x W(f_n Delta)); a first-order theory alone underestimates the along-scan residual "
        "beyond half the nutation period by a factor that grows with the run length.  The runs "
        "start at the exact steady precession (`fluctuations.initial_state`), not at memo "
        "eq. 57's rate, whose 0.1\" start-up nutation would add a further such term.", "",
        f"**Headline: along-scan error left by a cubic-spline attitude model of knot interval "
        f"{hd} s** (20 knots per 20-min spin), from the physical spectra: "
        + "; ".join(f"{s} {pred_phys.along_scan_total(s)[kh] * MAS:.2g} mas (Monte Carlo "
                    f"{hs[s]['residual_along_scan_mas']:.2g} mas, its series resolved only to "
                    f"1/{2 * cfg.dt_series:g} Hz; raw, against one noise-free run: "
                    f"{hs[s]['raw_along_scan_mas']:.3g} mas)" for s in hs)
        + f".  At Delta = {deltas[k600]:g} s (longer than half the nutation period, "
        f"{1 / (2 * nut):.0f} s, so the nutation the fluctuations drive is left): "
        + "; ".join(f"{s} {pred_phys.along_scan_total(s)[k600] * MAS:.2g} mas predicted "
                    f"({pred_phys.second_order[s][k600] * MAS:.2g} mas of it second order), "
                    f"{_rms_members(rep.stats[s].resid_stoch[:, k600, 2])[0] * MAS:.2g} mas MC"
                    for s in rep.stats) + ".  The undamped nutation's share grows ~ sqrt(run "
        f"length) ({cfg.days:g} days here); a nutation damper would bound it.", "",
        *tab6, "",
        "Monte Carlo against the prediction, at the knot intervals where the MC residual is "
        "above 3x its value at the shortest one (there the MC shows its integration floor, "
        f"~1e-5 mas: the DOP853 error in psi at rtol {acfg.rtol:g}; the spline absorbs the "
        "rest).  The sampling error: per member, the residual^2 scatters about its mean with a "
        "relative spread cv (a little under the exponential's 1 where the randomly walking "
        "nutation dominates, since the run averages it), so the ensemble mean square has "
        f"the relative standard error cv/sqrt({cfg.n_members}).  Two figures are given: "
        "|MC^2 - pred^2| over the members' own s.e. (which shrinks with the sample mean, so it "
        "overstates a low sample), and over cv pred^2/sqrt(N), the s.e. if the prediction is "
        "right (the test of the prediction):", "",
        *[f"* {a}" for a in agree], "",
        "Short knot intervals (<~ 120 s) see, in the Monte Carlo, only the Catmull-Rom images of "
        f"the {cfg.dt_series:g} s series grid; the 'as simulated' prediction treats the "
        "interpolated input as stationary and so neglects the images' coherence with the base "
        "band (the interpolant is cyclostationary with the grid period), which matters where "
        "Delta is commensurate with the grid.  The 'physical' column has no grid: it is the "
        "answer; the Monte Carlo checks the machinery where its input is resolved.", "",
        "![attitude model](attitude_model.png)", "",
        "![spectra](spectra.png)", "",
        "## 7. A CME", "",
        f"One CME-like event (`CMEEvent`: start {ev.t_start / 86400:.2f} d, duration "
        f"{ev.duration / 3600:.1f} h, peak speed {ev.peak_speed / 1e3:.0f} km/s, density x "
        f"{ev.density_factor:g}) in member 0's wind (both fields fluctuating), against the same "
        "member without it.  Largest change: spin axis "
        f"{math.hypot(cme['max_eps'][0], cme['max_eps'][1]) * ARCSEC:.3g}\", along-scan "
        f"{cme['max_eps'][2] * MAS:.3g} mas; at the end of the run "
        f"{math.hypot(cme['end_eps'][0], cme['end_eps'][1]) * ARCSEC:.3g}\" and "
        f"{cme['end_eps'][2] * MAS:.3g} mas (a lasting drift: the impulse changes the "
        "precession).  What the attitude model leaves of it:", "", *tab7, "",
        "![cme](cme.png)", ""]
    return lines, headline


def rep_prec(pred):
    """Steady precession rate (rad/s) of a prediction's linear model."""
    return float(pred.model.y_s[3])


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
    if args.dask:
        from dask.distributed import Client, LocalCluster
        if args.dask == "local":
            cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                   dashboard_address=None)
            client = Client(cluster)
        else:
            client = Client(args.dask)
    try:
        lines = ["# symtop-gen results: solar wind plus radiation, fluctuations, what the "
                 "instrument sees", "",
                 f"Made by `{cmd}` (seed {args.seed}; `make results` = the default size).  "
                 "Spacecraft: `st.FAME` (20-min spin, 35 deg Sun angle, ~10-day precession).  "
                 "Frame: Sun-line (+Z to the Sun, +Y ecliptic north).", ""]
        flu, head = section_attitude(out, size, args.seed, plt, cmd, client)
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
        print(f"  {s:9s}: along-scan after a {h['headline_delta_s']:g} s spline "
              f"{h['residual_along_scan_mas']:.3g} mas (raw {h['raw_along_scan_mas']:.3g} mas, "
              f"secular {h['secular_along_scan_mas']:.3g}, stochastic "
              f"{h['stochastic_along_scan_mas']:.3g}); spin axis raw "
              f"{h['raw_spin_axis_arcsec']:.3g} arcsec")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except ValueError as e:
        print(f"symtop results: error: {e}", file=sys.stderr)
        sys.exit(2)
