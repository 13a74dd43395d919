"""A live window on a running simulation, through MuJoCo's passive viewer.

``mujoco.viewer.launch_passive`` needs a display: without one GLFW fails inside C and the whole
process exits (no Python exception), so LiveViewer checks for a display, and that GLFW can
start, before it ever calls it. The passive viewer is bound to the MjModel/MjData objects it was
given; recompiling (inserting or removing a model) gives new objects, so ``sync`` relaunches
the window when they change.
"""

from __future__ import annotations

import os
import sys
import warnings
from typing import Any, Protocol

import mujoco

from ..errors import RenderingUnavailable
from .render import ClosesOnExit

__all__ = ["LiveView", "LiveViewer", "display_available"]

_NO_DISPLAY = (
    "no display: the live viewer needs DISPLAY (X11) or WAYLAND_DISPLAY to be set; "
    "use --video out.mp4 for headless recording"
)


class LiveView(Protocol):
    """What shows a running simulation: a window (`LiveViewer`) or the browser
    (`pyrevolve.simulation.web_viewer.WebLiveViewer`)."""

    def sync(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        """Show the current state (new model/data objects after a recompile are followed)."""

    def is_running(self) -> bool:
        """Whether it still shows anything (a window can be closed by its user)."""

    def close(self) -> None:
        """Stop showing; calling it again does nothing."""


def display_available() -> bool:
    """Whether a window can be opened: DISPLAY or WAYLAND_DISPLAY set (always true off Linux)."""
    if not sys.platform.startswith("linux"):
        return True
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


def _glfw_error() -> str | None:
    """Why GLFW cannot start here (e.g. DISPLAY names no running X server), or None."""
    try:
        import glfw
    except Exception as exc:  # missing package or shared library
        return f"GLFW is unavailable ({exc})"
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            ok = glfw.init()
        except Exception as exc:
            return f"GLFW could not start ({exc})"
        if ok:
            glfw.terminate()
    if not ok:
        shown = os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")
        return f"GLFW could not open display {shown!r}"
    return None


class LiveViewer(ClosesOnExit):
    """MuJoCo's passive viewer on a World's model and data; call ``sync`` after each step."""

    def __init__(
        self,
        model: mujoco.MjModel,
        data: mujoco.MjData,
        *,
        show_left_ui: bool = True,
        show_right_ui: bool = True,
    ) -> None:
        if not display_available():
            raise RenderingUnavailable(_NO_DISPLAY)
        problem = _glfw_error()
        if problem is not None:
            raise RenderingUnavailable(
                f"{problem}: the live viewer needs a working display; "
                "use --video out.mp4 for headless recording"
            )
        self._options = {"show_left_ui": show_left_ui, "show_right_ui": show_right_ui}
        self._handle: Any = None
        self._model: mujoco.MjModel | None = None
        self._data: mujoco.MjData | None = None
        self._launch(model, data)

    def _launch(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        import mujoco.viewer

        try:
            self._handle = mujoco.viewer.launch_passive(model, data, **self._options)
        except RuntimeError as exc:  # e.g. macOS outside mjpython
            raise RenderingUnavailable(f"the live viewer cannot start: {exc}") from exc
        self._model, self._data = model, data

    def sync(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        """Show the current state; relaunches the window for new model/data objects.

        Does nothing once the window was closed (see ``is_running``).
        """
        if self._handle is None:
            return
        if model is not self._model or data is not self._data:
            was_running = self._handle.is_running()
            self._handle.close()
            self._handle = None
            if was_running:
                self._launch(model, data)
            return
        self._handle.sync()

    def is_running(self) -> bool:
        """Whether the window is still open."""
        return self._handle is not None and bool(self._handle.is_running())

    def close(self) -> None:
        """Close the window. Calling it again does nothing."""
        handle, self._handle = self._handle, None
        self._model = self._data = None
        if handle is not None:
            handle.close()
