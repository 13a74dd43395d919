"""Revolve's ``cppn-cpg`` brain: a DifferentialCPG whose weights a CPPN gives (HyperNEAT).

What Revolve did (branch ``development`` of ci-group/revolve):

* The genome is a MultiNEAT genome serialised as text, in the YAML under
  ``brain.controller.cppn`` (pyrevolve/revolve_bot/brain/cppn_cpg.py, ``to_yaml``/``from_yaml``)
  and in the SDF as ``<rv:genome type="CPPN">`` inside ``rv:controller type="cppn-cpg"``
  (``genome_sdf``); the learner is ``offline``. The Gazebo plugin deserialises it
  (cpprevolve/revolve/gazebo/brains/DifferentialCPPNCPG.cpp) and builds the CPG with it
  (cpprevolve/revolve/brains/controller/DifferentialCPG.cpp, the constructor taking a genome).
* The CPPN has 8 inputs (MultiNEAT's last input is the bias neuron, which is fed the 8th value)
  and one output (pyrevolve/genotype/neat_brain_genome/neat_brain_genome.py: 4 coordinates × 2,
  tanh output and hidden neurons). It is queried once per CPG weight, with the hinges' grid
  coordinates ``(x, y, z)`` and a neuron tag: a hinge's own weight (A↔B of its oscillator) is
  ``out(x, y, z, 1, x, y, z, −1)``; a coupling between hinges p and q (``|Δx| + |Δy| == 2``) is
  ``out(xp, yp, zp, 1, xq, yq, zq, 1)``, p being the hinge that comes first in motor order.
  The output is used as the CPG sample as it is (no clipping): weight =
  sample·2·range_ub − range_ub, so tanh's [−1, 1] gives weights in [−3·range_ub, range_ub].
* Each query is one ``Input`` + one ``Activate`` on the same network, never flushed: the
  hinges first, in (x, y, z) order, then the couplings in the order of their 8-tuples
  (both are std::maps). A genome with hidden neurons therefore sees the previous query's hidden
  activations; this is reproduced here (`CPPN` keeps the network between queries).
* The CPG is the refactored one (brains/controller/DifferentialCPG.cpp). Its equations,
  initial state and output formula are those of master's gazebo/brains/DifferentialCPG.cpp,
  which the ``cpg`` brain runs, but it drives each motor from the oscillator's **B** neuron:
  its neurons are a std::vector filled per actuator with A (w = +1) then B (w = −1), so the
  output loop's ``i % 2 == 1`` picks B (its comment says A), where master's std::map keyed by
  (x, y, z = ±1) puts B before A and the same test picks A. The built brain is a `CPGBrain`
  with ``output_neuron="B"`` (`OUTPUT_NEURON`). Development's file is also that of
  cpg-cppn-neat(-parenthesis), brain-speciation and the gecco2020 and alife2020 paper tags,
  whose cppn-cpg experiments ran on it; the later ``learning`` branch reads B too (it changes
  the CPPN queries). Master has no cppn-cpg brain.
* Revolve's genomes came from evolution; a robot starts as
  ``multineat.Genome(id, 8, 0, 1, False, TANH, TANH, 0, params, 0)`` with the parameters of
  ``NeatBrainGenomeConfig`` (BrainType.CPG): every input linked to the output with weight 0, so
  every query gives 0 (every CPG weight −range_ub) until mutation changes it.

A robot file without a genome (Revolve's own spider9.yaml) gets exactly that starting genome
(`revolve_initial_genome`, its ID taken from the robot id's digits as Revolve did). It involves
no random numbers: every robot without a genome gets the same weights, in every run.
"""

from __future__ import annotations

import re
import sys
from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any, ClassVar

from lxml import etree

from ..modules import RobotError
from .base import Brain, clean_value, rv
from .cpg import CPG_DEFAULTS, BrainCPG

if TYPE_CHECKING:
    import multineat

    from ..revolve_bot import RevolveBot

__all__ = [
    "CPPN",
    "OUTPUT_NEURON",
    "REVOLVE_CPPN_PARAMETERS",
    "BrainCPPNCPG",
    "cppn_cpg_samples",
    "load_genome",
    "revolve_initial_genome",
]

Coordinate3 = tuple[int, int, int]

# The MultiNEAT parameters of Revolve's NeatBrainGenomeConfig for BrainType.CPG
# (pyrevolve/genotype/neat_brain_genome/neat_brain_genome.py); of these only the activation A
# range shapes a new genome (its output neuron gets A = (0.05 + 6.0) / 2), the rest drive
# mutation.
REVOLVE_CPPN_PARAMETERS: dict[str, float | bool] = {
    "MutateRemLinkProb": 0.02,
    "RecurrentProb": 0.0,
    "OverallMutationRate": 0.15,
    "MutateAddLinkProb": 0.08,
    "MutateAddNeuronProb": 0.01,
    "MutateWeightsProb": 0.90,
    "MaxWeight": 8.0,
    "WeightMutationMaxPower": 0.2,
    "WeightReplacementMaxPower": 1.0,
    "MutateActivationAProb": 0.0,
    "ActivationAMutationMaxPower": 0.5,
    "MinActivationA": 0.05,
    "MaxActivationA": 6.0,
    "MutateNeuronActivationTypeProb": 0.03,
    "ActivationFunction_SignedSigmoid_Prob": 0.0,
    "ActivationFunction_UnsignedSigmoid_Prob": 0.0,
    "ActivationFunction_Tanh_Prob": 1.0,
    "ActivationFunction_TanhCubic_Prob": 0.0,
    "ActivationFunction_SignedStep_Prob": 1.0,
    "ActivationFunction_UnsignedStep_Prob": 0.0,
    "ActivationFunction_SignedGauss_Prob": 1.0,
    "ActivationFunction_UnsignedGauss_Prob": 0.0,
    "ActivationFunction_Abs_Prob": 0.0,
    "ActivationFunction_SignedSine_Prob": 1.0,
    "ActivationFunction_UnsignedSine_Prob": 0.0,
    "ActivationFunction_Linear_Prob": 1.0,
    "MutateNeuronTraitsProb": 0.0,
    "MutateLinkTraitsProb": 0.0,
    "AllowLoops": False,
}
N_INPUTS = 8  # (x, y, z, tag) of two neurons; MultiNEAT counts the bias among the inputs
OUTPUT_NEURON = "B"  # the CPG neuron that drives a motor (see the module text)
_INF = re.compile(r"(?<![A-Za-z0-9_.])(-?)inf(?![A-Za-z0-9_])")


def _multineat() -> Any:
    try:
        import multineat
    except ImportError as error:  # pragma: no cover (a declared dependency)
        raise RobotError("the cppn-cpg brain needs the 'multineat' package") from error
    return multineat


def load_genome(text: str, path: str = "brain.controller.cppn") -> multineat.Genome:
    """A MultiNEAT genome from its serialised text (``inf`` read as the largest double, as
    Revolve did before deserialising); RobotError naming ``path`` if it is not a CPPN genome
    with 8 inputs and an output."""
    mn = _multineat()
    genome = mn.Genome()
    try:
        genome.Deserialize(_INF.sub(lambda m: m.group(1) + repr(sys.float_info.max), text))
    except RuntimeError as error:
        raise RobotError(f"{path}: not a serialised multineat genome ({error})") from None
    if genome.NumInputs() != N_INPUTS or genome.NumOutputs() < 1:
        raise RobotError(
            f"{path}: the CPPN needs {N_INPUTS} inputs and an output, the genome has "
            f"{genome.NumInputs()} inputs and {genome.NumOutputs()} outputs"
        )
    return genome


def revolve_initial_genome(robot_id: object = 0) -> str:
    """The genome Revolve gave a new cppn-cpg robot (NeatBrainGenome with BrainType.CPG), as
    text: all 8 inputs linked to a tanh output with weight 0. Its ID is the first number in
    ``robot_id`` (0 when there is none); nothing in it is random."""
    mn = _multineat()
    params = mn.Parameters()
    for name, value in REVOLVE_CPPN_PARAMETERS.items():
        setattr(params, name, value)
    digits = re.search(r"\d+", str(robot_id))
    genome = mn.Genome(
        int(digits[0]) if digits else 0,
        N_INPUTS,
        0,  # hidden neurons
        1,  # outputs
        False,  # FS-NEAT
        mn.ActivationFunction.TANH,  # output activation
        mn.ActivationFunction.TANH,  # hidden activation
        0,  # seed type: every input linked to every output
        params,
        0,  # hidden layers
    )
    return str(genome.Serialize())


class CPPN:
    """The network of a genome, queried as Revolve's DifferentialCPG did: one ``Input`` and
    one ``Activate`` per query, the network's state kept from one query to the next."""

    def __init__(self, genome: multineat.Genome):
        mn = _multineat()
        self.net = mn.NeuralNetwork()
        genome.BuildPhenotype(self.net)

    def __call__(self, inputs: Sequence[float]) -> float:
        self.net.Input([float(v) for v in inputs])
        self.net.Activate()
        return float(self.net.Output()[0])


def cppn_cpg_samples(
    genome: multineat.Genome, coordinates: Sequence[Sequence[float]]
) -> list[float]:
    """The CPG weight vector (samples in `BrainCPG`'s order: one per hinge in grid order,
    then one per coupled pair of `cpg_topology.coupled_pairs`) that ``genome`` gives the hinges
    at ``coordinates`` (in motor order; ``(x, y)`` or ``(x, y, z)``).

    The queries are Revolve's, in Revolve's order. A coupling's sample is the CPPN output when
    the pair's first hinge in grid order also comes first in motor order; otherwise it is
    1 − output: Revolve's ODE couples the pair in motor order, `CPGBrain` in grid order, and
    1 − s is the weight −w, so the CPG's equations are Revolve's either way.
    """
    from ..cpg_topology import coupled_pairs, hinge_order

    cells: list[Coordinate3] = []
    for c in coordinates:
        x, y, z = [*(int(float(v)) for v in c), 0, 0, 0][:3]
        cells.append((x, y, z))
    flat = [(x, y) for x, y, _ in cells]
    order = hinge_order(flat)  # CPG position -> motor index
    pairs = coupled_pairs(flat)
    # Revolve's queries: keys of std::maps, so sorted and each asked once
    hinge_keys = {(*cells[m], 1, *cells[m], -1) for m in range(len(cells))}
    coupling_keys = {}
    for a, b in pairs:
        first, second = sorted((order[a], order[b]))  # motor order
        coupling_keys[(a, b)] = (*cells[first], 1, *cells[second], 1)
    cppn = CPPN(genome)
    answers = {key: cppn(key) for key in sorted(hinge_keys)}
    answers.update({key: cppn(key) for key in sorted(set(coupling_keys.values()))})
    samples = [answers[(*cells[m], 1, *cells[m], -1)] for m in order]
    for a, b in pairs:
        s = answers[coupling_keys[(a, b)]]
        samples.append(s if order[a] < order[b] else 1.0 - s)
    return samples


class BrainCPPNCPG(Brain):
    """Controller parameters (as `BrainCPG`'s), the genome's serialised text (``None``: the
    robot gets `revolve_initial_genome`) and the learner section."""

    TYPE = "cppn-cpg"
    CONTROLLER_TYPE = "cppn-cpg"
    GENOME_KEY: ClassVar[str] = "cppn"

    def __init__(
        self,
        controller: dict[str, Any] | None = None,
        genome: str | None = None,
        learner: dict[str, Any] | None = None,
        extra: dict[str, Any] | None = None,
    ):
        self.controller = dict(controller or {})
        self.genome = genome
        self.learner = dict(learner or {"type": "none"})
        self.extra = dict(extra or {})  # other sections (e.g. ``meta``), kept for saving

    @classmethod
    def parse(cls, data: Mapping[str, Any], path: str) -> BrainCPPNCPG:
        controller_yaml = data.get("controller") or {}
        if not isinstance(controller_yaml, Mapping):
            raise RobotError(f"{path}.controller: expected a mapping")
        genome = controller_yaml.get(cls.GENOME_KEY)
        if genome is not None:
            if not isinstance(genome, str):
                raise RobotError(
                    f"{path}.controller.{cls.GENOME_KEY}: expected a serialised multineat "
                    f"genome (text), got {type(genome).__name__}"
                )
            load_genome(genome, f"{path}.controller.{cls.GENOME_KEY}")
        rest = {k: v for k, v in controller_yaml.items() if k != cls.GENOME_KEY}
        cpg = BrainCPG.parse({**data, "controller": rest}, path)  # the same parameters
        controller = dict(cpg.controller)
        if "weights" in rest:  # Revolve ignores weights here; kept for saving
            controller["weights"] = list(cpg.weights)
        return cls(controller, genome, cpg.learner, cpg.extra)

    def parameter(self, name: str) -> Any:
        return self.controller.get(name, CPG_DEFAULTS[name])

    def genome_text(self, robot: RevolveBot | None = None) -> str:
        """The genome's text: the file's, or Revolve's starting genome for this robot."""
        if self.genome is not None:
            return self.genome
        return revolve_initial_genome(robot.id if robot is not None else 0)

    def cpg_weights(self, robot: RevolveBot) -> list[float]:
        """The robot's CPG weight vector as `BrainCPG` holds it (see `cppn_cpg_samples`)."""
        from ..modules import ActiveHingeModule

        robot.update_substrate()
        hinges = [m for m in robot.body.walk() if isinstance(m, ActiveHingeModule)]
        coordinates = [m.substrate_coordinates or (0, 0) for m in hinges]
        return cppn_cpg_samples(load_genome(self.genome_text(robot)), coordinates)

    def to_yaml(self) -> dict[str, Any]:
        controller = dict(self.controller)
        if self.genome is not None:
            controller[self.GENOME_KEY] = self.genome
        return {
            "type": self.TYPE,
            "learner": dict(self.learner),
            "controller": controller,
            **self.extra,
        }

    def learner_element(self) -> etree._Element:
        kind = str(self.learner.get("type", "none"))
        attrs = {k: v for k, v in self.learner.items() if k != "type"}
        return rv("learner", attrs, type="offline" if kind in ("none", "offline") else kind)

    def controller_element(self, robot: RevolveBot) -> etree._Element:
        values = {name: self.parameter(name) for name in CPG_DEFAULTS}
        extra = {
            k: clean_value(v)
            for k, v in self.controller.items()
            if k not in (*CPG_DEFAULTS, "weights")
        }
        controller = rv("controller", {**values, **extra}, type=self.CONTROLLER_TYPE)
        genome = rv("genome", type="CPPN")
        genome.text = self.genome_text(robot)
        controller.append(genome)
        return controller
