"""Finding files: the model search path, ``model://`` URIs and ``model.config`` versions.

The search path is, in order: the paths a caller passes (``model_path=``, the CLI's
``--model-path``), then ``GAZEBO_MODEL_PATH``, ``SDF_PATH`` and ``GZ_SIM_RESOURCE_PATH``
(colon-separated), as Gazebo users already set them. A relative URI (``<uri>box</uri>``) is
looked up next to the file that names it first, then on the search path, as Gazebo does.
"""

from __future__ import annotations

import os
from collections.abc import Iterable
from pathlib import Path

from lxml import etree

from ..errors import SDFError

__all__ = ["PARSER_VERSION", "ModelPath", "best_model_file"]

PARSER_VERSION = (1, 11)
_ENV_VARS = ("GAZEBO_MODEL_PATH", "SDF_PATH", "GZ_SIM_RESOURCE_PATH")


def _version_tuple(text: str) -> tuple[int, int]:
    major, _, minor = text.strip().partition(".")
    return int(major), int(minor or 0)


def _check_model_name(name: str, uri: str) -> None:
    if (
        not name
        or name in (".", "..")
        or any(c in name for c in ("/", "\\", "\0"))
        or os.path.isabs(name)
    ):
        raise SDFError(
            f"{uri}: invalid model name {name!r} (a model name is one folder name, "
            f"without '/', '..' or an absolute path)"
        )


class ModelPath:
    """An ordered list of folders searched for ``model://NAME``."""

    def __init__(
        self,
        paths: Iterable[str | os.PathLike[str]] = (),
        *,
        use_env: bool = True,
        confined: bool = False,
    ):
        #: when true, `resolve` refuses any path outside the folders of the search path
        #: (what the simulator server uses for the files its clients name)
        self.confined = confined
        entries: list[Path] = [Path(p) for p in paths]
        if use_env:
            for var in _ENV_VARS:
                entries.extend(Path(p) for p in os.environ.get(var, "").split(os.pathsep) if p)
        seen: set[Path] = set()
        self.paths: tuple[Path, ...] = tuple(
            p
            for p in (e.expanduser().absolute() for e in entries)
            if not (p in seen or seen.add(p))
        )

    def extended(self, paths: Iterable[str | os.PathLike[str]]) -> ModelPath:
        """A new search path with ``paths`` searched first."""
        out = ModelPath(use_env=False, confined=self.confined)
        out.paths = ModelPath([*paths, *self.paths], use_env=False).paths
        return out

    def confine(self) -> ModelPath:
        """The same search path, resolving only to files inside its folders."""
        out = ModelPath(use_env=False, confined=True)
        out.paths = self.paths
        return out

    def contains(self, path: str | os.PathLike[str]) -> bool:
        """Whether ``path`` (symbolic links followed) lies inside a folder of the path."""
        real = os.path.realpath(path)
        for base in self.paths:
            root = os.path.realpath(base)
            if real == root or real.startswith(root.rstrip(os.sep) + os.sep):
                return True
        return False

    def _confined(self, uri: str, path: Path) -> Path:
        if self.confined and not self.contains(path):
            roots = ", ".join(str(p) for p in self.paths) or "(empty)"
            raise SDFError(
                f"{uri}: {path} is outside the model path ({roots}); only files on the "
                f"model path may be used here"
            )
        return path

    def find_model(self, name: str) -> Path:
        """The folder of model ``name``; the error lists every folder searched. A name is one
        folder name: one with ``/``, ``..`` or an absolute path is refused (a ``model://`` URI
        never leaves the model path)."""
        _check_model_name(name, f"model://{name}")
        for base in self.paths:
            candidate = base / name
            if candidate.is_dir():
                return candidate
        searched = (
            ", ".join(str(p) for p in self.paths)
            or "(empty: pass --model-path or set GAZEBO_MODEL_PATH)"
        )
        raise SDFError(f"model://{name} not found on the model path; searched: {searched}")

    def resolve(self, uri: str, base_dir: Path | None = None) -> Path:
        """A ``model://``, ``file://``, absolute or relative URI as a local path (may not exist)."""
        if uri.startswith("model://"):
            name, _, rest = uri[len("model://") :].partition("/")
            _check_model_name(name, uri)
            inner = os.path.normpath(rest) if rest else ""
            if os.path.isabs(rest) or inner == ".." or inner.startswith(".." + os.sep):
                raise SDFError(f"{uri}: the path after model://{name} leaves the model's folder")
            folder = self.find_model(name)
            return self._confined(uri, folder / rest if rest else folder)
        original = uri
        if uri.startswith("file://"):
            uri = uri[len("file://") :]
        path = Path(uri).expanduser()
        if path.is_absolute():
            return self._confined(original, path)
        local = base_dir / path if base_dir is not None else path
        if local.exists() or uri.startswith(("./", "../")):
            return self._confined(original, local)
        # A bare name (<uri>box</uri>): libsdformat's findFile and Gazebo also look on the
        # model path, after the including file's folder.
        for base in self.paths:
            if (base / path).exists():
                return self._confined(original, base / path)
        return self._confined(original, local)


def best_model_file(folder: Path) -> Path:
    """The SDF file of a model folder: the ``model.config`` entry with the highest version the
    parser supports (as libsdformat's ``getBestSupportedModelVersion``), else ``model.sdf``."""
    config = folder / "model.config"
    if not config.is_file():
        config = folder / "manifest.xml"
    if config.is_file():
        try:
            root = etree.parse(str(config)).getroot()
        except etree.XMLSyntaxError as exc:
            raise SDFError(f"{config}:{exc.lineno}: malformed model.config: {exc.msg}") from None
        best: tuple[tuple[int, int], str] | None = None
        for entry in root.iter("sdf"):
            text = (entry.text or "").strip()
            if not text:
                continue
            try:
                version = _version_tuple(entry.get("version", "0.0"))
            except ValueError:
                version = (0, 0)
            if version <= PARSER_VERSION and (best is None or version > best[0]):
                best = (version, text)
        if best is not None:
            path = folder / best[1]
            if not path.is_file():
                raise SDFError(f"{config}: lists {best[1]}, which does not exist")
            return path
    fallback = folder / "model.sdf"
    if fallback.is_file():
        return fallback
    raise SDFError(f"{folder}: no model.config entry and no model.sdf")
