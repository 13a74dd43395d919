"""Linear algebra whose results do not depend on the BLAS library, its kernel or its threads.

numpy sends ``@``, ``np.dot``, ``np.matmul`` and ``np.linalg`` to OpenBLAS, which picks a
kernel for the processor at start (or the one ``OPENBLAS_CORETYPE`` names) and may split work
across threads. Kernels sum products in different orders, with or without fused multiply-add,
so the same product can differ in its last bits between two machines, or on one machine
between two settings of ``OPENBLAS_CORETYPE``. On the evaluation path (the CPG's integration,
the body's inertia and bounding box, the NN brain) such a bit changes a whole simulation, and
so an experiment's stored results.

These functions compute the same products with numpy's element-wise multiply and its own
``sum`` reduction instead: every product is rounded on its own and the sums are taken in an
order fixed by the array's shape (numpy's pairwise summation), the same on every processor
and under any BLAS setting. For the small matrices of a robot (at most a few dozen rows) they
cost a few microseconds, next to the milliseconds of a physics step batch.

`float_bits` and `Remembered` keep the results of such exact computations for inputs that
repeat (a population's links), keyed by the inputs' bits so that a remembered result is the
very one the computation would give.
"""

from __future__ import annotations

import contextlib
import math
import struct
import threading
from collections.abc import Callable, Hashable, Iterable, Iterator
from typing import Generic, TypeVar

import numpy as np
from numpy.typing import ArrayLike, NDArray

_T = TypeVar("_T")


def float_bits(values: Iterable[float]) -> bytes:
    """The floats' bit patterns, as a key for remembering results: unlike the floats
    themselves it keeps 0.0 and −0.0 apart (they compare equal, but the sign of a zero can
    carry on into a result)."""
    flat = tuple(values)
    return struct.pack(f"{len(flat)}d", *flat)


class Remembered(Generic[_T]):
    """Results of a pure function by key (e.g. `float_bits` of its arguments), at most
    ``size`` of them (all are forgotten when full: the callers' keys repeat within a run)."""

    def __init__(self, size: int = 4096):
        self._values: dict[Hashable, _T] = {}
        self._size = size

    def clear(self) -> None:
        """Forget every result (a benchmark's worst case: nothing seen before)."""
        self._values.clear()

    def get(self, key: Hashable, compute: Callable[[], _T]) -> _T:
        value = self._values.get(key)
        if value is None:
            if len(self._values) >= self._size:
                self._values.clear()
            value = self._values[key] = compute()
        return value


def matvec(matrix: ArrayLike, vector: ArrayLike) -> NDArray[np.float64]:
    """``matrix @ vector`` over the last axis, for a matrix (…, m, n) and vectors (…, n)."""
    m = np.asarray(matrix, dtype=np.float64)
    v = np.asarray(vector, dtype=np.float64)
    return np.multiply(m, v[..., None, :]).sum(axis=-1)


def matmul(a: ArrayLike, b: ArrayLike) -> NDArray[np.float64]:
    """``a @ b`` for matrices (…, m, k) and (…, k, n)."""
    left = np.asarray(a, dtype=np.float64)
    right = np.swapaxes(np.asarray(b, dtype=np.float64), -1, -2)  # (…, n, k): rows to sum
    return np.multiply(left[..., :, None, :], right[..., None, :, :]).sum(axis=-1)


def dot(a: ArrayLike, b: ArrayLike) -> float:
    """The inner product of two vectors."""
    return float(np.multiply(np.asarray(a, dtype=np.float64), b).sum())


def weighted_sum(weights: ArrayLike, rows: ArrayLike) -> NDArray[np.float64]:
    """``weights @ rows``: Σᵢ wᵢ·rowsᵢ, for weights (n,) and rows (n, …)."""
    w = np.asarray(weights, dtype=np.float64)
    r = np.asarray(rows, dtype=np.float64)
    return np.multiply(w.reshape(w.shape + (1,) * (r.ndim - 1)), r).sum(axis=0)


def power(base: float, exponents: ArrayLike) -> NDArray[np.float64]:
    """``base ** exponents`` element-wise, by the C library's ``pow`` (as MuJoCo's own code).

    numpy computes ``**``, ``exp`` and ``log`` with SIMD code of its own where the processor
    has AVX-512, and with the C library's functions where it has not, and the two differ in
    the last bit for some arguments: the same wheel gives other results on an AVX-512 machine
    than on an AVX2 one. ``math.pow`` is the same on both.
    """
    values = np.asarray(exponents, dtype=np.float64)
    flat = [math.pow(base, x) for x in values.ravel().tolist()]
    return np.array(flat, dtype=np.float64).reshape(values.shape)


def solve(matrix: ArrayLike, rhs: ArrayLike) -> NDArray[np.float64]:
    """``np.linalg.solve(matrix, rhs)`` for a small square system (rhs (n,) or (n, k)), by
    Gaussian elimination with partial pivoting in a fixed order (LAPACK's blocked LU calls
    BLAS, whose kernels round differently)."""
    a = np.array(matrix, dtype=np.float64)
    b = np.array(rhs, dtype=np.float64)
    n = a.shape[0]
    if a.shape != (n, n) or b.shape[0] != n:
        raise ValueError(f"solve needs a square matrix and {n} right-hand rows, got {b.shape}")
    vector = b.ndim == 1
    if vector:
        b = b[:, None]
    for col in range(n):
        pivot = col + int(np.argmax(np.abs(a[col:, col])))
        if a[pivot, col] == 0.0:
            raise np.linalg.LinAlgError("singular matrix")
        if pivot != col:
            a[[col, pivot]] = a[[pivot, col]]
            b[[col, pivot]] = b[[pivot, col]]
        factors = a[col + 1 :, col] / a[col, col]
        a[col + 1 :, col:] -= factors[:, None] * a[col, col:]
        b[col + 1 :] -= factors[:, None] * b[col]
    x = np.empty_like(b)
    for row in range(n - 1, -1, -1):
        x[row] = (b[row] - np.multiply(a[row, row + 1 :, None], x[row + 1 :]).sum(axis=0)) / a[
            row, row
        ]
    return x[:, 0] if vector else x


_ONE_THREAD = threading.RLock()


@contextlib.contextmanager
def one_blas_thread() -> Iterator[None]:
    """Run the block with BLAS on one thread, for the learners' numerics (CMA-ES, the GP).

    They need BLAS and LAPACK (eigendecompositions, Cholesky factors), whose results then
    depend on the kernel (see the module text) but, on one thread, not on how many cores the
    machine has: a threaded sum splits its terms by thread count. BLAS's thread count is
    global to the process, so blocks on several threads take turns.
    """
    from threadpoolctl import threadpool_limits

    with _ONE_THREAD, threadpool_limits(limits=1, user_api="blas"):
        yield


_GLOBAL_RANDOM = threading.RLock()


class OwnGlobalRandom:
    """A private state of numpy's global random generator, for a library that draws from it
    (CMA-ES: ``cma`` seeds ``np.random`` and samples from it).

    Within `turn` the global generator holds this object's state: it starts as the state the
    block leaves (e.g. a seeding), and each later turn goes on from where the last one
    stopped. Outside, the global state is what it was before the turn. Turns on several
    threads take turns, so learners running at once on threads each draw the numbers they
    draw alone in a process.
    """

    def __init__(self) -> None:
        self.state: dict | None = None

    @contextlib.contextmanager
    def turn(self) -> Iterator[None]:
        with _GLOBAL_RANDOM:
            outside = np.random.get_state(legacy=False)
            if self.state is not None:
                np.random.set_state(self.state)
            try:
                yield
            finally:
                self.state = np.random.get_state(legacy=False)
                np.random.set_state(outside)
