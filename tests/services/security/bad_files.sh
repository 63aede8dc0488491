#!/usr/bin/env bash
# --secure DIR with a missing, expired or mismatched file: the service exits 2 (bad input) with a
# message that names the file and what is wrong, before any DDS entity exists (no Fast DDS log
# line, no matching). The same folder unbroken passes the check and Fast DDS accepts it (the
# participant is created and waits for its peers: exit 4 after --match-timeout).
#   bad_files.sh DOMAIN
source "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
domain=${1:?domain id}
scenario=$STT_SOURCE_DIR/tests/services/data/lockstep_short.yaml
keys=$WORK/keys
make_keys=$STT_SOURCE_DIR/deploy/security/make-keys.sh
"$make_keys" "$keys" >"$WORK/make-keys.log" 2>&1 || { cat "$WORK/make-keys.log" >&2; fail "make-keys.sh failed"; }
"$make_keys" "$WORK/other" >"$WORK/make-keys-other.log" 2>&1 || fail "make-keys.sh (other CA) failed"
node=stt-controller
failures=0

# The generated keys are owner-only, the certificates chain, the documents verify.
for f in "$keys"/ca/ca.key "$keys"/*/key.pem; do
  [[ $(stat -c %a "$f") == 600 ]] || fail "$f has mode $(stat -c %a "$f"), not 600"
done
openssl verify -CAfile "$keys/ca.pem" "$keys"/*/cert.pem >/dev/null || fail "certificates do not verify"
for f in "$keys/governance.p7s" "$keys"/*/permissions.p7s; do
  openssl smime -verify -in "$f" -CAfile "$keys/ca.pem" -text -out /dev/null 2>/dev/null ||
    fail "$f does not verify against the CA"
done

resign() {  # resign XML P7S: sign with the test's CA (after an edit)
  openssl smime -sign -text -in "$1" -out "$2" -signer "$keys/ca/ca.pem" -inkey "$keys/ca/ca.key"
}

# run_case NAME EXPECTED_RC "PATTERN..." : runs the controller on $WORK/case (a broken copy).
run_case() {
  local name=$1 want=$2 pattern=$3 rc=0 log=$WORK/$1.log
  spawn "$log" "$STT_BIN_DIR/$node" --scenario "$scenario" --domain "$domain" \
    --secure "$WORK/case" --match-timeout 1
  wait_pid "$SPAWNED_PID" 60 || rc=$?
  local ok=1
  (( rc == want )) || { echo "FAIL [$name]: exit $rc, want $want" >&2; ok=0; }
  grep -Eq -- "$pattern" "$log" || { echo "FAIL [$name]: no message matching /$pattern/" >&2; ok=0; }
  if (( want == EXIT_CONFIG )) && grep -Eq "SECURITY|RTPS_PARTICIPANT|DOMAIN_PARTICIPANT|matching" "$log"; then
    echo "FAIL [$name]: a DDS entity was attempted before the error" >&2; ok=0
  fi
  if (( ok )); then echo "ok   [$name] exit $rc: $(grep -Eo -- "--secure: .*|matching timed out" "$log" | head -1)"
  else cat "$log" >&2; failures=$((failures + 1)); fi
}
fresh() { rm -rf "$WORK/case"; cp -a "$keys" "$WORK/case"; }
c=$WORK/case/$node

fresh
run_case valid "$EXIT_FAULT" "DDS-Security from .*matching timed out|matching timed out"
grep -q "security files rejected" "$WORK/valid.log" && fail "valid files were rejected"

fresh; rm "$c/cert.pem"
run_case missing_certificate "$EXIT_CONFIG" "identity certificate '$c/cert.pem' does not exist"

fresh; rm "$WORK/case/governance.p7s"
run_case missing_governance "$EXIT_CONFIG" "governance '$WORK/case/governance.p7s' does not exist"

fresh; rm "$c/permissions.p7s"
run_case missing_permissions "$EXIT_CONFIG" "permissions '$c/permissions.p7s' does not exist"

fresh
openssl req -new -key "$c/key.pem" -subj "/C=DE/O=STT stack/CN=$node" -out "$WORK/expired.csr" 2>/dev/null
openssl ca -batch -notext -config "$keys/ca/openssl.cnf" -startdate 20200101000000Z \
  -enddate 20200201000000Z -in "$WORK/expired.csr" -out "$c/cert.pem" 2>"$WORK/ca.log" ||
  { cat "$WORK/ca.log" >&2; fail "could not sign the expired certificate"; }
run_case expired_certificate "$EXIT_CONFIG" "identity certificate '$c/cert.pem' has expired \(notAfter Feb  1 00:00:00 2020 GMT\)"

fresh; cp "$WORK/other/$node/cert.pem" "$WORK/other/$node/key.pem" "$c/"
run_case certificate_of_another_ca "$EXIT_CONFIG" "identity certificate '$c/cert.pem' does not chain to the identity CA"

fresh; cp "$keys/stt-plant-sim/key.pem" "$c/key.pem"
run_case key_of_another_process "$EXIT_CONFIG" "private key '$c/key.pem' does not match the identity certificate"

fresh; chmod 644 "$c/key.pem"
run_case key_readable_by_others "$EXIT_CONFIG" "private key '$c/key.pem' is readable or writable by group or others \(mode 0644"

fresh; cp "$WORK/other/$node/permissions.p7s" "$c/permissions.p7s"
run_case permissions_of_another_ca "$EXIT_CONFIG" "permissions '$c/permissions.p7s' is not signed by the permissions CA"

fresh; cp "$WORK/other/governance.p7s" "$WORK/case/governance.p7s"
run_case governance_of_another_ca "$EXIT_CONFIG" "governance '$WORK/case/governance.p7s' is not signed by the permissions CA"

fresh; sed -i 's#<topic>rt/stt/health</topic>#<topic>rt/stt/health</topic><topic>rt/stt/plant_state</topic>#' "$c/permissions.p7s"
grep -q "rt/stt/plant_state</topic>" "$c/permissions.p7s" || fail "could not tamper with the permissions"
run_case tampered_permissions "$EXIT_CONFIG" "permissions '$c/permissions.p7s' is not signed by the permissions CA"

fresh; cp "$keys/stt-plant-sim/permissions.p7s" "$c/permissions.p7s"
run_case permissions_of_another_subject "$EXIT_CONFIG" "permissions '$c/permissions.p7s' grants no permission to the certificate's subject 'CN=$node,O=STT stack,C=DE' \(it names: 'CN=stt-plant-sim"

fresh
sed -E 's#<not_after>[^<]*</not_after>#<not_after>2020-02-01T00:00:00</not_after>#' "$keys/$node/permissions.xml" >"$WORK/expired_permissions.xml"
resign "$WORK/expired_permissions.xml" "$c/permissions.p7s"
run_case expired_permissions "$EXIT_CONFIG" "permissions '$c/permissions.p7s' grant for 'CN=$node,O=STT stack,C=DE' has expired \(not_after 2020-02-01T00:00:00\)"

fresh; echo "not a certificate" >"$WORK/case/ca.pem"
run_case garbage_ca "$EXIT_CONFIG" "identity CA '$WORK/case/ca.pem' is not a PEM X.509 certificate"

(( failures == 0 )) || fail "$failures case(s) failed"
echo "PASS security bad files"
