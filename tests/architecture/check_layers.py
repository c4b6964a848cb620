#!/usr/bin/env python3
"""Keeps the layer rules of docs/architecture.md: which src/ folder may include which.

Reads every #include in src/ (the generated glad loader aside) and fails, naming file:line and the
rule, when a layer reaches one it may not: src/motion includes only motion/, base/, GLM and the
standard library; libraries never include src/app; only src/viewer includes GLFW (src/render draws
without a window); only src/render includes the GL loader and the GL/EGL/OSMesa headers; nlohmann-json, CLI11
and tinygltf stay in the layers that parse files or arguments.

    python3 tests/architecture/check_layers.py [SRC_DIR]
"""
import pathlib
import re
import sys

# Project layers each layer may include ("layer/..." in quotes).
ALLOWED_LAYERS = {
    "base": {"base"},
    "motion": {"motion", "base"},  # base: header-only, the one error shape
    "pathfile": {"pathfile", "motion", "base"},
    "interop": {"interop", "pathfile", "motion", "base"},
    "image": {"image", "base"},
    "video": {"video", "image", "base"},
    "scene": {"scene", "base"},
    "render": {"render", "scene", "motion", "image", "base"},
    "inspect": {"inspect", "scene", "motion", "base"},  # GL-free geometry queries (Embree) for `check`
    "viewer": {"viewer", "render", "scene", "motion", "pathfile", "image", "base"},
    "app": {"app", "viewer", "inspect", "render", "scene", "interop", "motion", "pathfile", "video", "image", "base"},
    # python/src, the Python module's C++ (docs/python.md): above app, and nothing includes it.
    "python": {"app", "viewer", "inspect", "render", "scene", "interop", "motion", "pathfile", "video", "image",
               "base"},
}
LAYERS = set(ALLOWED_LAYERS)

# Third-party headers (<prefix/...> or <name.h>) and the only layers that may include them.
SYSTEM_RULES = [
    (re.compile(r"^GLFW/"), {"viewer"}, "only the viewer opens windows"),
    (re.compile(r"^(glad/|GL/|EGL/|KHR/)"), {"render"}, "only src/render talks to GL"),
    (re.compile(r"^CLI/"), {"app"}, "command-line parsing belongs to src/app"),
    (re.compile(r"^tiny_gltf\.h$"), {"scene"}, "tinygltf stays inside src/scene"),
    (re.compile(r"^draco/"), {"scene"}, "Draco stays inside src/scene"),
    (re.compile(r"^png\.h$"), {"image"}, "libpng stays inside src/image"),
    (re.compile(r"^(jpeglib\.h|OpenEXR/|Imath/)"), {"image"}, "libjpeg and OpenEXR stay inside src/image"),
    (re.compile(r"^(libavformat|libavcodec|libavutil|libswscale)/"), {"video"}, "FFmpeg's libraries stay inside src/video"),
    (re.compile(r"^nlohmann/"), {"pathfile", "scene", "interop", "app", "viewer"},
     "JSON parsing belongs to the layers that read files"),
    (re.compile(r"^tl/"), {"base"}, "tl::expected is reached through base/error.h"),
    (re.compile(r"^embree3/"), {"inspect"}, "Embree stays inside src/inspect"),
    (re.compile(r"^nanobind/"), {"python"}, "nanobind stays inside the Python module (python/src)"),
    (re.compile(r"^Python\.h$"), {"python"}, "the Python C API stays inside the Python module (python/src)"),
]

# src/base is header-only and free of I/O except its one file-access module (file_uri.*: the rule for
# files a document names, shared by src/scene and src/interop; input_file.*: opening a user-named
# input without waiting on a FIFO); no other base file includes these.
BASE_IO = re.compile(r"^(filesystem|fstream|cstdio|unistd\.h|fcntl\.h|sys/.*)$")
BASE_IO_FILES = {"file_uri.h", "file_uri.cpp", "input_file.h", "input_file.cpp"}
BASE_IO_ALLOWED = {"error.h": {"cstdio"}}  # snprintf into a buffer for one_line's escapes; no file I/O

# What src/motion may include besides its own headers: GLM and standard headers (no extension).
MOTION_SYSTEM = re.compile(r"^(glm/.*|[a-z_0-9]+)$")

INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')


def check(src: pathlib.Path, python_src: pathlib.Path | None = None) -> list[str]:
    """`python_src`: the Python module's C++ folder (layer "python"), checked when it exists."""
    problems = []
    files = [(path, path.relative_to(src).parts[0]) for path in sorted(src.rglob("*"))]
    if python_src is not None and python_src.is_dir():
        files += [(path, "python") for path in sorted(python_src.rglob("*"))]
    for path, layer in files:
        if path.suffix not in {".h", ".cpp", ".hpp"} or "glad" in path.parts:
            continue
        if layer not in LAYERS:
            problems.append(f"{path}: folder src/{layer} is not a known layer (add it to check_layers.py)")
            continue
        problems += check_file(path, layer)
    return problems


def check_file(path: pathlib.Path, layer: str) -> list[str]:
    problems = []
    for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        match = INCLUDE.match(line)
        if not match:
            continue
        quote, header = match.groups()
        where = f"{path}:{number}: {layer} includes {header}"
        target = header.split("/")[0]
        if quote == '"':
            if layer == "python" and "/" not in header and (path.parent / header).exists():
                continue  # python/src's own headers sit beside the sources
            if target not in LAYERS or target == "python":
                problems.append(f"{where}: quoted includes name their layer (\"layer/file.h\")")
            elif target not in ALLOWED_LAYERS[layer]:
                problems.append(f"{where}: {layer} may include only {sorted(ALLOWED_LAYERS[layer])}")
            continue
        if (layer == "base" and BASE_IO.match(header) and path.name not in BASE_IO_FILES
                and header not in BASE_IO_ALLOWED.get(path.name, set())):
            problems.append(f"{where}: src/base does I/O only in file_uri.* and input_file.* (docs/architecture.md)")
        if layer == "motion" and not MOTION_SYSTEM.match(header):
            problems.append(f"{where}: src/motion includes only motion/, base/, glm and the standard library")
        for pattern, layers, why in SYSTEM_RULES:
            if pattern.match(header) and layer not in layers:
                problems.append(f"{where}: {why}")
    return problems


def main() -> int:
    src = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).parents[2] / "src")
    problems = check(src, src.parent / "python" / "src")
    for problem in problems:
        print(problem)
    print(f"check_layers: {len(problems)} problem(s) in {src}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
