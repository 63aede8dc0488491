<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <!-- Default profile of the stack: all DDS traffic stays on this host. Shared memory first,
       UDPv4 only on 127.0.0.1 (interface whitelist), metatraffic unicast and initial peers on
       127.0.0.1, builtin transports (which multicast discovery on every interface) disabled.
       The participant part is the project's verified loopback participant (no packet off
       loopback with Fast DDS 2.9.1 under the loopback guard no-offhost-traffic); only the
       profile name differs. -->
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>udp_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
        <!-- The initial peer 127.0.0.1 stands for the first N participant ids of the domain
             (Fast DDS's default is 4: one stack of four stages). 32 leaves room for stt-world,
             a bridge, a recorder, stt-topic and several stacks on one domain
             (tests/services/two_stacks.sh); each run stays in its own partition. -->
        <maxInitialPeersRange>32</maxInitialPeersRange>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>shm</transport_id>
        <type>SHM</type>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="stt_participant" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>shm</transport_id>
          <transport_id>udp_loopback</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
