#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) in build-fuzz and runs each for SECONDS on a
# fresh copy of its seed corpus. Exits non-zero on any finding, leaving the input that triggered it
# (crash-*, leak-*, timeout-*, oom-*) under build-fuzz/fuzz-work/<target>/. docs/robustness.md.
#
#   scripts/run-fuzzers.sh                   # 60 s per target
#   scripts/run-fuzzers.sh 3600 scene_fuzzer # one target for an hour
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
[ $# -gt 0 ] && shift
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(path_fuzzer scene_fuzzer gltf_camera_fuzzer nerfstudio_fuzzer transforms_fuzzer
                                         hdr_fuzzer exr_fuzzer sequence_fuzzer frame_header_fuzzer)
build=${FLYTHROUGH_FUZZ_BUILD:-$repo/build-fuzz}
work=$build/fuzz-work
samples=$repo/../shared/gltf-samples

if [ ! -f "$build/build.ninja" ]; then
  # -O2 -g without NDEBUG: the libraries' own and their headers' asserts stay on while fuzzing.
  CC=clang CXX=clang++ cmake -S "$repo" -B "$build" -G Ninja -DFLYTHROUGH_FUZZ=ON \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g" \
    "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O2 -g" >/dev/null
fi
cmake --build "$build" --target "${targets[@]}"

# The corpus: project files only, plus packed copies of the small Khronos samples when present.
seed_corpus() {
  local target=$1 dir=$2
  case $target in
    path_fuzzer)
      cp "$repo"/tests/data/paths/good/*.json "$repo"/tests/data/paths/bad/*.json "$dir"/
      cp "$repo"/scenes/*.path*.json "$dir"/
      ;;
    scene_fuzzer)
      cp "$repo"/fuzz/seeds/scene/* "$repo"/fuzz/seeds/scene-hostile/* "$repo"/scenes/default.glb "$dir"/
      find "$repo"/tests/data/gltf/bad -name '*.gl*' -exec cp {} "$dir"/ \;
      if [ -d "$samples" ]; then
        # Packed samples over 128 KiB load slowly enough (~0.1 s to 4 s here) to starve the mutator.
        local n=0 f
        while IFS= read -r -d '' f; do
          python3 "$repo/fuzz/seeds.py" pack "$f" "$dir/sample-$n.glb" || continue
          if [ "$(stat -c %s "$dir/sample-$n.glb")" -gt 131072 ]; then rm "$dir/sample-$n.glb"; else n=$((n + 1)); fi
        done < <(find "$samples" \( -name '*.gltf' -o -name '*.glb' \) -size -256k -print0 | sort -z)
      fi
      ;;
    gltf_camera_fuzzer)  # what `path from-gltf` reads: cameras, animations, accessors
      cp "$repo"/tests/data/interop/good/*.gltf "$repo"/tests/data/interop/bad/gltf-* "$dir"/
      cp "$repo"/fuzz/seeds/interop/*.gl* "$repo"/scenes/test/*.gltf "$dir"/
      ;;
    nerfstudio_fuzzer)
      cp "$repo"/tests/data/interop/bad/nerfstudio-* "$repo"/fuzz/seeds/interop/*nerfstudio*.json "$dir"/
      ;;
    transforms_fuzzer)
      cp "$repo"/tests/data/interop/bad/transforms-* "$repo"/fuzz/seeds/interop/*transforms*.json "$dir"/
      ;;
    sequence_fuzzer)  # what encode, verify and --skip-existing read back
      cp "$repo"/fuzz/seeds/sequence/*.json "$dir"/
      ;;
    frame_header_fuzzer)  # planted frames: PNG, JPEG and EXR headers, whole and broken
      cp "$repo"/fuzz/seeds/frame-header/* "$repo"/fuzz/seeds/environment/*.exr "$dir"/
      ;;
    hdr_fuzzer | exr_fuzzer)
      # Small valid maps and hostile ones (fuzz/seeds/environment: python3 fuzz/seeds.py environment).
      cp "$repo"/fuzz/seeds/environment/*."${target%_fuzzer}" "$dir"/
      ;;
  esac
  # Both parsers also get files of the other kinds (a scene named .json, a path, a README, a PNG
  # header, junk): the wrong-kind family of tests/robustness/corpus/kinds, prefixed against clashes.
  local kind
  for kind in "$repo"/tests/robustness/corpus/kinds/*; do cp "$kind" "$dir/kind-$(basename "$kind")"; done
  local regressions=$repo/tests/data/fuzz-regressions/$target
  [ -d "$regressions" ] && find "$regressions" -type f ! -name README.md -exec cp {} "$dir"/ \;
  return 0
}

status=0
summary=()
for target in "${targets[@]}"; do
  out=$work/$target
  rm -rf "$out/corpus"
  mkdir -p "$out/corpus"
  seed_corpus "$target" "$out/corpus"
  dict=$repo/fuzz/${target%_fuzzer}.dict
  echo "run-fuzzers: $target for $seconds s on $(ls "$out/corpus" | wc -l) seeds"
  rc=0
  # Scheduling by execution time keeps the large seeds (scenes/default.glb) from taking most runs.
  (cd "$out" && "$build/fuzz/$target" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 \
     -print_final_stats=1 -dict="$dict" -entropic_scale_per_exec_time=1 -artifact_prefix="$out/" \
     corpus/ >"$out/log" 2>&1) || rc=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$out/log" | tail -1)
  findings=$(find "$out" -maxdepth 1 -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' \
             -o -name 'oom-*' -o -name 'slow-unit-*' \) -newer "$out/corpus" | sort)
  if [ $rc -ne 0 ] || [ -n "$findings" ]; then
    status=1
    tail -n 60 "$out/log"
    summary+=("$target: FINDING (exit $rc) after ${execs:-?} executions: ${findings:-see $out/log}")
  else
    summary+=("$target: ${execs:-?} executions in $seconds s, no findings")
  fi
done
printf 'run-fuzzers: %s\n' "${summary[@]}"
[ $status -eq 0 ] || echo "run-fuzzers: reproduce with: build-fuzz/fuzz/<target> <file>; keep a fixed input in tests/data/fuzz-regressions/<target>/"
exit $status
