"""``revolve export OUTPUT_DIR``: an experiment as Revolve's folder layout or as one CSV table."""

from __future__ import annotations

import argparse
from typing import Any

__all__ = ["add_parser", "run"]

EPILOG = """\
revolve: DEST/data_fullevolution/{fitness.csv, phenotypes/, genotypes/, descriptors/,
failed_eval_robots/} and DEST/selectedpop_{gen}/{body,brain}_{id}.png
(default DEST: OUTPUT_DIR/revolve)
csv: one row per individual (default DEST: OUTPUT_DIR/individuals.csv), and for a
run with a scene one row per robot and object of each scene evaluation in DEST's
NAME_scene.csv (individuals_scene.csv)"""


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    parser = subparsers.add_parser(
        "export",
        help="export an experiment (Revolve's folder layout or a CSV table)",
        description="Export a stored experiment in Revolve's data_fullevolution layout or as one "
        "tidy CSV table with a row per individual.",
        epilog=EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("output", metavar="OUTPUT_DIR")
    parser.add_argument(
        "--format", choices=("revolve", "csv"), default="revolve", help="default: revolve"
    )
    parser.add_argument(
        "--database", default=None, help="database URL (default: OUTPUT_DIR/experiment.sqlite)"
    )
    parser.add_argument(
        "--name", default=None, help="the experiment's name (default: the first in the database)"
    )
    parser.add_argument("-o", "--dest", default=None, metavar="DEST", help="where to write")
    parser.add_argument(
        "--no-images", action="store_true", help="revolve format: skip the body and brain PNGs"
    )
    parser.set_defaults(run=run)
    return parser


def run(args: argparse.Namespace) -> int:
    from ..experiment.export import export

    path = export(
        args.output,
        args.format,
        database=args.database,
        dest=args.dest,
        name=args.name,
        images=not args.no_images,
    )
    print(f"exported to {path}", flush=True)
    return 0
