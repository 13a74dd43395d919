"""Revolve's ``ExperimentManagement``: the experiment folder of a manager script, and resuming it
(Revolve's pyrevolve/experiment_management.py, the tutorial-era folder layout), for scripts
ported from Revolve; the master and later recovery calls work too.

``ExperimentManagement(settings)`` keeps its files in ``dirname(settings.manager)/data/
{experiment_name}/{run}`` in the layout of `pyrevolve.experiment.revolve_layout`. Given to a
`PopulationConfig` as ``experiment_management``, it receives each individual's genotype and
phenotype when the individual is made, and its behaviour and fitness when it is evaluated;
``export_snapshots(individuals, gen_num)`` writes the survivors' pictures to
``selectedpop_{gen_num}``. After a crash, ``read_recovery_state`` finds the last complete
snapshot, and `Population.load_snapshot` / `Population.load_offspring` reload it and the
offspring evaluated since, as Revolve's ``manager_pop.py`` does. Fitness values are stored
exactly, so the resumed run continues as the uninterrupted one would have, on the same
software: ``software.json`` records the versions of the start and of every resume, and a resume
on other versions warns (`ReproducibilityWarning`).

``revolve evolve`` does not use this (it resumes from its database, one committed row per
individual); this is the compatibility path for Revolve manager scripts.

The experiment name and run are plain names (they are folder names): anything else, such as
``../elsewhere``, is a `RevolveError`. Files are written whole or not at all. Run by the
launcher (``./revolve.py --manager``), a Ctrl-C stops the manager and the launcher calls
`interrupt_experiments`: each live experiment is recorded as interrupted (``status.txt``) and
one line says how to resume it; when the manager's ``run()`` returns, `finish_experiments`
records them as finished.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import weakref
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from .errors import RevolveError
from .evolution.individual import Individual
from .experiment.names import check_plain_name
from .experiment.revolve_layout import RevolveLayout, render_pictures
from .genotype.random_streams import call_with_rng, rng_for
from .software import KEYS, software_versions, warn_on_resume

__all__ = ["ExperimentManagement", "finish_experiments", "interrupt_experiments"]

_LIVE: weakref.WeakSet[ExperimentManagement] = weakref.WeakSet()  # started or resumed


def interrupt_experiments(command: str = "") -> list[str]:
    """After Ctrl-C: record every experiment started or resumed in this process as
    interrupted; one line for each, saying how to resume it (``command``: the command line
    that ran it)."""
    lines = []
    for management in list(_LIVE):
        lines.append(management.mark_interrupted(command))
    _LIVE.clear()
    return lines


def finish_experiments() -> None:
    """After the manager's ``run()`` returned: record its experiments as finished."""
    for management in list(_LIVE):
        with contextlib.suppress(OSError):
            management.layout.write_status("finished")
    _LIVE.clear()


def _as_dict(measures: Any) -> dict[str, Any] | None:
    if measures is None:
        return None
    if hasattr(measures, "to_dict"):
        return measures.to_dict()
    if hasattr(measures, "items"):
        return dict(measures.items())
    raise TypeError(f"behavioural measurements {measures!r} are neither a mapping nor to_dict()")


def _numeric_id(robot_id: int | str) -> int:
    """5 for 5, "5" or Revolve's phenotype id "robot_5"."""
    if isinstance(robot_id, str):
        text = robot_id.removeprefix("robot_")
        if not text.isdigit():
            raise ValueError(f"not a robot id: {robot_id!r} (expected N or 'robot_N')")
        return int(text)
    return int(robot_id)


class ExperimentManagement:
    """``ExperimentManagement(settings)``: reads ``settings.manager``, ``experiment_name`` and
    ``run`` (the `pyrevolve.parser` options)."""

    def __init__(self, settings: Any):
        self.settings = settings
        manager = getattr(settings, "manager", None) or ""
        name = getattr(settings, "experiment_name", None) or "default_experiment"
        run = str(getattr(settings, "run", "1"))
        check_plain_name(name, "--experiment-name")  # data/NAME/RUN stays inside data/
        check_plain_name(run, "--run")
        self._experiment_folder = Path(os.path.dirname(manager)) / "data" / name / run
        self.layout = RevolveLayout(self._experiment_folder)
        self._fitness_cache: tuple[tuple[int, int] | None, dict[int, float | None]] | None = None
        self.last_generation: int | None = None  # the last complete snapshot

    @property
    def experiment_folder(self) -> Path:
        return self._experiment_folder

    @property
    def data_folder(self) -> Path:
        return self.layout.data

    def generation_folder(self, gen_num: int) -> Path:
        return self.layout.generation_folder(gen_num)

    # --- starting ------------------------------------------------------------------------------
    def create_exp_folders(self) -> None:
        """Start afresh: the experiment folder is deleted, then made empty (as Revolve did)."""
        if self._experiment_folder.exists():
            shutil.rmtree(self._experiment_folder)
        self.layout.create()
        self.layout.append_software(0, software_versions())
        self._started()

    def experiment_is_new(self) -> bool:
        """True when there is nothing to resume (no folder, or no fitness recorded yet)."""
        file = self.layout.fitness_file
        return not file.is_file() or file.stat().st_size == 0

    # --- the Population's hooks ----------------------------------------------------------------
    def export_genotype(self, individual: Individual) -> None:
        self.layout.write_genotype(individual.id, individual.genotype.to_text())

    def export_phenotype(self, individual: Individual) -> None:
        robot = individual.phenotype
        self.layout.write_phenotype(individual.id, robot.to_yaml())
        if hasattr(robot, "measure_body"):
            self.layout.write_measurements(individual.id, robot.measure_body().to_dict())

    def export_behavior_measures(self, robot_id: Any, measures: Any) -> None:
        values = _as_dict(measures)
        if values is not None:
            self.layout.write_behaviour(robot_id, values)

    def export_fitness(self, individual: Individual) -> None:
        self.layout.append_fitness(individual.id, individual.fitness)

    def export_fitnesses(self, individuals: Iterable[Individual]) -> None:
        for individual in individuals:
            self.export_fitness(individual)

    def export_phenotype_images(self, dirpath: str, individual: Individual) -> None:
        """``body_{id}.png`` and ``brain_{id}.png`` in ``experiment_folder/dirpath``."""
        folder = self._experiment_folder / dirpath
        folder.mkdir(parents=True, exist_ok=True)
        body, brain = self.layout.picture_names(individual.id)
        render_pictures(individual.phenotype, folder / body, folder / brain)

    def export_failed_eval_robot(self, individual: Individual) -> None:
        self.layout.write_failed(
            individual.id,
            individual.genotype.to_text(),
            individual.phenotype.to_yaml(),
            f"evaluation failed {individual.failed_eval_attempt_count} times",
        )

    def export_snapshots(self, individuals: Iterable[Individual], gen_num: int) -> None:
        """``selectedpop_{gen_num}/body_{id}.png`` and ``brain_{id}.png`` for each survivor."""
        folder = self.generation_folder(gen_num)
        if folder.exists():
            shutil.rmtree(folder)  # a snapshot half-written before a crash
        folder.mkdir(parents=True)
        for individual in individuals:
            self.layout.write_pictures(gen_num, individual.id, individual.phenotype)
        self.last_generation = gen_num

    # --- resuming ------------------------------------------------------------------------------
    def update_recovery_state(self, generation: int, next_id: int) -> None:
        """Record that generation ``generation`` is complete and ``next_id`` is the next
        robot id (later Revolve: ``selectedpop_to_recover.txt``, replaced atomically)."""
        self.layout.write_recovery_state(int(generation), int(next_id))

    def read_recovery_state(
        self, population_size: int | None = None, offspring_size: int | None = None
    ) -> tuple[int, bool, int] | tuple[int, int]:
        """Where to resume.

        * ``read_recovery_state(population_size, offspring_size)`` (Revolve's master form):
          ``(gen_num, has_offspring, next_robot_id)``, from the folder itself: the last
          generation whose snapshot is complete (-1: none), whether offspring of the next one
          were evaluated since, and the id after the last one with a recorded fitness.
        * ``read_recovery_state()`` (the later form): ``(gen_num, next_robot_id)`` as the
          last `update_recovery_state` recorded them.
        """
        if population_size is None and offspring_size is None:
            state = self.layout.read_recovery_state()
            if state is None:
                raise RevolveError(
                    f"{self.layout.recovery_file}: no recovery state recorded (the script never "
                    f"called update_recovery_state); read_recovery_state(population_size, "
                    f"offspring_size) recovers from the snapshots instead"
                )
            self._record_resume(state[0] + 1)
            return state
        if population_size is None or offspring_size is None:
            raise TypeError("read_recovery_state takes both population_size and offspring_size")
        gen_num = -1
        candidate = 0
        while self.generation_folder(candidate).is_dir():
            if len(self.layout.snapshot_ids(candidate)) == population_size:
                gen_num = candidate
            candidate += 1
        last_id = max(self.layout.read_fitness(), default=0)
        expected = population_size + gen_num * offspring_size if gen_num >= 0 else 0
        self._record_resume(gen_num + 1)
        return gen_num, last_id > expected, last_id + 1

    def _record_resume(self, from_generation: int) -> None:
        """Warn when this session's software differs from the last one's; record it."""
        current = software_versions()
        sessions = self.layout.read_software()
        recorded = {k: v for k, v in sessions[-1].items() if k in KEYS} if sessions else None
        warn_on_resume(f"experiment {self._experiment_folder}", recorded, current)
        self.layout.append_software(from_generation, current)
        self.last_generation = from_generation - 1 if from_generation > 0 else None
        self._started()

    # --- Ctrl-C --------------------------------------------------------------------------------
    def _started(self) -> None:
        self.layout.write_status("running")
        _LIVE.add(self)

    def mark_interrupted(self, command: str = "") -> str:
        """Record that the run was stopped by Ctrl-C (status.txt: interrupted); the line that
        says where it stopped and how to resume."""
        _LIVE.discard(self)
        with contextlib.suppress(OSError):  # a full disk: the line still comes; resume works
            self.layout.write_status("interrupted")
        where = (
            "before its first complete generation"
            if self.last_generation is None
            else f"after generation {self.last_generation}"
        )
        how = f"`{command}` resumes it" if command else "running it again resumes it"
        return f"interrupted: experiment {self._experiment_folder} stopped {where}; {how}"

    def _fitness(self) -> dict[int, float | None]:
        """fitness.csv, read again only when it changed (a recovery loads many individuals)."""
        file = self.layout.fitness_file
        stamp = (file.stat().st_mtime_ns, file.stat().st_size) if file.is_file() else None
        if self._fitness_cache is None or self._fitness_cache[0] != stamp:
            self._fitness_cache = (stamp, self.layout.read_fitness())
        return self._fitness_cache[1]

    def snapshot_ids(self, gen_num: int) -> list[int]:
        return self.layout.snapshot_ids(gen_num)

    def load_individual(self, robot_id: int | str, conf: Any) -> Individual:
        """Rebuild individual ``robot_id`` (or Revolve's ``"robot_{id}"``) from its genotype
        file, with its stored fitness and behaviour (``conf``: the `PopulationConfig`)."""
        robot_id = _numeric_id(robot_id)
        path = self.layout.genotypes / f"genotype_{robot_id}.txt"
        if not path.is_file():
            raise FileNotFoundError(f"{path}: no genotype to recover individual {robot_id} from")
        rng = rng_for(getattr(conf, "seed", 0), "genotype", robot_id)
        genotype = call_with_rng(conf.genotype_constructor, conf.genotype_conf, robot_id, rng=rng)
        genotype.load_genotype(path)
        individual = Individual(genotype)
        individual.develop_and_measure()
        individual.fitness = self._fitness().get(robot_id)
        individual.behavioural_measurements = self.layout.read_behaviour(robot_id)
        return individual
