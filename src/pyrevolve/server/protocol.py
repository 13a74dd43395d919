"""The simulator wire protocol: length-prefixed JSON frames over TCP (see docs/protocol.md).

A frame is a 4-byte big-endian unsigned length followed by that many bytes of UTF-8 JSON
holding one object. Requests carry ``"request"`` and an ``"id"``; the reply carries the same
``"id"`` with ``"ok": true`` and the result, or ``"ok": false`` and ``"error"``. The server
also pushes events (``"event": "robot_states"``, ``"model_removed"``) that have no ``"id"``.
"""

from __future__ import annotations

import asyncio
import json
import struct
from typing import Any

__all__ = [
    "HEADER",
    "MAX_FRAME",
    "MAX_VALUES",
    "FrameTooLarge",
    "ProtocolError",
    "decode",
    "encode",
    "read_frame",
]

MAX_FRAME = 16 * 1024 * 1024  # bytes; SDF of a large world is well below this
# Arrays, objects and their items in one frame (counted as '[', '{' and ','): SDF and YAML
# travel as strings, so a real request has a few thousand at most. The cap bounds what a
# frame costs once decoded (a 16 MiB frame of "[[],[],..." would be ~400 MB of lists).
MAX_VALUES = 1_000_000
HEADER = _HEADER = struct.Struct(">I")


class ProtocolError(ValueError):
    """A frame that is not a JSON object."""


class FrameTooLarge(ProtocolError):
    """A frame longer than MAX_FRAME; the connection cannot be trusted after it."""


def encode(message: dict[str, Any]) -> bytes:
    payload = json.dumps(message, separators=(",", ":")).encode()
    return _HEADER.pack(len(payload)) + payload


async def read_frame(reader: asyncio.StreamReader, limit: int = MAX_FRAME) -> dict[str, Any]:
    """The next frame's object. Raises `asyncio.IncompleteReadError` on a closed connection,
    `FrameTooLarge` before reading an oversized payload, `ProtocolError` for bad JSON."""
    header = await reader.readexactly(_HEADER.size)
    (length,) = _HEADER.unpack(header)
    if length > limit:
        raise FrameTooLarge(f"frame of {length} bytes is larger than the limit of {limit}")
    return decode(await reader.readexactly(length))


def decode(payload: bytes | bytearray) -> dict[str, Any]:
    """A frame's payload as its object; `ProtocolError` for anything else, never another
    exception (deep nesting, numbers of too many digits, bad UTF-8 included)."""
    values = payload.count(b"[") + payload.count(b"{") + payload.count(b",")
    if values > MAX_VALUES:
        raise ProtocolError(f"frame holds more than {MAX_VALUES} JSON values")
    try:
        message = json.loads(payload.decode())
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise ProtocolError(f"frame is not valid JSON: {exc}") from None
    except RecursionError:
        raise ProtocolError("frame is not valid JSON: nested too deeply") from None
    except ValueError as exc:  # e.g. an integer of more than 4300 digits
        raise ProtocolError(f"frame is not valid JSON: {exc}") from None
    if not isinstance(message, dict):
        raise ProtocolError("frame must hold a JSON object")
    return message
