"""Wall-time helpers shared by the bench sections (scripts/bench_sunline.py, bench_fields.py,
bench_partly_lit.py): medians, and the in-turns re-timing of each grade's two fastest settings.
"""
import statistics
import time

#: the rounds of the final, in-turns re-timing of each grade's two fastest settings
ALTERNATE_ROUNDS = 7


def timed(fn, n):
    """(median wall time of n calls of fn, the last call's result)."""
    ts, out = [], None
    for _ in range(n):
        t0 = time.perf_counter()
        out = fn()
        ts.append(time.perf_counter() - t0)
    return statistics.median(ts), out


def alternate(fns, rounds=ALTERNATE_ROUNDS):
    """Median wall time of each of fns, run in turns (fns[0], fns[1], ..., fns[0], ...): a busy
    spell of the machine then falls on every side alike."""
    ts = [[] for _ in fns]
    for _ in range(rounds):
        for f, t in zip(fns, ts):
            t0 = time.perf_counter()
            f()
            t.append(time.perf_counter() - t0)
    return [statistics.median(t) for t in ts]
