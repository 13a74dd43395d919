"""Pose frame semantics: resolve every link, joint, frame and nested model to one frame.

Follows SDFormat 1.7+ (sdformat.org, "Pose frame semantics"), which the parser normalises every
version to: links, frames and nested models default to the model frame (``__model__``); a
joint's pose is relative to its child link; a ``<frame>`` defaults to its ``attached_to`` frame;
``relative_to`` may name any link, joint, frame or nested model in scope (``a::b`` reaches into
nested models). Cycles and unknown names raise `SDFError`."""

from __future__ import annotations

from dataclasses import dataclass, field

from ..errors import SDFError
from . import elements as E
from .math import Pose

__all__ = ["FrameGraph", "resolve_model_frames", "resolve_world_frames"]

MODEL_FRAME = "__model__"


@dataclass
class FrameGraph:
    """Named frames with poses relative to other named frames, resolved lazily."""

    scope: str
    root: str
    _edges: dict[str, tuple[E.FramedPose | Pose, str, str]] = field(default_factory=dict)
    _resolved: dict[str, Pose] = field(default_factory=dict)
    _keys: dict[tuple[str, str], str] = field(default_factory=dict)

    def add(self, name: str, pose: E.FramedPose | Pose, default_parent: str, kind: str) -> str:
        """Add frame ``name`` at ``pose`` relative to its ``relative_to`` or ``default_parent``.

        Returns the key the frame is stored under: its name, or, as libsdformat does for files
        before 1.7, ``name_joint``/``name_frame`` when a link or model already uses the name.
        """
        if (kind, name) in self._keys:  # a true duplicate, not a clash between kinds
            raise SDFError(f"{self.scope}: {kind} name '{name}' is used twice")
        key = name
        if key in self._edges or key == self.root:
            if kind not in ("joint", "frame"):
                raise SDFError(f"{self.scope}: frame name '{name}' ({kind}) is used twice")
            key = f"{name}_{kind}"
            if key in self._edges:
                raise SDFError(f"{self.scope}: {kind} name '{name}' is used twice")
        parent = pose.relative_to if isinstance(pose, E.FramedPose) and pose.relative_to else ""
        self._edges[key] = (pose, parent or default_parent, kind)
        self._keys[(kind, name)] = key
        return key

    def key(self, kind: str, name: str) -> str:
        """The key of the ``kind`` frame called ``name`` (see `add`)."""
        return self._keys.get((kind, name), name)

    def __contains__(self, name: str) -> bool:
        return name == self.root or name in self._edges

    def names(self) -> list[str]:
        return list(self._edges)

    def resolve(self, name: str, _stack: tuple[str, ...] = ()) -> Pose:
        """The pose of frame ``name`` in the root frame."""
        if name == self.root:
            return Pose()
        if name in self._resolved:
            return self._resolved[name]
        if name not in self._edges:
            raise SDFError(f"{self.scope}: unknown frame '{name}'")
        if name in _stack:
            cycle = " -> ".join((*_stack[_stack.index(name) :], name))
            raise SDFError(f"{self.scope}: pose frames form a cycle: {cycle}")
        pose, parent, kind = self._edges[name]
        if parent not in self:
            raise SDFError(f"{self.scope}: {kind} '{name}' is relative to unknown frame '{parent}'")
        local = pose.transform if isinstance(pose, E.FramedPose) else pose
        result = self.resolve(parent, (*_stack, name)) * local
        self._resolved[name] = result
        return result

    def resolve_all(self) -> dict[str, Pose]:
        return {name: self.resolve(name) for name in self.names()}


def model_frame_graph(model: E.Model, scope: str | None = None) -> FrameGraph:
    """The frame graph of one model; nested models' frames appear as ``nested::name``."""
    scope = scope or f"model '{model.name}'"
    graph = FrameGraph(scope, MODEL_FRAME)
    for nested in model.models:
        graph.add(nested.name, nested.pose, MODEL_FRAME, "nested model")
    for link in model.links:
        graph.add(link.name, link.pose, MODEL_FRAME, "link")
    for frame in model.frames:
        graph.add(frame.name, frame.pose, frame.attached_to or MODEL_FRAME, "frame")
    for joint in model.joints:
        graph.add(joint.name, joint.pose, joint.child, "joint")
    # Frames inside nested models hang off the nested model's frame.
    for nested in model.models:
        inner = model_frame_graph(nested, f"{scope}::{nested.name}")
        for key in inner.names():
            graph.add(f"{nested.name}::{key}", inner.resolve(key), nested.name, "nested frame")
        for (kind, name), key in inner._keys.items():
            graph._keys[(kind, f"{nested.name}::{name}")] = f"{nested.name}::{key}"
    return graph


def resolve_model_frames(model: E.Model) -> dict[str, Pose]:
    """Every frame of ``model`` (links, joints, frames, nested ``a::b``) in the model frame."""
    return model_frame_graph(model).resolve_all()


def resolve_world_frames(world: E.World) -> dict[str, Pose]:
    """The pose of every world-level model and frame in the world frame."""
    graph = FrameGraph(f"world '{world.name}'", "world")
    for model in world.models:
        graph.add(model.name, model.pose, "world", "model")
    for frame in world.frames:
        graph.add(frame.name, frame.pose, frame.attached_to or "world", "frame")
    return graph.resolve_all()
