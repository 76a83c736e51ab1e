# Layer-restricted fine-tuning of a pretrained GNS: only the blocks chosen by `ablation` train
# (`python train.py -m ablation.layers=1,2,10`: conf/ablation/layers.yaml selects this model and data=friction).
defaults:
  - gns
method: finetune
# A checkpoint path, or best / last of the newest pretraining run (outputs/pretrain).
pretrained: best
max_steps: ${scale.train.adapt_max_steps}
batch_size: ${scale.train.adapt_batch_size}
optimizer:
  lr: 1.0e-4
