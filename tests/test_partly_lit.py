"""The partly lit shield: symbolic reduction, generated torque vs quadrature,
continuity at the boundary, runtime selection of the form, simulation through the boundary."""
import math

import numpy as np
import pytest

import symtop_gen as st
from symtop_gen.generated import partly_lit as GPL
from symtop_gen.generated import shield_torque as GS
from symtop_gen.generated import symtop_rhs as GR
from symtop_gen.verify import partly_lit as CPL
from symtop_gen.models.partly_lit import lit_state, shadow_arc

P = 4.5e-6


def test_symbolic_rows_agree():
    from symtop_gen.derive.partly_lit import check_rows
    rows = check_rows()
    assert len(rows) == 7
    assert all(r.verdict == "agrees" for r in rows), [(r.quantity, r.detail) for r in rows]


def test_vs_romberg_quadrature():
    rng = np.random.default_rng(101)
    out = np.empty(3)
    for i in range(12):
        sc = CPL._random_sc(rng)
        k = int(rng.integers(1, CPL.N0 // 2)) if i < 9 else int(rng.integers(CPL.N0 // 2 + 1, CPL.N0))
        pb = CPL.aligned_state(sc, k)
        GPL.torque_cone_partial(pb, sc.geom, P, out)
        Kq = CPL.romberg_quadrature(sc, pb, P, "cone")
        assert np.linalg.norm(out - Kq) <= 1e-10 * np.linalg.norm(Kq)
        assert abs(shadow_arc(sc, pb)[1] - math.pi * k / CPL.N0) < 1e-12


def _pb(xi, g0):
    return np.array([math.sin(xi) * math.cos(g0), math.sin(xi) * math.sin(g0), -math.cos(xi)])


def test_fully_lit_branch_is_eq47_and_dark_cone_is_zero():
    rng = np.random.default_rng(7)
    a, b = np.empty(3), np.empty(3)
    for _ in range(50):
        sc = CPL._random_sc(rng)
        pb = _pb(rng.uniform(0, sc.alpha * 0.999), rng.uniform(0, 2 * math.pi))
        GPL.torque_cone_partial(pb, sc.geom, P, a)
        GS.torque_cone(pb, sc.geom, P, b)
        assert np.linalg.norm(a - b) <= 1e-14 * np.linalg.norm(b)
        GPL.torque_total_any(pb, sc.geom, P, a)
        GS.torque_total(pb, sc.geom, P, b)
        assert np.linalg.norm(a - b) <= 1e-14 * np.linalg.norm(b)
        # Sun behind the cone: xi >= pi - alpha leaves its top side entirely dark
        pd = _pb(rng.uniform(math.pi - sc.alpha, math.pi), rng.uniform(0, 2 * math.pi))
        GPL.torque_cone_partial(pd, sc.geom, P, a)
        assert np.all(a == 0.0) and shadow_arc(sc, pd)[1] == pytest.approx(math.pi)
    # on the axis (q = 0) the fully lit branch is taken: no 0/0
    GPL.torque_cone_partial(np.array([0.0, 0.0, -1.0]), sc.geom, P, a)
    assert np.all(a == 0.0)


def test_partly_lit_torque_structure_and_shadow_line():
    rng = np.random.default_rng(9)
    out = np.empty(3)
    for _ in range(50):
        sc = CPL._random_sc(rng)
        xi = rng.uniform(sc.alpha, math.pi - sc.alpha)     # partly lit range
        pb = _pb(xi, rng.uniform(0, 2 * math.pi))
        g0, gd, frac = shadow_arc(sc, pb)
        assert 0 < gd < math.pi and frac == pytest.approx(1 - gd / math.pi)
        # cos chi (cone_torque.cos_chi) vanishes on both shadow lines, > 0 on the Sun side
        cchi = lambda g: (-math.sin(sc.alpha) * pb[2] - math.cos(sc.alpha)  # noqa: E731
                          * (pb[0] * math.cos(g) + pb[1] * math.sin(g)))
        assert abs(cchi(g0 + gd)) < 1e-12 and abs(cchi(g0 - gd)) < 1e-12
        assert cchi(g0 + math.pi) > 0 > cchi(g0)
        GPL.torque_cone_partial(pb, sc.geom, P, out)
        # K = k (z x p_body): no axial part, perpendicular to the transverse part of p_body
        assert out[2] == 0.0 and abs(out[0] * pb[0] + out[1] * pb[1]) <= 1e-14 * np.linalg.norm(out)


def test_continuity_at_the_boundary():
    raw, exc = CPL.check_continuity(n=30)
    assert raw <= 1e-6 and exc <= 1e-10
    _, jump = CPL.check_continuity(n=30, d=1e-13)
    assert jump <= 1e-13


def test_runtime_selects_the_form():
    sc = st.FAME.replace(alpha=math.radians(30))
    ph = np.array([0.0, 0.0, -1.0])
    for th in (math.radians(25), math.radians(35), math.radians(80)):
        pb = st.body_direction(0.1, th, 0.2, ph)
        K = st.torque(sc, 0.1, th, 0.2, ph, P)
        ref = np.empty(3)
        (GS.torque_total if lit_state(sc, pb) == "fully_lit" else GPL.torque_total_any)(
            pb, sc.geom, P, ref)
        assert np.array_equal(K, ref)
        # the generated RHS is the top's accelerations (eq. 18) under that torque
        y = np.array([0.1, th, 0.2, 1e-5, -2e-6, 5e-3])
        acc = np.empty(3)
        GR.accel_symtop(y, K, sc.inertia, acc)
        f = st.rhs(0.0, y, sc, ph, P)
        assert np.allclose(f[3:], acc, rtol=1e-12, atol=1e-25) and np.array_equal(f[:3], y[3:])
    with pytest.raises(ValueError, match="flat top is unlit"):
        st.torque(sc, 0, math.radians(95), 0, ph, P)
    with pytest.raises(ValueError, match="flat top is unlit"):
        st.rhs(0.0, [0, math.radians(95), 0, 0, 0, 5e-3], sc, ph, P)


def test_simulate_through_the_boundary(fame):
    sc, y0, p, P_, w = fame
    sc2 = sc.replace(alpha=y0[1] + 1e-4, h=3.0)
    y = y0.copy()
    y[4] = 1e-5
    T = 2000.0
    te = np.linspace(0.0, T, 41)
    a = st.simulate(sc2, y, T, p, P_, t_eval=te)
    b = st.simulate(sc2, y, T, p, P_, t_eval=te, method="scipy")
    n = st.simulate(sc2, y, T, p, P_)
    assert a.status == b.status == n.status == 0
    assert np.array_equal(a.t, te) and a.y.shape == (6, 41) and np.all(np.isfinite(a.y))
    assert [k for _, k in a.crossings] == [k for _, k in b.crossings] == [k for _, k in n.crossings]
    assert len(a.crossings) >= 3
    assert np.allclose([t for t, _ in a.crossings], [t for t, _ in b.crossings], rtol=0, atol=1e-6)
    assert np.allclose(a.y, b.y, rtol=1e-8, atol=1e-9)
    assert np.allclose(a.y_final, n.y_final, rtol=1e-9, atol=1e-12)
    # without t_eval the crossing times are among the output times; states there on the boundary
    tb = [t for t, _ in n.crossings]
    assert np.all(np.isin(tb, n.t))
    for t in tb:
        yb = n.y[:, list(n.t).index(t)]
        assert abs(st.models.shield.lit_margins(sc2, st.body_direction(*yb[:3], p))[0]) < 1e-9


def test_top_going_dark_still_stops_the_run(fame):
    sc, y0, p, P_, w = fame
    y = y0.copy()
    y[1] = math.radians(89.999)          # partly lit (alpha = 80 deg), nodding towards 90 deg
    y[4] = 1e-5
    r = st.simulate(sc, y, 3600.0, p, P_)
    assert r.status == 1 and r.stop_reason == "top_unlit"
    assert abs(st.body_direction(*r.y_final[:3], p)[2]) < 1e-9
