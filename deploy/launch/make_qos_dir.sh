#!/bin/sh
# Makes a QoS folder for one deployment site (docs/DEPLOY.md, "Field"):
#   make_qos_dir.sh [--discovery-server ADDRESS:PORT [--address ADDRESS]] OUT_DIR
#   make_qos_dir.sh --initial-peers ADDRESS[,ADDRESS...] --address ADDRESS OUT_DIR
# OUT_DIR gets field.xml and links to topics.xml and loopback.xml of
# deploy/qos. Point VERGE_QOS_DIR at it.
#   --discovery-server: every participant a client of that server (server id
#     0); the default is the reference network's 192.168.50.1:11811. With
#     --address (this host's address) the clients' discovery locator is that
#     unicast address; without it Fast DDS also gives them its default
#     metatraffic multicast locator (they join 239.255.0.1). One folder per
#     host then.
#   --initial-peers: no discovery server; SIMPLE discovery sent by unicast to
#     the hosts' addresses (participant ids 0..7 on each host); --address is
#     this host's address on that network, its metatraffic (discovery)
#     locator (Fast DDS 2.9 announces an any-address 0.0.0.0 locator as it
#     is, which no peer can reach); no multicast locator. One folder per host.
set -eu
usage() {
  echo "usage: $0 [--discovery-server ADDRESS:PORT [--address ADDRESS]] OUT_DIR" >&2
  echo "       $0 --initial-peers ADDRESS[,ADDRESS...] --address ADDRESS OUT_DIR" >&2
  exit 2
}
is_ipv4() {
  case "$1" in ''|*[!0-9.]*) return 1 ;; esac
  # four dot-separated numbers 0..255
  echo "$1" | awk -F. 'NF != 4 { exit 1 } { for (i = 1; i <= 4; i++) if ($i == "" || $i > 255) exit 1 }'
}
server=""
peers=""
self=""
while [ $# -gt 0 ]; do
  case "$1" in
    --discovery-server) [ $# -ge 2 ] || usage; server="$2"; shift 2 ;;
    --initial-peers) [ $# -ge 2 ] || usage; peers="$2"; shift 2 ;;
    --address) [ $# -ge 2 ] || usage; self="$2"; shift 2 ;;
    # Alike the option loop of deploy/security/make_certs.sh on purpose: POSIX sh's
    # idiom, each script with options of its own.
    -h|--help) usage ;;
    -*) echo "$0: unknown option $1" >&2; usage ;;
    *) break ;;
  esac
done
[ $# -eq 1 ] || usage
[ -z "$server" ] || [ -z "$peers" ] || {
  echo "$0: --discovery-server and --initial-peers exclude each other" >&2; exit 2; }
[ -z "$peers" ] || [ -n "$self" ] || {
  echo "$0: --initial-peers needs --address (this host's address on the field network)" >&2; exit 2; }
[ -n "$peers" ] || [ -n "$server" ] || [ -z "$self" ] || {
  echo "$0: --address goes with --initial-peers or --discovery-server" >&2; exit 2; }
[ -z "$self" ] || is_ipv4 "$self" || { echo "$0: --address: '$self' is not an IPv4 address" >&2; exit 2; }
out="$1"
src="$(cd "$(dirname "$0")/../qos" && pwd)"
mkdir -p "$out"
address="192.168.50.1"; port="11811"
if [ -n "$server" ]; then
  address="${server%:*}"; port="${server##*:}"
  [ "$address" != "$server" ] || { echo "$0: --discovery-server: '$server' is not ADDRESS:PORT" >&2; exit 2; }
  case "$port" in ''|*[!0-9]*) echo "$0: --discovery-server: port '$port' is not a number" >&2; exit 2 ;; esac
  case "$address" in *[!0-9.]*|'') echo "$0: --discovery-server: '$address' is not an IPv4 address" >&2; exit 2 ;; esac
fi
if [ -n "$peers" ]; then
  for p in $(echo "$peers" | tr ',' ' '); do
    is_ipv4 "$p" || { echo "$0: --initial-peers: '$p' is not an IPv4 address" >&2; exit 2; }
  done
  # SIMPLE discovery in place of the client block, the peers and the
  # metatraffic locator at VERGE_INITIAL_PEERS, a wider port range.
  awk -v peers="$peers" -v self="$self" '
    /<!-- VERGE_DISCOVERY_CLIENT_BEGIN -->/ {
      print "            <discoveryProtocol>SIMPLE</discoveryProtocol><!-- VERGE_INITIAL_PEERS: " peers " -->"
      skip = 1; next
    }
    /<!-- VERGE_DISCOVERY_CLIENT_END -->/ { skip = 0; done_client = 1; next }
    skip { next }
    /<!-- VERGE_INITIAL_PEERS_RANGE -->/ {
      print "        <maxInitialPeersRange>8</maxInitialPeersRange>"; done_range = 1; next
    }
    /<!-- VERGE_INITIAL_PEERS -->/ {
      print "          <metatrafficUnicastLocatorList>"
      print "            <locator><udpv4><address>" self "</address></udpv4></locator><!-- this host -->"
      print "          </metatrafficUnicastLocatorList>"
      print "          <initialPeersList>"
      n = split(peers, list, ",")
      for (i = 1; i <= n; i++) print "            <locator><udpv4><address>" list[i] "</address></udpv4></locator>"
      print "          </initialPeersList>"
      done_peers = 1; next
    }
    { print }
    END { if (!done_client || !done_range || !done_peers) exit 3 }
  ' "$src/field.xml" > "$out/field.xml.tmp" || {
    rm -f "$out/field.xml.tmp"
    echo "$0: $src/field.xml lacks a VERGE_DISCOVERY_CLIENT_BEGIN/_END, VERGE_INITIAL_PEERS or VERGE_INITIAL_PEERS_RANGE marker" >&2
    exit 1; }
  what="initial peers $peers, this host $self"
else
  sed -e "s|<address>[^<]*</address><!-- VERGE_DISCOVERY_ADDRESS -->|<address>$address</address><!-- VERGE_DISCOVERY_ADDRESS -->|" \
      -e "s|<port>[^<]*</port><!-- VERGE_DISCOVERY_PORT -->|<port>$port</port><!-- VERGE_DISCOVERY_PORT -->|" \
      "$src/field.xml" | awk -v self="$self" '
    /<!-- VERGE_INITIAL_PEERS -->/ && self != "" {
      print "          <metatrafficUnicastLocatorList>"
      print "            <locator><udpv4><address>" self "</address></udpv4></locator><!-- this host -->"
      print "          </metatrafficUnicastLocatorList>"
      done_self = 1; next
    }
    { print }
    END { if (self != "" && !done_self) exit 3 }
  ' > "$out/field.xml.tmp" || {
    rm -f "$out/field.xml.tmp"
    echo "$0: $src/field.xml lacks the VERGE_INITIAL_PEERS marker" >&2; exit 1; }
  grep -q "<address>$address</address><!-- VERGE_DISCOVERY_ADDRESS -->" "$out/field.xml.tmp" || {
    rm -f "$out/field.xml.tmp"
    echo "$0: $src/field.xml has no VERGE_DISCOVERY_ADDRESS line" >&2; exit 1; }
  what="discovery server $address:$port${self:+, this host $self}"
fi
mv "$out/field.xml.tmp" "$out/field.xml"
for f in topics.xml loopback.xml; do ln -sfn "$src/$f" "$out/$f"; done
echo "$out: field.xml ($what), topics.xml, loopback.xml"
