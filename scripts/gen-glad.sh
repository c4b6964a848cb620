#!/usr/bin/env bash
# Regenerates the committed GL function loader in src/render/glad/ (the build never runs this).
# Needs glad2 from PyPI at the pinned version: `pip install glad2==2.0.8`. --reproducible makes
# glad use the Khronos XML bundled in that package instead of downloading the latest one, so the
# same version gives byte-identical files.
#
# What is generated and why:
#   gl:core=3.3   the API floor every backend must give (OSMesa and EGL on Mesa give 4.5); the
#                 header then holds nothing a 3.3 context may lack, so no code can call a null pointer.
#   extensions    optional features, each checked at run time through its flag in GladGLContext:
#                 GL_ARB_clip_control (reversed-Z depth), GL_KHR_debug (driver messages),
#                 GL_ARB/EXT_texture_filter_anisotropic (texture sampling quality).
#   c --mx        function pointers live in a GladGLContext struct, one per GL context, filled by
#                 gladLoadGLContext(&gl, get_proc_address) from whatever backend made it current.
#                 No --loader: the backends open their libraries themselves (src/render/*_context.cpp).
set -euo pipefail
glad_version=2.0.8
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$root/src/render/glad"

have="$(python3 -c 'import importlib.metadata as m; print(m.version("glad2"))' 2>/dev/null || true)"
if [ "$have" != "$glad_version" ]; then
  echo "gen-glad: need glad2 $glad_version (found '${have:-none}'): pip install glad2==$glad_version" >&2
  exit 1
fi

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
python3 -m glad --quiet --reproducible \
  --api gl:core=3.3 \
  --extensions GL_ARB_clip_control,GL_KHR_debug,GL_ARB_texture_filter_anisotropic,GL_EXT_texture_filter_anisotropic \
  --out-path "$tmp" \
  c --mx

rm -rf "$out"
mkdir -p "$out"
cp -r "$tmp/include" "$tmp/src" "$out/"
echo "gen-glad: wrote $(cd "$out" && find . -type f | sort | tr '\n' ' ')"
