"""Mohr-Coulomb + tension-cutoff return mapping: admissibility, consistency and an independent oracle.

Every check runs on thousands of seeded random trial stresses whose scales span ~1 Pa to ~1e6 Pa (generic
states, near-hydrostatic tension beyond the apex, huge compression, triaxial states on the edges, raw random
components) for phi in {0, 17.5, 30, 42.5, 60} deg, c in {0, 100, 1000, 10000} Pa, psi in {0, phi} and two
tension cutoffs. Tolerances are relative to the stress scale S = max(max |s_trial|, c, t_eff, 1 Pa): the
kernel works in float32 (unit round-off 6e-8) and accepts a return when its yield value is below 1e-5 S, so
1e-4 S leaves a 10x margin over what the kernel promises while still catching any real error (a wrong
return is off by O(S)).
"""

from __future__ import annotations

import functools
import itertools
import math
import zlib

import numpy as np
import pytest

from matgns.mpm.material import MohrCoulomb
from matgns.mpm.return_mapping import FALLBACK, return_plane_strain, return_principal

PHIS = (0.0, 17.5, 30.0, 42.5, 60.0)
COHESIONS = (0.0, 100.0, 1000.0, 10000.0)
N_TRIAL = 4000
REL_TOL = 1.0e-4  # float32 kernel accepts at 1e-5 S; 10x margin, still far below any O(S) mistake


def tension_cutoffs(c: float) -> tuple[float, float]:
    """A cutoff well inside the apex and one above it (capped to the apex for phi > 0; large for phi = 0)."""
    return (0.3 * c + 5.0, 10.0 * c + 5.0)


def make_material(phi: float, c: float, psi_kind: str, t: float) -> MohrCoulomb:
    psi = 0.0 if psi_kind == "psi0" else phi
    return MohrCoulomb(friction_angle=phi, cohesion=c, tension_cutoff=t, dilatancy_angle=psi)


MATERIAL_CASES = [
    pytest.param(phi, c, psi, k, id=f"phi{phi:g}-c{c:g}-{psi}-t{k}")
    for phi, c, psi, k in itertools.product(PHIS, COHESIONS, ("psi0", "psiphi"), (0, 1))
    if not (psi == "psiphi" and phi == 0.0)  # psi = phi = 0 is the psi0 case again
]


def random_trials(seed: int, n: int, material: MohrCoulomb) -> np.ndarray:
    """Principal trial stresses [n, 3] (unsorted) mixing the families that exercise every return region."""
    rng = np.random.default_rng(seed)
    apex = material.effective_tension_cutoff
    per = n // 5
    out = []
    # 1. Generic: mean and deviator of independent log-uniform size (1 Pa .. 1e5 Pa), random signs/directions.
    p = rng.choice([-1.0, 1.0], per) * 10.0 ** rng.uniform(0, 5, per)
    q = 10.0 ** rng.uniform(0, 5, per)
    dev = rng.normal(size=(per, 3))
    dev -= dev.mean(axis=1, keepdims=True)
    dev /= np.linalg.norm(dev, axis=1, keepdims=True)
    out.append(p[:, None] + q[:, None] * dev)
    # 2. Near-hydrostatic tension beyond the apex / cutoff, with a small deviator.
    base = np.maximum(apex, 1.0) * (1.0 + 10.0 ** rng.uniform(-3, 1.5, per))
    dev = rng.normal(size=(per, 3)) * base[:, None] * 10.0 ** rng.uniform(-5, -1, (per, 1))
    out.append(base[:, None] + dev)
    # 3. Huge compression (1e5 .. 1e6 Pa) with deviators from tiny to comparable.
    p = -(10.0 ** rng.uniform(5, 6, per))
    dev = rng.normal(size=(per, 3)) * (-p)[:, None] * 10.0 ** rng.uniform(-4, -0.3, (per, 1))
    out.append(p[:, None] + dev)
    # 4. Triaxial states (two equal principal values): trials that return to the edges of the pyramid.
    a = rng.choice([-1.0, 1.0], per) * 10.0 ** rng.uniform(0, 5, per)
    b = a - rng.choice([-1.0, 1.0], per) * 10.0 ** rng.uniform(0, 5, per)
    twin = rng.random(per) < 0.5
    out.append(np.where(twin[:, None], np.stack([a, a, b], 1), np.stack([a, b, b], 1)))
    # 5. Raw uniform components at a log-uniform scale.
    m = n - 4 * per
    out.append(rng.uniform(-1, 1, (m, 3)) * 10.0 ** rng.uniform(0, 5, (m, 1)))
    return np.concatenate(out).astype(np.float32)


# ------------------------------------------------------------------ numpy reference pieces (float64)
def plane_normals(sin_a: float) -> np.ndarray:
    """The six plane gradients of the return_mapping docstring, for sin(phi) (yield) or sin(psi) (potential)."""
    s = sin_a
    return np.array(
        [
            [1 + s, 0.0, -(1 - s)],
            [1 + s, -(1 - s), 0.0],
            [0.0, 1 + s, -(1 - s)],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
        ]
    )


def elastic_dir(g: np.ndarray, material: MohrCoulomb) -> np.ndarray:
    """D g / (2G) for isotropic elasticity in principal space (the kernel's multipliers carry the 2G)."""
    r = material.lame_lambda / (2.0 * material.shear_modulus)
    return g + r * g.sum(axis=-1, keepdims=True)


def mc_value(s_sorted: np.ndarray, material: MohrCoulomb) -> np.ndarray:
    phi = math.radians(material.friction_angle)
    s1, s3 = s_sorted[:, 0], s_sorted[:, 2]
    return (s1 - s3) + (s1 + s3) * math.sin(phi) - 2.0 * material.cohesion * math.cos(phi)


def stress_scale(trial: np.ndarray, material: MohrCoulomb) -> np.ndarray:
    return np.maximum.reduce(
        [np.abs(trial).max(axis=1), np.full(len(trial), material.cohesion),
         np.full(len(trial), material.effective_tension_cutoff), np.ones(len(trial))]
    )  # fmt: skip


@functools.cache
def returned(phi: float, c: float, psi_kind: str, k: int):
    material = make_material(phi, c, psi_kind, tension_cutoffs(c)[k])
    seed = zlib.crc32(repr((phi, c, psi_kind, k)).encode())  # deterministic across processes
    trial = random_trials(seed, N_TRIAL, material)
    stress, dlam, active = return_principal(trial, material)
    trial_sorted = -np.sort(-trial.astype(np.float64), axis=1)
    return material, trial_sorted, stress.astype(np.float64), dlam.astype(np.float64), active


# ------------------------------------------------------------------ tests
# Regression (fixed by solving the principal-space return in float64): for steep angles with dilatancy the
# vertex where an edge meets the tension cutoff (planes {0, 1, 3}; condition number ~170-3000) and, for c = 0,
# the edge {0, 1} missed the float32 yield check and fell back to the hydrostatic tip (t, t, t).
@pytest.mark.parametrize("phi, c, psi_kind, k", MATERIAL_CASES)
def test_no_fallback(phi, c, psi_kind, k):
    active = returned(phi, c, psi_kind, k)[4]
    assert np.count_nonzero(active == FALLBACK) == 0


@pytest.mark.parametrize(
    "phi, psi, c, t, trial, expected",
    [
        # Associated: closest points (energy norm) from the exact active-set oracle below; on planes 0, 1 and 3.
        (42.5, 42.5, 100.0, 35.0, (745.7523, 13.00344, 13.00344), (35.0, -273.7581, -273.7581)),
        (60.0, 60.0, 1000.0, 305.0, (8052.08, -9.02, -9.02), None),
        # c = 0: the edge s2 = s3 of the cone (planes 0 and 1).
        (60.0, 60.0, 0.0, 5.0, (993.46893, 16.770214, 16.770214), (-27.32513, -380.58995, -380.58995)),
    ],
)
def test_vertex_return_reproducer(phi, psi, c, t, trial, expected):
    """The once-failing corner and edge returns, one trial stress each, against the oracle / float64 values."""
    material = MohrCoulomb(friction_angle=phi, cohesion=c, tension_cutoff=t, dilatancy_angle=psi)
    trial = np.array([trial], dtype=np.float32)
    if expected is None:
        expected = closest_point_oracle(trial.astype(np.float64), material)[0]
    stress, _, active = return_principal(trial, material)
    scale = float(np.abs(trial).max())
    assert active[0] != FALLBACK
    np.testing.assert_allclose(stress[0], expected, atol=REL_TOL * scale)


def elasticity(material: MohrCoulomb) -> np.ndarray:
    """The plane-strain isotropic stiffness in principal space, D = 2G I + lambda 1 1^T, from E and nu."""
    e, nu = material.youngs_modulus, material.poisson_ratio
    shear, lame = e / (2.0 * (1.0 + nu)), e * nu / ((1.0 + nu) * (1.0 - 2.0 * nu))
    return 2.0 * shear * np.eye(3) + lame * np.ones((3, 3))


def by_hand_normal(plane: int, sin_a: float) -> np.ndarray:
    """The yield (sin phi) or potential (sin psi) gradient of one plane, written out again from the module
    docstring: 0 main plane, 1 edge s2 = s3, 3 tension cutoff on s1."""
    return {0: np.array([1.0 + sin_a, 0.0, -(1.0 - sin_a)]), 1: np.array([1.0 + sin_a, -(1.0 - sin_a), 0.0]),
            3: np.array([1.0, 0.0, 0.0])}[plane]  # fmt: skip


def test_non_associated_main_plane_return_matches_its_closed_form():
    """phi = 30, psi = 7.5 deg: one active plane, so s = s_tr - dl D b with dl = f(s_tr) / (a . D b) (a the yield
    gradient, b the potential's). Trial (-2, -5, -12) kPa: f = 10 - 7 - 1.732 = 1.268 kPa; the returned stress
    (-2.723, -5.107, -11.633) kPa stays sorted, inside both edges and far from the cutoff, so plane 0 alone is the
    consistent return. Tolerance 1e-9 of the stress scale: both sides are float64."""
    material = MohrCoulomb(friction_angle=30.0, dilatancy_angle=7.5, cohesion=1000.0, tension_cutoff=1000.0)
    sin_phi, sin_psi = math.sin(math.radians(30.0)), math.sin(math.radians(7.5))
    d = elasticity(material)
    trial = np.array([-2000.0, -5000.0, -12000.0])
    a, b = by_hand_normal(0, sin_phi), by_hand_normal(0, sin_psi)
    f = a @ trial - 2.0 * 1000.0 * math.cos(math.radians(30.0))
    dl = f / (a @ d @ b)
    expected = trial - dl * (d @ b)
    assert f > 1000.0 and expected[0] > expected[1] > expected[2]
    np.testing.assert_allclose(expected, [-2722.90, -5106.71, -11632.81], atol=0.01)  # the numbers in the docstring
    stress, dlam, active = return_principal(trial[None], material)
    assert active[0] == 0b1
    np.testing.assert_allclose(stress[0], expected, rtol=0, atol=1e-9 * 12000.0)
    # The kernel's multiplier is dl x 2G (its directions are D g / 2G); psi < phi shows as less dilation than
    # an associated return: the mean stress falls by dl (D b) . 1 / 3 = dl (2G + 3 lambda) 2 sin(psi) / 3.
    assert dlam[0, 0] == pytest.approx(dl * 2.0 * material.shear_modulus, rel=1e-9)
    assert stress[0].mean() - trial.mean() == pytest.approx(-dl * (d @ b).sum() / 3.0, rel=1e-9)


def test_non_associated_tension_vertex_return_matches_its_closed_form():
    """phi = 60, psi = 15 deg, c = 100 Pa, t = 35 Pa; the once-failing trial (453.263, -210.065, -258.084) Pa
    returns to the vertex where the edge s2 = s3 meets the cutoff s1 = t (planes 0, 1, 3). That point is the
    intersection of the three planes: s1 = t and (t - x) + (t + x) sin(phi) = 2 c cos(phi), so
    x = (t (1 + sin phi) - 2 c cos phi) / (1 - sin phi) = -258.92 Pa. It is the consistent return because the
    multipliers that carry the trial there, solved here from s_tr - s = sum dl_a D g_a, are all positive."""
    phi, psi, c, t = 60.0, 15.0, 100.0, 35.0
    material = MohrCoulomb(friction_angle=phi, cohesion=c, tension_cutoff=t, dilatancy_angle=psi)
    sin_phi, cos_phi, sin_psi = math.sin(math.radians(phi)), math.cos(math.radians(phi)), math.sin(math.radians(psi))
    x = (t * (1.0 + sin_phi) - 2.0 * c * cos_phi) / (1.0 - sin_phi)
    expected = np.array([t, x, x])
    assert x == pytest.approx(-258.923, abs=1e-3)
    trial = np.array([453.263, -210.065, -258.084], dtype=np.float32)
    directions = np.stack([elasticity(material) @ by_hand_normal(k, sin_psi) for k in (0, 1, 3)], axis=1)
    dl = np.linalg.solve(directions, trial.astype(np.float64) - expected)
    assert np.all(dl > 0), dl
    # Admissible: on planes 0, 1 and 3, inside plane 2 (2 x sin phi < 2 c cos phi) and the other cutoffs.
    assert np.all(mc_value(expected[None], material) <= 1e-9) and expected[1] < t
    stress, dlam, active = return_principal(trial[None], material)
    assert active[0] == 0b1011
    np.testing.assert_allclose(stress[0], expected, rtol=0, atol=1e-9 * 453.263)
    np.testing.assert_allclose(dlam[0], dl * 2.0 * material.shear_modulus, rtol=1e-9)


@pytest.mark.parametrize("phi", [70.0, 80.0, 89.0])
@pytest.mark.parametrize("psi_fraction", [0.0, 0.5, 1.0])
def test_no_fallback_at_steep_angles(phi, psi_fraction):
    """The material allows phi < 90: returns stay admissible up to there, with or without dilatancy."""
    material = MohrCoulomb(friction_angle=phi, cohesion=100.0, dilatancy_angle=psi_fraction * phi)
    trial = np.random.default_rng(int(phi)).normal(scale=5000.0, size=(20000, 3))
    stress, _, active = return_principal(trial, material)
    assert np.count_nonzero(active == FALLBACK) == 0
    s = -np.sort(-stress, axis=1)
    assert np.all(mc_value(s, material) <= REL_TOL * stress_scale(-np.sort(-trial, axis=1), material))


@pytest.mark.parametrize("phi, c, psi_kind, k", MATERIAL_CASES)
def test_returned_stress_admissible(phi, c, psi_kind, k):
    material, trial, stress, _, active = returned(phi, c, psi_kind, k)
    tol = REL_TOL * stress_scale(trial, material)
    # Returned stresses come back sorted (up to round-off): the return never leaves the sextant.
    assert np.all(stress[:, 0] - stress[:, 1] >= -tol) and np.all(stress[:, 1] - stress[:, 2] >= -tol)
    s = -np.sort(-stress, axis=1)
    assert np.all(mc_value(s, material) <= tol), "returned stress outside the Mohr-Coulomb surface"
    assert np.all(s[:, 0] <= material.effective_tension_cutoff + tol), "returned stress beyond the cutoff"


@pytest.mark.parametrize("phi, c, psi_kind, k", MATERIAL_CASES)
def test_plastic_on_surface_elastic_unchanged(phi, c, psi_kind, k):
    material, trial, stress, dlam, active = returned(phi, c, psi_kind, k)
    tol = REL_TOL * stress_scale(trial, material)
    s = -np.sort(-stress, axis=1)
    f = np.maximum(mc_value(s, material), s[:, 0] - material.effective_tension_cutoff)
    plastic = active > 0
    elastic = active == 0
    # Both branches are exercised (phi = c = 0 leaves only the hydrostatic line s <= t: nothing is elastic).
    assert plastic.sum() > 100 and (elastic.sum() > 100 or phi == c == 0.0)
    assert np.all(np.abs(f[plastic]) <= tol[plastic]), "plastic point not on the yield surface"
    # Elastic points: returned exactly as given (the kernel only sorts them) and inside the surface.
    np.testing.assert_array_equal(stress[elastic], trial[elastic].astype(np.float32).astype(np.float64))
    np.testing.assert_array_equal(dlam[elastic], 0.0)
    f_trial = np.maximum(mc_value(trial, material), trial[:, 0] - material.effective_tension_cutoff)
    assert np.all(f_trial[elastic] <= tol[elastic])
    # ...and any trial clearly outside was returned.
    assert np.all(active[f_trial > tol] != 0)


@pytest.mark.parametrize("phi, c, psi_kind, k", MATERIAL_CASES)
def test_multipliers_and_flow_rule_consistency(phi, c, psi_kind, k):
    """s_trial - s = sum_a dlam_a D g_a over the active planes (set order = increasing plane index)."""
    material, trial, stress, dlam, active = returned(phi, c, psi_kind, k)
    tol = REL_TOL * stress_scale(trial, material)
    g = plane_normals(math.sin(math.radians(material.dilatancy_angle)))
    g[3:] = np.eye(3)  # tension planes are associated
    e = elastic_dir(g, material)
    rebuilt = np.zeros_like(trial)
    for i in np.nonzero(active > 0)[0]:
        planes = [a for a in range(6) if (active[i] >> a) & 1]
        assert 1 <= len(planes) <= 3
        lam = dlam[i, : len(planes)]
        assert np.all(lam >= -tol[i]), f"negative plastic multiplier {lam} for planes {planes}"
        np.testing.assert_array_equal(dlam[i, len(planes) :], 0.0)
        rebuilt[i] = (lam[:, None] * e[planes]).sum(axis=0)
    plastic = active > 0
    err = np.abs((trial - stress) - rebuilt)[plastic].max(axis=1)
    assert np.all(err <= tol[plastic]), f"flow-rule mismatch up to {np.max(err / tol[plastic]):.3g} x tol"


@pytest.mark.parametrize("phi, c, k", [(p, c, k) for p in PHIS for c in COHESIONS for k in (0, 1)])
def test_pure_shear_return_keeps_mean_stress_when_psi_zero(phi, c, k):
    material, trial, stress, _, active = returned(phi, c, "psi0", k)
    tol = REL_TOL * stress_scale(trial, material)
    shear_only = (active > 0) & ((active & ~0b111) == 0)
    assert shear_only.sum() > 10  # coverage: high c and phi leave fewer pure-shear returns
    dp = np.abs(stress.mean(axis=1) - trial.mean(axis=1))
    # g = (1, 0, -1)-type gradients are trace-free when psi = 0: no volumetric plastic strain at all.
    assert np.all(dp[shear_only] <= tol[shear_only])


def test_every_kind_of_return_is_exercised():
    """The random families reach the main plane, both edges, the apex and the tension corners."""
    seen = set()
    for phi, c, psi, k in itertools.product(PHIS, COHESIONS, ("psi0", "psiphi"), (0, 1)):
        if psi == "psiphi" and phi == 0.0:
            continue
        seen |= set(np.unique(returned(phi, c, psi, k)[4]).tolist())
    for mask in (0b1, 0b11, 0b101, 0b1000, 0b11000, 0b111000):
        assert mask in seen, f"active set {mask:06b} never exercised (seen {sorted(seen)})"


# ------------------------------------------------------------------ closest-point oracle (associated flow)
def closest_point_oracle(trial: np.ndarray, material: MohrCoulomb) -> np.ndarray:
    """argmin (s - s_tr)^T D^-1 (s - s_tr) over all 6 MC plane permutations + 3 cutoff planes, exactly.

    Variables are y = L^T s / S with 2G D^-1 = L L^T, so the objective is a plain squared distance, and the
    projection onto the polyhedron is its KKT point: found by trying every active set of at most 3 planes (a
    normal cone in 3-D needs no more, Caratheodory) with non-negative multipliers and a feasible result. (SLSQP,
    used before, stopped with "Positive directional derivative for linesearch" at the 60 deg apex on some CPUs.)
    """
    phi = math.radians(material.friction_angle)
    sp = math.sin(phi)
    rows, limits = [], []
    for i, j in itertools.permutations(range(3), 2):
        n = np.zeros(3)
        n[i] += 1 + sp
        n[j] -= 1 - sp
        rows.append(n)
        limits.append(2.0 * material.cohesion * math.cos(phi))
    for i in range(3):
        rows.append(np.eye(3)[i])
        limits.append(material.effective_tension_cutoff)
    a = np.array(rows)
    r = material.lame_lambda / (2.0 * material.shear_modulus)
    compliance = np.eye(3) - r / (1.0 + 3.0 * r) * np.ones((3, 3))  # 2G D^-1
    chol = np.linalg.cholesky(compliance)
    to_s = np.linalg.inv(chol.T)
    a_y = a @ to_s
    out = np.empty_like(trial)
    for idx, s_tr in enumerate(trial):
        scale = max(np.abs(s_tr).max(), material.cohesion, material.effective_tension_cutoff, 1.0)
        b = np.array(limits) / scale
        y_tr = chol.T @ (s_tr / scale)
        y = _projection(y_tr, a_y, b)
        assert y is not None, "no KKT point found"
        res_x = y
        assert np.all(b - a_y @ res_x >= -1e-9)
        out[idx] = np.sort(to_s @ res_x)[::-1] * scale
    return out


def _projection(y_tr: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray | None:
    """argmin |y - y_tr|^2 subject to a y <= b: the KKT point over active sets of at most 3 planes."""
    if np.all(a @ y_tr <= b):
        return y_tr
    best, best_d = None, np.inf
    for size in (1, 2, 3):
        for act in itertools.combinations(range(len(b)), size):
            rows = a[list(act)]
            gram = rows @ rows.T
            if abs(np.linalg.det(gram)) < 1e-12 * max(1.0, np.abs(gram).max() ** size):
                continue  # dependent planes: another subset spans the same cone
            lam = np.linalg.solve(gram, rows @ y_tr - b[list(act)])
            if np.any(lam < -1e-12):
                continue
            y = y_tr - rows.T @ lam
            d = float(np.sum((y - y_tr) ** 2))
            if np.all(a @ y <= b + 1e-12) and d < best_d:
                best, best_d = y, d
    return best


@pytest.mark.parametrize("phi", PHIS)
def test_associated_return_is_closest_point_in_energy_norm(phi):
    """psi = phi: the multi-surface return equals the energy-norm projection of the exact active-set oracle."""
    count = 0
    for c, k in itertools.product(COHESIONS, (0, 1)):
        material, trial, stress, _, active = returned(phi, c, "psi0" if phi == 0.0 else "psiphi", k)
        rng = np.random.default_rng(int(phi * 10 + c + k))
        pick = rng.choice(np.nonzero(active > 0)[0], size=12, replace=False)
        oracle = closest_point_oracle(trial[pick], material)
        tol = REL_TOL * stress_scale(trial[pick], material)
        err = np.abs(oracle - stress[pick]).max(axis=1)
        assert np.all(err <= tol), f"c={c} t={material.tension_cutoff}: max err/tol {np.max(err / tol):.3g}"
        count += len(pick)
    assert count == 96  # 5 angles x 96 = 480 oracle samples in all


# ------------------------------------------------------------------ plane-strain wrapper
@pytest.mark.parametrize("phi, c, psi_kind", [(30.0, 100.0, "psi0"), (42.5, 1000.0, "psiphi"), (0.0, 1000.0, "psi0"),
                                              (60.0, 0.0, "psi0"), (17.5, 10000.0, "psiphi")])  # fmt: skip
def test_plane_strain_wrapper_matches_principal_return(phi, c, psi_kind):
    material = make_material(phi, c, psi_kind, 0.3 * c + 5.0)
    rng = np.random.default_rng(7)
    principal = random_trials(11, N_TRIAL, material).astype(np.float64)
    theta = rng.uniform(-np.pi, np.pi, len(principal))
    a, b, z = principal[:, 0], principal[:, 1], principal[:, 2]
    mean, half = 0.5 * (a + b), 0.5 * (a - b)
    c2, s2 = np.cos(2 * theta), np.sin(2 * theta)
    trial = np.stack([mean + half * c2, mean - half * c2, half * s2, z], axis=1).astype(np.float32)
    out = return_plane_strain(trial, material).astype(np.float64)

    # Expected: return the principal triple, give each returned value back to the direction it came from.
    t64 = trial.astype(np.float64)
    m64 = 0.5 * (t64[:, 0] + t64[:, 1])
    radius = np.hypot(0.5 * (t64[:, 0] - t64[:, 1]), t64[:, 2])
    triple = np.stack([m64 + radius, m64 - radius, t64[:, 3]], axis=1)
    order = np.argsort(-triple, axis=1, kind="stable")
    ret, _, active = return_principal(triple, material)
    back = np.empty_like(triple)
    np.put_along_axis(back, order, ret.astype(np.float64), axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        cos2 = np.where(radius > 0, 0.5 * (t64[:, 0] - t64[:, 1]) / radius, 1.0)
        sin2 = np.where(radius > 0, t64[:, 2] / radius, 0.0)
    new_mean, new_half = 0.5 * (back[:, 0] + back[:, 1]), 0.5 * (back[:, 0] - back[:, 1])
    expected = np.stack([new_mean + new_half * cos2, new_mean - new_half * cos2, new_half * sin2, back[:, 2]], 1)

    scale = np.maximum(np.abs(t64).max(axis=1), max(c, material.effective_tension_cutoff, 1.0))
    # Same principal values as return_principal, same principal directions (and the same value on each).
    err = np.abs(out - expected).max(axis=1)
    assert np.all(err <= REL_TOL * scale), f"max err/scale {np.max(err / scale):.3g}"
    # Directions explicitly: where both in-plane pairs are distinct, the returned tensor commutes with the trial
    # one (sin of twice the angle between them ~ 0) and keeps the major axis (cos > 0). 1e-3 rad: float32 atan.
    r_out = np.hypot(0.5 * (out[:, 0] - out[:, 1]), out[:, 2])
    distinct = (radius > 1e-2 * scale) & (r_out > 1e-2 * scale)
    assert distinct.sum() > 500
    hx, hy = 0.5 * (t64[:, 0] - t64[:, 1]), t64[:, 2]
    ox, oy = 0.5 * (out[:, 0] - out[:, 1]), out[:, 2]
    sin_d = (hx * oy - hy * ox)[distinct] / (radius * r_out)[distinct]
    cos_d = (hx * ox + hy * oy)[distinct] / (radius * r_out)[distinct]
    assert np.all(np.abs(sin_d) <= 1e-3) and np.all(cos_d > 0.0)
    # Clearly elastic points (yield value below -1e-3 S, so float32 and float64 agree) come back bit-for-bit.
    srt = -np.sort(-triple, axis=1)
    f_trial = np.maximum(mc_value(srt, material), srt[:, 0] - material.effective_tension_cutoff)
    inside = f_trial < -1e-3 * scale
    assert inside.sum() > 100
    np.testing.assert_array_equal(out[inside], t64[inside])
