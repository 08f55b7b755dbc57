# `contact-estimator observer eval --quick`: a smoke run of the evaluation (minutes, not for
# reporting): fewer profiles, one noise level, no late starts, quick-preset models.
extends: observer_eval
profiles:
  multisine: {count: 4}
  step: {count: 1}
  ramp: {count: 1}
late_start: {count: 0}
noise: {sigmas: [0.01]}
models: {dynamics_preset: quick, pinn_preset: quick}
