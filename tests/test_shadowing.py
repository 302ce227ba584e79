"""Self-shadowing of a shape of bands (symtop_gen.models.shadow, the direct integral of k(u)
with ray tests): against the unshadowed closed forms where no light enters the hull, an open
cylinder shading its own inside, and the triangle-mesh reference (tests/mesh_reference.py, its
own Moller-Trumbore ray tests, no derived code, the facets cut along shadow edges) converging
to it as 1/N^2 at shadowed Sun angles."""
import math
import os
import sys

import numpy as np
import pytest

from symtop_gen.models import shadow as SH
from symtop_gen.models.shape import Band, Shape
from symtop_gen.models.shape_presets import PRESETS, spinner_with_flared_shield

sys.path.insert(0, os.path.dirname(__file__))
from mesh_reference import mesh_torque  # noqa: E402

NAN = float("nan")
SPINNER = spinner_with_flared_shield()


def _mesh_bands(shape):
    out = []
    for b in shape.bands:
        f, k = b.front, b.back
        ef = NAN if f.emissivity is None else f.emissivity
        eb = NAN if k.emissivity is None else k.emissivity
        out.append((b.p0, b.p1, (f.specular, f.diffuse, ef), (k.specular, k.diffuse, eb)))
    return out


@pytest.mark.parametrize("name", sorted(PRESETS))
def test_direct_integral_equals_the_closed_forms_where_no_light_enters_the_hull(name):
    """On u_range the ray-tested integral over every face of every band (inner faces and bands
    inside the hull included) is the sum of the outward hull faces' closed forms: measured
    <= 3e-15 of max |k|."""
    sc = PRESETS[name]()
    lo, hi = sc.closed_form_range
    us = np.linspace(lo, hi, 7)[1:-1]
    kd = SH.k_direct(sc.shape, us)
    kc = sc.k(us, 1.0)
    assert np.max(np.abs(kd - kc)) <= 1e-13 * np.max(np.abs(kc))


def test_an_open_cylinder_shades_its_own_inside():
    """An open cylinder: its inside is lit through the far end and shaded by its own wall
    elsewhere, so at 60 deg the direct integral is neither the unshadowed sum of both faces nor
    the outside alone."""
    from symtop_gen.generated.band_torque import band_face_k
    b = Band((1.0, 0.5), (1.0, -0.5), specular=0.4, diffuse=0.2)
    u = -0.5
    unshadowed = sum(band_face_k(u, b.segment, b.face(s)) for s in (1, -1))
    k = SH.k_direct(Shape([b]), u)
    outside = band_face_k(u, b.segment, b.face(1))
    assert abs(k - unshadowed) > 1e-3 * abs(unshadowed)
    assert abs(k - outside) > 1e-6 * abs(outside)     # part of the inside is lit


@pytest.mark.parametrize("xi_deg", [50.0, 120.0])
def test_the_mesh_converges_to_the_direct_integral_at_shadowed_sun_angles(xi_deg):
    """The spinner at Sun angles where its shield shades its body (50 deg) and where light
    enters under the shield (120 deg).  With the facets crossed by a shadow edge cut along it,
    the mesh converges as 1/N^2: its error against the direct integral falls 4-fold from N = 12
    to 24 (measured 4.0008 and 4.0016; errors 2.9e-2, 7.3e-3 at 50 deg and 2.1e-2, 5.2e-3 at
    120 deg), and the Richardson extrapolation (4 K_24 - K_12) / 3 meets the direct integral to
    1.9e-6 and 2.9e-6 of |k|.  An error in the direct integral above that would show."""
    u = -math.cos(math.radians(xi_deg))
    qq = math.sqrt(1.0 - u * u)
    k = SH.k_direct(SPINNER.shape, u)
    ks = [mesh_torque(_mesh_bands(SPINNER.shape), np.array([qq, 0.0, u]), 1.0, n, n * 0.5,
                      cut=True)[1] / qq for n in (12, 24)]
    err = [abs(x - k) / abs(k) for x in ks]
    assert 3.6 < err[0] / err[1] < 4.4, err
    assert abs((4 * ks[1] - ks[0]) / 3 - k) < 2e-5 * abs(k), ((4 * ks[1] - ks[0]) / 3, k)


def test_the_direct_integral_is_continuous_where_light_first_enters_under_the_shield():
    """Just past the spinner's hull opening (Sun angle 33.7 deg, u = -0.83205) light starts to
    reach the body under the shield's rim.  The lit part grows from nothing, so k(u) is
    continuous there; an s-quadrature that does not split the band where its rings' lit arcs
    change misses a narrow lit part until it reaches a node, and k jumps (it did: by 3e-3 at
    u = -0.83064).  On 201 points past the
    opening no step of k may exceed 3 times the median step (measured: 2.0; the 3e-3 jump was
    120 median steps)."""
    lo = SPINNER.closed_form_range[1]
    us = np.linspace(lo + 1e-6, lo + 4e-3, 201)
    k = SH.k_direct(SPINNER.shape, us)
    steps = np.abs(np.diff(k))
    assert np.max(steps) <= 3.0 * np.median(steps), np.max(steps) / np.median(steps)


GAIA = PRESETS["gaia_like_sunshield"]()


@pytest.mark.parametrize("sc, u", [(SPINNER, -0.8306), (SPINNER, -0.5), (SPINNER, 0.0123),
                                   (SPINNER, 0.3846), (SPINNER, 0.7), (SPINNER, 0.9999),
                                   # a ray tangent to the body starts touching it at its
                                   # bottom rim: found only as the tangent point's height
                                   (GAIA, 0.8226405180208598), (GAIA, 0.94)],
                         ids=["spinner-a", "spinner-b", "spinner-c", "spinner-d", "spinner-e",
                              "spinner-f", "gaia-tangent-point", "gaia-near-axis"])
def test_each_face_s_breakpoints_bound_pieces_of_one_arc_structure(sc, u):
    """face_breakpoints at u: on every piece between two consecutive breakpoints of every face
    of the spinner, the rings' lit, unshadowed arcs keep one structure (the same events bound
    them: ring_signature equal at 7 points of the piece), so the ring integral is smooth there
    and Gauss-Kronrod converges on it.  Pieces narrower than 1e-5 are left out: they lie where
    the geometry is degenerate to round-off (a ring through another band's vertex, where the
    shield meets the body; the shield's own rays at grazing, u near its |dz|/L = 5/13), and
    there the ray test decides by its tolerance t > 1e-11 scale (k moves by 3.8e-9, 1.8e-9 of
    |k|, when that tolerance is 1e-9: about 2e-11 of |k| at 1e-11)."""
    bands, _, scale = SH.shape_arrays(sc.shape)
    vids = SH.vertex_ids(bands)
    verts = SH._vertices(bands)
    q = math.sqrt(1.0 - u * u)
    pieces = 0
    for i in range(bands.shape[0]):
        for sigma in (1.0, -1.0):
            bp = SH.face_breakpoints(i, sigma, u, q, bands, verts)
            assert bp[0] == 0.0 and bp[-1] == 1.0 and np.all(np.diff(bp) > 0)
            for a, b in zip(bp[:-1], bp[1:]):
                if b - a < 1e-5:
                    continue
                sigs = {SH.ring_signature(a + (b - a) * f, i, sigma, u, bands, vids, scale)
                        for f in np.linspace(0.02, 0.98, 7)}
                assert len(sigs) == 1, (i, sigma, a, b)
                pieces += 1
    assert pieces > 2 * bands.shape[0]


@pytest.mark.parametrize("u", [-1.0, 1.0, 1.5, float("nan")])
def test_the_direct_integral_refuses_u_off_the_open_interval(u):
    """k = K_y / q is only a limit on the axis (q = 0): u = +-1 is refused by name, as are
    values past it and NaN, instead of returning inf or NaN."""
    with pytest.raises(ValueError, match=r"u = z_hat \. p_hat_body must be in the open interval"):
        SH.k_direct(SPINNER.shape, [0.3, u])
