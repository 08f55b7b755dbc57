<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Fast DDS 2.14 (ROS 2 Jazzy rmw_fastrtps_cpp) participant profile: UDP on the loopback interface only.

  Loaded through FASTRTPS_DEFAULT_PROFILES_FILE by contact_estimator.ros.ros_env.isolated_env (tests,
  demo, bench). With ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST, rmw_fastrtps starts from this default
  profile and adds its own shared-memory transport (intra-host data) and a UDPv4 transport; the
  allowlisted UDPv4 transport below is registered first, so every socket Fast DDS receives on
  (discovery and user data unicast ports) is bound to 127.0.0.1 instead of 0.0.0.0. The transport
  rmw_fastrtps adds keeps two send-only sockets (0.0.0.0 and the external address, ephemeral ports)
  that Fast DDS never reads from: test/test_dds_isolation.py checks both facts.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>contact_estimator_udp_loopback</transport_id>
        <type>UDPv4</type>
        <!-- as rmw_fastrtps sets for LOCALHOST: enough participants (processes) on one host -->
        <maxInitialPeersRange>32</maxInitialPeersRange>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="contact_estimator_loopback" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>contact_estimator_udp_loopback</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
    <!-- Reliable writers announce what they sent every 100 ms instead of Fast DDS's 3 s, so a
         sample lost in a burst (a full shared-memory port queue) is repaired, and acknowledged,
         within a fraction of a second: the replay node waits for those acknowledgements. -->
    <data_writer profile_name="contact_estimator_writer" is_default_profile="true">
      <times>
        <heartbeatPeriod>
          <sec>0</sec>
          <nanosec>100000000</nanosec>
        </heartbeatPeriod>
      </times>
    </data_writer>
  </profiles>
</dds>
