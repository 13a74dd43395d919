"""The MAP-Elites archive keeps the fittest individual of each cell (ties: the lower id), its
QD-score is the elites' summed fitness and its coverage the share of cells filled; the emitter
varies elites by the genotype's own operators and rewards curious parents."""

from __future__ import annotations

import random
from dataclasses import dataclass
from typing import Any

import pytest

from pyrevolve.experiment.storage import StoredIndividual
from pyrevolve.quality_diversity.archive import EliteArchive
from pyrevolve.quality_diversity.emitter import ArchiveEmitter
from pyrevolve.quality_diversity.settings import parse_archive


def row(i: int, fitness: float | None, parents: tuple[int, ...] = (), **measures: float) -> Any:
    return StoredIndividual(i, 0, "", "", parents, fitness, "ok", "", {}, measures, 0.0)


def grid(**settings: Any) -> EliteArchive:
    return EliteArchive(
        parse_archive({"measures": ["limbs", "joints"], "bins": [4, 2], **settings}), 0
    )


def test_each_cell_keeps_its_fittest_and_equal_fitness_keeps_the_lower_id() -> None:
    archive = grid()
    entered = archive.add([
        row(3, 0.5, limbs=0.1, joints=0.1),
        row(1, 0.2, limbs=0.2, joints=0.2),  # the same cell (0, 0): less fit
        row(2, 0.5, limbs=0.9, joints=0.9),  # cell (3, 1)
        row(4, 0.5, limbs=0.95, joints=0.6),  # cell (3, 1) again, as fit: id 2 stays
        row(5, None, limbs=0.5, joints=0.5),  # no fitness: never placed
    ])  # fmt: skip
    assert [e.id for e in entered] == [2, 3]
    assert archive.stats().elites == 2
    assert archive.stats().qd_score == pytest.approx(1.0)
    assert archive.stats().coverage == 2 / 8
    assert archive.stats().best == 0.5
    later = archive.add([row(6, 0.7, limbs=0.0, joints=0.0), row(7, 0.1, limbs=0.6, joints=0.0)])
    assert [e.id for e in later] == [6, 7]  # replaces 3; fills cell (2, 0)
    assert [e.id for e in archive.elites()] == [2, 6, 7]
    assert archive.stats().qd_score == pytest.approx(0.5 + 0.7 + 0.1)


def test_descriptors_beyond_the_ranges_fall_into_the_edge_cells() -> None:
    archive = EliteArchive(
        parse_archive({"measures": ["hinge_count"], "bins": [5], "ranges": [[0, 5]]}), 0
    )
    archive.add([row(1, 1.0, hinge_count=12), row(2, 1.0, hinge_count=0)])
    cells = {e.id: e.cell for e in archive.elites()}
    assert cells == {1: 4, 2: 0}


def test_the_qd_score_is_taken_above_the_offset() -> None:
    archive = grid(qd_score_offset=-1.0)
    archive.add([row(1, 0.5, limbs=0.1, joints=0.1), row(2, -0.5, limbs=0.9, joints=0.9)])
    assert archive.stats().qd_score == pytest.approx(1.5 + 0.5)


def test_a_three_measure_grid_is_shown_over_its_first_two_by_the_best_elite() -> None:
    archive = EliteArchive(
        parse_archive({"measures": ["limbs", "joints", "symmetry"], "bins": [2, 2, 2]}), 0
    )
    archive.add([
        row(1, 0.3, limbs=0.1, joints=0.1, symmetry=0.1),
        row(2, 0.9, limbs=0.1, joints=0.1, symmetry=0.9),  # same shown cell, fitter
        row(3, 0.4, limbs=0.9, joints=0.1, symmetry=0.9),
    ])  # fmt: skip
    projection = archive.projection()
    assert archive.stats().elites == 3 and not projection.exact
    assert projection.cells == ((0, 0, 2, 0.9), (1, 0, 3, 0.4))


def test_a_cvt_archive_is_the_same_for_the_same_seed_and_stored_centroids() -> None:
    settings = parse_archive(
        {"measures": ["limbs", "joints", "symmetry", "coverage"], "cells": 6, "samples": 600}
    )
    first, again = EliteArchive(settings, 5), EliteArchive(settings, 5)
    assert (first.centroids == again.centroids).all()
    restored = EliteArchive(settings, 99, first.centroids.tolist())
    rows = [
        row(i, i / 10, limbs=i / 9, joints=1 - i / 9, symmetry=0.5, coverage=0.2) for i in range(9)
    ]
    assert first.add(rows) == restored.add(rows)


@dataclass
class _Conf:
    selection: Any = None
    parent_selection: Any = None


class _Population:
    """What the emitter uses of a Population: ids, the conf, and how a child is made."""

    def __init__(self) -> None:
        self.conf = _Conf()
        self.next_robot_id = 10
        self.parents: list[list[int]] = []

    def _take_id(self) -> int:
        self.next_robot_id += 1
        return self.next_robot_id - 1

    def _offspring(self, pool: list[Any], child_id: int) -> Any:
        chosen = self.conf.parent_selection(pool, random.Random(child_id))
        self.parents.append([p.id for p in chosen])
        return child_id


def test_curiosity_rewards_parents_whose_children_entered() -> None:
    archive = grid(selection="curiosity")
    archive.add([row(1, 0.5, limbs=0.1, joints=0.1), row(2, 0.5, limbs=0.9, joints=0.9)])
    emitter = ArchiveEmitter(archive, "curiosity", load=lambda i: row(i, 0.5))
    children = [
        row(5, 0.9, (1, 2), limbs=0.1, joints=0.1),
        row(6, 0.1, (2, 2), limbs=0.9, joints=0.9),
    ]
    emitter.tell(children, archive.add(children))  # 5 entered (beats 1), 6 did not
    assert emitter.curiosity == {1: 1.0, 2: 1.0 - 0.5}
    population = _Population()
    assert emitter.ask(population, 3) == [10, 11, 12]
    assert all(len(set(p)) == 2 for p in population.parents)  # two distinct elites each
    assert {i for p in population.parents for i in p} <= {2, 5}  # the elites now
