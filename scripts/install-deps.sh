#!/usr/bin/env bash
# Installs every Debian package the build and the tests need: .ci/packages.txt plus the lists
# the parts of the project keep beside it (.ci/packages-*.txt). Needs root (or sudo).
set -euo pipefail
cd "$(dirname "$0")/.."
pkgs=$(cat .ci/packages.txt .ci/packages-*.txt 2>/dev/null | sed 's/#.*//' | tr -s ' \n' '\n' | sort -u | tr '\n' ' ')
SUDO=""
[ "$(id -u)" = 0 ] || SUDO=sudo
export DEBIAN_FRONTEND=noninteractive
missing=$(dpkg-query -W -f='${Package} ${Status}\n' $pkgs 2>/dev/null | awk '$4!="installed"{print $1}' || true)
# dpkg-query omits packages it has never heard of; compare the lists.
installed=$(dpkg-query -W -f='${Package}\n' $pkgs 2>/dev/null | sort -u || true)
for p in $pkgs; do echo "$installed" | grep -qx "$p" || missing="$missing $p"; done
if [ -n "$(echo $missing)" ]; then
  echo "installing:$missing"
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends $pkgs
else
  echo "all build dependencies are installed"
fi
