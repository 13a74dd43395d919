"""An online run's dashboard page in a real browser (Debian's Chromium, headless, driven by
Playwright, as `test_pages_in_chromium`, with its skip rules): the plots and the arena's map
are drawn, the time slider moves the map back, a robot's dot leads to its page, and the 3D
button shows the arena in MuJoCo's web viewer. Screenshots go to build/test-artefacts/browser/.
"""

from __future__ import annotations

import re
import sqlite3
import time
from collections.abc import Iterator
from io import BytesIO
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml
from PIL import Image
from test_pages_in_chromium import (
    CHROMIUM_FLAGS,
    ROOT,
    _chromium,
    _unavailable,
    coloured_fraction,
    screenshot,
    start,
    stop,
)

from pyrevolve.experiment.config import parse_experiment
from pyrevolve.online.experiment import OnlineExperimentRun

# how long a page waits for an element or a condition: the dashboard draws its plots and replays
# server-side, and with the suite on every core of a 2-core machine 30 s was not always enough
PATIENCE_MS = 120_000


@pytest.fixture(scope="module")
def arena_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """experiments/online_demo.yaml cut to 20 births (one run, about 3 s)."""
    output = tmp_path_factory.mktemp("online-browser") / "run"
    data = yaml.safe_load((ROOT / "experiments" / "online_demo.yaml").read_text())
    data["simulation"]["world"] = str(ROOT / data["simulation"]["world"])
    data["simulation"]["model_path"] = [str(ROOT / p) for p in data["simulation"]["model_path"]]
    data["online"].update(
        birth_limit=20, evaluation_time=6.0, warmup_time=1.0, snapshot_interval=10.0
    )
    data["evaluator"] = {"type": "serial"}
    data["output"] = str(output)
    run = OnlineExperimentRun(parse_experiment(data), report=lambda _: None, progress=False)
    try:
        assert run.run()
    finally:
        run.store.close()
    return output


@pytest.fixture(scope="module")
def browser(arena_run: Path) -> Iterator[Any]:
    """Chromium, after the run (Playwright's sync API keeps an event loop in this thread)."""
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        _unavailable("Playwright is not installed (pip install playwright)")
    pytest.importorskip("mujoco.studio", reason="the web viewer needs mujoco >= 4.1")
    executable = _chromium()
    with sync_playwright() as playwright:
        launched = playwright.chromium.launch(executable_path=executable, args=CHROMIUM_FLAGS)
        yield launched
        launched.close()


@pytest.fixture(scope="module")
def dashboard(arena_run: Path, browser: Any) -> Iterator[str]:
    process, url = start("dashboard", str(arena_run), "--port", "0", line="dashboard: ")
    yield url
    stop(process)


def samples_at(output: Path, t: float) -> list[tuple[int, float, float]]:
    with sqlite3.connect(output / "experiment.sqlite") as connection:
        return connection.execute(
            "select individual_id, x, y from online_sample where time = ? order by individual_id",
            (t,),
        ).fetchall()


def log_times(output: Path) -> list[float]:
    with sqlite3.connect(output / "experiment.sqlite") as connection:
        rows = connection.execute("select distinct time from online_sample order by time")
        return [t for (t,) in rows]


def shown_robots(page: Any) -> list[int]:
    return page.eval_on_selector_all("#map a.robot", "dots => dots.map(d => Number(d.dataset.id))")


def test_the_online_page_draws_its_plots_and_map_and_links_each_robot(
    browser: Any, dashboard: str, arena_run: Path
) -> None:
    times = log_times(arena_run)
    page = browser.new_page(viewport={"width": 1400, "height": 1200})
    page.set_default_timeout(PATIENCE_MS)
    errors: list[str] = []
    page.on("pageerror", lambda error: errors.append(str(error)))
    page.goto(dashboard + "/")
    page.wait_for_selector("#map a.robot")
    page.wait_for_function(
        "['fitness-births-plot', 'population-plot']"
        ".every(id => document.getElementById(id).naturalWidth > 0)"
    )
    assert page.text_content("#name") == "online_demo"
    cards = page.eval_on_selector_all("#cards .card", "c => c.map(x => x.textContent)")
    assert any(c.startswith("20births") for c in cards) and any("managed" in c for c in cards)
    # live: the latest log, every robot logged then, one dot each
    assert float(page.get_attribute("#map", "data-time")) == times[-1]
    assert shown_robots(page) == [i for i, _, _ in samples_at(arena_run, times[-1])]
    assert page.locator("#map circle.clinic").count() == 1
    assert re.fullmatch(r"\d+(\.\d+)? m", page.text_content("#map .scale-label") or "")
    svg = page.evaluate(
        "async () => (await fetch(document.getElementById('fitness-births-plot').src)).text()"
    )
    assert "births" in re.findall(r"<text[^>]*>([^<]*)</text>", svg)
    page.wait_for_selector("#individuals tbody tr")
    screenshot(page, "online", full_page=True)

    # the slider takes the map back to an earlier log
    earlier = times[2]
    page.eval_on_selector(
        "#time",
        "(slider, t) => { slider.value = String(t); slider.dispatchEvent(new Event('input')); }",
        earlier,
    )
    page.wait_for_function(f"document.getElementById('map').dataset.time === '{earlier!r}'")
    assert shown_robots(page) == [i for i, _, _ in samples_at(arena_run, earlier)]
    assert "latest" not in (page.text_content("#map-when") or "")
    assert not errors

    # a robot's dot leads to its page, which tells its life
    robot = shown_robots(page)[0]
    page.click(f"#map a.robot[data-id='{robot}'] circle")
    page.wait_for_url(f"**/individual/{robot}")
    page.wait_for_selector("#facts .card")
    facts = page.eval_on_selector_all("#facts .card", "c => c.map(x => x.textContent)")
    assert any(f.startswith("birth ") and "born · run 0" in f for f in facts), facts
    assert not errors
    page.close()


def test_the_3d_button_shows_the_arena_in_the_web_viewer(browser: Any, dashboard: str) -> None:
    page = browser.new_page(viewport={"width": 1400, "height": 1000})
    page.set_default_timeout(PATIENCE_MS)
    page.goto(dashboard + "/")
    page.wait_for_selector("#map a.robot")
    assert page.text_content("#replay-3d") == "3D (live)"
    page.click("#replay-3d")
    try:
        page.wait_for_selector("#replay-area iframe", timeout=2 * PATIENCE_MS)
    except Exception:
        raise AssertionError(f"no replay: {page.text_content('#replay-state')}") from None
    assert "run 0" in (page.text_content("#replay-state") or "")
    area = page.locator("#replay-area")
    deadline = time.monotonic() + 90
    fraction = 0.0
    while time.monotonic() < deadline and fraction < 0.002:
        time.sleep(1)
        fraction = coloured_fraction(
            np.asarray(Image.open(BytesIO(area.screenshot())).convert("RGB"))
        )
    screenshot(page, "online-3d")
    assert fraction >= 0.002, "no robots in the arena's 3D view"
    page.close()
