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
on both orbits of the Sun line).  Anything
else compiles at its first run, as before.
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


def _catalogue():
    st = _api()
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
             "a shadowed shape, Sun line, circular orbit, Taylor at the unrolled orders")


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
