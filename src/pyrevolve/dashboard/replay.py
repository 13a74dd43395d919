"""Replays for the dashboard: one `revolve replay` process at a time, in MuJoCo's web viewer.

The replay runs in a process of its own (a robot that crashes the simulator takes only its
replay down, and the dashboard's server never waits on a simulation), bound to 127.0.0.1 on a
free port; the dashboard proxies its page and websockets (`pyrevolve.dashboard.server`), so a
browser needs only the dashboard's URL. Where the web viewer cannot start (MuJoCo < 4.1, or it
failed), the replay is rendered to an MP4 instead, which needs headless OpenGL.
"""

from __future__ import annotations

import importlib.util
import os
import subprocess
import sys
import threading
from dataclasses import dataclass
from pathlib import Path
from typing import Any

__all__ = ["ReplayManager", "ReplayState"]

_URL_LINE = "web viewer: "
_STOP_GRACE = 5.0  # seconds a replay gets to stop before it is killed


@dataclass(frozen=True)
class ReplayState:
    """Where the current replay is: ``idle``, ``starting``, ``viewer`` (live in the web viewer),
    ``rendering`` (making the MP4), ``video`` (the MP4 is ready) or ``failed``."""

    individual: int | None = None
    state: str = "idle"
    message: str = ""
    backend: str | None = None  # the replay's web viewer, http://127.0.0.1:PORT
    video: Path | None = None

    def to_dict(self) -> dict[str, Any]:
        return {
            "individual": self.individual,
            "state": self.state,
            "message": self.message,
            "viewer": "/viewer/" if self.state == "viewer" else None,
            "video": f"/replay/{self.individual}.mp4" if self.state == "video" else None,
        }


def web_viewer_available() -> bool:
    """Whether this MuJoCo has the web viewer (``mujoco.studio``, MuJoCo 4.1+)."""
    try:
        return importlib.util.find_spec("mujoco.studio") is not None
    except (ImportError, ValueError):
        return False


class ReplayManager:
    """Starts, tracks and stops the dashboard's replay process (a new one replaces the old)."""

    def __init__(
        self,
        output_dir: Path,
        database: str | None,
        scratch: Path,
        *,
        name: str | None = None,
        web_viewer: bool | None = None,
    ) -> None:
        self._output = Path(output_dir)
        self._name = name  # the experiment, where the database holds several
        self._database = database
        self._scratch = Path(scratch)
        self._web_viewer = web_viewer_available() if web_viewer is None else web_viewer
        self._lock = threading.Lock()
        self._state = ReplayState()
        self._process: subprocess.Popen[str] | None = None
        self._generation = 0  # which start() the watcher threads belong to

    @property
    def state(self) -> ReplayState:
        with self._lock:
            return self._state

    def _command(self, individual: int, *how: str) -> list[str]:
        return [
            sys.executable,
            "-m",
            "pyrevolve.cli",
            "replay",
            str(self._output),
            str(individual),
            *(["--name", self._name] if self._name else []),
            *how,
        ]

    def _environment(self) -> dict[str, str]:
        env = dict(os.environ)
        if self._database is not None:  # not in argv, where other users could read a password
            env["REVOLVE_DATABASE"] = self._database
        env.setdefault("MUJOCO_GL", "egl")
        return env

    def start(self, individual: int) -> ReplayState:
        """Replay ``individual`` (stopping the replay before it)."""
        self.stop()
        with self._lock:
            self._generation += 1
            generation = self._generation
            self._state = ReplayState(individual, "starting", "starting the simulation")
        if self._web_viewer:
            target: Any = self._watch_viewer
        else:
            target = self._render_video
        threading.Thread(target=target, args=(individual, generation), daemon=True).start()
        return self.state

    def _set(self, generation: int, state: ReplayState) -> bool:
        with self._lock:
            if generation != self._generation:
                return False
            self._state = state
            return True

    def _spawn(self, individual: int, generation: int, how: list[str]) -> subprocess.Popen[str]:
        log = (self._scratch / f"replay-{generation}.log").open("w")
        process = subprocess.Popen(
            self._command(individual, *how),
            stdout=subprocess.PIPE,
            stderr=log,
            stdin=subprocess.DEVNULL,
            text=True,
            env=self._environment(),
            start_new_session=True,  # the dashboard's Ctrl-C is the dashboard's to handle
        )
        log.close()
        with self._lock:
            if generation == self._generation:
                self._process = process
                return process
        _stop(process)
        return process

    def _problem(self, generation: int) -> str:
        """The replay's last ``error:`` line (or its last line) from its log."""
        path = self._scratch / f"replay-{generation}.log"
        lines = [line.strip() for line in path.read_text(errors="replace").splitlines()]
        errors = [line for line in lines if line.startswith("error:")]
        return (errors or [line for line in lines if line] or ["it exited"])[-1]

    def _watch_viewer(self, individual: int, generation: int) -> None:
        process = self._spawn(
            individual, generation, ["--web", "--host", "127.0.0.1", "--port", "0"]
        )
        assert process.stdout is not None
        for line in process.stdout:  # read to the end, so the replay never blocks on its pipe
            if line.startswith(_URL_LINE):
                backend = line[len(_URL_LINE) :].strip().rstrip("/")
                self._set(generation, ReplayState(individual, "viewer", "live", backend))
        code = process.wait()
        if generation != self._generation:
            return  # it was stopped (a new replay, or the dashboard closing)
        problem = self._problem(generation)
        if self.state.state == "viewer":
            self._set(generation, ReplayState(individual, "failed", f"it stopped: {problem}"))
            return
        if code == 2 and "web viewer" not in problem:
            self._set(generation, ReplayState(individual, "failed", problem))
            return
        self._render_video(individual, generation, why=problem)

    def _render_video(self, individual: int, generation: int, why: str = "") -> None:
        video = self._scratch / f"replay-{individual}.mp4"
        note = f"the web viewer cannot start here ({why}); " if why else ""
        if not self._set(
            generation, ReplayState(individual, "rendering", f"{note}rendering a video")
        ):
            return
        if not video.is_file():
            process = self._spawn(individual, generation, ["--video", str(video)])
            assert process.stdout is not None
            process.stdout.read()
            if process.wait() != 0 or not video.is_file():
                self._set(generation, ReplayState(individual, "failed", self._problem(generation)))
                return
        self._set(generation, ReplayState(individual, "video", f"{note}video", video=video))

    def video(self, individual: int) -> Path | None:
        """The rendered MP4 of ``individual``, if the current replay made it."""
        state = self.state
        return state.video if state.individual == individual and state.video else None

    def stop(self) -> None:
        """Stop the current replay, if any."""
        with self._lock:
            process, self._process = self._process, None
            self._generation += 1
            self._state = ReplayState()
        if process is not None:
            _stop(process)


def _stop(process: subprocess.Popen[str]) -> None:
    """SIGTERM, then SIGKILL if it has not stopped within `_STOP_GRACE` seconds."""
    if process.poll() is None:
        process.terminate()
        try:
            process.wait(_STOP_GRACE)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()
