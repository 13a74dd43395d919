"""Named random streams: stable across processes and hash seeds, distinct per key."""

from __future__ import annotations

import random

import pytest

from pyrevolve.genotype.random_streams import (
    accepts_keyword,
    call_with_rng,
    current_rng,
    numpy_rng_for,
    resolve_rng,
    rng_for,
    seed_for,
    using_rng,
)


def test_same_keys_give_the_same_numbers_and_known_values() -> None:
    assert rng_for(0, "genotype", 1).random() == rng_for(0, "genotype", 1).random()
    # golden values: a change here changes every experiment ever run with this code
    assert rng_for(0, "genotype", 1).random() == 0.13789101172757745
    assert rng_for(42, "mutation", 7).random() == 0.688403513159836


def test_different_keys_seeds_and_key_types_differ() -> None:
    values = {
        rng_for(0, "genotype", 1).random(),
        rng_for(0, "genotype", 2).random(),
        rng_for(1, "genotype", 1).random(),
        rng_for(0, "mutation", 1).random(),
        rng_for(0, "genotype", "1").random(),
        rng_for(0, ("genotype", 1)).random(),
    }
    assert len(values) == 6
    assert seed_for(0, 1.5) != seed_for(0, 1)
    assert seed_for(0, True) != seed_for(0, 1)


def test_objects_are_not_keys() -> None:
    with pytest.raises(TypeError, match="random-stream key"):
        rng_for(0, object())


def test_numpy_streams_are_reproducible() -> None:
    a = numpy_rng_for(3, "weights", 9).random(4)
    b = numpy_rng_for(3, "weights", 9).random(4)
    assert (a == b).all()
    assert not (a == numpy_rng_for(3, "weights", 10).random(4)).all()


def test_ambient_stream_and_call_with_rng() -> None:
    rng = random.Random(5)
    assert current_rng() is None

    def takes_rng(x: int, rng: random.Random | None = None) -> random.Random | None:
        return rng

    def no_rng(x: int) -> random.Random | None:
        return current_rng()

    assert call_with_rng(takes_rng, 1, rng=rng) is rng
    assert call_with_rng(no_rng, 1, rng=rng) is rng
    assert call_with_rng(lambda x, **kw: kw["rng"], 1, rng=rng) is rng
    assert current_rng() is None
    with using_rng(rng):
        assert resolve_rng(None, 0, "x") is rng
    explicit = random.Random(1)
    assert resolve_rng(explicit) is explicit
    assert resolve_rng(None, 0, "x").random() == rng_for(0, "x").random()
    assert accepts_keyword(takes_rng, "rng") and not accepts_keyword(no_rng, "rng")
