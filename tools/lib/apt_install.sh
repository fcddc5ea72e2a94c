# Sourced by tools/setup.sh and tools/clang_tree.sh (from the repository root):
#   verge_apt_install_missing TAG PACKAGE...
# installs with apt those of the Debian PACKAGEs that are not installed yet
# (with sudo unless root), saying "[TAG] installing: ..." first; nothing when
# all are there.
verge_apt_install_missing() {
  local tag=$1
  shift
  local missing=() p
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -gt 0 ] || return 0
  echo "[$tag] installing: ${missing[*]}"
  local SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}
