<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <!-- Multi-host operation without a server: SIMPLE discovery (the DDS standard one) over UDPv4
       unicast only, with the stack's hosts listed as initial peers. This is the multi-host
       profile for secured runs (docs/SECURITY.md): Fast DDS 2.9.1 has no secured Discovery
       Server (that came with 2.10), and SIMPLE discovery works with DDS-Security unchanged.
       Plain runs may use it too.
         - Edit the two <initialPeersList> addresses below to your hosts' addresses (one
           locator per host of the stack; listing the own host is harmless). Without a port a
           peer locator stands for the metatraffic unicast ports of participant ids
           0..maxInitialPeersRange-1 of the domain on that host: 8 leaves room for the stages
           and a few tools per host.
         - No multicast at all: the initial peers replace the default multicast destination
           of the participant announcements, and because a metatraffic unicast locator is
           given (address 0.0.0.0: every interface of the host, the domain's port for the
           participant id) and no multicast one, no participant listens on or announces
           239.255.0.1 either. The builtin transports (which add shared memory, host-wide)
           are off.
         - Every host must reach every other host's UDP ports of the domain (7400 + 250*domain
           + ...); a participant only learns of hosts that are in this list or that announce
           themselves to it. Test this only between network namespaces that the test creates
           (tests/services/multihost_namespaces.sh, deploy/profiles/README.md). -->
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>udp_unicast</transport_id>
        <type>UDPv4</type>
        <maxInitialPeersRange>8</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="stt_participant" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>udp_unicast</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>SIMPLE</discoveryProtocol>
          </discovery_config>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>0.0.0.0</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>192.168.50.1</address></udpv4></locator>
            <locator><udpv4><address>192.168.50.2</address></udpv4></locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
