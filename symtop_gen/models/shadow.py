"""Exact self-shadowing of a shape of bands: the direct integral of k(u) at any Sun direction.

The direct integral (:func:`k_direct`).  Rotate p_hat_body about z to p = (q, 0, u),
q = sqrt(1 - u^2).  A point of band i, X(s, g) = (r cos g, r sin g, z) with r = r0 + s dr,
z = z0 + s dz, on face sigma (unit normal N = sigma (-dz cos g, -dz sin g, dr)/L), is lit if
cos chi = -p . N > 0 and *unshadowed* if its ray toward the Sun, X - t p for t > 0, meets no band
(another one, or band i itself elsewhere: the inside of a cylinder or cone, a concave profile).
The ray against band j:

* a cone or cylinder r = a + b z (b = dr_j/dz_j) on z in [z_lo, z_hi]: (r cos g - t q)^2 +
  r^2 sin^2 g = (c0 - b u t)^2, c0 = a + b z, the quadratic A t^2 - 2 B t + C = 0 with
  A = q^2 - b^2 u^2, B = q r cos g - c0 b u, C = r^2 - c0^2; a hit is a root t > 0 whose point
  z - t u lies in [z_lo, z_hi];
* an annulus z = z_j: t = (z - z_j)/u > 0 and rho^2 = r^2 - 2 t q r cos g + t^2 q^2 in
  [r_min^2, r_max^2].

Along a ring (s fixed) whether a ray hits band j changes only where a hit point reaches an end
circle (z_E, R_E) of band j (t = (z - z_E)/u, rho^2 = R_E^2: cos g = (r^2 + t^2 q^2 - R_E^2) /
(2 t q r)), where the ray is tangent to band j (B^2 = A C: q r cos g = c0 b u +- sqrt(A C)) or
where a root passes t = 0 (B = 0, the band's own cone), and the lit arc ends at the terminator
cos chi = 0.  All are closed forms in cos g: they are sorted on [0, pi] (the mirror g -> -g gives
the same K_y), each sub-arc's midpoint is ray-tested, and the torque's y component is integrated
over the lit unshadowed sub-arcs exactly: along a ring it is a cosine polynomial of degree 4 in g
(cos chi, N and X are of degree 1), whose coefficients come from 16 samples, and
int cos(k g) dg = sin(k g)/k; its part that does not vanish with q, a multiple of cos g, is
integrated apart (next to the axis K_y is O(q) while the integrand is O(1)).

Across the rings.  The ring integral G(s) is smooth in s except where the arc structure
changes: where two events coincide in cos g, an event reaches g = 0 or pi, or an event begins
or ends (a hit point's height passes a vertex; a band's tangent rays are born, A C = 0).  Those
s are found first (:func:`face_breakpoints`): every event is a closed form in s, so each pair's
difference is sampled on each stretch of s between the begin / end points and its roots are
bracketed -- by a sign change, or, where two roots lie close together (a patch of light or
shade born inside a band), by a local extremum of the difference that a golden-section search
takes across zero -- and bisected to round-off.  G is then integrated over the pieces between
them by one globally adaptive Gauss-Kronrod (7/15 points) per face, to an absolute tolerance
of QUAD_TOL scale^3 q on its K_y (scale: the shape's size): each piece starts as one interval,
and the interval of largest error estimate, whichever piece holds it, is bisected.  (Sharing
the tolerance between the pieces by length instead asked a piece 1e-9 wide for 1e-9 of it,
below its round-off, and spent MAX_INTERVALS on it: 30x the cost next to singular points.)
Without the split the quadrature missed a narrow lit part until it reached a node, and k(u)
jumped (tests/test_shadowing.py).  :func:`ring_signature` names a ring's arc structure (which
events bound its lit runs), for the checks of that split. k = K_y / q (unit pressure; K = P k
(z_hat x p_hat_body)). The surface force is the bands' (derive/band_torque.py): specular A,
Lambertian diffuse D, thermal re-emission E, f = cos chi [(1 - A) p - (2 A cos chi + (2/3)(D +
E)) N] per unit area.

What it is for. The direct integral costs milliseconds per u (3-6 ms for the spinner preset,
half of it face_breakpoints; up to ~60 ms within 1e-6 of the axis), so it is the reference for
checks and design studies at shadowed Sun angles and what the shadow table is built from
(models.shadow_table), not a right-hand side.  On the shape's closed-form range, where no light
enters the hull, it equals the closed forms to round-off (tests/test_shadowing.py).
"""
import math

import numba
import numpy as np


#: absolute tolerance of each face's s-quadrature, in units of scale^3
QUAD_TOL = 2e-15
#: a ray's hit at t <= EPS_T scale is the point's own: 1e-11 lit a strip that wide next to
#: every joint of two bands (the inside of the spinner's closed body got 3.4e-12 of k next
#: to grazing, and the Gaia-like shield's k was noisy by 1e-12 next to u = 0)
EPS_T = 1e-13
#: most bisections of one face's s-quadrature (shared by all its pieces)
MAX_INTERVALS = 600

_M = 16
_GM = 2.0 * np.pi * np.arange(_M) / _M

# Gauss-Kronrod 7/15 nodes and weights on [-1, 1]
_XK = np.array([0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                0.207784955007898467600689403773245, 0.0])
_WK = np.array([0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                0.204432940075298892414161999234649, 0.209482141084727828012999174891714])
_WG = np.array([0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                0.381830050505118944950369775488975, 0.417959183673469387755102040816327])


@numba.njit(cache=True, error_model='numpy')
def _hits(x, y, z, u, q, bands, scale, own):
    """Does the ray (x, y, z) - t (q, 0, u), t > 0, from a point of band ``own`` meet a band?
    Against band ``own`` itself the roots are t = 0 (the point) and t = 2 B / A exactly (C = 0
    on the band), not C computed: next to grazing, where the ray runs nearly along the band's
    generator, the round-off of a computed C put a root at t ~ eps and shaded lit points (k was
    wrong by up to 5e-10 of max|k|)."""
    eps = EPS_T * scale
    for j in range(bands.shape[0]):
        r0, z0, r1, z1 = bands[j, 0], bands[j, 1], bands[j, 2], bands[j, 3]
        dzj = z1 - z0
        if dzj == 0.0:
            if u == 0.0:
                continue
            t = (z - z0) / u
            if t <= eps:
                continue
            xx = x - t * q
            rho2 = xx * xx + y * y
            lo, hi = min(r0, r1), max(r0, r1)
            if lo * lo <= rho2 <= hi * hi:
                return True
            continue
        b = (r1 - r0) / dzj
        a = r0 - b * z0
        c0 = a + b * z
        A = q * q - b * b * u * u
        B = q * x - c0 * b * u
        C = 0.0 if j == own else x * x + y * y - c0 * c0
        zlo, zhi = min(z0, z1), max(z0, z1)
        if abs(A) < 1e-15:
            if B == 0.0:
                continue
            ts = (C / (2.0 * B), -1.0)
        else:
            disc = B * B - A * C
            if disc < 0.0:
                continue
            sq = math.sqrt(disc)
            # the stable pair of roots of A t^2 - 2 B t + C = 0
            if B >= 0.0:
                t1 = (B + sq) / A
            else:
                t1 = (B - sq) / A
            t2 = C / (A * t1) if t1 != 0.0 else 0.0
            ts = (t1, t2)
        for t in ts:
            if t > eps:
                zt = z - t * u
                if zlo - 1e-14 * scale <= zt <= zhi + 1e-14 * scale:
                    return True
    return False


@numba.njit(cache=True, error_model='numpy')
def _ring(s, i, sigma, optics, u, q, bands, scale, cand):
    """int over the lit unshadowed arcs of ring s of face sigma of band i of dK_y/ds (the
    mirror half g in [-pi, 0] included)."""
    r0, z0, r1, z1 = bands[i, 0], bands[i, 1], bands[i, 2], bands[i, 3]
    dr, dz = r1 - r0, z1 - z0
    L = math.sqrt(dr * dr + dz * dz)
    r = r0 + s * dr
    z = z0 + s * dz
    if r <= 0.0:
        return 0.0
    A_s, D, E = optics[0], optics[1], optics[2]
    w = (2.0 / 3.0) * (D + E)
    al = sigma * dz * q / L          # cos chi = al cos g + be
    be = -sigma * dr * u / L
    nu = -sigma * dz / L             # N_x = nu cos g, N_z = mu
    mu = sigma * dr / L
    # candidates in cos g
    nc = 0
    if al != 0.0:
        cand[nc] = -be / al
        nc += 1
    for j in range(bands.shape[0]):
        rj0, zj0, rj1, zj1 = bands[j, 0], bands[j, 1], bands[j, 2], bands[j, 3]
        if u != 0.0 and q * r != 0.0:
            for e in range(2):
                zE = zj0 if e == 0 else zj1
                RE = rj0 if e == 0 else rj1
                t = (z - zE) / u
                if t > 0.0 and RE > 0.0:       # a circle of radius 0 bounds nothing
                    cand[nc] = (r * r + t * t * q * q - RE * RE) / (2.0 * t * q * r)
                    nc += 1
        dzj = zj1 - zj0
        if dzj != 0.0 and q * r != 0.0:
            b = (rj1 - rj0) / dzj
            a = rj0 - b * zj0
            c0 = a + b * z
            A = q * q - b * b * u * u
            C = r * r - c0 * c0
            cand[nc] = c0 * b * u / (q * r)
            nc += 1
            if A * C >= 0.0:
                sq = math.sqrt(A * C)
                cand[nc] = (c0 * b * u + sq) / (q * r)
                cand[nc + 1] = (c0 * b * u - sq) / (q * r)
                nc += 2
    # to angles in [0, pi], sorted, with the ends
    gs = np.empty(nc + 2)
    m = 0
    gs[m] = 0.0
    m += 1
    for k in range(nc):
        c = cand[k]
        if -1.0 < c < 1.0:
            gs[m] = math.acos(c)
            m += 1
    gs[m] = math.pi
    m += 1
    g = np.sort(gs[:m])
    # the ring integrand f(g) = r L (z F_x - r cos g F_z) = c1 cos g + f_q(g): with
    # h(c) = c (2 A c + w), c1 = r L (h(be) (r mu - z nu) - r (1 - A) u be) is its part at
    # al = 0 and f_q = r L (z (1 - A) q cc + al cos^2 g ((2 A (cc + be) + w) (r mu - z nu)
    # - r (1 - A) u)) the rest, O(q).  Next to the axis f is O(1) but K_y is O(q): kept
    # apart, with sin(0) and sin(pi) exactly 0, c1's rounding does not enter K_y (summed
    # whole, it left eps/q of noise in k, 3e-12 of max|k| at q = 5e-5)
    hb = be * (2.0 * A_s * be + w)
    rz = r * mu - z * nu
    c1 = r * L * (hb * rz - r * (1.0 - A_s) * u * be)
    coef = np.zeros(5)
    for k in range(_M):
        cg = math.cos(2.0 * math.pi * k / _M)
        cc = al * cg + be
        f = r * L * (z * (1.0 - A_s) * q * cc
                     + al * cg * cg * ((2.0 * A_s * (cc + be) + w) * rz - r * (1.0 - A_s) * u))
        for n in range(5):
            coef[n] += f * math.cos(2.0 * math.pi * k * n / _M)
    coef[0] /= _M
    for n in range(1, 5):
        coef[n] *= 2.0 / _M
    tot = 0.0
    for k in range(m - 1):
        ga, gb = g[k], g[k + 1]
        if gb - ga <= 1e-15:
            continue
        gm = 0.5 * (ga + gb)
        cg = math.cos(gm)
        if al * cg + be <= 0.0:
            continue
        sg = math.sin(gm)
        if _hits(r * cg, r * sg, z, u, q, bands, scale, i):
            continue
        part = coef[0] * (gb - ga)
        for n in range(1, 5):
            part += coef[n] * (math.sin(n * gb) - math.sin(n * ga)) / n
        sb = 0.0 if gb >= math.pi else math.sin(gb)
        sa = 0.0 if ga <= 0.0 else math.sin(ga)
        tot += part + c1 * (sb - sa)
    return 2.0 * tot


@numba.njit(cache=True, error_model='numpy')
def _gk(a, b, i, sigma, optics, u, q, bands, scale, cand):
    c, h = 0.5 * (a + b), 0.5 * (b - a)
    fc = _ring(c, i, sigma, optics, u, q, bands, scale, cand)
    rk = _WK[7] * fc
    rg = _WG[3] * fc
    for j in range(7):
        f1 = _ring(c - h * _XK[j], i, sigma, optics, u, q, bands, scale, cand)
        f2 = _ring(c + h * _XK[j], i, sigma, optics, u, q, bands, scale, cand)
        rk += _WK[j] * (f1 + f2)
        if j % 2 == 1:
            rg += _WG[j // 2] * (f1 + f2)
    return rk * h, abs(rk - rg) * h


def vertex_ids(bands):
    """(n, 2) int64: the index of each band end among the shape's distinct vertices."""
    verts = []
    ids = np.empty((bands.shape[0], 2), dtype=np.int64)
    for j in range(bands.shape[0]):
        for e in range(2):
            p = (float(bands[j, 2 * e]), float(bands[j, 2 * e + 1]))
            for k, v in enumerate(verts):
                if abs(v[0] - p[0]) + abs(v[1] - p[1]) <= 1e-12 * (1.0 + abs(p[0]) + abs(p[1])):
                    ids[j, e] = k
                    break
            else:
                verts.append(p)
                ids[j, e] = len(verts) - 1
    return ids


@numba.njit(cache=True, error_model='numpy')
def ring_signature(s, i, sigma, u, bands, vids, scale):
    """The signature of ring s of face sigma of band i at u: a 64-bit hash
    of the identities of the events bounding its maximal lit, unshadowed runs in g in [0, pi].
    Event identities: 1 g = 0, 2 g = pi, 3 the terminator, 10 + v an end circle at vertex v,
    1000 + 4 j (+1) the rays tangent to band j (+ and - roots).  The band's own tangent and
    t = 0 events coincide with its terminator and are left out.  0 for a ring of radius 0."""
    q = math.sqrt(max(0.0, 1.0 - u * u))
    r0, z0, r1, z1 = bands[i, 0], bands[i, 1], bands[i, 2], bands[i, 3]
    dr, dz = r1 - r0, z1 - z0
    L = math.sqrt(dr * dr + dz * dz)
    r = r0 + s * dr
    z = z0 + s * dz
    if r <= 0.0:
        return np.int64(0)
    al = sigma * dz * q / L
    be = -sigma * dr * u / L
    n = bands.shape[0]
    cval = np.empty(2 + 4 * n + 2)
    cid = np.empty(2 + 4 * n + 2, dtype=np.int64)
    nc = 0
    cval[nc] = 0.0
    cid[nc] = 1
    nc += 1
    cval[nc] = math.pi
    cid[nc] = 2
    nc += 1
    if al != 0.0:
        c = -be / al
        if -1.0 < c < 1.0:
            cval[nc] = math.acos(c)
            cid[nc] = 3
            nc += 1
    for j in range(n):
        rj0, zj0, rj1, zj1 = bands[j, 0], bands[j, 1], bands[j, 2], bands[j, 3]
        if u != 0.0 and q * r != 0.0:
            for e in range(2):
                zE = zj0 if e == 0 else zj1
                RE = rj0 if e == 0 else rj1
                t = (z - zE) / u
                if t > 0.0 and RE > 0.0:
                    c = (r * r + t * t * q * q - RE * RE) / (2.0 * t * q * r)
                    if -1.0 < c < 1.0:
                        vid = 10 + vids[j, e]
                        dup = False
                        for k in range(nc):
                            if cid[k] == vid:
                                dup = True
                        if not dup:
                            cval[nc] = math.acos(c)
                            cid[nc] = vid
                            nc += 1
        dzj = zj1 - zj0
        if j != i and dzj != 0.0 and q * r != 0.0:
            b = (rj1 - rj0) / dzj
            a = rj0 - b * zj0
            c0 = a + b * z
            A = q * q - b * b * u * u
            C = r * r - c0 * c0
            if A * C >= 0.0:
                sq = math.sqrt(A * C)
                for e in range(2):
                    c = (c0 * b * u + (sq if e == 0 else -sq)) / (q * r)
                    if -1.0 < c < 1.0:
                        cval[nc] = math.acos(c)
                        cid[nc] = 1000 + 4 * j + e
                        nc += 1
    order = np.argsort(cval[:nc])
    h = np.int64(1469598103934665603)
    prime = np.int64(1099511628211)
    lit_prev = False
    start = np.int64(0)
    for k in range(nc - 1):
        ga = cval[order[k]]
        gb = cval[order[k + 1]]
        if gb - ga <= 1e-15:
            continue
        gm = 0.5 * (ga + gb)
        cg = math.cos(gm)
        lit = al * cg + be > 0.0 and not _hits(r * cg, r * math.sin(gm), z, u, q, bands, scale,
                                                i)
        if lit and not lit_prev:
            start = cid[order[k]]
        if lit_prev and not lit:
            h = (h ^ start) * prime
            h = (h ^ cid[order[k]]) * prime
        lit_prev = lit
    if lit_prev:
        h = (h ^ start) * prime
        h = (h ^ np.int64(2)) * prime
    return h


#: samples per sub-interval of s on which each pair of events is searched for coincidences
PAIR_SAMPLES = 16


@numba.njit(cache=True, error_model='numpy')
def _vertices(bands):
    """The distinct band ends (z, R), (m, 2)."""
    out = np.empty((2 * bands.shape[0], 2))
    m = 0
    for j in range(bands.shape[0]):
        for e in range(2):
            R, z = bands[j, 2 * e], bands[j, 2 * e + 1]
            new = True
            for k in range(m):
                if abs(out[k, 0] - z) + abs(out[k, 1] - R) <= 1e-12 * (1.0 + abs(z) + abs(R)):
                    new = False
            if new:
                out[m, 0], out[m, 1] = z, R
                m += 1
    return out[:m]


@numba.njit(cache=True, error_model='numpy')
def _event(kind, j, s, i, sigma, u, q, bands, verts):
    """cos g of one event of ring s of face sigma of band i (_ring's candidates), or NaN where
    it does not exist: kind 0 the terminator, 1 the end circle at vertex j, 2 / 3 the + / - ray
    tangent to band j, 4 the t = 0 crossing of band j's roots, 5 / 6 the ends g = 0 / pi; and
    two heights that are not in cos g: 7 / 8 the + / - tangent point's above band j's lower end,
    9 / 10 above its upper end (where a tangent ray starts or stops touching the band itself,
    which changes the arc structure without two cos g events crossing), 11 the 0 they are
    compared with."""
    r0, z0, r1, z1 = bands[i, 0], bands[i, 1], bands[i, 2], bands[i, 3]
    dr, dz = r1 - r0, z1 - z0
    L = math.sqrt(dr * dr + dz * dz)
    r = r0 + s * dr
    z = z0 + s * dz
    if kind == 5:
        return 1.0
    if kind == 6:
        return -1.0
    if kind == 11:
        return 0.0
    if kind == 0:
        al = sigma * dz * q / L
        if al == 0.0:
            return math.nan
        return (sigma * dr * u / L) / al
    if r <= 0.0 or q == 0.0:
        return math.nan
    if kind == 1:
        if u == 0.0:
            return math.nan
        t = (z - verts[j, 0]) / u
        if not t > 0.0:
            return math.nan
        RE = verts[j, 1]
        if not RE > 0.0:
            return math.nan
        return (r * r + t * t * q * q - RE * RE) / (2.0 * t * q * r)
    rj0, zj0, rj1, zj1 = bands[j, 0], bands[j, 1], bands[j, 2], bands[j, 3]
    dzj = zj1 - zj0
    if dzj == 0.0:
        return math.nan
    b = (rj1 - rj0) / dzj
    c0 = rj0 - b * zj0 + b * z
    if kind == 4:
        return c0 * b * u / (q * r)
    A = q * q - b * b * u * u
    C = r * r - c0 * c0
    if A * C < 0.0:
        return math.nan
    sq = math.sqrt(A * C)
    if kind >= 7:
        # the height of the tangent point of the + (7, 9) / - (8, 10) ray above band j's lower
        # (7, 8) / upper (9, 10) end: the double root t = B / A = +-sqrt(A C) / A of the ray
        # against band j's cone, at z - t u
        if A == 0.0:
            return math.nan
        t = (sq if kind == 7 or kind == 9 else -sq) / A
        zt = z - t * u
        return zt - (min(zj0, zj1) if kind <= 8 else max(zj0, zj1))
    return (c0 * b * u + (sq if kind == 2 else -sq)) / (q * r)


@numba.njit(cache=True, error_model='numpy')
def _pair_f(ka, ja, kb, jb, s, i, sigma, u, q, bands, verts):
    return (_event(ka, ja, s, i, sigma, u, q, bands, verts)
            - _event(kb, jb, s, i, sigma, u, q, bands, verts))


@numba.njit(cache=True, error_model='numpy')
def _root(ka, ja, kb, jb, a, b, fa, i, sigma, u, q, bands, verts):
    for _ in range(100):
        m = 0.5 * (a + b)
        if not (a < m < b):
            break
        fm = _pair_f(ka, ja, kb, jb, m, i, sigma, u, q, bands, verts)
        if (fm > 0.0) == (fa > 0.0):
            a, fa = m, fm
        else:
            b = m
    return 0.5 * (a + b)


@numba.njit(cache=True, error_model='numpy')
def face_breakpoints(i, sigma, u, q, bands, verts):
    """Every s in (0, 1) where the arc structure of the rings of face sigma of band i may
    change at u: where two of its events (_event) coincide, an event reaches g = 0 or pi, or an
    event begins or ends (a hit point's height passes a vertex, t -> 0; a band's tangent rays
    are born, A C = 0).  A superset (coincidences that change nothing are included; the
    integral only splits there).  The events are closed forms in s; each pair's difference is
    sampled at PAIR_SAMPLES + 1 points of every sub-interval between the begin / end points,
    and a root is bracketed by a sign change or, for two roots close together, by a local
    extremum of the difference that crosses zero (golden-section search); then bisected to
    round-off.  Sorted, with 0 and 1."""
    n = bands.shape[0]
    r0, z0, r1, z1 = bands[i, 0], bands[i, 1], bands[i, 2], bands[i, 3]
    dr, dz = r1 - r0, z1 - z0
    # the events of this face (kind, index)
    nv = verts.shape[0]
    kinds = np.empty(4 + nv + 7 * n, dtype=np.int64)
    idx = np.empty(4 + nv + 7 * n, dtype=np.int64)
    ne = 0
    for k in (0, 5, 6):
        kinds[ne], idx[ne] = k, 0
        ne += 1
    for v in range(nv):
        if verts[v, 1] > 0.0:            # an end circle on the axis bounds no ray's hit
            kinds[ne], idx[ne] = 1, v
            ne += 1
    for j in range(n):
        if j == i or bands[j, 3] == bands[j, 1]:
            continue                  # the band's own tangents and t = 0 are its terminator
        for k in (2, 3, 4, 7, 8, 9, 10):
            kinds[ne], idx[ne] = k, j
            ne += 1
    kinds[ne], idx[ne] = 11, 0          # 0: the roots of the tangent points' heights
    ne += 1
    # where events begin or end: z(s) at a vertex height; r(s) = +-c0_j(s) (A C = 0)
    st = [0.0, 1.0]
    if dz != 0.0:
        for v in range(nv):
            sv = (verts[v, 0] - z0) / dz
            if 0.0 < sv < 1.0:
                st.append(sv)
    for j in range(n):
        rj0, zj0, rj1, zj1 = bands[j, 0], bands[j, 1], bands[j, 2], bands[j, 3]
        if j == i or zj1 == zj0:
            continue
        b = (rj1 - rj0) / (zj1 - zj0)
        a = rj0 - b * zj0
        for sg in (1.0, -1.0):
            den = dr - sg * b * dz
            if den != 0.0:
                sv = (sg * (a + b * z0) - r0) / den
                if 0.0 < sv < 1.0:
                    st.append(sv)
    st.sort()
    out = [0.0, 1.0]
    M = PAIR_SAMPLES
    fs = np.empty(M + 1)
    ss = np.empty(M + 1)
    ev = np.empty((ne, M + 1))
    gr = 0.5 * (math.sqrt(5.0) - 1.0)
    for w in range(len(st) - 1):
        sa, sb = st[w], st[w + 1]
        if sb - sa <= 1e-14:
            continue
        out.append(sa)
        for k in range(M + 1):
            x = sa + (sb - sa) * k / M
            if k == 0:
                x = sa + 1e-13 * (sb - sa)
            elif k == M:
                x = sb - 1e-13 * (sb - sa)
            ss[k] = x
        # every event at every sample once; a pair's difference is then a subtraction
        exists = np.zeros(ne, dtype=np.bool_)
        for e in range(ne):
            for k in range(M + 1):
                ev[e, k] = _event(kinds[e], idx[e], ss[k], i, sigma, u, q, bands, verts)
                if math.isfinite(ev[e, k]):
                    exists[e] = True        # an event that exists somewhere on the stretch
        for pa in range(ne):
            if not exists[pa]:
                continue
            for pb in range(pa + 1, ne):
                ka, ja, kb, jb = kinds[pa], idx[pa], kinds[pb], idx[pb]
                if (ka == 5 or ka == 6) and (kb == 5 or kb == 6):
                    continue
                # cos g events pair with each other; a tangent point's height (7-10) with 0
                if (ka >= 7 or kb >= 7) and not ((ka == 11) != (kb == 11)
                                                  and min(ka, kb) >= 7):
                    continue
                if not exists[pb]:
                    continue
                for k in range(M + 1):
                    fs[k] = ev[pa, k] - ev[pb, k]
                for k in range(M):
                    # a sample where either event does not exist (at a stretch's end the
                    # round-off of A C or t can take it out) brackets nothing
                    if not (math.isfinite(fs[k]) and math.isfinite(fs[k + 1])):
                        continue
                    if fs[k] == 0.0:
                        out.append(ss[k])
                    elif (fs[k] > 0.0) != (fs[k + 1] > 0.0):
                        out.append(_root(ka, ja, kb, jb, ss[k], ss[k + 1], fs[k], i, sigma,
                                         u, q, bands, verts))
                for k in range(M + 1):
                    # a local extremum of |f| without a sign change next to it: two roots
                    # close together, or none
                    lo_k = max(k - 1, 0)
                    hi_k = min(k + 1, M)
                    if not (math.isfinite(fs[lo_k]) and math.isfinite(fs[k])
                            and math.isfinite(fs[hi_k])):
                        continue
                    if abs(fs[k]) > abs(fs[lo_k]) or abs(fs[k]) > abs(fs[hi_k]):
                        continue
                    if (fs[lo_k] > 0.0) != (fs[k] > 0.0) or (fs[hi_k] > 0.0) != (fs[k] > 0.0):
                        continue
                    sgn = 1.0 if fs[k] > 0.0 else -1.0
                    xa, xb = ss[lo_k], ss[hi_k]
                    x1 = xb - gr * (xb - xa)
                    x2 = xa + gr * (xb - xa)
                    f1 = sgn * _pair_f(ka, ja, kb, jb, x1, i, sigma, u, q, bands, verts)
                    f2 = sgn * _pair_f(ka, ja, kb, jb, x2, i, sigma, u, q, bands, verts)
                    crossed = False
                    for _ in range(80):
                        if f1 < f2:
                            xb, x2, f2 = x2, x1, f1
                            x1 = xb - gr * (xb - xa)
                            f1 = sgn * _pair_f(ka, ja, kb, jb, x1, i, sigma, u, q, bands, verts)
                        else:
                            xa, x1, f1 = x1, x2, f2
                            x2 = xa + gr * (xb - xa)
                            f2 = sgn * _pair_f(ka, ja, kb, jb, x2, i, sigma, u, q, bands, verts)
                        if f1 <= 0.0 or f2 <= 0.0:
                            crossed = True
                            break
                        if xb - xa < 1e-15:
                            break
                    if crossed:
                        xm = x1 if f1 <= 0.0 else x2
                        out.append(_root(ka, ja, kb, jb, ss[lo_k], xm, sgn * abs(fs[lo_k]),
                                         i, sigma, u, q, bands, verts))
                        out.append(_root(ka, ja, kb, jb, xm, ss[hi_k], -sgn, i, sigma, u, q,
                                         bands, verts))
    res = np.array(out)
    res.sort()
    m = 0
    for k in range(res.shape[0]):
        if m == 0 or res[k] - res[m - 1] > 1e-13:
            res[m] = res[k]
            m += 1
    return res[:m]


@numba.njit(cache=True, error_model='numpy')
def _face_integral(i, sigma, optics, u, q, bands, scale, tol, verts):
    """int_0^1 of face sigma of band i's ring integral: split at face_breakpoints, then one
    globally adaptive Gauss-Kronrod over all the pieces (module docstring): the interval of
    largest error estimate, in whichever piece it lies, is bisected until the estimates sum
    to <= tol (absolute) or MAX_INTERVALS bisections are made."""
    cand = np.empty(1 + 5 * bands.shape[0] + 4)
    bp = face_breakpoints(i, sigma, u, q, bands, verts)
    cap = bp.shape[0] - 1 + MAX_INTERVALS
    ia = np.empty(cap)
    ib = np.empty(cap)
    iv = np.empty(cap)
    ie = np.empty(cap)
    n = 0
    for k in range(bp.shape[0] - 1):
        ia[n], ib[n] = bp[k], bp[k + 1]
        iv[n], ie[n] = _gk(bp[k], bp[k + 1], i, sigma, optics, u, q, bands, scale, cand)
        n += 1
    while n < cap:
        err = 0.0
        worst = 0
        for k in range(n):
            err += ie[k]
            if ie[k] > ie[worst]:
                worst = k
        if err <= tol:
            break
        a, b = ia[worst], ib[worst]
        m = 0.5 * (a + b)
        if not (a < m < b):
            ie[worst] = 0.0          # at round-off width: its estimate cannot shrink further
            continue
        ib[worst] = m
        iv[worst], ie[worst] = _gk(a, m, i, sigma, optics, u, q, bands, scale, cand)
        ia[n], ib[n] = m, b
        iv[n], ie[n] = _gk(m, b, i, sigma, optics, u, q, bands, scale, cand)
        n += 1
    tot = 0.0
    for k in range(n):
        tot += iv[k]
    return tot


@numba.njit(cache=True, error_model='numpy')
def k_direct_arrays(u, bands, optics, scale):
    """k(u) (m^3 per unit pressure) with self-shadowing, the direct integral (module
    docstring).  bands (n, 4): segments (r0, z0, r1, z1); optics (n, 2, 3): (A, D, E) of the
    front (index 0) and back face; scale: the shape's size (m).  u in (-1, 1)."""
    q = math.sqrt(max(0.0, 1.0 - u * u))
    tol = QUAD_TOL * scale ** 3 * q      # on K = q k: k to QUAD_TOL scale^3 near the axis too
    verts = _vertices(bands)
    K = 0.0
    for i in range(bands.shape[0]):
        for f in range(2):
            sigma = 1.0 if f == 0 else -1.0
            K += _face_integral(i, sigma, optics[i, f], u, q, bands, scale, tol, verts)
    return K / q


def shape_arrays(shape):
    """(bands (n, 4), optics (n, 2, 3), scale) of a Shape for :func:`k_direct_arrays`."""
    bands = np.array([b.segment for b in shape.bands], dtype=np.float64)
    optics = np.array([[b.face(1)[1:4], b.face(-1)[1:4]] for b in shape.bands], dtype=np.float64)
    return bands, optics, float(max(shape.scale, 1e-300))


def k_direct(shape, u):
    """k(u) of ``shape`` with self-shadowing by the direct integral (array in, array out).
    Raises ValueError for u outside the open interval (-1, 1): on the axis the torque vanishes
    and k = K_y / q is only its limit, which the quadrature does not take."""
    bands, optics, scale = shape_arrays(shape)
    uu = np.atleast_1d(np.asarray(u, dtype=np.float64))
    bad = ~((uu > -1.0) & (uu < 1.0))
    if np.any(bad):
        raise ValueError("u = z_hat . p_hat_body must be in the open interval (-1, 1) for the "
                         f"direct integral (k is K_y / q, q = sqrt(1 - u^2)); got "
                         f"{float(uu[bad][0])!r}")
    out = _k_direct_many(np.ascontiguousarray(uu.ravel()), bands, optics, scale)
    return out.reshape(np.shape(u)) if np.ndim(u) else float(out[0])


@numba.njit(parallel=True, cache=True, error_model='numpy')
def _k_direct_many(us, bands, optics, scale):
    """k_direct_arrays at each u of us, the values of u shared out between numba's threads."""
    out = np.empty(us.shape[0])
    for k in numba.prange(us.shape[0]):
        out[k] = k_direct_arrays(us[k], bands, optics, scale)
    return out
