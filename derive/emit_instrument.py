"""Builder of generated/instrument.py: the scan geometry of derive/instrument.py."""

from symtop_gen.derive import symbols as S
from symtop_gen.derive.codegen import INERTIA, _src


def module_instrument():
    from symtop_gen.derive import instrument as I
    from symtop_gen.codegen.emitter import Function
    vp = list(I.viewport(0)) + list(I.viewport(1))
    fns = [
        Function("spin_axis", "Spin (body z) axis in reference-frame components, R^T e_z "
                 "(memo eq. 10).", [("angles", S.ANGLES)], list(I.spin_axis())),
        Function("viewports", "out = (v_1, v_2): the viewports at body azimuths +Gamma/2 "
                 "(preceding) and -Gamma/2 (following), reference frame.",
                 [("angles", S.ANGLES), ("basic", I.Gamma)], vp),
        Function("scan_phase", "out = (psi + Gamma/2, psi - Gamma/2): viewport scan phases from "
                 "the ascending node of the scan plane on the ref XY-plane, rad.",
                 [("angles", S.ANGLES), ("basic", I.Gamma)], [I.scan_phase(0), I.scan_phase(1)]),
        Function("transit_functions", "out = (g_1, g_2, s.v_1, s.v_2, s.z) with g_k = "
                 "s.(z x v_k): a star s transits viewport k where g_k falls through 0 with "
                 "s.v_k > 0; asin(s.z) is its across-scan angle.",
                 [("angles", S.ANGLES), ("star", I.STAR), ("basic", I.Gamma)],
                 I.transit_functions()),
        Function("ecliptic_lonlat", "out = (lambda - lambda_sun, beta) of a unit vector u in "
                 "Sun-line-frame components, rad.", [("u", I.U)], I.ecliptic_lonlat()),
        Function("star_direction", "Unit vector (Sun-line frame) at ecliptic longitude "
                 "lambda_sun + lonlat[0], latitude lonlat[1].",
                 [("lonlat", (I.lon, I.lat))], I.star_direction()),
        Function("angle_between", "atan2(|u x v|, u.v), rad: e.g. the attitude perturbation "
                 "between two spin axes.", [("u", I.U), ("v", I.VV)],
                 [I.angle_between()], scalar=True),
        Function("nutation_rate", "Torque-free coning rate of the symmetry axis about L, "
                 "I_z Omega_z / (I_xy cos theta_L), rad/s (memo eq. 18 with K = 0).",
                 [("theta_L", S.theta), ("Omega_z", S.Om_z), ("inertia", INERTIA)],
                 [I.nutation_rate()], scalar=True),
    ]
    return ("Scan geometry of a two-viewport spinning instrument (beyond the memo).",
            fns, _src("rotations", "rigid_body", "kinematics", "instrument", "emit_instrument",
                      "codegen"))
