# Finding C2's gate (conf/experiment/findings_sensitivity.yaml): the fine-tuning of every weight at 40 deg against
# the pretrained (shipped) model and the continued-training control, on every test column at 40 deg: an update
# is worth reading only if it helps. python analyze.py analysis=findings_sensitivity data=friction material=40
# With C1 collected, its pretrained and control rows at 40 deg are the same models on the same columns
# (benchmarks/findings.py BORROWED): add "analysis.only=[all weights]" to analyse only the fine-tunings.
name: materials
methods:
  pretrained: shipped
  all weights:
    - ${paths.log_dir}/studies/findings_sensitivity_${scale.name}/finetune_all_phi40_s42
    - ${paths.log_dir}/studies/findings_sensitivity_${scale.name}/finetune_all_phi40_s43
    - ${paths.log_dir}/studies/findings_sensitivity_${scale.name}/finetune_all_phi40_s44
  # the continued-training control (issue 25): the shipped model trained as long again on its own 30 deg data, every
  # weight trainable (conf/experiment/findings_friction.yaml, points continued_s{seed})
  continued training:
    - ${paths.log_dir}/studies/findings_friction_${scale.name}/continued_s42
    - ${paths.log_dir}/studies/findings_friction_${scale.name}/continued_s43
    - ${paths.log_dir}/studies/findings_friction_${scale.name}/continued_s44
study_dir: null
study_methods: {}
# analyse only these labels of the methods (null: all): a part of a long analysis, run on its own
only: null
split: test
per_material: null   # every test column of a material (15)
max_frames: null
one_step_frames: null   # every frame: the paper's test loss
horizon: 95
qualitative_material: null
times: [0.5, 1.0, 2.0, 3.0]
wall_projection: true
