# Training preset `converged` (`--preset converged`): the paper configuration with L-BFGS run to
# convergence: up to 5000 iterations, a round that stalls on tolerance_change (its line search at
# float32 resolution) restarted with a fresh history, at most 10 times.
# Measured (bench single_material, seed 0, 1 thread, docs/bench/bench_single_material.json): on
# dense data our one all-materials PINN is then no worse than a single-material DeepXDE-style
# PINN on every training material, at 2.37x the paper configuration's training time (dense data,
# the paper preset trained in the same process; an earlier cross-run comparison gave ~1.6x).
# On seeds 1-4 it is 5, 4, 5 and 1 of 7 training materials (22 of 35 over seeds 0-4).
# The study's preset (config/study.yaml: training.preset converged; its committed run is
# docs/results/converged). `contact-estimator train` without --preset runs the paper configuration
# (1000 iterations, no restart).
extends: training
preset: converged
schedule:
  stage3: {max_iter: 5000, restarts: 10}
