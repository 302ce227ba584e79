"""SymPy derivations of the memo's results, one module per memo section.

Data flows one way: ``derive/`` -> ``generated/`` (by ``python -m symtop_gen.derive``) -> ``symtop_gen``.

=====================  ===========================================================
module                 memo equations
=====================  ===========================================================
rotations              (6)-(12)   rotation matrices, Euler angles
kinematics             (13)-(14)  body angular velocity from R
rigid_body             (1)-(5), (15)-(22)  Euler's equations, symmetric top, integral
cone_geometry          (23)-(27)  conical coordinates of the shield
surface_force          (28)-(36)  force on a lit surface element, the two pressures
cone_torque            (37)-(48)  torque on the cone frustum
flattop_torque         (49)-(50)  torque on the flat top
equations_of_motion    (51)-(54)  assembled equations, K_i = G g_i
precession             (55)-(61)  fast-top precession and its nulling
partly_lit             beyond the memo: cone torque on a partly lit shield
instrument             beyond the memo: scan geometry, transits (emit_instrument)
general_body           beyond the memo: eq. (15) for any body (emit_general_body)
quaternion             beyond the memo: quaternion + body rates (emit_quaternion)
sunline_frame          beyond the memo: Euler angles from the Sun-line frame (emit_sunline)
earth_orbit            beyond the memo: lambda', lambda'', (1 AU/r)^2 of a Kepler orbit
exact                  beyond the memo: E = T + V, L . p_hat conserved; f(c), elliptic form
memo_printed           the memo's equations as printed (comparison only)
verify                 derived vs printed: the verdict table
codegen                what is emitted into generated/
=====================  ===========================================================
"""
