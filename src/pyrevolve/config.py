"""Revolve's experiment settings: the ``pyrevolve.parser`` argument parser.

Managers call ``parser.parse_args()`` to read the options ``revolve.py`` was started with, so
every option of Revolve's ``pyrevolve/config.py`` exists here with its default, including
the legacy ones nothing reads any more (old argument files keep parsing). ``@FILE`` reads
options from a file holding one ``key=value`` per line (see `CustomParser`).

The simulator options differ: ``--simulator-cmd`` picks MuJoCo, headless (``mujoco``, or its
Gazebo-era alias ``gzserver``, the default before) or with the live viewer (``mujoco-gui``,
alias ``gazebo``); ``debug`` launches nothing and connects to a simulator started by hand.

This module imports neither MuJoCo nor anything heavy: `pyrevolve.parser` stays cheap.
"""

from __future__ import annotations

import argparse
from collections.abc import Callable, Sequence
from os import PathLike
from typing import Any

__all__ = [
    "SIMULATOR_COMMANDS",
    "CustomParser",
    "make_revolve_config",
    "parser",
    "str_to_address",
    "str_to_bool",
]

#: accepted ``--simulator-cmd`` values and what each runs
SIMULATOR_COMMANDS: dict[str, str] = {
    "mujoco": "the MuJoCo simulator, headless",
    "mujoco-gui": "the MuJoCo simulator with the live viewer",
    "gzserver": "alias of mujoco (Revolve's headless Gazebo)",
    "gazebo": "alias of mujoco-gui (Revolve's Gazebo with GUI)",
    "debug": "launch nothing; connect to a simulator already running on --port-start",
}

_FALSE_WORDS = frozenset({"", "0", "false", "no", "off", "none"})


class CustomParser(argparse.ArgumentParser):
    """An `argparse.ArgumentParser` whose ``@FILE`` arguments hold ``key=value`` lines.

    In an argument file, ``evaluation_time=12`` means ``--evaluation-time 12`` (``_`` in
    the key becomes ``-``); ``#`` lines and blank lines are skipped; a flag that takes no
    value (store_true / store_const) may be written as its key alone, or as ``key=true``
    (``key=false`` leaves it unset). A line that starts with ``-`` is passed on as written
    (``--world=my world.world``), split once at the first blank when it has no ``=``
    (``--n-cores 2``). `record` writes the other direction.
    """

    def convert_arg_line_to_args(self, arg_line: str) -> list[str]:
        line = arg_line.strip()
        if not line or line.startswith("#"):
            return []
        if line.startswith(tuple(self.prefix_chars)):
            option = line.split(None, 1)
            return [line] if "=" in option[0] else option
        key, has_value, value = line.partition("=")
        option = "--" + key.strip().replace("_", "-")
        action = self._option_string_actions.get(option)
        if action is not None and action.nargs == 0:  # a flag: the key alone, or key=true
            return [] if has_value and value.strip().lower() in _FALSE_WORDS else [option]
        if not has_value:
            return [option]
        return [option, value.strip()]

    @staticmethod
    def record(args: argparse.Namespace, file: str | PathLike[str]) -> None:
        """Write ``args`` (from `parse_args`) to ``file`` as sorted ``key=value`` lines.

        Reading the file back with ``@file`` gives the same settings: options whose value is
        None (unset) are left out, since ``key=None`` would read back as the string "None".
        """
        lines = [
            f"{key}={value}\n" for key, value in sorted(vars(args).items()) if value is not None
        ]
        with open(file, "w", encoding="utf-8") as out:
            out.writelines(lines)


def str_to_bool(value: str | bool) -> bool:
    """Revolve's boolean option type: true for "true" or "1" (any case), false otherwise."""
    if isinstance(value, bool):
        return value
    return value.strip().lower() in ("true", "1")


def str_to_address(value: str | None) -> tuple[str, int] | None:
    """``"host:port"`` → ``(host, port)``; None for an empty value.

    Raises ValueError when the port is missing or not a number.
    """
    if not value:
        return None
    host, sep, port = value.rpartition(":")
    if not sep or not host:
        raise ValueError(f"expected host:port, got {value!r}")
    try:
        return host, int(port)
    except ValueError:
        raise ValueError(f"expected host:port with a numeric port, got {value!r}") from None


def make_revolve_config(conf: Any) -> Any:
    """Add the derived fields Revolve's old robot generator expected; returns ``conf``."""
    conf.enable_wheel_parts = False
    conf.brain_conf = {"learner": conf.learner, "genome": conf.genome}
    return conf


def _simulator_cmd_help() -> str:
    accepted = "; ".join(f"{name}: {what}" for name, what in SIMULATOR_COMMANDS.items())
    return f"simulator to launch ({accepted}) (default: %(default)s)"


# (option names, default, type, help) for every option of Revolve's parser, in its order.
# Options marked "legacy" are parsed for compatibility; nothing here reads them.
_OPTIONS: tuple[tuple[Sequence[str], Any, Callable[[str], Any], str], ...] = (
    (["--sensor-update-rate"], 8, int, "sensor update rate in Hz"),
    (["--controller-update-rate"], 8, int, "robot controller update rate in Hz"),
    (["--visualize-sensors"], False, str_to_bool, "draw sensors in the viewer (legacy)"),
    (
        ["--pose-update-frequency"],
        5,
        int,
        "robot pose updates the world sends per simulated second",
    ),
    (
        ["--evaluation-time"],
        30.0,
        float,
        "seconds of simulated time in the speed window; in offline evolution, the length "
        "of one robot's evaluation",
    ),
    (["--min-parts"], 3, int, "fewest parts in a generated robot (legacy)"),
    (["--max-parts"], 30, int, "most parts in a generated robot (legacy)"),
    (["--initial-parts-mu"], 12, int, "mean part count of generated robots (legacy)"),
    (["--initial-parts-sigma"], 5, int, "spread of the part count of generated robots (legacy)"),
    (["--max-inputs"], 10, int, "most sensor inputs in a robot (legacy)"),
    (["--max-outputs"], 10, int, "most motor outputs in a robot (legacy)"),
    (
        ["--enforce-planarity"],
        True,
        str_to_bool,
        "keep bricks in their default orientation (legacy)",
    ),
    (
        ["--recovery-enabled"],
        True,
        str_to_bool,
        "save genotypes and state so an interrupted run can be resumed",
    ),
    (["--export-phenotype"], True, str_to_bool, "write each robot's phenotype as YAML"),
    (["--measure-individuals"], True, str_to_bool, "compute morphological descriptors"),
    (["--body-mutation-epsilon"], 0.05, float, "mutation step of body parameters (legacy)"),
    (["--brain-mutation-epsilon"], 0.1, float, "mutation step of brain parameters (legacy)"),
    (["--p-duplicate-subtree"], 0.1, float, "probability of duplicating a subtree (legacy)"),
    (["--p-connect-neurons"], 0.1, float, "initial neuron connection probability (legacy)"),
    (["--p-swap-subtree"], 0.05, float, "probability of swapping two subtrees (legacy)"),
    (["--p-delete-subtree"], 0.05, float, "probability of deleting a subtree (legacy)"),
    (
        ["--p-remove-brain-connection"],
        0.05,
        float,
        "probability of removing a brain connection (legacy)",
    ),
    (
        ["--p-delete-hidden-neuron"],
        0.05,
        float,
        "probability of deleting a hidden neuron (legacy)",
    ),
    (["--world-address"], "127.0.0.1:11345", str, "host:port of the simulator"),
)

_OPTIONS_AFTER_SIMULATOR: tuple[tuple[Sequence[str], Any, Callable[[str], Any], str], ...] = (
    (["--world"], "worlds/plane.world", str, "world file the simulator loads"),
    (
        ["--manager"],
        None,
        str,
        "Python file whose `async def run()` revolve.py runs; without it, revolve.py only "
        "starts the simulator",
    ),
    (["--robot-name"], "spider", str, "robot name (legacy)"),
    (["--experiment-round"], "1", str, "experiment round (legacy)"),
    (["--brain-conf-path"], "rlpower.cfg", str, "brain configuration file (legacy)"),
    (["--load-controller"], None, str, "controller data file (legacy)"),
    (["--output-directory"], "output", str, "folder for robot statistics and snapshots"),
    (
        ["--restore-directory"],
        "restore",
        str,
        "subfolder of --output-directory; a world snapshot found there is restored",
    ),
    (
        ["--disable-sensors"],
        False,
        str_to_bool,
        "build robots without sensors (overrides the sensor options below)",
    ),
    (["--enable-touch-sensor"], True, str_to_bool, "give robots touch sensors"),
    (["--enable-light-sensor"], False, str_to_bool, "give robots light sensors"),
    (
        ["--warmup-time"],
        0.0,
        float,
        "seconds at the start of an evaluation that do not count (the robot settles)",
    ),
    (["--fitness-size-factor"], 0.0, float, "weight of robot size in the online fitness"),
    (["--fitness-velocity-factor"], 1.0, float, "weight of velocity in the online fitness"),
    (
        ["--fitness-displacement-factor"],
        5.0,
        float,
        "weight of displacement velocity in the online fitness",
    ),
    (
        ["--fitness-size-discount"],
        0.0,
        float,
        "online fitness is multiplied by (1 - discount * size)",
    ),
    (
        ["--fitness-limit"],
        1.0,
        float,
        "fitness above this is taken for a physics glitch and becomes 0",
    ),
    (["--tournament-size"], 4, int, "tournament size for parent selection (legacy)"),
    (["--max-mating-attempts"], 5, int, "mating attempts between two parents (legacy)"),
    (
        ["--world-step-size"],
        0.003,
        float,
        "physics step size of the world file (they must match)",
    ),
    (["--learner"], "ann", str, "gait learner (legacy brain_conf)"),
    (["--genome"], None, str, "robot genome as YAML (legacy brain_conf)"),
    (
        ["--experiment-name", "--experiment_name"],
        "default_experiment",
        str,
        "experiment name: the folder its data goes to",
    ),
    (["--run"], "1", str, "run (repetition) number of the experiment"),
    (["--test-robot"], None, str, "YAML robot to simulate on its own"),
    (["--test-robot-collision"], None, str, "YAML robot for a self-collision test"),
    (["--n-cores"], 1, int, "simulators to run in parallel"),
    (["--z-start"], 0.03, float, "height in metres at which robots are inserted"),
    (
        ["--port-start"],
        11345,
        int,
        "port of the first simulator; simulator i listens on port-start + i",
    ),
    (["--robot-yaml"], None, str, "a robot's YAML file"),
)


_METAVARS: dict[Callable[[str], Any], str] = {int: "N", float: "X", str_to_bool: "BOOL"}


def _build_parser() -> CustomParser:
    new = CustomParser(
        fromfile_prefix_chars="@",
        usage="%(prog)s [OPTIONS] [@FILE ...]",
        description="Revolve experiment settings. @FILE reads options from FILE, one "
        "key=value per line (key as the option without the leading --, _ allowed for -).",
    )

    def add(names: Sequence[str], default: Any, kind: Callable[[str], Any], text: str) -> None:
        new.add_argument(
            *names,
            default=default,
            type=kind,
            metavar=_METAVARS.get(kind),
            help=f"{text} (default: %(default)s)",
        )

    for option in _OPTIONS:
        add(*option)
    new.add_argument(
        "--simulator-cmd",
        default="mujoco",
        choices=tuple(SIMULATOR_COMMANDS),
        metavar="CMD",
        help=_simulator_cmd_help(),
    )
    for option in _OPTIONS_AFTER_SIMULATOR:
        add(*option)
    return new


#: the settings parser managers use: ``settings = parser.parse_args()``
parser: CustomParser = _build_parser()
