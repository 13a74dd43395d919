"""Simulator processes: `DynamicSimSupervisor` launches, watches, restarts and stops one;
`SimulatorQueue` (alias `SimulatorSimpleQueue`) evaluates robots on a pool of them;
`AnalyzerQueue` checks bodies for self-intersections."""

from .analyzer_queue import AnalyzerQueue
from .simulator_queue import SimulatorQueue
from .simulator_simple_queue import SimulatorSimpleQueue
from .supervisor_multi import DynamicSimSupervisor, stop_all, stop_all_sync

__all__ = [
    "AnalyzerQueue",
    "DynamicSimSupervisor",
    "SimulatorQueue",
    "SimulatorSimpleQueue",
    "stop_all",
    "stop_all_sync",
]
