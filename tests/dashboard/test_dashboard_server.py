"""`revolve dashboard`: what it serves equals what the experiment stored, it follows a running
experiment, refuses what it must (other host names, cross-site replays, file drops) and starts
replays whose web viewer it proxies on its own port."""

from __future__ import annotations

import json
import re
import signal
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
import yaml

from pyrevolve.errors import RevolveError
from pyrevolve.experiment.config import parse_experiment
from pyrevolve.experiment.reader import ExperimentReader
from pyrevolve.experiment.runner import ExperimentRun

ROOT = Path(__file__).resolve().parents[2]


def experiment(
    output: Path, generations: int = 3, name: str = "watched", seconds: float = 1.0
) -> dict[str, Any]:
    return {
        "name": name,
        "seed": 5,
        "output": str(output),
        "genotype_config": {"min_parts": 4, "max_parts": 8, "init_n_parts_mu": 6},
        "population": {"size": 5, "offspring": 5, "generations": generations},
        "simulation": {
            "world": str(ROOT / "worlds" / "plane.world"),
            "model_path": [str(ROOT / "models")],
            "evaluation_time": seconds,
            "grace_time": 0.2,
        },
        "evaluator": {"type": "serial", "timeout": 60},
    }


class Dashboard:
    """A `revolve dashboard` process and its URL."""

    def __init__(self, output: Path, *extra: str) -> None:
        self.process = subprocess.Popen(
            [
                sys.executable,
                "-m",
                "pyrevolve.cli",
                "dashboard",
                str(output),
                "--port",
                "0",
                *extra,
            ],
            cwd=ROOT,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        assert self.process.stdout is not None
        line = self.process.stdout.readline()
        match = re.match(r"dashboard: (http://127\.0\.0\.1:(\d+))/ \(Ctrl-C to stop\)", line)
        assert match, (line, self.process.stderr.read() if self.process.stderr else "")
        self.url, self.port = match.group(1), int(match.group(2))

    def get(self, path: str, headers: dict[str, str] | None = None) -> tuple[int, bytes]:
        request = urllib.request.Request(self.url + path, headers=headers or {})
        try:
            with urllib.request.urlopen(request, timeout=30) as response:
                return response.status, response.read()
        except urllib.error.HTTPError as exc:
            return exc.code, exc.read()

    def json(self, path: str) -> Any:
        status, body = self.get(path)
        assert status == 200, (path, status, body)
        return json.loads(body)

    def post(self, path: str, headers: dict[str, str]) -> tuple[int, Any]:
        request = urllib.request.Request(self.url + path, data=b"", headers=headers, method="POST")
        try:
            with urllib.request.urlopen(request, timeout=30) as response:
                return response.status, json.loads(response.read())
        except urllib.error.HTTPError as exc:
            return exc.code, json.loads(exc.read())

    def stop(self) -> tuple[int, str]:
        self.process.send_signal(signal.SIGINT)
        _, err = self.process.communicate(timeout=30)
        return self.process.returncode, err


@pytest.fixture(scope="module")
def finished(tmp_path_factory: pytest.TempPathFactory) -> Path:
    output = tmp_path_factory.mktemp("dashboard") / "run"
    ExperimentRun(parse_experiment(experiment(output)), report=lambda _: None, progress=False).run()
    return output


@pytest.fixture(scope="module")
def dashboard(finished: Path) -> Iterator[Dashboard]:
    served = Dashboard(finished)
    yield served
    code, err = served.stop()
    assert code == 0 and "Traceback" not in err, err


def test_summary_and_table_are_what_the_experiment_stored(
    finished: Path, dashboard: Dashboard
) -> None:
    with ExperimentReader(finished) as reader:
        stored = reader.individuals()
        generations = reader.generations()
    summary = dashboard.json("/api/summary")
    assert summary["name"] == "watched" and summary["status"] == "finished"
    assert [g["number"] for g in summary["generations"]] == [0, 1, 2]
    assert [g["best"] for g in summary["generations"]] == [g.best for g in generations]
    assert [g["members"] for g in summary["generations"]] == [list(g.members) for g in generations]
    best = max((i for i in stored if i.fitness is not None), key=lambda i: i.fitness)
    assert summary["best"] == {"id": best.id, "fitness": best.fitness}
    rows = dashboard.json("/api/individuals")
    assert [(r["id"], r["generation"], r["fitness"], r["parents"]) for r in rows] == [
        (i.id, i.generation, i.fitness, list(i.parents)) for i in stored
    ]
    assert all(
        r["size"] == i.morphology["absolute_size"] for r, i in zip(rows, stored, strict=True)
    )


def test_an_individual_has_its_ancestry_back_to_generation_zero(dashboard: Dashboard) -> None:
    rows = dashboard.json("/api/individuals")
    youngest = max(rows, key=lambda r: (r["generation"], r["id"]))
    found = dashboard.json(f"/api/individual/{youngest['id']}")
    ancestry = {a["id"]: a for a in found["ancestry"]}
    assert youngest["id"] in ancestry and min(a["generation"] for a in ancestry.values()) == 0
    for member in ancestry.values():  # closed under parents, each older than its child
        for parent in member["parents"]:
            assert parent in ancestry and ancestry[parent]["generation"] <= member["generation"]
    assert yaml.safe_load(found["phenotype"])["body"]["type"] == "CoreComponent"
    status, body = dashboard.get("/api/individual/99999")
    assert status == 404 and b"no individual 99999" in body


def test_plots_show_every_generation_and_pictures_are_pngs(dashboard: Dashboard) -> None:
    status, svg = dashboard.get("/plot/fitness.svg")
    assert status == 200 and svg.startswith(b"<?xml")
    labels = re.findall(rb"<text[^>]*>([^<]*)</text>", svg)
    assert {b"0", b"1", b"2", b"generation", b"best", b"mean", b"worst"} <= set(labels)
    status, svg = dashboard.get("/plot/measures.svg?m=absolute_size,symmetry,unknown")
    labels = set(re.findall(rb"<text[^>]*>([^<]*)</text>", svg))
    assert status == 200 and {b"size (modules)", b"symmetry"} <= labels
    assert b"limbs" not in labels  # only the measures asked for
    for kind in ("body", "brain"):
        status, png = dashboard.get(f"/{kind}/1.png")
        assert status == 200 and png.startswith(b"\x89PNG")
    assert dashboard.get("/body/99999.png")[0] == 404


def test_refuses_other_hosts_cross_site_replays_and_file_drops(dashboard: Dashboard) -> None:
    assert dashboard.get("/api/summary", {"Host": "attacker.example"})[0] == 403
    assert dashboard.get("/api/summary", {"Host": f"localhost:{dashboard.port}"})[0] == 200
    status, body = dashboard.post("/api/replay/1", {})
    assert status == 403 and "from the dashboard" in body["error"]
    assert dashboard.get("/drop")[0] == 404
    assert dashboard.get("/viewer/")[0] == 503  # no replay yet
    assert dashboard.json("/api/replay")["state"] == "idle"


def test_bad_input_is_one_line_and_exit_2(tmp_path: Path, finished: Path) -> None:
    def dashboard(*args: str) -> subprocess.CompletedProcess[str]:
        return subprocess.run(
            [sys.executable, "-m", "pyrevolve.cli", "dashboard", *args],
            cwd=ROOT,
            capture_output=True,
            text=True,
            timeout=60,
        )

    missing = dashboard(str(tmp_path / "nothing"))
    assert missing.returncode == 2 and missing.stderr.count("\n") == 1
    assert "experiment.sqlite" in missing.stderr
    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen()
        port = taken.getsockname()[1]
        busy = dashboard(str(finished), "--port", str(port))
    assert busy.returncode == 2 and f"127.0.0.1:{port}" in busy.stderr
    assert "in use" in busy.stderr and busy.stderr.count("\n") == 1


def stored(output: Path) -> bool:
    """Whether the run in ``output`` has stored its experiment yet."""
    try:
        ExperimentReader(output).close()
    except RevolveError:
        return False
    return True


def test_follows_a_running_experiment(tmp_path: Path) -> None:
    """Started on the first generation, it shows each new one as the run stores it, and the
    run ends with the same result as one nobody watched."""
    watched, alone = tmp_path / "watched", tmp_path / "alone"
    data = experiment(watched, generations=6, seconds=8.0)  # ~1 s a generation
    path = tmp_path / "watched.yaml"
    path.write_text(yaml.safe_dump(data))
    run = subprocess.Popen(
        [sys.executable, "-m", "pyrevolve.cli", "evolve", str(path), "--no-report", "-q"],
        cwd=ROOT,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        deadline = time.monotonic() + 120
        while not stored(watched) and time.monotonic() < deadline:
            time.sleep(0.01)
        run.send_signal(signal.SIGSTOP)  # held while the dashboard starts (it yields to runs)
        served = Dashboard(watched)
        seen = [len(served.json("/api/summary")["generations"])]
        run.send_signal(signal.SIGCONT)
        while run.poll() is None and time.monotonic() < deadline:
            summary = served.json("/api/summary")
            seen.append(len(summary["generations"]))
            time.sleep(0.1)
        assert run.wait(timeout=120) == 0, run.stderr.read() if run.stderr else ""
        final = served.json("/api/summary")
        assert final["status"] == "finished" and len(final["generations"]) == 6
        # it saw the run progress: generations appearing one after the other
        assert seen == sorted(seen) and seen[0] < 6 and len(set(seen)) >= 3
        assert served.stop()[0] == 0
    finally:
        if run.poll() is None:
            run.kill()
    ExperimentRun(
        parse_experiment(experiment(alone, generations=6, seconds=8.0)),
        report=lambda _: None,
        progress=False,
    ).run()
    with ExperimentReader(watched) as a, ExperimentReader(alone) as b:
        assert [(i.id, i.genotype, i.fitness) for i in a.individuals()] == [
            (i.id, i.genotype, i.fitness) for i in b.individuals()
        ]


def wait_for(check: Any, seconds: float = 60.0) -> Any:
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        value = check()
        if value:
            return value
        time.sleep(0.2)
    raise AssertionError("timed out")


def test_a_replay_is_served_through_the_dashboards_own_port(dashboard: Dashboard) -> None:
    pytest.importorskip("mujoco.studio", reason="the web viewer needs mujoco >= 4.1")
    from websockets.exceptions import InvalidStatus
    from websockets.sync.client import connect

    status, state = dashboard.post("/api/replay/1", {"X-Revolve": "1"})
    assert status == 200 and state["individual"] == 1 and state["state"] == "starting"
    state = wait_for(lambda: (s := dashboard.json("/api/replay"))["state"] == "viewer" and s)
    assert state["viewer"] == "/viewer/"
    status, page = dashboard.get("/viewer/")
    assert status == 200 and b"web_client.js" in page
    status, model = dashboard.get("/model")
    assert status == 200 and len(model) > 10_000  # the world with individual 1 in it
    with connect(f"ws://127.0.0.1:{dashboard.port}/state?sid=test", open_timeout=30) as ws:
        messages = [ws.recv(timeout=30) for _ in range(3)]
        assert any(isinstance(m, str) and m.startswith("viewers=") for m in messages)  # roster
        assert any(isinstance(m, bytes) for m in messages)  # the simulation's state
    with pytest.raises(InvalidStatus):  # another site's page cannot open the viewer's sockets
        connect(
            f"ws://127.0.0.1:{dashboard.port}/state?sid=x",
            origin="http://attacker.example",  # type: ignore[arg-type]
            open_timeout=30,
        )
    # a second replay replaces the first
    status, state = dashboard.post("/api/replay/2", {"X-Revolve": "1"})
    assert status == 200 and state["individual"] == 2
    wait_for(lambda: dashboard.json("/api/replay")["state"] == "viewer")


def test_without_the_web_viewer_a_replay_is_a_video(finished: Path, tmp_path: Path) -> None:
    from pyrevolve.dashboard.replay import ReplayManager
    from pyrevolve.errors import RenderingUnavailable
    from pyrevolve.simulation.render import require_rendering

    try:
        require_rendering()
    except RenderingUnavailable as exc:
        pytest.skip(str(exc))
    replays = ReplayManager(finished, None, tmp_path, web_viewer=False)
    try:
        replays.start(3)
        state = wait_for(lambda: replays.state.state in ("video", "failed") and replays.state)
        assert state.state == "video", state.message
        video = replays.video(3)
        assert video is not None and video.read_bytes()[4:8] == b"ftyp"
        assert replays.video(4) is None
    finally:
        replays.stop()


def evolve_with_dashboard(tmp_path: Path) -> tuple[subprocess.Popen[str], str]:
    path = tmp_path / "run.yaml"
    path.write_text(yaml.safe_dump(experiment(tmp_path / "out", generations=4, seconds=4.0)))
    run = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "pyrevolve.cli",
            "evolve",
            str(path),
            "-q",
            "--no-report",
            "--dashboard",
            "0",
        ],
        cwd=ROOT,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    assert run.stdout is not None
    for line in run.stdout:
        if line.startswith("dashboard: "):
            return run, line.removeprefix("dashboard: ").strip().rstrip("/")
    raise AssertionError(run.stderr.read() if run.stderr else "no dashboard line")


def summary_at(url: str) -> dict[str, Any]:
    with urllib.request.urlopen(url + "/api/summary", timeout=30) as response:
        return json.loads(response.read())


def test_evolve_dashboard_serves_the_run_and_after_it_until_ctrl_c(tmp_path: Path) -> None:
    run, url = evolve_with_dashboard(tmp_path)
    try:
        assert summary_at(url)["name"] == "watched"
        assert run.stdout is not None
        for line in run.stdout:
            if line.startswith("the run is over"):
                break
        final = summary_at(url)  # still serving after the run
        assert final["status"] == "finished" and len(final["generations"]) == 4
        run.send_signal(signal.SIGINT)
        assert run.wait(timeout=30) == 0
    finally:
        if run.poll() is None:
            run.kill()
    with pytest.raises(urllib.error.URLError):  # and gone with the run
        summary_at(url)


def test_evolve_dashboard_goes_when_the_run_is_killed(tmp_path: Path) -> None:
    run, url = evolve_with_dashboard(tmp_path)
    run.kill()
    run.wait()
    wait_for(lambda: not _answers(url), seconds=15)


def _answers(url: str) -> bool:
    try:
        summary_at(url)
    except (urllib.error.URLError, ConnectionError):
        return False
    return True


def test_a_database_gone_is_an_error_reply_and_the_server_carries_on(
    finished: Path, tmp_path: Path
) -> None:
    import shutil

    copy = tmp_path / "copy"
    shutil.copytree(finished, copy)
    served = Dashboard(copy)
    try:
        assert served.json("/api/summary")["name"] == "watched"
        (copy / "experiment.sqlite").rename(tmp_path / "away.sqlite")
        status, body = served.get("/api/summary")
        assert status == 503 and "experiment.sqlite" in json.loads(body)["error"]
        assert served.get("/")[0] == 200  # the page still loads, and says what is wrong
        (tmp_path / "away.sqlite").rename(copy / "experiment.sqlite")
        assert served.json("/api/summary")["name"] == "watched"  # and it recovers
    finally:
        code, err = served.stop()
    assert code == 0 and "Traceback" not in err
