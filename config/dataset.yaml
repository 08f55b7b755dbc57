# Synthetic dataset protocol (ground truth of the study).
physics:
  # Effective mass m [kg]: the paper does not give it. 1.0 kg is our documented choice.
  mass: 1.0
  # Initial state (delta, v, z).
  initial_state: [0.0, 0.0, 0.0]
  # Coulomb-cone violation is counted when |F_t| > mu*|F_n| + cone_epsilon [N].
  cone_epsilon: 0.01
  # An effect the LuGre model lacks, subtracted from m dv/dt (default off: kind none), so that a
  # learned residual has something to learn (physics/lugre.py Unmodelled; F_n stays k*delta):
  #   quadratic:     F_extra = c2 v|v|, c2 = beta c_n k / (100 N * 2 pi rad/s)
  #   hunt_crossley: F_extra = 1.5 alpha k max(delta, 0) v   (alpha [s/m])
  # Variants: config/dataset.quadratic.yaml, config/dataset.hunt_crossley.yaml.
  unmodelled:
    kind: none
    beta: 0.5
    alpha: 0.2
forcing:
  # F_ext(t) = offset + sum_i amplitude_i * sin(2*pi*frequency_i*t)   [N, Hz]
  offset: 150.0
  terms:
    - {amplitude: 200.0, frequency: 0.3}
    - {amplitude: 100.0, frequency: 0.8}
    - {amplitude: 50.0, frequency: 1.5}
time:
  t_start: 0.0
  t_end: 5.0
  dt: 0.01            # 501 samples
solver:
  method: tsit5       # adaptive Tsit5 (5th order, embedded 4th), batched over materials, float64 (the only one)
  rtol: 1.0e-8
  atol: 1.0e-8
  max_steps: 200000
noise:
  # Additive Gaussian noise on every measured state channel (delta, v, z).
  # mode 'relative' (default): sigma_eff = sigma * std(channel) per material and channel.
  # mode 'absolute' (paper's wording): sigma_eff = sigma in channel units; it swamps z (|z| <= v_s <= 0.015).
  mode: relative
  default: 0.01
split:
  train: 0.70
  val: 0.15
  test: 0.15          # the rest of each material's samples; train + val + test must sum to 1
  sparse_factor: 10   # sparse = every 10th training sample (of the shuffled training set)
scope:
  # interp: train/val/test drawn from [t_start, t_end]
  # extrap: train/val drawn from [t_start, split_time]; test = all samples with t > split_time
  split_time: 3.0
seed: 0
