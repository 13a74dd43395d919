"""Caps on what clients can hold: stalled partial frames stay within the buffer budget and are
closed after the read timeout; connections past the cap are refused with an error."""

from __future__ import annotations

import asyncio
import socket
import struct
import threading
import time

from reliability_support import HOST, Connection, listening_addresses, start_server

from pyrevolve.server.protocol import MAX_FRAME, decode

MiB = 1024 * 1024


def _read_all(sock: socket.socket, timeout: float) -> bytes:
    """Everything the server sends until it closes the connection (or ``timeout``)."""
    sock.settimeout(timeout)
    chunks = []
    try:
        while True:
            chunk = sock.recv(65536)
            if not chunk:
                break
            chunks.append(chunk)
    except (TimeoutError, ConnectionError):
        pass
    return b"".join(chunks)


def _first_reply(data: bytes) -> dict | None:
    if len(data) < 4:
        return None
    (length,) = struct.unpack(">I", data[:4])
    return decode(data[4 : 4 + length])


def test_stalled_partial_frames_are_bounded_in_memory_and_closed_after_the_timeout() -> None:
    """40 connections each send 15 MiB of a 16 MiB frame and stall (this took the server from
    73 to 704 MB before), and 10 more stall inside a frame header."""
    sim = start_server("-u", "--frame-timeout", "4", "--max-buffered", "64")
    try:
        before = sim.rss_kib()
        payload = memoryview(bytes(15 * MiB))
        sockets: list[socket.socket] = []
        sent: dict[int, str] = {}

        def stall(index: int) -> None:
            sock = socket.create_connection((HOST, sim.port), timeout=20)
            sockets.append(sock)
            try:
                sock.sendall(struct.pack(">I", MAX_FRAME - 1))
                sock.sendall(payload)
                sent[index] = "sent"
            except OSError as exc:  # refused at once: the server closed the connection
                sent[index] = f"refused ({exc.__class__.__name__})"

        started = time.monotonic()
        threads = [threading.Thread(target=stall, args=(i,)) for i in range(40)]
        for thread in threads:
            thread.start()
        for _ in range(10):
            sock = socket.create_connection((HOST, sim.port), timeout=20)
            sock.sendall(b"\x00\x00\x01")  # three bytes of a header, then nothing
            sockets.append(sock)
        for thread in threads:
            thread.join(60)
        assert len(sent) == 40
        time.sleep(0.3)
        during = sim.rss_kib()
        grown_mib = (during - before) / 1024
        # the 64 MiB budget holds four 16 MiB frames; the others were refused at once
        assert grown_mib < 64 + 48, (before, during, sorted(sent.values()))
        assert sum(v == "sent" for v in sent.values()) >= 4

        # every connection gets an error reply and is closed, at the latest after the timeout
        replies = [_first_reply(_read_all(sock, 15)) for sock in sockets]
        elapsed = time.monotonic() - started
        assert elapsed < 4 + 10
        errors = [r["error"] for r in replies if r is not None]
        assert all(r is None or r["ok"] is False for r in replies)
        assert sum("not complete after 4 s" in e for e in errors) >= 4 + 10, errors
        assert all("not complete" in e or "server busy" in e for e in errors), errors
        for sock in sockets:
            sock.close()

        # the server is fine, and the memory is given back to the budget
        async def ping() -> dict:
            conn = await Connection.open(sim.port)
            reply = await conn.request("ping")
            await conn.close()
            return reply

        assert asyncio.run(asyncio.wait_for(ping(), 30))["ok"]
        assert "Traceback" not in sim.output
    finally:
        sim.stop()


def test_connections_past_the_cap_are_refused_with_an_error() -> None:
    sim = start_server("-u", "--max-connections", "3")
    try:
        assert listening_addresses(sim.port) == {"0100007F"}  # 127.0.0.1 only
        assert f"listening on 127.0.0.1:{sim.port}" in sim.output

        async def scenario() -> None:
            conns = [await Connection.open(sim.port) for _ in range(3)]
            for conn in conns:
                assert (await conn.request("ping"))["ok"]
            extra = await Connection.open(sim.port)
            reply = await extra.reply(timeout=10)
            assert not reply["ok"] and "too many connections" in reply["error"]
            assert "at most 3" in reply["error"]
            assert await asyncio.wait_for(extra.reader.read(), 10) == b""  # closed
            await extra.close()
            # the others are still served; once one leaves, a new client gets in
            assert (await conns[0].request("ping"))["ok"]
            await conns.pop().close()
            deadline = time.monotonic() + 10
            while True:
                late = await Connection.open(sim.port)
                reply = await late.request("ping", timeout=10)
                if reply["ok"]:
                    break
                await late.close()
                assert time.monotonic() < deadline
                await asyncio.sleep(0.05)
            for conn in [*conns, late]:
                await conn.close()

        asyncio.run(asyncio.wait_for(scenario(), 60))
    finally:
        sim.stop()
