"""``python -m matgns.tasks.dashboard --entity ENTITY [--project matgns]``: create the project's wandb workspace
(``matgns.workflows.dashboard``: the layer ablation, training curves, per-material tables, FiLM PCA, the inversion
trace). Needs a wandb login; ``--print`` only prints the spec (no network)."""

from __future__ import annotations

import argparse
import json


def main(argv: list[str] | None = None) -> None:
    from matgns.workflows.dashboard import dashboard_spec

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--entity", required=True, help="your wandb user or team")
    parser.add_argument("--project", default="matgns")
    parser.add_argument("--name", default="matgns studies", help="the workspace's name")
    parser.add_argument("--print", action="store_true", help="print the spec as JSON and save nothing")
    args = parser.parse_args(argv)
    spec = dashboard_spec(args.entity, args.project, args.name)
    if args.print:
        print(json.dumps(spec._to_model().model_dump(by_alias=True, mode="json"), indent=1))
        return
    spec.save()
    print(f"saved the workspace {args.name!r}: {spec.url}")


if __name__ == "__main__":
    main()
