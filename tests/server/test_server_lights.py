"""insert_sdf / entity_delete of a light-only SDF (Gazebo's `sun` model) through the manager."""

from __future__ import annotations

import asyncio
from pathlib import Path

import pytest

from pyrevolve.errors import SimulationError
from pyrevolve.gazebo.manage import WorldManager
from pyrevolve.SDF import parse_string

SUN = (Path(__file__).parents[1] / "data" / "sdf_models" / "sun" / "model.sdf").read_text()


def test_a_light_only_sdf_inserts_and_deletes_as_a_light(simulator: int) -> None:
    async def scenario() -> None:
        world = await WorldManager.create(world_address=("127.0.0.1", simulator))
        lamp = SUN.replace('name="sun"', 'name="lamp"')
        reply = await (await world.insert_model(lamp))
        assert reply["name"] == "lamp" and reply["position"] == [0, 0, 10]
        lights = [li.name for li in parse_string(await world.world_sdf()).worlds[0].lights]
        assert "lamp" in lights
        with pytest.raises(SimulationError, match="a light named 'lamp' is already"):
            await world.insert_model(lamp)
        await (await world.delete_model("lamp"))  # entity_delete
        lights = [li.name for li in parse_string(await world.world_sdf()).worlds[0].lights]
        assert "lamp" not in lights
        await world.disconnect()

    asyncio.run(asyncio.wait_for(scenario(), 60))
