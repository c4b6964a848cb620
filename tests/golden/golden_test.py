#!/usr/bin/env python3
"""Golden-image test driver: renders one case with the built `flythrough` and compares each frame
with the committed golden PNG through `flythrough compare`, using the thresholds in the case's
manifest.json (tests/golden/README.md describes the manifest). CTest runs it once per case.

    golden_test.py --flythrough BIN --source-dir ROOT --case DIR --work DIR --report DIR

Kinds of case (the manifest's "kind"):
  golden       render, compare every frame with DIR/frame_NNNNN.png; all must pass
  sensitivity  render the "base" case with one deliberate change; every frame must FAIL the base's
               comparison (so the thresholds are tight enough to catch that change)
  stability    render the base case again (twice, or under other environment variables); every frame
               must pass, and a run marked "same_as_previous" must reproduce the run before it byte for byte

UPDATE_GOLDEN=1 in the environment: a golden case writes its new frames over the goldens (only
files whose bytes changed), removes goldens of frames no longer listed and records the GL renderer
string in the manifest, instead of comparing; review the result with `git diff --stat`.

A failing case copies expected / actual / diff PNGs to REPORT/<case>/ and rewrites REPORT/index.html,
one page that shows every failing case side by side, and prints its path; a passing case removes its
old entry. Exit status: 0 pass, 1 fail, 2 bad manifest or tool error, 77 skipped (scene absent).
"""

import argparse
import fcntl
import html
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

SKIP = 77
RENDER_TIMEOUT_S = 300  # a case renders 1-3 small frames in about a second; this only stops a hang
THRESHOLD_KEYS = {"pixel_threshold": "--pixel-threshold", "max_difference": "--max-difference",
                  "max_mean": "--max-mean", "max_percent": "--max-percent", "min_psnr": "--min-psnr"}
RENDERER_LINE = re.compile(r"^flythrough: (.+ via \w+), \d+x\d+, ")


class CaseError(Exception):
    """A bad manifest or a tool failure: one line naming the file, where and what."""


# ---------------------------------------------------------------------------------------------------
# Manifests


def load_manifest(case_dir):
    path = os.path.join(case_dir, "manifest.json")
    try:
        with open(path, encoding="utf-8") as f:
            text = f.read()
    except OSError as e:
        raise CaseError(f"{path}: file: cannot open: {e.strerror}")
    try:
        manifest = json.loads(text)
    except json.JSONDecodeError as e:
        raise CaseError(f"{path}: {e.lineno}:{e.colno}: {e.msg}")
    if not isinstance(manifest, dict):
        raise CaseError(f"{path}: (root): expected a JSON object")
    return path, manifest


def need(manifest, path, key, kind, default=None, required=True):
    if key not in manifest:
        if required:
            raise CaseError(f"{path}: /{key}: missing required key")
        return default
    value = manifest[key]
    ok = {"str": lambda v: isinstance(v, str), "int": lambda v: isinstance(v, int) and not isinstance(v, bool),
          "frames": lambda v: isinstance(v, list) and v and all(isinstance(x, int) and x >= 0 for x in v),
          "obj": lambda v: isinstance(v, dict), "list": lambda v: isinstance(v, list),
          "str?": lambda v: v is None or isinstance(v, str)}[kind](value)
    if not ok:
        expected = {"str": "a string", "int": "an integer", "frames": "a non-empty array of frame numbers >= 0",
                    "obj": "an object", "list": "an array", "str?": "a string or null"}[kind]
        raise CaseError(f"{path}: /{key}: expected {expected}, got {json.dumps(value)}")
    return value


def merged_options(base, changes):
    """base ("--flag value" pairs) with each flag of changes replaced by its new value, or added."""
    flags = {o for o in changes if isinstance(o, str) and o.startswith("--")}
    kept, i = [], 0
    while i < len(base):
        if base[i] in flags:
            i += 2 if i + 1 < len(base) and not str(base[i + 1]).startswith("--") else 1
            continue
        kept.append(base[i])
        i += 1
    return kept + list(changes)


def thresholds_args(manifest, path):
    t = need(manifest, path, "thresholds", "obj")
    if not isinstance(manifest.get("thresholds_reason"), str) or not manifest["thresholds_reason"].strip():
        raise CaseError(f"{path}: /thresholds_reason: missing (say why these thresholds are right for this case)")
    args = []
    for key, value in t.items():
        if key not in THRESHOLD_KEYS:
            raise CaseError(f"{path}: /thresholds/{key}: unknown key (allowed: {', '.join(THRESHOLD_KEYS)})")
        if not isinstance(value, (int, float)) or isinstance(value, bool) or value < 0:
            raise CaseError(f"{path}: /thresholds/{key}: expected a number >= 0, got {json.dumps(value)}")
        args += [THRESHOLD_KEYS[key], str(value)]
    return args


class Case:
    """What to render and how to judge it, from a golden manifest (and a sensitivity/stability one)."""

    def __init__(self, case_dir, source_dir):
        self.dir = case_dir
        self.manifest_path, self.manifest = load_manifest(case_dir)
        m, p = self.manifest, self.manifest_path
        self.kind = need(m, p, "kind", "str", "golden", required=False)
        if self.kind not in ("golden", "sensitivity", "stability"):
            raise CaseError(f"{p}: /kind: unknown value {json.dumps(self.kind)} (golden, sensitivity, stability)")
        if self.kind == "golden":
            self.golden_dir, golden = case_dir, m
            golden_path = p
        else:
            base = need(m, p, "base", "str")
            self.golden_dir = os.path.normpath(os.path.join(case_dir, base))
            golden_path, golden = load_manifest(self.golden_dir)
            if golden.get("kind", "golden") != "golden":
                raise CaseError(f"{p}: /base: {base} is not a golden case")
        self.golden_manifest_path, self.golden_manifest = golden_path, golden
        scene = need(golden, golden_path, "scene", "str?")
        path = need(golden, golden_path, "path", "str?")
        if self.kind == "sensitivity" and "scene" in m:
            scene = need(m, p, "scene", "str")  # a scene variant replaces the base's scene
        self.scene = None if scene is None else os.path.normpath(os.path.join(source_dir, scene))
        self.path = None if path is None else os.path.normpath(os.path.join(self.golden_dir, path))
        self.size = need(golden, golden_path, "size", "str")
        if not re.fullmatch(r"\d+x\d+", self.size):
            raise CaseError(f"{golden_path}: /size: expected WIDTHxHEIGHT, got {json.dumps(self.size)}")
        self.samples = need(golden, golden_path, "samples", "int")
        self.options = need(golden, golden_path, "options", "list", [], required=False)
        # An environment image beside the repository (../shared/environments/...): relative to it.
        environment = need(golden, golden_path, "environment", "str?", None, required=False)
        self.environment = None if environment is None else os.path.normpath(os.path.join(source_dir, environment))
        if self.environment:
            self.options = self.options + ["--environment", self.environment]
        # A sensitivity case's deliberate change may be options: each replaces the base case's
        # value of the same option, or is added.
        if self.kind == "sensitivity":
            self.options = merged_options(self.options, need(m, p, "options", "list", [], required=False))
        self.golden_frames = need(golden, golden_path, "frames", "frames")
        self.frames = need(m, p, "frames", "frames") if self.kind != "golden" else self.golden_frames
        missing = [f for f in self.frames if f not in self.golden_frames]
        if missing:
            raise CaseError(f"{p}: /frames: {missing} have no golden in {golden_path} (frames {self.golden_frames})")
        self.compare_args = thresholds_args(golden, golden_path)
        self.renderer = golden.get("renderer")
        self.skip_if_missing = golden.get("skip_if_missing", False) is True

    def golden_png(self, frame):
        return os.path.join(self.golden_dir, "frame_%05d.png" % frame)


# ---------------------------------------------------------------------------------------------------
# Path changes for sensitivity cases


def yaw_point(p, center, cos_a, sin_a, is_direction):
    """Rotates p about the vertical axis through `center` (counter-clockwise seen from above)."""
    x, y, z = p if is_direction else (p[0] - center[0], p[1], p[2] - center[2])
    rx, rz = cos_a * x + sin_a * z, -sin_a * x + cos_a * z
    return [rx, y, rz] if is_direction else [rx + center[0], y, rz + center[2]]


def change_path(spec, change, where):
    """Applies one deliberate change to a path document (a dict), in place."""
    if set(change) - {"yaw_degrees", "fov_scale", "ease"} or len(change) != 1:
        raise CaseError(f"{where}: /change: expected one of yaw_degrees, fov_scale, ease, got {json.dumps(change)}")
    if "yaw_degrees" in change:
        # Everything turns rigidly about the vertical line through the first point, where frame 0's
        # camera stands: at t = 0 the camera keeps its place and looks yaw_degrees further left.
        if spec.get("orientation", {}).get("up", [0, 1, 0]) != [0, 1, 0]:
            raise CaseError(f"{where}: /change/yaw_degrees: the base path's up must be [0, 1, 0]")
        a = math.radians(change["yaw_degrees"])
        points = spec["curve"]["points"]
        first = points[0] if isinstance(points[0], list) else points[0]["p"]
        cos_a, sin_a = math.cos(a), math.sin(a)
        for i, point in enumerate(points):
            if isinstance(point, list):
                points[i] = yaw_point(point, first, cos_a, sin_a, False)
            else:
                for key in point:
                    point[key] = yaw_point(point[key], first, cos_a, sin_a, key != "p")
        orientation = spec.get("orientation", {})
        if "center" in orientation:
            orientation["center"] = yaw_point(orientation["center"], first, cos_a, sin_a, False)
    elif "fov_scale" in change:
        fov = spec.get("fov", 60)
        if isinstance(fov, dict):
            fov["keys"] = [[t, d * change["fov_scale"]] for t, d in fov["keys"]]
        else:
            spec["fov"] = fov * change["fov_scale"]
    else:
        timing = spec.setdefault("timing", {})
        timing["ease"] = change["ease"]
        for key in ("k1", "k2", "t1", "t2", "velocity"):
            timing.pop(key, None)  # the old ease's parameters would only draw warnings


# ---------------------------------------------------------------------------------------------------
# Running flythrough


def render(exe, case, out_dir, env_changes=None, path_override=None, scene_override=None):
    """Renders the case's frames into out_dir; returns the GL renderer string it printed."""
    cmd = [exe, "render"]
    scene = scene_override or case.scene
    path = path_override or case.path
    if scene:
        cmd.append(scene)
    if path:
        cmd.append(path)
    cmd += ["-o", out_dir, "--size", case.size, "--samples", str(case.samples), "--backend", "osmesa",
            "--frames", ",".join(str(f) for f in case.frames)] + [str(o) for o in case.options]
    env = dict(os.environ)
    for key, value in (env_changes or {}).items():
        if value is None:
            env.pop(key, None)
        else:
            env[key] = value
    try:
        run = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=RENDER_TIMEOUT_S)
    except subprocess.TimeoutExpired:
        raise CaseError(f"{case.manifest_path}: render: no result after {RENDER_TIMEOUT_S} s: {' '.join(cmd)}")
    renderer = None
    for line in run.stderr.splitlines():
        match = RENDERER_LINE.match(line)
        if match:
            renderer = match.group(1)
    if run.returncode != 0:
        raise CaseError(f"{case.manifest_path}: render failed (exit {run.returncode}): {' '.join(cmd)}\n"
                        f"{run.stderr.strip()}")
    for f in case.frames:
        if not os.path.isfile(os.path.join(out_dir, "frame_%05d.png" % f)):
            raise CaseError(f"{case.manifest_path}: render wrote no frame_{f:05d}.png: {' '.join(cmd)}")
    return renderer or "unknown (flythrough printed no renderer line)"


def compare(exe, case, expected, actual, diff):
    """Runs `flythrough compare`; returns (passed, the line it printed)."""
    cmd = [exe, "compare", expected, actual, "--diff", diff] + case.compare_args
    run = subprocess.run(cmd, capture_output=True, text=True, timeout=RENDER_TIMEOUT_S)
    if run.returncode not in (0, 1):
        raise CaseError(f"{expected}: compare failed (exit {run.returncode}): {run.stderr.strip()}")
    line = run.stdout.strip()
    # The actual image lives in a temporary folder; what matters is the numbers after it.
    return run.returncode == 0, line[len(actual) + 2:] if line.startswith(actual + ": ") else line


def same_bytes(a, b):
    with open(a, "rb") as fa, open(b, "rb") as fb:
        return fa.read() == fb.read()


# ---------------------------------------------------------------------------------------------------
# The failure report: REPORT/<case>/{expected,actual,diff}_NNNNN.png + result.json, and index.html


def write_text_atomic(path, text):
    fd, tmp = tempfile.mkstemp(dir=os.path.dirname(path), prefix=".tmp-")
    with os.fdopen(fd, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(tmp, path)


def update_report(report_dir, name, result):
    """result None: the case passed (drop its entry). Rewrites index.html under a lock, since CTest
    runs cases in parallel and each rewrites the one page."""
    os.makedirs(report_dir, exist_ok=True)
    with open(os.path.join(report_dir, ".lock"), "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        entry = os.path.join(report_dir, name)
        shutil.rmtree(entry, ignore_errors=True)
        if result is not None:
            os.makedirs(entry)
            for frame in result["frames"]:
                for role in ("expected", "actual", "diff"):
                    src = frame.pop(role + "_src", None)
                    if src and os.path.isfile(src):
                        shutil.copyfile(src, os.path.join(entry, "%s_%05d.png" % (role, frame["frame"])))
                        frame[role] = "%s/%s_%05d.png" % (name, role, frame["frame"])
            write_text_atomic(os.path.join(entry, "result.json"), json.dumps(result, indent=1) + "\n")
        write_index(report_dir)
    return os.path.join(report_dir, "index.html")


def write_index(report_dir):
    results = []
    for name in sorted(os.listdir(report_dir)):
        try:
            with open(os.path.join(report_dir, name, "result.json"), encoding="utf-8") as f:
                results.append(json.load(f))
        except (OSError, ValueError):
            continue
    e = html.escape
    parts = ["<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>flythrough golden failures</title>\n"
             "<style>body{font-family:sans-serif;margin:1em}img{image-rendering:pixelated;border:1px solid #888;"
             "width:480px}td{vertical-align:top;padding:2px 6px}h2{margin-top:1.5em}.bad{color:#b00}pre{margin:0 0 1em 0}</style>"
             "</head><body>\n<h1>Golden-image failures: %d case%s</h1>\n" % (len(results), "" if len(results) == 1 else "s")]
    if not results:
        parts.append("<p>No failing cases in the last run of each case.</p>\n")
    parts.append("<p>Diff: changed pixels red to yellow by size, smaller differences blue, unchanged pixels grey. "
                 "Update goldens after review: <code>UPDATE_GOLDEN=1 ctest --test-dir BUILD -L golden</code>.</p>\n")
    for r in results:
        parts.append("<h2>%s</h2>\n<p>%s</p>\n<p>manifest: <code>%s</code>; renderer now: <code>%s</code>; goldens made "
                     "with: <code>%s</code></p>\n" % (e(r["name"]), e(r["summary"]), e(r["manifest"]), e(r["renderer"]),
                                                      e(str(r.get("golden_renderer")))))
        parts.append("<table><tr><th>frame</th><th>expected</th><th>actual</th><th>diff</th></tr>\n")
        for f in r["frames"]:
            cells = "".join("<td>%s</td>" % ("<a href=\"%s\"><img src=\"%s\" alt=\"%s\"></a>" % (e(f[k]), e(f[k]), k)
                                              if k in f else "&mdash;") for k in ("expected", "actual", "diff"))
            parts.append("<tr><td>%d<br><span class=\"%s\">%s</span></td>%s</tr>\n<tr><td></td><td colspan=\"3\"><pre>%s"
                         "</pre></td></tr>\n" % (f["frame"], "bad" if f["failed"] else "", "FAIL" if f["failed"] else "ok",
                                           cells, e(f["line"])))
        parts.append("</table>\n")
    parts.append("</body></html>\n")
    write_text_atomic(os.path.join(report_dir, "index.html"), "".join(parts))


# ---------------------------------------------------------------------------------------------------
# The three kinds of case


def run_golden(args, case, name, work):
    actual_dir = os.path.join(work, "actual")
    renderer = render(args.flythrough, case, actual_dir)
    if os.environ.get("UPDATE_GOLDEN") == "1":
        update_goldens(case, actual_dir, renderer)
        update_report(args.report, name, None)
        return 0
    stray = sorted(f for f in os.listdir(case.dir) if re.fullmatch(r"frame_\d{5,}\.png", f) and
                   int(f[6:-4]) not in case.frames)
    frames, failed = [], 0
    for f in case.frames:
        expected, actual = case.golden_png(f), os.path.join(actual_dir, "frame_%05d.png" % f)
        diff = os.path.join(work, "diff_%05d.png" % f)
        if not os.path.isfile(expected):
            line = f"no golden {expected}; make it with: UPDATE_GOLDEN=1 ctest --test-dir BUILD -R '^{name}$'"
            ok = False
        else:
            ok, line = compare(args.flythrough, case, expected, actual, diff)
        print(f"frame {f}: {line}")
        failed += not ok
        frames.append({"frame": f, "failed": not ok, "line": line, "expected_src": expected, "actual_src": actual,
                       "diff_src": diff})
    note_renderer(case, renderer)
    problems = []
    if failed:
        problems.append(f"{failed} of {len(case.frames)} frames differ from the goldens beyond the thresholds")
    if stray:
        problems.append(f"goldens of frames not in the manifest's frames: {', '.join(stray)} (delete them, or "
                        f"add the frames)")
    return finish(args, case, name, renderer, frames, "; ".join(problems))


def update_goldens(case, actual_dir, renderer):
    changed = []
    for f in case.frames:
        src, dst = os.path.join(actual_dir, "frame_%05d.png" % f), case.golden_png(f)
        if os.path.isfile(dst) and same_bytes(src, dst):
            continue
        shutil.copyfile(src, dst + ".tmp")
        os.replace(dst + ".tmp", dst)
        changed.append(os.path.basename(dst))
    for f in os.listdir(case.dir):
        if re.fullmatch(r"frame_\d{5,}\.png", f) and int(f[6:-4]) not in case.frames:
            os.remove(os.path.join(case.dir, f))
            changed.append(f + " (removed)")
    if case.manifest.get("renderer") != renderer:
        # Rewrite only the renderer value, keeping the manifest's layout and the other keys as written.
        with open(case.manifest_path, encoding="utf-8") as fh:
            text = fh.read()
        new = json.dumps(renderer)
        if "renderer" in case.manifest:
            text, n = re.subn(r'("renderer"\s*:\s*)"(?:[^"\\]|\\.)*"', lambda m: m.group(1) + new, text, count=1)
        else:
            text = text.rstrip().rstrip("}").rstrip() + ",\n  \"renderer\": " + new + "\n}"
        write_text_atomic(case.manifest_path, text.rstrip() + "\n")
        changed.append("manifest.json renderer = " + renderer)
    print(f"UPDATE_GOLDEN: {case.dir}: " + (", ".join(changed) if changed else "unchanged"))


def note_renderer(case, renderer):
    if case.renderer and case.renderer != renderer:
        print(f"note: renderer is {renderer!r}; the goldens were made with {case.renderer!r} "
              f"(thresholds were set for that one; see tests/golden/README.md)")


def run_sensitivity(args, case, name, work):
    m, p = case.manifest, case.manifest_path
    path_override = None
    if "change" in m:
        if case.path is None:
            raise CaseError(f"{p}: /change: the base case renders the embedded path; a path change needs a path file")
        with open(case.path, encoding="utf-8") as f:
            spec = json.load(f)
        change_path(spec, need(m, p, "change", "obj"), p)
        path_override = os.path.join(work, "changed.path.json")
        with open(path_override, "w", encoding="utf-8") as f:
            json.dump(spec, f, indent=1)
    elif "scene" not in m and "options" not in m:
        raise CaseError(f"{p}: (root): a sensitivity case needs a path \"change\", a variant \"scene\" or \"options\"")
    if not need(m, p, "why", "str").strip():
        raise CaseError(f"{p}: /why: say what the change stands for")
    actual_dir = os.path.join(work, "changed")
    renderer = render(args.flythrough, case, actual_dir, path_override=path_override)
    frames, caught = [], 0
    for f in case.frames:
        expected, actual = case.golden_png(f), os.path.join(actual_dir, "frame_%05d.png" % f)
        diff = os.path.join(work, "diff_%05d.png" % f)
        ok, line = compare(args.flythrough, case, expected, actual, diff)
        print(f"frame {f} with the change: {line}")
        caught += not ok
        # Here a frame "fails" the test when the comparison did NOT notice the change.
        frames.append({"frame": f, "failed": ok, "line": line, "expected_src": expected, "actual_src": actual,
                       "diff_src": diff})
    note_renderer(case, renderer)
    problem = ""
    if caught < len(case.frames):
        problem = (f"the thresholds of {case.golden_manifest_path} did not catch the change in "
                   f"{len(case.frames) - caught} of {len(case.frames)} frames: they are too loose")
    return finish(args, case, name, renderer, frames, problem)


def run_stability(args, case, name, work):
    m, p = case.manifest, case.manifest_path
    runs = need(m, p, "runs", "list")
    if not runs:
        raise CaseError(f"{p}: /runs: expected at least one run")
    frames, problems, renderer = [], [], None
    first_dir = None
    for i, run in enumerate(runs):
        where = f"{p}: /runs/{i}"
        if not isinstance(run, dict) or not isinstance(run.get("env", {}), dict) or \
                not isinstance(run.get("same_as_previous", False), bool) or set(run) - {"label", "env", "same_as_previous"}:
            raise CaseError(f"{where}: expected {{\"label\": text, \"env\": {{NAME: value or null}}, "
                            f"\"same_as_previous\": bool}}")
        label = run.get("label", f"run {i}")
        out = os.path.join(work, f"run{i}")
        renderer = render(args.flythrough, case, out, env_changes=run.get("env", {}))
        print(f"{label}: renderer {renderer}")
        for f in case.frames:
            expected, actual = case.golden_png(f), os.path.join(out, "frame_%05d.png" % f)
            diff = os.path.join(work, f"diff{i}_%05d.png" % f)
            ok, line = compare(args.flythrough, case, expected, actual, diff)
            identical = same_bytes(expected, actual)
            bad = not ok
            if run.get("same_as_previous") and first_dir:
                if not same_bytes(os.path.join(first_dir, "frame_%05d.png" % f), actual):
                    bad = True
                    line += "; NOT byte-identical to the previous run"
            line = f"{label}: {line}; {'byte-identical to' if identical else 'differs in bytes from'} the golden"
            print(f"frame {f}: {line}")
            if bad:
                problems.append(f"frame {f} ({label})")
            frames.append({"frame": f, "failed": bad, "line": line, "expected_src": expected, "actual_src": actual,
                           "diff_src": diff})
        first_dir = out
    problem = ("not reproduced as the manifest requires: " + ", ".join(problems)) if problems else ""
    return finish(args, case, name, renderer, frames, problem)


def finish(args, case, name, renderer, frames, problem):
    result = None
    if problem:
        result = {"name": name, "summary": problem, "manifest": case.manifest_path, "renderer": renderer,
                  "golden_renderer": case.renderer, "frames": frames}
    index = update_report(args.report, name, result)
    if problem:
        print(f"FAIL: {name}: {problem}")
        print(f"report: {index}")
        return 1
    print(f"PASS: {name}")
    return 0


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--flythrough", required=True, help="the built flythrough binary")
    parser.add_argument("--source-dir", required=True, help="the repository root (scene paths are relative to it)")
    parser.add_argument("--case", required=True, help="the case folder (holds manifest.json)")
    parser.add_argument("--name", help="the case's name in the report (default: the folder name)")
    parser.add_argument("--work", required=True, help="scratch folder for this case (emptied first)")
    parser.add_argument("--report", required=True, help="the failure report folder (index.html)")
    args = parser.parse_args(argv)
    name = args.name or os.path.basename(os.path.normpath(args.case))
    try:
        case = Case(os.path.abspath(args.case), os.path.abspath(args.source_dir))
        if case.scene and not os.path.isfile(case.scene):
            if case.skip_if_missing:
                print(f"SKIP: {case.scene} is not here (the shared sample models are optional)")
                return SKIP
            raise CaseError(f"{case.golden_manifest_path}: /scene: no such file {case.scene}")
        if case.environment and not os.path.isfile(case.environment):
            if case.skip_if_missing:
                print(f"SKIP: {case.environment} is not here (the shared environments are optional)")
                return SKIP
            raise CaseError(f"{case.golden_manifest_path}: /environment: no such file {case.environment}")
        if os.environ.get("UPDATE_GOLDEN") == "1" and case.kind != "golden":
            print("UPDATE_GOLDEN: checking against the goldens as they are now (this case writes none)")
        shutil.rmtree(args.work, ignore_errors=True)
        os.makedirs(args.work)
        run = {"golden": run_golden, "sensitivity": run_sensitivity, "stability": run_stability}[case.kind]
        return run(args, case, name, args.work)
    except CaseError as e:
        print(f"golden_test.py: {e}", file=sys.stderr)
        index = update_report(args.report, name, {"name": name, "summary": str(e), "manifest": args.case,
                                                  "renderer": "-", "frames": []})
        print(f"report: {index}")
        return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
