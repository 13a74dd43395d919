"""Replaying a stored individual: the robot as it was evaluated (its stored phenotype, learned
weights included) in its experiment's world, placed exactly as the evaluation placed it
(`pyrevolve.experiment.evaluation.evaluation_world`), now with its visuals.

Visuals neither collide nor weigh, so a replay of the evaluation window
(``grace_time + evaluation_time``) ends where the evaluation ended. `play` shows it live (a
window or the web viewer), again from the start after each window; `record_walk` films it with
a camera following the robot (``revolve replay --video`` and the report's video);
`walk_trajectory` samples its path (``revolve replay --trajectory``, the report's and the
dashboard's trajectory plots).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import RevolveError
from .evaluation import ROBOT_MODEL, SimulationSettings, evaluation_world

if TYPE_CHECKING:
    from matplotlib.figure import Figure

    from ..revolve_bot import RevolveBot
    from ..revolve_bot.analyzer import BodyAnalysis
    from ..SDF.math import Pose
    from ..simulation.world import World
    from .reader import ExperimentReader
    from .storage import StoredIndividual

__all__ = [
    "FRAME",
    "Replay",
    "drawn_companions",
    "ground_label",
    "play",
    "record_walk",
    "simulation_settings",
    "trajectory_plot",
    "walk_trajectory",
]

FRAME = 1.0 / 60.0  # simulated seconds between the frames a live viewer is shown


def simulation_settings(config: Mapping[str, Any]) -> SimulationSettings:
    """The settings a run evaluated with, from its stored configuration (`ExperimentRow.config`),
    read as ``revolve evolve`` read them: the ``simulation:`` section with the experiment's seed."""
    from .config import _section

    settings = _section(SimulationSettings, config.get("simulation"), "simulation")
    return replace(settings, seed=int(config.get("seed", 0)))


def drawn_companions(source: Any, individual_id: int) -> tuple[tuple[int, str], ...]:
    """The companions a scene drew from the population for individual ``individual_id``'s
    evaluation (in the reference environment, the last, of a run with environments), as
    (id, stored phenotype) pairs, from ``source`` (an `ExperimentStore` or
    `ExperimentReader`); none without such a scene."""
    given = source.config.get("environments") or []
    environment = given[-1]["name"] if given else ""
    rows = source.scene_results(individual_id).get((individual_id, environment), [])
    out = []
    for row in rows:
        if row.individual is not None:
            companion = source.individual(row.individual)
            if companion is not None:
                out.append((row.individual, companion.phenotype))
    return tuple(out)


def _world_of(
    robot: RevolveBot,
    settings: SimulationSettings,
    drawn: tuple[tuple[int, str], ...] = (),
    *,
    visuals: bool = True,
) -> tuple[BodyAnalysis, World]:
    """``robot`` placed in its evaluation world (with visuals, to be seen; and the companions
    ``drawn`` for it from the population), and its body's analysis."""
    if not Path(settings.world).is_file():
        raise RevolveError(
            f"the experiment's world file {settings.world} is not here (a relative path is "
            f"relative to the folder the experiment ran in)"
        )
    analysis, world, _plugin = evaluation_world(robot, settings, visuals=visuals, drawn=drawn)
    if world is None:
        raise RevolveError(
            f"robot '{robot.id}' has {analysis.intersections} intersecting parts: it cannot be "
            f"simulated"
        )
    return analysis, world


def record_walk(
    robot: RevolveBot,
    settings: SimulationSettings,
    path: str | Path,
    seconds: float,
    *,
    fps: float = 30.0,
    width: int = 640,
    height: int = 480,
    drawn: tuple[tuple[int, str], ...] = (),
) -> int:
    """Film ``seconds`` of ``robot`` in its evaluation world (with the companions ``drawn``
    for it) to the MP4 ``path``, the camera following it; returns the number of frames (one
    at the start, then ``fps`` a second). RenderingUnavailable (before anything is built)
    where headless rendering does not work."""
    import mujoco

    from ..simulation.render import require_rendering

    require_rendering()
    analysis, world = _world_of(robot, settings, drawn)
    try:
        camera = mujoco.MjvCamera()
        extent = float(analysis.bounding_box.size.norm())
        camera.distance, camera.elevation, camera.azimuth = max(0.5, 2.2 * extent), -30.0, 135.0

        def follow(w: World) -> None:
            camera.lookat[:] = w.model_pose(ROBOT_MODEL).position.to_array()

        follow(world)
        world.add_callback(follow, 1.0 / fps)  # before the recorder's: each frame looks at it
        stop = world.record_video(path, fps=fps, width=width, height=height, camera=camera)
        try:
            world.run_for(seconds)
        finally:
            frames = stop()
    finally:
        world.close()
    return frames


def walk_trajectory(
    robot: RevolveBot,
    settings: SimulationSettings,
    seconds: float | None = None,
    drawn: tuple[tuple[int, str], ...] = (),
) -> np.ndarray:
    """The path of ``robot``'s core in its evaluation world (with the scene's companions
    ``drawn`` from the population, if any) over ``seconds`` (default: the evaluation window,
    ``grace_time + evaluation_time``): rows (t, x, y, z), at the start, every
    ``1 / pose_update_frequency`` s (when the evaluation's robot manager sampled it) and at
    the end. Simulated without visuals, as evaluations are: the same positions."""
    _, world = _world_of(robot, settings, drawn, visuals=False)
    window = settings.grace_time + settings.evaluation_time if seconds is None else seconds
    rows: list[tuple[float, float, float, float]] = []

    def sample(now: float, poses: list[Pose], contacts: object = None) -> None:
        p = poses[0].position
        rows.append((now, p.x, p.y, p.z))

    try:
        sample(world.time, world.model_poses([ROBOT_MODEL]))
        world.add_sampler([ROBOT_MODEL], 1.0 / settings.pose_update_frequency, sample)
        world.run_for(window)
        if world.time > rows[-1][0] + 1e-9:  # and where it ended
            sample(world.time, world.model_poses([ROBOT_MODEL]))
    finally:
        world.close()
    return np.array(rows, dtype=float).reshape(-1, 4)


def trajectory_plot(
    title: str, paths: Sequence[tuple[str, np.ndarray]], settings: SimulationSettings
) -> Figure:
    """Paths walked with ``settings`` (`walk_trajectory`'s) seen from above, over the ground
    they were walked on: the experiment's terrain, its heights regenerated from its stored
    spec (`pyrevolve.simulation.terrains.cached_heightfield`), or the world's own ground."""
    from ..simulation.terrains import cached_heightfield
    from .plots import trajectory_figure

    terrain = cached_heightfield(settings.terrain)
    return trajectory_figure(title, paths, terrain, ground=f"on {ground_label(settings)}")


def ground_label(settings: SimulationSettings) -> str:
    """What the robots walk on: ``crater terrain (seed 3, 20 × 20 m)``, or the world's own
    ground (``the ground of plane.world``)."""
    if settings.terrain is not None:
        return settings.terrain.label
    return f"the ground of {Path(settings.world).name}"


def play(
    world: World,
    window: float,
    *,
    seconds: float | None = None,
    realtime: bool = True,
    frame: Callable[[World], bool] | None = None,
) -> float:
    """Simulate ``world`` ``window`` seconds from where it is, then reset it to the start
    (`World.reset`) and again, until ``seconds`` simulated seconds in all (None: until
    ``frame`` returns False). ``frame(world)`` is called every `FRAME` (and at each window's
    end); returns the simulated seconds. ``realtime`` paces it to the wall clock."""
    dt = world.model.opt.timestep
    per_frame = max(1, round(FRAME / dt))
    window_steps = max(1, round(window / dt))
    total = None if seconds is None else round(seconds / dt)
    done = in_window = 0
    while total is None or done < total:
        if in_window == window_steps:
            world.reset()
            in_window = 0
        steps = min(per_frame, window_steps - in_window)
        if total is not None:
            steps = min(steps, total - done)
        world.run_for(steps * dt, realtime=realtime)
        done += steps
        in_window += steps
        if frame is not None and not frame(world):
            break
    return done * dt


@dataclass(frozen=True)
class Replay:
    """A stored individual and the settings its experiment evaluated it with (and, in a
    scene with companions from the population, those drawn for it)."""

    experiment: str
    individual: StoredIndividual
    settings: SimulationSettings
    drawn: tuple[tuple[int, str], ...] = ()

    @classmethod
    def load(cls, reader: ExperimentReader, individual_id: int, *, where: str = "") -> Replay:
        """Individual ``individual_id`` of ``reader``'s experiment; RevolveError (one line
        starting with ``where``, default the database) if it is not stored or was rejected
        (its parts intersect: it was never simulated)."""
        where = where or reader.url
        individual = reader.individual(individual_id)
        if individual is None:
            raise RevolveError(
                f"{where}: no individual {individual_id} in experiment '{reader.name}'"
            )
        if individual.status == "rejected":
            reason = f" ({individual.message})" if individual.message else ""
            raise RevolveError(
                f"{where}: individual {individual_id} of experiment '{reader.name}' was "
                f"rejected{reason}: it was never simulated, so there is nothing to replay"
            )
        try:
            settings = simulation_settings(reader.config)
        except RevolveError as exc:
            raise RevolveError(f"{where}: the stored configuration: {exc}") from None
        return cls(reader.name, individual, settings, drawn_companions(reader, individual_id))

    @property
    def window(self) -> float:
        """The simulated seconds of an evaluation: ``grace_time + evaluation_time``."""
        return self.settings.grace_time + self.settings.evaluation_time

    def robot(self) -> RevolveBot:
        """The robot as evaluated (its stored phenotype)."""
        from ..revolve_bot import RevolveBot

        robot = RevolveBot()
        robot.load_yaml(self.individual.phenotype)
        return robot

    def world(self) -> World:
        """A fresh world with the robot (model `ROBOT_MODEL`) where its evaluation started."""
        return _world_of(self.robot(), self.settings, self.drawn)[1]

    def trajectory(self, seconds: float | None = None) -> np.ndarray:
        """Its path over the evaluation window (or ``seconds``): `walk_trajectory`."""
        return walk_trajectory(self.robot(), self.settings, seconds, self.drawn)

    def record(self, path: str | Path, seconds: float | None = None, *, fps: float = 30.0) -> int:
        """Film the evaluation window (or ``seconds``, without starting over) to ``path``;
        returns the number of frames."""
        return record_walk(
            self.robot(), self.settings, path, seconds or self.window, fps=fps, drawn=self.drawn
        )
