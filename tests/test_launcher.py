"""revolve.py / `revolve run`: Revolve's launcher, with tiny manager files and a fake simulator."""

from __future__ import annotations

import itertools
import os
import signal
import subprocess
import sys
import textwrap
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest

from pyrevolve import launcher
from pyrevolve.cli import main as cli_main
from pyrevolve.util.supervisor import supervisor_multi

ROOT = Path(__file__).resolve().parents[1]
_count = itertools.count()

FAKE_SIMULATOR = textwrap.dedent(
    """
    import sys, time
    print("Fake simulator", flush=True)
    print("World plugin loaded.", flush=True)
    args = sys.argv[1:]
    time.sleep(float(args[args.index("--lifetime") + 1]) if "--lifetime" in args else 60)
    """
)


@pytest.fixture
def manager(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator[Callable[[str], Path]]:
    """Write a manager file (a unique module name each); sys.path and sys.modules restored."""
    monkeypatch.setattr(sys, "path", list(sys.path))
    names: list[str] = []

    def write(body: str) -> Path:
        name = f"manager_{os.getpid()}_{next(_count)}"
        names.append(name)
        path = tmp_path / f"{name}.py"
        path.write_text(textwrap.dedent(body))
        return path

    yield write
    for name in names:
        sys.modules.pop(name, None)
    supervisor_multi.stop_all_sync()


@pytest.fixture
def fake(tmp_path: Path) -> Path:
    script = tmp_path / "fake_simulator.py"
    script.write_text(FAKE_SIMULATOR)
    return script


def test_manager_run_sees_the_options(
    manager: Callable[[str], Path], capsys: pytest.CaptureFixture[str]
) -> None:
    path = manager(
        """
        import sys
        from pyrevolve import parser

        if __name__ == "__main__":
            raise SystemExit("imported as __main__")

        async def run():
            settings = parser.parse_args()
            print("manager", settings.evaluation_time, settings.n_cores, settings.simulator_cmd)
            print("argv", sys.argv[1:])
        """
    )
    argv = [
        "--manager",
        str(path),
        "--evaluation-time",
        "12",
        "--n-cores=3",
        "--simulator-cmd=debug",
    ]
    saved = list(sys.argv)
    assert launcher.main(argv) == 0
    assert sys.argv == saved
    out = capsys.readouterr().out.splitlines()
    assert out[0] == "STARTING" and out[-1] == "FINISHED"
    assert "manager 12.0 3 debug" in out
    assert f"argv {argv}" in out


def test_manager_imports_its_neighbours(
    manager: Callable[[str], Path], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    helper = f"helper_{os.getpid()}"
    (tmp_path / f"{helper}.py").write_text("VALUE = 42\n")
    path = manager(
        f"""
        import {helper}

        def run():  # a plain function works too
            print("value", {helper}.VALUE)
        """
    )
    try:
        assert launcher.main(["--manager", str(path)]) == 0
    finally:
        sys.modules.pop(helper, None)
    assert "value 42" in capsys.readouterr().out


def test_manager_failures(
    manager: Callable[[str], Path], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    raising = manager("async def run():\n    raise ValueError('broken manager')\n")
    assert launcher.main(["--manager", str(raising)]) == 1
    assert "ValueError: broken manager" in capsys.readouterr().err

    no_run = manager("X = 1\n")
    assert launcher.main(["--manager", str(no_run)]) == 2
    assert "has no run() function" in capsys.readouterr().err

    assert launcher.main(["--manager", str(tmp_path / "missing.py")]) == 2
    assert "manager file not found" in capsys.readouterr().err

    assert launcher.main(["--simulator-cmd", "ode"]) == 2
    assert "invalid choice: 'ode'" in capsys.readouterr().err


def test_connection_reset_ends_the_run_quietly(
    manager: Callable[[str], Path], capsys: pytest.CaptureFixture[str]
) -> None:
    direct = manager("async def run():\n    raise ConnectionResetError('peer gone')\n")
    assert launcher.main(["--manager", str(direct)]) == 0
    assert "Got disconnect / connection reset - shutting down." in capsys.readouterr().out

    background = manager(
        """
        import asyncio

        async def reader():
            raise ConnectionResetError("peer gone")

        async def run():
            asyncio.ensure_future(reader())  # never awaited: reaches the loop's handler
            await asyncio.sleep(10)
        """
    )
    assert launcher.main(["--manager", str(background)]) == 0
    out = capsys.readouterr().out
    assert "Got disconnect / connection reset - shutting down." in out
    assert out.rstrip().endswith("FINISHED")


def test_debug_without_manager_launches_nothing(capsys: pytest.CaptureFixture[str]) -> None:
    assert launcher.main(["--simulator-cmd=debug"]) == 0
    assert "nothing to launch" in capsys.readouterr().out
    assert not supervisor_multi._running


def test_without_manager_the_simulator_runs(
    fake: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    made: list[supervisor_multi.DynamicSimSupervisor] = []

    def with_fake(**kwargs: object) -> supervisor_multi.DynamicSimSupervisor:
        assert kwargs["simulator_cmd"] == "mujoco" and kwargs["world_file"] == "my.world"
        kwargs.update(
            simulator_cmd=[sys.executable, str(fake)], simulator_args=["--lifetime", "0.2"]
        )
        made.append(supervisor_multi.DynamicSimSupervisor(**kwargs))  # type: ignore[arg-type]
        return made[-1]

    monkeypatch.setattr(launcher, "DynamicSimSupervisor", with_fake)
    try:
        assert launcher.main(["--world", "my.world", "--port-start", "12100"]) == 0
    finally:
        for supervisor in made:
            supervisor.stop_sync()
    out = capsys.readouterr().out
    assert "[simulator-launch] World plugin loaded." in out
    assert "SIMULATOR STARTED" in out
    assert made[0].port == 12100 and not made[0].is_running


def test_revolve_run_command(
    manager: Callable[[str], Path], capsys: pytest.CaptureFixture[str]
) -> None:
    path = manager(
        """
        from pyrevolve import parser

        async def run():
            print("cores", parser.parse_args().n_cores)
        """
    )
    assert cli_main(["run", "--manager", str(path), "--n-cores", "4"]) == 0
    assert "cores 4" in capsys.readouterr().out
    assert cli_main(["run", "--no-such-option"]) == 2
    assert "revolve run: error: unrecognized arguments: --no-such-option" in capsys.readouterr().err


def _alive(pid: int) -> bool:
    try:
        with open(f"/proc/{pid}/stat", "rb") as stat:
            return stat.read().rsplit(b")", 1)[1].split()[0] not in (b"Z", b"X")
    except FileNotFoundError:
        return False


def test_ctrl_c_stops_the_simulators(tmp_path: Path, fake: Path) -> None:
    path = tmp_path / "sleepy_manager.py"
    path.write_text(
        textwrap.dedent(
            f"""
            import asyncio, sys
            from pyrevolve.util.supervisor.supervisor_multi import DynamicSimSupervisor

            async def run():
                supervisor = DynamicSimSupervisor(
                    "plane.world", simulator_cmd=[sys.executable, {str(fake)!r}]
                )
                process = await supervisor.launch_simulator(port=12101)
                print("READY", process.pid, flush=True)
                await asyncio.sleep(60)
            """
        )
    )
    command = [sys.executable, str(ROOT / "revolve.py"), "--manager", str(path)]
    proc = subprocess.Popen(
        command, cwd=tmp_path, stdout=subprocess.PIPE, text=True, start_new_session=True
    )
    try:
        assert proc.stdout is not None
        simulator = None
        for line in proc.stdout:
            if line.startswith("READY"):
                simulator = int(line.split()[1])
                break
        assert simulator is not None and _alive(simulator)
        proc.send_signal(signal.SIGINT)
        out, _ = proc.communicate(timeout=10)
        assert proc.returncode == 0
        assert "Got CtrlC, shutting down." in out and out.rstrip().endswith("FINISHED")
        assert not _alive(simulator)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
