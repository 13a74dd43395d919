"""Replays for the dashboard: one process at a time, in MuJoCo's web viewer: `revolve replay`
for an individual, `pyrevolve.online.viewer` for an online run's arena from a moment of it;
and an individual's path (`revolve replay --trajectory`), for its trajectory plot.

The replay runs in a process of its own (a robot that crashes the simulator takes only its
replay down, and the dashboard's server never waits on a simulation), bound to 127.0.0.1 on a
free port; the dashboard proxies its page and websockets (`pyrevolve.dashboard.server`), so a
browser needs only the dashboard's URL. Where the web viewer cannot start (MuJoCo < 4.1, or it
failed), the replay is rendered to an MP4 instead, which needs headless OpenGL.
"""

from __future__ import annotations

import importlib.util
import json
import os
import subprocess
import sys
import threading
from collections import OrderedDict
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import RevolveError

__all__ = ["ReplayManager", "ReplayState"]

_URL_LINE = "web viewer: "
_ARENA_LINE = "arena: "  # an arena replay's first state (`pyrevolve.online.viewer`)
ARENA_VIDEO_SECONDS = 20.0  # simulated seconds of an arena replay's video (~1 s each to film)
_STOP_GRACE = 5.0  # seconds a replay gets to stop before it is killed
_PATH_TIMEOUT = 600.0  # seconds a path may take (a first use of a big terrain generates it)
_PATHS_KEPT = 256  # paths kept in memory (a few kB each)


@dataclass(frozen=True)
class ReplayState:
    """Where the current replay is: ``idle``, ``starting``, ``viewer`` (live in the web viewer),
    ``rendering`` (making the MP4), ``video`` (the MP4 is ready) or ``failed``. An arena
    replay has a ``run`` (and the ``time`` asked for; None: its latest snapshot) instead of an
    ``individual``, and ``arena``, the state it started from, once restored."""

    individual: int | None = None
    state: str = "idle"
    message: str = ""
    backend: str | None = None  # the replay's web viewer, http://127.0.0.1:PORT
    video: Path | None = None
    run: int | None = None
    time: float | None = None
    arena: dict[str, Any] | None = None

    def to_dict(self) -> dict[str, Any]:
        video = None
        if self.state == "video":
            video = (
                "/replay/arena.mp4" if self.run is not None else f"/replay/{self.individual}.mp4"
            )
        return {
            "individual": self.individual,
            "run": self.run,
            "time": self.time,
            "arena": self.arena,
            "state": self.state,
            "message": self.message,
            "viewer": "/viewer/" if self.state == "viewer" else None,
            "video": video,
        }

    def but(self, state: str, message: str, **changes: Any) -> ReplayState:
        """This replay in another state (the same subject and first state)."""
        return ReplayState(
            self.individual, state, message, run=self.run, time=self.time, arena=self.arena,
            **changes,
        )  # fmt: skip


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
        arena_seconds: float = ARENA_VIDEO_SECONDS,
    ) -> None:
        """``web_viewer``: whether replays use it (default: where this MuJoCo has it; else
        they are videos); ``arena_seconds``: the simulated seconds of an arena's video."""
        self._output = Path(output_dir)
        self._name = name  # the experiment, where the database holds several
        self._database = database
        self._scratch = Path(scratch)
        self._web_viewer = web_viewer_available() if web_viewer is None else web_viewer
        self._arena_seconds = arena_seconds
        self._lock = threading.Lock()
        self._state = ReplayState()
        self._process: subprocess.Popen[str] | None = None
        self._generation = 0  # which start() the watcher threads belong to
        self._paths: OrderedDict[int, np.ndarray] = OrderedDict()
        self._tracing: set[subprocess.Popen[str]] = set()  # the paths being simulated

    @property
    def state(self) -> ReplayState:
        with self._lock:
            return self._state

    def _command(self, subject: ReplayState, *how: str) -> list[str]:
        name = ["--name", self._name] if self._name else []
        if subject.run is None:
            return [
                sys.executable, "-m", "pyrevolve.cli", "replay", str(self._output),
                str(subject.individual), *name, *how,
            ]  # fmt: skip
        at = [] if subject.time is None else ["--time", repr(float(subject.time))]
        return [
            sys.executable, "-m", "pyrevolve.online.viewer", str(self._output),
            str(subject.run), *at, *name, *how,
        ]  # fmt: skip

    def _environment(self) -> dict[str, str]:
        env = dict(os.environ)
        if self._database is not None:  # not in argv, where other users could read a password
            env["REVOLVE_DATABASE"] = self._database
        env.setdefault("MUJOCO_GL", "egl")
        return env

    def start(self, individual: int) -> ReplayState:
        """Replay ``individual`` (stopping the replay before it)."""
        return self._start(ReplayState(individual, "starting", "starting the simulation"))

    def start_arena(self, run: int, time: float | None = None) -> ReplayState:
        """Replay online run ``run``'s arena from simulated ``time`` on (None: from its latest
        snapshot), births and deaths included (stopping the replay before it)."""
        where = "its latest snapshot" if time is None else f"t = {time:g} s"
        return self._start(
            ReplayState(None, "starting", f"restoring run {run} at {where}", run=run, time=time)
        )

    def _start(self, subject: ReplayState) -> ReplayState:
        self.stop()
        with self._lock:
            self._generation += 1
            generation = self._generation
            self._state = subject
        if self._web_viewer:
            target: Any = self._watch_viewer
        else:
            target = self._render_video
        threading.Thread(target=target, args=(subject, generation), daemon=True).start()
        return self.state

    def _set(self, generation: int, state: ReplayState) -> bool:
        with self._lock:
            if generation != self._generation:
                return False
            self._state = state
            return True

    def _spawn(
        self, subject: ReplayState, generation: int, how: list[str]
    ) -> subprocess.Popen[str]:
        log = (self._scratch / f"replay-{generation}.log").open("w")
        process = subprocess.Popen(
            self._command(subject, *how),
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
        return _problem(path.read_text(errors="replace"), "it exited")

    def _watch_viewer(self, subject: ReplayState, generation: int) -> None:
        process = self._spawn(subject, generation, ["--web", "--host", "127.0.0.1", "--port", "0"])
        assert process.stdout is not None
        for line in process.stdout:  # read to the end, so the replay never blocks on its pipe
            if line.startswith(_URL_LINE):
                backend = line[len(_URL_LINE) :].strip().rstrip("/")
                live = "live"
                if subject.arena is not None:
                    live = (
                        f"run {subject.run} live from t = {subject.arena.get('time', 0):.1f} s on"
                    )
                subject = subject.but("viewer", live, backend=backend)
                self._set(generation, subject)
            elif line.startswith(_ARENA_LINE):
                subject = self._restored(subject, line, "starting the web viewer")
                self._set(generation, subject)
        code = process.wait()
        if generation != self._generation:
            return  # it was stopped (a new replay, or the dashboard closing)
        problem = self._problem(generation)
        if self.state.state == "viewer":
            self._set(generation, subject.but("failed", f"it stopped: {problem}"))
            return
        if code == 2 and "web viewer" not in problem:
            self._set(generation, subject.but("failed", problem))
            return
        self._render_video(subject, generation, why=problem)

    @staticmethod
    def _restored(subject: ReplayState, line: str, doing: str) -> ReplayState:
        """The subject with the first state an arena replay printed."""
        try:
            arena = json.loads(line[len(_ARENA_LINE) :])
        except ValueError:
            return subject
        message = f"run {subject.run} restored at t = {arena.get('time', 0):.1f} s; {doing}"
        return ReplayState(
            None, subject.state, message, run=subject.run, time=subject.time, arena=arena
        )

    def _render_video(self, subject: ReplayState, generation: int, why: str = "") -> None:
        if subject.run is None:
            video = self._scratch / f"replay-{subject.individual}.mp4"
            how = ["--video", str(video)]
        else:  # an arena's moment: made afresh each time (a running run's snapshot moves on)
            video = self._scratch / f"arena-{generation}.mp4"
            for old in self._scratch.glob("arena-*.mp4"):
                old.unlink(missing_ok=True)
            how = ["--video", str(video), "--seconds", repr(float(self._arena_seconds))]
        note = f"the web viewer cannot start here ({why}); " if why else ""
        if not self._set(generation, subject.but("rendering", f"{note}rendering a video")):
            return
        if not video.is_file():
            process = self._spawn(subject, generation, how)
            assert process.stdout is not None
            for line in process.stdout:
                if line.startswith(_ARENA_LINE):
                    subject = self._restored(subject, line, "rendering a video")
                    self._set(generation, subject.but("rendering", f"{note}{subject.message}"))
            if process.wait() != 0 or not video.is_file():
                self._set(generation, subject.but("failed", self._problem(generation)))
                return
        self._set(generation, subject.but("video", f"{note}video", video=video))

    def trajectory(self, individual: int) -> np.ndarray:
        """``individual``'s path over its evaluation window, rows (t, x, y, z): simulated by
        ``revolve replay --trajectory`` in a process of its own (as every replay; the one
        running goes on), then kept. RevolveError with its ``error:`` line if it fails."""
        with self._lock:
            if individual in self._paths:
                self._paths.move_to_end(individual)
                return self._paths[individual]
        out = self._scratch / f"path-{individual}-{threading.get_ident()}.csv"
        process = subprocess.Popen(
            self._command(ReplayState(individual), "--trajectory", str(out)),
            stdout=subprocess.DEVNULL,
            stderr=subprocess.PIPE,
            stdin=subprocess.DEVNULL,
            text=True,
            env=self._environment(),
            start_new_session=True,
        )
        with self._lock:
            self._tracing.add(process)
        try:
            _, err = process.communicate(timeout=_PATH_TIMEOUT)
            if process.returncode != 0 or not out.is_file():
                problem = _problem(err, f"exit status {process.returncode}")
                raise RevolveError(
                    f"individual {individual}'s path: " + problem.removeprefix("error: ")
                )
            rows = np.loadtxt(out, delimiter=",", skiprows=1, ndmin=2)
        except subprocess.TimeoutExpired:
            raise RevolveError(
                f"individual {individual}'s path took longer than {_PATH_TIMEOUT:g} s"
            ) from None
        finally:
            _stop(process)
            with self._lock:
                self._tracing.discard(process)
            out.unlink(missing_ok=True)
        with self._lock:
            self._paths[individual] = rows
            while len(self._paths) > _PATHS_KEPT:
                self._paths.popitem(last=False)
        return rows

    def video(self, individual: int) -> Path | None:
        """The rendered MP4 of ``individual``, if the current replay made it."""
        state = self.state
        return state.video if state.individual == individual and state.video else None

    def arena_video(self) -> Path | None:
        """The rendered MP4 of the current arena replay, if it made one."""
        state = self.state
        return state.video if state.run is not None and state.video else None

    def close(self) -> None:
        """Stop the current replay and the paths being simulated (the dashboard is closing)."""
        self.stop()
        with self._lock:
            tracing = list(self._tracing)
        for process in tracing:
            _stop(process)

    def stop(self) -> None:
        """Stop the current replay, if any."""
        with self._lock:
            process, self._process = self._process, None
            self._generation += 1
            self._state = ReplayState()
        if process is not None:
            _stop(process)


def _problem(output: str, otherwise: str) -> str:
    """A replay's last ``error:`` line in its ``output`` (else its last line, else
    ``otherwise``)."""
    lines = [line.strip() for line in output.splitlines()]
    errors = [line for line in lines if line.startswith("error:")]
    return (errors or [line for line in lines if line] or [otherwise])[-1]


def _stop(process: subprocess.Popen[str]) -> None:
    """SIGTERM, then SIGKILL if it has not stopped within `_STOP_GRACE` seconds."""
    if process.poll() is None:
        process.terminate()
        try:
            process.wait(_STOP_GRACE)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()
