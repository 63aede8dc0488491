<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <!-- The QoS of every data writer and data reader of the stack, in one file. Every DDS process
       loads it together with its transport profile (the profile option, default loopback.xml): the
       transport files (loopback.xml, shm_only.xml, lossy_udp.xml, multihost_*.xml) hold only
       transports and the participant profile 'stt_participant'; a transport file that defines an
       endpoint profile is refused (Fast DDS would keep whichever of two same-named profiles it
       loaded first). tests/services/profiles_test.cpp
       checks that every shipped transport file gives each endpoint exactly this QoS. -->
  <profiles>
    <!-- ================= Endpoint QoS =================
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
           requests 50 ms), command (writer 5 ms, reader 20 ms) and plant state (5 ms both:
           five plant periods); the controller's and the plant's stale limits are checked on
           wall time in the services, the DDS deadline misses are counted and published in
           health.
         Liveliness on every endpoint: AUTOMATIC (asserted by the participant). Realtime: lease
           25 ms (25 periods of the 1 kHz loop), announced every 5 ms; lockstep, health and
           sim_events: lease 1 s, announced every 0.2 s. A killed or hung process is noticed by
           its readers within the lease (Reader::writer_lost), not by an idle timer.
         sim_events: RELIABLE + KEEP_LAST 100 + TRANSIENT_LOCAL: rare, must not be lost, and a
           late joiner (a restarted stage) still learns that the run has finished or aborted.
         health: RELIABLE + KEEP_LAST 10 + VOLATILE: periodic (1 Hz), keep-last never blocks.
         run_control: as sim_events (the plant's start/end/fault of a run; docs/BRIDGE.md).
         cmd_vel, odom (ROS 2 topics of a diff-drive base): writers RELIABLE + KEEP_LAST 1 (a
           ROS 2 subscriber with the default QoS matches), readers BEST_EFFORT + KEEP_LAST 1
           (match a reliable or a best-effort ROS 2 publisher); only the newest sample counts.
    -->
    <data_writer profile_name="stt.plant_state.lockstep.writer">
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time></reliability><durability><kind>VOLATILE</kind></durability><deadline><period><sec>5</sec><nanosec>0</nanosec></period></deadline><liveliness><kind>AUTOMATIC</kind><lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration><announcement_period><sec>0</sec><nanosec>200000000</nanosec></announcement_period></liveliness></qos>
    </data_writer>
    <data_reader profile_name="stt.plant_state.lockstep.reader">
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>VOLATILE</kind></durability><deadline><period><sec>10</sec><nanosec>0</nanosec></period></deadline><liveliness><kind>AUTOMATIC</kind><lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration></liveliness></qos>
    </data_reader>
    <data_writer profile_name="stt.obstacle_measurements.lockstep.writer">
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time></reliability><durability><kind>VOLATILE</kind></durability><deadline><period><sec>5</sec><nanosec>0</nanosec></period></deadline><liveliness><kind>AUTOMATIC</kind><lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration><announcement_period><sec>0</sec><nanosec>200000000</nanosec></announcement_period></liveliness></qos>
    </data_writer>
    <data_reader profile_name="stt.obstacle_measurements.lockstep.reader">
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>VOLATILE</kind></durability><deadline><period><sec>10</sec><nanosec>0</nanosec></period></deadline><liveliness><kind>AUTOMATIC</kind><lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration></liveliness></qos>
    </data_reader>
    <data_writer profile_name="stt.obstacle_estimates.lockstep.writer">
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time></reliability><durability><kind>VOLATILE</kind></durability><deadline><period><sec>5</sec><nanosec>0</nanosec></period></deadline><liveliness><kind>AUTOMATIC</kind><lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration><announcement_period><sec>0</sec><nanosec>200000000</nanosec></announcement_period></liveliness></qos>
    </data_writer>
    <data_reader profile_name="stt.obstacle_estimates.lockstep.reader">
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>VOLATILE</kind></durability><deadline><period><sec>10</sec><nanosec>0</nanosec></period></deadline><liveliness><kind>AUTOMATIC</kind><lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration></liveliness></qos>
    </data_reader>
    <data_writer profile_name="stt.tube.lockstep.writer">
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time></reliability><durability><kind>VOLATILE</kind></durability><deadline><period><sec>5</sec><nanosec>0</nanosec></period></deadline><liveliness><kind>AUTOMATIC</kind><lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration><announcement_period><sec>0</sec><nanosec>200000000</nanosec></announcement_period></liveliness></qos>
    </data_writer>
    <data_reader profile_name="stt.tube.lockstep.reader">
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>VOLATILE</kind></durability><deadline><period><sec>10</sec><nanosec>0</nanosec></period></deadline><liveliness><kind>AUTOMATIC</kind><lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration></liveliness></qos>
    </data_reader>
    <data_writer profile_name="stt.command.lockstep.writer">
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time></reliability><durability><kind>VOLATILE</kind></durability><deadline><period><sec>5</sec><nanosec>0</nanosec></period></deadline><liveliness><kind>AUTOMATIC</kind><lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration><announcement_period><sec>0</sec><nanosec>200000000</nanosec></announcement_period></liveliness></qos>
    </data_writer>
    <data_reader profile_name="stt.command.lockstep.reader">
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>VOLATILE</kind></durability><deadline><period><sec>10</sec><nanosec>0</nanosec></period></deadline><liveliness><kind>AUTOMATIC</kind><lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration></liveliness></qos>
    </data_reader>
    <data_writer profile_name="stt.plant_state.realtime.writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos><reliability><kind>BEST_EFFORT</kind></reliability><durability><kind>VOLATILE</kind></durability><liveliness><kind>AUTOMATIC</kind><lease_duration><sec>0</sec><nanosec>25000000</nanosec></lease_duration><announcement_period><sec>0</sec><nanosec>5000000</nanosec></announcement_period></liveliness><deadline><period><sec>0</sec><nanosec>5000000</nanosec></period></deadline></qos>
    </data_writer>
    <data_reader profile_name="stt.plant_state.realtime.reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos><reliability><kind>BEST_EFFORT</kind></reliability><durability><kind>VOLATILE</kind></durability><liveliness><kind>AUTOMATIC</kind><lease_duration><sec>0</sec><nanosec>25000000</nanosec></lease_duration></liveliness><deadline><period><sec>0</sec><nanosec>5000000</nanosec></period></deadline></qos>
    </data_reader>
    <data_writer profile_name="stt.obstacle_measurements.realtime.writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos><reliability><kind>BEST_EFFORT</kind></reliability><durability><kind>VOLATILE</kind></durability><liveliness><kind>AUTOMATIC</kind><lease_duration><sec>0</sec><nanosec>25000000</nanosec></lease_duration><announcement_period><sec>0</sec><nanosec>5000000</nanosec></announcement_period></liveliness></qos>
    </data_writer>
    <data_reader profile_name="stt.obstacle_measurements.realtime.reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos><reliability><kind>BEST_EFFORT</kind></reliability><durability><kind>VOLATILE</kind></durability><liveliness><kind>AUTOMATIC</kind><lease_duration><sec>0</sec><nanosec>25000000</nanosec></lease_duration></liveliness></qos>
    </data_reader>
    <data_writer profile_name="stt.obstacle_estimates.realtime.writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos><reliability><kind>BEST_EFFORT</kind></reliability><durability><kind>VOLATILE</kind></durability><liveliness><kind>AUTOMATIC</kind><lease_duration><sec>0</sec><nanosec>25000000</nanosec></lease_duration><announcement_period><sec>0</sec><nanosec>5000000</nanosec></announcement_period></liveliness></qos>
    </data_writer>
    <data_reader profile_name="stt.obstacle_estimates.realtime.reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos><reliability><kind>BEST_EFFORT</kind></reliability><durability><kind>VOLATILE</kind></durability><liveliness><kind>AUTOMATIC</kind><lease_duration><sec>0</sec><nanosec>25000000</nanosec></lease_duration></liveliness></qos>
    </data_reader>
    <data_writer profile_name="stt.tube.realtime.writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos><reliability><kind>BEST_EFFORT</kind></reliability><durability><kind>VOLATILE</kind></durability><deadline><period><sec>0</sec><nanosec>20000000</nanosec></period></deadline><liveliness><kind>AUTOMATIC</kind><lease_duration><sec>0</sec><nanosec>25000000</nanosec></lease_duration><announcement_period><sec>0</sec><nanosec>5000000</nanosec></announcement_period></liveliness></qos>
    </data_writer>
    <data_reader profile_name="stt.tube.realtime.reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos><reliability><kind>BEST_EFFORT</kind></reliability><durability><kind>VOLATILE</kind></durability><deadline><period><sec>0</sec><nanosec>50000000</nanosec></period></deadline><liveliness><kind>AUTOMATIC</kind><lease_duration><sec>0</sec><nanosec>25000000</nanosec></lease_duration></liveliness></qos>
    </data_reader>
    <data_writer profile_name="stt.command.realtime.writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos><reliability><kind>BEST_EFFORT</kind></reliability><durability><kind>VOLATILE</kind></durability><deadline><period><sec>0</sec><nanosec>5000000</nanosec></period></deadline><liveliness><kind>AUTOMATIC</kind><lease_duration><sec>0</sec><nanosec>25000000</nanosec></lease_duration><announcement_period><sec>0</sec><nanosec>5000000</nanosec></announcement_period></liveliness></qos>
    </data_writer>
    <data_reader profile_name="stt.command.realtime.reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos><reliability><kind>BEST_EFFORT</kind></reliability><durability><kind>VOLATILE</kind></durability><deadline><period><sec>0</sec><nanosec>20000000</nanosec></period></deadline><liveliness><kind>AUTOMATIC</kind><lease_duration><sec>0</sec><nanosec>25000000</nanosec></lease_duration></liveliness></qos>
    </data_reader>
    <data_writer profile_name="stt.sim_events.writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>100</depth></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability><liveliness><kind>AUTOMATIC</kind><lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration><announcement_period><sec>0</sec><nanosec>200000000</nanosec></announcement_period></liveliness></qos>
    </data_writer>
    <data_reader profile_name="stt.sim_events.reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>100</depth></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability><liveliness><kind>AUTOMATIC</kind><lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration></liveliness></qos>
    </data_reader>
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
    <data_writer profile_name="stt.health.writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>10</depth></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time></reliability><durability><kind>VOLATILE</kind></durability><liveliness><kind>AUTOMATIC</kind><lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration><announcement_period><sec>0</sec><nanosec>200000000</nanosec></announcement_period></liveliness></qos>
    </data_writer>
    <data_reader profile_name="stt.health.reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>10</depth></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>VOLATILE</kind></durability><liveliness><kind>AUTOMATIC</kind><lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration></liveliness></qos>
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
