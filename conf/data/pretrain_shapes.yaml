# Held-out column shapes of the pretraining material (phi = 30 deg, c = 0.1 kPa): aspect ratios H0 / L0 from 0.5
# to 2, every column away from the wall (x0 >= 0.4 m; the pretraining columns start at x0 <= 0.3 m). Test split only:
# `python evaluate.py data=pretrain_shapes ckpt_path=...` (README "A usable cpu-scale GNS").
name: pretrain_shapes
vary: null
seed: 1
connectivity_radius: ${scale.connectivity_radius}
material:
  friction_angle: 30.0
  cohesion: 100.0
geometry:
  width: [0.15, 0.35]
  height: [0.15, 0.35]
  x0: [0.4, 0.5]
  jitter: 0.0
splits:
  test:
    values: null
    per_value: 1
    shapes:            # width x height at x0 (m): H0 / L0 = 0.5, 1, 1.5, 2, 2
      # (0.30 x 0.15 m and 0.20 x 0.20 m at x0 = 0.40 m were twins of pretraining columns 92 and 77 at cpu scale:
      # the same size a whole number of cells over, matgns.data.twins)
      - {width: 0.325, height: 0.1625, x0: 0.40}
      - {width: 0.20, height: 0.20, x0: 0.4125}
      - {width: 0.20, height: 0.30, x0: 0.45}
      - {width: 0.15, height: 0.30, x0: 0.50}
      - {width: 0.175, height: 0.35, x0: 0.45}
material_keys: []
film_blocks: 1
n_per_material: null
