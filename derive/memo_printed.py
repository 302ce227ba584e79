"""The equations of Murison (1999), "Solar wind and irradiance fluctuation effects on the spin
dynamics of FAME", AS PRINTED -- for comparison only.

This module is a literal SymPy transcription of the printed equations (1)-(61) as read in
``/work/shared/memo_equations.md`` (which is already in this project's notation: memo omega, psi,
eta -> phi, theta, psi).  Nothing here has been corrected, simplified or checked; typos,
dimensionally odd terms and lost brackets are reproduced on purpose.  Where the extracted text is
ambiguous the md file lists readings A, B, C, ...; each is transcribed under its own label.  A part
with a single reading uses the label ``"printed"``.

Do not use anything in here as physics.  The derivation lives elsewhere; this is the yardstick it is
compared against.

``printed()`` returns ``{eq_key: {part: {reading: Expr | Matrix}}}``.  It is cached and does no
simplification.

Conventions:

* ``dphi, dtheta, dpsi`` stand for d(phi)/dt = Omega_phi etc.; ``ddphi`` ... for d/dt Omega_phi ...;
  ``dddphi`` ... for d^2/dt^2 Omega_phi ... (eq 55).
* ``sin2x`` of the print is read as sin(x)**2 (as the md file does).
* Where the print has ``sin(theta) * d/dt Omega`` on the left (eqs 18, 51, 55), the value is the
  printed right-hand side divided by sin(theta).
* Eq 41 uses a generic position vector with the module-level symbols ``R_RHO, R_GAMMA, R_ALPHA``;
  these are the only symbols not taken from :mod:`derive.symbols`.
"""
from __future__ import annotations

import functools

import sympy as sp

from symtop_gen.derive import symbols as S

# the generic position vector r (conical components) of eq 41 -- the only stray symbols allowed
R_RHO, R_GAMMA, R_ALPHA = sp.symbols("r_rho r_gamma r_alpha", real=True)

__all__ = ["printed", "R_RHO", "R_GAMMA", "R_ALPHA"]


def _one(expr):
    """A single-reading part."""
    return {"printed": expr}


@functools.lru_cache(maxsize=None)
def printed() -> dict[str, dict[str, dict[str, object]]]:
    """eq key (str, e.g. "18") -> part name -> reading label -> sympy Expr or Matrix.

    The memo as printed (readings per ``memo_equations.md``), for comparison only.
    """
    sin, cos, tan, pi, Rat, M = sp.sin, sp.cos, sp.tan, sp.pi, sp.Rational, sp.Matrix

    phi, theta, psi = S.phi, S.theta, S.psi
    dphi, dtheta, dpsi = S.dphi, S.dtheta, S.dpsi
    ddphi, ddtheta, ddpsi = S.ddphi, S.ddtheta, S.ddpsi
    dddphi, dddtheta, dddpsi = S.dddphi, S.dddtheta, S.dddpsi  # noqa: F841 (named for clarity)
    Ix, Iy, Iz, Ixy, beta = S.I_x, S.I_y, S.I_z, S.I_xy, S.beta
    Kx, Ky, Kz = S.K_x, S.K_y, S.K_z
    kappa = S.kappa
    a, b, h, alpha = S.a, S.b, S.h, S.alpha
    A, A_C, A_T = S.A, S.A_C, S.A_T
    rho, gamma = S.rho, S.gamma
    x, y, z = S.x, S.y, S.z
    P, dS, gN, chi = S.P, S.dS, S.gamma_N, S.chi
    pX, pY, pZ = S.p_X, S.p_Y, S.p_Z
    prho, pgam, palp = S.p_rho, S.p_gamma, S.p_alpha
    B1, B2, Q, U, V, W = S.B1, S.B2, S.Q, S.U, S.V, S.W
    G, G_C, G_T = S.G, S.G_C, S.G_T
    g0, g1 = S.g0, S.g1
    K1, K2, K3 = S.K1, S.K2, S.K3
    t = S.t

    sth, cth = sin(theta), cos(theta)
    sps, cps = sin(psi), cos(psi)
    sph, cph = sin(phi), cos(phi)
    sal, cal = sin(alpha), cos(alpha)
    sga, cga = sin(gamma), cos(gamma)
    cchi = cos(chi)

    out: dict[str, dict[str, dict[str, object]]] = {}

    # ------------------------------------------------------------------ eq 1
    # md (1): L = ∫ r×v dm = ∫ r×Ω×r dm = ∫[r²Ω − (Ω·r) r] dm = ∫[r²δ·Ω − (r·Ω) r] dm
    #         = ∫(r²δ − r r) dm·Ω = I·Ω
    # md glyph note: `r % W % r` reads as r×(Ω×r) or (r×Ω)×r.
    r = M([x, y, z])
    Om = M([S.Om_x, S.Om_y, S.Om_z])
    r2 = x**2 + y**2 + z**2
    out["1"] = {
        "integrand": {
            "A": r.cross(Om.cross(r)),
            "B": (r.cross(Om)).cross(r),
        },
        "tensor": _one((r2 * sp.eye(3) - r * r.T) * Om),
    }

    # ------------------------------------------------------------------ eq 4
    # md (4): I_x d/dt Ω_x + (I_z − I_y) Ω_y Ω_z − K_x = 0
    #         I_y d/dt Ω_y + (I_x − I_z) Ω_x Ω_z − K_y = 0
    #         I_z d/dt Ω_z + (I_y − I_x) Ω_x Ω_y − K_z = 0
    out["4"] = {
        "residuals": _one(M([
            Ix * S.dOm_x + (Iz - Iy) * S.Om_y * S.Om_z - Kx,
            Iy * S.dOm_y + (Ix - Iz) * S.Om_x * S.Om_z - Ky,
            Iz * S.dOm_z + (Iy - Ix) * S.Om_x * S.Om_y - Kz,
        ])),
    }

    # ------------------------------------------------------------------ eq 8
    # md (8): R_z(κ) ≡ ((cos κ, sin κ, 0), (−sin κ, cos κ, 0), (0, 0, 1))
    Rz = M([
        [cos(kappa), sin(kappa), 0],
        [-sin(kappa), cos(kappa), 0],
        [0, 0, 1],
    ])
    out["8"] = {"Rz": _one(Rz)}

    # ------------------------------------------------------------------ eq 9
    # md (9): R_x(κ) ≡ ((1, 0, 0), (0, cos κ, sin κ), (0, −sin κ, cos κ))
    Rx = M([
        [1, 0, 0],
        [0, cos(kappa), sin(kappa)],
        [0, -sin(kappa), cos(kappa)],
    ])
    out["9"] = {"Rx": _one(Rx)}

    # ------------------------------------------------------------------ eq 6
    # md (6): R(φ,θ,ψ) = R_z(ψ) R_x(θ) R_z(φ)   (built from the printed eqs 8, 9)
    out["6"] = {
        "R": _one(Rz.subs(kappa, psi) * Rx.subs(kappa, theta) * Rz.subs(kappa, phi)),
    }

    # ------------------------------------------------------------------ eq 10
    # md (10): R(φ,θ,ψ) =
    #   (cosψcosφ − sinψcosθsinφ,   cosψsinφ + sinψcosθcosφ,  sinψsinθ)
    #   (−sinψcosφ − cosψcosθsinφ, −sinψsinφ + cosψcosθcosφ, cosψsinθ)
    #   (sinθsinφ,                  −sinθcosφ,                 cosθ)
    out["10"] = {
        "R": _one(M([
            [cps * cph - sps * cth * sph, cps * sph + sps * cth * cph, sps * sth],
            [-sps * cph - cps * cth * sph, -sps * sph + cps * cth * cph, cps * sth],
            [sth * sph, -sth * cph, cth],
        ])),
    }

    # ------------------------------------------------------------------ eq 12
    # md (12): R_y(κ) ≡ ((cos κ, 0, −sin κ), (0, 1, 0), (sin κ, 0, cos κ))
    out["12"] = {
        "Ry": _one(M([
            [cos(kappa), 0, -sin(kappa)],
            [0, 1, 0],
            [sin(kappa), 0, cos(kappa)],
        ])),
    }

    # ------------------------------------------------------------------ eq 13
    # md (13): Ω_φ = dφ/dt R(0,θ,ψ)(0,0,1) = dφ/dt (sinψ sinθ, cosψ sinθ, cosθ)
    #          Ω_θ = dθ/dt R(0,0,ψ)(1,0,0) = dθ/dt (cosψ, −sinψ, 0)
    #          Ω_ψ = dψ/dt R(0,0,0)(0,0,1) = dψ/dt (0, 0, 1)
    out["13"] = {
        "Omega_phi": _one(dphi * M([sps * sth, cps * sth, cth])),
        "Omega_theta": _one(dtheta * M([cps, -sps, 0])),
        "Omega_psi": _one(dpsi * M([0, 0, 1])),
    }

    # ------------------------------------------------------------------ eq 14
    # md (14): Ω_φ+Ω_θ+Ω_ψ = (Ω_x,Ω_y,Ω_z) = (dφ/dt sinψ sinθ + dθ/dt cosψ,
    #                                           dφ/dt cosψ sinθ − dθ/dt sinψ,
    #                                           dφ/dt cosθ + dψ/dt)
    out["14"] = {
        "Omega": _one(M([
            dphi * sps * sth + dtheta * cps,
            dphi * cps * sth - dtheta * sps,
            dphi * cth + dpsi,
        ])),
    }

    # ------------------------------------------------------------------ eq 15
    # md (15) Reading A (literal; no grouping brackets)
    # line 1: θ̈cosψ + φ̈sinψsinθ + (Iz−Iy)/Ix φ̇²cosθ + (Ix−Iy+Iz)/Ix ψ̇φ̇ sinθcosψ
    #         + (Ix+Iy−Iz)/Ix φ̇cosθ − (Ix−Iy+Iz)/Ix ψ̇θ̇ sinψ − Kx/Ix = 0
    l1A = (ddtheta * cps + ddphi * sps * sth
           + (Iz - Iy) / Ix * dphi**2 * cth
           + (Ix - Iy + Iz) / Ix * dpsi * dphi * sth * cps
           + (Ix + Iy - Iz) / Ix * dphi * cth
           - (Ix - Iy + Iz) / Ix * dpsi * dtheta * sps
           - Kx / Ix)
    # line 2: −θ̈sinψ + φ̈cosψsinθ + (Ix−Iz)/Iy φ̇²cosθ + (Ix−Iy−Iz)/Iy ψ̇φ̇ sinθsinψ
    #         + (Ix+Iy−Iz)/Iy φ̇cosθ + (Ix−Iy−Iz)/Iy ψ̇θ̇ cosψ − Ky/Iy = 0
    l2A = (-ddtheta * sps + ddphi * cps * sth
           + (Ix - Iz) / Iy * dphi**2 * cth
           + (Ix - Iy - Iz) / Iy * dpsi * dphi * sth * sps
           + (Ix + Iy - Iz) / Iy * dphi * cth
           + (Ix - Iy - Iz) / Iy * dpsi * dtheta * cps
           - Ky / Iy)
    # line 3: ψ̈ + φ̈cosθ − (Ix−Iy)/Iz φ̇² cosψ sinψ sin²θ + 2 (Ix−Iy)/Iz sin²ψ
    #         − (Ix−Iy+Iz)/Iz θ̇φ̇ sinθ + (Ix−Iy)/Iz θ̇² cosψ sinψ − Kz/Iz = 0
    l3A = (ddpsi + ddphi * cth
           - (Ix - Iy) / Iz * dphi**2 * cps * sps * sth**2
           + 2 * (Ix - Iy) / Iz * sps**2
           - (Ix - Iy + Iz) / Iz * dtheta * dphi * sth
           + (Ix - Iy) / Iz * dtheta**2 * cps * sps
           - Kz / Iz)
    # md (15) Reading B (grouped: the trailing factors multiply the whole group)
    # line 1: θ̈cosψ + φ̈sinψsinθ + [(Iz−Iy)/Ix φ̇²cosθ + (Ix−Iy+Iz)/Ix ψ̇φ̇] sinθcosψ
    #         + [(Ix+Iy−Iz)/Ix φ̇cosθ − (Ix−Iy+Iz)/Ix ψ̇] θ̇ sinψ − Kx/Ix = 0
    l1B = (ddtheta * cps + ddphi * sps * sth
           + ((Iz - Iy) / Ix * dphi**2 * cth + (Ix - Iy + Iz) / Ix * dpsi * dphi) * sth * cps
           + ((Ix + Iy - Iz) / Ix * dphi * cth - (Ix - Iy + Iz) / Ix * dpsi) * dtheta * sps
           - Kx / Ix)
    # line 2: −θ̈sinψ + φ̈cosψsinθ + [(Ix−Iz)/Iy φ̇²cosθ + (Ix−Iy−Iz)/Iy ψ̇φ̇] sinθsinψ
    #         + [(Ix+Iy−Iz)/Iy φ̇cosθ + (Ix−Iy−Iz)/Iy ψ̇] θ̇ cosψ − Ky/Iy = 0
    l2B = (-ddtheta * sps + ddphi * cps * sth
           + ((Ix - Iz) / Iy * dphi**2 * cth + (Ix - Iy - Iz) / Iy * dpsi * dphi) * sth * sps
           + ((Ix + Iy - Iz) / Iy * dphi * cth + (Ix - Iy - Iz) / Iy * dpsi) * dtheta * cps
           - Ky / Iy)
    # line 3: ψ̈ + φ̈cosθ − (Ix−Iy)/Iz φ̇² cosψ sinψ sin²θ
    #         + [2 (Ix−Iy)/Iz sin²ψ − (Ix−Iy+Iz)/Iz] θ̇φ̇ sinθ + (Ix−Iy)/Iz θ̇² cosψ sinψ − Kz/Iz = 0
    l3B = (ddpsi + ddphi * cth
           - (Ix - Iy) / Iz * dphi**2 * cps * sps * sth**2
           + (2 * (Ix - Iy) / Iz * sps**2 - (Ix - Iy + Iz) / Iz) * dtheta * dphi * sth
           + (Ix - Iy) / Iz * dtheta**2 * cps * sps
           - Kz / Iz)
    out["15"] = {
        "line1": {"A": l1A, "B": l1B},
        "line2": {"A": l2A, "B": l2B},
        "line3": {"A": l3A, "B": l3B},
    }

    # ------------------------------------------------------------------ eq 16
    # md (16): β ≡ (I_xy − I_z)/I_xy
    out["16"] = {"beta": _one((Ixy - Iz) / Ixy)}

    # ------------------------------------------------------------------ eq 17
    # md (17) Reading A line 1: θ̈cosψ + φ̈sinψsinθ + (1−β)ψ̇φ̇ − βφ̇²cosθ sinθ cosψ
    #                           + (1+β)φ̇cosθ − (1−β)ψ̇θ̇ sinψ − Kx/Ixy = 0
    s1A = (ddtheta * cps + ddphi * sps * sth
           + (1 - beta) * dpsi * dphi
           - beta * dphi**2 * cth * sth * cps
           + (1 + beta) * dphi * cth
           - (1 - beta) * dpsi * dtheta * sps
           - Kx / Ixy)
    # md (17) Reading A line 2: −θ̈sinψ + φ̈cosψsinθ − (1−β)ψ̇φ̇ − βφ̇²cosθ sinθ sinψ
    #                           + (1+β)φ̇cosθ − (1−β)ψ̇θ̇ cosψ − Ky/Ixy = 0
    s2A = (-ddtheta * sps + ddphi * cps * sth
           - (1 - beta) * dpsi * dphi
           - beta * dphi**2 * cth * sth * sps
           + (1 + beta) * dphi * cth
           - (1 - beta) * dpsi * dtheta * cps
           - Ky / Ixy)
    # md (17) Reading A line 3 (= all readings): ψ̈ + φ̈cosθ − φ̇θ̇ sinθ − Kz/((1−β)Ixy) = 0
    s3 = (ddpsi + ddphi * cth - dphi * dtheta * sth - Kz / ((1 - beta) * Ixy))
    # md (17) Reading B line 1: θ̈cosψ + φ̈sinψsinθ + [(1−β)ψ̇φ̇ − βφ̇²cosθ] sinθcosψ
    #                           + [(1+β)φ̇cosθ − (1−β)ψ̇] θ̇ sinψ − Kx/Ixy = 0
    s1B = (ddtheta * cps + ddphi * sps * sth
           + ((1 - beta) * dpsi * dphi - beta * dphi**2 * cth) * sth * cps
           + ((1 + beta) * dphi * cth - (1 - beta) * dpsi) * dtheta * sps
           - Kx / Ixy)
    # md (17) Reading B line 2: −θ̈sinψ + φ̈cosψsinθ − [(1−β)ψ̇φ̇ − βφ̇²cosθ] sinθsinψ
    #                           + [(1+β)φ̇cosθ − (1−β)ψ̇] θ̇ cosψ − Ky/Ixy = 0
    s2B = (-ddtheta * sps + ddphi * cps * sth
           - ((1 - beta) * dpsi * dphi - beta * dphi**2 * cth) * sth * sps
           + ((1 + beta) * dphi * cth - (1 - beta) * dpsi) * dtheta * cps
           - Ky / Ixy)
    # md (17) Reading C line 2: −θ̈sinψ + φ̈cosψsinθ + [−(1−β)ψ̇φ̇ − βφ̇²cosθ] sinθsinψ
    #                           + [(1+β)φ̇cosθ − (1−β)ψ̇] θ̇ cosψ − Ky/Ixy = 0
    s2C = (-ddtheta * sps + ddphi * cps * sth
           + (-(1 - beta) * dpsi * dphi - beta * dphi**2 * cth) * sth * sps
           + ((1 + beta) * dphi * cth - (1 - beta) * dpsi) * dtheta * cps
           - Ky / Ixy)
    out["17"] = {
        "line1": {"A": s1A, "B": s1B},
        "line2": {"A": s2A, "B": s2B, "C": s2C},
        "line3": {"printed": s3},
    }

    # ------------------------------------------------------------------ eq 18
    # md (18) line 4: sinθ d/dt Ω_φ = [(1−β)Ω_ψ − (1+β)cosθ Ω_φ] Ω_θ + (Kx sinψ + Ky cosψ)/Ixy
    e18_4 = (((1 - beta) * dpsi - (1 + beta) * cth * dphi) * dtheta
             + (Kx * sps + Ky * cps) / Ixy) / sth
    # md (18) line 5 A: d/dt Ω_θ = β cosθ Ω_φ² − (1−β)Ω_ψΩ_φ sinθ + (Kx cosψ − Ky sinψ)/Ixy
    e18_5A = (beta * cth * dphi**2 - (1 - beta) * dpsi * dphi * sth
              + (Kx * cps - Ky * sps) / Ixy)
    # md (18) line 5 B: d/dt Ω_θ = [β cosθ Ω_φ² − (1−β)Ω_ψΩ_φ] sinθ + (Kx cosψ − Ky sinψ)/Ixy
    e18_5B = ((beta * cth * dphi**2 - (1 - beta) * dpsi * dphi) * sth
              + (Kx * cps - Ky * sps) / Ixy)
    # md (18) line 6 A: sinθ d/dt Ω_ψ = [(1+β cos²θ)Ω_φ − (1−β)cosθ Ω_ψ] Ω_θ
    #                   + Kz sinθ/((1−β)Ixy) − (Kx sinψ + Ky cosψ)/Ixy cosθ
    e18_6A = (((1 + beta * cth**2) * dphi - (1 - beta) * cth * dpsi) * dtheta
              + Kz * sth / ((1 - beta) * Ixy)
              - (Kx * sps + Ky * cps) / Ixy * cth) / sth
    # md (18) line 6 B: as A, but with last term −(Kx sinψ + Ky cosψ)/(Ixy cosθ)
    e18_6B = (((1 + beta * cth**2) * dphi - (1 - beta) * cth * dpsi) * dtheta
              + Kz * sth / ((1 - beta) * Ixy)
              - (Kx * sps + Ky * cps) / (Ixy * cth)) / sth
    out["18"] = {
        "line4": _one(e18_4),
        "line5": {"A": e18_5A, "B": e18_5B},
        "line6": {"A": e18_6A, "B": e18_6B},
    }

    # ------------------------------------------------------------------ eq 19
    # md (19) Reading A (literal): d/dt dψ/dt + dφ/dt cosθ = Kz/((1−β)Ixy)
    # md (19) Reading B: d/dt (dψ/dt + dφ/dt cosθ) = Kz/((1−β)Ixy)   [d/dt expanded by hand]
    out["19"] = {
        "residual": {
            "A": ddpsi + dphi * cth - Kz / ((1 - beta) * Ixy),
            "B": ddpsi + ddphi * cth - dphi * dtheta * sth - Kz / ((1 - beta) * Ixy),
        },
    }

    # ------------------------------------------------------------------ eq 20
    # md (20): Ω_ψ + Ω_φ cosθ = const
    out["20"] = {"integral": _one(dpsi + dphi * cth)}

    # ------------------------------------------------------------------ eq 23
    # md (23): tan α = (r − a)/(h − z); the flat reading r − a/(h − z) is not excluded
    out["23"] = {
        "tan_alpha": {
            "A": (S.r_cyl - a) / (h - z),
            "B": S.r_cyl - a / (h - z),
        },
    }

    # ------------------------------------------------------------------ eq 24
    # md (24): x² + y² − [a + (h − z) tan α]² = 0
    out["24"] = {"residual": _one(x**2 + y**2 - (a + (h - z) * tan(alpha))**2)}

    # ------------------------------------------------------------------ eq 25
    # md (25): x = ρ sinα cosγ, y = ρ sinα sinγ
    #          Reading A: z = h + a/tanα − ρ cosα ; Reading B: z = (h + a)/tanα − ρ cosα
    xyz25A = M([rho * sal * cga, rho * sal * sga, h + a / tan(alpha) - rho * cal])
    xyz25B = M([rho * sal * cga, rho * sal * sga, (h + a) / tan(alpha) - rho * cal])
    out["25"] = {"xyz": {"A": xyz25A, "B": xyz25B}}

    # ------------------------------------------------------------------ eq 27
    # md (27): R(α,γ) = ((sinα cosγ, −sinγ, cosα cosγ),
    #                    (sinα sinγ,  cosγ, cosα sinγ),
    #                    (−cosα,      0,    sinα))
    Rag = M([
        [sal * cga, -sga, cal * cga],
        [sal * sga, cga, cal * sga],
        [-cal, 0, sal],
    ])
    out["27"] = {"R": _one(Rag)}

    # ------------------------------------------------------------------ eq 28
    # md (28): (dF_⊥, dF_∥) = P·dS·cosγ_N·((1 + A) cosγ_N, (1 − A) sinγ_N)
    out["28"] = {
        "dF": _one(P * dS * cos(gN) * M([(1 + A) * cos(gN), (1 - A) * sin(gN)])),
    }

    # eqs 29, 30: skipped per brief.

    # ------------------------------------------------------------------ eq 31
    # md (31) Reading A (literal; no brace):
    #   P·dS·cosγ_N·(1 + A)cosγ_N·(0,0,1) + (1 − A)(p_ρ, p_γ, p_α − cosγ_N)
    # md (31) Reading B (the prefactor multiplies both terms):
    #   P·dS·cosγ_N·[(1 + A)cosγ_N (0,0,1) + (1 − A)(p_ρ, p_γ, p_α − cosγ_N)]
    e_z = M([0, 0, 1])
    p_c = M([prho, pgam, palp - cos(gN)])
    out["31"] = {
        "dF": {
            "A": P * dS * cos(gN) * (1 + A) * cos(gN) * e_z + (1 - A) * p_c,
            "B": P * dS * cos(gN) * ((1 + A) * cos(gN) * e_z + (1 - A) * p_c),
        },
    }

    # ------------------------------------------------------------------ eq 34
    # md (34): cos χ ≡ −P·N = −cos γ_N
    out["34"] = {"cos_chi": _one(-cos(gN))}

    # ------------------------------------------------------------------ eq 35
    # md (35): (dF_ρ,dF_γ,dF_α) = P·dS·cosχ·((1 − A)p_ρ, (1 − A)p_γ, (1 − A)p_α − 2A cosχ)
    out["35"] = {
        "dF": _one(P * dS * cchi * M([
            (1 - A) * prho,
            (1 - A) * pgam,
            (1 - A) * palp - 2 * A * cchi,
        ])),
    }

    # ------------------------------------------------------------------ eq 36
    # md (36): χ ≈ V_orb/V_wind ≈ (30 km/sec)/(400 km/sec) ≈ 4.3 deg
    out["36"] = {
        "chi_deg": _one(Rat(43, 10)),
        "ratio": _one(S.V_orb / S.V_wind),
    }

    # ------------------------------------------------------------------ eq 38
    # md (38) Reading A:
    #   cosχ = {−cosα[cosγ(cosψcosφ − sinψcosθsinφ) − sinγ(sinψcosφ + cosψcosθsinφ)] + sinα sinθ sinφ} p_X
    #        + {−cosα[cosγ(cosψsinφ + sinψcosθcosφ) − sinγ(sinψsinφ − cosψcosθcosφ)] − sinα sinθ cosφ} p_Y
    #        − [cosα(cosγ sinψ sinθ + sinγ cosψ sinθ) + sinα cosθ] p_Z
    # md (38) Reading B:
    #   cosχ = −{cosα[cosγ(cosψcosφ − sinψcosθsinφ) − sinγ(sinψcosφ + cosψcosθsinφ)] + sinα sinθ sinφ} p_X
    #        − {cosα[cosγ(cosψsinφ + sinψcosθcosφ) − sinγ(sinψsinφ − cosψcosθcosφ)] − sinα sinθ cosφ} p_Y
    #        − [cosα(cosγ sinψ sinθ + sinγ cosψ sinθ) + sinα cosθ] p_Z
    brX = cga * (cps * cph - sps * cth * sph) - sga * (sps * cph + cps * cth * sph)
    brY = cga * (cps * sph + sps * cth * cph) - sga * (sps * sph - cps * cth * cph)
    zline = -(cal * (cga * sps * sth + sga * cps * sth) + sal * cth) * pZ
    out["38"] = {
        "cos_chi": {
            "A": ((-cal * brX + sal * sth * sph) * pX
                  + (-cal * brY - sal * sth * cph) * pY
                  + zline),
            "B": (-(cal * brX + sal * sth * sph) * pX
                  - (cal * brY - sal * sth * cph) * pY
                  + zline),
        },
    }

    # ------------------------------------------------------------------ eq 40
    # md (40): (F_ρ,F_γ,F_α) = P ∫_0^{2π} ∫_f^{f+S} cosχ·((1 − A_C)p_ρ, (1 − A_C)p_γ,
    #                          (1 − A_C)p_α − 2A_C cosχ)·ρ sinα dρ dγ
    # md (after 42): f = a/sinα, f + S = b/sinα
    vecC = M([
        (1 - A_C) * prho,
        (1 - A_C) * pgam,
        (1 - A_C) * palp - 2 * A_C * cchi,
    ])
    out["40"] = {
        "integrand": _one(P * cchi * vecC * rho * sal),
        "limits": _one(M([a / sal, b / sal])),
    }

    # ------------------------------------------------------------------ eq 41
    # md (41): (K_ρ,K_γ,K_α) = ∫_0^{2π} ∫_f^{f+S} r × ((1 − A_C)p_ρ, (1 − A_C)p_γ,
    #                          (1 − A_C)p_α − 2A_C cosχ)·cosχ·ρ sinα dρ dγ   (no P printed)
    r_gen = M([R_RHO, R_GAMMA, R_ALPHA])
    out["41"] = {"integrand": _one(r_gen.cross(vecC) * cchi * rho * sal)}

    # ------------------------------------------------------------------ eq 42
    # md (42) Reading A: r = R(α,γ)^{-1}(x,y,z) = R(α,γ)^{-1}(ρ sinα cosγ, ρ sinα sinγ, h + a/tanα − ρ cosα)
    #                      = (−h cosα − a cos²α/sinα + ρ, 0, h sinα + a cosα)
    # md (42) Reading B: as A, but the third entry of the middle vector is (h + a)/tanα − ρ cosα
    r_cone = M([-h * cal - a * cal**2 / sal + rho, 0, h * sal + a * cal])
    out["42"] = {
        "r_cone": {"A": r_cone, "B": r_cone.copy()},
        "xyz": {"A": xyz25A.copy(), "B": xyz25B.copy()},
    }

    # ------------------------------------------------------------------ eq 43
    # md (43) Reading A: P(b − a) ∫_0^{2π} (−B_2 p_γ,
    #                                      B_2 p_ρ + B_1 Q p_α cosχ − 2 B_1 A_C cosχ,
    #                                      B_2 (1 − A_C) P_γ cosχ) cosχ dγ
    # md (43) Reading B: third-row and p_α `cos x` dropped:
    #                    (−B_2 p_γ, B_2 p_ρ + B_1 Q p_α − 2 B_1 A_C cosχ, B_2 (1 − A_C) P_γ) cosχ
    # md (43) Reading C: as B, but with the third row −B_1 Q p_γ
    # (P_γ = P·p_γ by eq 32)
    Pgam = P * pgam
    v43 = {
        "A": M([
            -B2 * pgam,
            B2 * prho + B1 * Q * palp * cchi - 2 * B1 * A_C * cchi,
            B2 * (1 - A_C) * Pgam * cchi,
        ]),
        "B": M([
            -B2 * pgam,
            B2 * prho + B1 * Q * palp - 2 * B1 * A_C * cchi,
            B2 * (1 - A_C) * Pgam,
        ]),
        "C": M([
            -B2 * pgam,
            B2 * prho + B1 * Q * palp - 2 * B1 * A_C * cchi,
            -B1 * Q * pgam,
        ]),
    }
    out["43"] = {
        "integrand": {k: P * (b - a) * v * cchi for k, v in v43.items()},
    }

    # ------------------------------------------------------------------ eq 44
    # md (44): B_1 ≡ ½ (1/sin²α) [U(a + b) cosα − ⅔(a² + ab + b²)],  B_2 ≡ ½ (1/sinα) Q U (a + b)
    out["44"] = {
        "B1": _one(Rat(1, 2) * (1 / sal**2)
                   * (U * (a + b) * cal - Rat(2, 3) * (a**2 + a * b + b**2))),
        "B2": _one(Rat(1, 2) * (1 / sal) * Q * U * (a + b)),
    }

    # ------------------------------------------------------------------ eq 45
    # md (45): Q ≡ 1 − A_C,  U ≡ h sinα + a cosα
    out["45"] = {
        "Q": _one(1 - A_C),
        "U": _one(h * sal + a * cal),
    }

    # ------------------------------------------------------------------ eq 46
    # md (46): (K_x,K_y,K_z) = P(b − a) ∫_0^{2π} R(α,γ) (same vector as eq 43) cosχ dγ
    #          (readings A, B, C of eq 43 apply in the same way)
    out["46"] = {
        "integrand": {k: P * (b - a) * (Rag * v) * cchi for k, v in v43.items()},
    }

    # ------------------------------------------------------------------ eq 47
    # md (47): (K_x,K_y,K_z) = V (p_X(cosθcosψsinφ + sinψcosφ) + p_Y(sinψsinφ − cosθcosψcosφ) − p_Z cosψ sinθ,
    #                             p_X(cosψcosφ − cosθsinψsinφ) + p_Y(cosψsinφ + cosθsinψcosφ) + p_Z sinψ sinθ,
    #                             0)        ["v" of the print read as φ]
    vec47 = M([
        pX * (cth * cps * sph + sps * cph) + pY * (sps * sph - cth * cps * cph) - pZ * cps * sth,
        pX * (cps * cph - cth * sps * sph) + pY * (cps * sph + cth * sps * cph) + pZ * sps * sth,
        0,
    ])
    out["47"] = {"K": _one(V * vec47)}

    # ------------------------------------------------------------------ eq 48
    # md (48): V ≡ πP(b − a)(−p_X sinθ sinφ + p_Y sinθ cosφ − p_Z cosθ)
    #              ·[B_1(3 + A_C) cosα sinα − B_2(2 sin²α − cos²α)]
    out["48"] = {
        "V": _one(pi * P * (b - a) * (-pX * sth * sph + pY * sth * cph - pZ * cth)
                  * (B1 * (3 + A_C) * cal * sal - B2 * (2 * sal**2 - cal**2))),
    }

    # ------------------------------------------------------------------ eq 49
    # md (49): (K_x,K_y,K_z) = W (same vector as eq 47)
    out["49"] = {"K": _one(W * vec47.copy())}

    # ------------------------------------------------------------------ eq 50
    # md (50): W ≡ πPa²h(1 − A_T)(−p_X sinθ sinφ + p_Y sinθ cosφ − p_Z cosθ)
    out["50"] = {
        "W": _one(pi * P * a**2 * h * (1 - A_T) * (-pX * sth * sph + pY * sth * cph - pZ * cth)),
    }

    # ------------------------------------------------------------------ eq 51
    # md (51) line 1: dφ/dt = Ω_φ
    # md (51) line 2: dθ/dt = Ω_θ
    # md (51) line 3: dφ/dt = Ω_φ   (printed `dwdt = Ww`, the same glyphs as line 1)
    # md (51) line 4: sinθ d/dt Ω_φ = [(1−β)Ω_ψ − (1+β)cosθ Ω_φ] Ω_θ + K_1(...)
    # md (51) line 5 A: d/dt Ω_θ = β cosθ Ω_φ² − (1−β)Ω_ψΩ_φ sinθ + K_2(...)
    # md (51) line 5 B: d/dt Ω_θ = [β cosθ Ω_φ² − (1−β)Ω_ψΩ_φ] sinθ + K_2(...)
    # md (51) line 6: sinθ d/dt Ω_ψ = [(1+β cos²θ)Ω_φ − (1−β)cosθ Ω_ψ] Ω_θ + K_3(...)
    out["51"] = {
        "line1": _one(M([dphi, dphi])),
        "line2": _one(M([dtheta, dtheta])),
        "line3": _one(M([dphi, dphi])),
        "line4": _one((((1 - beta) * dpsi - (1 + beta) * cth * dphi) * dtheta + K1) / sth),
        "line5": {
            "A": beta * cth * dphi**2 - (1 - beta) * dpsi * dphi * sth + K2,
            "B": (beta * cth * dphi**2 - (1 - beta) * dpsi * dphi) * sth + K2,
        },
        "line6": _one((((1 + beta * cth**2) * dphi - (1 - beta) * cth * dpsi) * dtheta + K3) / sth),
    }

    # ------------------------------------------------------------------ eq 52
    # md (52): K_1 ≡ G·g_1,  K_2 ≡ G·g_2,  K_3 ≡ G·g_3
    out["52"] = {
        "K1": _one(G * S.g1),
        "K2": _one(G * S.g2),
        "K3": _one(G * S.g3),
    }

    # ------------------------------------------------------------------ eq 53
    # md (53): g_0 = −p_X sinφ sinθ + p_Y sinθ cosφ − p_Z cosθ
    #          g_1 = g_0·(p_X cosφ + p_Y sinφ)
    #          g_2 = g_0·(p_X cosθ sinφ − p_Y cosθ cosφ − p_Z sinθ)
    #          g_3 = −g_1 cosθ
    out["53"] = {
        "g0": _one(-pX * sph * sth + pY * sth * cph - pZ * cth),
        "g1": _one(g0 * (pX * cph + pY * sph)),
        "g2": _one(g0 * (pX * cth * sph - pY * cth * cph - pZ * sth)),
        "g3": _one(-g1 * cth),
    }

    # ------------------------------------------------------------------ eq 54
    # md (54): G = G_C + G_T
    # md (54) G_C reading A (literal; no bracket):
    #   πP/I_xy (b − a)(1 − A_C + 2A_C cos²α)(h sinα + a cosα)(a + b)/sinα
    #   − ⅓(3 + A_C) cosα (a² + ab + b²)/sinα
    # md (54) G_C reading B (bracket lost):
    #   πP/I_xy (b − a)[(1 − A_C + 2A_C cos²α)(h sinα + a cosα)(a + b)/sinα
    #   − ⅓(3 + A_C) cosα (a² + ab + b²)/sinα]
    # md (54): G_T = πP/I_xy (1 − A_T) a²h
    t1 = (1 - A_C + 2 * A_C * cal**2) * (h * sal + a * cal) * (a + b) / sal
    t2 = Rat(1, 3) * (3 + A_C) * cal * (a**2 + a * b + b**2) / sal
    out["54"] = {
        "G": _one(G_C + G_T),
        "G_C": {
            "A": pi * P / Ixy * (b - a) * t1 - t2,
            "B": pi * P / Ixy * (b - a) * (t1 - t2),
        },
        "G_T": _one(pi * P / Ixy * (1 - A_T) * a**2 * h),
    }

    # ------------------------------------------------------------------ eq 55
    # md (55) line 1: sinθ d²/dt² Ω_φ = −(1−β)² Ω_ψ² Ω_φ sinθ + (1−β) Ω_ψ K_2(...)
    # md (55) line 2: d²/dt² Ω_θ = −(1−β)² Ω_ψ² Ω_θ − (1−β) Ω_ψ K_1(...)
    # md (55) line 3: sinθ d²/dt² Ω_ψ = [(1−β)² Ω_ψ² Ω_φ sinθ − (1−β) Ω_ψ K_2(...)] cosθ
    out["55"] = {
        "line1": _one((-(1 - beta)**2 * dpsi**2 * dphi * sth + (1 - beta) * dpsi * K2) / sth),
        "line2": _one(-(1 - beta)**2 * dpsi**2 * dtheta - (1 - beta) * dpsi * K1),
        "line3": _one((((1 - beta)**2 * dpsi**2 * dphi * sth - (1 - beta) * dpsi * K2) * cth) / sth),
    }

    # ------------------------------------------------------------------ eq 56
    # md (56): Ω_θ ≈ A cos[(1−β)Ω_ψ t] + B sin[(1−β)Ω_ψ t] − K_1(...)/((1−β)Ω_ψ)
    #          (A, B integration constants -> S.C_A, S.C_B)
    out["56"] = {
        "Omega_theta": _one(S.C_A * cos((1 - beta) * dpsi * t) + S.C_B * sin((1 - beta) * dpsi * t)
                            - K1 / ((1 - beta) * dpsi)),
    }

    # ------------------------------------------------------------------ eq 57
    # md (57): Ω_φ ≈ K_2(...)/((1−β) Ω_ψ sinθ)
    out["57"] = {"Omega_phi": _one(K2 / ((1 - beta) * dpsi * sth))}

    # ------------------------------------------------------------------ eq 58
    # md (58) Reading A (literal; no bracket):
    #   Ω_φ ≈ p_Z/((1−β)Ω_ψ) p_Z cosθ − (p_X sinφ − p_Y cosφ)(cos²θ − sin²θ)/sinθ G(...)
    # md (58) Reading B (bracket lost):
    #   Ω_φ ≈ p_Z/((1−β)Ω_ψ) [p_Z cosθ − (p_X sinφ − p_Y cosφ)(cos²θ − sin²θ)/sinθ] G(...)
    out["58"] = {
        "Omega_phi": {
            "A": (pZ / ((1 - beta) * dpsi) * pZ * cth
                  - (pX * sph - pY * cph) * (cth**2 - sth**2) / sth * G),
            "B": (pZ / ((1 - beta) * dpsi)
                  * (pZ * cth - (pX * sph - pY * cph) * (cth**2 - sth**2) / sth) * G),
        },
    }

    # ------------------------------------------------------------------ eq 59
    # md (59): Ω_φ ≈ (1 − A) π b² h / ((1 − β) I_xy Ω_ψ) P cosθ
    out["59"] = {
        "Omega_phi": _one((1 - A) * pi * b**2 * h / ((1 - beta) * Ixy * dpsi) * P * cth),
    }

    # ------------------------------------------------------------------ eq 61
    # md (61): (b − a)[(1 − A_C + 2A_C cos²α)(h sinα + a cosα)(a + b)
    #          − ⅓(3 + A_C)(a² + ab + b²) cosα] + (1 − A_T) a²h sinα = 0
    out["61"] = {
        "residual": _one(
            (b - a) * ((1 - A_C + 2 * A_C * cal**2) * (h * sal + a * cal) * (a + b)
                       - Rat(1, 3) * (3 + A_C) * (a**2 + a * b + b**2) * cal)
            + (1 - A_T) * a**2 * h * sal
        ),
    }

    # ------------------------------------------------------------------ eq 22
    # md (22): δΩ_ψ + δΩ_φ cosθ − δθ Ω_φ sinθ  (left-hand side; δ's as their own symbols)
    d_psi, d_phi, d_theta = S.delta_Om_psi, S.delta_Om_phi, S.delta_theta
    out["22"] = {"variation": _one(d_psi + d_phi * cth - d_theta * S.dphi * sth)}

    # ------------------------------------------------------------------ section 3.2.2
    # md: P = f_Sun/c = 4.5e-5 dyne cm^-2 = 4.5e-6 N m^-2
    out["3.2.2"] = {"P_rad": _one(sp.Rational(45, 10) * sp.Rational(1, 10**6))}

    return out
