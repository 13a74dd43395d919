"""Revolve's `AnalyzerQueue`: checks bodies for self-intersections before they are simulated.

Revolve ran a pool of Gazebo "analyzer" simulators for this; here the body analyzer
(`pyrevolve.revolve_bot.analyzer.analyze`) answers from the geometry in this process, so the
queue has no simulators to start and its answers are ready at once. The API is Revolve's:
``queue = AnalyzerQueue(n_cores, settings, port_start); await queue.start()``, then
``collisions, bounding_box = await queue.test_robot(individual, conf)``, as `Population` does
when it is given one.
"""

from __future__ import annotations

import asyncio
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from ...revolve_bot.analyzer import BoundingBox

__all__ = ["AnalyzerQueue"]


class AnalyzerQueue:
    """``AnalyzerQueue(n_cores, settings, port_start=11345, simulator_cmd=None)``."""

    def __init__(
        self, n_cores: int, settings: Any, port_start: int = 11345, simulator_cmd: str | None = None
    ):
        if n_cores < 1:
            raise ValueError(f"n_cores must be at least 1, got {n_cores}")
        self.n_cores = n_cores
        self.settings = settings
        self.port_start = port_start
        self.simulator_cmd = simulator_cmd

    async def start(self) -> None:
        """Nothing to launch: the analysis runs in this process."""

    async def stop(self) -> None:
        """Nothing to stop."""

    def test_robot(
        self, individual: Any, conf: Any = None
    ) -> asyncio.Future[tuple[int, BoundingBox]]:
        """A future of ``(collisions, bounding_box)`` for the individual's body (its phenotype,
        developed if need be)."""
        if getattr(individual, "phenotype", None) is None and hasattr(individual, "develop"):
            individual.develop()
        from ...revolve_bot.analyzer import analyze

        robot = getattr(individual, "phenotype", individual)
        analysis = analyze(robot)
        future: asyncio.Future[tuple[int, BoundingBox]] = asyncio.get_running_loop().create_future()
        future.set_result((analysis.intersections, analysis.bounding_box))
        return future
