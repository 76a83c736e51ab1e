name: ci
on:
  push:
    branches: [main]
  pull_request:
jobs:
  test:
    runs-on: ubuntu-latest
    timeout-minutes: 60
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
      - name: lint
        run: pip install ruff && ruff check .
      # The same script as the project's own CI: fresh venv, the README's set-up and test commands.
      - name: set-up and tests
        run: bash .ci/run
