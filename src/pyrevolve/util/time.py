"""Revolve's `Time` (``from pyrevolve.util import Time``): seconds plus a non-negative fraction.

Like Gazebo's time, a value is ``sec`` whole seconds (negative for negative times) plus
``nsec`` ticks in ``[0, TICKS_PER_SECOND)``. Revolve counted ``10e9`` ticks per second (its
``nsec`` are tenths of nanoseconds, whatever the name says), and its scripts and tests rely on
that: ``Time(1, 5 * 10e8)`` is 1.5 s. This class keeps Revolve's unit so that they work
unchanged.
"""

from __future__ import annotations

from typing import Any, SupportsFloat

__all__ = ["TICKS_PER_SECOND", "Time"]

TICKS_PER_SECOND = 10_000_000_000  # Revolve's 10e9


class Time:
    """``Time(sec, nsec)``, ``Time(dbl=1.5)`` or ``Time(msg=gazebo_time)``; compares and does
    arithmetic with other Times and with plain numbers (seconds)."""

    __slots__ = ("nsec", "sec")

    def __init__(
        self,
        sec: SupportsFloat | None = None,
        nsec: SupportsFloat | None = None,
        dbl: SupportsFloat | None = None,
        msg: Any = None,
    ):
        self.sec = 0
        self.nsec = 0
        self.set(sec, nsec, dbl, msg)

    def set(
        self,
        sec: SupportsFloat | None = None,
        nsec: SupportsFloat | None = None,
        dbl: SupportsFloat | None = None,
        msg: Any = None,
    ) -> None:
        """Set from seconds and ticks, from a float (``dbl``), or from a message with ``sec``
        and ``nsec`` fields; ticks out of range carry into the seconds."""
        if dbl is not None:
            value = float(dbl)
            self.sec = int(value)
            self.nsec = round((value - self.sec) * TICKS_PER_SECOND)
        elif msg is not None:
            self.sec, self.nsec = int(msg.sec), int(msg.nsec)
        else:
            if sec is not None:
                self.sec = int(float(sec))
            if nsec is not None:
                self.nsec = int(float(nsec))
        carry, self.nsec = divmod(self.nsec, TICKS_PER_SECOND)
        self.sec += carry

    def is_zero(self) -> bool:
        return self.sec == 0 and self.nsec == 0

    def __float__(self) -> float:
        return self.sec + self.nsec / TICKS_PER_SECOND

    def __str__(self) -> str:
        return str(float(self))

    __repr__ = __str__

    # --- comparison: with a Time, exactly; with a number, as Revolve did, through a Time -----
    def __eq__(self, other: object) -> bool:
        if isinstance(other, Time):
            return (self.sec, self.nsec) == (other.sec, other.nsec)
        if isinstance(other, SupportsFloat):
            return self == Time(dbl=other)
        return NotImplemented

    def __hash__(self) -> int:
        return hash((self.sec, self.nsec))

    def __lt__(self, other: SupportsFloat) -> bool:
        return float(self) < float(other)

    def __le__(self, other: SupportsFloat) -> bool:
        return float(self) <= float(other)

    def __gt__(self, other: SupportsFloat) -> bool:
        return float(self) > float(other)

    def __ge__(self, other: SupportsFloat) -> bool:
        return float(self) >= float(other)

    # --- arithmetic: Time ± Time is exact; with a number it goes through float seconds ------
    def __add__(self, other: Time | SupportsFloat) -> Time:
        if isinstance(other, Time):
            return Time(self.sec + other.sec, self.nsec + other.nsec)
        return Time(dbl=float(self) + float(other))

    __radd__ = __add__

    def __sub__(self, other: Time | SupportsFloat) -> Time:
        if isinstance(other, Time):
            return Time(self.sec - other.sec, self.nsec - other.nsec)
        return Time(dbl=float(self) - float(other))

    def __rsub__(self, other: SupportsFloat) -> Time:
        return Time(dbl=float(other) - float(self))

    def __iadd__(self, other: Time | SupportsFloat) -> Time:
        result = self + other
        self.sec, self.nsec = result.sec, result.nsec
        return self

    def __isub__(self, other: Time | SupportsFloat) -> Time:
        result = self - other
        self.sec, self.nsec = result.sec, result.nsec
        return self

    def __neg__(self) -> Time:
        return Time(-self.sec, -self.nsec)
