"""pyrevolve.numerics: numpy's products and solves, without BLAS, in a fixed order.

That the results do not depend on the BLAS kernel is shown end to end, by running
experiments under several kernels, in tests/reliability/test_blas_independence.py; here the
functions compute what numpy's BLAS-backed ones compute, up to rounding."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pyrevolve.numerics import OwnGlobalRandom, dot, matmul, matvec, power, solve, weighted_sum

RNG = np.random.default_rng(12)


@pytest.mark.parametrize("n", [1, 3, 8, 33])
def test_products_are_numpys_up_to_rounding(n: int) -> None:
    a, b = RNG.normal(size=(n, n + 2)), RNG.normal(size=(n + 2, 4))
    v, w = RNG.normal(size=n + 2), RNG.normal(size=n)
    np.testing.assert_allclose(matmul(a, b), a @ b, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(matvec(a, v), a @ v, rtol=1e-12, atol=1e-12)
    assert dot(v, v) == pytest.approx(float(v @ v), rel=1e-13)
    np.testing.assert_allclose(weighted_sum(w, a), w @ a, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(weighted_sum(w, a[:, 0]), w @ a[:, 0], rtol=1e-12, atol=1e-12)


def test_batches_are_their_members_bit_for_bit() -> None:
    """A stack of matrices times a stack of vectors is each product alone, to the bit (the
    batched CMA-ES evaluation relies on it equalling the one-at-a-time one)."""
    steps, states = RNG.normal(size=(5, 6, 6)), RNG.normal(size=(5, 6))
    batched = matvec(steps, states)
    for k in range(5):
        assert batched[k].tobytes() == matvec(steps[k], states[k]).tobytes()
    stacked = matmul(steps, steps)
    assert stacked[2].tobytes() == matmul(steps[2], steps[2]).tobytes()


def test_each_product_is_rounded_alone_then_summed_in_order() -> None:
    # numpy sums fewer than 8 terms left to right: each 1e-16 added to 1 is lost, where a
    # kernel that keeps partial sums in separate SIMD lanes adds them up first (1 + 2e-16)
    m = np.array([[1.0, 1e-16, 1e-16, 1e-16]])
    assert matvec(m, np.ones(4))[0] == 1.0
    assert matvec(m[:, ::-1], np.ones(4))[0] == 1.0000000000000002


@pytest.mark.parametrize("n", [1, 2, 5, 12])
def test_solve_is_numpys_up_to_rounding(n: int) -> None:
    a = RNG.normal(size=(n, n)) + n * np.eye(n)
    b = RNG.normal(size=(n, 3))
    np.testing.assert_allclose(solve(a, b), np.linalg.solve(a, b), rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(solve(a, b[:, 0]), np.linalg.solve(a, b[:, 0]), rtol=1e-10)
    assert solve(a, b[:, 0]).shape == (n,)


def test_solve_pivots_and_refuses_singular_or_mismatched_systems() -> None:
    np.testing.assert_allclose(solve([[0.0, 1.0], [1.0, 0.0]], [2.0, 3.0]), [3.0, 2.0])
    with pytest.raises(np.linalg.LinAlgError, match="singular"):
        solve([[1.0, 2.0], [2.0, 4.0]], [1.0, 1.0])
    with pytest.raises(ValueError, match="square matrix"):
        solve(np.ones((2, 3)), [1.0, 1.0])


def test_power_is_the_c_librarys_pow() -> None:
    exponents = RNG.uniform(-30, 30, size=(4, 7))
    values = power(2.718, exponents)
    assert values.shape == (4, 7)
    assert all(values[i, j] == math.pow(2.718, exponents[i, j]) for i in range(4) for j in range(7))
    np.testing.assert_allclose(values, 2.718**exponents, rtol=1e-15)


def test_each_own_global_random_draws_as_if_it_were_alone() -> None:
    def alone(seed: int) -> list[float]:
        np.random.seed(seed)
        return [*np.random.random(2), np.random.standard_normal(), *np.random.random(2)]

    expected = {1: alone(1), 2: alone(2)}
    np.random.seed(99)
    outside = np.random.random(3)
    np.random.seed(99)
    a, b = OwnGlobalRandom(), OwnGlobalRandom()
    drawn: dict[int, list[float]] = {1: [], 2: []}
    with a.turn():
        np.random.seed(1)  # as cma's constructor seeds it
    with b.turn():
        np.random.seed(2)
    for part in ("uniform", "normal", "uniform"):  # interleaved, as two learners on threads
        for seed, own in ((1, a), (2, b)):
            with own.turn():
                if part == "normal":
                    drawn[seed].append(np.random.standard_normal())
                else:
                    drawn[seed].extend(np.random.random(2))
    assert drawn == expected
    assert np.array_equal(np.random.random(3), outside)  # the turns left the global state be
