"""`CppnwinGenotype`: Revolve2's CPPNWIN body genotype (V1) and CPG-brain genotype, two
multineat genomes, and its operators.

Storage. A genotype is its two genomes as multineat's ``Genome.Serialize()`` strings, which
is exactly what a Revolve2 database holds (columns ``serialized_body`` and
``serialized_brain`` of its genotype table); Revolve2's pickle wrapper stores the same
string without spaces, which loads too. `to_text` / `from_text` wrap them in a JSON
document::

    {"genotype": "cppnwin", "version": 1, "id": 7,
     "serialized_body": "{\\n    \\"value0\\": ...", "serialized_brain": "..."}

Operators, with this project's call shapes and random streams
(`pyrevolve.genotype.random_streams`): `random_cppnwin(conf, id, rng)`,
`cppnwin_mutation(genotype, mutation_conf, rng)`, `cppnwin_crossover(parents, conf,
crossover_conf, rng)`. Each turns its stream into a numpy ``Generator`` (PCG64 seeded with
128 bits of the stream) and then does what Revolve2's body+brain genotype does with its
numpy rng: the body CPPN first, then the brain CPPN, one multineat RNG seed each. The
innovation databases are the one difference (`neat` explains): Revolve2 shares one per CPPN
kind across a run, which would make a child depend on every mutation made before it in the
process and break resuming; here each mutation uses a database initialised from the genome
it mutates (same genomes until a structural mutation; different ids, hence lineages, after).
`revolve2_random`, `revolve2_mutate` and `revolve2_crossover` take the numpy rng and the
databases explicitly and are Revolve2's operations call for call.
"""

from __future__ import annotations

import json
import os
import random
import sqlite3
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import multineat
import numpy as np

from ...revolve_bot.revolve_bot import RevolveBot
from ..genotype import Genotype, GenotypeError
from ..random_streams import resolve_rng
from . import neat
from .config import CppnwinConfig, CppnwinCrossoverConfig, CppnwinMutationConfig
from .develop import CpgMapping, Revolve2Cpg, Revolve2Module, develop_robot

__all__ = [
    "CppnwinGenotype",
    "cppnwin_crossover",
    "cppnwin_mutation",
    "numpy_generator",
    "random_cppnwin",
    "read_revolve2_database",
    "revolve2_crossover",
    "revolve2_mutate",
    "revolve2_random",
]

FORMAT_NAME = "cppnwin"
FORMAT_VERSION = 1


def _genome(text: str, what: str, inputs: int, outputs: int) -> multineat.Genome:
    if not isinstance(text, str) or not text.strip():
        raise GenotypeError(f"{what}: expected a serialised multineat genome, got {text!r}")
    genome = multineat.Genome()
    try:
        genome.Deserialize(text)
    except RuntimeError as exc:
        raise GenotypeError(f"{what}: not a serialised multineat genome ({exc})") from None
    if genome.NumInputs() != inputs or genome.NumOutputs() != outputs:
        raise GenotypeError(
            f"{what}: a CPPN with {genome.NumInputs()} inputs and {genome.NumOutputs()} "
            f"outputs; Revolve2's has {inputs} and {outputs}"
        )
    return genome


class CppnwinGenotype(Genotype):
    """``CppnwinGenotype(conf, id, body, brain)``: the body and brain CPPNs, each a
    ``multineat.Genome`` or its ``Serialize()`` string, with the config that develops them."""

    def __init__(
        self,
        conf: CppnwinConfig | None,
        id: Any,
        body: multineat.Genome | str,
        brain: multineat.Genome | str,
    ):
        if conf is not None and not isinstance(conf, CppnwinConfig):
            raise TypeError(f"conf must be a CppnwinConfig, got {type(conf).__name__}")
        self.conf = conf if conf is not None else CppnwinConfig()
        self.id = id
        body_text = body.Serialize() if isinstance(body, multineat.Genome) else body
        brain_text = brain.Serialize() if isinstance(brain, multineat.Genome) else brain
        self._body = _genome(body_text, "serialized_body", neat.BODY_INPUTS, neat.BODY_OUTPUTS)
        self._brain = _genome(brain_text, "serialized_brain", neat.BRAIN_INPUTS, neat.BRAIN_OUTPUTS)
        # kept as Revolve2 serialises it (a stripped string is stored re-serialised)
        self.serialized_body: str = self._body.Serialize()
        self.serialized_brain: str = self._brain.Serialize()

    # --- the genomes ------------------------------------------------------------------------
    @property
    def body_genome(self) -> multineat.Genome:
        """The body CPPN (a private copy each time: multineat genomes are mutable)."""
        return _genome(self.serialized_body, "serialized_body", neat.BODY_INPUTS, neat.BODY_OUTPUTS)

    @property
    def brain_genome(self) -> multineat.Genome:
        return _genome(
            self.serialized_brain, "serialized_brain", neat.BRAIN_INPUTS, neat.BRAIN_OUTPUTS
        )

    # --- development -------------------------------------------------------------------------
    def develop_all(self) -> tuple[RevolveBot, list[Revolve2Module], Revolve2Cpg, CpgMapping]:
        """The robot, Revolve2's body and CPG for it, and how the CPG was mapped."""
        return develop_robot(f"robot_{self.id}", self._body, self._brain, self.conf.max_parts)

    def develop(self) -> RevolveBot:
        """The robot ``robot_{id}``: Revolve2's body on Revolve's modules and a ``cpg`` brain
        with Revolve2's weights (`pyrevolve.genotype.cppnwin.develop`)."""
        return self.develop_all()[0]

    def revolve2_body(self) -> list[Revolve2Module]:
        return self.develop_all()[1]

    def revolve2_cpg(self) -> Revolve2Cpg:
        return self.develop_all()[2]

    def clone(self, new_id: Any = None) -> CppnwinGenotype:
        return CppnwinGenotype(
            self.conf,
            self.id if new_id is None else new_id,
            self.serialized_body,
            self.serialized_brain,
        )

    # --- pickling (multineat genomes do not pickle) -------------------------------------------
    def __getstate__(self) -> dict[str, Any]:
        return {
            "conf": self.conf,
            "id": self.id,
            "serialized_body": self.serialized_body,
            "serialized_brain": self.serialized_brain,
        }

    def __setstate__(self, state: dict[str, Any]) -> None:
        self.__init__(  # type: ignore[misc]
            state["conf"], state["id"], state["serialized_body"], state["serialized_brain"]
        )

    # --- equality and text ---------------------------------------------------------------------
    def __eq__(self, other: object) -> bool:
        if not isinstance(other, CppnwinGenotype):
            return NotImplemented
        return self.id == other.id and self.same_genes(other)

    def __hash__(self) -> int:
        return hash((type(self).__name__, str(self.id)))

    def same_genes(self, other: CppnwinGenotype) -> bool:
        """Equal genomes, whatever the ids."""
        return (self.serialized_body, self.serialized_brain) == (
            other.serialized_body,
            other.serialized_brain,
        )

    def __repr__(self) -> str:
        return (
            f"CppnwinGenotype(id={self.id!r}, body: {self._body.NumNeurons()} neurons "
            f"{self._body.NumLinks()} links, brain: {self._brain.NumNeurons()} neurons "
            f"{self._brain.NumLinks()} links)"
        )

    def to_dict(self) -> dict[str, Any]:
        return {
            "genotype": FORMAT_NAME,
            "version": FORMAT_VERSION,
            "id": self.id,
            "serialized_body": self.serialized_body,
            "serialized_brain": self.serialized_brain,
        }

    def to_text(self) -> str:
        return json.dumps(self.to_dict())

    @classmethod
    def from_dict(
        cls, data: Any, id: Any = None, conf: CppnwinConfig | None = None
    ) -> CppnwinGenotype:
        if not isinstance(data, dict) or data.get("genotype") != FORMAT_NAME:
            raise GenotypeError(f'not a CPPNWIN genotype (expected "genotype": "{FORMAT_NAME}")')
        if data.get("version") != FORMAT_VERSION:
            raise GenotypeError(
                f"CPPNWIN genotype version {data.get('version')!r} "
                f"(this version reads {FORMAT_VERSION})"
            )
        return cls(
            conf,
            data.get("id") if id is None else id,
            data.get("serialized_body"),  # type: ignore[arg-type]
            data.get("serialized_brain"),  # type: ignore[arg-type]
        )

    @classmethod
    def from_text(
        cls, text: str, id: Any = None, conf: CppnwinConfig | None = None
    ) -> CppnwinGenotype:
        """Parse `to_text` output; ``id`` overrides the stored id."""
        try:
            data = json.loads(text)
        except json.JSONDecodeError as exc:
            raise GenotypeError(f"malformed CPPNWIN genotype JSON: {exc}") from None
        return cls.from_dict(data, id, conf)

    @classmethod
    def from_revolve2(
        cls,
        serialized_body: str,
        serialized_brain: str,
        id: Any = None,
        conf: CppnwinConfig | None = None,
    ) -> CppnwinGenotype:
        """The genotype in a Revolve2 database row (or Revolve2's pickled strings)."""
        return cls(conf, id, serialized_body, serialized_brain)

    @classmethod
    def from_file(
        cls, path: str | os.PathLike[str], id: Any = None, conf: CppnwinConfig | None = None
    ) -> CppnwinGenotype:
        try:
            return cls.from_text(Path(path).read_text(), id, conf)
        except GenotypeError as exc:
            raise GenotypeError(f"{path}: {exc}") from None

    def load_genotype(self, path: str | os.PathLike[str]) -> None:
        """Replace this genotype's genomes by those in ``path`` (Revolve's in-place loader)."""
        other = self.from_file(path, self.id, self.conf)
        self.__init__(self.conf, self.id, other.serialized_body, other.serialized_brain)  # type: ignore[misc]


def read_revolve2_database(
    path: str | os.PathLike[str],
    table: str = "genotype",
    conf: CppnwinConfig | None = None,
) -> list[CppnwinGenotype]:
    """Every genotype in a Revolve2 SQLite database's ``table`` (the table of a genotype
    class with Revolve2's body and brain ORM mixins), in id order, each with its row id."""
    if not table.isidentifier():
        raise GenotypeError(f"table {table!r}: not a table name")
    if not Path(path).is_file():
        raise GenotypeError(f"{path}: no such database file")
    connection = sqlite3.connect(f"file:{Path(path)}?mode=ro", uri=True)
    try:
        rows = connection.execute(
            f"SELECT id, serialized_body, serialized_brain FROM {table} ORDER BY id"
        ).fetchall()
    except sqlite3.Error as exc:
        raise GenotypeError(f"{path}: cannot read table {table!r}: {exc}") from None
    finally:
        connection.close()
    return [CppnwinGenotype(conf, row_id, body, brain) for row_id, body, brain in rows]


# --- Revolve2's operations, call for call --------------------------------------------------------
def revolve2_random(
    conf: CppnwinConfig,
    rng: np.random.Generator,
    innov_db_body: multineat.InnovationDatabase | None = None,
    innov_db_brain: multineat.InnovationDatabase | None = None,
    id: Any = None,
) -> CppnwinGenotype:
    """Revolve2's ``random_body`` then ``random_brain`` with the same rng."""
    params = neat.make_parameters(conf.parameter_values())
    body = neat.random_cppn(
        params,
        rng,
        num_inputs=neat.BODY_INPUTS,
        num_outputs=neat.BODY_OUTPUTS,
        output_activation=neat.BODY_OUTPUT_ACTIVATION,
        num_initial_mutations=conf.num_initial_mutations,
        innov_db=innov_db_body,
    )
    brain = neat.random_cppn(
        params,
        rng,
        num_inputs=neat.BRAIN_INPUTS,
        num_outputs=neat.BRAIN_OUTPUTS,
        output_activation=neat.BRAIN_OUTPUT_ACTIVATION,
        num_initial_mutations=conf.num_initial_mutations,
        innov_db=innov_db_brain,
    )
    return CppnwinGenotype(conf, id, body, brain)


def revolve2_mutate(
    genotype: CppnwinGenotype,
    rng: np.random.Generator,
    innov_db_body: multineat.InnovationDatabase | None = None,
    innov_db_brain: multineat.InnovationDatabase | None = None,
    id: Any = None,
) -> CppnwinGenotype:
    """Revolve2's ``mutate_body`` then ``mutate_brain`` (a new genotype)."""
    params = neat.make_parameters(genotype.conf.parameter_values())
    body = neat.mutate(genotype.body_genome, params, rng, innov_db_body)
    brain = neat.mutate(genotype.brain_genome, params, rng, innov_db_brain)
    return CppnwinGenotype(genotype.conf, genotype.id if id is None else id, body, brain)


def revolve2_crossover(
    first: CppnwinGenotype, second: CppnwinGenotype, rng: np.random.Generator, id: Any = None
) -> CppnwinGenotype:
    """Revolve2's ``crossover_body`` then ``crossover_brain`` (first parent's config)."""
    params = neat.make_parameters(first.conf.parameter_values())
    body = neat.mate(first.body_genome, second.body_genome, params, rng)
    brain = neat.mate(first.brain_genome, second.brain_genome, params, rng)
    return CppnwinGenotype(first.conf, id, body, brain)


# --- the population's operators -------------------------------------------------------------------
def numpy_generator(rng: random.Random) -> np.random.Generator:
    """A numpy Generator (PCG64) seeded with 128 bits drawn from ``rng``."""
    return np.random.Generator(np.random.PCG64(rng.getrandbits(128)))


def random_cppnwin(
    conf: CppnwinConfig, robot_id: Any, rng: random.Random | None = None
) -> CppnwinGenotype:
    """A random genotype ``robot_id`` (the population's ``genotype_constructor``); without
    ``rng``: the ambient stream or ``rng_for(conf.seed, "genotype", robot_id)``."""
    rng = resolve_rng(rng, conf.seed, "genotype", robot_id)
    return revolve2_random(conf, numpy_generator(rng), id=robot_id)


def cppnwin_mutation(
    genotype: CppnwinGenotype,
    mutation_conf: CppnwinMutationConfig,
    rng: random.Random | None = None,
) -> CppnwinGenotype:
    """With chance ``mutation_prob`` (one draw), Revolve2's mutation of body and brain;
    otherwise a copy. Without ``rng``: the ambient stream or ``rng_for(seed, "mutation",
    id)``."""
    if not isinstance(genotype, CppnwinGenotype):
        raise TypeError(f"CPPNWIN mutation got a {type(genotype).__name__}")
    conf = mutation_conf.genotype_conf
    rng = resolve_rng(rng, conf.seed, "mutation", genotype.id)
    if rng.random() >= mutation_conf.mutation_prob:
        return genotype.clone()
    mutated = revolve2_mutate(genotype, numpy_generator(rng))
    mutated.conf = conf
    return mutated


def cppnwin_crossover(
    parents: Sequence[Any],
    genotype_conf: CppnwinConfig,
    crossover_conf: CppnwinCrossoverConfig,
    rng: random.Random | None = None,
    child_id: Any = None,
) -> CppnwinGenotype:
    """The child of ``parents`` (individuals or genotypes): with chance ``crossover_prob``
    (one draw) Revolve2's crossover of the first two, otherwise a copy of the first.
    Without ``rng``: the ambient stream or ``rng_for(seed, "crossover", child_id)`` (the
    parents' ids when there is no ``child_id``)."""
    genotypes = [getattr(p, "genotype", p) for p in parents]
    if not genotypes:
        raise ValueError("crossover needs at least one parent")
    for g in genotypes:
        if not isinstance(g, CppnwinGenotype):
            raise TypeError(f"CPPNWIN crossover got a {type(g).__name__} parent")
    keys = (child_id,) if child_id is not None else tuple(g.id for g in genotypes)
    rng = resolve_rng(rng, genotype_conf.seed, "crossover", *keys)
    if rng.random() >= crossover_conf.crossover_prob or len(genotypes) < 2:
        child = genotypes[0].clone(child_id)
    else:
        child = revolve2_crossover(genotypes[0], genotypes[1], numpy_generator(rng), child_id)
    child.conf = genotype_conf
    return child
