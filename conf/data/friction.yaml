# Friction study (c = 0.1 kPa): source angles 20, 25, 35, 40 deg; test adds interpolated 22.5, 37.5 and
# extrapolated 17.5, 42.5 (and the pretraining angle 30). Columns 0.25-0.35 m wide and high (issue 24: 0.3 x 0.3 m at 25 positions made
# 53 of 120 test columns twins of training ones).
name: friction
vary: friction_angle
seed: 1
connectivity_radius: ${scale.connectivity_radius}
source: [20.0, 25.0, 35.0, 40.0]
interpolated: [22.5, 37.5]
extrapolated: [17.5, 42.5]
material:
  cohesion: 100.0
geometry:            # aspect ratios ~0.7-1.4 around the paper's 1; held-out columns are never twins of training ones
  width: [0.25, 0.35]
  height: [0.25, 0.35]
  x0: [0.0, 0.3]
  jitter: 0.0
splits:
  train:
    values: ${data.source}
    per_value: 12
  valid:
    values: ${data.source}
    per_value: 2
  test: {values: [17.5, 20.0, 22.5, 25.0, 30.0, 35.0, 37.5, 40.0, 42.5], per_value: 15}
# What the adaptation methods condition on (normalised on the source values) and FiLM's depth.
material_keys: [tan_phi]
film_blocks: 1
# Train trajectories kept per material (data-budget studies: 3 | 6 | 12); null: all.
n_per_material: null
# Point names of this preset's materials in the paper studies (finetune_l1_phi40 ...).
point_prefix: phi
