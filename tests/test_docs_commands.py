"""Every entry-point command shown in the README and the docs composes (what `--cfg job` would print), so the
docs cannot drift from the config groups. A sweep (`-m a=1,2`) composes at each of its values."""

from __future__ import annotations

import itertools
import re
import shlex
from pathlib import Path

import pytest
from hydra import compose, initialize_config_dir
from hydra.core.override_parser.overrides_parser import OverridesParser

ROOT = Path(__file__).resolve().parents[1]
ENTRY = re.compile(r"^\s*(?:\S+=\S+\s+)*python\s+(generate|train|evaluate|analyze|invert)\.py\b(.*)$")
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]


def shown_commands() -> list[tuple[str, str, list[str]]]:
    """(page:line, entry, overrides) of every entry-point call inside a fenced shell block."""
    out = []
    for page in PAGES:
        inside, pending, start = False, "", 0
        for number, line in enumerate(page.read_text().splitlines(), 1):
            if line.lstrip().startswith("```"):
                inside = not inside and line.strip() in ("```bash", "```sh", "```shell", "```console")
                continue
            if not inside:
                continue
            start = start or number
            if line.rstrip().endswith("\\"):  # a continued line
                pending += line.rstrip()[:-1] + " "
                continue
            line, pending = pending + line, ""
            number, start = start, 0
            for part in re.split(r"&&|;", line.split("  #")[0]):
                match = ENTRY.match(part)
                if match:
                    words = shlex.split(match.group(2).split(" #")[0])
                    out.append((f"{page.relative_to(ROOT)}:{number}", match.group(1), words))
    return out


COMMANDS = shown_commands()


def points(words: list[str]) -> list[list[str]]:
    """The override lists a command composes: a sweep's values one by one; Hydra's own settings left out."""
    args = [w for w in words if w not in ("-m", "--multirun") and not w.startswith(("hydra.", "hydra/", "--"))]
    parsed = OverridesParser.create().parse_overrides(args)
    choices = []
    for override, text in zip(parsed, args):
        if override.is_sweep_override():
            key = text.split("=", 1)[0]
            choices.append([f"{key}={v}" for v in override.sweep_string_iterator()])
        else:
            choices.append([text])
    return [list(p) for p in itertools.product(*choices)] if choices else [[]]


def test_the_docs_show_commands_of_every_entry_point():
    assert {entry for _, entry, _ in COMMANDS} == {"generate", "train", "evaluate", "analyze", "invert"}
    assert len(COMMANDS) > 40


@pytest.mark.parametrize("where, entry, words", COMMANDS, ids=[f"{w}" for w, _, _ in COMMANDS])
def test_a_shown_command_composes(where, entry, words):
    with initialize_config_dir(config_dir=str(ROOT / "conf"), version_base="1.3"):
        for overrides in points(words):
            try:
                compose(entry, overrides=overrides)
            except Exception as err:  # noqa: BLE001 (the message names the page and line)
                pytest.fail(f"{where}: `python {entry}.py {' '.join(words)}` does not compose: {err}")


def test_the_docs_home_page_is_the_readme():
    import subprocess
    import sys

    proc = subprocess.run([sys.executable, str(ROOT / "docs" / "make_index.py"), "--check"])
    assert proc.returncode == 0, "docs/index.md is not README.md's: run `python docs/make_index.py`"
