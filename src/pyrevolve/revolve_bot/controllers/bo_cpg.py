"""The runtime of Revolve's ``bo-cpg`` brain: a DifferentialCPG whose weights Bayesian
optimisation learns online (cpprevolve/revolve/gazebo/brains/DifferentialCPG.cpp, which ran
the Limbo library).

As Revolve does it: each weight vector in [0, 1]ⁿ (n = hinges + coupled pairs; weight w maps
to w·2·range_ub − range_ub) drives the CPG for ``evaluation_rate`` seconds and is scored by
Revolve's directed-locomotion `Evaluator`; `BayesianOptimizer` (initial Latin-hypercube or
uniform samples, then UCB on a Matérn-5/2 GP) proposes the next vector. After
``n_learning_iterations`` the best vector stays. The neuron state is reset whenever the
weights change. Revolve always used UCB whatever ``acquisition_function`` said (its EI and
GP-UCB branches were commented out); so does this.
"""

from __future__ import annotations

import warnings
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from lxml import etree

from ...errors import RobotWarning
from ..brain.base import clean_value
from ..brain.cpg import BrainCPG
from ..modules import RobotError
from .bayes_opt import BayesianOptimizer
from .brains import CPGBrain, cpg_parameters
from .learning import Evaluator, LearningBrain

__all__ = ["BayesianCPGBrain"]


class BayesianCPGBrain(LearningBrain):
    """A CPG (`CPGBrain`) whose weight vector changes every evaluation period as BO asks."""

    def __init__(
        self,
        coordinates: Sequence[tuple[int, int]],
        cpg: dict[str, float | bool],
        *,
        n_init_samples: int = 50,
        n_learning_iterations: int = 1450,
        init_method: str = "LHS",
        kernel_noise: float = 1e-8,
        kernel_optimize_noise: bool = False,
        kernel_sigma_sq: float = 0.222,
        kernel_l: float = 0.55,
        acqui_ucb_alpha: float = 0.44,
        evaluation_rate: float = 60.0,
        reset_robot_position: bool = False,
        output_directory: str = "",
        seed: int = 0,
    ):
        super().__init__(
            evaluation_rate=evaluation_rate,
            budget=n_init_samples + n_learning_iterations,
            evaluator=Evaluator(evaluation_rate),
        )
        self.coordinates = list(coordinates)
        self.cpg_options = dict(cpg)
        self.n_weights = CPGBrain.weight_count(self.coordinates)
        try:
            self.optimizer = BayesianOptimizer(
                self.n_weights,
                n_init_samples=n_init_samples,
                init_method=init_method,
                noise=kernel_noise,
                optimize_noise=kernel_optimize_noise,
                sigma_sq=kernel_sigma_sq,
                length=kernel_l,
                alpha=acqui_ucb_alpha,
                seed=seed,
            )
        except ValueError as exc:
            raise RobotError(f"bo-cpg learner: {exc}") from None
        self.reset_robot = reset_robot_position
        self.output = Path(output_directory) if output_directory else None
        self.apply_parameters(self.optimizer.initial[0])  # replaced on the first update

    @classmethod
    def from_element(
        cls,
        controller: etree._Element,
        learner: etree._Element,
        coordinates: Sequence[tuple[int, int]],
        seed: int,
        robot: str = "robot",
    ) -> BayesianCPGBrain:
        def get(el: etree._Element, name: str, default: object) -> object:
            value = el.get(name)
            return default if value is None else clean_value(value)

        acquisition = str(get(learner, "acquisition_function", "UCB"))
        if acquisition != "UCB":
            warnings.warn(
                f"robot '{robot}': acquisition_function {acquisition!r} — Revolve's "
                f"DifferentialCPG always used UCB, and so does this",
                RobotWarning,
                stacklevel=3,
            )
        return cls(
            coordinates,
            cpg_parameters(controller),
            n_init_samples=int(get(learner, "n_init_samples", 50)),  # type: ignore[call-overload]
            n_learning_iterations=int(get(learner, "n_learning_iterations", 1450)),  # type: ignore[call-overload]
            init_method=str(get(learner, "init_method", "LHS")),
            kernel_noise=float(get(learner, "kernel_noise", 1e-8)),  # type: ignore[arg-type]
            kernel_optimize_noise=bool(get(learner, "kernel_optimize_noise", False)),
            kernel_sigma_sq=float(get(learner, "kernel_sigma_sq", 0.222)),  # type: ignore[arg-type]
            kernel_l=float(get(learner, "kernel_l", 0.55)),  # type: ignore[arg-type]
            acqui_ucb_alpha=float(get(learner, "acqui_ucb_alpha", 0.44)),  # type: ignore[arg-type]
            evaluation_rate=float(get(learner, "evaluation_rate", 60.0)),  # type: ignore[arg-type]
            reset_robot_position=bool(get(learner, "reset_robot_position", False)),
            output_directory=str(get(learner, "output_directory", "")),
            seed=int(get(learner, "seed", seed)),  # type: ignore[call-overload]
        )

    # --- the learning loop (LearningBrain) ---------------------------------------------------
    def next_parameters(self) -> Sequence[float]:
        return self.optimizer.ask().tolist()

    def apply_parameters(self, parameters: Sequence[float]) -> None:
        self.cpg = CPGBrain(self.coordinates, list(parameters), **self.cpg_options)  # type: ignore[arg-type]

    def control(self, inputs: np.ndarray, time: float, step: float) -> np.ndarray:
        return self.cpg.update(inputs, time, step)

    def _record(self, time: float) -> None:
        super()._record(time)
        last = self.history[-1]
        self.optimizer.tell(last.parameters, last.fitness)
        if self.output is not None:  # Revolve's fitnesses.txt and samples.txt
            self.output.mkdir(parents=True, exist_ok=True)
            with (self.output / "fitnesses.txt").open("a") as f:
                f.write(f"{last.fitness!r}\n")
            with (self.output / "samples.txt").open("a") as f:
                f.write(", ".join(repr(v) for v in last.parameters) + "\n")

    def best_brain(self) -> BrainCPG:
        """A ``cpg`` brain with the best weights so far and this CPG's parameters (what a robot
        file saves; Revolve's ``load_brain`` read the same weights back)."""
        if self.best_parameters is None:
            raise RobotError("no evaluation has finished yet: there is no best brain")
        return BrainCPG(dict(self.cpg_options), list(self.best_parameters))
