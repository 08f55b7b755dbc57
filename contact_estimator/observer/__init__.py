"""Online state observers of the contact dynamics (ROS-free)."""
