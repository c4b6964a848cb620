#!/usr/bin/env bash
# Installs every Debian 12 package flythrough needs to build, test and render. Idempotent; run as root.
set -euo pipefail
packages=(
  cmake ninja-build g++ pkg-config
  libglm-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libtinygltf-dev libstb-dev libdraco-dev libpng-dev libjpeg62-turbo-dev libopenexr-dev libwebp-dev webp
  libosmesa6-dev libegl-dev libegl1-mesa libgl-dev libglfw3-dev
  xvfb xauth xdotool python3
  python3-jsonschema
  python3-dev python3-venv python3-numpy python3-pytest
  clang libclang-rt-14-dev clang-format
  libexpected-dev universal-ctags libxxhash-dev
  libembree-dev
  libavformat-dev libavcodec-dev libswscale-dev libavutil-dev ffmpeg
  slurm-wlm munge
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
else
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
# The Python module's pinned nanobind (pip, in build-venv/); never fails: without it the module is left out.
bash "$(dirname "$0")/install-python-deps.sh"
