# Parameters of the replay node (contact_replay). Load with:
#   contact-estimator replay --ros-args --params-file config/replay.yaml
# Every parameter and its meaning: contact-estimator replay --help
contact_replay:
  ros__parameters:
    source: synthetic          # synthetic | bag
    rate: 1.0                  # playback speed factor
    loop: false
    stamp_mode: keep           # keep | shift | now
    # synthetic source
    materials: [material_3]
    noise_sigma: 0.01
    seed: 0
    dataset_config: dataset
    frame_id: contact
    topic_prefix: /contact
    # bag source (bag_path: bag directory or .mcap file)
    bag_path: ''
    # include_topics / exclude_topics / remap / wait_for_subscribers: string lists, e.g.
    # include_topics: ['/contact/material_3/*']
    # remap: ['/topic:=/chatter']
    # wait_for_subscribers: ['*=1']
    qos_depth: 1000            # a topic with more messages per pass gets that many (up to max_qos_depth)
    max_qos_depth: 100000
    ack_timeout: 5.0           # wait for acknowledgements rather than overrun the history
    wait_timeout: 10.0
    settle_time: 0.5
    exit_when_done: true
    linger: 1.0
    progress_period: 2.0
    clock: false               # true: publish /clock from the stream's time (for use_sim_time nodes)
    clock_frequency: 100.0
    # publisher QoS overrides (read-only at start-up), e.g.
    # qos_overrides:
    #   /contact/material_3/measured_state:
    #     publisher:
    #       reliability: best_effort
    executor: events
