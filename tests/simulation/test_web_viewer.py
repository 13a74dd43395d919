"""MuJoCo's web viewer on a World: it binds exactly the address asked for (127.0.0.1 by
default), serves the browser client and the model, follows recompiles, and says in one line
why it cannot start."""

from __future__ import annotations

import socket
import time
import urllib.error
import urllib.request
from collections.abc import Iterator
from pathlib import Path

import pytest

from pyrevolve.errors import RenderingUnavailable
from pyrevolve.simulation.web_viewer import WebLiveViewer, is_loopback, tunnel_hint, url_for
from pyrevolve.simulation.world import World

pytest.importorskip("mujoco.studio", reason="the web viewer needs mujoco >= 4.1")

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture
def world() -> Iterator[World]:
    world = World(ROOT / "worlds" / "plane.world", model_path=[ROOT / "models"])
    yield world
    world.close()


def get(url: str, timeout: float = 5.0) -> tuple[int, dict[str, str], bytes]:
    with urllib.request.urlopen(url, timeout=timeout) as response:
        return response.status, dict(response.headers), response.read()


def refused(url: str) -> bool:
    try:
        urllib.request.urlopen(url, timeout=3).close()
    except urllib.error.URLError as exc:
        return isinstance(exc.reason, ConnectionRefusedError)
    return False


def test_serves_the_browser_client_on_loopback_only_by_default(world: World) -> None:
    with WebLiveViewer(world.model, world.data) as viewer:
        assert viewer.host == "127.0.0.1" and viewer.url == f"http://127.0.0.1:{viewer.port}/"
        status, headers, page = get(viewer.url)
        assert status == 200 and b"web_client.js" in page
        # the WASM client is a pthread build: it needs cross-origin isolation
        assert headers["Cross-Origin-Embedder-Policy"] == "require-corp"
        assert get(viewer.url + "web_client.wasm")[2][:4] == b"\0asm"
        assert refused(f"http://127.0.0.2:{viewer.port}/")  # not on another address
        assert viewer.is_running()
    assert not viewer.is_running()
    assert refused(viewer.url)


def test_binds_exactly_the_address_it_is_given(world: World) -> None:
    with socket.socket() as reserved:
        # bound, not listening: 127.0.0.1 refuses that port, whatever else runs on the machine
        # (the viewer's default port may be another program's there)
        reserved.bind(("127.0.0.1", 0))
        port = reserved.getsockname()[1]
        with WebLiveViewer(world.model, world.data, host="127.0.0.2", port=port) as viewer:
            assert viewer.url == f"http://127.0.0.2:{port}/"
            assert get(viewer.url)[0] == 200
            assert refused(f"http://127.0.0.1:{port}/")


def test_serves_the_new_model_after_a_recompile(world: World) -> None:
    with WebLiveViewer(world.model, world.data) as viewer:
        before = get(viewer.url + "model")[2]
        world.insert_model(ROOT / "models" / "wood_cube_10cm" / "model.sdf")
        world.run_for(0.01)
        viewer.sync(world.model, world.data)
        deadline = time.monotonic() + 10
        after = before
        while after == before and time.monotonic() < deadline:
            time.sleep(0.05)
            after = get(viewer.url + "model")[2]
        assert after != before and len(after) > len(before)  # one more body and geom


def test_a_port_in_use_is_one_line(world: World) -> None:
    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen()
        port = taken.getsockname()[1]
        with pytest.raises(RenderingUnavailable, match=f"127.0.0.1:{port}.*in use") as caught:
            WebLiveViewer(world.model, world.data, port=port)
    assert "\n" not in str(caught.value)


def test_addresses_and_the_tunnel_hint() -> None:
    assert is_loopback("127.0.0.1") and is_loopback("::1") and is_loopback("localhost")
    assert is_loopback("127.3.2.1") and not is_loopback("0.0.0.0")
    assert not is_loopback("192.0.2.7") and not is_loopback("example.org")
    assert url_for("::1", 8080) == "http://[::1]:8080/"
    assert url_for("127.0.0.1", 81) == "http://127.0.0.1:81/"
    assert url_for("0.0.0.0", 81) == f"http://{socket.getfqdn()}:81/"
    assert "ssh -N -L 8080:127.0.0.1:8080" in tunnel_hint(8080)
