"""``model://`` URIs never leave the model path, and the files a request names stay on the
model path and in the world's folder unless the server is started with --allow-any-path."""

from __future__ import annotations

import asyncio
import json
from collections.abc import Iterator
from pathlib import Path

import pytest
from reliability_support import ROOT, Connection, Simulator, start_server

from pyrevolve.errors import SDFError
from pyrevolve.SDF.resolver import ModelPath

BO_ROBOT = (ROOT / "tests" / "data" / "revolve_bo_learner" / "yaml" / "spider9.yaml").read_text()


def _model_sdf(name: str, extra: str = "") -> str:
    return (
        f"<sdf version='1.6'><model name='{name}'><pose>0 0 0.5 0 0 0</pose><link name='l'>"
        "<inertial><mass>1</mass></inertial><collision name='c'><geometry><box>"
        f"<size>0.1 0.1 0.1</size></box></geometry></collision>{extra}</link></model></sdf>"
    )


def _including(uri: str, name: str = "inc") -> str:
    return (
        f"<sdf version='1.6'><model name='{name}'><include><uri>{uri}</uri></include></model></sdf>"
    )


@pytest.fixture(scope="module")
def elsewhere(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A valid model folder outside the model path, next to a secret file."""
    base = tmp_path_factory.mktemp("outside")
    (base / "evil").mkdir()
    (base / "evil" / "model.sdf").write_text(_model_sdf("evil"))
    (base / "secret.txt").write_text("not for clients\n")
    return base


# --- the resolver ------------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("uri", "message"),
    [
        ("model://../../../../etc/passwd", "invalid model name '..'"),
        ("model://../outside/evil", "invalid model name '..'"),
        ("model://./sun", "invalid model name '.'"),
        ("model:///etc/passwd", "invalid model name ''"),
        ("model://sun/../../worlds/plane.world", "leaves the model's folder"),
        ("model://sun/a/../../../x", "leaves the model's folder"),
        ("model://sun//etc/passwd", "leaves the model's folder"),
    ],
)
def test_model_uris_never_leave_the_model_path(uri: str, message: str) -> None:
    path = ModelPath([ROOT / "models"], use_env=False)
    with pytest.raises(SDFError, match=message.replace(".", r"\.").replace("(", r"\(")):
        path.resolve(uri)


def test_model_names_are_one_folder_name() -> None:
    path = ModelPath([ROOT / "models"], use_env=False)
    for name in ("..", "a/b", "/etc", ""):
        with pytest.raises(SDFError, match="invalid model name"):
            path.find_model(name)
    assert path.resolve("model://sun") == ROOT / "models" / "sun"
    assert path.resolve("model://sun/meshes/../model.sdf") == ROOT / "models" / "sun" / (
        "meshes/../model.sdf"
    )


def test_a_confined_path_resolves_only_inside_its_folders(elsewhere: Path) -> None:
    free = ModelPath([ROOT / "models"], use_env=False)
    confined = free.confine()
    assert confined.confined and not free.confined
    assert confined.extended([ROOT / "worlds"]).confined
    assert free.resolve(str(elsewhere / "evil")) == elsewhere / "evil"
    for uri in (
        str(elsewhere / "evil"),
        f"file://{elsewhere}/evil/model.sdf",
        "/etc/passwd",
        "../outside",
    ):
        with pytest.raises(SDFError, match="outside the model path"):
            confined.resolve(uri)
    assert confined.resolve("model://sun") == ROOT / "models" / "sun"
    # a symbolic link inside the model path to a folder outside it is outside
    link = elsewhere / "models_with_link"
    link.mkdir()
    (link / "evil").symlink_to(elsewhere / "evil")
    with pytest.raises(SDFError, match="outside the model path"):
        ModelPath([link], use_env=False, confined=True).resolve("model://evil")


# --- the server --------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def confined_server() -> Iterator[Simulator]:
    sim = start_server("-u")
    try:
        yield sim
    finally:
        sim.stop()


def run(coro):  # type: ignore[no-untyped-def]
    return asyncio.run(asyncio.wait_for(coro, 120))


def test_requests_cannot_name_files_off_the_model_path(
    confined_server: Simulator, elsewhere: Path
) -> None:
    mesh = "<{0} name='m'><geometry><mesh><uri>file:///etc/passwd</uri></mesh></geometry></{0}>"
    hostile = [
        (_including("model://../../../../etc/passwd"), "invalid model name"),
        (_including(f"model://../{elsewhere.name}/evil"), "invalid model name"),
        (_including("model://sun/../../worlds/plane.world"), "leaves the model's folder"),
        (_including(str(elsewhere / "evil")), "outside the model path"),
        (_including(f"file://{elsewhere}/evil/model.sdf"), "outside the model path"),
        (str(elsewhere / "evil" / "model.sdf"), "outside the model path"),
        (str(elsewhere / "secret.txt"), "outside the model path"),
        ("/etc/passwd", "outside the model path"),
        ("model://../../../../etc/passwd", "invalid model name"),
        (_model_sdf("meshy", mesh.format("collision")), "outside the model path"),
    ]

    async def scenario() -> None:
        conn = await Connection.open(confined_server.port)
        for data, message in hostile:
            reply = await conn.request("insert_sdf", data=data)
            assert not reply["ok"], data
            assert message in reply["error"], (data, reply["error"])
            assert "not for clients" not in json.dumps(reply)
        # files on the model path are fine: a model:// include, and a model:// URI as data
        for data, name in (
            (_including("model://wood_cube_10cm", "cube"), "cube"),
            ("model://wood_cube_10cm", "wood_cube_10cm"),
        ):
            reply = await conn.request("insert_sdf", data=data)
            assert reply["ok"] and reply["name"] == name, reply
            assert (await conn.request("delete_model", data=name))["ok"]
        # a visual mesh is optional: the model goes in without it, and the reply says why
        reply = await conn.request("insert_sdf", data=_model_sdf("looks", mesh.format("visual")))
        assert reply["ok"] and "outside the model path" in " ".join(reply["warnings"])
        assert (await conn.request("delete_model", data="looks"))["ok"]
        # a learner would write files wherever its output_directory says: refused
        robot = BO_ROBOT.replace('output_directory: ""', f'output_directory: "{elsewhere}/out"')
        reply = await conn.request("insert_robot", data=robot, name="learner")
        assert not reply["ok"] and "output_directory" in reply["error"]
        assert "--allow-any-path" in reply["error"]
        names = {m["name"] for m in (await conn.request("model_list"))["models"]}
        assert names == {"tol_ground"}
        await conn.close()

    run(scenario())
    assert not (elsewhere / "out").exists()
    assert "Traceback" not in confined_server.output


def test_allow_any_path_lets_requests_name_other_files(elsewhere: Path) -> None:
    sim = start_server("-u", "--allow-any-path")
    try:

        async def scenario() -> None:
            conn = await Connection.open(sim.port)
            reply = await conn.request("insert_sdf", data=_including(str(elsewhere / "evil")))
            assert reply["ok"] and reply["name"] == "inc", reply
            reply = await conn.request("insert_sdf", data=str(elsewhere / "evil" / "model.sdf"))
            assert reply["ok"] and reply["name"] == "evil", reply
            robot = BO_ROBOT.replace('output_directory: ""', f'output_directory: "{elsewhere}/o"')
            reply = await conn.request("insert_robot", data=robot, name="learner")
            assert reply["ok"], reply
            # model:// URIs still never leave the model path
            reply = await conn.request("insert_sdf", data=_including("model://../x/evil"))
            assert not reply["ok"] and "invalid model name" in reply["error"]
            await conn.close()

        run(scenario())
    finally:
        sim.stop()
