"""The simulator server under load: N clients (1, 4, 16) each in insert/step/delete cycles
(spider, 200 steps = 1 s simulated), plus one client that pings every 20 ms. Reports requests
per second, p50/p99 latency of each request kind and of the ping, and the server's memory
(RSS from /proc) over time. Wall-clock time; the server is a separate process on loopback,
started paused (the clients' step requests advance the world).

    python bench/server_load.py                      # 1, 4 and 16 clients, 6 s each
    python bench/server_load.py --clients 16 --seconds 3
    python bench/server_load.py --pythonpath /tmp/old/src   # another tree's server
"""

from __future__ import annotations

import argparse
import asyncio
import os
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path
from typing import Any

from _common import machine_note
from pyrevolve.server.protocol import encode, read_frame

ROOT = Path(__file__).resolve().parents[1]
SPIDER = (ROOT / "experiments" / "examples" / "yaml" / "spider.yaml").read_text()
STEPS = 200


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def rss_mib(pid: int) -> float:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    return float("nan")


def start_server(pythonpath: str | None) -> tuple[subprocess.Popen[str], int]:
    port = free_port()
    env = dict(os.environ)
    if pythonpath:
        env["PYTHONPATH"] = pythonpath
    command = [sys.executable, "-m", "pyrevolve.server", "worlds/plane.world"]
    command += ["--port", str(port), "-u", "--exit-with-parent", "--model-path", "models"]
    process = subprocess.Popen(
        command,
        cwd=ROOT,
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )
    assert process.stdout is not None
    for line in process.stdout:
        if "World plugin loaded." in line:
            break
    else:
        raise RuntimeError("the simulator did not start")
    # keep draining its output so that it never blocks on a full pipe
    threading.Thread(target=lambda: [None for _ in process.stdout], daemon=True).start()
    return process, port


class Client:
    def __init__(self, reader: asyncio.StreamReader, writer: asyncio.StreamWriter):
        self.reader, self.writer, self.ids = reader, writer, 0

    @classmethod
    async def open(cls, port: int) -> Client:
        return cls(*await asyncio.open_connection("127.0.0.1", port))

    async def request(self, request: str, /, **fields: Any) -> tuple[dict[str, Any], float]:
        self.ids += 1
        start = time.perf_counter()
        self.writer.write(encode({"id": self.ids, "request": request, **fields}))
        await self.writer.drain()
        while True:
            reply = await read_frame(self.reader)
            if "event" not in reply:
                return reply, time.perf_counter() - start


def yaml_of(name: str) -> str:
    """spider.yaml under its own id (a server that ignores the request's ``name`` still
    gets distinct robots)."""
    return SPIDER.replace("id: example_spider", f"id: {name}", 1)


def percentile(values: list[float], q: float) -> float:
    if not values:
        return float("nan")
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(q * len(ordered)))]


async def phase(port: int, pid: int, clients: int, seconds: float) -> dict[str, Any]:
    latencies: dict[str, list[float]] = {"insert_robot": [], "step": [], "delete_model": []}
    pings: list[float] = []
    memory: list[tuple[float, float]] = []
    errors: list[str] = []
    cycles = 0
    started = time.perf_counter()
    deadline = started + seconds

    async def worker(index: int) -> None:
        nonlocal cycles
        conn = await Client.open(port)
        k = 0
        while time.perf_counter() < deadline:
            name = f"c{clients}_{index}_{k}"
            pose = [index * 1.5, 0, 0.05]
            k += 1
            for kind, fields in (
                ("insert_robot", {"data": yaml_of(name), "name": name, "pose": pose}),
                ("step", {"data": STEPS}),
                ("delete_model", {"data": name}),
            ):
                reply, seconds_taken = await conn.request(kind, **fields)
                if not reply["ok"]:
                    errors.append(reply["error"])
                latencies[kind].append(seconds_taken)
            cycles += 1
        conn.writer.close()

    async def pinger() -> None:
        conn = await Client.open(port)
        while time.perf_counter() < deadline:
            _, taken = await conn.request("ping")
            pings.append(taken)
            await asyncio.sleep(0.02)
        conn.writer.close()

    async def sampler() -> None:
        while time.perf_counter() < deadline:
            memory.append((time.perf_counter() - started, rss_mib(pid)))
            await asyncio.sleep(0.25)

    await asyncio.gather(*(worker(i) for i in range(clients)), pinger(), sampler())
    elapsed = time.perf_counter() - started
    memory.append((elapsed, rss_mib(pid)))
    requests = sum(len(v) for v in latencies.values())
    return {
        "clients": clients,
        "elapsed": elapsed,
        "cycles": cycles,
        "requests_per_s": requests / elapsed,
        "latencies": latencies,
        "pings": pings,
        "memory": memory,
        "errors": errors,
    }


def report(result: dict[str, Any]) -> None:
    ms = 1000.0
    print(
        f"{result['clients']:>2} clients: {result['cycles']} cycles in {result['elapsed']:.1f} s, "
        f"{result['requests_per_s']:.0f} requests/s (+ pings), {len(result['errors'])} errors"
    )
    for kind, values in (*result["latencies"].items(), ("ping", result["pings"])):
        print(
            f"    {kind:<13} n={len(values):<5} p50 {percentile(values, 0.5) * ms:7.1f} ms"
            f"   p99 {percentile(values, 0.99) * ms:7.1f} ms"
            f"   max {max(values, default=float('nan')) * ms:7.1f} ms"
        )
    rss = [m for _, m in result["memory"]]
    trace = " ".join(f"{m:.0f}" for _, m in result["memory"][:: max(1, len(rss) // 8)])
    print(f"    server RSS MiB: start {rss[0]:.0f}, max {max(rss):.0f}, end {rss[-1]:.0f}")
    print(f"    over time (every ~{result['elapsed'] / 8:.1f} s): {trace}")
    if result["errors"]:
        print(f"    first error: {result['errors'][0]}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--clients", type=int, nargs="+", default=[1, 4, 16])
    parser.add_argument("--seconds", type=float, default=6.0, help="per client count")
    parser.add_argument("--pythonpath", help="run the server from this source tree")
    args = parser.parse_args()
    print(f"machine: {machine_note()}")
    print(
        f"plane.world, spider.yaml; a cycle is insert_robot, step {STEPS}, delete_model; "
        f"one more client pings every 20 ms"
    )
    process, port = start_server(args.pythonpath)
    try:
        print(f"server RSS at start: {rss_mib(process.pid):.0f} MiB")
        for clients in args.clients:
            report(asyncio.run(phase(port, process.pid, clients, args.seconds)))
    finally:
        process.terminate()
        process.wait(timeout=10)


if __name__ == "__main__":
    main()
