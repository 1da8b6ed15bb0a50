#!/usr/bin/env bash
# Installs the Debian 12 packages sketchstage builds, tests and runs with.
# Idempotent: packages already present are skipped, and apt-get runs only when something is missing.
# `setup-debian.sh --missing` only prints the packages it would install, one a line.
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache clang libclang-rt-14-dev pkg-config
  libglfw3-dev libx11-dev libglm-dev libtinygltf-dev nlohmann-json3-dev
  libopenimageio-dev openimageio-tools libhidapi-dev libosmesa6-dev libegl-dev mesa-common-dev libgl-dev
  libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev libxxhash-dev
  xvfb xauth xdotool python3
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done

if [ "${1:-}" = "--missing" ]; then
  [ ${#missing[@]} -eq 0 ] || printf '%s\n' "${missing[@]}"
  exit 0
fi

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} Debian packages already installed"
  exit 0
fi

sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
echo "setup: installing ${missing[*]}"
"${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -q
"${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
