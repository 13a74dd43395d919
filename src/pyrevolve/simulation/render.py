"""Headless rendering of MuJoCo scenes to images and MP4 video, on top of ``mujoco.Renderer``.

Facts this module is built on (MuJoCo's Python documentation, "Rendering"):

- the OpenGL backend is fixed when ``mujoco`` is imported (``MUJOCO_GL``; ``pyrevolve._gl``
  picks EGL or OSMesa when there is no display);
- a ``mujoco.Renderer`` is bound to the thread that created it (EGL answers EGL_BAD_ACCESS
  elsewhere, OSMesa may segfault), so every class here refuses use from another thread;
- frames can be no larger than the model's offscreen buffer (``model.vis.global_.offwidth`` /
  ``offheight``, 640x480 by default): set ``spec.visual.global_.offwidth/offheight`` before
  compiling (``ensure_offscreen_size``) to render larger frames;
- shadows dominate the cost on a software renderer (Mesa llvmpipe), so video defaults to none.
"""

from __future__ import annotations

import abc
import atexit
import contextlib
import math
import os
import platform
import threading
import weakref
from pathlib import Path
from types import TracebackType
from typing import Any, TypeVar

import mujoco
import numpy as np

from .. import _gl
from ..errors import RenderingUnavailable, RevolveError

__all__ = [
    "FrameRenderer",
    "FrameSizeError",
    "VideoRecorder",
    "ensure_offscreen_size",
    "rendering_backend",
    "require_rendering",
    "save_png",
]

Camera = str | int | mujoco.MjvCamera | None

_INSTALL_HINT = (
    "install EGL (apt-get install libegl1 libopengl0 libgl1-mesa-dri; MUJOCO_GL=egl) "
    "or OSMesa (apt-get install libosmesa6; MUJOCO_GL=osmesa)"
)
_OFF_VALUES = ("disable", "disabled", "off", "false", "0")
_DEFAULT_VALUES = ("", "enable", "enabled", "on", "true", "1")

_probe_lock = threading.Lock()
_probe_done = False
_probe_error: str | None = None


_Self = TypeVar("_Self", bound="ClosesOnExit")


class ClosesOnExit(abc.ABC):
    """``with obj:`` closes ``obj`` on exit (renderers, recorders, viewers)."""

    @abc.abstractmethod
    def close(self) -> None:
        """Release what the object holds."""

    def __enter__(self: _Self) -> _Self:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self.close()


class _ClosedWhenCollected(ClosesOnExit):
    """Also closed when garbage-collected, through ``_close_at_exit``, which must be safe
    during interpreter teardown (the GL context may belong to another thread)."""

    @abc.abstractmethod
    def _close_at_exit(self) -> None:
        """Close, if not closed yet, without failing at teardown."""

    def __del__(self) -> None:
        try:  # noqa: SIM105  (no module lookups in __del__: it may run during teardown)
            self._close_at_exit()
        except Exception:
            pass


class FrameSizeError(RevolveError, ValueError):
    """A frame larger than the model's offscreen buffer was requested."""


def rendering_backend() -> str:
    """The OpenGL backend MuJoCo renders with: ``egl``, ``osmesa``, ``glfw``, ``cgl``, ...

    This is ``MUJOCO_GL`` as MuJoCo read it at import (changing the variable later has no
    effect); ``disabled`` when rendering was switched off.
    """
    value: Any = None
    try:
        from mujoco.rendering.classic import gl_context

        value = getattr(gl_context, "_MUJOCO_GL", None)
    except ImportError:
        pass
    if not isinstance(value, str):
        value = os.environ.get("MUJOCO_GL", "")
    value = value.lower().strip()
    if value in _OFF_VALUES:
        return "disabled"
    if value in _DEFAULT_VALUES:
        return "cgl" if platform.system() == "Darwin" else "glfw"
    return value


def require_rendering() -> None:
    """Raise RenderingUnavailable unless a tiny offscreen frame can be rendered here.

    The first call creates (and frees) an 8x8 Renderer; its outcome is cached.
    """
    global _probe_done, _probe_error
    with _probe_lock:
        if not _probe_done:
            _probe_error = _probe()
            _probe_done = True
    if _probe_error is not None:
        raise RenderingUnavailable(_probe_error)


def _probe() -> str | None:
    backend = rendering_backend()
    if backend == "disabled":
        return f"headless rendering is disabled (MUJOCO_GL={os.environ.get('MUJOCO_GL')})"
    try:
        model = mujoco.MjModel.from_xml_string("<mujoco/>")
        data = mujoco.MjData(model)
        with mujoco.Renderer(model, 8, 8) as renderer:
            renderer.update_scene(data)
            renderer.render()
    except Exception as exc:  # FatalError, ImportError, EGLError, AttributeError, ...
        detail = (str(exc).strip().splitlines() or [type(exc).__name__])[0][:200]
        no_display = backend == "glfw" and not (
            os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")
        )
        if no_display and _gl.choose_backend() is not None:
            cause = (
                f"mujoco was imported before pyrevolve could select MUJOCO_GL="
                f"{_gl.choose_backend()}; set MUJOCO_GL in the environment or import pyrevolve "
                "first"
            )
        elif no_display:
            cause = "no display for GLFW and no EGL/OSMesa libraries found"
        else:
            cause = detail
        return f"headless rendering is unavailable (MUJOCO_GL={backend}: {cause}); {_INSTALL_HINT}"
    return None


def ensure_offscreen_size(spec: mujoco.MjSpec, width: int, height: int) -> None:
    """Grow ``spec``'s offscreen buffer to at least ``width`` x ``height`` (before compiling)."""
    g = spec.visual.global_
    g.offwidth = max(int(g.offwidth), int(width))
    g.offheight = max(int(g.offheight), int(height))


# Renderers and recorders still open, closed on the main thread before interpreter teardown.
_open: weakref.WeakSet[Any] = weakref.WeakSet()


@atexit.register
def _close_all_at_exit() -> None:
    for obj in list(_open):
        with contextlib.suppress(Exception):
            obj._close_at_exit()


def _abandon(renderer: mujoco.Renderer) -> None:
    """Drop a Renderer that cannot be freed from this thread, without its __del__ raising.

    Its GL objects leak (they die with the process); freeing them from a foreign thread fails.
    """
    renderer.close = lambda: None  # type: ignore[method-assign]


class FrameRenderer(_ClosedWhenCollected):
    """Renders RGB frames of any MjModel/MjData pair, headless.

    One underlying ``mujoco.Renderer`` is kept and rebuilt when a different ``MjModel`` object
    is passed (recompiling a spec gives a new one). Use it from the thread that created it.
    """

    def __init__(
        self,
        width: int = 640,
        height: int = 480,
        *,
        shadows: bool = True,
        reflections: bool = True,
    ) -> None:
        if int(width) < 1 or int(height) < 1:
            raise ValueError(f"frame size must be positive, got {width}x{height}")
        require_rendering()
        self._width = int(width)
        self._height = int(height)
        self.shadows = bool(shadows)
        self.reflections = bool(reflections)
        self._thread_id = threading.get_ident()
        self._thread_name = threading.current_thread().name
        self._renderer: mujoco.Renderer | None = None
        self._model: mujoco.MjModel | None = None
        self._closed = False
        _open.add(self)

    @property
    def width(self) -> int:
        """Frame width in pixels."""
        return self._width

    @property
    def height(self) -> int:
        """Frame height in pixels."""
        return self._height

    @property
    def closed(self) -> bool:
        """Whether ``close()`` was called."""
        return self._closed

    def render(
        self, model: mujoco.MjModel, data: mujoco.MjData, camera: Camera = None
    ) -> np.ndarray:
        """Render ``data`` as an (H, W, 3) uint8 image.

        ``camera``: None for an overview of every non-plane geom (azimuth 135°, elevation -25°),
        a camera name or id from the model (-1: MuJoCo's default free camera), or an MjvCamera.
        Call ``mj_forward`` after ``mj_resetData``, or the frame shows stale kinematics.
        """
        self._check_usable()
        renderer = self._renderer_for(model)
        renderer.update_scene(data, camera=_resolve_camera(model, data, camera))
        flags = renderer.scene.flags
        flags[mujoco.mjtRndFlag.mjRND_SHADOW] = self.shadows
        flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = self.reflections
        return renderer.render()

    def close(self) -> None:
        """Free the OpenGL context (on the creating thread). Calling it again does nothing."""
        if self._closed:
            return
        self._check_thread()
        self._closed = True
        renderer, self._renderer, self._model = self._renderer, None, None
        _open.discard(self)
        if renderer is not None:
            renderer.close()

    # ------------------------------------------------------------------ internals

    def _close_at_exit(self) -> None:
        if getattr(self, "_closed", True):
            return
        if threading.get_ident() == self._thread_id:
            self.close()
            return
        self._closed = True
        renderer, self._renderer, self._model = self._renderer, None, None
        if renderer is not None:
            _abandon(renderer)

    def _check_thread(self) -> None:
        if threading.get_ident() != self._thread_id:
            raise RuntimeError(
                f"this FrameRenderer belongs to thread {self._thread_name!r} and cannot be used "
                f"from thread {threading.current_thread().name!r}: its OpenGL context is bound "
                "to the thread that created it; create one renderer per thread"
            )

    def _check_usable(self) -> None:
        self._check_thread()
        if self._closed:
            raise RuntimeError("this FrameRenderer is closed")

    def _renderer_for(self, model: mujoco.MjModel) -> mujoco.Renderer:
        if self._renderer is not None and model is self._model:
            return self._renderer
        buffer_w, buffer_h = int(model.vis.global_.offwidth), int(model.vis.global_.offheight)
        if self._width > buffer_w or self._height > buffer_h:
            raise FrameSizeError(
                f"a {self._width}x{self._height} frame does not fit the model's offscreen "
                f"buffer ({buffer_w}x{buffer_h}): render smaller frames or set "
                f"spec.visual.global_.offwidth = {self._width} and "
                f"spec.visual.global_.offheight = {self._height} before compiling"
            )
        if self._renderer is not None:
            old, self._renderer, self._model = self._renderer, None, None
            old.close()
        try:
            self._renderer = mujoco.Renderer(model, height=self._height, width=self._width)
        except Exception as exc:
            detail = (str(exc).strip().splitlines() or [type(exc).__name__])[0][:200]
            raise RenderingUnavailable(
                f"could not create a renderer (MUJOCO_GL={rendering_backend()}: {detail})"
            ) from exc
        self._model = model
        return self._renderer


def _resolve_camera(model: mujoco.MjModel, data: mujoco.MjData, camera: Camera):
    if camera is None:
        return _overview_camera(model, data)
    if isinstance(camera, mujoco.MjvCamera):
        return camera
    if isinstance(camera, str):
        cam_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, camera)
        if cam_id < 0:
            names = [model.camera(i).name for i in range(model.ncam)]
            listed = ", ".join(repr(n) for n in names if n) or "none"
            raise ValueError(f"no camera named {camera!r} in the model (cameras: {listed})")
        return cam_id
    cam_id = int(camera)
    if not -1 <= cam_id < model.ncam:
        raise ValueError(f"camera id {cam_id} out of range [-1, {model.ncam})")
    return cam_id


def _overview_camera(model: mujoco.MjModel, data: mujoco.MjData) -> mujoco.MjvCamera:
    """A free camera framing the current bounding sphere of all non-plane geoms."""
    finite = model.geom_type != mujoco.mjtGeom.mjGEOM_PLANE
    if finite.any():
        pos = data.geom_xpos[finite]
        rad = model.geom_rbound[finite][:, None]
        lo, hi = (pos - rad).min(axis=0), (pos + rad).max(axis=0)
        center = (lo + hi) / 2.0
        radius = float(np.linalg.norm(hi - lo)) / 2.0
    else:
        center = np.array(model.stat.center, dtype=np.float64)
        radius = float(model.stat.extent)
    if not (math.isfinite(radius) and np.isfinite(center).all()):
        center, radius = np.zeros(3), 1.0
    radius = max(radius, 0.05)
    half_fov = math.radians(float(model.vis.global_.fovy)) / 2.0
    cam = mujoco.MjvCamera()
    cam.type = mujoco.mjtCamera.mjCAMERA_FREE
    cam.lookat[:] = center
    cam.distance = radius / math.sin(half_fov) if half_fov > 0 else 3.0 * radius
    cam.azimuth = 135.0
    cam.elevation = -25.0
    return cam


class VideoRecorder(_ClosedWhenCollected):
    """Writes rendered frames to an H.264 MP4 (yuv420p) through imageio-ffmpeg.

    Width and height are rounded down to even numbers (yuv420p needs them). The file is
    complete only after ``close()`` (or leaving the ``with`` block).
    """

    def __init__(
        self,
        path: Path | str,
        *,
        fps: float = 30,
        width: int = 640,
        height: int = 480,
        shadows: bool = False,
        reflections: bool = True,
    ) -> None:
        import imageio.v2 as iio

        self.path = Path(path)
        if not self.path.parent.is_dir():
            raise FileNotFoundError(2, "video directory does not exist", str(self.path.parent))
        if not fps > 0:
            raise ValueError(f"fps must be positive, got {fps}")
        w, h = int(width) // 2 * 2, int(height) // 2 * 2
        if w < 2 or h < 2:
            raise ValueError(f"video frames must be at least 2x2, got {width}x{height}")
        self.fps = fps
        self._frames = 0
        self._renderer = FrameRenderer(w, h, shadows=shadows, reflections=reflections)
        try:
            self._writer = iio.get_writer(
                str(self.path),
                format="FFMPEG",  # type: ignore[arg-type]
                mode="I",
                fps=fps,
                codec="libx264",
                pixelformat="yuv420p",
                macro_block_size=2,  # sizes are already even: never rescale
                quality=7,
                ffmpeg_log_level="error",
            )
        except BaseException:
            self._renderer.close()
            raise
        self._closed = False
        _open.add(self)

    @property
    def width(self) -> int:
        """Frame width in pixels (even)."""
        return self._renderer.width

    @property
    def height(self) -> int:
        """Frame height in pixels (even)."""
        return self._renderer.height

    @property
    def frames_written(self) -> int:
        """How many frames were appended so far."""
        return self._frames

    def add_frame(self, model: mujoco.MjModel, data: mujoco.MjData, camera: Camera = None) -> None:
        """Render ``data`` (see FrameRenderer.render for ``camera``) and append it."""
        if self._closed:
            raise RuntimeError(f"video {self.path} is closed")
        self.add_image(self._renderer.render(model, data, camera))

    def add_image(self, image: np.ndarray) -> None:
        """Append an already rendered (H, W, 3) uint8 frame of this recorder's size."""
        if self._closed:
            raise RuntimeError(f"video {self.path} is closed")
        if image.shape != (self.height, self.width, 3):
            raise ValueError(
                f"frame shape {image.shape} != ({self.height}, {self.width}, 3) for {self.path}"
            )
        self._writer.append_data(np.ascontiguousarray(image, dtype=np.uint8))
        self._frames += 1

    def close(self) -> None:
        """Finish the MP4 file and free the renderer. Calling it again does nothing."""
        if self._closed:
            return
        self._closed = True
        _open.discard(self)
        try:
            self._writer.close()
        finally:
            self._renderer.close()

    def _close_at_exit(self) -> None:
        if getattr(self, "_closed", True):
            return
        self._closed = True
        try:
            self._writer.close()
        finally:
            self._renderer._close_at_exit()


def save_png(path: Path | str, image: np.ndarray) -> None:
    """Write an (H, W, 3) or (H, W) uint8 image as PNG."""
    import imageio.v3 as iio

    array = np.asarray(image)
    if array.dtype != np.uint8 or array.ndim not in (2, 3):
        raise ValueError(f"expected an (H, W[, 3]) uint8 image, got {array.dtype} {array.shape}")
    iio.imwrite(Path(path), array, extension=".png")
