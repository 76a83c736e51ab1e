# The GNS (matgns.models.GNSConfig) and its optimiser. Sizes come from `scale` (cpu: latent 64; paper: 128).
# method pretrain: a plain GNS trained from scratch on one material.
method: pretrain
pretrained: null
max_steps: ${scale.train.max_steps}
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
  # connectivity_radius and material_dim are taken from the dataset and material_keys
optimizer:
  lr: ${scale.train.lr}
  decay_steps: ${scale.train.decay_steps}
  lr_min: 1.0e-6
validation:
  rollout_steps: ${scale.train.rollout_steps}
  one_step_frames: 16
