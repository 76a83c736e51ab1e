"""Hydra sweeper plugin ``hydra/sweeper=matgns_optuna``: Optuna studies (ask-and-tell, sqlite, resumable).

Hydra only instantiates plugins from the ``hydra_plugins`` namespace package, so this thin class lives here;
the logic is ``matgns.workflows.sweeps``.
"""

from __future__ import annotations

import logging
import os
from pathlib import Path
from typing import Any

from hydra.core.override_parser.overrides_parser import OverridesParser
from hydra.plugins.sweeper import Sweeper
from omegaconf import DictConfig, OmegaConf

log = logging.getLogger("matgns")


def _as_dict(node: Any) -> dict:
    return OmegaConf.to_container(node, resolve=True) if OmegaConf.is_config(node) else dict(node or {})


def launcher_parallelism(launcher: Any) -> int | None:
    """How many jobs the configured launcher runs at once: joblib its n_jobs (-1: all cores), submitit on SLURM
    its array parallelism, submitit_local all of a launch (None), the basic launcher 1. The sweeper hands it
    batches of ``n_jobs`` trials, so ``n_jobs`` bounds the parallelism of a study."""
    launcher = launcher or {}
    target = str(launcher.get("_target_", ""))
    if "n_jobs" in launcher:
        n = int(launcher.n_jobs)
        return (os.cpu_count() or 1) if n < 0 else n
    if target.endswith("SlurmLauncher"):
        return int(launcher.get("array_parallelism", 256))
    return None if target.endswith("LocalLauncher") else 1


class OptunaSweeper(Sweeper):
    def __init__(self, study_name: str, storage: str | None, direction: str = "minimize", n_trials: int = 10,
                 n_jobs: int = 1, sampler: Any = None, params: Any = None, points: Any = None) -> None:  # fmt: skip
        super().__init__()
        self.study_name = str(study_name)
        self.storage = storage or None
        self.direction = str(direction)
        self.n_trials = int(n_trials)
        self.n_jobs = int(n_jobs)
        sampler = _as_dict(sampler)
        self.sampler_name = str(sampler.get("name", "tpe"))
        self.seed = sampler.get("seed")
        self.params = _as_dict(params)
        self.points = _as_dict(points)

    def setup(self, *, hydra_context: Any, task_function: Any, config: DictConfig) -> None:
        from hydra.core.plugins import Plugins

        self.hydra_context = hydra_context
        self.config = config
        self.launcher = Plugins.instance().instantiate_launcher(hydra_context=hydra_context,
                                                                task_function=task_function, config=config)  # fmt: skip
        parallel = launcher_parallelism(config.hydra.get("launcher"))
        if self.n_jobs == 1 and (parallel is None or parallel > 1):
            log.warning("hydra.sweeper.n_jobs=1: the launcher could run %s jobs at once, but each launch holds one "
                        "trial; set hydra.sweeper.n_jobs=N to run N trials in parallel", parallel or "several")

    def sweep(self, arguments: list[str]) -> Any:
        from matgns.diskcheck import SMALL, Target, check_targets
        from matgns.workflows import sweeps

        parser = OverridesParser.create(config_loader=self.hydra_context.config_loader)
        swept = {}
        fixed = []
        for override in parser.parse_overrides(arguments):  # command-line sweeps join the search space
            key = override.get_key_element()
            if override.is_sweep_override():  # Hydra cannot print a sweep back: its text as typed
                swept[key] = override.get_value_string()
            else:
                fixed.append(f"{key}={override.get_value_element_as_str()}")
        space = sweeps.parse_search_space(self.params | swept, parser.parse_override)
        space.fixed = [*space.fixed, *fixed]
        sweeps.add_points(space, self.points)
        sampler = sweeps.make_sampler(self.sampler_name, self.seed, space)
        sweep_dir = Path(self.config.hydra.sweep.dir)
        folders = [Target(sweep_dir, "hydra.sweep.dir", SMALL, "sweep folder")]
        if self.storage and self.storage.startswith("sqlite:///"):
            folders.append(Target(Path(self.storage.removeprefix("sqlite:///")).parent, "hydra.sweeper.storage", SMALL,
                                  "Optuna storage folder"))  # fmt: skip
        check_targets(folders)  # before any trial: writable, with room
        study = sweeps.open_study(self.study_name, self.storage, sampler, self.direction)
        if study.trials:  # resumed: new draws, not the first session's again
            study.sampler = sweeps.make_sampler(self.sampler_name, sweeps.resumed_seed(self.seed, len(study.trials)),
                                                space)  # fmt: skip
        sweep_dir.mkdir(parents=True, exist_ok=True)
        OmegaConf.save(self.config, sweep_dir / "multirun.yaml")

        def launch(batch: list[list[str]], first: int) -> Any:
            self.validate_batch_is_legal(batch)
            return self.launcher.launch(batch, initial_job_idx=first)

        sweeps.run_study(study, space, self.n_trials, launch, n_jobs=self.n_jobs)
        paths = sweeps.write_results(study, sweep_dir)
        best = study.best_trial if any(t.state.name == "COMPLETE" for t in study.trials) else None
        print(f"study {self.study_name}: {len(study.trials)} trials; best "
              f"{best.value if best else '-'} at {best.params if best else '-'}; wrote {paths['json']}")  # fmt: skip
        return study
