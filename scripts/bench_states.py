"""Which state the Taylor method carries decides its truncation error: the measurement behind
docs/background/integrators.md's "Why the body rate" (run: .venv/bin/python
scripts/bench_states.py [days] [tol,tol,...]; with the `bench` extra, about a minute).

The fields bench's physics (scripts/bench_fields.py: FAME, sunlight and the solar wind on one
600 s grid, Catmull-Rom) integrated by heyoka.py on three states of the same ODE, the mean rates
taken out in each, and by st.Taylor (its generated body-rate kernels):

* body rate: (v, theta, u, Omega_x, Omega_y, Omega_z), bench_fields.heyoka_system;
* Euler rates: (v, theta, u, v', theta', Omega_z), phi'' and theta'' from the body rate's
  equations by the chain rule of the Euler kinematics;
* node-frame rates: (v, theta, u, phi' sin(theta), theta', Omega_z), the body rate turned back
  by psi.

Printed: each run's steps and the final errors in (phi, theta, psi) against the same heyoka
model in long double.  The steps are the same in every state (Jorba & Zou's step hardly depends
on the variables here); the errors are not.
"""
import math
import sys

import numpy as np

import bench_fields as B
import symtop_gen as st


def euler_rate_system(hy, ks, w):
    """[(var, rhs)]: the Euler-rate state, from the body-rate model by the chain rule."""
    base = dict(B.heyoka_system(hy, ks, w))
    a1, th, a3, Ox, Oy, Oz = base.keys()
    v, th2, u, dv, dth, Oz2 = hy.make_vars("v", "theta", "u", "dv", "dth", "Omega_z")
    ps = u + w[1] * hy.time
    dph = dv + w[0]
    sp_, cp, s_t, c_t = hy.sin(ps), hy.cos(ps), hy.sin(th2), hy.cos(th2)
    dpsi = Oz2 - dph * c_t
    ox = dph * s_t * sp_ + dth * cp
    oy = dph * s_t * cp - dth * sp_
    sub = {a1: v, th: th2, a3: u, Ox: ox, Oy: oy, Oz: Oz2}
    dOx, dOy = hy.subs(base[Ox], sub), hy.subs(base[Oy], sub)
    ddph = (dOx * sp_ + dOy * cp + (ox * cp - oy * sp_) * dpsi) / s_t - dph * c_t * dth / s_t
    ddth = dOx * cp - dOy * sp_ - (ox * sp_ + oy * cp) * dpsi
    return [(v, dv), (th2, dth), (u, dpsi - w[1]), (dv, ddph), (dth, ddth),
            (Oz2, hy.expression(0.0))]


def euler_rate_start(w):
    ph, th, ps, dph, dth, dps = B.Y0
    return [ph, th, ps, dph - w[0], dth, dph * math.cos(th) + dps]


def node_rate_system(hy, ks, w):
    """[(var, rhs)]: the node-frame rates (phi' sin(theta), theta'), from the Euler-rate form."""
    se = dict(euler_rate_system(hy, ks, w))
    v, th, u, dv, dth, Oz = se.keys()
    a, b = hy.make_vars("a", "b")
    dph = a / hy.sin(th)
    sub = {dv: dph - w[0], dth: b}
    ddph, ddth = hy.subs(se[dv], sub), hy.subs(se[dth], sub)
    return [(v, dph - w[0]), (th, b), (u, hy.subs(se[u], sub)),
            (a, ddph * hy.sin(th) + dph * hy.cos(th) * b), (b, ddth), (Oz, hy.expression(0.0))]


def node_rate_start(w):
    ph, th, ps, dph, dth, dps = B.Y0
    return [ph, th, ps, dph * math.sin(th), dth, dph * math.cos(th) + dps]


def main(days=30.0, tols=(1e-12, 1e-13)):
    import heyoka as hy
    T = days * B.DAY
    series = B.fields(days)
    env = st.PressureFields(series)
    ks = B.optics(series)
    table = B.parameter_table(series, int(round(T / B.GRID)))
    w = st.simulate(B.SC, B.Y0, 10.0, env, propagator=st.Taylor()).mean_rates
    ref_ta = hy.taylor_adaptive(B.heyoka_system(hy, ks),
                                [np.longdouble(x) for x in B.heyoka_start()],
                                fp_type=np.longdouble,
                                pars=np.zeros(2 * B.PER_FIELD, np.longdouble))
    B.heyoka_run(ref_ta, B.heyoka_start(), table.astype(np.longdouble), T, np.longdouble)
    ref = B.heyoka_angles(ref_ta, T)

    def angles(x):
        x = np.asarray(x, dtype=np.longdouble)
        return [x[0] + np.longdouble(w[0]) * T, x[1], x[2] + np.longdouble(w[1]) * T]

    states = (("heyoka.py, body rate", B.heyoka_system(hy, ks, w), B.heyoka_start(w)),
              ("heyoka.py, Euler rates", euler_rate_system(hy, ks, w), euler_rate_start(w)),
              ("heyoka.py, node-frame rates", node_rate_system(hy, ks, w), node_rate_start(w)))
    print(f"{days:g} d; errors of (phi, theta, psi) against heyoka in long double (rad)")
    print("| run | tol | steps | err phi | err theta | err psi |")
    print("|---|---:|---:|---:|---:|---:|")
    for tol in tols:
        for name, system, x0 in states:
            ta = hy.taylor_adaptive(system, x0, tol=tol, pars=np.zeros(2 * B.PER_FIELD))
            n = B.heyoka_run(ta, x0, table, T)
            e = [abs(float(a - r)) for a, r in zip(angles(ta.state), ref)]
            print(f"| {name} | {tol:.0e} | {n} | " + " | ".join(f"{x:.1e}" for x in e) + " |")
        r = st.simulate(B.SC, B.Y0, T, env, propagator=st.Taylor(tol=tol))
        e = [abs(float(np.longdouble(r.y_final[i]) - ref[i])) for i in range(3)]
        print(f"| st.Taylor (generated, body rate) | {tol:.0e} | {r.n_steps} | "
              + " | ".join(f"{x:.1e}" for x in e) + " |")


if __name__ == "__main__":
    main(float(sys.argv[1]) if len(sys.argv) > 1 else 30.0,
         tuple(float(x) for x in sys.argv[2].split(",")) if len(sys.argv) > 2 else (1e-12, 1e-13))
