"""Inertia tensors that break (or sit on) the triangle inequality compile in MuJoCo on any CPU.

MuJoCo checks A + B ≥ C on its own eigen-decomposition of a full tensor, without tolerance,
so a tensor put exactly on the boundary compiles or not depending on the last bits of rounding.
The random rotations below make that certain to show: without the margin a share of them is
rejected on any machine; with it none is.
"""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from pyrevolve.simulation.inertia import MARGIN, balanced_inertia

ROTATIONS = 300


def _rotations(seed: int, n: int = ROTATIONS) -> list[np.ndarray]:
    rng = np.random.default_rng(seed)
    result = []
    for q in rng.normal(size=(n, 4)):
        q /= np.linalg.norm(q)
        m = np.zeros(9)
        mujoco.mju_quat2Mat(m, q)
        result.append(m.reshape(3, 3))
    return result


def _tensor(moments: tuple[float, float, float], rotation: np.ndarray) -> tuple[float, ...]:
    t = rotation @ np.diag(moments) @ rotation.T
    return (t[0, 0], t[1, 1], t[2, 2], t[0, 1], t[0, 2], t[1, 2])


def _compile(fullinertia: tuple[float, ...]) -> np.ndarray | None:
    """The principal moments MuJoCo compiles for a free body, or None if it rejects them."""
    spec = mujoco.MjSpec()
    body = spec.worldbody.add_body(name="b", pos=[0, 0, 1])
    body.add_freejoint()
    body.explicitinertial = True
    body.mass = 1.0
    body.fullinertia = list(fullinertia)
    try:
        model = spec.compile()
    except ValueError as exc:
        assert "A + B >= C" in str(exc)
        return None
    return np.sort(model.body_inertia[1])


def _slack(moments: np.ndarray) -> float:
    a, b, c = np.sort(moments)
    return float((a + b - c) / c)


# principal moments: a flat plate exactly on the boundary, two tensors that break it
# (Gazebo's demo_joint_types ball is the second kind), and a thin rod
CASES = {
    "plate": (0.001, 0.002, 0.003),
    "broken": (0.001, 0.002, 0.0035),
    "ball_ball": (0.00096, 0.00096, 0.00396),
    "rod": (0.0, 0.004, 0.004),
}


@pytest.mark.parametrize("name", CASES)
def test_rotated_full_tensors_compile_with_the_margin_kept(name: str) -> None:
    for rotation in _rotations(seed=len(name)):
        balanced = balanced_inertia(*_tensor(CASES[name], rotation))
        moments = _compile(balanced.fullinertia)
        assert moments is not None, f"{name}: {balanced.fullinertia} rejected"
        assert _slack(moments) >= 0.5 * MARGIN


@pytest.mark.parametrize("name", ["plate", "broken", "ball_ball"])
def test_without_the_margin_some_rotations_are_rejected(name: str) -> None:
    """The control: the tensors above really are at the edge of what MuJoCo's rounding
    accepts, so the test before would fail without the margin."""
    rejected = sum(
        _compile(balanced_inertia(*_tensor(CASES[name], r), margin=0.0).fullinertia) is None
        for r in _rotations(seed=len(name))
    )
    assert rejected >= ROTATIONS // 20, f"{name}: only {rejected} of {ROTATIONS} rejected"


def test_diagonal_tensors_that_break_the_inequality_are_moved_inside() -> None:
    rng = np.random.default_rng(7)
    for _ in range(ROTATIONS):
        a, b = rng.uniform(1e-4, 1e-2, size=2)
        c = (a + b) * rng.uniform(1.0, 3.0)
        order = rng.permutation(3)
        diagonal = np.array([a, b, c])[order]
        balanced = balanced_inertia(*diagonal)
        assert balanced.fullinertia[3:] == (0.0, 0.0, 0.0)
        fixed = np.array(balanced.fullinertia[:3])
        assert int(np.argmax(fixed)) == int(np.argmax(diagonal))  # the same axis stays largest
        assert _slack(fixed) >= MARGIN * (1 - 1e-6)
        moments = _compile(balanced.fullinertia)
        assert moments is not None
        assert _slack(moments) >= MARGIN * (1 - 1e-6)


def test_a_diagonal_on_the_boundary_is_exact_and_kept_bitwise() -> None:
    """MuJoCo takes a diagonal tensor's moments exactly; one that satisfies A + B >= C in
    floating point needs no margin and must not change (results stay bitwise)."""
    a, b = 0.1, 0.2
    on_boundary = (a, b, a + b, 0.0, 0.0, 0.0)
    assert balanced_inertia(*on_boundary).fullinertia == on_boundary
    assert _compile(on_boundary) is not None
    just_over = (
        a,
        b,
        float(np.nextafter(a + b, 1.0)),
    )  # an ulp over: rounding, fixed silently
    balanced = balanced_inertia(*just_over)
    assert balanced.note is None
    assert balanced.fullinertia[2] < a + b
    assert _compile(balanced.fullinertia) is not None


def test_valid_tensors_are_returned_bitwise() -> None:
    for rotation in _rotations(seed=3, n=50):
        tensor = _tensor((0.002, 0.003, 0.004), rotation)
        assert balanced_inertia(*tensor).fullinertia == tensor
    assert balanced_inertia(0.3, 0.2, 0.4, 0.01).fullinertia == (0.3, 0.2, 0.4, 0.01, 0.0, 0.0)


def test_a_note_only_for_tensors_that_really_break_the_inequality() -> None:
    rotation = _rotations(seed=1, n=1)[0]
    broken = balanced_inertia(*_tensor(CASES["broken"], rotation))
    assert broken.note is not None and "0.0035 changed to" in broken.note
    assert balanced_inertia(*_tensor(CASES["plate"], rotation)).note is None
    assert balanced_inertia(0.001, 0.002, 0.0035).note is not None


def test_principal_axes_are_kept() -> None:
    rotation = _rotations(seed=5, n=1)[0]
    balanced = balanced_inertia(*_tensor(CASES["broken"], rotation))
    ixx, iyy, izz, ixy, ixz, iyz = balanced.fullinertia
    fixed = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
    np.testing.assert_allclose(
        rotation.T @ fixed @ rotation,
        np.diag([0.001, 0.002, 0.003 - MARGIN * 0.0035]),
        atol=1e-15,
    )


def test_negative_moments_are_left_for_mujoco_to_report() -> None:
    tensor = (-0.001, 0.002, 0.003, 0.0, 0.0, 0.0)
    assert balanced_inertia(*tensor).fullinertia == tensor
    assert balanced_inertia(0.0, 0.0, 0.0).fullinertia == (0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
