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

__all__ = ["MAX_FRAME", "FrameTooLarge", "ProtocolError", "encode", "read_frame"]

MAX_FRAME = 16 * 1024 * 1024  # bytes; SDF of a large world is well below this
_HEADER = struct.Struct(">I")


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
    payload = await reader.readexactly(length)
    try:
        message = json.loads(payload.decode())
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise ProtocolError(f"frame is not valid JSON: {exc}") from None
    if not isinstance(message, dict):
        raise ProtocolError("frame must hold a JSON object")
    return message
