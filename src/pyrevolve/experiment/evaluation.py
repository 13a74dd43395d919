"""One robot evaluation: a pure function of the robot's YAML and the simulation settings.

Each evaluation steps a world of its own, forked from its body's compiled world (built once
per process and body; the parsed world file is cached per process too), so the result is
bitwise the same in any process, in any order, on any worker, cached or not — which is what
makes experiments reproducible across evaluators and resumable.
"""

from __future__ import annotations

import functools
import hashlib
import time
import warnings
from collections import OrderedDict
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ..evolution import fitness as fitness_functions
from ..evolution.measures import BehaviouralMeasurements
from ..evolution.robot_manager import RobotManager
from ..SDF import elements as E
from ..SDF.math import Vector3

if TYPE_CHECKING:
    import mujoco

    from ..revolve_bot import RevolveBot
    from ..revolve_bot.analyzer import BodyAnalysis
    from ..simulation.terrains import TerrainSpec
    from ..simulation.world import World

__all__ = [
    "Evaluation",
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

    @property
    def warmup_time(self) -> float:  # what RobotManager reads
        return self.grace_time


@dataclass
class Evaluation:
    """What an evaluation gives: fitness (None if rejected or failed) and measures."""

    fitness: float | None
    status: str = "ok"  # ok | rejected (parts intersect) | failed
    behaviour: dict[str, Any] = field(default_factory=dict)
    final_position: tuple[float, float, float] | None = None
    seconds: float = 0.0  # wall-clock time of the evaluation
    message: str = ""
    phenotype: str | None = None  # the robot as evaluated, if it differs (learned weights)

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

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        sdf_world = with_terrain(_parsed_world(path, model_path), terrain)
        return World(sdf_world, model_path=model_path, timestep=timestep)


def _stable_seed(*keys: object) -> int:
    return int.from_bytes(hashlib.sha256(repr(keys).encode()).digest()[:8], "big")


ROBOT_MODEL = "robot"  # the robot's model name in every evaluation world
_BODY_WORLDS_KEPT = 32  # compiled bodies kept per process (a few hundred kB each)


@dataclass(frozen=True)
class _BodyWorld:
    """One body, analysed and (unless its parts intersect) compiled into the evaluation world,
    never stepped: every evaluation of a robot with this body forks it."""

    analysis: BodyAnalysis
    world: World | None = None
    plugin: E.Plugin | None = None  # the controller plugin it was compiled with
    # the data of finished evaluations, for the next forks (`World.fork`'s ``data``)
    spare: list[mujoco.MjData] = field(default_factory=list)
    # the robot it was built from, until the next lookup: its plugin has that robot's brain
    built_for: list[RevolveBot] = field(default_factory=list)


_body_worlds: OrderedDict[tuple[str, bool, SimulationSettings], _BodyWorld] = OrderedDict()


def _body_world(robot: RevolveBot, settings: SimulationSettings) -> _BodyWorld:
    """The compiled world of ``robot``'s body, from this process's cache when the body (same
    modules, ids, orientations and colours) was seen with the same settings."""
    from ..revolve_bot.yaml_format import body_key

    key = (body_key(robot.body), robot.self_collide, settings)
    cached = _body_worlds.get(key)
    if cached is not None:
        _body_worlds.move_to_end(key)
        cached.built_for.clear()
        return cached
    entry = _BodyWorld(*evaluation_world(robot, settings, template=True), built_for=[robot])
    _body_worlds[key] = entry
    while len(_body_worlds) > _BODY_WORLDS_KEPT:
        _body_worlds.popitem(last=False)
    return entry


def evaluation_world(
    robot: RevolveBot,
    settings: SimulationSettings,
    *,
    visuals: bool = False,
    template: bool = False,
) -> tuple[BodyAnalysis, World | None, E.Plugin | None]:
    """``robot`` in the experiment's world as every evaluation places it: the model named
    `ROBOT_MODEL` at the origin, its lowest point ``z_start`` above the ground, its controller
    at ``controller_update_rate``. Returns the body's analysis, the world (never stepped) and
    the model's controller plugin; no world when the body's parts intersect (such robots are
    rejected, never simulated). Evaluations leave out the visuals (``visuals=False``): visuals
    neither collide nor weigh, so the simulation is bitwise the same (tested) at 4 % less cost
    (half the geoms to place at every step); a replay shows them. A ``template`` is a world
    to fork (`World.extended`): forks start from its state, but it starts no controller and
    makes no MuJoCo data until something asks for them."""
    from ..revolve_bot.analyzer import analyze
    from ..revolve_bot.sdf_builder import BodyLayout

    layout = BodyLayout(robot)  # laid out once, for the analyzer and the SDF model
    analysis = analyze(robot, layout=layout)
    if analysis.has_intersections:
        return analysis, None, None
    from ..simulation.terrains import ground_height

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
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # e.g. brains without a controller: reported elsewhere
        world = _experiment_world(settings).extended(model, template=template)
    return analysis, world, model.plugins[0]


def evaluate(robot_yaml: str, settings: SimulationSettings) -> Evaluation:
    """Simulate the robot for ``grace_time + evaluation_time`` and score it.

    At every pose sample (``pose_update_frequency``) the robot manager records the robot's
    pose and its contact points with the ground (`World.contact_count`), which the
    ``contacts`` measure and the ``floor_is_lava`` fitness read.

    The body's compiled world is built once per process and forked for each evaluation
    (`World.fork`, with this robot's brain in the controller plugin): bitwise the same
    simulation as building it afresh, without the ~25 ms build.
    """
    from ..revolve_bot import RevolveBot

    start = time.perf_counter()
    robot = RevolveBot()
    robot.load_yaml(robot_yaml)
    return evaluate_robot(robot, settings, started=start)


def evaluate_robot(
    robot: RevolveBot,
    settings: SimulationSettings,
    *,
    measures: bool = True,
    started: float | None = None,
) -> Evaluation:
    """`evaluate` for a robot already loaded (e.g. one whose CPG weights a learner sets);
    ``measures=False`` skips the behavioural measures (only the fitness is wanted)."""
    from ..revolve_bot.sdf_builder import plugin_with_brain

    start = time.perf_counter() if started is None else started
    body = _body_world(robot, settings)
    analysis = body.analysis
    if body.world is None or body.plugin is None:
        return Evaluation(
            None,
            "rejected",
            message=f"{analysis.intersections} intersecting parts",
            seconds=time.perf_counter() - start,
        )
    robot.simulation_boundaries = analysis.bounding_box
    built_now = any(r is robot for r in body.built_for)  # from this very robot: its brain
    body.built_for.clear()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # e.g. brains without a controller: reported elsewhere
        world = body.world.fork(
            plugins=None if built_now else {ROBOT_MODEL: [plugin_with_brain(body.plugin, robot)]},
            share_model=True,  # an evaluation only steps it
            data=body.spare.pop() if body.spare else None,
        )
        name = ROBOT_MODEL
        manager = RobotManager(settings, robot, world.model_pose(name).position, world.time)

        def sample(w: World) -> None:  # pose and ground contacts, as Revolve's managers got
            manager.update(w.time, w.model_pose(name), contacts=w.contact_count(name))

        world.add_callback(sample, 1.0 / settings.pose_update_frequency)
        world.run_for(settings.grace_time + settings.evaluation_time)
    position = world.model_pose(name).position
    body.spare.append(world.data)  # the world is done with: the next fork overwrites it
    if not world.stable:
        return Evaluation(
            None,
            "failed",
            message="; ".join(map(str, world.instabilities)),
            seconds=time.perf_counter() - start,
        )
    value = score(manager, robot, settings)
    behaviour: dict[str, Any] = {}
    if measures:
        robot.measure_body()
        behaviour = BehaviouralMeasurements(manager, robot).to_dict()
    return Evaluation(
        value,
        "ok",
        behaviour=behaviour,
        final_position=(position.x, position.y, position.z),
        seconds=time.perf_counter() - start,
    )


def score(manager: RobotManager, robot: RevolveBot, settings: SimulationSettings) -> float | None:
    """The fitness of a finished simulation (fitness functions that draw random numbers get
    a seed from the experiment seed and the robot's id)."""
    fitness_functions.seed(_stable_seed(settings.seed, str(robot.id)))
    value = fitness_functions.get(settings.fitness)(manager, robot)
    return None if value is None else float(value)
