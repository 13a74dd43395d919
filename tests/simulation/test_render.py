"""Headless rendering: frames, recompiled models, MP4 output. Skipped only without a backend."""

from __future__ import annotations

import threading
from pathlib import Path

import pyrevolve  # noqa: F401  (picks the headless MUJOCO_GL before mujoco is imported)

# isort: split
import mujoco
import numpy as np
import pytest

from pyrevolve.errors import RenderingUnavailable
from pyrevolve.simulation import render as render_mod
from pyrevolve.simulation import viewer as viewer_mod
from pyrevolve.simulation.render import (
    FrameRenderer,
    FrameSizeError,
    VideoRecorder,
    ensure_offscreen_size,
    rendering_backend,
    require_rendering,
    save_png,
)


@pytest.fixture(scope="module")
def need_rendering():
    try:
        require_rendering()
    except RenderingUnavailable as exc:
        pytest.skip(str(exc))


def _scene_spec() -> mujoco.MjSpec:
    spec = mujoco.MjSpec()
    spec.worldbody.add_light(pos=[0, 0, 3], dir=[0, 0, -1], diffuse=[0.8, 0.8, 0.8])
    spec.worldbody.add_geom(
        name="floor", type=mujoco.mjtGeom.mjGEOM_PLANE, size=[5, 5, 0.1], rgba=[0.3, 0.3, 0.3, 1]
    )
    box = spec.worldbody.add_body(name="box", pos=[0, 0, 0.2])
    box.add_freejoint()
    box.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, size=[0.2, 0.2, 0.2], rgba=[1, 0, 0, 1])
    return spec


def _compiled(spec: mujoco.MjSpec):
    model = spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    return model, data


def _is_red(pixels: np.ndarray) -> np.ndarray:
    p = pixels.astype(int)
    return (p[..., 0] > 80) & (p[..., 0] > 2 * p[..., 1]) & (p[..., 0] > 2 * p[..., 2])


@pytest.mark.usefixtures("need_rendering")
def test_backend_reported():
    assert rendering_backend() in {"egl", "osmesa", "glfw", "glx", "cgl", "wgl"}


@pytest.mark.usefixtures("need_rendering")
def test_frame_not_black_and_box_red_in_middle():
    model, data = _compiled(_scene_spec())
    with FrameRenderer(160, 120) as renderer:
        image = renderer.render(model, data)
    assert image.shape == (120, 160, 3) and image.dtype == np.uint8
    assert image.mean() > 10  # lit scene, not a black frame
    middle = image[40:80, 55:105]
    assert _is_red(middle).mean() > 0.5
    assert _is_red(image).mean() < 0.6  # the floor is visible around it


@pytest.mark.usefixtures("need_rendering")
def test_render_after_recompile_with_new_body():
    spec = _scene_spec()
    model, data = _compiled(spec)
    with FrameRenderer(96, 72, shadows=False, reflections=False) as renderer:
        first = renderer.render(model, data)
        ball = spec.worldbody.add_body(name="ball", pos=[1.0, 1.0, 0.3])
        ball.add_geom(type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[0.3], rgba=[0, 0, 1, 1])
        new_model, new_data = _compiled(spec)
        assert new_model is not model
        second = renderer.render(new_model, new_data)
        assert second.shape == first.shape and second.mean() > 10
        p = second.astype(int)
        blue = (p[..., 2] > 80) & (p[..., 2] > 2 * p[..., 0])
        assert blue.any()  # the inserted ball is in the overview
        again = renderer.render(model, data)  # and back to the old model object
        assert again.shape == first.shape


@pytest.mark.usefixtures("need_rendering")
def test_named_camera_and_errors():
    spec = _scene_spec()
    spec.worldbody.add_camera(name="top", pos=[0, 0, 1.2])  # looks down -z
    model, data = _compiled(spec)
    with FrameRenderer(64, 48) as renderer:
        top = renderer.render(model, data, camera="top")
        assert _is_red(top[16:32, 24:40]).mean() > 0.5
        assert renderer.render(model, data, camera=0).shape == (48, 64, 3)
        assert renderer.render(model, data, camera=-1).shape == (48, 64, 3)
        free = mujoco.MjvCamera()
        mujoco.mjv_defaultFreeCamera(model, free)
        assert renderer.render(model, data, camera=free).shape == (48, 64, 3)
        with pytest.raises(ValueError, match=r"no camera named 'side'.*'top'"):
            renderer.render(model, data, camera="side")
        with pytest.raises(ValueError, match="out of range"):
            renderer.render(model, data, camera=5)


@pytest.mark.usefixtures("need_rendering")
def test_frame_larger_than_offscreen_buffer():
    spec = _scene_spec()
    model, data = _compiled(spec)
    with FrameRenderer(800, 600) as renderer:
        with pytest.raises(FrameSizeError, match=r"offwidth = 800.*offheight = 600"):
            renderer.render(model, data)
        ensure_offscreen_size(spec, 800, 600)
        big_model, big_data = _compiled(spec)
        assert renderer.render(big_model, big_data).shape == (600, 800, 3)


@pytest.mark.usefixtures("need_rendering")
def test_shadow_flag_changes_image():
    model, data = _compiled(_scene_spec())
    with FrameRenderer(96, 72, shadows=True) as lit, FrameRenderer(96, 72, shadows=False) as flat:
        assert not np.array_equal(lit.render(model, data), flat.render(model, data))


@pytest.mark.usefixtures("need_rendering")
def test_other_thread_refused_and_close_idempotent():
    model, data = _compiled(_scene_spec())
    renderer = FrameRenderer(32, 24)
    renderer.render(model, data)
    errors: list[BaseException] = []

    def use() -> None:
        try:
            renderer.render(model, data)
        except BaseException as exc:
            errors.append(exc)

    worker = threading.Thread(target=use, name="worker")
    worker.start()
    worker.join()
    assert len(errors) == 1 and isinstance(errors[0], RuntimeError)
    assert "thread" in str(errors[0]) and "worker" in str(errors[0])
    renderer.close()
    renderer.close()
    assert renderer.closed
    with pytest.raises(RuntimeError, match="closed"):
        renderer.render(model, data)


@pytest.mark.usefixtures("need_rendering")
def test_renderer_created_in_worker_thread():
    model, data = _compiled(_scene_spec())
    result: list[object] = []

    def work() -> None:
        with FrameRenderer(32, 24) as renderer:
            result.append(renderer.render(model, data).mean())
        orphan = FrameRenderer(16, 16)  # left open: dropped quietly from the main thread later
        orphan.render(model, data)
        result.append(orphan)

    worker = threading.Thread(target=work)
    worker.start()
    worker.join()
    assert result[0] > 10
    orphan = result.pop()
    assert isinstance(orphan, FrameRenderer)
    orphan._close_at_exit()  # what __del__/atexit do on a foreign thread: no exception
    assert orphan.closed


@pytest.mark.usefixtures("need_rendering")
def test_video_30_frames_read_back(tmp_path: Path):
    iio = pytest.importorskip("imageio.v2")
    model, data = _compiled(_scene_spec())
    path = tmp_path / "clip.mp4"
    with VideoRecorder(path, fps=30, width=161, height=121) as video:
        assert (video.width, video.height) == (160, 120)  # rounded down to even
        for _ in range(30):
            mujoco.mj_step(model, data)
            video.add_frame(model, data)
        assert video.frames_written == 30
    assert path.stat().st_size > 0
    reader = iio.get_reader(str(path), format="FFMPEG")
    try:
        frames = [frame for frame in reader]
        meta = reader.get_meta_data()
    finally:
        reader.close()
    assert len(frames) == 30
    assert frames[0].shape == (120, 160, 3)
    assert meta["fps"] == pytest.approx(30)
    assert frames[0].mean() > 10


@pytest.mark.usefixtures("need_rendering")
def test_video_errors(tmp_path: Path):
    with pytest.raises(FileNotFoundError):
        VideoRecorder(tmp_path / "missing" / "x.mp4")
    model, data = _compiled(_scene_spec())
    video = VideoRecorder(tmp_path / "y.mp4", width=32, height=24)
    with pytest.raises(ValueError, match="frame shape"):
        video.add_image(np.zeros((10, 10, 3), np.uint8))
    video.add_frame(model, data)
    video.close()
    video.close()
    with pytest.raises(RuntimeError, match="closed"):
        video.add_frame(model, data)


@pytest.mark.usefixtures("need_rendering")
def test_save_png(tmp_path: Path):
    iio = pytest.importorskip("imageio.v3")
    model, data = _compiled(_scene_spec())
    with FrameRenderer(40, 30) as renderer:
        image = renderer.render(model, data)
    path = tmp_path / "frame.png"
    save_png(path, image)
    assert np.array_equal(iio.imread(path), image)
    with pytest.raises(ValueError):
        save_png(path, image.astype(np.float32))


def test_unavailable_message_is_actionable(monkeypatch: pytest.MonkeyPatch):
    monkeypatch.setattr(render_mod, "_probe_done", True)
    monkeypatch.setattr(render_mod, "_probe_error", "headless rendering is unavailable (x)")
    with pytest.raises(RenderingUnavailable, match="unavailable"):
        FrameRenderer(8, 8)
    monkeypatch.setattr(render_mod, "rendering_backend", lambda: "glfw")
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)

    def broken_renderer(*args, **kwargs):
        raise mujoco.FatalError("an OpenGL platform library has not been loaded")

    monkeypatch.setattr(render_mod.mujoco, "Renderer", broken_renderer)
    monkeypatch.setattr(render_mod._gl, "choose_backend", lambda: None)  # no EGL/OSMesa libs
    message = render_mod._probe()
    assert message is not None and "\n" not in message
    assert "libegl1 libopengl0 libgl1-mesa-dri" in message and "libosmesa6" in message
    assert "MUJOCO_GL=osmesa" in message and "no display" in message
    monkeypatch.setattr(render_mod._gl, "choose_backend", lambda: "egl")  # libs there, too late
    message = render_mod._probe()
    assert message is not None and "import pyrevolve first" in message


# --------------------------------------------------------------------------- live viewer


@pytest.fixture
def no_launch(monkeypatch: pytest.MonkeyPatch):
    """launch_passive without a display would end the test process: make any call fail."""
    import mujoco.viewer

    def refuse(*args, **kwargs):
        raise AssertionError("launch_passive must not be called here")

    monkeypatch.setattr(mujoco.viewer, "launch_passive", refuse)


@pytest.mark.usefixtures("no_launch")
def test_viewer_without_display(monkeypatch: pytest.MonkeyPatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    monkeypatch.setattr(viewer_mod.sys, "platform", "linux")
    assert viewer_mod.display_available() is False
    model, data = _compiled(_scene_spec())
    with pytest.raises(RenderingUnavailable, match=r"no display: .*DISPLAY.*--video out\.mp4"):
        viewer_mod.LiveViewer(model, data)


@pytest.mark.usefixtures("no_launch")
def test_viewer_with_unusable_display(monkeypatch: pytest.MonkeyPatch):
    monkeypatch.setenv("DISPLAY", ":4321")  # no X server there
    monkeypatch.setattr(viewer_mod.sys, "platform", "linux")
    assert viewer_mod.display_available() is True
    monkeypatch.setattr(viewer_mod, "_glfw_error", lambda: "GLFW could not open display ':4321'")
    model, data = _compiled(_scene_spec())
    with pytest.raises(RenderingUnavailable, match=r"':4321'.*--video"):
        viewer_mod.LiveViewer(model, data)


def test_viewer_relaunches_for_new_model_objects(monkeypatch: pytest.MonkeyPatch):
    """The sync/relaunch logic, against a stand-in for launch_passive (no window opens)."""
    import mujoco.viewer

    launched: list[FakeHandle] = []

    class FakeHandle:
        def __init__(self, model, data):
            self.model, self.data, self.syncs, self.running = model, data, 0, True

        def sync(self):
            self.syncs += 1

        def is_running(self):
            return self.running

        def close(self):
            self.running = False

    def fake_launch(model, data, **kwargs):
        launched.append(FakeHandle(model, data))
        return launched[-1]

    monkeypatch.setattr(mujoco.viewer, "launch_passive", fake_launch)
    monkeypatch.setattr(viewer_mod, "display_available", lambda: True)
    monkeypatch.setattr(viewer_mod, "_glfw_error", lambda: None)
    spec = _scene_spec()
    model, data = _compiled(spec)
    with viewer_mod.LiveViewer(model, data) as live:
        live.sync(model, data)
        live.sync(model, data)
        assert len(launched) == 1 and launched[0].syncs == 2
        new_model, new_data = _compiled(spec)  # a recompile: new objects
        live.sync(new_model, new_data)
        assert len(launched) == 2 and not launched[0].running
        assert launched[1].model is new_model and live.is_running()
        launched[1].running = False  # the user closed the window
        assert not live.is_running()
        live.sync(model, data)  # no relaunch once closed
        assert len(launched) == 2
    assert not live.is_running()
    live.close()
