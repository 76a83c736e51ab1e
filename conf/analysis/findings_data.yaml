# Finding C7 (conf/experiment/findings_data.yaml): FiLM from 4 columns per source cohesion against the multi-task
# baseline from all 12 (C5's models) and from 4, with FiLM from 12 (C5's) and the pretrained (shipped) model, on
# every test column of every cohesion. python analyze.py analysis=findings_data data=cohesion
name: materials
methods:
  pretrained: shipped
  FiLM 4 per material:
    - ${paths.log_dir}/studies/findings_data_${scale.name}/film_n4_s42
    - ${paths.log_dir}/studies/findings_data_${scale.name}/film_n4_s43
    - ${paths.log_dir}/studies/findings_data_${scale.name}/film_n4_s44
  baseline 12 per material:
    - ${paths.log_dir}/studies/findings_cohesion_${scale.name}/baseline_s42
    - ${paths.log_dir}/studies/findings_cohesion_${scale.name}/baseline_s43
    - ${paths.log_dir}/studies/findings_cohesion_${scale.name}/baseline_s44
  baseline 4 per material:
    - ${paths.log_dir}/studies/findings_data_${scale.name}/baseline_n4_s42
    - ${paths.log_dir}/studies/findings_data_${scale.name}/baseline_n4_s43
    - ${paths.log_dir}/studies/findings_data_${scale.name}/baseline_n4_s44
  FiLM 12 per material:
    - ${paths.log_dir}/studies/findings_cohesion_${scale.name}/film_s42
    - ${paths.log_dir}/studies/findings_cohesion_${scale.name}/film_s43
    - ${paths.log_dir}/studies/findings_cohesion_${scale.name}/film_s44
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
