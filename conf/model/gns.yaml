# The GNS (matgns.models.GNSConfig) and its optimiser. Sizes come from `scale` (cpu: latent 64; paper: 128).
# method pretrain: a plain GNS trained from scratch on one material.
method: pretrain
# null: from scratch. A checkpoint (path, run folder, best or last): a warm start from its network weights with a
# fresh optimiser and learning-rate schedule, so scale.train.lr and decay_steps hold from step 0 (a resume by
# ckpt_path restores the old rates; issue 24's learning-rate lever). Same model sizes and dataset facts required.
pretrained: null
max_steps: ${scale.train.max_steps}
# passes over the training samples instead of max_steps (null: max_steps; the paper adapts for 25 epochs): the
# steps are logged (tasks/train.epoch_steps); a single-stage method only (not model=baseline)
epochs: null
batch_size: ${scale.train.batch_size}   # graphs per step (loader.batch_size)
# torch.compile every interaction block (GNS.compile_blocks); scale=cpu: true
compile: ${scale.compile}
net:
  dim: 2
  latent_dim: ${scale.model.latent_dim}
  hidden_dim: ${scale.model.latent_dim}
  mlp_hidden_layers: 2
  num_message_passing: ${scale.model.num_message_passing}
  num_particle_types: 9
  type_embedding_dim: 16
  noise_std: ${scale.model.noise_std}   # random-walk velocity noise (reference 6.7e-4; see scale/cpu.yaml)
  max_neighbors: 128
  boundary_range: ${scale.model.boundary_range}   # wall features' range (null: the connectivity radius, as the reference)
  wall_nodes: false   # true: walls also as kinematic nodes at each near particle's closest wall point (issue 24 lever)
  # connectivity_radius and material_dim are taken from the dataset and material_keys
# Push-forward training (Brandstetter, Worrall and Welling 2022): on this share of the steps the model is first
# rolled `steps` frames forward without gradient from the ground truth `steps` frames earlier, and learns the target
# frame from its own rolled inputs, i.e. to correct its own rollout error. 0: the reference one-step training.
pushforward:
  probability: ${scale.train.pushforward}
  steps: 1
# Mirror augmentation: this share of the training samples is reflected about the box's vertical mid-plane
# (x -> x_lo + x_hi - x), which leaves a granular flow in a box under vertical gravity a true flow. 0: none.
mirror: ${scale.train.mirror}
optimizer:
  lr: ${scale.train.lr}
  decay_steps: ${scale.train.decay_steps}
  lr_min: 1.0e-6
validation:
  rollout_steps: ${scale.train.rollout_steps}
  one_step_frames: 16
