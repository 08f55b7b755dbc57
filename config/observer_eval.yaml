# Held-out evaluation set of the online observer (`contact-estimator observer eval`; quick variant
# config/observer_eval.quick.yaml). Nothing in it is used for training or for choosing Q/R: the
# models are trained on the paper push (config/dataset.yaml forcing, 5 s) of the training
# materials, and the observer's defaults were chosen on training data (observer/process.py).
seed: 2024
time:
  t_end: 30.0              # long horizons
  dt: 0.01                 # 100 Hz
profiles:                  # forcing shift (F_ext in N)
  multisine:               # offset + sum_i A_i sin(2 pi f_i t + phi_i), random phases
    count: 20
    offset: [30.0, 250.0]
    n_terms: [2, 5]
    frequency: [0.1, 3.0]  # log-uniform, Hz
    amplitude: [0.3, 1.2]  # sum of the amplitudes / offset
  step:                    # staircases: a new level every dwell, `rise` s ramps between levels
    count: 3
    level: [20.0, 400.0]
    dwell: [1.0, 4.0]
    rise: 0.02
  ramp:                    # piecewise-linear ramps
    count: 3
    first: [0.0, 100.0]
    level: [0.0, 400.0]
    segment: [2.0, 6.0]
contact:                   # contact starting mid-stream: F = 0 (zero state) before t_contact
  t_contact: [0.5, 3.0]
  rise: 0.2                # s, C2 fade-in of the push (a 100 Hz force topic resolves it)
late_start:                # filters that start mid-contact from an unknown state (z = 0)
  count: 6                 # the first multisine profiles, LuGre data, sigma 0.01
  at: 10.0                 # s
materials:
  # every profile runs on one held-out and one training material, each in rotation
  held_out: [material_3, material_6, material_9, outside_1, outside_2, outside_3, outside_4]
  training: [material_1, material_2, material_4, material_5, material_7, material_8, material_10]
  # outside every range of the table (k 1000-15000, c_n 40-200, sigma0 80-700, mu 0.3-0.8,
  # v_s 0.002-0.015); outside_4 breaks the table's c_n-vs-k trend (its learned prior is far off)
  outside:
    - {name: outside_1, k: 500.0, c_n: 25.0, sigma0: 50.0, mu: 0.25, v_s: 0.0200}
    - {name: outside_2, k: 20000.0, c_n: 260.0, sigma0: 900.0, mu: 0.90, v_s: 0.0010}
    - {name: outside_3, k: 30000.0, c_n: 300.0, sigma0: 1000.0, mu: 0.85, v_s: 0.0015}
    - {name: outside_4, k: 3000.0, c_n: 160.0, sigma0: 300.0, mu: 0.50, v_s: 0.0050}
noise:
  sigmas: [0.01, 0.02]     # relative noise (sigma x channel std), independent draws
worlds:                    # ground truth of each data world: a dataset config (its physics.unmodelled); null: left out
  none: dataset
  quadratic: dataset.quadratic
  hunt_crossley: dataset.hunt_crossley
initial_damping: [1.3, 0.7]   # classical EKF's initial damping guess / c_n, alternating
observer:
  channels: [delta, v]     # z unmeasured in every filter
  c_prior_std: 0.3         # prior 1 sigma of log(c / c_prior)
  b_prior_std: 0.3         # prior 1 sigma of the log scale of the learned effect (b2, b3, residual)
  nis_alpha: 1.0e-3
  prior_check_sd: 1.0      # prior check threshold of every adapting filter (the node's prior_check_sd; 0 = off)
# The reachable verdict beside the strict one (observer/targets.py): a failing case does not count
# there when the floor (true model) fails the limit too and the learned observer is within 1.1x of
# it, or, in the comparisons between two estimators, when the learned F_n error is at most this
# fraction of the raw error (there the ratio compares noise draws). The strict verdict counts all.
negligible_error: 0.01
truth_substeps: 10         # fixed-step RK4 substeps per sample of the ground truth (1 ms)
models:                    # what `observer eval` trains when no checkpoint is given
  dynamics_preset: paper
  pinn_preset: demo
  noise: 0.01
  seed: 1
plots: [multisine00, step00, ramp00]   # profiles plotted (first case of each)
