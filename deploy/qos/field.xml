<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Participant profile `field`: a field run across hosts. UDP unicast
  only, discovery through a Fast DDS discovery server started with

      fastdds discovery -i 0 -l <server address> -p 11811

  Every participant is a discovery CLIENT of server id 0 (GUID prefix
  44.53.00.5f.45.50.52.4f.53.49.4d.41, what `fastdds discovery -i 0` uses).
  The server address below is the reference head network's (192.168.50.1:11811).
  Fast DDS 2.9 neither expands variables in XML nor applies
  ROS_DISCOVERY_SERVER to a CLIENT profile, so a site with another address
  renders its own copy:

      deploy/launch/make_qos_dir.sh --discovery-server 10.0.0.5:11811 OUT/qos

  (it rewrites the two lines marked VERGE_DISCOVERY_ADDRESS / _PORT and links
  topics.xml); point VERGE_QOS_DIR at OUT/qos. As it is, a client also gets
  Fast DDS's default metatraffic multicast locator (it joins 239.255.0.1,
  though discovery goes through the server); `--address <this host>` puts
  the host's unicast address at VERGE_INITIAL_PEERS instead, one folder per
  host. Without a discovery server,

      deploy/launch/make_qos_dir.sh --initial-peers 10.0.0.5,10.0.0.6 --address 10.0.0.6 OUT/qos

  (one folder per host) replaces the lines between VERGE_DISCOVERY_CLIENT_BEGIN
  and _END by SIMPLE discovery and puts, at VERGE_INITIAL_PEERS, unicast
  initial peers (the hosts' addresses; participant ids 0..7 on each, the
  range set at VERGE_INITIAL_PEERS_RANGE) and this host's address as the
  metatraffic locator, so that no multicast locator is made. A client talks to the server and, for user
  data, directly to the peers the server told it about; no multicast anywhere.

  Transport: UDPv4 on every interface of the host (the addresses announced to
  peers are the host's own); no shared memory, so that two hosts (or two
  network namespaces of one host, as in tests/deploy) never mistake each other
  for local peers. Processes of one host still exchange stereo frames through
  data-sharing (topics.xml).

  Liveliness on a real head (Ethernet between the head computer and the
  scheduler's host, some switches, occasional load):
  - participant lease 3 s, announced every 0.5 s: six announcements per lease,
    so that a few lost packets do not drop a live peer; a dead or unreachable
    peer is dropped 3 s after its last announcement (the loopback profile's
    1.5 s is too tight for a shared network);
  - the writers' liveliness lease in topics.xml (1.5 s, asserted every
    0.25 s) is what the scheduler watches first: a task whose writers miss it
    is "liveliness lost" within 2 s, the participant follows within 3 s;
  - the client pings the server every 0.25 s until it is answered
    (clientAnnouncementPeriod), so a client that started before the server,
    or lost it, rejoins within a second of it being reachable again.
  Deadline: grants carry their own deadline (CycleGrant.deadline_unix_s) and
  the scheduler checks outcomes against it; the DDS DEADLINE policy is not
  used on the grant topics because grants are events, not periodic data.
  See docs/DEPLOY.md for the measured figures.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <!-- 4 MB socket buffers as in loopback.xml; 64 KB datagrams. -->
      <transport_descriptor>
        <transport_id>verge_udp_field</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
        <!-- VERGE_INITIAL_PEERS_RANGE -->
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="field">
      <rtps>
        <name>verge</name>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>verge_udp_field</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <!-- VERGE_DISCOVERY_CLIENT_BEGIN -->
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <discoveryServersList>
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator>
                    <udpv4>
                      <address>192.168.50.1</address><!-- VERGE_DISCOVERY_ADDRESS -->
                      <port>11811</port><!-- VERGE_DISCOVERY_PORT -->
                    </udpv4>
                  </locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
            <!-- VERGE_DISCOVERY_CLIENT_END -->
            <clientAnnouncementPeriod>
              <sec>0</sec>
              <nanosec>250000000</nanosec>
            </clientAnnouncementPeriod>
            <leaseDuration>
              <sec>3</sec>
              <nanosec>0</nanosec>
            </leaseDuration>
            <leaseAnnouncement>
              <sec>0</sec>
              <nanosec>500000000</nanosec>
            </leaseAnnouncement>
          </discovery_config>
          <avoid_builtin_multicast>true</avoid_builtin_multicast>
          <!-- VERGE_INITIAL_PEERS -->
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
