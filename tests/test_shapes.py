"""Axisymmetric shapes made of bands: validation, the torque against st.FAME, k and V, the
hull analysis, a dynamical run, and an independent triangle-mesh reference."""
import math
import sys
from pathlib import Path

import numpy as np
import pytest

import symtop_gen as st
from symtop_gen.models.shape import (AxisymmetricSpacecraft, Band, Optics, Shape, from_spacecraft,
                                     k_of_u)

sys.path.insert(0, str(Path(__file__).resolve().parent))
from mesh_reference import mesh_torque  # noqa: E402

NAN = float("nan")


def can(h_top=0.5, z_bot=-2.0, R=1.0):
    """A closed can: top disk, cylinder, bottom disk (no hull openings)."""
    return Shape([Band((0.0, h_top), (R, h_top), specular=0.2),
                  Band((R, h_top), (R, z_bot), diffuse=0.3),
                  Band((R, z_bot), (0.0, z_bot), specular=0.1, diffuse=0.2)])


FAME_BANDS = from_spacecraft(st.FAME)


# ------------------------------------------------------------------------------ bad input
@pytest.mark.parametrize("args, kw, match", [
    (((0.5, 0.2), (0.5, 0.2)), {}, "length > 0"),
    (((-0.1, 0.0), (1.0, 0.0)), {}, r"p0: the radius r must be >= 0"),
    (((0.1, 0.0), (-1.0, 0.5)), {}, r"p1: the radius r must be >= 0"),
    (((0.0, 0.0), (0.0, 1.0)), {}, "on the axis"),
    (((0.0, NAN), (1.0, 0.0)), {}, "p0 must be finite"),
    (((0.0, 0.0), (math.inf, 0.0)), {}, "p1 must be finite"),
    (((0.0, 0.0), (1.0, 0.0, 2.0)), {}, r"p1 must be a point \(r, z\)"),
    (((0.0, 0.0), (1.0, 0.0)), {"specular": 0.7, "diffuse": 0.4}, "specular \\+ diffuse must be <= 1"),
    (((0.0, 0.0), (1.0, 0.0)), {"specular": 1.2}, r"specular must be in \[0, 1\]"),
    (((0.0, 0.0), (1.0, 0.0)), {"diffuse": -0.1}, r"diffuse must be in \[0, 1\]"),
    (((0.0, 0.0), (1.0, 0.0)), {"emissivity": 1.5, "back": Optics(emissivity=0.5)},
     r"emissivity must be in \[0, 1\]"),
    (((0.0, 0.0), (1.0, 0.0)), {"emissivity": 0.5, "back": Optics()}, "give both faces an emissivity"),
    (((0.0, 0.0), (1.0, 0.0)), {"front": Optics(0.1), "specular": 0.2}, "not both"),
    (((0.0, 0.0), (1.0, 0.0)), {"back": 0.3}, "back must be a symtop_gen.Optics"),
])
def test_band_refuses_bad_input(args, kw, match):
    with pytest.raises(ValueError, match=match):
        Band(*args, **kw)


def test_shape_refuses_crossing_and_overlapping_bands():
    with pytest.raises(ValueError, match=r"bands\[0\] and bands\[1\] cross"):
        Shape([Band((0.0, 0.0), (1.0, 1.0)), Band((0.0, 1.0), (1.0, 0.0))])
    with pytest.raises(ValueError, match=r"bands\[0\] and bands\[1\] overlap"):
        Shape([Band((0.0, 0.0), (1.0, 0.0)), Band((0.5, 0.0), (2.0, 0.0))])
    with pytest.raises(ValueError, match="at least one"):
        Shape([])
    with pytest.raises(ValueError, match=r"bands\[1\] must be a symtop_gen.Band"):
        Shape([Band((0.0, 0.0), (1.0, 0.0)), (1.0, 2.0)])
    # touching at end points, or an end point on another band, is allowed
    Shape([Band((0.0, 0.5), (0.8, 0.5)), Band((0.8, 0.5), (1.6, 0.3)),
           Band((1.2, 0.4), (1.2, -1.0))])


def test_spacecraft_refuses_bad_moments_and_open_shapes():
    with pytest.raises(ValueError, match="I_xy must be > 0"):
        AxisymmetricSpacecraft(can(), I_xy=0.0, I_z=1.0)
    with pytest.raises(ValueError, match="I_z must be <= 2 I_xy"):
        AxisymmetricSpacecraft(can(), I_xy=1.0, I_z=2.5)
    with pytest.raises(ValueError, match="shape must be a symtop_gen.Shape"):
        AxisymmetricSpacecraft("cone", I_xy=1.0, I_z=1.0)
    # an open cylinder lets light in through both ends: no range of Sun angles is exact in
    # closed form, so without the shadow table it is refused
    with pytest.raises(ValueError, match="shadows=False that is not modelled"):
        AxisymmetricSpacecraft(Shape([Band((1.0, 0.5), (1.0, -0.5))]), I_xy=1.0, I_z=1.0,
                               shadows=False)
    with pytest.raises(ValueError, match="shadows must be True or False"):
        AxisymmetricSpacecraft(can(), I_xy=1.0, I_z=1.0, shadows="yes")


def test_out_of_range_is_refused_never_extrapolated():
    with pytest.raises(ValueError, match=r"Sun angle from body \+z in \[0, 90\] deg"):
        FAME_BANDS.k(0.1, 1e-5)
    with pytest.raises(ValueError, match="made with shadows=False"):
        st.torque(FAME_BANDS, 0.0, math.radians(100.0), 0.0, [0.0, 0.0, -1.0], 1e-5)
    with pytest.raises(ValueError, match="part must be 'total'"):
        st.torque(FAME_BANDS, 0.0, 0.5, 0.0, [0.0, 0.0, -1.0], 1e-5, part="cone")
    with pytest.raises(ValueError, match="P must be"):
        FAME_BANDS.k(-0.5, -1.0)
    assert math.isnan(k_of_u(0.2, FAME_BANDS.k_params()))


# ------------------------------------------------------------------------------ hull analysis
def test_hull_of_fame_and_of_a_closed_can():
    sh = FAME_BANDS.shape
    assert sh.exposed == [(0, 1), (1, 1)]                  # both front faces, on the hull
    assert len(sh.openings) == 1 and sh.openings[0][1] == pytest.approx((0.0, -1.0))
    assert FAME_BANDS.u_range == (-1.0, 0.0)
    assert np.degrees(FAME_BANDS.sun_angle_range) == pytest.approx((0.0, 90.0))
    c = AxisymmetricSpacecraft(can(), I_xy=100.0, I_z=120.0)
    assert c.u_range == (-1.0, 1.0) and c.shape.openings == []
    assert c.shape.exposed == [(0, 1), (1, 1), (2, 1)]
    flat = AxisymmetricSpacecraft(Shape([Band((0.0, 0.1), (5.0, 0.1))]), I_xy=1.0, I_z=1.5)
    assert flat.u_range == (-1.0, 1.0) and flat.shape.exposed == [(0, -1), (0, 1)]


def test_opening_sets_the_range():
    """A cylinder under a flared cone: the conical opening from the cone's rim to the bottom
    disk's rim is dark iff the Sun angle is below its normal's angle."""
    sh = Shape([Band((0.0, 0.5), (0.8, 0.5)), Band((0.8, 0.5), (2.0, 0.0)),
                Band((1.0, 0.5 - 0.5 * 0.2 / 1.2), (1.0, -1.5)), Band((1.0, -1.5), (0.0, -1.5))])
    sc = AxisymmetricSpacecraft(sh, I_xy=100.0, I_z=120.0)
    (seg, n), = sh.openings
    assert np.ravel(sorted(seg)) == pytest.approx([1.0, -1.5, 2.0, 0.0])
    assert sc.closed_form_range[0] == -1.0 and sc.closed_form_range[1] == pytest.approx(-abs(n[0]))
    assert math.degrees(math.acos(-sc.closed_form_range[1])) == pytest.approx(
        math.degrees(math.atan(1.0 / 1.5)))
    assert sc.u_range == (-1.0, 1.0)              # the shadow table beyond
    assert [i for i, _ in sh.exposed] == [0, 1, 3]          # the cylinder is inside the hull


# ------------------------------------------------------------------------------ FAME from bands
@pytest.mark.parametrize("xi_deg", [10.0, 35.0, 79.0, 81.0, 88.0])
def test_fame_from_bands_equals_st_fame(xi_deg):
    p = np.array([0.0, 0.0, -1.0])
    for psi in (0.0, 1.0, 2.5):
        K0 = st.torque(st.FAME, 0.3, math.radians(xi_deg), psi, p, 4.56e-6)
        K1 = st.torque(FAME_BANDS, 0.3, math.radians(xi_deg), psi, p, 4.56e-6)
        assert np.linalg.norm(K1 - K0) <= 1e-13 * np.linalg.norm(K0)


def test_potential_matches_st_fame_and_is_minus_integral_of_k():
    """V(0) = 0 here; st.FAME's potential is 0 where its fully lit polynomial is (so the two
    differ by a constant, the same at every u)."""
    from scipy.integrate import quad

    from symtop_gen.models.shield import potential
    P = 4.56e-6
    us = (-0.95, -0.5, -0.2, -0.1, -0.02)
    d = [FAME_BANDS.potential(u, P) - potential(st.FAME, u, P) for u in us]
    assert np.ptp(d) < 1e-12 * abs(FAME_BANDS.potential(-1.0, P))
    ub = -math.cos(st.FAME.alpha)
    for u in us:
        ref = -quad(lambda v: FAME_BANDS.k(v, P), 0.0, u, points=[ub], epsabs=0, epsrel=1e-13,
                    limit=200)[0]
        assert FAME_BANDS.potential(u, P) == pytest.approx(ref, rel=1e-12)
    assert FAME_BANDS.potential(0.0, P) == 0.0
    can_sc = AxisymmetricSpacecraft(can(), I_xy=100.0, I_z=120.0)
    for sc in (FAME_BANDS, can_sc):
        lo, hi = sc.closed_form_range
        for u in np.linspace(lo + 0.01, hi - 0.01, 6):          # off the cusp at 0
            h = 1e-5
            dV = (sc.potential(u + h, 1e-5) - sc.potential(u - h, 1e-5)) / (2 * h)
            assert -dV == pytest.approx(sc.k(u, 1e-5), rel=1e-7, abs=1e-12 * abs(sc.k(-0.9, 1e-5)))


def test_k_is_vectorised_and_breakpoints_are_where_k_bends():
    u = np.linspace(-1.0, 0.0, 12).reshape(3, 4)
    k = FAME_BANDS.k(u, 1e-5)
    assert k.shape == (3, 4) and isinstance(FAME_BANDS.k(-0.5, 1e-5), float)
    assert k[1, 2] == FAME_BANDS.k(float(u[1, 2]), 1e-5)
    bps = FAME_BANDS.breakpoints()
    assert bps == pytest.approx([-1.0, -math.cos(st.FAME.alpha), 0.0])
    # fully lit, k is linear in u (memo eq. 47: k1 u + k0); past the breakpoint it is not
    uu = np.linspace(-1.0, bps[1], 9)
    assert np.ptp(np.diff(FAME_BANDS.k(uu, 1.0))) < 1e-12 * abs(FAME_BANDS.k(-1.0, 1.0))
    uu = np.linspace(bps[1], 0.0, 9)
    assert np.ptp(np.diff(FAME_BANDS.k(uu, 1.0))) > 1e-3 * abs(FAME_BANDS.k(-1.0, 1.0))


def test_k_roots_are_sign_changes():
    """FAME with a diffuse shield a little past its nulling cone angle: fully lit, k = P (k1 u +
    k0) (memo eq. 47 with D_C) has its root at -k0/k1; two more roots where partly lit."""
    from symtop_gen.generated import shield_torque as GS
    f = st.FAME.replace(alpha=st.nulling_angle(st.FAME) + 0.02, diffuse_cone=0.2)
    sc = from_spacecraft(f)
    roots = sc.k_roots()
    c = np.empty(2)
    GS.torque_coefficients(f.geom, c)
    assert roots[0] == pytest.approx(-c[1] / c[0], rel=1e-12) and roots[0] < -math.cos(f.alpha)
    u = np.linspace(-1.0, 0.0, 20001)
    k = sc.k(u, 1.0)
    changes = np.count_nonzero(np.sign(k[:-1]) * np.sign(k[1:]) < 0)
    assert len(roots) == changes == 3
    for r in roots:
        assert abs(sc.k(r, 1.0)) < 1e-13 * np.max(np.abs(k))


def test_thermal_reemission_pushes_along_the_normal():
    """McInnes's model: a sheet emitting more from its lit face than from its back is pushed
    back by the difference; equal emissivities give no thermal force."""
    def k(e_front, e_back):
        # a closed cone: its slanted side (not through the axis, unlike a disk) carries the emission
        sh = Shape([Band((0.0, 0.5), (1.0, -0.2), emissivity=e_front, back=Optics(emissivity=e_back)),
                    Band((1.0, -0.2), (0.0, -0.2))])
        return AxisymmetricSpacecraft(sh, I_xy=1.0, I_z=1.0).k(-0.6, 1.0)
    assert k(0.5, 0.5) == pytest.approx(k(None, None), rel=1e-14)
    assert k(0.9, 0.1) != pytest.approx(k(None, None), rel=1e-6)
    assert k(0.0, 0.0) == pytest.approx(k(None, None), rel=1e-14)


def test_interface_for_propagators():
    sc = FAME_BANDS
    assert sc.inertia.tolist() == [st.FAME.I_xy, st.FAME.I_z]
    q = sc.k_params()
    assert q.dtype == np.float64 and q[0] == 2 and tuple(q[1:3]) == sc.closed_form_range
    q[0] = 99                                  # a copy
    assert sc.k_params()[0] == 2
    assert k_of_u(-0.5, sc.k_params()) * 1e-5 == pytest.approx(sc.k(-0.5, 1e-5), rel=1e-15)
    assert sc.shape.digest() == from_spacecraft(st.FAME).shape.digest()
    assert sc.shape.digest() != from_spacecraft(st.FAME.replace(h=0.6)).shape.digest()
    assert st.AxisymmetricSpacecraft is AxisymmetricSpacecraft and st.Band is Band


# ------------------------------------------------------------------------------ dynamics
def test_energy_is_conserved_along_a_run_through_the_partly_lit_regime():
    from scipy.integrate import solve_ivp

    from symtop_gen.generated import invariants as GI
    from symtop_gen.generated import symtop_rhs as GR
    from symtop_gen.generated.band_torque import torque_from_k
    sc = FAME_BANDS
    p = np.array([0.0, 0.0, -1.0])
    P = 1e-3
    q = sc.k_params()

    def rhs(t, y):
        pb = st.body_direction(y[0], y[1], y[2], p)
        K = np.empty(3)
        torque_from_k(pb, k_of_u(pb[2], q), P, K)
        acc = np.empty(3)
        GR.accel_symtop(y, K, sc.inertia, acc)
        return np.concatenate([y[3:], acc])

    def energy(y):
        inv = np.empty(6)
        GI.invariants(y, sc.inertia, inv)
        return inv[1] + sc.potential(st.body_direction(y[0], y[1], y[2], p)[2], P)

    y0 = np.array([0.0, math.radians(80.5), 0.0, 0.0, 2e-3, 0.05])
    r = solve_ivp(rhs, (0.0, 3000.0), y0, method="DOP853", rtol=1e-12, atol=1e-14, dense_output=True)
    assert r.success
    xi = np.degrees(r.y[1])
    assert xi.min() < 80.0 < xi.max() < 90.0                 # crosses the partly lit boundary
    E = np.array([energy(y) for y in r.y.T])
    assert np.max(np.abs(E - E[0])) < 1e-9 * abs(E[0])


# ------------------------------------------------------------------------------ mesh reference
def _mesh_bands(shape):
    out = []
    for b in shape.bands:
        f, k = b.front, b.back
        ef = NAN if f.emissivity is None else f.emissivity
        eb = NAN if k.emissivity is None else k.emissivity
        out.append((b.p0, b.p1, (f.specular, f.diffuse, ef), (k.specular, k.diffuse, eb)))
    return out


def _orders(sc, u, ns, per_m):
    q = math.sqrt(1.0 - u * u)
    p = np.array([q, 0.0, u])
    K = sc.k(u, 1.0) * np.array([-p[1], p[0], 0.0])
    errs = [np.linalg.norm(mesh_torque(_mesh_bands(sc.shape), p, 1.0, n, n * per_m) - K)
            / np.linalg.norm(K) for n in ns]
    return errs, [math.log2(errs[i] / errs[i + 1]) for i in range(len(errs) - 1)]


def test_mesh_converges_as_h_squared_to_fame_partly_lit():
    """The shield partly lit (Sun angle 86 deg) and its underside lit but in its own shade: the
    mesh (ray-tested facets) converges to k(u) as 1/N^2.  The Sun direction is chosen so that
    the cone's terminators fall on mesh lines (lit half-width 3 pi / 8)."""
    f = st.FAME
    zb = f.h - (f.b - f.a) / math.tan(f.alpha)
    t = math.cos(3 * math.pi / 8) * abs(zb - f.h) / (f.b - f.a)
    u = -t / math.sqrt(1 + t * t)
    errs, orders = _orders(FAME_BANDS, u, (16, 32, 64), 0.5)
    assert errs[-1] < 2e-3
    assert all(abs(o - 2.0) < 0.1 for o in orders), orders


def test_mesh_converges_as_h_squared_to_a_closed_can():
    """A closed can at an oblique Sun: the inner faces face the Sun locally but are in the can's
    own shade (the mesh's ray test finds that by itself)."""
    sc = AxisymmetricSpacecraft(can(0.6, -0.9), I_xy=100.0, I_z=120.0)
    errs, orders = _orders(sc, -0.4, (12, 24, 48), 0.25)
    assert errs[-1] < 2e-3
    assert all(abs(o - 2.0) < 0.1 for o in orders), orders


def test_mesh_converges_as_h_squared_with_every_optics_option():
    """A closed can with specular, diffuse and absorbed parts on every face and thermal
    re-emission with unequal front and back emissivities (McInnes's model; the cylinder's
    emission is what gives it a torque): the mesh, which computes the re-emission on its own
    (mesh_reference._thermal), converges to k(u) as 1/N^2: measured relative errors 1.2e-2,
    3.0e-3, 7.6e-4, orders 1.994 and 1.998; the re-emission is 13% of k."""
    hot = Optics(specular=0.1, diffuse=0.3, emissivity=0.8)
    sh = Shape([Band((0.0, 0.5), (0.6, 0.5), front=Optics(0.2, 0.1, 0.7), back=Optics(0.0, 0.0, 0.3)),
                Band((0.6, 0.5), (0.6, -0.9), front=hot, back=Optics(emissivity=0.2)),
                Band((0.6, -0.9), (0.0, -0.9), front=Optics(0.3, 0.2, 0.9), back=Optics(emissivity=0.1))])
    sc = AxisymmetricSpacecraft(sh, I_xy=100.0, I_z=120.0)
    errs, orders = _orders(sc, -0.4, (12, 24, 48), 0.25)
    assert errs[-1] < 2e-3
    assert all(abs(o - 2.0) < 0.1 for o in orders), orders
    # the re-emission is a sizeable part of k here (so the comparison sees it)
    cold = Shape([Band(b.p0, b.p1, front=Optics(b.front.specular, b.front.diffuse),
                       back=Optics(b.back.specular, b.back.diffuse)) for b in sh.bands])
    k_cold = AxisymmetricSpacecraft(cold, I_xy=100.0, I_z=120.0).k(-0.4, 1.0)
    assert abs(sc.k(-0.4, 1.0) - k_cold) > 0.05 * abs(k_cold)


def test_kernel_compiles_inside_a_propagators_own_function():
    """The interface as a propagator uses it: k_of_u and torque_from_k called from njit code."""
    import numba

    from symtop_gen.generated.band_torque import torque_from_k

    @numba.njit
    def torque_at(pb, q, P, out):
        torque_from_k(pb, k_of_u(pb[2], q), P, out)

    sc = FAME_BANDS
    out = np.empty(3)
    pb = st.body_direction(0.2, 0.7, 1.1, np.array([0.0, 0.0, -1.0]))
    torque_at(pb, sc.k_params(), 4.56e-6, out)
    assert np.array_equal(out, st.torque(sc, 0.2, 0.7, 1.1, [0.0, 0.0, -1.0], 4.56e-6))


def test_drawing_direction_only_swaps_the_faces():
    """A band drawn the other way round has its front and back exchanged: with the optics
    exchanged too, it is the same spacecraft (its exposed faces become back faces)."""
    fwd = can()
    rev = Shape([Band(b.p1, b.p0, front=b.back, back=b.front) for b in fwd.bands])
    a = AxisymmetricSpacecraft(fwd, I_xy=100.0, I_z=120.0)
    b = AxisymmetricSpacecraft(rev, I_xy=100.0, I_z=120.0)
    assert [s for _, s in rev.exposed] == [-1, -1, -1]
    u = np.linspace(-1.0, 1.0, 41)
    assert np.allclose(a.k(u, 1.0), b.k(u, 1.0), rtol=1e-13, atol=1e-15)


def test_potential_reference_when_zero_is_outside_the_range():
    from symtop_gen.models.shape_presets import spinner_with_flared_shield
    sc = spinner_with_flared_shield()
    lo, hi = sc.closed_form_range
    assert hi < 0 and sc.potential(hi, 1e-5) == 0.0
    for u in np.linspace(lo + 0.01, hi - 0.01, 5):
        h = 1e-5
        dV = (sc.potential(u + h, 1e-5) - sc.potential(u - h, 1e-5)) / (2 * h)
        assert -dV == pytest.approx(sc.k(u, 1e-5), rel=1e-7)


def test_the_packed_pieces_are_the_sum_of_the_face_closed_forms():
    """k_of_u reads the shape packed per piece between breakpoints (the fully lit and cylinder
    faces summed once): against the plain sum of generated band_face_k over the exposed faces,
    and each piece's block (k_piece / k_piece_polynomial, what the per-piece Euler forms read)
    against k_of_u, on random closed shapes and the presets, breakpoints included."""
    from symtop_gen.generated.band_torque import band_face_k
    from symtop_gen.models import shape_presets as SP
    from symtop_gen.models.shape import k_piece, k_piece_polynomial
    rng = np.random.default_rng(41)
    shapes = [AxisymmetricSpacecraft(can(), 1.0, 1.0), FAME_BANDS,
              *(make() for make in SP.PRESETS.values())]
    for _ in range(6):
        r1, zt = rng.uniform(0.5, 2.0), rng.uniform(0.1, 1.0)
        zb = zt - rng.uniform(0.1, 2.0)
        shapes.append(AxisymmetricSpacecraft(Shape([
            Band((0.0, zt), (r1, zb), specular=rng.uniform(0, 0.5), diffuse=rng.uniform(0, 0.4)),
            Band((r1, zb), (r1, zb - 0.7), diffuse=0.3),
            Band((0.0, zb - 0.7), (r1, zb - 0.7), specular=0.2)]), 1.0, 1.0))
    for sc in shapes:
        lo, hi = sc.closed_form_range
        us = np.concatenate([rng.uniform(lo, hi, 200), sc._closed_form_breakpoints()])
        scale = float(np.max(np.abs(sc.k(np.linspace(lo, hi, 201), 1.0))))
        q = sc.k_params()
        for u in us:
            direct = sum(band_face_k(u, sc.shape.bands[i].segment, sc.shape.bands[i].face(s))
                         for i, s in sc.shape.exposed)
            assert abs(k_of_u(u, q) - direct) <= 1e-13 * scale
        blocks = sc.piece_blocks()
        assert blocks[0][0] == sc.u_range[0] and blocks[-1][1] == sc.u_range[1]
        for (a, b, poly, block) in blocks:       # the shadow table's pieces too
            for u in np.linspace(a, b, 7)[1:-1]:
                k = k_piece_polynomial(u, block, 0) if poly else k_piece(u, block, 0)
                assert abs(k - k_of_u(u, q)) <= 1e-14 * scale
