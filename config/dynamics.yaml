# Dynamics-form contact models (`contact-estimator trainer --method dynamics`): learn
# s_dot = f(s, F_ext, descriptor) with the LuGre structure kept, by multiple shooting on recorded
# measured_state + applied_force (models/dynamics.py, training/dynamics.py). This file holds every
# key; config/dynamics.quick.yaml is a variant (`--preset quick`). A checkpoint stores the fully
# resolved config and its hash.
preset: paper
runtime:
  threads: 1               # torch intra-op threads while training
architecture:              # models.dynamics.ARCHITECTURE_DEFAULTS
  damping: monotone        # linear (the paper's UDE: g = v c_hat(e)) | monotone (+ a2 y|y| + a3 y^3)
  residual: true           # r_theta: dictionary residual force (zero-initialised, penalised, pruned)
  dim: 16                  # descriptor embedding size
  encoder_hidden: [32, 32]
  head_hidden: [16]
  s0: 100.0                # c_hat scale s, initialised to 100 N s/m
  a_max: 0.5               # cap of the dimensionless nonlinear damping coefficients a2, a3 (at
                           # k_ref under damping_scale critical: the cap scales as sqrt(k_ref / k))
  w_max: 1.0               # cap of the residual weights |w_j|
  # critical: every damping term in units of the critical damping 2 sqrt(k m) (relative to the
  # training set's geometric-mean k), so the heads learn damping ratios and c_hat grows as sqrt(k)
  # beyond the table's k instead of levelling off at its edge; fixed: in N s/m and F_REF units
  # (before the fourteenth session; checkpoints without the key load as fixed)
  damping_scale: critical
  # reference: the residual's velocity scale is one kinetic scale F_REF / sqrt(k_ref m) for every
  # material, so an elastic-force x velocity term (Hunt-Crossley: lambda = 1.5 alpha k) has a
  # weight that does not vary with k; material: F_REF / sqrt(k m) per material (before; checkpoints
  # without the key load as material)
  residual_v_scale: reference
shooting:
  channels: [delta, v]     # measured channels in the loss (z too: [delta, v, z], if measured)
  window: 20               # samples per window (0.2 s at 100 Hz), integrated from the measured state
  stride: 6                # one window every `stride` samples
  min_substeps: 2          # RK4 substeps per sample at least (h = dt/2: 3e-3 of the channel std)
  max_substeps: 16
  lambda_h: 2.0            # more substeps where a window is stiff: |lambda| h <= lambda_h
optimiser:
  iters: 300               # full-batch Adam iterations, cosine-decayed learning rate
  lr: 1.0e-2
  lr_final: 5.0e-4
  weight_decay: 1.0e-6
  grad_clip: 1.0
  residual_lr_factor: 0.1  # the residual head learns at lr x this (zero-initialised; Adam moves
                           # each weight by ~lr per step, which at 1e-2 made r jump by tens of N)
loss:
  # penalty on the mean squared residual weights; the data loss is a normalised MSE whose noise
  # floor is sigma^2 (1e-4 at sigma 0.01), so the penalty must be of that order, not O(1)
  lambda_res: 1.0e-4
prune:
  # greedy backward elimination after training (the whole residual, then single terms: a2, a3,
  # each dictionary function): a term is switched off when the training shooting loss rises by
  # less than `tol` (relative) without it; then the kept terms are refitted
  enabled: true
  tol: 0.03
  # the best candidate of a round that fails `tol` is refitted without it (refit_iters) and goes
  # if the refitted loss is within `tol` (correlated terms, e.g. y|y| and y^3 on one push, stand in
  # for each other: without one, not refitted, the loss overstates its need); false: no refit check
  refit_check: true
  refit_iters: 100
  refit_lr: 2.0e-3
log_every: 25              # iterations between progress lines
