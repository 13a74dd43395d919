"""``revolve terrain export``: a generated terrain written as an SDF world for Gazebo."""

from __future__ import annotations

import argparse
import math
from pathlib import Path
from typing import Any

from ._common import (
    EXIT_ERROR,
    EXIT_OK,
    TERRAIN_HELP,
    error,
    fmt,
    parse_terrain_argument,
    warning,
)

__all__ = ["add_parser", "run_export"]

DESCRIPTION = """\
Work with the generated terrains of experiments (simulation.terrain) and of
'revolve simulate --terrain'.

  export    write a terrain as an SDF world: a 16-bit PNG heightmap and a <heightmap>"""

EXPORT_DESCRIPTION = """\
Write the terrain --terrain names as the SDF world OUT.world, a sun and the terrain as a static
model with a <heightmap> collision and visual, and its heights as a 16-bit greyscale PNG beside
it (OUT.png, which the world names). Gazebo loads it, and so does this implementation: to the
same MuJoCo heightfield as an evaluation on that terrain, to 1/65535 of its height span."""

EXPORT_EPILOG = """\
examples:
  revolve terrain export --terrain crater,seed=3 crater.world
  revolve terrain export --terrain '{type: steps, seed: 2, size: [4, 4]}' steps.world

exit status:
  0  the world and its PNG were written
  2  they were not (a bad or flat terrain, an output that is a .png, no such folder)"""


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    parser = subparsers.add_parser(
        "terrain",
        help="write a generated terrain as an SDF world",
        description=DESCRIPTION,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    commands = parser.add_subparsers(dest="terrain_command", metavar="SUBCOMMAND", required=True)
    export = commands.add_parser(
        "export",
        help="write a terrain as an SDF world with a PNG heightmap",
        description=EXPORT_DESCRIPTION,
        epilog=EXPORT_EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    export.add_argument("output", metavar="OUT.world", type=Path, help="the world file to write")
    export.add_argument(
        "--terrain", metavar="SPEC", required=True, type=parse_terrain_argument, help=TERRAIN_HELP
    )
    export.add_argument(
        "--name", default="", help="the world's name (default: TYPE_terrain; the model: terrain)"
    )
    export.set_defaults(run=run_export)
    return parser


def run_export(args: argparse.Namespace) -> int:
    from ..simulation.terrains import heightfield, write_world

    out: Path = args.output
    spec = args.terrain
    if spec is None or spec.type == "flat":
        error("--terrain: a flat ground needs no heightmap (worlds/plane.world is one)")
        return EXIT_ERROR
    if out.suffix.lower() == ".png":
        error(
            f"{out}: name the world .world or .sdf: its heightmap goes beside it as {out.stem}.png"
        )
        return EXIT_ERROR
    if not out.parent.is_dir():
        raise FileNotFoundError(2, "no such folder for the output", str(out.parent))
    field = heightfield(spec)
    assert field is not None
    path = write_world(spec, out, name=args.name, field=field)
    rows, columns = field.heights.shape
    low, high = float(field.elevation.min()), float(field.elevation.max())
    print(
        f"wrote {path} and {path.with_suffix('.png')}: {spec.label}, {rows} x {columns} "
        f"points, heights {fmt(low)} to {fmt(high)} m"
    )
    if rows != columns or (rows - 1) & (rows - 2):
        warning(f"{path}: {_gazebo_hint(spec.size, rows, columns)}")
    return EXIT_OK


def _gazebo_hint(size: tuple[float, float], rows: int, columns: int) -> str:
    """Why Gazebo will refuse the heightmap, and a square terrain's granularity it takes:
    Gazebo's heightmaps are square images of 2^n + 1 pixels a side."""
    from ..simulation.terrains import NUM_EDGES

    side = max(size)
    points = 2 ** max(1, math.ceil(math.log2(max(rows, columns) - 1))) + 1
    granularity = (points + 0.5) / (NUM_EDGES * side)  # int() of 100·size·granularity: points
    return (
        f"Gazebo loads only square heightmaps of 2^n+1 points a side, not {rows} x {columns} "
        f"(our SDF reader loads any); size={fmt(side)}x{fmt(side)},granularity="
        f"{granularity:.6g} gives {points} x {points}"
    )
