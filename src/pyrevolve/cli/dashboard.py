"""``revolve dashboard OUTPUT_DIR``: watch an experiment in the browser while it runs."""

from __future__ import annotations

import argparse
import os
from typing import Any

from ._common import EXIT_OK, port_number, warning

__all__ = ["add_parser", "run"]

DESCRIPTION = """\
Serve a dashboard of the experiment stored in OUTPUT_DIR (its experiment.sqlite, or the
database --database names): fitness over generations, the morphological measures of each
generation, a sortable table of every individual with its body, each individual's ancestry,
and a replay of any individual in MuJoCo's web viewer. It updates while 'revolve evolve' runs,
and only reads the database: the experiment never waits on it."""

EPILOG = """\
It listens on 127.0.0.1 (this machine only). To watch a run on a remote machine, tunnel the
port: ssh -N -L 8000:127.0.0.1:8000 USER@HOST, then open http://localhost:8000/ there.
--host 0.0.0.0 serves every interface instead; there is no authentication.

exit status: 0 stopped with Ctrl-C, 2 no experiment there, or the port is taken"""


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    parser = subparsers.add_parser(
        "dashboard",
        help="watch an experiment live in the browser",
        description=DESCRIPTION,
        epilog=EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("output", metavar="OUTPUT_DIR", help="the experiment's output folder")
    parser.add_argument(
        "--database",
        metavar="URL",
        default=os.environ.get("REVOLVE_DATABASE"),
        help="database URL, e.g. postgresql+psycopg://user@host/db (default: $REVOLVE_DATABASE, "
        "else OUTPUT_DIR/experiment.sqlite)",
    )
    parser.add_argument(
        "--name", metavar="NAME", help="which experiment, if the database holds several"
    )
    parser.add_argument(
        "--host", default="127.0.0.1", help="address to listen on (default 127.0.0.1)"
    )
    parser.add_argument(
        "--port", type=port_number, default=8000, help="port (default 8000; 0: any free one)"
    )
    parser.add_argument(
        "--exit-with-parent", action="store_true", help=argparse.SUPPRESS
    )  # revolve evolve --dashboard: stop when the run's process is gone
    parser.set_defaults(run=run)
    return parser


def run(args: argparse.Namespace) -> int:
    from ..dashboard import serve_dashboard
    from ..simulation.web_viewer import is_loopback, tunnel_hint

    def listening(url: str, port: int) -> None:
        print(f"dashboard: {url} (Ctrl-C to stop)", flush=True)
        if is_loopback(args.host):
            print(f"  {tunnel_hint(port)}", flush=True)
        else:
            warning(f"the dashboard listens on {args.host} without authentication")

    serve_dashboard(
        args.output,
        database=args.database,
        name=args.name,
        host=args.host,
        port=args.port,
        on_listening=listening,
        exit_with_parent=args.exit_with_parent,
    )
    return EXIT_OK
