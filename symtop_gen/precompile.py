"""Compile ahead of time the cores users' first runs would otherwise compile.

A model's first ``st.simulate`` in a new cache compiles its specialised core (DOP853's step
loop with the model's right-hand side and events inlined, symtop_gen/propagators/specialise.py)
and the generated functions it calls: 15-50 s of CPU per model.  numba keeps the machine code
on disk, so each is compiled once per installed source tree.  :func:`precompile` runs every
model of the catalogue below for a few minutes of simulated time, which compiles and caches
them; ``make check`` calls it (``symtop cache --precompile``) after its checks, so that a user's
first run of any of these models loads its core instead of compiling it.

The catalogue covers what the documentation runs: the memo's FAME under a fixed Sun (fully lit
and across the partly lit boundary; Euler angles, quaternions, auto, the detrended state, the
Taylor method, the exact solution, a parallel ensemble), in the Sun-line frame (circular and
Kepler orbits; Euler angles, quaternions and the Taylor method), under pressure fields (DOP853
and the Taylor method), the Taylor method also at the tolerances of its unrolled kernels, a body
with three different moments, FAME built from bands (fixed Sun and Sun line), and a shadowed
shape (the spinner preset at 60 deg, whose shadow table it also builds into the cache; DOP853
under a fixed Sun, the Taylor method under a fixed Sun, also across the table's breakpoints, and
on both orbits of the Sun line).  Beyond those it covers what else the API accepts: the Taylor
method at every unrolled order and with its looped kernel, a fixed Sun off the Z axis and the
Sun line off its Z axis, the detrended state and quaternions under every environment, parallel
ensembles of every body, the body with three moments and FAME from bands under the Sun line and
pressure fields, and a shadowed shape off the Z axis and under fields.  Measured on 79
combinations the API accepts (fresh processes, 30 days, a cache filled by this module only):
41 took 6-17 s at their first run before these rows, none more than 3 s after.  Anything
else (a new spacecraft shares these cores; a new shape builds its shadow table) compiles at
its first run.
"""
import math
import time

import numpy as np

__all__ = ["CATALOGUE", "precompile"]

_P = 4.514e-6
_Z = [0.0, 0.0, -1.0]
_SHORT = 600.0          # s of simulated time: enough to compile, nothing to wait for


def _api():
    """The public calls, from their modules (this module is not imported by symtop_gen)."""
    from types import SimpleNamespace

    from symtop_gen.models.general_body import GeneralSpacecraft
    from symtop_gen.models.model import PressureFields, SunLine
    from symtop_gen.models.spacecraft import FAME, FAME_SPIN_PERIOD, FAME_SUN_ANGLE
    from symtop_gen.propagation import DOP853, Exact, Taylor
    from symtop_gen.simulation import simulate
    return SimpleNamespace(**locals())


def _y0():
    st = _api()
    return [0.0, st.FAME_SUN_ANGLE, 0.0, 0.0, 0.0, 2 * math.pi / st.FAME_SPIN_PERIOD]


def _fixed(**kw):
    st = _api()
    return lambda: st.simulate(st.FAME, _y0(), _SHORT, _Z, _P, **kw)


def _partly_lit():
    st = _api()
    y0 = [0.0, st.FAME.alpha - 0.002, 0.0, 0.0, 2e-5, 2 * math.pi / st.FAME_SPIN_PERIOD]
    return st.simulate(st.FAME, y0, _SHORT, _Z, _P)


def _partly_lit_taylor():
    st = _api()
    y0 = [0.0, st.FAME.alpha - 0.002, 0.0, 0.0, 2e-5, 2 * math.pi / st.FAME_SPIN_PERIOD]
    return st.simulate(st.FAME, y0, _SHORT, _Z, _P, propagator=st.Taylor())


def _ensemble():
    st = _api()
    return st.simulate(st.FAME, np.tile(_y0(), (2, 1)), _SHORT, _Z, _P * np.array([0.9, 1.1]))


def _sunline(orbit, **kw):
    st = _api()
    return lambda: st.simulate(st.FAME, _y0(), _SHORT, st.SunLine(_Z, _P, orbit=orbit), **kw)


def _fields(**kw):
    st = _api()
    from symtop_gen.environment.pressure import RadiationField, SolarWindField

    def run():
        env = st.PressureFields([RadiationField().realize(0.0, 3600.0, 300.0, seed=1),
                                 SolarWindField().realize(0.0, 3600.0, 300.0, seed=2)])
        return st.simulate(st.FAME, _y0(), _SHORT, env, **kw)
    return run


def _unrolled_tables():
    """The generated UNROLLED tables: pressure fields, Sun line, and the shadow table's kernels
    on the Kepler and on the circular orbit."""
    from symtop_gen.generated.taylor_fields import UNROLLED as fields
    from symtop_gen.generated.taylor_sunline import UNROLLED as sunline
    from symtop_gen.generated.taylor_table import UNROLLED as table
    return fields, sunline, *({k: v for k, v in table.items() if orbit in k}
                              for orbit in ("kepler", "circular"))


def _tolerances(unrolled):
    """One tolerance per order of a generated UNROLLED table (orders of ceil(-ln(tol)/2 + 1))."""
    from symtop_gen.propagators.taylor import taylor_order
    orders = sorted({n for ns in unrolled.values() for n in ns})
    return [next(10.0 ** -k for k in range(8, 20) if taylor_order(10.0 ** -k) == n)
            for n in orders if n < taylor_order(2.0 ** -52)]


def _unrolled(make, unrolled):
    """The Taylor runs ``make(propagator)`` at the tolerances whose orders have unrolled kernels
    (each compiles for 10-35 s; the default order's is the row without tolerance; numba before
    0.68 runs the looped kernel there, compiled already by that row)."""
    st = _api()

    def run():
        r = None
        for tol in _tolerances(unrolled):
            r = make(st.Taylor(tol=tol))()
            if np.any(np.asarray(r.status) < 0):
                break
        return r
    return run


def _general():
    st = _api()
    sc = st.GeneralSpacecraft.from_spacecraft(st.FAME, I_x=100.0, I_y=110.0)
    return st.simulate(sc, _y0(), _SHORT, _Z, _P)


def _bands(env):
    st = _api()
    from symtop_gen.models.shape import from_spacecraft
    sc = from_spacecraft(st.FAME)
    where = (_Z, _P) if env == "fixed" else (st.SunLine(_Z, _P),)
    return lambda: st.simulate(sc, _y0(), _SHORT, *where)


def _shadowed(env="fixed", sun_angle=math.radians(60.0), p_hat=_Z, **kw):
    """The spinner preset at a 60 deg Sun angle, where its shield shades its body: builds (or
    loads) its shadow table into the cache and compiles the table's kernel (under a fixed Sun,
    or in the Sun-line frame on the orbit ``env``); at ``sun_angle`` acos(5/13) + 5e-4 rad it
    nutates across a singular point of the table (a Taylor run bridges it); a fixed Sun at
    ``p_hat`` off the Z axis: a Taylor run goes to its pole frame and maps back."""
    st = _api()

    def run():
        from symtop_gen.models.shape_presets import spinner_with_flared_shield
        sc = spinner_with_flared_shield()
        y0 = [0.0, sun_angle, 0.0, 0.0, 0.0, 2 * math.pi / 1200]
        where = (p_hat, _P) if env == "fixed" else (st.SunLine(_Z, _P, orbit=env),)
        return st.simulate(sc, y0, _SHORT, *where, **kw)
    return run


_TILT = [math.sin(0.1), 0.0, -math.cos(0.1)]     # a fixed Sun 0.1 rad off the Z axis


def _y0_partly_lit():
    st = _api()
    return [0.0, st.FAME.alpha - 0.002, 0.0, 0.0, 2e-5, 2 * math.pi / st.FAME_SPIN_PERIOD]


def _body(kind):
    """st.FAME ("fame"), the body with three moments ("general") or FAME from bands ("bands")."""
    st = _api()
    if kind == "general":
        return st.GeneralSpacecraft.from_spacecraft(st.FAME, I_x=100.0, I_y=110.0)
    if kind == "bands":
        from symtop_gen.models.shape import from_spacecraft
        return from_spacecraft(st.FAME)
    return st.FAME


def _where(env):
    """The environment arguments: "fixed" (Sun along -Z), "tilted" (_TILT), "circular" /
    "kepler" (Sun line), "tilted circular" / "tilted kepler", "fields" (as _fields)."""
    st = _api()
    if env in ("fixed", "tilted"):
        return (_Z if env == "fixed" else _TILT, _P)
    if env == "fields":
        from symtop_gen.environment.pressure import RadiationField, SolarWindField
        return (st.PressureFields([RadiationField().realize(0.0, 3600.0, 300.0, seed=1),
                                   SolarWindField().realize(0.0, 3600.0, 300.0, seed=2)]),)
    if env == "field":
        from symtop_gen.environment.pressure import RadiationField
        return (st.PressureFields([RadiationField().realize(0.0, 3600.0, 300.0, seed=1)]),)
    tilted, orbit = env.startswith("tilted "), env.split()[-1]
    return (st.SunLine(_TILT if tilted else _Z, _P, orbit=orbit),)


def _run(body="fame", env="fixed", n=None, partly_lit_start=False, **kw):
    """A short run of _body(body) in _where(env) (from _y0(), or across the partly lit boundary);
    n: an ensemble of n tiled members (a fixed Sun's P spread by +-10 %)."""
    st = _api()

    def run():
        y = _y0_partly_lit() if partly_lit_start else _y0()
        where = _where(env)
        if n is not None:
            y = np.tile(y, (n, 1))
            if len(where) == 2:
                where = (where[0], _P * np.linspace(0.9, 1.1, n))
        return st.simulate(_body(body), y, _SHORT, *where, **kw)
    return run


def _orders_tolerances(orders):
    """One tolerance per Taylor order (the middle of its range: taylor_order(tol) == n; the
    powers of ten miss some orders, e.g. 17)."""
    from symtop_gen.propagators.taylor import taylor_order
    tols = [math.exp(-2.0 * (n - 1.5)) for n in orders]
    assert [taylor_order(t) for t in tols] == list(orders)
    return tols


def _taylor_at(make, orders):
    """The Taylor runs make(propagator) at one tolerance per order in ``orders``."""
    st = _api()

    def run():
        r = None
        for tol in _orders_tolerances(orders):
            r = make(st.Taylor(tol=tol))()
            if np.any(np.asarray(r.status) < 0):
                break
        return r
    return run


def _fixed_unrolled_orders():
    """The orders of generated/taylor_unrolled.py's kernels below the default order (the
    default's is the row "FAME, fixed Sun, Taylor")."""
    from symtop_gen.generated.taylor_unrolled import UNROLLED
    from symtop_gen.propagators.taylor import taylor_order
    return sorted({n for ns in UNROLLED.values() for n in ns if n < taylor_order(2.0 ** -52)})


def _shadowed_fields(**kw):
    """The spinner preset at a 60 deg Sun angle under pressure fields (as _where("fields"))."""
    st = _api()

    def run():
        from symtop_gen.models.shape_presets import spinner_with_flared_shield
        y0 = [0.0, math.radians(60.0), 0.0, 0.0, 0.0, 2 * math.pi / 1200]
        return st.simulate(spinner_with_flared_shield(), y0, _SHORT, *_where("fields"), **kw)
    return run


def _catalogue():
    st = _api()
    fixed_orders = _fixed_unrolled_orders()
    return [
        ("FAME, fixed Sun", _fixed()),
        ("FAME, fixed Sun, across the partly lit boundary", _partly_lit),
        ("FAME, fixed Sun, quaternions", _fixed(formulation="quaternion")),
        ("FAME, fixed Sun, auto", _fixed(formulation="auto")),
        ("FAME, fixed Sun, detrended state", _fixed(propagator=st.DOP853(state="scaled"))),
        ("FAME, fixed Sun, Taylor", _fixed(propagator=st.Taylor())),
        ("FAME, fixed Sun, Taylor across the partly lit boundary", _partly_lit_taylor),
        ("FAME, fixed Sun, exact solution", _fixed(propagator=st.Exact())),
        ("FAME, fixed Sun, parallel ensemble", _ensemble),
        # DOP853 named: st.simulate's default on the Sun line is Taylor (the rows below)
        ("FAME, Sun line, circular orbit", _sunline("circular", propagator=st.DOP853())),
        ("FAME, Sun line, Kepler orbit", _sunline("kepler", propagator=st.DOP853())),
        ("FAME, Sun line, quaternions", _sunline("circular", formulation="quaternion")),
        ("FAME, Sun line, circular orbit, Taylor", _sunline("circular", propagator=st.Taylor())),
        ("FAME, Sun line, Kepler orbit, Taylor", _sunline("kepler", propagator=st.Taylor())),
        ("FAME, Sun line, Kepler orbit, Taylor at the unrolled orders",
         _unrolled(lambda prop: _sunline("kepler", propagator=prop), _unrolled_tables()[1])),
        ("FAME, pressure fields", _fields()),
        ("FAME, pressure fields, Taylor", _fields(propagator=st.Taylor())),
        ("FAME, pressure fields, Taylor at the unrolled orders",
         _unrolled(lambda prop: _fields(propagator=prop), _unrolled_tables()[0])),
        ("a body with three moments, fixed Sun", _general),
        ("FAME from bands, fixed Sun", _bands("fixed")),
        ("FAME from bands, Sun line", _bands("sunline")),
        ("a shadowed shape (the spinner preset), fixed Sun", _shadowed()),
        ("a shadowed shape, fixed Sun, Taylor", _shadowed(propagator=st.Taylor())),
        ("a shadowed shape, fixed Sun, Taylor across its breakpoints",
         _shadowed(sun_angle=math.acos(5.0 / 13.0) + 5e-4, propagator=st.Taylor())),
        ("a shadowed shape, fixed Sun off the Z axis, Taylor in its pole frame",
         _shadowed(p_hat=[math.sin(0.3), 0.0, -math.cos(0.3)], propagator=st.Taylor())),
        ("a shadowed shape, Sun line, circular orbit, Taylor",
         _shadowed("circular", propagator=st.Taylor())),
        ("a shadowed shape, Sun line, Kepler orbit, Taylor",
         _shadowed("kepler", propagator=st.Taylor())),
        ("a shadowed shape, Sun line, Kepler orbit, Taylor at the unrolled orders",
         _unrolled(lambda prop: _shadowed("kepler", propagator=prop), _unrolled_tables()[2])),
        ("a shadowed shape, Sun line, circular orbit, Taylor at the unrolled orders",
         _unrolled(lambda prop: _shadowed("circular", propagator=prop), _unrolled_tables()[3])),
        ("FAME, fixed Sun, Taylor at the unrolled orders",
         _taylor_at(lambda prop: _run(propagator=prop), fixed_orders)),
        ("FAME, fixed Sun, Taylor, looped kernel (orders without an unrolled one)",
         _run(propagator=st.Taylor(tol=1e-10))),
        ("FAME, fixed Sun, Taylor, fully lit only", _run(propagator=st.Taylor(partly_lit="stop"))),
        ("FAME, fixed Sun, Taylor across the partly lit boundary at the unrolled orders",
         _taylor_at(lambda prop: _run(partly_lit_start=True, propagator=prop), fixed_orders)),
        ("FAME, fixed Sun, Taylor across the partly lit boundary, looped kernel",
         _run(partly_lit_start=True, propagator=st.Taylor(tol=1e-10))),
        ("FAME, fixed Sun, detrended state across the partly lit boundary",
         _run(partly_lit_start=True, propagator=st.DOP853(state="scaled"))),
        ("FAME, fixed Sun off the Z axis", _run(env="tilted")),
        ("FAME, fixed Sun off the Z axis, parallel ensemble", _run(env="tilted", n=2)),
        ("FAME, Sun line, parallel ensemble", _run(env="circular", n=2, propagator=st.DOP853())),
        ("FAME, pressure fields, parallel ensemble", _run(env="fields", n=2)),
        ("a body with three moments, fixed Sun, parallel ensemble", _run("general", n=2)),
        ("FAME from bands, fixed Sun, parallel ensemble", _run("bands", n=2)),
        ("FAME, Sun line, Kepler orbit, Taylor, looped kernel (orders without an unrolled one)",
         _run(env="kepler", propagator=st.Taylor(tol=1e-13))),
        ("FAME, Sun line, auto", _run(env="circular", formulation="auto")),
        ("FAME, Sun line, detrended state",
         _run(env="circular", propagator=st.DOP853(state="scaled"))),
        ("FAME, Sun line off the Z axis, Kepler orbit, Taylor",
         _run(env="tilted kepler", propagator=st.Taylor())),
        ("FAME, Sun line off the Z axis, circular orbit, Taylor",
         _run(env="tilted circular", propagator=st.Taylor())),
        ("FAME, one pressure field, Taylor", _run(env="field", propagator=st.Taylor())),
        ("FAME, pressure fields, quaternions", _fields(formulation="quaternion")),
        ("FAME, pressure fields, detrended state", _fields(propagator=st.DOP853(state="scaled"))),
        ("a body with three moments, fixed Sun, detrended state",
         _run("general", propagator=st.DOP853(state="scaled"))),
        ("a body with three moments, Sun line", _run("general", env="circular")),
        ("a body with three moments, pressure fields", _run("general", env="fields")),
        ("FAME from bands, fixed Sun, quaternions", _run("bands", formulation="quaternion")),
        ("FAME from bands, fixed Sun off the Z axis", _run("bands", env="tilted")),
        ("FAME from bands, Sun line, Taylor",
         _run("bands", env="circular", propagator=st.Taylor())),
        ("FAME from bands, Sun line, quaternions",
         _run("bands", env="circular", formulation="quaternion")),
        ("FAME from bands, pressure fields", _run("bands", env="fields")),
        ("a shadowed shape, fixed Sun off the Z axis",
         _shadowed(p_hat=[math.sin(0.3), 0.0, -math.cos(0.3)])),
        ("a shadowed shape, pressure fields", _shadowed_fields()),
        ("a shadowed shape, Sun line, circular orbit, Taylor, looped kernel",
         _shadowed("circular", propagator=st.Taylor(tol=1e-15))),
        ("a shadowed shape, Sun line, Kepler orbit, Taylor, looped kernel",
         _shadowed("kepler", propagator=st.Taylor(tol=1e-15))),
    ]


#: the names of the runs :func:`precompile` makes
CATALOGUE = ("FAME, fixed Sun", "FAME, fixed Sun, across the partly lit boundary",
             "FAME, fixed Sun, quaternions", "FAME, fixed Sun, auto",
             "FAME, fixed Sun, detrended state", "FAME, fixed Sun, Taylor",
             "FAME, fixed Sun, Taylor across the partly lit boundary",
             "FAME, fixed Sun, exact solution", "FAME, fixed Sun, parallel ensemble",
             "FAME, Sun line, circular orbit", "FAME, Sun line, Kepler orbit",
             "FAME, Sun line, quaternions", "FAME, Sun line, circular orbit, Taylor",
             "FAME, Sun line, Kepler orbit, Taylor",
             "FAME, Sun line, Kepler orbit, Taylor at the unrolled orders", "FAME, pressure fields",
             "FAME, pressure fields, Taylor",
             "FAME, pressure fields, Taylor at the unrolled orders",
             "a body with three moments, fixed Sun", "FAME from bands, fixed Sun",
             "FAME from bands, Sun line", "a shadowed shape (the spinner preset), fixed Sun",
             "a shadowed shape, fixed Sun, Taylor",
             "a shadowed shape, fixed Sun, Taylor across its breakpoints",
             "a shadowed shape, fixed Sun off the Z axis, Taylor in its pole frame",
             "a shadowed shape, Sun line, circular orbit, Taylor",
             "a shadowed shape, Sun line, Kepler orbit, Taylor",
             "a shadowed shape, Sun line, Kepler orbit, Taylor at the unrolled orders",
             "a shadowed shape, Sun line, circular orbit, Taylor at the unrolled orders",
             "FAME, fixed Sun, Taylor at the unrolled orders",
             "FAME, fixed Sun, Taylor, looped kernel (orders without an unrolled one)",
             "FAME, fixed Sun, Taylor, fully lit only",
             "FAME, fixed Sun, Taylor across the partly lit boundary at the unrolled orders",
             "FAME, fixed Sun, Taylor across the partly lit boundary, looped kernel",
             "FAME, fixed Sun, detrended state across the partly lit boundary",
             "FAME, fixed Sun off the Z axis",
             "FAME, fixed Sun off the Z axis, parallel ensemble",
             "FAME, Sun line, parallel ensemble",
             "FAME, pressure fields, parallel ensemble",
             "a body with three moments, fixed Sun, parallel ensemble",
             "FAME from bands, fixed Sun, parallel ensemble",
             "FAME, Sun line, Kepler orbit, Taylor, looped kernel (orders without an unrolled one)",
             "FAME, Sun line, auto",
             "FAME, Sun line, detrended state",
             "FAME, Sun line off the Z axis, Kepler orbit, Taylor",
             "FAME, Sun line off the Z axis, circular orbit, Taylor",
             "FAME, one pressure field, Taylor",
             "FAME, pressure fields, quaternions",
             "FAME, pressure fields, detrended state",
             "a body with three moments, fixed Sun, detrended state",
             "a body with three moments, Sun line",
             "a body with three moments, pressure fields",
             "FAME from bands, fixed Sun, quaternions",
             "FAME from bands, fixed Sun off the Z axis",
             "FAME from bands, Sun line, Taylor",
             "FAME from bands, Sun line, quaternions",
             "FAME from bands, pressure fields",
             "a shadowed shape, fixed Sun off the Z axis",
             "a shadowed shape, pressure fields",
             "a shadowed shape, Sun line, circular orbit, Taylor, looped kernel",
             "a shadowed shape, Sun line, Kepler orbit, Taylor, looped kernel")


def precompile(only=None, echo=print):
    """Run the catalogue's models (or those named in ``only``) once each, compiling and caching
    their cores; returns [(name, seconds)].  Raises RuntimeError naming a run that failed."""
    runs = _catalogue()
    names = [n for n, _ in runs]
    assert tuple(names) == CATALOGUE, names
    if only is not None:
        unknown = sorted(set(only) - set(names))
        if unknown:
            raise ValueError(f"only: unknown runs {unknown}; valid names: {list(names)}")
    out = []
    for name, run in runs:
        if only is not None and name not in only:
            continue
        t0 = time.perf_counter()
        r = run()
        dt = time.perf_counter() - t0
        if np.any(np.asarray(r.status) < 0):
            raise RuntimeError(f"precompile: the run {name!r} failed: {r.message}")
        out.append((name, dt))
        if echo is not None:
            echo(f"  {name}: {dt:.1f} s")
    return out
