"""Any axisymmetric spacecraft: a shape made of bands, and its radiation-pressure torque.

A :class:`Band` is the thin two-sided surface swept about the body z axis (the symmetry axis;
origin at the centre of mass) by the straight segment from ``p0 = (r0, z0)`` to ``p1 = (r1, z1)``
in metres: a cone frustum in general, a cylinder when r0 = r1, an annulus when z0 = z1, a disk
or a closed cone when one radius is 0.  Its *front* face has the normal (-dz, dr)/L in the
(r, z) half-plane (the left of the direction p0 -> p1: a segment drawn outwards, r1 > r0, faces
+z with its front), the *back* face the opposite one.  Each face has its :class:`Optics`.

Why one scalar.  Rotation about z and reflection in the plane of z and p_hat leave such a body
and its optics unchanged, and the torque is a pseudovector, so K = P k(u) (z_hat x p_hat_body)
with u = z_hat . p_hat_body: the whole shape is one function k(u) (m^3 per unit pressure), and
with p_hat fixed V(u) = -P int k du is a potential (energy T + V is conserved).

What is exact here.  Each band's lit torque is derived in closed form (derive/band_torque.py,
emitted as generated/band_torque.py): fully lit, partly lit (the lit arc of every ring ends
where n_hat . p_hat = 0) and dark.  Which faces are lit *and unshadowed* comes from the convex
hull H of the shape (the solid of revolution of the convex hull of the profile and its mirror
image r -> -r):

* a face lying on the boundary of H and facing out of it is never shadowed: the ray from a lit
  point toward the Sun leaves H at once and H is convex, so it meets no band;
* the parts of the boundary of H that no band covers are the hull's *openings*; while every
  opening's outer side is entirely dark (min over azimuth of p_hat . n_out >= 0), no sunlight
  enters H, so every other face (inward faces of hull bands, bands inside H) is in the dark.

So on the range of u where all openings are dark, k(u) is the sum of the closed forms of the
outward hull faces -- exact (multiple reflections are not modelled, as in every facet model).
That range is :attr:`AxisymmetricSpacecraft.u_range` (a closed interval; the whole of [-1, 1]
for a shape with no openings, such as a closed can, or for flat annuli in one plane).  Outside
it part of the shape shades another part; that is refused (ValueError), never extrapolated.
The memo's FAME built from bands has the range u in [-1, 0] (Sun angle <= 90 deg), the range of
st.FAME.
"""
import hashlib
import math
from dataclasses import dataclass

import numba
import numpy as np

from symtop_gen.generated import band_torque as GB
from symtop_gen.models import shadow_table as ST
from symtop_gen.models.spacecraft import (_finite, as_float_array, check_fraction, check_positive,
                                          check_pressure, check_unit_vector)

#: floats per exposed face in the packed parameters (generated band_face_coefficients)
FACE_STRIDE = GB.N_COEF
#: packed parameter header: (number of exposed faces, u_lo, u_hi, number of pieces)
HEADER = 4
#: floats per piece between breakpoints: (upper end, a0, a1, a2, offset, number partly lit)
PIECE_STRIDE = 6


# ----------------------------------------------------------------------------- optics, bands
@dataclass(frozen=True)
class Optics:
    """Optics of one face.  specular: mirrored fraction, diffuse: Lambertian fraction, the rest
    1 - specular - diffuse is absorbed.  emissivity: None (thermal re-emission of the absorbed
    part not modelled) or the face's emissivity in [0, 1]; the re-emission is modelled when
    both faces of a band have one (McInnes 1999, sec. 2.6.2, the non-ideal sail; Lambertian
    emitters).  Raises ValueError naming the field and its range."""
    specular: float = 0.0
    diffuse: float = 0.0
    emissivity: float = None

    def __post_init__(self):
        set_ = lambda k, v: object.__setattr__(self, k, v)  # noqa: E731 (frozen dataclass)
        set_("specular", check_fraction("specular", self.specular))
        set_("diffuse", check_fraction("diffuse", self.diffuse))
        if self.specular + self.diffuse > 1.0:
            raise ValueError("specular + diffuse must be <= 1 (the rest is absorbed; valid range "
                             f"[0, 1]), got {self.specular} + {self.diffuse} = "
                             f"{self.specular + self.diffuse}")
        if self.emissivity is not None:
            set_("emissivity", check_fraction("emissivity", self.emissivity))


def _point(name, p):
    a = as_float_array(name, p)
    if a.shape != (2,):
        raise ValueError(f"{name} must be a point (r, z) in m, got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be finite, got {tuple(a)}")
    if a[0] < 0.0:
        raise ValueError(f"{name}: the radius r must be >= 0 m (valid range [0, inf); a band "
                         f"may touch the axis only at r = 0, it cannot cross it), got r = {a[0]}")
    return float(a[0]), float(a[1])


class Band:
    """The surface swept about body z by the segment p0 = (r0, z0) -> p1 = (r1, z1), metres.

    Optics: ``specular``, ``diffuse``, ``emissivity`` for the front face (see :class:`Optics`),
    or ``front=Optics(...)``; ``back=Optics(...)`` for the back face (default: as the front).
    The front face's normal is (-(z1 - z0), r1 - r0)/L in the (r, z) half-plane.

    Raises ValueError: a point not finite or with r < 0, a band of zero length, a band lying
    on the axis (r0 = r1 = 0, no area), optics out of range or summing above 1, an emissivity
    on one face only."""

    def __init__(self, p0, p1, specular=0.0, diffuse=0.0, emissivity=None, *, front=None, back=None):
        self.p0 = _point("p0", p0)
        self.p1 = _point("p1", p1)
        dr, dz = self.p1[0] - self.p0[0], self.p1[1] - self.p0[1]
        self.length = math.hypot(dr, dz)
        scale = max(1.0, abs(self.p0[0]), abs(self.p0[1]), abs(self.p1[0]), abs(self.p1[1]))
        if not self.length > 1e-12 * scale:
            raise ValueError(f"a band must have a length > 0 (p0 != p1), got p0 = p1 = {self.p0}")
        if self.p0[0] == 0.0 and self.p1[0] == 0.0:
            raise ValueError(f"a band on the axis (r0 = r1 = 0) sweeps no area: p0 = {self.p0}, "
                             f"p1 = {self.p1}; radii must not both be 0")
        if front is not None and (specular, diffuse, emissivity) != (0.0, 0.0, None):
            raise ValueError("give the front optics either as front=Optics(...) or as specular=, "
                             "diffuse=, emissivity=, not both")
        if front is None:
            front = Optics(specular, diffuse, emissivity)
        if not isinstance(front, Optics):
            raise ValueError(f"front must be a symtop_gen.Optics, got {type(front).__name__}")
        back = front if back is None else back
        if not isinstance(back, Optics):
            raise ValueError(f"back must be a symtop_gen.Optics, got {type(back).__name__}")
        if (front.emissivity is None) != (back.emissivity is None):
            raise ValueError("emissivity: give both faces an emissivity (thermal re-emission "
                             "modelled) or neither, got front "
                             f"{front.emissivity}, back {back.emissivity}")
        self.front, self.back = front, back

    @property
    def segment(self):
        return np.array([self.p0[0], self.p0[1], self.p1[0], self.p1[1]])

    def face(self, sigma):
        """The generated code's face layout (sigma, A, D, E) for face sigma (+1 front, -1 back)."""
        lit, other = (self.front, self.back) if sigma > 0 else (self.back, self.front)
        E = 0.0
        if lit.emissivity is not None:
            E = GB.thermal_coefficient(np.array([lit.specular, lit.diffuse, lit.emissivity,
                                                 other.emissivity]))
        return np.array([float(sigma), lit.specular, lit.diffuse, E])

    def __repr__(self):
        return f"Band({self.p0}, {self.p1}, front={self.front}, back={self.back})"


def _orient(a, b, c):
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])


def _check_no_crossing(bands, tol):
    """Refuse two bands that cross, or overlap along a line; touching at an end point (also an
    end point on the other band's interior) is allowed."""
    for i in range(len(bands)):
        a, b = bands[i].p0, bands[i].p1
        for j in range(i + 1, len(bands)):
            c, d = bands[j].p0, bands[j].p1
            la, lc = bands[i].length, bands[j].length
            o1, o2 = _orient(a, b, c) / la, _orient(a, b, d) / la
            o3, o4 = _orient(c, d, a) / lc, _orient(c, d, b) / lc
            if max(abs(o1), abs(o2)) <= tol:               # collinear: overlap of positive length?
                t = np.array([b[0] - a[0], b[1] - a[1]]) / la
                s = sorted([(c[0] - a[0]) * t[0] + (c[1] - a[1]) * t[1],
                            (d[0] - a[0]) * t[0] + (d[1] - a[1]) * t[1]])
                if min(la, s[1]) - max(0.0, s[0]) > tol:
                    raise ValueError(f"bands[{i}] and bands[{j}] overlap along a line "
                                     f"({bands[i].p0}-{bands[i].p1} and {bands[j].p0}-"
                                     f"{bands[j].p1}); bands must not overlap or cross")
                continue
            if o1 * o2 < 0 and o3 * o4 < 0 and min(abs(o1), abs(o2), abs(o3), abs(o4)) > tol:
                raise ValueError(f"bands[{i}] and bands[{j}] cross ({bands[i].p0}-{bands[i].p1} "
                                 f"and {bands[j].p0}-{bands[j].p1}); bands may touch at an end "
                                 "point but not cross")


def _convex_hull(points, tol):
    """Andrew's monotone chain, counter-clockwise, collinear points dropped."""
    pts = sorted(set(points))
    if len(pts) < 3:
        return pts

    def half(seq):
        h = []
        for p in seq:
            while len(h) >= 2 and _orient(h[-2], h[-1], p) <= tol * math.dist(h[-2], p):
                h.pop()
            h.append(p)
        return h
    lower, upper = half(pts), half(reversed(pts))
    return lower[:-1] + upper[:-1]


class Shape:
    """An axisymmetric shape: a list of :class:`Band` (at least one) that do not cross.

    Computes, once, its convex hull's exposed faces and openings (see the module docstring):
    ``exposed`` is a list of (band index, sigma), ``openings`` a list of (segment, outward
    normal (n_r, n_z)), ``u_range`` the closed interval of u on which no sunlight enters the
    hull (None if there is no interval of positive length).  Raises ValueError naming the bad band(s)."""

    def __init__(self, bands):
        if isinstance(bands, Band):
            bands = [bands]
        try:
            bands = list(bands)
        except TypeError:
            raise ValueError(f"bands must be a list of symtop_gen.Band, got {type(bands).__name__}") from None
        if not bands:
            raise ValueError("bands must hold at least one symtop_gen.Band, got an empty list")
        for i, b in enumerate(bands):
            if not isinstance(b, Band):
                raise ValueError(f"bands[{i}] must be a symtop_gen.Band, got {type(b).__name__}")
        self.bands = tuple(bands)
        self.scale = max(max(abs(v) for v in b.segment) for b in self.bands)
        self._tol = 1e-12 * max(self.scale, 1.0)
        _check_no_crossing(self.bands, self._tol)
        self._hull()

    # -------------------------------------------------------------------------- hull analysis
    def _hull(self):
        tol = self._tol
        pts = []
        for b in self.bands:
            for (r, z) in (b.p0, b.p1):
                pts += [(r, z), (-r, z)]
        zs = [p[1] for p in pts]
        self.exposed, self.openings = [], []
        if max(zs) - min(zs) <= tol:            # flat: annuli in one plane, both faces exposed
            self.exposed = [(i, s) for i in range(len(self.bands)) for s in (-1, 1)]
            self.u_range = (-1.0, 1.0)
            return
        hull = _convex_hull(pts, tol)
        lo, hi = -1.0, 1.0
        for k in range(len(hull)):
            a, b = np.array(hull[k]), np.array(hull[(k + 1) % len(hull)])
            if a[0] < -tol and b[0] < -tol:
                continue
            if a[0] < 0.0 or b[0] < 0.0:        # an edge across the axis: keep its r >= 0 part
                t = -a[0] / (b[0] - a[0])
                c = a + t * (b - a)
                a, b = (c, b) if a[0] < 0.0 else (a, c)
                c[0] = 0.0
            e = b - a
            le = float(np.hypot(*e))
            if le <= tol:
                continue
            t_hat = e / le
            n_out = np.array([t_hat[1], -t_hat[0]])          # counter-clockwise hull: outward
            covered = []
            for i, band in enumerate(self.bands):
                d0 = np.array(band.p0) - a
                d1 = np.array(band.p1) - a
                if abs(d0 @ n_out) <= tol and abs(d1 @ n_out) <= tol:
                    s0, s1 = sorted((float(d0 @ t_hat), float(d1 @ t_hat)))
                    if s1 - s0 > tol and s0 >= -tol and s1 <= le + tol:
                        covered.append((s0, s1))
                        n_front = np.array([-(band.p1[1] - band.p0[1]), band.p1[0] - band.p0[0]])
                        self.exposed.append((i, 1 if n_front @ n_out > 0 else -1))
            covered.sort()
            at = 0.0
            gaps = []
            for s0, s1 in covered + [(le, le)]:
                if s0 - at > tol:
                    gaps.append((at, s0))
                at = max(at, s1)
            for s0, s1 in gaps:
                self.openings.append((tuple(tuple(float(v) for v in a + s * t_hat) for s in (s0, s1)),
                                      (float(n_out[0]), float(n_out[1]))))
                nr, nz = abs(float(n_out[0])), float(n_out[1])
                # the opening's outer side is dark iff u n_z >= q |n_r| (q = sqrt(1 - u^2))
                if nz > tol:
                    lo = max(lo, nr)
                elif nz < -tol:
                    hi = min(hi, -nr) + 0.0          # no -0.0
                else:
                    lo, hi = 1.0, -1.0
        self.exposed.sort()
        self.u_range = (lo, hi) if lo < hi else None

    def digest(self):
        """sha256 (hex) of the geometry and optics: a key for anything cached per shape."""
        h = hashlib.sha256()
        for b in self.bands:
            h.update(b.segment.tobytes())
            for o in (b.front, b.back):
                h.update(repr((o.specular, o.diffuse, o.emissivity)).encode())
        return h.hexdigest()

    def __len__(self):
        return len(self.bands)

    def __repr__(self):
        return f"Shape({list(self.bands)!r})"


# ----------------------------------------------------------------------------- the kernel
@numba.njit(cache=True, error_model='numpy')
def k_of_u(u, q):
    """k(u), m^3 per unit pressure (K = P k(u) (z_hat x p_hat_body), u = z_hat . p_hat_body),
    for the packed shape q = AxisymmetricSpacecraft.k_params(): the sum over the exposed faces
    of the generated closed forms (derive/band_torque.py).  Between two breakpoints every
    face keeps its regime, so the shape is packed per piece: the fully lit polynomials
    (c5 + c6 u) and cylinder forms (c7 + c8 u + c9 q) of its faces summed once into
    a0 + a1 u + a2 q, and the coefficient vectors of the faces that are partly lit there
    (generated face_k_partial).  Per call: a binary search over the pieces, three flops, and
    one closed form per partly lit face; no quadrature, no allocation.  NaN outside q's range
    [q[1], q[2]] (part of the shape would shade another)."""
    return k_of_u_at(u, q, 0)


@numba.njit(cache=True, error_model='numpy', inline='always')
def k_of_u_at(u, p, o):
    """:func:`k_of_u` for the packed shape stored in p from index o on (q = p[o:], without
    making the view: the form a right-hand side calls, p its parameter vector)."""
    if not (u >= p[o + 1] and u <= p[o + 2]):
        return math.nan
    lo, hi = 0, int(p[o + 3]) - 1
    while lo < hi:                       # the first piece whose upper end is >= u
        mid = (lo + hi) // 2
        if u <= p[o + HEADER + PIECE_STRIDE * mid]:
            hi = mid
        else:
            lo = mid + 1
    b = o + HEADER + PIECE_STRIDE * lo
    if p[b + 5] < 0.0:                   # a piece of the shadow table (models.shadow_table)
        return ST.table_value(u, p, o + int(p[b + 4]))
    k = p[b + 1] + p[b + 2] * u
    if p[b + 3] != 0.0:
        k += p[b + 3] * math.sqrt(max(0.0, 1.0 - u * u))
    n = int(p[b + 5])
    if n:
        off = o + int(p[b + 4])
        for i in range(n):
            k += GB.face_k_partial(u, p[off + FACE_STRIDE * i:off + FACE_STRIDE * (i + 1)])
    return k


#: a piece's block in a right-hand side's parameters (piece_blocks): (u_lo event threshold,
#: u_hi event threshold, a0, a1, a2, number of partly lit faces, their vectors)
PIECE_BLOCK_HEAD = 6


@numba.njit(cache=True, error_model='numpy')
def k_piece_polynomial(u, p, o):
    """k(u) on a piece where every face is fully lit or dark (piece_blocks, block at p[o]):
    a0 + a1 u, the sum of the faces' generated fully lit polynomials (derive/band_torque.py)."""
    return p[o + 2] + p[o + 3] * u


@numba.njit(cache=True, error_model='numpy', inline='always')
def k_piece(u, p, o):
    """k(u) on one piece between breakpoints (piece_blocks, block at p[o]): a0 + a1 u + a2 q
    (the fully lit and cylinder faces' generated forms summed) plus the generated
    face_k_partial of each face partly lit there (derive/band_torque.py); on a piece of the
    shadow table (a negative count of partly lit faces) its runtime form
    (models.shadow_table.table_value)."""
    if p[o + 5] < 0.0:                   # a piece of the shadow table (models.shadow_table)
        return ST.table_value(u, p, o + PIECE_BLOCK_HEAD)
    k = p[o + 2] + p[o + 3] * u + p[o + 4] * math.sqrt(max(0.0, 1.0 - u * u))
    off = o + PIECE_BLOCK_HEAD
    for i in range(int(p[o + 5])):
        k += GB.face_k_partial(u, p[off + FACE_STRIDE * i:off + FACE_STRIDE * (i + 1)])
    return k


def pack_pieces(u_range, cuts, faces, table=()):
    """The packed array q read by :func:`k_of_u` for the exposed faces' coefficient vectors
    ``faces`` (generated band_face_coefficients) on ``u_range``, split at the sorted ``cuts``
    (the breakpoints with the range's ends).  Each face's regime on a piece is the generated
    face_regime at the piece's midpoint (between breakpoints it does not change: it changes
    only where |u| = u_b or, for an annulus, where u = 0).  Layout: HEADER floats (number of
    exposed faces, u_lo, u_hi, number of pieces), then per piece PIECE_STRIDE floats (upper
    end, a0, a1, a2, index in q of its first partly lit face's vector, their number), then
    those vectors, FACE_STRIDE floats each.  ``table``: pieces (a, b, runtime block) of the
    shadow table outside u_range (models.shadow_table.runtime_block), packed in order with a
    count of partly lit faces of -1 and the index of their block."""
    cuts = [float(c) for c in cuts] if cuts is not None else []
    spans = [(x0, x1, None) for x0, x1 in zip(cuts[:-1], cuts[1:])]
    spans += [(a, b, c) for a, b, c in table]
    spans.sort(key=lambda sp: sp[0])
    pieces, blocks = [], []
    at = HEADER + PIECE_STRIDE * len(spans)
    for x0, x1, cheb in spans:
        if cheb is not None:             # a table piece: its runtime block
            blk = np.asarray(cheb, dtype=np.float64)
            pieces.append([x1, 0.0, 0.0, 0.0, float(at), -1.0])
            blocks.append(blk)
            at += blk.shape[0]
            continue
        mid = 0.5 * (x0 + x1)
        a = [0.0, 0.0, 0.0]
        part = []
        for c in faces:
            regime = GB.face_regime(mid, c)
            if regime == 1.0:
                a[0] += c[5]
                a[1] += c[6]
            elif regime == 3.0:
                a[0] += c[7]
                a[1] += c[8]
                a[2] += c[9]
            elif regime == 2.0:
                part.append(c)
        pieces.append([x1, *a, float(at if part else 0), float(len(part))])
        blocks += part
        at += FACE_STRIDE * len(part)
    lo = min([u_range[0]] + [a for a, _, _ in table]) if u_range else table[0][0]
    hi = max([u_range[1]] + [b for _, b, _ in table]) if u_range else table[-1][1]
    head = [float(len(faces)), float(lo), float(hi), float(len(pieces))]
    return np.concatenate([np.array(head), np.array(pieces, dtype=np.float64).ravel(),
                           *[np.asarray(c, dtype=np.float64) for c in blocks]])


@numba.njit(cache=True)
def _k_many(u, q, P, out):
    for i in range(u.shape[0]):
        out[i] = P * k_of_u(u[i], q)


# Gauss-Legendre nodes for the potential: u = a + (b - a)(1 - cos t)/2 on each smooth piece
_GL_T, _GL_W = np.polynomial.legendre.leggauss(40)


class AxisymmetricSpacecraft:
    """A rigid symmetric top whose outside is an axisymmetric :class:`Shape`.  SI units.

    I_xy     transverse principal moment, kg m^2, > 0
    I_z      axial principal moment, kg m^2, in (0, 2 I_xy] (triangle inequality)
    shadows  True (the default): where part of the shape shades another (u outside the
             shape's closed-form range, Shape.u_range), k(u) is the shadow table of
             models.shadow_table (built at the first call that needs it, a few seconds, then
             kept on disk), so the torque is modelled at every Sun angle, u_range = [-1, 1].
             False: only the closed-form range, and u outside it is refused (the faster build,
             and the range the closed forms alone are exact on).

    The torque is K = P k(u) (z_hat x p_hat_body) (module docstring): the closed forms on
    ``closed_form_range``, the shadow table outside it.
    Interface for propagators: ``inertia``, ``k_params()`` (the packed float64 array) and the
    njit kernel ``k_of_u(u, q)`` of this module, ``u_range``.

    Raises ValueError for bad moments, a shape that is not a Shape, or, with shadows=False, a
    shape that lets sunlight into its own hull at every Sun direction."""

    is_axisymmetric_shape = True

    def __init__(self, shape, I_xy, I_z, shadows=True):
        if isinstance(shape, (list, tuple)):
            shape = Shape(shape)
        if not isinstance(shape, Shape):
            raise ValueError(f"shape must be a symtop_gen.Shape, got {type(shape).__name__}")
        if shadows not in (True, False):
            raise ValueError(f"shadows must be True or False, got {shadows!r}")
        self.shape = shape
        self.I_xy = check_positive("I_xy", I_xy)
        self.I_z = check_positive("I_z", I_z)
        if self.I_z > 2 * self.I_xy:
            raise ValueError(f"I_z must be <= 2 I_xy = {2 * self.I_xy} (triangle inequality of a "
                             f"rigid body's moments), got {self.I_z}")
        if shape.u_range is None and not shadows:
            raise ValueError("shape: sunlight enters its convex hull through an opening at "
                             "every Sun direction, so part of it shades another part at every "
                             "Sun angle; with shadows=False that is not modelled (use "
                             "shadows=True, the shadow table, or close the hull)")
        self.shadows = bool(shadows)
        self.closed_form_range = (None if shape.u_range is None
                                  else tuple(float(v) for v in shape.u_range))
        lo, hi = self.closed_form_range or (1.0, 1.0)
        self._table_ranges = ([r for r in ((-1.0, lo), (hi, 1.0)) if r[1] > r[0]]
                              if shadows else [])
        if shape.u_range is None:
            self._table_ranges = [(-1.0, 1.0)]
        self.u_range = (-1.0, 1.0) if self._table_ranges else self.closed_form_range
        faces = []
        for i, sigma in shape.exposed:
            b = shape.bands[i]
            c = np.empty(FACE_STRIDE)
            GB.band_face_coefficients(b.segment, b.face(sigma), c)
            faces.append(c)
        self._faces = faces
        self._q_closed = None
        if self.closed_form_range:
            self._q_closed = pack_pieces(self.closed_form_range, self._closed_form_breakpoints(),
                                         faces)
            self._q_closed.setflags(write=False)
        self._packed = None if self._table_ranges else self._q_closed
        self._table = None

    @property
    def _q(self):
        """The packed shape (pack_pieces) on all of u_range: the shadow table is built or
        loaded at the first use."""
        if self._packed is None:
            cuts = self._closed_form_breakpoints() if self.closed_form_range else None
            q = pack_pieces(self.closed_form_range, cuts, self._faces,
                            self.shadow_table()["blocks"])
            q.setflags(write=False)
            self._packed = q
        return self._packed

    def _q_for(self, lo, hi):
        """The packed shape for u in [lo, hi]: the closed forms alone when they cover it (no
        table is built for a call that stays in the closed-form range)."""
        c = self.closed_form_range
        if c is not None and c[0] <= lo and hi <= c[1]:
            return self._q_closed
        return self._q

    def shadow_table(self):
        """The shadow table outside closed_form_range (models.shadow_table.table_for), a dict:
        ``pieces`` [(a, b, Chebyshev coefficients)], ``points`` the singular points found,
        ``kmax`` max |k| (m^3), ``checks`` [(a, b, miss)] each piece's largest difference from
        the direct integral at its check points, relative to kmax, ``blocks`` [(a, b, block)]
        the pieces' runtime forms (models.shadow_table.runtime_block, what k_of_u evaluates),
        ``runtime_error`` their largest difference from the series, relative to kmax, and
        ``accuracy`` the largest check miss plus runtime_error.  None when the closed forms
        cover [-1, 1] or shadows=False."""
        if not self._table_ranges:
            return None
        if self._table is None:
            pieces, points, kmax, checks = ST.table_for(self.shape, self._table_ranges)
            blocks, rerr = [], 0.0
            for a, b, c in pieces:
                blk, e = ST.runtime_block(a, b, c, kmax)
                blocks.append((a, b, blk))
                rerr = max(rerr, e)
            self._table = {"pieces": pieces, "points": points, "kmax": kmax, "checks": checks,
                           "blocks": blocks, "runtime_error": rerr,
                           "accuracy": max((c[2] for c in checks), default=0.0) + rerr}
        return self._table

    # -------------------------------------------------------------------------- interface
    @property
    def inertia(self):
        return np.array([self.I_xy, self.I_z], dtype=np.float64)

    @property
    def beta(self):
        """memo eq. (16): (I_xy - I_z)/I_xy."""
        return (self.I_xy - self.I_z) / self.I_xy

    def k_params(self):
        """The packed float64 array q read by ``k_of_u(u, q)`` (layout: :func:`pack_pieces`;
        q[0] the number of exposed faces, q[1:3] = u_range).  A copy."""
        return np.array(self._q)

    def piece_blocks(self):
        """One entry per piece of u_range between breakpoints, in increasing u: (u_lo, u_hi,
        polynomial, block) with block the float64 array read by :func:`k_piece` (or, when
        polynomial is True -- no cylinder and no partly lit face there -- by
        :func:`k_piece_polynomial`): (u_lo, u_hi, a0, a1, a2, number of partly lit faces, their
        coefficient vectors; or, on a piece of the shadow table, -1 and its runtime block),
        the same numbers as k_params() (pack_pieces).  A right-hand side that runs on one piece
        and restarts at its ends reads k without a search."""
        q = self._q
        n = int(q[3])
        out = []
        lo = self.u_range[0]
        for j in range(n):
            b = HEADER + PIECE_STRIDE * j
            hi, a0, a1, a2, off, m = q[b:b + PIECE_STRIDE]
            m = int(m)
            if m < 0:                    # a shadow-table piece: its runtime block
                faces = q[int(off):int(off) + ST.block_length(q, int(off))]
            else:
                faces = q[int(off):int(off) + FACE_STRIDE * m] if m else np.empty(0)
            block = np.concatenate([[lo, hi, a0, a1, a2, float(m)], faces])
            out.append((float(lo), float(hi), bool(m == 0 and a2 == 0.0), block))
            lo = hi
        return out

    @property
    def sun_angle_range(self):
        """The Sun angle from body +z (rad), cos(xi) = -u, on which the torque is exact."""
        lo, hi = self.u_range
        return math.acos(-lo), math.acos(-hi)

    def _check_u(self, u, name="u"):
        u = as_float_array(name, u)
        if not np.all(np.isfinite(u)):
            raise ValueError(f"{name} must be finite, got {u}")
        lo, hi = self.u_range
        bad = (u < lo) | (u > hi)
        if np.any(bad):
            xi = np.degrees(self.sun_angle_range)
            raise ValueError(
                f"{name} = z_hat . p_hat_body must be in [{lo:.12g}, {hi:.12g}] (Sun angle from "
                f"body +z in [{xi[0]:.6g}, {xi[1]:.6g}] deg), where no part of the shape shades "
                f"another; got {float(u[bad].ravel()[0])!r} (this spacecraft was made with "
                "shadows=False; shadows=True models the shadowed Sun angles)")
        return u

    def k(self, u, P):
        """P k(u), N m (array in, array out, the shape of u): K = P k(u) (z_hat x p_hat_body)
        (derive/band_torque.py, summed over the exposed faces).  Raises ValueError for u
        outside u_range or an invalid P."""
        P = check_pressure(P)
        u = self._check_u(u)
        flat = np.ascontiguousarray(u, dtype=np.float64).ravel()
        out = np.empty_like(flat)
        if flat.size:
            _k_many(flat, self._q_for(float(flat.min()), float(flat.max())), P, out)
        return out.reshape(u.shape) if u.ndim else float(out[0])

    def breakpoints(self):
        """Sorted u in u_range where k(u) is not smooth, with the range's ends: on the closed-form
        range each exposed band's regime breakpoints +-|dz|/L (k is C^1 there,
        derive/band_torque.py; 0 for an annulus, a cusp) and its ends; outside it the ends of
        the shadow table's pieces (its singular points, models.shadow_table)."""
        pts = set()
        if self.closed_form_range:
            pts |= {float(v) for v in self._closed_form_breakpoints()}
        if self._table_ranges:
            for a, b, _ in self.shadow_table()["pieces"]:
                pts |= {float(a), float(b)}
        return np.array(sorted(pts))

    def _closed_form_breakpoints(self):
        lo, hi = self.closed_form_range
        pts = {lo, hi}
        for i, _ in self.shape.exposed:
            b = self.shape.bands[i]
            if b.p0[0] == b.p1[0]:
                continue                       # a cylinder: one closed form on all of [-1, 1]
            ub = float(GB.band_breakpoint(b.segment))
            for v in (-ub, ub):
                if lo < v < hi:
                    pts.add(v)
        return np.array(sorted(pts))

    def potential(self, u, P):
        """V(u) = -P int_{u_ref}^{u} k(v) dv, J (array in, array out), the potential of
        K = -V'(u) (z_hat x p_hat) with p_hat fixed (energy T + V conserved).  The constant:
        V(u_ref) = 0 at u_ref = the point of closed_form_range nearest to 0 (u_ref = 0 when 0 is
        in the range, or when there is no closed-form range; st.FAME's potential differs from this one by a constant: it is 0 where its fully
        lit polynomial is).  Quadrature: 40-point Gauss-Legendre on each smooth
        piece between breakpoints in t, u = a + (b - a)(1 - cos t)/2, which makes the
        (|u| - u_b)^(3/2) terms at the breakpoints smooth."""
        P = check_pressure(P)
        u = self._check_u(u)
        lo, hi = self.closed_form_range or self.u_range
        ref = min(max(0.0, lo), hi)
        flat = np.atleast_1d(u).astype(np.float64).ravel()
        out = np.array([-P * self._integral(ref, float(v)) for v in flat])
        return out.reshape(u.shape) if u.ndim else float(out[0])

    def _integral(self, a, b):
        """int_a^b k(v) dv (unit pressure), split at the breakpoints."""
        if a == b:
            return 0.0
        sgn = 1.0
        if b < a:
            a, b, sgn = b, a, -1.0
        q = self._q_for(a, b)
        bps = (self._closed_form_breakpoints() if q is self._q_closed and q is not None
               else self.breakpoints())
        cuts = [a] + [float(x) for x in bps if a < x < b] + [b]
        tot = 0.0
        t = (np.pi / 2) * (_GL_T + 1.0)
        w = (np.pi / 2) * _GL_W
        for x0, x1 in zip(cuts[:-1], cuts[1:]):
            uu = x0 + (x1 - x0) * (1.0 - np.cos(t)) / 2
            jac = (x1 - x0) * np.sin(t) / 2
            kk = np.empty_like(uu)
            _k_many(np.clip(uu, x0, x1), q, 1.0, kk)
            tot += float(np.sum(w * jac * kk))
        return sgn * tot

    def k_roots(self):
        """The u in u_range where k(u) = 0 changes sign (the nulling Sun directions: no
        precession there), by bracketing on each smooth piece and Brent's method.  A value
        |k| <= 1e-12 max|k| is round-off of terms that cancel and counts as 0, so a k that
        vanishes on an interval (a shape symmetric about its centre of mass) gives no roots
        there; if k changes sign across such an interval, its midpoint is returned."""
        from scipy.optimize import brentq
        f = lambda v: float(k_of_u(v, self._q))  # noqa: E731
        bps = self.breakpoints()
        xs, ks = [], []
        for x0, x1 in zip(bps[:-1], bps[1:]):
            x = x0 + (x1 - x0) * (1 - np.cos(np.linspace(0, np.pi, 65))) / 2
            xs.extend(x[:-1] if x1 < bps[-1] else x)
        xs = np.array(xs)
        ks = np.array([f(x) for x in xs])
        floor = 1e-12 * float(np.max(np.abs(ks)))
        ks[np.abs(ks) <= floor] = 0.0
        roots = []
        nz = np.nonzero(ks)[0]
        for a, b in zip(nz[:-1], nz[1:]):
            if ks[a] * ks[b] > 0:
                continue
            if b == a + 1:
                roots.append(float(brentq(f, xs[a], xs[b], xtol=1e-15, rtol=1e-15)))
            elif b == a + 2:
                roots.append(float(xs[a + 1]))
            else:
                roots.append(0.5 * float(xs[a + 1] + xs[b - 1]))
        return np.array(sorted(set(roots)))

    def torque(self, phi, theta, psi, p_hat, P, part="total"):
        """Body-frame torque, N m, shape (3,), of pressure P (N/m^2) flowing along p_hat
        (reference frame) at the Euler angles (phi, theta, psi): K = P k(u) (z_hat x p_hat_body)
        (generated torque_from_k).  part must be "total".  Raises ValueError for bad input and
        where part of the shape would shade another (u outside u_range)."""
        from symtop_gen.models.shield import body_direction
        if part != "total":
            raise ValueError(f"part must be 'total' for an AxisymmetricSpacecraft, got {part!r}")
        P = check_pressure(P)
        pb = body_direction(phi, theta, psi, check_unit_vector("p_hat", p_hat))
        u = float(min(1.0, max(-1.0, pb[2])))
        self._check_u(u, "u (from phi, theta, psi and p_hat)")
        out = np.empty(3)
        GB.torque_from_k(pb, float(k_of_u(u, self._q_for(u, u))), P, out)
        return out

    def __repr__(self):
        extra = "" if self.shadows else ", shadows=False"
        return (f"AxisymmetricSpacecraft({self.shape!r}, I_xy={self.I_xy}, I_z={self.I_z}"
                f"{extra})")


def from_spacecraft(sc, shadows=False):
    """The memo's spacecraft (st.Spacecraft: flat top + cone-frustum shield) as bands: the top
    (0, h)-(a, h) with albedo_top/diffuse_top, the shield (a, h)-(b, h - (b - a) cot(alpha))
    with albedo_cone/diffuse_cone (memo section 3, Figure 2), the same moments.  The back faces
    carry the front optics; they are in the dark on the whole range, u in [-1, 0].
    shadows=False (the default) keeps st.Spacecraft's range: past 90 deg the memo's unmodelled
    body would be lit, so the shield's underside alone is not the spacecraft there;
    shadows=True tabulates the two bands' own shadows anyway."""
    zb = sc.h - (sc.b - sc.a) * math.cos(sc.alpha) / math.sin(sc.alpha)
    shape = Shape([Band((0.0, sc.h), (sc.a, sc.h), specular=sc.albedo_top, diffuse=sc.diffuse_top),
                   Band((sc.a, sc.h), (sc.b, zb), specular=sc.albedo_cone, diffuse=sc.diffuse_cone)])
    return AxisymmetricSpacecraft(shape, I_xy=sc.I_xy, I_z=sc.I_z, shadows=shadows)


def profile_bands(r, z=None, z_range=None, n=None, tolerance=None, **optics):
    """Bands approximating a curved profile r(z) (a spherical cap, a paraboloid): the chords of
    the profile between n + 1 points equally spaced in arc length, from z_range[0] to
    z_range[1] (that order sets the bands' direction, hence their front faces).

    r: a SymPy expression in the symbol z, or a Python function of z (m -> m).  Give n (number
    of bands) or tolerance (m: n doubles from 4 until the chords are within it).  optics: the
    Band keywords (specular, diffuse, emissivity, front, back) for every band.  Returns
    (bands, deviation), deviation = the largest distance (m) between the profile and its
    chords (sampled 64 points per chord), the stated error of the approximation (the torque's
    error falls as 1/n^2 with it).

    Raises ValueError naming the argument: r not real, finite and >= 0 everywhere on z_range
    (a profile must be a function r(z) on its range), z_range not two distinct finite numbers,
    n not an integer in [1, 4096], tolerance not > 0 or not reached with 4096 bands."""
    if z_range is None or len(z_range) != 2:
        raise ValueError(f"z_range must be (z_start, z_end) in m, got {z_range!r}")
    za, zb = _finite("z_range[0]", z_range[0]), _finite("z_range[1]", z_range[1])
    if za == zb:
        raise ValueError(f"z_range must have z_start != z_end, got {z_range!r}")
    if callable(r) and not hasattr(r, "free_symbols"):
        f = r
    else:
        import sympy as sp
        expr = sp.sympify(r)
        if z is None or not isinstance(z, sp.Symbol):
            raise ValueError(f"z must be the SymPy symbol of the profile r(z), got {z!r}")
        extra = expr.free_symbols - {z}
        if extra:
            raise ValueError(f"r must depend on z only, got the symbols {sorted(map(str, extra))}")
        f = sp.lambdify(z, expr, modules="numpy")
    zz = np.linspace(za, zb, 4097)
    with np.errstate(all="ignore"):
        rr = raw = np.asarray(np.broadcast_to(f(zz), zz.shape))
    if np.iscomplexobj(rr):
        ok = np.abs(rr.imag) == 0
        rr = rr.real.astype(float)
    else:
        rr = rr.astype(float)
        ok = np.ones_like(rr, dtype=bool)
    ok &= np.isfinite(rr) & (rr >= 0)
    if not ok.all():
        bad = float(zz[np.argmin(ok)])
        raise ValueError(f"r must be a function r(z) on z_range = ({za}, {zb}) m: real, finite "
                         f"and >= 0 everywhere on it, got r({bad:.6g}) = {raw[np.argmin(ok)]}")
    if (n is None) == (tolerance is None):
        raise ValueError("give either n (number of bands) or tolerance (m), exactly one")
    ds = np.hypot(np.diff(rr), np.diff(zz))
    arc = np.concatenate([[0.0], np.cumsum(ds)])

    def build(m):
        t = np.linspace(0.0, arc[-1], m + 1)
        zn = np.interp(t, arc, zz)
        rn = np.asarray(np.broadcast_to(f(zn), zn.shape), dtype=complex).real
        rn[0], rn[-1] = rr[0], rr[-1]
        dev = 0.0
        for i in range(m):
            zs = np.linspace(zn[i], zn[i + 1], 66)[1:-1]
            rs = np.asarray(np.broadcast_to(f(zs), zs.shape), dtype=complex).real
            a = np.array([rn[i], zn[i]])
            d = np.array([rn[i + 1] - rn[i], zn[i + 1] - zn[i]])
            w = np.stack([rs - a[0], zs - a[1]], axis=1)
            tt = np.clip(w @ d / (d @ d), 0.0, 1.0)
            dev = max(dev, float(np.max(np.linalg.norm(w - tt[:, None] * d, axis=1))))
        bands = [Band((float(rn[i]), float(zn[i])), (float(rn[i + 1]), float(zn[i + 1])), **optics)
                 for i in range(m)]
        return bands, dev

    if n is not None:
        if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or not 1 <= n <= 4096:
            raise ValueError(f"n must be an integer in [1, 4096], got {n!r}")
        return build(int(n))
    tolerance = check_positive("tolerance", tolerance)
    m = 4
    while m <= 4096:
        bands, dev = build(m)
        if dev <= tolerance:
            return bands, dev
        m *= 2
    raise ValueError(f"tolerance = {tolerance} m is not reached with 4096 bands (deviation "
                     f"{dev:.3g} m); valid range: a tolerance the profile allows")
