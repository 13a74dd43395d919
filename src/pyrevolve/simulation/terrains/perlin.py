"""Perlin "improved" noise as the ``noise`` package (1.2.x, ``noise.pnoise2``) computes it, in
numpy: the same float32 arithmetic in the same order, so its values equal that package's C code
(compiled without fused multiply-add, as on x86-64) bit for bit.

Revolve2's terrains call ``pnoise2`` with ``base=0``, so they are never seeded. Here the
permutation table is the seed: seed 0 is Ken Perlin's table, which ``noise`` uses, so seed 0
gives Revolve2's terrains exactly; any other seed shuffles the 256 entries with numpy's PCG64
(``numpy.random.default_rng(seed).permutation(256)``).
"""

from __future__ import annotations

import functools

import numpy as np

__all__ = ["PERLIN_PERMUTATION", "permutation", "pnoise2"]

# Ken Perlin's reference permutation, as in ``noise``'s _noise.h (which stores it twice)
# fmt: off
PERLIN_PERMUTATION = (
    151, 160, 137, 91, 90, 15, 131, 13, 201, 95, 96, 53, 194, 233, 7, 225, 140, 36, 103, 30, 69,
    142, 8, 99, 37, 240, 21, 10, 23, 190, 6, 148, 247, 120, 234, 75, 0, 26, 197, 62, 94, 252, 219,
    203, 117, 35, 11, 32, 57, 177, 33, 88, 237, 149, 56, 87, 174, 20, 125, 136, 171, 168, 68, 175,
    74, 165, 71, 134, 139, 48, 27, 166, 77, 146, 158, 231, 83, 111, 229, 122, 60, 211, 133, 230,
    220, 105, 92, 41, 55, 46, 245, 40, 244, 102, 143, 54, 65, 25, 63, 161, 1, 216, 80, 73, 209, 76,
    132, 187, 208, 89, 18, 169, 200, 196, 135, 130, 116, 188, 159, 86, 164, 100, 109, 198, 173, 186,
    3, 64, 52, 217, 226, 250, 124, 123, 5, 202, 38, 147, 118, 126, 255, 82, 85, 212, 207, 206, 59,
    227, 47, 16, 58, 17, 182, 189, 28, 42, 223, 183, 170, 213, 119, 248, 152, 2, 44, 154, 163, 70,
    221, 153, 101, 155, 167, 43, 172, 9, 129, 22, 39, 253, 19, 98, 108, 110, 79, 113, 224, 232, 178,
    185, 112, 104, 218, 246, 97, 228, 251, 34, 242, 193, 238, 210, 144, 12, 191, 179, 162, 241, 81,
    51, 145, 235, 249, 14, 239, 107, 49, 192, 214, 31, 181, 199, 106, 157, 184, 84, 204, 176, 115,
    121, 50, 45, 127, 4, 150, 254, 138, 236, 205, 93, 222, 114, 67, 29, 24, 72, 243, 141, 128, 195,
    78, 66, 215, 61, 156, 180,
)
# fmt: on

# the gradients of _noise.h's GRAD3 (x and y components; pnoise2 uses only those)
_GRAD_X = np.array([1, -1, 1, -1, 1, -1, 1, -1, 0, 0, 0, 0, 1, -1, 0, 0], dtype=np.float32)
_GRAD_Y = np.array([1, 1, -1, -1, 0, 0, 0, 0, 1, -1, 1, -1, 0, 0, -1, 1], dtype=np.float32)
_F32 = np.float32


@functools.lru_cache(maxsize=64)
def permutation(seed: int) -> np.ndarray:
    """The doubled (512-entry) permutation table for ``seed``: Perlin's for seed 0."""
    if seed == 0:
        table = np.array(PERLIN_PERMUTATION, dtype=np.int64)
    else:
        table = np.random.default_rng(seed).permutation(256).astype(np.int64)
    doubled = np.concatenate([table, table])
    doubled.setflags(write=False)
    return doubled


def _fade(t: np.ndarray) -> np.ndarray:
    return t * t * t * (t * (t * _F32(6) - _F32(15)) + _F32(10))


def _lerp(t: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return a + t * (b - a)


def _grad(perm: np.ndarray, hash_: np.ndarray, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    h = perm[hash_] & 15
    return x * _GRAD_X[h] + y * _GRAD_Y[h]


def _noise2(
    x: np.ndarray, y: np.ndarray, repeatx: np.float32, repeaty: np.float32, perm: np.ndarray
) -> np.ndarray:
    i = np.floor(np.fmod(x, repeatx)).astype(np.int64)
    j = np.floor(np.fmod(y, repeaty)).astype(np.int64)
    ii = np.fmod((i + 1).astype(np.float32), repeatx).astype(np.int64)  # C's int(): truncation
    jj = np.fmod((j + 1).astype(np.float32), repeaty).astype(np.int64)
    i, j, ii, jj = i & 255, j & 255, ii & 255, jj & 255
    x = x - np.floor(x)
    y = y - np.floor(y)
    fx, fy = _fade(x), _fade(y)
    a, b = perm[i], perm[ii]
    aa, ab, ba, bb = perm[a + j], perm[a + jj], perm[b + j], perm[b + jj]
    one = _F32(1)
    return _lerp(
        fy,
        _lerp(fx, _grad(perm, aa, x, y), _grad(perm, ba, x - one, y)),
        _lerp(fx, _grad(perm, ab, x, y - one), _grad(perm, bb, x - one, y - one)),
    )


def pnoise2(
    x: np.ndarray,
    y: np.ndarray,
    octaves: int = 1,
    persistence: float = 0.5,
    lacunarity: float = 2.0,
    repeatx: float = 1024.0,
    repeaty: float = 1024.0,
    seed: int = 0,
) -> np.ndarray:
    """``noise.pnoise2`` over arrays (float64 in, rounded to float32 as the C function's
    arguments are; float64 out, as it returns them), with the table of ``seed``."""
    if octaves < 1:
        raise ValueError(f"octaves must be at least 1, got {octaves}")
    perm = permutation(seed)
    x32 = np.asarray(x, dtype=np.float64).astype(np.float32)
    y32 = np.asarray(y, dtype=np.float64).astype(np.float32)
    rx, ry = _F32(repeatx), _F32(repeaty)
    if octaves == 1:
        return _noise2(x32, y32, rx, ry, perm).astype(np.float64)
    freq, amp, peak = _F32(1), _F32(1), _F32(0)
    pers, lac = _F32(persistence), _F32(lacunarity)
    total = np.zeros(np.broadcast(x32, y32).shape, dtype=np.float32)
    for _ in range(octaves):
        total += _noise2(x32 * freq, y32 * freq, rx * freq, ry * freq, perm) * amp
        peak += amp
        freq *= lac
        amp *= pers
    return (total / peak).astype(np.float64)
