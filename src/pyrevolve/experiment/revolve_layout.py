"""Revolve's experiment folder layout (tutorial-era ``experiment_management``), written by the
live `pyrevolve.experiment_management.ExperimentManagement` and by ``revolve export --format
revolve`` from a database::

    ROOT/data_fullevolution/fitness.csv                       id,fitness lines (None: no fitness)
    ROOT/data_fullevolution/phenotypes/{id}.yaml
    ROOT/data_fullevolution/genotypes/genotype_{id}.txt
    ROOT/data_fullevolution/descriptors/phenotype_measurements_{id}.txt   key value lines
    ROOT/data_fullevolution/descriptors/behavioural/behavior_desc_{id}.txt  key value lines
    ROOT/data_fullevolution/failed_eval_robots/               genotype + phenotype of failed ones
    ROOT/selectedpop_{gen}/body_{id}.png, brain_{id}.png      per survivor of generation gen
    ROOT/software.json                   the software of each session (start, resumes); ours
    ROOT/status.txt                      running, interrupted (by Ctrl-C) or finished; ours
    ROOT/selectedpop_to_recover.txt      "generation next_id" (later Revolve's recovery state)

Numbers are written with ``repr`` (floats round-trip exactly), so a run resumed from these files
continues with the very fitness values it stored. Every file is written whole or not at all
(written beside, then renamed into place), so a run killed or stopped by a full disk leaves no
empty or cut-off file; fitness.csv is appended a line at a time, and a last line without its
newline (cut off) is ignored.
"""

from __future__ import annotations

import json
import os
import shutil
import time
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ..software import SoftwareSession
from .safe_io import atomic_path, write_text_atomically

if TYPE_CHECKING:
    from ..revolve_bot import RevolveBot

__all__ = ["RevolveLayout", "flatten", "parse_value", "text"]


def flatten(values: Mapping[str, Any], prefix: str = "") -> dict[str, Any]:
    """Nested mappings become dotted keys: ``{"d": {"x": 1}}`` → ``{"d.x": 1}``."""
    flat: dict[str, Any] = {}
    for key, value in values.items():
        name = f"{prefix}{key}"
        if isinstance(value, Mapping):
            flat.update(flatten(value, f"{name}."))
        else:
            flat[name] = value
    return flat


def text(value: Any) -> str:
    """Python's own spelling (``repr`` for floats: exact), ``None`` for missing values."""
    return repr(value) if isinstance(value, float) else str(value)


def parse_value(word: str) -> Any:
    """The inverse of `text` for what the layout holds: None, ints, floats, else the text."""
    if word == "None":
        return None
    for kind in (int, float):
        try:
            return kind(word)
        except ValueError:
            pass
    return word


def key_value_lines(values: Mapping[str, Any]) -> str:
    return "".join(f"{key} {text(value)}\n" for key, value in flatten(values).items())


def _replace(path: Path, text: str) -> None:
    """Write ``path`` atomically: a process killed meanwhile (or a full disk) leaves the old
    file or the new, never a part of one."""
    write_text_atomically(path, text)


def render_pictures(robot: Any, body: Path, brain: Path) -> None:
    """``robot``'s body and brain pictures, each written whole or not at all."""
    with atomic_path(body) as partial:
        robot.render_body(partial)
    with atomic_path(brain) as partial:
        robot.render_brain(partial)


class RevolveLayout:
    """The folders and files of one experiment under ``root``."""

    def __init__(self, root: str | os.PathLike[str]):
        self.root = Path(root)
        self.data = self.root / "data_fullevolution"
        self.phenotypes = self.data / "phenotypes"
        self.genotypes = self.data / "genotypes"
        self.descriptors = self.data / "descriptors"
        self.behavioural = self.descriptors / "behavioural"
        self.failed = self.data / "failed_eval_robots"
        self.fitness_file = self.data / "fitness.csv"
        self.software_file = self.root / "software.json"
        self.recovery_file = self.root / "selectedpop_to_recover.txt"
        self.status_file = self.root / "status.txt"

    def create(self) -> None:
        for folder in (self.phenotypes, self.genotypes, self.behavioural, self.failed):
            folder.mkdir(parents=True, exist_ok=True)

    def generation_folder(self, gen_num: int) -> Path:
        return self.root / f"selectedpop_{gen_num}"

    # --- writing -------------------------------------------------------------------------------
    def write_genotype(self, robot_id: Any, genotype_text: str) -> None:
        _replace(self.genotypes / f"genotype_{robot_id}.txt", genotype_text)

    def write_phenotype(self, robot_id: Any, phenotype_yaml: str) -> None:
        _replace(self.phenotypes / f"{robot_id}.yaml", phenotype_yaml)

    def write_measurements(self, robot_id: Any, morphology: Mapping[str, Any]) -> None:
        path = self.descriptors / f"phenotype_measurements_{robot_id}.txt"
        _replace(path, key_value_lines(morphology))

    def write_behaviour(self, robot_id: Any, behaviour: Mapping[str, Any]) -> None:
        path = self.behavioural / f"behavior_desc_{robot_id}.txt"
        _replace(path, key_value_lines(behaviour))

    def write_fitness(self, rows: Iterable[tuple[Any, Any]]) -> None:
        """The whole fitness.csv, a line per row as ``rows`` yields them (the file appears
        when they are all written)."""
        with atomic_path(self.fitness_file) as partial, partial.open("w") as handle:
            for i, f in rows:
                handle.write(f"{i},{text(f)}\n")

    def append_fitness(self, robot_id: Any, fitness: Any) -> None:
        """One line, written with a single call and flushed: a killed run leaves whole lines
        (or, at worst, one cut-off last line, which `read_fitness` skips)."""
        with open(self.fitness_file, "a") as file:
            file.write(f"{robot_id},{text(fitness)}\n")

    def write_failed(
        self, robot_id: Any, genotype_text: str, phenotype_yaml: str, why: str
    ) -> None:
        _replace(self.failed / f"genotype_{robot_id}.txt", genotype_text)
        _replace(self.failed / f"{robot_id}.yaml", phenotype_yaml)
        _replace(self.failed / f"{robot_id}.txt", f"{why}\n")

    def write_software(self, sessions: Iterable[Mapping[str, Any]]) -> None:
        """software.json: one entry per session, ``from_generation``, ``started`` and the
        versions (`pyrevolve.software`)."""
        _replace(self.software_file, json.dumps([dict(s) for s in sessions], indent=2) + "\n")

    def write_recovery_state(self, generation: int, next_id: int) -> None:
        """``generation next_id`` in selectedpop_to_recover.txt."""
        _replace(self.recovery_file, f"{generation} {next_id}")

    def write_status(self, status: str) -> None:
        """``running``, ``interrupted`` or ``finished`` in status.txt."""
        _replace(self.status_file, f"{status}\n")

    def read_status(self) -> str | None:
        """What status.txt says (None: no such file, e.g. a folder Revolve itself wrote)."""
        if not self.status_file.is_file():
            return None
        return self.status_file.read_text().strip() or None

    def append_software(self, from_generation: int, versions: Mapping[str, str]) -> None:
        session = SoftwareSession(time.time(), from_generation, dict(versions))
        self.write_software([*self.read_software(), session.to_dict()])

    @staticmethod
    def picture_names(robot_id: Any) -> tuple[str, str]:
        return f"body_{robot_id}.png", f"brain_{robot_id}.png"

    def write_pictures(self, gen_num: int, robot_id: Any, robot: RevolveBot | str) -> None:
        """``body_{id}.png`` and ``brain_{id}.png`` in ``selectedpop_{gen_num}``; copied from the
        latest earlier generation that has them (drawing takes ~0.1 s a robot)."""
        folder = self.generation_folder(gen_num)
        folder.mkdir(parents=True, exist_ok=True)
        names = self.picture_names(robot_id)
        for earlier in range(gen_num - 1, -1, -1):
            source = self.generation_folder(earlier)
            if all((source / name).is_file() for name in names):
                for name in names:
                    with atomic_path(folder / name) as partial:
                        shutil.copyfile(source / name, partial)
                return
            if not source.is_dir():
                break
        if isinstance(robot, str):
            from ..revolve_bot import RevolveBot

            loaded = RevolveBot()
            loaded.load_yaml(robot)
            robot = loaded
        render_pictures(robot, folder / names[0], folder / names[1])

    # --- reading -------------------------------------------------------------------------------
    def read_fitness(self) -> dict[int, float | None]:
        """id → fitness from fitness.csv; a later line for an id wins, broken lines are skipped,
        and so is a last line without its newline (cut off: its number may be too)."""
        out: dict[int, float | None] = {}
        if not self.fitness_file.is_file():
            return out
        content = self.fitness_file.read_text()
        lines = content.splitlines()
        if lines and not content.endswith("\n"):
            lines.pop()
        for line in lines:
            robot_id, _, value = line.partition(",")
            try:
                out[int(robot_id)] = None if value == "None" else float(value)
            except ValueError:
                continue
        return out

    def read_recovery_state(self) -> tuple[int, int] | None:
        """``(generation, next_id)`` from selectedpop_to_recover.txt, or None without one."""
        if not self.recovery_file.is_file():
            return None
        words = self.recovery_file.read_text().split()
        if len(words) != 2 or not all(w.lstrip("-").isdigit() for w in words):
            raise ValueError(f"{self.recovery_file}: expected 'generation next_id', got {words}")
        return int(words[0]), int(words[1])

    def read_software(self) -> list[dict[str, Any]]:
        """The sessions in software.json, oldest first ([] when there is none)."""
        if not self.software_file.is_file():
            return []
        return list(json.loads(self.software_file.read_text()))

    def read_behaviour(self, robot_id: Any) -> dict[str, Any] | None:
        path = self.behavioural / f"behavior_desc_{robot_id}.txt"
        if not path.is_file():
            return None
        values = {}
        for line in path.read_text().splitlines():
            key, _, word = line.partition(" ")
            if key:
                values[key] = parse_value(word)
        return values

    def snapshot_ids(self, gen_num: int) -> list[int]:
        """The ids whose body picture is in ``selectedpop_{gen_num}``, in id order."""
        folder = self.generation_folder(gen_num)
        if not folder.is_dir():
            return []
        ids = []
        for path in folder.glob("body_*.png"):
            try:
                ids.append(int(path.stem.removeprefix("body_")))
            except ValueError:
                continue
        return sorted(ids)
