"""A live simulation in the browser, through MuJoCo's web viewer (``mujoco.studio``, MuJoCo 4.1+).

The web viewer serves a WASM client that renders the scene in the browser from the model and
the state streamed over a websocket, so it needs no display or GPU where the simulation runs:
the way to watch a world on a headless machine or cluster node. It has no authentication, and
MuJoCo binds it to every interface unless told otherwise; `WebLiveViewer` binds exactly the
address it is given, 127.0.0.1 by default (reach it from elsewhere through an SSH tunnel,
`tunnel_hint`).

Only the scene is served: none of MuJoCo Studio's panels are loaded, so a browser can watch and
move the camera but cannot load files into the simulation or reset it behind the World's back
(Studio's file drop and reset buttons live in those panels).
"""

from __future__ import annotations

import contextlib
import ipaddress
import socket
import threading
from typing import Any

import mujoco

from ..errors import RenderingUnavailable
from .render import ClosesOnExit

__all__ = ["WebLiveViewer", "is_loopback", "tunnel_hint", "url_for"]

_START_TIMEOUT = 60.0  # seconds for the viewer thread to listen (it builds a UI context first)
_EVERY_INTERFACE = ("", "::", "0.0.0.0", "*")


def _studio() -> tuple[Any, Any, Any, Any]:
    """MuJoCo Studio's launcher, protocol, viewer and server modules, or RenderingUnavailable."""
    try:
        from mujoco.studio import launch_thread, viewer_protocol, web_viewer
        from mujoco.studio.web import web_server
    except ImportError as exc:
        raise RenderingUnavailable(
            f"the web viewer needs mujoco >= 4.1 with mujoco-studio (this is mujoco "
            f"{mujoco.__version__}: {exc}); upgrade mujoco, or record a video instead"
        ) from exc
    try:
        static = web_server._find_static_files_dir()
    except RuntimeError as exc:  # mujoco-studio-wasm of another version
        raise RenderingUnavailable(f"the web viewer cannot start: {exc}") from exc
    if static is None:
        raise RenderingUnavailable(
            "the web viewer needs the mujoco-studio-wasm package (its browser client); "
            f"pip install 'mujoco-studio-wasm=={mujoco.__version__}'"
        )
    return launch_thread, viewer_protocol, web_viewer, web_server


def is_loopback(host: str) -> bool:
    """Whether ``host`` is reachable only from this machine (127.0.0.0/8, ::1, localhost)."""
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def url_for(host: str, port: int) -> str:
    """The URL a browser opens for a server bound to ``host``:``port``."""
    if host in _EVERY_INTERFACE:
        host = socket.getfqdn()
    elif ":" in host:
        host = f"[{host}]"
    return f"http://{host}:{port}/"


def tunnel_hint(port: int) -> str:
    """How to open a loopback-bound page from another machine."""
    return (
        f"from another machine: ssh -N -L {port}:127.0.0.1:{port} USER@THIS_HOST, "
        f"then open http://localhost:{port}/"
    )


def _viewer_class(web_viewer: Any, host: str) -> type:
    """MuJoCo's WebViewer bound to ``host``: it picks 127.0.0.1 (private) or every interface
    itself, so the first value it assigns to ``_host`` is replaced by ``host``."""

    class BoundWebViewer(web_viewer.WebViewer):  # type: ignore[misc, name-defined]
        @property
        def _host(self) -> str:
            return self.__dict__["_bound_host"]

        @_host.setter
        def _host(self, value: str) -> None:
            # its first assignment is its own choice of address; later ones are what it bound
            self.__dict__["_bound_host"] = value if "_bound_host" in self.__dict__ else host

    return BoundWebViewer


class WebLiveViewer(ClosesOnExit):
    """MuJoCo's web viewer on a World's model and data; call ``sync`` after each step.

    ``port=0`` takes the first free port from 8080 on. The viewer follows recompiles (new
    model objects after an insert or delete): the browser page reloads itself on the new model.
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        data: mujoco.MjData,
        *,
        host: str = "127.0.0.1",
        port: int = 0,
        title: str = "Revolve",
    ) -> None:
        if not 0 <= port <= 65535:
            raise RenderingUnavailable(f"web viewer port {port} is not in 0..65535")
        launch_thread, viewer_protocol, web_viewer, _ = _studio()
        bind = "::" if host in _EVERY_INTERFACE else ("127.0.0.1" if host == "localhost" else host)
        config = viewer_protocol.ViewerConfig(
            title=title, gfx="web", http_port=port, private=is_loopback(bind)
        )
        viewer_type = _viewer_class(web_viewer, bind)
        started = threading.Event()
        found: dict[str, Any] = {}

        def run(endpoint: Any) -> None:
            try:
                # the model from the start, so the first page served already shows it
                viewer = viewer_type(config, endpoint, model=model)
            except BaseException as exc:
                found["error"] = exc
                started.set()
                raise
            found["viewer"] = viewer
            started.set()
            viewer_protocol.run_viewer_loop(viewer)

        self._handle: Any = launch_thread.launch_thread(run)
        if not started.wait(_START_TIMEOUT) or "viewer" not in found:
            problem = found.get("error", "it did not start in time")
            self._close_handle()
            raise RenderingUnavailable(f"the web viewer cannot listen on {host}:{port}: {problem}")
        viewer = found["viewer"]
        self.host: str = viewer.host
        self.port: int = int(viewer.port)
        self.url: str = url_for(host if host in _EVERY_INTERFACE else self.host, self.port)
        self.sync(model, data)

    def sync(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        """Send the current state to the browsers (and the model, when it is a new one).

        Does nothing once the viewer was closed or has stopped (see ``is_running``).
        """
        if self._handle is not None and self._handle.is_running():
            self._handle.sync(model, data)

    def is_running(self) -> bool:
        """Whether the viewer still serves (it does until closed; browsers come and go)."""
        return self._handle is not None and bool(self._handle.is_running())

    def close(self) -> None:
        """Stop serving. Calling it again does nothing."""
        self._close_handle()

    def _close_handle(self) -> None:
        handle, self._handle = self._handle, None
        if handle is not None:
            # raises the viewer thread's own failure, which MuJoCo has logged already
            with contextlib.suppress(Exception):
                handle.close()
