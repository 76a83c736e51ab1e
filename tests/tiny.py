"""The tiny-run overrides every end-to-end test starts from (smoke data, a 16-wide, 2-block GNS, a few steps)."""


def tiny(steps: int = 6, val_every: int = 3, rollout: int = 8, final_check: int = 0, logger: str | None = "csv",
         progress: bool = False) -> list[str]:  # fmt: skip
    """``train.py`` overrides of a run that takes seconds: ``steps`` optimiser steps (from scratch and adapting),
    a validation with a ``rollout``-step rollout every ``val_every`` steps."""
    out = ["experiment=smoke", "scale.model.latent_dim=16", "scale.model.num_message_passing=2",
           f"scale.train.max_steps={steps}", f"scale.train.adapt_max_steps={steps}",
           f"scale.train.val_check_interval={val_every}", f"scale.train.rollout_steps={rollout}",
           f"progress={str(progress).lower()}", f"final_check_steps={final_check}"]  # fmt: skip
    return out + ([f"logger={logger}"] if logger else [])


def compose_train(tmp, base: list[str], *overrides: str, run: str = "train/run"):
    """The composed ``train`` config of a tiny run under ``tmp`` (data in ``tmp/data``, the run in
    ``tmp/logs/<run>``): ``base`` (a ``tiny(...)`` list) then ``overrides``."""
    from pathlib import Path

    from hydra import compose, initialize_config_dir

    tmp = Path(tmp)
    with initialize_config_dir(config_dir=str(Path(__file__).resolve().parents[1] / "conf"), version_base="1.3"):
        paths = [f"paths.data_dir={tmp / 'data'}", f"paths.log_dir={tmp / 'logs'}",
                 f"paths.output_dir={tmp / 'logs' / run}"]  # fmt: skip
        return compose("train", overrides=[*base, *paths, *overrides])
