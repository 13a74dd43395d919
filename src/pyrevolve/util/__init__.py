"""Utilities around experiments; `pyrevolve.util.supervisor` starts and stops simulators."""
