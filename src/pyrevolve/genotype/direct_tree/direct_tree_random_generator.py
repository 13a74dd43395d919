"""Random direct-tree genotypes (Revolve's ``direct_tree_random_generator.generate_tree``).

The target size is N(init_n_parts_mu, init_n_parts_sigma) rounded and clipped to
[min_parts, max_parts]. Free slots are visited breadth first from the core; each stays empty,
gets an active hinge or a brick with the ``init_prob_*`` chances, with a random orientation in
{0, 90, 180, 270}. A module is never put in a substrate cell that is already used. Modules
whose parts intersect others at rest are taken out again (the later of each pair) and their
slot closed, and growth continues; a tree without a hinge gets one (a leaf brick becomes a
hinge). An attempt that ends below min_parts starts over, on the same random stream.
"""

from __future__ import annotations

import math
import random
from collections import deque
from typing import Any

from ..genotype import GenotypeError
from ..random_streams import resolve_rng
from .direct_tree_config import DirectTreeGenotypeConfig
from .direct_tree_genotype import DirectTreeGenotype
from .tree import (
    BRICK,
    CHILD_SLOTS,
    CORE,
    HINGE,
    ORIENTATIONS,
    NodeIds,
    TreeNode,
    child_cell,
    grid_cells,
    intersecting_ids,
    parents_of,
)

__all__ = ["MAX_ATTEMPTS", "random_tree"]

MAX_ATTEMPTS = 100
MAX_REPAIR_ROUNDS = 25
CORE_ID = "core"

_Slot = tuple[TreeNode, int, tuple[int, int], int]  # parent, slot, parent cell, parent heading


def random_tree(
    conf: DirectTreeGenotypeConfig, robot_id: Any, rng: random.Random | None = None
) -> DirectTreeGenotype:
    """A random valid genotype with id ``robot_id`` (Revolve's
    ``genotype_constructor(conf, robot_id)``). Without ``rng`` it draws from the ambient
    stream or ``rng_for(conf.seed, "genotype", robot_id)``."""
    rng = resolve_rng(rng, conf.seed, "genotype", robot_id)
    drawn = math.floor(rng.gauss(conf.init_n_parts_mu, conf.init_n_parts_sigma) + 0.5)
    target = max(2, min(conf.max_parts, max(conf.min_parts, drawn)))
    for _ in range(MAX_ATTEMPTS):
        tree = _grow(conf, robot_id, target, rng)
        if tree is not None:
            genotype = DirectTreeGenotype(robot_id, tree, seed=conf.seed)
            genotype.complete_weights()
            return genotype
    raise GenotypeError(
        f"could not grow a valid tree of {conf.min_parts}–{conf.max_parts} modules with a hinge "
        f"in {MAX_ATTEMPTS} attempts: check min_parts and the init_prob_* settings"
    )


def _grow(
    conf: DirectTreeGenotypeConfig, owner: Any, target: int, rng: random.Random
) -> TreeNode | None:
    root = TreeNode(CORE, CORE_ID)
    ids = NodeIds(owner, root)
    created: dict[str, int] = {CORE_ID: 0}
    queue: deque[_Slot] = deque((root, s, (0, 0), 0) for s in CHILD_SLOTS[CORE])
    used = {(0, 0)}
    size = 1
    p_empty = conf.init_prob_no_child
    p_hinge = p_empty + conf.init_prob_child_active_joint
    for _ in range(MAX_REPAIR_ROUNDS):
        while size < target and queue:
            parent, slot, cell, heading = queue.popleft()
            draw = rng.random()
            if draw < p_empty:
                continue
            kind = HINGE if draw < p_hinge else BRICK
            orientation = rng.choice(ORIENTATIONS)
            cell_child, heading_child = child_cell(cell, heading, slot)
            if cell_child in used:
                continue
            node = TreeNode(kind, ids.new(), orientation)
            created[node.id] = len(created)
            parent.children[slot] = node
            used.add(cell_child)
            size += 1
            queue.extend((node, s, cell_child, heading_child) for s in CHILD_SLOTS[kind])
        if not any(n.type == HINGE for n in root.walk()):
            leaves = [n for n in root.walk() if n.type == BRICK and not n.children]
            if not leaves:
                return None
            leaves[rng.randrange(len(leaves))].type = HINGE
            queue = deque(q for q in queue if q[1] in CHILD_SLOTS[q[0].type])
        pairs = intersecting_ids(root)
        if not pairs:
            return root if size >= conf.min_parts else None
        # take out the later-created module of each intersecting pair and close its slot
        links = parents_of(root)
        for a, b in pairs:
            victim = a if created[a] > created[b] else b
            if victim in links:
                parent, slot = links[victim]
                if parent.children.get(slot) is not None and parent.children[slot].id == victim:
                    del parent.children[slot]
        present = {n.id for n in root.walk()}
        queue = deque(q for q in queue if q[0].id in present and q[1] not in q[0].children)
        cells = grid_cells(root)
        assert cells is not None
        used = set(cells.values())
        size = len(present)
    return None
