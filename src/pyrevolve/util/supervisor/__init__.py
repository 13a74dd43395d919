"""Simulator processes: `DynamicSimSupervisor` launches, watches, restarts and stops one;
`SimulatorQueue` evaluates robots on a pool of them."""

from .simulator_queue import SimulatorQueue
from .supervisor_multi import DynamicSimSupervisor, stop_all, stop_all_sync

__all__ = ["DynamicSimSupervisor", "SimulatorQueue", "stop_all", "stop_all_sync"]
