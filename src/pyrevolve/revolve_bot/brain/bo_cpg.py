"""Revolve's ``bo-cpg`` brain: a DifferentialCPG whose weights a Bayesian optimiser learns
while the robot lives in the world (cpprevolve/revolve/gazebo/brains/DifferentialCPG.cpp).

Revolve reads every parameter from the YAML's ``controller``, ``learner`` and ``meta``
sections alike (its Python side copied each key onto one object); so does this class, and it
writes them back where they were. A key the file leaves out takes the value of Revolve's own
BO experiments (experiments/bo_learner/yaml/*.yaml), so a bare ``type: bo-cpg`` (as in
Revolve's example spider13.yaml) learns as Revolve's group ran it: 50 Latin-hypercube samples,
then 1450 UCB steps, 60 s each, on a GP with a Matérn-5/2 kernel.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, ClassVar

from lxml import etree

from ..modules import RobotError
from .base import Brain, clean_value, number, rv
from .cpg import CPG_DEFAULTS, BrainCPG

if TYPE_CHECKING:
    from ..revolve_bot import RevolveBot

__all__ = ["BO_DEFAULTS", "BrainCPGBO"]

# experiments/bo_learner/yaml/spider13.yaml (the same in every robot file there)
BO_DEFAULTS: dict[str, Any] = {
    "n_init_samples": 50,
    "init_method": "LHS",
    "kernel_noise": 1e-8,
    "kernel_optimize_noise": False,
    "kernel_sigma_sq": 0.222,
    "kernel_l": 0.55,
    "kernel_squared_exp_ard_k": 4,
    "acqui_gpucb_delta": 0.5,
    "acqui_ucb_alpha": 0.44,
    "acqui_ei_jitter": 0.0,
    "acquisition_function": "UCB",
    "n_learning_iterations": 1450,
    "n_cooldown_iterations": 1,
    "reset_robot_position": False,
    "reset_neuron_state_bool": True,
    "evaluation_rate": 60.0,
    "output_directory": "",
    "verbose": 0,
    "startup_time": 0.0,
}
# the CPG of those files: signal factor 4, weights in [−1.5, 1.5] (Revolve's C++ takes
# range_lb = −range_ub)
BO_CPG_DEFAULTS: dict[str, Any] = {**CPG_DEFAULTS, "signal_factor_all": 4.0, "range_ub": 1.5}
_INTEGERS = ("n_init_samples", "n_learning_iterations", "n_cooldown_iterations", "verbose")
# read as `if (verbose)` by Revolve's C++, so a boolean (spider9.yaml at 03ffcadb–a0dd7160
# says ``verbose: true``) means 1 or 0
_FLAGS = ("verbose",)
_NUMBERS = (
    "kernel_noise",
    "kernel_sigma_sq",
    "kernel_l",
    "kernel_squared_exp_ard_k",
    "acqui_gpucb_delta",
    "acqui_ucb_alpha",
    "acqui_ei_jitter",
    "evaluation_rate",
    "startup_time",
    *BrainCPG.NUMERIC,
)
_SECTIONS = ("controller", "learner", "meta")


class BrainCPGBO(Brain):
    """The YAML's sections as written, and every parameter resolved (`parameter`)."""

    TYPE = "bo-cpg"
    LEARNER_TYPE = "bo"
    CONTROLLER_TYPE = "cpg"
    SECTIONS: ClassVar[tuple[str, ...]] = _SECTIONS

    def __init__(
        self, sections: Mapping[str, Mapping[str, Any]] | None = None, seed: int | None = None
    ):
        self.sections = {k: dict(v) for k, v in (sections or {}).items()}
        self.seed = seed

    @classmethod
    def parse(cls, data: Mapping[str, Any], path: str) -> BrainCPGBO:
        sections: dict[str, dict[str, Any]] = {}
        for name in _SECTIONS:
            section = data.get(name) or {}
            if not isinstance(section, Mapping):
                raise RobotError(f"{path}.{name}: expected a mapping")
            values: dict[str, Any] = {}
            for key, value in section.items():
                where = f"{path}.{name}.{key}"
                if key in _FLAGS and isinstance(clean_value(value), bool):
                    values[key] = int(clean_value(value))
                elif key in _INTEGERS:
                    values[key] = int(number(value, where))
                elif key in _NUMBERS:
                    values[key] = number(value, where)
                else:
                    values[key] = clean_value(value)
            if values:
                sections[name] = values
        seed = data.get("seed")
        if seed is not None and (isinstance(seed, bool) or not isinstance(seed, int)):
            raise RobotError(f"{path}.seed: expected an integer, got {seed!r}")
        brain = cls(sections, seed)
        brain.check(path)
        return brain

    def check(self, path: str = "brain") -> None:
        """Impossible values, named by their YAML key."""
        if self.parameter("n_init_samples") < 1:
            raise RobotError(f"{path}: n_init_samples must be at least 1")
        if self.parameter("n_learning_iterations") < 0:
            raise RobotError(f"{path}: n_learning_iterations must not be negative")
        for key in ("evaluation_rate", "kernel_l", "kernel_sigma_sq", "range_ub"):
            if not self.parameter(key) > 0:
                raise RobotError(f"{path}: {key} must be positive, got {self.parameter(key)}")
        if self.parameter("kernel_noise") < 0:
            raise RobotError(f"{path}: kernel_noise must not be negative")
        if self.parameter("init_method") not in ("LHS", "RS"):
            raise RobotError(
                f"{path}: init_method must be LHS or RS, got {self.parameter('init_method')!r}"
            )

    def parameter(self, name: str) -> Any:
        """A parameter from whichever section holds it, else Revolve's default."""
        for section in _SECTIONS:
            if name in self.sections.get(section, {}):
                return self.sections[section][name]
        if name in BO_DEFAULTS:
            return BO_DEFAULTS[name]
        return BO_CPG_DEFAULTS[name]

    @property
    def budget(self) -> int:
        """Evaluations before the best weights stay: initial samples + learning iterations."""
        return int(self.parameter("n_init_samples")) + int(self.parameter("n_learning_iterations"))

    def to_yaml(self) -> dict[str, Any]:
        out: dict[str, Any] = {"type": self.TYPE}
        out.update({name: dict(values) for name, values in self.sections.items()})
        if self.seed is not None:
            out["seed"] = self.seed
        return out

    def learner_element(self) -> etree._Element:
        values = {name: self.parameter(name) for name in BO_DEFAULTS}
        if self.seed is not None:
            values["seed"] = self.seed
        return rv("learner", values, type=self.LEARNER_TYPE)

    def controller_element(self, robot: RevolveBot) -> etree._Element:
        values = {name: self.parameter(name) for name in CPG_DEFAULTS}
        return rv("controller", values, type=self.CONTROLLER_TYPE)
