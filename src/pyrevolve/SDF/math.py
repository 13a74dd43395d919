"""Small immutable 3-D math types used by SDF poses and by Revolve's API.

`Vector3`, `Quaternion` and `Pose` keep Revolve's names (`pyrevolve.SDF.math`) and
behave as values: they compare equal by components and can be hashed. Rotations follow
SDFormat: a pose's roll/pitch/yaw is the extrinsic X-Y-Z rotation Rz(yaw)·Ry(pitch)·Rx(roll).

The arithmetic is written once, in functions on plain tuples (``vec_*``, ``quat_*``,
``pose_*``), which the classes' methods call: code that composes many poses (a robot's
layout, its compilation) uses the functions directly and skips building an object for every
intermediate result, with the very same floating-point operations.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Iterator
from dataclasses import dataclass

import numpy as np

__all__ = [
    "Pose",
    "Quat",
    "Quaternion",
    "Vec",
    "Vector3",
    "pose_inverse",
    "pose_mul",
    "pose_transform",
    "quat_conjugate",
    "quat_from_rpy",
    "quat_matrix",
    "quat_mul",
    "quat_normalized",
    "quat_rotate",
    "quat_rpy",
    "vec_add",
    "vec_normalized",
    "vec_sub",
]

Vec = tuple[float, float, float]
Quat = tuple[float, float, float, float]  # (w, x, y, z)


def vec_add(a: Vec, b: Vec) -> Vec:
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def vec_sub(a: Vec, b: Vec) -> Vec:
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def vec_normalized(v: Vec) -> Vec:
    x, y, z = v
    n = math.sqrt(x * x + y * y + z * z)
    if n == 0.0:
        raise ValueError("cannot normalize a zero vector")
    return (x / n, y / n, z / n)


def quat_mul(a: Quat, b: Quat) -> Quat:
    """The Hamilton product ``a·b``."""
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return (
        w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
        w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
        w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
        w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
    )


def quat_conjugate(q: Quat) -> Quat:
    return (q[0], -q[1], -q[2], -q[3])


def quat_normalized(q: Quat) -> Quat:
    w, x, y, z = q
    n = math.sqrt(w**2 + x**2 + y**2 + z**2)
    if n == 0.0:
        raise ValueError("cannot normalize a zero quaternion")
    return (w / n, x / n, y / n, z / n)


def quat_rotate(q: Quat, v: Vec) -> Vec:
    """Rotate a vector by a unit quaternion: v + w·t + q×t with t = 2·q×v."""
    w, qx, qy, qz = q
    vx, vy, vz = v
    tx = 2.0 * (qy * vz - qz * vy)
    ty = 2.0 * (qz * vx - qx * vz)
    tz = 2.0 * (qx * vy - qy * vx)
    return (
        vx + w * tx + (qy * tz - qz * ty),
        vy + w * ty + (qz * tx - qx * tz),
        vz + w * tz + (qx * ty - qy * tx),
    )


def quat_from_rpy(roll: float, pitch: float, yaw: float) -> Quat:
    """The SDF/URDF rotation Rz(yaw)·Ry(pitch)·Rx(roll)."""
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    return (
        cr * cp * cy + sr * sp * sy,
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
    )


def quat_rpy(q: Quat) -> tuple[float, float, float]:
    """Roll, pitch, yaw such that ``quat_from_rpy(*quat_rpy(q))`` is the rotation ``q``.

    Pitch and yaw come from the rotation matrix; roll is then taken from the rotation that
    remains, so the three stay consistent at and near pitch = ±90° (gimbal lock), where roll
    and yaw are not separately determined.
    """
    w, x, y, z = quat_normalized(q)
    r00 = 1.0 - 2.0 * (y * y + z * z)
    r10 = 2.0 * (x * y + w * z)
    r20 = 2.0 * (x * z - w * y)
    r21 = 2.0 * (y * z + w * x)
    r22 = 1.0 - 2.0 * (x * x + y * y)
    pitch = math.atan2(-r20, math.hypot(r21, r22))
    # at gimbal lock r10 and r00 are rounding noise: put the whole turn into roll instead
    yaw = math.atan2(r10, r00) if math.hypot(r10, r00) > 1e-14 else 0.0
    rest = quat_mul(quat_conjugate(quat_from_rpy(0.0, pitch, yaw)), (w, x, y, z))  # = Rx(roll)
    rw, rx = (-rest[0], -rest[1]) if rest[0] < 0.0 else (rest[0], rest[1])
    roll = 2.0 * math.atan2(rx, rw)
    return roll, pitch, yaw


def quat_matrix(q: Quat) -> tuple[Vec, Vec, Vec]:
    """The rotation matrix, row by row."""
    w, x, y, z = q
    return (
        (1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)),
        (2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)),
        (2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)),
    )


def pose_mul(pa: Vec, qa: Quat, pb: Vec, qb: Quat) -> tuple[Vec, Quat]:
    """The pose (position, rotation) X_a·X_b."""
    return vec_add(pa, quat_rotate(qa, pb)), quat_normalized(quat_mul(qa, qb))


def pose_inverse(p: Vec, q: Quat) -> tuple[Vec, Quat]:
    inv = quat_conjugate(q)
    x, y, z = quat_rotate(inv, p)
    return (-x, -y, -z), inv


def pose_transform(p: Vec, q: Quat, point: Vec) -> Vec:
    """A point of the pose's frame in the parent frame."""
    return vec_add(p, quat_rotate(q, point))


@dataclass(frozen=True, slots=True)
class Vector3:
    """A 3-D vector (metres, or a direction)."""

    x: float = 0.0
    y: float = 0.0
    z: float = 0.0

    @classmethod
    def of(cls, values: Iterable[float]) -> Vector3:
        """Build from any 3-element iterable (list, tuple, numpy array)."""
        x, y, z = values
        return cls(float(x), float(y), float(z))

    def __iter__(self) -> Iterator[float]:
        yield self.x
        yield self.y
        yield self.z

    def __getitem__(self, index: int) -> float:
        return (self.x, self.y, self.z)[index]

    def __len__(self) -> int:
        return 3

    def __add__(self, other: Vector3) -> Vector3:
        return Vector3(self.x + other.x, self.y + other.y, self.z + other.z)

    def __sub__(self, other: Vector3) -> Vector3:
        return Vector3(self.x - other.x, self.y - other.y, self.z - other.z)

    def __neg__(self) -> Vector3:
        return Vector3(-self.x, -self.y, -self.z)

    def __mul__(self, scalar: float) -> Vector3:
        return Vector3(self.x * scalar, self.y * scalar, self.z * scalar)

    __rmul__ = __mul__

    def __truediv__(self, scalar: float) -> Vector3:
        return Vector3(self.x / scalar, self.y / scalar, self.z / scalar)

    def dot(self, other: Vector3) -> float:
        return self.x * other.x + self.y * other.y + self.z * other.z

    def cross(self, other: Vector3) -> Vector3:
        return Vector3(
            self.y * other.z - self.z * other.y,
            self.z * other.x - self.x * other.z,
            self.x * other.y - self.y * other.x,
        )

    def norm(self) -> float:
        return math.sqrt(self.dot(self))

    def normalized(self) -> Vector3:
        return Vector3(*vec_normalized((self.x, self.y, self.z)))

    def to_array(self) -> np.ndarray:
        return np.array([self.x, self.y, self.z])


@dataclass(frozen=True, slots=True)
class Quaternion:
    """A rotation quaternion ``w + xi + yj + zk`` (Hamilton convention, like MuJoCo)."""

    w: float = 1.0
    x: float = 0.0
    y: float = 0.0
    z: float = 0.0

    @classmethod
    def of(cls, wxyz: Iterable[float]) -> Quaternion:
        w, x, y, z = wxyz
        return cls(float(w), float(x), float(y), float(z))

    @classmethod
    def from_rpy(cls, roll: float, pitch: float, yaw: float) -> Quaternion:
        """The SDF/URDF rotation Rz(yaw)·Ry(pitch)·Rx(roll)."""
        return cls(*quat_from_rpy(roll, pitch, yaw))

    @classmethod
    def from_angle_axis(cls, angle: float, axis: Vector3) -> Quaternion:
        a = axis.normalized()
        s = math.sin(angle / 2)
        return cls(math.cos(angle / 2), a.x * s, a.y * s, a.z * s)

    @classmethod
    def from_matrix(cls, matrix: np.ndarray) -> Quaternion:
        """From a 3×3 rotation matrix (Shepperd's method)."""
        m = np.asarray(matrix, dtype=float)
        trace = m[0, 0] + m[1, 1] + m[2, 2]
        if trace > 0:
            s = 2.0 * math.sqrt(trace + 1.0)
            q = (
                0.25 * s,
                (m[2, 1] - m[1, 2]) / s,
                (m[0, 2] - m[2, 0]) / s,
                (m[1, 0] - m[0, 1]) / s,
            )
        elif m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
            s = 2.0 * math.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2])
            q = (
                (m[2, 1] - m[1, 2]) / s,
                0.25 * s,
                (m[0, 1] + m[1, 0]) / s,
                (m[0, 2] + m[2, 0]) / s,
            )
        elif m[1, 1] > m[2, 2]:
            s = 2.0 * math.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2])
            q = (
                (m[0, 2] - m[2, 0]) / s,
                (m[0, 1] + m[1, 0]) / s,
                0.25 * s,
                (m[1, 2] + m[2, 1]) / s,
            )
        else:
            s = 2.0 * math.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1])
            q = (
                (m[1, 0] - m[0, 1]) / s,
                (m[0, 2] + m[2, 0]) / s,
                (m[1, 2] + m[2, 1]) / s,
                0.25 * s,
            )
        return cls(*q).normalized()

    @property
    def real(self) -> float:
        """Revolve's name for the scalar part."""
        return self.w

    @property
    def wxyz(self) -> Quat:
        """(w, x, y, z), for the ``quat_*`` functions."""
        return (self.w, self.x, self.y, self.z)

    def __iter__(self) -> Iterator[float]:
        yield self.w
        yield self.x
        yield self.y
        yield self.z

    def __mul__(self, other: Quaternion) -> Quaternion:
        return Quaternion(*quat_mul(self.wxyz, other.wxyz))

    def conjugate(self) -> Quaternion:
        return Quaternion(self.w, -self.x, -self.y, -self.z)

    def norm(self) -> float:
        return math.sqrt(self.w**2 + self.x**2 + self.y**2 + self.z**2)

    def normalized(self) -> Quaternion:
        return Quaternion(*quat_normalized(self.wxyz))

    def rotate(self, v: Vector3) -> Vector3:
        """Rotate a vector by this (unit) quaternion: v + w·t + q×t with t = 2·q×v."""
        return Vector3(*quat_rotate(self.wxyz, (v.x, v.y, v.z)))

    def get_rpy(self) -> tuple[float, float, float]:
        """Roll, pitch, yaw such that ``from_rpy(*q.get_rpy())`` equals ``q`` (`quat_rpy`)."""
        return quat_rpy(self.wxyz)

    def to_matrix(self) -> np.ndarray:
        return np.array(quat_matrix(self.wxyz))

    def to_array(self) -> np.ndarray:
        return np.array([self.w, self.x, self.y, self.z])

    def is_close(self, other: Quaternion, tol: float = 1e-9) -> bool:
        """True if the rotations differ by at most ``tol`` radians (q and −q are the same).

        The angle comes from the distance d between the unit quaternions, angle = 4·asin(d/2),
        which stays accurate for tiny angles (unlike one based on their dot product).
        """
        a, b = self.normalized(), other.normalized()
        diff = math.sqrt(sum((p - r) ** 2 for p, r in zip(a, b, strict=True)))
        flipped = math.sqrt(sum((p + r) ** 2 for p, r in zip(a, b, strict=True)))
        return 4.0 * math.asin(min(1.0, min(diff, flipped) / 2.0)) <= tol


@dataclass(frozen=True, slots=True)
class Pose:
    """A rigid transform: rotate by `rotation`, then translate by `position`.

    ``a * b`` composes transforms, so ``X_WB = X_WA * X_AB``.
    """

    position: Vector3 = Vector3()
    rotation: Quaternion = Quaternion()

    @classmethod
    def from_xyz_rpy(
        cls,
        x: float = 0.0,
        y: float = 0.0,
        z: float = 0.0,
        roll: float = 0.0,
        pitch: float = 0.0,
        yaw: float = 0.0,
    ) -> Pose:
        return cls(Vector3(x, y, z), Quaternion.from_rpy(roll, pitch, yaw))

    @property
    def rpy(self) -> tuple[float, float, float]:
        return self.rotation.get_rpy()

    def __mul__(self, other: Pose) -> Pose:
        p, q = self.position, other.position
        position, rotation = pose_mul(
            (p.x, p.y, p.z), self.rotation.wxyz, (q.x, q.y, q.z), other.rotation.wxyz
        )
        return Pose(Vector3(*position), Quaternion(*rotation))

    def inverse(self) -> Pose:
        p = self.position
        position, rotation = pose_inverse((p.x, p.y, p.z), self.rotation.wxyz)
        return Pose(Vector3(*position), Quaternion(*rotation))

    def transform(self, point: Vector3) -> Vector3:
        """Map a point from this pose's frame into the parent frame."""
        p = self.position
        return Vector3(
            *pose_transform((p.x, p.y, p.z), self.rotation.wxyz, (point.x, point.y, point.z))
        )

    def is_close(self, other: Pose, tol: float = 1e-9) -> bool:
        return (self.position - other.position).norm() <= tol and self.rotation.is_close(
            other.rotation, tol
        )
