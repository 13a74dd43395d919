"""Named random streams: every random choice in an experiment draws from its own stream.

A stream is derived from the experiment's seed and a few *keys* that name what it is for and
whom it concerns, e.g. ``rng_for(seed, "mutation", child_id)``. The derivation is a SHA-256
of a canonical encoding of ``(seed, *keys)`` (never Python's salted ``hash()``), so the same
seed and keys give the same numbers in every process, on every machine, in any order and after
a restart. Nothing here keeps global state between calls except the optional *ambient* stream
below, which lives only for the duration of a ``with using_rng(...)`` block.

Streams used by the population (`pyrevolve.evolution.population`):

==============================================  =============================================
``rng_for(seed, "genotype", robot_id)``          a new random genotype
``rng_for(seed, "parents", child_id)``           choosing a child's parents (crossover on)
``rng_for(seed, "selection", child_id)``         choosing the one parent (crossover off)
``rng_for(seed, "crossover", child_id)``         the crossover of a child
``rng_for(seed, "mutation", child_id)``          the mutation of a child
``rng_for(seed, "survivors", generation)``       survivor selection after a generation
``rng_for(seed, "weight", genotype_id, key)``    a CPG weight a genotype does not store yet
==============================================  =============================================

The ambient stream exists for Revolve-style callables that take no ``rng`` argument, such as
``parent_selection = lambda individuals: multiple_selection(individuals, 2,
tournament_selection)``: `call_with_rng` passes ``rng=`` to a callable that accepts it and
also makes it the ambient stream while the call runs, and the functions of this project that
got no ``rng`` use the ambient stream before falling back to their documented default.
"""

from __future__ import annotations

import functools
import hashlib
import inspect
import operator
import random
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from contextvars import ContextVar
from typing import Any, TypeVar

import numpy as np

__all__ = [
    "accepts_keyword",
    "call_with_rng",
    "current_rng",
    "numpy_rng_for",
    "resolve_rng",
    "rng_for",
    "seed_for",
    "using_rng",
]

T = TypeVar("T")

_AMBIENT: ContextVar[random.Random | None] = ContextVar("pyrevolve_ambient_rng", default=None)


def _encode(value: Any) -> str:
    """A canonical, type-tagged text for a key (``5`` and ``"5"`` differ on purpose)."""
    if value is None:
        return "n"
    if isinstance(value, bool):
        return "b1" if value else "b0"
    if isinstance(value, str):
        return f"s{len(value)}:{value}"
    if isinstance(value, float):
        return f"f{value.hex()}"
    if isinstance(value, tuple | list):
        return "t(" + ",".join(_encode(v) for v in value) + ")"
    try:
        return f"i{operator.index(value)}"  # int and numpy integers
    except TypeError:
        raise TypeError(
            f"a random-stream key must be a str, int, float, bool, None or a tuple of those, "
            f"not {type(value).__name__} ({value!r})"
        ) from None


def seed_for(seed: int, *keys: Any) -> int:
    """The 128-bit integer seed of stream ``(seed, *keys)``."""
    text = _encode((operator.index(seed), *keys))
    return int.from_bytes(hashlib.sha256(text.encode()).digest()[:16], "big")


def rng_for(seed: int, *keys: Any) -> random.Random:
    """A fresh `random.Random` for stream ``(seed, *keys)``; equal arguments, equal numbers."""
    return random.Random(seed_for(seed, *keys))


def numpy_rng_for(seed: int, *keys: Any) -> np.random.Generator:
    """A fresh numpy ``Generator`` (PCG64) for stream ``(seed, *keys)``."""
    return np.random.default_rng(seed_for(seed, *keys))


def current_rng() -> random.Random | None:
    """The ambient stream set by `using_rng` / `call_with_rng`, or None outside one."""
    return _AMBIENT.get()


@contextmanager
def using_rng(rng: random.Random) -> Iterator[random.Random]:
    """Make ``rng`` the ambient stream inside the block (per thread and asyncio task)."""
    token = _AMBIENT.set(rng)
    try:
        yield rng
    finally:
        _AMBIENT.reset(token)


def resolve_rng(rng: random.Random | None, seed: int = 0, *keys: Any) -> random.Random:
    """``rng`` if given, else the ambient stream, else ``rng_for(seed, *keys)``."""
    if rng is not None:
        return rng
    ambient = _AMBIENT.get()
    return ambient if ambient is not None else rng_for(seed, *keys)


@functools.lru_cache(maxsize=512)
def _accepts(fn: Callable[..., Any], name: str) -> bool:
    try:
        parameters = inspect.signature(fn).parameters.values()
    except (TypeError, ValueError):
        return False
    for p in parameters:
        if p.kind is inspect.Parameter.VAR_KEYWORD:
            return True
        if p.name == name and p.kind is not inspect.Parameter.POSITIONAL_ONLY:
            return True
    return False


def accepts_keyword(fn: Callable[..., Any], name: str) -> bool:
    """Whether ``fn`` can be called with keyword argument ``name``."""
    try:
        return _accepts(fn, name)
    except TypeError:  # an unhashable callable
        return _accepts.__wrapped__(fn, name)


def call_with_rng(fn: Callable[..., T], *args: Any, rng: random.Random, **kwargs: Any) -> T:
    """``fn(*args, **kwargs)`` with ``rng=rng`` when ``fn`` accepts it, and with ``rng`` as
    the ambient stream while it runs (for callables that do not)."""
    if accepts_keyword(fn, "rng"):
        kwargs["rng"] = rng
    with using_rng(rng):
        return fn(*args, **kwargs)
