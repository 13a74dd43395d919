"""Scenes: evaluations with several robots and objects (``simulation: {scene: ...}``).

An evaluation's world holds the evaluated robot at the origin, as always, and a scene adds
companion robots (drawn from the population, or read from robot YAML files) at set positions
or placed without overlap by the online arena's birth-clinic rule, and objects (Revolve2's
ball or any SDF model) at their poses. Every robot's brain drives it and every robot gets a
fitness of its own (`pyrevolve.experiment.evaluation`); the experiment database stores one
row per robot and object of each scene evaluation (`pyrevolve.experiment.storage`).

* `spec`: the ``scene:`` mapping, checked (`parse_scene`, `SceneSpec`);
* `placement`: footprints and the placement rule (`place_companions`);
* `objects`: the ball and SDF objects as models (`object_model`);
* `build`: a scene laid out as the models it adds (`scene_members`).
"""

from .build import Companion, SceneMember, companions_of, scene_members
from .objects import ball_model, check_objects, object_model
from .placement import Footprint, place_companions
from .spec import BALL, POPULATION, Companions, SceneError, SceneObject, SceneSpec, parse_scene

__all__ = [
    "BALL",
    "POPULATION",
    "Companion",
    "Companions",
    "Footprint",
    "SceneError",
    "SceneMember",
    "SceneObject",
    "SceneSpec",
    "ball_model",
    "check_objects",
    "companions_of",
    "object_model",
    "parse_scene",
    "place_companions",
    "scene_members",
]
