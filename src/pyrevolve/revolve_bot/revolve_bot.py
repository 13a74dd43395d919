"""`RevolveBot`: a robot's body and brain, loaded from and saved to Revolve's formats."""

from __future__ import annotations

import os
from pathlib import Path
from typing import TYPE_CHECKING, Any

import yaml

from ..errors import RevolveError
from ..SDF import elements as E
from ..SDF.math import Pose, Vector3
from ..SDF.writer import write
from .brain import Brain
from .modules import ActiveHingeModule, CoreModule, RevolveModule, RobotError
from .yaml_format import body_from_yaml, body_to_yaml
from .yaml_loader import load_robot_yaml

if TYPE_CHECKING:
    from .sdf_builder import BodyLayout

__all__ = ["RevolveBot"]

_YAML_DUMPER = getattr(yaml, "CSafeDumper", yaml.SafeDumper)

# slot -> direction for the substrate grid (Revolve's Orientation enum) and moves per direction
_SLOT_DIRECTION = {1: 0, 3: 1, 0: 2, 2: 3}  # NORTH 0, WEST 1, SOUTH 2, EAST 3
_MOVES = {0: (1, 0), 1: (0, -1), 2: (-1, 0), 3: (0, 1)}


class RevolveBot:
    """A robot: ``body`` (a tree of modules with a core at the root) and ``brain``.

    ``RevolveBot(_id=...)`` then ``load_file("spider.yaml", conf_type="yaml")``, as in Revolve.
    """

    def __init__(self, _id: str | int | None = None, self_collide: bool = True):
        self._id = _id
        self._body: CoreModule | None = None
        self._brain: Brain | None = None
        self.self_collide = self_collide
        self._morphological_measurements: Any = None
        self._brain_measurements: Any = None
        self._behavioural_measurements: Any = None
        self.simulation_boundaries: Any = None
        self.failed_eval_attempt_count = 0

    # --- properties ------------------------------------------------------------------------
    @property
    def id(self) -> str | int | None:
        return self._id

    @property
    def body(self) -> CoreModule:
        if self._body is None:
            raise RobotError(f"robot '{self._id}' has no body (load a file first)")
        return self._body

    @property
    def brain(self) -> Brain | None:
        return self._brain

    def __eq__(self, other: object) -> bool:
        return (
            isinstance(other, RevolveBot)
            and str(self._id) == str(other._id)
            and self._body == other._body
            and self._brain == other._brain
        )

    def __hash__(self) -> int:
        return hash(str(self._id))

    def __repr__(self) -> str:
        return f"RevolveBot(id={self._id!r}, modules={self.size() if self._body else 0})"

    # --- loading and saving --------------------------------------------------------------------
    def load_file(self, path: str | os.PathLike[str], conf_type: str = "yaml") -> None:
        """Load a robot file (``conf_type='yaml'``; Revolve never implemented loading SDF)."""
        try:
            text = Path(path).read_text()
        except OSError as exc:
            raise RevolveError(f"{path}: cannot read robot file: {exc.strerror}") from None
        try:
            self.load(text, conf_type)
        except RobotError as exc:
            raise RobotError(f"{path}: {exc}") from None
        if self._id is None:
            self._id = Path(path).stem.split(".")[0]  # a file without an id: name it after the file

    def load(self, text: str, conf_type: str = "yaml") -> None:
        if conf_type != "yaml":
            raise RevolveError(f"cannot load a robot from {conf_type!r}; only 'yaml' is supported")
        self.load_yaml(text)

    def load_yaml(self, text: str) -> None:
        """Parse a robot YAML document (body and brain), validating it against itself."""
        try:
            data = load_robot_yaml(text)
        except yaml.YAMLError as exc:
            mark = getattr(exc, "problem_mark", None)
            where = f"line {mark.line + 1}, column {mark.column + 1}: " if mark else ""
            raise RobotError(f"{where}malformed YAML: {getattr(exc, 'problem', exc)}") from None
        if not isinstance(data, dict) or "body" not in data:
            raise RobotError("a robot YAML needs a 'body' section")
        if data.get("id") is not None:
            self._id = data["id"]
        self._body = body_from_yaml(data["body"])
        self._brain = Brain.from_yaml(data.get("brain"))
        self.update_substrate()
        if self._brain is not None:
            self._brain.validate(self)

    def to_yaml(self) -> str:
        document: dict[str, Any] = {"id": self._id, "body": body_to_yaml(self.body)}
        if self._brain is not None:
            document["brain"] = self._brain.to_yaml()
        return yaml.dump(document, Dumper=_YAML_DUMPER, sort_keys=False)

    def save_file(self, path: str | os.PathLike[str], conf_type: str = "yaml") -> None:
        """Save as ``yaml``, ``sdf`` (Revolve's robot SDF), ``urdf`` or ``mjcf``."""
        writers = {
            "yaml": self.to_yaml,
            "sdf": self.to_sdf,
            "urdf": self.to_urdf,
            "mjcf": self.to_mjcf,
        }
        if conf_type not in writers:
            raise RevolveError(f"unknown robot format {conf_type!r} (one of {', '.join(writers)})")
        Path(path).write_text(writers[conf_type]())

    # --- SDF and other formats ----------------------------------------------------------------
    def to_sdf_model(
        self,
        pose: Pose | Vector3 | None = None,
        *,
        update_rate: float = 8.0,
        layout: BodyLayout | None = None,
        visuals: bool = True,
    ) -> E.Model:
        """The robot as an SDF object model (no XML on the way to the simulator); ``layout``:
        the body laid out already (`sdf_builder.BodyLayout`), e.g. for the analyzer; without
        visual elements if not ``visuals``."""
        from .sdf_builder import robot_to_model

        return robot_to_model(
            self,
            pose,
            update_rate=update_rate,
            self_collide=self.self_collide,
            layout=layout,
            visuals=visuals,
        )

    def to_sdf(
        self,
        pose: Pose | Vector3 | None = None,
        nice_format: bool | None = None,
        *,
        update_rate: float = 8.0,
    ) -> str:
        """Revolve's robot SDF text (links, joints and the ``robot_controller`` plugin)."""
        return write(
            self.to_sdf_model(
                pose if pose is not None else Vector3(0, 0, 0.25), update_rate=update_rate
            )
        )

    def to_urdf(self) -> str:
        from .export import robot_to_urdf

        return robot_to_urdf(self)

    def to_mjcf(self) -> str:
        from .export import robot_to_mjcf

        return robot_to_mjcf(self)

    # --- structure ------------------------------------------------------------------------------
    def size(self) -> int:
        """The number of modules, the core included."""
        return sum(1 for _ in self.body.walk())

    def hinges(self) -> list[ActiveHingeModule]:
        return [m for m in self.body.walk() if isinstance(m, ActiveHingeModule)]

    def update_substrate(
        self, raise_for_intersections: bool = False
    ) -> dict[tuple[int, int], RevolveModule]:
        """Give every module its 2-D grid cell (Revolve's substrate coordinates: the core at
        (0, 0) facing north; each child one cell further in the direction of its slot).

        Returns the cell map; with ``raise_for_intersections`` two modules in one cell raise.
        """
        cells: dict[tuple[int, int], RevolveModule] = {}

        def visit(module: RevolveModule, cell: tuple[int, int], facing: int) -> None:
            module.substrate_coordinates = cell
            if cell in cells and raise_for_intersections:
                raise RobotError(
                    f"modules '{cells[cell].id}' and '{module.id}' occupy the same grid cell {cell}"
                )
            cells.setdefault(cell, module)
            for slot, child in module.iter_children():
                direction = (facing + _SLOT_DIRECTION[slot]) % 4
                dx, dy = _MOVES[direction]
                visit(child, (cell[0] + dx, cell[1] + dy), direction)

        visit(self.body, (0, 0), 0)
        return cells

    # --- measures and pictures (filled in by the measure/render modules) -----------------------
    def measure_body(self) -> Any:
        from .measure import measure_body

        self._morphological_measurements = measure_body(self)
        return self._morphological_measurements

    def measure_brain(self) -> Any:
        from .measure import measure_brain

        self._brain_measurements = measure_brain(self)
        return self._brain_measurements

    def measure_phenotype(self, experiment_name: str | None = None) -> Any:
        """Revolve's morphological and brain measures (stored on the robot, as in Revolve).
        ``experiment_name`` (tag frontiers2020's argument) is not used."""
        self.measure_body()
        self.measure_brain()
        return self._morphological_measurements, self._brain_measurements

    def export_phenotype_measurements(
        self, data_path: str | os.PathLike[str], environment: str | None = None
    ) -> Path:
        """Write the body and brain measures, ``key value`` lines, to
        ``{data_path}/descriptors/phenotype_desc_{id}.txt`` (Revolve master) or, given an
        ``environment`` (tag frontiers2020: ``data_path`` is then the experiment name), to
        ``experiments/{data_path}/data_fullevolution/{environment}/descriptors/...``; the
        robot is measured first if it was not. Returns the file."""
        if environment is not None:
            data_path = Path("experiments", data_path, "data_fullevolution", environment)
        if self._morphological_measurements is None or self._brain_measurements is None:
            self.measure_phenotype()
        lines = [
            f"{key} {value}\n"
            for measured in (self._morphological_measurements, self._brain_measurements)
            for key, value in measured.measurements_to_dict().items()
        ]
        path = Path(data_path, "descriptors", f"phenotype_desc_{self.id}.txt")
        from ..experiment.safe_io import write_text_atomically

        write_text_atomically(path, "".join(lines))
        return path

    def render_body(self, path: str | os.PathLike[str]) -> None:
        """A picture of the body layout seen from above (PNG, or PDF/SVG by the extension)."""
        from .render import render_body

        render_body(self, path)

    render2d = render_body  # an older name, kept for scripts that use it

    def render_brain(self, path: str | os.PathLike[str]) -> None:
        """A picture of the brain graph (PNG, or PDF/SVG by the extension)."""
        from .render import render_brain

        render_brain(self, path)
