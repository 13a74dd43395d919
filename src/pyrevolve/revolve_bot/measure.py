"""Revolve's morphological and brain measures (Revolve's pyrevolve/revolve_bot/measure/).

The body measures follow Revolve's ``MeasureBody`` formula by formula, including which
modules count where: ``absolute_size`` S = bricks + hinges + 1 (no sensors); branching counts
children that are not sensors of either kind, while extremities, extensiveness and free slots
ignore only touch-sensor children (a ``FixedBrickSensor`` is a child there, can itself be an
extremity, and has no free slots, since in Revolve it is not a brick). Hinges are "active"
only when something hangs from them.

The 2-D grid is the substrate grid (`RevolveBot.update_substrate`) without touch sensors,
which Revolve's measure traversal leaves out too; the core's cell (0, 0) always counts.
``width`` spans the core's left–right axis (slots 2/3) and ``height`` its front–back axis
(slots 1/0), as in Revolve's grid, so a straight snake is 1 wide.

Brain measures are Revolve's ``RevolveBot.measure_brain``: a body without an active hinge
(one that carries something) gives 0 for every brain measure, whatever the brain; a brain
without parameters gives 0 for the parameter measures but ``avg_inter_dev_params`` =
sigmoid(0) = 0.5, as Revolve's.

Where Revolve misbehaves, this module does the sensible thing:

* ``proportion``: Revolve's ``measure_proportion`` returned nothing when width < height (its
  stored value was right); here it is always min/max.
* ``sensors``: with no free slot Revolve divided by 0.0001 (so a touch sensor on a hinge gave
  10000); here it is 0.0. Bodies plasticoding develops never have that case (their sensors
  sit on free core or brick slots).
* ``limbs``: a core carrying only brick sensors made Revolve divide by zero; here it is 0.0.
* a brain other than a neural network (with an active hinge) made Revolve raise "Brain not
  supported" (logged, no measures); here every value is None.
"""

from __future__ import annotations

import fnmatch
import math
from dataclasses import asdict, dataclass, fields
from typing import TYPE_CHECKING

import numpy as np

from .brain import BrainNN
from .brain.neural_network import NEURON_PARAMETERS
from .modules import (
    ActiveHingeModule,
    BrickModule,
    BrickSensorModule,
    CoreModule,
    RevolveModule,
    TouchSensorModule,
)

if TYPE_CHECKING:
    from .revolve_bot import RevolveBot

__all__ = [
    "MAX_PARAM",
    "BrainMeasurements",
    "MorphologicalMeasurements",
    "body_grid",
    "measure_body",
    "measure_brain",
]

MAX_PARAM = 10  # Revolve's range of the oscillator parameters (``MeasureBrain(brain, 10)``)


@dataclass
class MorphologicalMeasurements:
    """Revolve's body descriptors; `to_dict` gives exactly Revolve's keys, in its order."""

    branching: float
    branching_modules_count: int
    limbs: float
    extremities: int
    length_of_limbs: float
    extensiveness: int
    coverage: float
    joints: float
    hinge_count: int
    active_hinges_count: int
    brick_count: int
    touch_sensor_count: int
    brick_sensor_count: int
    proportion: float
    width: int
    height: int
    absolute_size: int
    sensors: float
    symmetry: float

    def to_dict(self) -> dict[str, float | int]:
        return asdict(self)

    def measurements_to_dict(self) -> dict[str, float | int]:
        """Revolve's name for `to_dict`."""
        return self.to_dict()


@dataclass
class BrainMeasurements:
    """Revolve's brain descriptors (neural-network brains only). For any other brain, or
    none, every value is None (Revolve raised "Brain not supported")."""

    avg_period: float | None = None
    dev_period: float | None = None
    avg_phase_offset: float | None = None
    dev_phase_offset: float | None = None
    avg_amplitude: float | None = None
    dev_amplitude: float | None = None
    avg_intra_dev_params: float | None = None
    avg_inter_dev_params: float | None = None
    sensors_reach: float | None = None
    recurrence: float | None = None
    synaptic_reception: float | None = None

    @property
    def supported(self) -> bool:
        """Whether the brain could be measured (a neural network)."""
        return any(getattr(self, f.name) is not None for f in fields(self))

    def to_dict(self) -> dict[str, float | None]:
        return asdict(self)

    def measurements_to_dict(self) -> dict[str, float | None]:
        """Revolve's name for `to_dict`."""
        return self.to_dict()


# --- body ---------------------------------------------------------------------------------------
def _is_brick(module: RevolveModule) -> bool:
    return isinstance(module, BrickModule) and not isinstance(module, BrickSensorModule)


def _children(module: RevolveModule, *, skip_brick_sensors: bool) -> int:
    """Children that count as structure: touch sensors never do, brick sensors optionally."""
    skip: tuple[type, ...] = (TouchSensorModule,)
    if skip_brick_sensors:
        skip += (BrickSensorModule,)
    return sum(1 for _, child in module.iter_children() if not isinstance(child, skip))


def body_grid(robot: RevolveBot) -> list[tuple[int, int]]:
    """The grid cells of every module except the core and touch sensors, one per module
    (modules sharing a cell appear twice, as in Revolve)."""
    robot.update_substrate()
    return [
        m.substrate_coordinates or (0, 0)
        for m in robot.body.walk()
        if not isinstance(m, CoreModule | TouchSensorModule)
    ]


def _symmetry(cells: list[tuple[int, int]]) -> float:
    """max over the two grid axes of: cells off the axis whose mirror cell is occupied, over
    all cells off the axis."""
    occupied = set(cells)
    best = 0.0
    for axis in (0, 1):
        off = [c for c in cells if c[axis] != 0]
        mirrored = sum(
            1 for c in off if ((-c[0], c[1]) if axis == 0 else (c[0], -c[1])) in occupied
        )
        if mirrored:
            best = max(best, mirrored / len(off))
    return best


def measure_body(robot: RevolveBot) -> MorphologicalMeasurements:
    """All of Revolve's morphological measures of ``robot``'s body."""
    modules = list(robot.body.walk())
    hinge_count = sum(isinstance(m, ActiveHingeModule) for m in modules)
    brick_count = sum(_is_brick(m) for m in modules)
    brick_sensor_count = sum(isinstance(m, BrickSensorModule) for m in modules)
    touch_sensor_count = sum(isinstance(m, TouchSensorModule) for m in modules)
    size = brick_count + hinge_count + 1

    branching_modules_count = sum(
        (_is_brick(m) and _children(m, skip_brick_sensors=True) == 3)
        or (isinstance(m, CoreModule) and _children(m, skip_brick_sensors=True) == 4)
        for m in modules
    )
    branching = (
        0.0
        if branching_modules_count == 0 or size < 5
        else branching_modules_count / math.floor((size - 2) / 3)
    )

    limb_parts = [m for m in modules if not isinstance(m, CoreModule | TouchSensorModule)]
    extremities = sum(_children(m, skip_brick_sensors=False) == 0 for m in limb_parts)
    extensiveness = sum(_children(m, skip_brick_sensors=False) == 1 for m in limb_parts)
    limit_limbs = size - 1 if size < 6 else 2 * ((size - 6) // 3) + (size - 6) % 3 + 4
    limbs = extremities / limit_limbs if extremities and limit_limbs else 0.0
    length_of_limbs = extensiveness / (size - 2) if size >= 3 else 0.0

    active_hinges_count = sum(
        isinstance(m, ActiveHingeModule) and m.has_children() for m in modules
    )
    joints = active_hinges_count / (size - 2) if active_hinges_count and size >= 3 else 0.0

    cells = body_grid(robot)
    xs = [0] + [c[0] for c in cells]  # front–back
    ys = [0] + [c[1] for c in cells]  # left–right
    width = max(ys) - min(ys) + 1
    height = max(xs) - min(xs) + 1

    free_slots = 0
    for m in modules:
        if isinstance(m, CoreModule):
            free_slots += 4 - _children(m, skip_brick_sensors=False)
        elif _is_brick(m):
            free_slots += 3 - _children(m, skip_brick_sensors=False)
    sensors = touch_sensor_count / free_slots if free_slots else 0.0

    return MorphologicalMeasurements(
        branching=branching,
        branching_modules_count=branching_modules_count,
        limbs=limbs,
        extremities=extremities,
        length_of_limbs=length_of_limbs,
        extensiveness=extensiveness,
        coverage=size / (width * height),
        joints=joints,
        hinge_count=hinge_count,
        active_hinges_count=active_hinges_count,
        brick_count=brick_count,
        touch_sensor_count=touch_sensor_count,
        brick_sensor_count=brick_sensor_count,
        proportion=min(width, height) / max(width, height),
        width=width,
        height=height,
        absolute_size=size,
        sensors=sensors,
        symmetry=_symmetry(cells),
    )


# --- brain --------------------------------------------------------------------------------------
_BRAIN_KEYS = tuple(f.name for f in fields(BrainMeasurements))


def _sigmoid(value: float) -> float:
    return 1.0 / (1.0 + math.exp(-value))


def _scaled_median(values: list[float], max_param: float) -> float:
    median = float(np.median(values))
    return 0.0 if median == 0 or max_param == 0 else median / max_param


def measure_brain(robot: RevolveBot, max_param: float = MAX_PARAM) -> BrainMeasurements:
    """Revolve's brain measures of a neural-network brain (``max_param`` is the range of the
    oscillator parameters): all 0 for a body without an active hinge; for another kind of
    brain (or none) on a body with one, a `BrainMeasurements` whose values are None.

    The parameter sets are the entries of the brain's ``params`` (a missing period, phase
    offset or amplitude takes the neuron default); the oscillators and inputs are the
    brain's neurons, with the neurons Revolve's oldest format implies from its ``params``.
    """
    if not any(isinstance(m, ActiveHingeModule) and m.has_children() for m in robot.body.walk()):
        return BrainMeasurements(**dict.fromkeys(_BRAIN_KEYS, 0.0))
    brain = robot.brain
    if not isinstance(brain, BrainNN):
        return BrainMeasurements()
    neurons = brain.resolved_neurons(robot)
    oscillators = [n["id"] for n in neurons.values() if n["type"] == "Oscillator"]
    connections = brain.connections
    out = BrainMeasurements(**dict.fromkeys(_BRAIN_KEYS, 0.0))

    sets = [{**NEURON_PARAMETERS, **values} for values in brain.params.values()]
    periods = [float(s["period"]) for s in sets]
    phases = [float(s["phase_offset"]) for s in sets]
    amplitudes = [float(s["amplitude"]) for s in sets]
    if sets:
        out.avg_period = _scaled_median(periods, max_param)
        out.dev_period = _sigmoid(float(np.std(periods)))
        out.avg_phase_offset = _scaled_median(phases, max_param)
        out.dev_phase_offset = _sigmoid(float(np.std(phases)))
        out.avg_amplitude = _scaled_median(amplitudes, max_param)
        out.dev_amplitude = _sigmoid(float(np.std(amplitudes)))
        intra = [float(np.std(triple)) for triple in zip(periods, phases, amplitudes, strict=True)]
        out.avg_intra_dev_params = _sigmoid(float(np.median(intra)))
    spreads = [float(np.std(values)) if values else 0.0 for values in (periods, phases, amplitudes)]
    out.avg_inter_dev_params = _sigmoid(sum(spreads) / 3)

    # Revolve skips input neurons whose key looks like ``node3-2``/``node-core1``: the
    # duplicated inputs of its L-system phenotypes and the core's IMU inputs.
    reach = []
    for key, neuron in neurons.items():
        if neuron["type"] != "Input" or fnmatch.fnmatchcase(key, "node*-*"):
            continue
        outgoing = sum(1 for c in connections if c["src"] == neuron["id"])
        reach.append(outgoing / len(oscillators) if outgoing and oscillators else 0.0)
    out.sensors_reach = float(np.median(reach)) if reach else 0.0

    recurrent = sum(1 for c in connections if c["src"] == c["dst"])
    out.recurrence = recurrent / len(oscillators) if recurrent and oscillators else 0.0

    balance = []
    for osc in oscillators:
        incoming = [c["weight"] for c in connections if c["dst"] == osc and c["src"] != osc]
        inhibitory = sum(-w for w in incoming if w < 0)
        excitatory = sum(w for w in incoming if w > 0)
        low, high = min(inhibitory, excitatory), max(inhibitory, excitatory)
        balance.append(low / high if low and high else 0.0)
    out.synaptic_reception = float(np.median(balance)) if balance else 0.0
    return out
