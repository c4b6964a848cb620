#!/usr/bin/env bash
# The glTF that `flythrough export --to gltf` writes, alone and --with-scene, through the Khronos
# glTF-Validator: every file must have 0 errors and 0 warnings (infos allowed: the validator's own
# "incomplete support" note on KHR_animation_pointer, and what the source scenes already have).
#
#   export_validate.sh FLYTHROUGH NODE VALIDATE_MJS SOURCE_DIR OUT_DIR [SAMPLES_DIR]
# Exit 0 all valid, 1 a file not valid, 77 the validator is not installed.
set -u
flythrough=$1 node=$2 validate=$3 src=$4 out=$5 samples=${6:-}
rm -rf "$out" && mkdir -p "$out/sub"
cases=(
  "$src/scenes/default.path.json|$out/alone.glb|"
  "$src/scenes/default.path.json|$out/alone.gltf|"
  "$src/tests/data/paths/good/full.json|$out/animated-fov.gltf|"
  "$src/tests/data/paths/good/keyed-knot-times-closed.json|$out/loop.glb|"
  "$src/scenes/default.path.json|$out/default-scene.glb|$src/scenes/default.glb"
  "$src/tests/data/paths/good/full.json|$out/sub/course.gltf|$src/scenes/test/course.gltf"
)
if [ -n "$samples" ] && [ -d "$samples" ]; then
  cases+=("$src/scenes/default.path.json|$out/box-animated.glb|$samples/BoxAnimated/glTF-Binary/BoxAnimated.glb"
          "$src/scenes/default.path.json|$out/sub/avocado-draco.gltf|$samples/Avocado/glTF-Draco/Avocado.gltf"
          "$src/tests/data/paths/good/full.json|$out/sub/cameras.gltf|$samples/Cameras/glTF/Cameras.gltf")
fi
status=0
for c in "${cases[@]}"; do
  IFS='|' read -r path file scene <<<"$c"
  if [ -n "$scene" ] && [ ! -f "$scene" ]; then echo "skip: $scene absent"; continue; fi
  args=("$flythrough" export "$path" --to gltf -o "$file")
  [ -n "$scene" ] && args+=(--with-scene "$scene")
  if ! "${args[@]}"; then echo "FAIL: ${args[*]}"; status=1; continue; fi
  "$node" "$validate" "$file" --max-warnings 0
  rc=$?
  [ $rc -eq 77 ] && exit 77
  [ $rc -ne 0 ] && { echo "FAIL: $file is not valid with 0 warnings"; status=1; }
done
exit $status
