"""The compiled loop of `compiled_ticks` (imports numba: only loaded when first used).

It is a module-level function so that numba caches it on disk (in ``__pycache__``, or numba's
user cache where that cannot be written) and a process compiles it once per machine.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import mujoco
import numba
from numba import types

from .compiled_ticks import PYTHON_DUE


def _load_mujoco_library() -> None:
    """Make MuJoCo's C functions (the library the bindings loaded) visible to numba's linker."""
    from llvmlite import binding

    folder = Path(mujoco.__file__).parent
    libraries = sorted(folder.glob("libmujoco.so*")) or sorted(folder.glob("libmujoco*.dylib"))
    if not libraries:
        raise OSError(f"no MuJoCo library in {folder}")
    binding.load_library_permanently(str(libraries[0]))


_load_mujoco_library()
# mj_step(const mjModel* m, mjData* d), resolved by name in the loaded library; the pointers are
# passed as the integers they are (`MjModel._address`)
_mj_step = types.ExternalFunction("mj_step", types.void(types.intp, types.intp))


@numba.njit(cache=True, nogil=True)
def run(
    model: int,
    data: int,
    remaining: int,
    time: float,
    dt: float,
    check_every: int,
    warnings: Any,
    warning_counts: Any,
    qpos: Any,
    ctrl: Any,
    python_next: float,
    next_time: Any,
    period: Any,
    tick: Any,
    ticks_end: Any,
    target_start: Any,
    motor_start: Any,
    qpos_address: Any,
    ctrl_address: Any,
    gain: Any,
    targets: Any,
    max_speed: float,
) -> tuple[int, float, int]:
    done = 0
    controllers = next_time.shape[0]
    while done < remaining:
        chunk = min(remaining - done, check_every)
        nearest = python_next
        for c in range(controllers):
            nearest = min(nearest, next_time[c])
        chunk = min(chunk, max(1, math.ceil((nearest - time) / dt - 0.5)))
        for _ in range(chunk):
            _mj_step(model, data)
            time += dt  # as MuJoCo's integrators advance d->time
        done += chunk
        for k in range(warnings.shape[0]):
            if warnings[k] != warning_counts[k]:
                return done, time, PYTHON_DUE
        now = time + 0.5 * dt
        if python_next <= now:
            return done, time, PYTHON_DUE
        for c in range(controllers):
            if next_time[c] <= now and tick[c] == ticks_end[c]:
                return done, time, PYTHON_DUE  # its plan is used up: Python plans on
        for c in range(controllers):
            if next_time[c] <= now:
                due = next_time[c]
                next_time[c] = due + period[c] * max(1, math.floor((now - due) / period[c]) + 1)
                first, last = motor_start[c], motor_start[c + 1]
                row = target_start[c] + tick[c] * (last - first)
                for j in range(first, last):
                    command = gain[j] * (targets[row + j - first] - qpos[qpos_address[j]])
                    if command < -max_speed:  # as np.maximum/np.minimum: a NaN stays
                        command = -max_speed
                    if command > max_speed:
                        command = max_speed
                    ctrl[ctrl_address[j]] = command
                tick[c] += 1
    return done, time, 0
