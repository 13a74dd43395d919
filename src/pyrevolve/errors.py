"""Exceptions and warnings that users see: one clear line each, never a traceback in the CLI."""

from __future__ import annotations


class RevolveError(Exception):
    """A problem with the user's input or request; its message is a complete sentence."""


class SDFError(RevolveError, ValueError):
    """Malformed or unsupported SDF, or a file/URI that cannot be found."""


class SimulationError(RevolveError):
    """A request the simulation cannot carry out (duplicate name, unknown model, bad model)."""


class RenderingUnavailable(RevolveError):
    """Headless rendering or the viewer cannot run on this machine."""


class DisconnectError(ConnectionResetError):
    """The connection to a simulator was lost. Revolve's scripts catch it under the name of
    the Gazebo transport client, ``from pygazebo.pygazebo import DisconnectError``
    (`pyrevolve.gazebo.pygazebo_names`)."""


class SDFWarning(UserWarning):
    """Something in an SDF file was ignored or replaced by a default."""


class RobotWarning(UserWarning):
    """Something in a robot description was ignored, or a brain cannot run here."""


class InstabilityWarning(UserWarning):
    """The physics went unstable (NaN or MuJoCo's divergence warnings)."""


class ReproducibilityWarning(UserWarning):
    """A run continues on other software than it started on, so it is not bitwise reproducible."""
