// Opens an stt-record bag with Foxglove's rosbag2 reader (@foxglove/rosbag2-web on sql.js) and
// decodes every message with @foxglove/rosmsg2-serialization from the ros2idl definitions stored
// in the bag (parsed by @foxglove/ros2idl-parser); nothing here knows the stt_msgs types.
//   node read_bag.js BAG_FOLDER PLANT_STATES_CSV
// Prints per-topic counts; writes "seq,t,x...,v..." of every /stt/plant_state to the CSV.
// Exit 1 when a message does not decode, leaves trailing bytes, or a type has no definition.
"use strict";
const fs = require("fs");
const path = require("path");
const { SqliteSqljs } = require("@foxglove/rosbag2-web");
const { parseRos2idl } = require("@foxglove/ros2idl-parser");
const { MessageReader } = require("@foxglove/rosmsg2-serialization");
const initSqlJs = require("sql.js");

async function main() {
  const [bagDir, statesCsv] = process.argv.slice(2);
  const meta = fs.readFileSync(path.join(bagDir, "metadata.yaml"), "utf8");
  const file = /relative_file_paths:\s*\n\s*- (\S+)/.exec(meta)[1];
  const bytes = new Uint8Array(fs.readFileSync(path.join(bagDir, file)));

  // The stored definitions (rosbag2-web reads topics and messages, not this table).
  const SQL = await initSqlJs();
  const raw = new SQL.Database(bytes);
  const defs = new Map();
  for (const [type, encoding, text] of raw.exec(
    "SELECT topic_type, encoding, encoded_message_definition FROM message_definitions",
  )[0].values) {
    defs.set(type, { encoding, text });
  }
  raw.close();

  // Node: hand the wasm binary over (its loader would fetch() a file path otherwise).
  await SqliteSqljs.Initialize({
    wasmBinary: fs.readFileSync(require.resolve("@foxglove/sql.js/dist/sql-wasm.wasm")),
  });
  const db = new SqliteSqljs(bytes);
  await db.open();
  const topics = await db.readTopics();
  const readers = new Map();
  let failures = 0;
  for (const t of topics) {
    const d = defs.get(t.type);
    if (!d || d.encoding !== "ros2idl") {
      console.error(`${t.name}: no ros2idl definition of ${t.type}`);
      failures++;
      continue;
    }
    const parsed = parseRos2idl(d.text);
    // MessageReader decodes with the first non-constant definition; the type's own struct must
    // be that one. (Files with several structs list the helper struct first.)
    const index = parsed.findIndex((p) => p.name === t.type);
    if (index < 0) {
      console.error(`${t.name}: the definition of ${t.type} does not define it`);
      failures++;
      continue;
    }
    if (index > 0) {
      console.error(`note: ${t.type}: its struct is not the first one in its definition`);
      parsed.unshift(parsed.splice(index, 1)[0]);
    }
    readers.set(t.name, new MessageReader(parsed));
  }

  const counts = new Map();
  const states = [];
  for await (const m of db.readMessages()) {
    const reader = readers.get(m.topic.name);
    if (!reader) continue;
    let value;
    try {
      value = reader.readMessage(m.data);
    } catch (e) {
      if (failures++ < 10) console.error(`${m.topic.name}: message does not decode: ${e.message}`);
      continue;
    }
    // Trailing bytes beyond the padding of the payload to a multiple of 4 (RTPS pads the
    // serialized payload) mean the definition does not describe the data.
    const used = reader.lastReadByteLength();
    if (m.data.length > Math.ceil(used / 4) * 4) {
      if (failures++ < 10) {
        console.error(`${m.topic.name}: ${m.data.length - used} trailing bytes after the message`);
      }
    }
    counts.set(m.topic.name, (counts.get(m.topic.name) ?? 0) + 1);
    if (m.topic.name === "/stt/plant_state") {
      const seq = value.seq ?? value.header.seq;
      const fmt = (x) => (Object.is(x, -0) ? "-0" : String(x));
      states.push([String(seq), fmt(value.t), ...Array.from(value.x, fmt), ...Array.from(value.v, fmt)].join(","));
    }
  }
  await db.close();
  for (const [name, n] of counts) console.log(`${name}: ${n} messages decoded`);
  fs.writeFileSync(statesCsv, states.join("\n") + "\n");
  if (failures) {
    console.error(`${failures} failures`);
    process.exit(1);
  }
}

main().catch((e) => {
  console.error(e.stack || String(e));
  process.exit(1);
});
