# SPDX-License-Identifier: GPL-3.0-or-later
# Sourced by scripts/setup.sh and scripts/fuzz.sh: installs Debian packages with apt, only the
# missing ones, with sudo when not root.

apt_install() {  # apt_install WHY PACKAGE...: one apt-get update, then the packages
  local why=$1
  shift
  echo "$(basename "$0" .sh): installing $* ($why)"
  local sudo=()
  if [[ $(id -u) -ne 0 ]]; then sudo=(sudo); fi
  "${sudo[@]}" apt-get update -qq
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
    --no-install-recommends "$@" >/dev/null
}

install_missing() {  # install_missing WHY PACKAGE...: apt_install the ones dpkg does not have
  local why=$1 p status
  shift
  local missing=()
  for p in "$@"; do
    status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
    [[ "$status" == "install ok installed" ]] || missing+=("$p")
  done
  if ((${#missing[@]} > 0)); then apt_install "$why" "${missing[@]}"; fi
}
