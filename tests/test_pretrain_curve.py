"""benchmarks/pretrain_curve.py: the accuracy-against-samples table and figure read the evaluated points."""

from __future__ import annotations

import json

from benchmark_scripts import load


def _script():
    return load("pretrain_curve")


def _record(step, errors, in_box):
    rollouts = [{"in_box": float(b), "full_length": 1.0, "deposit_length_error": e} for e, b in zip(errors, in_box)]
    summary = {"rollout_mse": 1e-4 * 1000 / step, "frozen_mse_over_gns": 10.0, "constant_velocity_mse_over_gns": 3.0,
               "deposit_length_error_median": float("nan"), "deposit_length_error_worst": float("nan"),
               "deposit_height_error_median": float("nan")}  # fmt: skip
    return {"step": step, "samples": 8 * step, "split": "valid", "summary": summary, "trajectories": rollouts}


def test_points_are_ordered_by_samples_and_the_table_counts_rollouts_inside_the_box(tmp_path):
    curve = _script()
    (tmp_path / "long_011000_valid.json").write_text(json.dumps(_record(11000, [0.04, 0.06, None], [1, 1, 0])))
    (tmp_path / "long_005500_valid.json").write_text(json.dumps(_record(5500, [0.2, None, None], [1, 0, 0])))
    found = curve.points(tmp_path, "long")
    assert [r["step"] for r in found["valid"]] == [5500, 11000]
    text = curve.table(found)
    rows = [line for line in text.splitlines() if line.startswith("| valid")]
    assert "| 44,000 | 0.5 | 1 of 3 |" in rows[0] and "| 20.0 % (1) |" in rows[0]
    assert "| 88,000 | 1 | 2 of 3 |" in rows[1] and "| 5.0 % (2) |" in rows[1]
    assert curve.plot(found, tmp_path / "curve.png").stat().st_size > 10_000


def test_the_lever_table_lines_up_the_shared_validations_and_keeps_names_apart(tmp_path):
    curve = _script()
    for name, steps in (("control", (999, 4999, 5999)), ("control_seed43", (4999, 5999))):
        lines = ["step,val/rollout_mse,val/one_step_acc_mse,val/rollout_failures"]
        lines += [f"{s},{1e-3 * (1 + k)},0.2,{k}" for k, s in enumerate(steps)]
        (tmp_path / f"{name}_validation.csv").write_text("\n".join(lines) + "\n")
    (tmp_path / "control_seed43_007500_valid.json").write_text(json.dumps(_record(7500, [0.1, 0.3], [1, 1])))
    assert curve._points_of(tmp_path, "control") == []  # control_seed43's point is not control's
    table = curve.lever_table(tmp_path)
    assert "at 5,000 |" in table and "at 1,000" not in table  # only the validations two branches share
    assert "| control_seed43 | 0.001, 0 | 0.002, 1 | 7,500 | 2 of 2 |" in table and "| 20.0 % (2) |" in table
    assert "| control | 0.002, 1 | 0.003, 2 | - | - | - | - |" in table


def test_a_kept_curve_point_drops_the_training_state_and_keeps_the_weights(tmp_path):
    import torch

    curve = _script()
    state = {"global_step": 11000, "state_dict": {"w": torch.ones(3)}, "hyper_parameters": {"model": {}},
             "optimizer_states": [{"big": torch.zeros(1000)}], "loops": {}, "callbacks": {}, "lr_schedulers": []}
    torch.save(state, tmp_path / "snap.ckpt")
    kept = curve.keep_weights(tmp_path / "snap.ckpt", tmp_path / "kept")
    assert kept.name == "step-11000.ckpt"
    light = torch.load(kept, weights_only=True)
    assert set(light) == {"global_step", "state_dict", "hyper_parameters"} and torch.equal(light["state_dict"]["w"],
                                                                                          torch.ones(3))  # fmt: skip


def test_a_warm_started_branch_lines_up_with_resumed_ones_by_its_offset_steps(tmp_path):
    curve = _script()
    run = tmp_path / "run" / "csv" / "version_0"
    run.mkdir(parents=True)
    (run / "metrics.csv").write_text("step,val/rollout_mse,val/one_step_acc_mse,val/rollout_failures,train/loss\n"
                                     "999,0.001,0.2,3,\n1200,,,,0.5\n1999,0.002,0.3,0,\n")  # fmt: skip
    rows = curve.validation_rows(tmp_path / "run", step_offset=4500)
    assert [r["step"] for r in rows] == ["5499", "6499"] and rows[0]["val/rollout_failures"] == "3"
    assert [r["step"] for r in curve.validation_rows(tmp_path / "run")] == ["999", "1999"]


def test_the_committed_validations_gain_a_run_s_new_steps_and_keep_those_of_lost_run_folders(tmp_path):
    curve = _script()
    record = tmp_path / "validation.csv"
    record.write_text("step,val_rollout_mse,val_one_step_acc_mse,val_rollout_failures\n999,0.003,0.3,0.0\n"
                      "1999,0.002,0.2,1.0\n")  # fmt: skip
    (tmp_path / "run" / "csv" / "version_0").mkdir(parents=True)
    (tmp_path / "run" / "csv" / "version_0" / "metrics.csv").write_text(
        "step,train/loss,val/rollout_mse,val/one_step_acc_mse,val/rollout_failures,val/rollout_out_of_box\n"
        "1999,0.5,0.9,0.9,9.0,9.0\n2500,0.4,,,,\n2999,,0.001,0.1,0.0,2.0\n")  # fmt: skip
    assert curve.update_validations(tmp_path / "run", record) == [2999]
    lines = record.read_text().splitlines()
    assert lines[0] == "step,val_rollout_mse,val_one_step_acc_mse,val_rollout_failures,val_rollout_out_of_box"
    assert lines[1:] == ["999,0.003,0.3,0.0,", "1999,0.002,0.2,1.0,", "2999,0.001,0.1,0.0,2.0"]


def test_the_power_law_recovers_an_exact_exponent_and_the_samples_a_target_needs():
    """MSE = 1e-3 (samples / 1e4)^-0.5 at 4 sample counts: b = -0.5 exactly (every bootstrap draw too), and
    a target of 1e-4 is reached at 1e6 samples; a curve that does not fall never reaches it."""
    curve = _script()
    n = [1e4, 4e4, 1.6e5, 6.4e5]
    fit = curve.power_law(n, [1e-3 * (x / 1e4) ** -0.5 for x in n], draws=200)
    assert abs(fit["b"] + 0.5) < 1e-9 and abs(fit["b_lo"] + 0.5) < 1e-9 and abs(fit["b_hi"] + 0.5) < 1e-9
    best, lo, hi = curve.samples_for(fit, 1e-4)
    assert abs(best / 1e6 - 1) < 1e-6 and abs(lo / 1e6 - 1) < 1e-6 and abs(hi / 1e6 - 1) < 1e-6
    flat = curve.power_law(n, [1e-3, 1.1e-3, 1.2e-3, 1.3e-3], draws=50)
    assert flat["b"] > 0 and curve.samples_for(flat, 1e-4)[0] == float("inf")


def test_the_needed_table_aims_the_mse_at_a_tenth_of_the_better_naive_baseline():
    """rollout MSE = 0.1 / step = 0.8 / samples; the better baseline 2e-3, so the target 2e-4 is reached at 4,000
    samples; a deposit error that grows with samples is never extrapolated to 5 %."""
    curve = _script()
    records = []
    for k, step in enumerate((1000, 2000, 4000, 8000)):
        r = _record(step, [0.10 + 0.01 * k, 0.12 + 0.01 * k], [1, 1])
        r["summary"] |= {"frozen_mse": 4e-3, "constant_velocity_mse": 2e-3}
        records.append(r)
    text = curve.needed({"valid": records})
    (mse,) = [line for line in text.splitlines() if "rollout MSE" in line]
    assert "| -1.00 [-1.00, -1.00] |" in mse and "| 0.0002 |" in mse and "| 4e+03 [4e+03, 4e+03] |" in mse
    (deposit,) = [line for line in text.splitlines() if "deposit" in line]
    assert "| 14.0% | 5.0% | never [" in deposit and deposit.endswith("| never |")
