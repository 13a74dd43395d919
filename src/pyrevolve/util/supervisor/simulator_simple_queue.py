"""Revolve's ``SimulatorSimpleQueue`` (later Revolve versions): the same pool of simulators as
`SimulatorQueue` under the name those scripts import; one implementation."""

from .simulator_queue import SimulatorQueue as SimulatorSimpleQueue

__all__ = ["SimulatorSimpleQueue"]
