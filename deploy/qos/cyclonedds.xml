<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Eclipse Cyclone DDS (0.10, Debian bookworm) configuration for a peer of the
  verge processes on the same host, e.g. a ROS 2 node on rmw_cyclonedds_cpp:

    CYCLONEDDS_URI=file:///path/to/deploy/qos/cyclonedds.xml

  It mirrors the participant profile `loopback` (loopback.xml):
  - UDP on 127.0.0.1 only, no multicast anywhere (lo has no multicast): SPDP
    goes by unicast to the peer 127.0.0.1, to the well-known ports of
    participant indices 0..31 (loopback.xml: maxInitialPeersRange 32).
  - Ports: the RTPS defaults on both sides (7400 + 250 * domain + 10 + 2 * index
    for discovery, + 11 for data); ParticipantIndex auto takes the lowest free
    index, so that our initial-peer probes find this process as it finds ours.
  - Participant lease 1.5 s, announced every 0.25 s (SPDPInterval is the upper
    bound of Cyclone's re-announcement period), as leaseDuration and
    leaseAnnouncement in loopback.xml: each side notices the other's death
    within 2 s.
  The domain id is the application's (Id="any"): use the one our processes
  run on (VERGE_DDS_DOMAIN or their domain option, default 0). Cyclone talks UDP only,
  never Fast DDS shared memory: our participants reach it over their UDPv4
  transport on 127.0.0.1, which the loopback profile has. See docs/INTEROP.md.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="127.0.0.1" multicast="false"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
      <DontRoute>true</DontRoute>
      <Transport>udp</Transport>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>31</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
      <LeaseDuration>1.5s</LeaseDuration>
      <SPDPInterval>0.25s</SPDPInterval>
    </Discovery>
    <Tracing>
      <Verbosity>warning</Verbosity>
      <!-- Warnings to stderr; else Cyclone creates cyclonedds.log in the working folder. -->
      <OutputFile>stderr</OutputFile>
    </Tracing>
  </Domain>
</CycloneDDS>
