"""The Taylor method on the Sun-line model (generated/taylor_sunline.py, derive/taylor_sunline.py).

References not built from the Taylor derivation: the compiled DOP853 on generated
rhs_symtop_sunline (the orbit from Newton's method on Kepler's equation at every call), SciPy's
root of Kepler's equation with the half-angle formula of the true anomaly, and central
differences of rhs_symtop_sunline along the flow.
"""
import math

import numpy as np
import pytest
from scipy.optimize import brentq

import symtop_gen as st
from symtop_gen.generated import sunline as GL
from symtop_gen.generated import taylor_sunline as GTS
from symtop_gen.generated.constants import SIDEREAL_YEAR
from symtop_gen.models.shield import N_P
from symtop_gen.models.sunline import N_SP, orbit_vector, params_vector_sunline

DAY = 86400.0
Z = np.array([0.0, 0.0, -1.0])
TILTED = np.array([0.08, -0.05, -1.0]) / np.linalg.norm([0.08, -0.05, -1.0])
E_ORB, M0 = 0.0167, 0.9
N_ORB = 2 * math.pi / SIDEREAL_YEAR
TIGHT = dict(rtol=1e-14, atol=1e-16, state="scaled")


def true_anomaly_kepler(t, e=E_ORB, M_0=M0):
    """nu(t): Kepler's equation E - e sin E = n t + M_0 by SciPy's brentq, then the half-angle
    formula tan(nu/2) = sqrt((1 + e)/(1 - e)) tan(E/2), continued across the branches."""
    M = N_ORB * t + M_0
    E = brentq(lambda x: x - e * math.sin(x) - M, M - 1.0, M + 1.0, xtol=1e-15, rtol=1e-15)
    k = math.floor((E + math.pi) / (2 * math.pi))
    Er = E - 2 * math.pi * k
    return 2 * math.atan(math.sqrt((1 + e) / (1 - e)) * math.tan(Er / 2)) + 2 * math.pi * k


def env(orbit, p_hat=Z, P=None, **kw):
    from symtop_gen.generated.constants import RADIATION_PRESSURE_1AU
    if orbit == "kepler":
        kw = dict(dict(eccentricity=E_ORB, mean_anomaly0=M0), **kw)
    return st.SunLine(p_hat, RADIATION_PRESSURE_1AU if P is None else P, orbit=orbit, **kw)


@pytest.mark.parametrize("orbit, p_hat, days, bound", [
    ("circular", Z, 3, 1e-11),
    ("kepler", Z, 3, 1e-11),
    ("kepler", TILTED, 1, 1e-11),
])
def test_agrees_with_dop853_on_the_plain_equations(fame, orbit, p_hat, days, bound):
    """Measured over 5 days: |Taylor - DOP853(rtol 1e-14)| <= 4.7e-13 rad (angles), 3e-15
    rad/s (rates) on both orbits and both kinds of p_hat; the bound allows a factor >= 20."""
    sc, y0, _, _, _ = fame
    T = days * DAY
    te = np.linspace(0.0, T, 7)
    m = env(orbit, p_hat)
    a = st.simulate(sc, y0, T, m, t_eval=te, propagator=st.DOP853(**TIGHT))
    b = st.simulate(sc, y0, T, m, t_eval=te, propagator=st.Taylor())
    assert a.status == 0 and b.status == 0 and b.stop_reason is None
    assert b.method == f"taylor-scaled-sunline-{orbit}" and b.order == 20
    # the first sample is the start converted to the kernels' state and back: y0 to round-off
    # (the body-rate Euler rates and from_plain_kepler's body rate round differently)
    np.testing.assert_allclose(b.y[:, 0], y0, rtol=4.5e-16, atol=1e-300)
    np.testing.assert_allclose(b.y[:3], a.y[:3], rtol=0, atol=bound)
    np.testing.assert_allclose(b.y[3:], a.y[3:], rtol=0, atol=bound * 1e-2)
    np.testing.assert_allclose(b.y_final, a.y_final, rtol=0, atol=bound)
    assert b.drift["axial_rate"] <= 1e-14           # K_z = 0: Omega_z is the kernels' constant


def _kernel_case(orbit, p_hat, rng):
    """(kernel name, t, kernel state, kernel params, plain state, plain params, W).  The plain
    state is built here: phi = v + W_phi t, psi = u + W_psi t, phi' = v' + W_phi and psi' from
    the axial body rate, Omega_z = psi' + phi' cos(theta) + lambda' (R e_Y)_z with
    (R e_Y)_z = -sin(theta) cos(phi) for R = Rz(psi) Rx(theta) Rz(phi)."""
    from symtop_gen.generated.constants import RADIATION_PRESSURE_1AU
    sc = st.FAME
    P = RADIATION_PRESSURE_1AU * rng.uniform(1e3, 1e4)        # large: the torque terms count
    e = E_ORB if orbit == "kepler" else None
    orb = orbit_vector(orbit, e, M0 if orbit == "kepler" else 0.0)
    W = np.array([rng.normal(scale=1e-5), 2 * math.pi / st.FAME_SPIN_PERIOD])
    Om_z = W[1] * rng.uniform(0.9, 1.1)
    t = rng.uniform(0.0, 30 * DAY)
    ys = np.array([rng.normal(), rng.uniform(0.5, 0.9), rng.normal(), 1e-4 * rng.normal(),
                   1e-4 * rng.normal()])
    s = np.empty(5)
    GL.orbit_state(t, orb, s)
    phi, th, dphi = ys[0] + W[0] * t, ys[1], ys[3] + W[0]
    y = np.array([phi, th, ys[2] + W[1] * t, dphi, ys[4],
                  Om_z - dphi * math.cos(th) + s[2] * math.sin(th) * math.cos(phi)])
    inv = np.empty(6)
    GL.invariants_sunline(y, sc.inertia, s[2], inv)
    assert abs(inv[0] - Om_z) <= 1e-15
    pv = params_vector_sunline(sc, p_hat, P, orb)
    pk = np.concatenate([pv[:N_P], W, orb[:2], [Om_z]])
    if orbit == "kepler":
        # the Kepler kernels' state: the inertial body rate (x, y) and the true anomaly
        nu = true_anomaly_kepler(t)
        Om, _ = _body_rate(y, np.zeros(6), s[2], 0.0)
        kys = np.empty(6)
        GTS.from_plain_kepler(t, y, pk, nu, kys)
        # the angles through psi = u + W_psi t and back: ulp(W_psi t) ~ 2e-12 rad
        np.testing.assert_allclose(kys[:3], ys[:3], rtol=0, atol=1e-11)
        np.testing.assert_allclose(kys[3:5], Om, rtol=1e-13, atol=1e-13 * np.abs(Om).max())
        assert kys[5] == nu
        ys = kys
    name = f"taylor_sunline_{orbit}" + ("_z" if p_hat[0] == p_hat[1] == 0.0 else "")
    return name, t, ys, pk, y, pv[:N_SP], W


def _rotation(phi, theta, psi):
    """R = Rz(psi) Rx(theta) Rz(phi), reference -> body (frame rotations)."""
    def rz(a):
        return np.array([[math.cos(a), math.sin(a), 0.0], [-math.sin(a), math.cos(a), 0.0],
                         [0.0, 0.0, 1.0]])
    c, s_ = math.cos(theta), math.sin(theta)
    return rz(psi) @ np.array([[1.0, 0.0, 0.0], [0.0, c, s_], [0.0, -s_, c]]) @ rz(phi)


def _body_rate(y, f, dlam, ddlam):
    """(Omega_x, Omega_y) of the plain Sun-line state y and their rates along its flow f: the
    Euler-angle body rate w = (phi' sin(theta) sin(psi) + theta' cos(psi), phi' sin(theta)
    cos(psi) - theta' sin(psi), phi' cos(theta) + psi') plus the frame's lambda' R e_Y, with
    d(R e_Y)/dt = -w x R e_Y."""
    ph, th, ps, dph, dth, dps = y
    st_, ct, sp_, cp = math.sin(th), math.cos(th), math.sin(ps), math.cos(ps)
    w = np.array([dph * st_ * sp_ + dth * cp, dph * st_ * cp - dth * sp_, dph * ct + dps])
    wdot = np.array([f[3] * st_ * sp_ + dph * (ct * dth * sp_ + st_ * cp * dps) + f[4] * cp
                     - dth * sp_ * dps,
                     f[3] * st_ * cp + dph * (ct * dth * cp - st_ * sp_ * dps) - f[4] * sp_
                     - dth * cp * dps])
    eY = _rotation(ph, th, ps)[:, 1]
    Om = w[:2] + dlam * eY[:2]
    Omdot = wdot + ddlam * eY[:2] - dlam * np.cross(w, eY)[:2]
    return Om, Omdot


@pytest.mark.parametrize("orbit", ["circular", "kepler"])
@pytest.mark.parametrize("p_hat", [Z, TILTED], ids=["z", "tilted"])
def test_first_coefficients_are_the_sunline_rhs(orbit, p_hat):
    """C[:, 1] = the plain rhs_symtop_sunline in the kernel's state (v' = phi' - W_phi, theta',
    u' = psi' - W_psi, then phi'', theta'' or, on the Kepler orbit, the body rate's
    (Omega_x', Omega_y') by the chain rule, typed here; nu' = lambda' of Newton's orbit),
    2 C[:, 2] = its time
    derivative along the flow (psi'' from rhs_symtop_sunline, the accelerations' by central
    differences, error O(h^2)); generated to_plain gives the state built here."""
    rng = np.random.default_rng(7 if orbit == "kepler" else 3)
    name, t, ys, pk, y, pp, W = _kernel_case(orbit, p_hat, rng)
    order = 6
    C = np.full((GTS.N_ROWS, order + 1), np.nan)
    getattr(GTS, name)(t, ys, pk, order, C)
    n = ys.size
    f = np.empty(6)
    GL.rhs_symtop_sunline(t, y, pp, f)
    orb = np.empty(5)
    GL.orbit_state(t, pp[N_P:], orb)
    kepler = orbit == "kepler"
    Om, Omdot = _body_rate(y, f, orb[2], orb[3])
    first = np.array([f[0] - W[0], f[1], f[2] - W[1]] + list(Omdot if kepler else f[3:5])
                     + [orb[2]] * (n - 5))
    yp = np.empty(6)
    getattr(GTS, f"to_plain_{orbit}")(t, ys, pk, yp)
    np.testing.assert_allclose(yp, y, rtol=1e-15, atol=1e-18)
    np.testing.assert_array_equal(C[:n, 0], ys)
    np.testing.assert_allclose(C[:n, 1], first, rtol=1e-12, atol=1e-12 * np.abs(first[3:5]).max())
    h = 1.0
    fp, fm = np.empty(6), np.empty(6)
    GL.rhs_symtop_sunline(t + h, y + h * f, pp, fp)
    GL.rhs_symtop_sunline(t - h, y - h * f, pp, fm)
    dacc = (fp[3:5] - fm[3:5]) / (2 * h)
    if kepler:                      # the body rate's second derivative, along the flow
        op, om = np.empty(5), np.empty(5)
        GL.orbit_state(t + h, pp[N_P:], op)
        GL.orbit_state(t - h, pp[N_P:], om)
        dacc = (_body_rate(y + h * f, fp, op[2], op[3])[1]
                - _body_rate(y - h * f, fm, om[2], om[3])[1]) / (2 * h)
    np.testing.assert_allclose(2 * C[:3, 2], f[3:], rtol=1e-12, atol=1e-25)
    np.testing.assert_allclose(2 * C[3:5, 2], dacc, rtol=0, atol=1e-4 * np.abs(dacc).max())
    if n == 6:
        np.testing.assert_allclose(2 * C[5, 2], orb[3], rtol=1e-12)


def test_true_anomaly_against_keplers_equation(fame):
    """The start anomaly, the orbit's rates at nu, and nu carried by the Kepler kernel over 60
    days, against Kepler's equation solved by SciPy (and Newton's orbit_state)."""
    from symtop_gen.propagators.taylor import make_taylor_solver, taylor_order
    for e, M_0 in ((E_ORB, M0), (0.2, -2.5), (0.05, 7.0)):
        assert abs(GTS.true_anomaly_start(M_0, e) - true_anomaly_kepler(0.0, e, M_0)) < 1e-14
    orb = orbit_vector("kepler", E_ORB, M0)
    out, ref = np.empty(3), np.empty(5)
    for t in (0.0, 40 * DAY, 200 * DAY):
        GTS.orbit_rates_nu(true_anomaly_kepler(t), orb[:2], out)
        GL.orbit_state(t, orb, ref)
        np.testing.assert_allclose(out, ref[2:], rtol=1e-12)
    sc, y0, _, _, _ = fame
    system = st.Model(sc, env("kepler")).system(y0)
    order = taylor_order(2.0 ** -52)
    tf = system.extras["taylor"](order, system.extras["mean_rates"]())
    from symtop_gen.models.sunline import taylor_kernel
    assert tf.y0.size == 6 and tf.kernel is taylor_kernel("taylor_sunline_kepler_z", order)
    core = make_taylor_solver(tf.kernel, tf.n_rows, tf.events, len(tf.event_names))
    T = 60 * DAY
    y_fin = np.empty(6)
    status, t_final, *_ = core(tf.y0, 0.0, T, tf.params, np.int64(order), np.ones(6),
                               np.empty(0), np.int64(10 ** 7), np.empty((6, 0)), y_fin)
    assert status == 0 and t_final == T
    assert abs(y_fin[5] - true_anomaly_kepler(T)) < 1e-12


def test_kepler_at_zero_eccentricity_is_the_circular_run(fame):
    sc, y0, _, _, _ = fame
    a = st.simulate(sc, y0, DAY, env("circular"), propagator=st.Taylor())
    b = st.simulate(sc, y0, DAY, env("kepler", eccentricity=0.0, mean_anomaly0=0.0),
                    propagator=st.Taylor())
    np.testing.assert_array_equal(a.y_final, b.y_final)


def test_event_stops_partly_lit(fame):
    sc, y0, p, P, w = fame
    sc2 = sc.replace(alpha=y0[1] + 1e-4, h=3.0)
    y = y0.copy()
    y[4] = 1e-5
    m = env("kepler")
    a = st.simulate(sc2, y, 3600.0, m, propagator=st.DOP853(**TIGHT))
    b = st.simulate(sc2, y, 3600.0, m, t_eval=np.linspace(0, 3600.0, 61),
                    propagator=st.Taylor())
    assert a.stop_reason == "shield_partly_lit"
    assert b.status == 1 and b.stop_reason == "shield_partly_lit"
    assert abs(b.t_final - a.t_final) < 1e-6
    assert b.t[-1] <= b.t_final and b.y.shape[1] == len(b.t) < 61


def test_what_has_no_sunline_kernel_is_refused_by_name(fame):
    sc, y0, _, _, _ = fame
    gb = st.GeneralSpacecraft.from_spacecraft(sc, I_x=100.0, I_y=110.0)
    with pytest.raises(ValueError, match="Taylor cannot run.*use DOP853"):
        st.simulate(gb, y0, DAY, env("circular"), propagator=st.Taylor())
    with pytest.raises(ValueError, match="Taylor cannot run.*'quaternion'"):
        st.simulate(sc, y0, DAY, env("circular"), propagator=st.Taylor(),
                    formulation="quaternion")


# the lowest unrolled order only: every order is written by the same generator (each compiles
# for 10-25 s with numba 0.68; before it the runtime keeps the looped kernels)
@pytest.mark.parametrize("order", [min(n for ns in GTS.UNROLLED.values() for n in ns)])
def test_unrolled_kernels_are_the_looped_ones(order):
    from symtop_gen.models.sunline import taylor_kernel
    from symtop_gen.propagators.taylor import USE_UNROLLED
    if not USE_UNROLLED:
        pytest.skip("numba before 0.68: the unrolled kernels are not used")
    rng = np.random.default_rng(order)
    for name, orders in GTS.UNROLLED.items():
        if order not in orders:
            continue
        orbit = GTS.KERNEL_ORBIT[name]
        for _ in range(3):
            kname, t, ys, pk, _, _, _ = _kernel_case(orbit, Z, rng)
            assert kname == name
            a = np.full((GTS.N_ROWS, order + 1), np.nan)
            b = np.full((GTS.N_ROWS, order + 1), np.nan)
            getattr(GTS, name)(t, ys, pk, order, a)
            getattr(GTS, f"{name}_{order}")(t, ys, pk, order, b)
            np.testing.assert_allclose(b[:ys.size], a[:ys.size], rtol=1e-12, atol=1e-300)
        assert taylor_kernel(name, order) is getattr(GTS, f"{name}_{order}")


def test_older_numba_runs_the_looped_kernels():
    from symtop_gen.models.sunline import taylor_kernel
    from symtop_gen.propagators.taylor import USE_UNROLLED
    for name, orders in GTS.UNROLLED.items():
        for order in orders:
            want = getattr(GTS, f"{name}_{order}") if USE_UNROLLED else getattr(GTS, name)
            assert taylor_kernel(name, order) is want
        assert taylor_kernel(name, max(orders) + 1) is getattr(GTS, name)
