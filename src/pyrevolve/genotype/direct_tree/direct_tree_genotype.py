"""`DirectTreeGenotype`: the genotype *is* the robot's module tree, plus its CPG weights.

Weights are stored by hinge id: one internal weight per hinge (key: the hinge id) and one per
coupled pair (key: the sorted pair of hinge ids), all in [0, 1]. Keys survive structural
mutation, so a hinge keeps its weight wherever its subtree moves. `develop` lays them out in
the order of `pyrevolve.revolve_bot.cpg_topology`; a weight the genotype lacks is drawn from
``rng_for(seed, "weight", id, key)`` (so it is the same in every process) and a stored one
outside [0, 1] is clipped.

Text format (`to_text` / `from_text`), a YAML document::

    genotype: direct_tree
    version: 1
    id: 7
    seed: 0
    tree: {id: core, type: Core, orientation: 0, children: {1: {id: n7_1, ...}}}
    weights:
      hinges: {n7_1: 0.25, ...}
      pairs: [[n7_1, n7_4, 0.5], ...]
"""

from __future__ import annotations

import math
import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import yaml

from ...revolve_bot.brain import BrainCPG
from ...revolve_bot.cpg_topology import cpg_topology
from ...revolve_bot.revolve_bot import RevolveBot
from ..genotype import Genotype, GenotypeError
from ..random_streams import rng_for
from .tree import HINGE, TreeNode, check_tree, to_body

__all__ = ["SPIDER_CPG_CONTROLLER", "DirectTreeGenotype", "WeightKey", "pair_key"]

WeightKey = str | tuple[str, str]

# the controller parameters of Revolve's spider (experiments/examples/yaml/spider.yaml)
SPIDER_CPG_CONTROLLER: dict[str, Any] = {
    "reset_neuron_random": False,
    "use_frame_of_reference": False,
    "init_neuron_state": 0.707,
    "range_ub": 1.0,
    "signal_factor_all": 4.0,
    "signal_factor_mid": 2.5,
    "signal_factor_left_right": 2.5,
    "abs_output_bound": 1.0,
}
FORMAT_NAME = "direct_tree"
FORMAT_VERSION = 1
_YAML_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
_YAML_DUMPER = getattr(yaml, "CSafeDumper", yaml.SafeDumper)


def pair_key(a: str, b: str) -> tuple[str, str]:
    """The key of a coupled pair's weight: the two hinge ids, sorted."""
    return (a, b) if a <= b else (b, a)


def _normal_key(key: Any) -> WeightKey:
    if isinstance(key, str) and key:
        return key
    if isinstance(key, tuple | list) and len(key) == 2 and all(isinstance(k, str) for k in key):
        if key[0] == key[1]:
            raise GenotypeError(f"weight key {key!r}: a pair needs two different hinges")
        return pair_key(key[0], key[1])
    raise GenotypeError(f"weight key {key!r}: expected a hinge id or a pair of hinge ids")


class DirectTreeGenotype(Genotype):
    """``DirectTreeGenotype(id, tree, weights, seed=0)``: a validated module tree (root: a
    core) and its CPG weights (see the module docstring for the keys)."""

    def __init__(
        self,
        id: Any,
        tree: TreeNode,
        weights: Mapping[Any, float] | None = None,
        *,
        seed: int = 0,
    ):
        check_tree(tree)
        self.id = id
        self.tree = tree
        self.seed = int(seed)
        self.weights: dict[WeightKey, float] = {}
        for key, value in (weights or {}).items():
            normal = _normal_key(key)
            if isinstance(value, bool) or not isinstance(value, int | float):
                raise GenotypeError(f"weight {key!r}: expected a number, got {value!r}")
            if not math.isfinite(value):
                raise GenotypeError(f"weight {key!r}: expected a finite number, got {value!r}")
            self.weights[normal] = float(value)

    # --- Revolve's names ------------------------------------------------------------------
    @property
    def representation(self) -> TreeNode:
        """The module tree (Revolve's attribute name)."""
        return self.tree

    def size(self) -> int:
        """The number of modules, the core included."""
        return self.tree.size()

    def hinge_ids(self) -> list[str]:
        return self.tree.hinge_ids()

    def coupled_pairs(self) -> list[tuple[str, str]]:
        """The hinge-id pairs the CPG couples in this body (needs distinct grid cells)."""
        robot = RevolveBot("pairs")
        robot._body = to_body(self.tree)
        hinges, pairs = cpg_topology(robot)
        return sorted(pair_key(hinges[a].id, hinges[b].id) for a, b in pairs)

    # --- weights ----------------------------------------------------------------------------
    def default_weight(self, key: WeightKey) -> float:
        """The weight drawn for a key the genotype does not store."""
        return rng_for(self.seed, "weight", self.id, key).random()

    def weight(self, key: WeightKey) -> float:
        """The weight of a hinge or pair as the robot gets it: stored and clipped, or drawn."""
        key = _normal_key(key)
        value = self.weights.get(key)
        if value is None:
            return self.default_weight(key)
        return min(1.0, max(0.0, value))

    def complete_weights(self) -> None:
        """Store a weight for every hinge and coupled pair of the body, and drop the weights
        of hinges the body no longer has (pair weights of present hinges are kept, so a pair
        that uncouples and couples again keeps its weight)."""
        hinges = set(self.hinge_ids())
        self.weights = {
            k: v
            for k, v in self.weights.items()
            if (k in hinges if isinstance(k, str) else k[0] in hinges and k[1] in hinges)
        }
        for key in [*self.hinge_ids(), *self.coupled_pairs()]:
            if key not in self.weights:
                self.weights[key] = self.default_weight(key)

    # --- development ---------------------------------------------------------------------
    def develop(self) -> RevolveBot:
        """The robot ``robot_{id}``: the tree as its body and a CPG brain with the weights in
        CPG order and the spider's controller parameters."""
        robot = RevolveBot(f"robot_{self.id}")
        robot._body = to_body(self.tree)
        hinges, pairs = cpg_topology(robot)  # also sets the substrate coordinates
        weights = [self.weight(h.id) for h in hinges]
        weights += [self.weight(pair_key(hinges[a].id, hinges[b].id)) for a, b in pairs]
        robot._brain = BrainCPG(
            controller=dict(SPIDER_CPG_CONTROLLER), weights=weights, learner={"type": "none"}
        )
        return robot

    def clone(self, new_id: Any = None) -> DirectTreeGenotype:
        return DirectTreeGenotype(
            self.id if new_id is None else new_id, self.tree.copy(), self.weights, seed=self.seed
        )

    # --- equality and text ------------------------------------------------------------------
    def __eq__(self, other: object) -> bool:
        if not isinstance(other, DirectTreeGenotype):
            return NotImplemented
        return (
            self.id == other.id
            and self.seed == other.seed
            and self.tree == other.tree
            and self.weights == other.weights
        )

    def __hash__(self) -> int:
        return hash((type(self).__name__, str(self.id)))

    def same_genes(self, other: DirectTreeGenotype) -> bool:
        """Equal trees and weights, whatever the ids."""
        return self.tree == other.tree and self.weights == other.weights

    def __repr__(self) -> str:
        hinges = sum(1 for n in self.tree.walk() if n.type == HINGE)
        return f"DirectTreeGenotype(id={self.id!r}, modules={self.size()}, hinges={hinges})"

    def to_dict(self) -> dict[str, Any]:
        hinge_weights = {k: v for k, v in self.weights.items() if isinstance(k, str)}
        pair_weights = [
            [*k, v] for k, v in sorted(self.weights.items(), key=_sort_key) if isinstance(k, tuple)
        ]
        return {
            "genotype": FORMAT_NAME,
            "version": FORMAT_VERSION,
            "id": self.id,
            "seed": self.seed,
            "tree": self.tree.to_dict(),
            "weights": {"hinges": dict(sorted(hinge_weights.items())), "pairs": pair_weights},
        }

    def to_text(self) -> str:
        return yaml.dump(self.to_dict(), Dumper=_YAML_DUMPER, sort_keys=False)

    @classmethod
    def from_dict(cls, data: Any, id: Any = None) -> DirectTreeGenotype:
        if not isinstance(data, dict) or data.get("genotype") != FORMAT_NAME:
            raise GenotypeError(f"not a direct-tree genotype (expected 'genotype: {FORMAT_NAME}')")
        if data.get("version") != FORMAT_VERSION:
            raise GenotypeError(
                f"direct-tree genotype version {data.get('version')!r} "
                f"(this version reads {FORMAT_VERSION})"
            )
        weights_data = data.get("weights") or {}
        if not isinstance(weights_data, dict):
            raise GenotypeError("weights: expected a mapping with 'hinges' and 'pairs'")
        weights: dict[Any, float] = {}
        hinges = weights_data.get("hinges") or {}
        if not isinstance(hinges, dict):
            raise GenotypeError("weights.hinges: expected a mapping of hinge id to weight")
        weights.update({str(k): v for k, v in hinges.items()})
        for i, entry in enumerate(weights_data.get("pairs") or []):
            if not isinstance(entry, list) or len(entry) != 3:
                raise GenotypeError(f"weights.pairs[{i}]: expected [hinge_id, hinge_id, weight]")
            weights[(str(entry[0]), str(entry[1]))] = entry[2]
        seed = data.get("seed", 0)
        if not isinstance(seed, int) or isinstance(seed, bool):
            raise GenotypeError(f"seed: expected an integer, got {seed!r}")
        return cls(
            data.get("id") if id is None else id,
            TreeNode.from_dict(data.get("tree")),
            weights,
            seed=seed,
        )

    @classmethod
    def from_text(cls, text: str, id: Any = None) -> DirectTreeGenotype:
        """Parse `to_text` output; ``id`` overrides the stored id."""
        try:
            data = yaml.load(text, Loader=_YAML_LOADER)
        except yaml.YAMLError as exc:
            raise GenotypeError(f"malformed direct-tree genotype YAML: {exc}") from None
        return cls.from_dict(data, id)

    @classmethod
    def from_file(cls, path: str | os.PathLike[str], id: Any = None) -> DirectTreeGenotype:
        return cls.from_text(Path(path).read_text(), id)

    def load_genotype(self, path: str | os.PathLike[str]) -> None:
        """Replace this genotype by the one in ``path`` (Revolve's in-place loader)."""
        other = self.from_file(path)
        self.id, self.tree, self.weights, self.seed = (
            other.id,
            other.tree,
            other.weights,
            other.seed,
        )


def _sort_key(item: tuple[WeightKey, float]) -> tuple[int, tuple[str, ...]]:
    key = item[0]
    return (0, (key,)) if isinstance(key, str) else (1, key)
