"""Shared test setup. Importing pyrevolve first lets it pick a headless OpenGL backend
(MUJOCO_GL=egl/osmesa) before any test module imports mujoco."""

from __future__ import annotations

from pathlib import Path

import pytest

import pyrevolve  # noqa: F401  (must precede `import mujoco`)

CORPUS = Path(__file__).parent / "data" / "sdf_models"


@pytest.fixture
def corpus() -> Path:
    """The SDF model corpus (a model path: ``model://NAME`` resolves to ``CORPUS/NAME``)."""
    return CORPUS
