#!/usr/bin/env bash
# Installs exactly the Debian 12 packages cogform needs to build and test.
# Idempotent: packages already present are skipped, so a second run is a no-op.
# Usage: tools/install-deps.sh [--gui]   (--gui adds Dear ImGui, GLFW and Xvfb)
set -euo pipefail

core_packages=(
  build-essential cmake pkg-config
  libceres-dev libeigen3-dev libgoogle-glog-dev libgflags-dev
  libopenvdb-dev libboost-iostreams-dev libtbb-dev libblosc-dev zlib1g-dev
  libembree-dev
  nlohmann-json3-dev lib3mf-dev
  libgtest-dev libgmock-dev libbenchmark-dev
)
gui_packages=(libimgui-dev libstb-dev libglfw3-dev libgl-dev libgl1-mesa-dri xvfb xauth xdotool jq mesa-utils)

wanted=("${core_packages[@]}")
if [[ "${1:-}" == "--gui" ]]; then wanted+=("${gui_packages[@]}"); fi

missing=()
for p in "${wanted[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#wanted[@]} packages already installed"
  exit 0
fi

sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"
