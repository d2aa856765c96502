<?xml version="1.0" encoding="UTF-8"?>
<!-- Fast DDS profile of the graph's nodes (arc_tvc_sim.graph.DDS_ENV, docs/sil.md "Faults and
     crashes"): UDP over loopback only, without the shared-memory transport. A node killed while
     its shared-memory listener held its port's mutex left every publisher to that port blocked
     for 1 s per sample (Fast DDS's interprocess lock timeout). Discovery stays on the machine as
     with ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST: unicast to the loopback peers only. -->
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
  </profiles>
</dds>
