"""Vector3, Quaternion and Pose against rotation matrices built independently with numpy."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pyrevolve.SDF.elements import FramedPose
from pyrevolve.SDF.math import Pose, Quaternion, Vector3


def rx(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def ry(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rz(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def sdf_matrix(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """SDFormat's extrinsic X-Y-Z rotation (sdformat.org/spec, //pose)."""
    return rz(yaw) @ ry(pitch) @ rx(roll)


RNG = np.random.default_rng(20240601)
RANDOM_RPY = [tuple(v) for v in RNG.uniform(-math.pi, math.pi, size=(40, 3))]
SPECIAL_RPY = [
    (0.0, 0.0, 0.0),
    (math.pi, 0.0, 0.0),
    (0.0, math.pi / 2, 0.0),
    (0.3, math.pi / 2, 0.2),  # gimbal lock: only yaw - roll is determined
    (0.3, -math.pi / 2, -1.0),
    (1.0, math.pi / 2 - 1e-9, 0.5),  # just short of gimbal lock
    (-2.0, 0.0, 0.0),
    (0.0, 0.0, -math.pi / 2),
]


@pytest.mark.parametrize("rpy", RANDOM_RPY + SPECIAL_RPY)
def test_from_rpy_matches_rz_ry_rx(rpy: tuple[float, float, float]) -> None:
    q = Quaternion.from_rpy(*rpy)
    assert q.norm() == pytest.approx(1.0, abs=1e-12)
    np.testing.assert_allclose(q.to_matrix(), sdf_matrix(*rpy), atol=1e-12)


@pytest.mark.parametrize("rpy", RANDOM_RPY + SPECIAL_RPY)
def test_get_rpy_round_trip(rpy: tuple[float, float, float]) -> None:
    q = Quaternion.from_rpy(*rpy)
    roll, pitch, yaw = q.get_rpy()
    assert -math.pi <= roll <= math.pi
    assert -math.pi / 2 <= pitch <= math.pi / 2
    assert -math.pi <= yaw <= math.pi
    np.testing.assert_allclose(sdf_matrix(roll, pitch, yaw), sdf_matrix(*rpy), atol=1e-12)
    assert Quaternion.from_rpy(roll, pitch, yaw).is_close(q, 1e-12)


def test_get_rpy_returns_the_angles_themselves_away_from_gimbal_lock() -> None:
    assert Quaternion.from_rpy(0.1, -0.2, 0.3).get_rpy() == pytest.approx(
        (0.1, -0.2, 0.3), abs=1e-12
    )
    assert Quaternion.from_rpy(0.0, 1.5707, 0.0).get_rpy() == pytest.approx(
        (0, 1.5707, 0), abs=1e-9
    )


def test_get_rpy_of_unnormalised_quaternion() -> None:
    q = Quaternion.from_rpy(0.4, 0.5, -0.6)
    scaled = Quaternion(*(3.0 * c for c in q))
    assert scaled.get_rpy() == pytest.approx((0.4, 0.5, -0.6), abs=1e-12)


@pytest.mark.parametrize("rpy", RANDOM_RPY[:10])
def test_rotate_matches_matrix(rpy: tuple[float, float, float]) -> None:
    q = Quaternion.from_rpy(*rpy)
    v = Vector3(0.3, -1.2, 2.5)
    np.testing.assert_allclose(q.rotate(v).to_array(), sdf_matrix(*rpy) @ v.to_array(), atol=1e-12)


def test_rotate_known_values() -> None:
    # yaw by +90°: x -> y; pitch by +90°: x -> -z; roll by +90°: y -> z
    assert Quaternion.from_rpy(0, 0, math.pi / 2).rotate(Vector3(1, 0, 0)) == pytest.approx(
        Vector3(0, 1, 0)
    )
    np.testing.assert_allclose(
        Quaternion.from_rpy(0, math.pi / 2, 0).rotate(Vector3(1, 0, 0)).to_array(),
        [0, 0, -1],
        atol=1e-15,
    )
    np.testing.assert_allclose(
        Quaternion.from_rpy(math.pi / 2, 0, 0).rotate(Vector3(0, 1, 0)).to_array(),
        [0, 0, 1],
        atol=1e-15,
    )


def test_quaternion_product_is_matrix_product() -> None:
    a, b = RANDOM_RPY[0], RANDOM_RPY[1]
    q = Quaternion.from_rpy(*a) * Quaternion.from_rpy(*b)
    np.testing.assert_allclose(q.to_matrix(), sdf_matrix(*a) @ sdf_matrix(*b), atol=1e-12)


def test_from_matrix_inverts_to_matrix() -> None:
    for rpy in RANDOM_RPY[:10] + SPECIAL_RPY:
        m = sdf_matrix(*rpy)
        np.testing.assert_allclose(Quaternion.from_matrix(m).to_matrix(), m, atol=1e-12)


def test_from_angle_axis() -> None:
    q = Quaternion.from_angle_axis(0.7, Vector3(0, 0, 2))
    np.testing.assert_allclose(q.to_matrix(), rz(0.7), atol=1e-15)


def test_is_close_treats_q_and_minus_q_as_equal_and_is_strict() -> None:
    q = Quaternion.from_rpy(0.1, 0.2, 0.3)
    assert q.is_close(Quaternion(-q.w, -q.x, -q.y, -q.z))
    # 10 µrad apart is not "close" at the default 1e-9 tolerance
    assert not q.is_close(Quaternion.from_rpy(0.1, 0.2, 0.3 + 1e-5))
    assert q.is_close(Quaternion.from_rpy(0.1, 0.2, 0.3 + 1e-12))


def homogeneous(pose: Pose) -> np.ndarray:
    t = np.eye(4)
    t[:3, :3] = pose.rotation.to_matrix()
    t[:3, 3] = pose.position.to_array()
    return t


def test_pose_composition_matches_homogeneous_matrices() -> None:
    a = Pose.from_xyz_rpy(1, 2, 3, 0.1, 0.2, 0.3)
    b = Pose.from_xyz_rpy(-0.5, 0.4, 2.0, -1.0, 0.7, 2.5)
    np.testing.assert_allclose(homogeneous(a * b), homogeneous(a) @ homogeneous(b), atol=1e-12)


def test_pose_composition_example() -> None:
    # a frame at x=1, yawed 90°: its local point (1, 0, 0) is at (1, 1, 0) in the parent
    a = Pose.from_xyz_rpy(1, 0, 0, 0, 0, math.pi / 2)
    b = Pose.from_xyz_rpy(1, 0, 0)
    composed = a * b
    assert composed.position.to_array() == pytest.approx([1, 1, 0])
    assert a.transform(Vector3(1, 0, 0)).to_array() == pytest.approx([1, 1, 0])
    assert composed.rpy == pytest.approx((0, 0, math.pi / 2))


def test_pose_inverse() -> None:
    a = Pose.from_xyz_rpy(1, -2, 0.5, 0.3, -0.4, 1.1)
    assert (a * a.inverse()).is_close(Pose())
    assert (a.inverse() * a).is_close(Pose())
    np.testing.assert_allclose(homogeneous(a.inverse()), np.linalg.inv(homogeneous(a)), atol=1e-12)
    p = Vector3(0.2, 0.3, -0.7)
    assert a.inverse().transform(a.transform(p)).to_array() == pytest.approx(p.to_array())


def test_pose_is_close_detects_position_and_rotation_changes() -> None:
    a = Pose.from_xyz_rpy(1, 2, 3, 0.1, 0.2, 0.3)
    assert a.is_close(Pose.from_xyz_rpy(1, 2, 3, 0.1, 0.2, 0.3))
    assert not a.is_close(Pose.from_xyz_rpy(1, 2, 3 + 1e-6, 0.1, 0.2, 0.3))
    assert not a.is_close(Pose.from_xyz_rpy(1, 2, 3, 0.1, 0.2 + 1e-6, 0.3))


def test_vector_operations() -> None:
    a, b = Vector3(1, 2, 3), Vector3(-2, 0.5, 4)
    assert a + b == Vector3(-1, 2.5, 7)
    assert a - b == Vector3(3, 1.5, -1)
    assert 2 * a == a * 2 == Vector3(2, 4, 6)
    assert a.dot(b) == pytest.approx(-2 + 1 + 12)
    np.testing.assert_allclose(a.cross(b).to_array(), np.cross(a.to_array(), b.to_array()))
    assert Vector3(3, 4, 0).normalized() == pytest.approx(Vector3(0.6, 0.8, 0))
    with pytest.raises(ValueError):
        Vector3().normalized()
    assert Vector3.of(np.array([1, 2, 3])) == a
    assert hash(a) == hash(Vector3(1.0, 2.0, 3.0))


def test_framed_pose_of_pose_round_trips() -> None:
    pose = Pose.from_xyz_rpy(1, 2, 3, 0.3, math.pi / 2, -0.4)
    framed = FramedPose.of(pose, relative_to="link")
    assert framed.relative_to == "link"
    assert framed.transform.is_close(pose, 1e-12)
    assert FramedPose.of(Vector3(1, 2, 3)).values == (1, 2, 3, 0, 0, 0)
    assert FramedPose.of(None) == FramedPose()


def test_get_rpy_at_gimbal_lock_is_canonical() -> None:
    s = math.sqrt(0.5)
    assert Quaternion(s, 0, s, 0).get_rpy() == pytest.approx((0, math.pi / 2, 0), abs=1e-15)
    assert Quaternion(s, 0, -s, 0).get_rpy() == pytest.approx((0, -math.pi / 2, 0), abs=1e-15)
    # roll and yaw are not separately determined there; only yaw - roll is (for +90°)
    roll, pitch, yaw = Quaternion.from_rpy(0.3, math.pi / 2, 0.2).get_rpy()
    assert pitch == pytest.approx(math.pi / 2)
    assert yaw - roll == pytest.approx(0.2 - 0.3)


@pytest.mark.parametrize("angle", [1e-10, 1e-6, 2e-3, 0.5, 3.0])
def test_is_close_tolerance_is_the_rotation_angle(angle: float) -> None:
    a = Quaternion.from_rpy(0.2, -0.1, 0.4)
    b = a * Quaternion.from_angle_axis(angle, Vector3(1, 2, 3))
    assert a.is_close(b, angle * 1.001)
    assert not a.is_close(b, angle * 0.999)
