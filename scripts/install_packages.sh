#!/usr/bin/env bash
# Installs the Debian packages named that are not installed yet (as root, or
# through sudo) and leaves every other package alone.
#   scripts/install_packages.sh [--add-architecture ARCH] PACKAGE...
# --add-architecture first lets apt fetch ARCH's packages (dpkg
# --add-architecture, then apt-get update) if dpkg or apt's lists lack it.
set -euo pipefail

sudo=""
[[ $(id -u) -ne 0 ]] && sudo=sudo
updated=0
if [[ ${1:-} == --add-architecture ]]; then
  arch=$2
  shift 2
  if ! dpkg --print-foreign-architectures | grep -qx "$arch" || ! apt-cache show "dpkg:$arch" >/dev/null 2>&1; then
    echo "== adding the $arch architecture to dpkg"
    $sudo dpkg --add-architecture "$arch"
    $sudo apt-get update -qq
    updated=1
  fi
fi

missing=()
for p in "$@"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "== installing: ${missing[*]}"
  ((updated)) || $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
