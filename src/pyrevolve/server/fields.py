"""Checking the fields of a request before anything reaches the world.

Every number a client sends is checked here: it must be a JSON number (not a boolean, not a
string), finite, and in the field's range. A failure is a `FieldError` whose message names the
request and the field, which the server sends back as the error reply.
"""

from __future__ import annotations

import math
from typing import Any

from ..errors import RevolveError

__all__ = [
    "MAX_LIFETIME",
    "MAX_POSE",
    "MAX_STEPS",
    "FieldError",
    "check_id",
    "flag",
    "name",
    "number",
    "pose",
    "text",
]

MAX_STEPS = 10_000_000  # steps in one `step` request
MAX_LIFETIME = 1e9  # simulated seconds (about 32 years)
MAX_POSE = 1e6  # metres, and radians: beyond this a pose is a mistake, not a placement
MAX_ID_TEXT = 256


class FieldError(RevolveError):
    """A request field that is missing, of the wrong type, not finite or out of range."""


def _where(message: dict[str, Any], field: str) -> str:
    request = message.get("request")
    return f"{request}: '{field}'" if isinstance(request, str) else f"'{field}'"


def number(
    message: dict[str, Any],
    field: str,
    default: float | None,
    *,
    low: float,
    high: float,
    low_open: bool = False,
    integer: bool = False,
    what: str = "",
) -> float | None:
    """Field ``field`` of ``message`` as a finite number in [low, high] (``(low, high]`` with
    ``low_open``), ``default`` when absent or null; ``integer`` also requires a whole number
    (returned as an int)."""
    value = message.get(field)
    if value is None:
        return default
    label = f"{_where(message, field)}{f' ({what})' if what else ''}"
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise FieldError(f"{label} must be a number, got {_show(value)}")
    if isinstance(value, float) and not math.isfinite(value):
        raise FieldError(f"{label} must be finite, got {value}")
    if integer and isinstance(value, float):
        if not value.is_integer():
            raise FieldError(f"{label} must be a whole number, got {value}")
        value = int(value)
    bracket = "(" if low_open else "["
    inside = (value > low if low_open else value >= low) and value <= high
    if not inside:
        shown = value if abs(value) < 1e30 else _show(value)
        raise FieldError(f"{label} must be in {bracket}{low:g}, {high:g}], got {shown}")
    return value


def flag(message: dict[str, Any], field: str, default: bool) -> bool:
    """Field ``field`` as a boolean (true or false only)."""
    value = message.get(field)
    if value is None:
        return default
    if not isinstance(value, bool):
        raise FieldError(f"{_where(message, field)} must be true or false, got {_show(value)}")
    return value


def text(message: dict[str, Any], field: str, what: str) -> str:
    """Field ``field`` as a non-empty string."""
    value = message.get(field)
    if not isinstance(value, str) or not value.strip():
        raise FieldError(f"{_where(message, field)} must hold {what}, got {_show(value)}")
    return value


def name(message: dict[str, Any], field: str) -> str | None:
    """An optional model name: a non-empty string without ``::``, or absent/null."""
    value = message.get(field)
    if value is None:
        return None
    if not isinstance(value, str) or not value.strip() or "::" in value or len(value) > 256:
        raise FieldError(
            f"{_where(message, field)} must be a model name (a non-empty string of at most "
            f"256 characters without '::'), got {_show(value)}"
        )
    return value


def pose(message: dict[str, Any], field: str = "pose") -> list[float] | None:
    """``[x, y, z]`` or ``[x, y, z, roll, pitch, yaw]``: finite numbers, each within
    ±`MAX_POSE`."""
    value = message.get(field)
    if value is None:
        return None
    label = _where(message, field)
    if not isinstance(value, list) or len(value) not in (3, 6):
        raise FieldError(
            f"{label} must be [x, y, z] or [x, y, z, roll, pitch, yaw], got {_show(value)}"
        )
    out = []
    for i, v in enumerate(value):
        if isinstance(v, bool) or not isinstance(v, int | float):
            raise FieldError(f"{label}[{i}] must be a number, got {_show(v)}")
        if isinstance(v, float) and not math.isfinite(v):
            raise FieldError(f"{label}[{i}] must be finite, got {v}")
        if abs(v) > MAX_POSE:
            raise FieldError(f"{label}[{i}] must be within ±{MAX_POSE:g}, got {_show(v)}")
        out.append(float(v))
    return out


def check_id(value: Any) -> None:
    """A request ``id`` must be null, a string (up to 256 characters), an integer or a finite
    number: the reply echoes it, and it must stay valid JSON."""
    if value is None or isinstance(value, bool):
        return
    if isinstance(value, int) and abs(value) < 2**63:
        return
    if isinstance(value, float) and math.isfinite(value):
        return
    if isinstance(value, str) and len(value) <= MAX_ID_TEXT:
        return
    raise FieldError(
        f"'id' must be null, a string of at most {MAX_ID_TEXT} characters or a finite "
        f"number below 2**63, got {_show(value)}"
    )


def _show(value: Any) -> str:
    """A short rendering of a bad value for an error message."""
    if isinstance(value, dict):
        return "a JSON object"
    if isinstance(value, list):
        return f"a JSON array of {len(value)} item{'s' * (len(value) != 1)}"
    if isinstance(value, int) and not isinstance(value, bool) and abs(value) >= 10**30:
        return f"an integer of {len(str(abs(value)))} digits"
    shown = repr(value)
    return shown if len(shown) <= 60 else shown[:57] + "..."
