"""Robot brains as described in YAML: CPG, neural network, fixed angle (and kept-verbatim
descriptions of the types without a controller here)."""

from .base import RV_NS, Brain, UnsupportedBrain
from .cpg import BrainCPG
from .fixed_angle import BrainFixedAngle
from .neural_network import BrainNN

__all__ = ["RV_NS", "Brain", "BrainCPG", "BrainFixedAngle", "BrainNN", "UnsupportedBrain"]
