"""The software an experiment runs on, recorded beside its results.

A seeded experiment is bitwise reproducible only on the same software: MuJoCo documents that
results may differ between its versions, and numerical libraries pick different kernels per
version and instruction set. Experiments therefore record these versions when they start and
when they resume (`ExperimentStore`, `ExperimentManagement`), and warn when a resumed run
differs from the run it continues.
"""

from __future__ import annotations

import platform
import warnings
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from .errors import ReproducibilityWarning

__all__ = [
    "KEYS",
    "SoftwareSession",
    "describe",
    "differences",
    "resume_warning",
    "software_versions",
    "warn_on_resume",
]

KEYS = ("python", "pyrevolve", "mujoco", "numpy", "mujoco_isa")
"""What must match for a resumed run to continue bit for bit."""

_LABELS = {
    "python": "Python",
    "pyrevolve": "pyrevolve",
    "mujoco": "mujoco",
    "numpy": "numpy",
    "mujoco_isa": "MuJoCo built for",
}

# MuJoCo's released x86-64 binaries are built for AVX (its programming guide: "requires a
# processor with AVX"); its ARM64 binaries use NEON (the 4.1 SIMD layer's two CPU back ends).
_ISA = {
    "x86_64": "x86-64 AVX",
    "amd64": "x86-64 AVX",
    "arm64": "ARM64 NEON",
    "aarch64": "ARM64 NEON",
}


@dataclass(frozen=True)
class SoftwareSession:
    """The software one session of a run (its start or a resume) ran on, from generation
    ``from_generation`` on."""

    started: float
    from_generation: int
    versions: dict[str, str]

    def to_dict(self) -> dict[str, Any]:
        """As summary.json and software.json write it: flat, the versions beside the start."""
        return {"from_generation": self.from_generation, "started": self.started, **self.versions}


def mujoco_instruction_set(machine: str | None = None) -> str:
    """The instruction set this machine's MuJoCo binary is built for."""
    machine = (machine or platform.machine()).lower()
    return _ISA.get(machine, machine or "unknown")


def software_versions() -> dict[str, str]:
    """Python, pyrevolve, mujoco and numpy versions and MuJoCo's instruction set, here."""
    import mujoco
    import numpy

    from . import __version__

    return {
        "python": platform.python_version(),
        "pyrevolve": __version__,
        "mujoco": mujoco.__version__,
        "numpy": numpy.__version__,
        "mujoco_isa": mujoco_instruction_set(),
    }


def describe(versions: Mapping[str, str]) -> str:
    """``Python 3.11.7, pyrevolve 0.1.0, mujoco 4.1.0, numpy 2.4.6, MuJoCo built for x86-64
    AVX``."""
    return ", ".join(f"{_LABELS[k]} {versions.get(k, '?')}" for k in KEYS)


def differences(recorded: Mapping[str, str], current: Mapping[str, str]) -> list[str]:
    """The keys of `KEYS` whose values differ."""
    return [k for k in KEYS if recorded.get(k) != current.get(k)]


def resume_warning(
    what: str, recorded: Mapping[str, str] | None, current: Mapping[str, str]
) -> str | None:
    """The warning for resuming ``what`` (e.g. "experiment 'demo'") under ``current`` software
    after it ran under ``recorded`` (None: not recorded, an older pyrevolve wrote it), or None
    when they match."""
    consequence = "the part run now will not be bitwise equal to an uninterrupted run"
    if recorded is None:
        return (
            f"{what} recorded no software versions (written by an older pyrevolve); it resumes "
            f"with {describe(current)}, and if these differ from the original ones, {consequence}"
        )
    changed = differences(recorded, current)
    if not changed:
        return None
    names = ", ".join(_LABELS[k] for k in changed)
    return (
        f"{what} ran with {describe(recorded)}; it resumes with {describe(current)} "
        f"({names} changed): {consequence}"
    )


def warn_on_resume(
    what: str, recorded: Mapping[str, str] | None, current: Mapping[str, str]
) -> None:
    """Issue `resume_warning`'s message, if any, as a `ReproducibilityWarning` (the CLI prints
    it as a ``warning:`` line)."""
    message = resume_warning(what, recorded, current)
    if message:
        warnings.warn(message, ReproducibilityWarning, stacklevel=3)
