"""The body analyzer: self-intersections and bounding boxes at rest."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from pyrevolve.revolve_bot import RevolveBot
from pyrevolve.revolve_bot.analyzer import analyze, penetration

EXAMPLES = Path(__file__).resolve().parents[2] / "experiments" / "examples" / "yaml"


def example(name: str) -> RevolveBot:
    robot = RevolveBot()
    robot.load_file(EXAMPLES / name)
    return robot


def robot_from(body: dict) -> RevolveBot:
    robot = RevolveBot()
    robot.load_yaml(yaml.safe_dump({"id": "hand", "body": body}))
    return robot


def brick(module_id: str, children: dict | None = None) -> dict:
    out: dict = {"id": module_id, "type": "FixedBrick"}
    if children:
        out["children"] = children
    return out


def chain(slots: list[int]) -> dict:
    """A core with a chain of bricks: the first on the core's slot 1, each next one on the
    given slot of the one before."""
    node = brick(f"b{len(slots)}")
    for i in range(len(slots) - 1, -1, -1):
        node = brick(f"b{i}", {slots[i]: node})
    return {"id": "C", "type": "Core", "children": {1: node}}


HINGE = 0.011 + 0.0009 + 0.01225 + 0.014625  # frame back slot → frame front → servo front
BRICK = 0.019  # slot to centre


def test_spider_is_clean_and_its_bbox_is_the_leg_length() -> None:
    result = analyze(example("spider.yaml"))
    assert result.intersections == 0
    assert not result.has_intersections
    # along a leg from the core centre: the core's slot at 0.0445, a hinge (0.038775), the
    # first brick's centre, its front slot, a second hinge, the end brick and its outer face
    first_brick = 0.0445 + HINGE + BRICK
    assert first_brick == pytest.approx(0.102275)
    second_brick = first_brick + BRICK + HINGE + BRICK
    assert second_brick == pytest.approx(0.17905)
    reach = second_brick + 0.041 / 2
    # the legs lie along ±x and ±y; the core's 45 mm is the tallest part
    bbox = result.bounding_box
    assert tuple(bbox.min) == pytest.approx((-reach, -reach, -0.0225))
    assert tuple(bbox.max) == pytest.approx((reach, reach, 0.0225))
    assert tuple(bbox.size) == pytest.approx((0.3991, 0.3991, 0.045))
    assert tuple(bbox.center) == pytest.approx((0, 0, 0))


def test_single_link_bbox() -> None:
    # one leg on the core's back (slot 0 is -y in the model frame)
    bbox = analyze(example("Single_link.yaml")).bounding_box
    assert tuple(bbox.min) == pytest.approx((-0.0445, -(0.0445 + HINGE + BRICK + 0.0205), -0.0225))
    assert tuple(bbox.max) == pytest.approx((0.0445, 0.0445, 0.0225))


@pytest.mark.parametrize("name", sorted(p.name for p in EXAMPLES.glob("*.yaml")))
def test_example_robots_do_not_intersect(name: str) -> None:
    assert analyze(example(name)).intersections == 0


def test_bricks_meeting_on_adjacent_faces_only_touch() -> None:
    # bricks on three faces of one brick, and an L around a corner: their 41 mm boxes overlap
    # by a 3 mm strip, which is the slot design (19 mm slots), not an intersection
    body = {
        "id": "C",
        "type": "Core",
        "children": {
            1: brick("b", {1: brick("f"), 2: brick("l", {1: brick("l2")}), 3: brick("r")}),
            2: brick("e", {2: brick("e2")}),
        },
    }
    assert analyze(robot_from(body)).intersections == 0
    # turning e2 the other way puts it at (0.0635, 0.038), into l (0.038, 0.0635) and l2
    body["children"][2] = brick("e", {3: brick("e2")})
    result = analyze(robot_from(body))
    assert result.pairs == (
        ("component_NE_FixedBrick__box", "component_EW_FixedBrick__box"),
        ("component_NEN_FixedBrick__box", "component_EW_FixedBrick__box"),
    )


def test_chain_folding_back_onto_the_core() -> None:
    # front, then left, left: the third brick lands at (-0.038, 0.0255), inside the core
    result = analyze(robot_from(chain([3, 3])))
    assert result.has_intersections
    assert result.pairs == (("component__CoreComponent__box", "component_NWW_FixedBrick__box"),)
    # turning left four times: the third and the fourth brick are both in the core
    result = analyze(robot_from(chain([3, 3, 3])))
    assert result.intersections == 2
    # a loop that misses the core but comes back onto its own first bricks
    result = analyze(robot_from(chain([1, 3, 3, 3, 3])))
    assert result.intersections == 2
    assert {a for a, _ in result.pairs} == {
        "component_N_FixedBrick__box",
        "component_NN_FixedBrick__box",
    }


def test_hinge_limb_folding_into_a_neighbour() -> None:
    # a limb on the core's front that turns right twice comes back down beside the core,
    # into the limb on the core's right
    limb = brick("a", {2: brick("b", {2: brick("c", {1: brick("d")})})})
    body = {
        "id": "C",
        "type": "Core",
        "children": {
            1: {"id": "h", "type": "ActiveHinge", "children": {1: limb}},
            2: {"id": "h2", "type": "ActiveHinge", "children": {1: brick("e")}},
        },
    }
    # the last brick ends at (0.038, 0.026275): into the core and the right hinge's frame
    result = analyze(robot_from(body))
    assert result.pairs == (
        ("component__CoreComponent__box", "component_NNEEN_FixedBrick__box"),
        ("component_E_ActiveHinge__frame", "component_NNEEN_FixedBrick__box"),
    )


def box(centre: tuple[float, float, float], half: float, yaw: float = 0.0) -> tuple:
    c, s = math.cos(yaw), math.sin(yaw)
    rotation = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    return np.array(centre), rotation, np.full(3, half)


def test_penetration_of_oriented_boxes() -> None:
    assert penetration(box((0, 0, 0), 0.5), box((0.9, 0, 0), 0.5)) == pytest.approx(0.1)
    assert penetration(box((0, 0, 0), 0.5), box((1.0, 0, 0), 0.5)) == pytest.approx(0.0)
    # a cube turned 45°: it reaches √2/2 along x, so 0.1 into its neighbour
    x = 0.5 + math.sqrt(0.5) - 0.1
    assert penetration(box((0, 0, 0), 0.5), box((x, 0, 0), 0.5, math.pi / 4)) == pytest.approx(0.1)
    # at the corner: the two boxes overlap along x and y, but the turned box's own axis
    # separates them
    assert penetration(box((0, 0, 0), 0.5), box((1.2, 1.2, 0), 0.5, math.pi / 4)) < 0


def test_the_separating_axis_test_of_many_pairs_at_once_is_each_pairs_own() -> None:
    from pyrevolve.revolve_bot.analyzer import _least_overlaps
    from pyrevolve.SDF.math import Quaternion

    rng = np.random.default_rng(3)
    n = 200
    turns = rng.integers(0, 4, (n, 3)) * (math.pi / 2)  # half of them axis-aligned: parallel
    rotations = [  # edges, which add no axis
        Quaternion.from_rpy(*turn).to_matrix()
        if k % 2
        else Quaternion(*rng.normal(size=4)).normalized().to_matrix()
        for k, turn in enumerate(turns)
    ]
    ra, rb = np.array(rotations), np.array(rotations[::-1])
    ca, cb = rng.normal(0, 0.02, (n, 3)), rng.normal(0, 0.02, (n, 3))
    ha, hb = rng.uniform(0.005, 0.02, (n, 3)), rng.uniform(0.005, 0.02, (n, 3))
    together = _least_overlaps(ca, ra, ha, cb, rb, hb)
    alone = [penetration((ca[k], ra[k], ha[k]), (cb[k], rb[k], hb[k])) for k in range(n)]
    for k in range(n):
        if alone[k] != -1.0:  # (apart bounding spheres: penetration stops early)
            assert together[k] == alone[k]
    assert 20 < sum(v > 0 for v in alone) < n - 20
