"""Cameras from Python: OpenGL and OpenCV poses, intrinsics K, two threads at once, and memory over
many renders."""
import threading
import time

import numpy as np
import pytest

from conftest import HEIGHT, SOURCE, WIDTH

QUAD = str(SOURCE / "tests/data/gltf/quad.gltf")  # the square [-1, 1]^2 at z = 0, facing +z
CV_FROM_GL = np.diag([1.0, -1.0, -1.0, 1.0])


def look_at(eye, target, up=(0.0, 1.0, 0.0)):
    """OpenGL camera-to-world: columns right, up, back, position."""
    eye, target = np.asarray(eye, float), np.asarray(target, float)
    f = (target - eye) / np.linalg.norm(target - eye)
    r = np.cross(f, up)
    r /= np.linalg.norm(r)
    m = np.eye(4)
    m[:3, 0], m[:3, 1], m[:3, 2], m[:3, 3] = r, np.cross(r, f), -f, eye
    return m


@pytest.fixture(scope="module")
def quad_renderer(ft):
    return ft.Renderer(ft.Scene(QUAD), WIDTH, HEIGHT, environment="none", shadows=False)


def test_opencv_pose_is_the_matching_opengl_image(ft, default_renderer):
    c2w = ft.Path().sample(45 / 30)["c2w"][0]
    gl = default_renderer.render(pose=c2w, fov=50.0, passes=("color", "depth"))
    cv = default_renderer.render(pose=c2w @ CV_FROM_GL, fov=50.0, convention="opencv", passes=("color", "depth"))
    assert np.array_equal(gl["color"], cv["color"]) and np.array_equal(gl["depth"], cv["depth"])
    np.testing.assert_allclose(cv["c2w"], c2w @ CV_FROM_GL)
    assert gl["color"].std() > 0  # not an empty frame


def test_pose_of_a_path_frame_draws_that_frame(ft, default_renderer):
    path = ft.Path()
    by_frame = default_renderer.render(path, frame=45)
    by_pose = default_renderer.render(pose=by_frame["c2w"], K=by_frame["K"])
    # The same camera through c2w's re-orthonormalized axes: a rounding step apart at most (1 of 255 at
    # a few edge pixels), not a different view.
    diff = np.abs(by_frame["color"].astype(int) - by_pose["color"].astype(int))
    assert np.mean(diff > 1) < 0.001


def test_known_point_projects_with_k_onto_its_depth(ft, quad_renderer):
    eye = np.array([0.7, 0.4, 3.0])
    c2w = look_at(eye, [0.0, 0.0, 0.0]) @ CV_FROM_GL  # OpenCV: x right, y down, looking down +z
    K = np.array([[200.0, 0, WIDTH / 2], [0, 200.0, HEIGHT / 2], [0, 0, 1]])
    out = quad_renderer.render(pose=c2w, K=K, convention="opencv", passes=("depth", "mask"))
    np.testing.assert_allclose(out["K"], K)
    w2c = np.linalg.inv(c2w)
    for point, on_quad in (([0.3, -0.25, 0.0], True), ([-0.6, 0.7, 0.0], True), ([1.4, -0.25, 0.0], False)):
        cam = w2c @ np.array([*point, 1.0])
        u, v, z = *(K @ cam[:3])[:2] / cam[2], cam[2]
        x, y = int(np.floor(u)), int(np.floor(v))  # pixel (x, y) covers [x, x+1) x [y, y+1)
        assert 0 <= x < WIDTH and 0 <= y < HEIGHT
        assert bool(out["mask"][y, x]) == on_quad
        if on_quad:
            # The pass holds the depth at the pixel's center, up to half a pixel from the point: the
            # tolerance is the depth's change to the next pixels (the plane is tilted) plus float rounding.
            window = out["depth"][y - 1:y + 2, x - 1:x + 2]
            slack = float(window.max() - window.min()) + 1e-5 * z
            assert abs(out["depth"][y, x] - z) <= slack, (point, out["depth"][y, x], z)


def test_fov_and_k_agree(ft, quad_renderer):
    c2w = look_at([0.0, 0.0, 3.0], [0.0, 0.0, 0.0])
    by_fov = quad_renderer.render(pose=c2w, fov=40.0, passes="depth")
    by_k = quad_renderer.render(pose=c2w, K=by_fov["K"], passes="depth")
    assert np.array_equal(by_fov["depth"], by_k["depth"])
    with pytest.raises(ft.InputError, match="principal point"):
        quad_renderer.render(pose=c2w, K=[[200, 0, 10], [0, 200, 90], [0, 0, 1]])


def test_two_threads_render_at_once(ft):
    path = ft.Path()
    frames = [0, 100, 200, 300]
    renderers = [ft.Renderer(ft.Scene(), WIDTH, HEIGHT) for _ in range(2)]
    alone = [renderers[0].render(path, frame=k)["color"] for k in frames]
    results, spans = [[None] * len(frames) for _ in range(2)], [None, None]

    def work(i):
        start = time.monotonic()
        for j, k in enumerate(frames):
            results[i][j] = renderers[i].render(path, frame=k)["color"]
        spans[i] = (start, time.monotonic())

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for i in range(2):
        for j in range(len(frames)):
            assert np.array_equal(results[i][j], alone[j])
    (a0, a1), (b0, b1) = spans
    assert a0 < b1 and b0 < a1  # the two threads' renders overlapped in time


def rss_bytes():
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) * 1024
    raise AssertionError("no VmRSS")


def test_200_renders_grow_the_process_less_than_20_mb(ft, default_renderer):
    path = ft.Path()
    for k in range(20):  # warm up: shader variants, the geometry target, allocator pools
        default_renderer.render(path, frame=k, passes=("color", "depth", "mask"))
    before = rss_bytes()
    for k in range(200):
        out = default_renderer.render(path, frame=(7 * k) % path.frame_count, passes=("color", "depth", "mask"))
        assert out["color"].shape == (HEIGHT, WIDTH, 3)
    grown = rss_bytes() - before
    print(f"200 renders grew RSS by {grown / 1e6:.1f} MB")
    assert grown < 20e6
