"""Choose a headless OpenGL backend for MuJoCo before `mujoco` is first imported.

MuJoCo reads ``MUJOCO_GL`` once, at import. Without a display we pick EGL when its libraries
are present, else OSMesa; a user's own ``MUJOCO_GL`` always wins.
"""

from __future__ import annotations

import ctypes.util
import os
import sys


def choose_backend() -> str | None:
    """The backend to use when none is set: None with a display (GLFW), else egl/osmesa."""
    if os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY") or sys.platform != "linux":
        return None
    if ctypes.util.find_library("EGL") and ctypes.util.find_library("OpenGL"):
        return "egl"
    if ctypes.util.find_library("OSMesa"):
        return "osmesa"
    return None


if "MUJOCO_GL" not in os.environ and "mujoco" not in sys.modules:
    _backend = choose_backend()
    if _backend:
        os.environ["MUJOCO_GL"] = _backend
        if _backend == "osmesa":
            os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")
