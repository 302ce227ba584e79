"""The shadowed k(u) of a shape of bands as a table: Chebyshev series between its singular points.

Where part of a shape shades another (u outside the hull's closed-form range, Shape.u_range),
k(u) is the direct integral of symtop_gen.models.shadow (ray-tested arcs, milliseconds per u).
A right-hand side needs it in nanoseconds, so it is tabulated once per shape:

1. **The singular points.**  k(u) is analytic wherever the arc structure of every face
   (which events bound the lit, unshadowed runs of its rings, and in which order along s)
   stays the same; it has kinks, cusps and (u - u0)^(3/2), (u - u0)^(1/2) terms where that
   structure changes.  :func:`shape_signature` hashes the structure at u (face_breakpoints'
   pieces of s, each named by shadow.ring_signature, consecutive equal names merged; pieces
   narrower than SIGNATURE_MIN_WIDTH in s left out: they lie where the geometry is degenerate
   to round-off, a ring through another band's vertex, and an area growing from nothing there
   grows as the square of the distance in u, so leaving it out moves no point by more than
   ~1e-12).  The hash is taken on a grid of GRID_POINTS Sun angles, and each change between
   neighbours is bisected to LOCATE_TOL in u; the exact regime breakpoints of every face
   (generated band_breakpoint, +-|dz|/L; u = 0 for an annulus) and the ends of the
   closed-form range are added.
2. **The pieces.**  On each interval [a, b] between singular points, k is fitted by a Chebyshev
   series in t in [0, 1], u = a + (b - a) sin^2(pi t / 2): the map makes the half-integer
   powers of (u - a) and (b - u) at both ends analytic in t, so the series converges
   geometrically.  Values at n first-kind Chebyshev nodes (n = 11, 33, 99: each set contains
   the last, so no value is computed twice); a series is accepted when its last three
   coefficients are below TOL max|k|, then cut to the last coefficient above TOL max|k| / 10.
   A piece that does not converge at 99 nodes is halved (at most MAX_SPLITS times).
3. **Evaluation** (:func:`table_value`): a binary search over the pieces' ends is done by the
   caller (shape.k_of_u_at); per piece one asin, one sqrt and a Clenshaw sum.

The build costs a few hundred direct integrals (seconds, shared between numba's threads) and
is kept on disk (:func:`table_for`) under the shape's digest and the source hash of the
modules that compute it.  The accuracy is measured, not assumed: tests/test_shadow_table.py
compares the table with the direct integral at random u and next to every singular point.
"""
import hashlib
import math
import os
from pathlib import Path

import numba
import numpy as np

from symtop_gen.generated import band_torque as GB
from symtop_gen.models import shadow as SH

#: s-pieces narrower than this are left out of the structure's hash (module docstring)
SIGNATURE_MIN_WIDTH = 1e-6
#: Sun angles (uniform in angle on (0, pi)) of the first scan for structure changes
GRID_POINTS = 400
#: a structure change is located to this width in u
LOCATE_TOL = 1e-13
#: changes within this distance in u of a regime point or a range end are that point's: the
#: geometry is degenerate there (grazing rays, the axis) and its hash changes many times
SNAP_WIDTH = 3e-5
#: a series' coefficients are kept down to TOL max|k| / 10; accepted when its tail is below
TOL = 1e-13
#: node counts tried on a piece (first-kind Chebyshev nodes; each set contains the last)
NODE_COUNTS = (11, 33, 99)
#: how often a piece whose series does not converge at the last node count may be halved
MAX_SPLITS = 4
#: floats before a piece's coefficients in its block: (a, b, number of coefficients)
BLOCK_HEAD = 3


# ----------------------------------------------------------------------------- the structure
@numba.njit(cache=True, error_model='numpy')
def shape_signature(u, bands, vids, scale):
    """A 64-bit hash of the arc structure of every face of the shape at u (module docstring,
    step 1): per face, the names (shadow.ring_signature) of its s-pieces between
    face_breakpoints, consecutive equal names merged, pieces narrower than
    SIGNATURE_MIN_WIDTH left out."""
    q = math.sqrt(max(0.0, 1.0 - u * u))
    verts = SH._vertices(bands)
    h = np.int64(1469598103934665603)
    prime = np.int64(1099511628211)
    for i in range(bands.shape[0]):
        for f in range(2):
            sigma = 1.0 if f == 0 else -1.0
            bp = SH.face_breakpoints(i, sigma, u, q, bands, verts)
            prev = np.int64(-1)
            h = (h ^ np.int64(7 + 2 * i + f)) * prime
            for k in range(bp.shape[0] - 1):
                if bp[k + 1] - bp[k] < SIGNATURE_MIN_WIDTH:
                    continue
                sg = SH.ring_signature(0.5 * (bp[k] + bp[k + 1]), i, sigma, u, bands, vids,
                                       scale)
                if sg != prev:
                    h = (h ^ sg) * prime
                    prev = sg
    return h


@numba.njit(parallel=True, cache=True, error_model='numpy')
def _signatures(us, bands, vids, scale):
    out = np.empty(us.shape[0], dtype=np.int64)
    for k in numba.prange(us.shape[0]):
        out[k] = shape_signature(us[k], bands, vids, scale)
    return out


@numba.njit(parallel=True, cache=True, error_model='numpy')
def _locate_many(a, b, sa, bands, vids, scale, tol):
    """For each bracket (a[k], b[k]) whose left end has the hash sa[k] and right end another:
    (left, right) of width <= tol around a change, by bisection."""
    lo = a.copy()
    hi = b.copy()
    for k in numba.prange(a.shape[0]):
        x, y = a[k], b[k]
        while y - x > tol:
            m = 0.5 * (x + y)
            if not (x < m < y):
                break
            if shape_signature(m, bands, vids, scale) == sa[k]:
                x = m
            else:
                y = m
        lo[k], hi[k] = x, y
    return lo, hi


def regime_points(shape):
    """The u in (-1, 1) where some face's lit regime changes, shadows aside: +-|dz|/L of each
    band that is not a cylinder (generated band_breakpoint; 0 for an annulus, a cusp)."""
    pts = set()
    for b in shape.bands:
        if b.p0[0] == b.p1[0]:
            continue
        ub = float(GB.band_breakpoint(b.segment))
        for v in (-ub, ub):
            if -1.0 < v < 1.0:
                pts.add(v + 0.0)
    return pts


def meridian_directions(shape):
    """Candidate singular points: the u of the rays through two vertex circles in one
    meridian plane, on the same side of the axis or on opposite sides (u = +-dz / sqrt(dr^2 +
    dz^2), dr = R2 -+ R1).  There a shadow edge cast by one circle first reaches or leaves the
    other; a change of the structure's hash found within SNAP_WIDTH of one is put there."""
    verts = SH._vertices(SH.shape_arrays(shape)[0])
    out = set()
    for a in range(verts.shape[0]):
        for b in range(a + 1, verts.shape[0]):
            dz = float(verts[b, 0] - verts[a, 0])
            for dr in (float(verts[b, 1] - verts[a, 1]), float(verts[b, 1] + verts[a, 1])):
                L = math.hypot(dr, dz)
                if L > 0.0 and dz != 0.0:
                    v = abs(dz) / L
                    if v < 1.0:
                        out |= {v, -v}
    return out


def singular_points(shape, lo, hi):
    """Sorted u in [lo, hi] (lo, hi included) where the shadowed k(u) may fail to be analytic:
    the regime points, and every change of :func:`shape_signature` on a grid of GRID_POINTS
    Sun angles, bisected to LOCATE_TOL (module docstring, step 1)."""
    bands, _, scale = SH.shape_arrays(shape)
    vids = SH.vertex_ids(bands)
    th = np.linspace(math.acos(max(-1.0, min(1.0, hi))), math.acos(max(-1.0, min(1.0, lo))),
                     GRID_POINTS)
    known = sorted({float(lo), float(hi)} | {v for v in regime_points(shape) if lo < v < hi})
    guard = [v + d for v in known for d in (-1.01 * SNAP_WIDTH, 1.01 * SNAP_WIDTH)]
    grid = np.unique(np.concatenate([np.cos(th), known, [v for v in guard if lo < v < hi]]))
    grid = np.clip(grid, lo, hi)
    inner = grid.copy()
    # the hash at the ends themselves: just inside (on the axis q = 0 and the ring events
    # degenerate)
    span = hi - lo
    inner[0] = lo + 1e-9 * span if lo <= -1.0 else lo
    inner[-1] = hi - 1e-9 * span if hi >= 1.0 else hi
    sig = _signatures(np.ascontiguousarray(inner), bands, vids, scale)
    pts = set(known)
    cands = meridian_directions(shape)

    def near_known(x0, x1):
        return any(v - 1.02 * SNAP_WIDTH <= x0 and x1 <= v + 1.02 * SNAP_WIDTH for v in known)
    pending = [(float(inner[k]), float(inner[k + 1]), int(sig[k]), int(sig[k + 1]))
               for k in range(len(inner) - 1)
               if sig[k] != sig[k + 1] and not near_known(float(inner[k]), float(inner[k + 1]))]
    while pending:
        a = np.array([p[0] for p in pending])
        b = np.array([p[1] for p in pending])
        sa = np.array([p[2] for p in pending], dtype=np.int64)
        l, r = _locate_many(a, b, sa, bands, vids, scale, LOCATE_TOL * max(1.0, span))
        nxt = []
        for (x0, x1, s0, s1), xl, xr in zip(pending, l, r):
            c = 0.5 * (float(xl) + float(xr))
            if not any(abs(v - c) <= SNAP_WIDTH for v in known):
                near = sorted((abs(v - c), v) for v in cands if abs(v - c) <= SNAP_WIDTH)
                pts.add(near[0][1] if near else c)
            # what lies right of the change: another change before x1?
            if xr < x1:
                sr = int(shape_signature(float(xr), bands, vids, scale))
                if sr != s1:
                    nxt.append((float(xr), x1, sr, s1))
        pending = nxt
    out = sorted(pts)
    merged = [out[0]]
    for v in out[1:]:
        if v - merged[-1] > 1e-12 * max(1.0, span):
            merged.append(v)
        elif v in known:
            merged[-1] = v
    return np.array(merged)


# ----------------------------------------------------------------------------- the series
def _nodes(n):
    """First-kind Chebyshev nodes x_j = cos(pi (j + 1/2) / n) on [-1, 1], j = 0..n-1."""
    return np.cos(np.pi * (np.arange(n) + 0.5) / n)


def _check_points(n):
    """x of the check points of an n-node series: between the three outermost nodes at each
    end and beyond them, and one in the middle."""
    j = np.array([0.25, 1.0, 2.0, 3.0, 0.5 * n, n - 3.0, n - 2.0, n - 1.0, n - 0.25])
    return np.cos(np.pi * j / n)


def _u_of_x(a, b, x):
    t = 0.5 * (x + 1.0)
    return a + (b - a) * np.sin(0.5 * np.pi * t) ** 2


def _coefficients(vals):
    """Chebyshev coefficients c_k of the interpolant through the values at _nodes(n)."""
    n = vals.shape[0]
    th = np.pi * (np.arange(n) + 0.5) / n
    c = (2.0 / n) * np.cos(np.outer(np.arange(n), th)) @ vals
    c[0] *= 0.5
    return c


def _k_at(shape_arrays, us):
    bands, optics, scale = shape_arrays
    us = np.clip(np.asarray(us, dtype=np.float64), -1.0 + 1e-16, 1.0 - 1e-16)
    return SH._k_direct_many(np.ascontiguousarray(us), bands, optics, scale)


def fit_pieces(shape, points):
    """The table's pieces on the intervals between consecutive ``points``: a list of
    (a, b, coefficients) (module docstring, step 2), the largest |k| seen, and per piece
    (a, b, its largest miss at its check points against the direct integral, of max|k|)."""
    arrays = SH.shape_arrays(shape)
    work = [(float(a), float(b), 0) for a, b in zip(points[:-1], points[1:]) if b > a]
    vals = {}
    level = {}

    def values(a, b, n):
        """k at _nodes(n) mapped to [a, b], reusing the values of n / 3."""
        key = (a, b)
        have = vals.get(key)
        x = _nodes(n)
        out = np.empty(n)
        if have is not None and have.shape[0] * 3 == n:
            out[1::3] = have
            todo = np.ones(n, dtype=bool)
            todo[1::3] = False
        else:
            todo = np.ones(n, dtype=bool)
        idx = np.nonzero(todo)[0]
        return x, out, idx

    # all pieces at the same stage together (one parallel call per stage)
    done = []
    checks = []
    kmax = 0.0
    while work:
        batch = []
        us = []
        for a, b, splits in work:
            n = NODE_COUNTS[level.get((a, b), 0)]
            x, out, idx = values(a, b, n)
            batch.append((a, b, splits, n, out, idx))
            us.append(_u_of_x(a, b, x[idx]))
        ks = _k_at(arrays, np.concatenate(us)) if us else np.empty(0)
        at = 0
        for a, b, splits, n, out, idx in batch:
            out[idx] = ks[at:at + idx.shape[0]]
            at += idx.shape[0]
            vals[(a, b)] = out
            kmax = max(kmax, float(np.max(np.abs(out))))
        nxt = []
        passed = []
        for a, b, splits, n, out, idx in batch:
            c = _coefficients(out)
            tail = float(np.max(np.abs(c[-3:])))
            if tail <= TOL * kmax:
                passed.append((a, b, splits, n, c))
                continue
            lv = level.get((a, b), 0)
            if lv + 1 < len(NODE_COUNTS):
                level[(a, b)] = lv + 1
                nxt.append((a, b, splits))
            elif splits < MAX_SPLITS:
                m = 0.5 * (a + b)
                nxt += [(a, m, splits + 1), (m, b, splits + 1)]
            else:
                passed.append((a, b, splits, n, c))      # checked, and its miss recorded
        # a converged series is checked against the direct integral between its outermost
        # nodes, near its ends (where an unresolved structure next to a singular point would
        # show) and in its middle; the misses are recorded, not acted on: next to the axis and
        # to grazing rays the direct integral's own error (~1e-12) is of their size
        if passed:
            xs = [_check_points(n) for _, _, _, n, _ in passed]
            kc = _k_at(arrays, np.concatenate([_u_of_x(a, b, x)
                                               for (a, b, _, _, _), x in zip(passed, xs)]))
            at = 0
            for (a, b, splits, n, c), x in zip(passed, xs):
                ref = kc[at:at + x.shape[0]]
                at += x.shape[0]
                err = np.abs(np.polynomial.chebyshev.chebval(x, c) - ref)
                w = int(np.argmax(err))
                done.append((a, b, c))
                checks.append((a, b, float(err[w]) / max(kmax, 1e-300)))
        work = nxt
    pieces = []
    for a, b, c in sorted(done):
        keep = np.nonzero(np.abs(c) > 0.1 * TOL * kmax)[0]
        m = int(keep[-1]) + 1 if keep.size else 1
        pieces.append((a, b, np.array(c[:m])))
    return pieces, kmax, checks


@numba.njit(cache=True, error_model='numpy')
def table_value(u, p, o):
    """The table piece's k(u) (block at p[o]: a, b, n, c_0..c_{n-1}): the Chebyshev series in
    x = 2 t - 1, u = a + (b - a) sin^2(pi t / 2), by Clenshaw's recurrence; u is held in
    [a, b]."""
    a, b = p[o], p[o + 1]
    n = int(p[o + 2])
    w = (u - a) / (b - a)
    w = min(max(w, 0.0), 1.0)
    x = (4.0 / math.pi) * math.asin(math.sqrt(w)) - 1.0
    c = o + BLOCK_HEAD
    b1 = 0.0
    b2 = 0.0
    x2 = 2.0 * x
    for k in range(n - 1, 0, -1):
        b1, b2 = x2 * b1 - b2 + p[c + k], b1
    return x * b1 - b2 + p[c]


def build(shape, ranges):
    """(pieces, singular points, max|k|, checks) of ``shape``'s shadowed k on each (lo, hi) of
    ``ranges`` (the parts of [-1, 1] outside its closed-form range); checks: fit_pieces'."""
    pieces, points, checks = [], [], []
    kmax = 0.0
    for lo, hi in ranges:
        pts = singular_points(shape, lo, hi)
        pp, km, ch = fit_pieces(shape, pts)
        pieces += pp
        points += [float(v) for v in pts]
        kmax = max(kmax, km)
        checks += ch
    return pieces, np.array(sorted(set(points))), kmax, checks


# ----------------------------------------------------------------------------- the disk cache
def _source_hash():
    h = hashlib.sha256()
    for mod in (SH, GB):
        h.update(Path(mod.__file__).read_bytes())
    h.update(Path(__file__).read_bytes())
    return h.hexdigest()[:16]


def table_path(shape):
    """Where the table of ``shape`` is kept: the cache directory's shadow_tables/, named by the
    shape's digest and the source hash of the modules that compute it (None if no cache
    directory can be written)."""
    from symtop_gen.propagators.specialise import cache_dir
    d = cache_dir()
    if d is None:
        return None
    return Path(d) / "shadow_tables" / f"{shape.digest()[:32]}-{_source_hash()}.npz"


def table_for(shape, ranges):
    """The table of ``shape`` on ``ranges`` (:func:`build`), from the disk cache when it is
    there, else built and written.  Returns (pieces, singular points, max|k|, checks)."""
    path = table_path(shape)
    key = np.array([v for r in ranges for v in r], dtype=np.float64)
    if path is not None and path.exists():
        try:
            with np.load(path) as z:
                if np.array_equal(z["ranges"], key):
                    ends, coef, splits = z["ends"], z["coef"], z["splits"]
                    pieces = [(float(ends[j, 0]), float(ends[j, 1]),
                               np.array(coef[splits[j]:splits[j + 1]]))
                              for j in range(ends.shape[0])]
                    checks = [(float(a), float(b), float(m)) for a, b, m in z["checks"]]
                    return pieces, np.array(z["points"]), float(z["kmax"]), checks
        except (OSError, KeyError, ValueError):
            pass
    pieces, points, kmax, checks = build(shape, ranges)
    if path is not None:
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            splits = np.cumsum([0] + [len(c) for _, _, c in pieces])
            tmp = path.with_name(f"{path.stem}.{os.getpid()}.tmp.npz")
            np.savez(tmp, ranges=key, points=points, kmax=kmax,
                     ends=np.array([(a, b) for a, b, _ in pieces], dtype=np.float64),
                     coef=np.concatenate([c for _, _, c in pieces]), splits=splits,
                     checks=np.array(checks, dtype=np.float64).reshape(-1, 3))
            os.replace(tmp, path)
        except OSError:
            pass
    return pieces, points, kmax, checks
