#!/bin/sh
# Makes the DDS Security material of a deployment with openssl (docs/DEPLOY.md,
# "Security set-up"): a CA, one certificate and key per process, signed
# governance and per-process permissions, and the QoS profiles that use them.
#
#   deploy/security/make_certs.sh [--site NAME] [--identities "NAME:ROLE ..."] [--rogue] [--days N] OUT_DIR
#
# ROLE is scheduler (may publish grants), task (its own profiles, requests,
# outcomes, telemetry), sim (stereo frames) or monitor (subscribes only:
# `verge top`, `verge record`). Default:
#   scheduler:scheduler vergence:task task_a:task task_b:task sim_head:sim monitor:monitor recorder:monitor
# A task identity is its task's name (`--task NAME` of the process).
# Every identity publishes only in the DDS partition of its own name (its
# profile's default publisher; its permissions allow no other), and reads all
# partitions ("*"): so task_b can publish profiles only in partition task_b.
# --site NAME: the material goes into OUT_DIR/NAME and the certificates'
# subjects carry OU=NAME (one CA per site).
# --rogue also makes identity "rogue": a certificate and permissions from a CA
# of its own, which the deployment does not trust (for the security tests).
#
# DIR = OUT_DIR, or OUT_DIR/NAME with --site:
# DIR/ca/{ca.pem,ca.key,governance.xml,governance.p7s}
# DIR/<name>/{cert.pem,key.pem,permissions.xml,permissions.p7s}
# DIR/qos/secure_<name>.xml (+ a link to topics.xml; no loopback.xml): run a process with
#   VERGE_QOS_DIR=DIR/qos VERGE_QOS_PROFILE=secure_<name>   (or --qos-profile secure_<name>)
# Keys are private: OUT_DIR belongs in a build folder or /etc/verge, never in git.
set -eu

usage() { echo "usage: $0 [--site NAME] [--identities \"NAME:ROLE ...\"] [--rogue] [--days N] OUT_DIR" >&2; exit 2; }
identities="scheduler:scheduler vergence:task task_a:task task_b:task sim_head:sim monitor:monitor recorder:monitor"
site=""
rogue=0
days=3650
while [ $# -gt 0 ]; do
  case "$1" in
    --identities) [ $# -ge 2 ] || usage; identities="$2"; shift 2 ;;
    --site) [ $# -ge 2 ] || usage; site="$2"; shift 2 ;;
    --rogue) rogue=1; shift ;;
    --days) [ $# -ge 2 ] || usage; days="$2"; shift 2 ;;
    # Alike the option loop of deploy/launch/make_qos_dir.sh on purpose: POSIX sh's
    # idiom, each script with options of its own.
    -h|--help) usage ;;
    -*) echo "$0: unknown option $1" >&2; usage ;;
    *) break ;;
  esac
done
[ $# -eq 1 ] || usage
case "$days" in ''|*[!0-9]*) echo "$0: --days: '$days' is not a number" >&2; exit 2 ;; esac
case "$site" in *[!A-Za-z0-9_-]*|-*) echo "$0: --site: '$site' is not a usable name (letters, digits, _ and -)" >&2; exit 2 ;; esac
command -v openssl >/dev/null || { echo "$0: openssl is not installed (tools/setup.sh installs it)" >&2; exit 1; }

here="$(cd "$(dirname "$0")" && pwd)"
template="$here/../qos/secure.xml"
topics="$here/../qos/topics.xml"
mkdir -p "$1${site:+/$site}"
out="$(cd "$1${site:+/$site}" && pwd)"
ou="${site:+
OU = $site}"
umask 077

# Topics by role (src/dds/topics.h).
T_PROFILE=verge/performance_profile
T_REQUEST=verge/cycle_request
T_GRANT=verge/cycle_grant
T_OUTCOME=verge/task_outcome
T_FRAME=verge/stereo_frame
T_TELEMETRY=verge/vergence_telemetry

not_before=$(date -u -d '-1 day' +%Y-%m-%dT%H:%M:%S)
not_after=$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)

# new_key_and_cnf KEY CNF SUBJECT EXTENSIONS: a new ECDSA P-256 key in KEY and
# in CNF the openssl req config of subject SUBJECT and the section EXTENSIONS.
new_key_and_cnf() {
  openssl ecparam -name prime256v1 -genkey -noout -out "$1" 2>/dev/null
  cat > "$2" <<CNF
[req]
distinguished_name = dn
prompt = no
[dn]
$3
$4
CNF
}

# make_ca DIR SUBJECT: an ECDSA P-256 CA that signs certificates and documents
# (keyUsage digitalSignature as well as keyCertSign, or Fast DDS refuses the
# permissions signatures).
make_ca() {
  mkdir -p "$1"
  new_key_and_cnf "$1/ca.key" "$1/ca.cnf" "$2" "[v3_ca]
basicConstraints = critical, CA:TRUE
keyUsage = critical, keyCertSign, cRLSign, digitalSignature
subjectKeyIdentifier = hash"
  openssl req -new -x509 -sha256 -key "$1/ca.key" -out "$1/ca.pem" -days "$days" \
    -config "$1/ca.cnf" -extensions v3_ca 2>/dev/null
}

# make_governance CA_DIR: the domain rules, signed by the CA.
make_governance() {
  cat > "$1/governance.xml" <<XML
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-Security/20170801/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>232</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>SIGN</rtps_protection_kind>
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
XML
  openssl smime -sign -text -in "$1/governance.xml" -out "$1/governance.p7s" \
    -signer "$1/ca.pem" -inkey "$1/ca.key" 2>/dev/null
}

topic_list() { for t in "$@"; do printf '          <topic>%s</topic>\n' "$t"; done; }

# rule publish|subscribe PARTITION TOPIC...: one permissions rule (nothing without topics).
rule() {
  kind=$1; part=$2; shift 2
  [ $# -gt 0 ] || return 0
  printf '        <%s>\n          <topics>\n' "$kind"; topic_list "$@"
  printf '          </topics>\n          <partitions><partition>%s</partition></partitions>\n        </%s>\n' "$part" "$kind"
}

# endpoint_profiles NAME: the default publisher (partition NAME) and
# subscriber (all partitions) of the identity, which the processes' publisher
# and subscriber take (PUBLISHER_QOS_DEFAULT / SUBSCRIBER_QOS_DEFAULT).
endpoint_profiles() {
  cat <<XML
    <data_writer profile_name="secure_$1.publisher" is_default_profile="true">
      <qos><partition><names><name>$1</name></names></partition></qos>
    </data_writer>
    <data_reader profile_name="secure_$1.subscriber" is_default_profile="true">
      <qos><partition><names><name>*</name></names></partition></qos>
    </data_reader>
XML
}

# make_identity NAME ROLE CA_DIR CA_NAME
make_identity() {
  name=$1; role=$2; ca=$3; ca_name=$4
  case "$role" in
    scheduler) pub="$T_GRANT"; sub="$T_PROFILE $T_REQUEST $T_OUTCOME $T_TELEMETRY" ;;
    task) pub="$T_PROFILE $T_REQUEST $T_OUTCOME $T_TELEMETRY"; sub="$T_GRANT $T_FRAME" ;;
    sim) pub="$T_FRAME"; sub="" ;;
    monitor) pub=""; sub="$T_PROFILE $T_REQUEST $T_GRANT $T_OUTCOME $T_TELEMETRY" ;;
    *) echo "$0: identity $name: unknown role '$role' (scheduler, task, sim, monitor)" >&2; exit 2 ;;
  esac
  dir="$out/$name"
  mkdir -p "$dir"
  new_key_and_cnf "$dir/key.pem" "$dir/cert.cnf" "O = verge$ou
CN = $name" "[v3_id]
basicConstraints = CA:FALSE
keyUsage = critical, digitalSignature, keyAgreement"
  openssl req -new -sha256 -key "$dir/key.pem" -out "$dir/cert.csr" -config "$dir/cert.cnf" 2>/dev/null
  openssl x509 -req -sha256 -in "$dir/cert.csr" -CA "$ca/ca.pem" -CAkey "$ca/ca.key" -CAcreateserial \
    -out "$dir/cert.pem" -days "$days" -extfile "$dir/cert.cnf" -extensions v3_id 2>/dev/null
  # RFC 2253 order (CN=...,O=...), as the permissions plugin compares it.
  subject=$(openssl x509 -in "$dir/cert.pem" -noout -subject -nameopt RFC2253 | sed 's/^subject=//')
  {
    cat <<XML
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-Security/20170801/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="${name}_permissions">
      <subject_name>$subject</subject_name>
      <validity><not_before>$not_before</not_before><not_after>$not_after</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
XML
    # shellcheck disable=SC2086
    rule publish "$name" $pub
    # shellcheck disable=SC2086
    rule subscribe "*" $sub
    cat <<XML
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
XML
  } > "$dir/permissions.xml"
  openssl smime -sign -text -in "$dir/permissions.xml" -out "$dir/permissions.p7s" \
    -signer "$ca/ca.pem" -inkey "$ca/ca.key" 2>/dev/null
  rm -f "$dir/cert.csr"
  endpoint_profiles "$name" > "$dir/endpoints.xml.part"
  sed -e "s|@SECURITY_DIR@|$out|g" -e "s|@IDENTITY@|$name|g" -e "s|@CA@|$ca_name|g" \
      -e "/@ENDPOINT_PROFILES@/{r $dir/endpoints.xml.part" -e 'd;}' "$template" > "$out/qos/secure_$name.xml.tmp"
  mv "$out/qos/secure_$name.xml.tmp" "$out/qos/secure_$name.xml"
  rm -f "$dir/endpoints.xml.part"
  # Fail here, not at participant creation, when something is off.
  openssl verify -CAfile "$ca/ca.pem" "$dir/cert.pem" >/dev/null
  openssl smime -verify -text -CAfile "$ca/ca.pem" -in "$dir/permissions.p7s" >/dev/null 2>&1 || {
    echo "$0: the permissions of $name do not verify" >&2; exit 1; }
}

mkdir -p "$out/qos"
ln -sfn "$topics" "$out/qos/topics.xml"
make_ca "$out/ca" "O = verge$ou
CN = verge ${site:+$site }deployment CA"
make_governance "$out/ca"
for entry in $identities; do
  name=${entry%%:*}; role=${entry#*:}
  [ "$name" != "$entry" ] || { echo "$0: --identities: '$entry' is not NAME:ROLE" >&2; exit 2; }
  case "$name" in ''|*[!A-Za-z0-9_-]*|ca|qos|rogue_ca) echo "$0: identity name '$name' is not usable" >&2; exit 2 ;; esac
  make_identity "$name" "$role" "$out/ca" ca
done
if [ "$rogue" = 1 ]; then
  # A participant with credentials of its own making: a CA the deployment does
  # not trust, which grants it everything (role scheduler and task topics).
  make_ca "$out/rogue_ca" "O = verge
CN = rogue CA"
  make_governance "$out/rogue_ca"
  make_identity rogue scheduler "$out/rogue_ca" rogue_ca
fi
chmod -R go-rwx "$out"
echo "$out: CA${site:+ of site $site}, governance and $(echo $identities | wc -w) identities$( [ $rogue = 1 ] && echo ' + rogue')"
