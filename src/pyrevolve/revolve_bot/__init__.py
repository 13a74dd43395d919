"""Revolve robots: modules, the YAML format, the SDF builder, brains and their controllers."""

from .brain import Brain, BrainCPG, BrainFixedAngle, BrainNN, UnsupportedBrain
from .modules import (
    ActiveHingeModule,
    BrickModule,
    BrickSensorModule,
    CoreModule,
    RevolveModule,
    RobotError,
    TouchSensorModule,
)
from .revolve_bot import RevolveBot

__all__ = [
    "ActiveHingeModule",
    "Brain",
    "BrainCPG",
    "BrainFixedAngle",
    "BrainNN",
    "BrickModule",
    "BrickSensorModule",
    "CoreModule",
    "RevolveBot",
    "RevolveModule",
    "RobotError",
    "TouchSensorModule",
    "UnsupportedBrain",
]
