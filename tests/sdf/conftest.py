"""Starts compiling the libsdformat oracle (test_libsdformat_oracle.py) as soon as collection
has selected a test that needs it: g++ then runs on a thread, about 6 s on one of CI's two
cores, while the tests before these run; the ``oracle`` fixture waits for it."""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path

import pytest

_folders: list[Path] = []


def pytest_collection_finish(session: pytest.Session) -> None:
    if session.config.option.collectonly:
        return
    modules = {
        item.module
        for item in session.items
        if isinstance(item, pytest.Function) and "oracle" in item.fixturenames
    }
    for module in modules:
        if hasattr(module, "start_build"):
            _folders.append(Path(tempfile.mkdtemp(prefix="sdformat_oracle-")))
            module.start_build(_folders[-1])


def pytest_sessionfinish(session: pytest.Session) -> None:
    for folder in _folders:
        shutil.rmtree(folder, ignore_errors=True)
