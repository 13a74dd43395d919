"""The ``cppn-cpg`` brain in the simulation: the CPPN gives the CPG weights once, when the
robot is built, and from then on the brain is a `CPGBrain` that drives each motor from its
oscillator's B neuron (Revolve's DifferentialCPPNCPG,
cpprevolve/revolve/gazebo/brains/DifferentialCPPNCPG.cpp, on the refactored
brains/controller/DifferentialCPG.cpp; the CPPN queries and the B neuron are described in
`pyrevolve.revolve_bot.brain.cppn_cpg`)."""

from __future__ import annotations

import copy

from lxml import etree

from ..brain.base import RV
from ..brain.cppn_cpg import (
    OUTPUT_NEURON,
    cppn_cpg_samples,
    load_genome,
    revolve_initial_genome,
)
from ..modules import RobotError
from .brains import CPGBrain, servomotor_coordinates

__all__ = ["cppn_cpg_brain"]


def cppn_cpg_brain(
    controller: etree._Element, config: etree._Element, *, seed: int = 0, robot_id: str = ""
) -> CPGBrain:
    """The `CPGBrain` of an ``rv:controller type="cppn-cpg"``: the genome from its
    ``rv:genome`` (Revolve's starting genome for ``robot_id`` when there is none), the
    parameters from its attributes, the motors' coordinates from ``config``; the motors
    follow the B neurons (`OUTPUT_NEURON`)."""
    genome_el = controller.find(f"{RV}genome")
    text = (genome_el.text or "") if genome_el is not None else revolve_initial_genome(robot_id)
    where = f"robot '{robot_id}' rv:genome" if robot_id else "rv:genome"
    if genome_el is not None and genome_el.get("type", "CPPN") != "CPPN":
        raise RobotError(f"{where}: type {genome_el.get('type')!r}, expected 'CPPN'")
    cells = servomotor_coordinates(config)
    samples = cppn_cpg_samples(load_genome(text, where), cells)
    # the parameters are read as for a cpg controller; the weights are the CPPN's (repr: exact)
    cpg = copy.deepcopy(controller)
    cpg.set("weights", ";".join(repr(float(s)) for s in samples))
    return CPGBrain.from_element(
        cpg, [(x, y) for x, y, _ in cells], seed=seed, output_neuron=OUTPUT_NEURON
    )
