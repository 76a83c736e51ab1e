# Compute-time table: training wall time and epochs of the runs (their train_summary.json under study_dir, or
# all of outputs/), and one MPM trajectory against one GNS rollout of the same scene on this machine.
# python analyze.py analysis=timing data=friction analysis.checkpoint=film:best
name: timing
study_dir: null
checkpoint: film:best
