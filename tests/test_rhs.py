"""The generated right-hand side against the SymPy derivation, and conserved quantities."""
import numpy as np

import symtop_gen as st
from symtop_gen.verify.check import check_rhs_vs_sympy


def test_rhs_matches_sympy_evaluation():
    assert check_rhs_vs_sympy(n=20, seed=3) <= 1e-12


def test_rhs_shape_and_kinematic_rows(fame):
    sc, y0, p, P, w = fame
    y = y0 + np.array([0.1, 0.0, 0.2, 1e-5, 2e-6, 0.0])
    f = st.rhs(0.0, y, sc, p, P)
    assert f.shape == (6,)
    assert np.array_equal(f[:3], y[3:])


def test_axial_rate_constant_along_rhs(fame):
    """d/dt (psi' + phi' cos theta) = 0 for the shield torque (K_z = 0): memo eq. 20."""
    sc, y0, p, P, w = fame
    rng = np.random.default_rng(0)
    for _ in range(10):
        y = y0 + np.concatenate([rng.normal(scale=0.1, size=3), rng.normal(scale=1e-4, size=3)])
        f = st.rhs(0.0, y, sc, p, P)
        d = f[5] + f[3] * np.cos(y[1]) - y[3] * np.sin(y[1]) * y[4]
        assert abs(d) < 1e-15 * w
