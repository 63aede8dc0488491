"""Read the stack's topics from a ROS 2 bag (rosbag2 sqlite3 storage) with the standard library.

A bag is a folder with metadata.yaml and one or more .db3 files (SQLite: tables topics(id, name,
type, serialization_format, ...) and messages(id, topic_id, timestamp, data)); data is the CDR
payload as published, 4-byte encapsulation header included. This module decodes the stt_msgs
types plot_run.py needs (PlantState, Tube, Command, ObstacleMeasurements), their layout as in
idl/msg/*.idl, plain CDR (XCDR1, final types: fastddsgen 2.x and rosidl alike).

    bag = read_bag("run.bag")        # {ROS 2 topic name: [(timestamp ns, decoded dict), ...]}
"""

import glob
import os
import sqlite3
import struct

TOPIC_TYPES = {
    "/stt/plant_state": "stt_msgs/msg/PlantState",
    "/stt/tube": "stt_msgs/msg/Tube",
    "/stt/command": "stt_msgs/msg/Command",
    "/stt/obstacle_measurements": "stt_msgs/msg/ObstacleMeasurements",
}


class BagError(Exception):
    """Not a bag, or a message that does not decode."""


class Cdr:
    """Plain CDR reader; alignment counts from the end of the encapsulation header."""

    def __init__(self, data):
        if len(data) < 4:
            raise BagError("payload shorter than its encapsulation header")
        kind = data[1]  # 0x00 0x00 CDR_BE, 0x00 0x01 CDR_LE
        if data[0] != 0 or kind not in (0, 1):
            raise BagError("encapsulation %02x%02x is not plain CDR" % (data[0], data[1]))
        self.endian = "<" if kind == 1 else ">"
        self.data = memoryview(data)[4:]
        self.pos = 0

    def _take(self, fmt, size):
        self.pos += (-self.pos) % size
        if self.pos + size > len(self.data):
            raise BagError("payload ends inside a field")
        (value,) = struct.unpack_from(self.endian + fmt, self.data, self.pos)
        self.pos += size
        return value

    def int8(self):
        return self._take("b", 1)

    def uint8(self):
        return self._take("B", 1)

    def boolean(self):
        return self._take("B", 1) != 0

    def int32(self):
        return self._take("i", 4)

    def uint32(self):
        return self._take("I", 4)

    def int64(self):
        return self._take("q", 8)

    def uint64(self):
        return self._take("Q", 8)

    def float64(self):
        return self._take("d", 8)

    def string(self):
        length = self.uint32()  # including the terminating NUL
        if length == 0 or self.pos + length > len(self.data):
            raise BagError("bad string length %d" % length)
        text = bytes(self.data[self.pos:self.pos + length - 1]).decode("utf-8")
        self.pos += length
        return text

    def doubles(self):
        return [self.float64() for _ in range(self.uint32())]

    def sequence(self, element):
        return [element(self) for _ in range(self.uint32())]


def _header(c):
    """std_msgs/Header, seq, source_id: the first fields of every stt_msgs topic message."""
    sec = c.int32()
    nanosec = c.uint32()
    return {"stamp_ns": sec * 1000000000 + nanosec, "frame_id": c.string(), "seq": c.int64(),
            "source_id": c.string()}


def decode_plant_state(c):
    m = _header(c)
    m.update(t=c.float64(), x=c.doubles(), v=c.doubles())
    return m


def decode_tube(c):
    m = _header(c)
    m.update(t=c.float64(), center=c.doubles(), center_rate=c.doubles(), radius=c.float64(),
             radius_rate=c.float64(), mode=c.uint8(), nearest_obstacle=c.int32(),
             nearest_distance=c.float64(), reached=c.boolean(), merges=c.int32(),
             acting_sets=c.int32(), crowded=c.int32(), lambda_clamped=c.boolean())
    return m


def decode_command(c):
    m = _header(c)
    m.update(t=c.float64(), tau=c.doubles(), e1=c.float64(), v_r=c.doubles(), e_v=c.doubles(),
             rho_v=c.doubles(), eps_v=c.doubles(), flags=c.uint32())
    return m


def _measurement(c):
    return {"id": c.int32(), "t": c.float64(), "position": c.doubles(), "radius": c.float64()}


def decode_obstacle_measurements(c):
    m = _header(c)
    m.update(t=c.float64(), measurements=c.sequence(_measurement))
    return m


DECODERS = {
    "stt_msgs/msg/PlantState": decode_plant_state,
    "stt_msgs/msg/Tube": decode_tube,
    "stt_msgs/msg/Command": decode_command,
    "stt_msgs/msg/ObstacleMeasurements": decode_obstacle_measurements,
}


def decode(type_name, data):
    if type_name not in DECODERS:
        raise BagError("no decoder for %s" % type_name)
    return DECODERS[type_name](Cdr(bytes(data)))


def is_bag(path):
    return os.path.isfile(os.path.join(path, "metadata.yaml")) and bool(
        glob.glob(os.path.join(path, "*.db3")))


def read_bag(path, topics=tuple(TOPIC_TYPES)):
    """{topic: [(timestamp ns, message dict), ...]} in timestamp order, for the wanted topics
    the bag holds. Raises BagError for a folder that is not a readable sqlite3 bag."""
    if not is_bag(path):
        raise BagError("%s is not a rosbag2 folder (metadata.yaml and a .db3 file)" % path)
    out = {}
    for db in sorted(glob.glob(os.path.join(path, "*.db3"))):
        try:
            con = sqlite3.connect("file:%s?mode=ro" % db, uri=True)
            rows = con.execute(
                "SELECT t.name, t.type, m.timestamp, m.data FROM messages m "
                "JOIN topics t ON m.topic_id = t.id ORDER BY m.timestamp, m.id").fetchall()
            con.close()
        except sqlite3.Error as e:
            raise BagError("%s: %s" % (db, e))
        for name, type_name, stamp, data in rows:
            if name not in topics:
                continue
            if type_name != TOPIC_TYPES.get(name, type_name):
                raise BagError("%s has type %s, expected %s" % (name, type_name,
                                                               TOPIC_TYPES[name]))
            out.setdefault(name, []).append((stamp, decode(type_name, data)))
    return out
