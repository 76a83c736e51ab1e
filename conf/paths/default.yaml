# Paths (lightning-hydra-template convention). PROJECT_ROOT is set by the entry scripts to the repository root.
root_dir: ${oc.env:PROJECT_ROOT,.}
data_dir: ${paths.root_dir}/data
log_dir: ${paths.root_dir}/outputs
# Hydra's output folder for this run (logs, the composed config).
output_dir: ${hydra:runtime.output_dir}
# Caches the user controls (Warp's compiled kernels), never the home folder.
cache_dir: ${paths.root_dir}/.cache
