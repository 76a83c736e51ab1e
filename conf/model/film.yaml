# FiLM conditioning of a frozen pretrained GNS on kappa (the data preset's material_keys): layers 2 and 3 of the
# edge and node MLPs of the first `film.blocks` blocks (data presets: 1 for friction, 5 for cohesion).
defaults:
  - gns
method: film
pretrained: best
max_steps: ${scale.train.adapt_max_steps}
batch_size: ${scale.train.adapt_batch_size}
film:
  blocks: ${data.film_blocks}
  cond_hidden: 64
  film_hidden: 64
optimizer:
  lr: 1.0e-3
