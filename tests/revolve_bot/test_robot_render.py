"""Body and brain pictures: real PNGs, of a sensible size, with something drawn on them."""

from __future__ import annotations

from pathlib import Path

import imageio.v3 as iio
import numpy as np
import pytest

from pyrevolve.revolve_bot import RevolveBot

EXAMPLES = Path(__file__).resolve().parents[2] / "experiments" / "examples" / "yaml"
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def example(name: str) -> RevolveBot:
    robot = RevolveBot()
    robot.load_file(EXAMPLES / name)
    return robot


def check_png(path: Path, min_colours: int = 5) -> np.ndarray:
    assert path.read_bytes()[:8] == PNG_SIGNATURE
    image = iio.imread(path)
    assert image.ndim == 3 and image.shape[2] in (3, 4)
    height, width = image.shape[:2]
    assert 400 <= width <= 2000 and 400 <= height <= 2000
    rgb = image[..., :3].reshape(-1, 3).astype(np.uint32)
    colours = np.unique(rgb[:, 0] << 16 | rgb[:, 1] << 8 | rgb[:, 2])
    assert len(colours) >= min_colours  # not a blank canvas
    return image


@pytest.mark.parametrize("name", ["spider.yaml", "phenotype_robot_61.yaml"])
def test_body_and_brain_pictures(tmp_path: Path, name: str) -> None:
    robot = example(name)
    robot.render2d(tmp_path / "body.png")
    robot.render_brain(tmp_path / "brain.png")
    body = check_png(tmp_path / "body.png")
    check_png(tmp_path / "brain.png")
    # the module colours are painted: the spider's blue bricks, robot_61's red hinges
    rgb = body[..., :3].reshape(-1, 3)
    colour = (0.04, 0.26, 0.72) if name == "spider.yaml" else (0.7, 0.0, 0.0)
    target = np.round(np.array(colour) * 255)
    assert (np.abs(rgb - target).max(axis=1) <= 2).sum() > 500


def test_robot_without_a_brain(tmp_path: Path) -> None:
    robot = example("snake.yaml")  # its YAML has no brain section
    assert robot.brain is None
    robot.render_brain(tmp_path / "brain.png")
    check_png(tmp_path / "brain.png", min_colours=3)
    robot.render2d(tmp_path / "body.png")
    check_png(tmp_path / "body.png")
