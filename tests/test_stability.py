"""Numerics at the extremes (issue 6, section 3): long rollouts past the data, divergence caught at its step and
kind, FiLM far outside its source range, bfloat16 autocast against float32, and bf16-mixed training.

One tiny model is trained for a few steps (``tests/tiny.py``) and reused; the measured numbers of the cpu-scale
checkpoints come from ``benchmarks/long_rollout.py``.
"""

from __future__ import annotations

import copy
import csv
import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest
import torch
from tiny import compose_train as tiny_compose
from tiny import tiny

from matgns.data.samples import TrajectoryDataset, fit_material_normalization, material_features
from matgns.data.trajectory import KINEMATIC_TYPE, SAND_TYPE
from matgns.lit import GNSModule, build_network
from matgns.models.gns import GNS, GNSConfig
from matgns.rollout import LEFT_DOMAIN, NON_FINITE, RUNAWAY, rollout
from matgns.tasks.train import run_train

ROOT = Path(__file__).resolve().parents[1]
TINY = [*tiny(logger="csv"), "trainer.log_every_n_steps=1"]


def compose_train(tmp: Path, name: str, *overrides: str):
    return tiny_compose(tmp, TINY, *overrides, run=name)


@pytest.fixture(scope="module")
def trained(tmp_path_factory):
    """A tiny GNS trained 6 steps on the smoke data (float32), and the folders of the run."""
    tmp = tmp_path_factory.mktemp("stability")
    result = run_train(compose_train(tmp, "fp32"))
    model = GNSModule.load_from_checkpoint(result["last_checkpoint"], map_location="cpu").gns.eval()
    return {"tmp": tmp, "result": result, "model": model, "data": tmp / "data" / "smoke_cpu"}


@pytest.fixture(scope="module")
def valid(trained):
    item = TrajectoryDataset(trained["data"] / "valid.h5")[0]
    n = item["positions"].shape[1]
    return item["positions"], item["particle_type"], torch.zeros(n, dtype=torch.long)


def violations(frames: torch.Tensor, model: GNS, types: torch.Tensor,
               margin: float | None = None) -> tuple[int | None, str | None]:  # fmt: skip
    """The first step at which ``frames`` (an unchecked rollout) breaks the default limits, computed here from
    the frames alone: out of the bounds by more than ``margin`` (default R), or a non-kinematic jump of more than
    2 R in one frame."""
    length, radius = model.config.input_sequence_length, model.config.connectivity_radius
    margin = radius if margin is None else margin
    lower, upper = model.bounds[:, 0] - margin, model.bounds[:, 1] + margin
    for k in range(length, frames.shape[0]):
        x = frames[k].double()
        if not bool(torch.isfinite(x).all()):
            return k - length + 1, NON_FINITE
        if bool(((x < lower) | (x > upper)).any()):
            return k - length + 1, LEFT_DOMAIN
        jump = (x - frames[k - 1].double()).norm(dim=1)[types != KINEMATIC_TYPE]
        if bool((jump > 2 * radius).any()):
            return k - length + 1, RUNAWAY
    return None, None


def expected_failure(model: GNS, positions, types, batch, steps: int, material=None) -> tuple[int | None, str | None]:
    """(step, kind) at which the default checks must stop a rollout, from the same rollout with the checks off."""
    free = rollout(model, positions, types, batch, material, num_steps=steps, escape_margin=math.inf,
                   max_displacement=math.inf)  # fmt: skip
    step, kind = violations(free.positions, model, types)
    if step is None and free.failure is not None:  # inf / NaN came before any finite violation
        assert free.failure["reason"] == NON_FINITE
        return free.failure["step"], NON_FINITE
    return step, kind


# ------------------------------------------------------------------------------------------ long rollouts
def test_trained_model_rolls_out_three_times_its_data_length(trained, valid):
    """3 x the training sequence length, past the ground truth. With the checks off, the model drives every
    particle for all 60 steps and every frame is finite (it drifts; it does not blow up). With the checks on, the
    rollout stops exactly where an independent check of those unchecked frames finds the first violation, and
    only after it has run past the data (measured on this 6-step model: it leaves the box at step 55). Up to the
    data's end it equals the ordinary rollout."""
    model = trained["model"]
    positions, types, batch = valid
    length = model.config.input_sequence_length
    sequence_length = positions.shape[0] - 1  # the smoke data: 20 frames after the initial one
    steps = 3 * sequence_length
    free = rollout(model, positions, types, batch, num_steps=steps, escape_margin=math.inf, max_displacement=math.inf)
    assert free.failure is None and free.num_frames == length + steps and torch.isfinite(free.positions).all()
    out = rollout(model, positions, types, batch, num_steps=steps)
    assert torch.isfinite(out.positions).all()
    assert torch.equal(out.positions, free.positions[: out.num_frames])  # the checks only stop; they change nothing
    step, kind = violations(free.positions, model, types)
    if step is None:
        assert out.failure is None and out.num_frames == length + steps
    else:
        assert out.failure is not None and (out.failure["step"], out.failure["reason"]) == (step, kind)
        assert out.num_frames == length + step - 1 and out.failure["frame"] == out.num_frames
    assert out.num_frames - length > sequence_length  # it ran past the ground truth before any check fired
    # Deterministic: the first T frames of the long rollout are the ordinary rollout's.
    short = rollout(model, positions, types, batch)
    n = min(short.num_frames, out.num_frames)
    assert torch.equal(out.positions[:n], short.positions[:n])


class Constant(GNS):
    """A GNS predicting one fixed normalised acceleration for every particle: rollouts become analytic."""

    def __init__(self, acc: tuple[float, float]):
        meta = {"dim": 2, "bounds": [[0.0, 1.0], [0.0, 1.0]], "vel_mean": [0.0, 0.0], "vel_std": [1e-3, 1e-3],
                "acc_mean": [0.0, 0.0], "acc_std": [1e-3, 1e-3]}  # fmt: skip
        super().__init__(GNSConfig(latent_dim=8, hidden_dim=8, num_message_passing=1, noise_std=0.0,
                                   connectivity_radius=0.02), meta)  # fmt: skip
        self.acc = torch.tensor(acc)

    def forward(self, position_seq, particle_type, batch, material=None, edge_index=None):
        return self.acc.expand(position_seq.shape[0], 2)


def test_rollout_past_the_ground_truth_keeps_kinematic_particles_at_their_last_position():
    """No truth after frame T: the model drives the free particles, kinematic ones stay where the data left them
    (before this, a rollout with kinematic particles refused to run past the data)."""
    model = Constant((0.0, 0.0))  # constant velocity
    v = torch.tensor([1e-3, 0.0])
    x0 = torch.tensor([[0.2, 0.5], [0.3, 0.5], [0.4, 0.5], [0.5, 0.5]])
    truth = torch.stack([x0 + k * v for k in range(10)])
    types = torch.tensor([KINEMATIC_TYPE, SAND_TYPE, SAND_TYPE, KINEMATIC_TYPE])
    out = rollout(model, truth, types, torch.zeros(4, dtype=torch.long), num_steps=30)
    assert out.failure is None and out.num_frames == 36
    kin = types == KINEMATIC_TYPE
    assert torch.equal(out.positions[:10, kin], truth[:, kin])
    assert torch.equal(out.positions[10:, kin], truth[-1, kin].expand(26, -1, -1))  # held at frame 9
    expected = x0[~kin] + 35 * v  # the free particles kept their velocity for all 30 predicted steps
    torch.testing.assert_close(out.positions[-1, ~kin], expected, atol=1e-6, rtol=0)


@pytest.mark.parametrize(
    "acc, step, kind",
    [
        # +12 normalised = +0.012 m / frame^2 upwards from rest: the jump at step k is 0.012 k > 2 R = 0.04 first at
        # k = 4 (0.048), while y rises 0.012 k (k + 1) / 2 = 0.12 m: still inside the box.
        pytest.param((0.0, 12.0), 4, RUNAWAY, id="runaway"),
        # -12 downwards from y = 0.05: y_k = 0.05 - 0.006 k (k + 1) < -R = -0.02 first at k = 3 (0.05 - 0.072).
        pytest.param((0.0, -12.0), 3, LEFT_DOMAIN, id="left-the-domain"),
        pytest.param((float("inf"), 0.0), 1, NON_FINITE, id="inf"),
        pytest.param((float("nan"), 0.0), 1, NON_FINITE, id="nan"),
    ],
)
def test_each_failure_kind_is_reported_at_its_analytic_step(acc, step, kind):
    model = Constant(acc)
    x0 = torch.tensor([[0.2, 0.05], [0.4, 0.05], [0.6, 0.05]])
    truth = x0.expand(8, 3, 2).clone()
    out = rollout(model, truth, torch.full((3,), SAND_TYPE), torch.zeros(3, dtype=torch.long), num_steps=20)
    assert out.failure is not None and out.failure["reason"] == kind and out.failure["step"] == step
    assert out.num_frames == 6 + step - 1 and torch.isfinite(out.positions).all()
    assert out.failure["counts"][kind] == 3  # every particle does the same
    if kind == RUNAWAY:
        assert out.failure["displacement"] == pytest.approx(0.048, rel=1e-4)
        assert out.failure["limits"]["max_displacement"] == pytest.approx(0.04)


def test_rollout_limits_are_validated_and_can_be_turned_off():
    model = Constant((0.0, 12.0))
    truth = torch.tensor([[[0.5, 0.05]]]).expand(8, 1, 2).clone()
    args = (truth, torch.full((1,), SAND_TYPE), torch.zeros(1, dtype=torch.long))
    for bad in (0.0, -1.0, float("nan")):
        with pytest.raises(ValueError, match=r"max_displacement=.* must be > 0 m"):
            rollout(model, *args, max_displacement=bad)
    with pytest.raises(ValueError, match=r"escape_margin=.* must be > 0 m"):
        rollout(model, *args, escape_margin=-0.1)
    # Runaway off: the same rollout is stopped later, when it leaves the box (y = 0.05 + 0.006 k (k + 1) > 1.02
    # first at k = 13).
    out = rollout(model, *args, num_steps=40, max_displacement=math.inf)
    assert out.failure["reason"] == LEFT_DOMAIN and out.failure["step"] == 13


def scaled_decoder(model: GNS, factor: float) -> GNS:
    blown = copy.deepcopy(model)
    last = blown.decoder.linears[-1]
    with torch.no_grad():
        last.weight.mul_(factor)
        last.bias.mul_(factor)
    return blown


@pytest.mark.parametrize(
    "factor, step",
    [
        pytest.param(1e4, 1, id="x1e4"),  # the very first prediction jumps metres (measured: 540 of 540 particles)
        # Measured: out of the box at step 3 (x300) and 6 (x100); with the box check off, runaway at 5 and 13.
        pytest.param(300.0, None, id="x300"),
        pytest.param(100.0, None, id="x100"),
    ],
)
def test_a_blowing_up_model_is_caught_at_the_right_step(trained, valid, factor, step):
    """The trained model with its decoder scaled (accelerations x factor): the rollout stops at exactly the step
    where an independent check of the unchecked rollout's frames finds the first violation, and that kind; with
    the domain check off, the runaway check catches it, again at its step."""
    model = scaled_decoder(trained["model"], factor)
    positions, types, batch = valid
    out = rollout(model, positions, types, batch, num_steps=30)
    assert out.failure is not None and torch.isfinite(out.positions).all()
    assert (out.failure["step"], out.failure["reason"]) == expected_failure(model, positions, types, batch, 30)
    assert step is None or out.failure["step"] == step
    assert out.failure["step"] > 1 or factor == 1e4  # the milder blow-ups take a few steps: a real detection
    boxless = rollout(model, positions, types, batch, num_steps=30, escape_margin=math.inf)
    free = rollout(model, positions, types, batch, num_steps=30, escape_margin=math.inf, max_displacement=math.inf)
    expected = violations(free.positions, model, types, margin=math.inf)
    assert boxless.failure is not None and (boxless.failure["step"], boxless.failure["reason"]) == expected
    assert boxless.failure["reason"] == RUNAWAY and boxless.failure["step"] >= out.failure["step"]


def test_nan_weights_are_reported_as_non_finite_at_step_one(trained, valid):
    model = copy.deepcopy(trained["model"])
    with torch.no_grad():
        model.processor[0].node_mlp.linears[0].weight[0, 0] = float("nan")
    positions, types, batch = valid
    out = rollout(model, positions, types, batch, num_steps=10)
    assert out.failure["reason"] == NON_FINITE and out.failure["step"] == 1 and out.num_frames == 6


# ------------------------------------------------------------------------------------------ FiLM extremes
FRICTION_SOURCES = (20.0, 25.0, 35.0, 40.0)  # conf/data/friction.yaml
COHESION_SOURCES = (500.0, 750.0, 1000.0, 1250.0)  # Pa, conf/data/cohesion.yaml


def film_model(trained, key: str, seed: int) -> tuple[GNS, dict]:
    """A FiLM GNS on the tiny backbone with its conditioner randomised (the worst case: an identity-initialised
    one would change nothing), and the source normalisation of ``key``."""
    pre = trained["model"]
    config = GNSConfig.from_dict(dataclasses.asdict(pre.config))
    net = build_network(config, trained["metadata"], {"method": "film", "film": {"blocks": 2}})
    net.load_state_dict(pre.state_dict(), strict=False)
    gen = torch.Generator().manual_seed(seed)
    with torch.no_grad():
        for p in net.film.parameters():
            p.copy_(torch.randn(p.shape, generator=gen) * 0.5)
    sources = FRICTION_SOURCES if key == "tan_phi" else COHESION_SOURCES
    source = "friction_angle" if key == "tan_phi" else "cohesion"
    values = [material_features({source: v}, [key], dtype=np.float64)[0] for v in sources]
    return net.eval(), fit_material_normalization({key: values})


@pytest.fixture(scope="module")
def with_metadata(trained):
    module = GNSModule.load_from_checkpoint(trained["result"]["last_checkpoint"], map_location="cpu")
    trained["metadata"] = dict(module.hparams["metadata"])
    return trained


@pytest.mark.parametrize(
    "key, values",
    [
        pytest.param("tan_phi", (5.0, 60.0, 89.0, 89.99), id="friction-5-60-89-89.99deg"),
        pytest.param("cohesion", (0.0, 3000.0, 10000.0, 1.0e6), id="cohesion-0-3-10-1000kPa"),
    ],
)
def test_film_far_outside_its_sources_stays_finite(with_metadata, valid, key, values):
    """kappa at phi = 5 / 60 / 89 / 89.99 deg (normalised: -2.7 / 6.1 / 302 / 3.1e4) and c = 0 / 3 / 10 / 1000 kPa
    (-3.1 / 7.6 / 32.6 / 3.6e3): one-step predictions are finite, the conditioner does act there, and a 20-step
    rollout completes with every check on (finite, inside the box, no runaway; measured: all of them). Why it
    holds: FiLM modulates layers 2 and 3 of MLPs that end in LayerNorm, so however large gamma and beta grow, each
    block adds a normalised update (see the next test for where float32 gives out)."""
    positions, types, batch = valid
    model, norm = film_model(with_metadata, key, seed=0)
    source = "friction_angle" if key == "tan_phi" else "cohesion"
    for value in values:
        kappa = torch.as_tensor(material_features({source: value}, [key], norm))[None]
        assert abs(float(kappa)) > 2.5  # far outside the sources' range [-1.3, 1.3]
        assert_film_stays_finite(model, valid, kappa, (key, value))
    assert abs(float(kappa)) > 3000.0


def assert_film_stays_finite(model: GNS, valid, kappa: torch.Tensor, what) -> None:
    positions, types, batch = valid
    length, inside = 6, torch.zeros(1, 1)
    with torch.inference_mode():
        for t in (length, positions.shape[0] - 1):
            seq = positions[t - length : t].transpose(0, 1)
            acc = model(seq, types, batch, kappa)
            assert torch.isfinite(acc).all(), (what, t)
            assert not torch.allclose(acc, model(seq, types, batch, inside))  # FiLM is not a no-op here
    out = rollout(model, positions, types, batch, kappa, num_steps=20)
    assert out.failure is None and out.num_frames == length + 20, (what, out.failure)


@pytest.mark.parametrize("kappa", [1.0e5, -1.0e5])
def test_film_stays_finite_up_to_kappa_1e5_and_reports_float32_overflow_beyond(with_metadata, valid, kappa):
    """The bound the README states: |kappa| = 1e5 (phi = 89.997 deg) still gives finite predictions and a complete
    20-step rollout; at 1e6 float32 overflows inside the modulated layers (gamma x pre-activation), and the
    rollout reports it as non-finite at step 1 instead of returning NaN frames."""
    model, _ = film_model(with_metadata, "tan_phi", seed=0)
    assert_film_stays_finite(model, valid, torch.tensor([[kappa]]), kappa)
    positions, types, batch = valid
    beyond = rollout(model, positions, types, batch, torch.tensor([[10.0 * kappa]]), num_steps=20)
    assert beyond.failure is not None and beyond.failure["reason"] == NON_FINITE and beyond.failure["step"] == 1
    assert torch.isfinite(beyond.positions).all()


# ------------------------------------------------------------------------------------------ bf16
# Measured on the tiny model (latent 16, 2 blocks, 6 steps on the smoke data): relative one-step difference
# ||a_bf16 - a_fp32|| / ||a_fp32|| at most 0.0030 over the 15 validation frames, largest position gap over the
# 15-step rollout 1.3e-5 m. The bounds leave ~3x margin. Deeper, trained models differ more: the cpu-scale model
# (10 blocks) 3-8 % median, 9 % max, its 100-step rollouts 0.06-0.07 mm apart on average
# (benchmarks/long_rollout.py), so this bounds the mechanism on a tiny model, not every model.
BF16_ONE_STEP = 0.01
BF16_ROLLOUT_M = 5e-5


def test_bf16_autocast_stays_close_to_float32(trained, valid):
    """``torch.autocast("cpu", dtype=torch.bfloat16)`` around the GNS: the blocks run in bf16, the node encoder
    and the decoder in float32 (velocity differences carry the acceleration; bf16 inputs round them away, and a
    bf16 output would round the acceleration itself), and one-step
    predictions and a rollout stay within the stated bounds of float32."""
    model = trained["model"]
    positions, types, batch = valid
    length = model.config.input_sequence_length
    seen: dict[str, torch.dtype] = {}
    hooks = [
        model.node_encoder.register_forward_hook(lambda m, i, o: seen.__setitem__("node encoder", o.dtype)),
        model.processor[0]
        .edge_mlp.linears[1]
        .register_forward_hook(lambda m, i, o: seen.__setitem__("block", o.dtype)),
        model.decoder.register_forward_hook(lambda m, i, o: seen.__setitem__("decoder", o.dtype)),
    ]
    try:
        with torch.inference_mode(), torch.autocast("cpu", dtype=torch.bfloat16):
            model(positions[:length].transpose(0, 1), types, batch)
    finally:
        for hook in hooks:
            hook.remove()
    assert seen == {"node encoder": torch.float32, "block": torch.bfloat16, "decoder": torch.float32}
    rel = []
    with torch.inference_mode():
        for t in range(length, positions.shape[0]):
            seq = positions[t - length : t].transpose(0, 1)
            a32 = model(seq, types, batch)
            with torch.autocast("cpu", dtype=torch.bfloat16):
                a16 = model(seq, types, batch)
            assert a16.dtype == torch.float32  # the decoder's output: the acceleration is not rounded to bf16
            rel.append(float((a16 - a32).norm() / a32.norm()))
    r32 = rollout(model, positions, types, batch)
    with torch.autocast("cpu", dtype=torch.bfloat16):
        r16 = rollout(model, positions, types, batch)
    # Positions are integrated in float32 (acceleration x acc_std promotes), so a bf16 rollout loses no
    # position resolution; only the network's prediction is bf16.
    assert r16.positions.dtype == torch.float32 and r16.failure is None and r32.failure is None
    gap = float((r16.positions - r32.positions).norm(dim=-1).max())
    assert 0 < min(rel) and max(rel) < BF16_ONE_STEP, rel  # > 0: the blocks really ran in bf16
    assert 0 < gap < BF16_ROLLOUT_M


def read_losses(run_dir: Path) -> list[float]:
    [path] = sorted(run_dir.glob("csv/**/metrics.csv"))  # csv/metrics.csv or csv/version_0/metrics.csv
    with open(path) as f:
        return [float(r["train/loss"]) for r in csv.DictReader(f) if r.get("train/loss")]


def test_bf16_mixed_training_runs_with_finite_losses_close_to_float32(trained):
    """``trainer.precision=bf16-mixed`` (Lightning's autocast) is the user-facing switch: the same seed and data
    as the float32 fixture give finite losses that differ (bf16 really ran) by a few per cent at most."""
    tmp = trained["tmp"]
    result = run_train(compose_train(tmp, "bf16", "trainer.precision=bf16-mixed"))
    bf16, fp32 = read_losses(tmp / "logs" / "bf16"), read_losses(tmp / "logs" / "fp32")
    assert len(bf16) == len(fp32) == 6 and all(math.isfinite(v) for v in bf16)
    assert bf16 != fp32
    # Measured: at most 0.05 % apart over the 6 steps (1.1925 vs 1.1921 at step 1); 2 % leaves ample margin.
    np.testing.assert_allclose(bf16, fp32, rtol=0.02)
    assert all(math.isfinite(float(v)) for k, v in result["metrics"].items() if k.startswith("val/"))


def test_cpu_speed_mode_compiled_bf16_training_is_close_to_float32(trained, caplog):
    """The scale=cpu mode on CPUs with native bfloat16 (bf16-mixed, compiled; the smoke preset pins float32
    eager): the compiled bf16 run trains on the same seed and data with finite losses within 2 % of float32."""
    tmp = trained["tmp"]
    with caplog.at_level("INFO", logger="matgns"):
        result = run_train(compose_train(tmp, "bf16c", "scale.precision=bf16-mixed", "scale.compile=true"))
    assert "model.compile=true" in caplog.text  # the blocks really were compiled
    fast, fp32 = read_losses(tmp / "logs" / "bf16c"), read_losses(tmp / "logs" / "fp32")
    assert len(fast) == len(fp32) == 6 and all(math.isfinite(v) for v in fast)
    assert fast != fp32
    np.testing.assert_allclose(fast, fp32, rtol=0.02)
    assert all(math.isfinite(float(v)) for k, v in result["metrics"].items() if k.startswith("val/"))


def test_speed_modes_compose_per_scale():
    """scale=cpu chooses its mode per machine (``auto``: bf16 with compiled blocks where the CPU has native
    bfloat16, else float32 eager; tests/test_config_checks.py checks the choice), scale=paper trains in float32
    eager (the reference), smoke runs in float32 eager (seconds long: compiling would dominate them)."""
    from hydra import compose, initialize_config_dir

    with initialize_config_dir(config_dir=str(Path(__file__).resolve().parents[1] / "conf"), version_base="1.3"):
        modes = {name: compose("train", overrides=overrides) for name, overrides in
                 {"cpu": [], "paper": ["scale=paper"], "smoke": ["experiment=smoke"],
                  "film": ["model=film", "data=cohesion"]}.items()}  # fmt: skip
    got = {name: (c.trainer.precision, c.model.compile) for name, c in modes.items()}
    assert got == {"cpu": ("auto", "auto"), "paper": ("32-true", False), "smoke": ("32-true", False),
                   "film": ("auto", "auto")}  # fmt: skip
