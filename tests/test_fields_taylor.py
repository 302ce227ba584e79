"""st.Taylor under tabulated pressure fields (generated/taylor_fields.py, derive/taylor_fields.py;
runtime symtop_gen.models.fields_taylor).

The recurrences are checked against the Taylor series of the derivation's own SymPy expressions
computed independently (tests/test_taylor.py's mpmath Picard iteration, with each field's
pressure and normalized direction expanded here from the grid values), their first
coefficients against models.fields' right-hand side, the cell polynomials against the
interpolation the right-hand side evaluates, and whole runs against DOP853."""
import math

import mpmath
import numpy as np
import pytest
import sympy as sp

import symtop_gen as st
from symtop_gen.environment.noise import cell_polynomial, interp_uniform, interp_uniform_cubic
from symtop_gen.environment.pressure import RadiationField, SolarWindField
from symtop_gen.generated import taylor_fields as GTF
from symtop_gen.models import fields as F
from symtop_gen.models import fields_taylor as FT

DAY = 86400.0
SPIN = 2 * math.pi / st.FAME_SPIN_PERIOD
Y0 = np.array([0.3, math.radians(40.0), 0.0, 0.0, 0.0, SPIN])


@pytest.fixture(scope="module")
def series():
    rad = RadiationField().realize(0.0, 4 * DAY, 600.0, seed=11)
    wind = SolarWindField().realize(0.0, 4 * DAY, 600.0, seed=12)
    return rad, wind


def _form(fields, cubic, y0=Y0):
    env = st.PressureFields(list(fields), cubic=cubic)
    system = st.Model(st.FAME, env).system(y0)
    w = np.array(system.extras["mean_rates"]())
    return system, system.extras["taylor"](20, w), w


# ------------------------------------------------------------------ the cell polynomials
@pytest.mark.parametrize("cubic", [True, False])
@pytest.mark.parametrize("n", [2, 3, 7])
def test_cell_polynomial_is_the_interpolant(cubic, n):
    rng = np.random.default_rng(n)
    t0, dt = 12.5, 37.0
    v = rng.normal(size=n)
    out = np.empty(4)
    for i in range(n - 1):
        cell_polynomial(v, i, dt, n, cubic, out)
        for s in (0.0, 0.13, 0.5, 0.99, 1.0):
            t = t0 + (i + s) * dt
            tau = t - (t0 + i * dt)
            got = out[0] + tau * (out[1] + tau * (out[2] + tau * out[3]))
            want = (interp_uniform_cubic if cubic else interp_uniform)(t, t0, dt, v)
            assert abs(got - want) <= 1e-14 * max(1.0, np.abs(v).max()), (i, s, got, want)


def test_stops_are_the_next_grid_node(series):
    _, tf, _ = _form(series, True)
    nk = FT.N_KERNEL[2]
    for t, want in ((0.0, 600.0), (599.0, 600.0), (600.0, 1200.0), (1200.0 - 1e-5, 1200.0),
                    (1200.0 - 1e-8, 1800.0), (1234.5, 1800.0)):
        assert FT.stops_fields_2(t, 0.0, tf.params) == want, t
    assert FT.stops_fields_2(1199.0, 1.0 - 1e-10, tf.params) == 1800.0
    assert tf.params.size > nk


@pytest.mark.parametrize("m", [1, 2])
def test_events_from_the_cell_are_the_fields_events(series, m):
    """The Taylor form's events read each field from the cell set_cells wrote (no second
    interpolation): the same values as models.fields' events_fields at the plain angles, in the
    cell and at its end node; before any cell is set, events_fields itself."""
    _, tf, w = _form(series[:m], True)
    nk = FT.N_KERNEL[m]
    ev = getattr(FT, f"events_fields_{m}")
    rng = np.random.default_rng(5 + m)
    a, b, plain = np.empty(3), np.empty(3), np.empty(6)
    p = tf.params.copy()
    y = np.array([0.2, 0.7, 0.1, 1e-5, 1e-5])
    ev(0.0, y, p, a)                            # no cell set yet: the fallback
    plain[:3] = (y[0], y[1], y[2])
    F.events_fields(0.0, plain, p[nk:], b)
    np.testing.assert_array_equal(a, b)
    for _ in range(20):
        t = rng.uniform(0.0, 3.5 * DAY)
        t_c = 600.0 * math.floor(t / 600.0)
        FT.set_cells(t_c + 1.0, p, nk)                    # the step's cell, set by its start
        y = np.array([rng.normal(), rng.uniform(0.3, 1.2), rng.normal(), 1e-5, 1e-5])
        for tt in (t, t_c + 600.0):                       # inside, and the cell's end node
            ev(tt, y, p, a)
            plain[:3] = (y[0] + w[0] * tt, y[1], y[2] + w[1] * tt)
            F.events_fields(tt, plain, p[nk:], b)
            np.testing.assert_allclose(a, b, rtol=1e-12, atol=1e-14)


# ------------------------------------------------------------------ the recurrences
def _series_of_field(a, tc, t, n):
    """mpmath series in (t' - t) of the cell polynomials a (P, X, Y, Z rows of 4) at t: P and
    the normalized direction."""
    def poly(c):
        # the polynomial in tau = t' - tc, re-expanded about t (binomial shift), truncated
        tau0 = mpmath.mpf(t) - mpmath.mpf(tc)
        out = [mpmath.mpf(0)] * n
        for j in range(4):
            for k in range(min(j, n - 1) + 1):
                out[k] += mpmath.mpf(a[c][j]) * mpmath.binomial(j, k) * tau0 ** (j - k)
        return out

    from test_taylor import _compose, _mul
    P = poly(0)
    q = [poly(c) for c in (1, 2, 3)]
    s = [mpmath.fsum(x) for x in zip(*(_mul(qc, qc) for qc in q))]
    inv = _compose(s, [mpmath.binomial(-0.5, m) * s[0] ** (-0.5 - m) for m in range(n)])
    return [P] + [_mul(qc, inv) for qc in q]


@pytest.fixture(scope="module")
def derived():
    from symtop_gen.derive import taylor_fields as TF
    return TF


@pytest.mark.parametrize("m", [1, 2])
def test_kernel_reproduces_the_sympy_series(series, derived, m):
    import test_taylor as TT
    from symtop_gen.derive import symbols as S
    order = 6
    _, tf, w = _form(series[:m], True)
    rng = np.random.default_rng(m)
    nk = FT.N_KERNEL[m]
    exprs = derived.body_rate_form(m)
    for _ in range(2):
        t = rng.uniform(0.0, 3 * DAY)
        ys = np.array([rng.normal(), rng.uniform(0.4, 0.9), rng.normal(), 1e-4 * rng.normal(),
                       1e-4 * rng.normal()])
        p = tf.params.copy()
        # large pressures, so that the torque terms count in every coefficient
        for f in range(m):
            base = 2 + FT.PER_KERNEL_FIELD * f
            p[base:base + 2] *= 1e4
        C = np.full((GTF.N_ROWS, order + 1), np.nan)
        FT.set_cells(t, p, nk)
        getattr(GTF, f"taylor_fields_{m}")(t, ys, p[:nk], order, C)
        n = order + 1
        with mpmath.workdps(40):
            env = {s: TT._const(v, n) for s, v in zip(derived.params(m), p[:nk])}
            for f in range(m):
                base = 2 + FT.PER_KERNEL_FIELD * f
                a = p[base + 3:base + 19].reshape(4, 4)
                sers = _series_of_field(a, p[base + 2], t, n)
                for sym, ser in zip(derived.field_symbols(f)[1], sers):
                    env[sym] = ser
            x = [TT._const(v, n) for v in ys]
            for _ in range(order + 1):
                e2 = dict(env)
                e2.update(zip(derived.STATE, x))
                e2[S.t] = [mpmath.mpf(t), mpmath.mpf(1)] + [mpmath.mpf(0)] * (n - 2)
                memo = {}
                fs = [TT._eval_series(sp.sympify(e), e2, n, memo) for e in exprs]
                x = [[mpmath.mpf(v)] + [fs[i][k] / (k + 1) for k in range(order)]
                     for i, v in enumerate(ys)]
            ref = np.array([[float(c) for c in xi] for xi in x])
        scale = np.max(np.abs(ref), axis=1, keepdims=True)
        rel = np.abs(C[:5] - ref) / np.maximum(np.abs(ref), 1e-3 * scale)
        assert np.all(np.isfinite(C[:5]))
        assert rel.max() < 1e-11, (m, rel.max(), np.unravel_index(rel.argmax(), rel.shape))


def test_older_numba_runs_the_looped_kernels(series):
    order = min(n for ns in GTF.UNROLLED.values() for n in ns)
    m = next(iter(GTF.UNROLLED))
    k = FT.taylor_form(st.FAME, st.PressureFields(list(series[:m])), series[:m], Y0, 0.0,
                       np.zeros(2), order).kernel
    assert k is (getattr(FT, f"coeffs_fields_{m}_{order}") if FT.USE_UNROLLED
                 else getattr(FT, f"coeffs_fields_{m}"))


# the lowest unrolled order only: every order is written by the same generator, and each
# compiles for 20-35 s (numba 0.68; minutes before it, where the runtime does not use them)
@pytest.mark.skipif(not FT.USE_UNROLLED, reason="numba before 0.68: the unrolled kernels are "
                    "not used (they compile about ten times slower)")
@pytest.mark.parametrize("order", [min(n for ns in GTF.UNROLLED.values() for n in ns)])
def test_unrolled_kernels_are_the_looped_ones(series, order):
    rng = np.random.default_rng(order)
    for m, orders in GTF.UNROLLED.items():
        if order not in orders:
            continue
        _, tf, _ = _form(series[:m], True)
        nk = FT.N_KERNEL[m]
        for _ in range(3):
            t = rng.uniform(0.0, 3 * DAY)
            ys = np.array([rng.normal(), rng.uniform(0.4, 0.9), rng.normal(), 1e-4 * rng.normal(),
                           1e-4 * rng.normal()])
            p = tf.params.copy()
            FT.set_cells(t, p, nk)
            a = np.full((GTF.N_ROWS, order + 1), np.nan)
            b = np.full((GTF.N_ROWS, order + 1), np.nan)
            getattr(GTF, f"taylor_fields_{m}")(t, ys, p[:nk], order, a)
            getattr(GTF, f"taylor_fields_{m}_{order}")(t, ys, p[:nk], order, b)
            np.testing.assert_allclose(b[:5], a[:5], rtol=1e-12, atol=1e-300)
        # and the run picks it
        assert FT.taylor_form(st.FAME, st.PressureFields(list(series[:m])), series[:m], Y0, 0.0,
                              np.zeros(2), order).kernel is getattr(FT, f"coeffs_fields_{m}_{order}")


@pytest.mark.parametrize("cubic", [True, False])
@pytest.mark.parametrize("m", [1, 2])
def test_first_coefficients_are_the_fields_rhs(series, m, cubic):
    system, tf, w = _form(series[:m], cubic)
    q = system.first.params
    rng = np.random.default_rng(7 * m + cubic)
    coeffs = getattr(FT, f"coeffs_fields_{m}")
    p = tf.params.copy()            # one parameter vector: a cell set by an earlier call is kept
    nk = FT.N_KERNEL[m]
    ts = rng.uniform(0.0, 3.9 * DAY, 10)
    ts = np.concatenate([ts, ts + 1.0, ts[::-1]])       # back to cells set before, and again
    for t in ts:
        y = np.array([rng.normal(), rng.uniform(0.4, 0.9), rng.normal(), 1e-5 * rng.normal(),
                      1e-5 * rng.normal(), SPIN * rng.uniform(0.9, 1.1)])
        ys = np.empty(5)
        GTF.from_plain_body(t, y, w, ys)
        p[nk - 1] = y[5] + y[3] * math.cos(y[1])        # this state's axial rate Omega_z
        C = np.empty((GTF.N_ROWS, 3))
        coeffs(t, ys, p, 2, C)
        f = np.empty(6)
        F.rhs_fields(t, y, q, f)
        # the kernel's state is (v, theta, u, Omega_x, Omega_y): its rates from the plain ones,
        # Omega_x = phi' sin(theta) sin(psi) + theta' cos(psi), Omega_y = phi' sin(theta) cos(psi)
        # - theta' sin(psi) (the body rate of R = Rz(psi) Rx(theta) Rz(phi)) differentiated
        ph, th, ps, dph, dth, dps = y
        s_t, c_t, s_p, c_p = math.sin(th), math.cos(th), math.sin(ps), math.cos(ps)
        np.testing.assert_allclose(ys[3:], [dph * s_t * s_p + dth * c_p,
                                            dph * s_t * c_p - dth * s_p], rtol=1e-14, atol=0)
        want = np.array([
            f[0] - w[0], f[1], f[2] - w[1],
            f[3] * s_t * s_p + dph * (c_t * dth * s_p + s_t * c_p * dps) + f[4] * c_p
            - dth * s_p * dps,
            f[3] * s_t * c_p + dph * (c_t * dth * c_p - s_t * s_p * dps) - f[4] * s_p
            - dth * c_p * dps])
        np.testing.assert_array_equal(C[:5, 0], ys)
        # phi' = (Omega_x sin(psi) + Omega_y cos(psi))/sin(theta) cancels: its rounding is
        # relative to the body rate
        np.testing.assert_allclose(C[:3, 1], want[:3], rtol=1e-12,
                                   atol=1e-13 * max(np.abs(want[:3]).max(), np.abs(ys[3:]).max()))
        np.testing.assert_allclose(C[3:5, 1], want[3:], rtol=1e-11,
                                   atol=1e-12 * np.abs(want[3:]).max())
        # the plain state back, psi' from Omega_z
        back = np.empty(6)
        GTF.to_plain_axial(t, ys, p[nk - 3:nk], back)
        np.testing.assert_allclose(back[:3], y[:3], rtol=0, atol=1e-12)    # psi = u + W_psi t
        # through the body rate, rotated by psi = u + W_psi t (its rounding, ~ulp(W_psi t))
        np.testing.assert_allclose(back[3:], y[3:], rtol=1e-13,
                                   atol=1e-12 * np.abs(y[3:5]).max())


# ------------------------------------------------------------------ whole runs
@pytest.mark.parametrize("cubic,limit", [(True, 2e-10), (False, 3e-9)])
def test_runs_agree_with_dop853(series, cubic, limit):
    env = st.PressureFields(list(series), cubic=cubic)
    te = np.linspace(0.0, 3 * DAY, 49)
    a = st.simulate(st.FAME, Y0, 3 * DAY, env, t_eval=te, propagator=st.Taylor(tol=1e-15))
    b = st.simulate(st.FAME, Y0, 3 * DAY, env, t_eval=te,
                    propagator=st.DOP853(rtol=1e-14, atol=1e-16))
    assert a.status == 0 and a.method == "taylor-scaled-fields", a.message
    d = np.abs(a.y - b.y)
    assert d[:3].max() < limit, d[:3].max(axis=1)
    assert a.drift["axial_rate"] < 1e-13
    # every grid cell starts a step: at least one step per 600 s
    assert a.n_steps >= 3 * DAY / 600.0


def test_three_fields_have_no_taylor_kernel(series):
    extra = SolarWindField().realize(0.0, 4 * DAY, 600.0, seed=13)
    env = st.PressureFields(list(series) + [extra])
    with pytest.raises(ValueError, match="Taylor"):
        st.simulate(st.FAME, Y0, DAY, env, propagator=st.Taylor())
