"""Learning generations on MuJoCo Warp (``learning: {device: warp}``): one batch of N worlds.

`_Setup.evaluate_batch` hands a generation's candidates here when the learning device is
``warp``. They run as one MuJoCo Warp batch of ``nworld = N`` copies of the body's compiled
model (the one `evaluate` forks), all started from its state, and the loop is the one of
`World.step` with the robot's `RobotController` and `evaluate`'s pose samples, step for step:

* **Steps**: the same chunks (up to the next brain tick or pose sample, at most 100 steps),
  each one launch of a captured graph of `mujoco_warp.step` per step. Simulated time is
  kept on the host in float64, added up step by step as ``mj_step`` adds it, so the ticks
  and samples fall on the same steps as on the CPU path (Warp's own ``time`` is float32).
* **Brain ticks** (first at ``t = period``): one kernel over the worlds does each candidate's
  RK4 step of its CPG (its own matrix, float64 as `CPGBrain`), the output function, and the
  servo rule of `RobotController.apply` (target on the joint range, clamp(p·(target − q),
  ±1 rad/s)) into ``ctrl``.
* **Pose samples**: `mujoco_warp.fwd_position` (kinematics, collisions, constraints: the
  poses and contacts the CPU path's samples read), a kernel that counts each world's contacts
  between the robot and another model that the solver enforces (`World.contact_count`'s
  rule), then each candidate's `RobotManager` gets the canonical body's pose, as on the CPU
  path; `score` turns the managers into fitness.
* **Divergence**: after every chunk a world whose qpos, qvel or qacc is not finite or beyond
  MuJoCo's 1e10 (``mj_checkPos/Vel/Acc``), or that Warp flags with a bad qacc, has failed;
  it is put back to the start state and no longer driven, so it cannot fill the shared
  contact pool.

Warp simulates in float32 with its own solver code, so the fitness agrees with the CPU path
within a tolerance, not bitwise (tests/experiment/test_warp_learning.py measures it).

Settings that differ from the CPU model, on the Warp copy only: ``mjDSBL_AUTORESET`` is
cleared (Warp has no automatic reset and rejects the flag; the divergence check above
replaces it), and ``opt.deterministic`` is `DeterminismType.ALL` (sorted contacts and
constraint rows, order-independent sums), so a generation gives the same numbers every run on
a GPU too.

MuJoCo Warp (``pip install -e '.[warp]'``) is imported only when a Warp batch runs. Without a
CUDA GPU it runs on Warp's CPU device (with a `WarpDeviceWarning`); ``REVOLVE_WARP_DEVICE``
names the device to use (``cpu``, ``cuda:1``, ...). Compiled kernels are cached on disk by
Warp: in ``WARP_CACHE_PATH`` when set, otherwise in the user's cache folder
(``~/.cache/warp/<warp version>``).
"""

from __future__ import annotations

import math
import os
import queue
import threading
import warnings
from collections import OrderedDict
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import mujoco
import numpy as np

from ..errors import SimulationError
from ..revolve_bot.controllers.robot_controller import MAX_SERVO_SPEED
from .learning import callback_due

if TYPE_CHECKING:
    from ..evolution.robot_manager import RobotManager
    from ..revolve_bot.controllers.brains import CPGBrain
    from ..simulation.world import World
    from .learning import _Setup

__all__ = [
    "DEVICE_ENV",
    "WarpDeviceWarning",
    "WarpUnavailable",
    "contact_sizes",
    "run_group",
    "warp_device",
]

DEVICE_ENV = "REVOLVE_WARP_DEVICE"
INSTALL = "pip install -e '.[warp]'"
_CHECK_EVERY = 100  # steps between stability checks, as on the CPU path
_MAXVAL = 1e10  # mjMAXVAL: what mj_checkPos/Vel/Acc call diverged
_CONTACTS_PER_GEOM = 4  # a box on a plane touches in at most 4 points
_COMPILED_KEPT = 4  # bodies whose Warp model (and batches) a process keeps
_BATCHES_KEPT = 4  # batch sizes kept per body (CMA's N and N + 1, BO's batch and 1)


class WarpUnavailable(SimulationError):
    """MuJoCo Warp is not installed, or cannot simulate this model or on this device."""


class WarpDeviceWarning(UserWarning):
    """MuJoCo Warp runs on its CPU device (no CUDA GPU here)."""


def _modules() -> tuple[Any, Any]:
    """``warp`` and ``mujoco_warp``, or a `WarpUnavailable` that says how to install them."""
    try:
        import mujoco_warp as mjw
        import warp as wp
    except ImportError as exc:
        raise WarpUnavailable(
            f"learning device 'warp' needs the optional MuJoCo Warp package, which cannot be "
            f"imported here ({exc}); install it with `{INSTALL}`, or learn with device 'cpu'"
        ) from None
    return wp, mjw


_device: str | None = None


def warp_device() -> str:
    """The Warp device batches run on: ``REVOLVE_WARP_DEVICE``, else the first CUDA GPU, else
    Warp's CPU device (with a `WarpDeviceWarning`, once per process)."""
    global _device
    if _device is not None:
        return _device
    wp, _mjw = _modules()
    wp.config.quiet = True  # no start-up banner
    wp.config.log_level = max(wp.config.log_level, wp.LOG_WARNING)  # no line per kernel load
    wp.init()
    requested = os.environ.get(DEVICE_ENV, "").strip()
    if requested:
        try:
            device = str(wp.get_device(requested))
        except (RuntimeError, ValueError) as exc:
            raise WarpUnavailable(
                f"{DEVICE_ENV}={requested!r}: no such Warp device ({exc})"
            ) from None
    elif wp.is_cuda_available():
        device = str(wp.get_device("cuda:0"))
    else:
        warnings.warn(
            "no CUDA GPU here: MuJoCo Warp runs on its CPU device, which is meant for testing "
            "(learning device 'cpu' is faster on a machine without a GPU)",
            WarpDeviceWarning,
            stacklevel=2,
        )
        device = "cpu"
    _device = device
    return device


def contact_sizes(model: mujoco.MjModel, robot: np.ndarray) -> tuple[int, int]:
    """``(nconmax, njmax)`` for a Warp batch of ``model`` whose geoms ``robot`` (a mask) are
    the robot's: contacts per world (Warp pools them over the worlds, so one world may use
    more) and constraint rows per world (a hard limit).

    Every robot collision geom that can collide with another model's (the ground) may lie on
    it with up to 4 contact points (Revolve's collisions are boxes): ``nconmax`` is 4 per such
    geom, which also holds Warp's broadphase candidates (each box with each plane, and the
    robot's overlapping neighbours). Each contact takes ``condim`` rows with elliptic cones
    (2·(condim − 1) pyramidal), and every limited joint, joint with friction loss and equality
    constraint its rows on top. MuJoCo Warp's defaults (`mujoco_warp.make_data`) assume a
    small robot: 48 contacts and 64 rows, where a walking spider needs 52 contacts and 156
    rows."""
    robot = np.asarray(robot, dtype=bool)
    others = np.flatnonzero(~robot)
    contype, conaffinity = model.geom_contype, model.geom_conaffinity
    touching = sum(
        bool(((contype[g] & conaffinity[others]) | (conaffinity[g] & contype[others])).any())
        for g in np.flatnonzero(robot)
    )
    nconmax = max(8, _CONTACTS_PER_GEOM * touching)
    condim = int(model.geom_condim.max()) if model.ngeom else 3
    elliptic = model.opt.cone == mujoco.mjtCone.mjCONE_ELLIPTIC
    rows = condim if elliptic or condim == 1 else 2 * (condim - 1)
    extra = int(model.jnt_limited.sum()) + int((model.dof_frictionloss > 0).sum()) + 6 * model.neq
    return nconmax, rows * nconmax + extra


@dataclass
class _Batch:
    """A Warp data of ``nworld`` worlds with its captured graphs, reused generation after
    generation (set back to the start state each time)."""

    data: Any
    step: Any  # captured graph of one `mujoco_warp.step`
    sample: Any  # captured graph of a pose sample: positions, contacts, their counts per world
    counts: Any  # (nworld,) the robot's contacts with other models, per world
    initial: Any  # (nworld, state size) the start state


@dataclass
class _Compiled:
    """A body's model on a Warp device."""

    world: World  # kept alive: the cache is keyed by its id
    device: str
    mjm: mujoco.MjModel  # the copy put on the device (AUTORESET cleared)
    model: Any
    nconmax: int
    njmax: int
    owner: Any  # per geom: the index of its model in the world (World._geom_model)
    index: int  # the robot's model index
    initial: np.ndarray  # the world's mjSTATE_INTEGRATION state
    batches: OrderedDict[int, _Batch] = field(default_factory=OrderedDict)


_compiled: OrderedDict[tuple[int, str], _Compiled] = OrderedDict()


def _compile(world: World, name: str) -> _Compiled:
    wp, mjw = _modules()
    device = warp_device()
    key = (id(world), device)
    cached = _compiled.get(key)
    if cached is not None and cached.world is world:
        _compiled.move_to_end(key)
        return cached
    mjm = _copy_model(world.model)
    mjm.opt.disableflags &= ~int(mujoco.mjtDisableBit.mjDSBL_AUTORESET)
    with wp.ScopedDevice(device):
        try:
            model = mjw.put_model(mjm)
        except NotImplementedError as exc:
            raise WarpUnavailable(
                f"MuJoCo Warp cannot simulate this robot's model: {exc}"
            ) from None
        model.opt.deterministic = int(mjw.DeterminismType.ALL)
        model.opt.warn_overflow = 0  # run_group raises its own error
        geom_model = np.asarray(world._geom_model, dtype=np.int32)
        owner = wp.array(geom_model, dtype=wp.int32)
    initial = np.empty(mujoco.mj_stateSize(mjm, mujoco.mjtState.mjSTATE_INTEGRATION))
    mujoco.mj_getState(world.model, world.data, initial, mujoco.mjtState.mjSTATE_INTEGRATION)
    nconmax, njmax = contact_sizes(mjm, geom_model == world._model_index[name])
    index = world._model_index[name]
    compiled = _Compiled(world, device, mjm, model, nconmax, njmax, owner, index, initial)
    _compiled[key] = compiled
    while len(_compiled) > _COMPILED_KEPT:
        _compiled.popitem(last=False)
    return compiled


def _copy_model(model: mujoco.MjModel) -> mujoco.MjModel:
    import copy

    return copy.copy(model)


def _batch(compiled: _Compiled, nworld: int) -> _Batch:
    """The cached batch of ``nworld`` worlds, set to the start state."""
    wp, mjw = _modules()
    batch = compiled.batches.get(nworld)
    mjm, model = compiled.mjm, compiled.model
    with wp.ScopedDevice(compiled.device):
        if batch is None:
            data = mjw.put_data(
                mjm,
                compiled.world.data,
                nworld=nworld,
                nconmax=compiled.nconmax,
                njmax=compiled.njmax,
            )
            with wp.ScopedCapture() as step:  # records, does not run (CPU and CUDA)
                mjw.step(model, data)
            counts = wp.zeros(nworld, dtype=wp.int32)
            count_inputs = [
                data.nacon, data.contact.geom, data.contact.worldid, data.contact.efc_address,
                compiled.owner, compiled.index, counts,
            ]  # fmt: skip
            with wp.ScopedCapture() as sample:
                mjw.fwd_position(model, data, factorize=False)  # what mjSTAGE_POS makes current
                counts.zero_()
                wp.launch(_get_kernels()["count_contacts"], dim=data.naconmax, inputs=count_inputs)
            state = np.tile(compiled.initial.astype(np.float32), (nworld, 1))
            initial = wp.array(state, dtype=wp.float32)
            batch = _Batch(data, step.graph, sample.graph, counts, initial)
            compiled.batches[nworld] = batch
            while len(compiled.batches) > _BATCHES_KEPT:
                compiled.batches.popitem(last=False)
        else:
            compiled.batches.move_to_end(nworld)
        signature = int(mujoco.mjtState.mjSTATE_INTEGRATION)
        mjw.set_state(model, batch.data, batch.initial, signature)
        batch.data.overflow.zero_()
    return batch


_kernels: dict[str, Any] = {}


def _get_kernels() -> dict[str, Any]:
    """The brain-tick and contact-count kernels (defined once Warp is imported)."""
    if _kernels:
        return _kernels
    wp, _mjw = _modules()
    f64 = wp.float64

    @wp.kernel(enable_backward=False)
    def brain_tick(
        steps: wp.array3d(dtype=f64),  # (nworld, 2k, 2k): each candidate's RK4 matrix
        state: wp.array2d(dtype=f64),  # (nworld, 2k): [B0, A0, B1, A1, ...]
        scratch: wp.array2d(dtype=f64),
        scale: wp.array2d(dtype=f64),  # (nworld, k): sf·b per oscillator
        bound: wp.array(dtype=f64),
        motor_to_cpg: wp.array(dtype=wp.int32),
        low: wp.array(dtype=f64),
        span: wp.array(dtype=f64),
        gain: wp.array(dtype=f64),
        qpos_index: wp.array(dtype=wp.int32),
        ctrl_index: wp.array(dtype=wp.int32),
        max_speed: f64,
        alive: wp.array(dtype=wp.int32),
        qpos: wp.array2d(dtype=wp.float32),
        ctrl: wp.array2d(dtype=wp.float32),
    ):
        w = wp.tid()
        n = state.shape[1]
        for i in range(n):  # CPGBrain.update: x <- P x
            acc = f64(0.0)
            for j in range(n):
                acc += steps[w, i, j] * state[w, j]
            scratch[w, i] = acc
        for i in range(n):
            state[w, i] = scratch[w, i]
        if alive[w] == 0:
            return
        b = bound[w]
        for m in range(motor_to_cpg.shape[0]):  # RobotController.apply
            c = motor_to_cpg[m]
            a = state[w, 2 * c + 1]
            out = scale[w, c] * (
                f64(2.0) / (f64(1.0) + wp.pow(f64(2.718), f64(-2.0) * a / b)) - f64(1.0)
            )
            target = low[m] + wp.min(wp.max(out, f64(1e-5)), f64(0.99999)) * span[m]
            command = gain[m] * (target - f64(qpos[w, qpos_index[m]]))
            command = wp.min(wp.max(command, -max_speed), max_speed)
            ctrl[w, ctrl_index[m]] = wp.float32(command)

    @wp.kernel(enable_backward=False)
    def count_contacts(
        nacon: wp.array(dtype=wp.int32),
        geom: wp.array(dtype=wp.vec2i),
        worldid: wp.array(dtype=wp.int32),
        efc_address: wp.array2d(dtype=wp.int32),
        owner: wp.array(dtype=wp.int32),
        index: wp.int32,
        counts: wp.array(dtype=wp.int32),
    ):
        c = wp.tid()
        if c >= nacon[0]:
            return
        g = geom[c]
        mine1 = 0
        mine2 = 0
        if g[0] >= 0 and owner[g[0]] == index:  # geom -1: a flex's side of the contact
            mine1 = 1
        if g[1] >= 0 and owner[g[1]] == index:
            mine2 = 1
        if mine1 != mine2 and efc_address[c, 0] >= 0:  # in the solver: exclude == 0
            wp.atomic_add(counts, worldid[c], 1)

    _kernels.update(brain_tick=brain_tick, count_contacts=count_contacts)
    return _kernels


def run_group(setup: _Setup, brains: list[CPGBrain], managers: list[RobotManager]) -> np.ndarray:
    """A generation on MuJoCo Warp: simulate every candidate in one batch, feeding its
    manager; returns which ones diverged."""
    wp, mjw = _modules()
    kernels = _get_kernels()
    compiled = _compile(setup.world, setup.name)
    n = len(brains)
    settings, ctl, record = setup.settings, setup.controller, setup.record
    model = setup.world.model
    period = ctl.period
    dt = model.opt.timestep
    body = (
        mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, record.canonical_body)
        if record.canonical_body
        else -1
    )

    with wp.ScopedDevice(compiled.device):
        batch = _batch(compiled, n)
        data, wmodel = batch.data, compiled.model

        def array(values: Any, dtype: Any) -> Any:
            return wp.array(np.ascontiguousarray(values), dtype=dtype)

        f64, i32 = wp.float64, wp.int32
        steps = array(np.stack([b.rk4_matrix(period) for b in brains]), f64)
        state = array(np.stack([b.state for b in brains]), f64)
        scratch = wp.zeros(state.shape, dtype=f64)
        scale = array(np.stack([b._scale for b in brains]), f64)
        bounds = array([b.bound for b in brains], f64)
        motor_to_cpg = array(brains[0]._motor_to_cpg.astype(np.int32), i32)
        low, span, gain = (
            array(v.astype(np.float64), f64) for v in (ctl._low, ctl._span, ctl._gain)
        )
        qpos_index = array(ctl._qpos.astype(np.int32), i32)
        ctrl_index = array(ctl._ctrl.astype(np.int32), i32)
        alive = wp.ones(n, dtype=i32)
        tick_inputs = [
            steps, state, scratch, scale, bounds, motor_to_cpg, low, span, gain,
            qpos_index, ctrl_index, float(MAX_SERVO_SPEED), alive, data.qpos, data.ctrl,
        ]  # fmt: skip
        sizing = int(
            mjw.OverflowType.NEFC
            | mjw.OverflowType.NJMAX_NNZ
            | mjw.OverflowType.BROADPHASE
            | mjw.OverflowType.NARROWPHASE
            | mjw.OverflowType.CCD
        )
        badqacc = int(mjw.OverflowType.BADQACC)
        signature = int(mujoco.mjtState.mjSTATE_INTEGRATION)

        failed = np.zeros(n, dtype=bool)
        sample_period = 1.0 / settings.pose_update_frequency
        now = setup.start_time  # float64, advanced as mj_step advances d.time
        callbacks = [[period, now + period, 0], [sample_period, now + sample_period, 1]]
        remaining = round(setup.duration() / dt)
        samples = _Feeder(managers, record, body)  # the managers' updates, on a thread
        try:
            while remaining > 0:
                nearest = min(c[1] for c in callbacks)
                to_next = max(1, math.ceil((nearest - now) / dt - 1e-9))
                chunk = min(remaining, to_next, _CHECK_EVERY)
                for _ in range(chunk):
                    wp.capture_launch(batch.step)
                    now += dt
                remaining -= chunk
                overflow = data.overflow.numpy()
                if (overflow & sizing).any():
                    raise SimulationError(_overflow_message(mjw, overflow & sizing, compiled))
                bad = (overflow & badqacc) != 0
                for values in (data.qpos.numpy(), data.qvel.numpy(), data.qacc.numpy()):
                    bad |= ~(np.abs(values) <= _MAXVAL).all(axis=1)  # NaN compares False
                new = bad & ~failed
                if new.any():  # back to the start, no longer driven: cannot flood the pool
                    failed |= new
                    alive.assign(np.where(failed, 0, 1).astype(np.int32))
                    frozen = wp.array(new, dtype=wp.bool)
                    mjw.set_state(wmodel, data, batch.initial, signature, frozen)
                ids = np.flatnonzero(~failed)
                if not len(ids):
                    break
                due = now + 0.5 * dt
                for callback in callbacks:
                    if not callback_due(callback, due):
                        continue
                    kind = callback[2]
                    if kind == 0:  # brain tick: every CPG and servo command on the device
                        wp.launch(kernels["brain_tick"], dim=n, inputs=tick_inputs)
                    else:  # pose sample: poses and contacts of the current state
                        wp.capture_launch(batch.sample)
                        xpos = data.xpos.numpy()[:, max(body, 0)].astype(np.float64)
                        xquat = data.xquat.numpy()[:, max(body, 0)].astype(np.float64)
                        samples.put(now, ids, xpos, xquat, batch.counts.numpy().copy())
        finally:
            samples.close()
    return failed


class _Feeder:
    """Feeds the pose samples to the candidates' managers on a thread of its own, while the
    device steps on (the GIL is free while Warp runs): each manager gets the same updates in
    the same order as when fed in line."""

    def __init__(self, managers: list[RobotManager], record: Any, body: int):
        self._queue: queue.SimpleQueue[tuple | None] = queue.SimpleQueue()
        self._managers, self._record, self._body = managers, record, body
        self._error: BaseException | None = None
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()

    def put(
        self, time: float, ids: np.ndarray, xpos: np.ndarray, xquat: np.ndarray, counts: np.ndarray
    ) -> None:
        if self._error is not None:
            raise self._error
        self._queue.put((time, ids, xpos, xquat, counts))

    def _run(self) -> None:
        from ..simulation.world import model_frame_pose

        record, body = self._record, self._body
        while (item := self._queue.get()) is not None:
            if self._error is not None:
                continue
            time, ids, xpos, xquat, counts = item
            try:
                for i in ids.tolist():
                    pose = record.pose if body < 0 else model_frame_pose(record, xpos[i], xquat[i])
                    self._managers[i].update(time, pose, contacts=int(counts[i]))
            except BaseException as exc:  # re-raised by close
                self._error = exc

    def close(self) -> None:
        self._queue.put(None)
        self._thread.join()
        if self._error is not None:
            raise self._error


def _overflow_message(mjw: Any, flags: np.ndarray, compiled: _Compiled) -> str:
    names = sorted(
        {
            f.name
            for f in mjw.OverflowType
            if f.value and not f.value & (f.value - 1) and (np.bitwise_or.reduce(flags) & f.value)
        }
    )
    return (
        f"MuJoCo Warp ran out of room in {int((flags != 0).sum())} world(s) ({', '.join(names)}) "
        f"with {compiled.nconmax} contacts and {compiled.njmax} constraint rows per world "
        f"(`warp_batch.contact_sizes`); the CPU device has no such limit"
    )
