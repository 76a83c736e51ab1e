"""Lightning wrapper of the GNS: noisy one-step training, rollout validation, exponential learning-rate decay."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import lightning as L
import numpy as np
import torch

from matgns.data.trajectory import KINEMATIC_TYPE
from matgns.metrics import MaskedMSE, RolloutMSE
from matgns.models.adaptation import restrict_training, trainable_block_ids
from matgns.models.film import FiLMConfig, FiLMGNS
from matgns.models.gns import GNS, GNSConfig, noisy_training_pair, random_walk_noise
from matgns.physics import EnergyError
from matgns.rollout import RolloutResult, rollout

METHODS = ("pretrain", "finetune", "film", "baseline")


def build_network(config: GNSConfig, metadata: Mapping[str, Any], adaptation: Mapping[str, Any]) -> GNS:
    """The network of an adaptation method, with its frozen parameters already frozen.

    ``pretrain`` / ``baseline``: a plain GNS, all trainable (the baseline's material is a node input,
    ``config.material_dim``). ``finetune``: a GNS training only the blocks chosen by
    ``ablation`` (``layers`` = first N, or ``blocks`` = a list; encoder / decoder if asked). ``film``: a FiLM GNS
    training only its conditioner. Pretrained weights are loaded by the caller (``load_pretrained``), so a
    checkpoint of any method reloads without the pretraining run.
    """
    method = adaptation.get("method", "pretrain")
    if method not in METHODS:
        raise ValueError(f"model.method={method!r}; allowed: {', '.join(METHODS)}")
    if method == "film":
        film = FiLMConfig(**dict(adaptation.get("film") or {}))
        net = FiLMGNS(config, metadata, film)
        net.freeze_backbone()
        return net
    net = GNS(config, metadata)
    if method == "finetune":
        ablation = dict(adaptation.get("ablation") or {})
        ids = trainable_block_ids(config.num_message_passing, ablation.get("layers"), ablation.get("blocks"))
        restrict_training(net, ids, bool(ablation.get("encoder", False)), bool(ablation.get("decoder", False)))
    return net


def exponential_decay(step: int, lr: float, decay_steps: float, lr_min: float) -> float:
    """The reference schedule as a factor of ``lr``: lr * 0.1^(step / decay_steps), never below ``lr_min``."""
    return max(lr_min / lr, 0.1 ** (step / decay_steps))


class GNSModule(L.LightningModule):
    """Pretrains a GNS on one-step samples; validates with full rollouts of the validation trajectories.

    Everything needed to rebuild the network (sizes, dataset statistics and bounds, material normalisation)
    is in the hyperparameters, so ``GNSModule.load_from_checkpoint(path)`` needs nothing else.
    """

    def __init__(
        self,
        model: Mapping[str, Any],
        metadata: Mapping[str, Any],
        optimizer: Mapping[str, Any] | None = None,
        validation: Mapping[str, Any] | None = None,
        material: Mapping[str, Any] | None = None,
        adaptation: Mapping[str, Any] | None = None,
        seed: int = 0,
    ):
        super().__init__()
        self.save_hyperparameters()
        self.gns = build_network(GNSConfig.from_dict(model), metadata, adaptation or {"method": "pretrain"})
        self.opt = {"lr": 1e-4, "decay_steps": 5e6, "lr_min": 1e-6} | dict(optimizer or {})
        self.val = {"rollout_steps": 100, "one_step_frames": 16} | dict(validation or {})
        self.val_acc_mse = MaskedMSE()
        self.val_pos_mse = MaskedMSE()
        self.val_rollout = RolloutMSE(max_steps=max(1, int(self.val["rollout_steps"])))
        self.val_energy = EnergyError()
        self.last_rollout: dict[str, torch.Tensor] | None = None
        self.rollout_failures: list[dict] = []
        self.noise_seed = int(seed)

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
        graphs = len(ptr) - 1
        trajectory = sample.get("trajectory", torch.full((graphs,), -1)).tolist()
        frame = sample.get("frame", torch.arange(graphs)).tolist()
        parts = []
        for g in range(graphs):
            entropy = [self.noise_seed, int(step), int(trajectory[g]) + 1, int(frame[g])]
            seed = int(np.random.SeedSequence(entropy).generate_state(1, np.uint64)[0] >> 1)
            rows = slice(ptr[g], ptr[g + 1])
            parts.append(random_walk_noise(seq[rows].cpu(), types[rows].cpu(), self.gns.config.noise_std,
                                           torch.Generator().manual_seed(seed)))  # fmt: skip
        return torch.cat(parts).to(device=seq.device, dtype=seq.dtype)

    def one_step_loss(self, sample: Mapping[str, torch.Tensor], step: int | None = None) -> torch.Tensor:
        """MSE of the normalised acceleration over non-kinematic particles, on noisy inputs (the noise of
        ``sample_noise`` for ``step``; from the global generator if no step is given)."""
        types = sample["particle_type"]
        noise = None if step is None else self.sample_noise(sample, step)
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
        optimizer = torch.optim.Adam([p for p in self.parameters() if p.requires_grad], lr=lr)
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
        self.val_rollout.update(result.positions, positions, length, mask)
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
        for key, value in self.val_rollout.compute().items():
            self.log(f"val/rollout_mse_{key}" if key != "mean" else "val/rollout_mse", value, prog_bar=key == "mean")
        self.log("val/rollout_failures", float(len(self.rollout_failures)), sync_dist=True, reduce_fx="sum")
        for key, value in self.val_energy.compute().items():
            self.log(f"val/energy_error_{key}", value)
        self.val_energy.reset()
        self.val_acc_mse.reset()
        self.val_pos_mse.reset()
        self.val_rollout.reset()
        self.rollout_failures = []
