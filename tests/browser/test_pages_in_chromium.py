"""The dashboard and the web viewer in a real browser: Debian's Chromium, headless, driven by
Playwright (its own browser builds are never downloaded). Each page's screenshot is written to
build/test-artefacts/browser/ (or $REVOLVE_TEST_ARTEFACTS).

Without Playwright or Chromium these tests skip, saying how to install them; `.ci/run` installs
both and sets REVOLVE_REQUIRE_BROWSER=1, so there they fail instead.
"""

from __future__ import annotations

import os
import re
import shutil
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from io import BytesIO
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from PIL import Image

from pyrevolve.experiment.config import parse_experiment
from pyrevolve.experiment.reader import ExperimentReader
from pyrevolve.experiment.runner import ExperimentRun

ROOT = Path(__file__).resolve().parents[2]
SPIDER = ROOT / "experiments" / "examples" / "yaml" / "spider.yaml"
ARTEFACTS = Path(os.environ.get("REVOLVE_TEST_ARTEFACTS", ROOT / "build" / "test-artefacts"))
CHROMIUM_FLAGS = [
    "--no-sandbox",  # CI runs as root
    "--use-angle=swiftshader",  # WebGL on the CPU: the web viewer renders without a GPU
    "--enable-unsafe-swiftshader",
]

# how long a page waits for an element or a condition: the dashboard draws its plots and replays
# server-side, and with the suite on every core of a 2-core machine 30 s was not always enough
PATIENCE_MS = 120_000


def _unavailable(why: str) -> None:
    if os.environ.get("REVOLVE_REQUIRE_BROWSER") == "1":
        pytest.fail(f"REVOLVE_REQUIRE_BROWSER=1 but {why}")
    pytest.skip(why)


def _chromium() -> str:
    for name in (os.environ.get("REVOLVE_CHROMIUM"), "chromium", "chromium-browser"):
        if name and (path := shutil.which(name)):
            return path
    _unavailable("no Chromium (apt-get install chromium)")
    raise AssertionError  # unreachable


@pytest.fixture(scope="module")
def browser(experiment: Path) -> Iterator[Any]:
    """Chromium (after the experiment ran: Playwright's sync API keeps an event loop running
    in this thread, where ExperimentRun cannot start its own)."""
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


def screenshot(page: Any, name: str, **options: Any) -> np.ndarray:
    """Save a screenshot as an artefact; returns it as an RGB array."""
    folder = ARTEFACTS / "browser"
    folder.mkdir(parents=True, exist_ok=True)
    png = page.screenshot(path=str(folder / f"{name}.png"), **options)
    return np.asarray(Image.open(BytesIO(png)).convert("RGB"))


def coloured_fraction(pixels: np.ndarray) -> float:
    """The share of strongly coloured pixels: the robot (the ground and sky are grey)."""
    rgb = pixels.astype(float)
    saturation = rgb.max(axis=2) - rgb.min(axis=2)
    return float((saturation > 80).mean())


def start(*args: str, line: str) -> tuple[subprocess.Popen[str], str]:
    """``revolve ARGS``, once it printed ``LINE URL``; returns the process and the URL."""
    process = subprocess.Popen(
        [sys.executable, "-m", "pyrevolve.cli", *args],
        cwd=ROOT,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    assert process.stdout is not None
    for text in process.stdout:
        if text.startswith(line):
            return process, text.removeprefix(line).split()[0].rstrip("/")
    process.kill()
    raise AssertionError(process.stderr.read() if process.stderr else "no URL")


def stop(process: subprocess.Popen[str]) -> None:
    process.send_signal(signal.SIGINT)
    try:
        process.wait(timeout=30)
    except subprocess.TimeoutExpired:
        process.kill()
    assert process.returncode == 0


@pytest.fixture(scope="module")
def experiment(tmp_path_factory: pytest.TempPathFactory) -> Path:
    output = tmp_path_factory.mktemp("browser") / "run"
    data = {
        "name": "browsed",
        "seed": 3,
        "output": str(output),
        "genotype_config": {"min_parts": 4, "max_parts": 8, "init_n_parts_mu": 6},
        "population": {"size": 5, "offspring": 5, "generations": 4},
        "simulation": {
            "world": str(ROOT / "worlds" / "plane.world"),
            "model_path": [str(ROOT / "models")],
            "evaluation_time": 2.0,
            "grace_time": 0.2,
        },
        "evaluator": {"type": "serial", "timeout": 60},
    }
    ExperimentRun(parse_experiment(data), report=lambda _: None, progress=False).run()
    return output


@pytest.fixture(scope="module")
def dashboard(experiment: Path, browser: Any) -> Iterator[str]:
    process, url = start("dashboard", str(experiment), "--port", "0", line="dashboard: ")
    yield url
    stop(process)


def test_the_dashboard_plots_the_generations_and_sorts_its_table(
    browser: Any, dashboard: str, experiment: Path
) -> None:
    with ExperimentReader(experiment) as reader:
        stored = [i for i in reader.individuals()]
    page = browser.new_page(viewport={"width": 1280, "height": 1500})
    page.set_default_timeout(PATIENCE_MS)
    errors: list[str] = []
    page.on("pageerror", lambda error: errors.append(str(error)))
    page.goto(dashboard + "/")
    page.wait_for_selector("#individuals tbody tr")
    page.wait_for_function(
        "['fitness-plot', 'measures-plot']"
        ".every(id => document.getElementById(id).naturalWidth > 0)"
    )
    assert page.text_content("#name") == "browsed"
    assert page.text_content("#status") == "finished"
    # the fitness plot the page shows has a tick per generation
    svg = page.evaluate(
        "async () => (await fetch(document.getElementById('fitness-plot').src)).text()"
    )
    assert {"0", "1", "2", "3"} <= set(re.findall(r"<text[^>]*>([^<]*)</text>", svg))

    def shown_ids() -> list[int]:
        return [
            int(i)
            for i in page.eval_on_selector_all(
                "#individuals tbody tr", "rows => rows.map(r => r.dataset.id)"
            )
        ]

    by_fitness = sorted(stored, key=lambda i: (-(i.fitness or -1e9), i.id))
    assert shown_ids() == [i.id for i in by_fitness]  # best first, at first
    page.click("th[data-key=generation]")
    assert shown_ids() == [i.id for i in sorted(stored, key=lambda i: (i.generation, i.id))]
    page.click("th[data-key=generation]")
    assert shown_ids() == [i.id for i in sorted(stored, key=lambda i: (-i.generation, i.id))]
    page.click("th[data-key=fitness]")
    assert shown_ids() == [i.id for i in by_fitness]
    page.wait_for_function(
        "[...document.querySelectorAll('#individuals img.thumb')].slice(0, 3)"
        ".every(img => img.complete && img.naturalWidth > 0)"
    )
    screenshot(page, "dashboard", full_page=True)
    assert not errors
    page.close()


def test_an_individual_page_shows_its_ancestry_and_replays_it(
    browser: Any, dashboard: str, experiment: Path
) -> None:
    with ExperimentReader(experiment) as reader:
        youngest = max(reader.individuals(), key=lambda i: (i.generation, i.fitness or 0))
        ancestry = reader.ancestry(youngest.id)
    page = browser.new_page(viewport={"width": 1280, "height": 1000})
    page.set_default_timeout(PATIENCE_MS)
    page.goto(dashboard + "/")
    # one click on the individual's ▶ in the table: its page, and its replay starting
    page.click(f"#individuals tr[data-id='{youngest.id}'] a.play")
    page.wait_for_url(f"**/individual/{youngest.id}?replay")
    page.wait_for_selector("#ancestry .chip")
    chips = page.eval_on_selector_all("#ancestry .chip", "c => c.map(x => Number(x.dataset.id))")
    assert sorted(chips) == sorted(ancestry)
    rows = page.eval_on_selector_all(
        "#ancestry .generation", "g => g.map(x => Number(x.dataset.generation))"
    )
    assert rows[-1] == 0 and rows == sorted(rows, reverse=True)
    page.wait_for_function(
        "['body', 'brain'].every(id => document.getElementById(id).naturalWidth > 0)"
    )
    screenshot(page, "individual", full_page=True)

    try:
        page.wait_for_selector("#replay-area iframe", timeout=2 * PATIENCE_MS)
    except Exception:
        raise AssertionError(f"no replay: {page.text_content('#replay-state')}") from None
    area = page.locator("#replay-area")
    area.scroll_into_view_if_needed()
    deadline = time.monotonic() + 60
    fraction = 0.0
    while time.monotonic() < deadline and fraction < 0.001:
        time.sleep(1)
        fraction = coloured_fraction(
            np.asarray(Image.open(BytesIO(area.screenshot())).convert("RGB"))
        )
    screenshot(page, "replay")
    assert fraction >= 0.001, "the replay's robot never appeared"
    page.close()


def test_the_web_viewer_shows_the_robot(browser: Any) -> None:
    process, url = start(
        "robot", "view", str(SPIDER), "--web", "--port", "0", "--z", "0.1", line="web viewer: "
    )
    try:
        page = browser.new_page(viewport={"width": 900, "height": 600})
        page.set_default_timeout(PATIENCE_MS)
        page.goto(url + "/")
        deadline = time.monotonic() + 60
        fraction = 0.0
        while time.monotonic() < deadline and fraction < 0.002:
            time.sleep(1)
            fraction = coloured_fraction(screenshot(page, "web-viewer"))
        assert fraction >= 0.002, "no robot in the web viewer's picture"
        page.close()
    finally:
        stop(process)
