"""FiLM identity at initialisation, per-graph kappa, frozen parameters, layer-restricted fine-tuning."""

from __future__ import annotations

import pytest
import torch

from matgns.data.trajectory import SAND_TYPE
from matgns.models.adaptation import count_trainable, restrict_training, trainable_block_ids
from matgns.models.film import FiLMConfig, FiLMGNS
from matgns.models.gns import GNS, GNSConfig

META = {"dim": 2, "bounds": [[0.0, 1.0], [0.0, 1.0]], "vel_mean": [0.0, 0.0], "vel_std": [3e-4, 3e-4],
        "acc_mean": [0.0, 0.0], "acc_std": [2e-5, 2e-5]}  # fmt: skip
CONFIG = GNSConfig(latent_dim=32, hidden_dim=32, num_message_passing=4, connectivity_radius=0.05)


def scene(n: int, seed: int):
    g = torch.Generator().manual_seed(seed)
    last = torch.rand(n, 2, generator=g) * 0.3 + 0.2
    seq = torch.stack([last - (5 - k) * 1e-3 * torch.randn(n, 2, generator=g) for k in range(6)], dim=1)
    return seq, torch.full((n,), SAND_TYPE)


def pretrained() -> GNS:
    torch.manual_seed(0)
    return GNS(CONFIG, META)


def film_from(base: GNS, blocks: int = 2) -> FiLMGNS:
    model = FiLMGNS(CONFIG, META, FiLMConfig(blocks=blocks, kappa_dim=1, cond_hidden=16, film_hidden=16))
    missing, unexpected = model.load_state_dict(base.state_dict(), strict=False)
    assert not unexpected and all(k.startswith("film.") for k in missing)
    return model


def test_untrained_film_reproduces_the_pretrained_model_exactly():
    base = pretrained().eval()
    film = film_from(base).eval()
    seq, types = scene(50, 1)
    batch = torch.zeros(50, dtype=torch.long)
    with torch.no_grad():
        assert torch.equal(film(seq, types, batch, torch.tensor([[0.7]])), base(seq, types, batch))


def trained_film(steps: int = 5) -> FiLMGNS:
    film = film_from(pretrained())
    film.freeze_backbone()
    opt = torch.optim.Adam([p for p in film.parameters() if p.requires_grad], lr=1e-2)
    seq, types = scene(40, 2)
    batch = torch.zeros(40, dtype=torch.long)
    for _ in range(steps):
        opt.zero_grad()
        (film(seq, types, batch, torch.tensor([[0.3]])) ** 2).mean().backward()
        opt.step()
    return film


def test_film_trains_only_the_conditioner_and_changes_predictions():
    base = pretrained()
    film = trained_film()
    for name, p in film.named_parameters():
        if not name.startswith("film."):
            assert torch.equal(p, base.state_dict()[name]), f"{name} changed although frozen"
    cond = sum(p.numel() for p in film.film.parameters())
    assert count_trainable(film) == cond
    # MLP_cond 1 -> 16 -> 32 and MLP_FiLM 32 -> 16 -> 64: the conditioner's size from its widths.
    assert cond == (1 * 16 + 16 + 16 * 32 + 32) + (32 * 16 + 16 + 16 * 64 + 64)
    seq, types = scene(30, 3)
    batch = torch.zeros(30, dtype=torch.long)
    with torch.no_grad():
        assert not torch.allclose(film.eval()(seq, types, batch, torch.tensor([[0.3]])), base.eval()(seq, types, batch))


def test_kappa_is_per_graph_so_a_batch_can_mix_materials():
    film = trained_film().eval()
    (sa, ta), (sb, tb) = scene(30, 4), scene(45, 5)
    ka, kb = torch.tensor([[0.2]]), torch.tensor([[0.9]])
    with torch.no_grad():
        alone_a = film(sa, ta, torch.zeros(30, dtype=torch.long), ka)
        alone_b = film(sb + 2.0, tb, torch.zeros(45, dtype=torch.long), kb)  # far apart: no shared edges
        batch = torch.cat([torch.zeros(30, dtype=torch.long), torch.ones(45, dtype=torch.long)])
        mixed = film(torch.cat([sa, sb + 2.0]), torch.cat([ta, tb]), batch, torch.cat([ka, kb]))
    torch.testing.assert_close(mixed, torch.cat([alone_a, alone_b]), atol=1e-5, rtol=1e-5)


def test_film_config_errors_name_the_key():
    with pytest.raises(ValueError, match="film.blocks=5"):
        FiLMGNS(CONFIG, META, FiLMConfig(blocks=5))
    with pytest.raises(ValueError, match="kappa"):
        film_from(pretrained())(*scene(5, 0), torch.zeros(5, dtype=torch.long), None)


@pytest.mark.parametrize("layers, blocks, expected", [(1, None, [0]), (3, None, [0, 1, 2]), (None, [3, 0], [0, 3])])
def test_layer_restricted_fine_tuning_trains_exactly_the_chosen_blocks(layers, blocks, expected):
    model = pretrained()
    ids = trainable_block_ids(CONFIG.num_message_passing, layers, blocks)
    assert ids == expected
    n = restrict_training(model, ids)
    per_block = sum(p.numel() for p in model.processor[0].parameters())
    assert n == per_block * len(ids)
    before = {k: v.clone() for k, v in model.state_dict().items()}
    opt = torch.optim.Adam([p for p in model.parameters() if p.requires_grad], lr=1e-2)
    seq, types = scene(40, 6)
    for _ in range(3):
        opt.zero_grad()
        (model(seq, types, torch.zeros(40, dtype=torch.long)) ** 2).mean().backward()
        opt.step()
    for name, value in model.state_dict().items():
        in_trained = any(name.startswith(f"processor.{k}.") for k in ids)
        assert torch.equal(value, before[name]) != in_trained, name


def test_ablation_errors():
    with pytest.raises(ValueError, match="ablation.layers=11"):
        trainable_block_ids(10, layers=11)
    with pytest.raises(ValueError, match="ablation.blocks"):
        trainable_block_ids(10, blocks=[10])
    with pytest.raises(ValueError, match="exactly one"):
        trainable_block_ids(10)
