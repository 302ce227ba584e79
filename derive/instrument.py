"""What the instrument sees: scan geometry of a two-viewport spinning astrometric instrument.

Beyond the memo (the memo's empty section 6).  Geometry only, no dynamics.

* The spin axis z_hat and the two viewports lie fixed in the body: the viewports are in the body
  xy-plane (perpendicular to the spin axis), at body azimuths +Gamma/2 (viewport 1, preceding)
  and -Gamma/2 (viewport 2, following), Gamma the basic angle (FAME: 84.3 deg).  Their
  reference-frame directions are R(phi, theta, psi)^T (cos g, sin g, 0)  (memo eq. 10).
* Scan phase of viewport k: the angle in the scan plane from the ascending node of the body
  xy-plane on the reference XY-plane (the intermediate x axis of R = Rz(psi) Rx(theta) Rz(phi))
  to the viewport: psi + g_k.
* A star s (unit vector, ref frame) transits viewport k when it lies in the half-plane spanned
  by z_hat and v_k: g_k = s . (z_hat x v_k) = 0 with s . v_k > 0.  As psi grows, v_k turns
  about z_hat toward z_hat x v_k, so g_k goes from > 0 to < 0 at the transit.  The star's
  across-scan angle (latitude above the scan plane) is asin(s . z_hat); an instrument with
  field half-width w sees the transit only when |s . z_hat| <= sin(w).
* Ecliptic coordinates in the Sun-line frame (+Z to the Sun, +Y ecliptic north, X = Y x Z, the
  orbital velocity along -X): a unit vector u has ecliptic latitude asin(u_Y) and ecliptic
  longitude lambda = lambda_sun + atan2(u_X, u_Z) (+X is at lambda_sun + 90 deg, since the
  Earth's velocity, -X, points to lambda_sun - 90 deg).
* Angle between two unit vectors: atan2(|a x b|, a . b) (accurate for small angles).
* Torque-free nutation (coning) rate of the symmetric top about its angular momentum:
  phi' = I_z Omega_z / (I_xy cos theta_L), the non-trivial steady solution of memo eq. (18) with
  K = 0, theta' = 0, theta'' = 0 (theta_L measured from L).
"""
import sympy as sp

from symtop_gen.derive import symbols as S
from symtop_gen.derive.rotations import R_body

Gamma = sp.Symbol("Gamma", positive=True)            # basic angle
s_X, s_Y, s_Z = sp.symbols("s_X s_Y s_Z", real=True)  # star direction, ref frame
u_X, u_Y, u_Z = sp.symbols("u_X u_Y u_Z", real=True)  # generic unit vector
v_X, v_Y, v_Z = sp.symbols("v_X v_Y v_Z", real=True)  # second generic unit vector
lon, lat = sp.symbols("lambda_rel beta_ecl", real=True)
STAR = (s_X, s_Y, s_Z)
U = (u_X, u_Y, u_Z)
VV = (v_X, v_Y, v_Z)
VIEWPORT_AZIMUTH = (Gamma / 2, -Gamma / 2)


def spin_axis():
    """Body z axis in reference-frame components: R^T e_z."""
    return R_body().T * sp.Matrix([0, 0, 1])


def viewport(k):
    """Viewport k (0 or 1) in reference-frame components: R^T (cos g_k, sin g_k, 0)."""
    g = VIEWPORT_AZIMUTH[k]
    return R_body().T * sp.Matrix([sp.cos(g), sp.sin(g), 0])


def scan_phase(k):
    """Angle in the scan plane from the ascending node to viewport k: psi + g_k."""
    return S.psi + VIEWPORT_AZIMUTH[k]


def node_direction():
    """Ascending node of the scan plane on the ref XY-plane: R_z(phi)^T e_x (ref frame)."""
    from symtop_gen.derive.rotations import R_z
    return R_z(S.phi).T * sp.Matrix([1, 0, 0])


def transit_functions():
    """(g_1, g_2, s.v_1, s.v_2, s.z): g_k = s.(z x v_k), zero at a transit of viewport k."""
    z = spin_axis()
    s = sp.Matrix(STAR)
    out = []
    for k in (0, 1):
        out.append(s.dot(z.cross(viewport(k))))
    out += [s.dot(viewport(0)), s.dot(viewport(1)), s.dot(z)]
    return [sp.simplify(e) for e in out]


def ecliptic_lonlat():
    """(lambda - lambda_sun, beta) of a unit vector u given in Sun-line-frame components."""
    return [sp.atan2(u_X, u_Z), sp.asin(u_Y)]


def star_direction():
    """Unit vector (Sun-line frame) of ecliptic longitude lambda_sun + lambda_rel, latitude beta."""
    return [sp.cos(lat) * sp.sin(lon), sp.sin(lat), sp.cos(lat) * sp.cos(lon)]


def angle_between():
    """atan2(|u x v|, u . v)."""
    u, v = sp.Matrix(U), sp.Matrix(VV)
    c = u.cross(v)
    return sp.atan2(sp.sqrt(c.dot(c)), u.dot(v))


def nutation_rate():
    """Torque-free coning rate phi' = I_z Omega_z / (I_xy cos theta_L), Omega_z = psi' + phi' cos theta."""
    from symtop_gen.derive.rigid_body import symmetric_top_accelerations
    acc = symmetric_top_accelerations()
    th2 = acc[1].subs({S.K_x: 0, S.K_y: 0, S.K_z: 0, S.dtheta: 0})
    # eliminate psi' in favour of Omega_z
    th2 = sp.simplify(th2.subs(S.dpsi, S.Om_z - S.dphi * sp.cos(S.theta)))
    sols = [r for r in sp.solve(sp.numer(sp.together(th2)), S.dphi) if r != 0]
    sols = [sp.simplify(r.subs(S.beta, (S.I_xy - S.I_z) / S.I_xy)) for r in sols]
    assert len(sols) == 1, sols
    return sols[0]


def check_rows():
    """Symbolic checks for `make check` (derive.verify.Row)."""
    from symtop_gen.derive.verify import statement as _st

    def statement(eq, q, res, what):
        return _st(eq, q, sp.Matrix(res), what)
    z, v1, v2 = spin_axis(), viewport(0), viewport(1)
    s = sp.Matrix(STAR)
    rows = [
        statement("instrument", "viewports are unit vectors", [sp.simplify(v1.dot(v1) - 1),
                  sp.simplify(v2.dot(v2) - 1)], "|v_k| = 1"),
        statement("instrument", "viewports perpendicular to the spin axis",
                  [sp.simplify(z.dot(v1)), sp.simplify(z.dot(v2))], "v_k . z = 0"),
        statement("instrument", "viewports separated by the basic angle",
                  [sp.simplify(v1.dot(v2) - sp.cos(Gamma))], "v_1 . v_2 = cos(Gamma)"),
        statement("instrument", "scan phase measured from the ascending node",
                  [sp.simplify(viewport(0).dot(node_direction()) - sp.cos(scan_phase(0))),
                   sp.simplify(node_direction().dot(z))],
                  "v_1 . n = cos(psi + Gamma/2), n . z = 0"),
        statement("instrument", "transit function vanishes for a star on the viewport",
                  [sp.simplify(transit_functions()[0].subs(dict(zip(STAR, list(v1)))))],
                  "g_1(s = v_1) = 0"),
    ]
    # viewport 1 leads: d g_1 / d psi = -(s . v_1) < 0 at the transit of s = v_1
    dg = sp.diff(transit_functions()[0], S.psi)
    rows.append(statement("instrument", "transit function decreasing through the transit",
                          [sp.simplify(dg + s.dot(v1))], "d g_1/d psi = -s . v_1"))
    st_dir = sp.Matrix(star_direction())
    ll = ecliptic_lonlat()
    rows.append(statement("instrument", "ecliptic coordinates invert the star direction",
                          [sp.simplify(sp.sin(ll[1].subs(dict(zip(U, st_dir)))) - sp.sin(lat)),
                           sp.simplify(st_dir.dot(st_dir) - 1)],
                          "asin(u_Y) = beta, |s| = 1"))
    w = nutation_rate()
    from symtop_gen.derive.rigid_body import symmetric_top_accelerations
    th2 = symmetric_top_accelerations()[1].subs({S.K_x: 0, S.K_y: 0, S.K_z: 0, S.dtheta: 0})
    th2 = th2.subs(S.beta, (S.I_xy - S.I_z) / S.I_xy).subs(S.dpsi, S.Om_z - S.dphi * sp.cos(S.theta))
    rows.append(statement("instrument", "torque-free coning rate is a steady solution of eq. (18)",
                          [sp.simplify(th2.subs(S.dphi, w))],
                          "theta'' = 0 at phi' = I_z Omega_z/(I_xy cos theta)"))
    return rows
