"""Optuna studies driven by Hydra overrides (the logic behind ``hydra/sweeper=matgns_optuna``).

Why our own: the PyPI ``hydra-optuna-sweeper`` pins optuna < 3 and its sqlite storage fails under SQLAlchemy 2.
This uses current Optuna's ask-and-tell API: each trial's parameters become Hydra overrides, the launcher
runs the jobs, and the value each job returns (``optimized_metric`` of ``train.py``) is told back.

The search space uses Hydra's override grammar: ``choice(a, b)`` / ``a,b`` and ``range(a, b)`` become
categorical parameters, ``interval(a, b)`` a float (``tag(log, interval(a, b))`` log-scaled; integers are
swept with ``range`` or ``choice``); a plain value
is a fixed override of every trial. Studies live in a storage (sqlite), so a rerun resumes: finished trials
are kept, a trial left RUNNING by a killed sweep is marked failed and its parameters are run again.
"""

from __future__ import annotations

import csv
import itertools
import logging
import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import optuna
from optuna.distributions import BaseDistribution, CategoricalDistribution, FloatDistribution
from optuna.trial import TrialState

from matgns.atomic import atomic_write, write_json

log = logging.getLogger("matgns")

SAMPLERS = ("tpe", "random", "grid", "gp")
INTERRUPTED = "interrupted"  # user attribute of a trial a killed sweep left RUNNING
RETRY_OF = "retry_of"  # user attribute of the trial that re-runs an interrupted one: its number
POINT_KEY = "study_point"  # the categorical parameter of a study given as named points (experiment=paper_*)


@dataclass
class SearchSpace:
    """Optuna distributions of the swept keys, the fixed overrides, and the grid of a categorical space."""

    distributions: dict[str, BaseDistribution] = field(default_factory=dict)
    fixed: list[str] = field(default_factory=list)
    points: dict[str, list[str]] = field(default_factory=dict)

    def overrides(self, params: Mapping[str, Any]) -> list[str]:
        """A trial's overrides: the fixed ones, then each parameter (a study point expands to its overrides)."""
        out = list(self.fixed)
        for key, value in params.items():
            if key == POINT_KEY:
                out += [*self.points[value], f"{POINT_KEY}={value}"]
            else:
                out.append(f"{key}={value}")
        return out

    def grid(self) -> dict[str, list]:
        """The search space of ``GridSampler``: only categorical parameters have a finite grid."""
        grid = {}
        for key, dist in self.distributions.items():
            if not isinstance(dist, CategoricalDistribution):
                raise ValueError(f"sampler=grid needs choice(...) or range(...) for {key}, not {dist}")
            grid[key] = list(dist.choices)
        return grid

    @property
    def size(self) -> float:
        sizes = [len(d.choices) if isinstance(d, CategoricalDistribution) else math.inf
                 for d in self.distributions.values()]  # fmt: skip
        return math.prod(sizes) if sizes else 1


def parse_search_space(params: Mapping[str, Any], parse_override: Callable[[str], Any]) -> SearchSpace:
    """``{key: "choice(1, 2)" | "tag(log, interval(1e-4, 1e-2))" | "range(1, 4)" | value}`` -> SearchSpace.

    ``parse_override`` is Hydra's parser (``OverridesParser.create().parse_override``)."""
    from hydra.core.override_parser.types import ChoiceSweep, IntervalSweep, RangeSweep

    space = SearchSpace()
    for key, text in params.items():
        override = parse_override(f"{key}={text}")
        if not override.is_sweep_override():
            space.fixed.append(f"{key}={override.get_value_element_as_str()}")
            continue
        value = override.value()
        if isinstance(value, ChoiceSweep):
            choices = [_plain(key, v) for v in value.list]
            space.distributions[key] = CategoricalDistribution(choices)
        elif isinstance(value, RangeSweep):
            choices = [_plain(key, v) for v in override.sweep_iterator()]
            space.distributions[key] = CategoricalDistribution(choices)
        elif isinstance(value, IntervalSweep):
            lo, hi, log_scale = value.start, value.end, "log" in value.tags
            if lo >= hi:
                raise ValueError(f"hydra.sweeper.params.{key}: interval({lo}, {hi}) needs low < high")
            if log_scale and lo <= 0:
                raise ValueError(f"hydra.sweeper.params.{key}: a log interval needs low > 0, got {lo}")
            space.distributions[key] = FloatDistribution(float(lo), float(hi), log=log_scale)  # Hydra: floats
        else:
            raise ValueError(f"hydra.sweeper.params.{key}={text}: unsupported sweep {type(value).__name__}")
    return space


def expand_points(points: Mapping[str, Any]) -> dict[str, list[str]]:
    """Named study points, in the order given. A point is a list of ``key=value`` overrides, or a product of
    choices: ``{overrides: [...], product: {key: [values]}}`` under a name template such as
    ``finetune_l{ablation.layers}_phi{material}``, which expands to one point per combination (the first key
    varies slowest), each with the fixed overrides then ``key=value`` per product key."""
    out: dict[str, list[str]] = {}
    for name, spec in points.items():
        if isinstance(spec, Mapping):
            for point, overrides in _product_points(str(name), spec).items():
                _add_point(out, point, overrides)
        else:
            _add_point(out, str(name), spec)
    return out


def _product_points(template: str, spec: Mapping[str, Any]) -> dict[str, list[str]]:
    where = f"hydra.sweeper.points.{template}"
    unknown = set(spec) - {"overrides", "product"}
    if unknown or not isinstance(spec.get("product"), Mapping) or not spec["product"]:
        raise ValueError(f"{where}: a product point is {{overrides: [key=value, ...], product: {{key: [values]}}}}, "
                         f"got keys {sorted(spec)}")  # fmt: skip
    product = dict(spec["product"])
    for key, values in product.items():
        if not isinstance(values, (list, tuple)) or not values:
            raise ValueError(f"{where}.product.{key}={values!r} must be a non-empty list of values")
        if "{" + str(key) + "}" not in template:
            raise ValueError(f"{where}: the name must hold {{{key}}} so that every point of the product is named")
    fixed = list(spec.get("overrides") or [])
    out = {}
    for combination in itertools.product(*product.values()):
        name, overrides = template, list(fixed)
        for key, value in zip(product, combination, strict=True):
            name = name.replace("{" + str(key) + "}", _name_part(value))
            overrides.append(f"{key}={_override_value(value)}")
        out[name] = overrides
    return out


def _name_part(value: Any) -> str:
    return "-".join(map(str, value)) if isinstance(value, (list, tuple)) else str(value)


def _override_value(value: Any) -> str:
    if isinstance(value, (list, tuple)):
        return "[" + ",".join(map(str, value)) + "]"
    return "null" if value is None else str(value).lower() if isinstance(value, bool) else str(value)


def _add_point(out: dict[str, list[str]], name: str, overrides: Any) -> None:
    if not isinstance(overrides, (list, tuple)) or not all(isinstance(o, str) and "=" in o for o in overrides):
        raise ValueError(f"hydra.sweeper.points.{name}={overrides!r} must be a list of key=value overrides")
    if name in out:
        raise ValueError(f"hydra.sweeper.points: two points are named {name!r}")
    out[name] = list(overrides)


def add_points(space: SearchSpace, points: Mapping[str, Any]) -> SearchSpace:
    """A heterogeneous grid (methods with different overrides) as one categorical ``study_point`` parameter
    whose values name override lists (``expand_points``); with ``sampler=grid`` every point runs once, in the
    order given."""
    if not points:
        return space
    space.points = expand_points(points)
    space.distributions[POINT_KEY] = CategoricalDistribution(list(space.points))
    return space


def _plain(key: str, value: Any) -> Any:
    if value is None or isinstance(value, (str, int, float, bool)):
        return value
    raise ValueError(f"hydra.sweeper.params.{key}: choice value {value!r} must be a string, number, bool or null")


class GridSampler(optuna.samplers.GridSampler):
    """Optuna's grid sampler for ask-and-tell, in the order given: Optuna shuffles the grid (a study's
    pretraining point must run first) and its ``after_trial`` calls ``study.stop()``, which Optuna only allows
    inside ``optimize``; ``run_study`` stops at the end of the grid itself."""

    def __init__(self, search_space: Mapping[str, Sequence[Any]], seed: int | None = None) -> None:
        super().__init__(search_space, seed=seed)
        self._all_grids = list(itertools.product(*self._search_space.values()))

    def after_trial(self, study, trial, state, values) -> None:  # noqa: D102
        return None


def make_sampler(name: str, seed: int | None, space: SearchSpace) -> optuna.samplers.BaseSampler:
    if name == "tpe":
        return optuna.samplers.TPESampler(seed=seed)
    if name == "random":
        return optuna.samplers.RandomSampler(seed=seed)
    if name == "grid":
        return GridSampler(space.grid(), seed=seed)
    if name == "gp":
        return optuna.samplers.GPSampler(seed=seed)
    raise ValueError(f"hydra.sweeper.sampler.name={name!r}; allowed: {', '.join(SAMPLERS)}")


def open_study(study_name: str, storage: str | None, sampler: optuna.samplers.BaseSampler,
               direction: str) -> optuna.Study:  # fmt: skip
    if direction not in ("minimize", "maximize"):
        raise ValueError(f"hydra.sweeper.direction={direction!r}; allowed: minimize, maximize")
    if storage and storage.startswith("sqlite:///"):
        Path(storage.removeprefix("sqlite:///")).parent.mkdir(parents=True, exist_ok=True)
    return optuna.create_study(study_name=study_name, storage=storage, sampler=sampler, direction=direction,
                               load_if_exists=True)  # fmt: skip


def resumed_seed(seed: int | None, n_stored: int) -> int | None:
    """The sampler seed of a study that already holds ``n_stored`` trials: the study's seed mixed with that count.
    The plain seed again would replay the first session's random draws (the startup trials of TPE, all of
    random), so a resumed study would repeat finished parameters; the mix keeps reruns deterministic."""
    if seed is None or n_stored == 0:
        return seed
    return int(np.random.SeedSequence([int(seed), int(n_stored)]).generate_state(1)[0])


def job_number(trial: optuna.trial.BaseTrial) -> int:
    """The Hydra job number (and so the job folder) a trial runs in: its own number, or for the retry of an
    interrupted trial that trial's, so the retry continues in the killed job's folder (train.py resumes from the
    folder's last.ckpt there, auto_resume)."""
    return int(trial.user_attrs.get(RETRY_OF, trial.number))


def recover_interrupted(study: optuna.Study) -> int:
    """Trials a killed sweep left RUNNING: mark them failed (``interrupted``) and queue their parameters again."""
    stale = study.get_trials(deepcopy=False, states=(TrialState.RUNNING,))
    for frozen in stale:
        optuna.trial.Trial(study, frozen._trial_id).set_user_attr(INTERRUPTED, True)
        study.tell(frozen.number, state=TrialState.FAIL)
        study.enqueue_trial(frozen.params, user_attrs={RETRY_OF: frozen.number})
        log.warning("trial %d was interrupted by a killed sweep: running its parameters %s again", frozen.number,
                    frozen.params)  # fmt: skip
    return len(stale)


def finished_trials(study: optuna.Study) -> int:
    """Trials that count against ``n_trials``: complete, pruned or failed by the job (not interrupted)."""
    states = (TrialState.COMPLETE, TrialState.PRUNED, TrialState.FAIL)
    return sum(1 for t in study.get_trials(deepcopy=False, states=states) if not t.user_attrs.get(INTERRUPTED))


def run_study(
    study: optuna.Study,
    space: SearchSpace,
    n_trials: int,
    launch: Callable[[list[list[str]], int], Sequence[Any]],
    *,
    n_jobs: int = 1,
) -> optuna.Study:
    """Ask, launch and tell until ``n_trials`` trials are finished (a grid stops when all its points are).

    ``launch(overrides_per_job, first_job_number)`` returns one Hydra ``JobReturn`` per job."""
    if n_trials < 1 or n_jobs < 1:
        raise ValueError(f"hydra.sweeper.n_trials={n_trials} and n_jobs={n_jobs} must be >= 1")
    recover_interrupted(study)
    grid = isinstance(study.sampler, optuna.samplers.GridSampler)
    target = int(min(n_trials, space.size)) if grid else int(n_trials)
    done = finished_trials(study)
    if done:
        log.info("study %s: %d of %d trials already finished; resuming", study.study_name, done, target)
    while done < target:
        trials = [study.ask(space.distributions) for _ in range(min(n_jobs, target - done))]
        batch = [space.overrides(t.params) for t in trials]
        if any(RETRY_OF in t.user_attrs for t in trials):  # each in its own job number: see job_number
            returns = [launch([overrides], job_number(t))[0] for t, overrides in zip(trials, batch)]
        else:
            returns = launch(batch, trials[0].number)
        for trial, ret in zip(trials, returns):
            try:
                value = float(ret.return_value)
            except Exception as err:  # the job failed (its error is in its log) or returned no metric
                log.error("trial %d (%s) failed: %s", trial.number, trial.params, err)
                study.tell(trial, state=TrialState.FAIL)
                continue
            if not math.isfinite(value):
                log.error("trial %d (%s) returned %s: counted as failed", trial.number, trial.params, value)
                study.tell(trial, state=TrialState.FAIL)
                continue
            study.tell(trial, value)
            log.info("trial %d: %s -> %.6g", trial.number, trial.params, value)
        done = finished_trials(study)
    return study


def write_results(study: optuna.Study, folder: Path) -> dict[str, Path]:
    """``optimization_results.json`` (best value and parameters) and ``trials.csv`` (every trial)."""
    trials = study.get_trials(deepcopy=False)
    complete = [t for t in trials if t.state == TrialState.COMPLETE]
    best = study.best_trial if complete else None
    summary = {"study_name": study.study_name, "direction": study.direction.name.lower(),
               "n_trials": len(trials), "n_complete": len(complete),
               "best_value": best.value if best else None, "best_params": best.params if best else None,
               "best_trial": best.number if best else None}  # fmt: skip
    paths = {"json": write_json(folder / "optimization_results.json", summary), "csv": folder / "trials.csv"}
    keys = sorted({k for t in trials for k in t.params})

    def write_csv(tmp: Path) -> None:
        with open(tmp, "w", newline="") as f:
            writer = csv.writer(f)
            writer.writerow(["number", "state", "value", *keys])
            for t in trials:
                writer.writerow([t.number, t.state.name, t.value, *(t.params.get(k) for k in keys)])

    atomic_write(paths["csv"], write_csv)
    return paths
