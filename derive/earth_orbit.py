"""Earth's orbit for the Sun-line frame: lambda', lambda'' and (1 AU / r)^2 (beyond the memo).

A Keplerian ellipse of semi-major axis a = 1 AU and eccentricity e, mean motion n (2 pi per
sidereal year; perihelion precession neglected), mean anomaly M = n t + M_0.  Everything is
derived from the ellipse parametrised by the eccentric anomaly E and Kepler's equation:

* position in the orbital plane  (x, y) = a (cos E - e, sqrt(1 - e^2) sin E), Sun at the focus;
* Kepler's equation  M = E - e sin E,  so E' = n / (1 - e cos E) (differentiated, not typed);
* r = |(x, y)| = a (1 - e cos E) (checked), and the focal equation r = a (1 - e^2)/(1 + e cos nu);
* the Sun-line rate lambda' = nu' = (x y' - y x') / r^2 = n sqrt(1 - e^2) / (1 - e cos E)^2,
  i.e. r^2 lambda' = n a^2 sqrt(1 - e^2) constant (Kepler's second law, checked);
* lambda'' = d lambda'/dE * E';
* the pressure scale (a / r)^2 = 1 / (1 - e cos E)^2 (a = 1 AU);
* the true anomaly in the continuous form nu = E + 2 atan(b sin E / (1 - b cos E)),
  b = e / (1 + sqrt(1 - e^2)) (checked: d nu/dE = sqrt(1 - e^2)/(1 - e cos E));
* E(M) by Newton's method on Kepler's equation, unrolled NEWTON_ITERATIONS times from the
  starter E_0 = M + e sin M, so that the emitted code is straight-line (the step is derived
  from f(E) = E - e sin E - M and f'(E)).  Valid for 0 <= e <= ECCENTRICITY_MAX (convergence to
  round-off there is a numerical check, see ``newton_convergence``).

e = 0 is the circular orbit: E = M, lambda' = n, lambda'' = 0, scale 1.
"""
from functools import lru_cache

import sympy as sp

from symtop_gen.derive import symbols as S

n_orb = sp.Symbol("n_orb", positive=True)
e_orb = sp.Symbol("e_orb", nonnegative=True)
M0 = sp.Symbol("M_0", real=True)
E_an = sp.Symbol("E", real=True)
M_an = sp.Symbol("M", real=True)
a_orb = sp.Symbol("a_orb", positive=True)

NEWTON_ITERATIONS = 4
ECCENTRICITY_MAX = 0.2
EARTH_ECCENTRICITY = 0.0167

_E_t = sp.Function("E", real=True)(S.t)


def position():
    """(x, y) in the orbital plane, Sun at the focus, x toward perihelion."""
    return sp.Matrix([a_orb * (sp.cos(E_an) - e_orb), a_orb * sp.sqrt(1 - e_orb ** 2) * sp.sin(E_an)])


def kepler_equation():
    """f(E) = E - e sin E - M (= 0)."""
    return E_an - e_orb * sp.sin(E_an) - M_an


@lru_cache(maxsize=None)
def eccentric_anomaly_rate():
    """E' from d/dt of Kepler's equation with M' = n."""
    f = kepler_equation().subs(E_an, _E_t).subs(M_an, n_orb * S.t + M0)
    dE = sp.solve(sp.Eq(f.diff(S.t), 0), _E_t.diff(S.t))[0]
    return sp.simplify(dE.subs(_E_t, E_an))


def radius():
    """r = a (1 - e cos E), from |position|."""
    p = position()
    r2 = sp.factor(sp.expand(sp.trigsimp(sp.expand(p.dot(p)))))
    r = sp.sqrt(r2)
    r = sp.simplify(sp.powdenest(r, force=True))
    return r


@lru_cache(maxsize=None)
def rates():
    """(lambda', lambda'', (a/r)^2) as functions of E, e, n."""
    p = position()
    dE = eccentric_anomaly_rate()
    v = p.diff(E_an) * dE
    r = a_orb * (1 - e_orb * sp.cos(E_an))
    dlam = sp.simplify((p[0] * v[1] - p[1] * v[0]) / r ** 2)
    ddlam = sp.simplify(dlam.diff(E_an) * dE)
    scale = sp.simplify((a_orb / r) ** 2)
    return dlam, ddlam, scale


def true_anomaly():
    """nu(E), continuous in E."""
    b = e_orb / (1 + sp.sqrt(1 - e_orb ** 2))
    return E_an + 2 * sp.atan(b * sp.sin(E_an) / (1 - b * sp.cos(E_an)))


def newton_step(E):
    """E - f(E)/f'(E) for Kepler's equation."""
    f = kepler_equation()
    return (E_an - f / f.diff(E_an)).subs(E_an, E)


def eccentric_anomaly(M, iterations=NEWTON_ITERATIONS):
    """E(M) by unrolled Newton iteration from E_0 = M + e sin M (an expression in M, e)."""
    E = M + e_orb * sp.sin(M)
    for _ in range(iterations):
        E = newton_step(E).subs(M_an, M)
    return E


def orbit_outputs():
    """(E, lambda - lambda(0), lambda', lambda'', (a/r)^2) at time t for a = 1 AU,
    M = n t + M_0; expressions in t, n, e, M_0."""
    E = eccentric_anomaly(n_orb * S.t + M0)
    E0 = eccentric_anomaly(M0)
    nu = true_anomaly()
    dlam, ddlam, scale = rates()
    at = lambda ex: ex.subs(E_an, E)  # noqa: E731
    return [E, at(nu) - nu.subs(E_an, E0), at(dlam), at(ddlam), at(scale)]


def check_rows():
    """Symbolic checks of the orbit formulas (derive/registry.py CHECK_ROWS)."""
    from symtop_gen.derive.verify import Row, equal, statement
    dlam, ddlam, scale = rates()
    rows = []
    r = a_orb * (1 - e_orb * sp.cos(E_an))
    p = position()
    rows.append(statement("Kepler orbit", "|position|^2 = a^2 (1 - e cos E)^2",
                          sp.expand(sp.trigsimp(sp.expand(p.dot(p) - r ** 2))),
                          "holds identically"))
    rows.append(statement("Kepler orbit", "E' = n / (1 - e cos E) (Kepler's equation)",
                          eccentric_anomaly_rate() - n_orb / (1 - e_orb * sp.cos(E_an)),
                          "holds identically"))
    rows.append(statement("Kepler orbit", "r^2 lambda' = n a^2 sqrt(1 - e^2) (Kepler II)",
                          sp.simplify(r ** 2 * dlam - n_orb * a_orb ** 2 * sp.sqrt(1 - e_orb ** 2)),
                          "areal velocity constant"))
    nu = true_anomaly()
    dnu = sp.diff(nu, E_an)
    ok, how = equal(dnu, sp.sqrt(1 - e_orb ** 2) / (1 - e_orb * sp.cos(E_an)),
                    point_subs={e_orb: sp.Rational(1, 7)})
    rows.append(Row("Kepler orbit", "d nu/dE = sqrt(1 - e^2)/(1 - e cos E) (continuous nu; at e = 1/7)",
                    "agrees" if ok else "erratum", how or "differs"))
    focal = a_orb * (1 - e_orb ** 2) / (1 + e_orb * sp.cos(nu))
    ok, how = equal(focal, r, point_subs={e_orb: sp.Rational(1, 5)})
    rows.append(Row("Kepler orbit", "r = a (1 - e^2)/(1 + e cos nu) (focal equation; at e = 1/5)",
                    "agrees" if ok else "erratum", how or "differs"))
    circ = [sp.simplify(x.subs(e_orb, 0)) for x in (dlam, ddlam, scale)]
    rows.append(statement("Kepler orbit", "e = 0: lambda' = n, lambda'' = 0, (a/r)^2 = 1",
                          sp.Matrix([circ[0] - n_orb, circ[1], circ[2] - 1]),
                          "circular orbit is the e = 0 case"))
    rows.append(statement("Kepler orbit", "e = 0: unrolled Newton gives E = M",
                          sp.simplify(eccentric_anomaly(M_an).subs(e_orb, 0) - M_an),
                          "holds identically"))
    return rows


def newton_convergence(e_max=ECCENTRICITY_MAX, n=20001):
    """max over M in [0, 2 pi) and e in {e_max/4, e_max/2, e_max} of |E - e sin E - M| after
    the unrolled iteration (float64), in units of eps * (1 + |M|)."""
    import numpy as np
    f = sp.lambdify((M_an, e_orb), eccentric_anomaly(M_an), "numpy")
    M = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
    worst = 0.0
    for e in (e_max / 4, e_max / 2, e_max):
        E = f(M, e)
        res = np.abs(E - e * np.sin(E) - M) / (np.finfo(float).eps * (1 + np.abs(M)))
        worst = max(worst, float(res.max()))
    return worst
