"""Rotation matrices and the Euler-angle matrix, memo eqs. (6)-(12).

Every matrix here is a *frame* (passive) rotation: it takes the components of a fixed vector in
the old frame to its components in a frame turned counterclockwise by ``kappa`` about ``axis``
(memo, text after eq. 12).  They are all built from one definition, Rodrigues' formula for the
active rotation, transposed -- nothing is typed in element by element.
"""
from functools import lru_cache

import sympy as sp

from symtop_gen.derive import symbols as S


def skew(v):
    """The matrix [v]x with [v]x w = v x w."""
    return sp.Matrix([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])


def active_rotation(axis, angle):
    """Rodrigues: the matrix turning a vector by ``angle`` about the unit ``axis``."""
    n = sp.Matrix(axis)
    return (sp.cos(angle) * sp.eye(3) + (1 - sp.cos(angle)) * n * n.T
            + sp.sin(angle) * skew(n))


def frame_rotation(axis, angle):
    """Components in a frame turned counterclockwise by ``angle`` about ``axis``."""
    return active_rotation(axis, angle).T


def R_x(kappa):
    """memo eq. (9)."""
    return frame_rotation((1, 0, 0), kappa)


def R_y(kappa):
    """memo eq. (12)."""
    return frame_rotation((0, 1, 0), kappa)


def R_z(kappa):
    """memo eq. (8)."""
    return frame_rotation((0, 0, 1), kappa)


def R_euler(phi, theta, psi):
    """R(phi, theta, psi) = R_z(psi) R_x(theta) R_z(phi): ref-frame -> body components.

    memo eqs. (6), (7), (10)."""
    return R_z(psi) * R_x(theta) * R_z(phi)


@lru_cache(maxsize=None)
def R_body():
    """memo eq. (10): R_euler in the shared symbols."""
    return R_euler(S.phi, S.theta, S.psi)


def R_ref_from_fixed(lam):
    """memo eq. (11): fixed [X, Y, Z] -> rotating [xi, eta, zeta] components."""
    return R_y(lam)
