"""μ+λ survivor selection without fitness: ``len(old)`` survivors drawn at random.

tol-revolve's offline baseline (``offline_evolve.py`` with ``--disable-fitness`` and the
default ``--keep-parents``, as its thesis configuration ``input-15/baseline.conf`` ran it):
parents and children are shuffled and the first μ survive, so the population drifts without
selection pressure. The control a selection scheme is compared against.
"""

from __future__ import annotations

import random
from collections.abc import Callable, Sequence
from typing import TypeVar

from ..selection import default_rng

__all__ = ["random_population_management"]

T = TypeVar("T")


def random_population_management(
    old_individuals: Sequence[T],
    new_individuals: Sequence[T],
    selector: Callable[..., T] | None = None,
    rng: random.Random | None = None,
) -> list[T]:
    """``len(old)`` distinct individuals of old + new, chosen uniformly at random (Revolve's
    ``random.shuffle`` of both, cut to the population size); fitness plays no part.
    ``selector`` is accepted for the population's call shape and unused; ``rng`` as in
    `pyrevolve.evolution.selection`."""
    pool = [*old_individuals, *new_individuals]
    default_rng(rng).shuffle(pool)
    return pool[: len(old_individuals)]
