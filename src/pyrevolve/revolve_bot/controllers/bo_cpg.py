"""The runtime of Revolve's ``bo-cpg`` brain: a DifferentialCPG whose weights Bayesian
optimisation learns online (cpprevolve/revolve/gazebo/brains/DifferentialCPG.cpp, which ran
the Limbo library).

As Revolve does it: each weight vector in [0, 1]ⁿ (n = hinges + coupled pairs; weight w maps
to w·2·range_ub − range_ub) drives the CPG for ``evaluation_rate`` seconds and is scored by
Revolve's directed-locomotion `Evaluator`. The first ``n_init_samples`` vectors are a Latin
hypercube (``LHS``: one sample per 1/n-wide stratum of every weight, strata shuffled per
weight) or uniform (``RS``); after that each vector maximises UCB, μ(x) + α·σ(x), of a
Gaussian process fitted to every vector tried so far: a Matérn-5/2 kernel with
``kernel_sigma_sq`` and ``kernel_l``, ``kernel_noise`` on its diagonal, and the mean of the
observations as its prior mean (Limbo's ``mean::Data``). After ``n_learning_iterations`` the
best vector stays. The neuron state is reset whenever the weights change.

The GP is scikit-learn's `GaussianProcessRegressor` with the hyperparameters fixed (Limbo's
GP does not fit them; ``kernel_optimize_noise`` fits only the noise, by maximum likelihood).
The acquisition is maximised over the box by L-BFGS-B from the best of 1000 seeded random
points and the best vector so far (Limbo used NLopt's DIRECT), so runs are reproducible.
Revolve always used UCB whatever ``acquisition_function`` said (its EI and GP-UCB branches
were commented out); so does this.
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
from .brains import CPGBrain, cpg_parameters
from .learning import Evaluator, LearningBrain

__all__ = ["BayesianCPGBrain", "latin_hypercube"]

RANDOM_CANDIDATES = 1000  # points the acquisition is evaluated at before local refinement
REFINED_STARTS = 3  # of which the best are refined by L-BFGS-B
REFINE_ITERATIONS = 30


def latin_hypercube(rng: np.random.Generator, n_samples: int, dimensions: int) -> np.ndarray:
    """Revolve's LHS: sample i of weight j lies in stratum perm_j[i] of width 1/n_samples."""
    width = 1.0 / n_samples
    strata = np.stack([rng.permutation(n_samples) for _ in range(dimensions)], axis=1)
    return strata * width + rng.random((n_samples, dimensions)) * width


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
        self.rng = np.random.default_rng(seed)
        if init_method == "LHS":
            self.initial = latin_hypercube(self.rng, n_init_samples, self.n_weights)
        elif init_method == "RS":
            self.initial = self.rng.random((n_init_samples, self.n_weights))
        else:
            raise RobotError(f"init_method must be LHS or RS, got {init_method!r}")
        self.kernel_noise = kernel_noise
        self.optimize_noise = kernel_optimize_noise
        self.sigma_sq = kernel_sigma_sq
        self.length = kernel_l
        self.alpha = acqui_ucb_alpha
        self.reset_robot = reset_robot_position
        self.output = Path(output_directory) if output_directory else None
        self.apply_parameters(self.initial[0])  # replaced on the first update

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
        done = len(self.history)
        if done < len(self.initial):
            return self.initial[done].tolist()
        return self._maximise_ucb().tolist()

    def apply_parameters(self, parameters: Sequence[float]) -> None:
        self.cpg = CPGBrain(self.coordinates, list(parameters), **self.cpg_options)  # type: ignore[arg-type]

    def control(self, inputs: np.ndarray, time: float, step: float) -> np.ndarray:
        return self.cpg.update(inputs, time, step)

    def _record(self, time: float) -> None:
        super()._record(time)
        if self.output is not None:  # Revolve's fitnesses.txt and samples.txt
            self.output.mkdir(parents=True, exist_ok=True)
            last = self.history[-1]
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

    # --- Bayesian optimisation -----------------------------------------------------------------
    def gaussian_process(self) -> tuple[object, float]:
        """The GP fitted to every evaluation so far, and the prior mean it was fitted around."""
        from sklearn.gaussian_process import GaussianProcessRegressor
        from sklearn.gaussian_process.kernels import ConstantKernel, Matern, WhiteKernel

        x = np.array([e.parameters for e in self.history])
        y = np.array([e.fitness for e in self.history])
        mean = float(y.mean())
        kernel = ConstantKernel(self.sigma_sq, "fixed") * Matern(self.length, "fixed", nu=2.5)
        if self.optimize_noise:
            kernel = kernel + WhiteKernel(max(self.kernel_noise, 1e-10), (1e-10, 1.0))
            gp = GaussianProcessRegressor(kernel, alpha=1e-10, normalize_y=False)
        else:
            gp = GaussianProcessRegressor(
                kernel, alpha=max(self.kernel_noise, 1e-12), optimizer=None, normalize_y=False
            )
        gp.fit(x, y - mean)
        return gp, mean

    def _maximise_ucb(self) -> np.ndarray:
        from scipy.optimize import minimize

        gp, _mean = self.gaussian_process()

        def negative_ucb(points: np.ndarray) -> np.ndarray:
            mu, sigma = gp.predict(np.atleast_2d(points), return_std=True)  # type: ignore[attr-defined]
            return -(mu + self.alpha * sigma)

        candidates = self.rng.random((RANDOM_CANDIDATES, self.n_weights))
        if self.best_parameters is not None:
            candidates = np.vstack([candidates, self.best_parameters])
        scores = negative_ucb(candidates)
        best_x, best_score = candidates[np.argmin(scores)], float(scores.min())
        bounds = [(0.0, 1.0)] * self.n_weights
        for start in candidates[np.argsort(scores)[:REFINED_STARTS]]:
            result = minimize(
                lambda p: float(negative_ucb(p)[0]),
                start,
                method="L-BFGS-B",
                bounds=bounds,
                options={"maxiter": REFINE_ITERATIONS},
            )
            if result.fun < best_score:
                best_x, best_score = np.clip(result.x, 0.0, 1.0), float(result.fun)
        return best_x
