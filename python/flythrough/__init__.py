"""flythrough from Python: the renderer and the exact camera paths, frames as NumPy arrays.

    import flythrough as ft
    scene = ft.Scene("model.glb")              # ft.Scene(): the embedded default scene
    path = ft.Path("tour.json")                # ft.Path(): the default path; ft.Path.orbit(scene)
    r = ft.Renderer(scene, width=640, height=360, environment="none", shadows=False)
    out = r.render(path, frame=42, passes=("color", "depth"))
    out["color"]   # uint8 (H, W, 3): the bytes `flythrough render` writes to frame_00042.png
    out["depth"]   # float32 (H, W): eye-space depth, the EXR depth pass's floats
    ft.render(scene, path, "out/", frames="0-99")   # exactly `flythrough render`

Conventions (docs/python.md): camera-to-world matrices are OpenGL's (x right, y up, the camera looks
down -z) unless convention="opencv" (x right, y down, looking down +z); units are the scene's
(glTF: meters); fov is vertical, in degrees; K is the 3x3 pinhole matrix of the pixel grid (pixel
(u, v) covers [u, u+1) x [v, v+1), so the image center is (W/2, H/2)).
"""

from __future__ import annotations

import math
import os
from typing import Any, Iterable, Mapping, Optional, Sequence, Union

import numpy as np

from . import _flythrough as _ext
from ._flythrough import Error, InputError, MissingFileError, RenderError

__all__ = ["Scene", "Path", "Renderer", "render", "Error", "InputError", "MissingFileError", "RenderError",
           "PASSES"]

#: The passes Renderer.render returns: tone-mapped color (uint8), linear color before tone mapping
#: (float32 RGBA, premultiplied), depth (float32, eye-space z), world normal (float32 xyz), mask (bool:
#: the single-sample geometry pass hit geometry) and id (uint16: glTF node index + 1, 0 background).
PASSES = ("color", "linear", "depth", "normal", "mask", "id")

FileName = Union[str, "os.PathLike[str]", None]


def _file(file: FileName) -> Optional[str]:
    return None if file is None else os.fspath(file)


def _animations(animation: Union[str, Sequence[str], int, None]) -> list[str]:
    if animation is None:
        return []
    if isinstance(animation, (str, int)):
        return [str(animation)]
    return [str(a) for a in animation]


class Scene:
    """A glTF 2.0 scene (.gltf or .glb), loaded and checked as `flythrough render` loads it.

    Scene(file=None, *, variant=None, animation=None, scene_index=None, allow_outside_links=False, quiet=False)

    file: the scene file; None is the embedded default scene. variant: a KHR_materials_variants name
    (--variant). animation: what plays, "all", "none", a name or index, or a list of them (--animation);
    None: the path file's choice, else all. scene_index: the glTF scene (--scene). allow_outside_links:
    follow links out of the scene's folder (--allow-outside-links). quiet: no warnings on stderr.
    Raises MissingFileError / InputError with the CLI's message.
    """

    def __init__(self, file: FileName = None, *, variant: Optional[str] = None,
                 animation: Union[str, Sequence[str], int, None] = None, scene_index: Optional[int] = None,
                 allow_outside_links: bool = False, quiet: bool = False) -> None:
        self._scene = _ext._Scene(_file(file), variant, _animations(animation),
                                  -1 if scene_index is None else int(scene_index), bool(allow_outside_links),
                                  bool(quiet))

    @property
    def file(self) -> Optional[str]:
        """The scene file, or None for the embedded default scene."""
        return self._scene.file or None

    @property
    def name(self) -> str:
        """What messages call the scene: its file, or the embedded default's name."""
        return self._scene.name

    @property
    def animation_names(self) -> list[str]:
        """The scene's glTF animations by index."""
        return self._scene.animation_names

    @property
    def bounds(self) -> np.ndarray:
        """The world bounding box of the drawn geometry (rest pose): [[min x, y, z], [max x, y, z]]."""
        return np.array(self._scene.bounds)

    def __repr__(self) -> str:
        return f"flythrough.Scene({self.name!r})"


class Path:
    """A camera path (path format v1, docs/path-format.md) and its frame grid t_k = k / fps.

    Path(file=None, *, fps=None): file None is the embedded default path; fps overrides the file's
    (--fps). Path.orbit(scene) is the orbit `flythrough render SCENE` makes. Raises like the CLI.
    """

    def __init__(self, file: FileName = None, *, fps: Optional[float] = None, _path: Any = None) -> None:
        self._path = _path if _path is not None else _ext._Path(_file(file), fps)
        self._fps = fps  # as given: ft.render passes it on as --fps

    @staticmethod
    def orbit(scene: Scene, *, aspect: float = 16 / 9, fps: Optional[float] = None) -> "Path":
        """The automatic orbit around `scene` (what `render SCENE` renders alone), framed for `aspect`
        (image width / height: the CLI uses --size's) over the animation the scene plays."""
        path = Path(_path=_ext._Path.orbit(scene._scene, float(aspect), fps))
        path._fps = fps
        return path

    @property
    def file(self) -> Optional[str]:
        """The path file, or None for the default path and orbits."""
        return self._path.file or None

    @property
    def name(self) -> str:
        return self._path.name

    @property
    def duration(self) -> float:
        """Seconds."""
        return self._path.duration

    @property
    def fps(self) -> float:
        """Frames per second of the grid."""
        return self._path.fps

    @property
    def frame_count(self) -> int:
        """Frames in the grid (the CLI's frame count)."""
        return self._path.frame_count

    @property
    def closed(self) -> bool:
        return self._path.closed

    def frame_times(self) -> np.ndarray:
        """The time of every frame, k / fps (float64, (frame_count,))."""
        return np.arange(self.frame_count, dtype=np.float64) / self.fps

    def sample(self, times: Union[float, Iterable[float], np.ndarray]) -> dict[str, np.ndarray]:
        """The camera at each time (seconds, clamped into [0, duration]): a dict of float64 arrays,
        position (N, 3), forward (N, 3), up (N, 3), fov (N,) vertical degrees and c2w (N, 4, 4), the
        OpenGL camera-to-world matrix (columns right, up, back, position)."""
        t = np.ascontiguousarray(np.atleast_1d(np.asarray(times, dtype=np.float64)))
        if t.ndim != 1:
            raise InputError("flythrough: times: expected a number or a 1-D array of seconds")
        return self._path.sample(t)

    def __repr__(self) -> str:
        return f"flythrough.Path({self.name!r}, {self.frame_count} frames at {self.fps:g} fps)"


_CV_FROM_GL = np.diag([1.0, -1.0, -1.0, 1.0])


def _camera_from_pose(pose: Any, convention: str) -> tuple[list[float], list[float], list[float], np.ndarray]:
    c2w = np.asarray(pose, dtype=np.float64)
    if c2w.shape not in ((4, 4), (3, 4)) or not np.all(np.isfinite(c2w)):
        raise InputError("flythrough: pose: expected a finite 4x4 (or 3x4) camera-to-world matrix")
    if c2w.shape == (3, 4):
        c2w = np.vstack([c2w, [0.0, 0.0, 0.0, 1.0]])
    if convention == "opencv":
        gl = c2w @ _CV_FROM_GL  # the same camera with OpenGL's axes: y up, looking down -z
    elif convention == "opengl":
        gl = c2w
    else:
        raise InputError(f"flythrough: convention: expected \"opengl\" or \"opencv\", got {convention!r}")
    forward, up = -gl[:3, 2], gl[:3, 1]
    if np.linalg.norm(forward) == 0 or np.linalg.norm(np.cross(forward, up)) == 0:
        raise InputError("flythrough: pose: the rotation part is degenerate (no forward or up direction)")
    return list(gl[:3, 3]), list(forward), list(up), c2w


def _fov_from_k(K: Any, width: int, height: int) -> float:
    k = np.asarray(K, dtype=np.float64)
    if k.shape != (3, 3) or not np.all(np.isfinite(k)):
        raise InputError("flythrough: K: expected a finite 3x3 intrinsics matrix")
    fx, fy, cx, cy, skew = k[0, 0], k[1, 1], k[0, 2], k[1, 2], k[0, 1]
    # The renderer's projection is symmetric with square pixels: these are the K it can draw exactly.
    # 1e-6 relative: what float64 K arithmetic of a real calibration file keeps.
    tol = 1e-6
    if not (fy > 0) or abs(fx - fy) > tol * fy or abs(skew) > tol * fy or abs(cx - width / 2) > tol * width or \
            abs(cy - height / 2) > tol * height or np.any(np.abs(k[2] - [0, 0, 1]) > tol):
        raise InputError(f"flythrough: K: the renderer draws square pixels with the principal point at the "
                         f"image center: expected fx = fy > 0, no skew, cx = {width / 2:g}, cy = {height / 2:g}")
    return math.degrees(2 * math.atan(height / (2 * fy)))


def _intrinsics(fov_deg: float, width: int, height: int) -> np.ndarray:
    f = height / (2 * math.tan(math.radians(fov_deg) / 2))
    return np.array([[f, 0.0, width / 2], [0.0, f, height / 2], [0.0, 0.0, 1.0]])


def _c2w(position: Sequence[float], forward: Sequence[float], up: Sequence[float]) -> np.ndarray:
    f = np.asarray(forward, dtype=np.float64)
    f = f / np.linalg.norm(f)
    r = np.cross(f, up)
    r = r / np.linalg.norm(r)
    u = np.cross(r, f)
    m = np.eye(4)
    m[:3, 0], m[:3, 1], m[:3, 2], m[:3, 3] = r, u, -f, position
    return m


def _option_list(options: Mapping[str, Any]) -> list[str]:
    """Keyword options as the CLI's arguments: tone_map="aces" -> --tone-map aces; True/False for
    on/off options; width and height -> --size WxH."""
    args: list[str] = []
    for key, value in options.items():
        if value is None:
            continue
        flag = "--" + key.replace("_", "-")
        if isinstance(value, bool):
            if key in ("shadows", "point_shadows"):
                args += [flag, "on" if value else "off"]
            elif value:
                args.append(flag)
        elif isinstance(value, (list, tuple)):
            for v in value:
                args += [flag, str(v)]
        else:
            args += [flag, os.fspath(value) if isinstance(value, os.PathLike) else str(value)]
    return args


class Renderer:
    """Draws frames of a Scene into NumPy arrays, as `flythrough render` draws them (docs/python.md).

    Renderer(scene, width=1280, height=720, *, samples=4, background="auto", environment="studio",
             environment_rotation=0, environment_intensity=1, environment_sun_threshold=None,
             tone_map="neutral", exposure=1, shadows=True, point_shadows=True, backend="osmesa")

    Each keyword is the `flythrough render` option of the same name (underscores for dashes; shadows
    and point_shadows take True/False for on/off), checked by the CLI's own parser with its messages.
    environment: the CLI's default is the path file's "environment", else studio; a Renderer is made
    before any path, so here it is "studio" unless given. A Renderer owns its GL context (no global
    state): several may live in one process and draw on several threads at once; one Renderer draws
    one frame at a time. Rendering releases the GIL.

    The CLI's options, as `flythrough render --help` prints them:

    """

    def __init__(self, scene: Scene, width: int = 1280, height: int = 720, *, samples: int = 4,
                 background: str = "auto", environment: Optional[str] = "studio",
                 environment_rotation: Optional[float] = None, environment_intensity: Optional[float] = None,
                 environment_sun_threshold: Optional[float] = None, tone_map: str = "neutral",
                 exposure: Optional[float] = None, shadows: bool = True, point_shadows: bool = True,
                 backend: str = "osmesa") -> None:
        if not isinstance(scene, Scene):
            raise TypeError("Renderer(scene, ...): scene must be a flythrough.Scene")
        self._scene = scene
        options = {"size": f"{width}x{height}", "samples": samples, "background": background,
                   "environment": environment, "environment_rotation": environment_rotation,
                   "environment_intensity": environment_intensity,
                   "environment_sun_threshold": environment_sun_threshold, "tone_map": tone_map,
                   "exposure": exposure, "shadows": shadows, "point_shadows": point_shadows}
        self._r = _ext._Renderer(scene._scene, _option_list(options), backend)

    @property
    def width(self) -> int:
        return self._r.width

    @property
    def height(self) -> int:
        return self._r.height

    @property
    def samples(self) -> int:
        """MSAA samples per pixel the render target got."""
        return self._r.samples

    @property
    def device(self) -> str:
        """The GL renderer and backend, e.g. "llvmpipe (LLVM 15.0.6, 256 bits) via osmesa"."""
        return self._r.device

    def render(self, path: Optional[Path] = None, frame: Optional[int] = None, *, time: Optional[float] = None,
               pose: Any = None, fov: Optional[float] = None, K: Any = None, convention: str = "opengl",
               passes: Union[str, Sequence[str]] = ("color",)) -> dict[str, np.ndarray]:
        """One frame, as a dict of NumPy arrays.

        render(path, frame=k): frame k of the path's grid (time k / fps), camera and scene animation as
        `flythrough render` draws frame k. render(pose=c2w, fov=deg | K=3x3, time=t): any camera,
        c2w in `convention` ("opengl" default, or "opencv"), the scene posed at time t (default 0).
        passes: any of PASSES. The dict holds the passes asked for, plus "K" (3x3 intrinsics), "c2w"
        (4x4 in `convention`) and "fov" (vertical degrees) of the camera drawn.
        color: uint8 (H, W, 3), (H, W, 4) straight alpha with background="transparent": the PNG's
        bytes. linear: float32 (H, W, 4) premultiplied linear light before tone mapping (the EXR
        color's values before half-float rounding). depth: float32 (H, W) eye-space z in scene units,
        0 background (the EXR depth pass). normal: float32 (H, W, 3) world unit normal. mask: bool
        (H, W). id: uint16 (H, W) node index + 1.
        """
        wanted = (passes,) if isinstance(passes, str) else tuple(passes)
        unknown = [p for p in wanted if p not in PASSES]
        if unknown or not wanted:
            raise InputError(f"flythrough: passes: expected some of {', '.join(PASSES)}, got {', '.join(unknown)}")
        flags = ("color" in wanted, "linear" in wanted, any(p in wanted for p in ("depth", "normal", "mask", "id")))
        if path is not None:
            if pose is not None or fov is not None or K is not None or time is not None:
                raise InputError("flythrough: render: give a path and frame, or pose= with fov= or K=, not both")
            if frame is None:
                raise InputError("flythrough: render: render(path, frame=k) needs the frame number")
            out = self._r.render_path(path._path, int(frame), *flags)
            c2w = _c2w(out["position"], out["forward"], out["up"])
            if convention == "opencv":
                c2w = c2w @ _CV_FROM_GL
            elif convention != "opengl":
                raise InputError(f"flythrough: convention: expected \"opengl\" or \"opencv\", got {convention!r}")
        else:
            if pose is None or (fov is None) == (K is None):
                raise InputError("flythrough: render: give a path and frame, or pose= with one of fov= or K=")
            position, forward, up, c2w = _camera_from_pose(pose, convention)
            fov_deg = float(fov) if fov is not None else _fov_from_k(K, self.width, self.height)
            if not 0 < fov_deg < 180:
                raise InputError(f"flythrough: fov: must be in (0, 180) degrees, got {fov_deg:g}")
            out = self._r.render_camera(position, forward, up, fov_deg, float(time or 0.0), *flags)
        result = {p: out[p] for p in wanted}
        result["fov"] = out["fov"]
        result["K"] = _intrinsics(out["fov"], self.width, self.height)
        result["c2w"] = c2w
        return result

    def __repr__(self) -> str:
        return f"flythrough.Renderer({self._scene.name!r}, {self.width}x{self.height}, {self.samples}x MSAA)"


Renderer.__doc__ = (Renderer.__doc__ or "") + _ext._camera_options_help().replace("\n", "\n    ")


def render(scene: Optional[Scene] = None, path: Optional[Path] = None, output: FileName = None,
           **options: Any) -> None:
    """Exactly `flythrough render [SCENE] [PATH] -o OUTPUT [OPTIONS]`, in this process.

    Every keyword is the CLI option of that name (frames="0-99" -> --frames 0-99, format="exr",
    passes="color,depth", skip_existing=True -> --skip-existing, quiet=True). The scene's and path's
    own options (variant, animation, scene_index, fps) are passed on. Progress and messages go to
    stderr as the CLI's; a non-zero exit raises Error (InputError for exit 2, RenderError otherwise;
    KeyboardInterrupt for an interrupted render) with exit_code set.
    """
    if output is None:
        raise InputError("flythrough: render: output: give the output folder or video file")
    args = ["render"]
    extra: dict[str, Any] = {}
    if scene is not None:
        if scene.file:
            args.append(scene.file)
        extra.update(variant=scene._scene.variant or None, animation=scene._scene.animations or None,
                     scene=None if scene._scene.scene_index < 0 else scene._scene.scene_index,
                     allow_outside_links=scene._scene.allow_outside_links)
    if path is not None:
        if path.file:
            args.append(path.file)
        elif path._path.is_orbit and (scene is None or not scene.file):
            raise InputError("flythrough: render: an orbit needs its scene file (ft.render(scene, Path.orbit(scene)))")
        elif not path._path.is_orbit and scene is not None and scene.file:
            raise InputError("flythrough: render: the embedded default path renders with the default scene only")
        if path._fps is not None:
            extra["fps"] = path._fps
    args += ["-o", os.fspath(output)]
    args += _option_list({**extra, **options})
    code = _ext._run_cli(args)
    if code in (130, 143):
        raise KeyboardInterrupt(f"flythrough render stopped by a signal (exit {code})")
    if code != 0:
        kind = InputError if code == 2 else RenderError
        error = kind(f"flythrough: render exited {code} (its message is above, on stderr)")
        error.exit_code = code
        raise error
