"""Revolve's fitness functions, evaluated on a `RobotManager` window.

Each is called as ``f(robot_manager, robot)`` and returns a float (``online_old_revolve`` also
accepts Revolve's one-argument call). They are meant to be polled while a robot walks, so on a
window with no or one sample they return their "no motion" value instead of raising. Look one
up by name with `get` (what ``--fitness NAME`` uses); `FITNESS_FUNCTIONS` lists them all.
"""

from __future__ import annotations

import math
import random as _random
from collections.abc import Callable, Mapping
from itertools import pairwise
from typing import TYPE_CHECKING, Any

from pyrevolve.errors import RevolveError
from pyrevolve.evolution import measures
from pyrevolve.SDF.math import Quaternion, Vector3

if TYPE_CHECKING:
    from pyrevolve.evolution.robot_manager import RobotManager

__all__ = [
    "FITNESS_FUNCTIONS",
    "FitnessFunction",
    "directed_locomotion",
    "displacement",
    "displacement_velocity",
    "displacement_velocity_hill",
    "floor_is_lava",
    "gait_and_rotation",
    "gait_with_rotation",
    "get",
    "online_old_revolve",
    "panoramic_rotation",
    "random",
    "rotation",
    "rotation_with_gait",
    "seed",
    "size_penalty",
    "stupid",
]

FitnessFunction = Callable[..., float]

_rng = _random.Random()


def seed(n: int | None = None) -> None:
    """Seed the generator behind `random` (``None``: from the OS), for reproducible runs."""
    _rng.seed(n)


def stupid(robot_manager: RobotManager, robot: Any) -> float:
    """Always 1.0: every robot is equally fit (tests selection without a signal)."""
    return 1.0


def random(robot_manager: RobotManager, robot: Any) -> float:
    """A uniform number in [0, 1): random search. Reproducible after `seed`."""
    return _rng.random()


def displacement(robot_manager: RobotManager, robot: Any) -> float:
    """Straight-line ground distance (m) between the first and last samples of the window."""
    return measures.displacement_vanilla(robot_manager)


def displacement_velocity(robot_manager: RobotManager, robot: Any) -> float:
    """Straight-line ground speed (m/s) over the window."""
    return measures.displacement_velocity(robot_manager)


def _setting(robot_manager: Any, name: str, default: float) -> float:
    value = getattr(robot_manager, name, None)
    if value is None:
        value = getattr(getattr(robot_manager, "conf", None), name, default)
    return float(value)


def online_old_revolve(robot_manager: RobotManager, robot: Any = None) -> float:
    """The original Revolve's online fitness, ``(1 − d·l)·(a·dS + b·S + c·l)``.

    With dS the displacement velocity, S the path velocity and l the robot size. The factors are
    the newer Revolve's hard-coded values (a = 5, b = 1, c = 0, d = 0): ``5·dS + S``. A value
    above the fitness limit 1.0 m/s is treated as a physics glitch and scores 0. It is also 0
    until the robot is ``0.25·evaluation_time`` old and past its warm-up, so that there is some
    data (both times come from the manager), and, unlike Revolve, while the window holds fewer
    than two samples, whose displacement velocity is undefined.
    """
    v_fac, d_fac, s_fac = 1.0, 5.0, 0.0
    size_discount, fitness_limit = 0.0, 1.0

    age = robot_manager.age()
    evaluation_time = _setting(robot_manager, "evaluation_time", 30.0)
    warmup_time = _setting(robot_manager, "warmup_time", 0.0)
    if age < 0.25 * evaluation_time or age < warmup_time or len(robot_manager._positions) < 2:
        return 0.0

    size = robot_manager.size
    d = 1.0 - size_discount * size
    v = d * (
        d_fac * measures.displacement_velocity(robot_manager)
        + v_fac * measures.velocity(robot_manager)
        + s_fac * size
    )
    return v if v <= fitness_limit else 0.0


def _morphology(robot: Any) -> dict[str, Any]:
    """The body measures of ``robot`` (an `Individual` or its phenotype), measured if need be."""
    phenotype = getattr(robot, "phenotype", robot)
    measured = getattr(phenotype, "_morphological_measurements", None)
    if measured is None:
        measured = phenotype.measure_body()
    return dict(measured.measurements_to_dict())


def size_penalty(robot_manager: RobotManager, robot: Any) -> float:
    """``1 / absolute_size`` of the body (tag frontiers2020's cost of being big)."""
    return 1 / _morphology(robot)["absolute_size"]


def displacement_velocity_hill(
    robot_manager: RobotManager, robot: Any, cost: bool | None = None
) -> float:
    """Climbing speed along +y; going down is scaled by 1/10 and not moving scores −0.1.

    Given ``cost`` (tag frontiers2020's form, which its scripts call with ``cost=False``), a
    body without hinges also scores −0.1 and, with ``cost`` true, the value is multiplied
    (or, if negative, divided) by `size_penalty` squared. Without it, Revolve master's."""
    h = measures.displacement_velocity_hill(robot_manager)
    if cost is None:
        if h < 0:
            return h / 10.0
        return -0.1 if h == 0 else h
    if h == 0 or _morphology(robot)["hinge_count"] == 0:
        h = -0.1
    elif h < 0:
        h /= 10
    if cost:
        penalty = size_penalty(robot_manager, robot) ** 2
        h = h * penalty if h >= 0 else h / penalty
    return h


def floor_is_lava(robot_manager: RobotManager, robot: Any, cost: bool | None = None) -> float:
    """Speed along +y rewarded for touching the floor little: ``h/c`` if h ≥ 0, else ``h·c``.

    ``c`` is `measures.contacts` (ground contact points per module, summed over the window's
    pose samples), floored at 0.0001. ``h`` is `measures.displacement_velocity_hill` (Revolve
    master) or, given ``cost`` (tag frontiers2020), the fitness `displacement_velocity_hill`
    with that ``cost``.
    """
    if cost is None:
        h = measures.displacement_velocity_hill(robot_manager)
    else:
        h = displacement_velocity_hill(robot_manager, robot, cost)
    c = max(measures.contacts(robot_manager, getattr(robot, "phenotype", robot)), 0.0001)
    return h / c if h >= 0 else h * c


def directed_locomotion(robot_manager: RobotManager, robot: Any) -> float:
    """Walk straight in the direction the robot faced at the start of the window.

    The target direction is ``β0 = yaw0 − π/2`` (Revolve's robots face their local −y, "head
    direction = orientation − 90°"); the travelled direction is β1, from the first to the last
    position; δ is the angle between them (0…π). With ``proj`` the signed distance travelled
    along the target line, ``e`` the final distance from that line and L the path length::

        fitness = (|proj|/L)·(proj/(δ + 1) − 0.01·e)

    Difference from Revolve: it projects the end point onto the line ``y = A·x + B`` (A = tan β0)
    with ``X_p = A·(y1 − B) + x1/(A² + 1)``, a misplaced parenthesis; the foot of the
    perpendicular is ``X_p = (x1 + A·(y1 − B))/(A² + 1)``. This uses the correct foot, written
    with the unit direction vector (so it also works for β0 = ±90°, where tan β0 blows up):
    ``proj = (p1 − p0)·u`` and ``e = |(p1 − p0) × u|``. It is 0 while the robot has not moved.
    """
    positions = robot_manager._positions
    if len(positions) < 2 or not robot_manager._orientations:
        return 0.0
    path = measures.path_length(robot_manager)
    if path <= 0:
        return 0.0

    beta0 = float(robot_manager._orientations[0][2]) - math.pi / 2.0
    if beta0 < -math.pi:
        beta0 += 2.0 * math.pi
    p0, p1 = positions[0], positions[-1]
    dx, dy = p1.x - p0.x, p1.y - p0.y
    beta1 = math.atan2(dy, dx)
    delta = abs(beta1 - beta0)
    if delta > math.pi:
        delta = 2.0 * math.pi - delta

    ux, uy = math.cos(beta0), math.sin(beta0)
    proj = dx * ux + dy * uy  # negative exactly when δ > π/2, as in Revolve
    off_line = abs(dx * uy - dy * ux)
    return (abs(proj) / path) * (proj / (delta + 1.0) - 0.01 * off_line)


def _wrap_angle(a: float) -> float:
    return (a + math.pi) % (2.0 * math.pi) - math.pi


def rotation(robot_manager: RobotManager, robot: Any, factor_orien_ds: float = 0.0) -> float:
    """Total yaw turned over the window (rad, counter-clockwise positive), minus
    ``factor_orien_ds·path_length`` to discourage turning by walking in circles.

    Each step's yaw change is taken as the shortest turn (wrapped into [−π, π)). Revolve only
    unwraps when the yaw jumps between above π/2 and below −π/2; the two agree whenever the
    robot turns less than 90° between samples, and this one stays right for larger steps too.
    """
    orientations = robot_manager._orientations
    total = 0.0
    for prev, cur in pairwise(orientations):
        total += _wrap_angle(float(cur[2]) - float(prev[2]))
    return total - factor_orien_ds * robot_manager._dist


_Y_AXIS = Vector3(0.0, 1.0, 0.0)


def _candidate_axes(robot_manager: RobotManager) -> dict[Any, list[Vector3]]:
    """Per-sample world directions of the robot's axes that `panoramic_rotation` may track."""
    vecs = list(robot_manager._orientation_vecs)
    if vecs and isinstance(vecs[0], Mapping):  # Revolve's form: {orientation: Vector3}
        return {key: [v[key] for v in vecs] for key in vecs[0]}
    axes: dict[Any, list[Vector3]] = {"x": vecs}
    orientations = robot_manager._orientations
    if len(orientations) == len(vecs):
        axes["y"] = [Quaternion.from_rpy(*map(float, o)).rotate(_Y_AXIS) for o in orientations]
    return axes


def panoramic_rotation(
    robot_manager: RobotManager, robot: Any, vertical_angle_limit: float = math.pi / 4
) -> float:
    """Angle (rad) swept in the ground plane by one horizontal axis of the robot: a panoramic
    scan of the surroundings. A full turn on the spot scores 2π.

    The axis is whichever of the robot's local +x and +y points most horizontally at the first
    sample (Revolve picks among its stored orientation vectors the same way). The sum stops,
    keeping what it had, once that axis tilts more than ``vertical_angle_limit`` from the
    ground plane.
    """
    axes = _candidate_axes(robot_manager)
    if not axes or not next(iter(axes.values())):
        return 0.0
    chosen = min(axes.values(), key=lambda seq: abs(seq[0].z))
    vertical_limit = math.sin(vertical_angle_limit)
    total = 0.0
    for u, v in pairwise(chosen):
        if abs(u.z) > vertical_limit:
            break
        total += math.atan2(u.x * v.y - u.y * v.x, u.x * v.x + u.y * v.y)
    return total


def gait_with_rotation(robot_manager: RobotManager, robot: Any) -> float:
    """Mostly walking: ``0.75·displacement + 0.25·rotation``.

    (One Revolve branch instead mixes displacement with `panoramic_rotation`, each rescaled
    by a constant; this follows the unscaled version.)
    """
    return 0.75 * displacement(robot_manager, robot) + 0.25 * rotation(robot_manager, robot)


def gait_and_rotation(robot_manager: RobotManager, robot: Any) -> float:
    """Walking and turning equally: ``0.5·displacement + 0.5·rotation``."""
    return 0.5 * displacement(robot_manager, robot) + 0.5 * rotation(robot_manager, robot)


def rotation_with_gait(robot_manager: RobotManager, robot: Any) -> float:
    """Mostly turning: ``0.25·displacement + 0.75·rotation``."""
    return 0.25 * displacement(robot_manager, robot) + 0.75 * rotation(robot_manager, robot)


FITNESS_FUNCTIONS: dict[str, FitnessFunction] = {
    f.__name__: f
    for f in (
        stupid,
        random,
        displacement,
        displacement_velocity,
        online_old_revolve,
        displacement_velocity_hill,
        floor_is_lava,
        directed_locomotion,
        rotation,
        panoramic_rotation,
        gait_with_rotation,
        gait_and_rotation,
        rotation_with_gait,
    )
}
"""Every fitness function by name; all can be called as ``f(robot_manager, robot)``."""


def get(name: str) -> FitnessFunction:
    """The fitness function called ``name`` (dashes may stand for underscores)."""
    key = name.strip().replace("-", "_")
    try:
        return FITNESS_FUNCTIONS[key]
    except KeyError:
        valid = ", ".join(sorted(FITNESS_FUNCTIONS))
        raise RevolveError(
            f"Unknown fitness function {name!r}; valid names are: {valid}."
        ) from None
