"""``revolve dashboard OUTPUT_DIR``: a live experiment in the browser.

The page shows fitness over generations, the distributions of the morphological measures, a
sortable table of every individual with its body, each individual's ancestry and path over the
experiment's terrain, and replays any individual in MuJoCo's web viewer, updating while
``revolve evolve`` runs. An online run's page
(`pyrevolve.dashboard.online`) shows its population, births and deaths over time, fitness
against births and a map of each arena at any logged moment, and replays an arena in 3D from
any moment after its first kept snapshot. The database is only read
(`pyrevolve.experiment.reader`), so the experiment never waits on the dashboard.
"""

from __future__ import annotations

import asyncio
import contextlib
import os
import signal
import tempfile
from collections.abc import Callable
from pathlib import Path

__all__ = ["serve_dashboard"]

_NICENESS = 10


async def _watch_parent(stop: asyncio.Event, parent: int) -> None:
    """Set ``stop`` once this process's parent (``parent``, read at start: it may be gone by
    the time this runs) has gone (checked every second)."""
    while os.getppid() == parent:
        await asyncio.sleep(1.0)
    stop.set()


def serve_dashboard(
    output_dir: str | Path,
    *,
    database: str | None = None,
    name: str | None = None,
    host: str = "127.0.0.1",
    port: int = 8000,
    on_listening: Callable[[str, int], None] = lambda url, port: None,
    exit_with_parent: bool = False,
) -> None:
    """Serve the dashboard of the experiment in ``output_dir`` (or at ``database``) until
    Ctrl-C or SIGTERM (or, with ``exit_with_parent``, until the process that started this one
    ends). Raises RevolveError (no experiment, or the port is taken) before serving."""
    import tornado.httpserver
    import tornado.netutil

    from ..errors import RevolveError
    from ..experiment.reader import ExperimentReader
    from ..simulation.web_viewer import is_loopback, url_for
    from .data import DashboardData
    from .replay import ReplayManager
    from .server import make_app

    parent = os.getppid()  # before the URL is printed: the parent waits for it
    # the experiment comes first: where they share cores, the dashboard (and the replays it
    # starts) gets the CPU the run leaves (bench/dashboard_load.py)
    with contextlib.suppress(OSError):
        os.nice(_NICENESS)
    reader = ExperimentReader(output_dir, database=database, name=name)
    try:
        sockets = tornado.netutil.bind_sockets(port, address=None if host in ("", "*") else host)
    except OSError as exc:
        reader.close()
        raise RevolveError(f"cannot listen on {host}:{port}: {exc.strerror or exc}") from None
    with tempfile.TemporaryDirectory(prefix="revolve-dashboard-") as scratch:
        replays = ReplayManager(Path(output_dir), database, Path(scratch), name=reader.name)
        app = make_app(
            DashboardData(reader, Path(scratch), Path(output_dir)),
            replays,
            loopback_only=is_loopback(host),
        )

        async def main() -> None:
            server = tornado.httpserver.HTTPServer(app)
            server.add_sockets(sockets)
            bound = sockets[0].getsockname()[1]
            stop = asyncio.Event()
            loop = asyncio.get_running_loop()
            for sig in (signal.SIGINT, signal.SIGTERM):
                loop.add_signal_handler(sig, stop.set)
            on_listening(url_for(host, bound), bound)
            watch = asyncio.ensure_future(_watch_parent(stop, parent)) if exit_with_parent else None
            try:
                await stop.wait()
            finally:
                server.stop()
                if watch is not None:
                    watch.cancel()

        try:
            asyncio.run(main())
        finally:
            replays.close()
            reader.close()
