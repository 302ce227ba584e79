"""The Sun-line bench (scripts/bench.py --sunline): st.simulate with st.Taylor on the symmetric
top in the Sun-line frame, circular and Kepler orbits, against heyoka.py on the same physics.

heyoka's model is written here from the physics, not from derive/ or generated/: the state is
the Euler angles (phi, theta, psi) measured from the Sun-line frame and the inertial body rate
Omega (body components), with

* Euler's equations of a symmetric top, I = diag(I_xy, I_xy, I_z):
  I_xy Omega_x' = (I_xy - I_z) Omega_y Omega_z + K_x,  I_xy Omega_y' = (I_z - I_xy) Omega_z
  Omega_x + K_y,  I_z Omega_z' = K_z;
* the kinematics of R = Rz(psi) Rx(theta) Rz(phi) (reference -> body), the reference frame
  turning at lambda' about its +Y axis: Omega - lambda' R e_Y = (phi' sin(theta) sin(psi) +
  theta' cos(psi), phi' sin(theta) cos(psi) - theta' sin(psi), phi' cos(theta) + psi'),
  inverted for the Euler rates;
* the torque of the fully lit shield, K = P (1 AU/r)^2 (k1 p_bz + k0)(z_hat x p_body) with
  p_body = R p_hat (the spacecraft's k1, k0 are numbers taken from st.FAME's torque
  coefficients: the torque law of the memo, checked against a surface quadrature elsewhere);
* the orbit: circular, lambda' = n; Kepler, the true anomaly nu with the textbook
  nu' = n (1 + e cos nu)^2 / (1 - e^2)^(3/2) and 1 AU/r = (1 + e cos nu)/(1 - e^2); nu(0) from
  Kepler's equation by SciPy's brentq.

No lambda'' enters: the body rate is inertial.  heyoka runs it on the plain state and with the
mean rates of phi and psi taken out (phi = v + W_phi t, psi = u + W_psi t, heyoka's time
variable), each over a sweep of tolerances.

Reference: the same heyoka model in long double (80-bit, tol = its epsilon) on the plain state.
It is more accurate than both sides; its agreement with st.Taylor at machine epsilon on both
models (two independent models, one reference) is the first row of each table.

Grades (the final state after the span; each side's fastest setting meeting it):
* astrometry: 365 days, |d phi|, |d theta| <= 1e-9 rad (the axis), |d psi| <= 1e-8 rad (the
  spin phase);
* engineering: 30 days, 1e-10 relative: |d phi|, |d theta| <= 1e-10 rad, |d psi| <= 1e-10 |psi|.
"""
import math
import sys
import time

import numpy as np

import symtop_gen as st
from bench_timing import ALTERNATE_ROUNDS, alternate, timed
from symtop_gen.generated import shield_torque as GS
from symtop_gen.generated.constants import RADIATION_PRESSURE_1AU, SIDEREAL_YEAR

DAY = 86400.0
SC = st.FAME
W = 2 * math.pi / st.FAME_SPIN_PERIOD
Y0 = np.array([0.0, st.FAME_SUN_ANGLE, 0.0, 0.0, 0.0, W])
P_HAT = np.array([0.0, 0.0, -1.0])
P = RADIATION_PRESSURE_1AU
N_ORB = 2 * math.pi / SIDEREAL_YEAR
E_KEPLER = 0.0167
M0_KEPLER = 0.9
GRADES = {"astrometry": (365.0, lambda psi: (1e-9, 1e-9, 1e-8)),
          "engineering": (30.0, lambda psi: (1e-10, 1e-10, 1e-10 * abs(psi)))}
OUR_SWEEP = (1e-10, 1e-11, 1e-12, 1e-13, 1e-14, 1e-15, 2.0 ** -52)
HY_SWEEP = (1e-10, 1e-11, 1e-12, 1e-13, 1e-14, 1e-15, 2.0 ** -52)


def log(*a):
    print(*a, file=sys.stderr, flush=True)


def environment(orbit):
    if orbit == "kepler":
        return st.SunLine(P_HAT, P, orbit="kepler", eccentricity=E_KEPLER,
                          mean_anomaly0=M0_KEPLER)
    return st.SunLine(P_HAT, P)


def nu0_kepler(e=E_KEPLER, M=M0_KEPLER):
    """nu at t = 0: Kepler's equation E - e sin E = M by brentq, the half-angle formula."""
    from scipy.optimize import brentq
    E = brentq(lambda x: x - e * math.sin(x) - M, M - 1.0, M + 1.0, xtol=1e-16, rtol=1e-15)
    return 2 * math.atan(math.sqrt((1 + e) / (1 - e)) * math.tan(E / 2))


# ------------------------------------------------------------------ heyoka's model
def _mat(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def fame_k(hy, u):
    """st.FAME's fully lit k(u) = k1 u + k0 as a heyoka expression of u = p_bz."""
    k = np.empty(2)
    GS.torque_coefficients(SC.geom, k)
    return float(k[0]) * u + float(k[1])


def heyoka_system(hy, orbit, w=None, sc=SC, k_of_u=fame_k):
    """[(var, rhs)] of the model in the module docstring; w = (W_phi, W_psi) for the state with
    the mean rates taken out (then the first and third variables are v, u), else plain; sc the
    spacecraft (I_xy, I_z), k_of_u(hy, u) its k as an expression of u = p_bz."""
    names = ("v", "theta", "u") if w is not None else ("phi", "theta", "psi")
    a1, th, a3, Ox, Oy, Oz = hy.make_vars(*names, "Omega_x", "Omega_y", "Omega_z")
    ph = a1 + w[0] * hy.time if w is not None else a1
    ps = a3 + w[1] * hy.time if w is not None else a3
    I_xy, I_z = float(sc.I_xy), float(sc.I_z)
    sf, cf, st_, ct, sp_, cp = (hy.sin(ph), hy.cos(ph), hy.sin(th), hy.cos(th), hy.sin(ps),
                                hy.cos(ps))
    Rz_phi = [[cf, sf, 0.0], [-sf, cf, 0.0], [0.0, 0.0, 1.0]]
    Rx = [[1.0, 0.0, 0.0], [0.0, ct, st_], [0.0, -st_, ct]]
    Rz_psi = [[cp, sp_, 0.0], [-sp_, cp, 0.0], [0.0, 0.0, 1.0]]
    R = _mat(Rz_psi, _mat(Rx, Rz_phi))
    extra = []
    if orbit == "kepler":
        nu = hy.make_vars("nu")
        e = E_KEPLER
        q = 1.0 + e * hy.cos(nu)
        dlam = N_ORB * q * q / (1.0 - e * e) ** 1.5
        scale = (q / (1.0 - e * e)) ** 2
        extra = [(nu, dlam)]
    else:
        dlam, scale = N_ORB, 1.0
    pb = [sum(R[i][j] * float(P_HAT[j]) for j in range(3)) for i in range(3)]
    f = P * scale * k_of_u(hy, pb[2])
    Kx, Ky = -f * pb[1], f * pb[0]
    # the Euler part of the body rate: Omega - lambda' R e_Y
    wx, wy, wz = Ox - dlam * R[0][1], Oy - dlam * R[1][1], Oz - dlam * R[2][1]
    dphi = (wx * sp_ + wy * cp) / st_
    dth = wx * cp - wy * sp_
    dpsi = wz - dphi * ct
    rhs = [dphi - w[0] if w is not None else dphi, dth, dpsi - w[1] if w is not None else dpsi,
           ((I_xy - I_z) * Oy * Oz + Kx) / I_xy, ((I_z - I_xy) * Oz * Ox + Ky) / I_xy, hy.expression(0.0)]
    return list(zip((a1, th, a3, Ox, Oy, Oz), rhs)) + extra


def heyoka_start(orbit, w=None, y0=Y0):
    """The initial state of heyoka_system from y0 (Euler rates -> inertial body rate)."""
    ph, th, ps, dph, dth, dps = y0
    dlam = N_ORB
    nu0 = None
    if orbit == "kepler":
        nu0 = nu0_kepler()
        dlam = N_ORB * (1 + E_KEPLER * math.cos(nu0)) ** 2 / (1 - E_KEPLER ** 2) ** 1.5
    c, s = math.cos, math.sin
    R = _mat([[c(ps), s(ps), 0], [-s(ps), c(ps), 0], [0, 0, 1]],
             _mat([[1, 0, 0], [0, c(th), s(th)], [0, -s(th), c(th)]],
                  [[c(ph), s(ph), 0], [-s(ph), c(ph), 0], [0, 0, 1]]))
    wx = dph * s(th) * s(ps) + dth * c(ps)
    wy = dph * s(th) * c(ps) - dth * s(ps)
    wz = dph * c(th) + dps
    x = [ph, th, ps, wx + dlam * R[0][1], wy + dlam * R[1][1], wz + dlam * R[2][1]]
    return x + ([nu0] if nu0 is not None else [])


def heyoka_angles(ta, T, w=None):
    """(phi, theta, psi) of a heyoka integrator's state at time T."""
    x = np.asarray(ta.state, dtype=np.longdouble)
    if w is None:
        return x[:3].copy()
    return np.array([x[0] + np.longdouble(w[0]) * T, x[1], x[2] + np.longdouble(w[1]) * T])


# ------------------------------------------------------------------ the section
def section(hy, quick=False, sc=SC, y0=Y0, k_of_u=fame_k, title=None, intro=(), label=""):
    """Report lines of the Sun-line bench: st.FAME, or the spacecraft sc from y0 with heyoka's
    k_of_u (scripts/bench_shadowed.py: a shadowed shape); label prefixes the summary lines."""
    L = [title or "### Sun-line model (symmetric top, Sun-line frame): st.Taylor vs heyoka.py",
         ""]
    if quick:
        # the smoke run's time budget has no room for compiling the Sun-line kernels
        L += ["--quick: not run (scripts/bench.py --sunline, or make bench, runs it).", ""]
        return L
    if hy is None:
        L += ["heyoka.py not importable (pip install -e \".[bench]\"): the Sun-line comparison "
              "is skipped.", ""]
        return L
    L += ["heyoka's model: written in scripts/bench_sunline.py from the physics (Euler's "
          "equations in the body rate, the kinematics of the turning frame, the textbook "
          "true-anomaly equation), not from derive/ or generated/.  Reference: the same heyoka "
          "model in long double.  Errors: final state after the span.  Wall times: medians (the "
          "summary's: each side's fastest setting re-timed in turns, "
          f"{ALTERNATE_ROUNDS} runs each); "
          "heyoka's JIT (taylor_adaptive construction) in its own column.  Engineering grade: "
          "30 d, |d phi|, |d theta| <= 1e-10 rad, |d psi| <= 1e-10 |psi|; astrometry: 365 d, "
          "axis <= 1e-9 rad, spin phase <= 1e-8 rad.", ""] + list(intro)
    summary = []
    for orbit in ("circular", "kepler"):
        m = environment(orbit)
        # our run's own mean rates: heyoka's detrended state uses the same
        r0 = st.simulate(sc, y0, 10.0, m, propagator=st.Taylor())
        w = r0.mean_rates
        t0 = time.perf_counter()
        ta_ref = hy.taylor_adaptive(heyoka_system(hy, orbit, sc=sc, k_of_u=k_of_u),
                                    [np.longdouble(v) for v in heyoka_start(orbit, y0=y0)],
                                    fp_type=np.longdouble)
        jit_ref = time.perf_counter() - t0
        jits = {}
        tas = {}
        for kind, ww in (("plain", None), ("mean rates out", w)):
            sys_h = heyoka_system(hy, orbit, ww, sc=sc, k_of_u=k_of_u)
            for tol in HY_SWEEP:
                t0 = time.perf_counter()
                tas[(kind, tol)] = hy.taylor_adaptive(sys_h, heyoka_start(orbit, ww, y0=y0),
                                                      tol=tol)
                jits[(kind, tol)] = time.perf_counter() - t0
        for tol in OUR_SWEEP:                                     # our JIT / disk cache
            st.simulate(sc, y0, 10.0, m, propagator=st.Taylor(tol=tol))
        for grade, (days, target) in GRADES.items():
            T = days * DAY
            t0 = time.perf_counter()
            ta_ref.time = np.longdouble(0)
            ta_ref.state[:] = np.array(heyoka_start(orbit, y0=y0), dtype=np.longdouble)
            ta_ref.propagate_until(np.longdouble(T))
            t_ref = time.perf_counter() - t0
            ref = heyoka_angles(ta_ref, T)
            tg = target(float(ref[2]))
            log(f"sunline {orbit} {grade}: long-double reference {t_ref:.1f} s")
            rows = []
            n = 3 if days > 100 else 5
            for tol in OUR_SWEEP:
                ours = (lambda tol=tol, T=T: st.simulate(sc, y0, T, m,
                                                         propagator=st.Taylor(tol=tol)))
                tm, r = timed(ours, n)
                assert r.status == 0, r.message
                e = [abs(float(np.longdouble(r.y_final[i]) - ref[i])) for i in range(3)]
                rows.append(("st.Taylor (generated kernels, mean rates out)", tol, r.order, n,
                             tm, r.n_steps, e, None, ours))
                log(orbit, grade, rows[-1])
            for (kind, tol), ta in tas.items():
                x0 = heyoka_start(orbit, None if kind == "plain" else w, y0=y0)

                def run(ta=ta, x0=x0, T=T):
                    ta.time = 0.0
                    ta.state[:] = x0
                    return ta.propagate_until(T)

                tm, res = timed(run, n)
                a = heyoka_angles(ta, T, None if kind == "plain" else w)
                e = [abs(float(a[i] - ref[i])) for i in range(3)]
                rows.append((f"heyoka.py ({kind})", tol, ta.order, n, tm, int(res[3]), e,
                             jits[(kind, tol)], run))
                log(orbit, grade, rows[-1])
            L.append(f"#### {orbit} orbit, {grade} grade ({days:g} d; target phi, theta <= "
                     f"{tg[0]:.1e} rad, psi <= {tg[2]:.1e} rad)")
            L.append("")
            L.append(f"Reference: heyoka long double, {t_ref:.2f} s, JIT {jit_ref:.2f} s.")
            L.append("")
            L.append("| run | tol | order | runs | median wall (s) | steps | heyoka JIT (s) | "
                     "err phi | err theta | err psi | meets |")
            L.append("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|")
            best = {}
            for name, tol, order, n_, tm, steps, e, jit, fn in rows:
                ok = all(x <= t for x, t in zip(e, tg))
                side = "project" if name.startswith("st.") else "heyoka"
                if ok and (side not in best or tm < best[side][0]):
                    best[side] = (tm, name, tol, steps, fn)
                L.append(f"| {name} | {tol:.1e} | {order} | {n_} | {tm:.4g} | {steps} | "
                         + (f"{jit:.2f}" if jit is not None else "-")
                         + f" | {e[0]:.1e} | {e[1]:.1e} | {e[2]:.1e} | {'yes' if ok else 'no'} |")
            L.append("")
            line = f"{label}{orbit}, {grade}: "
            if len(best) == 2:        # the two fastest settings re-timed in turns
                alt = alternate([best["project"][4], best["heyoka"][4]], ALTERNATE_ROUNDS)
                best = {k: (t,) + best[k][1:] for k, t in zip(("project", "heyoka"), alt)}
            for side in ("project", "heyoka"):
                if side in best:
                    tm, name, tol, steps = best[side][:4]
                    line += f"{side} fastest meeting it {tm:.4g} s ({name}, tol {tol:.1e}, " \
                            f"{steps} steps); "
                else:
                    line += f"{side}: no setting of the sweep meets it; "
            if len(best) == 2:
                ratio = best["project"][0] / best["heyoka"][0]
                line += (f"**project / heyoka = {ratio:.2f}** (medians of {ALTERNATE_ROUNDS} "
                         "runs each, in turns)")
            L.append(line)
            L.append("")
            summary.append(line)
    L.append("Summary:")
    L.append("")
    L += [f"- {s}" for s in summary]
    L.append("")
    return L
