<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <!-- Multi-host operation through a Fast DDS Discovery Server (DiscoveryServer protocol,
       CLIENT role; explicitly NOT the default).
       Start the server on the host with address 192.168.50.1 (edit the address below to your
       server's; every participant of the stack must reach it over UDP):
           fastdds discovery -i 0 -l 192.168.50.1 -p 11811
       Server id 0 has the GUID prefix 44.53.00.5f.45.50.52.4f.53.49.4d.41 (the fastdds CLI's
       default for -i 0). Every process of the stack is a CLIENT of that server: no multicast
       discovery happens; user data flows over UDPv4 unicast between the hosts. Test this only
       between network namespaces that the test creates (docs/ARCHITECTURE.md). -->
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>udp_unicast</transport_id>
        <type>UDPv4</type>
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
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <discoveryServersList>
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator><udpv4><address>192.168.50.1</address><port>11811</port></udpv4></locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
