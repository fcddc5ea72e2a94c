<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Participant profile template `secure_<identity>`: the loopback transports
  and liveliness (loopback.xml) with the builtin DDS Security plugins of Fast
  DDS 2.9: DDS:Auth:PKI-DH, DDS:Access:Permissions, DDS:Crypto:AES-GCM-GMAC.

  This file is a template. deploy/security/make_certs.sh OUT renders one copy
  per identity into OUT/qos/secure_<identity>.xml (with @SECURITY_DIR@ = OUT,
  @IDENTITY@ = the component, @CA@ = ca) next to a link to topics.xml; a
  component then runs with VERGE_QOS_DIR=OUT/qos VERGE_QOS_PROFILE=secure_<identity>.
  Certificates and keys are never committed (docs/DEPLOY.md, "Security").

  What is enforced (OUT/ca/governance.xml, OUT/<identity>/permissions.xml):
  unauthenticated participants are refused; discovery and liveliness are
  encrypted, RTPS messages signed; every verge/* topic has read and write
  access control with encrypted data and metadata (data SIGN is broken in
  this build, see the Fast DDS notes). Only the scheduler may publish
  verge/cycle_grant; only tasks (the vergence component, anytime tasks) may
  publish verge/performance_profile, verge/cycle_request, verge/task_outcome;
  only sim_head verge/stereo_frame; the monitor identities nothing.

  Partitions (secure profiles only; loopback and field use none): the
  rendered file also holds the identity's default publisher profile, whose
  partition is the identity's name, and default subscriber profile, which
  reads every partition ("*"). The permissions allow each identity to publish
  in its own partition only, and Fast DDS 2.9 checks that both when a writer
  is created and when a remote writer is matched.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <!-- 8 MB segment, 1 MB messages: a 0.5 MB StereoFrame fits when it
           travels over SHM without data-sharing (the 512 KB default logs
           "segment_size may be insufficient"); maxMessageSize must stay below
           segment_size or participant creation fails. -->
      <transport_descriptor>
        <transport_id>verge_sec_shm</transport_id>
        <type>SHM</type>
        <segment_size>8388608</segment_size>
        <maxMessageSize>1048576</maxMessageSize>
        <port_queue_capacity>512</port_queue_capacity>
      </transport_descriptor>
      <!-- 4 MB socket buffers: with the default ~212 KB, frames over UDP
           loopback lost half the samples (best effort) or took 10-20 ms (reliable). -->
      <transport_descriptor>
        <transport_id>verge_sec_udp_lo</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
        <maxInitialPeersRange>32</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="secure_@IDENTITY@">
      <rtps>
        <name>@IDENTITY@</name>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>verge_sec_shm</transport_id>
          <transport_id>verge_sec_udp_lo</transport_id>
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
        <propertiesPolicy>
          <properties>
            <!-- DDS:Auth:PKI-DH: who the participant is (its certificate, signed by the deployment CA). -->
            <property><name>dds.sec.auth.plugin</name><value>builtin.PKI-DH</value></property>
            <property><name>dds.sec.auth.builtin.PKI-DH.identity_ca</name><value>file://@SECURITY_DIR@/@CA@/ca.pem</value></property>
            <property><name>dds.sec.auth.builtin.PKI-DH.identity_certificate</name><value>file://@SECURITY_DIR@/@IDENTITY@/cert.pem</value></property>
            <property><name>dds.sec.auth.builtin.PKI-DH.private_key</name><value>file://@SECURITY_DIR@/@IDENTITY@/key.pem</value></property>
            <!-- DDS:Access:Permissions: what it may publish and subscribe (signed documents). -->
            <property><name>dds.sec.access.plugin</name><value>builtin.Access-Permissions</value></property>
            <property><name>dds.sec.access.builtin.Access-Permissions.permissions_ca</name><value>file://@SECURITY_DIR@/@CA@/ca.pem</value></property>
            <property><name>dds.sec.access.builtin.Access-Permissions.governance</name><value>file://@SECURITY_DIR@/@CA@/governance.p7s</value></property>
            <property><name>dds.sec.access.builtin.Access-Permissions.permissions</name><value>file://@SECURITY_DIR@/@IDENTITY@/permissions.p7s</value></property>
            <!-- DDS:Crypto:AES-GCM-GMAC: encryption and signatures as governance.xml says. -->
            <property><name>dds.sec.crypto.plugin</name><value>builtin.AES-GCM-GMAC</value></property>
          </properties>
        </propertiesPolicy>
      </rtps>
    </participant>
    <!-- @ENDPOINT_PROFILES@ (the identity's default publisher and subscriber, by make_certs.sh) -->
  </profiles>
</dds>
