"""requirements.lock stays in sync with pyproject.toml, and the check says so when it is not."""

from __future__ import annotations

import importlib.util
import re
import subprocess
import sys
from pathlib import Path
from types import ModuleType

import pytest

ROOT = Path(__file__).resolve().parents[1]
LOCK = ROOT / "requirements.lock"
PYPROJECT = ROOT / "pyproject.toml"


@pytest.fixture(scope="module")
def lock_tool() -> ModuleType:
    spec = importlib.util.spec_from_file_location("lock_tool", ROOT / "tools" / "lock.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # dataclasses look their module up there
    spec.loader.exec_module(module)
    return module


def edited_pyproject(tmp_path: Path, old: str, new: str) -> Path:
    text = PYPROJECT.read_text()
    assert old in text
    path = tmp_path / "pyproject.toml"
    path.write_text(text.replace(old, new, 1))
    return path


def check(pyproject: Path, lock: Path = LOCK) -> subprocess.CompletedProcess[str]:
    command = [sys.executable, str(ROOT / "tools" / "lock.py"), "check"]
    command += ["--pyproject", str(pyproject), "--lock", str(lock)]
    return subprocess.run(command, capture_output=True, text=True, timeout=60)


def test_the_committed_lock_is_in_sync_with_hashes_for_every_pin(lock_tool: ModuleType) -> None:
    assert lock_tool.problems(PYPROJECT, LOCK) == []
    pins = {p.name: p for p in lock_tool.read_lock(LOCK.read_text())}
    assert {"mujoco", "numpy", "lxml", "pytest"} <= pins.keys()
    assert all(p.hashes > 0 for p in pins.values())
    assert "python tools/lock.py regenerate" in LOCK.read_text().splitlines()[1]


def test_a_new_dependency_without_a_regenerated_lock_fails_the_check(tmp_path: Path) -> None:
    pyproject = edited_pyproject(tmp_path, '"cma>=3.3,<5",', '"cma>=3.3,<5",\n    "scipy>=1.11",')
    result = check(pyproject)
    assert result.returncode == 1
    assert "asks for scipy>=1.11, which requirements.lock does not lock" in result.stderr
    assert "regenerate it with `pip install uv && python tools/lock.py regenerate`" in (
        result.stderr
    )
    assert check(PYPROJECT).returncode == 0


def test_a_raised_lower_bound_or_a_dropped_dependency_fails_the_check(tmp_path: Path) -> None:
    raised = edited_pyproject(tmp_path, '"cma>=3.3,<5",', '"cma>=99",')
    result = check(raised)
    assert result.returncode == 1
    assert re.search(r"pins cma==[\d.]+ but pyproject.toml asks for cma>=99", result.stderr)
    dropped = edited_pyproject(tmp_path, '    "cma>=3.3,<5",\n', "")
    result = check(dropped)
    assert result.returncode == 1
    assert "locks cma for pyproject.toml, which no longer asks for it" in result.stderr


def test_a_pin_without_hashes_fails_the_check(tmp_path: Path) -> None:
    lines = LOCK.read_text().splitlines(keepends=True)
    start = next(i for i, line in enumerate(lines) if line.startswith("cma=="))
    end = start + 1
    while lines[end].lstrip().startswith("--hash="):
        end += 1
    lock = tmp_path / "requirements.lock"
    lock.write_text("".join([*lines[:start], lines[start].split(" \\")[0] + "\n", *lines[end:]]))
    result = check(PYPROJECT, lock)
    assert result.returncode == 1 and "without a hash" in result.stderr


def test_a_missing_lock_fails_the_check(tmp_path: Path) -> None:
    result = check(PYPROJECT, tmp_path / "requirements.lock")
    assert result.returncode == 1 and "requirements.lock does not exist" in result.stderr


def test_installed_packages_are_compared_with_the_pins_for_this_platform(
    lock_tool: ModuleType, tmp_path: Path
) -> None:
    import numpy

    lock = tmp_path / "requirements.lock"
    lock.write_text(
        f"numpy=={numpy.__version__} \\\n    --hash=sha256:00\n"
        "pytest==0.0.1 \\\n    --hash=sha256:00\n"
        "not-installed-anywhere==1.0 ; sys_platform == 'no-such-platform' \\\n"
        "    --hash=sha256:00\n"
    )
    (found,) = lock_tool.installed_differences(lock)
    assert found.startswith("pytest ") and found.endswith("(locked 0.0.1)")


def test_the_optional_warp_extra_stays_out_of_the_lock(lock_tool: ModuleType) -> None:
    """MuJoCo Warp (``[warp]``) is an optional GPU backend whose results are not bitwise those
    of the CPU path anyway: the lock holds the set experiments reproduce with (the
    dependencies and the test extra), so the check neither needs nor wants it."""
    import tomllib

    extras = tomllib.loads(PYPROJECT.read_text())["project"]["optional-dependencies"]
    assert any(r.startswith("mujoco-warp") for r in extras["warp"])
    assert "warp" not in lock_tool.EXTRAS
    names = {r.name for r in lock_tool.project_requirements(PYPROJECT)}
    assert "mujoco-warp" not in names
    assert "mujoco-warp" not in {p.name for p in lock_tool.read_lock(LOCK.read_text())}


def test_every_dependency_stops_below_its_first_unverified_release(lock_tool: ModuleType) -> None:
    """README, "Versions and reproducibility": a release nobody has verified cannot reach a
    fresh install. MuJoCo (whose minor releases change the physics' last bits) stops below
    the next minor after the newest verified one, which the lock pins."""
    requirements = lock_tool.project_requirements(PYPROJECT)
    uncapped = [str(r) for r in requirements if not any(s.operator == "<" for s in r.specifier)]
    assert uncapped == []
    (mujoco,) = [r for r in requirements if r.name == "mujoco"]
    pins = {p.name: p for p in lock_tool.read_lock(LOCK.read_text())}
    locked = pins["mujoco"].version
    (cap,) = [s.version for s in mujoco.specifier if s.operator == "<"]
    assert cap == f"{locked.major}.{locked.minor + 1}"


def test_a_pin_past_a_cap_fails_the_check(tmp_path: Path) -> None:
    pins = re.search(r"^mujoco==(\d+)\.(\d+)", LOCK.read_text(), re.MULTILINE)
    assert pins is not None
    capped = f'"mujoco>=4.0.1,<{pins[1]}.{pins[2]}"'
    result = check(edited_pyproject(tmp_path, '"mujoco>=4.0.1,<4.3"', capped))
    assert result.returncode == 1
    assert re.search(r"pins mujoco==[\d.]+ but pyproject.toml asks for mujoco", result.stderr)
