<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <!-- A transport profile that also defines an endpoint profile (here one that
       deploy/profiles/endpoints.xml defines too, with another history): LoadProfiles refuses it
       (tests/services/profiles_test.cpp). Shared memory only, in case it were ever used. -->
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>shm_only_test</transport_id>
        <type>SHM</type>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="stt_participant" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>shm_only_test</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
    <data_writer profile_name="stt.tube.lockstep.writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>3</depth></historyQos></topic>
    </data_writer>
  </profiles>
</dds>
