"""The dashboard's web server (Tornado): pages, a JSON API, SVG plots, robot pictures, and a
proxy to the current replay's web viewer, all on one port.

Routes:

* ``/`` and ``/individual/ID``: the pages (static HTML + JavaScript, no build step); ``/`` is
  the online page (``online.html``) for an experiment with ``online:``;
* ``/api/summary``, ``/api/individuals[?limit=N]``, ``/api/individual/ID``: JSON;
  ``/api/table?sort=KEY&order=asc|desc&offset=N&limit=N[&survivors=1]``: a page of the
  individuals' table ordered in the database (KEY: one of the summary's ``table_keys``;
  missing values last either way, ties by id), of every individual or of the last
  generation's survivors, with the total (``{"total", "offset", "rows"}``);
  ``POST /api/replay/ID`` starts a replay, ``GET /api/replay`` says how it is going;
* ``/plot/fitness.svg``, ``/plot/environments.svg`` (a run with environments),
  ``/plot/measures.svg?m=NAME,...``, ``/body/ID.png``, ``/brain/ID.png``;
* ``/plot/trajectory/ID.svg``: the individual's path over its evaluation window (simulated
  again, in a process of its own) over the experiment's terrain; ``/api/terrain``: that
  terrain (its spec and heights; null for the world's own ground);
* an online run's: ``/plot/fitness_births.svg``, ``/plot/population.svg``;
  ``/api/online/map[?run=R][&t=T][&trail=S]``: run R's arena (default 0) at the last log at or
  before T s (default: the latest), each robot with its trail of the S s before (default 60);
  ``POST /api/online/replay[?run=R][&t=T]``: the arena in 3D from T on (default: from its
  latest snapshot); ``/replay/arena.mp4`` where a video replaces it;
* ``/viewer/...``, ``/model``, ``/ui``, ``/state``: MuJoCo's web viewer of the replay, proxied
  (its page asks for ``/model``, ``/ui`` and ``/state`` at the root); ``/replay/ID.mp4`` where a
  video replaces it. File drops into the viewer (``/drop``) are refused.

A bad parameter is a 400, an unknown run or individual a 404, and a replay from before a run's
first kept snapshot or after its last log a 409, each with a one-line JSON ``{"error": ...}``.

Database reads and drawing run on a small thread pool, so a slow query or plot never stalls
the server. Every response carries the cross-origin isolation headers the viewer's WASM needs
(it is shown in an iframe of the individual's page). Requests naming another host than the one
bound are refused when the server listens on loopback (DNS rebinding), and a replay is only
started by a request carrying the ``X-Revolve`` header, which other sites cannot send.
"""

from __future__ import annotations

import asyncio
import contextlib
import json
import math
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from importlib import resources
from typing import Any, TypeVar

import tornado.httpclient
import tornado.web
import tornado.websocket

from ..errors import RevolveError
from ..simulation.web_viewer import is_loopback
from .data import DashboardData
from .online import DEFAULT_TRAIL, MAX_TRAIL, OnlineData
from .replay import ReplayManager

__all__ = ["make_app"]

_T = TypeVar("_T")
TABLE_PAGE_MOST = 1000  # rows in one /api/table page at most
_STATIC = resources.files("pyrevolve.dashboard") / "static"
_ISOLATION = {
    "Cross-Origin-Opener-Policy": "same-origin",
    "Cross-Origin-Embedder-Policy": "require-corp",
    "Cross-Origin-Resource-Policy": "same-origin",
}


class _Base(tornado.web.RequestHandler):
    """Isolation headers, the host check and the thread pool for every handler."""

    def initialize(self, app: _Context) -> None:
        self.app = app

    def set_default_headers(self) -> None:
        for name, value in _ISOLATION.items():
            self.set_header(name, value)
        self.set_header("X-Content-Type-Options", "nosniff")

    def prepare(self) -> None:
        if self.app.loopback_only and not is_loopback(self.request.host_name.strip("[]")):
            raise tornado.web.HTTPError(403, reason="unknown host")

    async def off_loop(
        self, work: Callable[[], _T], *, drawing: bool = False, simulating: bool = False
    ) -> _T:
        """Run ``work`` on a worker thread: drawing (plots, pictures) on a pool of its own, so
        a page full of robot pictures never delays the JSON or a replay's start, and waiting
        on a simulated path on another (one at a time: each is a process on the run's CPUs)."""
        pool = self.app.simulating if simulating else self.app.drawing if drawing else self.app.pool
        try:
            return await asyncio.get_running_loop().run_in_executor(pool, work)
        except RevolveError as exc:  # e.g. the database went away: say so, keep serving
            raise tornado.web.HTTPError(503, reason=" ".join(str(exc).split())) from None

    def write_json(self, value: Any) -> None:
        self.write_encoded(json.dumps(value, allow_nan=False).encode())

    def write_encoded(self, body: bytes) -> None:
        """``body``, JSON already encoded."""
        self.set_header("Content-Type", "application/json")
        self.set_header("Cache-Control", "no-store")
        self.finish(body)

    def write_error(self, status_code: int, **kwargs: Any) -> None:
        self.set_header("Content-Type", "application/json")
        self.finish(json.dumps({"error": self._reason}))

    def whole(self, name: str, low: int, high: int, default: int | None = None) -> int | None:
        """Query parameter ``name`` as a whole number in ``low``..``high`` (a 400 if it is
        not one; ``default`` when it is absent)."""
        text = self.get_argument(name, None)
        if text is None:
            return default
        if (
            not (text.isascii() and text.isdigit() and len(text) <= 12)
            or not low <= int(text) <= high
        ):
            got = ascii(text[:40])
            raise tornado.web.HTTPError(
                400, reason=f"{name} must be a whole number from {low} to {high}, got {got}"
            )
        return int(text)

    def seconds(self, name: str, high: float, default: float | None = None) -> float | None:
        """Query parameter ``name`` as simulated seconds from 0 to ``high`` (a 400 if not)."""
        text = self.get_argument(name, None)
        if text is None:
            return default
        try:
            value = float(text)
        except ValueError:
            value = math.nan
        if not (math.isfinite(value) and 0 <= value <= high):
            got = ascii(text[:40])
            raise tornado.web.HTTPError(
                400, reason=f"{name} must be a number of seconds from 0 to {high:g}, got {got}"
            )
        return value

    async def simulated(self, individual_id: str) -> int:
        """The id of an individual that was simulated: a 404 if there is no such individual,
        a 409 if it was rejected (never simulated)."""
        number = _id(individual_id)
        found = await self.off_loop(lambda: self.app.data.reader.individual(number))
        if found is None:
            raise tornado.web.HTTPError(404, reason=f"no individual {individual_id}")
        if found.status == "rejected":
            raise tornado.web.HTTPError(
                409, reason=f"individual {number} was never simulated (its parts intersect)"
            )
        return number

    def online(self) -> OnlineData:
        """The online run's views (a 404 for an offline experiment)."""
        online = self.app.data.online
        if online is None:
            raise tornado.web.HTTPError(404, reason="not an online experiment")
        return online

    def run_number(self, online: OnlineData) -> int:
        """The ``run`` parameter: a 400 if it is not a number, a 404 if there is no such run."""
        run = self.whole("run", 0, 10**6, default=0)
        assert run is not None
        if run not in online.runs:
            last = online.runs[-1]
            raise tornado.web.HTTPError(
                404, reason=f"no run {run} (the experiment has runs 0 to {last})"
            )
        return run


class _Context:
    """What the handlers share."""

    def __init__(self, data: DashboardData, replays: ReplayManager, loopback_only: bool) -> None:
        self.data = data
        self.replays = replays
        self.loopback_only = loopback_only
        self.pool = ThreadPoolExecutor(max_workers=2, thread_name_prefix="dashboard-data")
        self.drawing = ThreadPoolExecutor(max_workers=2, thread_name_prefix="dashboard-drawing")
        self.simulating = ThreadPoolExecutor(max_workers=1, thread_name_prefix="dashboard-paths")


class _Page(_Base):
    """One of the two HTML pages (the individual's page reads its id from the URL)."""

    def initialize(self, app: _Context, page: str = "index.html") -> None:  # type: ignore[override]
        super().initialize(app)
        self.page = page

    def get(self, *_: str) -> None:
        page = self.page
        if page == "index.html" and self.app.data.online is not None:
            page = "online.html"
        self.set_header("Content-Type", _content_type(page))
        self.set_header("Cache-Control", "no-cache")
        self.finish((_STATIC / page).read_bytes())


class _Static(_Base):
    def get(self, name: str) -> None:
        if name not in ("dashboard.js", "dashboard.css", "online.js"):
            raise tornado.web.HTTPError(404)
        self.set_header("Content-Type", _content_type(name))
        self.set_header("Cache-Control", "no-cache")
        self.finish((_STATIC / name).read_bytes())


def _content_type(name: str) -> str:
    return {
        ".html": "text/html; charset=utf-8",
        ".js": "text/javascript; charset=utf-8",
        ".css": "text/css; charset=utf-8",
    }[name[name.rindex(".") :]]


class _Summary(_Base):
    async def get(self) -> None:
        """The summary, encoded once per database version (a long run's lists every
        generation's survivors), with the replay's state added."""
        encoded = await self.off_loop(self.app.data.summary_json)
        replay = json.dumps(self.app.replays.state.to_dict(), allow_nan=False).encode()
        self.write_encoded(encoded[:-1] + b', "replay": ' + replay + b"}")


class _Individuals(_Base):
    async def get(self) -> None:
        limit = self.whole("limit", 1, 1_000_000)
        self.write_json(await self.off_loop(lambda: self.app.data.rows(limit)))


class _Table(_Base):
    """A page of the individuals' table, ordered and filtered in the database."""

    async def get(self) -> None:
        data = self.app.data
        if data.online is not None:
            raise tornado.web.HTTPError(404, reason="an online run's table is /api/individuals")
        keys = (await self.off_loop(data.summary))["table_keys"]
        key = self.get_argument("sort", "fitness")
        if key not in keys:
            raise tornado.web.HTTPError(
                400, reason=f"sort must be one of {', '.join(keys)}, got {key[:40]!a}"
            )
        order = self.get_argument("order", "desc")
        if order not in ("asc", "desc"):
            raise tornado.web.HTTPError(
                400, reason=f"order must be asc or desc, got {order[:40]!a}"
            )
        offset = self.whole("offset", 0, 10**9, default=0)
        limit = self.whole("limit", 1, TABLE_PAGE_MOST, default=100)
        survivors = self.whole("survivors", 0, 1, default=0)
        assert offset is not None and limit is not None
        page = await self.off_loop(
            lambda: data.page(key, order == "desc", offset, limit, bool(survivors))
        )
        self.write_json(page)


def _id(text: str) -> int:
    """An individual's id from the URL (a 404 past what a database's integers hold)."""
    if len(text) > 18:
        raise tornado.web.HTTPError(404, reason=f"no individual {text[:40]}")
    return int(text)


class _Individual(_Base):
    async def get(self, individual_id: str) -> None:
        number = _id(individual_id)
        found = await self.off_loop(lambda: self.app.data.individual(number))
        if found is None:
            raise tornado.web.HTTPError(404, reason=f"no individual {individual_id}")
        self.write_json(found)


class _Plot(_Base):
    async def get(self, name: str) -> None:
        data = self.app.data
        if name == "fitness_births":
            svg = await self.off_loop(self.online().fitness_births_svg, drawing=True)
        elif name == "population":
            svg = await self.off_loop(self.online().population_svg, drawing=True)
        elif name == "fitness":
            svg = await self.off_loop(data.fitness_svg, drawing=True)
        elif name == "environments":
            svg = await self.off_loop(data.environments_svg, drawing=True)
        elif name == "qd":
            svg = await self.off_loop(data.qd_svg, drawing=True)
        else:
            chosen = [m for m in self.get_argument("m", "").split(",") if m]
            svg = await self.off_loop(lambda: data.measures_svg(chosen), drawing=True)
        self.set_header("Content-Type", "image/svg+xml")
        self.set_header("Cache-Control", "no-cache")
        self.finish(svg)


class _Archive(_Base):
    async def get(self) -> None:
        self.write_json({"archive": await self.off_loop(self.app.data.archive)})


class _Picture(_Base):
    async def get(self, kind: str, individual_id: str) -> None:
        number = _id(individual_id)
        png = await self.off_loop(lambda: self.app.data.picture(kind, number), drawing=True)
        if png is None:
            raise tornado.web.HTTPError(404, reason=f"no individual {individual_id}")
        self.set_header("Content-Type", "image/png")
        self.set_header("Cache-Control", "max-age=3600")  # a stored robot never changes
        self.finish(png)


class _Replay(_Base):
    def get(self) -> None:
        self.write_json(self.app.replays.state.to_dict())

    async def post(self, individual_id: str) -> None:
        if self.request.headers.get("X-Revolve") != "1":
            raise tornado.web.HTTPError(403, reason="replays are started from the dashboard")
        number = await self.simulated(individual_id)
        state = await self.off_loop(lambda: self.app.replays.start(number))
        self.write_json(state.to_dict())


class _Trajectory(_Base):
    """An individual's path over the experiment's terrain (an online run's robots have
    their trails on the arena map instead)."""

    async def get(self, individual_id: str) -> None:
        if self.app.data.online is not None:
            raise tornado.web.HTTPError(404, reason="an online run's trails are on its map")
        number = await self.simulated(individual_id)
        rows = await self.off_loop(lambda: self.app.replays.trajectory(number), simulating=True)
        svg = await self.off_loop(lambda: self.app.data.trajectory_svg(number, rows), drawing=True)
        self.set_header("Content-Type", "image/svg+xml")
        self.set_header("Cache-Control", "max-age=3600")  # a stored robot walks the same way
        self.finish(svg)


class _Terrain(_Base):
    async def get(self) -> None:
        self.write_json(await self.off_loop(self.app.data.terrain))


class _ArenaMap(_Base):
    """A run's arena at a logged moment: every living robot's position and trail."""

    async def get(self) -> None:
        online = self.online()
        run = self.run_number(online)
        time = self.seconds("t", 1e9)
        trail = self.seconds("trail", MAX_TRAIL, default=DEFAULT_TRAIL)
        assert trail is not None
        self.write_json(await self.off_loop(lambda: online.map(run, time, trail)))


class _ArenaReplay(_Base):
    """``POST``: a run's arena in 3D from ``t`` on (default: its latest snapshot)."""

    async def post(self) -> None:
        if self.request.headers.get("X-Revolve") != "1":
            raise tornado.web.HTTPError(403, reason="replays are started from the dashboard")
        online = self.online()
        run = self.run_number(online)
        time = self.seconds("t", 1e9)
        kept = await self.off_loop(lambda: online.snapshot_times(run))
        if not kept:
            raise tornado.web.HTTPError(
                409, reason=f"run {run} has kept no snapshot yet (one every "
                f"{online.settings.snapshot_interval:g} s of simulated time)"
            )  # fmt: skip
        if time is not None:
            if time < kept[0] - 1e-6:
                raise tornado.web.HTTPError(
                    409, reason=f"run {run}'s first kept snapshot is at t = {kept[0]:.1f} s: "
                    "a 3D replay starts from one, so from there on"
                )  # fmt: skip
            summary = await self.off_loop(online.summary)
            last = summary["online"]["runs"][run]["last_log"] or 0.0
            if time > max(last, kept[-1]) + 1e-6:
                raise tornado.web.HTTPError(
                    409, reason=f"t = {time:g} s is after run {run}'s last log "
                    f"(t = {max(last, kept[-1]):.1f} s)"
                )  # fmt: skip
        state = await self.off_loop(lambda: self.app.replays.start_arena(run, time))
        self.write_json(state.to_dict())


class _ArenaVideo(_Base):
    def get(self) -> None:
        video = self.app.replays.arena_video()
        if video is None:
            raise tornado.web.HTTPError(404, reason="no video of an arena")
        self.set_header("Content-Type", "video/mp4")
        self.finish(video.read_bytes())


class _Video(_Base):
    def get(self, individual_id: str) -> None:
        video = self.app.replays.video(_id(individual_id))
        if video is None:
            raise tornado.web.HTTPError(404, reason="no video of that individual")
        self.set_header("Content-Type", "video/mp4")
        self.finish(video.read_bytes())


class _ViewerHttp(_Base):
    """The replay's web viewer page, its files and ``/model``, fetched from the replay."""

    async def get(self, path: str = "model") -> None:
        backend = self.app.replays.state.backend
        if backend is None:
            raise tornado.web.HTTPError(503, reason="no replay is running")
        query = f"?{self.request.query}" if self.request.query else ""
        response = await tornado.httpclient.AsyncHTTPClient().fetch(
            f"{backend}/{path}{query}", raise_error=False, request_timeout=120
        )
        if response.code == 599:
            raise tornado.web.HTTPError(502, reason="the replay does not answer")
        self.set_status(response.code)
        for name in ("Content-Type", "Cache-Control"):
            if name in response.headers:
                self.set_header(name, response.headers[name])
        self.finish(response.body or b"")


class _ViewerSocket(tornado.websocket.WebSocketHandler):
    """``/ui`` and ``/state``: a websocket to the replay's, messages passed both ways."""

    def initialize(self, app: _Context) -> None:
        self.app = app
        self.upstream: tornado.websocket.WebSocketClientConnection | None = None
        self.pump: asyncio.Future[None] | None = None
        self.closed = False

    async def open(self, path: str) -> None:
        backend = self.app.replays.state.backend
        if backend is None:
            self.close(1013, "no replay is running")
            return
        query = f"?{self.request.query}" if self.request.query else ""
        url = f"ws{backend.removeprefix('http')}/{path}{query}"
        try:
            self.upstream = await tornado.websocket.websocket_connect(
                url, max_message_size=256 * 1024 * 1024
            )
        except OSError:
            self.close(1011, "the replay does not answer")
            return
        self.pump = asyncio.ensure_future(self._pump())

    async def _pump(self) -> None:
        assert self.upstream is not None
        while not self.closed:
            message = await self.upstream.read_message()
            if message is None:
                break
            try:
                await self.write_message(message, binary=isinstance(message, bytes))
            except tornado.websocket.WebSocketClosedError:
                break
        if not self.closed:
            self.close()

    async def on_message(self, message: str | bytes) -> None:
        if self.upstream is not None:
            await self.upstream.write_message(message, binary=isinstance(message, bytes))

    def on_close(self) -> None:
        self.closed = True
        if self.upstream is not None:
            self.upstream.close()

    def set_default_headers(self) -> None:
        for name, value in _ISOLATION.items():
            self.set_header(name, value)


def make_app(
    data: DashboardData, replays: ReplayManager, *, loopback_only: bool = True
) -> tornado.web.Application:
    """The dashboard application; ``loopback_only`` refuses requests for other host names."""
    context = _Context(data, replays, loopback_only)
    args = {"app": context}
    app = tornado.web.Application(
        [
            (r"/", _Page, args),
            (r"/individual/(\d+)", _Page, {**args, "page": "individual.html"}),
            (r"/static/([\w.]+)", _Static, args),
            (r"/api/summary", _Summary, args),
            (r"/api/individuals", _Individuals, args),
            (r"/api/table", _Table, args),
            (r"/api/individual/(\d+)", _Individual, args),
            (r"/api/archive", _Archive, args),
            (r"/api/replay", _Replay, args),
            (r"/api/replay/(\d+)", _Replay, args),
            (
                r"/plot/(fitness|environments|qd|measures|fitness_births|population)\.svg",
                _Plot,
                args,
            ),
            (r"/(body|brain)/(\d+)\.png", _Picture, args),
            (r"/plot/trajectory/(\d+)\.svg", _Trajectory, args),
            (r"/api/terrain", _Terrain, args),
            (r"/replay/(\d+)\.mp4", _Video, args),
            (r"/replay/arena\.mp4", _ArenaVideo, args),
            (r"/api/online/map", _ArenaMap, args),
            (r"/api/online/replay", _ArenaReplay, args),
            (r"/viewer/(.*)", _ViewerHttp, args),
            (r"/model", _ViewerHttp, args),
            (r"/(ui|state)", _ViewerSocket, args),
        ],
        default_handler_class=_NotFound,
        default_handler_args=args,
        websocket_max_message_size=64 * 1024 * 1024,
    )
    app.settings["context"] = context
    context.drawing.submit(_warm, data)
    return app


def _warm(data: DashboardData) -> None:
    """The first page's summary and plots, made while no browser waits (`DashboardData.warm`);
    a database that cannot be read is the requests' to report."""
    with contextlib.suppress(RevolveError):
        data.warm()


class _NotFound(_Base):
    def prepare(self) -> None:
        raise tornado.web.HTTPError(404, reason="not found")
