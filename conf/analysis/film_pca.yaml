# PCA of FiLM's (gamma, beta) over a continuous material sweep: python analyze.py analysis=film_pca data=cohesion
# analysis.checkpoint=film:best (or a run folder / .ckpt). Values in the preset's units (deg, Pa).
name: film_pca
checkpoint: film:best
sweep_values: null   # explicit sweep values; null: `count` values over the source range widened by `extend`
count: 21
extend: 0.25         # fraction of the source range added on each side (the sweep goes beyond the sources)
split: valid
trajectories: 2      # particle states from the first trajectories of the split ...
frames: 4            # ... at evenly spaced frames
rows_per_state: 32   # particles / edges kept per state (the same rows for every material value)
