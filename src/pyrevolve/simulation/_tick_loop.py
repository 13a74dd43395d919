"""The compiled loop of `compiled_ticks` (imports numba: only loaded when first used).

It is a module-level function so that numba caches it on disk (in ``__pycache__``, or numba's
user cache where that cannot be written) and a process compiles it once per machine. A pose
sample that counts contacts reads ``mjData``'s ``ncon`` and ``contact`` in place, at offsets
found on a probe model when this module loads (`CONTACT_LAYOUT`).
"""

from __future__ import annotations

import ctypes
import math
from pathlib import Path
from typing import Any

import mujoco
import numba
import numpy as np
from llvmlite import ir
from numba import types
from numba.extending import intrinsic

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
# passed as the integers they are (`MjModel._address`); the same for the samples' stages
_mj_step = types.ExternalFunction("mj_step", types.void(types.intp, types.intp))
_mj_kinematics = types.ExternalFunction("mj_kinematics", types.void(types.intp, types.intp))
_mj_collision = types.ExternalFunction("mj_collision", types.void(types.intp, types.intp))

_PROBE = """<mujoco><worldbody><geom type="plane" size="5 5 .1"/>
  <body pos="0 0 0.09"><freejoint/><geom type="box" size=".1 .1 .1"/></body>
</worldbody></mujoco>"""


def _address(array: np.ndarray) -> int:
    return int(array.__array_interface__["data"][0])


def _contact_layout() -> tuple[int, int, int, int, int] | None:
    """Where ``mjData`` keeps what a contact count reads, found on a probe model and checked:
    (offset of ``ncon`` in mjData, offset of the ``contact`` pointer, size of an mjContact,
    offsets of its ``geom`` and ``exclude``); None where anything does not check out (then
    samples that count contacts stay in Python). Read from the bindings' own array views, so
    it follows the MuJoCo that is loaded, not a header."""
    probe = mujoco.MjModel.from_xml_string(_PROBE)
    found: set[tuple[int, int, int, int, int]] = set()
    for _ in range(2):  # two MjData: the offsets, not the addresses, must agree
        data = mujoco.MjData(probe)
        mujoco.mj_forward(probe, data)
        if data.ncon < 2:
            return None
        timer = data.timer.duration
        ncon_at = _address(timer) + timer.strides[0] * timer.shape[0] - data._address
        sizes = [ctypes.c_int.from_address(data._address + ncon_at + 4 * k).value for k in range(5)]
        if sizes != [data.ncon, data.ne, data.nf, data.nl, data.nefc]:
            return None
        contact = data.contact
        base = _address(contact.dist)  # dist is mjContact's first field
        energy = _address(data.energy)
        # mjData's pointers follow energy[2]: `buffer`, `arena` (where the contacts start,
        # word 3), then the arrays, `contact` among them; read up to the first match only
        words = (ctypes.c_size_t * 180).from_address(energy)
        at = next((k for k in range(4, 180) if words[k] == base), None)
        if at is None:
            return None
        contact_at = energy + ctypes.sizeof(ctypes.c_size_t) * at - data._address
        geom_at, exclude_at = _address(contact.geom) - base, _address(contact.exclude) - base
        size = contact.geom.strides[0]
        geoms = [
            [ctypes.c_int.from_address(base + i * size + geom_at + 4 * k).value for k in (0, 1)]
            for i in range(data.ncon)
        ]
        if geoms != contact.geom.tolist():
            return None
        found.add((ncon_at, contact_at, size, geom_at, exclude_at))
    return found.pop() if len(found) == 1 else None


CONTACT_LAYOUT = _contact_layout()


@intrinsic
def _load_int32(typingctx: Any, address: Any) -> Any:
    """The int32 at ``address``."""

    def codegen(context: Any, builder: Any, signature: Any, args: Any) -> Any:
        return builder.load(builder.inttoptr(args[0], ir.IntType(32).as_pointer()))

    return types.int32(types.intp), codegen


@intrinsic
def _load_address(typingctx: Any, address: Any) -> Any:
    """The pointer at ``address``, as an integer."""

    def codegen(context: Any, builder: Any, signature: Any, args: Any) -> Any:
        pointer = builder.inttoptr(args[0], context.get_value_type(types.intp).as_pointer())
        return builder.load(pointer)

    return types.intp(types.intp), codegen


@numba.njit(cache=True, nogil=True)
def _count_contacts(data: int, layout: Any, geom_model: Any, counts: Any) -> None:
    """`World.contact_count` of every model at once: ``counts[m]`` for model index ``m``
    (a contact counts for each model that owns exactly one of its geoms, unless excluded)."""
    ncon_at, contact_at, size, geom_at, exclude_at = layout
    for m in range(counts.shape[0]):
        counts[m] = 0
    base = _load_address(data + contact_at)
    for i in range(_load_int32(data + ncon_at)):
        record = base + i * size
        if _load_int32(record + exclude_at) != 0:
            continue
        g1, g2 = _load_int32(record + geom_at), _load_int32(record + geom_at + 4)
        o1 = geom_model[g1] if g1 >= 0 else -2  # geom −1: a flex's side, nobody's
        o2 = geom_model[g2] if g2 >= 0 else -2
        if o1 != o2:
            if o1 >= 0:
                counts[o1] += 1
            if o2 >= 0:
                counts[o2] += 1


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
    sample_next: Any,
    sample_period: Any,
    sample_row: Any,
    sample_rows: Any,
    sample_contacts: Any,
    body_start: Any,
    bodies: Any,
    body_model: Any,
    xpos: Any,
    xquat: Any,
    geom_model: Any,
    counts: Any,
    layout: Any,
    sample_time: Any,
    sample_pose: Any,
    sample_count: Any,
) -> tuple[int, float, int]:
    done = 0
    controllers = next_time.shape[0]
    samplers = sample_next.shape[0]
    while done < remaining:
        chunk = min(remaining - done, check_every)
        nearest = python_next
        for c in range(controllers):
            nearest = min(nearest, next_time[c])
        for s in range(samplers):
            nearest = min(nearest, sample_next[s])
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
        for s in range(samplers):
            if sample_next[s] <= now and sample_row[s] == sample_rows[s]:
                return done, time, PYTHON_DUE  # its rows are full: Python takes them
        kinematics = collision = False
        for s in range(samplers):  # a sample reads the state; a tick only writes ctrl
            if sample_next[s] <= now:
                due = sample_next[s]
                sample_next[s] = due + sample_period[s] * max(
                    1, math.floor((now - due) / sample_period[s]) + 1
                )
                if not kinematics:  # as World._kinematics, then _detect_contacts
                    _mj_kinematics(model, data)
                    kinematics = True
                if sample_contacts[s] and not collision:
                    _mj_collision(model, data)
                    _count_contacts(data, layout, geom_model, counts)
                    collision = True
                row = sample_row[s]
                sample_time[s, row] = time
                for b in range(body_start[s], body_start[s + 1]):
                    body = bodies[b]
                    for k in range(3):
                        sample_pose[b, row, k] = xpos[body, k]
                    for k in range(4):
                        sample_pose[b, row, 3 + k] = xquat[body, k]
                    if sample_contacts[s]:
                        sample_count[b, row] = counts[body_model[b]]
                sample_row[s] = row + 1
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


@numba.njit(cache=True, nogil=True)
def _pairwise_sum(values: Any, n: int) -> float:
    """``np.add.reduce`` of ``values[:n]`` (float64, contiguous, n ≤ 128) to the bit: numpy's
    pairwise summation, with its eight accumulators. (Beyond 128 numpy sums in halves; a
    recursive function here would not survive numba's cache, and no CPG is that large:
    `cpg_states`' caller keeps those in numpy.)"""
    if n < 8:
        total = 0.0
        for i in range(n):
            total += values[i]
        return total
    r0, r1, r2, r3 = values[0], values[1], values[2], values[3]
    r4, r5, r6, r7 = values[4], values[5], values[6], values[7]
    i = 8
    while i < n - n % 8:
        r0 += values[i]
        r1 += values[i + 1]
        r2 += values[i + 2]
        r3 += values[i + 3]
        r4 += values[i + 4]
        r5 += values[i + 5]
        r6 += values[i + 6]
        r7 += values[i + 7]
        i += 8
    total = ((r0 + r1) + (r2 + r3)) + ((r4 + r5) + (r6 + r7))
    while i < n:
        total += values[i]
        i += 1
    return total


@numba.njit(cache=True, nogil=True)
def cpg_states(matrix: Any, state: Any, states: Any) -> None:
    """``states[t] = matvec(matrix, states[t − 1])`` from ``state``, row after row, as
    `CPGBrain.look_ahead`'s numpy loop (element-wise products, then each row's pairwise sum);
    at most 128 states (`CPG_STATES`)."""
    n = state.shape[0]
    products = np.empty(n)
    current = state.copy()
    for tick in range(states.shape[0]):
        for row in range(n):
            for k in range(n):
                products[k] = matrix[row, k] * current[k]
            states[tick, row] = _pairwise_sum(products, n)
        for k in range(n):
            current[k] = states[tick, k]
