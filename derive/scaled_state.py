"""A better-scaled state for long runs: the mean rates of phi and psi taken out (beyond the memo).

Over a mission year a 20-minute spinner's psi grows to ~1.6e5 rad and phi (10-day precession) to
~230 rad.  In the error norm of an adaptive integrator (atol + rtol |y_i|) such angles swamp the
others, and their round-off grows with their size.  With constant mean rates W_phi (the fast-top
precession rate, memo eq. 57) and W_psi (the spin rate left by the axial integral, memo eq. 20:
psi' = Omega_z - phi' cos(theta)), the state

    y_s = (v, theta, u, v', theta', u'),   phi = v + W_phi t,   psi = u + W_psi t,

stays small: v and u are the nutation-sized departures from uniform precession and spin.  Its
right-hand side is the memo's (eqs. 18, 51-54, as emitted in generated/symtop_rhs.py) with that
substitution made in SymPy; nothing else changes.
"""
import sympy as sp

from symtop_gen.derive import symbols as S

W_phi, W_psi = sp.symbols("W_phi W_psi", real=True)
v, u, dv, du = sp.symbols("v u dv du", real=True)
SCALED_STATE = (v, S.theta, u, dv, S.dtheta, du)
MEAN_RATES = (W_phi, W_psi)


def substitution():
    """Plain state in terms of the scaled one at time t."""
    return {S.phi: v + W_phi * S.t, S.psi: u + W_psi * S.t, S.dphi: dv + W_phi,
            S.dpsi: du + W_psi}


def to_plain():
    """(phi, theta, psi, phi', theta', psi') of the scaled state at time t."""
    rep = substitution()
    return [sp.sympify(s).xreplace(rep) for s in S.ANGLES + S.RATES]


def from_plain():
    """The scaled state of the plain one at time t (the inverse of to_plain)."""
    return [S.phi - W_phi * S.t, S.theta, S.psi - W_psi * S.t, S.dphi - W_phi, S.dtheta,
            S.dpsi - W_psi]


def scaled_rhs(plain_rhs):
    """d y_s/dt from the plain d y/dt (6 expressions in derive.symbols' state):
    v' = phi' - W_phi, u' = psi' - W_psi, v'' = phi'', u'' = psi'', at the substituted state."""
    rep = substitution()
    out = [sp.sympify(e).xreplace(rep) for e in plain_rhs]
    return [out[0] - W_phi, out[1], out[2] - W_psi, out[3], out[4], out[5]]


def spin_mean_rate():
    """W_psi from the axial integral (memo eq. 20): Omega_z = psi' + phi' cos(theta) with
    phi' = W_phi, solved for psi'."""
    from symtop_gen.derive.kinematics import omega_body
    sol = sp.solve(sp.Eq(omega_body()[2].subs(S.dphi, W_phi), S.Om_z), S.dpsi)
    assert len(sol) == 1
    return sol[0]


def check_rows():
    """Symbolic checks: to_plain and from_plain are inverse; the scaled RHS is the time
    derivative of from_plain along the plain flow (for a generic plain RHS f)."""
    from symtop_gen.derive.verify import statement
    f = sp.symbols("f_0:6", real=True)
    back = [e.xreplace(dict(zip(S.ANGLES + S.RATES, to_plain()))) for e in from_plain()]
    # d/dt from_plain(t, y(t)) = d from_plain/dt + J f, at y = to_plain(y_s)
    fp = from_plain()
    st_ = S.ANGLES + S.RATES
    deriv = [sp.diff(e, S.t) + sum(sp.diff(e, s) * fi for s, fi in zip(st_, f)) for e in fp]
    return [
        statement("scaled-1", "scaled state: from_plain(to_plain(y_s)) = y_s",
                  sp.Matrix([sp.expand(b - s) for b, s in zip(back, SCALED_STATE)]),
                  "identically"),
        statement("scaled-2", "scaled RHS = d/dt of from_plain along the plain flow",
                  sp.Matrix([sp.expand(a - b) for a, b in zip(scaled_rhs(f), deriv)]),
                  "identically"),
        statement("scaled-3", "W_psi = Omega_z - W_phi cos(theta) from the axial integral "
                  "(memo eq. 20)", sp.Matrix([sp.expand(spin_mean_rate() - (S.Om_z - W_phi * sp.cos(S.theta)))]),
                  "identically"),
    ]
