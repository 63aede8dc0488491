// stt-bag info BAG: what `ros2 bag info` prints, read from the database itself (so a bag whose
// recorder was killed, and whose metadata.yaml is behind, still shows every stored message).
// Exit codes: 0 shown, 2 bad command line, 5 the bag cannot be read (message says why).
#include <cstdio>
#include <iostream>

#include <CLI/CLI.hpp>

#include "stt/bag/bag.hpp"
#include "stt/bag/bag_info.hpp"

namespace {

constexpr int kExitConfig = stt::Code(stt::ToolExit::kBadInput);
using stt::bag::kExitBadBag;

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("stt-bag: inspect ROS 2 bags (rosbag2 sqlite3 layout)");
  app.require_subcommand(1);
  std::string path;
  CLI::App* info = app.add_subcommand("info", "print the bag's files, duration, topics and counts");
  info->add_option("bag", path, "bag folder or .db3 file")->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kExitConfig;
  }
  try {
    std::fputs(stt::bag::InfoText(stt::bag::BagReader(path)).c_str(), stdout);
    return 0;
  } catch (const stt::bag::BagError& e) {
    std::cerr << "stt-bag: " << e.what() << "\n";
    return kExitBadBag;
  }
}
