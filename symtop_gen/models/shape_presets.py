"""Preset axisymmetric spacecraft made of bands, with where their numbers come from.

Every function returns a :class:`~symtop_gen.models.shape.AxisymmetricSpacecraft`.  A number
that is published is said so with its source; every other number is *assumed* (chosen to give
a plausible spacecraft), and the docstring says which.  The radiation-pressure model is the
bands' (derive/band_torque.py): the closed forms on each preset's ``closed_form_range``, its
shadow table (models.shadow_table) outside it where the preset models shadows.
"""
import math

from symtop_gen.models.shape import AxisymmetricSpacecraft, Band, Shape, from_spacecraft

#: Gaia's spin period, s (published: 6 h; Gaia Collaboration, Prusti et al. 2016, A&A 595, A1)
GAIA_SPIN_PERIOD = 6 * 3600.0
#: Gaia's Sun aspect angle, rad (published: 45 deg, the same paper)
GAIA_SUN_ANGLE = math.radians(45.0)


def fame():
    """The memo's FAME (st.FAME) built from two bands: the flat top (0, h)-(a, h) and the shield
    (a, h)-(b, h - (b - a) cot(alpha)).  Published (FAME mission descriptions, 1999): 20 min
    spin, 35 deg Sun angle; the dimensions, optics and moments are st.FAME's *assumed* values
    (see symtop_gen.models.spacecraft).  Exact for Sun angles in [0, 90] deg."""
    from symtop_gen.models.spacecraft import FAME
    return from_spacecraft(FAME)


def gaia_like_sunshield():
    """A flat sunshield disk about 10 m across under a cylindrical body, Gaia-like.

    Published (Gaia Collaboration 2016, A&A 595, A1): the deployable sunshield is about 10 m
    in diameter; spin period 6 h (GAIA_SPIN_PERIOD) at a 45 deg Sun aspect angle
    (GAIA_SUN_ANGLE).  Assumed: the shield radius 5.1 m and its plane 0.4 m on the Sun side of
    the centre of mass, a closed cylindrical body of radius 1.75 m and 3.0 m height behind it,
    the Sun-side optics (solar cells and blankets: specular 0.1, diffuse 0.2), the body's
    (specular 0.05, diffuse 0.3), and the moments I_xy = 2200, I_z = 3000 kg m^2.
    Closed forms for Sun angles up to the hull opening's edge, about 48 deg; the shadow
    table (models.shadow_table) beyond."""
    h, R, rb, zb = 0.4, 5.1, 1.75, 0.4 - 3.0
    shape = Shape([Band((0.0, h), (R, h), specular=0.1, diffuse=0.2),
                   Band((rb, h), (rb, zb), specular=0.05, diffuse=0.3),
                   Band((rb, zb), (0.0, zb), specular=0.05, diffuse=0.3)])
    return AxisymmetricSpacecraft(shape, I_xy=2200.0, I_z=3000.0)


def spinner_with_flared_shield():
    """A spinner: a cylindrical body under a flared conical shield with a flat top.

    All numbers are *assumed*: a flat top of radius 0.8 m at 0.5 m above the centre of mass, a
    shield flaring from it to radius 2.0 m at z = 0 (specular 0.3), a closed body of radius
    1.0 m hanging from the shield's underside to z = -1.5 m (diffuse 0.3), I_xy = 300,
    I_z = 380 kg m^2.  At Sun angles above about 33.7 deg sunlight reaches the body under the
    shield's rim (the hull's conical opening is lit) and part of the spacecraft shades
    another: there k(u) is the shadow table (models.shadow_table), so every Sun angle runs."""
    z_at_body = 0.5 - 0.5 * (1.0 - 0.8) / (2.0 - 0.8)        # the shield's height at r = 1 m
    shape = Shape([Band((0.0, 0.5), (0.8, 0.5), specular=0.1),
                   Band((0.8, 0.5), (2.0, 0.0), specular=0.3),
                   Band((1.0, z_at_body), (1.0, -1.5), diffuse=0.3),
                   Band((1.0, -1.5), (0.0, -1.5), diffuse=0.3)])
    return AxisymmetricSpacecraft(shape, I_xy=300.0, I_z=380.0)


def spherical_cap_shield(n_bands=24):
    """A curved profile: a spherical-cap sunshade (radius of curvature 3 m, apex 0.6 m above the
    centre of mass, rim radius 1.5 m), approximated by n_bands chords of the profile
    (``profile_bands``; the largest distance between profile and chords is returned by
    ``spherical_cap_deviation``).  All numbers are *assumed*: specular 0.2, diffuse 0.1,
    I_xy = 150, I_z = 200 kg m^2.  Exact (for the chords) for Sun angles in [0, 90] deg; made
    with shadows=False, as st.FAME: past 90 deg the sunshade's underside, where the
    spacecraft's unmodelled body hangs, would be lit (and a shadow table of 24 bands would take
    minutes to build: its cost grows as the cube of the number of bands)."""
    bands, _ = _cap_bands(n_bands)
    return AxisymmetricSpacecraft(Shape(bands), I_xy=150.0, I_z=200.0, shadows=False)


def spherical_cap_deviation(n_bands=24):
    """The largest distance (m) between the spherical cap and its n_bands chords."""
    return _cap_bands(n_bands)[1]


def _cap_bands(n_bands):
    import sympy as sp

    from symtop_gen.models.shape import profile_bands
    z = sp.Symbol("z", real=True)
    Rs, apex, rim = 3.0, 0.6, 1.5
    zc = apex - Rs
    z_rim = zc + math.sqrt(Rs * Rs - rim * rim)
    # r^2 = Rs^2 - (z - zc)^2 factored as (apex - z)(z - zc + Rs): exactly 0 at the apex in
    # floating point too (the expanded form rounds to a tiny negative there with some SymPy
    # versions' printing, and sqrt gives NaN)
    return profile_bands(sp.sqrt((apex - z) * (z - zc + Rs)), z, (apex, z_rim), n=n_bands,
                         specular=0.2, diffuse=0.1)


PRESETS = {"fame": fame, "gaia_like_sunshield": gaia_like_sunshield,
           "spinner_with_flared_shield": spinner_with_flared_shield,
           "spherical_cap_shield": spherical_cap_shield}
