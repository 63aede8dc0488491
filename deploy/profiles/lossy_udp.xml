<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <!-- UDP only, on 127.0.0.1: the loopback profile without shared memory, for the lossy-network
       tests (docs/FAULTS.md). Every sample crosses the UDP transport, so with
       STT_DDS_LOSSY_UDP_DROP_PERCENT=N the services replace it by Fast DDS's test UDPv4
       transport, which drops N% of the DATA submessages it sends. With that transport the
       reliable endpoints of endpoints.xml heartbeat every 2 ms and answer a NACK or a heartbeat
       at once (Fast DDS's defaults: 3 s and 5 ms; set from code, ParticipantSetup), so a lost
       sample is repaired within a few ms instead of stalling the step for seconds. -->
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>udp_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
        <!-- The initial peer 127.0.0.1 stands for the first N participant ids of the domain
             (Fast DDS's default is 4: one stack). 16 lets four stacks share a domain
             (tests/services/two_stacks.sh); each run stays in its own partition. -->
        <maxInitialPeersRange>16</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="stt_participant" is_default_profile="true">
      <rtps>
        <userTransports>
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
