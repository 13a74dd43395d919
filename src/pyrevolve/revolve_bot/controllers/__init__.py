"""What runs a Revolve robot in the simulation: the controller plugin and the brains."""

from .brains import CPGBrain, FixedOutputBrain, NeuralNetworkBrain, RuntimeBrain, oscillator
from .robot_controller import RobotController

__all__ = [
    "CPGBrain",
    "FixedOutputBrain",
    "NeuralNetworkBrain",
    "RobotController",
    "RuntimeBrain",
    "oscillator",
]
