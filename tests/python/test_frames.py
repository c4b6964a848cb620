"""The Python frame of a path is the CLI's: color byte for byte with its PNG, depth exactly its EXR
depth pass; and errors carry the CLI's message."""
import numpy as np
import pytest

from conftest import HEIGHT, SOURCE, WIDTH, run_cli
from imagefiles import read_exr, read_png

FRAMES = (0, 45, 300)  # start, a turn, the middle of the default 30 s path


@pytest.fixture(scope="module")
def cli_frames(tmp_path_factory):
    out = tmp_path_factory.mktemp("cli")
    size = f"{WIDTH}x{HEIGHT}"
    spec = ",".join(map(str, FRAMES))
    png = run_cli("render", "-o", str(out / "png"), "--frames", spec, "--size", size, "--quiet", "--no-check")
    assert png.returncode == 0, png.stderr
    exr = run_cli("render", "-o", str(out / "exr"), "--frames", spec, "--size", size, "--quiet", "--no-check",
                  "--format", "exr", "--passes", "color,depth,normal,mask,id")
    assert exr.returncode == 0, exr.stderr
    return out


@pytest.mark.parametrize("frame", FRAMES)
def test_color_is_the_cli_png(ft, default_renderer, cli_frames, frame):
    out = default_renderer.render(ft.Path(), frame=frame)
    expected = read_png(cli_frames / "png" / f"frame_{frame:05d}.png")
    assert out["color"].dtype == np.uint8 and out["color"].shape == (HEIGHT, WIDTH, 3)
    assert np.array_equal(out["color"], expected)


@pytest.mark.parametrize("frame", FRAMES)
def test_geometry_passes_are_the_cli_exr_and_png(ft, default_renderer, cli_frames, frame):
    out = default_renderer.render(ft.Path(), frame=frame, passes=("depth", "normal", "mask", "id"))
    name = f"frame_{frame:05d}"
    depth = read_exr(cli_frames / "exr" / f"{name}.depth.exr")["Z"]
    assert out["depth"].dtype == np.float32 and out["depth"].shape == (HEIGHT, WIDTH)
    assert np.array_equal(out["depth"], depth)  # exact: the same floats
    normal = read_exr(cli_frames / "exr" / f"{name}.normal.exr")
    assert np.array_equal(out["normal"], np.stack([normal["R"], normal["G"], normal["B"]], axis=-1))
    assert np.array_equal(out["mask"], read_png(cli_frames / "exr" / f"{name}.mask.png") == 255)
    assert out["id"].dtype == np.uint16
    assert out["mask"].any() and (out["depth"][~out["mask"]] == 0).all()


def test_linear_is_the_cli_exr_color(ft, default_renderer, cli_frames):
    out = default_renderer.render(ft.Path(), frame=45, passes=("linear",))
    exr = read_exr(cli_frames / "exr" / "frame_00045.exr")  # RGBA half float
    rgba = np.stack([exr[c] for c in "RGBA"], axis=-1)
    assert out["linear"].dtype == np.float32 and out["linear"].shape == (HEIGHT, WIDTH, 4)
    assert np.array_equal(out["linear"].astype(np.float16), rgba)


def test_arrays_are_not_copies(ft, default_renderer):
    out = default_renderer.render(ft.Path(), frame=0, passes=("color", "depth"))
    for name in ("color", "depth"):
        assert not out[name].flags.owndata and out[name].base is not None  # a view of the C++ buffer


def test_path_grid_matches_cli(ft):
    path = ft.Path()
    assert path.fps == 30 and path.duration == 30
    sample = run_cli("sample", str(SOURCE / "scenes/default.path.json"), "--steps", "2")
    assert sample.returncode == 0, sample.stderr
    assert path.frame_count == 901 and len(path.frame_times()) == 901
    cams = path.sample([0.0, 1.5])
    assert cams["c2w"].shape == (2, 4, 4) and cams["position"].shape == (2, 3) and cams["fov"].shape == (2,)
    np.testing.assert_allclose(cams["c2w"][:, :3, 3], cams["position"])
    np.testing.assert_allclose(-cams["c2w"][:, :3, 2], cams["forward"] / np.linalg.norm(cams["forward"], axis=1,
                                                                                        keepdims=True))


def test_bad_scene_file_raises_the_cli_message(ft, tmp_path):
    bad = tmp_path / "broken.glb"
    bad.write_bytes(b"glTF\x02\x00\x00\x00\x10\x00\x00\x00garbage!")
    cli = run_cli("render", str(bad), "-o", str(tmp_path / "out"), "--quiet")
    assert cli.returncode == 2
    with pytest.raises(ft.InputError) as error:
        ft.Scene(str(bad))
    assert str(error.value) == cli.stderr.strip().splitlines()[-1]
    assert isinstance(error.value, ValueError) and error.value.exit_code == 2


def test_missing_files_raise_file_not_found_with_the_cli_message(ft, tmp_path):
    missing = str(tmp_path / "nowhere.glb")
    cli = run_cli("render", missing, "-o", str(tmp_path / "out"), "--quiet")
    assert cli.returncode == 2
    with pytest.raises(FileNotFoundError) as error:
        ft.Scene(missing)
    assert isinstance(error.value, ft.Error)
    assert str(error.value) == cli.stderr.strip().splitlines()[-1]
    with pytest.raises(ft.MissingFileError):
        ft.Path(str(tmp_path / "nowhere.json"))


def test_bad_path_file_raises_the_cli_message(ft, tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('{"version": 1, "duration": -3, "keys": []}')
    cli = run_cli("render", str(bad), "-o", str(tmp_path / "out"), "--quiet")
    assert cli.returncode == 2
    with pytest.raises(ft.InputError) as error:
        ft.Path(str(bad))
    assert str(error.value) == cli.stderr.strip().splitlines()[-1]


def test_bad_option_raises_the_cli_message(ft, tmp_path):
    cli = run_cli("render", "-o", str(tmp_path / "out"), "--tone-map", "sepia", "--quiet")
    assert cli.returncode == 2
    with pytest.raises(ft.InputError) as error:
        ft.Renderer(ft.Scene(), tone_map="sepia")
    assert str(error.value) == cli.stderr.strip().splitlines()[-1]
    cli = run_cli("render", "-o", str(tmp_path / "out"), "--samples", "99", "--quiet")
    with pytest.raises(ft.InputError) as error:
        ft.Renderer(ft.Scene(), samples=99)
    assert str(error.value) == cli.stderr.strip().splitlines()[-1]


def test_frame_outside_the_grid_raises(ft, default_renderer):
    with pytest.raises(ft.InputError, match="is not a frame of this path") as error:
        default_renderer.render(ft.Path(), frame=901)
    assert not isinstance(error.value, FileNotFoundError)
    assert str(error.value) == "flythrough: <embedded>/default.path.json: frame: 901 is not a frame of this path " \
                               "(0..900 at 30 fps)"


def test_ft_render_is_flythrough_render(ft, default_renderer, cli_frames, tmp_path):
    ft.render(ft.Scene(), ft.Path(), tmp_path / "out", frames="45", size=f"{WIDTH}x{HEIGHT}", quiet=True,
              no_check=True)
    ours = read_png(tmp_path / "out" / "frame_00045.png")
    assert np.array_equal(ours, read_png(cli_frames / "png" / "frame_00045.png"))
    assert (tmp_path / "out" / "cameras.json").exists()
    with pytest.raises(ft.InputError) as error:
        ft.render(ft.Scene(), ft.Path(), tmp_path / "out2", size="0x0", quiet=True, no_check=True)
    assert error.value.exit_code == 2
