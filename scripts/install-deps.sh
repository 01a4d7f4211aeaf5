#!/usr/bin/env bash
# Installs every Debian 12 package the toolkit needs to build and test.
# Idempotent: only missing packages are installed. No other downloads.
set -euo pipefail
PKGS=(
  build-essential cmake ninja-build pkg-config
  libcgal-dev libeigen3-dev libgmp-dev libmpfr-dev
  libboost-graph-dev libboost-filesystem-dev libboost-serialization-dev libboost-system-dev
  libcryptominisat5-dev
  catch2
  nlohmann-json3-dev libcli11-dev
  libcairo2-dev
  libompl-dev
  python3 python3-matplotlib parallel
  clang libclang-rt-14-dev
)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PKGS[@]} packages present"
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y --no-install-recommends "${missing[@]}"
