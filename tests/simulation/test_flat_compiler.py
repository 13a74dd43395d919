"""The lean compile path for flat models: which models take it, and its errors. That it gives
the general compiler's model, array for array, for every robot body is checked with the whole
body world (tests/experiment/test_body_world_build.py)."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from typing import Any

import mujoco
import pytest

from pyrevolve.revolve_bot import RevolveBot
from pyrevolve.SDF import elements as E
from pyrevolve.SDF.math import Pose, Vector3
from pyrevolve.simulation.compiler import add_model, assign_friction_priorities, new_spec
from pyrevolve.simulation.flat_compiler import add_flat_model, flat_plan

ROOT = Path(__file__).resolve().parents[2]
SPIDER = ROOT / "experiments" / "examples" / "yaml" / "spider.yaml"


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


def test_models_the_lean_path_does_not_cover_go_the_general_way() -> None:
    robot = RevolveBot()
    robot.load_file(SPIDER)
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
    robot.load_file(SPIDER)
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
