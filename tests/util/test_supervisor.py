"""DynamicSimSupervisor against a fake simulator script (fast), and once against the real one."""

from __future__ import annotations

import asyncio
import logging
import os
import signal
import socket
import sys
import textwrap
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest

from pyrevolve.util.supervisor.supervisor_multi import (
    DynamicSimSupervisor,
    stop_all_sync,
)

ROOT = Path(__file__).resolve().parents[2]

FAKE_SIMULATOR = textwrap.dedent(
    """
    import os, subprocess, sys, time
    args = sys.argv[1:]
    mode = args[args.index("--mode") + 1] if "--mode" in args else "ready"
    print("Fake multi-robot simulator, version 0", flush=True)
    print("argv " + " ".join(args), flush=True)
    print("model-path " + os.environ.get("GAZEBO_MODEL_PATH", ""), flush=True)
    print("launch warning", file=sys.stderr, flush=True)
    if mode == "exit3":
        print("error: no such world", flush=True)
        sys.exit(3)
    if mode == "child":
        child = subprocess.Popen(["sleep", "60"])
        print(f"child {child.pid}", flush=True)
    if mode == "silent":
        time.sleep(60)
    print("World plugin loaded.", flush=True)
    print("running", flush=True)
    print("running on stderr", file=sys.stderr, flush=True)
    time.sleep(60)
    """
)


def alive(pid: int) -> bool:
    """Whether ``pid`` runs (a zombie, which this container's init may not reap, does not)."""
    try:
        with open(f"/proc/{pid}/stat", "rb") as stat:
            return stat.read().rsplit(b")", 1)[1].split()[0] not in (b"Z", b"X")
    except FileNotFoundError:
        return False
    except OSError:
        try:
            os.kill(pid, 0)
        except ProcessLookupError:
            return False
        return True


@pytest.fixture
def fake(tmp_path: Path) -> Path:
    script = tmp_path / "fake_simulator.py"
    script.write_text(FAKE_SIMULATOR)
    return script


@pytest.fixture
def world(tmp_path: Path) -> Path:
    path = tmp_path / "plane.world"
    path.write_text("<sdf version='1.6'><world name='default'/></sdf>")
    return path


@pytest.fixture
def make(fake: Path, world: Path) -> Iterator[Callable[..., DynamicSimSupervisor]]:
    """Build supervisors running the fake; whatever they started is stopped afterwards."""
    made: list[DynamicSimSupervisor] = []

    def build(*mode: str, **kwargs: object) -> DynamicSimSupervisor:
        kwargs.setdefault("simulator_cmd", [sys.executable, str(fake)])
        kwargs.setdefault("simulator_args", ["--verbose", *(["--mode", *mode] if mode else [])])
        kwargs.setdefault("simulator_name", "fake")
        supervisor = DynamicSimSupervisor(world_file=str(world), **kwargs)  # type: ignore[arg-type]
        made.append(supervisor)
        return supervisor

    yield build
    for supervisor in made:
        supervisor.stop_sync()


def messages(caplog: pytest.LogCaptureFixture, name: str, level: int | None = None) -> list[str]:
    return [
        r.getMessage()
        for r in caplog.records
        if r.name == name and (level is None or r.levelno == level)
    ]


async def until(condition: Callable[[], bool], timeout: float = 3.0) -> None:
    loop = asyncio.get_running_loop()
    end = loop.time() + timeout
    while not condition():
        assert loop.time() < end, "timed out"
        await asyncio.sleep(0.02)


def output_value(supervisor: DynamicSimSupervisor, key: str) -> str:
    return next(line for line in supervisor.last_output if line.startswith(key + " "))[
        len(key) + 1 :
    ]


def test_launch_waits_for_ready_line_then_pumps_output(
    make: Callable[..., DynamicSimSupervisor],
    world: Path,
    tmp_path: Path,
    caplog: pytest.LogCaptureFixture,
) -> None:
    caplog.set_level(logging.DEBUG)
    models = tmp_path / "models"
    supervisor = make(models_dir_path=models)

    async def scenario() -> int | None:
        process = await supervisor.launch_simulator(port=12001)
        assert process is not None and supervisor.is_running
        launch = messages(caplog, "fake", logging.INFO)
        assert "[fake-launch] Fake multi-robot simulator, version 0" in launch
        assert launch[-1] == "[fake-launch] World plugin loaded."
        # stderr is read alongside stdout: this line may come before or after the ready one
        await until(lambda: any(m.endswith("launch warning") for m in messages(caplog, "fake")))
        await until(lambda: "running on stderr" in messages(caplog, "fake", logging.ERROR))
        await until(lambda: "running" in messages(caplog, "fake", logging.INFO))
        return await supervisor.stop()

    assert asyncio.run(scenario()) == -signal.SIGTERM
    assert not supervisor.is_running
    argv = output_value(supervisor, "argv").split()
    assert argv == [
        str(world),
        "--port",
        "12001",
        "--host",
        "127.0.0.1",
        "--exit-with-parent",
        "--verbose",
        "--model-path",
        str(models),
    ]
    created = messages(caplog, "fake")[0]
    assert created.startswith("Created Supervisor with:")
    assert f"- world file: {world}" in created
    assert f"- GAZEBO_MODEL_PATH: {models}" in created
    assert "Program fake exited with code -15" in messages(caplog, "fake", logging.INFO)


def test_exit_before_ready_raises_with_code_and_output(
    make: Callable[..., DynamicSimSupervisor], caplog: pytest.LogCaptureFixture
) -> None:
    supervisor = make("exit3")
    with pytest.raises(RuntimeError) as info:
        asyncio.run(supervisor.launch_simulator(port=12002))
    text = str(info.value)
    assert "exited before it was ready. Exit code 3." in text
    assert "error: no such world" in text and "launch warning" in text
    assert str(sys.executable) in text
    assert not supervisor.is_running
    assert "Program fake exited with code 3" in messages(caplog, "fake", logging.ERROR)


def test_not_ready_in_time_is_stopped(make: Callable[..., DynamicSimSupervisor]) -> None:
    supervisor = make("silent")

    async def scenario() -> None:
        with pytest.raises(RuntimeError, match=r"was not ready after 0\.3 s"):
            await supervisor.launch_simulator(port=12003, ready_timeout=0.3)

    asyncio.run(scenario())
    assert supervisor.process is not None and not alive(supervisor.process.pid)


def test_callback_when_killed_from_outside(
    make: Callable[..., DynamicSimSupervisor], caplog: pytest.LogCaptureFixture
) -> None:
    calls: list[tuple[object, int]] = []
    supervisor = make(process_terminated_callback=lambda p, code: calls.append((p, code)))

    async def scenario() -> None:
        process = await supervisor.launch_simulator(port=12004)
        assert process is not None
        os.kill(process.pid, signal.SIGKILL)
        await until(lambda: bool(calls))
        assert calls == [(process, -signal.SIGKILL)]

    asyncio.run(scenario())
    assert "Program fake exited with code -9" in messages(caplog, "fake", logging.ERROR)


def test_stop_does_not_call_callback_and_kills_children(
    make: Callable[..., DynamicSimSupervisor],
) -> None:
    calls: list[int] = []
    supervisor = make("child", process_terminated_callback=lambda p, code: calls.append(code))

    async def scenario() -> int:
        await supervisor.launch_simulator(port=12005)
        child = int(output_value(supervisor, "child"))
        assert alive(child)
        await supervisor.stop()
        await asyncio.sleep(0.05)  # a callback, if any, would have run by now
        return child

    child = asyncio.run(scenario())
    assert not alive(child)
    assert calls == []


def test_relaunch_starts_a_new_process(make: Callable[..., DynamicSimSupervisor]) -> None:
    supervisor = make()

    async def scenario() -> tuple[int, int]:
        first = await supervisor.launch_simulator(port=12006)
        second = await supervisor.relaunch(sleep_time=0, port=12006)
        assert first is not None and second is not None
        assert supervisor.is_running and supervisor.process is second
        with pytest.raises(RuntimeError, match="already running"):
            await supervisor.launch_simulator(port=12006)
        await supervisor.stop()
        return first.pid, second.pid

    first, second = asyncio.run(scenario())
    assert first != second and not alive(first) and not alive(second)


def test_two_supervisors_side_by_side(make: Callable[..., DynamicSimSupervisor]) -> None:
    one, two = make(simulator_name="fake_0"), make(simulator_name="fake_1")

    async def scenario() -> None:
        await asyncio.gather(one.launch_simulator(port=12010), one_after(two, 12011))
        assert one.is_running and two.is_running
        assert one.procs["fake_0"].pid != two.procs["fake_1"].pid
        await asyncio.gather(one.stop(), two.stop())

    async def one_after(supervisor: DynamicSimSupervisor, port: int) -> None:
        await supervisor.launch_simulator(port=port)

    asyncio.run(scenario())
    assert "--port 12010" in output_value(one, "argv")
    assert "--port 12011" in output_value(two, "argv")
    assert not one.is_running and not two.is_running


def test_model_path_reaches_the_child_environment(
    make: Callable[..., DynamicSimSupervisor], tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("GAZEBO_MODEL_PATH", "/existing/models")
    monkeypatch.delenv("GAZEBO_PLUGIN_PATH", raising=False)
    supervisor = make(models_dir_path=tmp_path / "models", plugins_dir_path="build/lib")

    async def scenario() -> None:
        await supervisor.launch_simulator(port=12012)
        await supervisor.stop()

    asyncio.run(scenario())
    expected = f"/existing/models{os.pathsep}{tmp_path / 'models'}"
    assert output_value(supervisor, "model-path") == expected
    env = supervisor.simulator_environment("localhost", 12012)
    assert env["GAZEBO_PLUGIN_PATH"] == os.path.abspath("build/lib")
    assert env["GAZEBO_MASTER_URI"] == "http://localhost:12012"
    assert os.environ["GAZEBO_MODEL_PATH"] == "/existing/models"  # ours is left alone


def test_stop_all_sync_without_a_loop(make: Callable[..., DynamicSimSupervisor]) -> None:
    supervisor = make("child")

    async def scenario() -> int:
        await supervisor.launch_simulator(port=12013)
        return int(output_value(supervisor, "child"))

    child = asyncio.run(scenario())  # the loop is gone; the simulator still runs
    assert supervisor.process is not None and alive(supervisor.process.pid) and alive(child)
    stop_all_sync()
    assert not alive(supervisor.process.pid) and not alive(child)


def test_simulator_commands(world: Path, tmp_path: Path, caplog: pytest.LogCaptureFixture) -> None:
    server = [sys.executable, "-m", "pyrevolve.server", str(world)]
    options = ["--port", "11400", "--host", "127.0.0.1", "--exit-with-parent"]

    headless = DynamicSimSupervisor(str(world), simulator_cmd="mujoco")
    assert headless.simulator_command(port=11400) == [*server, *options, "-u"]
    assert headless.simulator_args == ["-u"]
    assert headless.output_directory == "output"
    assert len(headless.restore_directory) == 14  # a YYYYmmddHHMMSS time stamp

    caplog.clear()
    gazebo = DynamicSimSupervisor(
        str(world), simulator_cmd=["gazebo", "--realtime"], simulator_args=["--verbose"]
    )
    assert gazebo.simulator_command("localhost", 11400) == [
        *server,
        *options,
        "--realtime",
        "--verbose",
        "--gui",
    ]
    notices = [m for m in messages(caplog, "simulator") if "MuJoCo" in m]
    assert len(notices) == 1 and "'gazebo'" in notices[0] and "with the viewer" in notices[0]

    gzserver = DynamicSimSupervisor(str(world), simulator_args=[])
    assert gzserver.simulator_command(port=11400) == [*server, *options]
    gui = DynamicSimSupervisor(str(world), simulator_cmd="mujoco-gui", simulator_args=[])
    assert gui.simulator_command(port=11400)[-1] == "--gui"

    # a snapshot in output/restore is loaded instead of the world
    snapshot = tmp_path / "out" / "r1" / "snapshot.world"
    snapshot.parent.mkdir(parents=True)
    snapshot.write_text("<sdf/>")
    restored = DynamicSimSupervisor(
        str(world), output_directory=tmp_path / "out", restore_directory="r1"
    )
    assert restored.current_world_file() == str(snapshot)

    # a world name that is not a file goes through unchanged
    assert DynamicSimSupervisor("default").simulator_command()[3] == "default"


def test_debug_launches_nothing(world: Path) -> None:
    supervisor = DynamicSimSupervisor(str(world), simulator_cmd="debug")
    assert asyncio.run(supervisor.launch_simulator(port=11400)) is None
    assert supervisor.process is None and not supervisor.is_running


def _free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return int(sock.getsockname()[1])


@pytest.mark.skipif(
    not (ROOT / "src" / "pyrevolve" / "server" / "__main__.py").exists(),
    reason="the simulator server is not there yet",
)
def test_real_simulator_starts_and_stops() -> None:
    port = _free_port()
    supervisor = DynamicSimSupervisor(str(ROOT / "worlds" / "plane.world"), simulator_cmd="mujoco")

    async def scenario() -> None:
        try:
            await supervisor.launch_simulator(port=port, ready_timeout=30)
            _, writer = await asyncio.open_connection("127.0.0.1", port)
            writer.close()
            await writer.wait_closed()
        finally:
            await supervisor.stop()

    try:
        asyncio.run(scenario())
    finally:
        supervisor.stop_sync()
    assert supervisor.process is not None and not alive(supervisor.process.pid)
