#!/usr/bin/env bash
# The long pretraining of issue 24 (today's recipe on the fixed ground truth: 110,000 steps of 8 columns = 10x the
# shipped model's 88K samples). Run folder outside the work tree; resumable on any machine:
#   - the run folder's own last.ckpt when it exists (a rerun on the same machine, auto_resume),
#   - else this folder's committed last.ckpt (a fresh machine: copy of the run's state at the last commit).
# Numerics are set explicitly (float32, eager): scale.precision/compile=auto would pick bf16 + compile on a CPU
# with native bfloat16 and change them mid-run. Extra arguments are passed on (e.g. trainer=ddp_cpu is NOT
# equivalent: keep the command as it is for the whole run).
#   nohup nice bash checkpoints/pretrain_long/run.sh >> ~/runs/pretrain_long.log 2>&1 &
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
run_dir="${MATGNS_LONG_RUN_DIR:-$HOME/runs/pretrain_long}"
resume=()
if [ ! -f "$run_dir/checkpoints/last.ckpt" ] && [ -f "$here/last.ckpt" ]; then
  resume=("ckpt_path=$here/last.ckpt")
fi
cd "$repo"
exec python train.py scale.train.max_steps=110000 scale.train.decay_steps=110000 \
  scale.precision=32-true scale.compile=false \
  hydra.run.dir="$run_dir" progress=false \
  +callbacks.snapshots._target_=lightning.pytorch.callbacks.ModelCheckpoint \
  +callbacks.snapshots.dirpath="$run_dir/snapshots" \
  +callbacks.snapshots.every_n_train_steps=5500 +callbacks.snapshots.save_top_k=-1 \
  "+callbacks.snapshots.filename='step-{step}'" +callbacks.snapshots.auto_insert_metric_name=false \
  +callbacks.snapshots.save_last=false \
  +callbacks.snapshots.enable_version_counter=false "${resume[@]}" "$@"
