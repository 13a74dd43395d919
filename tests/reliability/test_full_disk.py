"""A full disk: `revolve evolve` ends with one line naming the database and the problem (no
traceback, non-zero exit), and the database resumes to the uninterrupted result once there is
space; `revolve report` into a full folder leaves no empty or cut-off file. The disk is a small
tmpfs, so these tests need root (they skip elsewhere, or where mounting is not allowed)."""

from __future__ import annotations

import contextlib
import os
import shutil
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest
from evolve_helpers import (
    ROOT,
    TRACEBACK,
    contents,
    evolve_command,
    experiment,
    run_in_process,
    write_experiment,
)

from pyrevolve.experiment.report import write_report


@contextlib.contextmanager
def small_disk(mount_point: Path, size: str) -> Iterator[Path]:
    """A tmpfs of ``size`` at ``mount_point`` for the block."""
    if not hasattr(os, "geteuid") or os.geteuid() != 0:
        pytest.skip("mounting a small tmpfs needs root")
    mount_point.mkdir(parents=True, exist_ok=True)
    mounted = subprocess.run(
        ["mount", "-t", "tmpfs", "-o", f"size={size},mode=0755", "tmpfs", str(mount_point)],
        capture_output=True,
        text=True,
    )
    if mounted.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here: {mounted.stderr.strip()}")
    try:
        yield mount_point
    finally:
        if subprocess.run(["umount", str(mount_point)], capture_output=True).returncode != 0:
            subprocess.run(["umount", "-l", str(mount_point)], capture_output=True)


def test_a_full_disk_ends_the_run_with_one_line_and_the_database_resumes(tmp_path: Path) -> None:
    reference = tmp_path / "reference"
    run_in_process(experiment(reference, generations=4, size=6))
    with small_disk(tmp_path / "disk", "448k") as disk:  # the indexes need room too
        output = disk / "out"
        path = write_experiment(tmp_path / "full.yaml", experiment(output, generations=4, size=6))
        result = subprocess.run(
            evolve_command(path), cwd=ROOT, capture_output=True, text=True, timeout=300
        )
        assert result.returncode == 2, result.stderr
        assert TRACEBACK not in result.stderr
        assert result.stderr.splitlines() == [
            f"error: {output / 'experiment.sqlite'}: database or disk is full; everything "
            f"committed before is kept: free some space, then run the same command again to "
            f"resume"
        ]
        # the disk filled up mid-run: some individuals are stored, not all
        partial = contents(output)
        assert 0 < len([r for r in partial if len(r) == 6]) < 6 * 4
        moved = tmp_path / "moved"
        shutil.copytree(output, moved)  # to a disk with space
    data = experiment(moved, generations=4, size=6)
    resumed = subprocess.run(
        evolve_command(write_experiment(tmp_path / "moved.yaml", data)),
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert resumed.returncode == 0, resumed.stderr
    assert contents(moved) == contents(reference)


@pytest.fixture(scope="module")
def finished(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict[str, bytes]]:
    """A finished experiment and its report (file name → bytes), written where there is
    space."""
    output = tmp_path_factory.mktemp("finished")
    run_in_process(experiment(output, generations=2, size=4))
    files = write_report(output, video=False)
    return output, {p.name: p.read_bytes() for p in files.values()}


@pytest.mark.parametrize("size", ["12k", "64k", "100k"])
def test_a_report_into_a_full_folder_leaves_only_whole_files(
    tmp_path: Path, finished: tuple[Path, dict[str, bytes]], size: str
) -> None:
    source, reference = finished
    database = f"sqlite:///{source / 'experiment.sqlite'}"
    with small_disk(tmp_path / "disk", size) as disk:
        command = [sys.executable, "-m", "pyrevolve.cli", "report", str(disk), "--no-video"]
        result = subprocess.run(
            [*command, "--database", database],
            cwd=ROOT,
            capture_output=True,
            text=True,
            timeout=300,
        )
        report = disk / "report"
        left = sorted(p.name for p in report.iterdir()) if report.is_dir() else []
        written = {name: (report / name).read_bytes() for name in left}
    assert result.returncode == 2, result.stdout + result.stderr
    assert TRACEBACK not in result.stderr
    lines = result.stderr.splitlines()
    assert len(lines) == 1 and lines[0].endswith(": No space left on device"), lines
    failed = lines[0].removeprefix("error: ").removesuffix(": No space left on device")
    assert Path(failed).parent == report and Path(failed).name in reference
    assert Path(failed).name not in written  # the file being written is not left
    assert set(written) <= set(reference)  # no partial or temporary files either
    for name, content in written.items():
        assert content == reference[name], f"{name} is not whole"
