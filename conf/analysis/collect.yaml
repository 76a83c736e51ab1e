# One table (CSV + Markdown) of a sweep's runs: python analyze.py analysis=collect sweep_dir=outputs/<task>/multiruns/<time>
# (sweep_dir=last: the newest multirun folder). A row per job: its overrides, parameter counts, time and metrics.
name: collect
