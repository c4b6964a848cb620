#!/usr/bin/env bash
# Offscreen render speed of `flythrough render`, end to end; docs/performance.md has the results
# and how to read them. Makes the benchmark scenes (scripts/make-bench-scenes.py) in the build
# folder, renders the first N frames of each scene under each setting, and prints one row per run
# and the medians. Then it measures the PNG encode cost of a rendered 720p frame (bench_image
# --frame), our default against Rle and libpng's defaults.
#
#   scripts/bench-render.sh                        # build/, 30 frames, 2 repetitions, everything
#   scripts/bench-render.sh --build build-perf --frames 40 --repeat 2
#   scripts/bench-render.sh --scenes "default tri100k" --settings "base samples1" --no-encode
#
# Columns: load (1-minute load average at the start), fps e2e (flythrough's summary), fps stdy
# (from the first PNG on to exit), the GL thread's wall ms/frame from the summary (draw, readback
# including waiting for llvmpipe, RGBA to RGB, blocked on the encoder queue), then CPU ms/frame
# from /proc per kind of thread (GL thread, llvmpipe-* rasterizer threads, the PNG encoders) and
# in total. par: how many of the render's threads wanted a core on average (capped at 2). est fps
# = 1000 * par / total CPU ms, an estimate for an idle machine. 2core fps = 2000 / total CPU ms,
# the bound with no idle waits. The machine may be shared: compare rows of one run as ratios.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$here/build"
frames=30
repeat=2
scenes="default tri100k tri1m draws1k"
settings="base samples1 lp1 threads1 threads4"
encode=1

usage() {
  sed -n '2,18p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
  cat <<'EOF'
Options:
  --build DIR        build folder with src/app/flythrough and bench/image/bench_image (default: build)
  --frames N         frames per run, the first N of each path (default 30)
  --repeat R         runs of each scene and setting; rows show each run (default 2)
  --scenes LIST      of: default tri100k tri1m draws1k draws4k, or .gltf/.glb files (orbits) (default: the first four)
  --settings LIST    of (default: all):
                       base      --samples 4 (the default), llvmpipe's default threads, default encoders
                       samples1  --samples 1
                       lp1       LP_NUM_THREADS=1 (one rasterizer thread)
                       threads1  --threads 1 (one PNG encoder thread)
                       threads4  --threads 4
                       noshadows --shadows off (shadows are on by default)
                       nopointshadows --point-shadows off (point lights cast no shadow)
                       envnone   --environment none (today's key light and fill, no image-based lighting)
                       plain     --environment none --shadows off (the frames before lighting and shadows)
                       envhdr    --environment FLYTHROUGH_BENCH_HDR (default: ../shared/environments/*.hdr)
  --no-encode        skip the bench_image PNG encode measurement
EOF
}

while [ $# -gt 0 ]; do
  case "$1" in
    --build) build="$(cd "$2" && pwd)"; shift 2 ;;
    --frames) frames="$2"; shift 2 ;;
    --repeat) repeat="$2"; shift 2 ;;
    --scenes) scenes="$2"; shift 2 ;;
    --settings) settings="$2"; shift 2 ;;
    --no-encode) encode=0; shift ;;
    -h|--help) usage; exit 0 ;;
    *) echo "bench-render: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
case "$frames" in ''|*[!0-9]*|0) echo "bench-render: --frames: expected a positive integer, got \"$frames\"" >&2; exit 2 ;; esac
case "$repeat" in ''|*[!0-9]*|0) echo "bench-render: --repeat: expected a positive integer, got \"$repeat\"" >&2; exit 2 ;; esac

flythrough="$build/src/app/flythrough"
bench_image="$build/bench/image/bench_image"
[ -x "$flythrough" ] || { echo "bench-render: $flythrough: not built (cmake --build $build --target flythrough)" >&2; exit 2; }

scene_dir="$build/bench-scenes"
work="$(mktemp -d "${TMPDIR:-/tmp}/bench-render.XXXXXX")"
trap 'rm -rf "$work"' EXIT
python3 "$here/scripts/make-bench-scenes.py" "$scene_dir" >/dev/null

echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ //'), $(nproc) cores," \
     "Mesa $(dpkg-query -W -f='${Version}' libgl1-mesa-dri 2>/dev/null || echo '?') (llvmpipe via OSMesa)"
echo "size 1280x720, $frames frames per run, $repeat runs each;" \
     "$(date -u '+%Y-%m-%d %H:%M UTC')"

# The runs, in Python (standard library): it starts each render, samples every thread of it from
# /proc/PID/task/*/stat every 20 ms and attributes CPU time: the main thread is the GL thread,
# threads named llvmpipe-* rasterize, the others (the FrameWriter's) encode PNGs. "Steady" numbers
# start when the first frame's PNG appears (scene loading, context creation and llvmpipe's shader
# compilation are behind it) and end at exit: (N - 1) frames.
python3 - "$flythrough" "$scene_dir" "$work" "$frames" "$repeat" "$scenes" "$settings" <<'PY'
import glob, os, re, statistics, subprocess, sys, tempfile, time

flythrough, scene_dir, work, frames, repeat, scenes, settings = sys.argv[1:]
frames, repeat = int(frames), int(repeat)
TICK = os.sysconf("SC_CLK_TCK")
SETTINGS = {"base": ([], {}), "samples1": (["--samples", "1"], {}), "lp1": ([], {"LP_NUM_THREADS": "1"}),
            "threads1": (["--threads", "1"], {}), "threads4": (["--threads", "4"], {}),
            "noshadows": (["--shadows", "off"], {}),
            "nopointshadows": (["--point-shadows", "off"], {}),
            "envnone": (["--environment", "none"], {}),
            "plain": (["--environment", "none", "--shadows", "off"], {}),
            "envhdr": (["--environment", os.environ.get("FLYTHROUGH_BENCH_HDR", os.path.join(
                os.path.dirname(flythrough), "../../../shared/environments/qwantani_afternoon_puresky_1k.hdr"))], {})}
SUMMARY = re.compile(r"(\d+) frames in ([\d.]+) s \(([\d.]+) fps\); GL thread ms/frame: draw ([\d.]+), "
                     r"readback ([\d.]+), to RGB ([\d.]+), waiting for encoders ([\d.]+)")


def threads(pid):
    """{tid: (name, state, cpu seconds)} of a running process."""
    out = {}
    try:
        tids = os.listdir("/proc/%d/task" % pid)
    except OSError:
        return out
    for tid in tids:
        try:
            with open("/proc/%d/task/%s/stat" % (pid, tid)) as f:
                stat = f.read()
        except OSError:
            continue
        fields = stat[stat.rindex(")") + 2:].split()
        out[tid] = (stat[stat.index("(") + 1:stat.rindex(")")], fields[0],
                    (int(fields[11]) + int(fields[12])) / TICK)  # state, utime + stime
    return out


def split(pid, seen):
    """CPU seconds of the GL thread, llvmpipe's threads and the encoder threads."""
    gl = sum(c for tid, (n, _, c) in seen.items() if tid == str(pid))
    lp = sum(c for tid, (n, _, c) in seen.items() if n.startswith("llvmpipe"))
    return gl, lp, sum(c for _, (_, _, c) in seen.items()) - gl - lp


def run(cmd, env, out_dir):
    load = os.getloadavg()[0]
    log = tempfile.TemporaryFile(mode="w+")  # a file, not a pipe: a full pipe would stall the render
    start = time.monotonic()
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=log, env=env)
    seen, at_first, t_first, done_first, runnable = {}, None, None, 0, []
    # waitid with WNOWAIT leaves the child unreaped, so wait4 below still gets its resource usage.
    while os.waitid(os.P_PID, proc.pid, os.WEXITED | os.WNOHANG | os.WNOWAIT) is None:
        now = threads(proc.pid)
        seen.update(now)
        written = len(glob.glob(os.path.join(out_dir, "frame_*.png"))) if at_first is None else 0
        if written > 0:
            at_first, t_first, done_first = split(proc.pid, seen), time.monotonic(), written
        elif at_first is not None:
            # Threads that want a core now (running or waiting for one): the render's own
            # parallelism, whatever else the machine runs. Capped at the 2 cores it could use.
            runnable.append(min(2, sum(1 for _, st, _ in now.values() if st == "R")))
        time.sleep(0.02)
    _, status, usage = os.wait4(proc.pid, 0)
    end = time.monotonic()
    log.seek(0)
    text = log.read()
    code = os.waitstatus_to_exitcode(status)
    if code != 0:
        sys.exit("bench-render: %s failed (exit %d): %s" % (" ".join(cmd), code, text.strip()[-400:]))
    m = SUMMARY.search(text)
    if not m:
        sys.exit("bench-render: no summary line from flythrough render: " + text.strip()[-400:])
    n = int(m.group(1))
    gl, lp, enc = split(proc.pid, seen)
    total = usage.ru_utime + usage.ru_stime
    r = {"load": load, "fps": float(m.group(3)), "draw": float(m.group(4)), "readback": float(m.group(5)),
         "rgb": float(m.group(6)), "encq": float(m.group(7))}
    if at_first is None or n - done_first < 1:
        sys.exit("bench-render: too few frames to time after the first one was written (use more --frames)")
    steady = n - done_first  # frames written between the first file's appearance and exit
    r["steady_fps"] = steady / (end - t_first)
    r["gl"], r["lp"], r["enc"] = (1000 * (a - b) / steady for a, b in zip((gl, lp, enc), at_first))
    r["cpu"] = 1000 * (total - sum(at_first)) / steady  # rusage: includes threads that already ended
    r["startup"] = t_first - start
    r["par"] = sum(runnable) / len(runnable) if runnable else float("nan")
    return r


ROW = "%-8s %-9s %4s %5s %5s | %6s %6s %5s %5s | %6s %6s %5s %6s | %4s %5s %5s | %5s"
FMT = ("%-8s %-9s %4.1f %5.2f %5.2f | %6.1f %6.1f %5.1f %5.1f | %6.1f %6.1f %5.1f %6.1f | %4.2f %5.1f %5.1f"
       " | %5.1f")
KEYS = ("load", "fps", "steady_fps", "draw", "readback", "rgb", "encq", "gl", "lp", "enc", "cpu", "par", "est_fps",
        "cpu_fps", "startup")


def header():
    print(ROW % ("", "", "load", "fps", "fps", "", "rdbk", "to", "enc", "GL", "llvm", "PNG", "total", "",
                 "est", "2core", "start"))
    print(ROW % ("scene", "setting", "", "e2e", "stdy", "draw", "+wait", "RGB", "queue", "CPU", "pipe", "CPU", "CPU",
                 "par", "fps", "fps", "s"))


def row(scene, setting, r):
    name = os.path.splitext(os.path.basename(scene))[0]  # a model file: its name
    print(FMT % ((name, setting) + tuple(r[k] for k in KEYS)), flush=True)


jobs = []
for scene in scenes.split():
    if scene == "default":
        inputs = []
    elif scene in ("tri100k", "tri1m", "draws1k", "draws4k"):
        inputs = [os.path.join(scene_dir, scene + ".glb")]
    elif scene.endswith((".gltf", ".glb")) and os.path.isfile(scene):
        inputs = [scene]  # a model file: its automatic orbit
    else:
        sys.exit("bench-render: unknown scene %s (default tri100k tri1m draws1k draws4k, or a .gltf/.glb file)" % scene)
    for setting in settings.split():
        if setting not in SETTINGS:
            sys.exit("bench-render: unknown setting %s (%s)" % (setting, " ".join(SETTINGS)))
        jobs.append((scene, setting, inputs))

# Round robin over the repetitions, so a change in the machine's load spreads over all settings.
results = {}
print()
header()
for _ in range(repeat):
    for scene, setting, inputs in jobs:
        args, extra_env = SETTINGS[setting]
        out_dir = os.path.join(work, "out")
        subprocess.run(["rm", "-rf", out_dir], check=True)
        cmd = [flythrough, "render", *inputs, "-o", out_dir, "--frames", "0-%d" % (frames - 1), *args]
        r = run(cmd, {**os.environ, **extra_env}, out_dir)
        r["cpu_fps"] = 2000 / r["cpu"]
        r["est_fps"] = 1000 * r["par"] / r["cpu"]
        results.setdefault((scene, setting), []).append(r)
        row(scene, setting, r)

if repeat > 1:
    print()
    print("median of %d runs:" % repeat)
    header()
    for scene, setting, _ in jobs:
        runs = results[(scene, setting)]
        row(scene, setting, {k: statistics.median(r[k] for r in runs) for k in KEYS})
PY

if [ "$encode" = 1 ]; then
  if [ ! -x "$bench_image" ]; then
    echo "bench-render: $bench_image not built; skipping the encode measurement" >&2
    exit 0
  fi
  echo
  echo "PNG encode of a rendered 1280x720 frame (frame 10; bench_image --frame, CPU ms per frame, min of 3):"
  for scene in $scenes; do
    case "$scene" in default) input=() ;; *) input=("$scene_dir/$scene.glb") ;; esac
    rm -rf "$work/one"
    "$flythrough" render "${input[@]}" -o "$work/one" --frames 10 --quiet
    frame="$(ls "$work/one"/frame_*.png | head -1)"
    # content 2 = the given frame; level 1 + Sub filter with strategy Default (ours) or Rle, and
    # level 6 + Adaptive (libpng's defaults) for scale.
    "$bench_image" --frame="$frame" \
      --benchmark_filter='BM_EncodePng/content:2/ch:[34]/level:(1/filter:1/strategy:[01]|6/filter:5)' \
      --benchmark_repetitions=3 --benchmark_report_aggregates_only=true 2>/dev/null |
      awk -v s="$scene" '$1 ~ /_min$/ {
        what = $1 ~ /level:6/ ? "libpng defaults (6, Adaptive)" : $1 ~ /strategy:1/ ? "level 1, Sub, Rle" : "level 1, Sub (default)"
        kib = $7; sub(/file_KiB=/, "", kib)
        printf "  %-8s %-30s %6.1f ms CPU  %5.0f KiB\n", s, what, $4, kib }'
  done
fi
