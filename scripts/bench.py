#!/usr/bin/env python
"""`make bench`: speed and accuracy of the simulation paths, measured in one run.

FAME-like spacecraft (st.FAME, 20-min spin, 35 deg Sun angle, 1 AU radiation pressure), rtol 1e-10,
atol 1e-12, spans of 1, 30 and 365 days.  For each span and method: wall time (median of the
runs shown), accepted steps, RHS calls, and the final-state error in phi, theta, psi against a
high-accuracy reference.  Methods:

 (1) scipy.integrate.solve_ivp(DOP853) + sympy.lambdify of the derivation itself
     (derive.rigid_body.symmetric_top_accelerations with the torque
     derive.cone_torque.cone_torque_full + derive.flattop_torque.top_torque, the FAME numbers
     substituted; lambdify(modules="math", cse=True), the fastest plain lambdify) -- what a
     user would write;
 (2) solve_ivp(DOP853) + the generated numba RHS (generated/symtop_rhs.py);
 (3) the compiled DOP853 (st.simulate, default method; its three validity events included);
 (4) the compiled DOP853 on the better-scaled state (st.simulate_scaled, generated/scaled_state.py)
     at rtol 1e-12, atol 1e-14;
 heyoka.py (Taylor, tol = machine eps) when importable, its JIT (construction) time separate,
     on the plain state and on the state with the mean rates of phi and psi taken out.

Accuracy: every error is measured against the exact solution of the model (st.exact_motion,
elliptic functions, no error growth).  The former integrator reference -- the compiled DOP853 at
rtol 1e-13, atol 1e-15 on the better-scaled state (phi and psi with their mean rates taken out,
st.simulate_scaled) -- appears as a row with its own error against it.

Astrometry comparison (after 365 days <= 1e-9 rad in phi and theta, <= 1e-8 rad
in psi, in less wall time than heyoka.py needs for the same accuracy): st.simulate_taylor (the
Taylor integrator whose recurrences are generated from the derivation, generated/taylor_scaled.py)
and heyoka.py on exactly the equations our generated code integrates (generated rhs_scaled's
SymPy expressions, derive.emit_scaled_state.scaled_rhs_outputs, with the FAME numbers
substituted), each swept over tolerances; the fastest run of each that meets the target and
their ratio.  Reference: st.simulate_taylor at tol 1e-19 (order 23); its uncertainty is its
difference from the independent compiled DOP853 at rtol 1e-14 on the scaled state (printed; it
must be <= 1/5 of the target to certify it).

Also: the cost of one generated RHS call inside a compiled loop (ns) and from Python (us), and a
1000-member 30-day ensemble (st.simulate_many) on all cores.

Exact solution (st.exact_motion, symtop_gen/models/exact.py): every propagator's error over a
year against it (st.simulate DOP853, st.simulate_scaled, st.simulate_taylor, heyoka.py if
installed), and its own cost -- set-up, per sample, 1e5 samples over a year -- next to heyoka.py's
fastest astrometry-grade run on the same 1e5 samples (propagate_grid).

Sun-line model (scripts/bench_sunline.py; alone: --sunline): st.Taylor on the symmetric top in
the Sun-line frame, circular and Kepler orbits, against heyoka.py on its own model of the same
physics (written there, not from derive/), each side's fastest setting meeting the astrometry
grade (365 d, axis <= 1e-9 rad, phase <= 1e-8 rad) and the engineering grade (30 d, 1e-10),
against heyoka in long double; heyoka's JIT in its own column.  Skipped without heyoka.

Partly lit shield (scripts/bench_partly_lit.py; alone: --partly-lit): DOP853 on the fixed-Sun
top with the shield partly lit all along (FAME with alpha = 30 deg at the 35 deg Sun angle)
against heyoka.py on its own model (the surface integral over the lit arc, written there), the
same two grades against heyoka in long double.  Skipped without heyoka.

Pressure fields (scripts/bench_fields.py; alone: --fields): st.Taylor and DOP853 on the symmetric
top under sunlight and the solar wind at once (two tabulated fields on a 600 s grid) against
heyoka.py on its own model (the cells' Catmull-Rom polynomials as parameters, cell by cell),
the same two grades against heyoka in long double.  Skipped without heyoka.

Shadowed shape (scripts/bench_shadowed.py; alone: --shadowed): the exact solution and DOP853
on the fixed-Sun spinner preset at a 60 deg Sun angle, where it shades itself (k(u) from the
shadow table), against heyoka.py on its own model (k a Chebyshev fit to the direct integral over
the nutation's range, written there), the same two grades against heyoka in long double.
Skipped without heyoka.

Cold start: what a new process costs before its first result, each in fresh subprocesses
(median of 5 wall times, the specialised cores already in the disk cache, plus one run with an
empty SYMTOP_GEN_CACHE_DIR and NUMBA_CACHE_DIR): `import symtop_gen` + a first 30-day
st.simulate, the same with st.simulate_taylor, and `symtop simulate --config run.toml --days 30
--out x.npz`.

Usage: scripts/bench.py [--quick] [--out build/bench.md] [--no-heyoka] [--ensemble N] [--astrometry]
                        [--exact] [--cold-start] [--sunline] [--partly-lit] [--fields]
                        [--partly-lit-taylor] [--shadowed]
--quick: tiny spans, one run each, a small ensemble, no heyoka (a smoke run).
--astrometry: only the astrometry comparison (and its reference), about a minute.
--exact: only the exact-solution section, about a minute.
--cold-start: only the cold-start section, about a minute (more with a cold cache).
--partly-lit-taylor: only a fixed-Sun run through the lit / partly-lit boundary, st.Taylor vs
DOP853 against the exact solution, about a minute.
"""
import argparse
import math
import os
import platform
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import numba  # noqa: E402
import numpy as np  # noqa: E402
import sympy as sp  # noqa: E402

import symtop_gen as st  # noqa: E402
from symtop_gen.generated import scaled_state as GX  # noqa: E402
from symtop_gen.generated import symtop_rhs as GR  # noqa: E402
from symtop_gen.generated.constants import RADIATION_PRESSURE_1AU  # noqa: E402
from symtop_gen.models.shield import params_vector  # noqa: E402
sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_timing import timed  # noqa: E402

DAY = 86400.0
RTOL, ATOL = 1e-10, 1e-12
REF_RTOL, REF_ATOL = 1e-13, 1e-15
SCALED_RTOL = 1e-12


def log(*a):
    print(*a, file=sys.stderr, flush=True)


def machine():
    cpu = "unknown"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return (f"{os.cpu_count()} cores (nproc), {cpu}; Python {platform.python_version()}, "
            f"numba {numba.__version__}, numpy {np.__version__}, sympy {sp.__version__}, "
            f"numba threads {numba.get_num_threads()}; load average at this point "
            f"{os.getloadavg()[0]:.2f} (other processes share the cores)")



# ----------------------------------------------------------------------------------------------
# the problem and the derivation's expressions
# ----------------------------------------------------------------------------------------------
SC = st.FAME
W = 2 * math.pi / st.FAME_SPIN_PERIOD
Y0 = np.array([0.0, st.FAME_SUN_ANGLE, 0.0, 0.0, 0.0, W])
P_HAT = np.array([0.0, 0.0, -1.0])
P = RADIATION_PRESSURE_1AU
PARAMS = params_vector(SC, P_HAT, P)
# mean rates: memo eq. (57) and the axial integral (eq. 20), as st.simulate_scaled's default
from symtop_gen.models.scaled import default_mean_rates  # noqa: E402
from types import SimpleNamespace  # noqa: E402

#: the exact solution of the benchmark's model: every accuracy figure is measured against it
EXACT = st.exact_motion(SC, Y0, P_HAT, P)


def exact_at(T):
    """The exact state at time T (s)."""
    return EXACT.state(np.array([float(T)]))[:, 0]


W_PHI, W_PSI = default_mean_rates(SC, Y0, P_HAT, P)


def derivation():
    """The derivation's accelerations with the full shield torque, the FAME numbers substituted
    (for lambdify and heyoka)."""
    from symtop_gen.derive import codegen as CG
    from symtop_gen.derive import symbols as S
    from symtop_gen.derive.cone_torque import cone_torque_full, to_ref
    from symtop_gen.derive.flattop_torque import top_torque
    from symtop_gen.derive.rigid_body import symmetric_top_accelerations
    acc = symmetric_top_accelerations()
    Ks = (S.K_x, S.K_y, S.K_z)
    Kfull = to_ref(cone_torque_full(S.A_C, S.D_C) + top_torque(S.A_T, S.D_T))
    nums = {S.a: SC.a, S.b: SC.b, S.h: SC.h, S.alpha: SC.alpha, S.A_C: SC.albedo_cone,
            S.A_T: SC.albedo_top, S.D_C: SC.diffuse_cone, S.D_T: SC.diffuse_top,
            S.I_xy: SC.I_xy, S.I_z: SC.I_z, S.beta: SC.beta, S.P: P,
            S.p_X: P_HAT[0], S.p_Y: P_HAT[1], S.p_Z: P_HAT[2]}
    Kn = Kfull.xreplace(nums)
    full = [e.xreplace(dict(zip(Ks, Kn))).xreplace(nums) for e in acc]
    return S, CG, full


def scaled_system(S, full):
    """heyoka's scaled system: derive.scaled_state's substitution on the lambdified expressions,
    the mean rates as numbers."""
    from symtop_gen.derive.scaled_state import MEAN_RATES, SCALED_STATE, scaled_rhs
    num = dict(zip(MEAN_RATES, (sp.Float(W_PHI, 17), sp.Float(W_PSI, 17))))
    return SCALED_STATE, [e.xreplace(num) for e in scaled_rhs(list(S.RATES) + full)]


def to_plain(ys, t):
    out = np.empty(6)
    GX.to_plain(float(t), np.asarray(ys, dtype=np.float64), np.array([W_PHI, W_PSI]), out)
    return out


def from_plain(y):
    out = np.empty(6)
    GX.from_plain(0.0, np.asarray(y, dtype=np.float64), np.array([W_PHI, W_PSI]), out)
    return out


# ----------------------------------------------------------------------------------------------
# astrometry-grade accuracy: simulate_taylor vs heyoka.py on the same equations
# ----------------------------------------------------------------------------------------------
TARGET = (1e-9, 1e-9, 1e-8)                       # rad: phi, theta, psi after 365 days
TAYLOR_REF_TOL = 1e-19
EPS = float(np.finfo(float).eps)
SWEEP = (1e-12, 1e-13, 1e-14, 1e-15, EPS)


def fused_scaled_system_for_heyoka(hy):
    """heyoka's system: generated rhs_scaled's own SymPy expressions (the fused, psi-free scaled
    RHS) with the FAME numbers (SCALED_PARAMS at P_HAT, P and the mean rates) substituted."""
    from symtop_gen.derive import symbols as S
    from symtop_gen.derive.emit_scaled_state import SCALED_PARAMS, scaled_rhs_outputs
    from symtop_gen.derive.scaled_state import SCALED_STATE
    pv = params_vector(SC, P_HAT, P)
    nums = np.concatenate([pv[:len(SCALED_PARAMS) - 2], [W_PHI, W_PSI]])
    sub = {s: sp.Float(float(v), 17) for s, v in zip(SCALED_PARAMS, nums)}
    exprs = [sp.sympify(e).xreplace(sub) for e in scaled_rhs_outputs()]
    hs = hy.make_vars("v", "theta", "u", "dv", "dtheta", "du")
    sd = dict(zip(SCALED_STATE, hs))
    sd[S.t] = hy.time
    return list(zip(hs, [hy.from_sympy(e, sd) for e in exprs]))


def astrometry(spans, ref2_by_span, quick, hy):
    """Rows and verdict of the astrometry comparison (report lines)."""
    L = []
    reps = {1.0: 5, 30.0: 5, 365.0: 3}
    ys0 = from_plain(Y0)
    sweep = (1e-13, EPS) if quick else SWEEP     # --quick: two orders (a smoke run)
    taylor_jit = {}
    for tol in sweep + (TAYLOR_REF_TOL,):   # JIT of the Taylor core and kernel of each order
        t0 = time.perf_counter()
        st.simulate_taylor(SC, Y0, 10.0, P_HAT, P, tol=tol)
        taylor_jit[tol] = time.perf_counter() - t0
    sys_h = None
    hy_jit = {}
    if hy is not None:
        t0 = time.perf_counter()
        sys_h = fused_scaled_system_for_heyoka(hy)
        t_expr = time.perf_counter() - t0
        tas = {}
        for tol in sweep:
            t0 = time.perf_counter()
            tas[tol] = hy.taylor_adaptive(sys_h, list(ys0), tol=tol)
            hy_jit[tol] = time.perf_counter() - t0
    rows, refs = [], []
    for days in spans:
        T = days * DAY
        t0 = time.perf_counter()
        tay = st.simulate_taylor(SC, Y0, T, P_HAT, P, tol=TAYLOR_REF_TOL)
        t_ref = time.perf_counter() - t0
        assert tay.status == 0, tay.message
        # every accuracy figure is the error against the exact solution (st.exact_motion)
        ref = SimpleNamespace(y_final=exact_at(T))
        unc = [abs(float(tay.y_final[i] - ref.y_final[i])) for i in range(3)]
        refs.append((days, t_ref, tay.n_steps, tay.order, unc))
        log(f"astrometry {days} d: Taylor tol {TAYLOR_REF_TOL:g} {t_ref:.2f} s, error vs exact {unc}")
        n = 1 if quick else reps.get(days, 3)
        for tol in sweep:
            tm, r = timed(lambda: st.simulate_taylor(SC, Y0, T, P_HAT, P, tol=tol), n)
            assert r.status == 0, r.message
            e = [abs(float(r.y_final[i] - ref.y_final[i])) for i in range(3)]
            rows.append((days, "st.simulate_taylor", tol, r.order, n, tm, r.n_steps, e))
            log(rows[-1])
            if sys_h is not None:
                ta = tas[tol]

                def run():
                    ta.time = 0.0
                    ta.state[:] = ys0
                    return ta.propagate_until(T)

                tm, res = timed(run, n)
                e = [abs(float(v)) for v in (to_plain(ta.state, T) - ref.y_final)[:3]]
                rows.append((days, "heyoka.py (same equations)", tol, ta.order, n, tm,
                             int(res[3]), e))
                log(rows[-1])
    L.append("### Astrometry-grade accuracy: st.simulate_taylor vs heyoka.py on the same "
             "equations")
    L.append("")
    L.append("Both integrate generated rhs_scaled's expressions (the fused, psi-free RHS in the "
             "scaled state; heyoka with the FAME numbers substituted, st.simulate_taylor with "
             "the recurrences of generated/taylor_scaled.py and its three validity events); "
             "both use Jorba & Zou's order and step size, so their step counts nearly agree "
             f"and the wall time per step decides.  Errors: against the exact solution "
             f"(st.exact_motion); the first table is st.simulate_taylor at tol "
             f"{TAYLOR_REF_TOL:g} against it.")
    L.append("")
    L.append("| span | run | wall (s) | steps | order | err phi | err theta | err psi | "
             "<= target/5 |")
    L.append("|---:|---|---:|---:|---:|---:|---:|---:|---|")
    for days, t_ref, steps, order, unc in refs:
        ok = all(u <= tg / 5 for u, tg in zip(unc, TARGET))
        L.append(f"| {days:g} d | st.simulate_taylor tol {TAYLOR_REF_TOL:g} | {t_ref:.3g} | "
                 f"{steps} | {order} | {unc[0]:.1e} | {unc[1]:.1e} | {unc[2]:.1e} | "
                 f"{'yes' if ok else 'no'} |")
    L.append("")
    L.append("| span | method | tol | order | runs | wall (s) | steps | us/step | err phi | "
             "err theta | err psi | meets target |")
    L.append("|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|")
    for days, name, tol, order, n, tm, steps, e in rows:
        ok = all(x <= tg for x, tg in zip(e, TARGET))
        L.append(f"| {days:g} d | {name} | {tol:.1e} | {order} | {n} | {tm:.4g} | {steps} | "
                 f"{tm / max(steps, 1) * 1e6:.2f} | {e[0]:.1e} | {e[1]:.1e} | {e[2]:.1e} | "
                 f"{'yes' if ok else 'no'} |")
    L.append("")
    last = spans[-1]
    best = {}
    for days, name, tol, order, n, tm, steps, e in rows:
        if days == last and all(x <= tg for x, tg in zip(e, TARGET)):
            if name not in best or tm < best[name][0]:
                best[name] = (tm, tol, steps)
    verdict = [f"Fastest run meeting the target (err phi, theta <= {TARGET[0]:g} rad, psi <= "
               f"{TARGET[2]:g} rad) at {last:g} d:"]
    for name in ("st.simulate_taylor", "heyoka.py (same equations)"):
        if name in best:
            tm, tol, steps = best[name]
            verdict.append(f"{name} {tm:.3g} s (tol {tol:.1e}, {steps} steps, "
                           f"{tm / steps * 1e6:.2f} us/step)")
        elif name.startswith("st.") or sys_h is not None:
            verdict.append(f"{name}: no tolerance of the sweep meets it")
    if len(best) == 2:
        a, b = best["st.simulate_taylor"][0], best["heyoka.py (same equations)"][0]
        verdict.append(f"ratio heyoka / simulate_taylor = {b / a:.2f}x "
                       + ("(target met: simulate_taylor faster)" if a < b else
                          "(target not met: heyoka faster)"))
    L.append("**" + verdict[0] + " " + "; ".join(verdict[1:]) + ".**")
    L.append("")
    L.append("One-off costs here: numba JIT of st.simulate_taylor's core and kernel per "
             "tolerance (first call; the kernels are cached on disk, the core per process) "
             + ", ".join(f"{tol:.0e}: {v:.2f} s" for tol, v in taylor_jit.items())
             + (f"; heyoka: the SymPy expressions {t_expr:.1f} s, JIT (taylor_adaptive "
                "construction) per tolerance " + ", ".join(f"{tol:.0e}: {v:.2f} s" for tol, v in
                                                         hy_jit.items())
                if hy_jit else "; heyoka.py not run") + ".")
    L.append("")
    return L


# ----------------------------------------------------------------------------------------------
# the exact solution as the reference, and its own speed
# ----------------------------------------------------------------------------------------------
N_SAMPLES = 100000


EXACT_SETUP_BUDGET = 10e-3      # s per st.exact_motion set-up
EXACT_SAMPLE_BUDGET = 2e-6      # s per evaluated sample (ExactMotion.state on 1e5 times)


def exact_section(hy, quick=False):
    """Report lines: each propagator's error against st.exact_motion over a year (final state
    and the max over 1e5 samples where the propagator gives dense output), and the exact
    propagator's cost next to heyoka.py's fastest astrometry-grade run on the same samples."""
    L = []
    days = 30.0 if quick else 365.0
    T = days * DAY
    ex = st.exact_motion(SC, Y0, P_HAT, P)                   # JIT
    t_setup, ex = timed(lambda: st.exact_motion(SC, Y0, P_HAT, P), 50)
    grid = np.linspace(0.0, T, N_SAMPLES)
    ex.state(grid)
    t_eval_all, Ye = timed(lambda: ex.state(grid), 7)
    t_one, _ = timed(lambda: ex.state(T), 200)
    ye = Ye[:, -1]
    log(f"exact: setup {t_setup * 1e3:.3f} ms, {N_SAMPLES} samples {t_eval_all * 1e3:.2f} ms")

    def err(y):
        return [abs(float(y[i] - ye[i])) for i in range(3)]

    def grid_err(Y):
        return [float(np.max(np.abs(Y[i] - Ye[i]))) for i in range(3)]

    rows = []        # (name, wall s, final errors, grid errors or None)
    for rtol, atol in ((1e-10, 1e-12), (1e-13, 1e-15)):
        st.simulate(SC, Y0, 10.0, P_HAT, P, rtol=rtol, atol=atol)
        tm, r = timed(lambda: st.simulate(SC, Y0, T, P_HAT, P, rtol=rtol, atol=atol), 1 if quick else 3)
        rows.append((f"st.simulate (compiled DOP853), rtol {rtol:.0e}", tm, err(r.y_final), None))
        log(rows[-1])
    for rtol, atol in ((1e-12, 1e-14), (1e-13, 1e-15)):
        st.simulate_scaled(SC, Y0, 10.0, P_HAT, P, rtol=rtol, atol=atol)
        tm, r = timed(lambda: st.simulate_scaled(SC, Y0, T, P_HAT, P, rtol=rtol, atol=atol), 1)
        rows.append((f"st.simulate_scaled (DOP853, scaled state), rtol {rtol:.0e}", tm,
                     err(r.y_final), None))
        log(rows[-1])
    for tol in (1e-13, 1e-15, 1e-19):
        st.simulate_taylor(SC, Y0, 10.0, P_HAT, P, tol=tol)
        tm, r = timed(lambda: st.simulate_taylor(SC, Y0, T, P_HAT, P, tol=tol), 1 if quick else 3)
        rows.append((f"st.simulate_taylor, tol {tol:.0e}", tm, err(r.y_final), None))
        log(rows[-1])
    hy_rows = []
    if hy is not None:
        sys_h = fused_scaled_system_for_heyoka(hy)
        ys0 = from_plain(Y0)
        for tol in (1e-13, 1e-14, 1e-15, EPS):
            t0 = time.perf_counter()
            ta = hy.taylor_adaptive(sys_h, list(ys0), tol=tol)
            jit = time.perf_counter() - t0

            def run():
                ta.time = 0.0
                ta.state[:] = ys0
                return ta.propagate_grid(grid)

            tm, res = timed(run, 1 if quick else 3)
            Ys = np.asarray(res[-1])
            Yp = np.empty((6, N_SAMPLES))
            Yp[0] = Ys[:, 0] + W_PHI * grid
            Yp[1] = Ys[:, 1]
            Yp[2] = Ys[:, 2] + W_PSI * grid
            ge = grid_err(Yp)
            rows.append((f"heyoka.py (same equations, scaled state), tol {tol:.0e}, "
                         f"{N_SAMPLES} samples", tm, err(Yp[:, -1]), ge))
            hy_rows.append((tol, tm, ge, jit))
            log(rows[-1])
    L.append(f"### The exact solution as reference ({days:g} d)")
    L.append("")
    L.append(f"FAME, y0 = (0, 35 deg, 0, 0, 0, 2 pi/20 min), p_hat = -Z, 1 AU radiation pressure.  "
             f"Reference: st.exact_motion (nutation period {ex.nutation_period:.6f} s, mean "
             f"precession rate {ex.mean_precession_rate:.12e} rad/s = one turn in "
             f"{2 * math.pi / ex.mean_precession_rate / DAY:.6f} d, elliptic parameter "
             f"m = {ex.elliptic_parameter:.3e}, {ex._bphi.size} Fourier terms).  Errors "
             f"|angle - exact| in rad at {days:g} d (and the max over the {N_SAMPLES} samples for "
             "grid runs).")
    L.append("")
    L.append("| propagator | wall (s) | err phi | err theta | err psi | max over samples "
             "(phi / theta / psi) | astrometry grade |")
    L.append("|---|---:|---:|---:|---:|---:|:---:|")
    for name, tm, e, ge in rows:
        ok = e[0] <= TARGET[0] and e[1] <= TARGET[1] and e[2] <= TARGET[2]
        if ge is not None:
            ok = ok and ge[0] <= TARGET[0] and ge[1] <= TARGET[1] and ge[2] <= TARGET[2]
        gs = "-" if ge is None else f"{ge[0]:.1e} / {ge[1]:.1e} / {ge[2]:.1e}"
        L.append(f"| {name} | {tm:.4g} | {e[0]:.1e} | {e[1]:.1e} | {e[2]:.1e} | {gs} | "
                 f"{'yes' if ok else 'no'} |")
    L.append("")
    per = t_eval_all / N_SAMPLES
    L.append("| exact propagator (st.exact_motion) | cost |")
    L.append("|---|---:|")
    L.append(f"| set-up (roots, Jacobi form, Fourier series; median of 50) | "
             f"{t_setup * 1e3:.3f} ms |")
    L.append(f"| one state(t) call from Python (t = {days:g} d) | {t_one * 1e6:.2f} us |")
    L.append(f"| {N_SAMPLES} samples over {days:g} d (numba kernel) | {t_eval_all * 1e3:.2f} ms "
             f"= {per * 1e9:.0f} ns per sample |")
    L.append(f"| set-up + {N_SAMPLES} samples | {(t_setup + t_eval_all) * 1e3:.2f} ms |")
    L.append("")
    # the speed budgets that were once asserted in tests/test_exact.py (timing belongs here):
    # set-up < 10 ms, an evaluated sample < 2 us (~0.3 us measured on a quiet machine)
    for what, got, budget in (("set-up", t_setup, EXACT_SETUP_BUDGET),
                              ("per sample", per, EXACT_SAMPLE_BUDGET)):
        L.append(f"- exact {what}: {got * 1e6:.3g} us, budget {budget * 1e6:.3g} us: "
                 f"{got / budget:.2f} of it ({'within' if got <= budget else 'OVER'} budget)")
    L.append("")
    good = [(tm, tol) for tol, tm, ge, _ in hy_rows
            if ge[0] <= TARGET[0] and ge[1] <= TARGET[1] and ge[2] <= TARGET[2]]
    if good:
        tm, tol = min(good)
        ratio = tm / (t_setup + t_eval_all)
        L.append(f"**heyoka.py's fastest astrometry-grade run on the same {N_SAMPLES} samples: tol "
                 f"{tol:.0e}, {tm:.3f} s (JIT not counted); st.exact_motion set-up + samples "
                 f"{(t_setup + t_eval_all) * 1e3:.2f} ms: {ratio:.0f}x faster "
                 f"({'meets' if ratio >= 10 else 'misses'} the >= 10x target).**")
    elif hy is not None:
        L.append("heyoka.py reached astrometry grade on no tolerance of the sweep.")
    else:
        L.append("heyoka.py not importable (pip install -e \".[bench]\"): no comparison.")
    L.append("")
    return L
# cold start: fresh processes
# ----------------------------------------------------------------------------------------------
_FIRST_RUN = """\
import time
t0 = time.perf_counter()
import math
import symtop_gen as st
t1 = time.perf_counter()
fn = st.simulate_taylor if {taylor} else st.simulate
r = fn(st.FAME, [0, math.radians(35), 0, 0, 0, 2 * math.pi / 1200], 30 * 86400.0, [0, 0, -1.0],
       4.514e-6)
t2 = time.perf_counter()
assert r.status == 0, r.message
print(t1 - t0, t2 - t1)
"""
_RUN_TOML = """\
[spacecraft]
preset = "FAME"

[initial]
theta_deg = 35.0
spin_period = 1200.0

[pressure]
p_hat = [0.0, 0.0, -1.0]
P = 4.514e-6
"""


def _fresh_process(cmd, env):
    """(wall s, CPU s (user + sys), child's own figures) of one subprocess.  The CPU time is
    what the process itself costs, much less sensitive than the wall time to other processes
    on the same cores."""
    import resource
    import subprocess
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    out = subprocess.run(cmd, env=env, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    if out.returncode != 0:
        raise RuntimeError(f"{cmd[:3]} failed: {out.stderr[-2000:]}")
    cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
    return wall, cpu, out.stdout.split()


def cold_start(n=5):
    """Markdown lines: the three cold-start targets, warm disk cache (median of n fresh
    processes) and one run each with empty caches."""
    import tempfile
    cli = Path(sys.executable).parent / "symtop"
    tmp = Path(tempfile.mkdtemp(prefix="symtop-bench-"))
    (tmp / "run.toml").write_text(_RUN_TOML)
    # Python's defaults (bytecode cached in __pycache__), whatever this shell sets; the last row
    # repeats the first with PYTHONDONTWRITEBYTECODE=1 (every symtop_gen module compiled from
    # source at each import), as some environments set it
    base = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    simulate = [sys.executable, "-c", _FIRST_RUN.format(taylor=False)]
    targets = [
        ("`import symtop_gen` + first 30-day `st.simulate` (FAME)", "1.0", simulate, True, {}),
        ("`import symtop_gen` + first 30-day `st.simulate_taylor` (FAME)", "1.0",
         [sys.executable, "-c", _FIRST_RUN.format(taylor=True)], True, {}),
        ("`symtop simulate --config run.toml --days 30 --out x.npz`", "2.0",
         ([str(cli)] if cli.exists() else [sys.executable, "-m", "symtop_gen.cli"])
         + ["simulate", "--config", str(tmp / "run.toml"), "--days", "30",
            "--out", str(tmp / "x.npz")], False, {}),
        ("the first row with PYTHONDONTWRITEBYTECODE=1", "1.0", simulate, True,
         {"PYTHONDONTWRITEBYTECODE": "1"}),
    ]
    rows = []
    for name, target, cmd, split, extra in targets:
        env0 = dict(base, **extra)
        _fresh_process(cmd, env0)                       # fills the disk cache if it is empty
        walls, cpus, imports, firsts = [], [], [], []
        for _ in range(n):
            wall, cpu, out = _fresh_process(cmd, env0)
            walls.append(wall)
            cpus.append(cpu)
            if split:
                imports.append(float(out[0]))
                firsts.append(float(out[1]))
        cold_dir = Path(tempfile.mkdtemp(prefix="cold-", dir=tmp))
        env = dict(env0, SYMTOP_GEN_CACHE_DIR=str(cold_dir / "symtop_gen"),
                   NUMBA_CACHE_DIR=str(cold_dir / "numba"))
        cold, cold_cpu, _ = _fresh_process(cmd, env)
        med = statistics.median(walls)
        rows.append(f"| {name} | {med:.2f} s | {statistics.median(cpus):.2f} s | "
                    + (f"{statistics.median(imports):.2f} s + {statistics.median(firsts):.2f} s"
                       if split else "-")
                    + f" | {min(walls):.2f} - {max(walls):.2f} s | {cold:.1f} s "
                    f"({cold_cpu:.1f} s CPU) | <= {target} s |")
        log("cold start:", rows[-1])
    L = ["## Cold start (fresh processes)", "",
         f"`scripts/bench.py --cold-start`, {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}; "
         f"load average {os.getloadavg()[0]:.2f} at the end (2 cores shared with other work).  "
         f"Wall time of the whole subprocess (interpreter start included): median of {n} with "
         f"the specialised cores in the disk cache, then one run with an empty "
         f"SYMTOP_GEN_CACHE_DIR and NUMBA_CACHE_DIR (everything compiled, and written to the "
         f"cache).  Python's default bytecode caching unless the row says otherwise.",
         "", "| fresh process | warm cache: wall, median | CPU (user + sys), median | of which "
         "(wall, in the child): import + first run | wall range | cold cache: wall | target |",
         "|---|---:|---:|---:|---:|---:|---:|"]
    import shutil
    shutil.rmtree(tmp, ignore_errors=True)
    return L + rows + [""]


def linear_response_section(quick=False):
    """Markdown lines: the linear-response prediction of the section-6 figures (first and
    second order) against the Monte Carlo it replaces, same configuration, same process."""
    from symtop_gen.analysis import fluctuations as FL
    from symtop_gen.analysis import linear_response as LR
    rows = []
    n_mc = 2 if quick else 16
    for days in ((0.5,) if quick else (4.0, 20.0)):
        cfg = FL.FluctuationConfig(n_members=n_mc, days=days)
        LR.predict_for(SC, cfg, "simulated")                 # warm-up (compiled code, caches)
        for kind in ("simulated", "physical"):
            cpu, wall = [], []
            for _ in range(1 if quick else 5):
                c0, w0 = time.process_time(), time.perf_counter()
                LR.predict_for(SC, cfg, kind)
                cpu.append(time.process_time() - c0)
                wall.append(time.perf_counter() - w0)
            rows.append((days, kind, statistics.median(cpu), statistics.median(wall)))
            log("linear response:", rows[-1])
    cfg = FL.FluctuationConfig(n_members=n_mc, days=rows[0][0])
    FL.run_attitude(SC, FL.FluctuationConfig(n_members=1, days=0.1))          # warm-up
    w0 = time.perf_counter()
    FL.run_attitude(SC, cfg)
    t_mc = time.perf_counter() - w0
    L = ["## Linear response against the Monte Carlo", "",
         "`scripts/bench.py --linear-response`: `linear_response.predict_for` (first order plus "
         "the second-order along-scan term, every knot interval, three sources), median of "
         f"{1 if quick else 5}, against `fluctuations.run_attitude` ({n_mc} members x "
         f"{rows[0][0]:g} days x three sources, one run) in the same process.  Target: the "
         "prediction <= 1 s.", "",
         "| run length | spectra | prediction CPU | wall | Monte Carlo wall | MC / prediction |",
         "|---|---|---:|---:|---:|---:|"]
    for days, kind, c, w in rows:
        mc = f"{t_mc:.1f} s" if days == rows[0][0] else "-"
        ratio = f"{t_mc / w:.0f}x" if days == rows[0][0] else "-"
        L.append(f"| {days:g} d | {kind} | {c:.2f} s | {w:.2f} s | {mc} | {ratio} |")
    return L + [""]


def shapes_section(quick=False):
    """Markdown lines: the cost of an axisymmetric shape's torque kernel (k_of_u, the sum of its
    exposed faces' closed forms) inside a compiled loop, and FAME built from bands against the
    generated shield torque it reproduces, in the same process."""
    import numba

    from symtop_gen.generated import band_torque as GB
    from symtop_gen.generated import partly_lit as GPL
    from symtop_gen.generated import shield_torque as GS
    from symtop_gen.models import shape_presets as SP
    from symtop_gen.models.shape import from_spacecraft, k_of_u

    @numba.njit
    def loop_k(us, q):
        acc = 0.0
        for x in us:
            acc += k_of_u(x, q)
        return acc

    @numba.njit
    def loop_shield(pbs, geom, partly, out):
        acc = 0.0
        for i in range(pbs.shape[0]):
            if partly:
                GPL.torque_total_any(pbs[i], geom, 1.0, out)
            else:
                GS.torque_total(pbs[i], geom, 1.0, out)
            acc += out[1]
        return acc

    @numba.njit
    def loop_bands(pbs, q, out):
        acc = 0.0
        for i in range(pbs.shape[0]):
            GB.torque_from_k(pbs[i], k_of_u(pbs[i, 2], q), 1.0, out)
            acc += out[1]
        return acc

    n = 10 ** 4 if quick else 10 ** 6
    reps = 1 if quick else 7
    rng = np.random.default_rng(1)

    def best(fn, *args):
        fn(*[a[:10] if isinstance(a, np.ndarray) and a.ndim and a.shape[0] == n else a for a in args])
        ts = []
        for _ in range(reps):
            t0 = time.perf_counter()
            fn(*args)
            ts.append(time.perf_counter() - t0)
        return min(ts) / n * 1e9

    L = ["## Axisymmetric shapes: the torque kernel", "",
         f"`scripts/bench.py --shapes`: ns per call inside a compiled loop ({n} calls, best of "
         f"{reps}).  Target: FAME from bands within 1.5x of the generated shield torque.", "",
         "| shape | exposed faces | k_of_u (ns) |", "|---|---:|---:|"]
    for name, make in SP.PRESETS.items():
        sc = make()
        lo, hi = sc.closed_form_range         # the shadow table's cost: _shadowed_lines
        us = rng.uniform(lo, hi, n)
        L.append(f"| {name} | {int(sc.k_params()[0])} | {best(loop_k, us, sc.k_params()):.0f} |")
    fame = from_spacecraft(st.FAME)
    out = np.empty(3)
    L += ["", "| FAME, Sun angle | generated shield torque (ns) | from bands (ns) | ratio |",
          "|---|---:|---:|---:|"]
    for label, lo_deg, hi_deg, partly in (("10-79 deg (fully lit)", 10.0, 79.0, False),
                                           ("81-89 deg (partly lit)", 81.0, 89.0, True)):
        xi = np.radians(rng.uniform(lo_deg, hi_deg, n))
        ph = rng.uniform(0.0, 2 * np.pi, n)
        pbs = np.stack([np.sin(xi) * np.cos(ph), np.sin(xi) * np.sin(ph), -np.cos(xi)], axis=1)
        t_s = best(loop_shield, pbs, st.FAME.geom, partly, out)
        t_b = best(loop_bands, pbs, fame.k_params(), out)
        L.append(f"| {label} | {t_s:.0f} | {t_b:.0f} | {t_b / t_s:.2f} |")
    # the whole run: a 30-day st.simulate of FAME from bands against st.FAME's, interleaved
    days = 1.0 if quick else 30.0
    sim_reps = 3 if quick else 15
    y0 = [0.0, st.FAME_SUN_ANGLE, 0.0, 0.0, 0.0, W]
    rows = []
    for label, yy, pp in (("35 deg (fully lit)", y0, P),
                          ("79.99 deg, nutating through the 80 deg breakpoint",
                           [0.0, math.radians(79.99), 0.0, 0.0, 2e-6, W], 50 * P)):
        span = days * DAY if yy is y0 else 0.1 * DAY
        n_reps = sim_reps if yy is y0 else 2 * sim_reps          # a short run: more reps
        for sc in (st.FAME, fame):
            st.simulate(sc, yy, span / 30, P_HAT, pp)                # JIT
        ts = {0: [], 1: []}
        for _ in range(n_reps):
            for i, sc in enumerate((st.FAME, fame)):
                t0 = time.perf_counter()
                r = st.simulate(sc, yy, span, P_HAT, pp)
                ts[i].append(time.perf_counter() - t0)
                assert r.status == 0, r.message
        m0, m1 = float(np.median(ts[0])), float(np.median(ts[1]))
        rows.append(f"| {label}, {span / DAY:g} d | {m0 * 1e3:.1f} | {m1 * 1e3:.1f} | {m1 / m0:.2f} |")
    # st.exact_motion: the cost per sample of state(t), FAME from bands (the quadrature / chi
    # representation) against st.FAME's elliptic closed form, and the Gaia-like preset
    from symtop_gen import design
    gaia = SP.gaia_like_sunshield()
    wg = 2 * math.pi / SP.GAIA_SPIN_PERIOD
    wp = design.shape_precession_rate(gaia, SP.GAIA_SUN_ANGLE, wg, P_HAT, P)
    ex_rows = []
    n_t = 10 ** 4 if quick else 10 ** 5
    tt = np.linspace(0.0, 30 * DAY, n_t)
    for label, sc, yy in (("st.FAME (elliptic closed form)", st.FAME, y0),
                          ("FAME from bands (quadrature)", fame, y0),
                          ("gaia_like_sunshield, 45 deg, 6 h spin", gaia,
                           [0.0, SP.GAIA_SUN_ANGLE, 0.0, 1.05 * wp, 0.0, wg])):
        t0 = time.perf_counter()
        ex = st.exact_motion(sc, yy, P_HAT, P)
        t_build = time.perf_counter() - t0
        ex.state(tt[:10])
        ts = []
        for _ in range(reps):
            t0 = time.perf_counter()
            ex.state(tt)
            ts.append(time.perf_counter() - t0)
        ex_rows.append(f"| {label} | {t_build * 1e3:.1f} | {float(np.median(ts)) / n_t * 1e9:.0f} |")
    L += ["", f"`st.exact_motion`: construction (ms; the first shape's includes loading its "
          f"compiled code from the disk cache) and `state(t)` cost per sample (ns, median of {reps}, {n_t} samples over "
          "30 days).", "", "| motion | build (ms) | per sample (ns) |",
          "|---|---:|---:|", *ex_rows]
    L += ["", f"`st.simulate` (DOP853, Euler angles, rtol 1e-10), medians of {sim_reps} (the "
          "short breakpoint row: twice as many) interleaved runs.  Target: FAME from bands within 1.5x of st.FAME.", "",
          "| FAME, Sun angle, span | st.FAME (ms) | from bands (ms) | ratio |",
          "|---|---:|---:|---:|", *rows]
    return L + [""] + _shadowed_lines(quick, days, sim_reps, reps, y0)


def _shadowed_lines(quick, days, sim_reps, reps, y0_fame):
    """Markdown lines: the shadow table (models.shadow_table) of the spinner and Gaia-like
    presets -- its build (in a fresh cache directory, the compiled code already loaded), its
    k_of_u cost against the closed forms', a 30-day st.simulate at a shadowed Sun angle against
    st.FAME's at 35 deg (interleaved), and st.exact_motion's cost per sample there."""
    import os
    import tempfile

    import numba

    from symtop_gen.models import shape_presets as SP
    from symtop_gen.models.shape import AxisymmetricSpacecraft, k_of_u

    @numba.njit
    def loop_k(us, q):
        acc = 0.0
        for x in us:
            acc += k_of_u(x, q)
        return acc

    builds = []
    made = {}
    old = os.environ.get("SYMTOP_GEN_CACHE_DIR")
    for name in ("spinner_with_flared_shield", "gaia_like_sunshield"):
        base = SP.PRESETS[name]()
        base.shadow_table()                        # the table (from the cache, or built)
        # built twice, each in a fresh cache directory: the first build in the process also
        # loads (or compiles) the build's compiled code, the second is the build alone
        for attempt in range(2):
            with tempfile.TemporaryDirectory() as d:
                os.environ["SYMTOP_GEN_CACHE_DIR"] = d
                try:
                    t0 = time.perf_counter()
                    sc = AxisymmetricSpacecraft(base.shape, base.I_xy, base.I_z)
                    tab = sc.shadow_table()
                    t_build = time.perf_counter() - t0
                    t0 = time.perf_counter()
                    AxisymmetricSpacecraft(base.shape, base.I_xy, base.I_z).shadow_table()
                    t_load = time.perf_counter() - t0
                finally:
                    if old is None:
                        os.environ.pop("SYMTOP_GEN_CACHE_DIR", None)
                    else:
                        os.environ["SYMTOP_GEN_CACHE_DIR"] = old
            if attempt == 0:
                t_first = t_build
        made[name] = sc
        n = 10 ** 4 if quick else 10 ** 6
        rng = np.random.default_rng(3)
        lo, hi = sc.closed_form_range
        q = sc.k_params()
        loop_k(rng.uniform(-1.0, 1.0, 10), q)

        def per_call(us):
            ts = []
            for _ in range(reps):
                t0 = time.perf_counter()
                loop_k(us, q)
                ts.append(time.perf_counter() - t0)
            return min(ts) / us.shape[0] * 1e9
        k_closed = per_call(rng.uniform(lo, hi, n))
        k_table = per_call(rng.uniform(hi, 1.0, n))
        builds.append(f"| {name} | {len(tab['pieces'])} | {len(tab['points'])} | "
                      f"{t_first:.2f} | {t_build:.2f} | {t_load * 1e3:.1f} | {tab['accuracy']:.1e} | "
                      f"{k_closed:.0f} | {k_table:.0f} |")
    spinner = made["spinner_with_flared_shield"]
    y_sh = [0.0, math.radians(60.0), 0.0, 0.0, 2e-5, W]
    span = days * DAY
    # the spinner and the Gaia-like shield at 60 deg (both in their tables), with FAME's spin
    runs = ((st.FAME, y0_fame), (spinner, y_sh), (made["gaia_like_sunshield"], y_sh))
    for sc, yy in runs:
        st.simulate(sc, yy, span / 30, P_HAT, P)                      # JIT
    ts = {i: [] for i in range(len(runs))}
    steps = {}
    for _ in range(sim_reps):
        for i, (sc, yy) in enumerate(runs):
            t0 = time.perf_counter()
            r = st.simulate(sc, yy, span, P_HAT, P)
            ts[i].append(time.perf_counter() - t0)
            assert r.status == 0, r.message
            steps[i] = r.n_steps
    m0, m1, m2 = (float(np.median(ts[i])) for i in range(3))
    n_t = 10 ** 4 if quick else 10 ** 5
    tt = np.linspace(0.0, 30 * DAY, n_t)
    t0 = time.perf_counter()
    ex = st.exact_motion(spinner, y_sh, P_HAT, P)
    t_ex = time.perf_counter() - t0
    ex.state(tt[:10])
    es = []
    for _ in range(reps):
        t0 = time.perf_counter()
        ex.state(tt)
        es.append(time.perf_counter() - t0)
    return ["## Shadowed shapes: the shadow table", "",
            "`scripts/bench.py --shapes`.  Build: in a fresh cache directory (2 cores), the "
            "first in the process (its compiled code loaded from numba's cache as well) and a "
            "second one; load: the same table read back from disk (with its runtime form).  "
            "Accuracy: the largest miss of a piece at its check points against the direct "
            f"integral, of max|k|.  k_of_u: ns per call in a compiled loop (best of {reps}), "
            "random u in the closed-form range and in the table's.  Targets: build <= 5 s.", "",
            "| preset | pieces | singular points | first build (s) | build (s) | load (ms) | "
            "accuracy | k_of_u closed forms (ns) | k_of_u table (ns) |",
            "|---|---:|---:|---:|---:|---:|---:|---:|---:|",
            *builds, "",
            f"A {days:g}-day `st.simulate` (DOP853, rtol 1e-10) of the spinner and the Gaia-like "
            f"shield at a 60 deg Sun angle (shadowed: k from the table; st.FAME's 20-min spin) "
            f"against st.FAME at 35 deg, medians of {sim_reps} interleaved runs (steps in "
            f"brackets); `st.exact_motion` of the same spinner motion: construction and cost "
            f"per sample ({n_t} samples over 30 days, median of {reps}).  Targets: simulate "
            "within 2x of st.FAME; <= 2 us per sample.", "",
            "| st.FAME 35 deg (ms) | spinner 60 deg (ms) | ratio | Gaia-like 60 deg (ms) | "
            "ratio | exact: build (ms) | exact: per sample (ns) |",
            "|---:|---:|---:|---:|---:|---:|---:|",
            f"| {m0 * 1e3:.1f} [{steps[0]}] | {m1 * 1e3:.1f} [{steps[1]}] | {m1 / m0:.2f} | "
            f"{m2 * 1e3:.1f} [{steps[2]}] | {m2 / m0:.2f} | {t_ex * 1e3:.1f} | "
            f"{float(np.median(es)) / n_t * 1e9:.0f} |", ""]


def partly_lit_taylor_section(quick=False):
    """Markdown lines: a fixed-Sun FAME run through the lit / partly-lit boundary, st.Taylor
    (tol = machine eps) against the compiled DOP853 on the scaled state (rtol 1e-13 and 1e-15),
    errors against the exact solution (st.exact_motion, regime "crossing"), medians of the wall
    times and their ratios.  heyoka.py is not run: it would need the partly lit torque and the
    restarts written for it."""
    from scipy.optimize import brentq
    w = 2 * math.pi / st.FAME_SPIN_PERIOD
    y0 = np.array([0.0, st.FAME_SUN_ANGLE, 0.0, 0.0, 3e-5, w])
    sc = st.FAME.replace(alpha=st.FAME_SUN_ANGLE + 2e-3, h=3.0)
    days = 0.02 if quick else 1.0
    T = days * DAY
    reps = 1 if quick else 7
    te = np.linspace(0.0, T, 25)
    m = st.exact_motion(sc, y0, P_HAT, RADIATION_PRESSURE_1AU)
    ye = m.state(te)
    props = [("st.Taylor() (tol 2^-52)", st.Taylor()),
             ("st.DOP853(rtol=1e-13, atol=1e-15, state=\"scaled\")",
              st.DOP853(rtol=1e-13, atol=1e-15, state="scaled")),
             ("st.DOP853(rtol=1e-15, atol=1e-17, state=\"scaled\")",
              st.DOP853(rtol=1e-15, atol=1e-17, state="scaled"))]
    rows = []
    for name, prop in props:
        run = lambda: st.simulate(sc, y0, T, P_HAT, RADIATION_PRESSURE_1AU, t_eval=te,
                                   propagator=prop)  # noqa: E731
        r = run()
        assert r.status == 0, r.message
        times = []
        for _ in range(reps):
            t1 = time.perf_counter()
            run()
            times.append(time.perf_counter() - t1)
        err = np.abs(r.y - ye).max(axis=1)
        dc = max(abs(brentq(lambda t: m.state(t)[1, 0] - sc.alpha, tc - 1e-3, tc + 1e-3,
                            xtol=1e-13, rtol=1e-15) - tc) for tc, _ in r.crossings)
        rows.append((name, float(np.median(times)), r.n_steps, len(r.crossings), err, dc))
    t_tay = rows[0][1]
    L = [f"### Through the partly lit range: st.Taylor vs DOP853 ({days:g} d)", "",
         f"FAME with alpha = Sun angle + 2e-3 rad (35.1146 deg), h = 3.0 m, theta' = 3e-5 rad/s at "
         f"t = 0, p_hat = -Z: the Sun angle swings across alpha every nutation; {reps} runs each, "
         f"median wall time; errors at {te.size} t_eval points against st.exact_motion (regime "
         f"{m.regime!r}); crossing times against the exact ones (Sun angle = alpha, brentq).", "",
         "| propagator | wall time (median) | / Taylor | steps | crossings | max error angles (rad) "
         "| max error rates (rad/s) | max crossing-time error (s) |", "|---|---:|---:|---:|---:|---|---|---|"]
    for name, tm, n, nc, err, dc in rows:
        L.append(f"| {name} | {tm * 1e3:.2f} ms | {tm / t_tay:.2f}x | {n} | {nc} | "
                 f"{err[:3].max():.1e} | {err[3:].max():.1e} | {dc:.1e} |")
    L.append("")
    return L + _through_cost_lines(quick, sc, y0, te, T, reps)


def _through_cost_lines(quick, sc_cross, y0_cross, te_cross, T_cross, reps):
    """Markdown lines: what running through the partly lit range costs st.Taylor.  Away from
    the boundary (the memo's FAME case, 30 d): partly_lit "continue" (three forms, each step
    certified against the events) against "stop" (one form, its end checked), in turns in one
    process.  p_hat off Z (the forms in p_hat's pole frame): the crossing case above turned by
    0.7 rad about X, against the same run along -Z."""
    from symtop_gen.models.pole_frame import state_to_pole
    sys.path.insert(0, str(ROOT / "scripts"))
    from bench_timing import alternate
    w = 2 * math.pi / st.FAME_SPIN_PERIOD
    y0 = np.array([0.0, st.FAME_SUN_ANGLE, 0.0, 0.0, 0.0, w])
    T = (0.5 if quick else 30.0) * DAY
    te = np.linspace(0.0, T, 1001)
    P = RADIATION_PRESSURE_1AU
    c, s = math.cos(0.7), math.sin(0.7)
    Q = np.array([[1.0, 0.0, 0.0], [0.0, c, s], [0.0, -s, c]])
    y0q = state_to_pole(y0_cross, Q)
    runs = {
        "memo FAME, partly_lit=\"stop\"": lambda: st.simulate(
            st.FAME, y0, T, P_HAT, P, t_eval=te, propagator=st.Taylor(partly_lit="stop")),
        "memo FAME, partly_lit=\"continue\"": lambda: st.simulate(
            st.FAME, y0, T, P_HAT, P, t_eval=te, propagator=st.Taylor()),
        "crossing case, p_hat = -Z": lambda: st.simulate(
            sc_cross, y0_cross, T_cross, P_HAT, P, t_eval=te_cross, propagator=st.Taylor()),
        "crossing case, p_hat turned 0.7 rad (pole frame)": lambda: st.simulate(
            sc_cross, y0q, T_cross, Q @ P_HAT, P, t_eval=te_cross, propagator=st.Taylor()),
    }
    res = {k: f() for k, f in runs.items()}
    for k, r in res.items():
        assert r.status == 0, (k, r.message)
    n = 1 if quick else reps
    names = list(runs)
    med = {}
    for pair in (names[:2], names[2:]):          # in turns: the pair sees the same load
        med.update(zip(pair, alternate([runs[k] for k in pair], n)))
    L = ["### What running through costs st.Taylor", "",
         f"Medians of {n} runs, each pair in turns.  The memo's FAME case (Sun angle 35 deg, "
         f"theta' = 0, {T / DAY:g} d, 1001 samples) never comes near alpha: \"continue\" runs "
         "three forms whose steps are certified against the events, \"stop\" one form checked "
         "at each step's end.  The crossing case above with p_hat off Z runs in p_hat's pole frame.",
         "", "| run | wall time (median) | steps | crossings | / first of its pair |",
         "|---|---:|---:|---:|---:|"]
    for i, k in enumerate(names):
        base = med[names[0]] if i < 2 else med[names[2]]
        L.append(f"| {k} | {med[k] * 1e3:.2f} ms | {res[k].n_steps} | {len(res[k].crossings)} | "
                 f"{med[k] / base:.2f} |")
    L.append("")
    return L


def sunline_section(hy, quick=False):
    """Report lines of scripts/bench_sunline.py (st.Taylor vs heyoka.py on the Sun-line model)."""
    sys.path.insert(0, str(ROOT / "scripts"))
    import bench_sunline
    return bench_sunline.section(hy, quick)


def partly_lit_section(hy, quick=False):
    """Report lines of scripts/bench_partly_lit.py (DOP853 vs heyoka.py, partly lit shield)."""
    sys.path.insert(0, str(ROOT / "scripts"))
    import bench_partly_lit
    return bench_partly_lit.section(hy, quick)


def shadowed_section(hy, quick=False):
    """Report lines of scripts/bench_shadowed.py (the exact solution and DOP853 vs heyoka.py on
    a shape that shades itself)."""
    sys.path.insert(0, str(ROOT / "scripts"))
    import bench_shadowed
    return (bench_shadowed.section(hy, quick) + bench_shadowed.crossing_section(quick)
            + bench_shadowed.sunline_section(hy, quick))


def fields_section(hy, quick=False):
    """Report lines of scripts/bench_fields.py (st.Taylor vs heyoka.py under pressure fields)."""
    sys.path.insert(0, str(ROOT / "scripts"))
    import bench_fields
    return bench_fields.section(hy, quick)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="tiny spans, one run each (smoke run)")
    ap.add_argument("--out", default=str(ROOT / "build" / "bench.md"))
    ap.add_argument("--no-heyoka", action="store_true")
    ap.add_argument("--ensemble", type=int, default=None, help="ensemble members (default 1000)")
    ap.add_argument("--astrometry", action="store_true",
                    help="only the astrometry comparison (simulate_taylor vs heyoka), ~1 min")
    ap.add_argument("--exact", action="store_true",
                    help="only the exact-solution section (propagators vs st.exact_motion), ~1 min")
    ap.add_argument("--cold-start", action="store_true",
                    help="only the cold-start section (fresh processes), ~1 min")
    ap.add_argument("--linear-response", action="store_true",
                    help="only the linear-response prediction against its Monte Carlo, ~1 min")
    ap.add_argument("--shapes", action="store_true",
                    help="only the axisymmetric shapes: the torque kernel against the shield torque and FAME from bands against st.FAME in st.simulate, ~1 min")
    ap.add_argument("--partly-lit-taylor", action="store_true",
                    help="only the run through the partly lit range: st.Taylor vs DOP853 against "
                    "the exact solution, ~1 min")
    ap.add_argument("--sunline", action="store_true",
                    help="only the Sun-line comparison (st.Taylor vs heyoka.py, circular and "
                    "Kepler orbits, two grades), ~10 min")
    ap.add_argument("--partly-lit", action="store_true",
                    help="only the partly-lit comparison (DOP853 vs heyoka.py, fixed Sun, "
                    "the shield partly lit, two grades), ~10 min")
    ap.add_argument("--fields", action="store_true",
                    help="only the pressure-fields comparison (st.Taylor and DOP853 vs "
                    "heyoka.py, sunlight and solar wind, two grades), ~10 min")
    ap.add_argument("--shadowed", action="store_true",
                    help="only the shadowed-shape comparison (the exact solution and DOP853 vs "
                    "heyoka.py, fixed Sun, k(u) from the shadow table, two grades), ~10 min")
    a = ap.parse_args(argv)
    for flag, name, section in ((a.sunline, "sunline", sunline_section),
                                (a.partly_lit, "partly-lit", partly_lit_section),
                                (a.fields, "fields", fields_section),
                                (a.shadowed, "shadowed", shadowed_section)):
        if not flag:
            continue
        hy = None
        if not (a.quick or a.no_heyoka):
            try:
                import heyoka as hy
            except ImportError:
                log(f"heyoka not importable: the --{name} comparison is skipped "
                    "(pip install -e \".[bench]\")")
        text = "\n".join([f"# `scripts/bench.py --{name}`", "", f"Machine: {machine()}.  Date: "
                          f"{time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}.", ""]
                         + section(hy, a.quick)
                         + [f"Load average at the end: {os.getloadavg()[0]:.2f}."])
        print(text)
        out = Path(a.out if a.out != str(ROOT / "build" / "bench.md")
                   else ROOT / "build" / f"bench_{name.replace('-', '_')}.md")
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(text)
        return 0
    for flag, title, section, default_name in (
            (a.partly_lit_taylor, "--partly-lit-taylor",
             lambda: partly_lit_taylor_section(a.quick), "bench_partly_lit_taylor.md"),
            (a.shapes, "--shapes", lambda: shapes_section(a.quick), "bench_shapes.md"),
            (a.linear_response, "--linear-response", lambda: linear_response_section(a.quick),
             "bench_linear_response.md"),
            (a.cold_start, "--cold-start", cold_start, "bench_cold_start.md")):
        if not flag:
            continue
        text = "\n".join([f"# `scripts/bench.py {title}`", "", f"Machine: {machine()}.", ""]
                         + section())
        print(text)
        out = Path(a.out if a.out != str(ROOT / "build" / "bench.md")
                   else ROOT / "build" / default_name)
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(text)
        return 0
    quick = a.quick
    if quick:
        spans = [0.02, 0.1]
        reps = {"lambdify": [1, 1], "scipy-numba": [1, 1], "compiled": [1, 1], "heyoka": [1, 1]}
        n_ens, ens_days, ens_reps, loop_n = (a.ensemble or 8), 0.05, 1, 10 ** 5
    else:
        spans = [1.0, 30.0, 365.0]
        reps = {"lambdify": [5, 3, 1], "scipy-numba": [5, 3, 1], "compiled": [5, 5, 5],
                "heyoka": [5, 5, 3], "scaled": [5, 3, 1]}
        n_ens, ens_days, ens_reps, loop_n = (a.ensemble or 1000), 30.0, 3, 2 * 10 ** 6
    use_heyoka = not (quick or a.no_heyoka)
    hy = None
    if use_heyoka:
        try:
            import heyoka as hy
        except ImportError:
            log("heyoka not importable: peer rows skipped (pip install .[bench])")

    from scipy.integrate import solve_ivp
    machine_start = machine()
    log("machine:", machine_start)
    if a.exact:
        L = ["# `scripts/bench.py --exact`", "",
             f"Machine: {machine_start}.  Date: {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}.",
             ""]
        L += exact_section(hy if not a.no_heyoka else None, quick)
        L.append(f"Load average at the end: {os.getloadavg()[0]:.2f}.")
        text = "\n".join(L)
        print(text)
        Path(a.out).parent.mkdir(parents=True, exist_ok=True)
        Path(a.out).write_text(text)
        return 0
    if a.astrometry:
        st.simulate_scaled(SC, Y0, 10.0, P_HAT, P)                # JIT
        ref2 = {}
        for days in spans:
            r = st.simulate_scaled(SC, Y0, days * DAY, P_HAT, P, rtol=REF_RTOL / 10,
                                   atol=REF_ATOL, mean_rates=(W_PHI, W_PSI))
            assert r.status == 0, r.message
            ref2[days] = r.y_final
        L = [f"# `scripts/bench.py --astrometry`", "",
             f"Machine: {machine_start}; at the end: load average {os.getloadavg()[0]:.2f}.  "
             f"Date: {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}.", ""]
        L += astrometry(spans, ref2, quick, hy)
        text = "\n".join(L)
        print(text)
        Path(a.out).parent.mkdir(parents=True, exist_ok=True)
        Path(a.out).write_text(text)
        return 0
    t0 = time.perf_counter()
    S, CG, full = derivation()
    t_sym = time.perf_counter() - t0
    log(f"derivation expressions: {t_sym:.1f} s")

    # (1) lambdify of the derivation
    t0 = time.perf_counter()
    lam = sp.lambdify((S.t, list(S.ANGLES + S.RATES)), list(S.RATES) + full, modules="math",
                      cse=True)
    t_lam = time.perf_counter() - t0
    f_lam = lambda t, y: lam(t, y)  # noqa: E731  what a user passes to solve_ivp
    # (2) the generated numba RHS from Python
    buf = np.empty(6)

    rhs_fn = st.models.shield.fully_lit_functions(P_HAT)[0]     # what st.simulate integrates here

    def f_gen(t, y):
        rhs_fn(t, y, PARAMS, buf)
        return buf.copy()

    # the lambdified RHS agrees with the generated one
    yt = np.array([0.3, 0.6, 1.1, 1e-5, 2e-6, W])
    d = np.max(np.abs(np.array(f_lam(0.0, yt)) - f_gen(0.0, yt)) / (1e-30 + np.abs(f_gen(0.0, yt))))
    log(f"lambdify vs generated RHS, max relative difference {d:.1e}")
    assert d < 1e-8, d

    # JIT of the integrator cores (plain and scaled state)
    t0 = time.perf_counter()
    st.simulate(SC, Y0, 10.0, P_HAT, P)
    if not quick:
        st.simulate_scaled(SC, Y0, 10.0, P_HAT, P)
    t_jit = time.perf_counter() - t0
    log(f"numba JIT (integrator cores): {t_jit:.1f} s")

    def reference(T, rtol):
        if quick:   # smoke run: no extra JIT, the plain state at the reference tolerance
            r = st.simulate(SC, Y0, T, P_HAT, P, rtol=rtol, atol=REF_ATOL)
        else:       # generated/scaled_state.py: phi, psi with their mean rates taken out
            r = st.simulate_scaled(SC, Y0, T, P_HAT, P, rtol=rtol, atol=REF_ATOL,
                                   mean_rates=(W_PHI, W_PSI))
        assert r.status == 0, r.message
        return r.y_final

    def errs(y, ref):
        return [abs(float(y[i] - ref[i])) for i in range(3)]


    rows, ref_rows = [], []
    ref2_by_span = {}
    hy_jit = {}
    ta_plain = ta_scaled = None
    if hy is not None:
        hv = hy.make_vars("phi", "theta", "psi", "dphi", "dtheta", "dpsi")
        sd = dict(zip(S.ANGLES + S.RATES, hv))
        t0 = time.perf_counter()
        sysp = list(zip(hv, [hy.from_sympy(e, sd) for e in list(S.RATES) + full]))
        ta_plain = hy.taylor_adaptive(sysp, list(Y0))
        hy_jit["plain"] = time.perf_counter() - t0
        st_full, sc_full = scaled_system(S, full)
        hs = hy.make_vars("v", "theta", "u", "dv", "dtheta", "du")
        sd2 = dict(zip(st_full, hs))
        sd2[S.t] = hy.time
        t0 = time.perf_counter()
        syss = list(zip(hs, [hy.from_sympy(e, sd2) for e in sc_full]))
        ta_scaled = hy.taylor_adaptive(syss, list(from_plain(Y0)))
        hy_jit["scaled"] = time.perf_counter() - t0
        log(f"heyoka JIT: plain {hy_jit['plain']:.1f} s, scaled {hy_jit['scaled']:.1f} s")

    def run_heyoka(ta, y0, T):
        ta.time = 0.0
        ta.state[:] = y0
        res = ta.propagate_until(T)
        return res, ta.state.copy()

    for k, days in enumerate(spans):
        T = days * DAY
        t0 = time.perf_counter()
        ref2 = reference(T, REF_RTOL)            # the former integrator reference
        t_ref = time.perf_counter() - t0
        ref2_by_span[days] = ref2
        ref = exact_at(T)                        # every accuracy column: against the exact solution
        ref_rows.append((days, t_ref, errs(ref2, ref)))
        log(f"{days} d: integrator reference {t_ref:.2f} s, its error vs exact {errs(ref2, ref)}")

        n = reps["lambdify"][k]
        tm, sol = timed(lambda: solve_ivp(f_lam, (0, T), Y0, method="DOP853", rtol=RTOL,
                                          atol=ATOL), n)
        rows.append((days, "(1) SciPy DOP853 + sympy.lambdify RHS", n, tm, len(sol.t) - 1,
                     sol.nfev, errs(sol.y[:, -1], ref)))
        log(rows[-1])
        n = reps["scipy-numba"][k]
        tm, sol = timed(lambda: solve_ivp(f_gen, (0, T), Y0, method="DOP853", rtol=RTOL,
                                          atol=ATOL), n)
        rows.append((days, "(2) SciPy DOP853 + generated numba RHS", n, tm, len(sol.t) - 1,
                     sol.nfev, errs(sol.y[:, -1], ref)))
        log(rows[-1])
        n = reps["compiled"][k]
        tm, r = timed(lambda: st.simulate(SC, Y0, T, P_HAT, P, rtol=RTOL, atol=ATOL), n)
        assert r.status == 0, r.message
        rows.append((days, "(3) compiled DOP853 (st.simulate)", n, tm, r.n_steps, r.n_rhs,
                     errs(r.y_final, ref)))
        log(rows[-1])
        if not quick:
            n = reps["scaled"][k]
            tm, r = timed(lambda: st.simulate_scaled(SC, Y0, T, P_HAT, P, rtol=SCALED_RTOL,
                                                     atol=SCALED_RTOL / 100), n)
            assert r.status == 0, r.message
            rows.append((days, f"(4) compiled DOP853, scaled state (st.simulate_scaled), "
                         f"rtol {SCALED_RTOL:g}", n, tm, r.n_steps, r.n_rhs, errs(r.y_final, ref)))
            log(rows[-1])
        if ta_plain is not None:
            n = reps["heyoka"][k]
            tm, (res, yh) = timed(lambda: run_heyoka(ta_plain, Y0, T), n)
            rows.append((days, "heyoka.py, tol = eps", n, tm, int(res[3]), None, errs(yh, ref)))
            log(rows[-1])
            tm, (res, yh) = timed(lambda: run_heyoka(ta_scaled, from_plain(Y0), T), n)
            rows.append((days, "heyoka.py, tol = eps, mean rates out", n, tm, int(res[3]), None,
                         errs(to_plain(yh, T), ref)))
            log(rows[-1])

    astro = astrometry(spans, ref2_by_span, quick, hy)

    # RHS cost
    def make_rhs_loop(fn):
        @numba.njit
        def rhs_loop(y, p, out, n):
            acc = 0.0
            th = y[1]
            for i in range(n):
                y[1] = th + 1e-9 * i     # theta (the RHS no longer reads psi)
                fn(0.0, y, p, out)
                acc += out[3] + out[4] + out[5]
            y[1] = th
            return acc
        return rhs_loop

    yl = Y0.copy()
    out6 = np.empty(6)
    ns_calls = {}
    for name, fn in (("rhs_symtop", GR.rhs_symtop), ("rhs_symtop_z", GR.rhs_symtop_z)):
        loop = make_rhs_loop(fn)
        loop(yl, PARAMS, out6, 10)
        t_loop, _ = timed(lambda: loop(yl, PARAMS, out6, loop_n), 5)
        ns_calls[name] = t_loop / loop_n * 1e9
    ns_call = ns_calls[rhs_fn.__name__]

    def per_call(fn, n=20000):
        t0 = time.perf_counter()
        for _ in range(n):
            fn()
        return (time.perf_counter() - t0) / n * 1e6

    us_gen = statistics.median(per_call(lambda: rhs_fn(0.0, yl, PARAMS, out6))
                               for _ in range(5))
    us_lam = statistics.median(per_call(lambda: lam(0.0, yl)) for _ in range(5))
    log(f"RHS: {ns_call:.1f} ns compiled loop, {us_gen:.2f} us generated from Python, "
        f"{us_lam:.2f} us lambdify from Python")

    # ensemble
    rng = np.random.default_rng(0)
    y0s = np.tile(Y0, (n_ens, 1))
    y0s[:, 1] += rng.uniform(-0.01, 0.01, n_ens)
    y0s[:, 3:5] = rng.normal(scale=1e-6, size=(n_ens, 2))
    Ps = P * rng.uniform(0.9, 1.1, n_ens)
    Te = ens_days * DAY
    te = np.linspace(0.0, Te, 31)
    t0 = time.perf_counter()
    st.simulate_many(SC, y0s[:4], 60.0, P_HAT, Ps[:4], np.linspace(0, 60.0, 3))   # JIT
    t_ens_jit = time.perf_counter() - t0
    t_ens, ens = timed(lambda: st.simulate_many(SC, y0s, Te, P_HAT, Ps, te), ens_reps)
    assert np.all(ens.status == 0)
    t_one = statistics.median(
        timed(lambda: st.simulate(SC, y0s[i], Te, P_HAT, Ps[i], t_eval=te), 1)[0]
        for i in range(min(n_ens, 8)))
    log(f"ensemble {n_ens} x {ens_days} d: {t_ens:.2f} s")

    # ------------------------------------------------------------------------------------------
    L = []
    L.append("# `make bench`" + (" (--quick smoke run: tiny spans, timings meaningless)" if quick else ""))
    L.append("")
    L.append(f"Machine: {machine_start}; at the end: load average {os.getloadavg()[0]:.2f}.  Date: {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}.")
    L.append("")
    L.append(f"FAME-like spacecraft (st.FAME), 1 AU radiation pressure along -Z (Sun line), "
             f"y0 = (0, 35 deg, 0, 0, 0, 2 pi/20 min), rtol {RTOL:g}, atol {ATOL:g}.  Wall time "
             "is the median of the runs shown (the 365-day SciPy and scaled-state rows: one run, to "
             "keep `make bench` to a few minutes).  Errors: |final angle - exact| in rad, against "
             "the exact solution of the model (st.exact_motion); the last rows are the former "
             f"integrator reference (compiled DOP853 at rtol {REF_RTOL:g}, atol {REF_ATOL:g} on "
             + ("the plain state, --quick" if quick else "the state with the mean rates of "
                "phi and psi taken out") + ") against it.")
    L.append("")
    L.append("| span | method | runs | wall (s) | steps | RHS calls | err phi | err theta | err psi |")
    L.append("|---:|---|---:|---:|---:|---:|---:|---:|---:|")
    for days, name, n, tm, steps, nfev, e in rows:
        L.append(f"| {days:g} d | {name} | {n} | {tm:.4g} | {steps} | "
                 f"{'-' if nfev is None else nfev} | {e[0]:.1e} | {e[1]:.1e} | {e[2]:.1e} |")
    for days, t_ref, e in ref_rows:
        L.append(f"| {days:g} d | former integrator reference (rtol {REF_RTOL:g}) | 1 | "
                 f"{t_ref:.4g} | | | {e[0]:.1e} | {e[1]:.1e} | {e[2]:.1e} |")
    L.append("")
    L.append("Ratios (same run): wall time of the row named over the compiled integrator's.")
    L.append("")
    L.append("| span | (1) lambdify / (3) compiled | (2) SciPy+numba / (3) compiled | (1) / (2) |"
             + (" heyoka / (3) | heyoka mean-rates-out / (3) |" if ta_plain is not None else ""))
    L.append("|---:|---:|---:|---:|" + ("---:|---:|" if ta_plain is not None else ""))
    for days in spans:
        m = {name[:3] if name.startswith("(") else name: tm for d, name, n, tm, *_ in rows
             if d == days}
        line = (f"| {days:g} d | {m['(1)'] / m['(3)']:.1f}x | {m['(2)'] / m['(3)']:.1f}x | "
                f"{m['(1)'] / m['(2)']:.2f}x |")
        if ta_plain is not None:
            line += (f" {m['heyoka.py, tol = eps'] / m['(3)']:.2f}x |"
                     f" {m['heyoka.py, tol = eps, mean rates out'] / m['(3)']:.2f}x |")
        L.append(line)
    L.append("")
    last = spans[-1]
    ok = [(tm, name) for d, name, n, tm, steps, nfev, e in rows
          if d == last and e[0] <= 1e-9 and e[1] <= 1e-9 and e[2] <= 1e-8]
    L.append(f"Astrometry-grade target at {last:g} d (err phi, theta <= 1e-9 rad, psi <= 1e-8 "
             "rad, vs the reference; resolvable only down to the reference uncertainty above): "
             + ("; ".join(f"{name} in {tm:.3g} s" for tm, name in sorted(ok)) if ok
                else "no row reaches it") + ".")
    L.append("")
    L += astro
    L += exact_section(hy, quick)
    L += linear_response_section(quick)
    L += shapes_section(quick)
    L += sunline_section(hy, quick)
    L += partly_lit_section(hy, quick)
    L += fields_section(hy, quick)
    L += shadowed_section(hy, quick)
    L += partly_lit_taylor_section(quick)
    if not quick:
        L += cold_start()
    L.append("One-off costs: building the derivation's expressions in SymPy "
             f"{t_sym:.1f} s; sympy.lambdify {t_lam:.2f} s; numba JIT of the integrator cores "
             f"and the reference RHS {t_jit:.1f} s"
             + (f"; heyoka JIT (taylor_adaptive construction) {hy_jit['plain']:.1f} s plain, "
                f"{hy_jit['scaled']:.1f} s mean rates out" if hy_jit else
                "; heyoka.py not run (not importable, or --quick/--no-heyoka)") + ".")
    L.append("")
    L.append("| RHS evaluation | cost |")
    L.append("|---|---:|")
    L.append(f"| generated rhs_symtop (any p_hat) inside a compiled loop | "
             f"{ns_calls['rhs_symtop']:.1f} ns |")
    L.append(f"| generated rhs_symtop_z (p_hat along Z, what rows (2)-(3) integrate) inside a "
             f"compiled loop | {ns_calls['rhs_symtop_z']:.1f} ns |")
    L.append(f"| generated {rhs_fn.__name__} called from Python | {us_gen:.2f} us |")
    L.append(f"| sympy.lambdify RHS called from Python | {us_lam:.2f} us |")
    L.append("")
    L.append(f"Ensemble: st.simulate_many, {n_ens} members x {ens_days:g} days (perturbed theta, "
             f"rates, P +-10 %; 31-point t_eval), {numba.get_num_threads()} threads: "
             f"**{t_ens:.2f} s** (median of {ens_reps}); one member alone via st.simulate "
             f"{t_one * 1e3:.1f} ms (x {n_ens} = {t_one * n_ens:.1f} s serial); "
             f"total steps {int(ens.n_steps.sum())}; JIT of the parallel kernel (first call, "
             f"not in the figure) {t_ens_jit:.1f} s.")
    L.append("")
    L += cold_start(1 if quick else 5)
    text = "\n".join(L)
    print(text)
    out = Path(a.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(text)
    log(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
