"""Hostile requests to a running simulator: each one gets an error reply that names the field,
and the world keeps advancing after it (its clock moves); nothing is inserted, nothing is
logged as a traceback, and the log is not flooded."""

from __future__ import annotations

import asyncio
import json
from collections.abc import Iterator

import pytest
from reliability_support import ROOT, Connection, Simulator, clock_moves, start_server

BOX = (
    "<sdf version='1.6'><model name='{name}'><pose>{pose}</pose><link name='l'>"
    "<inertial><mass>1</mass></inertial><collision name='c'><geometry><box><size>{size}"
    "</size></box></geometry></collision></link></model></sdf>"
)
GOOD_BOX = BOX.format(name="box", pose="0 0 0.5 0 0 0", size="0.1 0.1 0.1")
SPIDER = (ROOT / "experiments" / "examples" / "yaml" / "spider.yaml").read_text()


def _insert(extra: str, data: str = GOOD_BOX, request: str = "insert_sdf") -> str:
    return f'{{"id": 7, "request": "{request}", "data": {json.dumps(data)}, {extra}}}'


# (JSON text of the request, what the error must say)
HOSTILE = [
    # life timeouts: 1e400 used to stop the world loop (math.ceil(inf))
    (_insert('"dbl_data": 1e400'), "'dbl_data'"),
    (_insert('"dbl_data": NaN'), "'dbl_data'"),
    (_insert('"dbl_data": -Infinity'), "'dbl_data'"),
    (_insert('"dbl_data": -1'), "'dbl_data'"),
    (_insert('"dbl_data": 1e12'), "'dbl_data'"),
    (_insert('"dbl_data": "10"'), "'dbl_data'"),
    (_insert('"dbl_data": true'), "'dbl_data'"),
    # poses: NaN used to reset the clock and every model, and flood the log
    (_insert('"pose": [NaN, 0, 0]'), "'pose'[0]"),
    (_insert('"pose": [0, 0, 0, 0, 0, Infinity]'), "'pose'[5]"),
    (_insert('"pose": [1e400, 0, 0]'), "'pose'[0]"),
    (_insert('"pose": [1e7, 0, 0]'), "'pose'[0]"),
    (_insert('"pose": [0, 0]'), "'pose'"),
    (_insert('"pose": "up"'), "'pose'"),
    (_insert('"pose": {"x": 1}'), "'pose'"),
    (_insert('"pose": [0, 0, "1"]'), "'pose'[2]"),
    (_insert('"pose": [0, 0, ' + "9" * 400 + "]"), "'pose'[2]"),
    # the same numbers inside the SDF text itself
    (
        _insert('"pose": null', BOX.format(name="b1", pose="1e400 0 0 0 0 0", size="1 1 1")),
        "finite",
    ),
    (_insert('"pose": null', BOX.format(name="b2", pose="0 0 1 0 0 0", size="inf 1 1")), "finite"),
    (
        _insert('"pose": null', BOX.format(name="b3", pose="1e300 0 0 0 0 0", size="1 1 1")),
        "beyond",
    ),
    # robots
    (_insert('"update_rate": 0', SPIDER, "insert_robot"), "'update_rate'"),
    (_insert('"update_rate": 1e400', SPIDER, "insert_robot"), "'update_rate'"),
    (_insert('"name": 42', SPIDER, "insert_robot"), "'name'"),
    (_insert('"name": "a::b"', SPIDER, "insert_robot"), "'name'"),
    (_insert('"dbl_data": NaN', SPIDER, "insert_robot"), "'dbl_data'"),
    # steps: 1e400 used to drop the connection with an OverflowError traceback
    ('{"id": 1, "request": "step", "data": 1e400}', "'data'"),
    ('{"id": 1, "request": "step", "data": NaN}', "'data'"),
    ('{"id": 1, "request": "step", "data": -5}', "'data'"),
    ('{"id": 1, "request": "step", "data": 2.5}', "'data'"),
    ('{"id": 1, "request": "step", "data": 100000000}', "'data'"),
    ('{"id": 1, "request": "step", "data": "100"}', "'data'"),
    ('{"id": 1, "request": "step", "data": [1]}', "'data'"),
    ('{"id": 1, "request": "step", "data": ' + "1" * 5000 + "}", "not valid JSON"),
    # frequencies and flags
    ('{"id": 1, "request": "set_robot_state_update_frequency", "data": 0}', "'data'"),
    ('{"id": 1, "request": "set_robot_state_update_frequency", "data": 1e-320}', "'data'"),
    ('{"id": 1, "request": "set_robot_state_update_frequency", "data": Infinity}', "'data'"),
    ('{"id": 1, "request": "pause", "data": "maybe"}', "'data'"),
    ('{"id": 1, "request": "reset", "rall": "yes"}', "'rall'"),
    ('{"id": 1, "request": "subscribe_robot_states", "data": 2}', "'data'"),
    ('{"id": 1, "request": "delete_model", "data": 5}', "'data'"),
    # ids the reply could not echo as valid JSON, and requests that are not names
    ('{"id": NaN, "request": "ping"}', "'id'"),
    ('{"id": {"a": [1]}, "request": "ping"}', "'id'"),
    ('{"id": 1, "request": {"a": 1}}', "unknown request"),
    # malformed frames: deep nesting used to drop the connection with a RecursionError
    ("[" * 100_000, "nested too deeply"),
    ('{"id": 1, "request": "step", "data": ' + "[" * 100_000, "nested too deeply"),
    ("{" * 50_000, "not valid JSON"),
    ('{"id": 1, "request": "ping"', "not valid JSON"),
    ("\udcff", "not valid JSON"),
]


@pytest.fixture(scope="module")
def running_server() -> Iterator[Simulator]:
    sim = start_server()
    try:
        yield sim
    finally:
        sim.stop()


def run(coro):  # type: ignore[no-untyped-def]
    return asyncio.run(asyncio.wait_for(coro, 120))


def test_every_hostile_request_gets_an_error_and_the_world_goes_on(
    running_server: Simulator,
) -> None:
    async def scenario() -> None:
        conn = await Connection.open(running_server.port)
        before = {m["name"] for m in (await conn.request("model_list"))["models"]}
        for text, expected in HOSTILE:
            t0 = (await conn.request("ping"))["time"]
            payload = text.encode("utf-8", "surrogateescape")
            await conn.send_raw(payload)
            reply = await conn.reply()
            assert reply["ok"] is False, (text[:80], reply)
            assert expected in reply["error"], (text[:80], reply["error"])
            assert len(reply["error"]) < 1000
            await clock_moves(conn, t0)  # the world advances after it
        # the connection survived all of it, and nothing was inserted
        after = {m["name"] for m in (await conn.request("model_list"))["models"]}
        assert after == before
        await conn.close()

    run(scenario())
    output = running_server.output
    assert "Traceback" not in output
    assert "error:" not in output
    assert len(running_server.lines) < 200  # no flood of warnings


def test_good_requests_still_work_next_to_hostile_ones(running_server: Simulator) -> None:
    async def scenario() -> None:
        conn = await Connection.open(running_server.port)
        reply = await conn.request(
            "insert_sdf", data=GOOD_BOX, pose=[1, 2, 0.5, 0, 0, 1.0], dbl_data=0.05
        )
        assert reply["ok"] and reply["name"] == "box"
        assert reply["position"] == pytest.approx([1, 2, 0.5])
        t0 = reply["time"]
        await clock_moves(conn, t0 + 0.1)
        names = {m["name"] for m in (await conn.request("model_list"))["models"]}
        assert "box" not in names  # its life timeout ran out
        reply = await conn.request("step", data=10.0)  # a whole number as a JSON float
        assert reply["ok"]
        await conn.close()

    run(scenario())


def test_insert_robot_takes_the_requests_name(running_server: Simulator) -> None:
    """Two clients inserting the same robot file under their own names: no collision."""

    async def scenario() -> None:
        a, b = (
            await Connection.open(running_server.port),
            await Connection.open(running_server.port),
        )
        ra, rb = await asyncio.gather(
            a.request("insert_robot", data=SPIDER, name="spider_of_a", pose=[0, 0, 0.05]),
            b.request("insert_robot", data=SPIDER, name="spider_of_b", pose=[2, 0, 0.05]),
        )
        assert ra["ok"] and rb["ok"], (ra, rb)
        assert (ra["name"], rb["name"]) == ("spider_of_a", "spider_of_b")
        plain = await a.request("insert_robot", data=SPIDER, pose=[4, 0, 0.05])
        assert plain["ok"] and plain["name"] == "example_spider"  # no name: the YAML's id
        names = {m["name"] for m in (await a.request("model_list"))["models"]}
        assert {"spider_of_a", "spider_of_b", "example_spider"} <= names
        for name in ("spider_of_a", "spider_of_b", "example_spider"):
            assert (await a.request("delete_model", data=name))["ok"]
        await a.close()
        await b.close()

    run(scenario())
