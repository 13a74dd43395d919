"""Revolve's logging helpers (see `pyrevolve.custom_logging.logger`).

As in Revolve, ``from pyrevolve.custom_logging import logger`` is the `logger` *module*
(tutorials call ``logger.create_logger(...)``); it also forwards ``logger.info(...)`` and the
like to the ``revolve`` `logging.Logger`, which is ``pyrevolve.custom_logging.logger.logger``.
"""

from . import logger
from .logger import create_logger, genotype_logger

__all__ = ["create_logger", "genotype_logger", "logger"]
