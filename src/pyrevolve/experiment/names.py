"""Experiment names are plain names: they become folder names (``output/NAME``,
``data/NAME/RUN``), so a name must not reach outside its folder or hide in it."""

from __future__ import annotations

from ..errors import RevolveError

__all__ = ["PLAIN_NAME", "check_plain_name", "plain_name_problem"]

MAX_LENGTH = 100
PLAIN_NAME = "letters, digits, '_', '-' and '.', starting with a letter or a digit"


def plain_name_problem(value: object) -> str | None:
    """Why ``value`` is not a plain name (None when it is one)."""
    if not isinstance(value, str):
        return f"expected text, got {value!r}"
    if not value:
        return f"must not be empty (a plain name: {PLAIN_NAME})"
    if len(value) > MAX_LENGTH:
        return f"at most {MAX_LENGTH} characters, got {len(value)}"
    if not all(c.isalnum() or c in "_-." for c in value) or not value[0].isalnum():
        return f"{value!r} is not a plain name ({PLAIN_NAME}; no '/', spaces or '..')"
    if ".." in value:
        return f"{value!r} is not a plain name (no '..')"
    return None


def check_plain_name(value: object, field: str, error: type[RevolveError] = RevolveError) -> str:
    """``value`` if it is a plain name, else ``error("FIELD: why")``."""
    problem = plain_name_problem(value)
    if problem is not None:
        raise error(f"{field}: {problem}")
    assert isinstance(value, str)
    return value
