"""The shadow table (symtop_gen.models.shadow_table): k(u) of a shape past its closed-form range
as Chebyshev series between singular points, against the direct integral of
symtop_gen.models.shadow at random u and next to every singular point; continuity at the
points; the disk cache; and shadowed runs through every door (energy held, the exact motion)."""
import math

import numpy as np
import pytest

import symtop_gen as st
from symtop_gen.models import shadow as SH
from symtop_gen.models import shadow_table as T
from symtop_gen.models.shape import AxisymmetricSpacecraft, Band, Shape, k_of_u
from symtop_gen.models.shape_presets import gaia_like_sunshield, spinner_with_flared_shield

SPINNER = spinner_with_flared_shield()
GAIA = gaia_like_sunshield()
P = 4.514e-6


@pytest.mark.parametrize("sc", [SPINNER, GAIA], ids=["spinner", "gaia"])
def test_the_table_meets_the_direct_integral(sc):
    """At 4 random u in every piece and at 1e-9 and 1e-6 of its width from each end: within
    1e-13 of max|k| (measured 1.2e-14) plus the conditioning of k at u, 16 eps |dk/du| (k is
    sqrt-like next to the axis: a double u there leaves k uncertain by eps |dk/du| whatever
    computes it; measured: gaia 1.0e-12 at 3.3e-10 from the axis, where that term is 1.7e-11).
    The table's own proof, its largest check miss plus its runtime form's error, is within
    1e-12 (measured 1.2e-13 spinner, 2.4e-13 gaia)."""
    tab = sc.shadow_table()
    rng = np.random.default_rng(7)
    us, ends = [], []
    for a, b, _ in tab["pieces"]:
        w = b - a
        pts = list(a + w * rng.random(4)) + [a + 1e-9 * w, a + 1e-6 * w, b - 1e-6 * w,
                                              b - 1e-9 * w]
        us += pts
        ends += [(a, b)] * len(pts)
    us = np.clip(np.array(us), -1.0 + 1e-12, 1.0 - 1e-12)
    kd = SH.k_direct(sc.shape, us)
    kt = sc.k(us, 1.0)
    err = np.abs(kt - kd) / tab["kmax"]
    dist = np.array([min(u - a, b - u) for u, (a, b) in zip(us, ends)])
    h = 0.5 * dist
    slope = np.abs(sc.k(us + h, 1.0) - sc.k(us - h, 1.0)) / (2.0 * h)
    cond = 16.0 * np.finfo(float).eps * slope / tab["kmax"]
    worst = int(np.argmax(err - cond))
    assert np.all(err <= 1e-13 + cond), (us[worst], err[worst], cond[worst])
    assert tab["accuracy"] <= 1e-12, tab["accuracy"]


@pytest.mark.parametrize("sc", [SPINNER, GAIA], ids=["spinner", "gaia"])
def test_k_is_continuous_at_every_singular_point(sc):
    """k(u) is continuous (the lit area changes by nothing at a structure change): the series
    on either side of each piece end agree there to 1e-11 of max|k|, and the table meets the
    closed forms at the ends of the closed-form range."""
    tab = sc.shadow_table()
    pieces = tab["pieces"]
    for (a0, b0, c0), (a1, b1, c1) in zip(pieces[:-1], pieces[1:]):
        if b0 != a1:
            continue
        left = np.polynomial.chebyshev.chebval(1.0, c0)
        right = np.polynomial.chebyshev.chebval(-1.0, c1)
        assert abs(left - right) <= 1e-11 * tab["kmax"], (b0, left, right)
    lo, hi = sc.closed_form_range
    q = sc.k_params()
    for end, inside in ((lo, lo + 1e-13), (hi, hi - 1e-13)):
        if -1.0 < end < 1.0:
            series = [np.polynomial.chebyshev.chebval(1.0 if b == end else -1.0, c)
                      for a, b, c in pieces if end in (a, b)]
            assert series and abs(series[0] - k_of_u(inside, q)) <= 1e-11 * tab["kmax"]


def test_the_table_finds_the_spinner_singular_points():
    """The spinner's singular points: the regime points of its shield (+-5/13) and annuli (0),
    the closed-form range's end and its mirror (+-0.83205, where the shadow of the shield's rim
    first reaches the body's bottom rim), and the structure changes between: each at most
    1e-12 from the direct computation that found it."""
    pts = SPINNER.shadow_table()["points"]
    assert pts[0] == SPINNER.closed_form_range[1] and pts[-1] == 1.0
    for v in (-5 / 13, 0.0, 5 / 13, -SPINNER.closed_form_range[1]):
        assert np.min(np.abs(pts - v)) <= 1e-12, v
    assert 6 <= len(pts) <= 16


def test_the_table_is_kept_on_disk_by_the_shape(tmp_path, monkeypatch):
    """A second spacecraft of the same shape reads the table from the cache directory (the
    build is not called); another shape, or other optics, gets its own file."""
    monkeypatch.setenv("SYMTOP_GEN_CACHE_DIR", str(tmp_path))
    shape = Shape([Band((1.0, 0.5), (1.0, -0.5), specular=0.4, diffuse=0.2)])    # open can
    a = AxisymmetricSpacecraft(shape, I_xy=1.0, I_z=1.2)
    ka = a.k([-0.5, 0.3], 1.0)
    files = list((tmp_path / "shadow_tables").glob("*.npz"))
    assert len(files) == 1

    def no_build(*args):
        raise AssertionError("built again")
    monkeypatch.setattr(T, "build", no_build)
    b = AxisymmetricSpacecraft(Shape([Band((1.0, 0.5), (1.0, -0.5), specular=0.4,
                                           diffuse=0.2)]), I_xy=2.0, I_z=2.0)
    assert np.array_equal(b.k([-0.5, 0.3], 1.0), ka)
    other = AxisymmetricSpacecraft(Shape([Band((1.0, 0.5), (1.0, -0.5), specular=0.3)]),
                                   I_xy=1.0, I_z=1.2)
    with pytest.raises(AssertionError, match="built again"):
        other.k(0.1, 1.0)
    # an open can has no closed-form range at all: the table covers [-1, 1]
    assert a.closed_form_range is None and a.u_range == (-1.0, 1.0)
    assert abs(ka[0] - SH.k_direct(shape, -0.5)) <= 1e-12 * a.shadow_table()["kmax"]


def test_without_shadows_the_range_is_refused():
    sc = AxisymmetricSpacecraft(SPINNER.shape, I_xy=SPINNER.I_xy, I_z=SPINNER.I_z,
                                shadows=False)
    assert sc.u_range == sc.closed_form_range and sc.shadow_table() is None
    with pytest.raises(ValueError, match="made with shadows=False"):
        sc.k(0.0, 1.0)
    y0 = [0.0, math.radians(60.0), 0.0, 0.0, 0.0, 2 * math.pi / 1200]
    with pytest.raises(ValueError, match="shadows=False"):
        st.simulate(sc, y0, 100.0, [0.0, 0.0, -1.0], P)


@pytest.mark.parametrize("formulation", ["euler", "quaternion"])
def test_a_shadowed_run_holds_its_integrals(formulation):
    """The spinner at a 60 deg Sun angle (its shield shades its body) for 10 days: energy
    T + V and L . p_hat held to 1e-9 (relative), and the run agrees with the exact motion."""
    y0 = [0.0, math.radians(60.0), 0.0, 0.0, 2e-5, 2 * math.pi / 1200]
    r = st.simulate(SPINNER, y0, 10 * 86400.0, [0.0, 0.0, -1.0], P, formulation=formulation,
                    rtol=1e-12, atol=1e-14)
    assert r.status == 0, r.message
    assert r.drift["energy"] < 1e-9 and r.drift["L_p"] < 1e-9, r.drift
    if formulation == "euler":
        ex = st.exact_motion(SPINNER, y0, [0.0, 0.0, -1.0], P)
        ye = np.ravel(ex.state(r.t[-1]))
        assert np.max(np.abs(ye[:3] - r.y[:3, -1])) < 1e-6


def test_a_run_from_the_closed_forms_into_the_shade():
    """Started just inside the closed-form range with a nutation that takes the Sun angle past
    the hull opening's edge (33.7 deg): the run crosses into the table and back, with energy
    held to 1e-9 (measured 1.7e-10; 9e-14 on a run that stays in the closed-form range)."""
    xi = math.acos(-SPINNER.closed_form_range[1])
    y0 = [0.0, xi - 0.004, 0.0, 0.0, 1e-4, 2 * math.pi / 1200]
    r = st.simulate(SPINNER, y0, 2 * 86400.0, [0.0, 0.0, -1.0], P, rtol=1e-12, atol=1e-14,
                    t_eval=np.linspace(0.0, 2 * 86400.0, 4001))
    assert r.status == 0, r.message
    theta = r.y[1]
    assert theta.max() > xi > theta.min()
    assert r.drift["energy"] < 1e-9, r.drift


@pytest.mark.parametrize("sc", [SPINNER, GAIA], ids=["spinner", "gaia"])
def test_the_runtime_form_meets_each_piece_series(sc):
    """What a right-hand side evaluates (models.shadow_table.runtime_block: halves in
    s = sqrt(w), cells of degree-7 polynomials) against each piece's Chebyshev series: within
    2e-14 of max|k| at random u, on both sides of the middle and of every cell edge (measured
    <= 7e-15), and the recorded runtime_error is what it was fitted to."""
    tab = sc.shadow_table()
    q = sc.k_params()
    rng = np.random.default_rng(11)
    assert tab["runtime_error"] <= T.RUNTIME_TOL
    assert tab["accuracy"] >= max(c[2] for c in tab["checks"])
    for (a, b, c), (a2, b2, blk) in zip(tab["pieces"], tab["blocks"]):
        assert (a, b) == (a2, b2)
        m = int(blk[3])
        assert blk.shape[0] == T.block_length(blk, 0)
        # cell edges in s, both halves: w = s^2 and w = 1 - s^2, a little either side
        s_edges = np.arange(1, m) / (m * math.sqrt(2.0))
        w = np.concatenate([s_edges ** 2, 1.0 - s_edges ** 2, [0.5], rng.random(400)])
        w = np.concatenate([w * (1 - 1e-12), w * (1 + 1e-12), w])
        w = w[(w > 1e-9) & (w < 1 - 1e-9)]
        u = a + (b - a) * w
        kt = np.array([k_of_u(x, q) for x in u])
        err = np.max(np.abs(kt - T.series_value(a, b, c, u))) / tab["kmax"]
        assert err <= 2e-14, (a, b, err)


def test_stale_tables_are_pruned(tmp_path):
    """When a table is written, the same shape's tables from other source go at once, other
    shapes' tables from other source once unused for STALE_AGE, and this source's are kept."""
    import os
    import time
    d = tmp_path / "shadow_tables"
    d.mkdir()
    new = d / "aaaa-1111111111111111.npz"
    names = {"same_shape_old": "aaaa-2222222222222222.npz",
             "other_shape_old_recent": "bbbb-2222222222222222.npz",
             "other_shape_old_unused": "cccc-2222222222222222.npz",
             "other_shape_this_source": "dddd-1111111111111111.npz",
             "unfinished_write": "eeee-1111111111111111.123.tmp.npz"}
    for f in [new, *[d / n for n in names.values()]]:
        f.write_bytes(b"x")
    old = time.time() - T.STALE_AGE - 10.0
    for key in ("other_shape_old_unused", "unfinished_write", "other_shape_this_source"):
        os.utime(d / names[key], (old, old))
    gone = {f.name for f in T.prune(new)}
    assert gone == {names[k] for k in ("same_shape_old", "other_shape_old_unused",
                                       "unfinished_write")}
    assert new.exists() and (d / names["other_shape_this_source"]).exists()
    assert (d / names["other_shape_old_recent"]).exists()
