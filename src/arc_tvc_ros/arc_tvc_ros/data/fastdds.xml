<?xml version="1.0" encoding="UTF-8"?>
<!-- Fast DDS profile of our nodes under ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
     (arc_tvc_ros.runtime.dds_env, docs/sil.md "DDS transport"): UDP over loopback only,
     without the shared-memory transport, whose port mutex a killed node most likely left held
     (1 s stalls of its senders). Discovery stays on the machine as under LOCALHOST: unicast to
     the loopback peers only. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>udp_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <!-- Participants per domain reachable through the initial peer, as rmw_fastrtps sets. -->
        <maxInitialPeersRange>32</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="arc_tvc_udp_loopback" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>udp_loopback</transport_id>
        </userTransports>
        <builtin>
          <!-- A participant announces itself every 0.25 s, not every 3 s (Fast DDS's default):
               participants created at the same moment (the nodes of a run) do not always
               learn of an older one until its next announcement, which held a run's start-up
               up to 3.5 s (docs/sil.md, "DDS transport"). -->
          <discovery_config>
            <leaseAnnouncement>
              <sec>0</sec>
              <nanosec>250000000</nanosec>
            </leaseAnnouncement>
          </discovery_config>
          <initialPeersList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>
    <!-- Reliable writers announce unacknowledged samples every 100 ms, not every 3 s (Fast DDS's
         default): a reader that missed samples (a recorder stalled on a loaded machine) asks
         for them again within 0.1 s, before its writer's node, waiting at most 1 s for the
         acknowledgments at a stop (runtime.flush_publishers), gives up. -->
    <data_writer profile_name="arc_tvc_writer" is_default_profile="true">
      <times>
        <heartbeatPeriod>
          <sec>0</sec>
          <nanosec>100000000</nanosec>
        </heartbeatPeriod>
      </times>
    </data_writer>
  </profiles>
</dds>
