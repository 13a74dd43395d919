"""Pose frame semantics: resolve every model, link, joint and frame, and validate the graph.

SDFormat 1.7+ (sdformat.org, "Pose frame semantics"; libsdformat's ``FrameSemantics.cc``),
which the parser normalises every version to:

* a model's scope holds the model frame ``__model__``, its links, joints, frames and nested
  models; in a world, ``world``, its models and frames; ``a::b`` names frame ``b`` of nested
  model (or world model) ``a``, and ``a::__model__`` is the same frame as ``a``;
* *pose graph*: links and nested models are relative to ``__model__`` by default, a joint to
  its child frame, a frame to its ``attached_to`` frame; ``relative_to`` names any frame in
  scope. A model with ``placement_frame`` P has its pose give P's pose, so the model frame is
  at ``pose · X_MP⁻¹``, X_MP resolved inside the model alone (so frames outside may be
  relative to P, or to frames P is relative to, without a cycle);
* *attached-to graph*: a frame is attached to its ``attached_to`` frame (default the scope's
  model frame), a joint to its child, a model frame to its canonical link (``canonical_link``,
  else the first link, else the first nested model's canonical link); everything must end on a
  link (or ``world``). Joints name links, frames or nested models as parent and child; the link
  a name ends on is what the joint moves.

One `FrameGraph` holds a model or world with its nested models flattened into it (keys
``nested::name``). Problems are collected, not raised, so ``revolve check`` can list them all:
`validate` returns every one; `FrameGraph.resolve` raises `SDFError` for the frame asked for.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ..errors import SDFError
from . import elements as E
from .math import Pose

__all__ = [
    "MODEL_FRAME",
    "FrameGraph",
    "model_frame_graph",
    "model_placement",
    "resolve_model_frames",
    "resolve_world_frames",
    "resolved_poses",
    "validate",
    "world_frame_graph",
]

MODEL_FRAME = "__model__"
WORLD_FRAME = "world"


def _alias(key: str) -> str:
    """The key of the frame a scoped name means: ``a::__model__`` is model ``a``'s own frame,
    key ``a`` (the spec: "{name}::__model__ is also valid, but {name} is preferred")."""
    suffix = "::" + MODEL_FRAME
    return key[: -len(suffix)] if key.endswith(suffix) else key


def is_reserved(name: str) -> bool:
    """Names SDFormat keeps for itself: ``world``, ``__model__`` and any ``__name__``."""
    return name == WORLD_FRAME or (len(name) >= 4 and name.startswith("__") and name.endswith("__"))


@dataclass
class _Node:
    kind: str  # link | joint | frame | model
    name: str  # the element's own name (the key is scope::name)
    pose: E.FramedPose | Pose
    parent: str  # key of the frame the pose is relative to
    attached: str | None  # key of the frame it is attached to; None for links (sinks)
    where: str  # how messages name the element
    placement: str = ""  # key of a nested model's placement frame
    relative_to_given: str = ""  # the names as written, for messages
    attached_given: str = ""


class _Problem(Exception):
    def __init__(self, text: str, cycle: frozenset[str] = frozenset()):
        super().__init__(text)
        self.cycle = cycle  # the frames of a cycle, so that it is reported once


@dataclass
class FrameGraph:
    """The frames of one model or world, nested models flattened in as ``nested::name``."""

    scope: str  # how messages name the graph: "model 'm'" / "world 'w'"
    root: str  # "__model__" or "world"
    problems: list[str] = field(default_factory=list)
    _nodes: dict[str, _Node] = field(default_factory=dict)
    _canonical: dict[str, str] = field(default_factory=dict)  # model frame key -> link key
    _joints: list[tuple[str, str, E.Joint, str]] = field(default_factory=list)
    _resolved: dict[str, Pose] = field(default_factory=dict)
    _placing: set[str] = field(default_factory=set)  # models whose placement_frame is resolving

    # --- queries --------------------------------------------------------------------------
    def __contains__(self, name: str) -> bool:
        return name == self.root or _alias(name) in self._nodes

    def names(self) -> list[str]:
        """Every frame key, in the order the elements appear."""
        return list(self._nodes)

    def kind(self, key: str) -> str:
        return self._nodes[key].kind

    def resolve(self, name: str) -> Pose:
        """The pose of frame ``name`` in the graph's root frame."""
        try:
            return self._resolve(_alias(name), ())
        except _Problem as exc:
            raise SDFError(f"{self.scope}: {exc}") from None

    def resolve_all(self) -> dict[str, Pose]:
        return {key: self.resolve(key) for key in self._nodes}

    def link_of(self, name: str) -> str:
        """The key of the link frame ``name`` is attached to (``world`` for the world)."""
        try:
            return self._link_of(_alias(name), ())
        except _Problem as exc:
            raise SDFError(f"{self.scope}: {exc}") from None

    def canonical_link(self, model_key: str = "") -> str:
        """The key of the canonical link of the model whose frame is ``model_key`` (default the
        graph's own model); "" when it has no link at all (a static model may have none)."""
        return self._canonical.get(model_key or self.root, "")

    # --- resolution -------------------------------------------------------------------------
    def _resolve(self, name: str, stack: tuple[str, ...]) -> Pose:
        if name == self.root:
            return Pose()
        cached = self._resolved.get(name)
        if cached is not None:
            return cached
        result = self._chain(name, self.root, stack)
        self._resolved[name] = result
        return result

    def _chain(self, name: str, stop: str, stack: tuple[str, ...]) -> Pose:
        """The pose of ``name`` in frame ``stop``, an ancestor of it in the pose graph."""
        if name == stop:
            return Pose()
        if stop == self.root and name in self._resolved:
            return self._resolved[name]
        node = self._nodes.get(name)
        if node is None:
            raise _Problem(f"unknown frame '{name}'")
        if name in stack:
            members = (*stack[stack.index(name) :], name)
            raise _Problem(f"relative_to cycle: {' -> '.join(members)}", frozenset(members))
        stack = (*stack, name)
        if node.parent != self.root and node.parent not in self._nodes:
            shown = node.relative_to_given or node.parent
            raise _Problem(f"{node.kind} '{node.name}' is relative to unknown frame '{shown}'")
        local = node.pose.transform if isinstance(node.pose, E.FramedPose) else node.pose
        if node.placement:
            if node.placement not in self._nodes:
                raise _Problem(
                    f"model '{node.name}': placement_frame "
                    f"'{node.placement.rpartition('::')[2]}' names no frame in the model"
                )
            # X_MP within the model alone, as libsdformat resolves it in the model's own scope:
            # a fresh stack, since the chain that led here may pass through P itself
            if name in self._placing:
                members = frozenset(self._placing)
                raise _Problem(
                    f"relative_to cycle through placement_frame of model '{name}'", members
                )
            self._placing.add(name)
            try:
                local = local * self._chain(node.placement, name, ()).inverse()
            finally:
                self._placing.discard(name)
        if node.parent == stop:
            return local
        if stop != self.root:
            return self._chain(node.parent, stop, stack) * local
        return self._resolve(node.parent, stack) * local

    def _link_of(self, name: str, stack: tuple[str, ...]) -> str:
        if name in stack:
            members = (*stack[stack.index(name) :], name)
            raise _Problem(f"attached_to cycle: {' -> '.join(members)}", frozenset(members))
        if name == self.root:
            if self.root == WORLD_FRAME:
                return WORLD_FRAME
            canonical = self._canonical.get(self.root, "")
            return canonical or self.root
        node = self._nodes.get(name)
        if node is None:
            raise _Problem(f"unknown frame '{name}'")
        if node.kind == "link":
            return name
        if node.kind == "model":
            return self._canonical.get(name, "") or name
        assert node.attached is not None
        if node.attached != self.root and node.attached not in self._nodes:
            shown = node.attached_given or node.attached
            raise _Problem(f"{node.kind} '{node.name}' is attached to unknown frame '{shown}'")
        return self._link_of(node.attached, (*stack, name))

    def end_key(self, prefix: str, name: str) -> str:
        """The key of a joint's parent or child name, seen from the joint's scope."""
        if name == WORLD_FRAME:
            return WORLD_FRAME
        for candidate in (prefix + name, name):  # pre-1.8 files may name links fully scoped
            if _alias(candidate) in self._nodes:
                return _alias(candidate)
        return _alias(prefix + name)

    # --- validation -------------------------------------------------------------------------
    def check(self) -> list[str]:
        """Every problem: those found while building, then every frame resolved both ways."""
        problems = list(self.problems)
        cycles: set[frozenset[str]] = set()

        def note(where: str, exc: _Problem) -> None:
            text = f"{where}: {exc}"
            if exc.cycle:
                if exc.cycle in cycles:
                    return
                cycles.add(exc.cycle)
            if text not in problems:
                problems.append(text)

        for key, node in self._nodes.items():
            if node.kind != "joint":  # (a joint's ends are checked below)
                try:
                    self._link_of(key, ())
                except _Problem as exc:
                    note(node.where, exc)
            explicit = isinstance(node.pose, E.FramedPose) and bool(node.pose.relative_to)
            if explicit or node.kind in ("link", "model") or node.parent in self:
                try:  # (an unknown attached_to or joint child is reported once)
                    self._resolve(key, ())
                except _Problem as exc:
                    note(node.where, exc)
        for _key, prefix, joint, where in self._joints:
            for role, end in (("parent", joint.parent), ("child", joint.child)):
                if end == WORLD_FRAME:
                    if role == "child":
                        note(where, _Problem("the child of a joint must not be 'world'"))
                    continue
                target = self.end_key(prefix, end)
                if target not in self:
                    note(where, _Problem(f"{role} '{end}' names no link, frame or model"))
            for axis in (joint.axis, joint.axis2):
                frame = axis.expressed_in if axis is not None else ""
                if frame and frame != MODEL_FRAME and self.end_key(prefix, frame) not in self:
                    note(where, _Problem(f"axis expressed_in '{frame}' names no frame"))
            if joint.parent == joint.child:
                note(where, _Problem(f"parent and child are both '{joint.parent}'"))
                continue
            try:
                parent = self._link_of(self.end_key(prefix, joint.parent), ())
                child = self._link_of(self.end_key(prefix, joint.child), ())
            except _Problem:
                continue  # reported above
            if parent == child and parent != WORLD_FRAME:
                note(where, _Problem(f"parent and child both resolve to link '{child}'"))
        return problems


# --- building ---------------------------------------------------------------------------------


def _where(element: object, fallback: str) -> str:
    return getattr(element, "location", "") or fallback


class _GraphBuilder:
    def __init__(self, graph: FrameGraph):
        self.graph = graph

    def problem(self, where: str, text: str) -> None:
        self.graph.problems.append(f"{where}: {text}")

    def add(self, node: _Node, prefix: str) -> str:
        """Add ``node`` as ``prefix + name``; a name in use is a problem (the parser renames
        clashes in files before SDF 1.7). Returns the key, "" if not added."""
        key = prefix + node.name
        if key in self.graph._nodes:
            self.problem(node.where, f"{node.kind} name '{node.name}' is not unique")
            return ""
        self.graph._nodes[key] = node
        return key

    def names_ok(self, element: object, kind: str, name: str, where: str) -> bool:
        if not name:
            self.problem(where, f"<{kind}> needs a name")
            return False
        if is_reserved(name):
            self.problem(where, f"{kind} name '{name}' is reserved")
            return False
        return True

    def model(self, model: E.Model, prefix: str, scope_where: str) -> None:
        """Add ``model``'s contents; ``prefix`` is "" for the graph's own model, else "n::"."""
        graph = self.graph
        root = prefix[:-2] if prefix else graph.root

        def scoped(name: str) -> str:
            if not name:
                return ""
            if name == MODEL_FRAME:
                return root
            return _alias(prefix + name)

        for nested in model.models:
            where = _where(nested, f"{scope_where}/model[{nested.name}]")
            if not self.names_ok(nested, "model", nested.name, where):
                continue
            parent = scoped(nested.pose.relative_to) or root
            node = _Node(
                "model",
                nested.name,
                nested.pose,
                parent,
                None,
                where,
                placement=_placement_key(prefix + nested.name, nested.placement_frame),
                relative_to_given=nested.pose.relative_to,
            )
            key = self.add(node, prefix)
            if key:
                self.model(nested, key + "::", where)
        for link in model.links:
            where = _where(link, f"{scope_where}/link[{link.name}]")
            if self.names_ok(link, "link", link.name, where):
                self.add(
                    _Node(
                        "link",
                        link.name,
                        link.pose,
                        scoped(link.pose.relative_to) or root,
                        None,
                        where,
                        relative_to_given=link.pose.relative_to,
                    ),
                    prefix,
                )
            _unique_parts(self, link.collisions, "collision", where)
            _unique_parts(self, link.visuals, "visual", where)
        for frame in model.frames:
            where = _where(frame, f"{scope_where}/frame[{frame.name}]")
            if not self.names_ok(frame, "frame", frame.name, where):
                continue
            attached = scoped(frame.attached_to) or root
            self.add(
                _Node(
                    "frame",
                    frame.name,
                    frame.pose,
                    scoped(frame.pose.relative_to) or attached,
                    attached,
                    where,
                    relative_to_given=frame.pose.relative_to or frame.attached_to,
                    attached_given=frame.attached_to,
                ),
                prefix,
            )
        for joint in model.joints:
            where = _where(joint, f"{scope_where}/joint[{joint.name}]")
            if not self.names_ok(joint, "joint", joint.name, where):
                continue
            child = graph.end_key(prefix, joint.child) if joint.child != WORLD_FRAME else root
            key = self.add(
                _Node(
                    "joint",
                    joint.name,
                    joint.pose,
                    scoped(joint.pose.relative_to) or child,
                    child,
                    where,
                    relative_to_given=joint.pose.relative_to or joint.child,
                ),
                prefix,
            )
            graph._joints.append((key or prefix + joint.name, prefix, joint, where))
        graph._canonical[root] = self.canonical(model, prefix, scope_where)

    def canonical(self, model: E.Model, prefix: str, where: str) -> str:
        graph = self.graph
        if model.canonical_link:
            key = prefix + model.canonical_link
            node = graph._nodes.get(key)
            if node is None or node.kind != "link":
                self.problem(
                    _where(model, where),
                    f"canonical_link '{model.canonical_link}' names no link of model "
                    f"'{model.name}'",
                )
                return ""
            return key
        if model.links:
            return prefix + model.links[0].name
        for nested in model.models:
            found = graph._canonical.get(prefix + nested.name, "")
            if found:
                return found
        return ""


def _placement_key(model_key: str, placement_frame: str) -> str:
    """The key of a model's placement frame ("" for none: the model frame places itself)."""
    if not placement_frame or placement_frame == MODEL_FRAME:
        return ""
    return _alias(f"{model_key}::{placement_frame}")


def _unique_parts(
    builder: _GraphBuilder,
    parts: tuple[E.Collision, ...] | tuple[E.Visual, ...],
    kind: str,
    where: str,
) -> None:
    seen: set[str] = set()
    for part in parts:
        part_where = _where(part, f"{where}/{kind}[{part.name}]")
        if not part.name:
            builder.problem(part_where, f"<{kind}> needs a name")
        elif part.name in seen:
            builder.problem(part_where, f"{kind} name '{part.name}' is not unique in the link")
        seen.add(part.name)


def model_frame_graph(model: E.Model, scope: str | None = None) -> FrameGraph:
    """The frame graph of one model, in its model frame; nested frames as ``nested::name``."""
    graph = FrameGraph(scope or f"model '{model.name}'", MODEL_FRAME)
    _GraphBuilder(graph).model(model, "", _where(model, f"/sdf/model[{model.name}]"))
    return graph


def world_frame_graph(world: E.World) -> FrameGraph:
    """The frame graph of a world: its models (with their contents) and frames, in the world
    frame. Models are attached to their canonical links; frames default to ``world``."""
    graph = FrameGraph(f"world '{world.name}'", WORLD_FRAME)
    builder = _GraphBuilder(graph)
    base = _where(world, f"/sdf/world[{world.name}]")
    for model in world.models:
        where = _where(model, f"{base}/model[{model.name}]")
        if not builder.names_ok(model, "model", model.name, where):
            continue
        rel = model.pose.relative_to
        node = _Node(
            "model",
            model.name,
            model.pose,
            _alias(rel) or WORLD_FRAME,
            None,
            where,
            placement=_placement_key(model.name, model.placement_frame),
            relative_to_given=rel,
        )
        key = builder.add(node, "")
        if key:
            builder.model(model, key + "::", where)
    for frame in world.frames:
        where = _where(frame, f"{base}/frame[{frame.name}]")
        if not builder.names_ok(frame, "frame", frame.name, where):
            continue
        attached = _alias(frame.attached_to) or WORLD_FRAME
        builder.add(
            _Node(
                "frame",
                frame.name,
                frame.pose,
                _alias(frame.pose.relative_to) or attached,
                attached,
                where,
                relative_to_given=frame.pose.relative_to or frame.attached_to,
                attached_given=frame.attached_to,
            ),
            "",
        )
    return graph


def model_placement(model: E.Model) -> Pose:
    """Where ``model``'s own ``<pose>`` puts its model frame: the pose itself, or with a
    ``placement_frame``, the pose that puts that frame at ``<pose>``."""
    pose = model.pose.transform
    if not model.placement_frame:
        return pose
    graph = model_frame_graph(model)
    if model.placement_frame not in graph or model.placement_frame == MODEL_FRAME:
        if model.placement_frame == MODEL_FRAME:
            return pose
        raise SDFError(
            f"model '{model.name}': placement_frame '{model.placement_frame}' names no frame "
            f"in the model"
        )
    return pose * graph.resolve(model.placement_frame).inverse()


def resolve_model_frames(model: E.Model) -> dict[str, Pose]:
    """Every frame of ``model`` (links, joints, frames, nested ``a::b``) in the model frame."""
    return model_frame_graph(model).resolve_all()


def resolve_world_frames(world: E.World) -> dict[str, Pose]:
    """Every world-level model and frame, and every frame inside them (``model::link``), in
    the world frame."""
    return world_frame_graph(world).resolve_all()


def validate(root: E.SDFRoot) -> list[str]:
    """Every problem libsdformat rejects in the frames and names of ``root``, one line each:
    names (unique, not reserved), ``relative_to``/``attached_to`` targets and cycles,
    ``canonical_link``, ``placement_frame``, joint ends."""
    problems: list[str] = []
    for world in root.worlds:
        problems.extend(world_frame_graph(world).check())
    for model in root.models:
        where = _where(model, f"/sdf/model[{model.name}]")
        if model.pose.relative_to:
            problems.append(
                f"{where}: a top-level model's pose must not be relative_to another frame "
                f"(got '{model.pose.relative_to}')"
            )
        if is_reserved(model.name):
            problems.append(f"{where}: model name '{model.name}' is reserved")
        graph = model_frame_graph(model)
        problems.extend(graph.check())
        if model.placement_frame and model.placement_frame not in graph:
            problems.append(
                f"{where}: placement_frame '{model.placement_frame}' names no frame in the model"
            )
    return problems


def resolved_poses(root: E.SDFRoot) -> list[tuple[str, str, Pose]]:
    """(kind, scope, pose) of every model, link, joint and frame, in the top-level frame of
    the file: ``WORLD/model::link`` in the world frame for worlds, ``/model::link`` in the
    model frame for a model file (the layout ``revolve check --poses`` prints)."""
    out: list[tuple[str, str, Pose]] = []
    for world in root.worlds:
        graph = world_frame_graph(world)
        for key in graph.names():
            out.append((graph.kind(key), f"{world.name}/{key}", graph.resolve(key)))
    for model in root.models:
        graph = model_frame_graph(model)
        out.append(("model", f"/{model.name}", Pose()))
        for key in graph.names():
            out.append((graph.kind(key), f"/{model.name}::{key}", graph.resolve(key)))
    return out
