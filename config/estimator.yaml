# Parameters of the estimator node (contact_estimator). Load with:
#   contact-estimator estimator --ros-args --params-file config/estimator.yaml
# The managed (lifecycle) node takes the same file: contact-estimator estimator_lifecycle --ros-args ...
# Every parameter and its meaning: contact-estimator estimator --help
# Also: use_sim_time (rclpy) and, read-only at start-up, QoS overrides of the subscriptions, e.g.
#   qos_overrides:
#     /contact/material_3/measured_state:
#       subscription:
#         reliability: reliable     # default best_effort: matches reliable and best-effort publishers
contact_estimator:
  ros__parameters:
    mode: observer              # observer (EKF on measured state + applied force) | trajectory (paper models)
    model_path: ''              # observer: '' = classical LuGre EKF, or a dynamics checkpoint
                                # (`contact-estimator trainer --method dynamics`); trajectory: a trainer
                                # checkpoint, or with backend onnx the .onnx from `contact-estimator export`
    material: material_3        # name from config/materials.yaml (or the model's table)
    # explicit descriptor of an unseen material (all four > 0: used instead of the name)
    k: 0.0
    sigma0: 0.0
    mu: 0.0
    v_s: 0.0
    input_topic: /contact/material_3/measured_state
    force_topic: /contact/material_3/applied_force   # observer: F_ext (WrenchStamped force.z)
    force_max_age: 0.05         # s: older held force at a state stamp -> sample dropped (stale_force)
    observer_channels: [delta, v]   # measured channels the observer uses (z optional)
    noise_delta: 0.0            # sensor 1 sigma [m]; 0 = estimated from the innovations
    noise_v: 0.0                # [m/s]
    noise_z: 0.0                # [m] (only if z is a channel)
    noise_estimator: innovation # estimated noise from the innovations (or: residual)
    noise_warmup: 30            # estimated noise: refilter the first 30 samples once with the learned noise (0 = off)
    noise_guess_weight: 0.3     # estimated noise: the start guess weighs 0.3 of a sample in the running mean
    c_prior: 0.0                # prior damping [N s/m]; 0 = material table / learned c_hat(e)
    c_prior_std: 0.3            # prior 1 sigma of log(c / c_prior)
    prior_check_sd: 1.0         # re-centre a prior this many prior sd off the estimate once, 0.5 s into contact (0 = off)
    damping_walk: 0.001         # random walk of log(c) [1/sqrt(s)] (0 = constant damping)
    damping_walk_excitation: 3.0   # full walk and damping update from 3 noise stds of v up, in proportion below (0 = always)
    nis_window: 1.0             # s: NIS chi-square window (model-mismatch WARN)
    nis_alpha: 0.001            # two-sided false-alarm probability of the band
    error_periods: 100.0        # observer: ERROR after this many expected periods without input
    descriptor_topic: ''        # e.g. /contact/material_3/descriptor to follow announced materials
    frame_id: contact
    # input range per channel: a value beyond is dropped as out_of_range (the material table
    # reaches |delta| 0.50 m, |v| 2.9 m/s, |z| 0.015 m)
    max_abs_delta: 10.0
    max_abs_v: 100.0
    max_abs_z: 1.0
    qos_depth: 1000
    wrench_topic: ~/wrench
    admissibility_topic: ~/admissibility
    state_topic: ~/state
    wrench_sigma_topic: ~/wrench_sigma   # observer: 1 sigma of F_n (force.z), F_t (force.x)
    observer_topic: ~/observer           # observer: Float64MultiArray (README: layout)
    diagnostics_topic: /diagnostics
    diagnostics_period: 1.0
    # diagnostics rules (README, "Diagnostics levels"): STALE after stale_periods / expected_rate s
    # without input, WARN below min_rate_ratio x expected_rate or above mismatch_warn
    expected_rate: 100.0         # Hz (0 = no rate or staleness rules)
    stale_periods: 50.0
    min_rate_ratio: 0.8
    mismatch_warn: 0.4           # recent normalised RMS state error (0 = off)
    latency_window: 10000
    progress_period: 10.0
    backend: numpy               # numpy | torch | onnx
    device: cpu                  # torch device of backend torch: cpu | cuda[:N]
    executor: events
