"""The shadowed-shape bench (scripts/bench.py --shadowed): st.simulate with the exact solution and
DOP853 on a shape that shades itself, under a fixed Sun, against heyoka.py on the same physics.

The shape: the spinner preset (symtop_gen.models.shape_presets.spinner_with_flared_shield: a
flat top, a flared conical shield, a closed body under it) at a 60 deg Sun angle, where
sunlight reaches the body under the shield's rim and the shield shades part of it: k(u) there
is the shadow table (models.shadow_table).  FAME's 20-minute spin, theta' = 0 at t = 0,
p_hat = -Z, P at 1 AU: the nutation is 2.4e-3 rad wide, between two turning points inside one
piece of the table.

heyoka's model is written here, not from derive/ or generated/: the state is the Euler angles
(phi, theta, psi), R = Rz(psi) Rx(theta) Rz(phi) (reference -> body), and the inertial body
rate Omega, with Euler's equations of a symmetric top, I = diag(I_xy, I_xy, I_z), the Euler
kinematics inverted for the Euler rates, and the torque K = P k(u) (e_z x p_body),
u = e_z . p_body (the axial symmetry: a body of revolution feels no torque about its axis and
none along p).  heyoka has no ray tracing, so its k is a polynomial: a Chebyshev fit of degree
FIT_DEGREE to the direct integral (models.shadow.k_direct: the surface integral over the lit,
unshadowed parts of every face, ray-tested) at FIT_DEGREE + 1 Chebyshev nodes of an interval
that holds the nutation's u range with a margin (FIT_MARGIN of its width on both sides), not to
the project's table.  Its miss against the direct integral is measured at FIT_CHECKS further
points of the interval and printed, as is the project's table's there.

The project runs the exact solution (st.Exact: st.exact_motion's shape regime, the potential
V(u) from the table by quadrature, then the quadratures of the symmetric top; built anew in
every timed run), DOP853 on the plain and the scaled state, and st.Taylor (the table-cell
kernels of generated/taylor_table.py).  heyoka runs its model on the plain state and with the
mean rates of phi and psi taken out, over a sweep of tolerances.  Reference: the same heyoka
model in long double (tol its epsilon) on the plain state.

``sunline_section``: the same shape and start in the Sun-line frame (circular and Kepler
orbits), where p_hat turns and there is no exact solution: st.Taylor against heyoka.py through
scripts/bench_sunline.py's section, heyoka's k a Chebyshev fit to the direct integral over the
year's u range (the lowest degree meeting it to 1e-14 of |k|).

Grades as the Sun-line and partly lit benches (the final state after the span; each side's
fastest setting meeting it): astrometry, 365 d, |d phi|, |d theta| <= 1e-9 rad, |d psi| <=
1e-8 rad; engineering, 30 d, |d phi|, |d theta| <= 1e-10 rad, |d psi| <= 1e-10 |psi|.
"""
import math
import sys
import time

import numpy as np

import symtop_gen as st
from bench_partly_lit import GRADES, HY_SWEEP, OUR_SWEEP, _mat, heyoka_angles
from bench_timing import timed
from symtop_gen.generated.constants import RADIATION_PRESSURE_1AU
from symtop_gen.models import shape_presets as SP
from symtop_gen.models.shadow import k_direct

DAY = 86400.0
W = 2 * math.pi / st.FAME_SPIN_PERIOD
SUN_ANGLE = math.radians(60.0)
Y0 = np.array([0.0, SUN_ANGLE, 0.0, 0.0, 0.0, W])
P_HAT = np.array([0.0, 0.0, -1.0])
P = RADIATION_PRESSURE_1AU
#: heyoka's k(u): a Chebyshev fit of this degree over the nutation's u range ...
FIT_DEGREE = 10
#: ... widened by this fraction of its width on both sides
FIT_MARGIN = 0.25
#: points of the interval (uniform, seeded) where the fit is checked against the direct integral
FIT_CHECKS = 41


def log(*a):
    print(*a, file=sys.stderr, flush=True)


def spacecraft():
    return SP.spinner_with_flared_shield()


def fit_k(sc):
    """(monomial coefficients of k in x = (2u - a - b)/(b - a), highest first; a, b; the fit's
    largest miss against the direct integral at FIT_CHECKS points, of |k|; the table's there;
    the nutation's u range): heyoka's k(u) (module docstring)."""
    ex = st.exact_motion(sc, Y0, P_HAT, P)
    u_nut = np.sort(-np.cos(np.array(ex.turning_points)))     # u = p_z = -cos(theta)
    pad = FIT_MARGIN * (u_nut[1] - u_nut[0])
    a, b = float(u_nut[0] - pad), float(u_nut[1] + pad)
    n = FIT_DEGREE + 1
    x = np.cos(np.pi * (np.arange(n) + 0.5) / n)
    coef = np.polynomial.chebyshev.chebfit(x, k_direct(sc.shape, 0.5 * (a + b) + 0.5 * (b - a) * x),
                                           FIT_DEGREE)
    mono = np.polynomial.chebyshev.cheb2poly(coef)[::-1]
    xc = np.random.default_rng(5).uniform(-1.0, 1.0, FIT_CHECKS)
    uc = 0.5 * (a + b) + 0.5 * (b - a) * xc
    kd = k_direct(sc.shape, uc)
    scale = float(np.max(np.abs(kd)))
    miss = float(np.max(np.abs(np.polyval(mono, xc) - kd))) / scale
    miss_table = float(np.max(np.abs(sc.k(uc, 1.0) - kd))) / scale
    return mono, a, b, miss, miss_table, u_nut


def heyoka_system(hy, sc, fit, w=None):
    """[(var, rhs)] of the model; w = (W_phi, W_psi) for the state with the mean rates taken
    out (then the first and third variables are v, u), else plain."""
    mono, a, b = fit[:3]
    names = ("v", "theta", "u") if w is not None else ("phi", "theta", "psi")
    a1, th, a3, Ox, Oy, Oz = hy.make_vars(*names, "Omega_x", "Omega_y", "Omega_z")
    ph = a1 + w[0] * hy.time if w is not None else a1
    ps = a3 + w[1] * hy.time if w is not None else a3
    I_xy, I_z = float(sc.I_xy), float(sc.I_z)
    sf, cf, st_, ct, sp_, cp = (hy.sin(ph), hy.cos(ph), hy.sin(th), hy.cos(th), hy.sin(ps),
                                hy.cos(ps))
    R = _mat([[cp, sp_, 0.0], [-sp_, cp, 0.0], [0.0, 0.0, 1.0]],
             _mat([[1.0, 0.0, 0.0], [0.0, ct, st_], [0.0, -st_, ct]],
                  [[cf, sf, 0.0], [-sf, cf, 0.0], [0.0, 0.0, 1.0]]))
    pb = [sum(R[i][j] * float(P_HAT[j]) for j in range(3)) for i in range(3)]
    x = (2.0 * pb[2] - (a + b)) / (b - a)
    k = hy.expression(float(mono[0]))
    for c in mono[1:]:
        k = k * x + float(c)
    k = P * k
    Kx, Ky = -k * pb[1], k * pb[0]
    dphi = (Ox * sp_ + Oy * cp) / st_
    dth = Ox * cp - Oy * sp_
    dpsi = Oz - dphi * ct
    rhs = [dphi - w[0] if w is not None else dphi, dth, dpsi - w[1] if w is not None else dpsi,
           ((I_xy - I_z) * Oy * Oz + Kx) / I_xy, ((I_z - I_xy) * Oz * Ox + Ky) / I_xy,
           hy.expression(0.0)]
    return list(zip((a1, th, a3, Ox, Oy, Oz), rhs))


def heyoka_start():
    """The initial state of heyoka_system from Y0 (Euler rates -> body rate)."""
    ph, th, ps, dph, dth, dps = Y0
    c, s = math.cos, math.sin
    return [ph, th, ps, dph * s(th) * s(ps) + dth * c(ps), dph * s(th) * c(ps) - dth * s(ps),
            dph * c(th) + dps]


def mean_rates(sc):
    """(W_phi, W_psi), rad/s: phi and psi after one day of DOP853 at rtol 1e-12, over the day.
    Both sides detrend with these."""
    r = st.simulate(sc, Y0, DAY, P_HAT, P, propagator=st.DOP853(1e-12, 1e-14))
    return (float((r.y_final[0] - Y0[0]) / DAY), float((r.y_final[2] - Y0[2]) / DAY))


def propagator(kind, rtol, w):
    if kind == "plain":
        return st.DOP853(rtol=rtol, atol=rtol * 1e-2)
    return st.DOP853(rtol=rtol, atol=rtol * 1e-2, state="scaled", mean_rates=w)


def check_agreement(hy, sc, fit, hours=6.0):
    """The final-state difference of heyoka (double, tol eps) and st.simulate (DOP853 rtol
    1e-13) after ``hours``."""
    T = hours * 3600.0
    ta = hy.taylor_adaptive(heyoka_system(hy, sc, fit), heyoka_start())
    ta.propagate_until(T)
    r = st.simulate(sc, Y0, T, P_HAT, P, propagator=st.DOP853(1e-13, 1e-15))
    assert r.status == 0, r.message
    return np.abs(np.asarray(ta.state[:3]) - r.y_final[:3])


def fit_k_range(sc, a, b, rel=1e-14, degrees=range(8, 41, 2)):
    """(monomial coefficients in x = (2u - a - b)/(b - a), highest first; degree; the miss
    against the direct integral at FIT_CHECKS points, of |k|): the lowest degree of
    ``degrees`` whose Chebyshev fit to the direct integral on [a, b] misses it by <= rel."""
    xc = np.random.default_rng(5).uniform(-1.0, 1.0, FIT_CHECKS)
    kd = k_direct(sc.shape, 0.5 * (a + b) + 0.5 * (b - a) * xc)
    scale = float(np.max(np.abs(kd)))
    for deg in degrees:
        n = deg + 1
        x = np.cos(np.pi * (np.arange(n) + 0.5) / n)
        coef = np.polynomial.chebyshev.chebfit(
            x, k_direct(sc.shape, 0.5 * (a + b) + 0.5 * (b - a) * x), deg)
        mono = np.polynomial.chebyshev.cheb2poly(coef)[::-1]
        miss = float(np.max(np.abs(np.polyval(mono, xc) - kd))) / scale
        if miss <= rel:
            break
    return mono, deg, miss


def sunline_section(hy, quick=False):
    """Report lines: the same shape in the Sun-line frame (circular and Kepler orbits), where
    p_hat turns and no exact solution exists: st.Taylor (the table-cell kernels) against
    heyoka.py, through scripts/bench_sunline.py's section with this spacecraft, start and k."""
    import bench_sunline
    title = ("### Shadowed shape in the Sun-line frame (the spinner preset at a 60 deg Sun angle, "
             "k(u) from the shadow table): st.Taylor vs heyoka.py")
    if quick or hy is None:
        return bench_sunline.section(hy, quick, title=title)
    sc = spacecraft()
    lo, hi = np.inf, -np.inf
    for orbit in ("circular", "kepler"):
        r = st.simulate(sc, Y0, 365 * DAY, bench_sunline.environment(orbit),
                        t_eval=np.linspace(0.0, 365 * DAY, 3651), propagator=st.Taylor())
        assert r.status == 0, r.message
        u = -np.cos(r.y[1])
        lo, hi = min(lo, float(u.min())), max(hi, float(u.max()))
    pad = 0.25 * (hi - lo)                        # the samples miss the nutation's extremes
    a, b = lo - pad, hi + pad
    mono, deg, miss = fit_k_range(sc, a, b)
    blocks = sc.piece_blocks()
    j = next(i for i, bl in enumerate(blocks) if bl[0] <= a and b <= bl[1])
    intro = [f"The spacecraft: the spinner preset from `[0, 60 deg, 0, 0, 0, 2 pi/1200]`.  Over "
             f"the year u = z_hat . p_hat_body runs over [{lo:.4f}, {hi:.4f}] (sampled daily "
             f"/ 10), inside the table piece [{blocks[j][0]:.4f}, {blocks[j][1]:.4f}].  "
             f"heyoka's k: the lowest-degree Chebyshev fit to the direct integral "
             f"(models.shadow.k_direct) on [{a:.4f}, {b:.4f}] that meets it to 1e-14 of |k| "
             f"at {FIT_CHECKS} other points: degree {deg}, miss {miss:.1e}.  st.Taylor runs the "
             "table-cell kernels of generated/taylor_table.py (each step limited by the radius "
             "of the cell polynomial's square root too).", ""]

    def k_of_u(hy_, u):
        x = (2.0 * u - (a + b)) / (b - a)
        k = hy_.expression(float(mono[0]))
        for c in mono[1:]:
            k = k * x + float(c)
        return k

    return bench_sunline.section(hy, quick, sc=sc, y0=Y0, k_of_u=k_of_u, title=title,
                                 intro=intro, label="shadowed shape, ")


def taylor_refusal(sc):
    try:
        st.simulate(sc, Y0, DAY, P_HAT, P, propagator=st.Taylor())
    except ValueError as e:
        return str(e)
    return None


# ------------------------------------------------------------------ the section
def section(hy, quick=False):
    """Report lines of the shadowed-shape bench."""
    L = ["### Shadowed shape (fixed Sun, the spinner preset at a 60 deg Sun angle, k(u) from the "
         "shadow table): the exact solution and DOP853 vs heyoka.py", ""]
    if quick:
        L += ["--quick: not run (scripts/bench.py --shadowed runs it).", ""]
        return L
    if hy is None:
        L += ["heyoka.py not importable (pip install -e \".[bench]\"): skipped.", ""]
        return L
    sc = spacecraft()
    t0 = time.perf_counter()
    sc.shadow_table()
    t_table = time.perf_counter() - t0
    fit = fit_k(sc)
    mono, a, b, miss, miss_table, u_nut = fit
    d = check_agreement(hy, sc, fit)
    log(f"shadowed: fit miss {miss:.1e}, table miss {miss_table:.1e}, 6 h final angles {d}")
    refusal = taylor_refusal(sc)
    L += [f"The nutation's u = z_hat . p_hat_body runs over [{u_nut[0]:.6f}, {u_nut[1]:.6f}]; "
          f"the piece of the table holding it is analytic there.  The shadow table: "
          f"{t_table:.2f} s (built, or read from the disk cache).  heyoka's model: written in "
          "scripts/bench_shadowed.py (Euler's equations, K = P k(u) (e_z x p_body)), its k a "
          f"degree-{FIT_DEGREE} Chebyshev fit to the direct integral (models.shadow.k_direct) "
          f"on [{a:.6f}, {b:.6f}]: at {FIT_CHECKS} other points there the fit misses the direct "
          f"integral by {miss:.1e} of |k|, the project's table by {miss_table:.1e}.  After 6 h "
          f"heyoka (tol eps) and DOP853 (rtol 1e-13) differ by {d[0]:.1e} / {d[1]:.1e} / "
          f"{d[2]:.1e} rad (phi / theta / psi).  Reference: the same heyoka model in long "
          "double.  Errors: final state after the span.  Wall times: medians; heyoka's JIT in "
          "its own column.", ""]
    if refusal:
        L += [f"st.Taylor on this piece: refused (`{refusal}`).", ""]
    else:
        L += ["st.Taylor runs the piece with the table-cell kernels (generated/taylor_table.py).",
              ""]
    w = mean_rates(sc)                                  # the same detrending on both sides
    t0 = time.perf_counter()
    ta_ref = hy.taylor_adaptive(heyoka_system(hy, sc, fit),
                                [np.longdouble(v) for v in heyoka_start()], fp_type=np.longdouble)
    jit_ref = time.perf_counter() - t0
    tas, jits = {}, {}
    for kind, ww in (("plain", None), ("mean rates out", w)):
        sys_h = heyoka_system(hy, sc, fit, ww)
        for tol in HY_SWEEP:
            t0 = time.perf_counter()
            tas[(kind, tol)] = hy.taylor_adaptive(sys_h, heyoka_start(), tol=tol)
            jits[(kind, tol)] = time.perf_counter() - t0
    summary = []
    for grade, (days, target) in GRADES.items():
        T = days * DAY
        t0 = time.perf_counter()
        ta_ref.time = np.longdouble(0)
        ta_ref.state[:] = np.array(heyoka_start(), dtype=np.longdouble)
        ta_ref.propagate_until(np.longdouble(T))
        t_ref = time.perf_counter() - t0
        ref = heyoka_angles(ta_ref, T)
        tg = target(float(ref[2]))
        log(f"shadowed {grade}: long-double reference {t_ref:.1f} s")
        rows = []
        n = 3 if days > 100 else 5
        for kind, rtol in OUR_SWEEP:
            if grade == "astrometry" and kind == "plain" and rtol < 1e-12:
                continue                                   # tens of seconds, and it fails
            prop = propagator(kind, rtol, w)
            tm, r = timed(lambda: st.simulate(sc, Y0, T, P_HAT, P, propagator=prop), n)
            assert r.status == 0, r.message
            e = [abs(float(np.longdouble(r.y_final[i]) - ref[i])) for i in range(3)]
            rows.append((f"st.DOP853 ({kind})", rtol, "-", n, tm, r.n_steps, e, None))
            log("shadowed", grade, rows[-1])
        for tol in (1e-12, 1e-13, 1e-14, 2.0 ** -52):
            prop = st.Taylor(tol=tol)
            st.simulate(sc, Y0, 10.0, P_HAT, P, propagator=prop)            # compiled
            tm, r = timed(lambda: st.simulate(sc, Y0, T, P_HAT, P, propagator=prop), n)
            assert r.status == 0, r.message
            e = [abs(float(np.longdouble(r.y_final[i]) - ref[i])) for i in range(3)]
            rows.append(("st.Taylor (table cells, mean rates out)", tol, r.order, n, tm,
                         r.n_steps, e, None))
            log("shadowed", grade, rows[-1])
        # the exact solution, built anew in every timed run (the table is the spacecraft's)
        tm, r = timed(lambda: st.simulate(sc, Y0, T, P_HAT, P, propagator=st.Exact()), n)
        assert r.status == 0, r.message
        e = [abs(float(np.longdouble(r.y_final[i]) - ref[i])) for i in range(3)]
        rows.append(("st.Exact (closed form)", None, "-", n, tm, 0, e, None))
        log("shadowed", grade, rows[-1])
        for (kind, tol), ta in tas.items():
            x0 = heyoka_start()
            ww = None if kind == "plain" else w

            def run():
                ta.time = 0.0
                ta.state[:] = x0
                return ta.propagate_until(T)

            tm, res = timed(run, n)
            a_ = heyoka_angles(ta, T, ww)
            e = [abs(float(a_[i] - ref[i])) for i in range(3)]
            rows.append((f"heyoka.py ({kind})", tol, ta.order, n, tm, int(res[3]), e,
                         jits[(kind, tol)]))
            log("shadowed", grade, rows[-1])
        L.append(f"#### {grade} grade ({days:g} d; target phi, theta <= {tg[0]:.1e} rad, psi <= "
                 f"{tg[2]:.1e} rad)")
        L.append("")
        L.append(f"Reference: heyoka long double, {t_ref:.2f} s, JIT {jit_ref:.2f} s.")
        L.append("")
        L.append("| run | tol | order | runs | median wall (s) | steps | heyoka JIT (s) | "
                 "err phi | err theta | err psi | meets |")
        L.append("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|")
        best = {}
        for name, tol, order, n_, tm, steps, e, jit in rows:
            ok = all(x <= t for x, t in zip(e, tg))
            side = "project" if name.startswith("st.") else "heyoka"
            if ok and (side not in best or tm < best[side][0]):
                best[side] = (tm, name, tol, steps)
            L.append(f"| {name} | " + ("-" if tol is None else f"{tol:.1e}")
                     + f" | {order} | {n_} | {tm:.4g} | " + ("-" if not steps else f"{steps}")
                     + " | "
                     + (f"{jit:.2f}" if jit is not None else "-")
                     + f" | {e[0]:.1e} | {e[1]:.1e} | {e[2]:.1e} | {'yes' if ok else 'no'} |")
        L.append("")
        line = f"shadowed shape, {grade}: "
        for side in ("project", "heyoka"):
            if side in best:
                tm, name, tol, steps = best[side]
                line += (f"{side} fastest meeting it {tm:.4g} s ({name}"
                         + ("" if tol is None else f", tol {tol:.1e}, {steps} steps") + "); ")
            else:
                line += f"{side}: no setting of the sweep meets it; "
        if len(best) == 2:
            line += f"**project / heyoka = {best['project'][0] / best['heyoka'][0]:.3g}**"
        L.append(line)
        L.append("")
        summary.append(line)
    L.append("Summary:")
    L.append("")
    L += [f"- {s}" for s in summary]
    L.append("")
    return L


def crossing_section(quick=False):
    """Report lines: the spinner nutating across u = -5/13, a singular point of its shadow table
    (both pieces tables), 10 days under a fixed Sun: st.Taylor through the breakpoints
    (models.shape_taylor.ThroughForms), DOP853 restarting at each crossing, the exact motion.
    heyoka.py is not run: its k is one Chebyshev fit over the run's u range, which cannot hold
    the table's (u - a)^(3/2) term at the crossing."""
    L = ["### Shadowed shape across a singular point of its table (fixed Sun, the spinner "
         "preset nutating across u = -5/13, 10 d)", ""]
    if quick:
        L += ["--quick: not run (scripts/bench.py --shadowed runs it).", ""]
        return L
    sc = spacecraft()
    y0 = np.array([0.0, math.acos(5.0 / 13.0) + 5e-4, 0.0, 0.0, 0.0, W])
    T = 10 * DAY
    te = np.linspace(0.0, T, 10001)
    ref = st.exact_motion(sc, y0, P_HAT, P).state(te)
    runs = [("st.Exact()", st.Exact()), ("st.Taylor()", st.Taylor()),
            ("st.Taylor(tol=1e-12)", st.Taylor(tol=1e-12)),
            ("st.DOP853(rtol=1e-13, atol=1e-15)", st.DOP853(rtol=1e-13, atol=1e-15))]
    L += ["| run | runs | median wall (s) | steps | crossings | err phi | err theta | err psi |",
          "|---|---:|---:|---:|---:|---:|---:|---:|"]
    for name, prop in runs:
        def run(prop=prop):
            return st.simulate(sc, y0, T, P_HAT, P, t_eval=te, propagator=prop)
        run()                                      # compile / cache
        tm, r = timed(run, 5)
        e = np.max(np.abs(r.y[:3] - ref[:3]), axis=1)
        steps = "-" if name.startswith("st.Exact") else f"{r.n_steps}"
        L.append(f"| {name} | 5 | {tm:.4g} | {steps} | {len(r.crossings)} | {e[0]:.1e} | "
                 f"{e[1]:.1e} | {e[2]:.1e} |")
        log("crossing", name, tm, steps, len(r.crossings), e)
    L += ["", "Errors: largest over 10 001 output times against the exact motion; the exact "
          "solution's own row is 0 by definition (it is the reference).", ""]
    return L


if __name__ == "__main__":
    import heyoka
    print("\n".join(section(heyoka, "--quick" in sys.argv)
                    + sunline_section(heyoka, "--quick" in sys.argv)))
