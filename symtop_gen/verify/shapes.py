"""Numerical checks of the band torque and the shapes built from bands, for ``make check``.

1. generated band_face_k (derive/band_torque.py) against a direct quadrature of r x dF over the
   lit part of one face, built from the surface geometry and the momentum balance of each
   element only: Gauss-Legendre in s (the integrand is a polynomial in s), and in azimuth
   Gauss-Legendre on each lit sub-interval, whose ends are found by root-finding cos chi(gamma)
   = 0 numerically (not from the derived arc half-width).  Random bands (cones, cylinders,
   annuli, disks), faces, optics with thermal re-emission, u in [-1, 1].
2. The memo's FAME built from bands (symtop_gen.models.shape.from_spacecraft) against st.FAME's
   torque (generated shield_torque, memo eqs. 47 + 49, and generated partly_lit where the shield
   is partly lit), at random states with the top lit.
3. k continuous at every regime breakpoint of random shapes.
"""
import math

import numpy as np


def face_torque_quadrature(band, sigma, A, D, E, u, n_s=6, n_g=40):
    """k of one face (K_y / q with p = (q, 0, u)), unit pressure, by direct quadrature.

    band = (r0, z0, r1, z1); the face's normal is sigma (-dz cos g, -dz sin g, dr)/L; force per
    element P cos(chi) dS [p - A (p - 2 (p.N) N) - (2/3)(D + E) N] on the lit side."""
    q = math.sqrt(max(0.0, 1.0 - u * u))
    return face_torque_vector_quadrature(band, sigma, A, D, E, u, n_s, n_g)[1] / q if q > 0 \
        else float("nan")


def face_torque_vector_quadrature(band, sigma, A, D, E, u, n_s=6, n_g=40):
    """The whole torque (3,) of one face at p = (q, 0, u), unit pressure, by the direct
    quadrature of :func:`face_torque_quadrature` (no symmetry assumed: its x and z components
    are what the symmetry argument says vanish)."""
    from scipy.optimize import brentq
    r0, z0, r1, z1 = band
    dr, dz = r1 - r0, z1 - z0
    L = math.hypot(dr, dz)
    q = math.sqrt(max(0.0, 1.0 - u * u))
    p = np.array([q, 0.0, u])

    def normal(g):
        return sigma * np.array([-dz * math.cos(g), -dz * math.sin(g), dr]) / L

    def cos_chi(g):
        return -float(p @ normal(g))

    # lit sub-intervals of [0, 2 pi): sign changes of cos chi on a fine grid, refined by Brent
    grid = np.linspace(0.0, 2 * np.pi, 721)
    c = np.array([cos_chi(g) for g in grid])
    edges = [0.0]
    for i in range(len(grid) - 1):
        if c[i] == 0.0 and 0 < i:
            edges.append(float(grid[i]))
        elif c[i] * c[i + 1] < 0:
            edges.append(brentq(cos_chi, grid[i], grid[i + 1], xtol=1e-15, rtol=1e-15))
    edges.append(2 * np.pi)
    xs, ws = np.polynomial.legendre.leggauss(n_s)
    xg, wg = np.polynomial.legendre.leggauss(n_g)
    S = 0.5 * (xs + 1.0)
    WS = 0.5 * ws
    K = np.zeros(3)
    for g0, g1 in zip(edges[:-1], edges[1:]):
        gm = 0.5 * (g0 + g1)
        if g1 - g0 <= 0 or cos_chi(gm) <= 0:
            continue
        G = 0.5 * (g1 - g0) * xg + gm
        WG = 0.5 * (g1 - g0) * wg
        for g, wgi in zip(G, WG):
            N = normal(g)
            cc = -float(p @ N)
            if cc <= 0:
                continue
            F_dir = p - A * (p - 2 * (p @ N) * N) - (2.0 / 3.0) * (D + E) * N
            for s, wsi in zip(S, WS):
                r = r0 + s * dr
                X = np.array([r * math.cos(g), r * math.sin(g), z0 + s * dz])
                dS = r * L
                K += wsi * wgi * np.cross(X, cc * dS * F_dir)
    return K


def _random_band(rng):
    kind = rng.integers(0, 4)
    r0 = rng.uniform(0.0, 1.5)
    z0 = rng.uniform(-1.0, 1.0)
    if kind == 0:                                    # cylinder
        return (max(r0, 0.2), z0, max(r0, 0.2), z0 + rng.choice([-1, 1]) * rng.uniform(0.2, 1.5))
    if kind == 1:                                    # annulus or disk
        return (r0 if rng.uniform() < 0.5 else 0.0, z0, r0 + rng.uniform(0.2, 1.5), z0)
    return (r0, z0, rng.uniform(0.0, 2.0), z0 + rng.uniform(-1.5, 1.5))


def check_band_vs_quadrature(n=60, seed=17):
    """max relative difference of band_face_k and the direct quadrature (n random faces at
    random u, rel to max(|k|, k scale))."""
    from symtop_gen.generated import band_torque as GB
    rng = np.random.default_rng(seed)
    worst = 0.0
    for _ in range(n):
        band = _random_band(rng)
        if math.hypot(band[2] - band[0], band[3] - band[1]) < 0.1:
            continue
        sigma = float(rng.choice([-1, 1]))
        A = rng.uniform(0, 0.6)
        D = rng.uniform(0, 1 - A)
        e_l, e_o = rng.uniform(0, 1, 2)
        E = float(GB.thermal_coefficient(np.array([A, D, e_l, e_o])))
        u = float(rng.uniform(-0.999, 0.999))
        k = GB.band_face_k(u, np.array(band), np.array([sigma, A, D, E]))
        kq = face_torque_quadrature(band, sigma, A, D, E, u)
        scale = max(abs(kq), 1e-3 * max(abs(v) for v in band) ** 3)
        worst = max(worst, abs(k - kq) / scale)
    return worst


def check_packed_vs_direct(n=3000, seed=19):
    """max |packed - direct| / k scale: the runtime's per-face coefficient form (generated
    band_face_coefficients + face_regime + face_k_*) against generated band_face_k, random faces
    and u in [-1, 1] (both exact closed forms; they differ by rounding only)."""
    from symtop_gen.generated import band_torque as GB
    rng = np.random.default_rng(seed)
    worst = 0.0
    c = np.empty(GB.N_COEF)
    forms = {1.0: GB.face_k_full, 2.0: GB.face_k_partial, 3.0: GB.face_k_cylinder}
    for _ in range(n):
        band = np.array(_random_band(rng))
        if math.hypot(band[2] - band[0], band[3] - band[1]) < 0.1:
            continue
        A = rng.uniform(0, 0.6)
        face = np.array([float(rng.choice([-1, 1])), A, rng.uniform(0, 1 - A), rng.uniform(-0.5, 0.5)])
        GB.band_face_coefficients(band, face, c)
        u = float(rng.uniform(-1.0, 1.0)) if rng.uniform() < 0.9 else float(rng.choice([-1.0, 1.0]))
        reg = GB.face_regime(u, c)
        k = forms[reg](u, c) if reg in forms else 0.0
        kd = GB.band_face_k(u, band, face)
        scale = max(abs(kd), 1e-3 * float(np.max(np.abs(band))) ** 3)
        worst = max(worst, abs(k - kd) / scale)
    return worst


def check_fame_from_bands(n=200, seed=23):
    """(fully lit, partly lit): max |K_bands - K_FAME| / |K_FAME| at n random states each with
    the flat top lit; st.torque for both (st.FAME: memo eqs. 47 + 49 or the partly lit form)."""
    import symtop_gen as st
    from symtop_gen.models.partly_lit import lit_state
    from symtop_gen.models.shape import from_spacecraft
    rng = np.random.default_rng(seed)
    fame = st.FAME
    bands = from_spacecraft(fame)
    worst = {"fully_lit": 0.0, "partly_lit": 0.0}
    count = {"fully_lit": 0, "partly_lit": 0}
    while min(count.values()) < n:
        ang = rng.uniform(0.05, 3.1, 3)
        v = rng.normal(size=3)
        p = v / np.linalg.norm(v)
        pb = st.body_direction(*ang, p)
        if not -pb[2] > 1e-3:
            continue
        state = lit_state(fame, pb)
        key = "fully_lit" if state == "fully_lit" else "partly_lit"
        if count[key] >= n:
            continue
        count[key] += 1
        K0 = st.torque(fame, *ang, p, 4.56e-6)
        K1 = st.torque(bands, *ang, p, 4.56e-6)
        worst[key] = max(worst[key], float(np.linalg.norm(K1 - K0) / np.linalg.norm(K0)))
    return worst["fully_lit"], worst["partly_lit"]


def check_continuity_at_breakpoints(n=40, seed=29):
    """(value jump, slope jump) at the regime breakpoints of n random closed cones (a cone over
    a disk: no hull opening, every u valid): max |k(u_b + d) - k(u_b - d)| / max|k| at d = 1e-12
    (continuity), and the one-sided slopes' difference over d = 1e-7 relative to max|k'|
    (C^1: it shrinks as d^(1/2), derive/band_torque.py)."""
    from symtop_gen.models.shape import AxisymmetricSpacecraft, Band, Shape, k_of_u
    rng = np.random.default_rng(seed)
    jump = slope = 0.0
    for _ in range(n):
        r1 = rng.uniform(0.5, 2.0)
        zt = rng.uniform(0.1, 1.0)
        zb = zt - rng.uniform(0.1, 2.0)
        shape = Shape([Band((0.0, zt), (r1, zb), specular=rng.uniform(0, 0.5),
                            diffuse=rng.uniform(0, 0.4)),
                       Band((0.0, zb), (r1, zb), diffuse=rng.uniform(0, 0.5))])
        sc = AxisymmetricSpacecraft(shape, I_xy=100.0, I_z=120.0)
        q = sc.k_params()
        us = np.linspace(-1, 1, 2001)
        ks = np.array([k_of_u(x, q) for x in us])
        scale, dscale = np.max(np.abs(ks)), np.max(np.abs(np.diff(ks) / np.diff(us)))
        for ub in sc.breakpoints()[1:-1]:
            if abs(ub) < 1e-6:
                continue                       # the disk's cusp at u = 0 is not C^1
            d = 1e-12
            jump = max(jump, abs(k_of_u(ub + d, q) - k_of_u(ub - d, q)) / scale)
            d = 1e-7
            k0 = k_of_u(ub, q)
            s_hi = (k_of_u(ub + d, q) - k0) / d
            s_lo = (k0 - k_of_u(ub - d, q)) / d
            slope = max(slope, abs(s_hi - s_lo) / dscale)
    return jump, slope


def check_table_taylor(days=30.0):
    """The Taylor method on a piece of a shadow table (generated/taylor_table.py, cell to cell)
    against the exact motion: the spinner preset at a 60 deg Sun angle under a fixed Sun along
    -Z (FAME's spin, 1 AU), tol 1e-15, 31 samples over ``days``: max |d phi|, |d theta| and
    |d psi|, rad."""
    import symtop_gen as st
    from symtop_gen.generated.constants import RADIATION_PRESSURE_1AU as P
    from symtop_gen.models.shape_presets import spinner_with_flared_shield
    sc = spinner_with_flared_shield()
    y0 = [0.0, math.radians(60.0), 0.0, 0.0, 0.0, 2 * math.pi / st.FAME_SPIN_PERIOD]
    p_hat = np.array([0.0, 0.0, -1.0])
    te = np.linspace(0.0, days * 86400.0, 31)
    r = st.simulate(sc, y0, te[-1], p_hat, P, t_eval=te, propagator=st.Taylor(tol=1e-15))
    if r.status != 0:
        return (math.inf,) * 3
    e = np.max(np.abs(r.y[:3] - st.exact_motion(sc, y0, p_hat, P).state(te)[:3]), axis=1)
    return tuple(float(x) for x in e)


def numeric_checks():
    qd = check_band_vs_quadrature()
    pk = check_packed_vs_direct()
    fl, pl = check_fame_from_bands()
    jump, slope = check_continuity_at_breakpoints()
    tt = check_table_taylor()
    return [
        ("band k (generated band_face_k) vs direct quadrature over the lit arc, 60 random "
         "faces/optics/u, max rel", qd, 1e-12, qd <= 1e-12),
        ("per-face coefficient form (the runtime's) vs band_face_k, 3000 random faces and u, "
         "max rel", pk, 1e-12, pk <= 1e-12),
        ("FAME from bands vs st.FAME torque, fully lit (200 random states), max rel", fl, 1e-13,
         fl <= 1e-13),
        ("FAME from bands vs st.FAME torque, partly lit (200 random states, top lit), max rel",
         pl, 1e-13, pl <= 1e-13),
        ("shape k continuous at the cones' regime breakpoints (40 closed cones, u_b +- 1e-12), "
         "max jump / max |k|", jump, 1e-10, jump <= 1e-10),
        ("  and C^1 there: one-sided slopes over 1e-7: max |s+ - s-| / max |k'| (a kink would "
         "give O(1))", slope, 1e-2, slope <= 1e-2),
        ("Taylor on the shadow table (spinner at 60 deg, 30 d, tol 1e-15) vs its exact motion: "
         "max |d theta|, rad", tt[1], 1e-12, tt[1] <= 1e-12),
        ("  and max |d psi|, rad", tt[2], 5e-11, tt[2] <= 5e-11),
    ]


# ----------------------------------------------------------------------- one shape's checks
def shape_checks(sc, n=16, seed=31, run_days=0.25):
    """The checks of one AxisymmetricSpacecraft (``symtop check --spacecraft``): a list of
    (check, measured, tolerance, ok).

    1. k(u) (the closed forms, packed per piece) against the direct quadrature of every exposed
       face (face_torque_vector_quadrature) at n random u in u_range, max relative to max |k|;
    2. the quadrature torque along z_hat x p: its x and z components (p = (q, 0, u)) relative
       to |K|; and st.torque at n random states: K . z_hat and the angle to z_hat x p_body;
    3. k continuous at every interior breakpoint: |k(b + d) - k(b - d)| / max |k|, d = 1e-12;
    4. the energy T + V(u) along a st.simulate run (DOP853 1e-12 / 1e-14, run_days days, 1-h
       spin, 200 (else 20, 2) times the 1 AU radiation pressure along -Z so that V swings well
       above the round-off of T and the nutation stays in range, the Sun angle mid-range, the
       axis at rest): its
       largest change over 201 samples relative to the swing of V(u) along the run."""
    import symtop_gen as st
    from symtop_gen.generated.constants import RADIATION_PRESSURE_1AU
    from symtop_gen.models.shape import AxisymmetricSpacecraft
    if not isinstance(sc, AxisymmetricSpacecraft):
        raise ValueError(f"sc must be a symtop_gen.AxisymmetricSpacecraft, got {type(sc).__name__}")
    rng = np.random.default_rng(seed)
    rows = _table_rows(sc, n, rng)
    if sc.closed_form_range is None:          # no closed-form range: the table alone
        return rows + _energy_rows(sc, sc.u_range, run_days)
    lo, hi = sc.closed_form_range
    us = rng.uniform(max(lo, -0.999), min(hi, 0.999), n)
    scale = float(np.max(np.abs(sc.k(np.linspace(lo, hi, 401), 1.0))))
    scale = scale if scale > 0 else 1.0
    worst = axial = 0.0
    for u in us:
        K = np.zeros(3)
        for i, sigma in sc.shape.exposed:
            b = sc.shape.bands[i]
            f = b.face(sigma)
            K += face_torque_vector_quadrature(tuple(b.segment), sigma, f[1], f[2], f[3], u)
        q = math.sqrt(1.0 - u * u)
        worst = max(worst, abs(sc.k(u, 1.0) - K[1] / q) / scale)
        axial = max(axial, max(abs(K[0]), abs(K[2])) / max(float(np.linalg.norm(K)), scale * q))
    rows.append(("k(u) closed form vs direct quadrature of every exposed face, "
                 f"{n} random u, max |diff| / max|k|", worst, 1e-11, worst <= 1e-11))
    rows.append(("direct quadrature: torque components off z_hat x p (x, z at p = (q, 0, u)) "
                 "/ |K|", axial, 1e-12, axial <= 1e-12))
    kz = ang = 0.0
    for _ in range(n):
        v = rng.normal(size=3)
        p = v / np.linalg.norm(v)
        ang3 = rng.uniform(0.05, 3.09, 3)
        pb = st.body_direction(*ang3, p)
        if not lo <= pb[2] <= hi or abs(pb[2]) > 0.999:
            continue
        K = st.torque(sc, *ang3, p, 1.0)
        d = np.cross([0.0, 0.0, 1.0], pb)
        nK = float(np.linalg.norm(K))
        if nK == 0.0:
            continue
        kz = max(kz, abs(K[2]) / nK)
        ang = max(ang, float(np.linalg.norm(np.cross(K, d))) / (nK * float(np.linalg.norm(d))))
    rows.append(("st.torque: axial component K . z_hat / |K| at random states", kz, 1e-15,
                 kz <= 1e-15))
    rows.append(("st.torque: sine of the angle between K and z_hat x p_body", ang, 1e-14,
                 ang <= 1e-14))
    jump = 0.0
    bps = sc._closed_form_breakpoints()
    for b in bps[1:-1]:
        d = 1e-12
        jump = max(jump, abs(sc.k(min(b + d, hi), 1.0) - sc.k(max(b - d, lo), 1.0)) / scale)
    nb = len(bps) - 2
    rows.append((f"k continuous at the {nb} interior breakpoint(s): max |k(b+d) - k(b-d)| / "
                 "max|k|, d = 1e-12", jump, 1e-9, jump <= 1e-9))
    return rows + _energy_rows(sc, (lo, hi), run_days)


def _table_rows(sc, n, rng):
    """The shadow table's checks (none without one): against the direct integral of
    models.shadow at n random u of its pieces and 1e-9 of a piece's width from each end, and
    continuity at the pieces' ends; both relative to max|k|."""
    from symtop_gen.models import shadow as SH
    tab = sc.shadow_table()
    if tab is None:
        return []
    pieces = tab["pieces"]
    us = [a + (b - a) * x for a, b, _ in pieces for x in (1e-9, 1 - 1e-9)]
    us += list(rng.uniform(-1.0, 1.0, n))
    lo, hi = sc.closed_form_range or (2.0, 2.0)
    us = np.array([u for u in us if not lo <= u <= hi])
    us = np.clip(us, -1.0 + 1e-12, 1.0 - 1e-12)
    err = float(np.max(np.abs(sc.k(us, 1.0) - SH.k_direct(sc.shape, us)))) / tab["kmax"]
    jump = 0.0
    for (_, b0, c0), (a1, _, c1) in zip(pieces[:-1], pieces[1:]):
        if b0 == a1:
            jump = max(jump, abs(np.polynomial.chebyshev.chebval(1.0, c0)
                                 - np.polynomial.chebyshev.chebval(-1.0, c1)))
    jump /= tab["kmax"]
    return [(f"shadow table ({len(pieces)} Chebyshev pieces) vs the direct integral with ray "
             f"tests, {us.size} u (random, and next to each singular point), max |diff| / "
             "max|k|", err, 1e-9, err <= 1e-9),
            ("shadow table continuous at its pieces' ends: max |jump| / max|k|", jump, 1e-10,
             jump <= 1e-10)]


def _energy_rows(sc, span, run_days):
    import symtop_gen as st
    from symtop_gen.generated import invariants as GI
    from symtop_gen.generated.constants import RADIATION_PRESSURE_1AU
    lo, hi = span
    rows = []
    u_mid = 0.5 * (max(lo, -0.99) + min(hi, 0.99))
    y0 = [0.0, math.acos(-u_mid), 0.0, 0.0, 0.0, 2 * math.pi / 3600.0]
    p_hat = np.array([0.0, 0.0, -1.0])
    # a pressure whose V swings well above the round-off of T: 200 times 1 AU's, less where
    # that nutation leaves the shape's range
    for boost in (200.0, 20.0, 2.0):
        P = boost * RADIATION_PRESSURE_1AU
        r = st.simulate(sc, y0, run_days * 86400.0, p_hat, P,
                        propagator=st.DOP853(1e-12, 1e-14),
                        t_eval=np.linspace(0.0, run_days * 86400.0, 201))
        if r.status == 0:
            break
    if r.status != 0:
        e = math.inf
    else:
        inv = np.empty(6)
        E, V = [], []
        for y in r.y.T:
            GI.invariants(np.ascontiguousarray(y), sc.inertia, inv)
            v = sc.potential(min(max(st.body_direction(y[0], y[1], y[2], p_hat)[2],
                                     sc.u_range[0]), sc.u_range[1]), P)
            E.append(inv[1] + v)
            V.append(v)
        swing = max(V) - min(V)
        e = float(np.max(np.abs(np.array(E) - E[0])) / swing) if swing > 0 else math.inf
    rows.append((f"energy T + V(u) along a {run_days:g}-day run (Sun angle "
                 f"{math.degrees(math.acos(-u_mid)):.4g} deg, 1-h spin, {boost:g}x the 1 AU pressure, "
                 "DOP853 1e-12): "
                 "max |E - E0| / the swing of V", e, 1e-6, e <= 1e-6))
    return rows


def shape_checks_markdown(sc, rows, source=""):
    """The report of shape_checks as Markdown lines."""
    c = sc.closed_form_range
    where = ("no closed-form range" if c is None else
             f"closed forms on u in [{c[0]:.12g}, {c[1]:.12g}] (Sun angle "
             f"{math.degrees(math.acos(-c[0])):.6g}-{math.degrees(math.acos(-c[1])):.6g} deg)")
    tab = sc.shadow_table()
    if tab is not None:
        where += (f", the shadow table ({len(tab['pieces'])} pieces, {len(tab['points'])} "
                  "singular points) elsewhere")
    L = [f"# Checks of the shape {source}".rstrip(), "",
         f"{len(sc.shape)} band(s), {len(sc.shape.exposed)} exposed face(s), {where}.", "",
         "| check | measured | tolerance | |", "|---|---:|---:|---|"]
    for name, v, tol, ok in rows:
        L.append(f"| {name} | {v:.2e} | {tol:.0e} | {'ok' if ok else 'FAILED'} |")
    L += ["", "all checks pass" if all(r[3] for r in rows) else "SOME CHECKS FAILED", ""]
    return L
