# @package _global_
# Primary config of `python generate.py`: simulate an MPM dataset from a data preset.
defaults:
  - _self_
  - paths: default
  - hydra: default
  - mpm: default
  - scale: cpu
  - data: pretrain
  # experiment presets override anything above: `python generate.py experiment=smoke`
  - optional experiment: null

task_name: generate
# Parallel simulation processes (Warp CPU kernels are single-threaded, so one per core pays off).
workers: 2
# Scenes simulated together in one solver launch (amortises per-step launch overhead).
batch_size: 4
# Write the reference GNS format too (`{split}.npz` + metadata.json under the dataset's npz/ folder).
export_npz: false
# Render a GIF and a snapshot grid of the first `render_count` test (or train) trajectories.
render: false
render_count: 2
progress: true
# Sharded generation (many processes or nodes fill one dataset): `shard=i num_shards=n` simulates the fixed
# solver batches whose index % n == i into the dataset's parts/ folder and stops; once every shard is done,
# `merge=true` (same overrides otherwise) verifies every planned part (complete, sha256) and only then writes
# the split files. Every shard and the merge must use the same batch_size. Default: one process does it all.
shard: null
num_shards: 1
merge: false
# Where the dataset goes; one folder per preset and scale.
dataset_dir: ${paths.data_dir}/${data.name}_${scale.name}
