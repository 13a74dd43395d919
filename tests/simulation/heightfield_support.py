"""A compiled MuJoCo heightfield read back, for the tests that compare it with a terrain's."""

from __future__ import annotations

from typing import Any

import numpy as np


def hfield_of(world: Any, geom: str) -> tuple[np.ndarray, np.ndarray, float]:
    """The heightfield of ``world``'s geom ``geom``: its data (rows from −y to +y, as MuJoCo
    stores them, in [0, 1]), its size (x/2, y/2, z span, base) and the geom's height."""
    m = world.model
    g = m.geom(geom)
    h = m.hfield(int(g.dataid[0]))
    rows, cols = int(h.nrow[0]), int(h.ncol[0])
    data = m.hfield_data[h.adr[0] : h.adr[0] + rows * cols].reshape(rows, cols)
    return data.copy(), h.size.copy(), float(world.data.geom_xpos[g.id][2])


def elevation(world: Any, geom: str) -> np.ndarray:
    """That heightfield as heights in metres, ``[i, j]`` at (x_i, y_j)."""
    data, size, z = hfield_of(world, geom)
    return (data * size[2] + z).T
