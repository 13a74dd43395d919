"""Utilities around experiments: Revolve's `Time`; `pyrevolve.util.supervisor` starts and stops
simulators."""

from .time import Time

__all__ = ["Time"]
