"""No validation or test column of any data preset is a twin of a training column (issue 24).

A twin is the same material and column size with x0 a whole number of cells away (``matgns.data.twins``). The check
here is brute force over every pair, written apart from the index the planner uses, and covers the held-out shapes
against the pretraining set they are judged beside.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from hydra import compose, initialize_config_dir
from omegaconf import OmegaConf

from matgns.mpm.scene import ColumnScene
from matgns.workflows import generation

ROOT = Path(__file__).resolve().parents[2]
PRESETS = sorted(p.stem for p in (ROOT / "conf" / "data").glob("*.yaml"))


def plan(*overrides: str):
    with initialize_config_dir(config_dir=str(ROOT / "conf"), version_base="1.3"):
        cfg = compose("generate", overrides=list(overrides))
    data = OmegaConf.to_container(cfg.data, resolve=True)
    mpm = OmegaConf.to_container(cfg.mpm, resolve=True)
    return data, mpm, generation.plan_dataset(data, mpm)


def brute_force_twins(held_out, train) -> list[tuple[str, str]]:
    out = []
    for a in held_out:
        for b in train:
            if a.material != b.material:
                continue
            sa, sb = a.scene, b.scene
            same_size = abs(sa.width - sb.width) < 1e-9 and abs(sa.height - sb.height) < 1e-9
            shift = (sa.x0 - sb.x0) / sa.cell_size
            if same_size and sa.cell_size == sb.cell_size and abs(shift - round(shift)) < 1e-6:
                out.append((f"{a.split}/{a.name}", f"train/{b.name}"))
    return out


@pytest.mark.parametrize("scale", ["cpu", "paper"])
@pytest.mark.parametrize("preset", PRESETS)
def test_no_held_out_column_is_a_twin_of_a_training_column(preset, scale):
    _, _, specs = plan(f"data={preset}", f"scale={scale}")
    train = [s for s in specs if s.split == "train"]
    held_out = [s for s in specs if s.split != "train"]
    assert held_out, preset
    assert brute_force_twins(held_out, train) == []


@pytest.mark.parametrize("scale", ["cpu", "paper"])
def test_held_out_shapes_are_no_twins_of_pretraining_columns(scale):
    _, _, shapes = plan("data=pretrain_shapes", f"scale={scale}")
    _, _, pretrain = plan("data=pretrain", f"scale={scale}")
    assert brute_force_twins(shapes, [s for s in pretrain if s.split == "train"]) == []


def test_split_sizes_carry_a_verdict():
    """Checkpoint choice and verdicts need more than 2 columns: valid >= 8, test >= 12 (+ 5 held-out shapes)."""
    _, _, specs = plan("data=pretrain")
    assert sum(s.split == "valid" for s in specs) >= 8
    assert sum(s.split == "test" for s in specs) >= 12
    _, _, shapes = plan("data=pretrain_shapes")
    assert len(shapes) == 5
    for preset in ("friction", "cohesion"):
        _, _, specs = plan(f"data={preset}")
        assert sum(s.split == "valid" for s in specs) >= 8
        # 15 test columns per material, and they span more than one column size.
        tests = [s for s in specs if s.split == "test"]
        assert len({(round(s.scene.width, 4), round(s.scene.height, 4)) for s in tests}) > 20


def test_a_preset_with_no_room_for_held_out_columns_is_refused():
    """The old friction design (every column 0.3 x 0.3 m, x0 in [0, 0.3] m): every held-out column has a twin."""
    data, mpm, _ = plan("data=friction")
    data["geometry"] = {"width": 0.3, "height": 0.3, "x0": [0.0, 0.3], "jitter": 0.0}
    with pytest.raises(ValueError, match=r"data.splits.valid: .* twin of training column traj_\d+"):
        generation.plan_dataset(data, mpm)


def test_twins_are_whole_cell_translations_only():
    from matgns.data.twins import TwinIndex

    material = {"friction_angle": 30.0, "cohesion": 100.0}
    index = TwinIndex([("a", ColumnScene(width=0.2, height=0.2, x0=0.1), material)])
    assert index.twin_of(ColumnScene(width=0.2, height=0.2, x0=0.1), material) == "a"
    assert index.twin_of(ColumnScene(width=0.2, height=0.2, x0=0.15), material) == "a"  # 2 cells over
    assert index.twin_of(ColumnScene(width=0.2, height=0.2, x0=0.1125), material) is None  # half a cell over
    assert index.twin_of(ColumnScene(width=0.2125, height=0.2, x0=0.1), material) is None
    assert index.twin_of(ColumnScene(width=0.2, height=0.2, x0=0.1), material | {"cohesion": 200.0}) is None


def test_a_stratified_split_puts_one_column_in_each_equal_part_of_the_range():
    """``data.splits.valid.stratify=[x0]``: the k-th of n validation columns starts in the k-th n-th of the x0 range
    (cut to whole point spacings), so 8 columns cover the left-wall impacts that 2 of 8 random ones did (issue 24);
    the other splits, and the same split without it, are the plan they were."""
    _, _, plain = plan("data=pretrain", "scale=cpu")
    _, _, strat = plan("data=pretrain", "scale=cpu", "+data.splits.valid.stratify=[x0]")
    lo, hi = 0.0, 0.3  # conf/data/pretrain.yaml geometry.x0
    valid = [s.scene for s in strat if s.split == "valid"]
    spacing = valid[0].cell_size / valid[0].particles_per_cell
    n = len(valid)
    for k, scene in enumerate(valid):
        assert lo + k * (hi - lo) / n - spacing / 2 <= scene.x0 <= lo + (k + 1) * (hi - lo) / n + spacing / 2
    assert sum(s.x0 <= 0.14 for s in valid) >= 3
    assert [s for s in plain if s.split != "valid"] == [s for s in strat if s.split != "valid"]
    assert brute_force_twins([s for s in strat if s.split == "valid"], [s for s in strat if s.split == "train"]) == []


def test_stratifying_a_fixed_or_unknown_key_is_refused():
    with pytest.raises(ValueError, match=r"stratify=\['depth'\].*allowed \['width', 'height', 'x0'\]"):
        plan("data=pretrain", "+data.splits.valid.stratify=[depth]")
    with pytest.raises(ValueError, match=r"stratify names 'x0', but data.geometry.x0=0.1 is fixed"):
        plan("data=pretrain", "+data.splits.valid.stratify=x0", "data.geometry.x0=0.1")
