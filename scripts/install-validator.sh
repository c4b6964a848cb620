#!/usr/bin/env bash
# Installs the Khronos glTF-Validator (npm package gltf-validator, pinned by
# tests/defaultscene/package-lock.json) into tests/defaultscene/node_modules, and node + npm from
# Debian if they are missing. Idempotent: does nothing when the pinned version is already there.
#
#   scripts/install-validator.sh     # then: node tests/defaultscene/validate.mjs scenes/default.glb
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
dir="$here/tests/defaultscene"

if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends nodejs npm
fi

# The version the lock file pins, and the one installed (if any).
wanted="$(node -e 'console.log(require(process.argv[1]).packages["node_modules/gltf-validator"].version)' \
  "$dir/package-lock.json")"
have="$(node -e 'try { console.log(require(process.argv[1]).version) } catch { console.log("") }' \
  "$dir/node_modules/gltf-validator/package.json")"
if [ "$have" = "$wanted" ]; then
  echo "install-validator: gltf-validator $have present in $dir/node_modules"
  exit 0
fi
npm ci --prefix "$dir" --no-audit --no-fund --loglevel=error
echo "install-validator: installed gltf-validator $wanted into $dir/node_modules"
