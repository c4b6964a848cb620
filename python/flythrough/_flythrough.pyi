from collections.abc import Sequence
from typing import Annotated

from numpy.typing import ArrayLike

from flythrough import (
    Error as Error,
    InputError as InputError,
    MissingFileError as MissingFileError,
    RenderError as RenderError
)


class _Path:
    def __init__(self, file: str | None, fps: float | None) -> None: ...

    @staticmethod
    def orbit(scene: _Scene, aspect: float, fps: float | None) -> _Path: ...

    @property
    def file(self) -> str: ...

    @property
    def name(self) -> str: ...

    @property
    def fps(self) -> float: ...

    @property
    def frame_count(self) -> int: ...

    @property
    def is_orbit(self) -> bool: ...

    @property
    def duration(self) -> float: ...

    @property
    def closed(self) -> bool: ...

    def sample(self, times: Annotated[ArrayLike, dict(dtype='float64', shape=(None), order='C', device='cpu', writable=False)]) -> dict: ...

class _Renderer:
    def __init__(self, scene: _Scene, options: Sequence[str], backend: str) -> None: ...

    @property
    def width(self) -> int: ...

    @property
    def height(self) -> int: ...

    @property
    def samples(self) -> int: ...

    @property
    def transparent(self) -> bool: ...

    @property
    def device(self) -> str: ...

    def render_path(self, path: _Path, frame: int, color: bool, linear: bool, geometry: bool) -> dict: ...

    def render_camera(self, position: Sequence[float], forward: Sequence[float], up: Sequence[float], fov: float, time: float, color: bool, linear: bool, geometry: bool) -> dict: ...

class _Scene:
    def __init__(self, file: str | None, variant: str | None, animations: Sequence[str], scene_index: int, allow_outside_links: bool, quiet: bool) -> None: ...

    @property
    def file(self) -> str: ...

    @property
    def name(self) -> str: ...

    @property
    def variant(self) -> str: ...

    @property
    def animations(self) -> list[str]: ...

    @property
    def scene_index(self) -> int: ...

    @property
    def allow_outside_links(self) -> bool: ...

    @property
    def animation_names(self) -> list[str]: ...

    @property
    def bounds(self) -> list[list[float]]: ...

def _camera_options_help() -> str: ...

def _run_cli(args: Sequence[str]) -> int:
    """
    Runs the flythrough command line in this process (GIL released); returns its exit code.
    """
