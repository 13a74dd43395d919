"""Revolve's RLPower brain (cpprevolve/revolve/gazebo/brains/RLPower.cpp): splines learnt online.

*Controller.* A policy is, per motor, a few control points spread evenly over a 5 s cycle. The
periodic cubic spline through them (GSL's ``cspline_periodic``) is sampled at
``interpolation_spline_size`` evenly spaced times (the interpolation cache); the motor output at
time t is the cache read linearly at t modulo 5 s, the cycle counted from the brain's first
update. The output goes to the motor as it is (the position motor clips it to [0, 1]).

*Learner.* Each policy runs for ``evaluation_rate`` seconds and gets Revolve's `Evaluator`
fitness. The best ``max_ranked_policies`` policies are kept, ranked by fitness (a policy whose
fitness equals a ranked one's is not added: Revolve keeps them in a map keyed by fitness). While
fewer are ranked, the next policy is random, N(0, σ) per point; then it is the current policy
moved to the fitness-weighted average of parents, plus N(0, σ) noise: all ranked policies
(algorithms A, C) or two, each the fitter of a random pair (B, D). σ starts at ``init_sigma``;
A and B multiply it by 0.98 per evaluation once the ranking is full, C and D by
exp(τ·N(0, 1)) every evaluation (τ = ``sigma_tau_correction``). Every ``interpolation_spline_size
// spline size`` evaluations, while a spline has at most 5 points, every spline (the current
one and the ranked ones) gets one more point. Revolve's C++ runs algorithm D. All noise comes
from one seeded numpy Generator, so a run is reproducible.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from lxml import etree

from ...numerics import solve
from ..brain.rlpower_splines import RLPOWER_DEFAULTS, rlpower_settings
from .learning import Evaluator, LearningBrain

__all__ = ["CYCLE_LENGTH", "SIGMA_DECAY", "RLPowerBrain", "periodic_spline"]

CYCLE_LENGTH = 5.0  # seconds: RLPower::CYCLE_LENGTH
SIGMA_DECAY = 0.98  # RLPower::SIGMA, algorithms A and B
MAX_GROWING_SIZE = 5  # splines grow while they have at most this many points


def periodic_spline(points: np.ndarray, samples: int, period: float = CYCLE_LENGTH) -> np.ndarray:
    """Each row of ``points`` (values at t = i·period/k, i < k, repeating with ``period``)
    through the periodic cubic spline, sampled at t = j·period/samples, j < samples."""
    y = np.atleast_2d(np.asarray(points, dtype=float))
    k = y.shape[1]
    h = period / k
    # second derivatives M: M[i−1] + 4·M[i] + M[i+1] = 6/h²·(y[i+1] − 2·y[i] + y[i−1]), cyclic
    system = np.zeros((k, k))
    for i in range(k):
        system[i, i] += 4.0
        system[i, (i - 1) % k] += 1.0
        system[i, (i + 1) % k] += 1.0
    curvature = 6.0 / h**2 * (np.roll(y, -1, axis=1) - 2.0 * y + np.roll(y, 1, axis=1))
    m = solve(system, curvature.T).T
    x = np.arange(samples) * (period / samples)
    left = np.minimum((x / h).astype(int), k - 1)
    right = (left + 1) % k
    t0 = x - left * h  # from the left knot
    t1 = h - t0  # to the right knot
    return (
        m[:, left] * t1**3 / (6 * h)
        + m[:, right] * t0**3 / (6 * h)
        + (y[:, left] - m[:, left] * h * h / 6) * t1 / h
        + (y[:, right] - m[:, right] * h * h / 6) * t0 / h
    )


class RLPowerBrain(LearningBrain):
    """RLPower on ``n_motors`` splines; see the module text. ``parameters`` are the policy's
    control points, motor by motor (so their number grows with the spline size)."""

    def __init__(
        self,
        n_motors: int,
        *,
        evaluation_rate: float = RLPOWER_DEFAULTS["evaluation_rate"],
        max_evaluations: int = RLPOWER_DEFAULTS["max_evaluations"],
        max_ranked_policies: int = RLPOWER_DEFAULTS["max_ranked_policies"],
        interpolation_spline_size: int = RLPOWER_DEFAULTS["interpolation_spline_size"],
        init_spline_size: int = RLPOWER_DEFAULTS["init_spline_size"],
        init_sigma: float = RLPOWER_DEFAULTS["init_sigma"],
        sigma_tau_correction: float = RLPOWER_DEFAULTS["sigma_tau_correction"],
        algorithm_type: str = RLPOWER_DEFAULTS["algorithm_type"],
        seed: int = 0,
        evaluator: Evaluator | None = None,
    ):
        if n_motors < 1:
            raise ValueError("RLPower needs at least one motor")
        if algorithm_type not in ("A", "B", "C", "D"):
            raise ValueError(f"unknown RLPower algorithm {algorithm_type!r} (A, B, C, D)")
        if max_ranked_policies < (3 if algorithm_type in ("B", "D") else 1):
            raise ValueError(f"algorithm {algorithm_type} needs more ranked policies")
        super().__init__(
            evaluation_rate=evaluation_rate,
            budget=max_evaluations,
            evaluator=evaluator or Evaluator(evaluation_rate),
        )
        self.n_motors = n_motors
        self.max_ranked = int(max_ranked_policies)
        self.cache_size = int(interpolation_spline_size)
        self.spline_size = int(init_spline_size)
        self.sigma = float(init_sigma)
        self.tau = float(sigma_tau_correction)
        self.algorithm = algorithm_type
        self.rng = np.random.default_rng(seed)
        self.step_rate = max(1, self.cache_size // self.spline_size)
        self.generation = 0
        self.ranked: list[tuple[float, np.ndarray]] = []  # best first
        self.sigmas: list[float] = [self.sigma]  # σ of each policy tried, in order
        self.policy = self.rng.normal(0.0, self.sigma, (n_motors, self.spline_size))
        self.cache = periodic_spline(self.policy, self.cache_size)
        self._cycle_start: float | None = None

    @classmethod
    def from_element(cls, learner: etree._Element, n_motors: int, seed: int = 0) -> RLPowerBrain:
        """The brain an ``rv:learner type="rlpower"`` element describes."""
        return cls(n_motors, seed=seed, **rlpower_settings(learner))

    # --- the learner -----------------------------------------------------------------------------
    def next_parameters(self) -> Sequence[float]:
        if self.history:  # the period just scored: RLPower::UpdatePolicy
            last = self.history[-1]
            current = np.asarray(last.parameters, dtype=float).reshape(self.n_motors, -1)
            self.policy = self.update_policy(current, last.fitness)
        return self.policy.ravel().tolist()

    def update_policy(self, current: np.ndarray, fitness: float) -> np.ndarray:
        """Rank ``current`` with its ``fitness`` and return the policy to try next."""
        if all(f != fitness for f, _ in self.ranked):
            self.ranked.append((fitness, current.copy()))
            self.ranked.sort(key=lambda item: -item[0])
            del self.ranked[self.max_ranked :]
        self.generation += 1
        if self.spline_size <= MAX_GROWING_SIZE and self.generation % self.step_rate == 0:
            current = self.grow(current)
        if self.algorithm in ("C", "D"):  # uncorrelated mutation with one step size
            self.sigma *= math.exp(self.tau * self.rng.standard_normal())
        elif len(self.ranked) >= self.max_ranked:
            self.sigma *= SIGMA_DECAY
        self.sigmas.append(self.sigma)
        shape = (self.n_motors, self.spline_size)
        if len(self.ranked) < self.max_ranked:
            return self.rng.normal(0.0, self.sigma, shape)
        if self.algorithm in ("B", "D"):
            first = self.binary_selection()
            second = first
            while second == first:
                second = self.binary_selection()
            parents = [self.ranked[first], self.ranked[second]]
        else:
            parents = self.ranked
        total = sum(f for f, _ in parents)
        if total == 0 or not math.isfinite(total):  # Revolve divides by it anyway (NaN)
            weights = [1.0 / len(parents)] * len(parents)
        else:
            weights = [f / total for f, _ in parents]
        step = np.zeros(shape)
        for weight, (_, policy) in zip(weights, parents, strict=True):
            step += (policy - current) * weight
        noise = self.rng.normal(0.0, self.sigma, shape)
        return step + (noise + current)

    def binary_selection(self) -> int:
        """The rank of the fitter of two different ranked policies drawn at random."""
        first = int(self.rng.integers(self.max_ranked))
        second = first
        while second == first:
            second = int(self.rng.integers(self.max_ranked))
        return min(first, second)  # ranked best first, fitnesses all different

    def grow(self, current: np.ndarray) -> np.ndarray:
        """One more control point per spline, for ``current`` and the ranked policies: each
        spline resampled at the new points (RLPower::IncreaseSplinePoints)."""
        self.spline_size += 1
        self.step_rate = max(1, self.cache_size // self.spline_size)
        self.ranked = [(f, periodic_spline(p, self.spline_size)) for f, p in self.ranked]
        return periodic_spline(current, self.spline_size)

    # --- the controller --------------------------------------------------------------------------
    def apply_parameters(self, parameters: Sequence[float]) -> None:
        self.policy = np.asarray(parameters, dtype=float).reshape(self.n_motors, -1)
        self.cache = periodic_spline(self.policy, self.cache_size)

    def control(self, inputs: np.ndarray, time: float, step: float) -> np.ndarray:
        """The cache read linearly at ``time`` in the 5 s cycle (RLPower::Output)."""
        if self._cycle_start is None:
            self._cycle_start = time
        x = time - self._cycle_start
        while x >= CYCLE_LENGTH:
            self._cycle_start += CYCLE_LENGTH
            x = time - self._cycle_start
        x = x / CYCLE_LENGTH * self.cache_size
        below = int(x)
        a = below % self.cache_size
        b = (a + 1) % self.cache_size
        ya, yb = self.cache[:, a], self.cache[:, b]
        return ya + (yb - ya) * (x - below)

    def reset(self) -> None:
        super().reset()
        self._cycle_start = None
