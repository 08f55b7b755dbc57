# `contact-estimator study --quick`: this variant over config/study.yaml (or over the --config file).
# A tiny grid (1 seed, sparse, both scopes so every table has cells), the training preset `quick`
# (few epochs): a few minutes on 2 cores.
extends: study
grid:
  densities: [sparse]
  noise: [0.01]
  scopes: [interp, extrap]
  methods: [data, pinn, pinn_penalty, pinn_hard]
  collocation: [paper]
  seeds: [0]
ude:
  conditions:
    - {density: sparse, noise: 0.01, scope: interp}
  collocation: [paper]
training:
  preset: quick
figures:
  condition: {density: sparse, noise: 0.01, scope: interp}
  dpi: 60
