"""Development of a CPPNWIN genotype: Revolve2 1.2.4's V1 body and CPG brain rules, and
their mapping onto Revolve's module tree and ``cpg`` brain.

Revolve2's body (``develop`` of the V1 body genotype). The core sits on a 3-D grid; a
breadth-first queue grows modules outward. For each module taken from the queue, its
attachment points are tried in Revolve2's order (core: front, back, left, right; brick:
front, left, right; active hinge: its one attachment) while fewer than ``max_parts``
modules exist. A point's cell is the module's position plus the point's direction; if the
cell is taken nothing grows there, otherwise the cell is marked taken (also when nothing
grows) and the body CPPN is queried with ``[1.0, x, y, z, chain_length]`` (the cell on the
develop grid, where the core is at ``(max_parts + 1,) * 3`` and faces −y with +z up; the
chain length is the tree distance from the core). The smallest of outputs 0–2 picks
nothing, a brick or an active hinge; the smallest of outputs 3–4 a rotation of 0 or 90°
about the attachment direction (Python's ``list.index(min(...))``: the first on a tie).
Directions: left is +90° about the module's up axis, right −90° (270°), back 180°; a 90°
rotation turns the child's up axis about its forward axis, so the side points of a rotated
brick point up and down and a body can leave the ground plane.

Revolve2's grid position (``Body.grid_position``, the brain's input): the module's cell
in the core's frame, core at the origin, core front +x, left +y, up +z.

Mapping onto Revolve's modules (`pyrevolve.revolve_bot.modules`). Core → ``CoreModule``,
brick → ``BrickModule``, active hinge → ``ActiveHingeModule``; module ``i`` (development
order, the core 0) gets id ``m{i}``. Slots: Revolve's modules face +y (core and brick) or
+x (hinge) with +z up, slot 1 straight on, slot 3 on the −x side of a core or brick (90°
counter-clockwise seen from above, Revolve2's *left*), slot 2 on the +x side (Revolve2's
*right*), slot 0 the core's back; so Revolve2 core front/right/back/left → slots 1/2/0/3,
brick front/right/left → 1/2/3, the hinge's attachment → 1. Rotation: Revolve's
``orientation`` turns a child's up axis about its outward attachment direction by the same
sense as Revolve2's rotation, so rotation 90° → ``orientation`` 90 (0 → 0). The hinge joint
axis is the module's y axis in both, horizontal at rotation 0. With these, every module's
forward and up direction equals Revolve2's (in the core frame, Revolve2's x, y, z axes are
Revolve's y, −x, z). Module sizes, masses and joint limits stay Revolve's (Revolve2's V1 parts are
larger and its hinges turn ±60° instead of ±45°), so the body has Revolve2's tree and
directions, not its exact dimensions. Colours are Revolve2's (core red, brick blue, hinge
white).

Revolve2's CPG brain (``BrainCpgNetworkNeighbor``). One oscillator per active hinge, in the
order of ``Body.find_modules_of_type`` (depth first from the core, children in attachment
order). Two hinges are coupled when ``Module.neighbours(within_range=2)`` of one contains the
other; in Revolve2 1.2.4 that function reads the start module's children at the second step
instead of the visited module's, so a hinge's neighbours are its children, its parent and
its grandparent: the coupled pairs are (hinge, parent hinge) and (hinge, grandparent hinge),
never siblings. The internal weight of hinge ``h`` is the brain CPPN's output for ``[1.0,
p_h, p_h]``, the weight of a pair (lower CPG index ``i``, higher ``j``) for ``[1.0, p_i,
p_j]`` (grid positions as floats), each in [−1, 1] (signed sine). Revolve2 integrates
``x' = W x`` with state ``[x_0..x_{n-1}, y_0..y_{n-1}]``, ``W[i][n+i] = w_i``, ``W[n+i][i]
= −w_i``, ``W[i][j] = w_ij``, ``W[j][i] = −w_ij``, all states starting at ±√½ (x positive),
and drives hinge ``i`` to ``x_i`` times its range.

Mapping onto Revolve's DifferentialCPG (`pyrevolve.revolve_bot.brain.cpg`, weights one per
hinge in `cpg_topology` order, then one per coupled pair). Its oscillator ``(A, B)`` with
``A' = −w B``, ``B' = w A`` and output from ``A`` is Revolve2's ``(x, y)`` with ``w =
−w_Revolve2``; a coupling of ``A_a`` (the lower of the pair in Revolve's order) and ``A_b``,
``A_a' = −w A_b``, ``A_b' = w A_a``, is Revolve2's with ``w = −w_ij`` when ``a`` is also
the lower in Revolve2's order and ``w = +w_ij`` otherwise. Revolve's weights in [0, 1]
map to ``[−range_ub, range_ub]``; with ``range_ub = 1`` a weight is ``(w + 1) / 2``, and
``init_neuron_state`` is set to √½, so each of these terms is Revolve2's exactly. The
coupling *topology*, though, is Revolve's: hinges two cells apart on its 2-D substrate
(Manhattan distance 2). A grandparent pair is always two cells apart, so those couplings are
kept; a parent–child hinge pair is adjacent (distance 1) and Revolve's CPG cannot couple
it, so that Revolve2 coupling is dropped (`CpgMapping.dropped`); a pair Revolve couples but
Revolve2 does not gets weight 0.5 (coupling 0), as Revolve2 has it. Not mapped: Revolve2
clips the state to [−1, 1] after each RK4 step and outputs ``x`` linearly, Revolve's
controller outputs ``signal_factor · tanh(A)`` onto the joint range (the controller keeps
the direct-tree genotype's spider parameters).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import multineat

from ...revolve_bot.brain import BrainCPG
from ...revolve_bot.cpg_topology import cpg_topology
from ...revolve_bot.modules import ActiveHingeModule, BrickModule, CoreModule, RevolveModule
from ...revolve_bot.revolve_bot import RevolveBot
from ..direct_tree.direct_tree_genotype import SPIDER_CPG_CONTROLLER

__all__ = [
    "BRICK",
    "CORE",
    "CPG_CONTROLLER",
    "HINGE",
    "CpgMapping",
    "Revolve2Cpg",
    "Revolve2Module",
    "develop_revolve2_body",
    "develop_revolve2_cpg",
    "map_cpg",
    "module_id",
    "to_revolve_body",
]

CORE, BRICK, HINGE = "core", "brick", "active_hinge"
Vec = tuple[int, int, int]
Matrix = tuple[Vec, Vec, Vec]  # columns: the images of x, y and z

# Revolve2's attachment points in the order develop tries them: (index, quarter turns
# about the module's up axis)
ATTACHMENTS: dict[str, tuple[tuple[int, int], ...]] = {
    CORE: ((0, 0), (2, 2), (3, 1), (1, 3)),  # front, back, left, right
    BRICK: ((0, 0), (2, 1), (1, 3)),  # front, left, right
    HINGE: ((0, 0),),
}
# Revolve2 attachment index -> Revolve slot
REVOLVE_SLOT: dict[str, dict[int, int]] = {
    CORE: {0: 1, 1: 2, 2: 0, 3: 3},
    BRICK: {0: 1, 1: 2, 2: 3},
    HINGE: {0: 1},
}
_CLASSES: dict[str, type[RevolveModule]] = {
    CORE: CoreModule,
    BRICK: BrickModule,
    HINGE: ActiveHingeModule,
}
COLORS: dict[str, tuple[float, float, float]] = {
    CORE: (1.0, 50 / 255, 50 / 255),
    BRICK: (50 / 255, 50 / 255, 1.0),
    HINGE: (1.0, 1.0, 1.0),
}
# Revolve's CPG controller: the direct-tree genotype's, with Revolve2's initial state
CPG_CONTROLLER = {**SPIDER_CPG_CONTROLLER, "range_ub": 1.0, "init_neuron_state": math.sqrt(0.5)}
_IDENTITY: Matrix = ((1, 0, 0), (0, 1, 0), (0, 0, 1))
# the develop grid's frame: the core's front (+x) is −y there, its left (+y) is +x
_DEVELOP_FRAME: Matrix = ((0, -1, 0), (1, 0, 0), (0, 0, 1))


def _apply(m: Matrix, v: Vec) -> Vec:
    return (
        m[0][0] * v[0] + m[1][0] * v[1] + m[2][0] * v[2],
        m[0][1] * v[0] + m[1][1] * v[1] + m[2][1] * v[2],
        m[0][2] * v[0] + m[1][2] * v[1] + m[2][2] * v[2],
    )


def _compose(a: Matrix, b: Matrix) -> Matrix:
    """a·b."""
    return (_apply(a, b[0]), _apply(a, b[1]), _apply(a, b[2]))


def _about_z(quarters: int) -> Matrix:
    c, s = ((1, 0), (0, 1), (-1, 0), (0, -1))[quarters % 4]
    return ((c, s, 0), (-s, c, 0), (0, 0, 1))


def _about_x(quarters: int) -> Matrix:
    c, s = ((1, 0), (0, 1), (-1, 0), (0, -1))[quarters % 4]
    return ((1, 0, 0), (0, c, s), (0, -s, c))


def _add(a: Vec, b: Vec) -> Vec:
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


@dataclass(frozen=True)
class Revolve2Module:
    """A module of the body as Revolve2 develops it.

    ``attachment``: Revolve2's attachment index on the parent (core: 0 front, 1 right,
    2 back, 3 left; brick: 0 front, 1 right, 2 left; hinge: 0); ``rotation``: quarter
    turns about the attachment direction (0 or 1); ``grid_position``, ``forward`` and
    ``up``: in the core's frame (front +x, left +y, up +z), core at the origin.
    """

    index: int
    type: str
    parent: int | None
    attachment: int | None
    rotation: int
    grid_position: Vec
    forward: Vec
    up: Vec
    chain_length: int
    frame: Matrix = field(repr=False, compare=False)


def module_id(index: int) -> str:
    return f"m{index}"


def _query_body(
    net: multineat.NeuralNetwork, cell: Vec, chain_length: int
) -> tuple[str | None, int]:
    net.Input([1.0, float(cell[0]), float(cell[1]), float(cell[2]), float(chain_length)])
    net.ActivateAllLayers()
    outputs = list(net.Output())
    kinds = outputs[:3]
    kind = (None, BRICK, HINGE)[kinds.index(min(kinds))]
    rotations = outputs[3:5]
    return kind, rotations.index(min(rotations))


def develop_revolve2_body(genome: multineat.Genome, max_parts: int) -> list[Revolve2Module]:
    """The modules Revolve2's V1 develop grows from the body CPPN, in development order."""
    net = multineat.NeuralNetwork()
    genome.BuildPhenotype(net)
    origin: Vec = (max_parts + 1, max_parts + 1, max_parts + 1)
    core = Revolve2Module(0, CORE, None, None, 0, (0, 0, 0), (1, 0, 0), (0, 0, 1), 0, _IDENTITY)
    modules = [core]
    taken = {(0, 0, 0)}
    queue = [core]
    head = 0
    while head < len(queue):
        module = queue[head]
        head += 1
        for attachment, quarters in ATTACHMENTS[module.type]:
            if len(modules) >= max_parts:
                continue
            turned = _compose(module.frame, _about_z(quarters))
            forward = turned[0]
            position = _add(module.grid_position, forward)
            if position in taken:
                continue
            taken.add(position)
            cell = _add(origin, _apply(_DEVELOP_FRAME, position))
            kind, rotation = _query_body(net, cell, module.chain_length + 1)
            if kind is None:
                continue
            frame = _compose(turned, _about_x(rotation))
            child = Revolve2Module(
                index=len(modules),
                type=kind,
                parent=module.index,
                attachment=attachment,
                rotation=rotation,
                grid_position=position,
                forward=frame[0],
                up=frame[2],
                chain_length=module.chain_length + 1,
                frame=frame,
            )
            modules.append(child)
            queue.append(child)
    return modules


def to_revolve_body(modules: Sequence[Revolve2Module]) -> CoreModule:
    """Revolve's module tree for a Revolve2 body (see the module docstring)."""
    built: list[RevolveModule] = []
    for m in modules:
        built.append(
            _CLASSES[m.type](
                id=module_id(m.index), orientation=90.0 * m.rotation, rgb=COLORS[m.type]
            )
        )
        if m.parent is not None:
            parent = modules[m.parent]
            assert m.attachment is not None
            built[m.parent].children[REVOLVE_SLOT[parent.type][m.attachment]] = built[-1]
    core = built[0]
    assert isinstance(core, CoreModule)
    return core


@dataclass(frozen=True)
class Revolve2Cpg:
    """Revolve2's CPG for a body: ``hinges`` (module indices, Revolve2's CPG order), their
    internal weights and the coupled pairs ``(i, j)`` (CPG indices, ``i < j``) with their
    weights, each in [−1, 1]."""

    hinges: tuple[int, ...]
    internal_weights: tuple[float, ...]
    connections: dict[tuple[int, int], float]


def revolve2_hinge_order(modules: Sequence[Revolve2Module]) -> list[int]:
    """Hinge module indices depth first from the core, children in attachment order."""
    children: dict[int, list[int]] = {m.index: [] for m in modules}
    for m in modules[1:]:
        assert m.parent is not None
        children[m.parent].append(m.index)  # development order is attachment order
    order: list[int] = []
    stack = [0]
    while stack:
        index = stack.pop()
        if modules[index].type == HINGE:
            order.append(index)
        stack.extend(reversed(children[index]))
    return order


def develop_revolve2_cpg(
    modules: Sequence[Revolve2Module], genome: multineat.Genome
) -> Revolve2Cpg:
    """Revolve2's CPG weights from the brain CPPN (see the module docstring)."""
    hinges = revolve2_hinge_order(modules)
    position = {h: i for i, h in enumerate(hinges)}
    pairs: set[tuple[int, int]] = set()
    for h in hinges:
        parent = modules[h].parent
        relatives = []
        if parent is not None:
            relatives.append(parent)
            grandparent = modules[parent].parent
            if grandparent is not None:
                relatives.append(grandparent)
        for r in relatives:
            if modules[r].type == HINGE:
                a, b = position[h], position[r]
                pairs.add((min(a, b), max(a, b)))
    net = multineat.NeuralNetwork()
    genome.BuildPhenotype(net)

    def query(a: Vec, b: Vec) -> float:
        net.Input([1.0, *(float(v) for v in a), *(float(v) for v in b)])
        net.ActivateAllLayers()
        return float(net.Output()[0])

    internal = tuple(query(modules[h].grid_position, modules[h].grid_position) for h in hinges)
    connections = {
        (i, j): query(modules[hinges[i]].grid_position, modules[hinges[j]].grid_position)
        for i, j in sorted(pairs)
    }
    return Revolve2Cpg(tuple(hinges), internal, connections)


@dataclass(frozen=True)
class CpgMapping:
    """Revolve's CPG weights for a Revolve2 CPG: ``weights`` in `cpg_topology` order;
    ``dropped``: Revolve2's coupled pairs (module ids) that Revolve's topology lacks."""

    weights: list[float]
    dropped: list[tuple[str, str]]


def _unit(w: float) -> float:
    """A weight w in [−1, 1] as Revolve's [0, 1] value with range_ub 1."""
    return min(1.0, max(0.0, (w + 1.0) / 2.0))


def map_cpg(robot: RevolveBot, cpg: Revolve2Cpg) -> CpgMapping:
    """Revolve's weights for ``robot`` (a body from `to_revolve_body`)."""
    hinges, pairs = cpg_topology(robot)
    r2_position = {module_id(h): i for i, h in enumerate(cpg.hinges)}
    weights = [_unit(-cpg.internal_weights[r2_position[h.id]]) for h in hinges]
    used: set[tuple[int, int]] = set()
    for a, b in pairs:
        i, j = r2_position[hinges[a].id], r2_position[hinges[b].id]
        key = (min(i, j), max(i, j))
        w = cpg.connections.get(key)
        if w is None:
            weights.append(0.5)
            continue
        used.add(key)
        weights.append(_unit(-w if i < j else w))
    dropped = [
        (module_id(cpg.hinges[i]), module_id(cpg.hinges[j]))
        for i, j in sorted(cpg.connections)
        if (i, j) not in used
    ]
    return CpgMapping(weights, dropped)


def develop_robot(
    name: str, body_genome: multineat.Genome, brain_genome: multineat.Genome, max_parts: int
) -> tuple[RevolveBot, list[Revolve2Module], Revolve2Cpg, CpgMapping]:
    """The robot and the Revolve2 development it comes from."""
    modules = develop_revolve2_body(body_genome, max_parts)
    robot = RevolveBot(name)
    robot._body = to_revolve_body(modules)
    cpg = develop_revolve2_cpg(modules, brain_genome)
    mapping = map_cpg(robot, cpg)
    robot._brain = BrainCPG(
        controller=dict(CPG_CONTROLLER), weights=mapping.weights, learner={"type": "none"}
    )
    return robot, modules, cpg, mapping
