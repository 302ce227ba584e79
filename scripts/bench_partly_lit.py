"""The partly-lit bench (scripts/bench.py --partly-lit): st.simulate with DOP853 and the exact
solution on the fixed-Sun symmetric top whose shield is partly lit all along (FAME with the cone
angle alpha = 30 deg at the 35 deg Sun angle: 80.9 % of the cone's azimuth lit, the torque of
generated/partly_lit.py), against heyoka.py on the same physics.

heyoka's model is written here from the memo-level physics, not from derive/ or generated/:
the state is the Euler angles (phi, theta, psi), R = Rz(psi) Rx(theta) Rz(phi) (reference ->
body), and the inertial body rate Omega, with

* Euler's equations of a symmetric top, I = diag(I_xy, I_xy, I_z), and the Euler kinematics
  Omega = (phi' sin(theta) sin(psi) + theta' cos(psi), phi' sin(theta) cos(psi) - theta'
  sin(psi), phi' cos(theta) + psi') inverted for the Euler rates;
* the torque as the surface integral of the element force r x dF over the lit part of the
  shield: the cone point r = z_v e_z + rho (sin a cos g, sin a sin g, -cos a) (z_v = h + a_rim
  cot a, rho from a_rim / sin a to b / sin a), the top-side normal N = (cos a cos g, cos a sin
  g, sin a), cos chi = -p.N, the element force P cos chi dS [(1 - A) p - (2 A cos chi + 2 D / 3)
  N] (specular fraction A, Lambertian D, dS = rho sin a drho dg) with p = p_body = R p_hat; the
  rho integral done by hand (moments of rho), the g integral over the lit arc exactly: the
  integrand is a trigonometric polynomial of degree <= 3 in g, its Fourier coefficients are
  taken from 9 equally spaced samples (exact to degree 4), and the arc integral of the series is
  written out.  By the axial symmetry the integral is taken with p rotated to (q, 0, p_z),
  q = |p_xy|, over the lit arc g_d .. 2 pi - g_d, g_d = atan2(sqrt(cos^2 a q^2 - sin^2 a p_z^2),
  -sin a p_z) (cos chi > 0 there); then K_cone = (K'_y / q) (e_z x p_body);
* the flat top (radius a_rim at height h, lit while p_z < 0): P (-p_z)(1 - A_top) pi a_rim^2 h
  (e_z x p_body).

The model holds while the shield is partly lit (cos^2 a q^2 > sin^2 a p_z^2) and the top lit;
the run here stays there (the nutation is ~1e-5 rad).  check_agreement() compares it with
st.simulate at rtol 1e-13 over 6 hours (printed; ~1e-12).

heyoka runs it on the plain state and with the mean rates of phi and psi taken out, over a
sweep of tolerances; the project runs DOP853 on the plain and the scaled state over a sweep of
rtol, and the exact solution (st.Exact: st.exact_motion's partly lit regime, the potential
V(u) of the partly lit torque by quadrature; each timed run builds it anew).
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
from bench_timing import timed
from symtop_gen.generated.constants import RADIATION_PRESSURE_1AU

DAY = 86400.0
SC = st.FAME.replace(alpha=math.radians(30.0))
W = 2 * math.pi / st.FAME_SPIN_PERIOD
Y0 = np.array([0.0, st.FAME_SUN_ANGLE, 0.0, 0.0, 0.0, W])
P_HAT = np.array([0.0, 0.0, -1.0])
P = RADIATION_PRESSURE_1AU
GRADES = {"astrometry": (365.0, lambda psi: (1e-9, 1e-9, 1e-8)),
          "engineering": (30.0, lambda psi: (1e-10, 1e-10, 1e-10 * abs(psi)))}
OUR_SWEEP = (("plain", 1e-10), ("plain", 1e-11), ("plain", 1e-12), ("plain", 1e-13),
             ("scaled", 1e-11), ("scaled", 1e-12), ("scaled", 1e-13), ("scaled", 1e-14))
HY_SWEEP = (1e-10, 1e-12, 1e-13, 1e-14, 1e-15, 2.0 ** -52)
N_SAMPLES = 9                 # Fourier samples of the azimuth integrand (exact to degree 4)


def log(*a):
    print(*a, file=sys.stderr, flush=True)


# ------------------------------------------------------------------ heyoka's model
def _mat(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def _cross(u, v):
    return [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]


def cone_k(q, pz, sqrt, atan2, sin):
    """K'_y / q of the module docstring for p' = (q, 0, pz): works on floats (math) and on
    heyoka expressions alike."""
    a_rim, b, h, al = SC.a, SC.b, SC.h, SC.alpha
    A, D = SC.albedo_cone, SC.diffuse_cone
    sa, ca = math.sin(al), math.cos(al)
    zv = h + a_rim * ca / sa
    m1 = (b ** 2 - a_rim ** 2) / (2 * sa ** 2)          # int rho drho
    m2 = (b ** 3 - a_rim ** 3) / (3 * sa ** 3)          # int rho^2 drho
    f = []                                              # y component of the integrand
    for j in range(N_SAMPLES):
        g = 2 * math.pi * j / N_SAMPLES
        c, s = math.cos(g), math.sin(g)
        r = [sa * m2 * sa * c, sa * m2 * sa * s, sa * (m1 * zv - m2 * ca)]
        N = [ca * c, ca * s, sa]
        cchi = -(q * N[0] + pz * N[2])
        F = [(1 - A) * q - (2 * A * cchi + 2 * D / 3) * N[0],
             -(2 * A * cchi + 2 * D / 3) * N[1],
             (1 - A) * pz - (2 * A * cchi + 2 * D / 3) * N[2]]
        f.append(P * cchi * (r[2] * F[0] - r[0] * F[2]))
    gd = atan2(sqrt(ca * ca * q * q - sa * sa * pz * pz), -sa * pz)
    a0 = sum(f) / N_SAMPLES
    integral = a0 * (2 * math.pi - 2 * gd)
    for k in (1, 2, 3, 4):
        ak = sum(fj * (2.0 / N_SAMPLES) * math.cos(2 * math.pi * j * k / N_SAMPLES)
                 for j, fj in enumerate(f))
        integral = integral - 2.0 * ak * sin(k * gd) / k
    return integral / q


def top_k(pz):
    return P * (-pz) * (1 - SC.albedo_top) * math.pi * SC.a ** 2 * SC.h


def torque_float(phi, theta, psi):
    """The model's torque at an attitude, N m (body), in floats: for the check against
    st.torque."""
    c, s = math.cos, math.sin
    R = _mat([[c(psi), s(psi), 0], [-s(psi), c(psi), 0], [0, 0, 1]],
             _mat([[1, 0, 0], [0, c(theta), s(theta)], [0, -s(theta), c(theta)]],
                  [[c(phi), s(phi), 0], [-s(phi), c(phi), 0], [0, 0, 1]]))
    pb = [sum(R[i][j] * P_HAT[j] for j in range(3)) for i in range(3)]
    q = math.hypot(pb[0], pb[1])
    k = cone_k(q, pb[2], math.sqrt, math.atan2, math.sin) + top_k(pb[2])
    return np.array(_cross([0.0, 0.0, 1.0], pb)) * k


def heyoka_system(hy, w=None):
    """[(var, rhs)] of the model; w = (W_phi, W_psi) for the state with the mean rates taken
    out (then the first and third variables are v, u), else plain."""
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
    pb = [sum(R[i][j] * float(P_HAT[j]) for j in range(3)) for i in range(3)]
    q = hy.sqrt(pb[0] * pb[0] + pb[1] * pb[1])
    k = cone_k(q, pb[2], hy.sqrt, hy.atan2, hy.sin) + top_k(pb[2])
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


def heyoka_angles(ta, T, w=None):
    x = np.asarray(ta.state, dtype=np.longdouble)
    if w is None:
        return x[:3].copy()
    return np.array([x[0] + np.longdouble(w[0]) * T, x[1], x[2] + np.longdouble(w[1]) * T])


def mean_rates():
    """(W_phi, W_psi), rad/s: phi and psi after one day of DOP853 at rtol 1e-12, over the day
    (closer to the mean than DOP853(state="scaled")'s default for a partly lit start, y0's
    phi').  Both sides detrend with these."""
    r = st.simulate(SC, Y0, DAY, P_HAT, P, propagator=st.DOP853(1e-12, 1e-14))
    return (float((r.y_final[0] - Y0[0]) / DAY), float((r.y_final[2] - Y0[2]) / DAY))


def propagator(kind, rtol, w):
    if kind == "plain":
        return st.DOP853(rtol=rtol, atol=rtol * 1e-2)
    return st.DOP853(rtol=rtol, atol=rtol * 1e-2, state="scaled", mean_rates=w)


def check_agreement(hy, hours=6.0):
    """Max |torque - st.torque| / |st.torque| at a few partly lit attitudes, and the final-state
    difference of heyoka (double, tol eps) and st.simulate (DOP853 rtol 1e-13) after ``hours``."""
    rel = 0.0
    for th in (0.55, 0.61, 0.7, 1.0, 1.3):
        for phi, psi in ((0.0, 0.0), (0.3, 1.1), (2.0, -0.7)):
            a = torque_float(phi, th, psi)
            b = st.torque(SC, phi, th, psi, P_HAT, P)
            rel = max(rel, float(np.max(np.abs(a - b)) / np.max(np.abs(b))))
    T = hours * 3600.0
    ta = hy.taylor_adaptive(heyoka_system(hy), heyoka_start())
    ta.propagate_until(T)
    r = st.simulate(SC, Y0, T, P_HAT, P, propagator=st.DOP853(1e-13, 1e-15))
    assert r.status == 0 and not r.crossings, r.message
    d = np.abs(np.asarray(ta.state[:3]) - r.y_final[:3])
    return rel, d


# ------------------------------------------------------------------ the section
def section(hy, quick=False):
    """Report lines of the partly-lit bench."""
    L = ["### Partly lit shield (fixed Sun, FAME with alpha = 30 deg at the 35 deg Sun angle): "
         "DOP853 and the exact solution vs heyoka.py", ""]
    if quick:
        L += ["--quick: not run (scripts/bench.py --partly-lit runs it).", ""]
        return L
    if hy is None:
        L += ["heyoka.py not importable (pip install -e \".[bench]\"): skipped.", ""]
        return L
    rel, d = check_agreement(hy)
    log(f"partly lit: torque agreement {rel:.1e}, 6 h final angles {d}")
    lit = st.models.partly_lit.shadow_arc(SC, st.body_direction(*Y0[:3], P_HAT))[2]
    L += [f"{100 * lit:.1f} % of the cone's azimuth lit at the start; the run stays partly lit "
          "(no crossing).  heyoka's model: written in scripts/bench_partly_lit.py from the "
          "surface integral of the element force (not from derive/ or generated/).  Agreement: "
          f"torque within {rel:.1e} (relative) of st.torque at 15 attitudes; after 6 h heyoka "
          f"(tol eps) and DOP853 (rtol 1e-13) differ by {d[0]:.1e} / {d[1]:.1e} / {d[2]:.1e} "
          "rad (phi / theta / psi).  Reference: the same heyoka model in long double.  Errors: "
          "final state after the span.  Wall times: medians; heyoka's JIT in its own column.",
          ""]
    w = mean_rates()                                    # the same detrending on both sides
    t0 = time.perf_counter()
    ta_ref = hy.taylor_adaptive(heyoka_system(hy), [np.longdouble(v) for v in heyoka_start()],
                                fp_type=np.longdouble)
    jit_ref = time.perf_counter() - t0
    tas, jits = {}, {}
    for kind, ww in (("plain", None), ("mean rates out", w)):
        sys_h = heyoka_system(hy, ww)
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
        log(f"partly lit {grade}: long-double reference {t_ref:.1f} s")
        rows = []
        n = 3 if days > 100 else 5
        for kind, rtol in OUR_SWEEP:
            if grade == "astrometry" and kind == "plain" and rtol < 1e-12:
                continue                                   # tens of seconds, and it fails
            prop = propagator(kind, rtol, w)
            tm, r = timed(lambda: st.simulate(SC, Y0, T, P_HAT, P, propagator=prop), n)
            assert r.status == 0 and not r.crossings, r.message
            e = [abs(float(np.longdouble(r.y_final[i]) - ref[i])) for i in range(3)]
            rows.append((f"st.DOP853 ({kind})", rtol, "-", n, tm, r.n_steps, e, None))
            log("partly lit", grade, rows[-1])
        # the exact solution (st.Exact: st.exact_motion's partly lit regime, V(u) by
        # quadrature), built anew in every timed run
        tm, r = timed(lambda: st.simulate(SC, Y0, T, P_HAT, P, propagator=st.Exact()), n)
        assert r.status == 0 and not r.crossings, r.message
        e = [abs(float(np.longdouble(r.y_final[i]) - ref[i])) for i in range(3)]
        rows.append(("st.Exact (closed form)", None, "-", n, tm, 0, e, None))
        log("partly lit", grade, rows[-1])
        for (kind, tol), ta in tas.items():
            x0 = heyoka_start()
            ww = None if kind == "plain" else w

            def run():
                ta.time = 0.0
                ta.state[:] = x0
                return ta.propagate_until(T)

            tm, res = timed(run, n)
            a = heyoka_angles(ta, T, ww)
            e = [abs(float(a[i] - ref[i])) for i in range(3)]
            rows.append((f"heyoka.py ({kind})", tol, ta.order, n, tm, int(res[3]), e,
                         jits[(kind, tol)]))
            log("partly lit", grade, rows[-1])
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
        line = f"partly lit, {grade}: "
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


if __name__ == "__main__":
    import heyoka
    print("\n".join(section(heyoka, "--quick" in sys.argv)))
