"""Revolve's launcher, ``./revolve.py [options] --manager FILE.py`` (also ``revolve run``).

As in Revolve, the options are those of `pyrevolve.parser` and, checked in this order:

* ``--test-robot ROBOT.yaml`` simulates that robot alone (``revolve robot simulate``);
* ``--manager FILE.py`` imports FILE (its folder and the working directory go on
  `sys.path`, so its own imports work) and runs its ``async def run()``, which reads the same
  options with ``parser.parse_args()`` and usually starts its simulators itself;
* otherwise the simulator is started on ``--world`` and ``--port-start`` ("SIMULATOR
  STARTED") and runs until Ctrl-C or until it exits; ``--simulator-cmd=debug`` starts nothing.

``STARTING`` and ``FINISHED`` are printed around the run. Ctrl-C prints "Got CtrlC, shutting
down.", a connection reset "Got disconnect / connection reset - shutting down."; both exit 0
once every simulator the run started is stopped, except that a Ctrl-C that stops an experiment
an `ExperimentManagement` started or resumed records it as interrupted (``status.txt``;
finished when the manager returns), prints one line saying how to resume it and exits 130. A
manager that raises exits 1 with the traceback; a missing manager file or a bad option exits 2.
"""

from __future__ import annotations

import asyncio
import contextlib
import errno
import importlib.util
import inspect
import itertools
import os
import shlex
import sys
import traceback
from collections.abc import Iterator, Sequence
from pathlib import Path
from types import ModuleType
from typing import Any

from .config import parser
from .gazebo.manage.world import ADDRESS_VARIABLE
from .util.supervisor.supervisor_multi import DynamicSimSupervisor, stop_all, stop_all_sync

__all__ = ["LauncherError", "load_manager", "main"]

EXIT_OK = 0
EXIT_FAILED = 1
EXIT_USAGE = 2
EXIT_INTERRUPTED = 130

_CTRL_C = "Got CtrlC, shutting down."
_RESET = "Got disconnect / connection reset - shutting down."
_names = itertools.count(1)


class LauncherError(Exception):
    """A manager file that cannot be run (missing, no ``run()``); exit status 2."""


def main(argv: Sequence[str] | None = None, prog: str | None = None) -> int:
    """Run the launcher with ``argv`` (default ``sys.argv[1:]``); returns the exit status.

    While it runs, `sys.argv` holds ``argv``, so the manager's ``parser.parse_args()`` sees
    the same options. ``prog`` names the program in usage messages.
    """
    args = sys.argv[1:] if argv is None else [str(a) for a in argv]
    with _program_name(prog), _argv(args):
        try:
            settings = parser.parse_args(args)
        except SystemExit as exc:  # --help or a bad option
            return _exit_code(exc)
        print("STARTING", flush=True)
        # `WorldManager.create()` without an address (tutorial 2) then reaches this run's
        # simulator on --port-start, which is Revolve's 11345 by default
        os.environ.setdefault(ADDRESS_VARIABLE, f"127.0.0.1:{settings.port_start}")
        try:
            code = asyncio.run(_run(settings))
            if code == EXIT_OK and "pyrevolve.experiment_management" in sys.modules:
                sys.modules["pyrevolve.experiment_management"].finish_experiments()
        except KeyboardInterrupt:
            print(_CTRL_C, flush=True)
            code = EXIT_OK
            if "pyrevolve.experiment_management" in sys.modules:  # the manager used it
                program = prog.split() if prog else [sys.argv[0]]
                command = shlex.join([*program, *args])
                for line in sys.modules["pyrevolve.experiment_management"].interrupt_experiments(
                    command
                ):
                    print(line, file=sys.stderr, flush=True)
                    code = EXIT_INTERRUPTED
        except ConnectionResetError:
            print(_RESET, flush=True)
            code = EXIT_OK
        except LauncherError as exc:
            print(f"error: {exc}", file=sys.stderr, flush=True)
            code = EXIT_USAGE
        except SystemExit as exc:  # the manager called sys.exit() or its parsing failed
            code = _exit_code(exc)
        except Exception:
            traceback.print_exc()
            code = EXIT_FAILED
        finally:
            stop_all_sync()  # normally a no-op: _run stops them inside the loop
        print("FINISHED", flush=True)
        return code


async def _run(settings: Any) -> int:
    """The body of the run, inside the event loop; stops all simulators before returning."""
    loop = asyncio.get_running_loop()
    task = asyncio.current_task()
    reset: list[BaseException] = []

    def on_error(loop: asyncio.AbstractEventLoop, context: dict[str, Any]) -> None:
        exc = context.get("exception")
        if isinstance(exc, ConnectionResetError):  # e.g. in a reader task: end the run
            reset.append(exc)
            if task is not None:
                task.cancel()
        elif isinstance(exc, OSError) and exc.errno == errno.EBADF:  # Revolve ignored these
            print(f"ignored: {exc}", file=sys.stderr, flush=True)
        else:
            loop.default_exception_handler(context)

    loop.set_exception_handler(on_error)
    try:
        if settings.test_robot is not None:
            return _test_robot(settings)
        if settings.test_robot_collision is not None:
            raise LauncherError(
                "--test-robot-collision is not available here; `revolve robot check FILE` "
                "loads and compiles a robot"
            )
        if settings.manager is not None:
            await _run_manager(settings.manager)
            return EXIT_OK
        return await _run_simulator(settings)
    except asyncio.CancelledError:
        if not reset:
            raise
        raise ConnectionResetError(str(reset[0])) from reset[0]
    finally:
        await stop_all()


async def _run_manager(path: str) -> None:
    run = getattr(load_manager(path), "run", None)
    if not callable(run):
        raise LauncherError(f"{path} has no run() function")
    result = run()
    if inspect.isawaitable(result):
        await result


async def _run_simulator(settings: Any) -> int:
    """Revolve's only_gazebo: start the simulator and keep it running."""
    if settings.simulator_cmd == "debug":
        print(
            "--simulator-cmd=debug: nothing to launch (start a simulator yourself and give "
            "--manager FILE.py)",
            flush=True,
        )
        return EXIT_OK
    supervisor = DynamicSimSupervisor(
        world_file=settings.world,
        simulator_cmd=settings.simulator_cmd,
        simulator_args=["--verbose"],
        models_dir_path="models" if os.path.isdir("models") else None,
        simulator_name="simulator",
    )
    process = await supervisor.launch_simulator(port=settings.port_start)
    print("SIMULATOR STARTED", flush=True)
    if process is None:
        return EXIT_OK
    code = await process.wait()
    return EXIT_OK if code == 0 else EXIT_FAILED


def _test_robot(settings: Any) -> int:
    from .cli import main as cli_main

    command = ["robot", "simulate", settings.test_robot]
    if os.path.exists(settings.world):
        command += ["--world", settings.world]
    return cli_main([*command, "--duration", str(settings.evaluation_time)])


def load_manager(path: str | os.PathLike[str]) -> ModuleType:
    """Import the manager file at ``path`` as a module (not as ``__main__``).

    Its folder and the working directory are put at the front of `sys.path` first, so the
    manager can import its neighbours and the project's packages.
    """
    file = Path(path)
    if not file.is_file():
        raise LauncherError(f"manager file not found: {path}")
    for index, folder in enumerate((str(file.resolve().parent), os.getcwd())):
        if folder not in sys.path:
            sys.path.insert(index, folder)
    name = file.stem
    if not name.isidentifier() or name in sys.modules:
        name = f"_revolve_manager_{next(_names)}"
    spec = importlib.util.spec_from_file_location(name, file)
    if spec is None or spec.loader is None:
        raise LauncherError(f"cannot import {path} (is it a .py file?)")
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    try:
        spec.loader.exec_module(module)
    except BaseException:
        sys.modules.pop(name, None)
        raise
    return module


@contextlib.contextmanager
def _argv(args: list[str]) -> Iterator[None]:
    saved = sys.argv
    sys.argv = [saved[0] if saved else "revolve.py", *args]
    try:
        yield
    finally:
        sys.argv = saved


@contextlib.contextmanager
def _program_name(prog: str | None) -> Iterator[None]:
    saved = parser.prog
    if prog is not None:
        parser.prog = prog
    try:
        yield
    finally:
        parser.prog = saved


def _exit_code(exc: SystemExit) -> int:
    if exc.code is None:
        return EXIT_OK
    if isinstance(exc.code, int):
        return exc.code
    print(exc.code, file=sys.stderr)
    return EXIT_FAILED
