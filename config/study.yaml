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
  methods: [data, pinn, pinn_penalty, pinn_hard]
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

# Training configuration: config/training.yaml, then the named preset, then `overrides` deep-merged
# on top. The default is the preset `converged` (config/training.converged.yaml: L-BFGS up to 5000
# iterations with up to 10 restarts after a float32 stall; the committed run is
# docs/results/converged). null: the full schedule of issue 4 with 1000 L-BFGS iterations and no
# restart, the previous round's default (config/study.lbfgs1000.yaml, docs/results/rerun).
training:
  preset: converged
  # one torch thread per cell (workers run in parallel; results depend on the thread count)
  overrides: {runtime: {threads: 1}}

evaluation:
  residual_dt: 0.01        # central-difference step of the evaluation residuals [s] (as in training)
  # violations: |F_t| > mu |F_n| + epsilon with the data's epsilon (physics.cone_epsilon of config/dataset.yaml)
  # Material groups of Table 3: the held-out materials are those with split zero_shot in materials.yaml.

# Classical estimators on the same test and zero-shot samples, same noise draw (study/classical.py;
# the estimators are observer/baselines.py): a cell of kind `classical` per condition, seed and
# estimator, no training (seconds each). raw: k delta_meas, sigma0 z_meas; savgol: causal
# Savitzky-Golay; lsq_sim: per-material least-squares c_n from the training window's measured stream,
# then simulation; known_sim: the simulation with the true c_n (the floor); observer: the LuGre EKF on
# (delta, v), its damping adapted online from observer_c0_factor x c_n. [] : none.
classical:
  methods: [raw, savgol, lsq_sim, known_sim, observer]
  savgol_window: 15
  savgol_order: 2
  observer_c0_factor: 1.3      # the EKF's prior damping / c_n (30 % off, as `observer eval`)
  observer_c_prior_std: 0.3    # its 1 sigma of log(c / c_prior)
  observer_channels: [delta, v]

# Figures 2, 4, 5 (zero-shot trajectories) use the models of this condition and seed.
figures:
  condition: {density: sparse, noise: 0.01, scope: interp}
  collocation: paper
  seed: 0
  dpi: 120

workers: 2                 # cells at once on this machine (embedded Ray CPUs / local processes), 1 torch thread each
# Stage 1 (data-only pretraining) is the same for every method and collocation of one (density,
# noise, scope, seed): train it once per such group and continue every cell of it from the result
# (bit-identical to training it in each cell; false: every cell trains its own, as before).
share_stage1: true
# pinn_hard under cone_training `output` trains exactly as the PINN (same weights, bit for bit):
# derive each pinn_hard cell from the PINN cell of its group and collocation (its checkpoint, the
# cone at the output) instead of training it again (false: it trains itself)
derive_hard_cone: true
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

# The paper's published numbers (../shared/paper/paper.txt), transcribed cell by cell: table, then
# row (density / noise [/ scope] / method, or material), then column (this study's metric names).
# test/test_study_paper.py checks every value against a verbatim excerpt of the paper kept in
# test/data/paper_excerpt.txt. A cell the paper does not give is absent here and '—' in the report.
# Percentages the paper derives (e.g. "−29 %") are transcribed as printed and checked against the
# values they come from; the report derives the others (gain, reduction, cost) the paper's way:
# relative to data-only within the same regime (Appendix A, "Note on reported improvements").
paper:
  # Tables 1 and 7 (interpolation, t in [0, 5] s; Table 1 repeats δ, F_n, RMS and violations of
  # Table 7). Dense high noise PINN (+ penalty) is omitted in the paper ("matched PINN (no penalty)
  # within 1 %"). Methods: data = Data-only, pinn = PINN (no penalty), pinn_penalty = PINN (+ penalty).
  table7:
    - {density: dense, noise: 0.01, method: data, mae_delta: 0.0186, mae_v: 0.1021, mae_f_n: 37.83, mae_f_t: 0.799, rms_residual: 0.368, violation_pct: 15.5}
    - {density: dense, noise: 0.01, method: pinn, mae_delta: 0.0117, mae_v: 0.0635, mae_f_n: 17.79, mae_f_t: 0.338, rms_residual: 0.179, violation_pct: 16.0}
    - {density: dense, noise: 0.01, method: pinn_penalty, mae_delta: 0.0128, mae_v: 0.0813, mae_f_n: 24.89, mae_f_t: 0.488, rms_residual: 0.219, violation_pct: 16.0}
    - {density: dense, noise: 0.02, method: data, mae_delta: 0.0228, mae_v: 0.0909, mae_f_n: 34.77, mae_f_t: 0.794, rms_residual: 0.330, violation_pct: 15.5}
    - {density: dense, noise: 0.02, method: pinn, mae_delta: 0.0174, mae_v: 0.0577, mae_f_n: 16.58, mae_f_t: 0.279, rms_residual: 0.179, violation_pct: 16.0}
    - {density: sparse, noise: 0.01, method: data, mae_delta: 0.0504, mae_v: 0.1029, mae_f_n: 198.91, mae_f_t: 1.298, rms_residual: 1.014, violation_pct: 51.6}
    - {density: sparse, noise: 0.01, method: pinn, mae_delta: 0.0337, mae_v: 0.0965, mae_f_n: 113.71, mae_f_t: 0.964, rms_residual: 0.666, violation_pct: 20.3}
    - {density: sparse, noise: 0.01, method: pinn_penalty, mae_delta: 0.0365, mae_v: 0.1008, mae_f_n: 123.65, mae_f_t: 1.169, rms_residual: 0.745, violation_pct: 8.6}
    - {density: sparse, noise: 0.02, method: data, mae_delta: 0.0490, mae_v: 0.1037, mae_f_n: 184.36, mae_f_t: 1.360, rms_residual: 0.964, violation_pct: 38.3}
    - {density: sparse, noise: 0.02, method: pinn, mae_delta: 0.0464, mae_v: 0.1042, mae_f_n: 149.29, mae_f_t: 1.202, rms_residual: 0.875, violation_pct: 17.2}
    - {density: sparse, noise: 0.02, method: pinn_penalty, mae_delta: 0.0375, mae_v: 0.1026, mae_f_n: 117.59, mae_f_t: 1.285, rms_residual: 0.735, violation_pct: 5.5}
  # Table 2: zero-shot MAE per held-out material, their average and the regular materials' average.
  # The paper does not say which model and condition: mapped to `table2_cell` (the paper's main
  # condition; Fig. 2 shows a PINN there). See the report's method section.
  table2_cell: {density: dense, noise: 0.01, scope: interp, method: pinn}
  table2:
    - {material: material_3, mae_delta: 0.0095, mae_v: 0.0285, mae_f_n: 14.2}
    - {material: material_6, mae_delta: 0.0118, mae_v: 0.0312, mae_f_n: 16.8}
    - {material: material_9, mae_delta: 0.0109, mae_v: 0.0298, mae_f_n: 15.1}
    - {material: zero_shot_avg, mae_delta: 0.0107, mae_v: 0.0298, mae_f_n: 15.4}
    - {material: regular_avg, mae_delta: 0.0112, mae_v: 0.0304, mae_f_n: 15.9}
  # Table 3: zero-shot δ-MAE (the regime's interpolation condition) and temporal-extrapolation δ-MAE
  # (its extrapolation condition); *_change_pct as printed, relative to data-only. Regime
  # extrap_avg: over all extrapolation conditions (zero-shot δ-MAE under extrapolation, too).
  table3:
    - {regime: dense_0.01, method: data, zs_mae_delta: 0.0588, extrap_mae_delta: 0.0785}
    - {regime: dense_0.01, method: pinn_penalty, zs_mae_delta: 0.0419, zs_change_pct: -29, extrap_mae_delta: 0.0861, extrap_change_pct: 9.7}
    - {regime: sparse_0.01, method: data, zs_mae_delta: 0.0747, extrap_mae_delta: 0.0718}
    - {regime: sparse_0.01, method: pinn, zs_mae_delta: 0.0628, zs_change_pct: -16, extrap_mae_delta: 0.0762, extrap_change_pct: 6.1}
    - {regime: sparse_0.01, method: pinn_penalty, zs_mae_delta: 0.0642, zs_change_pct: -14, extrap_mae_delta: 0.0762, extrap_change_pct: 6.1}
    - {regime: sparse_0.02, method: data, zs_mae_delta: 0.0709, extrap_mae_delta: 0.0664}
    - {regime: sparse_0.02, method: pinn_penalty, zs_mae_delta: 0.0617, zs_change_pct: -13, extrap_mae_delta: 0.0724, extrap_change_pct: 9.0}
    - {regime: extrap_avg, method: data, zs_mae_delta: 0.0598, extrap_mae_delta: 0.0723}
    - {regime: extrap_avg, method: pinn_penalty, zs_mae_delta: 0.0492, zs_change_pct: -18, extrap_mae_delta: 0.0784, extrap_change_pct: 8.4}
  # Table 6: UDE recovery of c_n (materials 1-5 only; 7, 8, 10 "omitted for brevity"; 6, 9 absent),
  # and its recovery quality over materials 1-5. CV(g) = 0.49 is the coefficient of variation of
  # the learned c_n over those materials (sample std / mean of 46.5, 69.1, 104.0, 142.9, 173.7 =
  # 0.486), cor(g, c_n v) the correlation of g(v) with c_n v pooled over them.
  table6:
    - {material: material_1, c_n: 40.0, c_n_hat: 46.5, rel_err_pct: 16.3}
    - {material: material_2, c_n: 70.0, c_n_hat: 69.1, rel_err_pct: 1.2}
    - {material: material_4, c_n: 150.0, c_n_hat: 142.9, rel_err_pct: 4.7}
    - {material: material_5, c_n: 200.0, c_n_hat: 173.7, rel_err_pct: 13.1}
    - {material: material_3, c_n: 110.0, c_n_hat: 104.0, rel_err_pct: 5.5}
  table6_quality: {materials: [material_1, material_2, material_3, material_4, material_5], cv_c_n_hat: 0.49, corr_g: 0.997}
  # Numbers of the text: the abstract's headline claims and the sections' bands.
  abstract:
    force_error_reduction_max_pct: 53       # "force errors reduce by up to 53%"
    violation_reduction_max_pct: 68         # "friction-cone violations drop by up to 68%"
    zero_shot_improvement_pct: [14, 29]     # "zero-shot transfer ... improves by 14–29%"
    supervised_match_within_pct: 5          # "match fully supervised performance within 5%"
  text:
    n_train: {dense: 819, sparse: 34}                  # §2.2, §2.5, Table 1
    sparse_factor: 10                                  # §2.5 "after 10× subsampling"
    physics_delta_gain_pct: [30, 40]                   # Fig. 1 (A)
    penalty_violation_reduction_pct: [58, 68]          # §2.3.3, §3.1 (sparse regimes)
    penalty_accuracy_cost_pct: [8, 9]                  # §3.1
    extrap_degradation_pct: [6, 10]                    # §3.2, §3.3
    ude_c_n_rel_err_pct: [1.2, 16.3]                   # §3.4
    residual_weights: {r1: 1.0, r2: 0.25, r3: 0.35}    # §2.4
  claims:
    sparse: physics helps most when data are sparse (limited benefit when data-rich)
    force: force errors drop by up to 53 % under sparse supervision
    penalty: the friction-cone penalty cuts violations by 58–68 % (up to 68 %) in sparse regimes at an 8–9 % accuracy cost
    zero_shot_gain: physics improves zero-shot transfer to unseen materials by 14–29 %
    zero_shot: zero-shot materials are predicted within 5 % of the fully supervised ones
    extrap: physics does not help temporal extrapolation (≈ 6–10 % worse)
    ude: the UDE recovers c_n within 1.2–16.3 %
