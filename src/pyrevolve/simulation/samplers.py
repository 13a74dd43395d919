"""Pose samples that the compiled step loop takes itself: `World.add_sampler`.

An evaluation or an arena reads every robot's pose (and its ground contacts) a few times a
second. As a Python callback, each sample ends the compiled loop (`compiled_ticks`), and the
sample and the loop's restart cost more than the physics between them. A `PoseSampler` says
what it reads, so the loop reads it (``mj_kinematics``, ``mj_collision``, the canonical
bodies' poses, the contact counts: the calls and values of the Python path) into a
`SampleBuffer` and goes on; the rows reach the sampler's function in time order when the loop
stops, before any other callback runs and before `World.step` returns.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING

import numpy as np

from ..SDF.math import Pose

if TYPE_CHECKING:
    from .world import World

__all__ = ["PoseSampler", "SampleBuffer", "SampleFn"]

SampleFn = Callable[[float, list[Pose], list[int] | None], None]
ROWS = 256  # samples kept per call of the loop before it stops to hand them over


class PoseSampler:
    """``fn(time, poses, contacts)`` at each sample: the models' poses (`World.model_poses`)
    and, with ``contacts``, their contact counts (`World.contact_count`), else None. ``fn``
    records what it is given; it must not change the world, since it may run later than the
    sample (its time is ``time``)."""

    __slots__ = ("contacts", "fn", "names")

    def __init__(self, names: Sequence[str], fn: SampleFn, *, contacts: bool = False):
        self.names, self.fn, self.contacts = list(names), fn, contacts

    def __call__(self, world: World) -> None:
        """The sample in Python (a world stepping without the compiled loop)."""
        poses = world.model_poses(self.names)
        counts = [world.contact_count(n) for n in self.names] if self.contacts else None
        self.fn(world.time, poses, counts)


class SampleBuffer:
    """The compiled loop's arrays for a set of samplers on one compiled model: each sampled
    model's canonical body and model index, and rows for the samples it takes."""

    __slots__ = (
        "bodies",
        "body_model",
        "body_start",
        "contacts",
        "counts",
        "geom_model",
        "key",
        "period",
        "pose",
        "samplers",
        "time",
        "value",
    )

    def __init__(self, world: World, key: list[object], samplers: list[tuple[float, PoseSampler]]):
        self.key = key
        self.samplers = [sampler for _, sampler in samplers]
        self.period = np.array([period for period, _ in samplers])
        names = [name for sampler in self.samplers for name in sampler.names]
        for name in names:
            world.record(name)  # raises: no such model (deleted since)
        self.body_start = np.cumsum([0, *(len(s.names) for s in self.samplers)], dtype=np.int64)
        self.bodies = np.array([world._canonical_ids.get(n, 0) for n in names], dtype=np.int64)
        self.body_model = np.array([world._model_index[n] for n in names], dtype=np.int64)
        self.contacts = np.array([s.contacts for s in self.samplers], dtype=np.bool_)
        self.geom_model = np.array(world._geom_model, dtype=np.int64)
        self.counts = np.zeros(max(world._model_index.values(), default=0) + 1, dtype=np.int64)
        self.time = np.zeros((len(self.samplers), ROWS))
        self.pose = np.zeros((len(names), ROWS, 7))
        self.value = np.zeros((len(names), ROWS), dtype=np.int64)

    def deliver(self, world: World, rows: list[int], order: list[int]) -> None:
        """Hand each sampler its ``rows`` samples, all samplers' in time order (ties in
        ``order``, the callbacks' order)."""
        samples = []
        for s, (sampler, count) in enumerate(zip(self.samplers, rows, strict=True)):
            if not count:
                continue
            first, last = int(self.body_start[s]), int(self.body_start[s + 1])
            times = self.time[s, :count].tolist()
            poses = self.pose[first:last, :count].tolist()
            counts = self.value[first:last, :count].tolist() if sampler.contacts else None
            for row, time in enumerate(times):
                samples.append((time, order[s], sampler, poses, counts, row))
        if len(self.samplers) > 1:
            samples.sort(key=lambda sample: (sample[0], sample[1]))
        for time, _, sampler, poses, counts, row in samples:
            at = [(p[row][:3], p[row][3:]) for p in poses]
            sampler.fn(
                time,
                world._poses_from(sampler.names, at),
                [c[row] for c in counts] if counts is not None else None,
            )
