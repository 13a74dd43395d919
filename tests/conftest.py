"""Fixtures shared by the whole test suite."""

from __future__ import annotations

from pathlib import Path

import pytest

CORPUS = Path(__file__).parent / "data" / "sdf_models"


@pytest.fixture
def corpus() -> Path:
    """The SDF model corpus: models in ``<name>/``, worlds in ``worlds/``."""
    return CORPUS
