#!/usr/bin/env bash
# The Python module's build dependency (docs/python.md): nanobind, pinned, in a virtual environment at
# build-venv/ (ignored by git, like every build*/ folder), made from Debian's python3 with its system
# packages (python3-numpy, python3-pytest from install-deps.sh) visible. Debian's pip refuses installs
# into the system Python (PEP 668), hence the venv. The CMake build finds nanobind there by itself
# (python/CMakeLists.txt); without it (no network, no python3-venv) the build still works and leaves
# the module and its tests out with one STATUS line, so this script never fails the caller.
#   bash scripts/install-python-deps.sh     # idempotent; run from anywhere
set -uo pipefail
cd "$(dirname "$0")/.."
nanobind_version=2.4.0
venv=build-venv
if [ -x "$venv/bin/python" ] && "$venv/bin/python" -m nanobind --version 2>/dev/null | grep -qx "$nanobind_version"; then
  echo "install-python-deps: nanobind $nanobind_version present in $venv"
  exit 0
fi
if ! /usr/bin/python3 -m venv --system-site-packages "$venv"; then
  echo "install-python-deps: note: cannot make $venv (python3-venv missing?); the Python module will be left out"
  exit 0
fi
if ! "$venv/bin/python" -m pip install -q --disable-pip-version-check "nanobind==$nanobind_version"; then
  echo "install-python-deps: note: pip could not install nanobind $nanobind_version; the Python module will be left out"
  exit 0
fi
echo "install-python-deps: nanobind $nanobind_version installed in $venv"
