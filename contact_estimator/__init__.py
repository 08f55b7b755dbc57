"""contact_estimator: physics-guided soft-contact force estimation on ROS 2.

The core (physics, data, models, training, bags, study) is ROS-free and importable without a DDS;
the ROS 2 node modules (*_node.py) are thin wrappers over it.
"""
__version__ = '0.1.0'
