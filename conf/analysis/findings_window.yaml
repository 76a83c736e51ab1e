# Finding C3 (conf/experiment/findings_window.yaml): the first block fine-tuned at 40 deg on the early window (at
# equal steps and at equal epochs) against the full window (experiment=findings_layers), the pretrained (shipped)
# model and the continued-training control, on every 40 deg test column.
# python analyze.py analysis=findings_window data=friction material=40
name: materials
methods:
  pretrained: shipped
  early window:
    - ${paths.log_dir}/studies/findings_window_${scale.name}/early_s42
    - ${paths.log_dir}/studies/findings_window_${scale.name}/early_s43
    - ${paths.log_dir}/studies/findings_window_${scale.name}/early_s44
  early window, equal epochs:
    - ${paths.log_dir}/studies/findings_window_${scale.name}/early_epochs_s42
    - ${paths.log_dir}/studies/findings_window_${scale.name}/early_epochs_s43
    - ${paths.log_dir}/studies/findings_window_${scale.name}/early_epochs_s44
  full window:
    - ${paths.log_dir}/studies/findings_layers_${scale.name}/finetune_l1_phi40_s42
    - ${paths.log_dir}/studies/findings_layers_${scale.name}/finetune_l1_phi40_s43
    - ${paths.log_dir}/studies/findings_layers_${scale.name}/finetune_l1_phi40_s44
  # the continued-training control (conf/experiment/findings_friction.yaml, points continued_s{seed})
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
horizon: 95               # a whole cpu-scale trajectory: 100 frames, 6 of them inputs (paper scale: set it)
qualitative_material: null
times: [0.5, 1.0, 2.0, 3.0]
wall_projection: true     # as analysis=findings_layers: every model compared over the whole 1 s
