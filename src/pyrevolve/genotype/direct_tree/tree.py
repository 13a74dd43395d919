"""The module tree a direct-tree genotype is made of, and the checks that keep it buildable.

A `TreeNode` is a module type (``Core``, ``FixedBrick`` or ``ActiveHinge``), a node id that
stays with the module through copies and crossover (the CPG weights are keyed by hinge ids), an
orientation in {0, 90, 180, 270} degrees and children by slot (core 0–3, brick 1–3, hinge 1).

A tree is *valid* for a configuration when its size is within [min_parts, max_parts], it has
at least one hinge, no two modules share a substrate grid cell (Revolve's 2-D substrate: the
core at (0, 0) facing north, every child one cell on in its slot's direction) and the body
does not intersect itself at rest (`pyrevolve.revolve_bot.analyzer.analyze`).
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from ...revolve_bot.analyzer import BodyAnalysis, analyze, module_of_part
from ...revolve_bot.modules import (
    SLOT_LETTERS,
    ActiveHingeModule,
    BrickModule,
    CoreModule,
    RevolveModule,
)
from ...revolve_bot.revolve_bot import RevolveBot
from ..genotype import GenotypeError

if TYPE_CHECKING:
    from .direct_tree_config import DirectTreeGenotypeConfig

__all__ = [
    "BRICK",
    "CHILD_SLOTS",
    "COLOURS",
    "CORE",
    "HINGE",
    "ORIENTATIONS",
    "NodeIds",
    "TreeNode",
    "body_robot",
    "chain_ids",
    "check_tree",
    "child_cell",
    "grid_cells",
    "id_token",
    "intersecting_ids",
    "parents_of",
    "structural_problem",
    "subtree_ids",
    "to_body",
]

CORE, BRICK, HINGE = "Core", "FixedBrick", "ActiveHinge"
CHILD_SLOTS: dict[str, tuple[int, ...]] = {CORE: (0, 1, 2, 3), BRICK: (1, 2, 3), HINGE: (1,)}
ORIENTATIONS = (0, 90, 180, 270)
_MODULE_CLASSES: dict[str, type[RevolveModule]] = {
    CORE: CoreModule,
    BRICK: BrickModule,
    HINGE: ActiveHingeModule,
}
COLOURS = {CORE: (1.0, 1.0, 0.0), BRICK: (0.0, 0.0, 1.0), HINGE: (1.0, 0.08, 0.58)}

# Revolve's substrate walk: slot -> turn (NORTH 0, WEST 1, SOUTH 2, EAST 3), moves per heading
_SLOT_TURN = {1: 0, 3: 1, 0: 2, 2: 3}
_MOVES = {0: (1, 0), 1: (0, -1), 2: (-1, 0), 3: (0, 1)}

Cell = tuple[int, int]


@dataclass
class TreeNode:
    """One module of the tree: ``type``, ``id``, ``orientation`` (degrees), ``children``."""

    type: str
    id: str
    orientation: int = 0
    children: dict[int, TreeNode] = field(default_factory=dict)

    def walk(self) -> Iterator[TreeNode]:
        """This node and its descendants, depth first in slot order."""
        yield self
        for slot in sorted(self.children):
            yield from self.children[slot].walk()

    def edges(self) -> Iterator[tuple[TreeNode, int, TreeNode]]:
        """Every (parent, slot, child) below this node, depth first in slot order."""
        for slot in sorted(self.children):
            child = self.children[slot]
            yield self, slot, child
            yield from child.edges()

    def size(self) -> int:
        return sum(1 for _ in self.walk())

    def copy(self) -> TreeNode:
        return TreeNode(
            self.type, self.id, self.orientation, {s: c.copy() for s, c in self.children.items()}
        )

    def free_slots(self) -> list[int]:
        return [s for s in CHILD_SLOTS[self.type] if s not in self.children]

    def hinge_ids(self) -> list[str]:
        return [n.id for n in self.walk() if n.type == HINGE]

    def to_dict(self) -> dict[str, object]:
        out: dict[str, object] = {"id": self.id, "type": self.type, "orientation": self.orientation}
        if self.children:
            out["children"] = {s: self.children[s].to_dict() for s in sorted(self.children)}
        return out

    @classmethod
    def from_dict(cls, data: object, path: str = "tree") -> TreeNode:
        if not isinstance(data, dict):
            raise GenotypeError(f"{path}: expected a module mapping, got {data!r}")
        unknown = set(data) - {"id", "type", "orientation", "children"}
        if unknown:
            raise GenotypeError(f"{path}: unknown keys {sorted(map(str, unknown))}")
        children_data = data.get("children") or {}
        if not isinstance(children_data, dict):
            raise GenotypeError(f"{path}.children: expected a mapping of slot numbers")
        children = {}
        for slot, child in children_data.items():
            if not isinstance(slot, int) or isinstance(slot, bool):
                raise GenotypeError(f"{path}.children: slot {slot!r} is not a slot number")
            children[slot] = cls.from_dict(child, f"{path}.children.{slot}")
        orientation = data.get("orientation", 0)
        if not isinstance(orientation, int) or isinstance(orientation, bool):
            raise GenotypeError(f"{path}.orientation: expected an integer, got {orientation!r}")
        node_id, kind = data.get("id"), data.get("type")
        if isinstance(node_id, int) and not isinstance(node_id, bool):
            node_id = str(node_id)
        if not isinstance(node_id, str) or not node_id:
            raise GenotypeError(f"{path}.id: expected a non-empty string, got {node_id!r}")
        if not isinstance(kind, str):
            raise GenotypeError(f"{path}.type: expected a module type, got {kind!r}")
        return cls(kind, node_id, orientation, children)


def id_token(value: object) -> str:
    """A genotype id as it appears in node ids (letters, digits and ``_`` only)."""
    return re.sub(r"[^A-Za-z0-9_]", "_", str(value))


def check_tree(root: TreeNode) -> None:
    """Raise `GenotypeError` unless ``root`` is a well-formed tree: a core at the root and
    only there, known types, valid slots and orientations, unique non-empty ids."""
    if root.type != CORE:
        raise GenotypeError(f"the root of a direct tree must be a {CORE}, not {root.type!r}")
    if root.orientation != 0:
        raise GenotypeError(f"the core's orientation must be 0, got {root.orientation}")
    seen: set[str] = set()
    stack: list[tuple[TreeNode, str]] = [(root, "tree")]
    visited: set[int] = set()
    while stack:
        node, path = stack.pop()
        if id(node) in visited:
            raise GenotypeError(f"{path}: node '{node.id}' appears twice (the tree has a cycle)")
        visited.add(id(node))
        where = f"{path} (node '{node.id}')"
        if node.type not in CHILD_SLOTS:
            raise GenotypeError(
                f"{where}: unknown type {node.type!r} (one of {CORE}, {BRICK}, {HINGE})"
            )
        if node is not root and node.type == CORE:
            raise GenotypeError(f"{where}: only the root can be a {CORE}")
        if not node.id or not isinstance(node.id, str):
            raise GenotypeError(f"{path}: a node needs a non-empty string id")
        if node.id in seen:
            raise GenotypeError(f"{where}: duplicate node id")
        seen.add(node.id)
        if node is not root and node.orientation not in ORIENTATIONS:
            raise GenotypeError(
                f"{where}: orientation must be one of {ORIENTATIONS}, got {node.orientation}"
            )
        for slot, child in node.children.items():
            if slot not in CHILD_SLOTS[node.type]:
                raise GenotypeError(
                    f"{where}: a {node.type} has no child slot {slot} "
                    f"(its slots: {', '.join(map(str, CHILD_SLOTS[node.type]))})"
                )
            stack.append((child, f"{path}.children.{slot}"))


def grid_cells(root: TreeNode) -> dict[str, Cell] | None:
    """Each node's substrate cell (as `RevolveBot.update_substrate` computes it), or None
    when two modules fall in one cell."""
    cells: dict[str, Cell] = {}
    used: set[Cell] = set()
    stack: list[tuple[TreeNode, Cell, int]] = [(root, (0, 0), 0)]
    while stack:
        node, cell, heading = stack.pop()
        if cell in used:
            return None
        used.add(cell)
        cells[node.id] = cell
        for slot, child in node.children.items():
            direction = (heading + _SLOT_TURN[slot]) % 4
            dx, dy = _MOVES[direction]
            stack.append((child, (cell[0] + dx, cell[1] + dy), direction))
    return cells


def child_cell(cell: Cell, heading: int, slot: int) -> tuple[Cell, int]:
    """The cell and heading of a child in ``slot`` of a module at ``cell`` facing ``heading``."""
    direction = (heading + _SLOT_TURN[slot]) % 4
    dx, dy = _MOVES[direction]
    return (cell[0] + dx, cell[1] + dy), direction


def to_body(root: TreeNode) -> CoreModule:
    """The `RevolveModule` tree (module ids = node ids, colours by type)."""

    def build(node: TreeNode) -> RevolveModule:
        cls = _MODULE_CLASSES[node.type]
        module = cls(id=node.id, orientation=float(node.orientation), rgb=COLOURS[node.type])
        for slot in sorted(node.children):
            module.children[slot] = build(node.children[slot])
        return module

    body = build(root)
    assert isinstance(body, CoreModule)
    return body


def body_robot(root: TreeNode, robot_id: str = "direct_tree") -> RevolveBot:
    """A brainless `RevolveBot` with this body (for the analyzer)."""
    robot = RevolveBot(robot_id)
    robot._body = to_body(root)
    return robot


def chain_ids(root: TreeNode) -> dict[str, str]:
    """Slot chain (as the SDF builder names parts) → node id."""
    out = {"": root.id}
    stack: list[tuple[TreeNode, str]] = [(root, "")]
    while stack:
        node, chain = stack.pop()
        for slot, child in node.children.items():
            out[chain + SLOT_LETTERS[slot]] = child.id
            stack.append((child, chain + SLOT_LETTERS[slot]))
    return out


def intersecting_ids(root: TreeNode, analysis: BodyAnalysis | None = None) -> list[tuple[str, str]]:
    """Node-id pairs whose parts intersect at rest."""
    analysis = analysis or analyze(body_robot(root))
    chains = chain_ids(root)
    return [(chains[module_of_part(a)], chains[module_of_part(b)]) for a, b in analysis.pairs]


def structural_problem(
    root: TreeNode, conf: DirectTreeGenotypeConfig, *, intersections: bool = True
) -> str | None:
    """Why ``root`` is not a valid tree for ``conf``, or None when it is (cheap checks first;
    the self-intersection test, the costly one, only with ``intersections``)."""
    size = root.size()
    if not conf.min_parts <= size <= conf.max_parts:
        return f"{size} modules, outside [{conf.min_parts}, {conf.max_parts}]"
    if not any(n.type == HINGE for n in root.walk()):
        return "no active hinge"
    if grid_cells(root) is None:
        return "two modules in one substrate cell"
    if intersections:
        analysis = analyze(body_robot(root))
        if analysis.intersections:
            return f"{analysis.intersections} self-intersecting part pairs"
    return None


class NodeIds:
    """Fresh node ids ``n{owner}_{k}`` for the genotype ``owner``, unused in ``trees``."""

    def __init__(self, owner: object, *trees: TreeNode):
        self.prefix = f"n{id_token(owner)}_"
        self.used = {n.id for t in trees for n in t.walk()}
        self.next = 1
        for node_id in self.used:
            tail = node_id[len(self.prefix) :] if node_id.startswith(self.prefix) else ""
            if tail.isdigit():
                self.next = max(self.next, int(tail) + 1)

    def new(self) -> str:
        while True:
            candidate = f"{self.prefix}{self.next}"
            self.next += 1
            if candidate not in self.used:
                self.used.add(candidate)
                return candidate


def parents_of(root: TreeNode) -> dict[str, tuple[TreeNode, int]]:
    """Node id → (parent node, slot) for every node but the root."""
    return {child.id: (parent, slot) for parent, slot, child in root.edges()}


def subtree_ids(node: TreeNode) -> set[str]:
    return {n.id for n in node.walk()}
