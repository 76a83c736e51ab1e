# Beyond the paper (its stated future work): friction angle and cohesion varied together, so kappa is a vector
# (norm(tan phi), norm(c)). A small grid: four corners and the centre as sources, two interpolated and two
# extrapolated points in the test split. Values are [friction angle (deg), cohesion (Pa)].
name: friction_cohesion
vary: [friction_angle, cohesion]
seed: 3
connectivity_radius: ${scale.connectivity_radius}
source: [[20.0, 0.0], [20.0, 1000.0], [40.0, 0.0], [40.0, 1000.0], [30.0, 500.0]]
interpolated: [[25.0, 250.0], [35.0, 750.0]]
extrapolated: [[15.0, 0.0], [45.0, 1250.0]]
material: {}
geometry:            # held-out columns are never twins of training ones (matgns.data.twins)
  width: [0.25, 0.35]
  height: [0.25, 0.35]
  x0: [0.0, 0.3]
  jitter: 0.0
splits:
  train:
    values: ${data.source}
    per_value: 6
  valid:
    values: ${data.source}
    per_value: 1
  test:
    values: [[15.0, 0.0], [20.0, 0.0], [25.0, 250.0], [30.0, 500.0], [35.0, 750.0], [40.0, 1000.0], [45.0, 1250.0]]
    per_value: 4
# What the adaptation methods condition on (normalised on the source values) and FiLM's depth.
material_keys: [tan_phi, cohesion]
film_blocks: 5
# Train trajectories kept per material (data-budget studies: 3 | 6 | 12); null: all.
n_per_material: null
