"""Helpers shared by the benchmarks: a 20-link test model and robust timing."""

from __future__ import annotations

import os
import statistics
import time
from collections.abc import Callable
from typing import Any

from pyrevolve.SDF import elements as E
from pyrevolve.SDF.math import Vector3


def chain_model(links: int = 20, name: str = "chain") -> E.Model:
    """A snake of ``links`` boxes joined by damped revolute joints, lying on the ground."""
    length = 0.1
    parts = []
    joints = []
    for i in range(links):
        parts.append(
            E.Link(
                name=f"link{i}",
                pose=E.FramedPose(i * length, 0, 0.03),
                inertial=E.Inertial(mass=0.1, inertia=E.Inertia(1e-4, 1e-4, 1e-4)),
                collisions=(E.Collision("c", E.Box(Vector3(length * 0.9, 0.05, 0.05))),),
                visuals=(E.Visual("v", E.Box(Vector3(length * 0.9, 0.05, 0.05))),),
            )
        )
        if i:
            axis = Vector3(0, 0, 1) if i % 2 else Vector3(0, 1, 0)
            joints.append(
                E.Joint(
                    name=f"joint{i}",
                    type="revolute",
                    parent=f"link{i - 1}",
                    child=f"link{i}",
                    pose=E.FramedPose(-length / 2, 0, 0),
                    axis=E.JointAxis(xyz=axis, lower=-0.8, upper=0.8, damping=0.01),
                )
            )
    return E.Model(
        name=name, pose=E.FramedPose(0, 0, 0.0), links=tuple(parts), joints=tuple(joints)
    )


def best_of(fn: Callable[[], object], repeat: int = 5) -> float:
    """The fastest of ``repeat`` runs in CPU seconds (process time, the least disturbed by
    other jobs on the machine)."""
    times = []
    for _ in range(repeat):
        start = time.process_time()
        fn()
        times.append(time.process_time() - start)
    return min(times)


def cpu_name() -> str:
    """The processor's model name (``/proc/cpuinfo``), or the platform's word for it."""
    import platform

    try:
        with open("/proc/cpuinfo") as info:
            for line in info:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def machine_note() -> str:
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    return f"{os.cpu_count()} cores, load average {load:.2f} at start"


class StealMeter:
    """The share of this machine's CPU time the hypervisor gave to other guests (``steal`` in
    /proc/stat) while the block ran: parallel timings on a shared 2-core VM swing with it."""

    def __init__(self) -> None:
        self.fraction = float("nan")

    @staticmethod
    def _ticks() -> tuple[int, int] | None:
        try:
            with open("/proc/stat") as stat:
                fields = [int(v) for v in stat.readline().split()[1:]]
        except (OSError, ValueError):
            return None
        return (fields[7] if len(fields) > 7 else 0), sum(fields)

    def __enter__(self) -> StealMeter:
        self._start = self._ticks()
        return self

    def __exit__(self, *exc: object) -> None:
        end = self._ticks()
        if self._start is not None and end is not None and end[1] > self._start[1]:
            self.fraction = (end[0] - self._start[0]) / (end[1] - self._start[1])

    def __str__(self) -> str:
        return f"{100 * self.fraction:.1f} % of CPU time stolen by other guests"


class OtherLoad:
    """How many cores other processes kept busy, on average, while the block ran: the busy CPU
    time of /proc/stat less that of this process and its descendants (threads, workers, and
    the children they reaped), over the wall time. On a shared machine a parallel timing is
    only as good as this is small."""

    def __init__(self) -> None:
        self.cores = float("nan")

    @staticmethod
    def _sample() -> tuple[float, int, int]:
        with open("/proc/stat") as stat:
            f = [int(v) for v in stat.readline().split()[1:8]]
        busy = f[0] + f[1] + f[2] + f[5] + f[6]  # user, nice, system, irq, softirq
        parents: dict[int, int] = {}
        times: dict[int, int] = {}
        for entry in os.listdir("/proc"):
            if entry.isdigit():
                try:
                    with open(f"/proc/{entry}/stat") as stat:
                        fields = stat.read().rpartition(")")[2].split()
                except OSError:  # gone meanwhile
                    continue
                parents[int(entry)] = int(fields[1])
                times[int(entry)] = sum(int(v) for v in fields[11:15])  # u/s time, children's
        ours, tree = 0, [os.getpid()]
        while tree:
            pid = tree.pop()
            ours += times.get(pid, 0)
            tree += [child for child, parent in parents.items() if parent == pid]
        return time.monotonic(), busy, ours

    def __enter__(self) -> OtherLoad:
        self._start = self._sample()
        return self

    def __exit__(self, *exc: object) -> None:
        end = self._sample()
        ticks = os.sysconf("SC_CLK_TCK")
        wall = end[0] - self._start[0]
        if wall > 0:
            others = (end[1] - self._start[1]) - (end[2] - self._start[2])
            self.cores = max(0.0, others / ticks / wall)


QUIET = 0.25  # cores: a round with less other load than this counts as quiet


def ratio_line(label: str, top: list[float], bottom: list[float], others: list[float]) -> str:
    """The median of the per-round ratios top / bottom, each round's, and the median over the
    quiet rounds (`OtherLoad` below `QUIET` cores), which a shared machine may not give."""
    ratios = [a / b for a, b in zip(top, bottom, strict=True)]
    quiet = [r for r, load in zip(ratios, others, strict=True) if load < QUIET]
    line = f"{label}: median {statistics.median(ratios):.3f} (rounds "
    line += ", ".join(f"{r:.3f}" for r in ratios)
    line += f"; quiet rounds: {len(quiet)}"
    return line + (f", median {statistics.median(quiet):.3f})" if quiet else ")")


def replayable_controls(world: Any, seconds: float, rate: float) -> tuple[Any, Any]:
    """Run ``world`` for ``seconds`` and return (its initial full-physics state, the control of
    every step), recorded at each of its controllers' ticks (``rate`` Hz): what
    ``mujoco.rollout`` needs to replay the same walking physics without our controllers."""
    import mujoco
    import numpy as np

    model = world.model
    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
    state = np.empty(mujoco.mj_stateSize(model, spec))
    mujoco.mj_getState(model, world.data, state, spec)
    ticks: list[tuple[int, Any]] = []

    def record(w: Any) -> None:  # registered after the controllers: sees the new ctrl
        ticks.append((round(w.time / w.timestep), w.data.ctrl.copy()))

    world.add_callback(record, 1.0 / rate)
    world.run_for(seconds)
    control = np.zeros((round(seconds / model.opt.timestep), model.nu))
    for step, ctrl in ticks:
        control[step:] = ctrl
    return state, control
