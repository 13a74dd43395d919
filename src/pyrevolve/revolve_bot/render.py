"""PNG pictures of a robot: its body seen from above and its brain as a graph.

Revolve drew these with cairo (`RevolveBot.render_body`, `render_brain`); here matplotlib's Agg
canvas draws them, without a display and without touching pyplot's global state.

* Body: the xy footprint of every collision box at rest (the builder's geometry, so the
  picture is the robot that gets simulated), in the module's colour, drawn from the lowest
  box up; the core is outlined with an arrow to its front (slot 1); each hinge's axis is a
  short black line through the joint (a ring where the axis is vertical); module ids label
  the parts.
* Brain: a CPG brain as its hinges on the substrate grid, each with its A and B neurons, the
  A–B and A–A coupling edges labelled with their weights (as in the YAML, in [0, 1]); a neural
  network as input, hidden and output columns with connections whose width and colour follow
  the weight; any other brain as a figure that says it has no graph.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
from matplotlib import colormaps
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.cm import ScalarMappable
from matplotlib.colors import Normalize
from matplotlib.figure import Figure
from matplotlib.patches import Circle, FancyArrowPatch, Polygon, Rectangle
from matplotlib.ticker import MaxNLocator
from matplotlib.transforms import ScaledTranslation

from ..SDF.math import Vector3
from .analyzer import module_of_part
from .brain import BrainCPG, BrainNN
from .cpg_topology import cpg_topology
from .modules import SLOT_LETTERS, ActiveHingeModule, CoreModule, RevolveModule
from .sdf_builder import PartBox, collision_boxes

if TYPE_CHECKING:
    from .revolve_bot import RevolveBot

__all__ = ["render_body", "render_brain"]

DPI = 100
AXIS_LENGTH = 0.03  # m, the drawn length of a hinge axis
NEURON_COLOURS = {
    "Input": "#4c9be8",
    "Simple": "#9a9a9a",
    "Sigmoid": "#f0a030",
    "Oscillator": "#5cb85c",
}


def _save(fig: Figure, path: str | os.PathLike[str]) -> None:
    """PNG, or the format the file's extension names when matplotlib writes it (PDF, SVG...:
    Revolve's tests render brains to .pdf)."""
    FigureCanvasAgg(fig)
    suffix = os.path.splitext(os.fspath(path))[1].lstrip(".").lower()
    kind = suffix if suffix in fig.canvas.get_supported_filetypes() else "png"
    fig.savefig(os.fspath(path), dpi=DPI, format=kind)


def _modules_by_chain(robot: RevolveBot) -> dict[str, RevolveModule]:
    out: dict[str, RevolveModule] = {}

    def visit(module: RevolveModule, chain: str) -> None:
        out[chain] = module
        for slot, child in module.iter_children():
            visit(child, chain + SLOT_LETTERS[slot])

    visit(robot.body, "")
    return out


def _footprint(box: PartBox) -> np.ndarray:
    """The convex xy outline of a box's 8 corners (counter-clockwise)."""
    half = np.array(tuple(box.size)) / 2.0
    signs = np.array([(sx, sy, sz) for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
    corners = np.array(tuple(box.pose.position)) + (signs * half) @ box.pose.rotation.to_matrix().T
    return _hull(corners[:, :2])


def _hull(points: np.ndarray) -> np.ndarray:
    """Convex hull of 2-D points (monotone chain), counter-clockwise."""
    pts = sorted({(round(float(x), 12), round(float(y), 12)) for x, y in points})
    if len(pts) <= 2:
        return np.array(pts)

    def half(seq: Sequence[tuple[float, float]]) -> list[tuple[float, float]]:
        chain: list[tuple[float, float]] = []
        for p in seq:
            while len(chain) >= 2:
                (ax, ay), (bx, by) = chain[-2], chain[-1]
                if (bx - ax) * (p[1] - ay) - (by - ay) * (p[0] - ax) > 0:
                    break
                chain.pop()
            chain.append(p)
        return chain

    lower, upper = half(pts), half(pts[::-1])
    return np.array(lower[:-1] + upper[:-1])


def _top(box: PartBox) -> float:
    half = np.array(tuple(box.size)) / 2.0
    return float(box.pose.position.z + np.abs(box.pose.rotation.to_matrix()[2]) @ half)


def render_body(robot: RevolveBot, path: str | os.PathLike[str]) -> None:
    """Write a PNG of the body seen from above (model frame: x right, y = the core's front)."""
    boxes = collision_boxes(robot)
    modules = _modules_by_chain(robot)
    fig = Figure(figsize=(7, 7))
    ax = fig.add_subplot()
    for box in sorted(boxes, key=_top):
        module = modules[module_of_part(box.name)]
        core = isinstance(module, CoreModule)
        ax.add_patch(
            Polygon(
                _footprint(box),
                closed=True,
                facecolor=module.color,
                edgecolor="black" if core else "#404040",
                linewidth=2.0 if core else 0.6,
                zorder=2 + _top(box),
            )
        )
    labels: dict[str, Vector3] = {}
    for box in boxes:
        chain = module_of_part(box.name)
        module = modules[chain]
        if isinstance(module, ActiveHingeModule):
            if box.name.endswith("__servo"):
                _draw_axis(ax, module, box)
                labels[chain] = box.pose.position
        elif isinstance(module, CoreModule):
            labels[chain] = box.pose.position - Vector3(0.0, 0.015, 0.0)  # clear of the star
        elif chain not in labels:
            labels[chain] = box.pose.position
    for chain, where in labels.items():
        ax.annotate(
            modules[chain].id,
            (where.x, where.y),
            fontsize=6,
            ha="center",
            va="center",
            zorder=20,
            bbox={"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none", "alpha": 0.7},
        )
    front = CoreModule.SLOTS[1].position.y
    ax.add_patch(
        FancyArrowPatch(
            (0.0, 0.0),
            (0.0, front * 0.8),
            arrowstyle="-|>",
            mutation_scale=14,
            color="black",
            zorder=21,
        )
    )
    ax.plot([0.0], [0.0], marker="*", markersize=12, color="gold", mec="black", zorder=22)
    ax.set_aspect("equal")
    ax.margins(0.08)
    ax.autoscale_view()
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.grid(True, linewidth=0.3, alpha=0.5)
    ax.xaxis.set_major_locator(MaxNLocator(7))
    ax.yaxis.set_major_locator(MaxNLocator(7))
    ax.set_title(f"robot {robot.id}: body from above (★ core, arrow = front)", fontsize=10)
    fig.tight_layout()
    _save(fig, path)


def _draw_axis(ax: Axes, hinge: ActiveHingeModule, servo: PartBox) -> None:
    rotation = servo.pose.rotation
    origin = servo.pose.position - rotation.rotate(hinge.SERVO.offset)
    joint = origin + rotation.rotate(hinge.JOINT_OFFSET)
    axis = rotation.rotate(hinge.JOINT_AXIS)
    flat = np.hypot(axis.x, axis.y)
    if flat < 1e-6:  # a vertical axis: the hinge swings sideways
        ax.add_patch(
            Circle((joint.x, joint.y), 0.004, fill=False, color="black", lw=1.2, zorder=19)
        )
        ax.plot([joint.x], [joint.y], marker=".", color="black", zorder=19)
        return
    dx, dy = axis.x * AXIS_LENGTH / 2, axis.y * AXIS_LENGTH / 2
    ax.plot(
        [joint.x - dx, joint.x + dx], [joint.y - dy, joint.y + dy], color="black", lw=1.6, zorder=19
    )


# --- brain ----------------------------------------------------------------------------------------
def render_brain(robot: RevolveBot, path: str | os.PathLike[str]) -> None:
    """Write a PNG of the brain: a CPG's coupled hinges, a neural network's layers, or a
    note saying the brain has no graph to draw."""
    brain = robot.brain
    fig = Figure(figsize=(8, 7))
    ax = fig.add_subplot()
    if isinstance(brain, BrainCPG):
        _draw_cpg(ax, robot, brain)
    elif isinstance(brain, BrainNN):
        _draw_nn(fig, ax, robot, brain)
    else:
        kind = "no brain" if brain is None else f"a '{getattr(brain, 'kind', brain.TYPE)}' brain"
        ax.add_patch(Rectangle((0.05, 0.3), 0.9, 0.4, fc="#fff3cd", ec="#d39e00", lw=2))
        ax.text(
            0.5,
            0.5,
            f"robot {robot.id} has {kind}:\nno brain graph to draw",
            ha="center",
            va="center",
            fontsize=16,
            color="#7a5a00",
        )
        ax.set_xlim(0, 1)
        ax.set_ylim(0, 1)
        ax.axis("off")
    fig.tight_layout()
    _save(fig, path)


def _weight_colour(value: float, limit: float) -> tuple[float, float, float, float]:
    return colormaps["coolwarm"](Normalize(-limit, limit)(value))


def _draw_cpg(ax: Axes, robot: RevolveBot, brain: BrainCPG) -> None:
    hinges, pairs = cpg_topology(robot)
    weights = list(brain.weights)
    range_ub = float(brain.parameter("range_ub"))
    spacing, offset = 1.0, 0.18

    def weight(i: int) -> float | None:
        return weights[i] if i < len(weights) else None

    def effective(w: float) -> float:  # Revolve maps [0, 1] onto [-range_ub, range_ub]
        return w * 2 * range_ub - range_ub

    def place(h: ActiveHingeModule) -> tuple[float, float]:
        x, y = h.substrate_coordinates or (0, 0)
        return y * spacing, x * spacing  # east to the right, north (the core's front) up

    ax.add_patch(Rectangle((-0.3, -0.3), 0.6, 0.6, fc="#d0d8e8", ec="black", zorder=1))
    ax.text(0, 0, "core", ha="center", va="center", fontsize=8, zorder=2)
    a_pos = {}
    for i, hinge in enumerate(hinges):
        cx, cy = place(hinge)
        a, b = (cx - offset, cy + offset), (cx + offset, cy - offset)
        a_pos[i] = a
        ax.add_patch(
            Rectangle((cx - 0.4, cy - 0.4), 0.8, 0.8, fc="#f4f4f4", ec="#b0b0b0", zorder=1)
        )
        w = weight(i)
        colour = _weight_colour(effective(w), range_ub) if w is not None else "grey"
        ax.plot([a[0], b[0]], [a[1], b[1]], color=colour, lw=2.5, zorder=3)
        ax.text(cx + 0.05, cy + 0.05, _fmt(w), fontsize=7, ha="left", va="bottom", zorder=6)
        for (px, py), name, fc in ((a, "A", "#5cb85c"), (b, "B", "#e8a33c")):
            ax.add_patch(Circle((px, py), 0.1, fc=fc, ec="black", zorder=4))
            ax.text(px, py, name, ha="center", va="center", fontsize=7, zorder=5)
        ax.text(cx, cy - 0.36, hinge.id, ha="center", va="bottom", fontsize=6, zorder=6)
    for k, (i, j) in enumerate(pairs):
        w = weight(len(hinges) + k)
        (x1, y1), (x2, y2) = a_pos[i], a_pos[j]
        colour = _weight_colour(effective(w), range_ub) if w is not None else "grey"
        ax.plot([x1, x2], [y1, y2], color=colour, lw=1.5, ls="--", zorder=2)
        ax.text(
            (x1 + x2) / 2,
            (y1 + y2) / 2,
            _fmt(w),
            fontsize=6,
            ha="center",
            va="center",
            zorder=6,
            bbox={"boxstyle": "round,pad=0.1", "fc": "white", "ec": "none", "alpha": 0.8},
        )
    ax.set_aspect("equal")
    ax.margins(0.1)
    ax.autoscale_view()
    ax.set_xlabel("substrate y (east →)")
    ax.set_ylabel("substrate x (front ↑)")
    ax.set_title(
        f"robot {robot.id}: CPG, {len(hinges)} hinges, {len(pairs)} couplings "
        f"(weights as in the YAML; colour: w·2·range_ub − range_ub)",
        fontsize=9,
    )


def _fmt(value: float | None) -> str:
    return "?" if value is None else f"{value:.2f}"


def _draw_nn(fig: Figure, ax: Axes, robot: RevolveBot, brain: BrainNN) -> None:
    neurons = brain.resolved_neurons(robot)
    columns = {"input": 0.0, "hidden": 1.0, "output": 2.0}
    position: dict[str, tuple[float, float]] = {}
    for layer, x in columns.items():
        keys = [k for k, n in neurons.items() if n["layer"] == layer]
        for row, key in enumerate(keys):
            position[key] = (x, -(row - (len(keys) - 1) / 2))
    ids = {n["id"]: k for k, n in neurons.items()}
    weights = [float(c["weight"]) for c in brain.connections]
    limit = max([abs(w) for w in weights] + [1e-9])
    for conn, w in zip(brain.connections, weights, strict=True):
        src, dst = ids.get(conn["src"], conn["src"]), ids.get(conn["dst"], conn["dst"])
        if src not in position or dst not in position:
            continue
        colour = _weight_colour(w, limit)
        width = 0.5 + 3.0 * abs(w) / limit
        if src == dst:
            x, y = position[src]
            ax.plot(  # a ring beside the neuron (sizes in points, so it stays round)
                [x],
                [y],
                marker="o",
                markersize=24,
                mfc="none",
                mec=colour,
                mew=width,
                zorder=2,
                transform=ax.transData + ScaledTranslation(9 / 72, 9 / 72, fig.dpi_scale_trans),
            )
            continue
        ax.add_patch(
            FancyArrowPatch(
                position[src],
                position[dst],
                arrowstyle="-|>",
                mutation_scale=10,
                color=colour,
                lw=width,
                shrinkA=9,
                shrinkB=9,
                connectionstyle="arc3,rad=0.08",
                zorder=2,
            )
        )
    for key, (x, y) in position.items():
        neuron = neurons[key]
        colour = NEURON_COLOURS.get(neuron["type"], "white")
        ax.plot([x], [y], marker="o", markersize=13, mfc=colour, mec="black", zorder=3)
        ax.annotate(
            f"{key}\n({neuron['part_id']})",
            (x, y),
            xytext=(0, -9),
            textcoords="offset points",
            ha="center",
            va="top",
            fontsize=6,
        )
    for layer, x in columns.items():
        ax.text(
            x, 1.0, layer, ha="center", va="bottom", fontsize=10, transform=ax.get_xaxis_transform()
        )
    for name, colour in NEURON_COLOURS.items():
        ax.plot([], [], "o", color=colour, mec="black", label=name)
    ax.legend(loc="lower right", fontsize=7, title="neuron type", title_fontsize=7)
    if weights:
        mappable = ScalarMappable(norm=Normalize(-limit, limit), cmap="coolwarm")
        fig.colorbar(mappable, ax=ax, shrink=0.6, label="connection weight")
    ax.set_xlim(-0.6, 2.6)
    ax.autoscale(axis="y")
    ax.margins(y=0.12)
    ax.axis("off")
    ax.set_title(
        f"robot {robot.id}: neural network, {len(neurons)} neurons, "
        f"{len(brain.connections)} connections",
        fontsize=10,
        pad=22,
    )
