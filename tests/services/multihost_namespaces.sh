#!/usr/bin/env bash
# Multi-host profile (deploy/profiles/multihost_discovery_server.xml) between two network
# namespaces that this test creates and deletes: "host A" (192.168.50.1, the address the profile
# names for the server) runs `fastdds discovery -i 0 -l 192.168.50.1 -p 11811`, stt-plant-sim, stt-world and
# stt-obstacle-tracker; "host B" (192.168.50.2) runs stt-tube-generator and stt-controller. The
# two are joined by one veth pair and nothing else (no route out), so the traffic cannot leave
# them. Lockstep run of a short scenario; the plant must run to the end (EXIT_TASK_MET or
# EXIT_TASK_NOT_MET) and its trace.csv / summary.json must equal stt-sim's; the veth must have
# carried the per-step traffic.
# The server gets a generated UDPv4-only profile (-x) so that nothing of the run goes through
# the host-wide /dev/shm; the four services use the shipped profile unchanged.
#
#   multihost_namespaces.sh DOMAIN [SCENARIO]
#
# Exit 77 (skipped) when network namespaces cannot be used (no `ip`, not root, no netns support).
# Cleanup on success, failure, signal and the internal deadline: the PIDs it started (and what
# is left inside its own namespaces), the namespaces (the veth goes with them) and the Fast DDS
# shared-memory files created during the run that no live process holds.
# Optional: STT_MH_SERVER_IP / STT_MH_PEER_IP (default 192.168.50.1 / .2, a /24): another
# server address is substituted into a copy of the profile in the work folder.
# STT_MH_DISCOVERY=peers: deploy/profiles/multihost_initial_peers.xml instead (SIMPLE discovery,
# both hosts as unicast initial peers, no multicast, no server); the addresses are substituted
# the same way.
# STT_MH_SECURE=1: the same run secured (docs/SECURITY.md): keys from make-keys.sh in the work
# folder, --secure for the four services (and, with the discovery server, an identity for it:
# Fast DDS 2.9.1 has no secured Discovery Server, that run fails; use STT_MH_DISCOVERY=peers).
# tcpdump captures host B's end of the veth; besides the checks above, every service must say
# it runs secured and tshark must find no user DATA in clear, no topic name outside the
# authentication handshake and at least one SRTPS_PREFIX (secure RTPS message) per step; with
# the peers profile no multicast packet may cross the veth.
# STT_MH_FOREIGN_CA=1 (with STT_MH_SECURE=1): host B's two services get keys of another CA (a
# second make-keys.sh folder). Expected, and the only way this variant passes: every service
# gives up after --match-timeout (STT_MH_MATCH_TIMEOUT, default 6 s) with "matching timed out"
# naming an endpoint of the other host, none gets ready, both hosts' participant announcements
# crossed the veth and so did authentication handshake messages (the hosts found each other;
# the authentication refused them).
set -uo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
src=${STT_SOURCE_DIR:-$(cd "$here/../.." && pwd)}
discovery=${STT_MH_DISCOVERY:-server}
case $discovery in
  server) shipped_profile=$src/deploy/profiles/multihost_discovery_server.xml ;;
  peers) shipped_profile=$src/deploy/profiles/multihost_initial_peers.xml ;;
  *) echo "STT_MH_DISCOVERY must be server or peers, not '$discovery'" >&2; exit 2 ;;
esac
export PROFILE=$shipped_profile
source "$here/lib.sh"   # WORK, spawn, reap_all, shm_cleanup, wait_pid, fail; traps EXIT/INT/TERM

domain=${1:?domain id}
scenario=${2:-$STT_SOURCE_DIR/tests/services/data/lockstep_short.yaml}
server_ip=${STT_MH_SERVER_IP:-192.168.50.1}
peer_ip=${STT_MH_PEER_IP:-192.168.50.2}
port=11811
budget=${STT_MH_BUDGET:-480}   # s; below the ctest TIMEOUT (600) so the traps always run
ns_a=stt-mh-$$-a
ns_b=stt-mh-$$-b
veth_a=sttA$$
veth_b=sttB$$
created_ns=()
ds_pid=""

skip() { echo "SKIP: $*" >&2; exit 77; }

# --- cleanup (replaces lib.sh's EXIT trap; same steps plus the namespaces) -------------------
mh_finish() {
  local rc=$? ns pid left
  trap - EXIT
  trap '' INT TERM
  # The discovery server: `fastdds` (python) runs fast-discovery-server as a child; both are in
  # the process group that setsid gave the PID we started.
  if [[ -n $ds_pid ]] && [[ $(ps -o pgid= -p "$ds_pid" 2>/dev/null | tr -d ' ') == "$ds_pid" ]]; then
    kill -TERM -- "-$ds_pid" 2>/dev/null
  fi
  reap_all
  # Whatever still lives in our own namespaces can only have been started by this test.
  for ns in "${created_ns[@]}"; do
    left=$(ip netns pids "$ns" 2>/dev/null)
    if [[ -n $left ]]; then
      echo "cleanup: killing leftover pids in $ns: $left" >&2
      for pid in $left; do kill -KILL "$pid" 2>/dev/null; done
      for _ in $(seq 50); do [[ -z $(ip netns pids "$ns" 2>/dev/null) ]] && break; sleep 0.1; done
    fi
  done
  for ns in "${created_ns[@]}"; do
    ip netns del "$ns" 2>/dev/null || echo "cleanup: could not delete namespace $ns" >&2
  done
  for ns in "${created_ns[@]}"; do
    [[ -e /run/netns/$ns ]] && echo "cleanup: namespace $ns still present" >&2
  done
  ip link show "$veth_a" >/dev/null 2>&1 && ip link del "$veth_a" 2>/dev/null
  ip link show "$veth_b" >/dev/null 2>&1 && ip link del "$veth_b" 2>/dev/null
  shm_cleanup
  if (( rc == 0 || rc == 77 )) && [[ -z ${KEEP_WORK:-} ]]; then rm -rf "$WORK"; else echo "test outputs kept in $WORK" >&2; fi
  exit $rc
}
trap mh_finish EXIT
trap 'echo "interrupted" >&2; exit 130' INT TERM
left_s() { echo $(( budget - SECONDS )); }

# --- prerequisites --------------------------------------------------------------------------
command -v ip >/dev/null || skip "iproute2 'ip' is not installed"
command -v fastdds >/dev/null || skip "the Fast DDS CLI 'fastdds' is not installed"
command -v setsid >/dev/null || skip "'setsid' (util-linux) is not installed"
(( EUID == 0 )) || skip "network namespaces need root (running as uid $EUID)"
ip netns list >/dev/null 2>&1 || skip "'ip netns' is not usable here"
for n in stt-sim stt-plant-sim stt-world stt-obstacle-tracker stt-tube-generator stt-controller; do
  [[ -x $STT_BIN_DIR/$n ]] || fail "$STT_BIN_DIR/$n missing"
done
[[ -f $scenario ]] || fail "scenario $scenario not found"
[[ -f $shipped_profile ]] || fail "profile $shipped_profile not found"

# The shipped profiles name 192.168.50.1 (the server, host A) and, peers profile, 192.168.50.2
# (host B); other addresses -> a copy here.
profile=$shipped_profile
if [[ $server_ip != 192.168.50.1 || $peer_ip != 192.168.50.2 ]]; then
  profile=$WORK/$(basename "$shipped_profile")
  sed -e "s#<address>192.168.50.1</address>#<address>@HOST_A@</address>#" \
      -e "s#<address>192.168.50.2</address>#<address>@HOST_B@</address>#" \
      -e "s#@HOST_A@#$server_ip#; s#@HOST_B@#$peer_ip#" "$shipped_profile" >"$profile"
  grep -q "<address>$server_ip</address>" "$profile" || fail "could not substitute $server_ip into the profile"
  if [[ $discovery == peers ]]; then
    grep -q "<address>$peer_ip</address>" "$profile" || fail "could not substitute $peer_ip into the profile"
  fi
fi
export FASTRTPS_DEFAULT_PROFILES_FILE=$profile
# Nothing from the caller's environment may add discovery servers or change the profile.
unset ROS_DISCOVERY_SERVER FASTDDS_ENVIRONMENT_FILE ROS_SUPER_CLIENT

# --- two "hosts": namespaces joined by a veth pair, nothing else ----------------------------
if ! err=$(ip netns add "$ns_a" 2>&1); then skip "cannot create a network namespace: $err"; fi
created_ns+=("$ns_a")
ip netns add "$ns_b" || fail "cannot create namespace $ns_b"
created_ns+=("$ns_b")
ip link add "$veth_a" netns "$ns_a" type veth peer name "$veth_b" netns "$ns_b" ||
  fail "cannot create the veth pair"
ip -n "$ns_a" addr add "$server_ip/24" dev "$veth_a" || fail "address $server_ip"
ip -n "$ns_b" addr add "$peer_ip/24" dev "$veth_b" || fail "address $peer_ip"
for x in "$ns_a $veth_a" "$ns_b $veth_b"; do
  set -- $x
  ip -n "$1" link set lo up && ip -n "$1" link set "$2" up || fail "link up in $1"
done
# Fast DDS lists the interfaces when a participant starts: wait until both ends have carrier.
deadline=$((SECONDS + 10))
until [[ $(ip -n "$ns_a" -br link show "$veth_a" | awk '{print $2}') == UP &&
         $(ip -n "$ns_b" -br link show "$veth_b" | awk '{print $2}') == UP ]]; do
  (( SECONDS > deadline )) && fail "the veth pair did not come up"
  sleep 0.1
done
echo "namespaces: $ns_a ($veth_a $server_ip) <-> $ns_b ($veth_b $peer_ip); profile $profile"
ip -n "$ns_a" -br addr; ip -n "$ns_b" -br addr

in_a() { ip netns exec "$ns_a" "$@"; }   # short commands only; processes: spawn ... ip netns exec
counter() { ip netns exec "$1" cat "/sys/class/net/$2/statistics/$3" 2>/dev/null || echo 0; }

# --- reference: the in-process runner (not needed when nothing may run) -----------------------
if [[ ${STT_MH_FOREIGN_CA:-} != 1 ]]; then
  spawn "$WORK/sim.log" "$STT_BIN_DIR/stt-sim" "$scenario" --out "$WORK/sim" --quiet
  rc=0; wait_pid "$SPAWNED_PID" 120 || rc=$?
  (( rc == 124 )) && fail "stt-sim timed out"
  (( rc == EXIT_TASK_MET || rc == EXIT_TASK_NOT_MET )) ||
    { cat "$WORK/sim.log" >&2; fail "stt-sim exited with $rc ($(exit_name "$rc"))"; }
fi

# --- DDS-Security (STT_MH_SECURE=1) ----------------------------------------------------------
secure_a=() secure_b=()
server_security=""
foreign_ca=${STT_MH_FOREIGN_CA:-}
[[ -z $foreign_ca || ${STT_MH_SECURE:-} == 1 ]] || fail "STT_MH_FOREIGN_CA=1 needs STT_MH_SECURE=1"
if [[ ${STT_MH_SECURE:-} == 1 ]]; then
  server_identity=()
  [[ $discovery == server ]] && server_identity=(--identity stt-discovery-server "" "")
  if [[ $foreign_ca == 1 ]]; then
    # Same process names, same governance and grants, but another CA: host B's identities and
    # permissions are valid in themselves (they pass the services' own checks) and foreign to
    # host A's. (Both folders at once: make-keys.sh mostly waits.)
    spawn "$WORK/make-keys-foreign.log" "$src/deploy/security/make-keys.sh" "$WORK/keys-foreign"
    foreign_keys_pid=$SPAWNED_PID
  fi
  "$src/deploy/security/make-keys.sh" "$WORK/keys" "${server_identity[@]}" \
    >"$WORK/make-keys.log" 2>&1 || { cat "$WORK/make-keys.log" >&2; fail "make-keys.sh failed"; }
  secure_a=(--secure "$WORK/keys") secure_b=(--secure "$WORK/keys")
  if [[ $foreign_ca == 1 ]]; then
    wait_pid "$foreign_keys_pid" 60 ||
      { cat "$WORK/make-keys-foreign.log" >&2; fail "make-keys.sh (foreign CA) failed"; }
    cmp -s "$WORK/keys/ca.pem" "$WORK/keys-foreign/ca.pem" && fail "the two CAs are the same"
    secure_b=(--secure "$WORK/keys-foreign")
  fi
  if [[ $discovery == server ]]; then
    ds=$WORK/keys/stt-discovery-server a=dds.sec.auth.builtin.PKI-DH p=dds.sec.access.builtin.Access-Permissions
    server_security="<propertiesPolicy><properties>"
    for kv in "dds.sec.auth.plugin=builtin.PKI-DH" "$a.identity_ca=file://$WORK/keys/ca.pem" \
              "$a.identity_certificate=file://$ds/cert.pem" "$a.private_key=file://$ds/key.pem" \
              "dds.sec.access.plugin=builtin.Access-Permissions" "$p.permissions_ca=file://$WORK/keys/ca.pem" \
              "$p.governance=file://$WORK/keys/governance.p7s" "$p.permissions=file://$ds/permissions.p7s" \
              "dds.sec.crypto.plugin=builtin.AES-GCM-GMAC"; do
      server_security+="<property><name>${kv%%=*}</name><value>${kv#*=}</value></property>"
    done
    server_security+="</properties></propertiesPolicy>"
  fi
  echo "secured run: keys in $WORK/keys${foreign_ca:+ (host A), $WORK/keys-foreign (host B, another CA)}"
fi

# --- discovery server on host A -------------------------------------------------------------
if [[ $discovery == server ]]; then
  # Not the stack profile (a CLIENT profile). Its own profile (-x) keeps it on UDPv4 only: with the
  # built-in transports it would also open shared memory, which is host-wide (/dev/shm), not inside
  # the namespaces. With -x, fastdds 2.9 takes the role from the XML (SIMPLE if absent), so the
  # file says SERVER and the same prefix/locator as -i 0 -l ... -p ... .
  cat >"$WORK/discovery_server.xml" <<XML
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor><transport_id>udp_unicast</transport_id><type>UDPv4</type></transport_descriptor>
    </transport_descriptors>
    <participant profile_name="stt_discovery_server" is_default_profile="true">
      <rtps>
        <prefix>44.53.00.5f.45.50.52.4f.53.49.4d.41</prefix>
        <userTransports><transport_id>udp_unicast</transport_id></userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config><discoveryProtocol>SERVER</discoveryProtocol></discovery_config>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>$server_ip</address><port>$port</port></udpv4></locator>
          </metatrafficUnicastLocatorList>
        </builtin>
        $server_security
      </rtps>
    </participant>
  </profiles>
</dds>
XML
  spawn "$WORK/discovery_server.log" setsid ip netns exec "$ns_a" \
    env -u FASTRTPS_DEFAULT_PROFILES_FILE \
    fastdds discovery -i 0 -l "$server_ip" -p "$port" -x "$WORK/discovery_server.xml"
  ds_pid=$SPAWNED_PID
  deadline=$((SECONDS + 15))
  # (Fast DDS binds its UDP receivers to any address: look for the port.)
  until in_a ss -Hlun 2>/dev/null | grep -Eq "(\\*|0\\.0\\.0\\.0|$server_ip):$port\\b" &&
        grep -q 'Participant Type: *SERVER' "$WORK/discovery_server.log"; do
    kill -0 "$ds_pid" 2>/dev/null || { cat "$WORK/discovery_server.log" >&2; fail "discovery server exited"; }
    (( SECONDS > deadline )) && { cat "$WORK/discovery_server.log" >&2; fail "no SERVER listening on $server_ip:$port"; }
    sleep 0.1
  done
  echo "discovery server listening on $server_ip:$port in $ns_a (pid $ds_pid)"
fi

# --- the stack: plant + tracker on host A, tube generator + controller on host B ---------------
out_a=$WORK/hostA; out_b=$WORK/hostB
mkdir -p "$out_a" "$out_b"
# Secured run: capture what crosses the veth (host B's end) to judge it with tshark below.
tcpdump_pid=""
stop_capture() {  # tcpdump writes each packet at once (-U); let the last ones land
  sleep 1
  kill -INT "$tcpdump_pid" 2>/dev/null
  wait_pid "$tcpdump_pid" 20 >/dev/null
}
handshake='rtps.sm.wrEntityId == 0x000201c3'   # ParticipantStatelessMessage: the authentication
participant_announcement='rtps.sm.wrEntityId == 0x000100c2'   # SPDP: a participant's announcement
if [[ ${STT_MH_SECURE:-} == 1 ]]; then
  command -v tcpdump >/dev/null || fail "tcpdump is not installed (deploy/install-deps.sh)"
  command -v tshark >/dev/null || fail "tshark is not installed (deploy/install-deps.sh)"
  spawn "$WORK/tcpdump.log" ip netns exec "$ns_b" tcpdump -i "$veth_b" -U -n -w "$WORK/veth.pcap" udp
  tcpdump_pid=$SPAWNED_PID
  deadline=$((SECONDS + 20))
  until grep -q "listening on $veth_b" "$WORK/tcpdump.log"; do
    kill -0 "$tcpdump_pid" 2>/dev/null || { cat "$WORK/tcpdump.log" >&2; fail "tcpdump exited"; }
    (( SECONDS > deadline )) && fail "tcpdump did not start"
    sleep 0.05
  done
fi
tx0=$(counter "$ns_b" "$veth_b" tx_packets); rx0=$(counter "$ns_b" "$veth_b" rx_packets)
declare -A pid_of=() out_of=()
match_args=()
[[ $foreign_ca == 1 ]] && match_args=(--match-timeout "${STT_MH_MATCH_TIMEOUT:-6}")
start() {  # start NAMESPACE OUT NAME   (ip netns exec execs the binary: the PID is the process's)
  local ns=$1 out=$2 name=$3 sec
  if [[ $ns == "$ns_a" ]]; then sec=("${secure_a[@]}"); else sec=("${secure_b[@]}"); fi
  spawn "$out/$name.console.log" ip netns exec "$ns" "$STT_BIN_DIR/$name" --scenario "$scenario" \
    --profile "$profile" --domain "$domain" --out "$out" --timeout 10 "${match_args[@]}" "${sec[@]}"
  pid_of[$name]=$SPAWNED_PID; out_of[$name]=$out
}
start "$ns_a" "$out_a" stt-obstacle-tracker
start "$ns_b" "$out_b" stt-tube-generator
start "$ns_b" "$out_b" stt-controller
start "$ns_a" "$out_a" stt-world
start "$ns_a" "$out_a" stt-plant-sim
names=(stt-world stt-obstacle-tracker stt-tube-generator stt-controller stt-plant-sim)
via=$([[ $discovery == server ]] && echo "through the discovery server" || echo "over the initial peers")

if [[ $foreign_ca == 1 ]]; then
  # Host B's CA is not host A's: authentication between the hosts must fail, so every service
  # with an endpoint on the other host gives up after --match-timeout with "matching timed out",
  # naming such an endpoint, and none may have announced itself ready. (A process added to the
  # stack later is checked only once it is listed here with one of its other-host topics.)
  declare -A other_host_topic=([stt-plant-sim]=rt/stt/command [stt-obstacle-tracker]=rt/stt/obstacle_estimates
                               [stt-tube-generator]=rt/stt/plant_state [stt-controller]=rt/stt/plant_state)
  for n in stt-obstacle-tracker stt-tube-generator stt-controller stt-plant-sim; do
    rc=0; wait_pid "${pid_of[$n]}" 60 || rc=$?
    (( rc == 124 )) && fail "$n still runs 60 s after start: it did not give up matching"
    log=${out_of[$n]}/$n.console.log
    [[ ! -f ${out_of[$n]}/$n.ready ]] ||
      { tail -n 5 "$log" >&2; fail "$n matched the stack although host B has keys of another CA"; }
    (( rc == EXIT_FAULT )) || { tail -n 5 "$log" >&2; fail "$n exited with $rc, expected $EXIT_FAULT (fault: no match)"; }
    line=$(grep -m1 'matching timed out' "$log") ||
      { tail -n 5 "$log" >&2; fail "$n exited without 'matching timed out'"; }
    [[ $line == *"${other_host_topic[$n]} "* ]] ||
      { echo "$line" >&2; fail "$n did not report the other host's ${other_host_topic[$n]} as unmatched"; }
    echo "$n refused the other host as expected: ${line##*matching timed out: }" | cut -c1-200
  done
  tx=$(( $(counter "$ns_b" "$veth_b" tx_packets) - tx0 ))
  rx=$(( $(counter "$ns_b" "$veth_b" rx_packets) - rx0 ))
  echo "veth $veth_b (host B) while refused: $tx packets sent, $rx received"
  # The hosts did reach each other (participant announcements both ways) and began to
  # authenticate (handshake messages): the refusal is the authentication's, not a network that
  # carried nothing. Only one side of a pair sends the handshake request (PKI-DH picks the side
  # by comparing the participants' GUIDs) and the other side, failing to validate the foreign
  # certificate, sends nothing back; so the handshake may cross in one direction only.
  stop_capture
  sources=$(tshark -2 -n -r "$WORK/veth.pcap" -Y "$handshake" -T fields -e ip.src 2>/dev/null)
  hs_a=$(grep -cx "$server_ip" <<<"$sources") hs_b=$(grep -cx "$peer_ip" <<<"$sources")
  announcers=$(tshark -2 -n -r "$WORK/veth.pcap" -Y "$participant_announcement" -T fields -e ip.src 2>/dev/null)
  spdp_a=$(grep -cx "$server_ip" <<<"$announcers") spdp_b=$(grep -cx "$peer_ip" <<<"$announcers")
  echo "over the veth: participant announcements $spdp_a from host A, $spdp_b from host B;" \
       "handshake messages $hs_a from host A, $hs_b from host B"
  (( spdp_a > 0 && spdp_b > 0 )) ||
    fail "the hosts did not both announce their participants ($spdp_a/$spdp_b): unreachable?"
  (( hs_a + hs_b > 0 )) ||
    fail "no authentication handshake between the hosts ($hs_a/$hs_b): not an authentication that refused (not secured?)"
  echo "PASS keys of another CA on host B: no match across the hosts ($hs_a/$hs_b handshake messages, refused)"
  exit 0
fi

deadline=$((SECONDS + 60))
while :; do
  missing=()
  for n in "${names[@]}"; do [[ -f ${out_of[$n]}/$n.ready ]] || missing+=("$n"); done
  (( ${#missing[@]} == 0 )) && break
  for n in "${names[@]}"; do
    if ! kill -0 "${pid_of[$n]}" 2>/dev/null; then
      rc=0; wait "${pid_of[$n]}" || rc=$?
      tail -n 5 "${out_of[$n]}/$n.console.log" >&2
      fail "$n exited with $rc before the stack was ready"
    fi
  done
  if (( SECONDS > deadline )); then
    for n in "${missing[@]}"; do tail -n 5 "${out_of[$n]}/$n.console.log" >&2; done
    fail "not ready after 60 s: ${missing[*]}"
  fi
  sleep 0.1
done
echo "all four processes matched $via"

rc=0; wait_pid "${pid_of[stt-plant-sim]}" "$(left_s)" || rc=$?
(( rc == 124 )) && fail "stt-plant-sim did not finish within the test budget ($budget s)"
echo "stt-plant-sim exited with $rc"
if ! (( rc == EXIT_TASK_MET || rc == EXIT_TASK_NOT_MET )); then
  for n in "${names[@]}"; do echo "== $n" >&2; tail -n 8 "${out_of[$n]}/$n.console.log" >&2; done
  fail "stt-plant-sim exited with $rc ($(exit_name "$rc"))"
fi
for n in stt-obstacle-tracker stt-tube-generator stt-controller; do   # they leave on run-finished
  src_rc=0; wait_pid "${pid_of[$n]}" 10 || src_rc=$?
  echo "$n exited with $src_rc"
done
tx=$(( $(counter "$ns_b" "$veth_b" tx_packets) - tx0 ))
rx=$(( $(counter "$ns_b" "$veth_b" rx_packets) - rx0 ))
echo "veth $veth_b (host B) during the run: $tx packets sent, $rx received"

python3 "$(dirname "${BASH_SOURCE[0]}")/compare_runs.py" "$WORK/sim" "$out_a" || fail "traces differ"
steps=$(( $(wc -l <"$out_a/trace.csv") - 1 ))
# Host B answers every lockstep step (tube and command) over the veth: at least one packet per
# step each way, or the data did not travel between the "hosts".
(( tx >= steps && rx >= steps )) ||
  fail "only $tx/$rx packets crossed the veth for $steps steps: the stages did not talk over UDP"
[[ -f $out_a/obstacles.csv ]] || fail "no obstacles.csv from the stack"
cmp -s "$WORK/sim/obstacles.csv" "$out_a/obstacles.csv" || fail "obstacles.csv differ"
if [[ -n $tcpdump_pid ]]; then
  # Secured: every service says it runs secured, and tshark's RTPS dissector finds no user
  # sample in clear on the veth, only secure RTPS messages (the judgement of
  # security/capture.sh, whose plain control run shows that these checks can fail).
  for n in "${names[@]}"; do
    grep -q "DDS-Security from '$WORK/keys'" "${out_of[$n]}/$n.console.log" || fail "$n did not run secured"
  done
  stop_capture
  user_data='(rtps.sm.id == 0x15 || rtps.sm.id == 0x16) && (rtps.sm.wrEntityId.entityKind == 0x02 || rtps.sm.wrEntityId.entityKind == 0x03)'
  # (the handshake carries each signed permissions document, and so topic names, in clear)
  # One tshark pass counts the frames of three filters (io,stat over the whole capture; the row
  # "| 0.000 <> END | frames | bytes | frames | bytes | ..." holds them).
  read -r clear_samples secure_msgs multicast < <(
    tshark -2 -n -q -r "$WORK/veth.pcap" -z "io,stat,0,$user_data,rtps.sm.id == 0x33,ip.dst == 224.0.0.0/4" 2>/dev/null |
      awk -F'|' '/<>/ { gsub(/ /, ""); print $3, $5, $7 }')
  [[ $clear_samples =~ ^[0-9]+$ && $secure_msgs =~ ^[0-9]+$ && $multicast =~ ^[0-9]+$ ]] ||
    fail "could not read tshark's io,stat counts of $WORK/veth.pcap"
  # The veth's MTU (1500) fragments the handshake (the loopback's does not): a fragment naming a
  # topic is fine when the datagram it is reassembled into is a handshake message (tshark -2:
  # two-pass analysis, so that each fragment knows its reassembled frame).
  # One tshark run lists the handshake frames and the frames naming a topic.
  declare -A is_handshake=()
  frames=()
  while IFS=';' read -r frame reassembled_in writers; do
    [[ $writers == *0x000201c3* ]] && is_handshake[$frame]=1
    frames+=("$frame:${reassembled_in:-$frame}")
  done < <(tshark -2 -n -r "$WORK/veth.pcap" -T fields -E separator=';' -e frame.number \
             -e ip.reassembled_in -e rtps.sm.wrEntityId 2>/dev/null \
             -Y "$handshake || frame contains \"rt/stt/plant_state\" || frame contains \"rt/stt/command\"")
  clear_names=0
  for f in "${frames[@]}"; do [[ -n ${is_handshake[${f#*:}]:-} ]] || clear_names=$((clear_names + 1)); done
  echo "veth capture: $secure_msgs packets with SRTPS_PREFIX, $clear_samples user DATA in clear, $clear_names naming a topic outside the handshake"
  echo "veth capture: $multicast multicast packets (the peers profile has no multicast locator)"
  [[ $discovery != peers ]] || (( multicast == 0 )) || fail "$multicast multicast packets crossed the veth"
  (( clear_samples == 0 )) || fail "$clear_samples user DATA submessages crossed the veth in clear"
  (( clear_names == 0 )) || fail "$clear_names packets named rt/stt/plant_state or rt/stt/command in clear"
  (( secure_msgs >= steps )) || fail "only $secure_msgs secure RTPS messages crossed the veth for $steps steps"
fi
echo "PASS multi-host $discovery$([[ ${STT_MH_SECURE:-} == 1 ]] && echo " secured") ($steps steps between $ns_a and $ns_b)"
