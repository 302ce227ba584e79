"""Numerical checks of the partly lit shield, for ``make check``.

1. The generated lit-arc closed form against the independent quadrature
   ``symtop_gen.check.quadrature_torque`` (which masks unlit elements).  The masked integrand has
   a kink on each shadow line, so the periodic trapezoid rule there converges only as h^2.  For
   the 1e-10 check the states are built so that both shadow lines fall on azimuth nodes (p_body
   rotated about z: the dark arc is [0, 2 gamma_d] with 2 gamma_d = 2 pi k / 256); then the
   trapezoid error is a series in h^2 (Euler-Maclaurin on each smooth piece) and Romberg
   extrapolation over 256, 512, 1024, 2048 azimuth nodes removes it.  If the shadow lines were
   not where derive/partly_lit.py puts them, the extrapolation would not converge to the closed
   form.  A second check uses fully random partly lit states with 2^16 plain nodes (error O(h^2)).
2. Continuity at the boundary: Sun angle alpha -+ 1e-9 (via st.torque): the raw two-sided
   difference, and the part of it that is not the smooth change of the fully lit form
   (K(alpha + d) - K_full(alpha + d), K_full = memo eq. 47 evaluated just past its range).
"""
import math

import numpy as np

N0 = 256


def _random_sc(rng):
    import symtop_gen as st
    a = rng.uniform(0.2, 1.5)
    Ixy = rng.uniform(50, 300)
    return st.Spacecraft(a=a, b=a + rng.uniform(0.1, 2.0), h=rng.uniform(-0.5, 1.5),
                         alpha=rng.uniform(0.3, 1.45), albedo_cone=rng.uniform(0, 0.7),
                         albedo_top=rng.uniform(0, 0.7), I_xy=Ixy, I_z=rng.uniform(0.2, 1.9) * Ixy,
                         diffuse_cone=rng.uniform(0, 0.3), diffuse_top=rng.uniform(0, 0.3))


def aligned_state(sc, k, n0=N0):
    """p_body whose dark arc on the cone is exactly [0, 2 pi k / n0] (k < n0/2: top lit)."""
    gd = math.pi * k / n0
    c = math.cos(gd)
    ta = math.tan(sc.alpha)
    pz = -c / math.sqrt(ta * ta + c * c)
    q = math.sqrt(1.0 - pz * pz)
    return np.array([q * math.cos(gd), q * math.sin(gd), pz])


def romberg_quadrature(sc, pb, P, part, n0=N0, levels=4):
    from symtop_gen.verify.check import quadrature_torque
    T = [quadrature_torque(sc, pb, P, part, n_gamma=n0 * 2 ** j) for j in range(levels)]
    for m in range(1, levels):
        f = 4.0 ** m
        T = [(f * T[i + 1] - T[i]) / (f - 1.0) for i in range(len(T) - 1)]
    return T[0]


def check_vs_quadrature(n=40, seed=42):
    """max relative difference, generated partly lit torque vs Romberg-extrapolated quadrature:
    n states with the top lit (cone, total) and n/4 with the top dark (cone only)."""
    from symtop_gen.generated import partly_lit as GPL
    rng = np.random.default_rng(seed)
    worst = 0.0
    out = np.empty(3)
    for i in range(n + n // 4):
        sc = _random_sc(rng)
        top_dark = i >= n
        k = int(rng.integers(N0 // 2 + 1, N0)) if top_dark else int(rng.integers(1, N0 // 2))
        pb = aligned_state(sc, k)
        for part in (("cone",) if top_dark else ("cone", "total")):
            fn = GPL.torque_cone_partial if part == "cone" else GPL.torque_total_any
            fn(pb, sc.geom, 1e-5, out)
            Kq = romberg_quadrature(sc, pb, 1e-5, part)
            worst = max(worst, float(np.linalg.norm(out - Kq) / np.linalg.norm(Kq)))
    return worst


def random_partly_lit_case(rng):
    import symtop_gen as st
    from symtop_gen.models.partly_lit import lit_state
    while True:
        sc = _random_sc(rng)
        ang = rng.uniform(0.05, 3.1, 3)
        v = rng.normal(size=3)
        p = v / np.linalg.norm(v)
        pb = st.body_direction(*ang, p)
        if lit_state(sc, pb) == "partly_lit" and -pb[2] > 0.02:
            return sc, ang, p, pb


def check_vs_plain_quadrature(n=8, seed=5, n_gamma=2 ** 16):
    """max relative difference at random (unaligned) partly lit states, st.torque vs the
    quadrature with n_gamma plain azimuth nodes (its own error is O(h^2) at the shadow lines)."""
    import symtop_gen as st
    from symtop_gen.verify.check import quadrature_torque
    rng = np.random.default_rng(seed)
    worst = 0.0
    for _ in range(n):
        sc, ang, p, pb = random_partly_lit_case(rng)
        for part in ("cone", "total"):
            K = st.torque(sc, *ang, p, 1e-5, part)
            Kq = quadrature_torque(sc, pb, 1e-5, part, n_gamma=n_gamma)
            worst = max(worst, float(np.linalg.norm(K - Kq) / np.linalg.norm(Kq)))
    return worst


def check_continuity(n=200, seed=3, d=1e-9):
    """(raw, excess): max over random spacecraft and spin angles of |K(alpha+d) - K(alpha-d)|/|K|
    and |K(alpha+d) - K_full(alpha+d)|/|K|, Sun angle from the body axis = theta, p_hat = -Z.
    K is st.torque (whichever form holds), K_full the fully lit eq. 47 past its range."""
    import symtop_gen as st
    from symtop_gen.generated import shield_torque as GS
    from symtop_gen.models.partly_lit import lit_state
    rng = np.random.default_rng(seed)
    ph = np.array([0.0, 0.0, -1.0])
    raw = excess = 0.0
    Kf = np.empty(3)
    for _ in range(n):
        sc = _random_sc(rng)
        psi = rng.uniform(0, 2 * math.pi)
        for part in ("cone", "total"):
            lo = st.torque(sc, 0.0, sc.alpha - d, psi, ph, 1e-5, part)
            hi = st.torque(sc, 0.0, sc.alpha + d, psi, ph, 1e-5, part)
            pb = st.body_direction(0.0, sc.alpha + d, psi, ph)
            assert lit_state(sc, pb) == "partly_lit"
            (GS.torque_cone if part == "cone" else GS.torque_total)(pb, sc.geom, 1e-5, Kf)
            s = np.linalg.norm(lo)
            raw = max(raw, float(np.linalg.norm(hi - lo) / s))
            excess = max(excess, float(np.linalg.norm(hi - Kf) / s))
    return raw, excess


def numeric_checks():
    q = check_vs_quadrature()
    qp = check_vs_plain_quadrature()
    raw, exc = check_continuity()
    _, exc7 = check_continuity(d=1e-7)
    _, jump = check_continuity(d=1e-13)
    expo = math.log(exc7 / exc) / math.log(100.0)
    return [
        ("partly lit cone/total torque vs quadrature, kink-aligned states, Romberg (50 states, "
         "max rel diff)", q, 1e-10, q <= 1e-10),
        ("partly lit torque vs plain quadrature, 2^16 azimuth nodes, random states (8 x 2; "
         "quadrature error O(h^2))", qp, 1e-8, qp <= 1e-8),
        ("torque at Sun angle alpha -+ 1e-9: max |K(+) - K(-)|/|K| (200 x 2; the smooth change)",
         raw, 1e-6, raw <= 1e-6),
        ("  of which beyond the fully lit form's own change: max |K(alpha+1e-9) - "
         "K_eq47(alpha+1e-9)|/|K|", exc, 1e-10, exc <= 1e-10),
        ("  its growth exponent in (Sun angle - alpha), 1e-9 vs 1e-7 (C^1 => 3/2): |p - 1.5|",
         abs(expo - 1.5), 0.02, abs(expo - 1.5) <= 0.02),
        ("jump between the two forms at the boundary (Sun angle alpha + 1e-13): max rel",
         jump, 1e-13, jump <= 1e-13),
    ]
