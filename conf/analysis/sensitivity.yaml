# Parameter-update sensitivity of a full fine-tuning: python analyze.py analysis=sensitivity \
#   analysis.pretrained=PATH analysis.finetuned=PATH   (best / last: the newest pretrain / finetune run)
name: sensitivity
pretrained: best
finetuned: best
share: 0.85
