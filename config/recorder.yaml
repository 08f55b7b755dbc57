# Parameters of the recorder node (contact_recorder). Load with:
#   contact-estimator recorder --ros-args --params-file config/recorder.yaml
# Every parameter and its meaning: contact-estimator recorder --help
contact_recorder:
  ros__parameters:
    output: ''                  # '' = ./bags/recording_<UTC time>
    # topics: ['/contact/*', '/contact_estimator/*']   # default: every topic
    # exclude_topics: ['/rosout']
    # the replaying node's own /parameter_events and /rosout messages are not data
    ignore_events_from: ['/contact_replay']
    record_node_events: false    # true: record them too
    discovery_period: 0.5
    qos_depth: 10000
    compression: zstd
    chunk_size: 262144
    flush_period: 1.0
    split_messages: 0
    overwrite: false
    duration: 0.0
    progress_period: 5.0
    drain_timeout: 10.0          # on a stop: write what has already arrived for up to this many s
