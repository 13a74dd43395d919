"""Bayesian optimisation over the unit box, as Revolve's DifferentialCPG ran it with Limbo.

`BayesianOptimizer` is ask/tell: `ask` gives the next point, `tell` its value (higher is
better). The first ``n_init_samples`` points are a Latin hypercube (``LHS``: one sample in
every 1/n-wide stratum of every dimension, strata shuffled per dimension, as Revolve drew
them) or uniform (``RS``); after those, each point maximises UCB, μ(x) + α·σ(x), of a Gaussian
process fitted to every point told so far: a Matérn-5/2 kernel with variance ``sigma_sq`` and
length scale ``length``, ``noise`` on its diagonal, and the mean of the observations as its
prior mean (Limbo's ``mean::Data``). The GP is scikit-learn's with the hyperparameters fixed
(``optimize_noise`` fits only the noise); the acquisition is maximised by L-BFGS-B from the
best of 1000 seeded random points and the best point so far (Limbo used NLopt's DIRECT), so a
seed gives the same points every time. Why scikit-learn: docs/design-notes.md.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from ...numerics import one_blas_thread

__all__ = ["BayesianOptimizer", "latin_hypercube"]

RANDOM_CANDIDATES = 1000  # points the acquisition is evaluated at before local refinement
REFINED_STARTS = 3  # of which the best are refined by L-BFGS-B
REFINE_ITERATIONS = 30


def latin_hypercube(rng: np.random.Generator, n_samples: int, dimensions: int) -> np.ndarray:
    """Revolve's LHS: sample i of dimension j lies in stratum perm_j[i] of width 1/n_samples."""
    width = 1.0 / n_samples
    strata = np.stack([rng.permutation(n_samples) for _ in range(dimensions)], axis=1)
    return strata * width + rng.random((n_samples, dimensions)) * width


class BayesianOptimizer:
    """Ask/tell BO maximising a function on [0, 1]^dimensions."""

    def __init__(
        self,
        dimensions: int,
        *,
        n_init_samples: int = 50,
        init_method: str = "LHS",
        noise: float = 1e-8,
        optimize_noise: bool = False,
        sigma_sq: float = 0.222,
        length: float = 0.55,
        alpha: float = 0.44,
        seed: int = 0,
    ):
        if dimensions < 1:
            raise ValueError(f"dimensions must be at least 1, got {dimensions}")
        if n_init_samples < 1:
            raise ValueError(f"n_init_samples must be at least 1, got {n_init_samples}")
        if not (sigma_sq > 0 and length > 0 and noise >= 0):
            raise ValueError("sigma_sq and length must be positive and noise not negative")
        self.dimensions = dimensions
        self.rng = np.random.default_rng(seed)
        if init_method == "LHS":
            self.initial = latin_hypercube(self.rng, n_init_samples, dimensions)
        elif init_method == "RS":
            self.initial = self.rng.random((n_init_samples, dimensions))
        else:
            raise ValueError(f"init_method must be LHS or RS, got {init_method!r}")
        self.noise, self.optimize_noise = noise, optimize_noise
        self.sigma_sq, self.length, self.alpha = sigma_sq, length, alpha
        self.x: list[np.ndarray] = []
        self.y: list[float] = []
        self._asked = 0

    @property
    def best(self) -> tuple[np.ndarray, float] | None:
        """The best point told so far and its value."""
        if not self.y:
            return None
        i = int(np.argmax(self.y))
        return self.x[i], self.y[i]

    def ask(self) -> np.ndarray:
        """The next point: an initial sample while any is left, then the UCB maximum."""
        if self._asked < len(self.initial):
            self._asked += 1
            return self.initial[self._asked - 1].copy()
        self._asked += 1
        if not self.y:
            return self.rng.random(self.dimensions)
        with one_blas_thread():
            return self._maximise_ucb()

    def ask_initial(self) -> np.ndarray:
        """Every initial sample not asked yet, at once (they do not depend on any value)."""
        rest = self.initial[self._asked :].copy()
        self._asked = max(self._asked, len(self.initial))
        return rest

    def tell(self, x: Sequence[float] | np.ndarray, value: float) -> None:
        point = np.asarray(x, dtype=float)
        if point.shape != (self.dimensions,):
            raise ValueError(f"expected a point of {self.dimensions} values, got {point.shape}")
        self.x.append(point)
        self.y.append(float(value))

    def gaussian_process(self) -> tuple[Any, float]:
        """The GP fitted to every point told so far, and the prior mean it was fitted around
        (predictions are relative to it)."""
        from sklearn.gaussian_process import GaussianProcessRegressor
        from sklearn.gaussian_process.kernels import ConstantKernel, Matern, WhiteKernel

        x, y = np.array(self.x), np.array(self.y)
        mean = float(y.mean())
        kernel = ConstantKernel(self.sigma_sq, "fixed") * Matern(self.length, "fixed", nu=2.5)
        if self.optimize_noise:
            kernel = kernel + WhiteKernel(max(self.noise, 1e-10), (1e-10, 1.0))
            gp = GaussianProcessRegressor(kernel, alpha=1e-10, normalize_y=False)
        else:
            gp = GaussianProcessRegressor(
                kernel, alpha=max(self.noise, 1e-12), optimizer=None, normalize_y=False
            )
        gp.fit(x, y - mean)
        return gp, mean

    def _maximise_ucb(self) -> np.ndarray:
        from scipy.optimize import minimize

        gp, _mean = self.gaussian_process()

        def negative_ucb(points: np.ndarray) -> np.ndarray:
            mu, sigma = gp.predict(np.atleast_2d(points), return_std=True)
            return -(mu + self.alpha * sigma)

        candidates = self.rng.random((RANDOM_CANDIDATES, self.dimensions))
        best = self.best
        if best is not None:
            candidates = np.vstack([candidates, best[0]])
        scores = negative_ucb(candidates)
        best_x, best_score = candidates[np.argmin(scores)], float(scores.min())
        bounds = [(0.0, 1.0)] * self.dimensions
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
