"""``make check``: is generated/ current, does every memo equation agree (or which erratum),
and do the dynamics check out numerically.  Writes build/check_report.md.

Exit status 1 only when the project's own derivation, generated code or numerics fail; an
erratum in the memo is a finding, reported in the table.
"""
import math
import sys
import time
from pathlib import Path

import numpy as np


# ------------------------------------------------------------------ independent quadrature
def quadrature_torque(sc, pb, P, part, n_rho=8, n_gamma=256):
    """r x dF integrated numerically over the lit surface (Gauss-Legendre in the slant/radial
    coordinate, the periodic trapezoid rule in azimuth), from the surface geometry and the
    momentum balance of each element.  Independent of derive/ and generated/."""
    pb = np.asarray(pb, float)
    x, w = np.polynomial.legendre.leggauss(n_rho)
    g = np.linspace(0.0, 2 * np.pi, n_gamma, endpoint=False)
    dg = 2 * np.pi / n_gamma
    K = np.zeros(3)

    def element(points, normals, areas, A, D):
        cosx = -(normals @ pb)
        lit = cosx > 0
        refl = pb[None, :] - 2 * (normals @ pb)[:, None] * normals
        F = (P * cosx * areas)[:, None] * (pb[None, :] - A * refl - D * (2.0 / 3.0) * normals)
        F[~lit] = 0.0
        return np.cross(points, F).sum(axis=0)

    if part in ("cone", "total"):
        sa, ca = math.sin(sc.alpha), math.cos(sc.alpha)
        r_in, r_out = sc.a, sc.b                       # radius along the shield
        R, G = np.meshgrid(0.5 * (r_out - r_in) * x + 0.5 * (r_out + r_in), g, indexing="ij")
        WR = np.broadcast_to((0.5 * (r_out - r_in) * w)[:, None], R.shape)
        # the shield: radius R, height h - (R - a) cot(alpha); outward (Sun-side) normal
        z = sc.h - (R - sc.a) * ca / sa
        pts = np.stack([R * np.cos(G), R * np.sin(G), z], axis=-1).reshape(-1, 3)
        nrm = np.stack([ca * np.cos(G), ca * np.sin(G), np.full_like(G, sa)], axis=-1).reshape(-1, 3)
        area = (R / sa * WR * dg).reshape(-1)           # dS = R dR dgamma / sin(alpha)
        K += element(pts, nrm, area, sc.albedo_cone, sc.diffuse_cone)
    if part in ("top", "total"):
        R, G = np.meshgrid(0.5 * sc.a * x + 0.5 * sc.a, g, indexing="ij")
        WR = np.broadcast_to((0.5 * sc.a * w)[:, None], R.shape)
        pts = np.stack([R * np.cos(G), R * np.sin(G), np.full_like(G, sc.h)], axis=-1).reshape(-1, 3)
        nrm = np.tile([0.0, 0.0, 1.0], (pts.shape[0], 1))
        K += element(pts, nrm, (R * WR * dg).reshape(-1), sc.albedo_top, sc.diffuse_top)
    return K


def random_lit_case(rng, along_z=False):
    """A random spacecraft, angles and unit p_hat with the shield and top fully lit (margins >
    0.02); along_z: p_hat = (0, 0, +-1), the Sun-line frame's case."""
    import symtop_gen as st
    while True:
        a = rng.uniform(0.2, 1.5)
        sc = st.Spacecraft(a=a, b=a + rng.uniform(0.1, 2.0), h=rng.uniform(-0.5, 1.5),
                           alpha=rng.uniform(0.3, math.pi / 2), albedo_cone=rng.uniform(0, 0.7),
                           albedo_top=rng.uniform(0, 0.7), I_xy=(Ixy := rng.uniform(50, 300)),
                           I_z=rng.uniform(0.2, 1.9) * Ixy, diffuse_cone=rng.uniform(0, 0.3),
                           diffuse_top=rng.uniform(0, 0.3))
        ang = rng.uniform(0.05, 3.1, 3)
        v = rng.normal(size=3)
        p = v / np.linalg.norm(v)
        if along_z:
            p = np.array([0.0, 0.0, math.copysign(1.0, v[2])])
        pb = st.body_direction(*ang, p)
        m = st.models.shield.lit_margins(sc, pb)
        if m[0] > 0.02 and m[1] > 0.02:
            return sc, ang, p


def check_quadrature(n=200, seed=7):
    import symtop_gen as st
    rng = np.random.default_rng(seed)
    worst = 0.0
    for _ in range(n):
        sc, ang, p = random_lit_case(rng)
        pb = st.body_direction(*ang, p)
        for part in ("cone", "top", "total"):
            K = st.torque(sc, *ang, p, 1e-5, part)
            Kq = quadrature_torque(sc, pb, 1e-5, part)
            worst = max(worst, float(np.linalg.norm(K - Kq) / max(np.linalg.norm(Kq), 1e-300)))
    return worst


def check_rhs_vs_sympy(n=50, seed=11):
    """Generated rhs_symtop (odd cases) and rhs_symtop_z (even cases, p_hat along Z; st.rhs
    picks it) against the SymPy derivation (the general torque, psi kept) evaluated
    numerically."""
    import sympy as sp

    import symtop_gen as st
    from symtop_gen.derive import symbols as S
    from symtop_gen.derive.cone_torque import cone_torque_full, to_ref
    from symtop_gen.derive.flattop_torque import top_torque
    from symtop_gen.derive.rigid_body import symmetric_top_accelerations
    acc = symmetric_top_accelerations()
    K = to_ref(cone_torque_full(S.A_C, S.D_C) + top_torque(S.A_T, S.D_T))
    acc = acc.subs({S.K_x: K[0], S.K_y: K[1], S.K_z: K[2]}).subs(S.beta, 1 - S.I_z / S.I_xy)
    args = (S.phi, S.theta, S.psi, S.dphi, S.dtheta, S.dpsi, S.a, S.b, S.h, S.alpha, S.A_C, S.A_T,
            S.D_C, S.D_T, S.I_xy, S.I_z, S.p_X, S.p_Y, S.p_Z, S.P)
    f = sp.lambdify(args, list(acc), modules="mpmath")
    import mpmath
    rng = np.random.default_rng(seed)
    worst = 0.0
    with mpmath.workdps(30):
        for i in range(n):
            sc, ang, p = random_lit_case(rng, along_z=i % 2 == 0)
            y = np.concatenate([ang, rng.normal(scale=1e-3, size=2), [rng.uniform(1e-3, 1e-2)]])
            got = st.rhs(0.0, y, sc, p, 1e-5)[3:]
            ref = np.array([float(v) for v in f(*[mpmath.mpf(float(v)) for v in
                            list(y) + list(sc.geom) + [sc.I_xy, sc.I_z] + list(p) + [1e-5]])])
            worst = max(worst, float(np.max(np.abs(got - ref)) / max(np.max(np.abs(ref)), 1e-300)))
    return worst


def fame_case():
    import symtop_gen as st
    from symtop_gen.generated.constants import RADIATION_PRESSURE_1AU
    w = 2 * math.pi / st.FAME_SPIN_PERIOD
    y0 = np.array([0.0, st.FAME_SUN_ANGLE, 0.0, 0.0, 0.0, w])
    return st.FAME, y0, np.array([0.0, 0.0, -1.0]), RADIATION_PRESSURE_1AU, w


def check_dynamics(days=30.0):
    import symtop_gen as st
    sc, y0, p, P, w = fame_case()
    T = days * 86400
    out = {}
    r = st.simulate(sc, y0, T, p, P)
    if not r.success or r.status != 0:
        raise RuntimeError("FAME run stopped: " + r.message)
    out["axial_drift_30d"] = r.drift["axial_rate"]
    y0f = y0.copy()
    y0f[3] = 1e-4
    y0f[4] = 2e-5
    rf = st.simulate(sc, y0f, T, p, 0.0, rtol=1e-12, atol=1e-14)
    out["energy_drift_free"] = rf.drift["energy"]
    out["L_drift_free"] = rf.drift["angular_momentum"]
    mean = (r.y_final[0] - y0[0]) / T
    pred = st.precession_rate(sc, y0[1], w, p, P)
    out["precession_integrated"] = mean
    out["precession_eq57"] = pred
    out["precession_rel_diff"] = abs(mean - pred) / abs(pred)
    # first-order error of the fast-top result: the neglected terms are O(Omega_phi/Omega_psi)
    # relative (e.g. the beta cos(theta) Omega_phi^2 term of eq. 51 line 5); bound used: 3x that
    out["precession_bound"] = 3 * abs(pred / ((1 - sc.beta) * w))
    al = st.nulling_angle(sc)
    out["nulling_alpha_deg"] = math.degrees(al)
    rn = st.simulate(sc.replace(alpha=al), y0, T, p, P)
    rflat = st.simulate(sc.replace(alpha=math.pi / 2), y0, T, p, P)
    out["nulled_over_flat"] = abs(rn.y_final[0] - y0[0]) / abs(rflat.y_final[0] - y0[0])
    return out


def main(argv=None):
    """Run every check; write ``<out>/check_report.md`` (``--out DIR``, default ``./build``,
    relative to the current folder, never inside the installation)."""
    import argparse
    ap = argparse.ArgumentParser(prog="symtop check")
    ap.add_argument("--out", default="build", help="folder for check_report.md (default ./build)")
    args = ap.parse_args(argv)
    t0 = time.time()
    failures = []
    lines = ["# symtop-gen check report", ""]
    print("== generated/ is current?")
    # with the SymPy that wrote generated/: a byte comparison; with another: the source hashes
    # (a printing difference is no failure; the equations and numerics below are checked anyway)
    from symtop_gen.derive.__main__ import staleness
    stale = staleness()
    if not stale.ok:
        print(stale.detail)
        failures.append(stale.message)
    print(stale.message + ".")
    lines += [("" if stale.ok else "**STALE**: ") + stale.message + ".", ""]
    print("== memo equations: derived vs printed")
    from symtop_gen.derive.verify import rows, table_markdown
    rs = rows()
    table = table_markdown(rs)
    print(table)
    n = {k: sum(r.verdict == k for r in rs) for k in ("agrees", "erratum", "not comparable")}
    lines += ["## Memo equations", "", f"{len(rs)} rows: {n['agrees']} agree, {n['erratum']} "
              f"errata, {n['not comparable']} not comparable.", "", table]
    from symtop_gen.derive.registry import CHECK_ROWS, NUMERIC_CHECKS, resolve
    if CHECK_ROWS:
        print("== beyond the memo: derived extensions")
        ext = [r for ref in CHECK_ROWS for r in resolve(ref)()]
        t2 = table_markdown(ext)
        print(t2)
        lines += ["## Beyond the memo", "", t2]
        for r in ext:
            if r.verdict != "agrees":
                failures.append(f"extension check {r.eq} {r.quantity}: {r.verdict} {r.detail}")
    print("== numerical checks")
    num = []

    def record(name, value, limit, ok):
        s = f"{name}: {value:.3e} (limit {limit:.1e}) {'ok' if ok else 'FAIL'}"
        print(s)
        num.append("- " + s)
        if not ok:
            failures.append(s)

    q = check_quadrature()
    record("generated torque vs 2-D quadrature, max rel diff (200 random lit cases x 3 parts)", q, 1e-10, q <= 1e-10)
    s = check_rhs_vs_sympy()
    record("generated RHS vs SymPy evaluation, max rel diff (50 random states)", s, 1e-12, s <= 1e-12)
    dyn = check_dynamics()
    record("FAME 30 d: relative drift of psi' + phi' cos(theta) (eq 20)", dyn["axial_drift_30d"], 1e-10,
           dyn["axial_drift_30d"] <= 1e-10)
    record("torque-free 30 d (rtol 1e-12): relative energy drift", dyn["energy_drift_free"], 1e-10, dyn["energy_drift_free"] <= 1e-10)
    record("torque-free 30 d (rtol 1e-12): relative |L| drift", dyn["L_drift_free"], 1e-10, dyn["L_drift_free"] <= 1e-10)
    record(f"FAME 30 d: mean precession {dyn['precession_integrated']:.6e} rad/s vs eq 57 "
           f"{dyn['precession_eq57']:.6e}: rel diff", dyn["precession_rel_diff"], dyn["precession_bound"],
           dyn["precession_rel_diff"] <= dyn["precession_bound"])
    record(f"nulling alpha = {dyn['nulling_alpha_deg']:.4f} deg: precession / flat-shield precession",
           dyn["nulled_over_flat"], 1e-3, dyn["nulled_over_flat"] <= 1e-3)
    for ref in NUMERIC_CHECKS:
        for name, value, limit, ok in resolve(ref)():
            record(name, value, limit, ok)
    lines += ["## Numerical checks", ""] + num + ["", "The precession bound is 3 |Omega_phi / ((1 - beta) "
              "Omega_psi)|: the fast-top result (eq 57) drops terms of relative order "
              "Omega_phi/Omega_psi.", ""]
    print("== independent references of the generated modules (tests that compare against them)")
    from symtop_gen.verify.references import table_markdown as references_table
    t3 = references_table()
    print(t3)
    lines += ["## Independent references", "", "What each generated module is checked against "
              "by the test suite, built without the derive/ code that produced it "
              "(symtop_gen/verify/references.py; the mutation run, docs/reference/mutations.md, "
              "shows which tests catch a wrong formula):", "", t3, "",
              f"Elapsed: {time.time() - t0:.0f} s."]
    out = Path(args.out) / "check_report.md"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text("\n".join(lines) + "\n")
    print(f"\nreport written to {out}")
    if failures:
        print("\nCHECK FAILED:\n" + "\n".join(failures))
        return 1
    print(f"\ncheck passed ({time.time() - t0:.0f} s).")
    return 0


if __name__ == "__main__":
    sys.exit(main())
