"""The software record that travels with results, and the resume warning built from it."""

from __future__ import annotations

import platform

import mujoco
import numpy as np

import pyrevolve
from pyrevolve.software import (
    KEYS,
    describe,
    mujoco_instruction_set,
    resume_warning,
    software_versions,
)


def test_the_versions_are_this_interpreters() -> None:
    versions = software_versions()
    assert tuple(versions) == KEYS
    assert versions["python"] == platform.python_version()
    assert versions["mujoco"] == mujoco.__version__
    assert versions["numpy"] == np.__version__
    assert versions["pyrevolve"] == pyrevolve.__version__
    assert versions["mujoco_isa"] == mujoco_instruction_set(platform.machine())


def test_instruction_sets_by_machine() -> None:
    assert mujoco_instruction_set("x86_64") == mujoco_instruction_set("AMD64") == "x86-64 AVX"
    assert mujoco_instruction_set("arm64") == mujoco_instruction_set("aarch64") == "ARM64 NEON"
    assert mujoco_instruction_set("riscv64") == "riscv64"


def test_the_warning_names_both_sets_and_what_changed() -> None:
    current = software_versions()
    assert resume_warning("experiment 'x'", dict(current), current) is None
    old = {**current, "mujoco": "3.3.0", "mujoco_isa": "ARM64 NEON"}
    message = resume_warning("experiment 'x'", old, current)
    assert message is not None
    assert describe(old) in message and describe(current) in message
    assert "(mujoco, MuJoCo built for changed)" in message
    assert "will not be bitwise equal to an uninterrupted run" in message
    unknown = resume_warning("experiment 'x'", None, current)
    assert unknown is not None and "recorded no software versions" in unknown
