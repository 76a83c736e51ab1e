"""Tasks: what each root entry script runs once Hydra has composed its config (the only layer that reads one)."""
