"""experiments/compare_online_offline.py: online and offline runs at one birth budget, one plot
and one table (a tiny budget with short evaluations)."""

from __future__ import annotations

import importlib.util
import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "experiments" / "compare_online_offline.py"


def load_script():
    spec = importlib.util.spec_from_file_location("compare_online_offline", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # its dataclass looks its module up
    spec.loader.exec_module(module)
    return module


def test_offline_generations_fit_the_birth_budget() -> None:
    generations = load_script().offline_generations
    assert generations(3000, 15, 15) == 200 and generations(3000, 15, 1) == 2986
    assert generations(105, 15, 15) == 7  # 15 + 6·15 = 105
    assert generations(100, 15, 15) == 6  # 90 births: a seventh generation would be 105
    assert generations(15, 15, 15) == 1 and generations(20, 15, 1) == 6


def test_a_tiny_comparison_plots_and_tabulates_every_method(tmp_path: Path) -> None:
    command = [
        sys.executable, str(SCRIPT), "--births", "20", "--output", str(tmp_path),
        "--evaluation-time", "1", "--warmup-time", "0.5", "--evaluator", "serial",
    ]  # fmt: skip
    result = subprocess.run(command, cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    png = tmp_path / "fitness_births.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 20_000
    table = result.stdout.split("method", 1)[1]
    labels = [
        "online (scheme C)", "(15+15)", "(15,15)", "(15+1)", "random parents & survivors",
        "random search",
    ]  # fmt: skip
    rows = {}
    for line in table.splitlines():
        for label in labels:
            if line.startswith(label + " "):
                rows[label] = line[len(label) :].split()
    assert set(rows) == set(labels), result.stdout
    # births: the online limit; offline the generations that fit (15 + 0·15; 15 + 5·1)
    births = {label: int(row[0]) for label, row in rows.items()}
    assert births == {
        "online (scheme C)": 20, "(15+15)": 15, "(15,15)": 15, "(15+1)": 20,
        "random parents & survivors": 15, "random search": 15,
    }  # fmt: skip
    summary = {s["method"]: s for s in json.loads((tmp_path / "summary.json").read_text())}
    assert set(summary) == {
        "online", "plus_15_15", "comma_15_15", "plus_15_1", "random", "random_search",
    }  # fmt: skip
    for s in summary.values():
        assert 0 <= s["mean_last_15"] <= s["final_best"] <= 1.0 and s["wall_seconds"] > 0
    assert "[online]" in result.stdout and "[plus_15_1]" in result.stdout  # progress lines

    # run again: every finished experiment is reused, only the plot and table are made anew
    again = subprocess.run(command, cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert again.returncode == 0, again.stderr
    assert again.stdout.count("has already finished") == 6
    assert again.stdout.split("method", 1)[1].split("plot:")[0] == table.split("plot:")[0]
