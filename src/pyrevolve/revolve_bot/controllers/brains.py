"""The brains that run in the simulation, built from a robot's ``rv:controller`` element.

Each brain maps sensor inputs and simulated time to one output per motor in [0, 1]
(the position motors map that onto the joint range). Equations: Revolve's C++ brains
(cpprevolve/revolve/gazebo/brains/NeuralNetwork.cpp and DifferentialCPG.cpp).
"""

from __future__ import annotations

import abc
import math
import zlib
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from lxml import etree

from ...numerics import matmul, matvec, power
from ...simulation import compiled_ticks
from ..brain.base import RV, clean_value
from ..cpg_topology import coupled_pairs, hinge_order
from ..modules import RobotError

__all__ = [
    "CPGBrain",
    "FixedOutputBrain",
    "NeuralNetworkBrain",
    "RuntimeBrain",
    "cpg_output",
    "cpg_parameters",
    "oscillator",
    "servomotor_coordinates",
]


class RuntimeBrain(abc.ABC):
    """Outputs for the motors, given the inputs, the time since start and the step length."""

    needs_inputs = False

    @abc.abstractmethod
    def update(self, inputs: np.ndarray, time: float, step: float) -> np.ndarray:
        """The motor outputs at ``time``."""

    def reset(self) -> None:  # noqa: B027 (stateless brains have nothing to reset)
        """Back to the initial state."""

    def look_ahead(self, ticks: int, step: float) -> tuple[np.ndarray, np.ndarray] | None:
        """For an open-loop brain (its outputs depend on its own state only, not on inputs or
        time): the states and outputs of its next ``ticks`` updates of length ``step``, one
        row per update, bit for bit what `update` would give, leaving the brain as it is.
        None for the others (the default), which update tick by tick."""
        return None


class FixedOutputBrain(RuntimeBrain):
    """Every motor gets the same output (0.5 holds the joints straight)."""

    def __init__(self, n_motors: int, output: float = 0.5):
        self.outputs = np.full(n_motors, output)

    def update(self, inputs: np.ndarray, time: float, step: float) -> np.ndarray:
        return self.outputs


def _attr(el: etree._Element, name: str, default: object) -> object:
    value = el.get(name)
    return default if value is None else clean_value(value)


def cpg_parameters(controller: etree._Element) -> dict[str, float | bool]:
    """The CPG's parameters from an ``rv:controller`` element (`CPGBrain`'s keywords)."""
    return {
        "range_ub": float(_attr(controller, "range_ub", 1.0)),
        "init_neuron_state": float(_attr(controller, "init_neuron_state", 0.707)),
        "reset_neuron_random": bool(_attr(controller, "reset_neuron_random", False)),
        "use_frame_of_reference": bool(_attr(controller, "use_frame_of_reference", False)),
        "signal_factor_all": float(_attr(controller, "signal_factor_all", 1.0)),
        "signal_factor_mid": float(_attr(controller, "signal_factor_mid", 2.5)),
        "signal_factor_left_right": float(_attr(controller, "signal_factor_left_right", 2.5)),
        "abs_output_bound": float(_attr(controller, "abs_output_bound", 1.0)),
    }


def servomotor_coordinates(config: etree._Element) -> list[tuple[int, int, int]]:
    """The grid coordinates of the ``rv:servomotor`` elements, in motor order (z = 0 when
    the SDF gives only x and y, as ours does)."""
    cells = []
    for el in config.iter(f"{RV}servomotor"):
        values = [int(float(v)) for v in (el.get("coordinates") or "0;0").split(";") if v.strip()]
        x, y, z = [*values, 0, 0, 0][:3]
        cells.append((x, y, z))
    return cells


class CPGBrain(RuntimeBrain):
    """Revolve's DifferentialCPG: per hinge an oscillator pair dA/dt = −w·B, dB/dt = w·A,
    coupled A–A for hinges two grid cells apart, one RK4 step per update; output
    sf·b·(2/(1 + 2.718^(−2x/b)) − 1) of the output neuron's state x. Weights in [0, 1] map
    to [−range_ub, range_ub].

    ``output_neuron`` says which neuron that is: ``"A"`` as in master's
    gazebo/brains/DifferentialCPG.cpp (the ``cpg`` brain), ``"B"`` as in the refactored
    brains/controller/DifferentialCPG.cpp of the branches that have DifferentialCPPNCPG (the
    ``cppn-cpg`` brain; see `pyrevolve.revolve_bot.brain.cppn_cpg`)."""

    # class defaults: a brain pickled before the choice existed (a snapshot) reads A
    output_neuron = "A"
    _read = 1

    def __init__(
        self,
        coordinates: Sequence[tuple[int, int]],
        weights: Sequence[float],
        *,
        range_ub: float = 1.0,
        init_neuron_state: float = 0.707,
        reset_neuron_random: bool = False,
        use_frame_of_reference: bool = False,
        signal_factor_all: float = 1.0,
        signal_factor_mid: float = 2.5,
        signal_factor_left_right: float = 2.5,
        abs_output_bound: float = 1.0,
        output_neuron: str = "A",
        seed: int = 0,
    ):
        if output_neuron not in ("A", "B"):
            raise RobotError(f"CPG output neuron {output_neuron!r}: expected 'A' or 'B'")
        n = len(coordinates)
        self.order = hinge_order(coordinates)  # CPG position -> motor index
        pairs = coupled_pairs(coordinates)
        if len(weights) != n + len(pairs):
            raise RobotError(
                f"the CPG of {n} hinges with {len(pairs)} coupled pairs needs "
                f"{n + len(pairs)} weights, got {len(weights)}"
            )
        w = np.asarray(weights, dtype=float) * 2 * range_ub - range_ub
        # state: [B0, A0, B1, A1, ...] in CPG order (Revolve's map puts B (z=−1) before A)
        jacobian = np.zeros((2 * n, 2 * n))
        for k in range(n):
            b, a = 2 * k, 2 * k + 1
            jacobian[a, b] = -w[k]
            jacobian[b, a] = w[k]
        for weight, (l1, l2) in zip(w[n:], pairs, strict=True):
            a1, a2 = 2 * l1 + 1, 2 * l2 + 1
            jacobian[a2, a1] += weight
            jacobian[a1, a2] -= weight
        self.jacobian = jacobian
        self.init_state = init_neuron_state
        self.random = reset_neuron_random
        self.bound = abs_output_bound
        self.output_neuron = output_neuron
        self._read = 1 if output_neuron == "A" else 0  # its offset in each [B, A] pair
        sorted_x = [coordinates[i][0] for i in self.order]
        if use_frame_of_reference:
            self.factors = np.array(
                [signal_factor_mid if x == 0 else signal_factor_left_right for x in sorted_x]
            )
        else:
            self.factors = np.full(n, signal_factor_all)
        self._scale = self.factors * abs_output_bound  # sf·b, as (sf·b)·(…) in the formula
        self._motor_to_cpg = np.argsort(self.order)  # out[order[i]] = sorted_out[i]
        self._rng = np.random.default_rng(seed)
        self._seed = seed
        self._step_matrix: tuple[float, np.ndarray] | None = None
        self.reset()

    @classmethod
    def from_element(
        cls,
        controller: etree._Element,
        coordinates: Sequence[tuple[int, int]],
        seed: int = 0,
        output_neuron: str = "A",
    ) -> CPGBrain:
        text = controller.get("weights", "")
        try:
            weights = [float(v) for v in text.split(";") if v.strip()]
        except ValueError:
            raise RobotError(f"rv:controller weights {text!r} are not numbers") from None
        return cls(
            coordinates,
            weights,
            **cpg_parameters(controller),
            output_neuron=output_neuron,
            seed=seed,
        )

    @staticmethod
    def weight_count(coordinates: Sequence[tuple[int, int]]) -> int:
        """Weights a CPG of hinges at ``coordinates`` needs: one per hinge and coupled pair."""
        return len(coordinates) + len(coupled_pairs(coordinates))

    def reset(self) -> None:
        n = len(self.order)
        if self.random:
            self._rng = np.random.default_rng(self._seed)
            self.state = self._rng.uniform(-self.init_state, self.init_state, 2 * n)
        else:
            self.state = np.tile([-self.init_state, self.init_state], n)

    def rk4_matrix(self, h: float) -> np.ndarray:
        """RK4 on the linear system dx/dt = J·x is x ← P·x with P = Σₖ₌₀⁴ (hJ)ᵏ/k!."""
        if self._step_matrix is None or self._step_matrix[0] != h:
            hj = h * self.jacobian
            term = np.eye(len(hj))
            matrix = term.copy()
            for k in range(1, 5):
                term = matmul(term, hj) / k
                matrix += term
            self._step_matrix = (h, matrix)
        return self._step_matrix[1]

    def look_ahead(self, ticks: int, step: float) -> tuple[np.ndarray, np.ndarray] | None:
        """`RuntimeBrain.look_ahead`: the states (read-only) and outputs of the next ``ticks``
        updates, as `update` works them out (the same products and sums, on all outputs at once
        by `cpg_output`). The states follow each other, so they are worked out one by one, but
        without `update`'s per-call cost: the controller puts each in ``state`` at its tick
        (`RobotController.update`). None for a subclass with an `update` of its own."""
        if type(self).update is not CPGBrain.update:
            return None
        matrix = self.rk4_matrix(step)
        states = np.empty((ticks, len(self.state)))
        compiled = (
            compiled_ticks.cpg_states() if states.shape[1] <= compiled_ticks.CPG_STATES else None
        )
        if compiled is not None:  # the same products and sums, compiled (tested bitwise)
            compiled(matrix, np.array(self.state, dtype=float), states)  # one signature
        else:
            products = np.empty_like(matrix)
            multiply, add = np.multiply, np.add.reduce
            state = self.state
            for tick in range(ticks):  # `matvec`'s element-wise products and sums, into the row
                multiply(matrix, state, out=products)
                state = add(products, -1, None, states[tick])
        states.flags.writeable = False  # a state is never changed in place, only replaced
        outputs = cpg_output(states[:, self._read :: 2], self.bound, self._scale)
        return states, outputs[:, self._motor_to_cpg]

    def update(self, inputs: np.ndarray, time: float, step: float) -> np.ndarray:
        self.state = matvec(self.rk4_matrix(step), self.state)
        return cpg_output(self.state[self._read :: 2], self.bound, self._scale)[self._motor_to_cpg]


def cpg_output(a: np.ndarray, bound: float | np.ndarray, scale: np.ndarray) -> np.ndarray:
    """Revolve's CPG output (sorted CPG order): the A neurons' states through its sigmoid
    (sf·b)·(2/(1 + 2.718^(−2a/b)) − 1); ``a`` may hold several CPGs' states, one per row."""
    return scale * (2.0 / (1.0 + power(2.718, -2.0 * a / bound)) - 1.0)


def oscillator(time: float, period: float, phase_offset: float, amplitude: float) -> float:
    """Revolve's Oscillator neuron: a sine in [0.5 − amp/2, 0.5 + amp/2] (inputs ignored)."""
    return (
        0.5
        - amplitude / 2
        + amplitude * (math.sin(2 * math.pi / period * (time - period * phase_offset)) + 1) / 2
    )


@dataclass
class _Neuron:
    id: str
    layer: str
    part_id: str
    type: str
    params: dict[str, float]


class NeuralNetworkBrain(RuntimeBrain):
    """Revolve's NeuralNetwork: inputs from sensors, Simple/Sigmoid/Oscillator neurons updated
    from the previous step's states, output neurons driving the motors."""

    needs_inputs = True

    def __init__(
        self,
        neurons: Sequence[_Neuron],
        connections: Sequence[tuple[str, str, float]],
        input_parts: Sequence[str],
        motor_parts: Sequence[str],
    ):
        index = {n.id: i for i, n in enumerate(neurons)}
        for src, dst, _ in connections:
            for end in (src, dst):
                if end not in index:
                    raise RobotError(f"neural connection refers to unknown neuron {end!r}")
        self.neurons = list(neurons)
        self.weights = np.zeros((len(neurons), len(neurons)))  # weights[dst, src]
        for src, dst, weight in connections:
            self.weights[index[dst], index[src]] += weight
        # inputs: the sensors' values in sensor order go to the input neurons of that part
        self.input_slots: list[int | None] = []
        inputs_by_part: dict[str, list[int]] = {}
        for i, n in enumerate(neurons):
            if n.layer == "input":
                inputs_by_part.setdefault(n.part_id, []).append(i)
        for part in input_parts:
            queue = inputs_by_part.get(part, [])
            self.input_slots.append(queue.pop(0) if queue else None)
        self.outputs_index: list[int | None] = []
        outputs_by_part: dict[str, list[int]] = {}
        for i, n in enumerate(neurons):
            if n.layer == "output":
                outputs_by_part.setdefault(n.part_id, []).append(i)
        for part in motor_parts:
            queue = outputs_by_part.get(part, [])
            self.outputs_index.append(queue.pop(0) if queue else None)
        self.kind = [n.type for n in neurons]
        self.bias = np.array([n.params.get("bias", 0.0) for n in neurons])
        self.gain = np.array([n.params.get("gain", 1.0) for n in neurons])
        self.reset()

    @classmethod
    def from_element(
        cls, controller: etree._Element, input_parts: Sequence[str], motor_parts: Sequence[str]
    ) -> NeuralNetworkBrain:
        neurons = []
        for el in controller.iter(f"{RV}neuron"):
            params = {}
            for child in el:
                if isinstance(child.tag, str) and child.tag.startswith(RV):
                    try:
                        params[child.tag[len(RV) :]] = float(child.text or "")
                    except ValueError:
                        raise RobotError(
                            f"neuron {el.get('id')}: {child.tag[len(RV) :]} "
                            f"{child.text!r} is not a number"
                        ) from None
            neurons.append(
                _Neuron(
                    el.get("id", ""),
                    el.get("layer", "hidden"),
                    el.get("part_id", ""),
                    el.get("type", "Simple"),
                    params,
                )
            )
        connections = [
            (c.get("src", ""), c.get("dst", ""), float(c.get("weight", "0")))
            for c in controller.iter(f"{RV}neural_connection")
        ]
        return cls(neurons, connections, input_parts, motor_parts)

    def reset(self) -> None:
        self.state = np.zeros(len(self.neurons))

    def update(self, inputs: np.ndarray, time: float, step: float) -> np.ndarray:
        previous = self.state.copy()
        for value, slot in zip(inputs, self.input_slots, strict=False):
            if slot is not None:
                previous[slot] = value
        activation = matvec(self.weights, previous)
        state = previous.copy()
        for i, neuron in enumerate(self.neurons):
            kind = self.kind[i]
            if neuron.layer == "input":
                continue
            if kind == "Oscillator":
                p = neuron.params
                state[i] = oscillator(
                    time, p.get("period", 1.0), p.get("phase_offset", 0.0), p.get("amplitude", 1.0)
                )
            elif kind == "Sigmoid":
                state[i] = 1.0 / (1.0 + math.exp(-self.gain[i] * (activation[i] - self.bias[i])))
            else:  # Simple
                state[i] = self.gain[i] * (activation[i] - self.bias[i])
        self.state = state
        return np.array([state[i] if i is not None else 0.5 for i in self.outputs_index])


def stable_seed(name: str) -> int:
    """A seed derived from a robot's name (the same in every run and process)."""
    return zlib.crc32(name.encode())
