"""The dashboard as a child process of a run (``revolve evolve --dashboard``): it starts once
the run's database exists, its URL is read from its first line, and it stops with the run's
command (SIGTERM, then SIGKILL)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

from ..errors import RevolveError

__all__ = ["DashboardProcess"]

_LINE = "dashboard: "


class DashboardProcess:
    """`revolve dashboard OUTPUT_DIR` in a process of its own (a session of its own too, so
    the terminal's Ctrl-C reaches the run, which then stops the dashboard)."""

    def __init__(
        self, output_dir: Path, *, database: str = "", host: str = "127.0.0.1", port: int = 8000
    ) -> None:
        env = dict(os.environ)
        if database:  # in the environment, not in argv where other users could read it
            env["REVOLVE_DATABASE"] = database
        self._process = subprocess.Popen(
            [
                sys.executable,
                "-m",
                "pyrevolve.cli",
                "dashboard",
                str(output_dir),
                "--host",
                host,
                "--port",
                str(port),
                "--exit-with-parent",  # even if the run is killed, the dashboard goes with it
            ],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            stdin=subprocess.DEVNULL,
            text=True,
            env=env,
            start_new_session=True,
        )
        assert self._process.stdout is not None and self._process.stderr is not None
        first = self._process.stdout.readline()
        if not first.startswith(_LINE):
            self._process.wait()
            lines = [*first.splitlines(), *self._process.stderr.read().splitlines()]
            problem = next((line for line in lines if line.startswith("error: ")), "it exited")
            raise RevolveError(f"the dashboard did not start: {problem.removeprefix('error: ')}")
        self.url: str = first.removeprefix(_LINE).split()[0]

    def stop(self) -> None:
        """Stop it (calling it again does nothing)."""
        if self._process.poll() is None:
            self._process.terminate()
            try:
                self._process.wait(5)
            except subprocess.TimeoutExpired:
                self._process.kill()
                self._process.wait()
        for stream in (self._process.stdout, self._process.stderr):
            if stream is not None:
                stream.close()

    def wait(self) -> int:
        """Wait until it ends (its exit status)."""
        return self._process.wait()
