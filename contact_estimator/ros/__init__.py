"""The ROS 2 layer: thin rclpy nodes (replay, estimator, recorder) over the ROS-free core, their
parameter runtime, DDS isolation and statistics. Importing this face does not import rclpy."""
from contact_estimator.ros.ros_env import assert_isolated, isolated_env, reserved_domain

__all__ = ['assert_isolated', 'isolated_env', 'reserved_domain']
