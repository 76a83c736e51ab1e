# Pretraining set: one material (phi = 30 deg, c = 0.1 kPa), varied column sizes and positions.
name: pretrain
vary: null
seed: 0
connectivity_radius: ${scale.connectivity_radius}
material:
  friction_angle: 30.0
  cohesion: 100.0
geometry:            # uniform ranges [low, high] in m (a single number fixes the value)
  width: [0.15, 0.35]
  height: [0.15, 0.35]
  x0: [0.0, 0.3]
  jitter: 0.0
splits:
  train: {values: null, per_value: "${scale.pretrain_columns}"}   # the paper: 26; scale=cpu: 100
  # Held-out columns are never twins of training ones (same size, whole cells apart: matgns.data.twins); 8 and 12
  # so that checkpoint choice and the verdicts rest on more than 2 columns (issue 24).
  valid: {values: null, per_value: 8}
  test: {values: null, per_value: 12}
# What the adaptation methods condition on (normalised on the source values) and FiLM's depth.
material_keys: []
film_blocks: 1
# Train trajectories kept per material (data-budget studies: 3 | 6 | 12); null: all.
n_per_material: null
