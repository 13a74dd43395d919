"""One robot evaluation: a pure function of the robot's YAML and the simulation settings.

With a scene (``simulation.scene``, `pyrevolve.scenes`) the world holds companion robots and
objects too: every robot's brain drives it, each robot's fitness is computed on its own
samples (`Evaluation.scene`, one `SceneResult` per robot and object), and the evaluated
robot's is the evaluation's fitness. Companions drawn from the population come with the job
(`SceneJob`); everything else a scene holds is in the settings.

Each evaluation steps a world of its own, forked from its body's compiled world (built once
per process and body; the parsed world file is cached per process too), so the result is
bitwise the same in any process, in any order, on any worker, cached or not — which is what
makes experiments reproducible across evaluators and resumable.
"""

from __future__ import annotations

import functools
import hashlib
import threading
import time
from collections import OrderedDict
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ..evolution import fitness as fitness_functions
from ..evolution.measures import BehaviouralMeasurements
from ..evolution.robot_manager import RobotManager
from ..SDF import elements as E
from ..SDF.math import Pose, Vector3
from ..util.shared_state import warnings_ignored

if TYPE_CHECKING:
    import mujoco

    from ..revolve_bot import RevolveBot
    from ..revolve_bot.analyzer import BodyAnalysis
    from ..scenes import SceneSpec
    from ..scenes.build import SceneMember
    from ..simulation.terrains import TerrainSpec
    from ..simulation.world import World

__all__ = [
    "Evaluation",
    "SceneJob",
    "SceneResult",
    "SimulationSettings",
    "evaluate",
    "evaluate_robot",
    "evaluation_world",
    "score",
]


@dataclass(frozen=True)
class SimulationSettings:
    """How robots are evaluated (the ``simulation:`` section of an experiment file)."""

    world: str = "worlds/plane.world"
    model_path: tuple[str, ...] = ("models",)
    evaluation_time: float = 30.0  # simulated seconds in the fitness window
    grace_time: float = 0.0  # simulated seconds before the window starts (the robot settles)
    timestep: float | None = None  # None: the world file's max_step_size
    controller_update_rate: float = 8.0
    pose_update_frequency: float = 5.0
    z_start: float = 0.03  # height of the robot's lowest point when it is inserted
    fitness: str = "displacement_velocity"
    seed: int = 0  # for fitness functions that draw random numbers
    terrain: TerrainSpec | None = None  # a generated ground (simulation/terrains); None: world's
    scene: SceneSpec | None = None  # companions and objects (pyrevolve.scenes); None: alone

    @property
    def warmup_time(self) -> float:  # what RobotManager reads
        return self.grace_time


@dataclass(frozen=True)
class SceneResult:
    """One robot's or object's part in a scene evaluation: ``slot`` 0 is the evaluated robot,
    then the companions, then the objects; ``source`` where it came from (``individual N``,
    a robot file, ``ball``, an SDF model); a robot's fitness and measures on its own samples;
    where it started and ended."""

    slot: int
    name: str  # its model in the world
    kind: str  # robot | object
    source: str
    start: tuple[float, float, float]
    end: tuple[float, float, float]
    fitness: float | None = None
    behaviour: dict[str, Any] = field(default_factory=dict)
    individual: int | None = None  # a companion from the population: its id


class SceneJob(str):
    """A job for a scene whose companions come from the population: the robot's YAML, which
    evaluators pass on as any job, carrying the companions drawn for it as (individual id,
    YAML) pairs."""

    companions: tuple[tuple[int, str], ...]

    def __new__(cls, robot_yaml: str, companions: tuple[tuple[int, str], ...]) -> SceneJob:
        job = super().__new__(cls, robot_yaml)
        job.companions = tuple((int(i), str(text)) for i, text in companions)
        return job

    def __reduce__(self) -> tuple[Any, ...]:  # to worker processes and Dask workers
        return (SceneJob, (str(self), self.companions))


@dataclass
class Evaluation:
    """What an evaluation gives: fitness (None if rejected or failed) and measures; with a
    scene, each robot's and object's result (``scene``)."""

    fitness: float | None
    status: str = "ok"  # ok | rejected (parts intersect) | failed
    behaviour: dict[str, Any] = field(default_factory=dict)
    final_position: tuple[float, float, float] | None = None
    seconds: float = 0.0  # wall-clock time of the evaluation
    message: str = ""
    phenotype: str | None = None  # the robot as evaluated, if it differs (learned weights)
    scene: list[SceneResult] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


@functools.lru_cache(maxsize=8)
def _parsed_world(path: str, model_path: tuple[str, ...]) -> E.World:
    from ..SDF.parser import load_world
    from ..SDF.resolver import ModelPath

    world_file = Path(path)
    search = ModelPath([world_file.parent, *model_path])
    return load_world(world_file, model_path=search)


def _experiment_world(settings: SimulationSettings) -> World:
    """The experiment's world with no robot in it yet (its file, terrain and step), built once
    per process: each body's world is this world extended by the robot (`World.extended`)."""
    path = str(Path(settings.world))
    return _world_without_robot(
        path, tuple(settings.model_path), settings.terrain, settings.timestep
    )


@functools.lru_cache(maxsize=8)
def _world_without_robot(
    path: str, model_path: tuple[str, ...], terrain: TerrainSpec | None, timestep: float | None
) -> World:
    from ..simulation.terrains import with_terrain
    from ..simulation.world import World

    with warnings_ignored():
        sdf_world = with_terrain(_parsed_world(path, model_path), terrain)
        return World(sdf_world, model_path=model_path, timestep=timestep)


def _stable_seed(*keys: object) -> int:
    return int.from_bytes(hashlib.sha256(repr(keys).encode()).digest()[:8], "big")


ROBOT_MODEL = "robot"  # the robot's model name in every evaluation world
_BODY_WORLDS_KEPT = 32  # compiled bodies kept per process (a few hundred kB each)


@dataclass(frozen=True)
class _BodyWorld:
    """One body, analysed and (unless its parts intersect) compiled into the evaluation world,
    never stepped: every evaluation of a robot with this body forks it. With a scene,
    ``members`` are the companions and objects the world holds as well."""

    analysis: BodyAnalysis
    world: World | None = None
    plugin: E.Plugin | None = None  # the controller plugin it was compiled with
    members: tuple[SceneMember, ...] = ()
    # the data of finished evaluations, for the next forks (`World.fork`'s ``data``)
    spare: list[mujoco.MjData] = field(default_factory=list)
    # the robot it was built from, until the next lookup: its plugin has that robot's brain
    built_for: list[RevolveBot] = field(default_factory=list)
    # forks read the world's spec and data: one thread at a time (a thread evaluator's)
    forking: threading.Lock = field(default_factory=threading.Lock, compare=False)


_body_worlds: OrderedDict[
    tuple[str, bool, SimulationSettings, tuple[tuple[int, str], ...]], _BodyWorld
] = OrderedDict()
_body_worlds_lock = threading.Lock()  # the cache is shared by a thread evaluator's threads
_scoring = threading.Lock()  # the fitness functions draw from one module-wide generator


def _body_world(
    robot: RevolveBot, settings: SimulationSettings, drawn: tuple[tuple[int, str], ...] = ()
) -> _BodyWorld:
    """The compiled world of ``robot``'s body, from this process's cache when the body (same
    modules, ids, orientations and colours) was seen with the same settings (and the same
    companions ``drawn`` from the population). `SceneError` when its scene cannot be laid
    out."""
    from ..revolve_bot.yaml_format import body_key

    key = (body_key(robot.body), robot.self_collide, settings, drawn)
    with _body_worlds_lock:
        cached = _body_worlds.get(key)
        if cached is not None:
            _body_worlds.move_to_end(key)
            cached.built_for.clear()
            return cached
    # built outside the lock, so threads build different bodies at once; a body two threads
    # built at once is kept once (both builds are the same world, bit for bit)
    built = _BodyWorld(
        *_scene_world(robot, settings, drawn=drawn, template=True), built_for=[robot]
    )
    with _body_worlds_lock:
        entry = _body_worlds.setdefault(key, built)
        _body_worlds.move_to_end(key)
        while len(_body_worlds) > _BODY_WORLDS_KEPT:
            _body_worlds.popitem(last=False)
    return entry


def evaluation_world(
    robot: RevolveBot,
    settings: SimulationSettings,
    *,
    visuals: bool = False,
    template: bool = False,
    drawn: tuple[tuple[int, str], ...] = (),
) -> tuple[BodyAnalysis, World | None, E.Plugin | None]:
    """``robot`` in the experiment's world as every evaluation places it: the model named
    `ROBOT_MODEL` at the origin, its lowest point ``z_start`` above the ground, its controller
    at ``controller_update_rate``; with a scene, its companions (those ``drawn`` from the
    population, as (id, YAML) pairs) and objects too. Returns the body's analysis, the world
    (never stepped) and the model's controller plugin; no world when the body's parts
    intersect (such robots are rejected, never simulated). Evaluations leave out the visuals
    (``visuals=False``): visuals neither collide nor weigh, so the simulation is bitwise the
    same (tested) at 4 % less cost (half the geoms to place at every step); a replay shows
    them. A ``template`` is a world to fork (`World.extended`): forks start from its state,
    but it starts no controller and makes no MuJoCo data until something asks for them."""
    return _scene_world(robot, settings, visuals=visuals, template=template, drawn=drawn)[:3]  # type: ignore[return-value]


def _scene_world(
    robot: RevolveBot,
    settings: SimulationSettings,
    *,
    visuals: bool = False,
    template: bool = False,
    drawn: tuple[tuple[int, str], ...] = (),
) -> tuple[BodyAnalysis, World | None, E.Plugin | None, tuple[SceneMember, ...]]:
    """`evaluation_world`, and the scene's members in that world. Alone, the robot extends
    the experiment's world (`World.extended`); with a scene, the world file's models, the
    robot and the scene's members are compiled together."""
    from ..revolve_bot.analyzer import analyze
    from ..revolve_bot.sdf_builder import BodyLayout
    from ..simulation.world import World

    layout = BodyLayout(robot)  # laid out once, for the analyzer and the SDF model
    analysis = analyze(robot, layout=layout)
    if analysis.has_intersections:
        return analysis, None, None, ()
    from ..simulation.terrains import ground_height, with_terrain

    box = analysis.bounding_box
    z = settings.z_start - float(box.min.z)
    z += ground_height(settings.terrain, box.min.x, box.max.x, box.min.y, box.max.y)
    model = replace(
        robot.to_sdf_model(
            Vector3(0.0, 0.0, z),
            update_rate=settings.controller_update_rate,
            layout=layout,
            visuals=visuals,
        ),
        name=ROBOT_MODEL,
    )
    members = _scene_members(settings, box, drawn)
    with warnings_ignored():  # e.g. brains without a controller: reported elsewhere
        if not members:
            world = _experiment_world(settings).extended(model, template=template)
            return analysis, world, model.plugins[0], members
        others = [m.model if visuals else _without_visuals(m.model) for m in members]
        sdf_world = _parsed_world(str(Path(settings.world)), tuple(settings.model_path))
        sdf_world = with_terrain(sdf_world, settings.terrain)
        world = World(
            replace(sdf_world, models=(*sdf_world.models, model, *others)),
            model_path=settings.model_path,
            timestep=settings.timestep,
        )
    return analysis, world, model.plugins[0], members


def _scene_members(
    settings: SimulationSettings, box: Any, drawn: tuple[tuple[int, str], ...]
) -> tuple[SceneMember, ...]:
    """The companions and objects of ``settings.scene`` around a robot of bounding box
    ``box`` at the origin (none without a scene)."""
    if settings.scene is None:
        return ()
    from ..scenes import companions_of, scene_members

    world_folder = str(Path(settings.world).parent)
    with warnings_ignored():  # e.g. brains without a controller
        return tuple(
            scene_members(
                settings.scene,
                companions_of(settings.scene, drawn),
                box,
                seed=settings.seed,
                z_start=settings.z_start,
                terrain=settings.terrain,
                update_rate=settings.controller_update_rate,
                model_path=(world_folder, *settings.model_path),
            )
        )


def _without_visuals(model: E.Model) -> E.Model:
    """A scene member's model without visual geoms (evaluations render nothing)."""
    return replace(model, links=tuple(replace(link, visuals=()) for link in model.links))


def evaluate(robot_yaml: str, settings: SimulationSettings) -> Evaluation:
    """Simulate the robot for ``grace_time + evaluation_time`` and score it.

    At every pose sample (``pose_update_frequency``) the robot manager records the robot's
    pose and its contact points with the ground (`World.contact_count`), which the
    ``contacts`` measure and the ``floor_is_lava`` fitness read.

    The body's compiled world is built once per process and forked for each evaluation
    (`World.fork`, with this robot's brain in the controller plugin): bitwise the same
    simulation as building it afresh, without the build. A `SceneJob` brings the
    companions drawn for it from the population.
    """
    from ..revolve_bot import RevolveBot

    start = time.perf_counter()
    robot = RevolveBot()
    robot.load_yaml(str(robot_yaml))  # a plain str: YAML's C reader takes no subclass
    drawn = robot_yaml.companions if isinstance(robot_yaml, SceneJob) else ()
    return evaluate_robot(robot, settings, started=start, drawn=drawn)


def evaluate_robot(
    robot: RevolveBot,
    settings: SimulationSettings,
    *,
    measures: bool = True,
    started: float | None = None,
    drawn: tuple[tuple[int, str], ...] = (),
) -> Evaluation:
    """`evaluate` for a robot already loaded (e.g. one whose CPG weights a learner sets);
    ``measures=False`` skips the behavioural measures (only the fitness is wanted);
    ``drawn``: the companions drawn for it from the population, (id, YAML) pairs."""
    from ..revolve_bot.sdf_builder import plugin_with_brain
    from ..scenes import SceneError

    start = time.perf_counter() if started is None else started
    try:
        body = _body_world(robot, settings, drawn)
    except SceneError as exc:  # e.g. no spot clear of the others for a companion
        return Evaluation(None, "failed", message=str(exc), seconds=time.perf_counter() - start)
    analysis = body.analysis
    if body.world is None or body.plugin is None:
        return Evaluation(
            None,
            "rejected",
            message=f"{analysis.intersections} intersecting parts",
            seconds=time.perf_counter() - start,
        )
    robot.simulation_boundaries = analysis.bounding_box
    robots = [(ROBOT_MODEL, robot), *_companion_robots(body.members)]
    built_now = any(r is robot for r in body.built_for)  # from this very robot: its brain
    body.built_for.clear()
    with warnings_ignored():  # e.g. brains without a controller: reported elsewhere
        plugins = None if built_now else {ROBOT_MODEL: [plugin_with_brain(body.plugin, robot)]}
        with body.forking:
            world = body.world.fork(
                plugins=plugins,
                share_model=True,  # an evaluation only steps it
                data=body.spare.pop() if body.spare else None,
            )
        managers = [
            (name, RobotManager(settings, bot, world.model_pose(name).position, world.time))
            for name, bot in robots
        ]
        named = [ROBOT_MODEL, *(m.name for m in body.members)] if settings.scene else []
        starts = {name: world.model_pose(name).position for name in named}

        def sample(now: float, poses: list[Pose], contacts: list[int] | None) -> None:
            # pose and ground contacts, as Revolve's managers got them
            for (_, manager), pose, count in zip(managers, poses, contacts or (), strict=True):
                manager.update(now, pose, contacts=count)

        names = [name for name, _ in managers]
        world.add_sampler(names, 1.0 / settings.pose_update_frequency, sample, contacts=True)
        world.run_for(settings.grace_time + settings.evaluation_time)
    position = world.model_pose(ROBOT_MODEL).position
    ends = {m.name: world.model_pose(m.name).position for m in body.members}
    body.spare.append(world.data)  # the world is done with: the next fork overwrites it
    if not world.stable:
        return Evaluation(
            None,
            "failed",
            message="; ".join(map(str, world.instabilities)),
            seconds=time.perf_counter() - start,
        )
    manager = managers[0][1]
    value = score(manager, robot, settings)
    behaviour: dict[str, Any] = {}
    if measures:
        robot.measure_body()
        behaviour = BehaviouralMeasurements(manager, robot).to_dict()
    evaluation = Evaluation(
        value,
        "ok",
        behaviour=behaviour,
        final_position=(position.x, position.y, position.z),
        seconds=0.0,
    )
    if settings.scene is not None:
        evaluation.scene = _scene_results(
            evaluation, robots, managers, body.members, starts, ends, settings, measures
        )
    evaluation.seconds = time.perf_counter() - start
    return evaluation


def _companion_robots(members: tuple[SceneMember, ...]) -> list[tuple[str, RevolveBot]]:
    """A fresh robot for each companion of a scene (each evaluation measures its own)."""
    from ..scenes.robots import robot_from_yaml

    return [(m.name, robot_from_yaml(m.robot_yaml)) for m in members if m.kind == "robot"]


def _scene_results(
    evaluation: Evaluation,
    robots: list[tuple[str, RevolveBot]],
    managers: list[tuple[str, RobotManager]],
    members: tuple[SceneMember, ...],
    starts: dict[str, Vector3],
    ends: dict[str, Vector3],
    settings: SimulationSettings,
    measures: bool,
) -> list[SceneResult]:
    """Every robot's and object's `SceneResult`: the evaluated robot's (slot 0) is the
    evaluation's; each companion is scored on its own samples."""
    out = [
        SceneResult(
            0,
            ROBOT_MODEL,
            "robot",
            "evaluated",
            _xyz(starts[ROBOT_MODEL]),
            evaluation.final_position or (0.0, 0.0, 0.0),
            evaluation.fitness,
            evaluation.behaviour,
        )
    ]
    by_name = {m.name: m for m in members}
    for slot, ((name, bot), (_, manager)) in enumerate(
        zip(robots[1:], managers[1:], strict=True), start=1
    ):
        behaviour: dict[str, Any] = {}
        if measures:
            bot.measure_body()
            behaviour = BehaviouralMeasurements(manager, bot).to_dict()
        member = by_name[name]
        out.append(
            SceneResult(
                slot,
                name,
                "robot",
                member.source,
                _xyz(starts[name]),
                _xyz(ends[name]),
                score(manager, bot, settings),
                behaviour,
                member.individual,
            )
        )
    for member in members:
        if member.kind == "object":
            out.append(
                SceneResult(
                    len(out),
                    member.name,
                    "object",
                    member.source,
                    _xyz(starts[member.name]),
                    _xyz(ends[member.name]),
                )
            )
    return out


def _xyz(v: Vector3) -> tuple[float, float, float]:
    return (float(v.x), float(v.y), float(v.z))


def score(manager: RobotManager, robot: RevolveBot, settings: SimulationSettings) -> float | None:
    """The fitness of a finished simulation (fitness functions that draw random numbers get
    a seed from the experiment seed and the robot's id)."""
    with _scoring:
        fitness_functions.seed(_stable_seed(settings.seed, str(robot.id)))
        value = fitness_functions.get(settings.fitness)(manager, robot)
    return None if value is None else float(value)
