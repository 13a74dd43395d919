"""libsdformat as a test oracle: our parser gives the same verdict and the same poses.

For every ``.sdf``/``.world`` file under tests/data (the Gazebo corpus in ``sdf_models`` and
the feature/validation cases in ``sdf_semantics``), the reference C++ parser, libsdformat 12
(tests/sdf/oracle/sdformat_oracle.cc, built once per session), and ours must agree:

* the same verdict: accepted or rejected. Ours rejects when `parse_file` (with
  ``validate=False``) raises `SDFError` or `validate` reports a problem;
* when both accept, the same set of (kind, scope) names, each with the same pose within
  1e-9 m and 1e-9 rad (see `resolved_poses` for the scoping).

libsdformat 12 reads SDF up to 1.9: files whose ``<sdf version>`` is newer are not
parametrized at all (it would load them unconverted and its verdict would mean nothing).
SDF 1.2 files (``<gazebo version="1.2">``) are rejected by both, so they stay in.

`DEPARTURES` lists the files where we disagree on purpose. Each names a substring of
libsdformat's error: the substring must occur in its diagnostics and every error it reports
must contain it, apart from the generic lines (`FOLLOW_ON`) that libsdformat wraps around any
error, so a departure cannot hide a second reason. `ACCEPTED_SINCE` lists files that a later
libsdformat 12 release accepts, as the spec does: against an older oracle they are departures
of the same kind, against that release or newer they are compared in full.

Needs g++, pkg-config and libsdformat 12 (``apt-get install libsdformat-dev g++``). Without them
the tests skip, unless ``REVOLVE_REQUIRE_SDFORMAT_ORACLE=1`` (set in CI): then they fail.
"""

from __future__ import annotations

import hashlib
import math
import os
import re
import shutil
import subprocess
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import pytest

from pyrevolve.errors import SDFError
from pyrevolve.SDF import parse_file, resolved_poses, validate

DATA = Path(__file__).resolve().parents[1] / "data"
ORACLE_SOURCE = Path(__file__).resolve().parent / "oracle" / "sdformat_oracle.cc"
MODEL_DIRS = (DATA / "sdf_models", DATA / "sdf_semantics" / "models")
NEWEST_VERSION = (1, 9)  # libsdformat 12
TOLERANCE = 1e-9  # metres, radians
REQUIRE = "REVOLVE_REQUIRE_SDFORMAT_ORACLE"
INSTALL = "apt-get install libsdformat-dev g++"

_INERTIA = (
    "Gazebo classic loads models with invalid inertia; we correct the inertia and warn, "
    "libsdformat 12 rejects them"
)
_MU = (
    "Gazebo classic reads a negative friction coefficient mu as infinite friction; "
    "libsdformat 12 rejects mu < 0"
)
_MU_ERROR = "The value [-1] is less than the minimum allowed value of [0] for key [mu]"

# path relative to tests/data -> (substring of libsdformat's error, why we accept)
DEPARTURES: dict[str, tuple[str, str]] = {
    "sdf_models/demo_joint_types/model.sdf": ("has invalid inertia", _INERTIA),
    "sdf_models/simple_arm/model-1_3.sdf": ("has invalid inertia", _INERTIA),
    "sdf_models/simple_arm/model-1_4.sdf": ("has invalid inertia", _INERTIA),
    "sdf_models/simple_arm/model.sdf": ("has invalid inertia", _INERTIA),
    "sdf_models/simple_arm_gripper/model-1_3.sdf": ("has invalid inertia", _INERTIA),
    "sdf_models/simple_arm_gripper/model-1_4.sdf": ("has invalid inertia", _INERTIA),
    "sdf_models/simple_arm_gripper/model.sdf": ("has invalid inertia", _INERTIA),
    "sdf_models/worlds/simple_arm.world": ("has invalid inertia", _INERTIA),
    "sdf_models/ragdoll/model-1_4.sdf": (_MU_ERROR, _MU),
    "sdf_models/ragdoll/model.sdf": (_MU_ERROR, _MU),
}

_MODEL_FRAME_JOINT = (
    "SDF 1.8 lets a joint's parent or child be `M::__model__`, the same frame as nested model "
    "`M`; libsdformat accepts it from 12.4.0 (sdformat#833), 12.3 finds no such frame"
)

# path relative to tests/data -> (the first libsdformat release that accepts it, substring of
# the error older releases give, why we accept)
ACCEPTED_SINCE: dict[str, tuple[tuple[int, ...], str, str]] = {
    "sdf_semantics/accept_joint_nested_model_frame_1_8.sdf": (
        (12, 4, 0),
        "::__model__] specified by joint with name[",
        _MODEL_FRAME_JOINT,
    ),
}

# Errors libsdformat adds around any other error (the element chain of a bad value, the file
# and world that failed); they carry no reason of their own.
FOLLOW_ON = re.compile(
    r"^(Error reading element <\w+>|Unable to read file:.*|Failed to load a world\.)$"
)

_VERSION = re.compile(rb"<(?:sdf|gazebo)\b[^>]*?\bversion\s*=\s*[\"']([0-9.]+)[\"']")
_ANSI = re.compile(r"\x1b\[[0-9;]*m")


def _version(path: Path) -> tuple[int, ...] | None:
    found = _VERSION.search(path.read_bytes())
    return tuple(int(part) for part in found.group(1).split(b".")) if found else None


def _corpus() -> list[Path]:
    files = sorted(p for p in DATA.rglob("*") if p.suffix in {".sdf", ".world"} and p.is_file())
    return [p for p in files if (_version(p) or (0,)) <= NEWEST_VERSION]


CASES = _corpus()


# --- the oracle ----------------------------------------------------------------------------------


def _unavailable() -> str | None:
    """Why the oracle cannot be built here, or None."""
    if shutil.which("g++") is None:
        return "g++ is not installed"
    if shutil.which("pkg-config") is None:
        return "pkg-config is not installed"
    if subprocess.run(["pkg-config", "--exists", "sdformat12"], check=False).returncode != 0:
        return "pkg-config finds no sdformat12 (libsdformat 12 development files)"
    return None


@pytest.fixture(scope="session")
def oracle(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The oracle program, compiled once per session (named after the source's hash)."""
    why = _unavailable()
    if why is not None:
        message = f"libsdformat oracle unavailable: {why}; install with `{INSTALL}`"
        if os.environ.get(REQUIRE) == "1":
            pytest.fail(f"{message} ({REQUIRE}=1 requires it)")
        pytest.skip(message)
    digest = hashlib.sha256(ORACLE_SOURCE.read_bytes()).hexdigest()[:16]
    binary = tmp_path_factory.mktemp("sdformat_oracle") / f"sdformat_oracle-{digest}"
    flags = subprocess.run(
        ["pkg-config", "--cflags", "--libs", "sdformat12"],
        capture_output=True, text=True, check=True,
    ).stdout.split()  # fmt: skip
    build = subprocess.run(
        ["g++", "-O1", "-o", str(binary), str(ORACLE_SOURCE), *flags],
        capture_output=True, text=True, check=False,
    )  # fmt: skip
    if build.returncode != 0:
        pytest.fail(f"building {ORACLE_SOURCE.name} failed:\n{build.stdout}{build.stderr}")
    return binary


@pytest.fixture(scope="session")
def oracle_version(oracle: Path) -> tuple[int, ...]:
    """The libsdformat release the oracle is built against, e.g. (12, 3, 0)."""
    text = subprocess.run(
        ["pkg-config", "--modversion", "sdformat12"], capture_output=True, text=True, check=True
    ).stdout.strip()
    return tuple(int(part) for part in re.findall(r"\d+", text)[:3])


@pytest.fixture(scope="session")
def empty_cwd(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """libsdformat also looks a relative URI up in the current directory: make that empty."""
    return tmp_path_factory.mktemp("oracle_cwd")


# --- both verdicts -------------------------------------------------------------------------------

Quaternion = tuple[float, float, float, float]  # w, x, y, z
PoseTuple = tuple[float, float, float, Quaternion]


@dataclass
class Verdict:
    errors: list[str]  # empty: accepted
    poses: dict[tuple[str, str], PoseTuple] = field(default_factory=dict)
    notes: str = ""  # console output, warnings

    @property
    def accepted(self) -> bool:
        return not self.errors


def _keyed(items: list[tuple[tuple[str, str], PoseTuple]], who: str) -> dict:
    poses = dict(items)
    assert len(poses) == len(items), f"{who} names an element twice: {sorted(k for k, _ in items)}"
    return poses


def run_oracle(oracle: Path, cwd: Path, path: Path) -> Verdict:
    done = subprocess.run(
        [str(oracle), str(path), *map(str, MODEL_DIRS)],
        cwd=cwd, capture_output=True, text=True, timeout=120, check=False,
    )  # fmt: skip
    stderr = _ANSI.sub("", done.stderr).strip()
    assert done.returncode in (0, 1), f"oracle exited {done.returncode}:\n{done.stdout}{stderr}"
    errors, items = [], []
    for line in done.stdout.splitlines():
        word, _, rest = line.partition(" ")
        if word == "error":
            errors.append(rest)
        elif word == "pose":
            kind, scope, *numbers = rest.split()
            x, y, z, qw, qx, qy, qz = map(float, numbers)
            items.append(((kind, scope), (x, y, z, (qw, qx, qy, qz))))
    if done.returncode == 1 and not errors:
        errors.append("(rejected without an error message)")
    return Verdict(errors, _keyed(items, "libsdformat"), stderr)


def run_ours(path: Path) -> Verdict:
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            root = parse_file(path, model_path=MODEL_DIRS, validate=False)
        except SDFError as error:
            return Verdict([f"SDFError: {error}"], notes=_warned(caught))
        problems = validate(root)
        if problems:
            return Verdict(list(problems), notes=_warned(caught))
        items = []
        for kind, scope, pose in resolved_poses(root):
            p, q = pose.position, pose.rotation
            items.append(((kind, scope), (p.x, p.y, p.z, (q.w, q.x, q.y, q.z))))
    return Verdict([], _keyed(items, "ours"), _warned(caught))


def _warned(caught: list[warnings.WarningMessage]) -> str:
    return "\n".join(f"{w.category.__name__}: {w.message}" for w in caught)


# --- comparing -----------------------------------------------------------------------------------


def rotation_angle(a: Quaternion, b: Quaternion) -> float:
    """The angle of a⁻¹·b (radians), for unit quaternions up to sign."""
    na, nb = math.sqrt(sum(c * c for c in a)), math.sqrt(sum(c * c for c in b))
    aw, ax, ay, az = (c / na for c in a)
    bw, bx, by, bz = (c / nb for c in b)
    # conj(a) * b
    w = aw * bw + ax * bx + ay * by + az * bz
    x = aw * bx - ax * bw - ay * bz + az * by
    y = aw * by + ax * bz - ay * bw - az * bx
    z = aw * bz - ax * by + ay * bx - az * bw
    return 2.0 * math.atan2(math.sqrt(x * x + y * y + z * z), abs(w))


def _show(pose: PoseTuple) -> str:
    x, y, z, q = pose
    return f"xyz=({x:.12g}, {y:.12g}, {z:.12g}) wxyz=({', '.join(f'{c:.12g}' for c in q)})"


def _listing(title: str, verdict: Verdict) -> str:
    lines = [f"{title}: {'accepted' if verdict.accepted else 'rejected'}"]
    lines += [f"  error: {e}" for e in verdict.errors]
    if verdict.notes:
        lines += [f"  | {line}" for line in verdict.notes.splitlines()]
    return "\n".join(lines)


def pose_differences(ours: Verdict, theirs: Verdict) -> list[str]:
    out = []
    for key in sorted(ours.poses.keys() | theirs.poses.keys()):
        if key not in theirs.poses:
            out.append(f"{key[0]} {key[1]}: only ours has it")
        elif key not in ours.poses:
            out.append(f"{key[0]} {key[1]}: only libsdformat has it")
        else:
            (x1, y1, z1, q1), (x2, y2, z2, q2) = ours.poses[key], theirs.poses[key]
            distance = math.dist((x1, y1, z1), (x2, y2, z2))
            angle = rotation_angle(q1, q2)
            if distance > TOLERANCE or angle > TOLERANCE:
                out.append(
                    f"{key[0]} {key[1]}: off by {distance:.3g} m, {angle:.3g} rad\n"
                    f"    ours        {_show(ours.poses[key])}\n"
                    f"    libsdformat {_show(theirs.poses[key])}"
                )
    return out


def _case_id(path: Path) -> str:
    return path.relative_to(DATA).as_posix()


def test_departures_name_corpus_files() -> None:
    missing = [name for name in (*DEPARTURES, *ACCEPTED_SINCE) if not (DATA / name).is_file()]
    assert not missing, f"DEPARTURES or ACCEPTED_SINCE name files that do not exist: {missing}"


@pytest.mark.parametrize("path", CASES, ids=_case_id)
def test_same_as_libsdformat(
    path: Path, oracle: Path, oracle_version: tuple[int, ...], empty_cwd: Path
) -> None:
    name = _case_id(path)
    theirs = run_oracle(oracle, empty_cwd, path)
    ours = run_ours(path)
    both = f"{_listing('libsdformat', theirs)}\n{_listing('ours', ours)}"

    departure = DEPARTURES.get(name)
    if name in ACCEPTED_SINCE and oracle_version < ACCEPTED_SINCE[name][0]:
        departure = ACCEPTED_SINCE[name][1:]
    if departure is not None:
        substring, reason = departure
        assert not theirs.accepted, f"{name}: listed as a departure but libsdformat accepts it"
        assert substring in "\n".join([*theirs.errors, theirs.notes]), (
            f"{name}: libsdformat no longer reports '{substring}'\n{both}"
        )
        other = [e for e in theirs.errors if substring not in e and not FOLLOW_ON.match(e)]
        assert not other, f"{name}: libsdformat has reasons beyond '{substring}': {other}\n{both}"
        assert ours.accepted, f"{name}: we should accept it ({reason})\n{both}"
        return

    assert ours.accepted == theirs.accepted, f"{name}: verdicts differ\n{both}"
    if ours.accepted:
        differences = pose_differences(ours, theirs)
        assert not differences, f"{name}: poses differ\n" + "\n".join(differences)
