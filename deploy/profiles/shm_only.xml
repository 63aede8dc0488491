<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <!-- Shared memory only: no UDP transport at all, so nothing can leave the host (and nothing
       reaches another host). Discovery metatraffic also goes through SHM: the initial peer and
       the metatraffic locator are SHM locators (kind 16) and builtin transports are disabled. -->
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>shm_only</transport_id>
        <type>SHM</type>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="stt_participant" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>shm_only</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
