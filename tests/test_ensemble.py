"""Tests for symtop_gen.propagators.ensemble: parallel ensembles are bit-identical to
member-by-member integrate() runs.  Generic ODEs only; no timings asserted."""
import numpy as np
import pytest
from numba import njit

from symtop_gen.propagators.ensemble import EnsembleResult, integrate_many, make_ensemble_solver
from symtop_gen.propagators.dop853 import integrate


@njit
def vdp(t, y, p, out):
    out[0] = y[1]
    out[1] = p[0] * (1.0 - y[0] ** 2) * y[1] - y[0]


@njit
def vdp_event(t, y, p, out):
    out[0] = p[1] - y[0]   # x rises through p[1]
    out[1] = y[1] + 50.0   # v falls through -50 (rare)


RTOL, ATOL = 1e-10, 1e-12


def _members(N, seed=0):
    rng = np.random.default_rng(seed)
    y0s = rng.normal(scale=1.5, size=(N, 2))
    params = np.column_stack([rng.uniform(0.2, 5.0, N), rng.uniform(0.5, 3.0, N)])
    return y0s, params


def _assert_member_equal(ens, i, r, t_eval):
    k = ens.n_filled[i]
    assert ens.status[i] == r.status
    assert ens.n_steps[i] == r.n_steps
    assert ens.n_rhs[i] == r.n_rhs
    assert ens.n_rejected[i] == r.n_rejected
    assert ens.event_index[i] == r.event_index
    np.testing.assert_array_equal(ens.t_event[i], r.t_event)
    assert ens.t_final[i] == r.t_final
    np.testing.assert_array_equal(ens.y_final[i], r.y_final)     # bit-identical
    np.testing.assert_array_equal(ens.y[i, :, :k], r.y)          # bit-identical
    np.testing.assert_array_equal(t_eval[:k], r.t)
    assert np.all(np.isnan(ens.y[i, :, k:]))


def test_ensemble_bit_identical_to_member_by_member():
    N = 40
    y0s, params = _members(N)
    t_eval = np.linspace(0.0, 15.0, 61)
    ens = integrate_many(vdp, y0s, params[:, :1], 15.0, t_eval, RTOL, ATOL)
    assert isinstance(ens, EnsembleResult) and len(ens) == N
    assert ens.y.shape == (N, 2, 61)
    assert np.all(ens.status == 0) and np.all(ens.success)
    assert np.all(ens.n_filled == 61)
    for i in range(N):
        r = integrate(vdp, y0s[i], (0.0, 15.0), params[i, :1], RTOL, ATOL, t_eval=t_eval)
        _assert_member_equal(ens, i, r, t_eval)
        assert ens.member(i).message == r.message


def test_ensemble_with_events_and_failures_bit_identical():
    N = 30
    y0s, params = _members(N, seed=3)
    t_eval = np.linspace(0.0, 10.0, 41)
    ens = integrate_many(vdp, y0s, params, 10.0, t_eval, 1e-9, 1e-11,
                         events=vdp_event, n_events=2, event_names=["x_high", "v_low"],
                         max_steps=60)
    # a mix of outcomes is what this test is about
    assert {1, -2} <= set(ens.status.tolist())
    for i in range(N):
        r = integrate(vdp, y0s[i], (0.0, 10.0), params[i], 1e-9, 1e-11, t_eval=t_eval,
                      events=vdp_event, n_events=2, event_names=["x_high", "v_low"],
                      max_steps=60)
        _assert_member_equal(ens, i, r, t_eval)
        m = ens.member(i)
        assert m.message == r.message and m.event_name == r.event_name
    fired = ens.status == 1
    assert np.all(ens.t_event[fired] == ens.t_final[fired])
    assert np.all(ens.event_index[~fired] == -1)


def test_ensemble_progress_bar_and_chunks_give_same_result(capsys):
    N = 25
    y0s, params = _members(N, seed=7)
    t_eval = np.linspace(0.0, 5.0, 11)
    ref = integrate_many(vdp, y0s, params[:, :1], 5.0, t_eval, RTOL, ATOL)
    for chunk in (None, 1, 4, 100):
        ens = integrate_many(vdp, y0s, params[:, :1], 5.0, t_eval, RTOL, ATOL,
                             progress=True, chunk=chunk)
        np.testing.assert_array_equal(ens.y, ref.y)
        np.testing.assert_array_equal(ens.y_final, ref.y_final)
        np.testing.assert_array_equal(ens.n_steps, ref.n_steps)
    err = capsys.readouterr().err
    assert "integrate_many" in err and f"{N}/{N}" in err


def test_ensemble_broadcast_params_and_no_t_eval():
    N = 8
    y0s, _ = _members(N, seed=11)
    ens = integrate_many(vdp, y0s, np.array([2.5]), 4.0, None, RTOL, ATOL)
    assert ens.y.shape == (N, 2, 0)
    for i in range(N):
        r = integrate(vdp, y0s[i], (0.0, 4.0), [2.5], RTOL, ATOL)
        np.testing.assert_array_equal(ens.y_final[i], r.y_final)
        assert ens.n_steps[i] == r.n_steps


def test_ensemble_t0_keyword():
    y0s, params = _members(4, seed=5)
    t_eval = np.linspace(1.0, 3.0, 5)
    ens = integrate_many(vdp, y0s, params[:, :1], 3.0, t_eval, RTOL, ATOL, t0=1.0)
    for i in range(4):
        r = integrate(vdp, y0s[i], (1.0, 3.0), params[i, :1], RTOL, ATOL, t_eval=t_eval)
        _assert_member_equal(ens, i, r, t_eval)


def test_ensemble_solver_cached():
    assert make_ensemble_solver(vdp) is make_ensemble_solver(vdp)


@pytest.mark.parametrize("kw,match", [
    (dict(params=np.ones((3, 1))), r"params must have shape \(N, m\) with N=4"),
    (dict(params=np.full((4, 1), np.nan)), r"params must contain only finite values"),
    (dict(y0s=np.ones(4)), r"y0s must be a 2-D array"),
    (dict(t_end=-1.0), r"t_end > t0 \(backward integration is not supported\)"),
    (dict(t_eval=[0.0, 2.0]), r"t_eval values must lie within t_span"),
    (dict(rtol=2.0), r"rtol must be in the open interval \(0, 1\)"),
    (dict(atol=0.0), r"atol must be finite and > 0"),
    (dict(chunk=0), r"chunk must be an integer >= 1"),
])
def test_ensemble_validation(kw, match):
    args = dict(rhs=vdp, y0s=np.ones((4, 2)), params=np.ones((4, 1)), t_end=1.0,
                t_eval=[0.0, 0.5], rtol=RTOL, atol=ATOL)
    args.update(kw)
    with pytest.raises(ValueError, match=match):
        integrate_many(**args)
