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

``ExperimentManagement(settings, environments)`` (Revolve tag ``paper/frontiers2020_plasticoding``:
the plasticoding paper's runs in several environments) is an `EnvironmentsExperimentManagement`
instead, with that tag's folder layout and recovery.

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
import logging
import os
import pickle
import re
import shutil
import weakref
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

from .errors import RevolveError
from .evolution.individual import Individual
from .experiment.names import check_plain_name
from .experiment.revolve_layout import RevolveLayout, key_value_lines, render_pictures
from .experiment.safe_io import atomic_path, remove_partials, write_text_atomically
from .genotype.random_streams import call_with_rng, rng_for
from .software import KEYS, software_versions, warn_on_resume

__all__ = [
    "EnvironmentsExperimentManagement",
    "ExperimentManagement",
    "finish_experiments",
    "interrupt_experiments",
]

logger = logging.getLogger("revolve")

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
    ``run`` (the `pyrevolve.parser` options). ``ExperimentManagement(settings, environments)``
    makes an `EnvironmentsExperimentManagement`."""

    def __new__(cls, settings: Any, environments: Mapping[str, Any] | None = None) -> Any:
        if cls is ExperimentManagement and environments is not None:
            cls = EnvironmentsExperimentManagement
        return super().__new__(cls)

    def __init__(self, settings: Any, environments: None = None):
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
        warn_on_resume(f"experiment {self.experiment_folder}", recorded, current)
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
        return f"interrupted: experiment {self.experiment_folder} stopped {where}; {how}"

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


def _number_in(name: str) -> int | None:
    """The id in one of the tag's file names, as it read them (the number after the last ``_``
    of the name up to its first dot: ``individual_robot_12.pkl`` → 12); None for other files
    (a hidden file, e.g. one being written)."""
    if name.startswith("."):
        return None
    tail = name.split(".")[0].rpartition("_")[2]
    return int(tail) if tail.isdigit() else None


def _numbers_in(folder: Path) -> set[int]:
    if not folder.is_dir():
        return set()
    return {n for path in folder.iterdir() if (n := _number_in(path.name)) is not None}


_SNAPSHOT = re.compile(r"selectedpop_(\d+)")


class EnvironmentsExperimentManagement(ExperimentManagement):
    """``ExperimentManagement(settings, environments)``: the experiment folder of Revolve tag
    ``paper/frontiers2020_plasticoding`` (the plasticoding paper's multi-environment runs),
    ``experiments/{experiment_name}`` under the working folder (the name may have folders,
    ``karines_experiments/data/baseline2_1``, as the tag's run scripts give it)::

        data_fullevolution/genotypes/genotype_{id}.txt          the first environment's copy
        data_fullevolution/consolidated_fitness/consolidated_fitness_{id}.txt
        data_fullevolution/failed_eval_robots/
        data_fullevolution/{env}/individuals/individual_{id}.pkl  the Individual, pickled
        data_fullevolution/{env}/phenotypes/{id}.yaml
        data_fullevolution/{env}/descriptors/phenotype_desc_{id}.txt, behavior_desc_{id}.txt
        data_fullevolution/{env}/fitness/fitness_{id}.txt
        data_fullevolution/{env}/phenotype_images/body_{id}.png, brain_{id}.png
        selectedpop_{env}/selectedpop_{gen}/body_{id}.png, brain_{id}.png
        software.json, status.txt                                ours, as in the master layout

    ``{id}`` is the robot's id (``robot_7``: `Individual.phenotype_id`). ``environments`` maps
    each environment's name to its robots' insertion height (the scripts' ``{'plane': 0.03,
    'tilted5': 0.1}``); the last one is the reference for recovery and selection, as in the
    tag. A resume reads the pickles (so only resume folders you trust). Every file is written
    whole or not at all; a robot's pictures are drawn once and copied where they are needed
    again (the same robot developed in the next environment, the snapshots).
    """

    def __init__(self, settings: Any, environments: Mapping[str, Any]):  # type: ignore[override]
        if not isinstance(environments, Mapping) or not environments:
            raise TypeError(f"environments must be a non-empty mapping, got {environments!r}")
        self.settings = settings
        self.environments = environments
        name = str(getattr(settings, "experiment_name", None) or "default_experiment")
        for part in name.split("/"):
            check_plain_name(part, "--experiment-name")  # experiments/NAME stays inside
        self.dirpath = os.path.join("experiments", name)  # the tag's attribute
        self._root = Path(self.dirpath).absolute()
        self.layout = RevolveLayout(self._root)  # software.json, status.txt, failed robots
        self._fitness_cache = None
        self.last_generation = None
        self._drawn: tuple[Any, Path] | None = None  # the robot drawn last, and where

    # --- folders ---------------------------------------------------------------------------
    @property
    def experiment_folder(self) -> Path:
        return self._root

    @property
    def data_folder(self) -> Path:
        return self._root / "data_fullevolution"

    def _experiment_folder(self) -> str:  # type: ignore[override]
        """The tag's name for the experiment folder (relative to the working folder)."""
        return self.dirpath

    def _data_folder(self) -> str:
        return os.path.join(self.dirpath, "data_fullevolution")

    @property
    def last_environment(self) -> str:
        """The reference environment: the last one (the tag's ``list(environments)[-1]``)."""
        return list(self.environments)[-1]

    def environment_folder(self, environment: str) -> Path:
        return self.data_folder / environment

    def snapshot_folder(self, environment: str, gen_num: int) -> Path:
        return self._root / f"selectedpop_{environment}" / f"selectedpop_{gen_num}"

    def generation_folder(self, gen_num: int) -> Path:
        return self.snapshot_folder(self.last_environment, gen_num)

    def _recovery_enabled(self) -> bool:
        return bool(getattr(self.settings, "recovery_enabled", True))

    # --- starting ----------------------------------------------------------------------------
    def create_exp_folders(self) -> None:
        """Start afresh: the experiment folder is deleted, then made with its empty folders."""
        if self._root.exists():
            shutil.rmtree(self._root)
        for sub in ("genotypes", "consolidated_fitness", "failed_eval_robots"):
            (self.data_folder / sub).mkdir(parents=True)
        for environment in self.environments:
            (self._root / f"selectedpop_{environment}").mkdir()
            for sub in ("individuals", "phenotypes", "descriptors", "fitness", "phenotype_images"):
                (self.environment_folder(environment) / sub).mkdir(parents=True)
        self._drawn = None
        self.layout.append_software(0, software_versions())
        self._started()

    def experiment_is_new(self) -> bool:
        """True when there is nothing to resume: no folder, or no individual in any
        environment yet."""
        if not self._root.exists():
            return True
        return not any(
            _numbers_in(self.environment_folder(e) / "individuals") for e in self.environments
        )

    # --- the population's hooks (the tag's names and arguments) --------------------------------
    def export_genotype(self, individual: Individual) -> None:
        if self._recovery_enabled():
            path = self.data_folder / "genotypes" / f"genotype_{individual.phenotype_id}.txt"
            with atomic_path(path) as partial:
                individual.genotype.export_genotype(partial)

    def export_phenotype(self, individual: Individual, environment: str) -> None:  # type: ignore[override]
        if getattr(self.settings, "export_phenotype", True):
            path = self.environment_folder(environment) / "phenotypes"
            write_text_atomically(
                path / f"{individual.phenotype_id}.yaml", individual.phenotype.to_yaml()
            )

    def export_phenotype_measurements(self, individual: Individual, environment: str) -> None:
        """``{env}/descriptors/phenotype_desc_{id}.txt`` (the tag's
        ``RevolveBot.export_phenotype_measurements(experiment_name, environment)``)."""
        individual.phenotype.export_phenotype_measurements(self.environment_folder(environment))

    def export_fitness(self, individual: Individual, environment: str) -> None:  # type: ignore[override]
        path = self.environment_folder(environment) / "fitness"
        write_text_atomically(
            path / f"fitness_{individual.phenotype_id}.txt", str(individual.fitness)
        )

    def export_consolidated_fitness(self, individual: Individual) -> None:
        individual.export_consolidated_fitness(self.data_folder / "consolidated_fitness")

    def export_individual(self, individual: Individual, environment: str) -> None:
        individual.export_individual(self.environment_folder(environment))

    def export_behavior_measures(self, robot_id: Any, measures: Any, environment: str) -> None:  # type: ignore[override]
        # the tag wrote ``measures.items()``: the scalar measures (no displacement vector)
        values = dict(measures.items()) if hasattr(measures, "items") else _as_dict(measures)
        text = str(None) if values is None else key_value_lines(values)
        path = self.environment_folder(environment) / "descriptors"
        write_text_atomically(path / f"behavior_desc_{robot_id}.txt", text)

    def export_phenotype_images(self, dirpath: str, individual: Individual) -> None:
        """``body_{id}.png`` and ``brain_{id}.png`` in ``experiment_folder/dirpath``."""
        self._pictures(individual.phenotype, self._root / dirpath)

    def export_snapshots(
        self, individuals: Iterable[Mapping[str, Individual]], gen_num: int
    ) -> None:  # type: ignore[override]
        """``selectedpop_{env}/selectedpop_{gen_num}``: each survivor's pictures, per
        environment (the last environment's folder is written last: complete, it means the
        snapshot is)."""
        if not self._recovery_enabled():
            return
        individuals = list(individuals)
        for environment in self.environments:
            folder = self.snapshot_folder(environment, gen_num)
            if folder.exists():
                shutil.rmtree(folder)  # a snapshot half-written before a crash
            folder.mkdir(parents=True)
            drawn = self.environment_folder(environment) / "phenotype_images"
            for individual in individuals:
                self._pictures(individual[environment].phenotype, folder, drawn)
            logger.info(f"Exported snapshot {gen_num} with {len(individuals)} individuals")
        self.last_generation = gen_num

    def _pictures(self, robot: Any, folder: Path, *drawn: Path) -> None:
        """The robot's pictures in ``folder``: copied from one of ``drawn`` (folders with this
        robot's pictures), or from where they were drawn last if the robot is the same (one
        genotype developed alike in two environments), else drawn."""
        folder.mkdir(parents=True, exist_ok=True)
        names = RevolveLayout.picture_names(robot.id)
        sources = list(drawn)
        if self._drawn is not None:
            last, where = self._drawn
            if last is robot or (getattr(last, "id", None) == robot.id and last == robot):
                sources.insert(0, where)
        for source in sources:
            if source != folder and all((source / name).is_file() for name in names):
                for name in names:
                    with atomic_path(folder / name) as partial:
                        shutil.copyfile(source / name, partial)
                return
        render_pictures(robot, folder / names[0], folder / names[1])
        self._drawn = (robot, folder)

    # --- resuming ------------------------------------------------------------------------------
    def read_recovery_state(  # type: ignore[override]
        self, population_size: int, offspring_size: int
    ) -> tuple[int, bool, int]:
        """``(gen_num, has_offspring, next_robot_id)`` as the tag finds them: the last
        generation whose snapshot of the last environment holds ``2·population_size`` pictures
        (-1: none), whether individuals were made after it (ids above ``population_size +
        gen_num·offspring_size``; made, not necessarily evaluated: the resume evaluates what is
        left) and the id after the last individual of the last environment."""
        base = self._root / f"selectedpop_{self.last_environment}"
        complete = []
        if base.is_dir():
            for folder in base.iterdir():
                match = _SNAPSHOT.fullmatch(folder.name)
                if match is None or not folder.is_dir():
                    continue
                remove_partials(folder)
                pictures = [f for f in folder.iterdir() if f.is_file()]
                if len(pictures) == population_size * 2:
                    complete.append(int(match.group(1)))
        gen_num = max(complete, default=-1)
        expected = population_size + gen_num * offspring_size if gen_num >= 0 else 0
        for environment in self.environments:
            remove_partials(self.environment_folder(environment) / "individuals")
        ids = _numbers_in(self.environment_folder(self.last_environment) / "individuals")
        last_id = max(ids, default=0)
        self._record_resume(gen_num + 1)
        return gen_num, last_id > expected, last_id + 1

    def snapshot_ids(self, gen_num: int) -> list[int]:
        """The ids whose body picture is in the last environment's snapshot ``gen_num``."""
        folder = self.generation_folder(gen_num)
        if not folder.is_dir():
            return []
        return sorted(
            n for path in folder.glob("body_*.png") if (n := _number_in(path.name)) is not None
        )

    def load_individual(  # type: ignore[override]
        self, robot_id: int | str, conf: Any = None
    ) -> dict[str, Individual] | None:
        """Individual ``robot_id`` (or ``"robot_{id}"``) in every environment, unpickled; None
        when a pickle is cut off or unreadable (the tag then makes a new individual with that
        id). ``conf`` is not used."""
        number = _numeric_id(robot_id)
        individual: dict[str, Individual] = {}
        for environment in self.environments:
            folder = self.environment_folder(environment) / "individuals"
            paths = [folder / f"individual_robot_{number}.pkl", folder / f"individual_{number}.pkl"]
            path = next((p for p in paths if p.is_file()), None)
            if path is None:
                raise FileNotFoundError(f"{folder}: no individual {robot_id} to recover")
            try:
                with open(path, "rb") as file:
                    individual[environment] = pickle.load(file)
            except (EOFError, pickle.UnpicklingError, AttributeError, ImportError) as exc:
                logger.warning(
                    "bad pickle for robot %s (%s: %s)", robot_id, type(exc).__name__, exc
                )
                return None
        return individual
