"""The simulator server: the embedded World behind a loopback TCP socket (docs/protocol.md)."""

from .limits import Limits
from .protocol import MAX_FRAME, encode, read_frame
from .simulator import READY_LINE, SimulatorServer

__all__ = ["MAX_FRAME", "READY_LINE", "Limits", "SimulatorServer", "encode", "read_frame"]
