"""Robot pictures drawn once per test session, for the tests that run Revolve's manager_pop.py
through ./revolve.py (tests/experiment/test_experiment_management.py,
tests/reliability/test_interrupt.py): their runs draw every robot's body and brain
(matplotlib: about a second a robot, most of such a run's time), and the same robots again and
again (an uninterrupted run, a killed or interrupted one, its resume: the same seed).

`draw_once` is code for the manager script: in the manager's process, a robot some run of
this session drew already (the same YAML) gets the PNGs that run wrote, byte for byte what
drawing it again writes; a robot not drawn yet is drawn as before and kept. The first run
still draws them all (the layout test checks those); the resume tests compare fitness, ids and
snapshots, not pictures."""

from __future__ import annotations

import pytest

_DRAW_ONCE = """
import hashlib, os, shutil
from pathlib import Path
from pyrevolve.experiment import revolve_layout

def _draw_once(robot, body, brain, _draw=revolve_layout.render_pictures, _drawn=Path({drawn!r})):
    key = hashlib.sha256(robot.to_yaml().encode()).hexdigest()
    drawn = [_drawn / f"{{key}}-body.png", _drawn / f"{{key}}-brain.png"]
    if all(path.is_file() for path in drawn):
        shutil.copyfile(drawn[0], body)
        shutil.copyfile(drawn[1], brain)
        return
    _draw(robot, body, brain)
    for made, keep in zip((body, brain), drawn):
        partial = keep.with_name(f"{{keep.name}}.{{os.getpid()}}")
        shutil.copyfile(made, partial)
        os.replace(partial, keep)  # whole, even if this run is killed

revolve_layout.render_pictures = _draw_once
"""


def draw_once(tmp_path_factory: pytest.TempPathFactory) -> str:
    """The manager-script code (see the module's docstring), with this session's folder."""
    folder = tmp_path_factory.getbasetemp() / "drawn_pictures"
    folder.mkdir(exist_ok=True)
    return _DRAW_ONCE.format(drawn=str(folder))
