"""Design figures of the fully lit, specular shield: the fast-top precession rate (memo eq. 57),
the nulling cone angle (eqs. 60-61) and the cone angle for a wanted precession period."""
import math

import numpy as np

from symtop_gen.generated import precession as GP
from symtop_gen.models.shield import _check_sc, body_direction, check_lit, sun_angle
from symtop_gen.models.spacecraft import check_pressure, check_theta, check_unit_vector, _finite


def nulling_angle(sc, tol=1e-13):
    """memo eqs. (60)-(61): the cone angle alpha (rad) nulling the precession, the root of
    G(alpha) = 0 nearest below pi/2.  Raises ValueError when there is none in (0, pi/2]."""
    _check_sc(sc)
    if sc.diffuse_cone or sc.diffuse_top:
        raise ValueError("sc: nulling_angle (memo eq. 61) is derived for the specular model; "
                         "diffuse_cone and diffuse_top must be 0")
    g = sc.geom[[0, 1, 2, 3, 4, 5]]
    out = np.empty(2)

    def f(al):
        GP.nulling_residual(al, g, out)
        return out[0], out[1]

    grid = np.linspace(math.pi / 2, 1e-6, 4001)
    prev, dprev = f(grid[0])
    # the closed end alpha = pi/2: a root there (e.g. h = 0 and a flat shield, G(pi/2) = 0
    # exactly) shows as a residual at round-off level, whatever its sign; accept it when the
    # Newton step to the root, |G/G'|, is within tol, or G is at round-off of its terms
    # (G' = 0 too).  Scale of the terms: (b - a)(a + b) max(|h|, a) (memo eq. 61).
    scale = (g[1] - g[0]) * (g[0] + g[1]) * max(abs(g[2]), g[0])
    if prev == 0.0 or abs(prev) <= tol * abs(dprev) or abs(prev) <= 64 * np.finfo(float).eps * scale:
        return math.pi / 2
    for lo, hi in zip(grid[1:], grid[:-1]):
        cur = f(lo)[0]
        if cur == 0.0 or (cur > 0) != (prev > 0):
            from scipy.optimize import brentq
            root = brentq(lambda al: f(al)[0], lo, hi, xtol=tol, rtol=4 * np.finfo(float).eps)
            return float(root)
        prev = cur
    raise ValueError("sc: no cone angle alpha in (0, pi/2] nulls the precession for this "
                     "geometry (G(alpha) of memo eq. 61 has no root there)")


def _design_inputs(sc, theta, spin_rate, p_hat, P, phi):
    """The validated inputs of a design figure: (theta, spin_rate, p_hat, P, phi)."""
    _check_sc(sc)
    theta = check_theta(theta)
    spin_rate = _finite("spin_rate", spin_rate)
    if spin_rate == 0.0:
        raise ValueError("spin_rate must be nonzero, rad/s (the fast-top result, memo eq. 57, "
                         "divides by it)")
    return theta, spin_rate, check_unit_vector("p_hat", p_hat), check_pressure(P), _finite("phi", phi)


def precession_rate(sc, theta, spin_rate, p_hat, P, phi=0.0):
    """memo eq. (57): the fast-top precession rate Omega_phi (rad/s) at inclination theta,
    node phi, spin rate Omega_psi = psi' (rad/s), for the fully lit shield (specular model).

    Raises ValueError naming the argument for invalid input, a zero spin_rate, a shield not
    fully lit at this Sun angle, or diffuse fractions (eq. 57 is the specular result)."""
    theta, spin_rate, p_hat, P, phi = _design_inputs(sc, theta, spin_rate, p_hat, P, phi)
    pb = body_direction(phi, theta, 0.0, p_hat)
    check_lit(sc, pb, name="theta, phi / p_hat")
    if sc.diffuse_cone or sc.diffuse_top:
        raise ValueError("sc: precession_rate (memo eq. 57) is derived for the specular model; "
                         "diffuse_cone and diffuse_top must be 0")
    return float(GP.precession_rate(theta, phi, spin_rate, sc.geom, sc.inertia, p_hat, P))


def cone_angle_for(sc, precession_period, theta, spin_rate, p_hat, P, phi=0.0, exact=False):
    """The cone angle alpha (rad) giving a wanted precession period (s) by memo eq. (57)
    (beyond the memo): the inverse of precession_rate in alpha.

    precession_period is signed: > 0 for precession in the sense of the flat shield's
    (alpha = pi/2), < 0 for the opposite sense; the nulling angle is the infinite-period case.
    Only shields fully lit at this Sun angle are considered (alpha above the Sun angle); of
    several solutions the one nearest pi/2 is returned.  ValueError when none exists.

    exact=True: on exact_precession_rate (the exact mean rate of the motion started at
    (phi, theta, 0, 0, 0, spin_rate)) instead of eq. (57); the search range is the same
    (alpha above the initial Sun angle), the nutation may reach the partly lit side (the exact
    motion handles it); cone angles where exact_motion refuses the motion count as no
    solution."""
    _check_sc(sc)
    T = _finite("precession_period", precession_period)
    if T == 0.0:
        raise ValueError("precession_period must be nonzero (s); use nulling_angle for an "
                         "infinite period")
    theta = check_theta(theta)
    spin_rate = _finite("spin_rate", spin_rate)
    if spin_rate == 0.0:
        raise ValueError("spin_rate must be nonzero")
    p_hat = check_unit_vector("p_hat", p_hat)
    P = check_pressure(P)
    if P == 0.0:
        raise ValueError("P must be > 0 N/m^2 for cone_angle_for: with no pressure there is no "
                         "precession to set")
    pb = body_direction(phi, theta, 0.0, p_hat)
    xi = sun_angle(pb)
    if xi >= math.pi / 2:
        raise ValueError("theta/p_hat: the flat top is unlit at this Sun angle "
                         f"({math.degrees(xi):.3f} deg >= 90 deg)")
    flat_sense = math.copysign(1.0, precession_rate(sc.replace(alpha=math.pi / 2), theta,
                                                   spin_rate, p_hat, P, phi))
    want = flat_sense * 2 * math.pi / T
    g = sc.geom.copy()

    def f(al):
        if exact:
            try:
                return exact_precession_rate(sc.replace(alpha=float(al)), theta, spin_rate,
                                             p_hat, P, phi) - want
            except ValueError:
                return math.nan
        g[3] = al
        return GP.precession_rate(theta, phi, spin_rate, g, sc.inertia, p_hat, P) - want

    lo_lim = xi + 1e-9
    grid = np.linspace(math.pi / 2, lo_lim, 401 if exact else 2001)
    prev = f(grid[0])
    if prev == 0.0:
        return math.pi / 2
    from scipy.optimize import brentq
    for lo, hi in zip(grid[1:], grid[:-1]):
        cur = f(lo)
        if math.isnan(cur) or math.isnan(prev):
            prev = cur
            continue
        if (cur > 0) != (prev > 0):
            return float(brentq(f, lo, hi, xtol=1e-14, rtol=4 * np.finfo(float).eps))
        prev = cur
    raise ValueError(
        f"precession_period: no cone angle alpha in ({math.degrees(xi):.3f}, 90] deg (fully lit at "
        f"this Sun angle) gives a precession period of {T:.6g} s; at this spin_rate, theta and P "
        f"the reachable rates span "
        f"[{np.nanmin([f(a) + want for a in grid]):.4g}, "
        f"{np.nanmax([f(a) + want for a in grid]):.4g}] rad/s "
        "(signed, flat-shield sense positive)")


# ---------------------------------------------------------------------------- exact figures
def _exact_start(sc, theta, spin_rate, p_hat, P, phi):
    theta, spin_rate, p_hat, P, phi = _design_inputs(sc, theta, spin_rate, p_hat, P, phi)
    from symtop_gen.models.exact import exact_motion
    return exact_motion(sc, np.array([phi, theta, 0.0, 0.0, 0.0, spin_rate]), p_hat, P)


def exact_precession_rate(sc, theta, spin_rate, p_hat, P, phi=0.0):
    """The exact mean precession rate (rad/s, beyond the memo): Delta phi / T per nutation
    period of the exact motion (symtop_gen.models.exact) started at
    y0 = (phi, theta, 0, 0, 0, spin_rate) -- axis at rest, spinning at psi' = spin_rate, the
    start the memo's eq. (57) describes to first order (the axis then precesses on a cycloid
    whose mean rate is eq. 57's plus O(Omega_phi / Omega_psi)).  phi is the node angle in the
    caller's frame for p_hat along +-Z, else the node about p_hat.  Specular and diffuse; any lit
    regime exact_motion supports (fully lit, partly lit, crossing alpha; the top lit).

    Raises ValueError as st.exact_motion for the state it builds."""
    return float(_exact_start(sc, theta, spin_rate, p_hat, P, phi).mean_precession_rate)


def exact_nutation(sc, theta, spin_rate, p_hat, P, phi=0.0):
    """(nutation period T (s), amplitude (theta_max - theta_min)/2 (rad)) of the exact motion
    started at (phi, theta, 0, 0, 0, spin_rate) (beyond the memo; cf. eq. 56's
    2 pi / ((1 - beta) Omega_psi) to first order).

    Raises ValueError as st.exact_motion for the state it builds."""
    ex = _exact_start(sc, theta, spin_rate, p_hat, P, phi)
    return float(ex.nutation_period), float(ex.nutation_amplitude)


EQ57_SUN_ANGLES_DEG = (5.0, 15.0, 25.0, 35.0, 45.0, 55.0, 65.0, 75.0)
EQ57_SPIN_PERIODS_MIN = (5.0, 20.0, 60.0, 240.0)


def eq57_error_table(sc=None, P=None, sun_angles_deg=EQ57_SUN_ANGLES_DEG,
                     spin_periods_min=EQ57_SPIN_PERIODS_MIN):
    """Rows (Sun angle deg, spin period min, eq. 57 rate, exact rate, relative error of eq. 57,
    Omega_phi/Omega_psi) for the spacecraft sc (default FAME) under pressure P (default 1 AU
    radiation pressure), p_hat = -Z, start (0, theta, 0, 0, 0, Omega_psi): eq. 57 against
    exact_precession_rate.  The memo's first-order claim: the relative error is of order
    Omega_phi / Omega_psi.  Sun angles where the nutation leaves the fully lit range are
    skipped.

    Raises ValueError as st.exact_motion for a state of the table it cannot solve."""
    from symtop_gen.models.spacecraft import FAME
    from symtop_gen.generated.constants import RADIATION_PRESSURE_1AU
    sc = FAME if sc is None else sc
    P = RADIATION_PRESSURE_1AU if P is None else P
    p_hat = np.array([0.0, 0.0, -1.0])
    rows = []
    for xi in sun_angles_deg:
        for Tm in spin_periods_min:
            w = 2 * math.pi / (Tm * 60.0)
            th = math.radians(xi)
            try:
                ex = exact_precession_rate(sc, th, w, p_hat, P)
                e57 = precession_rate(sc, th, w, p_hat, P)
            except ValueError:
                continue
            rows.append((xi, Tm, e57, ex, abs(e57 - ex) / abs(ex), abs(ex / w)))
    return rows


def eq57_error_markdown(rows=None):
    """eq57_error_table as a markdown table (docs/background/exact_solution.md)."""
    rows = eq57_error_table() if rows is None else rows
    L = ["| Sun angle (deg) | spin period (min) | eq. 57 (rad/s) | exact (rad/s) | "
         "rel. error of eq. 57 | Omega_phi/Omega_psi | ratio |",
         "|---:|---:|---:|---:|---:|---:|---:|"]
    for xi, Tm, e57, ex, rel, eps in rows:
        L.append(f"| {xi:g} | {Tm:g} | {e57:.9e} | {ex:.9e} | {rel:.3e} | {eps:.3e} | "
                 f"{rel / eps:.3f} |")
    return "\n".join(L)


SENSITIVITY_PARAMS = ("a", "b", "h", "alpha", "albedo_cone", "albedo_top", "I_xy", "I_z")


def precession_period_sensitivities(sc, theta, spin_rate, p_hat, P, phi=0.0, rel_step=1e-4):
    """{parameter: dT/dparameter} for the exact precession period T = 2 pi / |W_phi| (s per
    unit of the parameter: m, rad, 1, kg m^2) of the motion started at (phi, theta, 0, 0, 0,
    spin_rate), and T itself under "T".

    The shield enters the equations of motion only through the torque coefficients P k1, P k0
    (K = P (k1 u + k0)(z x p)), so dT/dg = dT/dk1 dk1/dg + dT/dk0 dk0/dg: dk/dg is symbolic
    (derive/exact.py, generated torque_coefficient_gradients); dT/dk1, dT/dk0, dT/dI_xy,
    dT/dI_z are central differences of the exact period (relative step rel_step: truncation
    O(step^2) ~ 1e-8 relative, round-off ~ 1e-12 / step).

    Raises ValueError as st.exact_motion, and when the nutation is not wholly fully lit."""
    from symtop_gen.generated import exact as GE
    from symtop_gen.models.exact import ExactMotion
    ex0 = _exact_start(sc, theta, spin_rate, p_hat, P, phi)
    if ex0.regime != "fully lit":
        raise ValueError("theta/p_hat: precession_period_sensitivities is derived for a nutation "
                         "wholly fully lit (the period depends on the shield through k1, k0 "
                         f"only there); this motion is {ex0.regime}")
    T0 = 2 * math.pi / abs(ex0.mean_precession_rate)
    y0 = np.array([phi, theta, 0.0, 0.0, 0.0, spin_rate])

    def period(k1=None, k0=None, sc_=None):
        m = ExactMotion.__new__(ExactMotion)
        m._override_k = (k1, k0)
        ExactMotion.__init__(m, sc_ or sc, y0, p_hat, P)
        return 2 * math.pi / abs(m.mean_precession_rate)

    out = {"T": T0}
    k1, k0 = ex0.k1, ex0.k0
    dTdk = []
    for which, kv in (("k1", k1), ("k0", k0)):
        h = rel_step * max(abs(k1), abs(k0))
        if which == "k1":
            dTdk.append((period(k1 + h, k0) - period(k1 - h, k0)) / (2 * h))
        else:
            dTdk.append((period(k1, k0 + h) - period(k1, k0 - h)) / (2 * h))
    grad = np.empty(12)
    GE.torque_coefficient_gradients(sc.geom, grad)
    for i, name in enumerate(SENSITIVITY_PARAMS[:6]):
        out[name] = float(dTdk[0] * grad[i] + dTdk[1] * grad[6 + i])
    for name in ("I_xy", "I_z"):
        v = getattr(sc, name)
        h = rel_step * v
        out[name] = (period(sc_=sc.replace(**{name: v + h})) -
                     period(sc_=sc.replace(**{name: v - h}))) / (2 * h)
    return out


def period_tolerances(sens, fraction=0.01):
    """{parameter: (one-at-a-time tolerance, equal-share RSS tolerance)} holding the precession
    period to `fraction`: |dx| <= fraction T / |dT/dx|, resp. that over sqrt(n) for all n
    parameters' errors combined in quadrature."""
    T = sens["T"]
    names = [k for k in sens if k != "T"]
    n = len(names)
    return {k: (fraction * T / abs(sens[k]) if sens[k] else math.inf,
                fraction * T / (abs(sens[k]) * math.sqrt(n)) if sens[k] else math.inf)
            for k in names}


# ---------------------------------------------------------------------------- any shape
#: the optics parameters of shape_period_sensitivities, per band (its front face)
BAND_OPTICS_PARAMS = ("specular", "diffuse")


def _check_shape(sc):
    from symtop_gen.models.shape import AxisymmetricSpacecraft
    if not isinstance(sc, AxisymmetricSpacecraft):
        raise ValueError(f"sc must be a symtop_gen.AxisymmetricSpacecraft, got {type(sc).__name__}")


def shape_precession_rate(sc, theta, spin_rate, p_hat, P, phi=0.0):
    """memo eq. (57) for any axisymmetric shape: the fast-top precession rate Omega_phi (rad/s)
    at inclination theta, node phi, spin rate Omega_psi = psi' (rad/s), with the torque
    K = P k(u) (z_hat x p_hat_body) of the shape (generated precession_rate_scalar_k, k from the
    band closed forms, derive/band_torque.py).  For st.FAME's shape it is design.precession_rate.
    Specular, diffuse and thermal optics alike (eq. 57 needs only K).

    Raises ValueError naming the argument for invalid input, a zero spin_rate, or a Sun angle
    outside the shape's range (part of it would shade another)."""
    from symtop_gen.generated import band_torque as GB
    _check_shape(sc)
    theta = check_theta(theta)
    spin_rate = _finite("spin_rate", spin_rate)
    if spin_rate == 0.0:
        raise ValueError("spin_rate must be nonzero, rad/s (the fast-top result, memo eq. 57, "
                         "divides by it)")
    p_hat, P, phi = check_unit_vector("p_hat", p_hat), check_pressure(P), _finite("phi", phi)
    y = np.array([phi, theta, 0.0, 0.0, 0.0, spin_rate])
    u = float(min(1.0, max(-1.0, GB.axis_cosine(y, p_hat))))
    Pk = sc.k(sc._check_u(u, "u (from theta, phi and p_hat)"), P)
    return float(GB.precession_rate_scalar_k(theta, phi, spin_rate, Pk, sc.inertia, p_hat))


def nulling_sun_angles(sc):
    """The Sun angles (rad, from body +z: cos xi = -u) where the shape's torque vanishes for
    every orientation about the Sun line, so the precession of memo eq. (57) is nulled (the
    generalisation of eqs. 60-61, in the Sun angle): the sign changes of k(u) on the shape's
    range (AxisymmetricSpacecraft.k_roots), increasing.  Empty when k keeps its sign."""
    _check_shape(sc)
    return np.sort(np.arccos(np.clip(-sc.k_roots(), -1.0, 1.0)))


def _rebuilt(sc, move=None, optics=None):
    """sc with the profile vertex move = (vertex, index 0 for r / 1 for z, value) moved in
    every band that ends there, or band optics = (band index, name, value) changed."""
    from symtop_gen.models.shape import AxisymmetricSpacecraft, Band, Optics, Shape
    bands = []
    for i, b in enumerate(sc.shape.bands):
        p0, p1, front, back = b.p0, b.p1, b.front, b.back
        if move is not None:
            v, j, val = move
            def mv(p):  # noqa: E306
                return tuple(val if k == j else p[k] for k in (0, 1)) if p == v else p
            p0, p1 = mv(p0), mv(p1)
        if optics is not None and optics[0] == i:
            o = {"specular": front.specular, "diffuse": front.diffuse,
                 "emissivity": front.emissivity, optics[1]: optics[2]}
            same = back is front
            front = Optics(**o)
            back = front if same else back
        bands.append(Band(p0, p1, front=front, back=back))
    # the closed forms only: a shadow table per moved shape would cost seconds each, so a
    # move at a shadowed Sun angle gives NaN (as one that leaves the range)
    return AxisymmetricSpacecraft(Shape(bands), I_xy=sc.I_xy, I_z=sc.I_z, shadows=False)


def shape_period_sensitivities(sc, theta, spin_rate, p_hat, P, phi=0.0, rel_step=1e-5):
    """dT/dparameter for the fast-top precession period T = 2 pi / |Omega_phi| of
    :func:`shape_precession_rate` (memo eq. 57), s per unit of the parameter, as a dict:
    "T": T itself; ((r, z), "r") and ((r, z), "z"): a vertex (r, z) of the profile (a band end
    point, m) moved in r or z, in every band that ends there, so that touching bands stay
    touching (no r for a vertex on the axis); (i, "specular"), (i, "diffuse"): the front
    optics of band i (a band whose back carries its front's optics keeps doing so).
    Central differences, the shape rebuilt with the parameter moved by +-h, h = rel_step times
    the shape's size (m) or rel_step (optics): truncation O(h^2).  A move that makes the
    shape invalid (optics above 1, bands crossing) or takes the Sun angle out of the moved
    shape's closed-form range gives NaN for that parameter (the moved shapes are built with
    shadows=False: at a shadowed Sun angle every sensitivity is NaN).

    Raises ValueError as shape_precession_rate, and where the precession is nulled."""
    w0 = shape_precession_rate(sc, theta, spin_rate, p_hat, P, phi)
    if w0 == 0.0:
        raise ValueError("theta/p_hat: the precession is nulled at this Sun angle (Omega_phi = "
                         "0), the period is infinite")
    out = {"T": 2 * math.pi / abs(w0)}

    def diff(h, build):
        try:
            Tp, Tm = (2 * math.pi / abs(shape_precession_rate(build(s), theta, spin_rate, p_hat,
                                                              P, phi)) for s in (h, -h))
        except (ValueError, ZeroDivisionError):
            return math.nan
        return (Tp - Tm) / (2 * h)
    vertices = sorted({p for b in sc.shape.bands for p in (b.p0, b.p1)})
    h = rel_step * sc.shape.scale
    for v in vertices:
        for j, name in ((0, "r"), (1, "z")):
            if j == 0 and v[0] == 0.0:
                continue
            out[(v, name)] = diff(h, lambda s: _rebuilt(sc, move=(v, j, v[j] + s)))
    for i, b in enumerate(sc.shape.bands):
        for name in BAND_OPTICS_PARAMS:
            x = getattr(b.front, name)
            out[(i, name)] = diff(rel_step, lambda s: _rebuilt(sc, optics=(i, name, x + s)))
    return out


def _parameter_builder(sc, parameter):
    """(current value, build(value) -> spacecraft) for a band parameter named as in
    :func:`shape_period_sensitivities`: ((r, z), "r" | "z") a profile vertex, (i, "specular" |
    "diffuse") band i's front optics; the rebuilt spacecraft have the closed forms only
    (shadows=False)."""
    vertices = {p for b in sc.shape.bands for p in (b.p0, b.p1)}
    if (not isinstance(parameter, tuple) or len(parameter) != 2):
        raise ValueError("parameter must be ((r, z), 'r' | 'z') for a profile vertex or "
                         "(band index, 'specular' | 'diffuse'), got " + repr(parameter))
    key, name = parameter
    if name in ("r", "z"):
        v = tuple(float(x) for x in key) if isinstance(key, (tuple, list)) else None
        if v is None or v not in vertices:
            raise ValueError(f"parameter: {key!r} is not a vertex of the profile (the band end "
                             f"points: {sorted(vertices)})")
        j = 0 if name == "r" else 1
        if j == 0 and v[0] == 0.0:
            raise ValueError(f"parameter: the vertex {v} is on the axis; its r stays 0")
        return v[j], lambda x: _rebuilt(sc, move=(v, j, x))
    if name in BAND_OPTICS_PARAMS:
        n = len(sc.shape.bands)
        if not isinstance(key, (int, np.integer)) or not 0 <= key < n:
            raise ValueError(f"parameter: band index must be an integer in [0, {n - 1}], "
                             f"got {key!r}")
        return getattr(sc.shape.bands[key].front, name), \
            lambda x: _rebuilt(sc, optics=(int(key), name, x))
    raise ValueError(f"parameter: the name must be 'r', 'z', 'specular' or 'diffuse', got {name!r}")


def shape_parameter_for(sc, precession_period, parameter, bounds, theta, spin_rate, p_hat, P,
                        phi=0.0, n_grid=201):
    """The value of one band parameter giving a wanted fast-top precession period (s) by memo
    eq. (57) (:func:`shape_precession_rate`; beyond the memo): :func:`cone_angle_for`'s
    inversion for any axisymmetric shape and any one parameter.

    parameter          as the keys of :func:`shape_period_sensitivities`: ((r, z), "r" | "z")
                       moves that profile vertex (in every band ending there), (i, "specular" |
                       "diffuse") sets band i's front optics
    bounds             (lo, hi), the parameter's search interval (m, or a fraction), lo < hi
    precession_period  signed: > 0 for Omega_phi > 0 (phi increasing), < 0 for the opposite
                       sense; an infinite period is a nulling Sun angle (nulling_sun_angles)
    n_grid             sign changes are bracketed on n_grid points of bounds, then refined by
                       Brent's method to 1e-14 relative

    Values where the shape is invalid (bands crossing, optics above 1) or the Sun angle is
    outside the shape's exact range are skipped.  Of several solutions the one nearest the
    parameter's current value is returned.  Returns (value, spacecraft with that value).

    Raises ValueError naming the argument for bad input, and when no value in bounds gives the
    period (with the reachable range of rates)."""
    from scipy.optimize import brentq
    _check_shape(sc)
    T = _finite("precession_period", precession_period)
    if T == 0.0:
        raise ValueError("precession_period must be nonzero (s); an infinite period is a "
                         "nulling Sun angle (nulling_sun_angles)")
    cur, build = _parameter_builder(sc, parameter)
    try:
        lo, hi = (_finite("bounds", b) for b in bounds)
    except TypeError:
        raise ValueError(f"bounds must be (lo, hi), got {bounds!r}") from None
    if not lo < hi:
        raise ValueError(f"bounds must have lo < hi, got ({lo}, {hi})")
    n_grid = int(n_grid)
    if n_grid < 3:
        raise ValueError(f"n_grid must be an integer >= 3, got {n_grid}")
    shape_precession_rate(sc, theta, spin_rate, p_hat, P, phi)        # validates the rest
    want = 2 * math.pi / T

    def f(x):
        try:
            return shape_precession_rate(build(float(x)), theta, spin_rate, p_hat, P, phi) - want
        except ValueError:
            return math.nan
    grid = np.linspace(lo, hi, n_grid)
    vals = np.array([f(x) for x in grid])
    roots = []
    for i in range(n_grid - 1):
        a, b = vals[i], vals[i + 1]
        if a == 0.0:
            roots.append(float(grid[i]))
        elif np.isfinite(a) and np.isfinite(b) and (a > 0) != (b > 0) and b != 0.0:
            roots.append(float(brentq(f, grid[i], grid[i + 1], xtol=1e-14 * max(1.0, abs(hi)),
                                      rtol=4 * np.finfo(float).eps)))
    if vals[-1] == 0.0:
        roots.append(float(grid[-1]))
    if not roots:
        ok = vals[np.isfinite(vals)] + want
        span = (f"[{ok.min():.4g}, {ok.max():.4g}] rad/s" if ok.size else
                "none (the shape is invalid or out of its range everywhere in bounds)")
        raise ValueError(f"precession_period: no value of {parameter!r} in [{lo}, {hi}] gives a "
                         f"precession period of {T:.6g} s (Omega_phi = {want:.4g} rad/s); the "
                         f"reachable rates there: {span}")
    x = min(roots, key=lambda r: abs(r - cur))
    return x, build(x)
