"""The embedded, synchronous simulation world: load SDF, insert and delete models, step, query.

Everything else (the simulator server, evaluators, the CLI) wraps this class. Models are
inserted into the live `MjSpec` and the world is recompiled with ``spec.recompile``, which keeps
the state of every other model bitwise. Simulated time is the only clock.
"""

from __future__ import annotations

import copy
import heapq
import math
import os
import time as wallclock
import warnings
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, replace
from pathlib import Path

import mujoco
import numpy as np

from ..errors import InstabilityWarning, SDFError, SimulationError
from ..SDF import elements as E
from ..SDF.frames import model_placement, world_frame_graph
from ..SDF.math import Pose, Quaternion, Vector3
from ..SDF.parser import _describe, load_world, parse, parse_string
from ..SDF.resolver import ModelPath
from . import compiled_ticks
from .compiler import (
    CompiledModel,
    add_light,
    assign_friction_priorities,
    new_spec,
    remove_model,
    tune_compiled,
)
from .flat_compiler import add_model_fast
from .plugins import ModelPlugin, plugin_class
from .render import ClosesOnExit
from .samplers import PoseSampler, SampleBuffer, SampleFn

__all__ = [
    "DEFAULT_WORLD_SDF",
    "Contact",
    "Instability",
    "ModelSummary",
    "World",
    "load_entity",
    "model_frame_pose",
]

DEFAULT_WORLD_SDF = """<sdf version="1.6">
  <world name="default">
    <light name="sun" type="directional">
      <cast_shadows>true</cast_shadows>
      <pose>0 0 10 0 0 0</pose>
      <diffuse>0.8 0.8 0.8 1</diffuse>
      <specular>0.2 0.2 0.2 1</specular>
      <attenuation><range>1000</range><constant>0.9</constant><linear>0.01</linear>
        <quadratic>0.001</quadratic></attenuation>
      <direction>-0.5 0.1 -0.9</direction>
    </light>
    <model name="ground_plane">
      <static>true</static>
      <link name="link">
        <collision name="collision">
          <geometry><plane><normal>0 0 1</normal><size>100 100</size></plane></geometry>
          <surface><friction><ode><mu>100</mu><mu2>50</mu2></ode></friction></surface>
        </collision>
        <visual name="visual">
          <cast_shadows>false</cast_shadows>
          <geometry><plane><normal>0 0 1</normal><size>100 100</size></plane></geometry>
          <material><diffuse>0.7 0.7 0.7 1</diffuse></material>
        </visual>
      </link>
    </model>
  </world>
</sdf>"""

ModelSource = E.Model | E.Light | str | os.PathLike[str] | bytes
_DIVERGENCE = (
    mujoco.mjtWarning.mjWARN_BADQPOS,
    mujoco.mjtWarning.mjWARN_BADQVEL,
    mujoco.mjtWarning.mjWARN_BADQACC,
)
_IDENTITY = Pose()
_COMPILED_TICKS = True  # planned controller ticks step in `compiled_ticks` where it loads
_CHECK_EVERY = 100  # steps between stability checks (a check costs about one microsecond)
_CAPACITY = (mujoco.mjtWarning.mjWARN_CONTACTFULL, mujoco.mjtWarning.mjWARN_CNSTRFULL)
# what `World._reindex` builds from the compiled model and the model records
_INDEX = (
    "_body_owner",
    "_model_dofs",
    "_model_qpos",
    "_canonical_ids",
    "_canonical_offsets",
    "_model_index",
    "_dof_owner",
    "_geom_model",
)


@dataclass(frozen=True)
class Contact:
    """One contact point between two links, in world coordinates."""

    model1: str
    link1: str
    model2: str
    link2: str
    position: Vector3
    normal: Vector3  # from the first to the second geom
    normal_force: float  # newtons, ≥ 0
    depth: float  # penetration in metres (positive = overlapping)
    collision1: str = ""  # the SDF <collision> names
    collision2: str = ""


@dataclass(frozen=True)
class Instability:
    """A divergence the world detected and recovered from."""

    time: float
    kind: str
    models: tuple[str, ...]

    def __str__(self) -> str:
        who = ", ".join(self.models) or "the world"
        return f"t={self.time:.3f} s: {self.kind} in {who}; its state was reset"


@dataclass(frozen=True)
class ModelSummary:
    """One model's state at the end of a run (what ``revolve simulate`` prints)."""

    name: str
    position: Vector3
    rpy: tuple[float, float, float]
    mass: float
    events: tuple[Instability, ...]

    @property
    def stable(self) -> bool:
        return not self.events


class _Callback:
    __slots__ = ("fn", "next_time", "order", "period")

    def __init__(self, fn: Callable[[World], None], period: float, next_time: float):
        self.fn, self.period, self.next_time = fn, period, next_time
        self.order = 0  # its place in `World._callbacks` when the due-heap was built


class _TickTable:
    """`compiled_ticks`' arrays for a set of planned ticks: periods, each controller's first
    target and motor, and every motor's addresses, gain, limit and targets, flattened."""

    __slots__ = ("arrays", "key", "period")

    def __init__(
        self, key: list[tuple[_Callback, object]], planned: list[compiled_ticks.PlannedTicks]
    ):
        self.key = key
        self.period = np.array([callback.period for callback, _ in key])
        rows = [ticks.targets for ticks in planned]
        motors = [len(ticks.gain) for ticks in planned]
        limit = planned[0].limit if planned else 0.0  # (no ticks: only samplers)
        self.arrays = (
            np.array([len(r) for r in rows], dtype=np.int64),  # ticks_end
            np.cumsum([0, *(r.size for r in rows[:-1])], dtype=np.int64),  # target_start
            np.cumsum([0, *motors], dtype=np.int64),  # motor_start
            _joined([t.qpos_address for t in planned], np.int64),
            _joined([t.ctrl_address for t in planned], np.int64),
            _joined([t.gain for t in planned], np.float64),
            _joined([r.ravel() for r in rows], np.float64),
            float(limit),
        )
        if any(t.limit != limit for t in planned):
            raise SimulationError("compiled steps: controllers with different speed limits")


def _joined(parts: list[np.ndarray], dtype: type) -> np.ndarray:
    """The parts end to end as one array of ``dtype`` (empty for no parts)."""
    return np.concatenate(parts).astype(dtype, copy=False) if parts else np.empty(0, dtype)


class World(ClosesOnExit):
    """A MuJoCo world built from SDF.

    ``World()`` starts with a ground plane and a sun; ``World("file.world")`` loads a world.
    ``model_path`` is searched for ``model://`` URIs before ``GAZEBO_MODEL_PATH``.
    ``timestep`` overrides the world's ``max_step_size``.
    """

    def __init__(
        self,
        world_file: str | os.PathLike[str] | E.World | None = None,
        *,
        model_path: Iterable[str | os.PathLike[str]] = (),
        timestep: float | None = None,
    ):
        self.model_path = ModelPath(model_path)
        if world_file is None:
            sdf_world = parse_string(DEFAULT_WORLD_SDF).worlds[0]
        elif isinstance(world_file, E.World):
            sdf_world = world_file
        else:
            path = Path(world_file)
            # the world's folder is searched for its models, and for models inserted later
            self.model_path = self.model_path.extended([path.parent])
            sdf_world = load_world(path, model_path=self.model_path)
        if timestep is not None and not timestep > 0:
            raise SimulationError(f"timestep must be positive, got {timestep}")
        self.sdf = sdf_world
        self.timestep = timestep or sdf_world.physics.max_step_size
        self.real_time_factor = sdf_world.physics.real_time_factor
        self._spec = new_spec(
            timestep=self.timestep, gravity=sdf_world.gravity, scene=sdf_world.scene
        )
        self._spec_shared = False
        self.spec.option.disableflags |= mujoco.mjtDisableBit.mjDSBL_AUTORESET
        self._lights: dict[str, E.Light] = {}  # world lights: the file's and inserted ones
        for light in sdf_world.lights:
            light = replace(light, name=light.name or "light")
            if light.name in self._lights:
                raise SDFError(f"world '{sdf_world.name}': duplicate light name '{light.name}'")
            self._add_light(light)
        self._records: dict[str, CompiledModel] = {}
        frames = world_frame_graph(sdf_world)
        for model in sdf_world.models:
            if model.name in self._records:
                raise SDFError(f"world '{sdf_world.name}': duplicate model name '{model.name}'")
            # relative_to another model or a world <frame>, and placement_frame, resolved
            self._records[model.name] = self._add_to_spec(model, frames.resolve(model.name))
        self._compile_afresh(template=False)

    def _compile_afresh(self, *, template: bool) -> None:
        """Compile the spec into a new model, with every model at rest where it was put, at
        time 0; start the models' plugins, or for a ``template`` leave them and the data to
        be made when first needed."""
        assign_friction_priorities(self.spec)
        try:
            self.model: mujoco.MjModel = self.spec.compile()
        except ValueError as exc:
            raise SimulationError(f"world '{self.sdf.name}' does not compile: {exc}") from None
        tune_compiled(self.model)
        self._data: mujoco.MjData | None = None
        self._init_runtime()
        if template:
            self._pending = set(self._records)
            return
        self._set_up(mujoco.MjData(self.model))
        for name in self._records:
            self._start_plugins(name)

    def _set_up(self, data: mujoco.MjData) -> None:
        """Make ``data`` (new, or reset) this world's, in its initial state: every model at
        rest where it was put, at time 0."""
        self._data = data
        for record in self._records.values():
            self._apply_initial_positions(record)
        mujoco.mj_forward(self.model, data)
        self._warning_counts = self._read_warnings()

    @property
    def spec(self) -> mujoco.MjSpec:
        """The world's `mujoco.MjSpec`: its models as added, before compiling. A fork shares
        its source's until either of them asks for it (it is copied then), so that forks
        which only run (evaluations) never copy it."""
        if self._spec_shared:
            self._spec = self._spec.copy()
            self._spec_shared = False
        return self._spec

    @property
    def data(self) -> mujoco.MjData:
        """The simulation's state (MuJoCo's data); a template world makes it when first asked
        for it (`extended`)."""
        data = self._data
        if data is None:
            self._set_up(mujoco.MjData(self.model))
            data = self._data
            assert data is not None
        return data

    @data.setter
    def data(self, data: mujoco.MjData) -> None:
        self._data = data

    def extended(self, model: E.Model, *, template: bool = False) -> World:
        """A new world of this world's spec and ``model``, compiled afresh: every model at
        rest where it was put, at time 0; ``model`` placed as a world file places its models.
        For a world built from a world file this is ``World`` of that world with ``model``
        added to its models, bit for bit, without putting the world's own models into a spec
        again: an evaluation builds each new body's world from its experiment's world so.

        A ``template`` is a world to fork (a body's world, which evaluations fork): its
        plugins start when first needed (`plugins`, a step, a reset) and its MuJoCo data is
        made when first asked for; until then its forks set up their own initial state, bit
        for bit the state they would copy, and a robot's controller and a data allocation
        (about 0.5 ms) are saved."""
        if model.name in self._records or model.name in self._lights:
            raise SimulationError(f"a model or light named '{model.name}' is already in the world")
        world = World.__new__(World)
        world.model_path = self.model_path
        world.sdf = replace(self.sdf, models=(*self.sdf.models, model))
        world.timestep, world.real_time_factor = self.timestep, self.real_time_factor
        world._spec, world._spec_shared = self._spec.copy(), False
        world._lights = dict(self._lights)
        world._records = {
            name: replace(record, actuators=list(record.actuators))
            for name, record in self._records.items()
        }
        # where the world file's frame graph puts the model: only its own frame is needed,
        # unless a placement_frame inside it says which of its frames the pose places
        shallow = model
        if not model.placement_frame:
            shallow = replace(model, links=(), joints=(), models=(), frames=())
        frames = world_frame_graph(replace(self.sdf, models=(*self.sdf.models, shallow)))
        world._records[model.name] = world._add_to_spec(model, frames.resolve(model.name))
        world._compile_afresh(template=template)
        return world

    def _init_runtime(self, index: World | None = None) -> None:
        """The state a world has besides its model and data: clocks, callbacks, indices (those
        of ``index``, a world of the same models compiled alike, when given: they are only
        ever replaced, never changed)."""
        self.paused = False
        self._realtime_anchor: tuple[float, float] | None = None  # (wall, simulated) time
        self._stale = False  # True when positions moved since the last mj_forward
        self._kinematics_stale = False  # True when body poses are behind qpos
        self._contacts_stale = False  # True when data.contact is behind qpos
        self.instabilities: list[Instability] = []
        self._callbacks: list[_Callback] = []  # in the order due callbacks run
        # (next_time, order, callback) of each callback, a heap: the step loop finds the next
        # due callback without a pass over all of them (an arena holds one per robot); None
        # when it must be rebuilt from `_callbacks` (`_schedule_changed`)
        self._due: list[tuple[float, int, _Callback]] | None = None
        self._ticks: _TickTable | None = None  # the last compiled steps' planned ticks
        self._samples: SampleBuffer | None = None  # and their samplers' rows
        self._renderer = None
        self._plugins: dict[str, list[ModelPlugin]] = {}
        self._pending: set[str] = set()  # models whose plugins start when first needed
        if index is None:
            self._reindex()
        else:
            for name in _INDEX:
                setattr(self, name, getattr(index, name))

    def fork(
        self,
        *,
        plugins: Mapping[str, Sequence[E.Plugin]] | None = None,
        share_model: bool = False,
        data: mujoco.MjData | None = None,
    ) -> World:
        """A new world with this world's models in their current state, and its own copy of
        the compiled model and data: stepping one never changes the other.

        No callbacks are carried over; every model's plugins start afresh in the new world.
        ``plugins`` gives a model other top-level plugin elements (e.g. another brain for the
        same body), in place of its own; they must need what the replaced ones prepared
        (the same actuators). Forking costs about 1.5 ms against ~10 ms for building a
        robot's world, which is what lets evaluations of one body with many brains reuse it.

        ``share_model`` steps this world's compiled model itself instead of a copy, for forks
        that only step and query (an evaluation: nothing in a run writes to the compiled
        model; inserting or deleting a model recompiles into a new one). ``data`` is a spare
        `mujoco.MjData` of the model the new world steps (a finished fork's, with
        ``share_model``) to hold its state instead of a new one: it is overwritten, the same
        state bit for bit. Each saves an allocation of a few hundred microseconds to a few
        milliseconds (MuJoCo's data holds a 14 MB arena).
        """
        replaced = dict(plugins or {})
        unknown = sorted(set(replaced) - set(self._records))
        if unknown:
            raise SimulationError(f"fork: no model named {', '.join(map(repr, unknown))}")
        world = World.__new__(World)
        world.model_path = self.model_path
        world.sdf, world.timestep = self.sdf, self.timestep
        world.real_time_factor = self.real_time_factor
        world._spec, world._spec_shared = self._spec, True
        self._spec_shared = True
        world.model = self.model if share_model else copy.copy(self.model)
        fresh = data is None
        if data is None:
            data = mujoco.MjData(world.model)
        elif data.model is not world.model or data is self._data:
            raise SimulationError("fork: the spare data must be another of the model it steps")
        world._lights = dict(self._lights)
        world._records = {}
        for name, record in self._records.items():
            if name in replaced:
                new = tuple(replaced[name])
                record = replace(
                    record,
                    model=replace(record.model, plugins=new),
                    plugins=[(s, p) for s, p in record.plugins if s] + [("", p) for p in new],
                )
            world._records[name] = replace(record, actuators=list(record.actuators))
        world._init_runtime(index=self)
        if self._data is None:  # a template not set up: the fork sets up its initial state
            if not fresh:
                mujoco.mj_resetData(world.model, data)
            world._set_up(data)
        else:
            world._data = data
            mujoco.mj_copyData(data, world.model, self._data)
            world._stale, world._kinematics_stale = self._stale, self._kinematics_stale
            world._contacts_stale = self._contacts_stale
            world._warning_counts = world._read_warnings()
        for name in world._records:
            world._start_plugins(name)
        return world

    # --- structure -----------------------------------------------------------------------------
    def model_names(self) -> list[str]:
        """Names of the models in the world, in insertion order."""
        return list(self._records)

    def record(self, name: str) -> CompiledModel:
        """How model ``name`` was compiled (its bodies, joints, plugins...)."""
        try:
            return self._records[name]
        except KeyError:
            raise SimulationError(
                f"no model named '{name}' in the world "
                f"(models: {', '.join(self._records) or 'none'})"
            ) from None

    def light_names(self) -> list[str]:
        """Names of the world's lights (the world file's, then inserted ones), in order.

        Lights inside models (a link's ``<light>``) are part of their model, not listed here.
        """
        return list(self._lights)

    def light(self, name: str) -> E.Light:
        """World light ``name`` as SDF (its pose is where it is: world lights do not move)."""
        try:
            return self._lights[name]
        except KeyError:
            raise SimulationError(
                f"no light named '{name}' in the world "
                f"(lights: {', '.join(self._lights) or 'none'})"
            ) from None

    def insert_model(
        self, source: ModelSource, pose: Pose | Vector3 | None = None, *, name: str | None = None
    ) -> str:
        """Insert a model (object, SDF text, file or ``model://NAME``); returns its name.

        ``pose`` replaces the model's own pose. The state of every other model is kept bitwise.
        A model that fails to parse or compile raises and leaves the world as it was.

        Like Gazebo's insert, SDF holding no ``<model>`` but a single ``<light>`` (the `sun`
        model) adds a world light instead, named ``name`` or the light's own name, at
        ``pose`` or its own pose; it is listed by `light_names` and removed by `delete_model`.
        Models and world lights share one namespace: a name either uses is refused.
        """
        entity = load_entity(source, model_path=self.model_path)
        if name:
            entity = replace(entity, name=name)
        kind = "light" if isinstance(entity, E.Light) else "model"
        if entity.name in self._records or entity.name in self._lights:
            what = "model" if entity.name in self._records else "light"
            raise SimulationError(f"a {what} named '{entity.name}' is already in the world")
        if "::" in entity.name or not entity.name:
            raise SimulationError(f"invalid {kind} name '{entity.name}'")
        placement = None
        if pose is not None:
            placement = Pose(pose) if isinstance(pose, Vector3) else pose
        if isinstance(entity, E.Light):
            return self._insert_light(entity, placement)
        model = entity
        if placement is not None and model.placement_frame:
            # ``pose`` places the model's placement_frame, as an <include><pose> does
            placement = model_placement(replace(model, pose=E.FramedPose.of(placement)))
        record = self._add_to_spec(model, placement)
        try:
            self._recompile()
        except Exception:
            remove_model(self.spec, record)
            assign_friction_priorities(self.spec)
            raise
        self._records[model.name] = record
        self._reindex()
        self._apply_initial_positions(record)
        mujoco.mj_forward(self.model, self.data)
        try:
            self._start_plugins(model.name)
        except Exception:
            self.delete_model(model.name)
            raise
        return model.name

    def _insert_light(self, light: E.Light, pose: Pose | None) -> str:
        if pose is not None:
            light = replace(light, pose=E.FramedPose.of(pose))
        self._add_light(light)
        try:
            self._recompile()
        except Exception:
            self._remove_light(light.name)
            assign_friction_priorities(self.spec)
            raise
        self._forward_after_recompile()
        return light.name

    def _add_light(self, light: E.Light) -> None:
        """Put world light ``light`` into the spec (not compiled yet) and the light list."""
        existed = self.spec.light(light.name) is not None
        try:
            add_light(self.spec.worldbody, light, "")
        except Exception as exc:
            element = None if existed else self.spec.light(light.name)
            if element is not None:  # added, then refused (e.g. an unknown type): take it out
                self.spec.delete(element)
            if isinstance(exc, ValueError):  # MuJoCo's refusal, e.g. a repeated name
                raise SimulationError(f"light '{light.name}' cannot be added: {exc}") from None
            raise
        self._lights[light.name] = light

    def _remove_light(self, name: str) -> None:
        element = self.spec.light(name)
        if element is not None:
            self.spec.delete(element)
        del self._lights[name]

    def _add_to_spec(self, model: E.Model, pose: Pose | None) -> CompiledModel:
        """Compile ``model`` into the spec and let its plugins add what they need."""
        record = add_model_fast(self.spec, model, pose=pose, model_path=self.model_path)
        try:
            for _scope, plugin in record.plugins:
                cls = plugin_class(plugin.filename)
                if cls is not None:
                    cls.prepare(self.spec, record, plugin)
        except Exception:
            remove_model(self.spec, record)
            raise
        return record

    def _start_pending(self) -> None:
        pending, self._pending = self._pending, set()
        for name in self._records:
            if name in pending:
                self._start_plugins(name)

    def _start_plugins(self, name: str) -> None:
        record = self._records[name]
        started = self._plugins.setdefault(name, [])
        for _scope, plugin in record.plugins:
            cls = plugin_class(plugin.filename)
            if cls is not None:
                started.append(cls(self, record, plugin))

    def plugins(self, name: str) -> list[ModelPlugin]:
        """The running plugins of model ``name`` (e.g. its robot controller)."""
        self.record(name)
        if self._pending:
            self._start_pending()
        return list(self._plugins.get(name, []))

    def delete_model(self, name: str) -> None:
        """Remove a model, or a world light (Gazebo's entity delete); the rest keep their state."""
        if name not in self._records and name in self._lights:
            self.delete_light(name)
            return
        record = self.record(name)
        self._pending.discard(name)
        for plugin in self._plugins.pop(name, []):
            plugin.detach()
        remove_model(self.spec, record)
        del self._records[name]
        self._recompile()
        self._forward_after_recompile()

    def delete_light(self, name: str) -> None:
        """Remove world light ``name`` (the world file's or an inserted one)."""
        light = self.light(name)
        self._remove_light(name)
        try:
            self._recompile()
        except Exception:
            self._add_light(light)
            raise
        self._forward_after_recompile()

    def _forward_after_recompile(self) -> None:
        self._reindex()
        mujoco.mj_forward(self.model, self.data)

    def _recompile(self) -> None:
        assign_friction_priorities(self.spec)
        try:
            model, data = self.spec.recompile(self.model, self.data)
        except ValueError as exc:
            raise SimulationError(f"model does not compile: {exc}") from None
        tune_compiled(model)
        # The MjData that recompile returns steps ~10 % slower than a freshly allocated one
        # (measured with mujoco 4.0.1, bench/step_overhead.py); copy the state into a new one.
        fresh = mujoco.MjData(model)
        mujoco.mj_copyData(fresh, model, data)
        self.model, self.data = model, fresh

    def _reindex(self) -> None:
        """Map MuJoCo ids back to SDF names after each (re)compile."""
        m = self.model
        self._body_owner: dict[int, tuple[str, str]] = {}
        self._model_dofs: dict[str, np.ndarray] = {}
        self._model_qpos: dict[str, np.ndarray] = {}
        self._canonical_ids: dict[str, int] = {}
        # each model's canonical-body-to-model-frame pose; None where it is the identity
        self._canonical_offsets: dict[str, Pose | None] = {
            name: None if record.canonical_to_model == _IDENTITY else record.canonical_to_model
            for name, record in self._records.items()
        }
        self._model_index: dict[str, int] = {}
        body_model = np.full(m.nbody, -1, dtype=np.intp)
        dof_owner = np.full(m.nv, -1)
        names = list(self._records)
        for index, (model_name, record) in enumerate(self._records.items()):
            self._model_index[model_name] = index
            dofs, qpos = [], []
            bodies = [*record.bodies.items(), *((None, b) for b in record.auxiliary_bodies)]
            for scoped, body_name in bodies:
                bid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, body_name)
                if scoped is not None:  # a link (auxiliary bodies only own DOFs)
                    self._body_owner[bid] = (model_name, scoped)
                body_model[bid] = index
                for j in range(m.body_jntadr[bid], m.body_jntadr[bid] + m.body_jntnum[bid]):
                    width_q, width_v = _joint_widths(m.jnt_type[j])
                    qpos.extend(range(m.jnt_qposadr[j], m.jnt_qposadr[j] + width_q))
                    dofs.extend(range(m.jnt_dofadr[j], m.jnt_dofadr[j] + width_v))
            if record.canonical_body:
                self._canonical_ids[model_name] = mujoco.mj_name2id(
                    m, mujoco.mjtObj.mjOBJ_BODY, record.canonical_body
                )
            self._model_dofs[model_name] = np.array(dofs, dtype=int)
            self._model_qpos[model_name] = np.array(qpos, dtype=int)
            dof_owner[dofs] = index
        self._dof_owner = [names[i] if i >= 0 else "" for i in dof_owner]
        self._geom_model: list[int] = body_model[m.geom_bodyid].tolist()  # model index or -1

    def _apply_initial_positions(self, record: CompiledModel) -> None:
        for joint, q0 in record.initial_positions.items():
            self.data.joint(joint).qpos[0] = q0

    # --- time ----------------------------------------------------------------------------------
    @property
    def time(self) -> float:
        """Simulated time in seconds."""
        return float(self.data.time)

    def pause(self) -> None:
        """Stop `run_for` from advancing time (`step` still advances, like Gazebo's step)."""
        self.paused = True
        self._realtime_anchor = None

    def resume(self) -> None:
        self.paused = False

    def step(self, n: int = 1, *, until: Callable[[], bool] | None = None) -> int:
        """Advance ``n`` physics steps, running due callbacks (controllers, video frames);
        returns the number of steps taken. ``until``, asked after each stretch of steps that
        ends with Python's work (callbacks, stability checks), stops it early when True: an
        arena stops where a robot diverged. The steps left can be taken by another call, with
        the same results as one call."""
        if n < 0:
            raise SimulationError(f"cannot step a negative number of steps ({n})")
        if self._pending:
            self._start_pending()
        remaining = n
        model = None
        while remaining > 0:  # in C between callbacks: a few µs of Python a chunk
            if self.model is not model:  # a callback may have recompiled the world
                model = self.model
                dt = model.opt.timestep
            data = self.data
            chunk = min(remaining, _CHECK_EVERY)
            due = self._due if self._due is not None else self._due_heap()
            if due and _COMPILED_TICKS:
                compiled = self._step_compiled(remaining, dt)
                if compiled is not None:  # these steps ran compiled, with their planned ticks
                    done, python_due = compiled
                    self._stale = self._kinematics_stale = self._contacts_stale = True
                    remaining -= done
                    if python_due:  # the end of a chunk with Python's work: as below
                        if data.warning.number.tolist() != self._warning_counts:
                            self._check_stability()
                        self._run_due_callbacks(dt)
                        if until is not None and until():
                            break
                    continue
            if due:
                # the steps until the nearest callback is due by `_run_due_callbacks`' test
                # (within half a step): the clock's rounding drift then never delays a
                # callback by a step, so when callbacks run does not depend on the chunks
                chunk = min(chunk, max(1, math.ceil((due[0][0] - data.time) / dt - 0.5)))
            mujoco.mj_step(model, data, nstep=chunk)
            self._stale = self._kinematics_stale = self._contacts_stale = True
            remaining -= chunk
            if data.warning.number.tolist() != self._warning_counts:
                self._check_stability()
            if due:
                self._run_due_callbacks(dt)
            if until is not None and until():
                break
        return n - remaining

    def prepare_compiled_steps(self) -> None:
        """Make the compiled step loop ready now (`compiled_ticks.available`: numba loads or
        compiles its code) when this world has model plugins whose ticks may be planned, so
        that the first steps of a live view do not wait on it, nor a Ctrl-C land in numba's
        compiler; a world without plugins loads nothing."""
        if _COMPILED_TICKS and (self._plugins or self._pending):
            compiled_ticks.available()

    def run_for(self, seconds: float, *, realtime: bool = False) -> int:
        """Advance ``seconds`` of simulated time; returns the number of steps taken.

        While paused nothing happens (returns 0). With ``realtime`` the call sleeps so that
        simulated time follows wall-clock time scaled by the world's real-time factor.
        """
        if self.paused:
            return 0
        if seconds < 0 or not math.isfinite(seconds):
            raise SimulationError(f"cannot run for {seconds} s")
        n = round(seconds / self.model.opt.timestep)
        if not realtime:
            self.step(n)
            return n
        factor = self.real_time_factor or 1.0
        now = wallclock.perf_counter()
        anchor = self._realtime_anchor
        # Keep pacing across consecutive calls (time spent between them, e.g. drawing a
        # viewer frame, is made up); start over after a pause or when far behind.
        if anchor is None or (now - anchor[0]) - (self.time - anchor[1]) / factor > 0.25:
            anchor = self._realtime_anchor = (now, self.time)
        batch = max(1, round(0.01 / self.model.opt.timestep))  # sync every 10 ms simulated
        done = 0
        while done < n:
            k = min(batch, n - done)
            self.step(k)
            done += k
            ahead = (self.time - anchor[1]) / factor - (wallclock.perf_counter() - anchor[0])
            if ahead > 0:
                wallclock.sleep(ahead)
        return n

    def add_callback(self, fn: Callable[[World], None], period: float) -> Callable[[], None]:
        """Call ``fn(world)`` every ``period`` seconds of simulated time, from now on.

        Returns a function that removes the callback. Controllers and video recorders use this.
        """
        if not period > 0:
            raise SimulationError(f"callback period must be positive, got {period}")
        callback = _Callback(fn, period, self.time + period)
        self._callbacks.append(callback)
        self._schedule_changed()

        def remove() -> None:
            if callback in self._callbacks:
                self._callbacks.remove(callback)
                self._schedule_changed()

        return remove

    def add_sampler(
        self, names: Sequence[str], period: float, fn: SampleFn, *, contacts: bool = False
    ) -> Callable[[], None]:
        """Call ``fn(time, poses, contacts)`` every ``period`` seconds, as `add_callback`
        would, with the poses of the models ``names`` (`model_poses`) and, with
        ``contacts``, the `contact_count` of each (else None).

        The compiled step loop takes these samples itself and hands them over when it stops,
        in time order, before any other callback runs and before `step` returns (`samplers`):
        ``fn`` must only record what it gets. Returns a function that removes the sampler.
        """
        for name in names:
            self.record(name)  # raises: no such model
        return self.add_callback(PoseSampler(names, fn, contacts=contacts), period)

    def _step_compiled(self, remaining: int, dt: float) -> tuple[int, bool] | None:
        """Up to ``remaining`` steps in `compiled_ticks`' loop, when callbacks with planned
        ticks (`PlannedTicks`) are due before any other: (steps taken, whether it stopped at
        a chunk's end that Python must finish), or None (then Python steps the next chunk)."""
        planned: list[tuple[_Callback, compiled_ticks.PlannedTicks]] = []
        samplers: list[_Callback] = []
        python_next = math.inf
        for callback in self._callbacks:
            fn = callback.fn
            # (flexes' contacts take a `forward`: `_detect_contacts`)
            if type(fn) is PoseSampler and not (fn.contacts and self.model.nflex):
                samplers.append(callback)
                continue
            planned_ticks = getattr(getattr(fn, "__self__", None), "planned_ticks", None)
            ticks = planned_ticks(self, fn) if planned_ticks is not None else None
            if ticks is None:
                python_next = min(python_next, callback.next_time)
            else:
                planned.append((callback, ticks))
        if not planned and not samplers:
            return None
        compiled_next = min(c.next_time for c in (*(c for c, _ in planned), *samplers))
        if python_next <= compiled_next:
            return None  # Python is due first: nothing to gain
        run = compiled_ticks.kernel()  # numba: loaded only by worlds with planned ticks or samplers
        if run is None:
            return None
        layout = compiled_ticks.contact_layout()
        if layout is None and any(c.fn.contacts for c in samplers):
            python_next = min(python_next, *(c.next_time for c in samplers if c.fn.contacts))
            samplers = [c for c in samplers if not c.fn.contacts]
            if python_next <= compiled_next or not (planned or samplers):
                return None
        table = self._tick_table(planned)
        buffer = self._sample_buffer(samplers)
        next_time = np.array([c.next_time for c, _ in planned])
        tick = np.array([t.first for _, t in planned], dtype=np.int64)
        sample_next = np.array([c.next_time for c in samplers])
        sample_row = np.zeros(len(samplers), dtype=np.int64)
        data = self.data
        counts = np.array(self._warning_counts, dtype=data.warning.number.dtype)
        done, time, status = run(
            self.model._address, data._address, remaining, data.time, dt, _CHECK_EVERY,
            data.warning.number, counts, data.qpos, data.ctrl, python_next, next_time,
            table.period, tick, *table.arrays,
            sample_next, buffer.period, sample_row, np.full_like(sample_row, buffer.time.shape[1]),
            buffer.contacts, buffer.body_start, buffer.bodies, buffer.body_model, data.xpos,
            data.xquat, buffer.geom_model, buffer.counts, layout or (0, 0, 0, 0, 0),
            buffer.time, buffer.pose, buffer.value,
        )  # fmt: skip
        if time != data.time:  # an integrator that keeps time otherwise: never seen
            raise SimulationError(f"compiled steps: the clock reads {data.time}, not {time}")
        for (callback, ticks), due, row in zip(
            planned, next_time.tolist(), tick.tolist(), strict=True
        ):
            callback.next_time = due
            if row != ticks.first:
                ticks.advance(row)
        for callback, due in zip(samplers, sample_next.tolist(), strict=True):
            callback.next_time = due
        self._schedule_changed()
        rows = sample_row.tolist()
        if any(rows):
            buffer.deliver(self, rows, [self._callbacks.index(c) for c in samplers])
        return done, status == compiled_ticks.PYTHON_DUE

    def _sample_buffer(self, samplers: list[_Callback]) -> SampleBuffer:
        """The compiled loop's arrays for these samplers (kept while the same ones sample
        the same compiled model)."""
        key = [self.model, *samplers]
        cached = self._samples
        if cached is not None and cached.key == key:
            return cached
        self._samples = buffer = SampleBuffer(self, key, [(c.period, c.fn) for c in samplers])
        return buffer

    def _tick_table(
        self, planned: list[tuple[_Callback, compiled_ticks.PlannedTicks]]
    ) -> _TickTable:
        """The compiled loop's fixed arrays for these planned ticks (kept while the same
        plans are due: a plan lasts up to 64 ticks)."""
        key = [(callback, ticks) for callback, ticks in planned]
        cached = self._ticks
        if cached is not None and cached.key == key:
            return cached
        self._ticks = table = _TickTable(key, [ticks for _, ticks in planned])
        return table

    def _schedule_changed(self) -> None:
        """Callbacks were added, removed, reordered or given other times: the due-heap is
        rebuilt from `_callbacks` when next needed."""
        self._due = None

    def _due_heap(self) -> list[tuple[float, int, _Callback]]:
        for order, callback in enumerate(self._callbacks):
            callback.order = order
        self._due = [(c.next_time, c.order, c) for c in self._callbacks]
        heapq.heapify(self._due)
        return self._due

    def _run_due_callbacks(self, dt: float) -> None:
        """Run the callbacks due at this step (within half a step), in `_callbacks`' order,
        each moved on to its next time first. A callback that a callback removes still runs
        this once; one it adds runs from its own next time on."""
        now = self.data.time + 0.5 * dt
        due = self._due if self._due is not None else self._due_heap()
        if not due or due[0][0] > now:
            return
        running = []
        while due and due[0][0] <= now:
            running.append(heapq.heappop(due))
        if len(running) > 1:
            running.sort(key=lambda entry: entry[1])
        for _, order, callback in running:
            callback.next_time += callback.period * max(
                1, math.floor((now - callback.next_time) / callback.period) + 1
            )
            if self._due is due:  # not rebuilt meanwhile (then it holds the new time)
                heapq.heappush(due, (callback.next_time, order, callback))
            callback.fn(self)

    def reset(self, *, time: bool = True, models: bool = True) -> None:
        """Revolve's reset: ``models`` puts every model back where it was inserted (at rest),
        ``time`` sets the clock to zero (``rall`` = both)."""
        if self._pending:
            self._start_pending()
        saved_time = self.data.time
        self._realtime_anchor = None
        if models:
            mujoco.mj_resetData(self.model, self.data)
            for record in self._records.values():
                self._apply_initial_positions(record)
            self.data.time = saved_time
        if time:
            self.data.time = 0.0
            for callback in self._callbacks:
                callback.next_time = callback.period
            self._schedule_changed()
        mujoco.mj_forward(self.model, self.data)
        if models or time:
            for plugins in self._plugins.values():
                for plugin in plugins:
                    plugin.reset()

    # --- stability -----------------------------------------------------------------------------
    def _read_warnings(self) -> list[int]:
        # the array view (data.warning.number) costs ~1 µs; iterating the structs ~100 µs
        return self.data.warning.number.tolist()

    def _check_stability(self) -> None:
        """Warn of dropped contacts, and reset the models whose state diverged, when MuJoCo's
        warning counts rose (`step` calls this after each chunk whose counts changed)."""
        counts = self._read_warnings()
        if counts == self._warning_counts:
            return
        previous, self._warning_counts = self._warning_counts, counts
        for kind in _CAPACITY:
            if counts[kind] > previous[kind]:
                warnings.warn(
                    f"t={self.time:.3f} s: MuJoCo {kind.name} (too many contacts or "
                    f"constraints); some were dropped",
                    InstabilityWarning,
                    stacklevel=3,
                )
        diverged = [k for k in _DIVERGENCE if counts[k] > previous[k]]
        bad = ~np.isfinite(self.data.qvel) | ~np.isfinite(self.data.qacc)
        if not diverged and not bad.any() and np.isfinite(self.data.qpos).all():
            return
        culprits = sorted({self._dof_owner[i] for i in np.flatnonzero(bad) if self._dof_owner[i]})
        for kind in diverged:
            info = int(self.data.warning[kind].lastinfo)
            if kind != mujoco.mjtWarning.mjWARN_BADQPOS and 0 <= info < len(self._dof_owner):
                owner = self._dof_owner[info]
                if owner and owner not in culprits:
                    culprits.append(owner)
        kind_text = "/".join(k.name.removeprefix("mjWARN_") for k in diverged) or "NaN state"
        event = Instability(self.time, f"physics diverged ({kind_text})", tuple(culprits))
        self.instabilities.append(event)
        warnings.warn(str(event), InstabilityWarning, stacklevel=3)
        self._reset_models(culprits or list(self._records))

    def reset_model(self, name: str) -> None:
        """Put model ``name`` back where it was inserted, at rest; the others keep their state
        (what a learning brain's ``reset_robot_position`` asks for between evaluations)."""
        self.record(name)
        self._reset_models([name])

    def _reset_models(self, names: list[str]) -> None:
        """Put the named models back at their inserted pose, at rest; others keep their state."""
        m, d = self.model, self.data
        for name in names:
            qpos, dofs = self._model_qpos[name], self._model_dofs[name]
            d.qpos[qpos] = m.qpos0[qpos]
            d.qvel[dofs] = 0.0
            d.qacc_warmstart[dofs] = 0.0
            self._apply_initial_positions(self._records[name])
        bad = ~np.isfinite(d.qpos)
        if bad.any():  # anything else poisoned: start over
            mujoco.mj_resetData(m, d)
        d.qacc[:] = 0.0
        mujoco.mj_forward(m, d)

    @property
    def stable(self) -> bool:
        return not self.instabilities

    # --- queries -------------------------------------------------------------------------------
    def forward(self) -> None:
        """Recompute positions, velocities and contacts for the current state.

        `mujoco.mj_step` leaves ``xpos``, ``cvel`` and contacts at the state *before* its last
        integration, so queries call this first (it changes no state, only derived quantities).
        """
        if self._stale:
            mujoco.mj_forward(self.model, self.data)
            self._stale = self._kinematics_stale = self._contacts_stale = False

    def _kinematics(self) -> None:
        """Recompute body poses only (``mj_kinematics``, the first stage of ``mj_forward``,
        a fifth of its cost): what pose queries need, e.g. a fitness sample every 0.2 s."""
        if self._kinematics_stale:
            mujoco.mj_kinematics(self.model, self.data)
            self._kinematics_stale = False

    def _body_id(self, model: str, link: str) -> int:
        record = self.record(model)
        try:
            body = record.bodies[link]
        except KeyError:
            raise SimulationError(
                f"model '{model}' has no link '{link}' (links: {', '.join(record.bodies)})"
            ) from None
        return mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_BODY, body)

    def link_pose(self, model: str, link: str) -> Pose:
        """World pose of a link frame."""
        self._kinematics()
        bid = self._body_id(model, link)
        return Pose(Vector3.of(self.data.xpos[bid]), Quaternion.of(self.data.xquat[bid]))

    def model_pose(self, name: str) -> Pose:
        """World pose of the model frame (it moves with the canonical link)."""
        self._kinematics()
        record = self.record(name)
        if not record.canonical_body:
            return record.pose
        bid = self._canonical_ids[name]
        return model_frame_pose(record, self.data.xpos[bid], self.data.xquat[bid])

    def model_poses(self, names: Sequence[str]) -> list[Pose]:
        """`model_pose` of each of ``names``, read in one pass (an arena's pose samples)."""
        self._kinematics()
        ids = [self._canonical_ids.get(name, 0) for name in names]
        xpos, xquat = self.data.xpos[ids].tolist(), self.data.xquat[ids].tolist()
        return self._poses_from(names, zip(xpos, xquat, strict=True))

    def _poses_from(
        self, names: Sequence[str], bodies: Iterable[tuple[Sequence[float], Sequence[float]]]
    ) -> list[Pose]:
        """The model frames' poses of ``names`` from their canonical bodies' (xpos, xquat)."""
        offsets = self._canonical_offsets
        poses = []
        for name, (position, rotation) in zip(names, bodies, strict=True):
            record = self.record(name)
            if not record.canonical_body:
                poses.append(record.pose)
                continue
            pose = Pose(Vector3(*position), Quaternion(*rotation))
            offset = offsets[name]
            poses.append(pose if offset is None else pose * offset)
        return poses

    def link_velocity(self, model: str, link: str) -> tuple[Vector3, Vector3]:
        """(linear, angular) velocity of a link frame origin, in world coordinates."""
        self.forward()
        bid = self._body_id(model, link)
        out = np.zeros(6)
        mujoco.mj_objectVelocity(self.model, self.data, mujoco.mjtObj.mjOBJ_BODY, bid, out, 0)
        return Vector3.of(out[3:]), Vector3.of(out[:3])

    def model_velocity(self, name: str) -> tuple[Vector3, Vector3]:
        """(linear, angular) velocity of the model's canonical link."""
        record = self.record(name)
        if not record.canonical_body:
            return Vector3(), Vector3()
        scoped = next(s for s, b in record.bodies.items() if b == record.canonical_body)
        return self.link_velocity(name, scoped)

    def joint_position(self, model: str, joint: str) -> np.ndarray:
        """Position(s) of an SDF joint: one per MuJoCo joint it became (two for screw and for
        universal/revolute2, one for those with a zero-range axis, none for a weld)."""
        names = self.record(model).joints.get(joint)
        if names is None:
            raise SimulationError(f"model '{model}' has no joint '{joint}'")
        return np.array([self.data.joint(n).qpos[0] for n in names])

    def contacts(self, model: str | None = None) -> list[Contact]:
        """Active contacts (optionally only those touching ``model``)."""
        self.forward()
        m, d = self.model, self.data
        out: list[Contact] = []
        force = np.zeros(6)
        for i in range(d.ncon):
            c = d.contact[i]
            a = self._body_owner.get(int(m.geom_bodyid[c.geom1]), ("", ""))
            b = self._body_owner.get(int(m.geom_bodyid[c.geom2]), ("", ""))
            if model is not None and model not in (a[0], b[0]):
                continue
            mujoco.mj_contactForce(m, d, i, force)
            out.append(
                Contact(
                    a[0],
                    a[1],
                    b[0],
                    b[1],
                    Vector3.of(c.pos),
                    Vector3.of(c.frame[:3]),
                    float(force[0]),
                    float(-c.dist),
                    self._collision_name(c.geom1, a),
                    self._collision_name(c.geom2, b),
                )
            )
        return out

    def contact_count(self, model: str, data: mujoco.MjData | None = None) -> int:
        """The number of active contact points between ``model`` and any other model.

        This is the count a robot's ground-contact report carries (`RobotManager`'s
        ``contacts``): the points where the model's collisions touch the ground, an obstacle
        or another robot, as MuJoCo's solver enforces them (``exclude == 0``). Contacts among
        the model's own links are not contacts with the floor and are left out. The contacts
        are those of the current state (`_detect_contacts`); at a few microseconds, a fifth
        of a `forward` and less than a tenth of the `Contact` records of `contacts`,
        evaluations take one count with every pose sample.

        ``data`` is another `mujoco.MjData` of this world's compiled model whose contacts are
        current (e.g. one simulation of a `mujoco.batch.Batch`); it is read as it is.
        """
        index = self._model_index.get(model)
        if index is None:
            self.record(model)  # raises: no such model
        if data is None:
            self._detect_contacts()
            data = self.data
        n = data.ncon
        if n == 0:
            return 0
        contact = data.contact
        owner = self._geom_model
        count = 0
        # a plain loop: a few contacts at a time, where numpy's per-call overhead dominates
        for (g1, g2), excluded in zip(contact.geom.tolist(), contact.exclude.tolist(), strict=True):
            mine1 = g1 >= 0 and owner[g1] == index  # geom −1: a flex's side of the contact
            mine2 = g2 >= 0 and owner[g2] == index
            if mine1 != mine2 and not excluded:
                count += 1
        return count

    def _detect_contacts(self) -> None:
        """Make ``data.contact`` that of the current state, without a full `forward`.

        `mj_step` leaves the contacts of the state before its last integration. Collision
        detection alone (``mj_kinematics`` then ``mj_collision``, ``mj_forward``'s own first
        stages, so the same contacts bitwise) costs about a fifth of ``mj_forward``. It leaves
        no constraint rows (``nefc == 0``) until the next `forward` or step, which recompute
        every derived field: the state, hence the simulation, is untouched (tested bitwise).
        Flex contacts need more of the pipeline, so worlds with flexes take a `forward`.
        """
        if not self._contacts_stale:
            return
        if self.model.nflex:
            self.forward()
            return
        self._kinematics()
        mujoco.mj_collision(self.model, self.data)
        self._contacts_stale = False

    def _collision_name(self, geom: int, owner: tuple[str, str]) -> str:
        name = mujoco.mj_id2name(self.model, mujoco.mjtObj.mjOBJ_GEOM, geom) or ""
        return name.removeprefix(f"{owner[0]}::{owner[1]}::")

    def total_mass(self, name: str) -> float:
        """Mass of a model as simulated."""
        record = self.record(name)
        return float(
            sum(
                self.model.body_mass[mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_BODY, b)]
                for b in (*record.bodies.values(), *record.auxiliary_bodies)
            )
        )

    def to_sdf(self) -> E.World:
        """The world as SDF with every model at its current pose, and its lights (a snapshot)."""
        models = []
        for name, record in self._records.items():
            models.append(
                replace(
                    record.model,
                    name=name,
                    pose=E.FramedPose.of(self.model_pose(name)),
                    placement_frame="",
                )
            )
        return replace(self.sdf, models=tuple(models), lights=tuple(self._lights.values()))

    def summary(self) -> list[ModelSummary]:
        """Per model: final pose, mass, and the instabilities it went through."""
        rows = []
        for name in self._records:
            pose = self.model_pose(name)
            events = tuple(e for e in self.instabilities if name in e.models or not e.models)
            rows.append(
                ModelSummary(
                    name, pose.position, pose.rotation.get_rpy(), self.total_mass(name), events
                )
            )
        return rows

    # --- rendering -----------------------------------------------------------------------------
    def render(
        self,
        width: int = 640,
        height: int = 480,
        *,
        camera: str | int | None = None,
        shadows: bool = True,
    ) -> np.ndarray:
        """An RGB image (H, W, 3) of the current state, rendered headless."""
        from .render import FrameRenderer

        if self._renderer is None or (
            self._renderer.width,
            self._renderer.height,
            self._renderer.shadows,
        ) != (width, height, shadows):
            if self._renderer is not None:
                self._renderer.close()
            self._renderer = FrameRenderer(width, height, shadows=shadows)
        self.forward()
        return self._renderer.render(self.model, self.data, camera)

    def record_video(
        self,
        path: str | os.PathLike[str],
        *,
        fps: float = 30,
        width: int = 640,
        height: int = 480,
        camera: str | int | None = None,
    ) -> Callable[[], int]:
        """Start writing an MP4 of the simulation (one frame per 1/fps simulated seconds).

        Returns ``stop()``, which finishes the file and returns the number of frames written.
        """
        from .render import VideoRecorder

        recorder = VideoRecorder(path, fps=fps, width=width, height=height)

        def capture(world: World) -> None:
            world.forward()
            recorder.add_frame(world.model, world.data, camera)

        capture(self)
        remove = self.add_callback(capture, 1.0 / fps)

        def stop() -> int:
            remove()
            recorder.close()
            return recorder.frames_written

        return stop

    def close(self) -> None:
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None


def model_frame_pose(record: CompiledModel, xpos: np.ndarray, xquat: np.ndarray) -> Pose:
    """The world pose of a model's frame from its canonical body's ``xpos``/``xquat``."""
    x_wc = Pose(Vector3(*xpos.tolist()), Quaternion(*xquat.tolist()))
    if record.canonical_to_model == _IDENTITY:  # the usual case (robots): no product
        return x_wc
    return x_wc * record.canonical_to_model


def _joint_widths(jtype: int) -> tuple[int, int]:
    if jtype == mujoco.mjtJoint.mjJNT_FREE:
        return 7, 6
    if jtype == mujoco.mjtJoint.mjJNT_BALL:
        return 4, 3
    return 1, 1


def load_entity(
    source: ModelSource, *, model_path: Iterable[str | os.PathLike[str]] | ModelPath = ()
) -> E.Model | E.Light:
    """What `World.insert_model` inserts from ``source``: its one ``<model>``, or, as Gazebo
    does for a file like the `sun` model, its one ``<light>`` when it holds no model."""
    if isinstance(source, E.Model | E.Light):
        return source
    root = parse(source, model_path=model_path)
    if len(root.models) == 1:
        return root.models[0]
    if not root.models and len(root.lights) == 1:
        return root.lights[0]
    found = f"{len(root.models)} <model> and {len(root.lights)} <light> elements"
    raise SDFError(f"{_describe(source)}: expected one <model> or one <light>, found {found}")
