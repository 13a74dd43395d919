"""A full disk during an online run: `revolve evolve` ends with one line naming the file and
the problem (no traceback, exit status 2), and the run, moved to a disk with space, resumes
from its last snapshot to the records and database of a run that never stopped. The disk is a
small tmpfs, so this needs root (it skips elsewhere)."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import yaml
from evolve_helpers import ROOT, TRACEBACK
from test_full_disk import small_disk

from pyrevolve.online.records import RECORDS

GENOTYPE = {
    "min_parts": 4, "max_parts": 10, "init_n_parts_mu": 7,
    "mutation_p_mutate_oscillators": 0.8, "mutation_p_duplicate_subtree": 0.2,
}  # fmt: skip


def online(output: Path) -> dict:
    return {
        "name": "online_disk",
        "seed": 3,
        "output": str(output),
        "genotype": "direct_tree",
        "genotype_config": GENOTYPE,
        "population": {"crossover_probability": 0.5},
        "simulation": {
            "world": str(ROOT / "worlds" / "plane.world"),
            "model_path": [str(ROOT / "models")],
        },
        "online": {
            "population_size": 6, "population_limit": 10, "birth_limit": 16,
            "tournament_size": 2, "evaluation_time": 4.0, "warmup_time": 1.0,
            "timestep": 0.005, "snapshot_interval": 10.0,
        },
    }  # fmt: skip


def evolve(data: dict, path: Path) -> subprocess.CompletedProcess[str]:
    path.write_text(yaml.safe_dump(data))
    command = [sys.executable, "-m", "pyrevolve.cli", "evolve", str(path), "--no-report", "-q"]
    return subprocess.run(command, cwd=ROOT, capture_output=True, text=True, timeout=300)


def test_a_full_disk_stops_an_online_run_with_one_line_and_it_resumes(tmp_path: Path) -> None:
    reference = tmp_path / "reference"
    assert evolve(online(reference), tmp_path / "reference.yaml").returncode == 0
    with small_disk(tmp_path / "disk", "480k") as disk:
        output = disk / "out"
        result = evolve(online(output), tmp_path / "full.yaml")
        assert result.returncode == 2, result.stderr
        assert TRACEBACK not in result.stderr
        lines = result.stderr.splitlines()
        assert len(lines) == 1 and lines[0].startswith(f"error: {output}")
        assert "No space left on device" in lines[0] or "disk is full" in lines[0]
        assert (output / "run_0" / "snapshot.pickle").exists()  # it stopped mid-run
        moved = tmp_path / "moved"
        shutil.copytree(output, moved)
    resumed = evolve(online(moved), tmp_path / "moved.yaml")
    assert resumed.returncode == 0, resumed.stderr
    assert "resuming from its snapshot" in resumed.stdout
    for name in RECORDS:
        assert (moved / "run_0" / name).read_bytes() == (reference / "run_0" / name).read_bytes()
