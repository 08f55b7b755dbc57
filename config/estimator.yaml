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
    mode: trajectory
    model_path: ''              # checkpoint from `contact-estimator trainer` (set it at run time too);
                                # with backend onnx: the .onnx from `contact-estimator export`
    material: material_3        # name from config/materials.yaml (or the model's table)
    # explicit descriptor of an unseen material (all four > 0: used instead of the name)
    k: 0.0
    sigma0: 0.0
    mu: 0.0
    v_s: 0.0
    input_topic: /contact/material_3/measured_state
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
    executor: events
