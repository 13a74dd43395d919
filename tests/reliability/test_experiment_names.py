"""Experiment names are plain names (they become folders: output/NAME, data/NAME/RUN); anything
else is a clear error naming the field, before anything is written."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

import pytest
from evolve_helpers import TRACEBACK, experiment, write_experiment

from pyrevolve.errors import RevolveError
from pyrevolve.experiment.config import ExperimentError, load_experiment, parse_experiment
from pyrevolve.experiment_management import ExperimentManagement

NOT_PLAIN = [
    "../x",
    "a/b",
    "",
    ".",
    "..",
    "../../escaped",
    "/abs",
    "a\\b",
    ".hidden",
    "a b",
    "x..y",
]


@pytest.mark.parametrize("name", NOT_PLAIN)
def test_names_that_are_not_plain_are_rejected_naming_the_field(tmp_path: Path, name: str) -> None:
    data = experiment(tmp_path / "out", name=name)
    del data["output"]  # the default, output/NAME, is where a bad name would escape
    with pytest.raises(ExperimentError, match=r"^name: ") as error:
        parse_experiment(data)
    message = str(error.value)
    assert "plain name" in message or "must not be empty" in message
    assert "\n" not in message


@pytest.mark.parametrize("name", ["demo", "tiny-0a1b2c", "run.2", "Exp_3", "évolution"])
def test_plain_names_are_accepted(tmp_path: Path, name: str) -> None:
    data = experiment(tmp_path, name=name)
    del data["output"]
    assert parse_experiment(data).output_dir == Path("output") / name


def test_a_name_that_is_not_text_is_rejected(tmp_path: Path) -> None:
    with pytest.raises(ExperimentError, match=r"^name: expected text"):
        parse_experiment({**experiment(tmp_path), "name": 12})


def test_revolve_evolve_refuses_an_escaping_name_in_one_line_and_writes_nothing(
    tmp_path: Path,
) -> None:
    work = tmp_path / "work"
    work.mkdir()
    data = experiment(tmp_path, name="../../escaped")
    del data["output"]
    path = write_experiment(work / "exp.yaml", data)
    with pytest.raises(ExperimentError, match=r"exp\.yaml: name: '\.\./\.\./escaped' is not a"):
        load_experiment(path)
    result = subprocess.run(
        [sys.executable, "-m", "pyrevolve.cli", "evolve", str(path), "-q"],
        cwd=work,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert result.returncode == 2
    assert TRACEBACK not in result.stderr
    assert result.stderr.splitlines() == [
        f"error: {path}: name: '../../escaped' is not a plain name (letters, digits, '_', '-' "
        f"and '.', starting with a letter or a digit; no '/', spaces or '..')"
    ]
    # nothing written: not output/../../escaped (which is tmp_path/escaped), not output/
    assert sorted(p.name for p in tmp_path.rglob("*")) == ["exp.yaml", "work"]


@pytest.mark.parametrize(
    ("field", "settings"),
    [
        ("--experiment-name", {"experiment_name": "../x", "run": 1}),
        ("--experiment-name", {"experiment_name": "a/b", "run": 1}),
        ("--run", {"experiment_name": "e", "run": "../1"}),
        ("--run", {"experiment_name": "e", "run": "."}),
    ],
)
def test_experiment_management_refuses_names_that_leave_its_data_folder(
    tmp_path: Path, field: str, settings: dict
) -> None:
    namespace = SimpleNamespace(manager=str(tmp_path / "manager.py"), **settings)
    with pytest.raises(RevolveError, match=rf"^{field}: "):
        ExperimentManagement(namespace)
    assert list(tmp_path.iterdir()) == []
