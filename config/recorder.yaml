# Parameters of the recorder node (contact_recorder). Load with:
#   contact-estimator record --ros-args --params-file config/recorder.yaml
# Every parameter and its meaning: contact-estimator record --help
contact_recorder:
  ros__parameters:
    output: ''                  # '' = ./bags/recording_<UTC time>
    # topics: ['/contact/*', '/contact_estimator/*']   # default: every topic
    # exclude_topics: ['/rosout']
    discovery_period: 0.5
    qos_depth: 1000
    compression: zstd
    chunk_size: 262144
    flush_period: 1.0
    split_messages: 0
    overwrite: false
    duration: 0.0
