<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Participant profile `loopback` (the default): all DDS traffic stays on this
  host. Builtin transports are off; the participant has a shared-memory
  transport and a UDPv4 transport bound to 127.0.0.1 only. Discovery is unicast
  to the initial peer 127.0.0.1 (well-known ports of participant ids
  0..maxInitialPeersRange-1); there is no multicast locator anywhere.

  Liveliness: every participant announces itself every 0.25 s and is declared
  dead after 1.5 s of silence, so a killed peer is noticed within 2 s (the
  Fast DDS default is 20 s). See docs/DDS.md.

  Topic (data writer / data reader) profiles are in topics.xml, which every
  participant profile shares. The domain id is not here: it is a parameter
  of verge::dds::Participant (VERGE_DDS_DOMAIN or --domain).
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <!-- 8 MB segment, 1 MB messages: a 0.5 MB StereoFrame fits when it
           travels over SHM without data-sharing (the 512 KB default logs
           "segment_size may be insufficient"); maxMessageSize must stay below
           segment_size or participant creation fails. -->
      <transport_descriptor>
        <transport_id>verge_shm</transport_id>
        <type>SHM</type>
        <segment_size>8388608</segment_size>
        <maxMessageSize>1048576</maxMessageSize>
        <port_queue_capacity>512</port_queue_capacity>
      </transport_descriptor>
      <!-- 4 MB socket buffers: with the default ~212 KB, frames over UDP
           loopback lost half the samples (best effort) or took 10-20 ms (reliable). -->
      <transport_descriptor>
        <transport_id>verge_udp_lo</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
        <maxInitialPeersRange>32</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="loopback" is_default_profile="true">
      <rtps>
        <name>verge</name>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>verge_shm</transport_id>
          <transport_id>verge_udp_lo</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>SIMPLE</discoveryProtocol>
            <leaseDuration>
              <sec>1</sec>
              <nanosec>500000000</nanosec>
            </leaseDuration>
            <leaseAnnouncement>
              <sec>0</sec>
              <nanosec>250000000</nanosec>
            </leaseAnnouncement>
            <initialAnnouncements>
              <count>5</count>
              <period>
                <sec>0</sec>
                <nanosec>50000000</nanosec>
              </period>
            </initialAnnouncements>
          </discovery_config>
          <avoid_builtin_multicast>true</avoid_builtin_multicast>
          <metatrafficUnicastLocatorList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </initialPeersList>
        </builtin>
        <defaultUnicastLocatorList>
          <locator>
            <udpv4>
              <address>127.0.0.1</address>
            </udpv4>
          </locator>
        </defaultUnicastLocatorList>
      </rtps>
    </participant>
  </profiles>
</dds>
