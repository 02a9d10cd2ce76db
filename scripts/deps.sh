#!/usr/bin/env bash
# Installs the Debian packages kneewalk needs, only those missing; quiet when all are there.
# Usage: scripts/deps.sh [core|browser]   (browser adds Chromium for the report's browser test)
set -euo pipefail
core=(cmake ninja-build g++ make pkg-config git
      libeigen3-dev libboost-dev libcairo2-dev libpango1.0-dev fonts-dejavu-core
      libosmesa6-dev libavcodec-dev libavformat-dev libavutil-dev libswscale-dev
      libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev nlohmann-json3-dev libtomlplusplus-dev
      openmpi-bin libopenmpi-dev
      pybind11-dev python3-dev python3-numpy python3-pytest python3-venv python3-pip python3-setuptools python3-wheel
      libnlopt-dev libnlopt-cxx-dev
      python3-jsonschema help2man python3-matplotlib
      poppler-utils  # pdffonts: the PDF figures embed their fonts (tests/draw)
      clang-format)  # the sources keep .clang-format (tests/docs, make format)
browser=(chromium)
want=("${core[@]}")
[ "${1:-core}" = browser ] && want=("${browser[@]}")

missing=()
for p in "${want[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "deps: installing ${missing[*]}"
sudo=""
[ "$(id -u)" -ne 0 ] && sudo=sudo
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
