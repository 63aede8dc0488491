<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <!-- UDP only, on 127.0.0.1: the loopback profile without shared memory, for the lossy-network
       tests (docs/FAULTS.md). Every sample crosses the UDP transport, so with
       STT_DDS_LOSSY_UDP_DROP_PERCENT=N the services replace it by Fast DDS's test UDPv4
       transport, which drops N% of the DATA submessages it sends. The reliable lockstep writers
       heartbeat every 2 ms and answer a NACK at once (Fast DDS's defaults: 3 s and 5 ms), so a
       lost sample is repaired within a few ms instead of stalling the step for seconds; the
       endpoint QoS is otherwise the one of every profile file. -->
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

    <!-- ================= Endpoint QoS (identical in every profile file) =================
         Names: stt.<topic>.<lockstep|realtime>.<writer|reader>; health and sim_events do not
         depend on the clock mode. The services pick the name from the clock mode; a missing
         name is a configuration error reported before any DDS entity exists.

         Lockstep (plant_state, obstacle_measurements, obstacle_estimates, tube, command):
           RELIABLE + KEEP_ALL + VOLATILE. Every step k must arrive exactly once and in order;
           at most one sample per topic is outstanding, so KEEP_ALL never grows. VOLATILE is
           enough because every process waits until all its endpoints have matched before it
           processes anything. Deadline 5 s (writer) / 10 s (reader): only informative (the
           stage timeout is the services' own timeout option); misses are counted in health.
         Realtime: BEST_EFFORT + KEEP_LAST 1 + VOLATILE: only the newest sample matters
           (zero-order hold, latest-sample mailbox); a lost sample is replaced 1 ms later and a
           retransmission would be stale anyway. Deadline on tube (writer offers 20 ms, reader
           requests 50 ms) and command (writer 5 ms, reader 20 ms); the controller's and the
           plant's stale limits are checked on wall time in the services, the DDS deadline
           misses are counted and published in health.
         sim_events: RELIABLE + KEEP_LAST 100 + TRANSIENT_LOCAL: rare, must not be lost, and a
           late joiner (a restarted stage) still learns that the run has finished or aborted.
         health: RELIABLE + KEEP_LAST 10 + VOLATILE: periodic (1 Hz), keep-last never blocks.
    -->
    <data_writer profile_name="stt.plant_state.lockstep.writer">
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time></reliability><durability><kind>VOLATILE</kind></durability><deadline><period><sec>5</sec><nanosec>0</nanosec></period></deadline></qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>2000000</nanosec></heartbeatPeriod><nackResponseDelay><sec>0</sec><nanosec>0</nanosec></nackResponseDelay></times>
    </data_writer>
    <data_reader profile_name="stt.plant_state.lockstep.reader">
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>VOLATILE</kind></durability><deadline><period><sec>10</sec><nanosec>0</nanosec></period></deadline></qos>
      <times><heartbeatResponseDelay><sec>0</sec><nanosec>0</nanosec></heartbeatResponseDelay></times>
    </data_reader>
    <data_writer profile_name="stt.obstacle_measurements.lockstep.writer">
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time></reliability><durability><kind>VOLATILE</kind></durability><deadline><period><sec>5</sec><nanosec>0</nanosec></period></deadline></qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>2000000</nanosec></heartbeatPeriod><nackResponseDelay><sec>0</sec><nanosec>0</nanosec></nackResponseDelay></times>
    </data_writer>
    <data_reader profile_name="stt.obstacle_measurements.lockstep.reader">
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>VOLATILE</kind></durability><deadline><period><sec>10</sec><nanosec>0</nanosec></period></deadline></qos>
      <times><heartbeatResponseDelay><sec>0</sec><nanosec>0</nanosec></heartbeatResponseDelay></times>
    </data_reader>
    <data_writer profile_name="stt.obstacle_estimates.lockstep.writer">
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time></reliability><durability><kind>VOLATILE</kind></durability><deadline><period><sec>5</sec><nanosec>0</nanosec></period></deadline></qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>2000000</nanosec></heartbeatPeriod><nackResponseDelay><sec>0</sec><nanosec>0</nanosec></nackResponseDelay></times>
    </data_writer>
    <data_reader profile_name="stt.obstacle_estimates.lockstep.reader">
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>VOLATILE</kind></durability><deadline><period><sec>10</sec><nanosec>0</nanosec></period></deadline></qos>
      <times><heartbeatResponseDelay><sec>0</sec><nanosec>0</nanosec></heartbeatResponseDelay></times>
    </data_reader>
    <data_writer profile_name="stt.tube.lockstep.writer">
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time></reliability><durability><kind>VOLATILE</kind></durability><deadline><period><sec>5</sec><nanosec>0</nanosec></period></deadline></qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>2000000</nanosec></heartbeatPeriod><nackResponseDelay><sec>0</sec><nanosec>0</nanosec></nackResponseDelay></times>
    </data_writer>
    <data_reader profile_name="stt.tube.lockstep.reader">
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>VOLATILE</kind></durability><deadline><period><sec>10</sec><nanosec>0</nanosec></period></deadline></qos>
      <times><heartbeatResponseDelay><sec>0</sec><nanosec>0</nanosec></heartbeatResponseDelay></times>
    </data_reader>
    <data_writer profile_name="stt.command.lockstep.writer">
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time></reliability><durability><kind>VOLATILE</kind></durability><deadline><period><sec>5</sec><nanosec>0</nanosec></period></deadline></qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>2000000</nanosec></heartbeatPeriod><nackResponseDelay><sec>0</sec><nanosec>0</nanosec></nackResponseDelay></times>
    </data_writer>
    <data_reader profile_name="stt.command.lockstep.reader">
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>VOLATILE</kind></durability><deadline><period><sec>10</sec><nanosec>0</nanosec></period></deadline></qos>
      <times><heartbeatResponseDelay><sec>0</sec><nanosec>0</nanosec></heartbeatResponseDelay></times>
    </data_reader>
    <data_writer profile_name="stt.plant_state.realtime.writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos><reliability><kind>BEST_EFFORT</kind></reliability><durability><kind>VOLATILE</kind></durability></qos>
    </data_writer>
    <data_reader profile_name="stt.plant_state.realtime.reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos><reliability><kind>BEST_EFFORT</kind></reliability><durability><kind>VOLATILE</kind></durability></qos>
    </data_reader>
    <data_writer profile_name="stt.obstacle_measurements.realtime.writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos><reliability><kind>BEST_EFFORT</kind></reliability><durability><kind>VOLATILE</kind></durability></qos>
    </data_writer>
    <data_reader profile_name="stt.obstacle_measurements.realtime.reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos><reliability><kind>BEST_EFFORT</kind></reliability><durability><kind>VOLATILE</kind></durability></qos>
    </data_reader>
    <data_writer profile_name="stt.obstacle_estimates.realtime.writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos><reliability><kind>BEST_EFFORT</kind></reliability><durability><kind>VOLATILE</kind></durability></qos>
    </data_writer>
    <data_reader profile_name="stt.obstacle_estimates.realtime.reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos><reliability><kind>BEST_EFFORT</kind></reliability><durability><kind>VOLATILE</kind></durability></qos>
    </data_reader>
    <data_writer profile_name="stt.tube.realtime.writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos><reliability><kind>BEST_EFFORT</kind></reliability><durability><kind>VOLATILE</kind></durability><deadline><period><sec>0</sec><nanosec>20000000</nanosec></period></deadline></qos>
    </data_writer>
    <data_reader profile_name="stt.tube.realtime.reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos><reliability><kind>BEST_EFFORT</kind></reliability><durability><kind>VOLATILE</kind></durability><deadline><period><sec>0</sec><nanosec>50000000</nanosec></period></deadline></qos>
    </data_reader>
    <data_writer profile_name="stt.command.realtime.writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos><reliability><kind>BEST_EFFORT</kind></reliability><durability><kind>VOLATILE</kind></durability><deadline><period><sec>0</sec><nanosec>5000000</nanosec></period></deadline></qos>
    </data_writer>
    <data_reader profile_name="stt.command.realtime.reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos><reliability><kind>BEST_EFFORT</kind></reliability><durability><kind>VOLATILE</kind></durability><deadline><period><sec>0</sec><nanosec>20000000</nanosec></period></deadline></qos>
    </data_reader>
    <data_writer profile_name="stt.sim_events.writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>100</depth></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability></qos>
    </data_writer>
    <data_reader profile_name="stt.sim_events.reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>100</depth></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability></qos>
    </data_reader>
    <data_writer profile_name="stt.health.writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>10</depth></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time></reliability><durability><kind>VOLATILE</kind></durability></qos>
    </data_writer>
    <data_reader profile_name="stt.health.reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>10</depth></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>VOLATILE</kind></durability></qos>
    </data_reader>
    <!-- run_control as sim_events; cmd_vel and odom as in loopback.xml (docs/BRIDGE.md). -->
    <data_writer profile_name="stt.run_control.writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>100</depth></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability></qos>
    </data_writer>
    <data_reader profile_name="stt.run_control.reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>100</depth></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability></qos>
    </data_reader>
    <data_writer profile_name="stt.cmd_vel.writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind><max_blocking_time><sec>0</sec><nanosec>10000000</nanosec></max_blocking_time></reliability><durability><kind>VOLATILE</kind></durability></qos>
    </data_writer>
    <data_reader profile_name="stt.cmd_vel.reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos><reliability><kind>BEST_EFFORT</kind></reliability><durability><kind>VOLATILE</kind></durability></qos>
    </data_reader>
    <data_writer profile_name="stt.odom.writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind><max_blocking_time><sec>0</sec><nanosec>10000000</nanosec></max_blocking_time></reliability><durability><kind>VOLATILE</kind></durability></qos>
    </data_writer>
    <data_reader profile_name="stt.odom.reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos><reliability><kind>BEST_EFFORT</kind></reliability><durability><kind>VOLATILE</kind></durability></qos>
    </data_reader>
    <!-- rt/stt/tube_checkpoint: the realtime tube generator's checkpoint of its last tube, read
         back by a restarted generator (services/stages/tube_generator/checkpoint.hpp, docs/FAULTS.md):
         reliable, durability TRANSIENT in Fast DDS's SQLite persistence under a fixed persistence
         GUID (the process sets the file: one per run). The writer keeps 2 (a SIGKILL between the
         removal of the oldest row and the insertion of the new one leaves 1), the reader 1.
         About 10 Hz, written off the tube loop's thread. -->
    <data_writer profile_name="stt.tube_checkpoint.writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>2</depth></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind><max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time></reliability><durability><kind>TRANSIENT</kind></durability></qos>
      <propertiesPolicy><properties>
        <property><name>dds.persistence.plugin</name><value>builtin.SQLITE3</value></property>
        <property><name>dds.persistence.guid</name><value>73.74.74.2e.74.75.62.65.2e.63.6b.70|00.00.01.03</value></property>
      </properties></propertiesPolicy>
    </data_writer>
    <data_reader profile_name="stt.tube_checkpoint.reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability></qos>
    </data_reader>
  </profiles>
</dds>
