"""Writes ``pre_factorisation.pt``: tiny GNS and FiLM checkpoints with their predictions and gradients, as the
model code computed them *before* the factorised / fused interaction block (commit ac5ac18, float32, 1 thread).

``tests/models/test_fused_block.py`` loads the checkpoints with today's code and asserts the same predictions and
gradients. Rerunning this script with today's code would only compare the code with itself: it is kept to say
how the file was made, not to be rerun.
"""

from __future__ import annotations

from pathlib import Path

import lightning
import torch

from matgns.lit import GNSModule

METADATA = {
    "dim": 2,
    "bounds": [[0.0, 1.0], [0.0, 0.5]],
    "vel_mean": [1e-5, -2e-5],
    "vel_std": [3e-4, 4e-4],
    "acc_mean": [0.0, -6e-5],
    "acc_std": [2e-5, 3e-5],
}
MODEL = {"latent_dim": 16, "hidden_dim": 16, "num_message_passing": 3, "connectivity_radius": 0.06,
         "noise_std": 1e-4}  # fmt: skip


def inputs(seed: int = 0) -> dict[str, torch.Tensor]:
    """Two graphs (40 and 33 particles) of 6 frames with drifting positions and one kinematic particle."""
    g = torch.Generator().manual_seed(seed)
    counts = (40, 33)
    pos = torch.rand((sum(counts), 2), generator=g) * torch.tensor([0.4, 0.3]) + 0.05
    vel = torch.randn((sum(counts), 2), generator=g) * 3e-4
    seq = torch.stack([pos + k * vel + 1e-5 * k * k for k in range(6)], 1)
    types = torch.full((sum(counts),), 6)
    types[0] = 3
    batch = torch.repeat_interleave(torch.arange(2), torch.tensor(counts))
    return {"position_seq": seq, "particle_type": types, "batch": batch, "material": torch.tensor([[0.3], [0.7]])}


def record(adaptation: dict, seed: int) -> dict:
    torch.manual_seed(seed)
    module = GNSModule(model=MODEL, metadata=METADATA, adaptation=adaptation)
    if adaptation["method"] == "film":  # move the conditioner off its identity init so FiLM is exercised
        with torch.no_grad():
            for p in module.gns.film.parameters():
                p.add_(0.1 * torch.randn_like(p))
    for p in module.parameters():
        p.requires_grad_(True)
    x = inputs(seed)
    material = x["material"] if adaptation["method"] == "film" else None
    out = module.gns(x["position_seq"], x["particle_type"], x["batch"], material)
    (out**2).sum().backward()
    checkpoint = {"state_dict": module.state_dict(), "hyper_parameters": dict(module.hparams),
                  "pytorch-lightning_version": lightning.__version__}  # fmt: skip
    grads = {k: p.grad.clone() for k, p in module.named_parameters()}
    return {"checkpoint": checkpoint, "inputs": x, "prediction": out.detach(), "gradients": grads}


def main() -> None:
    torch.set_num_threads(1)
    golden = {"gns": record({"method": "pretrain"}, 0), "film": record({"method": "film", "film": {"blocks": 2}}, 1)}
    torch.save(golden, Path(__file__).with_name("pre_factorisation.pt"))


if __name__ == "__main__":
    main()
