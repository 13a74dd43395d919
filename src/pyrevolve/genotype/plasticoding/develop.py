"""Late development: read a rewritten plasticoding string, turtle-style, into a robot, by
Revolve's rules (``Plasticoding.late_development`` at 71d7dc12).

Body. The core has id ``1``; each further module takes the next number (``2``, ``3``, ...)
and a touch sensor is named ``{parent id}s{slot}``. A mounting command (addf/addl/addr)
arms a mount; it stays armed until a module is mounted, which disarms it. A module letter
read while armed mounts a module on the current reference, as long as fewer than
``max_structural_modules`` modules (sensors not counted) exist:

* on the core or a brick the slot is the command's (front 1, right 2, left 3); on a hinge it
  is its front slot 1, whatever the command;
* a taken slot, or a sensor on a hinge, mounts nothing; but a core whose slots 1, 2 and 3
  are taken mounts anything on its back slot 0 while that is free;
* a module other than a sensor needs a free cell of the substrate grid (the core at (0, 0)
  facing north, each child one cell further in its slot's direction); on an occupied cell
  nothing is mounted. Sensors take no cell.

A mounted module other than a sensor becomes the reference (the old one is pushed on a
stack), unless the config has ``move_to_new=False`` (the frontiers2020 tag's default).
moveb pops the stack; movef steps onto the front child; movel/mover step onto the
left/right child of a core or brick and onto the front child of a hinge; never onto a
sensor or a missing child. Orientation: an AJ2 turns 90° unless its parent is an AJ2; any
other module on an AJ2 turns 270°.

Brain (a `BrainNN`). One counter names the neurons ``node1``, ``node2``, ... in the order
their modules are mounted: each hinge an Oscillator output (period, phase offset, amplitude
from its symbol), each touch sensor an Input; the symbol's first parameter is the neuron's
weight. Until both kinds exist, new neurons are stacked. The first neuron of the other kind
connects with every stacked one: the newest stacked neuron with the new neuron's weight, the
others with their own; then each stack holds one neuron, the *current* sensor and
oscillator, and every new neuron connects to the current one of the other kind (with its
own weight) and becomes the current one of its kind. With both current:

* brainedge [w]: a connection sensor → oscillator (unless it exists); brainloop [w]:
  oscillator → itself (unless it exists); brainperturb [d]: the sensor → oscillator
  connection's weight + d, clamped to [weight_param_min, weight_param_max];
* brainmoveFTS [a, b]: the current sensor becomes the b-th sensor of the a-th oscillator
  the current sensor feeds; brainmoveTTS [a, b]: the current oscillator becomes the b-th
  oscillator fed by the a-th sensor feeding the current oscillator. Lists are in connection
  order; a position past the end means the last, 0 means the last too (Python's index -1).

brainampperturb/brainperperturb/brainoffperturb [d] need only a current oscillator: its
amplitude/period/phase offset + d, clamped to the oscillator range. The core's six IMU
inputs ``node-core1..6`` come last.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ...revolve_bot.brain import BrainNN
from ...revolve_bot.modules import (
    ActiveHingeModule,
    BrickModule,
    CoreModule,
    RevolveModule,
    TouchSensorModule,
)
from ...revolve_bot.revolve_bot import RevolveBot
from .alphabet import Alphabet, Param, Symbol
from .config import PlasticodingConfig

__all__ = ["COLORS", "IMU_NEURONS", "develop_string"]

A = Alphabet
COLORS: dict[Alphabet, tuple[float, float, float]] = {
    A.CORE_COMPONENT: (1.0, 1.0, 0.0),
    A.BLOCK: (0.0, 0.0, 1.0),
    A.JOINT_HORIZONTAL: (1.0, 0.08, 0.58),
    A.JOINT_VERTICAL: (0.7, 0.0, 0.0),
    A.SENSOR: (0.7, 0.7, 0.7),
}
IMU_NEURONS = tuple(f"node-core{i}" for i in range(1, 7))
_CLASSES: dict[Alphabet, type[RevolveModule]] = {
    A.BLOCK: BrickModule,
    A.JOINT_HORIZONTAL: ActiveHingeModule,
    A.JOINT_VERTICAL: ActiveHingeModule,
    A.SENSOR: TouchSensorModule,
}
_MOUNT_SLOTS = {A.ADD_FRONT: 1, A.ADD_RIGHT: 2, A.ADD_LEFT: 3}
_SIDE_SLOTS = {A.MOVE_RIGHT: 2, A.MOVE_LEFT: 3}
# slot -> turn relative to the parent (N 0, W 1, S 2, E 3); heading -> grid step
_SLOT_TURN = {1: 0, 3: 1, 0: 2, 2: 3}
_STEPS = {0: (1, 0), 1: (0, -1), 2: (-1, 0), 3: (0, 1)}
_OSCILLATOR_PERTURBS = {
    A.MUTATE_PER: "period",
    A.MUTATE_AMP: "amplitude",
    A.MUTATE_OFF: "phase_offset",
}


@dataclass(eq=False)
class _Neuron:
    id: str
    weight: float
    inputs: list[_Neuron] = field(default_factory=list)  # the sensors feeding it
    outputs: list[_Neuron] = field(default_factory=list)  # the oscillators it feeds


@dataclass
class _Place:
    letter: Alphabet
    cell: tuple[int, int]
    heading: int


def _pick(nodes: list[_Neuron], position: int) -> _Neuron:
    """Revolve's choice of the ``position``-th node (1-based; past the end: the last)."""
    return nodes[len(nodes) - 1 if len(nodes) < position else position - 1]


class _Development:
    def __init__(self, conf: PlasticodingConfig):
        self.conf = conf
        self.core = CoreModule("1", orientation=0.0, rgb=COLORS[A.CORE_COMPONENT])
        self.places: dict[str, _Place] = {self.core.id: _Place(A.CORE_COMPONENT, (0, 0), 0)}
        self.cells: set[tuple[int, int]] = {(0, 0)}
        self.structural = 1  # modules other than sensors, the core included
        self.reference: RevolveModule = self.core
        self.stack: list[RevolveModule] = []
        self.mounting: Alphabet | None = None
        # brain
        self.neurons: dict[str, dict[str, str]] = {}
        self.params: dict[str, dict[str, float]] = {}
        self.connections: list[dict[str, str | float]] = []
        self.edges: dict[tuple[str, str], dict[str, str | float]] = {}
        self.sensors: list[_Neuron] = []  # Revolve's inputs stack
        self.oscillators: list[_Neuron] = []  # Revolve's outputs stack

    def read(self, symbol: Symbol) -> None:
        letter, params = symbol
        if letter is A.CORE_COMPONENT:
            self.reference = self.core
        elif letter in _MOUNT_SLOTS:
            self.mounting = letter
        elif letter.is_module:
            if self.mounting is not None:
                ref = self.reference
                slot = 1 if isinstance(ref, ActiveHingeModule) else _MOUNT_SLOTS[self.mounting]
                if self.structural < self.conf.max_structural_modules:
                    self.mount(letter, slot, params)
        elif letter in A.morphology_moving_commands():
            self.move(letter)
        elif letter in A.controller_moving_commands():
            self.move_brain(letter, params)
        else:
            self.change_brain(letter, params)

    # --- body ----------------------------------------------------------------------------
    def move(self, letter: Alphabet) -> None:
        ref = self.reference
        if letter is A.MOVE_BACK:
            if self.stack:
                self.reference = self.stack.pop()
            return
        hinge = isinstance(ref, ActiveHingeModule)
        slot = 1 if letter is A.MOVE_FRONT or hinge else _SIDE_SLOTS[letter]
        child = ref.children.get(slot)
        # a hinge never carries a sensor, so Revolve's side moves on a hinge need no check
        if child is not None and not isinstance(child, TouchSensorModule):
            self.stack.append(ref)
            self.reference = child

    def mount(self, letter: Alphabet, slot: int, params: tuple[Param, ...]) -> None:
        ref = self.reference
        free = slot not in ref.children
        allowed = free and not (letter is A.SENSOR and isinstance(ref, ActiveHingeModule))
        core_full = isinstance(ref, CoreModule) and all(s in ref.children for s in (1, 2, 3))
        if core_full and 0 not in ref.children:
            slot, allowed = 0, True
        if not allowed:
            return
        parent = self.places[ref.id]
        if letter is A.JOINT_VERTICAL:
            orientation = 0.0 if parent.letter is A.JOINT_VERTICAL else 90.0
        else:
            orientation = 270.0 if parent.letter is A.JOINT_VERTICAL else 0.0
        if letter is A.SENSOR:
            sensor = TouchSensorModule(
                f"{ref.id}s{slot}", orientation=orientation, rgb=COLORS[letter]
            )
            ref.children[slot] = sensor
            self.mounting = None
            self.add_neuron(letter, sensor.id, params)
            return
        heading = (parent.heading + _SLOT_TURN[slot]) % 4
        step = _STEPS[heading]
        cell = (parent.cell[0] + step[0], parent.cell[1] + step[1])
        if cell in self.cells:
            return
        self.structural += 1
        module = _CLASSES[letter](str(self.structural), orientation=orientation, rgb=COLORS[letter])
        self.places[module.id] = _Place(letter, cell, heading)
        self.cells.add(cell)
        ref.children[slot] = module
        self.mounting = None
        if self.conf.move_to_new:
            self.stack.append(ref)
            self.reference = module
        if letter.is_joint:
            self.add_neuron(letter, module.id, params)

    # --- brain ---------------------------------------------------------------------------
    def connect(self, src: _Neuron, dst: _Neuron, weight: float) -> None:
        connection: dict[str, str | float] = {"src": src.id, "dst": dst.id, "weight": weight}
        self.edges[src.id, dst.id] = connection
        self.connections.append(connection)

    def add_neuron(self, letter: Alphabet, part_id: str, params: tuple[Param, ...]) -> None:
        node = _Neuron(f"node{len(self.neurons) + 1}", float(params[0]))
        if letter is A.SENSOR:
            kind, layer = "Input", "input"
            own, other = self.sensors, self.oscillators
        else:
            kind, layer = "Oscillator", "output"
            own, other = self.oscillators, self.sensors
            self.params[node.id] = {
                "period": float(params[1]),
                "phase_offset": float(params[2]),
                "amplitude": float(params[3]),
            }
        if not other:
            own.append(node)
        else:
            own[:] = [node]
            for k, peer in enumerate(other):
                weight = node.weight if k == len(other) - 1 else peer.weight
                if letter is A.SENSOR:
                    peer.inputs.append(node)
                    node.outputs.append(peer)
                    self.connect(node, peer, weight)
                else:
                    peer.outputs.append(node)
                    node.inputs.append(peer)
                    self.connect(peer, node, weight)
            other[:] = [other[-1]]
        self.neurons[node.id] = {"id": node.id, "layer": layer, "part_id": part_id, "type": kind}

    def change_brain(self, letter: Alphabet, params: tuple[Param, ...]) -> None:
        conf, value = self.conf, float(params[0])
        if letter in _OSCILLATOR_PERTURBS:
            if self.oscillators:
                entry = self.params[self.oscillators[-1].id]
                key = _OSCILLATOR_PERTURBS[letter]
                entry[key] = _clamp(
                    entry[key] + value, conf.oscillator_param_min, conf.oscillator_param_max
                )
            return
        if not (self.sensors and self.oscillators):
            return
        sensor, oscillator = self.sensors[-1], self.oscillators[-1]
        if letter is A.MUTATE_EDGE:
            edge = self.edges.get((sensor.id, oscillator.id))
            if edge is not None:
                edge["weight"] = _clamp(
                    float(edge["weight"]) + value, conf.weight_param_min, conf.weight_param_max
                )
        elif letter is A.LOOP:
            if (oscillator.id, oscillator.id) not in self.edges:
                self.connect(oscillator, oscillator, value)
        elif (sensor.id, oscillator.id) not in self.edges:  # brainedge
            self.connect(sensor, oscillator, value)
            sensor.outputs.append(oscillator)
            oscillator.inputs.append(sensor)

    def move_brain(self, letter: Alphabet, params: tuple[Param, ...]) -> None:
        if not (self.sensors and self.oscillators):
            return
        first, second = int(params[0]), int(params[1])
        if letter is A.MOVE_REF_S:
            pivot = _pick(self.sensors[-1].outputs, first)
            self.sensors[-1] = _pick(pivot.inputs, second)
        else:
            pivot = _pick(self.oscillators[-1].inputs, first)
            self.oscillators[-1] = _pick(pivot.outputs, second)

    # --- result --------------------------------------------------------------------------
    def robot(self, robot_id: str) -> RevolveBot:
        neurons = dict(self.neurons)
        for name in IMU_NEURONS:
            neurons[name] = {"id": name, "layer": "input", "part_id": self.core.id, "type": "Input"}
        robot = RevolveBot(robot_id)
        robot._body = self.core
        robot._brain = BrainNN(neurons, self.connections, self.params)
        robot.update_substrate()
        return robot


def _clamp(value: float, low: float, high: float) -> float:
    return low if value < low else high if value > high else value


def develop_string(string: list[Symbol], conf: PlasticodingConfig, robot_id: str) -> RevolveBot:
    """The robot ``robot_id`` that a rewritten string describes (see the module docstring)."""
    development = _Development(conf)
    for symbol in string:
        development.read(symbol)
    return development.robot(robot_id)
