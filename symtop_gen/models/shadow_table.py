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
   caller (shape.k_of_u_at).  Each piece's series is re-expanded once, when the shape is
   packed, into its runtime form (:func:`runtime_block`): halves of the piece in s = sqrt(w)
   or sqrt(1 - w), w = (u - a)/(b - a), cut into equal cells of s with a degree-7 polynomial
   each, within RUNTIME_TOL max|k| of the series.  Per call: one sqrt, a cell index and an
   Estrin sum; no asin, no search inside the piece.

The build costs a few hundred direct integrals (seconds, shared between numba's threads) and
is kept on disk (:func:`table_for`) under the shape's digest and the source hash of the
modules that compute it; tables no longer read are pruned (:func:`prune`).  The accuracy is
measured, not assumed: tests/test_shadow_table.py compares the table with the direct integral
at random u and next to every singular point, and the runtime form with the series.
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
#: the runtime form (runtime_block): coefficients per cell of s (a degree-7 polynomial;
#: table_value's Estrin sum is written for exactly this many)
CELL_TERMS = 8
#: the runtime form meets the piece's series to this, of max|k|
RUNTIME_TOL = 1e-14
#: at most this many cells of s per half piece
MAX_CELLS = 1024
#: floats before a runtime block's cells: (a, b, 1/(b - a), cells per half m)
RUNTIME_HEAD = 4
SQRT2 = math.sqrt(2.0)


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


def fit_pieces(shape, points, k_at=None):
    """The table's pieces on the intervals between consecutive ``points``: a list of
    (a, b, coefficients) (module docstring, step 2), the largest |k| seen, and per piece
    (a, b, its largest miss at its check points against the direct integral, of max|k|).
    ``k_at``: k at an array of u in place of the shape's direct integral (models.shape_taylor
    fits a closed-form piece this way; ``shape`` is then not read)."""
    if k_at is None:
        arrays = SH.shape_arrays(shape)

        def k_at(us):
            return _k_at(arrays, us)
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
        ks = k_at(np.concatenate(us)) if us else np.empty(0)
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
        # show) and in its middle; the largest miss is recorded (the table's accuracy, measured
        # <= 2.4e-13 of max|k| for the presets), not acted on
        if passed:
            xs = [_check_points(n) for _, _, _, n, _ in passed]
            kc = k_at(np.concatenate([_u_of_x(a, b, x)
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


def series_value(a, b, c, u):
    """The piece's series (a, b, c from fit_pieces) at u in [a, b] (numpy, array in, array
    out): the Chebyshev series in x = 2 t - 1, u = a + (b - a) sin^2(pi t / 2)."""
    w = np.clip((np.asarray(u, dtype=np.float64) - a) / (b - a), 0.0, 1.0)
    x = (4.0 / math.pi) * np.arcsin(np.sqrt(w)) - 1.0
    return np.polynomial.chebyshev.chebval(x, c)


def _half_series(c, s, upper):
    """The piece's series at s = sqrt(w) (lower half) or s = sqrt(1 - w) (upper half),
    w = (u - a)/(b - a) = sin^2(pi t / 2): t = (2/pi) asin(s), or 1 - that."""
    t = (2.0 / math.pi) * np.arcsin(s)
    if upper:
        t = 1.0 - t
    return np.polynomial.chebyshev.chebval(2.0 * t - 1.0, c)


def runtime_block(a, b, c, scale):
    """The form a right-hand side evaluates (:func:`table_value`) of the piece (a, b, c) of
    fit_pieces, and its largest difference from the series, relative to ``scale`` (max|k|).

    The piece is cut at its middle, w = (u - a)/(b - a) = 1/2.  On the lower half
    s = sqrt(w), on the upper half s = sqrt(1 - w), each s in [0, 1/sqrt 2]: the square-root
    terms of k at the piece's ends are odd powers of s, and k(s) = series(t(s)) with
    t = (2/pi) asin(s) is analytic there (asin's singularities are at s = +-1), so no asin is
    needed at run time.  Each half is split into m equal cells in s; on each, k is
    interpolated at CELL_TERMS first-kind Chebyshev nodes of the cell's x in [-1, 1] and the
    interpolant written in powers of x (a degree-7 polynomial, summed by Estrin's scheme at run
    time: three levels of multiply-adds where a Chebyshev recurrence is a chain of 3 d).  m is
    doubled from 1 until every cell meets the series to RUNTIME_TOL scale at 2 CELL_TERMS + 1
    points (its ends and the extrema of the next Chebyshev polynomial), the power form as
    evaluated; at most MAX_CELLS.  Block: (a, b, 1/(b - a), m, then 2 m cells of CELL_TERMS
    power coefficients: the lower half's from s = 0 up, then the upper half's)."""
    d = CELL_TERMS
    smax = math.sqrt(0.5)
    xn = np.cos(math.pi * (np.arange(d) + 0.5) / d)            # first-kind nodes
    xt = np.cos(math.pi * np.arange(2 * d + 1) / (2 * d))      # where the fit is checked
    # the interpolant's Chebyshev coefficients from its values at xn (discrete orthogonality)
    T = np.cos(np.outer(np.arange(d), math.pi * (np.arange(d) + 0.5) / d)) * (2.0 / d)
    T[0] *= 0.5
    # ... and in powers of x: Chebyshev to power basis is linear (columns: cheb2poly of e_k)
    C = np.zeros((d, d))
    for k in range(d):
        pw = np.polynomial.chebyshev.cheb2poly(np.eye(d)[k])
        C[:pw.shape[0], k] = pw
    fit = (C @ T).T                      # values at xn (rows) -> power coefficients
    m = 1
    while True:
        s0 = smax * np.arange(m) / m
        h = smax / m
        sn = (s0[:, None] + h * 0.5 * (xn + 1.0)).ravel()
        st = (s0[:, None] + h * 0.5 * (xt + 1.0)).ravel()
        cells, err = [], 0.0
        for upper in (False, True):
            cj = _half_series(c, sn, upper).reshape(m, d) @ fit
            ref = _half_series(c, st, upper).reshape(m, xt.shape[0])
            err = max(err, float(np.max(np.abs(_estrin(xt[None, :], cj) - ref))))
            cells.append(cj.ravel())
        if err <= RUNTIME_TOL * scale or m >= MAX_CELLS:
            break
        m *= 2
    block = np.concatenate([[a, b, 1.0 / (b - a), float(m)], *cells])
    return block, err / max(scale, 1e-300)


def _estrin(x, c):
    """The degree-7 power series of each row of c (k, 8) at x (broadcast against k rows), in
    table_value's order of operations."""
    c = [c[:, i:i + 1] for i in range(CELL_TERMS)]
    x2 = x * x
    x4 = x2 * x2
    return ((c[0] + c[1] * x) + x2 * (c[2] + c[3] * x)
            + x4 * ((c[4] + c[5] * x) + x2 * (c[6] + c[7] * x)))


def block_length(p, o):
    """The number of floats of the runtime block at p[o] (:func:`runtime_block`)."""
    return RUNTIME_HEAD + 2 * int(p[o + 3]) * CELL_TERMS


@numba.njit(cache=True, error_model='numpy')
def table_value(u, p, o):
    """The table piece's k(u) from its runtime block at p[o] (:func:`runtime_block`: a, b,
    1/(b - a), m, 2 m cells of CELL_TERMS power coefficients): w = (u - a)/(b - a) held in
    [0, 1]; s = sqrt(w) below the middle, sqrt(1 - w) above; the cell of s (m equal cells on
    [0, 1/sqrt 2]), x in [-1, 1] across it, and the cell's degree-7 polynomial in x by
    Estrin's scheme.  One sqrt, no asin, no loop."""
    m = int(p[o + 3])
    w = (u - p[o]) * p[o + 2]
    w = min(max(w, 0.0), 1.0)
    if w <= 0.5:
        z = math.sqrt(w) * (SQRT2 * m)
        cell = 0
    else:
        z = math.sqrt(1.0 - w) * (SQRT2 * m)
        cell = m
    j = min(int(z), m - 1)
    x = 2.0 * (z - j) - 1.0
    c = o + RUNTIME_HEAD + (cell + j) * CELL_TERMS
    x2 = x * x
    x4 = x2 * x2
    return ((p[c] + p[c + 1] * x) + x2 * (p[c + 2] + p[c + 3] * x)
            + x4 * ((p[c + 4] + p[c + 5] * x) + x2 * (p[c + 6] + p[c + 7] * x)))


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
    there, else built and written (and the folder pruned, :func:`prune`).  Returns (pieces,
    singular points, max|k|, checks)."""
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
                    found = pieces, np.array(z["points"]), float(z["kmax"]), checks
                else:
                    found = None
            if found is not None:
                os.utime(path)               # its age is the time since it was last used
                return found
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
            prune(path)
        except OSError:
            pass
    return pieces, points, kmax, checks


#: a table written by other source (another version of the modules that compute it) is
#: removed when it has not been used for this long (s)
STALE_AGE = 30 * 86400.0


def prune(path):
    """Remove from ``path``'s folder the tables this source will not read: the same shape's
    tables written by other source, at once (``path`` supersedes them; another installed
    version sharing the folder would build its own again, seconds), and any table of other
    source, or a write left unfinished, unused (not read or written) for STALE_AGE.  The tables
    of this source are kept.  Returns the paths removed."""
    import time
    digest, source = path.stem.rsplit("-", 1)
    now = time.time()
    gone = []
    for f in path.parent.glob("*.npz"):
        if f == path or "-" not in f.stem:
            continue
        d, src = f.name.split(".")[0].rsplit("-", 1)
        if src == source and ".tmp" not in f.name:
            continue
        try:
            if (d == digest and ".tmp" not in f.name) or now - f.stat().st_mtime > STALE_AGE:
                f.unlink()
                gone.append(f)
        except OSError:
            pass
    return gone
