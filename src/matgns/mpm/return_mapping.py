"""Mohr-Coulomb + Rankine tension-cutoff return mapping in principal stress space (Warp functions).

Sign convention: tension positive. The trial principal stresses are sorted s1 >= s2 >= s3 and the elastic
domain is bounded by six planes, each written n_a . s <= k_a:

* 0: main Mohr-Coulomb plane     (s1 - s3) + (s1 + s3) sin(phi) <= 2 c cos(phi)
* 1: right edge (s2 = s3 side)   (s1 - s2) + (s1 + s2) sin(phi) <= 2 c cos(phi)
* 2: left edge  (s1 = s2 side)   (s2 - s3) + (s2 + s3) sin(phi) <= 2 c cos(phi)
* 3, 4, 5: tension cutoff        s1, s2, s3 <= t

All planes are linear and isotropic elasticity is diagonal in principal space, so for any active set A the
return s = s_trial - sum_b dl_b D g_b (g: plastic-potential gradient, dilatancy psi for the shear planes,
associated for tension) with f_a(s) = 0 for a in A is a <= 3x3 linear solve. We try active sets in order of
size (the multi-surface method) and accept the first whose multipliers are >= 0 and whose stress satisfies the
true yield function (re-sorted, so a return that leaves the sextant is caught). This covers the main plane,
both edges, the apex and every corner with the cutoff, for phi = 0 (Tresca) up to any friction angle.

The principal-space return runs in float64 and is scaled by 2G so each solve is O(1)-conditioned; the
stresses themselves are stored in float32.
"""

from __future__ import annotations

import math

import numpy as np
import warp as wp

from matgns.mpm.warp_setup import init_warp

wp.set_module_options({"enable_backward": False})

# Relative tolerances (times the stress scale max(|s|, c, t, 1 Pa)).
YIELD_TOL = 1.0e-5
MULTIPLIER_TOL = 1.0e-6
# Status codes returned in ReturnResult.active (a bitmask of the active planes otherwise).
ELASTIC = 0
FALLBACK = -1


@wp.struct
class ReturnResult:
    stress: wp.vec3d  # returned principal stresses, same order as the (sorted) trial
    dlam: wp.vec3d  # plastic multipliers (stress units: scaled by 2G), per active plane in set order
    active: int  # bitmask of active planes; 0 elastic; -1 fallback (no active set satisfied the conditions)


@wp.func
def plane_normal(i: int, s: wp.float64) -> wp.vec3d:
    """Gradient of plane i; s is sin(phi) for the yield function or sin(psi) for the plastic potential."""
    one = wp.float64(1.0)
    zero = wp.float64(0.0)
    if i == 0:
        return wp.vec3d(one + s, zero, -(one - s))
    if i == 1:
        return wp.vec3d(one + s, -(one - s), zero)
    if i == 2:
        return wp.vec3d(zero, one + s, -(one - s))
    if i == 3:
        return wp.vec3d(one, zero, zero)
    if i == 4:
        return wp.vec3d(zero, one, zero)
    return wp.vec3d(zero, zero, one)


@wp.func
def plane_limit(i: int, k_mc: wp.float64, t: wp.float64) -> wp.float64:
    if i < 3:
        return k_mc
    return t


@wp.func
def elastic_direction(g: wp.vec3d, lam_over_2g: wp.float64) -> wp.vec3d:
    """D g / (2G) for isotropic elasticity in principal space."""
    tr = lam_over_2g * (g[0] + g[1] + g[2])
    return g + wp.vec3d(tr, tr, tr)


@wp.func
def sort_desc(s: wp.vec3d) -> wp.vec3d:
    a = s[0]
    b = s[1]
    c = s[2]
    if a < b:
        tmp = a
        a = b
        b = tmp
    if b < c:
        tmp = b
        b = c
        c = tmp
    if a < b:
        tmp = a
        a = b
        b = tmp
    return wp.vec3d(a, b, c)


@wp.func
def yield_value(s: wp.vec3d, sin_phi: wp.float64, k_mc: wp.float64, t: wp.float64) -> wp.float64:
    """The true yield function max(F_mc, F_t) of an unsorted principal stress triple."""
    q = sort_desc(s)
    f_mc = (q[0] - q[2]) + (q[0] + q[2]) * sin_phi - k_mc
    f_t = q[0] - t
    return wp.max(f_mc, f_t)


@wp.func
def try_active_set(
    s_tr: wp.vec3d,
    a: int,
    b: int,
    c: int,
    k: int,
    sin_phi: wp.float64,
    sin_psi: wp.float64,
    k_mc: wp.float64,
    t: wp.float64,
    lam_over_2g: wp.float64,
    scale: wp.float64,
) -> ReturnResult:
    """Solve the return for active planes (a, b, c)[:k]; result.active < 0 when the set is not admissible."""
    zero = wp.float64(0.0)
    tiny = wp.float64(1.0e-12)
    res = ReturnResult()
    res.stress = s_tr
    res.dlam = wp.vec3d(zero, zero, zero)
    res.active = FALLBACK
    n_a = plane_normal(a, sin_phi)
    n_b = plane_normal(b, sin_phi)
    n_c = plane_normal(c, sin_phi)
    # Tension normals do not depend on the angle, so one call serves both kinds of plane.
    e_a = elastic_direction(plane_normal(a, sin_psi), lam_over_2g)
    e_b = elastic_direction(plane_normal(b, sin_psi), lam_over_2g)
    e_c = elastic_direction(plane_normal(c, sin_psi), lam_over_2g)
    r_a = (wp.dot(n_a, s_tr) - plane_limit(a, k_mc, t)) / scale
    r_b = (wp.dot(n_b, s_tr) - plane_limit(b, k_mc, t)) / scale
    r_c = (wp.dot(n_c, s_tr) - plane_limit(c, k_mc, t)) / scale
    dl = wp.vec3d(zero, zero, zero)
    if k == 1:
        m11 = wp.dot(n_a, e_a)
        if m11 < tiny:
            return res
        dl = wp.vec3d(r_a / m11, zero, zero)
    elif k == 2:
        m11 = wp.dot(n_a, e_a)
        m12 = wp.dot(n_a, e_b)
        m21 = wp.dot(n_b, e_a)
        m22 = wp.dot(n_b, e_b)
        det2 = m11 * m22 - m12 * m21
        if wp.abs(det2) < tiny:
            return res
        dl = wp.vec3d((m22 * r_a - m12 * r_b) / det2, (m11 * r_b - m21 * r_a) / det2, zero)
    else:
        m = wp.mat33d(
            wp.dot(n_a, e_a), wp.dot(n_a, e_b), wp.dot(n_a, e_c),
            wp.dot(n_b, e_a), wp.dot(n_b, e_b), wp.dot(n_b, e_c),
            wp.dot(n_c, e_a), wp.dot(n_c, e_b), wp.dot(n_c, e_c),
        )  # fmt: skip
        if wp.abs(wp.determinant(m)) < tiny:
            return res
        dl = wp.inverse(m) * wp.vec3d(r_a, r_b, r_c)
    neg = wp.float64(-MULTIPLIER_TOL)
    if dl[0] < neg or dl[1] < neg or dl[2] < neg:
        return res
    s_new = s_tr - scale * (dl[0] * e_a + dl[1] * e_b + dl[2] * e_c)
    if yield_value(s_new, sin_phi, k_mc, t) > wp.float64(YIELD_TOL) * scale:
        return res
    mask = 1 << a
    if k > 1:
        mask = mask | (1 << b)
    if k > 2:
        mask = mask | (1 << c)
    res.stress = s_new
    res.dlam = dl * scale
    res.active = mask
    return res


@wp.func
def violated_planes(s: wp.vec3d, sin_phi: wp.float64, k_mc: wp.float64, t: wp.float64) -> int:
    """Bitmask of the planes the trial stress violates: every admissible active set contains one of them."""
    mask = 0
    for i in range(6):
        if wp.dot(plane_normal(i, sin_phi), s) - plane_limit(i, k_mc, t) > wp.float64(0.0):
            mask = mask | (1 << i)
    return mask


@wp.func
def mohr_coulomb_return(
    s_tr: wp.vec3d,
    sin_phi: wp.float64,
    sin_psi: wp.float64,
    k_mc: wp.float64,
    t: wp.float64,
    lam_over_2g: wp.float64,
) -> ReturnResult:
    """Return a sorted (s1 >= s2 >= s3) trial principal stress onto the Mohr-Coulomb + tension-cutoff domain.

    k_mc = 2 c cos(phi); t is the effective tension cutoff (<= the apex c cot(phi)). Active sets are tried
    by size; a set is skipped unless the trial violates at least one of its planes (with non-negative
    multipliers and a positive-definite elastic coupling, a set of satisfied planes cannot be active).
    Computed in float64: corner and edge systems at steep angles with dilatancy are too ill-conditioned
    (condition numbers up to ~3000) for a float32 solve to pass the yield check.
    """
    one = wp.float64(1.0)
    scale = wp.max(wp.max(wp.abs(s_tr[0]), wp.abs(s_tr[2])), wp.max(wp.max(k_mc, t), one))
    res = ReturnResult()
    res.stress = s_tr
    res.dlam = wp.vec3d(wp.float64(0.0), wp.float64(0.0), wp.float64(0.0))
    res.active = ELASTIC
    if yield_value(s_tr, sin_phi, k_mc, t) <= wp.float64(YIELD_TOL) * scale:
        return res
    violated = violated_planes(s_tr, sin_phi, k_mc, t)
    for a in range(6):
        if (violated >> a) & 1 == 1:
            res = try_active_set(s_tr, a, a, a, 1, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)
            if res.active > 0:
                return res
    for a in range(6):
        for b in range(a + 1, 6):
            if (violated & ((1 << a) | (1 << b))) != 0:
                res = try_active_set(s_tr, a, b, b, 2, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)
                if res.active > 0:
                    return res
    for a in range(6):
        for b in range(a + 1, 6):
            for c in range(b + 1, 6):
                if (violated & ((1 << a) | (1 << b) | (1 << c))) != 0:
                    res = try_active_set(s_tr, a, b, c, 3, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)
                    if res.active > 0:
                        return res
    # No admissible active set (should not happen; counted by the tests, and by the solver per scene, which
    # reports it): fall back to the hydrostatic state at the tip of the elastic domain, always admissible.
    res.stress = wp.vec3d(t, t, t)
    res.dlam = wp.vec3d(wp.float64(0.0), wp.float64(0.0), wp.float64(0.0))
    res.active = FALLBACK
    return res


@wp.func
def plane_strain_return(
    sig: wp.vec4,
    sin_phi: float,
    sin_psi: float,
    k_mc: float,
    t: float,
    lam_over_2g: float,
    fallbacks: wp.array(dtype=int),
    slot: int,
) -> wp.vec4:
    """Return (sxx, syy, sxy, szz) keeping the principal directions (closed-form 2x2 eigen-decomposition).

    Each apex fallback (no admissible active set) adds 1 to ``fallbacks[slot]`` (the solver: one slot per scene).
    """
    mean = 0.5 * (sig[0] + sig[1])
    half = 0.5 * (sig[0] - sig[1])
    radius = wp.sqrt(half * half + sig[2] * sig[2])
    c2 = 1.0
    s2 = 0.0
    if radius > 0.0:
        c2 = half / radius
        s2 = sig[2] / radius
    s_a = mean + radius
    s_b = mean - radius
    s_z = sig[3]
    # Sort (s_a >= s_b always) and remember where the out-of-plane stress went.
    da = wp.float64(s_a)
    db = wp.float64(s_b)
    dz = wp.float64(s_z)
    trial = wp.vec3d(da, db, dz)
    zpos = 2
    if s_z >= s_a:
        trial = wp.vec3d(dz, da, db)
        zpos = 0
    elif s_z >= s_b:
        trial = wp.vec3d(da, dz, db)
        zpos = 1
    res = mohr_coulomb_return(
        trial, wp.float64(sin_phi), wp.float64(sin_psi), wp.float64(k_mc), wp.float64(t), wp.float64(lam_over_2g)
    )
    if res.active == ELASTIC:
        return sig
    if res.active == FALLBACK:
        wp.atomic_add(fallbacks, slot, 1)
    out = res.stress
    new_a = float(out[0])
    new_b = float(out[1])
    new_z = float(out[2])
    if zpos == 0:
        new_z = float(out[0])
        new_a = float(out[1])
        new_b = float(out[2])
    elif zpos == 1:
        new_a = float(out[0])
        new_z = float(out[1])
        new_b = float(out[2])
    new_mean = 0.5 * (new_a + new_b)
    new_half = 0.5 * (new_a - new_b)
    return wp.vec4(new_mean + new_half * c2, new_mean - new_half * c2, new_half * s2, new_z)


@wp.kernel
def principal_return_kernel(
    trial: wp.array(dtype=wp.vec3d),
    sin_phi: wp.float64,
    sin_psi: wp.float64,
    k_mc: wp.float64,
    t: wp.float64,
    lam_over_2g: wp.float64,
    out_stress: wp.array(dtype=wp.vec3d),
    out_dlam: wp.array(dtype=wp.vec3d),
    out_active: wp.array(dtype=int),
):
    i = wp.tid()
    res = mohr_coulomb_return(sort_desc(trial[i]), sin_phi, sin_psi, k_mc, t, lam_over_2g)
    out_stress[i] = res.stress
    out_dlam[i] = res.dlam
    out_active[i] = res.active


@wp.kernel
def plane_strain_return_kernel(
    trial: wp.array(dtype=wp.vec4),
    sin_phi: float,
    sin_psi: float,
    k_mc: float,
    t: float,
    lam_over_2g: float,
    out: wp.array(dtype=wp.vec4),
    fallbacks: wp.array(dtype=int),
):
    i = wp.tid()
    out[i] = plane_strain_return(trial[i], sin_phi, sin_psi, k_mc, t, lam_over_2g, fallbacks, 0)


def _material_scalars(material) -> tuple[float, float, float, float, float]:
    """(sin phi, sin psi, 2 c cos phi, effective tension cutoff, lambda / 2G) of a MohrCoulomb material."""
    phi = math.radians(material.friction_angle)
    psi = math.radians(material.dilatancy_angle)
    return (
        math.sin(phi),
        math.sin(psi),
        2.0 * material.cohesion * math.cos(phi),
        material.effective_tension_cutoff,
        material.lame_lambda / (2.0 * material.shear_modulus),
    )


def return_principal(trial: np.ndarray, material) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Return principal trial stresses [N, 3] (any order; sorted inside) on the CPU.

    Gives (returned sorted stresses [N, 3], plastic multipliers [N, 3], active-plane bitmask [N]). Used by the
    tests and by anyone who wants to inspect the constitutive update on its own.
    """
    init_warp()
    trial = np.ascontiguousarray(trial, dtype=np.float64).reshape(-1, 3)
    n = trial.shape[0]
    out_s = wp.zeros(n, dtype=wp.vec3d, device="cpu")
    out_l = wp.zeros(n, dtype=wp.vec3d, device="cpu")
    out_a = wp.zeros(n, dtype=int, device="cpu")
    wp.launch(
        principal_return_kernel,
        dim=n,
        inputs=[wp.array(trial, dtype=wp.vec3d, device="cpu"), *(wp.float64(v) for v in _material_scalars(material))],
        outputs=[out_s, out_l, out_a],
        device="cpu",
    )
    return out_s.numpy(), out_l.numpy(), out_a.numpy()


def return_plane_strain(trial: np.ndarray, material) -> np.ndarray:
    """Return plane-strain trial stresses [N, 4] = (sxx, syy, sxy, szz) on the CPU."""
    init_warp()
    trial = np.ascontiguousarray(trial, dtype=np.float32).reshape(-1, 4)
    out = wp.zeros(trial.shape[0], dtype=wp.vec4, device="cpu")
    fallbacks = wp.zeros(1, dtype=int, device="cpu")
    wp.launch(
        plane_strain_return_kernel,
        dim=trial.shape[0],
        inputs=[wp.array(trial, dtype=wp.vec4, device="cpu"), *_material_scalars(material)],
        outputs=[out, fallbacks],
        device="cpu",
    )
    return out.numpy()
