# Finding C5 (conf/experiment/findings_cohesion.yaml): FiLM (blocks 1-5), the multi-task baseline and the
# pretrained (shipped) model on the test trajectories of every cohesion: sources, interpolated 0.625 / 1.125 and
# extrapolated 0.375 / 1.375 kPa. python analyze.py analysis=findings_cohesion
name: materials
methods:
  pretrained: shipped
  FiLM:
    - ${paths.log_dir}/studies/findings_cohesion_${scale.name}/film_s42
    - ${paths.log_dir}/studies/findings_cohesion_${scale.name}/film_s43
    - ${paths.log_dir}/studies/findings_cohesion_${scale.name}/film_s44
  baseline:
    - ${paths.log_dir}/studies/findings_cohesion_${scale.name}/baseline_s42
    - ${paths.log_dir}/studies/findings_cohesion_${scale.name}/baseline_s43
    - ${paths.log_dir}/studies/findings_cohesion_${scale.name}/baseline_s44
  # the continued-training control (issue 25): the shipped model trained as long again on its own 30 deg, 0.1 kPa
  # data, every weight trainable (conf/experiment/findings_friction.yaml, points continued_s{seed}; FiLM's budget)
  continued training:
    - ${paths.log_dir}/studies/findings_friction_${scale.name}/continued_s42
    - ${paths.log_dir}/studies/findings_friction_${scale.name}/continued_s43
    - ${paths.log_dir}/studies/findings_friction_${scale.name}/continued_s44
study_dir: null
study_methods: {}
# analyse only these labels of the methods (null: all): a part of a long analysis, run on its own
only: null
split: test
per_material: null   # every test column of a material (15; issue 25: 3 of 15 made the quartiles an interpolation)
max_frames: null
one_step_frames: null   # every frame: the paper's test loss (16 sampled frames can be dominated by one impact)
horizon: 95               # a whole cpu-scale trajectory: 100 frames, 6 of them inputs (paper scale: set it)
qualitative_material: null
times: [0.5, 1.0, 2.0, 3.0]
wall_projection: true
