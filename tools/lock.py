"""The lock file (requirements.lock): regenerate it from pyproject.toml, or check it is in sync.

    python tools/lock.py regenerate   # uv pip compile, keeping the pins that still fit
    python tools/lock.py regenerate --upgrade   # ... taking the newest versions in range
    python tools/lock.py check        # offline: exit 1, saying how to regenerate, if out of sync
    python tools/lock.py installed    # exit 1 if this interpreter's packages are not the locked
                                      # ones (CI then also tests the locked set)

requirements.lock holds the exact versions, with hashes, of the set CI tested, for every
platform (``uv pip compile --universal``). Installing it reproduces an experiment bit for bit:

    pip install --require-hashes -r requirements.lock && pip install --no-deps -e .

"In sync" means: the packages the lock says pyproject.toml asks for are exactly the project's
dependencies and test extras, every pin satisfies its range in pyproject.toml, and every pin
has hashes. The check needs no network, so it cannot fail because a registry changed.
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import tomllib
from dataclasses import dataclass
from pathlib import Path

from packaging.requirements import InvalidRequirement, Requirement
from packaging.utils import canonicalize_name
from packaging.version import Version

ROOT = Path(__file__).resolve().parents[1]
EXTRAS = ("test",)
REGENERATE = "python tools/lock.py regenerate"
PROJECT_SOURCE = "(pyproject.toml)"  # how uv's "# via" annotation names the project


def compile_command(pyproject: Path, lock: Path) -> list[str]:
    """uv's command that writes ``lock`` from ``pyproject``, seeded by the pins already there."""
    extras = [arg for extra in EXTRAS for arg in ("--extra", extra)]
    return [
        "pip",
        "compile",
        "--quiet",
        str(pyproject),
        *extras,
        "--universal",
        "--python-version",
        "3.11",
        "--generate-hashes",
        "--custom-compile-command",
        REGENERATE,
        "-o",
        str(lock),
    ]


@dataclass(frozen=True)
class Pin:
    """One ``name==version ; marker`` entry of the lock, its hashes and who asked for it."""

    name: str
    version: Version
    marker: str
    hashes: int
    via: tuple[str, ...]


def read_lock(text: str) -> list[Pin]:
    """The entries of a pip-compile-style lock (uv's default annotation style)."""
    pins: list[Pin] = []
    current: dict | None = None
    in_via = False

    def finish() -> None:
        if current is not None:
            pins.append(Pin(**{**current, "via": tuple(current["via"])}))

    for raw in text.splitlines():
        line = raw.strip()
        if not line:
            continue
        if not raw.startswith((" ", "\t")) and not line.startswith("#"):
            finish()
            requirement = Requirement(line.removesuffix("\\").strip())
            (spec,) = requirement.specifier  # a lock pins with exactly one ==
            current = {
                "name": canonicalize_name(requirement.name),
                "version": Version(spec.version),
                "marker": str(requirement.marker or ""),
                "hashes": 0,
                "via": [],
            }
            in_via = False
        elif current is not None and line.startswith("--hash="):
            current["hashes"] += 1
        elif current is not None and line.startswith("# via"):
            rest = line.removeprefix("# via").strip()
            in_via = not rest
            if rest:
                current["via"].append(rest)
        elif current is not None and in_via and line.startswith("#"):
            current["via"].append(line.removeprefix("#").strip())
    finish()
    return pins


def project_requirements(pyproject: Path) -> list[Requirement]:
    project = tomllib.loads(pyproject.read_text())["project"]
    texts = list(project.get("dependencies", []))
    for extra in EXTRAS:
        texts += project.get("optional-dependencies", {}).get(extra, [])
    return [Requirement(t) for t in texts]


def problems(pyproject: Path, lock: Path) -> list[str]:
    """What makes ``lock`` out of sync with ``pyproject`` (nothing: in sync)."""
    if not lock.is_file():
        return [f"{lock.name} does not exist"]
    try:
        pins = read_lock(lock.read_text())
    except (InvalidRequirement, ValueError) as exc:
        return [f"{lock.name} cannot be read: {exc}"]
    wanted = {canonicalize_name(r.name): r for r in project_requirements(pyproject)}
    direct = {p.name for p in pins if any(v.endswith(PROJECT_SOURCE) for v in p.via)}
    found: list[str] = []
    for name in sorted(wanted.keys() - direct):
        found.append(f"{pyproject.name} asks for {wanted[name]}, which {lock.name} does not lock")
    for name in sorted(direct - wanted.keys()):
        found.append(f"{lock.name} locks {name} for {pyproject.name}, which no longer asks for it")
    for pin in pins:
        requirement = wanted.get(pin.name)
        if requirement is not None and pin.version not in requirement.specifier:
            found.append(
                f"{lock.name} pins {pin.name}=={pin.version} but {pyproject.name} asks for "
                f"{requirement}"
            )
        if pin.hashes == 0:
            found.append(f"{lock.name} pins {pin.name}=={pin.version} without a hash")
    return found


def installed_differences(lock: Path) -> list[str]:
    """The locked packages (for this interpreter and platform) installed here at another
    version, or not at all."""
    from importlib import metadata

    from packaging.markers import Marker

    installed = {
        canonicalize_name(d.metadata["Name"]): Version(d.version) for d in metadata.distributions()
    }
    found = []
    for pin in read_lock(lock.read_text()):
        if pin.marker and not Marker(pin.marker).evaluate():
            continue
        here = installed.get(pin.name)
        if here != pin.version:
            found.append(f"{pin.name} {here or 'missing'} (locked {pin.version})")
    return found


def check(pyproject: Path, lock: Path) -> int:
    found = problems(pyproject, lock)
    if not found:
        print(f"{lock.name} is in sync with {pyproject.name}")
        return 0
    for problem in found:
        print(f"error: {problem}", file=sys.stderr)
    print(
        f"error: {lock.name} is out of sync with {pyproject.name}; regenerate it with "
        f"`pip install uv && {REGENERATE}` and commit both files",
        file=sys.stderr,
    )
    return 1


def regenerate(pyproject: Path, lock: Path, *, upgrade: bool = False) -> int:
    """Run uv (from PATH, or the ``uv`` Python package) to rewrite the lock; ``upgrade``
    drops the current pins, taking the newest versions pyproject.toml's ranges allow."""
    uv = shutil.which("uv")
    prefix = [uv] if uv else [sys.executable, "-m", "uv"]
    command = [*prefix, *compile_command(pyproject.relative_to(ROOT), lock.relative_to(ROOT))]
    if upgrade:
        command.append("--upgrade")
    return subprocess.run(command, cwd=ROOT).returncode


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("action", choices=["check", "regenerate", "installed"])
    parser.add_argument("--pyproject", type=Path, default=ROOT / "pyproject.toml")
    parser.add_argument("--lock", type=Path, default=ROOT / "requirements.lock")
    parser.add_argument(
        "--upgrade", action="store_true", help="regenerate: the newest versions in range"
    )
    args = parser.parse_args(argv)
    pyproject, lock = args.pyproject.resolve(), args.lock.resolve()
    if args.action == "check":
        return check(pyproject, lock)
    if args.action == "installed":
        found = installed_differences(lock)
        print(
            f"installed here, other than {lock.name}: {', '.join(found)}"
            if found
            else f"the packages installed here are the ones {lock.name} pins"
        )
        return 1 if found else 0
    return regenerate(pyproject, lock, upgrade=args.upgrade)


if __name__ == "__main__":
    sys.exit(main())
