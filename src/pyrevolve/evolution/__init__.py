"""Evolving robots: the state window of a robot (`RobotManager`), behavioural `measures`,
Revolve's `fitness` functions, and Revolve's population API (`Individual`, `Population`,
selection and population management). Importing it does not load MuJoCo."""

from __future__ import annotations

from . import fitness, measures
from .individual import Individual
from .measures import BehaviouralMeasurements
from .pop_management.generational import generational_population_management
from .pop_management.steady_state import steady_state_population_management
from .population import BatchEvaluator, Population, PopulationConfig
from .robot_manager import RobotManager
from .selection import multiple_selection, tournament_selection

__all__ = [
    "BatchEvaluator",
    "BehaviouralMeasurements",
    "Individual",
    "Population",
    "PopulationConfig",
    "RobotManager",
    "fitness",
    "generational_population_management",
    "measures",
    "multiple_selection",
    "steady_state_population_management",
    "tournament_selection",
]
