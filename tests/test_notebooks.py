"""The notebooks run end to end on tiny inputs (a pretraining, a FiLM model, a full fine-tuning, an evaluation)
and draw their figures; the stored notebooks carry no outputs."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest
import torch
from hydra import compose, initialize_config_dir
from nbclient import NotebookClient
from tiny import tiny

from matgns.tasks.train import run_train

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))
TINY = tiny()


@pytest.fixture(scope="module")
def inputs(tmp_path_factory) -> dict[str, str]:
    """The notebooks' environment variables, pointing at tiny runs. The adapted models and the evaluation use
    the smoke friction data (several materials); the pretraining regenerates the folder with its own plan first.
    One torch thread throughout: on a busy 2-core machine two threads make these tiny models ~50x slower."""
    tmp = tmp_path_factory.mktemp("notebooks")
    ckpt = {}
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        with initialize_config_dir(config_dir=str(ROOT / "conf"), version_base="1.3"):

            def train(name: str, *overrides: str) -> None:
                paths = [f"paths.data_dir={tmp / 'data'}", f"paths.log_dir={tmp / 'logs'}",
                         f"paths.output_dir={tmp / 'logs' / name}"]  # fmt: skip
                ckpt[name] = run_train(compose("train", overrides=[*TINY, *paths, *overrides]))["last_checkpoint"]

            train("pretrain")
            train("film", "model=film", "data=friction", f"model.pretrained={ckpt['pretrain']}")
            train("finetune", "model=finetune", "data=friction", "ablation.layers=2", "ablation.encoder=true",
                  "ablation.decoder=true", f"model.pretrained={ckpt['pretrain']}")  # fmt: skip
    finally:
        torch.set_num_threads(threads)
    cmd = [sys.executable, str(ROOT / "evaluate.py"), "experiment=smoke", "data=friction",
           f"paths.data_dir={tmp / 'data'}", f"ckpt_path={ckpt['film']}", f"hydra.run.dir={tmp / 'eval'}",
           "split=test", "render_count=0", "one_step_frames=4"]  # fmt: skip
    env = os.environ | {"PROJECT_ROOT": str(ROOT), "OMP_NUM_THREADS": "1"}
    run = subprocess.run(cmd, capture_output=True, text=True, timeout=600, env=env)
    assert run.returncode == 0, run.stderr[-3000:]
    cmd = [sys.executable, str(ROOT / "invert.py"), "experiment=smoke", "data=friction",
           f"paths.data_dir={tmp / 'data'}", f"ckpt_path={ckpt['film']}", "material=40",
           f"hydra.run.dir={tmp / 'invert'}", "bo.n_trials=3",
           "bo.startup_trials=2", "gradient.steps=2", "landscape_points=3", "progress=false"]  # fmt: skip
    run = subprocess.run(cmd, capture_output=True, text=True, timeout=600, env=env)
    assert run.returncode == 0, run.stderr[-3000:]
    return {"MATGNS_INVERT_DIR": str(tmp / "invert"), "MATGNS_DATASET": str(tmp / "data" / "smoke_cpu"),
            "MATGNS_PRETRAINED": ckpt["pretrain"],
            "MATGNS_FINETUNED": ckpt["finetune"], "MATGNS_FILM": ckpt["film"], "MATGNS_EVAL_DIR": str(tmp / "eval"),
            "MATGNS_NOTEBOOK_OUT": str(tmp / "figures"), "IPYTHONDIR": str(tmp / "ipython"),
            "JUPYTER_RUNTIME_DIR": str(tmp / "jupyter"), "OMP_NUM_THREADS": "1"}  # fmt: skip


def test_the_five_notebooks_are_there():
    assert [p.name for p in NOTEBOOKS] == ["01_data_and_dynamics.ipynb", "02_sensitivity.ipynb", "03_film_pca.ipynb",
                                           "04_rollouts.ipynb", "05_inverse.ipynb"]  # fmt: skip


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_stored_notebook_has_no_outputs(path):
    nb = nbformat.read(path, as_version=4)
    nbformat.validate(nb)
    assert nb.cells[0].cell_type == "markdown" and "MATGNS_" in nb.cells[0].source  # says where inputs come from
    for cell in nb.cells:
        if cell.cell_type == "code":
            assert cell.outputs == [] and cell.execution_count is None, f"{path.name}: clear the outputs"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_notebook_runs_and_draws_its_figures(inputs, path, monkeypatch, tmp_path):
    for key, value in inputs.items():
        monkeypatch.setenv(key, value)  # the kernel inherits os.environ
    nb = nbformat.read(path, as_version=4)
    NotebookClient(nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(tmp_path)}}).execute()
    nbformat.write(nb, tmp_path / path.name)  # the executed copy, for a look after a failure
    outputs = [o for c in nb.cells if c.cell_type == "code" for o in c.outputs]
    images = [o for o in outputs if "image/png" in o.get("data", {})]
    expected = {"01": 3, "02": 1, "03": 1, "04": 3, "05": 3}[path.name[:2]]
    assert len(images) == expected, f"{path.name}: {len(images)} figures, expected {expected}"
    assert not [o for o in outputs if o.get("output_type") == "error"]
