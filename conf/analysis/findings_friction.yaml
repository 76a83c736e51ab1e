# Finding C4 (conf/experiment/findings_friction.yaml): FiLM, the first-block fine-tunings (one per source angle,
# evaluated on their own angle), the multi-task baseline and the pretrained (shipped) model on the test
# trajectories of every friction angle: sources, interpolated 22.5 / 37.5 and extrapolated 17.5 / 42.5 deg (box
# plots, table, energy curves). python analyze.py analysis=findings_friction
name: materials
methods:
  pretrained: shipped
  # one checkpoint per training seed (the studies train 3)
  first block:
    20:
      - ${paths.log_dir}/studies/findings_layers_${scale.name}/finetune_l1_phi20_s42
      - ${paths.log_dir}/studies/findings_layers_${scale.name}/finetune_l1_phi20_s43
      - ${paths.log_dir}/studies/findings_layers_${scale.name}/finetune_l1_phi20_s44
    25:
      - ${paths.log_dir}/studies/findings_friction_${scale.name}/finetune_l1_phi25_s42
      - ${paths.log_dir}/studies/findings_friction_${scale.name}/finetune_l1_phi25_s43
      - ${paths.log_dir}/studies/findings_friction_${scale.name}/finetune_l1_phi25_s44
    35:
      - ${paths.log_dir}/studies/findings_layers_${scale.name}/finetune_l1_phi35_s42
      - ${paths.log_dir}/studies/findings_layers_${scale.name}/finetune_l1_phi35_s43
      - ${paths.log_dir}/studies/findings_layers_${scale.name}/finetune_l1_phi35_s44
    40:
      - ${paths.log_dir}/studies/findings_layers_${scale.name}/finetune_l1_phi40_s42
      - ${paths.log_dir}/studies/findings_layers_${scale.name}/finetune_l1_phi40_s43
      - ${paths.log_dir}/studies/findings_layers_${scale.name}/finetune_l1_phi40_s44
  FiLM:
    - ${paths.log_dir}/studies/findings_friction_${scale.name}/film_s42
    - ${paths.log_dir}/studies/findings_friction_${scale.name}/film_s43
    - ${paths.log_dir}/studies/findings_friction_${scale.name}/film_s44
  baseline:
    - ${paths.log_dir}/studies/findings_friction_${scale.name}/baseline_s42
    - ${paths.log_dir}/studies/findings_friction_${scale.name}/baseline_s43
    - ${paths.log_dir}/studies/findings_friction_${scale.name}/baseline_s44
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
wall_projection: true     # as analysis=findings_layers: every model compared over the whole 1 s
