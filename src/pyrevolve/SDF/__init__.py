"""SDFormat for Revolve: the object model, the parser (SDF 1.3–1.11) and the writer."""

from . import math
from .elements import *  # noqa: F403
from .elements import __all__ as _element_names
from .frames import FrameGraph, resolve_model_frames, resolved_poses, validate
from .parser import load_model, load_world, parse, parse_file, parse_string
from .resolver import ModelPath
from .writer import to_xml, write

__all__ = [
    *_element_names,
    "FrameGraph",
    "ModelPath",
    "load_model",
    "load_world",
    "math",
    "parse",
    "parse_file",
    "parse_string",
    "resolve_model_frames",
    "resolved_poses",
    "to_xml",
    "validate",
    "write",
]
