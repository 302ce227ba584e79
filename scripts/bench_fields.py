"""The pressure-fields bench (scripts/bench.py --fields): st.simulate with st.Taylor and DOP853 on
the symmetric top under two tabulated fields at once (the memo's section 6: sunlight with its
irradiance fluctuations and the solar wind, RadiationField and SolarWindField on one 600 s grid,
Catmull-Rom interpolation), against heyoka.py on the same physics.

heyoka's model is written here from the physics, not from derive/ or generated/: the state is
the Euler angles (phi, theta, psi) and the inertial body rate Omega (body components), with

* Euler's equations of a symmetric top, I = diag(I_xy, I_xy, I_z), and the Euler kinematics of
  R = Rz(psi) Rx(theta) Rz(phi) (reference -> body) inverted for the Euler rates;
* the torque of each field f, K_f = P_f (k1_f p_bz + k0_f)(z_hat x p_body) with
  p_body = R p_hat_f (the fully lit shield; k1_f, k0_f numbers taken from the generated torque
  coefficients of the field's optics: the spacecraft's for sunlight, the absorbed model for the
  wind, as in scripts/bench_sunline.py);
* each field between two grid nodes: P_f and the three components of its direction as the cubic
  Catmull-Rom polynomials of the cell in tau = t - t_i (written out here from the textbook
  Hermite form with tangents (v_{i+1} - v_{i-1})/2 and linear end ghosts), the direction
  normalized; the cell's 17 coefficients per field are heyoka parameters, set before each cell,
  and each cell is one propagate_until to its end node (a Python loop over the cells: heyoka has
  no tabulated inputs).  The table of coefficients is computed before the timed runs.

heyoka runs it on the plain state and with the mean rates of phi and psi taken out (phi =
v + W_phi t, psi = u + W_psi t), over a sweep of tolerances; the project runs st.Taylor (the
generated recurrences of derive/taylor_fields.py) and DOP853 over sweeps.
Reference: the same heyoka model in long double (tol its epsilon) on the plain state.

Grades as the Sun-line bench (the final state after the span; each side's fastest setting
meeting it): astrometry, 365 d, |d phi|, |d theta| <= 1e-9 rad, |d psi| <= 1e-8 rad;
engineering, 30 d, |d phi|, |d theta| <= 1e-10 rad, |d psi| <= 1e-10 |psi|.
"""
import math
import sys
import time

import numpy as np

import symtop_gen as st
from bench_timing import ALTERNATE_ROUNDS, alternate, timed
from symtop_gen.environment.pressure import RadiationField, SolarWindField
from symtop_gen.generated import shield_torque as GS

DAY = 86400.0
SC = st.FAME
W = 2 * math.pi / st.FAME_SPIN_PERIOD
Y0 = np.array([0.0, st.FAME_SUN_ANGLE, 0.0, 0.0, 0.0, W])
GRID = 600.0
GRADES = {"astrometry": (365.0, lambda psi: (1e-9, 1e-9, 1e-8)),
          "engineering": (30.0, lambda psi: (1e-10, 1e-10, 1e-10 * abs(psi)))}
OUR_SWEEP = (("Taylor", 1e-10), ("Taylor", 1e-11), ("Taylor", 1e-12), ("Taylor", 1e-13),
             ("Taylor", 1e-14), ("Taylor", 1e-15), ("Taylor", 2.0 ** -52),
             ("DOP853", 1e-11), ("DOP853", 1e-12), ("DOP853", 1e-13), ("DOP853", 1e-14))
HY_SWEEP = (1e-10, 1e-11, 1e-12, 1e-13, 1e-14, 1e-15, 2.0 ** -52)
PER_FIELD = 17


def log(*a):
    print(*a, file=sys.stderr, flush=True)


def fields(days):
    """Sunlight and the solar wind on one 600 s grid covering the span (fixed seeds)."""
    end = (days + 1.0) * DAY
    return [RadiationField().realize(0.0, end, GRID, seed=11),
            SolarWindField().realize(0.0, end, GRID, seed=12)]


def _cubic_cells(v, dt):
    """(n - 1, 4): each cell's Catmull-Rom polynomial in tau = t - t_i (textbook Hermite form:
    tangents (v_{i+1} - v_{i-1})/2 per grid step, linear ghost points at the ends)."""
    v = np.asarray(v, dtype=float)
    ext = np.concatenate([[2 * v[0] - v[1]], v, [2 * v[-1] - v[-2]]])
    m = 0.5 * (ext[2:] - ext[:-2])                       # tangent at each node
    p1, p2, m1, m2 = v[:-1], v[1:], m[:-1], m[1:]
    # h00 p1 + h10 m1 + h01 p2 + h11 m2 in powers of s = tau / dt
    c0 = p1
    c1 = m1
    c2 = -3 * p1 - 2 * m1 + 3 * p2 - m2
    c3 = 2 * p1 + m1 - 2 * p2 + m2
    return np.stack([c0, c1 / dt, c2 / dt ** 2, c3 / dt ** 3], axis=1)


def parameter_table(series, n_cells):
    """(n_cells, 2 * PER_FIELD): per field (t_i, P's 4, X's 4, Y's 4, Z's 4) of each cell."""
    cols = []
    for s in series:
        t_i = s.t0 + s.dt * np.arange(n_cells)
        cols.append(t_i[:, None])
        cols.append(_cubic_cells(s.P, s.dt)[:n_cells])
        for c in range(3):
            cols.append(_cubic_cells(s.p_hat[:, c], s.dt)[:n_cells])
    return np.concatenate(cols, axis=1)


def optics(series):
    """(k1, k0) of each field: the spacecraft's optics, the absorbed model for the wind."""
    out = []
    for s in series:
        g = SC.geom.copy()
        if s.albedo_override is not None:
            g[4:8] = 0.0
        k = np.empty(2)
        GS.torque_coefficients(g, k)
        out.append((float(k[0]), float(k[1])))
    return out


def _mat(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def heyoka_system(hy, ks, w=None):
    """[(var, rhs)] of the module docstring's model, the cells' coefficients as parameters."""
    names = ("v", "theta", "u") if w is not None else ("phi", "theta", "psi")
    a1, th, a3, Ox, Oy, Oz = hy.make_vars(*names, "Omega_x", "Omega_y", "Omega_z")
    ph = a1 + w[0] * hy.time if w is not None else a1
    ps = a3 + w[1] * hy.time if w is not None else a3
    I_xy, I_z = float(SC.I_xy), float(SC.I_z)
    sf, cf, st_, ct, sp_, cp = (hy.sin(ph), hy.cos(ph), hy.sin(th), hy.cos(th), hy.sin(ps),
                                hy.cos(ps))
    R = _mat([[cp, sp_, 0.0], [-sp_, cp, 0.0], [0.0, 0.0, 1.0]],
             _mat([[1.0, 0.0, 0.0], [0.0, ct, st_], [0.0, -st_, ct]],
                  [[cf, sf, 0.0], [-sf, cf, 0.0], [0.0, 0.0, 1.0]]))
    Kx = Ky = hy.expression(0.0)
    for f, (k1, k0) in enumerate(ks):
        b = PER_FIELD * f
        tau = hy.time - hy.par[b]

        def cubic(j):
            c = [hy.par[b + 1 + 4 * j + i] for i in range(4)]
            return c[0] + tau * (c[1] + tau * (c[2] + tau * c[3]))

        P = cubic(0)
        q = [cubic(1), cubic(2), cubic(3)]
        inv = 1.0 / hy.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2])
        p_ref = [qc * inv for qc in q]
        pb = [R[i][0] * p_ref[0] + R[i][1] * p_ref[1] + R[i][2] * p_ref[2] for i in range(3)]
        g = P * (k1 * pb[2] + k0)
        Kx = Kx - g * pb[1]
        Ky = Ky + g * pb[0]
    dphi = (Ox * sp_ + Oy * cp) / st_
    dth = Ox * cp - Oy * sp_
    dpsi = Oz - dphi * ct
    rhs = [dphi - w[0] if w is not None else dphi, dth, dpsi - w[1] if w is not None else dpsi,
           ((I_xy - I_z) * Oy * Oz + Kx) / I_xy, ((I_z - I_xy) * Oz * Ox + Ky) / I_xy,
           hy.expression(0.0)]
    return list(zip((a1, th, a3, Ox, Oy, Oz), rhs))


def heyoka_start(w=None):
    ph, th, ps, dph, dth, dps = Y0
    c, s = math.cos, math.sin
    return [ph, th, ps, dph * s(th) * s(ps) + dth * c(ps), dph * s(th) * c(ps) - dth * s(ps),
            dph * c(th) + dps]


def heyoka_run(ta, x0, table, T, dtype=float):
    """Cell by cell to T: the cell's coefficients, then propagate_until its end node."""
    ta.time = dtype(0)
    ta.state[:] = np.array(x0, dtype=dtype)
    n = int(round(T / GRID))
    steps = 0
    pars = ta.pars
    for i in range(n):
        pars[:] = table[i]
        res = ta.propagate_until(dtype((i + 1) * GRID))
        steps += int(res[3])
    return steps


def heyoka_angles(ta, T, w=None):
    x = np.asarray(ta.state, dtype=np.longdouble)
    if w is None:
        return x[:3].copy()
    return np.array([x[0] + np.longdouble(w[0]) * T, x[1], x[2] + np.longdouble(w[1]) * T])


def check_agreement(hy):
    """Max |d angle| between st.Taylor (tol 1e-18) and the heyoka model (tol 1e-18, long
    double) over 2 days: two independent models of the same physics."""
    series = fields(2.0)
    env = st.PressureFields(series)
    ks = optics(series)
    table = parameter_table(series, int(2 * DAY / GRID))
    ta = hy.taylor_adaptive(heyoka_system(hy, ks), [np.longdouble(v) for v in heyoka_start()],
                            fp_type=np.longdouble, pars=np.zeros(2 * PER_FIELD, np.longdouble))
    heyoka_run(ta, heyoka_start(), table.astype(np.longdouble), 2 * DAY, np.longdouble)
    r = st.simulate(SC, Y0, 2 * DAY, env, propagator=st.Taylor(tol=1e-18))
    return float(np.max(np.abs(np.asarray(r.y_final[:3], dtype=np.longdouble)
                               - heyoka_angles(ta, 2 * DAY))))


def section(hy, quick=False):
    """Report lines of the fields bench."""
    L = ["### Pressure fields (sunlight and solar wind, 600 s grid): st.Taylor vs heyoka.py", ""]
    if quick:
        L += ["--quick: not run (scripts/bench.py --fields, or make bench, runs it).", ""]
        return L
    if hy is None:
        L += ["heyoka.py not importable (pip install -e \".[bench]\"): the fields comparison "
              "is skipped.", ""]
        return L
    agree = check_agreement(hy)
    log(f"fields: agreement of the two models over 2 d: {agree:.1e} rad")
    L += ["heyoka's model: written in scripts/bench_fields.py from the physics (Euler's "
          "equations in the body rate, each field's fully lit torque, the cells' Catmull-Rom "
          "polynomials as parameters set cell by cell), not from derive/ or generated/.  "
          f"It agrees with st.Taylor to {agree:.1e} rad over 2 days (both at tol 1e-18, "
          "heyoka in long double).  Reference: the same heyoka model in long double.  Errors: "
          "final state after the span.  Wall times: medians (the table: of each setting's runs in "
          "a row; the summary: the two fastest settings re-timed in turns, "
          f"{ALTERNATE_ROUNDS} runs each); heyoka's JIT in its own column; "
          "the table of cell coefficients heyoka reads is computed before the timed runs.  "
          "Grades as the Sun-line bench.", ""]
    summary = []
    for grade, (days, target) in GRADES.items():
        T = days * DAY
        series = fields(days)
        env = st.PressureFields(series)
        ks = optics(series)
        n_cells = int(round(T / GRID))
        table = parameter_table(series, n_cells)
        r0 = st.simulate(SC, Y0, 10.0, env, propagator=st.Taylor())
        w = r0.mean_rates
        t0 = time.perf_counter()
        ta_ref = hy.taylor_adaptive(heyoka_system(hy, ks), [np.longdouble(v) for v in heyoka_start()],
                                    fp_type=np.longdouble,
                                    pars=np.zeros(2 * PER_FIELD, np.longdouble))
        jit_ref = time.perf_counter() - t0
        t0 = time.perf_counter()
        heyoka_run(ta_ref, heyoka_start(), table.astype(np.longdouble), T, np.longdouble)
        t_ref = time.perf_counter() - t0
        ref = heyoka_angles(ta_ref, T)
        tg = target(float(ref[2]))
        log(f"fields {grade}: long-double reference {t_ref:.1f} s")
        rows = []
        n = 3 if days > 100 else 5
        for kind, tol in OUR_SWEEP:
            prop = (st.Taylor(tol=tol) if kind == "Taylor"
                    else st.DOP853(rtol=tol, atol=tol * 1e-3))
            st.simulate(SC, Y0, 10.0, env, propagator=prop)          # JIT / disk cache
            run = (lambda prop=prop: st.simulate(SC, Y0, T, env, propagator=prop))
            tm, r = timed(run, n)
            assert r.status == 0, r.message
            e = [abs(float(np.longdouble(r.y_final[i]) - ref[i])) for i in range(3)]
            name = ("st.Taylor (generated kernels, mean rates out)" if kind == "Taylor"
                    else "st.DOP853 (plain state)")
            rows.append((name, tol, getattr(r, "order", "-"), n, tm, r.n_steps, e, None, run))
            log("fields", grade, rows[-1])
        for kind, ww in (("plain", None), ("mean rates out", w)):
            sys_h = heyoka_system(hy, ks, ww)
            for tol in HY_SWEEP:
                t0 = time.perf_counter()
                ta = hy.taylor_adaptive(sys_h, heyoka_start(ww), tol=tol,
                                        pars=np.zeros(2 * PER_FIELD))
                jit = time.perf_counter() - t0
                x0 = heyoka_start(ww)
                run = (lambda ta=ta, x0=x0: heyoka_run(ta, x0, table, T))
                tm, steps = timed(run, n)
                a = heyoka_angles(ta, T, ww)
                e = [abs(float(a[i] - ref[i])) for i in range(3)]
                rows.append((f"heyoka.py ({kind})", tol, ta.order, n, tm, steps, e, jit, run))
                log("fields", grade, rows[-1])
        L.append(f"#### {grade} grade ({days:g} d; target phi, theta <= {tg[0]:.1e} rad, "
                 f"psi <= {tg[2]:.1e} rad)")
        L.append("")
        L.append(f"Reference: heyoka long double, {t_ref:.2f} s, JIT {jit_ref:.2f} s.")
        L.append("")
        L.append("| run | tol | order | runs | median wall (s) | steps | heyoka JIT (s) | "
                 "err phi | err theta | err psi | meets |")
        L.append("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|")
        best = {}
        for name, tol, order, n_, tm, steps, e, jit, run in rows:
            ok = all(x <= t for x, t in zip(e, tg))
            side = "project" if name.startswith("st.") else "heyoka"
            if ok and (side not in best or tm < best[side][0]):
                best[side] = (tm, name, tol, steps, run)
            L.append(f"| {name} | {tol:.1e} | {order} | {n_} | {tm:.4g} | {steps} | "
                     + (f"{jit:.2f}" if jit is not None else "-")
                     + f" | {e[0]:.1e} | {e[1]:.1e} | {e[2]:.1e} | {'yes' if ok else 'no'} |")
        L.append("")
        line = f"fields, {grade}: "
        if len(best) == 2:
            # the two fastest settings re-timed in turns (ours, heyoka's, ours, ...), so that a
            # busy spell of the machine falls on both sides alike
            alt = alternate([best["project"][4], best["heyoka"][4]], ALTERNATE_ROUNDS)
            best = {k: (t,) + best[k][1:] for k, t in zip(("project", "heyoka"), alt)}
        for side in ("project", "heyoka"):
            if side in best:
                tm, name, tol, steps = best[side][:4]
                line += (f"{side} fastest meeting it {tm:.4g} s ({name}, tol {tol:.1e}, "
                         f"{steps} steps); ")
            else:
                line += f"{side}: no setting of the sweep meets it; "
        if len(best) == 2:
            line += (f"**project / heyoka = {best['project'][0] / best['heyoka'][0]:.2f}** "
                     f"(medians of {ALTERNATE_ROUNDS} runs each, in turns)")
        L.append(line)
        L.append("")
        summary.append(line)
    L.append("Summary:")
    L.append("")
    L += [f"- {s}" for s in summary]
    L.append("")
    return L


if __name__ == "__main__":
    import heyoka
    print("\n".join(section(heyoka)))
