"""The Taylor propagator through the lit / partly-lit boundary, and the elementary operations it
needs (sqrt, asin, acos, atan, half-integer powers: derive/taylor.py), each checked against
mpmath's Taylor series of a known function; the partly lit kernel (generated/taylor_partly_lit.py)
against generated rhs_symtop_any; runs against DOP853 and the exact solution."""
import math

import mpmath
import numpy as np
import pytest
import sympy as sp

import symtop_gen as st
from symtop_gen.generated import partly_lit as GPL
from symtop_gen.generated.constants import RADIATION_PRESSURE_1AU
from symtop_gen.generated import scaled_state as GX
from symtop_gen.generated import taylor_partly_lit as GPT
from symtop_gen.models.scaled import BRIDGE_MARGIN
from symtop_gen.models.shield import N_P, params_vector

from symtop_gen.derive.symbols import t as T_S  # noqa: E402


# --------------------------------------------------------------------------------------------
# the new recurrences against mpmath's Taylor series
# --------------------------------------------------------------------------------------------
FUNCS = [
    (sp.sqrt(2 + sp.sin(T_S)), lambda s: mpmath.sqrt(2 + mpmath.sin(s))),
    (sp.asin(sp.sin(T_S) / 2 + T_S / 5), lambda s: mpmath.asin(mpmath.sin(s) / 2 + s / 5)),
    (sp.acos(sp.cos(T_S) * 2 / 5), lambda s: mpmath.acos(mpmath.cos(s) * 2 / 5)),
    (sp.atan(2 * sp.sin(T_S) + T_S), lambda s: mpmath.atan(2 * mpmath.sin(s) + s)),
    ((3 + sp.cos(T_S)) ** sp.Rational(3, 2), lambda s: (3 + mpmath.cos(s)) ** 1.5),
    (1 / sp.sqrt(3 + sp.sin(2 * T_S)), lambda s: 1 / mpmath.sqrt(3 + mpmath.sin(2 * s))),
]


@pytest.fixture(scope="module")
def test_kernel():
    """A kernel emitted by derive/taylor.py for x_i' = f_i(t) (the functions above)."""
    from symtop_gen.derive.taylor import Decomposition, TaylorKernel
    xs = sp.symbols(f"x0:{len(FUNCS)}", real=True)

    def decomposed():
        d = Decomposition(xs, T_S, ())
        return d, [d.handle(f) for f, _ in FUNCS]

    k = TaylorKernel("k_test", decomposed=decomposed, state=xs, params=(), doc="test")
    src = k.render()
    assert {"sqrt", "asin", "atan"} <= set(k.counts)
    import types
    # run as plain Python (the emitted decorator made an identity): the recurrences are the test
    fake = types.SimpleNamespace(njit=lambda *a, **k: (lambda f: f))
    ns = {"math": math, "numba": fake}
    exec(src, ns)
    return ns["k_test"], k.n_rows


@pytest.mark.parametrize("t0", [0.3, -1.1])
def test_new_recurrences_match_mpmath(test_kernel, t0):
    kern, n_rows = test_kernel
    order = 20
    C = np.zeros((n_rows, order + 1))
    kern(t0, np.zeros(len(FUNCS)), np.zeros(1), order, C)
    mpmath.mp.dps = 40
    for i, (_, f) in enumerate(FUNCS):
        ser = mpmath.taylor(f, t0, order - 1)       # f^[k], k = 0..order-1
        for k in range(order):
            want = float(ser[k]) / (k + 1)          # x^[k+1] = f^[k] / (k + 1)
            assert C[i, k + 1] == pytest.approx(want, rel=1e-12, abs=1e-14 * max(1.0, abs(float(ser[0])))), (i, k)


# --------------------------------------------------------------------------------------------
# the partly lit kernel
# --------------------------------------------------------------------------------------------
def _plit_case():
    """FAME with the cone angle just above the Sun angle and enough nutation: the Sun angle
    swings across alpha (fully lit -> partly lit -> fully lit ...)."""
    w = 2 * math.pi / st.FAME_SPIN_PERIOD
    y0 = np.array([0.0, st.FAME_SUN_ANGLE, 0.0, 0.0, 3e-5, w])
    sc = st.FAME.replace(alpha=st.FAME_SUN_ANGLE + 2e-3, h=3.0)
    from symtop_gen.generated.constants import RADIATION_PRESSURE_1AU
    return sc, y0, np.array([0.0, 0.0, -1.0]), RADIATION_PRESSURE_1AU


def test_partly_lit_kernel_first_order_is_rhs_symtop_any():
    sc, y0, p_hat, P = _plit_case()
    w = np.array([-1e-6, 2 * math.pi / st.FAME_SPIN_PERIOD])
    pv = params_vector(sc, p_hat, P)
    pp = np.concatenate([pv[:N_P], w, pv[N_P:]])
    C = np.zeros((GPT.N_ROWS, 6))
    for theta in (sc.alpha + 1e-5, sc.alpha + 0.05, sc.alpha + 0.4):
        t = 123.4
        yp = np.array([0.7, theta, 2.1, 1e-4, -2e-5, w[1] * 1.01])
        ys = np.empty(6)
        GX.from_plain(t, yp, w, ys)
        GPT.taylor_partly_lit_z(t, ys, pp, 5, C)
        f = np.empty(6)
        GPL.rhs_symtop_any(t, yp, pv, f)
        want = np.array([f[0] - w[0], f[1], f[2] - w[1], f[3], f[4], f[5]])
        np.testing.assert_allclose(C[:6, 1], want, rtol=1e-12, atol=1e-22)
        # second order: d/dt of the RHS along the flow, by a central difference
        h = 1e-3
        fs = []
        for s in (-1, 1):
            ysh = ys + s * h * C[:6, 1] + h * h * C[:6, 2]
            Ch = np.zeros_like(C)
            GPT.taylor_partly_lit_z(t + s * h, ysh, pp, 2, Ch)
            fs.append(Ch[:6, 1])
        np.testing.assert_allclose(2 * C[:6, 2], (fs[1] - fs[0]) / (2 * h), rtol=1e-5, atol=1e-16)


# --------------------------------------------------------------------------------------------
# runs through the boundary
# --------------------------------------------------------------------------------------------
T_RUN = 1000.0


@pytest.fixture(scope="module")
def runs():
    sc, y0, p_hat, P = _plit_case()
    te = np.linspace(0.0, T_RUN, 21)
    a = st.simulate(sc, y0, T_RUN, p_hat, P, t_eval=te,
                    propagator=st.DOP853(rtol=1e-13, atol=1e-15, state="scaled"))
    b = st.simulate(sc, y0, T_RUN, p_hat, P, t_eval=te, propagator=st.Taylor())
    return sc, y0, p_hat, P, te, a, b


def test_crosses_and_agrees_with_dop853(runs):
    sc, y0, p_hat, P, te, a, b = runs
    assert b.status == 0 and "crossed the lit / partly-lit boundary 3 times" in b.message
    assert [c[1] for c in b.crossings] == ["partly_lit", "fully_lit", "partly_lit"]
    assert [c[1] for c in a.crossings] == [c[1] for c in b.crossings]
    # DOP853 at rtol 1e-13 is the less accurate of the two (~3e-11 rad here: see below), and a
    # state error of dtheta moves a crossing by dtheta / theta'
    for (ta, _), (tb, _) in zip(a.crossings, b.crossings):
        assert abs(ta - tb) < 1e-6
    np.testing.assert_allclose(b.t, te)
    assert np.max(np.abs(a.y - b.y)) < 1e-10
    assert b.drift["axial_rate"] < 1e-14
    assert b.drift["energy"] < 1e-12 and b.drift["L_p"] < 1e-13


def test_agrees_with_exact_solution(runs):
    sc, y0, p_hat, P, te, a, b = runs
    m = st.exact_motion(sc, y0, p_hat, P)
    assert m.regime == "crossing"
    ye = m.state(te)
    err = np.abs(b.y - ye).max(axis=1)
    assert err[:3].max() < 1e-12 and err[3:].max() < 1e-15, err
    # the crossings: Sun angle (= theta for p_hat = -Z) = alpha on the exact solution
    from scipy.optimize import brentq
    for tc, _ in b.crossings:
        g = lambda t: m.state(t)[1, 0] - sc.alpha  # noqa: E731
        t_exact = brentq(g, tc - 1e-3, tc + 1e-3, xtol=1e-13, rtol=1e-15)
        assert abs(t_exact - tc) < 1e-9 * max(1.0, tc)


@pytest.mark.parametrize("p_z", [-1.0, 1.0])
def test_starts_partly_lit(p_z):
    """From a partly lit state; p_hat = +Z with the mirrored state (theta -> pi - theta: the
    same Sun angle) as well as -Z."""
    sc, y0, p_hat, P = _plit_case()
    p_hat = np.array([0.0, 0.0, p_z])
    y = y0.copy()
    y[1] = sc.alpha + 1e-3 if p_z < 0 else math.pi - sc.alpha - 1e-3
    a = st.simulate(sc, y, 300.0, p_hat, P, propagator=st.DOP853(rtol=1e-13, atol=1e-15,
                                                                   state="scaled"))
    b = st.simulate(sc, y, 300.0, p_hat, P, propagator=st.Taylor())
    assert b.status == 0 and a.status == 0
    assert [c[1] for c in a.crossings] == [c[1] for c in b.crossings]
    np.testing.assert_allclose(b.y_final, a.y_final, rtol=0, atol=1e-10)


def test_stop_mode_and_bad_option():
    sc, y0, p_hat, P = _plit_case()
    r = st.simulate(sc, y0, 300.0, p_hat, P, propagator=st.Taylor(partly_lit="stop"))
    assert r.stop_reason == "shield_partly_lit" and not r.crossings
    with pytest.raises(ValueError, match="partly_lit"):
        st.Taylor(partly_lit="sometimes")
    assert BRIDGE_MARGIN > 0


def _turned(y0, beta):
    """(Q, p_hat, y0 in the frame turned by beta about X): the same motion with p_hat off Z."""
    from symtop_gen.models.pole_frame import state_to_pole
    c, s = math.cos(beta), math.sin(beta)
    Q = np.array([[1.0, 0.0, 0.0], [0.0, c, s], [0.0, -s, c]])      # new components = Q old
    return Q, Q @ np.array([0.0, 0.0, -1.0]), state_to_pole(y0, Q)


@pytest.mark.parametrize("beta", [1e-4, 0.7, 2.5])
def test_p_hat_off_the_z_axis_runs_in_the_pole_frame(beta):
    """With p_hat off Z the forms run in p_hat's pole frame: the crossing times are those of the
    same motion with p_hat = -Z, and the state agrees with the exact solution, phi and psi on
    the reference frame's continuous branch."""
    sc, y0, p_z, P = _plit_case()
    y0 = y0.copy()
    y0[0], y0[2] = 0.3, 0.2
    _, p_hat, y0n = _turned(y0, beta)
    te = np.linspace(0.0, 3000.0, 7)
    rz = st.simulate(sc, y0, 3000.0, p_z, P, t_eval=te, propagator=st.Taylor())
    rn = st.simulate(sc, y0n, 3000.0, p_hat, P, t_eval=te, propagator=st.Taylor())
    assert rn.status == 0 and len(rn.crossings) == len(rz.crossings) >= 5, rn.message
    assert [c[1] for c in rn.crossings] == [c[1] for c in rz.crossings]
    dt = np.abs(np.array([c[0] for c in rn.crossings]) - [c[0] for c in rz.crossings])
    assert dt.max() < 1e-8, dt
    d = np.abs(st.exact_motion(sc, y0n, p_hat, P).state(te) - rn.y).max(axis=1)
    assert d[:3].max() < 1e-11 and d[3:].max() < 1e-14, d
    assert np.max(np.abs(rn.y[:, 0] - y0n)) < 1e-13


def test_p_hat_off_the_z_axis_stop_mode_and_refusals():
    """partly_lit="stop" keeps the fully lit form (it stops at the boundary) and refuses a
    partly lit start by name; a nutation band that reaches the reference Z axis is refused by
    name, since phi and psi have no branch to follow there."""
    sc, y0, _, P = _plit_case()
    e = 1e-4
    p_hat = np.array([math.sin(e), 0.0, -math.cos(e)])
    r = st.simulate(sc, y0, 300.0, p_hat, P, propagator=st.Taylor(partly_lit="stop"))
    assert r.status == 1 and r.stop_reason == "shield_partly_lit" and not r.crossings
    y = y0.copy()
    y[1] = sc.alpha + 1e-2
    with pytest.raises(ValueError, match="y0 / p_hat: the shield is not fully lit"):
        st.simulate(sc, y, 300.0, p_hat, P, propagator=st.Taylor(partly_lit="stop"))
    _, p_hat, y0n = _turned(y0, -y0[1])         # the axis starts near the new Z axis
    with pytest.raises(ValueError, match="pole frame.*nutation band"):
        st.simulate(sc, y0n, 300.0, p_hat, P, propagator=st.Taylor())


def _reach_forms():
    """Every Taylor form that declares event_reach: the fixed-Sun forms through the partly lit
    range (p_hat = -Z and +Z), the fixed-Sun fully lit form, the Sun-line forms (circular and
    Kepler orbits), a shape's piece (fixed Sun, Sun line)."""
    from symtop_gen.models import sunline as SL
    from symtop_gen.models.scaled import partly_lit_taylor_forms, taylor_form
    sc, y0, _, P = _plit_case()
    w = np.array([1e-5, 5e-3])
    out = {}
    for p_z in (-1.0, 1.0):
        y = y0.copy()
        if p_z > 0:
            y[1] = math.pi - y[1]
        forms, _ = partly_lit_taylor_forms(sc, y, np.array([0.0, 0.0, p_z]), P, 20, w)
        out.update({f"{k}, p_z = {p_z:+g}": f for k, f in forms.items()})
    out["fully lit only"] = taylor_form(sc, y0, np.array([0.0, 0.0, -1.0]), P, 20, w)
    for orbit, e in (("circular", None), ("kepler", 0.0167)):
        orb = SL.orbit_vector(orbit, e, 0.9, None)
        out[f"Sun line, {orbit}"] = SL.taylor_form(st.FAME, y0, np.array([0.0, 0.0, -1.0]), P,
                                                   orb, w)
    from symtop_gen.models import shape_presets as SP
    from symtop_gen.models import shape_taylor as STY
    disk = SP.gaia_like_sunshield()
    block = np.array([-0.9, -0.2, 0.3, -1.1])           # a piece (lo, hi, a0, a1)
    out["shape piece, fixed Sun"] = STY.fixed_sun_taylor_form(
        disk, y0, np.array([0.0, 0.0, -1.0]), P, block, STY.event_names([block], 0), 20, w)
    orb = SL.orbit_vector("circular", None, 0.0, None)
    out["shape piece, Sun line"] = STY.sunline_taylor_form(
        disk, y0, np.array([0.0, 0.0, -1.0]), P, orb, block, STY.event_names([block], 0), w)
    return out


@pytest.mark.parametrize("name", list(_reach_forms()))
def test_event_reach_declarations_hold(name):
    """Each form declares the rows its events depend on and their Lipschitz constant (the Taylor
    core skips its event samples on that promise): at random pairs of states, differing in every
    row, |g(y1) - g(y2)| <= lipschitz * max over those rows of |y1 - y2|."""
    tf = _reach_forms()[name]
    assert tf.event_reach, name
    rows, lip = tf.event_reach
    rng = np.random.default_rng(3)
    n_ev = len(tf.event_names)
    g1, g2 = np.empty(n_ev), np.empty(n_ev)
    scale = np.array([3.0, 0.5, 3.0, 1e-3, 1e-3, 1e-3, 1.0])[:tf.y0.size]
    worst = 0.0
    for _ in range(3000):
        y1 = tf.y0 + rng.normal(size=tf.y0.size) * scale
        y2 = y1 + rng.normal(size=tf.y0.size) * rng.choice([1e-6, 1e-3, 0.3])
        y1[1], y2[1] = (float(np.clip(v, 1e-3, math.pi - 1e-3)) for v in (y1[1], y2[1]))
        tf.events(rng.uniform(0, 1e6), y1, tf.params, g1)
        tf.events(rng.uniform(0, 1e6), y2, tf.params, g2)
        worst = max(worst, float(np.max(np.abs(g1 - g2)))
                    - lip * max(abs(y1[r] - y2[r]) for r in rows))
    assert worst <= 1e-14, (name, worst)


def test_short_excursions_across_the_boundary_are_seen():
    """A nutation that pokes past alpha for ~4 s each period (steps ~30-100 s): every crossing
    of the exact solution is reported (with samples at step / 8, 26 of the 194 were), and the
    fully lit form alone stops at the first."""
    w = 2 * math.pi / 1200
    y0 = np.array([0.0, math.radians(35), 0.0, 0.0, 1e-5, w])
    P = RADIATION_PRESSURE_1AU
    sc = st.FAME
    for _ in range(4):                      # alpha just below the top of the nutation
        hi = st.exact_motion(sc, y0, [0, 0, -1.0], P).turning_points[1]
        sc = st.FAME.replace(alpha=hi - 3e-7)
    ex = st.exact_motion(sc, y0, [0, 0, -1.0], P)
    assert ex.regime == "crossing"
    T = 86400.0
    tt = np.linspace(0.0, T, 400001)
    above = ex.state(tt)[1] > sc.alpha
    n_exact = int(np.count_nonzero(np.diff(above.astype(int))))
    r = st.simulate(sc, y0, T, [0, 0, -1.0], P, propagator=st.Taylor())
    assert r.status == 0, r.message
    assert len(r.crossings) == n_exact > 150, (len(r.crossings), n_exact)
    # partly_lit="stop" (one fully lit form): the run stops at the first excursion
    t_first = tt[np.argmax(above)]
    rs = st.simulate(sc, y0, T, [0, 0, -1.0], P, propagator=st.Taylor(partly_lit="stop"))
    assert rs.stop_reason == "shield_partly_lit", rs.message
    assert abs(rs.t_final - r.crossings[0][0]) < 1e-6 and abs(rs.t_final - t_first) < 0.5
