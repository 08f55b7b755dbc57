%YAML 1.1
# ROS distribution file
# see REP 143: http://ros.org/reps/rep-0143.html
---
release_platforms:
  debian:
  - bookworm
  rhel:
  - '9'
  ubuntu:
  - noble
repositories:
  NavMap:
    doc:
      type: git
      url: https://github.com/EasyNavigation/NavMap.git
      version: jazzy
    release:
      packages:
      - navmap_core
      - navmap_examples
      - navmap_ros
      - navmap_ros_interfaces
      - navmap_rviz_plugin
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/EasyNavigation/NavMap-release.git
      version: 0.3.0-1
    source:
      type: git
      url: https://github.com/EasyNavigation/NavMap.git
      version: jazzy
    status: developed
  acado_vendor:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/acado_vendor-release.git
      version: 1.0.0-7
    source:
      type: git
      url: https://gitlab.com/autowarefoundation/autoware.auto/acado_vendor.git
      version: main
    status: maintained
  ackermann_msgs:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ackermann_msgs-release.git
      version: 2.0.2-6
    source:
      type: git
      url: https://github.com/ros-drivers/ackermann_msgs.git
      version: ros2
    status: maintained
  ackermann_nlmpc:
    release:
      packages:
      - ackermann_nlmpc
      - ackermann_nlmpc_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ackmerann_nlmpc-release.git
      version: 1.0.3-1
    source:
      type: git
      url: https://git.ime.uni-luebeck.de/public-projects/asl/ackermann_nlmpc.git
      version: main
    status: developed
  actuator_msgs:
    doc:
      type: git
      url: https://github.com/rudislabs/actuator_msgs.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/actuator_msgs-release.git
      version: 0.0.1-4
    source:
      type: git
      url: https://github.com/rudislabs/actuator_msgs.git
      version: main
    status: maintained
  adaptive_bridge:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/KaushalrajPuwar/adaptive_bridge-release.git
      version: 0.1.0-3
    source:
      type: git
      url: https://github.com/KaushalrajPuwar/adaptive-bridge.git
      version: 0.1.0
    status: maintained
  adaptive_component:
    doc:
      type: git
      url: https://github.com/ros-acceleration/adaptive_component.git
      version: rolling
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/adaptive_component-release.git
      version: 0.2.1-5
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros-acceleration/adaptive_component.git
      version: rolling
    status: developed
  adi_iio:
    doc:
      type: git
      url: https://github.com/analogdevicesinc/iio_ros2.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/adi_iio-release.git
      version: 1.1.0-1
    source:
      type: git
      url: https://github.com/analogdevicesinc/iio_ros2.git
      version: jazzy
    status: maintained
  adi_imu:
    doc:
      type: git
      url: https://github.com/analogdevicesinc/imu_ros2.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/adi_imu-release.git
      version: 1.1.0-1
    source:
      type: git
      url: https://github.com/analogdevicesinc/imu_ros2.git
      version: jazzy
    status: maintained
  ads_vendor:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/b-robotized/ads_vendor-release.git
      version: 1.0.2-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/b-robotized/ads_vendor.git
      version: rolling
    status: maintained
  agni_tf_tools:
    doc:
      type: git
      url: https://github.com/ubi-agni/agni_tf_tools.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/agni_tf_tools-release.git
      version: 1.0.0-1
    source:
      type: git
      url: https://github.com/ubi-agni/agni_tf_tools.git
      version: ros2
    status: maintained
  agnocast:
    doc:
      type: git
      url: https://github.com/autowarefoundation/agnocast.git
      version: main
    release:
      packages:
      - agnocast
      - agnocast_cie_config_msgs
      - agnocast_cie_thread_configurator
      - agnocast_components
      - agnocast_e2e_test
      - agnocast_ioctl_wrapper
      - agnocast_sample_application
      - agnocast_sample_interfaces
      - agnocastlib
      - ros2agnocast
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/agnocast-release.git
      version: 2.3.4-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/autowarefoundation/agnocast.git
      version: main
    status: developed
  ai_prompt_msgs:
    doc:
      type: git
      url: https://github.com/robosoft-ai/ai_prompt_msgs.git
      version: main
    source:
      type: git
      url: https://github.com/robosoft-ai/ai_prompt_msgs.git
      version: main
    status: developed
  ai_worker:
    doc:
      type: git
      url: https://github.com/ROBOTIS-GIT/ai_worker.git
      version: jazzy
    release:
      packages:
      - ffw
      - ffw_bringup
      - ffw_description
      - ffw_joint_trajectory_command_broadcaster
      - ffw_joystick_controller
      - ffw_moveit_config
      - ffw_navigation
      - ffw_robot_manager
      - ffw_spring_actuator_controller
      - ffw_swerve_drive_controller
      - ffw_teleop
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ai_worker-release.git
      version: 1.2.1-1
    source:
      type: git
      url: https://github.com/ROBOTIS-GIT/ai_worker.git
      version: jazzy
    status: developed
  ament_acceleration:
    doc:
      type: git
      url: https://github.com/ros-acceleration/ament_acceleration.git
      version: rolling
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ament_acceleration-release.git
      version: 0.2.0-5
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros-acceleration/ament_acceleration.git
      version: rolling
    status: developed
  ament_black:
    release:
      packages:
      - ament_black
      - ament_cmake_black
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ament_black-release.git
      version: 0.2.6-1
    source:
      type: git
      url: https://github.com/botsandus/ament_black.git
      version: main
    status: maintained
  ament_cmake:
    doc:
      type: git
      url: https://github.com/ament/ament_cmake.git
      version: jazzy
    release:
      packages:
      - ament_cmake
      - ament_cmake_auto
      - ament_cmake_core
      - ament_cmake_export_definitions
      - ament_cmake_export_dependencies
      - ament_cmake_export_include_directories
      - ament_cmake_export_interfaces
      - ament_cmake_export_libraries
      - ament_cmake_export_link_flags
      - ament_cmake_export_targets
      - ament_cmake_gen_version_h
      - ament_cmake_gmock
      - ament_cmake_google_benchmark
      - ament_cmake_gtest
      - ament_cmake_include_directories
      - ament_cmake_libraries
      - ament_cmake_pytest
      - ament_cmake_python
      - ament_cmake_target_dependencies
      - ament_cmake_test
      - ament_cmake_vendor_package
      - ament_cmake_version
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ament_cmake-release.git
      version: 2.5.6-2
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ament/ament_cmake.git
      version: jazzy
    status: developed
  ament_cmake_catch2:
    doc:
      type: git
      url: https://github.com/open-rmf/ament_cmake_catch2.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ament_cmake_catch2-release.git
      version: 1.4.1-1
    source:
      type: git
      url: https://github.com/open-rmf/ament_cmake_catch2.git
      version: jazzy
    status: developed
  ament_cmake_ros:
    doc:
      type: git
      url: https://github.com/ros2/ament_cmake_ros.git
      version: jazzy
    release:
      packages:
      - ament_cmake_ros
      - domain_coordinator
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ament_cmake_ros-release.git
      version: 0.12.1-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/ament_cmake_ros.git
      version: jazzy
    status: maintained
  ament_download:
    doc:
      type: git
      url: https://github.com/samsung-ros/ament_download.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ament_download-release.git
      version: 0.0.5-6
    source:
      type: git
      url: https://github.com/samsung-ros/ament_download.git
      version: ros2
    status: developed
  ament_index:
    doc:
      type: git
      url: https://github.com/ament/ament_index.git
      version: jazzy
    release:
      packages:
      - ament_index_cpp
      - ament_index_python
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ament_index-release.git
      version: 1.8.4-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ament/ament_index.git
      version: jazzy
    status: maintained
  ament_lint:
    doc:
      type: git
      url: https://github.com/ament/ament_lint.git
      version: jazzy
    release:
      packages:
      - ament_clang_format
      - ament_clang_tidy
      - ament_cmake_clang_format
      - ament_cmake_clang_tidy
      - ament_cmake_copyright
      - ament_cmake_cppcheck
      - ament_cmake_cpplint
      - ament_cmake_flake8
      - ament_cmake_lint_cmake
      - ament_cmake_mypy
      - ament_cmake_pclint
      - ament_cmake_pep257
      - ament_cmake_pycodestyle
      - ament_cmake_pyflakes
      - ament_cmake_uncrustify
      - ament_cmake_xmllint
      - ament_copyright
      - ament_cppcheck
      - ament_cpplint
      - ament_flake8
      - ament_lint
      - ament_lint_auto
      - ament_lint_cmake
      - ament_lint_common
      - ament_mypy
      - ament_pclint
      - ament_pep257
      - ament_pycodestyle
      - ament_pyflakes
      - ament_uncrustify
      - ament_xmllint
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ament_lint-release.git
      version: 0.17.5-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ament/ament_lint.git
      version: jazzy
    status: developed
  ament_nodl:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ament_nodl-release.git
      version: 0.1.0-7
    source:
      type: git
      url: https://github.com/ubuntu-robotics/ament_nodl.git
      version: master
    status: developed
  ament_package:
    doc:
      type: git
      url: https://github.com/ament/ament_package.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ament_package-release.git
      version: 0.16.5-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ament/ament_package.git
      version: jazzy
    status: developed
  ament_vitis:
    doc:
      type: git
      url: https://github.com/ros-acceleration/ament_vitis.git
      version: rolling
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ament_vitis-release.git
      version: 0.10.1-5
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros-acceleration/ament_vitis.git
      version: rolling
    status: developed
  angles:
    doc:
      type: git
      url: https://github.com/ros/angles.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/angles-release.git
      version: 1.16.1-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros/angles.git
      version: ros2
    status: maintained
  apex_test_tools:
    doc:
      type: git
      url: https://gitlab.com/ApexAI/apex_test_tools.git
      version: rolling
    release:
      packages:
      - apex_test_tools
      - test_apex_test_tools
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/apex_test_tools-release.git
      version: 0.0.2-9
    source:
      type: git
      url: https://gitlab.com/ApexAI/apex_test_tools.git
      version: rolling
    status: developed
  apriltag:
    doc:
      type: git
      url: https://github.com/AprilRobotics/apriltag.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/apriltag-release.git
      version: 3.4.5-1
    source:
      type: git
      url: https://github.com/AprilRobotics/apriltag.git
      version: master
    status: maintained
  apriltag_detector:
    doc:
      type: git
      url: https://github.com/ros-misc-utilities/apriltag_detector.git
      version: release
    release:
      packages:
      - apriltag_detector
      - apriltag_detector_mit
      - apriltag_detector_umich
      - apriltag_draw
      - apriltag_tools
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/apriltag_detector-release.git
      version: 3.1.0-1
    source:
      type: git
      url: https://github.com/ros-misc-utilities/apriltag_detector.git
      version: release
    status: developed
  apriltag_mit:
    doc:
      type: git
      url: https://github.com/ros-misc-utilities/apriltag_mit.git
      version: release
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/apriltag_mit-release.git
      version: 1.0.3-1
    source:
      type: git
      url: https://github.com/ros-misc-utilities/apriltag_mit.git
      version: release
    status: developed
  apriltag_msgs:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/apriltag_msgs-release.git
      version: 2.0.2-1
    source:
      type: git
      url: https://github.com/christianrauch/apriltag_msgs.git
      version: master
    status: maintained
  apriltag_ros:
    doc:
      type: git
      url: https://github.com/christianrauch/apriltag_ros.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/apriltag_ros-release.git
      version: 3.4.0-1
    source:
      type: git
      url: https://github.com/christianrauch/apriltag_ros.git
      version: master
    status: developed
  ar4_ros_driver:
    doc:
      type: git
      url: https://github.com/ycheng517/ar4_ros_driver.git
      version: main
  ardrone_ros:
    doc:
      type: git
      url: https://github.com/vtalpaert/ardrone-ros2.git
      version: main
    release:
      packages:
      - ardrone_sdk
      - ardrone_sumo
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ardrone_ros-release.git
      version: 2.0.3-1
    source:
      type: git
      url: https://github.com/vtalpaert/ardrone-ros2.git
      version: main
    status: developed
  aruco_markers:
    doc:
      type: git
      url: https://github.com/namo-robotics/aruco_markers.git
      version: jazzy
    release:
      packages:
      - aruco_markers
      - aruco_markers_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/namo-robotics/aruco_markers-release.git
      version: 0.0.2-1
    source:
      type: git
      url: https://github.com/namo-robotics/aruco_markers.git
      version: jazzy
    status: developed
  aruco_opencv:
    doc:
      type: git
      url: https://github.com/fictionlab/ros_aruco_opencv.git
      version: jazzy
    release:
      packages:
      - aruco_opencv
      - aruco_opencv_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/aruco_opencv-release.git
      version: 6.1.2-1
    source:
      type: git
      url: https://github.com/fictionlab/ros_aruco_opencv.git
      version: jazzy
    status: maintained
  aruco_ros:
    doc:
      type: git
      url: https://github.com/pal-robotics/aruco_ros.git
      version: humble-devel
    release:
      packages:
      - aruco
      - aruco_msgs
      - aruco_ros
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/aruco_ros-release.git
      version: 5.0.5-1
    source:
      type: git
      url: https://github.com/pal-robotics/aruco_ros.git
      version: humble-devel
    status: maintained
  astuff_sensor_msgs:
    doc:
      type: git
      url: https://github.com/astuff/astuff_sensor_msgs.git
      version: master
    release:
      packages:
      - delphi_esr_msgs
      - delphi_mrr_msgs
      - delphi_srr_msgs
      - derived_object_msgs
      - ibeo_msgs
      - kartech_linear_actuator_msgs
      - mobileye_560_660_msgs
      - neobotix_usboard_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/astuff_sensor_msgs-release.git
      version: 4.0.0-4
    source:
      type: git
      url: https://github.com/astuff/astuff_sensor_msgs.git
      version: master
    status: maintained
  async_web_server_cpp:
    doc:
      type: git
      url: https://github.com/fkie/async_web_server_cpp.git
      version: ros2-releases
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/async_web_server_cpp-release.git
      version: 2.0.1-1
    source:
      type: git
      url: https://github.com/fkie/async_web_server_cpp.git
      version: ros2-develop
    status: maintained
  asyncapi_gencpp:
    doc:
      type: git
      url: https://github.com/hatchbed/asyncapi_gencpp.git
      version: main
    source:
      type: git
      url: https://github.com/hatchbed/asyncapi_gencpp.git
      version: main
    status: developed
  at_sonde_ros_driver:
    doc:
      type: git
      url: https://github.com/ma-shangao/at_sonde_ros_driver.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/at_sonde_ros_driver-release.git
      version: 1.0.0-1
    source:
      type: git
      url: https://github.com/ma-shangao/at_sonde_ros_driver.git
      version: main
    status: developed
  audio_common:
    doc:
      type: git
      url: https://github.com/ros-drivers/audio_common.git
      version: master
    release:
      packages:
      - audio_capture
      - audio_common
      - audio_common_msgs
      - audio_play
      - sound_play
      - sound_play_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/audio_common-release.git
      version: 0.4.0-2
    source:
      type: git
      url: https://github.com/ros-drivers/audio_common.git
      version: master
    status: maintained
  autoapms:
    doc:
      type: git
      url: https://github.com/AutoAPMS/auto-apms.git
      version: master
    release:
      packages:
      - auto_apms_behavior_tree
      - auto_apms_behavior_tree_core
      - auto_apms_examples
      - auto_apms_interfaces
      - auto_apms_mission
      - auto_apms_ros2behavior
      - auto_apms_util
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/autoapms-release.git
      version: 1.5.1-1
    source:
      type: git
      url: https://github.com/AutoAPMS/auto-apms.git
      version: master
    status: developed
  automatika_embodied_agents:
    doc:
      type: git
      url: https://github.com/automatika-robotics/ros-agents.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/automatika_embodied_agents-release.git
      version: 0.7.4-1
    source:
      type: git
      url: https://github.com/automatika-robotics/ros-agents.git
      version: main
    status: developed
  automatika_ros_sugar:
    doc:
      type: git
      url: https://github.com/automatika-robotics/ros-sugar.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/automatika_ros_sugar-release.git
      version: 0.7.1-1
    source:
      type: git
      url: https://github.com/automatika-robotics/ros-sugar.git
      version: main
    status: developed
  automotive_autonomy_msgs:
    doc:
      type: git
      url: https://github.com/astuff/automotive_autonomy_msgs.git
      version: master
    release:
      packages:
      - automotive_autonomy_msgs
      - automotive_navigation_msgs
      - automotive_platform_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/automotive_autonomy_msgs-release.git
      version: 3.0.4-6
    source:
      type: git
      url: https://github.com/astuff/automotive_autonomy_msgs.git
      version: master
    status: maintained
  autoware_adapi_msgs:
    release:
      packages:
      - autoware_adapi_v1_msgs
      - autoware_adapi_version_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/autoware_adapi_msgs-release.git
      version: 1.9.2-1
    source:
      type: git
      url: https://github.com/autowarefoundation/autoware_adapi_msgs.git
      version: main
    status: developed
  autoware_auto_msgs:
    doc:
      type: git
      url: https://gitlab.com/autowarefoundation/autoware.auto/autoware_auto_msgs.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/autoware_auto_msgs-release.git
      version: 1.0.0-7
    source:
      type: git
      url: https://gitlab.com/autowarefoundation/autoware.auto/autoware_auto_msgs.git
      version: master
    status: developed
  autoware_cmake:
    doc:
      type: git
      url: https://github.com/autowarefoundation/autoware_cmake.git
      version: 1.4.0
    release:
      packages:
      - autoware_cmake
      - autoware_lint_common
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/autoware_cmake-release.git
      version: 1.4.0-1
    source:
      type: git
      url: https://github.com/autowarefoundation/autoware_cmake.git
      version: main
    status: developed
  autoware_core:
    release:
      packages:
      - autoware_adapi_adaptors
      - autoware_adapi_specs
      - autoware_agnocast_wrapper
      - autoware_awsim_sensor_kit_description
      - autoware_behavior_velocity_planner
      - autoware_behavior_velocity_planner_common
      - autoware_behavior_velocity_stop_line_module
      - autoware_command_gate
      - autoware_component_interface_specs
      - autoware_core
      - autoware_core_api
      - autoware_core_control
      - autoware_core_localization
      - autoware_core_map
      - autoware_core_perception
      - autoware_core_planning
      - autoware_core_sensing
      - autoware_core_vehicle
      - autoware_crop_box_filter
      - autoware_default_adapi
      - autoware_downsample_filters
      - autoware_ekf_localizer
      - autoware_euclidean_cluster_object_detector
      - autoware_geography_utils
      - autoware_global_parameter_loader
      - autoware_gnss_poser
      - autoware_ground_filter
      - autoware_gyro_odometer
      - autoware_interpolation
      - autoware_kalman_filter
      - autoware_lanelet2_map_visualizer
      - autoware_lanelet2_utils
      - autoware_localization_util
      - autoware_map_height_fitter
      - autoware_map_loader
      - autoware_map_projection_loader
      - autoware_marker_utils
      - autoware_mission_planner
      - autoware_motion_utils
      - autoware_motion_velocity_obstacle_stop_module
      - autoware_motion_velocity_planner
      - autoware_motion_velocity_planner_common
      - autoware_ndt_scan_matcher
      - autoware_node
      - autoware_object_recognition_utils
      - autoware_objects_of_interest_marker_interface
      - autoware_osqp_interface
      - autoware_path_generator
      - autoware_perception_objects_converter
      - autoware_planning_factor_interface
      - autoware_planning_test_manager
      - autoware_planning_topic_converter
      - autoware_point_types
      - autoware_pose_initializer
      - autoware_pyplot
      - autoware_qos_utils
      - autoware_qp_interface
      - autoware_route_handler
      - autoware_sample_sensor_kit_description
      - autoware_sample_vehicle_description
      - autoware_signal_processing
      - autoware_simple_pure_pursuit
      - autoware_stop_filter
      - autoware_test_node
      - autoware_test_utils
      - autoware_testing
      - autoware_trajectory
      - autoware_twist2accel
      - autoware_vehicle_info_utils
      - autoware_vehicle_velocity_converter
      - autoware_velocity_smoother
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/autoware_core-release.git
      version: 1.9.0-1
    source:
      type: git
      url: https://github.com/autowarefoundation/autoware_core.git
      version: main
    status: developed
  autoware_internal_msgs:
    release:
      packages:
      - autoware_internal_debug_msgs
      - autoware_internal_localization_msgs
      - autoware_internal_metric_msgs
      - autoware_internal_msgs
      - autoware_internal_perception_msgs
      - autoware_internal_planning_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/autoware_internal_msgs-release.git
      version: 1.15.0-1
    source:
      type: git
      url: https://github.com/autowarefoundation/autoware_internal_msgs.git
      version: main
    status: developed
  autoware_lanelet2_extension:
    doc:
      type: git
      url: https://github.com/autowarefoundation/autoware_lanelet2_extension.git
      version: 1.0.0
    release:
      packages:
      - autoware_lanelet2_extension
      - autoware_lanelet2_extension_python
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/autoware_lanelet2_extension-release.git
      version: 1.2.0-1
    source:
      type: git
      url: https://github.com/autowarefoundation/autoware_lanelet2_extension.git
      version: main
    status: developed
  autoware_msgs:
    doc:
      type: git
      url: https://github.com/autowarefoundation/autoware_msgs.git
      version: main
    release:
      packages:
      - autoware_common_msgs
      - autoware_control_msgs
      - autoware_localization_msgs
      - autoware_map_msgs
      - autoware_msgs
      - autoware_perception_msgs
      - autoware_planning_msgs
      - autoware_sensing_msgs
      - autoware_simulation_msgs
      - autoware_system_msgs
      - autoware_v2x_msgs
      - autoware_vehicle_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/autoware_msgs-release.git
      version: 1.13.0-1
    source:
      type: git
      url: https://github.com/autowarefoundation/autoware_msgs.git
      version: main
    status: developed
  autoware_utils:
    release:
      packages:
      - autoware_utils
      - autoware_utils_debug
      - autoware_utils_diagnostics
      - autoware_utils_geometry
      - autoware_utils_logging
      - autoware_utils_math
      - autoware_utils_pcl
      - autoware_utils_rclcpp
      - autoware_utils_system
      - autoware_utils_tf
      - autoware_utils_uuid
      - autoware_utils_visualization
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/autoware_utils-release.git
      version: 1.9.0-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/autowarefoundation/autoware_utils.git
      version: main
    status: developed
  avt_vimba_camera:
    doc:
      type: git
      url: https://github.com/astuff/avt_vimba_camera.git
      version: ros2_master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/avt_vimba_camera-release.git
      version: 2001.1.0-6
    source:
      type: git
      url: https://github.com/astuff/avt_vimba_camera.git
      version: ros2_master
    status: maintained
  aws-robomaker-small-warehouse-world:
    doc:
      type: git
      url: https://github.com/aws-robotics/aws-robomaker-small-warehouse-world.git
      version: ros2
    release:
      packages:
      - aws_robomaker_small_warehouse_world
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/aws_robomaker_small_warehouse_world-release.git
    source:
      type: git
      url: https://github.com/aws-robotics/aws-robomaker-small-warehouse-world.git
      version: ros2
    status: maintained
  aws_sdk_cpp_vendor:
    doc:
      type: git
      url: https://github.com/wep21/aws_sdk_cpp_vendor.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/aws_sdk_cpp_vendor-release.git
      version: 0.2.1-3
    source:
      type: git
      url: https://github.com/wep21/aws_sdk_cpp_vendor.git
      version: main
    status: maintained
  axis_camera:
    doc:
      type: git
      url: https://github.com/ros-drivers/axis_camera.git
      version: jazzy-devel
    release:
      packages:
      - axis_camera
      - axis_description
      - axis_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/clearpath-gbp/axis_camera-release.git
      version: 3.0.2-1
    source:
      type: git
      url: https://github.com/ros-drivers/axis_camera.git
      version: jazzy-devel
    status: maintained
  azure_iot_sdk_c:
    doc:
      type: git
      url: https://github.com/Azure/azure-iot-sdk-c.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/azure_iot_sdk_c-release.git
      version: 1.14.0-2
    source:
      type: git
      url: https://github.com/Azure/azure-iot-sdk-c.git
      version: main
    status: maintained
  backward_ros:
    doc:
      type: git
      url: https://github.com/pal-robotics/backward_ros.git
      version: foxy-devel
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/backward_ros-release.git
      version: 1.0.8-1
    source:
      type: git
      url: https://github.com/pal-robotics/backward_ros.git
      version: foxy-devel
    status: maintained
  bag2_to_image:
    doc:
      type: git
      url: https://github.com/wep21/bag2_to_image.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/bag2_to_image-release.git
      version: 0.1.1-1
    source:
      type: git
      url: https://github.com/wep21/bag2_to_image.git
      version: main
    status: maintained
  bcr_arm:
    doc:
      type: git
      url: https://github.com/blackcoffeerobotics/bcr_arm.git
      version: ros2
    release:
      packages:
      - bcr_arm
      - bcr_arm_description
      - bcr_arm_gazebo
      - bcr_arm_moveit_config
      - bcr_arm_ros2
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/bcr_arm-release.git
      version: 0.1.3-1
    source:
      type: git
      url: https://github.com/blackcoffeerobotics/bcr_arm.git
      version: ros2
    status: developed
  bcr_bot:
    doc:
      type: git
      url: https://github.com/blackcoffeerobotics/bcr_bot.git
      version: ros2-jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/blackcoffeerobotics/bcr_bot_ros2-release.git
      version: 2.0.0-2
    source:
      type: git
      url: https://github.com/blackcoffeerobotics/bcr_bot.git
      version: ros2-jazzy
    status: developed
  beckhoff_ads_driver:
    release:
      packages:
      - beckhoff_ads_bringup
      - beckhoff_ads_hardware_interface
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/b-robotized/beckhoff_ads_driver-release.git
      version: 1.0.0-1
    status: maintained
  behaviortree_cpp_v3:
    doc:
      type: git
      url: https://github.com/BehaviorTree/BehaviorTree.CPP.git
      version: v3.8
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/behaviortree_cpp-release.git
      version: 3.8.8-1
    source:
      type: git
      url: https://github.com/BehaviorTree/BehaviorTree.CPP.git
      version: v3.8
    status: developed
  behaviortree_cpp_v4:
    doc:
      type: git
      url: https://github.com/BehaviorTree/BehaviorTree.CPP.git
      version: master
    release:
      packages:
      - behaviortree_cpp
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/behaviortree_cpp_v4-release.git
      version: 4.9.1-1
    source:
      type: git
      url: https://github.com/BehaviorTree/BehaviorTree.CPP.git
      version: master
    status: developed
  beluga:
    doc:
      type: git
      url: https://github.com/Ekumen-OS/beluga.git
      version: main
    release:
      packages:
      - beluga
      - beluga_amcl
      - beluga_ros
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/beluga-release.git
      version: 2.1.1-1
    source:
      test_commits: false
      test_pull_requests: false
      type: git
      url: https://github.com/Ekumen-OS/beluga.git
      version: main
    status: developed
  better_launch:
    doc:
      type: git
      url: https://github.com/dfki-ric/better_launch.git
      version: main
    source:
      type: git
      url: https://github.com/dfki-ric/better_launch.git
      version: main
    status: developed
  bno055:
    doc:
      type: git
      url: https://github.com/flynneva/bno055.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/bno055-release.git
      version: 0.5.0-3
    source:
      type: git
      url: https://github.com/flynneva/bno055.git
      version: main
    status: maintained
  bond_core:
    doc:
      type: git
      url: https://github.com/ros/bond_core.git
      version: ros2
    release:
      packages:
      - bond
      - bond_core
      - bondcpp
      - bondpy
      - smclib
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/bond_core-release.git
      version: 4.2.0-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros/bond_core.git
      version: ros2
    status: maintained
  boost_geometry_util:
    doc:
      type: git
      url: https://github.com/OUXT-Polaris/boost_geometry_util.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/boost_geometry_util-release.git
      version: 0.0.1-5
    source:
      type: git
      url: https://github.com/OUXT-Polaris/boost_geometry_util.git
      version: master
    status: developed
  boost_plugin_loader:
    source:
      type: git
      url: https://github.com/tesseract-robotics/boost_plugin_loader.git
      version: main
  boost_sml_vendor:
    doc:
      type: git
      url: https://github.com/nobleo/boost_sml_vendor.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/boost_sml_vendor-release.git
      version: 1.1.13-1
    source:
      type: git
      url: https://github.com/nobleo/boost_sml_vendor.git
      version: main
    status: maintained
  callback_isolated_executor:
    doc:
      type: git
      url: https://github.com/autowarefoundation/callback_isolated_executor.git
      version: main
    release:
      packages:
      - callback_isolated_executor
      - cie_config_msgs
      - cie_sample_application
      - cie_thread_configurator
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/callback_isolated_executor-release.git
      version: 1.0.0-1
    source:
      type: git
      url: https://github.com/autowarefoundation/callback_isolated_executor.git
      version: main
    status: developed
  camera_aravis2:
    doc:
      type: git
      url: https://github.com/FraunhoferIOSB/camera_aravis2.git
      version: main
    release:
      packages:
      - camera_aravis2
      - camera_aravis2_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/camera_aravis2-release.git
      version: 1.2.0-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/FraunhoferIOSB/camera_aravis2.git
      version: main
    status: maintained
  camera_ros:
    doc:
      type: git
      url: https://github.com/christianrauch/camera_ros.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/camera_ros-release.git
      version: 0.7.0-1
    source:
      type: git
      url: https://github.com/christianrauch/camera_ros.git
      version: main
    status: developed
  canboat_vendor:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/canboat_vendor-release.git
      version: 0.0.6-1
    source:
      type: git
      url: https://github.com/robotic-esp/canboat_vendor.git
      version: master
    status: developed
  canopen_inventus:
    doc:
      type: git
      url: https://github.com/clearpathrobotics/canopen_inventus.git
      version: jazzy
    release:
      packages:
      - canopen_inventus_driver
      - canopen_inventus_interfaces
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/clearpath-gbp/canopen_inventus-release.git
      version: 0.1.3-1
    source:
      type: git
      url: https://github.com/clearpathrobotics/canopen_inventus.git
      version: jazzy
    status: developed
  cartographer:
    doc:
      type: git
      url: https://github.com/ros2/cartographer.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/cartographer-release.git
      version: 2.0.9004-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/cartographer.git
      version: ros2
    status: maintained
  cartographer_ros:
    doc:
      type: git
      url: https://github.com/ros2/cartographer_ros.git
      version: ros2
    release:
      packages:
      - cartographer_ros
      - cartographer_ros_msgs
      - cartographer_rviz
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/cartographer_ros-release.git
      version: 2.0.9003-2
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/cartographer_ros.git
      version: ros2
    status: maintained
  cascade_lifecycle:
    doc:
      type: git
      url: https://github.com/fmrico/cascade_lifecycle.git
      version: rolling-devel
    release:
      packages:
      - cascade_lifecycle_msgs
      - rclcpp_cascade_lifecycle
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/cascade_lifecycle-release.git
      version: 2.0.0-3
    source:
      type: git
      url: https://github.com/fmrico/cascade_lifecycle.git
      version: rolling-devel
    status: maintained
  catch_ros2:
    doc:
      type: git
      url: https://github.com/ngmor/catch_ros2.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/catch_ros2-release.git
      version: 0.2.2-1
    source:
      type: git
      url: https://github.com/ngmor/catch_ros2.git
      version: jazzy
    status: maintained
  class_loader:
    doc:
      type: git
      url: https://github.com/ros/class_loader.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/class_loader-release.git
      version: 2.7.1-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros/class_loader.git
      version: jazzy
    status: maintained
  classic_bags:
    doc:
      type: git
      url: https://github.com/MetroRobots/classic_bags.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/classic_bags-release.git
      version: 0.4.0-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/MetroRobots/classic_bags.git
      version: main
    status: developed
  clearpath_common:
    doc:
      type: git
      url: https://github.com/clearpathrobotics/clearpath_common.git
      version: humble
    release:
      packages:
      - clearpath_bms_broadcaster
      - clearpath_bt_joy
      - clearpath_common
      - clearpath_control
      - clearpath_customization
      - clearpath_description
      - clearpath_diagnostics
      - clearpath_generator_common
      - clearpath_manipulators
      - clearpath_manipulators_description
      - clearpath_mounts_description
      - clearpath_platform_description
      - clearpath_sensors_description
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/clearpath-gbp/clearpath_common-release.git
      version: 2.9.15-1
    source:
      type: git
      url: https://github.com/clearpathrobotics/clearpath_common.git
      version: jazzy
    status: developed
  clearpath_config:
    doc:
      type: git
      url: https://github.com/clearpathrobotics/clearpath_config.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/clearpath-gbp/clearpath_config-release.git
      version: 2.9.6-1
    source:
      type: git
      url: https://github.com/clearpathrobotics/clearpath_config.git
      version: jazzy
    status: maintained
  clearpath_desktop:
    doc:
      type: git
      url: https://github.com/clearpathrobotics/clearpath_desktop.git
      version: jazzy
    release:
      packages:
      - clearpath_config_live
      - clearpath_desktop
      - clearpath_offboard_sensors
      - clearpath_viz
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/clearpath-gbp/clearpath_desktop-release.git
      version: 2.9.1-1
    source:
      type: git
      url: https://github.com/clearpathrobotics/clearpath_desktop.git
      version: jazzy
    status: maintained
  clearpath_msgs:
    doc:
      type: git
      url: https://github.com/clearpathrobotics/clearpath_msgs.git
      version: main
    release:
      packages:
      - clearpath_motor_msgs
      - clearpath_msgs
      - clearpath_platform_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/clearpath-gbp/clearpath_msgs-release.git
      version: 2.7.0-1
    source:
      type: git
      url: https://github.com/clearpathrobotics/clearpath_msgs.git
      version: main
    status: maintained
  clearpath_nav2_demos:
    doc:
      type: git
      url: https://github.com/clearpathrobotics/clearpath_nav2_demos.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/clearpath-gbp/clearpath_nav2_demos-release.git
      version: 2.8.1-1
    source:
      type: git
      url: https://github.com/clearpathrobotics/clearpath_nav2_demos.git
      version: jazzy
    status: maintained
  clearpath_ros2_socketcan_interface:
    doc:
      type: git
      url: https://github.com/clearpathrobotics/clearpath_ros2_socketcan_interface.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/clearpath-gbp/clearpath_ros2_socketcan_interface-release.git
      version: 2.1.4-1
    source:
      type: git
      url: https://github.com/clearpathrobotics/clearpath_ros2_socketcan_interface.git
      version: jazzy
    status: maintained
  clearpath_simulator:
    doc:
      type: git
      url: https://github.com/clearpathrobotics/clearpath_simulator.git
      version: jazzy
    release:
      packages:
      - clearpath_generator_gz
      - clearpath_gz
      - clearpath_simulator
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/clearpath-gbp/clearpath_simulator-release.git
      version: 2.9.4-1
    source:
      type: git
      url: https://github.com/clearpathrobotics/clearpath_simulator.git
      version: jazzy
    status: maintained
  clearpath_tests:
    doc:
      type: git
      url: https://github.com/clearpathrobotics/clearpath_tests.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/clearpath-gbp/clearpath_tests-release.git
      version: 2.3.1-1
    source:
      type: git
      url: https://github.com/clearpathrobotics/clearpath_tests.git
      version: jazzy
    status: developed
  clips_executive:
    doc:
      type: git
      url: https://github.com/carologistics/clips_executive.git
      version: master
    release:
      packages:
      - clips_executive
      - cx_ament_index_plugin
      - cx_bringup
      - cx_clips_env_manager
      - cx_config_plugin
      - cx_example_plugin
      - cx_executive_plugin
      - cx_file_load_plugin
      - cx_msgs
      - cx_plugin
      - cx_protobuf_plugin
      - cx_ros_comm_gen
      - cx_ros_msgs_plugin
      - cx_ros_param_plugin
      - cx_tf2_pose_tracker_plugin
      - cx_tutorial_agents
      - cx_utils
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/clips_executive-release.git
      version: 0.1.3-1
    source:
      type: git
      url: https://github.com/carologistics/clips_executive.git
      version: master
    status: maintained
  clips_vendor:
    doc:
      type: git
      url: https://github.com/carologistics/clips_vendor.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/clips_vendor-release.git
      version: 6.4.4-1
    source:
      type: git
      url: https://github.com/carologistics/clips_vendor.git
      version: main
    status: maintained
  cloudini:
    doc:
      type: git
      url: https://github.com/facontidavide/cloudini.git
      version: main
    release:
      packages:
      - cloudini_lib
      - cloudini_ros
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/facontidavide/cloudini-release.git
      version: 1.1.0-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/facontidavide/cloudini.git
      version: main
    status: maintained
  cm_executors:
    doc:
      type: git
      url: https://github.com/cellumation/cm_executors.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/cm_executors-release.git
      version: 0.9.1-1
    source:
      type: git
      url: https://github.com/cellumation/cm_executors.git
      version: master
    status: maintained
  coal:
    doc:
      type: git
      url: https://github.com/coal-library/coal.git
      version: devel
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/coal-release.git
      version: 3.0.3-2
    source:
      test_commits: false
      type: git
      url: https://github.com/coal-library/coal.git
      version: devel
    status: developed
  cob_common:
    doc:
      type: git
      url: https://github.com/4am-robotics/cob_common.git
      version: foxy
    release:
      packages:
      - cob_actions
      - cob_msgs
      - cob_srvs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/cob_common-release.git
      version: 2.8.12-1
    source:
      type: git
      url: https://github.com/4am-robotics/cob_common.git
      version: foxy
    status: maintained
  coin_d4_driver:
    doc:
      type: git
      url: https://github.com/ROBOTIS-GIT/coin_d4_driver.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/coin_d4_driver-release.git
      version: 1.0.1-1
    source:
      type: git
      url: https://github.com/ROBOTIS-GIT/coin_d4_driver.git
      version: jazzy
    status: developed
  color_names:
    doc:
      type: git
      url: https://github.com/OUXT-Polaris/color_names.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/color_names-release.git
      version: 0.0.3-6
    source:
      type: git
      url: https://github.com/OUXT-Polaris/color_names-release.git
      version: master
    status: developed
  color_util:
    doc:
      type: git
      url: https://github.com/MetroRobots/color_util.git
      version: pre_kilted
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/color_util-release.git
      version: 1.0.2-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/MetroRobots/color_util.git
      version: pre_kilted
    status: developed
  common_interfaces:
    doc:
      type: git
      url: https://github.com/ros2/common_interfaces.git
      version: jazzy
    release:
      packages:
      - actionlib_msgs
      - common_interfaces
      - diagnostic_msgs
      - geometry_msgs
      - nav_msgs
      - sensor_msgs
      - sensor_msgs_py
      - shape_msgs
      - std_msgs
      - std_srvs
      - stereo_msgs
      - trajectory_msgs
      - visualization_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/common_interfaces-release.git
      version: 5.3.8-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/common_interfaces.git
      version: jazzy
    status: maintained
  compass:
    doc:
      type: git
      url: https://github.com/ctu-vras/compass.git
      version: ros2
    release:
      packages:
      - compass_conversions
      - compass_interfaces
      - magnetic_model
      - magnetometer_compass
      - magnetometer_pipeline
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/compass-release.git
      version: 3.0.2-1
    source:
      type: git
      url: https://github.com/ctu-vras/compass.git
      version: ros2
    status: maintained
  connection_inspector:
    doc:
      type: git
      url: https://github.com/ksatyaki/ros2_node_inspector.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/DynoRobotics/connection_inspector-release.git
      version: 1.0.1-1
    source:
      type: git
      url: https://github.com/ksatyaki/ros2_node_inspector.git
      version: master
    status: maintained
  console_bridge_vendor:
    doc:
      type: git
      url: https://github.com/ros2/console_bridge_vendor.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/console_bridge_vendor-release.git
      version: 1.7.2-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/console_bridge_vendor.git
      version: jazzy
    status: maintained
  control_box_rst:
    doc:
      type: git
      url: https://github.com/rst-tu-dortmund/control_box_rst.git
      version: foxy-devel
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/control_box_rst-release.git
      version: 0.0.7-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/rst-tu-dortmund/control_box_rst.git
      version: foxy-devel
    status: developed
  control_msgs:
    doc:
      type: git
      url: https://github.com/ros-controls/control_msgs.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/control_msgs-release.git
      version: 5.9.0-1
    source:
      type: git
      url: https://github.com/ros-controls/control_msgs.git
      version: jazzy
    status: maintained
  control_toolbox:
    doc:
      type: git
      url: https://github.com/ros-controls/control_toolbox.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/control_toolbox-release.git
      version: 4.11.1-1
    source:
      type: git
      url: https://github.com/ros-controls/control_toolbox.git
      version: jazzy
    status: maintained
  cpp_polyfills:
    doc:
      type: git
      url: https://github.com/PickNikRobotics/cpp_polyfills.git
      version: humble
    release:
      packages:
      - tcb_span
      - tl_expected
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/cpp_polyfills-release.git
      version: 1.3.2-1
    source:
      type: git
      url: https://github.com/PickNikRobotics/cpp_polyfills.git
      version: humble
    status: maintained
  crane_plus:
    doc:
      type: git
      url: https://github.com/rt-net/crane_plus.git
      version: master
    release:
      packages:
      - crane_plus
      - crane_plus_control
      - crane_plus_description
      - crane_plus_examples
      - crane_plus_gazebo
      - crane_plus_moveit_config
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/crane_plus-release.git
      version: 3.0.0-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/rt-net/crane_plus.git
      version: master
    status: maintained
  cras_msgs:
    doc:
      type: git
      url: https://github.com/ctu-vras/cras_msgs.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/cras_msgs-release.git
      version: 2.0.1-1
    source:
      type: git
      url: https://github.com/ctu-vras/cras_msgs.git
      version: master
    status: developed
  cras_ros_utils:
    doc:
      type: git
      url: https://github.com/ctu-vras/ros-utils.git
      version: ros2
    release:
      packages:
      - cras_bag_tools
      - cras_cpp_common
      - cras_lint
      - cras_topic_tools
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/cras_ros_utils-release.git
      version: 3.0.1-1
    source:
      type: git
      url: https://github.com/ctu-vras/ros-utils.git
      version: ros2
    status: developed
  crazyflie:
    source:
      type: git
      url: https://github.com/IMRCLab/crazyswarm2.git
      version: main
    status: developed
  crazyswarm2:
    doc:
      type: git
      url: https://github.com/IMRCLab/crazyswarm2.git
      version: main
    release:
      packages:
      - crazyflie
      - crazyflie_description
      - crazyflie_examples
      - crazyflie_interfaces
      - crazyflie_py
      - crazyflie_server_cpp
      - crazyflie_server_py
      - crazyflie_sim
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/crazyswarm2-release.git
      version: 1.0.7-1
    source:
      type: git
      url: https://github.com/IMRCLab/crazyswarm2.git
      version: main
    status: developed
  create3_examples:
    doc:
      type: git
      url: https://github.com/iRobotEducation/create3_examples.git
      version: jazzy
    release:
      packages:
      - create3_coverage
      - create3_examples_msgs
      - create3_examples_py
      - create3_lidar_slam
      - create3_republisher
      - create3_teleop
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/create3_examples-release.git
      version: 1.0.0-1
    source:
      type: git
      url: https://github.com/iRobotEducation/create3_examples.git
      version: jazzy
    status: developed
  create3_sim:
    doc:
      type: git
      url: https://github.com/iRobotEducation/create3_sim.git
      version: jazzy
    release:
      packages:
      - irobot_create_common_bringup
      - irobot_create_control
      - irobot_create_description
      - irobot_create_gz_bringup
      - irobot_create_gz_plugins
      - irobot_create_gz_sim
      - irobot_create_gz_toolbox
      - irobot_create_nodes
      - irobot_create_toolbox
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/create3_sim-release.git
      version: 3.0.4-1
    source:
      type: git
      url: https://github.com/iRobotEducation/create3_sim.git
      version: jazzy
    status: developed
  crocoddyl:
    doc:
      type: git
      url: https://github.com/loco-3d/crocoddyl.git
      version: devel
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/crocoddyl-release.git
      version: 3.2.1-2
    source:
      test_commits: false
      type: git
      url: https://github.com/loco-3d/crocoddyl.git
      version: devel
    status: developed
  crx_kinematics:
    doc:
      type: git
      url: https://github.com/danielcranston/crx_kinematics.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/crx_kinematics-release.git
      version: 1.0.0-1
    source:
      type: git
      url: https://github.com/danielcranston/crx_kinematics.git
      version: master
    status: developed
  cudnn_cmake_module:
    doc:
      type: git
      url: https://github.com/tier4/cudnn_cmake_module.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/cudnn_cmake_module-release.git
      version: 0.0.1-6
    source:
      type: git
      url: https://github.com/tier4/cudnn_cmake_module.git
      version: main
    status: maintained
  cyclonedds:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/cyclonedds-release.git
      version: 0.10.5-1
    source:
      type: git
      url: https://github.com/eclipse-cyclonedds/cyclonedds.git
      version: releases/0.10.x
    status: maintained
  daheng4ros:
    doc:
      type: git
      url: https://github.com/vdovetzi/daheng4ros.git
      version: jazzy
    source:
      type: git
      url: https://github.com/vdovetzi/daheng4ros.git
      version: jazzy
    status: maintained
  data_tamer:
    doc:
      type: git
      url: https://github.com/PickNikRobotics/data_tamer.git
      version: main
    release:
      packages:
      - data_tamer_cpp
      - data_tamer_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/data_tamer-release.git
      version: 0.9.4-4
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/PickNikRobotics/data_tamer.git
      version: main
    status: developed
  data_tamer_tools:
    doc:
      type: git
      url: https://gitlab.com/jlack/data_tamer_tools.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/data_tamer_tools-release.git
      version: 0.4.0-1
    source:
      type: git
      url: https://gitlab.com/jlack/data_tamer_tools.git
      version: main
    status: developed
  dataspeed_can:
    doc:
      type: git
      url: https://bitbucket.org/dataspeedinc/dataspeed_can.git
      version: ros2
    release:
      packages:
      - dataspeed_can
      - dataspeed_can_msg_filters
      - dataspeed_can_msgs
      - dataspeed_can_tools
      - dataspeed_can_usb
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/DataspeedInc-release/dataspeed_can-release.git
      version: 2.0.7-1
    source:
      type: git
      url: https://bitbucket.org/dataspeedinc/dataspeed_can.git
      version: ros2
    status: maintained
  dbw_ros:
    doc:
      type: git
      url: https://bitbucket.org/dataspeedinc/dbw_ros.git
      version: ros2
    release:
      packages:
      - ds_dbw
      - ds_dbw_can
      - ds_dbw_joystick_demo
      - ds_dbw_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/DataspeedInc-release/dbw_ros-release.git
      version: 2.4.0-1
    source:
      type: git
      url: https://bitbucket.org/dataspeedinc/dbw_ros.git
      version: ros2
    status: developed
  demos:
    doc:
      type: git
      url: https://github.com/ros2/demos.git
      version: jazzy
    release:
      packages:
      - action_tutorials_cpp
      - action_tutorials_interfaces
      - action_tutorials_py
      - composition
      - demo_nodes_cpp
      - demo_nodes_cpp_native
      - demo_nodes_py
      - dummy_map_server
      - dummy_robot_bringup
      - dummy_sensors
      - image_tools
      - intra_process_demo
      - lifecycle
      - lifecycle_py
      - logging_demo
      - pendulum_control
      - pendulum_msgs
      - quality_of_service_demo_cpp
      - quality_of_service_demo_py
      - topic_monitor
      - topic_statistics_demo
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/demos-release.git
      version: 0.33.11-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/demos.git
      version: jazzy
    status: developed
  dendros:
    doc:
      type: git
      url: https://github.com/mlisi1/DendROS.git
      version: main
    source:
      type: git
      url: https://github.com/mlisi1/DendROS.git
      version: main
    status: developed
  depth_obstacle_detect_ros:
    doc:
      type: git
      url: https://github.com/analogdevicesinc/depth-obstacle-detect-ros.git
      version: jazzy-devel
    release:
      packages:
      - depth_obstacle_detect_ros
      - depth_obstacle_detect_ros_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/depth_obstacle_detect_ros-release.git
      version: 2.0.0-1
    source:
      type: git
      url: https://github.com/analogdevicesinc/depth-obstacle-detect-ros.git
      version: jazzy-devel
    status: maintained
  depthai:
    doc:
      type: git
      url: https://github.com/luxonis/depthai-core.git
      version: ros-release
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/luxonis/depthai-core-release.git
      version: 2.31.1-1
    source:
      type: git
      url: https://github.com/luxonis/depthai-core.git
      version: ros-release
    status: developed
  depthai-ros:
    doc:
      type: git
      url: https://github.com/luxonis/depthai-ros.git
      version: jazzy
    release:
      packages:
      - depthai-ros
      - depthai_bridge
      - depthai_descriptions
      - depthai_examples
      - depthai_filters
      - depthai_ros_driver
      - depthai_ros_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/luxonis/depthai-ros-release.git
      version: 2.12.2-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/luxonis/depthai-ros.git
      version: jazzy
    status: developed
  depthai_ros_v3:
    doc:
      type: git
      url: https://github.com/luxonis/depthai-ros.git
      version: develop-old
    release:
      packages:
      - depthai_bridge_v3
      - depthai_descriptions_v3
      - depthai_examples_v3
      - depthai_filters_v3
      - depthai_ros_driver_v3
      - depthai_ros_msgs_v3
      - depthai_ros_v3
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/luxonis/depthai-ros-v3-release.git
      version: 3.2.1-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/luxonis/depthai-ros.git
      version: develop-old
    status: developed
  depthai_v3:
    doc:
      type: git
      url: https://github.com/luxonis/depthai-core.git
      version: ros-old-devel
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/luxonis/depthai-core-v3-release.git
      version: 3.9.0-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/luxonis/depthai-core.git
      version: ros-old-devel
    status: developed
  depthimage_to_laserscan:
    doc:
      type: git
      url: https://github.com/ros-perception/depthimage_to_laserscan.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/depthimage_to_laserscan-release.git
      version: 2.5.1-3
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros-perception/depthimage_to_laserscan.git
      version: ros2
    status: maintained
  diagnostics:
    doc:
      type: git
      url: https://github.com/ros/diagnostics.git
      version: ros2-jazzy
    release:
      packages:
      - diagnostic_aggregator
      - diagnostic_common_diagnostics
      - diagnostic_remote_logging
      - diagnostic_updater
      - diagnostics
      - self_test
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/diagnostics-release.git
      version: 4.2.7-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros/diagnostics.git
      version: ros2-jazzy
    status: maintained
  dolly:
    doc:
      type: git
      url: https://github.com/chapulina/dolly.git
      version: galactic
    release:
      packages:
      - dolly
      - dolly_follow
      - dolly_gazebo
      - dolly_ignition
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/dolly-release.git
      version: 0.4.0-6
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/chapulina/dolly.git
      version: galactic
    status: developed
  domain_bridge:
    doc:
      type: git
      url: https://github.com/ros2/domain_bridge.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/domain_bridge-release.git
      version: 0.5.0-5
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/domain_bridge.git
      version: main
    status: developed
  doom_ros:
    source:
      type: git
      url: https://github.com/gstavrinos/doom_ros.git
      version: master
    status: developed
  dual_laser_merger:
    doc:
      type: git
      url: https://github.com/pradyum/dual_laser_merger.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/dual_laser_merger-release.git
      version: 0.3.1-1
    source:
      type: git
      url: https://github.com/pradyum/dual_laser_merger.git
      version: jazzy
    status: developed
  dynamixel_hardware:
    doc:
      type: git
      url: https://github.com/dynamixel-community/dynamixel_hardware.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/dynamixel_hardware-release.git
      version: 0.5.0-1
    source:
      type: git
      url: https://github.com/dynamixel-community/dynamixel_hardware.git
      version: jazzy
    status: end-of-life
    status_description: Use dynamixel_hardware_interface; see https://github.com/dynamixel-community/dynamixel_hardware
  dynamixel_hardware_interface:
    doc:
      type: git
      url: https://github.com/ROBOTIS-GIT/dynamixel_hardware_interface.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/dynamixel_hardware_interface-release.git
      version: 1.5.2-1
    source:
      type: git
      url: https://github.com/ROBOTIS-GIT/dynamixel_hardware_interface.git
      version: jazzy
    status: developed
  dynamixel_interfaces:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/dynamixel_interfaces-release.git
      version: 1.0.1-1
    source:
      type: git
      url: https://github.com/ROBOTIS-GIT/dynamixel_interfaces.git
      version: jazzy
    status: developed
  dynamixel_sdk:
    doc:
      type: git
      url: https://github.com/ROBOTIS-GIT/DynamixelSDK.git
      version: ros2
    release:
      packages:
      - dynamixel_sdk
      - dynamixel_sdk_custom_interfaces
      - dynamixel_sdk_examples
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/dynamixel_sdk-release.git
      version: 4.0.3-1
    source:
      type: git
      url: https://github.com/ROBOTIS-GIT/DynamixelSDK.git
      version: ros2
    status: maintained
  dynamixel_workbench:
    doc:
      type: git
      url: https://github.com/ROBOTIS-GIT/dynamixel-workbench.git
      version: ros2
    release:
      packages:
      - dynamixel_workbench
      - dynamixel_workbench_toolbox
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/dynamixel_workbench-release.git
      version: 2.2.5-1
    source:
      type: git
      url: https://github.com/ROBOTIS-GIT/dynamixel-workbench.git
      version: ros2
    status: maintained
  dynamixel_workbench_msgs:
    doc:
      type: git
      url: https://github.com/ROBOTIS-GIT/dynamixel-workbench-msgs.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/dynamixel_workbench_msgs-release.git
      version: 2.1.0-1
    source:
      type: git
      url: https://github.com/ROBOTIS-GIT/dynamixel-workbench-msgs.git
      version: ros2
    status: maintained
  easynav:
    doc:
      type: git
      url: https://github.com/EasyNavigation/EasyNavigation.git
      version: jazzy
    release:
      packages:
      - easynav
      - easynav_common
      - easynav_controller
      - easynav_core
      - easynav_interfaces
      - easynav_localizer
      - easynav_maps_manager
      - easynav_planner
      - easynav_sensors
      - easynav_support_py
      - easynav_system
      - easynav_tools
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/EasyNavigation/EasyNavigation-release.git
      version: 0.4.0-1
    source:
      type: git
      url: https://github.com/EasyNavigation/EasyNavigation.git
      version: jazzy
    status: developed
  easynav_plugins:
    doc:
      type: git
      url: https://github.com/EasyNavigation/easynav_plugins.git
      version: jazzy
    release:
      packages:
      - easynav_bonxai_maps_manager
      - easynav_costmap_common
      - easynav_costmap_localizer
      - easynav_costmap_maps_manager
      - easynav_costmap_planner
      - easynav_fusion_localizer
      - easynav_gps_localizer
      - easynav_mpc_controller
      - easynav_mppi_controller
      - easynav_navmap_localizer
      - easynav_navmap_maps_manager
      - easynav_navmap_planner
      - easynav_octomap_maps_manager
      - easynav_regulated_pp_controller
      - easynav_routes_maps_manager
      - easynav_serest_controller
      - easynav_simple_common
      - easynav_simple_controller
      - easynav_simple_localizer
      - easynav_simple_maps_manager
      - easynav_simple_planner
      - easynav_vff_controller
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/EasyNavigation/easynav_plugins-release.git
      version: 0.4.0-1
    source:
      type: git
      url: https://github.com/EasyNavigation/easynav_plugins.git
      version: jazzy
    status: developed
  ecal:
    doc:
      type: git
      url: https://github.com/eclipse-ecal/ecal.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ecal-release.git
    source:
      type: git
      url: https://github.com/eclipse-ecal/ecal.git
      version: master
    status: developed
  ecl_core:
    doc:
      type: git
      url: https://github.com/stonier/ecl_core.git
      version: release/1.2.x
    release:
      packages:
      - ecl_command_line
      - ecl_concepts
      - ecl_containers
      - ecl_converters
      - ecl_core
      - ecl_core_apps
      - ecl_devices
      - ecl_eigen
      - ecl_exceptions
      - ecl_filesystem
      - ecl_formatters
      - ecl_geometry
      - ecl_ipc
      - ecl_linear_algebra
      - ecl_manipulators
      - ecl_math
      - ecl_mobile_robot
      - ecl_mpl
      - ecl_sigslots
      - ecl_statistics
      - ecl_streams
      - ecl_threads
      - ecl_time
      - ecl_type_traits
      - ecl_utilities
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ecl_core-release.git
      version: 1.2.1-5
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/stonier/ecl_core.git
      version: release/1.2.x
    status: maintained
  ecl_lite:
    doc:
      type: git
      url: https://github.com/stonier/ecl_lite.git
      version: release/1.2.x
    release:
      packages:
      - ecl_config
      - ecl_console
      - ecl_converters_lite
      - ecl_errors
      - ecl_io
      - ecl_lite
      - ecl_sigslots_lite
      - ecl_time_lite
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ecl_lite-release.git
      version: 1.2.0-5
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/stonier/ecl_lite.git
      version: release/1.2.x
    status: maintained
  ecl_tools:
    doc:
      type: git
      url: https://github.com/stonier/ecl_tools.git
      version: release/1.0.x
    release:
      packages:
      - ecl_build
      - ecl_license
      - ecl_tools
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ecl_tools-release.git
      version: 1.0.3-5
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/stonier/ecl_tools.git
      version: devel
    status: maintained
  eigen3_cmake_module:
    doc:
      type: git
      url: https://github.com/ros2/eigen3_cmake_module.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/eigen3_cmake_module-release.git
      version: 0.3.1-1
    source:
      type: git
      url: https://github.com/ros2/eigen3_cmake_module.git
      version: jazzy
    status: maintained
  eigen_stl_containers:
    doc:
      type: git
      url: https://github.com/ros/eigen_stl_containers.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/eigen_stl_containers-release.git
      version: 1.1.0-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros/eigen_stl_containers.git
      version: ros2
    status: maintained
  eigenpy:
    doc:
      type: git
      url: https://github.com/stack-of-tasks/eigenpy.git
      version: devel
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/eigenpy-release.git
      version: 3.13.0-1
    source:
      test_commits: false
      type: git
      url: https://github.com/stack-of-tasks/eigenpy.git
      version: devel
    status: maintained
  eiquadprog:
    doc:
      type: git
      url: https://github.com/stack-of-tasks/eiquadprog.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/eiquadprog-release.git
      version: 1.3.2-1
    source:
      test_commits: false
      type: git
      url: https://github.com/stack-of-tasks/eiquadprog.git
      version: devel
    status: maintained
  ess_imu_driver2:
    doc:
      type: git
      url: https://github.com/cubicleguy/ess_imu_driver2.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ess_imu_driver2-release.git
      version: 2.0.4-1
    source:
      type: git
      url: https://github.com/cubicleguy/ess_imu_driver2.git
      version: jazzy
    status: maintained
  etsi_its_messages:
    doc:
      type: git
      url: https://github.com/ika-rwth-aachen/etsi_its_messages.git
      version: main
    release:
      packages:
      - etsi_its_cam_coding
      - etsi_its_cam_conversion
      - etsi_its_cam_msgs
      - etsi_its_cam_ts_coding
      - etsi_its_cam_ts_conversion
      - etsi_its_cam_ts_msgs
      - etsi_its_coding
      - etsi_its_conversion
      - etsi_its_conversion_srvs
      - etsi_its_cpm_ts_coding
      - etsi_its_cpm_ts_conversion
      - etsi_its_cpm_ts_msgs
      - etsi_its_denm_coding
      - etsi_its_denm_conversion
      - etsi_its_denm_msgs
      - etsi_its_denm_ts_coding
      - etsi_its_denm_ts_conversion
      - etsi_its_denm_ts_msgs
      - etsi_its_ivim_ts_coding
      - etsi_its_ivim_ts_conversion
      - etsi_its_ivim_ts_msgs
      - etsi_its_mapem_ts_coding
      - etsi_its_mapem_ts_conversion
      - etsi_its_mapem_ts_msgs
      - etsi_its_mcm_uulm_coding
      - etsi_its_mcm_uulm_conversion
      - etsi_its_mcm_uulm_msgs
      - etsi_its_messages
      - etsi_its_msgs
      - etsi_its_msgs_utils
      - etsi_its_primitives_conversion
      - etsi_its_rviz_plugins
      - etsi_its_spatem_ts_coding
      - etsi_its_spatem_ts_conversion
      - etsi_its_spatem_ts_msgs
      - etsi_its_vam_ts_coding
      - etsi_its_vam_ts_conversion
      - etsi_its_vam_ts_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/etsi_its_messages-release.git
      version: 3.5.0-1
    source:
      type: git
      url: https://github.com/ika-rwth-aachen/etsi_its_messages.git
      version: main
    status: maintained
  event_camera_codecs:
    doc:
      type: git
      url: https://github.com/ros-event-camera/event_camera_codecs.git
      version: release
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/event_camera_codecs-release.git
      version: 3.0.0-1
    source:
      type: git
      url: https://github.com/ros-event-camera/event_camera_codecs.git
      version: release
    status: developed
  event_camera_msgs:
    doc:
      type: git
      url: https://github.com/ros-event-camera/event_camera_msgs.git
      version: release
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/event_camera_msgs-release.git
      version: 2.0.1-1
    source:
      type: git
      url: https://github.com/ros-event-camera/event_camera_msgs.git
      version: release
    status: developed
  event_camera_py:
    doc:
      type: git
      url: https://github.com/ros-event-camera/event_camera_py.git
      version: release
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/event_camera_py-release.git
      version: 3.0.0-1
    source:
      type: git
      url: https://github.com/ros-event-camera/event_camera_py.git
      version: release
    status: developed
  event_camera_renderer:
    doc:
      type: git
      url: https://github.com/ros-event-camera/event_camera_renderer.git
      version: release
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/event_camera_renderer-release.git
      version: 3.0.0-1
    source:
      type: git
      url: https://github.com/ros-event-camera/event_camera_renderer.git
      version: release
    status: developed
  event_camera_tools:
    doc:
      type: git
      url: https://github.com/ros-event-camera/event_camera_tools.git
      version: release
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/event_camera_tools-release.git
      version: 3.1.4-1
    source:
      type: git
      url: https://github.com/ros-event-camera/event_camera_tools.git
      version: release
    status: developed
  event_image_reconstruction_fibar:
    doc:
      type: git
      url: https://github.com/ros-event-camera/event_image_reconstruction_fibar.git
      version: release
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/event_image_reconstruction_fibar-release.git
      version: 3.0.3-1
    source:
      type: git
      url: https://github.com/ros-event-camera/event_image_reconstruction_fibar.git
      version: release
    status: developed
  ewellix_lift_common:
    doc:
      type: git
      url: https://github.com/clearpathrobotics/ewellix_lift_common.git
      version: jazzy
    release:
      packages:
      - ewellix_description
      - ewellix_interfaces
      - ewellix_lift_common
      - ewellix_moveit_config
      - ewellix_sim
      - ewellix_viz
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/clearpath-gbp/ewellix_lift_common-release.git
      version: 0.2.1-2
    source:
      type: git
      url: https://github.com/clearpathrobotics/ewellix_lift_common.git
      version: jazzy
    status: maintained
  example_interfaces:
    doc:
      type: git
      url: https://github.com/ros2/example_interfaces.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/example_interfaces-release.git
      version: 0.12.1-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/example_interfaces.git
      version: jazzy
    status: maintained
  examples:
    doc:
      type: git
      url: https://github.com/ros2/examples.git
      version: jazzy
    release:
      packages:
      - examples_rclcpp_async_client
      - examples_rclcpp_cbg_executor
      - examples_rclcpp_minimal_action_client
      - examples_rclcpp_minimal_action_server
      - examples_rclcpp_minimal_client
      - examples_rclcpp_minimal_composition
      - examples_rclcpp_minimal_publisher
      - examples_rclcpp_minimal_service
      - examples_rclcpp_minimal_subscriber
      - examples_rclcpp_minimal_timer
      - examples_rclcpp_multithreaded_executor
      - examples_rclcpp_wait_set
      - examples_rclpy_executors
      - examples_rclpy_guard_conditions
      - examples_rclpy_minimal_action_client
      - examples_rclpy_minimal_action_server
      - examples_rclpy_minimal_client
      - examples_rclpy_minimal_publisher
      - examples_rclpy_minimal_service
      - examples_rclpy_minimal_subscriber
      - examples_rclpy_pointcloud_publisher
      - launch_testing_examples
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/examples-release.git
      version: 0.19.7-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/examples.git
      version: jazzy
    status: maintained
  fadecandy_ros:
    doc:
      type: git
      url: https://github.com/eurogroep/fadecandy_ros.git
      version: ros2
    release:
      packages:
      - fadecandy_driver
      - fadecandy_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/eurogroep/fadecandy_ros-release.git
      version: 1.0.2-2
  fastcdr:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/fastcdr-release.git
      version: 2.2.7-1
    source:
      test_commits: false
      test_pull_requests: false
      type: git
      url: https://github.com/eProsima/Fast-CDR.git
      version: 2.2.x
    status: maintained
  fastrtps:
    doc:
      type: git
      url: https://github.com/eProsima/Fast-RTPS.git
      version: 2.14.x
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/fastdds-release.git
      version: 2.14.6-1
    source:
      test_commits: true
      test_pull_requests: false
      type: git
      url: https://github.com/eProsima/Fast-DDS.git
      version: 2.14.x
    status: maintained
  feetech_ros2_driver:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/feetech_ros2_driver-release.git
      version: 0.2.2-1
    source:
      type: git
      url: https://github.com/ros-physical-ai/feetech_ros2_driver.git
      version: main
    status: developed
  ffmpeg_encoder_decoder:
    doc:
      type: git
      url: https://github.com/ros-misc-utilities/ffmpeg_encoder_decoder.git
      version: release
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ffmpeg_encoder_decoder-release.git
      version: 3.0.1-1
    source:
      type: git
      url: https://github.com/ros-misc-utilities/ffmpeg_encoder_decoder.git
      version: release
    status: developed
  ffmpeg_image_transport:
    doc:
      type: git
      url: https://github.com/ros-misc-utilities/ffmpeg_image_transport.git
      version: release
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ffmpeg_image_transport-release.git
      version: 3.0.4-1
    source:
      type: git
      url: https://github.com/ros-misc-utilities/ffmpeg_image_transport.git
      version: release
    status: developed
  ffmpeg_image_transport_msgs:
    doc:
      type: git
      url: https://github.com/ros-misc-utilities/ffmpeg_image_transport_msgs.git
      version: release
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ffmpeg_image_transport_msgs-release.git
      version: 1.3.0-1
    source:
      type: git
      url: https://github.com/ros-misc-utilities/ffmpeg_image_transport_msgs.git
      version: release
    status: developed
  ffmpeg_image_transport_tools:
    doc:
      type: git
      url: https://github.com/ros-misc-utilities/ffmpeg_image_transport_tools.git
      version: release
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ffmpeg_image_transport_tools-release.git
      version: 3.0.1-1
    source:
      type: git
      url: https://github.com/ros-misc-utilities/ffmpeg_image_transport_tools.git
      version: release
    status: developed
  fibar_lib:
    doc:
      type: git
      url: https://github.com/ros-event-camera/fibar_lib.git
      version: release
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/fibar_lib-release.git
      version: 1.0.2-1
    source:
      type: git
      url: https://github.com/ros-event-camera/fibar_lib.git
      version: release
    status: developed
  fields2cover:
    doc:
      type: git
      url: https://github.com/Fields2Cover/fields2cover.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/fields2cover-release.git
      version: 2.0.0-10
    source:
      type: git
      url: https://github.com/Fields2Cover/fields2cover.git
      version: main
    status: developed
  filters:
    doc:
      type: git
      url: https://github.com/ros/filters.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/filters-release.git
      version: 2.2.2-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros/filters.git
      version: ros2
    status: maintained
  find_object_2d:
    doc:
      type: git
      url: https://github.com/introlab/find-object.git
      version: rolling-devel
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/find_object_2d-release.git
      version: 0.7.1-2
    source:
      type: git
      url: https://github.com/introlab/find-object.git
      version: rolling-devel
    status: maintained
  fkie_message_filters:
    doc:
      type: git
      url: https://github.com/fkie/message_filters.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/fkie_message_filters-release.git
      version: 3.4.0-1
    source:
      type: git
      url: https://github.com/fkie/message_filters.git
      version: ros2
    status: maintained
  fkie_multi_agent_suite:
    doc:
      type: git
      url: https://github.com/fkie/fkie-multi-agent-suite.git
      version: master
    source:
      type: git
      url: https://github.com/fkie/fkie-multi-agent-suite.git
      version: master
  fkie_potree_rviz_plugin:
    source:
      type: git
      url: https://github.com/fkie/potree_rviz_plugin.git
      version: ros2
    status: developed
  flex_sync:
    doc:
      type: git
      url: https://github.com/ros-misc-utilities/flex_sync.git
      version: release
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/flex_sync-release.git
      version: 2.0.1-1
    source:
      type: git
      url: https://github.com/ros-misc-utilities/flex_sync.git
      version: release
    status: developed
  flexbe_behavior_engine:
    doc:
      type: git
      url: https://github.com/flexbe/flexbe_behavior_engine.git
      version: rolling
    release:
      packages:
      - flexbe_behavior_engine
      - flexbe_core
      - flexbe_input
      - flexbe_mirror
      - flexbe_msgs
      - flexbe_onboard
      - flexbe_states
      - flexbe_testing
      - flexbe_widget
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/flexbe_behavior_engine-release.git
      version: 3.0.7-1
    source:
      type: git
      url: https://github.com/flexbe/flexbe_behavior_engine.git
      version: rolling
    status: developed
  flir_camera_driver:
    doc:
      type: git
      url: https://github.com/ros-drivers/flir_camera_driver.git
      version: ros2-release
    release:
      packages:
      - flir_camera_description
      - flir_camera_msgs
      - spinnaker_camera_driver
      - spinnaker_synchronized_camera_driver
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/flir_camera_driver-release.git
      version: 3.0.5-1
    source:
      type: git
      url: https://github.com/ros-drivers/flir_camera_driver.git
      version: ros2-release
    status: maintained
  flir_ptu:
    doc:
      type: git
      url: https://github.com/ros-drivers/flir_ptu.git
      version: ros2
    release:
      packages:
      - flir_ptu_description
      - flir_ptu_driver
      - flir_ptu_viz
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros-drivers-gbp/flir_ptu-release.git
      version: 1.0.2-1
    source:
      type: git
      url: https://github.com/ros-drivers/flir_ptu.git
      version: ros2
    status: maintained
  fluent_rviz:
    doc:
      type: git
      url: https://github.com/ForteFibre/FluentRviz.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/fluent_rviz-release.git
      version: 0.0.3-5
    source:
      type: git
      url: https://github.com/ForteFibre/FluentRviz.git
      version: ros2
    status: developed
  fmi_adapter:
    doc:
      type: git
      url: https://github.com/boschresearch/fmi_adapter.git
      version: jazzy
    release:
      packages:
      - fmi_adapter
      - fmi_adapter_examples
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/fmi_adapter-release.git
      version: 2.1.2-1
    source:
      type: git
      url: https://github.com/boschresearch/fmi_adapter.git
      version: jazzy
    status: maintained
  fmilibrary_vendor:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/fmilibrary_vendor-release.git
      version: 1.0.1-1
    source:
      type: git
      url: https://github.com/boschresearch/fmilibrary_vendor.git
      version: jazzy
    status: maintained
  foonathan_memory_vendor:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/foonathan_memory_vendor-release.git
      version: 1.3.1-3
    source:
      type: git
      url: https://github.com/eProsima/foonathan_memory_vendor.git
      version: master
    status: maintained
  four_wheel_steering_msgs:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/four_wheel_steering_msgs-release.git
      version: 2.0.1-6
    source:
      type: git
      url: https://github.com/ros-drivers/four_wheel_steering_msgs.git
      version: ros2
    status: maintained
  foxglove-sdk:
    doc:
      type: git
      url: https://github.com/foxglove/foxglove-sdk.git
      version: main
    release:
      packages:
      - foxglove_bridge
      - foxglove_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/foxglove_bridge-release.git
      version: 3.4.3-1
    source:
      type: git
      url: https://github.com/foxglove/foxglove-sdk.git
      version: main
    status: developed
  foxglove_compressed_video_transport:
    doc:
      type: git
      url: https://github.com/ros-misc-utilities/foxglove_compressed_video_transport.git
      version: release
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/foxglove_compressed_video_transport-release.git
      version: 3.0.3-1
    source:
      type: git
      url: https://github.com/ros-misc-utilities/foxglove_compressed_video_transport.git
      version: release
    status: developed
  foxglove_sdk_vendor:
    doc:
      type: git
      url: https://gitlab.com/jlack/foxglove_sdk_vendor.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/foxglove_sdk_vendor-release.git
      version: 0.3.0-1
    source:
      type: git
      url: https://gitlab.com/jlack/foxglove_sdk_vendor.git
      version: main
    status: developed
  frame_editor:
    doc:
      type: git
      url: https://github.com/ipa320/rqt_frame_editor_plugin.git
      version: jazzy-devel
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rqt_frame_editor_plugin-release.git
      version: 2.0.2-5
    source:
      type: git
      url: https://github.com/ipa320/rqt_frame_editor_plugin.git
      version: jazzy-devel
    status: maintained
  frequency_cam:
    doc:
      type: git
      url: https://github.com/ros-event-camera/frequency_cam.git
      version: release
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/frequency_cam-release.git
      version: 3.1.1-1
    source:
      type: git
      url: https://github.com/ros-event-camera/frequency_cam.git
      version: release
    status: developed
  fuse:
    doc:
      type: git
      url: https://github.com/locusrobotics/fuse.git
      version: jazzy
    release:
      packages:
      - fuse
      - fuse_constraints
      - fuse_core
      - fuse_doc
      - fuse_graphs
      - fuse_loss
      - fuse_models
      - fuse_msgs
      - fuse_optimizers
      - fuse_publishers
      - fuse_tutorials
      - fuse_variables
      - fuse_viz
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/fuse-release.git
      version: 1.1.6-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/locusrobotics/fuse.git
      version: jazzy
    status: maintained
  fusioncore:
    doc:
      type: git
      url: https://github.com/manankharwar/fusioncore.git
      version: main
    release:
      packages:
      - compass_msgs
      - fusioncore_core
      - fusioncore_datasets
      - fusioncore_gazebo
      - fusioncore_ros
      - fusioncore_ublox
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/manankharwar/fusioncore-release.git
      version: 0.3.7-1
    source:
      type: git
      url: https://github.com/manankharwar/fusioncore.git
      version: main
    status: maintained
  game_controller_spl:
    doc:
      type: git
      url: https://github.com/ros-sports/game_controller_spl.git
      version: rolling
    release:
      packages:
      - game_controller_spl
      - game_controller_spl_interfaces
      - gc_spl
      - gc_spl_2022
      - gc_spl_interfaces
      - rcgcd_spl_14
      - rcgcd_spl_14_conversion
      - rcgcrd_spl_4
      - rcgcrd_spl_4_conversion
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/game_controller_spl-release.git
      version: 4.1.0-1
    source:
      type: git
      url: https://github.com/ros-sports/game_controller_spl.git
      version: rolling
    status: developed
  gazebo_ros_pkgs:
    release:
      packages:
      - gazebo_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/gazebo_ros_pkgs-release.git
      version: 3.8.0-1
  generate_parameter_library:
    doc:
      type: git
      url: https://github.com/PickNikRobotics/generate_parameter_library.git
      version: humble
    release:
      packages:
      - generate_parameter_library
      - generate_parameter_library_py
      - parameter_traits
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/generate_parameter_library-release.git
      version: 0.7.6-1
    source:
      type: git
      url: https://github.com/PickNikRobotics/generate_parameter_library.git
      version: humble
    status: developed
  geographic_info:
    doc:
      type: git
      url: https://github.com/ros-geographic-info/geographic_info.git
      version: ros2
    release:
      packages:
      - geodesy
      - geographic_info
      - geographic_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/geographic_info-release.git
      version: 1.0.6-2
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros-geographic-info/geographic_info.git
      version: ros2
    status: maintained
  geometric_shapes:
    doc:
      type: git
      url: https://github.com/ros-planning/geometric_shapes.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/geometric_shapes-release.git
      version: 2.3.4-1
    source:
      type: git
      url: https://github.com/ros-planning/geometric_shapes.git
      version: ros2
    status: maintained
  geometry2:
    doc:
      type: git
      url: https://github.com/ros2/geometry2.git
      version: jazzy
    release:
      packages:
      - examples_tf2_py
      - geometry2
      - tf2
      - tf2_bullet
      - tf2_eigen
      - tf2_eigen_kdl
      - tf2_geometry_msgs
      - tf2_kdl
      - tf2_msgs
      - tf2_py
      - tf2_ros
      - tf2_ros_py
      - tf2_sensor_msgs
      - tf2_tools
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/geometry2-release.git
      version: 0.36.22-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/geometry2.git
      version: jazzy
    status: maintained
  geometry_tutorials:
    doc:
      type: git
      url: https://github.com/ros/geometry_tutorials.git
      version: jazzy
    release:
      packages:
      - geometry_tutorials
      - turtle_tf2_cpp
      - turtle_tf2_py
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/geometry_tutorials-release.git
      version: 0.5.0-1
    source:
      type: git
      url: https://github.com/ros/geometry_tutorials.git
      version: jazzy
    status: developed
  google_benchmark_vendor:
    doc:
      type: git
      url: https://github.com/ament/google_benchmark_vendor.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/google_benchmark_vendor-release.git
      version: 0.5.1-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ament/google_benchmark_vendor.git
      version: jazzy
    status: maintained
  googletest:
    release:
      packages:
      - gmock_vendor
      - gtest_vendor
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/googletest-release.git
      version: 1.14.9000-2
    source:
      type: git
      url: https://github.com/ament/googletest.git
      version: jazzy
    status: maintained
  gps_umd:
    doc:
      type: git
      url: https://github.com/swri-robotics/gps_umd.git
      version: ros2-devel
    release:
      packages:
      - gps_msgs
      - gps_tools
      - gps_umd
      - gpsd_client
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/gps_umd-release.git
      version: 3.1.1-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/swri-robotics/gps_umd.git
      version: ros2-devel
    status: developed
  graph_monitor:
    doc:
      type: git
      url: https://github.com/ros-tooling/graph-monitor.git
      version: main
    release:
      packages:
      - rmw_stats_shim
      - rosgraph_monitor
      - rosgraph_monitor_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/graph_monitor-release.git
      version: 0.2.3-1
    source:
      type: git
      url: https://github.com/ros-tooling/graph-monitor.git
      version: main
    status: developed
  graph_msgs:
    doc:
      type: git
      url: https://github.com/PickNikRobotics/graph_msgs.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/graph_msgs-release.git
      version: 0.2.1-1
    source:
      type: git
      url: https://github.com/PickNikRobotics/graph_msgs.git
      version: ros2
    status: maintained
  grasping_msgs:
    doc:
      type: git
      url: https://github.com/mikeferguson/grasping_msgs.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/grasping_msgs-release.git
      version: 0.5.0-1
    source:
      type: git
      url: https://github.com/mikeferguson/grasping_msgs.git
      version: ros2
    status: maintained
  grbl_msgs:
    doc:
      type: git
      url: https://github.com/flynneva/grbl_msgs.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/grbl_msgs-release.git
      version: 0.0.2-9
    source:
      type: git
      url: https://github.com/flynneva/grbl_msgs.git
      version: main
    status: maintained
  grbl_ros:
    doc:
      type: git
      url: https://github.com/flynneva/grbl_ros.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/grbl_ros-release.git
      version: 0.0.16-7
    source:
      type: git
      url: https://github.com/flynneva/grbl_ros.git
      version: main
    status: maintained
  greenwave_monitor:
    doc:
      type: git
      url: https://github.com/NVIDIA-ISAAC-ROS/greenwave_monitor.git
      version: 1.0.0
    release:
      packages:
      - greenwave_monitor
      - greenwave_monitor_interfaces
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/greenwave_monitor-release.git
      version: 1.0.0-1
    source:
      type: git
      url: https://github.com/NVIDIA-ISAAC-ROS/greenwave_monitor.git
      version: main
    status: maintained
  grid_map:
    doc:
      type: git
      url: https://github.com/ANYbotics/grid_map.git
      version: jazzy
    release:
      packages:
      - grid_map
      - grid_map_cmake_helpers
      - grid_map_core
      - grid_map_costmap_2d
      - grid_map_cv
      - grid_map_demos
      - grid_map_filters
      - grid_map_loader
      - grid_map_msgs
      - grid_map_octomap
      - grid_map_pcl
      - grid_map_ros
      - grid_map_rviz_plugin
      - grid_map_sdf
      - grid_map_visualization
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/grid_map-release.git
      version: 2.2.2-2
    source:
      type: git
      url: https://github.com/ANYbotics/grid_map.git
      version: jazzy
    status: developed
  gscam:
    doc:
      type: git
      url: https://github.com/ros-drivers/gscam.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/gscam-release.git
      version: 2.0.2-5
    source:
      type: git
      url: https://github.com/ros-drivers/gscam.git
      version: ros2
    status: developed
  gstreamer_ros_babel_fish:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/gstreamer_ros_babel_fish-release.git
      version: 1.26.40-1
    source:
      type: git
      url: https://github.com/StefanFabian/gstreamer_ros_babel_fish.git
      version: main
    status: developed
  gtsam:
    doc:
      type: git
      url: https://github.com/borglab/gtsam.git
      version: develop
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/gtsam-release.git
      version: 4.2.0-4
    source:
      type: git
      url: https://github.com/borglab/gtsam.git
      version: develop
    status: developed
  gtsam2mrpt_serial:
    doc:
      type: git
      url: https://github.com/MRPT/gtsam2mrpt_serial.git
      version: develop
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/gtsam2mrpt_serial-release.git
      version: 0.2.0-1
    source:
      type: git
      url: https://github.com/MRPT/gtsam2mrpt_serial.git
      version: develop
    status: developed
  gz_cmake_vendor:
    doc:
      type: git
      url: https://github.com/gazebo-release/gz_cmake_vendor.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/gz_cmake_vendor-release.git
      version: 0.0.12-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/gazebo-release/gz_cmake_vendor.git
      version: jazzy
    status: maintained
  gz_common_vendor:
    doc:
      type: git
      url: https://github.com/gazebo-release/gz_common_vendor.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/gz_common_vendor-release.git
      version: 0.0.9-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/gazebo-release/gz_common_vendor.git
      version: jazzy
    status: maintained
  gz_dartsim_vendor:
    doc:
      type: git
      url: https://github.com/gazebo-release/gz_dartsim_vendor.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/gz_dartsim_vendor-release.git
      version: 0.0.3-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/gazebo-release/gz_dartsim_vendor.git
      version: jazzy
    status: maintained
  gz_fuel_tools_vendor:
    doc:
      type: git
      url: https://github.com/gazebo-release/gz_fuel_tools_vendor.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/gz_fuel_tools_vendor-release.git
      version: 0.0.6-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/gazebo-release/gz_fuel_tools_vendor.git
      version: jazzy
    status: maintained
  gz_gui_vendor:
    doc:
      type: git
      url: https://github.com/gazebo-release/gz_gui_vendor.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/gz_gui_vendor-release.git
      version: 0.0.5-1
    source:
      type: git
      url: https://github.com/gazebo-release/gz_gui_vendor.git
      version: jazzy
    status: maintained
  gz_launch_vendor:
    doc:
      type: git
      url: https://github.com/gazebo-release/gz_launch_vendor.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/gz_launch_vendor-release.git
      version: 0.0.6-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/gazebo-release/gz_launch_vendor.git
      version: jazzy
    status: maintained
  gz_math_vendor:
    doc:
      type: git
      url: https://github.com/gazebo-release/gz_math_vendor.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/gz_math_vendor-release.git
      version: 0.0.9-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/gazebo-release/gz_math_vendor.git
      version: jazzy
    status: maintained
  gz_msgs_vendor:
    doc:
      type: git
      url: https://github.com/gazebo-release/gz_msgs_vendor.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/gz_msgs_vendor-release.git
      version: 0.0.7-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/gazebo-release/gz_msgs_vendor.git
      version: jazzy
    status: maintained
  gz_ogre_next_vendor:
    doc:
      type: git
      url: https://github.com/gazebo-release/gz_ogre_next_vendor.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/gz_ogre_next_vendor-release.git
      version: 0.0.5-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/gazebo-release/gz_ogre_next_vendor.git
      version: jazzy
    status: maintained
  gz_physics_vendor:
    doc:
      type: git
      url: https://github.com/gazebo-release/gz_physics_vendor.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/gz_physics_vendor-release.git
      version: 0.0.9-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/gazebo-release/gz_physics_vendor.git
      version: jazzy
    status: maintained
  gz_plugin_vendor:
    doc:
      type: git
      url: https://github.com/gazebo-release/gz_plugin_vendor.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/gz_plugin_vendor-release.git
      version: 0.0.5-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/gazebo-release/gz_plugin_vendor.git
      version: jazzy
    status: maintained
  gz_rendering_vendor:
    doc:
      type: git
      url: https://github.com/gazebo-release/gz_rendering_vendor.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/gz_rendering_vendor-release.git
      version: 0.0.7-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/gazebo-release/gz_rendering_vendor.git
      version: jazzy
    status: maintained
  gz_ros2_control:
    doc:
      type: git
      url: https://github.com/ros-controls/gz_ros2_control.git
      version: jazzy
    release:
      packages:
      - gz_ros2_control
      - gz_ros2_control_demos
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ign_ros2_control-release.git
      version: 1.2.19-1
    source:
      type: git
      url: https://github.com/ros-controls/gz_ros2_control.git
      version: jazzy
    status: maintained
  gz_sensors_vendor:
    doc:
      type: git
      url: https://github.com/gazebo-release/gz_sensors_vendor.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/gz_sensors_vendor-release.git
      version: 0.0.6-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/gazebo-release/gz_sensors_vendor.git
      version: jazzy
    status: maintained
  gz_sim_vendor:
    doc:
      type: git
      url: https://github.com/gazebo-release/gz_sim_vendor.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/gz_sim_vendor-release.git
      version: 0.0.12-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/gazebo-release/gz_sim_vendor.git
      version: jazzy
    status: maintained
  gz_tools_vendor:
    doc:
      type: git
      url: https://github.com/gazebo-release/gz_tools_vendor.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/gz_tools_vendor-release.git
      version: 0.0.8-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/gazebo-release/gz_tools_vendor.git
      version: jazzy
    status: maintained
  gz_transport_vendor:
    doc:
      type: git
      url: https://github.com/gazebo-release/gz_transport_vendor.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/gz_transport_vendor-release.git
      version: 0.0.8-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/gazebo-release/gz_transport_vendor.git
      version: jazzy
    status: maintained
  gz_utils_vendor:
    doc:
      type: git
      url: https://github.com/gazebo-release/gz_utils_vendor.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/gz_utils_vendor-release.git
      version: 0.0.5-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/gazebo-release/gz_utils_vendor.git
      version: jazzy
    status: maintained
  hash_library_vendor:
    doc:
      type: git
      url: https://github.com/tier4/hash_library_vendor.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/hash_library_vendor-release.git
      version: 0.1.1-7
    source:
      type: git
      url: https://github.com/tier4/hash_library_vendor.git
      version: main
    status: maintained
  hatchbed_common:
    doc:
      type: git
      url: https://github.com/hatchbed/hatchbed_common.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/hatchbed_common-release.git
      version: 0.1.8-1
    source:
      type: git
      url: https://github.com/hatchbed/hatchbed_common.git
      version: main
    status: developed
  heaphook:
    doc:
      type: git
      url: https://github.com/tier4/heaphook.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/heaphook-release.git
      version: 0.1.1-3
    source:
      type: git
      url: https://github.com/tier4/heaphook.git
      version: main
    status: maintained
  hebi_cpp_api:
    doc:
      type: git
      url: https://github.com/HebiRobotics/hebi_cpp_api_ros.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/hebi_cpp_api-release.git
      version: 3.16.0-1
    source:
      type: git
      url: https://github.com/HebiRobotics/hebi_cpp_api_ros.git
      version: ros2
    status: maintained
  hebi_hardware:
    source:
      type: git
      url: https://github.com/HebiRobotics/hebi_hardware.git
      version: main
    status: maintained
  hebi_msgs:
    source:
      type: git
      url: https://github.com/HebiRobotics/hebi_msgs.git
      version: main
    status: maintained
  hector_rviz_overlay:
    source:
      type: git
      url: https://github.com/tu-darmstadt-ros-pkg/hector_rviz_overlay.git
      version: jazzy
    status: maintained
  heightmap_spawner:
    source:
      type: git
      url: https://github.com/damanikjosh/heightmap_spawner.git
      version: jazzy
    status: developed
  hitch_estimation_apriltag_array:
    doc:
      type: git
      url: https://github.com/li9i/hitch-estimation-apriltag-array.git
      version: jazzy-devel
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/li9i/hitch-estimation-apriltag-array-release.git
      version: 0.0.2-1
    source:
      type: git
      url: https://github.com/li9i/hitch-estimation-apriltag-array.git
      version: jazzy-devel
    status: maintained
  hls_lfcd_lds_driver:
    doc:
      type: git
      url: https://github.com/ROBOTIS-GIT/hls_lfcd_lds_driver.git
      version: rolling-devel
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/hls_lfcd_lds_driver-release.git
      version: 2.1.1-1
    source:
      type: git
      url: https://github.com/ROBOTIS-GIT/hls_lfcd_lds_driver.git
      version: rolling-devel
    status: developed
  hpp-fcl:
    doc:
      type: git
      url: https://github.com/humanoid-path-planner/hpp-fcl.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/hpp_fcl-release.git
      version: 2.4.5-1
    source:
      type: git
      url: https://github.com/humanoid-path-planner/hpp-fcl.git
      version: devel
    status: developed
  hri:
    doc:
      type: git
      url: https://github.com/ros4hri/libhri.git
      version: humble-devel
    release:
      packages:
      - hri
      - pyhri
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/libhri-release.git
      version: 2.9.0-1
    source:
      type: git
      url: https://github.com/ros4hri/libhri.git
      version: humble-devel
  hri_actions_msgs:
    doc:
      type: git
      url: https://github.com/ros4hri/hri_actions_msgs.git
      version: humble-devel
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/hri_actions_msgs-release.git
      version: 2.5.0-1
    source:
      type: git
      url: https://github.com/ros4hri/hri_actions_msgs.git
      version: humble-devel
  hri_msgs:
    doc:
      type: git
      url: https://github.com/ros4hri/hri_msgs.git
      version: humble-devel
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/hri_msgs-release.git
      version: 2.3.2-1
    source:
      type: git
      url: https://github.com/ros4hri/hri_msgs.git
      version: humble-devel
  hri_rviz:
    doc:
      type: git
      url: https://github.com/ros4hri/hri_rviz.git
      version: humble-devel
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/hri_rviz-release.git
      version: 2.3.0-1
    source:
      type: git
      url: https://github.com/ros4hri/hri_rviz.git
      version: humble-devel
  human_description:
    doc:
      type: git
      url: https://github.com/ros4hri/human_description.git
      version: humble-devel
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/human_description-release.git
      version: 2.0.2-1
    source:
      type: git
      url: https://github.com/ros4hri/human_description.git
      version: humble-devel
  husarion_components_description:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/husarion_components_description-release.git
      version: 0.1.1-2
    source:
      type: git
      url: https://github.com/husarion/husarion_components_description.git
      version: ros2
    status: developed
  husarion_controllers:
    doc:
      type: git
      url: https://github.com/husarion/husarion_controllers.git
      version: jazzy
    release:
      packages:
      - husarion_mecanum_drive_controller
      - low_pass_filter
      - twist_mux_controller
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/husarion/husarion_controllers-release.git
      version: 0.1.0-1
    source:
      type: git
      url: https://github.com/husarion/husarion_controllers.git
      version: jazzy
    status: developed
  husarion_gz_worlds:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/husarion_gz_worlds-release.git
      version: 0.1.0-1
    source:
      type: git
      url: https://github.com/husarion/husarion_gz_worlds.git
      version: jazzy
    status: developed
  husarion_ugv_ros:
    release:
      packages:
      - husarion_ugv_description
      - husarion_ugv_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/husarion_ugv_ros-release.git
      version: 2.3.2-1
    source:
      type: git
      url: https://github.com/husarion/husarion_ugv_ros.git
      version: ros2
    status: developed
  hyveos_bridge:
    source:
      type: git
      url: https://github.com/p2p-industries/hyveos_ros.git
      version: main
    status: developed
  hyveos_msgs:
    source:
      type: git
      url: https://github.com/p2p-industries/hyveos_ros_msgs.git
      version: main
    status: developed
  iceoryx:
    release:
      packages:
      - iceoryx_binding_c
      - iceoryx_hoofs
      - iceoryx_introspection
      - iceoryx_posh
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/iceoryx-release.git
      version: 2.0.6-1
    source:
      type: git
      url: https://github.com/eclipse-iceoryx/iceoryx.git
      version: release_2.0
    status: developed
  ifm3d_core:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ifm3d-release.git
      version: 0.18.0-10
    status: developed
  ign_rviz:
    doc:
      type: git
      url: https://github.com/ignitionrobotics/ign-rviz.git
      version: main
    release:
      packages:
      - ign_rviz
      - ign_rviz_common
      - ign_rviz_plugins
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ign_rviz-release.git
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ignitionrobotics/ign-rviz.git
      version: main
    status: developed
  image_common:
    doc:
      type: git
      url: https://github.com/ros-perception/image_common.git
      version: jazzy
    release:
      packages:
      - camera_calibration_parsers
      - camera_info_manager
      - camera_info_manager_py
      - image_common
      - image_transport
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/image_common-release.git
      version: 5.1.8-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros-perception/image_common.git
      version: jazzy
    status: maintained
  image_pipeline:
    doc:
      type: git
      url: https://github.com/ros-perception/image_pipeline.git
      version: jazzy
    release:
      packages:
      - camera_calibration
      - depth_image_proc
      - image_pipeline
      - image_proc
      - image_publisher
      - image_rotate
      - image_view
      - stereo_image_proc
      - tracetools_image_pipeline
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/image_pipeline-release.git
      version: 5.0.13-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros-perception/image_pipeline.git
      version: jazzy
    status: maintained
  image_transport_plugins:
    doc:
      type: git
      url: https://github.com/ros-perception/image_transport_plugins.git
      version: jazzy
    release:
      packages:
      - compressed_depth_image_transport
      - compressed_image_transport
      - image_transport_plugins
      - theora_image_transport
      - zstd_image_transport
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/image_transport_plugins-release.git
      version: 4.0.7-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros-perception/image_transport_plugins.git
      version: jazzy
    status: maintained
  imu_pipeline:
    doc:
      type: git
      url: https://github.com/ros-perception/imu_pipeline.git
      version: ros2
    release:
      packages:
      - imu_pipeline
      - imu_processors
      - imu_transformer
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/imu_pipeline-release.git
      version: 0.5.2-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros-perception/imu_pipeline.git
      version: jazzy
    status: maintained
  imu_tools:
    doc:
      type: git
      url: https://github.com/CCNYRoboticsLab/imu_tools.git
      version: jazzy
    release:
      packages:
      - imu_complementary_filter
      - imu_filter_madgwick
      - imu_tools
      - rviz_imu_plugin
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/imu_tools-release.git
      version: 2.1.5-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/CCNYRoboticsLab/imu_tools.git
      version: jazzy
    status: maintained
  insight_gui:
    doc:
      type: git
      url: https://github.com/julianmueller/insight_gui.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/insight_gui-release.git
      version: 0.1.3-1
    source:
      type: git
      url: https://github.com/julianmueller/insight_gui.git
      version: jazzy
    status: developed
  interactive_marker_twist_server:
    doc:
      type: git
      url: https://github.com/ros-visualization/interactive_marker_twist_server.git
      version: humble-devel
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/interactive_marker_twist_server-release.git
      version: 2.1.1-1
    source:
      type: git
      url: https://github.com/ros-visualization/interactive_marker_twist_server.git
      version: humble-devel
    status: maintained
  interactive_markers:
    doc:
      type: git
      url: https://github.com/ros-visualization/interactive_markers.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/interactive_markers-release.git
      version: 2.5.5-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros-visualization/interactive_markers.git
      version: jazzy
    status: maintained
  inverse_dynamics_solver:
    doc:
      type: git
      url: https://github.com/unisa-acg/inverse-dynamics-solver.git
      version: jazzy
    release:
      packages:
      - franka_inria_inverse_dynamics_solver
      - inverse_dynamics_solver
      - kdl_inverse_dynamics_solver
      - ur10_inverse_dynamics_solver
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/inverse_dynamics_solver-release.git
      version: 2.0.3-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/unisa-acg/inverse-dynamics-solver.git
      version: jazzy
    status: developed
  irobot_create_msgs:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/irobot_create_msgs-release.git
      version: 3.0.0-2
    source:
      type: git
      url: https://github.com/iRobotEducation/irobot_create_msgs.git
      version: rolling
    status: developed
  jacro:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/jacro-release.git
      version: 0.2.0-2
    source:
      type: git
      url: https://github.com/JafarAbdi/jacro.git
      version: main
    status: maintained
  jig:
    source:
      type: git
      url: https://github.com/nineyards-robotics/jig.git
      version: main
    status: maintained
  joint_state_publisher:
    doc:
      type: git
      url: https://github.com/ros/joint_state_publisher.git
      version: ros2
    release:
      packages:
      - joint_state_publisher
      - joint_state_publisher_gui
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/joint_state_publisher-release.git
      version: 2.4.3-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros/joint_state_publisher.git
      version: ros2
    status: maintained
  joy_tester:
    doc:
      type: git
      url: https://github.com/joshnewans/joy_tester.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/joy_tester-release.git
      version: 0.0.2-4
    source:
      type: git
      url: https://github.com/joshnewans/joy_tester.git
      version: main
    status: maintained
  joystick_drivers:
    doc:
      type: git
      url: https://github.com/ros-drivers/joystick_drivers.git
      version: ros2
    release:
      packages:
      - joy
      - joy_linux
      - sdl2_vendor
      - spacenav
      - wiimote
      - wiimote_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/joystick_drivers-release.git
      version: 3.3.0-3
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros-drivers/joystick_drivers.git
      version: ros2
    status: maintained
  jrl_cmakemodules:
    doc:
      type: git
      url: https://github.com/jrl-umi3218/jrl-cmakemodules.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/jrl_cmakemodules-release.git
      version: 2.3.0-1
    source:
      test_commits: false
      type: git
      url: https://github.com/jrl-umi3218/jrl-cmakemodules.git
      version: master
    status: developed
  jsk_common_msgs:
    doc:
      type: git
      url: https://github.com/jsk-ros-pkg/jsk_common_msgs.git
      version: master
    release:
      packages:
      - jsk_common_msgs
      - jsk_footstep_msgs
      - jsk_gui_msgs
      - jsk_hark_msgs
      - posedetection_msgs
      - speech_recognition_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/tork-a/jsk_common_msgs-release.git
      version: 5.0.1-3
    source:
      test_commits: false
      type: git
      url: https://github.com/jsk-ros-pkg/jsk_common_msgs.git
      version: master
    status: developed
  kdl_parser:
    doc:
      type: git
      url: https://github.com/ros/kdl_parser.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/kdl_parser-release.git
      version: 2.11.0-3
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros/kdl_parser.git
      version: jazzy
    status: maintained
  keyboard_handler:
    doc:
      type: git
      url: https://github.com/ros-tooling/keyboard_handler.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/keyboard_handler-release.git
      version: 0.3.2-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros-tooling/keyboard_handler.git
      version: jazzy
    status: developed
  kinematic_pose_msgs:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/kinematic_pose_msgs-release.git
      version: 1.0.0-1
    source:
      type: git
      url: https://github.com/qleonardolp/kinematic_pose_msgs.git
      version: master
    status: developed
  kinematics_interface:
    doc:
      type: git
      url: https://github.com/ros-controls/kinematics_interface.git
      version: jazzy
    release:
      packages:
      - kinematics_interface
      - kinematics_interface_kdl
      - kinematics_interface_pinocchio
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/kinematics_interface-release.git
      version: 1.7.1-1
    source:
      type: git
      url: https://github.com/ros-controls/kinematics_interface.git
      version: jazzy
    status: developed
  kobuki_core:
    doc:
      type: git
      url: https://github.com/kobuki-base/kobuki_core.git
      version: release/1.4.x
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/kobuki_core-release.git
      version: 1.4.0-4
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/kobuki-base/kobuki_core.git
      version: release/1.4.x
    status: maintained
  kobuki_ros_interfaces:
    doc:
      type: git
      url: https://github.com/kobuki-base/kobuki_ros_interfaces.git
      version: release/1.0.x
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/kobuki_ros_interfaces-release.git
      version: 1.0.0-5
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/kobuki-base/kobuki_ros_interfaces.git
      version: release/1.0.x
    status: maintained
  kobuki_velocity_smoother:
    doc:
      type: git
      url: https://github.com/kobuki-base/kobuki_velocity_smoother.git
      version: release/0.15.x
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/kobuki_velocity_smoother-release.git
      version: 0.15.1-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/kobuki-base/kobuki_velocity_smoother.git
      version: release/0.15.x
    status: maintained
  kompass:
    doc:
      type: git
      url: https://github.com/automatika-robotics/kompass.git
      version: main
    release:
      packages:
      - kompass
      - kompass_interfaces
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/kompass-release.git
      version: 0.6.0-1
    source:
      type: git
      url: https://github.com/automatika-robotics/kompass.git
      version: main
    status: developed
  kuka_drivers:
    doc:
      type: git
      url: https://github.com/kroshu/kuka_drivers.git
      version: master
    release:
      packages:
      - fri_configuration_controller
      - fri_state_broadcaster
      - joint_group_impedance_controller
      - kuka_control_mode_handler
      - kuka_controllers
      - kuka_driver_interfaces
      - kuka_drivers
      - kuka_drivers_core
      - kuka_event_broadcaster
      - kuka_iiqka_eac_driver
      - kuka_kss_message_handler
      - kuka_rsi_driver
      - kuka_rsi_simulator
      - kuka_sunrise_fri_driver
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/kuka_drivers-release.git
      version: 2.0.0-1
    source:
      type: git
      url: https://github.com/kroshu/kuka_drivers.git
      version: master
    status: developed
  kuka_external_control_sdk:
    doc:
      type: git
      url: https://github.com/kroshu/kuka-external-control-sdk.git
      version: master
    release:
      packages:
      - kuka_external_control_sdk
      - kuka_external_control_sdk_examples
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/kuka_external_control_sdk-release.git
      version: 2.0.0-1
    source:
      type: git
      url: https://github.com/kroshu/kuka-external-control-sdk.git
      version: master
    status: developed
  kuka_robot_descriptions:
    doc:
      type: git
      url: https://github.com/kroshu/kuka_robot_descriptions.git
      version: master
    release:
      packages:
      - kuka_agilus_support
      - kuka_cybertech_support
      - kuka_fortec_support
      - kuka_gazebo
      - kuka_iontec_support
      - kuka_kl_support
      - kuka_kr_moveit_config
      - kuka_lbr_iisy_moveit_config
      - kuka_lbr_iisy_support
      - kuka_lbr_iiwa_moveit_config
      - kuka_lbr_iiwa_support
      - kuka_mock_hardware_interface
      - kuka_quantec_support
      - kuka_resources
      - kuka_robot_descriptions
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/kuka_robot_descriptions-release.git
      version: 2.0.2-1
    source:
      type: git
      url: https://github.com/kroshu/kuka_robot_descriptions.git
      version: master
    status: developed
  lanelet2:
    doc:
      type: git
      url: https://github.com/fzi-forschungszentrum-informatik/lanelet2.git
      version: master
    release:
      packages:
      - lanelet2
      - lanelet2_core
      - lanelet2_examples
      - lanelet2_io
      - lanelet2_maps
      - lanelet2_matching
      - lanelet2_projection
      - lanelet2_python
      - lanelet2_routing
      - lanelet2_traffic_rules
      - lanelet2_validation
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/lanelet2-release.git
      version: 1.2.3-1
    source:
      type: git
      url: https://github.com/fzi-forschungszentrum-informatik/lanelet2.git
      version: master
    status: maintained
  laser_filters:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/laser_filters-release.git
      version: 2.0.10-5
    source:
      type: git
      url: https://github.com/ros-perception/laser_filters.git
      version: ros2
    status: maintained
  laser_geometry:
    doc:
      type: git
      url: https://github.com/ros-perception/laser_geometry.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/laser_geometry-release.git
      version: 2.7.2-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros-perception/laser_geometry.git
      version: jazzy
    status: maintained
  laser_proc:
    doc:
      type: git
      url: https://github.com/ros-perception/laser_proc.git
      version: ros2-devel
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/laser_proc-release.git
      version: 1.0.2-7
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros-perception/laser_proc.git
      version: ros2-devel
    status: maintained
  laser_scan_merger:
    doc:
      type: git
      url: https://github.com/BruceChanJianLe/laser_scan_merger.git
      version: jazzy
    source:
      type: git
      url: https://github.com/BruceChanJianLe/laser_scan_merger.git
      version: jazzy
    status: developed
  laser_segmentation:
    doc:
      type: git
      url: https://github.com/ajtudela/laser_segmentation.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/laser_segmentation-release.git
      version: 3.0.4-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ajtudela/laser_segmentation.git
      version: main
    status: maintained
  launch:
    doc:
      type: git
      url: https://github.com/ros2/launch.git
      version: jazzy
    release:
      packages:
      - launch
      - launch_pytest
      - launch_testing
      - launch_testing_ament_cmake
      - launch_xml
      - launch_yaml
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/launch-release.git
      version: 3.4.11-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/launch.git
      version: jazzy
    status: developed
  launch_frontend_py:
    doc:
      type: git
      url: https://github.com/ros-tooling/launch_frontend_py.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/launch_frontend_py-release.git
      version: 0.1.0-1
    source:
      type: git
      url: https://github.com/ros-tooling/launch_frontend_py.git
      version: main
    status: developed
  launch_pal:
    doc:
      type: git
      url: https://github.com/pal-robotics/launch_pal.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/launch_pal-release.git
      version: 0.20.2-1
    source:
      type: git
      url: https://github.com/pal-robotics/launch_pal.git
      version: master
    status: developed
  launch_param_builder:
    doc:
      type: git
      url: https://github.com/PickNikRobotics/launch_param_builder.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/launch_param_builder-release.git
      version: 0.1.1-4
    source:
      type: git
      url: https://github.com/PickNikRobotics/launch_param_builder.git
      version: main
    status: maintained
  launch_ros:
    doc:
      type: git
      url: https://github.com/ros2/launch_ros.git
      version: jazzy
    release:
      packages:
      - launch_ros
      - launch_testing_ros
      - ros2launch
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/launch_ros-release.git
      version: 0.26.12-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/launch_ros.git
      version: jazzy
    status: maintained
  ld08_driver:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ld08_driver-release.git
      version: 1.1.4-1
    source:
      type: git
      url: https://github.com/ROBOTIS-GIT/ld08_driver.git
      version: jazzy
    status: developed
  leo_common:
    doc:
      type: git
      url: https://github.com/LeoRover/leo_common-ros2.git
      version: jazzy
    release:
      packages:
      - leo
      - leo_description
      - leo_msgs
      - leo_teleop
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/leo_common-release.git
      version: 3.2.0-1
    source:
      type: git
      url: https://github.com/LeoRover/leo_common-ros2.git
      version: jazzy
    status: maintained
  leo_desktop:
    doc:
      type: git
      url: https://github.com/LeoRover/leo_desktop-ros2.git
      version: jazzy
    release:
      packages:
      - leo_desktop
      - leo_viz
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/leo_desktop-release.git
      version: 3.0.0-3
    source:
      type: git
      url: https://github.com/LeoRover/leo_desktop-ros2.git
      version: jazzy
    status: maintained
  leo_examples:
    doc:
      type: git
      url: https://github.com/LeoRover/leo_examples-ros2.git
      version: main
    release:
      packages:
      - leo_example_follow_aruco_marker
      - leo_example_line_follower
      - leo_example_object_detection
      - leo_examples
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/leo_examples-ros2-release.git
      version: 1.1.0-1
    source:
      type: git
      url: https://github.com/LeoRover/leo_examples-ros2.git
      version: main
    status: maintained
  leo_robot:
    doc:
      type: git
      url: https://github.com/LeoRover/leo_robot-ros2.git
      version: jazzy
    release:
      packages:
      - leo_bringup
      - leo_filters
      - leo_fw
      - leo_robot
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/leo_robot-release.git
      version: 2.6.1-1
    source:
      type: git
      url: https://github.com/LeoRover/leo_robot-ros2.git
      version: jazzy
    status: maintained
  leo_simulator:
    doc:
      type: git
      url: https://github.com/LeoRover/leo_simulator-ros2.git
      version: jazzy
    release:
      packages:
      - leo_gz_bringup
      - leo_gz_plugins
      - leo_gz_worlds
      - leo_simulator
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/leo_simulator-release.git
      version: 2.0.2-1
    source:
      type: git
      url: https://github.com/LeoRover/leo_simulator-ros2.git
      version: jazzy
    status: maintained
  lgdxrobot2_rplidar_c1:
    source:
      type: git
      url: https://gitlab.com/lgdxrobotics/lgdxrobot2-rplidar-c1.git
      version: jazzy
    status: maintained
  lgsvl_msgs:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/lgsvl_msgs-release.git
      version: 0.0.4-5
    source:
      type: git
      url: https://github.com/lgsvl/lgsvl_msgs.git
      version: foxy-devel
  libaditof:
    doc:
      type: git
      url: https://github.com/analogdevicesinc/libaditof.git
      version: main
    source:
      type: git
      url: https://github.com/analogdevicesinc/libaditof.git
      version: main
    status: maintained
  libbno055_linux:
    doc:
      type: git
      url: https://github.com/lazytatzv/libbno055-linux.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/lazytatzv/libbno055_linux-release.git
      version: 1.9.0-1
    source:
      type: git
      url: https://github.com/lazytatzv/libbno055-linux.git
      version: main
  libcaer_driver:
    doc:
      type: git
      url: https://github.com/ros-event-camera/libcaer_driver.git
      version: release
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/libcaer_driver-release.git
      version: 1.5.6-1
    source:
      type: git
      url: https://github.com/ros-event-camera/libcaer_driver.git
      version: release
    status: developed
  libcaer_vendor:
    doc:
      type: git
      url: https://github.com/ros-event-camera/libcaer_vendor.git
      version: release
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/libcaer_vendor-release.git
      version: 2.0.0-1
    source:
      type: git
      url: https://github.com/ros-event-camera/libcaer_vendor.git
      version: release
    status: developed
  libcamera:
    doc:
      type: git
      url: https://git.libcamera.org/libcamera/libcamera.git
      version: v0.3.1
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/libcamera-release.git
      version: 0.7.2-1
    source:
      type: git
      url: https://git.libcamera.org/libcamera/libcamera.git
      version: master
    status: maintained
  libg2o:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/libg2o-release.git
      version: 2020.5.29-6
    status: maintained
  libnabo:
    doc:
      type: git
      url: https://github.com/ethz-asl/libnabo.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/libnabo-release.git
      version: 1.1.1-2
    source:
      type: git
      url: https://github.com/ethz-asl/libnabo.git
      version: master
    status: maintained
  libpointmatcher:
    doc:
      type: git
      url: https://github.com/norlab-ulaval/libpointmatcher.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/libpointmatcher-release.git
      version: 1.4.2-1
    source:
      type: git
      url: https://github.com/norlab-ulaval/libpointmatcher.git
      version: master
    status: maintained
  librealsense2:
    doc:
      type: git
      url: https://github.com/IntelRealSense/librealsense.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/librealsense2-release.git
      version: 2.58.3-1
    source:
      type: git
      url: https://github.com/IntelRealSense/librealsense.git
      version: master
    status: developed
  libstatistics_collector:
    doc:
      type: git
      url: https://github.com/ros-tooling/libstatistics_collector.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/libstatistics_collector-release.git
      version: 1.7.4-1
    source:
      type: git
      url: https://github.com/ros-tooling/libstatistics_collector.git
      version: jazzy
    status: developed
  libyaml_vendor:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/libyaml_vendor-release.git
      version: 1.6.4-2
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/libyaml_vendor.git
      version: jazzy
    status: maintained
  lightning_rrt:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/david-dorf/lightning_rrt.git
      version: 0.0.1-1
    source:
      type: git
      url: https://github.com/david-dorf/lightning_rrt.git
      version: jazzy
    status: maintained
  lightning_rrt_interfaces:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/david-dorf/lightning_rrt_interfaces.git
      version: 0.0.2-1
    source:
      type: git
      url: https://github.com/david-dorf/lightning_rrt_interfaces.git
      version: jazzy
    status: maintained
  linear_feedback_controller:
    doc:
      type: git
      url: https://github.com/loco-3d/linear-feedback-controller.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/linear-feedback-controller-release.git
      version: 4.0.1-1
    source:
      test_commits: false
      type: git
      url: https://github.com/loco-3d/linear-feedback-controller.git
      version: main
    status: maintained
  linear_feedback_controller_msgs:
    doc:
      type: git
      url: https://github.com/loco-3d/linear-feedback-controller-msgs.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/linear-feedback-controller-msgs-release.git
      version: 1.2.2-2
    source:
      test_commits: false
      type: git
      url: https://github.com/loco-3d/linear-feedback-controller-msgs.git
      version: main
    status: developed
  linux_isolate_process:
    doc:
      type: git
      url: https://github.com/adityapande-1995/linux_isolate_process.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/linux_isolate_process-release.git
      version: 0.0.2-3
    source:
      type: git
      url: https://github.com/adityapande-1995/linux_isolate_process.git
      version: main
    status: maintained
  live555_vendor:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/live555_vendor-release.git
      version: 0.20250917.0-1
    source:
      type: git
      url: https://github.com/fkie/live555_vendor.git
      version: main
    status: maintained
  lms1xx:
    doc:
      type: git
      url: https://github.com/clearpathrobotics/LMS1xx.git
      version: humble-devel
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/clearpath-gbp/LMS1xx-release.git
      version: 1.0.1-1
    source:
      type: git
      url: https://github.com/clearpathrobotics/LMS1xx.git
      version: humble-devel
    status: maintained
  localization_msgs_tools:
    source:
      type: git
      url: https://github.com/oKermorgant/localization_msgs_tools.git
      version: main
  log_view:
    doc:
      type: git
      url: https://github.com/hatchbed/log_view.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/log_view-release.git
      version: 0.4.0-1
    source:
      type: git
      url: https://github.com/hatchbed/log_view.git
      version: ros2
    status: developed
  lusb:
    doc:
      type: git
      url: https://bitbucket.org/dataspeedinc/lusb.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/DataspeedInc-release/lusb-release.git
      version: 2.0.3-1
    source:
      type: git
      url: https://bitbucket.org/dataspeedinc/lusb.git
      version: ros2
    status: maintained
  lvr2:
    doc:
      type: git
      url: https://github.com/uos/lvr2.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/lvr2-release.git
      version: 25.2.2-1
    source:
      type: git
      url: https://github.com/uos/lvr2.git
      version: main
    status: developed
  magic_enum:
    doc:
      type: git
      url: https://github.com/Neargye/magic_enum.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/magic_enum-release.git
      version: 0.9.8-1
    source:
      type: git
      url: https://github.com/Neargye/magic_enum.git
      version: master
    status: maintained
  mapoi:
    release:
      packages:
      - mapoi
      - mapoi_interfaces
      - mapoi_rviz_plugins
      - mapoi_server
      - mapoi_turtlebot3_example
      - mapoi_webui
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/shimz-robotics/mapoi-release.git
      version: 0.6.0-1
    source:
      type: git
      url: https://github.com/shimz-robotics/mapoi.git
      version: main
    status: developed
  mapviz:
    doc:
      type: git
      url: https://github.com/swri-robotics/mapviz.git
      version: ros2-devel
    release:
      packages:
      - mapviz
      - mapviz_interfaces
      - mapviz_plugins
      - multires_image
      - tile_map
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/mapviz-release.git
      version: 4.0.3-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/swri-robotics/mapviz.git
      version: ros2-devel
    status: developed
  marine_msgs:
    doc:
      type: git
      url: https://github.com/apl-ocean-engineering/marine_msgs.git
      version: ros2
    release:
      packages:
      - marine_acoustic_msgs
      - marine_sensor_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/marine_msgs-release.git
      version: 2.1.0-2
    source:
      type: git
      url: https://github.com/apl-ocean-engineering/marine_msgs.git
      version: ros2
    status: developed
  marker_msgs:
    doc:
      type: git
      url: https://github.com/tuw-robotics/marker_msgs.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/marker_msgs-release.git
      version: 0.0.8-1
    source:
      type: git
      url: https://github.com/tuw-robotics/marker_msgs.git
      version: ros2
    status: maintained
  marti_common:
    doc:
      type: git
      url: https://github.com/swri-robotics/marti_common.git
      version: ros2-devel
    release:
      packages:
      - swri_cli_tools
      - swri_console_util
      - swri_dbw_interface
      - swri_geometry_util
      - swri_image_util
      - swri_math_util
      - swri_opencv_util
      - swri_route_util
      - swri_serial_util
      - swri_transform_util
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/marti_common-release.git
      version: 3.9.1-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/swri-robotics/marti_common.git
      version: ros2-devel
    status: developed
  marti_messages:
    doc:
      type: git
      url: https://github.com/swri-robotics/marti_messages.git
      version: ros2-devel
    release:
      packages:
      - marti_can_msgs
      - marti_common_msgs
      - marti_dbw_msgs
      - marti_introspection_msgs
      - marti_nav_msgs
      - marti_perception_msgs
      - marti_sensor_msgs
      - marti_status_msgs
      - marti_visualization_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/marti_messages-release.git
      version: 1.6.1-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/swri-robotics/marti_messages.git
      version: ros2-devel
    status: developed
  mavlink:
    doc:
      type: git
      url: https://github.com/mavlink/mavlink-gbp-release.git
      version: release/rolling/mavlink
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/mavlink-gbp-release.git
      version: 2026.8.8-1
    source:
      type: git
      url: https://github.com/mavlink/mavlink-gbp-release.git
      version: release/rolling/mavlink
    status: developed
  mavros:
    doc:
      type: git
      url: https://github.com/mavlink/mavros.git
      version: ros2
    release:
      packages:
      - libmavconn
      - mavros
      - mavros_examples
      - mavros_extras
      - mavros_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/mavros-release.git
      version: 2.15.1-1
    source:
      type: git
      url: https://github.com/mavlink/mavros.git
      version: ros2
    status: developed
  menge_vendor:
    doc:
      type: git
      url: https://github.com/open-rmf/menge_vendor.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/menge_vendor-release.git
      version: 1.2.1-1
    source:
      type: git
      url: https://github.com/open-rmf/menge_vendor.git
      version: jazzy
    status: developed
  mesh_tools:
    source:
      type: git
      url: https://github.com/naturerobots/mesh_tools.git
      version: main
    status: developed
  message_filters:
    doc:
      type: git
      url: https://github.com/ros2/message_filters.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ros2_message_filters-release.git
      version: 4.11.17-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/message_filters.git
      version: jazzy
    status: maintained
  message_tf_frame_transformer:
    doc:
      type: git
      url: https://github.com/ika-rwth-aachen/message_tf_frame_transformer.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/message_tf_frame_transformer-release.git
      version: 1.1.3-2
    source:
      type: git
      url: https://github.com/ika-rwth-aachen/message_tf_frame_transformer.git
      version: main
    status: maintained
  metavision_driver:
    doc:
      type: git
      url: https://github.com/ros-event-camera/metavision_driver.git
      version: release
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/metavision_driver-release.git
      version: 3.0.2-1
    source:
      type: git
      url: https://github.com/ros-event-camera/metavision_driver.git
      version: release
    status: developed
  metriplane:
    doc:
      type: git
      url: https://github.com/Miko997/metriplane.git
      version: main
  micro_ros_diagnostics:
    doc:
      type: git
      url: https://github.com/micro-ROS/micro_ros_diagnostics.git
      version: master
    release:
      packages:
      - micro_ros_diagnostic_bridge
      - micro_ros_diagnostic_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/micro_ros_diagnostics-release.git
      version: 0.3.0-6
    source:
      type: git
      url: https://github.com/micro-ROS/micro_ros_diagnostics.git
      version: master
    status: developed
  micro_ros_msgs:
    doc:
      type: git
      url: https://github.com/micro-ROS/micro_ros_msgs.git
      version: rolling
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/micro_ros_msgs-release.git
      version: 1.0.0-5
    source:
      type: git
      url: https://github.com/micro-ROS/micro_ros_msgs.git
      version: rolling
    status: maintained
  microstrain_inertial:
    doc:
      type: git
      url: https://github.com/LORD-MicroStrain/microstrain_inertial.git
      version: ros2
    release:
      packages:
      - microstrain_inertial_description
      - microstrain_inertial_driver
      - microstrain_inertial_examples
      - microstrain_inertial_msgs
      - microstrain_inertial_rqt
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/microstrain_inertial-release.git
      version: 4.9.0-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/LORD-MicroStrain/microstrain_inertial.git
      version: ros2
    status: developed
  mimick_vendor:
    doc:
      type: git
      url: https://github.com/ros2/mimick_vendor.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/mimick_vendor-release.git
      version: 0.6.3-1
    source:
      type: git
      url: https://github.com/ros2/mimick_vendor.git
      version: jazzy
    status: maintained
  mir_robot:
    doc:
      type: git
      url: https://github.com/DFKI-NI/mir_robot.git
      version: rolling
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/DFKI-NI/mir_robot.git
      version: rolling
    status: developed
  mobile_robot_simulator:
    doc:
      type: git
      url: https://github.com/nobleo/mobile_robot_simulator.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/nobleo/mobile_robot_simulator-release.git
      version: 2.0.1-1
    source:
      type: git
      url: https://github.com/nobleo/mobile_robot_simulator.git
      version: main
    status: maintained
  mocap4r2_msgs:
    doc:
      type: git
      url: https://github.com/MOCAP4ROS2-Project/mocap4r2_msgs.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/MOCAP4ROS2-Project/mocap4r2_msgs-release.git
      version: 0.1.0-1
    source:
      type: git
      url: https://github.com/MOCAP4ROS2-Project/mocap4r2_msgs.git
      version: jazzy
    status: developed
  mocap_optitrack:
    doc:
      type: git
      url: https://github.com/ros-drivers/mocap_optitrack.git
      version: foxy-devel
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/mocap_optitrack-release.git
      version: 1.0.1-1
    source:
      type: git
      url: https://github.com/ros-drivers/mocap_optitrack.git
      version: foxy-devel
    status: maintained
  mola:
    doc:
      type: git
      url: https://github.com/MOLAorg/mola.git
      version: develop
    release:
      packages:
      - mola
      - mola_bridge_ros2
      - mola_demos
      - mola_input_lidar_bin_dataset
      - mola_input_rawlog
      - mola_input_rosbag2
      - mola_input_video
      - mola_kernel
      - mola_launcher
      - mola_metric_maps
      - mola_msgs
      - mola_pose_list
      - mola_relocalization
      - mola_traj_tools
      - mola_viz
      - mola_viz_imgui
      - mola_yaml
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/mola-release.git
      version: 3.2.0-1
    source:
      type: git
      url: https://github.com/MOLAorg/mola.git
      version: develop
    status: developed
  mola_academic_datasets:
    doc:
      type: git
      url: https://github.com/MOLAorg/mola_academic_datasets.git
      version: develop
    release:
      packages:
      - kitti_metrics_eval
      - mola_academic_datasets
      - mola_input_euroc_dataset
      - mola_input_kitti360_dataset
      - mola_input_kitti_dataset
      - mola_input_mulran_dataset
      - mola_input_paris_luco_dataset
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/mola_academic_datasets-release.git
      version: 3.0.0-2
    source:
      type: git
      url: https://github.com/MOLAorg/mola_academic_datasets.git
      version: develop
    status: developed
  mola_common:
    doc:
      type: git
      url: https://github.com/MOLAorg/mola_common.git
      version: develop
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/mola_common-release.git
      version: 0.6.1-1
    source:
      type: git
      url: https://github.com/MOLAorg/mola_common.git
      version: develop
    status: developed
  mola_gnss_to_markers:
    doc:
      type: git
      url: https://github.com/MOLAorg/mola_gnss_to_markers.git
      version: develop
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/mola_gnss_to_markers-release.git
      version: 0.1.2-1
    source:
      type: git
      url: https://github.com/MOLAorg/mola_gnss_to_markers.git
      version: develop
    status: developed
  mola_imu_preintegration:
    doc:
      type: git
      url: https://github.com/MOLAorg/mola_imu_preintegration.git
      version: develop
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/mola_imu_preintegration-release.git
      version: 1.17.1-1
    source:
      type: git
      url: https://github.com/MOLAorg/mola_imu_preintegration.git
      version: develop
    status: developed
  mola_input_ouster:
    doc:
      type: git
      url: https://github.com/MOLAorg/mola_input_ouster.git
      version: develop
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/mola_input_ouster-release.git
      version: 0.1.0-1
    source:
      type: git
      url: https://github.com/MOLAorg/mola_input_ouster.git
      version: develop
    status: developed
  mola_input_rosbag1:
    doc:
      type: git
      url: https://github.com/MOLAorg/mola_input_rosbag1.git
      version: develop
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/mola_input_rosbag1-release.git
      version: 0.4.0-1
    source:
      type: git
      url: https://github.com/MOLAorg/mola_input_rosbag1.git
      version: develop
    status: developed
  mola_lidar_odometry:
    doc:
      type: git
      url: https://github.com/MOLAorg/mola_lidar_odometry.git
      version: develop
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/mola_lidar_odometry-release.git
      version: 3.2.0-1
    source:
      type: git
      url: https://github.com/MOLAorg/mola_lidar_odometry.git
      version: develop
    status: developed
  mola_sm_loop_closure:
    doc:
      type: git
      url: https://github.com/MOLAorg/mola_sm_loop_closure.git
      version: develop
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/mola_sm_loop_closure-release.git
      version: 1.2.2-1
    source:
      type: git
      url: https://github.com/MOLAorg/mola_sm_loop_closure.git
      version: develop
    status: developed
  mola_state_estimation:
    doc:
      type: git
      url: https://github.com/MOLAorg/mola_state_estimation.git
      version: develop
    release:
      packages:
      - mola_georeferencing
      - mola_gtsam_factors
      - mola_state_estimation
      - mola_state_estimation_simple
      - mola_state_estimation_smoother
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/mola_state_estimation-release.git
      version: 2.4.2-1
    source:
      type: git
      url: https://github.com/MOLAorg/mola_state_estimation.git
      version: develop
    status: developed
  mola_test_datasets:
    doc:
      type: git
      url: https://github.com/MOLAorg/mola_test_datasets.git
      version: develop
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/mola_test_datasets-release.git
      version: 0.5.0-1
    source:
      type: git
      url: https://github.com/MOLAorg/mola_test_datasets.git
      version: develop
    status: developed
  motion_capture_tracking:
    doc:
      type: git
      url: https://github.com/IMRCLab/motion_capture_tracking.git
      version: ros2
    release:
      packages:
      - motion_capture_tracking
      - motion_capture_tracking_interfaces
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/motion_capture_tracking-release.git
      version: 1.0.9-1
    source:
      type: git
      url: https://github.com/IMRCLab/motion_capture_tracking.git
      version: ros2
    status: developed
  move_base_flex:
    doc:
      type: git
      url: https://github.com/naturerobots/move_base_flex.git
      version: ros2
    release:
      packages:
      - mbf_abstract_core
      - mbf_abstract_nav
      - mbf_msgs
      - mbf_simple_core
      - mbf_simple_nav
      - mbf_test_utility
      - mbf_utility
      - move_base_flex
      - rviz_mbf_plugins
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/move_base_flex-release.git
      version: 1.2.1-1
    source:
      type: git
      url: https://github.com/naturerobots/move_base_flex.git
      version: ros2
    status: developed
  moveit:
    doc:
      type: git
      url: https://github.com/ros-planning/moveit2.git
      version: main
    release:
      packages:
      - chomp_motion_planner
      - moveit
      - moveit_common
      - moveit_configs_utils
      - moveit_core
      - moveit_hybrid_planning
      - moveit_kinematics
      - moveit_planners
      - moveit_planners_chomp
      - moveit_planners_ompl
      - moveit_planners_stomp
      - moveit_plugins
      - moveit_py
      - moveit_resources_prbt_ikfast_manipulator_plugin
      - moveit_resources_prbt_moveit_config
      - moveit_resources_prbt_pg70_support
      - moveit_resources_prbt_support
      - moveit_ros
      - moveit_ros_benchmarks
      - moveit_ros_control_interface
      - moveit_ros_move_group
      - moveit_ros_occupancy_map_monitor
      - moveit_ros_perception
      - moveit_ros_planning
      - moveit_ros_planning_interface
      - moveit_ros_robot_interaction
      - moveit_ros_tests
      - moveit_ros_trajectory_cache
      - moveit_ros_visualization
      - moveit_ros_warehouse
      - moveit_runtime
      - moveit_servo
      - moveit_setup_app_plugins
      - moveit_setup_assistant
      - moveit_setup_controllers
      - moveit_setup_core_plugins
      - moveit_setup_framework
      - moveit_setup_srdf_plugins
      - moveit_simple_controller_manager
      - pilz_industrial_motion_planner
      - pilz_industrial_motion_planner_testutils
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/moveit2-release.git
      version: 2.12.4-1
    source:
      test_commits: false
      test_pull_requests: false
      type: git
      url: https://github.com/ros-planning/moveit2.git
      version: main
    status: developed
  moveit_msgs:
    doc:
      type: git
      url: https://github.com/ros-planning/moveit_msgs.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/moveit_msgs-release.git
      version: 2.6.0-1
    source:
      type: git
      url: https://github.com/ros-planning/moveit_msgs.git
      version: ros2
    status: developed
  moveit_resources:
    doc:
      type: git
      url: https://github.com/ros-planning/moveit_resources.git
      version: ros2
    release:
      packages:
      - dual_arm_panda_moveit_config
      - moveit_resources
      - moveit_resources_fanuc_description
      - moveit_resources_fanuc_moveit_config
      - moveit_resources_panda_description
      - moveit_resources_panda_moveit_config
      - moveit_resources_pr2_description
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/moveit_resources-release.git
      version: 3.1.0-1
    source:
      type: git
      url: https://github.com/ros-planning/moveit_resources.git
      version: ros2
    status: developed
  moveit_task_constructor:
    doc:
      type: git
      url: https://github.com/moveit/moveit_task_constructor.git
      version: ros2
    release:
      packages:
      - moveit_task_constructor_capabilities
      - moveit_task_constructor_core
      - moveit_task_constructor_demo
      - moveit_task_constructor_msgs
      - moveit_task_constructor_visualization
      - rviz_marker_tools
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/moveit_task_constructor-release.git
      version: 0.1.5-1
    source:
      type: git
      url: https://github.com/moveit/moveit_task_constructor.git
      version: ros2
    status: maintained
  moveit_visual_tools:
    doc:
      type: git
      url: https://github.com/ros-planning/moveit_visual_tools.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/moveit_visual_tools-release.git
      version: 4.2.0-1
    source:
      type: git
      url: https://github.com/ros-planning/moveit_visual_tools.git
      version: ros2
    status: maintained
  mp2p_icp:
    doc:
      type: git
      url: https://github.com/MOLAorg/mp2p_icp.git
      version: develop
    release:
      packages:
      - mp2p_icp
      - mp2p_icp_core
      - mp2p_icp_viz
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/mp2p_icp-release.git
      version: 2.13.0-1
    source:
      type: git
      url: https://github.com/MOLAorg/mp2p_icp.git
      version: develop
    status: developed
  mp_units_vendor:
    doc:
      type: git
      url: https://github.com/nobleo/mp_units_vendor.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/mp_units_vendor-release.git
      version: 2.5.0-2
    source:
      type: git
      url: https://github.com/nobleo/mp_units_vendor.git
      version: main
    status: developed
  mqtt_client:
    doc:
      type: git
      url: https://github.com/ika-rwth-aachen/mqtt_client.git
      version: main
    release:
      packages:
      - mqtt_client
      - mqtt_client_interfaces
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/mqtt_client-release.git
      version: 2.5.0-1
    source:
      type: git
      url: https://github.com/ika-rwth-aachen/mqtt_client.git
      version: main
    status: maintained
  mrpt3:
    doc:
      type: git
      url: https://github.com/MRPT/mrpt.git
      version: develop
    release:
      packages:
      - mrpt_apps_cli
      - mrpt_apps_gui
      - mrpt_bayes
      - mrpt_common
      - mrpt_comms
      - mrpt_config
      - mrpt_containers
      - mrpt_core
      - mrpt_data
      - mrpt_examples_cpp
      - mrpt_expr
      - mrpt_graphs
      - mrpt_graphslam
      - mrpt_gui
      - mrpt_hwdrivers
      - mrpt_img
      - mrpt_imgui
      - mrpt_io
      - mrpt_kinematics
      - mrpt_libapps_cli
      - mrpt_libapps_gui
      - mrpt_maps
      - mrpt_math
      - mrpt_nav
      - mrpt_obs
      - mrpt_opengl
      - mrpt_poses
      - mrpt_random
      - mrpt_rtti
      - mrpt_serialization
      - mrpt_slam
      - mrpt_system
      - mrpt_tfest
      - mrpt_topography
      - mrpt_typemeta
      - mrpt_viz
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/mrpt3-release.git
      version: 3.1.3-1
    source:
      type: git
      url: https://github.com/MRPT/mrpt.git
      version: develop
    status: developed
  mrpt_msgs:
    doc:
      type: git
      url: https://github.com/mrpt-ros-pkg/mrpt_msgs.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/mrpt_msgs-release.git
      version: 0.6.0-1
    source:
      type: git
      url: https://github.com/mrpt-ros-pkg/mrpt_msgs.git
      version: master
    status: maintained
  mrpt_navigation:
    doc:
      type: git
      url: https://github.com/mrpt-ros-pkg/mrpt_navigation.git
      version: ros2
    release:
      packages:
      - mrpt_map_server
      - mrpt_msgs_bridge
      - mrpt_nav_interfaces
      - mrpt_navigation
      - mrpt_pf_localization
      - mrpt_pointcloud_pipeline
      - mrpt_reactivenav2d
      - mrpt_tps_astar_planner
      - mrpt_tutorials
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/mrpt_navigation-release.git
      version: 2.5.0-1
    source:
      type: git
      url: https://github.com/mrpt-ros-pkg/mrpt_navigation.git
      version: ros2
    status: developed
  mrpt_path_planning:
    doc:
      type: git
      url: https://github.com/MRPT/mrpt_path_planning.git
      version: develop
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/mrpt_path_planning-release.git
      version: 1.0.1-1
    source:
      type: git
      url: https://github.com/MRPT/mrpt_path_planning.git
      version: develop
    status: developed
  mrpt_ros:
    doc:
      type: git
      url: https://github.com/MRPT/mrpt_ros.git
      version: main
    release:
      packages:
      - mrpt_apps
      - mrpt_libapps
      - mrpt_libbase
      - mrpt_libgui
      - mrpt_libhwdrivers
      - mrpt_libmaps
      - mrpt_libmath
      - mrpt_libnav
      - mrpt_libobs
      - mrpt_libopengl
      - mrpt_libposes
      - mrpt_libslam
      - mrpt_libtclap
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/mrpt_ros-release.git
      version: 2.15.21-1
    source:
      type: git
      url: https://github.com/MRPT/mrpt_ros.git
      version: main
    status: end-of-life
    status_description: Deprecated, replaced by colcon native mrpt3 repository
  mrpt_ros_bridge:
    doc:
      type: git
      url: https://github.com/MRPT/mrpt_ros_bridge.git
      version: ros2
    release:
      packages:
      - mrpt_libros_bridge
      - rosbag2rawlog
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/mrpt_ros_bridge-release.git
      version: 3.5.3-2
    source:
      type: git
      url: https://github.com/MRPT/mrpt_ros_bridge.git
      version: ros2
    status: developed
  mrpt_sensors:
    doc:
      type: git
      url: https://github.com/mrpt-ros-pkg/mrpt_sensors.git
      version: ros2
    release:
      packages:
      - mrpt_generic_sensor
      - mrpt_sensor_bumblebee_stereo
      - mrpt_sensor_gnss_nmea
      - mrpt_sensor_gnss_novatel
      - mrpt_sensor_imu_taobotics
      - mrpt_sensorlib
      - mrpt_sensors
      - novatel_oem6_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/mrpt_sensors-release.git
      version: 0.3.0-1
    source:
      type: git
      url: https://github.com/mrpt-ros-pkg/mrpt_sensors.git
      version: ros2
    status: developed
  mrt_cmake_modules:
    doc:
      type: git
      url: https://github.com/KIT-MRT/mrt_cmake_modules.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/mrt_cmake_modules-release.git
      version: 1.0.11-2
    source:
      type: git
      url: https://github.com/KIT-MRT/mrt_cmake_modules.git
      version: master
    status: maintained
  mujoco_ros2_control:
    doc:
      type: git
      url: https://github.com/ros-controls/mujoco_ros2_control.git
      version: main
    release:
      packages:
      - mujoco_3d_lidar
      - mujoco_ros2_control
      - mujoco_ros2_control_demos
      - mujoco_ros2_control_msgs
      - mujoco_ros2_control_plugins
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/mujoco_ros2_control-release.git
      version: 0.1.0-2
    source:
      type: git
      url: https://github.com/ros-controls/mujoco_ros2_control.git
      version: main
    status: developed
  mujoco_vendor:
    doc:
      type: git
      url: https://github.com/pal-robotics/mujoco_vendor.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/mujoco_vendor-release.git
      version: 0.0.9-1
    source:
      type: git
      url: https://github.com/pal-robotics/mujoco_vendor.git
      version: master
    status: developed
  multisensor_calibration:
    doc:
      type: git
      url: https://github.com/FraunhoferIOSB/multisensor_calibration.git
      version: jazzy
    release:
      packages:
      - multisensor_calibration
      - multisensor_calibration_interface
      - small_gicp_vendor
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/multisensor_calibration-release.git
      version: 2.1.0-1
    source:
      type: git
      url: https://github.com/FraunhoferIOSB/multisensor_calibration.git
      version: jazzy
    status: developed
  mvsim:
    doc:
      type: git
      url: https://github.com/MRPT/mvsim.git
      version: develop
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/mvsim-release.git
      version: 1.4.0-1
    source:
      type: git
      url: https://github.com/MRPT/mvsim.git
      version: develop
    status: developed
  nanoeigenpy:
    doc:
      type: git
      url: https://github.com/Simple-Robotics/nanoeigenpy.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/nanoeigenpy-release.git
      version: 0.5.0-1
    source:
      test_commits: false
      type: git
      url: https://github.com/Simple-Robotics/nanoeigenpy.git
      version: main
    status: developed
  nanoflann_vendor:
    doc:
      type: git
      url: https://github.com/jlblancoc/nanoflann.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/nanoflann-release.git
      version: 1.12.1-1
    source:
      type: git
      url: https://github.com/jlblancoc/nanoflann.git
      version: master
    status: developed
  nao_button_sim:
    doc:
      type: git
      url: https://github.com/ijnek/nao_button_sim.git
      version: rolling
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/nao_button_sim-release.git
      version: 1.0.1-1
    source:
      type: git
      url: https://github.com/ijnek/nao_button_sim.git
      version: rolling
    status: developed
  nao_interfaces:
    doc:
      type: git
      url: https://github.com/ijnek/nao_interfaces.git
      version: rolling
    release:
      packages:
      - nao_command_msgs
      - nao_sensor_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/nao_interfaces-release.git
      version: 1.0.0-3
    source:
      type: git
      url: https://github.com/ijnek/nao_interfaces.git
      version: rolling
    status: developed
  nao_lola:
    doc:
      type: git
      url: https://github.com/ros-sports/nao_lola.git
      version: rolling
    release:
      packages:
      - nao_lola
      - nao_lola_client
      - nao_lola_command_msgs
      - nao_lola_sensor_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/nao_lola-release.git
      version: 1.3.0-2
    source:
      type: git
      url: https://github.com/ros-sports/nao_lola.git
      version: rolling
    status: developed
  nao_meshes:
    doc:
      type: git
      url: https://github.com/ros-naoqi/nao_meshes2.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros-naoqi/nao_meshes-release.git
      version: 2.1.2-1
    source:
      type: git
      url: https://github.com/ros-naoqi/nao_meshes2.git
      version: main
    status: maintained
  naoqi_bridge_msgs2:
    doc:
      type: git
      url: https://github.com/ros-naoqi/naoqi_bridge_msgs2.git
      version: main
    release:
      packages:
      - naoqi_bridge_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros-naoqi/naoqi_bridge_msgs2-release.git
      version: 2.1.1-1
    source:
      type: git
      url: https://github.com/ros-naoqi/naoqi_bridge_msgs2.git
      version: main
    status: maintained
  naoqi_libqi:
    doc:
      type: git
      url: https://github.com/ros-naoqi/libqi.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros-naoqi/libqi-release.git
      version: 3.0.3-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros-naoqi/libqi.git
      version: ros2
    status: maintained
  naoqi_libqicore:
    doc:
      type: git
      url: https://github.com/ros-naoqi/libqicore.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros-naoqi/libqicore-release.git
      version: 3.0.1-1
    source:
      type: git
      url: https://github.com/ros-naoqi/libqicore.git
      version: ros2
    status: maintained
  nav2_minimal_turtlebot_simulation:
    release:
      packages:
      - nav2_minimal_tb3_sim
      - nav2_minimal_tb4_description
      - nav2_minimal_tb4_sim
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/nav2_minimal_turtlebot_simulation-release.git
      version: 1.0.1-1
    source:
      type: git
      url: https://github.com/ros-navigation/nav2_minimal_turtlebot_simulation.git
      version: main
    status: maintained
  navigation2:
    doc:
      type: git
      url: https://github.com/ros-planning/navigation2.git
      version: jazzy
    release:
      packages:
      - costmap_queue
      - dwb_core
      - dwb_critics
      - dwb_msgs
      - dwb_plugins
      - nav2_amcl
      - nav2_behavior_tree
      - nav2_behaviors
      - nav2_bringup
      - nav2_bt_navigator
      - nav2_collision_monitor
      - nav2_common
      - nav2_constrained_smoother
      - nav2_controller
      - nav2_core
      - nav2_costmap_2d
      - nav2_dwb_controller
      - nav2_graceful_controller
      - nav2_lifecycle_manager
      - nav2_loopback_sim
      - nav2_map_server
      - nav2_mppi_controller
      - nav2_msgs
      - nav2_navfn_planner
      - nav2_planner
      - nav2_regulated_pure_pursuit_controller
      - nav2_rotation_shim_controller
      - nav2_route
      - nav2_rviz_plugins
      - nav2_simple_commander
      - nav2_smac_planner
      - nav2_smoother
      - nav2_system_tests
      - nav2_theta_star_planner
      - nav2_util
      - nav2_velocity_smoother
      - nav2_voxel_grid
      - nav2_waypoint_follower
      - nav_2d_msgs
      - nav_2d_utils
      - navigation2
      - opennav_docking
      - opennav_docking_bt
      - opennav_docking_core
      - opennav_following
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/SteveMacenski/navigation2-release.git
      version: 1.3.13-1
    source:
      type: git
      url: https://github.com/ros-planning/navigation2.git
      version: jazzy
    status: developed
  navigation_msgs:
    doc:
      type: git
      url: https://github.com/ros-planning/navigation_msgs.git
      version: jazzy
    release:
      packages:
      - map_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/navigation_msgs-release.git
      version: 2.4.1-2
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros-planning/navigation_msgs.git
      version: jazzy
    status: maintained
  ndcurves:
    doc:
      type: git
      url: https://github.com/loco-3d/ndcurves.git
      version: devel
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ndcurves-release.git
      version: 2.3.0-1
    source:
      test_commits: false
      type: git
      url: https://github.com/loco-3d/ndcurves.git
      version: devel
    status: maintained
  nebula:
    doc:
      type: git
      url: https://github.com/tier4/nebula.git
      version: main
    release:
      packages:
      - continental_msgs
      - continental_srvs
      - nebula
      - nebula_continental
      - nebula_continental_common
      - nebula_continental_decoders
      - nebula_continental_hw_interfaces
      - nebula_core_common
      - nebula_core_decoders
      - nebula_core_hw_interfaces
      - nebula_core_ros
      - nebula_hesai
      - nebula_hesai_common
      - nebula_hesai_decoders
      - nebula_hesai_hw_interfaces
      - nebula_msgs
      - nebula_robosense
      - nebula_robosense_common
      - nebula_robosense_decoders
      - nebula_robosense_hw_interfaces
      - nebula_sample
      - nebula_sample_common
      - nebula_sample_decoders
      - nebula_sample_hw_interfaces
      - nebula_velodyne
      - nebula_velodyne_common
      - nebula_velodyne_decoders
      - nebula_velodyne_hw_interfaces
      - pandar_msgs
      - robosense_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/nebula-release.git
      version: 1.2.0-1
    source:
      type: git
      url: https://github.com/tier4/nebula.git
      version: main
    status: developed
  neo_nav2_bringup:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/neo_nav2_bringup-release.git
      version: 1.3.2-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/neobotix/neo_nav2_bringup.git
      version: jazzy
    status: maintained
  network_bridge:
    doc:
      type: git
      url: https://github.com/brow1633/network_bridge.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/network_bridge-release.git
      version: 3.0.0-1
    source:
      type: git
      url: https://github.com/brow1633/network_bridge.git
      version: main
    status: maintained
  nicla_vision_ros2:
    doc:
      type: git
      url: https://github.com/ADVRHumanoids/nicla_vision_ros2.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/nicla_vision_ros2-release.git
      version: 1.1.1-1
    source:
      type: git
      url: https://github.com/ADVRHumanoids/nicla_vision_ros2.git
      version: jazzy
    status: developed
  nlohmann_json_schema_validator_vendor:
    doc:
      type: git
      url: https://github.com/open-rmf/nlohmann_json_schema_validator_vendor.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/nlohmann_json_schema_validator_vendor-release.git
      version: 0.4.1-1
    source:
      type: git
      url: https://github.com/open-rmf/nlohmann_json_schema_validator_vendor.git
      version: jazzy
    status: developed
  nmea_hardware_interface:
    doc:
      type: git
      url: https://github.com/OUXT-Polaris/nmea_hardware_interface.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/nmea_hardware_interface-release.git
    source:
      type: git
      url: https://github.com/OUXT-Polaris/nmea_hardware_interface.git
      version: master
    status: developed
  nmea_msgs:
    doc:
      type: git
      url: https://github.com/ros-drivers/nmea_msgs.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/nmea_msgs-release.git
      version: 2.1.0-3
    source:
      type: git
      url: https://github.com/ros-drivers/nmea_msgs.git
      version: ros2
    status: maintained
  nmea_navsat_driver:
    doc:
      type: git
      url: https://github.com/ros-drivers/nmea_navsat_driver.git
      version: 2.0.1
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/nmea_navsat_driver-release.git
      version: 2.0.1-3
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros-drivers/nmea_navsat_driver.git
      version: ros2
    status: developed
    status_description: ROS2 support is work-in-progress. Help wanted!
  nobleo_socketcan_bridge:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/nobleo_socketcan_bridge-release.git
      version: 1.0.4-1
    source:
      type: git
      url: https://github.com/nobleo/nobleo_socketcan_bridge.git
      version: main
    status: maintained
  nodl:
    doc:
      type: git
      url: https://github.com/ubuntu-robotics/nodl.git
      version: master
    release:
      packages:
      - nodl_python
      - ros2nodl
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/nodl-release.git
      version: 0.3.1-5
    source:
      type: git
      url: https://github.com/ubuntu-robotics/nodl.git
      version: master
    status: developed
  nodl_to_policy:
    doc:
      type: git
      url: https://github.com/osrf/nodl_to_policy.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/nodl_to_policy-release.git
      version: 1.0.0-5
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/osrf/nodl_to_policy.git
      version: master
    status: maintained
  nonpersistent_voxel_layer:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/SteveMacenski/nonpersistent_voxel_layer-release.git
      version: 2.5.0-1
    status: maintained
  novatel_gps_driver:
    doc:
      type: git
      url: https://github.com/swri-robotics/novatel_gps_driver.git
      version: ros2-devel
    release:
      packages:
      - novatel_gps_driver
      - novatel_gps_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/novatel_gps_driver-release.git
      version: 4.3.0-1
    source:
      type: git
      url: https://github.com/swri-robotics/novatel_gps_driver.git
      version: ros2-devel
    status: developed
  novatel_oem7_driver:
    doc:
      type: git
      url: https://github.com/novatel/novatel_oem7_driver.git
      version: jazzy
    release:
      packages:
      - novatel_oem7_driver
      - novatel_oem7_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/novatel-gbp/novatel_oem7_driver-release.git
      version: 24.2.1-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/novatel/novatel_oem7_driver.git
      version: jazzy
    status: developed
  ntpd_driver:
    doc:
      type: git
      url: https://github.com/vooon/ntpd_driver.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ntpd_driver-release.git
      version: 2.2.0-4
    source:
      type: git
      url: https://github.com/vooon/ntpd_driver.git
      version: ros2
    status: maintained
  ntrip_client:
    doc:
      type: git
      url: https://github.com/LORD-MicroStrain/ntrip_client.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ntrip_client-release.git
      version: 1.4.1-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/LORD-MicroStrain/ntrip_client.git
      version: ros2
    status: developed
  numpy_ndarray_msgs:
    doc:
      type: git
      url: https://github.com/Geson-anko/numpy_ndarray_msgs.git
      version: stable
    source:
      type: git
      url: https://github.com/Geson-anko/numpy_ndarray_msgs.git
      version: stable
    status: maintained
  object_recognition_msgs:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/object_recognition_msgs-release.git
      version: 2.0.0-5
    source:
      type: git
      url: https://github.com/wg-perception/object_recognition_msgs.git
      version: ros2
    status: maintained
  octomap:
    doc:
      type: git
      url: https://github.com/octomap/octomap.git
      version: devel
    release:
      packages:
      - dynamic_edt_3d
      - octomap
      - octovis
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/octomap-release.git
      version: 1.10.0-4
    source:
      type: git
      url: https://github.com/octomap/octomap.git
      version: devel
    status: maintained
  octomap_mapping:
    doc:
      type: git
      url: https://github.com/OctoMap/octomap_mapping.git
      version: ros2
    release:
      packages:
      - octomap_mapping
      - octomap_server
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/octomap_mapping-release.git
      version: 2.3.1-1
    source:
      type: git
      url: https://github.com/OctoMap/octomap_mapping.git
      version: ros2
    status: maintained
  octomap_msgs:
    doc:
      type: git
      url: https://github.com/octomap/octomap_msgs.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/octomap_msgs-release.git
      version: 2.0.1-1
    source:
      type: git
      url: https://github.com/octomap/octomap_msgs.git
      version: ros2
    status: maintained
  octomap_ros:
    doc:
      type: git
      url: https://github.com/OctoMap/octomap_ros.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/octomap_ros-release.git
      version: 0.4.4-1
    source:
      type: git
      url: https://github.com/OctoMap/octomap_ros.git
      version: ros2
    status: maintained
  octomap_rviz_plugins:
    doc:
      type: git
      url: https://github.com/OctoMap/octomap_rviz_plugins.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/octomap_rviz_plugins-release.git
      version: 2.1.0-1
    source:
      type: git
      url: https://github.com/OctoMap/octomap_rviz_plugins.git
      version: ros2
    status: maintained
  odom_to_tf_ros2:
    doc:
      type: git
      url: https://github.com/gstavrinos/odom_to_tf_ros2.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/odom_to_tf_ros2-release.git
      version: 1.0.8-1
    source:
      type: git
      url: https://github.com/gstavrinos/odom_to_tf_ros2.git
      version: master
    status: maintained
  odri_master_board:
    doc:
      type: git
      url: https://github.com/stack-of-tasks/odri_master_board_sdk_release.git
      version: main
    release:
      packages:
      - odri_master_board_sdk
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/odri_master_board_sdk-release.git
      version: 1.0.7-1
    source:
      type: git
      url: https://github.com/stack-of-tasks/odri_master_board_sdk_release.git
      version: main
    status: maintained
  off_highway_sensor_drivers:
    release:
      packages:
      - off_highway_can
      - off_highway_general_purpose_radar
      - off_highway_general_purpose_radar_msgs
      - off_highway_mm7p10
      - off_highway_mm7p10_msgs
      - off_highway_premium_radar
      - off_highway_premium_radar_msgs
      - off_highway_premium_radar_sample
      - off_highway_premium_radar_sample_msgs
      - off_highway_radar
      - off_highway_radar_msgs
      - off_highway_sensor_drivers
      - off_highway_sensor_drivers_examples
      - off_highway_uss
      - off_highway_uss_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/off_highway_sensor_drivers-release.git
      version: 1.3.0-1
    source:
      type: git
      url: https://github.com/bosch-engineering/off_highway_sensor_drivers.git
      version: jazzy-devel
    status: developed
  ompl:
    doc:
      type: git
      url: https://github.com/ompl/ompl.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ompl-release.git
      version: 1.7.0-2
    status: developed
  onnxruntime_vendor:
    doc:
      type: git
      url: https://github.com/ros-controls/onnxruntime_vendor.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/onnxruntime_vendor-release.git
      version: 0.1.0-2
    source:
      type: git
      url: https://github.com/ros-controls/onnxruntime_vendor.git
      version: main
    status: developed
  open_manipulator:
    doc:
      type: git
      url: https://github.com/ROBOTIS-GIT/open_manipulator.git
      version: jazzy
    release:
      packages:
      - om_gravity_compensation_controller
      - om_joint_trajectory_command_broadcaster
      - om_spring_actuator_controller
      - open_manipulator
      - open_manipulator_bringup
      - open_manipulator_collision
      - open_manipulator_description
      - open_manipulator_gui
      - open_manipulator_moveit_config
      - open_manipulator_playground
      - open_manipulator_teleop
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/open_manipulator-release.git
      version: 4.1.3-1
    source:
      type: git
      url: https://github.com/ROBOTIS-GIT/open_manipulator.git
      version: jazzy
    status: developed
  open_sound_control_ros:
    doc:
      type: git
      url: https://github.com/chrisib/open_sound_control_ros.git
      version: jazzy
    release:
      packages:
      - open_sound_control
      - open_sound_control_bridge
      - open_sound_control_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/open_sound_control-release.git
      version: 0.0.2-1
    source:
      type: git
      url: https://github.com/chrisib/open_sound_control_ros.git
      version: jazzy
    status: developed
  openeb_vendor:
    doc:
      type: git
      url: https://github.com/ros-event-camera/openeb_vendor.git
      version: release
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/openeb_vendor-release.git
      version: 2.0.3-1
    source:
      type: git
      url: https://github.com/ros-event-camera/openeb_vendor.git
      version: release
    status: developed
  openni2_camera:
    doc:
      type: git
      url: https://github.com/ros-drivers/openni2_camera.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/openni2_camera-release.git
      version: 2.2.2-1
    source:
      type: git
      url: https://github.com/ros-drivers/openni2_camera.git
      version: jazzy
    status: maintained
  opensw:
    doc:
      type: git
      url: https://github.com/hatchbed/opensw.git
      version: main
    source:
      type: git
      url: https://github.com/hatchbed/opensw.git
      version: main
    status: developed
  opensw_ros:
    doc:
      type: git
      url: https://github.com/hatchbed/opensw_ros.git
      version: ros2
    source:
      type: git
      url: https://github.com/hatchbed/opensw_ros.git
      version: ros2
    status: developed
  orbbec_camera_v2:
    doc:
      type: git
      url: https://github.com/orbbec/OrbbecSDK_ROS2.git
      version: v2-main
    release:
      packages:
      - orbbec_camera
      - orbbec_camera_msgs
      - orbbec_description
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/orbbec_camera_v2-release.git
      version: 2.9.3-2
    source:
      type: git
      url: https://github.com/orbbec/OrbbecSDK_ROS2.git
      version: v2-main
    status: maintained
  orocos_kdl_vendor:
    release:
      packages:
      - orocos_kdl_vendor
      - python_orocos_kdl_vendor
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/orocos_kdl_vendor-release.git
      version: 0.5.2-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/orocos_kdl_vendor.git
      version: jazzy
    status: developed
  ortools_vendor:
    doc:
      type: git
      url: https://github.com/Fields2Cover/ortools_vendor.git
      version: 9.9.1
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ortools_vendor-release.git
      version: 9.9.1-4
    source:
      type: git
      url: https://github.com/Fields2Cover/ortools_vendor.git
      version: main
  osqp_eigen:
    source:
      type: git
      url: https://github.com/robotology/osqp-eigen.git
      version: master
    status: maintained
  osqp_vendor:
    doc:
      type: git
      url: https://github.com/moveit/osqp_vendor.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/osqp_vendor-release.git
      version: 0.2.0-4
    source:
      type: git
      url: https://github.com/moveit/osqp_vendor.git
      version: main
    status: maintained
  osrf_pycommon:
    doc:
      type: git
      url: https://github.com/osrf/osrf_pycommon.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/osrf_pycommon-release.git
      version: 2.1.7-1
    source:
      type: git
      url: https://github.com/osrf/osrf_pycommon.git
      version: master
    status: maintained
  osrf_testing_tools_cpp:
    doc:
      type: git
      url: https://github.com/osrf/osrf_testing_tools_cpp.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/osrf_testing_tools_cpp-release.git
      version: 2.0.0-3
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/osrf/osrf_testing_tools_cpp.git
      version: jazzy
    status: maintained
  ouster-ros:
    doc:
      type: git
      url: https://github.com/ouster-lidar/ouster-ros.git
      version: rolling-devel
    release:
      packages:
      - ouster_ros
      - ouster_sensor_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ouster-ros-release.git
      version: 0.14.1-2
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ouster-lidar/ouster-ros.git
      version: rolling-devel
    status: developed
  ouxt_common:
    doc:
      type: git
      url: https://github.com/OUXT-Polaris/ouxt_common.git
      version: master
    release:
      packages:
      - ouxt_common
      - ouxt_lint_common
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ouxt_common-release.git
      version: 0.0.8-5
    source:
      type: git
      url: https://github.com/OUXT-Polaris/ouxt_common.git
      version: master
    status: developed
  pal_statistics:
    doc:
      type: git
      url: https://github.com/pal-robotics/pal_statistics.git
      version: humble-devel
    release:
      packages:
      - pal_statistics
      - pal_statistics_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/pal_statistics-release.git
      version: 2.8.2-1
    source:
      type: git
      url: https://github.com/pal-robotics/pal_statistics.git
      version: humble-devel
    status: maintained
  pangolin:
    doc:
      type: git
      url: https://github.com/stevenlovegrove/Pangolin.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/Pangolin-release.git
      version: 0.9.6-1
    source:
      type: git
      url: https://github.com/stevenlovegrove/Pangolin.git
      version: master
    status: maintained
  parameter_expression:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/parameter_expression-release.git
      version: 0.0.2-1
    source:
      type: git
      url: https://github.com/ForteFibre/parameter_expression.git
      version: main
    status: developed
  pcl_msgs:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/pcl_msgs-release.git
      version: 1.0.0-9
    source:
      type: git
      url: https://github.com/ros-perception/pcl_msgs.git
      version: ros2
    status: maintained
  pepper_meshes:
    doc:
      type: git
      url: https://github.com/ros-naoqi/pepper_meshes2.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros-naoqi/pepper_meshes2-release.git
      version: 3.0.0-1
    source:
      type: git
      url: https://github.com/ros-naoqi/pepper_meshes2.git
      version: main
    status: maintained
  perception_open3d:
    release:
      packages:
      - open3d_conversions
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/perception_open3d-release.git
    source:
      test_commits: false
      test_pull_requests: false
      type: git
      url: https://github.com/ros-perception/perception_open3d.git
      version: ros2
    status: developed
  perception_pcl:
    doc:
      type: git
      url: https://github.com/ros-perception/perception_pcl.git
      version: jazzy
    release:
      packages:
      - pcl_conversions
      - pcl_ros
      - perception_pcl
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/perception_pcl-release.git
      version: 2.6.5-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros-perception/perception_pcl.git
      version: jazzy
    status: maintained
  performance_test:
    doc:
      type: git
      url: https://gitlab.com/ApexAI/performance_test.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/performance_test-release.git
      version: 2.3.0-1
    source:
      type: git
      url: https://gitlab.com/ApexAI/performance_test.git
      version: master
    status: maintained
  performance_test_fixture:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/performance_test_fixture-release.git
      version: 0.2.2-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/performance_test_fixture.git
      version: jazzy
    status: maintained
  persist_parameter_server:
    doc:
      type: git
      url: https://github.com/fujitatomoya/ros2_persist_parameter_server.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/persist_parameter_server-release.git
      version: 2.0.0-1
    source:
      type: git
      url: https://github.com/fujitatomoya/ros2_persist_parameter_server.git
      version: jazzy
    status: maintained
  pfs:
    doc:
      type: git
      url: https://github.com/dtrugman/pfs.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/pfs-release.git
      version: 0.15.0-1
    source:
      type: git
      url: https://github.com/dtrugman/pfs.git
      version: main
    status: maintained
  phidgets_drivers:
    doc:
      type: git
      url: https://github.com/ros-drivers/phidgets_drivers.git
      version: jazzy
    release:
      packages:
      - libphidget22
      - phidgets_accelerometer
      - phidgets_analog_inputs
      - phidgets_analog_outputs
      - phidgets_api
      - phidgets_digital_inputs
      - phidgets_digital_outputs
      - phidgets_drivers
      - phidgets_gyroscope
      - phidgets_high_speed_encoder
      - phidgets_ik
      - phidgets_magnetometer
      - phidgets_motors
      - phidgets_msgs
      - phidgets_spatial
      - phidgets_stepper
      - phidgets_temperature
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/phidgets_drivers-release.git
      version: 2.4.0-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros-drivers/phidgets_drivers.git
      version: jazzy
    status: maintained
  phone_sensors_bridge:
    source:
      type: git
      url: https://github.com/vtalpaert/ros2-phone-sensors.git
      version: main
    status: developed
  pick_ik:
    doc:
      type: git
      url: https://github.com/PickNikRobotics/pick_ik.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/pick_ik-release.git
      version: 1.1.2-1
    source:
      type: git
      url: https://github.com/PickNikRobotics/pick_ik.git
      version: main
    status: developed
  picknik_ament_copyright:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/picknik_ament_copyright-release.git
      version: 0.0.2-5
  picknik_controllers:
    doc:
      type: git
      url: https://github.com/PickNikRobotics/picknik_controllers.git
      version: main
    release:
      packages:
      - picknik_reset_fault_controller
      - picknik_twist_controller
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/picknik_controllers-release.git
      version: 0.0.4-1
    source:
      type: git
      url: https://github.com/PickNikRobotics/picknik_controllers.git
      version: main
    status: developed
  pinocchio:
    doc:
      type: git
      url: https://github.com/stack-of-tasks/pinocchio.git
      version: devel
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/pinocchio-release.git
      version: 4.1.0-1
    source:
      test_commits: false
      type: git
      url: https://github.com/stack-of-tasks/pinocchio.git
      version: devel
    status: developed
  play_motion2:
    doc:
      type: git
      url: https://github.com/pal-robotics/play_motion2.git
      version: humble-devel
    release:
      packages:
      - play_motion2
      - play_motion2_cli
      - play_motion2_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/play_motion2-release.git
      version: 1.8.4-1
    source:
      type: git
      url: https://github.com/pal-robotics/play_motion2.git
      version: humble-devel
    status: developed
  play_motion_builder:
    doc:
      type: git
      url: https://github.com/pal-robotics/play_motion_builder.git
      version: humble-devel
    release:
      packages:
      - play_motion_builder
      - play_motion_builder_msgs
      - rqt_play_motion_builder
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/play_motion_builder-release.git
      version: 1.4.1-1
    source:
      type: git
      url: https://github.com/pal-robotics/play_motion_builder.git
      version: humble-devel
    status: developed
  plotjuggler:
    doc:
      type: git
      url: https://github.com/facontidavide/PlotJuggler.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/plotjuggler-release.git
      version: 3.17.2-1
    source:
      type: git
      url: https://github.com/facontidavide/PlotJuggler.git
      version: main
    status: developed
  plotjuggler_msgs:
    doc:
      type: git
      url: https://github.com/facontidavide/plotjuggler_msgs.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/plotjuggler_msgs-release.git
      version: 0.2.3-5
    source:
      type: git
      url: https://github.com/facontidavide/plotjuggler_msgs.git
      version: ros2
    status: developed
  plotjuggler_ros:
    doc:
      type: git
      url: https://github.com/PlotJuggler/plotjuggler-ros-plugins.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/plotjuggler-ros-plugins-release.git
      version: 2.3.1-1
    source:
      type: git
      url: https://github.com/PlotJuggler/plotjuggler-ros-plugins.git
      version: main
    status: developed
  pluginlib:
    doc:
      type: git
      url: https://github.com/ros/pluginlib.git
      version: jazzy
    release:
      packages:
      - pluginlib
      - ros2plugin
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/pluginlib-release.git
      version: 5.4.5-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros/pluginlib.git
      version: jazzy
    status: maintained
  point_cloud_msg_wrapper:
    doc:
      type: git
      url: https://gitlab.com/ApexAI/point_cloud_msg_wrapper
      version: rolling
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/point_cloud_msg_wrapper-release.git
      version: 1.0.7-5
    source:
      type: git
      url: https://gitlab.com/ApexAI/point_cloud_msg_wrapper
      version: rolling
    status: developed
  point_cloud_transport:
    doc:
      type: git
      url: https://github.com/ros-perception/point_cloud_transport.git
      version: jazzy
    release:
      packages:
      - point_cloud_transport
      - point_cloud_transport_py
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/point_cloud_transport-release.git
      version: 4.0.9-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros-perception/point_cloud_transport.git
      version: jazzy
    status: maintained
  point_cloud_transport_plugins:
    doc:
      type: git
      url: https://github.com/ros-perception/point_cloud_transport_plugins.git
      version: jazzy
    release:
      packages:
      - draco_point_cloud_transport
      - point_cloud_interfaces
      - point_cloud_transport_plugins
      - zlib_point_cloud_transport
      - zstd_point_cloud_transport
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/point_cloud_transport_plugins-release.git
      version: 4.0.4-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros-perception/point_cloud_transport_plugins.git
      version: jazzy
    status: maintained
  point_cloud_transport_tutorial:
    doc:
      type: git
      url: https://github.com/ros-perception/point_cloud_transport_tutorial.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/point_cloud_transport_tutorial-release.git
      version: 0.0.2-2
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros-perception/point_cloud_transport_tutorial.git
      version: jazzy
    status: maintained
  pointcloud_conversions:
    doc:
      type: git
      url: https://github.com/li9i/pointcloud-conversions.git
      version: jazzy-devel
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/li9i/pointcloud-conversions-release.git
      version: 0.0.2-1
    source:
      type: git
      url: https://github.com/li9i/pointcloud-conversions.git
      version: jazzy-devel
    status: maintained
  pointcloud_to_laserscan:
    doc:
      type: git
      url: https://github.com/ros-perception/pointcloud_to_laserscan.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/pointcloud_to_laserscan-release.git
      version: 2.0.2-3
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros-perception/pointcloud_to_laserscan.git
      version: jazzy
    status: maintained
  pointcloud_to_ply:
    doc:
      type: git
      url: https://github.com/li9i/pointcloud-to-ply.git
      version: jazzy-devel
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/li9i/pointcloud-to-ply-release.git
      version: 0.0.7-2
    source:
      type: git
      url: https://github.com/li9i/pointcloud-to-ply.git
      version: jazzy-devel
    status: maintained
  polygon_ros:
    doc:
      type: git
      url: https://github.com/MetroRobots/polygon_ros.git
      version: kilted_and_prior
    release:
      packages:
      - polygon_demos
      - polygon_msgs
      - polygon_rviz_plugins
      - polygon_utils
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/polygon_ros-release.git
      version: 1.2.0-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/MetroRobots/polygon_ros.git
      version: kilted_and_prior
    status: developed
  popf:
    doc:
      type: git
      url: https://github.com/fmrico/popf.git
      version: jazzy-devel
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/popf-release.git
      version: 0.1.0-1
    source:
      type: git
      url: https://github.com/fmrico/popf.git
      version: jazzy-devel
    status: maintained
  pose_cov_ops:
    doc:
      type: git
      url: https://github.com/mrpt-ros-pkg/pose_cov_ops.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/pose_cov_ops-release.git
      version: 0.4.0-1
    source:
      type: git
      url: https://github.com/mrpt-ros-pkg/pose_cov_ops.git
      version: master
    status: maintained
  potential_fields:
    doc:
      type: git
      url: https://github.com/argallab/potential_fields.git
      version: main
    source:
      type: git
      url: https://github.com/argallab/potential_fields.git
      version: main
    status: developed
  proto2ros:
    doc:
      type: git
      url: https://github.com/rai-opensource/proto2ros.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/rai-opensource/proto2ros-release.git
      version: 1.0.1-2
    source:
      type: git
      url: https://github.com/rai-opensource/proto2ros.git
      version: main
    status: developed
  protobuf_comm:
    doc:
      type: git
      url: https://github.com/fawkesrobotics/protobuf_comm.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/protobuf_comm-release.git
      version: 0.9.4-1
    source:
      type: git
      url: https://github.com/fawkesrobotics/protobuf_comm.git
      version: main
    status: developed
  prox_mpc:
    doc:
      type: git
      url: https://github.com/simone-contorno/prox_mpc.git
      version: main
    release:
      packages:
      - prox_mpc_controller
      - prox_mpc_core
      - prox_mpc_msgs
      - prox_mpc_test_models
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/simone-contorno/prox_mpc-release.git
      version: 1.0.0-1
    source:
      type: git
      url: https://github.com/simone-contorno/prox_mpc.git
      version: main
    status: developed
  proxsuite:
    doc:
      type: git
      url: https://github.com/Simple-Robotics/proxsuite.git
      version: devel
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/proxsuite-release.git
      version: 0.7.3-1
    source:
      test_commits: false
      type: git
      url: https://github.com/Simple-Robotics/proxsuite.git
      version: devel
    status: developed
  ptz_action_server:
    doc:
      type: git
      url: https://github.com/clearpathrobotics/ptz_action_server.git
      version: ros2
    release:
      packages:
      - ptz_action_server_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/clearpath-gbp/ptz_action_server-release.git
      version: 2.0.3-1
    source:
      type: git
      url: https://github.com/clearpathrobotics/ptz_action_server.git
      version: ros2
    status: maintained
  px4_msgs:
    doc:
      type: git
      url: https://github.com/PX4/px4_msgs.git
      version: main
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/PX4/px4_msgs.git
      version: main
    status: maintained
  py_binding_tools:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros-gbp/py_binding_tools-release.git
      version: 2.0.1-1
    source:
      type: git
      url: https://github.com/ros-planning/py_binding_tools.git
      version: ros2
    status: maintained
  py_trees:
    doc:
      type: git
      url: https://github.com/splintered-reality/py_trees.git
      version: devel
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/py_trees-release.git
      version: 2.5.0-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/splintered-reality/py_trees.git
      version: devel
    status: developed
  py_trees_js:
    doc:
      type: git
      url: https://github.com/splintered-reality/py_trees_js.git
      version: devel
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/py_trees_js-release.git
      version: 0.6.7-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/splintered-reality/py_trees_js.git
      version: devel
    status: maintained
  py_trees_ros:
    doc:
      type: git
      url: https://github.com/splintered-reality/py_trees_ros.git
      version: devel
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/py_trees_ros-release.git
      version: 2.5.0-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/splintered-reality/py_trees_ros.git
      version: devel
    status: developed
  py_trees_ros_interfaces:
    doc:
      type: git
      url: https://github.com/splintered-reality/py_trees_ros_interfaces.git
      version: devel
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/py_trees_ros_interfaces-release.git
      version: 2.1.2-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/splintered-reality/py_trees_ros_interfaces.git
      version: devel
    status: developed
  py_trees_ros_tutorials:
    doc:
      type: git
      url: https://github.com/splintered-reality/py_trees_ros_tutorials.git
      version: devel
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/py_trees_ros_tutorials-release.git
      version: 2.5.0-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/splintered-reality/py_trees_ros_tutorials.git
      version: devel
    status: developed
  py_trees_ros_viewer:
    doc:
      type: git
      url: https://github.com/splintered-reality/py_trees_ros_viewer.git
      version: devel
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/py_trees_ros_viewer-release.git
      version: 0.3.0-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/splintered-reality/py_trees_ros_viewer.git
      version: devel
    status: maintained
  pybind11_json_vendor:
    doc:
      type: git
      url: https://github.com/open-rmf/pybind11_json_vendor.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/pybind11_json_vendor-release.git
      version: 0.4.2-1
    source:
      type: git
      url: https://github.com/open-rmf/pybind11_json_vendor.git
      version: main
    status: developed
  pybind11_vendor:
    doc:
      type: git
      url: https://github.com/ros2/pybind11_vendor.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/pybind11_vendor-release.git
      version: 3.1.3-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/pybind11_vendor.git
      version: jazzy
    status: maintained
  pybulletfleet:
    doc:
      type: git
      url: https://github.com/yuokamoto/PyBulletFleet.git
      version: release/jazzy-0.1.0
    source:
      type: git
      url: https://github.com/yuokamoto/PyBulletFleet.git
      version: release/jazzy-0.1.0
    status: developed
  pymoveit2:
    doc:
      type: git
      url: https://github.com/AndrejOrsula/pymoveit2.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/pymoveit2-release.git
      version: 4.2.0-1
    source:
      type: git
      url: https://github.com/AndrejOrsula/pymoveit2.git
      version: main
    status: developed
  python_cmake_module:
    doc:
      type: git
      url: https://github.com/ros2/python_cmake_module.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/python_cmake_module-release.git
      version: 0.11.1-2
    source:
      type: git
      url: https://github.com/ros2/python_cmake_module.git
      version: jazzy
    status: developed
  python_mrpt_ros:
    doc:
      type: git
      url: https://github.com/MRPT/python_mrpt_ros.git
      version: main
    release:
      packages:
      - python_mrpt
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/python_mrpt_ros-release.git
      version: 2.15.3-1
    source:
      type: git
      url: https://github.com/MRPT/python_mrpt_ros.git
      version: main
    status: end-of-life
    status_description: Deprecated, use mrpt3 instead
  python_qt_binding:
    doc:
      type: git
      url: https://github.com/ros-visualization/python_qt_binding.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/python_qt_binding-release.git
      version: 2.2.2-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros-visualization/python_qt_binding.git
      version: jazzy
    status: maintained
  qml6_ros2_plugin:
    doc:
      type: git
      url: https://github.com/StefanFabian/qml6_ros2_plugin.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/qml6_ros2_plugin-release.git
      version: 1.26.41-1
    source:
      type: git
      url: https://github.com/StefanFabian/qml6_ros2_plugin.git
      version: jazzy
    status: maintained
  qml_ros2_plugin:
    doc:
      type: git
      url: https://github.com/StefanFabian/qml_ros2_plugin.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/qml_ros2_plugin-release.git
      version: 2.26.30-1
    source:
      type: git
      url: https://github.com/StefanFabian/qml_ros2_plugin.git
      version: jazzy
    status: maintained
  qpoases_vendor:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/qpoases_vendor-release.git
      version: 3.2.3-5
    source:
      type: git
      url: https://github.com/Autoware-AI/qpoases_vendor.git
      version: ros2
    status: maintained
  qt_gui_core:
    doc:
      type: git
      url: https://github.com/ros-visualization/qt_gui_core.git
      version: jazzy
    release:
      packages:
      - qt_dotgraph
      - qt_gui
      - qt_gui_app
      - qt_gui_core
      - qt_gui_cpp
      - qt_gui_py_common
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/qt_gui_core-release.git
      version: 2.7.6-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros-visualization/qt_gui_core.git
      version: jazzy
    status: maintained
  quaternion_operation:
    doc:
      type: git
      url: https://github.com/OUXT-Polaris/quaternion_operation.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/quaternion_operation-release.git
      version: 0.0.7-5
    source:
      type: git
      url: https://github.com/OUXT-Polaris/quaternion_operation.git
      version: ros2
    status: maintained
  r2r_spl:
    doc:
      type: git
      url: https://github.com/ros-sports/r2r_spl.git
      version: rolling
    release:
      packages:
      - r2r_spl_7
      - splsm_7
      - splsm_7_conversion
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/r2r_spl-release.git
      version: 3.0.1-4
    source:
      type: git
      url: https://github.com/ros-sports/r2r_spl.git
      version: rolling
    status: developed
  radar_msgs:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/radar_msgs-release.git
      version: 0.2.2-4
    status: maintained
  rai_interfaces:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rai_interfaces-release.git
      version: 0.3.0-1
    source:
      type: git
      url: https://github.com/RobotecAI/rai_interfaces.git
      version: main
    status: maintained
  random_numbers:
    doc:
      type: git
      url: https://github.com/ros-planning/random_numbers.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/random_numbers-release.git
      version: 2.0.5-1
    source:
      type: git
      url: https://github.com/ros-planning/random_numbers.git
      version: ros2
    status: maintained
  raph_common:
    doc:
      type: git
      url: https://github.com/RaphRover/raph_common.git
      version: main
    release:
      packages:
      - raph
      - raph_description
      - raph_interfaces
      - raph_teleop
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/raph_common-release.git
      version: 1.1.0-1
    source:
      type: git
      url: https://github.com/RaphRover/raph_common.git
      version: main
    status: maintained
  raph_desktop:
    source:
      type: git
      url: https://github.com/RaphRover/raph_desktop.git
      version: jazzy
    status: maintained
  raph_robot:
    doc:
      type: git
      url: https://github.com/RaphRover/raph_robot.git
      version: main
    release:
      packages:
      - raph_bringup
      - raph_fw
      - raph_oak
      - raph_robot
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/raph_robot-release.git
      version: 1.1.2-1
    source:
      type: git
      url: https://github.com/RaphRover/raph_robot.git
      version: main
    status: maintained
  raspimouse2:
    doc:
      type: git
      url: https://github.com/rt-net/raspimouse2.git
      version: jazzy
    release:
      packages:
      - raspimouse
      - raspimouse_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/raspimouse2-release.git
      version: 2.0.0-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/rt-net/raspimouse2.git
      version: jazzy
    status: maintained
  raspimouse_description:
    doc:
      type: git
      url: https://github.com/rt-net/raspimouse_description.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/raspimouse_description-release.git
      version: 2.0.0-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/rt-net/raspimouse_description.git
      version: jazzy
    status: maintained
  raspimouse_ros2_examples:
    doc:
      type: git
      url: https://github.com/rt-net/raspimouse_ros2_examples.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/raspimouse_ros2_examples-release.git
      version: 3.0.0-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/rt-net/raspimouse_ros2_examples.git
      version: jazzy
    status: maintained
  raspimouse_sim:
    doc:
      type: git
      url: https://github.com/rt-net/raspimouse_sim.git
      version: jazzy
    release:
      packages:
      - raspimouse_fake
      - raspimouse_gazebo
      - raspimouse_sim
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/raspimouse_sim-release.git
      version: 3.0.1-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/rt-net/raspimouse_sim.git
      version: jazzy
    status: maintained
  raspimouse_slam_navigation_ros2:
    doc:
      type: git
      url: https://github.com/rt-net/raspimouse_slam_navigation_ros2.git
      version: jazzy
    release:
      packages:
      - raspimouse_navigation
      - raspimouse_slam
      - raspimouse_slam_navigation
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/raspimouse_slam_navigation_ros2-release.git
      version: 3.0.0-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/rt-net/raspimouse_slam_navigation_ros2.git
      version: jazzy
    status: maintained
  rc_common_msgs:
    doc:
      type: git
      url: https://github.com/roboception/rc_common_msgs_ros2.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rc_common_msgs_ros2-release.git
      version: 0.5.3-6
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/roboception/rc_common_msgs_ros2.git
      version: master
    status: developed
  rc_dynamics_api:
    doc:
      type: git
      url: https://github.com/roboception/rc_dynamics_api.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rc_dynamics_api-release.git
      version: 0.10.5-2
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/roboception/rc_dynamics_api.git
      version: master
    status: developed
  rc_genicam_api:
    doc:
      type: git
      url: https://github.com/roboception/rc_genicam_api.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rc_genicam_api-release.git
      version: 2.8.1-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/roboception/rc_genicam_api.git
      version: master
    status: developed
  rc_genicam_driver:
    doc:
      type: git
      url: https://github.com/roboception/rc_genicam_driver_ros2.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rc_genicam_driver_ros2-release.git
      version: 0.4.0-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/roboception/rc_genicam_driver_ros2.git
      version: master
    status: developed
  rc_reason_clients:
    doc:
      type: git
      url: https://github.com/roboception/rc_reason_clients_ros2.git
      version: master
    release:
      packages:
      - rc_reason_clients
      - rc_reason_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rc_reason_clients-release.git
      version: 0.5.0-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/roboception/rc_reason_clients_ros2.git
      version: master
    status: developed
  rcdiscover:
    doc:
      type: git
      url: https://github.com/roboception/rcdiscover.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rcdiscover-release.git
      version: 2.1.2-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/roboception/rcdiscover.git
      version: master
    status: developed
  rcl:
    doc:
      type: git
      url: https://github.com/ros2/rcl.git
      version: jazzy
    release:
      packages:
      - rcl
      - rcl_action
      - rcl_lifecycle
      - rcl_yaml_param_parser
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rcl-release.git
      version: 9.2.11-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/rcl.git
      version: jazzy
    status: maintained
  rcl_interfaces:
    doc:
      type: git
      url: https://github.com/ros2/rcl_interfaces.git
      version: jazzy
    release:
      packages:
      - action_msgs
      - builtin_interfaces
      - composition_interfaces
      - lifecycle_msgs
      - rcl_interfaces
      - rosgraph_msgs
      - service_msgs
      - statistics_msgs
      - test_msgs
      - type_description_interfaces
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rcl_interfaces-release.git
      version: 2.0.4-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/rcl_interfaces.git
      version: jazzy
    status: maintained
  rcl_logging:
    doc:
      type: git
      url: https://github.com/ros2/rcl_logging.git
      version: jazzy
    release:
      packages:
      - rcl_logging_interface
      - rcl_logging_noop
      - rcl_logging_spdlog
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rcl_logging-release.git
      version: 3.1.1-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/rcl_logging.git
      version: jazzy
    status: maintained
  rcl_logging_rcutils:
    doc:
      type: git
      url: https://github.com/sloretz/rcl_logging_rcutils.git
      version: master
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/sloretz/rcl_logging_rcutils.git
      version: master
    status: maintained
  rcl_logging_syslog:
    source:
      type: git
      url: https://github.com/fujitatomoya/rcl_logging_syslog.git
      version: jazzy
    status: maintained
  rclc:
    doc:
      type: git
      url: https://github.com/ros2/rclc.git
      version: jazzy
    release:
      packages:
      - rclc
      - rclc_examples
      - rclc_lifecycle
      - rclc_parameter
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rclc-release.git
      version: 6.1.2-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/rclc.git
      version: jazzy
    status: developed
  rclcpp:
    doc:
      type: git
      url: https://github.com/ros2/rclcpp.git
      version: jazzy
    release:
      packages:
      - rclcpp
      - rclcpp_action
      - rclcpp_components
      - rclcpp_lifecycle
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rclcpp-release.git
      version: 28.1.21-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/rclcpp.git
      version: jazzy
    status: maintained
  rclgd:
    release:
      packages:
      - colcon_rclgd
      - rclgd
      - rclgd_cli
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/Ozuba/rclgd-release.git
      version: 2.1.0-3
  rclpy:
    doc:
      type: git
      url: https://github.com/ros2/rclpy.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rclpy-release.git
      version: 7.1.11-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/rclpy.git
      version: jazzy
    status: maintained
  rcpputils:
    doc:
      type: git
      url: https://github.com/ros2/rcpputils.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rcpputils-release.git
      version: 2.11.4-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/rcpputils.git
      version: jazzy
    status: developed
  rcss3d_agent:
    doc:
      type: git
      url: https://github.com/ros-sports/rcss3d_agent.git
      version: rolling
    release:
      packages:
      - rcss3d_agent
      - rcss3d_agent_basic
      - rcss3d_agent_msgs
      - rcss3d_agent_msgs_to_soccer_interfaces
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rcss3d_agent-release.git
      version: 0.4.1-4
    source:
      type: git
      url: https://github.com/ros-sports/rcss3d_agent.git
      version: rolling
    status: developed
  rcss3d_nao:
    doc:
      type: git
      url: https://github.com/ros-sports/rcss3d_nao.git
      version: rolling
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rcss3d_nao-release.git
      version: 1.2.0-3
    source:
      type: git
      url: https://github.com/ros-sports/rcss3d_nao.git
      version: rolling
    status: developed
  rcutils:
    doc:
      type: git
      url: https://github.com/ros2/rcutils.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rcutils-release.git
      version: 6.7.6-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/rcutils.git
      version: jazzy
    status: maintained
  rdl:
    release:
      packages:
      - rdl
      - rdl_benchmark
      - rdl_dynamics
      - rdl_urdfreader
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/jlack1987/rdl-release.git
      version: 6.0.0-1
    status: maintained
  reach:
    source:
      type: git
      url: https://github.com/ros-industrial/reach.git
      version: master
  reach_ros:
    source:
      type: git
      url: https://github.com/ros-industrial/reach_ros2.git
      version: master
  realsense2_camera:
    doc:
      type: git
      url: https://github.com/IntelRealSense/realsense-ros.git
      version: ros2-master
    release:
      packages:
      - realsense2_camera
      - realsense2_camera_msgs
      - realsense2_description
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/realsense-ros-release.git
      version: 4.58.3-1
    source:
      test_pull_requests: false
      type: git
      url: https://github.com/IntelRealSense/realsense-ros.git
      version: ros2-master
    status: developed
  realtime_support:
    doc:
      type: git
      url: https://github.com/ros2/realtime_support.git
      version: jazzy
    release:
      packages:
      - rttest
      - tlsf_cpp
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/realtime_support-release.git
      version: 0.17.1-3
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/realtime_support.git
      version: jazzy
    status: maintained
  realtime_tools:
    doc:
      type: git
      url: https://github.com/ros-controls/realtime_tools.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/realtime_tools-release.git
      version: 3.11.0-1
    source:
      type: git
      url: https://github.com/ros-controls/realtime_tools.git
      version: jazzy
    status: maintained
  reductstore_agent:
    doc:
      type: git
      url: https://github.com/reductstore/reductstore_agent.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/reductstore_agent-release.git
      version: 0.2.0-1
    source:
      type: git
      url: https://github.com/reductstore/reductstore_agent.git
      version: main
    status: developed
  replay_testing:
    doc:
      type: git
      url: https://github.com/polymathrobotics/replay_testing.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/replay_testing-release.git
      version: 0.0.4-1
    source:
      type: git
      url: https://github.com/polymathrobotics/replay_testing.git
      version: main
    status: developed
  resource_retriever:
    doc:
      type: git
      url: https://github.com/ros/resource_retriever.git
      version: jazzy
    release:
      packages:
      - libcurl_vendor
      - resource_retriever
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/resource_retriever-release.git
      version: 3.4.4-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros/resource_retriever.git
      version: jazzy
    status: maintained
  rig_reconfigure:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rig_reconfigure-release.git
      version: 1.6.1-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/teamspatzenhirn/rig_reconfigure.git
      version: master
    status: developed
  rko_lio:
    doc:
      type: git
      url: https://github.com/PRBonn/rko_lio.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rko_lio-release.git
      version: 0.3.2-1
    source:
      type: git
      url: https://github.com/PRBonn/rko_lio.git
      version: master
    status: developed
  rmf_api_msgs:
    doc:
      type: git
      url: https://github.com/open-rmf/rmf_api_msgs.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rmf_api_msgs-release.git
      version: 0.3.1-1
    source:
      type: git
      url: https://github.com/open-rmf/rmf_api_msgs.git
      version: jazzy
    status: developed
  rmf_battery:
    doc:
      type: git
      url: https://github.com/open-rmf/rmf_battery.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rmf_battery-release.git
      version: 0.3.1-1
    source:
      type: git
      url: https://github.com/open-rmf/rmf_battery.git
      version: jazzy
    status: developed
  rmf_building_map_msgs:
    doc:
      type: git
      url: https://github.com/open-rmf/rmf_building_map_msgs.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rmf_building_map_msgs-release.git
      version: 1.4.1-1
    source:
      type: git
      url: https://github.com/open-rmf/rmf_building_map_msgs.git
      version: jazzy
    status: developed
  rmf_demos:
    doc:
      type: git
      url: https://github.com/open-rmf/rmf_demos.git
      version: jazzy
    release:
      packages:
      - rmf_demos_assets
      - rmf_demos_bridges
      - rmf_demos_fleet_adapter
      - rmf_demos_tasks
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rmf_demos-release.git
      version: 2.3.0-1
    source:
      type: git
      url: https://github.com/open-rmf/rmf_demos.git
      version: jazzy
    status: developed
  rmf_internal_msgs:
    doc:
      type: git
      url: https://github.com/open-rmf/rmf_internal_msgs.git
      version: jazzy
    release:
      packages:
      - rmf_charger_msgs
      - rmf_dispenser_msgs
      - rmf_door_msgs
      - rmf_fleet_msgs
      - rmf_ingestor_msgs
      - rmf_lift_msgs
      - rmf_obstacle_msgs
      - rmf_scheduler_msgs
      - rmf_site_map_msgs
      - rmf_task_msgs
      - rmf_traffic_msgs
      - rmf_workcell_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rmf_internal_msgs-release.git
      version: 3.3.1-1
    source:
      type: git
      url: https://github.com/open-rmf/rmf_internal_msgs.git
      version: jazzy
    status: developed
  rmf_ros2:
    doc:
      type: git
      url: https://github.com/open-rmf/rmf_ros2.git
      version: jazzy
    release:
      packages:
      - rmf_charging_schedule
      - rmf_fleet_adapter
      - rmf_fleet_adapter_python
      - rmf_task_ros2
      - rmf_traffic_ros2
      - rmf_websocket
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rmf_ros2-release.git
      version: 2.7.2-1
    source:
      type: git
      url: https://github.com/open-rmf/rmf_ros2.git
      version: jazzy
    status: developed
  rmf_simulation:
    doc:
      type: git
      url: https://github.com/open-rmf/rmf_simulation.git
      version: jazzy
    release:
      packages:
      - rmf_building_sim_gz_plugins
      - rmf_robot_sim_common
      - rmf_robot_sim_gz_plugins
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rmf_simulation-release.git
      version: 2.3.3-1
    source:
      type: git
      url: https://github.com/open-rmf/rmf_simulation.git
      version: jazzy
    status: developed
  rmf_task:
    doc:
      type: git
      url: https://github.com/open-rmf/rmf_task.git
      version: jazzy
    release:
      packages:
      - rmf_task
      - rmf_task_sequence
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rmf_task-release.git
      version: 2.5.1-1
    source:
      type: git
      url: https://github.com/open-rmf/rmf_task.git
      version: jazzy
    status: developed
  rmf_traffic:
    doc:
      type: git
      url: https://github.com/open-rmf/rmf_traffic.git
      version: jazzy
    release:
      packages:
      - rmf_traffic
      - rmf_traffic_examples
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rmf_traffic-release.git
      version: 3.3.3-1
    source:
      type: git
      url: https://github.com/open-rmf/rmf_traffic.git
      version: jazzy
    status: developed
  rmf_traffic_editor:
    doc:
      type: git
      url: https://github.com/open-rmf/rmf_traffic_editor.git
      version: jazzy
    release:
      packages:
      - rmf_building_map_tools
      - rmf_traffic_editor
      - rmf_traffic_editor_assets
      - rmf_traffic_editor_test_maps
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rmf_traffic_editor-release.git
      version: 1.9.2-1
    source:
      type: git
      url: https://github.com/open-rmf/rmf_traffic_editor.git
      version: jazzy
    status: developed
  rmf_utils:
    doc:
      type: git
      url: https://github.com/open-rmf/rmf_utils.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rmf_utils-release.git
      version: 1.6.2-1
    source:
      type: git
      url: https://github.com/open-rmf/rmf_utils.git
      version: jazzy
    status: developed
  rmf_variants:
    doc:
      type: git
      url: https://github.com/open-rmf/rmf_variants.git
      version: jazzy
    release:
      packages:
      - rmf_dev
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rmf_variants-release.git
      version: 0.1.0-1
    source:
      type: git
      url: https://github.com/open-rmf/rmf_variants.git
      version: jazzy
    status: developed
  rmf_visualization:
    doc:
      type: git
      url: https://github.com/open-rmf/rmf_visualization.git
      version: jazzy
    release:
      packages:
      - rmf_visualization
      - rmf_visualization_building_systems
      - rmf_visualization_fleet_states
      - rmf_visualization_floorplans
      - rmf_visualization_navgraphs
      - rmf_visualization_obstacles
      - rmf_visualization_rviz2_plugins
      - rmf_visualization_schedule
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rmf_visualization-release.git
      version: 2.3.2-1
    source:
      type: git
      url: https://github.com/open-rmf/rmf_visualization.git
      version: jazzy
    status: developed
  rmf_visualization_msgs:
    doc:
      type: git
      url: https://github.com/open-rmf/rmf_visualization_msgs.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rmf_visualization_msgs-release.git
      version: 1.4.1-1
    source:
      type: git
      url: https://github.com/open-rmf/rmf_visualization_msgs.git
      version: jazzy
    status: developed
  rmw:
    doc:
      type: git
      url: https://github.com/ros2/rmw.git
      version: jazzy
    release:
      packages:
      - rmw
      - rmw_implementation_cmake
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rmw-release.git
      version: 7.3.3-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/rmw.git
      version: jazzy
    status: maintained
  rmw_connextdds:
    doc:
      type: git
      url: https://github.com/ros2/rmw_connextdds.git
      version: jazzy
    release:
      packages:
      - rmw_connextdds
      - rmw_connextdds_common
      - rti_connext_dds_cmake_module
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rmw_connextdds-release.git
      version: 0.22.3-1
    source:
      type: git
      url: https://github.com/ros2/rmw_connextdds.git
      version: jazzy
    status: developed
  rmw_cyclonedds:
    doc:
      type: git
      url: https://github.com/ros2/rmw_cyclonedds.git
      version: jazzy
    release:
      packages:
      - rmw_cyclonedds_cpp
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rmw_cyclonedds-release.git
      version: 2.2.4-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/rmw_cyclonedds.git
      version: jazzy
    status: developed
  rmw_dds_common:
    doc:
      type: git
      url: https://github.com/ros2/rmw_dds_common.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rmw_dds_common-release.git
      version: 3.1.1-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/rmw_dds_common.git
      version: jazzy
    status: maintained
  rmw_desert:
    doc:
      type: git
      url: https://github.com/signetlabdei/rmw_desert.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rmw_desert-release.git
      version: 2.0.4-1
    source:
      type: git
      url: https://github.com/signetlabdei/rmw_desert.git
      version: jazzy
    status: maintained
  rmw_fastrtps:
    doc:
      type: git
      url: https://github.com/ros2/rmw_fastrtps.git
      version: jazzy
    release:
      packages:
      - rmw_fastrtps_cpp
      - rmw_fastrtps_dynamic_cpp
      - rmw_fastrtps_shared_cpp
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rmw_fastrtps-release.git
      version: 8.4.4-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/rmw_fastrtps.git
      version: jazzy
    status: developed
  rmw_gurumdds:
    doc:
      type: git
      url: https://github.com/ros2/rmw_gurumdds.git
      version: jazzy
    release:
      packages:
      - gurumdds_cmake_module
      - rmw_gurumdds_cpp
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rmw_gurumdds-release.git
      version: 5.0.0-2
    source:
      type: git
      url: https://github.com/ros2/rmw_gurumdds.git
      version: jazzy
    status: developed
  rmw_implementation:
    doc:
      type: git
      url: https://github.com/ros2/rmw_implementation.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rmw_implementation-release.git
      version: 2.15.6-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/rmw_implementation.git
      version: jazzy
    status: developed
  rmw_int2dds:
    doc:
      type: git
      url: https://github.com/IntellectusCorp/rmw_int2dds.git
      version: jazzy
    source:
      type: git
      url: https://github.com/IntellectusCorp/rmw_int2dds.git
      version: jazzy
    status: developed
  rmw_zenoh:
    doc:
      type: git
      url: https://github.com/ros2/rmw_zenoh.git
      version: jazzy
    release:
      packages:
      - rmw_zenoh_cpp
      - zenoh_cpp_vendor
      - zenoh_security_tools
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rmw_zenoh-release.git
      version: 0.2.10-1
    source:
      type: git
      url: https://github.com/ros2/rmw_zenoh.git
      version: jazzy
    status: developed
  roadmap_explorer:
    source:
      type: git
      url: https://github.com/suchetanrs/roadmap-explorer.git
      version: main
    status: developed
  roboplan:
    doc:
      type: git
      url: https://github.com/open-planning/roboplan.git
      version: main
    release:
      packages:
      - roboplan
      - roboplan_cartesian_planning
      - roboplan_example_models
      - roboplan_examples
      - roboplan_oink
      - roboplan_rrt
      - roboplan_simple_ik
      - roboplan_toppra
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/roboplan-release.git
      version: 0.6.1-1
    source:
      type: git
      url: https://github.com/open-planning/roboplan.git
      version: main
    status: developed
  roboplan_ros:
    doc:
      type: git
      url: https://github.com/open-planning/roboplan-ros.git
      version: main
    release:
      packages:
      - roboplan_ros_cpp
      - roboplan_ros_examples
      - roboplan_ros_franka
      - roboplan_ros_py
      - roboplan_ros_visualization
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/roboplan_ros-release.git
      version: 0.6.1-1
    source:
      type: git
      url: https://github.com/open-planning/roboplan-ros.git
      version: main
    status: developed
  robosoft_openai:
    doc:
      type: git
      url: https://github.com/robosoft-ai/robosoft_openai.git
      version: jazzy
    source:
      type: git
      url: https://github.com/robosoft-ai/robosoft_openai.git
      version: jazzy
    status: developed
  robot_calibration:
    doc:
      type: git
      url: https://github.com/mikeferguson/robot_calibration.git
      version: ros2
    release:
      packages:
      - robot_calibration
      - robot_calibration_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/robot_calibration-release.git
      version: 0.10.0-1
    source:
      type: git
      url: https://github.com/mikeferguson/robot_calibration.git
      version: ros2
    status: developed
  robot_localization:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/robot_localization-release.git
      version: 3.8.3-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/cra-ros-pkg/robot_localization.git
      version: jazzy-devel
    status: maintained
  robot_state_publisher:
    doc:
      type: git
      url: https://github.com/ros/robot_state_publisher.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/robot_state_publisher-release.git
      version: 3.3.4-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros/robot_state_publisher.git
      version: jazzy
    status: maintained
  robot_upstart:
    doc:
      type: git
      url: https://github.com/clearpathrobotics/robot_upstart.git
      version: foxy-devel
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/clearpath-gbp/robot_upstart-release.git
      version: 1.0.4-1
    source:
      type: git
      url: https://github.com/clearpathrobotics/robot_upstart.git
      version: foxy-devel
    status: developed
  robotis_interfaces:
    doc:
      type: git
      url: https://github.com/ROBOTIS-GIT/robotis_interfaces.git
      version: jazzy
    source:
      type: git
      url: https://github.com/ROBOTIS-GIT/robotis_interfaces.git
      version: jazzy
    status: developed
  robotraconteur:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/robotraconteur-release.git
      version: 1.2.8-1
    source:
      type: git
      url: https://github.com/robotraconteur/robotraconteur.git
      version: ros
    status: maintained
  robotraconteur_companion:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/robotraconteur_companion-release.git
      version: 0.4.3-2
    source:
      type: git
      url: https://github.com/robotraconteur/robotraconteur_companion.git
      version: ros
    status: maintained
  robstride_ros2:
    source:
      type: git
      url: https://github.com/s2015-turtle/robstride_ros2.git
      version: main
    status: maintained
  ros1_bridge:
    source:
      test_commits: false
      type: git
      url: https://github.com/ros2/ros1_bridge.git
      version: master
    status_description: Maintained in source form only since no ROS 1 packages available
      in Rolling
  ros2_canopen:
    doc:
      type: git
      url: https://github.com/ros-industrial/ros2_canopen.git
      version: master
    release:
      packages:
      - canopen
      - canopen_402_driver
      - canopen_base_driver
      - canopen_core
      - canopen_fake_slaves
      - canopen_interfaces
      - canopen_master_driver
      - canopen_proxy_driver
      - canopen_ros2_control
      - canopen_ros2_controllers
      - canopen_tests
      - canopen_utils
      - lely_core_libraries
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ros2_canopen-release.git
      version: 0.3.4-1
    source:
      type: git
      url: https://github.com/ros-industrial/ros2_canopen.git
      version: master
    status: developed
  ros2_cheese:
    doc:
      type: git
      url: https://github.com/HowardWhile/ros2_cheese.git
      version: jazzy
    release:
      packages:
      - cheese
      - cheese_interfaces
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/HowardWhile/ros2_cheese-release.git
      version: 0.1.1-1
    source:
      type: git
      url: https://github.com/HowardWhile/ros2_cheese.git
      version: jazzy
    status: developed
  ros2_control:
    doc:
      type: git
      url: https://github.com/ros-controls/ros2_control.git
      version: jazzy
    release:
      packages:
      - controller_interface
      - controller_manager
      - controller_manager_msgs
      - hardware_interface
      - hardware_interface_testing
      - joint_limits
      - ros2_control
      - ros2_control_test_assets
      - ros2controlcli
      - rqt_controller_manager
      - transmission_interface
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ros2_control-release.git
      version: 4.47.0-1
    source:
      type: git
      url: https://github.com/ros-controls/ros2_control.git
      version: jazzy
    status: developed
  ros2_control_cmake:
    doc:
      type: git
      url: https://github.com/ros-controls/ros2_control_cmake.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ros2_control_cmake-release.git
      version: 0.4.0-1
    source:
      type: git
      url: https://github.com/ros-controls/ros2_control_cmake.git
      version: jazzy
    status: developed
  ros2_controllers:
    doc:
      type: git
      url: https://github.com/ros-controls/ros2_controllers.git
      version: jazzy
    release:
      packages:
      - ackermann_steering_controller
      - admittance_controller
      - battery_state_broadcaster
      - bicycle_steering_controller
      - chained_filter_controller
      - diff_drive_controller
      - effort_controllers
      - force_torque_sensor_broadcaster
      - forward_command_controller
      - gpio_controllers
      - gps_sensor_broadcaster
      - gripper_controllers
      - imu_sensor_broadcaster
      - joint_state_broadcaster
      - joint_trajectory_controller
      - magnetometer_broadcaster
      - mecanum_drive_controller
      - motion_primitives_controllers
      - omni_wheel_drive_controller
      - parallel_gripper_controller
      - pid_controller
      - pose_broadcaster
      - position_controllers
      - range_sensor_broadcaster
      - ros2_controllers
      - ros2_controllers_test_nodes
      - rqt_joint_trajectory_controller
      - state_interfaces_broadcaster
      - steering_controllers_library
      - tricycle_controller
      - tricycle_steering_controller
      - velocity_controllers
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ros2_controllers-release.git
      version: 4.42.1-1
    source:
      type: git
      url: https://github.com/ros-controls/ros2_controllers.git
      version: jazzy
    status: developed
  ros2_eventdispatch:
    doc:
      type: git
      url: https://github.com/cyan-at/ros2_eventdispatch.git
      version: 0.2.25
    release:
      packages:
      - eventdispatch_python
      - eventdispatch_ros2
      - eventdispatch_ros2_interfaces
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ros2_eventdispatch-release.git
      version: 0.2.29-1
    source:
      type: git
      url: https://github.com/cyan-at/ros2_eventdispatch.git
      version: main
    status: developed
  ros2_fmt_logger:
    doc:
      type: git
      url: https://github.com/nobleo/ros2_fmt_logger.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ros2_fmt_logger-release.git
      version: 1.1.0-1
    source:
      type: git
      url: https://github.com/nobleo/ros2_fmt_logger.git
      version: main
    status: developed
  ros2_helper:
    doc:
      type: git
      url: https://github.com/codevilot/ros2-helper.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/codevilot/ros2-helper-release.git
      version: 0.1.3-1
    source:
      type: git
      url: https://github.com/codevilot/ros2-helper.git
      version: main
    status: maintained
  ros2_kortex:
    doc:
      type: git
      url: https://github.com/Kinovarobotics/ros2_kortex.git
      version: main
    release:
      packages:
      - kinova_gen3_6dof_robotiq_2f_85_moveit_config
      - kinova_gen3_7dof_robotiq_2f_85_moveit_config
      - kinova_gen3_lite_moveit_config
      - kortex_api
      - kortex_bringup
      - kortex_description
      - kortex_driver
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ros2_kortex-release.git
      version: 0.2.6-1
    source:
      type: git
      url: https://github.com/Kinovarobotics/ros2_kortex.git
      version: main
    status: developed
  ros2_medkit:
    doc:
      type: git
      url: https://github.com/selfpatch/ros2_medkit.git
      version: main
    release:
      packages:
      - ros2_medkit_action_status_bridge
      - ros2_medkit_beacon_common
      - ros2_medkit_cmake
      - ros2_medkit_diagnostic_bridge
      - ros2_medkit_fault_manager
      - ros2_medkit_fault_reporter
      - ros2_medkit_gateway
      - ros2_medkit_graph_provider
      - ros2_medkit_integration_tests
      - ros2_medkit_linux_introspection
      - ros2_medkit_log_bridge
      - ros2_medkit_msgs
      - ros2_medkit_param_beacon
      - ros2_medkit_serialization
      - ros2_medkit_sovd_service_interface
      - ros2_medkit_topic_beacon
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ros2_medkit-release.git
      version: 0.6.0-1
    source:
      type: git
      url: https://github.com/selfpatch/ros2_medkit.git
      version: main
    status: developed
  ros2_ouster_drivers:
    doc:
      type: git
      url: https://github.com/ros-drivers/ros2_ouster_drivers.git
      version: ros2
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros-drivers/ros2_ouster_drivers.git
      version: ros2
    status: maintained
  ros2_planning_system:
    doc:
      type: git
      url: https://github.com/PlanSys2/ros2_planning_system.git
      version: jazzy-devel
    release:
      packages:
      - plansys2_bringup
      - plansys2_bt_actions
      - plansys2_core
      - plansys2_domain_expert
      - plansys2_executor
      - plansys2_lifecycle_manager
      - plansys2_msgs
      - plansys2_pddl_parser
      - plansys2_planner
      - plansys2_popf_plan_solver
      - plansys2_problem_expert
      - plansys2_support_py
      - plansys2_terminal
      - plansys2_tests
      - plansys2_tools
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ros2_planning_system-release.git
      version: 2.0.18-1
    source:
      type: git
      url: https://github.com/PlanSys2/ros2_planning_system.git
      version: jazzy-devel
    status: developed
  ros2_robotiq_gripper:
    doc:
      type: git
      url: https://github.com/PickNikRobotics/ros2_robotiq_gripper.git
      version: main
    release:
      packages:
      - robotiq_controllers
      - robotiq_description
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ros2_robotiq_gripper-release.git
      version: 0.0.1-3
    source:
      type: git
      url: https://github.com/PickNikRobotics/ros2_robotiq_gripper.git
      version: main
    status: maintained
  ros2_snapshot:
    doc:
      type: git
      url: https://github.com/cnurobotics/ros2_snapshot.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ros2_snapshot-release.git
      version: 0.0.7-1
    source:
      type: git
      url: https://github.com/cnurobotics/ros2_snapshot.git
      version: jazzy
    status: developed
  ros2_socketcan:
    doc:
      type: git
      url: https://github.com/autowarefoundation/ros2_socketcan.git
      version: main
    release:
      packages:
      - ros2_socketcan
      - ros2_socketcan_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ros2_socketcan-release.git
      version: 1.3.0-1
    source:
      type: git
      url: https://github.com/autowarefoundation/ros2_socketcan.git
      version: main
    status: developed
  ros2_tracing:
    doc:
      type: git
      url: https://github.com/ros2/ros2_tracing.git
      version: jazzy
    release:
      packages:
      - lttngpy
      - ros2trace
      - tracetools
      - tracetools_launch
      - tracetools_read
      - tracetools_test
      - tracetools_trace
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ros2_tracing-release.git
      version: 8.2.6-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/ros2_tracing.git
      version: jazzy
    status: developed
  ros2acceleration:
    doc:
      type: git
      url: https://github.com/ros-acceleration/ros2acceleration.git
      version: rolling
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ros2acceleration-release.git
      version: 0.5.1-4
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros-acceleration/ros2acceleration.git
      version: rolling
    status: developed
  ros2ai:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ros2ai-release.git
      version: 0.1.3-4
    source:
      type: git
      url: https://github.com/fujitatomoya/ros2ai.git
      version: rolling
    status: developed
  ros2cli:
    doc:
      type: git
      url: https://github.com/ros2/ros2cli.git
      version: jazzy
    release:
      packages:
      - ros2action
      - ros2cli
      - ros2cli_test_interfaces
      - ros2component
      - ros2doctor
      - ros2interface
      - ros2lifecycle
      - ros2lifecycle_test_fixtures
      - ros2multicast
      - ros2node
      - ros2param
      - ros2pkg
      - ros2run
      - ros2service
      - ros2topic
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ros2cli-release.git
      version: 0.32.11-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/ros2cli.git
      version: jazzy
    status: maintained
  ros2cli_common_extensions:
    doc:
      type: git
      url: https://github.com/ros2/ros2cli_common_extensions.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ros2cli_common_extensions-release.git
      version: 0.3.1-1
    source:
      type: git
      url: https://github.com/ros2/ros2cli_common_extensions.git
      version: jazzy
    status: maintained
  ros2launch_security:
    doc:
      type: git
      url: https://github.com/osrf/ros2launch_security.git
      version: main
    release:
      packages:
      - ros2launch_security
      - ros2launch_security_examples
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ros2launch_security-release.git
      version: 1.0.0-5
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/osrf/ros2launch_security.git
      version: main
    status: maintained
  ros_babel_fish:
    doc:
      type: git
      url: https://github.com/LOEWE-emergenCITY/ros2_babel_fish.git
      version: jazzy
    release:
      packages:
      - ros_babel_fish
      - ros_babel_fish_test_msgs
      - ros_babel_fish_tools
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ros_babel_fish-release.git
      version: 2.26.40-1
    source:
      type: git
      url: https://github.com/LOEWE-emergenCITY/ros2_babel_fish.git
      version: jazzy
    status: maintained
  ros_babel_fish_test_msgs:
    doc:
      type: git
      url: https://github.com/LOEWE-emergenCITY/ros2_babel_fish.git
      version: jazzy
    source:
      type: git
      url: https://github.com/LOEWE-emergenCITY/ros2_babel_fish.git
      version: jazzy
    status: maintained
  ros_battery_monitoring:
    doc:
      type: git
      url: https://github.com/ipa320/ros_battery_monitoring.git
      version: main
    release:
      packages:
      - battery_state_rviz_overlay
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ros_battery_monitoring-release.git
      version: 1.2.0-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ipa320/ros_battery_monitoring.git
      version: main
    status: developed
  ros_canopen:
    release:
      packages:
      - can_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ros_canopen-release.git
      version: 2.0.0-6
    source:
      type: git
      url: https://github.com/ros-industrial/ros_canopen.git
      version: dashing-devel
    status: developed
  ros_environment:
    doc:
      type: git
      url: https://github.com/ros/ros_environment.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ros_environment-release.git
      version: 4.2.1-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros/ros_environment.git
      version: jazzy
    status: maintained
  ros_gz:
    doc:
      type: git
      url: https://github.com/gazebosim/ros_gz.git
      version: jazzy
    release:
      packages:
      - ros_gz
      - ros_gz_bridge
      - ros_gz_image
      - ros_gz_interfaces
      - ros_gz_sim
      - ros_gz_sim_demos
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ros_ign-release.git
      version: 1.0.23-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/gazebosim/ros_gz.git
      version: jazzy
    status: developed
  ros_image_to_qimage:
    doc:
      type: git
      url: https://github.com/ros-sports/ros_image_to_qimage.git
      version: rolling
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ros_image_to_qimage-release.git
      version: 0.4.1-4
    source:
      type: git
      url: https://github.com/ros-sports/ros_image_to_qimage.git
      version: rolling
    status: developed
  ros_industrial_cmake_boilerplate:
    doc:
      type: git
      url: https://github.com/ros-industrial/ros_industrial_cmake_boilerplate.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ros_industrial_cmake_boilerplate-release.git
      version: 0.7.5-1
    source:
      type: git
      url: https://github.com/ros-industrial/ros_industrial_cmake_boilerplate.git
      version: master
    status: maintained
  ros_snapd_interfaces:
    doc:
      type: git
      url: https://github.com/canonical/ros_snapd_interfaces.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ros_snapd_interfaces-release.git
      version: 0.0.1-1
    source:
      type: git
      url: https://github.com/canonical/ros_snapd_interfaces.git
      version: ros2
    status: maintained
  ros_testing:
    doc:
      type: git
      url: https://github.com/ros2/ros_testing.git
      version: jazzy
    release:
      packages:
      - ros2test
      - ros_testing
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ros_testing-release.git
      version: 0.6.1-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/ros_testing.git
      version: jazzy
    status: maintained
  ros_tutorials:
    doc:
      type: git
      url: https://github.com/ros/ros_tutorials.git
      version: jazzy
    release:
      packages:
      - turtlesim
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ros_tutorials-release.git
      version: 1.8.4-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros/ros_tutorials.git
      version: jazzy
    status: maintained
  ros_workspace:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ros_workspace-release.git
      version: 1.0.3-7
    source:
      type: git
      url: https://github.com/ros2/ros_workspace.git
      version: latest
    status: maintained
  rosbag2:
    doc:
      type: git
      url: https://github.com/ros2/rosbag2.git
      version: jazzy
    release:
      packages:
      - liblz4_vendor
      - mcap_vendor
      - ros2bag
      - rosbag2
      - rosbag2_compression
      - rosbag2_compression_zstd
      - rosbag2_cpp
      - rosbag2_examples_cpp
      - rosbag2_examples_py
      - rosbag2_interfaces
      - rosbag2_performance_benchmarking
      - rosbag2_performance_benchmarking_msgs
      - rosbag2_py
      - rosbag2_storage
      - rosbag2_storage_default_plugins
      - rosbag2_storage_mcap
      - rosbag2_storage_sqlite3
      - rosbag2_test_common
      - rosbag2_test_msgdefs
      - rosbag2_tests
      - rosbag2_transport
      - shared_queues_vendor
      - sqlite3_vendor
      - zstd_vendor
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rosbag2-release.git
      version: 0.26.11-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/rosbag2.git
      version: jazzy
    status: developed
  rosbag2_bag_v2:
    source:
      test_commits: false
      type: git
      url: https://github.com/ros2/rosbag2_bag_v2.git
      version: master
    status_description: Maintained in source form only since no ROS 1 packages available
      in Rolling
  rosbag2_broll:
    doc:
      type: git
      url: https://github.com/ros-tooling/rosbag2_broll.git
      version: main
    release:
      packages:
      - broll
      - rosbag2_storage_broll
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rosbag2_broll-release.git
      version: 0.1.0-1
    source:
      test_commits: false
      type: git
      url: https://github.com/ros-tooling/rosbag2_broll.git
      version: main
    status: developed
  rosbag2_to_video:
    doc:
      type: git
      url: https://github.com/fictionlab/rosbag2_to_video.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rosbag2_to_video-release.git
      version: 1.0.1-1
    source:
      type: git
      url: https://github.com/fictionlab/rosbag2_to_video.git
      version: ros2
    status: maintained
  rosbag_timing_inspector:
    doc:
      type: git
      url: https://github.com/MOLAorg/rosbag_timing_inspector.git
      version: develop
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rosbag_timing_inspector-release.git
      version: 1.0.1-1
    source:
      type: git
      url: https://github.com/MOLAorg/rosbag_timing_inspector.git
      version: develop
    status: developed
  rosbot_mavlink_bridge:
    doc:
      type: git
      url: https://github.com/husarion/rosbot-firmware.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/husarion/rosbot_mavlink_bridge-release.git
      version: 2.0.1-1
    source:
      type: git
      url: https://github.com/husarion/rosbot-firmware.git
      version: jazzy
    status: maintained
  rosbot_ros:
    doc:
      type: git
      url: https://github.com/husarion/rosbot_ros.git
      version: jazzy
    release:
      packages:
      - rosbot
      - rosbot_bringup
      - rosbot_controller
      - rosbot_description
      - rosbot_gazebo
      - rosbot_hardware_interfaces
      - rosbot_joy
      - rosbot_localization
      - rosbot_moveit
      - rosbot_utils
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rosbot_ros-release.git
      version: 1.1.1-1
    source:
      type: git
      url: https://github.com/husarion/rosbot_ros.git
      version: jazzy
    status: developed
  rosbridge_suite:
    doc:
      type: git
      url: https://github.com/RobotWebTools/rosbridge_suite.git
      version: jazzy
    release:
      packages:
      - rosapi
      - rosapi_msgs
      - rosbridge_library
      - rosbridge_msgs
      - rosbridge_server
      - rosbridge_suite
      - rosbridge_test_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rosbridge_suite-release.git
      version: 2.7.1-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/RobotWebTools/rosbridge_suite.git
      version: jazzy
    status: developed
  rosidl:
    doc:
      type: git
      url: https://github.com/ros2/rosidl.git
      version: jazzy
    release:
      packages:
      - rosidl_adapter
      - rosidl_cli
      - rosidl_cmake
      - rosidl_generator_c
      - rosidl_generator_cpp
      - rosidl_generator_type_description
      - rosidl_parser
      - rosidl_pycommon
      - rosidl_runtime_c
      - rosidl_runtime_cpp
      - rosidl_typesupport_interface
      - rosidl_typesupport_introspection_c
      - rosidl_typesupport_introspection_cpp
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rosidl-release.git
      version: 4.6.9-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/rosidl.git
      version: jazzy
    status: maintained
  rosidl_core:
    doc:
      type: git
      url: https://github.com/ros2/rosidl_core.git
      version: jazzy
    release:
      packages:
      - rosidl_core_generators
      - rosidl_core_runtime
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rosidl_core-release.git
      version: 0.2.1-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/rosidl_core.git
      version: jazzy
    status: maintained
  rosidl_dds:
    doc:
      type: git
      url: https://github.com/ros2/rosidl_dds.git
      version: jazzy
    release:
      packages:
      - rosidl_generator_dds_idl
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rosidl_dds-release.git
      version: 0.11.1-3
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/rosidl_dds.git
      version: jazzy
    status: maintained
  rosidl_defaults:
    doc:
      type: git
      url: https://github.com/ros2/rosidl_defaults.git
      version: jazzy
    release:
      packages:
      - rosidl_default_generators
      - rosidl_default_runtime
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rosidl_defaults-release.git
      version: 1.6.1-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/rosidl_defaults.git
      version: jazzy
    status: maintained
  rosidl_dynamic_typesupport:
    doc:
      type: git
      url: https://github.com/ros2/rosidl_dynamic_typesupport.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rosidl_dynamic_typesupport-release.git
      version: 0.1.2-3
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/rosidl_dynamic_typesupport.git
      version: jazzy
    status: maintained
  rosidl_dynamic_typesupport_fastrtps:
    doc:
      type: git
      url: https://github.com/ros2/rosidl_dynamic_typesupport_fastrtps.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rosidl_dynamic_typesupport_fastrtps-release.git
      version: 0.1.0-3
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/rosidl_dynamic_typesupport_fastrtps.git
      version: jazzy
    status: maintained
  rosidl_python:
    doc:
      type: git
      url: https://github.com/ros2/rosidl_python.git
      version: jazzy
    release:
      packages:
      - rosidl_generator_py
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rosidl_python-release.git
      version: 0.22.2-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/rosidl_python.git
      version: jazzy
    status: maintained
  rosidl_runtime_py:
    doc:
      type: git
      url: https://github.com/ros2/rosidl_runtime_py.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rosidl_runtime_py-release.git
      version: 0.13.2-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/rosidl_runtime_py.git
      version: jazzy
    status: maintained
  rosidl_rust:
    doc:
      type: git
      url: https://github.com/ros2-rust/rosidl_rust.git
      version: main
    release:
      packages:
      - rosidl_generator_rs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rosidl_rust-release.git
      version: 0.5.0-1
    source:
      type: git
      url: https://github.com/ros2-rust/rosidl_rust.git
      version: main
    status: developed
  rosidl_typesupport:
    doc:
      type: git
      url: https://github.com/ros2/rosidl_typesupport.git
      version: jazzy
    release:
      packages:
      - rosidl_typesupport_c
      - rosidl_typesupport_cpp
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rosidl_typesupport-release.git
      version: 3.2.3-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/rosidl_typesupport.git
      version: jazzy
    status: maintained
  rosidl_typesupport_fastrtps:
    doc:
      type: git
      url: https://github.com/ros2/rosidl_typesupport_fastrtps.git
      version: jazzy
    release:
      packages:
      - fastrtps_cmake_module
      - rosidl_typesupport_fastrtps_c
      - rosidl_typesupport_fastrtps_cpp
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rosidl_typesupport_fastrtps-release.git
      version: 3.6.4-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/rosidl_typesupport_fastrtps.git
      version: jazzy
    status: developed
  rosidlcpp:
    doc:
      type: git
      url: https://github.com/TonyWelte/rosidlcpp.git
      version: jazzy
    release:
      packages:
      - rosidlcpp
      - rosidlcpp_generator_c
      - rosidlcpp_generator_core
      - rosidlcpp_generator_cpp
      - rosidlcpp_generator_py
      - rosidlcpp_generator_type_description
      - rosidlcpp_parser
      - rosidlcpp_typesupport_c
      - rosidlcpp_typesupport_cpp
      - rosidlcpp_typesupport_fastrtps_c
      - rosidlcpp_typesupport_fastrtps_cpp
      - rosidlcpp_typesupport_introspection_c
      - rosidlcpp_typesupport_introspection_cpp
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rosidlcpp-release.git
      version: 0.5.0-1
    source:
      type: git
      url: https://github.com/Tonywelte/rosidlcpp.git
      version: jazzy
    status: developed
  rospy_message_converter:
    doc:
      type: git
      url: https://github.com/DFKI-NI/rospy_message_converter.git
      version: jazzy
    release:
      packages:
      - rclpy_message_converter
      - rclpy_message_converter_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rospy_message_converter-release.git
      version: 2.0.1-4
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/DFKI-NI/rospy_message_converter.git
      version: jazzy
    status: maintained
  rosx_introspection:
    doc:
      type: git
      url: https://github.com/facontidavide/rosx_introspection.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rosx_introspection-release.git
      version: 2.3.0-1
    source:
      type: git
      url: https://github.com/facontidavide/rosx_introspection.git
      version: master
    status: developed
  rot_conv_lib:
    release:
      packages:
      - rot_conv
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rot_conv_lib-release.git
      version: 1.1.0-4
    source:
      type: git
      url: https://github.com/AIS-Bonn/rot_conv_lib.git
      version: master
    status: maintained
  rplidar_driver:
    doc:
      type: git
      url: https://github.com/frozenreboot/rplidar_driver.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rplidar_driver-release.git
      version: 1.4.1-1
    source:
      type: git
      url: https://github.com/frozenreboot/rplidar_driver.git
      version: main
    status: maintained
  rplidar_ros:
    doc:
      type: git
      url: https://github.com/Slamtec/rplidar_ros.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rplidar_ros-release.git
      version: 2.1.0-4
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/Slamtec/rplidar_ros.git
      version: ros2
    status: developed
  rpyutils:
    doc:
      type: git
      url: https://github.com/ros2/rpyutils.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rpyutils-release.git
      version: 0.4.2-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/rpyutils.git
      version: jazzy
    status: developed
  rqml:
    doc:
      type: git
      url: https://github.com/StefanFabian/rqml.git
      version: rolling
    release:
      packages:
      - rqml
      - rqml_core
      - rqml_default_plugins
      - rqml_plugin_example
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rqml-release.git
      version: 3.26.42-1
    source:
      type: git
      url: https://github.com/StefanFabian/rqml.git
      version: rolling
    status: developed
  rqt:
    doc:
      type: git
      url: https://github.com/ros-visualization/rqt.git
      version: jazzy
    release:
      packages:
      - rqt
      - rqt_gui
      - rqt_gui_cpp
      - rqt_gui_py
      - rqt_py_common
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rqt-release.git
      version: 1.6.4-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros-visualization/rqt.git
      version: jazzy
    status: maintained
  rqt_action:
    doc:
      type: git
      url: https://github.com/ros-visualization/rqt_action.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rqt_action-release.git
      version: 2.2.1-1
    source:
      type: git
      url: https://github.com/ros-visualization/rqt_action.git
      version: jazzy
    status: maintained
  rqt_bag:
    doc:
      type: git
      url: https://github.com/ros-visualization/rqt_bag.git
      version: jazzy
    release:
      packages:
      - rqt_bag
      - rqt_bag_plugins
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rqt_bag-release.git
      version: 1.5.6-1
    source:
      type: git
      url: https://github.com/ros-visualization/rqt_bag.git
      version: jazzy
    status: maintained
  rqt_common_plugins:
    doc:
      type: git
      url: https://github.com/ros-visualization/rqt_common_plugins.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rqt_common_plugins-release.git
      version: 1.2.0-4
    source:
      type: git
      url: https://github.com/ros-visualization/rqt_common_plugins.git
      version: ros2
    status: maintained
  rqt_console:
    doc:
      type: git
      url: https://github.com/ros-visualization/rqt_console.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rqt_console-release.git
      version: 2.2.2-1
    source:
      type: git
      url: https://github.com/ros-visualization/rqt_console.git
      version: jazzy
    status: maintained
  rqt_dotgraph:
    doc:
      type: git
      url: https://github.com/niwcpac/rqt_dotgraph.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rqt_dotgraph-release.git
      version: 0.0.5-1
    source:
      type: git
      url: https://github.com/niwcpac/rqt_dotgraph.git
      version: main
    status: maintained
  rqt_gauges:
    doc:
      type: git
      url: https://github.com/ToyotaResearchInstitute/gauges2.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rqt_gauges-release.git
      version: 0.0.3-2
    source:
      type: git
      url: https://github.com/ToyotaResearchInstitute/gauges2.git
      version: main
    status: maintained
  rqt_graph:
    doc:
      type: git
      url: https://github.com/ros-visualization/rqt_graph.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rqt_graph-release.git
      version: 1.5.6-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros-visualization/rqt_graph.git
      version: jazzy
    status: maintained
  rqt_image_overlay:
    doc:
      type: git
      url: https://github.com/ros-sports/rqt_image_overlay.git
      version: jazzy
    release:
      packages:
      - rqt_image_overlay
      - rqt_image_overlay_layer
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rqt_image_overlay-release.git
      version: 0.4.0-1
    source:
      type: git
      url: https://github.com/ros-sports/rqt_image_overlay.git
      version: jazzy
    status: developed
  rqt_image_view:
    doc:
      type: git
      url: https://github.com/ros-visualization/rqt_image_view.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rqt_image_view-release.git
      version: 1.3.0-2
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros-visualization/rqt_image_view.git
      version: jazzy
    status: maintained
  rqt_lifecycle_manager:
    doc:
      type: git
      url: https://github.com/ajtudela/rqt_lifecycle_manager.git
      version: jazzy
    source:
      type: git
      url: https://github.com/ajtudela/rqt_lifecycle_manager.git
      version: jazzy
    status: maintained
  rqt_moveit:
    doc:
      type: git
      url: https://github.com/ros-visualization/rqt_moveit.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rqt_moveit-release.git
      version: 1.0.1-5
    source:
      type: git
      url: https://github.com/ros-visualization/rqt_moveit.git
      version: ros2
    status: maintained
  rqt_msg:
    doc:
      type: git
      url: https://github.com/ros-visualization/rqt_msg.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rqt_msg-release.git
      version: 1.5.3-1
    source:
      type: git
      url: https://github.com/ros-visualization/rqt_msg.git
      version: jazzy
    status: maintained
  rqt_plot:
    doc:
      type: git
      url: https://github.com/ros-visualization/rqt_plot.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rqt_plot-release.git
      version: 1.4.5-1
    source:
      type: git
      url: https://github.com/ros-visualization/rqt_plot.git
      version: jazzy
    status: maintained
  rqt_publisher:
    doc:
      type: git
      url: https://github.com/ros-visualization/rqt_publisher.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rqt_publisher-release.git
      version: 1.7.3-1
    source:
      type: git
      url: https://github.com/ros-visualization/rqt_publisher.git
      version: jazzy
    status: maintained
  rqt_py_console:
    doc:
      type: git
      url: https://github.com/ros-visualization/rqt_py_console.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rqt_py_console-release.git
      version: 1.2.3-1
    source:
      type: git
      url: https://github.com/ros-visualization/rqt_py_console.git
      version: jazzy
    status: maintained
  rqt_reconfigure:
    doc:
      type: git
      url: https://github.com/ros-visualization/rqt_reconfigure.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rqt_reconfigure-release.git
      version: 1.6.4-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros-visualization/rqt_reconfigure.git
      version: jazzy
    status: maintained
  rqt_robot_dashboard:
    doc:
      type: git
      url: https://github.com/ros-visualization/rqt_robot_dashboard.git
      version: ROS2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rqt_robot_dashboard-release.git
      version: 0.6.1-5
    source:
      type: git
      url: https://github.com/ros-visualization/rqt_robot_dashboard.git
      version: ROS2
    status: maintained
  rqt_robot_monitor:
    doc:
      type: git
      url: https://github.com/ros-visualization/rqt_robot_monitor.git
      version: dashing-devel
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rqt_robot_monitor-release.git
      version: 1.0.6-1
    source:
      type: git
      url: https://github.com/ros-visualization/rqt_robot_monitor.git
      version: dashing-devel
    status: maintained
  rqt_robot_steering:
    doc:
      type: git
      url: https://github.com/ros-visualization/rqt_robot_steering.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rqt_robot_steering-release.git
      version: 2.0.0-1
    source:
      type: git
      url: https://github.com/ros-visualization/rqt_robot_steering.git
      version: jazzy
    status: maintained
  rqt_runtime_monitor:
    doc:
      type: git
      url: https://github.com/ros-visualization/rqt_runtime_monitor.git
      version: rolling
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rqt_runtime_monitor-release.git
      version: 1.0.0-5
    source:
      type: git
      url: https://github.com/ros-visualization/rqt_runtime_monitor.git
      version: rolling
    status: maintained
  rqt_service_caller:
    doc:
      type: git
      url: https://github.com/ros-visualization/rqt_service_caller.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rqt_service_caller-release.git
      version: 1.2.2-1
    source:
      type: git
      url: https://github.com/ros-visualization/rqt_service_caller.git
      version: jazzy
    status: maintained
  rqt_shell:
    doc:
      type: git
      url: https://github.com/ros-visualization/rqt_shell.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rqt_shell-release.git
      version: 1.2.3-1
    source:
      type: git
      url: https://github.com/ros-visualization/rqt_shell.git
      version: jazzy
    status: maintained
  rqt_srv:
    doc:
      type: git
      url: https://github.com/ros-visualization/rqt_srv.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rqt_srv-release.git
      version: 1.2.3-1
    source:
      type: git
      url: https://github.com/ros-visualization/rqt_srv.git
      version: jazzy
    status: maintained
  rqt_tf_tree:
    doc:
      type: git
      url: https://github.com/ros-visualization/rqt_tf_tree.git
      version: humble
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rqt_tf_tree-release.git
      version: 1.1.1-1
    source:
      type: git
      url: https://github.com/ros-visualization/rqt_tf_tree.git
      version: humble
    status: maintained
  rqt_topic:
    doc:
      type: git
      url: https://github.com/ros-visualization/rqt_topic.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rqt_topic-release.git
      version: 1.7.5-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros-visualization/rqt_topic.git
      version: jazzy
    status: maintained
  rsl:
    doc:
      type: git
      url: https://github.com/PickNikRobotics/RSL.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/RSL-release.git
      version: 1.3.0-1
    source:
      type: git
      url: https://github.com/PickNikRobotics/RSL.git
      version: main
    status: developed
  rslidar_msg:
    doc:
      type: git
      url: https://github.com/RoboSense-LiDAR/rslidar_msg.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rslidar_msg-release.git
      version: 0.0.0-1
    source:
      type: git
      url: https://github.com/RoboSense-LiDAR/rslidar_msg.git
      version: master
    status: maintained
  rslidar_sdk:
    doc:
      type: git
      url: https://github.com/RoboSense-LiDAR/rslidar_sdk.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rslidar_sdk-release.git
      version: 1.5.16-1
    source:
      type: git
      url: https://github.com/RoboSense-LiDAR/rslidar_sdk.git
      version: main
    status: maintained
  rt_manipulators_cpp:
    doc:
      type: git
      url: https://github.com/rt-net/rt_manipulators_cpp.git
      version: ros2
    release:
      packages:
      - rt_manipulators_cpp
      - rt_manipulators_examples
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rt_manipulators_cpp-release.git
      version: 1.1.0-1
    source:
      type: git
      url: https://github.com/rt-net/rt_manipulators_cpp.git
      version: ros2
    status: maintained
  rt_usb_9axisimu_driver:
    doc:
      type: git
      url: https://github.com/rt-net/rt_usb_9axisimu_driver.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rt_usb_9axisimu_driver-release.git
      version: 3.0.0-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/rt-net/rt_usb_9axisimu_driver.git
      version: jazzy
    status: maintained
  rtabmap:
    doc:
      type: git
      url: https://github.com/introlab/rtabmap.git
      version: jazzy-devel
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rtabmap-release.git
      version: 0.23.7-1
    source:
      type: git
      url: https://github.com/introlab/rtabmap.git
      version: jazzy-devel
    status: maintained
  rtabmap_ros:
    doc:
      type: git
      url: https://github.com/introlab/rtabmap_ros.git
      version: jazzy-devel
    release:
      packages:
      - rtabmap_conversions
      - rtabmap_costmap_plugins
      - rtabmap_demos
      - rtabmap_examples
      - rtabmap_launch
      - rtabmap_msgs
      - rtabmap_odom
      - rtabmap_python
      - rtabmap_ros
      - rtabmap_rviz_plugins
      - rtabmap_slam
      - rtabmap_sync
      - rtabmap_util
      - rtabmap_viz
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/introlab/rtabmap_ros-release.git
      version: 0.23.7-1
    source:
      type: git
      url: https://github.com/introlab/rtabmap_ros.git
      version: jazzy-devel
    status: maintained
  rtcm_msgs:
    doc:
      type: git
      url: https://github.com/tilk/rtcm_msgs.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rtcm_msgs-release.git
      version: 1.1.6-4
    source:
      type: git
      url: https://github.com/tilk/rtcm_msgs.git
      version: master
    status: maintained
  rtest:
    doc:
      type: git
      url: https://github.com/Beam-and-Spyrosoft/rtest.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rtest-release.git
      version: 0.2.2-1
    source:
      type: git
      url: https://github.com/Beam-and-Spyrosoft/rtest.git
      version: jazzy
    status: developed
    status_description: Rtest is work-in-progress. Help wanted!
  rtsp_image_transport:
    doc:
      type: git
      url: https://github.com/fkie/rtsp_image_transport.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rtsp_image_transport-release.git
      version: 2.0.2-1
    source:
      type: git
      url: https://github.com/fkie/rtsp_image_transport.git
      version: ros2
    status: maintained
  ruckig:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ruckig-release.git
      version: 0.9.2-5
    source:
      type: git
      url: https://github.com/pantor/ruckig.git
      version: main
    status: developed
  rviz:
    doc:
      type: git
      url: https://github.com/ros2/rviz.git
      version: jazzy
    release:
      packages:
      - rviz2
      - rviz_assimp_vendor
      - rviz_common
      - rviz_default_plugins
      - rviz_ogre_vendor
      - rviz_rendering
      - rviz_rendering_tests
      - rviz_visual_testing_framework
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rviz-release.git
      version: 14.1.23-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/rviz.git
      version: jazzy
    status: maintained
  rviz_2d_overlay_plugins:
    doc:
      type: git
      url: https://github.com/teamspatzenhirn/rviz_2d_overlay_plugins.git
      version: main
    release:
      packages:
      - rviz_2d_overlay_msgs
      - rviz_2d_overlay_plugins
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rviz_2d_overlay_plugins-release.git
      version: 1.4.2-1
    source:
      type: git
      url: https://github.com/teamspatzenhirn/rviz_2d_overlay_plugins.git
      version: main
    status: maintained
  rviz_satellite:
    doc:
      type: git
      url: https://github.com/nobleo/rviz_satellite.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rviz_satellite-release.git
      version: 4.3.1-1
    source:
      type: git
      url: https://github.com/nobleo/rviz_satellite.git
      version: main
    status: maintained
  rviz_splat:
    source:
      type: git
      url: https://github.com/splat-ros/RVizSplat.git
      version: main
    status: developed
  rviz_visual_tools:
    doc:
      type: git
      url: https://github.com/PickNikRobotics/rviz_visual_tools.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/rviz_visual_tools-release.git
      version: 4.2.0-1
    source:
      type: git
      url: https://github.com/PickNikRobotics/rviz_visual_tools.git
      version: ros2
    status: maintained
  sbg_driver:
    doc:
      type: git
      url: https://github.com/SBG-Systems/sbg_ros2.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/SBG-Systems/sbg_ros2-release.git
      version: 3.4.0-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/SBG-Systems/sbg_ros2.git
      version: master
    status: developed
  scan_2d_merger:
    doc:
      type: git
      url: https://github.com/ali-pahlevani/2D_Scan_Merger_ROS2.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ali-pahlevani/2D_Scan_Merger_ROS2-release.git
      version: 2.1.0-1
    source:
      type: git
      url: https://github.com/ali-pahlevani/2D_Scan_Merger_ROS2.git
      version: main
    status: developed
  scan_detection_fusion:
    doc:
      type: git
      url: https://github.com/HexboxRC/scan_detection_fusion.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/HexboxRC/scan_detection_fusion-release.git
      version: 0.1.0-2
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/HexboxRC/scan_detection_fusion.git
      version: main
    status: developed
  scenario_execution:
    doc:
      type: git
      url: https://github.com/cps-test-lab/scenario-execution.git
      version: main
    release:
      packages:
      - scenario_execution
      - scenario_execution_control
      - scenario_execution_coverage
      - scenario_execution_dataops
      - scenario_execution_gazebo
      - scenario_execution_interfaces
      - scenario_execution_nav2
      - scenario_execution_network
      - scenario_execution_os
      - scenario_execution_ros
      - scenario_execution_rviz
      - scenario_execution_sim
      - scenario_execution_x11
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/scenario_execution-release.git
      version: 1.4.0-1
    source:
      type: git
      url: https://github.com/IntelLabs/scenario_execution.git
      version: jazzy
    status: developed
  sdformat_urdf:
    doc:
      type: git
      url: https://github.com/ros/sdformat_urdf.git
      version: jazzy
    release:
      packages:
      - sdformat_test_files
      - sdformat_urdf
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/sdformat_urdf-release.git
      version: 1.0.2-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros/sdformat_urdf.git
      version: jazzy
    status: maintained
  sdformat_vendor:
    doc:
      type: git
      url: https://github.com/gazebo-release/sdformat_vendor.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/sdformat_vendor-release.git
      version: 0.0.11-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/gazebo-release/sdformat_vendor.git
      version: jazzy
    status: maintained
  septentrio_gnss_driver:
    doc:
      type: git
      url: https://github.com/septentrio-gnss/septentrio_gnss_driver.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/septentrio_gnss_driver_ros2-release.git
      version: 1.4.8-2
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/septentrio-gnss/septentrio_gnss_driver.git
      version: master
    status: maintained
  sick_safetyscanners2:
    doc:
      type: git
      url: https://github.com/SICKAG/sick_safetyscanners2.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/sick_safetyscanners2-release.git
      version: 1.0.5-1
    source:
      type: git
      url: https://github.com/SICKAG/sick_safetyscanners2.git
      version: master
    status: developed
  sick_safetyscanners2_interfaces:
    doc:
      type: git
      url: https://github.com/SICKAG/sick_safetyscanners2_interfaces.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/sick_safetyscanners2_interfaces-release.git
      version: 1.0.1-1
    source:
      type: git
      url: https://github.com/SICKAG/sick_safetyscanners2_interfaces.git
      version: master
    status: developed
  sick_safetyscanners_base:
    doc:
      type: git
      url: https://github.com/SICKAG/sick_safetyscanners_base.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/sick_safetyscanners_base-release.git
      version: 1.0.4-1
    source:
      type: git
      url: https://github.com/SICKAG/sick_safetyscanners_base.git
      version: ros2
    status: developed
  sick_safevisionary_base:
    doc:
      type: git
      url: https://github.com/SICKAG/sick_safevisionary_base.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/sick_safevisionary_base-release.git
      version: 1.0.1-3
    source:
      type: git
      url: https://github.com/SICKAG/sick_safevisionary_base.git
      version: main
    status: developed
  sick_safevisionary_ros2:
    doc:
      type: git
      url: https://github.com/SICKAG/sick_safevisionary_ros2.git
      version: main
    release:
      packages:
      - sick_safevisionary_driver
      - sick_safevisionary_interfaces
      - sick_safevisionary_tests
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/sick_safevisionary_ros2-release.git
      version: 1.0.5-1
    source:
      type: git
      url: https://github.com/SICKAG/sick_safevisionary_ros2.git
      version: main
    status: developed
  sick_scan_xd:
    doc:
      type: git
      url: https://github.com/SICKAG/sick_scan_xd.git
      version: develop
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/sick_scan_xd-release.git
      version: 3.9.0-1
    source:
      type: git
      url: https://github.com/SICKAG/sick_scan_xd.git
      version: develop
    status: developed
  sicks300_ros2:
    doc:
      type: git
      url: https://github.com/ajtudela/sicks300_ros2.git
      version: jazzy
    status: maintained
  simple_actions:
    doc:
      type: git
      url: https://github.com/DLu/simple_actions.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/simple_actions-release.git
      version: 0.5.0-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/DLu/simple_actions.git
      version: main
    status: developed
  simple_grasping:
    doc:
      type: git
      url: https://github.com/mikeferguson/simple_grasping.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/simple_grasping-release.git
      version: 0.5.0-1
    source:
      type: git
      url: https://github.com/mikeferguson/simple_grasping.git
      version: jazzy
    status: developed
  simple_launch:
    doc:
      type: git
      url: https://github.com/oKermorgant/simple_launch.git
      version: 1.0.2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/simple_launch-release.git
      version: 1.11.4-1
    source:
      type: git
      url: https://github.com/oKermorgant/simple_launch.git
      version: devel
    status: maintained
  simple_term_menu_vendor:
    doc:
      type: git
      url: https://github.com/clearpathrobotics/simple-term-menu.git
      version: humble
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/clearpath-gbp/simple_term_menu_vendor-release.git
      version: 1.5.7-1
    source:
      type: git
      url: https://github.com/clearpathrobotics/simple-term-menu.git
      version: humble
    status: developed
  simulation_interfaces:
    doc:
      type: git
      url: https://github.com/ros-simulation/simulation_interfaces.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/simulation_interfaces-release.git
      version: 1.5.1-1
    source:
      type: git
      url: https://github.com/ros-simulation/simulation_interfaces.git
      version: main
    status: developed
  slam_toolbox:
    doc:
      type: git
      url: https://github.com/SteveMacenski/slam_toolbox.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/SteveMacenski/slam_toolbox-release.git
      version: 2.8.5-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/SteveMacenski/slam_toolbox.git
      version: jazzy
    status: maintained
  slg_msgs:
    doc:
      type: git
      url: https://github.com/ajtudela/slg_msgs.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/slg_msgs-release.git
      version: 3.9.2-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ajtudela/slg_msgs.git
      version: main
    status: maintained
  slider_publisher:
    doc:
      type: git
      url: https://github.com/oKermorgant/slider_publisher.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/slider_publisher-release.git
      version: 2.4.3-1
    source:
      type: git
      url: https://github.com/oKermorgant/slider_publisher.git
      version: ros2
    status: maintained
  smacc2:
    doc:
      type: git
      url: https://github.com/robosoft-ai/SMACC2.git
      version: jazzy
    release:
      packages:
      - smacc2
      - smacc2_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/robosoft-ai/SMACC2-release.git
      version: 3.1.0-2
    source:
      type: git
      url: https://github.com/robosoft-ai/SMACC2.git
      version: jazzy
    status: maintained
  smach:
    doc:
      type: git
      url: https://github.com/ros/executive_smach.git
      version: ros2
    release:
      packages:
      - executive_smach
      - smach
      - smach_msgs
      - smach_ros
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/executive_smach-release.git
      version: 3.0.3-3
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros/executive_smach.git
      version: ros2
    status: maintained
  snowbot_operating_system:
    doc:
      type: git
      url: https://github.com/PickNikRobotics/snowbot_operating_system.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/snowbot_release.git
      version: 0.1.2-5
    source:
      type: git
      url: https://github.com/PickNikRobotics/snowbot_operating_system.git
      version: ros2
    status: maintained
  so_arm_100:
    doc:
      type: git
      url: https://github.com/brukg/SO-100-arm.git
      version: main
    source:
      type: git
      url: https://github.com/brukg/SO-100-arm.git
      version: main
    status: developed
  so_arm_100_hardware:
    doc:
      type: git
      url: https://github.com/brukg/so_arm_100_hardware.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/brukg/so_arm_100_hardware-release.git
      version: 0.1.1-1
    source:
      type: git
      url: https://github.com/brukg/so_arm_100_hardware.git
      version: main
    status: developed
  soar_ros:
    doc:
      type: git
      url: https://github.com/THA-Embedded-Systems-Lab/soar_ros.git
      version: main
    status: maintained
  soccer_interfaces:
    doc:
      type: git
      url: https://github.com/ros-sports/soccer_interfaces.git
      version: rolling
    release:
      packages:
      - soccer_geometry_msgs
      - soccer_interfaces
      - soccer_model_msgs
      - soccer_vision_2d_msgs
      - soccer_vision_3d_msgs
      - soccer_vision_attribute_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/soccer_interfaces-release.git
      version: 1.0.0-2
    source:
      type: git
      url: https://github.com/ros-sports/soccer_interfaces.git
      version: rolling
    status: developed
  soccer_vision_3d_rviz_markers:
    doc:
      type: git
      url: https://github.com/ros-sports/soccer_vision_3d_rviz_markers.git
      version: rolling
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/soccer_vision_3d_rviz_markers-release.git
      version: 1.0.0-2
    source:
      type: git
      url: https://github.com/ros-sports/soccer_vision_3d_rviz_markers.git
      version: rolling
    status: developed
  socketcan_adapter:
    doc:
      type: git
      url: https://github.com/polymathrobotics/socketcan_adapter.git
      version: main
    source:
      type: git
      url: https://github.com/polymathrobotics/socketcan_adapter.git
      version: main
    status: maintained
  sol_vendor:
    doc:
      type: git
      url: https://github.com/OUXT-Polaris/sol_vendor.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/sol_vendor-release.git
      version: 0.0.3-5
    source:
      type: git
      url: https://github.com/OUXT-Polaris/sol_vendor.git
      version: main
    status: developed
  sophus:
    doc:
      type: git
      url: https://github.com/clalancette/sophus.git
      version: release/1.22.x
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/sophus-release.git
      version: 1.22.9102-2
    source:
      type: git
      url: https://github.com/clalancette/sophus.git
      version: release/1.22.x
    status: maintained
  spatio_temporal_voxel_layer:
    doc:
      type: git
      url: https://github.com/SteveMacenski/spatio_temporal_voxel_layer.git
      version: jazzy
    release:
      packages:
      - openvdb_vendor
      - spatio_temporal_voxel_layer
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/SteveMacenski/spatio_temporal_voxel_layer-release.git
      version: 2.5.5-1
    source:
      type: git
      url: https://github.com/SteveMacenski/spatio_temporal_voxel_layer.git
      version: jazzy
    status: maintained
  spdlog_vendor:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/spdlog_vendor-release.git
      version: 1.6.2-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/spdlog_vendor.git
      version: jazzy
    status: maintained
  splat_interfaces:
    source:
      type: git
      url: https://github.com/splat-ros/splat_interfaces.git
      version: main
    status: developed
  srdfdom:
    doc:
      type: git
      url: https://github.com/ros-planning/srdfdom.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/srdfdom-release.git
      version: 2.0.7-1
    source:
      type: git
      url: https://github.com/ros-planning/srdfdom.git
      version: ros2
    status: maintained
  sros2:
    doc:
      type: git
      url: https://github.com/ros2/sros2.git
      version: jazzy
    release:
      packages:
      - sros2
      - sros2_cmake
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/sros2-release.git
      version: 0.13.6-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/sros2.git
      version: jazzy
    status: developed
  steering_functions:
    doc:
      type: git
      url: https://github.com/hbanzhaf/steering_functions.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/steering_functions-release.git
      version: 0.3.0-1
    source:
      type: git
      url: https://github.com/hbanzhaf/steering_functions.git
      version: master
    status: maintained
  stomp:
    doc:
      type: git
      url: https://github.com/ros-industrial/stomp.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/stomp-release.git
      version: 0.1.2-4
    source:
      type: git
      url: https://github.com/ros-industrial/stomp.git
      version: main
    status: maintained
  swri_console:
    doc:
      type: git
      url: https://github.com/swri-robotics/swri_console.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/swri_console-release.git
      version: 2.3.0-1
    source:
      type: git
      url: https://github.com/swri-robotics/swri_console.git
      version: jazzy
    status: developed
  synapticon_ros2_control:
    doc:
      type: git
      url: https://github.com/synapticon/synapticon_ros2_control.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/synapticon/synapticon_ros2_control-release.git
      version: 0.2.0-1
    source:
      type: git
      url: https://github.com/synapticon/synapticon_ros2_control.git
      version: jazzy
    status: maintained
  sync_tooling_msgs:
    doc:
      type: git
      url: https://github.com/tier4/sync_tooling_msgs.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/sync_tooling_msgs-release.git
      version: 0.2.11-1
    source:
      type: git
      url: https://github.com/tier4/sync_tooling_msgs.git
      version: main
    status: developed
  synchros2:
    doc:
      type: git
      url: https://github.com/rai-opensource/synchros2.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/rai-opensource/synchros2-release.git
      version: 1.0.4-2
    source:
      type: git
      url: https://github.com/rai-opensource/synchros2.git
      version: main
    status: developed
  system_fingerprint:
    doc:
      type: git
      url: https://github.com/MetroRobots/ros_system_fingerprint.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ros_system_fingerprint-release.git
      version: 0.7.0-4
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/MetroRobots/ros_system_fingerprint.git
      version: ros2
    status: developed
  system_modes:
    doc:
      type: git
      url: https://github.com/micro-ROS/system_modes.git
      version: master
    release:
      packages:
      - launch_system_modes
      - system_modes
      - system_modes_examples
      - system_modes_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/system_modes-release.git
      version: 0.9.0-6
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/micro-ROS/system_modes.git
      version: master
    status: developed
  system_tests:
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/system_tests.git
      version: jazzy
    status: developed
  system_webview:
    doc:
      type: git
      url: https://github.com/namo-robotics/ros2_system_webview.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/system_webview-release.git
      version: 0.0.3-1
    source:
      type: git
      url: https://github.com/namo-robotics/ros2_system_webview.git
      version: main
    status: developed
  tango_icons_vendor:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/tango_icons_vendor-release.git
      version: 0.3.1-1
    source:
      type: git
      url: https://github.com/ros-visualization/tango_icons_vendor.git
      version: jazzy
    status: maintained
  tecgihan_driver:
    doc:
      type: git
      url: https://github.com/tecgihan/tecgihan_driver.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/tecgihan/tecgihan_driver-release.git
      version: 0.3.0-2
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/tecgihan/tecgihan_driver.git
      version: main
    status: developed
  teleop_tools:
    doc:
      type: git
      url: https://github.com/ros-teleop/teleop_tools.git
      version: master
    release:
      packages:
      - joy_teleop
      - key_teleop
      - mouse_teleop
      - teleop_tools
      - teleop_tools_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/teleop_tools-release.git
      version: 2.0.0-1
    source:
      type: git
      url: https://github.com/ros-teleop/teleop_tools.git
      version: master
    status: maintained
  teleop_twist_joy:
    doc:
      type: git
      url: https://github.com/ros2/teleop_twist_joy.git
      version: rolling
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/teleop_twist_joy-release.git
      version: 2.6.5-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/teleop_twist_joy.git
      version: rolling
    status: maintained
  teleop_twist_keyboard:
    doc:
      type: git
      url: https://github.com/ros2/teleop_twist_keyboard.git
      version: dashing
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/teleop_twist_keyboard-release.git
      version: 2.4.1-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/teleop_twist_keyboard.git
      version: dashing
    status: maintained
  tensorrt_cmake_module:
    doc:
      type: git
      url: https://github.com/tier4/tensorrt_cmake_module.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/tensorrt_cmake_module-release.git
      version: 0.0.5-1
    source:
      type: git
      url: https://github.com/tier4/tensorrt_cmake_module.git
      version: main
    status: maintained
  test_interface_files:
    doc:
      type: git
      url: https://github.com/ros2/test_interface_files.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/test_interface_files-release.git
      version: 0.11.1-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/test_interface_files.git
      version: jazzy
    status: maintained
  tf2_2d:
    doc:
      type: git
      url: https://github.com/locusrobotics/tf2_2d.git
      version: rolling
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/tf2_2d-release.git
      version: 1.4.1-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/locusrobotics/tf2_2d.git
      version: rolling
    status: maintained
  tf2_web_republisher:
    doc:
      type: git
      url: https://github.com/RobotWebTools/tf2_web_republisher.git
      version: ros2
    release:
      packages:
      - tf2_web_republisher
      - tf2_web_republisher_interfaces
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/tf2_web_republisher-release.git
      version: 1.0.0-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/RobotWebTools/tf2_web_republisher.git
      version: ros2
    status: maintained
  tf_namespace_bridge:
    doc:
      type: git
      url: https://github.com/husarion/tf_namespace_bridge.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/husarion/tf_namespace_bridge-release.git
      version: 0.1.0-1
    source:
      type: git
      url: https://github.com/husarion/tf_namespace_bridge.git
      version: jazzy
    status: maintained
  tf_transformations:
    doc:
      type: git
      url: https://github.com/DLu/tf_transformations.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/tf_transformations_release.git
      version: 1.1.1-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/DLu/tf_transformations.git
      version: main
    status: maintained
  tf_tree_terminal:
    doc:
      type: git
      url: https://github.com/Tanneguydv/tf_tree_terminal.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/tf_tree_terminal-release.git
      version: 2.0.0-3
    source:
      type: git
      url: https://github.com/Tanneguydv/tf_tree_terminal.git
      version: master
    status: developed
  tinyspline_vendor:
    doc:
      type: git
      url: https://github.com/wep21/tinyspline_vendor.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/tinyspline_vendor-release.git
      version: 0.6.1-1
    source:
      type: git
      url: https://github.com/wep21/tinyspline_vendor.git
      version: main
    status: maintained
  tinyxml2_vendor:
    doc:
      type: git
      url: https://github.com/ros2/tinyxml2_vendor.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/tinyxml2_vendor-release.git
      version: 0.9.2-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/tinyxml2_vendor.git
      version: jazzy
    status: maintained
  tinyxml_vendor:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/tinyxml_vendor-release.git
      version: 0.10.0-3
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/tinyxml_vendor.git
      version: rolling
    status: maintained
  tlsf:
    doc:
      type: git
      url: https://github.com/ros2/tlsf.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/tlsf-release.git
      version: 0.9.1-2
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/tlsf.git
      version: jazzy
    status: maintained
  tobas:
    source:
      type: git
      url: https://github.com/TobasFlightControl/tobas.git
      version: jazzy
    status: developed
  topic_based_hardware_interfaces:
    doc:
      type: git
      url: https://github.com/ros-controls/topic_based_hardware_interfaces.git
      version: main
    release:
      packages:
      - cm_topic_hardware_component
      - joint_state_topic_hardware_interface
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/topic_based_hardware-release.git
      version: 1.1.0-1
    source:
      type: git
      url: https://github.com/ros-controls/topic_based_hardware_interfaces.git
      version: main
    status: developed
  topic_tools:
    doc:
      type: git
      url: https://github.com/ros-tooling/topic_tools.git
      version: jazzy
    release:
      packages:
      - topic_tools
      - topic_tools_interfaces
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/topic_tools-release.git
      version: 1.3.4-1
    source:
      type: git
      url: https://github.com/ros-tooling/topic_tools.git
      version: jazzy
    status: developed
  toppra:
    doc:
      type: git
      url: https://github.com/hungpham2511/toppra.git
      version: develop
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/toppra-release.git
      version: 0.6.9-1
    source:
      type: git
      url: https://github.com/hungpham2511/toppra.git
      version: develop
    status: maintained
  trac_ik:
    doc:
      type: git
      url: https://github.com/traclabs/trac_ik.git
      version: jazzy
    release:
      packages:
      - trac_ik
      - trac_ik_kinematics_plugin
      - trac_ik_lib
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/trac_ik-release.git
      version: 2.0.2-1
    source:
      type: git
      url: https://github.com/traclabs/trac_ik.git
      version: jazzy
    status: developed
  tracetools_acceleration:
    doc:
      type: git
      url: https://github.com/ros-acceleration/tracetools_acceleration.git
      version: rolling
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/tracetools_acceleration-release.git
      version: 0.4.1-4
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros-acceleration/tracetools_acceleration.git
      version: rolling
    status: developed
  tracetools_analysis:
    doc:
      type: git
      url: https://github.com/ros-tracing/tracetools_analysis.git
      version: jazzy
    release:
      packages:
      - ros2trace_analysis
      - tracetools_analysis
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/tracetools_analysis-release.git
      version: 3.0.0-6
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros-tracing/tracetools_analysis.git
      version: jazzy
    status: developed
  trackdlo_perception:
    doc:
      type: git
      url: https://github.com/HayatoShimada/trackdlo_perception.git
      version: master
    release:
      packages:
      - trackdlo_bringup
      - trackdlo_core
      - trackdlo_msgs
      - trackdlo_segmentation
      - trackdlo_utils
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/HayatoShimada/trackdlo_perception-release.git
      version: 2.0.0-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/HayatoShimada/trackdlo_perception.git
      version: master
    status: developed
  transport_drivers:
    doc:
      type: git
      url: https://github.com/ros-drivers/transport_drivers.git
      version: main
    release:
      packages:
      - asio_cmake_module
      - io_context
      - serial_driver
      - udp_driver
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/transport_drivers-release.git
      version: 1.2.0-4
    source:
      type: git
      url: https://github.com/ros-drivers/transport_drivers.git
      version: main
    status: developed
  trimble_driver:
    source:
      type: git
      url: https://github.com/trimble-oss/trimble_driver_ros.git
      version: jazzy
    status: developed
  tsid:
    doc:
      type: git
      url: https://github.com/stack-of-tasks/tsid.git
      version: devel
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/tsid-release.git
      version: 1.10.0-1
    source:
      test_commits: false
      type: git
      url: https://github.com/stack-of-tasks/tsid.git
      version: devel
    status: maintained
  turbojpeg_compressed_image_transport:
    doc:
      type: git
      url: https://github.com/wep21/turbojpeg_compressed_image_transport.git
      version: rolling
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/turbojpeg_compressed_image_transport-release.git
      version: 0.2.1-5
    source:
      type: git
      url: https://github.com/wep21/turbojpeg_compressed_image_transport.git
      version: rolling
    status: maintained
  turtle_nest:
    doc:
      type: git
      url: https://github.com/Jannkar/turtle_nest.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/turtle_nest-release.git
      version: 1.2.1-1
    source:
      type: git
      url: https://github.com/Jannkar/turtle_nest.git
      version: main
    status: developed
  turtlebot3:
    doc:
      type: git
      url: https://github.com/ROBOTIS-GIT/turtlebot3.git
      version: jazzy
    release:
      packages:
      - turtlebot3
      - turtlebot3_bringup
      - turtlebot3_cartographer
      - turtlebot3_description
      - turtlebot3_example
      - turtlebot3_navigation2
      - turtlebot3_node
      - turtlebot3_teleop
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/turtlebot3-release.git
      version: 2.3.6-1
    source:
      type: git
      url: https://github.com/ROBOTIS-GIT/turtlebot3.git
      version: jazzy
    status: developed
  turtlebot3_applications:
    doc:
      type: git
      url: https://github.com/ROBOTIS-GIT/turtlebot3_applications.git
      version: jazzy
    release:
      packages:
      - turtlebot3_applications
      - turtlebot3_aruco_tracker
      - turtlebot3_automatic_parking
      - turtlebot3_automatic_parking_vision
      - turtlebot3_follower
      - turtlebot3_panorama
      - turtlebot3_yolo_object_detection
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/turtlebot3_applications-release.git
      version: 1.3.3-1
    source:
      type: git
      url: https://github.com/ROBOTIS-GIT/turtlebot3_applications.git
      version: jazzy
    status: developed
  turtlebot3_applications_msgs:
    doc:
      type: git
      url: https://github.com/ROBOTIS-GIT/turtlebot3_applications_msgs.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/turtlebot3_applications_msgs-release.git
      version: 1.0.1-1
    source:
      type: git
      url: https://github.com/ROBOTIS-GIT/turtlebot3_applications_msgs.git
      version: jazzy
    status: developed
  turtlebot3_autorace:
    doc:
      type: git
      url: https://github.com/ROBOTIS-GIT/turtlebot3_autorace.git
      version: jazzy
    release:
      packages:
      - turtlebot3_autorace
      - turtlebot3_autorace_camera
      - turtlebot3_autorace_detect
      - turtlebot3_autorace_mission
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/turtlebot3_autorace-release.git
      version: 1.2.2-1
    source:
      type: git
      url: https://github.com/ROBOTIS-GIT/turtlebot3_autorace.git
      version: jazzy
    status: developed
  turtlebot3_home_service_challenge:
    doc:
      type: git
      url: https://github.com/ROBOTIS-GIT/turtlebot3_home_service_challenge.git
      version: jazzy
    release:
      packages:
      - turtlebot3_home_service_challenge
      - turtlebot3_home_service_challenge_aruco
      - turtlebot3_home_service_challenge_core
      - turtlebot3_home_service_challenge_manipulator
      - turtlebot3_home_service_challenge_tools
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/turtlebot3_home_service_challenge-release.git
      version: 1.0.5-1
    source:
      type: git
      url: https://github.com/ROBOTIS-GIT/turtlebot3_home_service_challenge.git
      version: jazzy
    status: developed
  turtlebot3_machine_learning:
    doc:
      type: git
      url: https://github.com/ROBOTIS-GIT/turtlebot3_machine_learning.git
      version: jazzy
    source:
      type: git
      url: https://github.com/ROBOTIS-GIT/turtlebot3_machine_learning.git
      version: jazzy
    status: developed
  turtlebot3_manipulation:
    doc:
      type: git
      url: https://github.com/ROBOTIS-GIT/turtlebot3_manipulation.git
      version: jazzy
    release:
      packages:
      - turtlebot3_manipulation
      - turtlebot3_manipulation_bringup
      - turtlebot3_manipulation_cartographer
      - turtlebot3_manipulation_description
      - turtlebot3_manipulation_hardware
      - turtlebot3_manipulation_moveit_config
      - turtlebot3_manipulation_navigation2
      - turtlebot3_manipulation_teleop
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/turtlebot3_manipulation-release.git
      version: 2.2.1-1
    source:
      type: git
      url: https://github.com/ROBOTIS-GIT/turtlebot3_manipulation.git
      version: jazzy
    status: developed
  turtlebot3_msgs:
    doc:
      type: git
      url: https://github.com/ROBOTIS-GIT/turtlebot3_msgs.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/turtlebot3_msgs-release.git
      version: 2.4.0-1
    source:
      type: git
      url: https://github.com/ROBOTIS-GIT/turtlebot3_msgs.git
      version: jazzy
    status: developed
  turtlebot3_simulations:
    doc:
      type: git
      url: https://github.com/ROBOTIS-GIT/turtlebot3_simulations.git
      version: jazzy
    release:
      packages:
      - turtlebot3_fake_node
      - turtlebot3_gazebo
      - turtlebot3_simulations
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/turtlebot3_simulations-release.git
      version: 2.3.7-1
    source:
      type: git
      url: https://github.com/ROBOTIS-GIT/turtlebot3_simulations.git
      version: jazzy
    status: developed
  turtlebot4:
    doc:
      type: git
      url: https://github.com/turtlebot/turtlebot4.git
      version: jazzy
    release:
      packages:
      - turtlebot4_description
      - turtlebot4_msgs
      - turtlebot4_navigation
      - turtlebot4_node
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/turtlebot4-release.git
      version: 2.1.1-1
    source:
      type: git
      url: https://github.com/turtlebot/turtlebot4.git
      version: jazzy
    status: developed
  turtlebot4_desktop:
    doc:
      type: git
      url: https://github.com/turtlebot/turtlebot4_desktop.git
      version: jazzy
    release:
      packages:
      - turtlebot4_desktop
      - turtlebot4_viz
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/turtlebot4_desktop-release.git
      version: 2.0.1-1
    source:
      type: git
      url: https://github.com/turtlebot/turtlebot4_desktop.git
      version: jazzy
    status: developed
  turtlebot4_robot:
    doc:
      type: git
      url: https://github.com/turtlebot/turtlebot4_robot.git
      version: jazzy
    release:
      packages:
      - turtlebot4_base
      - turtlebot4_bringup
      - turtlebot4_diagnostics
      - turtlebot4_robot
      - turtlebot4_tests
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/turtlebot4_robot-release.git
      version: 2.0.1-2
    source:
      type: git
      url: https://github.com/turtlebot/turtlebot4_robot.git
      version: jazzy
    status: developed
  turtlebot4_setup:
    doc:
      type: git
      url: https://github.com/turtlebot/turtlebot4_setup.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/turtlebot4_setup-release.git
      version: 2.0.3-1
    source:
      type: git
      url: https://github.com/turtlebot/turtlebot4_setup.git
      version: jazzy
    status: developed
  turtlebot4_simulator:
    doc:
      type: git
      url: https://github.com/turtlebot/turtlebot4_simulator.git
      version: jazzy
    release:
      packages:
      - turtlebot4_gz_bringup
      - turtlebot4_gz_gui_plugins
      - turtlebot4_gz_toolbox
      - turtlebot4_simulator
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/turtlebot4_simulator-release.git
      version: 2.0.2-1
    source:
      type: git
      url: https://github.com/turtlebot/turtlebot4_simulator.git
      version: jazzy
    status: developed
  tuw_geometry:
    doc:
      type: git
      url: https://github.com/tuw-robotics/tuw_geometry.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/tuw_geometry-release.git
      version: 0.1.4-1
    source:
      type: git
      url: https://github.com/tuw-robotics/tuw_geometry.git
      version: ros2
    status: maintained
  tuw_msgs:
    doc:
      type: git
      url: https://github.com/tuw-robotics/tuw_msgs.git
      version: ros2
    release:
      packages:
      - tuw_airskin_msgs
      - tuw_geo_msgs
      - tuw_geometry_msgs
      - tuw_graph_msgs
      - tuw_msgs
      - tuw_multi_robot_msgs
      - tuw_nav_msgs
      - tuw_object_map_msgs
      - tuw_object_msgs
      - tuw_std_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/tuw_msgs-release.git
      version: 0.2.6-1
    source:
      type: git
      url: https://github.com/tuw-robotics/tuw_msgs.git
      version: ros2
    status: maintained
  tuw_robotics:
    doc:
      type: git
      url: https://github.com/tuw-robotics/tuw_robotics.git
      version: jazzy
    source:
      type: git
      url: https://github.com/tuw-robotics/tuw_robotics.git
      version: jazzy
    status: maintained
  tvm_vendor:
    doc:
      type: git
      url: https://github.com/autowarefoundation/tvm_vendor.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/tvm_vendor-release.git
      version: 0.9.1-4
    source:
      type: git
      url: https://github.com/autowarefoundation/tvm_vendor.git
      version: main
    status: maintained
  twist_mux:
    doc:
      type: git
      url: https://github.com/ros-teleop/twist_mux.git
      version: rolling
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/twist_mux-release.git
      version: 4.5.0-1
    source:
      type: git
      url: https://github.com/ros-teleop/twist_mux.git
      version: rolling
    status: maintained
  twist_mux_msgs:
    doc:
      type: git
      url: https://github.com/ros-teleop/twist_mux_msgs.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/twist_mux_msgs-release.git
      version: 3.0.1-3
    source:
      type: git
      url: https://github.com/ros-teleop/twist_mux_msgs.git
      version: master
    status: maintained
  twist_stamper:
    doc:
      type: git
      url: https://github.com/joshnewans/twist_stamper.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/twist_stamper-release.git
      version: 0.0.5-1
    source:
      type: git
      url: https://github.com/joshnewans/twist_stamper.git
      version: main
    status: maintained
  ublox:
    doc:
      type: git
      url: https://github.com/KumarRobotics/ublox.git
      version: ros2
    release:
      packages:
      - ublox
      - ublox_gps
      - ublox_msgs
      - ublox_serialization
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ublox-release.git
      version: 2.3.0-4
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/KumarRobotics/ublox.git
      version: ros2
    status: maintained
  ublox_dgnss:
    doc:
      type: git
      url: https://github.com/aussierobots/ublox_dgnss.git
      version: main
    release:
      packages:
      - ntrip_client_node
      - ublox_dgnss
      - ublox_dgnss_node
      - ublox_nav_sat_fix_hp_node
      - ublox_ubx_interfaces
      - ublox_ubx_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ublox_dgnss-release.git
      version: 0.7.4-1
    source:
      type: git
      url: https://github.com/aussierobots/ublox_dgnss.git
      version: main
    status: maintained
  udp_msgs:
    doc:
      type: git
      url: https://github.com/flynneva/udp_msgs.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/udp_msgs-release.git
      version: 0.0.5-1
    source:
      type: git
      url: https://github.com/flynneva/udp_msgs.git
      version: main
    status: maintained
  unbag:
    doc:
      type: git
      url: https://github.com/ika-rwth-aachen/ros2_unbag.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/unbag-release.git
      version: 1.3.1-1
    source:
      type: git
      url: https://github.com/ika-rwth-aachen/ros2_unbag.git
      version: main
    status: maintained
  uncrustify_vendor:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/uncrustify_vendor-release.git
      version: 3.0.1-1
    source:
      type: git
      url: https://github.com/ament/uncrustify_vendor.git
      version: jazzy
    status: maintained
  unique_identifier_msgs:
    doc:
      type: git
      url: https://github.com/ros2/unique_identifier_msgs.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/unique_identifier_msgs-release.git
      version: 2.5.1-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/unique_identifier_msgs.git
      version: jazzy
    status: maintained
  ur_client_library:
    doc:
      type: git
      url: https://github.com/UniversalRobots/Universal_Robots_Client_Library.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/Universal_Robots_Client_Library-release.git
      version: 2.14.1-1
    source:
      type: git
      url: https://github.com/UniversalRobots/Universal_Robots_Client_Library.git
      version: master
    status: developed
  ur_description:
    doc:
      type: git
      url: https://github.com/UniversalRobots/Universal_Robots_ROS2_Description.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ur_description-release.git
      version: 3.5.1-1
    source:
      type: git
      url: https://github.com/UniversalRobots/Universal_Robots_ROS2_Description.git
      version: jazzy
    status: developed
  ur_msgs:
    doc:
      type: git
      url: https://github.com/ros-industrial/ur_msgs.git
      version: humble
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ur_msgs-release.git
      version: 2.6.0-1
    source:
      type: git
      url: https://github.com/ros-industrial/ur_msgs.git
      version: humble-devel
    status: developed
  ur_robot_driver:
    doc:
      type: git
      url: https://github.com/UniversalRobots/Universal_Robots_ROS2_Driver.git
      version: jazzy
    release:
      packages:
      - ur
      - ur_calibration
      - ur_controllers
      - ur_dashboard_msgs
      - ur_moveit_config
      - ur_robot_driver
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/Universal_Robots_ROS2_Driver-release.git
      version: 3.8.0-1
    source:
      type: git
      url: https://github.com/UniversalRobots/Universal_Robots_ROS2_Driver.git
      version: jazzy
    status: developed
  ur_simulation_gz:
    doc:
      type: git
      url: https://github.com/UniversalRobots/Universal_Robots_ROS2_GZ_Simulation.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ur_simulation_gz-release.git
      version: 2.5.0-1
    source:
      type: git
      url: https://github.com/UniversalRobots/Universal_Robots_ROS2_GZ_Simulation.git
      version: ros2
    status: developed
  urdf:
    doc:
      type: git
      url: https://github.com/ros2/urdf.git
      version: jazzy
    release:
      packages:
      - urdf
      - urdf_parser_plugin
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/urdf-release.git
      version: 2.10.1-2
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/urdf.git
      version: jazzy
    status: maintained
  urdf_launch:
    doc:
      type: git
      url: https://github.com/ros/urdf_launch.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/urdf_launch-release.git
      version: 0.1.2-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros/urdf_launch.git
      version: main
    status: developed
  urdf_parser_py:
    doc:
      type: git
      url: https://github.com/ros/urdf_parser_py.git
      version: ros2
    release:
      packages:
      - urdfdom_py
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/urdfdom_py-release.git
      version: 1.2.1-3
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros/urdf_parser_py.git
      version: ros2
    status: maintained
  urdf_test:
    doc:
      type: git
      url: https://github.com/pal-robotics/urdf_test.git
      version: humble-devel
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/urdf_test-release.git
      version: 2.1.1-1
    source:
      type: git
      url: https://github.com/pal-robotics/urdf_test.git
      version: humble-devel
    status: maintained
  urdf_tutorial:
    doc:
      type: git
      url: https://github.com/ros/urdf_tutorial.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/urdf_tutorial-release.git
      version: 1.1.0-3
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros/urdf_tutorial.git
      version: ros2
    status: maintained
  urdfdom:
    doc:
      type: git
      url: https://github.com/ros/urdfdom.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/urdfdom-release.git
      version: 4.0.2-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros/urdfdom.git
      version: jazzy
    status: maintained
  urdfdom_headers:
    doc:
      type: git
      url: https://github.com/ros/urdfdom_headers.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/urdfdom_headers-release.git
      version: 1.1.3-1
    source:
      type: git
      url: https://github.com/ros/urdfdom_headers.git
      version: jazzy
    status: maintained
  urg_c:
    doc:
      type: git
      url: https://github.com/ros-drivers/urg_c.git
      version: ros2-devel
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/urg_c-release.git
      version: 1.0.4001-6
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros-drivers/urg_c.git
      version: ros2-devel
    status: maintained
  urg_node:
    doc:
      type: git
      url: https://github.com/ros-drivers/urg_node.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/urg_node-release.git
      version: 1.1.2-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros-drivers/urg_node.git
      version: jazzy
    status: maintained
  urg_node_msgs:
    doc:
      type: git
      url: https://github.com/ros-drivers/urg_node_msgs.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/urg_node_msgs-release.git
      version: 1.0.1-9
    source:
      type: git
      url: https://github.com/ros-drivers/urg_node_msgs.git
      version: master
    status: maintained
  urinterfaces:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/urinterfaces-release.git
      version: 9.0.0-1
    source:
      type: git
      url: https://github.com/UniversalRobots/urinterfaces.git
      version: master
    status: developed
  usb_cam:
    doc:
      type: git
      url: https://github.com/ros-drivers/usb_cam.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/usb_cam-release.git
      version: 0.8.1-1
    source:
      type: git
      url: https://github.com/ros-drivers/usb_cam.git
      version: main
    status: maintained
  v4l2_camera:
    doc:
      type: git
      url: https://gitlab.com/boldhearts/ros2_v4l2_camera.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/ros2_v4l2_camera-release.git
      version: 0.7.3-1
    source:
      type: git
      url: https://gitlab.com/boldhearts/ros2_v4l2_camera.git
      version: jazzy
    status: developed
  variants:
    doc:
      type: git
      url: https://github.com/ros2/variants.git
      version: jazzy
    release:
      packages:
      - desktop
      - desktop_full
      - perception
      - ros_base
      - ros_core
      - simulation
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/variants-release.git
      version: 0.11.0-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/variants.git
      version: jazzy
    status: maintained
  vector_pursuit_controller:
    doc:
      type: git
      url: https://github.com/blackcoffeerobotics/vector_pursuit_controller.git
      version: jazzy
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/vector_pursuit_controller-release.git
      version: 2.0.0-1
    source:
      type: git
      url: https://github.com/blackcoffeerobotics/vector_pursuit_controller.git
      version: jazzy
    status: maintained
  velodyne:
    doc:
      type: git
      url: https://github.com/ros-drivers/velodyne.git
      version: ros2
    release:
      packages:
      - velodyne
      - velodyne_driver
      - velodyne_laserscan
      - velodyne_msgs
      - velodyne_pointcloud
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/velodyne-release.git
      version: 2.5.1-1
    source:
      type: git
      url: https://github.com/ros-drivers/velodyne.git
      version: ros2
    status: developed
  velodyne_simulator:
    doc:
      type: git
      url: https://bitbucket.org/DataspeedInc/velodyne_simulator.git
      version: ros2
    release:
      packages:
      - velodyne_description
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/velodyne_simulator-release.git
      version: 2.0.4-1
    source:
      type: git
      url: https://bitbucket.org/DataspeedInc/velodyne_simulator.git
      version: ros2
    status: unmaintained
  video_to_image_msg_publisher:
    doc:
      type: git
      url: https://github.com/gstavrinos/video_to_image_msg_publisher.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/video_to_image_msg_publisher-release.git
      version: 0.9.5-1
    source:
      type: git
      url: https://github.com/gstavrinos/video_to_image_msg_publisher.git
      version: master
    status: maintained
  vision_msgs:
    doc:
      type: git
      url: https://github.com/ros-perception/vision_msgs.git
      version: ros2
    release:
      packages:
      - vision_msgs
      - vision_msgs_rviz_plugins
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/vision_msgs-release.git
      version: 4.1.1-3
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros-perception/vision_msgs.git
      version: ros2
    status: developed
  vision_msgs_layers:
    doc:
      type: git
      url: https://github.com/ros-sports/vision_msgs_layers.git
      version: rolling
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/vision_msgs_layers-release.git
      version: 0.2.0-4
    source:
      type: git
      url: https://github.com/ros-sports/vision_msgs_layers.git
      version: rolling
    status: developed
  vision_opencv:
    doc:
      type: git
      url: https://github.com/ros-perception/vision_opencv.git
      version: rolling
    release:
      packages:
      - cv_bridge
      - image_geometry
      - vision_opencv
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/vision_opencv-release.git
      version: 4.1.0-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros-perception/vision_opencv.git
      version: rolling
    status: maintained
  visp:
    doc:
      type: git
      url: https://github.com/lagadic/visp.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/visp-release.git
      version: 3.7.0-1
    source:
      type: git
      url: https://github.com/lagadic/visp.git
      version: master
    status: maintained
  vitis_common:
    doc:
      type: git
      url: https://github.com/ros-acceleration/vitis_common.git
      version: rolling
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/vitis_common-release.git
      version: 0.4.2-4
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros-acceleration/vitis_common.git
      version: rolling
    status: developed
  vizanti:
    doc:
      type: git
      url: https://github.com/MoffKalast/vizanti.git
      version: ros2
    source:
      type: git
      url: https://github.com/MoffKalast/vizanti.git
      version: ros2
    status: maintained
  vrpn:
    doc:
      type: git
      url: https://github.com/vrpn/vrpn.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/vrpn-release.git
      version: 7.35.0-18
    source:
      test_commits: false
      test_pull_requests: false
      type: git
      url: https://github.com/vrpn/vrpn.git
      version: master
    status: maintained
  vrpn_mocap:
    doc:
      type: git
      url: https://github.com/alvinsunyixiao/vrpn_mocap.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/vrpn_mocap-release.git
      version: 1.1.0-4
    source:
      type: git
      url: https://github.com/alvinsunyixiao/vrpn_mocap.git
      version: main
    status: developed
  warehouse_ros:
    doc:
      type: git
      url: https://github.com/ros-planning/warehouse_ros.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/warehouse_ros-release.git
      version: 2.0.8-1
    source:
      type: git
      url: https://github.com/ros-planning/warehouse_ros.git
      version: ros2
    status: maintained
  warehouse_ros_sqlite:
    doc:
      type: git
      url: https://github.com/ros-planning/warehouse_ros_sqlite.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/warehouse_ros_sqlite-release.git
      version: 1.0.9-1
    source:
      type: git
      url: https://github.com/ros-planning/warehouse_ros_sqlite.git
      version: ros2
    status: maintained
  web_video_server:
    doc:
      type: git
      url: https://github.com/RobotWebTools/web_video_server.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/web_video_server-release.git
      version: 3.1.0-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/RobotWebTools/web_video_server.git
      version: ros2
    status: maintained
  webots_ros2:
    doc:
      type: git
      url: https://github.com/cyberbotics/webots_ros2.git
      version: master
    release:
      packages:
      - webots_ros2
      - webots_ros2_control
      - webots_ros2_crazyflie
      - webots_ros2_driver
      - webots_ros2_epuck
      - webots_ros2_husarion
      - webots_ros2_importer
      - webots_ros2_mavic
      - webots_ros2_msgs
      - webots_ros2_tesla
      - webots_ros2_tests
      - webots_ros2_tiago
      - webots_ros2_turtlebot
      - webots_ros2_universal_robot
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/webots_ros2-release.git
      version: 2025.0.0-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/cyberbotics/webots_ros2.git
      version: master
    status: maintained
  wireless:
    doc:
      type: git
      url: https://github.com/clearpathrobotics/wireless.git
      version: humble
    release:
      packages:
      - wireless_msgs
      - wireless_watcher
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/clearpath-gbp/wireless-release.git
      version: 1.1.6-1
    source:
      type: git
      url: https://github.com/clearpathrobotics/wireless.git
      version: humble
    status: maintained
  xacro:
    doc:
      type: git
      url: https://github.com/ros/xacro.git
      version: ros2
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/xacro-release.git
      version: 2.1.1-1
    source:
      type: git
      url: https://github.com/ros/xacro.git
      version: ros2
    status: maintained
  yaets:
    doc:
      type: git
      url: https://github.com/fmrico/yaets.git
      version: jazzy-devel
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/fmrico/yaets-release.git
      version: 1.0.4-1
    source:
      type: git
      url: https://github.com/fmrico/yaets.git
      version: jazzy-devel
    status: developed
  yaml_cpp_vendor:
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/yaml_cpp_vendor-release.git
      version: 9.0.1-1
    source:
      test_pull_requests: true
      type: git
      url: https://github.com/ros2/yaml_cpp_vendor.git
      version: jazzy
    status: maintained
  yasmin:
    doc:
      type: git
      url: https://github.com/uleroboticsgroup/yasmin.git
      version: main
    release:
      packages:
      - yasmin
      - yasmin_cli
      - yasmin_demos
      - yasmin_editor
      - yasmin_factory
      - yasmin_msgs
      - yasmin_pcl
      - yasmin_plugins_manager
      - yasmin_ros
      - yasmin_viewer
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/yasmin-release.git
      version: 6.1.1-1
    source:
      type: git
      url: https://github.com/uleroboticsgroup/yasmin.git
      version: main
    status: developed
  zbar_ros:
    doc:
      type: git
      url: https://github.com/ros-drivers/zbar_ros.git
      version: jazzy
    release:
      packages:
      - zbar_ros
      - zbar_ros_interfaces
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/zbar_ros-release.git
      version: 0.6.0-1
    source:
      type: git
      url: https://github.com/ros-drivers/zbar_ros.git
      version: jazzy
    status: maintained
  zed-ros2-description:
    doc:
      type: git
      url: https://github.com/stereolabs/zed-ros2-description.git
      version: main
    release:
      packages:
      - zed_description
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/zed-ros2-description-release.git
      version: 0.1.5-1
    source:
      type: git
      url: https://github.com/stereolabs/zed-ros2-description.git
      version: main
    status: developed
  zed-ros2-interfaces:
    doc:
      type: git
      url: https://github.com/stereolabs/zed-ros2-interfaces.git
      version: master
    release:
      packages:
      - zed_msgs
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/zed-ros2-interfaces-release.git
      version: 5.3.0-1
    source:
      type: git
      url: https://github.com/stereolabs/zed-ros2-interfaces.git
      version: jazzy
    status: maintained
  zenoh_bridge_dds:
    doc:
      type: git
      url: https://github.com/eclipse-zenoh/zenoh-plugin-dds.git
      version: master
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/zenoh_bridge_dds-release.git
      version: 0.5.0-5
    source:
      type: git
      url: https://github.com/eclipse-zenoh/zenoh-plugin-dds.git
      version: master
    status: developed
  zmqpp_vendor:
    doc:
      type: git
      url: https://github.com/autowarefoundation/zmqpp_vendor.git
      version: main
    release:
      tags:
        release: release/jazzy/{package}/{version}
      url: https://github.com/ros2-gbp/zmqpp_vendor-release.git
      version: 0.1.0-1
    source:
      type: git
      url: https://github.com/autowarefoundation/zmqpp_vendor.git
      version: main
    status: developed
type: distribution
version: 2
