<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>contact_estimator</name>
  <version>0.1.0</version>
  <description>Physics-guided (PINN / UDE) soft-contact force estimation on ROS 2: synthetic LuGre contact
    streams, rosbag2-compatible MCAP bags, an offline trainer, a study runner and live estimator nodes.</description>
  <maintainer email="dev@contact-estimator.invalid">contact_estimator developers</maintainer>
  <license>Apache-2.0</license>

  <!-- Every key below resolves with rosdep for ROS 2 Jazzy on Ubuntu 24.04 (noble) against the
       rosdistro snapshot in test/data/rosdistro (checked offline by test/test_rosdep.py and
       `make rosdep-check`), so that rosdep install (from-paths, ignore-src) installs them.

       Python dependencies without a rosdep key are NOT declared here (no invented keys); install
       them with pip from requirements/python.txt (README, "For ROS 2 Jazzy users"):
         torch==2.13.0   the CPU build from the PyTorch CPU index (requirements/python.txt says how);
                         rosdep's python3-torch (Ubuntu's own build, not the pinned version) or
                         python3-pytorch-pip (an unpinned torch plus torchvision) are not used.
         mcap==1.6.0     the MCAP reader/writer (no rosdep key); it brings zstandard and lz4, which
                         the bag reader imports for compressed chunks.
         ray==2.60.0     the study's executor (each trained model a Ray task; no rosdep key).
         onnx==1.23.2, onnxscript==0.7.2   model export (torch.onnx's exporter; no rosdep keys).
       mcap-ros2-support below resolves to pip as well (rosdep's own rule). -->

  <!-- run time: the nodes, the CLI, the demo and the study -->
  <exec_depend>rclpy</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>ament_index_python</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <!-- the replay's /clock (rclpy brings lifecycle_msgs for estimator_lifecycle itself) -->
  <exec_depend>rosgraph_msgs</exec_depend>
  <!-- the demo, the bench and the test suite reserve a private ROS_DOMAIN_ID through it -->
  <exec_depend>domain_coordinator</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-tqdm</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>mcap-ros2-support</exec_depend>
  <!-- the estimator's backend onnx and the export check (rosdep's rule: pip onnxruntime) -->
  <exec_depend>python3-onnxruntime-pip</exec_depend>

  <!-- tests and benchmarks only. Without a rosdep key (pip, requirements/test.txt): torchode
       (the reference ODE solver of the tests and the physics benchmark), colcon (the packaging
       test builds the package with it), rosdep and rosdistro (the rosdep check itself). -->
  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-hypothesis</test_depend>
  <test_depend>python3-rosbags-pip</test_depend>
  <test_depend>test_msgs</test_depend>
  <!-- the lifecycle test calls ~/change_state, ~/get_state -->
  <test_depend>lifecycle_msgs</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
