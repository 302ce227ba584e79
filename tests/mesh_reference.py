"""An independent triangle-mesh reference for the radiation torque on a surface of revolution.

Nothing here comes from derive/ or generated/: each band (r0, z0)-(r1, z1) is cut into n_s
pieces along the segment and n_g in azimuth, each quad into two flat triangles.  Each triangle
has two faces (normals +-n); a face is lit if p_hat . N < 0 and its centroid's ray toward the
Sun (direction -p_hat) meets no other triangle of the mesh (Moller-Trumbore).  A lit face gets
the force P A cos(chi) [p - A_s (p - 2 (p.N) N) - (2/3)(D + E) N] at its centroid, E the
thermal re-emission coefficient (1 - A_s - D)(eps_lit - eps_other)/(eps_lit + eps_other)
(McInnes's non-ideal sail with Lambertian emitters).  The torque is the sum of centroid x force.
Its error is O(h^2) (flat facets, centroid rule, and lit/unlit decided per facet where the
force is proportional to cos chi, which vanishes on the terminator).  Where shadow edges cross
the mesh, ``cut=True`` cuts the facets they cross (``_lit_parts``) to keep it O(h^2); taken whole,
those facets make it O(h).
"""
import numpy as np


def _thermal(A, D, e_lit, e_other):
    if e_lit is None or e_lit + e_other <= 0:
        return 0.0
    return (1 - A - D) * (e_lit - e_other) / (e_lit + e_other)


def build_mesh(bands, n_g, n_per_m):
    """bands: list of ((r0, z0), (r1, z1), front (A, D, eps), back (A, D, eps)), eps = nan for
    no thermal re-emission.
    Returns (v0, v1, v2, front normal unit, area, optics front (3,), optics back (3,))."""
    V0, V1, V2, OF, OB = [], [], [], [], []
    g = np.linspace(0.0, 2 * np.pi, n_g + 1)
    for (p0, p1, fr, bk) in bands:
        L = np.hypot(p1[0] - p0[0], p1[1] - p0[1])
        n_s = max(1, int(np.ceil(L * n_per_m)))
        s = np.linspace(0.0, 1.0, n_s + 1)
        r = p0[0] + s * (p1[0] - p0[0])
        z = p0[1] + s * (p1[1] - p0[1])
        P = np.stack([r[:, None] * np.cos(g)[None, :], r[:, None] * np.sin(g)[None, :],
                      np.broadcast_to(z[:, None], (n_s + 1, n_g + 1))], axis=-1)
        a, b = P[:-1, :-1], P[1:, :-1]
        c, d = P[1:, 1:], P[:-1, 1:]
        # (a, b, c) and (a, c, d): normals along ds x dgamma (the front face)
        for t0, t1, t2 in ((a, b, c), (a, c, d)):
            V0.append(t0.reshape(-1, 3))
            V1.append(t1.reshape(-1, 3))
            V2.append(t2.reshape(-1, 3))
            m = t0.shape[0] * t0.shape[1]
            OF.append(np.tile(fr, (m, 1)))
            OB.append(np.tile(bk, (m, 1)))
    v0, v1, v2 = (np.concatenate(x) for x in (V0, V1, V2))
    cr = np.cross(v1 - v0, v2 - v0)
    area2 = np.linalg.norm(cr, axis=1)
    keep = area2 > 1e-14
    n = cr[keep] / area2[keep, None]
    return (v0[keep], v1[keep], v2[keep], n, 0.5 * area2[keep],
            np.concatenate(OF)[keep], np.concatenate(OB)[keep])


def _shadowed(origins, d, v0, e1, e2, own, chunk=128):
    """For each origin, does the ray origin + t d (t > 0) hit a triangle other than own[i]?
    Moller-Trumbore, the rays in chunks against all triangles."""
    out = np.zeros(len(origins), dtype=bool)
    pvec = np.cross(d, e2)                                    # (T, 3): the same d for all rays
    det = np.einsum("ij,ij->i", e1, pvec)
    ok = np.abs(det) > 1e-15
    inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
    for c0 in range(0, len(origins), chunk):
        o = origins[c0:c0 + chunk]
        tvec = o[:, None, :] - v0[None, :, :]                 # (C, T, 3)
        uu = np.einsum("ctj,tj->ct", tvec, pvec) * inv
        qvec = np.cross(tvec, e1[None, :, :])
        vv = (qvec @ d) * inv
        tt = np.einsum("tj,ctj->ct", e2, qvec) * inv
        hit = ok & (uu >= 0) & (vv >= 0) & (uu + vv <= 1) & (tt > 1e-12)
        hit[np.arange(len(o)), own[c0:c0 + chunk]] = False
        out[c0:c0 + chunk] = hit.any(axis=1)
    return out


def _lit_parts(lit, N, v0, v1, v2, d, e1, e2, bisections=24, pull=1e-7):
    """The sunlit part of each facet in ``lit`` (those facing the Sun): (area fraction,
    centroid of the lit part).  Each vertex is ray-tested from just inside the facet (pulled
    toward its centroid by ``pull`` of the way, and 1e-9 off it along N).  A facet whose three
    vertices agree is taken whole, lit or shaded as its centroid's ray says.  Where they
    disagree, the shadow edge is found on the two edges from the odd vertex out by bisecting
    the ray test along them (``bisections`` halvings), and the facet is cut by the straight
    line through those two points: off the curved shadow edge by O(h^2), so the lit area is
    right to O(h^3) per cut facet and O(h^2) in all."""
    cen = (v0[lit] + v1[lit] + v2[lit]) / 3.0
    off = 1e-9 * N[lit]
    verts = [v0[lit], v1[lit], v2[lit]]
    inside = [v + pull * (cen - v) + off for v in verts]
    shaded_v = np.stack([_shadowed(q, d, v0, e1, e2, lit) for q in inside], axis=1)
    shaded_c = _shadowed(cen + off, d, v0, e1, e2, lit)
    frac = np.where(shaded_c, 0.0, 1.0)
    ctr = cen.copy()
    mixed = np.nonzero(shaded_v.any(axis=1) & ~shaded_v.all(axis=1))[0]
    if mixed.size == 0:
        return frac, ctr
    odd = np.where(shaded_v[mixed].sum(axis=1) == 1, np.argmax(shaded_v[mixed], axis=1),
                   np.argmin(shaded_v[mixed], axis=1))
    V = np.stack(verts, axis=1)[mixed]
    ii = np.arange(mixed.size)
    a, b, c = V[ii, odd], V[ii, (odd + 1) % 3], V[ii, (odd + 2) % 3]
    own = lit[mixed]; cm = cen[mixed]; om = off[mixed]
    a_shaded = shaded_v[mixed, odd]
    def crossing(x, y):
        lo, hi = np.zeros(mixed.size), np.ones(mixed.size)
        for _ in range(bisections):
            mid = 0.5 * (lo + hi)
            q = x + mid[:, None] * (y - x)
            sh = _shadowed(q + pull * (cm - q) + om, d, v0, e1, e2, own)
            same = sh == a_shaded
            lo = np.where(same, mid, lo); hi = np.where(same, hi, mid)
        return x + (0.5 * (lo + hi))[:, None] * (y - x)
    pb, pc = crossing(a, b), crossing(a, c)
    full = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)
    t_area = 0.5 * np.linalg.norm(np.cross(pb - a, pc - a), axis=1)
    t_cen = (a + pb + pc) / 3.0
    q1 = 0.5 * np.linalg.norm(np.cross(b - pb, c - pb), axis=1)
    q2 = 0.5 * np.linalg.norm(np.cross(c - pb, pc - pb), axis=1)
    q_area = q1 + q2
    q_cen = (q1[:, None] * (pb + b + c) / 3.0 + q2[:, None] * (pb + c + pc) / 3.0) / np.maximum(q_area, 1e-300)[:, None]
    frac[mixed] = np.where(a_shaded, q_area, t_area) / full
    ctr[mixed] = np.where(a_shaded[:, None], q_cen, t_cen)
    return frac, ctr


def mesh_torque(bands, p_hat, P, n_g, n_per_m, cut=False):
    """Body-frame torque (N m) of pressure P along p_hat (body components) on the mesh.  cut:
    a facet crossed by a shadow edge counts its lit part only (:func:`_lit_parts`), so the
    error stays O(h^2) with shadows; else each facet is lit or shaded whole, as its centroid's
    ray says, which is O(h) where shadow edges cross the mesh."""
    v0, v1, v2, n, area, of, ob = build_mesh(bands, n_g, n_per_m)
    p = np.asarray(p_hat, dtype=float)
    cen = (v0 + v1 + v2) / 3.0
    e1, e2 = v1 - v0, v2 - v0
    K = np.zeros(3)
    for sign, opt, other in ((1.0, of, ob), (-1.0, ob, of)):
        N = sign * n
        cos_chi = -(N @ p)
        lit = np.nonzero(cos_chi > 0)[0]
        if lit.size == 0:
            continue
        if cut:
            frac, ctr = _lit_parts(lit, N, v0, v1, v2, -p, e1, e2)
            keep = frac > 0
            idx, w, at = lit[keep], frac[keep], ctr[keep]
        else:
            sh = _shadowed(cen[lit] + 1e-9 * N[lit], -p, v0, e1, e2, lit)
            idx = lit[~sh]
            w, at = np.ones(idx.size), cen[idx]
        A, D = opt[idx, 0], opt[idx, 1]
        E = np.array([_thermal(a, d, el, eo) for a, d, el, eo in
                      zip(A, D, opt[idx, 2], other[idx, 2])]) if np.isfinite(opt[idx, 2]).all() \
            else np.zeros(idx.size)
        Ni = N[idx]
        pN = Ni @ p
        F = (P * cos_chi[idx] * area[idx] * w)[:, None] * (
            p[None, :] - A[:, None] * (p[None, :] - 2 * pN[:, None] * Ni)
            - ((2.0 / 3.0) * (D + E))[:, None] * Ni)
        K += np.cross(at, F).sum(axis=0)
    return K
