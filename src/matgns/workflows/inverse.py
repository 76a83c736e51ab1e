"""The inverse problem: which material parameter makes a material-conditioned GNS reproduce a target trajectory?

The conditioned GNS (FiLM, or the baseline's material node input) is a surrogate that runs over a continuous
material space. From the target's first 6 frames it rolls out at a trial value of the physical parameter (e.g.
cohesion in Pa), the objective compares the final frame with the target's (``matgns.objectives``), and two
searches look for the minimum inside a prior range:

* Bayesian optimisation (the paper): Optuna's Gaussian-process sampler, a few rollouts, no gradients;
* gradient descent (beyond the paper): the rollout is differentiable in kappa, so Adam or L-BFGS follow
  d loss / d parameter through every step (``differentiable_rollout``).

Both work in the parameter's physical units; kappa = (feature(value) - mean) / std with the checkpoint's
normalisation, exactly what training fed the model.

``forward=mpm`` replaces the surrogate by the MPM that made the data (``MPMInverseProblem``): the target's own
scene is rebuilt from the dataset plan and simulated at each trial value, scored by the same objectives on the
same frame. It is the reference of what the data allows without surrogate error (Bayesian optimisation only:
the MPM gives no gradient).
"""

from __future__ import annotations

import json
import logging
import math
import time
import warnings
from abc import ABC, abstractmethod
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch.utils.checkpoint import checkpoint as activation_checkpoint
from tqdm.auto import tqdm

from matgns.atomic import atomic_path, atomic_write, write_json
from matgns.data.samples import MATERIAL_FEATURES, material_features
from matgns.data.store import TrajectoryStore
from matgns.data.trajectory import KINEMATIC_TYPE
from matgns.models.film import FiLMGNS
from matgns.models.gns import GNSConfig
from matgns.mpm.material import MohrCoulomb
from matgns.mpm.solver import MPMSolver, SimulationError, SolverConfig
from matgns.mpm.warp_setup import init_warp, resolve_device
from matgns.objectives import OBJECTIVES, make_objective
from matgns.workflows.generation import TrajectorySpec, dataset_is_current, plan_batches, plan_dataset, solver_config

log = logging.getLogger("matgns")

METHODS = ("bo", "gradient")
# The forward model a trial value is scored with: the conditioned GNS checkpoint (the paper) or the MPM itself.
FORWARDS = ("gns", "mpm")
MPM_METHODS = ("bo",)  # the MPM has no gradient in the material parameter
# forward=mpm: the target's generation batch (the solver adapts one time step to the fastest particle of a batch,
# so only the batch reproduces the stored target bit for bit) or the target's scene alone.
MPM_BATCHES = ("dataset", "solo")
# The frames a GNS rollout starts from: the compared frame is INPUT_FRAMES - 1 + horizon (the model's default).
INPUT_FRAMES = GNSConfig.input_sequence_length
OPTIMIZERS = ("adam", "lbfgs")
DEFAULT_LR = {"adam": 0.05, "lbfgs": 0.1}

# Model feature -> the same conversion as MATERIAL_FEATURES, written with torch ops so gradients flow.
TORCH_FEATURES: dict[str, Callable[[torch.Tensor], torch.Tensor]] = {
    "tan_phi": lambda deg: torch.tan(torch.deg2rad(deg)),
    "friction_angle": lambda deg: deg,
    "cohesion": lambda pa: pa / 1000.0,
    "tension_cutoff": lambda pa: pa / 1000.0,
    "tan_psi": lambda deg: torch.tan(torch.deg2rad(deg)),
    "dilatancy_angle": lambda deg: deg,
    "density": lambda rho: rho / 1000.0,
    "youngs_modulus": lambda e: e / 1e6,
    "poisson_ratio": lambda nu: nu,
}
# Material-dict key -> (unit, allowed [low, high), the physical range a prior must lie in).
PHYSICAL = {
    "friction_angle": ("deg", 0.0, 90.0),
    "dilatancy_angle": ("deg", 0.0, 90.0),
    "cohesion": ("Pa", 0.0, math.inf),
    "tension_cutoff": ("Pa", 0.0, math.inf),
    "density": ("kg/m^3", 0.0, math.inf),
    "youngs_modulus": ("Pa", 0.0, math.inf),
    "poisson_ratio": ("-", 0.0, 0.5),
}


# ------------------------------------------------------------------------------------------- parameter


@dataclass(frozen=True)
class Parameter:
    """The physical parameter being inverted and its way into kappa (one component; the others held fixed)."""

    feature: str  # the model's material key, e.g. "tan_phi"
    material_key: str  # the material dict's key, e.g. "friction_angle"
    unit: str
    mean: float
    std: float
    index: int = 0
    base_kappa: tuple[float, ...] = (0.0,)

    def kappa(self, value: torch.Tensor | float, dtype: torch.dtype = torch.float32) -> torch.Tensor:
        """[1, M] normalised material vector at ``value`` (physical units), differentiable in ``value``."""
        value = torch.as_tensor(value, dtype=torch.float64)
        k = ((TORCH_FEATURES[self.feature](value) - self.mean) / self.std).reshape(1)
        base = torch.tensor(self.base_kappa, dtype=torch.float64)
        return torch.cat([base[: self.index], k, base[self.index + 1 :]])[None].to(dtype)


def make_parameter(material: Mapping[str, Any], feature: str | None = None,
                   target_material: Mapping[str, Any] | None = None) -> Parameter:  # fmt: skip
    """The inverted parameter of a checkpoint's ``material`` hyperparameters ({keys, normalization}).

    ``feature`` picks one of several keys (null: the only key); the other components of kappa are held at the
    target's true values (``target_material``), since a 1-D search cannot recover them.
    """
    keys = list(material.get("keys") or [])
    norm = dict(material.get("normalization") or {})
    if not keys:
        raise ValueError("the checkpoint has no material keys: it was not trained with a material input")
    if feature is None:
        if len(keys) > 1:
            raise ValueError(f"the checkpoint conditions on {keys}; set parameter= one of them (the others are held "
                             f"at the target's true values)")  # fmt: skip
        feature = keys[0]
    if feature not in keys:
        raise ValueError(f"parameter={feature!r} is not a material key of the checkpoint; it has {keys}")
    if feature not in TORCH_FEATURES:
        raise ValueError(f"parameter={feature!r} cannot be inverted; allowed: {', '.join(TORCH_FEATURES)}")
    missing = [k for k in keys if k not in norm]
    if missing:
        raise ValueError(f"the checkpoint's material normalization lacks {missing}; it has {sorted(norm)}")
    index = keys.index(feature)
    base = [0.0] * len(keys)
    if len(keys) > 1:
        if target_material is None:
            raise ValueError(f"the checkpoint conditions on {keys}: the target's material is needed to hold the "
                             f"other keys fixed")  # fmt: skip
        base = [float(v) for v in material_features(target_material, keys, norm, dtype=np.float64)]
    mean, std = (float(v) for v in norm[feature])
    material_key = MATERIAL_FEATURES[feature][0]
    return Parameter(feature, material_key, PHYSICAL.get(material_key, ("", 0, 0))[0], mean, std, index, tuple(base))


def check_prior(prior: Sequence[float], parameter: Parameter) -> tuple[float, float]:
    """``[low, high]`` as floats, finite, ordered and inside the parameter's physical range."""
    try:
        low, high = (float(v) for v in prior)
    except (TypeError, ValueError) as err:
        raise ValueError(f"prior={prior!r} must be two numbers [low, high] in {parameter.unit}") from err
    unit, lo, hi = PHYSICAL.get(parameter.material_key, ("", -math.inf, math.inf))
    if not (math.isfinite(low) and math.isfinite(high) and low < high):
        raise ValueError(f"prior=[{low}, {high}] must be finite with low < high ({parameter.material_key}, {unit})")
    if low < lo or high >= hi:
        raise ValueError(f"prior=[{low}, {high}] {unit} is outside the allowed range [{lo}, {hi}) of "
                         f"{parameter.material_key}")  # fmt: skip
    return low, high


# --------------------------------------------------------------------------------------------- checks


def observe(positions: torch.Tensor, particle_type: torch.Tensor, noise_std: float, seed: int = 0) -> torch.Tensor:
    """The target as a noisy measurement: N(0, noise_std^2) (m) added to every coordinate of the non-kinematic
    particles in the frames after the ``INPUT_FRAMES`` a rollout starts from (the initial state stays known), from
    a generator seeded by ``seed``. Why: a target the forward model made itself, exactly, is an inverse crime; a
    measured deposit never is (issue 25)."""
    if not noise_std >= 0.0:
        raise ValueError(f"target_noise_std={noise_std}: want >= 0 m")
    if noise_std == 0.0:
        return positions
    generator = torch.Generator().manual_seed(int(seed))
    noise = torch.randn(positions.shape, generator=generator, dtype=torch.float64).to(positions.dtype) * noise_std
    noise[:INPUT_FRAMES] = 0.0
    noise[:, particle_type == KINEMATIC_TYPE] = 0.0
    return positions + noise


def check_model(model: torch.nn.Module) -> str:
    """``film`` or ``baseline``: the conditioned models the inversion can drive; otherwise a clear error."""
    if isinstance(model, FiLMGNS):
        return "film"
    if int(getattr(getattr(model, "config", None), "material_dim", 0) or 0) > 0:
        return "baseline"
    raise ValueError(f"the checkpoint's network ({type(model).__name__}, material_dim 0) has no material input; the "
                     f"inverse problem needs a material-conditioned model (model=film or model=baseline)")  # fmt: skip


def check_target(model, positions: torch.Tensor, particle_type: torch.Tensor, horizon: int | None = None) -> int:
    """Validate a target trajectory [T, N, D] against the model; return the rollout steps (``horizon``, or
    every frame after the input sequence)."""
    length = model.config.input_sequence_length
    if positions.ndim != 3:
        raise ValueError(f"target positions must be [frames, particles, dim]; got shape {tuple(positions.shape)}")
    frames, n, dim = positions.shape
    if dim != model.config.dim:
        raise ValueError(f"target positions have dim {dim}; the model simulates dim {model.config.dim}")
    if particle_type.shape != (n,):
        raise ValueError(f"particle_type has shape {tuple(particle_type.shape)}; the target has {n} particles")
    if not bool((particle_type != KINEMATIC_TYPE).any()):
        raise ValueError(f"the target has no non-kinematic particle (all {n} have type {KINEMATIC_TYPE}): "
                         f"nothing to compare")  # fmt: skip
    if frames < length + 1:
        raise ValueError(f"the target has {frames} frames; an inversion needs the {length} input frames + at least 1")
    if not bool(torch.isfinite(positions).all()):
        frame = int(torch.nonzero(~torch.isfinite(positions).all(dim=(1, 2)))[0])
        raise ValueError(f"the target has non-finite positions at frame {frame}")
    margin = model.config.connectivity_radius
    bounds = model.bounds.to(positions.device)
    outside = (positions < bounds[:, 0] - margin) | (positions > bounds[:, 1] + margin)
    if bool(outside.any()):
        frame, particle, axis = (int(v) for v in torch.nonzero(outside)[0])
        raise ValueError(f"target particle {particle} at frame {frame} is at {positions[frame, particle].tolist()}, "
                         f"outside the model's bounds {bounds.tolist()} (axis {axis}, margin {margin}): the model "
                         f"was trained on another domain")  # fmt: skip
    return compared_steps(frames, horizon, length)


# -------------------------------------------------------------------------------------------- rollout


def differentiable_rollout(
    model,
    ground_truth: torch.Tensor,
    particle_type: torch.Tensor,
    batch: torch.Tensor,
    material: torch.Tensor,
    num_steps: int,
    checkpoint: bool = True,
) -> torch.Tensor:
    """``matgns.rollout.rollout`` without inference mode: [length + num_steps, N, D], differentiable in
    ``material`` (kappa), kinematic particles following the ground truth.

    Memory: backpropagating through a plain rollout keeps every step's activations (all blocks, all edges),
    linear in the horizon: measured at cpu scale (576 particles, ~9 edges each, latent 64 x 10 blocks, FiLM on
    5) ~185 MB per step, 3.4 GB for 20 steps and 10.9 GB for 60, so ~70 GB for a whole 395-step trajectory.
    With ``checkpoint`` each step runs under ``torch.utils.checkpoint``: only its input window is kept and the
    step is recomputed during the backward pass, so memory is one step's activations plus ~0.65 MB per step
    (0.41 GB for 20 steps, 0.43 GB for 60). The recomputation costs nothing measurable here: 20 steps forward +
    backward took 3.4-3.5 s with it and 3.6-4.2 s without (2 CPU threads; allocating the activations costs as
    much as recomputing them), ~2.5x a forward rollout. Gradients agree to 1e-7 either way. A truncated
    horizon (``horizon=``) is the other lever, but it changes the question (the objective compares an earlier
    frame), so it is a setting, not a hidden default. The neighbour graph is rebuilt from values each step and
    not differentiated, as in training.
    """
    length = model.config.input_sequence_length
    total = ground_truth.shape[0]
    kinematic = (particle_type == KINEMATIC_TYPE)[:, None]
    has_kinematic = bool(kinematic.any())
    if has_kinematic and length + num_steps > total:
        raise ValueError(f"num_steps={num_steps} runs past the {total} ground-truth frames the kinematic particles "
                         f"need")  # fmt: skip
    window = ground_truth[:length].transpose(0, 1)  # [N, length, D]
    frames = [ground_truth[k] for k in range(length)]
    wrap = checkpoint and torch.is_grad_enabled()
    for step in range(num_steps):
        if wrap:
            nxt = activation_checkpoint(model.predict_positions, window, particle_type, batch, material,
                                        use_reentrant=False)  # fmt: skip
        else:
            nxt = model.predict_positions(window, particle_type, batch, material)
        if has_kinematic:
            nxt = torch.where(kinematic, ground_truth[length + step], nxt)
        frames.append(nxt)
        window = torch.cat([window[:, 1:], nxt[:, None]], dim=1)
    return torch.stack(frames)


class TargetObjective(ABC):
    """A target trajectory's compared frame and the objectives on it, whatever forward model makes a trial's frame.

    The surrogate (``InverseProblem``: a GNS rollout) and the simulator (``MPMInverseProblem``) differ only in
    ``final``; the scoring lives here once, so both forward models are judged by the same functions on the same
    frame (``final_frame``), with ``runout_height`` normalised by the target's own first frame.
    """

    def __init__(self, positions: torch.Tensor, particle_type: torch.Tensor, parameter: Parameter, objective: str,
                 final_frame: int):  # fmt: skip
        if objective not in OBJECTIVES:
            raise ValueError(f"objective={objective!r}; allowed: {', '.join(OBJECTIVES)}")
        self.positions = positions
        self.particle_type = particle_type
        self.parameter = parameter
        self.objective = objective
        self.final_frame = int(final_frame)
        self.mask = self.particle_type != KINEMATIC_TYPE
        self.target = self.positions[self.final_frame][self.mask]
        initial = self.positions[0][self.mask]
        self.objectives = {name: make_objective(name, initial) for name in OBJECTIVES}

    @abstractmethod
    def final(self, value: torch.Tensor | float) -> torch.Tensor:
        """[N, D] positions at ``final_frame`` made by the forward model at ``value`` (physical units)."""

    def loss(self, value: torch.Tensor | float) -> torch.Tensor:
        """The objective at the final frame (differentiable in a tensor ``value`` where the forward model is)."""
        return self.objectives[self.objective](self.final(value)[self.mask], self.target)

    @torch.no_grad()
    def evaluate(self, value: float) -> float:
        """The objective at ``value`` without a graph (Bayesian optimisation)."""
        return float(self.loss(float(value)))

    @torch.no_grad()
    def evaluate_all(self, value: float) -> dict[str, Any]:
        """Every objective from one forward run at ``value``, plus its final frame (landscape, overlay)."""
        final = self.final(float(value))
        losses = {name: float(fn(final[self.mask], self.target)) for name, fn in self.objectives.items()}
        return {"losses": losses, "final": final.cpu().numpy()}


class InverseProblem(TargetObjective):
    """A model, a target trajectory and an objective: the loss as a function of the physical parameter.

    The model is put in eval mode and its weights are frozen (only the parameter is differentiated).
    """

    def __init__(self, model, positions: torch.Tensor, particle_type: torch.Tensor, parameter: Parameter,
                 objective: str = "mean_distance", horizon: int | None = None, checkpoint: bool = True):  # fmt: skip
        self.kind = check_model(model)
        device = model.bounds.device
        positions = torch.as_tensor(positions, dtype=torch.float32).to(device)
        particle_type = torch.as_tensor(particle_type, dtype=torch.long).to(device)
        self.steps = check_target(model, positions, particle_type, horizon)
        self.model = model.eval().requires_grad_(False)
        self.checkpoint = bool(checkpoint)
        self.batch = torch.zeros(positions.shape[1], dtype=torch.long, device=device)
        super().__init__(positions, particle_type, parameter, objective,
                         model.config.input_sequence_length + self.steps - 1)  # fmt: skip

    def rollout(self, value: torch.Tensor | float) -> torch.Tensor:
        """[frames, N, D] rolled out at ``value`` (physical units) up to the objective's frame."""
        kappa = self.parameter.kappa(value, self.positions.dtype).to(self.positions.device)
        return differentiable_rollout(self.model, self.positions, self.particle_type, self.batch, kappa, self.steps,
                                      self.checkpoint)  # fmt: skip

    def final(self, value: torch.Tensor | float) -> torch.Tensor:
        return self.rollout(value)[-1]


# ------------------------------------------------------------------------------------------- MPM forward


@dataclass(frozen=True)
class MPMForward:
    """The target's own MPM set-up rebuilt from the dataset plan: the scenes simulated together (its generation
    batch, or the target alone), the target's place among them and the solver settings of the dataset."""

    specs: tuple[TrajectorySpec, ...]
    index: int
    config: SolverConfig
    material_key: str
    batch: str = "dataset"

    @property
    def spec(self) -> TrajectorySpec:
        return self.specs[self.index]

    def material(self, value: float) -> MohrCoulomb:
        """The target's material with ``material_key`` set to ``value`` (its other properties as planned)."""
        return replace(self.spec.material, **{self.material_key: float(value)})

    def simulate(self, value: float, num_frames: int) -> tuple[np.ndarray, dict[str, Any]]:
        """The target's positions [num_frames + 1, N, 2] at ``value`` (batch-mates at their planned materials) and
        the solver's record of the run; raises ``SimulationError`` for a run that cannot go on."""
        materials = [s.material for s in self.specs]
        materials[self.index] = self.material(value)
        solver = MPMSolver([s.scene for s in self.specs], materials, self.config)
        frames = solver.run(num_frames=num_frames)
        own = frames[:, solver.offsets[self.index] : solver.offsets[self.index + 1]]
        record = {"steps_per_frame": int(solver.steps_per_frame), "dt_final": float(solver.dt),
                  "return_mapping_fallbacks": int(solver.return_mapping_fallbacks()[self.index])}  # fmt: skip
        return own, record

    def check_prior(self, low: float, high: float) -> None:
        """Refuse a prior whose bounds make no valid material (e.g. a friction angle below the dilatancy angle)
        before any simulation, instead of failing at the first trial there."""
        for bound in (low, high):
            try:
                self.material(bound)
            except ValueError as err:
                raise ValueError(f"prior=[{low}, {high}]: {self.material_key} = {bound} gives no valid material for "
                                 f"the target's other properties ({err})") from err

    def describe(self) -> dict[str, Any]:
        """What the report records of the forward model."""
        return {"batch": self.batch, "batch_members": [f"{s.split}/{s.name}" for s in self.specs],
                "device": resolve_device(self.config.device), "scene": self.spec.as_dict()["scene"],
                "material": self.spec.as_dict()["material"], "solver": self.config.as_dict()}  # fmt: skip


def _time_history(path: Path, name: str) -> tuple[float, float, int]:
    """(initial dt, final dt, steps per frame) the generation recorded for trajectory ``name`` of split ``path``."""
    with TrajectoryStore(path) as store:
        scene = store.read(name, verify=False).scene
    return float(scene["dt"]), float(scene["dt_final"]), int(scene["steps_per_frame"])


def mpm_forward(data: Mapping[str, Any], mpm: Mapping[str, Any], dataset_dir: Path, split: str, name: str,
                material_key: str, *, batch: str = "dataset", batch_size: int = 4, device: str = "cpu",
                cache_dir: Path | None = None) -> MPMForward:  # fmt: skip
    """Rebuild target ``split/name``'s MPM set-up from the preset's plan (``plan_dataset``).

    The dataset must record exactly this plan (its ``plan_sha256``), else the rebuilt scene would not be the
    target's. ``batch=solo`` simulates the target's scene alone: every scene keeps its own time step
    (``mpm.scene_time_step=per_scene``), so that is its stored trajectory bit for bit. With ``batch=dataset`` it is
    simulated among its generation batch (consecutive ``batch_size`` trajectories of the plan), which only data made
    with ``scene_time_step=shared`` needs: there one time step followed the fastest particle of a batch, and a scene
    alone followed another history (measured on data/cohesion_cpu, test/traj_00000 at its own 375 Pa: alone up to
    3.7 cm off its stored frame 100, in its batch 0). Under a shared time step the batch-mates' recorded histories
    must agree with the target's, which catches a ``batch_size`` that was not the generation's.
    """
    if batch not in MPM_BATCHES:
        raise ValueError(f"mpm_forward.batch={batch!r}; allowed: {', '.join(MPM_BATCHES)}")
    dataset_dir = Path(dataset_dir)
    meta_path = dataset_dir / "metadata.json"
    if not meta_path.is_file():
        raise FileNotFoundError(f"forward=mpm: {meta_path} does not exist (generate the dataset first)")
    if json.loads(meta_path.read_text()).get("plan_sha256") is None:
        raise ValueError(f"forward=mpm: {dataset_dir} records no generation plan (an imported dataset), so "
                         f"there is no scene to rebuild; allowed: a generate.py dataset, or forward=gns")  # fmt: skip
    if not dataset_is_current(data, mpm, dataset_dir):
        raise ValueError(f"forward=mpm: {dataset_dir} was generated from another plan than data={data.get('name')!r} "
                         f"with these mpm / scale settings, so the rebuilt scenes would not be its trajectories; "
                         f"pass the overrides it was generated with")  # fmt: skip
    specs = plan_dataset(data, mpm)
    position = next((k for k, s in enumerate(specs) if (s.split, s.name) == (split, name)), None)
    if position is None:
        raise ValueError(f"forward=mpm: the plan of data={data.get('name')!r} has no trajectory {split}/{name}")
    if batch == "solo":
        members, index = [specs[position]], 0
    else:
        if int(batch_size) < 1:
            raise ValueError(f"mpm_forward.batch_size={batch_size} is outside the allowed range >= 1")
        members = plan_batches(specs, int(batch_size))[position // int(batch_size)]
        index = position % int(batch_size)
        histories = {f"{s.split}/{s.name}": _time_history(dataset_dir / f"{s.split}.h5", s.name) for s in members}
        shared = mpm.get("scene_time_step", "per_scene") == "shared"
        if shared and len(set(histories.values())) > 1:
            raise ValueError(f"mpm_forward.batch_size={batch_size}: the trajectories planned in {split}/{name}'s "
                             f"solver batch record different time-step histories (dt, final dt, steps per frame: "
                             f"{histories}), so the dataset was not generated in batches of {batch_size}; set "
                             f"mpm_forward.batch_size= its generation's batch_size (generate.py batch_size, train.py "
                             f"generation.batch_size), or mpm_forward.batch=solo")  # fmt: skip
    init_warp(cache_dir)  # the generation's kernel cache (Warp compiles only on a first use)
    config = replace(solver_config(mpm), device=device)
    return MPMForward(tuple(members), index, config, material_key, batch)


def compared_steps(frames: int, horizon: int | None, input_frames: int = INPUT_FRAMES) -> int:
    """The rollout steps after the ``input_frames`` whose last frame the objective compares (frame
    ``input_frames - 1 + steps``; the target's last frame when ``horizon`` is null): one rule for both forward
    models."""
    if frames < input_frames + 1:
        raise ValueError(f"the target has {frames} frames; an inversion needs the {input_frames} input frames + at "
                         f"least 1")  # fmt: skip
    steps = frames - input_frames if horizon is None else int(horizon)
    if not 1 <= steps <= frames - input_frames:
        raise ValueError(f"horizon={horizon} must be 1..{frames - input_frames} rollout steps (the target has "
                         f"{frames} frames, {input_frames} of them inputs)")  # fmt: skip
    return steps


class MPMInverseProblem(TargetObjective):
    """The inverse problem with the MPM itself as the forward model: each trial value is simulated from the
    target's own scene (no surrogate error) and scored like the GNS path (same objectives, same frame).

    The simulation starts from the column at rest (frame 0), not from the target's first frames. It is
    deterministic, so each value is simulated once (``simulations`` records each run and its wall time); it has
    no gradient, so ``loss`` is not differentiable.
    """

    def __init__(self, forward: MPMForward, positions: torch.Tensor, particle_type: torch.Tensor,
                 parameter: Parameter, objective: str = "mean_distance", horizon: int | None = None,
                 input_frames: int = INPUT_FRAMES):  # fmt: skip
        positions = torch.as_tensor(positions, dtype=torch.float32).cpu()
        particle_type = torch.as_tensor(particle_type, dtype=torch.long).cpu()
        if positions.ndim != 3:
            raise ValueError(f"target positions must be [frames, particles, dim]; got shape {tuple(positions.shape)}")
        frames, n, _ = positions.shape
        planned = len(forward.spec.scene.positions())
        if n != planned or frames != int(forward.config.num_frames) + 1:
            raise ValueError(f"forward=mpm: the target {forward.spec.split}/{forward.spec.name} has {n} particles and "
                             f"{frames} frames; its planned scene has {planned} and the solver makes "
                             f"{int(forward.config.num_frames) + 1}")  # fmt: skip
        self.steps = compared_steps(frames, horizon, input_frames)
        super().__init__(positions, particle_type, parameter, objective, input_frames + self.steps - 1)
        self.forward = forward
        self.simulations: list[dict[str, Any]] = []
        self._finals: dict[float, torch.Tensor] = {}
        self._evaluations = 0

    def final(self, value: torch.Tensor | float) -> torch.Tensor:
        value = float(value)
        if value not in self._finals:
            begin = time.perf_counter()
            record: dict[str, Any] = {}
            try:
                frames, record = self.forward.simulate(value, self.final_frame)
                final = torch.from_numpy(np.ascontiguousarray(frames[self.final_frame]))
            except SimulationError as err:  # a failed trial for the optimiser, not the end of the search
                log.warning("MPM at %s = %g %s failed: %s", self.parameter.material_key, value, self.parameter.unit,
                            err)  # fmt: skip
                final, record = torch.full_like(self.positions[0], math.nan), {"error": str(err)}
            self.simulations.append({"simulation": len(self.simulations) + 1, "value": value,
                                     "wall_time_s": time.perf_counter() - begin, **record})  # fmt: skip
            self._finals[value] = final
        return self._finals[value]

    def _log(self, value: float, loss: float, simulated: bool) -> None:
        self._evaluations += 1
        run = self.simulations[-1]
        how = f"{run['wall_time_s']:.2f} s, {run.get('steps_per_frame', '?')} steps/frame" if simulated else "cached"
        log.info("MPM evaluation %d: %s = %.6g %s -> %s %.6g (%s)", self._evaluations, self.parameter.material_key,
                 value, self.parameter.unit, self.objective, loss, how)  # fmt: skip

    def evaluate(self, value: float) -> float:
        simulated = float(value) not in self._finals
        loss = super().evaluate(value)
        self._log(float(value), loss, simulated)
        return loss

    def evaluate_all(self, value: float) -> dict[str, Any]:
        simulated = float(value) not in self._finals
        out = super().evaluate_all(value)
        self._log(float(value), out["losses"][self.objective], simulated)
        return out

    def deviation(self, value: float) -> float:
        """Max |simulated - stored| (m) over the compared frame at ``value``: 0 where the MPM reproduces the target."""
        return float((self.final(value) - self.positions[self.final_frame]).abs().max())


def mpm_parameter(keys: Sequence[str], feature: str | None = None) -> Parameter:
    """The inverted parameter without a checkpoint (forward=mpm): a material feature of the preset
    (``data.material_keys``, the keys a checkpoint would condition on), searched in physical units; kappa is
    not used (mean 0, std 1). The other material properties stay as the target's planned ones."""
    keys = list(keys)
    if feature is None:
        if len(keys) != 1:
            raise ValueError(f"data.material_keys={keys}: set parameter= one of them (forward=mpm inverts one "
                             f"material property; the others are held at the target's)")  # fmt: skip
        feature = keys[0]
    if feature not in MATERIAL_FEATURES:
        raise ValueError(f"parameter={feature!r} cannot be inverted; allowed: {', '.join(MATERIAL_FEATURES)}")
    material_key = MATERIAL_FEATURES[feature][0]
    return Parameter(feature, material_key, PHYSICAL.get(material_key, ("", 0, 0))[0], 0.0, 1.0)


# ------------------------------------------------------------------------------------------ optimisers


def bayesian_optimize(fn: Callable[[float], float], low: float, high: float, *, n_trials: int = 9, seed: int = 0,
                      startup_trials: int = 3, progress: bool = False) -> dict[str, Any]:  # fmt: skip
    """Minimise a 1-D ``fn`` on [low, high] with Optuna's seeded GP sampler (ask and tell).

    ``startup_trials`` random points first (Optuna's default, 10, would spend the paper's whole budget of 9
    on random search). A non-finite loss is told as a failed trial (the GP ignores it) and counted. A value
    proposed again reuses its loss (``rollouts`` counts the distinct ones; ``evaluations`` the trials).

    The estimate is the best point the Gaussian process chose (``chosen_by``: gp), reported apart from the best
    of the random initial design (``initial_best``): with a 1-D prior and a handful of trials a lucky random draw
    can land near the truth, and that is not the optimiser's doing (issue 25). Only when every trial was random
    (``startup_trials >= n_trials``) is the estimate the initial design's best (``chosen_by``: initial design).
    """
    import optuna

    if n_trials < 1 or startup_trials < 0:
        raise ValueError(f"bo.n_trials={n_trials} must be >= 1 and bo.startup_trials={startup_trials} >= 0")
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    with warnings.catch_warnings():  # deterministic_objective is flagged experimental
        warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
        sampler = optuna.samplers.GPSampler(seed=seed, n_startup_trials=startup_trials, deterministic_objective=True)
    study = optuna.create_study(direction="minimize", sampler=sampler)
    trace: list[dict[str, Any]] = []
    cache: dict[float, float] = {}
    start = time.perf_counter()
    bar = tqdm(range(n_trials), desc="Bayesian optimisation", disable=not progress)
    for k in bar:
        trial = study.ask()
        value = trial.suggest_float("value", low, high)
        cached = value in cache  # the GP re-proposes a bound it likes: no second rollout of a deterministic loss
        begin = time.perf_counter()
        loss = cache[value] if cached else float(fn(value))
        seconds = time.perf_counter() - begin
        cache[value] = loss
        finite = math.isfinite(loss)
        if finite:
            study.tell(trial, loss)
        else:
            study.tell(trial, state=optuna.trial.TrialState.FAIL)
        best = min((t for t in trace if t["finite"]), key=lambda t: t["loss"], default=None)
        if finite and (best is None or loss < best["loss"]):
            best = {"value": value, "loss": loss}
        trace.append({"evaluation": k + 1, "value": value, "loss": loss, "finite": finite, "cached": cached,
                      "wall_time_s": seconds, "best_value": None if best is None else best["value"],
                      "best_loss": None if best is None else best["loss"]})  # fmt: skip
        bar.set_postfix(value=f"{value:.4g}", loss=f"{loss:.3g}")
    wall = time.perf_counter() - start
    good = [t for t in trace if t["finite"]]
    if not good:
        raise RuntimeError(f"every one of the {n_trials} Bayesian-optimisation rollouts gave a non-finite loss")
    initial = [t for t in good if t["evaluation"] <= startup_trials]
    chosen = [t for t in good if t["evaluation"] > startup_trials]
    best = min(chosen or initial, key=lambda t: t["loss"])
    first = min(initial, key=lambda t: t["loss"]) if initial else None
    overall = min(good, key=lambda t: t["loss"])
    return {"estimate": best["value"], "loss": best["loss"], "chosen_by": "gp" if chosen else "initial design",
            "initial_best": None if first is None else {"value": first["value"], "loss": first["loss"]},
            "best_overall": {"value": overall["value"], "loss": overall["loss"]}, "seed": seed,
            "evaluations": n_trials, "rollouts": len(cache), "failed_evaluations": n_trials - len(good),
            "wall_time_s": wall, "trace": trace}  # fmt: skip


def bayesian_seeds(fn: Callable[[float], float], low: float, high: float, *, seeds: Sequence[int],
                   true_value: float | None = None, **kwargs) -> dict[str, Any]:  # fmt: skip
    """Bayesian optimisation repeated with each of ``seeds`` (its own initial design and GP draws): the estimate
    is the (lower) median of the seeds' estimates, with each seed's estimate, initial-design best and error in
    ``per_seed``. One seed's result is one draw of a random search start (issue 25: five seeds at least)."""
    if not seeds:
        raise ValueError("bo.seeds: want at least one seed")
    runs = [with_errors(bayesian_optimize(fn, low, high, seed=int(k), **kwargs), true_value) for k in seeds]
    estimates = [r["estimate"] for r in runs]
    middle = sorted(runs, key=lambda r: r["estimate"])[(len(runs) - 1) // 2]  # the lower median: an evaluated point
    median = float(middle["estimate"])
    per_seed = [{k: r[k] for k in ("seed", "estimate", "loss", "chosen_by", "initial_best", "best_overall",
                                   "abs_error", "rel_error", "failed_evaluations")} for r in runs]  # fmt: skip
    wall = sum(r["wall_time_s"] for r in runs)
    rollouts = sum(r["rollouts"] for r in runs)
    out = {"estimate": median, "loss": middle["loss"], "chosen_by": "median of the seeds' GP choices",
           "estimate_range": [min(estimates), max(estimates)], "seeds": [int(k) for k in seeds],
           "per_seed": per_seed, "evaluations": runs[0]["evaluations"], "rollouts": rollouts,
           "failed_evaluations": sum(r["failed_evaluations"] for r in runs), "wall_time_s": wall,
           "seconds_per_evaluation": wall / max(1, rollouts), "trace": runs[0]["trace"]}  # fmt: skip
    return with_errors(out, true_value)


class _BudgetSpent(Exception):
    """Raised inside L-BFGS's closure once ``steps`` evaluations are spent."""


def gradient_optimize(loss_fn: Callable[[torch.Tensor], torch.Tensor], low: float, high: float, *,
                      init: float | None = None, optimizer: str = "adam", lr: float | None = None, steps: int = 20,
                      progress: bool = False) -> dict[str, Any]:  # fmt: skip
    """Minimise a differentiable 1-D ``loss_fn`` (physical units) inside [low, high].

    The optimiser works on s = (value - low) / (high - low) so that one learning rate fits every parameter
    (Adam's ``lr`` is a step in prior widths), on loss / loss(init) (L-BFGS's first step and tolerances assume
    an O(1) loss; a rollout loss is ~1e-4 m). Adam: ``steps`` evaluations, projected back into the prior
    after each update. L-BFGS (strong-Wolfe line search): at most ``steps`` evaluations, first trial step ``lr``
    prior widths (0.1: with 1.0 a kinked loss such as runout_height jumped to the bound and stopped there); the
    value is clamped into the prior, so the gradient vanishes outside it and the search stops at the bound. The
    estimate is the evaluated value with the lowest loss, as for Bayesian optimisation.
    """
    if optimizer not in OPTIMIZERS:
        raise ValueError(f"gradient.optimizer={optimizer!r}; allowed: {', '.join(OPTIMIZERS)}")
    lr = DEFAULT_LR[optimizer] if lr is None else float(lr)
    if not (lr > 0 and steps >= 1):
        raise ValueError(f"gradient.lr={lr} must be > 0 and gradient.steps={steps} >= 1")
    width = high - low
    start_value = 0.5 * (low + high) if init is None else float(init)
    if not low <= start_value <= high:
        raise ValueError(f"gradient.init={init} must lie inside the prior [{low}, {high}]")
    s = torch.tensor((start_value - low) / width, dtype=torch.float64, requires_grad=True)
    trace: list[dict[str, Any]] = []
    note = None
    bar = tqdm(total=steps, desc=f"gradient ({optimizer})", disable=not progress)

    scale: list[float] = []  # the first loss: the optimiser sees loss / loss(init)

    def evaluate() -> torch.Tensor:
        if len(trace) >= steps:  # L-BFGS checks max_eval only between line searches
            raise _BudgetSpent
        value = low + width * s.clamp(0.0, 1.0)
        loss = loss_fn(value)
        raw, at = float(loss.detach()), float(value.detach())
        if not math.isfinite(raw):
            raise FloatingPointError(f"non-finite loss {raw} at value {at:.6g}")
        if not scale:
            scale.append(raw if raw > 0 else 1.0)
        scaled = loss / scale[0]
        scaled.backward()
        grad = float(s.grad) * scale[0] / width if s.grad is not None else float("nan")
        trace.append({"evaluation": len(trace) + 1, "value": at, "loss": raw, "grad": grad})
        bar.update(1)
        bar.set_postfix(value=f"{at:.4g}", loss=f"{raw:.3g}")
        return scaled.detach()

    begin = time.perf_counter()
    try:
        if optimizer == "adam":
            opt = torch.optim.Adam([s], lr=lr)
            for k in range(steps):
                opt.zero_grad()
                evaluate()
                if k < steps - 1:
                    opt.step()
                    with torch.no_grad():
                        s.clamp_(0.0, 1.0)
        else:
            opt = torch.optim.LBFGS([s], lr=lr, max_iter=steps, max_eval=steps, line_search_fn="strong_wolfe",
                                    tolerance_grad=1e-12, tolerance_change=1e-12)  # fmt: skip

            def closure() -> torch.Tensor:
                opt.zero_grad()
                return evaluate()

            opt.step(closure)
    except _BudgetSpent:
        pass
    except FloatingPointError as err:
        note = f"stopped after {len(trace)} evaluations: {err}"
        log.warning("gradient inversion %s", note)
    finally:
        bar.close()
    wall = time.perf_counter() - begin
    if not trace:
        raise RuntimeError(f"gradient inversion produced no finite loss ({note})")
    best = min(trace, key=lambda t: t["loss"])
    at_bound = any(math.isclose(best["value"], bound, rel_tol=1e-9) for bound in (low, high))
    return {"estimate": best["value"], "loss": best["loss"], "evaluations": len(trace), "wall_time_s": wall,
            "optimizer": optimizer, "lr": lr, "init": start_value, "at_prior_bound": at_bound, "note": note,
            "trace": trace}  # fmt: skip


def landscape(problem: InverseProblem, low: float, high: float, points: int, progress: bool = False) -> dict:
    """Every objective on an even grid of the prior: what the optimisers are up against."""
    values = np.linspace(low, high, points).tolist() if points > 0 else []
    losses: dict[str, list[float]] = {name: [] for name in OBJECTIVES}
    for value in tqdm(values, desc="loss landscape", disable=not progress):
        for name, loss in problem.evaluate_all(value)["losses"].items():
            losses[name].append(loss)
    return {"values": values, "losses": losses}


def with_errors(result: dict[str, Any], true_value: float | None) -> dict[str, Any]:
    """Adds the absolute and relative error of ``result["estimate"]`` against the true value (if known)."""
    if true_value is None:
        return result | {"abs_error": None, "rel_error": None}
    err = abs(float(result["estimate"]) - float(true_value))
    return result | {"abs_error": err, "rel_error": err / abs(true_value) if true_value else None}


# -------------------------------------------------------------------------------------------- report


def _fmt(value: Any, spec: str = ".4g") -> str:
    return "–" if value is None else format(value, spec)


def report_markdown(report: Mapping[str, Any]) -> str:
    """The comparison table of ``inverse.md`` with the notes a reader needs to trust (or not) the numbers."""
    p, t = report["parameter"], report["target"]
    unit = p["unit"]
    if report.get("forward") == "mpm":
        mpm = report["mpm"]
        members = len(mpm["batch_members"])
        model = (f"- forward model: the MPM itself (the target's scene rebuilt from the dataset plan, simulated "
                 f"{'alone' if mpm['batch'] == 'solo' else f'in its generation batch of {members}'} on "
                 f"{report['device']}; no checkpoint)")  # fmt: skip
    else:
        model = f"- checkpoint: `{report['checkpoint']}` ({report['model']})"
    lines = [f"# Inverse problem: {p['material_key']} of `{t['name']}`", "", model,
             f"- target: `{t['name']}` from {t['source']}; true value {_fmt(t['true_value'])} {unit}"
             + (f"; measured with N(0, {t['noise_std']:g} m) noise" if t.get("noise_std") else ""),
             f"- objective: `{report['objective']}` at frame {t['final_frame']} ({t['horizon']} rollout steps)",
             f"- prior: [{p['prior'][0]:g}, {p['prior'][1]:g}] {unit}", "",
             f"| method | estimate ({unit}) | abs. error ({unit}) | rel. error | loss | evaluations | wall time (s) |",
             "|---|---:|---:|---:|---:|---:|---:|"]  # fmt: skip
    labels = {"bo": "Bayesian optimisation (GP)", "gradient": "gradient"}
    for method in METHODS:
        r = report.get(method)
        if r is None:
            continue
        label = labels[method] + (f" ({r['optimizer']}, lr {r['lr']:g})" if method == "gradient" else "")
        rel = None if r["rel_error"] is None else 100 * r["rel_error"]
        rollouts = r.get("rollouts", r["evaluations"])
        evals = f"{r['evaluations']}" + (f" ({rollouts} rollouts)" if rollouts != r["evaluations"] else "")
        lines.append(f"| {label} | {_fmt(r['estimate'])} | {_fmt(r['abs_error'])} | {_fmt(rel, '.2f')} % | "
                     f"{_fmt(r['loss'], '.6g')} | {evals} | {r['wall_time_s']:.1f} |")  # fmt: skip
    bo = report.get("bo") or {}
    if bo.get("per_seed"):
        lines += ["", f"Bayesian optimisation per seed ({bo['evaluations']} trials each; the estimate is the best "
                  f"point the GP chose, the initial design's best beside it):", "",
                  f"| seed | estimate ({unit}) | rel. error | loss | initial design's best ({unit}) |",
                  "|---:|---:|---:|---:|---:|"]  # fmt: skip
        for r in bo["per_seed"]:
            rel = None if r["rel_error"] is None else 100 * r["rel_error"]
            first = r.get("initial_best") or {}
            lines.append(f"| {r['seed']} | {_fmt(r['estimate'])}{'' if r['chosen_by'] == 'gp' else ' (random)'} | "
                         f"{_fmt(rel, '.2f')} % | {_fmt(r['loss'], '.6g')} | {_fmt(first.get('value'))} |")  # fmt: skip
        lines.append("")
    grid = report.get("landscape") or {}
    if grid.get("values"):
        losses = grid["losses"][report["objective"]]
        k = int(np.argmin(losses))
        err = None if t["true_value"] is None else abs(grid["values"][k] - t["true_value"])
        rel = None if err is None or not t["true_value"] else 100 * err / abs(t["true_value"])
        lines.append(f"| grid minimum ({len(losses)} points) | {_fmt(grid['values'][k])} | {_fmt(err)} | "
                     f"{_fmt(rel, '.2f')} % | {_fmt(losses[k], '.6g')} | {len(losses)} | – |")  # fmt: skip
    truth = report.get("at_truth")
    if truth is not None:
        loss = _fmt(truth[report["objective"]], ".6g")
        lines.append(f"| true value | {_fmt(t['true_value'])} | 0 | 0 % | {loss} | – | – |")
    if report.get("wall_time_s") is not None:
        lines += ["", f"Total wall time {report['wall_time_s']:.1f} s."]
    lines += ["", *[f"- {note}" for note in report.get("notes", [])]]
    return "\n".join(lines) + "\n"


def report_notes(report: Mapping[str, Any]) -> list[str]:
    """Plain-language warnings: an objective that prefers a wrong value, MPED, a stopped or clamped search."""
    notes = []
    objective, truth = report["objective"], report.get("at_truth")
    forward = "MPM" if report.get("forward") == "mpm" else "surrogate"
    if objective == "mped":
        notes.append("MPED (max over all pairs) measures how spread out the two clouds are together, not whether "
                     "they agree: identical clouds score their diameter, not 0. Read its estimates with the "
                     "landscape plot; max_paired_distance (the same max over particle i against its own target "
                     "i, 0 at agreement: a reading of the paper's formula whose optimum can be as small as its "
                     "reported 5.8e-5), mean_distance or chamfer are well-posed alternatives.")  # fmt: skip
    for method in METHODS:
        r = report.get(method)
        if r is None:
            continue
        if truth is not None and r["loss"] < truth[objective] and r["abs_error"]:
            notes.append(f"{method}: the loss at the estimate ({r['loss']:.6g}) is below the loss at the true value "
                         f"({truth[objective]:.6g}): the {forward} and this objective prefer a wrong value, so no "
                         f"optimiser can recover the truth from them.")  # fmt: skip
        if r.get("at_prior_bound"):
            notes.append(f"{method}: the estimate sits on the prior's bound (the search was clamped there).")
        if r.get("note"):
            notes.append(f"{method}: {r['note']}")
        if r.get("failed_evaluations"):
            notes.append(f"{method}: {r['failed_evaluations']} rollouts gave a non-finite loss (failed trials).")
    mpm = report.get("mpm")
    if mpm is not None and mpm.get("max_deviation_at_truth_m") is not None:
        dev = mpm["max_deviation_at_truth_m"]
        if dev == 0.0:
            notes.append("forward=mpm: at the true value the MPM reproduces the stored target frame exactly "
                         "(deterministic solver, the target's own scene and solver batch): the reference without "
                         "surrogate error.")  # fmt: skip
        else:
            why = ("another device or build than the generation's, or data made with mpm.scene_time_step=shared "
                   "simulated outside its generation batch (mpm_forward.batch=solo) or in batches of another size")
            notes.append(f"forward=mpm: at the true value the MPM ends up to {dev:.3g} m from the stored target frame "
                         f"({why}); that is the floor of this reference.")  # fmt: skip
    if truth is not None and not report["parameter"]["prior"][0] <= report["target"]["true_value"] <= \
            report["parameter"]["prior"][1]:  # fmt: skip
        notes.append("the true value lies outside the prior: no search inside it can reach it.")
    return notes


def _save(fig, path: Path) -> Path:
    with atomic_path(path, keep_suffix=True) as tmp:
        fig.savefig(tmp, dpi=120)
    return path


def _figure(figsize: tuple[float, float], ncols: int, nrows: int = 1):
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=figsize, layout="constrained")
    FigureCanvasAgg(fig)
    return fig, np.atleast_1d(fig.subplots(nrows, ncols)).ravel()


def plot_landscape(report: Mapping[str, Any], path: Path) -> Path:
    """Each objective against the parameter on the grid; the true value, estimates and evaluated points."""
    grid, unit, objective = report["landscape"], report["parameter"]["unit"], report["objective"]
    fig, axes = _figure((14, 7), 3, 2)
    for ax in axes[len(OBJECTIVES):]:
        ax.set_visible(False)
    true_value = report["target"]["true_value"]
    for ax, name in zip(axes, OBJECTIVES):
        ax.plot(grid["values"], grid["losses"][name], "o-", color="C7" if name != objective else "C0", ms=3)
        if true_value is not None:
            ax.axvline(true_value, color="k", ls="--", lw=1, label="true value")
        for k, method in enumerate(METHODS):
            r = report.get(method)
            if r is None:
                continue
            ax.axvline(r["estimate"], color=f"C{k + 1}", lw=1, label=f"{method} estimate")
            if name == objective:
                ax.scatter([t["value"] for t in r["trace"]], [t["loss"] for t in r["trace"]], s=14,
                           color=f"C{k + 1}", zorder=3)  # fmt: skip
        ax.set(xlabel=f"{report['parameter']['material_key']} ({unit})", ylabel=name,
               title=name + (" (optimised)" if name == objective else ""))  # fmt: skip
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    return _save(fig, path)


def plot_traces(report: Mapping[str, Any], path: Path) -> Path:
    """Parameter and loss per evaluation for each optimiser."""
    fig, (ax_v, ax_l) = _figure((10, 4), 2)
    for k, method in enumerate(METHODS):
        r = report.get(method)
        if r is None:
            continue
        ev = [t["evaluation"] for t in r["trace"]]
        ax_v.plot(ev, [t["value"] for t in r["trace"]], "o-", color=f"C{k + 1}", ms=3, label=method)
        ax_l.plot(ev, [t["loss"] for t in r["trace"]], "o-", color=f"C{k + 1}", ms=3, label=method)
    if report["target"]["true_value"] is not None:
        ax_v.axhline(report["target"]["true_value"], color="k", ls="--", lw=1, label="true value")
    ax_v.set(xlabel="evaluation", ylabel=f"{report['parameter']['material_key']} ({report['parameter']['unit']})")
    ax_l.set(xlabel="evaluation", ylabel=report["objective"])
    losses = [t["loss"] for m in METHODS if report.get(m) for t in report[m]["trace"]]
    if losses and min(losses) > 0 and max(losses) > 10 * min(losses):  # log only where it spreads the curve
        ax_l.set_yscale("log")
    for ax in (ax_v, ax_l):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    return _save(fig, path)


def plot_overlay(target: np.ndarray, finals: Mapping[str, np.ndarray], labels: Mapping[str, str], path: Path) -> Path:
    """The target's final frame (grey) against the rollout at each estimate."""
    fig, axes = _figure((5 * len(finals), 4.5), len(finals))
    for k, (ax, (method, final)) in enumerate(zip(axes, finals.items())):
        ax.scatter(target[:, 0], target[:, 1], s=4, color="0.6", label="target")
        ax.scatter(final[:, 0], final[:, 1], s=4, color=f"C{k + 1}", alpha=0.7, label=labels[method])
        ax.set(aspect="equal", xlabel="x (m)", ylabel="y (m)", title=labels[method])
        ax.legend(fontsize=7, loc="upper right")
    return _save(fig, path)


def write_outputs(report: dict[str, Any], target_final: np.ndarray, finals: Mapping[str, np.ndarray],
                  out: Path) -> dict[str, Path]:  # fmt: skip
    """``inverse.json``, ``inverse.md`` and the plots (landscape, traces, final-frame overlay) into ``out``."""
    out.mkdir(parents=True, exist_ok=True)
    paths = {"json": write_json(out / "inverse.json", report)}
    text = report_markdown(report)
    paths["md"] = atomic_write(out / "inverse.md", lambda tmp: tmp.write_text(text, encoding="utf-8"))
    if report.get("landscape", {}).get("values"):
        paths["landscape"] = plot_landscape(report, out / "landscape.png")
    paths["traces"] = plot_traces(report, out / "traces.png")
    unit = report["parameter"]["unit"]
    labels = {m: f"{m} estimate {report[m]['estimate']:.4g} {unit}" for m in finals if m in METHODS}
    labels |= {m: f"true value {report['target']['true_value']:.4g} {unit}" for m in finals if m == "truth"}
    paths["overlay"] = plot_overlay(target_final, finals, labels, out / "overlay.png")
    return paths

