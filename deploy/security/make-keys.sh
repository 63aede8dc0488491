#!/usr/bin/env bash
# Makes the DDS-Security material of the STT stack (Fast DDS builtin.PKI-DH,
# builtin.Access-Permissions, builtin.AES-GCM-GMAC) with OpenSSL 3:
#
#   deploy/security/make-keys.sh DIR [--days N] [--domains MIN-MAX]
#                                [--identity NAME PUBLISH SUBSCRIBE]...
#
#   DIR/ca/ca.pem, ca.key        the CA (ECDSA P-256): identity CA and permissions CA of the stack.
#                                ca.key signs everything below: keep it off the robot (docs/SECURITY.md)
#   DIR/ca.pem                   copy of the CA certificate (what the processes load)
#   DIR/governance.p7s           governance (S/MIME signed by the CA): discovery, liveliness, every
#                                RTPS message and every topic authenticated and encrypted,
#                                unauthenticated participants refused, join access control on
#   DIR/<NAME>/cert.pem          identity certificate of process NAME (CN=NAME), signed by the CA
#   DIR/<NAME>/key.pem           its private key (ECDSA P-256, mode 600)
#   DIR/<NAME>/permissions.p7s   its permissions (S/MIME signed by the CA): exactly the topics it
#                                publishes and subscribes, everything else denied
#   DIR/*.xml                    the unsigned documents (for reading; the processes load the .p7s)
#
# NAME is each of the four services (their topics are derived from services/*/main.cpp); every
# --identity adds another process with comma-separated PUBLISH / SUBSCRIBE topic lists ("" for
# none), e.g. a tool. Certificates and permissions are valid from now for --days (default 365);
# the validity is printed and written into DIR/VALIDITY. DIR must not exist or be empty.
# Rotation: run again into a new DIR, then restart the stack with --secure NEWDIR (docs/SECURITY.md).
set -euo pipefail

usage() { sed -n '2,/^[^#]/s/^# \{0,1\}//p' "${BASH_SOURCE[0]}" >&2; exit 2; }
(( $# >= 1 )) || usage
dir=$1
shift
days=365
domain_min=0
domain_max=232
# The services' topics (services/*/main.cpp, services/plants/plant_simulator/plant_io.cpp): NAME PUBLISH SUBSCRIBE.
identities=(
  "stt-plant-sim" "rt/stt/plant_state,rt/stt/sim_events,rt/stt/run_control,rt/stt/health" "rt/stt/command,rt/stt/tube,rt/stt/health"
  "stt-world" "rt/stt/obstacle_measurements,rt/stt/health" "rt/stt/plant_state,rt/stt/run_control"
  "stt-obstacle-tracker" "rt/stt/obstacle_estimates,rt/stt/health" "rt/stt/obstacle_measurements,rt/stt/run_control"
  "stt-tube-generator" "rt/stt/tube,rt/stt/health,rt/stt/tube_checkpoint" "rt/stt/plant_state,rt/stt/obstacle_estimates,rt/stt/run_control,rt/stt/tube_checkpoint"
  "stt-controller" "rt/stt/command,rt/stt/health" "rt/stt/plant_state,rt/stt/tube,rt/stt/run_control"
  "stt-diffdrive-bridge" "rt/stt/plant_state,rt/stt/run_control,rt/stt/health,rt/cmd_vel" "rt/stt/command,rt/odom,rt/stt/tube"
  "stt-diffdrive-sim" "rt/odom,rt/stt/health" "rt/cmd_vel"
)
while (( $# )); do
  case $1 in
    --days) days=${2:?--days needs a number}; shift 2 ;;
    --domains)
      [[ ${2:-} =~ ^([0-9]+)-([0-9]+)$ ]] || { echo "make-keys.sh: --domains MIN-MAX" >&2; exit 2; }
      domain_min=${BASH_REMATCH[1]}; domain_max=${BASH_REMATCH[2]}; shift 2 ;;
    --identity)
      (( $# >= 4 )) || { echo "make-keys.sh: --identity NAME PUBLISH SUBSCRIBE" >&2; exit 2; }
      [[ $2 =~ ^[A-Za-z0-9._-]+$ ]] || { echo "make-keys.sh: identity name '$2' (letters, digits, . _ -)" >&2; exit 2; }
      identities+=("$2" "$3" "$4"); shift 4 ;;
    -h|--help) usage ;;
    *) echo "make-keys.sh: unknown argument $1" >&2; usage ;;
  esac
done
[[ $days =~ ^[1-9][0-9]*$ ]] || { echo "make-keys.sh: --days $days is not a positive integer" >&2; exit 2; }
command -v openssl >/dev/null || { echo "make-keys.sh: openssl is not installed" >&2; exit 2; }
if [[ -e $dir ]] && [[ -n $(ls -A "$dir") ]]; then
  echo "make-keys.sh: $dir exists and is not empty (make a new folder; see rotation in docs/SECURITY.md)" >&2
  exit 2
fi
umask 077  # every file created below is readable by its owner only
mkdir -p "$dir/ca"
dir=$(cd "$dir" && pwd)
org="STT stack"

# --- CA ------------------------------------------------------------------------------------
ca=$dir/ca
openssl ecparam -name prime256v1 -genkey -noout -out "$ca/ca.key.sec1"
openssl pkcs8 -topk8 -nocrypt -in "$ca/ca.key.sec1" -out "$ca/ca.key"
rm -f "$ca/ca.key.sec1"
: >"$ca/index.txt"
openssl rand -hex 8 >"$ca/serial"
cat >"$ca/openssl.cnf" <<EOF
# openssl ca configuration of this CA (the tests re-use it to sign variants).
[ ca ]
default_ca = stt_ca
[ stt_ca ]
dir = $ca
database = \$dir/index.txt
serial = \$dir/serial
new_certs_dir = \$dir
certificate = \$dir/ca.pem
private_key = \$dir/ca.key
default_md = sha256
policy = policy_any
unique_subject = no
copy_extensions = none
x509_extensions = identity_ext
[ policy_any ]
countryName = optional
organizationName = optional
commonName = supplied
[ req ]
distinguished_name = req_dn
prompt = no
[ req_dn ]
[ ca_ext ]
basicConstraints = critical, CA:true
keyUsage = critical, keyCertSign, cRLSign, digitalSignature
subjectKeyIdentifier = hash
[ identity_ext ]
basicConstraints = critical, CA:false
keyUsage = critical, digitalSignature, keyAgreement
subjectKeyIdentifier = hash
authorityKeyIdentifier = keyid
EOF
openssl req -new -x509 -config "$ca/openssl.cnf" -extensions ca_ext -sha256 -days "$days" \
  -key "$ca/ca.key" -subj "/C=DE/O=$org/CN=STT stack CA" -out "$ca/ca.pem"
cp "$ca/ca.pem" "$dir/ca.pem"
not_before=$(openssl x509 -in "$ca/ca.pem" -noout -startdate | cut -d= -f2)
not_after=$(openssl x509 -in "$ca/ca.pem" -noout -enddate | cut -d= -f2)
iso() { date -u -d "$1" +%Y-%m-%dT%H:%M:%S; }

sign() {  # sign IN.xml OUT.p7s: S/MIME (text/plain, clear-signed) by the CA, as DDS-Security wants
  openssl smime -sign -text -in "$1" -out "$2" -signer "$ca/ca.pem" -inkey "$ca/ca.key"
}

# --- governance ----------------------------------------------------------------------------
cat >"$dir/governance.xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>$domain_min</min><max>$domain_max</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>ENCRYPT</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF
sign "$dir/governance.xml" "$dir/governance.p7s"

# --- one identity and one permissions document per process ----------------------------------
topics_xml() {  # topics_xml publish|subscribe "a,b,c"
  local kind=$1 list=$2 t
  [[ -n $list ]] || return 0
  echo "        <$kind>"
  echo "          <topics>"
  IFS=, read -ra ts <<<"$list"
  for t in "${ts[@]}"; do echo "            <topic>$t</topic>"; done
  echo "          </topics>"
  # Any partition: deploy/launch.sh puts every run in its own (docs/FAULTS.md); a grant without
  # <partitions> would cover the default partition only.
  echo "          <partitions>"
  echo "            <partition>*</partition>"
  echo "          </partitions>"
  echo "        </$kind>"
}
summary=()
for ((i = 0; i < ${#identities[@]}; i += 3)); do
  name=${identities[i]} pub=${identities[i + 1]} sub=${identities[i + 2]}
  d=$dir/$name
  mkdir -p "$d"
  openssl ecparam -name prime256v1 -genkey -noout -out "$d/key.sec1"
  openssl pkcs8 -topk8 -nocrypt -in "$d/key.sec1" -out "$d/key.pem"
  rm -f "$d/key.sec1"
  openssl req -new -config "$ca/openssl.cnf" -key "$d/key.pem" -subj "/C=DE/O=$org/CN=$name" \
    -out "$d/cert.csr"
  openssl ca -batch -notext -config "$ca/openssl.cnf" -days "$days" -in "$d/cert.csr" \
    -out "$d/cert.pem" 2>"$d/ca.log" || { cat "$d/ca.log" >&2; exit 1; }
  rm -f "$d/cert.csr" "$d/ca.log"
  # The subject exactly as the certificate holds it, in RFC 2253 order (what the grant must name).
  subject=$(openssl x509 -in "$d/cert.pem" -noout -subject -nameopt RFC2253 | sed 's/^subject=//')
  {
    cat <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="$name">
      <subject_name>$subject</subject_name>
      <validity>
        <not_before>$(iso "$not_before")</not_before>
        <not_after>$(iso "$not_after")</not_after>
      </validity>
      <allow_rule>
        <domains><id_range><min>$domain_min</min><max>$domain_max</max></id_range></domains>
EOF
    topics_xml publish "$pub"
    topics_xml subscribe "$sub"
    cat <<EOF
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
  } >"$d/permissions.xml"
  sign "$d/permissions.xml" "$d/permissions.p7s"
  summary+=("  $name: publishes ${pub:-nothing}; subscribes ${sub:-nothing}")
done
rm -f "$ca"/*.pem.old "$ca"/index.txt.old "$ca"/index.txt.attr.old "$ca"/serial.old
# Certificates are public, keys are not: owner-only for every key, the CA's folder included.
chmod 600 "$ca/ca.key" "$dir"/*/key.pem
chmod 700 "$dir" "$ca" "$dir"/*/

{
  echo "valid from $(iso "$not_before")Z to $(iso "$not_after")Z ($days days; CA, certificates and permissions)"
  printf '%s\n' "${summary[@]}"
} >"$dir/VALIDITY"
echo "make-keys.sh: wrote $dir"
cat "$dir/VALIDITY"
