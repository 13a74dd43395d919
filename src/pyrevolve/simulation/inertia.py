"""Inertia tensors as MuJoCo's compiler accepts them.

MuJoCo rejects a body whose principal moments break the triangle inequality (A + B ≥ C; ODE,
and so Gazebo, accepts them: "inertia must satisfy A + B >= C"). It takes the principal moments
from its own eigen-decomposition (``mju_eig3``) of the tensor we give, and checks them without
any tolerance. For a full tensor (non-zero products) those moments carry rounding errors of
about 1e-14 of the largest element, and their last bits depend on the MuJoCo version and on the
CPU (MuJoCo 4.1 rewrote its 3x3 kernels on a SIMD layer; numpy's LAPACK picks kernels per CPU).
A tensor that is on the boundary, or was moved exactly onto it, therefore compiles on one
machine and is rejected on another.

So a tensor is accepted unchanged only when it satisfies the inequality with a margin that no
rounding can use up (`MARGIN` of the largest moment), and a tensor that does not is moved
inside by that margin. A diagonal tensor is exempt from the margin test: MuJoCo takes its
diagonal as the principal moments exactly, so the check is exact arithmetic on the values given.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..numerics import Remembered, float_bits, matmul

__all__ = ["MARGIN", "BalancedInertia", "balanced_inertia"]

MARGIN = 1e-9
"""Slack kept in A + B − C, relative to the largest moment: 1e5 times MuJoCo's eigen-solver
tolerance (4e-15 of the largest element), and far below any physical difference."""

_ROUNDING = 1e-12
"""Violations (relative to the largest moment) up to this are rounding, not a bad tensor: they
are corrected without a warning."""


@dataclass(frozen=True)
class BalancedInertia:
    """A tensor as MuJoCo's ``fullinertia`` (ixx, iyy, izz, ixy, ixz, iyz), and a note saying
    what changed when the given tensor really broke the triangle inequality."""

    fullinertia: tuple[float, float, float, float, float, float]
    note: str | None = None


def _exactly_valid(a: float, b: float, c: float) -> bool:
    """MuJoCo's own test, in the same floating-point operations."""
    return not (a + b < c or a + c < b or b + c < a)


def _moved_inside(moments: np.ndarray, margin: float) -> np.ndarray:
    """Ascending moments (a ≤ b ≤ c) changed as little as possible so that every pair sums to
    at least the third plus ``margin·c``: the smallest is raised to the margin if it is below
    it, then the largest lowered."""
    a, b, c = (float(m) for m in moments)
    slack = margin * c
    a = max(a, slack)
    b = max(b, a)
    c = min(c, a + b - slack)
    return np.array([a, b, c])


_remembered: Remembered[BalancedInertia] = Remembered()


def balanced_inertia(
    ixx: float,
    iyy: float,
    izz: float,
    ixy: float = 0.0,
    ixz: float = 0.0,
    iyz: float = 0.0,
    *,
    margin: float = MARGIN,
) -> BalancedInertia:
    """The tensor MuJoCo will accept for these moments and products (SDF's sign convention).

    Unchanged when it is valid with ``margin`` to spare (exactly valid, for a diagonal one);
    otherwise its principal moments are moved inside the triangle inequality by ``margin`` of
    the largest one, keeping the principal axes. Tensors with a negative or zero moment are
    returned unchanged, for MuJoCo to report (they are not a rounding matter). Results are
    remembered by the values' bits: a population's links repeat.
    """
    full = (ixx, iyy, izz, ixy, ixz, iyz)
    return _remembered.get(float_bits((*full, margin)), lambda: _balanced(full, margin))


def _balanced(full: tuple[float, ...], margin: float) -> BalancedInertia:
    ixx, iyy, izz, ixy, ixz, iyz = full
    diagonal = not (ixy or ixz or iyz)
    if diagonal:
        if _exactly_valid(ixx, iyy, izz):
            return BalancedInertia(full)
        order = np.argsort([ixx, iyy, izz], kind="stable")
        moments = np.array([ixx, iyy, izz])[order]
    else:
        tensor = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
        moments, axes = np.linalg.eigh(tensor)
    a, b, c = (float(m) for m in moments)
    if c <= 0 or a < -_ROUNDING * c:
        return BalancedInertia(full)
    if not diagonal and a + b - c >= margin * c:
        return BalancedInertia(full)
    fixed = _moved_inside(moments, margin)
    if diagonal:
        values = np.empty(3)
        values[order] = fixed
        result = (float(values[0]), float(values[1]), float(values[2]), 0.0, 0.0, 0.0)
    else:
        t = matmul(axes * fixed, axes.T)  # axes · diag(fixed) · axesᵀ
        t = (t + t.T) / 2
        result = (t[0, 0], t[1, 1], t[2, 2], t[0, 1], t[0, 2], t[1, 2])
        result = tuple(float(v) for v in result)  # type: ignore[assignment]
    if c - (a + b) <= _ROUNDING * c:
        return BalancedInertia(result)  # on the boundary: moved by the margin, not a bad tensor
    note = f"principal moments {a:.6g}, {b:.6g}, {c:.6g} changed to " + ", ".join(
        f"{m:.6g}" for m in fixed
    )
    return BalancedInertia(result, note)
