// Test tool: prints every plant state of a bag as "seq,t,x...,v..." (17 significant digits),
// decoded with the generated stt_msgs types, so the test can compare them with trace.csv.
#include <cstdio>
#include <iostream>

#include "stt/bag/bag.hpp"
#include "stt_msgs/msg/PlantStatePubSubTypes.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: stt_bag_plant_states BAG\n";
    return 2;
  }
  try {
    const stt::bag::BagReader bag(argv[1]);
    std::int64_t id = -1;
    for (const auto& t : bag.topics()) {
      if (t.name == "/stt/plant_state") id = t.id;
    }
    if (id < 0) {
      std::cerr << "no /stt/plant_state in " << argv[1] << "\n";
      return 1;
    }
    int bad = 0;
    bag.for_each(0, INT64_MAX, [&](const stt::bag::BagMessage& m) {
      if (m.topic_id != id) return true;
      eprosima::fastrtps::rtps::SerializedPayload_t payload(
          static_cast<std::uint32_t>(m.data.size()));
      std::copy(m.data.begin(), m.data.end(), payload.data);
      payload.length = static_cast<std::uint32_t>(m.data.size());
      stt_msgs::msg::PlantState s;
      stt_msgs::msg::PlantStatePubSubType type;
      if (!type.deserialize(&payload, &s)) {
        ++bad;
        return true;
      }
      std::printf("%lld,%.17g", static_cast<long long>(s.seq()), s.t());
      for (double x : s.x()) std::printf(",%.17g", x);
      for (double v : s.v()) std::printf(",%.17g", v);
      std::printf("\n");
      return true;
    });
    if (bad) {
      std::cerr << bad << " plant states did not decode\n";
      return 1;
    }
  } catch (const stt::bag::BagError& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}
