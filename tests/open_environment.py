"""A new environment in one module, to show that the models and propagators are open: a Sun
that turns about the reference Z axis at an arbitrary constant rate Omega_s,

    p_hat(t) = (sin b cos(Omega_s t), sin b sin(Omega_s t), -cos b),

with pressure P.  The torque is the generated fully lit shield + top torque (memo eqs. 47, 49)
of p_hat(t) in body components (memo eq. 37, in Euler angles or with R(q)), the accelerations
the generated memo eq. (18) (symmetric top) or Euler's equations with q' = q (x) (0, Omega) / 2
(generated quat_accel).  It compiles to a System and runs through every propagator that needs
nothing more than a right-hand side -- no propagator code knows it.
"""
import math
from dataclasses import dataclass

import numba
import numpy as np

from symtop_gen.generated import quaternion as GQ
from symtop_gen.generated import shield_torque as GS
from symtop_gen.generated import symtop_rhs as GR
from symtop_gen.models import general_body as GBM
from symtop_gen.models.model import Environment
from symtop_gen.models.shield import check_lit
from symtop_gen.models.system import TimeDependence

# p = (I_x, I_y, I_z, b, Omega_s, P) + geom (8) + (s_lo, s_hi)
N_HEAD = 6


@numba.njit(cache=True)
def p_ref(t, p, out):
    out[0] = math.sin(p[3]) * math.cos(p[4] * t)
    out[1] = math.sin(p[3]) * math.sin(p[4] * t)
    out[2] = -math.cos(p[3])


@numba.njit(cache=True)
def rhs_euler(t, y, p, out):
    ph, pb, K, acc = np.empty(3), np.empty(3), np.empty(3), np.empty(3)
    p_ref(t, p, ph)
    GS.body_direction(y[:3], ph, pb)
    GS.torque_total(pb, p[N_HEAD:N_HEAD + 8], p[5], K)
    GR.accel_symtop(y, K, p[1:3], acc)
    out[0], out[1], out[2] = y[3], y[4], y[5]
    out[3], out[4], out[5] = acc[0], acc[1], acc[2]


@numba.njit(cache=True)
def rhs_quat(t, y, p, out):
    ph, pb, K = np.empty(3), np.empty(3), np.empty(3)
    p_ref(t, p, ph)
    GQ.body_direction_quat(y[:4], ph, pb)
    GS.torque_total(pb, p[N_HEAD:N_HEAD + 8], p[5], K)
    GQ.quat_accel(y, K, p[0:3], out)


@numba.njit(cache=True)
def events_euler(t, y, p, out):
    ph, pb, m = np.empty(3), np.empty(3), np.empty(2)
    p_ref(t, p, ph)
    GS.body_direction(y[:3], ph, pb)
    GS.lit_margins(pb, p[N_HEAD:N_HEAD + 8], m)
    out[0], out[1] = m[0], m[1]
    out[2] = abs(math.sin(y[1])) - p[N_HEAD + 8]


@numba.njit(cache=True)
def events_quat(t, y, p, out):
    ph, pb, m = np.empty(3), np.empty(3), np.empty(2)
    p_ref(t, p, ph)
    GQ.body_direction_quat(y[:4], ph, pb)
    GS.lit_margins(pb, p[N_HEAD:N_HEAD + 8], m)
    out[0], out[1] = m[0], m[1]
    out[2] = p[N_HEAD + 9] - GQ.sin_theta_quat(y[:4])


@dataclass(frozen=True, eq=False)
class RotatingSun(Environment):
    """The Sun at angle b (rad) from -Z, turning about Z at Omega_s (rad/s); pressure P."""
    b: float
    Omega_s: float
    P: float
    kind = "rotating_sun"

    def p_hat(self, t):
        out = np.empty(3)
        p_ref(t, np.array([0, 0, 0, self.b, self.Omega_s, self.P], float), out)
        return out

    def system(self, spacecraft, y0, formulation, options):
        body, sym = GBM._body(spacecraft)
        if sym is None:
            raise ValueError("spacecraft: this environment is written for the symmetric top")
        ye0, yq0 = GBM.start_state(y0, formulation)
        s_lo, s_hi = GBM.pole_limits(formulation, options.switch_angle)
        check_lit(body, GBM._pb_quat(yq0, self.p_hat(0.0)), name="y0")
        p = np.concatenate([body.inertia3, [self.b, self.Omega_s, self.P], body.geom,
                            [s_lo, s_hi]])

        def drift(yq0_, end, norm_dev):
            return {"quaternion_norm": norm_dev,
                    "axial_rate": abs(end.y_quat[6] - yq0_[6]) / abs(yq0_[6])}

        return GBM.attitude_system(f"symmetric top under {self!r}", formulation, ye0, yq0, s_lo,
                                   (rhs_euler, p, events_euler), (rhs_quat, p, events_quat),
                                   drift, time=TimeDependence("analytic"), label="-rotating-sun")
