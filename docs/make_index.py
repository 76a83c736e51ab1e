"""Write docs/index.md, the docs site's home page, from README.md (links made relative to docs/, the CI markers
dropped), so the two cannot drift: `python docs/make_index.py` (tests/test_docs_commands.py checks it is current)."""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def index_text(readme: str) -> str:
    text = readme.replace("](docs/", "](").replace("<!-- ci:setup -->\n", "").replace("<!-- ci:test -->\n", "")
    text = text.replace("(`mkdocs serve`, or read the Markdown under `docs/`)",
                        "(this site: `mkdocs serve` in a clone, or the Markdown under `docs/`)")  # fmt: skip
    return text.replace("`benchmarks/README.md` lists", "`benchmarks/README.md` in the repository lists")


def main() -> int:
    target = ROOT / "docs" / "index.md"
    text = index_text((ROOT / "README.md").read_text())
    if "--check" in sys.argv:
        return 0 if target.read_text() == text else 1
    target.write_text(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
