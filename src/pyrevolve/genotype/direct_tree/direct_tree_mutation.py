"""Mutation of direct-tree genotypes (Revolve's ``direct_tree_mutation.mutate``).

In Revolve's order, each with its own chance: delete a random subtree, duplicate a random
subtree onto a random free slot, swap two unrelated subtrees (or move one onto a free slot),
then perturb the CPG weights ("oscillators"). Unlike Revolve, the parent is never changed: the
result is a new genotype (same id). Each structural change is tried up to `MAX_TRIES` times
with new random picks until the tree stays valid (`tree.structural_problem`: size within
[min_parts, max_parts], a hinge, one module per grid cell, no self-intersection); if no try is
valid the change is skipped and the structure stays the parent's.
"""

from __future__ import annotations

import random
from collections.abc import Callable
from typing import Any

from ..random_streams import resolve_rng
from .direct_tree_config import DirectTreeGenotypeConfig
from .direct_tree_genotype import DirectTreeGenotype, pair_key
from .tree import NodeIds, TreeNode, structural_problem, subtree_ids

__all__ = [
    "MAX_TRIES",
    "delete_random_subtree",
    "direct_tree_mutation",
    "duplicate_random_subtree",
    "mutate_weights",
    "swap_random_subtrees",
]

MAX_TRIES = 5

StructuralChange = Callable[[DirectTreeGenotype, DirectTreeGenotypeConfig, random.Random], bool]


def genotype_config(conf: Any) -> DirectTreeGenotypeConfig:
    """The direct-tree config itself, or the one a wrapper holds as ``genotype_conf``."""
    if isinstance(conf, DirectTreeGenotypeConfig):
        return conf
    inner = getattr(conf, "genotype_conf", None)
    if isinstance(inner, DirectTreeGenotypeConfig):
        return inner
    raise TypeError(
        f"expected a DirectTreeGenotypeConfig (or an object with one as .genotype_conf), "
        f"got {type(conf).__name__}"
    )


def direct_tree_mutation(
    genotype: DirectTreeGenotype, conf: DirectTreeGenotypeConfig, rng: random.Random | None = None
) -> DirectTreeGenotype:
    """A mutated copy of ``genotype`` (Revolve's ``mutation_operator(genotype, conf)``).

    Without ``rng`` it draws from the ambient stream or
    ``rng_for(conf.seed, "mutation", genotype.id)``.
    """
    conf = genotype_config(conf)
    rng = resolve_rng(rng, conf.seed, "mutation", genotype.id)
    child = genotype.clone()
    child.seed = conf.seed
    changes: tuple[tuple[float, StructuralChange], ...] = (
        (conf.mutation_p_delete_subtree, delete_random_subtree),
        (conf.mutation_p_duplicate_subtree, duplicate_random_subtree),
        (conf.mutation_p_swap_subtree, swap_random_subtrees),
    )
    for probability, change in changes:
        if rng.random() < probability:
            child = apply_structural(child, conf, rng, change)
    child.complete_weights()
    if rng.random() < conf.mutation_p_mutate_oscillators:
        mutate_weights(child, conf, rng)
    return child


def apply_structural(
    genotype: DirectTreeGenotype,
    conf: DirectTreeGenotypeConfig,
    rng: random.Random,
    change: StructuralChange,
) -> DirectTreeGenotype:
    """``change`` applied to a copy, retried until valid; the original when no try is."""
    for _ in range(MAX_TRIES):
        candidate = genotype.clone()
        if not change(candidate, conf, rng):
            break  # nothing this change could do
        if structural_problem(candidate.tree, conf) is None:
            return candidate
    return genotype


def _non_core(root: TreeNode) -> list[tuple[TreeNode, int, TreeNode]]:
    return list(root.edges())


def delete_random_subtree(
    genotype: DirectTreeGenotype, conf: DirectTreeGenotypeConfig, rng: random.Random
) -> bool:
    """Remove a random subtree small enough to keep min_parts modules."""
    spare = genotype.size() - conf.min_parts
    options = [e for e in _non_core(genotype.tree) if e[2].size() <= spare]
    if not options:
        return False
    parent, slot, _ = options[rng.randrange(len(options))]
    del parent.children[slot]
    return True


def duplicate_random_subtree(
    genotype: DirectTreeGenotype, conf: DirectTreeGenotypeConfig, rng: random.Random
) -> bool:
    """Copy a random subtree that fits within max_parts onto a random free slot. The copy's
    nodes get fresh ids; its hinges and pairs inherit the weights of the originals."""
    room = conf.max_parts - genotype.size()
    options = [e[2] for e in _non_core(genotype.tree) if e[2].size() <= room]
    free = [(node, slot) for node in genotype.tree.walk() for slot in node.free_slots()]
    if not options or not free:
        return False
    source = options[rng.randrange(len(options))]
    target, slot = free[rng.randrange(len(free))]
    ids = NodeIds(genotype.id, genotype.tree)
    renamed: dict[str, str] = {}

    def copy(node: TreeNode) -> TreeNode:
        renamed[node.id] = ids.new()
        return TreeNode(
            node.type,
            renamed[node.id],
            node.orientation,
            {s: copy(c) for s, c in sorted(node.children.items())},
        )

    target.children[slot] = copy(source)
    for key, value in list(genotype.weights.items()):
        if isinstance(key, str):
            if key in renamed:
                genotype.weights[renamed[key]] = value
        elif key[0] in renamed and key[1] in renamed:
            genotype.weights[pair_key(renamed[key[0]], renamed[key[1]])] = value
    return True


def swap_random_subtrees(
    genotype: DirectTreeGenotype, conf: DirectTreeGenotypeConfig, rng: random.Random
) -> bool:
    """Swap a random subtree with another one that is neither its ancestor nor inside it, or
    move it onto such a free slot (Revolve picks free slots too)."""
    edges = _non_core(genotype.tree)
    if not edges:
        return False
    parent_a, slot_a, a = edges[rng.randrange(len(edges))]
    inside_a = subtree_ids(a)
    ancestors: set[str] = set()
    links = {child.id: parent for parent, _, child in edges}
    node_id = parent_a.id
    while True:
        ancestors.add(node_id)
        if node_id not in links:
            break
        node_id = links[node_id].id
    places: list[tuple[TreeNode, int]] = []
    for node in genotype.tree.walk():
        if node.id in inside_a:
            continue
        for slot in sorted({*node.children, *node.free_slots()}):
            child = node.children.get(slot)
            if node is parent_a and slot == slot_a:
                continue
            if child is not None and child.id in ancestors:
                continue
            places.append((node, slot))
    if not places:
        return False
    parent_b, slot_b = places[rng.randrange(len(places))]
    b = parent_b.children.get(slot_b)
    parent_b.children[slot_b] = a
    if b is None:
        del parent_a.children[slot_a]
    else:
        parent_a.children[slot_a] = b
    return True


def mutate_weights(
    genotype: DirectTreeGenotype, conf: DirectTreeGenotypeConfig, rng: random.Random
) -> None:
    """Each hinge weight, with chance ``mutation_p_mutate_oscillator``, moves by
    N(0, ``mutate_oscillator_period_sigma``); each coupled pair's by N(0,
    ``mutate_oscillator_phase_sigma``); results are clipped to [0, 1]."""
    p = conf.mutation_p_mutate_oscillator
    keys: list[tuple[str | tuple[str, str], float]] = [
        (h, conf.mutate_oscillator_period_sigma) for h in genotype.hinge_ids()
    ]
    keys += [(k, conf.mutate_oscillator_phase_sigma) for k in genotype.coupled_pairs()]
    for key, sigma in keys:
        if rng.random() < p:
            value = genotype.weight(key) + rng.gauss(0.0, sigma)
            genotype.weights[key] = min(1.0, max(0.0, value))
