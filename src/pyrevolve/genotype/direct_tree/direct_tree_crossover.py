"""Subtree crossover of direct-tree genotypes (Revolve's ``direct_tree_crossover.py``).

With chance ``crossover_prob`` the child is parent 0 with a random subtree replaced by a copy of
a random subtree of parent 1; otherwise it is a copy of parent 0. Up to `MAX_TRIES` random
picks are tried until the child is valid (as for mutation); if none is, the child is a copy of
parent 0. Weights are inherited by hinge id: parent 0's for its own hinges and pairs, parent
1's for the transplanted hinges and any pair of them it knows; missing ones are drawn
(`DirectTreeGenotype.default_weight`). Transplanted nodes whose ids parent 0's remaining tree
already uses get fresh ids (their weights go with them).
"""

from __future__ import annotations

import random
from collections.abc import Sequence
from typing import Any

from ..random_streams import resolve_rng
from .direct_tree_config import DirectTreeCrossoverConfig
from .direct_tree_genotype import DirectTreeGenotype, WeightKey, pair_key
from .direct_tree_mutation import MAX_TRIES, genotype_config
from .tree import HINGE, NodeIds, TreeNode, structural_problem, subtree_ids

__all__ = ["direct_tree_crossover"]


def direct_tree_crossover(
    parents: Sequence[Any],
    genotype_conf: Any,
    crossover_conf: DirectTreeCrossoverConfig | Any = None,
    rng: random.Random | None = None,
    child_id: Any = None,
) -> DirectTreeGenotype:
    """A child of ``parents`` (individuals or genotypes; the first two are used), with id
    ``child_id`` (default: parent 0's; the population sets it). Revolve's
    ``crossover_operator(parents, genotype_conf, crossover_conf)``.

    Without ``rng`` it draws from the ambient stream or ``rng_for(genotype_conf.seed,
    "crossover", child_id)`` (with the parents' ids when there is no ``child_id``).
    """
    conf = genotype_config(genotype_conf)
    genotypes = [getattr(p, "genotype", p) for p in parents]
    if not genotypes:
        raise ValueError("crossover needs at least one parent")
    for g in genotypes:
        if not isinstance(g, DirectTreeGenotype):
            raise TypeError(f"direct-tree crossover got a {type(g).__name__} parent")
    first = genotypes[0]
    new_id = first.id if child_id is None else child_id
    keys = (
        ("crossover", child_id)
        if child_id is not None
        else ("crossover", *(g.id for g in genotypes))
    )
    rng = resolve_rng(rng, conf.seed, *keys)
    probability = float(getattr(crossover_conf, "crossover_prob", 1.0))
    if len(genotypes) >= 2 and rng.random() < probability:
        for _ in range(MAX_TRIES):
            child = _transplant(first, genotypes[1], new_id, conf.seed, rng)
            if child is None:
                break
            if structural_problem(child.tree, conf) is None:
                child.complete_weights()
                return child
    child = first.clone(new_id)
    child.seed = conf.seed
    child.complete_weights()
    return child


def _transplant(
    receiver: DirectTreeGenotype,
    donor: DirectTreeGenotype,
    new_id: Any,
    seed: int,
    rng: random.Random,
) -> DirectTreeGenotype | None:
    targets = list(receiver.tree.edges())
    sources = [child for _, _, child in donor.tree.edges()]
    if not targets or not sources:
        return None
    tree = receiver.tree.copy()
    parent, slot, _ = list(tree.edges())[rng.randrange(len(targets))]
    source = sources[rng.randrange(len(sources))]
    del parent.children[slot]
    kept_ids = {n.id for n in tree.walk()}
    ids = NodeIds(new_id, tree, source)
    renamed: dict[str, str] = {}

    def copy(node: TreeNode) -> TreeNode:
        node_id = ids.new() if node.id in kept_ids else node.id
        renamed[node.id] = node_id
        return TreeNode(
            node.type, node_id, node.orientation, {s: copy(c) for s, c in node.children.items()}
        )

    parent.children[slot] = copy(source)
    kept_hinges = {n.id for n in tree.walk() if n.type == HINGE} - set(renamed.values())
    donor_hinges = {renamed[n] for n in subtree_ids(source) if n in renamed}
    hinges = kept_hinges | donor_hinges
    weights: dict[WeightKey, float] = {}

    def mapped(key: WeightKey) -> WeightKey:
        if isinstance(key, str):
            return renamed.get(key, key)
        return pair_key(renamed.get(key[0], key[0]), renamed.get(key[1], key[1]))

    def members(key: WeightKey) -> tuple[str, ...]:
        return (key,) if isinstance(key, str) else key

    for key, value in donor.weights.items():
        new_key = mapped(key)
        ends = members(new_key)
        if all(e in hinges for e in ends) and any(e in donor_hinges for e in ends):
            weights[new_key] = value
    for key, value in receiver.weights.items():
        if all(e in kept_hinges for e in members(key)):
            weights[key] = value
    return DirectTreeGenotype(new_id, tree, weights, seed=seed)
