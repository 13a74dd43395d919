"""What a simulator server accepts from its clients (cheap to import: `revolve --help` reads
the defaults)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..errors import RevolveError
from .protocol import MAX_FRAME

__all__ = ["Limits"]


@dataclass(frozen=True)
class Limits:
    """What one server accepts from its clients (``revolve simulator`` flags in brackets)."""

    max_connections: int = 64  # clients connected at once [--max-connections]
    max_buffered: int = 64 * 1024 * 1024  # bytes of unfinished frames, all clients [--max-buffered]
    frame_timeout: float = 30.0  # seconds for a frame to arrive once begun [--frame-timeout]
    max_frame: int = MAX_FRAME  # bytes in one frame
    max_snapshots: int = 16  # world snapshots kept in memory; the oldest goes [--max-snapshots]

    def __post_init__(self) -> None:
        if self.max_connections < 1:
            raise RevolveError(f"max_connections must be at least 1, got {self.max_connections}")
        if self.max_buffered < 0:
            raise RevolveError(f"max_buffered must not be negative, got {self.max_buffered}")
        if not (self.frame_timeout > 0 and math.isfinite(self.frame_timeout)):
            raise RevolveError(f"frame_timeout must be positive, got {self.frame_timeout}")
        if self.max_snapshots < 1:
            raise RevolveError(f"max_snapshots must be at least 1, got {self.max_snapshots}")
        if not 0 < self.max_frame <= MAX_FRAME:
            raise RevolveError(f"max_frame must be in (0, {MAX_FRAME}], got {self.max_frame}")
