"""Revolve's robot controller plugin (``libRobotControlPlugin.so``) for the MuJoCo world.

Reads the model's ``rv:robot_config``, as Revolve's C++ robot plugin did
(cpprevolve/revolve/gazebo/plugin/RobotController.cpp): at the update rate (8 Hz of simulated
time by default) it reads the sensors, steps the brain and gives each position motor a velocity
target clamp(p·(target − q), ±1 rad/s), where the brain output in [1e−5, 0.99999] maps linearly
onto the joint range. Between updates the target holds, as in Revolve. The motor is a MuJoCo
velocity actuator whose torque is limited to the joint's effort limit (0.17658 N·m for Revolve's
hinges).

Sensors: the core IMU gives 6 values (linear acceleration x y z, then angular velocity x y z,
in the core's frame; at rest the acceleration reads +g upwards, as an accelerometer does);
each contact sensor gives 1 value (1.0 while its collision touches anything).
"""

from __future__ import annotations

import copy
import functools
import warnings
from collections.abc import Iterable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import mujoco
import numpy as np
from lxml import etree

from ...errors import RobotWarning, SimulationError
from ...simulation.compiled_ticks import PlannedTicks
from ..brain.base import RV
from .bo_cpg import BayesianCPGBrain
from .brains import (
    CPGBrain,
    FixedOutputBrain,
    NeuralNetworkBrain,
    RuntimeBrain,
    servomotor_coordinates,
    stable_seed,
)
from .learning import LearningBrain
from .rlpower import RLPowerBrain

if TYPE_CHECKING:
    from ...SDF import elements as E
    from ...SDF.math import Pose
    from ...simulation.compiler import CompiledModel
    from ...simulation.world import World

__all__ = ["MOTOR_GAIN", "RobotController"]

MOTOR_GAIN = 5.0  # N·m·s/rad: how hard the velocity actuator tracks its target
# kg·m²: the gearbox's reflected rotor inertia on the joint. Gazebo's velocity motor is a hard
# constraint; a MuJoCo velocity actuator on the few-gram limbs alone chatters once its torque
# limit clips it (18 rad/s spikes, gaits that depend on the timestep). With this armature the
# servo tracks its target speed and spider walks the same distance at 1 ms and 5 ms steps
# (0.65 and 0.59 m in 29 s; see bench/RESULTS.md).
SERVO_ARMATURE = 1e-3
MAX_SERVO_SPEED = 1.0  # rad/s, the PID command clamp of Revolve's motors
_NO_INPUTS = np.zeros(0)
_NO_INPUTS.flags.writeable = False
# ticks an open-loop brain is worked out ahead: the first plan, then twice the last, up to the
# most (a plan's unused ticks, at most half of it, are all that is wasted at a run's end)
_PLAN_FIRST, _PLAN_MOST = 8, 64


def _config(plugin: E.Plugin, model: str) -> etree._Element:
    config = plugin.element.find(f"{RV}robot_config")
    if config is None:
        raise SimulationError(f"model '{model}': robot_controller plugin has no rv:robot_config")
    return config


@dataclass
class _Motor:
    part_id: str
    joint: str  # MuJoCo joint name
    actuator: str
    gain: float


class _Plan:
    """The next ticks of an open-loop brain (`RuntimeBrain.look_ahead`) and each tick's motor
    targets; empty for a brain that has none (it is updated tick by tick)."""

    __slots__ = (
        "brain",
        "compiled",
        "last",
        "next",
        "outputs",
        "rows",
        "size",
        "states",
        "targets",
    )

    def __init__(
        self,
        brain: RuntimeBrain,
        states: Iterable[np.ndarray] = (),
        outputs: np.ndarray | None = None,
        targets: Iterable[np.ndarray] = (),
    ):
        self.brain = brain
        self.states, self.outputs, self.targets = list(states), outputs, list(targets)
        self.rows = np.ascontiguousarray(targets, dtype=float) if self.states else None
        self.compiled: PlannedTicks | None = None  # its ticks as `compiled_ticks` runs them
        self.size, self.next = len(self.states), 0
        self.last = getattr(brain, "state", None)  # the state the plan goes on from

    def stale(self, brain: RuntimeBrain) -> bool:
        """Whether the plan cannot give ``brain``'s next tick: another brain, or a plan used
        up, or a state set since the last tick (a reset, a snapshot's state)."""
        if self.brain is not brain:
            return True
        return self.size > 0 and (self.next == self.size or self.last is not brain.state)  # type: ignore[attr-defined]


@dataclass
class _Sensor:
    part_id: str
    kind: str  # imu | contact
    body: str  # MuJoCo body name
    geoms: tuple[str, ...] = ()  # contact: the MuJoCo geoms of its collision


class RobotController:
    """The controller plugin of one robot in a `World`."""

    @classmethod
    def prepare(cls, spec: mujoco.MjSpec, record: CompiledModel, plugin: E.Plugin) -> None:
        """Add one velocity actuator per ``rv:servomotor``, torque-limited to the joint's effort."""
        for motor in cls._motors(record, _config(plugin, record.name)):
            joint = spec.joint(motor.joint)
            joint.armature = SERVO_ARMATURE
            effort = (
                float(joint.actfrcrange[1])
                if joint.actfrclimited == mujoco.mjtLimited.mjLIMITED_TRUE
                else 0.0
            )
            actuator = spec.add_actuator()  # (attributes set one by one: keywords cost more)
            actuator.name = motor.actuator
            actuator.target = motor.joint
            actuator.trntype = mujoco.mjtTrn.mjTRN_JOINT
            actuator.set_to_velocity(kv=MOTOR_GAIN)
            if effort > 0:
                actuator.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE
                actuator.forcerange = [-effort, effort]
            record.actuators.append(actuator.name)

    @staticmethod
    def _motors(record: CompiledModel, config: etree._Element) -> list[_Motor]:
        motors = []
        for el in config.iter(f"{RV}servomotor"):
            joint = el.get("joint", "")
            names = record.joints.get(joint)
            if not names:
                raise SimulationError(
                    f"model '{record.name}': servomotor {el.get('id')!r} drives "
                    f"unknown or fixed joint {joint!r}"
                )
            pid = el.find(f"{RV}pid")
            gain = float(pid.findtext(f"{RV}p", "0.9")) if pid is not None else 0.9
            motors.append(_Motor(el.get("part_id", ""), names[0], f"{names[0]}::servo", gain))
        return motors

    def __init__(self, world: World, record: CompiledModel, plugin: E.Plugin):
        self.world = world
        self.name = record.name
        config = _config(plugin, record.name)
        try:
            rate = float(config.findtext(f"{RV}update_rate", "8.0"))
        except ValueError:
            raise SimulationError(
                f"model '{record.name}': rv:update_rate is not a number"
            ) from None
        if not rate > 0:
            raise SimulationError(f"model '{record.name}': rv:update_rate must be positive")
        self.period = 1.0 / rate
        self.motors = self._motors(record, config)
        self.sensors = self._sensors(record, config)
        self.brain = self._brain(config)
        if isinstance(self.brain, LearningBrain):
            self.brain.attach(self)
        self.start_time = world.time
        self.last_outputs = np.full(len(self.motors), 0.5)
        self._plan: _Plan | None = None
        self._bind()
        self._remove = world.add_callback(self.update, self.period)

    # --- setup ---------------------------------------------------------------------------------
    def _sensors(self, record: CompiledModel, config: etree._Element) -> list[_Sensor]:
        sensors = []
        links = dict(record.model.all_links())
        for el in config.iter(f"{RV}sensor"):
            link_name = el.get("link", "")
            kind = el.get("type", "")
            if link_name not in record.bodies:
                raise SimulationError(
                    f"model '{record.name}': sensor on unknown link {link_name!r}"
                )
            body = record.bodies[link_name]
            if kind == "contact":
                sdf = next(
                    (s for s in links[link_name].sensors if s.name == el.get("sensor")), None
                )
                collision = sdf.element.findtext("contact/collision") if sdf is not None else None
                if not collision:
                    raise SimulationError(
                        f"model '{record.name}': contact sensor "
                        f"{el.get('sensor')!r} names no collision"
                    )
                sensors.append(
                    _Sensor(el.get("part_id", ""), kind, body, (f"{body}::{collision}",))
                )
            elif kind == "imu":
                sensors.append(_Sensor(el.get("part_id", ""), kind, body))
            else:
                warnings.warn(
                    f"robot '{record.name}': sensor type {kind!r} is not simulated; it reads 0",
                    RobotWarning,
                    stacklevel=3,
                )
                sensors.append(_Sensor(el.get("part_id", ""), kind, body))
        return sensors

    def _input_parts(self) -> list[str]:
        parts = []
        for sensor in self.sensors:
            parts.extend([sensor.part_id] * (6 if sensor.kind == "imu" else 1))
        return parts

    def _brain(self, config: etree._Element) -> RuntimeBrain:
        brain = config.find(f"{RV}brain")
        controller = brain.find(f"{RV}controller") if brain is not None else None
        learner = brain.find(f"{RV}learner") if brain is not None else None
        kind = controller.get("type", "none") if controller is not None else "none"
        n = len(self.motors)
        learning = learner is not None and learner.get("type", "offline") not in ("offline", "none")
        if learning and kind == "cpg" and controller is not None and learner.get("type") == "bo":
            # Revolve's BrainFactory: learner "bo" + controller "cpg" is the DifferentialCPG
            # whose weights BO learns (bo-cpg), whatever weights the file gives
            if controller.get("weights"):
                warnings.warn(
                    f"robot '{self.name}': learner 'bo' learns the CPG weights; the weights "
                    f"in the robot file are not used",
                    RobotWarning,
                    stacklevel=3,
                )
            return BayesianCPGBrain.from_element(
                controller, learner, self._coordinates(config), stable_seed(self.name), self.name
            )
        if learning and kind == "cpg" and controller is not None and controller.get("weights"):
            warnings.warn(
                f"robot '{self.name}': learner '{learner.get('type')}' is not run here; "
                f"the CPG uses the weights from the robot file",
                RobotWarning,
                stacklevel=3,
            )
        if controller is not None and controller.get("unsupported") == "true":
            self._hold_warning(controller.get("brain", kind))
            return FixedOutputBrain(n)
        if kind == "cpg" and controller is not None and controller.get("weights"):
            return CPGBrain.from_element(
                controller, self._coordinates(config), seed=stable_seed(self.name)
            )
        if kind == "cppn-cpg" and controller is not None:
            from .cppn_cpg import cppn_cpg_brain  # a CPGBrain with the CPPN's weights

            return cppn_cpg_brain(
                controller, config, seed=stable_seed(self.name), robot_id=self.name
            )
        if kind == "ann" and controller is not None:
            return NeuralNetworkBrain.from_element(
                controller, self._input_parts(), [m.part_id for m in self.motors]
            )
        if kind == "spline" and learner is not None and learner.get("type") == "rlpower":
            # Revolve's RobotController: learner "rlpower" + controller "spline" is RLPower
            if not n:  # Revolve makes no brain for a robot without motors
                return FixedOutputBrain(0)
            return RLPowerBrain.from_element(learner, n, stable_seed(self.name))
        if kind == "fixed-angle" and controller is not None:
            return FixedOutputBrain(n, self._angle_output(float(controller.get("angle", "0"))))
        if kind == "none":
            if n:
                warnings.warn(
                    f"robot '{self.name}' has no brain; its motors hold their position",
                    RobotWarning,
                    stacklevel=3,
                )
            return FixedOutputBrain(n)
        self._hold_warning(kind)
        return FixedOutputBrain(n)

    @staticmethod
    def _coordinates(config: etree._Element) -> list[tuple[int, int]]:
        """Each motor's grid coordinates (the CPG's topology)."""
        return [(x, y) for x, y, _z in servomotor_coordinates(config)]

    def _hold_warning(self, kind: str) -> None:
        warnings.warn(
            f"robot '{self.name}': brain type '{kind}' has no controller in this "
            f"implementation yet; its motors hold their position",
            RobotWarning,
            stacklevel=4,
        )

    def _angle_output(self, angle: float) -> float:
        """The motor output in [0, 1] that targets ``angle`` radians on the joint range."""
        if not self.motors:
            return 0.5
        low, high = self.world.model.joint(self.motors[0].joint).range
        return float(np.clip((angle - low) / (high - low), 0.0, 1.0))

    def _bind(self) -> None:
        """Look up MuJoCo ids (again after every recompile: ids shift when models change)."""
        m = self.world.model
        self._model = m
        joints = np.array([m.joint(mt.joint).id for mt in self.motors], dtype=int)
        self._qpos = m.jnt_qposadr[joints].astype(int)
        self._ctrl = np.array([m.actuator(mt.actuator).id for mt in self.motors], dtype=int)
        self._gain = np.array([mt.gain for mt in self.motors])
        ranges = m.jnt_range[joints].reshape(-1, 2)
        limited = m.jnt_limited[joints].astype(bool)
        ranges[~limited] = (-np.pi, np.pi)  # Revolve clips motor limits to [−π, π]
        self._low, self._span = ranges[:, 0], ranges[:, 1] - ranges[:, 0]
        self._bodies = [
            mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, s.body) for s in self.sensors
        ]
        self._geoms = [{m.geom(g).id for g in s.geoms} for s in self.sensors]
        self._plan = None  # its targets came from the previous model's joint ranges

    # --- running ---------------------------------------------------------------------------------
    def read_sensors(self) -> np.ndarray:
        """The brain's inputs, in sensor order (IMU: 6 values; contact: 1)."""
        world = self.world
        world.forward()
        m, d = world.model, world.data
        values: list[float] = []
        need_acc = any(s.kind == "imu" for s in self.sensors)
        if need_acc:
            mujoco.mj_rnePostConstraint(m, d)
        touching: set[int] = set()
        if any(s.kind == "contact" for s in self.sensors):
            touching = {int(g) for c in d.contact[: d.ncon] for g in (c.geom1, c.geom2)}
        buffer = np.zeros(6)
        for sensor, body, geoms in zip(self.sensors, self._bodies, self._geoms, strict=True):
            if sensor.kind == "imu":
                mujoco.mj_objectAcceleration(m, d, mujoco.mjtObj.mjOBJ_BODY, body, buffer, 1)
                acceleration = buffer[3:].copy()
                mujoco.mj_objectVelocity(m, d, mujoco.mjtObj.mjOBJ_BODY, body, buffer, 1)
                values.extend([*acceleration, *buffer[:3]])
            elif sensor.kind == "contact":
                values.append(1.0 if geoms & touching else 0.0)
            else:
                values.append(0.0)
        return np.array(values)

    def update(self, world: World) -> None:
        """One brain tick: sensors → brain → motor velocity targets.

        An open-loop brain (a CPG: `RuntimeBrain.look_ahead`) is worked out for several ticks
        at once, with the motor targets of each; a tick then puts the brain in the state its
        own update would have given (what a snapshot captures), and the motor rule, which
        reads the joint angles of that instant, is all that is left to do then. The plan is
        dropped when the brain is replaced or its state set (a snapshot restored, a reset),
        and after a recompile."""
        if world.model is not self._model:
            self._bind()
        brain = self.brain
        plan = self._plan
        if plan is None or plan.stale(brain):
            plan = self._plan = self._new_plan(brain, plan)
        if plan.size:
            tick = plan.next
            plan.next = tick + 1
            brain.state = plan.last = plan.states[tick]  # type: ignore[attr-defined]
            self.last_outputs = plan.outputs[tick]  # type: ignore[index]
            self._command(plan.targets[tick])
            return
        inputs = self.read_sensors() if brain.needs_inputs else _NO_INPUTS
        outputs = brain.update(inputs, world.data.time - self.start_time, self.period)
        self.last_outputs = np.asarray(outputs, dtype=float)
        self.apply(self.last_outputs)

    def planned_ticks(self, world: World, fn: Any) -> PlannedTicks | None:
        """The ticks ahead that are nothing but the motor rule (`compiled_ticks`), when ``fn``
        is this controller's callback and its brain's next ticks are planned: the plan that
        its next tick would make is made now when the last one is used up (the same plan: an
        open-loop brain's ticks depend on its state only)."""
        if world.model is not self._model or getattr(fn, "__func__", None) is not type(self).update:
            return None
        brain, plan = self.brain, self._plan
        if plan is None or plan.brain is not brain or not plan.size or plan.last is not brain.state:  # type: ignore[attr-defined]
            return None
        if plan.next == plan.size:
            plan = self._plan = self._new_plan(brain, plan)
            if not plan.size:
                return None
        ticks = plan.compiled
        if ticks is None:
            ticks = plan.compiled = PlannedTicks(
                plan.rows,  # type: ignore[arg-type]
                self._qpos,
                self._ctrl,
                self._gain,
                MAX_SERVO_SPEED,
                functools.partial(self._ticked, plan),
            )
        ticks.first = plan.next
        return ticks

    def _ticked(self, plan: _Plan, next_row: int) -> None:
        """The plan's ticks up to ``next_row`` ran (compiled): the brain is in the state the
        last one's update gave, as `update` leaves it."""
        plan.next = next_row
        self.brain.state = plan.last = plan.states[next_row - 1]  # type: ignore[attr-defined]
        self.last_outputs = plan.outputs[next_row - 1]  # type: ignore[index]

    def _new_plan(self, brain: RuntimeBrain, previous: _Plan | None) -> _Plan:
        """The next ticks of ``brain``: twice as many as the plan it follows on from."""
        ticks = _PLAN_FIRST
        if previous is not None and previous.brain is brain and previous.size:
            ticks = min(2 * previous.size, _PLAN_MOST)
        ahead = brain.look_ahead(ticks, self.period)
        if ahead is None:
            return _Plan(brain)
        states, outputs = ahead
        return _Plan(brain, states, outputs, self._targets(outputs))

    def _targets(self, outputs: np.ndarray) -> np.ndarray:
        """The joint angles that brain outputs in [0, 1] ask for (rows of outputs, any
        number): low + clip(out, 1e-5, 0.99999)·span on each motor's joint range."""
        return self._low + np.minimum(np.maximum(outputs, 1e-5), 0.99999) * self._span

    def _command(self, targets: np.ndarray) -> None:
        """The motor rule: each motor's velocity command gain·(target − angle), clipped to
        ±MAX_SERVO_SPEED, from the joint angles now (np.maximum/np.minimum keep a NaN)."""
        d = self.world.data
        command = self._gain * (targets - d.qpos[self._qpos])
        d.ctrl[self._ctrl] = np.minimum(np.maximum(command, -MAX_SERVO_SPEED), MAX_SERVO_SPEED)

    def apply(self, outputs: np.ndarray) -> None:
        """Set each motor's velocity target from brain outputs in [0, 1]."""
        shape = self._ctrl.shape
        if not (isinstance(outputs, np.ndarray) and outputs.shape == shape):
            outputs = np.broadcast_to(np.asarray(outputs, dtype=float), shape)
        self._command(self._targets(outputs))

    def reset(self) -> None:
        self.brain.reset()
        self.start_time = self.world.time
        if self.world.model is not self._model:
            self._bind()
        self.world.data.ctrl[self._ctrl] = 0.0

    def detach(self) -> None:
        self._remove()

    def state(self) -> dict[str, Any]:
        """What a world snapshot keeps of this controller (`pyrevolve.simulation.snapshot`):
        its brain, a copy that pickles without the world."""
        return {
            "brain": copy.deepcopy(self.brain),
            "start_time": self.start_time,
            "last_outputs": self.last_outputs.copy(),
        }

    def set_state(self, state: dict[str, Any]) -> None:
        """Go on from a snapshot's `state` (of the same robot)."""
        self.brain = copy.deepcopy(state["brain"])
        if isinstance(self.brain, LearningBrain):
            self.brain.attach(self)
        self.start_time = state["start_time"]
        self.last_outputs = np.array(state["last_outputs"], dtype=float)

    # --- what a learning brain sees of the robot (`learning.RobotBody`) -----------------------
    def pose(self) -> Pose:
        return self.world.model_pose(self.name)

    def reset_pose(self) -> None:
        self.world.reset_model(self.name)
