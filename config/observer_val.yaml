# Validation set of the observer (`contact-estimator observer eval --config config/observer_val.yaml`):
# for choosing the observer's settings (e.g. observer.b_prior_std) without looking at the held-out
# evaluation set config/observer_eval.yaml. Everything that is drawn is drawn anew (seed: profiles,
# contact times, noise), and its materials outside the table (outside its ranges or off its c_n-k
# trend) are others than the evaluation's; the models and the training materials are the same.
extends: observer_eval
seed: 7311
late_start: {count: 0}
materials:
  held_out: [material_3, material_6, material_9, outside_5, outside_6, outside_7, outside_8]
  outside:
    - {name: outside_5, k: 700.0, c_n: 70.0, sigma0: 120.0, mu: 0.35, v_s: 0.0100}
    - {name: outside_6, k: 25000.0, c_n: 180.0, sigma0: 800.0, mu: 0.70, v_s: 0.0020}
    - {name: outside_7, k: 6000.0, c_n: 30.0, sigma0: 400.0, mu: 0.60, v_s: 0.0080}
    - {name: outside_8, k: 18000.0, c_n: 350.0, sigma0: 600.0, mu: 0.45, v_s: 0.0012}
plots: []
