"""Revolve's import path for the behavioural measures (``from pyrevolve.tol.manage import
measures``); one implementation: `pyrevolve.evolution.measures`."""

from ...evolution.measures import *  # noqa: F403 (this module is that one under Revolve's name)
from ...evolution.measures import __all__  # noqa: F401
