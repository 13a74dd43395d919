"""Experiment files: one YAML document describing a whole evolution run, validated up front.

Every field has a default; unknown keys, wrong types and impossible values are errors naming
the key, before anything runs. See ``experiments/demo.yaml`` for a complete example.
"""

from __future__ import annotations

import os
import re
from collections.abc import Mapping
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import TYPE_CHECKING, Any

import yaml

from ..errors import RevolveError
from ..online.settings import SCHEMES, OnlineSection
from .evaluation import SimulationSettings
from .learning import LearningSettings

if TYPE_CHECKING:
    from ..quality_diversity.settings import ArchiveSettings, NoveltySettings

__all__ = ["ExperimentConfig", "load_experiment"]

GENOTYPES = ("direct_tree", "plasticoding", "cppnwin")
MANAGEMENT = ("steady_state", "generational", "random")
PARENT_SELECTION = ("tournament", "tournament_without_replacement", "random")
EVALUATORS = ("serial", "thread", "process", "dask")


class ExperimentError(RevolveError):
    """An experiment file with a problem (names the key)."""


@dataclass(frozen=True)
class PopulationSection:
    """The ``population:`` section: μ (``size``), λ (``offspring``), generations (the first
    is the random initial population, so a run makes ``size + (generations − 1)·offspring``
    individuals), and how parents and survivors are chosen.

    ``management`` (survivors): ``steady_state`` is μ+λ keeping the best μ (truncation, ties:
    the lower id); ``generational`` is μ,λ (the children replace the parents; λ = μ);
    ``random`` is μ+λ keeping μ drawn at random, fitness unused (tol-revolve's offline
    baseline, ``--disable-fitness``).

    ``parent_selection``: ``tournament`` (the best of ``tournament_size`` drawn with
    replacement, the second parent drawn again until it differs from the first);
    ``tournament_without_replacement`` (tol-revolve's offline and online rule: the best of
    ``tournament_size`` distinct individuals, the second parent's tournament among the
    others); ``random`` (parents drawn uniformly, fitness unused: tol-revolve's
    ``--disable-selection``). With ``crossover_probability: 0`` each child has one parent,
    chosen by the same rule's single tournament (or draw).

    ``random_offspring: true`` makes each generation's offspring new random robots instead of
    children (tol-revolve's ``--disable-evolution``: random search), the survivors still
    chosen by ``management``.

    Quality diversity (`pyrevolve.quality_diversity`): ``algorithm: map_elites`` keeps the
    best individual of every cell of ``archive`` (``size`` random individuals first, then
    ``offspring`` children of elites per generation); ``selection: novelty`` makes the
    steady-state EA select by ``novelty`` (alone or with the fitness).
    """

    size: int = 10
    offspring: int | None = None  # default: the population size
    generations: int = 10
    tournament_size: int = 2
    management: str = "steady_state"
    parent_selection: str = "tournament"
    random_offspring: bool = False
    crossover_probability: float = 0.8
    mutation_probability: float = 0.8  # plasticoding (direct_tree has per-operator chances)
    algorithm: str = "steady_state"  # or map_elites (`pyrevolve.quality_diversity`)
    selection: str = "fitness"  # or novelty
    archive: ArchiveSettings | None = None  # map_elites
    novelty: NoveltySettings | None = None  # selection: novelty


@dataclass(frozen=True)
class EvaluatorSection:
    type: str = "process"
    workers: int | None = None  # default: all cores
    timeout: float = 600.0  # wall-clock seconds per evaluation before a worker is replaced
    max_attempts: int = 3
    address: str | None = None  # dask: a scheduler address; none starts a local cluster
    cluster_wait: float = 180.0  # dask: seconds to wait for a lost scheduler or workers


@dataclass(frozen=True)
class EnvironmentSection:
    """One entry of ``simulation.environments``: the world an individual is evaluated in
    there, and the height it is inserted at (default: ``simulation.z_start``)."""

    world: str
    z_start: float


@dataclass(frozen=True)
class ExperimentConfig:
    name: str = "experiment"
    seed: int = 0
    output: str = ""  # default: output/<name>
    database: str = ""  # default: an SQLite file in the output folder
    genotype: str = "direct_tree"
    genotype_config: Mapping[str, Any] = field(default_factory=dict)
    population: PopulationSection = field(default_factory=PopulationSection)
    simulation: SimulationSettings = field(default_factory=SimulationSettings)
    evaluator: EvaluatorSection = field(default_factory=EvaluatorSection)
    learning: LearningSettings = field(default_factory=LearningSettings)
    online: OnlineSection | None = None  # online evolution (`pyrevolve.online.settings`)
    # simulation.environments / simulation.front: name -> world; how their fitnesses
    # consolidate (`pyrevolve.evolution.fronts`); empty: one environment, simulation.world
    environments: Mapping[str, EnvironmentSection] = field(default_factory=dict)
    front: str | None = None
    source: str = ""  # the file it was read from

    @property
    def output_dir(self) -> Path:
        return Path(self.output or Path("output") / self.name)

    @property
    def database_url(self) -> str:
        return self.database or f"sqlite:///{self.output_dir / 'experiment.sqlite'}"

    @property
    def offspring_size(self) -> int:
        return self.population.offspring or self.population.size

    def to_dict(self) -> dict[str, Any]:
        """The settings that define the run (compared on resume)."""

        def plain(obj: Any) -> Any:
            if hasattr(obj, "__dataclass_fields__"):
                return {f.name: plain(getattr(obj, f.name)) for f in fields(obj)}
            if isinstance(obj, Mapping):
                return {str(k): plain(v) for k, v in obj.items()}
            if isinstance(obj, tuple | list):
                return [plain(v) for v in obj]
            return obj

        data = plain(self)
        for key in ("source", "output", "database", "environments", "front"):
            data.pop(key, None)
        if self.environments:  # in order; absent: one world (as runs stored before it)
            data["environments"] = [
                {"name": name, "world": e.world, "z_start": e.z_start}
                for name, e in self.environments.items()
            ]
            data["front"] = self.front
            last = list(self.environments.values())[-1]  # the reference: what a replay shows
            data["simulation"].update(world=last.world, z_start=last.z_start)
        if data["learning"].get("device") == "cpu":  # as runs stored before it existed
            del data["learning"]["device"]
        if data["simulation"].get("terrain") is None:  # as runs stored before it existed
            data["simulation"].pop("terrain", None)
        if self.simulation.scene is None:  # as runs stored before it existed
            data["simulation"].pop("scene", None)
        else:  # the mapping the experiment file gives (files by path)
            data["simulation"]["scene"] = self.simulation.scene.to_dict()
        if self.online is None:  # as offline runs stored before it existed
            del data["online"]
        else:
            data["online"] = plain(self.online.to_dict())
        if data["population"]["parent_selection"] == "tournament":  # as runs stored before it
            del data["population"]["parent_selection"]
        if not data["population"]["random_offspring"]:  # as runs stored before it existed
            del data["population"]["random_offspring"]
        for key, default in (("algorithm", "steady_state"), ("selection", "fitness")):
            if data["population"][key] == default:  # as runs stored before they existed
                del data["population"][key]
        for key in ("archive", "novelty"):
            if data["population"][key] is None:
                del data["population"][key]
        return data


def _section(cls: type, data: Any, where: str) -> Any:
    if data is None:
        return cls()
    if not isinstance(data, Mapping):
        raise ExperimentError(f"{where}: expected a mapping, got {type(data).__name__}")
    known = {f.name: f for f in fields(cls)}
    values = {}
    for key, value in data.items():
        if key not in known:
            raise ExperimentError(f"{where}.{key}: unknown key (known: {', '.join(sorted(known))})")
        values[key] = _typed(value, known[key].type, f"{where}.{key}")
    return cls(**values)


def _typed(value: Any, annotation: Any, where: str) -> Any:
    text = str(annotation)
    if value is None:
        if "None" in text:
            return None
        raise ExperimentError(f"{where}: must not be empty")
    if text.startswith("int"):
        if isinstance(value, bool) or not isinstance(value, int):
            raise ExperimentError(f"{where}: expected an integer, got {value!r}")
        return value
    if text.startswith("float"):
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise ExperimentError(f"{where}: expected a number, got {value!r}")
        return float(value)
    if text.startswith("bool"):
        if not isinstance(value, bool):
            raise ExperimentError(f"{where}: expected true or false, got {value!r}")
        return value
    if text.startswith("str"):
        if not isinstance(value, str):
            raise ExperimentError(f"{where}: expected text, got {value!r}")
        return value
    if text.startswith("TerrainSpec"):  # simulation.terrain
        from ..simulation.terrains import TerrainError, parse_terrain

        try:
            return parse_terrain(value, where)
        except TerrainError as exc:
            raise ExperimentError(str(exc)) from None
    if text.startswith("SceneSpec"):  # simulation.scene
        from ..scenes import SceneError, parse_scene

        try:
            return parse_scene(value, where)
        except SceneError as exc:
            raise ExperimentError(str(exc)) from None
    if text.startswith(("ArchiveSettings", "NoveltySettings")):  # population.archive, .novelty
        from ..quality_diversity import settings

        parse = settings.parse_archive if text.startswith("Archive") else settings.parse_novelty
        try:
            return parse(value, where)
        except settings.SettingsError as exc:
            raise ExperimentError(str(exc)) from None
    if text.startswith("tuple"):
        if isinstance(value, str):
            value = [value]
        if not isinstance(value, list | tuple) or not all(isinstance(v, str) for v in value):
            raise ExperimentError(f"{where}: expected a list of folders, got {value!r}")
        return tuple(value)
    return value


def _validate(config: ExperimentConfig) -> None:
    from ..evolution import fitness
    from .names import check_plain_name

    check_plain_name(config.name, "name", ExperimentError)  # output/NAME stays in output/
    p, s, e = config.population, config.simulation, config.evaluator
    crossing = p.crossover_probability > 0  # two parents: the second's tournament omits the first
    room = p.size - 1 if crossing else p.size
    second = " (the second parent's tournament leaves out the first)" if crossing else ""
    checks = [
        (
            config.genotype in GENOTYPES,
            f"genotype: unknown type {config.genotype!r} (one of {', '.join(GENOTYPES)})",
        ),
        (p.size >= 2, f"population.size: must be at least 2, got {p.size}"),
        (
            config.offspring_size >= 1,
            f"population.offspring: must be at least 1, got {p.offspring}",
        ),
        (p.generations >= 1, f"population.generations: must be at least 1, got {p.generations}"),
        (
            p.tournament_size >= 1,
            f"population.tournament_size: must be at least 1, got {p.tournament_size}",
        ),
        (
            p.management in MANAGEMENT,
            f"population.management: unknown {p.management!r} (one of {', '.join(MANAGEMENT)})",
        ),
        (
            p.parent_selection in PARENT_SELECTION,
            f"population.parent_selection: unknown {p.parent_selection!r} "
            f"(one of {', '.join(PARENT_SELECTION)})",
        ),
        (
            p.parent_selection != "tournament_without_replacement" or p.tournament_size <= room,
            f"population.tournament_size: tournament_without_replacement draws "
            f"{p.tournament_size} distinct individuals, but only {room} of the population "
            f"of {p.size} can enter a tournament" + second,
        ),
        (
            p.management != "generational" or config.offspring_size == p.size,
            f"population.offspring: generational management replaces the whole population, so "
            f"offspring ({config.offspring_size}) must equal size ({p.size})",
        ),
        (
            0.0 <= p.crossover_probability <= 1.0,
            f"population.crossover_probability: must be in [0, 1], got {p.crossover_probability}",
        ),
        (
            s.evaluation_time > 0,
            f"simulation.evaluation_time: must be positive, got {s.evaluation_time}",
        ),
        (s.grace_time >= 0, f"simulation.grace_time: must not be negative, got {s.grace_time}"),
        (
            s.timestep is None or s.timestep > 0,
            f"simulation.timestep: must be positive, got {s.timestep}",
        ),
        (
            s.controller_update_rate > 0,
            f"simulation.controller_update_rate: must be positive, got {s.controller_update_rate}",
        ),
        (
            s.pose_update_frequency > 0,
            f"simulation.pose_update_frequency: must be positive, got {s.pose_update_frequency}",
        ),
        (
            e.type in EVALUATORS,
            f"evaluator.type: unknown {e.type!r} (one of {', '.join(EVALUATORS)})",
        ),
        (
            e.type != "thread" or config.online is None,
            "evaluator.type: 'thread' is for offline evaluations; an online experiment's "
            "repetitions are whole arenas, run on 'process' or 'dask' workers or one after "
            "another with 'serial'",
        ),
        (
            e.workers is None or e.workers >= 1,
            f"evaluator.workers: must be at least 1, got {e.workers}",
        ),
        (e.timeout > 0, f"evaluator.timeout: must be positive, got {e.timeout}"),
        (e.max_attempts >= 1, f"evaluator.max_attempts: must be at least 1, got {e.max_attempts}"),
        (
            e.cluster_wait > 0,
            f"evaluator.cluster_wait: must be positive, got {e.cluster_wait}",
        ),
    ]
    for ok, message in checks:
        if not ok:
            raise ExperimentError(message)
    try:
        fitness.get(s.fitness)
    except RevolveError as exc:
        raise ExperimentError(f"simulation.fitness: {exc}") from None
    learning = config.learning
    if learning.type not in ("none", "cmaes", "bo"):
        raise ExperimentError(f"learning.type: unknown {learning.type!r} (none, cmaes, bo)")
    if learning.budget < 1 or not learning.sigma > 0:
        raise ExperimentError("learning: budget must be at least 1 and sigma positive")
    if learning.init_samples is not None and learning.init_samples < 1:
        raise ExperimentError("learning.init_samples: must be at least 1")
    if learning.device not in ("cpu", "warp"):
        raise ExperimentError(f"learning.device: unknown {learning.device!r} (cpu, warp)")
    if learning.device == "warp" and learning.type != "none" and e.type == "thread":
        raise ExperimentError(
            "learning.device: 'warp' learns in one process at a time (its compiled models "
            "and kernels are kept per process, not per thread): use evaluator.type 'process' "
            "or 'serial' with it"
        )
    if learning.device == "warp" and learning.type != "none" and not _warp_installed():
        raise ExperimentError(
            "learning.device: 'warp' needs the optional MuJoCo Warp package (mujoco-warp), "
            "which is not installed here; install it with `pip install -e '.[warp]'`, or "
            "learn with device 'cpu'"
        )
    if not 0.0 <= p.mutation_probability <= 1.0:
        raise ExperimentError(
            f"population.mutation_probability: must be in [0, 1], got {p.mutation_probability}"
        )
    from .genotypes import genotype_operators

    operators = genotype_operators(
        config.genotype,
        config.genotype_config,
        seed=config.seed,
        crossover_probability=p.crossover_probability,
        mutation_probability=p.mutation_probability,
    )  # checks genotype_config
    if config.environments and getattr(operators.conf, "plastic", False):
        from ..genotype.plasticoding.plastic import ENVIRONMENTS

        unknown = [name for name in config.environments if name not in ENVIRONMENTS]
        if unknown:
            raise ExperimentError(
                f"simulation.environments.{unknown[0]}: a plastic genotype develops only in "
                f"the environments whose conditions Revolve's tag knows ({', '.join(ENVIRONMENTS)})"
            )
    if not config.environments and not Path(s.world).is_file():
        raise ExperimentError(f"simulation.world: no such world file {s.world!r}")
    if s.scene is not None:
        _validate_scene(config)
    _validate_quality_diversity(config)


def _validate_scene(config: ExperimentConfig) -> None:
    """``simulation.scene`` against the rest: no learning (a learner tunes one robot alone),
    objects that load and whose names no world's model has."""
    from ..scenes import SceneError, check_objects
    from .evaluation import _parsed_world

    s = config.simulation
    assert s.scene is not None
    if config.learning.type != "none":
        raise ExperimentError(
            f"simulation.scene: not with learning.type {config.learning.type!r} (a learner "
            f"tunes each robot's weights alone, without companions or objects)"
        )
    worlds = [e.world for e in config.environments.values()] or [s.world]
    for world in worlds:
        try:
            check_objects(s.scene, [str(Path(world).parent), *s.model_path], "simulation.scene")
        except SceneError as exc:
            raise ExperimentError(str(exc)) from None
        try:
            taken = {m.name for m in _parsed_world(str(Path(world)), tuple(s.model_path)).models}
        except RevolveError as exc:
            raise ExperimentError(f"simulation.world: {exc}") from None
        for i, obj in enumerate(s.scene.objects):
            if obj.name in taken:
                raise ExperimentError(
                    f"simulation.scene.objects[{i}].name: {world} has a model named "
                    f"{obj.name!r} already; give the object another name"
                )


def _validate_quality_diversity(config: ExperimentConfig) -> None:
    """``population.algorithm``, ``selection``, ``archive`` and ``novelty`` fit together."""
    from ..quality_diversity import settings as qd

    p = config.population
    if p.algorithm not in qd.ALGORITHMS:
        raise ExperimentError(
            f"population.algorithm: unknown {p.algorithm!r} (one of {', '.join(qd.ALGORITHMS)})"
        )
    if p.selection not in qd.SELECTIONS:
        raise ExperimentError(
            f"population.selection: unknown {p.selection!r} (one of {', '.join(qd.SELECTIONS)})"
        )
    map_elites = p.algorithm == "map_elites"
    problems = [
        (map_elites and p.archive is None, "population.archive: required by map_elites (its "
         "measures, bins and ranges)"),
        (not map_elites and p.archive is not None, "population.archive: only for algorithm: "
         "map_elites"),
        (map_elites and p.selection != "fitness", "population.selection: map_elites keeps the "
         "fittest of each cell (novelty selection is for the steady-state EA)"),
        (p.selection == "novelty" and p.novelty is None, "population.novelty: required by "
         "selection: novelty (its metric or measures)"),
        (p.selection != "novelty" and p.novelty is not None, "population.novelty: only with "
         "selection: novelty"),
        ((map_elites or p.selection == "novelty") and bool(config.environments),
         "simulation.environments: quality diversity runs in one world (simulation.world)"),
    ]  # fmt: skip
    for wrong, message in problems:
        if wrong:
            raise ExperimentError(message)
    try:
        for section, where in (
            (p.archive, "population.archive"),
            (p.novelty, "population.novelty"),
        ):
            if section is not None:
                qd.check_measures_for_genotype(
                    section.measures, config.genotype, f"{where}.measures"
                )
    except qd.SettingsError as exc:
        raise ExperimentError(str(exc)) from None


# steady-state settings that MAP-Elites, which draws parents from its archive, does not use
_NOT_MAP_ELITES = ("tournament_size", "management", "parent_selection", "random_offspring")


_ENVIRONMENT_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9_-]*")


def _environments(
    data: Any,
) -> tuple[Any, dict[str, EnvironmentSection], str | None]:
    """``simulation:`` without its ``environments`` and ``front`` keys, and those checked:
    each environment a world file (and ``z_start``), a front (`pyrevolve.evolution.fronts`)
    required with two or more environments and refused with one."""
    from ..evolution.fronts import FRONTS

    if not isinstance(data, Mapping) or ("environments" not in data and "front" not in data):
        return data, {}, None
    rest = {k: v for k, v in data.items() if k not in ("environments", "front")}
    given = data.get("environments")
    front = data.get("front")
    where = "simulation.environments"
    if "environments" in data and "world" in data:
        raise ExperimentError(
            f"{where}: give simulation.world (one environment) or simulation.environments, not both"
        )
    if not isinstance(given, Mapping) or not given:
        raise ExperimentError(
            f"{where}: expected a mapping of environment names to {{world: FILE, z_start: "
            f"HEIGHT}}, got {given!r}"
        )
    default_z = _typed(rest.get("z_start", 0.03), "float", "simulation.z_start")
    environments: dict[str, EnvironmentSection] = {}
    for name, entry in given.items():
        if not isinstance(name, str) or not _ENVIRONMENT_NAME.fullmatch(name):
            raise ExperimentError(
                f"{where}: environment name {name!r} must be letters, digits, _ or -"
            )
        if isinstance(entry, str):
            entry = {"world": entry}
        if not isinstance(entry, Mapping) or "world" not in entry:
            raise ExperimentError(f"{where}.{name}: expected {{world: FILE, z_start: HEIGHT}}")
        unknown = [k for k in entry if k not in ("world", "z_start")]
        if unknown:
            raise ExperimentError(
                f"{where}.{name}.{unknown[0]}: unknown key (known: world, z_start)"
            )
        world = _typed(entry["world"], "str", f"{where}.{name}.world")
        if not Path(world).is_file():
            raise ExperimentError(f"{where}.{name}.world: no such world file {world!r}")
        z_start = _typed(entry.get("z_start", default_z), "float", f"{where}.{name}.z_start")
        environments[name] = EnvironmentSection(world, z_start)
    if front is not None and (not isinstance(front, str) or front not in FRONTS):
        raise ExperimentError(f"simulation.front: unknown {front!r} (one of {', '.join(FRONTS)})")
    if len(environments) >= 2 and front is None:
        raise ExperimentError(
            f"simulation.front: required with {len(environments)} environments: how their "
            f"fitnesses consolidate (one of {', '.join(FRONTS)})"
        )
    if len(environments) < 2 and front is not None:
        raise ExperimentError(
            "simulation.front: only with 2 or more environments (one environment's fitness is "
            "the fitness)"
        )
    return rest, environments, front


def _online_section(data: Any) -> OnlineSection:
    """``online:``: its scheme (``managed`` or ``meet``), repetitions, and that scheme's
    settings, each key typed and checked."""
    if data is None:
        data = {}
    if not isinstance(data, Mapping):
        raise ExperimentError(f"online: expected a mapping, got {type(data).__name__}")
    scheme = _typed(data.get("scheme", "managed"), "str", "online.scheme")
    if scheme not in SCHEMES:
        raise ExperimentError(f"online.scheme: unknown {scheme!r} (one of {', '.join(SCHEMES)})")
    repetitions = _typed(data.get("repetitions", 1), "int", "online.repetitions")
    rest = {k: v for k, v in data.items() if k not in ("scheme", "repetitions")}
    try:  # the settings' own checks name the key (online.KEY: ...)
        return OnlineSection(scheme, repetitions, _section(SCHEMES[scheme], rest, "online"))
    except ValueError as exc:
        raise ExperimentError(str(exc)) from None


# what an online experiment takes from the offline sections; online: has the rest
_ONLINE_USES = {
    "population": {"crossover_probability", "mutation_probability"},
    "simulation": {"world", "model_path"},
    "learning": set(),
}


def _only_what_online_uses(data: Mapping[str, Any]) -> None:
    """Refuse offline settings an online experiment would silently ignore."""
    for section, used in _ONLINE_USES.items():
        given = data.get(section) or {}
        if not isinstance(given, Mapping):
            continue  # reported by the section's own check
        for key in given:
            if key not in used:
                applies = f"; of {section}: only {', '.join(sorted(used))} apply" if used else ""
                raise ExperimentError(
                    f"{section}.{key}: not used by an online experiment (its online: section "
                    f"holds the arena's settings{applies})"
                )


def _warp_installed() -> bool:
    """Whether MuJoCo Warp (the ``[warp]`` extra) can be imported, without importing it."""
    import importlib.util

    try:
        return importlib.util.find_spec("mujoco_warp") is not None
    except (ImportError, ValueError):
        return False


def load_experiment(path: str | os.PathLike[str]) -> ExperimentConfig:
    """Read and validate an experiment file; relative paths are relative to the working folder."""
    try:
        data = yaml.safe_load(Path(path).read_text())
    except OSError as exc:
        raise ExperimentError(f"{path}: cannot read experiment file: {exc.strerror}") from None
    except yaml.YAMLError as exc:
        raise ExperimentError(f"{path}: malformed YAML: {exc}") from None
    if not isinstance(data, Mapping):
        raise ExperimentError(f"{path}: an experiment file is a mapping of sections")
    try:
        config = parse_experiment(data, source=str(path))
    except ExperimentError as exc:
        raise ExperimentError(f"{path}: {exc}") from None
    return config


def parse_experiment(data: Mapping[str, Any], source: str = "") -> ExperimentConfig:
    top = {f.name for f in fields(ExperimentConfig)} - {"source"}
    for key in data:
        if key not in top:
            raise ExperimentError(f"{key}: unknown key (known: {', '.join(sorted(top))})")
    values: dict[str, Any] = {"source": source}
    for key in ("name", "output", "database", "genotype"):
        if key in data:
            values[key] = _typed(data[key], "str", key)
    if "seed" in data:
        values["seed"] = _typed(data["seed"], "int", "seed")
    if "genotype_config" in data:
        if not isinstance(data["genotype_config"], Mapping):
            raise ExperimentError("genotype_config: expected a mapping")
        values["genotype_config"] = dict(data["genotype_config"])
    values["population"] = _section(PopulationSection, data.get("population"), "population")
    if values["population"].algorithm == "map_elites":
        unused = [k for k in _NOT_MAP_ELITES if k in (data.get("population") or {})]
        if unused:
            raise ExperimentError(
                f"population.{unused[0]}: not used by map_elites (its parents are elites drawn "
                f"from the archive; population.archive.selection chooses how)"
            )
    simulation, values["environments"], values["front"] = _environments(data.get("simulation"))
    values["simulation"] = _section(SimulationSettings, simulation, "simulation")
    values["evaluator"] = _section(EvaluatorSection, data.get("evaluator"), "evaluator")
    values["learning"] = _section(LearningSettings, data.get("learning"), "learning")
    if "online" in data:
        _only_what_online_uses(data)
        values["online"] = _online_section(data["online"])
    config = ExperimentConfig(**values)
    _validate(config)
    return config
