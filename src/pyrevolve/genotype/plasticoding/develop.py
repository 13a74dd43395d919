"""Late development: read a rewritten plasticoding string turtle-style into a robot.

Body: a mounting command (addf/addl/addr) sets the pending slot (front = NORTH = slot 1,
left = WEST = slot 3, right = EAST = slot 2, Revolve's ``Orientation`` values); it stays set
until the next mounting command. A module symbol attaches a new module there on the current
reference (a hinge only takes front; a sensor is never a reference), unless the slot is
taken, ``max_structural_modules`` modules exist, or the module's substrate cell is occupied
(Revolve's ``check_intersection``). The new module becomes the reference (the old one is
pushed); moveb pops, movef/movel/mover step onto an existing non-sensor child.

The grid treats the core as one cell although it is wider than a brick, so a few bodies that
pass the grid test still intersect; those are found by `analyze` and the later-placed module
of each intersecting pair is removed with its subtree, so the result never self-intersects.

Brain (a `BrainNN`): each joint adds an Oscillator output neuron ``node{n}`` (period, phase
offset, amplitude from its symbol); each touch sensor adds an Input neuron
``{parent_id}-sensor{slot}`` connected to every oscillator made so far with the sensor's
weight, and each new oscillator gets a connection from every sensor made so far with the
joint's weight. The brain references are a *source* neuron and a *target* oscillator (both
the newest oscillator after it is made). brainmoveFTS [a, b]: target = the a-th newest
oscillator, source = the b-th newest sensor (if any); brainmoveTTS [a, b]: source = the a-th
newest oscillator, target = the b-th newest (offsets clamp to the oldest). brainedge [w]: edge
source → target; brainloop [w]: edge target → target; brainperturb [d]: the last edge's weight
+ d, clamped to [weight_min, weight_max]; brainampperturb/brainperperturb/brainoffperturb
[d]: the target oscillator's amplitude/period/phase + d, clamped to the oscillator limits.
The core always has the 6 IMU input neurons ``node-core1..6``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ...revolve_bot.analyzer import analyze, module_of_part
from ...revolve_bot.brain import BrainNN
from ...revolve_bot.modules import (
    SLOT_LETTERS,
    ActiveHingeModule,
    BrickModule,
    CoreModule,
    RevolveModule,
    TouchSensorModule,
)
from ...revolve_bot.revolve_bot import RevolveBot
from .alphabet import Alphabet, Symbol
from .config import PlasticodingConfig

__all__ = ["COLORS", "develop_string"]

A = Alphabet
COLORS: dict[Alphabet, tuple[float, float, float]] = {
    A.CORE_COMPONENT: (1.0, 1.0, 0.0),
    A.BLOCK: (0.0, 0.0, 1.0),
    A.JOINT_HORIZONTAL: (1.0, 0.08, 0.58),
    A.JOINT_VERTICAL: (0.7, 0.0, 0.0),
    A.SENSOR: (0.7, 0.7, 0.7),
}
_CLASSES: dict[Alphabet, type[RevolveModule]] = {
    A.BLOCK: BrickModule,
    A.JOINT_HORIZONTAL: ActiveHingeModule,
    A.JOINT_VERTICAL: ActiveHingeModule,
    A.SENSOR: TouchSensorModule,
}
MOUNT_SLOTS = {A.ADD_FRONT: 1, A.ADD_LEFT: 3, A.ADD_RIGHT: 2}
MOVE_SLOTS = {A.MOVE_FRONT: 1, A.MOVE_LEFT: 3, A.MOVE_RIGHT: 2}
# as RevolveBot.update_substrate: slot -> turn (N 0, W 1, S 2, E 3), direction -> cell step
_SLOT_DIRECTION = {1: 0, 3: 1, 0: 2, 2: 3}
_MOVES = {0: (1, 0), 1: (0, -1), 2: (-1, 0), 3: (0, 1)}
IMU_NEURONS = tuple(f"node-core{i}" for i in range(1, 7))


@dataclass
class _Placed:
    module: RevolveModule
    letter: Alphabet
    cell: tuple[int, int]
    heading: int
    parent: str | None = None
    slot: int = 0


@dataclass
class _Brain:
    oscillators: list[str] = field(default_factory=list)
    sensors: list[str] = field(default_factory=list)
    neurons: dict[str, dict[str, str]] = field(default_factory=dict)
    params: dict[str, dict[str, float]] = field(default_factory=dict)
    weights: dict[tuple[str, str], float] = field(default_factory=dict)
    source: str | None = None
    target: str | None = None
    last_edge: tuple[str, str] | None = None


class _Turtle:
    def __init__(self, conf: PlasticodingConfig):
        self.conf = conf
        core = CoreModule("module0", rgb=COLORS[A.CORE_COMPONENT])
        self.core = core
        self.placed: dict[str, _Placed] = {core.id: _Placed(core, A.CORE_COMPONENT, (0, 0), 0)}
        self.cells: dict[tuple[int, int], str] = {(0, 0): core.id}
        self.reference: str = core.id
        self.stack: list[str] = []
        self.slot: int | None = None
        self.brain = _Brain()

    # --- body ----------------------------------------------------------------------------
    def read(self, symbol: Symbol) -> None:
        name, params = symbol
        if name in MOUNT_SLOTS:
            self.slot = MOUNT_SLOTS[name]
        elif name is A.MOVE_BACK:
            if self.stack:
                self.reference = self.stack.pop()
        elif name in MOVE_SLOTS:
            self.move(MOVE_SLOTS[name])
        elif name.is_module:
            if name is not A.CORE_COMPONENT:
                self.mount(name, params)
        elif name in (A.MOVE_REF_S, A.MOVE_REF_O):
            self.move_brain(name, params)
        else:
            self.change_brain(name, params)

    def move(self, slot: int) -> None:
        ref = self.placed[self.reference].module
        if isinstance(ref, ActiveHingeModule) and slot != 1:
            return
        child = ref.children.get(slot)
        if child is not None and not isinstance(child, TouchSensorModule):
            self.stack.append(self.reference)
            self.reference = child.id

    def mount(self, letter: Alphabet, params: tuple[float | int, ...]) -> None:
        ref = self.placed[self.reference]
        slot = self.slot
        if (
            slot is None
            or slot in ref.module.children
            or len(self.placed) >= self.conf.max_structural_modules
        ):
            return
        if isinstance(ref.module, ActiveHingeModule) and slot != 1:
            return
        heading = (ref.heading + _SLOT_DIRECTION[slot]) % 4
        step = _MOVES[heading]
        cell = (ref.cell[0] + step[0], ref.cell[1] + step[1])
        if cell in self.cells:
            return
        if letter is A.JOINT_VERTICAL:
            orientation = 0.0 if ref.letter is A.JOINT_VERTICAL else 90.0
        elif ref.letter is A.JOINT_VERTICAL:
            orientation = 270.0
        else:
            orientation = 0.0
        module = _CLASSES[letter](
            f"module{len(self.placed)}", orientation=orientation, rgb=COLORS[letter]
        )
        ref.module.children[slot] = module
        self.placed[module.id] = _Placed(module, letter, cell, heading, ref.module.id, slot)
        self.cells[cell] = module.id
        if letter.is_joint:
            self.add_oscillator(module.id, params)
        elif letter is A.SENSOR:
            self.add_sensor(module.id, ref.module.id, slot, float(params[0]))
        if letter is not A.SENSOR:
            self.stack.append(self.reference)
            self.reference = module.id

    # --- brain ---------------------------------------------------------------------------
    def add_oscillator(self, part: str, params: tuple[float | int, ...]) -> None:
        b = self.brain
        node = f"node{len(b.oscillators) + 1}"
        b.neurons[node] = {"id": node, "layer": "output", "part_id": part, "type": "Oscillator"}
        b.params[node] = {
            "period": float(params[1]),
            "phase_offset": float(params[2]),
            "amplitude": float(params[3]),
        }
        for sensor in b.sensors:
            b.weights[(sensor, node)] = float(params[0])
        b.oscillators.append(node)
        b.source = b.target = node

    def add_sensor(self, part: str, parent: str, slot: int, weight: float) -> None:
        b = self.brain
        node = f"{parent}-sensor{slot}"
        b.neurons[node] = {"id": node, "layer": "input", "part_id": part, "type": "Input"}
        for oscillator in b.oscillators:
            b.weights[(node, oscillator)] = weight
        b.sensors.append(node)

    def move_brain(self, name: Alphabet, params: tuple[float | int, ...]) -> None:
        b = self.brain
        if not b.oscillators:
            return

        def pick(nodes: list[str], offset: float | int) -> str:
            return nodes[-1 - min(int(abs(offset)), len(nodes) - 1)]

        if name is A.MOVE_REF_S:
            b.target = pick(b.oscillators, params[0])
            if b.sensors:
                b.source = pick(b.sensors, params[1])
        else:
            b.source = pick(b.oscillators, params[0])
            b.target = pick(b.oscillators, params[1])

    def change_brain(self, name: Alphabet, params: tuple[float | int, ...]) -> None:
        b, conf = self.brain, self.conf
        if b.target is None:
            return
        value = float(params[0])
        if name in (A.ADD_EDGE, A.LOOP):
            assert b.source is not None
            edge = (b.source, b.target) if name is A.ADD_EDGE else (b.target, b.target)
            b.weights[edge] = value
            b.last_edge = edge
        elif name is A.MUTATE_EDGE:
            if b.last_edge is not None and b.last_edge in b.weights:
                w = b.weights[b.last_edge] + value
                b.weights[b.last_edge] = min(conf.weight_max, max(conf.weight_min, w))
        else:
            key = {A.MUTATE_AMP: "amplitude", A.MUTATE_PER: "period", A.MUTATE_OFF: "phase_offset"}
            entry = b.params[b.target]
            v = entry[key[name]] + value
            entry[key[name]] = min(conf.oscillator_param_max, max(conf.oscillator_param_min, v))

    # --- result --------------------------------------------------------------------------
    def remove_intersections(self, robot: RevolveBot) -> None:
        analysis = analyze(robot)
        if not analysis.intersections:
            return
        chains: dict[str, str] = {}
        for module_id, placed in self.placed.items():
            chain, current = "", placed
            while current.parent is not None:
                chain = SLOT_LETTERS[current.slot] + chain
                current = self.placed[current.parent]
            chains[chain] = module_id
        for a, b in analysis.pairs:
            ids = (chains[module_of_part(a)], chains[module_of_part(b)])
            later = max(ids, key=lambda i: int(i.removeprefix("module")))
            placed = self.placed[later]
            if placed.parent is not None:
                self.placed[placed.parent].module.children.pop(placed.slot, None)

    def robot(self, robot_id: str) -> RevolveBot:
        robot = RevolveBot(robot_id)
        robot._body = self.core
        self.remove_intersections(robot)
        present = {m.id for m in self.core.walk()}
        b = self.brain
        neurons = {
            f"node-core{i}": {
                "id": f"node-core{i}",
                "layer": "input",
                "part_id": self.core.id,
                "type": "Input",
            }
            for i in range(1, 7)
        }
        neurons.update({k: v for k, v in b.neurons.items() if v["part_id"] in present})
        connections = [
            {"src": s, "dst": d, "weight": w}
            for (s, d), w in b.weights.items()
            if s in neurons and d in neurons
        ]
        params = {k: v for k, v in b.params.items() if k in neurons}
        robot._brain = BrainNN(neurons, connections, params)
        robot.update_substrate()
        return robot


def develop_string(string: list[Symbol], conf: PlasticodingConfig, robot_id: str) -> RevolveBot:
    """The robot a rewritten string describes (see the module docstring)."""
    turtle = _Turtle(conf)
    for symbol in string:
        turtle.read(symbol)
    return turtle.robot(robot_id)
