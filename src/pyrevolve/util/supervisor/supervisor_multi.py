"""`DynamicSimSupervisor`: start a simulator process, wait until it is ready, watch it, stop it.

Revolve's supervisor ran ``gzserver``/``gazebo``; this one runs the MuJoCo simulator,
``python -m pyrevolve.server WORLD --port P --host H --exit-with-parent ...``, for
``simulator_cmd`` ``mujoco`` (alias ``gzserver``) and, with ``--gui``, ``mujoco-gui`` (alias
``gazebo``). Any other command is run as given with the same arguments (a simulator of your
own that follows the same command line), and ``debug`` launches nothing.

Output: while the simulator starts, each line it prints is logged as
``[{simulator_name}-launch] line`` through the logger ``create_logger(simulator_name)``, which
writes to stdout, so these lines show on stdout as in Revolve's tutorials (with the logger's
time and name in front; they are not printed a second time). Once the ready line
``World plugin loaded`` has appeared, stdout is logged at INFO and stderr at ERROR.

Each simulator runs in its own process group (session), so Ctrl-C in the terminal reaches
only the experiment, which then stops its simulators; `stop` ends the whole group (children
included). An `atexit` handler stops every simulator still running when Python exits.
"""

from __future__ import annotations

import asyncio
import atexit
import contextlib
import logging
import os
import shlex
import signal
import site
import sys
import time
from collections import deque
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from datetime import datetime
from pathlib import Path

from ...custom_logging.logger import create_logger

__all__ = [
    "READY_STR",
    "STOP_TIMEOUT",
    "DynamicSimSupervisor",
    "ProcessTerminatedCallback",
    "resolve_world",
    "stop_all",
    "stop_all_sync",
]

#: the line (a substring of it) a simulator prints once it accepts connections
READY_STR = "World plugin loaded"
#: seconds `stop` waits after SIGTERM before it sends SIGKILL
STOP_TIMEOUT = 5.0

_HEADLESS = frozenset({"mujoco", "gzserver"})
_GUI = frozenset({"mujoco-gui", "gazebo"})
_GAZEBO_NAMES = frozenset({"gzserver", "gazebo"})
_DEBUG = "debug"
_LAST_LINES = 10  # lines of output quoted when a simulator dies before it is ready
_LINE_LIMIT = 1 << 20  # longest output line read whole (longer ones are dropped)
_DRAIN_TIMEOUT = 1.0  # seconds to read what an exited simulator left in its pipes
_PACKAGE_ROOT = str(Path(__file__).resolve().parents[3])  # the folder holding `pyrevolve`
_CHECKOUT_WORLDS = Path(__file__).resolve().parents[4] / "worlds"  # a checkout's worlds/

#: ``process_terminated_callback(process, returncode)``
ProcessTerminatedCallback = Callable[[asyncio.subprocess.Process, int], object]

_running: set[DynamicSimSupervisor] = set()


def resolve_world(world_file: str | os.PathLike[str]) -> str:
    """The world a supervisor loads. A bare name (no folder, no extension) that is not a file,
    such as the plasticoding paper's ``settings.world = 'tilted5'``, is ``worlds/NAME.world``
    (Revolve's tag frontiers2020 passed ``'worlds/' + settings.world + '.world'``), in the
    working folder or else in this checkout; anything else, and a name with no such world
    (e.g. the simulator's built-in ``default``), is passed as is."""
    world = os.fspath(world_file)
    if os.path.exists(world) or os.path.dirname(world) or os.path.splitext(world)[1] or not world:
        return world
    for folder in (Path("worlds"), _CHECKOUT_WORLDS):
        candidate = folder / f"{world}.world"
        if candidate.is_file():
            return str(candidate)
    return world


@dataclass(eq=False)
class _Run:
    """One launch of the simulator: its process and the tasks reading its output."""

    process: asyncio.subprocess.Process
    command: list[str]
    ready: bool = False
    stopping: bool = False  # stopped on purpose: no callback, exit logged at INFO
    last: deque[str] = field(default_factory=lambda: deque(maxlen=_LAST_LINES))
    tasks: list[asyncio.Task[None]] = field(default_factory=list)

    @property
    def pgid(self) -> int:
        return self.process.pid  # the process leads its own session and group


class DynamicSimSupervisor:
    """Launches and supervises one simulator process (Revolve's ``DynamicSimSupervisor``).

    ``world_file`` is the world to load (a bare name: see `resolve_world`); a snapshot
    ``output_directory/restore_directory/snapshot_world_file`` is loaded instead when it
    exists. ``simulator_cmd`` is a name (see the module docstring), a list of a name and extra
    simulator arguments (``["gazebo", "--realtime"]``), or any other command line, which gets
    the MuJoCo simulator's arguments; ``simulator_args`` are appended (default ``["-u"]``:
    start paused). ``models_dir_path`` is passed as ``--model-path`` and
    appended to ``GAZEBO_MODEL_PATH`` in the simulator's environment; ``plugins_dir_path`` is
    appended to ``GAZEBO_PLUGIN_PATH`` (kept for compatibility; nothing reads it).
    ``process_terminated_callback(process, returncode)`` is called when the simulator exits by
    itself (a crash, a kill from outside), not when `stop` ends it. ``restore_arg`` is kept
    for compatibility.
    """

    def __init__(
        self,
        world_file: str | os.PathLike[str],
        output_directory: str | os.PathLike[str] | None = None,
        simulator_cmd: str | Sequence[str] = "gzserver",
        simulator_args: Sequence[str] | None = None,
        restore_arg: str = "--restore-directory",
        snapshot_world_file: str = "snapshot.world",
        restore_directory: str | None = None,
        plugins_dir_path: str | os.PathLike[str] | None = None,
        models_dir_path: str | os.PathLike[str] | None = None,
        simulator_name: str = "simulator",
        process_terminated_callback: ProcessTerminatedCallback | None = None,
    ) -> None:
        self.restore_directory = (
            datetime.now().strftime("%Y%m%d%H%M%S")
            if restore_directory is None
            else restore_directory
        )
        self.output_directory = (
            "output" if output_directory is None else os.path.abspath(output_directory)
        )
        self.snapshot_directory = os.path.join(self.output_directory, self.restore_directory)
        self.snapshot_world_file = snapshot_world_file
        self.restore_arg = restore_arg
        self.simulator_args = ["-u"] if simulator_args is None else list(simulator_args)
        self.simulator_cmd = (
            [simulator_cmd] if isinstance(simulator_cmd, str) else [str(c) for c in simulator_cmd]
        )
        if not self.simulator_cmd:
            raise ValueError("simulator_cmd is empty")
        world = resolve_world(world_file)
        self.world_file = os.path.abspath(world) if os.path.exists(world) else world
        self.plugins_dir_path = _absolute(plugins_dir_path)
        self.models_dir_path = _absolute(models_dir_path)
        self.simulator_name = simulator_name
        self._simulator_name = simulator_name  # Revolve's attribute name
        self._process_terminated_callback = process_terminated_callback
        self._kind = _kind_of(self.simulator_cmd[0])
        self._run: _Run | None = None
        self.address = "localhost"
        self.port: int | None = None
        self._logger = create_logger(simulator_name)

        self._logger.info(
            "Created Supervisor with:"
            f"\n\t- simulator command: {simulator_cmd} {self.simulator_args}"
            f"\n\t- world file: {world}"
            f"\n\t- GAZEBO_PLUGIN_PATH: {self.plugins_dir_path}"
            f"\n\t- GAZEBO_MODEL_PATH: {self.models_dir_path}"
        )
        name = os.path.basename(self.simulator_cmd[0])
        if name in _GAZEBO_NAMES:
            self._logger.info(
                f"note: '{name}' runs this implementation's MuJoCo simulator "
                f"({'with' if self._kind == 'mujoco-gui' else 'without'} the viewer), not Gazebo"
            )

    # ---------------------------------------------------------------- what gets run

    @property
    def logger(self) -> logging.Logger:
        """The logger this supervisor writes to (named after the simulator)."""
        return self._logger

    def current_world_file(self) -> str:
        """The world a launch loads now: the snapshot if one exists, else ``world_file``."""
        snapshot = os.path.join(self.snapshot_directory, self.snapshot_world_file)
        return snapshot if os.path.exists(snapshot) else self.world_file

    def simulator_command(self, address: str = "localhost", port: int = 11345) -> list[str]:
        """The command line a launch on ``address:port`` runs."""
        if self._kind in ("mujoco", "mujoco-gui"):
            program = [sys.executable, "-m", "pyrevolve.server"]
            extra = self.simulator_cmd[1:]
        else:  # a simulator of the caller's: the whole list is its command
            program, extra = list(self.simulator_cmd), []
        command = [
            *program,
            self.current_world_file(),
            "--port",
            str(port),
            "--host",
            _host_ip(address),
            "--exit-with-parent",
            *extra,
            *self.simulator_args,
        ]
        if self._kind == "mujoco-gui" and "--gui" not in command:
            command.append("--gui")
        if self.models_dir_path is not None:
            command += ["--model-path", self.models_dir_path]
        return command

    def simulator_environment(
        self, address: str = "localhost", port: int = 11345
    ) -> dict[str, str]:
        """The environment of a launch: ours plus the Gazebo variables Revolve set."""
        env = dict(os.environ)
        env["GAZEBO_MASTER_URI"] = f"http://{address}:{port}"
        if self.plugins_dir_path is not None:
            env["GAZEBO_PLUGIN_PATH"] = _append_path(
                env.get("GAZEBO_PLUGIN_PATH"), self.plugins_dir_path
            )
        if self.models_dir_path is not None:
            env["GAZEBO_MODEL_PATH"] = _append_path(
                env.get("GAZEBO_MODEL_PATH"), self.models_dir_path
            )
        env["PYTHONUNBUFFERED"] = "1"  # a Python simulator's lines arrive as they are printed
        if self._kind in ("mujoco", "mujoco-gui") and _PACKAGE_ROOT not in _site_dirs():
            # a pyrevolve run from a checkout (revolve.py adds src/): the child needs it too
            env["PYTHONPATH"] = _prepend_path(env.get("PYTHONPATH"), _PACKAGE_ROOT)
        return env

    # ---------------------------------------------------------------- state

    @property
    def process(self) -> asyncio.subprocess.Process | None:
        """The simulator process of the last launch (None before the first)."""
        return None if self._run is None else self._run.process

    @property
    def procs(self) -> dict[str, asyncio.subprocess.Process]:
        """Revolve's ``{simulator_name: process}`` of the running simulator."""
        return {self.simulator_name: self._run.process} if self.is_running else {}

    @property
    def is_running(self) -> bool:
        """Whether a launched simulator process has not exited yet."""
        return self._run is not None and self._run.process.returncode is None

    @property
    def last_output(self) -> list[str]:
        """The last lines the simulator printed (stdout and stderr, oldest first)."""
        return [] if self._run is None else list(self._run.last)

    # ---------------------------------------------------------------- launching

    async def launch_simulator(
        self,
        address: str = "localhost",
        port: int = 11345,
        *,
        ready_timeout: float | None = None,
    ) -> asyncio.subprocess.Process | None:
        """Start the simulator on ``address:port`` and return once it printed its ready line.

        Raises RuntimeError if it exits first (with its exit code and last output) or, given
        ``ready_timeout`` seconds, if it is not ready by then (it is stopped). With
        ``simulator_cmd='debug'`` nothing is started and None is returned.
        """
        if self._kind == _DEBUG:
            self._logger.info(
                f"simulator command 'debug': not launching; connect to a simulator "
                f"already running on {_host_ip(address)}:{port}"
            )
            return None
        if self._run is not None and self._run.process.returncode is None:
            raise RuntimeError(
                f"{self.simulator_name} is already running (pid {self._run.process.pid}); "
                "stop() it first or use relaunch()"
            )
        self._logger.info("Launching the simulator...")
        command = self.simulator_command(address, port)
        self._logger.debug(f"command: {shlex.join(command)}")
        process = await asyncio.create_subprocess_exec(
            *command,
            stdin=asyncio.subprocess.DEVNULL,
            stdout=asyncio.subprocess.PIPE,
            stderr=asyncio.subprocess.PIPE,
            env=self.simulator_environment(address, port),
            start_new_session=True,
            limit=_LINE_LIMIT,
        )
        run = _Run(process, command)
        self._run, self.address, self.port = run, address, port
        _running.add(self)
        assert process.stdout is not None and process.stderr is not None
        stderr_task = asyncio.create_task(self._pump(run, process.stderr, logging.ERROR))
        run.tasks.append(stderr_task)
        try:
            ready = await asyncio.wait_for(self._wait_ready(run), ready_timeout)
        except TimeoutError:
            self._logger.error(f"{self.simulator_name} was not ready after {ready_timeout} s")
            await self.stop()
            raise RuntimeError(
                f'Process "{shlex.join(command)}" was not ready after {ready_timeout} s.'
                f" Last output:{_quote(run.last)}"
            ) from None
        except BaseException:  # cancelled (Ctrl-C) while starting: leave nothing behind
            run.stopping = True
            _signal_group(run.pgid, signal.SIGKILL)
            for task in run.tasks:
                task.cancel()
            _running.discard(self)
            raise
        if not ready:
            code = await self._wait_exit_unready(run)
            raise RuntimeError(
                f'Process "{shlex.join(command)}" exited before it was ready. Exit code {code}.'
                f" Last output:{_quote(run.last)}"
            )
        run.ready = True
        run.tasks.append(asyncio.create_task(self._pump(run, process.stdout, logging.INFO)))
        run.tasks.append(asyncio.create_task(self._watch(run)))
        return process

    async def relaunch(
        self, sleep_time: float = 1, address: str = "localhost", port: int = 11345
    ) -> asyncio.subprocess.Process | None:
        """`stop`, wait ``sleep_time`` seconds, `launch_simulator` again."""
        await self.stop()
        await asyncio.sleep(sleep_time)
        return await self.launch_simulator(address=address, port=port)

    async def _wait_ready(self, run: _Run) -> bool:
        """Log the launch output until the ready line (True) or the end of stdout (False)."""
        stream = run.process.stdout
        assert stream is not None
        while True:
            line = await _read_line(stream)
            if line is None:
                return False
            run.last.append(line)
            if line:
                self._logger.info(f"[{self.simulator_name}-launch] {line}")
            if READY_STR in line:
                return True

    async def _wait_exit_unready(self, run: _Run) -> int:
        """The exit code of a simulator that closed its stdout before it was ready."""
        try:
            await asyncio.wait_for(run.process.wait(), STOP_TIMEOUT)
        except TimeoutError:  # stdout closed but still running: it can never report ready
            await self.stop()
        await _finish(run.tasks, _DRAIN_TIMEOUT)
        code = run.process.returncode
        assert code is not None
        _kill_leftovers(run.pgid)
        self._logger.error(f"Program {self.simulator_name} exited with code {code}")
        _running.discard(self)
        return code

    async def _pump(self, run: _Run, stream: asyncio.StreamReader, level: int) -> None:
        """Log each line of ``stream`` at ``level`` until it ends."""
        while (line := await _read_line(stream)) is not None:
            run.last.append(line)
            if not line:
                continue
            if not run.ready:
                line = f"[{self.simulator_name}-launch] {line}"
            self._logger.log(level, line)

    async def _watch(self, run: _Run) -> None:
        """Wait for the simulator to exit; log it and call the callback."""
        code = await run.process.wait()
        await _finish(run.tasks[:2], _DRAIN_TIMEOUT)  # the output it left in the pipes
        if not run.stopping:
            _kill_leftovers(run.pgid)
        level = logging.INFO if code == 0 or run.stopping else logging.ERROR
        self._logger.log(level, f"Program {self.simulator_name} exited with code {code}")
        if self._run is run:
            _running.discard(self)
        if not run.stopping and self._process_terminated_callback is not None:
            try:
                self._process_terminated_callback(run.process, code)
            except Exception:
                self._logger.exception("process_terminated_callback raised")

    # ---------------------------------------------------------------- stopping

    async def stop(self) -> int | None:
        """Stop the simulator and everything it started; returns its exit code.

        SIGTERM goes to its whole process group; after `STOP_TIMEOUT` seconds SIGKILL
        follows. The terminated callback is not called. Does nothing if none was launched.
        """
        run = self._run
        if run is None:
            return None
        run.stopping = True
        process = run.process
        deadline = time.monotonic() + STOP_TIMEOUT
        if process.returncode is None or _group_alive(run.pgid):
            self._logger.info("Terminating processes...")
            _signal_group(run.pgid, signal.SIGTERM)
        try:
            await asyncio.wait_for(process.wait(), STOP_TIMEOUT)
        except TimeoutError:
            self._logger.warning(
                f"{self.simulator_name} did not stop within {STOP_TIMEOUT:g} s; killing it"
            )
            _signal_group(run.pgid, signal.SIGKILL)
            await process.wait()
        while _group_alive(run.pgid) and time.monotonic() < deadline:  # its children
            await asyncio.sleep(0.02)
        if _group_alive(run.pgid):
            _signal_group(run.pgid, signal.SIGKILL)
        current = asyncio.current_task()
        await _finish([t for t in run.tasks if t is not current], _DRAIN_TIMEOUT + 0.5)
        _running.discard(self)
        return process.returncode

    def stop_sync(self, timeout: float = STOP_TIMEOUT) -> None:
        """Stop the simulator without an event loop (at exit, after Ctrl-C).

        Like `stop`, but it does not wait for the asyncio tasks reading the output.
        """
        run = self._run
        _running.discard(self)
        if run is None:
            return
        run.stopping = True
        if not _group_alive(run.pgid):
            return
        self._logger.info("Terminating processes...")
        _signal_group(run.pgid, signal.SIGTERM)
        deadline = time.monotonic() + timeout
        while _group_alive(run.pgid) and time.monotonic() < deadline:
            time.sleep(0.02)
        if _group_alive(run.pgid):
            self._logger.warning(f"{self.simulator_name} did not stop within {timeout:g} s")
            _signal_group(run.pgid, signal.SIGKILL)
        _release_transport(run.process)

    def __repr__(self) -> str:
        process = self.process
        running = process is not None and process.returncode is None
        state = f"running, pid {process.pid}" if running and process else "not running"
        return f"<DynamicSimSupervisor {self.simulator_name!r} {self.simulator_cmd[0]!r} {state}>"


async def stop_all() -> None:
    """Stop every simulator still running (call it before the event loop closes)."""
    await asyncio.gather(*(supervisor.stop() for supervisor in list(_running)))


def stop_all_sync() -> None:
    """Stop every simulator still running, without an event loop (at exit)."""
    for supervisor in list(_running):
        try:
            supervisor.stop_sync()
        except Exception as exc:  # at exit: keep stopping the others
            print(f"error stopping {supervisor!r}: {exc}", file=sys.stderr)


atexit.register(stop_all_sync)


# -------------------------------------------------------------------- helpers


def _kind_of(command: str) -> str | None:
    """'mujoco', 'mujoco-gui' or 'debug' for a known command name, None for any other."""
    name = os.path.basename(command)
    if name in _HEADLESS:
        return "mujoco"
    if name in _GUI:
        return "mujoco-gui"
    return _DEBUG if name == _DEBUG else None


def _absolute(path: str | os.PathLike[str] | None) -> str | None:
    return None if path is None else os.path.abspath(path)


def _host_ip(address: str) -> str:
    """The address simulators listen on: ``localhost`` (or nothing) means 127.0.0.1."""
    return "127.0.0.1" if address in ("", "localhost") else address


def _site_dirs() -> set[str]:
    dirs = [*site.getsitepackages(), site.getusersitepackages()]
    return {str(Path(d).resolve()) for d in dirs}


def _append_path(current: str | None, new: str) -> str:
    parts = [p for p in (current or "").split(os.pathsep) if p]
    return os.pathsep.join(parts if new in parts else [*parts, new])


def _prepend_path(current: str | None, new: str) -> str:
    parts = [p for p in (current or "").split(os.pathsep) if p and p != new]
    return os.pathsep.join([new, *parts])


def _quote(lines: Sequence[str]) -> str:
    shown = [line for line in lines if line]
    return "".join(f"\n  {line}" for line in shown) if shown else " (none)"


async def _read_line(stream: asyncio.StreamReader) -> str | None:
    """The next line without its line end; None at the end of the stream."""
    while True:
        try:
            raw = await stream.readline()
        except ValueError:  # a line over the limit: asyncio has dropped it, read on
            continue
        if not raw:
            return None
        return raw.decode("utf-8", errors="replace").rstrip()


async def _finish(tasks: Sequence[asyncio.Task[None]], timeout: float) -> None:
    """Let ``tasks`` end within ``timeout`` seconds, then cancel what is left."""
    pending = [t for t in tasks if not t.done()]
    if pending:
        _, late = await asyncio.wait(pending, timeout=timeout)
        for task in late:
            task.cancel()
        if late:
            await asyncio.wait(late)


def _release_transport(process: asyncio.subprocess.Process) -> None:
    """Close the pipes of a stopped process whose event loop is already closed.

    Otherwise asyncio closes them when the process object is garbage collected, and fails
    there with "Event loop is closed". Best effort: this reaches into asyncio's transports.
    """
    transport = getattr(process, "_transport", None)
    loop = getattr(transport, "_loop", None)
    if transport is None or loop is None or not loop.is_closed():
        return
    with contextlib.suppress(Exception):
        for protocol in transport._pipes.values():
            pipe = getattr(protocol, "pipe", None)
            if pipe is not None and getattr(pipe, "_pipe", None) is not None:
                pipe._closing = True
                pipe._pipe.close()
                pipe._pipe = None
        transport._proc.poll()  # reaped already: lets Popen record that it ended
        transport._closed = True


def _signal_group(pgid: int, sig: int) -> None:
    with contextlib.suppress(ProcessLookupError, PermissionError):
        os.killpg(pgid, sig)


def _kill_leftovers(pgid: int) -> None:
    """Terminate what a simulator that exited by itself left running in its group."""
    if _group_alive(pgid):
        _signal_group(pgid, signal.SIGTERM)


def _group_alive(pgid: int) -> bool:
    """Whether process group ``pgid`` has a member that is not a zombie.

    On Linux /proc is read, because zombies (which a container's init may never reap) count
    for ``killpg(pgid, 0)``; elsewhere that signal-0 test is used.
    """
    if sys.platform.startswith("linux") and os.path.isdir("/proc/self"):
        with os.scandir("/proc") as entries:
            for entry in entries:
                if entry.name.isdigit() and _live_in_group(entry.name, pgid):
                    return True
        return False
    try:
        os.killpg(pgid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def _live_in_group(pid: str, pgid: int) -> bool:
    """Whether /proc says process ``pid`` is in group ``pgid`` and not a zombie."""
    try:
        with open(f"/proc/{pid}/stat", "rb") as stat:
            fields = stat.read().rsplit(b")", 1)[1].split()  # after "pid (comm)"
    except (OSError, IndexError):
        return False
    # fields: state ppid pgrp ...
    return len(fields) > 2 and int(fields[2]) == pgid and fields[0] not in (b"Z", b"X")
