"""Numerical checks of the general body and the quaternion form (``make check`` via derive/registry.py NUMERIC_CHECKS):
the general body against the symmetric top, the quaternion form against the Euler-angle form,
and a torque-free run through theta = 0 against the closed-form motion of a free symmetric top.

The closed form (test-side reference, not runtime physics): for a torque-free symmetric top the
body z axis turns about the fixed angular momentum L at the rate |L| / I_xy, keeping its angle
to L.
"""
import math

import numpy as np


def fame():
    import symtop_gen as st
    from symtop_gen.generated.constants import RADIATION_PRESSURE_1AU
    w = 2 * math.pi / st.FAME_SPIN_PERIOD
    y0 = np.array([0.0, st.FAME_SUN_ANGLE, 0.0, 0.0, 0.0, w])
    return st.FAME, y0, np.array([0.0, 0.0, -1.0]), RADIATION_PRESSURE_1AU


def _wrap(d):
    return (d + math.pi) % (2 * math.pi) - math.pi


def quat_vs_euler(days=30.0, n_out=4001, rtol=1e-10, atol=1e-12):
    """FAME: Euler-angle run (st.simulate, memo eq. 18) vs the quaternion run, same t_eval."""
    import symtop_gen as st
    from symtop_gen.models import general_body as G
    sc, y0, p, P = fame()
    T = days * 86400.0
    te = np.linspace(0.0, T, n_out)
    re = st.simulate(sc, y0, T, p, P, rtol=rtol, atol=atol, t_eval=te)
    rq = st.simulate_general(sc, y0, T, p, P, rtol=rtol, atol=atol, t_eval=te,
                            formulation="quaternion")
    if re.status != 0 or rq.status != 0:
        raise RuntimeError(f"FAME runs stopped: {re.message} / {rq.message}")
    d = rq.y - re.y              # phi, psi continued through the steps: no wrapping needed
    qe = np.stack([G.euler_to_quaternion(re.y[:, k]) for k in range(re.y.shape[1])], axis=1)
    return {"max_dphi": float(np.max(np.abs(d[0]))), "max_dtheta": float(np.max(np.abs(d[1]))),
            "max_dpsi": float(np.max(np.abs(d[2]))),
            "max_attitude": float(np.max(G.attitude_difference(qe, rq.y_quat))),
            "max_rate_rel": float(np.max(np.abs(d[3:])) / abs(y0[5])),
            "norm_drift": rq.drift["quaternion_norm"]}


def general_vs_symtop(days=5.0):
    """GeneralSpacecraft with I_x = I_y (rhs_general, memo eq. 15) vs st.simulate (eq. 18)."""
    import symtop_gen as st
    from symtop_gen.models import general_body as G
    sc, y0, p, P = fame()
    T = days * 86400.0
    te = np.linspace(0.0, T, 501)
    r0 = st.simulate(sc, y0, T, p, P, t_eval=te)
    r1 = st.simulate_general(G.GeneralSpacecraft.from_spacecraft(sc), y0, T, p, P, t_eval=te)
    d = np.abs(r1.y - r0.y)
    return float(np.max(d[:3])), float(np.max(d[3:]) / abs(y0[5]))


def pole_case(cone=0.3, incl=0.6, spin_period=1200.0):
    """A torque-free FAME-inertia top whose axis starts at inclination ``incl`` with L at
    inclination incl - cone in the same plane: the axis cone of half-angle ``cone`` about L
    passes through the reference pole theta = 0 when cone = incl - cone."""
    import symtop_gen as st
    sc = st.FAME
    ang = np.array([0.0, incl, 0.0])
    Rm = np.stack([st.body_direction(*ang, e) for e in np.eye(3)], axis=1)   # ref -> body
    L_hat = Rm.T @ np.array([0.0, 0.0, 1.0])                                # body z in ref
    axis = np.cross(L_hat, [0.0, 0.0, 1.0])
    axis /= np.linalg.norm(axis)
    # turn z_ref(axis) toward the pole by `cone`: L direction
    c, s = math.cos(cone), math.sin(cone)
    L_ref = c * L_hat + s * np.cross(axis, L_hat) + (1 - c) * axis.dot(L_hat) * axis
    L = sc.I_z * 2 * math.pi / spin_period
    Lb = Rm @ (L * L_ref)
    om = Lb / np.array([sc.I_xy, sc.I_xy, sc.I_z])
    return sc, ang, om, L * L_ref, Rm


def pole_passage(t_end=3600.0, n_out=721, rtol=1e-10, atol=1e-12):
    """Through theta = 0: quaternion and auto runs vs the closed form; the Euler form stops."""
    import symtop_gen as st
    from symtop_gen.models import general_body as G
    from symtop_gen.generated import quaternion as GQ
    sc, ang, om, L_ref, Rm = pole_case()
    yq0 = np.concatenate([np.empty(4), om])
    GQ.euler_to_quat(ang, yq0[:4])
    te = np.linspace(0.0, t_end, n_out)
    p = np.array([0.0, 0.0, -1.0])
    rq = st.simulate_general(sc, yq0, t_end, p, 0.0, rtol=rtol, atol=atol, t_eval=te,
                            formulation="quaternion")
    # the Euler form: the same initial state as Euler rates
    ye0 = G.quaternion_to_euler(yq0)
    re = st.simulate(sc, ye0, t_end, p, 0.0, rtol=rtol, atol=atol, t_eval=te)
    ra = st.simulate_general(sc, ye0, t_end, p, 0.0, rtol=rtol, atol=atol, t_eval=te,
                            formulation="auto")
    # closed form: body z axis about L_hat at |L| / I_xy
    Lh = L_ref / np.linalg.norm(L_ref)
    z0 = Rm.T @ np.array([0.0, 0.0, 1.0])
    rate = np.linalg.norm(L_ref) / sc.I_xy

    def z_exact(t):
        a = rate * t
        return (z0 * math.cos(a) + np.cross(Lh, z0) * math.sin(a)
                + Lh * Lh.dot(z0) * (1 - math.cos(a)))

    def z_of(yq):
        out = np.empty(3)
        return np.array([(GQ.body_direction_quat(yq[:4], e, out), out[2])[1] for e in np.eye(3)])

    err_q = max(float(np.linalg.norm(z_of(rq.y_quat[:, k]) - z_exact(t))) for k, t in enumerate(rq.t))
    err_a = max(float(np.linalg.norm(z_of(ra.y_quat[:, k]) - z_exact(t))) for k, t in enumerate(ra.t))
    theta_min = min(float(np.arccos(np.clip(z_of(rq.y_quat[:, k])[2], -1, 1)))
                    for k in range(rq.y_quat.shape[1]))
    return {"err_quat": err_q, "err_auto": err_a, "theta_min": theta_min,
            "euler_stop": re.stop_reason, "euler_t_final": re.t_final,
            "quat_status": rq.status, "auto_status": ra.status,
            "auto_segments": len(ra.segments), "energy_drift": rq.drift["energy"],
            "L_drift": rq.drift["angular_momentum"], "norm_drift": rq.drift["quaternion_norm"]}


def numeric_checks():
    out = []
    dang, drate = general_vs_symtop(5.0)
    out.append(("general body (I_x = I_y) vs st.simulate, FAME 5 d: max angle diff (rad)", dang,
                1e-9, dang <= 1e-9))
    q = quat_vs_euler(days=10.0, n_out=1441)
    out.append(("quaternion vs Euler angles, FAME 10 d, rtol 1e-10: max attitude diff (rad)",
                q["max_attitude"], 1e-6, q["max_attitude"] <= 1e-6))
    out.append(("quaternion vs Euler angles, FAME 10 d: max |d theta| (rad)", q["max_dtheta"], 1e-6,
                q["max_dtheta"] <= 1e-6))
    out.append(("quaternion run FAME 10 d: max | |q| - 1 | before projection", q["norm_drift"],
                1e-7, q["norm_drift"] <= 1e-7))
    pp = pole_passage()
    ok = pp["euler_stop"] == "theta_singular" and pp["quat_status"] == 0 and pp["auto_status"] == 0
    out.append((f"torque-free through theta = 0 (theta_min {pp['theta_min']:.1e} rad; Euler form "
                f"stops: {pp['euler_stop']}): quaternion axis vs closed form", pp["err_quat"], 1e-7,
                ok and pp["err_quat"] <= 1e-7))
    out.append((f"same, formulation='auto' ({pp['auto_segments']} segments): axis vs closed form",
                pp["err_auto"], 1e-7, ok and pp["err_auto"] <= 1e-7 and pp["auto_segments"] >= 3))
    return out
