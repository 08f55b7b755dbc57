# The full default study with the `converged` training preset (config/training.converged.yaml:
# L-BFGS up to 5000 iterations with restarts after a float32 stall, instead of 1000 and none).
# Measured on the single-material comparison (docs/bench/bench_single_material.json): on dense data
# it closes the per-material gap to a single-material PINN; the cost is ~1.6x the training time.
# The candidate for the next default round: expect ~1.6-2.5x the default study's 416 min of summed
# cell time. Run:
#   contact-estimator study --config config/study.converged.yaml --out docs/results/converged
# (in progress: the finished cells are committed there; the same command resumes)
extends: study
label: 'L-BFGS to convergence (training preset converged): the full default grid'
training:
  preset: converged
