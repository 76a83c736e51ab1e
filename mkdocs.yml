# The docs site: `mkdocs serve` to read it, `mkdocs build --strict` as CI does (a warning or a broken link fails).
site_name: matgns
site_description: Material-conditioned graph network simulators for granular flow, with a built-in MPM
docs_dir: docs
strict: true
theme:
  name: material
  features: [navigation.sections, content.code.copy]
nav:
  - Home: index.md
  - The MPM ground truth: mpm.md
  - The GNS: gns.md
  - Adaptation methods: adaptation.md
  - Sweeps and studies: sweeps.md
  - The paper's findings: findings.md
  - Training speed: speed.md
  - Reliability: reliability.md
  - Scale-out: scale-out.md
  - Architecture: architecture.md
  - API reference: api.md
markdown_extensions:
  - tables
  - admonition
  - toc:
      permalink: true
plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: [src]
          options:
            docstring_style: null      # prose docstrings (why, not a parameter list): shown as written
            show_source: false
            show_root_heading: true
            members_order: source
            filters: ["!^_"]
exclude_docs: |
  make_index.py
  make_figures.py
validation:
  omitted_files: info
  absolute_links: info
  unrecognized_links: warn
  anchors: info
