"""The shared backbone LightningModule of every method: noisy one-step training, rollout validation, exponential
learning-rate decay. Each method (``matgns.lit.methods``) is a subclass that says what it trains and what it needs
(``build_net``, ``adaptation_hparams``, ``trained_parts``, ``run_summary``, ``sees_material``, ``material_input``,
``from_pretrained``, ``stages``, ``reads_ablation``, ``adds_modules``): config checks, loading and logging ask the
class, never the method's name."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any, ClassVar

import lightning as L
import numpy as np
import torch

from matgns.data.trajectory import KINEMATIC_TYPE
from matgns.metrics import MaskedMSE, RolloutMSE
from matgns.models.gns import GNS, GNSConfig, noisy_training_pair, random_walk_noise
from matgns.physics import EnergyError
from matgns.rollout import RolloutResult, rollout

# method name -> its LightningModule class (each class registers itself: ``matgns.lit.methods``).
METHODS: dict[str, type[GNSModule]] = {}


def method_class(method: str) -> type[GNSModule]:
    """The LightningModule class of ``model.method``."""
    if method not in METHODS:
        raise ValueError(f"model.method={method!r}; allowed: {', '.join(METHODS)}")
    return METHODS[method]


def build_network(config: GNSConfig, metadata: Mapping[str, Any], adaptation: Mapping[str, Any]) -> GNS:
    """The network of an adaptation method (``adaptation["method"]``), with its frozen parameters already frozen:
    that method's ``build_net``. Pretrained weights are loaded by the caller (``checkpoints.load_pretrained``),
    so a checkpoint of any method reloads without the pretraining run."""
    return method_class(str(adaptation.get("method", "pretrain"))).build_net(config, metadata, adaptation)


def checkpoint_score(out_of_box: torch.Tensor, rollout_mse: torch.Tensor) -> torch.Tensor:
    """The best checkpoint's rule (``val/checkpoint_score``, lower is better): the fewest validation rollouts that
    leave the box first, then the lowest rollout MSE. ``mse / (1 + mse)`` is below 1, so one more rollout kept
    inside outweighs any MSE. Why not the MSE alone: on the long run's 12 test columns the checkpoint with the
    lowest validation MSE (step 20,000) kept none inside the box, one with a higher MSE (16,500) all 12."""
    mse = rollout_mse.double()  # float64: at 8 rollouts out, float32 would blur MSEs 1e-6 apart
    return out_of_box.to(mse) + mse / (1.0 + mse)


def exponential_decay(step: int, lr: float, decay_steps: float, lr_min: float) -> float:
    """The reference schedule as a factor of ``lr``: lr * 0.1^(step / decay_steps), never below ``lr_min``."""
    return max(lr_min / lr, 0.1 ** (step / decay_steps))


def _graph_ids(sample: Mapping[str, torch.Tensor]) -> tuple[list[int], list[int]]:
    """(trajectory, frame) of each graph of a batch: what seeds its training noise and augmentation draws
    (-1 and the graph's index where the sample does not carry them)."""
    graphs = int(sample["ptr"].numel()) - 1
    trajectory = sample.get("trajectory", torch.full((graphs,), -1)).tolist()
    frame = sample.get("frame", torch.arange(graphs)).tolist()
    return trajectory, frame


def _uniform(entropy: Sequence[int]) -> float:
    """A uniform draw in [0, 1) from ``entropy`` alone: the same choice in a resumed run as in an uninterrupted
    one, with no random state to carry."""
    return float(np.random.SeedSequence(list(entropy)).generate_state(1, np.uint64)[0]) / 2.0**64


class GNSModule(L.LightningModule):
    """Trains a GNS on noisy one-step samples; validates with full rollouts of the validation trajectories.

    Everything needed to rebuild the network (sizes, dataset statistics and bounds, material normalisation, the
    method) is in the hyperparameters, so ``load_from_checkpoint(path)`` needs nothing else; the checkpoint also
    records the method (``METHOD_KEY``) so ``checkpoints.load_module`` picks its class. ``GNSModule`` itself builds
    the network of ``adaptation["method"]`` (older code and checkpoints); a method's subclass builds its own.
    """

    METHOD_KEY: ClassVar[str] = "matgns_method"
    method: ClassVar[str | None] = None  # the ``model.method`` a subclass implements (registered in METHODS)
    sees_material: ClassVar[bool] = False  # trains with the data preset's material_keys (kappa or a node input)
    material_input: ClassVar[bool] = False  # the material is appended to every node's input (material_dim)
    from_pretrained: ClassVar[bool] = False  # starts from model.pretrained (finetune, film)
    stages: ClassVar[int] = 1  # training stages of one run (the baseline: 2; it resumes as a whole run)
    order: ClassVar[int] = 100  # where the method is listed (``allowed: ...`` messages)
    title: ClassVar[str] = "a GNS"  # what a run trains, in words (the first line of its log)
    reads_ablation: ClassVar[bool] = False  # ``ablation.*`` chooses what it trains (other methods refuse it)
    adds_modules: ClassVar[bool] = False  # its checkpoints hold more than a GNS (FiLM's conditioner): as a pretrained
    # model they load only into the same method with the same ``trained_parts``

    def __init_subclass__(cls, **kwargs):
        super().__init_subclass__(**kwargs)
        if "method" in cls.__dict__ and cls.method is not None:
            METHODS[cls.method] = cls
            ranked = sorted(METHODS.items(), key=lambda item: item[1].order)
            METHODS.clear()
            METHODS.update(ranked)

    # ------------------------------------------------------------------ what a method trains and needs
    @classmethod
    def build_net(cls, config: GNSConfig, metadata: Mapping[str, Any], adaptation: Mapping[str, Any]) -> GNS:
        """This method's network, its frozen parameters frozen (default: a plain GNS, all trainable)."""
        return GNS(config, metadata)

    @classmethod
    def adaptation_hparams(cls, ablation: Mapping[str, Any], model: Mapping[str, Any],
                           material_keys: Sequence[str]) -> dict[str, Any]:  # fmt: skip
        """The ``adaptation`` hyperparameters of a run (what is trained) from the config's ``ablation``, ``model``
        and ``material_keys`` (plain containers)."""
        return {"method": cls.method}

    @classmethod
    def trained_parts(cls, adaptation: Mapping[str, Any], num_blocks: int) -> dict[str, Any]:
        """What a run trains as a flat dict of comparable plain values, from its ``adaptation`` hyperparameters (a
        config's or a checkpoint's): starting from or resuming a checkpoint compares them key by key. A bad
        setting raises ValueError naming it (``ablation.layers=...``, ``film.blocks=...``)."""
        return {"method": cls.method}

    @classmethod
    def run_summary(cls, model: Mapping[str, Any], ablation: Mapping[str, Any]) -> str:
        """What a run trains beyond its ``title``, from the config's ``model`` and ``ablation`` (plain containers):
        the end of its first log line; '' when the title says it all."""
        return ""

    @classmethod
    def training_keys(cls, material_keys: Sequence[str]) -> list[str]:
        """The material keys this method trains with (none for the methods that do not see the material)."""
        return list(material_keys) if cls.sees_material else []

    @classmethod
    def material_dim(cls, material_keys: Sequence[str]) -> int:
        """``GNSConfig.material_dim``: the node-input width of the material."""
        return len(material_keys) if cls.material_input else 0

    def __init__(
        self,
        model: Mapping[str, Any],
        metadata: Mapping[str, Any],
        optimizer: Mapping[str, Any] | None = None,
        validation: Mapping[str, Any] | None = None,
        material: Mapping[str, Any] | None = None,
        adaptation: Mapping[str, Any] | None = None,
        seed: int = 0,
        pushforward: Mapping[str, Any] | None = None,
        mirror: float = 0.0,
    ):
        super().__init__()
        self.save_hyperparameters()
        adaptation = dict(adaptation or {"method": type(self).method or "pretrain"})
        own = type(self).method
        if own is not None and adaptation.get("method", "pretrain") != own:
            raise ValueError(f"{type(self).__name__} trains model.method={own}, not {adaptation.get('method')!r}")
        self.hparams["adaptation"] = adaptation
        self.gns = build_network(GNSConfig.from_dict(model), metadata, adaptation)
        self.opt = {"lr": 1e-4, "decay_steps": 5e6, "lr_min": 1e-6} | dict(optimizer or {})
        self.val = {"rollout_steps": 100, "one_step_frames": 16} | dict(validation or {})
        self.val_acc_mse = MaskedMSE()
        self.val_pos_mse = MaskedMSE()
        self.val_rollout = RolloutMSE(max_steps=max(1, int(self.val["rollout_steps"])))
        self.val_energy = EnergyError()
        self.last_rollout: dict[str, torch.Tensor] | None = None
        self.rollout_failures: list[dict] = []
        self.rollouts_out_of_box = 0
        self.noise_seed = int(seed)
        self.pushforward = {"probability": 0.0, "steps": 1} | dict(pushforward or {})
        if not 0.0 <= float(mirror) <= 1.0:
            raise ValueError(f"mirror={mirror!r}: the share of training samples reflected must be in [0, 1]")
        self.mirror = float(mirror)

    def on_save_checkpoint(self, checkpoint: dict[str, Any]) -> None:
        checkpoint[self.METHOD_KEY] = str(self.hparams["adaptation"].get("method", "pretrain"))

    # ------------------------------------------------------------------ training
    def forward(self, position_seq, particle_type, batch, material=None):
        return self.gns(position_seq, particle_type, batch, material)

    def sample_noise(self, sample: Mapping[str, torch.Tensor], step: int) -> torch.Tensor:
        """Training noise of each sample from its own generator, seeded by (seed, step, trajectory, frame).

        No random state to carry: a resumed run draws the same noise as an uninterrupted one, and a sample gets
        the same noise whichever DDP rank or batch it lands in. Drawn on the CPU (a few thousand numbers per
        sample) and moved, so CPU and GPU runs share it.
        """
        seq, types, ptr = sample["position_seq"], sample["particle_type"], sample["ptr"].tolist()
        trajectory, frame = _graph_ids(sample)
        parts = []
        for g in range(len(ptr) - 1):
            entropy = [self.noise_seed, int(step), int(trajectory[g]) + 1, int(frame[g])]
            seed = int(np.random.SeedSequence(entropy).generate_state(1, np.uint64)[0] >> 1)
            rows = slice(ptr[g], ptr[g + 1])
            parts.append(random_walk_noise(seq[rows].cpu(), types[rows].cpu(), self.gns.config.noise_std,
                                           torch.Generator().manual_seed(seed)))  # fmt: skip
        return torch.cat(parts).to(device=seq.device, dtype=seq.dtype)

    def mirrored(self, sample: Mapping[str, torch.Tensor], step: int | None) -> Mapping[str, torch.Tensor]:
        """Mirror augmentation: each graph of the batch is reflected about the box's vertical mid-plane
        (x -> x_lo + x_hi - x) with probability ``mirror``, a draw from (seed, step, trajectory, frame), so a
        resumed run makes the same choices. A granular flow in a box under vertical gravity, of an isotropic
        material, is symmetric under that reflection: the mirrored sample is as true as the simulated one, and
        the training sees twice the scenes for the same simulations."""
        if self.mirror <= 0.0 or step is None:
            return sample
        ptr = sample["ptr"].tolist()
        trajectory, frame = _graph_ids(sample)
        flip = torch.zeros(ptr[-1], dtype=torch.bool)
        for g in range(len(ptr) - 1):
            entropy = [self.noise_seed, int(step), int(trajectory[g]) + 1, int(frame[g]), 0x4D]
            flip[ptr[g] : ptr[g + 1]] = _uniform(entropy) < self.mirror
        if not bool(flip.any()):
            return sample
        flip = flip.to(sample["position_seq"].device)
        lo, hi = self.gns.bounds[0]
        out = dict(sample)
        for key in ("position_seq", "target_position", "lead_in"):
            if key in sample:
                value = sample[key].clone()
                value[flip, ..., 0] = (lo + hi).to(value.dtype) - value[flip, ..., 0]
                out[key] = value
        return out

    def pushes_forward(self, step: int | None) -> bool:
        """Whether training step ``step`` is a push-forward step: a draw from (seed, step), so a resumed run
        makes the same choices; ``pushforward.probability`` of the steps on average."""
        p = float(self.pushforward["probability"])
        if p <= 0.0 or step is None:
            return False
        return _uniform([self.noise_seed, int(step), 0x9F]) < p

    @torch.no_grad()
    def push_forward(self, sample: Mapping[str, torch.Tensor], noise: torch.Tensor | None) -> torch.Tensor:
        """The input window [N, 6, D] of the target frame as the model itself would have it: rolled ``k`` steps
        (without gradient) from the (noisy) ground truth k frames earlier; kinematic particles follow the truth.
        Training on it teaches the model to correct the error its own rollout makes (Brandstetter, Worrall and
        Welling 2022, "Message passing neural PDE solvers": the push-forward trick)."""
        lead, seq, types = sample["lead_in"], sample["position_seq"], sample["particle_type"]
        k = lead.shape[1]
        frames = torch.cat([lead, seq], dim=1)  # t-6-k .. t-1
        window = frames[:, :-k] + (0.0 if noise is None else noise)
        kinematic = (types == KINEMATIC_TYPE)[:, None]
        for j in range(k):
            nxt = self.gns.predict_positions(window, types, sample["batch"], sample.get("material")).float()
            nxt = torch.where(kinematic, frames[:, seq.shape[1] + j], nxt)
            window = torch.cat([window[:, 1:], nxt[:, None]], dim=1)
        return window

    def one_step_loss(self, sample: Mapping[str, torch.Tensor], step: int | None = None) -> torch.Tensor:
        """MSE of the normalised acceleration over non-kinematic particles, on noisy inputs (the noise of
        ``sample_noise`` for ``step``; from the global generator if no step is given). On a push-forward step
        (``pushes_forward``) the inputs are the model's own ``push_forward`` window instead. With ``mirror``
        some samples are first reflected (``mirrored``)."""
        sample = self.mirrored(sample, step)
        types = sample["particle_type"]
        noise = None if step is None else self.sample_noise(sample, step)
        if "lead_in" in sample and self.pushes_forward(step):
            window = self.push_forward(sample, noise)
            noisy, target = window, self.gns.target_acceleration(window, sample["target_position"])
        else:
            noisy, target = noisy_training_pair(self.gns, sample["position_seq"], sample["target_position"], types,
                                                noise=noise)  # fmt: skip
        pred = self.gns(noisy, types, sample["batch"], sample.get("material"))
        squared = ((pred - target) ** 2)[types != KINEMATIC_TYPE]
        world = int(self._trainer.world_size) if self._trainer is not None else 1
        if world > 1:  # the mean over the global batch: DDP averages gradients, ranks hold different particle counts
            total = self.all_gather(torch.tensor(float(squared.numel()), device=squared.device)).sum()
            return squared.sum() * world / total
        return squared.mean()

    def training_step(self, sample: Mapping[str, torch.Tensor], batch_idx: int) -> torch.Tensor:
        loss = self.one_step_loss(sample, step=self.global_step)
        self.log("train/loss", loss, prog_bar=True, batch_size=int(sample["ptr"].numel() - 1), sync_dist=True)
        return loss

    def configure_optimizers(self):
        lr = float(self.opt["lr"])
        # fused: one kernel for all parameters (on 2 CPU cores 2 ms a step instead of 9 ms for the cpu-scale model)
        optimizer = torch.optim.Adam([p for p in self.parameters() if p.requires_grad], lr=lr, fused=True)
        decay, floor = float(self.opt["decay_steps"]), float(self.opt["lr_min"])
        schedule = torch.optim.lr_scheduler.LambdaLR(optimizer, lambda step: exponential_decay(step, lr, decay, floor))
        return {"optimizer": optimizer, "lr_scheduler": {"scheduler": schedule, "interval": "step"}}

    # ------------------------------------------------------------------ validation
    def validation_step(self, trajectories: Mapping[str, torch.Tensor], batch_idx: int) -> None:
        positions = trajectories["positions"]  # [T, N, D], graphs concatenated along N
        types, graph, material = trajectories["particle_type"], trajectories["batch"], trajectories.get("material")
        length = self.gns.config.input_sequence_length
        mask = types != KINEMATIC_TYPE
        # One-step errors (teacher forcing) on evenly spaced frames.
        frames = torch.linspace(length, positions.shape[0] - 1, int(self.val["one_step_frames"])).long().unique()
        for t in frames.tolist():
            seq = positions[t - length : t].transpose(0, 1)
            pred = self.gns(seq, types, graph, material)
            self.val_acc_mse.update(pred, self.gns.target_acceleration(seq, positions[t]), mask)
            self.val_pos_mse.update(self.gns.next_positions(seq, pred), positions[t], mask)
        steps = min(int(self.val["rollout_steps"]), positions.shape[0] - length)
        result: RolloutResult = rollout(self.gns, positions, types, graph, material, num_steps=steps)
        if result.failure is not None:
            self.rollout_failures.append(result.failure | {"batch_idx": batch_idx})
        # val/rollout_mse over the whole horizon: a stopped rollout held frozen (RolloutResult.held_to), so that a
        # model whose rollouts fail early cannot look better than one that tracks them (the best checkpoint, sweeps)
        self.val_rollout.update(result.held_to(length + steps), positions, length, mask)
        self.rollouts_out_of_box += int(result.graphs_out_of_box(self.gns.bounds, types, graph, length).sum())
        truth = positions[: result.num_frames]
        for g in torch.unique(graph).tolist():  # per trajectory: normalised by its own initial potential energy
            rows = graph == g
            self.val_energy.update(result.positions[:, rows], truth[:, rows], float(self.hparams["metadata"]["dt"]),
                                   mask[rows])  # fmt: skip
        if batch_idx == 0:
            self.last_rollout = {"predicted": result.positions.detach().cpu(), "truth": positions.detach().cpu(),
                                 "batch": graph.detach().cpu(), "particle_type": types.detach().cpu()}  # fmt: skip

    def on_validation_epoch_end(self) -> None:
        self.log("val/one_step_acc_mse", self.val_acc_mse.compute())
        self.log("val/one_step_pos_mse", self.val_pos_mse.compute())
        rollout_mse = self.val_rollout.compute()
        for key, value in rollout_mse.items():
            self.log(f"val/rollout_mse_{key}" if key != "mean" else "val/rollout_mse", value, prog_bar=key == "mean")
        self.log("val/rollout_failures", float(len(self.rollout_failures)), sync_dist=True, reduce_fx="sum")
        out_of_box = self.all_gather(torch.tensor(float(self.rollouts_out_of_box), device=self.device)).sum()
        self.log("val/rollout_out_of_box", out_of_box)
        self.log("val/checkpoint_score", checkpoint_score(out_of_box, rollout_mse["mean"]))
        self.rollouts_out_of_box = 0
        for key, value in self.val_energy.compute().items():
            self.log(f"val/energy_error_{key}", value)
        self.val_energy.reset()
        self.val_acc_mse.reset()
        self.val_pos_mse.reset()
        self.val_rollout.reset()
        self.rollout_failures = []
