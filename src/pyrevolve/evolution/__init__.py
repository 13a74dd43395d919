"""Evaluating robots: the state window of a robot (`RobotManager`), behavioural `measures`
and Revolve's `fitness` functions. Pure Python and numpy: importing it does not load MuJoCo."""

from __future__ import annotations

from . import fitness, measures
from .measures import BehaviouralMeasurements
from .robot_manager import RobotManager

__all__ = ["BehaviouralMeasurements", "RobotManager", "fitness", "measures"]
