# Training configuration of the contact models (paper's Table 5 sizes and schedule).
# This file is the paper configuration and holds every key; the presets are variant files that
# extend it (config/training.demo.yaml, config/training.quick.yaml; `--preset NAME` or
# contact_estimator.training.training_config(preset=...)). A checkpoint stores the fully resolved
# config and its hash.
preset: paper              # label of the resolved config (a variant file sets its own name)
# Wall time per model on this 2-core machine: see docs/bench/ (`make bench`) and the README.
runtime:
  # torch intra-op threads while training (null: leave torch's setting alone). 1 by default:
  # on a busy 2-core machine 2 threads were ~25x slower (OpenMP barriers, measured). Results are
  # deterministic for a given seed *and* thread count (CPU matmul blocking depends on threads).
  threads: 1
  deterministic: true
  # evaluate each (material, stamp) point of a physics batch once (t +/- dt of one row is t of
  # another on the 10 ms grid): the same objective with 2.1x (paper collocation) to 3.5x (dense
  # collocation) fewer net evaluations on full batches (training._StencilPlan)
  stencil_dedup: true
architecture:
  embedding:
    # input: (log k, log sigma0, log mu, log v_s) standardised with the training materials' stats
    hidden: [64, 64]
    dim: 32
    activations: [swish, swish, tanh]
  scaling:
    hidden: [32, 16]
    activations: [swish, swish, softplus]
  fourier:
    # phi(t) = [t / t_scale, sin(w_i t), cos(w_i t)] for the five w_i below (11 features).
    # The paper lists pi ... 8pi without naming five; we take pi, 2pi, 3pi, 4pi, 8pi
    # (0.5, 1, 1.5, 2, 4 Hz: they bracket the forcing's 0.3/0.8/1.5 Hz and its harmonics).
    omegas: [pi, 2pi, 3pi, 4pi, 8pi]
    t_scale: 5.0
  state:
    hidden: [256, 256, 96, 64, 32]
    activation: swish
  output:
    # delta = a_delta s_delta(e) u, v = a_v s_v(e) u (u = tanh output, s = scaling net,
    # a = data scaler initialised to amplitude_factor * max|y_train|, frozen after stage 1);
    # z = z_factor * v_s * u (|z| <= v_s for the reduced LuGre model from z(0) = 0)
    amplitude_factor: 2.0
    z_factor: 1.2
    # delta, v scales also times (k_ref / k)^p, k_ref = geometric mean k of the training
    # materials (quasi-static delta ~ F_ext / k); 0 disables
    stiffness_power: 1.0
    # method pinn_hard: z = c tanh(z_raw / c), c = (1 - cone_margin) mu k |delta| / sigma0, so
    # |F_t| < mu |F_n| by construction (networks.cone_project); the relative margin is far above
    # float32 rounding (~1e-7), so the float32 forces of ContactModel.predict satisfy the cone
    # exactly, without the 0.01 N epsilon of the violation count
    cone_margin: 1.0e-3
    # pinn_hard: `output` trains it as the PINN and the cone projects the delivered model's output
    # (predict, val loss); `through`: stages 2-3 see the projected state in every term. Measured
    # (dense, sigma 0.02, seed 0, test nMAE delta): PINN 0.0028, through 0.0082 (0.0113 with
    # cone_bound_gradient false): at the zero crossings of F_n the ground truth leaves the cone, the
    # projected z cannot follow R3 there, R3's MSE rises 10x and its adaptive weight with it
    cone_training: output
    # `through` only: the cone bound c passes gradients to delta (false: detached)
    cone_bound_gradient: true
  ude:
    hidden: [32, 16]
    s0: 100.0              # log s initialised to log(100)
loss:
  # data loss: MSE of (prediction - target) / std(target of that material and channel)
  contrastive:
    weight: 0.1
    margin: 2.0
  physics:
    dt: 0.01               # central-difference step [s]
    # total = data + weight * sum_i lambda_i MSE(R_i / scale_i) (+ penalty); lambda_i adaptive
    weight: 100.0          # residuals are normalised by 2x max amplitudes: x100 balances them with the data loss
    # with the paper's stage-1 lr 1e-4 (docs/results, docs/results/physics_weight10): 100 -> dense
    # PINN 52 % below data-only in delta-MAE, but the sparse PINN did not fit in 2 of 3 seeds;
    # 10 -> every seed fit, 33 %. The non-fit was stage 1's plateau, not the weight
    # (schedule.stage1.lr; docs/bench/bench_fit_schedule.json)
    # residuals are made dimensionless per row: R1, R3 / (model's v scale), R2 / (k * model's delta scale)
    # the dense collocation's grids: `all` every material's (the held-out materials' too, labels
    # unused: what the committed study ran), or `training` the materials with training rows only
    # (30 % fewer rows; README, bench single_material). At `all` it is left out of the study's
    # config hash (study.cells.HASH_NEUTRAL_TRAINING), so the committed runs stay current.
    collocation_materials: all
    # the central-difference step at the contact's onset: the collocation rows with t < onset_until
    # [s] take onset_dt instead of dt (0 = off: dt everywhere, the paper's scheme). At dt = 10 ms the
    # onset's ringing (sqrt(k/m) up to 122 rad/s: omega dt ~ 1.2) is not resolved: on the ground
    # truth itself R1 at t = 10 ms is 1.3e2-3.3e3x its RMS after 0.5 s (material_1 to 5),
    # so the residuals pull the first stamps away from the truth. R1 and R2 of the truth fall to
    # within 10x their RMS after 1 s by t = 0.19 s on every material: 0.2 with onset_dt 0.001 is the
    # setting of bench single_material's onset runs (README)
    onset_until: 0.0
    onset_dt: 0.001
    adaptive:
      beta: 0.95
      eps: 1.0e-8
      bounds: {r1: [0.1, 10.0], r2: [0.15, 0.40], r3: [0.1, 10.0]}
  penalty:
    # forces normalised by k * (model's delta scale) per row, so the cone geometry is kept
    lambda_ineq: 0.5
    lambda_friction: 1.5
    lambda_neg: 0.02
schedule:
  stage1:                  # data only
    epochs: 500
    # 1e-3, not the paper's 1e-4: at 1e-4 the sparse data (252 rows, 8 steps per epoch) sit on a
    # plateau of the val loss, early stopping restores a plateau epoch (79-121) and stages 2-3
    # cannot leave it: the sparse PINN [paper] did not fit (seeds 1, 2: test nMAE delta 0.77,
    # 0.82). At 1e-3 stage 1 runs to its end and every seed fits (docs/bench/bench_fit_schedule.json)
    lr: 1.0e-3
    betas: [0.9, 0.999]
    weight_decay: 1.0e-4
    clip_value: 0.3        # element-wise gradient clipping
    patience: 150          # early stopping on the validation loss (best weights restored)
    min_epochs: 0          # no early stop before this epoch
    min_delta: 0.0         # an epoch improves when val < best * (1 - min_delta)
    # mini-batches of the training rows per epoch (null: full batch). Full batch at lr 1e-4 gives
    # only 1300 Adam steps and underfits (measured val nMSE 0.131 vs 0.029 with 256, data, dense)
    batch_size: 256
    # at least this many steps per epoch: sparse data (154-252 rows) would otherwise get one step
    # per epoch; measured (sparse, sigma 0.01, interp, seed 0): PINN test nMAE(delta) 0.69 -> 0.033
    # with 8 (stage 2 drifted off the data with 800 full-batch steps), data-only 0.072 -> 0.086
    min_batches: 8
    # random: rows drawn independently (blocks in stage 1 cost 25-45 % accuracy, measured)
    batching: random
  stage2:                  # physics (data-only models: same stage without physics terms)
    epochs: 800
    lr: 5.0e-5
    betas: [0.9, 0.999]
    weight_decay: 5.0e-5
    clip_value: 0.3
    # physics weight ramped linearly from 0 to loss.physics.weight over this many epochs (0: off)
    physics_warmup: 0
    batch_size: 256
    min_batches: 8
    # blocks: batches of whole blocks of `block_length` consecutive stamps, so a batch's t +/- dt
    # stencil points are mostly its own rows and each point is evaluated once (training._Batches,
    # _StencilPlan). Measured, PINN dense data seed 0: dense collocation 154 s -> 94 s per model,
    # val nMSE 0.0302 -> 0.0329, test nMAE(v) 0.046 -> 0.049. `random` is the alternative.
    batching: blocks
    block_length: 8
    # the collocation of this stage's physics batches: null = the model's own; `paper` with a
    # dense-collocation model is a curriculum (Adam on the training stamps, stage 3's L-BFGS on
    # every stamp; trainer.stage2_collocation). Measured (dense data, the converged preset with
    # 100 pairs and 2500 iterations, collocation over the training materials; README, bench
    # single_material, stage2_paper_curriculum_2026_12_25): no worse than the single-material
    # PINN on 30 of 42 material-seeds over seeds 0-5, at 1.13-1.95x the paper preset
    collocation: null
  stage3:                  # L-BFGS on the stage-2 objective (residual weights frozen)
    # 1000, not the paper's 300: after the better stage 1 the data-only model is near its noise
    # floor while the PINN keeps improving with second-order steps (the dense-data gain of the
    # PINN over data-only: docs/bench/bench_fit_schedule.json); max_eval = 1.25 x max_iter
    max_iter: 1000
    tolerance_grad: 1.0e-6
    tolerance_change: 1.0e-9
    history_size: 50
    lr: 1.0
    line_search: strong_wolfe
    # how the curvature history is applied: two_loop (torch.optim.LBFGS, what the committed runs
    # used) or compact (contact_estimator.training.lbfgs: the same iteration with H.g in matrix
    # form, two reads of the history as two matrix-vector products instead of the two-loop's 200
    # small passes; measured 0.8-0.9x the direction's time, 0.80-0.95x L-BFGS's own work per
    # iteration: bench stage_overhead). Same direction to rounding, so a long run takes another
    # trajectory.
    direction: two_loop
    # a round that stops on tolerance_change (a line search stalled at float32 resolution) is
    # restarted with a fresh curvature history while max_iter is not spent, at most this often
    restarts: 0
  ude_g:                   # UDE only: state/embedding/scaling frozen, g_theta trained on R2
    epochs: 400
    lr: 1.0e-4
    betas: [0.9, 0.999]
    weight_decay: 1.0e-5
    clip_norm: 1.0         # gradient-norm clipping (the other stages clip element-wise)
collocation:
  # paper: residuals at the training timestamps; dense: at every timestamp of every material
  default: paper
recovery:                  # UDE c_n recovery: fit of g(v) over this velocity range
  v_min: -0.3
  v_max: 0.3
  n: 61
log_every: 10              # progress-bar refresh / history of residual weights (epochs)
