# The factorial study of issue 5 (variants of this file: config/study.quick.yaml, the `--quick`
# smoke run; config/study.physics_weight10.yaml, a sensitivity study): `contact-estimator study [--config config/study.yaml] [--quick]
# [--workers N] [--address auto|HOST:PORT] --out reports/<name>/`.
#
# A *cell* is one trained model: (density, noise, scope, method, collocation, seed). Every cell builds
# its dataset with dataset.build_dataset(ground_truth, density, noise, scope, seed) from one synthetic
# ground truth (dataset.synthetic_contact_data of config/materials.yaml, computed once per study), so
# the noise is fresh per seed and identical across the methods of one seed.
grid:
  densities: [dense, sparse]
  noise: [0.01, 0.02]
  scopes: [interp, extrap]
  methods: [data, pinn, pinn_penalty]
  # Collocation options for the physics methods (data-only has none): `paper` = residuals at the
  # training timestamps only; `dense` = also at every unlabeled timestamp of every material.
  collocation: [paper, dense]
  seeds: [0, 1, 2]

# UDE parameter recovery (paper Table 7, Fig. 3): a UDE is trained in each listed condition, for each
# collocation option and seed of the grid; c_n is recovered for all 10 materials (trained and zero-shot).
ude:
  conditions:
    - {density: dense, noise: 0.01, scope: interp}
  collocation: [paper, dense]
  v_range: [-0.3, 0.3]     # c_n_hat = least-squares slope of g(v) over this range [m/s]
  v_points: 61

# Training configuration: config/training.yaml, then the named preset (null: the full schedule of
# issue 4), then `overrides` deep-merged on top.
training:
  preset: null
  # one torch thread per cell (workers run in parallel; results depend on the thread count)
  overrides: {runtime: {threads: 1}}

evaluation:
  residual_dt: 0.01        # central-difference step of the evaluation residuals [s] (as in training)
  # violations: |F_t| > mu |F_n| + epsilon with the data's epsilon (physics.cone_epsilon of config/dataset.yaml)
  # Material groups of Table 3: the held-out materials are those with split zero_shot in materials.yaml.

# Figures 2, 4, 5 (zero-shot trajectories) use the models of this condition and seed.
figures:
  condition: {density: sparse, noise: 0.01, scope: interp}
  collocation: paper
  seed: 0
  dpi: 120

workers: 2                 # cells at once on this machine (embedded Ray CPUs / local processes), 1 torch thread each
gpu_share: 0.5             # with --device cuda: the share of a GPU each cell asks Ray for
label: null                # a line shown at the top of report.md (variants set it)
dataset_config: null       # a variant/overrides file of config/dataset.yaml (null: the default)
materials_config: materials  # the material table (a name under config/ or a path)

# Verdict rules (claim by claim, computed from the measured numbers; see study_report.py).
verdict:
  # physics helps most when sparse: PINN's relative delta-MAE gain over data-only (interp conditions)
  sparse_gain_min: 0.0            # reproduced: gain(sparse) > gain(dense) and gain(sparse) > this
  # penalty: violation reduction PINN -> PINN+penalty [%] and delta-MAE cost [%]
  penalty_reduction_reproduced: 50.0   # >= this (the paper's band is 58-68 %) and cost <= max cost
  penalty_reduction_partly: 20.0
  penalty_max_cost_pct: 10.0
  # zero-shot: normalized delta-MAE of held-out materials relative to the regular ones
  zero_shot_gap_reproduced: 0.05  # gap <= 5 % (the paper's claim)
  zero_shot_gap_partly: 0.25
  # temporal extrapolation: physics "does not help" if PINN's gain over data-only in extrap <= this
  extrap_gain_reproduced: 0.05
  extrap_gain_partly: 0.20
  # UDE: relative c_n error bound of the paper [fraction]
  ude_rel_err_max: 0.163

# The paper's published numbers, as far as the issues state them. Cells the issues do not give are
# written 'n/a (not in issue)' in the report; nothing here is invented.
paper:
  penalty_violation_reduction_pct: [58.0, 68.0]
  zero_shot_within_pct: 5.0
  ude_c_n_rel_err_pct: [1.2, 16.3]
  residual_weights: {r1: 1.0, r2: 0.25, r3: 0.35}
  claims:
    sparse: physics helps most when data are sparse
    penalty: the friction-cone penalty cuts violations by 58-68 % at a small accuracy cost
    zero_shot: zero-shot materials are predicted within 5 % of the regular materials
    extrap: physics does not help temporal extrapolation
    ude: the UDE recovers c_n within 1.2-16.3 %
