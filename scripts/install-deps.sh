#!/usr/bin/env bash
# Installs every Debian package ccpilot needs to build, test (slurm-wlm and munge: the
# one-node Slurm of scripts/slurm-local.sh), plot and replay.
# Safe to re-run: apt-get skips what is already installed.
set -euo pipefail
packages=(
  cmake g++ make
  libeigen3-dev libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev nlohmann-json3-dev libpugixml-dev
  sumo sumo-tools
  python3 python3-matplotlib python3-numpy python3-mpmath
  xvfb xauth libpng-dev libx11-dev ffmpeg
  slurm-wlm munge
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y --no-install-recommends "${missing[@]}"
fi
