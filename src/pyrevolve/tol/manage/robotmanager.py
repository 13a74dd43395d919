"""Revolve's import path for the robot manager (one implementation: `pyrevolve.evolution`)."""

from ...evolution.robot_manager import RobotManager

__all__ = ["RobotManager"]
