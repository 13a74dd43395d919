"""The lean compile path for flat models gives the general compiler's model, array for array."""

from __future__ import annotations

import json
import warnings
from dataclasses import replace
from pathlib import Path
from typing import Any

import mujoco
import numpy as np
import pytest

from pyrevolve.revolve_bot import RevolveBot
from pyrevolve.revolve_bot.yaml_format import body_to_yaml
from pyrevolve.SDF import elements as E
from pyrevolve.SDF.math import Pose, Vector3
from pyrevolve.simulation.compiler import add_model, assign_friction_priorities, new_spec
from pyrevolve.simulation.flat_compiler import add_flat_model, flat_plan

ROOT = Path(__file__).resolve().parents[2]
CORPORA = (
    ROOT / "experiments" / "examples" / "yaml",  # the robots of /work/shared/robots/revolve
    ROOT / "tests" / "data" / "revolve_yamls",
    ROOT / "robots",
)


def distinct_bodies() -> list[RevolveBot]:
    """One robot of every distinct body in Revolve's and Revolve2's robot files."""
    bodies: dict[str, RevolveBot] = {}
    for corpus in CORPORA:
        for path in sorted(corpus.rglob("*.yaml")):
            robot = RevolveBot()
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                robot.load_file(path)
            bodies.setdefault(json.dumps(body_to_yaml(robot.body), sort_keys=True), robot)
    return list(bodies.values())


def flattened(value: Any, prefix: str, out: dict[str, Any]) -> dict[str, Any]:
    """Every array (its bytes, dtype and shape) and number of a MuJoCo struct, by name."""
    for name in dir(value):
        if name.startswith("_"):
            continue
        item = getattr(value, name)
        key = f"{prefix}{name}"
        if isinstance(item, np.ndarray):
            out[key] = (item.dtype.str, item.shape, item.tobytes())
        elif isinstance(item, float):
            out[key] = item.hex()
        elif isinstance(item, int | str | bytes):
            out[key] = item
        elif type(item).__module__.startswith("mujoco") and not callable(item):
            flattened(item, f"{key}.", out)
    return out


def assert_same_model(got: mujoco.MjModel, expected: mujoco.MjModel) -> None:
    a, b = flattened(got, "", {}), flattened(expected, "", {})
    assert a.keys() == b.keys()
    different = sorted(k for k in a if a[k] != b[k])
    assert not different, f"arrays that differ: {different}"


def compiled(model: E.Model, lean: bool) -> tuple[mujoco.MjModel, Any]:
    spec = new_spec(timestep=0.005)
    pose = Pose(Vector3(0.1, -0.2, 0.05))
    if lean:
        plan = flat_plan(model)
        assert plan is not None
        record = add_flat_model(spec, model, pose, plan)
    else:
        record = add_model(spec, model, pose=pose)
    assign_friction_priorities(spec)
    return spec.compile(), record


def test_every_robot_body_compiles_by_the_lean_path_to_the_same_model() -> None:
    bodies = distinct_bodies()
    assert len(bodies) >= 60
    for k, robot in enumerate(bodies):
        robot.self_collide = k % 3 != 0  # some without self-collision: excludes
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            model = robot.to_sdf_model(Vector3(0, 0, 0.1))
        lean, lean_record = compiled(model, lean=True)
        general, general_record = compiled(model, lean=False)
        assert_same_model(lean, general)
        assert lean_record == general_record


def test_models_the_lean_path_does_not_cover_go_the_general_way() -> None:
    robot = RevolveBot()
    robot.load_file(CORPORA[0] / "spider.yaml")
    model = robot.to_sdf_model()
    assert flat_plan(model) is not None
    link, hinge = model.links[1], model.joints[0]
    sphere = E.Collision("ball", E.Sphere(0.01))
    not_flat = {
        "nested model": replace(model, models=(E.Model("inner"),)),
        "a frame": replace(model, frames=(E.Frame("f"),)),
        "static": replace(model, static=True),
        "a sphere": replace(model, links=(replace(link, collisions=(sphere,)), *model.links[1:])),
        "a pose relative to a frame": replace(
            model, links=(replace(link, pose=E.FramedPose(relative_to="Core")), *model.links[1:])
        ),
        "a fixed joint": replace(model, joints=(replace(hinge, type="fixed"), *model.joints[1:])),
        "a welded axis": replace(
            model,
            joints=(replace(hinge, axis=E.JointAxis(lower=0.1, upper=0.1)), *model.joints[1:]),
        ),
        "a joint to the world": replace(
            model, joints=(replace(hinge, parent="world"), *model.joints[1:])
        ),
        "a link and a joint of one name": replace(
            model, joints=(replace(hinge, name="Core"), *model.joints[1:])
        ),
        "a cycle": replace(
            model, joints=(*model.joints, replace(hinge, name="back", parent=hinge.child))
        ),
    }
    for why, other in not_flat.items():
        assert flat_plan(other) is None, why


def test_a_bad_flat_model_fails_as_it_does_by_the_general_way() -> None:
    robot = RevolveBot()
    robot.load_file(CORPORA[0] / "spider.yaml")
    model = robot.to_sdf_model()
    weightless = replace(model.links[1], inertial=E.Inertial(mass=0.0, inertia=E.Inertia(0, 0, 0)))
    model = replace(model, links=(model.links[0], weightless, *model.links[2:]))
    errors = []
    for lean in (True, False):
        with pytest.raises(ValueError) as error:
            compiled(model, lean)
        errors.append(str(error.value))
    assert errors[0] == errors[1]
    assert "inertia" in errors[0]
