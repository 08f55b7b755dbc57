# Sensitivity study (not the default): the physics loss weight (loss.physics.weight in
# config/training.yaml, our choice, not the paper's) lowered from 100 to 10, on the interpolation
# conditions, data-only against PINN with the paper's collocation. Motivation: in the default study
# the sparse PINN [paper] did not fit in 2 of 3 seeds (stage 1 early-stops on a plateau, and with
# weight 100 L-BFGS stops after a failed line search). Run:
#   contact-estimator study --config config/study.physics_weight10.yaml --out reports/physics_weight10
extends: study
label: 'sensitivity: physics loss weight 10 (default 100), interpolation, PINN [paper] vs data-only'
grid:
  densities: [dense, sparse]
  noise: [0.01, 0.02]
  scopes: [interp]
  methods: [data, pinn]
  collocation: [paper]
  seeds: [0, 1, 2]
ude:
  conditions: []
training:
  preset: null             # the schedule its committed run (docs/results/physics_weight10) had, the
                           # default before the preset `converged` (config/study.lbfgs1000.yaml)
  overrides: {runtime: {threads: 1}, loss: {physics: {weight: 10.0}}}
figures:
  condition: {density: sparse, noise: 0.01, scope: interp}
classical:
  methods: []              # the classical rows do not depend on the physics weight: see the default study
