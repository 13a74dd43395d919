"""Revolve's manager_pop.py, ported (experiments/examples/manager_pop.py): it runs through
./revolve.py with simulators, writes Revolve's experiment folder, and a run killed with
SIGKILL and started again ends with the same individuals and fitness as an uninterrupted one."""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

from pyrevolve.experiment.revolve_layout import RevolveLayout

ROOT = Path(__file__).resolve().parents[2]
GENERATIONS, POPULATION, OFFSPRING = 3, 4, 2
TINY_MANAGER = f"""
import sys
sys.path.insert(0, {str(ROOT / "experiments" / "examples")!r})
import manager_pop

async def run():
    await manager_pop.run(
        num_generations={GENERATIONS}, population_size={POPULATION}, offspring_size={OFFSPRING}
    )
"""


def two_free_ports() -> int:
    """A port p with p and p + 1 free (one simulator each)."""
    for _ in range(50):
        with socket.socket() as s:
            s.bind(("127.0.0.1", 0))
            port = s.getsockname()[1]
        try:
            with socket.socket() as s:
                s.bind(("127.0.0.1", port + 1))
            return port
        except OSError:
            continue
    raise RuntimeError("no two consecutive free ports")


def start(manager: Path, name: str) -> subprocess.Popen[str]:
    return subprocess.Popen(
        [
            sys.executable,
            "revolve.py",
            "--simulator-cmd=mujoco",
            "--manager",
            str(manager),
            "--experiment-name",
            name,
            "--n-cores",
            "2",
            "--evaluation-time",
            "2",
            "--port-start",
            str(two_free_ports()),
        ],
        cwd=ROOT,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        env={**os.environ, "PYTHONUNBUFFERED": "1"},
        start_new_session=True,
    )


def finish(process: subprocess.Popen[str], timeout: float = 240) -> str:
    output, _ = process.communicate(timeout=timeout)
    assert process.returncode == 0, output[-3000:]
    return output


@pytest.fixture(scope="module")
def manager(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("manager") / "tiny_manager.py"
    path.write_text(TINY_MANAGER)
    return path


@pytest.fixture(scope="module")
def whole(manager: Path) -> RevolveLayout:
    finish(start(manager, "whole"))
    return RevolveLayout(manager.parent / "data" / "whole" / "1")


def test_manager_pop_writes_revolves_experiment_folder(whole: RevolveLayout) -> None:
    total = POPULATION + (GENERATIONS - 1) * OFFSPRING
    fitness = whole.read_fitness()
    assert sorted(fitness) == list(range(1, total + 1))
    assert any(f is not None and f > 0 for f in fitness.values())
    for robot_id in fitness:
        assert (whole.genotypes / f"genotype_{robot_id}.txt").is_file()
        assert (whole.phenotypes / f"{robot_id}.yaml").is_file()
        assert (whole.descriptors / f"phenotype_measurements_{robot_id}.txt").is_file()
    assert whole.read_behaviour(1) is not None
    for gen in range(GENERATIONS):
        ids = whole.snapshot_ids(gen)
        assert len(ids) == POPULATION
        assert all((whole.generation_folder(gen) / f"brain_{i}.png").is_file() for i in ids)
    assert whole.snapshot_ids(0) == [1, 2, 3, 4]


def test_a_killed_manager_resumes_to_the_same_experiment(
    manager: Path, whole: RevolveLayout
) -> None:
    killed = RevolveLayout(manager.parent / "data" / "killed" / "1")
    process = start(manager, "killed")
    deadline = time.monotonic() + 180
    while len(killed.read_fitness()) < POPULATION + 1:  # into generation 1
        assert process.poll() is None and time.monotonic() < deadline, "no progress"
        time.sleep(0.05)
    os.killpg(process.pid, signal.SIGKILL)
    process.communicate()
    assert len(killed.read_fitness()) < len(whole.read_fitness())
    time.sleep(1.0)  # its simulators notice and exit
    output = finish(start(manager, "killed"))
    assert "Recovered" in output and "bitwise" not in output  # the same software: no warning
    assert len(killed.read_software()) == 2  # the start and the resume
    assert killed.read_fitness() == whole.read_fitness()
    for gen in range(GENERATIONS):
        assert killed.snapshot_ids(gen) == whole.snapshot_ids(gen)
    again = finish(start(manager, "killed"))
    assert "Experiment is already complete." in again


def test_the_folder_records_its_software_and_a_resume_on_other_versions_warns(
    tmp_path: Path,
) -> None:
    import json
    from types import SimpleNamespace

    from pyrevolve.errors import ReproducibilityWarning
    from pyrevolve.experiment_management import ExperimentManagement
    from pyrevolve.software import software_versions

    settings = SimpleNamespace(manager=str(tmp_path / "manager.py"), experiment_name="e", run=1)
    management = ExperimentManagement(settings)
    management.create_exp_folders()
    layout = management.layout
    (started,) = layout.read_software()
    assert started["from_generation"] == 0
    assert {k: started[k] for k in software_versions()} == software_versions()
    layout.fitness_file.write_text("1,0.5\n")
    edited = [{**started, "numpy": "1.0.0"}]
    layout.software_file.write_text(json.dumps(edited))
    with pytest.warns(ReproducibilityWarning, match=r"numpy 1\.0\.0.*numpy changed"):
        assert ExperimentManagement(settings).read_recovery_state(4, 2) == (-1, True, 2)
    assert [s["numpy"] for s in layout.read_software()] == ["1.0.0", software_versions()["numpy"]]
