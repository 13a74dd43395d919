"""Robot brains as described in YAML: CPG, neural network, fixed angle (and kept-verbatim
descriptions of the types without a controller here)."""

from .base import RV_NS, Brain, UnsupportedBrain
from .bo_cpg import BrainCPGBO
from .cpg import BrainCPG
from .cppn_cpg import BrainCPPNCPG
from .fixed_angle import BrainFixedAngle
from .neural_network import BrainNN
from .rlpower_splines import BrainRLPowerSplines

__all__ = [
    "RV_NS",
    "Brain",
    "BrainCPG",
    "BrainCPGBO",
    "BrainCPPNCPG",
    "BrainFixedAngle",
    "BrainNN",
    "BrainRLPowerSplines",
    "UnsupportedBrain",
]
