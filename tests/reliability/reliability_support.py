"""Helpers for the hostile-client tests: a simulator process on a free loopback port whose
output is collected, raw frames, and the server's memory (RSS from /proc)."""

from __future__ import annotations

import asyncio
import contextlib
import json
import socket
import struct
import subprocess
import sys
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from pyrevolve.server.protocol import encode, read_frame

ROOT = Path(__file__).resolve().parents[2]
HOST = "127.0.0.1"  # every test talks to the loopback address only


def free_loopback_port() -> int:
    with socket.socket() as s:
        s.bind((HOST, 0))
        return s.getsockname()[1]


@dataclass
class Simulator:
    """A ``python -m pyrevolve.server`` process and every line it printed."""

    process: subprocess.Popen[str]
    port: int
    lines: list[str] = field(default_factory=list)

    @property
    def output(self) -> str:
        return "".join(self.lines)

    def rss_kib(self) -> int:
        """The process's resident memory in KiB."""
        for line in Path(f"/proc/{self.process.pid}/status").read_text().splitlines():
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
        raise RuntimeError("no VmRSS")

    def stop(self) -> None:
        if self.process.poll() is None:
            self.process.terminate()
            try:
                self.process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait(timeout=10)


def start_server(*args: str, world: str = "worlds/plane.world") -> Simulator:
    port = free_loopback_port()
    process = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "pyrevolve.server",
            world,
            "--port",
            str(port),
            "--exit-with-parent",
            "--model-path",
            "models",
            *args,
        ],
        cwd=ROOT,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )
    sim = Simulator(process, port)
    ready = threading.Event()

    def pump() -> None:
        assert process.stdout is not None
        for line in process.stdout:
            sim.lines.append(line)
            if "World plugin loaded." in line:
                ready.set()
        ready.set()

    threading.Thread(target=pump, daemon=True).start()
    if not ready.wait(60) or process.poll() is not None:
        sim.stop()
        raise RuntimeError(f"the simulator did not become ready:\n{sim.output}")
    # the "listening on" line follows the ready line
    deadline = time.monotonic() + 10
    while "listening on" not in sim.output and time.monotonic() < deadline:
        time.sleep(0.01)
    return sim


class Connection:
    """One raw client: send requests (or bytes), read replies, skipping events."""

    def __init__(self, reader: asyncio.StreamReader, writer: asyncio.StreamWriter):
        self.reader, self.writer = reader, writer
        self._ids = 0

    @classmethod
    async def open(cls, port: int) -> Connection:
        reader, writer = await asyncio.open_connection(HOST, port)
        return cls(reader, writer)

    async def send_raw(self, payload: bytes) -> None:
        self.writer.write(struct.pack(">I", len(payload)) + payload)
        await self.writer.drain()

    async def reply(self, timeout: float = 30.0) -> dict[str, Any]:
        while True:
            message = await asyncio.wait_for(read_frame(self.reader), timeout)
            if "event" not in message:
                return message

    async def request(
        self, request: str, /, timeout: float = 30.0, **fields: Any
    ) -> dict[str, Any]:
        self._ids += 1
        self.writer.write(encode({"id": self._ids, "request": request, **fields}))
        await self.writer.drain()
        return await self.reply(timeout)

    async def raw_request(self, text: str, timeout: float = 30.0) -> dict[str, Any]:
        """A request written as JSON text (for NaN, 1e400 and other literals ``json.dumps``
        would not write)."""
        await self.send_raw(text.encode())
        return await self.reply(timeout)

    async def close(self) -> None:
        self.writer.close()
        with contextlib.suppress(ConnectionError, OSError):
            await self.writer.wait_closed()


async def clock_moves(conn: Connection, after: float, timeout: float = 5.0) -> float:
    """Wait until the world's clock is past ``after``; returns the time read."""
    deadline = time.monotonic() + timeout
    while True:
        now = (await conn.request("ping"))["time"]
        if now > after:
            return now
        assert time.monotonic() < deadline, f"the clock stayed at {now} (not past {after})"
        await asyncio.sleep(0.01)


def dumps(message: dict[str, Any]) -> str:
    return json.dumps(message)


def listening_addresses(port: int) -> set[str]:
    """The local addresses (hex, as /proc/net/tcp writes them) listening on ``port``."""
    found = set()
    for table in ("/proc/net/tcp", "/proc/net/tcp6"):
        try:
            rows = Path(table).read_text().splitlines()[1:]
        except OSError:
            continue
        for row in rows:
            cols = row.split()
            address, port_hex = cols[1].split(":")
            if int(port_hex, 16) == port and cols[3] == "0A":  # LISTEN
                found.add(address)
    return found
