# The previous round's default study (docs/results/rerun): the full default grid with the training
# schedule of issue 4 as it was (preset null: 1000 L-BFGS iterations, no restart), instead of the
# preset `converged` of config/study.yaml. Run:
#   contact-estimator study --config config/study.lbfgs1000.yaml --out reports/lbfgs1000
extends: study
label: 'previous default: 1000 L-BFGS iterations, no restart (training preset null)'
training:
  preset: null
