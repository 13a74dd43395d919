"""`revolve dashboard` on an online run: what it serves equals what the run stored (the summary,
the plots, the arena's map at any logged moment), it refuses bad parameters, and it replays a
run's arena in 3D from a moment of it with the robots that lived then."""

from __future__ import annotations

import io
import json
import re
import shutil
import sqlite3
import time
import xml.etree.ElementTree as ET
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
import yaml
from test_dashboard_server import ROOT, Dashboard, experiment, wait_for

from pyrevolve.experiment.config import parse_experiment
from pyrevolve.experiment.reader import ExperimentReader, OnlineLogs
from pyrevolve.experiment.runner import ExperimentRun
from pyrevolve.online.experiment import OnlineExperimentRun
from pyrevolve.online.snapshots import history

EPS = 1e-6


def online_demo(output: Path, repetitions: int = 2) -> dict[str, Any]:
    """experiments/online_demo.yaml cut to 20 births a run, with a 7 s life before a robot
    counts (births every 7 s) and a snapshot every 10 s: about 3 s a run."""
    data = yaml.safe_load((ROOT / "experiments" / "online_demo.yaml").read_text())
    data["simulation"]["world"] = str(ROOT / data["simulation"]["world"])
    data["simulation"]["model_path"] = [str(ROOT / p) for p in data["simulation"]["model_path"]]
    data["online"].update(
        birth_limit=20,
        repetitions=repetitions,
        evaluation_time=6.0,
        warmup_time=1.0,
        snapshot_interval=10.0,
    )
    data["evaluator"] = {"type": "serial"}
    data["output"] = str(output)
    return data


def run_online(data: dict[str, Any]) -> None:
    run = OnlineExperimentRun(parse_experiment(data), report=lambda _: None, progress=False)
    try:
        assert run.run()
    finally:
        run.store.close()


@pytest.fixture(scope="module")
def arena_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    output = tmp_path_factory.mktemp("online-dashboard") / "run"
    run_online(online_demo(output))
    return output


@pytest.fixture(scope="module")
def dashboard(arena_run: Path) -> Iterator[Dashboard]:
    served = Dashboard(arena_run)
    yield served
    code, err = served.stop()
    assert code == 0 and "Traceback" not in err, err


def query(output: Path, sql: str, *args: Any) -> list[tuple]:
    """Rows of ``sql`` on the run's database, opened read-only (never created)."""
    connection = sqlite3.connect(f"file:{output / 'experiment.sqlite'}?mode=ro", uri=True)
    try:
        return connection.execute(sql, args).fetchall()
    finally:
        connection.close()


def log_times(output: Path, run: int) -> list[float]:
    rows = query(output, "select distinct time from online_sample where run = ? order by time", run)
    return [t for (t,) in rows]


def alive_at(output: Path, run: int, t: float) -> list[int]:
    """The robots of run ``run`` born by ``t`` and not dead by then, by id (from online_life)."""
    rows = query(
        output,
        "select individual_id from online_life where run = ? and birth_time <= ?"
        " and (death_time is null or death_time > ?) order by individual_id",
        run,
        t + EPS,
        t + EPS,
    )
    return [i for (i,) in rows]


def test_the_summary_has_the_online_runs_as_stored(arena_run: Path, dashboard: Dashboard) -> None:
    summary = dashboard.json("/api/summary")
    online = summary["online"]
    assert summary["status"] == "finished" and online["scheme"] == "managed"
    assert online["repetitions"] == 2 and online["birth_limit"] == 20
    births, deaths = query(arena_run, "select count(*), count(death_time) from online_life")[0]
    assert (online["births"], online["deaths"], online["living"]) == (
        births,
        deaths,
        births - deaths,
    )
    assert births == 40 and deaths > 0
    best_id, best = query(
        arena_run, "select individual_id, fitness from individual order by fitness desc limit 1"
    )[0]
    assert summary["best"] == {"id": best_id, "fitness": best}
    assert summary["statuses"] == {"alive": births - deaths, "dead": deaths}
    for run in online["runs"]:
        r = run["run"]
        stored = query(
            arena_run,
            "select count(*), count(death_time) from online_life where run = ?",
            r,
        )[0]
        assert (run["births"], run["deaths"], run["living"]) == (
            stored[0],
            stored[1],
            stored[0] - stored[1],
        )
        times = log_times(arena_run, r)
        assert (run["logs"], run["first_log"], run["last_log"]) == (len(times), times[0], times[-1])
        kept = [t for t, _ in history(arena_run / f"run_{r}")]
        assert run["snapshots"] == {"count": len(kept), "first": kept[0], "last": kept[-1]}
        assert len(kept) >= 4
    # the page at / is the online page
    status, page = dashboard.get("/")
    assert status == 200 and b'data-page="online"' in page and b"/static/online.js" in page
    assert dashboard.get("/static/online.js")[0] == 200


def svg_labels(svg: bytes) -> set[str]:
    ET.fromstring(svg)  # well-formed SVG
    assert svg.lstrip().startswith(b"<?xml") and b"<svg" in svg
    return {label.decode() for label in re.findall(rb"<text[^>]*>([^<]*)</text>", svg)}


def test_the_plots_are_svg_with_their_axes(dashboard: Dashboard) -> None:
    status, svg = dashboard.get("/plot/fitness_births.svg")
    assert status == 200
    labels = svg_labels(svg)
    assert {
        "births",
        "fitness (online_old_revolve)",
        "online_demo: fitness against births",
    } <= labels
    assert {"run 0: best living", "run 1: mean living", "each robot's best"} <= labels
    status, svg = dashboard.get("/plot/population.svg")
    assert status == 200
    labels = svg_labels(svg)
    assert {"living robots", "so far", "simulated time (s)", "run 1: deaths"} <= labels


def test_the_map_at_a_time_is_what_that_log_stored(arena_run: Path, dashboard: Dashboard) -> None:
    times = log_times(arena_run, 1)
    t = times[len(times) // 2]
    for asked in (t, t + 0.5 * (times[len(times) // 2 + 1] - t)):  # a log, or just after it
        shown = dashboard.json(f"/api/online/map?run=1&t={asked!r}&trail=12")
        assert shown["time"] == t and shown["run"] == 1 and not shown["latest"]
        rows = query(
            arena_run,
            "select individual_id, x, y, fitness, age from online_sample where run = 1"
            " and time = ? order by individual_id",
            t,
        )
        assert [(r["id"], r["x"], r["y"], r["fitness"], r["age"]) for r in shown["robots"]] == rows
        assert all(i >= 1_000_000 for i, *_ in rows)  # run 1's robots
        for robot in shown["robots"]:
            trail = query(
                arena_run,
                "select x, y from online_sample where run = 1 and individual_id = ?"
                " and time >= ? and time <= ? order by time",
                robot["id"],
                t - 12 - EPS,
                t,
            )
            assert [tuple(p) for p in robot["trail"]] == trail and len(trail) >= 1
        assert any(len(robot["trail"]) == 3 for robot in shown["robots"])  # 5 s logs, 12 s back
    latest = dashboard.json("/api/online/map?run=1")
    assert latest["time"] == times[-1] and latest["latest"] and latest["trail"] == 60
    first = dashboard.json("/api/online/map?run=1&t=0")
    assert first["time"] == times[0]  # before the first log: the first log
    assert shown["clinic_diameter"] == 4.0


def test_bad_parameters_are_400_and_unknown_runs_404(dashboard: Dashboard) -> None:
    for path in (
        "/api/online/map?run=-1",
        "/api/online/map?run=one",
        "/api/online/map?run=1.5",
        "/api/online/map?run=99999999999999999999",
        "/api/online/map?t=soon",
        "/api/online/map?t=-3",
        "/api/online/map?t=inf",
        "/api/online/map?t=nan",
        "/api/online/map?trail=7200",
        "/api/individuals?limit=0",
        "/api/individuals?limit=ten",
    ):
        status, body = dashboard.get(path)
        assert status == 400, (path, status, body)
        error = json.loads(body)["error"]
        assert "\n" not in error and ("must be" in error), (path, error)
    status, body = dashboard.get("/api/online/map?run=2")
    assert status == 404 and json.loads(body) == {
        "error": "no run 2 (the experiment has runs 0 to 1)"
    }
    assert dashboard.get("/api/individual/123456789012345678901234")[0] == 404
    # the replay's parameters too, and only from the dashboard's own page
    assert dashboard.post("/api/online/replay?run=0", {})[0] == 403
    assert dashboard.post("/api/online/replay?run=7", {"X-Revolve": "1"})[0] == 404
    assert dashboard.post("/api/online/replay?t=x", {"X-Revolve": "1"})[0] == 400
    assert dashboard.post("/api/online/replay?run=0&t=-1", {"X-Revolve": "1"})[0] == 400
    status, body = dashboard.post("/api/online/replay?run=0&t=5000", {"X-Revolve": "1"})
    assert status == 409 and "after run 0's last log" in body["error"]
    # and the host check holds for the new routes
    assert dashboard.get("/api/online/map", {"Host": "attacker.example"})[0] == 403
    assert dashboard.json("/api/replay")["state"] == "idle"  # nothing was started


def test_the_table_holds_the_best_and_the_living(arena_run: Path, dashboard: Dashboard) -> None:
    rows = dashboard.json("/api/individuals?limit=3")
    best = [
        i
        for (i,) in query(
            arena_run,
            "select individual_id from individual order by fitness desc, individual_id limit 3",
        )
    ]
    living = [
        i
        for (i,) in query(arena_run, "select individual_id from individual where status = 'alive'")
    ]
    assert [r["id"] for r in rows] == sorted(set(best) | set(living))
    stored = {
        i: (g, s, m)
        for i, g, s, m in query(
            arena_run, "select individual_id, generation, status, message from individual"
        )
    }
    assert all((r["generation"], r["status"], r["message"]) == stored[r["id"]] for r in rows)
    every = dashboard.json("/api/individuals")
    assert len(every) == len(stored) == 40  # fewer than the default cap: all
    # an online robot's page has its life
    dead = next(r for r in every if r["status"] == "dead")
    found = dashboard.json(f"/api/individual/{dead['id']}")
    run, robot, birth, born, died, cause = query(
        arena_run,
        "select run, robot_id, birth, birth_time, death_time, cause from online_life"
        " where individual_id = ?",
        dead["id"],
    )[0]
    assert found["life"] == {
        "run": run, "robot": robot, "birth": birth, "born": born, "died": died, "cause": cause,
    }  # fmt: skip
    assert found["generation"] == birth and found["message"] == cause == "culled"


def test_the_reader_aggregates_logs_incrementally_and_sees_rewinds(
    arena_run: Path, tmp_path: Path
) -> None:
    copy = tmp_path / "copy"
    shutil.copytree(arena_run, copy)
    with ExperimentReader(copy) as reader:
        full = reader.online_logs()
        stored = query(
            copy,
            "select run, time, max(births), max(fitness), count(*) from online_sample"
            " group by run, time order by run, time",
        )
        assert [(g.run, g.time, g.births, g.best, g.robots) for g in full.logs] == stored
        assert full.rows == sum(r[4] for r in stored)
        assert reader.online_logs(full) == full  # nothing new: nothing read
        # a run that logs on: only the new rows are aggregated, and the result is the same
        older = OnlineLogs(
            tuple(g for g in full.logs if g.time < 30),
            max(g.last_id for g in full.logs if g.time < 30),
            sum(g.robots for g in full.logs if g.time < 30),
        )
        assert reader.online_logs(older) == full
        # a resumed run rewinds its rows after its snapshot: all are read again
        with sqlite3.connect(copy / "experiment.sqlite") as connection:
            connection.execute("delete from online_sample where run = 0 and time > 40")
        rewound = reader.online_logs(full)
        assert rewound.rows < full.rows
        assert [g.time for g in rewound.of_run(0)] == [
            g.time for g in full.of_run(0) if g.time <= 40
        ]
        run, t = stored[3][:2]
        samples = reader.online_samples(run, t - 10, t)
        assert samples == reader.online_samples(run, t - 10, t, ids=(1, rewound.last_id))
        assert {s.time for s in samples} == {
            g.time for g in rewound.of_run(run) if t - 10 <= g.time <= t
        }


def test_an_offline_experiment_has_no_online_views(tmp_path: Path) -> None:
    output = tmp_path / "offline"
    data = experiment(output, generations=1, seconds=0.3)
    data["population"] = {"size": 3, "offspring": 3, "generations": 1}
    ExperimentRun(parse_experiment(data), report=lambda _: None, progress=False).run()
    # the store creates every table it knows, the online ones too where they were imported (as
    # here); a database from a process that never imported them has none
    with sqlite3.connect(output / "experiment.sqlite") as connection:
        for table in ("online_sample", "online_summary", "online_life"):
            connection.execute(f"drop table if exists {table}")
    with ExperimentReader(output) as reader:
        assert not reader.online and reader.online_version() == ()
        assert reader.online_lives() == [] and reader.online_summaries() == []
        assert reader.online_logs() == OnlineLogs() and reader.online_samples(0, 0, 1e9) == []
        assert len(reader.individual_table()) == 3
    served = Dashboard(output)
    try:
        status, page = served.get("/")
        assert status == 200 and b'data-page="experiment"' in page  # the offline page
        for path in ("/api/online/map", "/plot/population.svg", "/plot/fitness_births.svg"):
            status, body = served.get(path)
            assert status == 404 and json.loads(body) == {"error": "not an online experiment"}
        assert served.post("/api/online/replay", {"X-Revolve": "1"})[0] == 404
        assert len(served.json("/api/individuals")) == 3
        assert len(served.json("/api/individuals?limit=2")) == 2
    finally:
        code, err = served.stop()
    assert code == 0 and "Traceback" not in err


def check_first_state(arena_run: Path, first: dict[str, Any], run: int, t: float) -> None:
    """A replay's first state: at ``t``, with every robot that lived then (after that
    moment's births and culls), where the log at ``t`` (if one) has it."""
    assert first["run"] == run and first["time"] == t
    assert [r["id"] for r in first["robots"]] == alive_at(arena_run, run, t)
    logged = {
        i: (x, y)
        for i, x, y in query(
            arena_run,
            "select individual_id, x, y from online_sample where run = ? and time = ?",
            run,
            t,
        )
    }
    if logged:
        on_both = [r for r in first["robots"] if r["id"] in logged]
        assert on_both and len(on_both) >= len(first["robots"]) - 1  # a birth at t: not logged
        assert all((r["x"], r["y"]) == logged[r["id"]] for r in on_both)


def test_a_3d_replay_starts_from_a_moment_with_the_robots_alive_then(
    arena_run: Path, dashboard: Dashboard
) -> None:
    second = [t for t, _ in history(arena_run / "run_0")][1]
    t = next(t for t in log_times(arena_run, 0) if t > second + 1)  # run on to it
    status, state = dashboard.post(f"/api/online/replay?run=0&t={t!r}", {"X-Revolve": "1"})
    assert status == 200 and state["run"] == 0 and state["time"] == t
    assert state["state"] == "starting" and state["individual"] is None
    state = wait_for(
        lambda: (
            (s := dashboard.json("/api/replay"))["state"] in ("viewer", "video", "failed") and s
        ),
        seconds=120,
    )
    assert state["state"] != "failed", state["message"]
    check_first_state(arena_run, state["arena"], 0, t)
    if state["state"] == "viewer":  # the documented fallback is a video (checked below)
        status, model = dashboard.get("/model")
        assert status == 200 and len(model) > 10_000
        from websockets.sync.client import connect

        with connect(f"ws://127.0.0.1:{dashboard.port}/state?sid=test", open_timeout=30) as ws:
            messages = [ws.recv(timeout=30) for _ in range(3)]
            assert any(isinstance(m, bytes) for m in messages)  # the arena's state, streaming
    # from a cull: the robots culled then are gone (the rules of that moment ran)
    cull = query(
        arena_run,
        "select death_time, count(*) from online_life where run = 0 and death_time > ?"
        " group by death_time order by death_time limit 1",
        second + 1,
    )[0]
    status, state = dashboard.post(f"/api/online/replay?run=0&t={cull[0]!r}", {"X-Revolve": "1"})
    assert status == 200
    state = wait_for(lambda: (s := dashboard.json("/api/replay"))["arena"] and s, seconds=120)
    check_first_state(arena_run, state["arena"], 0, cull[0])
    assert len(alive_at(arena_run, 0, cull[0] - 0.1)) == len(state["arena"]["robots"]) + cull[1]
    # without a time: "live", the arena at its latest snapshot, going on
    status, state = dashboard.post("/api/online/replay?run=1", {"X-Revolve": "1"})
    assert status == 200 and state["time"] is None
    state = wait_for(lambda: (s := dashboard.json("/api/replay"))["arena"] and s, seconds=120)
    last = history(arena_run / "run_1")[-1][0]
    assert state["run"] == 1 and state["arena"]["time"] == pytest.approx(last, abs=1e-3)
    assert [r["id"] for r in state["arena"]["robots"]] == alive_at(
        arena_run, 1, state["arena"]["time"]
    )


def test_without_the_web_viewer_an_arena_replay_is_a_video(arena_run: Path, tmp_path: Path) -> None:
    from pyrevolve.dashboard.replay import ReplayManager
    from pyrevolve.errors import RenderingUnavailable
    from pyrevolve.simulation.render import require_rendering

    try:
        require_rendering()
    except RenderingUnavailable as exc:
        pytest.skip(str(exc))
    replays = ReplayManager(arena_run, None, tmp_path, web_viewer=False, arena_seconds=1.0)
    t = log_times(arena_run, 0)[-2]
    try:
        started = time.monotonic()
        replays.start_arena(0, t)
        state = wait_for(lambda: replays.state.state in ("video", "failed") and replays.state, 120)
        assert state.state == "video", state.message
        video = replays.arena_video()
        assert video is not None and video.read_bytes()[4:8] == b"ftyp"
        assert state.to_dict()["video"] == "/replay/arena.mp4"
        assert state.arena is not None
        check_first_state(arena_run, state.arena, 0, t)
        assert replays.video(0) is None  # not an individual's
        assert time.monotonic() - started < 120
    finally:
        replays.stop()


def test_the_3d_view_goes_on_through_births(arena_run: Path) -> None:
    """The replay process's loop (`pyrevolve.online.viewer.show_arena`): from just before a
    birth, a second in the web viewer sees the robot born, as the run did."""
    pytest.importorskip("mujoco.studio", reason="the web viewer needs mujoco >= 4.1")
    from pyrevolve.online.store import database_id
    from pyrevolve.online.viewer import arena_state, open_arena, show_arena

    snapshots = [t for t, _ in history(arena_run / "run_0")]
    (born, robot), *_ = query(
        arena_run,
        "select birth_time, robot_id from online_life where run = 0 and birth_time > ?"
        " order by birth",
        snapshots[0] + 1,
    )
    with ExperimentReader(arena_run) as reader:
        config = reader.config
    arena = open_arena(arena_run, 0, config, born - 0.5)
    try:
        before = arena_state(arena, 0)
        assert database_id(0, robot) not in [r["id"] for r in before["robots"]]
        out = io.StringIO()
        shown = show_arena(arena, title="test", out=out, seconds=1.0)
        assert out.getvalue().startswith("web viewer: http://127.0.0.1:")
        assert shown == pytest.approx(1.0, abs=0.21)  # whole pose samples
        after = arena_state(arena, 0)
        assert after["births"] == before["births"] + 1
        assert [r["id"] for r in after["robots"]] == alive_at(arena_run, 0, after["time"])
    finally:
        arena.close()


def test_follows_a_running_online_run(tmp_path: Path) -> None:
    """Started on a running online run, the dashboard's summary and map follow its logs, and
    end as the database does."""
    import signal
    import subprocess
    import sys

    path = tmp_path / "online.yaml"
    path.write_text(yaml.safe_dump(online_demo(tmp_path / "out", repetitions=1)))
    run = subprocess.Popen(
        [sys.executable, "-m", "pyrevolve.cli", "evolve", str(path), "--no-report", "-q"],
        cwd=ROOT,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
    )
    output = tmp_path / "out"
    try:
        wait_for(lambda: query_or_none(output, "select count(*) from online_summary"), 120)
        run.send_signal(signal.SIGSTOP)  # held while the dashboard starts
        served = Dashboard(output)
        run.send_signal(signal.SIGCONT)
        seen: list[tuple[int, int]] = []
        while run.poll() is None:
            summary = served.json("/api/summary")
            logs = sum(r["logs"] for r in summary["online"]["runs"])
            shown = served.json("/api/online/map?run=0")
            seen.append((logs, shown["logs"]))
            time.sleep(0.1)
        assert run.wait(timeout=120) == 0, run.stderr.read() if run.stderr else ""
        final = served.json("/api/summary")
        assert final["status"] == "finished"
        assert seen == sorted(seen) and len(set(seen)) >= 3  # it saw the logs come
        assert sum(r["logs"] for r in final["online"]["runs"]) == len(
            query(output, "select distinct run, time from online_sample")
        )
        assert final["online"]["births"] == 20
        assert served.stop()[0] == 0
    finally:
        if run.poll() is None:
            run.kill()


def query_or_none(output: Path, sql: str) -> Any:
    """``query``'s first value, or None where there is no database or table yet."""
    try:
        return query(output, sql)[0][0]
    except sqlite3.Error:
        return None
