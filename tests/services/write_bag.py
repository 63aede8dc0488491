#!/usr/bin/env python3
"""Write a ROS 2 bag (rosbag2 sqlite3 layout) from `stt-topic echo --raw` captures.

    write_bag.py BAG_DIR TOPIC=TYPE=CAPTURE [...]
e.g. /stt/plant_state=stt_msgs/msg/PlantState=plant.hex. Each capture holds one hex payload (CDR
with its encapsulation header) per sample, "---" after each. The rows are what rosbag2's sqlite3
storage writes (tables schema, metadata, topics, messages, message_definitions); the receive
timestamp of a message is its header stamp (the first 8 bytes after the encapsulation header).
"""
import os
import sqlite3
import struct
import sys

QOS = ("- history: 3\n  depth: 0\n  reliability: 1\n  durability: 2\n"
       "  deadline:\n    sec: 2147483647\n    nsec: 4294967295\n"
       "  lifespan:\n    sec: 2147483647\n    nsec: 4294967295\n"
       "  liveliness: 1\n  liveliness_lease_duration:\n    sec: 2147483647\n"
       "    nsec: 4294967295\n  avoid_ros_namespace_conventions: false")


def main():
    bag, specs = sys.argv[1], sys.argv[2:]
    os.makedirs(bag, exist_ok=True)
    db_name = os.path.basename(os.path.normpath(bag)) + "_0.db3"
    con = sqlite3.connect(os.path.join(bag, db_name))
    con.executescript("""
CREATE TABLE schema(schema_version INTEGER PRIMARY KEY, ros_distro TEXT NOT NULL);
CREATE TABLE metadata(id INTEGER PRIMARY KEY, metadata_version INTEGER NOT NULL,
                      metadata TEXT NOT NULL);
CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL,
                    serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL,
                    type_description_hash TEXT NOT NULL);
CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL,
                      timestamp INTEGER NOT NULL, data BLOB NOT NULL);
CREATE TABLE message_definitions(id INTEGER PRIMARY KEY, topic_type TEXT NOT NULL,
                                 encoding TEXT NOT NULL, encoded_message_definition TEXT NOT NULL,
                                 type_description_hash TEXT NOT NULL);
CREATE INDEX timestamp_idx ON messages (timestamp ASC);
INSERT INTO schema VALUES (4, 'humble');
""")
    counts = []
    for topic_id, spec in enumerate(specs, 1):
        topic, type_name, capture = spec.split("=")
        con.execute("INSERT INTO topics VALUES (?, ?, ?, 'cdr', ?, '')",
                    (topic_id, topic, type_name, QOS))
        con.execute("INSERT INTO message_definitions VALUES (?, ?, 'ros2idl', '', '')",
                    (topic_id, type_name))
        n = 0
        with open(capture) as f:
            for line in f:
                line = line.strip()
                if not line or line == "---" or line.startswith("#"):
                    continue
                data = bytes.fromhex(line)
                sec, nanosec = struct.unpack_from("<iI", data, 4)
                con.execute("INSERT INTO messages (topic_id, timestamp, data) VALUES (?, ?, ?)",
                            (topic_id, sec * 1000000000 + nanosec, data))
                n += 1
        counts.append((topic, type_name, n))
    con.commit()
    con.close()
    with open(os.path.join(bag, "metadata.yaml"), "w") as f:
        f.write("rosbag2_bagfile_information:\n  version: 5\n  storage_identifier: sqlite3\n"
                "  relative_file_paths:\n    - %s\n  message_count: %d\n"
                "  topics_with_message_count:\n" % (db_name, sum(c for _, _, c in counts)))
        for topic, type_name, n in counts:
            f.write("    - topic_metadata:\n        name: %s\n        type: %s\n"
                    "        serialization_format: cdr\n      message_count: %d\n"
                    % (topic, type_name, n))
    for topic, _, n in counts:
        print("%s: %d messages" % (topic, n))


if __name__ == "__main__":
    main()
