"""pyrevolve.parser: every Revolve option and default, @file arguments, record()."""

from __future__ import annotations

import argparse
import subprocess
import sys
from pathlib import Path

import pytest

import pyrevolve
from pyrevolve import config, make_revolve_config, parser, str_to_address
from pyrevolve.config import CustomParser, str_to_bool

DEFAULTS = {
    "sensor_update_rate": 8,
    "controller_update_rate": 8,
    "visualize_sensors": False,
    "pose_update_frequency": 5,
    "evaluation_time": 30.0,
    "min_parts": 3,
    "max_parts": 30,
    "initial_parts_mu": 12,
    "initial_parts_sigma": 5,
    "max_inputs": 10,
    "max_outputs": 10,
    "enforce_planarity": True,
    "recovery_enabled": True,
    "export_phenotype": True,
    "measure_individuals": True,
    "body_mutation_epsilon": 0.05,
    "brain_mutation_epsilon": 0.1,
    "p_duplicate_subtree": 0.1,
    "p_connect_neurons": 0.1,
    "p_swap_subtree": 0.05,
    "p_delete_subtree": 0.05,
    "p_remove_brain_connection": 0.05,
    "p_delete_hidden_neuron": 0.05,
    "world_address": "127.0.0.1:11345",
    "simulator_cmd": "mujoco",
    "world": "worlds/plane.world",
    "manager": None,
    "robot_name": "spider",
    "experiment_round": "1",
    "brain_conf_path": "rlpower.cfg",
    "load_controller": None,
    "output_directory": "output",
    "restore_directory": "restore",
    "disable_sensors": False,
    "enable_touch_sensor": True,
    "enable_light_sensor": False,
    "warmup_time": 0.0,
    "fitness_size_factor": 0.0,
    "fitness_velocity_factor": 1.0,
    "fitness_displacement_factor": 5.0,
    "fitness_size_discount": 0.0,
    "fitness_limit": 1.0,
    "tournament_size": 4,
    "max_mating_attempts": 5,
    "world_step_size": 0.003,
    "learner": "ann",
    "genome": None,
    "experiment_name": "default_experiment",
    "run": "1",
    "test_robot": None,
    "test_robot_collision": None,
    "n_cores": 1,
    "z_start": 0.03,
    "port_start": 11345,
    "robot_yaml": None,
}


def test_every_option_and_default() -> None:
    settings = vars(parser.parse_args([]))
    assert settings == DEFAULTS
    for key, value in settings.items():
        assert type(value) is type(DEFAULTS[key]), key


def test_pyrevolve_reexports_the_parser() -> None:
    assert pyrevolve.parser is config.parser
    assert isinstance(parser, CustomParser) and parser.fromfile_prefix_chars == "@"
    assert pyrevolve.str_to_address is config.str_to_address
    with pytest.raises(AttributeError):
        _ = pyrevolve.no_such_name  # type: ignore[attr-defined]


def test_importing_the_parser_does_not_import_mujoco() -> None:
    code = (
        "import sys; from pyrevolve import parser; parser.parse_args([]); "
        "print('mujoco' in sys.modules)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_option_types() -> None:
    settings = parser.parse_args(
        [
            "--evaluation-time=12",
            "--n-cores",
            "4",
            "--recovery-enabled",
            "False",
            "--visualize-sensors",
            "1",
            "--run",
            "7",
            "--experiment_name",
            "exp",
        ]
    )
    assert settings.evaluation_time == 12.0 and isinstance(settings.evaluation_time, float)
    assert settings.n_cores == 4
    assert settings.recovery_enabled is False and settings.visualize_sensors is True
    assert settings.run == "7" and settings.experiment_name == "exp"
    assert parser.parse_args(["--experiment-name", "b"]).experiment_name == "b"


@pytest.mark.parametrize("name", ["mujoco", "mujoco-gui", "gzserver", "gazebo", "debug"])
def test_simulator_commands_accepted(name: str) -> None:
    assert parser.parse_args([f"--simulator-cmd={name}"]).simulator_cmd == name


def test_bad_simulator_command_is_a_clear_error(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as info:
        parser.parse_args(["--simulator-cmd", "ode"])
    assert info.value.code == 2
    err = capsys.readouterr().err
    assert "argument --simulator-cmd: invalid choice: 'ode'" in err
    for name in ("mujoco", "mujoco-gui", "gzserver", "gazebo", "debug"):
        assert f"'{name}'" in err


def test_argument_file(tmp_path: Path) -> None:
    conf = tmp_path / "experiment.conf"
    conf.write_text(
        "# an experiment\n"
        "evaluation_time=12\n"
        "\n"
        "n_cores=3\n"
        "experiment_name=my exp\n"
        "recovery_enabled=false\n"
        "simulator-cmd=debug\n"
        "--z-start 0.1\n"
        "--output-directory=out dir\n"
        "  world = worlds/other.world  \n"
    )
    settings = parser.parse_args([f"@{conf}", "--n-cores", "5"])
    assert settings.evaluation_time == 12.0
    assert settings.n_cores == 5  # the command line after @file wins
    assert settings.experiment_name == "my exp"
    assert settings.recovery_enabled is False
    assert settings.simulator_cmd == "debug"
    assert settings.z_start == 0.1
    assert settings.output_directory == "out dir"
    assert settings.world == "worlds/other.world"


def test_argument_file_flags(tmp_path: Path) -> None:
    flags = CustomParser(fromfile_prefix_chars="@")
    flags.add_argument("--fast-mode", action="store_true")
    flags.add_argument("--slow-mode", action="store_true")
    flags.add_argument("--gui", action="store_true")
    flags.add_argument("--level", type=int, default=0)
    conf = tmp_path / "flags.conf"
    conf.write_text("fast_mode\nslow_mode=false\ngui=True\nlevel=3\n")
    assert vars(flags.parse_args([f"@{conf}"])) == {
        "fast_mode": True,
        "slow_mode": False,
        "gui": True,
        "level": 3,
    }


def test_record_round_trip(tmp_path: Path) -> None:
    settings = parser.parse_args(
        ["--evaluation-time", "12.5", "--experiment-name", "exp 1", "--manager", "m.py"]
    )
    settings.recovery_enabled = False
    out = tmp_path / "settings.conf"
    parser.record(settings, out)
    lines = out.read_text().splitlines()
    assert lines == sorted(lines)
    assert "evaluation_time=12.5" in lines and "experiment_name=exp 1" in lines
    assert not any(line.endswith("=None") for line in lines)
    assert parser.parse_args([f"@{out}"]) == settings


def test_str_to_address() -> None:
    assert str_to_address("127.0.0.1:11345") == ("127.0.0.1", 11345)
    assert str_to_address("localhost:80") == ("localhost", 80)
    assert str_to_address("") is None and str_to_address(None) is None
    for bad in ("127.0.0.1", "host:port", ":11345"):
        with pytest.raises(ValueError):
            str_to_address(bad)


def test_str_to_bool() -> None:
    assert str_to_bool("True") and str_to_bool("1") and str_to_bool(" true ")
    assert not str_to_bool("False") and not str_to_bool("0") and not str_to_bool("yes")


def test_make_revolve_config() -> None:
    conf = make_revolve_config(parser.parse_args(["--learner", "rlpower", "--genome", "g.yaml"]))
    assert isinstance(conf, argparse.Namespace)
    assert conf.enable_wheel_parts is False
    assert conf.brain_conf == {"learner": "rlpower", "genome": "g.yaml"}
