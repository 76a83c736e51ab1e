# Finding C1 (conf/experiment/findings_layers.yaml): every fine-tuning depth of the study against the pretrained
# model (the shipped one), on test trajectories of the materials the study fine-tuned on (box plots, table, energy
# curves). python analyze.py analysis=findings_layers material=[20,35,40]
# Its continued-training control is trained by experiment=findings_friction (points continued_s*) or
# benchmarks/findings_gate.py, which trains both the gate's points and the control.
name: materials
methods:
  pretrained: shipped
  # the continued-training control (issue 25): the shipped model trained as long again on its own 30 deg data, every
  # weight trainable (conf/experiment/findings_friction.yaml, points continued_s{seed})
  continued training:
    - ${paths.log_dir}/studies/findings_friction_${scale.name}/continued_s42
    - ${paths.log_dir}/studies/findings_friction_${scale.name}/continued_s43
    - ${paths.log_dir}/studies/findings_friction_${scale.name}/continued_s44
study_dir: ${paths.log_dir}/studies/findings_layers_${scale.name}
# label -> point of the study ({prefix}: the preset's point_prefix, {m}: the material)
seeds: [42, 43, 44]   # the study's training seeds (conf/experiment/findings_layers.yaml)
study_methods:
  first 1: finetune_l1_{prefix}{m}_s{seed}
  first 2: finetune_l2_{prefix}{m}_s{seed}
  first 3: finetune_l3_{prefix}{m}_s{seed}
  first 5: finetune_l5_{prefix}{m}_s{seed}
  first 10: finetune_l10_{prefix}{m}_s{seed}
  block 5 alone: finetune_b4_{prefix}{m}_s{seed}
  block 10 alone: finetune_b9_{prefix}{m}_s{seed}
# analyse only these labels of the methods (null: all): a part of a long analysis, run on its own
only: null
split: test
per_material: null   # every test column of a material (15; issue 25: 3 of 15 made the quartiles an interpolation)
max_frames: null
one_step_frames: null   # every frame: the paper's test loss (16 sampled frames can be dominated by one impact)
horizon: 95               # a whole cpu-scale trajectory: 100 frames, 6 of them inputs (paper scale: set it)
qualitative_material: null
times: [0.5, 1.0, 2.0, 3.0]
# the cpu-scale pretrained model pushes particles through the walls (README "A usable cpu-scale GNS"): clamp them
# into the box, so every model is compared over the whole 1 s; survived_steps without it are in evaluate.py's runs
wall_projection: true
