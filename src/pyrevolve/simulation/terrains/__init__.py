"""Generated, seeded terrains: Revolve2's crater, rugged and bowl heightmaps, plus steps and a
tilted plane, as SDF heightmaps that our compiler turns into MuJoCo heightfields.

A terrain is a `TerrainSpec` (``simulation: {terrain: {type: crater, seed: 3, ...}}`` in an
experiment, ``--terrain crater,seed=3`` on the command line). `heightfield` computes its
heights; `with_terrain` puts it in place of a world's ground plane; `write_world` writes it as
an SDF world (16-bit PNG + ``<heightmap>``) that Gazebo and our SDF reader both load.

Revolve2 1.2.4 (``revolve2/standards/terrains.py``) is the reference: with seed 0 the crater,
rugged and bowl heights equal its ``crater()``, ``rugged_heightmap`` and ``bowl_heightmap``
bit for bit (golden data under tests/data/revolve2_golden/terrains/). Two differences, on
purpose: ``size`` is the full extent of the ground in metres (Revolve2's MuJoCo conversion
passes it as MuJoCo's half-sizes, so its ``crater((20, 20), ...)`` spans 40 x 40 m), and its
heights array's first axis runs along x, as Revolve2 sizes it (``num_edges[0]`` from
``size[0]``).
"""

from __future__ import annotations

import functools
import hashlib
import json
import math
import os
import tempfile
import threading
from collections.abc import Mapping
from dataclasses import asdict, dataclass, fields, replace
from pathlib import Path
from typing import Any

import numpy as np

from ...errors import RevolveError
from ...SDF import elements as E
from ...SDF.math import Vector3
from .perlin import pnoise2

__all__ = [
    "TERRAIN_TYPES",
    "Heightfield",
    "TerrainError",
    "TerrainSpec",
    "cached_heightfield",
    "ground_height",
    "heightfield",
    "parse_terrain",
    "terrain_model",
    "with_terrain",
    "write_world",
]

TERRAIN_TYPES = ("flat", "crater", "rugged", "bowl", "steps", "tilted")
NUM_EDGES = 100  # grid points per metre at granularity 1 (Revolve2's NUM_EDGES)
_C1 = 4.0  # Revolve2's rugged_heightmap constant


class TerrainError(RevolveError, ValueError):
    """A terrain specification that names an unknown type or key, or an impossible value."""


@dataclass(frozen=True)
class TerrainSpec:
    """One generated terrain. Which keys apply depends on ``type``:

    * all but flat: ``size`` (x, y extent, m), ``granularity`` (Revolve2's
      ``granularity_multiplier``: 100 grid points per metre times this);
    * crater / rugged / bowl: ``ruggedness`` (noise amplitude, m), ``curviness`` (bowl
      depth: the rim's height, m), and the Perlin settings ``density``, ``octaves``,
      ``persistence``, ``lacunarity``; rugged is a crater with no bowl (curviness 0), bowl one
      with no noise (ruggedness 0);
    * steps: square blocks ``step_width`` m wide, each of a height drawn in
      [0, ``step_height``] m;
    * tilted: a plane rising ``angle`` degrees towards ``direction`` (degrees from +x).

    ``seed`` picks the noise's permutation table (0: Perlin's, as Revolve2) and the steps'
    heights; the same seed gives the same terrain.
    """

    type: str = "flat"
    seed: int = 0
    size: tuple[float, float] = (20.0, 20.0)
    granularity: float = 1.0
    ruggedness: float | None = None  # None: the type's default
    curviness: float | None = None
    density: float = 1.5  # Revolve2's crater uses rugged_heightmap(density=1.5)
    octaves: int = 10
    persistence: float = 0.5
    lacunarity: float = 2.0
    step_width: float = 0.5
    step_height: float = 0.05
    angle: float = 5.0
    direction: float = 0.0

    @property
    def label(self) -> str:
        """A short description for captions: ``crater terrain (seed 3, 20 × 20 m)``."""
        if self.type == "flat":
            return "flat ground"
        return f"{self.type} terrain (seed {self.seed}, {self.size[0]:g} × {self.size[1]:g} m)"

    @property
    def noise(self) -> tuple[float, float]:
        """(ruggedness, curviness) as the type uses them."""
        defaults = {"crater": (0.13, 0.1), "rugged": (0.13, 0.0), "bowl": (0.0, 0.1)}
        r0, c0 = defaults.get(self.type, (0.0, 0.0))
        r = r0 if self.ruggedness is None else self.ruggedness
        c = c0 if self.curviness is None else self.curviness
        return (0.0 if self.type == "bowl" else r), (0.0 if self.type == "rugged" else c)


_KEYS = {f.name: f for f in fields(TerrainSpec)}
_FLOATS = {"granularity", "ruggedness", "curviness", "density", "persistence", "lacunarity"}
_FLOATS |= {"step_width", "step_height", "angle", "direction"}


def parse_terrain(value: Any, where: str = "terrain") -> TerrainSpec | None:
    """A `TerrainSpec` from a mapping (``{type: crater, seed: 3}``), or from text: a type with
    ``key=value`` items (``crater,seed=3,size=10x10``) or a YAML/JSON mapping
    (``{type: crater, seed: 3}``). None (or ``none``) gives None: the world's own ground.
    Errors name ``where.key``."""
    if value is None:
        return None
    if isinstance(value, TerrainSpec):
        return value
    if isinstance(value, str):
        value = _from_text(value, where)
        if value is None:
            return None
    if not isinstance(value, Mapping):
        raise TerrainError(f"{where}: expected a mapping or text, got {type(value).__name__}")
    values: dict[str, Any] = {}
    for key, item in value.items():
        if key not in _KEYS:
            raise TerrainError(f"{where}.{key}: unknown key (known: {', '.join(sorted(_KEYS))})")
        values[key] = _typed(key, item, f"{where}.{key}")
    spec = TerrainSpec(**values)
    _check(spec, where)
    return spec


def _from_text(text: str, where: str) -> Mapping[str, Any] | None:
    import yaml

    text = text.strip()
    if text.lower() in ("", "none"):
        return None
    if text.startswith("{"):
        try:
            data = yaml.safe_load(text)
        except yaml.YAMLError as exc:
            raise TerrainError(f"{where}: malformed mapping {text!r}: {exc}") from None
        return data
    head, *items = [part.strip() for part in text.split(",")]
    data: dict[str, Any] = {"type": head}
    for item in items:
        key, sep, raw = item.partition("=")
        if not sep or not key.strip():
            raise TerrainError(f"{where}: expected KEY=VALUE, got {item!r}")
        key = key.strip()
        if key == "size":
            data[key] = [_number(p, f"{where}.size") for p in raw.lower().split("x")]
        elif key in ("seed", "octaves"):
            try:
                data[key] = int(raw)
            except ValueError:
                raise TerrainError(f"{where}.{key}: expected an integer, got {raw!r}") from None
        else:
            data[key] = raw.strip() if key == "type" else _number(raw, f"{where}.{key}")
    return data


def _number(text: str, where: str) -> float:
    try:
        return float(text)
    except ValueError:
        raise TerrainError(f"{where}: expected a number, got {text!r}") from None


def _typed(key: str, value: Any, where: str) -> Any:
    if key == "type":
        if not isinstance(value, str):
            raise TerrainError(f"{where}: expected text, got {value!r}")
        return value
    if key in ("seed", "octaves"):
        if isinstance(value, bool) or not isinstance(value, int):
            raise TerrainError(f"{where}: expected an integer, got {value!r}")
        return value
    if key == "size":
        if isinstance(value, int | float) and not isinstance(value, bool):
            value = [value, value]
        if not isinstance(value, list | tuple) or len(value) != 2:
            raise TerrainError(f"{where}: expected [x, y] in metres, got {value!r}")
        return tuple(_typed("granularity", v, where) for v in value)
    if value is None and key in ("ruggedness", "curviness"):
        return None
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise TerrainError(f"{where}: expected a number, got {value!r}")
    return float(value)


def _check(spec: TerrainSpec, where: str) -> None:
    r, c = spec.noise
    checks = [
        (
            spec.type in TERRAIN_TYPES,
            f"{where}.type: unknown {spec.type!r} (one of {', '.join(TERRAIN_TYPES)})",
        ),
        (spec.seed >= 0, f"{where}.seed: must not be negative, got {spec.seed}"),
        (min(spec.size) > 0, f"{where}.size: must be positive, got {list(spec.size)}"),
        (spec.granularity > 0, f"{where}.granularity: must be positive"),
        (r >= 0 and c >= 0, f"{where}: ruggedness and curviness must not be negative"),
        (spec.octaves >= 1, f"{where}.octaves: must be at least 1, got {spec.octaves}"),
        (spec.density > 0 and spec.lacunarity > 0, f"{where}: density, lacunarity must be > 0"),
        (spec.step_width > 0 and spec.step_height >= 0, f"{where}: bad step_width/step_height"),
        (-80.0 <= spec.angle <= 80.0, f"{where}.angle: must be within ±80 degrees"),
    ]
    for ok, message in checks:
        if not ok:
            raise TerrainError(message)
    if spec.type != "flat" and min(_num_edges(spec)) < 2:
        raise TerrainError(f"{where}: size × granularity gives fewer than 2 grid points")


# --- heights ----------------------------------------------------------------------------------


@dataclass(frozen=True)
class Heightfield:
    """A terrain's heights as Revolve2's ``GeometryHeightmap`` holds them: ``heights`` (first
    axis along x) in units of ``size[2]`` metres, over ``size[0]`` x ``size[1]`` metres."""

    heights: np.ndarray
    size: tuple[float, float, float]
    base_thickness: float

    @property
    def elevation(self) -> np.ndarray:
        """Heights in metres, ``[i, j]`` at x = −size/2 + i·dx, y = −size/2 + j·dy."""
        return self.heights * self.size[2]

    def height_at(self, x: float, y: float) -> float:
        """The ground's height (m) at (x, y), interpolated bilinearly between grid points."""
        e = self.elevation
        n0, n1 = e.shape
        u = np.clip((x / self.size[0] + 0.5) * (n0 - 1), 0, n0 - 1)
        v = np.clip((y / self.size[1] + 0.5) * (n1 - 1), 0, n1 - 1)
        i, j = min(int(u), n0 - 2), min(int(v), n1 - 2)
        fu, fv = u - i, v - j
        low = e[i, j] * (1 - fu) + e[i + 1, j] * fu
        high = e[i, j + 1] * (1 - fu) + e[i + 1, j + 1] * fu
        return float(low * (1 - fv) + high * fv)

    def coordinates(self) -> tuple[np.ndarray, np.ndarray]:
        """The grid points' x and y (m): ``elevation[i, j]`` is the height at (x_i, y_j)."""
        n0, n1 = self.heights.shape
        xs = (np.arange(n0) / (n0 - 1) - 0.5) * self.size[0]
        ys = (np.arange(n1) / (n1 - 1) - 0.5) * self.size[1]
        return xs, ys

    def max_height_in(self, x0: float, x1: float, y0: float, y1: float) -> float:
        """The highest grid point in the rectangle (or the height at its middle)."""
        e = self.elevation
        xs, ys = self.coordinates()
        inside = e[np.ix_((xs >= x0) & (xs <= x1), (ys >= y0) & (ys <= y1))]
        middle = self.height_at((x0 + x1) / 2, (y0 + y1) / 2)
        return max(float(inside.max()), middle) if inside.size else middle

    def sampled(
        self, most: int, window: tuple[float, float, float, float] | None = None
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Every k-th grid point's x, y and elevation (m, ``[i, j]`` at (x_i, y_j)) over
        ``window`` (x0, x1, y0, y1; default: the whole terrain; the points just beyond its
        edges kept), k the smallest that gives at most ``most`` points a side: for drawing
        it. Empty arrays where the window misses the terrain."""
        xs, ys = self.coordinates()
        x0, x1, y0, y1 = (xs[0], xs[-1], ys[0], ys[-1]) if window is None else window
        if x1 < xs[0] or x0 > xs[-1] or y1 < ys[0] or y0 > ys[-1]:
            return np.zeros(0), np.zeros(0), np.zeros((0, 0))

        def span(points: np.ndarray, low: float, high: float) -> np.ndarray:
            first = max(0, int(np.searchsorted(points, low, side="right")) - 1)
            last = min(points.size, int(np.searchsorted(points, high, side="left")) + 1)
            return np.arange(first, last)

        i, j = span(xs, x0, x1), span(ys, y0, y1)
        step = max(1, -(-max(i.size, j.size) // max(1, most)))  # ceiling division
        i, j = i[::step], j[::step]
        return xs[i], ys[j], self.heights[np.ix_(i, j)] * self.size[2]


def _num_edges(spec: TerrainSpec) -> tuple[int, int]:
    return (
        int(NUM_EDGES * spec.size[0] * spec.granularity),
        int(NUM_EDGES * spec.size[1] * spec.granularity),
    )


def rugged_heightmap(
    size: tuple[float, float],
    num_edges: tuple[int, int],
    density: float = 1.0,
    *,
    seed: int = 0,
    octaves: int = 10,
    persistence: float = 0.5,
    lacunarity: float = 2.0,
) -> np.ndarray:
    """Revolve2's ``rugged_heightmap`` (Perlin noise in about [−1, 1]), seeded."""
    n0, n1 = num_edges
    y, x = np.meshgrid(np.arange(n0, dtype=float), np.arange(n1, dtype=float), indexing="ij")
    return pnoise2(
        x / n0 * _C1 * size[0] * density,
        y / n1 * _C1 * size[1] * density,
        octaves,
        persistence,
        lacunarity,
        seed=seed,
    )


def bowl_heightmap(num_edges: tuple[int, int]) -> np.ndarray:
    """Revolve2's ``bowl_heightmap``: 0 in the middle, 1 at the rim, 0 outside the circle."""
    n0, n1 = num_edges
    y, x = np.meshgrid(np.arange(n0, dtype=float), np.arange(n1, dtype=float), indexing="ij")
    r2 = (x / n0 * 2.0 - 1.0) ** 2 + (y / n1 * 2.0 - 1.0) ** 2
    return np.where(np.sqrt(r2) <= 1.0, r2, 0.0)


def heightfield(spec: TerrainSpec) -> Heightfield | None:
    """The heights of ``spec``; None for flat (the world's plane stays)."""
    if spec.type == "flat":
        return None
    sx, sy = spec.size
    edges = _num_edges(spec)
    if spec.type in ("crater", "rugged", "bowl"):  # Revolve2's crater()
        r, c = spec.noise
        peak = r + c
        if peak == 0.0:
            return Heightfield(np.zeros(edges), (sx, sy, 1.0), 0.1 + r)
        rugged = (
            rugged_heightmap(
                spec.size,
                edges,
                spec.density,
                seed=spec.seed,
                octaves=spec.octaves,
                persistence=spec.persistence,
                lacunarity=spec.lacunarity,
            )
            if r
            else 0.0
        )
        bowl = bowl_heightmap(edges) if c else 0.0
        heights = (r * rugged + c * bowl) / (r + c)
        return Heightfield(np.broadcast_to(heights, edges).copy(), (sx, sy, peak), 0.1 + r)
    xs = (np.arange(edges[0]) / (edges[0] - 1) - 0.5) * sx
    ys = (np.arange(edges[1]) / (edges[1] - 1) - 0.5) * sy
    x, y = np.meshgrid(xs, ys, indexing="ij")
    if spec.type == "steps":
        w = spec.step_width
        blocks = (math.ceil(sx / w) + 1, math.ceil(sy / w) + 1)
        tops = np.random.default_rng(spec.seed).uniform(0.0, 1.0, blocks)
        i = np.clip(np.floor((x + sx / 2) / w).astype(int), 0, blocks[0] - 1)
        j = np.clip(np.floor((y + sy / 2) / w).astype(int), 0, blocks[1] - 1)
        peak = spec.step_height or 1.0
        return Heightfield(tops[i, j] * (spec.step_height / peak), (sx, sy, peak), 0.1)
    # tilted
    slope = math.tan(math.radians(spec.angle))
    d = math.radians(spec.direction)
    rise = slope * (x * math.cos(d) + y * math.sin(d))
    return Heightfield(rise, (sx, sy, 1.0), 0.1)


# --- SDF --------------------------------------------------------------------------------------


def _image(field: Heightfield) -> tuple[np.ndarray, float, float]:
    """The heights as an image in [0, 1] (first row the +y edge, columns along +x, as SDF
    heightmaps are laid out), with the lowest height and the span in metres."""
    e = field.elevation
    low, high = float(e.min()), float(e.max())
    span = high - low
    image = (e - low) / span if span > 0 else np.zeros_like(e)
    return np.flipud(image.T), low, span


def _write_png(image: np.ndarray, path: Path) -> None:
    import imageio.v3 as iio

    iio.imwrite(path, np.round(image * 65535).astype(np.uint16))


def _cache_file(spec: TerrainSpec) -> tuple[Path, float, float]:
    """The terrain's exact heights (``.npy``, image layout) with its lowest height and span
    (m, in a ``.json`` beside it), generated once per machine and spec."""
    key = hashlib.sha256(json.dumps(asdict(spec), sort_keys=True).encode()).hexdigest()[:16]
    folder = Path(os.environ.get("PYREVOLVE_TERRAIN_CACHE") or tempfile.gettempdir())
    path = folder / "pyrevolve-terrains" / f"{spec.type}-{key}.npy"
    meta = path.with_suffix(".json")
    if not (path.exists() and meta.exists()):
        path.parent.mkdir(parents=True, exist_ok=True)
        field = heightfield(spec)
        assert field is not None
        image, low, span = _image(field)
        part = f".{os.getpid()}.{threading.get_ident()}.part"  # one per worker and thread
        np.save(path.with_suffix(part + ".npy"), image)
        meta.with_suffix(part).write_text(json.dumps({"low": low, "span": span, **asdict(spec)}))
        os.replace(path.with_suffix(part + ".npy"), path)  # atomic: workers may race
        os.replace(meta.with_suffix(part), meta)
    data = json.loads(meta.read_text())
    return path, float(data["low"]), float(data["span"])


@functools.lru_cache(maxsize=4)
def _cached_elevation(spec: TerrainSpec) -> np.ndarray:
    path, low, span = _cache_file(spec)
    elevation = np.flipud(np.load(path)).T * span + low
    elevation.setflags(write=False)  # shared by every caller
    return elevation


def cached_heightfield(spec: TerrainSpec | None) -> Heightfield | None:
    """The terrain's heights from the terrain cache (generated there once), in metres
    (``size[2]`` is 1), as the simulation uses them; None for no terrain or a flat one. For
    what reads a stored experiment's terrain again: placements, plots, the dashboard."""
    if spec is None or spec.type == "flat":
        return None
    return Heightfield(_cached_elevation(spec), (spec.size[0], spec.size[1], 1.0), 0.0)


def ground_height(spec: TerrainSpec | None, x0: float, x1: float, y0: float, y1: float) -> float:
    """The terrain's highest point over the rectangle [x0, x1] x [y0, y1] (m; 0 when flat):
    what a robot put there must clear."""
    field = cached_heightfield(spec)
    return 0.0 if field is None else field.max_height_in(x0, x1, y0, y1)


def terrain_model(
    spec: TerrainSpec,
    *,
    name: str = "terrain",
    surface: E.Surface | None = None,
    uri: str | None = None,
    field: Heightfield | None = None,
) -> E.Model:
    """A static model holding the terrain as a heightmap collision and visual. Without
    ``uri``, the heights come from an exact ``.npy`` in the terrain cache (for simulation);
    `write_world` writes a PNG instead (of ``field``, the terrain's heights, when given)."""
    if spec.type == "flat":
        raise TerrainError("a flat terrain is the world's ground plane, not a heightmap")
    source_dir = ""
    if uri is None:
        path, low, span = _cache_file(spec)
        uri, source_dir = path.name, str(path.parent)
    else:
        field = field or heightfield(spec)
        assert field is not None
        _, low, span = _image(field)
    size = Vector3(spec.size[0], spec.size[1], span if span > 0 else 1e-6)
    geometry = E.Heightmap(uri, size, Vector3(0.0, 0.0, low))
    collision = E.Collision("collision", geometry, surface=surface or E.Surface())
    visual = E.Visual("visual", geometry, cast_shadows=False)
    link = E.Link("link", collisions=(collision,), visuals=(visual,))
    return E.Model(name, static=True, links=(link,), source_dir=source_dir)


def _is_ground(model: E.Model) -> bool:
    collisions = [c for link in model.links for c in link.collisions]
    return (
        model.static
        and bool(collisions)
        and all(isinstance(c.geometry, E.Plane) for c in collisions)
    )


def with_terrain(world: E.World, spec: TerrainSpec | None) -> E.World:
    """``world`` with its ground plane (a static model whose collisions are all planes, such
    as tol_ground) replaced by the terrain, which keeps the ground's name, pose and contact
    surface; without such a model the terrain is added as ``terrain``. Flat: unchanged."""
    if spec is None or spec.type == "flat":
        return world
    models = list(world.models)
    for k, model in enumerate(models):
        if _is_ground(model):
            surface = model.links[0].collisions[0].surface
            terrain = terrain_model(spec, name=model.name, surface=surface)
            models[k] = replace(terrain, pose=model.pose)
            break
    else:
        models.append(terrain_model(spec))
    return replace(world, models=tuple(models))


def write_world(
    spec: TerrainSpec,
    path: str | os.PathLike[str],
    *,
    name: str = "",
    field: Heightfield | None = None,
) -> Path:
    """Write the terrain as an SDF world ``path`` (a sun and the terrain), with its heights
    (``field``, when they were computed already) as a 16-bit greyscale PNG beside it
    (``<stem>.png``). Returns the world file's path."""
    from ...SDF.writer import write

    path = Path(path)
    field = field or heightfield(spec)
    if field is None:
        raise TerrainError("a flat terrain needs no heightmap: use worlds/plane.world")
    png = path.with_suffix(".png")
    _write_png(_image(field)[0], png)
    model = terrain_model(spec, name=name or "terrain", uri=png.name, field=field)
    sun = E.Light(
        "sun",
        type="directional",
        pose=E.FramedPose(z=10.0),
        direction=Vector3(-0.5, 0.1, -0.9),
    )
    world = E.World(name=name or f"{spec.type}_terrain", models=(model,), lights=(sun,))
    write(world, path)
    return path
