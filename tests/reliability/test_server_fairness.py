"""One client cannot block the others: a long ``step`` runs in chunks with the other clients
served between them (and gives bitwise the same state as one long step); the world loop
survives an exception, and a loop that keeps failing makes the server exit and say why."""

from __future__ import annotations

import asyncio
import time
from collections.abc import Iterator

import numpy as np
import pytest
from reliability_support import ROOT, Connection, Simulator, start_server

from pyrevolve.revolve_bot import RevolveBot
from pyrevolve.SDF.math import Pose, Vector3
from pyrevolve.server import SimulatorServer
from pyrevolve.server import simulator as simulator_module
from pyrevolve.simulation.world import World

WORLD = ROOT / "worlds" / "plane.world"
MODELS = ROOT / "models"
SPIDER = ROOT / "experiments" / "examples" / "yaml" / "spider.yaml"


@pytest.fixture(scope="module")
def paused_server() -> Iterator[Simulator]:
    sim = start_server("-u")
    try:
        yield sim
    finally:
        sim.stop()


def run(coro):  # type: ignore[no-untyped-def]
    return asyncio.run(asyncio.wait_for(coro, 120))


def test_a_ping_is_answered_within_100_ms_while_another_client_steps_200000_steps(
    paused_server: Simulator,
) -> None:
    async def scenario() -> None:
        stepper = await Connection.open(paused_server.port)
        pinger = await Connection.open(paused_server.port)
        t0 = (await pinger.request("ping"))["time"]
        started = time.perf_counter()
        step = asyncio.create_task(stepper.request("step", timeout=100, data=200_000))
        latencies, clocks = [], []
        while not step.done():
            sent = time.perf_counter()
            reply = await pinger.request("ping")
            latencies.append(time.perf_counter() - sent)
            clocks.append(reply["time"])
            await asyncio.sleep(0.01)
        duration = time.perf_counter() - started
        reply = await step
        assert reply["ok"]
        assert reply["time"] == pytest.approx(t0 + 200_000 * 0.005, abs=1e-6)
        # pings were served all along, and saw the clock advance during the step
        assert len(latencies) >= 10, (len(latencies), duration)
        assert max(latencies) < 0.100, sorted(latencies)[-5:]
        assert clocks == sorted(clocks) and t0 < clocks[len(clocks) // 2] < reply["time"]
        await stepper.close()
        await pinger.close()

    run(scenario())


def _spider_world() -> World:
    world = World(WORLD, model_path=[MODELS])
    bot = RevolveBot()
    bot.load_file(SPIDER)
    world.insert_model(bot.to_sdf_model(update_rate=8.0), Pose(Vector3(0, 0, 0.05)))
    return world


def test_a_chunked_step_is_bitwise_one_long_step(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(simulator_module, "_CHUNK_WALL", 0.0002)  # many small chunks
    reference, served = _spider_world(), _spider_world()
    reference.step(3000)
    chunks: list[int] = []
    lines: list[str] = []

    async def scenario() -> None:
        server = SimulatorServer(served, port=0, paused=True, log=lines.append)
        timed_step = server._timed_step

        def counting(k: int) -> list[str]:
            chunks.append(k)
            return timed_step(k)

        server._timed_step = counting  # type: ignore[method-assign]
        await server.start()
        assert server.port != 0
        conn = await Connection.open(server.port)
        reply = await conn.request("step", data=3000)
        assert reply["ok"] and reply["time"] == pytest.approx(3000 * 0.005)
        await conn.close()
        await server.close()

    run(scenario())
    assert len(chunks) > 3 and sum(chunks) == 3000
    for array in ("qpos", "qvel", "act", "qacc_warmstart", "ctrl"):
        a, b = getattr(reference.data, array), getattr(served.data, array)
        assert a.tobytes() == b.tobytes(), array
    assert reference.data.time == served.data.time


def test_the_world_loop_logs_an_exception_and_goes_on() -> None:
    world = World(WORLD, model_path=[MODELS])
    lines: list[str] = []
    failures = {"n": 0}

    def fails_twice(w: World) -> None:
        if failures["n"] < 2:
            failures["n"] += 1
            raise RuntimeError("a callback went wrong")

    world.add_callback(fails_twice, 0.05)

    async def scenario() -> None:
        server = SimulatorServer(world, port=0, log=lines.append)
        await server.start()
        serving = asyncio.create_task(server.serve())
        conn = await Connection.open(server.port)
        deadline = time.monotonic() + 20
        while (await conn.request("ping"))["time"] < 1.0:  # the clock goes past the failures
            assert time.monotonic() < deadline and not serving.done()
            await asyncio.sleep(0.01)
        await conn.close()
        server.stop()
        await asyncio.wait_for(serving, 10)
        assert server.exit_code == 0 and server.stats.loop_failures == 2

    run(scenario())
    text = "\n".join(lines)
    assert text.count("error: the world loop failed") == 2
    assert "Traceback" in text and "RuntimeError: a callback went wrong" in text


def test_a_world_loop_that_keeps_failing_stops_the_server_with_a_reason() -> None:
    world = World(WORLD, model_path=[MODELS])
    lines: list[str] = []

    def always_fails(w: World) -> None:
        raise RuntimeError("broken for good")

    world.add_callback(always_fails, 0.005)

    async def scenario() -> None:
        server = SimulatorServer(world, port=0, log=lines.append)
        await server.start()
        serving = asyncio.create_task(server.serve())
        conn = await Connection.open(server.port)
        # requests are answered meanwhile (a step hits the same failure: an error reply)
        reply = await conn.request("step", data=5)
        assert not reply["ok"] and "broken for good" in reply["error"]
        await asyncio.wait_for(serving, 30)
        assert server.exit_code == 3
        await conn.close()

    run(scenario())
    assert any("simulator exiting" in line and "broken for good" in line for line in lines)
    assert len(lines) < 40  # repeated failures are not all logged


def test_server_defaults_to_the_loopback_address() -> None:
    world = World(WORLD, model_path=[MODELS])
    server = SimulatorServer(world, port=0, log=lambda line: None)
    assert server.host == "127.0.0.1"

    async def scenario() -> None:
        await server.start()
        assert server._server is not None
        addresses = {s.getsockname()[0] for s in server._server.sockets}
        assert addresses == {"127.0.0.1"}
        await server.close()

    run(scenario())
    assert np.isfinite(world.time)
