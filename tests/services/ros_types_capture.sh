#!/usr/bin/env bash
# A loopback capture, read by tshark's RTPS dissector, shows the bridge's ROS 2 topics with the
# standard ROS 2 type names: rt/cmd_vel as geometry_msgs::msg::dds_::Twist_ and rt/odom as
# nav_msgs::msg::dds_::Odometry_ (the discovery data every DDS participant sends, which a ROS 2
# graph matches on). Exit 77 (skipped) without tcpdump or tshark.
#   ros_types_capture.sh DOMAIN [SCENARIO]
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
domain=${1:?domain id}
scenario=${2:-$STT_SOURCE_DIR/deploy/scenarios/mobile_robot_2d_diffdrive.yaml}
command -v tcpdump >/dev/null || { echo "SKIP: tcpdump missing"; exit 77; }
command -v tshark >/dev/null || { echo "SKIP: tshark missing"; exit 77; }
spawn "$WORK/tcpdump.log" tcpdump -i lo -U -w "$WORK/capture.pcap" udp
wait_until 20 grep -q "listening on" "$WORK/tcpdump.log" || fail "tcpdump not capturing within 20 s"
args=(--scenario "$scenario" --profile "$PROFILE" --domain "$domain" --out "$WORK" --realtime)
spawn "$WORK/sim.console.log" "$STT_BIN_DIR/stt-diffdrive-sim" "${args[@]}"
spawn "$WORK/bridge.console.log" "$STT_BIN_DIR/stt-diffdrive-bridge" "${args[@]}" --match-timeout 60
# The capture so far, read by tshark (-U: tcpdump writes each packet at once), until it shows
# both endpoints or 60 s pass.
endpoints() {
  tshark -r "$WORK/capture.pcap" -Y rtps -T fields -e rtps.param.topicName -e rtps.param.typeName \
    2>"$WORK/tshark.err" | tr '\t' ' ' | sort -u >"$WORK/endpoints.txt"
  grep -qx "rt/cmd_vel geometry_msgs::msg::dds_::Twist_" "$WORK/endpoints.txt" &&
    grep -qx "rt/odom nav_msgs::msg::dds_::Odometry_" "$WORK/endpoints.txt"
}
wait_until 60 endpoints
reap_all
cat "$WORK/endpoints.txt"
grep -qx "rt/cmd_vel geometry_msgs::msg::dds_::Twist_" "$WORK/endpoints.txt" ||
  fail "no rt/cmd_vel endpoint of type geometry_msgs::msg::dds_::Twist_ in the capture"
grep -qx "rt/odom nav_msgs::msg::dds_::Odometry_" "$WORK/endpoints.txt" ||
  fail "no rt/odom endpoint of type nav_msgs::msg::dds_::Odometry_ in the capture"
echo "PASS ROS 2 type names on the wire"
