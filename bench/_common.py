"""Helpers shared by the benchmarks: a 20-link test model and robust timing."""

from __future__ import annotations

import os
import time
from collections.abc import Callable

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


def machine_note() -> str:
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    return f"{os.cpu_count()} cores, load average {load:.2f} at start"
