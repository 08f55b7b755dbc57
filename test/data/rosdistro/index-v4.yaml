%YAML 1.1
# ROS index file
# see REP 153: http://ros.org/reps/rep-0153.html
# Reduced copy of index-v4.yaml of ros/rosdistro (see README.md here): the jazzy entry only,
# without its distribution_cache URL (rosdep reads jazzy/distribution.yaml beside this file).
---
distributions:
  jazzy:
    distribution: [jazzy/distribution.yaml]
    distribution_status: active
    distribution_type: ros2
    python_version: 3
type: index
version: 4
