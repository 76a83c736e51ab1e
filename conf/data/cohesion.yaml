# Cohesion study (phi = 0): source c 0.5, 0.75, 1.0, 1.25 kPa; interpolated 0.625, 1.125; extrapolated
# 0.375, 1.375 kPa. Columns 0.25-0.35 m wide and high (issue 24: 0.3 x 0.3 m at 25 positions made
# 53 of 120 test columns twins of training ones). Values in Pa.
name: cohesion
vary: cohesion
seed: 2
connectivity_radius: ${scale.connectivity_radius}
source: [500.0, 750.0, 1000.0, 1250.0]
interpolated: [625.0, 1125.0]
extrapolated: [375.0, 1375.0]
material:
  friction_angle: 0.0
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
  test: {values: [375.0, 500.0, 625.0, 750.0, 1000.0, 1125.0, 1250.0, 1375.0], per_value: 15}
# What the adaptation methods condition on (normalised on the source values) and FiLM's depth.
material_keys: [cohesion]
film_blocks: 5
# Train trajectories kept per material (data-budget studies: 3 | 6 | 12); null: all.
n_per_material: null
# Point names of this preset's materials in the paper studies (finetune_l1_c1000 ...).
point_prefix: c
