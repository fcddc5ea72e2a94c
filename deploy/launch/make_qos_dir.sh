#!/bin/sh
# Makes a QoS folder for one deployment site (docs/DEPLOY.md, "Field"):
#   make_qos_dir.sh [--discovery-server ADDRESS:PORT] OUT_DIR
# OUT_DIR gets field.xml with the site's discovery server (server id 0), and
# links to topics.xml and loopback.xml of deploy/qos. Point VERGE_QOS_DIR at it.
set -eu
usage() { echo "usage: $0 [--discovery-server ADDRESS:PORT] OUT_DIR" >&2; exit 2; }
server=""
while [ $# -gt 0 ]; do
  case "$1" in
    --discovery-server) [ $# -ge 2 ] || usage; server="$2"; shift 2 ;;
    -h|--help) usage ;;
    -*) echo "$0: unknown option $1" >&2; usage ;;
    *) break ;;
  esac
done
[ $# -eq 1 ] || usage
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
sed -e "s|<address>[^<]*</address><!-- VERGE_DISCOVERY_ADDRESS -->|<address>$address</address><!-- VERGE_DISCOVERY_ADDRESS -->|" \
    -e "s|<port>[^<]*</port><!-- VERGE_DISCOVERY_PORT -->|<port>$port</port><!-- VERGE_DISCOVERY_PORT -->|" \
    "$src/field.xml" > "$out/field.xml.tmp"
grep -q "<address>$address</address><!-- VERGE_DISCOVERY_ADDRESS -->" "$out/field.xml.tmp" || {
  echo "$0: $src/field.xml has no VERGE_DISCOVERY_ADDRESS line" >&2; exit 1; }
mv "$out/field.xml.tmp" "$out/field.xml"
for f in topics.xml loopback.xml; do ln -sfn "$src/$f" "$out/$f"; done
echo "$out: field.xml (discovery server $address:$port), topics.xml, loopback.xml"
